// Test helper shared by the test files: runs the lrwalk binary of this build with a command line
// and returns its exit code and everything it printed (stdout and stderr).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lrwalk::test_util {

struct BinaryResult {
  int exit_code = -1;  ///< -1: killed by a signal
  std::string output;
};

/// Runs `PREFIX lrwalk ARGS` (as a shell would split them; ARGS may hold redirections of its
/// own). PREFIX is what goes before the binary: environment assignments, `timeout 10`,
/// `mpirun -np 2`; empty for none.
inline BinaryResult run_lrwalk(const std::string& args, const std::string& prefix = "") {
  // one output file per process and call: ctest runs the CLI tests in parallel
  static int calls = 0;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("lrwalk_cli_output_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".txt");
  const std::string cmd = (prefix.empty() ? "" : prefix + " ") + LRWALK_BINARY + " " + args +
                          " > " + out.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::filesystem::remove(out);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

}  // namespace lrwalk::test_util
