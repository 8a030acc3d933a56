// Test fixtures shared by the evolution tests (strategy, population, pruning, experiment,
// checkpoint, run_directory, tournament, cmd_evolve): a tiny LPD -> FIL -> prune -> post pipeline,
// its scratch directory, runs with stop / crash hooks, the uninterrupted reference run, copies of
// stopped runs, and CSV / checkpoint editing.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/evolve/population.hpp"
#include "lrwalk/evolve/pruning.hpp"
#include "lrwalk/evolve/strategy.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve::test {

namespace fs = std::filesystem;
using control::ConnectionMask;
using control::Genotype;

inline const control::ChannelLayout& L() { return trial::sensor_layout(); }
constexpr int kNets = 6, kInputs = 16;

inline std::string text(const Genotype& g) { return control::genotype_to_yaml(g); }

// lpd 3 generations, fil 3, prune at most 4 (from run generation 6: an even generation, so with
// checkpoint_every 2 its rows are written before any checkpoint), post 2.
constexpr const char* kTinyConfig = R"(# evolve_test: a tiny LPD -> FIL -> prune -> post pipeline
seed: 3
threads: 1
checkpoint_every: 2
trial:
  terrain: {preset: paper2d, length: 20}
  time_cap: 3
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 3
    torque_budget: 3000
    strategy: {population: 12, sigma: 0.05}
    tournament: {elites: 3, terrains: 2, final_terrains: 5}
  - name: fil
    mask: fil
    init: bootstrap
    generations: 3
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    tournament: {elites: 3, terrains: 2, final_terrains: 5}
  - name: prune
    init: carry
    generations: 4
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    prune: {every: 1, recent: 2, reference: 2}
    tournament: {elites: 2, terrains: 2, final_terrains: 5}
  - name: post
    init: carry
    generations: 2
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    tournament: {elites: 2, terrains: 2, final_terrains: 5}
)";
constexpr std::uint64_t kSeed = 3;

inline fs::path scratch_path() {
  return fs::temp_directory_path() / ("lrwalk_evolve_test_" + std::to_string(::getpid()));
}
inline const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = scratch_path();
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "tiny.yaml") << kTinyConfig;
    return d;
  }();
  return dir;
}
// the run directories are removed at the end unless a test failed (then they are kept to look at)
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(scratch_path());
  }
};
[[maybe_unused]] inline ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = scratch() / name;
  fs::remove_all(d);
  return d;
}
inline std::string tiny_path() { return (scratch() / "tiny.yaml").string(); }
inline ExperimentConfig tiny_config(const std::vector<std::string>& overrides = {}) {
  return load_experiment_config(tiny_path(), overrides);
}

inline std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
inline std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) c.push_back(x);
  return c;
}

// Every output file of a run directory; generations.csv without its wall_s column.
inline std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == "generations.csv") {
      std::string t;
      for (const auto& l : lines(e.path())) {
        auto c = fields(l);
        EXPECT_GE(c.size(), 9u);
        if (c.size() > 8) c.erase(c.begin() + 8);  // wall_s
        for (std::size_t k = 0; k < c.size(); ++k) t += (k ? "," : "") + c[k];
        t += "\n";
      }
      m[name] = t;
    } else {
      m[name] = read(e.path());
    }
  }
  return m;
}
inline void expect_same_outputs(const fs::path& expected, const fs::path& actual) {
  const auto a = outputs(expected), b = outputs(actual);
  std::vector<std::string> na, nb;
  for (const auto& [k, v] : a) na.push_back(k);
  for (const auto& [k, v] : b) nb.push_back(k);
  EXPECT_EQ(na, nb) << "the same files in " << expected << " and " << actual;
  for (const auto& [k, v] : a)
    if (b.count(k)) {
      EXPECT_EQ(v, b.at(k)) << k << " differs between " << expected << " and " << actual;
    }
}

// Runs (or resumes) the tiny experiment; stop_when sets the stop flag after a generation,
// crash_when throws from the progress callback (a process killed between two checkpoints).
struct RunHooks {
  std::function<bool(const GenerationRecord&)> stop_when;
  std::function<bool(const GenerationRecord&)> crash_when;
  std::vector<std::string>* messages = nullptr;
};
struct SimulatedCrash : std::runtime_error {
  SimulatedCrash() : std::runtime_error("simulated crash") {}
};
inline bool run(const ExperimentConfig& cfg, const fs::path& dir, bool resume, int threads,
         const RunHooks& hooks = {}) {
  auto ev = threads == 0 ? parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial))
                         : parallel::make_openmp_evaluator(trial::make_trial2d_runner(cfg.trial), threads);
  std::atomic<bool> stop{false};
  Progress p;
  p.generation = [&](const GenerationRecord& r, double, const Eta&) {
    if (hooks.stop_when && hooks.stop_when(r)) stop = true;
    if (hooks.crash_when && hooks.crash_when(r)) throw SimulatedCrash();
  };
  if (hooks.messages) p.message = [&](const std::string& m) { hooks.messages->push_back(m); };
  return run_experiment(cfg, kSeed, dir.string(), *ev, resume, p, &stop);
}

// The uninterrupted serial run everything else is compared with (run once).
inline const fs::path& reference_run() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("reference");
    EXPECT_TRUE(run(tiny_config(), d, false, 0));
    return d;
  }();
  return dir;
}

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<int>(it - header.begin());
  }
};
inline CsvTable csv(const fs::path& p) {
  CsvTable t;
  const auto ls = lines(p);
  if (ls.empty()) return t;
  t.header = fields(ls[0]);
  for (std::size_t k = 1; k < ls.size(); ++k) t.rows.push_back(fields(ls[k]));
  return t;
}

inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

// A copy, named `name`, of a run stopped after generation `stage_generation` of `stage` (each
// made once).
inline fs::path stopped_run(const std::string& stage, int stage_generation, const std::string& name) {
  static std::map<std::string, fs::path> made;
  const std::string key = stage + "_" + std::to_string(stage_generation);
  if (!made.count(key)) {
    const fs::path d = fresh_dir("stopped_in_" + key);
    RunHooks hooks;
    hooks.stop_when = [&](const GenerationRecord& r) {
      return r.stage == stage && r.stage_generation == stage_generation;
    };
    EXPECT_FALSE(run(tiny_config(), d, false, 1, hooks));
    made[key] = d;
  }
  const fs::path dir = fresh_dir(name);
  fs::copy(made[key], dir);
  return dir;
}
// A run stopped in the fil stage (lpd done: best_lpd.yaml, final_lpd.csv), to be resumed.
inline fs::path stopped_in_fil(const std::string& name) { return stopped_run("fil", 1, name); }
// A run stopped in the pruning stage after two of its generations (pruning.csv has two rows).
inline fs::path stopped_in_prune(const std::string& name) { return stopped_run("prune", 1, name); }

// The checkpoint with `edit` applied to its YAML and the checksum made right again (what the
// checksum cannot catch: an edited or foreign checkpoint).
inline void edit_checkpoint(const fs::path& dir, const std::function<void(YAML::Node&)>& edit) {
  const std::string text = read(dir / "checkpoint.yaml");
  YAML::Node n = YAML::Load(text.substr(0, text.rfind("checksum: ")));
  edit(n);
  YAML::Emitter e;
  e << n;
  const std::string body = std::string(e.c_str()) + "\n";
  std::ofstream(dir / "checkpoint.yaml", std::ios::trunc) << body << "checksum: " << hex(fnv1a(body)) << "\n";
}

inline void write_lines(const fs::path& p, const std::vector<std::string>& ls) {
  std::ofstream out(p, std::ios::trunc);
  for (const auto& x : ls) out << x << "\n";
}
// Replaces field `col` of data row `row` (0-based, after the header) of a CSV file.
inline void edit_csv_field(const fs::path& p, std::size_t row, std::size_t col, const std::string& value) {
  auto ls = lines(p);
  auto c = fields(ls.at(row + 1));
  c.at(col) = value;
  std::string l;
  for (std::size_t k = 0; k < c.size(); ++k) l += (k ? "," : "") + c[k];
  ls[row + 1] = l;
  write_lines(p, ls);
}


}  // namespace lrwalk::evolve::test
