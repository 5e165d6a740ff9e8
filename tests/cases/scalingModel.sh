#!/bin/bash
# tutorials/spheroidConstriction/validation/scalingModel on made-up runs
# whose answers are known: C(2) = t_pU(2) - t_pU(1)/2, the fluid work
# s t_pU(1)/P, the spheroid's time the same on every P, and the phase that
# dominates; mismatched runs are refused.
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

if validation/scalingModel one other > log.other 2>&1; then
    fail "runs on different meshes were accepted"
fi
grep -q "different meshes" log.other || fail "no message for different meshes: $(cat log.other)"
if validation/scalingModel two one > log.swapped 2>&1; then
    fail "a 2-rank run given as the serial one was accepted"
fi
grep -q "ran on 2 ranks, not 1" log.swapped || fail "no message for the swapped runs: $(cat log.swapped)"
pass "scalingModel refuses runs on different meshes and a parallel run as the serial one"
