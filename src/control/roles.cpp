#include "lrwalk/control/roles.hpp"

namespace lrwalk::control {

Roles assign_roles(bool left_contact, bool right_contact, double left_ankle_x_m,
                   double right_ankle_x_m, Leg previous_stance, DoubleStanceRule rule,
                   double hysteresis_m) {
  Roles r;
  r.stance = previous_stance;
  if (left_contact && right_contact) {
    r.double_stance = true;
    if (rule == DoubleStanceRule::previous) return r;
    // the trailing leg pushes off: it is the stance leg
    const double left_behind_m = right_ankle_x_m - left_ankle_x_m;
    if (previous_stance == Leg::right && left_behind_m > hysteresis_m) r.stance = Leg::left;
    if (previous_stance == Leg::left && -left_behind_m > hysteresis_m) r.stance = Leg::right;
  } else if (left_contact) {
    r.stance = Leg::left;
  } else if (right_contact) {
    r.stance = Leg::right;
  } else {
    r.flight = true;
  }
  return r;
}

}  // namespace lrwalk::control
