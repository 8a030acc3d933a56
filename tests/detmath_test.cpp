// core/detmath: log, exp and asin in plain double arithmetic. Accuracy against the C library's
// long-double functions (64-bit mantissa: 11 more bits than the result), the special values, and
// fixed bits for a few arguments: correctly rounded values, and fdlibm's own where it is not
// (exp(1) is 2.7182818284590455, one ulp above e, as Java's StrictMath.exp, which is fdlibm).
#include "lrwalk/core/detmath.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lrwalk/core/rng.hpp"

namespace lrwalk::core {
namespace {

// |value - reference| in units of the last place of the double nearest the reference
double ulp_error(double value, long double reference) {
  const double r = static_cast<double>(reference);
  const double ulp = std::nextafter(std::abs(r), std::numeric_limits<double>::infinity()) - std::abs(r);
  return static_cast<double>(std::abs(static_cast<long double>(value) - reference) / ulp);
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(DetMath, LogIsWithinOneUlpOverTheBoxMullerRangeAndBeyond) {
  Rng rng(0x5eed0000u + 1);
  double worst = 0.0;
  for (int i = 0; i < 2'000'000; ++i) {
    const double u = 1.0 - rng.uniform();  // (0, 1], as Rng::normal draws it
    worst = std::max(worst, ulp_error(log(u), std::log(static_cast<long double>(u))));
    // and any positive double: a random exponent in [-1074, 1023]
    const double x = std::ldexp(1.0 + rng.uniform(), static_cast<int>(rng.below(2097)) - 1074);
    if (x > 0.0 && std::isfinite(x))
      worst = std::max(worst, ulp_error(log(x), std::log(static_cast<long double>(x))));
  }
  // near 1, where log is smallest (the |f| < 2^-20 branch and its edges)
  for (double x = 1.0 - 0x1p-18; x < 1.0 + 0x1p-18; x += 0x1p-30)
    if (x != 1.0) worst = std::max(worst, ulp_error(log(x), std::log(static_cast<long double>(x))));
  EXPECT_LT(worst, 1.0);
}

TEST(DetMath, ExpIsWithinOneUlpFromUnderflowToOverflow) {
  Rng rng(0x5eed0000u + 2);
  double worst = 0.0;
  for (int i = 0; i < 2'000'000; ++i) {
    const double x = -745.0 + 1454.0 * rng.uniform();
    const long double ref = std::exp(static_cast<long double>(x));
    if (ref < 0x1p-1022L || ref > 0x1p1023L) continue;  // subnormal or overflowing results
    worst = std::max(worst, ulp_error(exp(x), ref));
    const double small = 2.0 * rng.uniform() - 1.0;  // the learning-rate mutation's range
    worst = std::max(worst, ulp_error(exp(small), std::exp(static_cast<long double>(small))));
  }
  EXPECT_LT(worst, 1.0);
}

TEST(DetMath, AsinIsWithinTwoUlpOnItsRange) {
  Rng rng(0x5eed0000u + 3);
  double worst = 0.0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double y = rng.uniform() - 0.5;
    if (y == 0.0) continue;
    worst = std::max(worst, ulp_error(asin(y), std::asin(static_cast<long double>(y))));
  }
  EXPECT_LT(worst, 2.0);
  EXPECT_EQ(bits(asin(0.0)), bits(0.0));
  EXPECT_EQ(asin(-0.25), -asin(0.25));
}

TEST(DetMath, SpecialValues) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(log(0.0), -inf);
  EXPECT_EQ(log(inf), inf);
  EXPECT_TRUE(std::isnan(log(-1.0)));
  EXPECT_TRUE(std::isnan(log(std::nan(""))));
  EXPECT_EQ(bits(log(1.0)), bits(0.0));
  EXPECT_EQ(exp(0.0), 1.0);
  EXPECT_EQ(exp(inf), inf);
  EXPECT_EQ(exp(-inf), 0.0);
  EXPECT_EQ(exp(710.0), inf);
  EXPECT_EQ(exp(-746.0), 0.0);
  EXPECT_TRUE(std::isnan(exp(std::nan(""))));
  EXPECT_GT(exp(-744.0), 0.0);  // a subnormal result
  EXPECT_LT(ulp_error(log(std::numeric_limits<double>::denorm_min()),
                      std::log(static_cast<long double>(std::numeric_limits<double>::denorm_min()))),
            1.0);
}

TEST(DetMath, FixedBitsOfKnownValues) {
  EXPECT_EQ(bits(log(2.0)), 0x3fe62e42fefa39efULL);   // ln 2
  EXPECT_EQ(bits(log(10.0)), 0x40026bb1bbb55516ULL);  // ln 10
  EXPECT_EQ(bits(exp(1.0)), 0x4005bf0a8b14576aULL);   // fdlibm's e (e rounds to ...769)
  EXPECT_EQ(bits(exp(-1.0)), 0x3fd78b56362cef38ULL);  // 1/e
  EXPECT_EQ(bits(asin(0.5)), 0x3fe0c152382d7366ULL);  // pi/6 (as the C library's asin)
}

}  // namespace
}  // namespace lrwalk::core
