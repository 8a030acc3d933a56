// One walking trial of the 3D Flame walker (model3d/flame.hpp) under a linear reactive
// controller, with the 2D trial's rules and metrics where they apply (trial/trial.hpp) and the
// 3D ones of Sections 2.6, 2.7.3-2.7.4 and 3.5:
//   contacts of the last step -> stance/swing roles (Section 2.4) -> sense (lateral channels on
//   the stance side) -> controller (desired-angle PD output) -> actuator torques -> one ODE step
//   (dWorldStep, 1 ms) -> account
// from a fixed start state with the swing foot in the air (no gait initiation in 3D) until the
// walker falls (also: toppling sideways), spends its torque budget, stalls or reaches the time
// cap. Fitness is the distance the hip travelled in x.
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/model3d/flame.hpp"
#include "lrwalk/terrain/generate3d.hpp"
#include "lrwalk/trial/runner.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial3d {

/// When the 3D walker has fallen (checked after every step, with the 2D rules' flight and
/// divergence).
struct Fall3dConfig {
  /// Pelvis height above the terrain under it, m. Standing: params.leg_length() (~0.65 m); a
  /// walking gait keeps it above ~0.55 m; 0.35 m (54 % of the leg, as the 2D 0.5 m of 0.93 m)
  /// only happens in a collapse.
  double min_hip_height_m = 0.35;
  /// |torso pitch|, rad (as the 2D torso angle rule).
  double max_torso_pitch_rad = 1.0;
  /// |torso roll|, rad: toppling sideways. Walking sways the torso by a few degrees; beyond
  /// 0.5 rad (29 deg) the hip adduction cannot bring it back.
  double max_torso_roll_rad = 0.5;
  /// A knee, shank, thigh, hip link or the torso below the terrain is a fall (only the feet may
  /// touch the ground).
  bool body_contact = true;
  /// A flight phase (no foot on the ground, Section 2.4) is a fall once it has lasted longer
  /// than this, s; 0 (the default) is the paper's rule: at once. With ODE's heightfield collider
  /// (model.grid_contact: false) a foot rolling over a convex edge of the grid lost every contact
  /// for a few 1 ms steps while the walker was not in the air, hence the 5 ms grace used until
  /// session 8; with the closed-form grid contact the grace changes next to nothing
  /// (docs/MODEL3D.md "Falls").
  double max_flight_s = 0.0;
  template <class V>
  void visit(V& v) {
    v("min_hip_height", min_hip_height_m, at_least(0, "m"));
    v("max_flight", max_flight_s, between(0, 1, "s"));
    v("max_torso_pitch", max_torso_pitch_rad, above(0, "rad"));
    v("max_torso_roll", max_torso_roll_rad, above(0, "rad"));
    v("body_contact", body_contact);
  }
};

/// The fixed start state of Section 2.6 (model3d::StartPose): left foot stance, the hip just
/// ahead of the stance ankle, the swing leg behind with its knee bent and its foot in the air,
/// the whole walker rotating forward about the stance ankle (stance_rate < 0 in the sagittal
/// sign convention) and the swing hip swinging forward (inter-leg angle increasing).
struct Start3dConfig {
  model3d::StartPose pose = default_pose();
  static model3d::StartPose default_pose() {
    // chosen together with configs/genotypes/flame_lpd.yaml (scripts/dev/flame_bootstrap_search.cpp)
    model3d::StartPose p;
    p.left_stance = true;
    p.torso_pitch_rad = 0.0;
    p.stance_hip_rad = -0.1;
    p.stance_knee_rad = 0.0;
    p.stance_ankle_rad = 0.1;
    p.swing_hip_rad = -0.347464;
    p.swing_knee_rad = -0.432434;
    p.swing_ankle_rad = 0.779898;
    p.hip_add_rad = 0.0;
    p.stance_rate_radps = -1.71645;  // falling forward about the stance ankle (~1.1 m/s at the hip)
    p.swing_hip_rate_radps = 1.37332;
    return p;
  }
  template <class V>
  void visit(V& v) {
    v("left_stance", pose.left_stance);
    v("hip_x", pose.hip_x_m, between(-1e4, 1e4, "m"));
    v("hip_y", pose.hip_y_m, between(-1e4, 1e4, "m"));
    v("torso_pitch", pose.torso_pitch_rad, between(-1.5, 1.5, "rad"));
    v("stance_hip", pose.stance_hip_rad, between(-3, 3, "rad"));
    v("stance_knee", pose.stance_knee_rad, between(-3, 3, "rad"));
    v("stance_ankle", pose.stance_ankle_rad, between(-3, 3, "rad"));
    v("swing_hip", pose.swing_hip_rad, between(-3, 3, "rad"));
    v("swing_knee", pose.swing_knee_rad, between(-3, 3, "rad"));
    v("swing_ankle", pose.swing_ankle_rad, between(-3, 3, "rad"));
    v("hip_adduction", pose.hip_add_rad, between(-1, 1, "rad"));
    v("stance_rate", pose.stance_rate_radps, between(-20, 20, "rad/s"));
    v("swing_hip_rate", pose.swing_hip_rate_radps, between(-50, 50, "rad/s"));
  }
};

/// Everything about a 3D trial except the controller and the terrain seed: the shared rules
/// (trial/rules.hpp: terrain, torque_budget, time_cap, stall; 3D defaults slightly_rough and
/// 1000 N m s, Section 2.7.3's budget of the 3D runs) and the 3D walker's own keys.
struct Trial3dConfig : trial::TrialRules {
  Trial3dConfig() {
    terrain.preset = "slightly_rough";
    torque_budget_Nms = 1000;
  }
  model3d::FlameParams model;       ///< configs/models/flame.yaml by default
  Fall3dConfig fall;
  Start3dConfig start;
  template <class V>
  void visit(V& v) {
    v("model", model);
    visit_rules(v);
    v("fall", fall);
    v("start", start);
  }
};

/// Reads a 3D trial config (empty path: the defaults) with --set overrides and validates it.
Trial3dConfig load_trial3d_config(const std::string& path,
                                  const std::vector<std::string>& overrides = {});
/// The cross-field checks of a 3D trial config whose keys sit under key_prefix. Throws InputError.
void check_trial3d_config(const Trial3dConfig& config, const YamlDoc& doc,
                          const std::string& key_prefix);

/// The heightfield generator of a preset name with the config's length override.
terrain::Terrain3dParams trial_terrain_params(const Trial3dConfig& config, const std::string& preset);

// ---- kinematics output --------------------------------------------------------------------------

/// One step of a 3D trial: the readout at the start of the step and what acted during it.
struct Kinematics3dSample {
  const model3d::Readout& readout;
  control::Roles roles;
  const model3d::Torque7& torque_Nm;
  double torque_cost_Nms;  ///< spent before this step
  const std::array<model3d::Vec3, model3d::kNumBodies>& body_position;
  const std::array<Eigen::Vector4d, model3d::kNumBodies>& body_quaternion;
};

using Kinematics3dSink = trial::SampleSink<Kinematics3dSample>;

/// CSV: t, hip_x/y/z, com_x/y/z, torso_pitch/roll/yaw, hip_add, hip/knee/ankle/ankle_roll _l/_r,
/// heel_l, toe_l, heel_r, toe_r, stance (0 left, 1 right), double_stance, tau_* (seven
/// actuators), torque_cost, then each body's position and quaternion (<body>_x, _y, _z, _qw,
/// _qx, _qy, _qz). Header on construction.
class Kinematics3dCsvWriter : public Kinematics3dSink {
 public:
  explicit Kinematics3dCsvWriter(std::ostream& out, int every = 1);
  void record(const Kinematics3dSample& sample) override;
  static std::string header();

 private:
  std::ostream& out_;
};

// ---- the trial ----------------------------------------------------------------------------------

/// A trial ends (normally, EndReason::terrain_end: not a fall) when the hip comes this close to
/// the heightfield's last column, m: the feet, up to a step ahead of the hip, stay on the grid.
/// Beyond the grid there is no ground, and walking off it would count as a flight.
inline constexpr double kTerrainEndMargin_m = 1.0;

/// Runs one trial on the ground from config.start. The controller must have the 3D layout
/// (std::invalid_argument otherwise). Deterministic: the same arguments give the same bits, on
/// any thread (each call builds its own ODE world).
trial::TrialOutcome run_trial3d(const control::LinearReactiveController& controller,
                                const terrain::Heightfield& ground, const Trial3dConfig& config,
                                Kinematics3dSink* sink = nullptr);

/// The 3D runner of parallel/evaluator.hpp: config's trial on config.terrain (index 0) and on
/// the extra presets (indices 1...).
std::shared_ptr<const trial::TrialRunner> make_trial3d_runner(
    const Trial3dConfig& config, const std::vector<std::string>& extra_presets = {});

/// The heightfield of a task (its key, terrain index and roughness), as the runner makes it.
terrain::Heightfield task_heightfield(const Trial3dConfig& config, const std::string& preset,
                                      const trial::EvalTask& task);

}  // namespace lrwalk::trial3d
