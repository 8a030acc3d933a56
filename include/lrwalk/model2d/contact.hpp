// Ground contact of a heel or toe point (paper Section 2.3).
//
// On penetration a spring k and damper c push the point out along the local terrain normal (never
// pull); a tangential spring kt and damper ct anchored where the point touched down hold it, capped
// at mu_s * Fn; beyond the cap the point slides with the kinetic force mu_k * Fn and the anchor is
// dragged along so that the spring alone would give that force. docs/MODEL2D.md, "Contact".
#pragma once

#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/profile.hpp"

namespace lrwalk::model2d {

/// The force on one contact point and what it is doing.
struct ContactPointResult {
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();
  Vec2 force_N = Vec2::Zero();  ///< ground force on the walker, world frame
  double normal_force_N = 0.0;
  double tangential_force_N = 0.0;  ///< along the terrain tangent (positive forward)
  Vec2 normal = Vec2(0, 1);         ///< terrain normal (up) under the point
  Vec2 tangent = Vec2(1, 0);        ///< terrain tangent (forward) under the point
  bool touching = false;            ///< penetrating the ground
  bool sliding = false;             ///< kinetic friction acting
  bool normal_damping = false;      ///< the normal damper is part of the force (implicit solve)
  bool tangential_damping = false;  ///< the tangential damper is part of the force
};

/// Force on a point at position/velocity. With commit, the point's persistent state is updated
/// (touch-down anchor, lift-off, anchor dragged while sliding); without, it is only read (used for
/// the inner stages of multi-stage integrators).
ContactPointResult contact_force(const ContactParams& params, const terrain::Profile& ground,
                                 const Vec2& position_m, const Vec2& velocity_mps,
                                 ContactPointState& state, bool commit);

}  // namespace lrwalk::model2d
