// The 2D walker's trial runner (trial/runner.hpp): trial/trial.hpp's trial on a 2D terrain
// generated from the task's stream key.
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

}  // namespace lrwalk::trial
