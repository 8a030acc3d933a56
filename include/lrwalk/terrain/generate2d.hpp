// The paper's 2D rough terrain (Section 2.2): a random walk of heights on a 0.1 m grid, smoothed
// by a 5-point centred moving average, flat under the standing walker; and the statistics the
// paper quotes for it (slope within +-10 deg, step-to-step sd ~5.4% leg length). See
// docs/TERRAIN.md for the algorithm and measured numbers.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lrwalk/core/config.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/terrain/profile.hpp"

namespace lrwalk::terrain {

/// x of the first profile point: the ground is flat from here (and continues flat to its left).
inline constexpr double kProfileStartX_m = -2.0;
/// Leg length of the paper's 2D model including the foot, 0.43 + 0.43 + 0.068 m; the paper quotes
/// terrain roughness in % of it.
inline constexpr double kPaperLegLength_m = 0.928;
/// Step length used for the step-to-step statistic by default: close to the FIL step length
/// (0.966 m, Table 5) and a whole number of 0.1 m grid spacings.
inline constexpr double kDefaultStatsStepLength_m = 1.0;

/// Parameters of the 2D terrain generator. Defaults are the paper's settings (Section 2.2).
struct Terrain2dParams {
  double spacing_m = 0.1;         ///< x distance between profile points, m, in [0.01, 10]
  double step_m = 0.0176;         ///< random-walk vertical step, m, in [0, 1]
  int smoothing_points = 5;       ///< centred moving-average window, points, odd, in [1, 101]
  double flat_until_m = 0.2;      ///< ground is exactly y = 0 for x <= this, m, >= -2
  double length_m = 500.0;        ///< last profile point at x <= this, m, in [0, 1e5]
  double roughness_scale = 1.0;   ///< multiplies all heights, 1, in [0, 10]; 0 gives flat ground

  template <class V>
  void visit(V& v) {
    v("spacing", spacing_m, between(0.01, 10.0, "m"));
    v("step", step_m, between(0.0, 1.0, "m"));
    v("smoothing", smoothing_points, between(1, 101, "points (odd)"));
    v("flat_until", flat_until_m, between(kProfileStartX_m, 1e5, "m"));
    v("length", length_m, between(0.0, 1e5, "m"));
    v("scale", roughness_scale, between(0.0, 10.0, ""));
  }
};

/// Checks every field against its range and the window for oddness; throws lrwalk::InputError
/// naming `source` (e.g. a file name or a flag) and the key.
void validate(const Terrain2dParams& params, const std::string& source = "terrain parameters");

/// Largest |slope| the generator can produce, deg: atan(scale * step / spacing) (9.98 deg for the
/// paper's settings). A moving average of a walk with steps +-step cannot exceed it.
double slope_bound_deg(const Terrain2dParams& params);

/// Centred moving average in "valid" mode: output j is the mean of values[j .. j+window-1]
/// (centred on input j + window/2), so the output has values.size() - window + 1 entries (none
/// if values is shorter than the window). window must be odd and >= 1.
std::vector<double> centred_moving_average(std::span<const double> values, int window);

/// Generates the profile of Section 2.2 with the given stream:
///   points x_i = -2 m + i * spacing up to x <= length;
///   an integer walk n_j: 0 up to the flat part's end (+ half a window), then n_j = n_{j-1} +- 1,
///   each sign with probability 1/2 (one rng.bernoulli(0.5) per step);
///   y_i = scale * step * (mean of n over the window centred on i).
/// Points up to flat_until are exactly 0 (Profile::at(x) == 0 for every x <= flat_until) and
/// every segment's |slope| <= slope_bound_deg(params). A longer length extends a shorter one
/// drawn from the same stream. Throws InputError for invalid params.
Profile generate_profile(const Terrain2dParams& params, Rng& rng);

/// generate_profile with the terrain stream of a seed, Rng(StreamPurpose::terrain, {seed}).
Profile profile_for_seed(const Terrain2dParams& params, std::uint64_t seed);

/// Statistics of a profile beyond some x (the rough part).
struct ProfileStats {
  double max_slope_deg;            ///< max |slope| of the segments starting at x >= from_x, deg
  double step_to_step_sd_m;        ///< sd of h(x + step_length) - h(x), m (0 if < 2 samples)
  double step_to_step_sd_pct_leg;  ///< the same in % of the leg length
  double step_length_m;            ///< the step length used, m
  std::size_t points;              ///< number of samples h(x + step_length) - h(x) used
};

/// Measures a profile: the differences are taken at the grid points x_i >= from_x with
/// x_i + step_length <= the last point (heights by Profile::at, so any step length works), and
/// their standard deviation is the sample sd about their mean. step_length_m and leg_length_m
/// must be > 0 (std::invalid_argument otherwise).
ProfileStats profile_statistics(const Profile& profile, double from_x_m,
                                double step_length_m = kDefaultStatsStepLength_m,
                                double leg_length_m = kPaperLegLength_m);

/// Writes the profile as CSV with header `x,y` (m, one row per point, shortest round-trip
/// digits), atomically (temporary file renamed into place). A path whose directory does not
/// exist is an InputError; I/O failures are std::runtime_error; no partial file remains.
void write_profile_csv(const Profile& profile, const std::string& path);

}  // namespace lrwalk::terrain
