// Benchmark: steps per second of the paper's spheroid (1940-vertex shell,
// Table 1 parameters), the shell alone and with its ~6000-particle core,
// on one core. Prints figures; asserts nothing.
//
//   spheroidBench [numSteps [repeats [shell|core|both]]]   (defaults 2000, 5, both)
//
// ("shell" or "core" runs one case only, e.g. under
//  valgrind --tool=callgrind --toggle-collect='dpd::SpheroidModel::step()'.)
//
// Each case is built once, warmed up for 100 steps, then timed `repeats`
// times (numSteps steps for the shell alone, numSteps / 4 with the core).
// The figure is the MEDIAN over the repeats of steps per second of CPU time
// (CLOCK_PROCESS_CPUTIME_ID: the machine is shared, wall-clock time counts
// the other users' jobs too); min and max are printed beside it, and the
// wall-clock median for reference. Aims (issue 3): >= 5000 steps/s for the
// shell alone, >= 1000 steps/s for shell + core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "kernelChoice.h"
#include "parameterPresets.h"
#include "sphereMesh.h"
#include "spheroidModel.h"

namespace {

double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run(const char* name, bool withCore, long steps, int repeats, double aim) {
  dpd::SpheroidParameters in = dpd::paperTable1();
  in.hasCore = withCore;
  const dpd::TriMesh mesh = dpd::makeSphere(in.numVertices, 0.5 * in.d0Model);
  const dpd::ModelParameters p = dpd::deriveModelParameters(in, dpd::referenceShape(mesh));
  dpd::SpheroidModel model(p, mesh);
  model.advance(100);  // warm-up
  std::vector<double> cpuRate, wallRate;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    model.advance(steps);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpuRate.push_back(steps / (cpuSeconds() - c0));
    wallRate.push_back(steps / wall);
  }
  const double med = median(cpuRate);
  const int n = model.numShell() + model.numCore();
  std::printf("%-24s %5d + %5d  %8.0f steps/s CPU (min %6.0f max %6.0f)  wall %6.0f  "
              "%9.3g particle-steps/s  aim %5.0f: %s\n",
              name, model.numShell(), model.numCore(), med,
              *std::min_element(cpuRate.begin(), cpuRate.end()),
              *std::max_element(cpuRate.begin(), cpuRate.end()), median(wallRate),
              med * n, aim, med >= aim ? "met" : "NOT met");
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string which = argc > 3 ? argv[3] : "both";
  if (steps < 4 || repeats < 1 || (which != "both" && which != "shell" && which != "core")) {
    std::fprintf(stderr, "usage: spheroidBench [numSteps >= 4 [repeats >= 1 [shell|core|both]]]\n");
    return 1;
  }
  std::printf("spheroidBench: %ld / %ld steps, %d repeats, median of CPU time, one core, "
              "%s pair kernels\n",
              steps, steps / 4, repeats, dpd::dpdKernelName());
  if (which != "core") run("shell alone (Table 1)", false, steps, repeats, 5000.0);
  // Aims: issue 3 (shell alone), issue 27 item 6 (shell + core).
  if (which != "shell") run("shell + core (Table 1)", true, steps / 4, repeats, 2500.0);
  return 0;
}
