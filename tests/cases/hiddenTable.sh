#!/bin/bash
# tutorials/modelGap/validation/hiddenTable on made-up run logs whose rows
# are known: the noise and data shell from each run's Command line, c and
# tau from its first round only, pass only when the hidden effect is named
# and the gap beyond the noise halved (none: nothing named), none for an
# ambiguous run and its follow-up, and an error for a log without RESULT
# lines.
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial modelGap hiddenTable)
cd "$dir" || fail "no $dir"

cat > made-up.log <<'EOF'
1/3 Testing: modelGapHidden.a
Command: "/x/modelGapSynthetic" "hidden" "adhesion" "-seed" "15" "-noise" "0.02" "-dataVertices" "1282"
modelGap: overdispersion c = 16.1234 (the best model's chi2/dof x its residual's correlation time 5.6321, at least 1); adhesion dBIC 40
modelGap: overdispersion c = 99 (the best model's chi2/dof x its residual's correlation time 9, at least 1); adhesion dBIC 1
RESULT hidden adhesion strength 1 seed 15 named adhesion gap beyond the known noise 0.019 -> 0.00262 ratio 0.137895; RMSE 0.0191 -> 0.00331 ratio 0.173298
Command: "/x/modelGapSynthetic" "hidden" "prestress" "-seed" "23" "-noise" "0.05" "-dataVertices" "642"
modelGap: overdispersion c = 1.09 (the best model's chi2/dof x its residual's correlation time 1.06, at least 1); prestress dBIC 30
RESULT hidden prestress strength 1 seed 23 named prestress gap beyond the known noise 0.008 -> 0.006 ratio 0.75; RMSE 0.0096 -> 0.00508 ratio 0.53
Command: "/x/modelGapSynthetic" "hidden" "none" "-seed" "26" "-noise" "0.05" "-dataVertices" "1282"
modelGap: overdispersion c = 2.23 (the best model's chi2/dof x its residual's correlation time 1.57, at least 1); prestress dBIC 3
RESULT hidden none strength 1 seed 26 named prestress gap beyond the known noise 0.00347 -> 0.00345 ratio 0.994; RMSE 0.00678 -> 0.00677 ratio 0.998
Command: "/x/modelGapSynthetic" "hidden" "prestress" "-strength" "0.4" "-expect" "ambiguous" "-seed" "13" "-noise" "0.02" "-dataVertices" "1282"
modelGap: overdispersion c = 16 (the best model's chi2/dof x its residual's correlation time 5.74, at least 1); prestress dBIC 50
RESULT hidden prestress strength 0.4 seed 13 named ambiguous between membraneViscosity,prestress gap beyond the known noise 0.00427 -> 0.00372 ratio 0.87; RMSE 0.00482 -> 0.00434 ratio 0.9
RESULT hidden prestress strength 0.4 seed 13 named prestress gap beyond the known noise 0.00541 -> 0.0038 ratio 0.7; RMSE 0.0068 -> 0.0056 ratio 0.82
EOF
out=$(validation/hiddenTable made-up.log) || fail "hiddenTable failed: $out"
echo "$out"
[ "$(echo "$out" | wc -l)" -eq 5 ] || fail "5 rows expected"
echo "$out" | grep -qx '| adhesion | 15 | 2 % | adhesion | 0.019 -> 0.00262 (0.14) | 0.0191 -> 0.00331 (0.17) | 16.1 (5.63) | pass |' \
    || fail "adhesion row (round 1's c and tau)"
echo "$out" | grep -qx '| prestress | 23 | 5 % | prestress | 0.008 -> 0.006 (0.75) | 0.0096 -> 0.00508 (0.53) | 1.09 (1.06) | fail |' \
    || fail "prestress row: named but the gap not halved"
echo "$out" | grep -q '^| none | 26 | 5 % | prestress | .* | fail |$' || fail "none row: a false alarm"
[ "$(echo "$out" | grep -c '^| prestress | 13 | 2 % | .* | -  *|$')" -eq 2 ] \
    || fail "the ambiguous run and its follow-up: no verdict of their own (-)"
pass "rows, c and tau of round 1, pass, fail and -"

echo "no result" > empty.log
validation/hiddenTable empty.log > /dev/null 2> err.txt && fail "a log without RESULT lines was accepted"
grep -q "no RESULT hidden lines" err.txt || fail "no message for a log without RESULT lines: $(cat err.txt)"
validation/hiddenTable missing.log > /dev/null 2>&1 && fail "a missing log was accepted"
pass "logs without results are refused"
