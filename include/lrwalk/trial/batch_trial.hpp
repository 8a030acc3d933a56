// 2D trials run several at once on SIMD lanes, with lane refill (docs/ARCHITECTURE.md, "SIMD
// lanes"). Each lane is one trial of its own: its genotype's controller, its terrain, its roles,
// accounting and end condition (a Trial2dStepper each, the scalar trial's own code); the
// controllers (control::ControllerLanes, compute()'s bits) and the integrator step
// (model2d::step_batch, step()'s bits) of all running lanes are taken together. A lane whose trial ends takes the next pending trial, so lanes stay busy while
// trial lengths differ; at the batch's end, when fewer than half the lanes still run, they go on
// one by one (run_trial's own loop: a register step costs about a third of its lanes' scalar
// steps). Every outcome is bitwise the outcome of run_trial for that trial.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/core/simd.hpp"
#include "lrwalk/model2d/model.hpp"
#include "lrwalk/terrain/profile.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

/// What one trial of a batch needs (filled by a TrialSource when a lane takes the trial).
struct TrialSetup {
  terrain::Profile ground;
  std::optional<control::LinearReactiveController> controller;
  TrialConfig config;  ///< integrator and joint_limits must equal the batch's; the rest may differ
};
/// Fills `setup` for trial `index` (in [0, n)); called once per trial, in index order.
using TrialSource = std::function<void(std::size_t index, TrialSetup& setup)>;

/// Runs trials 0..out.size()-1 from `source`, lanes at a time on `target`'s kernel, out[i] the
/// outcome of trial i: bitwise run_trial(model, *setup.controller, setup.ground, setup.config).
/// `lanes` (>= 1) trials run at once (target.lanes is the natural choice). Throws
/// std::invalid_argument when a trial's integrator or joint limits differ from `physics`'s.
void run_trials_batched(const core::SimdTarget& target, std::size_t lanes,
                        const model2d::Model2d& model, const TrialConfig& physics,
                        const TrialSource& source, std::span<TrialOutcome> out);
/// The same for the trials taken from `next` (next++ until it reaches out.size()), so that
/// several threads' batches share one queue of trials (TrialRunner::run_shared); `source` is
/// called once per trial taken, in the order taken.
void run_trials_batched(const core::SimdTarget& target, std::size_t lanes,
                        const model2d::Model2d& model, const TrialConfig& physics,
                        const TrialSource& source, std::span<TrialOutcome> out,
                        std::atomic<std::size_t>& next);

/// The 2D layout check of run_trial: throws std::invalid_argument when the controller's layout
/// is not the 2D walker's.
void check_2d_controller(const control::LinearReactiveController& controller);

}  // namespace lrwalk::trial
