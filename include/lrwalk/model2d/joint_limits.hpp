// Soft joint limits (paper Table 2): stiff PD torques that act only beyond a joint's range and
// only push the joint back towards it.
#pragma once

#include "lrwalk/model2d/model.hpp"

namespace lrwalk::model2d {

/// Limit torque of one joint at angle phi and rate phid.
double joint_limit_torque(const JointLimitParams& limit, double phi_rad, double phid_radps);

/// Limit torques of the six joints (Joint6 order) for the state (q, qd).
Joint6 joint_limit_torques(const Human2dParams& params, const Vec9& q, const Vec9& qd);

}  // namespace lrwalk::model2d
