// An evolution experiment: the run loop of the paper's staged pipeline LPD -> FIL -> prune ->
// post-prune (and RSIL runs on a reduced mask), with tournaments, checkpoint and resume. One
// config chains the stages (evolve/experiment_config.hpp; configs/paper2d/,
// configs/quickstart.yaml); the run directory's files are evolve/run_directory.hpp's, the
// checkpoint evolve/checkpoint.hpp's, the tournament evolve/tournament.hpp's.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "lrwalk/evolve/experiment_config.hpp"
#include "lrwalk/evolve/run_directory.hpp"
#include "lrwalk/evolve/tournament.hpp"
#include "lrwalk/parallel/evaluator.hpp"

namespace lrwalk::evolve {

/// The time left, at the pace of this session's generations of the current stage.
struct Eta {
  double stage_s = 0.0;  ///< the current stage's generations left
  double run_s = 0.0;    ///< and every later stage's (tournaments not counted)
  /// a later pruning stage is counted at its maximum length (its stop rule may end it sooner)
  bool run_is_bound = false;
};

/// Progress callbacks (the app prints them).
struct Progress {
  std::function<void(const GenerationRecord&, double evals_per_s, const Eta& eta)> generation;
  std::function<void(const std::string& message)> message;
};

/// Runs (or resumes) one run in run_dir: writes config.yaml (resolved), generations.csv,
/// pruning.csv, best_<stage>.yaml, tournament_<stage>.csv, final_<stage>.csv, summary.yaml and
/// checkpoint.yaml. A set stop flag ends the run cleanly after the next checkpoint (returns
/// false); true when the run is complete.
bool run_experiment(const ExperimentConfig& config, std::uint64_t run_seed,
                    const std::string& run_dir, parallel::Evaluator& evaluator, bool resume,
                    const Progress& progress, const std::atomic<bool>* stop = nullptr);

}  // namespace lrwalk::evolve
