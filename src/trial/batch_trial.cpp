#include "lrwalk/trial/batch_trial.hpp"

#include <stdexcept>
#include <vector>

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
  if (lanes == 0) throw std::invalid_argument("run_trials_batched: no lanes");
  const std::size_t n = out.size();
  std::vector<Lane> lane(lanes);  // never resized: the steppers refer to their lane's setup
  std::size_t next = 0;
  // starts the next pending trials in a lane until one is under way (begin_step done); false
  // when none is left. A trial that ends before its first step (a flight start) is recorded.
  const auto fill = [&](Lane& l) {
    l.stepper.reset();
    while (next < n) {
      l.index = next++;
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
  std::vector<Lane*> running;
  for (Lane& l : lane)
    if (fill(l)) running.push_back(&l);

  std::vector<const terrain::Profile*> grounds;
  std::vector<State2d> states;
  std::vector<Joint6> tau;
  std::vector<StepStatus> status;
  std::vector<ContactFlags> touching;
  std::array<double, kNumNetworks2d> tau_net{};
  while (!running.empty()) {
    // each lane's controller on its sensors (Eqs. 3, 5-7), then one step of all lanes together
    const std::size_t m = running.size();
    grounds.resize(m);
    states.resize(m);
    tau.resize(m);
    status.resize(m);
    touching.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      Lane& l = *running[k];
      Trial2dStepper& s = *l.stepper;
      l.setup.controller->compute(s.time_s(), s.raw_sensors(), tau_net);
      tau[k] = joint_torques(tau_net, s.roles());
      s.begin_advance(tau[k]);
      states[k] = s.state();
      grounds[k] = &l.setup.ground;
    }
    step_batch(target, model, grounds, states, tau, physics.integrator, physics.joint_limits,
               status, {}, touching);
    // the rest of each lane's step; a lane whose trial ended takes the next one
    std::size_t kept = 0;
    for (std::size_t k = 0; k < m; ++k) {
      Lane& l = *running[k];
      Trial2dStepper& s = *l.stepper;
      const bool goes_on =
          s.end_advance(states[k], status[k], touching[k]) == EndReason::none && s.begin_step();
      if (!goes_on) {
        out[l.index] = s.outcome();
        if (!fill(l)) continue;
      }
      running[kept++] = &l;
    }
    running.resize(kept);
  }
}

}  // namespace lrwalk::trial
