// lrwalk terrain PRESET --seed S [--length L] [--out FILE.csv] [--step-length L] [--image FILE.ppm]:
// generates a 2D terrain profile (Section 2.2) or, for a `kind: heightfield` preset, a 3D
// heightfield (Appendix A); prints its statistics and optionally writes CSV (and for 3D a PPM).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/generate3d.hpp"
#include "lrwalk/terrain/presets.hpp"

namespace lrwalk::app {

namespace {

struct TerrainOptions {
  std::string preset;
  std::uint64_t seed = 0;
  std::optional<double> length_m;
  std::string out;
  std::string image;
  std::optional<double> step_length_m;  ///< unset: the default of the preset's kind
};

double checked_step_length(const TerrainOptions& o, double default_m) {
  const double l = o.step_length_m.value_or(default_m);
  if (!(l > 0.0) || !std::isfinite(l))
    throw InputError("--step-length", 0, "", "a step length > 0 m", std::to_string(l));
  return l;
}

/// A 3D heightfield preset (Appendix A).
int run_heightfield(const TerrainOptions& o, const std::string& preset_file) {
  // load and validate: the preset, then the command-line overrides
  terrain::Terrain3dParams params = terrain::load_heightfield_preset(preset_file);
  if (o.length_m) {
    params.length_m = *o.length_m;
    terrain::validate(params, "--length");
  }
  const double step_length_m = checked_step_length(o, terrain::kDefaultStatsStepLength3d_m);

  // both output directories before anything is written (no partial set of files)
  for (const auto& [flag, path] : {std::pair{"--out", o.out}, std::pair{"--image", o.image}})
    if (!path.empty()) check_output_file(path, flag);

  // generate, measure the rough part, write the requested files
  const terrain::Heightfield field = terrain::heightfield_for_seed(params, o.seed);
  const terrain::Heightfield3dStats st =
      terrain::heightfield_statistics(field, params.flat_until_m, step_length_m);
  if (!o.out.empty()) terrain::write_heightfield_csv(field, o.out, "--out");
  if (!o.image.empty()) terrain::write_heightfield_ppm(field, o.image, "--image");

  std::printf("terrain preset  %s (%s)\n", o.preset.c_str(), preset_file.c_str());
  std::printf("kind            heightfield (3D, Appendix A): r = %g m, scale = %g, smoothing %d x %d\n",
              params.r_m, params.scale, params.smoothing_nodes, params.smoothing_nodes);
  std::printf("seed            %llu\n", static_cast<unsigned long long>(o.seed));
  std::printf("grid            %d x %d nodes (x by y), x = %g .. %g m, y = %g .. %g m, every %g m\n",
              field.nx, field.ny, field.x0_m, field.x_max_m(), field.y0_m, field.y_max_m(),
              field.spacing_m);
  std::printf("flat part       z = 0 for x <= %g m (the walker starts at x = 0)\n",
              params.flat_until_m);
  std::printf("max slope       %.3f deg (triangles; bound %.3f deg), %.3f deg along x (bound %.3f deg)\n",
              st.max_slope_deg, terrain::slope_bound_deg(params), st.max_slope_x_deg,
              terrain::slope_bound_x_deg(params));
  std::printf("step-to-step sd %.5f m = %.3f %% of the %.3f m Flame leg length\n",
              st.step_to_step_sd_m, st.step_to_step_sd_pct_leg, terrain::kFlameLegLength_m);
  std::printf("                sd of z(x + %g m, y) - z(x, y) over %zu nodes x >= %g m, all rows\n",
              st.step_length_m, st.samples, params.flat_until_m);
  std::printf("                (paper: r = 0.002 ~0.36 %%, r = 0.01 ~2.0 %%, r = 0.02 ~3.55 %%)\n");
  if (!o.out.empty()) std::printf("wrote           %s\n", o.out.c_str());
  if (!o.image.empty()) std::printf("wrote           %s\n", o.image.c_str());
  return 0;
}

int run_terrain(const TerrainOptions& o) {
  const std::string preset_file = terrain::resolve_terrain_preset(o.preset);
  if (terrain::is_heightfield_preset(preset_file)) return run_heightfield(o, preset_file);
  if (!o.image.empty())
    throw InputError("--image", 0, "", "a 3D heightfield preset (kind: heightfield)",
                     "'" + o.preset + "', a 2D profile preset");

  // load and validate: the preset, then the command-line overrides
  terrain::Terrain2dParams params = terrain::load_terrain_preset(preset_file);
  if (o.length_m) {
    params.length_m = *o.length_m;
    terrain::validate(params, "--length");
  }
  const double step_length_m = checked_step_length(o, terrain::kDefaultStatsStepLength_m);

  // generate and measure the rough part
  const terrain::Profile profile = terrain::profile_for_seed(params, o.seed);
  const terrain::ProfileStats st =
      terrain::profile_statistics(profile, params.flat_until_m, step_length_m);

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
      "Generate a rough terrain from a preset and a seed and print its slope and step-to-step "
      "statistics: a 2D profile (paper Section 2.2; optionally written as x,y CSV) or, for a "
      "`kind: heightfield` preset, a 3D heightfield (Appendix A; optionally written as x,y,z CSV "
      "and as a shaded-relief PPM image).");
  sub->add_option("preset", opts->preset,
                  "Preset name (terrain/<name>.yaml: 2D paper2d, flat; 3D slightly_rough, "
                  "tournament_3d, rough_max) or a path to a .yaml file")
      ->required();
  add_seed_option(*sub, "--seed", opts->seed, "Terrain seed (stream Rng(terrain, {seed}))")
      ->required();
  sub->add_option("--length", opts->length_m,
                  "Last x of the profile or heightfield, m (overrides the preset's length)");
  sub->add_option("--out", opts->out,
                  "Write the terrain here as CSV: header x,y (2D) or x,y,z (3D, one row per node), m");
  sub->add_option("--image", opts->image,
                  "3D only: write a binary PPM (P6) image of the heightfield here (x to the right, "
                  "colour by height, shaded relief)");
  sub->add_option("--step-length", opts->step_length_m,
                  "Step length of the step-to-step statistic, m (default 1.0 for 2D, 0.65 = one Flame "
                  "leg length for 3D)");
  sub->callback([&cmd, opts] { cmd.run = [opts] { return run_terrain(*opts); }; });
}

}  // namespace lrwalk::app
