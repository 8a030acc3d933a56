// The runner template of both walkers (trial/walker_runner.hpp): the terrains a runner lists, the
// ground and config of a task, and a runner's trial is the trial on that ground, bit for bit.
#include "lrwalk/trial/walker_runner.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::trial {
namespace {

const std::string kSource = LRWALK_SOURCE_DIR;

EvalTask task_of(const control::Genotype& g, double budget, double roughness, int terrain = 0) {
  EvalTask t;
  t.genotype = &g;
  t.terrain_key = {11, 3, 5, 0};
  t.torque_budget_Nms = budget;
  t.roughness = roughness;
  t.terrain = terrain;
  return t;
}

void expect_same(const TrialOutcome& a, const TrialOutcome& b) {
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.fitness_m, b.fitness_m);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.torque_cost_Nms, b.torque_cost_Nms);
  EXPECT_EQ(a.positive_work_J, b.positive_work_J);
}

TEST(WalkerRunner, BothWalkersListTheConfigsTerrainThenTheExtraPresets) {
  EXPECT_EQ(make_trial2d_runner(TrialConfig{}, {"flat"})->terrain_names(),
            (std::vector<std::string>{"paper2d", "flat"}));
  EXPECT_EQ(trial3d::make_trial3d_runner(trial3d::Trial3dConfig{}, {"rough_max"})->terrain_names(),
            (std::vector<std::string>{"slightly_rough", "rough_max"}));
}

TEST(WalkerRunner, TheTwoDimensionalRunnersTrialIsTheTrialOnTheTasksGround) {
  const control::Genotype g = walker::load_genotype(kSource + "/configs/genotypes/paper2d/lpd_seed2.yaml");
  TrialConfig cfg;
  cfg.time_cap_s = 3;
  cfg.terrain.length_m = 40;
  cfg.simd = SimdMode::off;
  const auto runner = make_trial2d_runner(cfg, {"flat"});
  const EvalTask task = task_of(g, 100, 0.5);
  // the ground: the preset's generator (with terrain.length) at the task's roughness, on the
  // task's terrain stream
  terrain::Terrain2dParams p = terrain::load_terrain_preset("paper2d");
  p.length_m = 40;
  p.roughness_scale *= 0.5;
  Rng rng = task_terrain_rng(task);
  const terrain::Profile ground = terrain::generate_profile(p, rng);
  EXPECT_EQ(task_profile(cfg, task).heights_m(), ground.heights_m());
  // the config: the runner's with the task's budget
  TrialConfig with_budget = cfg;
  with_budget.torque_budget_Nms = 100;
  const TrialOutcome expected =
      run_trial(model2d::make_model(cfg.model), control::LinearReactiveController(g), ground,
                with_budget);
  EXPECT_EQ(expected.reason, EndReason::budget);  // the task's budget, not the config's 3000
  expect_same(runner->run(task), expected);
  // terrain index 1 is the extra preset (flat: no roughness at all)
  EXPECT_NE(runner->run(task_of(g, 100, 0.5, 1)).fitness_m, expected.fitness_m);
}

TEST(WalkerRunner, TheThreeDimensionalRunnersTrialIsTheTrialOnTheTasksGround) {
  const control::Genotype g = walker::load_genotype(kSource + "/configs/genotypes/flame_lpd.yaml");
  trial3d::Trial3dConfig cfg;
  cfg.time_cap_s = 1;
  cfg.terrain.length_m = 12;
  const auto runner = trial3d::make_trial3d_runner(cfg);
  const EvalTask task = task_of(g, 40, 2.0);
  const terrain::Heightfield ground = trial3d::task_heightfield(cfg, "slightly_rough", task);
  terrain::Terrain3dParams p = terrain::load_heightfield_preset("slightly_rough");
  p.length_m = 12;
  p.scale *= 2.0;
  Rng rng = task_terrain_rng(task);
  EXPECT_EQ(ground.z_m, terrain::generate_heightfield(p, rng).z_m);
  trial3d::Trial3dConfig with_budget = cfg;
  with_budget.torque_budget_Nms = 40;
  runner->prepare_thread();
  expect_same(runner->run(task),
              trial3d::run_trial3d(control::LinearReactiveController(g), ground, with_budget));
}

}  // namespace
}  // namespace lrwalk::trial
