// The outcome of a trial, 2D or 3D: why it ended, why the walker fell, and the paper's metrics
// (Sections 2.7.2, 3.3, 3.4; Table 5).
#pragma once

#include <array>
#include <utility>

namespace lrwalk::trial {

/// Why a trial ended. flight ... diverged and torso_roll are falls; budget, time_cap, stalled,
/// terrain_end and work_budget are normal ends.
enum class EndReason {
  none,          ///< not ended (default value only)
  flight,        ///< no foot on the ground (Section 2.4: flight is not permitted)
  hip_low,       ///< hip below fall.min_hip_height over the terrain
  torso_angle,   ///< |torso angle| beyond fall.max_torso_angle
  body_contact,  ///< a knee or the hip below the terrain
  diverged,      ///< the integrator produced a non-finite or absurd state
  budget,        ///< the joint torque budget C_tau is spent (the paper's normal end)
  time_cap,      ///< time_cap reached with budget left
  stalled,       ///< no progress over stall.window
  torso_roll,    ///< 3D: |torso roll| beyond fall.max_torso_roll (toppling sideways)
  terrain_end,   ///< 3D: the hip came within kTerrainEndMargin_m of the heightfield's last column
  work_budget,   ///< 2D: the actuators' positive work reached trial.work_budget (not the paper's)
};
constexpr auto enum_names(EndReason) {
  return std::array{std::pair{EndReason::none, "none"},
                    std::pair{EndReason::flight, "flight"},
                    std::pair{EndReason::hip_low, "hip_low"},
                    std::pair{EndReason::torso_angle, "torso_angle"},
                    std::pair{EndReason::body_contact, "body_contact"},
                    std::pair{EndReason::diverged, "diverged"},
                    std::pair{EndReason::budget, "budget"},
                    std::pair{EndReason::time_cap, "time_cap"},
                    std::pair{EndReason::stalled, "stalled"},
                    std::pair{EndReason::torso_roll, "torso_roll"},
                    std::pair{EndReason::terrain_end, "terrain_end"},
                    std::pair{EndReason::work_budget, "work_budget"}};
}
inline constexpr int kNumEndReasons = 12;
/// True for the reasons that are falls.
constexpr bool is_fall(EndReason r) {
  return r == EndReason::flight || r == EndReason::hip_low || r == EndReason::torso_angle ||
         r == EndReason::body_contact || r == EndReason::diverged || r == EndReason::torso_roll;
}

/// Why a walker fell, classified from the last moments of the trial (trial/fall_cause.hpp, rules
/// in docs/MODEL3D.md "Fall causes", the 2D thresholds in docs/MODEL2D.md "Fall causes").
enum class FallCause {
  none,            ///< not a fall
  unclassified,    ///< a fall that no rule names (an outcome made without a FallCauseMonitor)
  rebound,         ///< flight: the last foot left the ground soon after touching down
  running_flight,  ///< flight: the last foot pushed off after a full stance, hip moving up
  flight,          ///< flight, neither a rebound nor a running flight
  trip,            ///< any fall soon after the swing foot scuffed the ground
  topple,          ///< torso roll beyond fall.max_torso_roll (sideways)
  body_contact,    ///< a link other than the feet in the ground
  collapse,        ///< hip below fall.min_hip_height
  pitch_over,      ///< torso pitch beyond fall.max_torso_pitch
  diverged,        ///< the simulation diverged
};
constexpr auto enum_names(FallCause) {
  return std::array{std::pair{FallCause::none, "none"},
                    std::pair{FallCause::unclassified, "unclassified"},
                    std::pair{FallCause::rebound, "rebound"},
                    std::pair{FallCause::running_flight, "running_flight"},
                    std::pair{FallCause::flight, "flight"},
                    std::pair{FallCause::trip, "trip"},
                    std::pair{FallCause::topple, "topple"},
                    std::pair{FallCause::body_contact, "body_contact"},
                    std::pair{FallCause::collapse, "collapse"},
                    std::pair{FallCause::pitch_over, "pitch_over"},
                    std::pair{FallCause::diverged, "diverged"}};
}
inline constexpr int kNumFallCauses = 11;

/// The result of one trial. Metrics that are undefined for a trial are NaN: cmt when the hip did
/// not move forward, step_length with fewer than two alternating heel strikes, double_stance_pct
/// before the first heel strike.
struct TrialOutcome {
  double fitness_m = 0.0;         ///< distance travelled by the hip in x (Section 2.7.2), m
  bool fell = false;
  EndReason reason = EndReason::none;
  double cmt = 0.0;               ///< positive actuator work / (total weight * distance), 1
  double mean_speed_mps = 0.0;    ///< distance / sim_time, m/s
  double step_length_m = 0.0;     ///< mean ankle-x distance between alternating heel strikes, m
  double double_stance_pct = 0.0; ///< % of the time after the first heel strike with both feet down
  int heel_strikes = 0;           ///< touch-downs of a foot that had been in the air
  double torque_cost_Nms = 0.0;   ///< C_tau spent (Eq. 4), N m s
  double sim_time_s = 0.0;        ///< simulated time at the end, s
  double distance_m = 0.0;        ///< hip x at the end minus hip x at the start, m
  double positive_work_J = 0.0;   ///< positive mechanical work of the six actuators, J
  /// The lenient readings of C_mt (docs/REPRODUCTION.md "The definition of C_mt"), each the work
  /// over (total weight * distance) like cmt, NaN with it: the net positive power
  /// int max(0, sum_j tau_j phi'_j) dt, each joint's net work if positive
  /// sum_j max(0, int tau_j phi'_j dt), and the net work int sum_j tau_j phi'_j dt.
  double cmt_net_power = 0.0;
  double cmt_joint_net = 0.0;
  double cmt_net = 0.0;
  FallCause fall_cause = FallCause::none;  ///< why it fell (trial/fall_cause.hpp)
  int stance_phases = 0;  ///< 3D: stance phases begun (touch-downs after >= 0.05 s in the air)
  int stance_breaks = 0;  ///< 3D: stance phases in which the foot lost all contact for < 0.05 s
  int swing_scuffs = 0;   ///< 3D: swing-foot scuffs (trial3d/fall_cause.hpp)
};

}  // namespace lrwalk::trial
