// Terrain presets by name: YAML maps of Terrain2dParams keys in terrain/<name>.yaml.
#pragma once

#include <string>
#include <vector>

#include "lrwalk/terrain/generate2d.hpp"

namespace lrwalk::terrain {

/// Directories searched for `<name>.yaml`, in order: $LRWALK_TERRAIN_DIR (when set and not
/// empty), then the source tree's terrain/ (LRWALK_SOURCE_DIR "/terrain").
std::vector<std::string> terrain_preset_dirs();

/// Names (file names without .yaml) of the presets in terrain_preset_dirs(), sorted, unique.
std::vector<std::string> list_terrain_presets();

/// The file for a preset: name_or_path itself if it is an existing .yaml file, else the first
/// `<dir>/<name>.yaml` of terrain_preset_dirs(). Unknown: InputError listing the available presets.
std::string resolve_terrain_preset(const std::string& name_or_path);

/// Reads the preset's Terrain2dParams (keys absent keep their defaults; unknown keys, values out
/// of range and an even smoothing window are InputErrors naming file, line and key).
Terrain2dParams load_terrain_preset(const std::string& name_or_path);

}  // namespace lrwalk::terrain
