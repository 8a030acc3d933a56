// Trials: roles, the torque-cost and work integrals, gait metrics, every fall rule and end
// reason, the controller against explicit PD laws and Eq. 6, determinism across thread counts,
// and `lrwalk eval` end to end.
#include "lrwalk/trial/trial.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/walker/walker.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk_binary.hpp"

namespace lrwalk::trial {
namespace {

using namespace model2d;
using control::Genotype;
using control::Leg;
namespace fs = std::filesystem;

const control::ChannelLayout& L() { return sensor_layout(); }

// set points of each network's local angle in the standing pose (phi_b, phi_il, knees, ankles)
std::vector<double> standing_set_points(const Model2d& model) {
  const double lean = standing_lean_rad(model);
  return {-lean, 0.0, 0.0, 0.0, lean, lean};
}

// An LPD genotype equivalent to PD controllers holding the standing pose (no gait initiation).
// Stiff gains hold it indefinitely; the paper's initial-population gains (Section 2.7.3) let the
// walker topple forward after about a metre.
Genotype pd_genotype(const std::vector<double>& kp, const std::vector<double>& kd) {
  const Model2d model = make_model(Human2dParams{});
  Genotype g = Genotype::zeros(L(), control::ConnectionMask::lpd(L()), control::OutputMode::torque,
                               false);
  g.w_walk = control::pd_equivalent_weights(L(), g.normalisation, kp, kd,
                                            standing_set_points(model), g.output_scale);
  return g;
}
Genotype standing_genotype() {
  return pd_genotype({1000, 1000, 1000, 1000, 2000, 2000}, {100, 100, 100, 100, 60, 60});
}
Genotype paper_pd_genotype() {
  return pd_genotype({300, 100, 300, 10, 300, 20}, {15, 0, 15, 0, 0, 1});
}

TrialConfig flat_config() {
  TrialConfig c;
  c.terrain.preset = "flat";
  return c;
}

TrialOutcome run(const Genotype& g, const TrialConfig& c, const terrain::Profile& ground,
                 KinematicsSink* sink = nullptr) {
  return run_trial(make_model(c.model), control::LinearReactiveController(g), ground, c, sink);
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
void expect_same_outcome(const TrialOutcome& a, const TrialOutcome& b, int i) {
  EXPECT_EQ(a.reason, b.reason) << i;
  EXPECT_EQ(a.fell, b.fell) << i;
  EXPECT_EQ(a.heel_strikes, b.heel_strikes) << i;
  for (auto [x, y] : {std::pair{a.fitness_m, b.fitness_m}, {a.cmt, b.cmt},
                      {a.mean_speed_mps, b.mean_speed_mps}, {a.step_length_m, b.step_length_m},
                      {a.double_stance_pct, b.double_stance_pct},
                      {a.torque_cost_Nms, b.torque_cost_Nms}, {a.sim_time_s, b.sim_time_s},
                      {a.distance_m, b.distance_m}, {a.positive_work_J, b.positive_work_J}})
    EXPECT_TRUE(same_bits(x, y)) << "trial " << i << ": " << x << " vs " << y;
}

// Collects every sample.
struct Recorder : KinematicsSink {
  struct Row {
    double t;
    Vec9 q, qd;
    std::array<bool, 4> touching;
    control::Roles roles;
    Joint6 tau;
    double cost;
  };
  std::vector<Row> rows;
  void record(const KinematicsSample& s) override {
    rows.push_back({s.t_s, s.q, s.qd, s.touching, s.roles, s.torque_Nm, s.torque_cost_Nms});
  }
};

// ---- roles (Section 2.4) ------------------------------------------------------------------------

TEST(Roles, SingleStanceIsTheFootOnTheGround) {
  for (Leg prev : {Leg::left, Leg::right}) {
    const auto l = control::assign_roles(true, false, 0.3, 0.0, prev);
    EXPECT_EQ(l.stance, Leg::left);
    EXPECT_FALSE(l.double_stance);
    EXPECT_FALSE(l.flight);
    const auto r = control::assign_roles(false, true, 0.3, 0.0, prev);
    EXPECT_EQ(r.stance, Leg::right);
    EXPECT_EQ(r.swing(), Leg::left);
  }
}

TEST(Roles, DoubleStanceGivesStanceToTheTrailingLeg) {
  // right ankle behind (smaller x): right pushes off, whatever the previous stance
  for (Leg prev : {Leg::left, Leg::right}) {
    const auto r = control::assign_roles(true, true, 0.5, 0.1, prev);
    EXPECT_TRUE(r.double_stance);
    EXPECT_EQ(r.stance, Leg::right);
    EXPECT_EQ(control::assign_roles(true, true, 0.1, 0.5, prev).stance, Leg::left);
    // level ankles (the standing start): the previous stance leg keeps its role
    EXPECT_EQ(control::assign_roles(true, true, 0.2, 0.2, prev).stance, prev);
  }
  EXPECT_TRUE(control::assign_roles(false, false, 0, 0, Leg::right).flight);
}

TEST(Roles, SwapWhenTheTrailingFootLifts) {
  // left leads, right has just struck ahead of it: right ankle is ahead, left trails -> stance
  // left; then the trailing left foot lifts: the right leg becomes stance, the left swings
  control::Roles r = control::assign_roles(true, false, 0.0, 0.6, Leg::left);
  EXPECT_EQ(r.stance, Leg::left);
  r = control::assign_roles(true, true, 0.0, 0.6, r.stance);
  EXPECT_EQ(r.stance, Leg::left);
  EXPECT_TRUE(r.double_stance);
  r = control::assign_roles(false, true, 0.05, 0.6, r.stance);
  EXPECT_EQ(r.stance, Leg::right);
  EXPECT_EQ(r.swing(), Leg::left);
  EXPECT_FALSE(r.double_stance);
}

TEST(Roles, UnderThePreviousRuleAFootDownBehindStaysTheSwingFoot) {
  using control::DoubleStanceRule;
  for (Leg prev : {Leg::left, Leg::right}) {
    // the swing foot scuffs the ground 0.3 m behind the stance foot: the words as written give it
    // the stance role, the gait-phase reading leaves both roles as they were
    const double stance_x = 0.5, swing_x = 0.2;
    const double left_x = prev == Leg::left ? stance_x : swing_x;
    const double right_x = prev == Leg::left ? swing_x : stance_x;
    const auto as_written = control::assign_roles(true, true, left_x, right_x, prev);
    EXPECT_EQ(as_written.stance, control::other(prev));
    const auto kept =
        control::assign_roles(true, true, left_x, right_x, prev, DoubleStanceRule::previous);
    EXPECT_EQ(kept.stance, prev);
    EXPECT_TRUE(kept.double_stance);
    // a touchdown ahead: both rules keep the trailing (previous) stance leg
    EXPECT_EQ(control::assign_roles(true, true, right_x, left_x, prev, DoubleStanceRule::previous)
                  .stance,
              control::assign_roles(true, true, right_x, left_x, prev).stance);
    // and once the stance foot lifts, the foot still down is the stance foot under either rule
    const bool left_down = prev != Leg::left;
    const auto lifted = control::assign_roles(left_down, !left_down, left_x, right_x, prev,
                                              DoubleStanceRule::previous);
    EXPECT_EQ(lifted.stance, control::other(prev));
    EXPECT_FALSE(lifted.double_stance);
  }
}

TEST(Roles, TheTrialUsesTheContactsOfThePreviousStep) {
  // the paper-gain walker topples forward: feet lift and land, roles change
  Recorder rec;
  const TrialConfig c = flat_config();
  const Model2d model = make_model(c.model);
  (void)run(paper_pd_genotype(), c, terrain::Profile::flat(0.0), &rec);
  ASSERT_GT(rec.rows.size(), 100u);
  Leg stance = Leg::left;
  for (std::size_t k = 1; k < rec.rows.size(); ++k) {
    std::array<ContactPointResult, kNumContactPoints> prev{};
    for (int i = 0; i < kNumContactPoints; ++i) prev[i].touching = rec.rows[k - 1].touching[i];
    const FootContacts fc = foot_contacts(model, rec.rows[k].q, prev);
    const control::Roles want =
        control::assign_roles(fc.left, fc.right, fc.left_ankle_x_m, fc.right_ankle_x_m, stance);
    ASSERT_EQ(rec.rows[k].roles.stance, want.stance) << k;
    ASSERT_EQ(rec.rows[k].roles.double_stance, want.double_stance) << k;
    stance = want.stance;
  }
}

// Whether the recorded trial (under the rule as written) ever moved the stance role to the other
// leg while both feet were down: a foot that touched down behind the stance foot.
bool switched_in_double_stance(const Recorder& rec) {
  for (std::size_t k = 1; k < rec.rows.size(); ++k)
    if (rec.rows[k].roles.double_stance && rec.rows[k].roles.stance != rec.rows[k - 1].roles.stance)
      return true;
  return false;
}

TEST(Roles, ThePreviousRuleChangesExactlyTheTrialsWithAFootDownBehind) {
  // two shipped LPD walkers on rough terrain: lpd_seed3 starts its gait with a foot sliding back
  // while both are down (the rule as written hands it the stance role), lpd_seed2 never puts a
  // foot down behind the other (docs/REPRODUCTION.md, E39)
  TrialConfig as_written;
  as_written.time_cap_s = 6.0;
  TrialConfig kept = as_written;
  kept.double_stance_roles = control::DoubleStanceRule::previous;
  const auto params = trial_terrain_params(as_written);
  int with_switch = 0, changed = 0, without_switch = 0;
  for (const char* name : {"lpd_seed2", "lpd_seed3"}) {
    const Genotype g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                             "/configs/genotypes/paper2d/" + name + ".yaml");
    for (int i = 0; i < 6; ++i) {
      const terrain::Profile ground = trial_terrain(params, 5, i);
      Recorder rec;
      const TrialOutcome a = run(g, as_written, ground, &rec);
      const TrialOutcome b = run(g, kept, ground);
      if (switched_in_double_stance(rec)) {
        ++with_switch;
        if (!same_bits(a.sim_time_s, b.sim_time_s) || !same_bits(a.fitness_m, b.fitness_m))
          ++changed;
      } else {
        ++without_switch;
        expect_same_outcome(a, b, i);  // the rules agree wherever no foot came down behind
      }
    }
  }
  EXPECT_GT(without_switch, 0);
  EXPECT_GT(with_switch, 0);
  EXPECT_GT(changed, 0);
}

// ---- accounting (Eq. 4, Section 3.3) ------------------------------------------------------------

TEST(TrialAccounting, TorqueCostAndPositiveWorkOfAKnownTrajectory) {
  // over one period T = 2 pi of phi_0 = sin t under tau_0 = 2 N m and phi_1 = -cos t under
  // tau_1 = 3 sin t: C_tau = 2 T + 3 int|sin| = 4 pi + 12; positive work = 2 * (rise of sin t,
  // 2 rad) + 3 int sin^2 = 4 + 3 pi; the other joints have torque but do not move (no work) or
  // move without torque (no cost).
  const int n = 200000;
  const double T = 2.0 * std::numbers::pi, dt = T / n;
  TrialAccounting acc;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    Joint6 tau, rate;
    tau << 2.0, 3.0 * std::sin(t), -1.5, 0.0, 0.0, 0.0;
    // mean rates over the step, as the trial computes them
    rate << (std::sin(t + dt) - std::sin(t)) / dt, (-std::cos(t + dt) + std::cos(t)) / dt, 0.0,
        5.0, 0.0, 0.0;
    acc.add_step(tau, rate, dt);
  }
  EXPECT_NEAR(acc.torque_cost_Nms, 4 * std::numbers::pi + 12.0 + 1.5 * T, 1e-6);
  EXPECT_NEAR(acc.positive_work_J, 4.0 + 3.0 * std::numbers::pi, 1e-6);
}

TEST(TrialAccounting, NegativeWorkIsNotCounted) {
  TrialAccounting acc;
  Joint6 tau = Joint6::Constant(-10.0), rate = Joint6::Constant(1.0);
  acc.add_step(tau, rate, 0.5);
  EXPECT_DOUBLE_EQ(acc.torque_cost_Nms, 30.0);
  EXPECT_DOUBLE_EQ(acc.positive_work_J, 0.0);
}

TEST(TrialAccounting, TheLenientReadingsLetJointsOffsetEachOtherAndThemselves) {
  // three 1-s steps with joint powers (2, -1), (-1, 3), (-4, 0.5) W: positive work 2 + 3 + 0.5;
  // net positive power max(0, 1) + max(0, 2) + max(0, -3.5); each joint's net work (-3, 2.5),
  // counted if positive: 2.5; net work -0.5
  TrialAccounting acc;
  const double powers[3][2] = {{2.0, -1.0}, {-1.0, 3.0}, {-4.0, 0.5}};
  for (const auto& p : powers) {
    Joint6 tau = Joint6::Zero(), rate = Joint6::Zero();
    tau[0] = p[0];
    tau[1] = -2.0;
    rate[0] = 1.0;
    rate[1] = -p[1] / 2.0;
    acc.add_step(tau, rate, 1.0);
  }
  EXPECT_DOUBLE_EQ(acc.positive_work_J, 5.5);
  EXPECT_DOUBLE_EQ(acc.net_positive_power_J, 3.0);
  EXPECT_DOUBLE_EQ(acc.joint_net_positive_work_J(), 2.5);
  EXPECT_DOUBLE_EQ(acc.net_work_J, -0.5);
  EXPECT_DOUBLE_EQ(acc.joint_net_work_J[0], -3.0);
  EXPECT_DOUBLE_EQ(acc.joint_net_work_J[1], 2.5);
}

TEST(TrialAccounting, TheTrialsCostIsTheSumOverItsSteps) {
  // cross-check: the trial's C_tau equals the integral of the torques it reports to a sink, and
  // C_mt is the positive work over weight times distance
  Recorder rec;
  TrialConfig c = flat_config();
  const TrialOutcome o = run(paper_pd_genotype(), c, terrain::Profile::flat(0.0), &rec);
  double cost = 0.0;
  for (const auto& r : rec.rows) {
    double s = 0.0;
    for (int j = 0; j < kNumJoints; ++j) s += std::abs(r.tau[j]);
    cost += s * c.integrator.dt_s;
  }
  EXPECT_TRUE(same_bits(cost, o.torque_cost_Nms)) << cost << " vs " << o.torque_cost_Nms;
  EXPECT_EQ(rec.rows.size(),
            static_cast<std::size_t>(std::llround(o.sim_time_s / c.integrator.dt_s)));
  const Model2d model = make_model(c.model);
  ASSERT_GT(o.distance_m, 0.0);
  EXPECT_DOUBLE_EQ(o.cmt, o.positive_work_J /
                              (model.total_mass_kg * model.params.gravity_mps2 * o.distance_m));
  EXPECT_GT(o.positive_work_J, 0.0);
  EXPECT_DOUBLE_EQ(o.mean_speed_mps, o.distance_m / o.sim_time_s);
  // the lenient readings can only be lower: sum max >= max sum >= sum, and per joint likewise
  EXPECT_LT(o.cmt_net_power, o.cmt);
  EXPECT_LE(o.cmt_net, o.cmt_net_power);
  EXPECT_LT(o.cmt_joint_net, o.cmt);
  EXPECT_LE(o.cmt_net, o.cmt_joint_net);
}

// ---- gait metrics (Section 3.4) -----------------------------------------------------------------

TEST(GaitAccounting, StrikesStepLengthAndDoubleStanceOfASyntheticGait) {
  // start in double stance (t < 0.2: no strike yet), then strides of 1 s: each foot swings for
  // 0.4 s and lands 0.7 m ahead of its last position; 0.1 s of double stance per step
  GaitAccounting g;
  const double dt = 0.001;
  double xl = 0.0, xr = 0.0;
  const int n = 2200;  // 2.2 s
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    // right swings in [0.2, 0.6), left in [0.7, 1.1), right in [1.2, 1.6), left in [1.7, 2.1)
    auto swinging = [&](double a) { return t >= a - 1e-9 && t < a + 0.4 - 1e-9; };
    const bool right_up = swinging(0.2) || swinging(1.2);
    const bool left_up = swinging(0.7) || swinging(1.7);
    if (right_up) xr = (t < 1.0 ? 0.35 : 1.75);
    if (left_up) xl = (t < 1.5 ? 1.05 : 2.45);
    g.add_step(t, dt, !left_up, !right_up, xl, xr);
  }
  EXPECT_EQ(g.heel_strikes, 4);  // at 0.6, 1.1, 1.6, 2.1 s
  EXPECT_NEAR(g.first_strike_t_s, 0.6, 1e-9);
  EXPECT_NEAR(g.step_length_m(), 0.7, 1e-12);  // 0.35 -> 1.05 -> 1.75 -> 2.45
  EXPECT_EQ(g.steps, 3);
  // from 0.6 s to 2.2 s: double stance in [0.6, 0.7), [1.1, 1.2), [1.6, 1.7), [2.1, 2.2)
  EXPECT_NEAR(g.double_stance_pct(n * dt), 100.0 * 0.4 / 1.6, 1e-6);
}

TEST(GaitAccounting, ABounceIsNotAStrikeAndNothingIsDefinedBeforeTheFirstStrike) {
  GaitAccounting g;
  EXPECT_TRUE(std::isnan(g.double_stance_pct(1.0)));
  EXPECT_TRUE(std::isnan(g.step_length_m()));
  // the left foot hops off for 10 ms (< kMinAirborne_s): no strike
  for (int k = 0; k < 100; ++k) {
    const double t = k * 0.001;
    g.add_step(t, 0.001, !(t >= 0.02 && t < 0.03), true, 0.0, 0.0);
  }
  EXPECT_EQ(g.heel_strikes, 0);
  EXPECT_TRUE(std::isnan(g.double_stance_pct(0.1)));
}

// ---- ends of a trial ----------------------------------------------------------------------------

TEST(TrialEnd, StartingInTheAirIsAFlightFall) {
  // ground only under the hip: heel (-0.052 m) and toe (0.158 m) are over a 1 m deep drop
  const terrain::Profile ground(-0.1, 0.1, {-1.0, 0.0, -1.0});
  const TrialOutcome o = run(standing_genotype(), flat_config(), ground);
  EXPECT_EQ(o.reason, EndReason::flight);
  EXPECT_TRUE(o.fell);
  EXPECT_EQ(o.sim_time_s, 0.0);
  EXPECT_EQ(o.fitness_m, 0.0);
  EXPECT_TRUE(std::isnan(o.cmt));
}

// With a flight grace the same walker may be airborne that long: over a drop it falls freely for
// the grace (the flight fall comes at the first step past it), and a walker dropped 0.5-1 cm onto the
// ground lands within a 0.1 s grace and stands (the paper's rule, grace 0, ends it at once).
TEST(TrialEnd, AFlightGraceLetsABriefFlightPass) {
  const terrain::Profile drop(-0.1, 0.1, {-1.0, 0.0, -1.0});
  TrialConfig c = flat_config();
  c.fall.flight_grace_s = 0.05;
  const TrialOutcome o = run(standing_genotype(), c, drop);
  EXPECT_EQ(o.reason, EndReason::flight);
  EXPECT_NEAR(o.sim_time_s, 0.05, 1.5 * c.integrator.dt_s);

  // ground 1 cm lower than under the hip beside it: heel and toe start 0.5-1 cm above it
  const terrain::Profile low(-0.1, 0.1, {-0.01, 0.0, -0.01});
  c.time_cap_s = 1.0;
  c.fall.flight_grace_s = 0.1;
  const TrialOutcome landed = run(standing_genotype(), c, low);
  EXPECT_FALSE(landed.fell) << static_cast<int>(landed.reason);
  c.fall.flight_grace_s = 0.0;
  EXPECT_EQ(run(standing_genotype(), c, low).reason, EndReason::flight);
}

TEST(TrialEnd, TorsoAngleBeyondTheLimitIsAFall) {
  // standing torso leans 0.05 rad: a limit of 0.02 rad is exceeded at the first step
  TrialConfig c = flat_config();
  c.fall.max_torso_angle_rad = 0.02;
  TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::torso_angle);
  EXPECT_TRUE(o.fell);
  EXPECT_NEAR(o.sim_time_s, c.integrator.dt_s, 1e-15);
  // and physically: a constant upper-body torque of 400 N m against a torso PD of 300 N m/rad
  // throws the torso over
  Genotype g = pd_genotype({300, 1000, 1000, 1000, 2000, 2000}, {100, 100, 100, 100, 60, 60});
  g.w_walk(kUpperBody, kBias) += 400.0 / g.output_scale;  // weights are in output_scale N m
  o = run(g, flat_config(), terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::torso_angle);
  EXPECT_GT(o.sim_time_s, 0.05);
}

TEST(TrialEnd, HipLowIsAFall) {
  TrialConfig c = flat_config();
  c.fall.min_hip_height_m = 0.95;  // above the standing hip (0.927 m)
  TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::hip_low);
  EXPECT_NEAR(o.sim_time_s, c.integrator.dt_s, 1e-15);
  // and physically: without torques the walker collapses
  const Genotype zero = Genotype::zeros(L(), control::ConnectionMask::lpd(L()),
                                        control::OutputMode::torque, false);
  o = run(zero, flat_config(), terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::hip_low);
  EXPECT_TRUE(o.fell);
  EXPECT_LT(o.sim_time_s, 2.0);
}

TEST(TrialEnd, AKneeInTheGroundIsAFall) {
  // the collapsing walker with the hip and torso rules out of the way ends on its knees
  TrialConfig c = flat_config();
  c.fall.min_hip_height_m = 0.0;
  c.fall.max_torso_angle_rad = 10.0;
  const Genotype zero = Genotype::zeros(L(), control::ConnectionMask::lpd(L()),
                                        control::OutputMode::torque, false);
  const TrialOutcome o = run(zero, c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::body_contact);
  EXPECT_TRUE(o.fell);
}

TEST(TrialEnd, DivergenceIsAFallNotACrash) {
  TrialConfig c = flat_config();
  c.integrator.dt_s = 0.05;  // 250 times the paper's step: the stiff contact explodes
  const TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::diverged);
  EXPECT_TRUE(o.fell);
  EXPECT_TRUE(std::isfinite(o.fitness_m));
  EXPECT_TRUE(std::isfinite(o.torque_cost_Nms));
}

TEST(TrialEnd, TheBudgetEndsATrialWithFitnessTheDistance) {
  TrialConfig c = flat_config();
  c.torque_budget_Nms = 50.0;
  Recorder rec;
  const TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0), &rec);
  EXPECT_EQ(o.reason, EndReason::budget);
  EXPECT_FALSE(o.fell);
  EXPECT_GE(o.torque_cost_Nms, 50.0);
  ASSERT_FALSE(rec.rows.empty());
  EXPECT_LT(rec.rows.back().cost, 50.0);  // the budget was crossed in the last step
  EXPECT_EQ(o.fitness_m, o.distance_m);
  // distance is the hip's x travel (the standing hip sways a little forward)
  EXPECT_NE(o.distance_m, 0.0);
  EXPECT_LT(o.sim_time_s, 5.0);
}

// The positive-work budget (a diagnostic, not the paper's): a shipped walker on paper terrain
// (trial 1 of seed 5 reaches the torque budget) stops once its actuators' positive work reaches
// it, in the step that crosses it; the trial is the same until then, so it ends earlier.
TEST(TrialEnd, TheWorkBudgetEndsATrialOnceItsPositiveWorkIsSpent) {
  const Genotype g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                            "/configs/genotypes/paper2d/lpd_seed2.yaml");
  TrialConfig c;
  const auto free = evaluate_on_terrains(g, c, 5, 2, 1);
  ASSERT_EQ(free[1].reason, EndReason::budget);
  ASSERT_GT(free[1].positive_work_J, 1000.0);
  c.work_budget_J = 1000.0;
  const auto capped = evaluate_on_terrains(g, c, 5, 2, 1);
  EXPECT_EQ(capped[1].reason, EndReason::work_budget);  // named apart from the torque budget
  EXPECT_FALSE(capped[1].fell);
  EXPECT_GE(capped[1].positive_work_J, 1000.0);
  EXPECT_LT(capped[1].positive_work_J, 1005.0);  // one 0.2 ms step does far less than 5 J
  EXPECT_LT(capped[1].torque_cost_Nms, free[1].torque_cost_Nms);
  EXPECT_LT(capped[1].sim_time_s, free[1].sim_time_s);
}

TEST(TrialEnd, AStandingWalkerStallsLongBeforeTheTimeCap) {
  const TrialConfig c = flat_config();
  const TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::stalled);
  EXPECT_FALSE(o.fell);
  EXPECT_NEAR(o.sim_time_s, c.stall.window_s, 1e-9);
  EXPECT_LT(o.sim_time_s, c.time_cap_s / 10);
  EXPECT_EQ(o.heel_strikes, 0);
  EXPECT_TRUE(std::isnan(o.step_length_m));
}

TEST(TrialEnd, TheTimeCapEndsAWalkerWithoutStallRule) {
  TrialConfig c = flat_config();
  c.stall.window_s = 0.0;  // off
  c.time_cap_s = 1.0;
  const TrialOutcome o = run(standing_genotype(), c, terrain::Profile::flat(0.0));
  EXPECT_EQ(o.reason, EndReason::time_cap);
  EXPECT_FALSE(o.fell);
  EXPECT_NEAR(o.sim_time_s, 1.0, 1e-9);
}

TEST(TrialEnd, ReasonsHaveNamesAndWhichAreFalls) {
  int falls = 0;
  for (const auto& [r, name] : enum_names(EndReason{})) falls += is_fall(r) ? 1 : 0;
  EXPECT_EQ(falls, 6);  // flight, hip_low, torso_angle, body_contact, diverged, torso_roll
  EXPECT_FALSE(is_fall(EndReason::budget) || is_fall(EndReason::time_cap) ||
               is_fall(EndReason::stalled));
  EXPECT_STREQ(enum_name(EndReason::stalled), "stalled");
  EXPECT_EQ(static_cast<int>(enum_names(EndReason{}).size()), kNumEndReasons);
}

// ---- the controller against the laws it implements ----------------------------------------------

// raw sensor values of a random walking-like state
std::array<double, kNumInputs2d> random_raw(Rng& rng, control::Roles roles) {
  State2d s;
  for (int i = 0; i < kNumCoords; ++i) {
    s.q[i] = rng.uniform(-0.6, 0.6);
    s.qd[i] = rng.uniform(-4.0, 4.0);
  }
  std::array<double, kNumInputs2d> raw{};
  sense(s.q, s.qd, roles, raw);
  return raw;
}

TEST(Controller, AnLpdGenotypeIsTheExplicitPdLaw) {
  const std::vector<double> kp = {300, 100, 300, 10, 300, 20}, kd = {15, 0, 15, 0, 0, 1};
  Rng rng(StreamPurpose::test, {7});
  std::vector<double> set(6);
  for (double& x : set) x = rng.uniform(-1.0, 1.0);
  Genotype g = Genotype::zeros(L(), control::ConnectionMask::lpd(L()), control::OutputMode::torque,
                               false);
  g.w_walk = control::pd_equivalent_weights(L(), g.normalisation, kp, kd, set, g.output_scale);
  const control::LinearReactiveController ctl(g);
  for (int trial = 0; trial < 100; ++trial) {
    control::Roles roles;
    roles.stance = trial % 2 ? Leg::right : Leg::left;
    roles.double_stance = trial % 3 == 0;
    const auto raw = random_raw(rng, roles);
    std::array<double, kNumNetworks2d> tau{};
    ctl.compute(1.0, raw, tau);
    std::array<double, kNumNetworks2d> pd{};
    for (int n = 0; n < kNumNetworks2d; ++n)
      pd[n] = -L().drive_sign[n] *
              (kp[n] * (raw[L().local_angle[n]] - set[n]) + kd[n] * raw[L().local_rate[n]]);
    // networks 2..6 are their PD laws; network 1 has network 2 subtracted (Eq. 6)
    for (int n = 1; n < kNumNetworks2d; ++n)
      EXPECT_NEAR(tau[n], pd[n], 1e-9 * (1 + std::abs(pd[n]))) << n;
    EXPECT_NEAR(tau[kUpperBody], pd[kUpperBody] - pd[kInterLeg], 1e-9 * (1 + std::abs(pd[0])));
  }
}

TEST(Controller, Eq6IsolatesTheTorsoFromTheInterLegNetwork) {
  // FIL genotype with random weights: the torque the hips put on the torso,
  // -(tau_hip_stance + tau_hip_swing), is minus network 1's own weighted sum whatever network 2's
  // weights are
  Rng rng(StreamPurpose::test, {11});
  Genotype g = Genotype::zeros(L(), control::ConnectionMask::fil(L()), control::OutputMode::torque,
                               false);
  for (int i = 0; i < kNumInputs2d; ++i) g.w_walk(kUpperBody, i) = rng.uniform(-1, 1);
  control::Roles roles;
  roles.stance = Leg::right;
  const auto raw = random_raw(rng, roles);
  double net1 = 0.0;
  for (int i = 0; i < kNumInputs2d; ++i)
    net1 += g.output_scale * g.w_walk(kUpperBody, i) *
            (g.normalisation.scale[i] * raw[i] + g.normalisation.shift[i]);
  for (int variant = 0; variant < 20; ++variant) {
    for (int n = 1; n < kNumNetworks2d; ++n)
      for (int i = 0; i < kNumInputs2d; ++i) g.w_walk(n, i) = rng.uniform(-2, 2);
    const control::LinearReactiveController ctl(g);
    std::array<double, kNumNetworks2d> tau{};
    ctl.compute(0.0, raw, tau);
    const Joint6 joint = joint_torques(tau, roles);
    const double on_torso = -(joint[0] + joint[3]);
    EXPECT_NEAR(on_torso, -net1, 1e-9 * (1 + std::abs(net1))) << variant;
    EXPECT_NEAR(joint[0], tau[kInterLeg], 0.0);  // right stance: left hip is the swing hip
  }
}

// ---- evaluation on many terrains ----------------------------------------------------------------

TEST(Evaluate, BitwiseIdenticalForOneAndTwoThreads) {
  // the paper-gain walker topples forward onto the rough part: outcomes differ per terrain
  TrialConfig c;
  c.terrain.length_m = 30.0;
  const Genotype g = paper_pd_genotype();
  const auto one = evaluate_on_terrains(g, c, 42, 8, 1);
  const auto two = evaluate_on_terrains(g, c, 42, 8, 2);
  ASSERT_EQ(one.size(), 8u);
  ASSERT_EQ(two.size(), 8u);
  for (int i = 0; i < 8; ++i) expect_same_outcome(one[i], two[i], i);
  // trial i alone gives the same bits as inside the batch
  expect_same_outcome(run_trial_on_terrain(g, c, 42, 5), one[5], 5);
  // and the terrains differ between trials
  bool differ = false;
  for (int i = 1; i < 8; ++i) differ = differ || !same_bits(one[i].fitness_m, one[0].fitness_m);
  EXPECT_TRUE(differ);
}

TEST(Evaluate, TrialTerrainIsTheStreamOfSeedAndIndex) {
  TrialConfig c;
  c.terrain.length_m = 20.0;
  const auto params = trial_terrain_params(c);
  Rng rng(StreamPurpose::terrain, {3, 4});
  const terrain::Profile want = terrain::generate_profile(params, rng);
  EXPECT_EQ(trial_terrain(params, 3, 4).heights_m(), want.heights_m());
  EXPECT_NE(trial_terrain(params, 3, 5).heights_m(), want.heights_m());
}

TEST(Summary, MeansSdsAndFallPercentage) {
  std::vector<TrialOutcome> v(4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  v[0].fitness_m = 1;
  v[1].fitness_m = 2;
  v[2].fitness_m = 3;
  v[3].fitness_m = 6;
  v[0].mean_speed_mps = 1.0;
  v[1].mean_speed_mps = 1.5;
  v[2].mean_speed_mps = nan;
  v[3].mean_speed_mps = 0.2;
  v[3].fell = true;
  v[3].reason = EndReason::hip_low;
  for (int i = 0; i < 3; ++i) v[i].reason = EndReason::budget;
  const TrialSummary s = summarise(v);
  EXPECT_EQ(s.trials, 4);
  EXPECT_EQ(s.falls, 1);
  EXPECT_DOUBLE_EQ(s.fall_pct, 25.0);
  EXPECT_EQ(s.end_reasons[static_cast<int>(EndReason::budget)], 3);
  EXPECT_DOUBLE_EQ(s.fitness_m.mean, 3.0);
  EXPECT_NEAR(s.fitness_m.sd, std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_EQ(s.mean_speed_mps.n, 3);  // the NaN is left out
  EXPECT_NEAR(s.mean_speed_mps.mean, 0.9, 1e-12);
  EXPECT_EQ(s.walking_speed_mps.n, 2);  // the fall is left out too
  EXPECT_DOUBLE_EQ(s.walking_speed_mps.mean, 1.25);
  EXPECT_TRUE(std::isnan(summarise({}).fitness_m.mean));
}

TEST(TrialConfig, ShippedConfigsLoadAndDefaultsAreThePapers) {
  const std::string src = LRWALK_SOURCE_DIR;
  const TrialConfig lpd = load_trial_config(src + "/configs/trial/paper2d_lpd.yaml");
  const TrialConfig fil = load_trial_config(src + "/configs/trial/paper2d_fil.yaml");
  EXPECT_EQ(lpd.torque_budget_Nms, 3000.0);
  EXPECT_EQ(fil.torque_budget_Nms, 1000.0);
  // the LPD file spells out the built-in defaults
  EXPECT_EQ(write_config(lpd), write_config(TrialConfig{}));
  EXPECT_EQ(write_config(load_trial_config("")), write_config(TrialConfig{}));
  EXPECT_EQ(load_trial_config("", {"torque_budget=1000"}).torque_budget_Nms, 1000.0);
}

TEST(TrialConfig, BadInputIsALocatedError) {
  EXPECT_THROW(load_trial_config("", {"fall.min_hip_height=-1"}), InputError);
  EXPECT_THROW(load_trial_config("", {"torque_budget=0"}), InputError);
  try {
    load_trial_config("", {"terrain.preset=no_such_terrain"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), "terrain.preset");
  }
  // a cross-field error found in a file names its line
  const fs::path bad =
      fs::temp_directory_path() / ("lrwalk_trial_cfg_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(bad) << "torque_budget: 1000\nterrain:\n  preset: nowhere\n";
  try {
    load_trial_config(bad.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "terrain.preset");
  }
  fs::remove(bad);
  EXPECT_THROW(load_trial_config("", {"no_such_key=1"}), InputError);
  try {
    load_trial_config("", {"stall.window=-2"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stall.window"), std::string::npos) << e.what();
  }
}

// ---- lrwalk eval, end to end --------------------------------------------------------------------

class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lrwalk_eval_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static test_util::BinaryResult lrwalk(const std::string& args) { return test_util::run_lrwalk(args); }
  static std::vector<std::string> lines(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> v;
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  }
  fs::path dir_;
};

TEST_F(EvalCli, EvaluatesAGenotypeFileAndWritesTrialsAndKinematics) {
  const std::string geno = path("paper_pd.yaml");
  control::save_genotype(paper_pd_genotype(), geno);
  const std::string src = LRWALK_SOURCE_DIR;
  const auto r = lrwalk("eval " + geno + " --config " + src +
                        "/configs/trial/paper2d_lpd.yaml --terrains 3 --seed 5 --threads 2"
                        " --set terrain.length=30 --out " + path("trials.csv") +
                        " --kinematics " + path("kin.csv") + " --kinematics-trial 1"
                        " --kinematics-every 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("falls"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("C_mt"), std::string::npos) << r.output;

  const auto rows = lines(path("trials.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0],
            "trial,seed,fitness_m,fell,end_reason,cmt,speed_mps,step_length_m,double_stance_pct,"
            "heel_strikes,torque_cost_Nms,sim_time_s,fall_cause,stance_phases,stance_breaks,"
            "swing_scuffs,cmt_net_power,cmt_joint_net,cmt_net");
  // the CSV rows are the library's outcomes for the same seed
  TrialConfig c = load_trial_config(src + "/configs/trial/paper2d_lpd.yaml", {"terrain.length=30"});
  const auto outcomes = evaluate_on_terrains(paper_pd_genotype(), c, 5, 3, 1);
  for (int i = 0; i < 3; ++i) {
    std::string want = eval_csv_row(i, 5, outcomes[i]);
    want.pop_back();  // newline
    EXPECT_EQ(rows[1 + i], want);
  }
  EXPECT_TRUE(fs::exists(path("trials.csv.config.yaml")));

  const auto kin = lines(path("kin.csv"));
  ASSERT_GT(kin.size(), 10u);
  EXPECT_EQ(kin[0].rfind("t,q_x,q_y,q_torso,", 0), 0u) << kin[0];
  EXPECT_NE(kin[0].find("heel_l,toe_l,heel_r,toe_r,stance,double_stance,tau_hip_l"),
            std::string::npos);
  EXPECT_EQ(kin.size() - 1,
            static_cast<std::size_t>(
                (std::llround(outcomes[1].sim_time_s / c.integrator.dt_s) + 4) / 5));
  const auto ter = lines(path("kin.terrain.csv"));
  ASSERT_GT(ter.size(), 100u);
  EXPECT_EQ(ter[0], "x,y");
}

TEST_F(EvalCli, BadInputExitsWithTwoAndWritesNothing) {
  const std::string geno = path("g.yaml");
  control::save_genotype(standing_genotype(), geno);
  const std::string out = " --out " + path("trials.csv") + " --kinematics " + path("k.csv");
  for (const std::string& args :
       {"eval " + path("missing.yaml") + " --terrains 2 --seed 1" + out,
        "eval " + geno + " --terrains 0 --seed 1" + out,
        "eval " + geno + " --terrains 2 --seed 1 --set torque_budget=-5" + out,
        "eval " + geno + " --terrains 2 --seed 1 --set terrain.preset=nowhere" + out,
        "eval " + geno + " --terrains 2 --seed 1 --kinematics-trial 2" + out,
        "eval " + geno + " --terrains 2 --seed 1 --out " + path("no_dir/t.csv")}) {
    const auto r = lrwalk(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_FALSE(r.output.empty()) << args;  // says what is wrong
    EXPECT_FALSE(fs::exists(path("trials.csv"))) << args;
    EXPECT_FALSE(fs::exists(path("k.csv"))) << args;
  }
  // a genotype file with an error is reported with its name
  std::ofstream(path("bad.yaml")) << "lrwalk_genotype: 1\nmodel: 2d\nmask: nonsense_mask\n";
  const auto r = lrwalk("eval " + path("bad.yaml") + " --terrains 1 --seed 1" + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("trials.csv")));
}

}  // namespace
}  // namespace lrwalk::trial
