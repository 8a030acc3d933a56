// lrwalk rsil-mask RUN_DIR... [--stage NAME] [--threshold 0.8] [--out mask.yaml]
// lrwalk rsil-mask --table docs/paper-results.yaml [--threshold 0.8] [--out mask.yaml]
//                  [--sil3d mask3d.yaml]
#include <cstdio>

#include "commands.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/evolve/rsil.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial3d/sensors.hpp"

namespace lrwalk::app {

namespace {
struct RsilArgs {
  std::vector<std::string> run_dirs;
  std::string table;
  std::string stage;
  double threshold = 0.8;
  std::string out;
  std::string sil3d_out;
};

int run_rsil(const RsilArgs& a) {
  const auto& l = trial::sensor_layout();
  if (!a.table.empty() && !a.run_dirs.empty())
    throw InputError("--table", 0, "", "either run directories or --table FILE",
                     "both (" + std::to_string(a.run_dirs.size()) + " run directories)");
  if (!a.out.empty()) check_output_file(a.out, "--out");
  if (!a.sil3d_out.empty()) check_output_file(a.sil3d_out, "--sil3d");
  evolve::SurvivalTable t;
  std::string source;
  if (!a.table.empty()) {
    t = evolve::read_survival_table(a.table, l);
    source = "survival frequencies of " + a.table;
  } else {
    if (a.run_dirs.empty()) throw InputError("rsil-mask: give run directories or --table FILE");
    std::vector<control::ConnectionMask> masks;
    for (const auto& d : a.run_dirs) masks.push_back(evolve::run_final_mask(d, a.stage));
    t = evolve::survival_frequencies(masks);
    source = std::to_string(masks.size()) + " pruned runs";
  }
  const auto mask = evolve::threshold_mask(t, l, a.threshold);
  std::printf("how often each connection survived pruning (%s):\n%s", source.c_str(),
              evolve::survival_table_text(t, l).c_str());
  std::printf("kept (>= %.2f), non-local connections per network:", a.threshold);
  for (int n = 0; n < l.num_networks(); ++n) std::printf(" %d", mask.count_nonlocal(l, n));
  std::printf("  (%d of %d in all)\n", mask.count_nonlocal(l),
              control::ConnectionMask::fil(l).count_nonlocal(l));
  if (!a.out.empty()) {
    char th[32];
    std::snprintf(th, sizeof th, "%.2f", a.threshold);
    write_file_atomic(a.out, control::mask_to_yaml(mask, l,
                                                   "RSIL mask: connections that survived pruning "
                                                   "in >= " + std::string(th) + " of " + source +
                                                       " (lrwalk rsil-mask), plus local links"));
    std::printf("mask written to %s\n", a.out.c_str());
  }
  if (!a.sil3d_out.empty()) {
    // Section 2.5.3: the 3D walker's six shared networks take these connections (identities
    // only); the hip adduction network gets its own
    const auto& l3 = trial3d::sensor_layout();
    const auto m3 = trial3d::sil3d_mask(mask);
    write_file_atomic(a.sil3d_out,
                      control::mask_to_yaml(m3, l3,
                                            "3D SIL mask (Section 2.5.3): the six shared networks "
                                            "as the 2D mask of " + source +
                                                "; hip adduction: roll, yaw, adduction, stance "
                                                "ankle, their rates, bias (lrwalk rsil-mask "
                                                "--sil3d)"));
    std::printf("3D SIL mask (%d connections, %d non-local) written to %s\n", m3.count(),
                m3.count_nonlocal(l3), a.sil3d_out.c_str());
  }
  return 0;
}
}  // namespace

void register_rsil(CLI::App& app, Command& cmd) {
  auto a = std::make_shared<RsilArgs>();
  CLI::App* sub = app.add_subcommand(
      "rsil-mask", "Threshold analysis (Section 2.7.5): survival of each connection over pruned runs "
                   "(Table 3) and the reduced mask of those kept in >= threshold of runs");
  sub->add_option("run_dirs", a->run_dirs, "run directories of lrwalk evolve (pruned runs)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--table", a->table, "read frequencies from a YAML table (table3_survival layout) "
                                       "instead, e.g. docs/paper-results.yaml")
      ->check(CLI::ExistingFile);
  sub->add_option("--stage", a->stage, "stage whose winner's mask counts (default: the last)");
  sub->add_option("--threshold", a->threshold, "share of runs a connection must survive in")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--out,-o", a->out, "write the mask file here");
  sub->add_option("--sil3d", a->sil3d_out,
                  "also write the 3D SIL mask lifted from it here (Section 2.5.3: the shared "
                  "networks keep these connections, hip adduction gets roll, yaw, adduction and "
                  "stance ankle with their rates)");
  sub->callback([&cmd, a] { cmd.run = [a] { return run_rsil(*a); }; });
}

}  // namespace lrwalk::app
