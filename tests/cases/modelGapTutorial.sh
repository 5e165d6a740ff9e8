#!/bin/bash
# tutorials/modelGap as a user runs it: ./Allrun on synthetic data with
# hidden adhesion (the case's model against modelGapSynthetic's data). The
# workflow must name adhesion and at least halve the gap beyond the noise;
# this also checks that the case's constant/spheroidProperties describes
# the same shell as the synthetic data (a 4.2 x lighter shell made it name
# bending rigidity). About 1 min on 2 cores.
. "$(dirname "$0")/caseTestFunctions"

base=$(copyTutorial modelGap modelGap.tutorial)
command -v spheroidModelGap > /dev/null || fail "spheroidModelGap is not built (./Allwmake)"
cd "$base" || exit 1
./Allrun > log.Allrun 2>&1 || fail "Allrun failed (see $base/log.Allrun)"
log=log.spheroidModelGap
grep -q "missing effect: adhesion" $log \
    || fail "adhesion not named: $(grep -m1 'round 1 (' $log)"
pass "adhesion named: $(grep -m1 'round 1 (' $log | sed 's/.*: missing/missing/')"
read -r before after <<< "$(modelGapGaps $log)"
assertLess "$after" "$(awk -v b="$before" 'BEGIN { print 0.5*b }')" \
    "gap beyond the noise after (recalibrated $before)"
[ -f modelGap/report.md ] && [ -f modelGap/constant/spheroidProperties ] \
    || fail "no modelGap/report.md or modelGap/constant/spheroidProperties"
pass "report and updated dictionary written"
