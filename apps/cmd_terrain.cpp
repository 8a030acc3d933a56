// lrwalk terrain PRESET --seed S [--length L] [--out terrain.csv] [--step-length 1.0]:
// generates a 2D terrain profile (Section 2.2), prints its statistics, optionally writes x,y CSV.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"

namespace lrwalk::app {

namespace {

struct TerrainOptions {
  std::string preset;
  std::uint64_t seed = 0;
  std::optional<double> length_m;
  std::string out;
  double step_length_m = terrain::kDefaultStatsStepLength_m;
};

int run_terrain(const TerrainOptions& o) {
  // load and validate: the preset, then the command-line overrides
  const std::string preset_file = terrain::resolve_terrain_preset(o.preset);
  terrain::Terrain2dParams params = terrain::load_terrain_preset(preset_file);
  if (o.length_m) {
    params.length_m = *o.length_m;
    terrain::validate(params, "--length");
  }
  if (!(o.step_length_m > 0.0) || !std::isfinite(o.step_length_m))
    throw InputError("--step-length", 0, "", "a step length > 0 m",
                     std::to_string(o.step_length_m));

  // generate and measure the rough part
  const terrain::Profile profile = terrain::profile_for_seed(params, o.seed);
  const terrain::ProfileStats st =
      terrain::profile_statistics(profile, params.flat_until_m, o.step_length_m);

  if (!o.out.empty()) terrain::write_profile_csv(profile, o.out);

  const double bound_deg = terrain::slope_bound_deg(params);
  std::printf("terrain preset  %s (%s)\n", o.preset.c_str(), preset_file.c_str());
  std::printf("seed            %llu\n", static_cast<unsigned long long>(o.seed));
  std::printf("profile         %zu points, x = %g .. %g m every %g m, y = 0 up to x = %g m\n",
              profile.heights_m().size(), profile.x0_m(), profile.x_end_m(), profile.dx_m(),
              params.flat_until_m);
  std::printf("max |slope|     %.3f deg (bound atan(scale*step/spacing) = %.3f deg; %s)\n",
              st.max_slope_deg, bound_deg,
              st.max_slope_deg <= 10.0 ? "within the paper's +-10 deg"
                                       : "OUTSIDE the paper's +-10 deg");
  std::printf("step-to-step sd %.4f m = %.2f %% of the %.3f m leg length (paper: ~5.4 %%)\n",
              st.step_to_step_sd_m, st.step_to_step_sd_pct_leg, terrain::kPaperLegLength_m);
  std::printf("                sd of h(x + %g m) - h(x) over %zu grid points x >= %g m\n",
              st.step_length_m, st.points, params.flat_until_m);
  if (!o.out.empty()) std::printf("wrote           %s\n", o.out.c_str());
  return 0;
}

}  // namespace

void register_terrain(CLI::App& app, Command& cmd) {
  auto opts = std::make_shared<TerrainOptions>();
  CLI::App* sub = app.add_subcommand(
      "terrain",
      "Generate a 2D rough-terrain profile (paper Section 2.2) from a preset and a seed, print "
      "its slope and step-to-step statistics, and optionally write it as x,y CSV.");
  sub->add_option("preset", opts->preset,
                  "Preset name (terrain/<name>.yaml, e.g. paper2d, flat) or a path to a .yaml file")
      ->required();
  sub->add_option("--seed", opts->seed, "Terrain seed (stream Rng(terrain, {seed}))")->required();
  sub->add_option("--length", opts->length_m, "Profile length, m (overrides the preset)");
  sub->add_option("--out", opts->out, "Write the profile here as CSV with header x,y (m)");
  sub->add_option("--step-length", opts->step_length_m,
                  "Step length of the step-to-step statistic, m")
      ->capture_default_str();
  sub->callback([&cmd, opts] { cmd.run = [opts] { return run_terrain(*opts); }; });
}

}  // namespace lrwalk::app
