// `lrwalk evolve`, `lrwalk tournament` and `lrwalk elite` through the binary (apps/cmd_evolve,
// apps/cmd_elite): the run directory, refusing to overwrite it, exit code 2 with file and line,
// --resume's rules, the elites of a run in progress.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/evolve/run_directory.hpp"
#include "lrwalk_binary.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;

// ---- the CLI ------------------------------------------------------------------------------------

using test_util::run_lrwalk;

TEST(EvolveCli, WritesTheRunDirectoryAndRefusesToOverwriteIt) {
  const fs::path dir = fresh_dir("cli_run");
  auto r = run_lrwalk("evolve " + tiny_path() + " --out " + dir.string() + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("summary.yaml"), std::string::npos) << r.output;
  // the same results as the library run with the config's seed
  expect_same_outputs(reference_run(), dir);

  r = run_lrwalk("evolve " + tiny_path() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  expect_same_outputs(reference_run(), dir);

  // resuming the finished run does nothing and succeeds
  r = run_lrwalk("evolve --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);

  r = run_lrwalk("evolve " + tiny_path() + " --out " + dir.string() + " --force --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveCli, ABadConfigKeyIsExitCode2WithFileAndLine) {
  std::string cfg = kTinyConfig;
  const std::string needle = "strategy: {population: 12, sigma: 0.005}";
  const auto pos = cfg.find(needle);  // the fil stage's strategy
  ASSERT_NE(pos, std::string::npos);
  cfg.replace(pos, needle.size(), "strategy: {population: 12, sigmaa: 0.005}");
  const int line = 1 + static_cast<int>(std::count(cfg.begin(), cfg.begin() + static_cast<long>(pos), '\n'));
  const fs::path bad = scratch() / "bad_key.yaml";
  std::ofstream(bad) << cfg;
  const fs::path dir = fresh_dir("cli_bad");
  const auto r = run_lrwalk("evolve " + bad.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":" + std::to_string(line)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sigmaa"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "checkpoint.yaml"));
  // and through --set
  const auto s = run_lrwalk("evolve " + tiny_path() + " --set 'stages[1].strategy.sigmaa=1' --out " + dir.string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
}

TEST(EvolveCli, ResumeTakesOnlyTheThreadsOverrideAndSaysWhenThereIsNoCheckpoint) {
  const fs::path dir = stopped_in_fil("cli_resume_set");
  auto r = run_lrwalk("evolve --resume " + dir.string() + " --set seed=4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set seed=4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("only threads"), std::string::npos) << r.output;
  r = run_lrwalk("evolve --resume " + dir.string() + " --set threads=-3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_lrwalk("evolve --resume " + dir.string() + " --set threads=2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);
  // killed before the first checkpoint
  fs::remove(dir / "checkpoint.yaml");
  r = run_lrwalk("evolve --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("before its first checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
}

TEST(EvolveCli, BadOptionsAndOutputPathsAreExitCode2NamingThem) {
  const fs::path file = scratch() / "a_file";
  std::ofstream(file) << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"evolve " + tiny_path() + " -j -4", "--threads"},
      {"evolve " + tiny_path() + " --out " + (file / "run").string(), "a_file"},
      {"evolve " + scratch().string(), "config"},
      {"tournament " + reference_run().string() + " --tournament-terrains 0", "--tournament-terrains"},
      {"tournament " + reference_run().string() + " --tournament-terrains 2000000000", "--tournament-terrains"},
      {"tournament " + reference_run().string() + " --terrains -1", "--terrains"},
      {"tournament " + reference_run().string() + " --seed -1", "--seed"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run_lrwalk(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
  }
}


TEST(EliteCli, WritesTheCheckpointsEliteOfAGenerationOfTheStageInProgress) {
  // the pruning stage keeps 2 elites and has run 3 generations
  const fs::path dir = stopped_run("prune", 2, "cli_elite");
  const RunDirectory run(dir);
  const ExperimentConfig cfg = run.load_config();
  const RunState s = run.read_checkpoint(cfg, write_config(cfg), run.run_seed()).first;
  ASSERT_FALSE(s.elites.empty());
  ASSERT_GT(s.elite_fitness.size(), s.elites.size());
  const std::string checkpoint_before = read(dir / "checkpoint.yaml");

  // the newest elite, to a file, byte for byte the checkpoint's genotype
  const fs::path out = scratch() / "cli_elite_newest.yaml";
  auto r = run_lrwalk("elite " + dir.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(out), text(s.elites.back()));
  EXPECT_NE(r.output.find("generation " + std::to_string(s.elite_generation.back())),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stage 'prune'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("roughness 1x"), std::string::npos) << r.output;
  // its fitness is the generation's best in generations.csv
  const auto rows = lines(dir / "generations.csv");
  const auto f = fields(rows.back());
  ASSERT_EQ(std::stoll(f[0]), s.elite_generation.back());
  char fitness[64];
  std::snprintf(fitness, sizeof fitness, "fitness %.2f m", std::stod(f[3]));
  EXPECT_NE(r.output.find(fitness), std::string::npos) << r.output << "\n" << rows.back();

  // a named generation, to standard output
  r = run_lrwalk("elite " + dir.string() + " --generation " + std::to_string(s.elite_generation.front()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(text(s.elites.front())), std::string::npos) << r.output;

  // a generation the checkpoint does not keep names the ones it does; the run is untouched
  r = run_lrwalk("elite " + dir.string() + " --generation 100000");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--generation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(std::to_string(s.elite_generation.back())), std::string::npos) << r.output;
  EXPECT_EQ(read(dir / "checkpoint.yaml"), checkpoint_before);

  // a finished run points at its winners' files; a directory without a checkpoint says so
  r = run_lrwalk("elite " + reference_run().string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("best_"), std::string::npos) << r.output;
  r = run_lrwalk("elite " + scratch().string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.yaml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lrwalk::evolve
