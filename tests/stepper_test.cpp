// Trial2dStepper: driven by the controller's torques it is run_trial, bit for bit (with a sink);
// driven by outside torques it keeps the trial's accounting and rules, and an ended trial stays
// ended.
#include "lrwalk/trial/stepper.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/model2d/dynamics.hpp"
#include "lrwalk/walker/walker.hpp"
#include "lrwalk/trial/evaluate.hpp"

namespace lrwalk::trial {
namespace {

using namespace model2d;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// records every step's hip x
struct HipSink final : KinematicsSink {
  std::vector<double> x;
  void record(const KinematicsSample& s) override { x.push_back(s.hip_x_m); }
};

TEST(Trial2dStepper, DrivenByTheControllerItIsRunTrial) {
  const auto g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                        "/docs/results/paper_lpd_winner_seed1.yaml");
  TrialConfig cfg;
  cfg.torque_budget_Nms = 300;
  const Model2d model = make_model(cfg.model);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(cfg), 3, 1);
  const control::LinearReactiveController controller(g);
  HipSink by_trial, by_hand;
  const TrialOutcome expected = run_trial(model, controller, ground, cfg, &by_trial);

  Trial2dStepper stepper(model, ground, cfg, &by_hand);
  std::array<double, kNumNetworks2d> tau_net{};
  long long steps = 0;
  while (stepper.begin_step()) {
    controller.compute(stepper.time_s(), stepper.raw_sensors(), tau_net);
    ++steps;
    if (stepper.advance(joint_torques(tau_net, stepper.roles())) != EndReason::none) break;
  }
  const TrialOutcome got = stepper.outcome();
  EXPECT_TRUE(stepper.ended());
  EXPECT_EQ(got.reason, expected.reason);
  EXPECT_TRUE(same_bits(got.fitness_m, expected.fitness_m));
  EXPECT_TRUE(same_bits(got.torque_cost_Nms, expected.torque_cost_Nms));
  EXPECT_TRUE(same_bits(got.positive_work_J, expected.positive_work_J));
  EXPECT_EQ(by_hand.x, by_trial.x);
  EXPECT_EQ(static_cast<long long>(by_hand.x.size()), steps);
  EXPECT_GT(by_trial.x.size(), 10u);  // it ran (more than a step or two): not an empty equality
}

TEST(Trial2dStepper, OutsideTorquesAreAccountedAndAnEndedTrialStaysEnded) {
  TrialConfig cfg;
  cfg.torque_budget_Nms = 1.0;
  const Model2d model = make_model(cfg.model);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(cfg), 1, 0);
  Trial2dStepper stepper(model, ground, cfg);
  const Joint6 tau = (Joint6() << 5, -5, 0, 0, 0, 0).finished();  // 10 N m in all
  long long steps = 0;
  EndReason end = EndReason::none;
  while (end == EndReason::none && stepper.begin_step()) {
    end = stepper.advance(tau);
    ++steps;
  }
  // 10 N m for 1 N m s: the budget is spent after 0.1 s (500 steps of 0.2 ms), unless a fall
  // came first
  ASSERT_TRUE(stepper.ended());
  if (end == EndReason::budget) {
    EXPECT_EQ(steps, 500);
  }
  EXPECT_NEAR(stepper.torque_cost_Nms(), 10.0 * cfg.integrator.dt_s * static_cast<double>(steps),
              1e-9);
  const TrialOutcome before = stepper.outcome();
  EXPECT_FALSE(stepper.begin_step());
  EXPECT_EQ(stepper.advance(tau), stepper.reason());
  EXPECT_TRUE(same_bits(stepper.outcome().torque_cost_Nms, before.torque_cost_Nms));
  EXPECT_EQ(stepper.time_s(), before.sim_time_s);
}

// a trial that only its time cap ends (the budget out of reach): two accountings of one trajectory
TrialConfig capped_at(double time_cap_s) {
  TrialConfig c;
  c.torque_budget_Nms = 1e6;
  c.time_cap_s = time_cap_s;
  return c;
}

control::Genotype source_genotype(const std::string& path) {
  return walker::load_genotype(std::string(LRWALK_SOURCE_DIR) + "/" + path);
}

// Steps a trial to its end under the controller and hands f each step's motor torques, the limit
// torques the dynamics applied in it (evaluate_dynamics at the start-of-step state) and the
// mean joint rates over the step.
template <class F>
void step_with_limit_torques(Trial2dStepper& stepper, const Model2d& model,
                             const terrain::Profile& ground,
                             const control::LinearReactiveController& controller, double dt, F&& f) {
  std::array<double, kNumNetworks2d> tau_net{};
  while (stepper.begin_step()) {
    controller.compute(stepper.time_s(), stepper.raw_sensors(), tau_net);
    const Joint6 tau = joint_torques(tau_net, stepper.roles());
    const State2d before = stepper.state();
    DynamicsEval ev;
    auto contacts = before.contacts;  // not committed: only the limit torques are read
    evaluate_dynamics(model, &ground, before.q, before.qd, tau, contacts, false, {}, ev);
    const EndReason end = stepper.advance(tau);
    const Joint6 rate = (stepper.state().q - before.q).segment<kNumJoints>(kHipL) / dt;
    f(tau, ev.limit_torque_Nm, rate);
    if (end != EndReason::none) break;
  }
}

// count_limit_torques: the accounting takes each step's actuator torques plus the limit torques
// the dynamics applied in that step (evaluate_dynamics at the start-of-step state); the trajectory
// is the one without it, and the accounts differ (the walker leans on its limits, mostly pushing
// into them: the motor then delivers the difference, less than the actuator torque alone).
TEST(Trial2dStepper, CountedLimitTorquesAreThoseTheDynamicsApplied) {
  const auto g = source_genotype("docs/results/paper_lpd_winner_seed1.yaml");
  const TrialConfig passive = capped_at(3.0);
  TrialConfig counted = passive;
  counted.count_limit_torques = true;
  const Model2d model = make_model(passive.model);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(passive), 3, 1);
  const control::LinearReactiveController controller(g);
  const double dt = passive.integrator.dt_s;

  Trial2dStepper stepper(model, ground, counted);
  double cost = 0.0, work = 0.0, limit_cost = 0.0;
  step_with_limit_torques(stepper, model, ground, controller, dt,
                          [&](const Joint6& tau, const Joint6& limit, const Joint6& rate) {
                            for (int j = 0; j < kNumJoints; ++j) {
                              const double motor = tau[j] + limit[j];
                              cost += std::abs(motor) * dt;
                              work += std::max(0.0, motor * rate[j]) * dt;
                              limit_cost += std::abs(limit[j]) * dt;
                            }
                          });
  const TrialOutcome got = stepper.outcome();
  const TrialOutcome without = run_trial(model, controller, ground, passive);
  EXPECT_EQ(got.reason, without.reason);
  EXPECT_TRUE(same_bits(got.fitness_m, without.fitness_m));  // accounting only: same trajectory
  EXPECT_NEAR(got.torque_cost_Nms, cost, 1e-9 * cost);
  EXPECT_NEAR(got.positive_work_J, work, 1e-9 * work);
  EXPECT_GT(limit_cost, 1.0);  // N m s: the limits did act
  EXPECT_GT(std::abs(got.torque_cost_Nms - without.torque_cost_Nms), 1.0);
  EXPECT_TRUE(same_bits(run_trial(model, controller, ground, counted).torque_cost_Nms,
                        got.torque_cost_Nms));
}

// torque_cost: motors_and_limits pays each joint's motor and its soft limit apart (twelve
// actuators, |tau| + |tau_limit| per joint, the limit torques those the dynamics applied in the
// step); the trajectory and the work are the motors' reading's, and the cost is above both the
// motors' alone and count_limit_torques' netted one (the walker leans on its limits).
TEST(Trial2dStepper, LimitsPaidApartCostTheirOwnTorqueBesideTheMotors) {
  const auto g = source_genotype("docs/results/paper_lpd_winner_seed1.yaml");
  const TrialConfig motors = capped_at(3.0);
  TrialConfig apart = motors, netted = motors;
  apart.torque_cost = TorqueCost::motors_and_limits;
  netted.count_limit_torques = true;
  const Model2d model = make_model(motors.model);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(motors), 3, 1);
  const control::LinearReactiveController controller(g);
  const double dt = motors.integrator.dt_s;

  Trial2dStepper stepper(model, ground, apart);
  double cost = 0.0, limit_cost = 0.0;
  step_with_limit_torques(stepper, model, ground, controller, dt,
                          [&](const Joint6& tau, const Joint6& limit, const Joint6&) {
                            cost += (tau.cwiseAbs().sum() + limit.cwiseAbs().sum()) * dt;
                            limit_cost += limit.cwiseAbs().sum() * dt;
                          });
  const TrialOutcome got = stepper.outcome();
  const TrialOutcome by_motors = run_trial(model, controller, ground, motors);
  const TrialOutcome by_netted = run_trial(model, controller, ground, netted);
  EXPECT_EQ(got.reason, by_motors.reason);
  EXPECT_TRUE(same_bits(got.fitness_m, by_motors.fitness_m));  // accounting only
  EXPECT_TRUE(same_bits(got.positive_work_J, by_motors.positive_work_J));
  EXPECT_NEAR(got.torque_cost_Nms, cost, 1e-9 * cost);
  EXPECT_GT(limit_cost, 1.0);  // N m s: the limits did act
  EXPECT_NEAR(got.torque_cost_Nms, by_motors.torque_cost_Nms + limit_cost, 1e-9 * cost);
  EXPECT_GT(got.torque_cost_Nms, by_netted.torque_cost_Nms + 1.0);
  EXPECT_TRUE(same_bits(run_trial(model, controller, ground, apart).torque_cost_Nms,
                        got.torque_cost_Nms));
}

// torque_cost: network_outputs sums Eq. 4 over the six networks' outputs, recovered from the
// motors by undoing Eq. 6 (network 1's output is the two hip motors' sum, network 2's the swing
// hip's, the roles those the step's torques were computed under); the trajectory and the work are
// the motors' reading's, and on an LPD walker whose stance hip holds a leaning torso against the
// swing hip the two sums differ by several per cent.
TEST(Trial2dStepper, NetworkOutputTorqueCostSumsTheNetworksBeforeEq6) {
  const auto g = source_genotype("configs/genotypes/paper2d/lpd_seed2.yaml");
  const TrialConfig motors = capped_at(4.0);
  TrialConfig networks = motors;
  networks.torque_cost = TorqueCost::network_outputs;
  const Model2d model = make_model(motors.model);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(motors), 31, 0);
  const control::LinearReactiveController controller(g);
  const double dt = motors.integrator.dt_s;

  Trial2dStepper stepper(model, ground, networks);
  std::array<double, kNumNetworks2d> tau_net{};
  double cost = 0.0, motor_cost = 0.0;
  while (stepper.begin_step()) {
    controller.compute(stepper.time_s(), stepper.raw_sensors(), tau_net);
    const Joint6 tau = joint_torques(tau_net, stepper.roles());
    // Eq. 4 over the networks, from the controller's role-ordered outputs, whose first is
    // already Eq. 6's tau_1 - tau_2
    double step_cost = std::abs(tau_net[0] + tau_net[1]);
    for (int n = 1; n < kNumNetworks2d; ++n) step_cost += std::abs(tau_net[n]);
    cost += step_cost * dt;
    motor_cost += tau.cwiseAbs().sum() * dt;
    if (stepper.advance(tau) != EndReason::none) break;
  }
  const TrialOutcome got = stepper.outcome();
  const TrialOutcome by_motors = run_trial(model, controller, ground, motors);
  EXPECT_EQ(got.reason, by_motors.reason);
  EXPECT_TRUE(same_bits(got.fitness_m, by_motors.fitness_m));  // accounting only
  EXPECT_TRUE(same_bits(got.positive_work_J, by_motors.positive_work_J));
  EXPECT_NEAR(got.torque_cost_Nms, cost, 1e-9 * cost);
  EXPECT_NEAR(by_motors.torque_cost_Nms, motor_cost, 1e-9 * motor_cost);
  EXPECT_LT(got.torque_cost_Nms, 0.97 * by_motors.torque_cost_Nms);
  EXPECT_TRUE(same_bits(run_trial(model, controller, ground, networks).torque_cost_Nms,
                        got.torque_cost_Nms));
}

TEST(Trial2dStepper, TheNetworkOutputCostIsAKeyAndDoesNotTakeTheLimitsToo) {
  EXPECT_EQ(load_trial_config("", {}).torque_cost, TorqueCost::joint_motors);
  EXPECT_EQ(load_trial_config("", {"torque_cost=network_outputs"}).torque_cost,
            TorqueCost::network_outputs);
  try {  // the limits' torques are the motors' (count_limit_torques): no network owns them
    load_trial_config("", {"torque_cost=network_outputs", "count_limit_torques=true"});
    ADD_FAILURE() << "network_outputs with count_limit_torques accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("torque_cost"), std::string::npos) << m;
    EXPECT_NE(m.find("count_limit_torques"), std::string::npos) << m;
  }
  try {  // the limits paid apart and netted into the motors at once: two readings of one torque
    load_trial_config("", {"torque_cost=motors_and_limits", "count_limit_torques=true"});
    ADD_FAILURE() << "motors_and_limits with count_limit_torques accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("torque_cost"), std::string::npos) << m;
    EXPECT_NE(m.find("count_limit_torques"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace lrwalk::trial
