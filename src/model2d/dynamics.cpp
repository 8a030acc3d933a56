#include "lrwalk/model2d/dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "lrwalk/model2d/joint_limits.hpp"

namespace lrwalk::model2d {

namespace {

using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Vec3 = Eigen::Vector3d;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// perpendicular (a rotated +90 deg): d/dtheta of a vector fixed in a link turning at theta
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

// Geometry of one leg at one instant, the vectors of docs/MODEL2D.md:
//   thigh_axis = l_t u_t, shank_axis = l_s u_s (u = (sin a, -cos a)),
//   S_t, S_s, S_f the mass-weighted levers of the links (sum over the links hanging from a joint
//   of m_i times that link's part of their position).
struct LegGeometry {
  Vec2 thigh_axis, shank_axis;
  Vec2 lever_thigh, lever_shank, lever_foot;
  double foot_cos, foot_sin;  // rotation of the foot frame
  Vec2 to_point(const Vec2& local) const {  // ankle -> a point fixed in the foot
    return {foot_cos * local.x() - foot_sin * local.y(), foot_sin * local.x() + foot_cos * local.y()};
  }
};

LegGeometry leg_geometry(const Model2d& m, double a_thigh, double a_shank, double a_foot) {
  LegGeometry g;
  const double st = std::sin(a_thigh), ct = std::cos(a_thigh);
  const double ss = std::sin(a_shank), cs = std::cos(a_shank);
  g.foot_sin = std::sin(a_foot);
  g.foot_cos = std::cos(a_foot);
  const Vec2 ut(st, -ct), us(ss, -cs);
  g.thigh_axis = m.params.thigh.length_m * ut;
  g.shank_axis = m.params.shank.length_m * us;
  g.lever_thigh = m.thigh_lever_kgm * ut;
  g.lever_shank = m.shank_lever_kgm * us;
  g.lever_foot = m.params.foot.mass_kg * g.to_point(m.foot_com_local_m);
  return g;
}

// The leg's 3x3 block of M (rows/cols thigh, shank, foot) and its 3x2 coupling with (x, y):
//   M(j, k) = (l_j u_j) . S_k for j above k, M(j, j) = inertia about the proximal joint,
//   M(j, x) = -S_j,y, M(j, y) = S_j,x.
void leg_mass_blocks(const Model2d& m, const LegGeometry& g, Mat3& D, Mat32& C) {
  D(0, 0) = m.thigh_inertia_hip_kgm2;
  D(1, 1) = m.shank_inertia_knee_kgm2;
  D(2, 2) = m.foot_inertia_ankle_kgm2;
  D(0, 1) = D(1, 0) = g.thigh_axis.dot(g.lever_shank);
  D(0, 2) = D(2, 0) = g.thigh_axis.dot(g.lever_foot);
  D(1, 2) = D(2, 1) = g.shank_axis.dot(g.lever_foot);
  C.row(0) << -g.lever_thigh.y(), g.lever_thigh.x();
  C.row(1) << -g.lever_shank.y(), g.lever_shank.x();
  C.row(2) << -g.lever_foot.y(), g.lever_foot.x();
}

}  // namespace

void evaluate_dynamics(const Model2d& m, const terrain::Profile* ground, const Vec9& q,
                       const Vec9& qd, const Joint6& actuator_torque,
                       std::array<ContactPointState, kNumContactPoints>& contact_state, bool commit,
                       const DynamicsOptions& opt, DynamicsEval& out) {
  const Vec9 p = absolute_from_relative(q);
  const Vec9 w = absolute_from_relative(qd);  // (x', y', link angular velocities)
  const double g = m.params.gravity_mps2;

  // joint torques: actuators plus soft limits
  Joint6 tau = actuator_torque;
  if (opt.joint_limits) {
    out.limit_torque_Nm = joint_limit_torques(m.params, q, qd);
    tau += out.limit_torque_Nm;
  } else {
    out.limit_torque_Nm.setZero();
  }

  // hip (x, y) block and its right-hand side: gravity and the convective sum_j S_j w_j^2
  Mat2 A = Mat2::Identity() * m.total_mass_kg;
  Vec2 Qa(0.0, -m.total_mass_kg * g);

  // torso block (1x1): lever S_b = -m_b c_b u_b points up the torso
  const Vec2 lever_torso = -m.torso_lever_kgm * Vec2(std::sin(p[2]), -std::cos(p[2]));
  const double Db = m.torso_inertia_hip_kgm2;
  const Vec2 Cb(-lever_torso.y(), lever_torso.x());
  // the hips' reaction torques act on the torso
  const double Qb = -g * lever_torso.x() - tau[0] - tau[3];
  Qa += lever_torso * (w[2] * w[2]);

  Mat3 D[2];
  Mat32 C[2];
  Vec3 Ql[2];
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;  // thigh index in p; hip joint index in q
    const LegGeometry lg = leg_geometry(m, p[j], p[j + 1], p[j + 2]);
    leg_mass_blocks(m, lg, D[side], C[side]);
    const double wt2 = w[j] * w[j], ws2 = w[j + 1] * w[j + 1], wf2 = w[j + 2] * w[j + 2];
    // gravity -g S_x, convective terms (docs/MODEL2D.md) and joint torques
    const double th = tau[3 * side], tk = tau[3 * side + 1], ta = tau[3 * side + 2];
    Vec3& Q = Ql[side];
    Q[0] = -g * lg.lever_thigh.x() + ws2 * cross(lg.thigh_axis, lg.lever_shank) +
           wf2 * cross(lg.thigh_axis, lg.lever_foot) + th - tk;
    Q[1] = -g * lg.lever_shank.x() + wt2 * cross(lg.lever_shank, lg.thigh_axis) +
           wf2 * cross(lg.shank_axis, lg.lever_foot) + tk - ta;
    Q[2] = -g * lg.lever_foot.x() + wt2 * cross(lg.lever_foot, lg.thigh_axis) +
           ws2 * cross(lg.lever_foot, lg.shank_axis) + ta;
    Qa += lg.lever_thigh * wt2 + lg.lever_shank * ws2 + lg.lever_foot * wf2;

    if (ground == nullptr) {
      out.contacts[2 * side] = ContactPointResult{};
      out.contacts[2 * side + 1] = ContactPointResult{};
      continue;
    }
    // contact points heel and toe of this foot
    const Vec2 hip(p[0], p[1]), hip_v(w[0], w[1]);
    const Vec2 ankle = hip + lg.thigh_axis + lg.shank_axis;
    const Vec2 ankle_v = hip_v + perp(lg.thigh_axis) * w[j] + perp(lg.shank_axis) * w[j + 1];
    for (int k = 0; k < 2; ++k) {
      const int cp = 2 * side + k;
      const Vec2 r = lg.to_point(k == 0 ? m.heel_local_m : m.toe_local_m);
      ContactPointResult& c = out.contacts[cp];
      c = contact_force(m.params.contact, *ground, ankle + r, ankle_v + perp(r) * w[j + 2],
                        contact_state[cp], commit);
      if (!c.touching) continue;
      // generalised force of the point force F: (F_x, F_y) on the hip, s x F on each leg link
      Qa += c.force_N;
      Q[0] += cross(lg.thigh_axis, c.force_N);
      Q[1] += cross(lg.shank_axis, c.force_N);
      Q[2] += cross(r, c.force_N);
      // implicit dampers: M += dt c J_d^T J_d with J_d = [d_x, d_y, s_t x d, s_s x d, r x d]
      if (opt.implicit_damping_dt_s > 0.0) {
        auto add_damper = [&](const Vec2& d, double coeff) {
          const double wgt = opt.implicit_damping_dt_s * coeff;
          const Vec3 jl(cross(lg.thigh_axis, d), cross(lg.shank_axis, d), cross(r, d));
          A.noalias() += wgt * d * d.transpose();
          C[side].noalias() += wgt * jl * d.transpose();
          D[side].noalias() += wgt * jl * jl.transpose();
        };
        if (c.normal_damping) add_damper(c.normal, m.params.contact.c_Ns_per_m);
        if (c.tangential_damping) add_damper(c.tangent, m.params.contact.ct_Ns_per_m);
      }
    }
  }

  // Solve M p'' = Q by eliminating the torso and leg blocks:
  //   b_k = D_k^-1 (Q_k - C_k a),  (A - sum C_k^T D_k^-1 C_k) a = Q_a - sum C_k^T D_k^-1 Q_k
  Mat2 S = A - Cb * Cb.transpose() / Db;
  Vec2 r = Qa - Cb * (Qb / Db);
  Eigen::Matrix<double, 3, 3> X[2];  // D^-1 [C | Q]
  for (int side = 0; side < 2; ++side) {
    Eigen::Matrix<double, 3, 3> rhs;
    rhs << C[side], Ql[side];
    X[side] = D[side].llt().solve(rhs);
    S.noalias() -= C[side].transpose() * X[side].leftCols<2>();
    r.noalias() -= C[side].transpose() * X[side].col(2);
  }
  const Vec2 a = S.llt().solve(r);
  Vec9 pdd;
  pdd[0] = a[0];
  pdd[1] = a[1];
  pdd[2] = (Qb - Cb.dot(a)) / Db;
  for (int side = 0; side < 2; ++side)
    pdd.segment<3>(3 + 3 * side) = X[side].col(2) - X[side].leftCols<2>() * a;
  out.qdd = relative_from_absolute(pdd);
}

Mat9 mass_matrix_absolute(const Model2d& m, const Vec9& p) {
  Mat9 M = Mat9::Zero();
  M(0, 0) = M(1, 1) = m.total_mass_kg;
  const Vec2 lever_torso = -m.torso_lever_kgm * Vec2(std::sin(p[2]), -std::cos(p[2]));
  M(2, 2) = m.torso_inertia_hip_kgm2;
  M(2, 0) = M(0, 2) = -lever_torso.y();
  M(2, 1) = M(1, 2) = lever_torso.x();
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    const LegGeometry lg = leg_geometry(m, p[j], p[j + 1], p[j + 2]);
    Mat3 D;
    Mat32 C;
    leg_mass_blocks(m, lg, D, C);
    M.block<3, 3>(j, j) = D;
    M.block<3, 2>(j, 0) = C;
    M.block<2, 3>(0, j) = C.transpose();
  }
  return M;
}

Mat9 mass_matrix(const Model2d& m, const Vec9& q) {
  // B: dp/dq, constant (absolute_from_relative is linear)
  Mat9 B;
  for (int i = 0; i < 9; ++i) B.col(i) = absolute_from_relative(Vec9::Unit(i));
  return B.transpose() * mass_matrix_absolute(m, absolute_from_relative(q)) * B;
}

}  // namespace lrwalk::model2d
