#!/bin/bash
# The spheroid's trajectory is bitwise the same with the portable and with
# the AVX-512 kernels (kernelChoice.h): the fingerprint of every bit of its
# positions, velocities, forces and energies (bench/spheroidFingerprint.cpp)
# from a run with each. Usage: kernelChoice.sh <fingerprint executable>
set -u
exe=$1
scalar=$(SPHEROIDFOAM_DPD_KERNELS=scalar "$exe" 120) || { echo "FAIL: scalar run"; exit 1; }
vector=$(SPHEROIDFOAM_DPD_KERNELS=avx512 "$exe" 120) || { echo "FAIL: avx512 run"; exit 1; }
echo "scalar: $scalar"
echo "avx512: $vector"
grep -q "state" <<<"$scalar" || { echo "FAIL: no fingerprint printed"; exit 1; }
if [ "$scalar" != "$vector" ]; then
  echo "FAIL: the two kernels ran different trajectories"
  exit 1
fi
grep -q avx512 /proc/cpuinfo 2>/dev/null || echo "note: this CPU has no AVX-512, both runs were portable"
echo "PASS"
