// Speed of the 3D Flame model in ODE: ns per simulated step (scripts/bench.sh).
//
// One iteration is one FlameWorld::step (collision of the eight sole spheres with the
// heightfield, dWorldStep, readout), so the Time column and the per_step counter are the time of
// one step. The cases, on a 201 x 201 heightfield (0.1 m spacing, gentle bumps):
//   BM_Flame3dStandingStep   double stance, both feet flat, every joint held by PD torques at the start
//                     angles (8 contacts per step); argument 0-3: the model path (bit 1 grid
//                     contact, bit 2 one-body pelvis);
//   BM_Flame3dSwingingStep   left stance, the right leg swinging forward from a start pose with the
//                     walker rotating about the stance ankle; weak PD towards a walking posture;
//                     the world is rebuilt every 0.4 s of simulated time (before it falls), the
//                     rebuild timed with the steps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "lrwalk/model3d/flame.hpp"

namespace {
using namespace lrwalk;
using namespace lrwalk::model3d;

terrain::Heightfield bench_field() {
  terrain::Heightfield h;
  h.spacing_m = 0.1;
  h.nx = h.ny = 201;
  h.x0_m = -2.0;
  h.y0_m = -10.0;
  h.z_m.resize(201 * 201);
  for (int j = 0; j < h.ny; ++j)
    for (int i = 0; i < h.nx; ++i) {
      const double x = h.x0_m + i * h.spacing_m, y = h.y0_m + j * h.spacing_m;
      h.z_m[static_cast<std::size_t>(i + h.nx * j)] =
          x < 2.0 ? 0.0 : 0.005 * std::sin(2.1 * x) * std::cos(1.7 * y);
    }
  return h;
}

Torque7 pd(const Readout& r, const std::array<double, kNumActuators>& q0, double kp, double kd) {
  const std::array<double, kNumActuators> q{r.hip_add, r.hip[0], r.knee[0], r.ankle[0],
                                            r.hip[1], r.knee[1], r.ankle[1]};
  const std::array<double, kNumActuators> qd{r.hip_add_rate, r.hip_rate[0], r.knee_rate[0],
                                             r.ankle_rate[0], r.hip_rate[1], r.knee_rate[1],
                                             r.ankle_rate[1]};
  Torque7 tau{};
  for (int i = 0; i < kNumActuators; ++i) tau[i] = kp * (q0[i] - q[i]) - kd * qd[i];
  return tau;
}

void set_step_counters(benchmark::State& st) {
  st.SetItemsProcessed(st.iterations());
  st.counters["per_step"] = benchmark::Counter(
      1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Flame3dStandingStep(benchmark::State& st) {
  ode_thread_init();
  const terrain::Heightfield field = bench_field();
  FlameParams p;  // the argument picks the path as in BM_Trial3dBootstrapWalker
  p.grid_contact = (st.range(0) & 1) != 0;
  p.one_body_pelvis = (st.range(0) & 2) != 0;
  FlameWorld w(p, field, StartPose{});
  const std::array<double, kNumActuators> target{};
  for (auto _ : st) {
    if (w.step(pd(w.readout(), target, 100, 2)) != StepStatus::ok) {
      st.SkipWithError("standing walker diverged");
      break;
    }
    benchmark::DoNotOptimize(w.readout().com.data());
  }
  set_step_counters(st);
}
BENCHMARK(BM_Flame3dStandingStep)->DenseRange(0, 3);

void BM_Flame3dSwingingStep(benchmark::State& st) {
  ode_thread_init();
  const terrain::Heightfield field = bench_field();
  StartPose s;
  s.torso_pitch_rad = 0.05;
  s.stance_hip_rad = -0.25;
  s.stance_ankle_rad = 0.2;
  s.swing_hip_rad = 0.1;
  s.swing_knee_rad = -0.8;
  s.swing_ankle_rad = 0.3;
  s.stance_rate_radps = 0.8;
  s.swing_hip_rate_radps = 1.5;
  const std::array<double, kNumActuators> target{0.0, -0.3, 0.0, 0.1, 0.4, -0.3, 0.1};
  auto w = std::make_unique<FlameWorld>(FlameParams{}, field, s);
  for (auto _ : st) {
    if (w->step(pd(w->readout(), target, 20, 0.5)) != StepStatus::ok) {
      st.SkipWithError("swinging walker diverged");
      break;
    }
    benchmark::DoNotOptimize(w->readout().com.data());
    if (w->readout().t_s > 0.4) w = std::make_unique<FlameWorld>(FlameParams{}, field, s);
  }
  set_step_counters(st);
}
BENCHMARK(BM_Flame3dSwingingStep);

}  // namespace
