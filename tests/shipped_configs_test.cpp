// Every shipped experiment and trial config loads and says what its comments say.
#include <gtest/gtest.h>

#include <filesystem>

#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::evolve {
namespace {

const std::string kConfigs = std::string(LRWALK_SOURCE_DIR) + "/configs/";

TEST(ShippedConfigs, QuickstartIsAShortLpdStageFromThePdPopulation) {
  const auto c = load_experiment_config(kConfigs + "quickstart.yaml");
  ASSERT_EQ(c.stages.size(), 1u);
  EXPECT_EQ(c.stages[0].init, StageInit::pd);
  EXPECT_EQ(c.stages[0].mask, "lpd");
  EXPECT_EQ(c.stages[0].torque_budget_Nms, 3000);
  EXPECT_EQ(c.stages[0].strategy.sigma, 0.05);
  EXPECT_EQ(c.stages[0].strategy.population, 150);
  EXPECT_EQ(c.trial.terrain.preset, "paper2d");
}

TEST(ShippedConfigs, Paper2dPipelineHasThePapersStages) {
  const auto c = load_experiment_config(kConfigs + "paper2d/pipeline.yaml");
  ASSERT_EQ(c.stages.size(), 4u);
  EXPECT_EQ(c.stages[0].generations, 500);   // LPD
  EXPECT_EQ(c.stages[1].generations, 3000);  // FIL
  EXPECT_EQ(c.stages[1].init, StageInit::bootstrap);
  EXPECT_EQ(c.stages[1].torque_budget_Nms, 1000);
  EXPECT_EQ(c.stages[1].strategy.sigma, 0.005);
  ASSERT_TRUE(c.stages[2].prune.has_value());
  EXPECT_EQ(c.stages[2].prune->every, 10);
  EXPECT_EQ(c.stages[2].prune->stop_ratio, 0.9);
  EXPECT_EQ(c.stages[3].generations, 200);  // post-pruning
  for (const auto& s : c.stages) {
    EXPECT_EQ(s.tournament.elites, 50);
    EXPECT_EQ(s.tournament.terrains, 20);
    EXPECT_EQ(s.tournament.final_terrains, 1000);
  }
}

TEST(ShippedConfigs, RsilRunsOnThePapersReducedMask) {
  const auto c = load_experiment_config(kConfigs + "paper2d/rsil.yaml");
  ASSERT_EQ(c.stages.size(), 2u);
  EXPECT_EQ(c.stages[1].mask, "paper_rsil");
  EXPECT_EQ(c.stages[1].init, StageInit::bootstrap);
}

TEST(ShippedConfigs, TrialConfigsLoadWithTheirBudgets) {
  EXPECT_EQ(trial::load_trial_config(kConfigs + "trial/paper2d_lpd.yaml").torque_budget_Nms, 3000);
  EXPECT_EQ(trial::load_trial_config(kConfigs + "trial/paper2d_fil.yaml").torque_budget_Nms, 1000);
}

}  // namespace
}  // namespace lrwalk::evolve
