// SPDX-License-Identifier: GPL-3.0-or-later
// The point-triangle closest point and the pair it makes, shared by the
// shell proximity search (shellProximity.cpp) and the shell pair list
// (shellPairList.cpp): the geometry of the forces across the gap between
// two shells.
//
// Description
//     closestOnTriangle: the point p of triangle (a, b, c) closest to q, by
//     Voronoi regions (Ericson 2005, Real-Time Collision Detection, sec.
//     5.1.5), as barycentric weights w and the vector q - p.
//     makeShellPair: the signed distance s = +-|q - p| (the sign of
//     (q - p) . n_T, n_T the face normal) and the unit direction g = ds/dq
//     of that pair (shellProximity.h, ShellPair).
#ifndef DPDCORE_SHELLCLOSESTPOINT_H
#define DPDCORE_SHELLCLOSESTPOINT_H

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "shellProximity.h"

namespace dpd {
namespace shellGeometry {

inline double dot3(const double* u, const double* v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

// Closest point p to q on triangle (a, b, c), Ericson 2005, sec. 5.1.5, by
// Voronoi regions: its weights w (p = w0 a + w1 b + w2 c) and q - p, formed
// from q - a so that its round-off scales with the triangle, not with the
// distance from the origin. Returns true if p is inside the face.
inline bool closestOnTriangle(const double* q, const double* a, const double* b,
                              const double* c, double* qp, double* w) {
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  for (int d = 0; d < 3; ++d) {
    ab[d] = b[d] - a[d];
    ac[d] = c[d] - a[d];
    ap[d] = q[d] - a[d];
    bp[d] = q[d] - b[d];
    cp[d] = q[d] - c[d];
  }
  auto set = [&](double w0, double w1, double w2) {
    w[0] = w0, w[1] = w1, w[2] = w2;
    for (int d = 0; d < 3; ++d) qp[d] = ap[d] - w1 * ab[d] - w2 * ac[d];
    return false;
  };
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return set(1.0, 0.0, 0.0);  // corner a
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) {  // corner b
    std::copy(bp, bp + 3, qp);
    w[0] = 0.0, w[1] = 1.0, w[2] = 0.0;
    return false;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {  // edge ab
    const double v = d1 / (d1 - d3);
    return set(1.0 - v, v, 0.0);
  }
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) {  // corner c
    std::copy(cp, cp + 3, qp);
    w[0] = 0.0, w[1] = 0.0, w[2] = 1.0;
    return false;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {  // edge ac
    const double v = d2 / (d2 - d6);
    return set(1.0 - v, 0.0, v);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {  // edge bc
    const double v = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    set(0.0, 1.0 - v, v);
    for (int d = 0; d < 3; ++d) qp[d] = bp[d] - v * (c[d] - b[d]);
    return false;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return set(1.0, 0.0, 0.0);  // degenerate triangle
  const double v = vb / sum, u = vc / sum;      // the face
  set(1.0 - v - u, v, u);
  return true;
}

// The pair of the point q with its nearest point on triangle (a, b, c) of
// body `body` (vertices v), from closestOnTriangle's face, q - p and w.
inline ShellPair makeShellPair(int body, const int* v, const double* q, const double* a,
                               const double* b, const double* c, bool face, double d2,
                               const double* qp, const double* w) {
  ShellPair r;
  r.body = body;
  std::copy(v, v + 3, r.v);
  std::copy(w, w + 3, r.w);
  r.xp = Vec3(qp[0], qp[1], qp[2]);
  r.p = Vec3(q[0], q[1], q[2]) - r.xp;
  const Vec3 A(a[0], a[1], a[2]);
  const Vec3 nT = (Vec3(b[0], b[1], b[2]) - A).cross(Vec3(c[0], c[1], c[2]) - A);
  const double nn = nT.norm();
  r.normal = nn > 0.0 ? Vec3(nT / nn) : Vec3::Zero();
  r.d = std::sqrt(d2);
  const bool outside = r.xp.dot(nT) >= 0.0;
  r.s = outside ? r.d : -r.d;
  // g: +-(x - p)/d; on the face that is n_T on both sides (and at d = 0),
  // taken as it is, free of the round-off of x - p.
  if (face || r.d == 0.0) {
    r.hasDirection = nn > 0.0;  // on a degenerate triangle: no direction
    r.g = r.normal;
  } else {
    r.hasDirection = true;
    r.g = (outside ? 1.0 : -1.0) / r.d * r.xp;
  }
  return r;
}

}  // namespace shellGeometry
}  // namespace dpd

#endif  // DPDCORE_SHELLCLOSESTPOINT_H
