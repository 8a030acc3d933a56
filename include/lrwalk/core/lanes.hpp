// The scalar lane type: the vocabulary in which lrwalk writes numerical kernels that run both on
// one double and on a SIMD register of doubles (docs/ARCHITECTURE.md, "SIMD lanes").
//
// A kernel is a template over a value type T (double here; core/hwy_lanes-inl.hpp's Lanes for
// a Highway vector) whose comparisons give a mask type (bool here). It uses +, -, *, / and
// unary -, comparisons, &&, || and ! on masks, and these functions, found by ordinary lookup for
// double and by argument-dependent lookup for Lanes:
//   select(m, a, b)    a where m holds, else b (both are evaluated)
//   any_lane(m)        whether m holds in some lane (guards work that no lane may need)
//   all_lanes(m)       whether m holds in every lane
//   abs(x), sqrt(x), copysign(magnitude, sign)
//   exponent_floor(x)  the power of two 2^floor(log2 |x|) of a normal x (its exponent bits)
//   quadrant_bits(x)   the low two bits of the bit pattern of x, as a value of T (0, 1, 2, 3)
//   map_lanes(m, x, otherwise, f)  f(x) (a scalar function) in the lanes where m holds, else
//                      otherwise: the rare lanes that need a library call or a table look-up
// Every operation is one IEEE-754 operation per lane (no fused multiply-add, no library call),
// so an instantiation on Lanes gives every lane the bits of the double instantiation.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace lrwalk::core {

inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool select(bool m, bool a, bool b) { return m ? a : b; }
inline bool any_lane(bool m) { return m; }
inline bool all_lanes(bool m) { return m; }
inline double abs(double x) { return std::abs(x); }
inline double sqrt(double x) { return std::sqrt(x); }
inline double copysign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline double exponent_floor(double x) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & 0x7ff0000000000000ULL);
}
inline double quadrant_bits(double x) {
  return static_cast<double>(std::bit_cast<std::uint64_t>(x) & 3U);
}

template <class F>
double map_lanes(bool m, double x, double otherwise, F f) {
  return m ? f(x) : otherwise;
}

}  // namespace lrwalk::core
