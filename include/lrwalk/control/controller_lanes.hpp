// Many linear reactive controllers evaluated together on SIMD lanes: one genotype per slot, kept
// structure-of-arrays (slot fastest), so that a register holds one weight of kLanes genotypes.
// The arithmetic is controller-inl.hpp's template, also LinearReactiveController::compute's:
// every slot's outputs are the bits compute() gives for its genotype, on every target.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/layout.hpp"
#include "lrwalk/core/simd.hpp"

namespace lrwalk::control {

class ControllerLanes {
 public:
  /// `slots` controllers of `layout` (each slot zero until set).
  ControllerLanes(const ChannelLayout& layout, std::size_t slots);

  /// Slot `slot` takes the controller's genotype; std::invalid_argument if its layout differs.
  void set(std::size_t slot, const LinearReactiveController& controller);

  /// Distance between slot-major rows of the arrays of compute (slots rounded up to whole
  /// registers of every target).
  std::size_t stride() const { return stride_; }

  /// compute() of every slot's controller: t_s[s] the slot's time, raw[i * stride() + s] its raw
  /// sensor value i (layout order), out torque_Nm[n * stride() + s] its network output n. Slots
  /// never set give meaningless outputs.
  void compute(const core::SimdTarget& target, std::span<const double> t_s,
               std::span<const double> raw, std::span<double> torque_Nm) const;

  /// The arrays, slot fastest (controller_lanes.cpp's kernel reads them).
  struct Arrays {
    std::vector<double> scale, shift;          ///< [input][slot]
    std::vector<double> connected, walk, init;  ///< [network][input][slot]; connected 1 or 0
    std::vector<double> t_init_s;              ///< -inf without gait initiation
    std::vector<double> output_scale, angle_output;  ///< angle_output 1 or 0
    std::vector<double> kp, kd;                ///< [network][slot]
    /// Per group of kGroupSlots slots and network n (index group * networks + n): how many
    /// inputs some slot of the group connects (any_count) and which, in input order
    /// (any_input[(group * networks + n) * inputs + k]), so that a register skips the inputs none
    /// of its lanes connects without testing each (an LPD row has 3 of 16).
    std::vector<int> any_count, any_input;
  };
  /// Slots per group of Arrays::any_count: the widest register's lanes (8 doubles), so that every
  /// target's register of slots lies in one group.
  static constexpr std::size_t kGroupSlots = 8;

 private:
  ChannelLayout layout_;
  std::size_t slots_, stride_;
  Arrays a_;
};

}  // namespace lrwalk::control
