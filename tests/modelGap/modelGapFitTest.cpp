// NLopt fit with uncertainties, and the information criteria, on an
// analytic "model" (no DPD, relaxationModel.h).
#include <gtest/gtest.h>

#include <cmath>

#include "fit.h"
#include "relaxationModel.h"

using namespace modelGap;
using namespace modelGapTest;

TEST(modelGapFit, RecoversParametersOffsetAndUncertainty) {
  // Truth A = 1.6, tau = 2.5 (x 0.01 s), offset 3 ms, sigma 0.02: the fit
  // must land within 4 standard uncertainties and the uncertainties must
  // be of the right size (the spread over 8 seeds, each within 4 sigma).
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Observations o = data(1.6, 2.5, 3e-3, 0.02, seed);
    FitOptions fo;
    fo.maxOffset = 0.01;
    fo.maxEvaluations = 80;
    const FitResult r = fitParameters(o, model, {amplitude(), timeConstant()}, {1, 1}, ModelVariant{}, fo);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_TRUE(std::isfinite(r.sigmas[0]) && std::isfinite(r.sigmas[1]));
    EXPECT_NEAR(r.offset, 3e-3, 1e-3) << "A " << r.values[0] << " tau " << r.values[1] << " chi2 " << r.chi2
                                      << " runs " << r.evaluations;
    if (std::abs(r.values[0] - 1.6) < 4 * r.sigmas[0] && std::abs(r.values[1] - 2.5) < 4 * r.sigmas[1]) ++within;
    EXPECT_LT(r.sigmas[0], 0.05);  // expected ~0.005
    EXPECT_GT(r.sigmas[0], 0.0005);
  }
  EXPECT_EQ(within, 8);
}

TEST(modelGapFit, FailedStartIsReported) {
  const ModelFunction bad = [](const ModelVariant&) -> Series { throw std::runtime_error("unstable"); };
  const Observations o = data(1, 1, 0, 0.01, 1);
  const FitResult r = fitParameters(o, bad, {amplitude()}, {1}, ModelVariant{}, FitOptions{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("unstable"), std::string::npos);
}

TEST(modelGapFit, BicChargesForParameters) {
  EXPECT_DOUBLE_EQ(bic(100, 2, 1000), 100 + 2 * std::log(1000.0));
  EXPECT_DOUBLE_EQ(aic(100, 2), 104);
  // A nested model that gains nothing loses by ln n per extra parameter
  EXPECT_NEAR(bic(100, 2, 1000) - bic(100, 3, 1000), -std::log(1000.0), 1e-12);
}

TEST(modelGapFit, ExtraParameterWithoutSignalIsNotSelected) {
  // Data made with tau = 1 (the default): freeing tau must not clear dBIC 10
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Observations o = data(1.3, 1.0, 2e-3, 0.02, 100 + seed);
    FitOptions fo;
    fo.maxOffset = 0.01;
    fo.uncertainties = false;
    const FitResult base = fitParameters(o, model, {amplitude()}, {1}, ModelVariant{}, fo);
    const FitResult more = fitParameters(o, model, {amplitude(), timeConstant()}, {1, 1}, ModelVariant{}, fo);
    ASSERT_TRUE(base.ok && more.ok);
    const int n = o.numSamples();
    EXPECT_LT(bic(base.chi2, 2, n) - bic(more.chi2, 3, n), 10.0) << "seed " << seed;
  }
  // ... but with tau = 2 it must
  const Observations o = data(1.3, 2.0, 2e-3, 0.02, 7);
  FitOptions fo;
  fo.maxOffset = 0.01;
  fo.uncertainties = false;
  const FitResult base = fitParameters(o, model, {amplitude()}, {1}, ModelVariant{}, fo);
  const FitResult more = fitParameters(o, model, {amplitude(), timeConstant()}, {1, 1}, ModelVariant{}, fo);
  EXPECT_GT(bic(base.chi2, 2, o.numSamples()) - bic(more.chi2, 3, o.numSamples()), 10.0);
}


// Quasi-likelihood scores (fit.h): c is the best model's chi2/dof, never
// below 1; dividing the chi2 of data whose residual is 3 x the noise by
// c = 3 gives back the scores of the same models on data at the noise.
TEST(modelGapFit, OverdispersionIsTheBestModelsChi2PerDof) {
  EXPECT_NEAR(overdispersion({300, 290, 500}, {2, 3, 3}, 100), 290.0 / 97, 1e-12);
  EXPECT_DOUBLE_EQ(overdispersion({90, 80}, {2, 3}, 100), 1.0);  // at the noise: 1
  EXPECT_DOUBLE_EQ(overdispersion({}, {}, 100), 1.0);
  // the long-run form: c x the best model's residual correlation time
  EXPECT_NEAR(overdispersion({300, 290, 500}, {2, 3, 3}, 100, 4.0), 4 * 290.0 / 97, 1e-12);
  EXPECT_NEAR(overdispersion({90, 80}, {2, 3}, 100, 2.0), 2 * 80.0 / 97, 1e-12);
  EXPECT_EQ(bestFittingModel({300, 290, 500}, {2, 3, 3}, 100), 1);
  EXPECT_EQ(bestFittingModel({}, {}, 100), -1);
  const int n = 1000;
  const double base = 1000, cand = 980;  // a gain of 20 at the noise
  const double c = overdispersion({3 * base, 3 * cand}, {2, 3}, n);
  const double atNoise = bic(base, 2, n) - bic(cand, 3, n);
  const double scaled = bic(3 * base / c, 2, n) - bic(3 * cand / c, 3, n);
  EXPECT_NEAR(c, 3 * cand / (n - 3), 1e-12);
  EXPECT_NEAR(scaled, 3 * (base - cand) / c - std::log(double(n)), 1e-9);
  EXPECT_LT(scaled, bic(3 * base, 2, n) - bic(3 * cand, 3, n));  // less than at face value
  EXPECT_NEAR(scaled, atNoise, 0.1 * std::abs(atNoise) + 0.5);   // c = 2.94: near the noise's
}
