#include "lrwalk/evolve/population.hpp"

#include <stdexcept>

#include "lrwalk/core/rng.hpp"

namespace lrwalk::evolve {

using control::Genotype;

namespace {
// member k's stream of a first population; a restarted stage's attempts have streams of their own
Rng population_stream(std::uint64_t seed, std::uint64_t stage, std::uint64_t k,
                      std::uint64_t attempt) {
  if (attempt == 0) return Rng(StreamPurpose::initial_population, {seed, stage, k});
  return Rng(StreamPurpose::initial_population, {seed, stage, k, attempt});
}
}  // namespace

std::vector<Genotype> pd_lpd_population(const control::ChannelLayout& layout,
                                        const PdPopulationConfig& cfg, int count,
                                        std::uint64_t seed, std::uint64_t attempt) {
  const int nn = layout.num_networks();
  if (static_cast<int>(cfg.kp_Nm_per_rad.size()) != nn ||
      static_cast<int>(cfg.kd_Nms_per_rad.size()) != nn)
    throw std::invalid_argument("PD population: one kp and kd per network expected");
  const auto mask = control::ConnectionMask::lpd(layout);
  std::vector<Genotype> pop;
  pop.reserve(count);
  for (int k = 0; k < count; ++k) {
    Rng rng = population_stream(seed, 0, static_cast<std::uint64_t>(k), attempt);
    Genotype g = Genotype::zeros(layout, mask, control::OutputMode::torque, true);
    g.output_scale = cfg.output_scale_Nm;
    std::vector<double> set(nn);
    for (auto& s : set) s = rng.uniform(cfg.set_min_rad, cfg.set_max_rad);
    g.w_walk = control::pd_equivalent_weights(layout, g.normalisation, cfg.kp_Nm_per_rad,
                                              cfg.kd_Nms_per_rad, set, g.output_scale);
    for (int n = 0; n < nn; ++n)
      for (int i = 0; i < layout.num_inputs(); ++i)
        if (mask(n, i)) g.w_init(n, i) = rng.uniform(cfg.init_min, cfg.init_max);
    g.t_init_s = rng.uniform(0.0, 2.0);
    for (auto& a : g.learning_rate) a = rng.uniform(cfg.alpha_min, cfg.alpha_max);
    pop.push_back(std::move(g));
  }
  return pop;
}

std::vector<Genotype> bootstrap_population(const Genotype& centre,
                                           const control::ConnectionMask& mask,
                                           const std::string& mask_name, double sigma, int count,
                                           std::uint64_t seed, std::uint64_t stage,
                                           bool keep_centre, std::uint64_t attempt) {
  Genotype base = centre;
  base.mask = mask;
  base.mask_name = mask_name;
  base.apply_mask();  // weights the new mask drops become zero; new connections start at zero
  std::vector<Genotype> pop;
  pop.reserve(count);
  for (int k = 0; k < count; ++k) {
    Genotype g = base;
    if (!(keep_centre && k == 0)) {
      Rng rng = population_stream(seed, stage, static_cast<std::uint64_t>(k), attempt);
      for (int n = 0; n < mask.num_networks(); ++n)
        for (int i = 0; i < mask.num_inputs(); ++i)
          if (mask(n, i)) {
            g.w_walk(n, i) += sigma * rng.normal();
            if (g.gait_initiation) g.w_init(n, i) += sigma * rng.normal();
          }
    }
    pop.push_back(std::move(g));
  }
  return pop;
}

}  // namespace lrwalk::evolve
