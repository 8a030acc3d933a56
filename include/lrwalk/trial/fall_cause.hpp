// How a walker fell, 2D or 3D (docs/MODEL3D.md "Fall causes", docs/MODEL2D.md "Fall causes"): a
// monitor fed the feet's contacts, the knees and the hip height after every step of a trial,
// which keeps the few events the rules need (each foot's last touch-down and lift-off, the last
// swing-foot scuff, the flight onset) and, when the trial ends, names the cause of a fall
// (FallCause). It also counts the stance phases and those in which the foot lost every contact for
// a moment (a rebound of the penalty contact that the walker survived).
#pragma once

#include <array>

#include "lrwalk/control/roles.hpp"
#include "lrwalk/trial/accounting.hpp"
#include "lrwalk/trial/outcome.hpp"

namespace lrwalk::trial {

/// The thresholds of the rules (docs/MODEL3D.md "Fall causes"); the defaults are the 3D walker's,
/// planar() the 2D walker's.
struct FallCauseRules {
  /// An air gap shorter than this is a contact break within a stance phase; a touch-down after a
  /// longer one starts a new stance phase (the 2D heel-strike rule, GaitAccounting), s.
  double min_airborne_s = GaitAccounting::kMinAirborne_s;
  /// A flight whose last foot had been down for less than this since its touch-down is a
  /// rebound of that foot, s.
  double rebound_contact_s = 0.05;
  /// A swing foot touching down with its knee flexed beyond this is a scuff, rad (a heel strike
  /// lands on a nearly straight knee; the trip had -68 deg).
  double scuff_knee_rad = 0.6;
  /// A fall within this time after a scuff is a trip, s (about one step of the evolved gaits:
  /// 0.3 s at 0.6 m and 2.2 m/s; the swing foot of the shipped SIL winner scuffs in many steps
  /// that it survives, so a longer window would call most falls trips).
  double trip_window_s = 0.3;

  /// The 2D walker's (docs/MODEL2D.md "Fall causes", docs/REPRODUCTION.md E31): its heel strikes
  /// land on a straight knee (median 0 deg; flexed beyond 15 deg in 2-5 % of the touch-downs of
  /// the shipped winners' non-falling trials, all of them mid-swing strikes after half a swing),
  /// the touch-down before a flight fall on one flexed by 24-43 deg (medians), and the fall comes
  /// 0.25-0.3 s after it, so a scuff is a flexion beyond 0.26 rad and the window one 2D step.
  static FallCauseRules planar() {
    FallCauseRules r;
    r.scuff_knee_rad = 0.26;
    r.trip_window_s = 0.5;
    return r;
  }
};

/// What the monitor reads after one step.
struct FallStep {
  double t_s;                     ///< time at the end of the step, s
  double dt_s;                    ///< the step, s
  std::array<bool, 2> down;       ///< each foot touching after the step ([0] left)
  control::Leg stance;            ///< the stance leg the controller used in the step
  std::array<double, 2> knee_rad; ///< knee angles after the step (flexion negative)
  std::array<double, 2> ankle_x_m;///< ankle x after the step, m
  double hip_z_m;                 ///< pelvis centre height after the step, m
};

class FallCauseMonitor {
 public:
  /// hip_z_m: the pelvis height at the start. Both feet count as long in the air, so the first
  /// touch-down of each starts a stance phase.
  explicit FallCauseMonitor(double hip_z_m, const FallCauseRules& rules = {});
  void after_step(const FallStep& s);
  /// The cause of a trial that ended for `reason` after the last after_step.
  FallCause cause(EndReason reason) const;
  int stance_phases() const { return phases_; }
  int stance_breaks() const { return breaks_; }
  int swing_scuffs() const { return scuffs_; }

 private:
  FallCauseRules rules_;
  std::array<bool, 2> was_down_{false, false};
  std::array<double, 2> touch_t_s_{-1e300, -1e300};  // last touch-down of each foot
  std::array<double, 2> lift_t_s_{-1e300, -1e300};   // last lift-off of each foot
  std::array<bool, 2> broken_{false, false};  // the current stance phase had a contact break
  double hip_z_m_;
  double last_scuff_t_s_ = -1e300;
  double end_t_s_ = 0.0;
  // flight onset: the last foot to leave, how long it had been down, the hip's vertical speed
  double onset_contact_s_ = 0.0;
  double onset_hip_vz_mps_ = 0.0;
  int phases_ = 0, breaks_ = 0, scuffs_ = 0;
};

}  // namespace lrwalk::trial
