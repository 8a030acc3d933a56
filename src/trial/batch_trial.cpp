#include "lrwalk/trial/batch_trial.hpp"

#include <stdexcept>
#include <vector>

#include "lrwalk/control/controller_lanes.hpp"
#include "lrwalk/model2d/batch.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/stepper.hpp"

namespace lrwalk::trial {

using namespace model2d;

namespace {

// one lane: the trial it runs (or none)
struct Lane {
  TrialSetup setup;
  std::optional<Trial2dStepper> stepper;
  std::size_t index = 0;
};

bool same_physics(const TrialConfig& a, const TrialConfig& b) {
  return a.integrator.method == b.integrator.method && a.integrator.dt_s == b.integrator.dt_s &&
         a.integrator.implicit_contact_damping == b.integrator.implicit_contact_damping &&
         a.joint_limits == b.joint_limits;
}

}  // namespace

void check_2d_controller(const control::LinearReactiveController& controller) {
  const control::ChannelLayout& layout = controller.genotype().layout;
  if (layout.num_inputs() != kNumInputs2d || layout.num_networks() != kNumNetworks2d)
    throw std::invalid_argument("run_trial: the controller's layout is not the 2D layout (" +
                                std::to_string(layout.num_inputs()) + " inputs, " +
                                std::to_string(layout.num_networks()) + " networks)");
}

void run_trials_batched(const core::SimdTarget& target, std::size_t lanes, const Model2d& model,
                        const TrialConfig& physics, const TrialSource& source,
                        std::span<TrialOutcome> out) {
  std::atomic<std::size_t> next{0};
  run_trials_batched(target, lanes, model, physics, source, out, next);
}

void run_trials_batched(const core::SimdTarget& target, std::size_t lanes, const Model2d& model,
                        const TrialConfig& physics, const TrialSource& source,
                        std::span<TrialOutcome> out, std::atomic<std::size_t>& next) {
  if (lanes == 0) throw std::invalid_argument("run_trials_batched: no lanes");
  const std::size_t n = out.size();
  std::vector<Lane> lane(lanes);  // never resized: the steppers refer to their lane's setup
  // starts the next pending trials in a lane until one is under way (begin_step done); false
  // when none is left. A trial that ends before its first step (a flight start) is recorded.
  const auto fill = [&](Lane& l) {
    l.stepper.reset();
    for (std::size_t i = next++; i < n; i = next++) {
      l.index = i;
      source(l.index, l.setup);
      check_2d_controller(*l.setup.controller);
      if (!same_physics(l.setup.config, physics))
        throw std::invalid_argument("run_trials_batched: a trial's integrator or joint limits "
                                    "differ from the batch's");
      l.stepper.emplace(model, l.setup.ground, l.setup.config);
      if (l.stepper->begin_step()) return true;
      out[l.index] = l.stepper->outcome();
    }
    l.stepper.reset();
    return false;
  };
  // the lanes' controllers, structure-of-arrays: slot k is lane[k]
  control::ControllerLanes controllers(sensor_layout(), lanes);
  const std::size_t stride = controllers.stride();
  std::vector<std::size_t> running;  // the slots under way
  for (std::size_t k = 0; k < lanes; ++k)
    if (fill(lane[k])) {
      controllers.set(k, *lane[k].setup.controller);
      running.push_back(k);
    }

  std::vector<const terrain::Profile*> grounds;
  std::vector<State2d*> states;  // the lanes' own states (their steppers'), stepped in place
  std::vector<Joint6> tau;
  std::vector<StepStatus> status;
  std::vector<ContactFlags> touching;
  std::vector<AnklesX> ankle_x;
  std::vector<double> t_s(stride, 0.0), raw(kNumInputs2d * stride, 0.0),
      tau_net(kNumNetworks2d * stride, 0.0);
  std::array<double, kNumNetworks2d> tau_lane{};
  // a slot whose trial ended: its outcome, and the next pending trial; false when none is left
  const auto goes_on_after_end = [&](std::size_t k) {
    Lane& l = lane[k];
    out[l.index] = l.stepper->outcome();
    if (!fill(l)) return false;
    controllers.set(k, *l.setup.controller);
    return true;
  };
  while (!running.empty()) {
    const std::size_t m = running.size();
    if (2 * m < target.lanes) {
      // the batch's tail: one register step costs about as much as a third of its lanes'
      // scalar steps (BM_WalkerStep), so fewer than half the lanes go on one by one, by
      // run_trial's own loop (the same bits either way)
      std::size_t kept = 0;
      for (const std::size_t k : running) {
        Trial2dStepper& s = *lane[k].stepper;
        lane[k].setup.controller->compute(s.time_s(), s.raw_sensors(), tau_lane);
        const bool goes_on =
            s.advance(joint_torques(tau_lane, s.roles())) == EndReason::none && s.begin_step();
        if (goes_on || goes_on_after_end(k)) running[kept++] = k;
      }
      running.resize(kept);
      continue;
    }
    // the lanes' controllers on their sensors together (Eqs. 3, 5-7), then one step of all
    // lanes together
    for (const std::size_t k : running) {
      const Trial2dStepper& s = *lane[k].stepper;
      t_s[k] = s.time_s();
      for (int i = 0; i < kNumInputs2d; ++i) raw[i * stride + k] = s.raw_sensors()[i];
    }
    controllers.compute(target, t_s, raw, tau_net);
    grounds.resize(m);
    states.resize(m);
    tau.resize(m);
    status.resize(m);
    touching.resize(m);
    ankle_x.resize(m);
    // (two loops: begin_advance's wide loads of a lane's torques come long after their narrow
    // stores, which a load right after them would wait for)
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = running[j];
      for (int net = 0; net < kNumNetworks2d; ++net) tau_lane[net] = tau_net[net * stride + k];
      tau[j] = joint_torques(tau_lane, lane[k].stepper->roles());
    }
    for (std::size_t j = 0; j < m; ++j) {
      Lane& l = lane[running[j]];
      states[j] = &l.stepper->begin_advance(tau[j]);
      grounds[j] = &l.setup.ground;
    }
    step_batch(target, model, grounds, states, tau, physics.integrator, physics.joint_limits,
               status, {}, touching, ankle_x);
    // the rest of each lane's step; a lane whose trial ended takes the next one
    std::size_t kept = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = running[j];
      Trial2dStepper& s = *lane[k].stepper;
      const bool goes_on =
          s.end_advance(status[j], touching[j]) == EndReason::none &&
          s.begin_step(ankle_x[j]);
      if (goes_on || goes_on_after_end(k)) running[kept++] = k;
    }
    running.resize(kept);
  }
}

}  // namespace lrwalk::trial
