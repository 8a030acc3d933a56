// The checkpoint (evolve/checkpoint): refused when corrupt, of another config, or not fitting the
// config after its checksum; the run seed is checkpoint data, and checkpoints without it resume.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;

TEST(EvolveRun, CorruptCheckpointIsRefused) {
  const fs::path dir = fresh_dir("corrupt");
  fs::copy(reference_run(), dir);
  const std::string good = read(dir / "checkpoint.yaml");
  // one byte of a weight in the population changed
  std::string bad = good;
  const auto pos = bad.find("walk:", bad.find("population:"));
  ASSERT_NE(pos, std::string::npos);
  const auto digit = bad.find_first_of("123456789", pos);
  bad[digit] = bad[digit] == '9' ? '8' : static_cast<char>(bad[digit] + 1);
  std::ofstream(dir / "checkpoint.yaml") << bad;
  const ExperimentConfig cfg = tiny_config();
  std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;
  EXPECT_EQ(read(dir / "generations.csv"), read(reference_run() / "generations.csv")) << "untouched";
  // cut short (no checksum line)
  std::ofstream(dir / "checkpoint.yaml") << good.substr(0, good.size() / 2);
  msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  // missing
  fs::remove(dir / "checkpoint.yaml");
  msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("cannot read checkpoint"), std::string::npos) << msg;
}

TEST(EvolveRun, CheckpointOfADifferentConfigIsRefused) {
  const fs::path dir = fresh_dir("other_config");
  fs::copy(reference_run(), dir);
  for (const std::string o : {"stages[3].generations=3", "seed=4", "trial.time_cap=2"}) {
    const ExperimentConfig other = tiny_config({o});
    const std::string msg = input_error_of([&] { run(other, dir, true, 1); });
    EXPECT_NE(msg.find("different config"), std::string::npos) << o << ": " << msg;
  }
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, ACheckpointIsCheckedAgainstTheConfigAfterItsChecksum) {
  const ExperimentConfig cfg = tiny_config();
  struct Case {
    const char* key;
    std::function<void(YAML::Node&)> edit;
  };
  const std::vector<Case> cases = {
      {"stage", [](YAML::Node& n) { n["stage"] = -1; }},
      {"stage", [](YAML::Node& n) { n["stage"] = 9; }},
      {"stage_generation", [](YAML::Node& n) { n["stage_generation"] = -5; }},
      {"generation", [](YAML::Node& n) { n["generation"] = -2; }},
      {"population", [](YAML::Node& n) { n["population"] = YAML::Node(YAML::NodeType::Sequence); }},
      {"population", [](YAML::Node& n) { n["population"].push_back(n["population"][0]); }},
      {"winners", [](YAML::Node& n) { n["winners"] = YAML::Node(YAML::NodeType::Map); }},
      {"winners", [](YAML::Node& n) { n["winners"]["post"] = n["winners"]["lpd"]; }},
      {"elite_generation", [](YAML::Node& n) { n["elite_generation"].push_back(0); }},
  };
  for (const auto& c : cases) {
    const fs::path dir = stopped_in_fil("semantic");
    const std::string before = read(dir / "generations.csv");
    edit_checkpoint(dir, c.edit);
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("checkpoint.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("key '" + std::string(c.key) + "'"), std::string::npos) << c.key << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << msg;
    EXPECT_EQ(read(dir / "generations.csv"), before) << "nothing changed";
  }
  // unedited it resumes to the uninterrupted results
  const fs::path dir = stopped_in_fil("semantic_ok");
  edit_checkpoint(dir, [](YAML::Node&) {});
  EXPECT_TRUE(run(cfg, dir, true, 1));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, TheRunSeedIsCheckpointDataAndCheckpointsWithoutItStillResume) {
  const ExperimentConfig cfg = tiny_config();
  const fs::path dir = stopped_in_fil("seed_in_checkpoint");
  EXPECT_EQ(YAML::LoadFile((dir / "checkpoint.yaml").string())["run_seed"].as<std::uint64_t>(), kSeed);
  EXPECT_EQ(RunDirectory(dir).run_seed(), kSeed);
  // a checkpoint of an earlier build has no run_seed: config.yaml's first line names it
  const fs::path old = stopped_in_fil("seed_in_config");
  edit_checkpoint(old, [](YAML::Node& n) { n.remove("run_seed"); });
  EXPECT_EQ(RunDirectory(old).run_seed(), kSeed);
  EXPECT_TRUE(run(cfg, old, true, 1));
  expect_same_outputs(reference_run(), old);
  // a checkpoint and a config.yaml that disagree, or a run resumed with another seed, are refused
  const fs::path other = stopped_in_fil("seed_other");
  edit_checkpoint(other, [](YAML::Node& n) { n["run_seed"] = 99; });
  std::string msg = input_error_of([&] { (void)RunDirectory(other).run_seed(); });
  EXPECT_NE(msg.find("config.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(99)"), std::string::npos) << msg;
  msg = input_error_of([&] { run(cfg, other, true, 1); });
  EXPECT_NE(msg.find("checkpoint.yaml: key 'run_seed'"), std::string::npos) << msg;
  // without either, nothing names the seed
  const fs::path none = stopped_in_fil("seed_none");
  edit_checkpoint(none, [](YAML::Node& n) { n.remove("run_seed"); });
  auto ls = lines(none / "config.yaml");
  ls[0] = "# resolved config";
  write_lines(none / "config.yaml", ls);
  msg = input_error_of([&] { (void)RunDirectory(none).run_seed(); });
  EXPECT_NE(msg.find("config.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run seed N"), std::string::npos) << msg;
}


}  // namespace
}  // namespace lrwalk::evolve
