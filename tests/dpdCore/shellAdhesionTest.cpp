// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell adhesion (shellAdhesion.h): the cut-off Morse law on one
// triangle, forces as minus the energy gradient, momentum and torque, two
// flat sheets at the gap, and parameter checks (the cell list and the
// bodies it must not see: shellAdhesionCellListTest.cpp).
#include "shellAdhesion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "shellTestSupport.h"

namespace {

using namespace shellTest;

// A flat square sheet [x0, x0 + L] x [y0, y0 + L] at height z, n x n cells
// of two triangles, normal +z if up, else -z; vertex area L^2 / (n + 1)^2.
Body sheet(double L, int n, double x0, double y0, double z, bool up) {
  Body b{Points(3, (n + 1) * (n + 1)), {}, L * L / ((n + 1) * (n + 1))};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) b.x.col(i + (n + 1) * j) = Vec3(x0 + L * i / n, y0 + L * j / n, z);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j, r = v + 1, t = v + n + 1, tr = t + 1;
      b.tri.push_back(up ? Triangle{v, r, tr} : Triangle{v, tr, r});
      b.tri.push_back(up ? Triangle{v, tr, t} : Triangle{v, t, tr});
    }
  return b;
}

}  // namespace

// A point body above, below and beside one triangle (normal +z).
TEST(ShellAdhesion, OneTriangleAndAPointAnalytic) {
  const AdhesionParameters p{2.0, 0.1, 0.05, 0.4};
  ShellAdhesion adhesion(p);
  EXPECT_EQ(adhesion.parameters().energyPerArea, 2.0);
  EXPECT_EQ(adhesion.parameters().cutoff, 0.4);
  Body tri{Points(3, 3), {Triangle{0, 1, 2}}, 0.7};
  tri.x << 0, 4, 0, 0, 0, 4, 0, 0, 0;
  const Law law{p, 0.3};
  const Vec3 w(1.0 - 0.25 - 0.2, 0.25, 0.2);  // weights of the foot (1, 0.8, 0)
  auto at = [&](double s) {
    return evaluate(adhesion, {tri, Body{Vec3(1.0, 0.8, s), {}, law.a}});
  };
  // the force's zero s*: u'(s*) = u'(s_c), just above s0
  const double ec = std::exp(-(p.cutoff - p.gap) / p.width);
  const double sStar = p.gap - p.width * std::log(0.5 * (1.0 + std::sqrt(1.0 - 4.0 * ec * (1 - ec))));
  EXPECT_NEAR(law.dU(sStar), 0.0, 1e-12);
  ASSERT_GT(sStar, p.gap);
  ASSERT_LT(sStar - p.gap, 2.0 * p.width * ec);
  for (const double s : {-0.2, -0.03, 0.0, 0.04, 0.1, 0.1001, 0.13, 0.25, 0.39, 0.3999}) {
    const Outcome out = at(s);
    // a few ulps of the terms of U and U'
    const double tolF = 1e-14 * (std::abs(law.du(std::max(s, 0.0))) + std::abs(law.du(p.cutoff)));
    const double tolU = 1e-14 * (std::abs(law.u(std::max(s, 0.0))) + std::abs(law.u(p.cutoff)) +
                                 p.cutoff * std::abs(law.du(p.cutoff)) + std::abs(s * law.du(0.0)));
    const double fz = -law.dU(s);
    EXPECT_EQ(out.res.pairs, 1) << "s = " << s;
    EXPECT_NEAR(out.res.minDistance, s, 1e-15);
    EXPECT_NEAR(out.res.energy, law.U(s), tolU) << "s = " << s;
    EXPECT_NEAR((out.F[1].col(0) - fz * Vec3::UnitZ()).norm(), 0.0, tolF) << "s = " << s;
    EXPECT_NEAR(std::abs(out.F[1](2, 0)), std::abs(law.dU(s)), tolF);
    if (s < sStar) {
      EXPECT_GT(out.F[1](2, 0), 0.0) << "repulsion below s*, s = " << s;
    } else {
      EXPECT_LT(out.F[1](2, 0), 0.0) << "attraction above s*, s = " << s;
    }
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((out.F[0].col(k) + w[k] * fz * Vec3::UnitZ()).norm(), 0.0, tolF);
  }
  // inside, the outward force of s = 0; the well at s0: -eps a/2 (1 - delta)
  EXPECT_NEAR(at(-0.2).F[1](2, 0), at(0.0).F[1](2, 0), 1e-14 * at(0.0).F[1](2, 0));
  const double delta = ec * (2.0 - ec) + 2.0 * (p.cutoff - p.gap) / p.width * ec * (1.0 - ec);
  EXPECT_NEAR(at(p.gap).res.energy, -0.5 * p.energyPerArea * law.a * (1.0 - delta), 1e-14);
  // continuous at the cut-off, then nothing
  const double below = p.cutoff * (1.0 - 1e-7);
  EXPECT_LT(std::abs(at(below).res.energy), 1e-12);
  EXPECT_LT(maxForce(at(below)), 1e-6);
  for (const double s : {0.4, 0.41, 1.5, -0.4, -0.5}) {
    const Outcome out = at(s);
    EXPECT_EQ(out.res.pairs, 0);
    EXPECT_EQ(out.res.energy, 0.0);
    EXPECT_EQ(maxForce(out), 0.0);
    EXPECT_EQ(out.res.minDistance, std::numeric_limits<double>::infinity());
  }
  // beside the edge x = 0: along +-(x - p), p = (0, 1, 0) = 3/4 x0 + 1/4 x2
  for (const double z : {0.15, -0.05}) {
    const Outcome out = evaluate(adhesion, {tri, Body{Vec3(-0.1, 1.0, z), {}, law.a}});
    const Vec3 xp(-0.1, 0.0, z);
    const double d = xp.norm(), s = z > 0 ? d : -d;
    const Vec3 f = -law.dU(s) * (z > 0 ? 1.0 : -1.0) / d * xp;
    EXPECT_NEAR(out.res.minDistance, s, 1e-15);
    EXPECT_NEAR(out.res.energy, law.U(s), 1e-14 * std::max(std::abs(law.U(s)), 1.0));
    EXPECT_NEAR((out.F[1].col(0) - f).norm(), 0.0, 1e-14 * f.norm()) << "z = " << z;
    const Vec3 we(0.75, 0.0, 0.25);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((out.F[0].col(k) + we[k] * f).norm(), 0.0, 1e-14 * f.norm());
  }
}

// F = -grad E by central differences, for the coordinates of every vertex
// of two perturbed spheres within range of each other (a few vertices
// inside the other) that carries a force.
TEST(ShellAdhesion, ForceIsMinusTheEnergyGradient) {
  const AdhesionParameters p{1.3, 0.05, 0.03, 0.4};
  ShellAdhesion adhesion(p);
  std::vector<Body> bodies{sphere(300, 1.0, Vec3(0.3, -0.2, 0.1), 0.01, 1),
                           sphere(340, 1.0, Vec3(2.29, -0.19, 0.12), 0.01, 2)};
  const Outcome base = evaluate(adhesion, bodies);
  ASSERT_GT(base.res.pairs, 40);
  ASSERT_LT(base.res.minDistance, -0.002);  // the inside branch is tried
  ASSERT_GT(base.res.minDistance, -0.1);
  const double h = 1e-6, scale = maxForce(base);
  // smooth: |second difference| ~ h^2 U'', largest at s = 0 (per pair)
  const double e0 = std::exp(p.gap / p.width);
  const double maxCurvature = 0.5 * p.energyPerArea * bodies[0].area * (4.0 * e0 * e0 - 2.0 * e0) /
                              (p.width * p.width);
  // a kink: a second difference above 5 h^2 of that; relative to the
  // vertex's force, at least 1e-2 of the largest
  const GradientCount n = expectForceIsMinusTheEnergyGradient(
      adhesion, bodies, base, h, 5.0 * h * h * maxCurvature, 1e-2 * scale);
  EXPECT_GT(n.checked, 200);
  EXPECT_GT(n.zeros, 100);
  EXPECT_LT(n.skipped, n.checked / 20 + 1);
}

// Sum F = 0 and sum x × F = 0 (about the origin, far from the bodies).
TEST(ShellAdhesion, MomentumAndTorqueConserved) {
  ShellAdhesion adhesion({0.8, 0.02, 0.04, 0.3});
  const Vec3 c(5.0, -3.0, 2.0);
  const std::vector<Body> bodies{sphere(400, 1.0, c, 0.02, 3),
                                 sphere(250, 0.8, c + Vec3(0.4, 1.7, 0.3), 0.02, 4)};
  expectMomentumAndTorqueConserved(adhesion, bodies);
}

// Two parallel square sheets of area A facing each other at the gap s0:
// E close to -eps A. Aligned, identical grids: every vertex at s = s0, so
// E = -eps A (1 - delta) exactly (delta: the cut-off's price, see the
// header). Shifted and with another grid: the edges cost a few percent.
// Either way the gap s0 is a minimum of E against the spacing.
TEST(ShellAdhesion, TwoFlatSheetsAtTheGap) {
  const AdhesionParameters p{1.7, 0.1, 0.05, 0.5};
  ShellAdhesion adhesion(p);
  const double L = 10.0, A = L * L, eps = p.energyPerArea;
  const double ec = std::exp(-(p.cutoff - p.gap) / p.width);
  const double delta = ec * (2.0 - ec) + 2.0 * (p.cutoff - p.gap) / p.width * ec * (1.0 - ec);
  auto pair = [&](double z, double dx, double dy, int nb) {
    return evaluate(adhesion, {sheet(L, 40, 0.0, 0.0, 0.0, true), sheet(L, nb, dx, dy, z, false)});
  };
  const Outcome aligned = pair(p.gap, 0.0, 0.0, 40);
  EXPECT_EQ(aligned.res.pairs, 2 * 41 * 41);
  EXPECT_NEAR(aligned.res.minDistance, p.gap, 1e-12);
  EXPECT_NEAR(aligned.res.energy, -eps * A * (1.0 - delta), 1e-10 * eps * A);
  EXPECT_NEAR(aligned.res.energy, -eps * A, 0.01 * eps * A);
  // the sheets pull together beyond s0 and push apart closer in
  EXPECT_LT(pair(p.gap + p.width, 0.0, 0.0, 40).F[1].row(2).sum(), 0.0);
  EXPECT_GT(pair(p.gap - p.width, 0.0, 0.0, 40).F[1].row(2).sum(), 0.0);

  const double shifted = pair(p.gap, 0.07, -0.04, 37).res.energy;
  EXPECT_NEAR(shifted, -eps * A, 0.03 * eps * A);
  EXPECT_GT(shifted, aligned.res.energy);  // the unmatched edges
  for (const double dz : {-0.5 * p.width, 0.5 * p.width})
    EXPECT_GT(pair(p.gap + dz, 0.07, -0.04, 37).res.energy, shifted) << "dz = " << dz;
}

TEST(ShellAdhesion, BadParametersThrow) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const AdhesionParameters good{1.0, 0.1, 0.05, 0.4};
  EXPECT_NO_THROW(ShellAdhesion{good});
  EXPECT_NO_THROW(ShellAdhesion({1e9, 0.0, 1e-9, 1e-8}));
  for (const double bad : {inf, nan}) {
    for (int k = 0; k < 4; ++k) {
      AdhesionParameters q = good;
      (k == 0 ? q.energyPerArea : k == 1 ? q.gap : k == 2 ? q.width : q.cutoff) = bad;
      EXPECT_THROW(ShellAdhesion{q}, dpd::InputError) << k;
    }
  }
  EXPECT_THROW(ShellAdhesion({0.0, 0.1, 0.05, 0.4}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({-1.0, 0.1, 0.05, 0.4}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, 0.1, 0.0, 0.4}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, 0.1, -0.05, 0.4}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, -0.01, 0.05, 0.4}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, 0.1, 0.05, 0.1}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, 0.1, 0.05, 0.05}), dpd::InputError);
  EXPECT_THROW(ShellAdhesion({1.0, 1000.0, 1.0, 2000.0}), dpd::InputError);  // exp overflows

  ShellAdhesion adhesion(good);
  Body tri{Points::Zero(3, 3), {Triangle{0, 1, 2}}, 0.1};
  tri.x(0, 1) = tri.x(1, 2) = 1.0;
  Points f = Points::Zero(3, 3), g = Points::Zero(3, 2);
  const std::vector<ContactSurface> s{{&tri.x, &tri.tri}};
  EXPECT_THROW(adhesion.addForces(s, {0.1}, {}), dpd::InputError);
  EXPECT_THROW(adhesion.addForces(s, {0.1}, {&g}), dpd::InputError);
  EXPECT_THROW(adhesion.addForces({{nullptr, &tri.tri}}, {0.1}, {&f}), dpd::InputError);
  EXPECT_THROW(adhesion.addForces(s, {}, {&f}), dpd::InputError);
  for (const double bad : {-0.1, inf, nan})
    EXPECT_THROW(adhesion.addForces(s, {bad}, {&f}), dpd::InputError);
  EXPECT_NO_THROW(adhesion.addForces(s, {0.0}, {&f}));
  const std::vector<Triangle> outOfRange{Triangle{0, 1, 3}};
  EXPECT_THROW(adhesion.addForces({{&tri.x, &outOfRange}}, {0.1}, {&f}), dpd::InputError);
  tri.x(2, 0) = nan;
  EXPECT_THROW(adhesion.addForces(s, {0.1}, {&f}), dpd::InstabilityError);
}
