// Pruning and its stop rule (Section 2.7.5).
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;


TEST(Pruning, RemovesExactlyThe78NonLocalConnectionsThenStops) {
  Genotype g = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i) g.w_walk(n, i) = 1 + n * kInputs + i, g.w_init(n, i) = -g.w_walk(n, i);
  const Genotype full = g;
  Rng rng(StreamPurpose::test, {15});
  int removed = 0;
  while (prune_one(g, rng)) {
    ++removed;
    ASSERT_LE(removed, 78);
    ASSERT_EQ(g.mask.count(), 96 - removed);
    ASSERT_TRUE(g.mask.has_all_local(L()));
    ASSERT_NO_THROW(g.check());
    EXPECT_EQ(g.mask_name, "custom");
  }
  EXPECT_EQ(removed, 78);
  EXPECT_TRUE(g.mask == ConnectionMask::lpd(L()));
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i)
      if (L().is_local(n, i)) {
        EXPECT_EQ(g.w_walk(n, i), full.w_walk(n, i));
        EXPECT_EQ(g.w_init(n, i), full.w_init(n, i));
      } else {
        EXPECT_EQ(g.w_walk(n, i), 0.0);
        EXPECT_EQ(g.w_init(n, i), 0.0);
      }
  const std::string before = text(g);
  EXPECT_FALSE(prune_one(g, rng));
  EXPECT_EQ(text(g), before);
}

TEST(Pruning, PicksUniformlyAmongTheNonLocalConnections) {
  const Genotype fil = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  std::map<std::pair<int, int>, int> hits;
  const int draws = 7800;  // 100 per candidate
  for (int r = 0; r < draws; ++r) {
    Genotype g = fil;
    Rng rng(StreamPurpose::test, {16, static_cast<std::uint64_t>(r)});
    ASSERT_TRUE(prune_one(g, rng));
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i)
        if (!g.mask(n, i)) {
          ASSERT_FALSE(L().is_local(n, i));
          ++hits[{n, i}];
        }
  }
  ASSERT_EQ(hits.size(), 78u);
  for (const auto& [ni, h] : hits) {
    EXPECT_GT(h, 50);  // 5 sd of Binomial(7800, 1/78)
    EXPECT_LT(h, 150);
  }
}

TEST(Pruning, Median) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({5}), 5);
  EXPECT_EQ(median({7, 7, 1, 100, 7}), 7);
}

TEST(Pruning, StopRuleOnHandMadeSequences) {
  const std::vector<double> reference = {10, 11, 9, 10, 10};  // median 10 -> threshold 9
  EXPECT_FALSE(pruning_should_stop({9.1, 8.0, 9.5}, reference, 0.9));
  EXPECT_TRUE(pruning_should_stop({8.9, 9.5, 8.0}, reference, 0.9));
  EXPECT_FALSE(pruning_should_stop({9.0, 9.0}, reference, 0.9));  // strictly below
  EXPECT_TRUE(pruning_should_stop({100, 1, 1}, reference, 0.9));   // median, not mean
  EXPECT_FALSE(pruning_should_stop({0, 0, 20, 20, 9.5}, reference, 0.9));
  EXPECT_FALSE(pruning_should_stop({5}, {1, 1, 1000}, 0.9));  // the reference's median too
  EXPECT_TRUE(pruning_should_stop({9.5}, reference, 1.0));
}


}  // namespace
}  // namespace lrwalk::evolve
