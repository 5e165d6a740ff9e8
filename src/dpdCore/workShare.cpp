// The all-gather of contiguous column blocks (workShare.h).
#include "workShare.h"

#include <algorithm>

namespace dpd {

void ColumnBlockGather::operator()(const WorkShare& share, Points& a, int n) {
  if (!share.shared()) return;
  counts_.resize(share.numRanks);
  for (int r = 0; r < share.numRanks; ++r)
    counts_[r] = 3 * (share.blockBegin(n, r + 1) - share.blockBegin(n, r));
  recv_.resize(3 * static_cast<std::size_t>(n));
  share.allGather(a.data() + 3 * share.blockBegin(n), counts_.data(), recv_.data());
  std::copy(recv_.begin(), recv_.end(), a.data());
}

}  // namespace dpd
