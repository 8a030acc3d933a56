// lrwalk: the command-line front end. Each subcommand lives in apps/cmd_<name>.cpp and registers
// itself through a function declared in commands.hpp; main() parses, runs and maps errors to exit
// codes (2 = bad input).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "lrwalk/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "lrwalk: bipedal walking under linear reactive control (Solomon, Locascio & Hartmann "
      "2012).\nSimulate, evolve and evaluate walkers from YAML configs. See README.md and docs/."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lrwalk 0.1.0");
  lrwalk::app::Command cmd;
  lrwalk::app::register_commands(app, cmd);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return cmd.run ? cmd.run() : 0;
  } catch (const lrwalk::InputError& e) {
    std::cerr << "lrwalk: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lrwalk: internal error: " << e.what() << "\n";
    return 1;
  }
}
