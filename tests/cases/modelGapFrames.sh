#!/bin/bash
# The discrepancy workflow from camera frames, end to end (issue 25, item
# 7): tutorials/modelGap ./Allrun -hidden membraneViscosity -frames. The
# hidden run's shell is filmed by spheroidRenderFrames (1 um pixels, blur,
# pixel noise, uneven light), measured by spheroidImageStrain, and its
# spheroid.dat is spheroidModelGap's data as it stands, with no noise
# added but the camera's. The workflow must name membrane viscosity and at
# least halve the gap beyond the noise it estimates; the image strains
# must follow the hidden run's own (its noise-free table) within the
# camera's accuracy, so that the effect is found in the images, not
# elsewhere.
. "$(dirname "$0")/caseTestFunctions"

for app in spheroidModelGap spheroidRenderFrames spheroidImageStrain modelGapSynthetic; do
    command -v $app > /dev/null || fail "$app is not built (./Allwmake)"
done
base=$(copyTutorial modelGap modelGap.frames)
cd "$base" || exit 1
./Allrun -hidden membraneViscosity -frames > log.Allrun 2>&1 || fail "Allrun -frames failed (see $base/log.Allrun)"

# The data are the camera's: spheroidImageStrain's file, every frame measured
cmp -s data/measured.dat data/imageStrain/spheroid.dat || fail "data/measured.dat is not the image measurement"
grep -q "0 not;" log.spheroidImageStrain || fail "frames not measured: $(grep -m1 frames log.spheroidImageStrain)"
frames=$(grep -c '"name"' data/shapes/shell.series)
rows=$(grep -vc '^#' data/measured.dat)
[ "$rows" -eq "$frames" ] || fail "$rows measured rows for $frames filmed shapes"
pass "$frames shapes filmed and measured from the images"

# The image strain against the hidden run's exact one at the same times:
# within 1 % strain (the camera's error, a pixel of an 80 px spheroid)
read -r dMean dSeg <<< "$(validation/cameraError data/exact.dat data/measured.dat)"
assertLess "$dMean" 0.01 "max |mean strain, image - hidden run|"
assertLess "$dSeg" 0.01 "max |segment 3 strain, image - hidden run|"

log=log.spheroidModelGap
assertNamedAndGapHalved $log membraneViscosity
