#!/bin/bash
# spheroidFoam with a list of bodies, on bad input: each mistake stops the
# run before the first step with an error (a FatalIOError where an entry is
# wrong) naming the body and the entry: a name twice, bodies that overlap at
# the start, a body outside the mesh, an unknown material, bodies not a
# list, a body that is not a dictionary, a misspelt entry in a body, a bad
# bodyContact, a cluster of an unknown type, without a cell diameter or of
# too many cells, an adhesion cut off below its gap, bodies whose couplings
# add different terms to the momentum equation. About 40 s.
. "$(dirname "$0")/caseTestFunctions"
sp=constant/spheroidProperties

# run <name> <the bodies list> [more entries]: the case, its log
run() {
    local case
    case=$(copyTutorial spheroidBox "spheroidFoamBodiesBadInput.$1")
    (
        cd "$case" || exit 1
        cp -r 0.orig 0
        foamDictionary -entry centre -remove $sp > /dev/null
        foamDictionary -entry velocity -remove $sp > /dev/null
        printf '\nmaterials { stiff { shearModulus 6.3e-5; } }\nbodies %s;\n%s\n' "$2" "${3:-}" >> $sp
        blockMesh > log.blockMesh 2>&1
        spheroidFoam > log.spheroidFoam 2>&1
        echo $? > rc
    )
    echo "$case"
}
expectFail() {  # expectFail <name> <bodies> <more entries> <pattern>...
    local name=$1 case pat
    case=$(run "$name" "$2" "$3")
    shift 3
    [ "$(cat "$case/rc")" != 0 ] || fail "$name: spheroidFoam did not stop (see $case)"
    grep -q "^Time = " "$case/log.spheroidFoam" && fail "$name: stopped only after a step"
    for pat in "$@"; do
        grep -q -- "$pat" "$case/log.spheroidFoam" || fail "$name: no '$pat' in the log (see $case)"
    done
    pass "$name: refused with '$*'"
}
a="a { centre (30e-6 60e-6 60e-6); }"
b="b { centre (90e-6 60e-6 60e-6); }"

# The good set runs (so that each failure below is the mistake's)
case=$(run good "( $a $b )")
[ "$(cat "$case/rc")" = 0 ] || fail "the good two-body case failed (see $case)"
pass "two bodies apart, in the mesh: the run goes"

expectFail twice "( $a a { centre (90e-6 60e-6 60e-6); } )" "" \
    "Body 'a' appears twice in the list 'bodies'"
expectFail overlap "( $a b { centre (50e-6 60e-6 60e-6); } )" "" \
    "Bodies 'a' and 'b' overlap at the start" "shell vertices of a are inside b"
expectFail outside "( $a b { centre (90e-6 60e-6 200e-6); } )" "" \
    "Body 'b'" "shell vertices are outside the mesh"
expectFail material "( $a b { centre (90e-6 60e-6 60e-6); material soft; } )" "" \
    "Entry 'material' = soft of body 'b'" "its materials:" "stiff"
expectFail notAList "{ $a $b }" "" \
    "Entry 'bodies'" "must be a list of named bodies"
expectFail notADict "( $a b 3; )" "" \
    "Body 'b' of the list 'bodies'" "is not a dictionary"
expectFail misspelt "( $a b { centre (90e-6 60e-6 60e-6); sede 2; } )" "" \
    "spheroidProperties/bodies/b" "Unknown entry 'sede'"
expectFail contactRange "( $a $b )" "bodyContact { range -1e-6; strength 1e-9; }" \
    "Entry 'range' = -1e-06" "expected a value in (0, 0.001"
expectFail contactEntry "( $a $b )" "bodyContact { range 1e-6; strenght 1e-9; }" \
    "strenght"
expectFail clusterType "( $a b { type swarm; centre (90e-6 60e-6 60e-6); } )" "" \
    "Entry 'type' = swarm of body 'b'" "the only type is cluster"
expectFail clusterDiameter "( c { type cluster; cells 2; centre (60e-6 60e-6 60e-6); } )" "" \
    "spheroidProperties/bodies/c" "Entry 'cellDiameter' not found"
expectFail clusterCells "( c { type cluster; cells 200; cellDiameter 20e-6; centre (60e-6 60e-6 60e-6); } )" "" \
    "Entry 'cells' = 200 of cluster 'c'" "expected 1 to 100"
expectFail adhesionCutoff "( $a $b )" "bodyAdhesion { energyPerArea 1e-5; gap 1e-6; width 1e-6; cutoff 5e-7; }" \
    "Entry 'cutoff' = 5e-07" "expected a value in (1e-06, 0.001"
expectFail couplingTerms "( $a b { centre (90e-6 60e-6 60e-6); coupling { implicitFluidDrag true; } } )" "" \
    "Bodies 'a' and 'b' of constant/spheroidProperties differ in the terms"
