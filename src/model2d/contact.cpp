#include "lrwalk/model2d/contact.hpp"

#include <algorithm>
#include <cmath>

namespace lrwalk::model2d {

ContactPointResult contact_force(const ContactParams& par, const terrain::Profile& ground,
                                 const Vec2& pos, const Vec2& vel, ContactPointState& state,
                                 bool commit) {
  ContactPointResult r;
  r.position_m = pos;
  r.velocity_mps = vel;
  const terrain::GroundPoint g = ground.at(pos.x());
  // local frame of the ground segment under the point
  // (level ground, the common case, needs no square root: the same 1.0 either way)
  const double inv_len = g.slope == 0.0 ? 1.0 : 1.0 / std::sqrt(1.0 + g.slope * g.slope);
  r.normal = Vec2(-g.slope, 1.0) * inv_len;
  r.tangent = Vec2(1.0, g.slope) * inv_len;
  // penetration depth perpendicular to the segment
  const double depth = (g.height_m - pos.y()) * inv_len;
  if (!(depth > 0.0)) {
    if (commit) state.in_contact = false;
    return r;
  }
  r.touching = true;
  // the point's foot on the ground surface (its projection along the normal)
  const double surface_x = pos.x() + depth * r.normal.x();
  // a point touching down anchors its tangential spring where it touched
  const double anchor_x = state.in_contact ? state.anchor_x_m : surface_x;
  if (commit && !state.in_contact) {
    state.in_contact = true;
    state.anchor_x_m = anchor_x;
  }
  // normal: spring and damper, pushing only
  const double vn = vel.dot(r.normal);
  double fn = par.k_N_per_m * depth - par.c_Ns_per_m * vn;
  r.normal_damping = fn > 0.0 && par.c_Ns_per_m > 0.0;
  fn = std::max(fn, 0.0);
  // tangential: spring-damper to the anchor, Coulomb-capped
  const Vec2 anchor(anchor_x, ground.height(anchor_x));
  const double stretch = (pos - anchor).dot(r.tangent);
  const double vt = vel.dot(r.tangent);
  const double ft_trial = -par.kt_N_per_m * stretch - par.ct_Ns_per_m * vt;
  double ft;
  if (std::abs(ft_trial) <= par.mu_static * fn) {
    ft = ft_trial;
    r.tangential_damping = par.ct_Ns_per_m > 0.0;
  } else {
    ft = std::copysign(par.mu_kinetic * fn, ft_trial);
    r.sliding = true;
    // drag the anchor so that the spring alone gives the kinetic force
    if (commit) state.anchor_x_m = surface_x + ft / par.kt_N_per_m * r.tangent.x();
  }
  r.normal_force_N = fn;
  r.tangential_force_N = ft;
  r.force_N = fn * r.normal + ft * r.tangent;
  return r;
}

}  // namespace lrwalk::model2d
