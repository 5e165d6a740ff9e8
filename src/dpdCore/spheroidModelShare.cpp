// The core's pair work shared among the ranks that hold the model
// (SpheroidModel::setWorkShare; owner-computes, workShare.h).
#include <sstream>

#include "spheroidModel.h"

namespace dpd {

void SpheroidModel::setWorkShare(WorkShare share) {
  if (share.numRanks < 1 || share.rank < 0 || share.rank >= share.numRanks ||
      (share.shared() && !share.allGather)) {
    std::ostringstream msg;
    msg << "spheroid: a work share needs 0 <= rank < numRanks and, for more than one rank, an "
        << "all-gather (rank " << share.rank << " of " << share.numRanks << ")";
    throw InputError(msg.str());
  }
  share_ = std::move(share);
  rowsShared_ = false;
  rowEnergy_.assign(nv_ + nc_, 0.0);
}

// This rank's rows: the listed pairs with an end in its slab, in list
// order. Every pair force on a particle of the slab is among them, met in
// the same order as in the whole list, so each of its sums is the serial one.
void SpheroidModel::shareRows(const Points& x) {
  const int n = nv_ + nc_, me = share_.rank;
  slabs_.assign(x, n, share_);
  const int* rowStart = pairs_.rowStarts();
  const int* nb = pairs_.neighbours();
  shareRowStart_.resize(n + 1);
  shareNeighbours_.resize(pairs_.numPairs());
  int m = 0;
  shareRowStart_[0] = 0;
  for (int i = 0; i < n; ++i) {
    const bool mine = slabs_.owner(i) == me;
    for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) {
      const int j = nb[k];
      shareNeighbours_[m] = j;
      m += mine || slabs_.owner(j) == me;
    }
    shareRowStart_[i + 1] = m;
  }
  // The all-gather's counts: f, the row's energy, the nearest vertex
  shareCounts_.resize(share_.numRanks);
  for (int r = 0; r < share_.numRanks; ++r) shareCounts_[r] = 5 * slabs_.numMembers(r);
  rowsShared_ = true;
}

// Each rank's slab of f, its rows' energies and its core particles' nearest
// vertices, to every rank; the energy summed over the rows in list order,
// as the serial loop does.
void SpheroidModel::gatherPairForces(Points& f) {
  constexpr int w = 5;  // per particle, as shareRows counts them
  const int R = share_.numRanks, n = nv_ + nc_;
  const int* mine = slabs_.members(share_.rank);
  const int numMine = slabs_.numMembers(share_.rank);
  shareSend_.resize(static_cast<std::size_t>(w) * numMine);
  for (int q = 0; q < numMine; ++q) {
    const int i = mine[q];
    double* s = shareSend_.data() + w * q;
    s[0] = f(0, i), s[1] = f(1, i), s[2] = f(2, i), s[3] = rowEnergy_[i];
    s[4] = i >= nv_ ? nearestVertex_[i - nv_] : -1;
  }
  shareRecv_.resize(static_cast<std::size_t>(w) * n);
  share_.allGather(shareSend_.data(), shareCounts_.data(), shareRecv_.data());
  const double* s = shareRecv_.data();
  for (int r = 0; r < R; ++r) {
    const int* members = slabs_.members(r);
    for (int q = 0, num = slabs_.numMembers(r); q < num; ++q, s += w) {
      const int i = members[q];
      f(0, i) = s[0], f(1, i) = s[1], f(2, i) = s[2], rowEnergy_[i] = s[3];
      if (i >= nv_) nearestVertex_[i - nv_] = static_cast<int>(s[4]);
    }
  }
  double energy = 0.0;  // an empty row's zero leaves the sum as it is
  for (int i = 0; i < n; ++i) energy += rowEnergy_[i];
  energies_.corePairs = energy;
}

}  // namespace dpd
