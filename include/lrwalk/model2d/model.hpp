// The planar seven-link walker: coordinates, the constant model and the mutable state.
//
// Conventions (docs/MODEL2D.md): x forward, y up, angles counter-clockwise positive with the walker
// moving to the right, zero = link vertical (torso up, legs down, sole level).
// Generalised coordinates q (9): hip x, hip y, torso absolute angle, then left hip, knee, ankle
// and right hip, knee, ankle as relative joint angles (child minus parent).
#pragma once

#include <Eigen/Core>
#include <array>

#include "lrwalk/model2d/params.hpp"

namespace lrwalk::model2d {

using Vec2 = Eigen::Vector2d;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
/// Six joint values in the order hip, knee, ankle of the left leg, then of the right leg.
using Joint6 = Eigen::Matrix<double, 6, 1>;

/// Index of each generalised coordinate in q.
enum Coord : int { kX = 0, kY, kTorso, kHipL, kKneeL, kAnkleL, kHipR, kKneeR, kAnkleR };
inline constexpr int kNumCoords = 9;
inline constexpr int kNumJoints = 6;
/// Names of the coordinates, as used in CSV headers (q_<name>, qd_<name>).
inline constexpr std::array<const char*, kNumCoords> kCoordNames = {
    "x", "y", "torso", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"};
/// Names of the joints, in Joint6 order.
inline constexpr std::array<const char*, kNumJoints> kJointNames = {
    "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"};

/// The two legs.
enum class Side : int { left = 0, right = 1 };
/// The four contact points, in this order everywhere.
enum ContactPoint : int { kHeelL = 0, kToeL, kHeelR, kToeR };
inline constexpr int kNumContactPoints = 4;
inline constexpr std::array<const char*, kNumContactPoints> kContactNames = {"heel_l", "toe_l",
                                                                             "heel_r", "toe_r"};

/// The model: parameters and constants derived from them once. Never written during a simulation;
/// one Model2d serves any number of threads.
struct Model2d {
  Human2dParams params;
  double total_mass_kg;
  double leg_length_m;         ///< thigh + shank + ankle height (0.928 m by default)
  Vec2 heel_local_m;           ///< heel relative to the ankle in the foot frame
  Vec2 toe_local_m;            ///< toe relative to the ankle in the foot frame
  Vec2 foot_com_local_m;       ///< foot centre of mass (triangle centroid) in the foot frame
  // constants of the mass matrix in absolute link angles (docs/MODEL2D.md, "Fast formulation")
  double torso_lever_kgm;      ///< m_b c_b
  double thigh_lever_kgm;      ///< m_t c_t + (m_s + m_f) l_t
  double shank_lever_kgm;      ///< m_s c_s + m_f l_s
  double torso_inertia_hip_kgm2;   ///< I_b + m_b c_b^2
  double thigh_inertia_hip_kgm2;   ///< I_t + m_t c_t^2 + (m_s + m_f) l_t^2
  double shank_inertia_knee_kgm2;  ///< I_s + m_s c_s^2 + m_f l_s^2
  double foot_inertia_ankle_kgm2;  ///< I_f + m_f |c_f|^2
};

/// Builds the model (derived constants) from parameters.
Model2d make_model(const Human2dParams& params);

/// Persistent state of one contact point between steps.
struct ContactPointState {
  bool in_contact = false;  ///< penetrating the ground at the last committed step
  double anchor_x_m = 0.0;  ///< x of the tangential spring's anchor on the ground
};

/// The mutable state of one simulation.
struct State2d {
  double t_s = 0.0;
  Vec9 q = Vec9::Zero();
  Vec9 qd = Vec9::Zero();
  std::array<ContactPointState, kNumContactPoints> contacts{};
};

/// Absolute angles of the seven links from q: torso, thigh, shank, foot (left), thigh, shank,
/// foot (right). Returned in a 9-vector with x and y in the first two slots (the "absolute
/// coordinates" p of docs/MODEL2D.md). The map is linear: p = B q.
Vec9 absolute_from_relative(const Vec9& q);
/// The inverse map q = B^-1 p.
Vec9 relative_from_absolute(const Vec9& p);

/// Positions of joints, centres of mass and contact points (for output, energy and tests).
struct Kinematics {
  Vec2 hip;
  std::array<Vec2, 2> knee, ankle, heel, toe;  ///< [left, right]
  std::array<Vec2, 7> com;                      ///< torso, thigh_l, shank_l, foot_l, thigh_r, ...
  std::array<Vec2, 7> com_velocity;
  std::array<double, 7> angle;                  ///< absolute link angles
  std::array<double, 7> angular_velocity;
};
Kinematics forward_kinematics(const Model2d& model, const Vec9& q, const Vec9& qd);

/// Forward lean of the standing pose: the angle at the ankles that puts the centre of mass of the
/// straight body above the middle of the soles (0.05 rad with Table 1), so heel and toe carry
/// equal loads. An upright body (lean 0) stands with its centre of mass 53 mm in front of the
/// heels, where the compliant contact lets the feet tilt back and the walker topples backwards.
double standing_lean_rad(const Model2d& model);

/// Static standing pose (Section 2.6): legs side by side, hips and knees straight, torso in line
/// with the legs, feet flat at ground height y_ground, the body leaning forward at the ankles by
/// standing_lean_rad(), heel and toe points at their static penetration depth, at rest.
State2d standing_state(const Model2d& model, double hip_x_m, double ground_y_m);

}  // namespace lrwalk::model2d
