// The 2D walker's trial runner (trial/runner.hpp, made with the runner template of
// walker_runner.hpp): trial/trial.hpp's trial on a 2D terrain generated from the task's stream
// key, several at once on SIMD lanes (batch_trial.hpp) unless the config says `simd: off`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lrwalk/trial/runner.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

/// config's trial on config.terrain (index 0) and on the extra presets (indices 1...), each with
/// config.terrain.length applied.
std::shared_ptr<const TrialRunner> make_trial2d_runner(
    const TrialConfig& config, const std::vector<std::string>& extra_presets = {});

/// The profile of a task on config.terrain (terrain index 0), as the runner makes it.
terrain::Profile task_profile(const TrialConfig& config, const EvalTask& task);

}  // namespace lrwalk::trial
