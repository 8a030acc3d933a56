// lrwalk simulate CONFIG [--set KEY=VALUE ...] [--out traj.csv]
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/sim/simulation.hpp"

namespace lrwalk::app {

namespace {
struct SimulateArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string out = "trajectory.csv";
  bool quiet = false;
};

int run_simulate(const SimulateArgs& a) {
  const sim::SimulationConfig cfg = sim::load_simulation_config(a.config, a.overrides);
  check_output_file(a.out, "--out");

  AtomicFile traj(a.out);
  traj.stream() << sim::trajectory_csv_header();
  const sim::SimulationSummary s = sim::run_simulation(
      cfg, [&](const sim::Sample& smp) { traj.stream() << sim::trajectory_csv_row(smp); });
  traj.commit();
  const std::string resolved = a.out + ".config.yaml";
  write_file_atomic(resolved, "# resolved config of " + a.config + " (defaults filled in)\n" +
                                  write_config(cfg));

  if (a.quiet) return 0;
  const auto& q = s.final_state.q;
  std::printf("lrwalk simulate: %s\n", a.config.c_str());
  std::printf("  status          %s\n",
              s.diverged ? ("DIVERGED at t = " + std::to_string(s.end_time_s) + " s: " + s.problem)
                               .c_str()
                         : "completed");
  std::printf("  simulated       %.4f s in %lld steps of %g s (%s)\n", s.end_time_s, s.steps,
              cfg.integrator.dt_s, enum_name(cfg.integrator.method));
  std::printf("  wall time       %.3f s (%.0f ns/step)\n", s.wall_s,
              s.steps ? 1e9 * s.wall_s / static_cast<double>(s.steps) : 0.0);
  std::printf("  hip at end      x = %.4f m, y = %.4f m, torso %.4f rad\n", q[0], q[1], q[2]);
  if (!s.diverged) {
    std::printf("  total energy    %.6f J -> %.6f J (change %.3g J)\n", s.energy_start_J,
                s.energy_end_J, s.energy_end_J - s.energy_start_J);
    std::printf("  contacts at end");
    const char* names[] = {"heel_l", "toe_l", "heel_r", "toe_r"};
    for (int i = 0; i < 4; ++i)
      std::printf(" %s %s (%.1f N)", names[i], s.contacts_end[i] ? "on" : "off",
                  s.normal_force_end_N[i]);
    std::printf("\n");
  }
  std::printf("  trajectory      %s\n  config          %s\n", a.out.c_str(), resolved.c_str());
  return 0;
}
}  // namespace

void register_simulate(CLI::App& app, Command& cmd) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Run one simulation from a YAML config and write "
                                                 "its trajectory (CSV) and resolved config");
  sub->add_option("config", args->config, "simulation config (YAML), e.g. configs/simulate/*.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--set", args->overrides,
                  "override a config key, e.g. --set integrator.dt=1e-4 (repeatable)");
  sub->add_option("--out,-o", args->out, "trajectory CSV to write")->capture_default_str();
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  sub->callback([&cmd, args] { cmd.run = [args] { return run_simulate(*args); }; });
}

}  // namespace lrwalk::app
