#!/bin/bash
# Writes that survive SIGKILL (spheroidState::markComplete): a run of
# tutorials/spheroidBox, writing every second step with 17 digits, is
# killed with SIGKILL at random moments, many of them during a write.
# After each kill:
# - a start from a latest time without the marker 'complete' (a write cut
#   short) is refused, and writes nothing;
# - the times without the marker are removed (the first, 0, holds the
#   user's fields: a first spheroid write cut short there is replaced by
#   the next start) and the run continues (startFrom latestTime).
# At the end the fluid fields and the spheroid state are identical, bit for
# bit, to those of the uninterrupted run. dpdSpheroidFoam is killed the
# same way. KILL_SEED=<n> repeats a sequence of kill moments.
. "$(dirname "$0")/caseTestFunctions"

RANDOM=${KILL_SEED:-$$}
echo "kill moments from KILL_SEED=$RANDOM"

endTime=0.02
setUp() {  # setUp <dir>
    cd "$1" || exit 1
    foamDictionary -entry velocity -set "(1e-3 0 0)" constant/spheroidProperties >/dev/null
    foamDictionary -entry writePrecision -set 17 system/controlDict >/dev/null
    foamDictionary -entry writeInterval -set 2 system/controlDict >/dev/null
    foamDictionary -entry endTime -set $endTime system/controlDict >/dev/null
    cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1
}

# times <case>: its time directories, in order
times() { (cd "$1" && ls -d [0-9]* 2>/dev/null | grep -E "^[0-9.eE+-]+$" | sort -g); }

# killedRuns <case> <solver> <kills> <shortest> <longest delay [s]>:
# kills the solver as often, then lets it finish; prints the number of
# times it found cut short
killedRuns() {
    local dir=$1 solver=$2 kills=$3 lo=$4 hi=$5 cut=0 k delay t before first
    for ((k = 1; k <= kills; k++)); do
        # the first kill early, in the start-up or its first write
        delay=$(awk -v r=$RANDOM -v lo="$lo" -v hi="$hi" -v k=$k \
            'BEGIN { if (k == 1) { lo = 0.02; hi = 0.3 }
                     printf "%.3f", lo + (hi - lo) * r / 32767 }')
        (cd "$dir" && exec $solver > log.run$k 2>&1) &
        local pid=$!
        sleep "$delay"
        kill -KILL $pid 2>/dev/null
        wait $pid 2>/dev/null
        grep -q "^End" "$dir/log.run$k" && break

        # The first time (0) holds the user's fields; a spheroid write cut
        # short there is a fresh start's, which the next start replaces
        first=$(times "$dir" | head -1)
        t=$(times "$dir" | tail -1)
        if [ "$t" != "$first" ] && [ ! -f "$dir/$t/spheroid/complete" ]; then
            cut=$((cut + 1))
            before=$(times "$dir" | tr '\n' ' ')
            (cd "$dir" && $solver > log.refused$k 2>&1) \
                && fail "$solver: a start from $t, cut short by the kill after $delay s, was accepted (see $dir/log.refused$k)"
            grep -q "holds no complete spheroid state" "$dir/log.refused$k" \
                || fail "$solver: the start from $t failed, but not for its missing marker (see $dir/log.refused$k)"
            [ "$(times "$dir" | tr '\n' ' ')" = "$before" ] \
                || fail "$solver: the refused start from $t wrote a time"
        fi
        for t in $(times "$dir" | tail -n +2); do
            [ -f "$dir/$t/spheroid/complete" ] || rm -rf "${dir:?}/$t"
        done
    done
    (cd "$dir" && $solver > log.last 2>&1) || fail "$solver: the last continuation failed (see $dir/log.last)"
    echo "$cut"
}

# sameFiles <a> <b> <files...>: fails unless each is identical in both
sameFiles() {
    local a=$1 b=$2 f
    shift 2
    for f in "$@"; do
        cmp -s "$a/$f" "$b/$f" || fail "$(basename "$b")/$f differs from the uninterrupted run"
    done
}

# spheroidFoam
a=$(copyTutorial spheroidBox spheroidFoamKill.uninterrupted)
(setUp "$a" && spheroidFoam > log.spheroidFoam 2>&1) || fail "uninterrupted run (see $a)"
b=$(copyTutorial spheroidBox spheroidFoamKill.killed)
(setUp "$b") || fail "set-up of $b"
cut=$(killedRuns "$b" spheroidFoam 20 0.15 1.2) || exit 1
echo "spheroidFoam: 20 kills, $cut of them in a write"
sameFiles "$a/$endTime" "$b/$endTime" U p phi \
    spheroid/positions spheroid/velocities spheroid/forces spheroid/coupling
pass "spheroidFoam killed 20 times: U, p, phi and the spheroid state at $endTime identical"

# dpdSpheroidFoam: the compression case, writing often
dpdSetUp() {
    cd "$1" || exit 1
    foamDictionary -entry startFrom -set latestTime system/controlDict >/dev/null
    foamDictionary -entry endTime -set 0.02 system/controlDict >/dev/null
    foamDictionary -entry writeControl -set timeStep system/controlDict >/dev/null
    foamDictionary -entry writeInterval -set 20 system/controlDict >/dev/null
}
c=$(copyTutorial spheroidCompression spheroidFoamKill.dpd.uninterrupted)
(dpdSetUp "$c" && dpdSpheroidFoam > log.dpd 2>&1) || fail "dpdSpheroidFoam: uninterrupted run (see $c)"
last=$(times "$c" | tail -1)
d=$(copyTutorial spheroidCompression spheroidFoamKill.dpd.killed)
(dpdSetUp "$d") || fail "set-up of $d"
cut=$(killedRuns "$d" dpdSpheroidFoam 8 0.3 1.5) || exit 1
echo "dpdSpheroidFoam: 8 kills, $cut of them in a write"
[ "$(times "$d" | tail -1)" = "$last" ] || fail "dpdSpheroidFoam: the killed run did not reach $last"
sameFiles "$c/$last" "$d/$last" spheroid/positions spheroid/velocities spheroid/forces
pass "dpdSpheroidFoam killed 8 times: the spheroid state at $last identical"
