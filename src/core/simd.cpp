#include "lrwalk/core/simd.hpp"

#include <hwy/highway.h>

namespace lrwalk::core {

std::vector<SimdTarget> supported_simd_targets() {
  // widest first; only what this build compiled (HWY_TARGETS) and this CPU runs
  struct Known {
    std::int64_t target;
    const char* name;
    std::size_t lanes;
  };
  static constexpr Known kKnown[] = {{HWY_AVX3_DL, "avx512dl", 8}, {HWY_AVX3, "avx512", 8},
                                     {HWY_AVX2, "avx2", 4},        {HWY_SSE4, "sse4", 2},
                                     {HWY_SSSE3, "ssse3", 2},      {HWY_EMU128, "emu128", 2},
                                     {HWY_SCALAR, "scalar", 1}};
  const std::int64_t available = hwy::SupportedTargets() & HWY_TARGETS;
  std::vector<SimdTarget> out;
  for (const Known& k : kKnown)
    if (available & k.target) out.push_back({k.target, k.name, k.lanes});
  return out;
}

SimdTarget best_simd_target() { return supported_simd_targets().front(); }

std::string describe(const SimdTarget& target) {
  return target.name + " x " + std::to_string(target.lanes) + " lanes";
}

}  // namespace lrwalk::core
