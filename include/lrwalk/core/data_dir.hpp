// Where lrwalk's data lives at run time: terrain presets (terrain/), masks (configs/masks/),
// shipped genotypes and configs (configs/). Nothing of the source tree is compiled in: the data
// is found relative to the executable, so an installed lrwalk (`cmake --install`) works with
// the source tree gone, and the build tree's binaries find the source tree's data through links
// the build makes (build/share/lrwalk/{terrain,configs}).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lrwalk {

/// The directories data_dir() tries, in order: $LRWALK_DATA_DIR (when set and not empty), then
/// <executable's directory>/<LRWALK_DATA_FROM_BIN> (the install layout, ../share/lrwalk by
/// default), then <executable's directory>/share/lrwalk (the build tree).
std::vector<std::filesystem::path> data_dir_candidates();

/// The first of data_dir_candidates() that is a directory ($LRWALK_DATA_DIR is used as given,
/// even when it does not exist); empty when there is none.
std::filesystem::path data_dir();

/// data_dir() / relative, or an empty path when there is no data directory.
std::filesystem::path data_path(const std::string& relative);

}  // namespace lrwalk
