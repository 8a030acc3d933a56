// What an evaluation back end (parallel/) schedules: a task (a genotype on the terrain of a
// stream key, with a torque budget) and the runner that turns it into an outcome. Each trial
// module implements the runner for its walker (trial/runner2d.hpp, trial3d/trial3d.hpp); an
// evaluation is a pure function of (runner, task): the terrain of a task is generated from its
// stream key by whoever runs it, so results are bitwise identical for any thread or process
// count.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

/// One trial to run: a genotype on the terrain of a stream key, with a torque budget.
struct EvalTask {
  const control::Genotype* genotype = nullptr;
  /// (run seed, generation or tournament round, individual or terrain index, kind): the terrain
  /// is generated from Rng(StreamPurpose::terrain, key).
  std::array<std::uint64_t, 4> terrain_key{};
  double torque_budget_Nms = 1000;
  /// Which of the runner's terrains (TrialRunner::terrain_names) the trial walks on.
  int terrain = 0;
  /// Multiplies the terrain's heights (a roughness curriculum, Section 3.5.2); 1 = as the preset.
  double roughness = 1.0;
  /// How many elements of terrain_key make the key: 4 (evolution), 2 for `lrwalk eval`'s
  /// {seed, trial} (trial/evaluate.hpp).
  int key_size = 4;
  /// The positive-work budget of this trial, J (2D; TrialConfig::work_budget_J, 0 = off); < 0:
  /// the runner's trial config's (an evolution stage without `work_budget` of its own).
  double work_budget_J = -1.0;
};

/// Kinds of terrain keys (the last element of EvalTask::terrain_key).
enum class TerrainKind : std::uint64_t { evolution = 0, tournament = 1, final = 2, eval = 3 };

/// The terrain stream of a task: Rng(StreamPurpose::terrain, first key_size key elements).
Rng task_terrain_rng(const EvalTask& task);

/// Runs one task: a pure function of the task and the runner's fixed configuration (the walker
/// model, the trial rules and a list of terrain generators). Thread-safe: run() is const and
/// keeps no state between calls. Every rank of an MPI run builds the same runner from the same
/// config.
class TrialRunner {
 public:
  virtual ~TrialRunner() = default;
  virtual TrialOutcome run(const EvalTask& task) const = 0;
  /// out[i] = run(tasks[i]) for every i, bit for bit; a runner may run them together (the 2D
  /// runner steps them on SIMD lanes unless its config says `simd: off`). Default: one by one.
  virtual void run_batch(std::span<const EvalTask> tasks, std::span<TrialOutcome> out) const {
    for (std::size_t i = 0; i < tasks.size(); ++i) out[i] = run(tasks[i]);
  }
  /// out[i] = run(tasks[i]) for the tasks i this call takes from `next` (next++ until it reaches
  /// tasks.size()): several threads share one counter, each taking the next pending task as it
  /// comes free (the 2D runner: as one of its SIMD lanes comes free), so that only the end of
  /// the whole batch leaves lanes idle. Default: one by one.
  virtual void run_shared(std::span<const EvalTask> tasks, std::span<TrialOutcome> out,
                          std::atomic<std::size_t>& next) const {
    for (std::size_t i = next++; i < tasks.size(); i = next++) out[i] = run(tasks[i]);
  }
  /// The kernel run_batch uses, for --version and progress lines ("scalar" when none).
  virtual std::string kernel() const { return "scalar"; }
  /// How many trials run_batch runs at once (1: one at a time; the evaluators then hand out
  /// single tasks).
  virtual std::size_t lanes() const { return 1; }
  /// Called once on every thread before it runs tasks (e.g. ODE's per-thread data).
  virtual void prepare_thread() const {}
  /// The terrains EvalTask::terrain indexes, as preset names (for messages and checks).
  virtual std::vector<std::string> terrain_names() const = 0;
  /// The channel layout the genotypes must have (that of the runner's walker).
  virtual const control::ChannelLayout& layout() const = 0;
  /// The layout's model name ("2d" or "3d").
  std::string model() const { return layout().model; }
};

}  // namespace lrwalk::trial
