#include "lrwalk/evolve/experiment.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <functional>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/data_dir.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/core/stats.hpp"
#include "lrwalk/evolve/pruning.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

namespace fs = std::filesystem;
using control::Genotype;
using trial::TrialOutcome;

// ---- config ---------------------------------------------------------------------------------------

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  YamlDoc doc = load_yaml_file(path);
  for (const auto& o : overrides) apply_override(doc, o);
  ExperimentConfig c = read_config<ExperimentConfig>(doc);
  const auto line = [&](const char* key) { return detail::node_line(doc.root[key]); };
  if (c.stages.empty())
    throw InputError(doc.file, line("stages"), "stages", "a list of at least one stage", "none");
  const auto& layout = experiment_layout(c);
  std::set<std::string> names;
  for (std::size_t s = 0; s < c.stages.size(); ++s) {
    const StageConfig& st = c.stages[s];
    const std::string key = "stages[" + std::to_string(s) + "]";
    const int ln = detail::node_line(doc.root["stages"][s]);
    if (st.name.empty() || !names.insert(st.name).second)
      throw InputError(doc.file, ln, key + ".name", "a unique stage name", "'" + st.name + "'");
    if (c.trial3d && st.work_budget_J)
      throw InputError(doc.file, ln, key + ".work_budget", "no work_budget in a 3D run (the 3D "
                       "trial has only the torque budget)", std::to_string(*st.work_budget_J));
    if (c.trial3d && st.init == StageInit::pd)
      throw InputError(doc.file, ln, key + ".init",
                       "bootstrap (Section 2.7.4: 3D runs start from a hand-chosen genotype, "
                       "bootstrap_from) or carry", "pd (the 2D PD population)");
    if (s == 0 && st.init == StageInit::carry)
      throw InputError(doc.file, ln, key + ".init", "pd or bootstrap for the first stage", "carry");
    if (st.init != StageInit::carry) {
      try {
        (void)control::mask_by_name(st.mask, layout);
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + ".mask", "lpd, fil or a mask file", e.what());
      }
    }
    if (st.init == StageInit::bootstrap && s == 0 && st.bootstrap_from.empty())
      throw InputError(doc.file, ln, key + ".init",
                       "a previous stage whose winner the population is centred on, or "
                       "bootstrap_from: GENOTYPE", "bootstrap");
    if (!st.bootstrap_from.empty()) {
      // a relative path: from the working directory, else beside the config, else in the
      // data directory (configs/genotypes/... from anywhere; core/data_dir.hpp)
      namespace fs = std::filesystem;
      const fs::path given(st.bootstrap_from);
      if (given.is_relative() && !fs::exists(given)) {
        for (const fs::path& base : {fs::path(path).parent_path(), data_dir()})
          if (fs::exists(base / given)) {
            c.stages[s].bootstrap_from = (base / given).lexically_normal().string();
            break;
          }
      }
      std::string model;
      try {
        model = walker::load_genotype(st.bootstrap_from).layout.model;
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + ".bootstrap_from", "a genotype file", e.what());
      }
      if (model != layout.model)
        throw InputError(doc.file, ln, key + ".bootstrap_from",
                         "a genotype of model " + layout.model + " (as the experiment's trial" +
                             (c.trial3d ? "3d" : "") + ")",
                         "model " + model);
    }
    if (st.prune && s == 0)
      throw InputError(doc.file, ln, key + ".prune", "a previous stage (the pruning reference)",
                       "pruning in the first stage");
    if (st.strategy.p_crossover + st.strategy.p_mutation > 1.0)
      throw InputError(doc.file, ln, key + ".strategy", "p_crossover + p_mutation <= 1",
                       std::to_string(st.strategy.p_crossover + st.strategy.p_mutation));
    for (const auto& [sub, name] : {std::pair{".terrain", &st.terrain},
                                    std::pair{".tournament.terrain", &st.tournament.terrain}}) {
      if (name->empty()) continue;
      try {
        if (c.trial3d)
          (void)trial3d::trial_terrain_params(*c.trial3d, *name);
        else
          (void)terrain::load_terrain_preset(*name);
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + sub,
                         c.trial3d ? "a heightfield preset" : "a 2D terrain preset", e.what());
      }
    }
    if (st.strategy.population != c.stages[0].strategy.population)
      throw InputError(doc.file, ln, key + ".strategy.population",
                       "the same population size in every stage",
                       std::to_string(st.strategy.population));
  }
  if (c.trial3d)
    trial3d::check_trial3d_config(*c.trial3d, doc, "trial3d.");
  else
    trial::check_trial_config(c.trial, doc, "trial.");
  if (c.pd_population.kp_Nm_per_rad.size() != 6 || c.pd_population.kd_Nms_per_rad.size() != 6)
    throw InputError(doc.file, line("pd_population"), "pd_population.kp/kd", "6 values each",
                     "another count");
  return c;
}

namespace {
// the experiment's walker: the Flame walker with a trial3d config, else the planar one
walker::Walker experiment_walker(const ExperimentConfig& c) {
  return c.trial3d ? walker::Walker::flame : walker::Walker::planar;
}
}  // namespace

const control::ChannelLayout& experiment_layout(const ExperimentConfig& c) {
  return walker::layout(experiment_walker(c));
}

namespace {
const std::string& trial_preset(const ExperimentConfig& c) {
  return c.trial3d ? c.trial3d->terrain.preset : c.trial.terrain.preset;
}
}  // namespace

std::vector<std::string> experiment_terrains(const ExperimentConfig& c) {
  std::vector<std::string> names{trial_preset(c)};
  const auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const auto& st : c.stages) {
    add(st.terrain);
    add(st.tournament.terrain);
  }
  return names;
}

int stage_terrain_index(const ExperimentConfig& c, int stage, bool tournament) {
  const StageConfig& st = c.stages.at(static_cast<std::size_t>(stage));
  std::string name = tournament && !st.tournament.terrain.empty() ? st.tournament.terrain : st.terrain;
  if (name.empty()) name = trial_preset(c);
  const auto names = experiment_terrains(c);
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

std::shared_ptr<const trial::TrialRunner> make_experiment_runner(const ExperimentConfig& c) {
  auto names = experiment_terrains(c);
  names.erase(names.begin());
  switch (experiment_walker(c)) {
    case walker::Walker::flame:
      return trial3d::make_trial3d_runner(*c.trial3d, names);
    case walker::Walker::planar:
      break;
  }
  return trial::make_trial2d_runner(c.trial, names);
}

// ---- run state and checkpoint ---------------------------------------------------------------------

namespace {

constexpr int kCheckpointVersion = 1;

std::string fmt(double x) { return format_double(x); }

// Everything needed to continue a run exactly where it stopped.
struct RunState {
  int stage = 0;                 // current stage
  int stage_generation = 0;      // next generation of the stage to evaluate
  long long generation = 0;      // next generation of the run
  long long evaluations = 0;
  long long generation_rows = 0; // lines of generations.csv after the header
  bool stage_started = false;    // the stage's first population exists
  std::vector<Genotype> population;      // to be evaluated next
  std::vector<double> elite_fitness;     // best fitness of each generation of this stage
  std::vector<Genotype> elites;          // the last tournament.elites elites of this stage
  std::vector<long long> elite_generation;
  std::vector<double> previous_elite_fitness;  // of the previous stage (pruning reference)
  std::map<std::string, Genotype> winners;     // completed stages
  std::map<std::string, double> winner_means;  // their tournament mean fitness (summary.yaml)
};

// The checkpoint as YAML: plain scalars, flow lists of numbers (shortest round-trip text) and
// every genotype as a literal block holding its genotype file text, which parse_genotype reads
// back bit-exactly. (Only the genotypes may be literal blocks: a literal block keeps a trailing
// line break, so a key or number written that way would not read back as itself.)
std::string checkpoint_text(const RunState& s, const std::string& config_hash,
                            const std::string& config_file_hash) {
  YAML::Emitter e;
  const auto genotype = [&](const Genotype& g) { e << YAML::Literal << control::genotype_to_yaml(g); };
  e << YAML::BeginMap;
  e << YAML::Key << "lrwalk_checkpoint" << YAML::Value << kCheckpointVersion;
  e << YAML::Key << "config_hash" << YAML::Value << config_hash;
  e << YAML::Key << "config_file_hash" << YAML::Value << config_file_hash;
  e << YAML::Key << "stage" << YAML::Value << s.stage;
  e << YAML::Key << "stage_generation" << YAML::Value << s.stage_generation;
  e << YAML::Key << "generation" << YAML::Value << s.generation;
  e << YAML::Key << "evaluations" << YAML::Value << s.evaluations;
  e << YAML::Key << "generation_rows" << YAML::Value << s.generation_rows;
  e << YAML::Key << "stage_started" << YAML::Value << s.stage_started;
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

// A finite number of a checkpoint or a CSV field, else a located InputError.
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

// The checkpoint belongs to the config when it was written for the same resolved config, or —
// after an upgrade that added keys with defaults — for the same config.yaml file, unedited, which
// the caller has checked still resolves to the config it runs (file_matches_config).
RunState parse_checkpoint(const std::string& path, const std::string& config_hash,
                          const std::string& config_file_hash = "",
                          bool file_matches_config = false) {
  std::string text;
  if (!read_text_file(path, text)) throw InputError(path + ": cannot read checkpoint");
  const auto pos = text.rfind("checksum: ");
  if (pos == std::string::npos || text.back() != '\n')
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
    const bool same_config = n["config_hash"].as<std::string>() == config_hash;
    const bool same_file = file_matches_config && n["config_file_hash"].IsDefined() &&
                           n["config_file_hash"].as<std::string>() == config_file_hash;
    if (!same_config && !same_file)
      throw InputError(path + ": checkpoint was written for a different config (config.yaml "
                              "changed); refusing to resume");
    s.stage = checked_field<int>(n, path, "stage", "an integer");
    s.stage_generation = checked_field<int>(n, path, "stage_generation", "an integer");
    s.generation = checked_field<long long>(n, path, "generation", "an integer");
    s.evaluations = checked_field<long long>(n, path, "evaluations", "an integer");
    s.generation_rows = checked_field<long long>(n, path, "generation_rows", "an integer");
    s.stage_started = checked_field<bool>(n, path, "stage_started", "true or false");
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

constexpr const char* kFinalCsvFields[] = {
    "trial", "seed", "fitness_m", "fell", "end_reason", "cmt", "speed_mps", "step_length_m",
    "double_stance_pct", "heel_strikes", "torque_cost_Nms", "sim_time_s"};

// A run directory's CSV read back on resume: its header must be `header` and it must hold at
// least `rows` data rows (more are cut back; fewer mean the file was cut or replaced).
std::vector<std::string> read_run_csv(const fs::path& p, const std::string& header,
                                      long long rows, const std::string& why) {
  std::ifstream in(p);
  if (!in)
    throw InputError(p.string() + ": missing (" + why + "); the run directory was changed, "
                     "refusing to resume");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != header)
    throw InputError(p.string(), 1, "", "the header " + header.substr(0, header.size() - 1),
                     "'" + line + "'; refusing to resume");
  std::vector<std::string> data;
  while (static_cast<long long>(data.size()) < rows && std::getline(in, line)) data.push_back(line);
  if (static_cast<long long>(data.size()) < rows)
    throw InputError(p.string(), 0, "", std::to_string(rows) + " rows (" + why + ")",
                     std::to_string(data.size()) + "; the file was cut short, refusing to resume");
  return data;
}

// Removes `<name>.tmp.<pid>` files that processes which no longer run left behind (a kill -9
// during a write); a live process's are left alone.
void remove_stale_temporaries(const fs::path& dir, const std::function<void(const std::string&)>& say) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const auto at = n.rfind(".tmp.");
    if (at == std::string::npos || !e.is_regular_file(ec)) continue;
    long pid = 0;
    const char* end = n.data() + n.size();
    const auto r = std::from_chars(n.data() + at + 5, end, pid);
    if (r.ec != std::errc() || r.ptr != end || pid <= 0) continue;
    if (pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      fs::remove(e.path(), ec);
      if (!ec) say("removed " + e.path().string() + ", left by an earlier process");
    }
  }
}

std::string generations_header() {
  return "generation,stage,stage_generation,max_fitness,mean_fitness,sd_fitness,fall_pct,"
         "evaluations,wall_s,elite_connections,mean_connections\n";
}

std::string generation_row(const GenerationRecord& r) {
  CsvRow row;
  row.add(r.generation).add(r.stage).add(r.stage_generation).add(r.max_fitness)
      .add(r.mean_fitness).add(r.sd_fitness).add(r.fall_pct).add(r.evaluations).add(r.wall_s)
      .add(r.elite_connections).add(r.mean_connections);
  return row.take();
}

// the first n data lines of a CSV (header kept); used to cut generations.csv back on resume
void truncate_csv(const fs::path& p, long long n) {
  std::ifstream in(p);
  std::string text, line;
  long long k = -1;
  while (k < n && std::getline(in, line)) {
    text += line + "\n";
    ++k;
  }
  in.close();
  write_file_atomic(p.string(), text);
}

// drops the rows of pruning.csv from generation `next` on (written after the checkpoint)
void truncate_pruning_csv(const fs::path& p, long long next) {
  std::ifstream in(p);
  std::string text, line;
  if (std::getline(in, line)) text += line + "\n";  // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) break;
    long long g = 0;
    const auto r = std::from_chars(line.data(), line.data() + comma, g);
    if (r.ec != std::errc() || g >= next) break;
    text += line + "\n";
  }
  in.close();
  write_file_atomic(p.string(), text);
}

void append(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::app);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string mask_bits(const control::ConnectionMask& m) {
  std::string s;
  for (int n = 0; n < m.num_networks(); ++n) {
    if (n) s += '|';
    for (int i = 0; i < m.num_inputs(); ++i) s += m(n, i) ? '1' : '0';
  }
  return s;
}

}  // namespace

// ---- the tournament -------------------------------------------------------------------------------

namespace {

// The candidates of a stage's tournament, kept so that `lrwalk tournament` can re-run it.
void save_elites(const fs::path& path, const std::vector<Genotype>& elites,
                 const std::vector<long long>& gens) {
  YAML::Emitter e;
  e << YAML::Comment("tournament candidates: the best of each of the stage's last generations");
  e << YAML::BeginSeq;
  for (std::size_t i = 0; i < elites.size(); ++i)
    e << YAML::BeginMap << YAML::Key << "generation" << YAML::Value << gens[i] << YAML::Key
      << "genotype" << YAML::Value << YAML::Literal << control::genotype_to_yaml(elites[i])
      << YAML::EndMap;
  e << YAML::EndSeq;
  write_file_atomic(path.string(), std::string(e.c_str()) + "\n");
}

void load_elites(const fs::path& path, std::vector<Genotype>& elites, std::vector<long long>& gens) {
  if (!fs::exists(path)) throw InputError(path.string() + ": no tournament candidates to re-run");
  try {
    const YAML::Node n = YAML::LoadFile(path.string());
    for (const auto& x : n) {
      gens.push_back(x["generation"].as<long long>());
      elites.push_back(walker::parse_genotype(x["genotype"].as<std::string>(), path.string()));
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ": unreadable (" + e.msg + ")");
  }
}

// Terrain index and roughness multiplier of a stage's tournament: its own preset at multiplier 1,
// or the evolution terrain as the stage's last generation saw it.
std::pair<int, double> tournament_ground(const ExperimentConfig& cfg, int stage) {
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(stage)];
  const double roughness = st.tournament.terrain.empty() ? st.roughness_at(st.generations - 1) : 1.0;
  return {stage_terrain_index(cfg, stage, true), roughness};
}

// The tournament of a stage: every distinct candidate on the same `tournament_terrains` new
// terrains of terrain_seed, the best mean wins, the winner on `final_terrains` more. Files get
// the suffix (empty for the run's own tournament).
StageResult tournament(const std::vector<Genotype>& elites, const std::vector<long long>& gens,
                       const StageConfig& st, int stage_index, std::uint64_t seed,
                       int tournament_terrains, int final_terrains, int terrain, double roughness,
                       parallel::Evaluator& ev, const fs::path& dir, const std::string& suffix) {
  // distinct candidates (elitism copies the same best for many generations)
  std::vector<int> cand;
  std::vector<std::string> texts;
  for (int i = 0; i < static_cast<int>(elites.size()); ++i) {
    std::string t = control::genotype_to_yaml(elites[i]);
    bool dup = false;
    for (const auto& u : texts) dup = dup || u == t;
    if (!dup) {
      cand.push_back(i);
      texts.push_back(std::move(t));
    }
  }
  // every candidate on the same new terrains
  const int nt = tournament_terrains;
  std::vector<trial::EvalTask> tasks;
  for (int c : cand)
    for (int j = 0; j < nt; ++j)
      tasks.push_back({&elites[c],
                       {seed, static_cast<std::uint64_t>(stage_index), static_cast<std::uint64_t>(j),
                        static_cast<std::uint64_t>(trial::TerrainKind::tournament)},
                       st.torque_budget_Nms, terrain, roughness, 4, st.work_budget_J.value_or(-1.0)});
  std::vector<TrialOutcome> out(tasks.size());
  ev.evaluate(tasks, out);
  std::string csv = "candidate,generation,mean_fitness_m,sd_fitness_m,fall_pct\n";
  int best = 0;
  double best_mean = -1e300;
  for (std::size_t k = 0; k < cand.size(); ++k) {
    std::vector<TrialOutcome> mine(out.begin() + static_cast<long>(k * nt),
                                   out.begin() + static_cast<long>((k + 1) * nt));
    const trial::TrialSummary s = trial::summarise(mine);
    CsvRow row;
    csv += row.add(static_cast<int>(k)).add(gens[cand[k]]).add(s.fitness_m.mean)
               .add(s.fitness_m.sd).add(s.fall_pct).take();
    if (s.fitness_m.mean > best_mean) {
      best_mean = s.fitness_m.mean;
      best = static_cast<int>(k);
    }
  }
  write_file_atomic((dir / ("tournament_" + st.name + suffix + ".csv")).string(), csv);
  StageResult r;
  r.name = st.name;
  r.winner = elites[cand[best]];
  r.winner_tournament_mean = best_mean;
  // the winner on many new terrains
  if (final_terrains > 0) {
    std::vector<trial::EvalTask> ft;
    for (int j = 0; j < final_terrains; ++j)
      ft.push_back({&r.winner,
                    {seed, static_cast<std::uint64_t>(stage_index), static_cast<std::uint64_t>(j),
                     static_cast<std::uint64_t>(trial::TerrainKind::final)},
                    st.torque_budget_Nms, terrain, roughness, 4, st.work_budget_J.value_or(-1.0)});
    r.final_outcomes.resize(ft.size());
    ev.evaluate(ft, r.final_outcomes);
    std::string fcsv = trial::trials_csv_header();
    for (int j = 0; j < final_terrains; ++j) fcsv += trial::trials_csv_row(j, seed, r.final_outcomes[j]);
    write_file_atomic((dir / ("final_" + st.name + suffix + ".csv")).string(), fcsv);
  }
  control::save_genotype(r.winner, (dir / ("best_" + st.name + suffix + ".yaml")).string());
  return r;
}

void write_summary(const fs::path& dir, const std::vector<StageResult>& results,
                   std::uint64_t seed) {
  std::ostringstream o;
  o << "# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains\n";
  o << "seed: " << seed << "\nstages:\n";
  for (const auto& r : results) {
    const trial::TrialSummary s = trial::summarise(r.final_outcomes);
    o << "  " << r.name << ":\n"
      << "    winner: best_" << r.name << ".yaml\n"
      << "    connections: " << r.winner.mask.count() << "\n"
      << "    nonlocal_connections: " << r.winner.mask.count_nonlocal(r.winner.layout) << "\n"
      << "    tournament_mean_fitness_m: " << fmt(r.winner_tournament_mean) << "\n"
      << "    final_terrains: " << s.trials << "\n";
    auto ms = [](const trial::MetricStats& m) {
      return "{mean: " + fmt(m.mean) + ", sd: " + fmt(m.sd) + ", n: " + std::to_string(m.n) + "}";
    };
    if (s.trials > 0)
      o << "    fall_pct: " << fmt(s.fall_pct) << "\n"
        << "    fitness_m: " << ms(s.fitness_m) << "\n"
        << "    cmt: " << ms(s.cmt) << "\n"
        << "    speed_mps: " << ms(s.walking_speed_mps) << "   # non-falling trials\n"
        << "    step_length_m: " << ms(s.walking_step_length_m) << "\n"
        << "    double_stance_pct: " << ms(s.walking_double_stance_pct) << "\n";
  }
  write_file_atomic((dir / "summary.yaml").string(), o.str());
}

}  // namespace

// ---- the run --------------------------------------------------------------------------------------

bool run_experiment(const ExperimentConfig& cfg, std::uint64_t seed, const std::string& run_dir,
                    parallel::Evaluator& ev, bool resume, const Progress& progress,
                    const std::atomic<bool>* stop) {
  const fs::path dir(run_dir);
  fs::create_directories(dir);
  const std::string config_text = write_config(cfg);
  const std::string config_hash = hex(fnv1a(config_text));
  const fs::path ckpt = dir / "checkpoint.yaml";
  const fs::path gens_csv = dir / "generations.csv";
  const fs::path prune_csv = dir / "pruning.csv";
  const auto& layout = experiment_layout(cfg);
  auto say = [&](const std::string& m) {
    if (progress.message) progress.message(m);
  };

  const fs::path config_file = dir / "config.yaml";
  std::string config_file_hash;
  RunState s;
  if (resume) {
    std::string file_text;
    bool file_matches_config = false;
    if (read_text_file(config_file.string(), file_text)) {
      config_file_hash = hex(fnv1a(file_text));
      file_matches_config = write_config(load_experiment_config(config_file.string())) == config_text;
    }
    s = parse_checkpoint(ckpt.string(), config_hash, config_file_hash, file_matches_config);
    check_checkpoint(s, cfg, ckpt.string());
    remove_stale_temporaries(dir, say);
    if (s.stage >= static_cast<int>(cfg.stages.size())) {
      say("run in " + run_dir + " is already complete; nothing to resume");
      return true;
    }
    // rows written after the checkpoint are written again
    (void)read_run_csv(gens_csv, generations_header(), s.generation_rows,
                       "one per generation up to the checkpoint");
    truncate_csv(gens_csv, s.generation_rows);
    truncate_pruning_csv(prune_csv, s.generation);
    say("resuming at stage '" + cfg.stages[s.stage].name + "', generation " +
        std::to_string(s.stage_generation));
  } else {
    const std::string file_text = "# resolved config (defaults filled in); run seed " +
                                  std::to_string(seed) + "\n" + config_text;
    write_file_atomic(config_file.string(), file_text);
    config_file_hash = hex(fnv1a(file_text));
    write_file_atomic(gens_csv.string(), generations_header());
    write_file_atomic(prune_csv.string(), "generation,stage_generation,elite_connections,"
                                          "elite_nonlocal,mean_connections,elite_mask\n");
  }
  auto save = [&]() {
    write_file_atomic(ckpt.string(), checkpoint_text(s, config_hash, config_file_hash));
  };

  std::vector<StageResult> results;
  // winners of stages completed before a resume are in the state; their final figures are
  // re-read from the summary only for reporting, so recompute nothing here
  for (int k = 0; k < s.stage; ++k) {
    StageResult r;
    r.name = cfg.stages[k].name;
    r.winner = s.winners.at(r.name);
    if (const auto it = s.winner_means.find(r.name); it != s.winner_means.end())
      r.winner_tournament_mean = it->second;
    results.push_back(std::move(r));
  }
  // final outcomes of finished stages, for summary.yaml
  for (std::size_t k = 0; k < results.size(); ++k) {
    StageResult& r = results[k];
    const int n = cfg.stages[k].tournament.final_terrains;
    if (n == 0) continue;
    const fs::path f = dir / ("final_" + r.name + ".csv");
    const auto rows = read_run_csv(f, trial::trials_csv_header(), n,
                                   "the winner of stage '" + r.name + "' on its final terrains");
    for (std::size_t j = 0; j < rows.size(); ++j) {
      std::vector<std::string> c;
      std::stringstream ls(rows[j]);
      for (std::string x; std::getline(ls, x, ',');) c.push_back(x);
      const int line = static_cast<int>(j) + 2;
      if (c.size() != 12)
        throw InputError(f.string(), line, "", "12 fields",
                         std::to_string(c.size()) + "; refusing to resume");
      // a metric undefined for a trial is written as nan
      const auto field = [&](std::size_t i, bool finite = false) {
        double x = 0;
        const char* end = c[i].data() + c[i].size();
        const auto res = std::from_chars(c[i].data(), end, x);
        if (res.ec != std::errc() || res.ptr != end || (finite && !std::isfinite(x)))
          throw InputError(f.string(), line, "",
                           std::string(finite ? "a finite number" : "a number or nan") +
                               " in field " + std::to_string(i + 1) + " (" +
                               std::string(kFinalCsvFields[i]) + ")",
                           "'" + c[i] + "'; refusing to resume");
        return x;
      };
      TrialOutcome o;
      o.fitness_m = field(2, true);
      if (c[3] != "0" && c[3] != "1")
        throw InputError(f.string(), line, "", "0 or 1 in field 4 (fell)",
                         "'" + c[3] + "'; refusing to resume");
      o.fell = c[3] == "1";
      o.cmt = field(5);
      o.mean_speed_mps = field(6);
      o.step_length_m = field(7);
      o.double_stance_pct = field(8);
      r.final_outcomes.push_back(o);
    }
  }

  const int pop_size = cfg.stages[0].strategy.population;
  const auto t_run = std::chrono::steady_clock::now();
  long long gens_this_session = 0;

  for (; s.stage < static_cast<int>(cfg.stages.size()); ++s.stage) {
    const StageConfig& st = cfg.stages[s.stage];
    const int evolution_terrain = stage_terrain_index(cfg, s.stage, false);
    // first population of the stage
    if (!s.stage_started) {
      if (st.init == StageInit::pd) {
        s.population = pd_lpd_population(layout, cfg.pd_population, pop_size, seed);
        const auto mask = control::mask_by_name(st.mask, layout);
        if (!(mask == control::ConnectionMask::lpd(layout)))
          for (auto& g : s.population) {
            g.mask = mask;
            g.mask_name = st.mask;
          }
      } else if (st.init == StageInit::bootstrap) {
        const Genotype centre = st.bootstrap_from.empty()
                                    ? s.winners.at(cfg.stages[s.stage - 1].name)
                                    : walker::load_genotype(st.bootstrap_from);
        s.population = bootstrap_population(centre, control::mask_by_name(st.mask, layout), st.mask,
                                            st.bootstrap_sigma, pop_size, seed,
                                            static_cast<std::uint64_t>(s.stage), false);
        if (st.bootstrap_learning_rate)
          for (auto& g : s.population)
            for (auto& a : g.learning_rate) a = *st.bootstrap_learning_rate;
      }  // carry: the population bred at the end of the previous stage goes on
      s.stage_started = true;
      s.stage_generation = 0;
      s.elites.clear();
      s.elite_generation.clear();
      s.elite_fitness.clear();
      save();
    }
    say("stage '" + st.name + "' (" + std::to_string(st.generations) + " generations" +
        (st.prune ? " at most, pruning" : "") +
        (st.init == StageInit::carry ? ", masks carried over" : ", mask " + st.mask) + ", C_tau " +
        fmt(st.torque_budget_Nms) + " N m s)");

    bool stage_over = s.stage_generation >= st.generations;
    while (!stage_over) {
      const auto t0 = std::chrono::steady_clock::now();
      // pruning: every `every`-th generation, one link off each member but the elite
      if (st.prune && s.stage_generation % st.prune->every == 0)
        for (std::size_t i = st.strategy.elitism ? 1 : 0; i < s.population.size(); ++i) {
          Rng rng(StreamPurpose::pruning, {seed, static_cast<std::uint64_t>(s.generation), i});
          prune_one(s.population[i], rng);
        }
      // evaluate: each member on a fresh terrain of its own
      std::vector<trial::EvalTask> tasks(s.population.size());
      for (std::size_t i = 0; i < tasks.size(); ++i)
        tasks[i] = {&s.population[i],
                    {seed, static_cast<std::uint64_t>(s.generation), i,
                     static_cast<std::uint64_t>(trial::TerrainKind::evolution)},
                    st.torque_budget_Nms, evolution_terrain, st.roughness_at(s.stage_generation), 4,
                    st.work_budget_J.value_or(-1.0)};
      std::vector<TrialOutcome> out(tasks.size());
      ev.evaluate(tasks, out);
      s.evaluations += static_cast<long long>(tasks.size());

      // statistics of the generation
      std::vector<double> fit(out.size());
      double conn = 0;
      int falls = 0;
      for (std::size_t i = 0; i < out.size(); ++i) {
        fit[i] = out[i].fitness_m;
        falls += out[i].fell;
        conn += s.population[i].mask.count();
      }
      const MeanSd fitness = mean_sd(fit);
      const int best = rank_by_fitness(fit)[0];
      GenerationRecord rec;
      rec.generation = s.generation;
      rec.stage = st.name;
      rec.stage_generation = s.stage_generation;
      rec.max_fitness = fit[best];
      rec.mean_fitness = fitness.mean;
      rec.sd_fitness = fitness.sd;
      rec.fall_pct = 100.0 * falls / static_cast<double>(fit.size());
      rec.evaluations = s.evaluations;
      rec.elite_connections = s.population[best].mask.count();
      rec.mean_connections = conn / static_cast<double>(fit.size());

      // elites for the tournament and the pruning rule
      s.elite_fitness.push_back(fit[best]);
      s.elites.push_back(s.population[best]);
      s.elite_generation.push_back(s.generation);
      if (static_cast<int>(s.elites.size()) > st.tournament.elites) {
        s.elites.erase(s.elites.begin());
        s.elite_generation.erase(s.elite_generation.begin());
      }
      if (st.prune) {
        CsvRow row;
        append(prune_csv, row.add(s.generation).add(s.stage_generation).add(rec.elite_connections)
                              .add(s.population[best].mask.count_nonlocal(layout))
                              .add(rec.mean_connections).add(mask_bits(s.population[best].mask))
                              .take());
      }
      ++s.stage_generation;
      ++s.generation;
      stage_over = s.stage_generation >= st.generations;
      if (st.prune && static_cast<int>(s.elite_fitness.size()) >= st.prune->recent) {
        const std::vector<double> recent(s.elite_fitness.end() - st.prune->recent,
                                         s.elite_fitness.end());
        if (pruning_should_stop(recent, s.previous_elite_fitness, st.prune->stop_ratio)) {
          stage_over = true;
          say("pruning stopped at stage generation " + std::to_string(s.stage_generation) +
              ": median of the last " + std::to_string(st.prune->recent) + " elites " +
              fmt(median(recent)) + " m < " + fmt(st.prune->stop_ratio) + " x " +
              fmt(median(s.previous_elite_fitness)) + " m");
        }
      }
      // breed the next population (it continues into a carried stage)
      s.population = next_generation(s.population, fit, st.strategy, seed,
                                     static_cast<std::uint64_t>(s.generation - 1));
      rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      append(gens_csv, generation_row(rec));
      ++s.generation_rows;
      ++gens_this_session;
      if (stage_over) s.stage_generation = st.generations;  // marks the stage's evolution done
      if (stage_over || s.generation % cfg.checkpoint_every == 0) save();
      if (progress.generation) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_run).count();
        long long left = st.generations - s.stage_generation;
        for (std::size_t k = s.stage + 1; k < cfg.stages.size(); ++k) left += cfg.stages[k].generations;
        const double per_gen = el / static_cast<double>(gens_this_session);
        progress.generation(rec, static_cast<double>(tasks.size()) / rec.wall_s,
                            per_gen * static_cast<double>(left));
      }
      if (stop && stop->load() && !stage_over) {
        save();
        say("stopped; resume with: lrwalk evolve --resume " + run_dir);
        return false;
      }
    }
    // the stage's winner
    // the pruning reference: the elites of this stage's last `reference` generations, for a
    // pruning stage that follows (50, the paper's window, otherwise)
    const bool next_prunes = s.stage + 1 < static_cast<int>(cfg.stages.size()) &&
                             cfg.stages[s.stage + 1].prune.has_value();
    const long window = std::min<long>(static_cast<long>(s.elite_fitness.size()),
                                       next_prunes ? cfg.stages[s.stage + 1].prune->reference : 50);
    s.previous_elite_fitness.assign(s.elite_fitness.end() - window, s.elite_fitness.end());
    say("tournament of stage '" + st.name + "': " + std::to_string(s.elites.size()) +
        " elites on " + std::to_string(st.tournament.terrains) + " terrains, winner on " +
        std::to_string(st.tournament.final_terrains));
    save_elites(dir / ("elites_" + st.name + ".yaml"), s.elites, s.elite_generation);
    const auto [t_terrain, t_roughness] = tournament_ground(cfg, s.stage);
    StageResult r = tournament(s.elites, s.elite_generation, st, s.stage, seed,
                               st.tournament.terrains, st.tournament.final_terrains, t_terrain,
                               t_roughness, ev, dir, "");
    s.winners[st.name] = r.winner;
    s.winner_means[st.name] = r.winner_tournament_mean;
    results.push_back(std::move(r));
    write_summary(dir, results, seed);
    s.stage_started = false;
    // the state now points at the next stage
    ++s.stage;
    save();
    --s.stage;
    if (stop && stop->load() && s.stage + 1 < static_cast<int>(cfg.stages.size())) {
      say("stopped; resume with: lrwalk evolve --resume " + run_dir);
      return false;
    }
  }
  return true;
}

StageResult rerun_tournament(const std::string& run_dir, const std::string& stage,
                             int tournament_terrains, int final_terrains, std::uint64_t seed,
                             parallel::Evaluator& evaluator) {
  const fs::path dir(run_dir);
  const ExperimentConfig cfg = load_experiment_config((dir / "config.yaml").string());
  int idx = -1;
  for (std::size_t k = 0; k < cfg.stages.size(); ++k)
    if (cfg.stages[k].name == stage) idx = static_cast<int>(k);
  if (idx < 0) throw InputError(run_dir + ": no stage '" + stage + "' in config.yaml");
  std::vector<Genotype> elites;
  std::vector<long long> gens;
  load_elites(dir / ("elites_" + stage + ".yaml"), elites, gens);
  if (elites.empty()) throw InputError(run_dir + ": stage '" + stage + "' has no candidates");
  const auto [t_terrain, t_roughness] = tournament_ground(cfg, idx);
  return tournament(elites, gens, cfg.stages[idx], idx, seed, tournament_terrains, final_terrains,
                    t_terrain, t_roughness, evaluator, dir, "_rerun_seed" + std::to_string(seed));
}

}  // namespace lrwalk::evolve
