// Planar7: walkers of the 2D model stepped by outside torques, for the Gymnasium environments
// lrwalk/Planar7-v0 (one walker) and its vectorised variant (many walkers stepped in C++ on
// OpenMP threads with the GIL released). Each walker is a trial::Trial2dStepper: the same loop
// body as run_trial (the trial's fall rules, normal ends and accounting), with the controller
// replaced by the action.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "lrwalk/control/genotype.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/stepper.hpp"

namespace lrwalk::py {

namespace {

using model2d::Joint6;
using trial::kBias;
using model2d::kNumJoints;

// the observed channels: every input of the 2D layout but the bias
constexpr int kNumObs = kBias;

class Planar7Batch {
 public:
  Planar7Batch(const std::string& config, const std::vector<std::string>& overrides, int n,
               int frame_skip, double max_torque_Nm, int threads)
      : cfg_(trial::load_trial_config(config, overrides)),
        model_(model2d::make_model(cfg_.model)),
        params_(trial::trial_terrain_params(cfg_)),
        norm_(control::Normalisation::defaults(trial::sensor_layout())),
        frame_skip_(frame_skip),
        max_torque_Nm_(max_torque_Nm),
        threads_(threads > 0 ? threads : omp_get_max_threads()),
        walkers_(static_cast<std::size_t>(n)) {
    if (n < 1) throw std::invalid_argument("Planar7: need at least one walker");
    if (frame_skip < 1) throw std::invalid_argument("Planar7: frame_skip must be >= 1");
    if (!(max_torque_Nm > 0)) throw std::invalid_argument("Planar7: max_torque must be > 0");
  }

  Planar7Batch(const Planar7Batch&) = delete;
  Planar7Batch& operator=(const Planar7Batch&) = delete;

  int size() const { return static_cast<int>(walkers_.size()); }
  double dt_s() const { return cfg_.integrator.dt_s * frame_skip_; }
  double torque_budget_Nms() const { return cfg_.torque_budget_Nms; }
  double time_cap_s() const { return cfg_.time_cap_s; }

  // walker i on the terrain of stream {seed, index} (lrwalk eval's trial `index` of `seed`)
  void reset(int i, std::uint64_t seed, std::uint64_t index) {
    Walker& w = slot(i);
    w.stepper.reset();
    w.ground = std::make_unique<terrain::Profile>(
        trial::trial_terrain(params_, seed, static_cast<int>(index)));
    w.stepper = std::make_unique<trial::Trial2dStepper>(model_, *w.ground, cfg_);
    w.stepper->begin_step();
  }

  // one action per walker (n, 6), held for frame_skip integrator steps, for the walkers whose
  // mask element is not 0; walkers whose trial has ended are left as they are
  void step(nb::ndarray<const double, nb::shape<-1, kNumJoints>, nb::c_contig> actions,
            nb::ndarray<const std::uint8_t, nb::ndim<1>, nb::c_contig> mask) {
    if (actions.shape(0) != walkers_.size() || mask.shape(0) != walkers_.size())
      throw std::invalid_argument("Planar7.step: expected " + std::to_string(walkers_.size()) +
                                  " actions and mask elements, got " +
                                  std::to_string(actions.shape(0)) + " and " +
                                  std::to_string(mask.shape(0)));
    for (const Walker& w : walkers_)
      if (!w.stepper) throw std::invalid_argument("Planar7.step: reset every walker first");
    const double* a = actions.data();
    const std::uint8_t* on = mask.data();
    const int n = size();
    nb::gil_scoped_release release;
    std::exception_ptr failure;
#pragma omp parallel for schedule(static) num_threads(std::min(threads_, n))
    for (int i = 0; i < n; ++i) {
      if (!on[i]) continue;
      try {
        Joint6 tau;
        for (int j = 0; j < kNumJoints; ++j) {
          const double t = a[i * kNumJoints + j];
          // a NaN action is no torque, never a crash
          tau[j] = std::isfinite(t) ? std::clamp(t, -max_torque_Nm_, max_torque_Nm_) : 0.0;
        }
        trial::Trial2dStepper& s = *walkers_[static_cast<std::size_t>(i)].stepper;
        for (int k = 0; k < frame_skip_ && !s.ended(); ++k)
          if (s.advance(tau) == trial::EndReason::none) s.begin_step();
      } catch (...) {
#pragma omp critical(lrwalk_planar7_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
  }

  // the walkers' state: normalised sensor channels (n, 15), hip x (m), torque cost (N m s),
  // simulated time (s), end reason codes (0: going on), stance leg (0 left, 1 right)
  nb::dict state() const {
    const std::size_t n = walkers_.size();
    std::vector<double> obs, x, cost, t;
    std::vector<std::int8_t> reason;
    std::vector<std::uint8_t> stance;
    for (const Walker& w : walkers_) {
      if (!w.stepper) throw std::invalid_argument("Planar7: reset every walker first");
      const trial::Trial2dStepper& s = *w.stepper;
      for (int c = 0; c < kNumObs; ++c) {
        const auto ci = static_cast<std::size_t>(c);
        // Eq. 7, the controller's normalisation of its inputs
        obs.push_back(norm_.scale[ci] * s.raw_sensors()[ci] + norm_.shift[ci]);
      }
      x.push_back(s.state().q[model2d::kX]);
      cost.push_back(s.torque_cost_Nms());
      t.push_back(s.time_s());
      reason.push_back(static_cast<std::int8_t>(s.reason()));
      stance.push_back(static_cast<std::uint8_t>(s.roles().stance));
    }
    nb::dict d;
    d["obs"] = to_numpy(std::move(obs), {n, static_cast<std::size_t>(kNumObs)});
    d["hip_x_m"] = to_numpy(std::move(x), {n});
    d["torque_cost_Nms"] = to_numpy(std::move(cost), {n});
    d["t_s"] = to_numpy(std::move(t), {n});
    d["end_reason"] = to_numpy(std::move(reason), {n});
    d["stance"] = to_numpy(std::move(stance), {n});
    return d;
  }

  // walker i's generalised coordinates (9) and contact flags heel_l, toe_l, heel_r, toe_r
  nb::tuple pose(int i) const {
    const trial::Trial2dStepper& s = *walker(i).stepper;
    std::vector<double> q(s.state().q.data(), s.state().q.data() + model2d::kNumCoords);
    std::vector<std::uint8_t> touching;
    for (bool c : s.touching()) touching.push_back(c ? 1 : 0);
    const std::size_t nc = touching.size();
    return nb::make_tuple(to_numpy(std::move(q), {model2d::kNumCoords}),
                          to_numpy(std::move(touching), {nc}),
                          static_cast<int>(s.roles().stance));
  }

  // walker i's terrain: x of the first point (m), spacing (m), heights (m)
  nb::tuple terrain(int i) const {
    const terrain::Profile& g = *walker(i).ground;
    std::vector<double> h = g.heights_m();
    const std::size_t nh = h.size();
    return nb::make_tuple(g.x0_m(), g.dx_m(), to_numpy(std::move(h), {nh}));
  }

  trial::TrialOutcome outcome(int i) const { return walker(i).stepper->outcome(); }

 private:
  struct Walker {
    std::unique_ptr<terrain::Profile> ground;  // before the stepper, which refers to it
    std::unique_ptr<trial::Trial2dStepper> stepper;
  };
  Walker& slot(int i) {
    if (i < 0 || i >= size())
      throw std::out_of_range("Planar7: walker " + std::to_string(i) + " of " +
                              std::to_string(size()));
    return walkers_[static_cast<std::size_t>(i)];
  }
  const Walker& walker(int i) const {
    const Walker& w = const_cast<Planar7Batch*>(this)->slot(i);
    if (!w.stepper) throw std::invalid_argument("Planar7: reset walker " + std::to_string(i) + " first");
    return w;
  }

  trial::TrialConfig cfg_;
  model2d::Model2d model_;
  terrain::Terrain2dParams params_;
  control::Normalisation norm_;
  int frame_skip_;
  double max_torque_Nm_;
  int threads_;
  std::vector<Walker> walkers_;
};

}  // namespace

void bind_planar7(nb::module_& m) {
  m.def("planar7_observation_names", [] {
    const auto& inputs = trial::sensor_layout().inputs;
    return std::vector<std::string>(inputs.begin(), inputs.begin() + kNumObs);
  }, "The names of the observed channels (the 2D layout's inputs but the bias), in order.");
  nb::class_<Planar7Batch>(m, "Planar7Batch",
                           "n walkers of the 2D model driven by joint torques (the engine of "
                           "lrwalk.gym's environments).")
      .def(nb::init<const std::string&, const std::vector<std::string>&, int, int, double, int>(),
           nb::arg("config"), nb::arg("overrides"), nb::arg("n"), nb::arg("frame_skip"),
           nb::arg("max_torque"), nb::arg("threads"))
      .def_prop_ro("size", &Planar7Batch::size)
      .def_prop_ro("dt", &Planar7Batch::dt_s, "Time of one step (frame_skip integrator steps), s.")
      .def_prop_ro("torque_budget", &Planar7Batch::torque_budget_Nms, "C_tau, N m s.")
      .def_prop_ro("time_cap", &Planar7Batch::time_cap_s, "s.")
      .def("reset", &Planar7Batch::reset, nb::arg("i"), nb::arg("seed"), nb::arg("index"),
           "Walker i standing on the terrain of stream {seed, index}.")
      .def("step", &Planar7Batch::step, nb::arg("actions"), nb::arg("mask"),
           "One action (six joint torques, N m, clipped to +-max_torque) per walker, for the "
           "walkers whose mask element is not 0.")
      .def("state", &Planar7Batch::state, "Observations, hip x, torque cost, time, end reasons.")
      .def("pose", &Planar7Batch::pose, nb::arg("i"), "(q, contact flags, stance leg) of walker i.")
      .def("terrain", &Planar7Batch::terrain, nb::arg("i"), "(x0, dx, heights) of walker i's ground.")
      .def("outcome", [](const Planar7Batch& b, int i) { return outcome_columns({b.outcome(i)}); },
           nb::arg("i"), "The trial outcome of walker i so far (columns of length 1).");
}

}  // namespace lrwalk::py
