// The SIMD lane type: a Highway vector of doubles (the widest of the target being compiled) with
// the operators and functions of core/lanes.hpp, so that a kernel template written for double
// runs on kLanes walkers at once and gives each lane the double instantiation's bits (plain +, -,
// *, /, sqrt: one correctly rounded IEEE operation per lane; never MulAdd, which fuses).
//
// A Highway per-target header: included once per target by files that use hwy/foreach_target.h
// (or once, for the static target, by files that do not); its names live in
// lrwalk::core::HWY_NAMESPACE (N_AVX3, N_AVX2, N_SSE4, ...), one copy compiled per instruction set.

// Per-target include guard (the Highway idiom): toggled by foreach_target.h for each target.
#if defined(LRWALK_CORE_HWY_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LRWALK_CORE_HWY_LANES_INL_H_
#undef LRWALK_CORE_HWY_LANES_INL_H_
#else
#define LRWALK_CORE_HWY_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <bit>
#include <cstddef>
#include <cstdint>

#include "lrwalk/core/lanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::core::HWY_NAMESPACE {

// the double overloads beside the Lanes ones, so that a kernel finds both
using core::abs;
using core::all_lanes;
using core::any_lane;
using core::copysign;
using core::exponent_floor;
using core::map_lanes;
using core::quadrant_bits;
using core::select;
using core::sqrt;

namespace hn = hwy::HWY_NAMESPACE;
using LaneTag = hn::ScalableTag<double>;
using LaneBitsTag = hn::RebindToUnsigned<LaneTag>;
using LaneIntTag = hn::RebindToSigned<LaneTag>;

/// Doubles per register on this target (8 for AVX-512, 4 for AVX2, 2 for SSE).
inline constexpr std::size_t kLanes = hn::MaxLanes(LaneTag());

/// A per-lane condition (the mask type of Lanes' comparisons).
struct LaneMask {
  hn::Mask<LaneTag> m;
};
/// kLanes doubles, one per walker.
struct Lanes {
  hn::Vec<LaneTag> v;
  Lanes() = default;
  Lanes(double s) : v(hn::Set(LaneTag(), s)) {}  // NOLINT: a constant broadcast to every lane
  explicit Lanes(hn::Vec<LaneTag> x) : v(x) {}
};

inline Lanes load(const double* p) { return Lanes(hn::LoadU(LaneTag(), p)); }
inline void store(Lanes x, double* p) { hn::StoreU(x.v, LaneTag(), p); }
/// Bit i of `bits` is lane i (a walker's bool collected without a round trip through memory,
/// which would stall the wide load on the narrow stores).
inline LaneMask mask_from_bits(unsigned bits) {
  const std::uint8_t b[8] = {static_cast<std::uint8_t>(bits), 0, 0, 0, 0, 0, 0, 0};
  return {hn::LoadMaskBits(LaneTag(), b)};
}
inline unsigned mask_bits(LaneMask m) {
  std::uint8_t b[8] = {};
  hn::StoreMaskBits(LaneTag(), m.m, b);
  return b[0];
}
inline LaneMask load_mask(const bool* p) {
  unsigned bits = 0;
  for (std::size_t i = 0; i < kLanes; ++i) bits |= static_cast<unsigned>(p[i]) << i;
  return mask_from_bits(bits);
}
inline void store_mask(LaneMask m, bool* p) {
  const unsigned bits = mask_bits(m);
  for (std::size_t i = 0; i < kLanes; ++i) p[i] = ((bits >> i) & 1U) != 0;
}

// Gathers are plain loads lane by lane through an aligned buffer, not vgatherqpd: that costs ~30
// cycles a register on CPUs with the Gather Data Sampling mitigation (perf on BM_WalkerStep: 37 %
// of a batched step went to the gathers and scatters of the walkers' states), the scalar moves a
// few (the same bits either way: data is only moved).
/// The double at byte_offset[i] bytes from base in every lane (gather's plain loads).
inline Lanes gather_bytes(const double* base, hn::Vec<LaneIntTag> byte_offset) {
  alignas(64) std::int64_t off[kLanes];
  alignas(64) double v[kLanes];
  hn::Store(byte_offset, LaneIntTag(), off);
  const char* b = reinterpret_cast<const char*>(base);
  for (std::size_t k = 0; k < kLanes; ++k) v[k] = *reinterpret_cast<const double*>(b + off[k]);
  return Lanes(hn::Load(LaneTag(), v));
}

inline Lanes operator+(Lanes a, Lanes b) { return Lanes(hn::Add(a.v, b.v)); }
inline Lanes operator-(Lanes a, Lanes b) { return Lanes(hn::Sub(a.v, b.v)); }
inline Lanes operator*(Lanes a, Lanes b) { return Lanes(hn::Mul(a.v, b.v)); }
inline Lanes operator/(Lanes a, Lanes b) { return Lanes(hn::Div(a.v, b.v)); }
inline Lanes operator-(Lanes a) { return Lanes(hn::Neg(a.v)); }
inline Lanes& operator+=(Lanes& a, Lanes b) { return a = a + b; }
inline Lanes& operator-=(Lanes& a, Lanes b) { return a = a - b; }
inline Lanes& operator*=(Lanes& a, Lanes b) { return a = a * b; }

inline LaneMask operator<(Lanes a, Lanes b) { return {hn::Lt(a.v, b.v)}; }
inline LaneMask operator<=(Lanes a, Lanes b) { return {hn::Le(a.v, b.v)}; }
inline LaneMask operator>(Lanes a, Lanes b) { return {hn::Gt(a.v, b.v)}; }
inline LaneMask operator>=(Lanes a, Lanes b) { return {hn::Ge(a.v, b.v)}; }
inline LaneMask operator==(Lanes a, Lanes b) { return {hn::Eq(a.v, b.v)}; }
inline LaneMask operator!=(Lanes a, Lanes b) { return {hn::Ne(a.v, b.v)}; }
// (both sides are always evaluated, as in any SIMD code)
inline LaneMask operator&&(LaneMask a, LaneMask b) { return {hn::And(a.m, b.m)}; }
inline LaneMask operator||(LaneMask a, LaneMask b) { return {hn::Or(a.m, b.m)}; }
inline LaneMask operator!(LaneMask a) { return {hn::Not(a.m)}; }

inline Lanes select(LaneMask m, Lanes a, Lanes b) { return Lanes(hn::IfThenElse(m.m, a.v, b.v)); }
inline LaneMask select(LaneMask m, LaneMask a, LaneMask b) {
  return {hn::Or(hn::And(m.m, a.m), hn::AndNot(m.m, b.m))};
}
inline bool any_lane(LaneMask m) { return !hn::AllFalse(LaneTag(), m.m); }
inline bool all_lanes(LaneMask m) { return hn::AllTrue(LaneTag(), m.m); }
inline Lanes abs(Lanes x) { return Lanes(hn::Abs(x.v)); }
inline Lanes sqrt(Lanes x) { return Lanes(hn::Sqrt(x.v)); }
inline Lanes copysign(Lanes magnitude, Lanes sign) {
  return Lanes(hn::CopySign(magnitude.v, sign.v));
}
inline Lanes exponent_floor(Lanes x) {
  const auto bits = hn::And(hn::BitCast(LaneBitsTag(), x.v),
                            hn::Set(LaneBitsTag(), 0x7ff0000000000000ULL));
  return Lanes(hn::BitCast(LaneTag(), bits));
}
inline Lanes quadrant_bits(Lanes x) {
  const auto bits = hn::And(hn::BitCast(LaneIntTag(), x.v), hn::Set(LaneIntTag(), 3));
  return Lanes(hn::ConvertTo(LaneTag(), bits));
}
template <class F>
Lanes map_lanes(LaneMask m, Lanes x, Lanes otherwise, F f) {
  alignas(64) double xs[kLanes], out[kLanes];
  hn::Store(x.v, LaneTag(), xs);
  hn::Store(otherwise.v, LaneTag(), out);
  const unsigned bits = mask_bits(m);
  for (std::size_t i = 0; i < kLanes; ++i)
    if ((bits >> i) & 1U) out[i] = f(xs[i]);
  return Lanes(hn::Load(LaneTag(), out));
}

}  // namespace lrwalk::core::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
