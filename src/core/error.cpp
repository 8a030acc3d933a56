#include "lrwalk/core/error.hpp"

#include <sstream>

namespace lrwalk {

namespace {
std::string located_message(const std::string& file, int line, const std::string& key,
                            const std::string& expected, const std::string& actual) {
  std::ostringstream s;
  s << (file.empty() ? "<input>" : file);
  if (line > 0) s << ':' << line;
  s << ": ";
  if (!key.empty()) s << "key '" << key << "': ";
  s << "expected " << expected << ", got " << actual;
  return s.str();
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& expected, const std::string& actual)
    : std::runtime_error(located_message(file, line, key, expected, actual)),
      file_(file),
      line_(line),
      key_(key) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

}  // namespace lrwalk
