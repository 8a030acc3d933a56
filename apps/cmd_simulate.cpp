#include "commands.hpp"
namespace lrwalk::app {
void register_simulate(CLI::App&, Command&) {}
void register_terrain(CLI::App&, Command&) {}
}
