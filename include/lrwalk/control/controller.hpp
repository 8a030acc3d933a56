// The linear reactive controller (Figure 3, Eqs. 3, 5-7): network outputs are weighted sums of
// normalised sensor inputs. Built once from a genotype; compute() is allocation-free and const,
// so one controller serves one trial and is cheap to build per trial.
#pragma once

#include <span>

#include "lrwalk/control/genotype.hpp"

namespace lrwalk::control {

class LinearReactiveController {
 public:
  /// Most sensor channels a layout may have (2D: 16, 3D: 28).
  static constexpr int kMaxInputs = 32;

  explicit LinearReactiveController(const Genotype& genotype);

  /// Network outputs (role-ordered actuator torques, N m) at time t_s for raw sensor values in
  /// layout order: x = scale s + shift (Eq. 7); weights blended from W_init to W_walk while
  /// t < t_init (Eq. 3); tau_n = sum_i W(n,i) x(i) (Eq. 5) or, in angle mode, PD towards the
  /// sum; then the isolation of Eq. 6 (tau_1 -= tau_2).
  void compute(double t_s, std::span<const double> raw, std::span<double> torque_Nm) const;

  /// The weights in effect at time t (Eq. 3).
  WeightMatrix weights_at(double t_s) const;
  const Genotype& genotype() const { return g_; }

  /// Per network, the connected inputs (sparse rows, in input order) with their walk and init
  /// weights.
  struct Row {
    std::vector<int> input;
    std::vector<double> walk, init;
  };

 private:
  Genotype g_;
  std::vector<Row> rows_;
};

}  // namespace lrwalk::control
