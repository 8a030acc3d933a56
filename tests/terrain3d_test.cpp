// Tests of the 3D terrain generator (Appendix A): the constrained-walk layer, the heightfield, its
// statistics, the 3D presets and the `terrain` command on a heightfield preset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "lrwalk/core/error.hpp"
#include "lrwalk/terrain/generate3d.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk_binary.hpp"
#include "temp_dir.hpp"

namespace lrwalk::terrain {
namespace {

namespace fs = std::filesystem;

// every TempDir of this file is named lrwalk_terrain3d_test_<tag>_<pid>
struct TempDir : test_util::TempDir {
  explicit TempDir(const std::string& tag) : test_util::TempDir("lrwalk_terrain3d_test", tag) {}
};
using test_util::write_text;


std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
using test_util::run_lrwalk;

/// A short rough terrain (fast): 20 m, the paper's grid and window, the roughest r.
Terrain3dParams short_params(double r = 0.02) {
  Terrain3dParams p;
  p.r_m = r;
  p.length_m = 20.0;
  return p;
}

/// Mean and standard error of the mean.
struct MeanSe {
  double mean, se;
};
MeanSe mean_se(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return {m, sd / std::sqrt(static_cast<double>(v.size()))};
}

/// Least-squares slope of z against the coordinate u (one value per node).
double fitted_slope(const std::vector<double>& u, const std::vector<double>& z) {
  double mu = 0.0, mz = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) mu += u[k], mz += z[k];
  mu /= static_cast<double>(u.size());
  mz /= static_cast<double>(u.size());
  double suz = 0.0, suu = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    suz += (u[k] - mu) * (z[k] - mz);
    suu += (u[k] - mu) * (u[k] - mu);
  }
  return suz / suu;
}

// ---- the constrained-walk layer -----------------------------------------------------------------

TEST(Terrain3dLayer, EveryNeighbourDiffersByExactlyOne) {
  // the documented bound: the walk keeps vertically (and horizontally) adjacent entries exactly 1
  // apart, so the rule "p == a: random step, else step toward a" never meets |p - a| > 2
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(StreamPurpose::test, {seed});
    const int rows = 37, cols = 53;
    const std::vector<int> m = constrained_walk_layer(rows, cols, rng);
    ASSERT_EQ(m.size(), static_cast<std::size_t>(rows * cols));
    EXPECT_EQ(m[0], 0);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int v = m[static_cast<std::size_t>(r * cols + c)];
        if (c + 1 < cols) {
          ASSERT_EQ(std::abs(m[static_cast<std::size_t>(r * cols + c + 1)] - v), 1);
        }
        if (r + 1 < rows) {
          ASSERT_EQ(std::abs(m[static_cast<std::size_t>((r + 1) * cols + c)] - v), 1)
              << "seed " << seed << " (" << r << ", " << c << ")";
        }
      }
  }
  // degenerate shapes: a single row is a plain walk, a single column a walk down the rows
  Rng rng(StreamPurpose::test, {7});
  const auto row = constrained_walk_layer(1, 9, rng);
  for (std::size_t c = 1; c < row.size(); ++c) EXPECT_EQ(std::abs(row[c] - row[c - 1]), 1);
  const auto col = constrained_walk_layer(9, 1, rng);
  for (std::size_t r = 1; r < col.size(); ++r) EXPECT_EQ(std::abs(col[r] - col[r - 1]), 1);
  EXPECT_THROW(constrained_walk_layer(0, 3, rng), std::invalid_argument);
}

TEST(Terrain3dLayer, UnbiasedAndStillRandomAwayFromTheFirstRow) {
  // over many seeds: the mean of an entry far from the start (last row, both ends) is 0 within
  // noise, and later rows keep taking random steps (they are not copies of the row above)
  const int rows = 21, cols = 31, seeds = 400;
  std::vector<double> far_first, far_last, mean_all;
  double random_steps = 0.0;
  for (int s = 0; s < seeds; ++s) {
    Rng rng(StreamPurpose::test, {static_cast<std::uint64_t>(s), 11});
    const auto m = constrained_walk_layer(rows, cols, rng);
    far_first.push_back(m[static_cast<std::size_t>((rows - 1) * cols)]);
    far_last.push_back(m[static_cast<std::size_t>(rows * cols - 1)]);
    double sum = 0.0;
    for (int v : m) sum += v;
    mean_all.push_back(sum / static_cast<double>(m.size()));
    // vertical differences that change sign along the last row show independent steps
    for (int c = 1; c < cols; ++c) {
      const auto at = [&](int r, int cc) { return m[static_cast<std::size_t>(r * cols + cc)]; };
      const int e0 = at(rows - 1, c - 1) - at(rows - 2, c - 1), e1 = at(rows - 1, c) - at(rows - 2, c);
      if (e0 != e1) random_steps += 1.0;
    }
  }
  for (const auto* v : {&far_first, &far_last, &mean_all}) {
    const MeanSe ms = mean_se(*v);
    EXPECT_LT(std::abs(ms.mean), 4.0 * ms.se) << ms.mean << " +- " << ms.se;
    EXPECT_GT(ms.se, 0.0);
  }
  EXPECT_GT(random_steps / (seeds * (cols - 1)), 0.05);
}

TEST(Terrain3dLayer, AloneItIsAnisotropicWhichTheTransposedLayerCancels) {
  // one layer varies more along its walks (rows) than across them: over 3 nodes the sd differs
  // by > 15%; generate_heightfield averages it with a transposed layer (AlongXAndAlongYAlike)
  const int rows = 61, cols = 300, d = 3;
  double along = 0.0, across = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(StreamPurpose::test, {seed, 3});
    const auto m = constrained_walk_layer(rows, cols, rng);
    const auto at = [&](int r, int c) { return m[static_cast<std::size_t>(r * cols + c)]; };
    for (int r = 0; r + d < rows; ++r)
      for (int c = 150; c < 210; ++c) {
        along += std::pow(at(r, c + d) - at(r, c), 2);
        across += std::pow(at(r + d, c) - at(r, c), 2);
      }
  }
  EXPECT_GT(std::sqrt(along / across), 1.15);
}

// ---- the heightfield ----------------------------------------------------------------------------

TEST(Terrain3dGenerate, GridCoversTheWalkCentredOnTheWalkersLine) {
  const Terrain3dParams p;  // defaults: x -1 .. 60 m, y -2 .. 2 m, every 0.1 m
  const Heightfield g = heightfield_grid(p);
  EXPECT_EQ(g.nx, 611);
  EXPECT_EQ(g.ny, 41);
  EXPECT_DOUBLE_EQ(g.x0_m, -1.0);
  EXPECT_NEAR(g.x_max_m(), 60.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.y0_m, -2.0);
  EXPECT_NEAR(g.y_max_m(), 2.0, 1e-12);
  const Heightfield f = heightfield_for_seed(p, 1);
  EXPECT_EQ(f.nx, g.nx);
  EXPECT_EQ(f.ny, g.ny);
  EXPECT_EQ(f.z_m.size(), static_cast<std::size_t>(g.nx * g.ny));
}

TEST(Terrain3dGenerate, FirstTwoMetresExactlyFlatWithoutAStep) {
  for (double flat_until : {2.0, 2.05, 0.0}) {
    Terrain3dParams p = short_params();
    p.flat_until_m = flat_until;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Heightfield f = heightfield_for_seed(p, seed);
      double first_rough = 0.0;
      for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < f.nx; ++i) {
          const double x = f.x0_m + f.spacing_m * i;
          if (x <= flat_until) ASSERT_EQ(f.at(i, j), 0.0) << "x " << x << " seed " << seed;
          else if (x < flat_until + 0.5) first_rough = std::max(first_rough, std::abs(f.at(i, j)));
        }
      // every point the walker can stand on up to flat_until, between nodes too
      for (double x = -1.0; x <= flat_until; x += 0.013)
        for (double y = -2.0; y <= 2.0; y += 0.07) ASSERT_EQ(f.height(x, y), 0.0) << x << ", " << y;
      ASSERT_EQ(f.height(flat_until, 0.3), 0.0);
      EXPECT_GT(first_rough, 0.0) << "the rough part starts right after flat_until";
      // no step at the transition: no edge anywhere rises more than r * scale
      for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i + 1 < f.nx; ++i)
          ASSERT_LE(std::abs(f.at(i + 1, j) - f.at(i, j)), p.r_m * (1.0 + 1e-12));
    }
  }
}

TEST(Terrain3dGenerate, SameSeedSameBitsDifferentSeedDiffers) {
  const Terrain3dParams p = short_params();
  const Heightfield a = heightfield_for_seed(p, 42);
  const Heightfield b = heightfield_for_seed(p, 42);
  ASSERT_EQ(a.z_m.size(), b.z_m.size());
  EXPECT_EQ(std::memcmp(a.z_m.data(), b.z_m.data(), a.z_m.size() * sizeof(double)), 0);
  const Heightfield c = heightfield_for_seed(p, 43);
  EXPECT_NE(a.z_m, c.z_m);
  // an explicit stream is the seed's stream
  Rng rng(StreamPurpose::terrain, {42});
  EXPECT_EQ(generate_heightfield(p, rng).z_m, a.z_m);
}

TEST(Terrain3dGenerate, NoTrendOrBiasInXOrY) {
  // the layers' directions leave no bias: over many seeds, the mean height, and the fitted
  // slopes of z against x and against y, are 0 within four standard errors
  Terrain3dParams p = short_params();
  p.length_m = 12.0;
  std::vector<double> means, slopes_x, slopes_y;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Heightfield f = heightfield_for_seed(p, seed);
    std::vector<double> xs, ys, zs;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const double x = f.x0_m + f.spacing_m * i;
        if (x <= p.flat_until_m) continue;
        xs.push_back(x);
        ys.push_back(f.y0_m + f.spacing_m * j);
        zs.push_back(f.at(i, j));
      }
    double m = 0.0;
    for (double z : zs) m += z;
    means.push_back(m / static_cast<double>(zs.size()));
    slopes_x.push_back(fitted_slope(xs, zs));
    slopes_y.push_back(fitted_slope(ys, zs));
  }
  for (const auto* v : {&means, &slopes_x, &slopes_y}) {
    const MeanSe ms = mean_se(*v);
    EXPECT_LT(std::abs(ms.mean), 4.0 * ms.se) << ms.mean << " +- " << ms.se;
  }
}

TEST(Terrain3dGenerate, AlongXAndAlongYAlike) {
  // the transposed second layer makes the surface statistically the same along x and y: on a
  // square patch far from the flat part (where the flat part's cone clamp cannot reach) the sd of
  // one-node differences agrees within 5% between the directions
  Terrain3dParams p = short_params();
  p.length_m = 30.0;
  p.width_m = 6.0;
  double sx = 0.0, sy = 0.0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Heightfield f = heightfield_for_seed(p, seed);
    const int i0 = static_cast<int>(std::lround((20.0 - f.x0_m) / f.spacing_m));
    for (int j = 0; j + 1 < f.ny; ++j)
      for (int i = i0; i < i0 + f.ny - 1; ++i) {
        const double dx = f.at(i + 1, j) - f.at(i, j), dy = f.at(i, j + 1) - f.at(i, j);
        sx += dx * dx;
        sy += dy * dy;
      }
  }
  EXPECT_NEAR(std::sqrt(sx / sy), 1.0, 0.05);
}

TEST(Terrain3dGenerate, SmoothingWindowIsABoxMeanOfHalfUnits) {
  // f = 1: no smoothing, heights are half-units of r (the mean of two whole-number layers) and a
  // grid edge rises 0 or r/2 or r; a wider window gives multiples of r / (2 f^2) and a smoother
  // surface (smaller step-to-step sd)
  double previous_sd = 1e9;
  for (int f : {1, 5, 9}) {
    Terrain3dParams p = short_params(0.01);
    p.smoothing_nodes = f;
    const Heightfield h = heightfield_for_seed(p, 5);
    const double unit = p.r_m / (2.0 * f * f);
    for (double z : h.z_m) {
      const double k = z / unit;
      ASSERT_NEAR(k, std::round(k), 1e-6) << "f " << f;
    }
    if (f == 1)
      for (int j = 0; j < h.ny; ++j)
        for (int i = 0; i + 1 < h.nx; ++i) {
          const double d = std::abs(h.at(i + 1, j) - h.at(i, j)) / (p.r_m / 2.0);
          ASSERT_NEAR(d, std::round(d), 1e-9);
          ASSERT_LE(std::round(d), 2.0);
        }
    const double sd = heightfield_statistics(h, p.flat_until_m, 0.1).step_to_step_sd_m;
    EXPECT_LT(sd, previous_sd) << "f " << f;
    previous_sd = sd;
  }
  Terrain3dParams even = short_params();
  even.smoothing_nodes = 4;
  EXPECT_THROW(heightfield_for_seed(even, 1), InputError);
}

// ---- statistics ---------------------------------------------------------------------------------

TEST(Terrain3dStats, SdIsLinearInR) {
  // only the scale differs between r = 0.002 and r = 0.02 (and between scale 1 and 10), so the
  // same seed gives 10x the heights and 10x the sd
  const Heightfield a = heightfield_for_seed(short_params(0.002), 9);
  const Heightfield b = heightfield_for_seed(short_params(0.02), 9);
  Terrain3dParams scaled = short_params(0.002);
  scaled.scale = 10.0;
  const Heightfield c = heightfield_for_seed(scaled, 9);
  for (std::size_t k = 0; k < a.z_m.size(); ++k) {
    ASSERT_NEAR(b.z_m[k], 10.0 * a.z_m[k], 1e-15 + 1e-13 * std::abs(b.z_m[k]));
    ASSERT_NEAR(c.z_m[k], 10.0 * a.z_m[k], 1e-15 + 1e-13 * std::abs(c.z_m[k]));
  }
  const auto sa = heightfield_statistics(a, 2.0, 0.3), sb = heightfield_statistics(b, 2.0, 0.3);
  EXPECT_GT(sa.step_to_step_sd_m, 0.0);
  EXPECT_NEAR(sb.step_to_step_sd_m / sa.step_to_step_sd_m, 10.0, 1e-11);
  EXPECT_NEAR(sb.step_to_step_sd_pct_leg / sa.step_to_step_sd_pct_leg, 10.0, 1e-11);
  EXPECT_NEAR(sa.step_to_step_sd_pct_leg, 100.0 * sa.step_to_step_sd_m / kFlameLegLength_m, 1e-12);
  // zero roughness is flat
  const Heightfield flat = heightfield_for_seed(short_params(0.0), 9);
  for (double z : flat.z_m) ASSERT_EQ(z, 0.0);
  EXPECT_FALSE(std::signbit(flat.z_m.back()));
}

TEST(Terrain3dStats, SlopesWithinTheBound) {
  const Terrain3dParams p = short_params(0.02);
  double max_x = 0.0, max_tri = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto s = heightfield_statistics(heightfield_for_seed(p, seed), p.flat_until_m);
    EXPECT_LE(s.max_slope_x_deg, slope_bound_x_deg(p) + 1e-9);
    EXPECT_LE(s.max_slope_deg, slope_bound_deg(p) + 1e-9);
    EXPECT_GE(s.max_slope_deg, s.max_slope_x_deg);
    max_x = std::max(max_x, s.max_slope_x_deg);
    max_tri = std::max(max_tri, s.max_slope_deg);
  }
  EXPECT_NEAR(slope_bound_x_deg(p), 11.3099, 1e-4);  // atan(0.02 / 0.1)
  EXPECT_NEAR(slope_bound_deg(p), 15.7932, 1e-4);    // atan(sqrt(2) 0.02 / 0.1)
  EXPECT_GT(max_x, 0.5 * slope_bound_x_deg(p));      // the bound is not vacuous
  EXPECT_GT(max_tri, 0.5 * slope_bound_deg(p));
}

TEST(Terrain3dStats, StepToStepOnAKnownSurface) {
  // a zig-zag along x (0, 1 mm, 0, 1 mm, ...), the same in every row: one-node differences are
  // +-1 mm (25 of each per row), two-node differences 0, half-node ones +-0.5 mm
  Heightfield f;
  f.nx = 51;
  f.ny = 3;
  f.x0_m = 0.0;
  f.y0_m = -0.1;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) f.z_m.push_back(i % 2 == 0 ? 0.0 : 0.001);
  const auto s = heightfield_statistics(f, 0.0, 0.1);
  EXPECT_EQ(s.samples, static_cast<std::size_t>(3 * 50));
  EXPECT_NEAR(s.step_to_step_sd_m, 0.001 * std::sqrt(150.0 / 149.0), 1e-12);
  EXPECT_NEAR(s.step_to_step_sd_pct_leg, 100.0 * s.step_to_step_sd_m / kFlameLegLength_m, 1e-12);
  EXPECT_NEAR(heightfield_statistics(f, 0.0, 0.2).step_to_step_sd_m, 0.0, 1e-15);
  EXPECT_NEAR(heightfield_statistics(f, 0.0, 0.05).step_to_step_sd_m,
              0.0005 * std::sqrt(150.0 / 149.0), 1e-9);
  EXPECT_NEAR(s.max_slope_x_deg, std::atan(0.01) * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(s.max_slope_deg, s.max_slope_x_deg, 1e-12);  // nothing changes along y
  // only x >= flat_until counts
  EXPECT_EQ(heightfield_statistics(f, 2.55, 0.1).samples, static_cast<std::size_t>(3 * 24));
  EXPECT_THROW(heightfield_statistics(f, 0.0, 0.0), std::invalid_argument);
}

// ---- presets ------------------------------------------------------------------------------------

TEST(Terrain3dPresets, ShippedPresetsAreThePapersRoughnesses) {
  EXPECT_TRUE(is_heightfield_preset("slightly_rough"));
  EXPECT_TRUE(is_heightfield_preset("tournament_3d"));
  EXPECT_TRUE(is_heightfield_preset("rough_max"));
  EXPECT_FALSE(is_heightfield_preset("paper2d"));
  EXPECT_FALSE(is_heightfield_preset("flat"));
  const Terrain3dParams d;
  for (const auto& [name, r] : {std::pair{"slightly_rough", 0.002}, std::pair{"tournament_3d", 0.01},
                                std::pair{"rough_max", 0.02}}) {
    const Terrain3dParams p = load_heightfield_preset(name);
    EXPECT_EQ(p.r_m, r) << name;
    EXPECT_EQ(p.spacing_m, 0.1) << name;
    EXPECT_EQ(p.smoothing_nodes, 5) << name;
    EXPECT_EQ(p.flat_until_m, 2.0) << name;
    EXPECT_EQ(p.scale, 1.0) << name;
    EXPECT_EQ(p.length_m, d.length_m) << name;
  }
  EXPECT_THROW(is_heightfield_preset("no_such_terrain"), InputError);
}

TEST(Terrain3dPresets, KindMismatchesAreErrors) {
  // a 3D preset where a 2D one is needed, and the other way round, say what they are
  try {
    load_terrain_preset("slightly_rough");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "kind");
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("3D heightfield preset"), std::string::npos) << e.what();
  }
  try {
    load_heightfield_preset("paper2d");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "kind");
    EXPECT_NE(std::string(e.what()).find("2D profile preset"), std::string::npos) << e.what();
  }
}

TEST(Terrain3dPresets, BadFilesNameFileLineAndKey) {
  TempDir dir("presets");
  const auto expect_error = [](const fs::path& file, const std::string& key, int line) {
    try {
      load_heightfield_preset(file.string());
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  };
  write_text(dir.path() / "unknown.yaml", "kind: heightfield\nr: 0.01\nroughness: 2\n");
  expect_error(dir.path() / "unknown.yaml", "roughness", 3);
  write_text(dir.path() / "even.yaml", "kind: heightfield\nsmoothing: 4\n");
  expect_error(dir.path() / "even.yaml", "smoothing", 2);
  write_text(dir.path() / "short.yaml", "kind: heightfield\nx_start: 0\nlength: -3\n");
  expect_error(dir.path() / "short.yaml", "length", 3);
  write_text(dir.path() / "flat.yaml", "kind: heightfield\nflat_until: -5\n");
  expect_error(dir.path() / "flat.yaml", "flat_until", 2);
  write_text(dir.path() / "range.yaml", "kind: heightfield\nr: -0.1\n");
  expect_error(dir.path() / "range.yaml", "r", 2);
  write_text(dir.path() / "kindless.yaml", "r: 0.01\n");
  expect_error(dir.path() / "kindless.yaml", "kind", 0);
  write_text(dir.path() / "other.yaml", "kind: profile\nr: 0.01\n");
  expect_error(dir.path() / "other.yaml", "kind", 1);
  EXPECT_FALSE(is_heightfield_preset((dir.path() / "other.yaml").string()));
  // a good custom file
  write_text(dir.path() / "good.yaml", "kind: heightfield\nr: 0.005\nwidth: 2\nlength: 10\n");
  const Terrain3dParams p = load_heightfield_preset((dir.path() / "good.yaml").string());
  EXPECT_EQ(p.r_m, 0.005);
  EXPECT_EQ(heightfield_grid(p).ny, 21);
}

// ---- the `terrain` command ----------------------------------------------------------------------

TEST(Terrain3dCommand, WritesCsvAndPpm) {
  TempDir dir("cmd_ok");
  const fs::path csv = dir.path() / "grid.csv", ppm = dir.path() / "grid.ppm";
  const auto r = run_lrwalk("terrain rough_max --seed 3 --length 8 --out " + csv.string() +
                            " --image " + ppm.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Terrain3dParams p = load_heightfield_preset("rough_max");
  p.length_m = 8.0;
  const Heightfield expected = heightfield_for_seed(p, 3);

  // long CSV x,y,z, x fastest, exact round trip
  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "x,y,z");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const int i = static_cast<int>(rows % static_cast<std::size_t>(expected.nx));
    const int j = static_cast<int>(rows / static_cast<std::size_t>(expected.nx));
    ASSERT_LT(j, expected.ny);
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
    ASSERT_NE(c2, std::string::npos) << line;
    EXPECT_EQ(std::strtod(line.substr(0, c1).c_str(), nullptr), expected.x0_m + expected.spacing_m * i);
    EXPECT_EQ(std::strtod(line.substr(c1 + 1, c2 - c1 - 1).c_str(), nullptr),
              expected.y0_m + expected.spacing_m * j);
    EXPECT_EQ(std::strtod(line.substr(c2 + 1).c_str(), nullptr), expected.at(i, j)) << line;
    ++rows;
  }
  EXPECT_EQ(rows, expected.z_m.size());

  // binary PPM: header, then width * height RGB triples; x along the width
  const std::string img = read_all(ppm);
  int w = 0, h = 0, maxval = 0, header = 0;
  ASSERT_EQ(std::sscanf(img.c_str(), "P6\n%d %d\n%d\n%n", &w, &h, &maxval, &header), 3);
  EXPECT_EQ(maxval, 255);
  EXPECT_GT(w, h);
  EXPECT_EQ(w % expected.nx, 0);
  EXPECT_EQ(h % expected.ny, 0);
  EXPECT_GE(h, 200);
  EXPECT_EQ(img.size(), static_cast<std::size_t>(header) + static_cast<std::size_t>(w) * h * 3);
  // the flat part (left) is one colour, the rough part is not
  const auto pixel = [&](int u, int v) { return img.substr(header + 3 * (static_cast<std::size_t>(v) * w + u), 3); };
  EXPECT_EQ(pixel(0, 0), pixel(w / 10, h - 1));
  bool varied = false;
  for (int u = w / 2; u < w && !varied; u += 7) varied = pixel(u, h / 2) != pixel(w / 2, h / 2);
  EXPECT_TRUE(varied);

  for (const char* want : {"heightfield", "max slope", "step-to-step sd", "Flame leg length", "flat part"})
    EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(Terrain3dCommand, BadInputExitsTwoWithoutOutput) {
  TempDir dir("cmd_bad");
  const fs::path out = dir.path() / "grid.csv", ppm = dir.path() / "grid.ppm";
  const auto exit_code = [](const std::string& args) { return run_lrwalk("terrain " + args).exit_code; };
  // --image needs a heightfield preset; lengths and step lengths are checked; missing directory
  EXPECT_EQ(exit_code("paper2d --seed 1 --image " + ppm.string()), 2);
  EXPECT_EQ(exit_code("slightly_rough --seed 1 --length=-4 --out " + out.string()), 2);
  EXPECT_EQ(exit_code("slightly_rough --seed 1 --step-length 0 --out " + out.string()), 2);
  EXPECT_EQ(exit_code("slightly_rough --seed 1 --length 5 --image " +
                      (dir.path() / "no_dir" / "x.ppm").string()),
            2);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  // 2D behaviour is unchanged: the default step length is still 1 m there
  const auto r = run_lrwalk("terrain paper2d --seed 1 --length 20");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("h(x + 1 m)"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lrwalk::terrain
