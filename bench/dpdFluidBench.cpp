// Benchmark (not a test): particle-steps per second of the plain DPD fluid
// of Groot & Warren 1997 (density 3, a = 25, gamma = 4.5, kBT = 1, rc = 1,
// dt = 0.04, lambda = 0.5), single core, the same systems as
// bench/lammps/in.dpd_fluid. Prints one line per size:
//
//     ours <N> <steps> <wall s> <cpu s> <particle-steps per cpu s> <kinetic T> <pressure> <kernels>
//
// (kernels: avx512 or scalar, the pair kernels chosen on this CPU, dpdPairValues.h)
//
// Throughput is per second of process CPU time, so that a machine shared
// with other jobs does not distort it (on an idle machine cpu ~ wall);
// run_lammps_bench.sh does the same with LAMMPS's "CPU use".
// Usage: dpdFluidBench [N ...]       (default 3000 30000 300000)
// Each size runs 100 untimed steps, then max(100, P / N) timed steps with
// P = $SPHEROIDFOAM_BENCH_PSTEPS (default 1e7), as the LAMMPS script.
// $SPHEROIDFOAM_BENCH_DT overrides dt, $SPHEROIDFOAM_BENCH_SORT_EVERY the
// array sorting interval (default 20).
#include "dpdFluid.h"
#include "kernelChoice.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int k = 1; k < argc; ++k) sizes.push_back(std::atoi(argv[k]));
  if (sizes.empty()) sizes = {3000, 30000, 300000};
  const char* dtEnv = std::getenv("SPHEROIDFOAM_BENCH_DT");
  const char* sortEnv = std::getenv("SPHEROIDFOAM_BENCH_SORT_EVERY");
  const char* pstepsEnv = std::getenv("SPHEROIDFOAM_BENCH_PSTEPS");
  const double psteps = pstepsEnv ? std::atof(pstepsEnv) : 1e7;

  for (int n : sizes) {
    dpd::DpdFluidParams p;
    p.numParticles = n;
    p.density = 3.0;
    p.a = 25.0;
    p.gamma = 4.5;
    p.kBT = 1.0;
    p.rc = 1.0;
    p.dt = dtEnv ? std::atof(dtEnv) : 0.04;
    p.lambda = 0.5;
    p.seed = 12345;
    if (sortEnv) p.sortEvery = std::atoi(sortEnv);
    dpd::DpdFluid fluid(p);
    fluid.run(100);
    int steps = static_cast<int>(psteps / n);
    if (steps < 100) steps = 100;
    double tSum = 0.0, pSum = 0.0;
    timespec c0, c1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      fluid.step();
      if (k % 10 == 0) {
        tSum += fluid.kineticTemperature();
        pSum += fluid.pressure();
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    const double wall = std::chrono::duration<double>(t1 - t0).count();
    const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
    const int samples = (steps + 9) / 10;
    std::printf("ours %d %d %.3f %.3f %.4g %.4f %.3f %s\n", n, steps, wall, cpu,
                double(n) * steps / cpu, tSum / samples, pSum / samples, dpd::dpdKernelName());
    std::fflush(stdout);
  }
  return 0;
}
