#!/bin/bash
# spheroidFoam: a neutrally buoyant capsule (shell surface density lowered
# so that the shell's mass is rho x its volume) at rest in a periodic box of
# fluid in uniform motion, 1 mm/s along x, is carried by the flow: after
# 5 ms (several relaxation times m/zeta) its mean velocity is within 3 %
# of the fluid's mean velocity, and that within 5 % of 1 mm/s. For the
# frictional coupling (default zeta), for ibm, for noSlip, and for the frictional
# coupling with the fluid's drag implicit (implicitFluidDrag) at zeta =
# 2e-7 kg/s, 2.4 x the fluid-side stiffness K_f (200 DPD sub-steps, so
# that m/zeta is 2 of them). About 50 s.
. "$(dirname "$0")/caseTestFunctions"

check() {
    local case
    case=$(copyTutorial spheroidBox spheroidFoamUniformFlow.$1${2:-})
    cd "$case" || fail "no case"
    cp -r 0.orig 0
    sed -i 's/^internalField   uniform (0 0 0);/internalField   uniform (1e-3 0 0);/' 0/U
    blockMesh > log.blockMesh 2>&1 || fail "blockMesh"
    sp=constant/spheroidProperties
    foamDictionary -entry shellSurfaceDensityModel -set 6.3012e-5 $sp >/dev/null
    foamDictionary -entry coupling/type -set "$1" $sp >/dev/null
    [ "$1" = ibm ] && foamDictionary -entry coupling/thermalNoise -remove $sp >/dev/null
    if [ "${2:-}" = Implicit ]
    then
        foamDictionary -entry coupling/zeta -add 2e-7 $sp >/dev/null
        foamDictionary -entry coupling/nSubSteps -add 200 $sp >/dev/null
        foamDictionary -entry coupling/implicitFluidDrag -add true $sp >/dev/null
    fi
    foamDictionary -entry endTime -set 5e-3 system/controlDict >/dev/null
    spheroidFoam > log.spheroidFoam 2>&1 || fail "$1${2:-}: spheroidFoam failed (see $case)"

    # spheroid velocity: last row, column velocityX (named in the header)
    local vs uf c dat=postProcessing/spheroid/0/spheroid.dat
    c=$(sed -n 's/^# column \([0-9]*\): velocityX .*/\1/p' $dat)
    [ -n "$c" ] || fail "$1${2:-}: no velocityX column in $dat"
    vs=$(grep -v '^#' $dat | tail -1 | awk -v c="$c" '{ print $c }')
    # fluid mean velocity: momentum / (rho V), V = (120 um)^3, rho = 1000
    uf=$(grep -v '^#' postProcessing/spheroid/0/balance.dat | tail -1 \
        | awk '{ print $2/(1000*1.728e-12) }')
    local e1 e2
    e1=$(awk -v a="$vs" -v b="$uf" 'BEGIN { d = (a - b)/b; print (d < 0 ? -d : d) }')
    e2=$(awk -v b="$uf" 'BEGIN { d = (b - 1e-3)/1e-3; print (d < 0 ? -d : d) }')
    echo "$1${2:-}: spheroid velocity $vs m/s, fluid mean $uf m/s"
    assertLess "$e1" 0.03 "$1${2:-}: |v_spheroid - u_fluid|/u_fluid"
    assertLess "$e2" 0.05 "$1${2:-}: |u_fluid - 1 mm/s|/(1 mm/s) (neutral buoyancy)"
    cd - > /dev/null
}

check frictional
check ibm
check noSlip
check frictional Implicit
