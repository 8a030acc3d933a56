#include "lrwalk/parallel/evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <memory>

namespace lrwalk::parallel {

namespace {

class OpenMpEvaluator final : public Evaluator {
 public:
  OpenMpEvaluator(std::shared_ptr<const TrialRunner> runner, int threads)
      : runner_(std::move(runner)), threads_(threads > 0 ? threads : omp_get_max_threads()) {}
  void evaluate(std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> out) override {
    run_tasks_openmp(*runner_, tasks, out, threads_);
    trials_ += static_cast<long long>(tasks.size());
  }

 private:
  std::shared_ptr<const TrialRunner> runner_;
  int threads_;
};

}  // namespace

void run_tasks_openmp(const TrialRunner& runner, std::span<const EvalTask> tasks,
                      std::span<trial::TrialOutcome> out, int threads) {
  // chunks of consecutive tasks, taken by the threads as they come free; each chunk is one
  // run_batch (its trials share SIMD lanes, a finished lane taking the chunk's next trial; about
  // four chunks per thread balance the load). Outcomes do not depend on the chunking: every
  // trial is a pure function of its task. A one-lane runner gets one task at a time.
  const auto n = static_cast<long long>(tasks.size());
  const auto lanes = static_cast<long long>(runner.lanes());
  const long long chunk =
      lanes <= 1 ? 1 : std::max(2 * lanes, (n + 4LL * threads - 1) / (4LL * threads));
  const long long n_chunks = (n + chunk - 1) / chunk;
  std::exception_ptr failure;
#pragma omp parallel num_threads(threads)
  {
    runner.prepare_thread();
#pragma omp for schedule(dynamic, 1)
    for (long long c = 0; c < n_chunks; ++c) {
      try {
        const auto first = static_cast<std::size_t>(c * chunk);
        const auto count = static_cast<std::size_t>(std::min(chunk, n - c * chunk));
        runner.run_batch(tasks.subspan(first, count), out.subspan(first, count));
      } catch (...) {
        // exceptions must not leave an OpenMP region; keep the first and rethrow after it
#pragma omp critical(lrwalk_run_tasks_failure)
        if (!failure) failure = std::current_exception();
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
}

std::unique_ptr<Evaluator> make_openmp_evaluator(std::shared_ptr<const TrialRunner> runner,
                                                 int threads) {
  return std::make_unique<OpenMpEvaluator>(std::move(runner), threads);
}

std::unique_ptr<Evaluator> make_serial_evaluator(std::shared_ptr<const TrialRunner> runner) {
  return std::make_unique<OpenMpEvaluator>(std::move(runner), 1);
}

}  // namespace lrwalk::parallel
