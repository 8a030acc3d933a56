// ControllerLanes (controller_lanes.hpp): controller-inl.hpp's template instantiated on Highway
// vectors once per compiled instruction set (hwy/foreach_target.h), one genotype per lane.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/control/controller_lanes.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>

#include <cstddef>

#include "lrwalk/control/controller_lanes.hpp"
#include "src/control/controller-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::control::HWY_NAMESPACE {

namespace {

// the parameters of kLanes slots from `off` on, for controller_compute_t
struct DenseLanes {
  const ControllerLanes::Arrays& a;
  std::size_t stride, off;
  int ni, nn;
  Lanes at(const std::vector<double>& v, std::size_t row) const { return load(&v[row * stride + off]); }
  Lanes scale(int i) const { return at(a.scale, i); }
  Lanes shift(int i) const { return at(a.shift, i); }
  LaneMask blending(Lanes t_s) const { return t_s < t_init(); }
  Lanes t_init() const { return at(a.t_init_s, 0); }
  // the inputs some lane of the register's group connects, in order (Arrays::any_input); where
  // a lane does not connect one, it keeps its sum (select), so each lane adds exactly its
  // genotype's sparse row in input order
  Lanes row_sum(int n, const Lanes* x, LaneMask blending, Lanes a_blend) const {
    Lanes sum = 0.0;
    const bool any_blending = any_lane(blending);
    const std::size_t group_row =
        off / ControllerLanes::kGroupSlots * static_cast<std::size_t>(nn) + static_cast<std::size_t>(n);
    const int* input = &a.any_input[group_row * static_cast<std::size_t>(ni)];
    for (int k = 0, end = a.any_count[group_row]; k < end; ++k) {
      const int i = input[k];
      const std::size_t row = static_cast<std::size_t>(n * ni + i);
      const LaneMask on = at(a.connected, row) != 0.0;
      if (!any_lane(on)) continue;  // a register narrower than the group
      const Lanes walk = at(a.walk, row);
      Lanes w = walk;
      if (any_blending) w = select(blending, (1.0 - a_blend) * at(a.init, row) + a_blend * walk, walk);
      sum = select(on, sum + w * x[i], sum);
    }
    return sum;
  }
  Lanes output_scale() const { return at(a.output_scale, 0); }
  LaneMask angle_output() const { return at(a.angle_output, 0) != 0.0; }
  Lanes kp(int n) const { return at(a.kp, n); }
  Lanes kd(int n) const { return at(a.kd, n); }
};

}  // namespace

void controllers_target(const ChannelLayout& layout, const ControllerLanes::Arrays& a,
                        std::size_t slots, std::size_t stride, const double* t_s,
                        const double* raw, double* torque) {
  const int ni = layout.num_inputs(), nn = layout.num_networks();
  for (std::size_t off = 0; off < slots; off += kLanes) {
    Lanes r[LinearReactiveController::kMaxInputs], out[LinearReactiveController::kMaxInputs];
    for (int i = 0; i < ni; ++i) r[i] = load(raw + static_cast<std::size_t>(i) * stride + off);
    controller_compute_t<Lanes>(layout, DenseLanes{a, stride, off, ni, nn}, load(t_s + off), r, out);
    for (int n = 0; n < nn; ++n) store(out[n], torque + static_cast<std::size_t>(n) * stride + off);
  }
}

}  // namespace lrwalk::control::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <limits>
#include <stdexcept>

namespace lrwalk::control {

HWY_EXPORT(controllers_target);

ControllerLanes::ControllerLanes(const ChannelLayout& layout, std::size_t slots)
    : layout_(layout), slots_(slots), stride_((slots + kGroupSlots - 1) / kGroupSlots * kGroupSlots) {
  const auto ni = static_cast<std::size_t>(layout.num_inputs());
  const auto nn = static_cast<std::size_t>(layout.num_networks());
  a_.scale.assign(ni * stride_, 0.0);
  a_.shift.assign(ni * stride_, 0.0);
  a_.connected.assign(nn * ni * stride_, 0.0);
  a_.walk.assign(nn * ni * stride_, 0.0);
  a_.init.assign(nn * ni * stride_, 0.0);
  a_.t_init_s.assign(stride_, -std::numeric_limits<double>::infinity());
  a_.output_scale.assign(stride_, 0.0);
  a_.angle_output.assign(stride_, 0.0);
  a_.kp.assign(nn * stride_, 0.0);
  a_.kd.assign(nn * stride_, 0.0);
  a_.any_count.assign(stride_ / kGroupSlots * nn, 0);
  a_.any_input.assign(stride_ / kGroupSlots * nn * ni, 0);
}

void ControllerLanes::set(std::size_t slot, const LinearReactiveController& controller) {
  const Genotype& g = controller.genotype();
  if (slot >= slots_) throw std::invalid_argument("ControllerLanes::set: no such slot");
  if (g.layout.num_inputs() != layout_.num_inputs() ||
      g.layout.num_networks() != layout_.num_networks())
    throw std::invalid_argument("ControllerLanes::set: the genotype's layout differs");
  const int ni = layout_.num_inputs(), nn = layout_.num_networks();
  const auto at = [&](std::vector<double>& v, int row) -> double& {
    return v[static_cast<std::size_t>(row) * stride_ + slot];
  };
  for (int i = 0; i < ni; ++i) {
    at(a_.scale, i) = g.normalisation.scale[i];
    at(a_.shift, i) = g.normalisation.shift[i];
  }
  // the weights as compute() reads them (controller.cpp): init is walk without gait initiation
  for (int n = 0; n < nn; ++n)
    for (int i = 0; i < ni; ++i) {
      const int row = n * ni + i;
      at(a_.connected, row) = g.mask(n, i) ? 1.0 : 0.0;
      at(a_.walk, row) = g.w_walk(n, i);
      at(a_.init, row) = g.gait_initiation ? g.w_init(n, i) : g.w_walk(n, i);
    }
  at(a_.t_init_s, 0) = g.gait_initiation ? g.t_init_s : -std::numeric_limits<double>::infinity();
  at(a_.output_scale, 0) = g.output_scale;
  const bool angle = g.output == OutputMode::angle;
  at(a_.angle_output, 0) = angle ? 1.0 : 0.0;
  for (int n = 0; n < nn; ++n) {
    at(a_.kp, n) = angle ? g.kp[n] : 0.0;
    at(a_.kd, n) = angle ? g.kd[n] : 0.0;
  }
  // the inputs the slot's group connects, anew from all its slots
  const std::size_t group = slot / kGroupSlots;
  for (int n = 0; n < nn; ++n) {
    const std::size_t group_row = group * static_cast<std::size_t>(nn) + static_cast<std::size_t>(n);
    int count = 0;
    for (int i = 0; i < ni; ++i) {
      const double* c = &a_.connected[static_cast<std::size_t>(n * ni + i) * stride_ + group * kGroupSlots];
      bool any = false;
      for (std::size_t k = 0; k < kGroupSlots; ++k) any = any || c[k] != 0.0;
      if (any) a_.any_input[group_row * static_cast<std::size_t>(ni) + static_cast<std::size_t>(count++)] = i;
    }
    a_.any_count[group_row] = count;
  }
}

void ControllerLanes::compute(const core::SimdTarget& target, std::span<const double> t_s,
                              std::span<const double> raw, std::span<double> torque_Nm) const {
  const auto ni = static_cast<std::size_t>(layout_.num_inputs());
  const auto nn = static_cast<std::size_t>(layout_.num_networks());
  if (t_s.size() < stride_ || raw.size() < ni * stride_ || torque_Nm.size() < nn * stride_)
    throw std::invalid_argument("ControllerLanes::compute: arrays smaller than the slots' stride");
  const auto fn = core::target_entry(HWY_DISPATCH_TABLE(controllers_target), target.hwy_target);
  if (fn == nullptr)
    throw std::invalid_argument("ControllerLanes::compute: target " + target.name + " not compiled");
  fn(layout_, a_, slots_, stride_, t_s.data(), raw.data(), torque_Nm.data());
}

}  // namespace lrwalk::control
#endif  // HWY_ONCE
