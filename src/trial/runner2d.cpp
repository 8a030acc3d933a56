#include "lrwalk/trial/runner2d.hpp"

#include <optional>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/trial/batch_trial.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::trial {

namespace {

class Trial2dRunner final : public TrialRunner {
 public:
  Trial2dRunner(const TrialConfig& c, const std::vector<std::string>& extra)
      : config_(c), model_(model2d::make_model(c.model)) {
    names_.push_back(c.terrain.preset);
    names_.insert(names_.end(), extra.begin(), extra.end());
    for (const auto& name : names_) {
      TrialConfig t = c;
      t.terrain.preset = name;
      terrains_.push_back(trial_terrain_params(t));
    }
  }
  TrialOutcome run(const EvalTask& t) const override {
    TrialSetup setup;
    prepare(t, setup);
    return run_trial(model_, *setup.controller, setup.ground, setup.config);
  }
  void run_batch(std::span<const EvalTask> tasks, std::span<TrialOutcome> out) const override {
    if (!simd_ || tasks.size() < 2) return TrialRunner::run_batch(tasks, out);
    run_trials_batched(*simd_, simd_->lanes, model_, config_,
                       [&](std::size_t i, TrialSetup& s) { prepare(tasks[i], s); }, out);
  }
  std::string kernel() const override { return simd_ ? core::describe(*simd_) : "scalar"; }
  std::size_t lanes() const override { return simd_ ? simd_->lanes : 1; }
  std::vector<std::string> terrain_names() const override { return names_; }
  const control::ChannelLayout& layout() const override { return sensor_layout(); }

 private:
  // the terrain, controller and config of a task
  void prepare(const EvalTask& t, TrialSetup& s) const {
    terrain::Terrain2dParams p = terrains_.at(static_cast<std::size_t>(t.terrain));
    p.roughness_scale *= t.roughness;
    Rng rng = task_terrain_rng(t);
    s.ground = terrain::generate_profile(p, rng);
    s.config = config_;
    s.config.torque_budget_Nms = t.torque_budget_Nms;
    if (t.work_budget_J >= 0.0) s.config.work_budget_J = t.work_budget_J;
    s.controller.emplace(*t.genotype);
  }

  TrialConfig config_;
  // the SIMD kernel of run_batch (none: simd off)
  std::optional<core::SimdTarget> simd_ =
      config_.simd == SimdMode::off ? std::nullopt : std::optional(core::best_simd_target());
  model2d::Model2d model_;
  std::vector<std::string> names_;
  std::vector<terrain::Terrain2dParams> terrains_;
};

}  // namespace

std::shared_ptr<const TrialRunner> make_trial2d_runner(const TrialConfig& config,
                                                       const std::vector<std::string>& extra) {
  return std::make_shared<Trial2dRunner>(config, extra);
}

}  // namespace lrwalk::trial
