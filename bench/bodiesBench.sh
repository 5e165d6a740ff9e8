#!/bin/bash
#------------------------------------------------------------------------------
# spheroidFoam with several bodies (immersedSpheroidSet): the time per fluid
# step for 1, 2, 4 and 8 bodies in the same mesh. A periodic 480 x 120 x 120
# um box of water (80 x 20 x 20 cells), the capsule of tutorials/spheroidBox
# with a 642-vertex shell, the bodies 60 um apart along x, each launched at
# 1 mm/s, bodyContact on; 10 fluid steps of 0.1 ms, one rank. Prints, per
# number of bodies: shell vertices in all, the CPU time per fluid step
# (ExecutionTime between the first and the last step), the DPD sub-steps'
# CPU time per step summed over the bodies, the contact's, and the time per
# vertex of the DPD part.
#
#   bench/bodiesBench.sh            1 2 4 8 bodies
#   bench/bodiesBench.sh 2 4        those numbers of bodies
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)"
. "$here/../etc/bashrc" || exit 1
work="$SPHEROIDFOAM_DIR/build/bodiesBench"
counts="${*:-1 2 4 8}"

echo "bodiesBench: $(nproc) cores, load $(cut -d" " -f1 /proc/loadavg)"
printf '%-7s %9s %14s %14s %14s %16s\n' bodies vertices "CPU s/step" "DPD s/step" "contact s/step" "DPD us/vertex"
for n in $counts; do
    case="$work/bodies$n"
    rm -rf "$case" && mkdir -p "$work" \
        && cp -r "$SPHEROIDFOAM_DIR/tutorials/spheroidBox" "$case" || exit 1
    (
        cd "$case" && ./Allclean > /dev/null && cp -r 0.orig 0
        sed -i 's/(0 0 0) (120 0 0) (120 120 0) (0 120 0)/(0 0 0) (480 0 0) (480 120 0) (0 120 0)/;
                s/(0 0 120) (120 0 120) (120 120 120) (0 120 120)/(0 0 120) (480 0 120) (480 120 120) (0 120 120)/;
                s/hex (0 1 2 3 4 5 6 7) (\$n \$n \$n)/hex (0 1 2 3 4 5 6 7) (80 $n $n)/' system/blockMeshDict
        sp=constant/spheroidProperties
        foamDictionary -entry shape/numVertices -set 642 $sp > /dev/null
        foamDictionary -entry centre -remove $sp > /dev/null
        foamDictionary -entry velocity -remove $sp > /dev/null
        {
            echo "bodies ("
            for k in $(seq 0 $((n - 1))); do
                echo "    b$k { centre ($((30 + 60*k))e-6 60e-6 60e-6); velocity (1e-3 0 0); seed $((k + 1)); }"
            done
            echo ");"
            echo "bodyContact { range 2e-6; strength 1e-9; }"
        } >> $sp
        foamDictionary -entry endTime -set 1e-3 system/controlDict > /dev/null
        foamDictionary -entry writeInterval -set 100 system/controlDict > /dev/null
        blockMesh > log.blockMesh 2>&1 && spheroidFoam > log.bodiesBench 2>&1
    ) || { tail -20 "$case/log.bodiesBench"; exit 1; }
    log="$case/log.bodiesBench"
    wall=$(awk '/^ExecutionTime/ { t[++k] = $3 } END { printf "%.4g", (t[k] - t[1])/(k - 1) }' "$log")
    dpd=$(awk '/^ *dpdSubSteps:/ { s += $2 } END { printf "%.4g", s }' "$log")
    contact=$(sed -n 's/^Contact between the shells: \([^ ]*\) s.*/\1/p' "$log"); contact=${contact:-0}
    printf '%-7s %9s %14s %14s %14.4g %16.4g\n' "$n" $((642*n)) "$wall" "$dpd" "$contact" \
        "$(awk -v d="$dpd" -v n="$n" 'BEGIN { print 1e6*d/(642*n) }')"
done
