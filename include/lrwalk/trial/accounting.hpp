// What a trial accounts step by step, factored out of its loop so that it can be tested on its
// own: the torque cost C_tau (Eq. 4) and positive work, the stall rule, the normal ends, heel
// strikes, step length and double stance, and the outcome made of them.
#pragma once

#include <array>
#include <cassert>
#include <cmath>
#include <span>

#include "lrwalk/model2d/model.hpp"
#include "lrwalk/trial/outcome.hpp"
#include "lrwalk/trial/rules.hpp"

namespace lrwalk::trial {

/// Torque cost and positive work of the actuators, integrated step by step, and the lenient
/// readings of the work beside it (docs/REPRODUCTION.md "The definition of C_mt"): the paper does
/// not say whether joints may offset each other's work or a joint its own negative work.
struct TrialAccounting {
  /// Joints the readings can account (2D six, 3D seven).
  static constexpr std::size_t kMaxJoints = 8;
  double torque_cost_Nms = 0.0;  ///< Eq. 4: sum_n int |tau_n| dt
  double positive_work_J = 0.0;  ///< sum_j int max(0, tau_j phi'_j) dt (the C_mt of the trials)
  double net_positive_power_J = 0.0;  ///< int max(0, sum_j tau_j phi'_j) dt (a shared power bus)
  double net_work_J = 0.0;            ///< int sum_j tau_j phi'_j dt
  std::array<double, kMaxJoints> joint_net_work_J{};  ///< int tau_j phi'_j dt, joint by joint
  /// sum_j max(0, int tau_j phi'_j dt): each joint's net work over the trial, if positive (each
  /// joint regenerates its own negative work).
  double joint_net_positive_work_J() const {
    double w = 0.0;
    for (double j : joint_net_work_J) w += j > 0.0 ? j : 0.0;
    return w;
  }
  /// Adds one step of length dt with constant actuator torques and joint rates (same order;
  /// joint-limit torques are not actuators and are not counted). The trials pass the mean rate
  /// over the step, (phi(t + dt) - phi(t)) / dt, which makes the work that of the step's constant
  /// torque exactly, whatever the integrator.
  void add_step(std::span<const double> torque_Nm, std::span<const double> joint_rate_radps,
                double dt_s) {
    accumulate(torque_Nm, joint_rate_radps, dt_s, nullptr);
  }
  /// The same with the step's torque cost rate given (sum of |tau| over whatever Eq. 4 sums, N m;
  /// TorqueCost::network_outputs), the work still the joints'.
  void add_step(std::span<const double> torque_Nm, std::span<const double> joint_rate_radps,
                double dt_s, double cost) {
    accumulate(torque_Nm, joint_rate_radps, dt_s, &cost);
  }
  /// The 2D walker's six joints (Joint6 order).
  void add_step(const model2d::Joint6& torque_Nm, const model2d::Joint6& joint_rate_radps,
                double dt_s) {
    add_step(std::span<const double>(torque_Nm.data(), model2d::kNumJoints),
             std::span<const double>(joint_rate_radps.data(), model2d::kNumJoints), dt_s);
  }
  void add_step(const model2d::Joint6& torque_Nm, const model2d::Joint6& joint_rate_radps,
                double dt_s, double cost) {
    add_step(std::span<const double>(torque_Nm.data(), model2d::kNumJoints),
             std::span<const double>(joint_rate_radps.data(), model2d::kNumJoints), dt_s, cost);
  }

 private:
  /// One loop over the joints for cost, work and its readings (the hot path of every trial
  /// step); given_cost_Nm, when set, replaces the sum of |tau|.
  void accumulate(std::span<const double> torque_Nm, std::span<const double> joint_rate_radps,
                  double dt_s, const double* given_cost_Nm) {
    assert(torque_Nm.size() <= kMaxJoints && joint_rate_radps.size() == torque_Nm.size());
    double cost = 0.0, work = 0.0, net = 0.0;
    for (std::size_t j = 0; j < torque_Nm.size(); ++j) {
      if (given_cost_Nm == nullptr) cost += std::abs(torque_Nm[j]);
      const double p = torque_Nm[j] * joint_rate_radps[j];
      work += p > 0.0 ? p : 0.0;
      net += p;
      joint_net_work_J[j] += p * dt_s;
    }
    if (given_cost_Nm != nullptr) cost = *given_cost_Nm;
    torque_cost_Nms += cost * dt_s;
    positive_work_J += work * dt_s;
    net_positive_power_J += (net > 0.0 ? net : 0.0) * dt_s;
    net_work_J += net * dt_s;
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
  if (work_budget_J > 0.0 && acc.positive_work_J >= work_budget_J) return EndReason::work_budget;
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
/// (weight distance) (Section 3.3) and its three lenient readings, mean speed, step length and
/// double stance (Table 5); the undefined metrics are NaN (see TrialOutcome).
TrialOutcome trial_outcome(EndReason reason, double distance_m, double end_t_s,
                           const TrialAccounting& acc, const GaitAccounting& gait, double weight_N);

}  // namespace lrwalk::trial
