// Tests of the 2D terrain generator (Section 2.2), its statistics, presets and the `terrain`
// command.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "lrwalk/core/error.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk_binary.hpp"
#include "temp_dir.hpp"

namespace lrwalk::terrain {
namespace {

namespace fs = std::filesystem;

// every TempDir of this file is named lrwalk_terrain_test_<tag>_<pid>
struct TempDir : test_util::TempDir {
  explicit TempDir(const std::string& tag) : test_util::TempDir("lrwalk_terrain_test", tag) {}
};
using test_util::write_text;
using test_util::run_lrwalk;

// ---- generation ---------------------------------------------------------------------------------

TEST(TerrainGenerate, SameSeedSameHeightsDifferentSeedDifferent) {
  const Terrain2dParams p;
  const auto a = profile_for_seed(p, 42).heights_m();
  const auto b = profile_for_seed(p, 42).heights_m();
  const auto c = profile_for_seed(p, 43).heights_m();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "point " << i;  // bitwise
  EXPECT_NE(a, c);
  // the convenience function is exactly the terrain stream of the seed
  Rng rng(StreamPurpose::terrain, {42});
  EXPECT_EQ(generate_profile(p, rng).heights_m(), a);
}

TEST(TerrainGenerate, GoldenValuesOfSeedOne) {
  // the terrain of a seed is part of the reproducibility contract: the first rough heights of
  // seed 1 (paper2d settings) in units of step / 5, from x = 0.3 m on
  const Terrain2dParams p;
  const std::vector<double> h = profile_for_seed(p, 1).heights_m();
  const std::vector<int> golden{-1,  -3,  -4,  -4,  -5,  -6, -5, -6,
                                -9, -12, -13, -14, -13, -10, -5, -2};
  for (std::size_t k = 0; k < golden.size(); ++k)
    EXPECT_NEAR(h[23 + k], golden[k] * p.step_m / 5, 1e-15) << "point " << 23 + k;
  EXPECT_EQ(h[22], 0.0);  // x = 0.2 m, the end of the flat part
}

TEST(TerrainGenerate, GridAndLength) {
  Terrain2dParams p;
  const Profile prof = profile_for_seed(p, 1);
  EXPECT_EQ(prof.x0_m(), kProfileStartX_m);
  EXPECT_EQ(prof.dx_m(), 0.1);
  EXPECT_EQ(prof.heights_m().size(), 5021u);  // x = -2, -1.9, ..., 500
  EXPECT_NEAR(prof.x_end_m(), 500.0, 1e-9);
  p.length_m = 10.05;  // not on the grid: the last point is the one at or before it
  EXPECT_EQ(profile_for_seed(p, 1).heights_m().size(), 121u);
}

TEST(TerrainGenerate, LongerProfileExtendsShorterOne) {
  Terrain2dParams shorter;
  shorter.length_m = 40.0;
  Terrain2dParams longer = shorter;
  longer.length_m = 80.0;
  const auto a = profile_for_seed(shorter, 5).heights_m();
  const auto b = profile_for_seed(longer, 5).heights_m();
  ASSERT_LT(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "point " << i;
}

TEST(TerrainGenerate, FlatPrefixIsExactlyZero) {
  for (double flat_until : {0.2, 0.158, 0.25, 1.0, -2.0, 0.0}) {
    Terrain2dParams p;
    p.flat_until_m = flat_until;
    p.length_m = 30.0;
    bool rough_right_after = false;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const Profile prof = profile_for_seed(p, seed);
      const auto& h = prof.heights_m();
      // every grid point at or before flat_until, and every x up to and including it
      for (std::size_t i = 0; i < h.size(); ++i) {
        if (prof.x0_m() + prof.dx_m() * static_cast<double>(i) <= flat_until) {
          ASSERT_EQ(h[i], 0.0) << "flat_until " << flat_until << " seed " << seed << " i " << i;
        }
      }
      for (double x = -5.0; x < flat_until; x += 0.0137) ASSERT_EQ(prof.height(x), 0.0) << x;
      ASSERT_EQ(prof.height(flat_until), 0.0) << "flat_until " << flat_until;
      // the rough part starts within one spacing of the flat end
      if (prof.height(flat_until + p.spacing_m + 1e-9) != 0.0 ||
          prof.height(flat_until + 2 * p.spacing_m) != 0.0)
        rough_right_after = true;
    }
    EXPECT_TRUE(rough_right_after) << "flat_until " << flat_until;
  }
}

TEST(TerrainGenerate, SlopeBoundHoldsAndIsReached) {
  const Terrain2dParams p;
  EXPECT_NEAR(slope_bound_deg(p), 9.98, 0.005);  // atan(0.0176 / 0.1)
  int reached = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const ProfileStats s = profile_statistics(profile_for_seed(p, seed), -1e9);
    ASSERT_LE(s.max_slope_deg, slope_bound_deg(p) + 1e-9) << "seed " << seed;
    ASSERT_LE(s.max_slope_deg, 10.0) << "seed " << seed;  // the paper's +-10 deg
    if (s.max_slope_deg > slope_bound_deg(p) - 1e-9) ++reached;
  }
  EXPECT_GT(reached, 190);  // 5 equal steps in a row happen in almost every 500 m profile
}

TEST(TerrainGenerate, SlopeBoundForOtherWindowsAndSpacings) {
  for (int window : {1, 3, 7, 11})
    for (double spacing : {0.05, 0.1, 0.2}) {
      Terrain2dParams p;
      p.smoothing_points = window;
      p.spacing_m = spacing;
      p.length_m = 100.0;
      for (std::uint64_t seed = 0; seed < 20; ++seed)
        ASSERT_LE(profile_statistics(profile_for_seed(p, seed), -1e9).max_slope_deg,
                  slope_bound_deg(p) + 1e-9)
            << "window " << window << " spacing " << spacing << " seed " << seed;
    }
}

TEST(TerrainGenerate, HeightsAreMultiplesOfStepOverWindow) {
  // y_i = step * (sum of window integers) / window: the moving average of an integer walk
  const Terrain2dParams p;
  const auto h = profile_for_seed(p, 9).heights_m();
  for (double y : h) {
    const double units = y * p.smoothing_points / p.step_m;
    ASSERT_NEAR(units, std::round(units), 1e-9);
  }
  // and consecutive sums differ by at most the window (the slope bound's reason)
  for (std::size_t i = 0; i + 1 < h.size(); ++i)
    ASSERT_LE(std::abs(h[i + 1] - h[i]), p.step_m * (1 + 1e-12));
}

TEST(TerrainGenerate, ScaleMultipliesHeightsAndZeroIsFlat) {
  Terrain2dParams p;
  p.length_m = 50.0;
  Terrain2dParams doubled = p;
  doubled.roughness_scale = 2.0;
  Terrain2dParams flat = p;
  flat.roughness_scale = 0.0;
  const auto a = profile_for_seed(p, 3).heights_m();
  const auto b = profile_for_seed(doubled, 3).heights_m();
  const auto z = profile_for_seed(flat, 3).heights_m();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(b[i], 2.0 * a[i]);
    ASSERT_EQ(z[i], 0.0);
    ASSERT_FALSE(std::signbit(z[i]));  // +0, so the CSV says 0, not -0
  }
}

TEST(TerrainGenerate, InvalidParamsAreInputErrors) {
  Terrain2dParams p;
  p.smoothing_points = 4;
  EXPECT_THROW(validate(p), InputError);
  EXPECT_THROW(profile_for_seed(p, 1), InputError);
  p = Terrain2dParams{};
  p.length_m = -1.0;
  try {
    validate(p, "--length");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "length");
    EXPECT_NE(std::string(e.what()).find("--length"), std::string::npos) << e.what();
  }
  p = Terrain2dParams{};
  p.spacing_m = 0.0;
  EXPECT_THROW(validate(p), InputError);
  EXPECT_NO_THROW(validate(Terrain2dParams{}));
}

// ---- moving average and interpolation -----------------------------------------------------------

TEST(TerrainMovingAverage, HandCheckedCase) {
  const std::vector<double> v{0, 1, 2, 1, 0, -1, -2};
  // window 3: (0+1+2)/3, (1+2+1)/3, (2+1+0)/3, (1+0-1)/3, (0-1-2)/3
  const auto m3 = centred_moving_average(v, 3);
  ASSERT_EQ(m3.size(), 5u);
  EXPECT_DOUBLE_EQ(m3[0], 1.0);
  EXPECT_DOUBLE_EQ(m3[1], 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(m3[2], 1.0);
  EXPECT_DOUBLE_EQ(m3[3], 0.0);
  EXPECT_DOUBLE_EQ(m3[4], -1.0);
  // window 5: (0+1+2+1+0)/5, (1+2+1+0-1)/5, (2+1+0-1-2)/5
  const auto m5 = centred_moving_average(v, 5);
  ASSERT_EQ(m5.size(), 3u);
  EXPECT_DOUBLE_EQ(m5[0], 0.8);
  EXPECT_DOUBLE_EQ(m5[1], 0.6);
  EXPECT_DOUBLE_EQ(m5[2], 0.0);
  EXPECT_EQ(centred_moving_average(v, 1), v);
  EXPECT_TRUE(centred_moving_average(v, 9).empty());
  EXPECT_THROW(centred_moving_average(v, 2), std::invalid_argument);
}

TEST(TerrainProfile, InterpolatesBetweenPointsAndIsFlatBeyondEnds) {
  const Profile p(-2.0, 0.5, {0.0, 0.0, 0.1, -0.1});  // x = -2, -1.5, -1, -0.5
  EXPECT_DOUBLE_EQ(p.height(-1.25), 0.05);
  EXPECT_DOUBLE_EQ(p.at(-1.25).slope, 0.2);
  EXPECT_DOUBLE_EQ(p.height(-0.75), 0.0);
  EXPECT_DOUBLE_EQ(p.at(-0.75).slope, -0.4);
  EXPECT_DOUBLE_EQ(p.height(-1.0), 0.1);
  // left of the first point and right of the last the ground continues flat
  EXPECT_EQ(p.height(-10.0), 0.0);
  EXPECT_EQ(p.at(-10.0).slope, 0.0);
  EXPECT_DOUBLE_EQ(p.height(3.0), -0.1);
  EXPECT_EQ(p.at(3.0).slope, 0.0);
  // a generated profile ends the same way
  Terrain2dParams tp;
  tp.length_m = 20.0;
  const Profile g = profile_for_seed(tp, 2);
  EXPECT_EQ(g.height(1e4), g.heights_m().back());
  EXPECT_EQ(g.height(-1e4), 0.0);
}

// ---- statistics ---------------------------------------------------------------------------------

TEST(TerrainStats, HandBuiltProfile) {
  // a constant 10% ramp: h(x + 1) - h(x) = 0.1 everywhere, sd 0, slope atan(0.1)
  std::vector<double> ramp;
  for (int i = 0; i <= 40; ++i) ramp.push_back(0.01 * i);
  const ProfileStats s = profile_statistics(Profile(0.0, 0.1, ramp), 0.0, 1.0, 1.0);
  EXPECT_NEAR(s.max_slope_deg, std::atan(0.1) * 180 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(s.step_to_step_sd_m, 0.0, 1e-12);
  EXPECT_EQ(s.points, 31u);  // x = 0 .. 3 with x + 1 <= 4
  EXPECT_EQ(s.step_length_m, 1.0);
  // alternating 0, a, 0, a with step length one spacing: differences +-a, sd = a * sqrt(n/(n-1))
  const double a = 0.02;
  const ProfileStats z = profile_statistics(Profile(0.0, 0.1, {0, a, 0, a, 0}), 0.0, 0.1, 0.5);
  EXPECT_EQ(z.points, 4u);
  EXPECT_NEAR(z.step_to_step_sd_m, a * std::sqrt(4.0 / 3.0), 1e-12);
  EXPECT_NEAR(z.step_to_step_sd_pct_leg, 100 * a * std::sqrt(4.0 / 3.0) / 0.5, 1e-9);
  // only the part beyond from_x counts
  const ProfileStats late = profile_statistics(Profile(0.0, 0.1, {0, 0.1, 0.1, 0.1}), 0.15, 0.1);
  EXPECT_NEAR(late.max_slope_deg, 0.0, 1e-12);
}

TEST(TerrainStats, StepToStepSdNearPaper) {
  // Paper: "effective step-to-step standard deviation ... typically ~5.4% leg length". For a
  // walk with steps s smoothed over 5 points, h(x + 10 dx) - h(x) is a weighted sum of 14 steps
  // with weights 1,2,3,4,5,5,5,5,5,5,4,3,2,1 / 5, so sd = s sqrt(8.4) = 0.0510 m = 5.50% of
  // 0.928 m; over 0.8 m, s sqrt(6.4) = 4.80%. Single 500 m profiles scatter by ~0.14 points
  // (measured, 20 seeds), the mean of 10 by ~0.05: the band of +-0.25 is 5 of those.
  const Terrain2dParams p;
  double sum_10 = 0.0, sum_8 = 0.0;
  const int n = 10;
  for (int seed = 100; seed < 100 + n; ++seed) {
    const Profile prof = profile_for_seed(p, static_cast<std::uint64_t>(seed));
    const ProfileStats s10 = profile_statistics(prof, p.flat_until_m, 1.0);
    const ProfileStats s8 = profile_statistics(prof, p.flat_until_m, 0.8);
    EXPECT_GT(s10.points, 4900u);
    EXPECT_GT(s10.step_to_step_sd_pct_leg, 4.5) << seed;  // every profile is in the paper's range
    EXPECT_LT(s10.step_to_step_sd_pct_leg, 6.5) << seed;
    sum_10 += s10.step_to_step_sd_pct_leg;
    sum_8 += s8.step_to_step_sd_pct_leg;
  }
  EXPECT_NEAR(sum_10 / n, 5.50, 0.25);
  EXPECT_NEAR(sum_8 / n, 4.80, 0.25);
  EXPECT_NEAR(sum_10 / n, 5.4, 0.4);  // the paper's figure
}

// ---- presets ------------------------------------------------------------------------------------

TEST(TerrainPresets, Paper2dIsThePaperSettings) {
  const Terrain2dParams p = load_terrain_preset("paper2d");
  const Terrain2dParams d;
  EXPECT_EQ(p.spacing_m, 0.1);
  EXPECT_EQ(p.step_m, 0.0176);
  EXPECT_EQ(p.smoothing_points, 5);
  EXPECT_EQ(p.flat_until_m, d.flat_until_m);
  EXPECT_EQ(p.length_m, d.length_m);
  EXPECT_EQ(p.roughness_scale, 1.0);
  EXPECT_EQ(load_terrain_preset("flat").roughness_scale, 0.0);
  const auto names = list_terrain_presets();
  EXPECT_NE(std::find(names.begin(), names.end(), "paper2d"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "flat"), names.end());
}

TEST(TerrainPresets, UnknownPresetListsTheAvailableOnes) {
  try {
    load_terrain_preset("no_such_terrain");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no_such_terrain"), std::string::npos) << msg;
    EXPECT_NE(msg.find("paper2d"), std::string::npos) << msg;
    EXPECT_NE(msg.find("flat"), std::string::npos) << msg;
  }
  EXPECT_THROW(load_terrain_preset("/nonexistent/dir/x.yaml"), InputError);
}

TEST(TerrainPresets, FileByPathAndLocatedErrors) {
  TempDir dir("presets");
  const fs::path good = dir.path() / "mine.yaml";
  write_text(good, "# comment\nstep: 0.01\nlength: 12\n");
  const Terrain2dParams p = load_terrain_preset(good.string());
  EXPECT_EQ(p.step_m, 0.01);
  EXPECT_EQ(p.length_m, 12.0);
  EXPECT_EQ(p.spacing_m, 0.1);  // absent keys keep their defaults

  const fs::path unknown_key = dir.path() / "typo.yaml";
  write_text(unknown_key, "step: 0.01\nsmoothnig: 5\n");
  try {
    load_terrain_preset(unknown_key.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("smoothnig"), std::string::npos) << e.what();
  }
  const fs::path even = dir.path() / "even.yaml";
  write_text(even, "spacing: 0.1\nsmoothing: 4\n");
  try {
    load_terrain_preset(even.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "smoothing");
  }
  const fs::path negative = dir.path() / "neg.yaml";
  write_text(negative, "length: -3\n");
  EXPECT_THROW(load_terrain_preset(negative.string()), InputError);
}

// ---- the `terrain` command ----------------------------------------------------------------------

TEST(TerrainCommand, WritesCsvThatRoundTrips) {
  TempDir dir("cmd_ok");
  const fs::path out = dir.path() / "terrain.csv";
  const auto r = run_lrwalk("terrain paper2d --seed 7 --length 30 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "x,y");
  Terrain2dParams p = load_terrain_preset("paper2d");
  p.length_m = 30.0;
  const Profile expected = profile_for_seed(p, 7);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    ASSERT_NE(comma, std::string::npos) << line;
    const double x = std::strtod(line.substr(0, comma).c_str(), nullptr);
    const double y = std::strtod(line.substr(comma + 1).c_str(), nullptr);
    ASSERT_LT(rows, expected.heights_m().size());
    EXPECT_EQ(x, expected.x0_m() + expected.dx_m() * static_cast<double>(rows));
    EXPECT_EQ(y, expected.heights_m()[rows]) << "row " << rows;  // exact round trip
    ++rows;
  }
  EXPECT_EQ(rows, expected.heights_m().size());
  // the statistics were printed; no temporary file is left
  EXPECT_NE(r.output.find("max |slope|"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("leg length"), std::string::npos) << r.output;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(TerrainCommand, BadInputExitsTwoWithoutOutput) {
  TempDir dir("cmd_bad");
  const fs::path out = dir.path() / "terrain.csv";
  const auto exit_code = [](const std::string& args) { return run_lrwalk("terrain " + args).exit_code; };
  EXPECT_EQ(exit_code("no_such_terrain --seed 1 --out " + out.string()), 2);
  EXPECT_EQ(exit_code("paper2d --seed 1 --length=-4 --out " + out.string()), 2);
  EXPECT_EQ(exit_code("paper2d --seed 1 --step-length 0 --out " + out.string()), 2);
  EXPECT_EQ(exit_code("paper2d --out " + out.string()), 2);  // --seed is required
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir.path()));  // no temporary file either
}

TEST(TerrainCommand, PresetDirectoryFromEnvironment) {
  TempDir dir("cmd_env");
  write_text(dir.path() / "gentle.yaml", "step: 0.005\nlength: 10\n");
  const fs::path out = dir.path() / "gentle.csv";
  const auto r = run_lrwalk("terrain gentle --seed 1 --out " + out.string(),
                            "LRWALK_TERRAIN_DIR=" + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1u + 121u);  // header + x = -2 .. 10 every 0.1 m
}

}  // namespace
}  // namespace lrwalk::terrain
