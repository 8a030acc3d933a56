// The threshold analysis of Section 2.7.5: how often each connection survived pruning over many
// runs (the paper's Table 3), and the reduced mask (RSIL) of the connections that survived in at
// least a threshold share of the runs (80% in the paper).
#pragma once

#include <string>
#include <vector>

#include "lrwalk/control/layout.hpp"
#include "lrwalk/control/mask.hpp"

namespace lrwalk::evolve {

/// Survival frequency per connection, networks x inputs, in [0, 1].
struct SurvivalTable {
  int runs = 0;
  std::vector<std::vector<double>> frequency;  ///< [network][input]
};

/// Frequencies over the final (pruned) masks of several runs.
SurvivalTable survival_frequencies(const std::vector<control::ConnectionMask>& masks);

/// Reads a table in the layout of paper-results.yaml's `table3_survival` (rows = inputs, columns
/// = networks). Throws InputError.
SurvivalTable read_survival_table(const std::string& path, const control::ChannelLayout& layout,
                                  const std::string& key = "table3_survival");

/// Keeps the local connections and every connection with frequency >= threshold.
control::ConnectionMask threshold_mask(const SurvivalTable& table,
                                       const control::ChannelLayout& layout, double threshold);

/// The pruned mask of a run directory: the winner of `stage` (default: the last stage).
control::ConnectionMask run_final_mask(const std::string& run_dir, const std::string& stage = "");

/// The table as text in the paper's Table 3 layout (rows inputs, columns networks).
std::string survival_table_text(const SurvivalTable& table, const control::ChannelLayout& layout);

}  // namespace lrwalk::evolve
