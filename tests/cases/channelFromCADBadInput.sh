#!/bin/bash
# bin/spheroidChannelFromCAD on bad input, in copies of tutorials/deviceFromCAD:
# each mistake exits non-zero, before a mesh is written, with a message on
# stderr naming the file (and the entry) and what is wrong:
#   an open STL (a facet removed: boundary edges counted), a self-
#   intersecting STL (a shifted copy of the device added to it), a STEP
#   with no face on the inlet plane (entry inlet), the unit 1000x off either
#   way (the STL read as m and as um), an unknown and a missing dictionary
#   entry, a missing CAD file, the spheroid's centre outside the device;
# and a spheroid wider than the narrowest passage: a WARNING with both
# sizes, the mesh still made (exit 0).
. "$(dirname "$0")/caseTestFunctions"
. "$(dirname "$0")/channelFromCADFunctions"

base=$(copyTutorial deviceFromCAD channelFromCADBadInput)
(cd "$base" && geometry/makeDevice geometry > log.makeDevice 2>&1) \
    || fail "geometry/makeDevice (see $base/log.makeDevice)"
printf 'centre (0.4e-3 0 0);\n' > "$base/constant/spheroidStart"
dict=system/channelDict
n=0

# prepare <what> <commands run in the copy>: a fresh copy in $dir
prepare() {
    n=$((n + 1))
    dir="$scratchRoot/channelFromCADBadInput.$n"
    rm -rf "$dir" && cp -r "$base" "$dir" || fail "$1: cannot copy $base"
    (cd "$dir" && eval "$2") || fail "$1: cannot make the bad input"
}

# expectFailure <what> <commands> <pattern>...: refused (channelFromCADFunctions)
makeCopy() { prepare "$@"; }
expectFailure() { expectMeshFailure "$@"; }
useStl='foamDictionary system/channelDict -entry cadFile -set "\"geometry/device.stl\"" > /dev/null'

# An open STL: the first facet removed (its three edges become boundary edges)
expectFailure "open STL" "$useStl && awk 'NR == 2 { skip = 7 } skip > 0 { skip--; next } { print }' geometry/device.stl > x.stl && mv x.stl geometry/device.stl" \
    "file: geometry/device.stl" "not watertight: 3 boundary edges"

# A self-intersecting STL: the device and a copy of it shifted by
# (0.1 0.05 0.03) mm (each closed, so watertight; their walls cross)
expectFailure "self-intersecting STL" "$useStl && { sed '\$d' geometry/device.stl; sed '1d' geometry/device.stl | awk '\$1 == \"vertex\" { \$2 += 0.1; \$3 += 0.05; \$4 += 0.03 } { print }'; } > x.stl && mv x.stl geometry/device.stl" \
    "file: geometry/device.stl" "intersects itself: facets"

# No face on the inlet plane (moved 0.1 mm into the duct)
expectFailure "no face on the inlet plane" \
    "foamDictionary $dict -entry inlet/point -set '(0.1 0 0)' > /dev/null" \
    "file: $dict, entry: inlet" "no face of the device lies on the inlet plane"

# The unit 1000x off: the STL (in mm) read as m, then as um
expectFailure "unit 1000x too large" "$useStl && foamDictionary $dict -entry unit -set m > /dev/null" \
    "entry: unit" "with unit m assumed" "2.65 m across" "mm: 0.00265 m"
expectFailure "unit 1000x too small" "$useStl && foamDictionary $dict -entry unit -set um > /dev/null" \
    "entry: unit" "with unit um assumed" "2.65e-06 m across" "mm: 0.00265 m"

# Dictionary entries: misspelt, missing; the CAD file missing
expectFailure "unknown entry" "echo 'cellsAcros 5;' >> $dict" \
    "file: $dict, entry: cellsAcros" "unknown entry 'cellsAcros'; valid entries:"
expectFailure "unknown entry in inlet" "foamDictionary $dict -entry inlet/nromal -set '(1 0 0)' > /dev/null" \
    "entry: inlet/nromal" "unknown entry 'nromal' in 'inlet'"
expectFailure "missing entry" "foamDictionary $dict -entry unit -remove > /dev/null" \
    "file: $dict, entry: unit" "missing entry 'unit' (required)"
expectFailure "missing CAD file" "rm geometry/device.step" \
    "file: $dict, entry: cadFile" "the CAD file 'geometry/device.step' does not exist"

# The spheroid outside the device (above the inlet duct)
expectFailure "spheroid outside" "printf 'centre (0.4e-3 0 1e-3);\n' > constant/spheroidStart" \
    "file: constant/spheroidStart, entry: centre" "outside the channel"

# A spheroid wider than the narrowest passage (200 um): a warning, a mesh
prepare "wide spheroid" "foamDictionary constant/spheroidProperties -entry diameter -set 300e-6 > /dev/null"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) \
    || fail "wide spheroid: spheroidChannelFromCAD failed (see $dir/log.err)"
[ -f "$dir/constant/polyMesh/faces" ] || fail "wide spheroid: no mesh written"
grep -q "WARNING" "$dir/log.err" || fail "wide spheroid: no WARNING on stderr (see $dir/log.err)"
grep -q "narrowest passage (200 um .*) is narrower than the spheroid (diameter 300 um" "$dir/log.err" \
    || fail "wide spheroid: the warning does not give both sizes (see $dir/log.err)"
pass "wide spheroid: $(grep -A1 WARNING "$dir/log.err" | tail -1 | cut -c1-140)"
# ... and none for the tutorial's spheroid (150 um), on the same input
prepare "tutorial spheroid" ":"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "tutorial spheroid: failed (see $dir)"
! grep -q "WARNING" "$dir/log.err" || fail "tutorial spheroid: a warning (see $dir/log.err)"
pass "the 150 um spheroid: no warning"
