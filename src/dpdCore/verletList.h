// Neighbour (Verlet) list with a skin, for pair forces in open space.
//
// Description
//     build(x, rc, skin, numExcluded) stores every pair i < j closer than
//     rc + skin at the positions x (found with a cell list, cellList.h), as
//     a half list in compressed rows: row i holds its partners j > i in
//     ascending order. Pairs with both i and j < numExcluded are left out
//     (the spheroid's shell vertices interact through the membrane only).
//
//     needsRebuild(x) is true once some particle has moved more than skin/2
//     from where it was at the last build: until then a pair missing from
//     the list is still farther apart than rc (each of the two moved at most
//     skin/2), so the list holds every pair within rc (Verlet 1967; Allen &
//     Tildesley, "Computer simulation of liquids", sec. 5.3). A NaN position
//     also asks for a rebuild (whose cell list then throws InstabilityError).
//
//     Canonical order: the rows ascend in i and each row ascends in j, so
//     the pairs within rc are visited in the same order whatever the skin or
//     the time of the last build. A kernel that skips the listed pairs with
//     r >= rc therefore does the same floating-point operations as with a
//     list rebuilt every step: its result is a function of the positions
//     alone, bitwise (restarts continue identically).
//
//     Positions are not wrapped: open (non-periodic) space only.
//     No allocation after the first builds (buffers grow, never shrink).
//
// Usage
//     VerletList list;
//     if (list.needsRebuild(x)) list.build(x, rc, skin, numExcluded);
//     for (int i = 0; i < list.size(); ++i)
//       for (int k = list.rowBegin(i); k < list.rowEnd(i); ++k) { int j = list.neighbour(k); ... }
//
// SourceFiles
//     verletList.cpp
#ifndef DPDCORE_VERLETLIST_H
#define DPDCORE_VERLETLIST_H

#include <vector>

#include "cellList.h"
#include "types.h"

namespace dpd {

class VerletList {
 public:
  // Throws InputError if rc <= 0 or skin < 0 (or not finite), and what
  // CellList::build throws (InstabilityError for a non-finite position).
  void build(const Points& x, double rc, double skin, int numExcluded = 0);

  // True if never built, if the number of particles changed, or if a
  // particle moved more than skin/2 since the last build (or is NaN).
  bool needsRebuild(const Points& x) const;

  int size() const { return numPoints_; }
  int numPairs() const { return static_cast<int>(neighbours_.size()); }
  int numBuilds() const { return numBuilds_; }
  int maxRowLength() const { return maxRow_; }
  double listCutoff() const { return rc_ + skin_; }

  // Row i: entries [rowBegin(i), rowEnd(i)) of neighbours(), j > i ascending.
  int rowBegin(int i) const { return rowStart_[i]; }
  int rowEnd(int i) const { return rowStart_[i + 1]; }
  const int* rowStarts() const { return rowStart_.data(); }
  const int* neighbours() const { return neighbours_.data(); }
  int neighbour(int k) const { return neighbours_[k]; }

 private:
  double rc_ = 0.0, skin_ = 0.0;
  int numPoints_ = 0;
  int numBuilds_ = 0;
  int maxRow_ = 0;
  bool built_ = false;
  Points xRef_;                 // positions at the last build
  std::vector<int> rowStart_;   // N + 1
  std::vector<int> neighbours_;
  std::vector<long long> scratch_;  // (i << 32 | j) of the pairs found, reused
  CellList cells_;
};

}  // namespace dpd

#endif
