// A share of the force work of a particle model that every rank holds whole.
//
// Description
//     Each rank keeps the whole model (replicated state, counter-based
//     random numbers) and computes the forces of its own share of the
//     particles only; one all-gather then gives every rank every force.
//     Owner-computes: a rank sums the force on each of its particles over
//     the same terms, in the same order, as a serial run does, so the run
//     is bitwise the same on any number of ranks (no reduction of partial
//     sums, whose order would depend on the ranks).
//
//     allGather is set by the host (OpenFOAM's Pstream in spheroidFoam, a
//     thread barrier in the tests): every rank calls it together, rank r
//     passing counts[r] values; on return recv holds every rank's values in
//     rank order. The default WorkShare is one rank: nothing is shared.
//
//     Contiguous shares (blockBegin) serve per-particle terms such as the
//     wall contact; ColumnBlockGather gives every rank the columns of the
//     others' blocks.
//
// SourceFiles
//     workShare.cpp
#ifndef DPDCORE_WORKSHARE_H
#define DPDCORE_WORKSHARE_H

#include <functional>
#include <vector>

#include "types.h"

namespace dpd {

struct WorkShare {
  using AllGather = std::function<void(const double* send, const int* counts, double* recv)>;

  int rank = 0;
  int numRanks = 1;
  AllGather allGather;

  bool shared() const { return numRanks > 1; }
  // First index of rank r's block of n items (r = numRanks: n)
  int blockBegin(int n, int r) const {
    return static_cast<int>(static_cast<long long>(n) * r / numRanks);
  }
  int blockBegin(int n) const { return blockBegin(n, rank); }
  int blockEnd(int n) const { return blockBegin(n, rank + 1); }
};

// Every rank's columns [blockBegin(n, r), blockBegin(n, r + 1)) of a,
// copied into every rank's a (its first n columns): a collective call. The
// buffers are kept between calls.
class ColumnBlockGather {
 public:
  void operator()(const WorkShare& share, Points& a, int n);

 private:
  std::vector<int> counts_;
  std::vector<double> recv_;
};

}  // namespace dpd

#endif
