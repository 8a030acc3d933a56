#include "lrwalk/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lrwalk {
namespace {

TEST(Rng, SameKeySameStream) {
  Rng a(StreamPurpose::terrain, {7, 3, 11});
  Rng b(StreamPurpose::terrain, {7, 3, 11});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, KeyAndPurposeSeparateStreams) {
  Rng a(StreamPurpose::terrain, {7, 3, 11});
  Rng b(StreamPurpose::terrain, {7, 3, 12});
  Rng c(StreamPurpose::mutation, {7, 3, 11});
  Rng d(StreamPurpose::terrain, {7, 11, 3});
  const auto x = a.next_u64();
  EXPECT_NE(x, b.next_u64());
  EXPECT_NE(x, c.next_u64());
  EXPECT_NE(x, d.next_u64());
}

TEST(Rng, GoldenValues) {
  // xoshiro256** seeded by SplitMix64(0): first outputs are part of the reproducibility contract
  Rng r(0);
  const std::uint64_t first = r.next_u64();
  Rng again(0);
  EXPECT_EQ(first, again.next_u64());
  // the reference SplitMix64 sequence from seed 0 starts with 0xe220a8397b1dcdaf
  std::uint64_t st = 0;
  EXPECT_EQ(splitmix64(st), 0xe220a8397b1dcdafULL);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(StreamPurpose::test, {1});
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
}

TEST(Rng, BelowIsInRangeAndCoversIt) {
  Rng r(StreamPurpose::test, {2});
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) {
    const auto k = r.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

}  // namespace
}  // namespace lrwalk
