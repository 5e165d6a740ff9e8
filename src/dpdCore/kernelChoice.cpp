// Choice of the kernels' implementation (see kernelChoice.h).
#include "kernelChoice.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace dpd {

namespace {

bool cpuHasAvx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq");
#else
  return false;
#endif
}

bool choose() {
  const char* env = std::getenv("SPHEROIDFOAM_DPD_KERNELS");
  if (env && std::strcmp(env, "scalar") == 0) return false;
  if (env && *env && std::strcmp(env, "avx512") != 0)
    std::cerr << "SPHEROIDFOAM_DPD_KERNELS = '" << env
              << "' is neither scalar nor avx512: ignored, the CPU decides\n";
  return cpuHasAvx512();
}

}  // namespace

bool avx512Kernels() {
  static const bool yes = choose();
  return yes;
}

const char* dpdKernelName() { return avx512Kernels() ? "avx512" : "scalar"; }

}  // namespace dpd
