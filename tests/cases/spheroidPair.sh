#!/bin/bash
# tutorials/spheroidPair, ./Allrun -test (the coarse mesh, 0.1 s on 2
# ranks): the two bodies lead and trail start on the axis, the trail's
# front 20 um behind the lead's rear; each has its outputs; validation/
# plotPair writes pair.dat with a row per output time, whose gap starts at
# 20 um and stays > 0, and pair.png; the volume of each within 1 %.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial spheroidPair spheroidPair)
(cd "$dir" && ./Allrun -test > log.Allrun 2>&1) || fail "Allrun -test (see $dir/log.Allrun)"
grep -q "Spheroids: 2 bodies 2(lead trail)" "$dir/log.spheroidFoam" || fail "not the bodies lead and trail"
for b in lead trail; do
    [ -s "$dir/postProcessing/spheroid/$b/0/spheroid.dat" ] || fail "no spheroid.dat of $b"
    v=$(awk '!/^#/ && NF { if (v0 == "") v0 = $9; d = $9/v0 - 1; d = d < 0 ? -d : d; if (d > m) m = d } END { printf "%.3e", m }' \
        "$dir/postProcessing/spheroid/$b/0/spheroid.dat")
    assertLess "$v" 1e-2 "$b: max |V/V0 - 1|"
done
rows=$(grep -vc '^#' "$dir/validation/pair.dat")
[ "$rows" -ge 10 ] || fail "pair.dat has $rows rows, 11 expected (0 to 0.1 s every 0.01 s)"
g0=$(awk '!/^#/ { print $4; exit }' "$dir/validation/pair.dat")
assertLess "$(awk -v g="$g0" 'BEGIN { d = g/20e-6 - 1; printf "%.3e", d < 0 ? -d : d }')" 0.05 \
    "the gap at t = 0 ($g0 m) vs the 20 um of Allrun, relative"
gmin=$(awk '!/^#/ { if (m == "" || $4 < m) m = $4 } END { print m }' "$dir/validation/pair.dat")
assertLess 0 "$gmin" "the gap along the axis stays > 0"
[ -s "$dir/pair.png" ] || fail "no pair.png"
pass "pair.dat and pair.png written"
