// The sagittal part of what both walkers publish to the controller: the 14 sagittal sensor
// channels (Section 2.4; names as in the paper's Table 3), the six sagittal networks (Appendix B)
// and the one rule that reads those channels from a walker's angles under the stance/swing
// roles. The 2D layout is these channels plus DS and bias (trial/sensors.hpp); the 3D layout
// begins with them, in the same order, and its first six networks are these six
// (trial3d/sensors.hpp, which static_asserts it).
//
// Channels in our sign convention (docs/MODEL2D.md): phi_b = torso angle to the vertical;
// phi_t_st = stance thigh angle to gravity (Eq. 1); phi_il = swing thigh minus stance thigh
// (Eq. 2); phi_k_*, phi_a_* the relative knee and ankle angles; d* their rates.
#pragma once

#include <array>
#include <span>

#include "lrwalk/control/roles.hpp"

namespace lrwalk::trial {

/// Input channel indices of the sagittal channels (the first 14 of either layout).
enum SagittalInput : int {
  kPhiB = 0, kPhiTSt, kPhiIl, kPhiKSt, kPhiKSw, kPhiASt, kPhiASw,
  kDPhiB, kDPhiTSt, kDPhiIl, kDPhiKSt, kDPhiKSw, kDPhiASt, kDPhiASw,
  kNumSagittalInputs
};
/// Network indices of the sagittal networks (Appendix B): 1 upper body, 2 inter-leg, 3/4
/// stance/swing knee, 5/6 stance/swing ankle.
enum SagittalNetwork : int {
  kUpperBody = 0, kInterLeg, kStanceKnee, kSwingKnee, kStanceAnkle, kSwingAnkle,
  kNumSagittalNetworks
};

/// The channel names, in SagittalInput order.
inline constexpr std::array<const char*, kNumSagittalInputs> kSagittalInputNames = {
    "phi_b",  "phi_t_st",  "phi_il",  "phi_k_st",  "phi_k_sw",  "phi_a_st",  "phi_a_sw",
    "dphi_b", "dphi_t_st", "dphi_il", "dphi_k_st", "dphi_k_sw", "dphi_a_st", "dphi_a_sw"};
/// The network names, in SagittalNetwork order.
inline constexpr std::array<const char*, kNumSagittalNetworks> kSagittalNetworkNames = {
    "upper_body", "inter_leg", "stance_knee", "swing_knee", "stance_ankle", "swing_ankle"};
/// Each sagittal network's local angle and rate channel (its PD connections, Eq. 3) and the sign
/// of its drive (the upper-body network acts on the torso through the stance hip: -1).
inline constexpr std::array<int, kNumSagittalNetworks> kSagittalLocalAngle = {
    kPhiB, kPhiIl, kPhiKSt, kPhiKSw, kPhiASt, kPhiASw};
inline constexpr std::array<int, kNumSagittalNetworks> kSagittalLocalRate = {
    kDPhiB, kDPhiIl, kDPhiKSt, kDPhiKSw, kDPhiASt, kDPhiASw};
inline constexpr std::array<int, kNumSagittalNetworks> kSagittalDriveSign = {-1, +1, +1,
                                                                              +1, +1, +1};

/// A walker's sagittal angles (rad) and rates (rad/s); per leg, index 0 is left, 1 right.
struct SagittalAngles {
  double torso = 0.0, torso_rate = 0.0;      ///< the torso's angle to the vertical
  std::array<double, 2> thigh{}, thigh_rate{};  ///< each thigh's angle to gravity (Eq. 1)
  /// The per-leg angle whose swing-minus-stance difference is the inter-leg angle (Eq. 2): the
  /// 2D walker's hip joint angles, the 3D walker's thigh pitches.
  std::array<double, 2> inter_leg{}, inter_leg_rate{};
  std::array<double, 2> knee{}, knee_rate{};
  std::array<double, 2> ankle{}, ankle_rate{};
};

/// Writes the 14 sagittal channels (raw[0 .. kNumSagittalInputs - 1]) of the angles under the
/// roles: stance-side and swing-side channels from the roles' legs.
inline void sense_sagittal(const SagittalAngles& a, const control::Roles& roles,
                           std::span<double> raw) {
  const int st = static_cast<int>(roles.stance), sw = static_cast<int>(roles.swing());
  raw[kPhiB] = a.torso;
  raw[kPhiTSt] = a.thigh[st];                          // Eq. 1
  raw[kPhiIl] = a.inter_leg[sw] - a.inter_leg[st];     // Eq. 2
  raw[kPhiKSt] = a.knee[st];
  raw[kPhiKSw] = a.knee[sw];
  raw[kPhiASt] = a.ankle[st];
  raw[kPhiASw] = a.ankle[sw];
  raw[kDPhiB] = a.torso_rate;
  raw[kDPhiTSt] = a.thigh_rate[st];
  raw[kDPhiIl] = a.inter_leg_rate[sw] - a.inter_leg_rate[st];
  raw[kDPhiKSt] = a.knee_rate[st];
  raw[kDPhiKSw] = a.knee_rate[sw];
  raw[kDPhiASt] = a.ankle_rate[st];
  raw[kDPhiASw] = a.ankle_rate[sw];
}

}  // namespace lrwalk::trial
