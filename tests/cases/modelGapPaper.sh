#!/bin/bash
# The paper's situation (tutorials/modelGap/paper, Allrun -test): the
# compression model against flow-through-constriction data made by
# spheroidFoam (the flagship's -test-mesh run, 2 % noise, a 0.1 s clock
# offset), the fluidForces candidate read from the flow model's committed
# run (another seed). The workflow must name fluidForces, find the data's
# clock offset for it, and shrink the gap beyond the noise by at least half;
# the report must carry the passage's phases from the data's centroid.
# Coarse shell only, 6 runs per fit.
. "$(dirname "$0")/caseTestFunctions"

base=$(copyTutorial modelGap modelGap.paper)
command -v spheroidModelGap > /dev/null || fail "spheroidModelGap is not built (./Allwmake)"
cd "$base/paper" || fail "no paper/ in the modelGap tutorial"
./Allrun -test > log.Allrun 2>&1 || fail "Allrun -test failed (see $base/paper/log.Allrun)"
log=log.spheroidModelGap
report=modelGap/report.md
[ -f $report ] || fail "no $report"

first=$(awk '!/^#/ && $1 ~ /^[-+0-9.eE]+$/ { print $1; exit }' data/measured.dat)
assertLess "$(awk -v t="$first" 'BEGIN { d = t - 0.1; print d < 0 ? -d : d }')" 1e-9 \
    "the data's clock starts at the 0.1 s offset ($first s)"

assertNamedAndGapHalved $log fluidForces

# The flow candidate's clock offset: the data's 0.1 s, to half a frame (0.05 s)
offset=$(awk -F'|' '$3 ~ /fluidForces/ { if (match($8, /clock offset [-0-9.e+]+ ms/)) {
    s = substr($8, RSTART, RLENGTH); sub(/clock offset /, "", s); sub(/ ms/, "", s); print s } }' $report)
assertLess "$(awk -v o="$offset" 'BEGIN { d = o - 100; print d < 0 ? -d : d }')" 25.0001 \
    "fluidForces clock offset $offset ms against the data's 100 ms"

for phase in approach entry inside exit
do
    grep -q "^| $phase |" $report || fail "$report has no phase '$phase' (phases from centroidZ)"
done
pass "phases approach, entry, inside, exit from the data's centroid"
