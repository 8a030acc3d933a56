#include "lrwalk/parallel/evaluator.hpp"

#include <omp.h>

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
  const auto n = static_cast<long long>(tasks.size());
  std::exception_ptr failure;
#pragma omp parallel num_threads(threads)
  {
    runner.prepare_thread();
#pragma omp for schedule(dynamic, 1)
    for (long long i = 0; i < n; ++i) {
      try {
        out[i] = runner.run(tasks[i]);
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
