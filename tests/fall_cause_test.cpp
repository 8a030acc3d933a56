// The fall-cause rules (trial/fall_cause.hpp, docs/MODEL3D.md and docs/MODEL2D.md "Fall causes"),
// each on a constructed contact sequence, and on recorded trials of the shipped 3D winner.
#include <gtest/gtest.h>

#include <string>

#include "lrwalk/walker/walker.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/fall_cause.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial3d/trial3d.hpp"

namespace lrwalk::trial3d {
namespace {

using control::Leg;
using trial::EndReason;
using trial::FallCause;
using trial::FallCauseMonitor;
using trial::FallCauseRules;

constexpr double kDt = 0.001;

// A scripted walker: steps of 1 ms with the feet's contacts, knees, ankles and hip height held
// until changed. Left foot stance unless set.
struct Script {
  FallCauseMonitor monitor;
  explicit Script(const FallCauseRules& rules = {}) : monitor(0.6, rules) {}
  double t = 0.0;
  std::array<bool, 2> down{false, false};
  Leg stance = Leg::left;
  std::array<double, 2> knee{-0.1, -0.1};
  std::array<double, 2> ankle_x{0.0, 0.0};
  double hip_z = 0.6, hip_vz = 0.0;
  // runs `seconds` of steps with the current settings
  void run(double seconds) {
    for (long long n = std::llround(seconds / kDt); n > 0; --n) {
      t += kDt;
      hip_z += hip_vz * kDt;
      monitor.after_step({t, kDt, down, stance, knee, ankle_x, hip_z});
    }
  }
};

TEST(FallCause, NormalEndsAreNoneAndDivergenceIsDivergedWhateverCameBefore) {
  Script s;
  s.down = {true, false};
  s.run(0.3);
  for (EndReason r :
       {EndReason::budget, EndReason::time_cap, EndReason::stalled, EndReason::work_budget})
    EXPECT_EQ(s.monitor.cause(r), FallCause::none);
  // a scuff just before: divergence is still named as such
  s.down = {true, true};
  s.knee = {-0.1, -1.0};
  s.run(0.01);
  EXPECT_EQ(s.monitor.cause(EndReason::diverged), FallCause::diverged);
  EXPECT_EQ(s.monitor.cause(EndReason::hip_low), FallCause::trip);
}

TEST(FallCause, AFlightRightAfterATouchDownIsARebound) {
  Script s;
  s.down = {true, false};
  s.run(0.4);  // left stance
  s.down = {false, false};
  s.run(0.1);  // both up: the swing foot still swinging
  s.down = {true, false};
  s.run(0.02);  // the left foot lands again and bounces off after 20 ms
  s.down = {false, false};
  s.run(0.006);
  EXPECT_EQ(s.monitor.cause(EndReason::flight), FallCause::rebound);
}

TEST(FallCause, APushOffWithTheHipRisingIsARunningFlightAndOtherwiseAFlight) {
  for (double vz : {0.3, -0.3}) {
    Script s;
    s.down = {true, false};
    s.run(0.4);  // a full stance
    s.hip_vz = vz;
    s.run(0.01);
    s.down = {false, false};  // the stance foot leaves with the hip moving at vz
    s.run(0.006);
    EXPECT_EQ(s.monitor.cause(EndReason::flight),
              vz > 0 ? FallCause::running_flight : FallCause::flight)
        << vz;
  }
}

TEST(FallCause, ASwingFootLandingOnAFlexedKneeOrBehindTheStanceFootIsATripForOneStep) {
  // knee flexed beyond 0.6 rad; ankle behind the stance ankle
  for (int variant = 0; variant < 2; ++variant) {
    for (double after_s : {0.25, 0.35}) {
      Script s;
      s.down = {true, false};
      s.ankle_x = {0.0, -0.2};
      s.run(0.3);
      if (variant == 0) {
        s.knee[1] = -1.2;
        s.ankle_x[1] = 0.2;  // ahead, but the knee is bent
      }
      s.down = {true, true};  // the swing foot (right) hits the ground
      s.run(0.01);
      s.down = {true, false};
      s.run(after_s - 0.01);
      const FallCause want = after_s <= 0.3 ? FallCause::trip : FallCause::topple;
      EXPECT_EQ(s.monitor.cause(EndReason::torso_roll), want) << variant << " " << after_s;
      EXPECT_EQ(s.monitor.swing_scuffs(), 1);
    }
  }
}

// the 2D walker's thresholds: a scuff is a touch-down on a knee flexed beyond 0.26 rad, a trip a
// fall within 0.5 s of it
TEST(FallCause, ThePlanarRulesCallAFlexionBeyondFifteenDegreesAScuffForHalfASecond) {
  for (double knee : {-0.2, -0.3}) {
    for (double after_s : {0.45, 0.55}) {
      Script s(FallCauseRules::planar());
      s.down = {true, false};
      s.ankle_x = {0.0, -0.2};
      s.run(0.3);
      s.knee[1] = knee;
      s.ankle_x[1] = 0.2;
      s.down = {true, true};  // the swing foot (right) lands ahead of the stance foot
      s.run(0.01);
      s.down = {true, false};
      s.run(after_s - 0.01);
      const bool scuff = knee < -0.26;
      EXPECT_EQ(s.monitor.swing_scuffs(), scuff ? 1 : 0) << knee;
      EXPECT_EQ(s.monitor.cause(EndReason::hip_low),
                scuff && after_s <= 0.5 ? FallCause::trip : FallCause::collapse)
          << knee << " " << after_s;
    }
  }
}

TEST(FallCause, AHeelStrikeOnAStraightKneeAheadOfTheStanceFootIsNoScuff) {
  Script s;
  s.down = {true, false};
  s.ankle_x = {0.0, 0.3};
  s.knee = {-0.1, -0.3};
  s.run(0.4);
  s.down = {true, true};  // heel strike of the right foot ahead
  s.run(0.1);
  EXPECT_EQ(s.monitor.swing_scuffs(), 0);
  EXPECT_EQ(s.monitor.cause(EndReason::torso_roll), FallCause::topple);
  EXPECT_EQ(s.monitor.cause(EndReason::body_contact), FallCause::body_contact);
  EXPECT_EQ(s.monitor.cause(EndReason::hip_low), FallCause::collapse);
  EXPECT_EQ(s.monitor.cause(EndReason::torso_angle), FallCause::pitch_over);
}

TEST(FallCause, ContactBreaksAreCountedOncePerStancePhase) {
  Script s;
  s.down = {true, false};
  s.run(0.2);  // phase 1 (left)
  for (int k = 0; k < 2; ++k) {  // two short breaks in it: one broken phase
    s.down = {false, false};
    s.run(0.003);
    s.down = {true, false};
    s.run(0.1);
  }
  EXPECT_EQ(s.monitor.stance_phases(), 1);
  EXPECT_EQ(s.monitor.stance_breaks(), 1);
  s.down = {true, true};
  s.run(0.05);  // phase 2 (right)
  s.down = {false, true};
  s.run(0.3);  // the left foot swings: more than 50 ms in the air
  s.down = {true, true};
  s.run(0.05);  // phase 3 (left), unbroken
  EXPECT_EQ(s.monitor.stance_phases(), 3);
  EXPECT_EQ(s.monitor.stance_breaks(), 1);
  s.down = {true, false};
  s.run(0.1);
  s.down = {false, false};
  s.run(0.049);  // a 49 ms gap is still a break
  s.down = {true, false};
  s.run(0.01);
  EXPECT_EQ(s.monitor.stance_phases(), 3);
  EXPECT_EQ(s.monitor.stance_breaks(), 2);
}

// A recorded trial's cause against its end reason: a cause exactly when it fell, a flight cause
// exactly for a flight unless a scuff came first; breaks and scuffs within the stance phases.
void expect_cause_agrees_with_end_reason(const trial::TrialOutcome& o) {
  EXPECT_EQ(o.fell, o.fall_cause != FallCause::none);
  EXPECT_NE(o.fall_cause, FallCause::unclassified);
  if (o.fall_cause != FallCause::trip && o.fell) {
    const bool flight_cause = o.fall_cause == FallCause::rebound ||
                              o.fall_cause == FallCause::running_flight ||
                              o.fall_cause == FallCause::flight;
    EXPECT_EQ(o.reason == EndReason::flight, flight_cause);
  }
  EXPECT_LE(o.stance_breaks, o.stance_phases);
  EXPECT_LE(o.swing_scuffs, o.stance_phases);
}

// Recorded: the shipped SIL winner on a few slightly rough terrains. Every fall gets a cause
// that agrees with its end reason, every other trial none; breaks never exceed phases, and the
// phases are the heel strikes plus the start stance (GaitAccounting starts with both feet down).
TEST(FallCause, TheShippedWinnersFallsGetCausesThatAgreeWithTheirEndReasons) {
  const std::string src = LRWALK_SOURCE_DIR;
  const control::Genotype g = walker::load_genotype(src + "/docs/results/paper3d/medium_best_sil.yaml");
  Trial3dConfig cfg = load_trial3d_config(src + "/configs/trial/paper3d.yaml");
  cfg.time_cap_s = 6.0;
  const auto runner = make_trial3d_runner(cfg);
  std::vector<parallel::EvalTask> tasks;
  for (std::uint64_t i = 0; i < 8; ++i) tasks.push_back({&g, {3, i, 0, 0}, 1000.0, 0, 1.0});
  std::vector<trial::TrialOutcome> out(tasks.size());
  parallel::make_openmp_evaluator(runner, 2)->evaluate(tasks, out);
  int phases = 0;
  for (const auto& o : out) {
    SCOPED_TRACE(enum_name(o.reason));
    expect_cause_agrees_with_end_reason(o);
    EXPECT_GE(o.stance_phases, o.heel_strikes);
    EXPECT_LE(o.stance_phases, o.heel_strikes + 2);
    phases += o.stance_phases;
  }
  EXPECT_GT(phases, 8 * 4);  // it walks
}

// Recorded: the shipped 2D LPD winner on fresh terrains (docs/REPRODUCTION.md E31). Every fall
// gets a cause that agrees with its end reason, the start stance and the heel strikes are the
// stance phases, and the trips are the flight falls' main cause, as E31 found: a swing foot
// striking mid-swing, then the vault of the stance knee straightening under the body.
TEST(FallCause, TheShipped2dWinnersFlightFallsAreMostlyTrips) {
  const std::string src = LRWALK_SOURCE_DIR;
  const control::Genotype g =
      walker::load_genotype(src + "/configs/genotypes/paper2d/lpd_seed2.yaml");
  const trial::TrialConfig cfg;
  const auto runner = trial::make_trial2d_runner(cfg);
  std::vector<parallel::EvalTask> tasks;
  for (std::uint64_t i = 0; i < 60; ++i) tasks.push_back({&g, {31, i, 0, 0}, 3000.0, 0, 1.0});
  std::vector<trial::TrialOutcome> out(tasks.size());
  parallel::make_openmp_evaluator(runner, 2)->evaluate(tasks, out);
  int flights = 0, flight_trips = 0, falls = 0;
  for (const auto& o : out) {
    SCOPED_TRACE(enum_name(o.reason));
    expect_cause_agrees_with_end_reason(o);
    if (o.fall_cause != FallCause::trip && o.reason == EndReason::hip_low) {
      EXPECT_EQ(o.fall_cause, FallCause::collapse);
    }
    EXPECT_EQ(o.stance_phases, o.heel_strikes + 2);  // both feet down at the start
    falls += o.fell ? 1 : 0;
    if (o.reason == EndReason::flight) {
      ++flights;
      flight_trips += o.fall_cause == FallCause::trip ? 1 : 0;
    }
  }
  EXPECT_GE(falls, 10);
  EXPECT_GE(flights, 8);
  EXPECT_GT(2 * flight_trips, flights);
}

}  // namespace
}  // namespace lrwalk::trial3d
