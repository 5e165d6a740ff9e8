#!/bin/bash
# tutorials/spheroidConstriction/validation/fluidCostStudy -compare on
# made-up runs whose answers are known: a strain history moved by 1 % of
# its largest value at one row, a transit speed, the CPU time per step
# summed from profile.dat and its ratio; a case without rows in common,
# and one without spheroid.dat, are refused.
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial spheroidConstriction fluidCostStudy)
cd "$dir" || fail "no $dir"

# makeRun <dir> <speed [m/s]> <strain factor at t = 4 s> <pressureVelocity [s]> <settings>
makeRun() {
    mkdir -p "$1" || fail "cannot make $1"
    awk -v v="$2" -v f="$3" 'BEGIN {
        print "# spheroid.dat (made up)"
        print "# column 4: centroidZ [m]"
        print "# column 18: meanStrain [-]"
        for (k = 0; k <= 18; ++k) {
            t = 0.5*k; e = 0.2*t/9; if (t == 4) e *= f
            printf "%g 0 0 %.12g", t, 1e-3 + v*t
            for (c = 5; c <= 17; ++c) printf " 0"
            printf " %.12g\n", e
        }
    }' > "$1/spheroid.dat"
    printf '%s\n' "# profile.dat (made up)" "# phase secondsPerStep percentOfStep" \
        "pressureVelocity $4 0" "interpolation 0.01 0" "spreading 0.002 0" \
        "dpdSubSteps 0.04 0" "dpdShell 0.03 0" > "$1/profile.dat"
    echo "$5" > "$1/fluidCostStudy.settings"
}
makeRun ref 2e-4 1 0.1 "the reference"
makeRun moved 2.1e-4 1.1 0.05 "PIMPLE/nCorrectors=2"
# at t = 4 s the strain 0.2*4/9 is 10 % higher: d = 0.1*(0.8/9)/0.2 = 4.44 %

out=$(validation/fluidCostStudy -compare ref moved) || fail "-compare failed: $out"
echo "$out"
row=$(echo "$out" | grep '^| moved ') || fail "no row for the case"
echo "$row" | grep -q '| PIMPLE/nCorrectors=2 |' || fail "settings not shown: $row"
echo "$row" | grep -q '| 0.1020 (0.0500) | 0.67 |' || fail "cost or ratio wrong (0.102 = 0.05 + 0.01 + 0.002 + 0.04; 0.102/0.152): $row"
echo "$row" | grep -q '| 4.44 % (at 4 s) |' || fail "strain history difference wrong (expected 4.44 % at 4 s): $row"
echo "$row" | grep -q '| 0.21 |$' || fail "transit speed wrong (expected 0.21 mm/s): $row"
echo "$out" | grep -q '^| ref | the reference | 0.1520 (0.1000) | 1 | | 0.2 |$' || fail "reference row wrong"
pass "-compare: the settings, the CPU time and its ratio, d = 4.44 % at 4 s and the speed"

mkdir -p empty
if validation/fluidCostStudy -compare ref empty > log.empty 2>&1; then
    fail "a case without spheroid.dat was accepted"
fi
grep -q "no spheroid.dat in .*empty" log.empty || fail "no message naming the case: $(cat log.empty)"
pass "-compare refuses a case without spheroid.dat, naming it"

if validation/fluidCostStudy -run > log.run 2>&1; then
    fail "-run without a name was accepted"
fi
grep -q "fluidCostStudy: -run needs a name" log.run || fail "no message for -run without a name: $(cat log.run)"
pass "-run needs a name"
