// A 2D trial taken one integrator step at a time: the body of run_trial's loop (trial.hpp) as a
// class that owns the walker's state, its roles and the trial's accounting, so that the torques
// of a step can come from the linear reactive controller (run_trial) or from outside (the
// Gymnasium environment of the Python module, docs/PYTHON.md). One source of truth: run_trial is
//   while (stepper.begin_step()) stepper.advance(torques from the controller);
#pragma once

#include <array>

#include "lrwalk/control/roles.hpp"
#include "lrwalk/model2d/dynamics.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/profile.hpp"
#include "lrwalk/trial/fall_cause.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

class Trial2dStepper {
 public:
  /// The walker standing at config.start.hip_x on the ground. model, ground and config must
  /// outlive the stepper (they are kept by reference, never written).
  Trial2dStepper(const model2d::Model2d& model, const terrain::Profile& ground,
                 const TrialConfig& config, KinematicsSink* sink = nullptr);

  /// Starts a step: the stance/swing roles from the contacts of the last step (Section 2.4) and
  /// the raw sensor values under them. False when the trial has ended (then or before: a flight
  /// phase ends it here).
  bool begin_step();
  /// begin_step() with the ankles' x of state() given (model2d::ankle_x_m of legs 0 and 1, as
  /// the batched step computes them on its lanes: the same bits).
  bool begin_step(const std::array<double, 2>& ankle_x_m);
  /// Ends the step begun by begin_step with these actuator torques (Joint6 order, N m): one
  /// integrator step, the accounting (Eq. 4, Section 3.3), the fall rules and the normal ends.
  /// Returns why the trial ended, EndReason::none while it goes on.
  EndReason advance(const model2d::Joint6& torque_Nm);

  /// advance() in two halves around its integrator step, for a driver that steps many walkers
  /// together (trial/batch_trial.hpp): begin_advance(tau) returns the walker's state, which the
  /// driver steps in place exactly as advance() would (model2d::step_batch gives step()'s bits),
  /// then end_advance takes the step's status and which contact points its dynamics found
  /// touching and does the rest of advance(). Call begin_advance only while !ended(), and
  /// nothing else between the two.
  model2d::State2d& begin_advance(const model2d::Joint6& torque_Nm);
  EndReason end_advance(model2d::StepStatus status,
                        const std::array<bool, model2d::kNumContactPoints>& touching);

  /// The roles and the raw sensor values (trial::sense) of the step begun last.
  const control::Roles& roles() const { return roles_; }
  const std::array<double, trial::kNumInputs2d>& raw_sensors() const { return raw_; }
  /// The walker's state (after the last step).
  const model2d::State2d& state() const { return s_; }
  double time_s() const { return s_.t_s; }
  /// Which contact points touch the ground in the state (heel_l, toe_l, heel_r, toe_r).
  std::array<bool, model2d::kNumContactPoints> touching() const {
    return {ev_.contacts[model2d::kHeelL].touching, ev_.contacts[model2d::kToeL].touching,
            ev_.contacts[model2d::kHeelR].touching, ev_.contacts[model2d::kToeR].touching};
  }
  /// Torque cost spent so far (Eq. 4), N m s, and hip x travelled, m.
  double torque_cost_Nms() const { return acc_.torque_cost_Nms; }
  double distance_m() const { return end_x_ - x0_; }
  bool ended() const { return reason_ != EndReason::none; }
  EndReason reason() const { return reason_; }
  /// The outcome and metrics of the trial so far (final once ended()).
  TrialOutcome outcome() const;

 private:
  const model2d::Model2d& model_;
  const terrain::Profile& ground_;
  const TrialConfig& cfg_;
  KinematicsSink* sink_;
  double dt_, inv_dt_;
  long long max_steps_;
  int sink_every_;
  int to_sample_ = 0;
  double knee_check_below_m_;
  double x0_;
  model2d::State2d s_;
  model2d::DynamicsEval ev_;
  StallMonitor stall_;
  TrialAccounting acc_;
  GaitAccounting gait_;
  FallCauseMonitor fall_cause_;  // fed the state at the start of every step (begin_step)
  control::Leg stance_ = control::Leg::left;
  control::Roles roles_;
  trial::FootContacts fc_;
  std::array<double, trial::kNumInputs2d> raw_{};
  double airborne_s_ = 0.0;  // time since the last step with a foot on the ground
  long long k_ = 0;  // the step begun last
  // the step under way (begin_advance to end_advance)
  model2d::Joint6 tau_;
  model2d::Vec9 q_before_, qd_before_;
  double t_before_ = 0.0, cost_before_ = 0.0;
  EndReason finish_step(model2d::StepStatus status);
  EndReason reason_ = EndReason::none;
  double end_x_, end_t_ = 0.0;
};

}  // namespace lrwalk::trial
