#!/usr/bin/env bash
# Plain DPD fluid benchmark: spheroidFoam's DPD core against LAMMPS
# pair_style dpd, same systems (Groot-Warren, density 3, a = 25,
# gamma = 4.5, kBT = 1, rc = 1, dt = 0.04), single core. Prints a table
# of particle-steps per CPU second and the ratio ours / LAMMPS. Each
# figure is the best of $SPHEROIDFOAM_BENCH_REPEATS runs (default 2), and
# for LAMMPS also the best neighbour skin (see lammps/run_lammps_bench.sh).
#
# Usage: bench/run_bench.sh [N ...]        (default 3000 30000 300000)
# Environment: SPHEROIDFOAM_BENCH_BUILD (build directory, default
# build/bench), SPHEROIDFOAM_BENCH_EXE (an already built dpdFluidBench:
# skip the build), SPHEROIDFOAM_BENCH_REPEATS, and those of the two programs.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${SPHEROIDFOAM_BENCH_BUILD:-$ROOT/build/bench}
REPEATS=${SPHEROIDFOAM_BENCH_REPEATS:-2}
SIZES=${*:-3000 30000 300000}

EXE=${SPHEROIDFOAM_BENCH_EXE:-}
if [ -z "$EXE" ]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DSPHEROIDFOAM_BENCH=ON >/dev/null
  cmake --build "$BUILD" --target dpdFluidBench -j2 >/dev/null
  EXE=$BUILD/bench/dpdFluidBench
fi

OUT=$(mktemp)
trap 'rm -f "$OUT"' EXIT
for r in $(seq "$REPEATS"); do
  "$EXE" $SIZES | tee -a "$OUT" >&2
  "$ROOT/bench/lammps/run_lammps_bench.sh" $SIZES | tee -a "$OUT" >&2
done

echo
awk -v sizes="$SIZES" '
  { rate = $6
    if (rate > best[$1, $2]) { best[$1, $2] = rate; T[$1, $2] = $7; P[$1, $2] = $8
      if ($1 == "lammps") skin[$2] = $9 }
    if ($1 == "ours") kernels = $9 }
  END {
    printf "%9s | %14s %7s %7s | %14s %7s %7s %5s | %6s\n", "N", "ours pstep/s", "T", "P",
           "LAMMPS pstep/s", "T", "P", "skin", "ratio"
    n = split(sizes, order, " ")
    for (k = 1; k <= n; ++k) { s = order[k]
      printf "%9d | %14.4g %7.4f %7.3f | %14.4g %7.4f %7.3f %5s | %6.2f\n", s,
             best["ours", s], T["ours", s], P["ours", s],
             best["lammps", s], T["lammps", s], P["lammps", s], skin[s],
             best["ours", s] / best["lammps", s] }
    printf "(our pair kernels: %s)\n", kernels
  }' "$OUT"
