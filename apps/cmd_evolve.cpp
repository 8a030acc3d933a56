// lrwalk evolve CONFIG [--set KEY=VALUE ...] [--out DIR] [--threads N]
// lrwalk evolve --resume DIR
// lrwalk tournament RUN_DIR [--stage NAME] [--terrains N] [--seed S]
// Under mpirun (docs/CLUSTER.md) rank 0 runs the command and the other ranks serve evaluations
// (--mpi-timeout, --mpi-chunk, --mpi-rank0-coordinates).
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/parallel/mpi_cli.hpp"
#include "lrwalk/parallel/mpi_evaluator.hpp"
#include "lrwalk/trial/evaluate.hpp"

namespace lrwalk::app {

namespace fs = std::filesystem;

namespace {

// Ctrl-C asks the run to stop after its next checkpoint (a second Ctrl-C kills as usual).
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) {
  if (g_stop.exchange(true)) std::_Exit(130);
}

struct EvolveArgs {
  std::string config;
  std::string resume;
  std::vector<std::string> overrides;
  std::string out;
  int threads = -1;
  std::string simd;  // --simd (empty: the config's)
  bool force = false;
  parallel::mpi::Options mpi;
};

evolve::Progress make_progress() {
  const bool tty = ::isatty(STDERR_FILENO);
  evolve::Progress p;
  p.message = [tty](const std::string& m) {
    if (tty) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "lrwalk: %s\n", m.c_str());
  };
  p.generation = [tty](const evolve::GenerationRecord& r, double eps, const evolve::Eta& eta) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s gen %d (run gen %lld): best %.2f m, mean %.2f m, falls %.0f%%, %.0f eval/s, "
                  "ETA stage %.0f min, run %s%.0f min",
                  r.stage.c_str(), r.stage_generation, r.generation, r.max_fitness, r.mean_fitness,
                  r.fall_pct, eps, eta.stage_s / 60.0, eta.run_is_bound ? "<= " : "",
                  eta.run_s / 60.0);
    if (tty) std::fprintf(stderr, "\r\033[K%s", line);
    else std::fprintf(stderr, "%s\n", line);
    std::fflush(stderr);
  };
  return p;
}

// ---- MPI: what every rank of a session builds, and what rank 0 tells the user on a fault --------

// --simd changes how the runner runs its trials, never their results, so neither the fingerprint
// nor the run's config (and its checkpoint checks) see it
parallel::mpi::SessionSetup mpi_session(const char* command, const evolve::ExperimentConfig& cfg,
                                        int threads, const std::string& simd) {
  evolve::ExperimentConfig run = cfg;
  if (!simd.empty())
    run.trial.simd = simd == "off" ? trial::SimdMode::off : trial::SimdMode::auto_select;
  return {evolve::make_experiment_runner(run), std::string(command) + "\n" + write_config(cfg),
          threads >= 0 ? threads : cfg.threads};
}

parallel::mpi::SessionInfo mpi_info(const evolve::ExperimentConfig& cfg, const fs::path& dir) {
  parallel::mpi::SessionInfo info;
  info.descriptor = dir.string();
  info.useful_tasks = cfg.stages.at(0).strategy.population;
  info.useful_what = "trials per generation (the population)";
  info.fault_hint = [dir, cfg] { return evolve::RunDirectory(dir).checkpoint_hint(cfg); };
  info.message = [](const std::string& m) { std::fprintf(stderr, "lrwalk: %s\n", m.c_str()); };
  return info;
}

// ranks 1..N-1: serve the sessions of rank 0's runs; a resumed run's config is the one in the
// run directory rank 0 names, a new run's is CONFIG with the same --set overrides
int serve_evolve(const EvolveArgs& a) {
  return parallel::mpi::serve(
      [&a](const std::string& run_dir) {
        const auto cfg = a.resume.empty()
                             ? evolve::load_experiment_config(a.config, a.overrides)
                             : evolve::RunDirectory(run_dir).load_config();
        return mpi_session("evolve", cfg, a.threads, a.simd);
      },
      a.mpi);
}

int run_dir_experiment(const evolve::ExperimentConfig& cfg, std::uint64_t seed, const fs::path& dir,
                       int threads, const std::string& simd, bool resume,
                       const parallel::mpi::Options& mpi) {
  auto session = mpi_session("evolve", cfg, threads, simd);
  const std::string kernel = session.runner->kernel();
  auto ev = parallel::mpi::make_evaluator(std::move(session), mpi_info(cfg, dir), mpi);
  std::fprintf(stderr, "lrwalk: run seed %llu -> %s (trials on %s)\n",
               static_cast<unsigned long long>(seed), dir.c_str(), kernel.c_str());
  const bool done = evolve::run_experiment(cfg, seed, dir.string(), *ev, resume, make_progress(),
                                           &g_stop);
  if (!done) return 130;
  std::fputs(evolve::RunDirectory(dir).summary_for_user().c_str(), stdout);
  return 0;
}

std::vector<std::uint64_t> run_seeds(const evolve::ExperimentConfig& c) {
  if (!c.seeds.empty()) return c.seeds;
  std::vector<std::uint64_t> s;
  for (int r = 0; r < c.runs; ++r) s.push_back(c.seed + static_cast<std::uint64_t>(r));
  return s;
}

// --resume continues the run exactly as configured: of the --set overrides only `threads`, which
// no result depends on, may change (as -j would); any other is refused, never ignored.
int resume_threads(const EvolveArgs& a) {
  int threads = a.threads;
  for (const auto& o : a.overrides) {
    const auto eq = o.find('=');
    const std::string key = o.substr(0, eq);
    int n = -1;
    const char* end = o.data() + o.size();
    const auto r = eq == std::string::npos ? std::from_chars_result{end, std::errc::invalid_argument}
                                           : std::from_chars(o.data() + eq + 1, end, n);
    if (key != "threads")
      throw InputError("--set " + o, 0, key,
                       "with --resume only threads=N (the results do not depend on it); the "
                       "rest of a run's config cannot change mid-run: start a new run with "
                       "`lrwalk evolve CONFIG --set ...`",
                       "an override of '" + key + "'");
    if (r.ec != std::errc() || r.ptr != end || n < 0 || n > kMaxThreads)
      throw InputError("--set " + o, 0, key,
                       "a thread count in [0, " + std::to_string(kMaxThreads) + "]",
                       "'" + o.substr(eq == std::string::npos ? o.size() : eq + 1) + "'");
    if (threads < 0) threads = n;  // -j wins over --set, as for a new run
  }
  return threads;
}

int run_evolve(const EvolveArgs& a) {
  if (parallel::mpi::rank() > 0) return serve_evolve(a);
  std::signal(SIGINT, on_sigint);
  if (!a.resume.empty()) {
    if (!a.config.empty() || !a.out.empty() || a.force)
      throw InputError("--resume", 0, "",
                       "a run directory alone (its config.yaml is the run's config)",
                       "also " + std::string(!a.config.empty() ? "a CONFIG '" + a.config + "'"
                                             : !a.out.empty()  ? "--out"
                                                               : "--force"));
    const int threads = resume_threads(a);
    // a run directory, or an experiment directory holding seed_* run directories
    for (const auto& d : evolve::RunDirectory::find_runs(a.resume)) {
      const auto cfg = d.load_config();
      const std::uint64_t seed = d.run_seed();
      const int rc = run_dir_experiment(cfg, seed, d.path(), threads, a.simd, true, a.mpi);
      if (rc) return rc;
    }
    return 0;
  }
  if (a.config.empty()) throw InputError("evolve: give a CONFIG or --resume RUN_DIR");
  const auto cfg = evolve::load_experiment_config(a.config, a.overrides);
  const fs::path out = a.out.empty() ? fs::path("runs") / fs::path(a.config).stem() : fs::path(a.out);
  check_output_directory(out.string(), a.out.empty() ? "the run directory (default of --out)"
                                                     : "--out");
  const auto seeds = run_seeds(cfg);
  for (std::uint64_t seed : seeds) {
    const fs::path dir = seeds.size() == 1 ? out : out / ("seed_" + std::to_string(seed));
    const evolve::RunDirectory run(dir);
    if (run.has_checkpoint() && !a.force)
      throw InputError(dir.string() + ": a run is already there; continue it with `lrwalk evolve "
                       "--resume " + dir.string() + "` or start over with --force");
    // start over: remove what an earlier run left (only lrwalk's own files)
    if (a.force) run.remove_run_files();
    const int rc = run_dir_experiment(cfg, seed, dir, a.threads, a.simd, false, a.mpi);
    if (rc) return rc;
  }
  return 0;
}

struct TournamentArgs {
  std::string run_dir;
  std::string stage;
  int terrains = 1000;
  int tournament_terrains = 20;
  std::uint64_t seed = 12345;
  int threads = -1;
  std::string simd;  // --simd (empty: the config's)
  parallel::mpi::Options mpi;
};

int run_tournament(const TournamentArgs& a) {
  const fs::path dir(a.run_dir);
  if (parallel::mpi::rank() > 0)
    return parallel::mpi::serve(
        [&](const std::string&) {
          return mpi_session("tournament",
                             evolve::RunDirectory(dir).load_config(),
                             a.threads, a.simd);
        },
        a.mpi);
  const auto cfg = evolve::RunDirectory(dir).load_config();
  const std::string stage = a.stage.empty() ? cfg.stages.back().name : a.stage;
  parallel::mpi::SessionInfo info;
  info.descriptor = a.run_dir;
  info.useful_tasks = std::max(a.tournament_terrains, a.terrains);
  info.useful_what = "trials in the largest batch";
  info.fault_hint = [] {
    return std::string("the files this tournament re-run wrote so far are complete; run the "
                       "command again to redo it");
  };
  auto ev = parallel::mpi::make_evaluator(mpi_session("tournament", cfg, a.threads, a.simd), info, a.mpi);
  const auto r = evolve::rerun_tournament(a.run_dir, stage, a.tournament_terrains, a.terrains,
                                          a.seed, *ev);
  const trial::TrialSummary s = trial::summarise(r.final_outcomes);
  std::printf("tournament of stage '%s' of %s re-run on new terrains (seed %llu): winner "
              "(tournament mean %.2f m over %d terrains) on %d more terrains\n",
              stage.c_str(), a.run_dir.c_str(), static_cast<unsigned long long>(a.seed),
              r.winner_tournament_mean, a.tournament_terrains, s.trials);
  std::printf("  fall %%          %.1f\n", s.fall_pct);
  std::printf("  fitness         %.2f +- %.2f m\n", s.fitness_m.mean, s.fitness_m.sd);
  std::printf("  C_mt            %.4f +- %.4f\n", s.cmt.mean, s.cmt.sd);
  std::printf("  speed           %.3f +- %.3f m/s (non-falling)\n", s.walking_speed_mps.mean,
              s.walking_speed_mps.sd);
  std::printf("  step length     %.3f +- %.3f m\n", s.walking_step_length_m.mean,
              s.walking_step_length_m.sd);
  std::printf("  double stance   %.2f +- %.2f %%\n", s.walking_double_stance_pct.mean,
              s.walking_double_stance_pct.sd);
  std::printf("  files           %s/{tournament,final,best}_%s_rerun_seed%llu.*\n", a.run_dir.c_str(),
              stage.c_str(), static_cast<unsigned long long>(a.seed));
  return 0;
}

}  // namespace

void register_evolve(CLI::App& app, Command& cmd) {
  auto a = std::make_shared<EvolveArgs>();
  CLI::App* sub = app.add_subcommand(
      "evolve", "Evolve controllers through the staged pipeline of a config (LPD -> FIL -> prune "
                "-> post-prune), with tournaments; checkpoints every generation");
  sub->add_option("config", a->config, "experiment config (YAML), e.g. configs/quickstart.yaml")
      ->check(CLI::ExistingFile);
  sub->add_option("--resume", a->resume, "continue the run(s) in this directory")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--set", a->overrides, "override a config key, e.g. --set stages[0].generations=50 "
                                         "or --set seed=7 (repeatable; with --resume only "
                                         "threads=N)");
  sub->add_option("--out,-o", a->out, "run directory (default runs/<config name>)");
  add_threads_option(*sub, a->threads, "threads (default: config's threads; 0 = all cores)");
  add_simd_option(*sub, a->simd);
  sub->add_flag("--force", a->force, "overwrite an existing run directory");
  parallel::mpi::add_cli_options(*sub, a->mpi);
  sub->callback([&cmd, a] { cmd.run = [a] { return run_evolve(*a); }; });

  auto t = std::make_shared<TournamentArgs>();
  CLI::App* ts = app.add_subcommand(
      "tournament", "Re-run the tournament of a run's stage on new terrains: its candidates (the "
                    "elites of the stage's last generations) on --tournament-terrains, the winner on "
                    "--terrains");
  ts->add_option("run_dir", t->run_dir, "run directory of lrwalk evolve")->required()
      ->check(CLI::ExistingDirectory);
  ts->add_option("--stage", t->stage, "stage name (default: the last)");
  add_trials_option(*ts, "--terrains,-n", t->terrains, "terrains the winner is measured on (0: none)",
                    0)
      ->capture_default_str();
  add_trials_option(*ts, "--tournament-terrains", t->tournament_terrains,
                    "terrains every candidate is evaluated on")
      ->capture_default_str();
  add_seed_option(*ts, "--seed,-s", t->seed, "seed of the new terrains")->capture_default_str();
  add_threads_option(*ts, t->threads, "threads (0 = all cores)");
  add_simd_option(*ts, t->simd);
  parallel::mpi::add_cli_options(*ts, t->mpi);
  ts->callback([&cmd, t] { cmd.run = [t] { return run_tournament(*t); }; });
}

}  // namespace lrwalk::app
