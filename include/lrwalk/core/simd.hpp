// The instruction sets lrwalk's SIMD kernels are compiled for, and the choice among them.
//
// The kernels (core/sincos-inl.hpp, model2d/dynamics-inl.hpp) are templates over a lane type; a
// kernel file instantiates them once per Highway target with hwy/foreach_target.h (AVX-512,
// AVX2, SSE4 and SSSE3 with this build's -march=x86-64-v2 baseline) and exports them with
// HWY_EXPORT. A SimdTarget names one of those; the CPU's widest is picked at start-up
// (docs/ARCHITECTURE.md, "SIMD lanes").
#pragma once

#include <cstddef>
#include <cstdint>
#include <hwy/targets.h>
#include <string>
#include <vector>

namespace lrwalk::core {

/// One compiled instruction set.
struct SimdTarget {
  std::int64_t hwy_target = 0;  ///< Highway's target bit (HWY_AVX3, HWY_AVX2, ...)
  std::string name;             ///< "avx512", "avx2", "sse4", "ssse3"
  std::size_t lanes = 1;        ///< doubles per register
};

/// The compiled targets this CPU can run, widest first (never empty: the baseline is compiled).
std::vector<SimdTarget> supported_simd_targets();
/// The widest of them.
SimdTarget best_simd_target();
/// "avx512 x 8 lanes" style, for --version and progress lines.
std::string describe(const SimdTarget& target);

/// The entry of a HWY_EXPORT dispatch table (HWY_DISPATCH_TABLE(F)) compiled for `target`
/// (one of supported_simd_targets()), nullptr if it was not compiled.
template <class Fn, std::size_t N>
Fn target_entry(Fn const (&table)[N], std::int64_t target) {
  if constexpr (N == 1) {
    return target == HWY_STATIC_TARGET ? table[0] : nullptr;
  } else {
    // the table's layout (hwy/targets.h, ChosenTarget): entry 0 initialises, then one entry per
    // dynamic target in the order of the HWY_CHOSEN_TARGET_SHIFT bits, the emulated one last
    const std::int64_t bits = (target == HWY_EMU128 || target == HWY_SCALAR)
                                  ? HWY_CHOSEN_TARGET_MASK_SCALAR
                                  : HWY_CHOSEN_TARGET_SHIFT(target);
    if (bits == 0) return nullptr;
    return table[hwy::Num0BitsBelowLS1Bit_Nonzero64(static_cast<std::uint64_t>(bits))];
  }
}

}  // namespace lrwalk::core
