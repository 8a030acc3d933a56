// One walking trial of the 2D walker under a linear reactive controller, and the paper's metrics
// (its outcome in outcome.hpp, the accounting in accounting.hpp, the kinematics sink in sink.hpp).
//
// The trial starts from the static standing pose (Section 2.6) and runs the loop
//   contacts of the last step -> stance/swing roles (Section 2.4) -> sense -> controller
//   (Eqs. 3, 5-7) -> joint torques -> one integrator step -> account
// every 0.2 ms until the walker falls, has spent its joint torque budget C_tau (Eq. 4), stalls
// or reaches the time cap. Fitness is the distance the hip travelled in x (Section 2.7.2).
// Metrics: the specific mechanical cost of transport C_mt (Section 3.3), mean speed, step length
// and percentage of double stance (Section 3.4, Table 5).
#pragma once

#include <array>
#include <cmath>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/roles.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/model2d/integrator.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/profile.hpp"
#include "lrwalk/trial/accounting.hpp"
#include "lrwalk/trial/outcome.hpp"
#include "lrwalk/trial/rules.hpp"
#include "lrwalk/trial/sink.hpp"

namespace lrwalk::trial {

// ---- configuration ------------------------------------------------------------------------------

/// When the walker has fallen (checked after every step). A flight phase (no foot on the ground)
/// is always a fall (Section 2.4); a diverged state is a fall too (never a crash).
struct FallConfig {
  /// Hip height above the terrain directly under the hip, m. Standing: 0.927 m; the lowest hip
  /// of a normal gait on the paper's terrain is ~0.7 m (double stance with a 0.97 m step on
  /// straight legs: 0.78 m over level ground, minus up to ~0.08 m when the ground under the hip
  /// is higher than under the feet on a 10 deg slope). 0.5 m (54% of the leg) is far below any
  /// gait and above a collapse: a walker whose hip sinks this low is on its way to the ground.
  double min_hip_height_m = 0.5;
  /// |torso angle to the vertical|, rad. Walking keeps the torso within a few tenths of a radian
  /// (Section 3.4: "a smooth rotation around 0 deg"); 1 rad (57 deg) only happens while falling.
  double max_torso_angle_rad = 1.0;
  /// A knee or the hip below the terrain (penetrating it) is a fall: only heels and toes are
  /// contact points, so anything else touching the ground means the walker is down.
  bool knee_contact = true;
  /// How long both feet may be off the ground before it is a fall, s. 0 (the paper's rule,
  /// Section 2.4: "a flight phase was not permitted"): the first step with no foot down ends the
  /// trial. A positive grace lets a bounce of the penalty contact pass (the roles of the last
  /// step with a foot down are kept meanwhile); docs/REPRODUCTION.md, E7.
  double flight_grace_s = 0.0;
  template <class V>
  void visit(V& v) {
    v("min_hip_height", min_hip_height_m, at_least(0, "m"));
    v("max_torso_angle", max_torso_angle_rad, above(0, "rad"));
    v("knee_contact", knee_contact);
    v("flight_grace", flight_grace_s, between(0, 1, "s"));
  }
};

/// Where the walker starts: the standing pose (model2d::standing_state) with the hip at hip_x,
/// feet flat on the ground height under the hip.
struct StartConfig {
  double hip_x_m = 0.0;  ///< m
  template <class V>
  void visit(V& v) {
    v("hip_x", hip_x_m, between(-1e5, 1e5, "m"));
  }
};

/// Whether the evaluators run 2D trials several at once on SIMD lanes (trial/batch_trial.hpp):
/// the same bits either way; `off` runs them one by one (for comparison).
enum class SimdMode { auto_select, off };
constexpr auto enum_names(SimdMode) {
  return std::array{std::pair{SimdMode::auto_select, "auto"}, std::pair{SimdMode::off, "off"}};
}

/// Whose torques Eq. 4's torque cost sums ("tau_n is the torque of the motor for the nth
/// network"). joint_motors: the six joint motors (the default). network_outputs: the six networks'
/// outputs, before Eq. 6 combines the two hip networks in the stance hip's motor (tau_1 is then
/// the sum of the two hip motors' torques, tau_2 the swing hip's). motors_and_limits: the six
/// joint motors and the six soft limits as twelve actuators, each paying its own |tau| (a limit
/// pushing back against its motor costs both; count_limit_torques instead nets the two per joint).
/// Positive work and C_mt are the motors' in every case (docs/REPRODUCTION.md, reading 12, E34,
/// E37).
enum class TorqueCost { joint_motors, network_outputs, motors_and_limits };
constexpr auto enum_names(TorqueCost) {
  return std::array{std::pair{TorqueCost::joint_motors, "joint_motors"},
                    std::pair{TorqueCost::network_outputs, "network_outputs"},
                    std::pair{TorqueCost::motors_and_limits, "motors_and_limits"}};
}

/// Everything about a trial except the controller and the terrain seed: the shared rules
/// (rules.hpp: terrain, torque_budget, time_cap, stall; 2D defaults paper2d and 3000 N m s, the
/// paper's LPD budget; 1000 for FIL, Section 2.7.3) and the 2D walker's own keys.
struct TrialConfig : TrialRules {
  TrialConfig() {
    terrain.preset = "paper2d";
    torque_budget_Nms = 3000;
  }
  model2d::Human2dParams model;      ///< Tables 1 and 2 by default
  /// J, >= 0: also end the trial once the actuators' positive work reaches this (0: off). Not in
  /// the paper; a diagnostic that makes fitness the distance per unit of positive work, i.e. the
  /// inverse of C_mt (docs/REPRODUCTION.md, experiment E6)
  double work_budget_J = 0;
  bool joint_limits = true;          ///< the Table 2 soft limits
  /// Count the soft limits' torques as the joint motors' own in the torque cost (Eq. 4), the
  /// positive work and C_mt: the reading where the limits are PD controllers run by the motors
  /// (Section 2.1). Off (the default): the limits are passive and free (docs/REPRODUCTION.md E25)
  bool count_limit_torques = false;
  TorqueCost torque_cost = TorqueCost::joint_motors;  ///< Eq. 4's sum: motors or network outputs
  model2d::IntegratorConfig integrator;  ///< semi-implicit Euler, 0.2 ms, implicit damping
  FallConfig fall;
  StartConfig start;
  /// auto: batched on the CPU's widest SIMD target; off: one trial at a time
  SimdMode simd = SimdMode::auto_select;
  template <class V>
  void visit(V& v) {
    v("model", model);
    visit_rules(v, [&](V& w) { w("work_budget", work_budget_J, at_least(0, "J")); });
    v("joint_limits", joint_limits);
    v("count_limit_torques", count_limit_torques);
    v("torque_cost", torque_cost);
    v("integrator", integrator);
    v("fall", fall);
    v("start", start);
    v("simd", simd);
  }
};

/// Reads a trial config file (empty path: the built-in defaults) with `--set key=value`
/// overrides and validates it (ranges, the terrain preset exists, the step count of the time cap
/// is sane). Throws InputError naming file, line and key.
TrialConfig load_trial_config(const std::string& path,
                              const std::vector<std::string>& overrides = {});

/// The cross-field checks of a trial config read from doc, whose keys sit under key_prefix
/// (e.g. "trial." in an experiment config). Throws InputError.
void check_trial_config(const TrialConfig& config, const YamlDoc& doc,
                        const std::string& key_prefix);

// ---- the trial ----------------------------------------------------------------------------------

/// Runs one trial of the controller on the ground from the standing pose at config.start.hip_x.
/// The model must be make_model(config.model) (or any model: its parameters are used as given);
/// the controller must have the 2D layout (std::invalid_argument otherwise). Allocation-free
/// inside the loop; deterministic: the same arguments give the same bits. The loop's body is
/// Trial2dStepper (stepper.hpp), which other drivers (the Gymnasium environment) share.
TrialOutcome run_trial(const model2d::Model2d& model,
                       const control::LinearReactiveController& controller,
                       const terrain::Profile& ground, const TrialConfig& config,
                       KinematicsSink* sink = nullptr);

}  // namespace lrwalk::trial
