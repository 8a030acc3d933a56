#include "lrwalk/model2d/contact.hpp"

#include <algorithm>
#include <cmath>

namespace lrwalk::model2d {

// The arithmetic is written on plain doubles and the result's vectors are filled by component:
// GCC builds an Eigen 2-vector from two scalars by storing the halves and reloading them as one
// packet, a stalled store-to-load forward on every construction (see dynamics.cpp).
ContactPointResult contact_force(const ContactParams& par, const terrain::Profile& ground,
                                 const Vec2& pos, const Vec2& vel, ContactPointState& state,
                                 bool commit) {
  const double px = pos.x(), py = pos.y(), vx = vel.x(), vy = vel.y();
  ContactPointResult r;
  r.position_m.x() = px;
  r.position_m.y() = py;
  r.velocity_mps.x() = vx;
  r.velocity_mps.y() = vy;
  const terrain::GroundPoint g = ground.at(px);
  // local frame of the ground segment under the point (level ground, the common case, needs no
  // square root: the same 1.0 either way)
  const double inv_len = g.slope == 0.0 ? 1.0 : 1.0 / std::sqrt(1.0 + g.slope * g.slope);
  const double nx = -g.slope * inv_len, ny = inv_len;  // normal (up)
  const double tx = inv_len, ty = g.slope * inv_len;   // tangent (forward)
  r.normal.x() = nx;
  r.normal.y() = ny;
  r.tangent.x() = tx;
  r.tangent.y() = ty;
  // penetration depth perpendicular to the segment
  const double depth = (g.height_m - py) * inv_len;
  if (!(depth > 0.0)) {
    if (commit) state.in_contact = false;
    return r;
  }
  r.touching = true;
  // the point's foot on the ground surface (its projection along the normal)
  const double surface_x = px + depth * nx;
  // a point touching down anchors its tangential spring where it touched
  const double anchor_x = state.in_contact ? state.anchor_x_m : surface_x;
  if (commit && !state.in_contact) {
    state.in_contact = true;
    state.anchor_x_m = anchor_x;
  }
  // normal: spring and damper, pushing only
  const double vn = vx * nx + vy * ny;
  double fn = par.k_N_per_m * depth - par.c_Ns_per_m * vn;
  r.normal_damping = fn > 0.0 && par.c_Ns_per_m > 0.0;
  fn = std::max(fn, 0.0);
  // tangential: spring-damper to the anchor, Coulomb-capped
  const double anchor_y = ground.height(anchor_x);
  const double stretch = (px - anchor_x) * tx + (py - anchor_y) * ty;
  const double vt = vx * tx + vy * ty;
  const double ft_trial = -par.kt_N_per_m * stretch - par.ct_Ns_per_m * vt;
  double ft;
  if (std::abs(ft_trial) <= par.mu_static * fn) {
    ft = ft_trial;
    r.tangential_damping = par.ct_Ns_per_m > 0.0;
  } else {
    ft = std::copysign(par.mu_kinetic * fn, ft_trial);
    r.sliding = true;
    // drag the anchor so that the spring alone gives the kinetic force
    if (commit) state.anchor_x_m = surface_x + ft / par.kt_N_per_m * tx;
  }
  r.normal_force_N = fn;
  r.tangential_force_N = ft;
  r.force_N.x() = fn * nx + ft * tx;
  r.force_N.y() = fn * ny + ft * ty;
  return r;
}

}  // namespace lrwalk::model2d
