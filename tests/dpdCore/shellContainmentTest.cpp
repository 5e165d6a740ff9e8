// countOutside (shellContainment.h): its ray count with binned triangles
// must give, point for point, the answer of the solid-angle winding number
// (windingNumber < 0.5), on a sphere and on a squeezed, rippled shell, for
// random points in and around it and for points on its vertices, edges
// and faces (the rays the count hands to the winding number).
#include <gtest/gtest.h>

#include <cmath>

#include "counterRng.h"
#include "shellContainment.h"
#include "sphereMesh.h"

namespace {

using dpd::Points;
using dpd::Vec3;

int bruteForce(const dpd::TriMesh& m, const Points& q) {
  int out = 0;
  for (int i = 0; i < q.cols(); ++i) out += dpd::windingNumber(m.x, m.tri, q.col(i)) < 0.5;
  return out;
}

// n points uniform in the box [-s, s]^3 (seeded)
Points randomPoints(int n, double s, std::uint64_t seed) {
  const dpd::CounterRng rng(seed, 0, 0);
  Points q(3, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) q(d, i) = s * (2 * rng.uniform(i, d) - 1);
  return q;
}

// Each point alone: the count of the one-column block against brute force
void expectSameEachPoint(const dpd::TriMesh& m, const Points& q) {
  int mismatches = 0;
  for (int i = 0; i < q.cols(); ++i) {
    const Points one = q.col(i);
    mismatches += dpd::countOutside(m.x, m.tri, one) != bruteForce(m, one);
  }
  EXPECT_EQ(mismatches, 0);
}

dpd::TriMesh squeezedShell() {
  dpd::TriMesh m = dpd::makeSphere(642, 1.0);
  for (int i = 0; i < m.x.cols(); ++i) {
    Vec3 p = m.x.col(i);
    p.x() *= 0.6;  // squeezed
    p.z() *= 1.4;
    p *= 1.0 + 0.1 * std::sin(5 * p.y()) * std::cos(3 * p.z());  // rippled
    m.x.col(i) = p;
  }
  return m;
}

}  // namespace

TEST(ShellContainment, RayCountMatchesWindingNumberOnASphere) {
  const dpd::TriMesh m = dpd::makeSphere(642, 1.0);
  const Points q = randomPoints(4000, 1.3, 7);
  const int out = dpd::countOutside(m.x, m.tri, q);
  EXPECT_EQ(out, bruteForce(m, q));
  // about the volume fraction outside the unit ball in the box
  EXPECT_GT(out, 2000);
  EXPECT_LT(out, 3600);
  expectSameEachPoint(m, q.leftCols(500));
}

TEST(ShellContainment, RayCountMatchesWindingNumberOnASqueezedRippledShell) {
  const dpd::TriMesh m = squeezedShell();
  const Points q = randomPoints(4000, 1.6, 11);
  EXPECT_EQ(dpd::countOutside(m.x, m.tri, q), bruteForce(m, q));
  expectSameEachPoint(m, q.leftCols(500));
}

TEST(ShellContainment, DegenerateRaysFallBackToTheWindingNumber) {
  const dpd::TriMesh m = squeezedShell();
  // Points on vertices, edge midpoints and face centroids, and the same
  // nudged inwards and outwards along z and x: rays through vertices and
  // edges, points on the surface
  const int nt = static_cast<int>(m.tri.size());
  Points q(3, 3 * 3 * 60);
  int k = 0;
  for (int j = 0; j < 60; ++j) {
    const auto& t = m.tri[(j * 37) % nt];
    const Vec3 a = m.x.col(t[0]), b = m.x.col(t[1]), c = m.x.col(t[2]);
    for (const Vec3& p : {a, Vec3(0.5 * (a + b)), Vec3((a + b + c) / 3)})
      for (const Vec3& e : {Vec3(0, 0, 0), Vec3(0, 0, 1e-9), Vec3(-1e-9, 0, 0)}) q.col(k++) = p + e;
  }
  expectSameEachPoint(m, q);
  // and x = 0 lines of points on the shell's axis (rays along the pole)
  Points axis(3, 41);
  for (int i = 0; i < 41; ++i) axis.col(i) = Vec3(0, 0, -1.6 + 0.08 * i);
  expectSameEachPoint(m, axis);
}
