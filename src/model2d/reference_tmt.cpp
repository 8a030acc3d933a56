#include "lrwalk/model2d/reference_tmt.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace lrwalk::model2d {

namespace {

// A second-order forward-mode jet: the value of f(t) = h(q + t v) at t = 0 and its first and second
// derivatives in t. With h the body coordinates x(q): d = T v and dd = v^T (d^2 x/dq^2) v, which
// for v = qd is the convective term g = (d/dq (T qd)) qd, and for v = e_j makes d column j of T.
struct Jet {
  double v = 0.0;   // value
  double d = 0.0;   // first derivative along the direction
  double dd = 0.0;  // second derivative along the direction
};

inline Jet operator+(const Jet& a, const Jet& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(const Jet& a, const Jet& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(const Jet& a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator*(double s, const Jet& a) { return {s * a.v, s * a.d, s * a.dd}; }
// product rule: (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''
inline Jet operator*(const Jet& a, const Jet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
// chain rule: (sin a)' = cos a a', (sin a)'' = -sin a a'^2 + cos a a''
inline Jet sin(const Jet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d, -s * a.d * a.d + c * a.dd};
}
inline Jet cos(const Jet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d, -c * a.d * a.d - s * a.dd};
}

template <class S>
struct Point {
  S x, y;
};

template <class S>
Point<S> operator+(const Point<S>& a, const Point<S>& b) {
  return {a.x + b.x, a.y + b.y};
}

// A point at distance len along a leg link at absolute angle a: len (sin a, -cos a).
template <class S>
Point<S> along_leg(double len, const S& a) {
  using std::cos;
  using std::sin;
  return {len * sin(a), -len * cos(a)};
}

// A point with coordinates (lx, ly) in the frame of a link at absolute angle a, rotated into the
// world: R(a) (lx, ly).
template <class S>
Point<S> rotated(const S& a, double lx, double ly) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  return {lx * c - ly * s, lx * s + ly * c};
}

// The geometry of the walker, written once for any scalar type: the 21 body coordinates
// (x_com, y_com, absolute angle per body) and the 4 contact points, from q in the conventions of
// model.hpp. Works from the parameters alone (Table 1), not from Model2d's derived constants.
template <class S>
struct Geometry {
  std::array<S, kNumBodyCoords> body;
  std::array<Point<S>, kNumContactPoints> contact;
};

template <class S>
Geometry<S> geometry(const Human2dParams& par, const std::array<S, kNumCoords>& q) {
  Geometry<S> out;
  const Point<S> hip{q[kX], q[kY]};
  // torso: its centre of mass lies c_b up the torso axis, i.e. -c_b (sin a, -cos a) from the hip
  const S a_torso = q[kTorso];
  const Point<S> torso_com = hip + along_leg(-par.torso.com_m, a_torso);
  out.body[0] = torso_com.x;
  out.body[1] = torso_com.y;
  out.body[2] = a_torso;
  // foot points relative to the ankle with the sole level (Section 2.1): heel, toe and the
  // triangle's centroid
  const double heel_lx = -par.foot.heel_to_instep_m, sole_ly = -par.foot.ankle_height_m;
  const double toe_lx = par.foot.length_m - par.foot.heel_to_instep_m;
  const double com_lx = (heel_lx + toe_lx + 0.0) / 3.0, com_ly = (sole_ly + sole_ly + 0.0) / 3.0;
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side;  // hip joint of this leg in q
    // absolute angles: each relative joint angle is child minus parent
    const S a_thigh = a_torso + q[j];
    const S a_shank = a_thigh + q[j + 1];
    const S a_foot = a_shank + q[j + 2];
    const Point<S> thigh_com = hip + along_leg(par.thigh.com_m, a_thigh);
    const Point<S> knee = hip + along_leg(par.thigh.length_m, a_thigh);
    const Point<S> shank_com = knee + along_leg(par.shank.com_m, a_shank);
    const Point<S> ankle = knee + along_leg(par.shank.length_m, a_shank);
    const Point<S> foot_com = ankle + rotated(a_foot, com_lx, com_ly);
    const int b = 3 + 9 * side;  // first body coordinate of this leg's thigh
    const std::array<Point<S>, 3> com = {thigh_com, shank_com, foot_com};
    const std::array<S, 3> angle = {a_thigh, a_shank, a_foot};
    for (int k = 0; k < 3; ++k) {
      out.body[b + 3 * k] = com[k].x;
      out.body[b + 3 * k + 1] = com[k].y;
      out.body[b + 3 * k + 2] = angle[k];
    }
    out.contact[2 * side] = ankle + rotated(a_foot, heel_lx, sole_ly);
    out.contact[2 * side + 1] = ankle + rotated(a_foot, toe_lx, sole_ly);
  }
  return out;
}

// The geometry evaluated on the line q + t v: values, and first and second derivatives in t.
Geometry<Jet> geometry_along(const Human2dParams& par, const Vec9& q, const Vec9& v) {
  std::array<Jet, kNumCoords> qj;
  for (int i = 0; i < kNumCoords; ++i) qj[i] = Jet{q[i], v[i], 0.0};
  return geometry(par, qj);
}

// cross product z-component of two plane vectors
inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// index of the foot body (its x coordinate in the 21-vector) carrying contact point cp
inline int foot_body_coord(int cp) { return cp < kHeelR ? 9 : 18; }

}  // namespace

Vec21 reference_body_coords(const Model2d& model, const Vec9& q) {
  std::array<double, kNumCoords> qa;
  for (int i = 0; i < kNumCoords; ++i) qa[i] = q[i];
  const Geometry<double> geo = geometry(model.params, qa);
  Vec21 x;
  for (int i = 0; i < kNumBodyCoords; ++i) x[i] = geo.body[i];
  return x;
}

ReferenceContactKinematics reference_contact_kinematics(const Model2d& model, const Vec9& q,
                                                        const Vec9& qd) {
  ReferenceContactKinematics out;
  // along qd: positions and velocities J qd
  const Geometry<Jet> along_qd = geometry_along(model.params, q, qd);
  for (int cp = 0; cp < kNumContactPoints; ++cp) {
    out.position_m[cp] = Vec2(along_qd.contact[cp].x.v, along_qd.contact[cp].y.v);
    out.velocity_mps[cp] = Vec2(along_qd.contact[cp].x.d, along_qd.contact[cp].y.d);
  }
  // along each e_j: column j of each point's Jacobian
  for (int j = 0; j < kNumCoords; ++j) {
    const Geometry<Jet> along_ej = geometry_along(model.params, q, Vec9::Unit(j));
    for (int cp = 0; cp < kNumContactPoints; ++cp)
      out.jacobian[cp].col(j) = Vec2(along_ej.contact[cp].x.d, along_ej.contact[cp].y.d);
  }
  return out;
}

ReferenceTmt reference_tmt(const Model2d& model, const Vec9& q, const Vec9& qd,
                           const Joint6& tau,
                           const std::array<PointForce, kNumContactPoints>& contact_forces) {
  const Human2dParams& par = model.params;
  ReferenceTmt r;

  // body coordinates x(q) and convective accelerations g = (d/dq (T qd)) qd along qd
  const Geometry<Jet> along_qd = geometry_along(par, q, qd);
  for (int i = 0; i < kNumBodyCoords; ++i) {
    r.body_coords[i] = along_qd.body[i].v;
    r.convective_acceleration[i] = along_qd.body[i].dd;
  }
  // T = dx/dq column by column (directions e_j)
  for (int j = 0; j < kNumCoords; ++j) {
    const Geometry<Jet> along_ej = geometry_along(par, q, Vec9::Unit(j));
    for (int i = 0; i < kNumBodyCoords; ++i) r.T(i, j) = along_ej.body[i].d;
  }

  // M = diag(m, m, I) per body, in the order torso, thigh, shank, foot (left), thigh, shank, foot
  const BodyInertia bodies = body_inertia(par);
  const auto& mass = bodies.mass_kg;
  const auto& inertia = bodies.inertia_kgm2;
  for (int b = 0; b < 7; ++b) {
    r.mass_diagonal[3 * b] = mass[b];
    r.mass_diagonal[3 * b + 1] = mass[b];
    r.mass_diagonal[3 * b + 2] = inertia[b];
  }

  // F: gravity on every body's centre of mass
  r.applied_force.setZero();
  for (int b = 0; b < 7; ++b) r.applied_force[3 * b + 1] = -mass[b] * par.gravity_mps2;
  // joint torques: +tau on the child body's angle, -tau on the parent's (hip: thigh / torso,
  // knee: shank / thigh, ankle: foot / shank)
  for (int side = 0; side < 2; ++side) {
    const int thigh = 1 + 3 * side;  // body index
    const std::array<int, 3> child = {thigh, thigh + 1, thigh + 2};
    const std::array<int, 3> parent = {0, thigh, thigh + 1};
    for (int k = 0; k < 3; ++k) {
      r.applied_force[3 * child[k] + 2] += tau[3 * side + k];
      r.applied_force[3 * parent[k] + 2] -= tau[3 * side + k];
    }
  }
  // contact point forces on the feet: the force on the foot's centre of mass and its moment
  // (P - r_com) x F about it
  for (int cp = 0; cp < kNumContactPoints; ++cp) {
    const int f = foot_body_coord(cp);
    const Vec2& force = contact_forces[cp];
    const double px = along_qd.contact[cp].x.v, py = along_qd.contact[cp].y.v;
    r.applied_force[f] += force.x();
    r.applied_force[f + 1] += force.y();
    r.applied_force[f + 2] +=
        cross(px - r.body_coords[f], py - r.body_coords[f + 1], force.x(), force.y());
  }

  // reduce: T^T M T qdd = T^T (F - M g), solved by Cholesky (M_red is symmetric positive definite)
  const Mat21x9 MT = r.mass_diagonal.asDiagonal() * r.T;
  r.reduced_mass_matrix = r.T.transpose() * MT;
  r.rhs = r.T.transpose() *
          (r.applied_force - r.mass_diagonal.cwiseProduct(r.convective_acceleration));
  r.qdd = r.reduced_mass_matrix.ldlt().solve(r.rhs);
  return r;
}

}  // namespace lrwalk::model2d
