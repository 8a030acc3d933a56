#include "lrwalk/model2d/joint_limits.hpp"

#include <algorithm>

namespace lrwalk::model2d {

double joint_limit_torque(const JointLimitParams& lim, double phi, double phid) {
  if (phi > lim.max_rad)
    return std::min(0.0, -lim.kp_Nm_per_rad * (phi - lim.max_rad) - lim.kd_Nms_per_rad * phid);
  if (phi < lim.min_rad)
    return std::max(0.0, -lim.kp_Nm_per_rad * (phi - lim.min_rad) - lim.kd_Nms_per_rad * phid);
  return 0.0;
}

Joint6 joint_limit_torques(const Human2dParams& p, const Vec9& q, const Vec9& qd) {
  Joint6 tau;
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side;
    tau[3 * side + 0] = joint_limit_torque(p.hip_limit, q[j], qd[j]);
    tau[3 * side + 1] = joint_limit_torque(p.knee_limit, q[j + 1], qd[j + 1]);
    tau[3 * side + 2] = joint_limit_torque(p.ankle_limit, q[j + 2], qd[j + 2]);
  }
  return tau;
}

}  // namespace lrwalk::model2d
