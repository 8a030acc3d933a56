#include "lrwalk/sim/simulation.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "lrwalk/core/io.hpp"
#include "lrwalk/model2d/energy.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"

namespace lrwalk::sim {

using namespace model2d;

namespace {

bool is_builtin_terrain(const std::string& kind) { return kind == "none" || kind == "flat"; }

// file:line of a key path for errors found after reading (e.g. "initial_state.q")
int line_of(const YamlDoc& doc, std::initializer_list<const char*> path) {
  YAML::Node n = doc.root;
  for (const char* k : path) {
    if (!n.IsMap() || !n[k].IsDefined()) return 0;
    n = n[k];
  }
  return detail::node_line(n);
}

}  // namespace

SimulationConfig load_simulation_config(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  YamlDoc doc = load_yaml_file(path);
  for (const auto& o : overrides) apply_override(doc, o);

  SimulationConfig cfg;
  // a model parameter file is read first; the config's own model.params then override it
  const YAML::Node model = doc.root["model"];
  if (model.IsMap() && model["file"].IsDefined() && model["file"].IsScalar() &&
      !model["file"].Scalar().empty()) {
    std::filesystem::path f = model["file"].Scalar();
    if (f.is_relative()) {
      const auto beside = std::filesystem::path(path).parent_path() / f;
      if (std::filesystem::exists(beside)) f = beside;
    }
    if (!std::filesystem::is_regular_file(f))
      fail_at_key(doc, "model.file", "a model parameter file (beside the config or from the "
                                     "working directory)",
                  "'" + model["file"].Scalar() + "', no such file");
    cfg.model.params = read_config<Human2dParams>(load_yaml_file(f.string()));
  }
  read_config_into(doc, cfg);

  // cross-field checks
  const auto& is = cfg.initial_state;
  if (is.pose && is.q)
    throw InputError(doc.file, line_of(doc, {"initial_state"}), "initial_state",
                     "either 'pose' or 'q' (and 'qd')", "both");
  if (!is.pose && !is.q)
    throw InputError(doc.file, line_of(doc, {"initial_state"}), "initial_state",
                     "'pose: standing' or explicit 'q' and 'qd' (9 values each)", "neither");
  if (is.qd && !is.q)
    throw InputError(doc.file, line_of(doc, {"initial_state", "qd"}), "initial_state.qd",
                     "'q' beside 'qd'", "'qd' alone");
  if (is.pose && cfg.terrain.kind == "none")
    throw InputError(doc.file, line_of(doc, {"terrain", "kind"}), "terrain.kind",
                     "a ground for 'pose: standing' (flat or a preset)", "'none'");
  if (const char* lim = inverted_joint_limit(cfg.model.params))
    throw InputError(doc.file, line_of(doc, {"model", "params", lim}),
                     std::string("model.params.") + lim, "min <= max", "min > max");
  if (cfg.duration_s / cfg.integrator.dt_s > 1e9)
    throw InputError(doc.file, line_of(doc, {"duration"}), "duration",
                     "at most 1e9 steps of integrator.dt", std::to_string(cfg.duration_s) + " s");
  if (!is_builtin_terrain(cfg.terrain.kind)) {
    try {
      (void)terrain::load_terrain_preset(cfg.terrain.kind);
    } catch (const InputError& e) {
      throw InputError(doc.file, line_of(doc, {"terrain", "kind"}), "terrain.kind",
                       "none, flat or a terrain preset", e.what());
    }
  }
  return cfg;
}

std::optional<terrain::Profile> make_ground(const TerrainConfig& c) {
  if (c.kind == "none") return std::nullopt;
  if (c.kind == "flat") return terrain::Profile::flat(0.0);
  terrain::Terrain2dParams p = terrain::load_terrain_preset(c.kind);
  if (c.length_m) p.length_m = *c.length_m;
  return terrain::profile_for_seed(p, c.seed);
}

State2d make_initial_state(const SimulationConfig& c, const Model2d& model,
                           const terrain::Profile* ground) {
  State2d s;
  if (c.initial_state.pose) {
    const double x = c.initial_state.hip_x_m;
    s = standing_state(model, x, ground ? ground->height(x) : 0.0);
  } else {
    for (int i = 0; i < kNumCoords; ++i) {
      s.q[i] = (*c.initial_state.q)[i];
      s.qd[i] = c.initial_state.qd ? (*c.initial_state.qd)[i] : 0.0;
    }
  }
  return s;
}

Joint6 pd_pose_torque(const ControllerConfig& c, const Joint6& target, const Vec9& q,
                      const Vec9& qd) {
  Joint6 tau;
  for (int j = 0; j < kNumJoints; ++j)
    tau[j] = c.kp_Nm_per_rad[j] * (target[j] - q[kHipL + j]) - c.kd_Nms_per_rad[j] * qd[kHipL + j];
  return tau;
}

SimulationSummary run_simulation(const SimulationConfig& c,
                                 const std::function<void(const Sample&)>& sink) {
  const Model2d model = make_model(c.model.params);
  const std::optional<terrain::Profile> ground_storage = make_ground(c.terrain);
  const terrain::Profile* ground = ground_storage ? &*ground_storage : nullptr;
  State2d s = make_initial_state(c, model, ground);

  Joint6 target = s.q.segment<kNumJoints>(kHipL);
  if (c.controller.target_rad)
    for (int j = 0; j < kNumJoints; ++j) target[j] = (*c.controller.target_rad)[j];
  auto controller = [&](const State2d& st) -> Joint6 {
    if (c.controller.kind == ControllerKind::pd_pose)
      return pd_pose_torque(c.controller, target, st.q, st.qd);
    return Joint6::Zero();
  };

  SimulationSummary sum;
  const auto energy = [&](const State2d& st) {
    const EnergyMomentum e = energy_momentum(model, st.q, st.qd);
    return std::pair{e.kinetic_J, e.potential_J};
  };
  const auto emit = [&](const State2d& st, const DynamicsEval& ev, const Joint6& tau) {
    if (!sink) return;
    const auto [ke, pe] = energy(st);
    sink(Sample{st, ev, tau, ke, pe});
  };
  {
    const auto [ke, pe] = energy(s);
    sum.energy_start_J = ke + pe;
  }

  const long long n_steps = std::llround(c.duration_s / c.integrator.dt_s);
  const auto t0 = std::chrono::steady_clock::now();
  DynamicsEval ev;
  State2d before;
  for (long long k = 0; k < n_steps; ++k) {
    const Joint6 tau = controller(s);
    before = s;
    const char* problem = nullptr;
    const StepStatus st = step(model, ground, s, tau, c.integrator, c.joint_limits, &ev, &problem);
    // the sample at the start of the step, with the forces that acted on it
    if (k % c.output.every == 0) emit(before, ev, tau);
    ++sum.steps;
    if (st == StepStatus::diverged) {
      sum.diverged = true;
      sum.problem = problem ? problem : "diverged";
      break;
    }
  }
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.end_time_s = s.t_s;
  sum.final_state = s;
  if (!sum.diverged) {
    // last sample: evaluate the forces at the final state without changing it
    const Joint6 tau = controller(s);
    DynamicsOptions opt;
    opt.joint_limits = c.joint_limits;
    auto contacts = s.contacts;
    evaluate_dynamics(model, ground, s.q, s.qd, tau, contacts, false, opt, ev);
    if (n_steps % c.output.every == 0) emit(s, ev, tau);
    for (int i = 0; i < kNumContactPoints; ++i) {
      sum.contacts_end[i] = ev.contacts[i].touching;
      sum.normal_force_end_N[i] = ev.contacts[i].normal_force_N;
    }
    const auto [ke, pe] = energy(s);
    sum.energy_end_J = ke + pe;
  }
  return sum;
}

std::string trajectory_csv_header() {
  CsvRow r;
  r.add("t");
  for (const char* n : kCoordNames) r.add(std::string("q_") + n);
  for (const char* n : kCoordNames) r.add(std::string("qd_") + n);
  for (const char* n : kContactNames) r.add(std::string("contact_") + n);
  for (const char* n : kContactNames) r.add(std::string("sliding_") + n);
  for (const char* n : kContactNames) {
    r.add(std::string("fx_") + n);
    r.add(std::string("fy_") + n);
  }
  for (const char* n : kJointNames) r.add(std::string("tau_") + n);
  for (const char* n : kJointNames) r.add(std::string("tau_limit_") + n);
  r.add("kinetic_J").add("potential_J").add("energy_J");
  return r.take();
}

std::string trajectory_csv_row(const Sample& s) {
  CsvRow r;
  r.add(s.state.t_s);
  for (int i = 0; i < kNumCoords; ++i) r.add(s.state.q[i]);
  for (int i = 0; i < kNumCoords; ++i) r.add(s.state.qd[i]);
  for (const auto& c : s.eval.contacts) r.add(c.touching ? 1 : 0);
  for (const auto& c : s.eval.contacts) r.add(c.sliding ? 1 : 0);
  for (const auto& c : s.eval.contacts) r.add(c.force_N.x()).add(c.force_N.y());
  for (int j = 0; j < kNumJoints; ++j) r.add(s.actuator_torque_Nm[j]);
  for (int j = 0; j < kNumJoints; ++j) r.add(s.eval.limit_torque_Nm[j]);
  r.add(s.kinetic_J).add(s.potential_J).add(s.kinetic_J + s.potential_J);
  return r.take();
}

}  // namespace lrwalk::sim
