// The walkers lrwalk can evolve, as one small registry above the models and their trials: the
// planar seven-link walker (model2d + trial, 16 inputs, 6 networks) and the 3D Flame walker
// (model3d + trial3d, 26 inputs, 7 networks). The rest of the code names a walker only through
// this enum; control knows no walker and a back end (parallel/) only sees a trial::TrialRunner.
#pragma once

#include <array>
#include <span>
#include <string>
#include <utility>

#include "lrwalk/control/genotype.hpp"

namespace lrwalk::walker {

enum class Walker { planar, flame };
/// The names are the layouts' model names, as in genotype and mask files (`model: 2d`).
constexpr auto enum_names(Walker) {
  return std::array{std::pair{Walker::planar, "2d"}, std::pair{Walker::flame, "3d"}};
}

/// The channel layout of a walker (trial/sensors.hpp, trial3d/sensors.hpp).
const control::ChannelLayout& layout(Walker walker);
/// The layouts of every walker, in enum order (what a genotype file may name).
std::span<const control::ChannelLayout* const> layouts();
/// The walker whose layout has this model name ("2d", "3d"). Throws std::invalid_argument for
/// another name.
Walker walker_of_model(const std::string& model);
/// layout(walker_of_model(model)).
const control::ChannelLayout& layout_for_model(const std::string& model);

/// control::load_genotype / parse_genotype for a genotype of any walker.
control::Genotype load_genotype(const std::string& path);
control::Genotype parse_genotype(const std::string& yaml_text, const std::string& name);

}  // namespace lrwalk::walker
