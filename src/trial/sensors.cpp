#include "lrwalk/trial/sensors.hpp"

#include <cmath>

#include "lrwalk/model2d/kinematics.hpp"

namespace lrwalk::trial {

using namespace model2d;

const control::ChannelLayout& sensor_layout() {
  static const control::ChannelLayout layout = [] {
    control::ChannelLayout l;
    l.model = "2d";
    l.inputs.assign(kSagittalInputNames.begin(), kSagittalInputNames.end());
    l.inputs.insert(l.inputs.end(), {"DS", "bias"});
    l.networks.assign(kSagittalNetworkNames.begin(), kSagittalNetworkNames.end());
    l.local_angle.assign(kSagittalLocalAngle.begin(), kSagittalLocalAngle.end());
    l.local_rate.assign(kSagittalLocalRate.begin(), kSagittalLocalRate.end());
    l.drive_sign.assign(kSagittalDriveSign.begin(), kSagittalDriveSign.end());
    l.bias = kBias;
    l.double_stance = kDoubleStance;
    l.isolated = {{kUpperBody, kInterLeg}};
    return l;
  }();
  return layout;
}

FootContacts foot_contacts(const Model2d& model, const Vec9& q,
                           const std::array<ContactPointResult, kNumContactPoints>& c) {
  return foot_contacts({c[kHeelL].touching, c[kToeL].touching, c[kHeelR].touching, c[kToeR].touching},
                       {ankle_x_m(model, q, 0), ankle_x_m(model, q, 1)});
}

void sense(const Vec9& q, const Vec9& qd, const control::Roles& roles, std::span<double> raw) {
  SagittalAngles a;
  a.torso = q[kTorso];
  a.torso_rate = qd[kTorso];
  for (int leg = 0; leg < 2; ++leg) {
    const int j = kHipL + 3 * leg;
    a.thigh[leg] = q[kTorso] + q[j];  // Eq. 1
    a.thigh_rate[leg] = qd[kTorso] + qd[j];
    a.inter_leg[leg] = q[j];  // Eq. 2: phi_il = q_hip_sw - q_hip_st
    a.inter_leg_rate[leg] = qd[j];
    a.knee[leg] = q[j + 1];
    a.knee_rate[leg] = qd[j + 1];
    a.ankle[leg] = q[j + 2];
    a.ankle_rate[leg] = qd[j + 2];
  }
  sense_sagittal(a, roles, raw);
  raw[kDoubleStance] = roles.double_stance ? 1.0 : 0.0;
  raw[kBias] = 1.0;
}

}  // namespace lrwalk::trial
