// Tests of silhouette.h and of the camera strain of a triangulated shell:
// exactness against independent constructions (convex hull, brute-force
// raster), the analytical outline of an ellipsoid (the acceptance
// test: perimeter within 0.5 %), non-convex outlines, wrinkled shells,
// timing. Exactly degenerate polyhedra: observablesPolyhedronSilhouetteTest.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "outlineStrain.h"
#include "silhouette.h"

namespace observablesTest {
dpd::TriMesh icosphere(int level, double radius);  // observablesShapeTest.cpp
}

namespace {

using dpd::Polygon2;
using dpd::Vec3;
using Eigen::Vector2d;
using observablesTest::icosphere;

double ramanujanII(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Andrew's monotone chain, counter-clockwise.
Polygon2 convexHull(Polygon2 p) {
  std::sort(p.begin(), p.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  Polygon2 h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Area of the union of the projected triangles by brute force: the fraction
// of the cells of an n x n grid whose centre lies in at least one triangle.
double rasterUnionArea(const dpd::TriMesh& m, const dpd::Camera& cam, int n) {
  const std::vector<Vector2d> p = dpd::projectPoints(m.x, cam);
  Vector2d lo = p[0], hi = p[0];
  for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const Vector2d h = (hi - lo) / n;
  std::vector<char> in(static_cast<std::size_t>(n) * n, 0);
  for (const auto& t : m.tri) {
    Vector2d a = p[t[0]], b = p[t[1]], c = p[t[2]];
    if (cross2(b - a, c - a) < 0) std::swap(b, c);
    const Vector2d tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
    const int i0 = std::max(0, int((tlo.x() - lo.x()) / h.x() - 1));
    const int i1 = std::min(n - 1, int((thi.x() - lo.x()) / h.x() + 1));
    const int j0 = std::max(0, int((tlo.y() - lo.y()) / h.y() - 1));
    const int j1 = std::min(n - 1, int((thi.y() - lo.y()) / h.y() + 1));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const Vector2d q = lo + Vector2d((i + 0.5) * h.x(), (j + 0.5) * h.y());
        if (cross2(b - a, q - a) >= 0 && cross2(c - b, q - b) >= 0 && cross2(a - c, q - c) >= 0)
          in[static_cast<std::size_t>(i) * n + j] = 1;
      }
  }
  return std::count(in.begin(), in.end(), 1) * h.x() * h.y();
}

dpd::TriMesh scaled(const dpd::TriMesh& s, const Vec3& semi) {
  dpd::TriMesh e = s;
  e.x = semi.asDiagonal() * s.x;
  return e;
}

TEST(ObservablesSilhouette, CameraConvention) {
  const dpd::Camera c = dpd::Camera::alongY();
  EXPECT_TRUE(c.u.isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(c.v.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(c.direction().isApprox(Vec3::UnitY()));
  const dpd::Camera f = dpd::Camera::fromDirection(Vec3(0, 2, 0), Vec3(0.3, 0, 1));
  EXPECT_TRUE(f.u.isApprox(Vec3(0.3, 0, 1).normalized()));
  EXPECT_TRUE(f.direction().isApprox(Vec3::UnitY()));
  EXPECT_THROW(dpd::Camera::fromDirection(Vec3::UnitY(), Vec3::UnitY()), dpd::InputError);
  dpd::Camera bad;
  bad.v = Vec3(1, 0, 1);
  EXPECT_THROW(dpd::projectPoints(dpd::Points::Zero(3, 2), bad), dpd::InputError);
}

// A convex polyhedron's silhouette is the convex hull of its projected
// vertices: the exact construction must reproduce it to round-off, for an
// oblique camera on a rotated ellipsoid.
TEST(ObservablesSilhouette, ConvexMeshGivesHullExactly) {
  dpd::TriMesh e = scaled(icosphere(4, 1.0), Vec3(150, 110, 90));
  e.x = Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()).toRotationMatrix() * e.x;
  const dpd::Camera cam = dpd::Camera::fromDirection(Vec3(0.2, 1, -0.3), Vec3::UnitZ());
  const Polygon2 s = dpd::silhouette(e, cam);
  const Polygon2 h = convexHull(dpd::projectPoints(e.x, cam));
  EXPECT_GT(dpd::polygonSignedArea(s), 0);  // counter-clockwise
  EXPECT_NEAR(dpd::polygonSignedArea(s) / dpd::polygonSignedArea(h), 1.0, 1e-12);
  EXPECT_NEAR(dpd::polygonPerimeter(s) / dpd::polygonPerimeter(h), 1.0, 1e-12);
}

// The acceptance test. Ellipsoid semi-axes (ax, ay, az) along X, Y,
// Z seen along Y: the outline is the ellipse of semi-axes az (u) and ax (v).
TEST(ObservablesSilhouette, EllipsoidOutlineMatchesAnalyticalPerimeter) {
  const double ax = 110, ay = 120, az = 190;  // a spheroid squeezed in X, Y
  for (int level : {3, 4}) {                  // 642 and 2562 vertices
    const dpd::TriMesh e = scaled(icosphere(level, 1.0), Vec3(ax, ay, az));
    const Polygon2 s = dpd::silhouette(e, dpd::Camera::alongY());
    const double perErr = dpd::polygonPerimeter(s) / ramanujanII(az, ax) - 1;
    const double areaErr = dpd::polygonSignedArea(s) / (M_PI * ax * az) - 1;
    RecordProperty("perimeterError_level" + std::to_string(level), std::to_string(perErr));
    std::printf("level %d: perimeter error %.3e, area error %.3e\n", level, perErr, areaErr);
    EXPECT_LT(std::abs(perErr), 5e-3) << level;
    EXPECT_LT(std::abs(areaErr), 1e-2) << level;
    // Outline extents: 2 az along u, 2 ax along v (mesh poles are exact
    // along u; the v extremes lie within the mesh error).
    double umax = 0, vmax = 0;
    for (const auto& q : s) umax = std::max(umax, q.x()), vmax = std::max(vmax, q.y());
    EXPECT_NEAR(umax, az, 5e-3 * az);
    EXPECT_NEAR(vmax, ax, 5e-3 * ax);
  }
}

// Camera strain of the ellipsoid relative to the sphere it came from: the
// reference segments are equal (a circle), so the mean strain is the
// analytical perimeter ratio - 1, within 0.5 % strain.
TEST(ObservablesSilhouette, CameraStrainOfEllipsoidVsSphere) {
  const double r = 143, ax = 110, ay = 120, az = 190;
  const dpd::TriMesh sphere = icosphere(4, r);
  const dpd::MeshTopology topo = dpd::buildTopology(sphere);
  dpd::TriMesh ell = scaled(sphere, Vec3(ax / r, ay / r, az / r));
  ell.x.colwise() += Vec3(5, -3, 40);  // moved down the channel
  dpd::OutlineStrainTracker tracker;
  tracker.setReference(dpd::silhouette(sphere, topo, dpd::Camera::alongY()));
  const dpd::OutlineStrain st = tracker.measure(dpd::silhouette(ell, topo, dpd::Camera::alongY()));
  const double expected = ramanujanII(az, ax) / (2 * M_PI * r) - 1;
  std::printf("mean strain %.5f, perimeter strain %.5f, analytical %.5f\n", st.meanStrain,
              st.perimeterStrain, expected);
  EXPECT_NEAR(st.meanStrain, expected, 5e-3);
  EXPECT_NEAR(st.perimeterStrain, expected, 5e-3);
  EXPECT_NEAR(st.centroid.x(), 40, 1e-6 * r);  // u = Z
  EXPECT_NEAR(st.centroid.y(), 5, 1e-6 * r);   // v = X
}

// Peanut of revolution about Z: (X, Y, Z) = (a s(z) x, a s(z) y, c z) on the
// unit sphere, s = 1 - k + k z^2. Seen along Y its outline is |X| <= rho(Z),
// non-convex (a waist), area pi a c (1 - 3k/4). Checked against an
// independent brute-force raster of the projected triangles (exactness) and
// the smooth shape (mesh error).
TEST(ObservablesSilhouette, NonConvexPeanutArea) {
  const double a = 100, c = 200, k = 0.6;
  dpd::TriMesh m = icosphere(4, 1.0);
  for (int i = 0; i < m.numVertices(); ++i) {
    const Vec3 p = m.x.col(i);
    const double s = 1 - k + k * p.z() * p.z();
    m.x.col(i) = Vec3(a * s * p.x(), a * s * p.y(), c * p.z());
  }
  const dpd::Camera cam = dpd::Camera::alongY();
  const Polygon2 s = dpd::silhouette(m, cam);
  const double area = dpd::polygonSignedArea(s);
  const double hullArea = dpd::polygonSignedArea(convexHull(dpd::projectPoints(m.x, cam)));
  const double raster = rasterUnionArea(m, cam, 1500);
  const double smooth = M_PI * a * c * (1 - 0.75 * k);
  std::printf("peanut: area/raster - 1 = %.2e, area/smooth - 1 = %.2e, hull/area - 1 = %.3f\n",
              area / raster - 1, area / smooth - 1, hullArea / area - 1);
  EXPECT_LT(area, 0.95 * hullArea);             // really non-convex
  EXPECT_NEAR(area / raster, 1.0, 1e-3);        // raster error ~ 1/1500
  EXPECT_NEAR(area / smooth, 1.0, 5e-3);        // mesh error
  // The waist: at u = 0 the outline is at v = +-a (1 - k).
  double vWaist = 1e9;
  for (const auto& q : s)
    if (std::abs(q.x()) < 0.05 * c) vWaist = std::min(vWaist, std::abs(q.y()));
  EXPECT_NEAR(vWaist, a * (1 - k), 0.01 * a);
  // The camera strain still works: the outline is star-shaped about its centroid.
  dpd::OutlineStrainTracker t;
  t.setReference(s);
  EXPECT_NEAR(t.measure(s).meanStrain, 0.0, 1e-14);
}

// Evans-Fung biconcave disc (Mills 2004 shape, axis Z) seen edge-on along Y:
// the back-facing dimple gives contour loops inside the outline, which must
// be hidden. Expected outline |Z| <= H(X) = max_{rho >= |X|} h(rho): the rim
// hides the dimple. Area by quadrature of 2 H.
TEST(ObservablesSilhouette, BiconcaveEdgeOnHidesTheDimple) {
  const double d0 = 7.82, a0 = 0.0518, a1 = 2.0026, a2 = -4.491;
  auto halfThickness = [&](double rho) {  // z(rho) of the reference-data README
    const double r = rho * rho / (d0 * d0);
    return d0 * std::sqrt(std::max(0.0, 1 - 4 * r)) * (a0 + a1 * r + a2 * r * r);
  };
  dpd::TriMesh m = icosphere(5, 1.0);
  for (int i = 0; i < m.numVertices(); ++i) {
    const Vec3 p = m.x.col(i);
    const double rho2 = p.x() * p.x() + p.y() * p.y();  // unit-sphere radius^2
    const double r = rho2 / 4;                           // (rho d0/2)^2 / d0^2
    m.x.col(i) = Vec3(0.5 * d0 * p.x(), 0.5 * d0 * p.y(), d0 * p.z() * (a0 + a1 * r + a2 * r * r));
  }
  const dpd::Camera cam = dpd::Camera::fromDirection(Vec3::UnitY(), Vec3::UnitX());  // u = X, v = Z
  const Polygon2 s = dpd::silhouette(m, cam);
  const int nq = 20000;
  double expected = 0;
  for (int i = 0; i < nq; ++i) {  // midpoint rule of 2 H(X) over |X| <= d0/2
    const double x = -0.5 * d0 + (i + 0.5) * d0 / nq;
    double hmax = 0;
    for (int j = 0; j <= 400; ++j) {
      const double rho = std::abs(x) + (0.5 * d0 - std::abs(x)) * j / 400.0;
      hmax = std::max(hmax, halfThickness(rho));
    }
    expected += 2 * hmax * d0 / nq;
  }
  const double area = dpd::polygonSignedArea(s);
  const double raster = rasterUnionArea(m, cam, 1500);
  std::printf("biconcave edge-on: area/expected - 1 = %.2e, area/raster - 1 = %.2e\n",
              area / expected - 1, area / raster - 1);
  EXPECT_NEAR(area / raster, 1.0, 2e-3);
  EXPECT_NEAR(area / expected, 1.0, 5e-3);
}

// Randomly wrinkled shells (radial noise up to +-25 %, jitter; some
// triangles fold over)
// under random cameras: many contour loops and crossings inside the
// outline. The area must match the brute-force raster, and every projected
// triangle centroid must lie inside the outline.
TEST(ObservablesSilhouette, WrinkledShellsMatchRaster) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  auto uni = [&] { return dist(rng); };
  for (int trial = 0; trial < 12; ++trial) {
    dpd::TriMesh m = icosphere(trial % 2 ? 3 : 2, 1.0);
    for (int i = 0; i < m.numVertices(); ++i) {
      const Vec3 p = m.x.col(i);
      m.x.col(i) = (1 + 0.25 * uni()) * p + 0.03 * Vec3(uni(), uni(), uni());
    }
    const Vec3 d(uni(), uni(), uni());
    const dpd::Camera cam = dpd::Camera::fromDirection(d, Vec3(uni(), uni(), uni()));
    const Polygon2 s = dpd::silhouette(m, cam);
    // Raster error ~ (cells on the outline) / (cells inside) ~ 1e-4 at
    // n = 1000.
    const double raster = rasterUnionArea(m, cam, 1000);
    EXPECT_NEAR(dpd::polygonSignedArea(s) / raster, 1.0, 3e-4) << "trial " << trial;
    const std::vector<Vector2d> p = dpd::projectPoints(m.x, cam);
    int outside = 0;
    for (const auto& t : m.tri) {
      const Vector2d q = (p[t[0]] + p[t[1]] + p[t[2]]) / 3;
      bool in = false;
      for (std::size_t i = 0, j = s.size() - 1; i < s.size(); j = i++)
        if ((s[i].y() > q.y()) != (s[j].y() > q.y()) &&
            q.x() < (s[j].x() - s[i].x()) * (q.y() - s[i].y()) / (s[j].y() - s[i].y()) + s[i].x())
          in = !in;
      outside += !in;
    }
    EXPECT_EQ(outside, 0) << "trial " << trial;
  }
}

TEST(ObservablesSilhouette, Errors) {
  dpd::TriMesh open = icosphere(1, 1.0);
  open.tri.pop_back();
  EXPECT_THROW(dpd::silhouette(open, dpd::Camera::alongY()), dpd::InputError);
  dpd::TriMesh nan = icosphere(1, 1.0);
  nan.x(0, 3) = std::nan("");
  EXPECT_THROW(dpd::silhouette(nan, dpd::Camera::alongY()), dpd::InputError);
  EXPECT_THROW(dpd::silhouette(dpd::TriMesh{}, dpd::MeshTopology{}, dpd::Camera::alongY()),
               dpd::InputError);
}

}  // namespace
