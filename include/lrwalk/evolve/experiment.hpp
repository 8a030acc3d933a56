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

/// Progress callbacks (the app prints them).
struct Progress {
  std::function<void(const GenerationRecord&, double evals_per_s, double eta_s)> generation;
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
