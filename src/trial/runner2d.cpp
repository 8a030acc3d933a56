#include "lrwalk/trial/runner2d.hpp"

#include "lrwalk/control/controller.hpp"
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
    terrain::Terrain2dParams p = terrains_.at(static_cast<std::size_t>(t.terrain));
    p.roughness_scale *= t.roughness;
    Rng rng = task_terrain_rng(t);
    const terrain::Profile ground = terrain::generate_profile(p, rng);
    TrialConfig cfg = config_;
    cfg.torque_budget_Nms = t.torque_budget_Nms;
    const control::LinearReactiveController controller(*t.genotype);
    return run_trial(model_, controller, ground, cfg);
  }
  std::vector<std::string> terrain_names() const override { return names_; }
  const control::ChannelLayout& layout() const override { return sensor_layout(); }

 private:
  TrialConfig config_;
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
