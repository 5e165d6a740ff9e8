#!/bin/bash
# tutorials/spheroidConstriction on its coarse `-test` mesh (13k hexahedra),
# ./Allrun-bareFlow -test [-parallel]:
# - gmsh -> gmshToFoam -> checkMesh pass; patches inlet, outlet (patch) and
#   walls (wall) with the analytical areas; every point inside the channel;
#   the mesh volume equals the channel volume;
# - the bare flow: inflow = outflow and the flux through the constriction
#   = the prescribed flow rate; the upstream profile against the
#   rectangular-duct series; serial and 2 ranks agree;
# - changing one channelDict entry (constrictionWidth) changes the mesh
#   accordingly; an unknown entry is refused.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"

serial=$(copyTutorial spheroidConstriction constrictionMesh.serial)
parallel=$(copyTutorial spheroidConstriction constrictionMesh.parallel)
changed=$(copyTutorial spheroidConstriction constrictionMesh.changed)

(cd "$serial" && ./Allrun-bareFlow -test > log.Allrun 2>&1) \
    || fail "serial Allrun-bareFlow -test (see $serial)"
(cd "$parallel" && ./Allrun-bareFlow -test -parallel > log.Allrun 2>&1) \
    || fail "parallel Allrun-bareFlow -test -parallel (see $parallel)"


# Channel dimensions [m] from a case's channelDict (um) and channelGeometry
dims() {
    local d="$1/system/channelDict" g="$1/constant/channelGeometry" k v
    for k in upstreamWidth upstreamHeight constrictionWidth constrictionHeight \
             downstreamWidth downstreamHeight
    do
        v=$(foamDictionary -entry $k -value "$d") || fail "$d: no $k"
        printf ' -v %s=%s' "$k" "$(awk -v v="$v" 'BEGIN { printf "%.12g", v*1e-6 }')"
    done
    for k in zEntranceTaper zConstrictionStart zConstrictionEnd zExitTaper zOutlet
    do
        v=$(foamDictionary -entry $k -value "$g") || fail "$g: no $k"
        printf ' -v %s=%s' "$k" "$v"
    done
}

# Analytical volume and wall area of the channel (awk, with dims)
geometryAwk='
    function trapWall(W1, H1, W2, H2, L) {   # side area of a linear taper
        return (H1 + H2)*sqrt(L*L + (W1 - W2)^2/4) + (W1 + W2)*sqrt(L*L + (H1 - H2)^2/4)
    }
    function taperVol(W1, H1, W2, H2, L) {   # Simpson: exact for A(z) quadratic
        return L/6*(W1*H1 + W2*H2 + (W1 + W2)*(H1 + H2))
    }
    BEGIN {
        Lu = zEntranceTaper; Lt1 = zConstrictionStart - zEntranceTaper
        Lc = zConstrictionEnd - zConstrictionStart; Lt2 = zExitTaper - zConstrictionEnd
        Ld = zOutlet - zExitTaper
        Wu = upstreamWidth; Hu = upstreamHeight; Wc = constrictionWidth
        Hc = constrictionHeight; Wd = downstreamWidth; Hd = downstreamHeight
        volume = Wu*Hu*Lu + taperVol(Wu, Hu, Wc, Hc, Lt1) + Wc*Hc*Lc \
            + taperVol(Wc, Hc, Wd, Hd, Lt2) + Wd*Hd*Ld
        wallArea = 2*(Wu + Hu)*Lu + trapWall(Wu, Hu, Wc, Hc, Lt1) + 2*(Wc + Hc)*Lc \
            + trapWall(Wc, Hc, Wd, Hd, Lt2) + 2*(Wd + Hd)*Ld
        inletArea = Wu*Hu; outletArea = Wd*Hd; wallsArea = wallArea
    }'

# Half-width of the channel at z (piecewise linear), for the point check
halfWidthAwk='
    function lerp(z, z1, z2, v1, v2) { return v1 + (v2 - v1)*(z - z1)/(z2 - z1) }
    function half(z, u, c, d) {
        if (z <= zEntranceTaper) return u/2
        if (z <= zConstrictionStart) return lerp(z, zEntranceTaper, zConstrictionStart, u/2, c/2)
        if (z <= zConstrictionEnd) return c/2
        if (z <= zExitTaper) return lerp(z, zConstrictionEnd, zExitTaper, c/2, d/2)
        return d/2
    }'

# relDiff <a> <b>: |a - b|/|b|
relDiff() { awk -v a="$1" -v b="$2" 'BEGIN { d = (a - b)/b; printf "%.3e", d < 0 ? -d : d }'; }

# checkMesh, patches, areas, points and volume of the mesh in case $1
checkChannelMesh() {
    local dir="$1" tag="$2" args p t a expect f
    args=$(dims "$dir") || exit 1
    grep -q '^Mesh OK' "$dir/log.checkMesh" || fail "$tag: checkMesh failed"
    ! grep -qi 'failed' "$dir/log.checkMesh" || fail "$tag: checkMesh reports a failed check"
    pass "$tag: checkMesh: Mesh OK, no failed checks"

    for p in inlet:patch outlet:patch walls:wall
    do
        t=$(foamDictionary -entry "entry0/${p%%:*}/type" -value \
            "$dir/constant/polyMesh/boundary" 2>/dev/null) \
            || fail "$tag: no patch ${p%%:*}"
        [ "$t" = "${p#*:}" ] || fail "$tag: patch ${p%%:*} is of type $t, not ${p#*:}"
        pass "$tag: patch ${p%%:*} of type $t"
    done
    [ "$(foamDictionary -entry entry0 -keywords "$dir/constant/polyMesh/boundary" | wc -l)" = 3 ] \
        || fail "$tag: more patches than inlet, outlet, walls"

    # Patch areas from surfaceFieldValue. The walls are planar and so are
    # the faces: the mesh represents them exactly, 1e-9 is round-off.
    [ -d "$dir/0" ] || cp -r "$dir/0.orig" "$dir/0"
    for p in inlet outlet walls
    do
        (cd "$dir" && postProcess -func "patchIntegrate(name=$p,p)" -time 0 \
            > "log.area.$p" 2>&1) || fail "$tag: postProcess area of $p"
        f=$(ls "$dir/postProcessing/patchIntegrate(name=$p,p)"/*/surfaceFieldValue.dat | head -1)
        a=$(sed -n 's/^# Area *: *//p' "$f")
        [ -n "$a" ] || fail "$tag: no area of $p"
        # shellcheck disable=SC2086
        expect=$(awk $args "$geometryAwk"' BEGIN { printf "%.12g", '"$p"'Area }')
        assertLess "$(relDiff "$a" "$expect")" 1e-9 \
            "$tag: area of $p ($a m2, analytical $expect m2), relative difference"
    done

    # Volume
    a=$(sed -n 's/.*Total volume = \([-0-9.e+]*\)\. .*/\1/p' "$dir/log.checkMesh")
    # shellcheck disable=SC2086
    expect=$(awk $args "$geometryAwk"' BEGIN { printf "%.12g", volume }')
    assertLess "$(relDiff "$a" "$expect")" 1e-9 \
        "$tag: mesh volume ($a m3, analytical $expect m3), relative difference"

    # (the points file is ascii: writeFormat of system/controlDict; a binary
    # file gives 0 points below and fails)
    # Every point inside the channel (1e-12 m: round-off of um -> m); the
    # points in the constriction reach its half-widths
    # shellcheck disable=SC2086
    awk $args "$halfWidthAwk"'
        /^\(.*\)$/ {
            gsub(/[()]/, ""); x = $1; y = $2; z = $3; n++
            if (x < 0) x = -x; if (y < 0) y = -y
            if (z < -1e-12 || z > zOutlet + 1e-12 \
             || x > half(z, upstreamWidth, constrictionWidth, downstreamWidth) + 1e-12 \
             || y > half(z, upstreamHeight, constrictionHeight, downstreamHeight) + 1e-12) bad++
            if (z > zConstrictionStart + 1e-9 && z < zConstrictionEnd - 1e-9) {
                if (x > cx) cx = x; if (y > cy) cy = y
            }
        }
        END {
            printf "%d points, %d outside the channel; in the constriction max |x| %.9g m, max |y| %.9g m\n", \
                n, bad, cx, cy
            exit !(n > 0 && bad == 0 && (cx - constrictionWidth/2)^2 < 1e-24 \
                   && (cy - constrictionHeight/2)^2 < 1e-24)
        }' "$dir/constant/polyMesh/points" > "$dir/log.pointCheck" \
        || fail "$tag: points: $(cat "$dir/log.pointCheck")"
    pass "$tag: $(cat "$dir/log.pointCheck")"
}

checkChannelMesh "$serial" "coarse mesh"


# The bare flow (in the sub-case bareFlow/ of Allrun-bareFlow)
for dir in "$serial" "$parallel"; do
    tag=$(basename "$dir")
    grep -q "^End" "$dir/bareFlow/log.spheroidFoam" || fail "spheroidFoam did not finish in $dir/bareFlow"
    line=$(grep 'Q_out - Q_in' "$dir/log.Allrun") || fail "$tag: no flow rates in log.Allrun"
    # linear solvers: p to 1e-11 (pFinal, relTol 0)
    assertLess "$(echo "$line" | sed 's/.*|Q_out - Q_in|\/Q_in = //')" 1e-6 \
        "$tag: |Q_out - Q_in|/Q_in"
    assertLess "$(echo "$line" | sed 's/.*max |Q_plane - Q|\/Q = \([^,]*\),.*/\1/')" 1e-6 \
        "$tag: planes across the channel incl. constriction entry/exit, max |Q_plane - Q|/Q"
    err=$(sed -n 's/.*max |u - u_exact|\/u_centre = //p' "$dir/log.Allrun")
    [ -n "$err" ] || fail "$tag: no profile comparison in log.Allrun"
    # The coarse -test mesh: the README's mesh study shows the error
    # falling like the square of the wall-cell size, and the -test mesh's
    # error (tutorials/spheroidConstriction/doc/) is below 5 % of u_centre;
    # slip walls, a plug or undeveloped profile or a wrong section move it
    # by far more.
    assertLess "$err" 5e-2 "$tag: upstream profile vs duct series, max |u - u_exact|/u_centre"
done
diff=$(paste "$serial/bareFlow/validation/profileX.dat" "$parallel/bareFlow/validation/profileX.dat" \
    | awk '{ d = $2 - $5; if (d < 0) d = -d; if (d > m) m = d; if ($3 > u) u = $3 }
           END { printf "%.3e", m/u }')
[ -d "$parallel/bareFlow/processor1" ] || fail "the parallel run was not decomposed"
assertLess "$diff" 1e-6 "serial vs 2-rank profile, max difference / u_max"


# One entry changed: a wider constriction (250 um instead of 200 um)
foamDictionary "$changed/system/channelDict" -entry constrictionWidth -set 250 \
    > /dev/null || fail "cannot set constrictionWidth"
(cd "$changed" && ./Allmesh -test > log.Allmesh 2>&1) || fail "Allmesh with constrictionWidth 250 (see $changed)"
w=$(foamDictionary -entry constrictionHalfWidth -value "$changed/constant/channelGeometry")
assertLess "$(relDiff "$w" 125e-6)" 1e-12 \
    "constrictionWidth 250 um: constrictionHalfWidth $w m vs 125 um, relative difference"
checkChannelMesh "$changed" "constrictionWidth 250"
v1=$(sed -n 's/.*Total volume = \([-0-9.e+]*\)\. .*/\1/p' "$serial/log.checkMesh")
v2=$(sed -n 's/.*Total volume = \([-0-9.e+]*\)\. .*/\1/p' "$changed/log.checkMesh")
awk -v a="$v1" -v b="$v2" 'BEGIN { exit !(b > a) }' || fail "the wider constriction did not add volume"
pass "the wider constriction adds volume: $v1 -> $v2 m3"

# A misspelt entry is refused, naming it
echo "constrictonWidth 250;" >> "$changed/system/channelDict"
if (cd "$changed" && ./Allmesh -test > log.Allmesh.typo 2>&1); then
    fail "Allmesh accepted the unknown entry constrictonWidth"
fi
grep -q "unknown entry 'constrictonWidth'" "$changed/log.Allmesh.typo" \
    || fail "Allmesh did not name the unknown entry (see $changed/log.Allmesh.typo)"
pass "an unknown channelDict entry is refused: $(grep -o "unknown entry '[^']*'" "$changed/log.Allmesh.typo")"

# The defaults of the .geo (used when it runs alone) equal channelDict's
geo="$SPHEROIDFOAM_DIR/tutorials/spheroidConstriction/geometry/constriction.geo"
dict="$SPHEROIDFOAM_DIR/tutorials/spheroidConstriction/system/channelDict"
n=0
while read -r key value
do
    d=$(foamDictionary -entry "$key" -value "$dict") || fail "$dict: no entry $key (a parameter of the .geo)"
    awk -v a="$value" -v b="$d" 'BEGIN { exit !(a == b) }' \
        || fail "the .geo default of $key is $value, channelDict says $d"
    n=$((n + 1))
done < <(sed -n 's/^ *If *( *! *Exists( *\([A-Za-z0-9_]*\) *) *) *[A-Za-z0-9_]* *= *\([-0-9.e+]*\);.*/\1 \2/p' "$geo")
[ "$n" -ge 19 ] || fail "found only $n parameters in $geo"
pass "the $n defaults of constriction.geo equal system/channelDict"
