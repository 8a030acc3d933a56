// Ground contact of a heel or toe point (paper Section 2.3) as one template over the lane type
// (core/lanes.hpp): the scalar contact_force (contact.cpp), the scalar dynamics and the batched
// step (batch.cpp) all use it. The law is documented in contact.hpp and docs/MODEL2D.md.
// A Highway per-target header (core/hwy_lanes-inl.hpp).
#if defined(LRWALK_MODEL2D_CONTACT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_MODEL2D_CONTACT_INL_H_
#undef LRWALK_MODEL2D_CONTACT_INL_H_
#else
#define LRWALK_MODEL2D_CONTACT_INL_H_
#endif

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lrwalk/core/hwy_lanes-inl.hpp"
#include "lrwalk/model2d/contact.hpp"
#include "lrwalk/terrain/profile.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::model2d::HWY_NAMESPACE {

using namespace lrwalk::core::HWY_NAMESPACE;  // NOLINT: the lane vocabulary

template <class T>
using MaskOf = decltype(T() < T());

/// The persistent state of one contact point in every lane (ContactPointState for double).
template <class T>
struct ContactStateOf {
  MaskOf<T> in_contact;
  T anchor_x_m;
};

/// ContactPointResult in every lane, as plain fields.
template <class T>
struct ContactOf {
  T px, py, vx, vy;  ///< position, velocity
  T fx, fy;          ///< ground force on the walker, world frame
  T normal_force_N, tangential_force_N;
  T nx, ny, tx, ty;  ///< terrain normal (up) and tangent (forward)
  MaskOf<T> touching, sliding, normal_damping, tangential_damping;
};

/// r: a point at (px, py) moving at (vx, vy) off the ground (field by field: an assignment of
/// a whole ContactOf<Lanes> is a 512-byte memory copy on avx2)
template <class T>
void set_no_contact(ContactOf<T>& r, T px, T py, T vx, T vy) {
  const MaskOf<T> no = T(0.0) != T(0.0);
  r.px = px;
  r.py = py;
  r.vx = vx;
  r.vy = vy;
  r.fx = r.fy = r.normal_force_N = r.tangential_force_N = T(0.0);
  r.nx = T(0.0);
  r.ny = r.tx = T(1.0);
  r.ty = T(0.0);
  r.touching = r.sliding = r.normal_damping = r.tangential_damping = no;
}
template <class T>
ContactOf<T> no_contact(T px, T py, T vx, T vy) {
  ContactOf<T> r;
  set_no_contact(r, px, py, vx, vy);
  return r;
}

inline void assign(ContactPointResult& out, const ContactOf<double>& c) {
  out.position_m.x() = c.px;
  out.position_m.y() = c.py;
  out.velocity_mps.x() = c.vx;
  out.velocity_mps.y() = c.vy;
  out.force_N.x() = c.fx;
  out.force_N.y() = c.fy;
  out.normal_force_N = c.normal_force_N;
  out.tangential_force_N = c.tangential_force_N;
  out.normal.x() = c.nx;
  out.normal.y() = c.ny;
  out.tangent.x() = c.tx;
  out.tangent.y() = c.ty;
  out.touching = c.touching;
  out.sliding = c.sliding;
  out.normal_damping = c.normal_damping;
  out.tangential_damping = c.tangential_damping;
}
template <class T>
void assign(ContactOf<T>& out, const ContactOf<T>& c) {
  out = c;
}

/// Height and slope of the ground under x in every lane.
template <class T>
struct GroundOf {
  T height_m, slope;
};

// the ground of one walker: a profile
inline GroundOf<double> ground_at(const terrain::Profile& g, double x, bool /*needed*/) {
  const terrain::GroundPoint p = g.at(x);
  return {p.height_m, p.slope};
}
inline double ground_height(const terrain::Profile& g, double x, bool /*needed*/) {
  return g.height(x);
}
inline double ground_max_height(const terrain::Profile& g) { return g.max_height_m(); }

/// The grounds of kLanes walkers, one profile per lane, as the registers of Profile::at's
/// arithmetic: lane i's x0, 1 / dx, last index and end heights, and the byte offset of its
/// heights from a common base (gathered from, so that every lane looks up its own profile at
/// once).
struct LaneGrounds {
  Lanes x0_m, inv_dx, last_u, front_m, back_m;
  Lanes max_height_m;  ///< per lane
  const double* base;
  hn::Vec<LaneIntTag> offset;  ///< bytes from base to lane i's heights
};
// two zero heights: the base of the gathers, and the heights of a profile with fewer than two
inline constexpr double kNoHeights[2] = {0.0, 0.0};
/// The LaneGrounds of kLanes profiles (grounds[i] is lane i's, never null).
inline LaneGrounds lane_grounds(const terrain::Profile* const* grounds) {
  alignas(64) double x0[kLanes], inv_dx[kLanes], last_u[kLanes], front[kLanes], back[kLanes],
      max_height[kLanes];
  alignas(64) std::int64_t offset[kLanes];
  const auto base = reinterpret_cast<std::uintptr_t>(kNoHeights);
  for (std::size_t i = 0; i < kLanes; ++i) {
    const terrain::Profile& g = *grounds[i];
    const std::vector<double>& h = g.heights_m();
    // the members of Profile (profile.cpp), recomputed as its constructor computes them
    x0[i] = g.x0_m();
    inv_dx[i] = 1.0 / g.dx_m();
    last_u[i] = h.size() < 2 ? 0.0 : static_cast<double>(h.size() - 1);  // < 2: never inside
    front[i] = h.empty() ? 0.0 : h.front();
    back[i] = h.empty() ? 0.0 : h.back();
    max_height[i] = g.max_height_m();
    offset[i] = h.size() < 2 ? 0
                             : static_cast<std::int64_t>(reinterpret_cast<std::uintptr_t>(h.data()) - base);
  }
  return {load(x0),     load(inv_dx), load(last_u), load(front), load(back), load(max_height),
          kNoHeights, hn::Load(LaneIntTag(), offset)};
}
// Profile::at in every lane, by the same operations (the segments gathered where needed;
// elsewhere the values are meaningless and unused)
inline GroundOf<Lanes> ground_at(const LaneGrounds& g, Lanes x, LaneMask needed) {
  const Lanes u = (x - g.x0_m) * g.inv_dx;
  const LaneMask after_start = u >= 0.0;  // false for NaN
  const LaneMask inside = after_start && u < g.last_u;
  const Lanes outside = select(after_start, g.back_m, g.front_m);
  const LaneMask take = inside && needed;
  if (!any_lane(take)) return {outside, Lanes(0.0)};
  // 0 <= u < size - 1 where taken: the segment index k, truncated as by static_cast
  const auto k = hn::ConvertTo(LaneIntTag(), select(take, u, Lanes(0.0)).v);
  const Lanes f = u - Lanes(hn::ConvertTo(LaneTag(), k));
  const auto at = hn::Add(g.offset, hn::ShiftLeft<3>(k));
  const Lanes h0 = gather_bytes(g.base, at);
  const Lanes h1 = gather_bytes(g.base + 1, at);
  const Lanes rise = h1 - h0;
  return {select(inside, h0 + f * rise, outside), select(take, rise * g.inv_dx, Lanes(0.0))};
}
inline Lanes ground_height(const LaneGrounds& g, Lanes x, LaneMask needed) {
  return ground_at(g, x, needed).height_m;
}
inline Lanes ground_max_height(const LaneGrounds& g) { return g.max_height_m; }

/// Force on a point at (px, py) moving at (vx, vy), in the lanes where `active` holds (elsewhere:
/// no contact, and with commit the point is marked off the ground), into r. With commit the
/// point's persistent state is updated (touch-down anchor, lift-off, anchor dragged while
/// sliding). (Into r, not returned: the batched dynamics compute it in their output's own slot;
/// the copy of a returned ContactOf<Lanes> into it was a 512-byte `rep movsq` on avx2.)
template <class T, class Ground>
void contact_force_into_t(const ContactParams& par, const Ground& ground, MaskOf<T> active, T px,
                          T py, T vx, T vy, ContactStateOf<T>& state, bool commit,
                          ContactOf<T>& r) {
  set_no_contact(r, px, py, vx, vy);
  const MaskOf<T> never = r.touching;
  MaskOf<T> touching = never;
  if (any_lane(active)) {
    const GroundOf<T> g = ground_at(ground, px, active);
    // local frame of the ground segment under the point (level ground needs no square root:
    // 1 / sqrt(1 + 0) is 1.0 exactly)
    T inv_len = 1.0;
    if (any_lane(g.slope != 0.0)) inv_len = 1.0 / sqrt(1.0 + g.slope * g.slope);
    const T nx = -g.slope * inv_len, ny = inv_len;  // normal (up)
    const T tx = inv_len, ty = g.slope * inv_len;   // tangent (forward)
    r.nx = select(active, nx, r.nx);
    r.ny = select(active, ny, r.ny);
    r.tx = select(active, tx, r.tx);
    r.ty = select(active, ty, r.ty);
    // penetration depth perpendicular to the segment
    const T depth = (g.height_m - py) * inv_len;
    touching = active && depth > 0.0;
    if (any_lane(touching)) {
      // the point's foot on the ground surface (its projection along the normal)
      const T surface_x = px + depth * nx;
      // a point touching down anchors its tangential spring where it touched
      const T anchor_x = select(state.in_contact, state.anchor_x_m, surface_x);
      // normal: spring and damper; push_only clamps at 0, push_pull lets the damper pull while
      // the point penetrates
      const T vn = vx * nx + vy * ny;
      T fn = par.k_N_per_m * depth - par.c_Ns_per_m * vn;
      const bool pulls = par.damper == ContactDamper::push_pull;
      const MaskOf<T> normal_damping =
          par.c_Ns_per_m > 0.0 ? (pulls ? touching : fn > 0.0) : never;
      const T fn_push = select(fn < 0.0, T(0.0), fn);
      if (!pulls) fn = fn_push;
      // tangential: spring-damper to the anchor, Coulomb-capped by the pushing part of Fn
      const T anchor_y = ground_height(ground, anchor_x, touching);
      const T stretch = (px - anchor_x) * tx + (py - anchor_y) * ty;
      const T vt = vx * tx + vy * ty;
      const T ft_trial = -par.kt_N_per_m * stretch - par.ct_Ns_per_m * vt;
      const MaskOf<T> stick = abs(ft_trial) <= par.mu_static * fn_push;
      const T ft = select(stick, ft_trial, copysign(par.mu_kinetic * fn_push, ft_trial));
      r.touching = touching;
      r.sliding = touching && !stick;
      r.normal_damping = touching && normal_damping;
      r.tangential_damping = par.ct_Ns_per_m > 0.0 ? touching && stick : never;
      r.normal_force_N = select(touching, fn, T(0.0));
      r.tangential_force_N = select(touching, ft, T(0.0));
      r.fx = select(touching, fn * nx + ft * tx, T(0.0));
      r.fy = select(touching, fn * ny + ft * ty, T(0.0));
      if (commit) {
        // sliding: drag the anchor so that the spring alone gives the kinetic force
        const T dragged = surface_x + ft / par.kt_N_per_m * tx;
        state.anchor_x_m = select(touching, select(stick, anchor_x, dragged), state.anchor_x_m);
      }
    }
  }
  if (commit) state.in_contact = touching;
}
/// contact_force_into_t's r, returned.
template <class T, class Ground>
ContactOf<T> contact_force_t(const ContactParams& par, const Ground& ground, MaskOf<T> active,
                             T px, T py, T vx, T vy, ContactStateOf<T>& state, bool commit) {
  ContactOf<T> r;
  contact_force_into_t(par, ground, active, px, py, vx, vy, state, commit, r);
  return r;
}

}  // namespace lrwalk::model2d::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
