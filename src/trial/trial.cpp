#include "lrwalk/trial/trial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "lrwalk/core/io.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/batch_trial.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/stepper.hpp"

namespace lrwalk::trial {

using namespace model2d;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ---- configuration ------------------------------------------------------------------------------

void check_trial_config(const TrialConfig& c, const YamlDoc& doc, const std::string& prefix) {
  if (const char* lim = model2d::inverted_joint_limit(c.model))
    fail_at_key(doc, prefix + "model." + lim, "min <= max", "min > max");
  if (c.count_limit_torques && c.torque_cost != TorqueCost::joint_motors)
    fail_at_key(doc, prefix + "torque_cost", "joint_motors when count_limit_torques is true",
                enum_name(c.torque_cost));
  check_trial_rules(
      c, c.integrator.dt_s, "integrator.dt", doc, prefix,
      [](const std::string& preset) { (void)terrain::load_terrain_preset(preset); },
      "a terrain preset name (e.g. paper2d, flat) or file");
}

TrialConfig load_trial_config(const std::string& path, const std::vector<std::string>& overrides) {
  return load_trial_config_file<TrialConfig>(path, overrides, "<built-in trial defaults>",
                                             check_trial_config);
}

// ---- accounting ---------------------------------------------------------------------------------

StallMonitor::StallMonitor(const StallConfig& c, double dt_s, double x0_m)
    : on_(c.window_s > 0.0), min_progress_m_(c.min_progress_m),
      every_(std::max(1LL, std::llround(c.window_s / dt_s / kSamples))), to_sample_(every_) {
  x_[0] = x0_m;
}

bool StallMonitor::after_step(double x_m) {
  if (!on_ || --to_sample_ != 0) return false;
  // the ring holds the last kSamples + 1 samples: the oldest is one window back
  to_sample_ = every_;
  slot_ = slot_ == kSamples ? 0 : slot_ + 1;
  x_[slot_] = x_m;
  const int oldest = slot_ == kSamples ? 0 : slot_ + 1;
  return ++samples_ >= kSamples && x_m - x_[oldest] < min_progress_m_;
}

void GaitAccounting::add_step(double t_s, double dt_s, bool left_contact, bool right_contact,
                              double left_ankle_x_m, double right_ankle_x_m) {
  const std::array<bool, 2> down{left_contact, right_contact};
  const std::array<double, 2> ankle_x{left_ankle_x_m, right_ankle_x_m};
  for (int leg = 0; leg < 2; ++leg) {
    if (was_down_[leg] && !down[leg]) lift_t_s_[leg] = t_s;
    // a touch-down after a real swing is a heel strike; a short hop is a bounce
    if (!was_down_[leg] && down[leg] && t_s - lift_t_s_[leg] >= kMinAirborne_s) {
      ++heel_strikes;
      if (!started_) {
        started_ = true;
        first_strike_t_s = t_s;
      }
      if (last_strike_leg_ >= 0 && last_strike_leg_ != leg) {
        step_length_sum_m += std::abs(ankle_x[leg] - last_strike_x_m_);
        ++steps;
      }
      last_strike_leg_ = leg;
      last_strike_x_m_ = ankle_x[leg];
    }
    was_down_[leg] = down[leg];
  }
  if (started_ && left_contact && right_contact) double_stance_s += dt_s;
}

double GaitAccounting::double_stance_pct(double t_end_s) const {
  const double span = t_end_s - first_strike_t_s;
  if (!started_ || !(span > 0.0)) return kNaN;
  return 100.0 * double_stance_s / span;
}

double GaitAccounting::step_length_m() const {
  return steps > 0 ? step_length_sum_m / steps : kNaN;
}

TrialOutcome trial_outcome(EndReason reason, double distance_m, double end_t_s,
                           const TrialAccounting& acc, const GaitAccounting& gait,
                           double weight_N) {
  TrialOutcome out;
  out.reason = reason;
  out.fell = is_fall(reason);
  out.fall_cause = out.fell ? FallCause::unclassified : FallCause::none;
  out.distance_m = distance_m;
  out.fitness_m = distance_m;
  out.sim_time_s = end_t_s;
  out.torque_cost_Nms = acc.torque_cost_Nms;
  out.positive_work_J = acc.positive_work_J;
  const auto cmt_of = [&](double work_J) {
    return distance_m > 0.0 ? work_J / (weight_N * distance_m) : kNaN;
  };
  out.cmt = cmt_of(acc.positive_work_J);
  out.cmt_net_power = cmt_of(acc.net_positive_power_J);
  out.cmt_joint_net = cmt_of(acc.joint_net_positive_work_J());
  out.cmt_net = cmt_of(acc.net_work_J);
  out.mean_speed_mps = end_t_s > 0.0 ? distance_m / end_t_s : kNaN;
  out.heel_strikes = gait.heel_strikes;
  out.step_length_m = gait.step_length_m();
  out.double_stance_pct = gait.double_stance_pct(end_t_s);
  return out;
}

// ---- kinematics output --------------------------------------------------------------------------

KinematicsCsvWriter::KinematicsCsvWriter(std::ostream& out, int every)
    : KinematicsSink(every), out_(out) {
  out_ << header();
}

std::string KinematicsCsvWriter::header() {
  CsvRow r;
  r.add("t");
  for (const char* n : kCoordNames) r.add(std::string("q_") + n);
  for (const char* n : kCoordNames) r.add(std::string("qd_") + n);
  for (const char* n : kContactNames) r.add(n);
  r.add("stance").add("double_stance");
  for (const char* n : kJointNames) r.add(std::string("tau_") + n);
  r.add("torque_cost").add("hip_x");
  return r.take();
}

void KinematicsCsvWriter::record(const KinematicsSample& s) {
  CsvRow r;
  r.add(s.t_s);
  for (int i = 0; i < kNumCoords; ++i) r.add(s.q[i]);
  for (int i = 0; i < kNumCoords; ++i) r.add(s.qd[i]);
  for (bool t : s.touching) r.add(t ? 1 : 0);
  r.add(static_cast<int>(s.roles.stance)).add(s.roles.double_stance ? 1 : 0);
  for (int j = 0; j < kNumJoints; ++j) r.add(s.torque_Nm[j]);
  r.add(s.torque_cost_Nms).add(s.hip_x_m);
  out_ << r.take();
}

// ---- the trial ----------------------------------------------------------------------------------

TrialOutcome run_trial(const Model2d& model, const control::LinearReactiveController& controller,
                       const terrain::Profile& ground, const TrialConfig& cfg,
                       KinematicsSink* sink) {
  check_2d_controller(controller);
  // the loop: contacts -> roles -> sense (begin_step) -> controller -> joint torques -> step,
  // account, fall rules (advance)
  Trial2dStepper stepper(model, ground, cfg, sink);
  std::array<double, kNumNetworks2d> tau_net{};
  while (stepper.begin_step()) {
    controller.compute(stepper.time_s(), stepper.raw_sensors(), tau_net);
    if (stepper.advance(joint_torques(tau_net, stepper.roles())) != EndReason::none) break;
  }
  return stepper.outcome();
}

}  // namespace lrwalk::trial
