// Which implementation of the hot kernels runs (cellHits.h, dpdPairValues.h).
//
// Description
//     The AVX-512 kernels (F, VL and DQ) where the CPU has them, else the
//     portable ones (SSE2, every x86-64 CPU). They compute bitwise the same
//     numbers; the environment variable SPHEROIDFOAM_DPD_KERNELS=scalar
//     forces the portable ones (to measure them, or to rule them out),
//     =avx512 or unset takes the AVX-512 ones where possible. Decided once,
//     at the first call.
//
// SourceFiles
//     kernelChoice.cpp
#ifndef DPDCORE_KERNELCHOICE_H
#define DPDCORE_KERNELCHOICE_H

namespace dpd {

bool avx512Kernels();

// "avx512" or "scalar"
const char* dpdKernelName();

}  // namespace dpd

#endif
