// step_batch (batch.hpp): the integrator-inl.hpp template instantiated on Highway vectors, once
// per compiled instruction set (hwy/foreach_target.h), with the walkers gathered into lanes.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/model2d/batch.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>

#include <cstddef>

#include "lrwalk/model2d/batch.hpp"
#include "src/model2d/integrator-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace lrwalk::model2d::HWY_NAMESPACE {

namespace {

// kLanes walkers, one per lane (the members step() reads and writes, under State2d's names)
struct StateLanes {
  Lanes t_s;
  Lanes q[kNumCoords], qd[kNumCoords];
  ContactStateOf<Lanes> contacts[kNumContactPoints];
};
struct EvalLanes {
  Lanes qdd[kNumCoords];
  Lanes limit_torque_Nm[kNumJoints];
  ContactOf<Lanes> contacts[kNumContactPoints];
};

// one double per walker: lane i is get(i) (the lanes' values moved through an aligned buffer by
// plain loads, which this CPU does faster than vgatherqpd: see hwy_lanes-inl.hpp's gather_bytes)
template <class Get>
Lanes gather_lanes(Get get) {
  alignas(64) double v[kLanes];
  for (std::size_t i = 0; i < kLanes; ++i) v[i] = get(i);
  return Lanes(hn::Load(LaneTag(), v));
}

// one bool per walker: bit i of the mask is walker min(i, used - 1)
template <class Get>
LaneMask gather_mask(std::size_t used, Get get) {
  unsigned bits = 0;
  for (std::size_t i = 0; i < kLanes; ++i) bits |= static_cast<unsigned>(get(i < used ? i : used - 1)) << i;
  return mask_from_bits(bits);
}
// put(i, lane i) for every lane: the lanes beyond a block's walkers repeat its last walker and
// hold its bits, so writing them too writes those bits again (no test of each lane against the
// block's size: the branches cost more than the stores)
template <class Put>
void scatter_mask(LaneMask m, Put put) {
  const unsigned bits = mask_bits(m);
  for (std::size_t i = 0; i < kLanes; ++i) put(i, ((bits >> i) & 1U) != 0);
}
template <class Put>
void scatter(Lanes x, Put put) {
  alignas(64) double v[kLanes];
  store(x, v);
  for (std::size_t i = 0; i < kLanes; ++i) put(i, v[i]);
}

// ev into out[of[i]] (lane i is walker of[i])
void scatter_eval(const EvalLanes& ev, const std::size_t* of, DynamicsEval* out) {
  for (int c = 0; c < kNumCoords; ++c)
    scatter(ev.qdd[c], [&](std::size_t i, double v) { out[of[i]].qdd[c] = v; });
  for (int j = 0; j < kNumJoints; ++j)
    scatter(ev.limit_torque_Nm[j], [&](std::size_t i, double v) { out[of[i]].limit_torque_Nm[j] = v; });
  for (int cp = 0; cp < kNumContactPoints; ++cp) {
    const ContactOf<Lanes>& c = ev.contacts[cp];
    const auto field = [&](Lanes x, auto member) {
      scatter(x, [&](std::size_t i, double v) { member(out[of[i]].contacts[cp]) = v; });
    };
    field(c.px, [](ContactPointResult& r) -> double& { return r.position_m.x(); });
    field(c.py, [](ContactPointResult& r) -> double& { return r.position_m.y(); });
    field(c.vx, [](ContactPointResult& r) -> double& { return r.velocity_mps.x(); });
    field(c.vy, [](ContactPointResult& r) -> double& { return r.velocity_mps.y(); });
    field(c.fx, [](ContactPointResult& r) -> double& { return r.force_N.x(); });
    field(c.fy, [](ContactPointResult& r) -> double& { return r.force_N.y(); });
    field(c.normal_force_N, [](ContactPointResult& r) -> double& { return r.normal_force_N; });
    field(c.tangential_force_N, [](ContactPointResult& r) -> double& { return r.tangential_force_N; });
    field(c.nx, [](ContactPointResult& r) -> double& { return r.normal.x(); });
    field(c.ny, [](ContactPointResult& r) -> double& { return r.normal.y(); });
    field(c.tx, [](ContactPointResult& r) -> double& { return r.tangent.x(); });
    field(c.ty, [](ContactPointResult& r) -> double& { return r.tangent.y(); });
    scatter_mask(c.touching, [&](std::size_t i, bool v) { out[of[i]].contacts[cp].touching = v; });
    scatter_mask(c.sliding, [&](std::size_t i, bool v) { out[of[i]].contacts[cp].sliding = v; });
    scatter_mask(c.normal_damping,
                 [&](std::size_t i, bool v) { out[of[i]].contacts[cp].normal_damping = v; });
    scatter_mask(c.tangential_damping,
                 [&](std::size_t i, bool v) { out[of[i]].contacts[cp].tangential_damping = v; });
  }
}

}  // namespace

void step_batch_target(const Model2d& model, const terrain::Profile* const* grounds,
                       State2d* const* state_of, const Joint6* torques,
                       std::size_t n, const IntegratorConfig& config, bool joint_limits,
                       StepStatus* status, DynamicsEval* evals, ContactFlags* touching,
                       AnklesX* ankle_x) {
  for (std::size_t base = 0; base < n; base += kLanes) {
    const std::size_t used = n - base < kLanes ? n - base : kLanes;
    // lane i is walker base + i (the lanes beyond the end repeat the last walker; they are
    // computed like it and written back as its own bits again, see scatter_mask)
    std::size_t of[kLanes];
    State2d* s[kLanes];
    const terrain::Profile* lane_ground[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) {
      of[i] = base + (i < used ? i : used - 1);
      s[i] = state_of[of[i]];
      lane_ground[i] = grounds[of[i]];
    }
    const LaneGrounds ground = lane_grounds(lane_ground);
    StateLanes lanes;
    Lanes tau[kNumJoints];
    lanes.t_s = gather_lanes([&](std::size_t i) { return s[i]->t_s; });
    for (int c = 0; c < kNumCoords; ++c) {
      lanes.q[c] = gather_lanes([&](std::size_t i) { return s[i]->q[c]; });
      lanes.qd[c] = gather_lanes([&](std::size_t i) { return s[i]->qd[c]; });
    }
    for (int cp = 0; cp < kNumContactPoints; ++cp) {
      lanes.contacts[cp].in_contact = gather_mask(used, [&](std::size_t i) { return s[i]->contacts[cp].in_contact; });
      lanes.contacts[cp].anchor_x_m = gather_lanes([&](std::size_t i) { return s[i]->contacts[cp].anchor_x_m; });
    }
    for (int j = 0; j < kNumJoints; ++j) tau[j] = gather_lanes([&](std::size_t i) { return torques[of[i]][j]; });

    // step
    EvalLanes ev;
    const LaneMask sane = first_order_step_t<Lanes>(model, &ground, lanes, tau, config, joint_limits, ev);

    // scatter
    scatter(lanes.t_s, [&](std::size_t i, double v) { s[i]->t_s = v; });
    for (int c = 0; c < kNumCoords; ++c) {
      scatter(lanes.q[c], [&](std::size_t i, double v) { s[i]->q[c] = v; });
      scatter(lanes.qd[c], [&](std::size_t i, double v) { s[i]->qd[c] = v; });
    }
    for (int cp = 0; cp < kNumContactPoints; ++cp) {
      scatter_mask(lanes.contacts[cp].in_contact, [&](std::size_t i, bool v) { s[i]->contacts[cp].in_contact = v; });
      scatter(lanes.contacts[cp].anchor_x_m, [&](std::size_t i, double v) { s[i]->contacts[cp].anchor_x_m = v; });
    }
    scatter_mask(sane, [&](std::size_t i, bool ok) {
      status[of[i]] = ok ? StepStatus::ok : StepStatus::diverged;
    });
    if (evals != nullptr) scatter_eval(ev, of, evals);
    if (touching != nullptr)
      for (int cp = 0; cp < kNumContactPoints; ++cp)
        scatter_mask(ev.contacts[cp].touching, [&](std::size_t i, bool v) { touching[of[i]][cp] = v; });
    if (ankle_x != nullptr)
      for (int side = 0; side < 2; ++side)
        scatter(ankle_x_t<Lanes>(model, lanes.q, side),
                [&](std::size_t i, double v) { ankle_x[of[i]][side] = v; });
  }
}

}  // namespace lrwalk::model2d::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>
#include <stdexcept>
#include <string>

#include "lrwalk/model2d/kinematics.hpp"

namespace lrwalk::model2d {

HWY_EXPORT(step_batch_target);

namespace {

// the spans' sizes against the states' count n, and every walker's ground (before any walker
// is stepped: a bad call changes nothing)
void check_spans(std::size_t n, std::span<const terrain::Profile* const> grounds,
                 std::size_t torques, std::size_t status, std::size_t evals, std::size_t touching,
                 std::size_t ankle_x) {
  if (grounds.size() != n || torques != n || status != n || (evals != 0 && evals != n) ||
      (touching != 0 && touching != n) || (ankle_x != 0 && ankle_x != n))
    throw std::invalid_argument("step_batch: spans of different sizes");
  for (const terrain::Profile* g : grounds)
    if (g == nullptr) throw std::invalid_argument("step_batch: a walker without ground");
}

// x[base, base + count) (x empty: not wanted, stays empty)
template <class T>
std::span<T> block_of(std::span<T> x, std::size_t base, std::size_t count) {
  return x.empty() ? x : x.subspan(base, count);
}

}  // namespace

void step_batch(const core::SimdTarget& target, const Model2d& model,
                std::span<const terrain::Profile* const> grounds, std::span<State2d> states,
                std::span<const Joint6> torques, const IntegratorConfig& config, bool joint_limits,
                std::span<StepStatus> status, std::span<DynamicsEval> evals,
                std::span<ContactFlags> touching, std::span<AnklesX> ankle_x) {
  check_spans(states.size(), grounds, torques.size(), status.size(), evals.size(),
              touching.size(), ankle_x.size());
  // the pointer form on blocks of kBlock walkers, each handed over by its address: one code
  // path. kBlock is a multiple of every lane count, so the lanes are filled as one call over all
  // walkers would fill them (and each walker's bits do not depend on its lane anyway).
  constexpr std::size_t kBlock = 64;
  State2d* of[kBlock];
  for (std::size_t base = 0; base < states.size(); base += kBlock) {
    const std::size_t count = std::min(kBlock, states.size() - base);
    for (std::size_t i = 0; i < count; ++i) of[i] = &states[base + i];
    step_batch(target, model, grounds.subspan(base, count), std::span<State2d* const>(of, count),
               torques.subspan(base, count), config, joint_limits, status.subspan(base, count),
               block_of(evals, base, count), block_of(touching, base, count),
               block_of(ankle_x, base, count));
  }
}

void step_batch(const core::SimdTarget& target, const Model2d& model,
                std::span<const terrain::Profile* const> grounds,
                std::span<State2d* const> states, std::span<const Joint6> torques,
                const IntegratorConfig& config, bool joint_limits, std::span<StepStatus> status,
                std::span<DynamicsEval> evals, std::span<ContactFlags> touching,
                std::span<AnklesX> ankle_x) {
  const std::size_t n = states.size();
  check_spans(n, grounds, torques.size(), status.size(), evals.size(), touching.size(),
              ankle_x.size());
  for (State2d* s : states)
    if (s == nullptr) throw std::invalid_argument("step_batch: a walker without state");
  if (n == 0) return;
  if (config.method == IntegratorMethod::rk4) {
    for (std::size_t i = 0; i < n; ++i) {
      State2d& s = *states[i];
      DynamicsEval ev;
      status[i] = step(model, grounds[i], s, torques[i], config, joint_limits, &ev);
      if (!evals.empty()) evals[i] = ev;
      if (!touching.empty())
        for (int cp = 0; cp < kNumContactPoints; ++cp) touching[i][cp] = ev.contacts[cp].touching;
      if (!ankle_x.empty()) ankle_x[i] = {ankle_x_m(model, s.q, 0), ankle_x_m(model, s.q, 1)};
    }
    return;
  }
  const auto fn = core::target_entry(HWY_DISPATCH_TABLE(step_batch_target), target.hwy_target);
  if (fn == nullptr) throw std::invalid_argument("step_batch: target " + target.name + " not compiled");
  fn(model, grounds.data(), states.data(), torques.data(), n, config, joint_limits, status.data(),
     evals.empty() ? nullptr : evals.data(), touching.empty() ? nullptr : touching.data(),
     ankle_x.empty() ? nullptr : ankle_x.data());
}

}  // namespace lrwalk::model2d
#endif  // HWY_ONCE
