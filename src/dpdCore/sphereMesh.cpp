// Sphere meshes (sphereMesh.h): the Fibonacci points, their relaxation on
// the surface (FIRE minimisation of a short-range repulsion, Bitzek et al.
// 2006, then spring sweeps) and the assembly of steps 1-4. The connectivity
// (convex hull, Delaunay edge flips) is in sphereTriangulation.cpp.
#include "sphereMesh.h"

#include "meshCheck.h"
#include "sphereMeshDetail.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dpd {

namespace {

using detail::flipToDelaunay;

// Orthonormal tangent frame (t1, t2) of the unit sphere at u, t1 x t2 = u.
void tangentFrame(const Vec3& u, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(u.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = (a - a.dot(u) * u).normalized();
  t2 = u.cross(t1);
}

// The surface near X(u): its tangent vectors (dX/du) t1, (dX/du) t2.
struct Chart {
  Vec3 t1, t2;
  Eigen::Matrix<double, 3, 2> a;
  Chart(const SphereMap& s, const Vec3& u) {
    tangentFrame(u, t1, t2);
    const Eigen::Matrix3d j = s.jacobian(u);
    a.col(0) = j * t1;
    a.col(1) = j * t2;
  }
  Vec3 normal() const { return a.col(0).cross(a.col(1)).normalized(); }
  // Smallest singular value of dX/du on the tangent plane.
  double minStretch() const {
    const double g11 = a.col(0).squaredNorm(), g22 = a.col(1).squaredNorm();
    const double g12 = a.col(0).dot(a.col(1));
    const double h = 0.5 * (g11 + g22), q = std::sqrt(0.25 * (g11 - g22) * (g11 - g22) + g12 * g12);
    return std::sqrt(std::max(0.0, h - q));
  }
  // Parameter of the surface point nearest X(u) + dx: one Gauss-Newton step
  // in the tangent plane (2 x 2 normal equations), then onto the sphere.
  Vec3 move(const Vec3& u, const Vec3& dx) const {
    const double g11 = a.col(0).squaredNorm(), g22 = a.col(1).squaredNorm();
    const double g12 = a.col(0).dot(a.col(1)), det = g11 * g22 - g12 * g12;
    const double b1 = a.col(0).dot(dx), b2 = a.col(1).dot(dx);
    const double c1 = (g22 * b1 - g12 * b2) / det, c2 = (g11 * b2 - g12 * b1) / det;
    return (u + c1 * t1 + c2 * t2).normalized();
  }
};

// Repulsion between surface points, minimised with FIRE (standard
// parameters, unit masses). Lengths in units of the ideal edge l0. Pair force
// f(r) = r^-3 - rc^-3 for r < rc = 1.8 (from U = r^-2 / 2, the force shifted
// to vanish at the cut-off); its tangential part moves the points. Verlet pair list
// with a skin, rebuilt once a point has moved skin / 2. Candidate pairs are
// also close in u (within the 3-D list radius over the least stretch of the
// map), so that the two close sheets of a thin shape do not repel.
void relaxRepulsion(const SphereMap& s, Points& u, Points& x, double l0, int steps) {
  const int n = static_cast<int>(u.cols());
  const double rc = 1.8, skin = 0.4, rl = rc + skin, fcut = 1.0 / (rc * rc * rc);
  std::vector<Chart> chart;
  chart.reserve(n);
  double sigma = INFINITY;
  for (int i = 0; i < n; ++i) chart.emplace_back(s, u.col(i)), sigma = std::min(sigma, chart[i].minStretch());
  const double rlu = std::min(2.0, 1.2 * rl * l0 / sigma);  // candidate radius in u
  const int nc = std::max(1, static_cast<int>(2.0 / rlu));
  const double cell = 2.0 / nc * (1.0 + 1e-9);
  auto cellOf = [&](int i) {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::min(nc - 1, std::max(0, static_cast<int>((u(k, i) + 1.0) / cell)));
    return (c[0] * nc + c[1]) * nc + c[2];
  };
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> head, next(n);
  Points x0 = x;  // positions at the last list build
  auto buildPairs = [&]() {
    pairs.clear();
    head.assign(static_cast<std::size_t>(nc) * nc * nc, -1);
    for (int i = n - 1; i >= 0; --i) next[i] = head[cellOf(i)], head[cellOf(i)] = i;
    // Each cell with itself and its 13 "forward" neighbours: every pair once.
    for (int c0 = 0; c0 < nc * nc * nc; ++c0) {
      if (head[c0] < 0) continue;
      const int cx = c0 / (nc * nc), cy = (c0 / nc) % nc, cz = c0 % nc;
      for (int o = 13; o < 27; ++o) {
        const int ax = cx + o / 9 - 1, ay = cy + (o / 3) % 3 - 1, az = cz + o % 3 - 1;
        if (ax < 0 || ay < 0 || az < 0 || ax >= nc || ay >= nc || az >= nc) continue;
        const int c1 = (ax * nc + ay) * nc + az;
        for (int i = head[c0]; i >= 0; i = next[i])
          for (int j = (c1 == c0 ? next[i] : head[c1]); j >= 0; j = next[j])
            if ((u.col(i) - u.col(j)).squaredNorm() < rlu * rlu &&
                (x.col(i) - x.col(j)).squaredNorm() < rl * rl * l0 * l0)
              pairs.emplace_back(i, j);
      }
    }
    x0 = x;
  };
  Points f(3, n), nrm(3, n);
  for (int i = 0; i < n; ++i) nrm.col(i) = chart[i].normal();
  auto force = [&]() {
    f.setZero();
    const double inv = 1.0 / l0;
    const double* xp = x.data();
    double* fp = f.data();
    for (const auto& pr : pairs) {
      const int i = 3 * pr.first, j = 3 * pr.second;
      const double dx = (xp[i] - xp[j]) * inv, dy = (xp[i + 1] - xp[j + 1]) * inv,
                   dz = (xp[i + 2] - xp[j + 2]) * inv;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= rc * rc) continue;
      const double r = std::sqrt(r2), g = (1.0 / (r2 * r) - fcut) / r;
      fp[i] += g * dx, fp[i + 1] += g * dy, fp[i + 2] += g * dz;
      fp[j] -= g * dx, fp[j + 1] -= g * dy, fp[j + 2] -= g * dz;
    }
    for (int i = 0; i < n; ++i) f.col(i) -= f.col(i).dot(nrm.col(i)) * nrm.col(i);
  };

  const double dtMax = 0.4;
  double dt = 0.1, alpha = 0.1;
  int sincePowerLoss = 0;
  Points v = Points::Zero(3, n);
  buildPairs();
  force();
  for (int it = 0; it < steps; ++it) {
    const double power = (f.array() * v.array()).sum();
    if (power > 0.0) {
      const double fn = f.norm();
      if (fn > 0.0) v = (1.0 - alpha) * v + (alpha * v.norm() / fn) * f;
      if (++sincePowerLoss > 5) dt = std::min(1.1 * dt, dtMax), alpha *= 0.99;
    } else {
      v.setZero();
      dt *= 0.5, alpha = 0.1, sincePowerLoss = 0;
    }
    v += dt * f;
    double maxMove2 = 0.0;
    for (int i = 0; i < n; ++i) {
      u.col(i) = chart[i].move(u.col(i), dt * l0 * v.col(i));
      x.col(i) = s.map(u.col(i));
      chart[i] = Chart(s, u.col(i));
      nrm.col(i) = chart[i].normal();
      v.col(i) -= v.col(i).dot(nrm.col(i)) * nrm.col(i);
      maxMove2 = std::max(maxMove2, (x.col(i) - x0.col(i)).squaredNorm());
    }
    if (4.0 * maxMove2 > skin * skin * l0 * l0) buildPairs();
    force();
  }
}

class Scaling : public SphereMap {
 public:
  explicit Scaling(double r) : r_(r) {}
  Vec3 map(const Vec3& u) const override { return r_ * u; }
  Eigen::Matrix3d jacobian(const Vec3&) const override { return r_ * Eigen::Matrix3d::Identity(); }

 private:
  double r_;
};

}  // namespace

Points fibonacciSphere(int numVertices) {
  if (numVertices < 4)
    throw InputError("fibonacciSphere: numVertices = " + std::to_string(numVertices) +
                     ", expected at least 4");
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  Points x(3, numVertices);
  for (int i = 0; i < numVertices; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / numVertices;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    x.col(i) = Vec3(r * std::cos(phi), r * std::sin(phi), z);
  }
  return x;
}

std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh) {
  std::vector<std::vector<int>> nbr(mesh.numVertices());
  for (const Triangle& t : mesh.tri)
    for (int k = 0; k < 3; ++k) {
      nbr[t[k]].push_back(t[(k + 1) % 3]);
      nbr[t[k]].push_back(t[(k + 2) % 3]);
    }
  for (auto& v : nbr) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  return nbr;
}

TriMesh makeMappedSphere(int n, const SphereMap& s, int relaxSweeps, int repulsionSteps) {
  if (n < 12)
    throw InputError("makeMappedSphere: numVertices = " + std::to_string(n) +
                     ", expected at least 12");
  if (relaxSweeps < 0 || repulsionSteps < 0)
    throw InputError("makeMappedSphere: relaxSweeps = " + std::to_string(relaxSweeps) +
                     ", repulsionSteps = " + std::to_string(repulsionSteps) +
                     ", expected both >= 0");
  Points u = fibonacciSphere(n);
  TriMesh m;
  m.x.resize(3, n);
  for (int i = 0; i < n; ++i) m.x.col(i) = s.map(u.col(i));
  m.tri = convexHull(u);
  // Ideal edge: equilateral triangles of the mesh's mean area.
  const double l0 = std::sqrt(4.0 * surfaceArea(m) / (std::sqrt(3.0) * m.numTriangles()));
  relaxRepulsion(s, u, m.x, l0, repulsionSteps);
  m.tri = convexHull(u);
  flipToDelaunay(m);
  Points moved(3, n);
  for (int sweep = 0; sweep < relaxSweeps; ++sweep) {
    const auto nbr = vertexNeighbours(m);
    for (int i = 0; i < n; ++i) {
      Vec3 f = Vec3::Zero();
      for (int j : nbr[i]) {
        const Vec3 d = m.x.col(j) - m.x.col(i);
        const double l = d.norm();
        f += (l - l0) / l * d;
      }
      moved.col(i) = Chart(s, u.col(i)).move(u.col(i), f / static_cast<double>(nbr[i].size()));
    }
    u.swap(moved);
    for (int i = 0; i < n; ++i) m.x.col(i) = s.map(u.col(i));
    flipToDelaunay(m);
  }
  if (m.numTriangles() != 2 * n - 4)
    throw std::logic_error("makeMappedSphere: " + std::to_string(m.numTriangles()) +
                           " triangles, expected " + std::to_string(2 * n - 4));
  return m;
}

TriMesh makeSphere(int numVertices, double radius, int relaxSweeps, int repulsionSteps) {
  if (!(radius > 0.0))
    throw InputError("makeSphere: radius = " + std::to_string(radius) + ", expected > 0");
  return makeMappedSphere(numVertices, Scaling(radius), relaxSweeps, repulsionSteps);
}

}  // namespace dpd
