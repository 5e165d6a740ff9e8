#!/bin/bash
# The prestress entry in both solvers (src/dpdCore/prestress.h: the elastic
# references are the shell scaled by 1/(1 + alpha), the volume target the
# shell's own). dpdSpheroidFoam (tutorials/spheroidCompression, the 162-vertex
# shell of Allrun -test, 100 DPD steps):
#  1. prestress 0.05 starts at the given shape: the t = 0 row of spheroid.dat
#     has the area and volume of the unprestressed run, and the global area
#     energy of eq. 13 against the target A/(1 + alpha)^2 (to 1e-7, the
#     precision that the 10 digits of spheroid.dat allow) where that
#     run has none;
#  2. the state records the prestress, and a run stopped at t = 0.002 s and
#     continued ends in the same state, bit for bit, as the uninterrupted one;
#  3. continuing with another prestress is refused, naming the entry.
# spheroidFoam (tutorials/spheroidBox, membraneLaw skalak): prestress 0.05
# runs 10 fluid steps and is recorded in the state; a continuation with
# another prestress is refused. About 10 s.
. "$(dirname "$0")/caseTestFunctions"

setUpCompression() {  # setUpCompression <dir> <prestress>
    cat > "$1/constant/spheroidProperties.test" <<EOT
diameter    80e-6;
d0Model     80;
shape       { numVertices 162; }
load        { force 560e-12; }
prestress   $2;
EOT
    echo "deltaT 4e-5; endTime 0.004; writeInterval 0.002;" > "$1/system/controlDict.test"
}

# stateRecords <state file> <alpha>: the state's prestress is alpha
stateRecords() {
    local v
    v=$(foamDictionary -entry prestress -value "$1" 2>/dev/null) \
        && awk -v v="$v" -v a="$2" 'BEGIN { exit !(v + 0 == a + 0) }'
}

a=$(copyTutorial spheroidCompression spheroidPrestress.A)
b=$(copyTutorial spheroidCompression spheroidPrestress.B)
c=$(copyTutorial spheroidCompression spheroidPrestress.C)
setUpCompression "$a" 0.05 && setUpCompression "$b" 0 && setUpCompression "$c" 0.05
(cd "$a" && dpdSpheroidFoam > log.dpdSpheroidFoam 2>&1) || fail "prestress 0.05 run (see $a)"
(cd "$b" && dpdSpheroidFoam > log.dpdSpheroidFoam 2>&1) || fail "prestress 0 run (see $b)"

# 1. The given shape, under tension
firstRow() { grep -v '^#' "$1/postProcessing/spheroid/0/spheroid.dat" | head -1; }
read -r areaA volA eAreaA < <(firstRow "$a" | awk '{ print $8, $9, $12 }')
read -r areaB volB eAreaB < <(firstRow "$b" | awk '{ print $8, $9, $12 }')
[ -n "$areaA" ] && [ "$areaA" = "$areaB" ] && [ "$volA" = "$volB" ] \
    || fail "t = 0: area/volume $areaA/$volA with prestress, $areaB/$volB without"
pass "t = 0: the area $areaA m^2 and volume $volA m^3 of the given shell"
assertLess "$eAreaB" 1e-30 "t = 0: no global area energy without prestress [J]"
# ka (A - A0)^2 / (2 A0) with A0 = A / (1 + alpha)^2, ka = 6.17e-5 N/m
expected=$(awk -v A="$areaA" 'BEGIN { a0 = A / 1.05^2; printf "%.10g", 6.17e-5 * (A - a0)^2 / (2 * a0) }')
relDev=$(awk -v e="$eAreaA" -v x="$expected" 'BEGIN { d = e / x - 1; print (d < 0 ? -d : d) }')
assertLess "$relDev" 1e-7 "t = 0: global area energy $eAreaA J against ka (A - A0)^2/(2 A0) = $expected J, A0 = A/1.05^2"

# 2. Recorded in the state; exact continuation
stateRecords "$a/0.004/spheroid/state" 0.05 \
    || fail "the state of $a does not record prestress 0.05"
(
    cd "$c" || exit 1
    echo "endTime 0.002;" >> system/controlDict.test
    dpdSpheroidFoam > log.first 2>&1 || exit 1
    echo "endTime 0.004; startFrom latestTime;" >> system/controlDict.test
    dpdSpheroidFoam > log.second 2>&1
) || fail "stopped/continued run (see $c)"
grep -q "Continuing the spheroid from the state at t = 0.002 s" "$c/log.second" \
    || fail "the second run did not continue from t = 0.002 s (see $c/log.second)"
for f in positions velocities forces; do
    cmp -s "$a/0.004/spheroid/$f" "$c/0.004/spheroid/$f" \
        || fail "restart with prestress: 0.004/spheroid/$f differs from the uninterrupted run"
done
pass "prestress recorded in the state; the continued run ends in the same state bit for bit"

# 3. Another prestress on restart
sed -i 's/^prestress   0.05;/prestress   0.1;/' "$c/constant/spheroidProperties.test"
echo "endTime 0.006;" >> "$c/system/controlDict.test"
(cd "$c" && dpdSpheroidFoam > log.third 2>&1) && fail "dpdSpheroidFoam continued with another prestress"
grep -q "Entry 'prestress' = 0.1 .* differs from the prestress 0.05 of the state" "$c/log.third" \
    || fail "no message naming the prestress of the state (see $c/log.third)"
pass "dpdSpheroidFoam refuses to continue with another prestress"

# spheroidFoam
d=$(copyTutorial spheroidBox spheroidPrestress.spheroidFoam)
(
    cd "$d" || exit 1
    foamDictionary -entry membraneLaw -set skalak constant/spheroidProperties >/dev/null
    foamDictionary -entry prestress -add 0.05 constant/spheroidProperties >/dev/null
    foamDictionary -entry endTime -set 1e-3 system/controlDict >/dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 || exit 1
    spheroidFoam > log.first 2>&1
) || fail "spheroidFoam with prestress 0.05 (see $d)"
stateRecords "$d/0.001/spheroid/state" 0.05 \
    || fail "the state of $d does not record prestress 0.05"
(
    cd "$d" || exit 1
    foamDictionary -entry prestress -set 0.1 constant/spheroidProperties >/dev/null
    foamDictionary -entry endTime -set 2e-3 system/controlDict >/dev/null
    spheroidFoam > log.second 2>&1
) && fail "spheroidFoam continued with another prestress"
grep -q "Entry 'prestress' = 0.1 .* differs from the prestress 0.05 of the state" "$d/log.second" \
    || fail "no message naming the prestress of the state (see $d/log.second)"
pass "spheroidFoam runs with prestress 0.05 (skalak), records it, refuses another on restart"
