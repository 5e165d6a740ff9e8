#!/bin/bash
# tutorials/spheroidConstriction/validation/scalingModel on made-up runs
# whose answers are known: C(2) = t_pU(2) - t_pU(1)/2, the fluid work
# s t_pU(1)/P, the spheroid's time the same on every P, and the phase that
# dominates; with the DPD work shared, its shareable part S/P and the
# all-gathers on top of the replicated part; mismatched runs are refused.
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial spheroidConstriction scalingModel)
cd "$dir" || fail "no $dir"

# makeRun <dir> <ranks> <pressureVelocity [s]> <dpdSubSteps [s]> <cells>
makeRun() {
    mkdir -p "$1" || fail "cannot make $1"
    { [ "$2" -gt 1 ] && echo "nProcs : $2"
      for k in 1 2 3 4; do echo "Time = 0.00$k"; echo "Solving for p, No Iterations 5"; done; } > "$1/spheroidFoam.log"
    echo "    cells:            $5" > "$1/checkMesh.log"
    printf '%s\n' "# profile.dat (made up)" "pressureVelocity $3 0" "interpolation 0.001 0" \
        "spreading 0.001 0" "dpdSubSteps $4 0" "dpdShell 0.5 0" > "$1/profile.dat"
}
makeRun one 1 0.2 0.03 100000
makeRun two 2 0.12 0.03 100000
makeRun other 2 0.12 0.03 50000

out=$(validation/scalingModel -scale 10 -ranks "8 1000" one two) || fail "scalingModel failed: $out"
echo "$out"
echo "$out" | grep -q "serial pressure-velocity 0.2 s per step; on 2 ranks 0.12 s (C(2) = 0.02 s, 5 V-cycles per step" \
    || fail "measured figures wrong (C(2) = 0.12 - 0.2/2 = 0.02 s, 5 V-cycles)"
echo "$out" | grep -q "spheroid (replicated) 0.032 s per step" || fail "spheroid time wrong (0.03 + 0.001 + 0.001)"
echo "$out" | grep -Eq '^\| 8 \| 125000 \| 0\.25 \| [0-9.e-]+ \| 0\.032 \| [0-9.e-]+ \| fluid work \|$' \
    || fail "8 ranks: fluid work 10 x 0.2/8 = 0.25 s, spheroid 0.032 s, fluid dominant"
echo "$out" | grep -Eq '^\| 1000 \| 1000 \| 0\.002 \| [0-9.e-]+ \| 0\.032 \| [0-9.e-]+ \| spheroid \|$' \
    || fail "1000 ranks: fluid work 0.002 s, the spheroid dominant"
pass "scalingModel: C(2), the fluid work over the ranks, the replicated spheroid, the dominant phase"

# The DPD work shared (shareDpdWork): 100 vertices + 400 core particles,
# 10 sub-steps; serially pairs 0.02 + wall 0.002 s of the sub-steps' 0.03;
# on 2 ranks the sub-steps 0.02 s, of which pairs 0.011, wall 0.0012 and
# the pairs' all-gather 0.0008. Replicated D = 0.022 - 0.011 - 0.0012 -
# 0.0008 = 0.009 s; S = 0.022 s; the all-gathers on P ranks
# 10 (2 alpha log2 P + 8 (5 x 500 + 3 x 100) (P - 1)/P / beta).
addShared() {  # addShared <dir> <pairs> <wall> <exchange> <shared: 0|1>
    [ "$5" = 1 ] && echo "DPD work (core pairs, wall contact) shared among 2 processors" >> "$1/spheroidFoam.log"
    printf '%s\n' "vertices Nv  100  100" "core particles N = n V0tot  400  400" >> "$1/spheroidFoam.log"
    sed -i '1s/.*/# profile.dat (made up; 4 steps, 10 DPD sub-steps each)/' "$1/profile.dat"
    printf '%s\n' "dpdCorePairsAndContainment $2 0" "dpdCorePairsExchange $4 0" "dpdWallContact $3 0" >> "$1/profile.dat"
}
makeRun sOne 1 0.2 0.03 100000; addShared sOne 0.02 0.002 0 0
makeRun sTwo 2 0.12 0.02 100000; addShared sTwo 0.011 0.0012 0.0008 1
out=$(validation/scalingModel -scale 10 -ranks "8 1000" sOne sTwo) || fail "scalingModel (shared) failed: $out"
echo "$out"
echo "$out" | grep -q "spheroid on 2 ranks 0.022 s per step (serially 0.032 s, 1.45 x faster): replicated 0.009 s, shared work 0.022 s on one rank, pairs all-gather 0.0008 s" \
    || fail "shared: measured spheroid figures wrong (D = 0.009 s, S = 0.022 s, X(2) = 0.0008 s)"
echo "$out" | grep -Eq '^\| 8 \| 125000 \| 0\.25 \| [0-9.e-]+ \| 0\.01189 \| [0-9.e-]+ \| fluid work \|$' \
    || fail "shared, 8 ranks: spheroid 0.009 + 0.022/8 + 1.396e-4 = 0.01189 s"
echo "$out" | grep -Eq '^\| 1000 \| 1000 \| 0\.002 \| [0-9.e-]+ \| 0\.009443 \| [0-9.e-]+ \| spheroid \|$' \
    || fail "shared, 1000 ranks: spheroid 0.009 + 2.2e-5 + 4.21e-4 = 0.009443 s"
pass "scalingModel, shared DPD work: the replicated part, the shared work over the ranks, the all-gathers"

if validation/scalingModel one other > log.other 2>&1; then
    fail "runs on different meshes were accepted"
fi
grep -q "different meshes" log.other || fail "no message for different meshes: $(cat log.other)"
if validation/scalingModel two one > log.swapped 2>&1; then
    fail "a 2-rank run given as the serial one was accepted"
fi
grep -q "ran on 2 ranks, not 1" log.swapped || fail "no message for the swapped runs: $(cat log.swapped)"
pass "scalingModel refuses runs on different meshes and a parallel run as the serial one"
