#include "lrwalk/trial/runner2d.hpp"

#include <optional>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/trial/batch_trial.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/walker_runner.hpp"

namespace lrwalk::trial {

namespace {

// the 2D walker's terrains for the runner template: profiles (terrain/generate2d.hpp)
struct Planar {
  using Config = TrialConfig;
  using TerrainParams = terrain::Terrain2dParams;
  using Ground = terrain::Profile;
  static TerrainParams terrain_params(const Config& c, const std::string& preset) {
    return with_terrain_length(terrain::load_terrain_preset(preset), c.terrain);
  }
  static Ground generate(TerrainParams p, double roughness, Rng& rng) {
    p.roughness_scale *= roughness;
    return terrain::generate_profile(p, rng);
  }
  static const control::ChannelLayout& layout() { return sensor_layout(); }
};

class Trial2dRunner final : public WalkerRunner<Planar> {
 public:
  Trial2dRunner(const TrialConfig& c, const std::vector<std::string>& extra)
      : WalkerRunner(c, extra), model_(model2d::make_model(c.model)) {}
  TrialOutcome run(const EvalTask& t) const override {
    TrialSetup setup;
    prepare(t, setup);
    return run_trial(model_, *setup.controller, setup.ground, setup.config);
  }
  void run_batch(std::span<const EvalTask> tasks, std::span<TrialOutcome> out) const override {
    if (!simd_ || tasks.size() < 2) return TrialRunner::run_batch(tasks, out);
    run_trials_batched(*simd_, simd_->lanes, model_, config(),
                       [&](std::size_t i, TrialSetup& s) { prepare(tasks[i], s); }, out);
  }
  void run_shared(std::span<const EvalTask> tasks, std::span<TrialOutcome> out,
                  std::atomic<std::size_t>& next) const override {
    if (!simd_) return TrialRunner::run_shared(tasks, out, next);
    run_trials_batched(*simd_, simd_->lanes, model_, config(),
                       [&](std::size_t i, TrialSetup& s) { prepare(tasks[i], s); }, out, next);
  }
  std::string kernel() const override { return simd_ ? core::describe(*simd_) : "scalar"; }
  std::size_t lanes() const override { return simd_ ? simd_->lanes : 1; }

 private:
  // the terrain, controller and config of a task (its work budget too, when it has one)
  void prepare(const EvalTask& t, TrialSetup& s) const {
    s.ground = task_ground(t);
    s.config = task_config(t);
    if (t.work_budget_J >= 0.0) s.config.work_budget_J = t.work_budget_J;
    s.controller.emplace(*t.genotype);
  }

  // the SIMD kernel of run_batch and run_shared (none: simd off)
  std::optional<core::SimdTarget> simd_ =
      config().simd == SimdMode::off ? std::nullopt : std::optional(core::best_simd_target());
  model2d::Model2d model_;
};

}  // namespace

std::shared_ptr<const TrialRunner> make_trial2d_runner(const TrialConfig& config,
                                                       const std::vector<std::string>& extra) {
  return std::make_shared<Trial2dRunner>(config, extra);
}

terrain::Profile task_profile(const TrialConfig& config, const EvalTask& task) {
  return task_ground<Planar>(Planar::terrain_params(config, config.terrain.preset), task);
}

}  // namespace lrwalk::trial
