// Every shipped experiment and trial config loads and says what its comments say.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/walker/walker.hpp"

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
  // the readings of docs/REPRODUCTION.md: alpha reset to 1 at the FIL bootstrap, additive alpha,
  // the default (10x Table 2) limits
  EXPECT_EQ(c.stages[1].bootstrap_learning_rate, 1.0);
  for (const auto& s : c.stages) EXPECT_EQ(s.strategy.alpha_mutation, AlphaMutation::additive);
  EXPECT_EQ(c.trial.model.knee_limit.kp_Nm_per_rad, model2d::Human2dParams{}.knee_limit.kp_Nm_per_rad);
  EXPECT_EQ(c.trial.model.hip_limit.kd_Nms_per_rad, model2d::Human2dParams{}.hip_limit.kd_Nms_per_rad);
  ASSERT_TRUE(c.stages[2].prune.has_value());
  EXPECT_EQ(c.stages[2].prune->every, 10);
  EXPECT_EQ(c.stages[2].prune->stop_ratio, 0.9);
  EXPECT_EQ(c.stages[3].generations, 200);  // post-pruning
  // E18: the LPD stage starts again when it has not walked 10 m by generation 30
  ASSERT_TRUE(c.stages[0].restart.has_value());
  EXPECT_EQ(c.stages[0].restart->after, 30);
  EXPECT_EQ(c.stages[0].restart->min_fitness_m, 10.0);
  for (const auto& s : c.stages) {
    EXPECT_EQ(s.tournament.elites, 50);
    EXPECT_EQ(s.tournament.terrains, 20);
    EXPECT_EQ(s.tournament.final_terrains, 1000);
  }
}

// The documented deviation (docs/REPRODUCTION.md E9): the paper's pipeline, with a work budget
// beside the torque budget from the FIL stage on, and nothing else changed.
TEST(ShippedConfigs, Paper2dPipelineBothIsThePipelineWithAWorkBudgetFromFil) {
  const auto paper = load_experiment_config(kConfigs + "paper2d/pipeline.yaml");
  const auto both = load_experiment_config(kConfigs + "paper2d/pipeline_both.yaml");
  ASSERT_EQ(both.stages.size(), paper.stages.size());
  EXPECT_FALSE(both.stages[0].work_budget_J.has_value());  // LPD as the paper's
  auto rest = both;
  for (std::size_t i = 1; i < both.stages.size(); ++i) {
    EXPECT_EQ(both.stages[i].work_budget_J, 2000.0) << both.stages[i].name;
    rest.stages[i].work_budget_J = paper.stages[i].work_budget_J;
  }
  EXPECT_EQ(write_config(rest), write_config(paper));
}

TEST(ShippedConfigs, RsilRunsOnThePapersReducedMask) {
  const auto c = load_experiment_config(kConfigs + "paper2d/rsil.yaml");
  ASSERT_EQ(c.stages.size(), 2u);
  EXPECT_EQ(c.stages[1].mask, "paper_rsil");
  EXPECT_EQ(c.stages[1].init, StageInit::bootstrap);
}

// The RSIL runs bootstrap "as with the FIL controller": their LPD stage, first population and
// bootstrap are the pipeline's, so the two files cannot drift apart (they did until session 11).
TEST(ShippedConfigs, RsilIsThePipelinesLpdAndFilStagesOnTheReducedMask) {
  auto rsil = load_experiment_config(kConfigs + "paper2d/rsil.yaml");
  auto paper = load_experiment_config(kConfigs + "paper2d/pipeline.yaml");
  ASSERT_EQ(rsil.stages.size(), 2u);
  paper.stages.resize(2);
  rsil.seed = paper.seed;
  rsil.stages[1].name = paper.stages[1].name;
  rsil.stages[1].mask = paper.stages[1].mask;
  EXPECT_EQ(write_config(rsil), write_config(paper));
}

// A run directory's config.yaml names its bootstrap genotype as the run was started, from the
// project root (docs/results/...); ctest runs this from the build directory, where that relative
// path does not exist: it is found above the run directory, so `tournament`, `rsil-mask` and
// `--resume` read a run from anywhere.
TEST(ShippedConfigs, ARunDirectorysBootstrapFileIsFoundFromAnywhere) {
  const std::string run = std::string(LRWALK_SOURCE_DIR) + "/docs/results/e14_prune/first_parent";
  const auto c = load_experiment_config(run + "/config.yaml");
  ASSERT_FALSE(c.stages.empty());
  const std::filesystem::path found(c.stages[0].bootstrap_from);
  EXPECT_TRUE(std::filesystem::equivalent(
      found, std::string(LRWALK_SOURCE_DIR) + "/docs/results/paper2d/seed2/best_fil.yaml"))
      << found;
}

TEST(ShippedConfigs, TrialConfigsLoadWithTheirBudgets) {
  EXPECT_EQ(trial::load_trial_config(kConfigs + "trial/paper2d_lpd.yaml").torque_budget_Nms, 3000);
  EXPECT_EQ(trial::load_trial_config(kConfigs + "trial/paper2d_fil.yaml").torque_budget_Nms, 1000);
}

// Section 2.7.4 and 3.5: the 3D pipeline's stages, each setting as the paper's (the quick
// variant only shortens them).
TEST(ShippedConfigs, Paper3dPipelineHasThePapersStages) {
  // bootstrap_from names the genotype relative to the repository root: found from anywhere
  for (const char* file : {"paper3d/pipeline.yaml", "paper3d/quick.yaml"}) {
    SCOPED_TRACE(file);
    const auto c = load_experiment_config(kConfigs + file);
    ASSERT_TRUE(c.trial3d.has_value());
    EXPECT_EQ(c.trial3d->terrain.preset, "slightly_rough");
    EXPECT_EQ(experiment_layout(c).model, "3d");
    ASSERT_EQ(c.stages.size(), 2u);
    const auto& sil = c.stages[0];
    EXPECT_EQ(sil.mask, "paper_sil3d");
    EXPECT_EQ(sil.init, StageInit::bootstrap);
    EXPECT_EQ(sil.torque_budget_Nms, 1000);         // C_tau = 1000 N m s
    EXPECT_FALSE(sil.strategy.elitism);             // no elitism in 3D
    EXPECT_EQ(sil.strategy.sigma, 0.005);           // as in 2D FIL
    EXPECT_EQ(walker::load_genotype(sil.bootstrap_from).layout.model, "3d");
    const auto& rough = c.stages[1];
    EXPECT_EQ(rough.init, StageInit::carry);
    ASSERT_TRUE(rough.roughness.has_value());
    EXPECT_EQ(rough.roughness_at(0), 1.0);          // r = 0.002 ...
    EXPECT_EQ(rough.roughness_at(rough.generations - 1), 10.0);  // ... to 0.02
    EXPECT_EQ(rough.tournament.terrain, "tournament_3d");
    const auto terrains = experiment_terrains(c);
    EXPECT_EQ(stage_terrain_index(c, 1, true),
              std::find(terrains.begin(), terrains.end(), "tournament_3d") - terrains.begin());
  }
  EXPECT_EQ(load_experiment_config(kConfigs + "paper3d/pipeline.yaml").stages[1].generations, 800);
}

TEST(ShippedConfigs, Paper3dTrialConfigLoads) {
  const auto c = lrwalk::trial3d::load_trial3d_config(kConfigs + "trial/paper3d.yaml");
  EXPECT_EQ(c.torque_budget_Nms, 1000);
  EXPECT_EQ(c.terrain.preset, "slightly_rough");
  // longer than our walkers go on C_tau (~63 m), so a trial ends on its budget, not at the end
  EXPECT_EQ(c.terrain.length_m, 150.0);
  EXPECT_EQ(load_experiment_config(kConfigs + "paper3d/pipeline.yaml").trial3d->terrain.length_m, 150.0);
}

}  // namespace
}  // namespace lrwalk::evolve
