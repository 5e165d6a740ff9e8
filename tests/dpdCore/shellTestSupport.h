// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the shell-shell force tests (shellContactTest.cpp,
// shellAdhesionTest.cpp, shellAdhesionCellListTest.cpp): bodies made of
// perturbed sphere meshes, a wrapper that runs addForces on fresh force
// arrays, the adhesion law written out, a brute-force nearest-point
// reference over all pairs, and the checks the contact and adhesion tests
// make alike. Header-only, inline.
#ifndef DPDCORE_TESTS_SHELLTESTSUPPORT_H
#define DPDCORE_TESTS_SHELLTESTSUPPORT_H

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "counterRng.h"
#include "shellAdhesion.h"
#include "shellContact.h"
#include "sphereMesh.h"

namespace shellTest {

using dpd::AdhesionParameters;
using dpd::ContactResult;
using dpd::ContactSurface;
using dpd::Points;
using dpd::ShellAdhesion;
using dpd::ShellContact;
using dpd::Triangle;
using dpd::Vec3;

// A body: its vertices, triangles (none for lone points) and the area of
// each vertex (adhesion only).
struct Body { Points x; std::vector<Triangle> tri; double area = 0.0; };
// Forces on each body and what the force reports.
struct Outcome { std::vector<Points> F; ContactResult res; };

// Calls add(surfaces, vertex areas, force pointers) on fresh zero forces.
template <class AddForces>
Outcome evaluateWith(const std::vector<Body>& bodies, AddForces add) {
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
  out.res = add(s, area, F);
  return out;
}

inline Outcome evaluate(ShellContact& contact, const std::vector<Body>& bodies) {
  return evaluateWith(bodies, [&](const auto& s, const auto&, const auto& F) {
    return contact.addForces(s, F);
  });
}

inline Outcome evaluate(ShellAdhesion& adhesion, const std::vector<Body>& bodies) {
  return evaluateWith(bodies, [&](const auto& s, const auto& area, const auto& F) {
    return adhesion.addForces(s, area, F);
  });
}

// The adhesion law written out from its definition: U(s) and U'(s) for
// one vertex of area a (u = Morse, shifted-force cut-off, linear inside).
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
inline Body sphere(int nv, double radius, const Vec3& c, double amp, std::uint64_t seed) {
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

// Three perturbed spheres (radii 1, 0.9, 1.1), bodies 1 and 2 at d1 and d2
// from body 0 in random directions, and, as body 3, 60 lone points in and
// around body 0's surface.
inline std::vector<Body> threeShellsAndACloud(double d1, double d2) {
  const dpd::CounterRng rng(7, 0, 0);
  auto unit = [&](int k) {
    return Vec3(rng.gaussian(k, 0), rng.gaussian(k, 1), rng.gaussian(k, 2)).normalized();
  };
  const Vec3 c0(0.1, 0.2, -0.3);
  std::vector<Body> bodies{sphere(420, 1.0, c0, 0.02, 5),
                           sphere(300, 0.9, c0 + d1 * unit(1), 0.02, 6),
                           sphere(520, 1.1, c0 + d2 * unit(2), 0.02, 7), Body{}};
  bodies[3].x.resize(3, 60);
  for (int i = 0; i < 60; ++i)
    bodies[3].x.col(i) = c0 + (0.85 + 0.3 * rng.uniform(i, 9)) * unit(10 + i);
  return bodies;
}

// A sphere folded flat onto itself (its faces within range of each other).
inline Body crumpledSphere() {
  Body crumpled = sphere(400, 1.0, Vec3::Zero(), 0.0, 11);
  for (int i = 0; i < crumpled.x.cols(); ++i) {
    const double z = crumpled.x(2, i), x = crumpled.x(0, i);
    crumpled.x(2, i) = 0.02 * z + 0.3 * std::sin(3.0 * x);  // flat and wavy
  }
  return crumpled;
}

// The closest point p on a triangle by another route than Ericson's
// regions: the projection onto the plane if it falls inside, else the
// nearest point of the three edges. Returns q - p (from q - corner, for
// round-off) and the weights w (p = sum w_k corner k).
inline Vec3 referenceClosest(const Vec3& q, const Vec3* y, Vec3& w) {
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

// The nearest point p of a body's triangles to x, every triangle tried:
// x - p, its weights w on triangle T, T's unit normal n, d = |x - p| and
// the signed distance s (negative behind T).
struct NearestPoint { Vec3 xp, w, n; Triangle T; double d, s; };

inline NearestPoint nearestPoint(const Vec3& x, const Body& body) {
  NearestPoint q{Vec3::Constant(std::numeric_limits<double>::infinity()), {}, {}, {}, 0.0, 0.0};
  for (const Triangle& t : body.tri) {
    const Vec3 y[3] = {body.x.col(t[0]), body.x.col(t[1]), body.x.col(t[2])};
    Vec3 wt;
    const Vec3 c = referenceClosest(x, y, wt);
    if (c.squaredNorm() < q.xp.squaredNorm()) {
      q.xp = c, q.w = wt, q.T = t;
      q.n = (y[1] - y[0]).cross(y[2] - y[0]).normalized();
    }
  }
  q.d = q.xp.norm();
  q.s = q.xp.dot(q.n) >= 0.0 ? q.d : -q.d;
  return q;
}

// A law summed over all (vertex, other body) pairs, every triangle tried.
// law(vertex's body, nearest point, res) adds the pair's energy and gap to
// res and returns the force's magnitude along +-(x - p) (outward), or
// nothing if the pair is out of range.
template <class PairLaw>
Outcome allPairs(const std::vector<Body>& bodies, PairLaw law) {
  Outcome out;
  for (const Body& b : bodies) out.F.push_back(Points::Zero(3, b.x.cols()));
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (int i = 0; i < bodies[a].x.cols(); ++i)
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (b == a || bodies[b].tri.empty()) continue;
        const NearestPoint q = nearestPoint(bodies[a].x.col(i), bodies[b]);
        const std::optional<double> magnitude = law(bodies[a], q, out.res);
        if (!magnitude) continue;
        ++out.res.pairs;
        const Vec3 g = q.d > 0.0 ? Vec3((q.s >= 0 ? 1.0 : -1.0) * q.xp / q.d) : q.n;
        const Vec3 f = *magnitude * g;
        out.F[a].col(i) += f;
        for (int k = 0; k < 3; ++k) out.F[b].col(q.T[k]) -= q.w[k] * f;
      }
  return out;
}

inline double maxForce(const Outcome& o) {
  double m = 0.0;
  for (const Points& f : o.F) m = std::max(m, f.colwise().norm().maxCoeff());
  return m;
}

// How many force components the gradient check compared (a vertex with a
// force, or an idle one) and how many it skipped at a kink.
struct GradientCount { int checked = 0, skipped = 0, zeros = 0; };

// F = -grad E by central differences of step h, for every coordinate of
// every vertex that carries a force in base and of every tenth idle one.
// A second difference above kink marks a kink (nearest triangle switching
// inside the step): skipped. Tolerance 1e-5 of the vertex's force, at
// least of floor.
template <class Force>
GradientCount expectForceIsMinusTheEnergyGradient(Force& force, std::vector<Body>& bodies,
                                                  const Outcome& base, double h, double kink,
                                                  double floor) {
  GradientCount n;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (int i = 0; i < bodies[b].x.cols(); ++i) {
      const double fi = base.F[b].col(i).norm();
      if (fi == 0.0 && i % 10 != 0) continue;  // a sample of the idle vertices
      for (int d = 0; d < 3; ++d) {
        const double x0 = bodies[b].x(d, i);
        bodies[b].x(d, i) = x0 + h;
        const double ep = evaluate(force, bodies).res.energy;
        bodies[b].x(d, i) = x0 - h;
        const double em = evaluate(force, bodies).res.energy;
        bodies[b].x(d, i) = x0;
        if (std::abs(ep - 2.0 * base.res.energy + em) > kink && ++n.skipped) continue;
        const double fd = -(ep - em) / (2.0 * h);
        EXPECT_LT(std::abs(fd - base.F[b](d, i)), 1e-5 * std::max(fi, floor))
            << "body " << b << " vertex " << i;
        ++(fi > 0.0 ? n.checked : n.zeros);
      }
    }
  return n;
}

// Sum F = 0 and sum x × F = 0 (about the origin) for the bodies, which
// must make more than 20 pairs.
template <class Force>
void expectMomentumAndTorqueConserved(Force& force, const std::vector<Body>& bodies) {
  const Outcome out = evaluate(force, bodies);
  ASSERT_GT(out.res.pairs, 20);
  Vec3 sum = Vec3::Zero(), torque = Vec3::Zero();
  double sumF = 0.0, sumXF = 0.0;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (int i = 0; i < bodies[b].x.cols(); ++i) {
      const Vec3 x = bodies[b].x.col(i), f = out.F[b].col(i);
      sum += f;
      torque += x.cross(f);
      sumF += f.norm();
      sumXF += x.norm() * f.norm();
    }
  EXPECT_LT(sum.norm(), 1e-12 * sumF);
  EXPECT_LT(torque.norm(), 1e-12 * sumXF);
}

// The cell list gives the all-pairs answer ref (energy within energyTol),
// again on a second call after a call on other sizes, and with a small
// body far away added (the grid grows its cells, not their number).
template <class Force>
void expectCellListMatches(Force& force, std::vector<Body>& bodies, const Outcome& ref,
                           double energyTol) {
  for (int pass = 0; pass < 2; ++pass) {
    const Outcome out = evaluate(force, bodies);
    EXPECT_EQ(out.res.pairs, ref.res.pairs);
    EXPECT_NEAR(out.res.energy, ref.res.energy, energyTol);
    EXPECT_NEAR(out.res.minDistance, ref.res.minDistance, 1e-12);
    const double scale = maxForce(ref);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Points refF = b < ref.F.size() ? ref.F[b] : Points::Zero(3, bodies[b].x.cols());
      EXPECT_LT((out.F[b] - refF).cwiseAbs().maxCoeff(), 1e-12 * scale) << "body " << b;
    }
    evaluate(force, {bodies[3], bodies[1]});  // other sizes in between
    if (pass == 0) bodies.push_back(sphere(12, 1e-3, Vec3(1e12, -3e11, 7e11), 0.0, 10));
  }
  EXPECT_EQ(bodies.size(), 5u);
}

// The crumpled sphere alone: no pairs, energy, force or gap.
template <class Force>
void expectNoSelfInteraction(Force& force) {
  const Outcome alone = evaluate(force, {crumpledSphere()});
  EXPECT_EQ(alone.res.pairs, 0);
  EXPECT_EQ(alone.res.energy, 0.0);
  EXPECT_EQ(alone.F[0].cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(alone.res.minDistance, std::numeric_limits<double>::infinity());
}

}  // namespace shellTest

#endif  // DPDCORE_TESTS_SHELLTESTSUPPORT_H
