// The equations of motion of the seven-link walker (fast formulation, dynamics.hpp and
// docs/MODEL2D.md) as one template over the lane type (core/lanes.hpp): evaluate_dynamics
// (dynamics.cpp) is its double instantiation, the batched step (batch.cpp) its instantiation on
// Highway vectors, so each lane gets the scalar bits. A Highway per-target header
// (core/hwy_lanes-inl.hpp).
#if defined(LRWALK_MODEL2D_DYNAMICS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_MODEL2D_DYNAMICS_INL_H_
#undef LRWALK_MODEL2D_DYNAMICS_INL_H_
#else
#define LRWALK_MODEL2D_DYNAMICS_INL_H_
#endif

#include <type_traits>

#include "lrwalk/core/hwy_lanes-inl.hpp"
#include "lrwalk/core/sincos-inl.hpp"
#include "lrwalk/model2d/dynamics.hpp"
#include "src/model2d/contact-inl.hpp"
#include "src/model2d/joint_limits-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::model2d::HWY_NAMESPACE {

using namespace lrwalk::core::HWY_NAMESPACE;  // NOLINT: the lane vocabulary

namespace dynamics_detail {

// A 2-vector as two plain values (GCC builds an Eigen 2-vector from two scalars by storing both
// halves to memory and reloading them as one packet, a stalled store-to-load forward; plain pairs
// stay in registers).
template <class T>
struct P2 {
  T x, y;
};
template <class T>
P2<T> operator+(P2<T> a, P2<T> b) {
  return {a.x + b.x, a.y + b.y};
}
template <class S, class T>
P2<T> operator*(S s, P2<T> a) {
  return {s * a.x, s * a.y};
}
template <class T>
T dot(P2<T> a, P2<T> b) {
  return a.x * b.x + a.y * b.y;
}
template <class T>
T cross(P2<T> a, P2<T> b) {
  return a.x * b.y - a.y * b.x;
}
// perpendicular (a rotated +90 deg): d/dtheta of a vector fixed in a link turning at theta
template <class T>
P2<T> perp(P2<T> a) {
  return {-a.y, a.x};
}
template <class T>
P2<T> select_p2(MaskOf<T> m, P2<T> a, P2<T> b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y)};
}

// Geometry of one leg at one instant, the vectors of docs/MODEL2D.md:
//   thigh_axis = l_t u_t, shank_axis = l_s u_s (u = (sin a, -cos a)),
//   S_t, S_s, S_f the mass-weighted levers of the links (sum over the links hanging from a joint
//   of m_i times that link's part of their position).
template <class T>
struct LegGeometry {
  P2<T> thigh_axis, shank_axis;
  P2<T> lever_thigh, lever_shank, lever_foot;
  core::SinCosOf<T> foot;  // rotation of the foot frame
  P2<T> to_point(const Vec2& local) const {  // ankle -> a point fixed in the foot
    return {foot.cos * local.x() - foot.sin * local.y(), foot.sin * local.x() + foot.cos * local.y()};
  }
};

template <class T>
LegGeometry<T> leg_geometry(const Model2d& m, T a_thigh, T a_shank, T a_foot) {
  LegGeometry<T> g;
  const core::SinCosOf<T> thigh = core::HWY_NAMESPACE::sin_cos(a_thigh);
  const core::SinCosOf<T> shank = core::HWY_NAMESPACE::sin_cos(a_shank);
  g.foot = core::HWY_NAMESPACE::sin_cos(a_foot);
  const P2<T> ut{thigh.sin, -thigh.cos}, us{shank.sin, -shank.cos};
  g.thigh_axis = m.params.thigh.length_m * ut;
  g.shank_axis = m.params.shank.length_m * us;
  g.lever_thigh = m.thigh_lever_kgm * ut;
  g.lever_shank = m.shank_lever_kgm * us;
  g.lever_foot = m.params.foot.mass_kg * g.to_point(m.foot_com_local_m);
  return g;
}

// The blocks of one leg in M p'' = Q (rows and columns thigh, shank, foot):
//   D symmetric 3x3 (lower triangle): M(j, k) = (l_j u_j) . S_k for j above k, M(j, j) the
//     inertia about the proximal joint;
//   C the 3x2 coupling with the hip (x, y), columns cx, cy: M(j, x) = -S_j,y, M(j, y) = S_j,x;
//   Q the leg's right-hand side.
template <class T>
struct LegBlocks {
  T d00, d10, d11, d20, d21, d22;
  T cx[3], cy[3];
  T Q[3];
};

// (into b rather than returned: on avx2 the copy of a returned LegBlocks<Lanes> into the legs'
// array was a `rep movsq` of 480 bytes, 10 % of the batched step's samples)
template <class T>
void leg_mass_blocks(const Model2d& m, const LegGeometry<T>& g, LegBlocks<T>& b) {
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
}

// The hip (x, y) block A (symmetric, lower triangle) and its right-hand side.
template <class T>
struct HipBlock {
  T a00, a10, a11;
  P2<T> Q;
};

// The contact points of one foot, gathered at the foot. A point force F at r from the ankle has
// the generalised force J^T F with J = [I, perp(s_t), perp(s_s), perp(r)] (2x5 over hip x, y and
// the thigh, shank, foot angles; perp(a) . F = a x F); an implicit damper of direction d adds
// dt c J^T d d^T J to M (docs/MODEL2D.md, "Integrators"). Gathered over the points k:
//   F = sum F_k, tau = sum r_k x F_k, W = sum W_k with W_k = sum_dampers dt c d d^T (2x2),
//   Wr = sum W_k perp(r_k), rWr = sum perp(r_k)^T W_k perp(r_k),
// so that the thigh and shank rows take the foot's totals once. Lanes whose points do not touch
// keep their values (select), so every lane sums exactly what the scalar code sums.
template <class T>
struct FootLoad {
  MaskOf<T> touching;
  P2<T> F{0.0, 0.0};
  T tau = 0.0;
  T W00 = 0.0, W10 = 0.0, W11 = 0.0;  // lower triangle of the symmetric W
  P2<T> Wr{0.0, 0.0};
  T rWr = 0.0;

  explicit FootLoad(MaskOf<T> none) : touching(none) {}

  // one point at r from the ankle, in the lanes where it touches; damping = (dt c, dt ct), zero
  // when explicit
  void add(P2<T> r, const ContactOf<T>& c, P2<double> damping) {
    const MaskOf<T> t = c.touching;
    if (!any_lane(t)) return;
    touching = touching || t;
    const P2<T> f{c.fx, c.fy};
    F = select_p2(t, F + f, F);
    tau = select(t, tau + cross(r, f), tau);
    T w00 = 0.0, w10 = 0.0, w11 = 0.0;
    const auto add_damper = [&](MaskOf<T> on, P2<T> d, double wgt) {
      const T wx = wgt * d.x;
      w00 = select(on, w00 + wx * d.x, w00);
      w10 = select(on, w10 + wx * d.y, w10);
      w11 = select(on, w11 + wgt * d.y * d.y, w11);
    };
    if (damping.x > 0.0) add_damper(c.normal_damping, P2<T>{c.nx, c.ny}, damping.x);
    if (damping.y > 0.0) add_damper(c.tangential_damping, P2<T>{c.tx, c.ty}, damping.y);
    const P2<T> pr = perp(r);
    const P2<T> Wpr{w00 * pr.x + w10 * pr.y, w10 * pr.x + w11 * pr.y};
    W00 = select(t, W00 + w00, W00);
    W10 = select(t, W10 + w10, W10);
    W11 = select(t, W11 + w11, W11);
    Wr = select_p2(t, Wr + Wpr, Wr);
    rWr = select(t, rWr + dot(pr, Wpr), rWr);
  }

  // adds the foot's forces to Q and its dampers to M, in the lanes where the foot touches
  void apply(const LegGeometry<T>& lg, HipBlock<T>& hip, LegBlocks<T>& leg) const {
    const MaskOf<T> t = touching;
    if (!any_lane(t)) return;
    const auto add = [&](T& a, T b) { a = select(t, a + b, a); };
    add(hip.Q.x, F.x);
    add(hip.Q.y, F.y);
    add(leg.Q[0], cross(lg.thigh_axis, F));
    add(leg.Q[1], cross(lg.shank_axis, F));
    add(leg.Q[2], tau);
    const P2<T> pt = perp(lg.thigh_axis), ps = perp(lg.shank_axis);
    const P2<T> Wpt{W00 * pt.x + W10 * pt.y, W10 * pt.x + W11 * pt.y};
    const P2<T> Wps{W00 * ps.x + W10 * ps.y, W10 * ps.x + W11 * ps.y};
    add(hip.a00, W00);
    add(hip.a10, W10);
    add(hip.a11, W11);
    add(leg.cx[0], Wpt.x);
    add(leg.cx[1], Wps.x);
    add(leg.cx[2], Wr.x);
    add(leg.cy[0], Wpt.y);
    add(leg.cy[1], Wps.y);
    add(leg.cy[2], Wr.y);
    add(leg.d00, dot(pt, Wpt));
    add(leg.d10, dot(ps, Wpt));
    add(leg.d11, dot(ps, Wps));
    add(leg.d20, dot(pt, Wr));
    add(leg.d21, dot(ps, Wr));
    add(leg.d22, rWr);
  }
};

// LDL^T factor of a leg block, D = L diag(d) L^T with L unit lower triangular (D is symmetric
// positive definite); 1/d is kept so that the solves multiply.
template <class T>
struct Ldlt3 {
  T l10, l20, l21;
  T inv_d[3];
};

template <class T>
Ldlt3<T> ldlt3(const LegBlocks<T>& b) {
  Ldlt3<T> f;
  f.inv_d[0] = 1.0 / b.d00;
  f.l10 = b.d10 * f.inv_d[0];
  f.l20 = b.d20 * f.inv_d[0];
  const T d1 = b.d11 - f.l10 * b.d10;
  f.inv_d[1] = 1.0 / d1;
  f.l21 = (b.d21 - f.l20 * b.d10) * f.inv_d[1];
  const T d2 = b.d22 - f.l20 * b.d20 - f.l21 * f.l21 * d1;
  f.inv_d[2] = 1.0 / d2;
  return f;
}

// y = L^-1 b (forward substitution), in place
template <class T>
void forward_substitute(const Ldlt3<T>& f, T (&b)[3]) {
  b[1] -= f.l10 * b[0];
  b[2] -= f.l20 * b[0] + f.l21 * b[1];
}

// x = L^-T z (back substitution), in place
template <class T>
void back_substitute(const Ldlt3<T>& f, T (&z)[3]) {
  z[1] -= f.l21 * z[2];
  z[0] -= f.l10 * z[1] + f.l20 * z[2];
}

}  // namespace dynamics_detail

/// The x of the ankle of leg `side` (0 left, 1 right) in every lane: hip x plus the horizontal
/// projections of the thigh and the shank (kinematics.hpp's ankle_x_m is the double instance).
template <class T, class Coords>
T ankle_x_t(const Model2d& m, const Coords& q, int side) {
  const int j = kHipL + 3 * side;
  const T thigh = q[kTorso] + q[j], shank = thigh + q[j + 1];
  return q[kX] + m.params.thigh.length_m * core::HWY_NAMESPACE::sin_cos(thigh).sin +
         m.params.shank.length_m * core::HWY_NAMESPACE::sin_cos(shank).sin;
}

/// evaluate_dynamics (dynamics.hpp) for every lane: accelerations of (q, qd) under actuator
/// torques (Joint6 order), gravity, joint limits and ground contact (ground == nullptr: no
/// ground). Coords index like Vec9 (q[kX], ...), Torques like Joint6, ContactStates like the
/// array of ContactStateOf<T> or ContactPointState, Eval like DynamicsEval.
template <class T, class Ground, class Coords, class Torques, class ContactStates, class Eval>
void evaluate_dynamics_t(const Model2d& m, const Ground* ground, const Coords& q, const Coords& qd,
                         const Torques& actuator_torque, ContactStates& contact_state, bool commit,
                         const DynamicsOptions& opt, Eval& out) {
  using namespace dynamics_detail;
  const double g = m.params.gravity_mps2;

  // joint torques: actuators plus soft limits
  T tau[kNumJoints];
  if (opt.joint_limits) {
    T limit[kNumJoints];
    joint_limit_torques_t<T>(m.params, q, qd, limit);
    for (int i = 0; i < kNumJoints; ++i) {
      out.limit_torque_Nm[i] = limit[i];
      tau[i] = actuator_torque[i] + limit[i];
    }
  } else {
    for (int i = 0; i < kNumJoints; ++i) {
      out.limit_torque_Nm[i] = T(0.0);
      tau[i] = actuator_torque[i];
    }
  }

  // absolute link angles and rates p = B q (absolute_from_relative): torso, then per leg thigh,
  // shank, foot
  const P2<T> hip_pos{q[kX], q[kY]}, hip_vel{qd[kX], qd[kY]};
  T angle[7], rate[7];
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
  HipBlock<T> hip{m.total_mass_kg, 0.0, m.total_mass_kg, {0.0, -m.total_mass_kg * g}};

  // torso block (1x1): lever S_b = -m_b c_b u_b points up the torso
  const core::SinCosOf<T> torso = core::HWY_NAMESPACE::sin_cos(angle[0]);
  const P2<T> lever_torso = -m.torso_lever_kgm * P2<T>{torso.sin, -torso.cos};
  const double Db = m.torso_inertia_hip_kgm2;
  const P2<T> Cb = perp(lever_torso);
  // the hips' reaction torques act on the torso
  const T Qb = -g * lever_torso.x - tau[0] - tau[3];
  hip.Q = hip.Q + (rate[0] * rate[0]) * lever_torso;

  // implicit dampers: dt c of the normal and of the tangential damper (zero: explicit)
  const P2<double> damping = opt.implicit_damping_dt_s > 0.0
                                 ? P2<double>{opt.implicit_damping_dt_s * m.params.contact.c_Ns_per_m,
                                              opt.implicit_damping_dt_s * m.params.contact.ct_Ns_per_m}
                                 : P2<double>{0.0, 0.0};

  // Solve M p'' = Q by eliminating the torso and leg blocks around the hip block a = (x'', y''):
  //   (A - Cb Cb^T / Db - sum_k C_k^T D_k^-1 C_k) a = Q_a - Cb Qb / Db - sum_k C_k^T D_k^-1 Q_k,
  //   b_k = D_k^-1 (Q_k - C_k a),  torso'' = (Qb - Cb . a) / Db.
  // With D_k = L diag(d) L^T and Y = L^-1 [C_k | Q_k]: C_k^T D_k^-1 [C_k | Q_k] = Y_C^T diag(1/d) Y
  // and b_k = L^-T diag(1/d) (Y_Q - Y_C a). S and rhs gather the sums; each leg is eliminated as
  // soon as its blocks are complete, keeping its factor and Y for the back substitution.
  const double inv_Db = 1.0 / Db;
  T s00 = -Cb.x * Cb.x * inv_Db, s10 = -Cb.x * Cb.y * inv_Db, s11 = -Cb.y * Cb.y * inv_Db;
  T rhs_x = -Cb.x * (Qb * inv_Db), rhs_y = -Cb.y * (Qb * inv_Db);
  Ldlt3<T> factor[2];
  LegBlocks<T> legs[2];  // the blocks, after the elimination L^-1 [C | Q] in place of [C | Q]
  for (int side = 0; side < 2; ++side) {
    const int l = 1 + 3 * side;  // thigh in angle[]
    const T wt = rate[l], ws = rate[l + 1], wf = rate[l + 2];
    const LegGeometry<T> lg = leg_geometry(m, angle[l], angle[l + 1], angle[l + 2]);
    LegBlocks<T>& leg = legs[side];
    leg_mass_blocks(m, lg, leg);
    // gravity -g S_x, convective terms (docs/MODEL2D.md) and joint torques
    const T wt2 = wt * wt, ws2 = ws * ws, wf2 = wf * wf;
    const T th = tau[3 * side], tk = tau[3 * side + 1], ta = tau[3 * side + 2];
    leg.Q[0] = -g * lg.lever_thigh.x + ws2 * cross(lg.thigh_axis, lg.lever_shank) +
               wf2 * cross(lg.thigh_axis, lg.lever_foot) + th - tk;
    leg.Q[1] = -g * lg.lever_shank.x + wt2 * cross(lg.lever_shank, lg.thigh_axis) +
               wf2 * cross(lg.shank_axis, lg.lever_foot) + tk - ta;
    leg.Q[2] = -g * lg.lever_foot.x + wt2 * cross(lg.lever_foot, lg.thigh_axis) +
               ws2 * cross(lg.lever_foot, lg.shank_axis) + ta;
    hip.Q = hip.Q + (wt2 * lg.lever_thigh + ws2 * lg.lever_shank + wf2 * lg.lever_foot);

    if (ground == nullptr) {
      assign(out.contacts[2 * side], no_contact(T(0.0), T(0.0), T(0.0), T(0.0)));
      assign(out.contacts[2 * side + 1], no_contact(T(0.0), T(0.0), T(0.0), T(0.0)));
    } else {
      // contact points heel and toe of this foot; a point above the highest ground cannot touch
      // (its terrain frame is not looked up)
      const P2<T> ankle = hip_pos + lg.thigh_axis + lg.shank_axis;
      const P2<T> ankle_v = hip_vel + wt * perp(lg.thigh_axis) + ws * perp(lg.shank_axis);
      const T max_height = ground_max_height(*ground);
      FootLoad<T> load(T(0.0) != T(0.0));
      for (int k = 0; k < 2; ++k) {
        const int cp = 2 * side + k;
        const P2<T> r = lg.to_point(k == 0 ? m.heel_local_m : m.toe_local_m);
        const P2<T> pos = ankle + r, vel = ankle_v + wf * perp(r);
        ContactStateOf<T> state{contact_state[cp].in_contact, contact_state[cp].anchor_x_m};
        const auto contact = [&](ContactOf<T>& c) {
          contact_force_into_t(m.params.contact, *ground, !(pos.y >= max_height), pos.x, pos.y,
                               vel.x, vel.y, state, commit, c);
          load.add(r, c, damping);
        };
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(out.contacts[cp])>, ContactOf<T>>) {
          contact(out.contacts[cp]);  // lanes: in the output's own slot, not copied into it
        } else {
          ContactOf<T> c;
          contact(c);
          assign(out.contacts[cp], c);
        }
        if (commit) {
          contact_state[cp].in_contact = state.in_contact;
          contact_state[cp].anchor_x_m = state.anchor_x_m;
        }
      }
      load.apply(lg, hip, leg);
    }

    // eliminate the leg
    const Ldlt3<T>& f = factor[side] = ldlt3(leg);
    forward_substitute(f, leg.cx);
    forward_substitute(f, leg.cy);
    forward_substitute(f, leg.Q);
    for (int i = 0; i < 3; ++i) {
      const T ux = leg.cx[i] * f.inv_d[i], uy = leg.cy[i] * f.inv_d[i];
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
  const T inv_det = 1.0 / (s00 * s11 - s10 * s10);
  const T ax = (s11 * rhs_x - s10 * rhs_y) * inv_det;
  const T ay = (s00 * rhs_y - s10 * rhs_x) * inv_det;
  T pdd[9];  // p'' = (x'', y'', link angular accelerations)
  pdd[0] = ax;
  pdd[1] = ay;
  pdd[2] = (Qb - Cb.x * ax - Cb.y * ay) * inv_Db;
  for (int side = 0; side < 2; ++side) {
    const Ldlt3<T>& f = factor[side];
    const LegBlocks<T>& y = legs[side];
    T z[3];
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

}  // namespace lrwalk::model2d::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
