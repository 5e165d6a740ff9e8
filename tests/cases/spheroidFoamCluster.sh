#!/bin/bash
# Cell-cell adhesion (bodyAdhesion, dpd::ShellAdhesion) and the cluster
# generator (a list entry of type cluster), on the 40 um capsule of
# tutorials/spheroidBox in its periodic 120 um box, thermal noise on,
# bodyContact { range 0.4 um; strength 5 nN; } throughout (it acts only
# below the adhesion's equilibrium gap):
# - a dimer 0.5 um apart, launched apart at 0.2 mm/s each: with
#   bodyAdhesion { 1e-5 J/m2; gap 0.5 um; width 1 um; cutoff 4 um; } it
#   is caught and pulled together (the centres end more than 0.5 um closer
#   than they started, the cells flattened on each other), and its shells
#   never cross (the smallest gap the log prints > 0; no vertex inside the
#   other at any written time); without the adhesion the same launch moves
#   the cells apart (by more than 0.2 um);
# - a cluster { cells 4; cellDiameter 40 um; gap 0.5 um; }: cells c0-c3,
#   no two closer than the diameter + gap, each with a neighbour at exactly
#   that distance; at rest with the adhesion for 10 ms it holds together:
#   every pair that started within the cut-off stays within it, no shells
#   cross, and its radius of gyration stays within 10 %.
. "$(dirname "$0")/caseTestFunctions"
here="$(cd "$(dirname "$0")" && pwd)"
sp=constant/spheroidProperties
adhesion="bodyAdhesion { energyPerArea 1e-5; gap 5e-7; width 1e-6; cutoff 4e-6; }"

# setUp <case> <bodies> <adhesion entry or empty>
setUp() {
    cd "$1" || exit 1
    foamDictionary -entry centre -remove $sp > /dev/null
    foamDictionary -entry velocity -remove $sp > /dev/null
    printf '\nbodies\n(\n%s\n);\nbodyContact { range 4e-7; strength 5e-9; }\n%s\n' "$2" "$3" >> $sp
    foamDictionary -entry endTime -set 1e-2 system/controlDict > /dev/null
    foamDictionary -entry writePrecision -set 12 system/controlDict > /dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 && spheroidFoam > log.spheroidFoam 2>&1
}
# distance <case> <a> <b> <row>: the centroids' distance in spheroid.dat (row 1 = t = 0)
distance() {
    paste <(grep -v '^#' "$1/postProcessing/spheroid/$2/0/spheroid.dat" | sed -n "$4p") \
          <(grep -v '^#' "$1/postProcessing/spheroid/$3/0/spheroid.dat" | sed -n "$4p") |
        awk '{ n = NF/2; dx = $2 - $(2 + n); dy = $3 - $(3 + n); dz = $4 - $(4 + n); printf "%.9g", sqrt(dx*dx + dy*dy + dz*dz) }'
}
smallestGap() { sed -n 's/.*smallest gap between shells \([^ ]*\) m.*/\1/p' "$1/log.spheroidFoam" | sort -g | head -1; }
overlap() { "$here/shellOverlap.py" "$1" "$2" "$3" | sed -n 's/^max \([0-9]*\) .*/\1/p'; }

dimer="    a { centre (39.75e-6 60e-6 60e-6); velocity (-2e-4 0 0); seed 1; }
    b { centre (80.25e-6 60e-6 60e-6); velocity (2e-4 0 0); seed 2; }"
a=$(copyTutorial spheroidBox spheroidFoamCluster.adhesion)
(setUp "$a" "$dimer" "$adhesion") || fail "dimer with adhesion: the run failed (see $a)"
grep -q "Adhesion between the bodies' shells: 1e-05 J/m2" "$a/log.spheroidFoam" || fail "no adhesion in the log (see $a)"
d0=$(distance "$a" a b 1) d1=$(distance "$a" a b 11)
assertLess "$d1" "$(awk -v a="$d0" 'BEGIN { print a - 5e-7 }')" \
    "with adhesion: the dimer launched apart ends closer (by more than 0.5 um) than it started ($d0 m)"
assertLess 0 "$(smallestGap "$a")" "with adhesion: the smallest gap between the shells at every step"
[ "$(overlap "$a" a b)" = 0 ] || fail "with adhesion: a vertex inside the other shell at a write time"
pass "with adhesion: no vertex of one shell inside the other at any written time"

n=$(copyTutorial spheroidBox spheroidFoamCluster.none)
(setUp "$n" "$dimer" "") || fail "dimer without adhesion: the run failed (see $n)"
d1=$(distance "$n" a b 11)
assertLess "$(awk -v a="$d0" 'BEGIN { print a + 2e-7 }')" "$d1" \
    "without adhesion: the same launch moves the cells apart (by more than 0.2 um)"

cluster="    c { type cluster; cells 4; cellDiameter 40e-6; gap 5e-7; centre (60e-6 60e-6 60e-6); seed 3; }"
c=$(copyTutorial spheroidBox spheroidFoamCluster.cluster)
(setUp "$c" "$cluster" "$adhesion") || fail "cluster: the run failed (see $c)"
grep -q "Spheroids: 4 bodies 4(c0 c1 c2 c3)" "$c/log.spheroidFoam" || fail "cluster: not the bodies c0-c3 (see $c)"
spacing=40.5e-6
for i in 0 1 2 3; do
    nearest=1
    for j in 0 1 2 3; do
        [ $i = $j ] && continue
        d=$(distance "$c" c$i c$j 1)
        awk -v d="$d" -v s=$spacing 'BEGIN { exit !(d >= s*(1 - 1e-9)) }' \
            || fail "cluster: c$i and c$j start $d m apart, closer than $spacing"
        awk -v d="$d" -v s=$spacing 'BEGIN { exit !(d <= s*(1 + 1e-6)) }' && nearest=0
    done
    [ $nearest = 0 ] || fail "cluster: c$i touches no other cell at the start"
done
pass "cluster: 4 cells, no two closer than diameter + gap, each touching another"
for i in 0 1 2 3; do
    for j in 0 1 2 3; do
        [ $i -lt $j ] || continue
        d=$(distance "$c" c$i c$j 1)
        awk -v d="$d" 'BEGIN { exit !(d < 44e-6) }' || continue
        e=$(distance "$c" c$i c$j 11)
        assertLess "$e" 44e-6 "cluster: c$i-c$j, within diameter + cut-off at the start ($d m), after 10 ms"
        [ "$(overlap "$c" c$i c$j)" = 0 ] || fail "cluster: shells c$i and c$j cross at a write time"
    done
done
rg() {  # rg <row>: radius of gyration of the four centroids
    for i in 0 1 2 3; do grep -v '^#' "$c/postProcessing/spheroid/c$i/0/spheroid.dat" | sed -n "$1p"; done |
        awk '{ x += $2; y += $3; z += $4; X[NR] = $2; Y[NR] = $3; Z[NR] = $4 }
             END { x /= NR; y /= NR; z /= NR; for (k = 1; k <= NR; k++) s += (X[k] - x)^2 + (Y[k] - y)^2 + (Z[k] - z)^2; printf "%.9g", sqrt(s/NR) }'
}
r0=$(rg 1) r1=$(rg 11)
assertLess "$(awk -v a="$r0" -v b="$r1" 'BEGIN { d = (b - a)/a; printf "%.4f", d < 0 ? -d : d }')" 0.1 \
    "cluster: radius of gyration $r1 m after 10 ms against $r0 m at the start, relative change"
assertLess 0 "$(smallestGap "$c")" "cluster: the smallest gap between the shells at every step"
