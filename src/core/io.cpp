#include "lrwalk/core/io.hpp"

#include <charconv>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "lrwalk/core/error.hpp"

namespace lrwalk {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::out | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write (" + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw InputError(path_ + ": error writing " + tmp_ + " (disk full?)");
  out_.close();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw InputError(path_ + ": cannot rename " + tmp_ + " into place (" + std::strerror(errno) +
                     ")");
  committed_ = true;
}

namespace {
namespace fs = std::filesystem;
bool writable_directory(const fs::path& dir) {
  return ::access(dir.empty() ? "." : dir.c_str(), W_OK | X_OK) == 0;
}
}  // namespace

void check_output_file(const std::string& path, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    throw InputError(what, 0, "", "a file to write in an existing, writable directory",
                     "'" + path + "' (" + why + ")");
  };
  std::error_code ec;
  if (path.empty()) fail("an empty path");
  if (fs::is_directory(path, ec)) fail("a directory");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    fail(fs::exists(dir, ec) ? "'" + dir.string() + "' is not a directory"
                             : "no directory '" + dir.string() + "'");
  if (!writable_directory(dir)) fail("directory '" + dir.string() + "' is not writable");
}

void check_output_directory(const std::string& path, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    throw InputError(what, 0, "", "a directory to write in (existing or to be made)",
                     "'" + path + "' (" + why + ")");
  };
  std::error_code ec;
  if (path.empty()) fail("an empty path");
  // the nearest part of the path that exists must be a writable directory
  fs::path p = fs::path(path).lexically_normal();
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  if (!p.empty() && !fs::is_directory(p, ec)) fail("'" + p.string() + "' is a file");
  if (!writable_directory(p)) fail("'" + (p.empty() ? "." : p.string()) + "' is not writable");
}

std::string format_double(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

bool read_text_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return true;
}

void write_file_atomic(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void CsvRow::sep() {
  if (fields_++ > 0) line_ += ',';
}

CsvRow& CsvRow::add(double x) {
  sep();
  line_ += format_double(x);
  return *this;
}

CsvRow& CsvRow::add(long long x) {
  sep();
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  line_.append(buf, r.ptr);
  return *this;
}

CsvRow& CsvRow::add(std::string_view s) {
  sep();
  line_ += s;
  return *this;
}

std::string CsvRow::take() {
  std::string s = std::move(line_);
  s += '\n';
  line_.clear();
  fields_ = 0;
  return s;
}

std::string hex(std::uint64_t x) {
  char buf[17];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, 16);
  return std::string(buf, r.ptr);
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += sep;
    s += items[i];
  }
  return s;
}

}  // namespace lrwalk
