// Resampling, noise estimation, clock-offset fit, phases and the gap
// statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "counterRng.h"
#include "gapAnalysis.h"
#include "series.h"

using namespace modelGap;

TEST(modelGapSeries, InterpolationIsExactForLinearAndHoldsEnds) {
  const std::vector<double> t = {0, 1, 3}, y = {1, 3, 7};  // y = 1 + 2t
  EXPECT_DOUBLE_EQ(interpolate(t, y, 2.0), 5.0);
  EXPECT_DOUBLE_EQ(interpolate(t, y, 0.25), 1.5);
  EXPECT_DOUBLE_EQ(interpolate(t, y, -1.0), 1.0);
  EXPECT_DOUBLE_EQ(interpolate(t, y, 10.0), 7.0);
  const std::vector<double> r = resample(t, y, {0.5, 2.5});
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_DOUBLE_EQ(r[1], 6.0);
}

TEST(modelGapSeries, NoiseEstimateRecoversSigmaOnASmoothSignal) {
  // sin + a kink (a loading ramp), sigma 0.01; 2000 samples: the MAD
  // estimate's relative standard error is ~1.7 % x sqrt(2000/2000)... so
  // 10 % is > 5 standard errors.
  const dpd::CounterRng rng(3, 0, 0);
  std::vector<double> y(2000);
  for (int i = 0; i < 2000; ++i) {
    const double t = i / 2000.0;
    y[i] = std::sin(6 * t) + (t > 0.5 ? 2 * (t - 0.5) : 0.0) + 0.01 * rng.gaussian(i, 0);
  }
  EXPECT_NEAR(estimateNoise(y), 0.01, 0.001);
  EXPECT_THROW(estimateNoise({1, 2, 3}), std::invalid_argument);
}

TEST(modelGapSeries, OffsetFitFindsTheClockShift) {
  // model: a smooth ramp-hold-release; data: the same, shifted by 3.7 ms
  std::vector<double> tm, ym;
  for (int i = 0; i <= 300; ++i) {
    const double t = i * 1e-3;
    tm.push_back(t);
    ym.push_back(t < 0.05 ? 0 : t < 0.1 ? (t - 0.05) / 0.05 : t < 0.2 ? 1 : t < 0.25 ? (0.25 - t) / 0.05 : 0);
  }
  const double shift = 3.7e-3;
  std::vector<double> td;
  for (int i = 0; i < 120; ++i) td.push_back(i * 2.5e-3);
  Observations obs;
  obs.time = td;
  obs.names = {"strain"};
  obs.values = {std::vector<double>(td.size())};
  for (size_t i = 0; i < td.size(); ++i) obs.values[0][i] = interpolate(tm, ym, td[i] - shift);
  obs.sigma = {0.01};
  obs.sigmaEstimated = {false};
  Series m;
  m.time = tm;
  m.names = {"strain"};
  m.values = {ym};
  const OffsetFit f = fitOffset([&](double o) { return chiSquare(obs, m, o); }, 0.01, 0.5e-3);
  EXPECT_NEAR(f.offset, shift, 2e-5);
  EXPECT_LT(f.misfit, 1e-3);
}

TEST(modelGapSeries, CorrelationOfLinearAndConstant) {
  EXPECT_NEAR(correlation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-12);
  EXPECT_NEAR(correlation({1, 2, 3}, {-1, -2, -3}), -1.0, 1e-12);
  EXPECT_EQ(correlation({1, 2, 3}, {1, 1, 1}), 0.0);
}

TEST(modelGapSeries, PhasesFromPositionAndSchedule) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const std::vector<double> x = {0, 10, 20, 30, 40, 50};
  const auto p = phasesFromPosition(t, x, {15, 35}, {"approach", "inside", "exit"});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1].name, "inside");
  EXPECT_DOUBLE_EQ(p[1].start, 2);
  EXPECT_DOUBLE_EQ(p[1].end, 4);
  EXPECT_THROW(phasesFromPosition(t, x, {15}, {"a"}), std::invalid_argument);
  LoadSchedule s;
  const auto q = phasesFromSchedule(s, 0.001);
  EXPECT_EQ(q[2].name, "hold");
  EXPECT_DOUBLE_EQ(q[2].start, s.loadEnd + 0.001);
}

TEST(modelGapSeries, GapStatisticsAgainstNoise) {
  // Pure noise of the stated sigma: not significant; a 5-sigma bias: significant
  const dpd::CounterRng rng(5, 0, 0);
  Observations obs;
  Series m;
  for (int i = 0; i < 400; ++i) {
    obs.time.push_back(i);
    m.time.push_back(i);
  }
  obs.names = {"strain", "segmentStrain0"};
  m.names = obs.names;
  obs.values.assign(2, std::vector<double>(400));
  m.values.assign(2, std::vector<double>(400, 0.0));
  for (int i = 0; i < 400; ++i) {
    obs.values[0][i] = 0.01 * rng.gaussian(i, 0);
    obs.values[1][i] = (i >= 200 ? 0.05 : 0.0) + 0.01 * rng.gaussian(i, 1);
  }
  obs.sigma = {0.01, 0.01};
  obs.sigmaEstimated = {false, false};
  const auto w = analyseGap(obs, m, 0.0, {{"first", 0, 200}, {"second", 200, 400}});
  for (const WindowStats& s : w) {
    if (s.column == "strain") EXPECT_FALSE(s.significant) << s.phase << " z " << s.z;
    if (s.column == "segmentStrain0" && s.phase == "first") EXPECT_FALSE(s.significant);
    if (s.column == "segmentStrain0" && s.phase == "second") {
      EXPECT_TRUE(s.significant);
      EXPECT_NEAR(s.gap, 0.05, 0.005);
    }
  }
}

// The residual's correlation time (gapAnalysis.h) against the long-run
// variance of known processes: white noise 1, AR(1) with rho = 0.8
// (1 + rho)/(1 - rho) = 9 (the Bartlett weights and the sampling of
// 2000 rows leave it within 6-11), a bias of 2 sigma a long correlation.
TEST(modelGapSeries, ResidualCorrelationTimeOfWhiteCorrelatedAndBiasedResiduals) {
  const dpd::CounterRng rng(8, 0, 0);
  const int rows = 2000;
  auto tau = [&](const std::function<double(int, int)>& residual) {
    Observations obs;
    Series m;
    obs.names = {"strain", "segmentStrain0"};
    m.names = obs.names;
    obs.values.assign(2, std::vector<double>(rows));
    m.values.assign(2, std::vector<double>(rows, 0.0));
    for (int i = 0; i < rows; ++i) obs.time.push_back(i), m.time.push_back(i);
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < rows; ++i) obs.values[c][i] = 0.01 * residual(i, c);
    obs.sigma = {0.01, 0.01};
    obs.sigmaEstimated = {false, false};
    return residualCorrelationTime(obs, m, 0.0);
  };
  const double white = tau([&](int i, int c) { return rng.gaussian(i, c); });
  EXPECT_GE(white, 1.0);
  EXPECT_LT(white, 1.2);
  std::vector<std::vector<double>> ar(2, std::vector<double>(rows));
  const double rho = 0.8;
  for (int c = 0; c < 2; ++c) {
    ar[c][0] = rng.gaussian(0, c, 1);
    for (int i = 1; i < rows; ++i) ar[c][i] = rho * ar[c][i - 1] + std::sqrt(1 - rho * rho) * rng.gaussian(i, c, 1);
  }
  const double correlated = tau([&](int i, int c) { return ar[c][i]; });
  EXPECT_GT(correlated, 6.0);
  EXPECT_LT(correlated, 11.0);
  EXPECT_GT(tau([&](int i, int c) { return 2.0 + rng.gaussian(i, c, 2); }), 10.0);
}
