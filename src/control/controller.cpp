#include "lrwalk/control/controller.hpp"

#include <array>
#include <stdexcept>

namespace lrwalk::control {

LinearReactiveController::LinearReactiveController(const Genotype& genotype) : g_(genotype) {
  g_.check();
  const auto& l = g_.layout;
  if (l.num_inputs() > kMaxInputs)
    throw std::invalid_argument("controller: more than kMaxInputs sensor channels");
  rows_.resize(l.num_networks());
  for (int n = 0; n < l.num_networks(); ++n)
    for (int i = 0; i < l.num_inputs(); ++i)
      if (g_.mask(n, i)) {
        rows_[n].input.push_back(i);
        rows_[n].walk.push_back(g_.w_walk(n, i));
        rows_[n].init.push_back(g_.gait_initiation ? g_.w_init(n, i) : g_.w_walk(n, i));
      }
}

WeightMatrix LinearReactiveController::weights_at(double t_s) const {
  if (!g_.gait_initiation || t_s >= g_.t_init_s) return g_.w_walk;
  const double a = t_s / g_.t_init_s;
  return (1.0 - a) * g_.w_init + a * g_.w_walk;
}

void LinearReactiveController::compute(double t_s, std::span<const double> raw,
                                       std::span<double> torque) const {
  const auto& l = g_.layout;
  const auto& nz = g_.normalisation;
  // Eq. 7, once per input
  std::array<double, kMaxInputs> x;
  const int ni = l.num_inputs();
  for (int i = 0; i < ni; ++i) x[i] = nz.scale[i] * raw[i] + nz.shift[i];
  // Eq. 3: blend factor from W_init (a = 0) to W_walk (a = 1)
  const bool blending = g_.gait_initiation && t_s < g_.t_init_s;
  const double a = blending ? t_s / g_.t_init_s : 1.0;
  for (int n = 0; n < l.num_networks(); ++n) {
    const Row& row = rows_[n];
    double sum = 0.0;
    const std::size_t k_end = row.input.size();
    if (blending) {
      for (std::size_t k = 0; k < k_end; ++k)
        sum += ((1.0 - a) * row.init[k] + a * row.walk[k]) * x[row.input[k]];  // Eq. 5
    } else {
      for (std::size_t k = 0; k < k_end; ++k) sum += row.walk[k] * x[row.input[k]];  // Eq. 5
    }
    sum *= g_.output_scale;  // N m (torque) or rad (angle) per unit of network output
    if (g_.output == OutputMode::angle) {
      // Figure 3b: the sum is a desired angle; PD on the local angle, reference velocity 0
      const double sgn = l.drive_sign[n];
      sum = sgn * (g_.kp[n] * (sum - raw[l.local_angle[n]]) - g_.kd[n] * raw[l.local_rate[n]]);
    }
    torque[n] = sum;
  }
  // Eq. 6: isolate the upper body from the swing-hip actuator
  for (const auto& [target, source] : l.isolated) torque[target] -= torque[source];
}

}  // namespace lrwalk::control
