// The 3D terrain generator of Appendix A, its statistics and its CSV and PPM outputs.
#include "lrwalk/terrain/generate3d.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/stats.hpp"

namespace lrwalk::terrain {

namespace {

/// Checks the fields of Terrain3dParams against the ranges declared in its visit().
struct RangeChecker {
  const std::string& source;
  const std::function<int(const char*)>& line_of;
  int line(const char* key) const { return line_of ? line_of(key) : 0; }
  template <class T>
  void operator()(const char*, const T&) {}
  template <class T>
  void operator()(const char* key, const T& value, const Range& range) {
    const auto x = static_cast<double>(value);
    if (!std::isfinite(x) || !range.contains(x)) {
      throw InputError(source, line(key), key, "a number in " + range.describe(),
                       format_double(x));
    }
  }
};

/// Largest grid accepted, nodes (two int layers of the padded grid are held at once).
constexpr double kMaxNodes = 1e7;

double to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// Number of grid steps of `spacing` in `extent` (a tolerance of 1e-9 steps absorbs rounding).
int steps_in(double extent_m, double spacing_m) {
  return static_cast<int>(std::floor(extent_m / spacing_m + 1e-9));
}

/// One +-1 random-walk step.
int walk_step(Rng& rng) { return rng.bernoulli(0.5) ? 1 : -1; }

}  // namespace

void validate(const Terrain3dParams& params, const std::string& source,
              const std::function<int(const char* key)>& line_of_key) {
  RangeChecker check{source, line_of_key};
  Terrain3dParams copy = params;  // visit() is non-const; the checker only reads
  copy.visit(check);
  if (params.smoothing_nodes % 2 == 0)
    throw InputError(source, check.line("smoothing"), "smoothing", "an odd number of nodes (a centred window)",
                     std::to_string(params.smoothing_nodes));
  if (!(params.length_m >= params.x_start_m + params.spacing_m))
    throw InputError(source, check.line("length"), "length",
                     "at least x_start + spacing = " +
                         format_double(params.x_start_m + params.spacing_m) + " m (two columns)",
                     format_double(params.length_m));
  if (!(params.flat_until_m >= params.x_start_m))
    throw InputError(source, check.line("flat_until"), "flat_until",
                     "at least x_start = " + format_double(params.x_start_m) + " m",
                     format_double(params.flat_until_m));
  const double nx = std::floor((params.length_m - params.x_start_m) / params.spacing_m) + 1.0;
  const double ny = 2.0 * std::floor(params.width_m / 2.0 / params.spacing_m) + 1.0;
  if (nx * ny > kMaxNodes)
    throw InputError(source, check.line("length"), "length",
                     "a grid of at most " + format_double(kMaxNodes) + " nodes (length and width)",
                     format_double(nx) + " x " + format_double(ny) + " nodes");
}

Heightfield heightfield_grid(const Terrain3dParams& params) {
  Heightfield field;
  field.spacing_m = params.spacing_m;
  field.nx = steps_in(params.length_m - params.x_start_m, params.spacing_m) + 1;
  const int half_rows = steps_in(params.width_m / 2.0, params.spacing_m);
  field.ny = 2 * half_rows + 1;
  field.x0_m = params.x_start_m;
  field.y0_m = -half_rows * params.spacing_m;
  field.z_m.assign(static_cast<std::size_t>(field.nx) * static_cast<std::size_t>(field.ny), 0.0);
  return field;
}

std::vector<int> constrained_walk_layer(int rows, int cols, Rng& rng) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("a layer needs rows, cols >= 1");
  const auto at = [cols](int r, int c) { return static_cast<std::size_t>(r) * cols + c; };
  std::vector<int> m(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0);

  // row 0, column 0 -> cols-1: a standard 1D random walk with unit steps from 0
  for (int c = 1; c < cols; ++c) m[at(0, c)] = m[at(0, c - 1)] + walk_step(rng);

  // rows 1.., alternating direction: each starts where the previous one ended
  for (int r = 1; r < rows; ++r) {
    const bool backwards = (r % 2) == 1;
    const int dir = backwards ? -1 : 1;
    const int c0 = backwards ? cols - 1 : 0;
    // the first entry is a random-walk step from the entry above it
    m[at(r, c0)] = m[at(r - 1, c0)] + walk_step(rng);
    for (int k = 1; k < cols; ++k) {
      const int c = c0 + dir * k;
      const int p = m[at(r, c - dir)];  // previous entry of this row
      const int a = m[at(r - 1, c)];    // entry above
      if (p == a) {
        // the two values agree: another random-walk step
        m[at(r, c)] = p + walk_step(rng);
      } else {
        // they differ (by exactly 2: both are one step from m(r-1, c - dir)); the step away
        // from the entry above is prevented, so the row steps toward it
        assert(std::abs(p - a) == 2);
        m[at(r, c)] = (p + a) / 2;
      }
    }
  }
  return m;
}

Heightfield generate_heightfield(const Terrain3dParams& params, Rng& rng) {
  validate(params, "terrain parameters");
  Heightfield field = heightfield_grid(params);
  const int nx = field.nx, ny = field.ny;
  const int f = params.smoothing_nodes, h = f / 2;
  const int px = nx + 2 * h, py = ny + 2 * h;  // padded grid: every node gets a full window
  const auto at = [px](int p, int q) { return static_cast<std::size_t>(q) * px + p; };

  // 1. two layers: A (py x px, walks along x) and B (px x py, walks along y), transposed and
  //    added: s2 = A + B^T = 2 L (whole numbers; halving is deferred to the smoothing)
  const std::vector<int> a = constrained_walk_layer(py, px, rng);
  const std::vector<int> b = constrained_walk_layer(px, py, rng);
  std::vector<long long> s2(a.size());
  for (int q = 0; q < py; ++q)
    for (int p = 0; p < px; ++p)
      s2[at(p, q)] = static_cast<long long>(a[at(p, q)]) +
                     b[static_cast<std::size_t>(p) * py + q];

  // 2. flat part. k = the last column that must be 0: the end of the cell that holds flat_until,
  //    as Heightfield::height locates it (u = (x - x0) / spacing; a whole u needs no next column)
  const double u_flat = (params.flat_until_m - field.x0_m) / field.spacing_m;
  int k = static_cast<int>(std::min(std::floor(u_flat), static_cast<double>(nx - 1)));
  if (u_flat != std::floor(u_flat) && k < nx - 1) ++k;
  //    windows of output columns <= k see padded columns <= p0 only; those are made 0 by clamping
  //    L - c into the cone |U| <= (p - p0), which opens by one unit per column (so no edge rises
  //    more than 1) and never touches the line y = 0, where |L - c| <= p - p0 already holds
  const int p0 = k + 2 * h;
  const int q_centre = (ny / 2) + h;
  const long long c2 = s2[at(p0, q_centre)];
  for (int q = 0; q < py; ++q)
    for (int p = 0; p < px; ++p) {
      const long long e2 = 2LL * std::max(0, p - p0);
      s2[at(p, q)] = std::clamp(s2[at(p, q)] - c2, -e2, e2);
    }

  // 3. f x f centred box mean (separable sums of whole numbers: exact), scaled by r and scale
  std::vector<long long> rows_summed(static_cast<std::size_t>(nx) * py);
  for (int q = 0; q < py; ++q)
    for (int i = 0; i < nx; ++i) {
      long long sum = 0;
      for (int d = 0; d < f; ++d) sum += s2[at(i + d, q)];
      rows_summed[static_cast<std::size_t>(q) * nx + i] = sum;
    }
  const double units_per_sum = 1.0 / (2.0 * f * f);  // the halving of L and the window mean
  const double metres_per_unit = params.r_m * params.scale;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      long long sum = 0;
      for (int d = 0; d < f; ++d) sum += rows_summed[static_cast<std::size_t>(j + d) * nx + i];
      // + 0.0 turns -0 (r or scale 0) into 0
      field.z_m[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j] =
          (static_cast<double>(sum) * units_per_sum) * metres_per_unit + 0.0;
    }
  return field;
}

Heightfield heightfield_for_seed(const Terrain3dParams& params, std::uint64_t seed) {
  Rng rng(StreamPurpose::terrain, {seed});
  return generate_heightfield(params, rng);
}

double slope_bound_x_deg(const Terrain3dParams& params) {
  return to_deg(std::atan(params.r_m * params.scale / params.spacing_m));
}

double slope_bound_deg(const Terrain3dParams& params) {
  return to_deg(std::atan(std::numbers::sqrt2 * params.r_m * params.scale / params.spacing_m));
}

Heightfield3dStats heightfield_statistics(const Heightfield& field, double flat_until_m,
                                          double step_length_m, double leg_length_m) {
  if (!(step_length_m > 0.0)) throw std::invalid_argument("step length must be > 0");
  if (!(leg_length_m > 0.0)) throw std::invalid_argument("leg length must be > 0");
  Heightfield3dStats s{0.0, 0.0, 0.0, 0.0, step_length_m, 0};
  const int nx = field.nx, ny = field.ny;
  const double dx = field.spacing_m;
  if (nx < 1 || ny < 1) return s;

  // steepest grid edge along x, and steepest triangle: the four corner triangles of a cell are
  // the triangles of both diagonals (the planes through a corner and its two edge neighbours)
  double max_rise_x = 0.0, max_grad2 = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const double rise = std::abs(field.at(i + 1, j) - field.at(i, j));
      max_rise_x = std::max(max_rise_x, rise);
      max_grad2 = std::max(max_grad2, rise * rise);  // a single row: its edges are the slopes
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const double z00 = field.at(i, j), z10 = field.at(i + 1, j);
      const double z01 = field.at(i, j + 1), z11 = field.at(i + 1, j + 1);
      const std::array<double, 2> ex{z10 - z00, z11 - z01}, ey{z01 - z00, z11 - z10};
      for (double gx : ex)
        for (double gy : ey) max_grad2 = std::max(max_grad2, gx * gx + gy * gy);
    }
  s.max_slope_x_deg = to_deg(std::atan(max_rise_x / dx));
  s.max_slope_deg = to_deg(std::atan(std::sqrt(max_grad2) / dx));

  // differences z(x + L, y) - z(x, y) at the nodes beyond flat_until, every row; heights along the
  // row linearly between columns (exactly the nodes when L is a whole number of spacings)
  const double shift = step_length_m / dx;
  const double whole = std::round(shift);
  const bool on_nodes = std::abs(shift - whole) < 1e-9;
  const double x_last = field.x_max_m();
  std::vector<double> diffs;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = field.x0_m + dx * i;
      if (x < flat_until_m) continue;
      if (x + step_length_m > x_last + 1e-9 * dx) break;
      double ahead = 0.0;
      if (on_nodes) {
        ahead = field.at(std::min(i + static_cast<int>(whole), nx - 1), j);
      } else {
        const double u = i + shift;
        const int i0 = std::min(static_cast<int>(u), nx - 1);
        const int i1 = std::min(i0 + 1, nx - 1);
        const double w = u - i0;
        ahead = field.at(i0, j) + w * (field.at(i1, j) - field.at(i0, j));
      }
      diffs.push_back(ahead - field.at(i, j));
    }
  s.samples = diffs.size();
  s.step_to_step_sd_m = sample_sd(diffs);
  s.step_to_step_sd_pct_leg = 100.0 * s.step_to_step_sd_m / leg_length_m;
  return s;
}

void write_heightfield_csv(const Heightfield& field, const std::string& path,
                           const std::string& flag) {
  check_output_file(path, flag);
  AtomicFile file(path);
  auto& out = file.stream();
  out << "x,y,z\n";
  CsvRow row;
  for (int j = 0; j < field.ny; ++j)
    for (int i = 0; i < field.nx; ++i)
      out << row.add(field.x0_m + field.spacing_m * i)
                 .add(field.y0_m + field.spacing_m * j)
                 .add(field.at(i, j))
                 .take();
  file.commit();
}

namespace {

/// Colour of t in [-1, 1]: deep blue, light blue, green (t = 0), yellow, white; 0..1 per channel.
std::array<double, 3> height_colour(double t) {
  static constexpr std::array<double, 5> stops{-1.0, -0.4, 0.0, 0.5, 1.0};
  static constexpr std::array<std::array<double, 3>, 5> colours{{{0.08, 0.16, 0.55},
                                                                 {0.16, 0.55, 0.80},
                                                                 {0.35, 0.67, 0.35},
                                                                 {0.86, 0.78, 0.35},
                                                                 {1.00, 1.00, 1.00}}};
  t = std::clamp(t, -1.0, 1.0);
  std::size_t s = 0;
  while (s + 2 < stops.size() && t > stops[s + 1]) ++s;
  const double w = (t - stops[s]) / (stops[s + 1] - stops[s]);
  std::array<double, 3> c{};
  for (std::size_t ch = 0; ch < 3; ++ch)
    c[ch] = colours[s][ch] + w * (colours[s + 1][ch] - colours[s][ch]);
  return c;
}

}  // namespace

void write_heightfield_ppm(const Heightfield& field, const std::string& path,
                           const std::string& flag) {
  check_output_file(path, flag);
  const int nx = std::max(field.nx, 1), ny = std::max(field.ny, 1);
  // integer upscaling: short side >= 200 px where the long side stays <= 8000 px
  const int want = (200 + std::min(nx, ny) - 1) / std::min(nx, ny);
  const int cap = std::max(1, 8000 / std::max(nx, ny));
  const int px = std::max(1, std::min(want, cap));
  const auto z = [&field](int i, int j) {
    if (field.nx <= 0 || field.ny <= 0) return 0.0;
    return field.at(std::clamp(i, 0, field.nx - 1), std::clamp(j, 0, field.ny - 1));
  };

  // colour range symmetric about 0; gradients by central differences, normalised so that the
  // steepest node shades like a 45 deg slope (the relief is visible at any roughness)
  double z_abs = 0.0, g_max = 0.0;
  std::vector<double> gx(static_cast<std::size_t>(nx) * ny), gy(gx.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      z_abs = std::max(z_abs, std::abs(z(i, j)));
      const std::size_t n = static_cast<std::size_t>(j) * nx + i;
      gx[n] = (z(i + 1, j) - z(i - 1, j)) / 2.0;
      gy[n] = (z(i, j + 1) - z(i, j - 1)) / 2.0;
      g_max = std::max(g_max, std::hypot(gx[n], gy[n]));
    }
  if (!(z_abs > 0.0)) z_abs = 1.0;
  const double g_norm = g_max > 0.0 ? 1.0 / g_max : 0.0;
  // light from the upper left of the image (-x, +y), 45 deg above the horizon
  const double l_norm = 1.0 / std::sqrt(1.0 + 1.0 + 2.0);
  const std::array<double, 3> light{-l_norm, l_norm, std::numbers::sqrt2 * l_norm};

  const int width = nx * px, height = ny * px;
  std::string pixels(static_cast<std::size_t>(width) * height * 3, '\0');
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t n = static_cast<std::size_t>(j) * nx + i;
      const double sx = -gx[n] * g_norm, sy = -gy[n] * g_norm;  // normal (sx, sy, 1), unnormalised
      const double lambert =
          std::max(0.0, (sx * light[0] + sy * light[1] + light[2]) / std::sqrt(sx * sx + sy * sy + 1.0));
      const double shade = 0.45 + 0.55 * lambert;
      const auto c = height_colour(z(i, j) / z_abs);
      std::array<char, 3> rgb{};
      for (std::size_t ch = 0; ch < 3; ++ch)
        rgb[ch] = static_cast<char>(
            static_cast<unsigned char>(std::lround(std::clamp(c[ch] * shade, 0.0, 1.0) * 255.0)));
      // image row 0 is the top: the largest y (the walker's left), x grows to the right
      for (int v = 0; v < px; ++v) {
        const std::size_t row = static_cast<std::size_t>((ny - 1 - j) * px + v);
        for (int u = 0; u < px; ++u) {
          const std::size_t o = (row * width + static_cast<std::size_t>(i * px + u)) * 3;
          pixels[o] = rgb[0];
          pixels[o + 1] = rgb[1];
          pixels[o + 2] = rgb[2];
        }
      }
    }

  AtomicFile file(path);
  file.stream() << "P6\n" << width << ' ' << height << "\n255\n";
  file.stream().write(pixels.data(), static_cast<std::streamsize>(pixels.size()));
  file.commit();
}

}  // namespace lrwalk::terrain
