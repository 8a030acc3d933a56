#include "lrwalk/trial/fall_cause.hpp"

namespace lrwalk::trial {

FallCauseMonitor::FallCauseMonitor(double hip_z_m, const FallCauseRules& rules)
    : rules_(rules), hip_z_m_(hip_z_m) {}

void FallCauseMonitor::after_step(const FallStep& s) {
  const double hip_vz = (s.hip_z_m - hip_z_m_) / s.dt_s;
  hip_z_m_ = s.hip_z_m;
  end_t_s_ = s.t_s;
  const bool any_before = was_down_[0] || was_down_[1];
  for (int leg = 0; leg < 2; ++leg) {
    const auto f = static_cast<std::size_t>(leg);
    const auto other = static_cast<std::size_t>(1 - leg);
    if (s.down[f] && !was_down_[f]) {
      // touch-down: a short gap is a break of the current stance phase, a long one a new phase
      const double air_s = s.t_s - lift_t_s_[f];
      if (air_s < rules_.min_airborne_s) {
        if (!broken_[f]) ++breaks_;
        broken_[f] = true;
      } else {
        ++phases_;
        broken_[f] = false;
        // a swing foot landing on a flexed knee or behind the stance foot scuffed the ground
        const bool swing = s.stance != (leg == 0 ? control::Leg::left : control::Leg::right);
        if (swing && s.down[other] &&
            (s.knee_rad[f] < -rules_.scuff_knee_rad || s.ankle_x_m[f] < s.ankle_x_m[other])) {
          last_scuff_t_s_ = s.t_s;
          ++scuffs_;
        }
      }
      touch_t_s_[f] = s.t_s;
    } else if (!s.down[f] && was_down_[f]) {
      lift_t_s_[f] = s.t_s;
      // the last foot leaving: the onset of a flight phase
      if (any_before && !s.down[other]) {
        onset_contact_s_ = s.t_s - touch_t_s_[f];
        onset_hip_vz_mps_ = hip_vz;
      }
    }
    was_down_[f] = s.down[f];
  }
}

FallCause FallCauseMonitor::cause(EndReason reason) const {
  if (!is_fall(reason)) return FallCause::none;
  if (reason == EndReason::diverged) return FallCause::diverged;
  if (end_t_s_ - last_scuff_t_s_ <= rules_.trip_window_s) return FallCause::trip;
  switch (reason) {
    case EndReason::flight:
      if (onset_contact_s_ < rules_.rebound_contact_s) return FallCause::rebound;
      return onset_hip_vz_mps_ > 0.0 ? FallCause::running_flight : FallCause::flight;
    case EndReason::torso_roll: return FallCause::topple;
    case EndReason::body_contact: return FallCause::body_contact;
    case EndReason::hip_low: return FallCause::collapse;
    case EndReason::torso_angle: return FallCause::pitch_over;
    default: return FallCause::unclassified;
  }
}

}  // namespace lrwalk::trial
