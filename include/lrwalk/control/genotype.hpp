// The genotype: everything a linear reactive controller is made of, self-describing.
// Paper Sections 2.4-2.7.1, Appendix B. One declared layout (GeneLayout) names every evolvable
// gene; the same names head CSV columns and appear in genotype files (genotype_io.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lrwalk/control/layout.hpp"
#include "lrwalk/control/mask.hpp"

namespace lrwalk::control {

/// What a network's weighted sum means (Figure 3).
enum class OutputMode {
  torque,  ///< the sum is the actuator torque (N m); the 2D default
  angle,   ///< the sum is a desired angle (rad), tracked by PD with reference velocity 0; 3D
};
constexpr auto enum_names(OutputMode) {
  return std::array{std::pair{OutputMode::torque, "torque"}, std::pair{OutputMode::angle, "angle"}};
}

/// Eq. 7: x = scale * s + shift, per input, mapping raw sensor values to about [-1, 1].
struct Normalisation {
  std::vector<double> scale;
  std::vector<double> shift;
  /// Maps [lo, hi] of each input onto [-1, 1] (inputs with lo == hi get scale 1, shift 0).
  static Normalisation from_ranges(const std::vector<double>& lo, const std::vector<double>& hi);
  /// The default table for a layout, from the physical ranges of its channels.
  static Normalisation defaults(const ChannelLayout& layout);
};

/// Weights are stored as networks x inputs matrices with masked entries exactly zero.
using WeightMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A complete controller description.
struct Genotype {
  ChannelLayout layout;          ///< inputs and networks (from the model)
  std::string mask_name = "fil";  ///< lpd | fil | a mask file name | custom
  ConnectionMask mask;
  OutputMode output = OutputMode::torque;
  /// Units of one network output: N m (torque output) or rad (angle output). The paper's
  /// mutation sizes (sigma 0.05 LPD, 0.005 FIL) and its learning rates "biased around unity"
  /// presuppose weights of order one; with outputs in units of 100 N m the PD-equivalent
  /// weights of its initial population are O(1) and initiation weights drawn from [-1, 1] give
  /// real initiation torques (docs/CONTROL.md, "Output scale").
  double output_scale = 100.0;
  Normalisation normalisation;
  WeightMatrix w_walk;            ///< walking weights W_walk
  bool gait_initiation = true;    ///< 2D: blend from W_init over t_init (Eq. 3); 3D: off
  WeightMatrix w_init;            ///< initiation weights W_init (used when gait_initiation)
  double t_init_s = 1.0;          ///< in [0, 2]
  std::vector<double> learning_rate;  ///< alpha_n per network, > 0
  std::vector<double> kp;         ///< angle output: PD gain per network (N m/rad)
  std::vector<double> kd;         ///< angle output: PD gain per network (N m s/rad)

  /// A zero genotype for a layout with a mask (weights zero, alpha 1, default normalisation).
  /// output_scale defaults to 100 N m (torque) or 1 rad (angle).
  static Genotype zeros(const ChannelLayout& layout, const ConnectionMask& mask,
                        OutputMode output, bool gait_initiation);
  /// Sets every masked weight to exactly zero.
  void apply_mask();
  /// Throws std::invalid_argument describing the first inconsistency (sizes, masked weights
  /// not zero, t_init outside [0, 2], alpha <= 0, non-finite values).
  void check() const;
};

/// Walking weights equivalent to PD controllers on each network's local angle (Section 2.7.3):
/// tau_n = -drive_sign_n (kp_n (phi_n - set_n) + kd_n phi'_n), written in normalised inputs
/// (local angle, local rate and bias weights; every other weight zero), for network outputs in
/// units of output_scale N m.
WeightMatrix pd_equivalent_weights(const ChannelLayout& layout, const Normalisation& norm,
                                   const std::vector<double>& kp, const std::vector<double>& kd,
                                   const std::vector<double>& set_point, double output_scale);

/// Re-expresses weights for a new normalisation so the controller computes the same torques:
/// W' x' = W x for every raw s (scale ratio on each weight, shift moved into the bias).
WeightMatrix renormalise_weights(const WeightMatrix& w, const ChannelLayout& layout,
                                 const Normalisation& from, const Normalisation& to);

/// One evolvable gene: where it lives and its name.
struct Gene {
  enum class Kind { walk, init, t_init, learning_rate, kp, kd } kind;
  int network = -1;  ///< for weights, learning rates and gains
  int input = -1;    ///< for weights
  std::string name;  ///< e.g. walk.upper_body.phi_b, t_init, alpha.inter_leg
};

/// The ordered list of genes of a genotype's structure (unmasked weights of W_walk, then of
/// W_init, then t_init, learning rates and, in angle mode, kp and kd). Declared once here.
std::vector<Gene> gene_layout(const Genotype& g);
/// Reads / writes a gene's value.
double gene_value(const Genotype& g, const Gene& gene);
void set_gene_value(Genotype& g, const Gene& gene, double value);

}  // namespace lrwalk::control
