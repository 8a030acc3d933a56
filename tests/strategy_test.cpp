// The evolution strategy against Section 2.7.3 of the paper: selection of the top 20%, elitism,
// the 25/25/50% operator mix, discrete crossover, mutation scaled by the learning rates, the
// bounds of alpha and t_init, determinism of the keyed streams.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;


// A FIL genotype every gene of which names its owner k: all weights k + 1, t_init and the
// learning rates unique per k.
double marker_t_init(int k) { return 2.0 * (k + 0.5) / 150.0; }
double marker_alpha(int k, int n) { return 1.0 + 0.001 * k + 0.0001 * n; }
Genotype marked(int k) {
  Genotype g = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  g.w_walk.setConstant(k + 1.0);
  g.w_init.setConstant(k + 1.0);
  g.t_init_s = marker_t_init(k);
  for (int n = 0; n < kNets; ++n) g.learning_rate[n] = marker_alpha(k, n);
  return g;
}

// 150 marked genotypes with fitness a permutation of 0..149 (the best is not index 0)
struct MarkedPopulation {
  std::vector<Genotype> pop;
  std::vector<double> fitness;
  std::set<int> top30;
  int best = -1;
  MarkedPopulation() {
    for (int k = 0; k < 150; ++k) {
      pop.push_back(marked(k));
      fitness.push_back(static_cast<double>((37 * k) % 150));
      if (fitness[k] >= 120) top30.insert(k);
      if (fitness[k] == 149) best = k;
    }
  }
};

TEST(Operators, RankingAndParentCount) {
  EXPECT_EQ(rank_by_fitness({1.0, 3.0, 2.0, 3.0}), (std::vector<int>{1, 3, 2, 0}));
  StrategyConfig cfg;
  EXPECT_EQ(parent_count(cfg, 150), 30);  // the top 20% of 150
  EXPECT_EQ(parent_count(cfg, 12), 2);
  EXPECT_EQ(parent_count(cfg, 3), 1);
}

TEST(Operators, EveryNonEliteChildDescendsOnlyFromTheTop30) {
  const MarkedPopulation m;
  ASSERT_EQ(m.top30.size(), 30u);
  const StrategyConfig cfg;  // population 150, the paper's operators
  std::set<int> used;
  std::map<Operator, int> non_integer;  // children of each operator with a non-integer weight
  for (std::uint64_t gen = 0; gen < 5; ++gen) {
    std::vector<Operator> ops;
    const auto next = next_generation(m.pop, m.fitness, cfg, 11, gen, &ops);
    ASSERT_EQ(next.size(), 150u);
    ASSERT_EQ(ops.size(), 150u);
    for (int c = 1; c < 150; ++c) {
      ASSERT_NE(ops[c], Operator::elite);
      const Genotype& g = next[c];
      std::set<int> owners;
      bool all_integer = true;
      for (int n = 0; n < kNets; ++n)
        for (int i = 0; i < kInputs; ++i)
          for (double v : {g.w_walk(n, i), g.w_init(n, i)}) {
            const long k = std::lround(v) - 1;
            ASSERT_LT(std::abs(v - static_cast<double>(k + 1)), 0.4) << "child " << c;
            owners.insert(static_cast<int>(k));
            all_integer = all_integer && v == static_cast<double>(k + 1);
          }
      if (!all_integer) ++non_integer[ops[c]];
      for (int k : owners) {
        EXPECT_TRUE(m.top30.count(k)) << "child " << c << " has genes of genotype " << k
                                      << " (fitness " << m.fitness[k] << ", not a parent)";
        used.insert(k);
      }
      if (ops[c] == Operator::mutation) EXPECT_EQ(owners.size(), 1u) << "child " << c;
      else EXPECT_LE(owners.size(), 2u) << "child " << c;
      if (ops[c] == Operator::crossover) {
        // crossover alone: every gene is exactly a parent's
        EXPECT_TRUE(all_integer) << "child " << c;
        bool t_from_parent = false;
        for (int k : owners) t_from_parent = t_from_parent || g.t_init_s == marker_t_init(k);
        EXPECT_TRUE(t_from_parent) << "child " << c;
        for (int n = 0; n < kNets; ++n) {
          bool a_from_parent = false;
          for (int k : owners) a_from_parent = a_from_parent || g.learning_rate[n] == marker_alpha(k, n);
          EXPECT_TRUE(a_from_parent) << "child " << c << " network " << n;
        }
      }
    }
  }
  EXPECT_EQ(used, m.top30) << "every one of the 30 parents breeds";
  // the operator labels are truthful: mutated children are perturbed, crossover-only ones not
  EXPECT_EQ(non_integer[Operator::crossover], 0);
  EXPECT_GT(non_integer[Operator::mutation], 0);
  EXPECT_GT(non_integer[Operator::crossover_mutation], 0);
}

TEST(Operators, EliteIsAnExactCopyOfTheBestWhenElitismIsOn) {
  const MarkedPopulation m;
  StrategyConfig cfg;
  std::vector<Operator> ops;
  const auto next = next_generation(m.pop, m.fitness, cfg, 11, 0, &ops);
  EXPECT_EQ(ops[0], Operator::elite);
  EXPECT_EQ(std::count(ops.begin(), ops.end(), Operator::elite), 1);
  EXPECT_EQ(text(next[0]), text(m.pop[m.best]));
  EXPECT_EQ(next[0].w_walk, m.pop[m.best].w_walk);
  EXPECT_EQ(next[0].w_init, m.pop[m.best].w_init);

  cfg.elitism = false;  // the paper's 3D runs
  const auto free = next_generation(m.pop, m.fitness, cfg, 11, 0, &ops);
  ASSERT_EQ(free.size(), 150u);
  ASSERT_EQ(ops.size(), 150u);
  EXPECT_EQ(std::count(ops.begin(), ops.end(), Operator::elite), 0);
  EXPECT_NE(text(free[0]), text(m.pop[m.best]));
}

TEST(Operators, OperatorFrequenciesAre25_25_50Percent) {
  const MarkedPopulation m;
  const auto frequencies = [&](const StrategyConfig& cfg, int generations) {
    std::map<Operator, double> count;
    double total = 0;
    for (int gen = 0; gen < generations; ++gen) {
      std::vector<Operator> ops;
      next_generation(m.pop, m.fitness, cfg, 5, static_cast<std::uint64_t>(gen), &ops);
      for (std::size_t c = cfg.elitism ? 1 : 0; c < ops.size(); ++c) {
        count[ops[c]] += 1;
        total += 1;
      }
    }
    for (auto& [op, n] : count) n /= total;
    return std::pair{count, total};
  };
  // 40 generations of 149 children; tolerance 4 binomial standard deviations
  const auto [f, n] = frequencies(StrategyConfig{}, 40);
  const auto tol = [n = n](double p) { return 4.0 * std::sqrt(p * (1 - p) / n); };
  EXPECT_NEAR(f.at(Operator::crossover), 0.25, tol(0.25));
  EXPECT_NEAR(f.at(Operator::mutation), 0.25, tol(0.25));
  EXPECT_NEAR(f.at(Operator::crossover_mutation), 0.50, tol(0.50));
  EXPECT_EQ(f.count(Operator::elite), 0u);
  // the probabilities come from the config
  StrategyConfig other;
  other.p_crossover = 0.6;
  other.p_mutation = 0.1;
  const auto [g, n2] = frequencies(other, 20);
  const auto tol2 = [n2 = n2](double p) { return 4.0 * std::sqrt(p * (1 - p) / n2); };
  EXPECT_NEAR(g.at(Operator::crossover), 0.6, tol2(0.6));
  EXPECT_NEAR(g.at(Operator::mutation), 0.1, tol2(0.1));
  EXPECT_NEAR(g.at(Operator::crossover_mutation), 0.3, tol2(0.3));
}

TEST(Operators, DiscreteCrossoverTakesEachGeneWholeFromEitherParentWithHalfProbability) {
  const Genotype a = marked(0), b = marked(1);  // weights 1 and 2
  const int trials = 2000;
  double weights = 0, weights_from_b = 0, t_from_b = 0, alpha_from_b = 0;
  for (int r = 0; r < trials; ++r) {
    Rng rng(StreamPurpose::test, {7, static_cast<std::uint64_t>(r)});
    const Genotype c = crossover(a, b, rng, CrossoverMask::per_connection);
    int mine = 0;
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i) {
        const double v = c.w_walk(n, i);
        ASSERT_TRUE(v == 1.0 || v == 2.0) << "a blend: " << v;
        ASSERT_EQ(c.w_init(n, i), v) << "a connection's walk and init weights travel together";
        mine += v == 2.0;
        ++weights;
      }
    weights_from_b += mine;
    // per gene, not per genotype: every child is a mix
    EXPECT_GT(mine, 96 * 0.2);
    EXPECT_LT(mine, 96 * 0.8);
    ASSERT_TRUE(c.t_init_s == a.t_init_s || c.t_init_s == b.t_init_s);
    t_from_b += c.t_init_s == b.t_init_s;
    for (int n = 0; n < kNets; ++n) {
      ASSERT_TRUE(c.learning_rate[n] == a.learning_rate[n] || c.learning_rate[n] == b.learning_rate[n]);
      alpha_from_b += c.learning_rate[n] == b.learning_rate[n];
    }
  }
  const auto tol = [](double n) { return 4.0 * std::sqrt(0.25 / n); };
  EXPECT_NEAR(weights_from_b / weights, 0.5, tol(weights));
  EXPECT_NEAR(t_from_b / trials, 0.5, tol(trials));
  EXPECT_NEAR(alpha_from_b / (6.0 * trials), 0.5, tol(6.0 * trials));
}

TEST(Operators, CrossoverCarriesEachConnectionWithItsWeights) {
  Genotype fil = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  fil.w_walk.setConstant(1.0);
  fil.w_init.setConstant(-1.0);
  Genotype lpd = Genotype::zeros(L(), ConnectionMask::lpd(L()), control::OutputMode::torque, true);
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i)
      if (lpd.mask(n, i)) lpd.w_walk(n, i) = 2.0, lpd.w_init(n, i) = -2.0;
  double kept = 0, nonlocal = 0;
  for (int r = 0; r < 500; ++r) {
    Rng rng(StreamPurpose::test, {8, static_cast<std::uint64_t>(r)});
    const Genotype c = crossover(fil, lpd, rng, CrossoverMask::per_connection);
    EXPECT_NO_THROW(c.check());  // masked weights exactly zero
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i) {
        if (L().is_local(n, i)) {
          ASSERT_TRUE(c.mask(n, i));
          ASSERT_TRUE((c.w_walk(n, i) == 1.0 && c.w_init(n, i) == -1.0) ||
                      (c.w_walk(n, i) == 2.0 && c.w_init(n, i) == -2.0));
        } else if (c.mask(n, i)) {
          ASSERT_EQ(c.w_walk(n, i), 1.0);
          ASSERT_EQ(c.w_init(n, i), -1.0);
          ++kept;
        } else {
          ASSERT_EQ(c.w_walk(n, i), 0.0);
          ASSERT_EQ(c.w_init(n, i), 0.0);
        }
        nonlocal += !L().is_local(n, i);
      }
    if (!(c.mask == fil.mask)) {
      EXPECT_EQ(c.mask_name, "custom");
    }
  }
  EXPECT_NEAR(kept / nonlocal, 0.5, 4.0 * std::sqrt(0.25 / nonlocal));
}

TEST(Operators, IntersectionCrossoverKeepsEveryPrunedConnectionPruned) {
  // two FIL parents, each with its own connections pruned
  Genotype a = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  Genotype b = a;
  a.w_walk.setConstant(1.0), a.w_init.setConstant(-1.0);
  b.w_walk.setConstant(2.0), b.w_init.setConstant(-2.0);
  const auto prune = [](Genotype& g, int n, int i) {
    g.mask.set(n, i, false), g.w_walk(n, i) = 0.0, g.w_init(n, i) = 0.0;
  };
  const auto nonlocal = [](int n, int i) { return !L().is_local(n, i); };
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i)
      if (nonlocal(n, i) && (n + i) % 3 == 0) prune(a, n, i);
      else if (nonlocal(n, i) && (n + i) % 3 == 1) prune(b, n, i);
  int from_b = 0, shared = 0, restored = 0;
  for (int r = 0; r < 300; ++r) {
    Rng rng(StreamPurpose::test, {9, static_cast<std::uint64_t>(r)});
    const Genotype c = crossover(a, b, rng, CrossoverMask::intersection);
    EXPECT_NO_THROW(c.check());
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i) {
        ASSERT_EQ(c.mask(n, i), a.mask(n, i) && b.mask(n, i)) << n << "," << i;
        if (!c.mask(n, i)) {
          ASSERT_EQ(c.w_walk(n, i), 0.0);
          ASSERT_EQ(c.w_init(n, i), 0.0);
          continue;
        }
        ++shared;
        from_b += c.w_walk(n, i) == 2.0;
        ASSERT_EQ(c.w_init(n, i), -c.w_walk(n, i));
      }
    // the per-connection rule would have restored some of either parent's pruned connections
    Rng same(StreamPurpose::test, {9, static_cast<std::uint64_t>(r)});
    const Genotype d = crossover(a, b, same, CrossoverMask::per_connection);
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i)
        if (c.mask(n, i)) ASSERT_EQ(d.w_walk(n, i), c.w_walk(n, i)) << "same draws, same genes";
        else restored += d.mask(n, i);
  }
  EXPECT_GT(restored, 300 * 10);
  // the shared connections still come from either parent
  EXPECT_NEAR(from_b / static_cast<double>(shared), 0.5, 4.0 * std::sqrt(0.25 / shared));
}

TEST(Operators, FirstParentCrossoverKeepsTheFirstParentsConnections) {
  Genotype a = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  Genotype b = a;
  a.w_walk.setConstant(1.0), a.w_init.setConstant(-1.0);
  b.w_walk.setConstant(2.0), b.w_init.setConstant(-2.0);
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i) {
      Genotype& g = (n + i) % 3 == 0 ? a : b;
      if (!L().is_local(n, i) && (n + i) % 3 != 2)
        g.mask.set(n, i, false), g.w_walk(n, i) = 0.0, g.w_init(n, i) = 0.0;
    }
  int from_b = 0, shared = 0;
  for (int r = 0; r < 300; ++r) {
    Rng rng(StreamPurpose::test, {10, static_cast<std::uint64_t>(r)});
    const Genotype c = crossover(a, b, rng, CrossoverMask::first_parent);
    EXPECT_NO_THROW(c.check());
    ASSERT_TRUE(c.mask == a.mask);
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i) {
        if (!a.mask(n, i)) continue;  // zero weights: c.check()
        ASSERT_EQ(c.w_init(n, i), -c.w_walk(n, i));
        if (!b.mask(n, i)) {
          ASSERT_EQ(c.w_walk(n, i), 1.0) << "b has no such connection to give";
          continue;
        }
        ++shared;
        from_b += c.w_walk(n, i) == 2.0;
      }
  }
  EXPECT_NEAR(from_b / static_cast<double>(shared), 0.5, 4.0 * std::sqrt(0.25 / shared));
}

// An LPD genotype with known learning rates and all connected weights 0.3.
Genotype lpd_with_alphas(const std::vector<double>& alpha) {
  Genotype g = Genotype::zeros(L(), ConnectionMask::lpd(L()), control::OutputMode::torque, true);
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i)
      if (g.mask(n, i)) g.w_walk(n, i) = g.w_init(n, i) = 0.3;
  g.learning_rate = alpha;
  return g;
}

TEST(Operators, MutationNeverTouchesMaskedWeightsAndHasSdSigmaTimesAlpha) {
  const std::vector<double> alpha = {0.5, 1.0, 2.0, 3.0, 0.25, 1.5};
  const Genotype base = lpd_with_alphas(alpha);
  StrategyConfig cfg;
  cfg.sigma = 0.05;
  cfg.alpha_mutation = AlphaMutation::lognormal;
  cfg.alpha_tau = 0.0;  // learning rates held fixed: sd must be sigma * alpha_n exactly
  const int draws = 3000;
  std::vector<double> sum(kNets, 0.0), sum2(kNets, 0.0), count(kNets, 0.0);
  for (int r = 0; r < draws; ++r) {
    Genotype g = base;
    Rng rng(StreamPurpose::test, {9, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    for (int n = 0; n < kNets; ++n) {
      ASSERT_EQ(g.learning_rate[n], alpha[n]);
      for (int i = 0; i < kInputs; ++i) {
        if (!g.mask(n, i)) {
          ASSERT_EQ(g.w_walk(n, i), 0.0);
          ASSERT_EQ(g.w_init(n, i), 0.0);
          continue;
        }
        for (double d : {g.w_walk(n, i) - 0.3, g.w_init(n, i) - 0.3}) {
          sum[n] += d;
          sum2[n] += d * d;
          count[n] += 1;
        }
      }
    }
  }
  for (int n = 0; n < kNets; ++n) {
    const double mean = sum[n] / count[n];
    const double sd = std::sqrt(sum2[n] / count[n] - mean * mean);
    const double expected = cfg.sigma * alpha[n];
    EXPECT_NEAR(sd / expected, 1.0, 0.03) << L().networks[n];
    EXPECT_LT(std::abs(mean), 4.0 * expected / std::sqrt(count[n])) << L().networks[n];
  }
}

TEST(Operators, MutationMutatesTheLearningRatesLogNormallyAndThenUsesThem) {
  const std::vector<double> alpha = {0.5, 1.0, 2.0, 3.0, 0.25, 1.5};
  const Genotype base = lpd_with_alphas(alpha);
  StrategyConfig cfg;
  cfg.sigma = 0.05;
  cfg.alpha_mutation = AlphaMutation::lognormal;
  cfg.alpha_tau = 0.2;
  double z_sum2 = 0, z_n = 0, log_sum = 0, log_sum2 = 0, log_n = 0;
  for (int r = 0; r < 3000; ++r) {
    Genotype g = base;
    Rng rng(StreamPurpose::test, {10, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    for (int n = 0; n < kNets; ++n) {
      ASSERT_GT(g.learning_rate[n], 0.0);
      const double l = std::log(g.learning_rate[n] / alpha[n]);
      log_sum += l;
      log_sum2 += l * l;
      log_n += 1;
      for (int i = 0; i < kInputs; ++i)
        if (g.mask(n, i))
          for (double d : {g.w_walk(n, i) - 0.3, g.w_init(n, i) - 0.3}) {
            const double z = d / (cfg.sigma * g.learning_rate[n]);
            z_sum2 += z * z;
            z_n += 1;
          }
    }
  }
  const double log_mean = log_sum / log_n;
  EXPECT_NEAR(std::sqrt(log_sum2 / log_n - log_mean * log_mean), cfg.alpha_tau, 0.03 * cfg.alpha_tau);
  EXPECT_LT(std::abs(log_mean), 4.0 * cfg.alpha_tau / std::sqrt(log_n));
  // scaled by the new rates (by the old ones the sd would be exp(tau^2) = 1.04)
  EXPECT_NEAR(std::sqrt(z_sum2 / z_n), 1.0, 0.012);
}

TEST(Operators, LearningRatesStayPositiveUnderLargeSteps) {
  Genotype g = lpd_with_alphas({1, 1, 1, 1, 1, 1});
  StrategyConfig cfg;
  cfg.alpha_mutation = AlphaMutation::lognormal;
  cfg.alpha_tau = 3.0;
  double lo = 1e300, hi = 0;
  for (int r = 0; r < 300; ++r) {
    Rng rng(StreamPurpose::test, {11, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    for (double a : g.learning_rate) {
      ASSERT_GT(a, 0.0);
      ASSERT_TRUE(std::isfinite(a));
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  }
  EXPECT_LT(lo, 1e-3);  // they really moved (no clamping at some floor)
  EXPECT_GT(hi, 1e3);
}

TEST(Operators, AdditiveLearningRatesTakeTheGenesGaussianStepReflectedAtZero) {
  // alpha_n += sigma N(0,1): far from 0 the step has sd sigma and mean 0; near 0 it reflects, so
  // alpha stays > 0 and its distribution is |alpha + sigma N(0,1)|
  const std::vector<double> alpha = {2.0, 1.0, 0.5, 0.01, 0.001, 1.5};
  const Genotype base = lpd_with_alphas(alpha);
  StrategyConfig cfg;
  cfg.sigma = 0.05;
  cfg.alpha_mutation = AlphaMutation::additive;
  const int draws = 4000;
  std::vector<double> sum(kNets, 0.0), sum2(kNets, 0.0), abs_sum(kNets, 0.0);
  for (int r = 0; r < draws; ++r) {
    Genotype g = base;
    Rng rng(StreamPurpose::test, {12, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    for (int n = 0; n < kNets; ++n) {
      ASSERT_GT(g.learning_rate[n], 0.0);
      const double d = g.learning_rate[n] - alpha[n];
      sum[n] += d;
      sum2[n] += d * d;
      abs_sum[n] += g.learning_rate[n];
    }
  }
  for (int n : {0, 1, 5}) {  // 10 sigma or more from 0: a plain Gaussian step
    const double mean = sum[n] / draws;
    EXPECT_NEAR(std::sqrt(sum2[n] / draws - mean * mean) / cfg.sigma, 1.0, 0.04);
    EXPECT_LT(std::abs(mean), 4.0 * cfg.sigma / std::sqrt(draws));
  }
  // near 0: E|a + s Z| = s sqrt(2/pi) exp(-a^2/2s^2) + a (1 - 2 Phi(-a/s)); for a << s ~ s sqrt(2/pi)
  for (int n : {3, 4}) {
    const double s = cfg.sigma, a = alpha[n];
    const double expect = s * std::sqrt(2.0 / std::numbers::pi) * std::exp(-a * a / (2 * s * s)) +
                          a * std::erf(a / (s * std::sqrt(2.0)));
    EXPECT_NEAR(abs_sum[n] / draws / expect, 1.0, 0.04) << n;
  }
}

TEST(Operators, TInitStaysInZeroToTwoUnderLargeMutations) {
  StrategyConfig cfg;
  cfg.t_init_sigma_s = 5.0;  // many interval widths
  Genotype chain = lpd_with_alphas({1, 1, 1, 1, 1, 1});
  chain.t_init_s = 1.9;
  double sum = 0;
  int at_bound = 0;
  const int draws = 5000;
  for (int r = 0; r < draws; ++r) {
    Genotype g = lpd_with_alphas({1, 1, 1, 1, 1, 1});
    g.t_init_s = 1.9;
    Rng rng(StreamPurpose::test, {12, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    ASSERT_GE(g.t_init_s, 0.0);
    ASSERT_LE(g.t_init_s, 2.0);
    at_bound += g.t_init_s == 0.0 || g.t_init_s == 2.0;
    sum += g.t_init_s;
    mutate(chain, cfg, rng);
    ASSERT_GE(chain.t_init_s, 0.0);
    ASSERT_LE(chain.t_init_s, 2.0);
  }
  EXPECT_EQ(at_bound, 0) << "reflected, not clamped";
  EXPECT_NEAR(sum / draws, 1.0, 0.05);  // a wide reflected normal is ~uniform on [0, 2]
  // small mutations move t_init by ~t_init_sigma
  cfg.t_init_sigma_s = 0.05;
  double s2 = 0;
  for (int r = 0; r < 2000; ++r) {
    Genotype g = lpd_with_alphas({1, 1, 1, 1, 1, 1});
    Rng rng(StreamPurpose::test, {13, static_cast<std::uint64_t>(r)});
    mutate(g, cfg, rng);
    s2 += (g.t_init_s - 1.0) * (g.t_init_s - 1.0);
  }
  EXPECT_NEAR(std::sqrt(s2 / 2000), 0.05, 0.004);
}

TEST(Operators, TheCrossoverMaskRuleChangesNothingWhileAllMasksAreEqual) {
  // LPD and FIL populations share one mask: every rule gives the same children, bit for bit
  const MarkedPopulation m;
  StrategyConfig cfg;
  std::vector<std::vector<Genotype>> children;
  for (const CrossoverMask rule :
       {CrossoverMask::per_connection, CrossoverMask::intersection, CrossoverMask::first_parent}) {
    cfg.crossover_mask = rule;
    children.push_back(next_generation(m.pop, m.fitness, cfg, 21, 5));
  }
  for (std::size_t k = 0; k < children[0].size(); ++k) {
    EXPECT_EQ(text(children[0][k]), text(children[1][k])) << "child " << k;
    EXPECT_EQ(text(children[0][k]), text(children[2][k])) << "child " << k;
  }
}

TEST(Operators, NextGenerationIsAPureFunctionOfSeedAndGeneration) {
  const MarkedPopulation m;
  const StrategyConfig cfg;
  std::vector<Operator> ops_a, ops_b, ops_c;
  const auto a = next_generation(m.pop, m.fitness, cfg, 21, 5, &ops_a);
  const auto b = next_generation(m.pop, m.fitness, cfg, 21, 5, &ops_b);
  const auto c = next_generation(m.pop, m.fitness, cfg, 21, 6, &ops_c);
  const auto d = next_generation(m.pop, m.fitness, cfg, 22, 5);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(ops_a, ops_b);
  int differ_gen = 0, differ_seed = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(text(a[k]), text(b[k])) << "child " << k;
    differ_gen += text(a[k]) != text(c[k]);
    differ_seed += text(a[k]) != text(d[k]);
  }
  EXPECT_GE(differ_gen, 140);  // all but the elite (and a rare identical copy)
  EXPECT_GE(differ_seed, 140);
  // the population's order does not matter, only the fitness that goes with each genotype
  std::vector<Genotype> rev(m.pop.rbegin(), m.pop.rend());
  std::vector<double> rev_f(m.fitness.rbegin(), m.fitness.rend());
  const auto e = next_generation(rev, rev_f, cfg, 21, 5);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(text(a[k]), text(e[k])) << "child " << k;
}


}  // namespace
}  // namespace lrwalk::evolve
