#!/bin/bash
# spheroidFoam wall contact: the capsule of tutorials/spheroidBox, 2 um from
# the wall y = 0 of the walled box, launched at it at 2 cm/s (its heavy DPD
# particles carry it there). With wall { range 3 um; strength 1e-9 N; } no
# shell vertex ever reaches the wall (the nearest-wall distance the log
# prints each step stays > 0) and the run goes on; without the wall contact
# the same launch carries the shell through the wall (stopped: outside the
# mesh), so the test would see a contact that does nothing. The sub-grid
# film (wall { lubrication }), on the fluid (the default) with the
# resolved part assumed and measured, and on the membrane (without its
# noise), and on the fluid, measured, to maxGap = 6 um = 2 d_P (more
# vertices in it than to d_P): launched along the wall as well as at it,
# the shell meets the film (vertices with d below the wall cells' d_P =
# 3 um), whose force opposes the sliding at every step, and it slides less
# far than with the contact alone. Every run has the debug switch of
# spheroidWallContact on: each DPD step compares the wall forces, in which
# the vertices still beyond the search radius are not searched again, with
# those of a search of every vertex, and stops on any difference; so does
# the nearest-wall distance the log and wall.dat report each step. About
# 3 min.
. "$(dirname "$0")/caseTestFunctions"

setUp() {  # setUp <case> <wall dict or none> [velocity]
    cd "$1" || exit 1
    cp -r 0.orig 0
    blockMesh -dict system/blockMeshDict.walls > log.blockMesh 2>&1 || exit 1
    sp=constant/spheroidProperties
    foamDictionary -entry centre -set "(60e-6 22e-6 60e-6)" $sp >/dev/null
    foamDictionary -entry velocity -set "${3:-(0 -2e-2 0)}" $sp >/dev/null
    [ "$2" = none ] || foamDictionary -entry wall -set "$2" $sp >/dev/null
    foamDictionary -entry endTime -set 3e-3 system/controlDict >/dev/null
    foamDictionary -entry DebugSwitches -set "{ spheroidWallContact 1; }" system/controlDict >/dev/null
}

w=$(copyTutorial spheroidBox spheroidFoamWall.contact)
(setUp "$w" "{ range 3e-6; strength 1e-9; }" && spheroidFoam > log.spheroidFoam 2>&1) \
    || fail "with wall contact the run failed (see $w)"
grep -v '^#' "$w/postProcessing/spheroid/0/wall.dat" | awk '{ print $2, $3 }' > "$w/wall.dat"
[ "$(wc -l < "$w/wall.dat")" -ge 30 ] || fail "fewer than 30 steps with wall distances"
dmin=$(awk 'NR == 1 || $1 < m { m = $1 } END { print m }' "$w/wall.dat")
nmax=$(awk '$2 > m { m = $2 } END { print m + 0 }' "$w/wall.dat")
echo "with contact: smallest vertex-wall distance $dmin m over $(wc -l < "$w/wall.dat") steps, up to $nmax vertices in range"
assertLess 0 "$dmin" "with contact: the nearest vertex stays inside the fluid (distance > 0)"
assertLess 0 "$nmax" "with contact: vertices came into the contact range"

n=$(copyTutorial spheroidBox spheroidFoamWall.none)
(setUp "$n" none && spheroidFoam > log.spheroidFoam 2>&1) \
    && fail "without wall contact the shell did not cross the wall (see $n): the launch is too weak for this test"
grep -q "outside the mesh" "$n/log.spheroidFoam" || fail "without contact: not stopped outside the mesh (see $n)"
pass "without wall contact the same launch crosses the wall"

# The film: the same contact, the shell launched along x as well
slide="(2e-2 -2e-2 0)"
c=$(copyTutorial spheroidBox spheroidFoamWall.slide)
(setUp "$c" "{ range 3e-6; strength 1e-9; }" "$slide" && spheroidFoam > log.spheroidFoam 2>&1) \
    || fail "sliding, contact only: the run failed (see $c)"
dx() { awk '!/^#/ { if (x0 == "") x0 = $2; x = $2 } END { print x - x0 }' "$1/postProcessing/spheroid/0/spheroid.dat"; }
for variant in fluid:assumed fluid:measured membrane:assumed fluid:measured:6e-06
do
IFS=: read -r on part maxGap <<< "$variant"
l=$(copyTutorial spheroidBox spheroidFoamWall.film.$on.$part${maxGap:+.$maxGap})
# each film takes only its own entries: resolvedPart on the fluid,
# thermalNoise on the membrane (whose resolved part is always assumed)
own="resolvedPart $part;"; [ "$on" = membrane ] && own="thermalNoise false;"
gap=""; [ -n "$maxGap" ] && gap="maxGap $maxGap;"
(setUp "$l" "{ range 3e-6; strength 1e-9; lubrication { actsOn $on; $own $gap } }" "$slide" \
    && spheroidFoam > log.spheroidFoam 2>&1) || fail "sliding with the film on the $on: the run failed (see $l)"
# setup.dat: name value unit
setup=$l/postProcessing/spheroid/0/setup.dat
value() { awk -v k="$1" '$1 == k { print $2 }' "$setup"; }
[ -n "$(value filmViscosity)" ] || fail "film ($on, $part): not set up (no filmViscosity in $setup)"
onFluid=$([ "$on" = fluid ] && echo 1 || echo 0)
echo "film ($on, $part): $(grep -v '^#' "$setup" | grep '^film\|^wallCell' | tr '\n' ' ')"
# mu = rho nu (1000 x 1e-6), minGap = range/10, d_P = h/2 = 3 um on the 6 um cells
awk -v a="$(value filmActsOnFluid)" -v f="$onFluid" -v mu="$(value filmViscosity)" -v g="$(value filmMinGap)" \
    -v d0="$(value wallCellDistanceMin)" -v d1="$(value wallCellDistanceMax)" \
    'BEGIN { ok = (a == f && (mu - 0.001)^2 < 1e-24 && (g - 3e-7)^2 < 1e-28 && (d0 - 3e-6)^2 < 1e-20 && (d1 - 3e-6)^2 < 1e-20)
    exit !ok }' || fail "film ($on, $part): not on the $on with mu = 0.001 Pa s, minGap 3e-07 m, d_P 3e-06 m throughout ($setup)"
pass "film ($on, $part): mu = rho nu, minGap = range/10, d_P = h/2 on every wall face"
# wall.dat: time distance inRange filmForceX Y Z filmVertices
grep -v '^#' "$l/postProcessing/spheroid/0/wall.dat" | awk '{ print $4, $7 }' > "$l/film.dat"
nFilm=$(awk '$2 > m { m = $2 } END { print m + 0 }' "$l/film.dat")
worst=$(awk '$2 > 0 && (w == "" || $1 > w) { w = $1 } END { print (w == "" ? 1 : w) }' "$l/film.dat")
assertLess 0 "$nFilm" "film ($on, $part): shell vertices came into the film (up to $nFilm)"
if [ -n "$maxGap" ]
then
    # the film to maxGap = 2 d_P: the vertices between d_P and maxGap join it
    awk -v g="$(value filmMaxGap)" -v m="$maxGap" 'BEGIN { exit !((g - m)^2 < 1e-24) }' \
        || fail "film ($on, $part, maxGap $maxGap): not set up to maxGap ($setup)"
    assertLess "$nFilmDP" "$nFilm" "film ($on, $part): more vertices in the film to maxGap $maxGap m than to d_P = 3 um (largest counts)"
elif [ "$on:$part" = fluid:measured ]
then
    nFilmDP=$nFilm
fi
assertLess "$worst" 0 "film ($on, $part): its force along x opposes the sliding at every step with vertices in it (largest Fx [N])"
dxFilm=$(dx "$l"); dxDry=$(dx "$c")
echo "centroid x travel: $dxDry m with the contact alone, $dxFilm m with the film on the $on, resolved part $part"
assertLess "$dxFilm" "$dxDry" "film ($on, $part): the shell slides less far along the wall [m]"
done
