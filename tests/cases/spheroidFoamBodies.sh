#!/bin/bash
# spheroidFoam with two named bodies (immersedSpheroidSet): the capsule of
# tutorials/spheroidBox twice, in a periodic 240 x 120 x 120 um box, 4 um
# apart along x, the first launched at the second at 2 cm/s, the second
# (of the material stiff: 10x the shear modulus) at 1 cm/s towards it:
# - each body has its own outputs (postProcessing/spheroid/<name>/0,
#   VTK/<name>/, <time>/spheroid/<name>/) and the one cloud spheroid has
#   the field body (0 and 1); one marker per time;
# - with bodyContact { range 3 um; strength 1 nN; } the shells meet (the
#   smallest gap the log prints falls below the range) and never cross: no
#   vertex of one inside the other at any written time (winding number,
#   shellOverlap.py), the gap > 0 at every step; the momentum of fluid +
#   both bodies stays constant (the contact is pairwise, the coupling
#   exact) to 1e-12 of its value;
# - without bodyContact the same launch carries the shells into each other;
# - a restart from 1 ms gives both bodies' states at 2 ms bitwise;
# - 2 ranks give the serial positions to 1e-9 of the diameter (every rank
#   holds every body; the runs differ by the linear solvers only).
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"
here="$(cd "$(dirname "$0")" && pwd)"

# setUp <case> <bodyContact entry or none>: the two-body case
setUp() {
    cd "$1" || exit 1
    sed -i 's/(0 0 0) (120 0 0) (120 120 0) (0 120 0)/(0 0 0) (240 0 0) (240 120 0) (0 120 0)/;
            s/(0 0 120) (120 0 120) (120 120 120) (0 120 120)/(0 0 120) (240 0 120) (240 120 120) (0 120 120)/;
            s/hex (0 1 2 3 4 5 6 7) (\$n \$n \$n)/hex (0 1 2 3 4 5 6 7) (40 $n $n)/' system/blockMeshDict
    local sp=constant/spheroidProperties
    foamDictionary -entry centre -remove $sp > /dev/null
    foamDictionary -entry velocity -remove $sp > /dev/null
    cat >> $sp <<EOT

materials
{
    stiff   { shearModulus 6.3e-5; }
}

bodies
(
    front   { centre (98e-6 60e-6 60e-6);  velocity (2e-2 0 0);  seed 1; }
    back    { centre (142e-6 60e-6 60e-6); velocity (-1e-2 0 0); seed 2; material stiff; }
);
EOT
    [ "$2" = none ] || echo "bodyContact $2" >> $sp
    foamDictionary -entry endTime -set 2e-3 system/controlDict > /dev/null
    foamDictionary -entry writePrecision -set 17 system/controlDict > /dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1
}
contact="{ range 3e-6; strength 1e-9; }"

c=$(copyTutorial spheroidBox spheroidFoamBodies.contact)
(setUp "$c" "$contact" && spheroidFoam > log.spheroidFoam 2>&1) || fail "with contact: the run failed (see $c)"
grep -q "Spheroids: 2 bodies 2(front back)" "$c/log.spheroidFoam" || fail "no 'Spheroids: 2 bodies' in the log"
for b in front back; do
    [ -s "$c/postProcessing/spheroid/$b/0/spheroid.dat" ] || fail "no postProcessing/spheroid/$b/0/spheroid.dat"
    [ -s "$c/VTK/$b/spheroid.vtp.series" ] || fail "no VTK/$b/spheroid.vtp.series"
    for t in 0 0.001 0.002; do
        [ -f "$c/$t/spheroid/$b/state" ] || fail "no $t/spheroid/$b/state"
    done
done
for t in 0 0.001 0.002; do
    [ -f "$c/$t/spheroid/complete" ] || fail "no marker $t/spheroid/complete"
done
ids=$(sed -n '/^(/,/^)/p' "$c/0.001/lagrangian/spheroid/body" | grep -v '[()]' | sort -u | tr '\n' ' ')
[ "$ids" = "0 1 " ] || fail "the cloud's field body holds '$ids', not 0 and 1"
pass "each body's outputs under its name; the cloud's body field 0 and 1; one marker per time"

gaps=$(sed -n 's/.*smallest gap between shells \([^ ]*\) m.*/\1/p' "$c/log.spheroidFoam")
[ -n "$gaps" ] || fail "with contact: the shells never came within the contact range (the launch is too weak for this test)"
gmin=$(echo "$gaps" | sort -g | head -1)
assertLess 0 "$gmin" "with contact: the smallest gap between the shells over $(echo "$gaps" | wc -l) steps in range stays > 0"
assertLess "$gmin" 3e-6 "with contact: the shells came within the contact range"
over=$("$here/shellOverlap.py" "$c" front back | sed -n 's/^max \([0-9]*\) .*/\1/p')
[ "$over" = 0 ] || fail "with contact: $over vertices inside the other shell at a write time"
pass "with contact: no vertex of one shell inside the other at any written time"
P=$(sed -n 's/^Spheroids: momentum.* total (\([^ ]*\) .*/\1/p' "$c/log.spheroidFoam")
drift=$(echo "$P" | awk 'NR == 1 { p0 = $1 } { d = $1 - p0; d = d < 0 ? -d : d; if (d > m) m = d } END { printf "%.3e", m/(p0 < 0 ? -p0 : p0) }')
assertLess "$drift" 1e-12 "with contact: fluid + particle momentum (x) constant over $(echo "$P" | wc -l) steps, relative"

n=$(copyTutorial spheroidBox spheroidFoamBodies.none)
(setUp "$n" none && spheroidFoam > log.spheroidFoam 2>&1) || fail "without contact: the run failed (see $n)"
over=$("$here/shellOverlap.py" "$n" front back | sed -n 's/^max \([0-9]*\) .*/\1/p')
assertLess 0 "$over" "without contact: the same launch carries vertices of one shell into the other"

# Restart: 0 -> 1 ms, then 1 -> 2 ms, against the uninterrupted run
r=$(copyTutorial spheroidBox spheroidFoamBodies.restart)
(
    setUp "$r" "$contact" || exit 1
    foamDictionary -entry endTime -set 1e-3 system/controlDict > /dev/null
    spheroidFoam > log.first 2>&1 || exit 1
    foamDictionary -entry endTime -set 2e-3 system/controlDict > /dev/null
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
    spheroidFoam > log.second 2>&1
) || fail "restart: a run failed (see $r)"
for b in front back; do
    for f in positions velocities forces; do
        cmp -s "$c/0.002/spheroid/$b/$f" "$r/0.002/spheroid/$b/$f" \
            || fail "restart: 0.002/spheroid/$b/$f differs from the uninterrupted run"
    done
done
pass "restart from 1 ms: both bodies' positions, velocities and forces at 2 ms bitwise the same"

# 2 ranks (simple: the processor boundary x = 120 um, between the bodies)
p=$(copyTutorial spheroidBox spheroidFoamBodies.parallel)
(
    setUp "$p" "$contact" && decomposePar > log.decomposePar 2>&1 || exit 1
    mpirun -np 2 spheroidFoam -parallel > log.spheroidFoam 2>&1
) || fail "2 ranks: the run failed (see $p)"
for b in front back; do
    d=$(paste <(grep -v '^#' "$c/postProcessing/spheroid/$b/0/spheroid.dat") \
              <(grep -v '^#' "$p/postProcessing/spheroid/$b/0/spheroid.dat") |
        awk '{ n = NF/2; for (k = 2; k <= 4; k++) { e = $k - $(k + n); e = e < 0 ? -e : e; if (e > m) m = e } }
             END { printf "%.3e", m/40e-6 }')
    assertLess "$d" 1e-9 "2 ranks: $b's centroid against the serial run, relative to the diameter"
done
