// A stage's tournament (evolve/tournament): the winner is the distinct candidate with the best mean.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;

// The distinct elites of the last stage, from the final checkpoint, by generation.
std::map<long long, Genotype> last_stage_elites(const fs::path& dir) {
  const YAML::Node ck = YAML::LoadFile((dir / "checkpoint.yaml").string());
  std::map<long long, Genotype> m;
  for (std::size_t k = 0; k < ck["elites"].size(); ++k)
    m.emplace(ck["elite_generation"][k].as<long long>(),
              walker::parse_genotype(ck["elites"][k].as<std::string>(), "checkpoint elite"));
  return m;
}

TEST(EvolveRun, TournamentWinnerIsTheCandidateWithTheBestMean) {
  const fs::path& dir = reference_run();
  const ExperimentConfig cfg = tiny_config();
  auto ev = parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial));
  // the mean of a genotype on the tournament terrains of a stage
  const auto tournament_mean = [&](const Genotype& g, int stage) {
    const StageConfig& st = cfg.stages[stage];
    std::vector<trial::EvalTask> tasks;
    for (int j = 0; j < st.tournament.terrains; ++j)
      tasks.push_back({&g,
                       {kSeed, static_cast<std::uint64_t>(stage), static_cast<std::uint64_t>(j),
                        static_cast<std::uint64_t>(trial::TerrainKind::tournament)},
                       st.torque_budget_Nms});
    std::vector<trial::TrialOutcome> out(tasks.size());
    ev->evaluate(tasks, out);
    return trial::summarise(out).fitness_m.mean;
  };
  const YAML::Node summary = YAML::LoadFile((dir / "summary.yaml").string());
  for (int s = 0; s < 4; ++s) {
    const std::string name = cfg.stages[s].name;
    const CsvTable t = csv(dir / ("tournament_" + name + ".csv"));
    ASSERT_FALSE(t.rows.empty()) << name;
    EXPECT_LE(t.rows.size(), static_cast<std::size_t>(cfg.stages[s].tournament.elites));
    const int c_mean = t.col("mean_fitness_m");
    double best = -1e300;
    for (const auto& r : t.rows) best = std::max(best, std::stod(r[c_mean]));
    const Genotype winner = walker::load_genotype((dir / ("best_" + name + ".yaml")).string());
    EXPECT_EQ(tournament_mean(winner, s), best) << name;
    EXPECT_EQ(summary["stages"][name]["tournament_mean_fitness_m"].as<double>(), best) << name;
    // the winner on the final terrains is what final_<stage>.csv holds
    std::vector<trial::EvalTask> ft;
    for (int j = 0; j < 5; ++j)
      ft.push_back({&winner,
                    {kSeed, static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(j),
                     static_cast<std::uint64_t>(trial::TerrainKind::final)},
                    cfg.stages[s].torque_budget_Nms});
    std::vector<trial::TrialOutcome> fo(ft.size());
    ev->evaluate(ft, fo);
    const CsvTable f = csv(dir / ("final_" + name + ".csv"));
    for (int j = 0; j < 5; ++j) EXPECT_EQ(std::stod(f.rows[j][f.col("fitness_m")]), fo[j].fitness_m);
  }
  // the last stage's candidates are in the final checkpoint: every row is a distinct elite of
  // its generation with the mean it gets, and the winner is the row with the max mean
  const auto elites = last_stage_elites(dir);
  const CsvTable t = csv(dir / "tournament_post.csv");
  const int c_gen = t.col("generation"), c_mean = t.col("mean_fitness_m");
  std::set<std::string> seen;
  double best = -1e300;
  std::string best_text;
  for (const auto& r : t.rows) {
    const Genotype& cand = elites.at(std::stoll(r[c_gen]));
    EXPECT_TRUE(seen.insert(text(cand)).second) << "candidates are distinct";
    const double mean = tournament_mean(cand, 3);
    EXPECT_EQ(mean, std::stod(r[c_mean]));
    if (mean > best) best = mean, best_text = text(cand);
  }
  EXPECT_EQ(read(dir / "best_post.yaml"), best_text);
}


}  // namespace
}  // namespace lrwalk::evolve
