#!/bin/bash
# spheroidFoam: the noSlip coupling does not let the flow through the
# membrane. A 40 um capsule (162 vertices, no core) held by a tether in the
# periodic box of tutorials/spheroidBox, the fluid driven past it along x by
# a uniform body force. At steady state the fluid passing through the
# membrane, throughFlux of spheroid.dat, must be below 0.5 % of the flow
# that meets the capsule, U pi a^2 (U the box's mean velocity), and the
# enclosed volume must keep within 0.1 % (volumeRate, the net leak, is
# its rate). The frictional coupling at its default drag is run the same
# way and must leak more than 5 % (it lets the flow through at F/(N zeta)):
# the test sees a coupling that leaks.
. "$(dirname "$0")/caseTestFunctions"

run() {  # run <name> <coupling dictionary>
    local case
    case=$(copyTutorial spheroidBox spheroidFoamImpermeable.$1)
    cd "$case" || fail "no case"
    local sp=constant/spheroidProperties
    foamDictionary -entry coupling -set "$2" $sp >/dev/null
    foamDictionary -entry load -set \
        "{ type tether; stiffness 1e-3; position (60e-6 60e-6 60e-6); }" $sp >/dev/null
    cat > constant/bodyForceProperties <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object bodyForceProperties; }
uniform (0.4 0 0);
EOF
    foamDictionary -entry endTime -set 0.12 system/controlDict >/dev/null
    foamDictionary -entry deltaT -set 5e-4 system/controlDict >/dev/null
    foamDictionary -entry writeInterval -set 20 system/controlDict >/dev/null
    cp -r 0.orig 0
    blockMesh > log.blockMesh 2>&1 || fail "blockMesh"
    spheroidFoam > log.spheroidFoam 2>&1 || { tail -20 log.spheroidFoam; fail "$1: spheroidFoam failed (see $case)"; }
    cd - > /dev/null
    echo "$case"
}

# columnOf <spheroid.dat> <name>: the column number of a named column
columnOf() {
    sed -n "s/^# column \([0-9]*\): $2 .*/\1/p" "$1"
}

# leak <case>: throughFlux / (U pi a^2) and the volume change of the last
# third of the run, U the fluid's mean velocity from balance.dat
leak() {
    local dat=$1/postProcessing/spheroid/0/spheroid.dat
    local cf cv cx
    cf=$(columnOf "$dat" throughFlux); cv=$(columnOf "$dat" volume)
    [ -n "$cf" ] && [ -n "$cv" ] || fail "no throughFlux or volume column in $dat"
    local U
    U=$(grep -v '^#' "$1/postProcessing/spheroid/0/balance.dat" | tail -1 \
        | awk '{ print $2/(1000*1.728e-12) }')
    grep -v '^#' "$dat" | awk -v cf="$cf" -v cv="$cv" -v U="$U" '
        { t[NR] = $1; q[NR] = $cf; v[NR] = $cv }
        END {
            a = 20e-6; ref = U*3.14159265*a*a; m = 0; n = 0
            for (k = int(2*NR/3); k <= NR; ++k) { m += (q[k] < 0 ? -q[k] : q[k]); ++n }
            dv = 0
            for (k = 1; k <= NR; ++k) { e = (v[k] - v[1])/v[1]; e = (e < 0 ? -e : e); if (e > dv) dv = e }
            printf "%g %g %g\n", m/n/ref, dv, U
        }'
}

ns=$(run noSlip "{ type noSlip; }")
fr=$(run frictional "{ type frictional; thermalNoise true; }")
read -r nsLeak nsVol nsU <<< "$(leak "$ns")"
read -r frLeak frVol frU <<< "$(leak "$fr")"
echo "noSlip: mean |throughFlux|/(U pi a^2) = $nsLeak, largest volume change $nsVol, U = $nsU m/s"
echo "frictional: mean |throughFlux|/(U pi a^2) = $frLeak, largest volume change $frVol, U = $frU m/s"
assertLess "$nsLeak" 0.005 "noSlip: fluid through the held capsule / (U pi a^2)"
assertLess "$nsVol" 0.001 "noSlip: relative change of the enclosed volume"
assertLess 0.05 "$frLeak" "frictional (default drag): the leak the test must see"
