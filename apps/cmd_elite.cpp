// lrwalk elite RUN_DIR [--generation G] [--out FILE]
// The best walker of a run that is still going: the elite of one of the current stage's recent
// generations, read from the run's checkpoint, written as a genotype file that `lrwalk eval`
// takes. A finished stage's winner is its best_<stage>.yaml; this is for looking at a stage
// before its tournament (e.g. a curriculum hundreds of generations from its end).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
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
  const evolve::RunDirectory dir(a.run_dir);
  if (!dir.has_checkpoint())
    throw InputError(a.run_dir + ": no checkpoint.yaml here (not a run directory of lrwalk evolve, "
                                 "or stopped before its first checkpoint)");
  const evolve::ExperimentConfig cfg = dir.load_config();
  const evolve::RunState s = dir.read_checkpoint(cfg, write_config(cfg), dir.run_seed()).first;
  const int stages = static_cast<int>(cfg.stages.size());
  if (s.stage >= stages || s.elites.empty()) {
    const std::string last = cfg.stages[static_cast<std::size_t>(std::min(s.stage, stages - 1))].name;
    throw InputError(a.run_dir + ": " +
                     (s.stage >= stages ? "the run is complete" : "stage '" + last + "' has no elites yet") +
                     "; a finished stage's winner is its best_<stage>.yaml, its tournament "
                     "candidates elites_<stage>.yaml (e.g. " + a.run_dir + "/best_" + last + ".yaml)");
  }
  const std::string& stage = cfg.stages[static_cast<std::size_t>(s.stage)].name;
  std::size_t i = s.elites.size() - 1;
  if (a.generation >= 0) {
    std::size_t k = 0;
    while (k < s.elite_generation.size() && s.elite_generation[k] != a.generation) ++k;
    if (k == s.elite_generation.size())
      throw InputError("--generation", 0, "",
                       "a run generation whose elite the checkpoint keeps (stage '" + stage +
                           "': " + std::to_string(s.elite_generation.front()) + " to " +
                           std::to_string(s.elite_generation.back()) + ")",
                       std::to_string(a.generation));
    i = k;
  }
  const std::string text = control::genotype_to_yaml(s.elites[i]);
  // elite_fitness has every generation of the stage, elites only the last tournament.elites
  const long long stage_generation = s.elite_generation[i] - (s.generation - s.stage_generation);
  char what[256];
  std::snprintf(what, sizeof what,
                "elite of generation %lld (stage '%s', generation %lld of the stage), fitness %.2f m",
                s.elite_generation[i], stage.c_str(), stage_generation,
                s.elite_fitness[static_cast<std::size_t>(stage_generation)]);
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
