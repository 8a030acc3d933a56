// The controller: its sparse rows, and compute() as the double instantiation of the one template
// in controller-inl.hpp (ControllerLanes instantiates it on SIMD lanes).
#include "lrwalk/control/controller.hpp"

#include <array>
#include <stdexcept>

#include <hwy/highway.h>

#include "src/control/controller-inl.hpp"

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

namespace {

// one genotype's parameters for controller_compute_t (controller-inl.hpp) on double: the sparse
// rows of the connected inputs
struct SparseRows {
  const Genotype& g;
  const std::vector<LinearReactiveController::Row>& rows;
  double scale(int i) const { return g.normalisation.scale[i]; }
  double shift(int i) const { return g.normalisation.shift[i]; }
  bool blending(double t_s) const { return g.gait_initiation && t_s < g.t_init_s; }
  double t_init() const { return g.t_init_s; }
  double row_sum(int n, const double* x, bool blending, double a) const {
    const LinearReactiveController::Row& row = rows[n];
    double sum = 0.0;
    const std::size_t k_end = row.input.size();
    if (blending) {
      for (std::size_t k = 0; k < k_end; ++k)
        sum += ((1.0 - a) * row.init[k] + a * row.walk[k]) * x[row.input[k]];  // Eq. 5
    } else {
      for (std::size_t k = 0; k < k_end; ++k) sum += row.walk[k] * x[row.input[k]];  // Eq. 5
    }
    return sum;
  }
  double output_scale() const { return g.output_scale; }
  bool angle_output() const { return g.output == OutputMode::angle; }
  double kp(int n) const { return g.kp[n]; }
  double kd(int n) const { return g.kd[n]; }
};

}  // namespace

void LinearReactiveController::compute(double t_s, std::span<const double> raw,
                                       std::span<double> torque) const {
  HWY_NAMESPACE::controller_compute_t<double>(g_.layout, SparseRows{g_, rows_}, t_s, raw.data(),
                                              torque.data());
}

}  // namespace lrwalk::control
