// One simulation of a walker from a YAML config: `lrwalk simulate` (issue: the planar model).
//
// The config names the model, the terrain, the controller, the initial state, the integrator,
// the duration and the output; every key has a default (docs/CONFIG.md) and unknown keys are
// errors.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lrwalk/model2d/integrator.hpp"
#include "lrwalk/terrain/profile.hpp"

namespace lrwalk::sim {

/// Which walker.
enum class ModelKind { planar_2d };
constexpr auto enum_names(ModelKind) { return std::array{std::pair{ModelKind::planar_2d, "2d"}}; }

/// The walker model: Table 1-2 defaults, optionally a parameter file, then overrides in `params`.
struct ModelConfig {
  ModelKind kind = ModelKind::planar_2d;
  /// YAML file of model parameters (e.g. configs/models/human2d.yaml), read before `params`;
  /// relative paths are taken from the config file's directory. Empty: the built-in defaults.
  std::string file;
  model2d::Human2dParams params;
  template <class V>
  void visit(V& v) {
    v("kind", kind);
    v("file", file);
    v("params", params);
  }
};

/// The ground: `none` (no ground at all), `flat` (y = 0), or a terrain preset name or file
/// (terrain/<name>.yaml) generated from `seed`.
struct TerrainConfig {
  std::string kind = "flat";
  std::uint64_t seed = 1;
  std::optional<double> length_m;  ///< overrides the preset's profile length (m)
  template <class V>
  void visit(V& v) {
    v("kind", kind);
    v("seed", seed);
    v("length", length_m, above(0, "m"));
  }
};

/// Controllers available to `simulate` (evolved genotypes come with the controller library).
enum class ControllerKind { none, pd_pose };
constexpr auto enum_names(ControllerKind) {
  return std::array{std::pair{ControllerKind::none, "none"},
                    std::pair{ControllerKind::pd_pose, "pd_pose"}};
}

/// `none`: zero actuator torques. `pd_pose`: tau = kp (target - phi) - kd phi' on the six joints
/// (Joint6 order: hip, knee, ankle left, then right), holding `target` (default: the initial
/// joint angles).
struct ControllerConfig {
  ControllerKind kind = ControllerKind::none;
  std::array<double, 6> kp_Nm_per_rad = {1000, 1000, 2000, 1000, 1000, 2000};
  std::array<double, 6> kd_Nms_per_rad = {100, 100, 60, 100, 100, 60};
  std::optional<std::array<double, 6>> target_rad;
  template <class V>
  void visit(V& v) {
    v("kind", kind);
    v("kp", kp_Nm_per_rad, at_least(0, "N m/rad"));
    v("kd", kd_Nms_per_rad, at_least(0, "N m s/rad"));
    v("target", target_rad, between(-4, 4, "rad"));
  }
};

/// Named initial poses.
enum class Pose { standing };
constexpr auto enum_names(Pose) { return std::array{std::pair{Pose::standing, "standing"}}; }

/// Either explicit q and qd (9 values each, in the order of docs/MODEL2D.md), or a named pose.
struct InitialStateConfig {
  std::optional<Pose> pose;
  double hip_x_m = 0.0;  ///< hip x of a named pose
  std::optional<std::array<double, 9>> q;
  std::optional<std::array<double, 9>> qd;
  template <class V>
  void visit(V& v) {
    v("pose", pose);
    v("hip_x", hip_x_m);
    v("q", q);
    v("qd", qd);
  }
};

/// What is written.
struct OutputConfig {
  int every = 1;  ///< write every n-th step
  template <class V>
  void visit(V& v) {
    v("every", every, between(1, 1e9));
  }
};

/// A whole `simulate` config.
struct SimulationConfig {
  ModelConfig model;
  TerrainConfig terrain;
  ControllerConfig controller;
  bool joint_limits = true;
  InitialStateConfig initial_state;
  model2d::IntegratorConfig integrator;
  double duration_s = 1.0;
  OutputConfig output;
  template <class V>
  void visit(V& v) {
    v("model", model);
    v("terrain", terrain);
    v("controller", controller);
    v("joint_limits", joint_limits);
    v("initial_state", initial_state);
    v("integrator", integrator);
    v("duration", duration_s, above(0, "s"));
    v("output", output);
  }
};

/// Loads and validates a config file with `--set key=value` overrides. Throws InputError.
SimulationConfig load_simulation_config(const std::string& path,
                                        const std::vector<std::string>& overrides = {});

/// The ground of a terrain config (std::nullopt for kind none).
std::optional<terrain::Profile> make_ground(const TerrainConfig& config);

/// The initial state of a config on its ground.
model2d::State2d make_initial_state(const SimulationConfig& config, const model2d::Model2d& model,
                                    const terrain::Profile* ground);

/// PD torques holding a pose.
model2d::Joint6 pd_pose_torque(const ControllerConfig& config, const model2d::Joint6& target_rad,
                               const model2d::Vec9& q, const model2d::Vec9& qd);

/// One written sample: state at t_s and what acted on it.
struct Sample {
  const model2d::State2d& state;
  const model2d::DynamicsEval& eval;
  const model2d::Joint6& actuator_torque_Nm;
  double kinetic_J;
  double potential_J;
};

/// How a simulation ended.
struct SimulationSummary {
  bool diverged = false;
  std::string problem;      ///< why it diverged
  double end_time_s = 0.0;
  long long steps = 0;
  double wall_s = 0.0;
  model2d::State2d final_state;
  double energy_start_J = 0.0;
  double energy_end_J = 0.0;
  std::array<bool, model2d::kNumContactPoints> contacts_end{};
  std::array<double, model2d::kNumContactPoints> normal_force_end_N{};
};

/// Runs a simulation; `sink` (if set) receives every output.every-th sample and the last one.
SimulationSummary run_simulation(const SimulationConfig& config,
                                 const std::function<void(const Sample&)>& sink);

/// CSV header of the trajectory file: t, q_*, qd_*, then contacts, forces, torques, energy.
std::string trajectory_csv_header();
/// One CSV line of a sample.
std::string trajectory_csv_row(const Sample& s);

}  // namespace lrwalk::sim
