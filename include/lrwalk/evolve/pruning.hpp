// Pruning (Section 2.7.5): every `every`-th generation one random non-local connection (never a
// local angle, local rate or bias) is removed from each member but the elite; pruning stops when
// the median fitness of the `recent` most recent elites falls below `stop_ratio` times the median
// elite fitness of the last `reference` generations before pruning began.
#pragma once

#include <cstdint>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/core/rng.hpp"

namespace lrwalk::evolve {

/// Removes one random non-local connection (and its weights) from g; false if none is left.
bool prune_one(control::Genotype& g, Rng& rng);

/// Median of a list of values (mean of the two middle ones for an even count).
double median(std::vector<double> v);

/// The stop rule: median(recent elites) < stop_ratio * median(reference elites).
bool pruning_should_stop(const std::vector<double>& recent_elite_fitness,
                         const std::vector<double>& reference_elite_fitness, double stop_ratio);

}  // namespace lrwalk::evolve
