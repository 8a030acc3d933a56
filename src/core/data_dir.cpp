#include "lrwalk/core/data_dir.hpp"

#include <cstdlib>
#include <system_error>

#ifndef LRWALK_DATA_FROM_BIN
#define LRWALK_DATA_FROM_BIN "../share/lrwalk"
#endif

namespace lrwalk {

namespace fs = std::filesystem;

namespace {
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}
}  // namespace

std::vector<fs::path> data_dir_candidates() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("LRWALK_DATA_DIR"); env && *env) dirs.emplace_back(env);
  if (const fs::path bin = executable_dir(); !bin.empty()) {
    dirs.push_back((bin / LRWALK_DATA_FROM_BIN).lexically_normal());
    dirs.push_back(bin / "share" / "lrwalk");
  }
  return dirs;
}

fs::path data_dir() {
  if (const char* env = std::getenv("LRWALK_DATA_DIR"); env && *env) return env;
  for (const fs::path& d : data_dir_candidates()) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) return d;
  }
  return {};
}

fs::path data_path(const std::string& relative) {
  const fs::path d = data_dir();
  return d.empty() ? d : d / relative;
}

}  // namespace lrwalk
