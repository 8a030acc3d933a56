#include "lrwalk/trial3d/eval_trial.hpp"

#include <stdexcept>

#include "lrwalk/core/config.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/trial/runner2d.hpp"

namespace lrwalk::trial3d {

EvalTrial load_eval_trial(const std::string& model, const std::string& config_path,
                          const std::vector<std::string>& overrides) {
  EvalTrial t;
  t.model = model;
  if (model == "3d") {
    t.cfg3d = load_trial3d_config(config_path, overrides);
    t.runner = make_trial3d_runner(t.cfg3d);
    t.resolved = write_config(t.cfg3d);
    t.torque_budget_Nms = t.cfg3d.torque_budget_Nms;
    t.time_cap_s = t.cfg3d.time_cap_s;
    t.preset = t.cfg3d.terrain.preset;
  } else if (model == "2d") {
    t.cfg2d = trial::load_trial_config(config_path, overrides);
    t.runner = trial::make_trial2d_runner(t.cfg2d);
    t.resolved = write_config(t.cfg2d);
    t.torque_budget_Nms = t.cfg2d.torque_budget_Nms;
    t.time_cap_s = t.cfg2d.time_cap_s;
    t.preset = t.cfg2d.terrain.preset;
  } else {
    throw std::invalid_argument("load_eval_trial: unknown model '" + model + "' (2d or 3d)");
  }
  return t;
}

trial::EvalTask eval_task(const EvalTrial& trial, const control::Genotype& genotype,
                             std::uint64_t seed, std::uint64_t index) {
  return {&genotype, {seed, index, 0, 0}, trial.torque_budget_Nms, 0, 1.0, 2};
}

trial::TrialOutcome run_eval_task(const EvalTrial& trial, const trial::EvalTask& task,
                                  trial::KinematicsSink* sink2d, Kinematics3dSink* sink3d,
                                  std::function<void(const std::string&)>* write_ground) {
  if (task.terrain != 0)
    throw std::invalid_argument("run_eval_task: only the config's own terrain (index 0)");
  const control::LinearReactiveController controller(*task.genotype);
  if (trial.model == "3d") {
    const terrain::Heightfield field = task_heightfield(trial.cfg3d, trial.preset, task);
    Trial3dConfig cfg = trial.cfg3d;
    cfg.torque_budget_Nms = task.torque_budget_Nms;
    if (write_ground)
      *write_ground = [field](const std::string& path) { terrain::write_heightfield_csv(field, path); };
    return run_trial3d(controller, field, cfg, sink3d);
  }
  // the 2D runner's ground and trial (trial/runner2d.hpp), alone
  const terrain::Profile ground = trial::task_profile(trial.cfg2d, task);
  if (write_ground)
    *write_ground = [ground](const std::string& path) { terrain::write_profile_csv(ground, path); };
  trial::TrialConfig cfg = trial.cfg2d;
  cfg.torque_budget_Nms = task.torque_budget_Nms;
  return trial::run_trial(model2d::make_model(cfg.model), controller, ground, cfg, sink2d);
}

}  // namespace lrwalk::trial3d
