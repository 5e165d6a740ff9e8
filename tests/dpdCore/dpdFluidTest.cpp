// Periodic DPD fluid (dpdFluid.h): momentum conservation, the
// fluctuation-dissipation theorem (kinetic temperature = kBT), and
// determinism. Groot & Warren 1997 fluid: density 3, a = 25, gamma = 4.5,
// kBT = 1, rc = 1.
#include "dpdFluid.h"

#include <gtest/gtest.h>

#include <cmath>

using dpd::DpdFluid;
using dpd::DpdFluidParams;
using dpd::Points;

namespace {

DpdFluidParams grootWarren(int n, double dt, std::uint64_t seed) {
  DpdFluidParams p;
  p.numParticles = n;
  p.density = 3.0;
  p.a = 25.0;
  p.gamma = 4.5;
  p.kBT = 1.0;
  p.rc = 1.0;
  p.dt = dt;
  p.seed = seed;
  return p;
}

}  // namespace

TEST(DpdFluid, PairForcesSumToZeroAndMomentumIsConserved) {
  DpdFluid fluid(grootWarren(1500, 0.04, 3));
  const Eigen::Vector3d p0 = fluid.totalMomentum();
  EXPECT_LT(p0.norm(), 1e-12);  // removed at set-up
  Points f = Points::Zero(3, fluid.size());
  fluid.computeForces(fluid.state().x, fluid.state().v, f);
  const double scale = f.cwiseAbs().sum();
  EXPECT_GT(scale, 1e3);
  EXPECT_LT(f.rowwise().sum().norm(), 1e-14 * scale);
  fluid.run(500);
  // Each step adds round-off ~ 1e-16 * sum |f| dt; 500 steps: < 1e-10.
  EXPECT_LT((fluid.totalMomentum() - p0).norm(), 1e-10);
}

TEST(DpdFluid, KineticTemperatureEqualsKbt) {
  // dt = 0.01, lambda = 1/2: the O(dt) temperature error and the spread of
  // this average over seeds are well inside the tolerance (doc/notes.md,
  // velocityVerlet.h). Tolerance 2 % (brief).
  DpdFluid fluid(grootWarren(3000, 0.01, 11));
  fluid.run(500);  // 5 time units from the random start (T relaxes in ~0.1)
  double T = 0.0;
  const int n = 3000;
  for (int k = 0; k < n; ++k) {
    fluid.step();
    T += fluid.kineticTemperature();
  }
  EXPECT_NEAR(T / n, 1.0, 0.02);
}

TEST(DpdFluid, PressureAndTemperatureMatchLammps) {
  // Reference: LAMMPS 20220106 (Debian bookworm source), pair_style dpd,
  // fix nve, the same state point: bench/lammps/in.dpd_fluid with N = 3000,
  // dt = 0.04, skin 0.5, 1000 + 12000 steps, thermo every 10 steps:
  //     T = 1.0278 (standard error ~0.0006), P = 23.842 (~0.005).
  // At dt = 0.04 both codes share the +2.8 % temperature error of
  // velocity-Verlet (lambda = 1/2) DPD; P includes all pair forces.
  // Tolerances: T 1 %, P 0.5 % (both > 7 standard deviations of this
  // run's averages over seeds: doc/notes.md).
  DpdFluid fluid(grootWarren(3000, 0.04, 13));
  fluid.run(200);
  double T = 0.0, P = 0.0;
  const int n = 1500;
  for (int k = 0; k < n; ++k) {
    fluid.step();
    T += fluid.kineticTemperature();
    P += fluid.pressure();
  }
  EXPECT_NEAR(T / n, 1.0278, 0.01 * 1.0278);
  EXPECT_NEAR(P / n, 23.842, 0.005 * 23.842);
}

TEST(DpdFluid, SameSeedIsBitwiseIdenticalOtherSeedDiffers) {
  DpdFluid a(grootWarren(1500, 0.04, 5)), b(grootWarren(1500, 0.04, 5)),
      c(grootWarren(1500, 0.04, 6));
  a.run(200);
  b.run(200);
  c.run(200);
  EXPECT_EQ(a.stepCount(), 200u);
  EXPECT_TRUE(a.state().x == b.state().x);
  EXPECT_TRUE(a.state().v == b.state().v);
  EXPECT_TRUE(a.ids() == b.ids());
  EXPECT_GT((a.state().x - c.state().x).norm(), 1.0);
}

TEST(DpdFluid, NoiseDoesNotDependOnStorageOrder) {
  // The pair noise is keyed by particle identity, so sorting the arrays
  // every step or never gives the same trajectory up to round-off in the
  // force sums (before chaos amplifies it).
  DpdFluidParams p = grootWarren(1500, 0.01, 8);
  p.sortEvery = 1;
  DpdFluid sorted(p);
  p.sortEvery = 0;
  DpdFluid unsorted(p);
  sorted.run(5);
  unsorted.run(5);
  double worst = 0.0;
  for (int k = 0; k < sorted.size(); ++k) {
    const int id = sorted.ids()[k];
    ASSERT_EQ(unsorted.ids()[id], id);
    // sorted stores wrapped positions: compare modulo the box.
    Eigen::Vector3d d = sorted.state().x.col(k) - unsorted.state().x.col(id);
    for (int i = 0; i < 3; ++i) d[i] -= sorted.boxLength() * std::round(d[i] / sorted.boxLength());
    worst = std::max(worst, d.norm());
    worst = std::max(worst, (sorted.state().v.col(k) - unsorted.state().v.col(id)).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(DpdFluid, RefusesBadInput) {
  EXPECT_THROW(DpdFluid(grootWarren(50, 0.01, 1)), dpd::InputError);  // L = 2.55 < 3 rc
  DpdFluidParams p = grootWarren(1500, 0.01, 1);
  p.gamma = -1.0;
  EXPECT_THROW(DpdFluid{p}, dpd::InputError);
  p = grootWarren(1500, -0.01, 1);
  EXPECT_THROW(DpdFluid{p}, dpd::InputError);
}
