#include "lrwalk/trial/stepper.hpp"

#include <algorithm>
#include <cmath>

#include "lrwalk/core/sincos.hpp"
#include "lrwalk/model2d/integrator.hpp"
#include "lrwalk/model2d/joint_limits.hpp"
#include "lrwalk/model2d/kinematics.hpp"

namespace lrwalk::trial {

using namespace model2d;

namespace {

// true when the knee of the leg whose hip joint is q index j is below the terrain
bool knee_below_ground(const Model2d& model, const terrain::Profile& ground, const Vec9& q, int j) {
  const double thigh = q[kTorso] + q[j];
  const double l = model.params.thigh.length_m;
  const core::SinCos r = core::sin_cos(thigh);
  const double x = q[kX] + l * r.sin, y = q[kY] - l * r.cos;
  return y < ground.height(x);
}

// largest |slope| of the profile's segments (0 beyond its ends, where it is flat)
double max_abs_slope(const terrain::Profile& ground) {
  const std::vector<double>& h = ground.heights_m();
  double m = 0.0;
  for (std::size_t i = 1; i < h.size(); ++i) m = std::max(m, std::abs(h[i] - h[i - 1]));
  return h.size() < 2 ? 0.0 : m / ground.dx_m();
}

}  // namespace

Trial2dStepper::Trial2dStepper(const Model2d& model, const terrain::Profile& ground,
                               const TrialConfig& cfg, KinematicsSink* sink)
    : model_(model),
      ground_(ground),
      cfg_(cfg),
      sink_(sink),
      dt_(cfg.integrator.dt_s),
      inv_dt_(1.0 / cfg.integrator.dt_s),
      max_steps_(cfg.max_steps(cfg.integrator.dt_s)),
      // steps to the next sink sample (a counter: no division in the loop)
      sink_every_(sink ? sink->every() : 1),
      // a knee is at most a thigh length below and beside the hip, where the ground is at most
      // slope * thigh length above the ground under the hip: a hip higher than this over the
      // ground cannot have a knee in it, and the knees need not be computed
      knee_check_below_m_(model.params.thigh.length_m * (1.0 + max_abs_slope(ground)) + 1e-9),
      x0_(cfg.start.hip_x_m),
      s_(standing_state(model, x0_, ground.height(x0_))),
      stall_(cfg.stall, cfg.integrator.dt_s, x0_),
      fall_cause_(s_.q[kY], FallCauseRules::planar()),
      end_x_(x0_) {
  // the standing start; one committed evaluation registers the points already on the ground
  DynamicsOptions opt;
  opt.joint_limits = cfg.joint_limits;
  evaluate_dynamics(model, &ground, s_.q, s_.qd, Joint6::Zero(), s_.contacts, true, opt, ev_);
}

bool Trial2dStepper::begin_step() {
  if (ended()) return false;
  return begin_step({ankle_x_m(model_, s_.q, 0), ankle_x_m(model_, s_.q, 1)});
}

bool Trial2dStepper::begin_step(const std::array<double, 2>& ankle_x) {
  if (ended()) return false;
  // roles from the contacts of the last step (at the first step: of the initial state)
  fc_ = foot_contacts(touching(), ankle_x);
  // the state reached by the last step, under the stance leg that step was controlled with
  fall_cause_.after_step({s_.t_s, dt_, {fc_.left, fc_.right}, stance_, {s_.q[kKneeL], s_.q[kKneeR]},
                          ankle_x, s_.q[kY]});
  roles_ = control::assign_roles(fc_.left, fc_.right, fc_.left_ankle_x_m, fc_.right_ankle_x_m,
                                 stance_, cfg_.double_stance_roles);
  if (roles_.flight) {  // Section 2.4: a flight phase is a fall (after the grace, if any)
    if (airborne_s_ >= cfg_.fall.flight_grace_s) {
      reason_ = EndReason::flight;
      end_x_ = s_.q[kX];
      end_t_ = s_.t_s;
      return false;
    }
    airborne_s_ += dt_;
  } else {
    airborne_s_ = 0.0;
  }
  stance_ = roles_.stance;
  sense(s_.q, s_.qd, roles_, raw_);
  return true;
}

EndReason Trial2dStepper::advance(const Joint6& tau) {
  if (ended()) return reason_;
  begin_advance(tau);
  // step (ev then holds the contacts of the state at the start of the step)
  return finish_step(step(model_, &ground_, s_, tau, cfg_.integrator, cfg_.joint_limits, &ev_));
}

State2d& Trial2dStepper::begin_advance(const Joint6& tau) {
  tau_ = tau;
  q_before_ = s_.q;
  qd_before_ = s_.qd;
  t_before_ = s_.t_s;
  cost_before_ = acc_.torque_cost_Nms;
  return s_;
}

EndReason Trial2dStepper::end_advance(StepStatus status,
                                      const std::array<bool, kNumContactPoints>& touching) {
  if (ended()) return reason_;
  // only the contacts' touching flags of the step's dynamics are read after it
  for (int c = 0; c < kNumContactPoints; ++c) ev_.contacts[c].touching = touching[c];
  return finish_step(status);
}

EndReason Trial2dStepper::finish_step(StepStatus status) {
  const long long k = k_++;
  const Joint6& tau = tau_;
  const Vec9& q_before = q_before_;
  if (status == StepStatus::diverged) {  // a result, not a crash: the last sane state counts
    end_x_ = q_before[kX];
    end_t_ = t_before_;
    return reason_ = EndReason::diverged;
  }

  // account: torque cost and positive work of the step's constant torques (Eq. 4, Section 3.3)
  const Joint6 rate =
      (s_.q.segment<kNumJoints>(kHipL) - q_before.segment<kNumJoints>(kHipL)) * inv_dt_;
  if (cfg_.count_limit_torques && cfg_.joint_limits) {
    // the limits' torques of the step, as its dynamics applied them (start-of-step state)
    const Joint6 motor = tau + joint_limit_torques(model_.params, q_before, qd_before_);
    acc_.add_step(motor, rate, dt_);
  } else if (cfg_.torque_cost == TorqueCost::network_outputs) {
    acc_.add_step(tau, rate, dt_, network_output_torque_sum(tau, roles_));
  } else if (cfg_.torque_cost == TorqueCost::motors_and_limits && cfg_.joint_limits) {
    const Joint6 limit = joint_limit_torques(model_.params, q_before, qd_before_);
    acc_.add_step(tau, rate, dt_, tau.cwiseAbs().sum() + limit.cwiseAbs().sum());
  } else {
    acc_.add_step(tau, rate, dt_);
  }
  const bool left_down = ev_.contacts[kHeelL].touching || ev_.contacts[kToeL].touching;
  const bool right_down = ev_.contacts[kHeelR].touching || ev_.contacts[kToeR].touching;
  gait_.add_step(t_before_, dt_, left_down, right_down, fc_.left_ankle_x_m, fc_.right_ankle_x_m);
  if (sink_ && to_sample_-- == 0) {
    to_sample_ = sink_every_ - 1;
    sink_->record(KinematicsSample{t_before_, q_before, qd_before_, touching(), roles_, tau,
                                   cost_before_, q_before[kX]});
  }

  end_x_ = s_.q[kX];
  end_t_ = s_.t_s;
  // falls, in this order: hip low, torso angle, knee or hip in the ground
  const FallConfig& fall = cfg_.fall;
  const double hip_over_ground = s_.q[kY] - ground_.height(s_.q[kX]);
  if (hip_over_ground < fall.min_hip_height_m) return reason_ = EndReason::hip_low;
  if (std::abs(s_.q[kTorso]) > fall.max_torso_angle_rad) return reason_ = EndReason::torso_angle;
  if (fall.knee_contact && hip_over_ground < knee_check_below_m_ &&
      (hip_over_ground < 0.0 || knee_below_ground(model_, ground_, s_.q, kHipL) ||
       knee_below_ground(model_, ground_, s_.q, kHipR)))
    return reason_ = EndReason::body_contact;
  // normal ends: budget spent, time cap, no progress
  return reason_ = normal_end(acc_, cfg_.torque_budget_Nms, k, max_steps_, stall_, s_.q[kX],
                                 cfg_.work_budget_J);
}

TrialOutcome Trial2dStepper::outcome() const {
  TrialOutcome out = trial_outcome(reason_, end_x_ - x0_, end_t_, acc_, gait_,
                                   model_.total_mass_kg * model_.params.gravity_mps2);
  out.fall_cause = fall_cause_.cause(reason_);
  out.stance_phases = fall_cause_.stance_phases();
  out.stance_breaks = fall_cause_.stance_breaks();
  out.swing_scuffs = fall_cause_.swing_scuffs();
  return out;
}

}  // namespace lrwalk::trial
