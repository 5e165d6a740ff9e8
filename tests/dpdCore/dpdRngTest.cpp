// Counter-based RNG (counterRng.h): symmetry, determinism and quick
// statistics. Tolerances are 5 standard errors of the estimator (or more
// where stated), so a correct generator fails with probability < 1e-6.
#include "counterRng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using dpd::CounterRng;

TEST(DpdRng, SymmetricInPairAndDeterministic) {
  const CounterRng r(42, 7, dpd::rngStream::dpdPair);
  const CounterRng same(42, 7, dpd::rngStream::dpdPair);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      EXPECT_EQ(r.bits(i, j), r.bits(j, i));
      EXPECT_EQ(r.bits(i, j, 3), r.bits(j, i, 3));
      EXPECT_EQ(r.bits(i, j), same.bits(i, j));
    }
}

TEST(DpdRng, BitsOrderedIsBitsForOrderedPairs) {
  // bitsOrdered(lo, hi) skips the ordering of bits(i, j): the same number
  // for lo <= hi (including large indices, whose high bit is set in 32 bits).
  const CounterRng r(42, 7, dpd::rngStream::membraneViscosity);
  for (int i = 0; i < 60; ++i)
    for (int j = i; j < 60; ++j) EXPECT_EQ(r.bitsOrdered(i, j), r.bits(j, i));
  EXPECT_EQ(r.bitsOrdered(5, 2147483000), r.bits(2147483000, 5));
}

TEST(DpdRng, SeedStepStreamAndSubCounterAllChangeTheNumbers) {
  const CounterRng base(1, 0, 1);
  const CounterRng seed2(2, 0, 1), step2(1, 1, 1), stream2(1, 0, 2);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto b = base.bits(i, i + 1);
    equal += b == seed2.bits(i, i + 1);
    equal += b == step2.bits(i, i + 1);
    equal += b == stream2.bits(i, i + 1);
    equal += b == base.bits(i, i + 1, 1);
    equal += b == base.bits(i, i + 2);
  }
  EXPECT_EQ(equal, 0);
  // Distinct pairs give distinct 64-bit words (a bijection of the counter).
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 200; ++i)
    for (int j = i; j < 200; ++j) seen.insert(base.bits(i, j));
  EXPECT_EQ(seen.size(), 200u * 201u / 2u);
}

namespace {

struct Moments {
  double mean = 0, var = 0, min = 1e300, max = -1e300;
};

template <class Draw>
Moments moments(int n, Draw draw) {
  double s = 0, s2 = 0;
  Moments m;
  for (int k = 0; k < n; ++k) {
    const double x = draw(k);
    s += x;
    s2 += x * x;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.mean = s / n;
  m.var = s2 / n - m.mean * m.mean;
  return m;
}

}  // namespace

TEST(DpdRng, UniformMeanVarianceRange) {
  const int n = 1000000;
  const CounterRng r(3, 11, 1);
  const Moments u = moments(n, [&](int k) { return r.uniform(k / 1000, k % 1000 + 1000); });
  EXPECT_NEAR(u.mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(u.var, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));  // var of (u-1/2)^2 is 1/180
  EXPECT_GE(u.min, 0.0);
  EXPECT_LT(u.max, 1.0);
}

TEST(DpdRng, UnitUniformAndGaussianHaveZeroMeanUnitVariance) {
  const int n = 1000000;
  const CounterRng r(5, 2, 2);
  const Moments u = moments(n, [&](int k) { return r.uniformUnit(k, k); });
  EXPECT_NEAR(u.mean, 0.0, 5 / std::sqrt(double(n)));
  EXPECT_NEAR(u.var, 1.0, 5 * std::sqrt(0.8 / n));  // fourth moment 9/5
  EXPECT_GE(u.min, -std::sqrt(3.0));
  EXPECT_LT(u.max, std::sqrt(3.0));

  const Moments g = moments(n, [&](int k) { return r.gaussian(k, 7); });
  EXPECT_NEAR(g.mean, 0.0, 5 / std::sqrt(double(n)));
  EXPECT_NEAR(g.var, 1.0, 5 * std::sqrt(2.0 / n));
  // Fourth moment of a normal is 3 (checks the shape, not only the variance).
  const Moments g4 = moments(n, [&](int k) { const double z = r.gaussian(k, 7); return z * z * z * z; });
  EXPECT_NEAR(g4.mean, 3.0, 5 * std::sqrt(96.0 / n));
}

TEST(DpdRng, NeighbouringCountersAreUncorrelated) {
  // Lag-1 correlations along the pair index, the step, and the sub-counter
  // k: each should be 0 within 5 / sqrt(n).
  const int n = 400000;
  const double tol = 5 / std::sqrt(double(n));
  double cPair = 0, cStep = 0, cSub = 0, cSwap = 0;
  const CounterRng r0(9, 100, 1), r1(9, 101, 1);
  for (int k = 0; k < n; ++k) {
    const double a = r0.uniformUnit(k, 123456);
    cPair += a * r0.uniformUnit(k + 1, 123456);
    cStep += a * r1.uniformUnit(k, 123456);
    cSub += a * r0.uniformUnit(k, 123456, 1);
    cSwap += a * r0.uniformUnit(123456, k + 123457);  // (i, j) vs (j, i+1)-type neighbour
  }
  EXPECT_NEAR(cPair / n, 0.0, tol);
  EXPECT_NEAR(cStep / n, 0.0, tol);
  EXPECT_NEAR(cSub / n, 0.0, tol);
  EXPECT_NEAR(cSwap / n, 0.0, tol);
}

TEST(DpdRng, BitsAreBalanced) {
  // Each of the 64 bits is set with probability 1/2 (5 sigma, 64 bits:
  // family-wise false alarm < 4e-5).
  const int n = 100000;
  const CounterRng r(77, 0, 3);
  int count[64] = {};
  for (int k = 0; k < n; ++k) {
    const auto b = r.bits(k, k + 1);
    for (int bit = 0; bit < 64; ++bit) count[bit] += (b >> bit) & 1;
  }
  for (int bit = 0; bit < 64; ++bit) EXPECT_NEAR(count[bit], n / 2.0, 5 * std::sqrt(n / 4.0)) << bit;
}
