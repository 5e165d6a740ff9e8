// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell contact (shellContact.h): the law on one triangle, forces as
// minus the energy gradient, momentum and torque, the cell list against an
// all-pairs reference, no self-interaction, and parameter checks.
#include "shellContact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "shellTestSupport.h"

namespace {

using namespace shellTest;

// The law summed over all (vertex, other body) pairs, every triangle tried;
// the gap reported out to 2 r.
Outcome bruteForce(double r, double F0, const std::vector<Body>& bodies) {
  return allPairs(bodies, [&](const Body&, const NearestPoint& q,
                              ContactResult& res) -> std::optional<double> {
    if (q.d < 2.0 * r) res.minDistance = std::min(res.minDistance, q.s);
    if (q.d >= r) return std::nullopt;
    res.energy += q.s >= 0 ? F0 * r / 3.0 * std::pow(1.0 - q.s / r, 3) : F0 * r / 3.0 - F0 * q.s;
    return q.s >= 0 ? F0 * std::pow(1.0 - q.s / r, 2) : F0;
  });
}

}  // namespace

// A point body above, below and beside one triangle (normal +z).
TEST(ShellContact, OneTriangleAndAPointAnalytic) {
  const double r = 0.5, F0 = 2.0;
  ShellContact contact(r, F0);
  EXPECT_EQ(contact.range(), r);
  EXPECT_EQ(contact.strength(), F0);
  Body tri{Points(3, 3), {Triangle{0, 1, 2}}};
  tri.x << 0, 4, 0, 0, 0, 4, 0, 0, 0;
  const Vec3 w(1.0 - 0.25 - 0.2, 0.25, 0.2);  // weights of the foot (1, 0.8, 0)
  for (const double s : {0.0, 0.1, 0.3, 0.49, -0.2}) {
    Body point{Vec3(1.0, 0.8, s), {}};
    const Outcome out = evaluate(contact, {tri, point});
    const double mag = s >= 0 ? F0 * std::pow(1.0 - s / r, 2) : F0;
    EXPECT_EQ(out.res.pairs, 1) << "s = " << s;
    EXPECT_NEAR(out.res.minDistance, s, 1e-15);
    EXPECT_NEAR(out.res.energy,
                s >= 0 ? F0 * r / 3.0 * std::pow(1.0 - s / r, 3) : F0 * r / 3.0 - F0 * s, 1e-14);
    EXPECT_NEAR((out.F[1].col(0) - mag * Vec3::UnitZ()).norm(), 0.0, 1e-14) << "s = " << s;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((out.F[0].col(k) + w[k] * mag * Vec3::UnitZ()).norm(), 0.0, 1e-14);
  }
  // at and beyond the range: nothing, the gap still reported out to 2 r
  for (const double s : {0.5, 0.7, 1.5}) {
    Body point{Vec3(1.0, 0.8, s), {}};
    const Outcome out = evaluate(contact, {tri, point});
    EXPECT_EQ(out.res.pairs, 0);
    EXPECT_EQ(out.res.energy, 0.0);
    EXPECT_EQ(maxForce(out), 0.0);
    EXPECT_EQ(out.res.minDistance, s < 2 * r ? s : std::numeric_limits<double>::infinity());
  }
  // beside the edge x = 0, above and below: along +-(x - p), p = (0, 1, 0)
  // = 3/4 x0 + 1/4 x2; forces added to what is there
  for (const double z : {0.2, -0.2}) {
    Body point{Vec3(-0.3, 1.0, z), {}};
    Points f1 = Points::Ones(3, 1), f0 = Points::Ones(3, 3);
    const ContactResult res =
        contact.addForces({{&tri.x, &tri.tri}, {&point.x, &point.tri}}, {&f0, &f1});
    const Vec3 xp(-0.3, 0.0, z);
    const double d = xp.norm();
    const Vec3 f = z > 0 ? Vec3(F0 * std::pow(1.0 - d / r, 2) * xp / d) : Vec3(-F0 * xp / d);
    EXPECT_NEAR(res.minDistance, z > 0 ? d : -d, 1e-15);
    EXPECT_NEAR((f1.col(0) - Vec3::Ones() - f).norm(), 0.0, 1e-14) << "z = " << z;
    const Vec3 we(0.75, 0.0, 0.25);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((f0.col(k) - Vec3::Ones() + we[k] * f).norm(), 0.0, 1e-14);
  }
}

// F = -grad E by central differences, for the coordinates of every vertex
// of two overlapping, perturbed spheres that carries a force.
TEST(ShellContact, ForceIsMinusTheEnergyGradient) {
  const double r = 0.2, F0 = 1.5;
  ShellContact contact(r, F0);
  std::vector<Body> bodies{sphere(300, 1.0, Vec3(0.3, -0.2, 0.1), 0.01, 1),
                           sphere(340, 1.0, Vec3(2.22, -0.19, 0.12), 0.01, 2)};
  const Outcome base = evaluate(contact, bodies);
  ASSERT_GT(base.res.pairs, 20);
  ASSERT_LT(base.res.minDistance, -0.01);  // some vertices inside the other
  const double h = 1e-6;
  // a kink: a second difference above 1e-9; relative to the vertex's
  // force, at least 1e-2 F0 (round-off)
  const GradientCount n =
      expectForceIsMinusTheEnergyGradient(contact, bodies, base, h, 1e-9, 1e-2 * F0);
  EXPECT_GT(n.checked, 150);
  EXPECT_GT(n.zeros, 100);
  EXPECT_LT(n.skipped, n.checked / 20 + 1);
}

// Sum F = 0 and sum x × F = 0 (about the origin, far from the bodies).
TEST(ShellContact, MomentumAndTorqueConserved) {
  ShellContact contact(0.12, 3.0);
  const Vec3 c(5.0, -3.0, 2.0);
  const std::vector<Body> bodies{sphere(400, 1.0, c, 0.02, 3),
                                 sphere(250, 0.8, c + Vec3(0.4, 1.7, 0.3), 0.02, 4)};
  expectMomentumAndTorqueConserved(contact, bodies);
}

// Three shells and a cloud of lone points at random: the cell list gives
// the all-pairs answer, again on a second call after a smaller one, and
// with a small body far away added (the grid grows its cells, not their
// number).
TEST(ShellContact, CellListMatchesAllPairs) {
  const double r = 0.15, F0 = 0.7;
  std::vector<Body> bodies = threeShellsAndACloud(1.84, 2.03);
  ShellContact contact(r, F0);
  const Outcome ref = bruteForce(r, F0, bodies);
  ASSERT_GT(ref.res.pairs, 50);
  expectCellListMatches(contact, bodies, ref, 1e-12 * ref.res.energy);
}

// A shell folded flat onto itself (its faces within the range of each
// other) alone: no force. Two shells farther apart than r: none either,
// and their gap is reported.
TEST(ShellContact, NoSelfInteractionAndNothingBeyondTheRange) {
  const double r = 0.1;
  ShellContact contact(r, 1.0);
  expectNoSelfInteraction(contact);

  // Vertices lie on the spheres, the faces inside them by at most the
  // sagitta of an edge: the gap is at least 1.5 r, and not much more.
  for (const double gap : {1.5 * r, 2.5 * r}) {
    const Outcome apart = evaluate(contact, {sphere(400, 1.0, Vec3::Zero(), 0.0, 12),
                                             sphere(400, 1.0, Vec3(2.0 + gap, 0, 0), 0.0, 13)});
    EXPECT_EQ(apart.res.pairs, 0);
    EXPECT_EQ(apart.res.energy, 0.0);
    EXPECT_EQ(maxForce(apart), 0.0);
    if (gap < 2 * r) {
      EXPECT_GE(apart.res.minDistance, gap - 1e-12);
      EXPECT_LT(apart.res.minDistance, gap + 0.03);
    } else {
      EXPECT_EQ(apart.res.minDistance, std::numeric_limits<double>::infinity());
    }
  }
}

TEST(ShellContact, BadParametersThrow) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (const double bad : {0.0, -1.0, inf, nan}) {
    EXPECT_THROW(ShellContact(bad, 1.0), dpd::InputError);
    EXPECT_THROW(ShellContact(1.0, bad), dpd::InputError);
  }
  EXPECT_NO_THROW(ShellContact(1e-9, 1e9));
  ShellContact contact(0.1, 1.0);
  Body tri{Points::Zero(3, 3), {Triangle{0, 1, 2}}};
  tri.x(0, 1) = tri.x(1, 2) = 1.0;
  Points f = Points::Zero(3, 3), g = Points::Zero(3, 2);
  EXPECT_THROW(contact.addForces({{&tri.x, &tri.tri}}, {}), dpd::InputError);
  EXPECT_THROW(contact.addForces({{&tri.x, &tri.tri}}, {&g}), dpd::InputError);
  EXPECT_THROW(contact.addForces({{nullptr, &tri.tri}}, {&f}), dpd::InputError);
  const std::vector<Triangle> outOfRange{Triangle{0, 1, 3}};
  EXPECT_THROW(contact.addForces({{&tri.x, &outOfRange}}, {&f}), dpd::InputError);
  tri.x(2, 0) = nan;
  EXPECT_THROW(contact.addForces({{&tri.x, &tri.tri}}, {&f}), dpd::InstabilityError);
}
