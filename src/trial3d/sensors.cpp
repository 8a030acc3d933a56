#include "lrwalk/trial3d/sensors.hpp"

#include <stdexcept>

#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::trial3d {

// The 3D layout starts with the 2D layout's 14 sagittal channels, in the same order, and its
// first six networks are the 2D six: one set of names and one sensing order for both walkers
// (sil3d_mask and the 2D -> 3D genotype bootstrap rely on it).
static_assert(static_cast<int>(kPhiB) == static_cast<int>(trial::kPhiB));
static_assert(static_cast<int>(kPhiTSt) == static_cast<int>(trial::kPhiTSt));
static_assert(static_cast<int>(kPhiIl) == static_cast<int>(trial::kPhiIl));
static_assert(static_cast<int>(kPhiKSt) == static_cast<int>(trial::kPhiKSt));
static_assert(static_cast<int>(kPhiKSw) == static_cast<int>(trial::kPhiKSw));
static_assert(static_cast<int>(kPhiASt) == static_cast<int>(trial::kPhiASt));
static_assert(static_cast<int>(kPhiASw) == static_cast<int>(trial::kPhiASw));
static_assert(static_cast<int>(kDPhiB) == static_cast<int>(trial::kDPhiB));
static_assert(static_cast<int>(kDPhiTSt) == static_cast<int>(trial::kDPhiTSt));
static_assert(static_cast<int>(kDPhiIl) == static_cast<int>(trial::kDPhiIl));
static_assert(static_cast<int>(kDPhiKSt) == static_cast<int>(trial::kDPhiKSt));
static_assert(static_cast<int>(kDPhiKSw) == static_cast<int>(trial::kDPhiKSw));
static_assert(static_cast<int>(kDPhiASt) == static_cast<int>(trial::kDPhiASt));
static_assert(static_cast<int>(kDPhiASw) == static_cast<int>(trial::kDPhiASw));
static_assert(static_cast<int>(kUpperBody) == static_cast<int>(trial::kUpperBody));
static_assert(static_cast<int>(kInterLeg) == static_cast<int>(trial::kInterLeg));
static_assert(static_cast<int>(kStanceKnee) == static_cast<int>(trial::kStanceKnee));
static_assert(static_cast<int>(kSwingKnee) == static_cast<int>(trial::kSwingKnee));
static_assert(static_cast<int>(kStanceAnkle) == static_cast<int>(trial::kStanceAnkle));
static_assert(static_cast<int>(kSwingAnkle) == static_cast<int>(trial::kSwingAnkle));

const control::ChannelLayout& sensor_layout() {
  static const control::ChannelLayout layout = [] {
    control::ChannelLayout l;
    l.model = "3d";
    l.inputs = {"phi_b",     "phi_t_st",  "phi_il",    "phi_k_st",   "phi_k_sw",   "phi_a_st",
                "phi_a_sw",  "dphi_b",    "dphi_t_st", "dphi_il",    "dphi_k_st",  "dphi_k_sw",
                "dphi_a_st", "dphi_a_sw", "phi_roll",  "phi_yaw",    "phi_add",    "phi_ar_st",
                "phi_ar_sw", "dphi_roll", "dphi_yaw",  "dphi_add",   "dphi_ar_st", "dphi_ar_sw",
                "DS",        "bias"};
    l.networks = {"upper_body",   "inter_leg",   "stance_knee", "swing_knee",
                  "stance_ankle", "swing_ankle", "hip_adduction"};
    l.local_angle = {kPhiB, kPhiIl, kPhiKSt, kPhiKSw, kPhiASt, kPhiASw, kPhiAdd};
    l.local_rate = {kDPhiB, kDPhiIl, kDPhiKSt, kDPhiKSw, kDPhiASt, kDPhiASw, kDPhiAdd};
    l.drive_sign = {-1, +1, +1, +1, +1, +1, +1};
    l.bias = kBias;
    l.double_stance = kDoubleStance;
    l.isolated = {{kUpperBody, kInterLeg}};
    return l;
  }();
  return layout;
}

void sense(const model3d::Readout& r, const control::Roles& roles, std::span<double> raw) {
  const int st = static_cast<int>(roles.stance), sw = static_cast<int>(roles.swing());
  const double s = side_sign(roles);
  // sagittal channels exactly as in 2D (trial/sensors.hpp)
  raw[kPhiB] = r.torso_pitch;
  raw[kPhiTSt] = r.thigh_pitch[st];               // Eq. 1
  raw[kPhiIl] = r.thigh_pitch[sw] - r.thigh_pitch[st];  // Eq. 2
  raw[kPhiKSt] = r.knee[st];
  raw[kPhiKSw] = r.knee[sw];
  raw[kPhiASt] = r.ankle[st];
  raw[kPhiASw] = r.ankle[sw];
  raw[kDPhiB] = r.torso_pitch_rate;
  raw[kDPhiTSt] = r.thigh_pitch_rate[st];
  raw[kDPhiIl] = r.thigh_pitch_rate[sw] - r.thigh_pitch_rate[st];
  raw[kDPhiKSt] = r.knee_rate[st];
  raw[kDPhiKSw] = r.knee_rate[sw];
  raw[kDPhiASt] = r.ankle_rate[st];
  raw[kDPhiASw] = r.ankle_rate[sw];
  // lateral channels on the stance side (Section 4.2's flip, extended to every lateral channel)
  raw[kPhiRoll] = s * r.torso_roll;
  raw[kPhiYaw] = s * r.torso_yaw;
  raw[kPhiAdd] = s * r.hip_add;
  raw[kPhiArSt] = s * r.ankle_roll[st];
  raw[kPhiArSw] = s * r.ankle_roll[sw];
  raw[kDPhiRoll] = s * r.torso_roll_rate;
  raw[kDPhiYaw] = s * r.torso_yaw_rate;
  raw[kDPhiAdd] = s * r.hip_add_rate;
  raw[kDPhiArSt] = s * r.ankle_roll_rate[st];
  raw[kDPhiArSw] = s * r.ankle_roll_rate[sw];
  raw[kDoubleStance] = roles.double_stance ? 1.0 : 0.0;
  raw[kBias] = 1.0;
}

model3d::Torque7 joint_torques(std::span<const double> tau, const control::Roles& roles) {
  model3d::Torque7 out{};
  const int st = 3 * static_cast<int>(roles.stance), sw = 3 * static_cast<int>(roles.swing());
  out[model3d::kHipL + st] = tau[kUpperBody];
  out[model3d::kHipL + sw] = tau[kInterLeg];
  out[model3d::kKneeL + st] = tau[kStanceKnee];
  out[model3d::kKneeL + sw] = tau[kSwingKnee];
  out[model3d::kAnkleL + st] = tau[kStanceAnkle];
  out[model3d::kAnkleL + sw] = tau[kSwingAnkle];
  out[model3d::kHipAdd] = side_sign(roles) * tau[kHipAdduction];
  return out;
}

control::ConnectionMask sil3d_mask(const control::ConnectionMask& m2d) {
  const auto& l2 = trial::sensor_layout();
  const auto& l3 = sensor_layout();
  if (m2d.num_networks() != l2.num_networks() || m2d.num_inputs() != l2.num_inputs())
    throw std::invalid_argument("sil3d_mask: not a 2D mask");
  control::ConnectionMask m(l3.num_networks(), l3.num_inputs(), false);
  for (int n = 0; n < l2.num_networks(); ++n)
    for (int i = 0; i < l2.num_inputs(); ++i)
      if (m2d(n, i)) m.set(n, l3.input_index(l2.inputs[i]), true);
  // Section 2.5.3: "the torso roll and yaw angles and velocities, as well as the stance ankle
  // (plantarflexion/dorsiflexion) angle and velocity"; the issue adds the adduction angle itself
  // (its local connections, which every network keeps) and the bias
  for (int i : {kPhiRoll, kDPhiRoll, kPhiYaw, kDPhiYaw, kPhiAdd, kDPhiAdd, kPhiASt, kDPhiASt, kBias})
    m.set(kHipAdduction, i, true);
  return m;
}

}  // namespace lrwalk::trial3d
