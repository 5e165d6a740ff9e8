// The all-gather among threads (threadAllGather.h).
#include "threadAllGather.h"

#include <algorithm>

namespace dpd {

WorkShare ThreadAllGather::share(int rank) {
  WorkShare s;
  s.rank = rank;
  s.numRanks = numRanks_;
  s.allGather = [this, rank](const double* send, const int* counts, double* recv) {
    gather(rank, send, counts, recv);
  };
  return s;
}

void ThreadAllGather::gather(int rank, const double* send, const int* counts, double* recv) {
  int offset = 0, total = 0;
  for (int r = 0; r < numRanks_; ++r) {
    if (r < rank) offset += counts[r];
    total += counts[r];
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (static_cast<int>(buffer_.size()) < total) buffer_.resize(total);
    std::copy(send, send + counts[rank], buffer_.begin() + offset);
  }
  barrier();
  std::copy(buffer_.begin(), buffer_.begin() + total, recv);
  barrier();
}

void ThreadAllGather::barrier() {
  std::unique_lock<std::mutex> lock(mutex_);
  const long round = round_;
  if (++waiting_ == numRanks_) {
    waiting_ = 0;
    ++round_;
    cv_.notify_all();
  } else {
    cv_.wait(lock, [&] { return round_ != round; });
  }
}

}  // namespace dpd
