#include "lrwalk/model2d/model.hpp"

#include <cmath>

#include "lrwalk/core/detmath.hpp"
#include "lrwalk/core/sincos.hpp"

namespace lrwalk::model2d {

namespace {
// direction of a leg link at absolute angle a: (sin a, -cos a) (down when a = 0)
Vec2 down(double a) {
  const core::SinCos r = core::sin_cos(a);
  return {r.sin, -r.cos};
}
// a vector given in a link frame, rotated by the link's absolute angle
Vec2 rotate(double a, const Vec2& v) {
  const core::SinCos r = core::sin_cos(a);
  const double c = r.cos, s = r.sin;
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
// velocity of a point at offset r (from a joint) on a link turning at w: w x r
Vec2 cross_w(double w, const Vec2& r) { return {-w * r.y(), w * r.x()}; }
}  // namespace

Model2d make_model(const Human2dParams& p) {
  Model2d m;
  m.params = p;
  const double mt = p.thigh.mass_kg, ms = p.shank.mass_kg, mf = p.foot.mass_kg;
  m.total_mass_kg = p.torso.mass_kg + 2 * (mt + ms + mf);
  m.leg_length_m = p.thigh.length_m + p.shank.length_m + p.foot.ankle_height_m;
  m.heel_local_m = {-p.foot.heel_to_instep_m, -p.foot.ankle_height_m};
  m.toe_local_m = {p.foot.length_m - p.foot.heel_to_instep_m, -p.foot.ankle_height_m};
  m.foot_com_local_m = (m.heel_local_m + m.toe_local_m + Vec2::Zero()) / 3.0;
  m.torso_lever_kgm = p.torso.mass_kg * p.torso.com_m;
  m.thigh_lever_kgm = mt * p.thigh.com_m + (ms + mf) * p.thigh.length_m;
  m.shank_lever_kgm = ms * p.shank.com_m + mf * p.shank.length_m;
  m.torso_inertia_hip_kgm2 = p.torso.inertia_kgm2 + p.torso.mass_kg * p.torso.com_m * p.torso.com_m;
  m.thigh_inertia_hip_kgm2 = p.thigh.inertia_kgm2 + mt * p.thigh.com_m * p.thigh.com_m +
                             (ms + mf) * p.thigh.length_m * p.thigh.length_m;
  m.shank_inertia_knee_kgm2 = p.shank.inertia_kgm2 + ms * p.shank.com_m * p.shank.com_m +
                              mf * p.shank.length_m * p.shank.length_m;
  m.foot_inertia_ankle_kgm2 = p.foot.inertia_kgm2 + mf * m.foot_com_local_m.squaredNorm();
  return m;
}

Vec9 absolute_from_relative(const Vec9& q) {
  Vec9 p;
  p[0] = q[kX];
  p[1] = q[kY];
  p[2] = q[kTorso];
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;  // first joint of the leg in q, first link of the leg in p
    p[j] = q[kTorso] + q[j];     // thigh = torso + hip
    p[j + 1] = p[j] + q[j + 1];  // shank = thigh + knee
    p[j + 2] = p[j + 1] + q[j + 2];  // foot = shank + ankle
  }
  return p;
}

Vec9 relative_from_absolute(const Vec9& p) {
  Vec9 q;
  q[kX] = p[0];
  q[kY] = p[1];
  q[kTorso] = p[2];
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    q[j] = p[j] - p[2];
    q[j + 1] = p[j + 1] - p[j];
    q[j + 2] = p[j + 2] - p[j + 1];
  }
  return q;
}

Kinematics forward_kinematics(const Model2d& model, const Vec9& q, const Vec9& qd) {
  const auto& par = model.params;
  const Vec9 p = absolute_from_relative(q);
  const Vec9 pd = absolute_from_relative(qd);
  Kinematics k;
  k.hip = {p[0], p[1]};
  const Vec2 hip_v{pd[0], pd[1]};
  for (int i = 0; i < 7; ++i) {
    k.angle[i] = p[2 + i];
    k.angular_velocity[i] = pd[2 + i];
  }
  // torso: its axis points up, -down(angle)
  const Vec2 torso_r = -par.torso.com_m * down(p[2]);
  k.com[0] = k.hip + torso_r;
  k.com_velocity[0] = hip_v + cross_w(pd[2], torso_r);
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    const double at = p[j], as = p[j + 1], af = p[j + 2];
    const double wt = pd[j], ws = pd[j + 1], wf = pd[j + 2];
    const Vec2 thigh_axis = par.thigh.length_m * down(at);
    const Vec2 shank_axis = par.shank.length_m * down(as);
    k.knee[side] = k.hip + thigh_axis;
    k.ankle[side] = k.knee[side] + shank_axis;
    k.heel[side] = k.ankle[side] + rotate(af, model.heel_local_m);
    k.toe[side] = k.ankle[side] + rotate(af, model.toe_local_m);
    const Vec2 knee_v = hip_v + cross_w(wt, thigh_axis);
    const Vec2 ankle_v = knee_v + cross_w(ws, shank_axis);
    const Vec2 rt = par.thigh.com_m * down(at);
    const Vec2 rs = par.shank.com_m * down(as);
    const Vec2 rf = rotate(af, model.foot_com_local_m);
    k.com[1 + 3 * side] = k.hip + rt;
    k.com[2 + 3 * side] = k.knee[side] + rs;
    k.com[3 + 3 * side] = k.ankle[side] + rf;
    k.com_velocity[1 + 3 * side] = hip_v + cross_w(wt, rt);
    k.com_velocity[2 + 3 * side] = knee_v + cross_w(ws, rs);
    k.com_velocity[3 + 3 * side] = ankle_v + cross_w(wf, rf);
  }
  return k;
}

double standing_lean_rad(const Model2d& model) {
  // centre of mass over the middle of the sole: m_u h_u sin(lean) + 2 m_f c_fx = M x_mid
  const auto& p = model.params;
  const double ls = p.shank.length_m, lt = p.thigh.length_m;
  const double mass_height_above_ankle = p.torso.mass_kg * (ls + lt + p.torso.com_m) +
                                         2 * p.thigh.mass_kg * (ls + lt - p.thigh.com_m) +
                                         2 * p.shank.mass_kg * (ls - p.shank.com_m);
  const double x_mid = 0.5 * (model.heel_local_m.x() + model.toe_local_m.x());
  const double feet_moment = 2 * p.foot.mass_kg * model.foot_com_local_m.x();
  return core::asin((model.total_mass_kg * x_mid - feet_moment) / mass_height_above_ankle);
}

State2d standing_state(const Model2d& model, double hip_x_m, double ground_y_m) {
  State2d s;
  const double lean = standing_lean_rad(model);
  const double leg = model.params.thigh.length_m + model.params.shank.length_m;
  // the straight body leans forward (clockwise) at the ankles; feet flat
  s.q[kTorso] = -lean;
  s.q[kAnkleL] = s.q[kAnkleR] = lean;
  // heel and toe each carry a quarter of the weight: they start at their static depth
  const double depth = model.total_mass_kg * model.params.gravity_mps2 /
                       (4.0 * model.params.contact.k_N_per_m);
  s.q[kX] = hip_x_m;
  s.q[kY] = ground_y_m - depth + model.params.foot.ankle_height_m + leg * core::sin_cos(lean).cos;
  return s;
}

}  // namespace lrwalk::model2d
