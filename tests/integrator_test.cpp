// The integrators: the default (semi-implicit Euler with implicit contact damping at the paper's
// 0.2 ms) against RK4 at a small step, the contact instability it removes, divergence reporting.
#include "lrwalk/model2d/integrator.hpp"

#include <gtest/gtest.h>

#include "lrwalk/sim/simulation.hpp"

namespace lrwalk::model2d {
namespace {

sim::SimulationConfig standing(double duration_s) {
  sim::SimulationConfig c;
  c.terrain.kind = "flat";
  c.controller.kind = sim::ControllerKind::pd_pose;
  c.initial_state.pose = sim::Pose::standing;
  c.duration_s = duration_s;
  return c;
}

// a passive walker dropped from 3 cm with forward speed: impacts, sliding, joint limits
sim::SimulationConfig drop(double duration_s) {
  sim::SimulationConfig c;
  c.terrain.kind = "flat";
  c.controller.kind = sim::ControllerKind::none;
  std::array<double, 9> q{0.0, 0.0, -0.05, 0.1, -0.2, 0.15, -0.15, -0.05, 0.2};
  q[1] = 0.93 + 0.03;
  c.initial_state.q = q;
  c.initial_state.qd = std::array<double, 9>{0.4, 0, 0.3, -0.5, 0.2, 0.5, 0.5, -0.3, 0};
  c.duration_s = duration_s;
  return c;
}

Vec9 final_q(sim::SimulationConfig c, IntegratorMethod m, double dt, bool implicit = true) {
  c.integrator.method = m;
  c.integrator.dt_s = dt;
  c.integrator.implicit_contact_damping = implicit;
  const auto s = sim::run_simulation(c, nullptr);
  EXPECT_FALSE(s.diverged) << s.problem;
  return s.final_state.q;
}

TEST(Integrator, DefaultIsSemiImplicitEulerAtThePapersStep) {
  const IntegratorConfig c;
  EXPECT_EQ(c.method, IntegratorMethod::semi_implicit_euler);
  EXPECT_EQ(c.dt_s, 2e-4);
  EXPECT_TRUE(c.implicit_contact_damping);
}

TEST(Integrator, DefaultAgreesWithRk4WhileStanding) {
  const Vec9 a = final_q(standing(1.0), IntegratorMethod::semi_implicit_euler, 2e-4);
  const Vec9 b = final_q(standing(1.0), IntegratorMethod::rk4, 2e-5);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 2e-4) << (a - b).transpose();
}

TEST(Integrator, DefaultAgreesWithRk4ThroughImpactsAndSliding) {
  const Vec9 a = final_q(drop(0.4), IntegratorMethod::semi_implicit_euler, 2e-4);
  const Vec9 b = final_q(drop(0.4), IntegratorMethod::rk4, 2e-5);
  EXPECT_LT((a.head<2>() - b.head<2>()).cwiseAbs().maxCoeff(), 3e-3) << (a - b).transpose();
  EXPECT_LT((a.tail<7>() - b.tail<7>()).cwiseAbs().maxCoeff(), 2e-2) << (a - b).transpose();
  // and converges (first order, unevenly through the contact events): at an eighth of the step
  // it is at least twice as close
  const Vec9 c = final_q(drop(0.4), IntegratorMethod::semi_implicit_euler, 2.5e-5);
  EXPECT_LT((c - b).norm(), 0.5 * (a - b).norm());
}

TEST(Integrator, ExplicitContactDampingIsUnstableAtThePapersStep) {
  // the light foot against c = 2500 N s/m: without the implicit treatment the step diverges
  auto c = standing(0.5);
  c.integrator.implicit_contact_damping = false;
  const auto s = sim::run_simulation(c, nullptr);
  EXPECT_TRUE(s.diverged);
  // with it, the same configuration stands
  c.integrator.implicit_contact_damping = true;
  EXPECT_FALSE(sim::run_simulation(c, nullptr).diverged);
}

TEST(Integrator, DivergenceIsReportedWithItsTime) {
  auto c = drop(1.0);
  c.integrator.method = IntegratorMethod::euler;
  c.integrator.dt_s = 5e-3;
  c.integrator.implicit_contact_damping = false;
  const auto s = sim::run_simulation(c, nullptr);
  ASSERT_TRUE(s.diverged);
  EXPECT_FALSE(s.problem.empty());
  EXPECT_GT(s.end_time_s, 0.0);
  EXPECT_LT(s.end_time_s, 1.0);
}

TEST(Integrator, CheckStateFlagsNanAndAbsurdRates) {
  State2d s;
  EXPECT_EQ(check_state(s), nullptr);
  s.qd[kKneeL] = 2000.0;
  EXPECT_NE(check_state(s), nullptr);
  s.qd[kKneeL] = 0.0;
  s.q[kY] = std::nan("");
  EXPECT_NE(check_state(s), nullptr);
}

}  // namespace
}  // namespace lrwalk::model2d
