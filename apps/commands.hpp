// Registration of the lrwalk subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace lrwalk::app {

/// The parsed subcommand's action (set by the subcommand's callback).
struct Command {
  std::function<int()> run;
};

void register_simulate(CLI::App& app, Command& cmd);
void register_terrain(CLI::App& app, Command& cmd);
void register_eval(CLI::App& app, Command& cmd);
void register_evolve(CLI::App& app, Command& cmd);
void register_rsil(CLI::App& app, Command& cmd);
void register_genotype(CLI::App& app, Command& cmd);
void register_elite(CLI::App& app, Command& cmd);

inline void register_commands(CLI::App& app, Command& cmd) {
  register_simulate(app, cmd);
  register_terrain(app, cmd);
  register_eval(app, cmd);
  register_evolve(app, cmd);
  register_elite(app, cmd);
  register_rsil(app, cmd);
  register_genotype(app, cmd);
}

}  // namespace lrwalk::app
