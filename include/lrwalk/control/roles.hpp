// Stance and swing roles (Section 2.4): one foot in contact is the stance foot; with both in
// contact the trailing leg (ankle further back along the direction of travel) is the stance leg;
// with neither the walker is in flight, which counts as a fall.
#pragma once

namespace lrwalk::control {

/// Index of a leg: 0 left, 1 right.
enum class Leg : int { left = 0, right = 1 };
inline Leg other(Leg l) { return l == Leg::left ? Leg::right : Leg::left; }

struct Roles {
  Leg stance = Leg::left;
  bool double_stance = false;
  bool flight = false;
  Leg swing() const { return other(stance); }
};

/// Roles from the legs' contact flags and ankle positions along the direction of travel.
/// When both feet touch with their ankles level (e.g. the standing start) the previous stance leg
/// keeps its role; in flight the previous roles are kept (and flight is flagged).
Roles assign_roles(bool left_contact, bool right_contact, double left_ankle_x_m,
                   double right_ankle_x_m, Leg previous_stance);

}  // namespace lrwalk::control
