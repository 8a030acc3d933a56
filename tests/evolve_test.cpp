// The evolution engine against Section 2.7 of the paper: selection of the top 20%, elitism, the
// 25/25/50% operator mix, discrete crossover, mutation scaled by the learning rates, the bounds of
// alpha and t_init, determinism of the keyed streams (2.7.3); the PD-equivalent initial LPD
// population (2.7.3) and bootstrapping (2.7.4); pruning and its stop rule (2.7.5); and the staged
// pipeline end to end: the wiring of every generation against the public operators, thread-count
// independence, stop / crash and resume, refused checkpoints, tournaments and the CLI.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/evolve/population.hpp"
#include "lrwalk/evolve/pruning.hpp"
#include "lrwalk/evolve/strategy.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {
namespace {

namespace fs = std::filesystem;
using control::ConnectionMask;
using control::Genotype;

const control::ChannelLayout& L() { return trial::sensor_layout(); }
constexpr int kNets = 6, kInputs = 16;

std::string text(const Genotype& g) { return control::genotype_to_yaml(g); }

// ---- operators (Section 2.7.3) ------------------------------------------------------------------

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
    const Genotype c = crossover(a, b, rng);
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
    const Genotype c = crossover(fil, lpd, rng);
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

// ---- initial populations (Sections 2.7.3, 2.7.4) ------------------------------------------------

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
  const auto pop = pd_lpd_population(L(), cfg, 40, 3);
  for (const Genotype& g : pop) {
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

// ---- pruning (Section 2.7.5) --------------------------------------------------------------------

TEST(Pruning, RemovesExactlyThe78NonLocalConnectionsThenStops) {
  Genotype g = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i) g.w_walk(n, i) = 1 + n * kInputs + i, g.w_init(n, i) = -g.w_walk(n, i);
  const Genotype full = g;
  Rng rng(StreamPurpose::test, {15});
  int removed = 0;
  while (prune_one(g, rng)) {
    ++removed;
    ASSERT_LE(removed, 78);
    ASSERT_EQ(g.mask.count(), 96 - removed);
    ASSERT_TRUE(g.mask.has_all_local(L()));
    ASSERT_NO_THROW(g.check());
    EXPECT_EQ(g.mask_name, "custom");
  }
  EXPECT_EQ(removed, 78);
  EXPECT_TRUE(g.mask == ConnectionMask::lpd(L()));
  for (int n = 0; n < kNets; ++n)
    for (int i = 0; i < kInputs; ++i)
      if (L().is_local(n, i)) {
        EXPECT_EQ(g.w_walk(n, i), full.w_walk(n, i));
        EXPECT_EQ(g.w_init(n, i), full.w_init(n, i));
      } else {
        EXPECT_EQ(g.w_walk(n, i), 0.0);
        EXPECT_EQ(g.w_init(n, i), 0.0);
      }
  const std::string before = text(g);
  EXPECT_FALSE(prune_one(g, rng));
  EXPECT_EQ(text(g), before);
}

TEST(Pruning, PicksUniformlyAmongTheNonLocalConnections) {
  const Genotype fil = Genotype::zeros(L(), ConnectionMask::fil(L()), control::OutputMode::torque, true);
  std::map<std::pair<int, int>, int> hits;
  const int draws = 7800;  // 100 per candidate
  for (int r = 0; r < draws; ++r) {
    Genotype g = fil;
    Rng rng(StreamPurpose::test, {16, static_cast<std::uint64_t>(r)});
    ASSERT_TRUE(prune_one(g, rng));
    for (int n = 0; n < kNets; ++n)
      for (int i = 0; i < kInputs; ++i)
        if (!g.mask(n, i)) {
          ASSERT_FALSE(L().is_local(n, i));
          ++hits[{n, i}];
        }
  }
  ASSERT_EQ(hits.size(), 78u);
  for (const auto& [ni, h] : hits) {
    EXPECT_GT(h, 50);  // 5 sd of Binomial(7800, 1/78)
    EXPECT_LT(h, 150);
  }
}

TEST(Pruning, Median) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({5}), 5);
  EXPECT_EQ(median({7, 7, 1, 100, 7}), 7);
}

TEST(Pruning, StopRuleOnHandMadeSequences) {
  const std::vector<double> reference = {10, 11, 9, 10, 10};  // median 10 -> threshold 9
  EXPECT_FALSE(pruning_should_stop({9.1, 8.0, 9.5}, reference, 0.9));
  EXPECT_TRUE(pruning_should_stop({8.9, 9.5, 8.0}, reference, 0.9));
  EXPECT_FALSE(pruning_should_stop({9.0, 9.0}, reference, 0.9));  // strictly below
  EXPECT_TRUE(pruning_should_stop({100, 1, 1}, reference, 0.9));   // median, not mean
  EXPECT_FALSE(pruning_should_stop({0, 0, 20, 20, 9.5}, reference, 0.9));
  EXPECT_FALSE(pruning_should_stop({5}, {1, 1, 1000}, 0.9));  // the reference's median too
  EXPECT_TRUE(pruning_should_stop({9.5}, reference, 1.0));
}

// ---- the staged pipeline end to end -------------------------------------------------------------

// lpd 3 generations, fil 3, prune at most 4 (from run generation 6: an even generation, so with
// checkpoint_every 2 its rows are written before any checkpoint), post 2.
constexpr const char* kTinyConfig = R"(# evolve_test: a tiny LPD -> FIL -> prune -> post pipeline
seed: 3
threads: 1
checkpoint_every: 2
trial:
  terrain: {preset: paper2d, length: 20}
  time_cap: 3
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 3
    torque_budget: 3000
    strategy: {population: 12, sigma: 0.05}
    tournament: {elites: 3, terrains: 2, final_terrains: 5}
  - name: fil
    mask: fil
    init: bootstrap
    generations: 3
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    tournament: {elites: 3, terrains: 2, final_terrains: 5}
  - name: prune
    init: carry
    generations: 4
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    prune: {every: 1, recent: 2, reference: 2}
    tournament: {elites: 2, terrains: 2, final_terrains: 5}
  - name: post
    init: carry
    generations: 2
    torque_budget: 1000
    strategy: {population: 12, sigma: 0.005}
    tournament: {elites: 2, terrains: 2, final_terrains: 5}
)";
constexpr std::uint64_t kSeed = 3;

fs::path scratch_path() {
  return fs::temp_directory_path() / ("lrwalk_evolve_test_" + std::to_string(::getpid()));
}
const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = scratch_path();
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "tiny.yaml") << kTinyConfig;
    return d;
  }();
  return dir;
}
// the run directories are removed at the end unless a test failed (then they are kept to look at)
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(scratch_path());
  }
};
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);
fs::path fresh_dir(const std::string& name) {
  const fs::path d = scratch() / name;
  fs::remove_all(d);
  return d;
}
std::string tiny_path() { return (scratch() / "tiny.yaml").string(); }
ExperimentConfig tiny_config(const std::vector<std::string>& overrides = {}) {
  return load_experiment_config(tiny_path(), overrides);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) c.push_back(x);
  return c;
}

// Every output file of a run directory; generations.csv without its wall_s column.
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == "generations.csv") {
      std::string t;
      for (const auto& l : lines(e.path())) {
        auto c = fields(l);
        EXPECT_GE(c.size(), 9u);
        if (c.size() > 8) c.erase(c.begin() + 8);  // wall_s
        for (std::size_t k = 0; k < c.size(); ++k) t += (k ? "," : "") + c[k];
        t += "\n";
      }
      m[name] = t;
    } else {
      m[name] = read(e.path());
    }
  }
  return m;
}
void expect_same_outputs(const fs::path& expected, const fs::path& actual) {
  const auto a = outputs(expected), b = outputs(actual);
  std::vector<std::string> na, nb;
  for (const auto& [k, v] : a) na.push_back(k);
  for (const auto& [k, v] : b) nb.push_back(k);
  EXPECT_EQ(na, nb) << "the same files in " << expected << " and " << actual;
  for (const auto& [k, v] : a)
    if (b.count(k)) {
      EXPECT_EQ(v, b.at(k)) << k << " differs between " << expected << " and " << actual;
    }
}

// Runs (or resumes) the tiny experiment; stop_when sets the stop flag after a generation,
// crash_when throws from the progress callback (a process killed between two checkpoints).
struct RunHooks {
  std::function<bool(const GenerationRecord&)> stop_when;
  std::function<bool(const GenerationRecord&)> crash_when;
  std::vector<std::string>* messages = nullptr;
};
struct SimulatedCrash : std::runtime_error {
  SimulatedCrash() : std::runtime_error("simulated crash") {}
};
bool run(const ExperimentConfig& cfg, const fs::path& dir, bool resume, int threads,
         const RunHooks& hooks = {}) {
  auto ev = threads == 0 ? parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial))
                         : parallel::make_openmp_evaluator(trial::make_trial2d_runner(cfg.trial), threads);
  std::atomic<bool> stop{false};
  Progress p;
  p.generation = [&](const GenerationRecord& r, double, double) {
    if (hooks.stop_when && hooks.stop_when(r)) stop = true;
    if (hooks.crash_when && hooks.crash_when(r)) throw SimulatedCrash();
  };
  if (hooks.messages) p.message = [&](const std::string& m) { hooks.messages->push_back(m); };
  return run_experiment(cfg, kSeed, dir.string(), *ev, resume, p, &stop);
}

// The uninterrupted serial run everything else is compared with (run once).
const fs::path& reference_run() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("reference");
    EXPECT_TRUE(run(tiny_config(), d, false, 0));
    return d;
  }();
  return dir;
}

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<int>(it - header.begin());
  }
};
CsvTable csv(const fs::path& p) {
  CsvTable t;
  const auto ls = lines(p);
  if (ls.empty()) return t;
  t.header = fields(ls[0]);
  for (std::size_t k = 1; k < ls.size(); ++k) t.rows.push_back(fields(ls[k]));
  return t;
}

TEST(EvolveRun, FollowsTheStagedPipeline) {
  const fs::path& dir = reference_run();
  const CsvTable g = csv(dir / "generations.csv");
  const int c_stage = g.col("stage"), c_sg = g.col("stage_generation"), c_gen = g.col("generation"),
            c_eval = g.col("evaluations"), c_mc = g.col("mean_connections");
  std::map<std::string, int> rows;
  std::vector<std::string> order;
  for (std::size_t k = 0; k < g.rows.size(); ++k) {
    const auto& r = g.rows[k];
    EXPECT_EQ(std::stoll(r[c_gen]), static_cast<long long>(k));
    EXPECT_EQ(std::stoll(r[c_eval]), 12LL * static_cast<long long>(k + 1));
    EXPECT_EQ(std::stoi(r[c_sg]), rows[r[c_stage]]++);
    if (order.empty() || order.back() != r[c_stage]) order.push_back(r[c_stage]);
    const double mc = std::stod(r[c_mc]);
    if (r[c_stage] == "lpd") {
      EXPECT_EQ(mc, 18);
    }
    if (r[c_stage] == "fil") {
      EXPECT_EQ(mc, 96);
    }
    if (r[c_stage] == "prune") {
      EXPECT_LT(mc, 96);  // one link off each member but the elite
    }
  }
  EXPECT_EQ(order, (std::vector<std::string>{"lpd", "fil", "prune", "post"}));
  EXPECT_EQ(rows["lpd"], 3);
  EXPECT_EQ(rows["fil"], 3);
  EXPECT_GE(rows["prune"], 2);
  EXPECT_LE(rows["prune"], 4);
  EXPECT_EQ(rows["post"], 2);
  EXPECT_EQ(csv(dir / "pruning.csv").rows.size(), static_cast<std::size_t>(rows["prune"]));
  for (const char* st : {"lpd", "fil", "prune", "post"}) {
    EXPECT_EQ(csv(dir / (std::string("final_") + st + ".csv")).rows.size(), 5u) << st;
    const Genotype w = walker::load_genotype((dir / (std::string("best_") + st + ".yaml")).string());
    EXPECT_TRUE(w.mask.has_all_local(L()));
    if (std::string(st) == "lpd") {
      EXPECT_TRUE(w.mask == ConnectionMask::lpd(L()));
    }
    if (std::string(st) == "fil") {
      EXPECT_TRUE(w.mask == ConnectionMask::fil(L()));
    }
  }
  const YAML::Node summary = YAML::LoadFile((dir / "summary.yaml").string());
  EXPECT_EQ(summary["stages"].size(), 4u);
  const YAML::Node ck = YAML::LoadFile((dir / "checkpoint.yaml").string());
  EXPECT_EQ(ck["stage"].as<int>(), 4);
  EXPECT_EQ(ck["generation"].as<long long>(), static_cast<long long>(g.rows.size()));
}

TEST(EvolveRun, SerialAndTwoOpenMpThreadsGiveIdenticalResults) {
  const fs::path dir = fresh_dir("openmp2");
  EXPECT_TRUE(run(tiny_config(), dir, false, 2));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, TrialsOneAtATimeGiveTheSameBytesAsOnSimdLanes) {
  // the reference run batches its trials on SIMD lanes (simd: auto); this one runs them one by one
  // on two threads, as `lrwalk evolve --simd off` does (the run's config stays as it is)
  const fs::path dir = fresh_dir("simd_off");
  const ExperimentConfig cfg = tiny_config();
  trial::TrialConfig one_at_a_time = cfg.trial;
  one_at_a_time.simd = trial::SimdMode::off;
  auto ev = parallel::make_openmp_evaluator(trial::make_trial2d_runner(one_at_a_time), 2);
  std::atomic<bool> stop{false};
  EXPECT_TRUE(run_experiment(cfg, kSeed, dir.string(), *ev, false, Progress{}, &stop));
  expect_same_outputs(reference_run(), dir);
}

// A stage's work_budget (docs/REPRODUCTION.md E8) acts like trial.work_budget for that stage's
// evaluations: the same runs whichever way it is given (but for the resolved config and its hash
// in the checkpoint), and they differ from the reference run without it.
TEST(Experiment, AStageWorkBudgetActsLikeTheTrialOne) {
  const fs::path by_trial = fresh_dir("work_trial"), by_stage = fresh_dir("work_stage");
  ASSERT_TRUE(run(tiny_config({"trial.work_budget=30"}), by_trial, false, 2));
  ExperimentConfig staged = tiny_config();
  for (auto& st : staged.stages) st.work_budget_J = 30.0;
  ASSERT_TRUE(run(staged, by_stage, false, 2));
  auto a = outputs(by_trial), b = outputs(by_stage), ref = outputs(reference_run());
  for (const char* name : {"config.yaml", "checkpoint.yaml"}) {
    a.erase(name);
    b.erase(name);
    ref.erase(name);
  }
  EXPECT_EQ(a, b);
  EXPECT_NE(a.at("generations.csv"), ref.at("generations.csv"));
}

TEST(Experiment, A3dRunRefusesAStageWorkBudget) {
  const std::string cfg = std::string(LRWALK_SOURCE_DIR) + "/configs/paper3d/quick.yaml";
  try {
    (void)load_experiment_config(cfg, {"stages[0].work_budget=100"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("work_budget"), std::string::npos) << e.what();
  }
}

TEST(EvolveRun, StopInTheLpdStageAndAtItsEndThenResumeEqualsUninterrupted) {
  const fs::path dir = fresh_dir("resume_lpd");
  const ExperimentConfig cfg = tiny_config();
  RunHooks first;
  first.stop_when = [](const GenerationRecord& r) { return r.generation == 0; };
  EXPECT_FALSE(run(cfg, dir, false, 1, first));
  EXPECT_EQ(lines(dir / "generations.csv").size(), 2u);
  // stopped at the last generation of a stage: the tournament is held, then the run stops
  RunHooks second;
  second.stop_when = [](const GenerationRecord& r) { return r.stage == "lpd" && r.stage_generation == 2; };
  EXPECT_FALSE(run(cfg, dir, true, 1, second));
  EXPECT_TRUE(fs::exists(dir / "best_lpd.yaml"));
  EXPECT_FALSE(fs::exists(dir / "best_fil.yaml"));
  EXPECT_TRUE(run(cfg, dir, true, 2));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, StopInThePruningStageThenResumeEqualsUninterrupted) {
  const fs::path dir = fresh_dir("resume_prune");
  const ExperimentConfig cfg = tiny_config();
  RunHooks hooks;
  hooks.stop_when = [](const GenerationRecord& r) { return r.stage == "prune" && r.stage_generation == 0; };
  EXPECT_FALSE(run(cfg, dir, false, 1, hooks));
  EXPECT_EQ(csv(dir / "pruning.csv").rows.size(), 1u);
  EXPECT_TRUE(run(cfg, dir, true, 1));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, CrashBetweenCheckpointsInThePruningStageThenResumeEqualsUninterrupted) {
  const fs::path dir = fresh_dir("crash_prune");
  const ExperimentConfig cfg = tiny_config();
  RunHooks hooks;
  hooks.crash_when = [&](const GenerationRecord& r) {
    if (r.stage != "prune" || r.stage_generation != 0) return false;
    // the scenario: this generation's rows are written, its checkpoint is not
    EXPECT_NE((r.generation + 1) % cfg.checkpoint_every, 0);
    return true;
  };
  EXPECT_THROW(run(cfg, dir, false, 1, hooks), SimulatedCrash);
  EXPECT_EQ(csv(dir / "pruning.csv").rows.size(), 1u);
  EXPECT_EQ(YAML::LoadFile((dir / "checkpoint.yaml").string())["generation_rows"].as<long long>() + 1,
            static_cast<long long>(csv(dir / "generations.csv").rows.size()));
  EXPECT_TRUE(run(cfg, dir, true, 2));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, ResumingACompleteRunChangesNothing) {
  const fs::path dir = fresh_dir("complete");
  fs::copy(reference_run(), dir);
  std::vector<std::string> messages;
  RunHooks hooks;
  hooks.messages = &messages;
  EXPECT_TRUE(run(tiny_config(), dir, true, 1, hooks));
  expect_same_outputs(reference_run(), dir);
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

TEST(EvolveRun, CorruptCheckpointIsRefused) {
  const fs::path dir = fresh_dir("corrupt");
  fs::copy(reference_run(), dir);
  const std::string good = read(dir / "checkpoint.yaml");
  // one byte of a weight in the population changed
  std::string bad = good;
  const auto pos = bad.find("walk:", bad.find("population:"));
  ASSERT_NE(pos, std::string::npos);
  const auto digit = bad.find_first_of("123456789", pos);
  bad[digit] = bad[digit] == '9' ? '8' : static_cast<char>(bad[digit] + 1);
  std::ofstream(dir / "checkpoint.yaml") << bad;
  const ExperimentConfig cfg = tiny_config();
  std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;
  EXPECT_EQ(read(dir / "generations.csv"), read(reference_run() / "generations.csv")) << "untouched";
  // cut short (no checksum line)
  std::ofstream(dir / "checkpoint.yaml") << good.substr(0, good.size() / 2);
  msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  // missing
  fs::remove(dir / "checkpoint.yaml");
  msg = input_error_of([&] { run(cfg, dir, true, 1); });
  EXPECT_NE(msg.find("cannot read checkpoint"), std::string::npos) << msg;
}

TEST(EvolveRun, CheckpointOfADifferentConfigIsRefused) {
  const fs::path dir = fresh_dir("other_config");
  fs::copy(reference_run(), dir);
  for (const std::string o : {"stages[3].generations=3", "seed=4", "trial.time_cap=2"}) {
    const ExperimentConfig other = tiny_config({o});
    const std::string msg = input_error_of([&] { run(other, dir, true, 1); });
    EXPECT_NE(msg.find("different config"), std::string::npos) << o << ": " << msg;
  }
  expect_same_outputs(reference_run(), dir);
}

// A copy, named `name`, of a run stopped after generation `stage_generation` of `stage` (each
// made once).
fs::path stopped_run(const std::string& stage, int stage_generation, const std::string& name) {
  static std::map<std::string, fs::path> made;
  const std::string key = stage + "_" + std::to_string(stage_generation);
  if (!made.count(key)) {
    const fs::path d = fresh_dir("stopped_in_" + key);
    RunHooks hooks;
    hooks.stop_when = [&](const GenerationRecord& r) {
      return r.stage == stage && r.stage_generation == stage_generation;
    };
    EXPECT_FALSE(run(tiny_config(), d, false, 1, hooks));
    made[key] = d;
  }
  const fs::path dir = fresh_dir(name);
  fs::copy(made[key], dir);
  return dir;
}
// A run stopped in the fil stage (lpd done: best_lpd.yaml, final_lpd.csv), to be resumed.
fs::path stopped_in_fil(const std::string& name) { return stopped_run("fil", 1, name); }
// A run stopped in the pruning stage after two of its generations (pruning.csv has two rows).
fs::path stopped_in_prune(const std::string& name) { return stopped_run("prune", 1, name); }

// The checkpoint with `edit` applied to its YAML and the checksum made right again (what the
// checksum cannot catch: an edited or foreign checkpoint).
void edit_checkpoint(const fs::path& dir, const std::function<void(YAML::Node&)>& edit) {
  const std::string text = read(dir / "checkpoint.yaml");
  YAML::Node n = YAML::Load(text.substr(0, text.rfind("checksum: ")));
  edit(n);
  YAML::Emitter e;
  e << n;
  const std::string body = std::string(e.c_str()) + "\n";
  std::ofstream(dir / "checkpoint.yaml", std::ios::trunc) << body << "checksum: " << hex(fnv1a(body)) << "\n";
}

TEST(EvolveRun, ACheckpointIsCheckedAgainstTheConfigAfterItsChecksum) {
  const ExperimentConfig cfg = tiny_config();
  struct Case {
    const char* key;
    std::function<void(YAML::Node&)> edit;
  };
  const std::vector<Case> cases = {
      {"stage", [](YAML::Node& n) { n["stage"] = -1; }},
      {"stage", [](YAML::Node& n) { n["stage"] = 9; }},
      {"stage_generation", [](YAML::Node& n) { n["stage_generation"] = -5; }},
      {"generation", [](YAML::Node& n) { n["generation"] = -2; }},
      {"population", [](YAML::Node& n) { n["population"] = YAML::Node(YAML::NodeType::Sequence); }},
      {"population", [](YAML::Node& n) { n["population"].push_back(n["population"][0]); }},
      {"winners", [](YAML::Node& n) { n["winners"] = YAML::Node(YAML::NodeType::Map); }},
      {"winners", [](YAML::Node& n) { n["winners"]["post"] = n["winners"]["lpd"]; }},
      {"elite_generation", [](YAML::Node& n) { n["elite_generation"].push_back(0); }},
  };
  for (const auto& c : cases) {
    const fs::path dir = stopped_in_fil("semantic");
    const std::string before = read(dir / "generations.csv");
    edit_checkpoint(dir, c.edit);
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("checkpoint.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("key '" + std::string(c.key) + "'"), std::string::npos) << c.key << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << msg;
    EXPECT_EQ(read(dir / "generations.csv"), before) << "nothing changed";
  }
  // unedited it resumes to the uninterrupted results
  const fs::path dir = stopped_in_fil("semantic_ok");
  edit_checkpoint(dir, [](YAML::Node&) {});
  EXPECT_TRUE(run(cfg, dir, true, 1));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, ResumeChecksTheRunDirectoryFilesAndRemovesStaleTemporaries) {
  const ExperimentConfig cfg = tiny_config();
  // generations.csv deleted, cut short, or without its header
  for (const std::string how : {"deleted", "short", "header"}) {
    const fs::path dir = stopped_in_fil("files_" + how);
    auto rows = lines(dir / "generations.csv");
    if (how == "deleted") fs::remove(dir / "generations.csv");
    if (how == "short") rows.resize(2);
    if (how == "header") rows.erase(rows.begin());
    if (how != "deleted") {
      std::ofstream out(dir / "generations.csv", std::ios::trunc);
      for (const auto& l : rows) out << l << "\n";
    }
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("generations.csv"), std::string::npos) << how << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << how << ": " << msg;
  }
  // final_lpd.csv deleted, short, or with a bad field
  for (const std::string how : {"deleted", "short", "field"}) {
    const fs::path dir = stopped_in_fil("final_" + how);
    auto rows = lines(dir / "final_lpd.csv");
    if (how == "deleted") fs::remove(dir / "final_lpd.csv");
    if (how == "short") rows.pop_back();
    if (how == "field") rows[2].replace(rows[2].find(',', rows[2].find(',') + 1) + 1, 1, "x");
    if (how != "deleted") {
      std::ofstream out(dir / "final_lpd.csv", std::ios::trunc);
      for (const auto& l : rows) out << l << "\n";
    }
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find("final_lpd.csv"), std::string::npos) << how << ": " << msg;
    if (how == "field") {
      EXPECT_NE(msg.find("final_lpd.csv:3"), std::string::npos) << msg;
    }
  }
  // a temporary file of a process that no longer runs goes; the run resumes as if uninterrupted
  const fs::path dir = stopped_in_fil("stale_tmp");
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = dir / ("checkpoint.yaml.tmp." + std::to_string(dead));
  std::ofstream(stale) << "half a checkpoint";
  EXPECT_TRUE(run(cfg, dir, true, 1));
  EXPECT_FALSE(fs::exists(stale));
  expect_same_outputs(reference_run(), dir);
}

void write_lines(const fs::path& p, const std::vector<std::string>& ls) {
  std::ofstream out(p, std::ios::trunc);
  for (const auto& x : ls) out << x << "\n";
}
// Replaces field `col` of data row `row` (0-based, after the header) of a CSV file.
void edit_csv_field(const fs::path& p, std::size_t row, std::size_t col, const std::string& value) {
  auto ls = lines(p);
  auto c = fields(ls.at(row + 1));
  c.at(col) = value;
  std::string l;
  for (std::size_t k = 0; k < c.size(); ++k) l += (k ? "," : "") + c[k];
  ls[row + 1] = l;
  write_lines(p, ls);
}

TEST(EvolveRun, ResumeChecksEveryRowAndFieldOfTheCsvFilesItReadsBack) {
  const ExperimentConfig cfg = tiny_config();
  struct Case {
    const char* what;
    const char* file;
    const char* where;  // in the message: file:line and the column
    std::function<void(const fs::path&)> edit;
  };
  const std::vector<Case> cases = {
      {"pruning.csv without its header", "pruning.csv", "pruning.csv:1",
       [](const fs::path& d) {
         auto ls = lines(d / "pruning.csv");
         ls.erase(ls.begin());
         write_lines(d / "pruning.csv", ls);
       }},
      {"pruning.csv cut short", "pruning.csv", "rows",
       [](const fs::path& d) {
         auto ls = lines(d / "pruning.csv");
         ls.pop_back();
         write_lines(d / "pruning.csv", ls);
       }},
      {"a pruning row of another generation", "pruning.csv", "pruning.csv:3: key 'generation'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 1, 0, "99"); }},
      {"a pruning row disagreeing with generations.csv", "pruning.csv",
       "pruning.csv:2: key 'elite_connections'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 0, 2, "7"); }},
      {"a bad elite mask", "pruning.csv", "pruning.csv:3: key 'elite_mask'",
       [](const fs::path& d) { edit_csv_field(d / "pruning.csv", 1, 5, "10x1"); }},
      {"a stage that is not the config's", "generations.csv", "generations.csv:3: key 'stage'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 1, 1, "walk"); }},
      {"a fitness that is no number", "generations.csv", "generations.csv:4: key 'mean_fitness'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 2, 4, "1.5.2"); }},
      {"generations out of order", "generations.csv", "generations.csv:5: key 'generation'",
       [](const fs::path& d) { edit_csv_field(d / "generations.csv", 3, 0, "1"); }},
      {"an unknown end reason", "final_lpd.csv", "final_lpd.csv:4: key 'end_reason'",
       [](const fs::path& d) { edit_csv_field(d / "final_lpd.csv", 2, 4, "tired"); }},
      {"a final trial of another seed", "final_lpd.csv", "final_lpd.csv:2: key 'seed'",
       [](const fs::path& d) { edit_csv_field(d / "final_lpd.csv", 0, 1, "4"); }},
      {"a final row too many", "final_lpd.csv", "rows",
       [](const fs::path& d) {
         const auto ls = lines(d / "final_lpd.csv");
         std::ofstream(d / "final_lpd.csv", std::ios::app) << ls.back() << "\n";
       }},
  };
  for (const auto& c : cases) {
    const fs::path dir = stopped_in_prune("csv_fields");
    c.edit(dir);
    const std::string gens = read(dir / "generations.csv"), prune = read(dir / "pruning.csv");
    const std::string msg = input_error_of([&] { run(cfg, dir, true, 1); });
    EXPECT_NE(msg.find(c.file), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.where), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find("refusing to resume"), std::string::npos) << c.what << ": " << msg;
    EXPECT_EQ(read(dir / "generations.csv"), gens) << c.what << ": nothing changed";
    EXPECT_EQ(read(dir / "pruning.csv"), prune) << c.what << ": nothing changed";
  }
  // unedited, with the rows of a generation after the checkpoint, it resumes as if uninterrupted
  const fs::path dir = stopped_in_prune("csv_ok");
  std::ofstream(dir / "pruning.csv", std::ios::app) << "99,half a ro";
  EXPECT_TRUE(run(cfg, dir, true, 1));
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveRun, TheRunSeedIsCheckpointDataAndCheckpointsWithoutItStillResume) {
  const ExperimentConfig cfg = tiny_config();
  const fs::path dir = stopped_in_fil("seed_in_checkpoint");
  EXPECT_EQ(YAML::LoadFile((dir / "checkpoint.yaml").string())["run_seed"].as<std::uint64_t>(), kSeed);
  EXPECT_EQ(RunDirectory(dir).run_seed(), kSeed);
  // a checkpoint of an earlier build has no run_seed: config.yaml's first line names it
  const fs::path old = stopped_in_fil("seed_in_config");
  edit_checkpoint(old, [](YAML::Node& n) { n.remove("run_seed"); });
  EXPECT_EQ(RunDirectory(old).run_seed(), kSeed);
  EXPECT_TRUE(run(cfg, old, true, 1));
  expect_same_outputs(reference_run(), old);
  // a checkpoint and a config.yaml that disagree, or a run resumed with another seed, are refused
  const fs::path other = stopped_in_fil("seed_other");
  edit_checkpoint(other, [](YAML::Node& n) { n["run_seed"] = 99; });
  std::string msg = input_error_of([&] { (void)RunDirectory(other).run_seed(); });
  EXPECT_NE(msg.find("config.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(99)"), std::string::npos) << msg;
  msg = input_error_of([&] { run(cfg, other, true, 1); });
  EXPECT_NE(msg.find("checkpoint.yaml: key 'run_seed'"), std::string::npos) << msg;
  // without either, nothing names the seed
  const fs::path none = stopped_in_fil("seed_none");
  edit_checkpoint(none, [](YAML::Node& n) { n.remove("run_seed"); });
  auto ls = lines(none / "config.yaml");
  ls[0] = "# resolved config";
  write_lines(none / "config.yaml", ls);
  msg = input_error_of([&] { (void)RunDirectory(none).run_seed(); });
  EXPECT_NE(msg.find("config.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run seed N"), std::string::npos) << msg;
}

// The lead's committed run directories (docs/results/) were written by earlier builds: a copy of
// each reads back, checks and cuts back to its checkpoint without a byte changed (its rows up to
// the checkpoint are all there is).
TEST(EvolveRun, TheCommittedRunDirectoriesReadBackUnchanged) {
  int checked = 0;
  for (const auto& [run_name, run_seed] : {std::pair{"paper2d/seed1", 1}, std::pair{"paper2d/seed2", 2},
                                           std::pair{"paper2d/seed3", 3}, std::pair{"fil_both/seed2", 2}}) {
    const fs::path src = fs::path(LRWALK_SOURCE_DIR) / "docs/results" / run_name;
    if (!fs::exists(src / "checkpoint.yaml")) continue;
    const fs::path dir = fresh_dir("committed_" + std::to_string(checked));
    fs::copy(src, dir);
    const RunDirectory d(dir);
    const ExperimentConfig cfg = d.load_config();
    const std::uint64_t seed = d.run_seed();
    EXPECT_EQ(seed, static_cast<std::uint64_t>(run_seed)) << run_name;
    const auto [s, hashes] = d.read_checkpoint(cfg, write_config(cfg), seed);
    EXPECT_FALSE(s.run_seed.has_value()) << "written before the seed was checkpoint data";
    // cut back to the checkpoint: the rows it counts stay byte for byte
    auto gens = lines(dir / "generations.csv");
    gens.resize(static_cast<std::size_t>(s.generation_rows) + 1);
    d.cut_back_to(s, cfg);
    EXPECT_EQ(lines(dir / "generations.csv"), gens) << run_name;
    EXPECT_EQ(read(dir / "pruning.csv"), read(src / "pruning.csv")) << run_name;
    for (int k = 0; k < s.stage; ++k) {
      const StageConfig& st = cfg.stages[static_cast<std::size_t>(k)];
      const auto finals = d.read_final(st.name, st.tournament.final_terrains, seed);
      ASSERT_EQ(static_cast<int>(finals.size()), st.tournament.final_terrains);
      // read back, they give the summary's figures
      const YAML::Node sum = YAML::LoadFile((dir / "summary.yaml").string())["stages"][st.name];
      EXPECT_EQ(format_double(trial::summarise(finals).fitness_m.mean),
                sum["fitness_m"]["mean"].as<std::string>()) << run_name;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no committed run directory under docs/results";
}

// The distinct elites of the last stage, from the final checkpoint, by generation.
std::map<long long, Genotype> last_stage_elites(const fs::path& dir) {
  const YAML::Node ck = YAML::LoadFile((dir / "checkpoint.yaml").string());
  std::map<long long, Genotype> m;
  for (std::size_t k = 0; k < ck["elites"].size(); ++k)
    m.emplace(ck["elite_generation"][k].as<long long>(),
              walker::parse_genotype(ck["elites"][k].as<std::string>(), "checkpoint elite"));
  return m;
}

TEST(EvolveRun, TournamentWinnerIsTheCandidateWithTheBestMean) {
  const fs::path& dir = reference_run();
  const ExperimentConfig cfg = tiny_config();
  auto ev = parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial));
  // the mean of a genotype on the tournament terrains of a stage
  const auto tournament_mean = [&](const Genotype& g, int stage) {
    const StageConfig& st = cfg.stages[stage];
    std::vector<trial::EvalTask> tasks;
    for (int j = 0; j < st.tournament.terrains; ++j)
      tasks.push_back({&g,
                       {kSeed, static_cast<std::uint64_t>(stage), static_cast<std::uint64_t>(j),
                        static_cast<std::uint64_t>(trial::TerrainKind::tournament)},
                       st.torque_budget_Nms});
    std::vector<trial::TrialOutcome> out(tasks.size());
    ev->evaluate(tasks, out);
    return trial::summarise(out).fitness_m.mean;
  };
  const YAML::Node summary = YAML::LoadFile((dir / "summary.yaml").string());
  for (int s = 0; s < 4; ++s) {
    const std::string name = cfg.stages[s].name;
    const CsvTable t = csv(dir / ("tournament_" + name + ".csv"));
    ASSERT_FALSE(t.rows.empty()) << name;
    EXPECT_LE(t.rows.size(), static_cast<std::size_t>(cfg.stages[s].tournament.elites));
    const int c_mean = t.col("mean_fitness_m");
    double best = -1e300;
    for (const auto& r : t.rows) best = std::max(best, std::stod(r[c_mean]));
    const Genotype winner = walker::load_genotype((dir / ("best_" + name + ".yaml")).string());
    EXPECT_EQ(tournament_mean(winner, s), best) << name;
    EXPECT_EQ(summary["stages"][name]["tournament_mean_fitness_m"].as<double>(), best) << name;
    // the winner on the final terrains is what final_<stage>.csv holds
    std::vector<trial::EvalTask> ft;
    for (int j = 0; j < 5; ++j)
      ft.push_back({&winner,
                    {kSeed, static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(j),
                     static_cast<std::uint64_t>(trial::TerrainKind::final)},
                    cfg.stages[s].torque_budget_Nms});
    std::vector<trial::TrialOutcome> fo(ft.size());
    ev->evaluate(ft, fo);
    const CsvTable f = csv(dir / ("final_" + name + ".csv"));
    for (int j = 0; j < 5; ++j) EXPECT_EQ(std::stod(f.rows[j][f.col("fitness_m")]), fo[j].fitness_m);
  }
  // the last stage's candidates are in the final checkpoint: every row is a distinct elite of
  // its generation with the mean it gets, and the winner is the row with the max mean
  const auto elites = last_stage_elites(dir);
  const CsvTable t = csv(dir / "tournament_post.csv");
  const int c_gen = t.col("generation"), c_mean = t.col("mean_fitness_m");
  std::set<std::string> seen;
  double best = -1e300;
  std::string best_text;
  for (const auto& r : t.rows) {
    const Genotype& cand = elites.at(std::stoll(r[c_gen]));
    EXPECT_TRUE(seen.insert(text(cand)).second) << "candidates are distinct";
    const double mean = tournament_mean(cand, 3);
    EXPECT_EQ(mean, std::stod(r[c_mean]));
    if (mean > best) best = mean, best_text = text(cand);
  }
  EXPECT_EQ(read(dir / "best_post.yaml"), best_text);
}

// ---- the pipeline's wiring, against the public operators ---------------------------------------

// A stand-in for the trials: fitness is a fixed function of the genotype and the terrain key, so
// the run's choices can be recomputed; every call is recorded.
class RecordingEvaluator final : public parallel::Evaluator {
 public:
  struct Call {
    std::vector<trial::EvalTask> tasks;  // genotype pointers are not kept
    std::vector<Genotype> genotypes;
    std::vector<double> fitness;
  };
  // fitness of evolution trials by run generation (drives the pruning stop rule)
  std::function<double(long long generation)> base = [](long long) { return 10.0; };
  std::vector<Call> calls;

  static double jitter(const Genotype& g, std::uint64_t salt) {
    const std::size_t h = std::hash<std::string>{}(text(g)) ^ (salt * 0x9e3779b97f4a7c15ULL);
    return static_cast<double>(h % 1000003) / 1000003.0;
  }
  void evaluate(std::span<const trial::EvalTask> tasks,
                std::span<trial::TrialOutcome> out) override {
    Call c;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      c.tasks.push_back(tasks[i]);
      c.genotypes.push_back(*tasks[i].genotype);
      trial::TrialOutcome o;
      const auto kind = static_cast<trial::TerrainKind>(tasks[i].terrain_key[3]);
      o.fitness_m = kind == trial::TerrainKind::evolution
                        ? base(static_cast<long long>(tasks[i].terrain_key[1])) +
                              1e-3 * jitter(*tasks[i].genotype, 0)
                        : jitter(*tasks[i].genotype, tasks[i].terrain_key[2] + 1);
      o.reason = trial::EndReason::budget;
      c.fitness.push_back(o.fitness_m);
      out[i] = o;
    }
    trials_ += static_cast<long long>(tasks.size());
    calls.push_back(std::move(c));
  }
};

TEST(EvolveRun, BootstrapLearningRateStartsEveryMemberAtThatAlpha) {
  // stage 1 (fil) bootstraps on the LPD winner; with bootstrap_learning_rate every member of its
  // first generation has that alpha in every network, whatever the winner had self-adapted to
  const ExperimentConfig cfg = tiny_config({"stages[1].bootstrap_learning_rate=0.7"});
  ASSERT_EQ(cfg.stages[1].init, StageInit::bootstrap);
  const fs::path dir = fresh_dir("bootstrap_alpha");
  RecordingEvaluator ev;
  ev.base = [](long long g) { return 10.0 + static_cast<double>(g); };
  Progress p;
  ASSERT_TRUE(run_experiment(cfg, kSeed, dir.string(), ev, false, p));
  const int first_fil = cfg.stages[0].generations;
  const auto& fil0 = ev.calls.at(static_cast<std::size_t>(first_fil) + 2).genotypes;  // + tournament, final
  ASSERT_FALSE(fil0.empty());
  for (const auto& g : fil0)
    for (double a : g.learning_rate) EXPECT_EQ(a, 0.7);
  const auto& lpd_last = ev.calls.at(static_cast<std::size_t>(first_fil) - 1).genotypes;
  EXPECT_TRUE(std::any_of(lpd_last.begin(), lpd_last.end(),
                          [](const Genotype& g) { return g.learning_rate[0] != 0.7; }));
}

TEST(EvolveRun, EveryGenerationIsMadeByThePapersOperators) {
  const ExperimentConfig cfg = tiny_config();
  const fs::path dir = fresh_dir("wiring");
  RecordingEvaluator ev;
  // elite fitness by run generation. The reference is the median of the last 2 FIL elites,
  // median(20, 10) = 15 (the last 3 would give 20); the median of the 2 most recent pruning elites
  // is 14 >= 0.9 * 15 after pruning generation 1, and 12 < 13.5 after generation 2: pruning stops
  // there, one generation before its maximum of 4
  ev.base = [](long long g) {
    const double f[] = {10, 10, 10, 30, 20, 10, 16, 12};
    return g < 8 ? f[g] : 12.0;
  };
  std::vector<std::string> messages;
  Progress p;
  p.message = [&](const std::string& m) { messages.push_back(m); };
  ASSERT_TRUE(run_experiment(cfg, kSeed, dir.string(), ev, false, p));

  // stages of the run generations, from generations.csv
  const CsvTable g = csv(dir / "generations.csv");
  std::vector<int> stage_of;
  std::vector<int> stage_gen;
  for (const auto& r : g.rows) {
    int s = 0;
    while (cfg.stages[s].name != r[g.col("stage")]) ++s;
    stage_of.push_back(s);
    stage_gen.push_back(std::stoi(r[g.col("stage_generation")]));
  }
  EXPECT_EQ(stage_of, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3})) << "pruning stops early";
  EXPECT_TRUE(std::any_of(messages.begin(), messages.end(),
                          [](const std::string& m) { return m.find("pruning stopped") != std::string::npos; }));

  // split the calls: each generation is one call of evolution trials; each stage ends with a
  // tournament call and a final-terrains call
  std::vector<const RecordingEvaluator::Call*> gens, tourn, finals;
  for (const auto& c : ev.calls) {
    const auto kind = static_cast<trial::TerrainKind>(c.tasks[0].terrain_key[3]);
    for (const auto& t : c.tasks) ASSERT_EQ(t.terrain_key[3], c.tasks[0].terrain_key[3]);
    (kind == trial::TerrainKind::evolution ? gens
     : kind == trial::TerrainKind::tournament ? tourn : finals).push_back(&c);
  }
  ASSERT_EQ(gens.size(), stage_of.size());
  ASSERT_EQ(tourn.size(), 4u);
  ASSERT_EQ(finals.size(), 4u);

  // a fresh terrain for every evaluation of the evolution, one per (generation, member)
  std::set<std::array<std::uint64_t, 4>> keys;
  for (std::size_t k = 0; k < gens.size(); ++k) {
    ASSERT_EQ(gens[k]->tasks.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) {
      const auto& t = gens[k]->tasks[i];
      EXPECT_EQ(t.terrain_key, (std::array<std::uint64_t, 4>{kSeed, k, i, 0}));
      EXPECT_EQ(t.torque_budget_Nms, cfg.stages[stage_of[k]].torque_budget_Nms);
      keys.insert(t.terrain_key);
    }
  }
  EXPECT_EQ(keys.size(), 12 * gens.size());

  // the winners, as written
  std::vector<Genotype> winners;
  for (const auto& st : cfg.stages)
    winners.push_back(walker::load_genotype((dir / ("best_" + st.name + ".yaml")).string()));

  // generation 0: the PD-initialised LPD population
  const auto pd = pd_lpd_population(L(), cfg.pd_population, 12, kSeed);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(text(gens[0]->genotypes[i]), text(pd[i])) << "member " << i;
  // every later generation from the previous one
  for (std::size_t k = 1; k < gens.size(); ++k) {
    const int s = stage_of[k];
    const StageConfig& st = cfg.stages[s];
    std::vector<Genotype> expected;
    if (s != stage_of[k - 1] && st.init == StageInit::bootstrap) {
      expected = bootstrap_population(winners[s - 1], control::mask_by_name(st.mask, L()), st.mask,
                                      st.bootstrap_sigma, 12, kSeed, static_cast<std::uint64_t>(s), false);
    } else {
      // bred by the strategy of the stage that evaluated generation k - 1 (carried across stages)
      expected = next_generation(gens[k - 1]->genotypes, gens[k - 1]->fitness,
                                 cfg.stages[stage_of[k - 1]].strategy, kSeed, k - 1);
      if (st.prune && stage_gen[k] % st.prune->every == 0)
        for (std::size_t i = 1; i < 12; ++i) {  // all but the elite
          const int before = expected[i].mask.count_nonlocal(L());
          Rng rng(StreamPurpose::pruning, {kSeed, k, i});
          EXPECT_TRUE(prune_one(expected[i], rng));
          EXPECT_EQ(expected[i].mask.count_nonlocal(L()), before - 1);
        }
    }
    for (int i = 0; i < 12; ++i)
      EXPECT_EQ(text(gens[k]->genotypes[i]), text(expected[i])) << "generation " << k << " member " << i;
    if (st.prune) {
      const auto elite = static_cast<std::size_t>(rank_by_fitness(gens[k - 1]->fitness)[0]);
      EXPECT_EQ(text(gens[k]->genotypes[0]), text(gens[k - 1]->genotypes[elite]))
          << "the elite is never pruned";
    }
  }

  // tournaments: the distinct elites of the stage's last generations, all on the same new terrains;
  // the winner has the best mean; then the winner alone on the final terrains
  for (int s = 0; s < 4; ++s) {
    const StageConfig& st = cfg.stages[s];
    std::vector<std::size_t> stage_gens;
    for (std::size_t k = 0; k < gens.size(); ++k)
      if (stage_of[k] == s) stage_gens.push_back(k);
    std::vector<std::string> candidates;
    const std::size_t first = stage_gens.size() > static_cast<std::size_t>(st.tournament.elites)
                                  ? stage_gens.size() - static_cast<std::size_t>(st.tournament.elites) : 0;
    for (std::size_t q = first; q < stage_gens.size(); ++q) {
      const auto* c = gens[stage_gens[q]];
      const std::string e = text(c->genotypes[static_cast<std::size_t>(rank_by_fitness(c->fitness)[0])]);
      if (std::find(candidates.begin(), candidates.end(), e) == candidates.end()) candidates.push_back(e);
    }
    const auto& tc = *tourn[s];
    const int nt = st.tournament.terrains;
    ASSERT_EQ(tc.tasks.size(), candidates.size() * nt) << st.name;
    double best = -1e300;
    std::string best_text;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      double sum = 0;
      for (int j = 0; j < nt; ++j) {
        const std::size_t k = c * nt + j;
        EXPECT_EQ(text(tc.genotypes[k]), candidates[c]);
        EXPECT_EQ(tc.tasks[k].terrain_key,
                  (std::array<std::uint64_t, 4>{kSeed, static_cast<std::uint64_t>(s),
                                                static_cast<std::uint64_t>(j), 1}));
        sum += tc.fitness[k];
      }
      if (sum / nt > best) best = sum / nt, best_text = candidates[c];
    }
    EXPECT_EQ(text(winners[s]), best_text) << st.name;
    const auto& fc = *finals[s];
    ASSERT_EQ(fc.tasks.size(), 5u);
    for (std::size_t j = 0; j < 5; ++j) {
      EXPECT_EQ(text(fc.genotypes[j]), best_text);
      EXPECT_EQ(fc.tasks[j].terrain_key,
                (std::array<std::uint64_t, 4>{kSeed, static_cast<std::uint64_t>(s), j, 2}));
    }
  }
}

// ---- the CLI ------------------------------------------------------------------------------------

struct CliResult {
  int exit_code;
  std::string output;
};
CliResult lrwalk_cli(const std::string& args) {
  const std::string out = (scratch() / "cli_output.txt").string();
  const std::string cmd = std::string(LRWALK_BINARY) + " " + args + " > " + out + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out)};
}

TEST(EvolveCli, WritesTheRunDirectoryAndRefusesToOverwriteIt) {
  const fs::path dir = fresh_dir("cli_run");
  auto r = lrwalk_cli("evolve " + tiny_path() + " --out " + dir.string() + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("summary.yaml"), std::string::npos) << r.output;
  // the same results as the library run with the config's seed
  expect_same_outputs(reference_run(), dir);

  r = lrwalk_cli("evolve " + tiny_path() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  expect_same_outputs(reference_run(), dir);

  // resuming the finished run does nothing and succeeds
  r = lrwalk_cli("evolve --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);

  r = lrwalk_cli("evolve " + tiny_path() + " --out " + dir.string() + " --force --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);
}

TEST(EvolveCli, ABadConfigKeyIsExitCode2WithFileAndLine) {
  std::string cfg = kTinyConfig;
  const std::string needle = "strategy: {population: 12, sigma: 0.005}";
  const auto pos = cfg.find(needle);  // the fil stage's strategy
  ASSERT_NE(pos, std::string::npos);
  cfg.replace(pos, needle.size(), "strategy: {population: 12, sigmaa: 0.005}");
  const int line = 1 + static_cast<int>(std::count(cfg.begin(), cfg.begin() + static_cast<long>(pos), '\n'));
  const fs::path bad = scratch() / "bad_key.yaml";
  std::ofstream(bad) << cfg;
  const fs::path dir = fresh_dir("cli_bad");
  const auto r = lrwalk_cli("evolve " + bad.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":" + std::to_string(line)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sigmaa"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "checkpoint.yaml"));
  // and through --set
  const auto s = lrwalk_cli("evolve " + tiny_path() + " --set 'stages[1].strategy.sigmaa=1' --out " + dir.string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
}

TEST(EvolveCli, ResumeTakesOnlyTheThreadsOverrideAndSaysWhenThereIsNoCheckpoint) {
  const fs::path dir = stopped_in_fil("cli_resume_set");
  auto r = lrwalk_cli("evolve --resume " + dir.string() + " --set seed=4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set seed=4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("only threads"), std::string::npos) << r.output;
  r = lrwalk_cli("evolve --resume " + dir.string() + " --set threads=-3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = lrwalk_cli("evolve --resume " + dir.string() + " --set threads=2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(reference_run(), dir);
  // killed before the first checkpoint
  fs::remove(dir / "checkpoint.yaml");
  r = lrwalk_cli("evolve --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("before its first checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
}

TEST(EvolveCli, BadOptionsAndOutputPathsAreExitCode2NamingThem) {
  const fs::path file = scratch() / "a_file";
  std::ofstream(file) << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"evolve " + tiny_path() + " -j -4", "--threads"},
      {"evolve " + tiny_path() + " --out " + (file / "run").string(), "a_file"},
      {"evolve " + scratch().string(), "config"},
      {"tournament " + reference_run().string() + " --tournament-terrains 0", "--tournament-terrains"},
      {"tournament " + reference_run().string() + " --tournament-terrains 2000000000", "--tournament-terrains"},
      {"tournament " + reference_run().string() + " --terrains -1", "--terrains"},
      {"tournament " + reference_run().string() + " --seed -1", "--seed"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = lrwalk_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace lrwalk::evolve
