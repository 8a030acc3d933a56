// The run state of an evolution and its checkpoint text: everything needed to continue a run
// exactly where it stopped, written as YAML with a checksum line, read back bit-exactly, and
// checked against the config it is resumed with (docs/CONFIG.md, "checkpoint.yaml"). Which file
// holds it is RunDirectory's business (evolve/run_directory.hpp).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/evolve/experiment_config.hpp"

namespace lrwalk::evolve {

/// Everything needed to continue a run exactly where it stopped.
struct RunState {
  /// The run's seed; absent in checkpoints written before it was recorded there (their run
  /// directory's config.yaml names it).
  std::optional<std::uint64_t> run_seed;
  int stage = 0;                  ///< current stage
  int stage_generation = 0;       ///< next generation of the stage to evaluate
  long long generation = 0;       ///< next generation of the run
  long long evaluations = 0;
  long long generation_rows = 0;  ///< lines of generations.csv after the header
  bool stage_started = false;     ///< the stage's first population exists
  int stage_restarts = 0;         ///< times the stage began again (StageConfig::restart)
  std::vector<control::Genotype> population;   ///< to be evaluated next
  std::vector<double> elite_fitness;           ///< best fitness of each generation of this stage
  std::vector<control::Genotype> elites;       ///< the last tournament.elites elites of the stage
  std::vector<long long> elite_generation;
  std::vector<double> previous_elite_fitness;  ///< of the previous stage (pruning reference)
  std::map<std::string, control::Genotype> winners;  ///< completed stages
  std::map<std::string, double> winner_means;  ///< their tournament mean fitness (summary.yaml)
};

/// What ties a checkpoint to its config: FNV-1a of the resolved config text, and of the
/// config.yaml file as written (an upgrade that adds keys with defaults changes the first, not
/// the second).
struct ConfigHashes {
  std::string config;
  std::string config_file;
};

/// The checkpoint text of a state: plain scalars, flow lists of numbers (shortest round-trip
/// text), every genotype as a literal block of its genotype file text, and a last line
/// `checksum: <hex>`.
std::string checkpoint_text(const RunState& s, const ConfigHashes& hashes);

/// Reads a checkpoint text back (`file` names it in errors). It belongs to the config when it
/// was written for the same resolved config, or for the same config.yaml file, unedited, which
/// the caller has checked still resolves to the config it runs (file_matches_config). Throws
/// InputError on a bad checksum, format version, config, or value.
RunState parse_checkpoint(const std::string& text, const std::string& file,
                          const ConfigHashes& hashes, bool file_matches_config);

/// What the checksum cannot tell: that the state fits the config it runs (a checkpoint edited
/// and re-summed, or written by a different build). Every failure names the file and the key.
void check_checkpoint(const RunState& s, const ExperimentConfig& cfg, const std::string& file);

/// Where a checkpoint stands, read without its config (for messages): absent when the text is
/// not a checkpoint.
struct CheckpointPosition {
  std::string generation, stage_generation;  ///< as written
  std::size_t stage = 0;
};
std::optional<CheckpointPosition> checkpoint_position(const std::string& text);

}  // namespace lrwalk::evolve
