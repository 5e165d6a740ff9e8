#!/bin/bash
# tutorials/modelGap/validation/namingGrid on made-up verdicts whose matrix
# is known: -matrix counts each RESULT line once in its row (the hidden
# effect) and column (the verdict, ambiguous and none included) and gives
# the share named right and the false alarms, and the strength intervals
# that hold the truth; -run calls modelGapSynthetic
# hidden once per missing cell of the grid (here a stand-in that answers
# from its arguments), skips the cells already in the results file and
# those beyond a candidate's bounds, and refuses an unknown grid entry.
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial modelGap namingGrid)
cd "$dir" || fail "no $dir"

cat > made-up.txt <<'EOF'
RESULT hidden prestress strength 0.4 seed 13 named ambiguous between membraneViscosity,prestress gap beyond the known noise 1 -> 1 ratio 1; RMSE 1 -> 1 ratio 1
RESULT hidden prestress strength 1 seed 13 named prestress gap beyond the known noise 1 -> 0.3 ratio 0.3; RMSE 1 -> 0.3 ratio 0.3; interval 0.5 2 open 00 truth 1 covered yes noise 0.02 vertices 1282
RESULT hidden prestress strength 2.5 seed 13 named prestress gap beyond the known noise 1 -> 0.3 ratio 0.3; RMSE 1 -> 0.3 ratio 0.3; interval 0.5 2 open 01 truth 2.5 covered no
RESULT hidden adhesion strength 1 seed 13 named none gap beyond the known noise 1 -> 1 ratio 1; RMSE 1 -> 1 ratio 1
RESULT hidden none strength 1 seed 16 named bendingRigidity gap beyond the known noise 1 -> 1 ratio 1; RMSE 1 -> 1 ratio 1
RESULT hidden none strength 1 seed 26 named none gap beyond the known noise 1 -> 1 ratio 1; RMSE 1 -> 1 ratio 1
EOF
out=$(validation/namingGrid -matrix made-up.txt) || fail "-matrix failed: $out"
echo "$out"
echo "$out" | grep -q '^| prestress | 2 | 0 | 0 | 1 | 0 |$' \
    || fail "prestress row: 2 named right, 1 ambiguous"
echo "$out" | grep -q '^| adhesion | 0 | 0 | 1 | 0 | 0 |$' || fail "adhesion row: 1 none"
echo "$out" | grep -q '^| none | 0 | 0 | 1 | 0 | 1 |$' || fail "none row: 1 none, 1 false alarm"
echo "$out" | grep -q 'x0.4: ambiguous; x1: prestress; x2.5: prestress | 2 of 3' \
    || fail "prestress by strength"
echo "$out" | grep -q '^Named right: 3 of 6 (50 %); false alarms in no-effect data: 1 of 2$' \
    || fail "the summary line"
echo "$out" | grep -q 'x2.5: prestress | 2 of 3 | 1 of 2 (1) |$' || fail "prestress intervals"
echo "$out" | grep -q '^Strength intervals .*: 1 of 2 hold the truth; 1 of them closed at both ends$' \
    || fail "the intervals' line"
echo "$out" | grep -q '^| prestress | 2.5 |  |  | \[0.5, open at 2\] | 2.5 | no |$' || fail "an interval's row"
echo "$out" | grep -q '^| prestress | 1 | 0.02 | 1282 | \[0.5, 2\] | 1 | yes |$' || fail "an interval's row"
pass "-matrix counts the made-up verdicts and intervals"

# A stand-in for modelGapSynthetic: names the hidden effect at strength 1,
# calls the others ambiguous; counts its calls
mkdir -p bin
cat > bin/modelGapSynthetic <<'EOF'
#!/bin/bash
e=$2; s=1; seed=0
while [ $# -gt 0 ]; do case $1 in -strength) s=$2;; -seed) seed=$2;; esac; shift; done
echo call >> "$(dirname "$0")/calls"
[ "$s" = 9 ] && { echo "strength 9 gives x = 99, outside its bounds (0 1)" >&2; exit 2; }
[ "$s" = 1 ] && n=$e || n=ambiguous
echo "RESULT hidden $e strength $s seed $seed named $n gap beyond the known noise 1 -> 0.5 ratio 0.5; RMSE 1 -> 0.5 ratio 0.5"
EOF
chmod +x bin/modelGapSynthetic
PATH=$PWD/bin:$PATH validation/namingGrid -run grid.txt effects="prestress none" \
    strengths="0.4 1" seeds="5" > log.run1 2>&1 || { cat log.run1; fail "-run failed"; }
[ "$(wc -l < bin/calls)" -eq 3 ] || fail "3 cells (prestress x0.4, x1; none) expected, $(wc -l < bin/calls) run"
grep -q '^Named right: 2 of 3' log.run1 || { cat log.run1; fail "-run's matrix"; }
PATH=$PWD/bin:$PATH validation/namingGrid -run grid.txt effects="prestress none" \
    strengths="0.4 1 2.5" seeds="5" > log.run2 2>&1 || { cat log.run2; fail "second -run failed"; }
[ "$(wc -l < bin/calls)" -eq 4 ] || fail "the second -run should run only the new cell x2.5"
grep -q '^Named right: 2 of 4' log.run2 || { cat log.run2; fail "second -run's matrix"; }
pass "-run runs each missing cell once and resumes"

PATH=$PWD/bin:$PATH validation/namingGrid -run grid.txt effects="prestress" \
    strengths="9 1" seeds="5" > log.run3 2>&1 || { cat log.run3; fail "a cell beyond the bounds stopped the grid"; }
grep -q '^Skipped: 1 cells' log.run3 || { cat log.run3; fail "the skipped cell is not counted"; }
grep -q '^Named right: 2 of 4' log.run3 || { cat log.run3; fail "the skipped cell entered the matrix"; }
pass "a strength beyond the candidate's bounds is skipped and counted"

if validation/namingGrid -run grid.txt strenghts="1" > log.bad 2>&1; then
    fail "a misspelt entry was accepted"
fi
grep -q "unknown entry 'strenghts=1'" log.bad || { cat log.bad; fail "the message names the entry"; }
pass "an unknown entry is refused, naming it"
