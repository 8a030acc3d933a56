// Reference equations of motion of the seven-link walker: the TMT method of Wisse & Schwab (2005)
// written out as in the textbook, in the relative coordinates q (docs/MODEL2D.md, "Reference TMT").
//
// This is a slow, independent check of the fast formulation in dynamics.hpp; it shares only the
// parameters (Human2dParams) and the coordinate conventions with it. The steps:
//   x(q)   the 21 body coordinates (x, y, angle of each body's centre of mass, in the order torso,
//          thigh_l, shank_l, foot_l, thigh_r, shank_r, foot_r), written once from the geometry;
//   T      = dx/dq (21x9), the Jacobian;
//   g      = (d/dq (T qd)) qd (21), the convective accelerations, so that xdd = T qdd + g;
//   M      = diag(m, m, I) per body (21x21);
//   F      the applied forces on the bodies (gravity, joint torques, contact point forces);
//   M_red qdd = rhs,  M_red = T^T M T,  rhs = T^T (F - M g)   (virtual power, d'Alembert).
// T and g are exact to rounding: x(q) is evaluated with a forward-mode jet (value, first and
// second derivative along one direction), not by finite differences and not with the fast code's
// closed forms.
#pragma once

#include <Eigen/Core>
#include <array>

#include "lrwalk/model2d/model.hpp"

namespace lrwalk::model2d {

/// Number of body coordinates of the TMT method: (x, y, angle) of 7 bodies.
inline constexpr int kNumBodyCoords = 21;
using Vec21 = Eigen::Matrix<double, kNumBodyCoords, 1>;
using Mat21x9 = Eigen::Matrix<double, kNumBodyCoords, kNumCoords>;
/// Jacobian of a point's world position with respect to q.
using Mat2x9 = Eigen::Matrix<double, 2, kNumCoords>;

/// A world-frame force acting on one contact point (N), in kContactNames order.
using PointForce = Vec2;

/// Everything the reference TMT evaluation computed for one state.
struct ReferenceTmt {
  Vec21 body_coords;             ///< x(q): per body (x_com, y_com, absolute angle), m and rad
  Mat21x9 T;                     ///< dx/dq
  Vec21 convective_acceleration; ///< g = (d/dq (T qd)) qd: xdd = T qdd + g
  Vec21 mass_diagonal;           ///< diag(M): per body (m, m, I_com), kg and kg m^2
  Vec21 applied_force;           ///< F: per body (F_x, F_y, moment about the COM), N and N m
  Mat9 reduced_mass_matrix;      ///< M_red = T^T M T
  Vec9 rhs;                      ///< T^T (F - M g)
  Vec9 qdd;                      ///< M_red^-1 rhs
};

/// Evaluates the textbook TMT equations of motion at (q, qd). joint_torque_total_Nm are all joint
/// torques (Joint6 order; actuators plus any limit torques), each acting +tau on the child link
/// and -tau on the parent; contact_forces are the ground forces on heel_l, toe_l, heel_r, toe_r.
/// Gravity is model.params.gravity_mps2 along -y. Only model.params is used.
ReferenceTmt reference_tmt(const Model2d& model, const Vec9& q, const Vec9& qd,
                           const Joint6& joint_torque_total_Nm,
                           const std::array<PointForce, kNumContactPoints>& contact_forces);

/// Reference kinematics of the four contact points (kContactNames order).
struct ReferenceContactKinematics {
  std::array<Vec2, kNumContactPoints> position_m;
  std::array<Vec2, kNumContactPoints> velocity_mps;  ///< J qd
  std::array<Mat2x9, kNumContactPoints> jacobian;     ///< J = d position / dq
};

/// Positions, velocities and Jacobians of the heel and toe points, from the same jet-evaluated
/// geometry as reference_tmt().
ReferenceContactKinematics reference_contact_kinematics(const Model2d& model, const Vec9& q,
                                                        const Vec9& qd);

/// The body coordinates x(q) alone, evaluated in plain doubles (for finite-difference checks of T
/// and g in the tests).
Vec21 reference_body_coords(const Model2d& model, const Vec9& q);

}  // namespace lrwalk::model2d
