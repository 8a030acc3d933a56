#include "lrwalk/trial3d/sensors.hpp"

#include <stdexcept>

#include "lrwalk/trial/sagittal.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::trial3d {

// The 3D layout starts with the 14 sagittal channels of trial/sagittal.hpp, in the same order,
// then the lateral channels, and its first six networks are the sagittal six: one set of names
// and one sensing rule for both walkers (sil3d_mask and the 2D -> 3D genotype bootstrap rely on
// it; the 2D layout is the same prefix, trial/sensors.hpp).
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
static_assert(static_cast<int>(kPhiRoll) == static_cast<int>(trial::kNumSagittalInputs),
              "the lateral channels follow the sagittal ones");
static_assert(static_cast<int>(kUpperBody) == static_cast<int>(trial::kUpperBody));
static_assert(static_cast<int>(kInterLeg) == static_cast<int>(trial::kInterLeg));
static_assert(static_cast<int>(kStanceKnee) == static_cast<int>(trial::kStanceKnee));
static_assert(static_cast<int>(kSwingKnee) == static_cast<int>(trial::kSwingKnee));
static_assert(static_cast<int>(kStanceAnkle) == static_cast<int>(trial::kStanceAnkle));
static_assert(static_cast<int>(kSwingAnkle) == static_cast<int>(trial::kSwingAnkle));
static_assert(static_cast<int>(kHipAdduction) == static_cast<int>(trial::kNumSagittalNetworks),
              "the hip adduction network follows the sagittal ones");

const control::ChannelLayout& sensor_layout() {
  static const control::ChannelLayout layout = [] {
    control::ChannelLayout l;
    l.model = "3d";
    l.inputs.assign(trial::kSagittalInputNames.begin(), trial::kSagittalInputNames.end());
    l.inputs.insert(l.inputs.end(),
                    {"phi_roll", "phi_yaw", "phi_add", "phi_ar_st", "phi_ar_sw", "dphi_roll",
                     "dphi_yaw", "dphi_add", "dphi_ar_st", "dphi_ar_sw", "DS", "bias"});
    l.networks.assign(trial::kSagittalNetworkNames.begin(), trial::kSagittalNetworkNames.end());
    l.networks.push_back("hip_adduction");
    l.local_angle.assign(trial::kSagittalLocalAngle.begin(), trial::kSagittalLocalAngle.end());
    l.local_angle.push_back(kPhiAdd);
    l.local_rate.assign(trial::kSagittalLocalRate.begin(), trial::kSagittalLocalRate.end());
    l.local_rate.push_back(kDPhiAdd);
    l.drive_sign.assign(trial::kSagittalDriveSign.begin(), trial::kSagittalDriveSign.end());
    l.drive_sign.push_back(+1);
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
  // sagittal channels by the 2D walker's rule (trial/sagittal.hpp)
  const trial::SagittalAngles a{r.torso_pitch,      r.torso_pitch_rate,
                                r.thigh_pitch,      r.thigh_pitch_rate,  // Eq. 1
                                r.thigh_pitch,      r.thigh_pitch_rate,  // Eq. 2: sw - st pitch
                                r.knee,             r.knee_rate,
                                r.ankle,            r.ankle_rate};
  trial::sense_sagittal(a, roles, raw);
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
