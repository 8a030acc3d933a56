// step(): euler and semi_implicit_euler are the double instantiation of the template in
// integrator-inl.hpp (the batched step's too); rk4 (for validation) only here.
#include "lrwalk/model2d/integrator.hpp"

#include <hwy/highway.h>

#include <cmath>

#include "src/model2d/integrator-inl.hpp"

namespace lrwalk::model2d {

const char* check_state(const State2d& s) {
  // the common case in one cheap pass (the batched step's check)
  if (HWY_NAMESPACE::state_sane_t<double>(s)) return nullptr;
  // otherwise name the first problem
  for (int i = 0; i < kNumCoords; ++i)
    if (!std::isfinite(s.q[i]) || !std::isfinite(s.qd[i])) return "non-finite state (NaN or inf)";
  if (std::abs(s.q[kX]) > kMaxPosition_m || std::abs(s.q[kY]) > kMaxPosition_m)
    return "position beyond 1e6 m";
  if (std::abs(s.qd[kX]) > kMaxSpeed_mps || std::abs(s.qd[kY]) > kMaxSpeed_mps)
    return "hip speed beyond 100 m/s";
  for (int i = kTorso; i < kNumCoords; ++i)
    if (std::abs(s.qd[i]) > kMaxAngularSpeed_radps) return "joint rate beyond 1000 rad/s";
  return nullptr;
}

StepStatus step(const Model2d& model, const terrain::Profile* ground, State2d& s,
                const Joint6& tau, const IntegratorConfig& cfg, bool joint_limits,
                DynamicsEval* eval_out, const char** problem) {
  const double dt = cfg.dt_s;
  DynamicsOptions opt;
  opt.joint_limits = joint_limits;
  DynamicsEval local;
  DynamicsEval& ev = eval_out ? *eval_out : local;

  switch (cfg.method) {
    case IntegratorMethod::euler:
    case IntegratorMethod::semi_implicit_euler: {
      if (HWY_NAMESPACE::first_order_step_t<double>(model, ground, s, tau, cfg, joint_limits, ev))
        return StepStatus::ok;
      if (problem) *problem = check_state(s);
      return StepStatus::diverged;
    }
    case IntegratorMethod::rk4: {
      // contact anchors are committed at the first stage and held for the others; the inner
      // stages share one scratch evaluation
      DynamicsEval k;
      evaluate_dynamics(model, ground, s.q, s.qd, tau, s.contacts, true, opt, ev);
      const Vec9 q1 = s.q, v1 = s.qd, a1 = ev.qdd;
      const Vec9 q2 = q1 + 0.5 * dt * v1, v2 = v1 + 0.5 * dt * a1;
      evaluate_dynamics(model, ground, q2, v2, tau, s.contacts, false, opt, k);
      const Vec9 a2 = k.qdd;
      const Vec9 q3 = q1 + 0.5 * dt * v2, v3 = v1 + 0.5 * dt * a2;
      evaluate_dynamics(model, ground, q3, v3, tau, s.contacts, false, opt, k);
      const Vec9 a3 = k.qdd;
      const Vec9 q4 = q1 + dt * v3, v4 = v1 + dt * a3;
      evaluate_dynamics(model, ground, q4, v4, tau, s.contacts, false, opt, k);
      s.q = q1 + dt / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      s.qd = v1 + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + k.qdd);
      break;
    }
  }
  s.t_s += dt;
  if (const char* why = check_state(s)) {
    if (problem) *problem = why;
    return StepStatus::diverged;
  }
  return StepStatus::ok;
}

}  // namespace lrwalk::model2d
