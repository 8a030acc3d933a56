// lrwalk calibrate GENOTYPE [--config C] [--seed S] [--max-trials N] [--out G.yaml]
// lrwalk pd-genotype --kp ... --kd ... --set-point ... [--init-*] [--t-init T] --out G.yaml
#include <cstdio>
#include <limits>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "trial_model.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/calibrate.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::app {

namespace {

struct CalibrateArgs {
  std::string genotype, config, out;
  std::vector<std::string> overrides;
  std::uint64_t seed = 1;
  int max_trials = 100;
};

int run_calibrate(const CalibrateArgs& a) {
  const control::Genotype g = walker::load_genotype(a.genotype);
  if (g.layout.model != "2d")
    throw InputError(a.genotype, 0, "model",
                     "a 2D genotype (calibrate measures the 2D model's sensor ranges)",
                     "model " + g.layout.model);
  const trial::TrialConfig cfg = load_trial_config_of_model(
      "2d", a.config, a.overrides, a.genotype,
      [&] { return trial::load_trial_config(a.config, a.overrides); });
  check_output_file(a.out.empty() ? a.genotype : a.out, a.out.empty() ? "genotype" : "--out");
  const trial::Calibration c = trial::calibrate(g, cfg, a.seed, a.max_trials);
  if (!c.found)
    throw InputError(a.genotype + ": no trial without a fall in " + std::to_string(a.max_trials) +
                     " terrains (seed " + std::to_string(a.seed) + "); nothing written");
  const auto& l = g.layout;
  std::printf("calibrated on trial %d (terrain seed %llu), which did not fall:\n", c.trial_index,
              static_cast<unsigned long long>(a.seed));
  std::printf("  %-10s %10s %10s %10s %10s\n", "input", "min", "max", "scale", "shift");
  for (int i = 0; i < l.num_inputs(); ++i)
    if (i != l.bias)
      std::printf("  %-10s %10.4f %10.4f %10.4f %10.4f\n", l.inputs[i].c_str(), c.lo[i], c.hi[i],
                  c.genotype.normalisation.scale[i], c.genotype.normalisation.shift[i]);
  const std::string out = a.out.empty() ? a.genotype : a.out;
  control::save_genotype(c.genotype, out);
  std::printf("weights re-expressed for the new normalisation (same torques); written to %s\n",
              out.c_str());
  return 0;
}

struct PdArgs {
  std::vector<double> kp, kd, set, init_kp, init_kd, init_set;
  double t_init = 1.0;
  double output_scale = 100.0;
  std::string out;
};

int run_pd_genotype(const PdArgs& a) {
  const auto& l = trial::sensor_layout();
  auto six = [](const std::vector<double>& v, const char* name) {
    if (v.size() != 6)
      throw InputError("--" + std::string(name), 0, name, "6 values (one per network)",
                       std::to_string(v.size()));
  };
  six(a.kp, "kp");
  six(a.kd, "kd");
  six(a.set, "set-point");
  check_output_file(a.out, "--out");
  const bool init = !a.init_set.empty();
  control::Genotype g = control::Genotype::zeros(l, control::ConnectionMask::lpd(l),
                                                 control::OutputMode::torque, init);
  g.output_scale = a.output_scale;
  g.w_walk = control::pd_equivalent_weights(l, g.normalisation, a.kp, a.kd, a.set, g.output_scale);
  if (init) {
    six(a.init_set, "init-set-point");
    const auto& ikp = a.init_kp.empty() ? a.kp : a.init_kp;
    const auto& ikd = a.init_kd.empty() ? a.kd : a.init_kd;
    six(ikp, "init-kp");
    six(ikd, "init-kd");
    g.w_init = control::pd_equivalent_weights(l, g.normalisation, ikp, ikd, a.init_set,
                                              g.output_scale);
    if (!(a.t_init >= 0 && a.t_init <= 2))
      throw InputError("--t-init", 0, "t-init", "a time in [0, 2] s", std::to_string(a.t_init));
    g.t_init_s = a.t_init;
  }
  control::save_genotype(g, a.out);
  std::printf("LPD genotype equivalent to PD controllers written to %s\n", a.out.c_str());
  return 0;
}

}  // namespace

void register_genotype(CLI::App& app, Command& cmd) {
  auto c = std::make_shared<CalibrateArgs>();
  CLI::App* cal = app.add_subcommand(
      "calibrate", "Measure a genotype's sensor ranges on a non-falling trial (Appendix B) and "
                   "write that normalisation into it, weights re-expressed to keep its behaviour");
  cal->add_option("genotype", c->genotype, "genotype file")->required()->check(CLI::ExistingFile);
  cal->add_option("--config,-c", c->config, "trial config (default: built-in)")
      ->check(CLI::ExistingFile);
  cal->add_option("--set", c->overrides, "override a trial config key (repeatable)");
  add_seed_option(*cal, "--seed,-s", c->seed, "terrain seed")->capture_default_str();
  add_trials_option(*cal, "--max-trials", c->max_trials, "terrains to try for a trial without a fall")
      ->capture_default_str();
  cal->add_option("--out,-o", c->out, "write here (default: in place)");
  cal->callback([&cmd, c] { cmd.run = [c] { return run_calibrate(*c); }; });

  auto p = std::make_shared<PdArgs>();
  CLI::App* pd = app.add_subcommand(
      "pd-genotype", "Write an LPD genotype equivalent to PD controllers on each network's local "
                     "angle: tau = -(kp (phi - set) + kd phi') (networks: upper_body, inter_leg, "
                     "stance_knee, swing_knee, stance_ankle, swing_ankle)");
  // every number finite (gains and set points of any sign)
  const CLI::Range finite(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  pd->add_option("--kp", p->kp, "6 gains, N m/rad")->required()->expected(6)->delimiter(',')
      ->check(finite);
  pd->add_option("--kd", p->kd, "6 gains, N m s/rad")->required()->expected(6)->delimiter(',')
      ->check(finite);
  pd->add_option("--set-point", p->set, "6 set points, rad (phi_b, phi_il, knees, ankles)")
      ->required()->expected(6)->delimiter(',')->check(finite);
  pd->add_option("--init-set-point", p->init_set, "initiation set points (turns on gait initiation)")
      ->expected(6)->delimiter(',')->check(finite);
  pd->add_option("--init-kp", p->init_kp, "initiation gains (default: --kp)")->expected(6)->delimiter(',')
      ->check(finite);
  pd->add_option("--init-kd", p->init_kd, "initiation gains (default: --kd)")->expected(6)->delimiter(',')
      ->check(finite);
  pd->add_option("--t-init", p->t_init, "initiation time, s in [0, 2]")->capture_default_str()
      ->check(CLI::Range(0.0, 2.0));
  pd->add_option("--output-scale", p->output_scale, "N m per unit of network output, > 0")
      ->capture_default_str()
      ->check(CLI::PositiveNumber & finite);
  pd->add_option("--out,-o", p->out, "genotype file to write")->required();
  pd->callback([&cmd, p] { cmd.run = [p] { return run_pd_genotype(*p); }; });
}

}  // namespace lrwalk::app
