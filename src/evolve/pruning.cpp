#include "lrwalk/evolve/pruning.hpp"

#include <algorithm>

#include "lrwalk/core/rng.hpp"

namespace lrwalk::evolve {

bool prune_one(control::Genotype& g, Rng& rng) {
  std::vector<std::pair<int, int>> candidates;
  for (int n = 0; n < g.layout.num_networks(); ++n)
    for (int i = 0; i < g.layout.num_inputs(); ++i)
      if (g.mask(n, i) && !g.layout.is_local(n, i)) candidates.emplace_back(n, i);
  if (candidates.empty()) return false;
  const auto [n, i] = candidates[rng.below(candidates.size())];
  g.mask.set(n, i, false);
  g.w_walk(n, i) = 0.0;
  g.w_init(n, i) = 0.0;
  g.mask_name = "custom";
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

bool pruning_should_stop(const std::vector<double>& recent, const std::vector<double>& reference,
                         double stop_ratio) {
  return median(recent) < stop_ratio * median(reference);
}

}  // namespace lrwalk::evolve
