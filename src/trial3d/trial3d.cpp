#include "lrwalk/trial3d/trial3d.hpp"

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "lrwalk/core/io.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/walker_runner.hpp"
#include "lrwalk/trial/fall_cause.hpp"
#include "lrwalk/trial3d/sensors.hpp"

namespace lrwalk::trial3d {

using model3d::Readout;
using trial::EndReason;
using trial::TrialOutcome;

namespace {

// the seven actuated joint angles of a readout, in model3d::Actuator order
model3d::Torque7 actuated_angles(const Readout& r) {
  return {r.hip_add, r.hip[0], r.knee[0], r.ankle[0], r.hip[1], r.knee[1], r.ankle[1]};
}

bool foot_down(const Readout& r, int leg) {
  return r.touching[static_cast<std::size_t>(2 * leg)] ||
         r.touching[static_cast<std::size_t>(2 * leg + 1)];
}

}  // namespace

// ---- configuration ------------------------------------------------------------------------------

void check_trial3d_config(const Trial3dConfig& c, const YamlDoc& doc, const std::string& prefix) {
  trial::check_trial_rules(
      c, c.model.dt_s, "model.dt", doc, prefix,
      [&](const std::string& preset) { (void)trial_terrain_params(c, preset); },
      "a heightfield preset (slightly_rough, rough_max, tournament_3d) or file");
}

Trial3dConfig load_trial3d_config(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  return trial::load_trial_config_file<Trial3dConfig>(path, overrides,
                                                      "<built-in 3D trial defaults>",
                                                      check_trial3d_config);
}

terrain::Terrain3dParams trial_terrain_params(const Trial3dConfig& c, const std::string& preset) {
  return trial::with_terrain_length(terrain::load_heightfield_preset(preset), c.terrain);
}

// ---- kinematics output --------------------------------------------------------------------------

namespace {
constexpr const char* kBodyNames[model3d::kNumBodies] = {
    "torso", "hiplink_l", "hiplink_r", "thigh_l", "thigh_r", "shank_l", "shank_r", "foot_l", "foot_r"};
constexpr const char* kActuatorNames[model3d::kNumActuators] = {
    "hip_add", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"};
}  // namespace

Kinematics3dCsvWriter::Kinematics3dCsvWriter(std::ostream& out, int every)
    : Kinematics3dSink(every), out_(out) {
  out_ << header();
}

std::string Kinematics3dCsvWriter::header() {
  CsvRow r;
  r.add("t").add("hip_x").add("hip_y").add("hip_z").add("com_x").add("com_y").add("com_z");
  r.add("torso_pitch").add("torso_roll").add("torso_yaw").add("hip_add");
  for (const char* side : {"l", "r"})
    for (const char* j : {"hip", "knee", "ankle", "ankle_roll"}) r.add(std::string(j) + "_" + side);
  r.add("heel_l").add("toe_l").add("heel_r").add("toe_r").add("stance").add("double_stance");
  for (const char* n : kActuatorNames) r.add(std::string("tau_") + n);
  r.add("torque_cost");
  for (const char* b : kBodyNames)
    for (const char* c : {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"}) r.add(std::string(b) + c);
  return r.take();
}

void Kinematics3dCsvWriter::record(const Kinematics3dSample& s) {
  const Readout& o = s.readout;
  CsvRow r;
  r.add(o.t_s);
  for (int k = 0; k < 3; ++k) r.add(o.hip_position[k]);
  for (int k = 0; k < 3; ++k) r.add(o.com[k]);
  r.add(o.torso_pitch).add(o.torso_roll).add(o.torso_yaw).add(o.hip_add);
  for (int leg = 0; leg < 2; ++leg) r.add(o.hip[leg]).add(o.knee[leg]).add(o.ankle[leg]).add(o.ankle_roll[leg]);
  for (bool t : o.touching) r.add(t ? 1 : 0);
  r.add(static_cast<int>(s.roles.stance)).add(s.roles.double_stance ? 1 : 0);
  for (double t : s.torque_Nm) r.add(t);
  r.add(s.torque_cost_Nms);
  for (int b = 0; b < model3d::kNumBodies; ++b) {
    for (int k = 0; k < 3; ++k) r.add(s.body_position[b][k]);
    for (int k = 0; k < 4; ++k) r.add(s.body_quaternion[b][k]);
  }
  out_ << r.take();
}

// ---- the trial ----------------------------------------------------------------------------------

TrialOutcome run_trial3d(const control::LinearReactiveController& controller,
                         const terrain::Heightfield& ground, const Trial3dConfig& cfg,
                         Kinematics3dSink* sink) {
  const control::ChannelLayout& layout = controller.genotype().layout;
  if (layout.num_inputs() != kNumInputs3d || layout.num_networks() != kNumNetworks3d)
    throw std::invalid_argument("run_trial3d: the controller's layout is not the 3D layout (" +
                                std::to_string(layout.num_inputs()) + " inputs, " +
                                std::to_string(layout.num_networks()) + " networks)");
  model3d::ode_thread_init();
  const double dt = cfg.model.dt_s;
  const double inv_dt = 1.0 / dt;
  const long long max_steps = cfg.max_steps(dt);
  const Fall3dConfig& fall = cfg.fall;
  model3d::FlameWorld world(cfg.model, ground, cfg.start.pose);
  const Readout& r = world.readout();
  const double x0 = r.hip_position.x();
  const double x_terrain_end = ground.x_max_m() - kTerrainEndMargin_m;

  trial::TrialAccounting acc;
  trial::GaitAccounting gait;
  trial::StallMonitor stall(cfg.stall, dt, x0);
  trial::FallCauseMonitor fall_cause(r.hip_position.z());
  control::Leg stance = cfg.start.pose.left_stance ? control::Leg::left : control::Leg::right;
  std::array<double, kNumInputs3d> raw{};
  std::array<double, kNumNetworks3d> tau_net{};
  std::array<model3d::Vec3, model3d::kNumBodies> body_x;
  std::array<Eigen::Vector4d, model3d::kNumBodies> body_q;
  const int sink_every = sink ? sink->every() : 1;
  int to_sample = 0;
  EndReason reason = EndReason::none;
  double end_x = x0, end_t = 0.0;
  double flight_s = 0.0;  // time since the last step with a foot on the ground

  model3d::Torque7 angle_before = actuated_angles(r);  // the actuated angles at the step's start
  for (long long k = 0;; ++k) {
    // roles from the contacts of the last step; for the first two steps the start pose's stance
    // foot is the one on the ground (it starts with its sole exactly on the terrain, at zero
    // depth, so its first contact exists only after step 0)
    const bool start = k <= 1;
    const bool left = start ? cfg.start.pose.left_stance : foot_down(r, 0);
    const bool right = start ? !cfg.start.pose.left_stance : foot_down(r, 1);
    const control::Roles roles = control::assign_roles(
        left, right, r.ankle_position[0].x(), r.ankle_position[1].x(), stance,
        cfg.double_stance_roles);
    flight_s = roles.flight ? flight_s + dt : 0.0;
    if (roles.flight && flight_s > fall.max_flight_s) {
      reason = EndReason::flight;
      break;
    }
    stance = roles.stance;

    // sense -> control -> actuate
    sense(r, roles, raw);
    controller.compute(r.t_s, raw, tau_net);
    const model3d::Torque7 tau = joint_torques(tau_net, roles);
    if (sink && to_sample-- == 0) {
      to_sample = sink_every - 1;
      world.body_poses(body_x, body_q);
      sink->record(Kinematics3dSample{r, roles, tau, acc.torque_cost_Nms, body_x, body_q});
    }

    // step
    const double t_before = r.t_s;
    const double ankle_x_l = r.ankle_position[0].x(), ankle_x_r = r.ankle_position[1].x();
    const double x_before = r.hip_position.x();
    if (world.step(tau) == model3d::StepStatus::diverged) {
      reason = EndReason::diverged;
      end_x = x_before;
      end_t = t_before;
      break;
    }

    // account: torque cost and positive work of the step's constant torques
    const model3d::Torque7 angle_after = actuated_angles(r);
    model3d::Torque7 rate;
    for (int j = 0; j < model3d::kNumActuators; ++j)
      rate[j] = (angle_after[j] - angle_before[j]) * inv_dt;
    angle_before = angle_after;
    acc.add_step(tau, rate, dt);
    gait.add_step(t_before, dt, foot_down(r, 0), foot_down(r, 1), ankle_x_l, ankle_x_r);
    fall_cause.after_step({r.t_s, dt, {foot_down(r, 0), foot_down(r, 1)}, roles.stance, r.knee,
                           {r.ankle_position[0].x(), r.ankle_position[1].x()}, r.hip_position.z()});

    end_x = r.hip_position.x();
    end_t = r.t_s;
    // falls: hip low, torso pitch, toppling sideways, body in the ground
    const double hip_over_ground =
        r.hip_position.z() - ground.height(r.hip_position.x(), r.hip_position.y());
    if (hip_over_ground < fall.min_hip_height_m) {
      reason = EndReason::hip_low;
      break;
    }
    if (std::abs(r.torso_pitch) > fall.max_torso_pitch_rad) {
      reason = EndReason::torso_angle;
      break;
    }
    if (std::abs(r.torso_roll) > fall.max_torso_roll_rad) {
      reason = EndReason::torso_roll;
      break;
    }
    if (fall.body_contact && r.body_clearance_m < 0.0) {
      reason = EndReason::body_contact;
      break;
    }
    // normal ends: budget spent, time cap, no progress, the end of the terrain
    reason = normal_end(acc, cfg.torque_budget_Nms, k, max_steps, stall, end_x);
    if (reason == EndReason::none && end_x >= x_terrain_end) reason = EndReason::terrain_end;
    if (reason != EndReason::none) break;
  }

  TrialOutcome out = trial::trial_outcome(reason, end_x - x0, end_t, acc, gait,
                                          world.total_mass_kg() * cfg.model.gravity_mps2);
  out.fall_cause = fall_cause.cause(reason);
  out.stance_phases = fall_cause.stance_phases();
  out.stance_breaks = fall_cause.stance_breaks();
  out.swing_scuffs = fall_cause.swing_scuffs();
  return out;
}

// ---- the runner ---------------------------------------------------------------------------------

namespace {

// the 3D walker's terrains for the runner template: heightfields (terrain/generate3d.hpp)
struct Flame {
  using Config = Trial3dConfig;
  using TerrainParams = terrain::Terrain3dParams;
  using Ground = terrain::Heightfield;
  static TerrainParams terrain_params(const Config& c, const std::string& preset) {
    return trial_terrain_params(c, preset);
  }
  static Ground generate(TerrainParams p, double roughness, Rng& rng) {
    p.scale *= roughness;
    return terrain::generate_heightfield(p, rng);
  }
  static const control::ChannelLayout& layout() { return sensor_layout(); }
};

class Trial3dRunner final : public trial::WalkerRunner<Flame> {
 public:
  using WalkerRunner::WalkerRunner;
  TrialOutcome run(const trial::EvalTask& t) const override {
    const terrain::Heightfield ground = task_ground(t);
    const control::LinearReactiveController controller(*t.genotype);
    return run_trial3d(controller, ground, task_config(t));
  }
  void prepare_thread() const override { model3d::ode_thread_init(); }
};

}  // namespace

terrain::Heightfield task_heightfield(const Trial3dConfig& config, const std::string& preset,
                                      const trial::EvalTask& task) {
  return trial::task_ground<Flame>(trial_terrain_params(config, preset), task);
}

std::shared_ptr<const trial::TrialRunner> make_trial3d_runner(
    const Trial3dConfig& config, const std::vector<std::string>& extra) {
  return std::make_shared<Trial3dRunner>(config, extra);
}

}  // namespace lrwalk::trial3d
