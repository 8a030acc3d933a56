// What the 2D walker publishes to the controller (the binding of model2d to control; the model
// itself knows no controller): its 16 sensor channels and 6 networks (Section 2.4), the raw
// sensor values of a state given the stance/swing roles, and the map from role-ordered network
// outputs back to the physical joints.
//
// Channels in our sign convention (docs/MODEL2D.md): the sagittal channels of sagittal.hpp with
// phi_b = q_torso, phi_t_st = q_torso + q_hip_st (Eq. 1), phi_il = q_hip_sw - q_hip_st (Eq. 2),
// phi_k_*, phi_a_* the relative knee and ankle angles, d* their rates; DS the double-stance
// flag; bias = 1.
#pragma once

#include <array>
#include <cmath>
#include <span>

#include "lrwalk/control/layout.hpp"
#include "lrwalk/control/roles.hpp"
#include "lrwalk/model2d/dynamics.hpp"
#include "lrwalk/trial/sagittal.hpp"

namespace lrwalk::trial {

/// Input channel indices of the 2D layout: the 14 sagittal channels (sagittal.hpp: kPhiB ...
/// kDPhiASw), then DS and bias.
enum Input2d : int { kDoubleStance = kNumSagittalInputs, kBias, kNumInputs2d };
/// The 2D networks are the six sagittal networks (sagittal.hpp: kUpperBody ... kSwingAnkle).
inline constexpr int kNumNetworks2d = kNumSagittalNetworks;

/// The 2D channel layout (names as in the paper's Table 3).
const control::ChannelLayout& sensor_layout();

/// Foot contact flags (heel or toe touching) and ankle x of each leg, from the contact results.
struct FootContacts {
  bool left = false, right = false;
  double left_ankle_x_m = 0.0, right_ankle_x_m = 0.0;
};
FootContacts foot_contacts(
    const model2d::Model2d& model, const model2d::Vec9& q,
    const std::array<model2d::ContactPointResult, model2d::kNumContactPoints>& contacts);
/// The same from the touching flags (heel_l, toe_l, heel_r, toe_r) and the ankles' x
/// (model2d::ankle_x_m of legs 0 and 1; the batched step computes them on its lanes).
/// (Inline, as joint_torques below: a small struct returned through memory from another
/// translation unit, written in narrow stores and read back in wide loads, stalls the caller.)
inline FootContacts foot_contacts(const std::array<bool, model2d::kNumContactPoints>& touching,
                                  const std::array<double, 2>& ankle_x_m) {
  FootContacts f;
  f.left = touching[model2d::kHeelL] || touching[model2d::kToeL];
  f.right = touching[model2d::kHeelR] || touching[model2d::kToeR];
  f.left_ankle_x_m = ankle_x_m[0];
  f.right_ankle_x_m = ankle_x_m[1];
  return f;
}

/// Raw sensor values (kNumInputs2d, layout order) of state (q, qd) with the given roles.
void sense(const model2d::Vec9& q, const model2d::Vec9& qd, const control::Roles& roles, std::span<double> raw);

/// Joint torques (Joint6: hip, knee, ankle left, then right) from role-ordered network outputs:
/// stance hip = tau_1 (already isolated by Eq. 6), swing hip = tau_2, knees tau_3/tau_4,
/// ankles tau_5/tau_6.
inline model2d::Joint6 joint_torques(std::span<const double> network_torque_Nm,
                                     const control::Roles& roles) {
  const std::span<const double> tau = network_torque_Nm;
  const bool left = roles.stance == control::Leg::left;  // else the right leg stands
  model2d::Joint6 out;
  out << (left ? tau[kUpperBody] : tau[kInterLeg]), (left ? tau[kStanceKnee] : tau[kSwingKnee]),
      (left ? tau[kStanceAnkle] : tau[kSwingAnkle]), (left ? tau[kInterLeg] : tau[kUpperBody]),
      (left ? tau[kSwingKnee] : tau[kStanceKnee]), (left ? tau[kSwingAnkle] : tau[kStanceAnkle]);
  return out;
}

/// The sum of |network output| over the networks (Eq. 4 read as the networks' torques,
/// TorqueCost::network_outputs) from the joint torques they drove: joint_torques inverted, then
/// Eq. 6 undone with the layout's isolation pairs (network 1's own output is the motors' tau_1
/// plus network 2's).
inline double network_output_torque_sum(const model2d::Joint6& tau, const control::Roles& roles) {
  const bool left = roles.stance == control::Leg::left;
  const int stance = left ? 0 : 3, swing = left ? 3 : 0;  // Joint6: hip, knee, ankle per leg
  std::array<double, kNumNetworks2d> out{};
  out[kUpperBody] = tau[stance];
  out[kInterLeg] = tau[swing];
  out[kStanceKnee] = tau[stance + 1];
  out[kSwingKnee] = tau[swing + 1];
  out[kStanceAnkle] = tau[stance + 2];
  out[kSwingAnkle] = tau[swing + 2];
  for (const auto& [target, source] : sensor_layout().isolated) out[target] += out[source];
  double sum = 0.0;
  for (double t : out) sum += std::abs(t);
  return sum;
}

}  // namespace lrwalk::trial
