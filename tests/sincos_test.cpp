// The deterministic sin/cos (core/sincos.hpp): accuracy against the C library, the symmetries
// that fdlibm's reduction keeps exactly, and the same bits from every compiled SIMD target as
// from the double instantiation, lane by lane, on 10^7 arguments including the reduction edges.
#include "lrwalk/core/sincos.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/core/simd.hpp"

namespace lrwalk {
namespace {

// distance in units in the last place between two finite doubles
std::int64_t ulp_distance(double a, double b) {
  const auto ordered = [](double x) {
    const auto i = std::bit_cast<std::int64_t>(x);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

// n arguments: a dense uniform sweep of the walker's range, the neighbourhoods (a few ulp) of
// the reduction edges k pi/4 and k pi/2, of 2^-27 and of 1.5e6, large angles, and the special
// values
std::vector<double> test_arguments(std::size_t n) {
  std::vector<double> x;
  x.reserve(n);
  for (double v : {0.0, -0.0, std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::denorm_min(), 0x1p-27, 1.5e6, -1.5e6, 1e300})
    x.push_back(v);
  for (int k = -400; k <= 400; ++k) {
    for (const double edge : {k * std::numbers::pi / 4, k * std::numbers::pi / 2}) {
      double lo = edge, hi = edge;
      for (int u = 0; u < 8; ++u) {
        x.push_back(lo = std::nextafter(lo, -1e9));
        x.push_back(hi = std::nextafter(hi, 1e9));
      }
    }
  }
  for (const double edge : {0x1p-27, 1.5e6, std::numbers::pi / 4}) {
    double lo = edge, hi = edge;
    for (int u = 0; u < 64; ++u) {
      x.push_back(lo = std::nextafter(lo, 0.0));
      x.push_back(hi = std::nextafter(hi, 1e9));
      x.push_back(-lo);
      x.push_back(-hi);
    }
  }
  Rng rng(StreamPurpose::test, {14, 6});
  while (x.size() < n) {
    const std::size_t left = n - x.size();
    if (left % 10 == 0) x.push_back(rng.uniform(-2e6, 2e6));       // large and beyond the bound
    else if (left % 10 == 1) x.push_back(rng.uniform(-1e-6, 1e-6));  // near zero
    else x.push_back(rng.uniform(-8.0, 8.0));                        // joint and link angles
  }
  return x;
}

TEST(SinCos, WithinOneUlpOfTheCLibrary) {
  // glibc's sin and cos are correctly rounded (or nearly); fdlibm's kernel is below 1 ulp
  std::int64_t worst = 0;
  for (int i = -2'000'000; i <= 2'000'000; ++i) {
    const double x = i * 5e-6;  // [-10, 10] rad
    const core::SinCos r = core::sin_cos(x);
    worst = std::max({worst, ulp_distance(r.sin, std::sin(x)), ulp_distance(r.cos, std::cos(x))});
  }
  for (double x = 10.0; x < 1.5e6; x *= 1.001) {
    const core::SinCos r = core::sin_cos(x);
    worst = std::max({worst, ulp_distance(r.sin, std::sin(x)), ulp_distance(r.cos, std::cos(x))});
  }
  EXPECT_LE(worst, 1);
}

TEST(SinCos, ExactWhereTheMethodIsExact) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(core::sin_cos(-0.0).sin), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(core::sin_cos(1e-9).sin, 1e-9);
  EXPECT_EQ(core::sin_cos(1e-9).cos, 1.0);
  EXPECT_TRUE(std::isnan(core::sin_cos(std::numeric_limits<double>::infinity()).sin));
  EXPECT_TRUE(std::isnan(core::sin_cos(std::numeric_limits<double>::quiet_NaN()).cos));
  // beyond the reduction's bound: the C library's values
  EXPECT_EQ(core::sin_cos(1e7).sin, std::sin(1e7));
  EXPECT_EQ(core::sin_cos(-3e6).cos, std::cos(-3e6));
}

TEST(SinCos, OddAndEvenBitForBit) {
  // round-to-nearest reduction is symmetric: sin(-x) = -sin(x) and cos(-x) = cos(x) exactly
  for (const double x : test_arguments(200'000)) {
    if (std::isnan(x) || !(std::abs(x) < 1.5e6)) continue;
    const core::SinCos p = core::sin_cos(x), m = core::sin_cos(-x);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(m.sin), std::bit_cast<std::uint64_t>(-p.sin)) << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(m.cos), std::bit_cast<std::uint64_t>(p.cos)) << x;
  }
}

TEST(SinCos, EveryTargetGivesTheScalarBits) {
  const std::vector<double> x = test_arguments(10'000'003);  // not a multiple of any lane count
  std::vector<double> s(x.size()), c(x.size());
  std::vector<double> s_ref(x.size()), c_ref(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const core::SinCos r = core::sin_cos(x[i]);
    s_ref[i] = r.sin;
    c_ref[i] = r.cos;
  }
  const std::vector<core::SimdTarget> targets = core::supported_simd_targets();
  ASSERT_FALSE(targets.empty());
  for (const core::SimdTarget& t : targets) {
    SCOPED_TRACE(core::describe(t));
    core::sin_cos_lanes(t, x.data(), s.data(), c.data(), x.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool same = std::bit_cast<std::uint64_t>(s[i]) == std::bit_cast<std::uint64_t>(s_ref[i]) &&
                        std::bit_cast<std::uint64_t>(c[i]) == std::bit_cast<std::uint64_t>(c_ref[i]);
      if (!same && mismatches++ < 5)
        ADD_FAILURE() << "x = " << x[i] << ": " << s[i] << " " << c[i] << " vs " << s_ref[i] << " " << c_ref[i];
    }
    EXPECT_EQ(mismatches, 0u);
  }
}

}  // namespace
}  // namespace lrwalk
