// Evaluation back ends: one interface, several engines (serial, OpenMP threads, MPI ranks:
// docs/CLUSTER.md) that run trial::EvalTasks through a trial::TrialRunner (trial/runner.hpp).
// An evaluation is a pure function of (trial runner, task), so results are bitwise identical for
// any thread or process count.
#pragma once

#include <memory>
#include <span>

#include "lrwalk/trial/runner.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::parallel {

// The task and runner interface belong to the trials (trial/runner.hpp); a back end only
// schedules them and never names a walker.
using trial::EvalTask;
using trial::TerrainKind;
using trial::TrialRunner;

/// Runs a batch of tasks; outcomes[i] belongs to tasks[i].
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual void evaluate(std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> outcomes) = 0;
  /// Trials run so far.
  long long trials() const { return trials_; }

 protected:
  long long trials_ = 0;
};

/// OpenMP threads (threads <= 0: OMP_NUM_THREADS or all cores), dynamic schedule.
std::unique_ptr<Evaluator> make_openmp_evaluator(std::shared_ptr<const TrialRunner> runner,
                                                 int threads);
/// One thread, in order (the reference for determinism tests).
std::unique_ptr<Evaluator> make_serial_evaluator(std::shared_ptr<const TrialRunner> runner);

/// Runs tasks[i] into out[i] for all i on `threads` OpenMP threads (dynamic schedule, one task
/// at a time); the first exception thrown by a task is rethrown after the loop. The engine of
/// the OpenMP evaluator, also used by MPI workers on their share.
void run_tasks_openmp(const TrialRunner& runner, std::span<const EvalTask> tasks,
                      std::span<trial::TrialOutcome> out, int threads);

}  // namespace lrwalk::parallel
