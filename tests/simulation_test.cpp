// lrwalk simulate: static stance, the shipped configs, config errors through the real binary.
#include "lrwalk/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lrwalk/model2d/energy.hpp"
#include "lrwalk_binary.hpp"

namespace lrwalk::sim {
namespace {

namespace fs = std::filesystem;
const std::string kSource = LRWALK_SOURCE_DIR;

SimulationConfig standing_config(double duration_s) {
  SimulationConfig c;
  c.terrain.kind = "flat";
  c.controller.kind = ControllerKind::pd_pose;
  c.initial_state.pose = Pose::standing;
  c.duration_s = duration_s;
  return c;
}

TEST(StaticStance, GroundCarriesTheWeightWithoutSliding) {
  // the default PD pose controller holding the standing pose on flat ground for 8 s
  const SimulationConfig c = standing_config(8.0);
  const model2d::Model2d model = model2d::make_model(c.model.params);
  const double weight = model.total_mass_kg * model.params.gravity_mps2;
  std::vector<std::array<double, 4>> point_x;
  double fy_sum = 0.0, fy_worst = 0.0, rate_worst = 0.0;
  int samples = 0;
  bool any_sliding = false;
  SimulationSummary s = run_simulation(c, [&](const Sample& smp) {
    if (smp.state.t_s < 6.0) return;  // let it settle, then watch the last 2 s
    double fy = 0.0;
    for (const auto& cp : smp.eval.contacts) {
      fy += cp.force_N.y();
      any_sliding = any_sliding || cp.sliding;
    }
    fy_sum += fy;
    ++samples;
    fy_worst = std::max(fy_worst, std::abs(fy / weight - 1.0));
    rate_worst = std::max(rate_worst, smp.state.qd.cwiseAbs().maxCoeff());
    point_x.push_back({smp.eval.contacts[0].position_m.x(), smp.eval.contacts[1].position_m.x(),
                       smp.eval.contacts[2].position_m.x(), smp.eval.contacts[3].position_m.x()});
  });
  ASSERT_FALSE(s.diverged) << s.problem;
  EXPECT_NEAR(model.total_mass_kg, 70.06, 1e-12);
  EXPECT_NEAR(fy_sum / samples / weight, 1.0, 0.005);  // the paper's 70.06 kg * g, within 0.5%
  EXPECT_LT(fy_worst, 0.005);
  EXPECT_FALSE(any_sliding);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(s.contacts_end[i]) << i;
  // no heel or toe moves horizontally by more than 0.1 mm over the last 2 s
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(point_x.back()[i], point_x.front()[i], 1e-4) << i;
  // settled: what is left is a slow sway of a few mrad/s
  EXPECT_LT(rate_worst, 0.05);
}

TEST(StaticStance, SameResultOnEveryRun) {
  const SimulationConfig c = standing_config(0.5);
  const auto a = run_simulation(c, nullptr);
  const auto b = run_simulation(c, nullptr);
  for (int i = 0; i < model2d::kNumCoords; ++i) {
    EXPECT_EQ(a.final_state.q[i], b.final_state.q[i]);
    EXPECT_EQ(a.final_state.qd[i], b.final_state.qd[i]);
  }
}

TEST(ModelFile, ShippedHuman2dEqualsBuiltInDefaults) {
  const auto from_file =
      read_config<model2d::Human2dParams>(load_yaml_file(kSource + "/configs/models/human2d.yaml"));
  EXPECT_EQ(write_config(from_file), write_config(model2d::Human2dParams{}));
}

TEST(SimulationConfig, ShippedConfigsLoad) {
  for (const auto& e : fs::directory_iterator(kSource + "/configs/simulate")) {
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_simulation_config(e.path().string()));
  }
}

TEST(SimulationConfig, OverridesReachEveryKey) {
  const auto c = load_simulation_config(kSource + "/configs/simulate/free_flight.yaml",
                                        {"integrator.dt=5e-5", "model.params.thigh.mass=8",
                                         "initial_state.q=[0,1,0,0,0,0,0,0,0]", "duration=0.1"});
  EXPECT_EQ(c.integrator.dt_s, 5e-5);
  EXPECT_EQ(c.model.params.thigh.mass_kg, 8.0);
  EXPECT_EQ((*c.initial_state.q)[1], 1.0);
  EXPECT_EQ(c.duration_s, 0.1);
}

// ---- the command line, end to end ---------------------------------------------------------

using test_util::run_lrwalk;

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lrwalk_sim_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(SimulateCli, TheIssueExampleRunsAndWritesTheTrajectory) {
  const std::string out = (dir_ / "traj.csv").string();
  const auto r = run_lrwalk("simulate " + kSource + "/configs/simulate/free_flight.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("completed"), std::string::npos) << r.output;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,q_x,q_y,q_torso,q_hip_l,q_knee_l,q_ankle_l,q_hip_r,q_knee_r,q_ankle_r,"
                         "qd_x,qd_y,qd_torso,qd_hip_l,qd_knee_l,qd_ankle_l,qd_hip_r,qd_knee_r,"
                         "qd_ankle_r",
                         0),
            0u)
      << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 5001);  // 0.5 s at 1e-4 s, both ends
  EXPECT_TRUE(fs::exists(out + ".config.yaml"));
}

struct BadCase {
  const char* name;
  const char* yaml;
  const char* set;  // extra --set, or ""
  const char* expect;  // substrings that must appear in the message
  const char* expect2;
};

class SimulateBadInput : public SimulateCli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(SimulateBadInput, ClearErrorExitCode2AndNoOutput) {
  const BadCase& b = GetParam();
  const std::string cfg = write("bad.yaml", b.yaml);
  const std::string out = (dir_ / "never.csv").string();
  std::string args = "simulate " + cfg + " --out " + out;
  if (*b.set) args += std::string(" --set ") + b.set;
  const auto r = run_lrwalk(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(b.expect), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b.expect2), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find("never.csv"), std::string::npos) << e.path();
}

const char* kGood =
    "terrain: {kind: flat}\ninitial_state: {pose: standing}\nduration: 0.01\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulateBadInput,
    ::testing::Values(
        BadCase{"unknown_key", "terrain: {kind: flat}\ninitial_state: {pose: standing}\ndurationn: 1\n",
                "", "bad.yaml:3", "unknown key 'durationn'"},
        BadCase{"wrong_type", "terrain: {kind: flat}\ninitial_state: {pose: standing}\nintegrator:\n  dt: soon\n",
                "", "bad.yaml:4", "integrator.dt"},
        BadCase{"out_of_range", "terrain: {kind: flat}\ninitial_state: {pose: standing}\nduration: -1\n",
                "", "duration", "> 0 s"},
        BadCase{"short_q", "terrain: {kind: none}\ninitial_state:\n  q: [1, 2, 3]\n", "",
                "initial_state.q", "a list of 9 values"},
        BadCase{"bad_enum", "terrain: {kind: flat}\ninitial_state: {pose: sitting}\n", "",
                "initial_state.pose", "standing"},
        BadCase{"no_initial_state", "terrain: {kind: flat}\n", "", "initial_state", "neither"},
        BadCase{"unknown_terrain", "terrain: {kind: moon}\ninitial_state: {pose: standing}\n", "",
                "terrain.kind", "moon"},
        BadCase{"bad_override", kGood, "integrator.method=leapfrog", "--set integrator.method",
                "rk4"},
        BadCase{"yaml_syntax", "terrain: {kind: flat\ninitial_state: 3\n", "", "bad.yaml",
                "valid YAML"},
        BadCase{"model_param", "model: {params: {thigh: {mass: -7}}}\nterrain: {kind: flat}\n"
                               "initial_state: {pose: standing}\n",
                "", "model.params.thigh.mass", "> 0 kg"}),
    [](const auto& tc) { return std::string(tc.param.name); });

TEST_F(SimulateCli, MissingConfigFileIsExitCode2) {
  const auto r = run_lrwalk("simulate " + (dir_ / "nope.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace lrwalk::sim
