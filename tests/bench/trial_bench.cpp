// Speed of the trial loop: ns per controlled step against the bare physics step (scripts/bench.sh).
//
// Both cases hold the standing pose on flat ground with all four contact points touching, joint
// limits on, semi-implicit Euler at 0.2 ms with implicit contact damping (the trial defaults),
// and reset to the start every 0.2 s of simulated time:
//   BM_BarePhysicsStep      model2d::step with constant (zero) actuator torques: physics only;
//   BM_ControlledTrialStep  what run_trial does per step: roles from the last contacts
//                           (foot_contacts, assign_roles), sense, LinearReactiveController::compute
//                           (a PD-equivalent LPD genotype holding the pose), joint_torques, step,
//                           then the accounting (torque cost, positive work, gait) and the fall
//                           checks (hip height, torso angle, knees in the ground);
//   BM_ControlledOverBare   both loops in the same iterations, alternating blocks of 2000 steps:
//                           counters bare_ns, controlled_ns and their ratio (lrwalk_bench links
//                           every tests/bench/*.cpp into one binary with one main(), so the ratio
//                           is a counter of its own case rather than a line below the table);
//   BM_RunTrial             whole trials (stand until the 5 s stall rule ends them), per step.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/trial.hpp"

namespace {
using namespace lrwalk;
using namespace lrwalk::model2d;
using namespace lrwalk::trial;

constexpr double kResetAfter_s = 0.2;

control::Genotype standing_lpd_genotype(const Model2d& model) {
  const auto& l = sensor_layout();
  control::Genotype g = control::Genotype::zeros(l, control::ConnectionMask::lpd(l),
                                                 control::OutputMode::torque, false);
  const double lean = standing_lean_rad(model);
  g.w_walk = control::pd_equivalent_weights(
      l, g.normalisation, {1000, 1000, 1000, 1000, 2000, 2000}, {100, 100, 100, 100, 60, 60},
      {-lean, 0.0, 0.0, 0.0, lean, lean}, g.output_scale);
  return g;
}

void set_step_counters(benchmark::State& st, double steps) {
  st.SetItemsProcessed(static_cast<std::int64_t>(steps));
  st.counters["per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

State2d committed_start(const Model2d& model, const terrain::Profile& ground, DynamicsEval& ev) {
  State2d s = standing_state(model, 0.0, 0.0);
  evaluate_dynamics(model, &ground, s.q, s.qd, Joint6::Zero(), s.contacts, true, DynamicsOptions{},
                    ev);
  return s;
}

// The bare physics step: constant zero torques.
struct BareLoop {
  const Model2d model = make_model(Human2dParams{});
  const terrain::Profile ground = terrain::Profile::flat(0.0);
  const IntegratorConfig cfg;
  const Joint6 tau = Joint6::Zero();
  DynamicsEval ev;
  const State2d start = committed_start(model, ground, ev);
  State2d s = start;
  bool advance() {
    if (step(model, &ground, s, tau, cfg, true, &ev) != StepStatus::ok) return false;
    benchmark::DoNotOptimize(s.q.data());
    if (s.t_s > kResetAfter_s) s = start;
    return true;
  }
};

// The body of run_trial's loop.
struct ControlledLoop {
  const Model2d model = make_model(Human2dParams{});
  const terrain::Profile ground = terrain::Profile::flat(0.0);
  const IntegratorConfig cfg;
  const trial::FallConfig fall;
  const control::LinearReactiveController controller{standing_lpd_genotype(model)};
  DynamicsEval ev;
  const State2d start = committed_start(model, ground, ev);
  State2d s = start;
  control::Leg stance = control::Leg::left;
  std::array<double, kNumInputs2d> raw{};
  std::array<double, kNumNetworks2d> tau_net{};
  trial::TrialAccounting acc;
  trial::GaitAccounting gait;
  bool advance() {
    const FootContacts fc = foot_contacts(model, s.q, ev.contacts);
    const control::Roles roles = control::assign_roles(fc.left, fc.right, fc.left_ankle_x_m,
                                                       fc.right_ankle_x_m, stance);
    stance = roles.stance;
    sense(s.q, s.qd, roles, raw);
    controller.compute(s.t_s, raw, tau_net);
    const Joint6 tau = joint_torques(tau_net, roles);
    const Vec9 q_before = s.q;
    const double t_before = s.t_s;
    if (step(model, &ground, s, tau, cfg, true, &ev) != StepStatus::ok) return false;
    const Joint6 rate =
        (s.q.segment<kNumJoints>(kHipL) - q_before.segment<kNumJoints>(kHipL)) / cfg.dt_s;
    acc.add_step(tau, rate, cfg.dt_s);
    gait.add_step(t_before, cfg.dt_s, ev.contacts[kHeelL].touching || ev.contacts[kToeL].touching,
                  ev.contacts[kHeelR].touching || ev.contacts[kToeR].touching, fc.left_ankle_x_m,
                  fc.right_ankle_x_m);
    const double hip_over_ground = s.q[kY] - ground.height(s.q[kX]);
    bool down = hip_over_ground < fall.min_hip_height_m ||
                std::abs(s.q[kTorso]) > fall.max_torso_angle_rad || hip_over_ground < 0.0;
    // knees only when the hip is low enough for one to reach the ground (flat: a thigh length)
    const double l = model.params.thigh.length_m;
    if (hip_over_ground < l)
      for (int j : {kHipL, kHipR}) {
        const double a = s.q[kTorso] + s.q[j];
        down = down || s.q[kY] - l * std::cos(a) < ground.height(s.q[kX] + l * std::sin(a));
      }
    benchmark::DoNotOptimize(s.q.data());
    benchmark::DoNotOptimize(acc);
    if (s.t_s > kResetAfter_s) s = start;
    return !down;
  }
};

void BM_BarePhysicsStep(benchmark::State& st) {
  BareLoop loop;
  for (auto _ : st)
    if (!loop.advance()) {
      st.SkipWithError("diverged");
      break;
    }
  set_step_counters(st, static_cast<double>(st.iterations()));
}
BENCHMARK(BM_BarePhysicsStep);

void BM_ControlledTrialStep(benchmark::State& st) {
  ControlledLoop loop;
  for (auto _ : st)
    if (!loop.advance()) {
      st.SkipWithError("the standing walker fell or diverged");
      break;
    }
  set_step_counters(st, static_cast<double>(st.iterations()));
}
BENCHMARK(BM_ControlledTrialStep);

// Both loops timed in the same iterations, alternating blocks of kBlock steps, so that the ratio
// is not skewed by frequency changes or other load between two separate runs.
void BM_ControlledOverBare(benchmark::State& st) {
  constexpr int kBlock = 2000;
  BareLoop bare;
  ControlledLoop controlled;
  double bare_s = 0.0, controlled_s = 0.0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < kBlock; ++k) bare.advance();
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < kBlock; ++k) controlled.advance();
    const auto t2 = std::chrono::steady_clock::now();
    bare_s += std::chrono::duration<double>(t1 - t0).count();
    controlled_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(st.iterations()) * kBlock;
  st.counters["bare_ns"] = 1e9 * bare_s / n;
  st.counters["controlled_ns"] = 1e9 * controlled_s / n;
  st.counters["ratio"] = bare_s > 0.0 ? controlled_s / bare_s : 0.0;
}
BENCHMARK(BM_ControlledOverBare)->Unit(benchmark::kMillisecond);

void BM_RunTrial(benchmark::State& st) {
  const Model2d model = make_model(Human2dParams{});
  const terrain::Profile ground = terrain::Profile::flat(0.0);
  trial::TrialConfig cfg;
  cfg.terrain.preset = "flat";
  const control::LinearReactiveController controller(standing_lpd_genotype(model));
  double steps = 0.0;
  for (auto _ : st) {
    const trial::TrialOutcome o = trial::run_trial(model, controller, ground, cfg);
    if (o.reason != trial::EndReason::stalled) {
      st.SkipWithError("the standing walker did not stall");
      break;
    }
    steps += std::round(o.sim_time_s / cfg.integrator.dt_s);
    benchmark::DoNotOptimize(o);
  }
  set_step_counters(st, steps);
}
BENCHMARK(BM_RunTrial)->Unit(benchmark::kMillisecond);

}  // namespace
