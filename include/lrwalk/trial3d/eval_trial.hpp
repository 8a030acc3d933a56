// The trial of `lrwalk eval` (and of the Python module's evaluate/simulate): 2D or 3D as the
// genotype's model says, its config read from a file with --set overrides, its runner, and the
// tasks of trial i of a run seed (terrain stream {seed, i}). One place for both front ends, so
// that the Python module gives the command line's bits.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/trial/runner.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/trial3d/trial3d.hpp"

namespace lrwalk::trial3d {

/// The trial config and runner of one model.
struct EvalTrial {
  std::string model;               ///< "2d" or "3d"
  trial::TrialConfig cfg2d;        ///< when model == "2d"
  Trial3dConfig cfg3d;             ///< when model == "3d"
  std::shared_ptr<const trial::TrialRunner> runner;
  std::string resolved;            ///< the resolved config as YAML text
  double torque_budget_Nms = 0.0;
  double time_cap_s = 0.0;
  std::string preset;              ///< the terrain preset
};

/// Reads the trial config of `model` ("2d" or "3d") from config_path (empty: the built-in
/// defaults) with `key=value` overrides. Throws InputError (file, line, key) for a bad config,
/// std::invalid_argument for an unknown model.
EvalTrial load_eval_trial(const std::string& model, const std::string& config_path,
                          const std::vector<std::string>& overrides = {});

/// Trial `index` of run `seed`: the genotype on the terrain of stream {seed, index} with the
/// trial's torque budget (the task `lrwalk eval --seed seed` runs as its trial `index`).
trial::EvalTask eval_task(const EvalTrial& trial, const control::Genotype& genotype,
                             std::uint64_t seed, std::uint64_t index);

/// Runs one task again, alone on the calling thread, with a kinematics sink of its model (the
/// other sink is ignored and may be null). The outcome is the runner's for the same task. With
/// write_ground, sets it to a function that writes the ground the trial walked on as CSV
/// (terrain::write_profile_csv or write_heightfield_csv) to a path.
trial::TrialOutcome run_eval_task(
    const EvalTrial& trial, const trial::EvalTask& task, trial::KinematicsSink* sink2d,
    Kinematics3dSink* sink3d,
    std::function<void(const std::string& path)>* write_ground = nullptr);

}  // namespace lrwalk::trial3d
