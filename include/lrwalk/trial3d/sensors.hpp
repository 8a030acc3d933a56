// What the 3D walker publishes to the controller (Sections 2.4, 2.5.3, 4.2): the 2D model's 16
// channels computed from the sagittal angles of the Flame model, plus torso roll and yaw, hip
// adduction and the stance and swing ankle rolls with their rates: 26 inputs (the paper's "28"
// counts the P and D gains of the angle output too: 25 states + P + D + bias), and 7 networks,
// the 2D six plus hip adduction.
//
// Lateral channels are expressed on the stance side (docs/MODEL3D.md, "Mirror symmetry"): with
// s = -1 when the left foot is the stance foot and +1 otherwise, phi_roll = s roll and
// phi_yaw = s yaw (the paper's sign flip, Section 4.2), and likewise the hip adduction angle,
// the ankle rolls and the adduction torque, so that one set of weights serves steps on either
// foot: a mirrored state gives a mirrored torque.
#pragma once

#include <span>

#include "lrwalk/control/layout.hpp"
#include "lrwalk/control/mask.hpp"
#include "lrwalk/control/roles.hpp"
#include "lrwalk/model3d/flame.hpp"

namespace lrwalk::trial3d {

/// Input channel indices of the 3D layout: the 2D order first (trial::Input2d up to
/// kDPhiASw), then the lateral channels, then DS and bias.
enum Input3d : int {
  kPhiB = 0, kPhiTSt, kPhiIl, kPhiKSt, kPhiKSw, kPhiASt, kPhiASw,
  kDPhiB, kDPhiTSt, kDPhiIl, kDPhiKSt, kDPhiKSw, kDPhiASt, kDPhiASw,
  kPhiRoll, kPhiYaw, kPhiAdd, kPhiArSt, kPhiArSw,
  kDPhiRoll, kDPhiYaw, kDPhiAdd, kDPhiArSt, kDPhiArSw,
  kDoubleStance, kBias, kNumInputs3d
};
/// Network indices: the 2D six, then hip adduction.
enum Network3d : int {
  kUpperBody = 0, kInterLeg, kStanceKnee, kSwingKnee, kStanceAnkle, kSwingAnkle, kHipAdduction,
  kNumNetworks3d
};

/// The 3D channel layout (model "3d").
const control::ChannelLayout& sensor_layout();

/// The stance-side sign s: -1 when the left foot is the stance foot, +1 otherwise.
inline double side_sign(const control::Roles& roles) {
  return roles.stance == control::Leg::left ? -1.0 : 1.0;
}

/// Raw sensor values (kNumInputs3d, layout order) of a readout with the given roles.
void sense(const model3d::Readout& r, const control::Roles& roles, std::span<double> raw);

/// Actuator torques (model3d::Actuator order) from role-ordered network outputs: stance hip =
/// tau_1 (isolated by Eq. 6), swing hip = tau_2, knees, ankles, and hip adduction = s tau_7.
model3d::Torque7 joint_torques(std::span<const double> network_torque_Nm,
                               const control::Roles& roles);

/// The 3D SIL mask of Section 2.5.3: the six shared networks keep the connections (identities
/// only) of a 2D mask; the hip adduction network gets torso roll, torso yaw, hip adduction and
/// stance ankle angle, each with its rate, and the bias.
control::ConnectionMask sil3d_mask(const control::ConnectionMask& mask2d);

}  // namespace lrwalk::trial3d
