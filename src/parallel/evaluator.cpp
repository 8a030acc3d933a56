#include "lrwalk/parallel/evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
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
  // one queue of tasks shared by the threads: each takes the next pending task as it (for the
  // 2D runner: one of its SIMD lanes) comes free (TrialRunner::run_shared), so only the end of
  // the batch leaves lanes idle. Outcomes do not depend on who ran what: every trial is a pure
  // function of its task, stored by index.
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
#pragma omp parallel num_threads(threads)
  {
    try {
      runner.prepare_thread();
      runner.run_shared(tasks, out, next);
    } catch (...) {
      // exceptions must not leave an OpenMP region; keep the first, stop the others' taking
      // and rethrow after it
      next = tasks.size();
#pragma omp critical(lrwalk_run_tasks_failure)
      if (!failure) failure = std::current_exception();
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
