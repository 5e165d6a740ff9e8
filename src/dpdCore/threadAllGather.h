// The all-gather of a WorkShare (workShare.h) among the threads of one
// process: each thread steps its own copy of a model as one rank.
//
// Description
//     share(r) gives rank r's WorkShare. In its all-gather each rank copies
//     its block into one buffer, all wait, each copies the buffer out, all
//     wait again (so that no rank overwrites the buffer while another still
//     reads it). For the tests and the benchmarks of shared force work
//     without MPI; the ThreadAllGather must outlive the shares.
//
// SourceFiles
//     threadAllGather.cpp
#ifndef DPDCORE_THREADALLGATHER_H
#define DPDCORE_THREADALLGATHER_H

#include <condition_variable>
#include <mutex>
#include <vector>

#include "workShare.h"

namespace dpd {

class ThreadAllGather {
 public:
  explicit ThreadAllGather(int numRanks) : numRanks_(numRanks) {}
  ThreadAllGather(const ThreadAllGather&) = delete;
  ThreadAllGather& operator=(const ThreadAllGather&) = delete;

  WorkShare share(int rank);

 private:
  void gather(int rank, const double* send, const int* counts, double* recv);
  void barrier();

  int numRanks_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int waiting_ = 0;
  long round_ = 0;
  std::vector<double> buffer_;
};

}  // namespace dpd

#endif
