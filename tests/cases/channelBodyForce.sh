#!/bin/bash
# spheroidFoam's body-force term on the plane channel: the steady profile
# matches the analytical Poiseuille profile, serially and on 2 ranks
# (decomposePar across the channel), and the two runs agree.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"

serial=$(copyTutorial channelBodyForce channelBodyForce.serial)
parallel=$(copyTutorial channelBodyForce channelBodyForce.parallel)

(cd "$serial" && ./Allrun > log.Allrun 2>&1) || fail "serial Allrun (see $serial)"
(cd "$parallel" && ./Allrun-parallel > log.Allrun 2>&1) || fail "parallel Allrun (see $parallel)"

for dir in "$serial" "$parallel"; do
    grep -q "^End" "$dir/log.spheroidFoam" || fail "spheroidFoam did not finish in $dir"
    err=$(sed -n 's/.*u_max = //p' "$dir/log.Allrun")
    [ -n "$err" ] || fail "no comparison in $dir/log.Allrun"
    # second-order FV with 40 cells: the error is (dy/h)^2 = 6.25e-4
    assertLess "$err" 1e-3 "$(basename "$dir"): max error against analytical / u_max"
done

[ -d "$parallel/processor1" ] || fail "the parallel run was not decomposed"
diff=$(paste "$serial/validation/profile.dat" "$parallel/validation/profile.dat" \
    | awk '{ d = $2 - $5; if (d < 0) d = -d; if (d > m) m = d; if ($3 > u) u = $3 }
           END { printf "%.3e", m/u }')
# linear solvers converge to 1e-10 (p) and 1e-12 (U)
assertLess "$diff" 1e-6 "serial vs 2-rank profile, max difference / u_max"
