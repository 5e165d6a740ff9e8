// Shared kinematics of the membrane force kernels: plain 3-vector
// arithmetic, and the per-triangle geometry pass (normals, areas) that the
// bending (eq. 12), area (eq. 13) and volume (eq. 14) terms all read.
//
// Why not Eigen::Vector3d inside the hot loops: the code Eigen generates
// for 3-vectors (cross and dot products, scatter into 3 x N columns) was
// slower than this scalar code in the bending kernel (doc/notes.md,
// "Figures moved from code comments"). Positions and forces stay
// dpd::Points (3 x N, column-major); the kernels read and write their
// columns through the raw data pointer.
#ifndef DPDCORE_MEMBRANEGEOMETRY_H
#define DPDCORE_MEMBRANEGEOMETRY_H

#include <cmath>
#include <vector>

#include "types.h"

namespace dpd {
namespace kmath {

struct V3 {
  double x, y, z;
};

inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Column i of a 3 x N column-major array.
inline V3 load(const double* p, int i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
inline void store(double* p, int i, V3 v) {
  p[3 * i] = v.x;
  p[3 * i + 1] = v.y;
  p[3 * i + 2] = v.z;
}
inline void add(double* p, int i, V3 v) {
  p[3 * i] += v.x;
  p[3 * i + 1] += v.y;
  p[3 * i + 2] += v.z;
}
inline void sub(double* p, int i, V3 v) {
  p[3 * i] -= v.x;
  p[3 * i + 1] -= v.y;
  p[3 * i + 2] -= v.z;
}

}  // namespace kmath

// Per-triangle geometry at the current positions, for the outward triangle
// (a, b, c): normal N = (x_b - x_a) x (x_c - x_a) (|N| = 2 x area),
// area = |N| / 2, invNormLength = 1 / |N|.
struct TriangleGeometry {
  Points normal;                  // 3 x Nt
  Eigen::VectorXd area;           // Nt
  Eigen::VectorXd invNormLength;  // Nt
  double totalArea = 0.0;

  TriangleGeometry() = default;
  explicit TriangleGeometry(int nt) : normal(3, nt), area(nt), invNormLength(nt) {}
};

// Fills geo (sized for tri.size() triangles: no allocation here).
inline void computeTriangleGeometry(const std::vector<Triangle>& tri, const Points& x,
                                    TriangleGeometry& geo) {
  using namespace kmath;
  const double* xp = x.data();
  double* np = geo.normal.data();
  double* ap = geo.area.data();
  double* ip = geo.invNormLength.data();
  const int nt = static_cast<int>(tri.size());
  double total = 0.0;
  for (int k = 0; k < nt; ++k) {
    const Triangle& t = tri[k];
    const V3 xa = load(xp, t[0]);
    const V3 n = cross(load(xp, t[1]) - xa, load(xp, t[2]) - xa);
    store(np, k, n);
    const double len = std::sqrt(dot(n, n));
    ap[k] = 0.5 * len;
    ip[k] = 1.0 / len;
    total += len;
  }
  geo.totalArea = 0.5 * total;
}

}  // namespace dpd

#endif
