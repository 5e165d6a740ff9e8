// Which measurement would separate two candidates (issue 25, item 3): a
// design of experiments for model discrimination (Box & Hill 1967; Atkinson
// & Fedorov 1975, T-optimal designs).
//
// For candidates A and B, each at its own fit, every alternative experiment
// E below is simulated with both. If A is true, the evidence E would give
// against B is, in expectation, the chi2 of B's prediction against A's
// noise-free one at the data's noise and frame interval, B's clock offset
// refitted:
//   D_E(A||B) = min_o sum_c sum_i ((m_A,c(t_i) - m_B,c(t_i - o)) / sigma_c)^2,
// and the expected dBIC between them is min(D_E(A||B), D_E(B||A)) / c (c the
// round's overdispersion; the harder direction decides; A and B have the
// same number of parameters in the catalogue, else the difference of their
// k ln n enters alike for every E). The experiment with the largest one is
// recommended; the one as measured is the first row, for comparison.
//
// The alternatives change one thing of the experiment as measured:
//   forceDouble, forceHalf  the load's force x 2, x 1/2
//   longHold                the hold three times as long (release later)
//   fastRamp                the load's ramp three times as fast
//   cameraAlongZ            a second camera beside the first, looking along
//                           the load plane's normal Z (both loaded axes in
//                           view): the evidence of the two views adds
#ifndef MODELGAP_EXPERIMENTDESIGN_H
#define MODELGAP_EXPERIMENTDESIGN_H

#include <string>
#include <vector>

#include "compressionModel.h"
#include "gapAnalysis.h"

namespace modelGap {

struct Experiment {
  std::string name, description;
  CompressionSetup setup;
};

// The experiment as measured ("asMeasured") and its alternatives (above)
std::vector<Experiment> alternativeExperiments(const CompressionSetup& measured);
// One of them by name; std::invalid_argument listing the names otherwise
Experiment experimentByName(const CompressionSetup& measured, const std::string& name);

// D(A||B) above: b's chi2 against a as noise-free data sampled every
// `interval` s, for the observables `names` with noise `sigma`
double separation(const Series& a, const Series& b, const std::vector<std::string>& names,
                  const std::vector<double>& sigma, double interval, double maxOffset);

struct DesignRow {
  std::string experiment, description;
  bool ok = false;
  std::string message;        // why a run failed
  double ab = 0, ba = 0;      // D(A||B), D(B||A)
  double expectedDeltaBic = 0;
};

struct DesignResult {
  std::string a, b;           // the candidates' names
  std::vector<DesignRow> rows;  // asMeasured first
  int best = -1;              // the row of the largest expected dBIC
};

// Both candidates (variants at their fits) under every alternative of
// `measured` (the scoring shell), on `threads` threads
DesignResult designExperiment(const std::string& a, const ModelVariant& va, const std::string& b,
                              const ModelVariant& vb, const CompressionSetup& measured,
                              const Observations& obs, double overdispersion, double maxOffset,
                              int threads);

}  // namespace modelGap

#endif
