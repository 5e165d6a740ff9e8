#!/bin/bash
# The object compiled with -mavx512f (src/dpdCore/membraneEdgeAvx512.cpp)
# must define no symbol that another translation unit could also define:
# an inline function emitted there would carry AVX-512 instructions, and
# the linker could keep that copy for the portable code too (an illegal
# instruction on a CPU without AVX-512). Only its own entry points,
# membraneEdgeBlocksAvx512<M, PerHinge>, may be visible.
# Usage: avx512Symbols.sh <object file>
set -u
obj=$1
[ -f "$obj" ] || { echo "FAIL: no object $obj"; exit 1; }
visible=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[A-Z]$/' | cut -d' ' -f3-)
[ -n "$visible" ] || { echo "FAIL: no entry point defined in $obj"; exit 1; }
echo "$visible"
other=$(grep -v "^int dpd::detail::membraneEdgeBlocksAvx512<" <<<"$visible")
if [ -n "$other" ]; then
  echo "FAIL: symbols other than the entry points are visible:"
  echo "$other"
  exit 1
fi
echo "PASS"
