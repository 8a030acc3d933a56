// sin_cos(double) and the batched sin_cos_lanes (core/sincos.hpp), from the one kernel template
// of core/sincos-inl.hpp, compiled once per Highway target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/core/sincos.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>

#include "lrwalk/core/sincos-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::core::HWY_NAMESPACE {

// n angles, kLanes at a time; the tail through a padded register
void sin_cos_lanes_target(const double* x, double* s, double* c, std::size_t n) {
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    const SinCosOf<Lanes> r = sin_cos(load(x + i));
    store(r.sin, s + i);
    store(r.cos, c + i);
  }
  if (i == n) return;
  double xs[kLanes] = {}, ss[kLanes], cs[kLanes];
  for (std::size_t k = 0; i + k < n; ++k) xs[k] = x[i + k];
  const SinCosOf<Lanes> r = sin_cos(load(xs));
  store(r.sin, ss);
  store(r.cos, cs);
  for (std::size_t k = 0; i + k < n; ++k) {
    s[i + k] = ss[k];
    c[i + k] = cs[k];
  }
}

}  // namespace lrwalk::core::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <stdexcept>

#include "lrwalk/core/simd.hpp"
#include "lrwalk/core/sincos.hpp"

namespace lrwalk::core {

HWY_EXPORT(sin_cos_lanes_target);

// the double instantiation, compiled for the static (baseline) target
SinCos sin_cos(double x) { return HWY_STATIC_DISPATCH(sin_cos)(x); }

void sin_cos_lanes(const SimdTarget& target, const double* x, double* s, double* c,
                   std::size_t n) {
  const auto fn = target_entry(HWY_DISPATCH_TABLE(sin_cos_lanes_target), target.hwy_target);
  if (fn == nullptr) throw std::invalid_argument("sin_cos_lanes: target " + target.name + " not compiled");
  fn(x, s, c, n);
}

}  // namespace lrwalk::core
#endif  // HWY_ONCE
