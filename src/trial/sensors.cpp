#include "lrwalk/trial/sensors.hpp"

#include <cmath>

#include "lrwalk/core/sincos.hpp"

namespace lrwalk::trial {

using namespace model2d;

const control::ChannelLayout& sensor_layout() {
  static const control::ChannelLayout layout = [] {
    control::ChannelLayout l;
    l.model = "2d";
    l.inputs = {"phi_b",   "phi_t_st",  "phi_il",   "phi_k_st",  "phi_k_sw",  "phi_a_st",
                "phi_a_sw", "dphi_b",   "dphi_t_st", "dphi_il",  "dphi_k_st", "dphi_k_sw",
                "dphi_a_st", "dphi_a_sw", "DS",      "bias"};
    l.networks = {"upper_body", "inter_leg", "stance_knee", "swing_knee", "stance_ankle",
                  "swing_ankle"};
    l.local_angle = {kPhiB, kPhiIl, kPhiKSt, kPhiKSw, kPhiASt, kPhiASw};
    l.local_rate = {kDPhiB, kDPhiIl, kDPhiKSt, kDPhiKSw, kDPhiASt, kDPhiASw};
    l.drive_sign = {-1, +1, +1, +1, +1, +1};
    l.bias = kBias;
    l.double_stance = kDoubleStance;
    l.isolated = {{kUpperBody, kInterLeg}};
    return l;
  }();
  return layout;
}

FootContacts foot_contacts(const Model2d& model, const Vec9& q,
                           const std::array<ContactPointResult, kNumContactPoints>& c) {
  FootContacts f;
  f.left = c[kHeelL].touching || c[kToeL].touching;
  f.right = c[kHeelR].touching || c[kToeR].touching;
  // ankle x = hip x + thigh and shank projections
  const auto& p = model.params;
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side;
    const double thigh = q[kTorso] + q[j], shank = thigh + q[j + 1];
    const double x = q[kX] + p.thigh.length_m * core::sin_cos(thigh).sin +
                     p.shank.length_m * core::sin_cos(shank).sin;
    (side == 0 ? f.left_ankle_x_m : f.right_ankle_x_m) = x;
  }
  return f;
}

void sense(const Vec9& q, const Vec9& qd, const control::Roles& roles, std::span<double> raw) {
  const int st = kHipL + 3 * static_cast<int>(roles.stance);
  const int sw = kHipL + 3 * static_cast<int>(roles.swing());
  raw[kPhiB] = q[kTorso];
  raw[kPhiTSt] = q[kTorso] + q[st];  // Eq. 1
  raw[kPhiIl] = q[sw] - q[st];       // Eq. 2
  raw[kPhiKSt] = q[st + 1];
  raw[kPhiKSw] = q[sw + 1];
  raw[kPhiASt] = q[st + 2];
  raw[kPhiASw] = q[sw + 2];
  raw[kDPhiB] = qd[kTorso];
  raw[kDPhiTSt] = qd[kTorso] + qd[st];
  raw[kDPhiIl] = qd[sw] - qd[st];
  raw[kDPhiKSt] = qd[st + 1];
  raw[kDPhiKSw] = qd[sw + 1];
  raw[kDPhiASt] = qd[st + 2];
  raw[kDPhiASw] = qd[sw + 2];
  raw[kDoubleStance] = roles.double_stance ? 1.0 : 0.0;
  raw[kBias] = 1.0;
}

Joint6 joint_torques(std::span<const double> tau, const control::Roles& roles) {
  Joint6 out;
  const int st = 3 * static_cast<int>(roles.stance);
  const int sw = 3 * static_cast<int>(roles.swing());
  out[st + 0] = tau[kUpperBody];
  out[sw + 0] = tau[kInterLeg];
  out[st + 1] = tau[kStanceKnee];
  out[sw + 1] = tau[kSwingKnee];
  out[st + 2] = tau[kStanceAnkle];
  out[sw + 2] = tau[kSwingAnkle];
  return out;
}

}  // namespace lrwalk::trial
