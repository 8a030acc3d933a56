// Stance and swing roles (Section 2.4): one foot in contact is the stance foot; with both in
// contact the trailing leg (ankle further back along the direction of travel) is the stance leg;
// with neither the walker is in flight, which counts as a fall.
#pragma once

#include <array>
#include <utility>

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

/// Which leg is the stance leg while both feet touch (Section 2.4: "During the double-stance
/// phase, we defined the 'trailing' leg ... as the stance leg").
/// - trailing (the default): the words as written: whenever both feet touch, the trailing one is
///   the stance leg, so a swing foot that touches the ground behind the stance foot (a scuff early
///   in the swing) takes the stance role at once.
/// - previous: "the double-stance phase" read as the gait's phase after heel strike: both feet
///   down keep the previous stance leg, which at every touchdown ahead is the trailing one (the
///   two rules agree there); a swing foot that touches down behind the stance foot stays the
///   swing foot until the stance foot leaves the ground (docs/REPRODUCTION.md, reading 15, E39).
enum class DoubleStanceRule { trailing, previous };
constexpr auto enum_names(DoubleStanceRule) {
  return std::array{std::pair{DoubleStanceRule::trailing, "trailing"},
                    std::pair{DoubleStanceRule::previous, "previous"}};
}

/// In double stance the stance role moves to the other leg only when that leg's ankle trails the
/// current stance ankle by more than this (m): with both feet side by side (the standing start,
/// ankles level to a fraction of a millimetre) the roles would otherwise flip back and forth
/// every step with numerical noise. 1 cm is far below any step length.
inline constexpr double kRoleHysteresis_m = 0.01;

/// Roles from the legs' contact flags and ankle positions along the direction of travel.
/// When both feet touch with their ankles level within the hysteresis (e.g. the standing start),
/// or under DoubleStanceRule::previous, the previous stance leg keeps its role; in flight the
/// previous roles are kept (and flight is flagged).
Roles assign_roles(bool left_contact, bool right_contact, double left_ankle_x_m,
                   double right_ankle_x_m, Leg previous_stance,
                   DoubleStanceRule rule = DoubleStanceRule::trailing,
                   double hysteresis_m = kRoleHysteresis_m);

}  // namespace lrwalk::control
