// The run directory of `lrwalk evolve`: the one place that knows its file names and formats
// (docs/CONFIG.md, "lrwalk evolve"): config.yaml, generations.csv, pruning.csv, checkpoint.yaml,
// elites_/tournament_/final_/best_<stage>.*, summary.yaml. It writes them, reads them back (and
// checks every row and field of what it reads on resume), cuts them back to the checkpoint, and
// lists them for --force.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/evolve/checkpoint.hpp"
#include "lrwalk/evolve/experiment_config.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::evolve {

/// One line of generations.csv.
struct GenerationRecord {
  long long generation = 0;  ///< over the whole run
  std::string stage;
  int stage_generation = 0;
  double max_fitness = 0, mean_fitness = 0, sd_fitness = 0;
  double fall_pct = 0;
  long long evaluations = 0;  ///< in the run so far
  double wall_s = 0;          ///< seconds spent on this generation (not part of the results)
  int elite_connections = 0;  ///< connections of the generation's best
  double mean_connections = 0;
};

/// A stage's result.
struct StageResult {
  std::string name;
  control::Genotype winner;
  double winner_tournament_mean = 0;
  std::vector<trial::TrialOutcome> final_outcomes;  ///< the winner on final_terrains terrains
};

/// One line of tournament_<stage>.csv: a distinct candidate over the tournament terrains.
struct TournamentRow {
  long long generation = 0;  ///< the run generation it was elite of
  double mean_fitness_m = 0, sd_fitness_m = 0, fall_pct = 0;
};

/// The tournament candidates of a stage (elites_<stage>.yaml).
struct Elites {
  std::vector<control::Genotype> genotypes;
  std::vector<long long> generations;
};

/// One generation's elite of the stage a run is in (from its checkpoint).
struct StageElite {
  long long generation = 0;    ///< over the whole run, as in generations.csv
  int stage_generation = 0;
  double fitness_m = 0;        ///< its fitness in that generation
  double roughness = 1;        ///< the terrain-height multiplier of that generation (StageConfig::roughness_at)
  control::Genotype genotype;
};

/// The elites a checkpoint keeps: those of the current stage's last tournament.elites
/// generations, oldest first.
struct CurrentElites {
  std::string stage;
  std::vector<StageElite> elites;
};

class RunDirectory {
 public:
  explicit RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& path() const { return dir_; }

  /// The run directories under `dir` for --resume: dir itself when it holds a checkpoint, else
  /// its subdirectories that do (an experiment of several seeds), sorted. Throws InputError
  /// naming what is missing when there are none.
  static std::vector<RunDirectory> find_runs(const std::filesystem::path& dir);
  bool has_checkpoint() const;
  /// Removes the files an earlier run left here (only lrwalk's own), for --force.
  void remove_run_files() const;

  // ---- a new run
  /// Creates the directory and writes config.yaml (the resolved config, first line naming the
  /// run seed), the headers of generations.csv and pruning.csv; returns the hashes a checkpoint
  /// records.
  ConfigHashes start(const std::string& config_text, std::uint64_t seed) const;

  // ---- resume
  /// The experiment config of config.yaml.
  ExperimentConfig load_config() const;
  /// The run seed: the checkpoint's, or for a checkpoint written before it was recorded there,
  /// config.yaml's first line. Throws InputError when neither names one, or they differ.
  std::uint64_t run_seed() const;
  /// Reads and checks the checkpoint of the run of `cfg` (resolved config text config_text) with
  /// run seed `seed`. Returns the state and the hashes later checkpoints record.
  std::pair<RunState, ConfigHashes> read_checkpoint(const ExperimentConfig& cfg,
                                                    const std::string& config_text,
                                                    std::uint64_t seed) const;
  /// Checks generations.csv and pruning.csv against the checkpoint (header, the rows the
  /// checkpoint counts, every field) and cuts off the rows written after it.
  void cut_back_to(const RunState& s, const ExperimentConfig& cfg) const;
  /// Removes `<name>.tmp.<pid>` files that processes which no longer run left behind.
  void remove_stale_temporaries(const std::function<void(const std::string&)>& say) const;
  /// The winner of a completed stage on its final terrains (final_<stage>.csv), every field
  /// checked: n rows of the run seed's trials.
  std::vector<trial::TrialOutcome> read_final(const std::string& stage, int n,
                                              std::uint64_t seed) const;
  /// The current stage's elites of a run stopped or still going (the checkpoint is replaced
  /// whole, so it may be read while the run writes it), checked as for a resume. Throws
  /// InputError when there is no checkpoint, when the run is complete, or when its stage has no
  /// elites yet, naming the files that hold a finished stage's winner.
  CurrentElites current_elites() const;
  /// "the last checkpoint is ...; resume with ..." for a message after a fault.
  std::string checkpoint_hint(const ExperimentConfig& cfg) const;

  // ---- during the run
  void write_checkpoint(const RunState& s, const ConfigHashes& hashes) const;
  void append_generation(const GenerationRecord& r) const;
  /// A row of pruning.csv for the elite of a pruning stage's generation.
  void append_pruning(const GenerationRecord& r, const control::Genotype& elite) const;
  void write_elites(const std::string& stage, const Elites& e) const;
  Elites read_elites(const std::string& stage) const;
  /// tournament_/final_/best_<stage><suffix> files (suffix empty for the run's own tournament).
  void write_tournament(const std::string& stage, const std::string& suffix,
                        const std::vector<TournamentRow>& rows) const;
  void write_final(const std::string& stage, const std::string& suffix, std::uint64_t seed,
                   const std::vector<trial::TrialOutcome>& outcomes) const;
  void write_best(const std::string& stage, const std::string& suffix,
                  const control::Genotype& winner) const;
  void write_summary(const std::vector<StageResult>& results, std::uint64_t seed) const;
  /// summary.yaml without its comment lines, and the list of files, for the end of a run;
  /// empty when there is no summary.
  std::string summary_for_user() const;

 private:
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }
  std::filesystem::path dir_;
};

}  // namespace lrwalk::evolve
