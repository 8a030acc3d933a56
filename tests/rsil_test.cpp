// The threshold analysis of Section 2.7.5 on the paper's own Table 3 gives the paper's RSIL.
#include "lrwalk/evolve/rsil.hpp"

#include <gtest/gtest.h>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::evolve {
namespace {

const std::string kSource = LRWALK_SOURCE_DIR;
const control::ChannelLayout& L() { return trial::sensor_layout(); }

TEST(Rsil, PapersTable3GivesThePapersReducedMask) {
  const auto table = read_survival_table(kSource + "/docs/paper-results.yaml", L());
  const auto mask = threshold_mask(table, L(), 0.80);
  const int expected[6] = {4, 4, 0, 0, 7, 0};  // Section 3.2
  for (int n = 0; n < 6; ++n) EXPECT_EQ(mask.count_nonlocal(L(), n), expected[n]) << L().networks[n];
  EXPECT_EQ(mask.count_nonlocal(L()), 15);  // "15 out of 78"
  EXPECT_TRUE(mask.has_all_local(L()));
  // the text: every input but phi_il, dphi_b and DS feeds at least one network non-locally
  for (int i = 0; i < L().num_inputs(); ++i) {
    int uses = 0;
    for (int n = 0; n < 6; ++n) uses += mask(n, i) && !L().is_local(n, i);
    const std::string& name = L().inputs[i];
    if (name == "phi_il" || name == "dphi_b" || name == "DS" || name == "bias") EXPECT_EQ(uses, 0) << name;
    else EXPECT_GE(uses, 1) << name;
  }
}

TEST(Rsil, ShippedPaperMaskIsTheThresholdAnalysisResult) {
  const auto table = read_survival_table(kSource + "/docs/paper-results.yaml", L());
  EXPECT_EQ(control::load_mask(kSource + "/configs/masks/paper_rsil.yaml", L()),
            threshold_mask(table, L(), 0.80));
}

// configs/masks/lrwalk_rsil.yaml is the threshold analysis of lrwalk's own four pruned runs,
// whose directories are committed: the file and the runs cannot drift apart. (ctest runs it from
// the build directory: a run directory is read from anywhere.)
TEST(Rsil, ShippedOwnMaskIsTheThresholdAnalysisOfTheCommittedRuns) {
  std::vector<control::ConnectionMask> masks;
  for (const char* run : {"e14_prune/first_parent", "e14_prune/first_parent_seed2",
                          "paper2d/seed3", "paper2d_both/seed4"})
    masks.push_back(run_final_mask(kSource + "/docs/results/" + run));
  const auto mask = threshold_mask(survival_frequencies(masks), L(), 0.80);
  EXPECT_EQ(control::load_mask(kSource + "/configs/masks/lrwalk_rsil.yaml", L()), mask);
  EXPECT_EQ(mask.count_nonlocal(L()), 14);
}

TEST(Rsil, FrequenciesOverRunsAndTheThresholdIsInclusive) {
  // 5 runs: one connection kept in 4 (80%), another in 3 (60%)
  std::vector<control::ConnectionMask> masks(5, control::ConnectionMask::lpd(L()));
  for (int r = 0; r < 4; ++r) masks[r].set(trial::kStanceAnkle, trial::kPhiB, true);
  for (int r = 0; r < 3; ++r) masks[r].set(trial::kInterLeg, trial::kPhiKSw, true);
  const auto t = survival_frequencies(masks);
  EXPECT_EQ(t.runs, 5);
  EXPECT_DOUBLE_EQ(t.frequency[trial::kStanceAnkle][trial::kPhiB], 0.8);
  EXPECT_DOUBLE_EQ(t.frequency[trial::kUpperBody][trial::kBias], 1.0);
  const auto m = threshold_mask(t, L(), 0.8);
  EXPECT_TRUE(m(trial::kStanceAnkle, trial::kPhiB));
  EXPECT_FALSE(m(trial::kInterLeg, trial::kPhiKSw));
  EXPECT_EQ(m.count_nonlocal(L()), 1);
}

}  // namespace
}  // namespace lrwalk::evolve
