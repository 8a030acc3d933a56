#include "lrwalk/evolve/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

using control::Genotype;

namespace {

constexpr int kCheckpointVersion = 1;

// A finite number of a checkpoint, else a located InputError.
double checked_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  double x = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, x) || !std::isfinite(x))
    throw InputError(file, detail::node_line(n), key, "a finite number", detail::node_text(n));
  return x;
}

// An integer (or bool) `key` of a checkpoint, else a located InputError naming it.
template <class T>
T checked_field(const YAML::Node& n, const std::string& file, const std::string& key,
                const std::string& expected) {
  const YAML::Node v = n[key];
  T x{};
  if (!v.IsDefined()) throw InputError(file, 0, key, expected, "no key '" + key + "'");
  if (!v.IsScalar() || !YAML::convert<T>::decode(v, x))
    throw InputError(file, detail::node_line(v), key, expected, detail::node_text(v));
  return x;
}

}  // namespace

// (Only the genotypes may be literal blocks: a literal block keeps a trailing line break, so a
// key or number written that way would not read back as itself.)
std::string checkpoint_text(const RunState& s, const ConfigHashes& hashes) {
  YAML::Emitter e;
  const auto genotype = [&](const Genotype& g) { e << YAML::Literal << control::genotype_to_yaml(g); };
  const auto fmt = [](double x) { return format_double(x); };
  e << YAML::BeginMap;
  e << YAML::Key << "lrwalk_checkpoint" << YAML::Value << kCheckpointVersion;
  e << YAML::Key << "config_hash" << YAML::Value << hashes.config;
  e << YAML::Key << "config_file_hash" << YAML::Value << hashes.config_file;
  if (s.run_seed) e << YAML::Key << "run_seed" << YAML::Value << *s.run_seed;
  e << YAML::Key << "stage" << YAML::Value << s.stage;
  e << YAML::Key << "stage_generation" << YAML::Value << s.stage_generation;
  e << YAML::Key << "generation" << YAML::Value << s.generation;
  e << YAML::Key << "evaluations" << YAML::Value << s.evaluations;
  e << YAML::Key << "generation_rows" << YAML::Value << s.generation_rows;
  e << YAML::Key << "stage_started" << YAML::Value << s.stage_started;
  if (s.stage_restarts > 0) e << YAML::Key << "stage_restarts" << YAML::Value << s.stage_restarts;
  for (const auto& [key, v] : {std::pair{"elite_fitness", &s.elite_fitness},
                               std::pair{"previous_elite_fitness", &s.previous_elite_fitness}}) {
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : *v) e << fmt(x);
    e << YAML::EndSeq;
  }
  e << YAML::Key << "elite_generation" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (long long g : s.elite_generation) e << g;
  e << YAML::EndSeq;
  e << YAML::Key << "elites" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : s.elites) genotype(g);
  e << YAML::EndSeq;
  e << YAML::Key << "population" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : s.population) genotype(g);
  e << YAML::EndSeq;
  e << YAML::Key << "winners" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, g] : s.winners) {
    e << YAML::Key << name << YAML::Value;
    genotype(g);
  }
  e << YAML::EndMap;
  e << YAML::Key << "winner_tournament_mean" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, m] : s.winner_means) e << YAML::Key << name << YAML::Value << fmt(m);
  e << YAML::EndMap;
  e << YAML::EndMap;
  if (!e.good()) throw std::runtime_error("checkpoint: " + e.GetLastError());
  std::string body = std::string(e.c_str()) + "\n";
  return body + "checksum: " + hex(fnv1a(body)) + "\n";
}

RunState parse_checkpoint(const std::string& text, const std::string& path,
                          const ConfigHashes& hashes, bool file_matches_config) {
  const auto pos = text.rfind("checksum: ");
  if (pos == std::string::npos || text.empty() || text.back() != '\n')
    throw InputError(path + ": corrupt checkpoint (no checksum line); refusing to resume");
  const std::string body = text.substr(0, pos);
  const std::string sum = text.substr(pos + 10, text.size() - pos - 11);
  if (hex(fnv1a(body)) != sum)
    throw InputError(path + ": corrupt checkpoint (checksum mismatch); refusing to resume");
  RunState s;
  try {
    const YAML::Node n = YAML::Load(body);
    if (n["lrwalk_checkpoint"].as<int>() != kCheckpointVersion)
      throw InputError(path + ": checkpoint format version differs; refusing to resume");
    const bool same_config = n["config_hash"].as<std::string>() == hashes.config;
    const bool same_file = file_matches_config && n["config_file_hash"].IsDefined() &&
                           n["config_file_hash"].as<std::string>() == hashes.config_file;
    if (!same_config && !same_file)
      throw InputError(path + ": checkpoint was written for a different config (config.yaml "
                              "changed); refusing to resume");
    // absent in checkpoints written before it was recorded
    if (const YAML::Node seed = n["run_seed"]; seed.IsDefined()) {
      std::uint64_t x = 0;
      if (!seed.IsScalar() || !YAML::convert<std::uint64_t>::decode(seed, x) ||
          std::to_string(x) != seed.Scalar())
        throw InputError(path, detail::node_line(seed), "run_seed", "a seed in [0, 2^64-1]",
                         detail::node_text(seed) + "; refusing to resume");
      s.run_seed = x;
    }
    s.stage = checked_field<int>(n, path, "stage", "an integer");
    s.stage_generation = checked_field<int>(n, path, "stage_generation", "an integer");
    s.generation = checked_field<long long>(n, path, "generation", "an integer");
    s.evaluations = checked_field<long long>(n, path, "evaluations", "an integer");
    s.generation_rows = checked_field<long long>(n, path, "generation_rows", "an integer");
    s.stage_started = checked_field<bool>(n, path, "stage_started", "true or false");
    if (n["stage_restarts"].IsDefined())
      s.stage_restarts = checked_field<int>(n, path, "stage_restarts", "an integer");
    for (const auto& x : n["elite_fitness"]) s.elite_fitness.push_back(checked_number(x, path, "elite_fitness"));
    for (const auto& x : n["previous_elite_fitness"])
      s.previous_elite_fitness.push_back(checked_number(x, path, "previous_elite_fitness"));
    for (const auto& x : n["elite_generation"]) {
      long long g = 0;
      if (!x.IsScalar() || !YAML::convert<long long>::decode(x, g))
        throw InputError(path, detail::node_line(x), "elite_generation", "integers", detail::node_text(x));
      s.elite_generation.push_back(g);
    }
    for (const auto& x : n["elites"]) s.elites.push_back(walker::parse_genotype(x.as<std::string>(), path));
    for (const auto& x : n["population"])
      s.population.push_back(walker::parse_genotype(x.as<std::string>(), path));
    for (auto it = n["winners"].begin(); it != n["winners"].end(); ++it)
      s.winners.emplace(it->first.as<std::string>(),
                        walker::parse_genotype(it->second.as<std::string>(), path));
    // absent in checkpoints written before it was recorded
    if (const YAML::Node wm = n["winner_tournament_mean"]; wm.IsDefined())
      for (auto it = wm.begin(); it != wm.end(); ++it)
        s.winner_means.emplace(it->first.as<std::string>(),
                               checked_number(it->second, path, "winner_tournament_mean"));
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": corrupt checkpoint (" + e.msg + "); refusing to resume");
  }
  return s;
}

// What the checksum cannot tell: that the state fits the config it runs (a checkpoint edited and
// re-summed, or written by a different build). Every failure names the checkpoint and the key.
void check_checkpoint(const RunState& s, const ExperimentConfig& cfg, const std::string& path) {
  const auto bad = [&](const std::string& key, const std::string& expected,
                       const std::string& actual) {
    throw InputError(path, 0, key, expected, actual + "; refusing to resume");
  };
  const int stages = static_cast<int>(cfg.stages.size());
  const int pop_size = cfg.stages[0].strategy.population;
  const auto& layout = experiment_layout(cfg);
  if (s.stage < 0 || s.stage > stages)
    bad("stage", "a stage index in [0, " + std::to_string(stages) + "]", std::to_string(s.stage));
  if (s.generation < 0) bad("generation", "a run generation >= 0", std::to_string(s.generation));
  if (s.evaluations < 0) bad("evaluations", ">= 0", std::to_string(s.evaluations));
  if (s.generation_rows < 0 || s.generation_rows > s.generation)
    bad("generation_rows", "a row count in [0, generation = " + std::to_string(s.generation) + "]",
        std::to_string(s.generation_rows));
  if (s.stage < stages) {
    const StageConfig& st = cfg.stages[static_cast<std::size_t>(s.stage)];
    if (s.stage_generation < 0 || s.stage_generation > st.generations)
      bad("stage_generation",
          "a generation of stage '" + st.name + "' in [0, " + std::to_string(st.generations) + "]",
          std::to_string(s.stage_generation));
    if (s.stage_generation > s.generation)
      bad("stage_generation", "at most the run generation " + std::to_string(s.generation),
          std::to_string(s.stage_generation));
    const bool needs_population = s.stage_started || st.init == StageInit::carry;
    if (needs_population && static_cast<int>(s.population.size()) != pop_size)
      bad("population", "the population of " + std::to_string(pop_size) + " genotypes",
          std::to_string(s.population.size()));
    if (static_cast<int>(s.elites.size()) > st.tournament.elites)
      bad("elites", "at most tournament.elites = " + std::to_string(st.tournament.elites),
          std::to_string(s.elites.size()));
    const int max_restarts = st.restart ? st.restart->max : 0;
    if (s.stage_restarts < 0 || s.stage_restarts > max_restarts)
      bad("stage_restarts",
          "restarts of stage '" + st.name + "' in [0, " + std::to_string(max_restarts) + "]",
          std::to_string(s.stage_restarts));
  }
  if (!s.population.empty() && static_cast<int>(s.population.size()) != pop_size)
    bad("population", "the population of " + std::to_string(pop_size) + " genotypes",
        std::to_string(s.population.size()));
  if (s.elites.size() != s.elite_generation.size())
    bad("elite_generation", "one generation per elite (" + std::to_string(s.elites.size()) + ")",
        std::to_string(s.elite_generation.size()));
  for (long long g : s.elite_generation)
    if (g < 0 || g >= s.generation)
      bad("elite_generation", "generations in [0, " + std::to_string(s.generation) + ")",
          std::to_string(g));
  // every genotype of the experiment's model and layout
  const auto check_layout = [&](const Genotype& g, const std::string& key) {
    if (g.layout.model != layout.model || g.layout.num_networks() != layout.num_networks() ||
        g.layout.num_inputs() != layout.num_inputs())
      bad(key, "genotypes of the experiment's model " + layout.model, "model " + g.layout.model);
  };
  for (const auto& g : s.population) check_layout(g, "population");
  for (const auto& g : s.elites) check_layout(g, "elites");
  // a winner for every completed stage, and none for another
  for (int k = 0; k < std::min(s.stage, stages); ++k)
    if (!s.winners.count(cfg.stages[static_cast<std::size_t>(k)].name))
      bad("winners", "a winner of every completed stage",
          "none for stage '" + cfg.stages[static_cast<std::size_t>(k)].name + "'");
  for (const auto& [name, g] : s.winners) {
    int k = 0;
    while (k < stages && cfg.stages[static_cast<std::size_t>(k)].name != name) ++k;
    if (k >= s.stage)
      bad("winners", "winners of completed stages only", "one of stage '" + name + "'");
    check_layout(g, "winners." + name);
  }
}

std::optional<CheckpointPosition> checkpoint_position(const std::string& text) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
    if (!n.IsMap() || !n["generation"] || !n["stage"] || !n["stage_generation"]) return {};
    return CheckpointPosition{n["generation"].as<std::string>(),
                              n["stage_generation"].as<std::string>(),
                              n["stage"].as<std::size_t>(0)};
  } catch (const YAML::Exception&) {
    return {};
  }
}

}  // namespace lrwalk::evolve
