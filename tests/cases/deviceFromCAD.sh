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
. "$(dirname "$0")/channelFromCADFunctions"

dir=$(copyTutorial deviceFromCAD deviceFromCAD)
(cd "$dir" && ./Allrun -test > log.Allrun 2>&1) || fail "Allrun -test (see $dir/log.Allrun)"

for case in "$dir" "$dir/fromSTL"; do
    tag=$(basename "$case"); [ "$tag" = fromSTL ] || tag=fromSTEP
    g="$case/constant/deviceGeometry"
    faceted=no; [ "$tag" = fromSTL ] && faceted=yes
    checkDeviceMesh "$case" $tag $faceted
    tol=$(foamDictionary -entry geometryTolerance -value "$g") || fail "$tag: no $g"
    assertLess "$(relDiff "$tol" 0.01)" 1e-12 "$tag: geometryTolerance is the documented 1 %"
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
