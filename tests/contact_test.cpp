// The contact law of Section 2.3: push-only (or push-pull) spring-damper, Coulomb stick/slip.
#include "lrwalk/model2d/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lrwalk::model2d {
namespace {

const ContactParams kParams{};  // k 50000, c 2500, mu_s 1.2, mu_k 0.6

TEST(Contact, NoForceAboveGround) {
  ContactPointState st;
  const auto r = contact_force(kParams, terrain::Profile::flat(0.0), {0.0, 0.001}, {0.0, -1.0},
                               st, true);
  EXPECT_FALSE(r.touching);
  EXPECT_EQ(r.force_N.norm(), 0.0);
  EXPECT_FALSE(st.in_contact);
}

TEST(Contact, SpringAndDamperPushOnly) {
  ContactPointState st;
  const auto ground = terrain::Profile::flat(0.0);
  // 2 mm deep, at rest: k * depth
  auto r = contact_force(kParams, ground, {0.3, -0.002}, {0.0, 0.0}, st, true);
  EXPECT_TRUE(r.touching);
  EXPECT_NEAR(r.normal_force_N, 50000 * 0.002, 1e-9);
  EXPECT_NEAR(r.force_N.y(), 100.0, 1e-9);
  EXPECT_TRUE(st.in_contact);
  EXPECT_DOUBLE_EQ(st.anchor_x_m, 0.3);  // anchored where it touched down
  // moving into the ground: damping adds
  r = contact_force(kParams, ground, {0.3, -0.002}, {0.0, -0.1}, st, true);
  EXPECT_NEAR(r.normal_force_N, 100.0 + 2500 * 0.1, 1e-9);
  // leaving fast: the damper would pull, the force is clamped to zero
  r = contact_force(kParams, ground, {0.3, -0.002}, {0.0, 0.5}, st, true);
  EXPECT_EQ(r.normal_force_N, 0.0);
  EXPECT_FALSE(r.normal_damping);
}

TEST(Contact, PushPullDamperResistsAPointLeavingTheGround) {
  ContactParams par = kParams;
  par.damper = ContactDamper::push_pull;
  const auto ground = terrain::Profile::flat(0.0);
  ContactPointState st;
  // at rest and moving in, the two laws agree to the bit
  for (double vy : {0.0, -0.1, 0.01}) {
    ContactPointState a, b;
    const auto p = contact_force(par, ground, {0.3, -0.002}, {0.0, vy}, a, true);
    const auto q = contact_force(kParams, ground, {0.3, -0.002}, {0.0, vy}, b, true);
    EXPECT_EQ(p.normal_force_N, q.normal_force_N) << vy;
    EXPECT_EQ(p.force_N, q.force_N) << vy;
  }
  // leaving fast, 2 mm deep: 100 N of spring, 1250 N of damper pulling the point back down
  contact_force(par, ground, {0.3, -0.002}, {0.0, 0.0}, st, true);  // touch down at x = 0.3
  const auto r = contact_force(par, ground, {0.3, -0.002}, {0.0, 0.5}, st, true);
  EXPECT_TRUE(r.touching);
  EXPECT_TRUE(r.normal_damping);  // the implicit solve takes the damper, pulling or not
  EXPECT_NEAR(r.normal_force_N, 100.0 - 2500 * 0.5, 1e-9);
  EXPECT_NEAR(r.force_N.y(), -1150.0, 1e-9);
  // no friction while the normal force pulls: the Coulomb cap is mu max(0, Fn) = 0
  const auto s = contact_force(par, ground, {0.301, -0.002}, {0.0, 0.5}, st, true);
  EXPECT_TRUE(s.sliding);
  EXPECT_EQ(s.tangential_force_N, 0.0);
  // out of the ground, no force at all
  const auto t = contact_force(par, ground, {0.3, 0.0001}, {0.0, 0.5}, st, true);
  EXPECT_FALSE(t.touching);
  EXPECT_EQ(t.force_N.norm(), 0.0);
}

TEST(Contact, SticksBelowTheStaticLimit) {
  const auto ground = terrain::Profile::flat(0.0);
  ContactPointState st;
  contact_force(kParams, ground, {0.0, -0.002}, {0, 0}, st, true);  // touch down at x = 0
  // displaced 1 mm forward: spring pulls back with kt * 1 mm = 50 N < mu_s * 100 N
  const auto r = contact_force(kParams, ground, {0.001, -0.002}, {0, 0}, st, true);
  EXPECT_FALSE(r.sliding);
  EXPECT_NEAR(r.tangential_force_N, -50.0, 1e-9);
  EXPECT_NEAR(r.force_N.x(), -50.0, 1e-9);
  EXPECT_DOUBLE_EQ(st.anchor_x_m, 0.0);  // anchor stays
}

TEST(Contact, SlidesAboveTheStaticLimitWithKineticForce) {
  const auto ground = terrain::Profile::flat(0.0);
  ContactPointState st;
  contact_force(kParams, ground, {0.0, -0.002}, {0, 0}, st, true);
  // displaced 3 mm: trial 150 N > mu_s * Fn = 120 N -> slides with mu_k * Fn = 60 N
  const auto r = contact_force(kParams, ground, {0.003, -0.002}, {0.2, 0}, st, true);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.normal_force_N, 100.0, 1e-9);
  EXPECT_NEAR(r.tangential_force_N, -0.6 * 100.0, 1e-9);
  // the anchor is dragged so that the spring alone gives the kinetic force
  EXPECT_NEAR(50000 * (0.003 - st.anchor_x_m), 60.0, 1e-6);
  // sliding on with speed: still kinetic, exactly mu_k * Fn
  const auto r2 = contact_force(kParams, ground, {0.004, -0.002}, {0.2, 0}, st, true);
  EXPECT_TRUE(r2.sliding);
  EXPECT_NEAR(r2.tangential_force_N, -60.0, 1e-9);
}

TEST(Contact, ForceAlongTheLocalTerrainNormal) {
  // a 10% slope: the normal is (-0.1, 1)/|.|, the depth is measured perpendicular to the ground
  const terrain::Profile slope(0.0, 1.0, {0.0, 0.1, 0.2});
  ContactPointState st;
  const auto r = contact_force(kParams, slope, {0.5, 0.05 - 0.002}, {0, 0}, st, true);
  ASSERT_TRUE(r.touching);
  const double inv = 1.0 / std::sqrt(1.01);
  EXPECT_NEAR(r.normal.x(), -0.1 * inv, 1e-12);
  EXPECT_NEAR(r.normal.y(), inv, 1e-12);
  EXPECT_NEAR(r.normal_force_N, 50000 * 0.002 * inv, 1e-9);
  EXPECT_NEAR(r.force_N.dot(r.tangent), 0.0, 1e-9);  // no stretch yet
}

TEST(Contact, WithoutCommitTheStateIsUntouched) {
  const auto ground = terrain::Profile::flat(0.0);
  ContactPointState st;
  const auto r = contact_force(kParams, ground, {0.0, -0.002}, {0, 0}, st, false);
  EXPECT_TRUE(r.touching);
  EXPECT_FALSE(st.in_contact);
}

}  // namespace
}  // namespace lrwalk::model2d
