#!/bin/bash
# bin/spheroidChannelFromCAD on files another CAD kernel wrote: the device of
# tutorials/deviceFromCAD (geometry/makeDevice, gmsh's STEP) re-written by
# OpenCASCADE's own exchange (cad/occtExport, DRAW) as
#   - an IGES file (the manifold solid B-rep), with the inlet and outlet
#     given by planes;
#   - a STEP file whose inlet and outlet faces are named (ADVANCED_FACE
#     names 'fluidIn', 'fluidOut'), given by name in channelDict;
# and the tutorial's STL split into named solids (solid fluidIn, fluidOut,
# walls: the facets on the inlet plane, on the outlet plane, the others).
# Each is meshed with -test and checked as the STEP of the tutorial is:
# checkMesh passes; patches inlet, outlet (patch) and walls (wall) only;
# the patch areas and the volume within geometryTolerance of the CAD's;
# the CAD's own figures against the analytical ones (inlet 600 x 400 um,
# the volume of makeDevice's outline; the STL's own facets). The names give
# the same patches as the planes on the same file (same face counts). Bad
# input: a name the file does not have (the error lists the file's names),
# a name given for an IGES file (its import keeps no names: the error says
# so), and for the tutorial's STL of one solid (gmsh named it "Created").
. "$(dirname "$0")/caseTestFunctions"
. "$(dirname "$0")/channelFromCADFunctions"

base=$(copyTutorial deviceFromCAD channelFromCADExchange)
(cd "$base" && geometry/makeDevice geometry > log.makeDevice 2>&1) \
    || fail "geometry/makeDevice (see $base/log.makeDevice)"
printf 'centre (0.4e-3 0 0);\n' > "$base/constant/spheroidStart"
# The inlet is the plane x = 0, the outlet y = 2.35 mm (channelDict)
"$(dirname "$0")/cad/occtExport" "$base/geometry/device.step" "$base/geometry/device.igs" \
    "$base/geometry/device-named.step" fluidIn:x:0 fluidOut:y:2.35 > "$base/log.occtExport" 2>&1 \
    || fail "occtExport (see $base/log.occtExport)"
grep -q "occtExport: named 2 faces" "$base/log.occtExport" \
    || fail "occtExport did not name one inlet and one outlet face (see $base/log.occtExport)"
for n in fluidIn fluidOut; do
    [ "$(grep -c "ADVANCED_FACE('$n'" "$base/geometry/device-named.step")" = 1 ] \
        || fail "device-named.step: not one ADVANCED_FACE('$n', ...)"
done
grep -q "^ *186 " "$base/geometry/device.igs" || fail "device.igs: no manifold solid (entity 186)"
pass "OpenCASCADE wrote device.igs (entity 186) and device-named.step (fluidIn, fluidOut)"

dict=system/channelDict
# variant <name> <commands in the copy>: a copy meshed with -test, in $dir
variant() {
    dir="$scratchRoot/channelFromCADExchange.$1"
    rm -rf "$dir" && cp -r "$base" "$dir" || fail "$1: cannot copy $base"
    (cd "$dir" && eval "$2") || fail "$1: cannot set up"
}
setCad() { echo "foamDictionary $dict -entry cadFile -set '\"geometry/$1\"' > /dev/null"; }
byName="foamDictionary $dict -entry inlet -set '{ name fluidIn; }' > /dev/null && foamDictionary $dict -entry outlet -set '{ name fluidOut; }' > /dev/null"

nFaces() { foamDictionary -entry "entry0/$2/nFaces" -value "$1/constant/polyMesh/boundary"; }
checkCase() { checkDeviceMesh "$dir" "$1" "$([ "${1%% *}" = STL ] && echo yes || echo no)"; }
# sameFaces <tag>: the inlet and outlet of $dir have the face counts of $refDir's
sameFaces() {
    local p a b
    for p in inlet outlet; do
        a=$(nFaces "$refDir" $p) b=$(nFaces "$dir" $p)
        [ -n "$a" ] && [ "$a" = "$b" ] || fail "$1: $p has $b faces, the planes' mesh $a"
    done
    pass "$1: inlet and outlet have the faces of the planes' mesh ($(nFaces "$dir" inlet), $(nFaces "$dir" outlet))"
}

# The tutorial's STEP with planes: the reference face counts
variant planes ":"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "planes: failed (see $dir/log.err)"
refDir=$dir

# The IGES file, planes
variant iges "$(setCad device.igs)"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "IGES: failed (see $dir/log.err)"
grep -q "device.igs: OpenCASCADE solid" "$dir/log.out" || fail "IGES: not read as a solid (see $dir/log.out)"
checkCase IGES

# The named STEP, by names
variant names "$(setCad device-named.step) && $byName"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "names: failed (see $dir/log.err)"
checkCase "named STEP"
sameFaces "named STEP"

# The STL in named solids, by names, against the same STL by planes
awk '
    function flat(k, v) { return (c[1, k] - v)^2 < 1e-18 && (c[2, k] - v)^2 < 1e-18 && (c[3, k] - v)^2 < 1e-18 }
    $1 == "solid" || $1 == "endsolid" { next }
    { facet = facet $0 "\n" }
    $1 == "vertex" { n++; c[n, 1] = $2; c[n, 2] = $3 }
    $1 == "endfacet" {
        s = flat(1, 0) ? "fluidIn" : flat(2, 2.35) ? "fluidOut" : "walls"
        out[s] = out[s] facet; facet = ""; n = 0 }
    END { for (s in out) printf "solid %s\n%sendsolid %s\n", s, out[s], s }' \
    "$base/geometry/device.stl" > "$base/geometry/device-solids.stl" || fail "cannot split the STL"
for n in fluidIn fluidOut walls; do
    grep -q "^solid $n" "$base/geometry/device-solids.stl" || fail "device-solids.stl: no solid $n"
done
variant stlPlanes "$(setCad device-solids.stl)"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "STL by planes: failed (see $dir/log.err)"
refDir=$dir
variant stlNames "$(setCad device-solids.stl) && $byName"
(cd "$dir" && spheroidChannelFromCAD -test > log.out 2> log.err) || fail "STL by names: failed (see $dir/log.err)"
checkCase "STL solids"
sameFaces "STL solids"

# expectFailure <what> <commands> <pattern>...: refused (channelFromCADFunctions)
makeCopy() { variant "bad.${1// /_}" "$2"; }
expectFailure() { expectMeshFailure "$@"; }
expectFailure "unknown face name" \
    "$(setCad device-named.step) && foamDictionary $dict -entry inlet -set '{ name fluidInlet; }' > /dev/null" \
    "file: $dict, entry: inlet/name" "no face or physical group named 'fluidInlet'" "its names: fluidIn fluidOut"
expectFailure "names in an IGES file" "$(setCad device.igs) && $byName" \
    "file: $dict, entry: inlet/name" "IGES import keeps no face names"
expectFailure "unknown solid name" \
    "$(setCad device-solids.stl) && foamDictionary $dict -entry outlet -set '{ name out; }' > /dev/null" \
    "file: $dict, entry: outlet/name" "no face or physical group named 'out'" "its names: fluidIn fluidOut walls"
expectFailure "names in an STL of one solid" "$(setCad device.stl) && $byName" \
    "file: $dict, entry: inlet/name" "no face or physical group named 'fluidIn'" "its names: Created"
