// Slabs along x of equal numbers of particles (slabPartition.h).
#include "slabPartition.h"

#include <algorithm>
#include <limits>

namespace dpd {

void SlabPartition::assign(const Points& x, int n, const WorkShare& share) {
  const int R = share.numRanks;
  keys_.resize(n);
  for (int i = 0; i < n; ++i) keys_[i] = {x(0, i), i};
  // The key that starts each rank's slab, cut after cut (past the last
  // particle: a key no finite position reaches)
  cut_.resize(R);
  for (int r = 1; r < R; ++r) {
    const int lo = share.blockBegin(n, r - 1), k = share.blockBegin(n, r);
    if (k >= n) {
      cut_[r] = {std::numeric_limits<double>::infinity(), n};
      continue;
    }
    std::nth_element(keys_.begin() + lo, keys_.begin() + k, keys_.end());
    cut_[r] = keys_[k];
  }
  owner_.resize(n);
  start_.assign(R + 1, 0);
  for (int i = 0; i < n; ++i) {
    const std::pair<double, int> key{x(0, i), i};
    int r = 0;
    while (r + 1 < R && !(key < cut_[r + 1])) ++r;
    owner_[i] = r;
    ++start_[r + 1];
  }
  for (int r = 0; r < R; ++r) start_[r + 1] += start_[r];
  members_.resize(n);
  next_.assign(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) members_[next_[owner_[i]]++] = i;
}

}  // namespace dpd
