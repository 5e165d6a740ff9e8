// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell contact (shellContact.h): the law on one triangle, forces as
// minus the energy gradient, momentum and torque, the cell list against an
// all-pairs reference, no self-interaction, and parameter checks.
#include "shellContact.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "counterRng.h"
#include "sphereMesh.h"

namespace {

using dpd::ContactResult;
using dpd::ContactSurface;
using dpd::Points;
using dpd::ShellContact;
using dpd::Triangle;
using dpd::Vec3;

struct Body { Points x; std::vector<Triangle> tri; };
struct Outcome { std::vector<Points> F; ContactResult res; };

Outcome evaluate(ShellContact& contact, const std::vector<Body>& bodies) {
  Outcome out;
  std::vector<ContactSurface> s;
  for (const Body& b : bodies) {
    s.push_back({&b.x, &b.tri});
    out.F.push_back(Points::Zero(3, b.x.cols()));
  }
  std::vector<Points*> F;
  for (Points& f : out.F) F.push_back(&f);
  out.res = contact.addForces(s, F);
  return out;
}

// A sphere mesh with each coordinate moved by up to +-amp, turned by a
// random rotation and centred at c.
Body sphere(int nv, double radius, const Vec3& c, double amp, std::uint64_t seed) {
  const dpd::TriMesh m = dpd::makeSphere(nv, radius);
  const dpd::CounterRng rng(seed, 0, 0);
  const Eigen::Quaterniond q(rng.gaussian(0, 100), rng.gaussian(1, 100), rng.gaussian(2, 100),
                             rng.gaussian(3, 100));
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  Body b{Points(3, m.numVertices()), m.tri};
  for (int i = 0; i < m.numVertices(); ++i) {
    const Vec3 e(rng.uniform(i, 0), rng.uniform(i, 1), rng.uniform(i, 2));
    b.x.col(i) = c + R * (m.x.col(i) + amp * (2.0 * e - Vec3::Ones()));
  }
  return b;
}

// The closest point p on a triangle by another route than Ericson's
// regions: the projection onto the plane if it falls inside, else the
// nearest point of the three edges. Returns q - p (from q - corner, for
// round-off) and the weights w (p = sum w_k corner k).
Vec3 referenceClosest(const Vec3& q, const Vec3* y, Vec3& w) {
  const Vec3 n = (y[1] - y[0]).cross(y[2] - y[0]);
  const Vec3 qp = (q - y[0]).dot(n) / n.squaredNorm() * n, p0 = q - qp;
  for (int k = 0; k < 3; ++k)
    w[k] = (y[(k + 1) % 3] - p0).cross(y[(k + 2) % 3] - p0).dot(n) / n.squaredNorm();
  if (w.minCoeff() >= 0.0) return qp;
  Vec3 best = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = y[k], e = y[(k + 1) % 3] - u;
    const double t = std::clamp((q - u).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec3 c = (q - u) - t * e;
    if (c.squaredNorm() < best.squaredNorm()) {
      best = c;
      w = Vec3::Zero();
      w[k] = 1.0 - t;
      w[(k + 1) % 3] = t;
    }
  }
  return best;
}

// The law summed over all (vertex, other body) pairs, every triangle tried.
Outcome bruteForce(double r, double F0, const std::vector<Body>& bodies) {
  Outcome out;
  for (const Body& b : bodies) out.F.push_back(Points::Zero(3, b.x.cols()));
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (int i = 0; i < bodies[a].x.cols(); ++i)
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (b == a || bodies[b].tri.empty()) continue;
        const Vec3 x = bodies[a].x.col(i);
        Vec3 xp = Vec3::Constant(std::numeric_limits<double>::infinity()), w, n;
        Triangle T{};
        for (const Triangle& t : bodies[b].tri) {
          const Vec3 y[3] = {bodies[b].x.col(t[0]), bodies[b].x.col(t[1]), bodies[b].x.col(t[2])};
          Vec3 wt;
          const Vec3 c = referenceClosest(x, y, wt);
          if (c.squaredNorm() < xp.squaredNorm()) {
            xp = c, w = wt, T = t;
            n = (y[1] - y[0]).cross(y[2] - y[0]).normalized();
          }
        }
        const double d = xp.norm();
        const double s = xp.dot(n) >= 0.0 ? d : -d;
        if (d < 2.0 * r) out.res.minDistance = std::min(out.res.minDistance, s);
        if (d >= r) continue;
        ++out.res.pairs;
        out.res.energy += s >= 0 ? F0 * r / 3.0 * std::pow(1.0 - s / r, 3) : F0 * r / 3.0 - F0 * s;
        const Vec3 g = d > 0.0 ? Vec3((s >= 0 ? 1.0 : -1.0) * xp / d) : n;
        const Vec3 f = (s >= 0 ? F0 * std::pow(1.0 - s / r, 2) : F0) * g;
        out.F[a].col(i) += f;
        for (int k = 0; k < 3; ++k) out.F[b].col(T[k]) -= w[k] * f;
      }
  return out;
}

double maxForce(const Outcome& o) {
  double m = 0.0;
  for (const Points& f : o.F) m = std::max(m, f.colwise().norm().maxCoeff());
  return m;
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
  int checked = 0, skipped = 0, zeros = 0;
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < bodies[b].x.cols(); ++i) {
      const double fi = base.F[b].col(i).norm();
      if (fi == 0.0 && i % 10 != 0) continue;  // a sample of the idle vertices
      for (int d = 0; d < 3; ++d) {
        const double x0 = bodies[b].x(d, i);
        bodies[b].x(d, i) = x0 + h;
        const double ep = evaluate(contact, bodies).res.energy;
        bodies[b].x(d, i) = x0 - h;
        const double em = evaluate(contact, bodies).res.energy;
        bodies[b].x(d, i) = x0;
        // a kink (nearest triangle switching inside the step): skip
        if (std::abs(ep - 2.0 * base.res.energy + em) > 1e-9 && ++skipped) continue;
        // relative to the vertex's force, at least 1e-2 F0 (round-off)
        const double fd = -(ep - em) / (2.0 * h);
        EXPECT_LT(std::abs(fd - base.F[b](d, i)), 1e-5 * std::max(fi, 1e-2 * F0))
            << "body " << b << " vertex " << i;
        ++(fi > 0.0 ? checked : zeros);
      }
    }
  EXPECT_GT(checked, 150);
  EXPECT_GT(zeros, 100);
  EXPECT_LT(skipped, checked / 20 + 1);
}

// Sum F = 0 and sum x × F = 0 (about the origin, far from the bodies).
TEST(ShellContact, MomentumAndTorqueConserved) {
  ShellContact contact(0.12, 3.0);
  const Vec3 c(5.0, -3.0, 2.0);
  const std::vector<Body> bodies{sphere(400, 1.0, c, 0.02, 3),
                                 sphere(250, 0.8, c + Vec3(0.4, 1.7, 0.3), 0.02, 4)};
  const Outcome out = evaluate(contact, bodies);
  ASSERT_GT(out.res.pairs, 20);
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  double sumF = 0.0, sumXF = 0.0;
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < bodies[b].x.cols(); ++i) {
      const Vec3 x = bodies[b].x.col(i), f = out.F[b].col(i);
      force += f;
      torque += x.cross(f);
      sumF += f.norm();
      sumXF += x.norm() * f.norm();
    }
  EXPECT_LT(force.norm(), 1e-12 * sumF);
  EXPECT_LT(torque.norm(), 1e-12 * sumXF);
}

// Three shells and a cloud of lone points at random: the cell list gives
// the all-pairs answer, again on a second call after a smaller one, and
// with a small body far away added (the grid grows its cells, not their
// number).
TEST(ShellContact, CellListMatchesAllPairs) {
  const double r = 0.15, F0 = 0.7;
  const dpd::CounterRng rng(7, 0, 0);
  auto unit = [&](int k) {
    return Vec3(rng.gaussian(k, 0), rng.gaussian(k, 1), rng.gaussian(k, 2)).normalized();
  };
  const Vec3 c0(0.1, 0.2, -0.3);
  std::vector<Body> bodies{sphere(420, 1.0, c0, 0.02, 5),
                           sphere(300, 0.9, c0 + 1.84 * unit(1), 0.02, 6),
                           sphere(520, 1.1, c0 + 2.03 * unit(2), 0.02, 7), Body{}};
  bodies[3].x.resize(3, 60);  // lone points in and around body 0's surface
  for (int i = 0; i < 60; ++i)
    bodies[3].x.col(i) = c0 + (0.85 + 0.3 * rng.uniform(i, 9)) * unit(10 + i);
  ShellContact contact(r, F0);
  const Outcome ref = bruteForce(r, F0, bodies);
  ASSERT_GT(ref.res.pairs, 50);
  for (int pass = 0; pass < 2; ++pass) {
    const Outcome out = evaluate(contact, bodies);
    EXPECT_EQ(out.res.pairs, ref.res.pairs);
    EXPECT_NEAR(out.res.energy, ref.res.energy, 1e-12 * ref.res.energy);
    EXPECT_NEAR(out.res.minDistance, ref.res.minDistance, 1e-12);
    const double scale = maxForce(ref);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Points refF = b < ref.F.size() ? ref.F[b] : Points::Zero(3, bodies[b].x.cols());
      EXPECT_LT((out.F[b] - refF).cwiseAbs().maxCoeff(), 1e-12 * scale) << "body " << b;
    }
    evaluate(contact, {bodies[3], bodies[1]});  // other sizes in between
    if (pass == 0) bodies.push_back(sphere(12, 1e-3, Vec3(1e12, -3e11, 7e11), 0.0, 10));
  }
  EXPECT_EQ(bodies.size(), 5u);
}

// A shell folded flat onto itself (its faces within the range of each
// other) alone: no force. Two shells farther apart than r: none either,
// and their gap is reported.
TEST(ShellContact, NoSelfInteractionAndNothingBeyondTheRange) {
  const double r = 0.1;
  ShellContact contact(r, 1.0);
  Body crumpled = sphere(400, 1.0, Vec3::Zero(), 0.0, 11);
  for (int i = 0; i < crumpled.x.cols(); ++i) {
    const double z = crumpled.x(2, i), x = crumpled.x(0, i);
    crumpled.x(2, i) = 0.02 * z + 0.3 * std::sin(3.0 * x);  // flat and wavy
  }
  const Outcome alone = evaluate(contact, {crumpled});
  EXPECT_EQ(alone.res.pairs, 0);
  EXPECT_EQ(alone.res.energy, 0.0);
  EXPECT_EQ(alone.F[0].cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(alone.res.minDistance, std::numeric_limits<double>::infinity());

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
