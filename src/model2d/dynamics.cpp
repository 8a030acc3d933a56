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

// Absolute link angles (or rates) p = B q, the map of absolute_from_relative() written out here
// so that the hot path needs no call.
inline Vec9 absolute(const Vec9& q) {
  Vec9 p;
  p[0] = q[kX];
  p[1] = q[kY];
  p[2] = q[kTorso];
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    p[j] = p[2] + q[j];
    p[j + 1] = p[j] + q[j + 1];
    p[j + 2] = p[j + 1] + q[j + 2];
  }
  return p;
}

// LDL^T factor of a symmetric positive definite 3x3 block, D = L diag(d) L^T with L unit lower
// triangular; 1/d is kept so that the solves multiply.
struct Ldlt3 {
  double l10, l20, l21;
  double inv_d0, inv_d1, inv_d2;
};

inline Ldlt3 ldlt3(const Mat3& D) {
  Ldlt3 f;
  const double d0 = D(0, 0);
  f.inv_d0 = 1.0 / d0;
  f.l10 = D(1, 0) * f.inv_d0;
  f.l20 = D(2, 0) * f.inv_d0;
  const double d1 = D(1, 1) - f.l10 * D(1, 0);
  f.inv_d1 = 1.0 / d1;
  f.l21 = (D(2, 1) - f.l20 * D(1, 0)) * f.inv_d1;
  const double d2 = D(2, 2) - f.l20 * D(2, 0) - f.l21 * f.l21 * d1;
  f.inv_d2 = 1.0 / d2;
  return f;
}

// y = L^-1 b (forward substitution)
inline Vec3 forward_substitute(const Ldlt3& f, const Vec3& b) {
  const double y0 = b[0];
  const double y1 = b[1] - f.l10 * y0;
  return {y0, y1, b[2] - f.l20 * y0 - f.l21 * y1};
}

// x = L^-T z (back substitution)
inline Vec3 back_substitute(const Ldlt3& f, const Vec3& z) {
  const double x2 = z[2];
  const double x1 = z[1] - f.l21 * x2;
  return {z[0] - f.l10 * x1 - f.l20 * x2, x1, x2};
}

}  // namespace

void evaluate_dynamics(const Model2d& m, const terrain::Profile* ground, const Vec9& q,
                       const Vec9& qd, const Joint6& actuator_torque,
                       std::array<ContactPointState, kNumContactPoints>& contact_state, bool commit,
                       const DynamicsOptions& opt, DynamicsEval& out) {
  const Vec9 p = absolute(q);
  const Vec9 w = absolute(qd);  // (x', y', link angular velocities)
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

  // Solve M p'' = Q by eliminating the torso and leg blocks around the hip block a = (x'', y''):
  //   (A - Cb Cb^T / Db - sum_k C_k^T D_k^-1 C_k) a = Q_a - Cb Qb / Db - sum_k C_k^T D_k^-1 Q_k,
  //   b_k = D_k^-1 (Q_k - C_k a),  torso'' = (Qb - Cb . a) / Db.
  // With D_k = L diag(d) L^T, Y = L^-1 C_k and y = L^-1 Q_k: C_k^T D_k^-1 C_k = Y^T diag(1/d) Y,
  // C_k^T D_k^-1 Q_k = Y^T diag(1/d) y and b_k = L^-T diag(1/d) (y - Y a).
  const double inv_Db = 1.0 / Db;
  double s00 = A(0, 0) - Cb.x() * Cb.x() * inv_Db;
  double s01 = A(0, 1) - Cb.x() * Cb.y() * inv_Db;
  double s11 = A(1, 1) - Cb.y() * Cb.y() * inv_Db;
  double r0 = Qa.x() - Cb.x() * (Qb * inv_Db);
  double r1 = Qa.y() - Cb.y() * (Qb * inv_Db);
  Ldlt3 f[2];
  Vec3 Y0[2], Y1[2], y[2];  // L^-1 times the columns of C and Q
  for (int side = 0; side < 2; ++side) {
    f[side] = ldlt3(D[side]);
    Y0[side] = forward_substitute(f[side], C[side].col(0));
    Y1[side] = forward_substitute(f[side], C[side].col(1));
    y[side] = forward_substitute(f[side], Ql[side]);
    const double inv_d[3] = {f[side].inv_d0, f[side].inv_d1, f[side].inv_d2};
    for (int i = 0; i < 3; ++i) {
      const double u0 = Y0[side][i] * inv_d[i], u1 = Y1[side][i] * inv_d[i];
      s00 -= u0 * Y0[side][i];
      s01 -= u0 * Y1[side][i];
      s11 -= u1 * Y1[side][i];
      r0 -= u0 * y[side][i];
      r1 -= u1 * y[side][i];
    }
  }
  // the 2x2 Schur complement is symmetric positive definite: LDL^T by hand
  const double l = s01 / s00;
  const double a1 = (r1 - l * r0) / (s11 - l * s01);
  const double a0 = (r0 - s01 * a1) / s00;
  Vec9 pdd;
  pdd[0] = a0;
  pdd[1] = a1;
  pdd[2] = (Qb - Cb.x() * a0 - Cb.y() * a1) * inv_Db;
  for (int side = 0; side < 2; ++side) {
    const Vec3 z((y[side][0] - Y0[side][0] * a0 - Y1[side][0] * a1) * f[side].inv_d0,
                 (y[side][1] - Y0[side][1] * a0 - Y1[side][1] * a1) * f[side].inv_d1,
                 (y[side][2] - Y0[side][2] * a0 - Y1[side][2] * a1) * f[side].inv_d2);
    pdd.segment<3>(3 + 3 * side) = back_substitute(f[side], z);
  }
  // back to the relative coordinates: q'' = B^-1 p''
  out.qdd[kX] = pdd[0];
  out.qdd[kY] = pdd[1];
  out.qdd[kTorso] = pdd[2];
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    out.qdd[j] = pdd[j] - pdd[2];
    out.qdd[j + 1] = pdd[j + 1] - pdd[j];
    out.qdd[j + 2] = pdd[j + 2] - pdd[j + 1];
  }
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
