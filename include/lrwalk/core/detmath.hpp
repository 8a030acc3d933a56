// Deterministic log, exp and asin: plain IEEE double arithmetic (no FMA, no libm), so that every
// result that reaches an output has the same bits on every x86-64 machine and C library
// (issue 14). sin and cos are in core/sincos.hpp. log and exp follow fdlibm's methods (Sun
// Microsystems 1993: argument reduction by powers of two / multiples of ln 2, then a minimax
// polynomial); they are below 1 ulp from the exact values (tests/detmath_test.cpp).
#pragma once

namespace lrwalk::core {

/// Natural logarithm: log(+0) = -inf, log(x < 0) = NaN, log(inf) = inf, NaN -> NaN.
double log(double x);
/// e^x: overflows to inf above 709.78, underflows to 0 below -745.13, NaN -> NaN.
double exp(double x);
/// Arc sine for |y| <= 0.5 (Newton's iteration on core::sin_cos, within 2 ulp of the exact
/// value); beyond that the C library's std::asin (only the standing pose uses it, with |y| < 0.1).
double asin(double y);

}  // namespace lrwalk::core
