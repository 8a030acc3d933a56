// Evaluation back ends: one interface, several engines (serial, OpenMP threads; MPI ranks come
// with docs/CLUSTER.md). An evaluation is a pure function of (trial config, genotype, stream key):
// the terrain of a task is generated from its key by whoever runs it, so results are bitwise
// identical for any thread or process count.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::parallel {

/// One trial to run: a genotype on the terrain of a stream key, with a torque budget.
struct EvalTask {
  const control::Genotype* genotype = nullptr;
  /// (run seed, generation or tournament round, individual or terrain index, kind): the terrain
  /// is generated from Rng(StreamPurpose::terrain, key).
  std::array<std::uint64_t, 4> terrain_key{};
  double torque_budget_Nms = 1000;
};

/// Kinds of terrain keys (the last element of EvalTask::terrain_key).
enum class TerrainKind : std::uint64_t { evolution = 0, tournament = 1, final = 2, eval = 3 };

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
std::unique_ptr<Evaluator> make_openmp_evaluator(const trial::TrialConfig& config, int threads);
/// One thread, in order (the reference for determinism tests).
std::unique_ptr<Evaluator> make_serial_evaluator(const trial::TrialConfig& config);

}  // namespace lrwalk::parallel
