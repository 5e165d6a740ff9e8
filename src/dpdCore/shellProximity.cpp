// SPDX-License-Identifier: GPL-3.0-or-later
// Shell proximity: triangle binning and the nearest triangle of each other
// body for one vertex (see shellProximity.h).
#include "shellProximity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace dpd {

namespace {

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

// Cell coordinate of x, unclamped but kept within [-2, n + 1] (so that a
// far or huge coordinate neither overflows nor wraps).
inline int cellCoord(double x, double lo, double invH, int n) {
  const double c = invH > 0.0 ? std::floor((x - lo) * invH) : 0.0;
  return static_cast<int>(std::min(std::max(c, -2.0), n + 1.0));
}

}  // namespace

void ShellProximity::checkInputs(const std::vector<ContactSurface>& surfaces,
                                 const std::vector<Points*>& F, const char* who) {
  const int numBodies = static_cast<int>(surfaces.size());
  if (static_cast<int>(F.size()) != numBodies)
    throw InputError(std::string(who) + ": one force array per surface expected");
  for (int b = 0; b < numBodies; ++b) {
    if (!surfaces[b].x || !F[b] || F[b]->cols() != surfaces[b].x->cols()) {
      std::ostringstream msg;
      msg << who << ": body " << b << " needs positions and a force array of the same size";
      throw InputError(msg.str());
    }
    if (!surfaces[b].x->allFinite()) {
      std::ostringstream msg;
      msg << who << ": a vertex position of body " << b << " is not finite (NaN or inf)";
      throw InstabilityError(msg.str());
    }
  }
}

void ShellProximity::bin(const std::vector<ContactSurface>& surfaces, double searchRange,
                         const char* who) {
  range2_ = searchRange * searchRange;
  const int numBodies = static_cast<int>(surfaces.size());
  int total = 0;
  for (const ContactSurface& s : surfaces) total += s.tri ? static_cast<int>(s.tri->size()) : 0;
  numTriangles_ = total;
  if (static_cast<int>(unsorted_.size()) < total) {
    unsorted_.resize(total);
    sorted_.resize(total);
    cellOf_.resize(total);
  }
  // Corners, centroids, bounding box of the centroids, largest radius.
  double maxRadius = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int b = 0, k = 0; b < numBodies; ++b) {
    if (!surfaces[b].tri) continue;
    const Points& x = *surfaces[b].x;
    const int nv = static_cast<int>(x.cols());
    for (const Triangle& t : *surfaces[b].tri) {
      BinnedTriangle& bt = unsorted_[k];
      for (int j = 0; j < 3; ++j) {
        if (t[j] < 0 || t[j] >= nv) {
          std::ostringstream msg;
          msg << who << ": body " << b << " has a triangle with vertex " << t[j]
              << ", outside 0.." << nv - 1;
          throw InputError(msg.str());
        }
        bt.v[j] = t[j];
      }
      for (int d = 0; d < 3; ++d) {
        bt.a[d] = x(d, t[0]);
        bt.b[d] = x(d, t[1]);
        bt.c[d] = x(d, t[2]);
        bt.centre[d] = (bt.a[d] + bt.b[d] + bt.c[d]) / 3.0;
        lo[d] = std::min(lo[d], bt.centre[d]);
        hi[d] = std::max(hi[d], bt.centre[d]);
      }
      double rad2 = 0.0;
      for (const double* y : {bt.a, bt.b, bt.c}) {
        double e2 = 0.0;
        for (int d = 0; d < 3; ++d) e2 += (y[d] - bt.centre[d]) * (y[d] - bt.centre[d]);
        rad2 = std::max(rad2, e2);
      }
      const double rad = std::sqrt(rad2);
      maxRadius = std::max(maxRadius, rad);
      bt.reach2 = (searchRange + rad) * (searchRange + rad);
      bt.body = b;
      bt.index = k++;
    }
  }

  // Cells of size >= h; a huge bounding box grows h (at most
  // max(8 triangles, 64) cells, so memory stays O(N)).
  const Vec3 len = total > 0 ? Vec3(hi - lo) : Vec3::Zero();
  if (!len.allFinite())
    throw InstabilityError(std::string(who) + ": the shells span more than the range of a double");
  double h = searchRange + maxRadius;
  const double maxCells = std::max(8.0 * total, 64.0);
  std::array<double, 3> n{};
  for (;;) {
    for (int d = 0; d < 3; ++d) n[d] = std::max(1.0, std::min(std::floor(len[d] / h), 1e9));
    if (n[0] * n[1] * n[2] <= maxCells) break;
    h *= 1.26;
  }
  for (int d = 0; d < 3; ++d) {
    n_[d] = static_cast<int>(n[d]);
    invH_[d] = len[d] > 0.0 ? n_[d] / len[d] : 0.0;  // cell width len/n >= h
  }
  lo_ = total > 0 ? lo : Vec3::Zero();

  // Counting sort by cell (c = cx + nx (cy + ny cz)), stable in k.
  const int numCells = n_[0] * n_[1] * n_[2];
  if (static_cast<int>(cellStart_.size()) < numCells + 1) cellStart_.resize(numCells + 1);
  std::fill(cellStart_.begin(), cellStart_.begin() + numCells + 1, 0);
  for (int k = 0; k < total; ++k) {
    const double* c = unsorted_[k].centre;
    int cc[3];
    for (int d = 0; d < 3; ++d)
      cc[d] = std::min(std::max(cellCoord(c[d], lo_[d], invH_[d], n_[d]), 0), n_[d] - 1);
    cellOf_[k] = cc[0] + n_[0] * (cc[1] + n_[1] * cc[2]);
    ++cellStart_[cellOf_[k] + 1];
  }
  for (int c = 0; c < numCells; ++c) cellStart_[c + 1] += cellStart_[c];
  for (int k = total - 1; k >= 0; --k) sorted_[--cellStart_[cellOf_[k] + 1]] = unsorted_[k];
  for (int c = 0; c < numCells; ++c) cellStart_[c] = cellStart_[c + 1];
  cellStart_[numCells] = total;
}

const std::vector<ShellPair>& ShellProximity::nearest(int a, const double* q) {
  pairs_.clear();
  if (numTriangles_ == 0) return pairs_;
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const int c = cellCoord(q[d], lo_[d], invH_[d], n_[d]);
    lo[d] = std::max(c - 1, 0);
    hi[d] = std::min(c + 1, n_[d] - 1);
    if (lo[d] > hi[d]) return pairs_;
  }
  // The nearest triangle of each other body within the search range
  // (ties: the lower index, whatever the cell order).
  const BinnedTriangle* tris = sorted_.data();
  const int* start = cellStart_.data();
  candidates_.clear();
  for (int cz = lo[2]; cz <= hi[2]; ++cz)
    for (int cy = lo[1]; cy <= hi[1]; ++cy) {
      const int row = n_[0] * (cy + n_[1] * cz);
      const int end = start[row + hi[0] + 1];
      for (int k = start[row + lo[0]]; k < end; ++k) {
        const BinnedTriangle& t = tris[k];
        if (t.body == a) continue;
        double dc2 = 0.0;
        for (int d = 0; d < 3; ++d) dc2 += (q[d] - t.centre[d]) * (q[d] - t.centre[d]);
        if (dc2 >= t.reach2) continue;
        double qp[3], w[3];
        const bool face = closestOnTriangle(q, t.a, t.b, t.c, qp, w);
        const double d2 = dot3(qp, qp);
        if (d2 >= range2_) continue;
        Candidate* e = nullptr;
        for (Candidate& m : candidates_)
          if (m.body == t.body) e = &m;
        if (!e) {
          candidates_.push_back(Candidate{t.body, t.index, k, face, d2, {}, {}});
          e = &candidates_.back();
        } else if (d2 > e->d2 || (d2 == e->d2 && t.index > e->index)) {
          continue;
        }
        e->index = t.index, e->slot = k, e->face = face, e->d2 = d2;
        std::copy(qp, qp + 3, e->qp);
        std::copy(w, w + 3, e->w);
      }
    }
  // Signed distance and direction of each.
  for (const Candidate& e : candidates_) {
    const BinnedTriangle& t = tris[e.slot];
    ShellPair r;
    r.body = t.body;
    std::copy(t.v, t.v + 3, r.v);
    std::copy(e.w, e.w + 3, r.w);
    r.xp = Vec3(e.qp[0], e.qp[1], e.qp[2]);
    r.p = Vec3(q[0], q[1], q[2]) - r.xp;
    const Vec3 A(t.a[0], t.a[1], t.a[2]);
    const Vec3 nT = (Vec3(t.b[0], t.b[1], t.b[2]) - A).cross(Vec3(t.c[0], t.c[1], t.c[2]) - A);
    const double nn = nT.norm();
    r.normal = nn > 0.0 ? Vec3(nT / nn) : Vec3::Zero();
    r.d = std::sqrt(e.d2);
    const bool outside = r.xp.dot(nT) >= 0.0;
    r.s = outside ? r.d : -r.d;
    // g: +-(x - p)/d; on the face that is n_T on both sides (and at d = 0),
    // taken as it is, free of the round-off of x - p.
    if (e.face || r.d == 0.0) {
      r.hasDirection = nn > 0.0;  // on a degenerate triangle: no direction
      r.g = r.normal;
    } else {
      r.hasDirection = true;
      r.g = (outside ? 1.0 : -1.0) / r.d * r.xp;
    }
    pairs_.push_back(r);
  }
  return pairs_;
}

}  // namespace dpd
