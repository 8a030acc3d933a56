#include "lrwalk/parallel/work_queue.hpp"

#include <algorithm>

#include "lrwalk/parallel/mpi_evaluator.hpp"

namespace lrwalk::parallel::mpi {

WorkQueue::WorkQueue(long long n, int total_threads, int fixed_chunk)
    : n_(n), total_threads_(total_threads), fixed_(fixed_chunk),
      answered_(static_cast<std::size_t>(n), 0) {}

std::pair<long long, long long> WorkQueue::take(int threads) {
  std::lock_guard<std::mutex> lock(mutex_);
  const long long c = chunk_size(n_ - next_, threads, total_threads_, fixed_);
  const long long b = next_;
  next_ += c;
  return {b, c};
}

void WorkQueue::answer(long long begin, long long count) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (long long i = begin; i < begin + count; ++i) {
    if (answered_[static_cast<std::size_t>(i)] && double_answer_.empty())
      double_answer_ = "trial " + std::to_string(i) + " of the batch was answered twice";
    answered_[static_cast<std::size_t>(i)] = 1;
  }
  answered_count_ += count;
}

bool WorkQueue::all_handed_out() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_ >= n_;
}

bool WorkQueue::complete() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return double_answer_.empty() && answered_count_ == n_ &&
         std::find(answered_.begin(), answered_.end(), 0) == answered_.end();
}

std::string WorkQueue::answers_report() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return "a batch of " + std::to_string(n_) + " trials got " + std::to_string(answered_count_) +
         " answers" + (double_answer_.empty() ? "" : " (" + double_answer_ + ")");
}

}  // namespace lrwalk::parallel::mpi
