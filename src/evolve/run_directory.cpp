#include "lrwalk/evolve/run_directory.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

namespace fs = std::filesystem;
using control::Genotype;
using trial::TrialOutcome;

namespace {

// ---- the file names -----------------------------------------------------------------------------

constexpr const char* kConfig = "config.yaml";
constexpr const char* kCheckpoint = "checkpoint.yaml";
constexpr const char* kGenerations = "generations.csv";
constexpr const char* kPruning = "pruning.csv";
constexpr const char* kSummary = "summary.yaml";
std::string elites_name(const std::string& stage) { return "elites_" + stage + ".yaml"; }
std::string tournament_name(const std::string& stage, const std::string& suffix) {
  return "tournament_" + stage + suffix + ".csv";
}
std::string final_name(const std::string& stage, const std::string& suffix) {
  return "final_" + stage + suffix + ".csv";
}
std::string best_name(const std::string& stage, const std::string& suffix) {
  return "best_" + stage + suffix + ".yaml";
}

// ---- the formats --------------------------------------------------------------------------------

constexpr const char* kSeedComment = "# resolved config (defaults filled in); run seed ";

// the columns of generations.csv and pruning.csv (docs/CONFIG.md)
constexpr std::array kGenerationFields = {
    "generation", "stage",       "stage_generation", "max_fitness",       "mean_fitness",
    "sd_fitness", "fall_pct",    "evaluations",      "wall_s",            "elite_connections",
    "mean_connections"};
constexpr std::array kPruningFields = {"generation",     "stage_generation", "elite_connections",
                                       "elite_nonlocal", "mean_connections", "elite_mask"};

template <std::size_t N>
std::string header(const std::array<const char*, N>& fields) {
  CsvRow r;
  for (const char* f : fields) r.add(f);
  return r.take();
}

std::string fmt(double x) { return format_double(x); }

std::string mask_bits(const control::ConnectionMask& m) {
  std::string s;
  for (int n = 0; n < m.num_networks(); ++n) {
    if (n) s += '|';
    for (int i = 0; i < m.num_inputs(); ++i) s += m(n, i) ? '1' : '0';
  }
  return s;
}

void append(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::app);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// ---- reading a CSV back on resume ---------------------------------------------------------------

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> c;
  std::size_t from = 0;
  for (;;) {
    const auto comma = line.find(',', from);
    c.push_back(line.substr(from, comma - from));
    if (comma == std::string::npos) return c;
    from = comma + 1;
  }
}

// One data row of a run directory CSV read back on resume: each field checked as it is taken,
// a failure naming the file, the line, the column, what was expected and what was found.
class Row {
 public:
  Row(const fs::path& file, int line, const std::string& text, const char* const* names,
      std::size_t n)
      : file_(file.string()), line_(line), names_(names), f_(split(text)) {
    if (f_.size() != n)
      throw InputError(file_, line_, "", std::to_string(n) + " fields",
                       std::to_string(f_.size()) + "; refusing to resume");
  }
  [[noreturn]] void bad(std::size_t i, const std::string& expected) const {
    throw InputError(file_, line_, names_[i], expected + " in field " + std::to_string(i + 1),
                     "'" + f_[i] + "'; refusing to resume");
  }
  const std::string& text(std::size_t i) const { return f_[i]; }
  long long integer(std::size_t i, long long lo, long long hi) const {
    long long x = 0;
    const char* end = f_[i].data() + f_[i].size();
    const auto r = std::from_chars(f_[i].data(), end, x);
    if (r.ec != std::errc() || r.ptr != end || x < lo || x > hi)
      bad(i, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  // a metric undefined for a trial is written as nan: finite false allows it
  double number(std::size_t i, bool finite) const {
    double x = 0;
    const char* end = f_[i].data() + f_[i].size();
    const auto r = std::from_chars(f_[i].data(), end, x);
    if (r.ec != std::errc() || r.ptr != end || (finite ? !std::isfinite(x) : std::isinf(x)))
      bad(i, finite ? "a finite number" : "a number or nan");
    return x;
  }
  void expect_text(std::size_t i, const std::string& expected, const std::string& what) const {
    if (f_[i] != expected) bad(i, "'" + expected + "' (" + what + ")");
  }

 private:
  std::string file_;
  int line_;
  const char* const* names_;
  std::vector<std::string> f_;
};

// A run directory's CSV read back on resume: its header must be `header` and it must hold at
// least `rows` data rows (more were written after the checkpoint; fewer mean the file was cut or
// replaced). Returns all its lines after the header.
std::vector<std::string> read_csv(const fs::path& p, const std::string& header, long long rows,
                                  const std::string& why) {
  std::ifstream in(p);
  if (!in)
    throw InputError(p.string() + ": missing (" + why + "); the run directory was changed, "
                     "refusing to resume");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != header)
    throw InputError(p.string(), 1, "", "the header " + header.substr(0, header.size() - 1),
                     "'" + line + "'; refusing to resume");
  std::vector<std::string> data;
  while (std::getline(in, line)) data.push_back(line);
  if (static_cast<long long>(data.size()) < rows)
    throw InputError(p.string(), 0, "", std::to_string(rows) + " rows (" + why + ")",
                     std::to_string(data.size()) + "; the file was cut short, refusing to resume");
  return data;
}

// the header and the first n data lines
void write_rows(const fs::path& p, const std::string& header, const std::vector<std::string>& rows,
                std::size_t n) {
  std::string text = header;
  for (std::size_t k = 0; k < n; ++k) text += rows[k] + "\n";
  write_file_atomic(p.string(), text);
}

}  // namespace

// ---- finding and clearing run directories ------------------------------------------------------

std::vector<RunDirectory> RunDirectory::find_runs(const fs::path& dir) {
  std::vector<fs::path> dirs;
  if (fs::exists(dir / kCheckpoint)) dirs.push_back(dir);
  else if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (fs::exists(e.path() / kCheckpoint)) dirs.push_back(e.path());
  if (dirs.empty() && fs::exists(dir / kConfig))
    // the first checkpoint is written once the first population exists: nothing is lost
    throw InputError(dir.string() + ": the run was stopped before its first checkpoint, so there "
                     "is nothing to resume; start it again with `lrwalk evolve CONFIG --out " +
                     dir.string() + " --force` (its config is " + (dir / kConfig).string() + ")");
  if (dirs.empty())
    throw InputError(dir.string() + ": no checkpoint.yaml to resume from (not a run directory of "
                     "lrwalk evolve, nor a directory of such runs)");
  std::sort(dirs.begin(), dirs.end());
  return {dirs.begin(), dirs.end()};
}

bool RunDirectory::has_checkpoint() const { return fs::exists(file(kCheckpoint)); }

void RunDirectory::remove_run_files() const {
  if (!fs::exists(dir_)) return;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string n = e.path().filename().string();
    const bool ours = n == kConfig || n == kGenerations || n == kPruning || n == kSummary ||
                      n.rfind(kCheckpoint, 0) == 0 || n.rfind("best_", 0) == 0 ||
                      n.rfind("tournament_", 0) == 0 || n.rfind("final_", 0) == 0 ||
                      n.rfind("elites_", 0) == 0;
    if (ours && e.is_regular_file()) fs::remove(e.path());
  }
}

// ---- a new run ----------------------------------------------------------------------------------

ConfigHashes RunDirectory::start(const std::string& config_text, std::uint64_t seed) const {
  fs::create_directories(dir_);
  const std::string file_text = kSeedComment + std::to_string(seed) + "\n" + config_text;
  write_file_atomic(file(kConfig).string(), file_text);
  write_file_atomic(file(kGenerations).string(), header(kGenerationFields));
  write_file_atomic(file(kPruning).string(), header(kPruningFields));
  return {hex(fnv1a(config_text)), hex(fnv1a(file_text))};
}

// ---- resume -------------------------------------------------------------------------------------

ExperimentConfig RunDirectory::load_config() const {
  return load_experiment_config(file(kConfig).string());
}

std::uint64_t RunDirectory::run_seed() const {
  // config.yaml's first line "# resolved config ...; run seed N"
  std::optional<std::uint64_t> from_config;
  std::ifstream in(file(kConfig));
  std::string first;
  std::getline(in, first);
  const auto pos = first.rfind("run seed ");
  std::uint64_t seed = 0;
  const char* end = first.data() + first.size();
  const auto r = pos == std::string::npos ? std::from_chars_result{end, std::errc::invalid_argument}
                                          : std::from_chars(first.data() + pos + 9, end, seed);
  if (r.ec == std::errc() && r.ptr == end) from_config = seed;
  std::string text;
  std::optional<std::uint64_t> from_checkpoint;
  if (read_text_file(file(kCheckpoint).string(), text)) {
    // only the seed: the checkpoint is checked against its config by read_checkpoint
    try {
      if (const YAML::Node n = YAML::Load(text)["run_seed"]; n.IsDefined())
        from_checkpoint = n.as<std::uint64_t>();
    } catch (const YAML::Exception& e) {
      throw InputError(file(kCheckpoint).string() + ": corrupt checkpoint (" + e.msg +
                       "); refusing to resume");
    }
  }
  if (from_checkpoint && from_config && *from_checkpoint != *from_config)
    throw InputError(file(kConfig).string(), 1, "", "the run seed of " + file(kCheckpoint).string() +
                     " (" + std::to_string(*from_checkpoint) + ")",
                     "run seed " + std::to_string(*from_config) + "; refusing to resume");
  if (from_checkpoint) return *from_checkpoint;
  if (from_config) return *from_config;
  throw InputError(file(kConfig).string(), 1, "",
                   "a first line '# resolved config ...; run seed N' (written by lrwalk evolve)",
                   "'" + first + "'");
}

CurrentElites RunDirectory::current_elites() const {
  const std::string dir = dir_.string();
  if (!has_checkpoint())
    throw InputError(dir + ": no " + kCheckpoint + " here (not a run directory of lrwalk evolve, "
                           "or stopped before its first checkpoint)");
  const ExperimentConfig cfg = load_config();
  const RunState s = read_checkpoint(cfg, write_config(cfg), run_seed()).first;
  const int stages = static_cast<int>(cfg.stages.size());
  const std::string& name = cfg.stages[static_cast<std::size_t>(std::min(s.stage, stages - 1))].name;
  if (s.stage >= stages || s.elites.empty())
    throw InputError(dir + ": " +
                     (s.stage >= stages ? "the run is complete" : "stage '" + name + "' has no elites yet") +
                     "; a finished stage's winner is its best_<stage>.yaml, its tournament "
                     "candidates elites_<stage>.yaml (e.g. " + (dir_ / ("best_" + name + ".yaml")).string() + ")");
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(s.stage)];
  CurrentElites out{name, {}};
  // elite_fitness has every generation of the stage, elites only the last tournament.elites
  const long long stage_start = s.generation - s.stage_generation;
  for (std::size_t i = 0; i < s.elites.size(); ++i) {
    const long long g = s.elite_generation[i];
    const auto sg = static_cast<std::size_t>(g - stage_start);
    if (g < stage_start || sg >= s.elite_fitness.size())
      throw InputError(file(kCheckpoint).string(), 0, "elite_generation",
                       "generations of the current stage (" + std::to_string(stage_start) + " to " +
                           std::to_string(s.generation - 1) + ")",
                       std::to_string(g));
    out.elites.push_back({g, static_cast<int>(sg), s.elite_fitness[sg],
                          st.roughness_at(static_cast<int>(sg)), s.elites[i]});
  }
  return out;
}

std::pair<RunState, ConfigHashes> RunDirectory::read_checkpoint(
    const ExperimentConfig& cfg, const std::string& config_text, std::uint64_t seed) const {
  ConfigHashes hashes{hex(fnv1a(config_text)), ""};
  std::string file_text;
  bool file_matches_config = false;
  if (read_text_file(file(kConfig).string(), file_text)) {
    hashes.config_file = hex(fnv1a(file_text));
    file_matches_config = write_config(load_config()) == config_text;
  }
  const std::string path = file(kCheckpoint).string();
  std::string text;
  if (!read_text_file(path, text)) throw InputError(path + ": cannot read checkpoint");
  RunState s = parse_checkpoint(text, path, hashes, file_matches_config);
  check_checkpoint(s, cfg, path);
  if (s.run_seed && *s.run_seed != seed)
    throw InputError(path, 0, "run_seed", "the seed of the run resumed (" + std::to_string(seed) + ")",
                     std::to_string(*s.run_seed) + "; refusing to resume");
  return {std::move(s), hashes};
}

void RunDirectory::cut_back_to(const RunState& s, const ExperimentConfig& cfg) const {
  // generations.csv: the rows the checkpoint counts, each a generation of a stage in order
  const fs::path gens = file(kGenerations);
  const std::string gens_header = header(kGenerationFields);
  const auto rows = read_csv(gens, gens_header, s.generation_rows,
                             "one per generation up to the checkpoint");
  const int stages = std::min(s.stage + 1, static_cast<int>(cfg.stages.size()));
  std::vector<std::pair<long long, std::string>> pruned;  // (generation, row) expected in pruning.csv
  long long last_generation = -1, last_evaluations = 0;
  int stage = 0;
  for (long long j = 0; j < s.generation_rows; ++j) {
    const Row r(gens, static_cast<int>(j) + 2, rows[static_cast<std::size_t>(j)],
                kGenerationFields.data(), kGenerationFields.size());
    const long long g = r.integer(0, last_generation + 1, s.generation - 1);
    while (stage < stages && r.text(1) != cfg.stages[static_cast<std::size_t>(stage)].name) ++stage;
    if (stage >= stages)
      r.bad(1, "a stage of the config up to the checkpoint's, in order");
    const StageConfig& st = cfg.stages[static_cast<std::size_t>(stage)];
    const long long sg = r.integer(2, 0, st.generations - 1);
    r.number(3, true);
    r.number(4, true);
    r.number(5, false);
    r.number(6, true);
    last_evaluations = r.integer(7, last_evaluations, s.evaluations);
    r.number(8, true);
    const long long connections = r.integer(9, 0, 1'000'000);
    r.number(10, true);
    if (st.prune) {
      CsvRow p;
      pruned.emplace_back(g, p.add(g).add(sg).add(connections).take());
      pruned.back().second.pop_back();  // the line break
      pruned.back().second += "," + r.text(10);
    }
    last_generation = g;
  }
  // pruning.csv: one row per generation of a pruning stage up to the checkpoint, matching
  // generations.csv's
  const fs::path prune = file(kPruning);
  const std::string prune_header = header(kPruningFields);
  const auto prows = read_csv(prune, prune_header, static_cast<long long>(pruned.size()),
                              "one per generation of a pruning stage up to the checkpoint");
  const auto& layout = experiment_layout(cfg);
  for (std::size_t k = 0; k < pruned.size(); ++k) {
    const Row r(prune, static_cast<int>(k) + 2, prows[k], kPruningFields.data(),
                kPruningFields.size());
    r.integer(0, pruned[k].first, pruned[k].first);
    const auto f = split(pruned[k].second);  // generation, stage_generation, connections, mean
    r.expect_text(1, f[1], "the stage generation of generation " + f[0] + " in generations.csv");
    r.expect_text(2, f[2], "the elite connections of generation " + f[0] + " in generations.csv");
    r.integer(3, 0, std::stoll(f[2]));
    r.expect_text(4, f[3], "the mean connections of generation " + f[0] + " in generations.csv");
    // the elite's mask: per network a string of 0/1 in input order, networks separated by |
    const std::string& bits = r.text(5);
    std::size_t width = static_cast<std::size_t>(layout.num_inputs());
    bool ok = bits.size() == static_cast<std::size_t>(layout.num_networks()) * (width + 1) - 1;
    long long ones = 0;
    for (std::size_t i = 0; ok && i < bits.size(); ++i) {
      const bool separator = (i + 1) % (width + 1) == 0;
      ok = separator ? bits[i] == '|' : bits[i] == '0' || bits[i] == '1';
      ones += bits[i] == '1';
    }
    if (!ok || ones != std::stoll(f[2]))
      r.bad(5, std::to_string(layout.num_networks()) + " strings of " + std::to_string(width) +
                   " 0/1 separated by | with " + f[2] + " ones");
  }
  // rows written after the checkpoint are written again
  write_rows(gens, gens_header, rows, static_cast<std::size_t>(s.generation_rows));
  write_rows(prune, prune_header, prows, pruned.size());
}

void RunDirectory::remove_stale_temporaries(
    const std::function<void(const std::string&)>& say) const {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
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

std::vector<TrialOutcome> RunDirectory::read_final(const std::string& stage, int n,
                                                   std::uint64_t seed) const {
  static constexpr const char* kFields[] = {
      "trial", "seed", "fitness_m", "fell", "end_reason", "cmt", "speed_mps", "step_length_m",
      "double_stance_pct", "heel_strikes", "torque_cost_Nms", "sim_time_s"};
  const fs::path f = file(final_name(stage, ""));
  const std::string why = "the winner of stage '" + stage + "' on its final terrains";
  const auto rows = read_csv(f, trial::trials_csv_header(), n, why);
  if (static_cast<long long>(rows.size()) != n)
    throw InputError(f.string(), 0, "", std::to_string(n) + " rows (" + why + ")",
                     std::to_string(rows.size()) + "; refusing to resume");
  std::vector<TrialOutcome> out;
  for (int j = 0; j < n; ++j) {
    const Row r(f, j + 2, rows[static_cast<std::size_t>(j)], kFields, std::size(kFields));
    r.integer(0, j, j);
    r.expect_text(1, std::to_string(seed), "the run seed");
    TrialOutcome o;
    o.fitness_m = r.number(2, true);
    o.fell = r.integer(3, 0, 1) == 1;
    bool known = false;
    for (const auto& [reason, name] : enum_names(trial::EndReason{}))
      if (reason != trial::EndReason::none && r.text(4) == name) {
        o.reason = reason;
        known = true;
      }
    if (!known) r.bad(4, "the end reason of a trial (" + enum_choices<trial::EndReason>() + ")");
    o.cmt = r.number(5, false);
    o.mean_speed_mps = r.number(6, false);
    o.step_length_m = r.number(7, false);
    o.double_stance_pct = r.number(8, false);
    o.heel_strikes = static_cast<int>(r.integer(9, 0, 1'000'000'000));
    o.torque_cost_Nms = r.number(10, true);
    o.sim_time_s = r.number(11, true);
    out.push_back(o);
  }
  return out;
}

std::string RunDirectory::checkpoint_hint(const ExperimentConfig& cfg) const {
  std::string text;
  const auto at = read_text_file(file(kCheckpoint).string(), text)
                      ? checkpoint_position(text)
                      : std::optional<CheckpointPosition>{};
  if (!at) return "no checkpoint was written in " + dir_.string() + " yet; start the run again";
  const std::string stage =
      at->stage < cfg.stages.size() ? "'" + cfg.stages[at->stage].name + "'" : "(all done)";
  return "nothing checkpointed is lost: the last checkpoint, " + file(kCheckpoint).string() +
         ", is at run generation " + at->generation + " (stage " + stage + ", stage generation " +
         at->stage_generation + "); continue with `lrwalk evolve --resume " + dir_.string() +
         "` (any -np)";
}

// ---- during the run -----------------------------------------------------------------------------

void RunDirectory::write_checkpoint(const RunState& s, const ConfigHashes& hashes) const {
  write_file_atomic(file(kCheckpoint).string(), checkpoint_text(s, hashes));
}

void RunDirectory::append_generation(const GenerationRecord& r) const {
  CsvRow row;
  row.add(r.generation).add(r.stage).add(r.stage_generation).add(r.max_fitness)
      .add(r.mean_fitness).add(r.sd_fitness).add(r.fall_pct).add(r.evaluations).add(r.wall_s)
      .add(r.elite_connections).add(r.mean_connections);
  append(file(kGenerations), row.take());
}

void RunDirectory::append_pruning(const GenerationRecord& r, const Genotype& elite) const {
  CsvRow row;
  append(file(kPruning), row.add(r.generation).add(r.stage_generation).add(r.elite_connections)
                             .add(elite.mask.count_nonlocal(elite.layout))
                             .add(r.mean_connections).add(mask_bits(elite.mask)).take());
}

// The candidates of a stage's tournament, kept so that `lrwalk tournament` can re-run it.
void RunDirectory::write_elites(const std::string& stage, const Elites& el) const {
  YAML::Emitter e;
  e << YAML::Comment("tournament candidates: the best of each of the stage's last generations");
  e << YAML::BeginSeq;
  for (std::size_t i = 0; i < el.genotypes.size(); ++i)
    e << YAML::BeginMap << YAML::Key << "generation" << YAML::Value << el.generations[i]
      << YAML::Key << "genotype" << YAML::Value << YAML::Literal
      << control::genotype_to_yaml(el.genotypes[i]) << YAML::EndMap;
  e << YAML::EndSeq;
  write_file_atomic(file(elites_name(stage)).string(), std::string(e.c_str()) + "\n");
}

Elites RunDirectory::read_elites(const std::string& stage) const {
  const fs::path path = file(elites_name(stage));
  if (!fs::exists(path)) throw InputError(path.string() + ": no tournament candidates to re-run");
  Elites el;
  try {
    const YAML::Node n = YAML::LoadFile(path.string());
    for (const auto& x : n) {
      el.generations.push_back(x["generation"].as<long long>());
      el.genotypes.push_back(walker::parse_genotype(x["genotype"].as<std::string>(), path.string()));
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ": unreadable (" + e.msg + ")");
  }
  return el;
}

void RunDirectory::write_tournament(const std::string& stage, const std::string& suffix,
                                    const std::vector<TournamentRow>& rows) const {
  std::string csv = "candidate,generation,mean_fitness_m,sd_fitness_m,fall_pct\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    CsvRow row;
    csv += row.add(static_cast<int>(k)).add(rows[k].generation).add(rows[k].mean_fitness_m)
               .add(rows[k].sd_fitness_m).add(rows[k].fall_pct).take();
  }
  write_file_atomic(file(tournament_name(stage, suffix)).string(), csv);
}

void RunDirectory::write_final(const std::string& stage, const std::string& suffix,
                               std::uint64_t seed, const std::vector<TrialOutcome>& outcomes) const {
  std::string csv = trial::trials_csv_header();
  for (std::size_t j = 0; j < outcomes.size(); ++j)
    csv += trial::trials_csv_row(static_cast<int>(j), seed, outcomes[j]);
  write_file_atomic(file(final_name(stage, suffix)).string(), csv);
}

void RunDirectory::write_best(const std::string& stage, const std::string& suffix,
                              const Genotype& winner) const {
  control::save_genotype(winner, file(best_name(stage, suffix)).string());
}

void RunDirectory::write_summary(const std::vector<StageResult>& results,
                                 std::uint64_t seed) const {
  std::ostringstream o;
  o << "# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains\n";
  o << "seed: " << seed << "\nstages:\n";
  for (const auto& r : results) {
    const trial::TrialSummary s = trial::summarise(r.final_outcomes);
    o << "  " << r.name << ":\n"
      << "    winner: " << best_name(r.name, "") << "\n"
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
  write_file_atomic(file(kSummary).string(), o.str());
}

std::string RunDirectory::summary_for_user() const {
  std::ifstream in(file(kSummary));
  if (!in) return "";
  // as `<dir>/summary.yaml`, the directory as the user gave it
  std::string out = "\n== " + dir_.string() + "/" + kSummary + "\n";
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out + "files: " + dir_.string() + " (config.yaml, generations.csv, best_<stage>.yaml, " +
         "tournament_<stage>.csv, final_<stage>.csv, summary.yaml)\n";
}

}  // namespace lrwalk::evolve
