#include "lrwalk/evolve/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lrwalk/core/detmath.hpp"
#include "lrwalk/core/rng.hpp"

namespace lrwalk::evolve {

using control::Genotype;

std::vector<int> rank_by_fitness(const std::vector<double>& fitness) {
  std::vector<int> idx(fitness.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return fitness[a] > fitness[b]; });
  return idx;
}

int parent_count(const StrategyConfig& cfg, int population) {
  return std::max(1, static_cast<int>(std::floor(cfg.parent_fraction * population + 1e-9)));
}

Genotype crossover(const Genotype& a, const Genotype& b, Rng& rng, CrossoverMask mask_rule) {
  Genotype c = a;
  const int nn = a.layout.num_networks(), ni = a.layout.num_inputs();
  // a connection travels with its weights from the parent drawn; where the parents' masks differ
  // (pruning), the rule says whether b may give it and whether the child keeps it
  for (int n = 0; n < nn; ++n)
    for (int i = 0; i < ni; ++i) {
      const bool from_b = rng.bernoulli(0.5);  // drawn for every connection under every rule
      const bool in_both = a.mask(n, i) && b.mask(n, i);
      if (from_b && (mask_rule == CrossoverMask::per_connection || in_both)) {
        c.mask.set(n, i, b.mask(n, i));
        c.w_walk(n, i) = b.w_walk(n, i);
        c.w_init(n, i) = b.w_init(n, i);
      }
      if (mask_rule == CrossoverMask::intersection && !in_both) {
        c.mask.set(n, i, false);
        c.w_walk(n, i) = 0.0;
        c.w_init(n, i) = 0.0;
      }
    }
  if (rng.bernoulli(0.5)) c.t_init_s = b.t_init_s;
  for (int n = 0; n < nn; ++n) {
    if (rng.bernoulli(0.5)) c.learning_rate[n] = b.learning_rate[n];
    if (a.output == control::OutputMode::angle) {
      if (rng.bernoulli(0.5)) c.kp[n] = b.kp[n];
      if (rng.bernoulli(0.5)) c.kd[n] = b.kd[n];
    }
  }
  if (c.mask_name != b.mask_name || !(c.mask == a.mask)) c.mask_name = "custom";
  return c;
}

namespace {
// the additive rule's floor: an alpha of exactly 0 would freeze its network for good
constexpr double kMinAdditiveAlpha = 1e-6;

double reflect_into(double x, double lo, double hi) {
  // mirror at the bounds until inside (a mutation may overshoot several widths)
  const double w = hi - lo;
  double y = std::fmod(x - lo, 2 * w);
  if (y < 0) y += 2 * w;
  return y <= w ? lo + y : hi - (y - w);
}
}  // namespace

void mutate(Genotype& g, const StrategyConfig& cfg, Rng& rng) {
  const int nn = g.layout.num_networks(), ni = g.layout.num_inputs();
  for (int n = 0; n < nn; ++n) {
    double& a = g.learning_rate[n];
    if (cfg.alpha_mutation == AlphaMutation::lognormal) {
      a *= core::exp(cfg.alpha_tau * rng.normal());
    } else {
      // reflected at 0 so that alpha stays > 0 with the same Gaussian step on both sides
      a = std::abs(a + cfg.sigma * rng.normal());
      if (a < kMinAdditiveAlpha) a = kMinAdditiveAlpha;
    }
  }
  for (int n = 0; n < nn; ++n) {
    const double sd = cfg.sigma * g.learning_rate[n];
    for (int i = 0; i < ni; ++i) {
      if (!g.mask(n, i)) continue;
      g.w_walk(n, i) += sd * rng.normal();
      if (g.gait_initiation) g.w_init(n, i) += sd * rng.normal();
    }
    if (g.output == control::OutputMode::angle) {
      g.kp[n] = std::max(0.0, g.kp[n] + sd * rng.normal());
      g.kd[n] = std::max(0.0, g.kd[n] + sd * rng.normal());
    }
  }
  if (g.gait_initiation) g.t_init_s = reflect_into(g.t_init_s + cfg.t_init_sigma_s * rng.normal(), 0, 2);
}

std::vector<Genotype> next_generation(const std::vector<Genotype>& current,
                                      const std::vector<double>& fitness,
                                      const StrategyConfig& cfg, std::uint64_t seed,
                                      std::uint64_t gen, std::vector<Operator>* ops) {
  const std::vector<int> ranked = rank_by_fitness(fitness);
  const int n_parents = std::min<int>(parent_count(cfg, cfg.population),
                                      static_cast<int>(current.size()));
  std::vector<Genotype> next;
  next.reserve(cfg.population);
  if (ops) ops->clear();
  int child = 0;
  if (cfg.elitism) {
    next.push_back(current[ranked[0]]);
    if (ops) ops->push_back(Operator::elite);
    ++child;
  }
  for (; child < cfg.population; ++child) {
    const auto c = static_cast<std::uint64_t>(child);
    Rng pick(StreamPurpose::selection, {seed, gen, c});
    const double u = pick.uniform();
    const Operator op = u < cfg.p_crossover                    ? Operator::crossover
                        : u < cfg.p_crossover + cfg.p_mutation ? Operator::mutation
                                                               : Operator::crossover_mutation;
    const Genotype& a = current[ranked[pick.below(static_cast<std::uint64_t>(n_parents))]];
    Genotype g = a;
    if (op != Operator::mutation) {
      const Genotype& b = current[ranked[pick.below(static_cast<std::uint64_t>(n_parents))]];
      Rng x(StreamPurpose::crossover, {seed, gen, c});
      g = crossover(a, b, x, cfg.crossover_mask);
    }
    if (op != Operator::crossover) {
      Rng m(StreamPurpose::mutation, {seed, gen, c});
      mutate(g, cfg, m);
    }
    next.push_back(std::move(g));
    if (ops) ops->push_back(op);
  }
  return next;
}

}  // namespace lrwalk::evolve
