// The batched step (model2d/batch.hpp) against the scalar step: every walker of a batch, on every
// compiled SIMD target, gets exactly step()'s bits (state, contacts, status, dynamics outputs)
// (and the ankles' x after it) from random starts on random terrains (across their ends, on
// one-point and empty profiles), under random torques, through stick, slip, touch-down,
// lift-off, joint limits and divergence; the scenario is checked to have covered each of them.
#include "lrwalk/model2d/batch.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/model2d/kinematics.hpp"
#include "lrwalk/terrain/generate2d.hpp"

namespace lrwalk::model2d {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

void expect_same(const State2d& a, const State2d& b, const std::string& where) {
  bool ok = same_bits(a.t_s, b.t_s);
  for (int i = 0; i < kNumCoords; ++i) ok = ok && same_bits(a.q[i], b.q[i]) && same_bits(a.qd[i], b.qd[i]);
  for (int c = 0; c < kNumContactPoints; ++c)
    ok = ok && a.contacts[c].in_contact == b.contacts[c].in_contact &&
         same_bits(a.contacts[c].anchor_x_m, b.contacts[c].anchor_x_m);
  ASSERT_TRUE(ok) << where << ": states differ; q_x " << a.q[kX] << " vs " << b.q[kX];
}

void expect_same(const DynamicsEval& a, const DynamicsEval& b, const std::string& where) {
  bool ok = true;
  for (int i = 0; i < kNumCoords; ++i) ok = ok && same_bits(a.qdd[i], b.qdd[i]);
  for (int j = 0; j < kNumJoints; ++j) ok = ok && same_bits(a.limit_torque_Nm[j], b.limit_torque_Nm[j]);
  for (int c = 0; c < kNumContactPoints; ++c) {
    const ContactPointResult &x = a.contacts[c], &y = b.contacts[c];
    for (int k = 0; k < 2; ++k)
      ok = ok && same_bits(x.position_m[k], y.position_m[k]) &&
           same_bits(x.velocity_mps[k], y.velocity_mps[k]) && same_bits(x.force_N[k], y.force_N[k]) &&
           same_bits(x.normal[k], y.normal[k]) && same_bits(x.tangent[k], y.tangent[k]);
    ok = ok && same_bits(x.normal_force_N, y.normal_force_N) &&
         same_bits(x.tangential_force_N, y.tangential_force_N) && x.touching == y.touching &&
         x.sliding == y.sliding && x.normal_damping == y.normal_damping &&
         x.tangential_damping == y.tangential_damping;
  }
  ASSERT_TRUE(ok) << where << ": dynamics outputs differ";
}

// what the scenario went through, summed over walkers and steps
struct Coverage {
  long touching = 0, sticking = 0, sliding = 0, touch_downs = 0, lift_offs = 0, limits = 0,
       diverged = 0, flight = 0;
};

// a walker near its standing pose, perturbed (joint angles beyond their limits, speeds that make
// the feet slip or leave the ground) on its terrain
State2d random_start(const Model2d& model, const terrain::Profile& ground, Rng& rng, double x0 = 0.0) {
  const double x = x0 + rng.uniform(0.0, 3.0);
  State2d s = standing_state(model, x, ground.height(x));
  for (int i = kTorso; i < kNumCoords; ++i) s.q[i] += rng.uniform(-0.25, 0.25);
  s.q[kKneeL] += rng.uniform(-0.1, 0.3);  // often beyond the knee's limit (max 0)
  s.q[kY] += rng.uniform(-0.01, 0.04);    // in the ground or above it
  for (int i = 0; i < kNumCoords; ++i) s.qd[i] = rng.uniform(-1.5, 1.5);
  return s;
}

void run_scenario(const core::SimdTarget& target, const IntegratorConfig& cfg, bool joint_limits,
                  int walkers, int steps, Coverage& cov) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {12, static_cast<std::uint64_t>(walkers)});
  std::vector<terrain::Profile> terrains;
  std::vector<double> start_x;  // walkers 4 and 9 start across the ends of their rough terrain
  for (int w = 0; w < walkers; ++w) {
    terrain::Terrain2dParams p;
    p.length_m = 8.0;
    p.flat_until_m = w % 3 == 0 ? 10.0 : 0.2;  // every third walker on level ground
    p.roughness_scale = 1.0 + w % 4;
    if (w == 11) terrains.push_back(terrain::Profile::flat(0.03));  // one height
    else if (w == 12) terrains.emplace_back();                      // no heights: y = 0
    else terrains.push_back(terrain::profile_for_seed(p, 100 + static_cast<std::uint64_t>(w)));
    start_x.push_back(w == 4 ? terrains.back().x_end_m() - 1.5 : w == 9 ? terrains.back().x0_m() - 1.5 : 0.0);
  }
  std::vector<const terrain::Profile*> grounds;
  for (const auto& t : terrains) grounds.push_back(&t);
  std::vector<State2d> scalar(static_cast<std::size_t>(walkers)), batched;
  for (int w = 0; w < walkers; ++w) scalar[w] = random_start(model, terrains[w], rng, start_x[w]);
  batched = scalar;
  std::vector<Joint6> tau(static_cast<std::size_t>(walkers));
  std::vector<StepStatus> status(scalar.size());
  std::vector<DynamicsEval> ev_scalar(scalar.size()), ev_batched(scalar.size());
  for (int k = 0; k < steps; ++k) {
    for (int w = 0; w < walkers; ++w) {
      // mostly moderate torques; walkers 1 and 6 push hard and diverge now and then
      const double scale = w == 1 || w == 6 ? 20000.0 : 60.0;
      for (int j = 0; j < kNumJoints; ++j) tau[w][j] = rng.uniform(-scale, scale);
    }
    std::vector<State2d> before = scalar;
    for (int w = 0; w < walkers; ++w) {
      const StepStatus st = step(model, grounds[w], scalar[w], tau[w], cfg, joint_limits, &ev_scalar[w]);
      if (st == StepStatus::diverged) ++cov.diverged;
      status[w] = st;
    }
    std::vector<StepStatus> batch_status(scalar.size());
    std::vector<AnklesX> ankles(scalar.size());
    step_batch(target, model, grounds, batched, tau, cfg, joint_limits, batch_status, ev_batched, {},
               ankles);
    for (int w = 0; w < walkers; ++w) {
      const std::string where = "step " + std::to_string(k) + " walker " + std::to_string(w);
      ASSERT_EQ(status[w], batch_status[w]) << where;
      expect_same(scalar[w], batched[w], where);
      expect_same(ev_scalar[w], ev_batched[w], where);
      for (int side = 0; side < 2; ++side)
        ASSERT_TRUE(same_bits(ankle_x_m(model, scalar[w].q, side), ankles[w][side])) << where;
      bool any_touch = false;
      for (int c = 0; c < kNumContactPoints; ++c) {
        const ContactPointResult& r = ev_scalar[w].contacts[c];
        any_touch = any_touch || r.touching;
        cov.touching += r.touching;
        cov.sliding += r.sliding;
        cov.sticking += r.touching && !r.sliding;
        cov.touch_downs += !before[w].contacts[c].in_contact && scalar[w].contacts[c].in_contact;
        cov.lift_offs += before[w].contacts[c].in_contact && !scalar[w].contacts[c].in_contact;
      }
      cov.flight += !any_touch;
      for (int j = 0; j < kNumJoints; ++j) cov.limits += ev_scalar[w].limit_torque_Nm[j] != 0.0;
      // a diverged or fallen walker starts again (in both copies), so that all go on moving
      if (status[w] == StepStatus::diverged || scalar[w].q[kY] < 0.5 || k % 400 == 399) {
        scalar[w] = random_start(model, terrains[w], rng, start_x[w]);
        batched[w] = scalar[w];
      }
    }
  }
}

TEST(StepBatch, EveryLaneGetsTheScalarBitsOnEveryTarget) {
  const auto targets = core::supported_simd_targets();
  ASSERT_FALSE(targets.empty());
  for (const core::SimdTarget& t : targets) {
    SCOPED_TRACE(core::describe(t));
    Coverage cov;
    IntegratorConfig cfg;  // semi-implicit Euler, implicit contact damping, 0.2 ms
    run_scenario(t, cfg, true, 13, 3000, cov);  // 13: no multiple of any lane width
    if (HasFatalFailure()) return;
    RecordProperty("coverage", std::to_string(cov.sticking) + " stick " + std::to_string(cov.sliding) +
                                   " slide " + std::to_string(cov.touch_downs) + " down " +
                                   std::to_string(cov.lift_offs) + " up " + std::to_string(cov.limits) +
                                   " limits " + std::to_string(cov.diverged) + " diverged " +
                                   std::to_string(cov.flight) + " flight");
    EXPECT_GT(cov.sticking, 1000);
    EXPECT_GT(cov.sliding, 100);
    EXPECT_GT(cov.touch_downs, 20);
    EXPECT_GT(cov.lift_offs, 20);
    EXPECT_GT(cov.limits, 1000);
    EXPECT_GT(cov.diverged, 2);
    EXPECT_GT(cov.flight, 100);
  }
}

TEST(StepBatch, ExplicitEulerWithoutLimitsOrImplicitDamping) {
  for (const core::SimdTarget& t : core::supported_simd_targets()) {
    SCOPED_TRACE(core::describe(t));
    Coverage cov;
    IntegratorConfig cfg;
    cfg.method = IntegratorMethod::euler;
    cfg.implicit_contact_damping = false;
    cfg.dt_s = 1e-4;
    run_scenario(t, cfg, false, 5, 1500, cov);
    if (HasFatalFailure()) return;
    EXPECT_EQ(cov.limits, 0);
    EXPECT_GT(cov.touching, 100);
  }
}

TEST(StepBatch, RejectsMismatchedSpansAndMissingGround) {
  const Model2d model = make_model(Human2dParams{});
  const auto ground = terrain::Profile::flat(0.0);
  std::vector<const terrain::Profile*> grounds{&ground, nullptr};
  std::vector<State2d> states(2, standing_state(model, 0.0, 0.0));
  std::vector<Joint6> tau(2, Joint6::Zero());
  std::vector<StepStatus> status(2);
  const auto t = core::best_simd_target();
  EXPECT_THROW(step_batch(t, model, grounds, states, tau, IntegratorConfig{}, true, status),
               std::invalid_argument);
  grounds[1] = &ground;
  std::vector<StepStatus> short_status(1);
  EXPECT_THROW(step_batch(t, model, grounds, states, tau, IntegratorConfig{}, true, short_status),
               std::invalid_argument);
}

}  // namespace
}  // namespace lrwalk::model2d
