// The linear reactive controller's arithmetic (Eqs. 3, 5-7; controller.hpp) as one template over
// the lane type (core/lanes.hpp): LinearReactiveController::compute (controller.cpp) is its double
// instantiation on one genotype's sparse rows, ControllerLanes (controller_lanes.cpp) its
// instantiation on Highway vectors, one genotype per lane, so each lane gets compute()'s bits.
// A Highway per-target header (core/hwy_lanes-inl.hpp).
//
// The parameters P give, as values of T (per lane) or its mask type:
//   scale(i), shift(i)        Eq. 7's normalisation of input i
//   blending(t)               whether W is still blended (gait initiation and t < t_init)
//   t_init()                  t_init (read where blending holds)
//   row_sum(n, x, blending, a) sum_i W(n, i) x(i) over network n's connected inputs in input
//                             order, W blended from W_init by a where blending holds (Eqs. 3, 5)
//   output_scale(), angle_output(), kp(n), kd(n)  (kp, kd read where angle_output holds)
#if defined(LRWALK_CONTROL_CONTROLLER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_CONTROL_CONTROLLER_INL_H_
#undef LRWALK_CONTROL_CONTROLLER_INL_H_
#else
#define LRWALK_CONTROL_CONTROLLER_INL_H_
#endif

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/layout.hpp"
#include "lrwalk/core/hwy_lanes-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::control::HWY_NAMESPACE {

using namespace lrwalk::core::HWY_NAMESPACE;  // NOLINT: the lane vocabulary

/// Role-ordered network outputs of layout l at time t for raw sensor values raw (layout order):
/// LinearReactiveController::compute in every lane.
template <class T, class P>
void controller_compute_t(const ChannelLayout& l, const P& p, T t, const T* raw, T* torque) {
  // Eq. 7, once per input
  T x[LinearReactiveController::kMaxInputs];
  const int ni = l.num_inputs();
  for (int i = 0; i < ni; ++i) x[i] = p.scale(i) * raw[i] + p.shift(i);
  // Eq. 3: blend factor from W_init (a = 0) to W_walk (a = 1)
  const auto blending = p.blending(t);
  const T a = select(blending, t / p.t_init(), T(1.0));
  const auto angle = p.angle_output();
  for (int n = 0; n < l.num_networks(); ++n) {
    // Eq. 5, in N m (torque) or rad (angle) per unit of network output
    T sum = p.row_sum(n, x, blending, a) * p.output_scale();
    if (any_lane(angle)) {
      // Figure 3b: the sum is a desired angle; PD on the local angle, reference velocity 0
      const double sgn = l.drive_sign[n];
      const T pd = sgn * (p.kp(n) * (sum - raw[l.local_angle[n]]) - p.kd(n) * raw[l.local_rate[n]]);
      sum = select(angle, pd, sum);
    }
    torque[n] = sum;
  }
  // Eq. 6: isolate the upper body from the swing-hip actuator
  for (const auto& [target, source] : l.isolated) torque[target] = torque[target] - torque[source];
}

}  // namespace lrwalk::control::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
