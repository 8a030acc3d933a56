// The work queue of an MPI batch (parallel/work_queue), without MPI: every task handed out once,
// in consecutive guided or fixed chunks, by any number of takers at once; the batch is complete
// when every task is answered exactly once, and a double or a missing answer is reported.
#include "lrwalk/parallel/work_queue.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "lrwalk/parallel/mpi_evaluator.hpp"

namespace lrwalk::parallel::mpi {
namespace {

TEST(WorkQueue, HandsOutEveryTaskOnceInConsecutiveChunks) {
  for (const int fixed : {0, 7}) {
    const long long n = 1000;
    WorkQueue q(n, 6, fixed);
    long long next = 0;
    int taker = 0;
    for (;;) {
      const int threads = 1 + taker++ % 3;  // takers of 1, 2 and 3 threads in turn
      const auto [b, c] = q.take(threads);
      if (c == 0) break;
      EXPECT_EQ(b, next) << "consecutive";
      EXPECT_EQ(c, chunk_size(n - next, threads, 6, fixed)) << "the chunk rule";
      EXPECT_FALSE(q.complete());
      q.answer(b, c);
      next += c;
    }
    EXPECT_EQ(next, n);
    EXPECT_TRUE(q.all_handed_out());
    EXPECT_TRUE(q.complete()) << q.answers_report();
    EXPECT_EQ(q.take(1).second, 0) << "nothing more";
  }
}

TEST(WorkQueue, TakersOnManyThreadsCoverTheBatchExactlyOnce) {
  const long long n = 20000;
  WorkQueue q(n, 8, 0);
  std::vector<std::vector<std::pair<long long, long long>>> taken(4);
  std::vector<std::thread> takers;
  for (int t = 0; t < 4; ++t)
    takers.emplace_back([&, t] {
      for (;;) {
        const auto chunk = q.take(2);
        if (chunk.second == 0) return;
        taken[static_cast<std::size_t>(t)].push_back(chunk);
        q.answer(chunk.first, chunk.second);
      }
    });
  for (auto& t : takers) t.join();
  std::vector<int> times(static_cast<std::size_t>(n), 0);
  for (const auto& chunks : taken)
    for (const auto& [b, c] : chunks)
      for (long long i = b; i < b + c; ++i) ++times[static_cast<std::size_t>(i)];
  for (long long i = 0; i < n; ++i) ASSERT_EQ(times[static_cast<std::size_t>(i)], 1) << "task " << i;
  EXPECT_TRUE(q.complete()) << q.answers_report();
}

TEST(WorkQueue, ADoubleOrAMissingAnswerLeavesTheBatchIncompleteAndSaysWhy) {
  WorkQueue twice(10, 1, 0);
  while (twice.take(1).second > 0) {
  }
  twice.answer(0, 10);
  twice.answer(5, 1);
  EXPECT_FALSE(twice.complete());
  EXPECT_NE(twice.answers_report().find("got 11 answers (trial 5 of the batch was answered twice)"),
            std::string::npos)
      << twice.answers_report();
  WorkQueue missing(10, 1, 0);
  while (missing.take(1).second > 0) {
  }
  missing.answer(0, 9);
  EXPECT_FALSE(missing.complete());
  EXPECT_EQ(missing.answers_report(), "a batch of 10 trials got 9 answers");
  // the right count made of a double and a gap is not complete either
  missing.answer(3, 1);
  EXPECT_FALSE(missing.complete());
}

}  // namespace
}  // namespace lrwalk::parallel::mpi
