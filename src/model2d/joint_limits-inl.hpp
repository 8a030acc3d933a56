// Soft joint limits (paper Table 2) as one template over the lane type (core/lanes.hpp): the
// scalar joint_limit_torque (joint_limits.cpp) and the batched step (batch.cpp) both use it.
// A Highway per-target header (core/hwy_lanes-inl.hpp).
#if defined(LRWALK_MODEL2D_JOINT_LIMITS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_MODEL2D_JOINT_LIMITS_INL_H_
#undef LRWALK_MODEL2D_JOINT_LIMITS_INL_H_
#else
#define LRWALK_MODEL2D_JOINT_LIMITS_INL_H_
#endif

#include "lrwalk/core/hwy_lanes-inl.hpp"
#include "lrwalk/model2d/model.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::model2d::HWY_NAMESPACE {

using namespace lrwalk::core::HWY_NAMESPACE;  // NOLINT: the lane vocabulary

/// Limit torque of one joint at angle phi and rate phid: a stiff PD torque beyond the range
/// that only pushes back towards it (std::min(0, .) above the range, std::max(0, .) below).
/// With LimitDamping::approach the damper sees only the rate into the limit (phid > 0 above
/// the range, phid < 0 below), so the limit is a pure spring while the joint comes back.
template <class T>
T joint_limit_torque_t(const JointLimitParams& lim, T phi, T phid) {
  const auto above = phi > lim.max_rad, below = phi < lim.min_rad;
  if (!any_lane(above || below)) return T(0.0);
  T rate_down = phid, rate_up = phid;  // the rates the damper resists, above and below
  if (lim.damping == LimitDamping::approach) {
    rate_down = select(phid > 0.0, phid, T(0.0));
    rate_up = select(phid < 0.0, phid, T(0.0));
  }
  const T push_down = -lim.kp_Nm_per_rad * (phi - lim.max_rad) - lim.kd_Nms_per_rad * rate_down;
  const T push_up = -lim.kp_Nm_per_rad * (phi - lim.min_rad) - lim.kd_Nms_per_rad * rate_up;
  const T down = select(push_down < 0.0, push_down, T(0.0));
  const T up = select(0.0 < push_up, push_up, T(0.0));
  return select(above, down, select(below, up, T(0.0)));
}

/// Limit torques of the six joints (Joint6 order) into tau.
template <class T, class Coords, class Out>
void joint_limit_torques_t(const Human2dParams& p, const Coords& q, const Coords& qd, Out& tau) {
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side;
    tau[3 * side + 0] = joint_limit_torque_t<T>(p.hip_limit, q[j], qd[j]);
    tau[3 * side + 1] = joint_limit_torque_t<T>(p.knee_limit, q[j + 1], qd[j + 1]);
    tau[3 * side + 2] = joint_limit_torque_t<T>(p.ankle_limit, q[j + 2], qd[j + 2]);
  }
}

}  // namespace lrwalk::model2d::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
