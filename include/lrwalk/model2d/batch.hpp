// Many walkers stepped together on SIMD lanes: the batched form of step() (integrator.hpp).
//
// The batched step is the same code as the scalar one: dynamics, contact, joint limits and the
// integrator are templates over a lane type (src/model2d/*-inl.hpp, docs/ARCHITECTURE.md "SIMD
// lanes") instantiated once on double (step()) and once per compiled instruction set on Highway
// vectors (here). Each walker therefore gets exactly the bits step() gives it, whatever the lane
// width, the walker's position in the batch or its neighbours.
#pragma once

#include <array>
#include <span>

#include "lrwalk/core/simd.hpp"
#include "lrwalk/model2d/integrator.hpp"

namespace lrwalk::model2d {

/// Steps states[i] on grounds[i] (not null) under torques[i] for every i, target.lanes walkers
/// per instruction, each exactly as step(model, grounds[i], states[i], torques[i], config,
/// joint_limits, &evals[i]) would. status[i] receives its StepStatus; evals (empty: not wanted)
/// the dynamics at the start of its step, touching (empty: not wanted) just which contact points
/// those dynamics found touching; ankle_x (empty: not wanted) ankle_x_m (kinematics.hpp) of legs 0
/// and 1 in the stepped state. rk4 (validation only) is stepped walker by walker. All spans given
/// have the same size.
using ContactFlags = std::array<bool, kNumContactPoints>;
using AnklesX = std::array<double, 2>;
void step_batch(const core::SimdTarget& target, const Model2d& model,
                std::span<const terrain::Profile* const> grounds, std::span<State2d> states,
                std::span<const Joint6> torques, const IntegratorConfig& config, bool joint_limits,
                std::span<StepStatus> status, std::span<DynamicsEval> evals = {},
                std::span<ContactFlags> touching = {}, std::span<AnklesX> ankle_x = {});
/// step_batch with walker i's state at states[i] (not null; stepped in place): for a driver
/// whose walkers keep their states in their own objects (trial/batch_trial.cpp's steppers), so
/// that no state is copied to and from a contiguous array around the step. The contiguous form
/// above is this one on blocks of its states' addresses (one code path).
void step_batch(const core::SimdTarget& target, const Model2d& model,
                std::span<const terrain::Profile* const> grounds,
                std::span<State2d* const> states, std::span<const Joint6> torques,
                const IntegratorConfig& config, bool joint_limits, std::span<StepStatus> status,
                std::span<DynamicsEval> evals = {}, std::span<ContactFlags> touching = {},
                std::span<AnklesX> ankle_x = {});

}  // namespace lrwalk::model2d
