// One step of the first-order integrators (integrator.hpp) and the divergence check as one
// template over the lane type (core/lanes.hpp): step() (integrator.cpp) is the double
// instantiation, the batched step (batch.cpp) the instantiation on Highway vectors.
// A Highway per-target header (core/hwy_lanes-inl.hpp).
#if defined(LRWALK_MODEL2D_INTEGRATOR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_MODEL2D_INTEGRATOR_INL_H_
#undef LRWALK_MODEL2D_INTEGRATOR_INL_H_
#else
#define LRWALK_MODEL2D_INTEGRATOR_INL_H_
#endif

#include "lrwalk/model2d/integrator.hpp"
#include "src/model2d/dynamics-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::model2d::HWY_NAMESPACE {

/// Whether the state is sane in every lane (check_state's bounds; false for NaN and inf).
template <class T, class State>
MaskOf<T> state_sane_t(const State& s) {
  // x * 0 is 0 for a finite x and NaN otherwise: the sum is 0 exactly when all are finite
  T non_finite = s.q[0] * 0.0;
  for (int i = 1; i < kNumCoords; ++i) non_finite = non_finite + s.q[i] * 0.0;
  for (int i = 0; i < kNumCoords; ++i) non_finite = non_finite + s.qd[i] * 0.0;
  MaskOf<T> sane = non_finite == 0.0 && abs(s.q[kX]) <= kMaxPosition_m &&
                   abs(s.q[kY]) <= kMaxPosition_m && abs(s.qd[kX]) <= kMaxSpeed_mps &&
                   abs(s.qd[kY]) <= kMaxSpeed_mps;
  for (int i = kTorso; i < kNumCoords; ++i) sane = sane && abs(s.qd[i]) <= kMaxAngularSpeed_radps;
  return sane;
}

/// One step of cfg.method (euler or semi_implicit_euler; not rk4) in every lane: the dynamics at
/// the start of the step (into ev), then q and qd. Returns state_sane_t of the new state.
template <class T, class Ground, class State, class Torques, class Eval>
MaskOf<T> first_order_step_t(const Model2d& model, const Ground* ground, State& s,
                             const Torques& tau, const IntegratorConfig& cfg, bool joint_limits,
                             Eval& ev) {
  const double dt = cfg.dt_s;
  DynamicsOptions opt;
  opt.joint_limits = joint_limits;
  opt.implicit_damping_dt_s = cfg.implicit_contact_damping ? dt : 0.0;
  evaluate_dynamics_t<T>(model, ground, s.q, s.qd, tau, s.contacts, true, opt, ev);
  if (cfg.method == IntegratorMethod::euler) {
    for (int i = 0; i < kNumCoords; ++i) s.q[i] = s.q[i] + dt * s.qd[i];
    for (int i = 0; i < kNumCoords; ++i) s.qd[i] = s.qd[i] + dt * ev.qdd[i];
  } else {
    for (int i = 0; i < kNumCoords; ++i) s.qd[i] = s.qd[i] + dt * ev.qdd[i];
    for (int i = 0; i < kNumCoords; ++i) s.q[i] = s.q[i] + dt * s.qd[i];
  }
  s.t_s = s.t_s + dt;
  return state_sane_t<T>(s);
}

}  // namespace lrwalk::model2d::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
