#!/bin/bash
# spheroidFoam serial vs 2 ranks: tutorials/spheroidBox (frictional, then
# noSlip, noise on, launched at 1 mm/s; 20 fluid steps) on 1 and on 2 ranks
# (simple, the
# processor boundary x = 60 um through the capsule's middle): every rank
# holds the whole spheroid and the random numbers are counter-based, so
# the runs differ only by the linear solvers (tolerances 1e-12 on p, 1e-14
# on U here): the spheroid positions agree to 1e-9 of the diameter and the
# fluid velocity to 1e-8 of its maximum. About 40 s.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"

setUp() {
    cd "$1" || exit 1
    foamDictionary -entry velocity -set "(1e-3 0 0)" constant/spheroidProperties >/dev/null
    foamDictionary -entry coupling/type -set "$coupling" constant/spheroidProperties >/dev/null
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1
}

check() {  # check <coupling type>
    local coupling=$1
    echo "== $coupling"
    s=$(copyTutorial spheroidBox spheroidFoamParallel.$coupling.serial)
    p=$(copyTutorial spheroidBox spheroidFoamParallel.$coupling.parallel)
    (setUp "$s" && spheroidFoam > log.spheroidFoam 2>&1) || fail "serial run (see $s)"
    (
        setUp "$p" && decomposePar > log.decomposePar 2>&1 || exit 1
        mpirun -np 2 spheroidFoam -parallel > log.spheroidFoam 2>&1 || exit 1
        reconstructPar -latestTime > log.reconstructPar 2>&1
    ) || fail "parallel run (see $p)"

    t=0.002
    [ -f "$p/processor0/$t/spheroid/positions" ] && [ -f "$p/processor1/$t/spheroid/positions" ] \
        || fail "no spheroid state at t = $t on the ranks"
    cmp -s "$p/processor0/$t/spheroid/positions" "$p/processor1/$t/spheroid/positions" \
        || fail "the two ranks hold different spheroids"
    pass "both ranks hold the same spheroid"

    read -r dx rx n < <(python3 "$(dirname "$0")/spheroidFoamCompare.py" \
        "$s/$t/spheroid/positions" "$p/processor0/$t/spheroid/positions") || fail "compare positions"
    d0=$(awk '/^diameter/ { print $2 + 0 }' "$s/constant/spheroidProperties")
    L=$(awk '/^lengthUnit/ { print $2 + 0 }' "$s/$t/spheroid/state")
    rel=$(awk -v d="$dx" -v L="$L" -v D="$d0" 'BEGIN { print d*L/D }')
    echo "spheroid: max |x_parallel - x_serial| = $dx model lengths ($n particles)"
    assertLess "$rel" 1e-9 "serial vs 2 ranks: positions / diameter"

    read -r dU rU n < <(python3 "$(dirname "$0")/spheroidFoamCompare.py" "$s/$t/U" "$p/$t/U") \
        || fail "compare U"
    echo "fluid: max |U_parallel - U_serial| = $dU m/s"
    assertLess "$rU" 1e-8 "serial vs 2 ranks: fluid velocity / max |U|"

    [ -f "$p/VTK/spheroid.vtp.series" ] && [ -f "$p/postProcessing/spheroid/0/spheroid.dat" ] \
        || fail "no VTK series / spheroid.dat at the case root"
    ls "$p/processor0/$t/lagrangian/spheroid/positions" "$p/processor1/$t/lagrangian/spheroid/positions" >/dev/null \
        || fail "no lagrangian cloud on the ranks"
    pass "outputs: VTK series and spheroid.dat at the case root, the cloud on both ranks"
}

check frictional
check noSlip

# A state missing on one processor: every rank refuses (no deadlock)
c=$(copyTutorial spheroidBox spheroidFoamParallel.incomplete)
(
    cd "$c" || exit 1
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null
    foamDictionary -entry endTime -set 1e-3 system/controlDict >/dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 && decomposePar > log.decomposePar 2>&1 || exit 1
    mpirun -np 2 spheroidFoam -parallel > log.first 2>&1 || exit 1
    rm processor1/0.001/spheroid/positions
    foamDictionary -entry endTime -set 2e-3 system/controlDict >/dev/null
    timeout 120 mpirun -np 2 spheroidFoam -parallel > log.second 2>&1
    echo $? > rc
)
rc=$(cat "$c/rc")
[ "$rc" = 124 ] && fail "a state missing on one processor: the ranks hung (see $c)"
[ "$rc" != 0 ] || fail "a state missing on one processor was accepted (see $c)"
grep -q "processor1: .*missing positions" "$c/log.second" \
    || fail "no message naming processor1 and the missing positions (see $c/log.second)"
pass "a state missing on processor1 refused on every rank (exit $rc)"
