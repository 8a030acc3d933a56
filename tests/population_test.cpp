// The initial populations: the PD-equivalent LPD population (Section 2.7.3) and bootstrapping
// (Section 2.7.4).
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;


TEST(PdPopulation, WalkingWeightsArePdControllersWithASetPointInMinusOneToOne) {
  const PdPopulationConfig cfg;
  const auto pop = pd_lpd_population(L(), cfg, 150, 7);
  ASSERT_EQ(pop.size(), 150u);
  std::vector<double> set_lo(kNets, 1e9), set_hi(kNets, -1e9), set_sum(kNets, 0.0);
  double init_lo = 1e9, init_hi = -1e9, t_lo = 1e9, t_hi = -1e9, a_lo = 1e9, a_hi = -1e9;
  Rng raw_rng(StreamPurpose::test, {14});
  for (const Genotype& g : pop) {
    EXPECT_NO_THROW(g.check());
    EXPECT_TRUE(g.mask == ConnectionMask::lpd(L()));
    EXPECT_EQ(g.mask_name, "lpd");
    EXPECT_TRUE(g.gait_initiation);
    EXPECT_EQ(g.output, control::OutputMode::torque);
    const auto& nz = g.normalisation;
    const double S = g.output_scale;
    std::vector<double> set(kNets);
    for (int n = 0; n < kNets; ++n) {
      const int a = L().local_angle[n], r = L().local_rate[n], b = L().bias;
      const double d = L().drive_sign[n];
      // tau = S (w_a (s_a phi + h_a) + w_r (s_r phi' + h_r) + w_b) = -d (kp (phi - set) + kd phi')
      EXPECT_NEAR(-d * S * g.w_walk(n, a) * nz.scale[a], cfg.kp_Nm_per_rad[n], 1e-9 * cfg.kp_Nm_per_rad[n]);
      EXPECT_NEAR(-d * S * g.w_walk(n, r) * nz.scale[r], cfg.kd_Nms_per_rad[n], 1e-9);
      const double constant = S * (g.w_walk(n, a) * nz.shift[a] + g.w_walk(n, r) * nz.shift[r] + g.w_walk(n, b));
      set[n] = constant / (d * cfg.kp_Nm_per_rad[n]);
      EXPECT_GE(set[n], -1.0 - 1e-12);
      EXPECT_LE(set[n], 1.0 + 1e-12);
      set_lo[n] = std::min(set_lo[n], set[n]);
      set_hi[n] = std::max(set_hi[n], set[n]);
      set_sum[n] += set[n];
      for (int i = 0; i < kInputs; ++i) {
        if (!g.mask(n, i)) {
          EXPECT_EQ(g.w_walk(n, i), 0.0);
          EXPECT_EQ(g.w_init(n, i), 0.0);
          continue;
        }
        EXPECT_GE(g.w_init(n, i), cfg.init_min);
        EXPECT_LE(g.w_init(n, i), cfg.init_max);
        init_lo = std::min(init_lo, g.w_init(n, i));
        init_hi = std::max(init_hi, g.w_init(n, i));
      }
      a_lo = std::min(a_lo, g.learning_rate[n]);
      a_hi = std::max(a_hi, g.learning_rate[n]);
      EXPECT_GE(g.learning_rate[n], cfg.alpha_min);
      EXPECT_LE(g.learning_rate[n], cfg.alpha_max);
    }
    EXPECT_GE(g.t_init_s, 0.0);
    EXPECT_LE(g.t_init_s, 2.0);
    t_lo = std::min(t_lo, g.t_init_s);
    t_hi = std::max(t_hi, g.t_init_s);
    // the controller itself (after t_init, with Eq. 6) computes the PD torques
    const control::LinearReactiveController ctl(g);
    std::vector<double> raw(kInputs), torque(kNets), expected(kNets);
    for (int i = 0; i < kInputs; ++i) raw[i] = raw_rng.uniform(-2, 2);
    raw[L().bias] = 1.0;
    ctl.compute(g.t_init_s + 0.5, raw, torque);
    for (int n = 0; n < kNets; ++n)
      expected[n] = -L().drive_sign[n] * (cfg.kp_Nm_per_rad[n] * (raw[L().local_angle[n]] - set[n]) +
                                          cfg.kd_Nms_per_rad[n] * raw[L().local_rate[n]]);
    for (const auto& [target, source] : L().isolated) expected[target] -= expected[source];
    for (int n = 0; n < kNets; ++n) EXPECT_NEAR(torque[n], expected[n], 1e-9 * 1000) << L().networks[n];
  }
  // the draws fill their ranges (uniform set points, initiation weights, t_init, alpha)
  for (int n = 0; n < kNets; ++n) {
    EXPECT_LT(set_lo[n], -0.9) << L().networks[n];
    EXPECT_GT(set_hi[n], 0.9) << L().networks[n];
    EXPECT_NEAR(set_sum[n] / 150, 0.0, 4 * 0.577 / std::sqrt(150.0)) << L().networks[n];
  }
  EXPECT_LT(init_lo, cfg.init_min + 0.05 * (cfg.init_max - cfg.init_min));  // the whole range
  EXPECT_GT(init_hi, cfg.init_max - 0.05 * (cfg.init_max - cfg.init_min));
  EXPECT_LT(t_lo, 0.1);
  EXPECT_GT(t_hi, 1.9);
  EXPECT_LT(a_lo, cfg.alpha_min + 0.02);
  EXPECT_GT(a_hi, cfg.alpha_max - 0.02);
}

TEST(PdPopulation, FollowsItsConfigAndIsDeterministic) {
  PdPopulationConfig cfg;
  cfg.kp_Nm_per_rad = {50, 60, 70, 80, 90, 100};
  cfg.kd_Nms_per_rad = {1, 2, 3, 4, 5, 6};
  cfg.set_min_rad = -0.2;
  cfg.set_max_rad = 0.3;
  cfg.init_min = -0.1;
  cfg.init_max = 0.1;
  cfg.alpha_min = 0.5;
  cfg.alpha_max = 0.6;
  cfg.output_scale_Nm = 250;  // the PD gains hold in N m whatever the unit of the weights
  const auto pop = pd_lpd_population(L(), cfg, 40, 3);
  for (const Genotype& g : pop) {
    EXPECT_EQ(g.output_scale, 250.0);
    for (int n = 0; n < kNets; ++n) {
      const int a = L().local_angle[n], r = L().local_rate[n], b = L().bias;
      const double d = L().drive_sign[n], S = g.output_scale;
      const auto& nz = g.normalisation;
      EXPECT_NEAR(-d * S * g.w_walk(n, a) * nz.scale[a], cfg.kp_Nm_per_rad[n], 1e-9);
      EXPECT_NEAR(-d * S * g.w_walk(n, r) * nz.scale[r], cfg.kd_Nms_per_rad[n], 1e-9);
      const double set = S * (g.w_walk(n, a) * nz.shift[a] + g.w_walk(n, r) * nz.shift[r] + g.w_walk(n, b)) /
                         (d * cfg.kp_Nm_per_rad[n]);
      EXPECT_GE(set, -0.2 - 1e-12);
      EXPECT_LE(set, 0.3 + 1e-12);
      for (int i : {a, r, b}) {
        EXPECT_GE(g.w_init(n, i), -0.1);
        EXPECT_LE(g.w_init(n, i), 0.1);
      }
      EXPECT_GE(g.learning_rate[n], 0.5);
      EXPECT_LE(g.learning_rate[n], 0.6);
    }
  }
  const auto again = pd_lpd_population(L(), cfg, 40, 3);
  const auto other = pd_lpd_population(L(), cfg, 40, 4);
  const auto fewer = pd_lpd_population(L(), cfg, 5, 3);
  for (int k = 0; k < 40; ++k) {
    EXPECT_EQ(text(pop[k]), text(again[k]));
    EXPECT_NE(text(pop[k]), text(other[k]));
    if (k < 5) {
      EXPECT_EQ(text(pop[k]), text(fewer[k])) << "member k has its own stream";
    }
  }
  cfg.kp_Nm_per_rad.pop_back();
  EXPECT_THROW(pd_lpd_population(L(), cfg, 3, 1), std::invalid_argument);
}

TEST(Bootstrap, CentredOnTheWinnerWithSdSigmaAndZeroWhereItHadNoConnection) {
  const Genotype centre = pd_lpd_population(L(), PdPopulationConfig{}, 1, 3)[0];
  const ConnectionMask fil = ConnectionMask::fil(L());
  const double sigma = 0.05;
  const int count = 2000;
  const auto pop = bootstrap_population(centre, fil, "fil", sigma, count, 9, 1, false);
  ASSERT_EQ(pop.size(), static_cast<std::size_t>(count));
  // per connection: mean and sd of walk and init over the population
  std::vector<double> sum(2 * kNets * kInputs, 0.0), sum2(sum.size(), 0.0);
  for (const Genotype& g : pop) {
    EXPECT_NO_THROW(g.check());
    EXPECT_TRUE(g.mask == fil);
    EXPECT_EQ(g.mask_name, "fil");
    EXPECT_EQ(g.t_init_s, centre.t_init_s);
    EXPECT_EQ(g.learning_rate, centre.learning_rate);
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i)
        for (int m = 0; m < 2; ++m) {
          const double d = (m ? g.w_init(n, i) - centre.w_init(n, i) : g.w_walk(n, i) - centre.w_walk(n, i));
          const std::size_t k = static_cast<std::size_t>((m * kNets + n) * kInputs + i);
          sum[k] += d;
          sum2[k] += d * d;
        }
  }
  double old_s2 = 0, new_s2 = 0, old_n = 0, new_n = 0;
  for (int m = 0; m < 2; ++m)
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i) {
        const std::size_t k = static_cast<std::size_t>((m * kNets + n) * kInputs + i);
        // every weight centred on the winner's (zero where the LPD mask had no connection)
        EXPECT_LT(std::abs(sum[k] / count), 5 * sigma / std::sqrt(count * 1.0))
            << (m ? "init." : "walk.") << L().networks[n] << "." << L().inputs[i];
        if (centre.mask(n, i)) old_s2 += sum2[k], old_n += count;
        else new_s2 += sum2[k], new_n += count;
      }
  EXPECT_NEAR(std::sqrt(old_s2 / old_n), sigma, 0.03 * sigma);
  EXPECT_NEAR(std::sqrt(new_s2 / new_n), sigma, 0.03 * sigma);

  // keep_centre: member 0 is the winner itself on the new mask; member k has its own stream
  const auto kept = bootstrap_population(centre, fil, "fil", sigma, 5, 9, 1, true);
  EXPECT_EQ(kept[0].w_walk, centre.w_walk);
  EXPECT_EQ(kept[0].w_init, centre.w_init);
  EXPECT_TRUE(kept[0].mask == fil);
  for (int k = 1; k < 5; ++k) EXPECT_EQ(text(kept[k]), text(pop[k]));
  const auto other_stage = bootstrap_population(centre, fil, "fil", sigma, 5, 9, 2, false);
  EXPECT_NE(text(other_stage[1]), text(pop[1]));
}

TEST(Bootstrap, WeightsTheNewMaskDropsAreZero) {
  Genotype centre = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  centre.w_walk.setConstant(0.7);
  centre.w_init.setConstant(-0.7);
  const auto pop = bootstrap_population(centre, ConnectionMask::lpd(L()), "lpd", 0.05, 50, 1, 1, false);
  for (const Genotype& g : pop) {
    EXPECT_NO_THROW(g.check());
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i)
        if (L().is_local(n, i)) {
          EXPECT_NEAR(g.w_walk(n, i), 0.7, 0.3);
          EXPECT_NE(g.w_walk(n, i), 0.7);
        } else {
          EXPECT_EQ(g.w_walk(n, i), 0.0);
          EXPECT_EQ(g.w_init(n, i), 0.0);
        }
  }
}


}  // namespace
}  // namespace lrwalk::evolve
