// The paper's evolution strategy (Section 2.7.3): rank, keep the top 20% as parents, copy the
// best unchanged (elitism, switchable), and make every other child by discrete crossover of two
// random parents (25%), Gaussian mutation of one random parent (25%), or crossover followed by
// mutation (50%). Mutation adds N(0, sigma * alpha_n) to the genes of network n; the learning
// rates alpha_n are genes themselves and are mutated first (additively by default, AlphaMutation).
// Crossover of parents whose pruned masks differ follows CrossoverMask (docs/EVOLUTION.md).
//
// Every random draw comes from a stream keyed by (run seed, generation, child, purpose), so a
// generation is the same whatever order or thread makes its children.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/rng.hpp"

namespace lrwalk::evolve {

/// How the learning rates alpha_n mutate (the paper: "the learning rates were constrained to be
/// greater than zero"; its rule is not stated, docs/REPRODUCTION.md).
enum class AlphaMutation {
  lognormal,  ///< alpha_n *= exp(alpha_tau N(0,1)): the evolution-strategy standard
  additive,   ///< alpha_n += sigma N(0,1), reflected at 0: the same Gaussian as every other gene
};
constexpr auto enum_names(AlphaMutation) {
  return std::array{std::pair{AlphaMutation::lognormal, "lognormal"},
                    std::pair{AlphaMutation::additive, "additive"}};
}

/// Which connections a crossover child has when its parents' masks differ (after pruning; the
/// paper's "each parameter is randomly chosen from either parent" does not say, docs/REPRODUCTION.md).
enum class CrossoverMask {
  per_connection,  ///< each connection's mask bit travels with its weights from the parent chosen
  intersection,    ///< a connection pruned in either parent stays pruned in the child
  first_parent,    ///< the child has its first parent's connections; a weight comes from the
                   ///< second parent only where it has that connection too
};
constexpr auto enum_names(CrossoverMask) {
  return std::array{std::pair{CrossoverMask::per_connection, "per_connection"},
                    std::pair{CrossoverMask::intersection, "intersection"},
                    std::pair{CrossoverMask::first_parent, "first_parent"}};
}

/// Operator settings of one stage.
struct StrategyConfig {
  int population = 150;
  double parent_fraction = 0.2;   ///< top share of the ranked population that breeds
  bool elitism = true;            ///< copy the best unchanged (3D runs turn it off)
  double p_crossover = 0.25;      ///< crossover only
  double p_mutation = 0.25;       ///< mutation only (the rest: crossover then mutation)
  double sigma = 0.05;            ///< mutation size (0.05 LPD, 0.005 FIL/SIL/RSIL)
  AlphaMutation alpha_mutation = AlphaMutation::additive;
  double alpha_tau = 0.1;         ///< log-normal step of the learning rates: a *= exp(tau N(0,1))
  double t_init_sigma_s = 0.05;   ///< mutation size of t_init (s), reflected into [0, 2]
  CrossoverMask crossover_mask = CrossoverMask::first_parent;
  template <class V>
  void visit(V& v) {
    v("population", population, between(2, 1e6));
    v("parent_fraction", parent_fraction, Range{0, 1, true, false, ""});
    v("elitism", elitism);
    v("p_crossover", p_crossover, between(0, 1));
    v("p_mutation", p_mutation, between(0, 1));
    v("sigma", sigma, at_least(0));
    v("alpha_mutation", alpha_mutation);
    v("alpha_tau", alpha_tau, at_least(0));
    v("t_init_sigma", t_init_sigma_s, at_least(0, "s"));
    v("crossover_mask", crossover_mask);
  }
};

/// How a child was made (for statistics and tests).
enum class Operator { elite, crossover, mutation, crossover_mutation };

/// Indices of the population ranked best first (ties keep the lower index first).
std::vector<int> rank_by_fitness(const std::vector<double>& fitness);

/// Number of parents: the top parent_fraction of the population (at least 1).
int parent_count(const StrategyConfig& cfg, int population);

/// Discrete crossover: every connection's walk and init weights and every other gene come from
/// either parent with probability 1/2. Where the masks differ, mask_rule decides: per_connection
/// takes the mask bit with the weights; intersection drops a connection missing in either
/// parent (weights zero); first_parent keeps a's connections, with b's weights only where b has
/// them too.
control::Genotype crossover(const control::Genotype& a, const control::Genotype& b, Rng& rng,
                            CrossoverMask mask_rule);

/// Gaussian mutation in place: alpha_n *= exp(alpha_tau N(0,1)) (lognormal) or alpha_n +=
/// sigma N(0,1) reflected at 0 (additive); every connected weight of
/// network n (walk and init) += N(0, sigma alpha_n); t_init += N(0, t_init_sigma) reflected into
/// [0, 2]; angle-output PD gains += N(0, sigma alpha_n) kept >= 0. Masked weights stay zero.
void mutate(control::Genotype& g, const StrategyConfig& cfg, Rng& rng);

/// The next generation from the current one (genotypes with their fitness, in any order).
/// Child 0 is the elite when elitism is on. ops (optional) receives how each child was made.
std::vector<control::Genotype> next_generation(const std::vector<control::Genotype>& current,
                                               const std::vector<double>& fitness,
                                               const StrategyConfig& cfg, std::uint64_t run_seed,
                                               std::uint64_t generation,
                                               std::vector<Operator>* ops = nullptr);

}  // namespace lrwalk::evolve
