#include "lrwalk/core/detmath.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lrwalk/core/sincos.hpp"

namespace lrwalk::core {

namespace {

constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: k * kLn2Hi is exact
constexpr double kLn2Lo = 1.90821492927058770002e-10;  // 0x3dea39ef35793c76
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint32_t high_word(double x) { return static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(x) >> 32); }
double with_high_word(double x, std::uint32_t hi) {
  const std::uint64_t lo = std::bit_cast<std::uint64_t>(x) & 0xffffffffULL;
  return std::bit_cast<double>((static_cast<std::uint64_t>(hi) << 32) | lo);
}

}  // namespace

double log(double x) {
  if (std::isnan(x)) return x;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (x == kInf) return x;
  int k = 0;
  if (high_word(x) < 0x00100000u) {  // subnormal: scale into the normal range
    x *= 0x1p54;
    k = -54;
  }
  // x = 2^k (1 + f) with 1 + f in [sqrt(2)/2, sqrt(2))
  std::uint32_t hx = high_word(x);
  k += static_cast<int>(hx >> 20) - 1023;
  hx &= 0x000fffffu;
  const std::uint32_t i = (hx + 0x95f64u) & 0x100000u;  // set when the mantissa is above sqrt(2)
  x = with_high_word(x, hx | (i ^ 0x3ff00000u));        // 1 + f, or (1 + f) / 2
  k += static_cast<int>(i >> 20);
  const double f = x - 1.0;
  const double dk = k;
  if ((0x000fffffu & (2 + hx)) < 3) {  // |f| < 2^-20: log(1 + f) = f - f^2/2 + f^3/3
    if (f == 0.0) return k == 0 ? 0.0 : dk * kLn2Hi + dk * kLn2Lo;
    const double r = f * f * (0.5 - 0.33333333333333333 * f);
    return k == 0 ? f - r : dk * kLn2Hi - ((r - dk * kLn2Lo) - f);
  }
  // log(1 + f) = 2s + s R(s^2), s = f / (2 + f), R a minimax polynomial (Lg1..Lg7)
  constexpr double kLg1 = 6.666666666666735130e-01, kLg2 = 3.999999999940941908e-01,
                   kLg3 = 2.857142874366239149e-01, kLg4 = 2.222219843214978396e-01,
                   kLg5 = 1.818357216161805012e-01, kLg6 = 1.531383769920937332e-01,
                   kLg7 = 1.479819860511658591e-01;
  const double s = f / (2.0 + f);
  const double z = s * s, w = z * z;
  const double t1 = w * (kLg2 + w * (kLg4 + w * kLg6));
  const double t2 = z * (kLg1 + w * (kLg3 + w * (kLg5 + w * kLg7)));
  const double r = t2 + t1;
  // away from 1 (mantissa beyond ~[1.38, 1.42)) the f^2/2 term is split off for accuracy
  const bool split = ((static_cast<int>(hx) - 0x6147a) | (0x6b851 - static_cast<int>(hx))) > 0;
  if (split) {
    const double hfsq = 0.5 * f * f;
    return k == 0 ? f - (hfsq - s * (hfsq + r))
                  : dk * kLn2Hi - ((hfsq - (s * (hfsq + r) + dk * kLn2Lo)) - f);
  }
  return k == 0 ? f - s * (f - r) : dk * kLn2Hi - ((s * (f - r) - dk * kLn2Lo) - f);
}

double exp(double x) {
  if (std::isnan(x)) return x;
  constexpr double kOverflow = 7.09782712893383973096e+02;    // 0x40862e42fefa39ef
  constexpr double kUnderflow = -7.45133219101941108420e+02;  // 0xc0874910d52d3051
  if (x > kOverflow) return kInf;
  if (x < kUnderflow) return 0.0;
  const bool negative = x < 0.0;
  const std::uint32_t hx = high_word(x) & 0x7fffffffu;  // high word of |x|
  // x = k ln2 + r, |r| <= ln2 / 2, r = hi - lo
  int k = 0;
  double hi = 0.0, lo = 0.0;
  if (hx > 0x3fd62e42u) {     // |x| > ln2 / 2
    if (hx < 0x3ff0a2b2u) {   // and < 1.5 ln2: k = +-1
      hi = negative ? x + kLn2Hi : x - kLn2Hi;
      lo = negative ? -kLn2Lo : kLn2Lo;
      k = negative ? -1 : 1;
    } else {
      constexpr double kInvLn2 = 1.44269504088896338700e+00;
      k = static_cast<int>(kInvLn2 * x + (negative ? -0.5 : 0.5));
      const double t = k;
      hi = x - t * kLn2Hi;  // exact
      lo = t * kLn2Lo;
    }
    x = hi - lo;
  } else if (hx < 0x3e300000u) {  // |x| < 2^-28
    return 1.0 + x;
  }
  // e^r = 1 + 2r / (2 - c), c = r - r^2 P(r^2) (P1..P5 minimax)
  constexpr double kP1 = 1.66666666666666019037e-01, kP2 = -2.77777777770155933842e-03,
                   kP3 = 6.61375632143793436117e-05, kP4 = -1.65339022054652515390e-06,
                   kP5 = 4.13813679705723846039e-08;
  const double t = x * x;
  const double c = x - t * (kP1 + t * (kP2 + t * (kP3 + t * (kP4 + t * kP5))));
  if (k == 0) return 1.0 - ((x * c) / (c - 2.0) - x);
  const double y = 1.0 - ((lo - (x * c) / (2.0 - c)) - hi);
  // y * 2^k by the exponent field (k >= -1021), or in two steps towards the subnormals
  if (k >= -1021)
    return with_high_word(y, high_word(y) + (static_cast<std::uint32_t>(k) << 20));
  return with_high_word(y, high_word(y) + (static_cast<std::uint32_t>(k + 1000) << 20)) * 0x1p-1000;
}

double asin(double y) {
  if (!(std::abs(y) <= 0.5)) return std::asin(y);
  // Newton on sin(t) = y from t = y; |y| <= 0.5 converges quadratically, to a fixed point or a
  // two-cycle one ulp wide within 6 steps: a fixed number of steps keeps it deterministic
  double t = y;
  for (int n = 0; n < 8; ++n) {
    const SinCos sc = sin_cos(t);
    t -= (sc.sin - y) / sc.cos;
  }
  return t;
}

}  // namespace lrwalk::core
