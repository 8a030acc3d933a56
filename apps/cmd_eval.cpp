// lrwalk eval GENOTYPE --terrains N --seed S [--config C] [--threads T] [--set KEY=VALUE ...]
//             [--out trials.csv] [--kinematics K.csv] [--kinematics-trial I]
//             [--kinematics-every E]
// Evaluates a genotype (2D, or 3D with a 3D trial config) on N random terrains (Section 3.3), prints the fall percentage and the
// paper's metrics, writes one CSV row per trial (and the resolved trial config beside it) and,
// on request, the kinematics of one trial with the terrain it walked on. Under mpirun
// (docs/CLUSTER.md) rank 0 does all this and the other ranks serve its trials.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "trial_model.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/parallel/mpi_cli.hpp"
#include "lrwalk/parallel/mpi_evaluator.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial3d/eval_trial.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::app {

namespace {

struct EvalArgs {
  std::string genotype;
  std::string config;  // empty: built-in defaults
  int terrains = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string simd;  // --simd (empty: the config's); 2D trials only
  std::vector<std::string> overrides;
  std::string out = "trials.csv";
  std::string kinematics;
  int kinematics_trial = 0;
  int kinematics_every = 10;
  parallel::mpi::Options mpi;
};

using trial3d::EvalTrial;

EvalTrial load_eval_trial(const EvalArgs& a, const std::string& model) {
  // --simd is the 2D config's simd key (the 3D trial has no SIMD kernel)
  std::vector<std::string> overrides = a.overrides;
  if (!a.simd.empty() && model == "2d") overrides.push_back("simd=" + a.simd);
  // a trial config of the other model is reported as such
  return load_trial_config_of_model(model, a.config, overrides, a.genotype, [&] {
    return trial3d::load_eval_trial(model, a.config, overrides);
  });
}

// MPI: what every rank of the session builds from its own reading of the command line
parallel::mpi::SessionSetup mpi_session(const EvalArgs& a, const EvalTrial& t) {
  return {t.runner, "eval\n" + t.model + "\n" + t.resolved, a.threads};
}

// K.csv -> K<suffix> (K -> K<suffix>): K.terrain.csv, K.config.yaml
std::string path_beside(const std::string& kinematics, const char* suffix) {
  std::filesystem::path p(kinematics);
  if (p.extension() == ".csv") p.replace_extension();
  return p.string() + suffix;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_outcome(const trial::TrialOutcome& a, const trial::TrialOutcome& b) {
  return a.reason == b.reason && a.heel_strikes == b.heel_strikes &&
         same_bits(a.fitness_m, b.fitness_m) && same_bits(a.torque_cost_Nms, b.torque_cost_Nms) &&
         same_bits(a.sim_time_s, b.sim_time_s) && same_bits(a.positive_work_J, b.positive_work_J);
}

void print_row(const char* name, const trial::MetricStats& m, const char* fmt_mean) {
  if (m.n == 0) {
    std::printf("  %-24s %12s %12s %6d\n", name, "-", "-", 0);
    return;
  }
  char mean[32], sd[32];
  std::snprintf(mean, sizeof mean, fmt_mean, m.mean);
  std::snprintf(sd, sizeof sd, fmt_mean, m.sd);
  std::printf("  %-24s %12s %12s %6d\n", name, mean, sd, m.n);
}

/// The lenient readings of C_mt under it (docs/REPRODUCTION.md "The definition of C_mt").
void print_lenient_cmt(const trial::MetricStats& net_power, const trial::MetricStats& joint_net,
                       const trial::MetricStats& net) {
  print_row("  net positive power", net_power, "%.4f");
  print_row("  joints' net work if +", joint_net, "%.4f");
  print_row("  net work", net, "%.4f");
}

int run_eval(const EvalArgs& a) {
  if (parallel::mpi::rank() > 0)
    return parallel::mpi::serve(
        [&a](const std::string&) {
          return mpi_session(a, load_eval_trial(a, walker::load_genotype(a.genotype).layout.model));
        },
        a.mpi);
  // load and validate everything before running or writing anything
  const control::Genotype genotype = walker::load_genotype(a.genotype);
  const EvalTrial et = load_eval_trial(a, genotype.layout.model);
  const bool want_kinematics = !a.kinematics.empty();
  if (want_kinematics && (a.kinematics_trial < 0 || a.kinematics_trial >= a.terrains))
    throw InputError("--kinematics-trial", 0, "",
                     "a trial index in [0, " + std::to_string(a.terrains - 1) + "]",
                     std::to_string(a.kinematics_trial));
  check_output_file(a.out, "--out");
  if (want_kinematics) check_output_file(a.kinematics, "--kinematics");

  // the trials
  const auto t0 = std::chrono::steady_clock::now();
  parallel::mpi::SessionInfo mpi_info;
  mpi_info.useful_tasks = a.terrains;
  mpi_info.useful_what = "trials (--terrains)";
  mpi_info.fault_hint = [] { return std::string("no output was written; run the command again"); };
  const auto evaluator = parallel::mpi::make_evaluator(mpi_session(a, et), mpi_info, a.mpi);
  std::vector<trial::EvalTask> tasks(static_cast<std::size_t>(a.terrains));
  for (int i = 0; i < a.terrains; ++i)
    tasks[static_cast<std::size_t>(i)] =
        trial3d::eval_task(et, genotype, a.seed, static_cast<std::uint64_t>(i));
  std::vector<trial::TrialOutcome> outcomes(tasks.size());
  evaluator->evaluate(tasks, outcomes);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // outputs: every file is complete before it is renamed into place
  AtomicFile trials(a.out);
  trials.stream() << trial::eval_csv_header();
  for (int i = 0; i < a.terrains; ++i)
    trials.stream() << trial::eval_csv_row(i, a.seed, outcomes[static_cast<std::size_t>(i)]);
  std::unique_ptr<AtomicFile> kin;
  std::function<void(const std::string&)> write_terrain;  // the kinematics trial's ground
  if (want_kinematics) {
    // the same trial again, alone, with a sink: the outcome must be the same bits
    kin = std::make_unique<AtomicFile>(a.kinematics);
    const auto k = static_cast<std::size_t>(a.kinematics_trial);
    trial::TrialOutcome again;
    if (et.model == "3d") {
      trial3d::Kinematics3dCsvWriter writer(kin->stream(), a.kinematics_every);
      again = trial3d::run_eval_task(et, tasks[k], nullptr, &writer, &write_terrain);
    } else {
      trial::KinematicsCsvWriter writer(kin->stream(), a.kinematics_every);
      again = trial3d::run_eval_task(et, tasks[k], &writer, nullptr, &write_terrain);
    }
    if (!same_outcome(again, outcomes[k]))
      throw std::runtime_error("trial " + std::to_string(a.kinematics_trial) +
                               " gave a different outcome when run again (non-determinism)");
  }
  trials.commit();
  const std::string resolved = a.out + ".config.yaml";
  const std::string resolved_text = "# resolved trial config of " +
                                    (a.config.empty() ? std::string("the built-in defaults")
                                                      : a.config) +
                                    " (defaults filled in)\n" + et.resolved;
  write_file_atomic(resolved, resolved_text);
  std::string terrain_csv;
  if (kin) {
    kin->commit();
    terrain_csv = path_beside(a.kinematics, ".terrain.csv");
    write_terrain(terrain_csv);
    // the model's geometry for scripts/view, beside the kinematics it draws
    write_file_atomic(path_beside(a.kinematics, ".config.yaml"), resolved_text);
  }

  // the table
  const trial::TrialSummary s = trial::summarise(outcomes);
  std::printf("lrwalk eval: %s\n", a.genotype.c_str());
  std::printf("  %d trials on %s (seed %llu), torque budget %g N m s, time cap %g s\n",
              s.trials, et.preset.c_str(), static_cast<unsigned long long>(a.seed),
              et.torque_budget_Nms, et.time_cap_s);
  std::printf("  wall time %.2f s (%.1f trials/s, trials on %s)\n", wall_s,
              wall_s > 0 ? s.trials / wall_s : 0.0, et.runner->kernel().c_str());
  std::printf("  falls %d / %d = %.1f %%\n", s.falls, s.trials, s.fall_pct);
  std::printf("  end reasons:");
  for (const auto& [reason, name] : enum_names(trial::EndReason{}))
    if (s.end_reasons[static_cast<std::size_t>(reason)] > 0)
      std::printf(" %s %d", name, s.end_reasons[static_cast<std::size_t>(reason)]);
  std::printf("\n");
  {
    // how the trials fell (docs/MODEL3D.md and docs/MODEL2D.md "Fall causes")
    std::printf("  fall causes:");
    for (const auto& [cause, name] : enum_names(trial::FallCause{}))
      if (cause != trial::FallCause::none && s.fall_causes[static_cast<std::size_t>(cause)] > 0)
        std::printf(" %s %d", name, s.fall_causes[static_cast<std::size_t>(cause)]);
    std::printf("\n  stance phases with a contact break: %d / %d = %.1f %%\n", s.stance_breaks,
                s.stance_phases,
                s.stance_phases > 0 ? 100.0 * s.stance_breaks / s.stance_phases : 0.0);
    std::printf("  swing-foot scuffs: %d, %.3f per stance phase\n", s.swing_scuffs,
                s.stance_phases > 0 ? static_cast<double>(s.swing_scuffs) / s.stance_phases : 0.0);
  }
  std::printf("\n  %-24s %12s %12s %6s\n", "all trials", "mean", "sd", "n");
  print_row("fitness (m)", s.fitness_m, "%.3f");
  print_row("C_mt (1)", s.cmt, "%.4f");
  print_lenient_cmt(s.cmt_net_power, s.cmt_joint_net, s.cmt_net);
  print_row("speed (m/s)", s.mean_speed_mps, "%.3f");
  print_row("step length (m)", s.step_length_m, "%.3f");
  print_row("double stance (%)", s.double_stance_pct, "%.2f");
  print_row("heel strikes", s.heel_strikes, "%.1f");
  print_row("torque cost (N m s)", s.torque_cost_Nms, "%.1f");
  print_row("sim time (s)", s.sim_time_s, "%.2f");
  std::printf("\n  %-24s %12s %12s %6s\n", "trials without a fall", "mean", "sd", "n");
  print_row("C_mt (1)", s.walking_cmt, "%.4f");
  print_lenient_cmt(s.walking_cmt_net_power, s.walking_cmt_joint_net, s.walking_cmt_net);
  print_row("speed (m/s)", s.walking_speed_mps, "%.3f");
  print_row("step length (m)", s.walking_step_length_m, "%.3f");
  print_row("double stance (%)", s.walking_double_stance_pct, "%.2f");
  std::printf("\n  trials      %s\n  config      %s\n", a.out.c_str(), resolved.c_str());
  if (kin)
    std::printf("  kinematics  %s (trial %d, every %d steps)\n  terrain     %s\n",
                a.kinematics.c_str(), a.kinematics_trial, a.kinematics_every, terrain_csv.c_str());
  return 0;
}

}  // namespace

void register_eval(CLI::App& app, Command& cmd) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Evaluate a genotype on N random terrains: fall %, C_mt, speed, step length, "
              "double stance; one CSV row per trial");
  sub->add_option("genotype", args->genotype, "genotype file (YAML, see genotype_io.hpp)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--config,-c", args->config,
                  "trial config (YAML) of the genotype's model: 2D e.g. "
                  "configs/trial/paper2d_lpd.yaml (default: paper2d terrain, budget 3000 N m s), "
                  "3D e.g. configs/trial/paper3d.yaml (default: slightly_rough, 1000 N m s)")
      ->check(CLI::ExistingFile);
  add_trials_option(*sub, "--terrains,-n", args->terrains, "number of trials (terrains)")
      ->required();
  add_seed_option(*sub, "--seed", args->seed, "run seed: trial i uses terrain stream {seed, i}")
      ->required();
  add_threads_option(*sub, args->threads,
                     "OpenMP threads (0: all, or OMP_NUM_THREADS); results do not depend on it")
      ->capture_default_str();
  add_simd_option(*sub, args->simd);
  sub->add_option("--set", args->overrides,
                  "override a config key, e.g. --set torque_budget=1000 (repeatable)");
  sub->add_option("--out,-o", args->out, "per-trial CSV to write")->capture_default_str();
  sub->add_option("--kinematics", args->kinematics,
                  "write one trial's kinematics here (CSV) and its terrain beside it "
                  "(<name>.terrain.csv)");
  sub->add_option("--kinematics-trial", args->kinematics_trial,
                  "which trial's kinematics, in [0, --terrains - 1]")
      ->capture_default_str()
      ->check(CLI::Range(0, kMaxTrials - 1));
  sub->add_option("--kinematics-every", args->kinematics_every,
                  "write every n-th step (2D 0.2 ms: 10 is 500 Hz; 3D 1 ms: 10 is 100 Hz)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000000));
  parallel::mpi::add_cli_options(*sub, args->mpi);
  sub->callback([&cmd, args] { cmd.run = [args] { return run_eval(*args); }; });
}

}  // namespace lrwalk::app
