#!/bin/bash
# dpdSpheroidFoam (tutorials/spheroidCompression, Allrun -test: 80 um shell,
# 162 vertices, 126 core particles, 0.3 s = 7500 DPD steps):
#  1. reproducibility: two runs with the same seed write identical rows of
#     spheroid.dat and identical states;
#  2. exact restart: a run stopped at the intermediate write t = 0.1 s and
#     continued with startFrom latestTime ends in the same state, bit for
#     bit (positions, velocities, forces, step), with the same rows of
#     spheroid.dat, as the uninterrupted run; the VTK series lists every
#     write time once.
. "$(dirname "$0")/caseTestFunctions"

a=$(copyTutorial spheroidCompression spheroidCompression.restartA)
b=$(copyTutorial spheroidCompression spheroidCompression.restartB)
c=$(copyTutorial spheroidCompression spheroidCompression.restartC)

(cd "$a" && ./Allrun -test > log.Allrun 2>&1) || fail "Allrun -test (see $a)"
(cd "$b" && ./Allrun -test > log.Allrun 2>&1) || fail "Allrun -test (see $b)"
for f in fig5-outline.png fig6-strain.png fig7-shapes.png; do
    [ -s "$a/$f" ] || fail "Allrun -test made no $f"
done
pass "Allrun -test ran and made the three figures"

rows() { cat "$@" | grep -v '^#'; }
last="0.3"
[ -f "$a/$last/spheroid/positions" ] || fail "no state at t = $last s in $a"

# 1. Same seed, same run
rows "$a"/postProcessing/spheroid/0/spheroid.dat > "$a/rows.dat"
rows "$b"/postProcessing/spheroid/0/spheroid.dat > "$b/rows.dat"
[ "$(wc -l < "$a/rows.dat")" -ge 7 ] || fail "spheroid.dat has fewer than 7 rows"
cmp -s "$a/rows.dat" "$b/rows.dat" || fail "two runs with the same seed differ (spheroid.dat)"
for f in positions velocities forces; do
    cmp -s "$a/$last/spheroid/$f" "$b/$last/spheroid/$f" \
        || fail "two runs with the same seed differ ($last/spheroid/$f)"
done
pass "same seed: identical spheroid.dat ($(wc -l < "$a/rows.dat") rows) and final state"

# 2. Stop at t = 0.1 s, continue from the latest time to 0.3 s
(
    cd "$c" || exit 1
    cp "$a/system/controlDict.test" "$a/constant/spheroidProperties.test" . || exit 1
    mv controlDict.test system/ && mv spheroidProperties.test constant/
    echo "endTime 0.1;" >> system/controlDict.test
    dpdSpheroidFoam > log.first 2>&1 || exit 1
    echo "endTime $last; startFrom latestTime;" >> system/controlDict.test
    dpdSpheroidFoam > log.second 2>&1 || exit 1
) || fail "stopped/continued run failed (see $c)"
grep -q "Continuing the spheroid from the state at t = 0.1 s" "$c/log.second" \
    || fail "the second run did not continue from t = 0.1 s (see $c/log.second)"

for f in positions velocities forces; do
    cmp -s "$a/$last/spheroid/$f" "$c/$last/spheroid/$f" \
        || fail "restart: $last/spheroid/$f differs from the uninterrupted run"
done
stepA=$(foamDictionary -entry step -value "$a/$last/spheroid/state")
stepC=$(foamDictionary -entry step -value "$c/$last/spheroid/state")
[ "$stepA" = "$stepC" ] && [ "$stepA" = 7500 ] || fail "restart: step $stepC, expected $stepA = 7500"
rows "$c"/postProcessing/spheroid/0/spheroid.dat "$c"/postProcessing/spheroid/0.1/spheroid.dat \
    > "$c/rows.dat"
cmp -s "$a/rows.dat" "$c/rows.dat" || fail "restart: spheroid.dat rows differ from the uninterrupted run"
pass "restart at t = 0.1 s: positions, velocities, forces bit for bit, step $stepC, spheroid.dat rows identical"

nSeries=$(grep -c '"name"' "$c/VTK/spheroid.vtp.series")
[ "$nSeries" = 4 ] || fail "restart: VTK series lists $nSeries files, expected 4 (t = 0, 0.1, 0.2, 0.3)"
for t in 0 2500 5000 7500; do
    grep -q "spheroid_$t.vtp" "$c/VTK/spheroid.vtp.series" && [ -s "$c/VTK/spheroid_$t.vtp" ] \
        || fail "restart: VTK/spheroid_$t.vtp missing"
done
pass "restart: VTK series of 4 files"
