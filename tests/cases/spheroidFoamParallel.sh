#!/bin/bash
# spheroidFoam serial vs 2 ranks: tutorials/spheroidBox (frictional, then
# noSlip, noise on, launched at 1 mm/s; 20 fluid steps) on 1 and on 2 ranks
# (simple, the
# processor boundary x = 60 um through the capsule's middle): every rank
# holds the whole spheroid and the random numbers are counter-based, so
# the runs differ only by the linear solvers (tolerances 1e-12 on p, 1e-14
# on U here): the spheroid positions agree to 1e-9 of the diameter and the
# fluid velocity to 1e-8 of its maximum. Then the DPD work shared among
# the ranks against each rank doing all of it: bitwise the same. A serial
# run of the reconstructed case refuses to start the spheroid afresh where
# its state is only in processor0/, and continues it once copied. About 1 min.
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

# Serial after reconstructPar (the noSlip case's 0.002): the spheroid's state
# stays in processor*/0.002/, so a serial run refuses to start it afresh and
# names the copy to make; with processor0's state copied it continues
p="$scratchRoot/spheroidFoamParallel.noSlip.parallel"
(cd "$p" && foamDictionary -entry endTime -set 0.0025 system/controlDict > /dev/null \
    && spheroidFoam > log.serial 2>&1) && fail "a serial run of the reconstructed case started (see $p)"
grep -q "reconstructPar does not carry it" "$p/log.serial" || fail "no message on the state in processor0 (see $p/log.serial)"
grep -q "cp -r .*processor0/0.002/spheroid" "$p/log.serial" || fail "the message does not say what to copy"
[ -d "$p/0.0021" ] && fail "the refused run wrote 0.0021"
(cd "$p" && cp -r processor0/0.002/spheroid 0.002/ && spheroidFoam > log.serial 2>&1) \
    || fail "the serial run from processor0's state failed (see $p/log.serial)"
grep -q "Continuing the spheroid from the state at t = 0.002 s (DPD step [1-9]" "$p/log.serial" \
    || fail "the serial run did not continue the spheroid's state (see $p/log.serial)"
pass "serial after reconstructPar: refused with the copy to make, then continued from processor0's state"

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

# The DPD work shared among the ranks (shareDpdWork, the default: each
# computes the core pairs and the wall contact of its share of the
# particles, then one all-gather) against every rank computing all of it,
# on the same 2 ranks: the walled box, a core, the wall contact with the
# film on the membrane and its noise, the capsule launched at the wall
# and along it. Owner-computes sums every force in the serial order, so
# the two runs must agree bit for bit.
shared() {  # shared <case> <shareDpdWork>
    cd "$1" || exit 1
    cp -r 0.orig 0 && blockMesh -dict system/blockMeshDict.walls > log.blockMesh 2>&1 || exit 1
    sp=constant/spheroidProperties
    foamDictionary -entry centre -set "(60e-6 22e-6 60e-6)" $sp >/dev/null
    foamDictionary -entry velocity -set "(2e-3 -2e-3 0)" $sp >/dev/null
    foamDictionary -entry core -set "{ enabled true; numberDensity 9.26e15; cutoff 6e-6; }" $sp >/dev/null
    foamDictionary -entry wall -set \
        "{ range 3e-6; strength 1e-9; lubrication { actsOn membrane; thermalNoise true; } }" $sp >/dev/null
    foamDictionary -entry shareDpdWork -set "$2" $sp >/dev/null
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null
    foamDictionary -entry endTime -set 1e-3 system/controlDict >/dev/null
    decomposePar > log.decomposePar 2>&1 || exit 1
    mpirun -np 2 spheroidFoam -parallel > log.spheroidFoam 2>&1
}
a=$(copyTutorial spheroidBox spheroidFoamParallel.shared)
b=$(copyTutorial spheroidBox spheroidFoamParallel.replicated)
(shared "$a" true) || fail "shared DPD work: the run failed (see $a)"
(shared "$b" false) || fail "replicated DPD work: the run failed (see $b)"
grep -q "DPD work (core pairs, wall contact) shared among 2 processors" "$a/log.spheroidFoam" \
    || fail "shareDpdWork true: the log does not say the work is shared (see $a)"
grep -q "DPD work .* shared" "$b/log.spheroidFoam" && fail "shareDpdWork false: the work was shared (see $b)"
nc=$(awk '/^core particles N = n V0tot/ { print $NF; exit }' "$a/log.spheroidFoam")
assertLess 100 "${nc:-0}" "a core of more than 100 particles"
nmax=$(grep -v '^#' "$a/postProcessing/spheroid/0/wall.dat" | awk '$3 > m { m = $3 } END { print m + 0 }')
assertLess 0 "$nmax" "vertices came into the wall's contact range"
t=0.001
for f in positions velocities; do
    for p in processor0 processor1; do
        [ -f "$a/$p/$t/spheroid/$f" ] || fail "no $p/$t/spheroid/$f (see $a)"
        cmp -s "$a/$p/$t/spheroid/$f" "$b/processor0/$t/spheroid/$f" \
            || fail "shared and replicated DPD work differ: $p/$t/spheroid/$f (see $a, $b)"
    done
done
cmp -s "$a/$t/U" "$b/$t/U" 2>/dev/null || cmp -s "$a/processor0/$t/U" "$b/processor0/$t/U" \
    || fail "shared and replicated DPD work: the fluid differs (processor0/$t/U)"
pass "shared DPD work ($nc core particles, up to $nmax vertices in wall contact): bitwise the replicated run on both ranks"
