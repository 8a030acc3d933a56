// Terrain presets by name: YAML maps in terrain/<name>.yaml, either 2D profile presets
// (Terrain2dParams keys) or 3D heightfield presets (`kind: heightfield` + Terrain3dParams keys).
#pragma once

#include <string>
#include <vector>

#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/generate3d.hpp"

namespace lrwalk::terrain {

/// Directories searched for `<name>.yaml`, in order: $LRWALK_TERRAIN_DIR (when set and not
/// empty), then the data directory's terrain/ (core/data_dir.hpp).
std::vector<std::string> terrain_preset_dirs();

/// Names (file names without .yaml) of the presets in terrain_preset_dirs(), sorted, unique.
std::vector<std::string> list_terrain_presets();

/// The file for a preset: name_or_path itself if it is an existing .yaml file, else the first
/// `<dir>/<name>.yaml` of terrain_preset_dirs(). Unknown: InputError listing the available presets.
std::string resolve_terrain_preset(const std::string& name_or_path);

/// Reads the preset's Terrain2dParams (keys absent keep their defaults; unknown keys, values out
/// of range and an even smoothing window are InputErrors naming file, line and key). A 3D
/// heightfield preset (`kind: heightfield`) is an InputError saying so.
Terrain2dParams load_terrain_preset(const std::string& name_or_path);

/// True when the preset (resolved as resolve_terrain_preset does; unknown names and YAML syntax
/// errors are InputErrors) is a 3D heightfield preset: a map whose `kind` is `heightfield`.
bool is_heightfield_preset(const std::string& name_or_path);

/// Reads a 3D heightfield preset's Terrain3dParams. `kind: heightfield` is required (a preset
/// without `kind`, i.e. a 2D profile preset, is an InputError saying so); other keys absent keep
/// their defaults; unknown keys, values out of range, an even window and the checks of
/// validate(Terrain3dParams) are InputErrors naming file, line (where known) and key.
Terrain3dParams load_heightfield_preset(const std::string& name_or_path);

}  // namespace lrwalk::terrain
