// One walking trial of the 2D walker under a linear reactive controller, and the paper's metrics.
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

namespace lrwalk::trial {

// ---- configuration ------------------------------------------------------------------------------

/// The ground of a trial: a terrain preset (terrain/<name>.yaml, e.g. paper2d or flat) or a
/// preset file, generated anew for every trial from the trial's seed (evaluate.hpp).
struct TrialTerrainConfig {
  std::string preset = "paper2d";
  std::optional<double> length_m;  ///< overrides the preset's profile length, m, > 0
  template <class V>
  void visit(V& v) {
    v("preset", preset);
    v("length", length_m, above(0, "m"));
  }
};

/// Ends a trial in which the walker stopped making progress (e.g. stands still, or shuffles on
/// the spot): the hip advanced less than min_progress in x over the last `window` seconds.
/// Not a fall: the trial ends with the distance covered so far. The hip x is sampled 50 times per
/// window (the window is rounded to a whole number of integrator steps per sample) and the rule
/// is checked at every sample from t = window on.
struct StallConfig {
  double window_s = 5.0;         ///< s, >= 0; 0 disables the rule
  double min_progress_m = 0.05;  ///< m, >= 0
  template <class V>
  void visit(V& v) {
    v("window", window_s, at_least(0, "s"));
    v("min_progress", min_progress_m, at_least(0, "m"));
  }
};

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

/// Everything about a trial except the controller and the terrain seed.
struct TrialConfig {
  model2d::Human2dParams model;      ///< Tables 1 and 2 by default
  TrialTerrainConfig terrain;
  double torque_budget_Nms = 3000;   ///< C_tau, N m s, > 0: 3000 for LPD, 1000 for FIL (2.7.3)
  double time_cap_s = 60;            ///< s, > 0: a walker that never spends its budget ends here
  /// J, >= 0: also end the trial once the actuators' positive work reaches this (0: off). Not in
  /// the paper; a diagnostic that makes fitness the distance per unit of positive work, i.e. the
  /// inverse of C_mt (docs/REPRODUCTION.md, experiment E6)
  double work_budget_J = 0;
  StallConfig stall;
  bool joint_limits = true;          ///< the Table 2 soft limits
  model2d::IntegratorConfig integrator;  ///< semi-implicit Euler, 0.2 ms, implicit damping
  FallConfig fall;
  StartConfig start;
  /// auto: batched on the CPU's widest SIMD target; off: one trial at a time
  SimdMode simd = SimdMode::auto_select;
  template <class V>
  void visit(V& v) {
    v("model", model);
    v("terrain", terrain);
    v("torque_budget", torque_budget_Nms, above(0, "N m s"));
    v("time_cap", time_cap_s, above(0, "s"));
    v("work_budget", work_budget_J, at_least(0, "J"));
    v("stall", stall);
    v("joint_limits", joint_limits);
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

// ---- outcome ------------------------------------------------------------------------------------

/// Why a trial ended. flight ... diverged and torso_roll are falls; budget, time_cap and stalled
/// are normal ends.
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
                    std::pair{EndReason::torso_roll, "torso_roll"}};
}
inline constexpr int kNumEndReasons = 10;
/// True for the reasons that are falls.
constexpr bool is_fall(EndReason r) {
  return r == EndReason::flight || r == EndReason::hip_low || r == EndReason::torso_angle ||
         r == EndReason::body_contact || r == EndReason::diverged || r == EndReason::torso_roll;
}

/// Why a walker fell, classified from the last moments of the trial (trial3d/fall_cause.hpp,
/// rules in docs/MODEL3D.md "Fall causes"). The 2D trial does not classify: its falls are
/// `unclassified`.
enum class FallCause {
  none,            ///< not a fall
  unclassified,    ///< a fall of a trial that does not classify (2D)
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
  FallCause fall_cause = FallCause::none;  ///< why it fell (`unclassified` in 2D)
  int stance_phases = 0;  ///< 3D: stance phases begun (touch-downs after >= 0.05 s in the air)
  int stance_breaks = 0;  ///< 3D: stance phases in which the foot lost all contact for < 0.05 s
  int swing_scuffs = 0;   ///< 3D: swing-foot scuffs (trial3d/fall_cause.hpp)
};

// ---- accounting (factored out of the loop so that it can be tested on its own) ------------------

/// Torque cost and positive work of the actuators, integrated step by step.
struct TrialAccounting {
  double torque_cost_Nms = 0.0;  ///< Eq. 4: sum_n int |tau_n| dt
  double positive_work_J = 0.0;  ///< sum_j int max(0, tau_j phi'_j) dt
  /// Adds one step of length dt with constant actuator torques and joint rates (same order;
  /// joint-limit torques are not actuators and are not counted). The trials pass the mean rate
  /// over the step, (phi(t + dt) - phi(t)) / dt, which makes the work that of the step's constant
  /// torque exactly, whatever the integrator.
  void add_step(std::span<const double> torque_Nm, std::span<const double> joint_rate_radps,
                double dt_s) {
    double cost = 0.0, work = 0.0;
    for (std::size_t j = 0; j < torque_Nm.size(); ++j) {
      cost += std::abs(torque_Nm[j]);
      const double p = torque_Nm[j] * joint_rate_radps[j];
      work += p > 0.0 ? p : 0.0;
    }
    torque_cost_Nms += cost * dt_s;
    positive_work_J += work * dt_s;
  }
  /// The 2D walker's six joints (Joint6 order).
  void add_step(const model2d::Joint6& torque_Nm, const model2d::Joint6& joint_rate_radps,
                double dt_s) {
    add_step(std::span<const double>(torque_Nm.data(), model2d::kNumJoints),
             std::span<const double>(joint_rate_radps.data(), model2d::kNumJoints), dt_s);
  }
};

/// The stall rule of StallConfig: the hip x is sampled every window / kSamples seconds (rounded
/// to whole steps) into a ring; after each sample from t = window on, the walker has stalled when
/// it advanced less than min_progress since the sample one window back.
class StallMonitor {
 public:
  static constexpr int kSamples = 50;
  StallMonitor(const StallConfig& config, double dt_s, double x0_m);
  /// Call after every step with the hip x; true when the walker has stalled.
  bool after_step(double x_m);

 private:
  bool on_;
  double min_progress_m_;
  long long every_;
  long long to_sample_;
  int samples_ = 0;  // samples taken after the start
  int slot_ = 0;     // ring index of the newest sample
  std::array<double, kSamples + 1> x_{};
};

/// The normal ends of a trial after its step k (0-based), checked in this order: the torque
/// budget spent (Section 2.7.2) or the positive-work budget (when > 0), the time cap of max_steps
/// steps, no progress (the stall rule, fed the hip x). EndReason::none while the trial goes on.
inline EndReason normal_end(const TrialAccounting& acc, double torque_budget_Nms, long long k,
                            long long max_steps, StallMonitor& stall, double hip_x_m,
                            double work_budget_J = 0.0) {
  if (acc.torque_cost_Nms >= torque_budget_Nms) return EndReason::budget;
  if (work_budget_J > 0.0 && acc.positive_work_J >= work_budget_J) return EndReason::budget;
  if (k + 1 >= max_steps) return EndReason::time_cap;
  if (stall.after_step(hip_x_m)) return EndReason::stalled;
  return EndReason::none;
}

/// Heel strikes, step length and double stance from the per-step foot contact flags.
/// A heel strike is a foot touching down (heel or toe) after at least kMinAirborne_s in the air:
/// a foot that lifted off for less (a bounce or chatter of the penalty contact) does not make a
/// new step. Step length pairs consecutive strikes of different feet only (a foot striking twice
/// in a row replaces its own earlier strike).
struct GaitAccounting {
  /// A swing shorter than this is a bounce, s (a walking swing lasts ~0.4 s).
  static constexpr double kMinAirborne_s = 0.05;
  /// Adds the interval [t, t + dt) in which the feet have the given contact flags; ankle_x are
  /// the ankles' x at t.
  void add_step(double t_s, double dt_s, bool left_contact, bool right_contact,
                double left_ankle_x_m, double right_ankle_x_m);
  int heel_strikes = 0;
  double first_strike_t_s = -1.0;  ///< time of the first heel strike, -1 before
  double double_stance_s = 0.0;    ///< time in double stance since the first strike
  double step_length_sum_m = 0.0;  ///< sum of |ankle x distance| of alternating strikes
  int steps = 0;                   ///< number of alternating pairs in the sum
  /// Percentage of double stance from the first strike to t_end (NaN before any strike).
  double double_stance_pct(double t_end_s) const;
  /// Mean step length (NaN without a pair).
  double step_length_m() const;

 private:
  std::array<bool, 2> was_down_{true, true};    ///< each foot's flag at the previous step
  std::array<double, 2> lift_t_s_{0.0, 0.0};    ///< when each foot last lifted off
  int last_strike_leg_ = -1;
  double last_strike_x_m_ = 0.0;
  bool started_ = false;
};

/// The outcome and the paper's metrics of a trial that ended for `reason` at end_t after the hip
/// travelled distance_m in x: fitness = distance (Section 2.7.2), C_mt = positive work /
/// (weight distance) (Section 3.3), mean speed, step length and double stance (Table 5); the
/// undefined metrics are NaN (see TrialOutcome).
TrialOutcome trial_outcome(EndReason reason, double distance_m, double end_t_s,
                           const TrialAccounting& acc, const GaitAccounting& gait, double weight_N);

// ---- kinematics output --------------------------------------------------------------------------

/// One step of a trial as seen by a KinematicsSink: the state at the start of the step and what
/// acted during it.
struct KinematicsSample {
  double t_s;
  const model2d::Vec9& q;
  const model2d::Vec9& qd;
  std::array<bool, model2d::kNumContactPoints> touching;  ///< heel_l, toe_l, heel_r, toe_r at t
  control::Roles roles;               ///< the roles the controller used (contacts of the last step)
  const model2d::Joint6& torque_Nm;   ///< actuator torques (Joint6 order)
  double torque_cost_Nms;             ///< C_tau spent before this step
  double hip_x_m;
};

/// Receives every every()-th step of a trial as a Sample (the trial calls record() from its own
/// thread). The 2D trial's samples are KinematicsSample, the 3D trial's trial3d::Kinematics3dSample.
template <class Sample>
class SampleSink {
 public:
  explicit SampleSink(int every = 1) : every_(every < 1 ? 1 : every) {}
  virtual ~SampleSink() = default;
  virtual void record(const Sample& sample) = 0;
  int every() const { return every_; }

 private:
  int every_;
};
using KinematicsSink = SampleSink<KinematicsSample>;

/// Writes the samples as CSV: t, q_*, qd_* (names as the simulate trajectory), heel_l, toe_l,
/// heel_r, toe_r (0/1), stance (0 left, 1 right), double_stance (0/1), tau_* (six joints),
/// torque_cost, hip_x. The header is written on construction.
class KinematicsCsvWriter : public KinematicsSink {
 public:
  explicit KinematicsCsvWriter(std::ostream& out, int every = 1);
  void record(const KinematicsSample& sample) override;
  static std::string header();

 private:
  std::ostream& out_;
};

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
