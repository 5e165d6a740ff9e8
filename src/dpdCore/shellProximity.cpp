// SPDX-License-Identifier: GPL-3.0-or-later
// Shell proximity: triangle binning and the nearest triangle of each other
// body for one vertex (see shellProximity.h).
#include "shellProximity.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shellClosestPoint.h"

namespace dpd {

namespace {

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

void ShellProximity::within(int a, const double* q, std::vector<int>& found) const {
  if (numTriangles_ == 0) return;
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const int c = cellCoord(q[d], lo_[d], invH_[d], n_[d]);
    lo[d] = std::max(c - 1, 0);
    hi[d] = std::min(c + 1, n_[d] - 1);
    if (lo[d] > hi[d]) return;
  }
  const BinnedTriangle* tris = sorted_.data();
  const int* start = cellStart_.data();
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
        shellGeometry::closestOnTriangle(q, t.a, t.b, t.c, qp, w);
        if (shellGeometry::dot3(qp, qp) < range2_) found.push_back(t.index);
      }
    }
}

}  // namespace dpd
