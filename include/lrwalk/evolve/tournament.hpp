// A stage's tournament (end of Section 2.7.3): the distinct elites of its last generations on
// the same new terrains, the best mean fitness wins, the winner is measured on more new
// terrains; and `lrwalk tournament`, which re-runs it on terrains of another seed.
#pragma once

#include <cstdint>
#include <string>

#include "lrwalk/evolve/experiment_config.hpp"
#include "lrwalk/evolve/run_directory.hpp"
#include "lrwalk/parallel/evaluator.hpp"

namespace lrwalk::evolve {

/// Where a stage's tournament walks: its own preset at multiplier 1, or the evolution terrain as
/// the stage's last generation saw it.
Ground tournament_ground(const ExperimentConfig& cfg, int stage);

/// The tournament of stage `stage_index`: every distinct candidate of `elites` on the same
/// `tournament_terrains` new terrains of `seed`, the best mean wins (the first on a tie), the
/// winner on `final_terrains` more (0: none). Writes tournament_/final_/best_<stage><suffix>.
StageResult run_tournament(const Elites& elites, const ExperimentConfig& cfg, int stage_index,
                           std::uint64_t seed, int tournament_terrains, int final_terrains,
                           parallel::Evaluator& ev, const RunDirectory& dir,
                           const std::string& suffix);

/// Re-runs the tournament of a finished stage of a run directory on new terrains of `seed`: its
/// candidates (elites_<stage>.yaml) on tournament_terrains terrains, the best mean wins, the
/// winner on final_terrains more. Writes tournament_/final_/best_<stage>_rerun_seed<S> files.
StageResult rerun_tournament(const std::string& run_dir, const std::string& stage,
                             int tournament_terrains, int final_terrains, std::uint64_t seed,
                             parallel::Evaluator& evaluator);

}  // namespace lrwalk::evolve
