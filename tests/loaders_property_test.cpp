// A property test of the loaders: every shipped config, genotype, mask, model, terrain preset and
// the survival table, and the checkpoint of a small run directory, mutated thousands of times
// (lines deleted, duplicated, moved; values replaced by other types and numeric extremes; random
// bytes; truncation; indentation), either loads or fails with an InputError (exit 2 in the tool)
// carrying a message. Any other exception (exit 1, "internal error") fails the test, and a crash
// or hang fails it under ctest. Most mutated checkpoints get their checksum recomputed, so that
// the semantic checks behind it are reached and a resume that passes them runs to the end.
// In-process for speed; a smaller sample goes through the binary to check the exit codes
// themselves.

#include <atomic>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/walker/walker.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/evolve/rsil.hpp"
#include "lrwalk/model2d/params.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/model3d/params.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/sim/simulation.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/trial3d/sensors.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk_binary.hpp"
#include "temp_dir.hpp"

namespace lrwalk {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = LRWALK_SOURCE_DIR;

// A shipped file and the loader that reads its kind.
struct Subject {
  std::string file;  // relative to the source tree
  std::function<void(const std::string&)> load;
};

std::vector<Subject> subjects() {
  const auto experiment = [](const std::string& p) { (void)evolve::load_experiment_config(p); };
  const auto genotype = [](const std::string& p) { (void)walker::load_genotype(p); };
  const auto preset2d = [](const std::string& p) { (void)terrain::load_terrain_preset(p); };
  const auto preset3d = [](const std::string& p) { (void)terrain::load_heightfield_preset(p); };
  const auto simulation = [](const std::string& p) { (void)sim::load_simulation_config(p); };
  return {
      {"configs/quickstart.yaml", experiment},
      {"configs/paper2d/pipeline.yaml", experiment},
      {"configs/paper2d/pipeline_both.yaml", experiment},
      {"configs/paper2d/rsil.yaml", experiment},
      {"configs/paper3d/quick.yaml", experiment},
      {"configs/paper3d/medium.yaml", experiment},
      {"configs/paper3d/pipeline.yaml", experiment},
      {"configs/simulate/standing.yaml", simulation},
      {"configs/simulate/free_flight.yaml", simulation},
      {"configs/simulate/fall_on_rough.yaml", simulation},
      {"configs/trial/paper2d_lpd.yaml", [](const std::string& p) { (void)trial::load_trial_config(p); }},
      {"configs/trial/paper2d_fil.yaml", [](const std::string& p) { (void)trial::load_trial_config(p); }},
      {"configs/trial/paper3d.yaml", [](const std::string& p) { (void)trial3d::load_trial3d_config(p); }},
      {"configs/genotypes/stand_lpd.yaml", genotype},
      {"configs/genotypes/step_lpd.yaml", genotype},
      {"configs/genotypes/flame_lpd.yaml", genotype},
      {"configs/masks/paper_rsil.yaml",
       [](const std::string& p) { (void)control::load_mask(p, trial::sensor_layout()); }},
      {"configs/masks/paper_sil3d.yaml",
       [](const std::string& p) { (void)control::load_mask(p, trial3d::sensor_layout()); }},
      {"configs/models/human2d.yaml",
       [](const std::string& p) { (void)read_config<model2d::Human2dParams>(load_yaml_file(p)); }},
      {"configs/models/flame.yaml", [](const std::string& p) { (void)model3d::load_flame_params(p); }},
      {"terrain/flat.yaml", preset2d},
      {"terrain/paper2d.yaml", preset2d},
      {"terrain/slightly_rough.yaml", preset3d},
      {"terrain/tournament_3d.yaml", preset3d},
      {"terrain/rough_max.yaml", preset3d},
      {"docs/paper-results.yaml",
       [](const std::string& p) { (void)evolve::read_survival_table(p, trial::sensor_layout()); }},
  };
}

std::string read_all(const fs::path& p) {
  std::string text;
  if (!read_text_file(p.string(), text)) ADD_FAILURE() << "cannot read " << p;
  return text;
}

// `text` as the new content of p: the old file is removed first, since rewriting a file in place
// (truncating it) makes ext4 flush it to disk on close, which would dominate the test's time.
void write_fresh(const fs::path& p, const std::string& text) {
  fs::remove(p);
  std::ofstream(p, std::ios::binary) << text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Values of other types and numeric extremes put in place of a value.
const std::vector<std::string> kValues = {
    "",      "~",        "[1, 2]", "{a: 1}",   "abc",   "-1",   "0",     "1e308", "-1e308",
    "nan",   ".inf",     "-.inf",  "1e-320",   "2.5",   "true", "'x'",   "[]",    "{}",
    "9223372036854775808", "-9223372036854775809", "18446744073709551616", "1e9", "-0",
    "&a 1",  "*a",       "[[1]]",  "2147483648", "[1, [2, {b: c}]]", "\"\\u0000\"", "0x10"};

// One random mutation of a YAML text (deterministic for a given generator state).
std::string mutate(const std::string& text, std::mt19937_64& rng, std::string& what) {
  auto lines = split_lines(text);
  const auto pick = [&](std::size_t n) {
    return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
  };
  if (lines.empty()) lines.push_back("");
  const std::size_t i = pick(lines.size());
  switch (pick(8)) {
    case 0:
      what = "delete line " + std::to_string(i + 1);
      lines.erase(lines.begin() + static_cast<long>(i));
      return join_lines(lines);
    case 1:
      what = "duplicate line " + std::to_string(i + 1);
      lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
      return join_lines(lines);
    case 2: {
      const std::size_t j = pick(lines.size());
      what = "copy line " + std::to_string(i + 1) + " before line " + std::to_string(j + 1);
      lines.insert(lines.begin() + static_cast<long>(j), lines[i]);
      return join_lines(lines);
    }
    case 3: {
      // the value after a key, or an element of a flow list
      const std::string& v = kValues[pick(kValues.size())];
      std::string& l = lines[i];
      const auto colon = l.find(": ");
      const auto comma = l.find(", ");
      const auto at = colon != std::string::npos ? colon + 2 : comma != std::string::npos ? comma + 2 : 0;
      const auto end = l.find_first_of(",}]#", at);
      what = "line " + std::to_string(i + 1) + ": value -> '" + v + "'";
      l = l.substr(0, at) + v + (end == std::string::npos ? "" : l.substr(end));
      return join_lines(lines);
    }
    case 4: {
      std::string s = text;
      const std::size_t k = 1 + pick(8);
      what = std::to_string(k) + " random bytes";
      for (std::size_t n = 0; n < k && !s.empty(); ++n)
        s[pick(s.size())] = static_cast<char>(pick(256));
      return s;
    }
    case 5: {
      const std::size_t at = pick(text.size() + 1);
      what = "truncate at byte " + std::to_string(at);
      return text.substr(0, at);
    }
    case 6:
      what = "indent line " + std::to_string(i + 1);
      if (lines[i].rfind("  ", 0) == 0 && pick(2)) lines[i] = lines[i].substr(2);
      else lines[i] = "  " + lines[i];
      return join_lines(lines);
    default: {
      // a key renamed: unknown keys, and keys of the other model's configs
      static const std::vector<std::string> keys = {"trial3d", "trial", "stages", "model", "walk",
                                                    "seed", "terrain", "mask", "kind", "x"};
      std::string& l = lines[i];
      const auto colon = l.find(':');
      const auto first = l.find_first_not_of(" -");
      const std::string& k = keys[pick(keys.size())];
      what = "line " + std::to_string(i + 1) + ": key -> '" + k + "'";
      if (colon != std::string::npos && first != std::string::npos && first < colon)
        l = l.substr(0, first) + k + l.substr(colon);
      return join_lines(lines);
    }
  }
}

// The property, one subject: every mutation loads or throws an InputError with a message.
void check_subject(const Subject& s, int mutations, std::uint64_t seed, const fs::path& dir) {
  const std::string original = read_all(kSource / s.file);
  // the mutated copy sits where the original does in a copy of the tree (relative paths inside
  // resolve alike)
  const fs::path copy = dir / s.file;
  fs::create_directories(copy.parent_path());
  std::mt19937_64 rng(seed);
  int loaded = 0, refused = 0;
  for (int m = 0; m < mutations; ++m) {
    std::string what, then;
    std::string text = mutate(original, rng, what);
    if (m % 3 == 2) {  // some get two
      text = mutate(text, rng, then);
      what += ", then " + then;
    }
    write_fresh(copy, text);
    try {
      s.load(copy.string());
      ++loaded;
    } catch (const InputError& e) {
      ++refused;
      if (std::string(e.what()).empty()) ADD_FAILURE() << s.file << " (" << what << "): empty message";
    } catch (const std::exception& e) {
      ADD_FAILURE() << s.file << " (" << what << "): not an InputError but " << typeid(e).name()
                    << ": " << e.what() << "\n--- text:\n" << text;
    }
  }
  write_fresh(copy, original);  // other subjects may read this file
  // the property says little unless both outcomes occur
  EXPECT_GT(refused, mutations / 10) << s.file;
  ::testing::Test::RecordProperty(fs::path(s.file).stem().string() + "_loaded", loaded);
}

TEST(LoadersProperty, EveryMutationOfEveryShippedFileLoadsOrIsAnInputError) {
  const test_util::TempDir dir("lrwalk_loaders", "property");
  fs::copy(kSource / "configs", dir.path() / "configs", fs::copy_options::recursive);
  std::uint64_t seed = 1;
  for (const auto& s : subjects()) {
    SCOPED_TRACE(s.file);
    check_subject(s, 300, seed++, dir.path());
  }
}

// Through the binary: exit 0 or 2 (with "error:" on stderr), never 1, a signal or a hang.
TEST(LoadersProperty, TheBinaryAnswersMutatedInputsWithExitZeroOrTwo) {
  const test_util::TempDir dir("lrwalk_loaders", "binary");
  struct Case {
    std::string file, command;  // command with {} for the mutated file
  };
  const std::string out = (dir.path() / "out.csv").string();
  const std::vector<Case> cases = {
      {"configs/genotypes/stand_lpd.yaml",
       "eval {} --terrains 1 --seed 1 --set time_cap=0.05 --out " + out},
      {"configs/trial/paper2d_lpd.yaml",
       "eval " + (kSource / "configs/genotypes/stand_lpd.yaml").string() +
           " -c {} --terrains 1 --seed 1 --set time_cap=0.05 --out " + out},
      {"configs/simulate/standing.yaml", "simulate {} --set duration=0.01 --quiet --out " + out},
      {"terrain/paper2d.yaml", "terrain {} --seed 1 --length 5"},
  };
  std::mt19937_64 rng(99);
  for (const auto& c : cases) {
    const std::string original = read_all(kSource / c.file);
    const fs::path copy = dir.path() / fs::path(c.file).filename();
    for (int m = 0; m < 12; ++m) {
      std::string what;
      const std::string text = mutate(original, rng, what);
      write_fresh(copy, text);
      std::string cmd = c.command;
      cmd.replace(cmd.find("{}"), 2, copy.string());
      const auto [rc, printed] = test_util::run_lrwalk(cmd, "timeout 10");
      ASSERT_NE(rc, -1) << cmd << " (" << what << "): killed by a signal";
      EXPECT_TRUE(rc == 0 || rc == 2) << c.file << " (" << what << "): exit " << rc << "\n" << printed;
      if (rc == 2) {
        EXPECT_NE(printed.find("error"), std::string::npos) << printed;
      }
    }
  }
}

// ---- the checkpoint of a run directory ------------------------------------------------------------

// Three short stages (pd init, bootstrap, carry) on tiny populations: a resume that passes the
// checks runs the rest in well under a second.
constexpr const char* kRunConfig = R"(seed: 5
threads: 1
checkpoint_every: 1
trial:
  terrain: {preset: paper2d, length: 5}
  time_cap: 0.4
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 2
    torque_budget: 3000
    strategy: {population: 4, sigma: 0.05}
    tournament: {elites: 2, terrains: 1, final_terrains: 1}
  - name: fil
    mask: fil
    init: bootstrap
    generations: 2
    torque_budget: 1000
    strategy: {population: 4, sigma: 0.005}
    tournament: {elites: 2, terrains: 1, final_terrains: 1}
  - name: post
    init: carry
    generations: 2
    torque_budget: 1000
    strategy: {population: 4, sigma: 0.005}
    tournament: {elites: 1, terrains: 1, final_terrains: 1}
)";

// Runs or resumes the run directory `dir` (its config: `config`, or dir/config.yaml on resume),
// stopping cleanly after the generation `stop_after` of the run when it is >= 0.
bool run_dir(const fs::path& dir, const std::string& config, bool resume, long long stop_after = -1) {
  const evolve::ExperimentConfig cfg = evolve::load_experiment_config(config);
  auto ev = parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial));
  std::atomic<bool> stop{false};
  evolve::Progress progress;
  progress.generation = [&](const evolve::GenerationRecord& r, double, const evolve::Eta&) {
    if (stop_after >= 0 && r.generation >= stop_after) stop = true;
  };
  return evolve::run_experiment(cfg, 5, dir.string(), *ev, resume, progress, &stop);
}

// A run directory stopped after run generation `stop_after` (1: in lpd, 3: in fil), and one run
// to the end (whose checkpoint a resume only checks).
fs::path stopped_run(const fs::path& root, long long stop_after) {
  const fs::path dir = root / ("stopped_" + std::to_string(stop_after));
  if (!fs::exists(root / "run.yaml")) std::ofstream(root / "run.yaml") << kRunConfig;
  EXPECT_EQ(run_dir(dir, (root / "run.yaml").string(), false, stop_after), stop_after < 0);
  return dir;
}

// checkpoint.yaml of `dir` mutated; most mutations get a recomputed checksum.
std::string mutated_checkpoint(const std::string& original, std::mt19937_64& rng, std::string& what) {
  const auto pos = original.rfind("checksum: ");
  const std::string body = original.substr(0, pos);
  switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
    case 0:  // anywhere, the checksum line included
      return mutate(original, rng, what);
    case 1: {  // the body, under the old checksum
      std::string text = mutate(body, rng, what);
      what += " (old checksum)";
      return text + original.substr(pos);
    }
    case 2:
    case 3: {  // a top-level value (stage, generations, counts, lists), re-summed
      auto lines = split_lines(body);
      std::vector<std::size_t> top;
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (!lines[k].empty() && lines[k][0] != ' ' && lines[k].find(": ") != std::string::npos)
          top.push_back(k);
      std::string& l = lines[top[std::uniform_int_distribution<std::size_t>(0, top.size() - 1)(rng)]];
      static const std::vector<std::string> small = {"-1", "0", "1", "2", "3", "4", "5", "6", "7", "100"};
      const auto& pool = std::uniform_int_distribution<int>(0, 1)(rng) ? small : kValues;
      const std::string& v = pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng)];
      what = "'" + l + "' -> value '" + v + "' (checksum recomputed)";
      l = l.substr(0, l.find(": ") + 2) + v;
      const std::string text = join_lines(lines);
      return text + "checksum: " + hex(fnv1a(text)) + "\n";
    }
    default: {  // the body, re-summed: what the semantic checks must catch
      std::string text = mutate(body, rng, what);
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        std::string then;
        text = mutate(text, rng, then);
        what += ", then " + then;
      }
      what += " (checksum recomputed)";
      return text + "checksum: " + hex(fnv1a(text)) + "\n";
    }
  }
}

TEST(LoadersProperty, EveryMutationOfACheckpointResumesOrIsAnInputError) {
  const test_util::TempDir root("lrwalk_loaders", "checkpoint");
  std::mt19937_64 rng(7);
  int resumed = 0, refused = 0, by_checksum = 0;
  for (const long long stop_after : {1LL, 3LL, -1LL}) {
    const fs::path stopped = stopped_run(root.path(), stop_after);
    const std::string original = read_all(stopped / "checkpoint.yaml");
    const fs::path dir = root.path() / "resumed";
    for (int m = 0; m < 100; ++m) {
      fs::remove_all(dir);
      fs::copy(stopped, dir, fs::copy_options::recursive);
      std::string what;
      const std::string text = mutated_checkpoint(original, rng, what);
      write_fresh(dir / "checkpoint.yaml", text);
      try {
        EXPECT_TRUE(run_dir(dir, (dir / "config.yaml").string(), true)) << what;
        ++resumed;
      } catch (const InputError& e) {
        ++refused;
        const std::string msg = e.what();
        if (msg.empty()) ADD_FAILURE() << what << ": empty message";
        if (msg.find("checksum") != std::string::npos) ++by_checksum;
        if (std::getenv("LRWALK_PROPERTY_VERBOSE")) std::cerr << what << " -> " << msg << "\n";
      } catch (const std::exception& e) {
        ADD_FAILURE() << "stopped after " << stop_after << " (" << what << "): not an InputError but "
                      << typeid(e).name() << ": " << e.what() << "\n--- checkpoint:\n" << text;
      }
    }
  }
  // both outcomes occur, and most refusals are not the checksum's
  EXPECT_GT(resumed, 10);
  EXPECT_GT(refused, 100);
  EXPECT_LT(by_checksum, refused / 2);
}

// Through the binary: `evolve --resume` on a mutated, re-summed checkpoint exits 0 or 2.
TEST(LoadersProperty, TheBinaryResumesAMutatedCheckpointOrExitsTwo) {
  const test_util::TempDir root("lrwalk_loaders", "checkpoint_binary");
  const fs::path stopped = stopped_run(root.path(), 3);
  const std::string original = read_all(stopped / "checkpoint.yaml");
  const fs::path dir = root.path() / "resumed";
  std::mt19937_64 rng(11);
  for (int m = 0; m < 12; ++m) {
    fs::remove_all(dir);
    fs::copy(stopped, dir, fs::copy_options::recursive);
    std::string what;
    const std::string text = mutated_checkpoint(original, rng, what);
    write_fresh(dir / "checkpoint.yaml", text);
    const auto [rc, printed] = test_util::run_lrwalk("evolve --resume " + dir.string(), "timeout 10");
    ASSERT_NE(rc, -1) << what << ": killed by a signal";
    EXPECT_TRUE(rc == 0 || rc == 2) << what << ": exit " << rc << "\n" << printed;
    if (rc == 2) {
      EXPECT_NE(printed.find("error"), std::string::npos) << printed;
    }
  }
}

}  // namespace
}  // namespace lrwalk
