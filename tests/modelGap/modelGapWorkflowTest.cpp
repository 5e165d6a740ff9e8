// The two-shell fit of the workflow (workflow.h): on data made by a finer
// shell at another shear modulus, the recalibration that ends with a fit of
// the fine shell recovers that modulus and fits the data better than the
// coarse shell with the correction frozen at the model as given.
// A 42-vertex model, a 162-vertex "measurement", a 70 ms schedule.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic.h"
#include "workflow.h"

using namespace modelGap;

namespace {

CompressionSetup shell(int nv, std::uint64_t seed) {
  CompressionSetup c = smallShellSetup(nv, seed);
  c.schedule = {0.01, 0.02, 0.04, 0.05, 0.07};
  c.sampleInterval = 0.0025;
  return c;
}

Observations fromSeries(const Series& s, double sigma) {
  Observations o;
  o.file = "fine shell";
  o.time = s.time;
  for (const char* n : {"strain", "segmentStrain0", "segmentStrain2"}) {
    o.names.push_back(n);
    o.values.push_back(s.values[s.find(n)]);
    o.sigma.push_back(sigma);
    o.sigmaEstimated.push_back(false);
  }
  return o;
}

WorkflowResult recalibrate(const Observations& obs, int fineEvaluations) {
  WorkflowOptions w;
  w.calibration = {makeCalibration("shearModulus")};
  w.threads = 1;
  w.verbose = false;
  w.fit.maxEvaluations = 20;
  w.fit.maxOffset = 0.002;
  w.modelErrorVertices = 162;
  w.fineEvaluations = fineEvaluations;
  return runWorkflow(obs, shell(42, 1), w);
}

}  // namespace

TEST(modelGapWorkflow, FineShellStageRecoversTheFineShellsModulus) {
  ModelVariant truth;
  truth.shearModulusFactor = 0.6;
  const Observations obs = fromSeries(simulateCompression(shell(162, 5), truth), 1e-3);
  const WorkflowResult frozen = recalibrate(obs, 0), updated = recalibrate(obs, 12);
  const FitResult& f0 = frozen.rounds.at(0).calibrated;
  const FitResult& f2 = updated.rounds.at(0).calibrated;
  ASSERT_TRUE(f0.ok && f2.ok);
  // The modulus of the data within 5 %, closer than with the frozen one
  EXPECT_NEAR(f2.values[0], 0.6, 0.03) << "frozen: " << f0.values[0];
  EXPECT_LT(std::abs(f2.values[0] - 0.6), std::abs(f0.values[0] - 0.6));
  EXPECT_LT(f2.chi2, f0.chi2);
  // The as-given model is the same in both (the correction at the start)
  EXPECT_NEAR(frozen.rounds[0].original.chi2, updated.rounds[0].original.chi2,
              1e-9 * frozen.rounds[0].original.chi2);
}
