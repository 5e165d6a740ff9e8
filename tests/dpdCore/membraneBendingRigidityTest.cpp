// The continuum bending rigidity of the dihedral energy of bendingForce.h
// (paper eq. 12), measured on the code's own kernel: which kappa does
//     V = sum_edges kb [1 - cos(theta - theta0)]
// have on a near-equilateral triangular lattice? (bendingRigidityFromKb()
// in bendingForce.h gives the formula adopted, with its derivation.)
//
// 1. Cylinders: an equilateral lattice of edge a wrapped isometrically onto
//    a cylinder of radius R (vertices on the cylinder, theta0 = 0), in both
//    orientations (an edge family along the circumference, or along the
//    axis). Helfrich's energy per area of a cylinder is kappa / (2 R^2), so
//        kappa_measured = 2 R^2 (energy per vertex) / (area per vertex).
//    It must equal sqrt(3) kb / 2 to O((a/R)^2) and be independent of the
//    orientation; the other values found in the literature, sqrt(3) kb / 4
//    (normal angle = curvature x centroid distance a/sqrt3) and kb / sqrt3,
//    are 50 % and 33 % below and are excluded by the test.
// 2. Spheres (the shell meshes of sphereMesh.h, theta0 = 0): the energy
//    4 pi (2 kappa + kappa_G) with the lattice's Gaussian modulus
//    kappa_G = -(4/3) kappa, i.e. 4 pi kb / sqrt3 (not Helfrich's 8 pi kc of a
//    sphere with kappa_G = 0: a closed surface's Gaussian term is a
//    constant and does not act on its shape, which is why Fedosov's
//    sphere argument and the cylinder give different numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "bendingForce.h"
#include "sphereMesh.h"

namespace {

using namespace dpd;

const double kPi = std::acos(-1.0);
const double kSqrt3 = std::sqrt(3.0);

// Energy per vertex of an equilateral lattice (edge a) wrapped onto a
// cylinder, by the bending kernel itself; hinges of the three edge families
// averaged separately (their counts differ at the open ends).
//   alongCircumference = true : rows of the lattice (one edge family) run
//       around the cylinder: n vertices per row, `rows` rows along the axis;
//   false: the rows run along the axis, 2 n rows around (periodic), `rows`
//       vertices per row.
double cylinderEnergyPerVertex(bool alongCircumference, int n, int rows, double a, double kb,
                               double& radius) {
  const int ni = alongCircumference ? n : rows;  // vertices per row
  const int nj = alongCircumference ? rows : 2 * n;  // rows (even when periodic)
  const bool periodicI = alongCircumference, periodicJ = !alongCircumference;
  const double h = 0.5 * kSqrt3 * a;  // row spacing
  auto id = [&](int i, int j) -> int {
    if (periodicI) i = (i % ni + ni) % ni;
    if (periodicJ) j = (j % nj + nj) % nj;
    if (i < 0 || i >= ni || j < 0 || j >= nj) return -1;
    return i + ni * j;
  };
  // Flat positions: row j at height j h, offset a/2 on odd rows.
  Points flat(3, ni * nj), x(3, ni * nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) flat.col(id(i, j)) = Vec3(i * a + 0.5 * a * (j % 2), j * h, 0);
  radius = alongCircumference ? ni * a / (2 * kPi) : nj * h / (2 * kPi);
  for (int k = 0; k < ni * nj; ++k) {
    const double u = flat(0, k), v = flat(1, k);
    if (alongCircumference) {
      const double phi = u / radius;
      x.col(k) = Vec3(radius * std::cos(phi), radius * std::sin(phi), v);
    } else {
      const double phi = v / radius;
      x.col(k) = Vec3(u, radius * std::cos(phi), radius * std::sin(phi));
    }
  }
  // Triangles between rows j and j+1 (see the offsets), oriented outward.
  std::vector<Triangle> tri;
  auto addTri = [&](int p, int q, int r) {
    if (p < 0 || q < 0 || r < 0) return;
    const Vec3 c = (x.col(p) + x.col(q) + x.col(r)) / 3.0;
    const Vec3 radial = alongCircumference ? Vec3(c.x(), c.y(), 0) : Vec3(0, c.y(), c.z());
    const Vec3 nrm = (x.col(q) - x.col(p)).cross(x.col(r) - x.col(p));
    if (nrm.dot(radial) > 0) tri.push_back({p, q, r});
    else tri.push_back({p, r, q});
  };
  for (int j = 0; j < (periodicJ ? nj : nj - 1); ++j)
    for (int i = 0; i < (periodicI ? ni : ni - 1); ++i) {
      if (j % 2 == 0) {
        addTri(id(i, j), id(i + 1, j), id(i, j + 1));
        addTri(id(i, j + 1), id(i + 1, j), id(i + 1, j + 1));
      } else {
        addTri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        addTri(id(i, j + 1), id(i, j), id(i + 1, j + 1));
      }
    }
  // Hinges: directed edge p->q of a triangle (p, q, r) and q->p of another.
  std::map<std::pair<int, int>, std::pair<int, int>> owner;  // (p,q) -> (triangle, r)
  for (int t = 0; t < static_cast<int>(tri.size()); ++t)
    for (int k = 0; k < 3; ++k) owner[{tri[t][k], tri[t][(k + 1) % 3]}] = {t, tri[t][(k + 2) % 3]};
  std::vector<BendingHinge> hinges[3];
  for (const auto& e : owner) {
    const int p = e.first.first, q = e.first.second;
    if (p > q) continue;
    const auto other = owner.find({q, p});
    if (other == owner.end()) continue;  // boundary edge
    // t1 = (v0, v1, v2) = (r, p, q), t2 = (v3, v2, v1) = (s, q, p)
    const BendingHinge hinge{e.second.second, p, q, other->second.second, e.second.first,
                             other->second.first};
    // family by the flat edge direction: along the rows, or +-60 degrees
    Vec3 d = flat.col(q) - flat.col(p);
    if (periodicI && std::abs(d.x()) > 1.5 * a) d.x() -= std::copysign(ni * a, d.x());
    if (periodicJ && std::abs(d.y()) > 1.5 * h) d.y() -= std::copysign(nj * h, d.y());
    const int family = std::abs(d.y()) < 1e-9 ? 0 : (d.x() * d.y() > 0 ? 1 : 2);
    hinges[family].push_back(hinge);
  }
  TriangleGeometry geo(static_cast<int>(tri.size()));
  computeTriangleGeometry(tri, x, geo);
  double perVertex = 0.0;
  for (const auto& family : hinges) {
    EXPECT_GT(family.size(), 0u);
    Points f = Points::Zero(3, x.cols());
    perVertex += bendingForces({kb, 0.0}, family, x, geo, f) / family.size();
  }
  return perVertex;  // one edge of each family per vertex
}

double measuredCylinderRigidity(bool alongCircumference, int n, double kb) {
  const double a = 1.0;
  double radius = 0.0;
  const double e = cylinderEnergyPerVertex(alongCircumference, n, 12, a, kb, radius);
  const double areaPerVertex = 0.5 * kSqrt3 * a * a;
  return 2.0 * radius * radius * e / areaPerVertex;
}

TEST(MembraneBendingRigidity, CylinderRigidityIsSqrt3KbOverTwo) {
  const double kb = 1.3;
  for (bool along : {true, false}) {
    double previousError = 1.0;
    for (int n : {20, 40, 80}) {
      const double kappa = measuredCylinderRigidity(along, n, kb);
      const double ratio = kappa / bendingRigidityFromKb(kb);
      // Converges as (a/R)^2: R = 3.2, 6.4, 12.7 edges (along) or 5.5,
      // 11.0, 22.1 edges (across).
      const double error = std::abs(ratio - 1.0);
      EXPECT_LT(error, 0.02) << (along ? "edges around" : "edges along the axis") << ", n = " << n;
      EXPECT_LT(error, previousError) << "no convergence at n = " << n;
      previousError = error;
    }
    EXPECT_LT(previousError, 1e-3);
    // The alternatives are far off.
    const double kappa = measuredCylinderRigidity(along, 80, kb);
    EXPECT_GT(std::abs(kappa / (kSqrt3 * kb / 4.0) - 1.0), 0.9);
    EXPECT_GT(std::abs(kappa / (kb / kSqrt3) - 1.0), 0.45);
  }
}

TEST(MembraneBendingRigidity, FedosovKbGivesTheLatticeTheRigidityKc) {
  // kb = 2 kc / sqrt3 (Fedosov 2010) and kappa = sqrt3 kb / 2 are inverse:
  // the default mapping gives the lattice the continuum rigidity kc.
  for (double kc : {0.37, 1.0, 2.5e3}) {
    EXPECT_NEAR(bendingRigidityFromKb(bendingKbFromKc(kc)) / kc, 1.0, 1e-15);
    EXPECT_NEAR(gaussianRigidityFromKb(bendingKbFromKc(kc)) / kc, -4.0 / 3.0, 1e-15);
  }
}

TEST(MembraneBendingRigidity, SphereEnergyIsFourPiKbOverSqrt3) {
  // 4 pi (2 kappa + kappa_G) = 4 pi kb / sqrt3 with kappa_G = -(4/3) kappa:
  // the shell meshes (12 five-fold vertices, edge lengths not uniform).
  const double kb = 2.0;
  for (int nv : {500, 2000}) {
    const TriMesh mesh = makeSphere(nv, 10.0);
    const MeshTopology topo = buildTopology(mesh);
    const std::vector<BendingHinge> hinges = makeBendingHinges(mesh.tri, topo);
    TriangleGeometry geo(static_cast<int>(mesh.tri.size()));
    computeTriangleGeometry(mesh.tri, mesh.x, geo);
    Points f = Points::Zero(3, mesh.x.cols());
    const double e = bendingForces({kb, 0.0}, hinges, mesh.x, geo, f);
    EXPECT_NEAR(e / (4.0 * kPi * kb / kSqrt3), 1.0, 0.05) << "Nv = " << nv;
  }
}

}  // namespace
