// Terrain presets: name -> file -> Terrain2dParams (2D profile) or Terrain3dParams (3D heightfield).
#include "lrwalk/terrain/presets.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "lrwalk/core/config.hpp"
#include "lrwalk/core/data_dir.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"

namespace lrwalk::terrain {

namespace fs = std::filesystem;

namespace {

bool is_yaml_file(const fs::path& p) {
  std::error_code ec;
  return p.extension() == ".yaml" && fs::is_regular_file(p, ec);
}

std::string joined(const std::vector<std::string>& items) {
  return items.empty() ? "none" : join(items);
}

/// The `kind` node of a preset document (a null node when the document is not a map).
YAML::Node kind_node(const YamlDoc& doc) {
  const YAML::Node& root = doc.root;  // const: reading a missing key must not insert it
  if (!root.IsMap()) return YAML::Node();
  return root["kind"];
}

bool is_heightfield_doc(const YamlDoc& doc) {
  const YAML::Node kind = kind_node(doc);
  return kind && kind.IsScalar() && kind.Scalar() == "heightfield";
}

}  // namespace

std::vector<std::string> terrain_preset_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("LRWALK_TERRAIN_DIR"); env && *env) dirs.emplace_back(env);
  if (const auto data = data_path("terrain"); !data.empty()) dirs.push_back(data.string());
  return dirs;
}

std::vector<std::string> list_terrain_presets() {
  std::vector<std::string> names;
  for (const auto& dir : terrain_preset_dirs()) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (is_yaml_file(it->path())) names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::string resolve_terrain_preset(const std::string& name_or_path) {
  // a path to an existing .yaml file is used as it is
  if (is_yaml_file(name_or_path)) return name_or_path;
  // a bare name is looked up in the preset directories, first match wins
  const bool bare_name = !name_or_path.empty() &&
                         name_or_path.find('/') == std::string::npos &&
                         fs::path(name_or_path).extension() != ".yaml";
  const auto dirs = terrain_preset_dirs();
  if (bare_name)
    for (const auto& dir : dirs) {
      const fs::path p = fs::path(dir) / (name_or_path + ".yaml");
      if (is_yaml_file(p)) return p.string();
    }
  throw InputError("terrain preset", 0, "",
                   "one of the available presets (" + joined(list_terrain_presets()) +
                       "; searched " + joined(dirs) + ") or a path to a .yaml file",
                   "'" + name_or_path + "'");
}

Terrain2dParams load_terrain_preset(const std::string& name_or_path) {
  const YamlDoc doc = load_yaml_file(resolve_terrain_preset(name_or_path));
  if (is_heightfield_doc(doc))
    throw InputError(doc.file, detail::node_line(kind_node(doc)), "kind",
                     "a 2D profile preset (no `kind` key) where a 2D terrain is needed",
                     "kind: heightfield, a 3D heightfield preset (Appendix A; use it with "
                     "`lrwalk terrain` or a 3D trial)");
  auto params = read_config<Terrain2dParams>(doc);  // ranges and unknown keys, with lines
  if (params.smoothing_points % 2 == 0)
    throw InputError(doc.file, detail::node_line(doc.root["smoothing"]), "smoothing",
                     "an odd number of points (a centred window)",
                     std::to_string(params.smoothing_points));
  validate(params, doc.file);  // anything the reader cannot see (none today)
  return params;
}

bool is_heightfield_preset(const std::string& name_or_path) {
  return is_heightfield_doc(load_yaml_file(resolve_terrain_preset(name_or_path)));
}

Terrain3dParams load_heightfield_preset(const std::string& name_or_path) {
  const YamlDoc doc = load_yaml_file(resolve_terrain_preset(name_or_path));
  // the discriminator first: a 2D preset has no `kind`
  if (!kind_node(doc))
    throw InputError(doc.file, 0, "kind", "`kind: heightfield` (a 3D heightfield preset)",
                     "no `kind` key: a 2D profile preset (Section 2.2), not a 3D heightfield");
  auto params = read_config<Terrain3dParams>(doc);  // kind's name, ranges, unknown keys, lines
  // an even window and the checks between keys (length, flat_until, grid size), at the key's line
  const YAML::Node& root = doc.root;
  validate(params, doc.file, [&root](const char* key) { return detail::node_line(root[key]); });
  return params;
}

}  // namespace lrwalk::terrain
