// One trial with its kinematics as numpy arrays (for plots in notebooks): the trial `lrwalk
// eval --kinematics` records, run by trial3d::run_eval_task with a sink that keeps the samples.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <string>

#include "bindings.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/trial3d/eval_trial.hpp"

namespace lrwalk::py {

namespace {

// appends the n values of a fixed-size container
template <class C>
void append(std::vector<double>& v, const C& c, int n) {
  for (int i = 0; i < n; ++i) v.push_back(c[i]);
}


class Sink2d final : public trial::KinematicsSink {
 public:
  explicit Sink2d(int every) : trial::KinematicsSink(every) {}
  void record(const trial::KinematicsSample& s) override {
    t.push_back(s.t_s);
    append(q, s.q, model2d::kNumCoords);
    append(qd, s.qd, model2d::kNumCoords);
    for (bool b : s.touching) touching.push_back(b ? 1 : 0);
    stance.push_back(static_cast<std::uint8_t>(s.roles.stance));
    double_stance.push_back(s.roles.double_stance ? 1 : 0);
    append(torque, s.torque_Nm, model2d::kNumJoints);
    torque_cost.push_back(s.torque_cost_Nms);
  }
  nb::dict take() {
    const std::size_t n = t.size();
    nb::dict d;
    d["t_s"] = to_numpy(std::move(t), {n});
    d["q"] = to_numpy(std::move(q), {n, model2d::kNumCoords});
    d["qd"] = to_numpy(std::move(qd), {n, model2d::kNumCoords});
    d["touching"] = to_numpy(std::move(touching), {n, 4});
    d["stance"] = to_numpy(std::move(stance), {n});
    d["double_stance"] = to_numpy(std::move(double_stance), {n});
    d["torque_Nm"] = to_numpy(std::move(torque), {n, model2d::kNumJoints});
    d["torque_cost_Nms"] = to_numpy(std::move(torque_cost), {n});
    return d;
  }

 private:
  std::vector<double> t, q, qd, torque, torque_cost;
  std::vector<std::uint8_t> touching, stance, double_stance;
};

class Sink3d final : public trial3d::Kinematics3dSink {
 public:
  explicit Sink3d(int every) : trial3d::Kinematics3dSink(every) {}
  void record(const trial3d::Kinematics3dSample& s) override {
    const model3d::Readout& r = s.readout;
    t.push_back(r.t_s);
    append(hip, r.hip_position, 3);
    append(com, r.com, 3);
    torso.insert(torso.end(), {r.torso_pitch, r.torso_roll, r.torso_yaw});
    for (bool b : r.touching) touching.push_back(b ? 1 : 0);
    stance.push_back(static_cast<std::uint8_t>(s.roles.stance));
    double_stance.push_back(s.roles.double_stance ? 1 : 0);
    append(torque, s.torque_Nm, model3d::kNumActuators);
    torque_cost.push_back(s.torque_cost_Nms);
    for (int b = 0; b < model3d::kNumBodies; ++b) {
      append(body_position, s.body_position[b], 3);
      append(body_quaternion, s.body_quaternion[b], 4);
    }
  }
  nb::dict take() {
    const std::size_t n = t.size(), nb_ = model3d::kNumBodies;
    nb::dict d;
    d["t_s"] = to_numpy(std::move(t), {n});
    d["hip_position_m"] = to_numpy(std::move(hip), {n, 3});
    d["com_m"] = to_numpy(std::move(com), {n, 3});
    d["torso_pitch_roll_yaw_rad"] = to_numpy(std::move(torso), {n, 3});
    d["touching"] = to_numpy(std::move(touching), {n, 4});
    d["stance"] = to_numpy(std::move(stance), {n});
    d["double_stance"] = to_numpy(std::move(double_stance), {n});
    d["torque_Nm"] = to_numpy(std::move(torque), {n, model3d::kNumActuators});
    d["torque_cost_Nms"] = to_numpy(std::move(torque_cost), {n});
    d["body_position_m"] = to_numpy(std::move(body_position), {n, nb_, 3});
    d["body_quaternion"] = to_numpy(std::move(body_quaternion), {n, nb_, 4});
    return d;
  }

 private:
  std::vector<double> t, hip, com, torso, torque, torque_cost, body_position, body_quaternion;
  std::vector<std::uint8_t> touching, stance, double_stance;
};

}  // namespace

void bind_simulate(nb::module_& m) {
  m.def("simulate",
        [](const control::Genotype& genotype, std::uint64_t seed, std::uint64_t trial_index,
           const std::string& config, const std::vector<std::string>& overrides, int every) {
          if (every < 1) throw std::invalid_argument("simulate: every must be >= 1");
          const trial3d::EvalTrial et =
              trial3d::load_eval_trial(genotype.layout.model, config, overrides);
          const trial::EvalTask task = trial3d::eval_task(et, genotype, seed, trial_index);
          Sink2d sink2d(every);
          Sink3d sink3d(every);
          trial::TrialOutcome outcome;
          {
            nb::gil_scoped_release release;
            outcome = trial3d::run_eval_task(et, task, &sink2d, &sink3d);
          }
          nb::dict kin = et.model == "3d" ? sink3d.take() : sink2d.take();
          return nb::make_tuple(outcome_columns({outcome}), kin);
        },
        nb::arg("genotype"), nb::arg("seed"), nb::arg("trial"), nb::arg("config"),
        nb::arg("overrides"), nb::arg("every"),
        "Trial `trial` of run `seed` (as `lrwalk eval --kinematics-trial`), recording every "
        "every-th step. Returns (outcome columns of length 1, kinematics dict of arrays).");
}

}  // namespace lrwalk::py
