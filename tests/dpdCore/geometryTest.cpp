// Sphere and Evans-Fung meshes (sphereMesh.h, evansFung.h): counts, Euler
// characteristic, closedness and orientation, element quality, area and
// volume against the exact shapes. Quality thresholds were set from the
// measured values (doc/notes.md; most are printed by the tests) with a
// margin, not tuned to pass.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "evansFung.h"
#include "meshCheck.h"
#include "sphereMesh.h"

namespace {

using dpd::TriMesh;
using dpd::Vec3;

// Area and volume of the Evans-Fung surface of revolution, by the
// trapezoidal rule on its meridian (independent of the mesh code).
void evansFungExact(double d0, double& area, double& volume) {
  dpd::EvansFungShape shape;
  shape.D0 = d0;
  const dpd::EvansFungMap map(shape);
  const int n = 200000;
  area = volume = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t0 = 0.5 * M_PI * k / n, t1 = 0.5 * M_PI * (k + 1) / n;
    const double r0 = 0.5 * d0 * std::sin(t0), r1 = 0.5 * d0 * std::sin(t1);
    const double z0 = map.halfThickness(r0), z1 = map.halfThickness(r1);
    area += 2.0 * M_PI * 0.5 * (r0 + r1) * std::hypot(r1 - r0, z1 - z0);
    volume += M_PI * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0 * (z0 - z1);
  }
  area *= 2.0, volume *= 2.0;  // both halves
}

void expectClosedSphereTopology(const TriMesh& m, int n) {
  ASSERT_EQ(m.numVertices(), n);
  EXPECT_EQ(m.numTriangles(), 2 * n - 4);
  const dpd::MeshQuality q = dpd::meshQuality(m);
  EXPECT_EQ(q.numEdges, 3 * n - 6);
  EXPECT_EQ(q.numVertices - q.numEdges + q.numTriangles, 2);  // Euler
  EXPECT_NO_THROW(dpd::checkClosedSurface(m, "sphere N=" + std::to_string(n)));
  const dpd::MeshTopology topo = dpd::buildTopology(m);
  EXPECT_EQ(static_cast<int>(topo.edges.size()), 3 * n - 6);
  EXPECT_GT(dpd::signedVolume(m), 0.0);
}

TEST(GeometrySphere, CountsEulerClosedOutward) {
  for (int n : {12, 13, 100, 500, 1001, 1940, 5000}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    const TriMesh m = dpd::makeSphere(n, 2.5);
    expectClosedSphereTopology(m, n);
    for (int i = 0; i < n; ++i) ASSERT_NEAR(m.x.col(i).norm(), 2.5, 1e-12);
  }
}

TEST(GeometrySphere, EveryVertexCountFrom12To80AndRawHull) {
  for (int n = 12; n <= 80; ++n) {
    SCOPED_TRACE("N = " + std::to_string(n));
    expectClosedSphereTopology(dpd::makeSphere(n, 1.0), n);
    expectClosedSphereTopology(dpd::makeSphere(n, 1.0, 0, 0), n);  // raw Fibonacci hull
  }
}

TEST(GeometrySphere, TwelveVerticesGiveTheRegularIcosahedron) {
  const dpd::MeshQuality q = dpd::meshQuality(dpd::makeSphere(12, 1.0));
  EXPECT_LT(q.relStdEdge, 1e-6);  // regular: all edges equal
  EXPECT_EQ(q.valenceCount.back(), 12);
  EXPECT_EQ(q.valenceCount.size(), 6u);  // all valence 5
  EXPECT_NEAR(q.meanEdge, 4.0 / std::sqrt(10.0 + 2.0 * std::sqrt(5.0)), 1e-6);
}

TEST(GeometrySphere, Quality1940) {
  const double r = 143.0;  // paper: diameter 286 um
  const TriMesh m = dpd::makeSphere(1940, r);
  expectClosedSphereTopology(m, 1940);
  const dpd::MeshQuality q = dpd::meshQuality(m);
  std::cout << "makeSphere(1940, 143):\n" << q;
  EXPECT_LT(q.relStdEdge, 0.06);
  EXPECT_GT(q.minAngle, 40.0);
  EXPECT_LT(q.maxAngle, 90.0);         // acute triangles only
  EXPECT_LT(q.maxAspectRatio, 1.4);
  EXPECT_GT(q.minEdge, 0.75 * q.meanEdge);
  EXPECT_LT(q.maxEdge, 1.3 * q.meanEdge);
  for (std::size_t k = 0; k < q.valenceCount.size(); ++k) {
    if (k < 5 || k > 7) {
      EXPECT_EQ(q.valenceCount[k], 0) << "valence " << k;
    }
  }
  // The raw Fibonacci hull is much worse: the relaxation is what makes the
  // edges uniform.
  const dpd::MeshQuality raw = dpd::meshQuality(dpd::makeSphere(1940, r, 0, 0));
  EXPECT_GT(raw.relStdEdge, 0.1);
  EXPECT_LT(q.relStdEdge, 0.5 * raw.relStdEdge);

  // Inscribed polyhedron: slightly less than the sphere, within 1 %.
  const double a = dpd::surfaceArea(m) / (4.0 * M_PI * r * r);
  const double v = dpd::signedVolume(m) / (4.0 / 3.0 * M_PI * r * r * r);
  EXPECT_LT(a, 1.0);
  EXPECT_GT(a, 0.99);
  EXPECT_LT(v, 1.0);
  EXPECT_GT(v, 0.99);
}

// Deterministic: the same mesh for the same arguments (its cost is printed
// by bench/setUpBench)
TEST(GeometrySphere, Deterministic) {
  const TriMesh a = dpd::makeSphere(1940, 143.0);
  const TriMesh b = dpd::makeSphere(1940, 143.0);
  EXPECT_TRUE(a.x == b.x);
  EXPECT_TRUE(a.tri == b.tri);
}

TEST(GeometrySphere, RejectsBadArguments) {
  EXPECT_THROW(dpd::makeSphere(11, 1.0), dpd::InputError);
  EXPECT_THROW(dpd::makeSphere(100, 0.0), dpd::InputError);
  EXPECT_THROW(dpd::makeSphere(100, 1.0, -1), dpd::InputError);
  try {
    dpd::makeSphere(5, 1.0);
    ADD_FAILURE() << "no InputError";
  } catch (const dpd::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("numVertices = 5"), std::string::npos) << e.what();
  }
}

TEST(GeometryHull, ConvexClosedForScatteredPoints) {
  // Points in a cube from a fixed LCG: many lie inside the hull.
  const int n = 400;
  dpd::Points x(3, n);
  std::uint64_t s = 12345;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      x(k, i) = static_cast<double>(s >> 11) / 9007199254740992.0 - 0.5;
    }
  const std::vector<dpd::Triangle> tri = dpd::convexHull(x);
  std::map<std::pair<int, int>, int> directed;
  std::vector<char> used(n, 0);
  for (const auto& t : tri) {
    const Vec3 a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
    const Vec3 nrm = (b - a).cross(c - a).normalized();
    for (int i = 0; i < n; ++i) ASSERT_LE(nrm.dot(x.col(i) - a), 1e-12) << "point " << i << " outside";
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}], used[t[k]] = 1;
  }
  for (const auto& e : directed) {
    EXPECT_EQ(e.second, 1);
    EXPECT_EQ(directed.count({e.first.second, e.first.first}), 1u);  // closed, oriented
  }
  int nv = 0;
  for (char u : used) nv += u;
  EXPECT_EQ(nv - static_cast<int>(directed.size()) / 2 + static_cast<int>(tri.size()), 2);
  EXPECT_LT(nv, n);
  dpd::Points flat = dpd::Points::Zero(3, 5);
  flat.row(0) << 0, 1, 0, 1, 0.5;
  flat.row(1) << 0, 0, 1, 1, 0.5;
  EXPECT_THROW(dpd::convexHull(flat), dpd::InputError);  // coplanar
}

TEST(GeometryEvansFung, AreaVolumeAgainstReferenceAndExactShape) {
  double aExact, vExact;
  evansFungExact(7.82, aExact, vExact);  // 134.09 um^2, 94.10 um^3
  // Reference-data README: area 135 um^2, volume 94 um^3 (within 3 %).
  EXPECT_NEAR(aExact, 135.0, 0.03 * 135.0);
  EXPECT_NEAR(vExact, 94.0, 0.03 * 94.0);
  const TriMesh m = dpd::makeEvansFung(1940, 7.82);
  expectClosedSphereTopology(m, 1940);
  const double a = dpd::surfaceArea(m), v = dpd::signedVolume(m);
  std::cout << "Evans-Fung 1940: area " << a << " (exact " << aExact << "), volume " << v
            << " (exact " << vExact << ")\n";
  EXPECT_NEAR(a, 135.0, 0.03 * 135.0);
  EXPECT_NEAR(v, 94.0, 0.03 * 94.0);
  EXPECT_NEAR(a, aExact, 0.005 * aExact);
  EXPECT_NEAR(v, vExact, 0.007 * vExact);
  EXPECT_LT(a, aExact);                      // chords cut the curved surface
}

TEST(GeometryEvansFung, VerticesOnSurfaceAndGoodQuality) {
  const double d0 = 7.82;
  const TriMesh m = dpd::makeEvansFung(1940, d0);
  const dpd::EvansFungMap map{dpd::EvansFungShape{}};
  double rhoMax = 0.0;
  for (int i = 0; i < m.numVertices(); ++i) {
    const double rho = std::hypot(m.x(0, i), m.x(1, i));
    ASSERT_LE(rho, 0.5 * d0 * (1.0 + 1e-12));
    ASSERT_NEAR(std::abs(m.x(2, i)), map.halfThickness(rho), 1e-9 * d0) << "vertex " << i;
    rhoMax = std::max(rhoMax, rho);
  }
  EXPECT_GT(rhoMax, 0.499 * d0);
  const dpd::MeshQuality q = dpd::meshQuality(m);
  std::cout << "makeEvansFung(1940, 7.82):\n" << q;
  EXPECT_LT(q.relStdEdge, 0.06);
  EXPECT_GT(q.minAngle, 38.0);
  EXPECT_LT(q.maxAspectRatio, 1.45);
  // Far better than the sphere mesh mapped without relaxation.
  EXPECT_GT(dpd::meshQuality(dpd::makeEvansFung(1940, d0, 0, 0)).relStdEdge, 0.15);
}

TEST(GeometryEvansFung, SmallMeshesAndJacobian) {
  for (int n : {100, 500}) expectClosedSphereTopology(dpd::makeEvansFung(n, 7.82), n);
  const dpd::EvansFungMap map{dpd::EvansFungShape{}};
  for (const Vec3& u0 : {Vec3(0.3, -0.2, 0.9), Vec3(0.9, 0.1, -0.2), Vec3(-0.1, 0.05, -0.99)}) {
    const Vec3 u = u0.normalized();
    const Eigen::Matrix3d j = map.jacobian(u);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      const Vec3 fd = (map.map(u + h * Vec3::Unit(k)) - map.map(u - h * Vec3::Unit(k))) / (2 * h);
      EXPECT_LT((fd - j.col(k)).norm(), 1e-6 * j.norm()) << "column " << k;
    }
  }
  dpd::EvansFungShape bad;
  bad.a0 = -0.1;
  EXPECT_THROW(dpd::EvansFungMap{bad}, dpd::InputError);
  EXPECT_THROW(dpd::makeEvansFung(500, -1.0), dpd::InputError);
}

}  // namespace
