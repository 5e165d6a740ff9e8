// A gap no candidate closes (unexplainedGap.h): the resolution floor is
// the correction's RMS at the data's frames, and the residual's shape is
// found by the sparse regression on made-up residuals with a known term.
#include <gtest/gtest.h>

#include <cmath>

#include "unexplainedGap.h"

using namespace modelGap;

namespace {

// Observations of N = 10 segment strains on 0..0.22 s, every 2 ms, sigma
// 0.001; y = model + residual(t, theta_k); the model is zero.
struct Made {
  Observations obs;
  Series model;
  LoadSchedule schedule;
};
Made make(const std::function<double(double, double)>& residual) {
  Made m;
  for (int i = 0; i <= 110; ++i) m.obs.time.push_back(0.002 * i);
  m.model.time = m.obs.time;
  for (int k = 0; k < 10; ++k) {
    const std::string name = "segmentStrain" + std::to_string(k);
    const double theta = 2 * M_PI * (k + 0.5) / 10;
    m.obs.names.push_back(name);
    m.obs.sigma.push_back(0.001);
    m.obs.sigmaEstimated.push_back(false);
    std::vector<double> y;
    for (double t : m.obs.time) y.push_back(residual(t, theta));
    m.obs.values.push_back(y);
    m.model.names.push_back(name);
    m.model.values.push_back(std::vector<double>(m.obs.time.size(), 0.0));
  }
  return m;
}

}  // namespace

TEST(modelGapUnexplained, AnAsymmetryFollowingTheLoadIsFoundAndCalledAsymmetric) {
  Made m = make([](double t, double theta) {
    const LoadSchedule s;
    return 0.02 * s.factor(t) * std::cos(theta) + 0.005 * s.factor(t) * std::cos(2 * theta);
  });
  const GapShape g = describeGap(m.obs, {}, m.model, 0.0, m.schedule);
  ASSERT_FALSE(g.terms.empty());
  EXPECT_EQ(g.terms[0].time, "load");
  EXPECT_EQ(g.terms[0].pattern, "cos 1 theta");
  EXPECT_TRUE(g.terms[0].asymmetric);
  EXPECT_NEAR(g.terms[0].coefficient, 20.0, 1e-6);  // 0.02 / sigma at the peak of the load
  EXPECT_GT(g.explained, 0.999);
  EXPECT_NEAR(g.asymmetricShare, 0.02 * 0.02 / (0.02 * 0.02 + 0.005 * 0.005), 0.02);
  EXPECT_NE(g.hint.find("antisymmetric along the image horizontal u"), std::string::npos) << g.hint;
}

TEST(modelGapUnexplained, ASymmetricSetAfterTheReleaseIsNotCalledAsymmetric) {
  Made m = make([](double t, double theta) {
    return t > LoadSchedule().releaseEnd ? 0.01 * std::cos(2 * theta) : 0.0;
  });
  const GapShape g = describeGap(m.obs, {}, m.model, 0.0, m.schedule);
  ASSERT_EQ(g.terms.size(), 1u);
  EXPECT_EQ(g.terms[0].time, "after release");
  EXPECT_EQ(g.terms[0].pattern, "cos 2 theta");
  EXPECT_FALSE(g.terms[0].asymmetric);
  EXPECT_EQ(g.asymmetricShare, 0.0);
}

TEST(modelGapUnexplained, TheFloorIsTheCorrectionsRmsAtTheDataFrames) {
  Made m = make([](double, double) { return 0.0; });
  Series corr = m.model;  // 0.003 on every segment, at every time
  for (auto& v : corr.values) v.assign(v.size(), 0.003);
  EXPECT_NEAR(resolutionFloor(m.obs, corr, 0.0), 0.003, 1e-12);
  corr.values[0].assign(corr.values[0].size(), 0.0);  // one column without: mean over the columns
  EXPECT_NEAR(resolutionFloor(m.obs, corr, 0.0), std::sqrt(9 * 0.003 * 0.003 / 10), 1e-12);
}
