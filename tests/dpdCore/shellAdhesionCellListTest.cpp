// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell adhesion (shellAdhesion.h): the cell list against an
// all-pairs reference, no self-interaction, nothing beyond the cut-off
// (the law itself: shellAdhesionTest.cpp).
#include "shellAdhesion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "counterRng.h"
#include "sphereMesh.h"

namespace {

using dpd::AdhesionParameters;
using dpd::ContactResult;
using dpd::ContactSurface;
using dpd::Points;
using dpd::ShellAdhesion;
using dpd::Triangle;
using dpd::Vec3;

struct Body { Points x; std::vector<Triangle> tri; double area = 0.0; };
struct Outcome { std::vector<Points> F; ContactResult res; };

Outcome evaluate(ShellAdhesion& adhesion, const std::vector<Body>& bodies) {
  Outcome out;
  std::vector<ContactSurface> s;
  std::vector<double> area;
  for (const Body& b : bodies) {
    s.push_back({&b.x, &b.tri});
    area.push_back(b.area);
    out.F.push_back(Points::Zero(3, b.x.cols()));
  }
  std::vector<Points*> F;
  for (Points& f : out.F) F.push_back(&f);
  out.res = adhesion.addForces(s, area, F);
  return out;
}

// The law written out from its definition: U(s) and U'(s) for one vertex
// of area a (u = Morse, shifted-force cut-off, linear inside).
struct Law {
  AdhesionParameters p;
  double a;
  double u(double s) const {
    return 0.5 * p.energyPerArea * a * (std::pow(1.0 - std::exp(-(s - p.gap) / p.width), 2) - 1.0);
  }
  double du(double s) const {
    const double e = std::exp(-(s - p.gap) / p.width);
    return p.energyPerArea * a * (1.0 - e) * e / p.width;
  }
  double U(double s) const {
    if (s >= p.cutoff) return 0.0;
    if (s < 0.0) return U(0.0) + s * dU(0.0);
    return u(s) - u(p.cutoff) - (s - p.cutoff) * du(p.cutoff);
  }
  double dU(double s) const {
    if (s >= p.cutoff) return 0.0;
    return du(std::max(s, 0.0)) - du(p.cutoff);
  }
};

// A sphere mesh with each coordinate moved by up to +-amp, turned by a
// random rotation and centred at c; vertex area 4 pi R^2 / N.
Body sphere(int nv, double radius, const Vec3& c, double amp, std::uint64_t seed) {
  const dpd::TriMesh m = dpd::makeSphere(nv, radius);
  const dpd::CounterRng rng(seed, 0, 0);
  const Eigen::Quaterniond q(rng.gaussian(0, 100), rng.gaussian(1, 100), rng.gaussian(2, 100),
                             rng.gaussian(3, 100));
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  Body b{Points(3, m.numVertices()), m.tri, 4.0 * M_PI * radius * radius / m.numVertices()};
  for (int i = 0; i < m.numVertices(); ++i) {
    const Vec3 e(rng.uniform(i, 0), rng.uniform(i, 1), rng.uniform(i, 2));
    b.x.col(i) = c + R * (m.x.col(i) + amp * (2.0 * e - Vec3::Ones()));
  }
  return b;
}

// The closest point p on a triangle by another route than Ericson's
// regions: the projection onto the plane if it falls inside, else the
// nearest point of the three edges. Returns q - p and the weights w.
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
Outcome bruteForce(const AdhesionParameters& p, const std::vector<Body>& bodies) {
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
        if (d >= p.cutoff) continue;
        const double s = xp.dot(n) >= 0.0 ? d : -d;
        const Law law{p, bodies[a].area};
        out.res.minDistance = std::min(out.res.minDistance, s);
        ++out.res.pairs;
        out.res.energy += law.U(s);
        const Vec3 g = d > 0.0 ? Vec3((s >= 0 ? 1.0 : -1.0) * xp / d) : n;
        const Vec3 f = -law.dU(s) * g;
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

// Three shells and a cloud of lone points at random: the cell list gives
// the all-pairs answer, again on a second call after a smaller one, and
// with a small body far away added.
TEST(ShellAdhesion, CellListMatchesAllPairs) {
  const AdhesionParameters p{0.9, 0.03, 0.04, 0.2};
  const dpd::CounterRng rng(7, 0, 0);
  auto unit = [&](int k) {
    return Vec3(rng.gaussian(k, 0), rng.gaussian(k, 1), rng.gaussian(k, 2)).normalized();
  };
  const Vec3 c0(0.1, 0.2, -0.3);
  std::vector<Body> bodies{sphere(420, 1.0, c0, 0.02, 5),
                           sphere(300, 0.9, c0 + 1.95 * unit(1), 0.02, 6),
                           sphere(520, 1.1, c0 + 2.15 * unit(2), 0.02, 7), Body{}};
  bodies[3].x.resize(3, 60);  // lone points in and around body 0's surface
  bodies[3].area = 0.05;
  for (int i = 0; i < 60; ++i)
    bodies[3].x.col(i) = c0 + (0.85 + 0.3 * rng.uniform(i, 9)) * unit(10 + i);
  ShellAdhesion adhesion(p);
  const Outcome ref = bruteForce(p, bodies);
  ASSERT_GT(ref.res.pairs, 80);
  ASSERT_LT(ref.res.minDistance, 0.0);
  for (int pass = 0; pass < 2; ++pass) {
    const Outcome out = evaluate(adhesion, bodies);
    EXPECT_EQ(out.res.pairs, ref.res.pairs);
    EXPECT_NEAR(out.res.energy, ref.res.energy, 1e-12 * std::abs(ref.res.energy));
    EXPECT_NEAR(out.res.minDistance, ref.res.minDistance, 1e-12);
    const double scale = maxForce(ref);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Points refF = b < ref.F.size() ? ref.F[b] : Points::Zero(3, bodies[b].x.cols());
      EXPECT_LT((out.F[b] - refF).cwiseAbs().maxCoeff(), 1e-12 * scale) << "body " << b;
    }
    evaluate(adhesion, {bodies[3], bodies[1]});  // other sizes in between
    if (pass == 0) bodies.push_back(sphere(12, 1e-3, Vec3(1e12, -3e11, 7e11), 0.0, 10));
  }
  EXPECT_EQ(bodies.size(), 5u);
}

// A shell folded flat onto itself alone: no force. Two shells farther
// apart than s_c: none either.
TEST(ShellAdhesion, NoSelfInteractionAndNothingBeyondTheCutoff) {
  const AdhesionParameters p{1.0, 0.02, 0.02, 0.1};
  ShellAdhesion adhesion(p);
  Body crumpled = sphere(400, 1.0, Vec3::Zero(), 0.0, 11);
  for (int i = 0; i < crumpled.x.cols(); ++i) {
    const double z = crumpled.x(2, i), x = crumpled.x(0, i);
    crumpled.x(2, i) = 0.02 * z + 0.3 * std::sin(3.0 * x);  // flat and wavy
  }
  const Outcome alone = evaluate(adhesion, {crumpled});
  EXPECT_EQ(alone.res.pairs, 0);
  EXPECT_EQ(alone.res.energy, 0.0);
  EXPECT_EQ(alone.F[0].cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(alone.res.minDistance, std::numeric_limits<double>::infinity());

  // faces inside the spheres by at most the sagitta of an edge
  const Outcome apart = evaluate(adhesion, {sphere(400, 1.0, Vec3::Zero(), 0.0, 12),
                                            sphere(400, 1.0, Vec3(2.0 + 1.05 * p.cutoff, 0, 0), 0.0, 13)});
  EXPECT_EQ(apart.res.pairs, 0);
  EXPECT_EQ(apart.res.energy, 0.0);
  EXPECT_EQ(maxForce(apart), 0.0);
  const Outcome near = evaluate(adhesion, {sphere(400, 1.0, Vec3::Zero(), 0.0, 12),
                                           sphere(400, 1.0, Vec3(2.0 + p.gap, 0, 0), 0.0, 13)});
  EXPECT_GT(near.res.pairs, 0);
  EXPECT_LT(near.res.energy, 0.0);
}
