// Time stepping of the 2D walker.
#pragma once

#include "lrwalk/model2d/dynamics.hpp"

namespace lrwalk::model2d {

/// The integration methods (docs/MODEL2D.md, "Integrators").
enum class IntegratorMethod {
  euler,                ///< explicit first-order Euler: q += dt qd(n), qd += dt qdd(n) (the paper's)
  semi_implicit_euler,  ///< symplectic Euler: qd += dt qdd(n), q += dt qd(n+1)
  rk4,                  ///< classical fourth-order Runge-Kutta (for validation)
};
constexpr auto enum_names(IntegratorMethod) {
  return std::array{std::pair{IntegratorMethod::euler, "euler"},
                    std::pair{IntegratorMethod::semi_implicit_euler, "semi_implicit_euler"},
                    std::pair{IntegratorMethod::rk4, "rk4"}};
}

/// How to step.
struct IntegratorConfig {
  IntegratorMethod method = IntegratorMethod::semi_implicit_euler;
  double dt_s = 2e-4;  ///< the paper's 0.2 ms
  /// Treat the contact dampers implicitly (euler and semi_implicit_euler only): removes the
  /// unstable foot-contact mode these steps have at dt = 0.2 ms.
  bool implicit_contact_damping = true;
  template <class V>
  void visit(V& v) {
    v("method", method);
    v("dt", dt_s, between(1e-7, 1e-2, "s"));
    v("implicit_contact_damping", implicit_contact_damping);
  }
};

/// Why a step failed.
enum class StepStatus { ok, diverged };

/// Advances state by one step of config.dt_s under constant actuator torques. The state after a
/// failed step is unspecified; `problem` (if given) receives a message. `eval` (if given) receives
/// the dynamics evaluated at the start of the step (contact forces, limit torques).
StepStatus step(const Model2d& model, const terrain::Profile* ground, State2d& state,
                const Joint6& actuator_torque_Nm, const IntegratorConfig& config,
                bool joint_limits, DynamicsEval* eval = nullptr, const char** problem = nullptr);

/// Bounds beyond which a state counts as diverged (besides NaN and inf).
inline constexpr double kMaxSpeed_mps = 100.0;
inline constexpr double kMaxAngularSpeed_radps = 1000.0;
inline constexpr double kMaxPosition_m = 1e6;

/// Returns nullptr if the state is sane, otherwise what is wrong with it.
const char* check_state(const State2d& state);

}  // namespace lrwalk::model2d
