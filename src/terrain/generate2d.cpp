// The 2D terrain generator of Section 2.2 and its statistics.
#include "lrwalk/terrain/generate2d.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/stats.hpp"

namespace lrwalk::terrain {

namespace {

/// Checks the fields of Terrain2dParams against the ranges declared in its visit().
struct RangeChecker {
  const std::string& source;
  template <class T>
  void operator()(const char*, const T&) {}
  template <class T>
  void operator()(const char* key, const T& value, const Range& range) {
    const auto x = static_cast<double>(value);
    if (!std::isfinite(x) || !range.contains(x)) {
      throw InputError(source, 0, key, "a number in " + range.describe(), format_double(x));
    }
  }
};

double to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

void validate(const Terrain2dParams& params, const std::string& source) {
  RangeChecker check{source};
  Terrain2dParams copy = params;  // visit() is non-const; the checker only reads
  copy.visit(check);
  if (params.smoothing_points % 2 == 0)
    throw InputError(source, 0, "smoothing", "an odd number of points (a centred window)",
                     std::to_string(params.smoothing_points));
}

double slope_bound_deg(const Terrain2dParams& params) {
  return to_deg(std::atan(params.roughness_scale * params.step_m / params.spacing_m));
}

std::vector<double> centred_moving_average(std::span<const double> values, int window) {
  if (window < 1 || window % 2 == 0)
    throw std::invalid_argument("moving-average window must be odd and >= 1");
  const auto w = static_cast<std::size_t>(window);
  std::vector<double> out;
  if (values.size() < w) return out;
  out.resize(values.size() - w + 1);
  // each window summed afresh (no running sum), so no rounding error accumulates along x
  for (std::size_t j = 0; j < out.size(); ++j) {
    double sum = 0.0;
    for (std::size_t k = 0; k < w; ++k) sum += values[j + k];
    out[j] = sum / static_cast<double>(window);
  }
  return out;
}

Profile generate_profile(const Terrain2dParams& params, Rng& rng) {
  validate(params, "terrain parameters");
  const double dx = params.spacing_m;
  const double inv_dx = 1.0 / dx;  // as Profile computes it, so the flat end matches at()
  const auto half = static_cast<std::size_t>(params.smoothing_points / 2);

  // grid x_i = x0 + i dx for x_i <= length (a tolerance of 1e-9 spacings absorbs rounding)
  const auto n_points =
      static_cast<std::size_t>(std::floor((params.length_m - kProfileStartX_m) * inv_dx + 1e-9)) +
      1;

  // last grid point that must stay exactly 0: the end of the segment that holds flat_until, as
  // Profile::at locates it (u = (x - x0) / dx; if u is a whole number the segment's start suffices)
  const double u_flat = (params.flat_until_m - kProfileStartX_m) * inv_dx;
  auto last_flat = static_cast<std::size_t>(std::floor(u_flat));
  if (u_flat != std::floor(u_flat)) ++last_flat;

  // integer random walk on the padded grid j = i + half (half a window beyond both ends), so every
  // output point has a full centred window; it stays 0 until the window of the last flat point has
  // passed, so the smoothed flat part is exactly 0 and its first rough segment obeys the bound
  const std::size_t n_walk = n_points + 2 * half;
  std::vector<double> walk(n_walk, 0.0);  // whole numbers, exact in double
  const std::size_t first_step = last_flat + 2 * half + 1;  // padded index of the first step
  for (std::size_t j = first_step; j < n_walk; ++j)
    walk[j] = walk[j - 1] + (rng.bernoulli(0.5) ? 1.0 : -1.0);

  // centred moving average (Section 2.2: "smoothing it using a 5-point moving average"), scaled
  std::vector<double> heights = centred_moving_average(walk, params.smoothing_points);
  const double metres_per_unit = params.roughness_scale * params.step_m;
  for (double& y : heights) y = y * metres_per_unit + 0.0;  // + 0.0 turns -0 (scale 0) into 0
  return Profile(kProfileStartX_m, dx, std::move(heights));
}

Profile profile_for_seed(const Terrain2dParams& params, std::uint64_t seed) {
  Rng rng(StreamPurpose::terrain, {seed});
  return generate_profile(params, rng);
}

ProfileStats profile_statistics(const Profile& profile, double from_x_m, double step_length_m,
                                double leg_length_m) {
  if (!(step_length_m > 0.0)) throw std::invalid_argument("step length must be > 0");
  if (!(leg_length_m > 0.0)) throw std::invalid_argument("leg length must be > 0");
  const auto& h = profile.heights_m();
  const double x0 = profile.x0_m(), dx = profile.dx_m(), x_end = profile.x_end_m();
  ProfileStats s{0.0, 0.0, 0.0, step_length_m, 0};

  // max |slope| over the segments that start at or beyond from_x
  double max_rise_m = 0.0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    if (x0 + dx * static_cast<double>(i) < from_x_m) continue;
    max_rise_m = std::max(max_rise_m, std::abs(h[i + 1] - h[i]));
  }
  s.max_slope_deg = to_deg(std::atan(max_rise_m / dx));

  // differences h(x + L) - h(x) at the grid points beyond from_x; mean and sd in two passes
  std::vector<double> diffs;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = x0 + dx * static_cast<double>(i);
    if (x < from_x_m) continue;
    if (x + step_length_m > x_end + 1e-9 * dx) break;
    diffs.push_back(profile.height(x + step_length_m) - h[i]);
  }
  s.points = diffs.size();
  s.step_to_step_sd_m = sample_sd(diffs);
  s.step_to_step_sd_pct_leg = 100.0 * s.step_to_step_sd_m / leg_length_m;
  return s;
}

void write_profile_csv(const Profile& profile, const std::string& path) {
  check_output_file(path, "--out");
  AtomicFile file(path);
  auto& out = file.stream();
  out << "x,y\n";
  const auto& h = profile.heights_m();
  CsvRow row;
  for (std::size_t i = 0; i < h.size(); ++i) {
    out << row.add(profile.x0_m() + profile.dx_m() * static_cast<double>(i)).add(h[i]).take();
  }
  file.commit();
}

}  // namespace lrwalk::terrain
