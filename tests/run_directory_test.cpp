// The run directory (evolve/run_directory): what resume reads back is checked row by row and
// field by field, stale temporaries go, and the committed run directories of docs/results/ read
// back unchanged.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;

TEST(EvolveRun, ResumeChecksTheRunDirectoryFilesAndRemovesStaleTemporaries) {
  const ExperimentConfig cfg = tiny_config();
  // generations.csv deleted, cut short, or without its header
  for (const std::string how : {"deleted", "short", "header"}) {
    const fs::path dir = stopped_in_fil("files_" + how);
    auto rows = lines(dir / "generations.csv");
    if (how == "deleted") fs::remove(dir / "generations.csv");
    if (how == "short") rows.resize(2);
    if (how == "header") rows.erase(rows.begin());
    if (how != "deleted") {
      std::ofstream out(dir / "generations.csv", std::ios::trunc);
      for (const auto& l : rows) out << l << "\n";
    }
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("generations.csv"), std::string::npos) << how << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << how << ": " << msg;
  }
  // final_lpd.csv deleted, short, or with a bad field
  for (const std::string how : {"deleted", "short", "field"}) {
    const fs::path dir = stopped_in_fil("final_" + how);
    auto rows = lines(dir / "final_lpd.csv");
    if (how == "deleted") fs::remove(dir / "final_lpd.csv");
    if (how == "short") rows.pop_back();
    if (how == "field") rows[2].replace(rows[2].find(',', rows[2].find(',') + 1) + 1, 1, "x");
    if (how != "deleted") {
      std::ofstream out(dir / "final_lpd.csv", std::ios::trunc);
      for (const auto& l : rows) out << l << "\n";
    }
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("final_lpd.csv"), std::string::npos) << how << ": " << msg;
    if (how == "field") {
      EXPECT_NE(msg.find("final_lpd.csv:3"), std::string::npos) << msg;
    }
  }
  // a temporary file of a process that no longer runs goes; the run resumes as if uninterrupted
  const fs::path dir = stopped_in_fil("stale_tmp");
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = dir / ("checkpoint.yaml.tmp." + std::to_string(dead));
  std::ofstream(stale) << "half a checkpoint";
  EXPECT_TRUE(run(cfg, dir, true, 1));
  EXPECT_FALSE(fs::exists(stale));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, ResumeChecksEveryRowAndFieldOfTheCsvFilesItReadsBack) {
  const ExperimentConfig cfg = tiny_config();
  struct Case {
    const char* what;
    const char* file;
    const char* where;  // in the message: file:line and the column
    std::function<void(const fs::path&)> edit;
  };
  const std::vector<Case> cases = {
      {"pruning.csv without its header", "pruning.csv", "pruning.csv:1",
       [](const fs::path& d) {
         auto ls = lines(d / "pruning.csv");
         ls.erase(ls.begin());
         write_lines(d / "pruning.csv", ls);
       }},
      {"pruning.csv cut short", "pruning.csv", "rows",
       [](const fs::path& d) {
         auto ls = lines(d / "pruning.csv");
         ls.pop_back();
         write_lines(d / "pruning.csv", ls);
       }},
      {"a pruning row of another generation", "pruning.csv", "pruning.csv:3: key 'generation'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 1, 0, "99"); }},
      {"a pruning row disagreeing with generations.csv", "pruning.csv",
       "pruning.csv:2: key 'elite_connections'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 0, 2, "7"); }},
      {"a bad elite mask", "pruning.csv", "pruning.csv:3: key 'elite_mask'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 1, 5, "10x1"); }},
      {"a stage that is not the config's", "generations.csv", "generations.csv:3: key 'stage'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 1, 1, "walk"); }},
      {"a fitness that is no number", "generations.csv", "generations.csv:4: key 'mean_fitness'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 2, 4, "1.5.2"); }},
      {"generations out of order", "generations.csv", "generations.csv:5: key 'generation'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 3, 0, "1"); }},
      {"an unknown end reason", "final_lpd.csv", "final_lpd.csv:4: key 'end_reason'",
       [](const fs::path& d) { edit_csv_field(d / "final_lpd.csv", 2, 4, "tired"); }},
      {"a final trial of another seed", "final_lpd.csv", "final_lpd.csv:2: key 'seed'",
       [](const fs::path& d) { edit_csv_field(d / "final_lpd.csv", 0, 1, "4"); }},
      {"a final row too many", "final_lpd.csv", "rows",
       [](const fs::path& d) {
         const auto ls = lines(d / "final_lpd.csv");
         std::ofstream(d / "final_lpd.csv", std::ios::app) << ls.back() << "\n";
       }},
  };
  for (const auto& c : cases) {
    const fs::path dir = stopped_in_prune("csv_fields");
    c.edit(dir);
    const std::string gens = read(dir / "generations.csv"), prune = read(dir / "pruning.csv");
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find(c.file), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.where), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << c.what << ": " << msg;
    EXPECT_EQ(read(dir / "generations.csv"), gens) << c.what << ": nothing changed";
    EXPECT_EQ(read(dir / "pruning.csv"), prune) << c.what << ": nothing changed";
  }
  // unedited, with the rows of a generation after the checkpoint, it resumes as if uninterrupted
  const fs::path dir = stopped_in_prune("csv_ok");
  std::ofstream(dir / "pruning.csv", std::ios::app) << "99,half a ro";
  EXPECT_TRUE(run(cfg, dir, true, 1));
  expect_same_outputs(reference_run(), dir);
}

// The committed run directories (docs/results/), written by earlier builds: a copy of each reads
// back, checks and cuts back to its checkpoint without a byte changed in the rows it counts.
TEST(EvolveRun, TheCommittedRunDirectoriesReadBackUnchanged) {
  int checked = 0;
  for (const auto& [run_name, run_seed] : {std::pair{"paper2d/seed1", 1}, std::pair{"paper2d/seed2", 2},
                                           std::pair{"paper2d/seed3", 3}, std::pair{"fil_both/seed2", 2}}) {
    const fs::path src = fs::path(LRWALK_SOURCE_DIR) / "docs/results" / run_name;
    if (!fs::exists(src / "checkpoint.yaml")) continue;
    const fs::path dir = fresh_dir("committed_" + std::to_string(checked));
    fs::copy(src, dir);
    const RunDirectory d(dir);
    const ExperimentConfig cfg = d.load_config();
    const std::uint64_t seed = d.run_seed();
    EXPECT_EQ(seed, static_cast<std::uint64_t>(run_seed)) << run_name;
    const auto [s, hashes] = d.read_checkpoint(cfg, write_config(cfg), seed);
    // written before the seed was checkpoint data, or resumed since by a build that records it
    if (s.run_seed) {
      EXPECT_EQ(*s.run_seed, seed) << run_name;
    }
    // cut back to the checkpoint: the rows it counts stay byte for byte
    auto gens = lines(dir / "generations.csv");
    gens.resize(static_cast<std::size_t>(s.generation_rows) + 1);
    d.cut_back_to(s, cfg);
    EXPECT_EQ(lines(dir / "generations.csv"), gens) << run_name;
    EXPECT_EQ(read(dir / "pruning.csv"), read(src / "pruning.csv")) << run_name;
    for (int k = 0; k < s.stage; ++k) {
      const StageConfig& st = cfg.stages[static_cast<std::size_t>(k)];
      const auto finals = d.read_final(st.name, st.tournament.final_terrains, seed);
      ASSERT_EQ(static_cast<int>(finals.size()), st.tournament.final_terrains);
      // read back, they give the summary's figures
      const YAML::Node sum = YAML::LoadFile((dir / "summary.yaml").string())["stages"][st.name];
      EXPECT_EQ(format_double(trial::summarise(finals).fitness_m.mean),
                sum["fitness_m"]["mean"].as<std::string>()) << run_name;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no committed run directory under docs/results";
}


}  // namespace
}  // namespace lrwalk::evolve
