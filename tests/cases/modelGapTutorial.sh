#!/bin/bash
# tutorials/modelGap as a user runs it: ./Allrun on synthetic data with
# hidden adhesion (the case's model against modelGapSynthetic's data). The
# workflow must name adhesion and at least halve the gap beyond the noise;
# this also checks that the case's constant/spheroidProperties describes
# the same shell as the synthetic data (a 4.2 x lighter shell made it name
# bending rigidity), and that the strength's interval holds the hidden
# value.
. "$(dirname "$0")/caseTestFunctions"

base=$(copyTutorial modelGap modelGap.tutorial)
command -v spheroidModelGap > /dev/null || fail "spheroidModelGap is not built (./Allwmake)"
cd "$base" || exit 1
./Allrun > log.Allrun 2>&1 || fail "Allrun failed (see $base/log.Allrun)"
log=log.spheroidModelGap
assertNamedAndGapHalved $log adhesion
[ -f modelGap/report.md ] && [ -f modelGap/constant/spheroidProperties ] \
    || fail "no modelGap/report.md or modelGap/constant/spheroidProperties"
pass "report and updated dictionary written"
# The strength: a profile-likelihood interval of the named adhesion that
# holds the hidden 60 Pa (modelGapSynthetic's nominal; src/modelGap/profile.h)
line=$(grep -m1 'adhesion.stress profile-likelihood interval' $log) || fail "no strength interval in $log"
read -r lo hi <<< "$(echo "$line" | sed 's/.*interval \[\(open at \)\{0,1\}\([^,]*\), \(open at \)\{0,1\}\([^]]*\)\].*/\2 \4/')"
awk -v l="$lo" -v h="$hi" 'BEGIN { exit !(l <= 60 && 60 <= h) }' \
    || fail "the interval [$lo, $hi] Pa misses the hidden 60 Pa: $line"
grep -q '^### Strength of adhesion' modelGap/report.md || fail "no strength section in the report"
pass "adhesion's interval [$lo, $hi] Pa holds the hidden 60 Pa"
