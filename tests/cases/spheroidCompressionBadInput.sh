#!/bin/bash
# dpdSpheroidFoam refuses bad input with a message that names the file and
# the entry: a missing entry, a misspelt entry, a negative force, an unknown
# load type, a deltaT above the stability limit, a prestress outside [0, 1)
# or not a number (and a few more). Each run must exit non-zero, print FOAM
# FATAL (IO) ERROR, and the log must name the file and the entry. Last, a run made unstable by a huge load must stop
# with a FatalError and leave the last good state in a time directory.
. "$(dirname "$0")/caseTestFunctions"

base=$(copyTutorial spheroidCompression spheroidCompression.badInput)
# The small shell of Allrun -test, so that each run stops within a second
cat > "$base/constant/spheroidProperties.test" <<'EOT'
diameter    80e-6;
d0Model     80;
shape       { numVertices 162; }
load        { force 560e-12; }
EOT
echo "deltaT 4e-5; endTime 0.004; writeInterval 0.002;" > "$base/system/controlDict.test"

# A good run first: the failures below are the edits', not the case's
(cd "$base" && dpdSpheroidFoam > log.good 2>&1) || fail "the unedited case fails (see $base/log.good)"
pass "the unedited case runs"

n=0
# expectFailure <what> <file to edit> <sed expression> <grep pattern>...
expectFailure() {
    local what="$1" file="$2" expr="$3"; shift 3
    n=$((n + 1))
    local dir="$scratchRoot/spheroidCompression.badInput.$n"
    # A fresh case: none of the good run's output (its later times would be
    # a history that a start at t = 0 refuses to overwrite)
    rm -rf "$dir" && cp -r "$base" "$dir" && rm -rf "$dir"/[0-9]* "$dir"/VTK "$dir"/postProcessing
    sed -i "$expr" "$dir/$file" || fail "$what: cannot edit $file"
    cmp -s "$base/$file" "$dir/$file" && fail "$what: the edit '$expr' changed nothing in $file"
    if (cd "$dir" && dpdSpheroidFoam > log 2>&1); then
        fail "$what: dpdSpheroidFoam exited with 0 (see $dir/log)"
    fi
    grep -q "FOAM FATAL" "$dir/log" || fail "$what: no FOAM FATAL error in $dir/log"
    for pattern in "$@"; do
        grep -q -- "$pattern" "$dir/log" || fail "$what: the log does not say '$pattern' (see $dir/log)"
    done
    pass "$what: exits non-zero, names $(printf "'%s' " "$@")"
}

props=constant/spheroidProperties
expectFailure "missing entry" $props '/^bendingRigidity/d' \
    "Entry 'bendingRigidity' not found" "$props"
expectFailure "misspelt entry" $props 's/^membraneViscosity /membraneViscocity /' \
    "Unknown entry 'membraneViscocity'" "$props"
expectFailure "negative force" constant/spheroidProperties.test 's/force 560e-12/force -560e-12/' \
    "Entry 'force' = -5.6e-10 \[N\]" "spheroidProperties.load" "expected a value in (0, 1\]"
expectFailure "unknown load type" $props 's/type            compression;/type            squeeze;/' \
    "Unknown spheroidLoad type squeeze" "Valid spheroidLoad types" "compression" "poles" "$props"
expectFailure "deltaT above the stability limit" system/controlDict.test 's/deltaT 4e-5/deltaT 5e-5/' \
    "Entry 'deltaT' = 5e-05 \[s\]" "system/controlDict" "above the stable DPD time step 4.17"
expectFailure "zero write interval" system/controlDict.test 's/writeInterval 0.002/writeInterval 0/' \
    "Entry 'writeInterval'" "system/controlDict" "is 0" "expected a finite number > 0"
expectFailure "write interval not a number" system/controlDict.test 's/writeInterval 0.002/writeInterval often/' \
    "Entry 'writeInterval'" "system/controlDict" "not a number"
expectFailure "diameter out of range" constant/spheroidProperties.test 's/diameter    80e-6;/diameter 1e20;/' \
    "Entry 'diameter' = 1e+20 \[m\]" "expected a value in \[1e-07, 0.01\]"
expectFailure "temperature out of range" $props 's/^temperature .*/temperature 1e5;/' \
    "Entry 'temperature' = 100000 \[K\]" "expected a value in (0, 10000\]"
expectFailure "bending rigidity out of range" $props 's/^bendingRigidity .*/bendingRigidity 1e300;/' \
    "Entry 'bendingRigidity' = 1e+300 \[J\]" "expected a value in \[0, 1e-09\]"
expectFailure "shear modulus in another unit" $props 's/^shearModulus .*/shearModulus 6300;/' \
    "Entry 'shearModulus' = 6300 \[N/m\]" "expected a value in \[1e-12, 10\]"
expectFailure "membrane viscosity out of range" $props 's/^membraneViscosity .*/membraneViscosity 5.1e4;/' \
    "Entry 'membraneViscosity' = 51000 \[Pa s\]" "expected a value in (0, 1000\]"
expectFailure "volume modulus out of range" $props 's/^kv .*/kv 1e15;/' \
    "Entry 'kv' = 1e+15 \[Pa\]" "expected a value in \[0, 1e+12\]"
expectFailure "core cut-off of 1 nm" $props 's/^    cutoff .*/    cutoff 1e-9;/' \
    "n rc^3" "coreCutoff" "expected >= 0.125"
expectFailure "misspelt sub-dictionary entry" $props 's/contactFraction 0.05;/contactFraktion 0.05;/' \
    "Unknown entry 'contactFraktion'" "spheroidProperties.load"
expectFailure "unknown controlDict entry" system/controlDict 's/^writePrecision /writePrecission /' \
    "Unknown entry 'writePrecission'" "system/controlDict"
expectFailure "negative volume modulus" $props 's/^kv                  836.18;/kv -1;/' \
    "Entry 'kv' = -1 \[Pa\]" "$props" "expected a value in \[0, 1e+12\]"
expectFailure "x0 out of range" $props 's/^x0  .*/x0 1.5;/' \
    "Entry 'x0' = 1.5" "expected a value in (0, 1)"
seedLine='^seed                1;'
expectFailure "negative prestress" $props "s/$seedLine/&\nprestress -0.1;/" \
    "Entry 'prestress' = -0.1 \[-\]" "$props" "expected a value in \[0, 1)"
expectFailure "prestress too large" $props "s/$seedLine/&\nprestress 5;/" \
    "Entry 'prestress' = 5 \[-\]" "$props" "expected a value in \[0, 1)"
expectFailure "prestress not a number" $props "s/$seedLine/&\nprestress abc;/" \
    "spheroidProperties.prestress" "expected scalar" "word 'abc'"
expectFailure "unknown shape type" $props 's/type            sphere;/type            cube;/' \
    "Unknown shape type cube" "spheroidProperties.shape" "2(file sphere)"
expectFailure "too few vertices" constant/spheroidProperties.test 's/numVertices 162/numVertices 5/' \
    "Entry 'numVertices' = 5" "spheroidProperties.shape"
expectFailure "a 13-vertex shell with a core" constant/spheroidProperties.test 's/numVertices 162/numVertices 13/' \
    "core particles lie outside the shell right after their placement" "13 vertices is too coarse" "numVertices"
expectFailure "too many vertices" constant/spheroidProperties.test 's/numVertices 162/numVertices 10000000/' \
    "Entry 'numVertices' = 10000000" "spheroidProperties.shape" "\[12, 100000\]"

# A state with a coordinate of 1e300 (corrupt or hand-edited): refused,
# naming the state file and the value, not a floating-point trap
dir="$scratchRoot/spheroidCompression.badInput.badState"
rm -rf "$dir" && cp -r "$base" "$dir"
last=$(ls -d "$dir"/[0-9]* | sort -t/ -k1 -g | tail -1)
awk 'n == 0 && /^\(/ && prev == "(" { $0 = "(1e300 0 0)"; n = 1 } { prev = $0; print }' \
    "$last/spheroid/positions" > "$dir/positions" && mv "$dir/positions" "$last/spheroid/positions"
foamDictionary -entry startFrom -set latestTime "$dir/system/controlDict" > /dev/null
(cd "$dir" && dpdSpheroidFoam > log 2>&1) && fail "a state with a 1e300 coordinate was accepted (see $dir/log)"
for pattern in "FOAM FATAL" "$(basename "$last")/spheroid" "position of particle 0" "1e+300" "expected a finite value"; do
    grep -q -- "$pattern" "$dir/log" || fail "bad state: no '$pattern' in $dir/log"
done
pass "a state with a 1e300 coordinate: refused, naming the state file and the value"

# dpdSpheroidFoam runs serially only: mpirun -np 2 is refused before any output
dir="$scratchRoot/spheroidCompression.badInput.mpirun"
rm -rf "$dir" && cp -r "$base" "$dir" && rm -rf "$dir"/[0-9]* "$dir"/VTK "$dir"/postProcessing
(cd "$dir" && mpirun -np 2 dpdSpheroidFoam > log 2>&1) \
    && fail "mpirun -np 2 dpdSpheroidFoam did not stop (see $dir/log)"
grep -q "mpirun started 2 copies of dpdSpheroidFoam" "$dir/log" && grep -q "runs serially only" "$dir/log" \
    || fail "mpirun: no message naming the 2 copies (see $dir/log)"
[ -d "$dir/VTK" ] && fail "mpirun: output was written (see $dir)"
pass "mpirun -np 2 dpdSpheroidFoam: refused, nothing written"

# An instability: 2e-7 N per side (360 x the scaled load) overstretches the
# springs within 50 steps (endTime 0.004 s = 100 steps)
expectFailure "instability (huge load)" constant/spheroidProperties.test 's/force 560e-12/force 2e-7/' \
    "The DPD spheroid became unstable" "The last good state, t = "
lastGood=$(sed -n 's|.*is written to "\(.*\)/spheroid"$|\1|p' "$scratchRoot/spheroidCompression.badInput.$n/log")
[ -n "$lastGood" ] && [ -f "$lastGood/spheroid/state" ] && [ -f "$lastGood/spheroid/positions" ] \
    || fail "instability: no last good state written (see $scratchRoot/spheroidCompression.badInput.$n/log)"
pass "instability: the last good state is in $(basename "$lastGood")/spheroid"
