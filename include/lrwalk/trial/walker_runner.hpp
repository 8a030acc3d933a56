// The runner template of both walkers (runner.hpp's TrialRunner): the terrains of a trial config
// (its terrain first, then the extra presets, each with the config's terrain.length), the ground
// of a task (its terrain's generator at the task's roughness, on the task's terrain stream) and
// the config of a task (the runner's, with the task's torque budget). A walker's runner derives
// from WalkerRunner<Walker> and says how it runs a trial (trial/runner2d.cpp,
// trial3d/trial3d.cpp); Walker names its terrains:
//   using Config = ...;         // its trial config (a TrialRules, rules.hpp)
//   using TerrainParams = ...;  // a preset's generator parameters
//   using Ground = ...;         // what a trial walks on
//   static TerrainParams terrain_params(const Config&, const std::string& preset);
//   static Ground generate(TerrainParams params, double roughness, Rng& rng);
//   static const control::ChannelLayout& layout();
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/runner.hpp"

namespace lrwalk::trial {

/// The ground of a task on a terrain with these generator parameters: the generator at the
/// task's roughness, on the task's terrain stream (what a WalkerRunner walks the task on).
template <class Walker>
typename Walker::Ground task_ground(const typename Walker::TerrainParams& params,
                                    const EvalTask& task) {
  Rng rng = task_terrain_rng(task);
  return Walker::generate(params, task.roughness, rng);
}

template <class Walker>
class WalkerRunner : public TrialRunner {
 public:
  using Config = typename Walker::Config;
  using Ground = typename Walker::Ground;

  /// config's trial on config.terrain (terrain index 0) and on the extra presets (1, 2, ...).
  WalkerRunner(const Config& config, const std::vector<std::string>& extra_presets)
      : config_(config) {
    names_.push_back(config.terrain.preset);
    names_.insert(names_.end(), extra_presets.begin(), extra_presets.end());
    for (const auto& name : names_) terrains_.push_back(Walker::terrain_params(config, name));
  }
  std::vector<std::string> terrain_names() const override { return names_; }
  const control::ChannelLayout& layout() const override { return Walker::layout(); }

  /// The ground of a task: its terrain's generator at the task's roughness, on its stream.
  Ground task_ground(const EvalTask& task) const {
    return trial::task_ground<Walker>(terrains_.at(static_cast<std::size_t>(task.terrain)), task);
  }
  /// The trial config of a task: the runner's, with the task's torque budget.
  Config task_config(const EvalTask& task) const {
    Config c = config_;
    c.torque_budget_Nms = task.torque_budget_Nms;
    return c;
  }
  const Config& config() const { return config_; }

 private:
  Config config_;
  std::vector<std::string> names_;
  std::vector<typename Walker::TerrainParams> terrains_;
};

}  // namespace lrwalk::trial
