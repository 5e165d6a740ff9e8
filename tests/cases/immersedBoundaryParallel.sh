#!/bin/bash
# libimmersedBoundary on 2 ranks: on each mesh of the 1 mm cube (uniform hex,
# tetrahedra, their polyhedral dual), decomposed in two halves in x (simple)
# so that the processor boundary cuts through the marker cloud and the sphere
# of markers, testImmersedBoundary passes its checks in parallel, and its
# results (kernel widths, support sizes, interpolated velocities and the
# reconstructed spread force density) equal the serial ones to round-off.
# Also: a marker outside the mesh stops both ranks with the FatalError.
# processors: 2   (2 MPI ranks; ctest gives them the 2 cores to themselves)
. "$(dirname "$0")/caseTestFunctions"
. "$(dirname "$0")/immersedBoundaryCases/ibTestFunctions"

kernels="peskin4 cosine4 roma3 linear"
fields="($(for k in $kernels; do printf 'fSpread_%s ' "$k"; done))"

for mesh in hex tet poly; do
    dict=unstructuredTestDict
    [ "$mesh" = hex ] && dict=immersedBoundaryTestDict

    serial=$(ibCase "$mesh.serial" "$mesh") || fail "$mesh mesh"
    parallel=$(ibCase "$mesh.parallel" "$mesh") || fail "$mesh mesh"

    ibRun "$serial" "$dict"
    ibCheck "$serial/log.$dict" > /dev/null
    ibRun "$parallel" "$dict" 2
    ibCheck "$parallel/log.$dict" > "$parallel/log.checks"
    grep -E "nSplitMarkers|^PASS" "$parallel/log.checks"
    [ -d "$parallel/processor1" ] || fail "$mesh: not decomposed"
    awk '$3 == "nSplitMarkers" && $4 > 0 { n++ } END { exit n != 4 }' \
        "$parallel/log.$dict" || fail "$mesh: no support across the processor boundary"

    (cd "$parallel" && reconstructPar -withZero -fields "$fields" \
        > log.reconstructPar 2>&1) || fail "$mesh: reconstructPar"

    for k in $kernels; do
        read -r dh ns du df nf < <(ibCompare "$serial" "$parallel" "$k") \
            || fail "$mesh $k: no comparison"
        [ "$nf" -gt 0 ] && [ "$ns" = 0 ] \
            || fail "$mesh $k: $ns markers with other support cells in parallel"
        assertLess "$dh" 1e-12 "$mesh $k: serial vs 2 ranks, kernel width h"
        assertLess "$du" 1e-12 "$mesh $k: serial vs 2 ranks, interpolated velocity"
        assertLess "$df" 1e-12 "$mesh $k: serial vs 2 ranks, spread force density ($nf cells)"
    done
done

# A marker outside the mesh: FatalError, both ranks stop (no hang)
(cd "$parallel" && timeout 120 mpirun -np 2 testImmersedBoundary -parallel \
    -dict outsideMarkerDict > log.outsideMarkerDict 2>&1) \
    && fail "2 ranks: a marker outside the mesh was accepted"
grep -q "1 of 3 immersed-boundary markers outside the mesh" "$parallel/log.outsideMarkerDict" \
    || fail "2 ranks: no FatalError naming the marker (see $parallel/log.outsideMarkerDict)"
pass "2 ranks: marker outside the mesh stops the run with the FatalError"
