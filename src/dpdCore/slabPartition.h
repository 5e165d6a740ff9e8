// The particles of a replicated model shared among ranks in slabs along x,
// for owner-computes force work (workShare.h).
//
// Description
//     Rank r owns the particles whose position in the order of (x, index)
//     lies in [blockBegin(n, r), blockBegin(n, r + 1)): equal numbers, and
//     only the pairs near the R - 1 cuts have ends on two ranks. Found with
//     nth_element (O(n) per cut); every rank computes the same partition
//     from the same positions, so none is communicated. Which rank owns a
//     particle changes only the speed, never the forces (owner-computes).
//
// SourceFiles
//     slabPartition.cpp
#ifndef DPDCORE_SLABPARTITION_H
#define DPDCORE_SLABPARTITION_H

#include <utility>
#include <vector>

#include "types.h"
#include "workShare.h"

namespace dpd {

class SlabPartition {
 public:
  // The first n particles of x (finite positions) among share's ranks
  void assign(const Points& x, int n, const WorkShare& share);

  int owner(int i) const { return owner_[i]; }
  // The particles of rank r, ascending
  const int* members(int r) const { return members_.data() + start_[r]; }
  int numMembers(int r) const { return start_[r + 1] - start_[r]; }

 private:
  std::vector<int> owner_, members_, start_, next_;
  std::vector<std::pair<double, int>> keys_, cut_;
};

}  // namespace dpd

#endif
