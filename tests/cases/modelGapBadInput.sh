#!/bin/bash
# spheroidModelGap refuses bad input with a message naming the file and the
# line, column or entry, and writes nothing (no modelGap/ directory): a
# data file with an unknown column, a missing column, an unknown unit,
# time that does not increase, a NaN, an empty row; an effect whose bounds
# exclude its default; an unknown effect type; a misspelt dictionary entry;
# a negative fineEvaluations; a confidence outside (0, 1); an unknown
# proposeMeasurement; a widenBounds that is no switch; phases from a column the data lack, or from
# thresholds that do not increase.
# Each run stops before the first model run (seconds).
. "$(dirname "$0")/caseTestFunctions"

base=$(copyTutorial modelGap modelGap.badInput)
command -v spheroidModelGap > /dev/null || fail "spheroidModelGap is not built (./Allwmake)"
# A small valid data file (the checks stop before any fit)
mkdir -p "$base/data"
{
    echo "time[ms] strain[%] segmentStrain0[-] projectedArea[um2]"
    for i in 0 1 2 3 4 5 6 7 8 9; do echo "$i.0 0.$i 0.00$i 500$i"; done
} > "$base/data/measured.dat"

n=0
# expectFailure <what> <file> <sed expression> <grep pattern>...
expectFailure() {
    local what="$1" file="$2" expr="$3"; shift 3
    n=$((n + 1))
    local dir="$scratchRoot/modelGap.badInput.$n"
    rm -rf "$dir" && cp -r "$base" "$dir"
    sed -i "$expr" "$dir/$file" || fail "$what: cannot edit $file"
    cmp -s "$base/$file" "$dir/$file" && fail "$what: the edit '$expr' changed nothing in $file"
    if (cd "$dir" && spheroidModelGap > log 2>&1); then
        fail "$what: spheroidModelGap exited with 0 (see $dir/log)"
    fi
    grep -q "FOAM FATAL" "$dir/log" || fail "$what: no FOAM FATAL error in $dir/log"
    for pattern in "$@"; do
        grep -q -- "$pattern" "$dir/log" || fail "$what: the log does not say '$pattern' (see $dir/log)"
    done
    [ -e "$dir/modelGap" ] && fail "$what: modelGap/ was written although the input is bad"
    cmp -s "$base/constant/spheroidProperties" "$dir/constant/spheroidProperties" \
        || fail "$what: constant/spheroidProperties changed"
    pass "$what: exits non-zero, names $(printf "'%s' " "$@"), writes nothing"
}

expectFailure "unknown column" data/measured.dat '1s/segmentStrain0/segmentStrian0/' \
    "measured.dat:1:" "unknown column 'segmentStrian0'"
expectFailure "unknown unit" data/measured.dat '1s/\[%\]/[percent]/' \
    "measured.dat:1:" "unknown unit 'percent'"
expectFailure "time not increasing" data/measured.dat '5s/^3.0/1.0/' \
    "measured.dat:5:" "time does not increase"
expectFailure "NaN value" data/measured.dat '4s/ 0.2 / nan /' \
    "measured.dat:4:" "not a finite number"
expectFailure "empty row" data/measured.dat '6s/.*//' \
    "measured.dat:6" "empty row"
expectFailure "missing column" system/modelGapDict 's/^calibrate .*/observables (strain lengthX);/' \
    "missing column 'lengthX'"
expectFailure "bounds exclude the default" system/modelGapDict 's/stress (0 0 300)/stress (0 10 300)/' \
    "adhesion" "exclude its default"
expectFailure "unknown effect type" system/modelGapDict 's/type prestress;/type prestres;/' \
    "unknown effect type 'prestres'" "membraneViscosity"
expectFailure "misspelt entry" system/modelGapDict 's/^bicThreshold/bicTreshold/' \
    "bicTreshold"
expectFailure "negative fineEvaluations" system/modelGapDict 's/^fineEvaluations .*;/fineEvaluations -3;/' \
    "fineEvaluations" "must be >= 0"
expectFailure "confidence of 95 (percent for a fraction)" system/modelGapDict 's/^confidence .*;/confidence 95;/' \
    "confidence" "strictly between 0 and 1" "95"
expectFailure "unknown proposeMeasurement" system/modelGapDict 's/^proposeMeasurement .*;/proposeMeasurement sometimes;/' \
    "proposeMeasurement" "whenAmbiguous or always" "sometimes"
expectFailure "widenBounds not a switch" system/modelGapDict 's/^widenBounds .*;/widenBounds maybe;/' \
    "widenBounds" "true/false" "maybe"
expectFailure "phases from a missing column" system/modelGapDict \
    's/^rounds .*/&\nphases { column centroidZ; thresholds (1e-3 2e-3); names (approach entry inside); }/' \
    "phases" "has no column 'centroidZ'"
expectFailure "phase thresholds not increasing" system/modelGapDict \
    's/^rounds .*/&\nphases { column projectedArea; thresholds (2e-9 1e-9); names (approach entry inside); }/' \
    "thresholds" "must increase"
# Well-formed but physically wrong data (checkPlausible, src/modelGap/plausibility.h)
expectFailure "time in ms labelled [s]" data/measured.dat '1s/time\[ms\]/time[s]/' \
    "measured.dat" "1 of 10 frames" "in ms but labelled \[s\]"
expectFailure "percent labelled [-]" data/measured.dat '1s/strain\[%\]/strain[-]/; s/^9.0 0.9 /9.0 12.5 /' \
    "measured.dat" "column 'strain'" "the value 12.5" "is not a strain"
expectFailure "strain and area columns swapped" data/measured.dat \
    '1s/strain\[%\] segmentStrain0\[-\] projectedArea\[um2\]/projectedArea[um2] segmentStrain0[-] strain[%]/' \
    "measured.dat" "strain and area columns swapped"
expectFailure "area in the wrong unit" data/measured.dat '1s/projectedArea\[um2\]/projectedArea[mm2]/' \
    "measured.dat" "column 'projectedArea'" "times that of the model spheroid"
expectFailure "constant column, no Sigma" data/measured.dat 's/ 500[0-9]$/ 5000/' \
    "column 'projectedArea' is constant" "projectedAreaSigma"
