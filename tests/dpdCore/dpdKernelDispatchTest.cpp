// The kernels chosen at run time (cellHits.h, dpdPairValues.h) against
// their portable versions: the same hits and the same pair values, bit for
// bit, including the masked tail of a pass of eight and r = 0. On a CPU
// without AVX-512 both are the portable kernel and the tests are skipped.
#include "cellHits.h"
#include "counterRng.h"
#include "dpdPairValues.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace {

TEST(KernelDispatch, HitScanFindsTheSameHitsAsThePortableScan) {
  if (dpd::hitScan() == &dpd::hitScanPortable) GTEST_SKIP() << "no AVX-512 on this CPU";
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  const int n = 203;
  std::vector<double> X(n), Y(n), Z(n);
  for (int i = 0; i < n; ++i) X[i] = u(gen), Y[i] = u(gen), Z[i] = u(gen);
  // Ranges of every length 0..19 (the tails of the eight-lane pass).
  for (int begin = 0; begin < 40; begin += 3)
    for (int len = 0; len < 20; ++len)
      for (double rc2 : {0.25, 1.0, 2.25, 100.0}) {
        const int end = begin + len;
        std::vector<int> h1(n + 16, -1), h2(n + 16, -2);
        const int n1 = dpd::hitScanPortable(X.data(), Y.data(), Z.data(), begin, end, 1.5, 1.4,
                                            1.6, rc2, h1.data());
        const int n2 =
            dpd::hitScan()(X.data(), Y.data(), Z.data(), begin, end, 1.5, 1.4, 1.6, rc2, h2.data());
        ASSERT_EQ(n1, n2) << "[" << begin << ", " << end << "), rc2 = " << rc2;
        if (rc2 == 100.0) EXPECT_EQ(n1, len);  // all within reach
        for (int k = 0; k < n1; ++k) EXPECT_EQ(h1[k], h2[k]) << "hit " << k;
      }
}

TEST(KernelDispatch, PairValuesAreBitwiseTheScalarOnes) {
  if (dpd::dpdPairValues(true) == dpd::dpdPairValuesScalar(true))
    GTEST_SKIP() << "no AVX-512 on this CPU";
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int numParticles = 50, n = 37;  // 37: four full passes and a tail of five
  // Velocities as separate arrays (the fluid) and as 3 x N columns (the core).
  std::vector<double> v(3 * numParticles);
  for (double& q : v) q = u(gen);
  std::vector<int> id(numParticles);
  for (int i = 0; i < numParticles; ++i) id[i] = static_cast<int>((i * 7919) % 100003);
  std::vector<int> a(n), b(n);
  std::vector<double> dx(n), dy(n), dz(n), r2(n);
  for (int k = 0; k < n; ++k) {
    a[k] = k % numParticles;
    b[k] = (k * 13 + 5) % numParticles;
    dx[k] = 0.55 * u(gen), dy[k] = 0.55 * u(gen), dz[k] = 0.55 * u(gen);
    if (k == 3) dx[k] = dy[k] = dz[k] = 0.0;  // r = 0: no force, no NaN
    r2[k] = dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k];
  }
  const dpd::CounterRng rng(5, 17, dpd::rngStream::dpdPair);
  for (int layout = 0; layout < 2; ++layout)
    for (double wPower : {1.0, 0.5}) {
      const dpd::DpdPairConstants c{1.0, 25.0, 4.5, 3.0, 12.5, wPower, 0x1.0p-63 * 1.73, 5.0,
                                    rng.key()};
      const int stride = layout == 0 ? 1 : 3;
      const double* vx = layout == 0 ? v.data() : v.data();
      const double* vy = layout == 0 ? v.data() + numParticles : v.data() + 1;
      const double* vz = layout == 0 ? v.data() + 2 * numParticles : v.data() + 2;
      const int* ids = layout == 0 ? id.data() : nullptr;
      std::vector<std::vector<double>> out1(5, std::vector<double>(n)), out2 = out1;
      auto batch = [&](std::vector<std::vector<double>>& o) {
        return dpd::DpdPairBatch{vx,          vy,          vz,          stride,      ids,
                                 n,           a.data(),    b.data(),    dx.data(),   dy.data(),
                                 dz.data(),   r2.data(),   o[0].data(), o[1].data(), o[2].data(),
                                 o[3].data(), o[4].data()};
      };
      dpd::dpdPairValuesScalar(wPower == 1.0)(c, batch(out1));
      dpd::dpdPairValues(wPower == 1.0)(c, batch(out2));
      for (int q = 0; q < 5; ++q)
        for (int k = 0; k < n; ++k) {
          EXPECT_EQ(std::memcmp(&out1[q][k], &out2[q][k], sizeof(double)), 0)
              << "output " << q << ", pair " << k << ", layout " << layout << ", wPower "
              << wPower << ": " << out1[q][k] << " vs " << out2[q][k];
          EXPECT_TRUE(std::isfinite(out1[q][k]));
        }
      EXPECT_EQ(out1[0][3], 0.0);
    }
}

}  // namespace
