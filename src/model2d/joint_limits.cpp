// The soft joint limits: the double instantiation of the template in joint_limits-inl.hpp.
#include "lrwalk/model2d/joint_limits.hpp"

#include <hwy/highway.h>

#include "src/model2d/joint_limits-inl.hpp"

namespace lrwalk::model2d {

double joint_limit_torque(const JointLimitParams& lim, double phi, double phid) {
  return HWY_NAMESPACE::joint_limit_torque_t<double>(lim, phi, phid);
}

Joint6 joint_limit_torques(const Human2dParams& p, const Vec9& q, const Vec9& qd) {
  Joint6 tau;
  HWY_NAMESPACE::joint_limit_torques_t<double>(p, q, qd, tau);
  return tau;
}

}  // namespace lrwalk::model2d
