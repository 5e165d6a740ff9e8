// Profile-likelihood intervals (profile.h) and the curvature's correlations
// (fit.h) on the analytic relaxation model (relaxationModel.h): against
// the exact interval of a linear parameter, their coverage over seeds,
// a parameter the data do not see, the overdispersion, and a trade-off.
#include <gtest/gtest.h>

#include <cmath>

#include "fit.h"
#include "profile.h"
#include "relaxationModel.h"

using namespace modelGap;
using namespace modelGapTest;

namespace {

FitOptions fitOptions() {
  FitOptions fo;
  fo.maxOffset = 0.01;
  fo.maxEvaluations = 80;
  return fo;
}

ProfileOptions profileOptions() {
  ProfileOptions po;
  po.maxOffset = 0.01;
  po.evaluations = 30;
  po.bisections = 4;
  return po;
}

// A parameter the relaxation does not read
FreeParameter unseen() {
  return logParameter("unseen", 0.1, 10, [](ModelVariant& v, double x) { v.bendingFactor = x; });
}

}  // namespace

// y = A g(t) is linear in A: the profile's 95 % interval is the fit
// +- 1.96 sigma (sigma from the curvature, the same misfit), up to the
// log coordinate's small asymmetry
TEST(modelGapProfile, LinearParameterGivesTheGaussianInterval) {
  const Observations o = data(1.6, 2.5, 3e-3, 0.02, 5);
  ModelVariant base;
  base.membraneViscosityFactor = 2.5;  // tau fixed at the truth
  const FitResult r = fitParameters(o, model, {amplitude()}, {1}, base, fitOptions());
  ASSERT_TRUE(r.ok && std::isfinite(r.sigmas[0]));
  const ProfileInterval p = profileInterval(o, model, {amplitude()}, r.values, 0, base, 1.0, profileOptions());
  ASSERT_TRUE(p.ok) << p.message;
  EXPECT_FALSE(p.lowerOpen || p.upperOpen);
  EXPECT_NEAR(p.confidence, 0.95, 0.001);
  EXPECT_NEAR(p.upper - r.values[0], 1.96 * r.sigmas[0], 0.15 * 1.96 * r.sigmas[0]);
  EXPECT_NEAR(r.values[0] - p.lower, 1.96 * r.sigmas[0], 0.15 * 1.96 * r.sigmas[0]);
  EXPECT_TRUE(p.contains(p.best));
}

// tau with A refitted at every point (a nonlinear profile): the 95 %
// interval must hold the truth in about 95 % of 40 seeds (binomial: 38
// expected, 34 is three standard deviations below). Without the clock
// offset, whose change point at the onset makes the misfit non-regular
// (Wilks' theorem, on which the quantile rests, needs a smooth one)
TEST(modelGapProfile, IntervalCoversTheTruthOverSeeds) {
  int covered = 0, closed = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Observations o = data(1.6, 2.5, 0, 0.02, 300 + seed);
    FitOptions fo = fitOptions();
    fo.maxOffset = 0;
    fo.uncertainties = false;
    const std::vector<FreeParameter> ps{amplitude(), timeConstant()};
    const FitResult r = fitParameters(o, model, ps, {1, 1}, ModelVariant{}, fo);
    ASSERT_TRUE(r.ok);
    ProfileOptions po = profileOptions();
    po.maxOffset = 0;
    const ProfileInterval p = profileInterval(o, model, ps, r.values, 1, ModelVariant{}, 1.0, po, 1);
    ASSERT_TRUE(p.ok) << p.message;
    if (p.contains(2.5)) ++covered;
    if (!p.lowerOpen && !p.upperOpen && p.upper / p.lower < 1.5) ++closed;
  }
  EXPECT_GE(covered, 34);
  EXPECT_EQ(closed, 40);  // informative, not the whole range
}

// A parameter the model does not read: the profile is flat, and the
// interval is the whole range, open at both bounds
TEST(modelGapProfile, UnidentifiedParameterIsOpenAtBothBounds) {
  const Observations o = data(1.6, 2.5, 3e-3, 0.02, 9);
  const std::vector<FreeParameter> ps{amplitude(), unseen()};
  ModelVariant base;
  base.membraneViscosityFactor = 2.5;
  FitOptions fo = fitOptions();
  fo.uncertainties = false;
  const FitResult r = fitParameters(o, model, ps, {1, 1}, base, fo);
  ASSERT_TRUE(r.ok);
  const ProfileInterval p = profileInterval(o, model, ps, r.values, 1, base, 1.0, profileOptions());
  ASSERT_TRUE(p.ok);
  EXPECT_TRUE(p.lowerOpen && p.upperOpen);
  EXPECT_NEAR(p.lower, 0.1, 1e-9);
  EXPECT_NEAR(p.upper, 10, 1e-9);
  EXPECT_NE(describe(p).find("open at"), std::string::npos);
}

// Overdispersion c: the chi2 rise is q c, so a quadratic profile's
// interval is sqrt(c) times wider (here c = 4: twice)
TEST(modelGapProfile, OverdispersionWidensBySqrtC) {
  const Observations o = data(1.6, 2.5, 3e-3, 0.02, 5);
  ModelVariant base;
  base.membraneViscosityFactor = 2.5;
  FitOptions fo = fitOptions();
  fo.uncertainties = false;
  const FitResult r = fitParameters(o, model, {amplitude()}, {1}, base, fo);
  const ProfileInterval p1 = profileInterval(o, model, {amplitude()}, r.values, 0, base, 1.0, profileOptions());
  const ProfileInterval p4 = profileInterval(o, model, {amplitude()}, r.values, 0, base, 4.0, profileOptions());
  ASSERT_TRUE(p1.ok && p4.ok);
  EXPECT_NEAR(p4.level, 4 * p1.level, 1e-12);
  EXPECT_NEAR((p4.upper - p4.lower) / (p1.upper - p1.lower), 2.0, 0.2);
}

// Only the start of the relaxation (t - 0.05 s up to one tau): y is near
// A t / tau, so A and tau trade off; the curvature gives a strong positive
// correlation and a weak direction along which both grow together
TEST(modelGapProfile, TradeOffGivesCorrelationAndWeakDirection) {
  const Observations o = data(1.6, 5, 0, 0.002, 11, 90, 1e-3);
  FitOptions fo = fitOptions();
  fo.maxOffset = 5e-3;
  const std::vector<FreeParameter> ps{amplitude(), timeConstant()};
  const FitResult r = fitParameters(o, model, ps, {1.6, 5}, ModelVariant{}, fo);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.correlations.size(), 4u);
  EXPECT_GT(r.correlations[1], 0.8);
  ASSERT_EQ(r.weakDirection.size(), 2u);
  EXPECT_GT(r.weakDirection[0], 0.4);
  EXPECT_GT(r.weakDirection[1], 0.4);
  // and in well-resolved data the two are nearly independent
  const Observations full = data(1.6, 2.5, 3e-3, 0.02, 5);
  const FitResult rf = fitParameters(full, model, ps, {1, 1}, ModelVariant{}, fitOptions());
  ASSERT_EQ(rf.correlations.size(), 4u);
  EXPECT_LT(std::abs(rf.correlations[1]), 0.8);
}

// The model-error allowance is added to both ends and clamped to the
// parameter's bounds, where the end becomes open
TEST(modelGapProfile, WidenAddsTheAllowanceWithinTheBounds) {
  ProfileInterval p;
  p.ok = true;
  p.profileLower = p.lower = 1.0, p.profileUpper = p.upper = 2.0;
  FreeParameter par = amplitude();  // bounds 0.2 to 5
  widen(p, par, 0.5);
  EXPECT_DOUBLE_EQ(p.lower, 0.5);
  EXPECT_DOUBLE_EQ(p.upper, 2.5);
  EXPECT_FALSE(p.lowerOpen || p.upperOpen);
  widen(p, par, 1.0);  // from the profile's ends, not cumulative
  EXPECT_DOUBLE_EQ(p.lower, 0.2);
  EXPECT_DOUBLE_EQ(p.upper, 3.0);
  EXPECT_TRUE(p.lowerOpen);
  EXPECT_FALSE(p.upperOpen);
  EXPECT_DOUBLE_EQ(p.modelError, 1.0);
}

TEST(modelGapProfile, ChiSquareQuantileOfOneDegreeOfFreedom) {
  EXPECT_NEAR(chiSquareQuantile(0.95), 3.841459, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.6826895), 1.0, 1e-5);  // one sigma
  EXPECT_NEAR(chiSquareQuantile(0.99), 6.634897, 1e-5);
  EXPECT_THROW(chiSquareQuantile(1.0), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(0.0), std::invalid_argument);
}
