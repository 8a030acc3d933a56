// The config of an evolution experiment: its stages (the paper's staged pipeline LPD -> FIL ->
// prune -> post-prune, Sections 2.7.3-2.7.5), their tournaments, and the walker it evolves;
// loading it validates every cross-field rule. docs/CONFIG.md lists every key.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lrwalk/evolve/population.hpp"
#include "lrwalk/evolve/strategy.hpp"
#include "lrwalk/trial/runner.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/trial3d/trial3d.hpp"

namespace lrwalk::evolve {

/// Where a stage's first population comes from.
enum class StageInit {
  pd,         ///< the paper's PD-initialised LPD population (Section 2.7.3)
  bootstrap,  ///< centred on the previous stage's tournament winner (Section 2.7.4)
  carry,      ///< the previous stage's last population goes on (pruning, post-pruning)
};
constexpr auto enum_names(StageInit) {
  return std::array{std::pair{StageInit::pd, "pd"}, std::pair{StageInit::bootstrap, "bootstrap"},
                    std::pair{StageInit::carry, "carry"}};
}

/// Pruning (Section 2.7.5), active when a stage has `prune` set.
struct PruneConfig {
  int every = 10;            ///< prune each member but the elite every n-th generation
  int recent = 10;           ///< median of the most recent elites ...
  int reference = 50;        ///< ... against the median elite of the last n generations before
  double stop_ratio = 0.9;   ///< stop when recent < stop_ratio * reference
  template <class V>
  void visit(V& v) {
    v("every", every, between(1, 1e6));
    v("recent", recent, between(1, 1e6));
    v("reference", reference, between(1, 1e6));
    v("stop_ratio", stop_ratio, between(0, 1));
  }
};

/// Picking a stage's winner (end of Section 2.7.3): the elites of the last `elites` generations
/// on `terrains` new terrains, best mean fitness wins; the winner is then measured on
/// `final_terrains` new terrains (0: skip).
struct TournamentConfig {
  int elites = 50;
  int terrains = 20;
  int final_terrains = 1000;
  /// Terrain preset of the tournament and the final test; empty: the stage's evolution terrain
  /// (at the roughness of its last generation). The 3D tournament of Section 3.5.2 uses
  /// tournament_3d.
  std::string terrain;
  template <class V>
  void visit(V& v) {
    v("elites", elites, between(1, 1e6));
    v("terrains", terrains, between(1, 1e7));
    v("final_terrains", final_terrains, between(0, 1e7));
    v("terrain", terrain);
  }
};

/// A roughness curriculum (Section 3.5.2): the terrain heights of generation g of a stage of G
/// generations are multiplied by from + (to - from) g / (G - 1).
struct RoughnessRamp {
  double from = 1.0;  ///< multiplier at the stage's first generation, >= 0
  double to = 1.0;    ///< multiplier at its last generation, >= 0
  template <class V>
  void visit(V& v) {
    v("from", from, between(0, 100));
    v("to", to, between(0, 100));
  }
};

/// Starting a stage over when its population has not learnt to walk (not the paper's, whose 50
/// LPD runs all walked; docs/REPRODUCTION.md E18): when the stage's best fitness is still below
/// min_fitness after `after` generations, the stage begins again from a new first population
/// drawn from streams of its own, at most `max` times. The run's generation count goes on; the
/// stage's generation, its elites and its roughness ramp start again.
struct RestartConfig {
  int after = 30;               ///< stage generations before the check
  double min_fitness_m = 10.0;  ///< the best of those generations must reach this, m
  int max = 3;                  ///< restarts at most
  template <class V>
  void visit(V& v) {
    v("after", after, between(1, 1e7));
    v("min_fitness", min_fitness_m, above(0, "m"));
    v("max", max, between(1, 1000));
  }
};

/// One stage of the pipeline.
struct StageConfig {
  std::string name = "lpd";
  std::string mask = "lpd";          ///< lpd | fil | a mask file (configs/masks/); for carry: kept
  StageInit init = StageInit::pd;
  double bootstrap_sigma = 0.05;     ///< N(0, sigma) on every weight of a bootstrapped population
  /// Genotype file a bootstrapped population is centred on instead of the previous stage's
  /// winner (e.g. an LPD winner of another run, for RSIL runs "biasing the LPD weights").
  std::string bootstrap_from;
  /// Learning rates of a bootstrapped population: absent, every member keeps the centre's
  /// (self-adapted) alpha; a value, every alpha_n starts at it (e.g. 1, "biased around unity").
  std::optional<double> bootstrap_learning_rate;
  int generations = 500;             ///< length (for pruning stages: the maximum)
  double torque_budget_Nms = 3000;   ///< C_tau of every evaluation (3000 LPD, 1000 others)
  /// Positive-work budget of every evaluation of the stage, J (2D only; not the paper's: a trial
  /// also ends once its actuators' positive work reaches it, docs/REPRODUCTION.md E8); absent:
  /// trial.work_budget (0 = off).
  std::optional<double> work_budget_J;
  StrategyConfig strategy;
  std::optional<PruneConfig> prune;
  TournamentConfig tournament;
  /// Terrain preset of this stage's evaluations; empty: the trial's terrain.
  std::string terrain;
  std::optional<RoughnessRamp> roughness;  ///< absent: every generation at multiplier 1
  std::optional<RestartConfig> restart;    ///< absent: no restarts (init pd or bootstrap only)
  /// Terrains each member walks per generation; its fitness is the mean distance (the paper: 1,
  /// "the terrain is randomly regenerated for each fitness evaluation"; docs/REPRODUCTION.md E19).
  int evaluation_terrains = 1;
  /// Whether the members of a generation share its terrains: true, every member's j-th trial is
  /// on the generation's j-th terrain (a reading of Section 2.7.3, where "each fitness
  /// evaluation" is the generation's step 3, so one new terrain per generation); false (lrwalk's
  /// reading), every trial on a terrain of its own (docs/REPRODUCTION.md E26).
  bool shared_terrain = false;
  /// The roughness multiplier of stage generation g (0-based).
  double roughness_at(int g) const {
    if (!roughness) return 1.0;
    if (generations <= 1) return roughness->to;
    return roughness->from + (roughness->to - roughness->from) * g / (generations - 1);
  }
  template <class V>
  void visit(V& v) {
    v("name", name);
    v("mask", mask);
    v("init", init);
    v("bootstrap_sigma", bootstrap_sigma, at_least(0));
    v("bootstrap_from", bootstrap_from);
    v("bootstrap_learning_rate", bootstrap_learning_rate, above(0));
    v("generations", generations, between(1, 1e7));
    v("torque_budget", torque_budget_Nms, above(0, "N m s"));
    v("work_budget", work_budget_J, at_least(0, "J"));
    v("strategy", strategy);
    v("prune", prune);
    v("tournament", tournament);
    v("terrain", terrain);
    v("roughness", roughness);
    v("restart", restart);
    v("evaluation_terrains", evaluation_terrains, between(1, 1000));
    v("shared_terrain", shared_terrain);
  }
};

/// A whole experiment.
struct ExperimentConfig {
  std::uint64_t seed = 1;          ///< run r uses seed + r (or the seeds list)
  int runs = 1;                    ///< independent runs, each in its own directory
  std::vector<std::uint64_t> seeds;  ///< explicit seeds (overrides seed and runs)
  int threads = 0;                 ///< 0: OMP_NUM_THREADS or all cores
  int checkpoint_every = 1;        ///< generations between checkpoints
  trial::TrialConfig trial;        ///< the 2D trial (its torque_budget is set per stage)
  /// The 3D trial: when present the experiment evolves the 3D Flame walker (docs/MODEL3D.md)
  /// and `trial` is not used.
  std::optional<trial3d::Trial3dConfig> trial3d;
  PdPopulationConfig pd_population;
  std::vector<StageConfig> stages;
  template <class V>
  void visit(V& v) {
    v("seed", seed);
    v("runs", runs, between(1, 1e6));
    v("seeds", seeds);
    v("threads", threads, between(0, 4096));
    v("checkpoint_every", checkpoint_every, between(1, 1e9));
    v("trial", trial);
    v("trial3d", trial3d);
    v("pd_population", pd_population);
    v("stages", stages);
  }
};

/// The channel layout of the experiment's walker (2D, or 3D with trial3d).
const control::ChannelLayout& experiment_layout(const ExperimentConfig& config);

/// The terrain presets an experiment walks on, without repeats: the trial's terrain first, then
/// each stage's evolution and tournament terrains in stage order (EvalTask::terrain indexes it).
std::vector<std::string> experiment_terrains(const ExperimentConfig& config);
/// Index in experiment_terrains of a stage's evolution terrain (tournament false) or tournament
/// terrain (true).
int stage_terrain_index(const ExperimentConfig& config, int stage, bool tournament);

/// The trial runner of an experiment (the same on every rank of an MPI run).
std::shared_ptr<const trial::TrialRunner> make_experiment_runner(const ExperimentConfig& config);

/// Loads and validates an experiment config with `--set` overrides. Throws InputError.
ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides = {});

/// Where a stage's trials walk: one of the experiment's terrains (experiment_terrains) at a
/// roughness multiplier.
struct Ground {
  int terrain = 0;
  double roughness = 1.0;
};

/// The task of one trial of a stage: genotype g on the terrain of stream key (seed, round, index,
/// kind) of `ground`, with the stage's torque and work budgets. Every evaluation of an experiment
/// (evolution, tournament, final test) is made by it.
trial::EvalTask stage_task(const StageConfig& stage, const control::Genotype& g,
                           trial::TerrainKind kind, std::uint64_t seed, std::uint64_t round,
                           std::uint64_t index, Ground ground);

}  // namespace lrwalk::evolve
