#!/bin/bash
# tutorials/deviceFromCAD, ./Allrun -test (coarse meshes, 10 steps of each
# run): the device of geometry/makeDevice from its STEP and its STL file
# through bin/spheroidChannelFromCAD, the bare flow and the spheroid:
# - both meshes: checkMesh passes; patches inlet, outlet (patch) and walls
#   (wall), nothing else; the patch areas and the volume of each mesh
#   within geometryTolerance (1 %) of the CAD's (constant/deviceGeometry);
#   the CAD's own figures against the analytical ones of makeDevice's
#   outline (inlet 600 x 400 um, the volume of the extruded outline); the
#   narrowest passage found is constriction 1 (200 um);
# - 0/U: flowRateInletVelocity with extrapolateProfile, channelDict's rate;
# - the bare flow: |Q_out - Q_in|/Q_in < 1e-6, Q_in = flowRate;
# - the spheroid ran, moved downstream and kept its volume (1 %).
# - pressureDrop instead of flowRate: 0/p = dp/rho at the inlet, 0 at the
#   outlet; the bare flow conserves mass, and is linear in the drop.
. "$(dirname "$0")/caseTestFunctions"

dir=$(copyTutorial deviceFromCAD deviceFromCAD)
(cd "$dir" && ./Allrun -test > log.Allrun 2>&1) || fail "Allrun -test (see $dir/log.Allrun)"

# mesh and CAD figures of a row "<name> { mesh <m>; cad <c>; ... }" of
# constant/deviceGeometry, at full precision (foamDictionary prints 6 digits)
figures() { sed -n "s/^$2 *{ *mesh *\([^;]*\); *cad *\([^;]*\);.*/\1 \2/p" "$1"; }
relDiff() { awk -v a="$1" -v b="$2" 'BEGIN { d = (a - b)/b; printf "%.3e", d < 0 ? -d : d }'; }

# Analytical figures of the device (geometry/makeDevice, mm -> m): the
# outline is leg 1 (0.6 x 1.7 mm less two 45-deg tapers of 0.2 mm and the
# 0.4 mm constriction of width 0.2 mm), the quarter annulus of radii 0.3 and
# 0.9 mm, leg 2 (0.6 x 1.75 mm less tapers of 0.175 mm and the 0.4 mm
# constriction of width 0.25 mm); height 0.4 mm
volume=$(awk 'BEGIN {
    leg1 = 0.6*1.7 - 4*0.2^2/2 - 2*0.2*0.4
    bend = atan2(1, 1)*(0.9^2 - 0.3^2)
    leg2 = 0.6*1.75 - 4*0.175^2/2 - 2*0.175*0.4
    printf "%.12g", (leg1 + bend + leg2)*0.4*1e-9 }')
inletArea=2.4e-07

for case in "$dir" "$dir/fromSTL"; do
    tag=$(basename "$case"); [ "$tag" = fromSTL ] || tag=fromSTEP
    g="$case/constant/deviceGeometry"
    grep -q '^Mesh OK' "$case/log.checkMesh" || fail "$tag: checkMesh failed"
    ! grep -qi 'failed' "$case/log.checkMesh" || fail "$tag: checkMesh reports a failed check"
    pass "$tag: checkMesh: Mesh OK, no failed checks"
    for p in inlet:patch outlet:patch walls:wall; do
        t=$(foamDictionary -entry "entry0/${p%%:*}/type" -value "$case/constant/polyMesh/boundary" 2>/dev/null) \
            || fail "$tag: no patch ${p%%:*}"
        [ "$t" = "${p#*:}" ] || fail "$tag: patch ${p%%:*} is of type $t, not ${p#*:}"
    done
    [ "$(foamDictionary -entry entry0 -keywords "$case/constant/polyMesh/boundary" | wc -l)" = 3 ] \
        || fail "$tag: more patches than inlet, outlet, walls"
    pass "$tag: patches inlet, outlet (patch), walls (wall)"
    tol=$(foamDictionary -entry geometryTolerance -value "$g") || fail "$tag: no $g"
    assertLess "$(relDiff "$tol" 0.01)" 1e-12 "$tag: geometryTolerance is the documented 1 %"
    for p in inlet outlet walls volume; do
        read -r m c <<< "$(figures "$g" $p)"
        [ -n "$c" ] || fail "$tag: no $p in $g"
        assertLess "$(relDiff "$m" "$c")" "$tol" "$tag: $p of the mesh ($m) vs the CAD ($c), relative"
    done
    # The CAD's figures themselves: exact for the STEP; the STL is faceted:
    # its arcs are chords of at most 3 degrees (makeDevice), so the quarter
    # annulus of the bend, a quarter of the volume, loses at most
    # theta^2/6 = 4.6e-4 of its area: 1.2e-4 of the volume
    read -r m c <<< "$(figures "$g" volume)"
    lim=1e-6; [ "$tag" = fromSTL ] && lim=2e-4
    assertLess "$(relDiff "$c" "$volume")" $lim "$tag: CAD volume $c vs the analytical $volume m3"
    for p in inlet outlet; do
        read -r m c <<< "$(figures "$g" $p)"
        assertLess "$(relDiff "$c" $inletArea)" 1e-6 "$tag: CAD $p area $c vs 600 x 400 um"
    done
    w=$(sed -n 's/^narrowestPassage *\([^;]*\);/\1/p' "$g")
    assertLess "$(relDiff "$w" 200e-6)" 1e-3 "$tag: narrowest passage $w m vs constriction 1 (200 um)"
done

# 0/U from channelDict's flowRate
q=$(foamDictionary -entry flowRate -value "$dir/system/channelDict")
[ "$(foamDictionary -entry boundaryField/inlet/type -value "$dir/0/U")" = flowRateInletVelocity ] \
    || fail "0/U: inlet not flowRateInletVelocity"
[ "$(foamDictionary -entry boundaryField/inlet/extrapolateProfile -value "$dir/0/U")" = yes ] \
    || fail "0/U: no extrapolateProfile"
assertLess "$(relDiff "$(foamDictionary -entry boundaryField/inlet/volumetricFlowRate -value "$dir/0/U")" "$q")" \
    1e-9 "0/U: volumetricFlowRate vs channelDict's flowRate $q"

# The bare flow: mass conservation (validation/flowRates.dat: t Q_in Q_out rel Q_set)
f="$dir/bareFlow/validation/flowRates.dat"
[ -f "$f" ] || fail "no $f"
read -r t qin qout rel qset <<< "$(grep -v '^#' "$f" | tail -1)"
grep -q '^End' "$dir/bareFlow/log.spheroidFoam" || fail "the bare flow did not finish"
assertLess "$(relDiff "$qout" "$qin")" 1e-6 "bare flow at t = $t s: |Q_out - Q_in|/Q_in"
assertLess "$(relDiff "$qin" "$q")" 1e-6 "bare flow: Q_in $qin vs flowRate $q"

# The spheroid (validation/spheroidRun.dat: rows x0 x t dV)
f="$dir/validation/spheroidRun.dat"
[ -f "$f" ] || fail "no $f"
grep -q '^End' "$dir/log.spheroidFoam" || fail "spheroidFoam did not finish"
read -r rows x0 x t dv <<< "$(grep -v '^#' "$f" | tail -1)"
[ "$rows" -ge 3 ] || fail "spheroid: $rows rows of spheroid.dat, expected 3 (t = 0, 0.01, 0.02 s)"
awk -v a="$x0" -v b="$x" 'BEGIN { exit !(b > a) }' || fail "spheroid: centroid x $x0 -> $x m, not downstream"
pass "spheroid: $rows rows to t = $t s, centroid x $x0 -> $x m (downstream)"
assertLess "$dv" 0.01 "spheroid: max |V/V0 - 1|"

# A pressure drop instead of the flow rate: 0/p holds dp/rho at the inlet
# (pressureInletOutletVelocity for U) and 0 at the outlet; the bare flow it
# drives conserves mass and is linear in dp (Stokes flow: twice the drop,
# twice the flow rate, to O(Re) of the convective term)
pd="$dir/pressureDrop"
mkdir -p "$pd/system" "$pd/constant" || fail "mkdir $pd"
cp -r "$dir/geometry" "$pd"/ && cp "$dir/system/channelDict" "$dir/system/fvSchemes" "$pd/system/" \
    && cp "$dir/system/bareFlow/controlDict" "$dir/system/bareFlow/fvSolution" "$pd/system/" \
    && cp "$dir"/constant/{transportProperties,turbulenceProperties,bodyForceProperties} "$pd/constant/" \
    || fail "pressure drop: copying the case"
foamDictionary "$pd/system/channelDict" -entry flowRate -remove > /dev/null &&
foamDictionary "$pd/system/channelDict" -entry pressureDrop -add 0.5 > /dev/null &&
foamDictionary "$pd/system/controlDict" -entry endTime -set 0.04 > /dev/null || fail "pressure drop: editing $pd"
(cd "$pd" && spheroidChannelFromCAD -test > log.spheroidChannelFromCAD 2>&1) \
    || fail "pressure drop: spheroidChannelFromCAD -test (see $pd)"
rho=$(foamDictionary -entry rho -value "$pd/constant/transportProperties")
[ "$(foamDictionary -entry boundaryField/inlet/type -value "$pd/0/p")" = fixedValue ] \
    || fail "pressure drop: 0/p inlet is not fixedValue"
[ "$(foamDictionary -entry boundaryField/inlet/type -value "$pd/0/U")" = pressureInletOutletVelocity ] \
    || fail "pressure drop: 0/U inlet is not pressureInletOutletVelocity"
pin=$(foamDictionary -entry boundaryField/inlet/value -value "$pd/0/p" | awk '{ print $2 }')
pout=$(foamDictionary -entry boundaryField/outlet/value -value "$pd/0/p" | awk '{ print $2 }')
assertLess "$(relDiff "$pin" "$(awk -v r="$rho" 'BEGIN { print 0.5/r }')")" 1e-9 \
    "pressure drop: inlet p = dp/rho (0.5 Pa, rho $rho)"
[ "$pout" = 0 ] || fail "pressure drop: outlet p is $pout, not 0"
pd2="$dir/pressureDrop2"
cp -r "$pd" "$pd2" && foamDictionary "$pd2/0/p" -entry boundaryField/inlet/value \
    -set "uniform $(awk -v p="$pin" 'BEGIN { printf "%.12g", 2*p }')" > /dev/null \
    || fail "pressure drop: the second case"
qIn() {  # inflow at the last step, and |Q_out - Q_in|/Q_in
    (cd "$1" && spheroidFoam > log.spheroidFoam 2>&1) || fail "pressure drop: the bare flow failed (see $1)"
    paste <(grep -v '^#' "$1/postProcessing/flowRateInlet/0/surfaceFieldValue.dat" | tail -1) \
          <(grep -v '^#' "$1/postProcessing/flowRateOutlet/0/surfaceFieldValue.dat" | tail -1) \
        | awk '{ q = -$2; d = ($4 - q)/q; printf "%.10g %.3e\n", q, d < 0 ? -d : d }'
}
read -r q1 d1 <<< "$(qIn "$pd")"
read -r q2 d2 <<< "$(qIn "$pd2")"
awk -v q="$q1" 'BEGIN { exit !(q > 0) }' || fail "pressure drop: no inflow (Q_in = $q1)"
assertLess "$d1" 1e-6 "pressure drop: |Q_out - Q_in|/Q_in (Q_in = $q1 m3/s at 0.5 Pa)"
assertLess "$(relDiff "$q2" "$(awk -v q="$q1" 'BEGIN { printf "%.12g", 2*q }')")" 1e-3 \
    "pressure drop: twice the drop, twice the flow ($q2 against 2 x $q1 m3/s)"
