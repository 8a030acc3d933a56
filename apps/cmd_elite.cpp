// lrwalk elite RUN_DIR [--generation G] [--out FILE]
// The best walker of a run that is still going: the elite of one of the current stage's recent
// generations, read from the run's checkpoint (evolve::RunDirectory::current_elites), written as
// a genotype file that `lrwalk eval` takes. A finished stage's winner is its best_<stage>.yaml;
// this is for looking at a stage before its tournament (e.g. a curriculum hundreds of
// generations from its end).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/evolve/run_directory.hpp"

namespace lrwalk::app {

namespace {
struct EliteArgs {
  std::string run_dir;
  long long generation = -1;  // -1: the newest
  std::string out;
};

int run_elite(const EliteArgs& a) {
  if (!a.out.empty()) check_output_file(a.out, "--out");
  const evolve::CurrentElites current = evolve::RunDirectory(a.run_dir).current_elites();
  const auto& elites = current.elites;
  auto e = elites.end() - 1;
  if (a.generation >= 0) {
    e = std::find_if(elites.begin(), elites.end(),
                     [&](const evolve::StageElite& x) { return x.generation == a.generation; });
    if (e == elites.end())
      throw InputError("--generation", 0, "",
                       "a run generation whose elite the checkpoint keeps (stage '" + current.stage +
                           "': " + std::to_string(elites.front().generation) + " to " +
                           std::to_string(elites.back().generation) + ")",
                       std::to_string(a.generation));
  }
  const std::string text = control::genotype_to_yaml(e->genotype);
  char what[256];
  std::snprintf(what, sizeof what,
                "elite of generation %lld (stage '%s', generation %d of the stage, roughness "
                "%.4gx), fitness %.2f m",
                e->generation, current.stage.c_str(), e->stage_generation, e->roughness,
                e->fitness_m);
  if (a.out.empty()) {
    std::cout << text;
    std::cerr << "lrwalk elite: " << what << "\n";
  } else {
    write_file_atomic(a.out, text);
    std::printf("%s written to %s\n", what, a.out.c_str());
  }
  return 0;
}
}  // namespace

void register_elite(CLI::App& app, Command& cmd) {
  auto a = std::make_shared<EliteArgs>();
  CLI::App* sub = app.add_subcommand(
      "elite", "Write the elite of a recent generation of a run in progress (from its checkpoint) as "
               "a genotype file for eval: the newest by default");
  sub->add_option("run_dir", a->run_dir, "run directory of lrwalk evolve")->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--generation,-g", a->generation,
                  "run generation (as in generations.csv) of the elite; the checkpoint keeps the "
                  "current stage's last tournament.elites generations (default: the newest)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out,-o", a->out, "genotype file to write (default: standard output)");
  sub->callback([&cmd, a] { cmd.run = [a] { return run_elite(*a); }; });
}

}  // namespace lrwalk::app
