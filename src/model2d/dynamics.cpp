#include "lrwalk/model2d/dynamics.hpp"

#include <hwy/highway.h>

#include <cmath>
#include <new>

#include "lrwalk/core/sincos-inl.hpp"
#include "lrwalk/model2d/joint_limits.hpp"

namespace lrwalk::model2d {

namespace {

using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

// sin and cos: core/sincos-inl.hpp's deterministic kernel, inlined (its double instantiation
// for the baseline target)
using SinCos = core::SinCos;
inline SinCos sin_cos(double x) { return core::HWY_NAMESPACE::sin_cos(x); }

// A 2-vector as two plain doubles. The kernel works on these rather than on Eigen's Vec2: GCC
// builds an Eigen 2-vector from two scalars by storing both halves to memory and reloading them
// as one packet, a store-to-load forward that stalls the load on every construction; plain pairs
// stay in registers.
struct P2 {
  double x, y;
};
inline P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
inline P2 operator*(double s, P2 a) { return {s * a.x, s * a.y}; }
inline double dot(P2 a, P2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }
// perpendicular (a rotated +90 deg): d/dtheta of a vector fixed in a link turning at theta
inline P2 perp(P2 a) { return {-a.y, a.x}; }
inline P2 p2(const Vec2& v) { return {v.x(), v.y()}; }

// Geometry of one leg at one instant, the vectors of docs/MODEL2D.md:
//   thigh_axis = l_t u_t, shank_axis = l_s u_s (u = (sin a, -cos a)),
//   S_t, S_s, S_f the mass-weighted levers of the links (sum over the links hanging from a joint
//   of m_i times that link's part of their position).
struct LegGeometry {
  P2 thigh_axis, shank_axis;
  P2 lever_thigh, lever_shank, lever_foot;
  SinCos foot;  // rotation of the foot frame
  P2 to_point(P2 local) const {  // ankle -> a point fixed in the foot
    return {foot.cos * local.x - foot.sin * local.y, foot.sin * local.x + foot.cos * local.y};
  }
};

LegGeometry leg_geometry(const Model2d& m, double a_thigh, double a_shank, double a_foot) {
  LegGeometry g;
  const SinCos thigh = sin_cos(a_thigh), shank = sin_cos(a_shank);
  g.foot = sin_cos(a_foot);
  const P2 ut{thigh.sin, -thigh.cos}, us{shank.sin, -shank.cos};
  g.thigh_axis = m.params.thigh.length_m * ut;
  g.shank_axis = m.params.shank.length_m * us;
  g.lever_thigh = m.thigh_lever_kgm * ut;
  g.lever_shank = m.shank_lever_kgm * us;
  g.lever_foot = m.params.foot.mass_kg * g.to_point(p2(m.foot_com_local_m));
  return g;
}

// The blocks of one leg in M p'' = Q (rows and columns thigh, shank, foot):
//   D symmetric 3x3 (lower triangle): M(j, k) = (l_j u_j) . S_k for j above k, M(j, j) the
//     inertia about the proximal joint;
//   C the 3x2 coupling with the hip (x, y), columns cx, cy: M(j, x) = -S_j,y, M(j, y) = S_j,x;
//   Q the leg's right-hand side.
struct LegBlocks {
  double d00, d10, d11, d20, d21, d22;
  double cx[3], cy[3];
  double Q[3];
};

LegBlocks leg_mass_blocks(const Model2d& m, const LegGeometry& g) {
  LegBlocks b;
  b.d00 = m.thigh_inertia_hip_kgm2;
  b.d11 = m.shank_inertia_knee_kgm2;
  b.d22 = m.foot_inertia_ankle_kgm2;
  b.d10 = dot(g.thigh_axis, g.lever_shank);
  b.d20 = dot(g.thigh_axis, g.lever_foot);
  b.d21 = dot(g.shank_axis, g.lever_foot);
  b.cx[0] = -g.lever_thigh.y;
  b.cx[1] = -g.lever_shank.y;
  b.cx[2] = -g.lever_foot.y;
  b.cy[0] = g.lever_thigh.x;
  b.cy[1] = g.lever_shank.x;
  b.cy[2] = g.lever_foot.x;
  b.Q[0] = b.Q[1] = b.Q[2] = 0.0;
  return b;
}

// The hip (x, y) block A (symmetric, lower triangle) and its right-hand side.
struct HipBlock {
  double a00, a10, a11;
  P2 Q;
};

// The contact points of one foot, gathered at the foot. A point force F at r from the ankle has
// the generalised force J^T F with J = [I, perp(s_t), perp(s_s), perp(r)] (2x5 over hip x, y and
// the thigh, shank, foot angles; perp(a) . F = a x F); an implicit damper of direction d adds
// dt c J^T d d^T J to M (docs/MODEL2D.md, "Integrators"). Gathered over the points k:
//   F = sum F_k, tau = sum r_k x F_k, W = sum W_k with W_k = sum_dampers dt c d d^T (2x2),
//   Wr = sum W_k perp(r_k), rWr = sum perp(r_k)^T W_k perp(r_k),
// so that the thigh and shank rows take the foot's totals once.
struct FootLoad {
  bool touching = false;
  P2 F{0.0, 0.0};
  double tau = 0.0;
  double W00 = 0.0, W10 = 0.0, W11 = 0.0;  // lower triangle of the symmetric W
  P2 Wr{0.0, 0.0};
  double rWr = 0.0;

  // one touching point at r from the ankle; damping = (dt c, dt ct), zero when explicit
  void add(P2 r, const ContactPointResult& c, P2 damping) {
    touching = true;
    const P2 f = p2(c.force_N);
    F = F + f;
    tau += cross(r, f);
    double w00 = 0.0, w10 = 0.0, w11 = 0.0;
    const auto add_damper = [&](P2 d, double wgt) {
      const double wx = wgt * d.x;
      w00 += wx * d.x;
      w10 += wx * d.y;
      w11 += wgt * d.y * d.y;
    };
    if (c.normal_damping && damping.x > 0.0) add_damper(p2(c.normal), damping.x);
    if (c.tangential_damping && damping.y > 0.0) add_damper(p2(c.tangent), damping.y);
    const P2 pr = perp(r);
    const P2 Wpr{w00 * pr.x + w10 * pr.y, w10 * pr.x + w11 * pr.y};
    W00 += w00;
    W10 += w10;
    W11 += w11;
    Wr = Wr + Wpr;
    rWr += dot(pr, Wpr);
  }

  // adds the foot's forces to Q and its dampers to M
  void apply(const LegGeometry& lg, HipBlock& hip, LegBlocks& leg) const {
    hip.Q = hip.Q + F;
    leg.Q[0] += cross(lg.thigh_axis, F);
    leg.Q[1] += cross(lg.shank_axis, F);
    leg.Q[2] += tau;
    const P2 pt = perp(lg.thigh_axis), ps = perp(lg.shank_axis);
    const P2 Wpt{W00 * pt.x + W10 * pt.y, W10 * pt.x + W11 * pt.y};
    const P2 Wps{W00 * ps.x + W10 * ps.y, W10 * ps.x + W11 * ps.y};
    hip.a00 += W00;
    hip.a10 += W10;
    hip.a11 += W11;
    leg.cx[0] += Wpt.x;
    leg.cx[1] += Wps.x;
    leg.cx[2] += Wr.x;
    leg.cy[0] += Wpt.y;
    leg.cy[1] += Wps.y;
    leg.cy[2] += Wr.y;
    leg.d00 += dot(pt, Wpt);
    leg.d10 += dot(ps, Wpt);
    leg.d11 += dot(ps, Wps);
    leg.d20 += dot(pt, Wr);
    leg.d21 += dot(ps, Wr);
    leg.d22 += rWr;
  }
};

// LDL^T factor of a leg block, D = L diag(d) L^T with L unit lower triangular (D is symmetric
// positive definite); 1/d is kept so that the solves multiply.
struct Ldlt3 {
  double l10, l20, l21;
  double inv_d[3];
};

inline Ldlt3 ldlt3(const LegBlocks& b) {
  Ldlt3 f;
  f.inv_d[0] = 1.0 / b.d00;
  f.l10 = b.d10 * f.inv_d[0];
  f.l20 = b.d20 * f.inv_d[0];
  const double d1 = b.d11 - f.l10 * b.d10;
  f.inv_d[1] = 1.0 / d1;
  f.l21 = (b.d21 - f.l20 * b.d10) * f.inv_d[1];
  const double d2 = b.d22 - f.l20 * b.d20 - f.l21 * f.l21 * d1;
  f.inv_d[2] = 1.0 / d2;
  return f;
}

// y = L^-1 b (forward substitution), in place
inline void forward_substitute(const Ldlt3& f, double (&b)[3]) {
  b[1] -= f.l10 * b[0];
  b[2] -= f.l20 * b[0] + f.l21 * b[1];
}

// x = L^-T z (back substitution), in place
inline void back_substitute(const Ldlt3& f, double (&z)[3]) {
  z[1] -= f.l21 * z[2];
  z[0] -= f.l10 * z[1] + f.l20 * z[2];
}

}  // namespace

void evaluate_dynamics(const Model2d& m, const terrain::Profile* ground, const Vec9& q,
                       const Vec9& qd, const Joint6& actuator_torque,
                       std::array<ContactPointState, kNumContactPoints>& contact_state, bool commit,
                       const DynamicsOptions& opt, DynamicsEval& out) {
  const double g = m.params.gravity_mps2;

  // joint torques: actuators plus soft limits
  double tau[kNumJoints];
  if (opt.joint_limits) {
    const Joint6 limit = joint_limit_torques(m.params, q, qd);
    out.limit_torque_Nm = limit;
    for (int i = 0; i < kNumJoints; ++i) tau[i] = actuator_torque[i] + limit[i];
  } else {
    out.limit_torque_Nm.setZero();
    for (int i = 0; i < kNumJoints; ++i) tau[i] = actuator_torque[i];
  }

  // absolute link angles and rates p = B q (absolute_from_relative): torso, then per leg thigh,
  // shank, foot
  const P2 hip_pos{q[kX], q[kY]}, hip_vel{qd[kX], qd[kY]};
  double angle[7], rate[7];
  angle[0] = q[kTorso];
  rate[0] = qd[kTorso];
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side, l = 1 + 3 * side;
    angle[l] = angle[0] + q[j];              // thigh = torso + hip
    angle[l + 1] = angle[l] + q[j + 1];      // shank = thigh + knee
    angle[l + 2] = angle[l + 1] + q[j + 2];  // foot = shank + ankle
    rate[l] = rate[0] + qd[j];
    rate[l + 1] = rate[l] + qd[j + 1];
    rate[l + 2] = rate[l + 1] + qd[j + 2];
  }

  // hip (x, y) block and its right-hand side: gravity and the convective sum_j S_j w_j^2
  HipBlock hip{m.total_mass_kg, 0.0, m.total_mass_kg, {0.0, -m.total_mass_kg * g}};

  // torso block (1x1): lever S_b = -m_b c_b u_b points up the torso
  const SinCos torso = sin_cos(angle[0]);
  const P2 lever_torso = -m.torso_lever_kgm * P2{torso.sin, -torso.cos};
  const double Db = m.torso_inertia_hip_kgm2;
  const P2 Cb = perp(lever_torso);
  // the hips' reaction torques act on the torso
  const double Qb = -g * lever_torso.x - tau[0] - tau[3];
  hip.Q = hip.Q + (rate[0] * rate[0]) * lever_torso;

  // implicit dampers: dt c of the normal and of the tangential damper (zero: explicit)
  const P2 damping = opt.implicit_damping_dt_s > 0.0
                         ? P2{opt.implicit_damping_dt_s * m.params.contact.c_Ns_per_m,
                              opt.implicit_damping_dt_s * m.params.contact.ct_Ns_per_m}
                         : P2{0.0, 0.0};

  // Solve M p'' = Q by eliminating the torso and leg blocks around the hip block a = (x'', y''):
  //   (A - Cb Cb^T / Db - sum_k C_k^T D_k^-1 C_k) a = Q_a - Cb Qb / Db - sum_k C_k^T D_k^-1 Q_k,
  //   b_k = D_k^-1 (Q_k - C_k a),  torso'' = (Qb - Cb . a) / Db.
  // With D_k = L diag(d) L^T and Y = L^-1 [C_k | Q_k]: C_k^T D_k^-1 [C_k | Q_k] = Y_C^T diag(1/d) Y
  // and b_k = L^-T diag(1/d) (Y_Q - Y_C a). S and rhs gather the sums; each leg is eliminated as
  // soon as its blocks are complete, keeping its factor and Y for the back substitution.
  const double inv_Db = 1.0 / Db;
  double s00 = -Cb.x * Cb.x * inv_Db, s10 = -Cb.x * Cb.y * inv_Db, s11 = -Cb.y * Cb.y * inv_Db;
  double rhs_x = -Cb.x * (Qb * inv_Db), rhs_y = -Cb.y * (Qb * inv_Db);
  Ldlt3 factor[2];
  LegBlocks legs[2];  // the blocks, after the elimination L^-1 [C | Q] in place of [C | Q]
  for (int side = 0; side < 2; ++side) {
    const int l = 1 + 3 * side;  // thigh in angle[]
    const double wt = rate[l], ws = rate[l + 1], wf = rate[l + 2];
    const LegGeometry lg = leg_geometry(m, angle[l], angle[l + 1], angle[l + 2]);
    LegBlocks& leg = legs[side] = leg_mass_blocks(m, lg);
    // gravity -g S_x, convective terms (docs/MODEL2D.md) and joint torques
    const double wt2 = wt * wt, ws2 = ws * ws, wf2 = wf * wf;
    const double th = tau[3 * side], tk = tau[3 * side + 1], ta = tau[3 * side + 2];
    leg.Q[0] = -g * lg.lever_thigh.x + ws2 * cross(lg.thigh_axis, lg.lever_shank) +
               wf2 * cross(lg.thigh_axis, lg.lever_foot) + th - tk;
    leg.Q[1] = -g * lg.lever_shank.x + wt2 * cross(lg.lever_shank, lg.thigh_axis) +
               wf2 * cross(lg.shank_axis, lg.lever_foot) + tk - ta;
    leg.Q[2] = -g * lg.lever_foot.x + wt2 * cross(lg.lever_foot, lg.thigh_axis) +
               ws2 * cross(lg.lever_foot, lg.shank_axis) + ta;
    hip.Q = hip.Q + (wt2 * lg.lever_thigh + ws2 * lg.lever_shank + wf2 * lg.lever_foot);

    if (ground == nullptr) {
      out.contacts[2 * side] = ContactPointResult{};
      out.contacts[2 * side + 1] = ContactPointResult{};
    } else {
      // contact points heel and toe of this foot
      const P2 ankle = hip_pos + lg.thigh_axis + lg.shank_axis;
      const P2 ankle_v = hip_vel + wt * perp(lg.thigh_axis) + ws * perp(lg.shank_axis);
      FootLoad load;
      for (int k = 0; k < 2; ++k) {
        const int cp = 2 * side + k;
        const P2 r = lg.to_point(p2(k == 0 ? m.heel_local_m : m.toe_local_m));
        const P2 pos = ankle + r, vel = ankle_v + wf * perp(r);
        ContactPointResult& c = out.contacts[cp];
        if (pos.y >= ground->max_height_m()) {
          // above the highest ground: cannot touch (the terrain frame is not looked up)
          c = ContactPointResult{};
          c.position_m.x() = pos.x;
          c.position_m.y() = pos.y;
          c.velocity_mps.x() = vel.x;
          c.velocity_mps.y() = vel.y;
          if (commit) contact_state[cp].in_contact = false;
          continue;
        }
        // constructed in place: contact_force() then builds its result directly in c
        // (guaranteed copy elision; ContactPointResult is trivially destructible), which saves
        // a copy and a stalled reload of the fields it has just stored
        ::new (static_cast<void*>(&c))
            ContactPointResult(contact_force(m.params.contact, *ground, Vec2(pos.x, pos.y),
                                             Vec2(vel.x, vel.y), contact_state[cp], commit));
        if (c.touching) load.add(r, c, damping);
      }
      if (load.touching) load.apply(lg, hip, leg);
    }

    // eliminate the leg
    const Ldlt3& f = factor[side] = ldlt3(leg);
    forward_substitute(f, leg.cx);
    forward_substitute(f, leg.cy);
    forward_substitute(f, leg.Q);
    for (int i = 0; i < 3; ++i) {
      const double ux = leg.cx[i] * f.inv_d[i], uy = leg.cy[i] * f.inv_d[i];
      s00 -= ux * leg.cx[i];
      s10 -= ux * leg.cy[i];
      s11 -= uy * leg.cy[i];
      rhs_x -= ux * leg.Q[i];
      rhs_y -= uy * leg.Q[i];
    }
  }
  s00 += hip.a00;
  s10 += hip.a10;
  s11 += hip.a11;
  rhs_x += hip.Q.x;
  rhs_y += hip.Q.y;

  // the 2x2 Schur complement (symmetric positive definite): Cramer's rule, one division (forward
  // stable for 2x2 systems, Higham, "Accuracy and Stability of Numerical Algorithms", 1.10.1)
  const double inv_det = 1.0 / (s00 * s11 - s10 * s10);
  const double ax = (s11 * rhs_x - s10 * rhs_y) * inv_det;
  const double ay = (s00 * rhs_y - s10 * rhs_x) * inv_det;
  double pdd[9];  // p'' = (x'', y'', link angular accelerations)
  pdd[0] = ax;
  pdd[1] = ay;
  pdd[2] = (Qb - Cb.x * ax - Cb.y * ay) * inv_Db;
  for (int side = 0; side < 2; ++side) {
    const Ldlt3& f = factor[side];
    const LegBlocks& y = legs[side];
    double z[3];
    for (int i = 0; i < 3; ++i) z[i] = (y.Q[i] - y.cx[i] * ax - y.cy[i] * ay) * f.inv_d[i];
    back_substitute(f, z);
    for (int i = 0; i < 3; ++i) pdd[3 + 3 * side + i] = z[i];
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
  const SinCos torso = sin_cos(p[2]);
  const P2 lever_torso = -m.torso_lever_kgm * P2{torso.sin, -torso.cos};
  M(2, 2) = m.torso_inertia_hip_kgm2;
  M(2, 0) = M(0, 2) = -lever_torso.y;
  M(2, 1) = M(1, 2) = lever_torso.x;
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    const LegBlocks b = leg_mass_blocks(m, leg_geometry(m, p[j], p[j + 1], p[j + 2]));
    Mat3 D;
    D << b.d00, b.d10, b.d20,  //
        b.d10, b.d11, b.d21,   //
        b.d20, b.d21, b.d22;
    Mat32 C;
    C << b.cx[0], b.cy[0],  //
        b.cx[1], b.cy[1],   //
        b.cx[2], b.cy[2];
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
