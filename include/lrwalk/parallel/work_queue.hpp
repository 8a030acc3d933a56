// The work queue of a batch of an MPI evaluation (parallel/mpi_evaluator): tasks [0, n) handed
// out in consecutive chunks (parallel::mpi::chunk_size) to whoever asks (a worker rank, rank 0's
// own thread), each answer recorded, so that the batch ends when every task is answered exactly
// once. Thread-safe; no MPI in it, so its rules are tested without MPI (tests/mpi_test.cpp).
#pragma once

#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace lrwalk::parallel::mpi {

class WorkQueue {
 public:
  /// A batch of n tasks for evaluating ranks of total_threads threads in all; fixed > 0: chunks
  /// of that many tasks (--mpi-chunk), 0: guided chunks.
  WorkQueue(long long n, int total_threads, int fixed_chunk);

  /// The next chunk for a taker with `threads` threads: (begin, count); count 0 when every task
  /// has been handed out.
  std::pair<long long, long long> take(int threads);
  /// Records the answers of tasks [begin, begin + count).
  void answer(long long begin, long long count);

  bool all_handed_out() const;
  /// Every task answered exactly once.
  bool complete() const;
  /// Why the batch is not complete (answers counted, a task answered twice), for an error.
  std::string answers_report() const;

 private:
  mutable std::mutex mutex_;
  long long n_;
  int total_threads_;
  int fixed_;
  long long next_ = 0;
  long long answered_count_ = 0;
  std::vector<char> answered_;
  std::string double_answer_;
};

}  // namespace lrwalk::parallel::mpi
