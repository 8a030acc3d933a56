#include "lrwalk/control/controller.hpp"

namespace lrwalk::control {

LinearReactiveController::LinearReactiveController(const Genotype& genotype) : g_(genotype) {
  g_.check();
  const auto& l = g_.layout;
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
  // Eq. 3: blend factor from W_init (a = 0) to W_walk (a = 1)
  const bool blending = g_.gait_initiation && t_s < g_.t_init_s;
  const double a = blending ? t_s / g_.t_init_s : 1.0;
  for (int n = 0; n < l.num_networks(); ++n) {
    const Row& row = rows_[n];
    double sum = 0.0;
    for (std::size_t k = 0; k < row.input.size(); ++k) {
      const int i = row.input[k];
      const double x = nz.scale[i] * raw[i] + nz.shift[i];  // Eq. 7
      const double w = blending ? (1.0 - a) * row.init[k] + a * row.walk[k] : row.walk[k];
      sum += w * x;  // Eq. 5
    }
    sum *= g_.output_scale;  // N m (torque) or rad (angle) per unit of network output
    if (g_.output == OutputMode::angle) {
      // Figure 3b: the sum is a desired angle; PD on the local angle, reference velocity 0
      const double s = l.drive_sign[n];
      sum = s * (g_.kp[n] * (sum - raw[l.local_angle[n]]) - g_.kd[n] * raw[l.local_rate[n]]);
    }
    torque[n] = sum;
  }
  // Eq. 6: isolate the upper body from the swing-hip actuator
  for (const auto& [target, source] : l.isolated) torque[target] -= torque[source];
}

}  // namespace lrwalk::control
