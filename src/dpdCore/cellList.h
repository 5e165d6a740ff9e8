// O(N) neighbour search with a cell list, rebuilt every step.
//
// Description
//     The box is cut into n_d >= 1 cells of size h_d >= rc per direction d.
//     Each build() sorts the particles by cell with a counting sort (cell
//     index c = cx + nx (cy + ny cz)) and keeps a sorted, wrapped copy of
//     the positions as three separate arrays (true structure of arrays).
//     Pairs are visited once (half stencil: the own cell with b > a and the
//     13 "forward" neighbour cells). Because cells of one x-row are
//     contiguous in the sorted order, the stencil is walked as at most ten
//     contiguous index ranges ("segments") per cell, each with one periodic
//     image shift. Per cell, the segments' positions are copied, shifted,
//     into one block, and each particle of the cell is filtered against it
//     in one pass (cellHits.h; AVX-512 where the CPU has it).
//
//     Boxes:
//     - periodic directions: the box [lo, lo + length); positions may lie
//       outside (they are wrapped into the box for the sorted copy only).
//       Needs length >= 3 rc so that the half stencil visits each pair once
//       and the minimum image is unique (throws InputError otherwise).
//     - open (non-periodic) directions: the box is the bounding box of the
//       points, recomputed at every build (the spheroid's core moves).
//
//     Displacements are x_ij = x_i - (x_j + image shift), r2 = |x_ij|^2;
//     only pairs with r2 < rc^2 are reported (r2 == 0 included).
//
//     No allocation after the first build unless N or the number of cells
//     grows: every buffer is a std::vector that is resized, never shrunk.
//
// Usage
//     CellList cl;
//     cl.build(x, rc, CellBox::periodicBox(L));    // or CellBox::open()
//     cl.forEachPair([&](int i, int j, const Vec3& xij, double r2) { ... });
//
// SourceFiles
//     cellList.cpp
#ifndef DPDCORE_CELLLIST_H
#define DPDCORE_CELLLIST_H

#include "cellHits.h"
#include "types.h"

#include <array>
#include <vector>

namespace dpd {

struct CellBox {
  Vec3 lo = Vec3::Zero();       // lower corner of the periodic box
  Vec3 length = Vec3::Zero();   // edge lengths in the periodic directions
  std::array<bool, 3> periodic{{false, false, false}};

  static CellBox open() { return CellBox(); }
  static CellBox periodicBox(const Vec3& length, const Vec3& lo = Vec3::Zero()) {
    CellBox b;
    b.lo = lo;
    b.length = length;
    b.periodic = {{true, true, true}};
    return b;
  }
};

class CellList {
 public:
  // Sorts the points x (3 x N) into cells of size >= rc. Throws InputError
  // if rc <= 0, or a periodic length < 3 rc, or a coordinate is not finite.
  void build(const Points& x, double rc, const CellBox& box);

  // fn(int i, int j, const Vec3& xij, double r2) for every pair with
  // r2 < rc^2, once per pair, i and j original (unsorted) indices.
  template <class Fn>
  void forEachPair(Fn&& fn) const;

  // Lower-level, for hot kernels working in sorted order: for each sorted
  // particle a with at least one neighbour b > a in the half stencil,
  //   fn(int a, int n, const int* b, const double* dx, const double* dy,
  //      const double* dz, const double* r2)
  // with the n neighbours (sorted indices) and their x_ab, r2 < rc^2.
  template <class Fn>
  void forEachNeighbourList(Fn&& fn) const;

  // The same lists, a cell at a time (for kernels that work on many pairs
  // at once; a cell too crowded for the buffers comes in several parts):
  // the rows of the cell's particles that have neighbours,
  //   fn(int numRows, const int* rowEnd, int numPairs, const int* a,
  //      const int* b, const double* dx, const double* dy, const double* dz,
  //      const double* r2)
  // pair k of row r in [rowEnd[r - 1], rowEnd[r]) (rowEnd[-1] = 0), its
  // particles a[k], b[k], x_ab and r2 < rc^2.
  template <class Fn>
  void forEachCellHits(Fn&& fn) const;

  int size() const { return numPoints_; }
  // Room of the hit buffers: at least the pairs of any one cell.
  std::size_t hitCapacity() const { return hitB_.size(); }
  double cutoff() const { return rc_; }
  const std::array<int, 3>& numCells() const { return n_; }
  // order()[a] = original index of the a-th particle in cell order.
  const std::vector<int>& order() const { return order_; }
  // Wrapped positions in cell order.
  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }
  const std::vector<double>& zs() const { return zs_; }

 private:
  // A contiguous range of cells (in sorted order: particles
  // [cellStart_[cellBegin], cellStart_[cellEnd])) seen with one image shift.
  // The first segment of each cell starts at the cell itself: there only
  // b > a is visited.
  struct Segment {
    int cellBegin, cellEnd;
    double sx, sy, sz;
  };

  void setGeometry(const Points& x, double rc, const CellBox& box);
  void buildSegments();

  double rc_ = 0.0;
  int numPoints_ = 0;
  CellBox box_;
  std::array<int, 3> n_{{0, 0, 0}};
  Vec3 lo_ = Vec3::Zero(), len_ = Vec3::Zero(), invH_ = Vec3::Zero();
  bool segmentsValid_ = false;
  std::array<int, 3> segN_{{0, 0, 0}};
  std::array<bool, 3> segPeriodic_{{false, false, false}};
  Vec3 segLen_ = Vec3::Zero();

  std::vector<int> cellOf_, cellStart_, order_, segStart_;
  std::vector<Segment> segments_;
  std::vector<double> xs_, ys_, zs_;
  static constexpr int pairBatchMin = 4096;  // pairs a batch can always hold
  // Scratch for one cell's candidate block and pairs (mutable: reused by
  // the const loops; a CellList is therefore not shared between threads).
  mutable std::vector<int> hitA_, hitB_, hitM_, rowEnd_;
  mutable std::vector<double> blockX_, blockY_, blockZ_;  // one cell's candidates
  mutable std::vector<int> blockB_;
  mutable std::vector<double> hitX_, hitY_, hitZ_, hitR2_;
};

// ---------------------------------------------------------------------------

template <class Fn>
void CellList::forEachCellHits(Fn&& fn) const {
  const double rc2 = rc_ * rc_;
  const int numCells = n_[0] * n_[1] * n_[2];
  const double* __restrict X = xs_.data();
  const double* __restrict Y = ys_.data();
  const double* __restrict Z = zs_.data();
  double* __restrict BX = blockX_.data();
  double* __restrict BY = blockY_.data();
  double* __restrict BZ = blockZ_.data();
  int* __restrict BB = blockB_.data();
  int* __restrict hm = hitM_.data();
  int* __restrict ha = hitA_.data();
  int* __restrict hb = hitB_.data();
  double* __restrict hx = hitX_.data();
  double* __restrict hy = hitY_.data();
  double* __restrict hz = hitZ_.data();
  double* __restrict hr = hitR2_.data();
  int* __restrict rowEnd = rowEnd_.data();
  const HitScan scan = hitScan();
  for (int c = 0; c < numCells; ++c) {
    const int aBegin = cellStart_[c], aEnd = cellStart_[c + 1];
    if (aBegin == aEnd) continue;
    // The cell's block: its segments' particles one after another, shifted
    // by their periodic images (copied as they are where there is none).
    // The first segment starts at the cell itself.
    int numCand = 0;
    for (int s = segStart_[c]; s < segStart_[c + 1]; ++s) {
      const Segment& seg = segments_[s];
      const int b0 = cellStart_[seg.cellBegin], len = cellStart_[seg.cellEnd] - b0;
      double* __restrict bx = BX + numCand;
      double* __restrict by = BY + numCand;
      double* __restrict bz = BZ + numCand;
      int* __restrict bb = BB + numCand;
      if (seg.sx == 0.0 && seg.sy == 0.0 && seg.sz == 0.0) {
        for (int k = 0; k < len; ++k) bx[k] = X[b0 + k], by[k] = Y[b0 + k], bz[k] = Z[b0 + k];
      } else {
        const double sx = seg.sx, sy = seg.sy, sz = seg.sz;
        for (int k = 0; k < len; ++k)
          bx[k] = X[b0 + k] + sx, by[k] = Y[b0 + k] + sy, bz[k] = Z[b0 + k] + sz;
      }
      for (int k = 0; k < len; ++k) bb[k] = b0 + k;
      numCand += len;
    }
    int total = 0, numRows = 0;
    const int room = static_cast<int>(hitB_.size()) - 8;
    for (int a = aBegin; a < aEnd; ++a) {
      // A crowded cell's pairs go in several batches (bounded memory).
      if (total + numCand > room && numRows > 0) {
        fn(numRows, rowEnd, total, ha, hb, hx, hy, hz, hr);
        total = numRows = 0;
      }
      const double xa = X[a], ya = Y[a], za = Z[a];
      // Own cell: only b > a, the block entries after a's own.
      const int n = scan(BX, BY, BZ, a - aBegin + 1, numCand, xa, ya, za, rc2, hm);
      if (n == 0) continue;
      // The hits, by the filter's operations.
      for (int k = 0; k < n; ++k) {
        const int m = hm[k];
        const double dx = xa - BX[m], dy = ya - BY[m], dz = za - BZ[m];
        ha[total + k] = a;
        hb[total + k] = BB[m];
        hx[total + k] = dx;
        hy[total + k] = dy;
        hz[total + k] = dz;
        hr[total + k] = dx * dx + dy * dy + dz * dz;
      }
      total += n;
      rowEnd[numRows++] = total;
    }
    if (numRows > 0) fn(numRows, rowEnd, total, ha, hb, hx, hy, hz, hr);
  }
}

template <class Fn>
void CellList::forEachNeighbourList(Fn&& fn) const {
  forEachCellHits([&](int numRows, const int* rowEnd, int, const int* a, const int* b,
                      const double* dx, const double* dy, const double* dz, const double* r2) {
    for (int r = 0, k = 0; r < numRows; k = rowEnd[r++])
      fn(a[k], rowEnd[r] - k, b + k, dx + k, dy + k, dz + k, r2 + k);
  });
}

template <class Fn>
void CellList::forEachPair(Fn&& fn) const {
  const int* ord = order_.data();
  forEachNeighbourList([&](int a, int n, const int* b, const double* dx, const double* dy,
                           const double* dz, const double* r2) {
    for (int k = 0; k < n; ++k) fn(ord[a], ord[b[k]], Vec3(dx[k], dy[k], dz[k]), r2[k]);
  });
}

}  // namespace dpd

#endif
