// sin and cos of one angle in plain IEEE double arithmetic, so that every x86-64 machine gives the
// same bits (the C library picks FMA or SSE2 code by CPU, which need not round alike), and so that
// a SIMD register of angles gets, lane by lane, the bits of one angle: the kernel is one template
// over the lane type of core/lanes.hpp (double, or a Highway vector in core/hwy_lanes-inl.hpp).
// A Highway per-target header (see core/hwy_lanes-inl.hpp): the template lives in
// lrwalk::core::HWY_NAMESPACE so that each instruction set compiles its own copy; core/sincos.hpp
// is the plain sin_cos(double) for everything else.
//
// The method and coefficients are those of fdlibm (e_rem_pio2.c, k_sin.c, k_cos.c; Copyright (C)
// 1993 Sun Microsystems, "Permission to use, copy, modify, and distribute this software is freely
// granted, provided that this notice is preserved"): Cody-Waite reduction x = n pi/2 + (y0 + y1)
// with pi/2 split into 33-bit pieces (up to three of them, where the subtraction cancels bits),
// then minimax polynomials on [-pi/4, pi/4]; error below 1 ulp (tested). Exact for |x| < 2^-27
// (sin x = x, cos x = 1). Beyond |x| = 1.5e6 rad (and for inf and NaN) std::sin and std::cos take
// over, lane by lane (a walker's angles are a few radians; a diverging one is stopped long before).
#if defined(LRWALK_CORE_SINCOS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_CORE_SINCOS_INL_H_
#undef LRWALK_CORE_SINCOS_INL_H_
#else
#define LRWALK_CORE_SINCOS_INL_H_
#endif

#include <cmath>

#include "lrwalk/core/hwy_lanes-inl.hpp"
#include "lrwalk/core/sincos.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::core::HWY_NAMESPACE {

namespace sincos_detail {

inline constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                        kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                        kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
inline constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                        kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                        kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;
inline constexpr double kPio4 = 7.85398163397448278999e-01;
inline constexpr double kMaxReduced = 1.5e6;  // n pi/2 stays exact in the 33-bit pieces up to 2^20
inline constexpr double kTiny = 0x1p-27;
inline constexpr double kToInt = 0x1.8p52;  // adding and subtracting it rounds to an integer
inline constexpr double kInvPio2 = 6.36619772367581382433e-01;
inline constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_1t = 6.07710050650619224932e-11;
inline constexpr double kPio2_2 = 6.07710050630396597660e-11, kPio2_2t = 2.02226624879595063154e-21;
inline constexpr double kPio2_3 = 2.02226624871116645580e-21, kPio2_3t = 8.47842766036889956997e-32;

// sin(x) for |x| <= pi/4 (k_sin.c, iy = 0)
template <class T>
T sin_kernel(T x) {
  const T z = x * x, w = z * z;
  const T r = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
  return x + z * x * (kS1 + z * r);
}
// sin(x + y) for |x + y| <= pi/4, y the tail of x (k_sin.c, iy = 1)
template <class T>
T sin_kernel(T x, T y) {
  const T z = x * x, w = z * z;
  const T r = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
  const T v = z * x;
  return x - ((z * (0.5 * y - v * r) - y) - v * kS1);
}
// cos(x + y) for |x + y| <= pi/4, y the tail of x (k_cos.c; y = 0 without a tail)
template <class T>
T cos_kernel(T x, T y) {
  const T z = x * x, w = z * z;
  const T r = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
  const T hz = 0.5 * z;
  const T u = 1.0 - hz;
  return u + (((1.0 - u) - hz) + (z * r - x * y));
}
template <class T>
T cos_kernel(T x) {
  const T z = x * x, w = z * z;
  const T r = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
  const T hz = 0.5 * z;
  const T u = 1.0 - hz;
  return u + (((1.0 - u) - hz) + z * r);
}

// sin and cos of x = n pi/2 + y for pi/4 < |x| < kMaxReduced (e_rem_pio2.c's medium case)
template <class T>
SinCosOf<T> reduced_sin_cos(T x) {
  // n = nearest integer to x / (pi/2) (n mod 4 is in the low bits of n_biased); r - w = x - n pi/2
  // to 85 bits
  const T n_biased = x * kInvPio2 + kToInt;
  const T fn = n_biased - kToInt;
  T r = x - fn * kPio2_1;
  T w = fn * kPio2_1t;
  T y0 = r - w;
  // where the subtraction cancelled more than 16 (49) bits (the exponent of y0 is that far below
  // the exponent of x), take off further pieces of pi/2
  const T x_exponent = exponent_floor(x);
  const auto cancelled = abs(y0) < x_exponent * 0x1p-16;
  if (any_lane(cancelled)) {
    T t = r;
    T w2 = fn * kPio2_2;
    T r2 = t - w2;
    w2 = fn * kPio2_2t - ((t - r2) - w2);
    T y02 = r2 - w2;
    const auto cancelled_more = cancelled && abs(y02) < x_exponent * 0x1p-49;
    if (any_lane(cancelled_more)) {
      t = r2;
      T w3 = fn * kPio2_3;
      const T r3 = t - w3;
      w3 = fn * kPio2_3t - ((t - r3) - w3);
      const T y03 = r3 - w3;
      r2 = select(cancelled_more, r3, r2);
      w2 = select(cancelled_more, w3, w2);
      y02 = select(cancelled_more, y03, y02);
    }
    r = select(cancelled, r2, r);
    w = select(cancelled, w2, w);
    y0 = select(cancelled, y02, y0);
  }
  const T y1 = (r - y0) - w;
  const T s = sin_kernel(y0, y1), c = cos_kernel(y0, y1);
  // by the quadrant n mod 4: (s, c), (c, -s), (-s, -c), (-c, s)
  const T quadrant = quadrant_bits(n_biased);
  const auto odd = quadrant == 1.0 || quadrant == 3.0;
  const T sin_base = select(odd, c, s), cos_base = select(odd, s, c);
  return {select(quadrant >= 2.0, -sin_base, sin_base),
          select(quadrant == 1.0 || quadrant == 2.0, -cos_base, cos_base)};
}

}  // namespace sincos_detail

/// sin and cos of x, lane by lane the same bits for every lane type T.
template <class T>
SinCosOf<T> sin_cos(T x) {
  using namespace sincos_detail;
  const T ax = abs(x);
  const auto tiny = ax < kTiny;
  const auto small = ax <= kPio4;
  const auto in_range = ax < kMaxReduced;  // false for inf and NaN
  SinCosOf<T> out{x, T(1.0)};              // the tiny case
  if (any_lane(!small && in_range)) out = reduced_sin_cos(x);
  if (any_lane(small && !tiny)) {
    out.sin = select(small, sin_kernel(x), out.sin);
    out.cos = select(small, cos_kernel(x), out.cos);
  }
  out.sin = select(tiny, x, out.sin);
  out.cos = select(tiny, T(1.0), out.cos);
  if (!all_lanes(in_range)) {
    out.sin = map_lanes(!in_range, x, out.sin, [](double v) { return std::sin(v); });
    out.cos = map_lanes(!in_range, x, out.cos, [](double v) { return std::cos(v); });
  }
  return out;
}

}  // namespace lrwalk::core::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
