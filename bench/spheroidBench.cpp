// Benchmark: steps per second of the paper's spheroid (1940-vertex shell,
// Table 1 parameters), the shell alone and with its ~6000-particle core,
// on one core. Prints figures; asserts nothing.
//
//   spheroidBench [numSteps [repeats [shell|core|both|shared]]]   (defaults 2000, 5, both)
//
// "shared": shell + core serially and on 2 thread ranks that share the
// core's pair work (SpheroidModel::setWorkShare, threadAllGather.h), in
// wall-clock time (the process's CPU time sums the threads); the pairs'
// phase per step beside it. Run it on an otherwise idle machine.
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
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "kernelChoice.h"
#include "parameterPresets.h"
#include "sphereMesh.h"
#include "spheroidModel.h"
#include "threadAllGather.h"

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

// The paper's spheroid (Table 1), with or without its core
struct PaperSpheroid {
  dpd::TriMesh mesh;
  dpd::ModelParameters params;
  explicit PaperSpheroid(bool withCore) {
    dpd::SpheroidParameters in = dpd::paperTable1();
    in.hasCore = withCore;
    mesh = dpd::makeSphere(in.numVertices, 0.5 * in.d0Model);
    params = dpd::deriveModelParameters(in, dpd::referenceShape(mesh));
  }
};

void run(const char* name, bool withCore, long steps, int repeats, double aim) {
  const PaperSpheroid s(withCore);
  dpd::SpheroidModel model(s.params, s.mesh);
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

// Shell + core serially and on numRanks threads sharing the pair work:
// median wall-clock steps/s over the repeats, and the pairs' phase
// (pairs + all-gather) per step of rank 0
void runShared(long steps, int repeats, int numRanks) {
  const PaperSpheroid s(true);
  dpd::ThreadAllGather gather(numRanks);
  for (int ranks : {1, numRanks}) {
    std::vector<std::unique_ptr<dpd::SpheroidModel>> m;
    for (int r = 0; r < ranks; ++r) {
      m.push_back(std::make_unique<dpd::SpheroidModel>(s.params, s.mesh));
      if (ranks > 1) m.back()->setWorkShare(gather.share(r));
    }
    std::vector<double> rate, pairs, exchange;
    for (int k = 0; k <= repeats; ++k) {  // k = 0: warm-up
      const dpd::StepTimes t0 = m[0]->stepTimes();
      const auto w0 = std::chrono::steady_clock::now();
      std::vector<std::thread> threads;
      for (int r = 0; r < ranks; ++r) threads.emplace_back([&m, r, steps] { m[r]->advance(steps); });
      for (auto& t : threads) t.join();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      if (k == 0) continue;
      rate.push_back(steps / wall);
      pairs.push_back((m[0]->stepTimes().corePairs - t0.corePairs) / steps);
      exchange.push_back((m[0]->stepTimes().pairExchange - t0.pairExchange) / steps);
    }
    std::printf("shell + core, %d rank%s     %8.0f steps/s wall (min %6.0f max %6.0f)  "
                "pairs %.3g s/step, their all-gather %.3g s/step\n",
                ranks, ranks > 1 ? "s" : " ", median(rate),
                *std::min_element(rate.begin(), rate.end()),
                *std::max_element(rate.begin(), rate.end()), median(pairs), median(exchange));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string which = argc > 3 ? argv[3] : "both";
  if (steps < 4 || repeats < 1 ||
      (which != "both" && which != "shell" && which != "core" && which != "shared")) {
    std::fprintf(stderr,
                 "usage: spheroidBench [numSteps >= 4 [repeats >= 1 [shell|core|both|shared]]]\n");
    return 1;
  }
  if (which == "shared") {
    std::printf("spheroidBench shared: %ld steps, %d repeats, median of wall-clock time, %s "
                "pair kernels\n",
                steps / 4, repeats, dpd::dpdKernelName());
    runShared(steps / 4, repeats, 2);
    return 0;
  }
  std::printf("spheroidBench: %ld / %ld steps, %d repeats, median of CPU time, one core, "
              "%s pair kernels\n",
              steps, steps / 4, repeats, dpd::dpdKernelName());
  if (which != "core") run("shell alone (Table 1)", false, steps, repeats, 5000.0);
  // Aims: issue 3 (shell alone), issue 27 item 6 (shell + core).
  if (which != "shell") run("shell + core (Table 1)", true, steps / 4, repeats, 2500.0);
  return 0;
}
