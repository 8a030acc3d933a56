// ControllerLanes (control/controller_lanes.hpp) against LinearReactiveController::compute: on
// random genotypes (LPD, FIL and random masks; torque and angle output; with and without gait
// initiation) and random sensor values at times before, at and after t_init, every slot's
// outputs equal compute()'s bit for bit on every compiled SIMD target, for slots set, reset and
// never set beside them;
// and it rejects a slot beyond its count and arrays shorter than its stride.
#include "lrwalk/control/controller_lanes.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::control {
namespace {

Genotype random_genotype(const ChannelLayout& layout, Rng& rng, int kind) {
  // LPD, FIL, or LPD with random further connections
  ConnectionMask mask = kind % 3 == 1 ? ConnectionMask::fil(layout) : ConnectionMask::lpd(layout);
  if (kind % 3 == 2)
    for (int n = 0; n < layout.num_networks(); ++n)
      for (int i = 0; i < layout.num_inputs(); ++i)
        if (rng.bernoulli(0.4)) mask.set(n, i, true);
  const OutputMode output = kind % 4 == 3 ? OutputMode::angle : OutputMode::torque;
  Genotype g = Genotype::zeros(layout, mask, output, kind % 5 != 4);
  for (int n = 0; n < layout.num_networks(); ++n) {
    for (int i = 0; i < layout.num_inputs(); ++i) {
      g.w_walk(n, i) = rng.uniform(-2.0, 2.0);
      g.w_init(n, i) = rng.uniform(-2.0, 2.0);
    }
    if (output == OutputMode::angle) {
      g.kp[static_cast<std::size_t>(n)] = rng.uniform(0.0, 300.0);
      g.kd[static_cast<std::size_t>(n)] = rng.uniform(0.0, 30.0);
    }
  }
  g.t_init_s = rng.uniform(0.0, 2.0);
  g.output_scale = rng.uniform(0.5, 150.0);
  for (std::size_t i = 0; i < g.normalisation.scale.size(); ++i) {
    g.normalisation.scale[i] *= rng.uniform(0.5, 2.0);
    g.normalisation.shift[i] += rng.uniform(-0.3, 0.3);
  }
  g.apply_mask();
  return g;
}

TEST(ControllerLanes, EverySlotGetsComputesBitsOnEveryTarget) {
  const ChannelLayout& layout = trial::sensor_layout();
  const int ni = layout.num_inputs(), nn = layout.num_networks();
  constexpr std::size_t kSlots = 11;  // not a whole number of registers
  Rng rng(StreamPurpose::test, {31, 1});
  for (const core::SimdTarget& target : core::supported_simd_targets()) {
    ControllerLanes lanes(layout, kSlots);
    const std::size_t stride = lanes.stride();
    ASSERT_GE(stride, kSlots);
    std::vector<std::vector<Genotype>> history(kSlots);  // slot 7 is never set
    for (int round = 0; round < 4; ++round) {
      // set (or reset) some slots with new genotypes
      std::vector<LinearReactiveController> controllers;
      std::vector<std::size_t> slot_of;
      std::vector<bool> fresh(kSlots, false);
      for (std::size_t s = 0; s < kSlots; ++s) {
        if (s == 7 || (round > 0 && rng.bernoulli(0.5))) continue;
        history[s].push_back(random_genotype(layout, rng, static_cast<int>(s) + round));
        fresh[s] = true;
      }
      for (std::size_t s = 0; s < kSlots; ++s)
        if (!history[s].empty()) {
          controllers.emplace_back(history[s].back());
          slot_of.push_back(s);
        }
      // only the new genotypes are set: the others keep what they were set to before
      for (std::size_t c = 0; c < controllers.size(); ++c)
        if (fresh[slot_of[c]]) lanes.set(slot_of[c], controllers[c]);
      for (int sample = 0; sample < 50; ++sample) {
        std::vector<double> t(stride, 0.0), raw(static_cast<std::size_t>(ni) * stride, 0.0),
            out(static_cast<std::size_t>(nn) * stride, 0.0);
        for (std::size_t c = 0; c < controllers.size(); ++c) {
          const Genotype& g = controllers[c].genotype();
          const double u = rng.uniform(0.0, 1.0);
          // before, exactly at, and after t_init (and t = 0)
          t[slot_of[c]] = sample % 7 == 0 ? 0.0 : sample % 7 == 1 ? g.t_init_s : 2.5 * u;
          for (int i = 0; i < ni; ++i) raw[i * stride + slot_of[c]] = rng.uniform(-3.0, 3.0);
        }
        lanes.compute(target, t, raw, out);
        for (std::size_t c = 0; c < controllers.size(); ++c) {
          const std::size_t s = slot_of[c];
          std::vector<double> r(static_cast<std::size_t>(ni)), expected(static_cast<std::size_t>(nn));
          for (int i = 0; i < ni; ++i) r[static_cast<std::size_t>(i)] = raw[i * stride + s];
          controllers[c].compute(t[s], r, expected);
          for (int n = 0; n < nn; ++n)
            ASSERT_EQ(std::bit_cast<std::uint64_t>(expected[static_cast<std::size_t>(n)]),
                      std::bit_cast<std::uint64_t>(out[n * stride + s]))
                << core::describe(target) << ", round " << round << ", slot " << s << ", network " << n
                << ": " << expected[static_cast<std::size_t>(n)] << " vs " << out[n * stride + s];
        }
      }
    }
  }
}

TEST(ControllerLanes, RejectsSlotsBeyondItsCountAndShortArrays) {
  const ChannelLayout& layout = trial::sensor_layout();
  ControllerLanes lanes(layout, 3);
  EXPECT_EQ(lanes.stride(), 8u);
  std::vector<double> t(8), raw(8 * static_cast<std::size_t>(layout.num_inputs())), out(3);
  EXPECT_THROW(lanes.compute(core::best_simd_target(), t, raw, out), std::invalid_argument);
  Rng rng(StreamPurpose::test, {31, 2});
  const LinearReactiveController c(random_genotype(layout, rng, 1));
  EXPECT_THROW(lanes.set(3, c), std::invalid_argument);
}

}  // namespace
}  // namespace lrwalk::control
