// contact_force: the double instantiation of the contact template in contact-inl.hpp.
#include "lrwalk/model2d/contact.hpp"

#include <hwy/highway.h>

#include "src/model2d/contact-inl.hpp"

namespace lrwalk::model2d {

ContactPointResult contact_force(const ContactParams& par, const terrain::Profile& ground,
                                 const Vec2& pos, const Vec2& vel, ContactPointState& state,
                                 bool commit) {
  HWY_NAMESPACE::ContactStateOf<double> s{state.in_contact, state.anchor_x_m};
  const HWY_NAMESPACE::ContactOf<double> c = HWY_NAMESPACE::contact_force_t<double>(
      par, ground, true, pos.x(), pos.y(), vel.x(), vel.y(), s, commit);
  state.in_contact = s.in_contact;
  state.anchor_x_m = s.anchor_x_m;
  ContactPointResult r;
  HWY_NAMESPACE::assign(r, c);
  return r;
}

}  // namespace lrwalk::model2d
