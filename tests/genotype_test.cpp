// Genotypes: masks, the gene layout, normalisation invariance, files and their errors.
#include "lrwalk/control/genotype.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::control {
namespace {

const ChannelLayout& L() { return trial::sensor_layout(); }

Genotype random_genotype(const ConnectionMask& mask, OutputMode out, std::uint64_t seed) {
  Genotype g = Genotype::zeros(L(), mask, out, true);
  Rng rng(StreamPurpose::test, {seed});
  for (const Gene& e : gene_layout(g)) set_gene_value(g, e, rng.uniform(0.1, 2.0));
  g.apply_mask();
  return g;
}

TEST(Mask, LpdHasLocalAngleRateAndBiasOnly) {
  const auto m = ConnectionMask::lpd(L());
  EXPECT_EQ(m.count(), 18);  // 6 networks x 3, the paper's 43 = 18 + 18 + 6 + 1 parameters
  EXPECT_EQ(m.count_nonlocal(L()), 0);
  EXPECT_TRUE(m(trial::kUpperBody, trial::kPhiB));
  EXPECT_TRUE(m(trial::kInterLeg, trial::kDPhiIl));
  EXPECT_TRUE(m(trial::kSwingAnkle, trial::kBias));
  EXPECT_FALSE(m(trial::kUpperBody, trial::kPhiIl));
}

TEST(Mask, FilHasEverything) {
  const auto m = ConnectionMask::fil(L());
  EXPECT_EQ(m.count(), 96);
  EXPECT_EQ(m.count_nonlocal(L()), 78);  // the paper's 78 non-local connections
}

TEST(GeneLayout, CountsMatchThePaper) {
  // Section 2.7.1: 43 parameters for LPD, 199 for FIL
  EXPECT_EQ(gene_layout(Genotype::zeros(L(), ConnectionMask::lpd(L()), OutputMode::torque, true)).size(),
            43u);
  EXPECT_EQ(gene_layout(Genotype::zeros(L(), ConnectionMask::fil(L()), OutputMode::torque, true)).size(),
            199u);
  const auto genes = gene_layout(Genotype::zeros(L(), ConnectionMask::lpd(L()), OutputMode::torque, true));
  EXPECT_EQ(genes.front().name, "walk.upper_body.phi_b");
  EXPECT_EQ(genes[18].name, "init.upper_body.phi_b");
  EXPECT_EQ(genes[36].name, "t_init");
  EXPECT_EQ(genes.back().name, "alpha.swing_ankle");
}

TEST(Genotype, MaskedWeightsAreZeroAndCheckRefusesOtherwise) {
  Genotype g = random_genotype(ConnectionMask::lpd(L()), OutputMode::torque, 1);
  EXPECT_NO_THROW(g.check());
  for (int n = 0; n < 6; ++n)
    for (int i = 0; i < 16; ++i)
      if (!g.mask(n, i)) {
        EXPECT_EQ(g.w_walk(n, i), 0.0);
      }
  g.w_walk(0, trial::kPhiIl) = 1e-9;
  EXPECT_THROW(g.check(), std::invalid_argument);
}

TEST(Normalisation, RenormalisingWeightsKeepsTheTorques) {
  Genotype g = random_genotype(ConnectionMask::fil(L()), OutputMode::torque, 2);
  Normalisation other = g.normalisation;
  for (std::size_t i = 0; i < other.scale.size(); ++i)
    if (static_cast<int>(i) != L().bias) {
      other.scale[i] *= 1.7 + 0.1 * static_cast<double>(i);
      other.shift[i] += 0.3 - 0.05 * static_cast<double>(i);
    }
  Genotype h = g;
  h.w_walk = renormalise_weights(g.w_walk, L(), g.normalisation, other);
  h.w_init = renormalise_weights(g.w_init, L(), g.normalisation, other);
  h.normalisation = other;
  const LinearReactiveController a(g), b(h);
  Rng rng(StreamPurpose::test, {3});
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, 16> raw{};
    for (auto& s : raw) s = rng.uniform(-2, 2);
    raw[trial::kBias] = 1.0;
    std::array<double, 6> ta{}, tb{};
    const double t = rng.uniform(0, 3);
    a.compute(t, raw, ta);
    b.compute(t, raw, tb);
    for (int n = 0; n < 6; ++n) EXPECT_NEAR(ta[n], tb[n], 1e-9 * (1 + std::abs(ta[n])));
  }
}

TEST(GaitInitiation, WeightsBlendLinearlyFromInitToWalk) {
  Genotype g = random_genotype(ConnectionMask::lpd(L()), OutputMode::torque, 4);
  g.t_init_s = 1.5;
  const LinearReactiveController c(g);
  EXPECT_TRUE(c.weights_at(0.0).isApprox(g.w_init));
  EXPECT_TRUE(c.weights_at(0.75).isApprox(0.5 * g.w_init + 0.5 * g.w_walk));
  EXPECT_TRUE(c.weights_at(1.5).isApprox(g.w_walk));
  EXPECT_TRUE(c.weights_at(9.0).isApprox(g.w_walk));
}

TEST(GenotypeFile, RoundTripsBitExactly) {
  for (auto out : {OutputMode::torque, OutputMode::angle}) {
    Genotype g = random_genotype(ConnectionMask::fil(L()), out, 5);
    g.t_init_s = 1.0 / 3.0;
    const Genotype back = walker::parse_genotype(genotype_to_yaml(g), "mem");
    EXPECT_EQ(genotype_to_yaml(back), genotype_to_yaml(g));
    EXPECT_EQ(back.w_walk, g.w_walk);
    EXPECT_EQ(back.w_init, g.w_init);
    EXPECT_EQ(back.t_init_s, g.t_init_s);
    EXPECT_EQ(back.mask, g.mask);
    EXPECT_EQ(back.output, out);
  }
}

std::string error_of(const std::string& text) {
  try {
    walker::parse_genotype(text, "g.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GenotypeFile, ErrorsNameLineKeyExpectedAndActual) {
  const Genotype g = random_genotype(ConnectionMask::lpd(L()), OutputMode::torque, 6);
  const std::string good = genotype_to_yaml(g);
  ASSERT_EQ(error_of(good), "");
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  EXPECT_NE(error_of(replace("t_init: ", "t_init: 3 #")).find("[0, 2]"), std::string::npos);
  EXPECT_NE(error_of(replace("output: torque", "output: voltage")).find("torque | angle"),
            std::string::npos);
  EXPECT_NE(error_of(replace("mask: lpd", "mask: fil")).find("mask"), std::string::npos);
  EXPECT_NE(error_of(replace("init:\n  upper_body: {phi_b:", "init:\n  upper_body: {phi_il: 1, phi_b:"))
                .find("not connected"),
            std::string::npos);
  // a walk connection the mask name does not have
  EXPECT_NE(error_of(replace("walk:\n  upper_body: {phi_b:", "walk:\n  upper_body: {phi_il: 1, phi_b:"))
                .find("those of mask 'lpd'"),
            std::string::npos);
  const std::string unknown = error_of("bogus: 1\n" + good);
  EXPECT_NE(unknown.find("g.yaml:1"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key 'bogus'"), std::string::npos) << unknown;
  const std::string nan = error_of(replace("learning_rates: {upper_body: ", "learning_rates: {upper_body: -"));
  EXPECT_NE(nan.find("learning rate > 0"), std::string::npos) << nan;
  EXPECT_NE(error_of(replace("model: 2d", "model: 4d")).find("model"), std::string::npos);
}

TEST(MaskFile, ReadsTable3LayoutAndRoundTrips) {
  ConnectionMask m = ConnectionMask::lpd(L());
  m.set(trial::kStanceAnkle, trial::kPhiB, true);
  m.set(trial::kInterLeg, trial::kDPhiKSw, true);
  const auto path = std::filesystem::temp_directory_path() / "lrwalk_mask_test.yaml";
  std::ofstream(path) << mask_to_yaml(m, L(), "test mask");
  EXPECT_EQ(load_mask(path.string(), L()), m);
  std::filesystem::remove(path);
}

// A genotype evolved on a mask file loads from any working directory: a path to a shipped mask
// is written as the mask's name, any other file as `custom` (the connections are the keys under
// `walk`), and writing what was read gives the same bytes (a resumed run writes what one never
// stopped would).
TEST(GenotypeFile, MaskFilePathsAreWrittenPortably) {
  const ConnectionMask rsil = mask_by_name("paper_rsil", L());
  Genotype g = random_genotype(rsil, OutputMode::torque, 7);
  g.mask_name = "configs/masks/paper_rsil.yaml";  // as a stage's `mask:` names it
  const std::string shipped = genotype_to_yaml(g);
  EXPECT_NE(shipped.find("\nmask: paper_rsil\n"), std::string::npos) << shipped;
  EXPECT_EQ(genotype_to_yaml(walker::parse_genotype(shipped, "mem")), shipped);

  ConnectionMask own = ConnectionMask::lpd(L());
  own.set(trial::kStanceAnkle, trial::kPhiB, true);
  const auto path = std::filesystem::temp_directory_path() / "lrwalk_own_mask.yaml";
  std::ofstream(path) << mask_to_yaml(own, L(), "test mask");
  Genotype h = random_genotype(own, OutputMode::torque, 8);
  h.mask_name = path.string();
  const std::string custom = genotype_to_yaml(h);
  std::filesystem::remove(path);  // the file is gone: the genotype must not need it
  EXPECT_NE(custom.find("\nmask: custom\n"), std::string::npos) << custom;
  const Genotype back = walker::parse_genotype(custom, "mem");
  EXPECT_EQ(back.mask, own);
  EXPECT_EQ(back.w_walk, h.w_walk);
  EXPECT_EQ(genotype_to_yaml(back), custom);
}

// The name a stage resolves once (evolve/experiment.cpp) is the one the writer would give, and
// resolving it again changes nothing: a shipped name, a path to a shipped mask, a mask file path
// whose connections are not the shipped mask's (custom), and the built-in names.
TEST(GenotypeFile, PortableMaskNamesAreIdempotent) {
  const ConnectionMask rsil = mask_by_name("paper_rsil", L());
  const ConnectionMask fil = ConnectionMask::fil(L());
  for (const auto& [name, mask, want] :
       {std::tuple{std::string("configs/masks/paper_rsil.yaml"), rsil, std::string("paper_rsil")},
        std::tuple{std::string("configs/masks/paper_rsil.yaml"), fil, std::string("custom")},
        std::tuple{std::string("paper_rsil"), rsil, std::string("paper_rsil")},
        std::tuple{std::string("fil"), fil, std::string("fil")},
        std::tuple{std::string("/nowhere/mine.yaml"), fil, std::string("custom")}}) {
    SCOPED_TRACE(name);
    const std::string once = portable_mask_name(name, mask, L());
    EXPECT_EQ(once, want);
    EXPECT_EQ(portable_mask_name(once, mask, L()), once);
    Genotype g = random_genotype(mask, OutputMode::torque, 9);
    g.mask_name = name;
    EXPECT_NE(genotype_to_yaml(g).find("\nmask: " + once + "\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace lrwalk::control

namespace lrwalk::control {
namespace {

TEST(AngleOutput, PdTowardsTheDesiredAngleWithZeroReferenceVelocity) {
  // Figure 3b: the sum is a desired angle; tau = d (kp (phi_des - phi) - kd phi')
  Genotype g = random_genotype(ConnectionMask::fil(L()), OutputMode::angle, 11);
  g.gait_initiation = false;
  for (int n = 0; n < 6; ++n) {
    g.kp[n] = 50.0 + 10.0 * n;
    g.kd[n] = 2.0 + n;
  }
  const LinearReactiveController c(g);
  Rng rng(StreamPurpose::test, {12});
  std::array<double, 16> raw{};
  for (auto& s : raw) s = rng.uniform(-1, 1);
  raw[trial::kBias] = 1.0;
  std::array<double, 6> tau{};
  c.compute(5.0, raw, tau);
  std::array<double, 6> expect{};
  for (int n = 0; n < 6; ++n) {
    double sum = 0.0;
    for (int i = 0; i < 16; ++i)
      sum += g.w_walk(n, i) * (g.normalisation.scale[i] * raw[i] + g.normalisation.shift[i]);
    const double desired = g.output_scale * sum;
    const double d = L().drive_sign[n];
    expect[n] = d * (g.kp[n] * (desired - raw[L().local_angle[n]]) - g.kd[n] * raw[L().local_rate[n]]);
  }
  expect[0] -= expect[1];  // Eq. 6
  for (int n = 0; n < 6; ++n) EXPECT_NEAR(tau[n], expect[n], 1e-9 * (1 + std::abs(expect[n]))) << n;
}

}  // namespace
}  // namespace lrwalk::control
