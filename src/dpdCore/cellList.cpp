// Cell list: geometry, stencil segments and counting sort (see cellList.h).
#include "cellList.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dpd {

namespace {

// Cell coordinate of a (wrapped) coordinate, clamped into [0, n-1] so that
// points exactly on the upper face, or rounded onto it, stay inside.
inline int cellCoord(double x, double lo, double invH, int n) {
  const int c = static_cast<int>((x - lo) * invH);
  return c < 0 ? 0 : (c >= n ? n - 1 : c);
}

}  // namespace

void CellList::setGeometry(const Points& x, double rc, const CellBox& box) {
  if (!(rc > 0.0) || !std::isfinite(rc)) {
    std::ostringstream msg;
    msg << "CellList: cutoff rc = " << rc << " must be positive and finite";
    throw InputError(msg.str());
  }
  if (!x.allFinite())
    throw InstabilityError("CellList: a particle coordinate is not finite (NaN or inf)");
  const int N = static_cast<int>(x.cols());
  Vec3 lo, len;
  for (int d = 0; d < 3; ++d) {
    if (box.periodic[d]) {
      lo[d] = box.lo[d];
      len[d] = box.length[d];
      if (!(len[d] >= 3.0 * rc) || !std::isfinite(len[d])) {
        std::ostringstream msg;
        msg << "CellList: periodic box length[" << d << "] = " << len[d]
            << " must be at least 3 rc = " << 3.0 * rc
            << " (the half stencil needs 3 cells per periodic direction)";
        throw InputError(msg.str());
      }
    } else if (N > 0) {
      const double mn = x.row(d).minCoeff(), mx = x.row(d).maxCoeff();
      lo[d] = mn;
      len[d] = mx - mn;
    } else {
      lo[d] = 0.0;
      len[d] = 0.0;
    }
  }

  // Cells of size h >= rc. In open directions a few stray points far away
  // could make the bounding box huge: grow h until there are at most
  // max(8 N, 64) cells, so memory stays O(N).
  double h = rc;
  std::array<long long, 3> n{};
  const long long maxCells = std::max<long long>(8LL * N, 64);
  for (;;) {
    for (int d = 0; d < 3; ++d) {
      const double cells = std::floor(len[d] / (box.periodic[d] ? rc : h));
      // (periodic: L >= 3 rc was checked; floor(3.9 / 1.3) is 2 in floating point)
      n[d] = std::max<long long>(box.periodic[d] ? 3 : 1,
                                 static_cast<long long>(std::min(cells, 1e9)));
    }
    if (n[0] * n[1] * n[2] <= maxCells) break;
    h *= 1.26;
    bool anyOpen = false;
    for (int d = 0; d < 3; ++d) anyOpen = anyOpen || !box.periodic[d];
    if (!anyOpen) break;  // periodic box: the user asked for it
  }

  rc_ = rc;
  box_ = box;
  lo_ = lo;
  len_ = len;
  for (int d = 0; d < 3; ++d) {
    n_[d] = static_cast<int>(n[d]);
    invH_[d] = len[d] > 0.0 ? n_[d] / len[d] : 0.0;
  }
}

void CellList::buildSegments() {
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  const int numCells = nx * ny * nz;
  segments_.clear();
  segStart_.assign(numCells + 1, 0);
  // Rows of the half stencil (dy, dz); the own row (0, 0) only goes forward.
  static const int rows[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int cz = 0; cz < nz; ++cz)
    for (int cy = 0; cy < ny; ++cy)
      for (int cx = 0; cx < nx; ++cx) {
        const int c = cx + nx * (cy + ny * cz);
        segStart_[c] = static_cast<int>(segments_.size());
        for (const auto& row : rows) {
          int y = cy + row[0], z = cz + row[1];
          double sy = 0.0, sz = 0.0;
          if (y < 0 || y >= ny) {
            if (!box_.periodic[1]) continue;
            sy = y < 0 ? -len_[1] : len_[1];
            y = y < 0 ? y + ny : y - ny;
          }
          if (z < 0 || z >= nz) {
            if (!box_.periodic[2]) continue;
            sz = z < 0 ? -len_[2] : len_[2];
            z = z < 0 ? z + nz : z - nz;
          }
          const int rowBase = nx * (y + ny * z);
          const bool own = (row[0] == 0 && row[1] == 0);
          const int xFirst = own ? cx : cx - 1;
          const int xLast = cx + 1;
          // The part inside [0, nx-1] is one contiguous segment; for the own
          // row it comes first and starts at the own cell.
          const int inFirst = std::max(xFirst, 0), inLast = std::min(xLast, nx - 1);
          if (inFirst <= inLast)
            segments_.push_back({rowBase + inFirst, rowBase + inLast + 1, 0.0, sy, sz});
          if (box_.periodic[0]) {
            if (xFirst < 0)
              segments_.push_back({rowBase + nx - 1, rowBase + nx, -len_[0], sy, sz});
            if (xLast >= nx) segments_.push_back({rowBase, rowBase + 1, len_[0], sy, sz});
          }
        }
      }
  segStart_[numCells] = static_cast<int>(segments_.size());
  segN_ = n_;
  segLen_ = len_;
  segPeriodic_ = box_.periodic;
  segmentsValid_ = true;
}

void CellList::build(const Points& x, double rc, const CellBox& box) {
  setGeometry(x, rc, box);
  // The segments depend on the cell counts and on the periodic lengths
  // (their image shifts) only, not on the bounding box of open directions.
  bool sameBox = segmentsValid_ && segN_ == n_ && segPeriodic_ == box.periodic;
  for (int d = 0; d < 3; ++d)
    if (box.periodic[d]) sameBox = sameBox && segLen_[d] == len_[d];
  if (!sameBox) buildSegments();

  const int N = static_cast<int>(x.cols());
  const int numCells = n_[0] * n_[1] * n_[2];
  numPoints_ = N;
  if (static_cast<int>(cellOf_.size()) < N) {
    cellOf_.resize(N);
    order_.resize(N);
    xs_.resize(N);
    ys_.resize(N);
    zs_.resize(N);
  }
  cellStart_.resize(numCells + 1);
  std::fill(cellStart_.begin(), cellStart_.begin() + numCells + 1, 0);

  // Wrapped coordinate in periodic directions (identity otherwise).
  const std::array<bool, 3> per = box.periodic;
  auto wrap = [&](double v, int d) {
    return per[d] ? v - len_[d] * std::floor((v - lo_[d]) / len_[d]) : v;
  };

  // Counting sort by cell.
  for (int i = 0; i < N; ++i) {
    const int cx = cellCoord(wrap(x(0, i), 0), lo_[0], invH_[0], n_[0]);
    const int cy = cellCoord(wrap(x(1, i), 1), lo_[1], invH_[1], n_[1]);
    const int cz = cellCoord(wrap(x(2, i), 2), lo_[2], invH_[2], n_[2]);
    const int c = cx + n_[0] * (cy + n_[1] * cz);
    cellOf_[i] = c;
    ++cellStart_[c + 1];
  }
  for (int c = 0; c < numCells; ++c) cellStart_[c + 1] += cellStart_[c];
  // Now cellStart_[c + 1] is the end of cell c. Place each point at the
  // running end of its cell, walking backwards so that each cell keeps
  // increasing original indices; afterwards cellStart_[c + 1] is the start
  // of cell c, and one shift down gives the starts.
  for (int i = N - 1; i >= 0; --i) order_[--cellStart_[cellOf_[i] + 1]] = i;
  for (int c = 0; c < numCells; ++c) cellStart_[c] = cellStart_[c + 1];
  cellStart_[numCells] = N;
  for (int a = 0; a < N; ++a) {
    const int i = order_[a];
    xs_[a] = wrap(x(0, i), 0);
    ys_[a] = wrap(x(1, i), 1);
    zs_[a] = wrap(x(2, i), 2);
  }

  // Longest candidate list of one particle (a cell's block), for the
  // scratch buffers. The pair buffers hold several particles' lists (a
  // batch is cut when the next list might not fit, forEachCellHits), with
  // room for the 8 entries that a filter may write past its last hit.
  int maxCand = 0, maxCount = 0;
  for (int c = 0; c < numCells; ++c) {
    int cand = 0;
    for (int s = segStart_[c]; s < segStart_[c + 1]; ++s)
      cand += cellStart_[segments_[s].cellEnd] - cellStart_[segments_[s].cellBegin];
    maxCand = std::max(maxCand, cand);
    maxCount = std::max(maxCount, cellStart_[c + 1] - cellStart_[c]);
  }
  if (static_cast<int>(hitB_.size()) < 2 * maxCand + pairBatchMin + 16) {
    const std::size_t cap = 3 * static_cast<std::size_t>(maxCand) + pairBatchMin + 16;
    for (auto* v : {&hitA_, &hitB_}) v->resize(cap);
    for (auto* v : {&hitX_, &hitY_, &hitZ_, &hitR2_}) v->resize(cap);
  }
  if (static_cast<int>(rowEnd_.size()) < maxCount) rowEnd_.resize(maxCount + maxCount / 2 + 4);
  if (static_cast<int>(blockB_.size()) < maxCand + 8) {
    const std::size_t cap = static_cast<std::size_t>(maxCand) + maxCand / 2 + 16;
    for (auto* v : {&blockX_, &blockY_, &blockZ_}) v->resize(cap);
    for (auto* v : {&blockB_, &hitM_}) v->resize(cap);
  }
}

}  // namespace dpd
