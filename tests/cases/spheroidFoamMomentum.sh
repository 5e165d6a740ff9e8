#!/bin/bash
# spheroidFoam: momentum of fluid + particles is conserved by the coupling.
# A 40 um capsule (162 vertices, a core of ~130 DPD particles) launched at
# 1 mm/s in a periodic 120 um box of fluid at rest, for the frictional,
# the ibm and the noSlip coupling. postProcessing/spheroid/0/balance.dat
# gives, every step,
# the fluid's rho sum U V and the particles' m sum v (ibm: the core only,
# its shell vertices are massless markers); their sum must stay at its
# initial value to the solvers' tolerance (1e-12 on p, 1e-14 on U: we ask
# 1e-9 of the launch momentum), while the fluid takes up a good part of it
# (so the test would see a coupling that does nothing); and, for the
# frictional coupling, its fluid-side stiffness K_f against the periodic
# box's exact value. About 20 s.
. "$(dirname "$0")/caseTestFunctions"

check() {  # check <coupling> <min fraction transferred>
    local case
    case=$(copyTutorial spheroidBox spheroidFoamMomentum_$1)
    cd "$case" || fail "no case"
    foamDictionary -entry velocity -set "(1e-3 0 0)" constant/spheroidProperties >/dev/null
    foamDictionary -entry coupling/type -set "$1" constant/spheroidProperties >/dev/null
    [ "$1" = ibm ] && foamDictionary -entry coupling/thermalNoise -remove constant/spheroidProperties >/dev/null
    foamDictionary -entry endTime -set 2e-3 system/controlDict >/dev/null
    foamDictionary -entry core -set "{ enabled true; cutoff 8e-6; numberDensity 3.90625e15; }" \
        constant/spheroidProperties >/dev/null
    restore0Dir >/dev/null 2>&1 || cp -r 0.orig 0
    blockMesh > log.blockMesh 2>&1 || fail "blockMesh"
    spheroidFoam > log.spheroidFoam 2>&1 || { tail -20 log.spheroidFoam; fail "$1: spheroidFoam failed"; }

    # columns: fluid x y z, particles x y z, total x y z
    grep -v '^#' postProcessing/spheroid/0/balance.dat \
        | awk '{ print $2, $3, $4, $5, $6, $7, $8, $9, $10 }' > momentum.dat
    [ -s momentum.dat ] || fail "$1: no rows in postProcessing/spheroid/0/balance.dat"

    # P0: the launch momentum = total of the first step (fluid at rest
    # before); each component of the total against its first value
    local drift transferred
    drift=$(awk 'NR == 1 { for (k = 7; k <= 9; ++k) q[k] = $k; s = ($7 < 0 ? -$7 : $7) }
                 { for (k = 7; k <= 9; ++k) { e = $k - q[k]; e = (e < 0 ? -e : e)/s; if (e > m) m = e } }
                 END { print m + 0 }' momentum.dat)
    transferred=$(awk 'NR == 1 { p0 = $7 } END { print $1/p0 }' momentum.dat)
    echo "$1: $(wc -l < momentum.dat) steps, fluid share of the momentum at the end $transferred, largest drift of the total $drift (of P0)"
    assertLess "$drift" 1e-9 "$1: relative drift of the total momentum"
    assertLess "$2" "$transferred" "$1: share of the launch momentum taken by the fluid"

    # The frictional coupling's fluid-side stiffness K_f (immersedSpheroid::
    # fluidDrag): in this fully periodic box of uniform cubes every cell has
    # the same momentum-matrix diagonal 1/deltaT + 6 nu/h^2, so K_f must be
    # M_f/deltaT (1 + 6 nu deltaT/h^2) to round-off (here 1 + 16.7: a K_f
    # that ignored the viscous term, or counted the cyclic faces wrongly,
    # would be off by O(1))
    if [ "$1" = frictional ]
    then
        local Kf MfDt nu dt L n setup=postProcessing/spheroid/0/setup.dat
        Kf=$(awk '$1 == "fluidStiffness" { print $2 }' $setup)
        MfDt=$(awk '$1 == "fluidMassByDeltaT" { print $2 }' $setup)
        [ -n "$Kf" ] && [ -n "$MfDt" ] || fail "no fluidStiffness or fluidMassByDeltaT in $setup"
        nu=$(foamDictionary -entry nu -value constant/transportProperties | awk '{ print $NF }')
        dt=$(foamDictionary -entry deltaT -value system/controlDict)
        n=$(foamDictionary -entry n -value system/blockMeshDict)
        L=$(awk -v n="$n" 'BEGIN { print 120e-6/n }')
        ratio=$(awk -v k="$Kf" -v m="$MfDt" -v nu="$nu" -v dt="$dt" -v h="$L" \
            'BEGIN { e = k/(m*(1 + 6*nu*dt/(h*h))) - 1; print (e < 0 ? -e : e) }')
        echo "$1: K_f = $Kf kg/s, M_f/deltaT = $MfDt kg/s, 1 + 6 nu deltaT/h^2 = $(awk -v nu="$nu" -v dt="$dt" -v h="$L" 'BEGIN { print 1 + 6*nu*dt/(h*h) }')"
        assertLess "$ratio" 1e-9 "$1: K_f against M_f/deltaT (1 + 6 nu deltaT/h^2), relative error"
    fi
    cd - >/dev/null
}

check frictional 0.05
check ibm 0.05
check noSlip 0.05
