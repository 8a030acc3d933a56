// The trial rules both walkers share (trial/rules.hpp): one struct, the same keys in the 2D and
// the 3D trial config, in the order the resolved configs have always been written, one check of
// the time cap and the terrain, and one loader.
#include "lrwalk/trial/rules.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lrwalk/trial/trial.hpp"
#include "lrwalk/trial3d/trial3d.hpp"

namespace lrwalk::trial {
namespace {

// the top-level keys of a resolved config, in the order they are written
template <class Config>
std::vector<std::string> written_keys(const Config& c) {
  std::vector<std::string> keys;
  const YAML::Node n = YAML::Load(write_config(c));
  for (auto it = n.begin(); it != n.end(); ++it) keys.push_back(it->first.as<std::string>());
  return keys;
}

TEST(TrialRules, BothTrialConfigsReadTheSharedKeysAlike) {
  const std::vector<std::string> set = {"terrain.length=42", "torque_budget=1234",
                                        "time_cap=7.5", "stall.window=2", "stall.min_progress=0.3"};
  const TrialConfig c2 = load_trial_config("", set);
  const trial3d::Trial3dConfig c3 = trial3d::load_trial3d_config("", set);
  for (const TrialRules* r : {static_cast<const TrialRules*>(&c2),
                              static_cast<const TrialRules*>(&c3)}) {
    EXPECT_EQ(r->terrain.length_m, 42.0);
    EXPECT_EQ(r->torque_budget_Nms, 1234.0);
    EXPECT_EQ(r->time_cap_s, 7.5);
    EXPECT_EQ(r->stall.window_s, 2.0);
    EXPECT_EQ(r->stall.min_progress_m, 0.3);
  }
  // each walker keeps its own defaults
  EXPECT_EQ(TrialConfig{}.terrain.preset, "paper2d");
  EXPECT_EQ(TrialConfig{}.torque_budget_Nms, 3000.0);
  EXPECT_EQ(trial3d::Trial3dConfig{}.terrain.preset, "slightly_rough");
  EXPECT_EQ(trial3d::Trial3dConfig{}.torque_budget_Nms, 1000.0);
}

TEST(TrialRules, ResolvedConfigsKeepTheirKeyOrder) {
  // the order of every resolved config written before the rules were shared (run directories
  // and eval outputs are compared byte for byte); keys added since go where their visit() puts
  // them (count_limit_torques, session 12: after joint_limits; torque_cost, session 16;
  // double_stance_roles, a shared rule, session 18: after stall)
  EXPECT_EQ(written_keys(TrialConfig{}),
            (std::vector<std::string>{"model", "terrain", "torque_budget", "time_cap",
                                      "work_budget", "stall", "double_stance_roles",
                                      "joint_limits", "count_limit_torques", "torque_cost",
                                      "integrator", "fall", "start", "simd"}));
  EXPECT_EQ(written_keys(trial3d::Trial3dConfig{}),
            (std::vector<std::string>{"model", "terrain", "torque_budget", "time_cap", "stall",
                                      "double_stance_roles", "fall", "start"}));
}

TEST(TrialRules, TimeCapStepsAndItsCheckNameTheWalkersStep) {
  TrialRules r;
  r.time_cap_s = 1.0;
  EXPECT_EQ(r.max_steps(2e-4), 5000);
  EXPECT_EQ(r.max_steps(0.3), 3);  // 3.33 steps, rounded
  EXPECT_EQ(r.max_steps(5.0), 1);  // at least one step
  const auto expect_error = [](auto load, const std::string& dt_key) {
    try {
      load();
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "time_cap");
      EXPECT_NE(std::string(e.what()).find(dt_key), std::string::npos) << e.what();
    }
  };
  expect_error([] { (void)load_trial_config("", {"time_cap=1e6", "integrator.dt=1e-6"}); },
               "integrator.dt");
  expect_error([] { (void)trial3d::load_trial3d_config("", {"time_cap=1e7", "model.dt=1e-5"}); },
               "model.dt");
}

TEST(TrialRules, AWrongKindOfTerrainIsALocatedErrorForEitherWalker) {
  for (const auto& [load, preset] :
       std::vector<std::pair<std::function<void(const std::string&)>, std::string>>{
           {[](const std::string& s) { (void)load_trial_config("", {s}); }, "slightly_rough"},
           {[](const std::string& s) { (void)trial3d::load_trial3d_config("", {s}); }, "paper2d"}}) {
    try {
      load("terrain.preset=" + preset);
      FAIL() << preset;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "terrain.preset") << e.what();
      EXPECT_EQ(e.file(), "--set");
    }
  }
}

}  // namespace
}  // namespace lrwalk::trial
