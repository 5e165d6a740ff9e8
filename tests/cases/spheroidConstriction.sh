#!/bin/bash
# tutorials/spheroidConstriction, the coupled case, short version
# (`./Allrun -test`: coarse 13k-cell mesh, the full 1940-vertex spheroid
# started on the axis 5 um from the entrance taper's walls, 0.1 s = 50 fluid
# steps of 29 DPD sub-steps), serially and on 2 ranks. Checks:
# - spheroidFoam ran with the spheroid and to the end, on both;
# - no shell vertex outside the channel at any VTK frame or outline row,
#   the walls were reached (smallest clearance below the contact range) and
#   the contact force held the shell off them (clearance above range/4);
# - the volume is held within 1 %;
# - the spheroid moved downstream and deformed;
# - the sub-grid wall film acts on the fluid (vertices in it);
# - impermeable: the enclosed volume changes at below 0.5 % of the flow
#   rate; momentum: the particles' momentum changes by the impulses of the
#   fluid and the walls (momentum.dat) to round-off;
# - serial and 2 ranks give the same mean-strain history.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"

serial=$(copyTutorial spheroidConstriction spheroidConstriction.serial)
parallel=$(copyTutorial spheroidConstriction spheroidConstriction.parallel)

(cd "$serial" && ./Allrun -test > log.Allrun 2>&1) \
    || fail "serial Allrun -test (see $serial/log.Allrun)"
(cd "$parallel" && ./Allrun-parallel -test > log.Allrun 2>&1) \
    || fail "parallel Allrun-parallel -test (see $parallel/log.Allrun)"

range=$(foamDictionary -entry wall/range -value \
    "$serial/constant/spheroidProperties" 2>/dev/null) || fail "no wall/range"

for dir in "$serial" "$parallel"
do
    tag=$(basename "$dir")
    log="$dir/log.spheroidFoam"
    grep -q '^End' "$log" || fail "$tag: spheroidFoam did not finish (see $log)"
    grep -q 'Shell: 1940 vertices' "$log" || fail "$tag: spheroidFoam ran without the spheroid (see $log)"
    dat=$(ls "$dir"/postProcessing/spheroid/*/spheroid.dat 2>/dev/null | head -1)
    [ -f "$dat" ] || fail "$tag: no postProcessing/spheroid/*/spheroid.dat"
    rows=$(awk '!/^#/ && NF' "$dat" | wc -l)
    [ "$rows" -ge 10 ] || fail "$tag: only $rows rows in $dat"
    pass "$tag: spheroidFoam with the 1940-vertex spheroid to the end, $rows rows in spheroid.dat"

    # The checks of Allrun.post (validation/checkSpheroid), from its log
    out=$(cd "$dir" && validation/checkSpheroid 2>&1) \
        || fail "$tag: validation/checkSpheroid failed:
$out"
    v=$(echo "$out" | sed -n 's/.*max |V\/V0 - 1| = \([^ ]*\) .*/\1/p')
    assertLess "$v" 1e-2 "$tag: volume, max |V/V0 - 1|"
    for what in vertices silhouettes
    do
        line=$(echo "$out" | grep "walls ($what")
        n=$(echo "$line" | sed -n 's/.*points, \([0-9]*\) outside.*/\1/p')
        c=$(echo "$line" | sed -n 's/.*smallest clearance \([^ ]*\) m.*/\1/p')
        [ "$n" = 0 ] || fail "$tag: $line"
        pass "$tag: no vertex outside the channel ($what): $line"
    done
    c=$(echo "$out" | grep "walls (vertices" | sed -n 's/.*smallest clearance \([^ ]*\) m.*/\1/p')
    assertLess "$c" "$range" "$tag: the walls were reached: smallest clearance [m] below the contact range"
    # ... and the contact force holds the vertices off the wall (without
    # the `wall` entry the shell comes far nearer)
    assertLess "$(awk -v r="$range" 'BEGIN { print r/4 }')" "$c" \
        "$tag: the wall contact holds the shell off the wall: range/4 [m] < smallest clearance"

    # The sub-grid wall film acts on the fluid where the shell meets the
    # taper's walls (wall { lubrication { actsOn fluid; } })
    grep -q '^Wall film: the momentum sink' "$log" || fail "$tag: no wall film on the fluid (see $log)"
    nFilm=$(sed -n 's/^Spheroid: wall film force .* N on \([0-9]*\) vertices/\1/p' "$log" \
        | awk '$1 > m { m = $1 } END { print m + 0 }')
    assertLess 0 "$nFilm" "$tag: shell vertices in the wall film (up to $nFilm)"

    # Impermeable: the enclosed volume changes at below 0.5 % of the flow
    # rate at every row (volumeRate, the net flux into the membrane)
    Q=$(foamDictionary -entry boundaryField/inlet/volumetricFlowRate -value "$dir/0.orig/U" | awk '{ print $NF }')
    cv=$(sed -n 's/^# column \([0-9]*\): volumeRate .*/\1/p' "$dat")
    [ -n "$cv" ] || fail "$tag: no volumeRate column in $dat"
    rate=$(awk -v c="$cv" -v Q="$Q" '!/^#/ && NF { r = $c < 0 ? -$c : $c; if (r > m) m = r } END { print m/Q }' "$dat")
    assertLess "$rate" 0.005 "$tag: max |volumeRate| / Q"

    # Momentum: over every fluid step the particles' momentum changes by
    # the impulse of the fluid plus that of the walls (momentum.dat), to
    # round-off of the largest impulse
    mom=$(dirname "$dat")/momentum.dat
    [ -s "$mom" ] || fail "$tag: no momentum.dat beside spheroid.dat"
    bal=$(awk '!/^#/ && NF {
            if (n++) for (k = 2; k <= 4; ++k) {
                e = $k - p[k] - $(k + 3) - $(k + 6); e = e < 0 ? -e : e; if (e > m) m = e
                j = ($(k + 3) < 0 ? -$(k + 3) : $(k + 3)) + ($(k + 6) < 0 ? -$(k + 6) : $(k + 6)); if (j > J) J = j
            }
            for (k = 2; k <= 4; ++k) p[k] = $k
        } END { print (J > 0 ? m/J : 1), n }' "$mom")
    read -r bal nmom <<< "$bal"
    [ "$nmom" -ge 50 ] || fail "$tag: only $nmom rows in $mom"
    assertLess "$bal" 1e-9 "$tag: momentum balance of the particles per step / largest impulse"

    # Moved downstream, deformed
    awk '!/^#/ && NF { if (n++ == 0) z0 = $4; z = $4; e = $18 }
         END { printf "%.6e %.6e\n", z - z0, e < 0 ? -e : e }' "$dat" > "$dir/log.motion"
    read -r dz e < "$dir/log.motion"
    assertLess 1e-6 "$dz" "$tag: the centroid moved downstream [m], 1e-6 <"
    assertLess 1e-4 "$e" "$tag: the spheroid deformed, |mean strain| at the end, 1e-4 <"
done

# Serial = parallel: the mean strain (column 18) and the centroid (column 4)
# at the same rows. The DPD side is the same on every rank (every rank holds
# the whole spheroid); the fluid differs by the linear solvers' tolerance
# (p to 1e-9, U to 1e-11), far below what a wrong force exchange across
# ranks gives (a missing spheroid on one rank, a double-counted spread:
# O(1)).
ds=$(ls "$serial"/postProcessing/spheroid/*/spheroid.dat | head -1)
dp=$(ls "$parallel"/postProcessing/spheroid/*/spheroid.dat | head -1)
paste <(awk '!/^#/ && NF' "$ds") <(awk '!/^#/ && NF' "$dp") | awk -v n="$(awk '!/^#/ && NF { print NF; exit }' "$ds")" '
    { if ($1 != $(n + 1)) { bad = 1 }
      d = $18 - $(n + 18); if (d < 0) d = -d; if (d > de) de = d
      a = $18 < 0 ? -$18 : $18; if (a > em) em = a
      d = $4 - $(n + 4); if (d < 0) d = -d; if (d > dz) dz = d; k++ }
    END { printf "%d %.3e %.3e %.3e\n", (bad ? -1 : k), de, em, dz }' > "$serial/log.serialParallel"
read -r k de em dz < "$serial/log.serialParallel"
[ "$k" -gt 0 ] || fail "serial and parallel rows are not at the same times"
rel=$(awk -v d="$de" -v m="$em" 'BEGIN { printf "%.3e", d/m }')
assertLess "$rel" 1e-3 "serial vs 2 ranks ($k rows): max |mean strain difference| / max |mean strain|"
assertLess "$dz" 1e-9 "serial vs 2 ranks: max centroid z difference [m]"
