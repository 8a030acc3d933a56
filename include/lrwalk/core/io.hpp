// Output files: written to a temporary name and renamed into place on success, so that a failed
// or interrupted run never leaves a half-written file; and CSV rows with round-trip precision.
#pragma once

#include <charconv>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace lrwalk {

/// A file written at `<path>.tmp.<pid>` and renamed to path by commit(). If commit() is never
/// called (error, exception) the temporary file is removed and path is left untouched. A file
/// that cannot be opened is an InputError naming it.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flushes, closes and renames into place; throws an InputError on an I/O failure (a full disk,
  /// a directory that went away).
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Checks, before any work, that a file can be written at path: not a directory, in an existing
/// writable directory. Otherwise an InputError naming `what` (the option or key) and the path.
void check_output_file(const std::string& path, const std::string& what);
/// Checks that path is, or can be created as, a writable directory: no part of it is a file.
void check_output_directory(const std::string& path, const std::string& what);

/// The shortest text that reads back to the same double (std::to_chars).
std::string format_double(double x);

/// The whole content of a text file; false if it cannot be opened.
bool read_text_file(const std::string& path, std::string& text);

/// Writes a whole text file atomically.
void write_file_atomic(const std::string& path, std::string_view text);

/// 64-bit FNV-1a hash of s, continuing from h (the FNV offset basis by default): checkpoint
/// checksums, config hashes and the MPI fingerprints.
inline std::uint64_t fnv1a(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
/// The items separated by sep ("a, b, c").
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");
/// x in lower-case hexadecimal without leading zeros (as checkpoint files store hashes).
std::string hex(std::uint64_t x);

/// Builds one CSV line; numbers use the shortest text that reads back to the same double.
class CsvRow {
 public:
  CsvRow& add(double x);
  CsvRow& add(long long x);
  CsvRow& add(int x) { return add(static_cast<long long>(x)); }
  CsvRow& add(std::string_view s);
  /// The line with its newline; clears the row for reuse.
  std::string take();

 private:
  void sep();
  std::string line_;
  int fields_ = 0;
};

}  // namespace lrwalk
