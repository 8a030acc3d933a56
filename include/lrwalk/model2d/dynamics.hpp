// Equations of motion of the seven-link walker, fast formulation (docs/MODEL2D.md).
//
// The dynamics are those of the TMT method (Wisse & Schwab 2005) written in absolute link angles
// p = (x, y, phi_torso, phi_thigh_l, phi_shank_l, phi_foot_l, phi_thigh_r, ...): there the mass
// matrix M(p) = sum_i m_i J_i^T J_i + diag(I) has entries K cos(angle difference) with constants
// precomputed in Model2d, the two legs do not couple with each other nor with the torso, and
// M p'' = Q is solved by eliminating the torso and leg blocks around the hip (x, y) block
// (a Schur complement on a 2x2 system). The textbook TMT form in the relative coordinates q is in
// reference_tmt.hpp; a test checks the two agree.
#pragma once

#include <array>

#include "lrwalk/model2d/contact.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/profile.hpp"

namespace lrwalk::model2d {

/// Switches of one evaluation of the dynamics.
struct DynamicsOptions {
  bool joint_limits = true;  ///< add the Table 2 soft limit torques
  /// When > 0, the active contact dampers are treated implicitly over a step of this length:
  /// dt c J^T J is added to the mass matrix before the solve (docs/MODEL2D.md, "Integrators").
  double implicit_damping_dt_s = 0.0;
};

/// What one evaluation of the dynamics computed.
struct DynamicsEval {
  Vec9 qdd = Vec9::Zero();          ///< accelerations of q
  Joint6 limit_torque_Nm = Joint6::Zero();
  std::array<ContactPointResult, kNumContactPoints> contacts{};
};

/// Accelerations for state (q, qd) under actuator torques (Joint6 order, relative joints), gravity,
/// joint limits and ground contact (ground == nullptr: no ground). contact_state is updated when
/// commit is true (see contact_force).
void evaluate_dynamics(const Model2d& model, const terrain::Profile* ground, const Vec9& q,
                       const Vec9& qd, const Joint6& actuator_torque_Nm,
                       std::array<ContactPointState, kNumContactPoints>& contact_state, bool commit,
                       const DynamicsOptions& options, DynamicsEval& out);

/// Mass matrix in absolute coordinates p (for tests and energy).
Mat9 mass_matrix_absolute(const Model2d& model, const Vec9& p);
/// Mass matrix in the relative coordinates q: B^T M(p) B.
Mat9 mass_matrix(const Model2d& model, const Vec9& q);

}  // namespace lrwalk::model2d
