// Initial populations (Sections 2.7.3-2.7.4).
#pragma once

#include <cstdint>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/core/config.hpp"

namespace lrwalk::evolve {

/// The paper's PD-initialised LPD population: walking weights equivalent to PD controllers with
/// the gains below and set points uniform in [set_min, set_max] rad; initiation weights uniform in
/// [init_min, init_max]; t_init uniform in [0, 2] s; learning rates uniform in
/// [alpha_min, alpha_max] ("biased around unity").
struct PdPopulationConfig {
  std::vector<double> kp_Nm_per_rad = {300, 100, 300, 10, 300, 20};
  std::vector<double> kd_Nms_per_rad = {15, 0, 15, 0, 0, 1};
  double set_min_rad = -1.0, set_max_rad = 1.0;
  /// The paper's "[-1, 1]" read in N m per normalised input: with outputs in units of
  /// output_scale = 100 N m that is [-0.01, 0.01] (docs/REPRODUCTION.md; [-1, 1] here gave
  /// initiation torques of up to 300 N m and stalled seeds)
  double init_min = -0.01, init_max = 0.01;
  double alpha_min = 0.8, alpha_max = 1.2;
  /// N m per unit of network output (the genotypes' output_scale): the PD-equivalent weights are
  /// computed for it, so it changes no torque of the first generation, only what a mutation of
  /// sigma means in N m (docs/REPRODUCTION.md, reading 5 and E35). The initiation weights stay in
  /// its units.
  double output_scale_Nm = 100.0;
  template <class V>
  void visit(V& v) {
    v("kp", kp_Nm_per_rad, at_least(0, "N m/rad"));
    v("kd", kd_Nms_per_rad, at_least(0, "N m s/rad"));
    v("set_min", set_min_rad);
    v("set_max", set_max_rad);
    v("init_min", init_min);
    v("init_max", init_max);
    v("alpha_min", alpha_min, above(0));
    v("alpha_max", alpha_max, above(0));
    v("output_scale", output_scale_Nm, above(0, "N m"));
  }
};

/// count PD-initialised LPD genotypes for a layout, drawn from streams keyed by (seed, 0, index),
/// or (seed, 0, index, attempt) for a restarted stage's attempt > 0.
std::vector<control::Genotype> pd_lpd_population(const control::ChannelLayout& layout,
                                                 const PdPopulationConfig& cfg, int count,
                                                 std::uint64_t seed, std::uint64_t attempt = 0);

/// Bootstrapping (Section 2.7.4): count genotypes on the given mask centred on `centre` (its
/// weights where both masks connect, zero elsewhere), with N(0, sigma) added to every connected
/// weight of walk and init, drawn from streams keyed by (seed, stage, index), or (seed, stage,
/// index, attempt) for a restarted stage's attempt > 0; member 0 is the centre itself (on the new
/// mask) when keep_centre.
std::vector<control::Genotype> bootstrap_population(const control::Genotype& centre,
                                                    const control::ConnectionMask& mask,
                                                    const std::string& mask_name, double sigma,
                                                    int count, std::uint64_t seed,
                                                    std::uint64_t stage, bool keep_centre,
                                                    std::uint64_t attempt = 0);

}  // namespace lrwalk::evolve
