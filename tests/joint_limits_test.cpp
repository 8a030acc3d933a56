// The soft joint limits (model2d/joint_limits.hpp): the PD law beyond the range that only pushes
// back, and its damper on the way into the limit only (LimitDamping::approach).
#include "lrwalk/model2d/joint_limits.hpp"

#include <gtest/gtest.h>

#include "lrwalk/core/error.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::model2d {
namespace {

// 0.01 rad past either end below is 10 N m of spring (to rounding: 0.51 - 0.5 is not 0.01)
JointLimitParams limit(LimitDamping d) { return {-1.0, 0.5, 1000.0, 50.0, d}; }

TEST(JointLimits, InsideTheRangeThereIsNoTorque) {
  for (const auto d : {LimitDamping::always, LimitDamping::approach}) {
    EXPECT_EQ(joint_limit_torque(limit(d), 0.0, 10.0), 0.0);
    EXPECT_EQ(joint_limit_torque(limit(d), 0.5, -10.0), 0.0);
    EXPECT_EQ(joint_limit_torque(limit(d), -1.0, 10.0), 0.0);
  }
}

TEST(JointLimits, ThePdLawDampsBothWaysAndOnlyPushes) {
  const auto lim = limit(LimitDamping::always);
  // 0.01 rad above the upper limit: spring 10 N m, damper 50 N m s/rad
  EXPECT_NEAR(joint_limit_torque(lim, 0.51, 0.1), -10.0 - 5.0, 1e-9);  // moving in
  EXPECT_NEAR(joint_limit_torque(lim, 0.51, -0.1), -10.0 + 5.0, 1e-9);  // moving out, damped
  EXPECT_EQ(joint_limit_torque(lim, 0.51, -1.0), 0.0);  // the damper would pull: clipped
  EXPECT_NEAR(joint_limit_torque(lim, -1.01, -0.1), 10.0 + 5.0, 1e-9);
  EXPECT_NEAR(joint_limit_torque(lim, -1.01, 0.1), 10.0 - 5.0, 1e-9);
  EXPECT_EQ(joint_limit_torque(lim, -1.01, 1.0), 0.0);
}

TEST(JointLimits, ApproachDampingActsOnlyWhileMovingIntoTheLimit) {
  const auto lim = limit(LimitDamping::approach), pd = limit(LimitDamping::always);
  // into the limit: the PD law
  EXPECT_EQ(joint_limit_torque(lim, 0.51, 0.1), joint_limit_torque(pd, 0.51, 0.1));
  EXPECT_EQ(joint_limit_torque(lim, -1.01, -0.1), joint_limit_torque(pd, -1.01, -0.1));
  // out of it: the spring alone, however fast
  EXPECT_NEAR(joint_limit_torque(lim, 0.51, -0.1), -10.0, 1e-9);
  EXPECT_NEAR(joint_limit_torque(lim, 0.51, -100.0), -10.0, 1e-9);
  EXPECT_NEAR(joint_limit_torque(lim, -1.01, 100.0), 10.0, 1e-9);
}

// A joint that goes into the limit and comes back out loses less energy with the damper on
// approach only: the spring returns on the way out what it took on the way in.
TEST(JointLimits, ApproachDampingReturnsMoreOfTheEnergy) {
  const auto exit_speed = [](LimitDamping d) {
    const auto lim = limit(d);
    const double inertia = 0.1, dt = 1e-5;  // kg m^2, s
    double phi = 0.5, phid = 2.0;
    for (int i = 0; i < 1'000'000 && phi >= 0.5; ++i) {
      phid += dt * joint_limit_torque(lim, phi, phid) / inertia;
      phi += dt * phid;
    }
    return -phid;
  };
  const double pd = exit_speed(LimitDamping::always), approach = exit_speed(LimitDamping::approach);
  EXPECT_GT(pd, 0.0);
  EXPECT_GT(approach, pd);
  EXPECT_LT(approach, 2.0);  // the damper still took some on the way in
}

TEST(JointLimits, TheDampingKeyTakesAlwaysOrApproach) {
  const auto cfg = trial::load_trial_config("", {"model.knee_limit.damping=approach"});
  EXPECT_EQ(cfg.model.knee_limit.damping, LimitDamping::approach);
  EXPECT_EQ(cfg.model.hip_limit.damping, LimitDamping::always);
  try {
    (void)trial::load_trial_config("", {"model.hip_limit.damping=sometimes"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "model.hip_limit.damping");
  }
}

}  // namespace
}  // namespace lrwalk::model2d
