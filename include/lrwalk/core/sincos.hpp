// Deterministic sin and cos (fdlibm's method in plain IEEE double arithmetic): the same bits on
// every x86-64 machine and, lane by lane, in the SIMD kernels. The kernel is core/sincos-inl.hpp
// (one template for double and for Highway vectors); this is its double instantiation.
#pragma once

#include <cstddef>

namespace lrwalk::core {

/// sin and cos of one angle (of every lane of a lane type, core/lanes.hpp).
template <class T>
struct SinCosOf {
  T sin, cos;
};
using SinCos = SinCosOf<double>;

/// sin and cos of x: below 1 ulp from the exact values, exact for |x| < 2^-27; beyond
/// |x| = 1.5e6 rad and for inf and NaN the C library's std::sin and std::cos.
SinCos sin_cos(double x);

struct SimdTarget;
/// sin and cos of x[0..n) into s and c, kLanes at a time with the kernel compiled for target
/// (core/simd.hpp): the bits of sin_cos(x[i]) for every i (tests and benchmarks).
void sin_cos_lanes(const SimdTarget& target, const double* x, double* s, double* c,
                   std::size_t n);

}  // namespace lrwalk::core
