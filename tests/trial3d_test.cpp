// The 3D trial: the 3D channel layout, the stance-side sign flip (Section 4.2) and mirror
// symmetry of sensing and actuation, the 3D SIL mask (Section 2.5.3), and trials that are
// deterministic for any thread count.
#include <gtest/gtest.h>

#include <cstring>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial3d/sensors.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::trial3d {
namespace {

using control::Leg;
using control::Roles;

model3d::Readout sample_readout() {
  model3d::Readout r;
  r.torso_pitch = 0.11;
  r.torso_roll = 0.07;
  r.torso_yaw = -0.03;
  r.torso_pitch_rate = 0.5;
  r.torso_roll_rate = -0.4;
  r.torso_yaw_rate = 0.2;
  r.hip_add = 0.05;
  r.hip_add_rate = -0.6;
  r.hip = {0.3, -0.2};
  r.knee = {-0.1, -0.7};
  r.ankle = {0.05, 0.25};
  r.ankle_roll = {0.02, -0.04};
  r.hip_rate = {1.0, -2.0};
  r.knee_rate = {0.3, -3.0};
  r.ankle_rate = {0.1, 0.4};
  r.ankle_roll_rate = {0.5, 0.8};
  r.thigh_pitch = {0.41, -0.09};
  r.thigh_pitch_rate = {1.5, -1.5};
  return r;
}

// the walker seen in a mirror (y -> -y): legs swap, lateral angles change sign
model3d::Readout mirrored(const model3d::Readout& r) {
  model3d::Readout m = r;
  m.torso_roll = -r.torso_roll;
  m.torso_yaw = -r.torso_yaw;
  m.torso_roll_rate = -r.torso_roll_rate;
  m.torso_yaw_rate = -r.torso_yaw_rate;
  m.hip_add = -r.hip_add;
  m.hip_add_rate = -r.hip_add_rate;
  const auto swap = [](std::array<double, 2> a) { return std::array<double, 2>{a[1], a[0]}; };
  const auto swap_neg = [](std::array<double, 2> a) { return std::array<double, 2>{-a[1], -a[0]}; };
  m.hip = swap(r.hip);
  m.knee = swap(r.knee);
  m.ankle = swap(r.ankle);
  m.thigh_pitch = swap(r.thigh_pitch);
  m.hip_rate = swap(r.hip_rate);
  m.knee_rate = swap(r.knee_rate);
  m.ankle_rate = swap(r.ankle_rate);
  m.thigh_pitch_rate = swap(r.thigh_pitch_rate);
  m.ankle_roll = swap_neg(r.ankle_roll);
  m.ankle_roll_rate = swap_neg(r.ankle_roll_rate);
  return m;
}

std::array<double, kNumInputs3d> sensed(const model3d::Readout& r, Leg stance) {
  std::array<double, kNumInputs3d> raw{};
  Roles roles;
  roles.stance = stance;
  sense(r, roles, raw);
  return raw;
}

TEST(Trial3dLayout, TwentySixInputsSevenNetworksSharedWithTheTwoDimensionalOnes) {
  const auto& l = sensor_layout();
  EXPECT_EQ(l.model, "3d");
  EXPECT_EQ(l.num_inputs(), 26);  // 14 sagittal + 10 lateral states, DS, bias
  EXPECT_EQ(l.num_networks(), 7);
  EXPECT_EQ(l.inputs[l.local_angle[kHipAdduction]], "phi_add");
  EXPECT_EQ(l.inputs[l.local_rate[kHipAdduction]], "dphi_add");
  EXPECT_EQ(l.inputs[l.bias], "bias");
  EXPECT_EQ(l.inputs[l.double_stance], "DS");
  // the Table 3 inputs keep their names and network roles
  for (const char* n : {"phi_b", "phi_t_st", "phi_il", "dphi_a_sw", "DS", "bias"})
    EXPECT_GE(l.input_index(n), 0) << n;
  EXPECT_EQ(l.networks[kUpperBody], "upper_body");
  EXPECT_EQ(l.networks[kHipAdduction], "hip_adduction");
}

TEST(Trial3dSensors, RollAndYawFlipSignWhenTheLeftFootIsTheStanceFoot) {
  const model3d::Readout r = sample_readout();
  const auto right = sensed(r, Leg::right), left = sensed(r, Leg::left);
  EXPECT_EQ(right[kPhiRoll], r.torso_roll);
  EXPECT_EQ(left[kPhiRoll], -r.torso_roll);
  EXPECT_EQ(right[kPhiYaw], r.torso_yaw);
  EXPECT_EQ(left[kPhiYaw], -r.torso_yaw);
  EXPECT_EQ(left[kDPhiRoll], -r.torso_roll_rate);
  EXPECT_EQ(left[kDPhiYaw], -r.torso_yaw_rate);
  // sagittal channels do not flip: they follow the roles (Eqs. 1-2)
  EXPECT_EQ(left[kPhiB], r.torso_pitch);
  EXPECT_EQ(left[kPhiTSt], r.thigh_pitch[0]);
  EXPECT_EQ(right[kPhiTSt], r.thigh_pitch[1]);
  EXPECT_EQ(left[kPhiIl], r.thigh_pitch[1] - r.thigh_pitch[0]);
  EXPECT_EQ(left[kPhiKSw], r.knee[1]);
  EXPECT_EQ(right[kPhiASt], r.ankle[1]);
  EXPECT_EQ(left[kBias], 1.0);
}

TEST(Trial3dSensors, AMirroredWalkerOnTheOtherFootSensesTheSameInputs) {
  const model3d::Readout r = sample_readout();
  for (Leg stance : {Leg::left, Leg::right}) {
    const auto a = sensed(r, stance);
    const auto b = sensed(mirrored(r), control::other(stance));
    for (int i = 0; i < kNumInputs3d; ++i)
      EXPECT_EQ(a[i], b[i]) << sensor_layout().inputs[i] << " stance " << static_cast<int>(stance);
  }
}

TEST(Trial3dSensors, NetworkOutputsMapToMirroredActuatorsOnTheOtherFoot) {
  const std::array<double, kNumNetworks3d> tau{1, 2, 3, 4, 5, 6, 7};
  Roles left, right;
  left.stance = Leg::left;
  right.stance = Leg::right;
  const model3d::Torque7 a = joint_torques(tau, left), b = joint_torques(tau, right);
  EXPECT_EQ(a[model3d::kHipL], 1);   // stance hip: network 1 (already isolated by Eq. 6)
  EXPECT_EQ(a[model3d::kHipR], 2);   // swing hip: inter-leg
  EXPECT_EQ(a[model3d::kKneeL], 3);
  EXPECT_EQ(a[model3d::kKneeR], 4);
  EXPECT_EQ(a[model3d::kAnkleL], 5);
  EXPECT_EQ(a[model3d::kAnkleR], 6);
  EXPECT_EQ(b[model3d::kHipR], 1);
  EXPECT_EQ(b[model3d::kAnkleL], 6);
  // the one shared adduction joint: a mirrored torque on the other foot
  EXPECT_EQ(a[model3d::kHipAdd], -7);
  EXPECT_EQ(b[model3d::kHipAdd], 7);
}

TEST(Trial3dMask, SilMaskKeepsTheSharedNetworksAndAddsTheAdductionInputs) {
  const auto& l2 = trial::sensor_layout();
  const auto& l3 = sensor_layout();
  const auto m2 = control::mask_by_name("paper_rsil", l2);
  const auto m3 = sil3d_mask(m2);
  for (int n = 0; n < l2.num_networks(); ++n) {
    for (int i = 0; i < l2.num_inputs(); ++i)
      EXPECT_EQ(m3(n, l3.input_index(l2.inputs[i])), m2(n, i)) << l2.networks[n] << " " << l2.inputs[i];
    for (const char* lateral : {"phi_roll", "dphi_yaw", "phi_add", "phi_ar_st"})
      EXPECT_FALSE(m3(n, l3.input_index(lateral)));
  }
  // Section 2.5.3: roll, yaw, stance ankle angle with their rates; adduction (local) and bias
  int count = 0;
  for (int i = 0; i < l3.num_inputs(); ++i) count += m3(kHipAdduction, i);
  EXPECT_EQ(count, 9);
  for (const char* in : {"phi_roll", "dphi_roll", "phi_yaw", "dphi_yaw", "phi_a_st", "dphi_a_st",
                         "phi_add", "dphi_add", "bias"})
    EXPECT_TRUE(m3(kHipAdduction, l3.input_index(in))) << in;
  EXPECT_TRUE(m3.has_all_local(l3));
  // the shipped mask file is this mask
  EXPECT_EQ(control::mask_by_name("paper_sil3d", l3), m3);
}

// ---- trials ---------------------------------------------------------------------------------------

// a hand-set LPD controller in desired-angle mode (set points and PD gains per network)
control::Genotype pd_genotype() {
  const auto& l = sensor_layout();
  auto g = control::Genotype::zeros(l, control::ConnectionMask::lpd(l), control::OutputMode::angle,
                                    false);
  const double set[7] = {0.0, 0.5, 0.0, -0.3, 0.0, 0.1, 0.0};
  const double kp[7] = {30, 8, 40, 2, 3, 1, 15}, kd[7] = {2, 0.4, 1, 0.1, 0.1, 0.03, 1};
  for (int n = 0; n < 7; ++n) {
    g.w_walk(n, l.bias) = set[n];
    g.kp[n] = kp[n];
    g.kd[n] = kd[n];
  }
  return g;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
void expect_same(const trial::TrialOutcome& a, const trial::TrialOutcome& b) {
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_TRUE(same_bits(a.distance_m, b.distance_m)) << a.distance_m << " vs " << b.distance_m;
  EXPECT_TRUE(same_bits(a.torque_cost_Nms, b.torque_cost_Nms));
  EXPECT_TRUE(same_bits(a.positive_work_J, b.positive_work_J));
  EXPECT_TRUE(same_bits(a.sim_time_s, b.sim_time_s));
  EXPECT_EQ(a.heel_strikes, b.heel_strikes);
}

TEST(Trial3dRun, RejectsATwoDimensionalController) {
  const auto& l2 = trial::sensor_layout();
  const auto g = control::Genotype::zeros(l2, control::ConnectionMask::lpd(l2),
                                          control::OutputMode::torque, false);
  const Trial3dConfig cfg;
  const terrain::Heightfield flat = terrain::heightfield_grid(trial_terrain_params(cfg, "slightly_rough"));
  EXPECT_THROW(run_trial3d(control::LinearReactiveController(g), flat, cfg), std::invalid_argument);
}

TEST(Trial3dRun, AnUncontrolledWalkerFallsAndTheTrialSaysHow) {
  const auto& l = sensor_layout();
  const auto limp = control::Genotype::zeros(l, control::ConnectionMask::lpd(l),
                                             control::OutputMode::angle, false);  // kp = kd = 0
  Trial3dConfig cfg;
  cfg.time_cap_s = 5;
  terrain::Heightfield flat = terrain::heightfield_grid(trial_terrain_params(cfg, "slightly_rough"));
  const auto o = run_trial3d(control::LinearReactiveController(limp), flat, cfg);
  EXPECT_TRUE(o.fell);
  EXPECT_TRUE(trial::is_fall(o.reason));
  EXPECT_LT(o.sim_time_s, 5.0);
  EXPECT_EQ(o.torque_cost_Nms, 0.0);  // no actuator torque at all
}

TEST(Trial3dRun, TheSameTrialGivesTheSameBitsOnOneOrTwoThreads) {
  Trial3dConfig cfg;
  cfg.time_cap_s = 2.0;
  const auto runner = make_trial3d_runner(cfg, {"tournament_3d"});
  const control::Genotype g = pd_genotype();
  std::vector<trial::EvalTask> tasks;
  for (std::uint64_t i = 0; i < 6; ++i)
    tasks.push_back({&g, {5, 0, i, 0}, 1000.0, static_cast<int>(i % 2), 1.0});
  std::vector<trial::TrialOutcome> one(tasks.size()), two(tasks.size());
  parallel::make_serial_evaluator(runner)->evaluate(tasks, one);
  parallel::make_openmp_evaluator(runner, 2)->evaluate(tasks, two);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    SCOPED_TRACE(i);
    expect_same(one[i], two[i]);
    EXPECT_GT(one[i].sim_time_s, 0.0);
  }
  // and alone, outside any evaluator
  const auto ground = task_heightfield(cfg, "slightly_rough", tasks[0]);
  expect_same(run_trial3d(control::LinearReactiveController(g), ground, cfg), one[0]);
}

// The flight rule: the strict reading ends a trial at the first step without a foot down; the
// grace (fall.max_flight) lets the same trajectory go on through contact losses of a few steps,
// so it never ends earlier, and on some terrain of the shipped walker it ends later. (On the
// original path, ODE's heightfield collider, where such losses occur; the grid contact of the
// default path has none on these terrains.)
TEST(Trial3dRun, FlightGraceOnlyEverLengthensATrial) {
  const control::Genotype g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                                     "/configs/genotypes/flame_lpd.yaml");
  Trial3dConfig strict, grace;
  for (Trial3dConfig* c : {&strict, &grace}) c->model.grid_contact = c->model.one_body_pelvis = false;
  strict.fall.max_flight_s = 0.0;
  grace.fall.max_flight_s = 0.005;
  strict.time_cap_s = grace.time_cap_s = 8.0;
  int strict_flights = 0, lengthened = 0;
  for (std::uint64_t i = 0; i < 8; ++i) {
    trial::EvalTask t{&g, {1, i, 0, 0}, 1000.0, 0, 1.0, 2};
    const auto ground = task_heightfield(strict, "slightly_rough", t);
    const control::LinearReactiveController c(g);
    const auto a = run_trial3d(c, ground, strict), b = run_trial3d(c, ground, grace);
    EXPECT_GE(b.sim_time_s, a.sim_time_s) << i;
    strict_flights += a.reason == trial::EndReason::flight;
    lengthened += b.sim_time_s > a.sim_time_s;
    if (a.reason != trial::EndReason::flight) expect_same(a, b);  // no flight: the same trial
  }
  EXPECT_GT(strict_flights, 0);
  EXPECT_GT(lengthened, 0);
}

// A walker that reaches the end of its heightfield has not fallen: the trial ends there
// (terrain_end) with the distance so far; on a longer terrain (another one: the grid's size is
// part of the random walk) the same walker goes further.
TEST(Trial3dRun, TheEndOfTheTerrainEndsATrialWithoutAFall) {
  const std::string src = LRWALK_SOURCE_DIR;
  const control::Genotype g = walker::load_genotype(src + "/docs/results/paper3d/medium_best_sil.yaml");
  const control::LinearReactiveController c(g);
  Trial3dConfig short_field;
  short_field.terrain.length_m = 10.0;  // m; the flat start is 2 m
  Trial3dConfig long_field = short_field;
  long_field.terrain.length_m = 30.0;
  int ended = 0, further = 0;
  for (std::uint64_t i = 0; i < 4; ++i) {
    trial::EvalTask t{&g, {1, i, 0, 0}, 1000.0, 0, 1.0, 2};
    const auto a = run_trial3d(c, task_heightfield(short_field, "slightly_rough", t), short_field);
    const auto b = run_trial3d(c, task_heightfield(long_field, "slightly_rough", t), long_field);
    if (a.reason != trial::EndReason::terrain_end) continue;
    ++ended;
    EXPECT_FALSE(a.fell) << i;
    EXPECT_EQ(a.fall_cause, trial::FallCause::none) << i;
    // the hip (fitness is its x travel from about 0) stopped within a step of the margin
    EXPECT_GE(a.fitness_m, 10.0 - kTerrainEndMargin_m - 0.1) << i;
    EXPECT_LT(a.fitness_m, 10.0 - kTerrainEndMargin_m + 0.01) << i;
    further += b.fitness_m > a.fitness_m;
  }
  EXPECT_GT(ended, 0);
  EXPECT_GT(further, 0);
}

TEST(Trial3dRun, RoughnessZeroIsFlatGround) {
  const Trial3dConfig cfg;
  trial::EvalTask t;
  t.terrain_key = {1, 2, 3, 0};
  t.roughness = 0.0;
  const auto flat = task_heightfield(cfg, "rough_max", t);
  for (double z : flat.z_m) EXPECT_EQ(z, 0.0);
  t.roughness = 1.0;
  const auto rough = task_heightfield(cfg, "rough_max", t);
  double m = 0.0;
  for (double z : rough.z_m) m = std::max(m, std::abs(z));
  EXPECT_GT(m, 0.01);
}

TEST(Trial3dConfig, BadKeysAndTwoDimensionalTerrainAreLocatedErrors) {
  try {
    (void)load_trial3d_config("", {"fall.max_torso_rol=0.3"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_torso_rol"), std::string::npos) << e.what();
  }
  try {
    (void)load_trial3d_config("", {"terrain.preset=paper2d"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain.preset"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)load_trial3d_config("", {"terrain.preset=tournament_3d"}));
}

}  // namespace
}  // namespace lrwalk::trial3d
