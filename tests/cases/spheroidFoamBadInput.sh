#!/bin/bash
# spheroidFoam bad input: each mistake stops the run before the first step
# with a message naming what is wrong (and, for names, the valid ones); a
# mesh too coarse for the membrane gets a warning with both numbers.
# About 30 s.
. "$(dirname "$0")/caseTestFunctions"

# expect <name> <pattern>... : run, it must fail, the log must hold every pattern
run() {  # run <name> <setup commands>
    local case
    case=$(copyTutorial spheroidBox "spheroidFoamBadInput.$1")
    cd "$case" || fail "no case"
    cp -r 0.orig 0
    eval "$2"
    [ -d constant/polyMesh ] || blockMesh > log.blockMesh 2>&1
    spheroidFoam > log.spheroidFoam 2>&1
    echo $? > rc
    cd - > /dev/null
    echo "$case"
}
expectFail() {  # [atStep=1] expectFail <name> <setup> <pattern>...
    local name=$1 setup=$2 case
    shift 2
    case=$(run "$name" "$setup")
    [ "$(cat "$case/rc")" != 0 ] || fail "$name: spheroidFoam did not stop (see $case)"
    # Set-up mistakes stop before the first step; atStep=1: within it
    [ -z "${atStep:-}" ] && grep -q "^Time = " "$case/log.spheroidFoam" \
        && fail "$name: stopped only after a step"
    for pat in "$@"; do
        grep -q -- "$pat" "$case/log.spheroidFoam" || fail "$name: no '$pat' in the log (see $case)"
    done
    pass "$name: refused with '$*'"
}
sp=constant/spheroidProperties

expectFail couplingType "foamDictionary -entry coupling/type -set rigid $sp >/dev/null" \
    "rigid" "frictional" "ibm" "noSlip"
expectFail kernelName "foamDictionary -entry kernel -set gauss $sp >/dev/null" \
    "gauss" "peskin4" "cosine4" "roma3" "linear"
expectFail membraneLaw "foamDictionary -entry membraneLaw -set hooke $sp >/dev/null" \
    "hooke" "wlcPow" "neoHookean" "skalak"
expectFail prestress "foamDictionary -entry prestress -add 5 $sp >/dev/null" \
    "Entry 'prestress' = 5 \[-\]" "constant/spheroidProperties" "expected a value in \[0, 1)"
expectFail bodyForceForm "foamDictionary -entry PIMPLE/bodyForce -set faceFlx system/fvSolution >/dev/null" \
    "Unknown bodyForce type faceFlx" "2(cellSource faceFlux)" "fvSolution"
expectFail misspelt "foamDictionary -entry coupling/relaxationTme -set 1e-3 $sp >/dev/null" \
    "relaxationTme"
expectFail noRho "foamDictionary -entry rho -remove constant/transportProperties >/dev/null" \
    "rho" "transportProperties"
expectFail noCentre "foamDictionary -entry centre -remove $sp >/dev/null" "centre"
expectFail shareDpdWork "foamDictionary -entry shareDpdWork -add maybe $sp >/dev/null" \
    "maybe" "shareDpdWork" "spheroidProperties"
expectFail outsideMesh "foamDictionary -entry centre -set '(300e-6 60e-6 60e-6)' $sp >/dev/null" \
    "outside the mesh"
expectFail overlapsWall "blockMesh -dict system/blockMeshDict.walls > log.blockMesh 2>&1;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; }' $sp >/dev/null;
    foamDictionary -entry centre -set '(60e-6 15e-6 60e-6)' $sp >/dev/null" \
    "overlaps a wall" "shell vertex" "m on the outside"
walled="blockMesh -dict system/blockMeshDict.walls > log.blockMesh 2>&1"
expectFail lubricationNotDict "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication yes; }' $sp >/dev/null" \
    "Entry 'lubrication'" "must be a" "sub-dictionary"
expectFail wallRangeInMicrons "$walled;
    foamDictionary -entry wall -set '{ range 2; strength 1e-9; }' $sp >/dev/null" \
    "Entry 'range' = 2 \[m\]" "expected a value in (0, 0.001\]"
expectFail wallStrengthTooLarge "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 50; }' $sp >/dev/null" \
    "Entry 'strength' = 50 \[N\]" "expected a value in (0, 1\]"
expectFail lubricationMisspelt "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { minGapp 1e-7; } }' $sp >/dev/null" \
    "Unknown entry 'minGapp'" "Valid entries: 4(actsOn resolvedPart minGap maxGap)" "spheroidProperties"
expectFail lubricationTooStiff "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn membrane; minGap 1e-12; } }' $sp >/dev/null" \
    "Entry 'minGap' 1e-12 m" "below 2 x the DPD time step" "Raise minGap"
expectFail lubricationActsOn "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn wall; } }' $sp >/dev/null" \
    "Unknown actsOn type wall" "2(fluid membrane)" "spheroidProperties"
expectFail lubricationResolvedPart "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { resolvedPart guessed; } }' $sp >/dev/null" \
    "Unknown resolvedPart type guessed" "2(assumed measured)" "spheroidProperties"
# Each film (actsOn) takes only its own entries: the other's are refused,
# naming the entry, the file and the valid entries
expectFail lubricationMisspeltMembrane "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn membrane; thermalNois false; } }' $sp >/dev/null" \
    "Unknown entry 'thermalNois'" "Valid entries: 4(actsOn minGap maxGap thermalNoise)" "spheroidProperties"
expectFail lubricationMeasuredOnMembrane "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn membrane; resolvedPart measured; } }' $sp >/dev/null" \
    "Unknown entry 'resolvedPart'" "Valid entries: 4(actsOn minGap maxGap thermalNoise)" "spheroidProperties"
expectFail lubricationAssumedOnMembrane "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn membrane; resolvedPart assumed; } }' $sp >/dev/null" \
    "Unknown entry 'resolvedPart'" "Valid entries: 4(actsOn minGap maxGap thermalNoise)" "spheroidProperties"
expectFail lubricationMaxGap "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { minGap 2e-7; maxGap 1e-7; } }' $sp >/dev/null" \
    "Entry 'maxGap' 1e-07 m" "expected more than minGap 2e-07 m"
expectFail lubricationNoiseOnFluid "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { actsOn fluid; thermalNoise true; } }' $sp >/dev/null" \
    "Unknown entry 'thermalNoise'" "Valid entries: 4(actsOn resolvedPart minGap maxGap)" "spheroidProperties"
expectFail lubricationNoiseOffOnFluid "$walled;
    foamDictionary -entry wall -set '{ range 2e-6; strength 1e-9; lubrication { thermalNoise false; } }' $sp >/dev/null" \
    "Unknown entry 'thermalNoise'" "Valid entries: 4(actsOn resolvedPart minGap maxGap)" "spheroidProperties"
expectFail tooStiff "foamDictionary -entry coupling/relaxationTime -set 1e-7 $sp >/dev/null" \
    "relaxation time" "below 2 x the DPD time step"
expectFail implicitNotBool "foamDictionary -entry coupling/implicitFluidDrag -add maybe $sp >/dev/null" \
    "implicitFluidDrag" "maybe"
expectFail implicitWithIbm "foamDictionary -entry coupling/type -set ibm $sp >/dev/null;
    foamDictionary -entry coupling/thermalNoise -remove $sp >/dev/null;
    foamDictionary -entry coupling/implicitFluidDrag -add true $sp >/dev/null" \
    "implicitFluidDrag"
noSlip="foamDictionary -entry coupling -set '{ type noSlip; }' $sp >/dev/null"
expectFail noSlipZeta "$noSlip; foamDictionary -entry coupling/zeta -add 1e-7 $sp >/dev/null" \
    "Unknown entry 'zeta'" "robinFactor" "volumeCorrection"
expectFail noSlipRobinNegative "$noSlip; foamDictionary -entry coupling/robinFactor -add -1 $sp >/dev/null" \
    "Entry 'robinFactor'" "-1"
expectFail noSlipRobinTooLarge "$noSlip; foamDictionary -entry coupling/robinFactor -add 50 $sp >/dev/null" \
    "Entry 'robinFactor'" "50"
expectFail noSlipRobinWord "$noSlip; foamDictionary -entry coupling/robinFactor -add large $sp >/dev/null" \
    "robinFactor" "large"
expectFail noSlipVolumeCorrection "$noSlip; foamDictionary -entry coupling/volumeCorrection -add perhaps $sp >/dev/null" \
    "volumeCorrection" "perhaps"
expectFail noSlipVerletLambda "$noSlip; foamDictionary -entry verletLambda -add 0.65 $sp >/dev/null" \
    "needs" "verletLambda 0.5" "0.65"
expectFail noSlipImplicitDrag "$noSlip; foamDictionary -entry coupling/implicitFluidDrag -add true $sp >/dev/null" \
    "Unknown entry 'implicitFluidDrag'"

# A spheroidProperties that exists but is no dictionary: an error, never
# the bare flow without a spheroid
for bad in "garbage:echo 'garbage ((' > $sp" "empty:: > $sp" \
           "wrongClass:sed -i 's/^\( *class *\)dictionary;/\1dictionnary;/' $sp"; do
    expectFail "unreadable.${bad%%:*}" "${bad#*:}" \
        "Cannot read" "constant/spheroidProperties" "as an OpenFOAM dictionary"
done

# VTK output that cannot be written: an error, never lost output (a file
# named VTK, a directory in the way of a frame: root ignores permissions)
expectFail vtkIsAFile "rm -rf VTK; touch VTK" "Cannot create the directory" "VTK"
expectFail vtkFrameIsADirectory "rm -rf VTK; mkdir -p VTK/spheroid_0.vtp" \
    "Cannot write" "spheroid_0.vtp" "writable directory"

# controlDict entries that OpenFOAM's Time divides by: named before Time
# reads them (a floating-point trap otherwise), for every writeControl
for wc in timeStep runTime adjustableRunTime; do
    expectFail "writeInterval0.$wc" "foamDictionary -entry writeControl -set $wc system/controlDict >/dev/null;
        foamDictionary -entry writeInterval -set 0 system/controlDict >/dev/null" \
        "Entry 'writeInterval'" "system/controlDict" "expected a finite number > 0"
done
expectFail deltaT0 "foamDictionary -entry deltaT -set 0 system/controlDict >/dev/null" \
    "Entry 'deltaT'" "system/controlDict" "expected a finite number > 0"

# A shell launched at 1e3 m/s: named with its speed and Courant number,
# not as markers outside the mesh
atStep=1 expectFail fastShell "foamDictionary -entry velocity -set '(1e3 0 0)' $sp >/dev/null" \
    "moves at 1000.* m/s" "Courant number max|v| deltaT/h = 1666" "Reduce deltaT"
grep -q "outside the mesh" "$scratchRoot/spheroidFoamBadInput.fastShell/log.spheroidFoam" \
    && fail "fastShell: reported as outside the mesh"

# A capsule carried across a cyclic face of the periodic box: refused,
# saying that periodic images are not supported
case=$(run crossesCyclic "foamDictionary -entry centre -set '(95e-6 60e-6 60e-6)' $sp >/dev/null;
    foamDictionary -entry velocity -set '(0.05 0 0)' $sp >/dev/null;
    foamDictionary -entry endTime -set 1e-3 system/controlDict >/dev/null")
[ "$(cat "$case/rc")" != 0 ] || fail "crossesCyclic: spheroidFoam did not stop (see $case)"
grep -q "cyclic patches left right" "$case/log.spheroidFoam" \
    && grep -q "periodic images are not supported" "$case/log.spheroidFoam" \
    || fail "crossesCyclic: no message on cyclic patches (see $case)"
pass "crossesCyclic: refused, naming the cyclic patches"

# A viscosity OpenFOAM itself accepts
for nu in 0 -1e-06; do
    expectFail "nu.$nu" "foamDictionary -entry nu -set $nu constant/transportProperties >/dev/null" \
        "Entry 'nu' of constant/transportProperties" "viscosity of $nu m2/s" "expected a finite value > 0"
done

# The interior viscosity: the old spheroidProperties entry names its new
# place; transportModel spheroidMixture checks its coefficients and needs
# the spheroid's indicator
expectFail viscosityRatioMoved "foamDictionary -entry viscosityRatio -add 5 $sp >/dev/null" \
    "Entry 'viscosityRatio'" "constant/spheroidProperties" "moved to constant/transportProperties" \
    "transportModel spheroidMixture"
tp=constant/transportProperties
mixture() {  # mixture <coeffs>: transportModel spheroidMixture with them
    echo "foamDictionary -entry transportModel -set spheroidMixture $tp >/dev/null;
        foamDictionary -entry nu -remove $tp >/dev/null;
        foamDictionary -entry spheroidMixtureCoeffs -add '{ $1 }' $tp >/dev/null"
}
expectFail mixtureUnknown "foamDictionary -entry transportModel -set spheroidMixtur $tp >/dev/null" \
    "Unknown viscosityModel type spheroidMixtur" "spheroidMixture" "transportProperties"
expectFail mixtureNoRatio "$(mixture 'nu 1e-06;')" \
    "Entry 'viscosityRatio' not found" "transportProperties.spheroidMixtureCoeffs"
for r in 0 -2; do
    expectFail "mixtureRatio.$r" "$(mixture "nu 1e-06; viscosityRatio $r;")" \
        "Entry 'viscosityRatio' = $r \[-\]" "transportProperties.spheroidMixtureCoeffs" \
        "expected a finite value > 0"
done
expectFail mixtureNu0 "$(mixture 'nu 0; viscosityRatio 5;')" \
    "Entry 'nu' = 0 \[m2/s\]" "transportProperties.spheroidMixtureCoeffs" "expected a finite value > 0"
expectFail mixtureMisspelt "$(mixture 'nu 1e-06; viscosityRatoi 5;')" \
    "viscosityRatoi" "spheroidMixtureCoeffs"
expectFail mixtureNoCoeffs "foamDictionary -entry transportModel -set spheroidMixture $tp >/dev/null;
    foamDictionary -entry nu -remove $tp >/dev/null" \
    "Sub-dictionary 'spheroidMixtureCoeffs' not found" "transportProperties"
expectFail mixtureTopLevelNu "$(mixture 'nu 1e-06; viscosityRatio 5;');
    foamDictionary -entry nu -add 1e-06 $tp >/dev/null" \
    "Entry 'nu'" "is not read" "spheroidMixtureCoeffs/nu"
expectFail mixtureNoSpheroid "$(mixture 'nu 1e-06; viscosityRatio 5;'); rm $sp" \
    "Entry 'transportModel' spheroidMixture" "transportProperties" "spheroidIndicator" "no spheroid"

# mpirun without -parallel: two serial copies of one case are refused
# before either writes anything
case=$(copyTutorial spheroidBox spheroidFoamBadInput.mpirunSerial)
(cd "$case" && cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 \
    && mpirun -np 2 spheroidFoam > log.spheroidFoam 2>&1) \
    && fail "mpirunSerial: mpirun -np 2 spheroidFoam without -parallel did not stop (see $case)"
grep -q "mpirun started 2 copies of spheroidFoam" "$case/log.spheroidFoam" \
    && grep -q "without -parallel" "$case/log.spheroidFoam" \
    || fail "mpirunSerial: no message naming the 2 copies and -parallel (see $case)"
[ -d "$case/VTK" ] && fail "mpirunSerial: output was written (see $case)"
pass "mpirunSerial: refused, naming the 2 copies and -parallel, nothing written"

# A coarse mesh runs, with the warning (h = 20 um vs the 6 um edges)
case=$(run coarseMesh "sed -i 's/^n       20;/n       6;/' system/blockMeshDict;
    foamDictionary -entry endTime -set 1e-4 system/controlDict >/dev/null")
[ "$(cat "$case/rc")" = 0 ] || fail "coarseMesh: the run failed (see $case)"
grep -q "The kernel width h .* reaches 2e-05 m" "$case/log.spheroidFoam" \
    && grep -q "Lagrangian spacing ds = 5.99" "$case/log.spheroidFoam" \
    || fail "coarseMesh: no warning with h = 2e-05 m and ds = 5.99e-06 m (see $case)"
pass "coarseMesh: warning with both numbers (h = 2e-05 m, ds = 5.99e-06 m)"

# spheroidMixture with a spheroid runs and writes the indicator, in [0, 1]
# and 1 somewhere (the spheroid's inside)
case=$(run mixtureRuns "$(mixture 'nu 1e-06; viscosityRatio 5;');
    foamDictionary -entry endTime -set 1e-4 system/controlDict >/dev/null;
    foamDictionary -entry writeInterval -set 1 system/controlDict >/dev/null")
[ "$(cat "$case/rc")" = 0 ] || fail "mixtureRuns: the run failed (see $case)"
I=$(ls "$case"/*/spheroidIndicator 2>/dev/null | tail -1)
[ -n "$I" ] || fail "mixtureRuns: no spheroidIndicator written (see $case)"
awk '/^internalField/ { on = 1; next } on == 1 && /^\(/ { on = 2; next }
     on == 2 && /^\)/ { exit } on == 2 { if ($1 < 0 || $1 > 1) bad = 1; if ($1 > m) m = $1 }
     END { exit !(!bad && m == 1) }' "$I" \
    || fail "mixtureRuns: $I not in [0, 1] or never 1"
pass "mixtureRuns: spheroidMixture runs; spheroidIndicator in [0, 1], 1 inside"
