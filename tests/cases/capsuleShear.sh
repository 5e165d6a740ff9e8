#!/bin/bash
# tutorials/capsuleShear, Allrun -test: neo-Hookean capsule, Ca = 0.1,
# viscosity ratio 1, Re = 0.05, coarse resolution (162 vertices, 20^3 cells,
# h = l0 = 0.3 a, peskin4), G t = 3 (300 fluid steps; ~20 s of CPU, ~1-4 min
# wall-clock on the shared machine). Checks, against Ramanujan & Pozrikidis
# (1998) and the tension-free limit:
#  1. early time, G t = 0.1: the membrane is nearly unstressed, so the
#     capsule deforms nearly with the fluid: D12 below the affine value
#     (G t/2)/sqrt(1 + (G t)^2/4) = 0.0499 and above 0.8 of it (R&P: 0.83),
#     inclination theta/pi in (0.2, 0.25] (pi/4 at t = 0+);
#  2. the steady D12 (mean over G t = 2-3) within 10 % of R&P's 0.384 (the
#     issue's criterion; Ca is R&P's, on Es = 3 Gs: see the README);
#  3. the run reaches G t = 3, and the volume (kv = 0: conserved by the flow only) within 2 % of V0.
. "$(dirname "$0")/caseTestFunctions"


d=$(copyTutorial capsuleShear capsuleShear)
(cd "$d" && ./Allrun -test > log.Allrun 2>&1) || true
t="$d/runs/ca0.1-neoHookean-coarse/taylor.dat"
[ -s "$t" ] || { tail -20 "$d/log.Allrun"; fail "Allrun -test made no taylor.dat (see $d)"; }
[ -s "$d/deformation.png" ] || fail "Allrun -test made no deformation.png"
cat "$d/convergence.md"

row() { awk -v g="$1" '!/^#/ && ($1 - g)^2 < 1e-8' "$t"; }
early=$(row 0.1)
[ -n "$early" ] || fail "no shape at G t = 0.1 in $t"
set -- $early
affine=$(awk 'BEGIN { g = 0.1; print (g/2)/sqrt(1 + g*g/4) }')
assertLess "$2" "$affine" "D12(G t = 0.1) below the affine (tension-free) value"
assertLess "$(awk -v a="$affine" 'BEGIN { print 0.8*a }')" "$2" "D12(G t = 0.1) above 0.8 of the affine value"
assertLess "$3" 0.2500001 "theta/pi(G t = 0.1) at most 1/4"
assertLess 0.2 "$3" "theta/pi(G t = 0.1) above 0.2"

last=$(awk '!/^#/ { l = $0 } END { print l }' "$t")
set -- $last
awk -v g="$1" 'BEGIN { exit !(g > 2.99) }' || fail "the run stopped at G t = $1"
steady=$(awk '!/^#/ && $1 >= 2.0 - 1e-9 { s += $2; n++ } END { print s/n }' "$t")
rp=0.384378
err=$(awk -v d="$steady" -v r="$rp" 'BEGIN { e = d/r - 1; print (e < 0 ? -e : e) }')
echo "steady D12 = $steady, R&P 1998 = $rp, |error| = $err"
assertLess "$err" 0.10 "|steady D12/R&P - 1| at Ca = 0.1, coarse"
assertLess "$(awk -v v="$7" 'BEGIN { e = v - 1; print (e < 0 ? -e : e) }')" 0.02 "|V/V0 - 1| at G t = 3"
