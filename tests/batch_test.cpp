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

// More walkers than the contiguous form hands to the pointer form at once (blocks of 64), with a
// last block no multiple of any lane width: every walker still gets step()'s bits.
TEST(StepBatch, ContiguousWalkersAcrossBlocksGetTheScalarBits) {
  for (const core::SimdTarget& t : core::supported_simd_targets()) {
    SCOPED_TRACE(core::describe(t));
    Coverage cov;
    run_scenario(t, IntegratorConfig{}, true, 2 * 64 + 3, 300, cov);
    if (HasFatalFailure()) return;
    EXPECT_GT(cov.touching, 10000);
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

// Walkers handed over by pointer (step_batch's other form, the batched trial's: each state in its
// own object, stepped in place), in the reverse of the order they are stored in, get exactly the
// bits of the same walkers stepped as one contiguous batch: state, status, dynamics, touching
// flags and ankles, on every target and for rk4 (stepped walker by walker) as well.
TEST(StepBatch, StatesByPointerGetTheContiguousBatchBits) {
  const Model2d model = make_model(Human2dParams{});
  constexpr int kWalkers = 11;  // no multiple of any lane width
  std::vector<terrain::Profile> terrains;
  for (int w = 0; w < kWalkers; ++w) {
    terrain::Terrain2dParams p;
    p.length_m = 8.0;
    p.roughness_scale = 1.0 + w % 3;
    terrains.push_back(terrain::profile_for_seed(p, 200 + static_cast<std::uint64_t>(w)));
  }
  std::vector<const terrain::Profile*> grounds;
  for (const auto& t : terrains) grounds.push_back(&t);
  IntegratorConfig rk4;
  rk4.method = IntegratorMethod::rk4;
  for (const IntegratorConfig& cfg : {IntegratorConfig{}, rk4}) {
    for (const core::SimdTarget& t : core::supported_simd_targets()) {
      SCOPED_TRACE(core::describe(t) + (cfg.method == IntegratorMethod::rk4 ? " rk4" : ""));
      Rng rng(StreamPurpose::test, {12, 99});
      std::vector<State2d> contiguous, pointed;
      for (int w = 0; w < kWalkers; ++w) contiguous.push_back(random_start(model, terrains[w], rng));
      pointed = contiguous;
      std::vector<Joint6> tau(kWalkers), tau_r(kWalkers);
      std::vector<StepStatus> status(kWalkers), status_r(kWalkers);
      std::vector<DynamicsEval> ev(kWalkers), ev_r(kWalkers);
      std::vector<ContactFlags> touching(kWalkers), touching_r(kWalkers);
      std::vector<AnklesX> ankles(kWalkers), ankles_r(kWalkers);
      std::vector<const terrain::Profile*> grounds_r(kWalkers);
      std::vector<State2d*> of(kWalkers);
      long touched = 0;
      for (int k = 0; k < 600; ++k) {
        for (int w = 0; w < kWalkers; ++w)
          for (int j = 0; j < kNumJoints; ++j) tau[w][j] = rng.uniform(-60.0, 60.0);
        step_batch(t, model, grounds, contiguous, tau, cfg, true, status, ev, touching, ankles);
        for (int j = 0; j < kWalkers; ++j) {  // lane j is walker kWalkers - 1 - j
          const int w = kWalkers - 1 - j;
          of[j] = &pointed[w];
          grounds_r[j] = grounds[w];
          tau_r[j] = tau[w];
        }
        step_batch(t, model, grounds_r, of, tau_r, cfg, true, status_r, ev_r, touching_r, ankles_r);
        for (int j = 0; j < kWalkers; ++j) {
          const int w = kWalkers - 1 - j;
          const std::string where = "step " + std::to_string(k) + " walker " + std::to_string(w);
          ASSERT_EQ(status[w], status_r[j]) << where;
          expect_same(contiguous[w], pointed[w], where);
          expect_same(ev[w], ev_r[j], where);
          ASSERT_EQ(touching[w], touching_r[j]) << where;
          for (int side = 0; side < 2; ++side)
            ASSERT_TRUE(same_bits(ankles[w][side], ankles_r[j][side])) << where;
          for (const bool c : touching[w]) touched += c;
          if (status[w] == StepStatus::diverged || contiguous[w].q[kY] < 0.5 || k % 200 == 199)
            pointed[w] = contiguous[w] = random_start(model, terrains[w], rng);
        }
      }
      EXPECT_GT(touched, 1000);  // the feet were on the ground, not only in the air
    }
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
  std::vector<State2d*> of{&states[0], nullptr};
  grounds[1] = &ground;
  EXPECT_THROW(step_batch(t, model, grounds, of, tau, IntegratorConfig{}, true, status),
               std::invalid_argument);
  std::vector<StepStatus> short_status(1);
  EXPECT_THROW(step_batch(t, model, grounds, states, tau, IntegratorConfig{}, true, short_status),
               std::invalid_argument);
}

}  // namespace
}  // namespace lrwalk::model2d
