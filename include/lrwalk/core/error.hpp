// User-input errors: a bad config, flag or file. The command-line tool prints them and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace lrwalk {

/// Where and what of a bad input: "file:line: key: expected ..., got ...".
class InputError : public std::runtime_error {
 public:
  /// A located error. line is 1-based; 0 means unknown. key is the dotted path (e.g. "integrator.dt").
  InputError(const std::string& file, int line, const std::string& key, const std::string& expected,
             const std::string& actual);
  /// An error that has no key (e.g. a file that cannot be opened).
  explicit InputError(const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
};

}  // namespace lrwalk
