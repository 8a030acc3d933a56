// The sagittal channels both walkers publish (trial/sagittal.hpp): both layouts begin with them,
// the sensing rule follows the roles, and the 2D and 3D bindings give the same channels for the
// same sagittal pose.
#include "lrwalk/trial/sagittal.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial3d/sensors.hpp"

namespace lrwalk::trial {
namespace {

using control::Leg;
using control::Roles;

Roles roles_on(Leg stance) {
  Roles r;
  r.stance = stance;
  return r;
}

TEST(Sagittal, BothLayoutsBeginWithTheSagittalChannelsAndNetworks) {
  for (const control::ChannelLayout* l : {&sensor_layout(), &trial3d::sensor_layout()}) {
    ASSERT_GE(l->num_inputs(), kNumSagittalInputs) << l->model;
    for (int i = 0; i < kNumSagittalInputs; ++i)
      EXPECT_EQ(l->inputs[i], kSagittalInputNames[i]) << l->model;
    for (int n = 0; n < kNumSagittalNetworks; ++n) {
      EXPECT_EQ(l->networks[n], kSagittalNetworkNames[n]) << l->model;
      EXPECT_EQ(l->local_angle[n], kSagittalLocalAngle[n]) << l->model;
      EXPECT_EQ(l->local_rate[n], kSagittalLocalRate[n]) << l->model;
      EXPECT_EQ(l->drive_sign[n], kSagittalDriveSign[n]) << l->model;
    }
  }
  // each network's PD pair is an angle and its rate
  for (int n = 0; n < kNumSagittalNetworks; ++n)
    EXPECT_EQ(std::string("d") + kSagittalInputNames[kSagittalLocalAngle[n]],
              kSagittalInputNames[kSagittalLocalRate[n]]);
}

TEST(Sagittal, MirroredLegsOnTheOtherStanceFootSenseTheSame) {
  Rng rng(StreamPurpose::terrain, {7, 1});
  for (int trial = 0; trial < 20; ++trial) {
    SagittalAngles a;
    a.torso = rng.uniform(-1, 1);
    a.torso_rate = rng.uniform(-1, 1);
    for (auto* v : {&a.thigh, &a.thigh_rate, &a.inter_leg, &a.inter_leg_rate, &a.knee,
                    &a.knee_rate, &a.ankle, &a.ankle_rate})
      *v = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    SagittalAngles m = a;
    for (auto* v : {&m.thigh, &m.thigh_rate, &m.inter_leg, &m.inter_leg_rate, &m.knee,
                    &m.knee_rate, &m.ankle, &m.ankle_rate})
      std::swap((*v)[0], (*v)[1]);
    std::array<double, kNumSagittalInputs> left{}, right{};
    sense_sagittal(a, roles_on(Leg::left), left);
    sense_sagittal(m, roles_on(Leg::right), right);
    EXPECT_EQ(left, right);
    // the stance leg's own channels come from its side
    EXPECT_EQ(left[kPhiTSt], a.thigh[0]);
    EXPECT_EQ(left[kPhiKSw], a.knee[1]);
    EXPECT_EQ(left[kDPhiIl], a.inter_leg_rate[1] - a.inter_leg_rate[0]);
  }
}

TEST(Sagittal, TheTwoWalkersBindingsSenseTheSamePoseAlike) {
  // a 2D pose (absolute torso, relative hips, knees, ankles) and the 3D readout of the same
  // sagittal pose (thigh pitch = torso + hip): the 14 channels agree (phi_il to rounding, as the
  // 3D walker differences absolute thigh pitches, Eq. 2)
  model2d::Vec9 q = model2d::Vec9::Zero(), qd = model2d::Vec9::Zero();
  q << 0.1, 0.9, 0.05, -0.2, -0.3, 0.1, 0.25, -0.1, -0.05;
  qd << 1.0, 0.2, 0.3, 0.4, -0.5, 0.6, -0.7, 0.8, -0.9;
  model3d::Readout r;
  r.torso_pitch = q[model2d::kTorso];
  r.torso_pitch_rate = qd[model2d::kTorso];
  for (int leg = 0; leg < 2; ++leg) {
    const int j = model2d::kHipL + 3 * leg;
    r.thigh_pitch[leg] = q[model2d::kTorso] + q[j];
    r.thigh_pitch_rate[leg] = qd[model2d::kTorso] + qd[j];
    r.knee[leg] = q[j + 1];
    r.knee_rate[leg] = qd[j + 1];
    r.ankle[leg] = q[j + 2];
    r.ankle_rate[leg] = qd[j + 2];
  }
  for (Leg stance : {Leg::left, Leg::right}) {
    std::array<double, kNumInputs2d> s2{};
    std::array<double, trial3d::kNumInputs3d> s3{};
    sense(q, qd, roles_on(stance), s2);
    trial3d::sense(r, roles_on(stance), s3);
    for (int i = 0; i < kNumSagittalInputs; ++i)
      EXPECT_NEAR(s2[i], s3[i], 1e-15) << kSagittalInputNames[i];
    EXPECT_EQ(s2[kPhiTSt], q[model2d::kTorso] + q[model2d::kHipL + 3 * static_cast<int>(stance)]);
    EXPECT_EQ(s2[kBias], 1.0);
    EXPECT_EQ(s3[trial3d::kBias], 1.0);
  }
}

}  // namespace
}  // namespace lrwalk::trial
