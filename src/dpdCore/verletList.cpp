// Verlet list: build from a cell list and the displacement check (see verletList.h).
#include "verletList.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dpd {

void VerletList::build(const Points& x, double rc, double skin, int numExcluded) {
  if (!(rc > 0.0) || !std::isfinite(rc) || !(skin >= 0.0) || !std::isfinite(skin)) {
    std::ostringstream msg;
    msg << "VerletList: cutoff rc = " << rc << " must be positive and skin = " << skin
        << " non-negative, both finite";
    throw InputError(msg.str());
  }
  const int N = static_cast<int>(x.cols());
  cells_.build(x, rc + skin, CellBox::open());
  scratch_.clear();
  const long long shift = 32;
  cells_.forEachPair([&](int i, int j, const Vec3&, double) {
    if (i < numExcluded && j < numExcluded) return;
    const int lo = i < j ? i : j, hi = i < j ? j : i;
    scratch_.push_back((static_cast<long long>(lo) << shift) | hi);
  });
  // (lo, hi) packed into one key: one sort gives the canonical order.
  std::sort(scratch_.begin(), scratch_.end());
  rowStart_.assign(N + 1, 0);
  neighbours_.resize(scratch_.size());
  for (std::size_t k = 0; k < scratch_.size(); ++k) {
    const long long key = scratch_[k];
    ++rowStart_[static_cast<int>(key >> shift) + 1];
    neighbours_[k] = static_cast<int>(key & 0xffffffffLL);
  }
  maxRow_ = 0;
  for (int i = 0; i < N; ++i) {
    maxRow_ = std::max(maxRow_, rowStart_[i + 1]);
    rowStart_[i + 1] += rowStart_[i];
  }
  rc_ = rc;
  skin_ = skin;
  numPoints_ = N;
  xRef_ = x;
  built_ = true;
  ++numBuilds_;
}

bool VerletList::needsRebuild(const Points& x) const {
  if (!built_ || x.cols() != numPoints_) return true;
  const double lim2 = 0.25 * skin_ * skin_;
  const double* p = x.data();
  const double* q = xRef_.data();
  const int n = 3 * numPoints_;
  bool moved = false;
  for (int k = 0; k < n; k += 3) {
    const double dx = p[k] - q[k], dy = p[k + 1] - q[k + 1], dz = p[k + 2] - q[k + 2];
    moved |= !(dx * dx + dy * dy + dz * dz <= lim2);  // also true for NaN
  }
  return moved;
}

}  // namespace dpd
