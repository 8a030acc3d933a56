// Batched 2D trials (trial/batch_trial.hpp) against the scalar trial: on random genotypes (a
// shipped walker with noise: some walk, some fall at once, some slip or stall) on random terrains,
// every outcome equals run_trial's bit for bit, for every compiled SIMD target and lane count and
// with two threads' batches sharing one queue of trials;
// the 2D runner and the evaluators give the same outcomes with simd auto and off, on 1 and 2
// threads; and the config key takes only auto and off.
#include "lrwalk/trial/batch_trial.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <bit>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "temp_dir.hpp"

#include "lrwalk/walker/walker.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk_binary.hpp"

namespace lrwalk::trial {
namespace {

const std::string kRoot = LRWALK_SOURCE_DIR;

// n genotypes around a shipped LPD walker: noise of growing size on every unmasked weight
std::vector<control::Genotype> random_genotypes(int n) {
  const control::Genotype base =
      walker::load_genotype(kRoot + "/configs/genotypes/paper2d/lpd_seed2.yaml");
  Rng rng(StreamPurpose::test, {12, 3});
  std::vector<control::Genotype> out;
  for (int i = 0; i < n; ++i) {
    control::Genotype g = base;
    const double sd = 0.02 * (i % 6);  // 0: the walker itself
    for (Eigen::Index r = 0; r < g.w_walk.rows(); ++r)
      for (Eigen::Index c = 0; c < g.w_walk.cols(); ++c) {
        g.w_walk(r, c) += sd * rng.normal();
        g.w_init(r, c) += sd * rng.normal();
      }
    g.apply_mask();
    out.push_back(std::move(g));
  }
  return out;
}

void expect_same(const TrialOutcome& a, const TrialOutcome& b, const std::string& where) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  EXPECT_EQ(a.reason, b.reason) << where;
  EXPECT_EQ(bits(a.fitness_m), bits(b.fitness_m)) << where;
  EXPECT_EQ(bits(a.sim_time_s), bits(b.sim_time_s)) << where;
  EXPECT_EQ(bits(a.torque_cost_Nms), bits(b.torque_cost_Nms)) << where;
  EXPECT_EQ(bits(a.positive_work_J), bits(b.positive_work_J)) << where;
  EXPECT_EQ(a.heel_strikes, b.heel_strikes) << where;
  EXPECT_EQ(trials_csv_row(0, 0, a), trials_csv_row(0, 0, b)) << where;
}

// every trial of the random genotypes under cfg, batched on every target and lane count and from
// two threads' shared queue, against run_trial one by one
void expect_batched_trials_are_run_trials(const TrialConfig& cfg) {
  const model2d::Model2d model = model2d::make_model(cfg.model);
  const terrain::Terrain2dParams params = trial_terrain_params(cfg);
  const std::vector<control::Genotype> genotypes = random_genotypes(19);
  // the reference: run_trial one by one
  std::vector<TrialOutcome> expected;
  std::array<int, kNumEndReasons> reasons{};
  for (std::size_t i = 0; i < genotypes.size(); ++i) {
    const control::LinearReactiveController c(genotypes[i]);
    expected.push_back(run_trial(model, c, trial_terrain(params, 9, static_cast<int>(i)), cfg));
    ++reasons[static_cast<std::size_t>(expected.back().reason)];
  }
  // the scenario has walkers that spend their budget and walkers that fall
  EXPECT_GT(reasons[static_cast<std::size_t>(EndReason::budget)], 0);
  EXPECT_GT(genotypes.size() - reasons[static_cast<std::size_t>(EndReason::budget)], 3u);
  const TrialSource source = [&](std::size_t i, TrialSetup& s) {
    s.ground = trial_terrain(params, 9, static_cast<int>(i));
    s.controller.emplace(genotypes[i]);
    s.config = cfg;
  };
  for (const core::SimdTarget& t : core::supported_simd_targets()) {
    for (const std::size_t lanes : {std::size_t{3}, t.lanes}) {
      std::vector<TrialOutcome> out(genotypes.size());
      run_trials_batched(t, lanes, model, cfg, source, out);
      for (std::size_t i = 0; i < out.size(); ++i)
        expect_same(expected[i], out[i],
                    core::describe(t) + ", " + std::to_string(lanes) + " lanes, trial " + std::to_string(i));
    }
    // two threads' batches taking the trials from one shared queue (TrialRunner::run_shared)
    std::vector<TrialOutcome> out(genotypes.size());
    std::atomic<std::size_t> next{0};
    std::thread other([&] { run_trials_batched(t, t.lanes, model, cfg, source, out, next); });
    run_trials_batched(t, t.lanes, model, cfg, source, out, next);
    other.join();
    for (std::size_t i = 0; i < out.size(); ++i)
      expect_same(expected[i], out[i], core::describe(t) + ", two shared queues, trial " + std::to_string(i));
  }
}

// A trial config of short trials of very different lengths, with one of the keys that change
// what the lanes compute set away from its default (or none: the defaults)
struct ConfigVariant {
  const char* name;
  void (*set)(TrialConfig&);
};

class BatchTrialVariant : public ::testing::TestWithParam<ConfigVariant> {};

TEST_P(BatchTrialVariant, EveryTrialGetsRunTrialsBitsOnEveryTargetAndLaneCount) {
  TrialConfig cfg;
  cfg.torque_budget_Nms = 600;
  cfg.time_cap_s = 4.0;
  GetParam().set(cfg);
  expect_batched_trials_are_run_trials(cfg);
}

INSTANTIATE_TEST_SUITE_P(
    BatchTrial, BatchTrialVariant,
    ::testing::Values(
        ConfigVariant{"Defaults", [](TrialConfig&) {}},
        // the limits' torques in the accounting come from the lanes' own states
        ConfigVariant{"CountLimitTorques", [](TrialConfig& c) { c.count_limit_torques = true; }},
        // the limits' damper on approach only runs in the lanes as in the scalar step
        ConfigVariant{"ApproachOnlyLimitDamping",
                      [](TrialConfig& c) {
                        for (auto* lim : {&c.model.hip_limit, &c.model.knee_limit,
                                          &c.model.ankle_limit})
                          lim->damping = model2d::LimitDamping::approach;
                      }},
        // the contact damper that may pull runs in the lanes as in the scalar step
        ConfigVariant{"PushPullContactDamper",
                      [](TrialConfig& c) {
                        c.model.contact.damper = model2d::ContactDamper::push_pull;
                      }},
        // the torque cost of the network outputs reads each lane's roles
        ConfigVariant{"NetworkOutputTorqueCost",
                      [](TrialConfig& c) { c.torque_cost = TorqueCost::network_outputs; }},
        // the motors and the limits paid apart, from each lane's state
        ConfigVariant{"MotorsAndLimitsTorqueCost",
                      [](TrialConfig& c) { c.torque_cost = TorqueCost::motors_and_limits; }},
        // the previous stance leg keeps its role in double stance, lane by lane
        ConfigVariant{"PreviousStanceInDoubleStance",
                      [](TrialConfig& c) {
                        c.double_stance_roles = control::DoubleStanceRule::previous;
                      }}),
    [](const ::testing::TestParamInfo<ConfigVariant>& variant) {
      return std::string(variant.param.name);
    });

TEST(BatchTrial, RunnerAndEvaluatorsGiveTheSameOutcomesWithSimdAutoAndOff) {
  TrialConfig on;
  on.time_cap_s = 5.0;
  TrialConfig off = on;
  off.simd = SimdMode::off;
  const std::vector<control::Genotype> genotypes = random_genotypes(12);
  std::vector<trial::EvalTask> tasks;
  for (std::size_t i = 0; i < 30; ++i) {
    trial::EvalTask t;
    t.genotype = &genotypes[i % genotypes.size()];
    t.terrain_key = {5, 1, i, 0};
    t.torque_budget_Nms = i % 3 == 0 ? 400.0 : 1000.0;
    t.roughness = 1.0 + 0.5 * static_cast<double>(i % 2);
    tasks.push_back(t);
  }
  const auto runner_on = trial::make_trial2d_runner(on);
  const auto runner_off = trial::make_trial2d_runner(off);
  EXPECT_EQ(runner_off->kernel(), "scalar");
  EXPECT_EQ(runner_on->kernel(), core::describe(core::best_simd_target()));
  std::vector<TrialOutcome> reference(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) reference[i] = runner_off->run(tasks[i]);
  for (const auto& runner : {runner_on, runner_off})
    for (const int threads : {1, 2}) {
      std::vector<TrialOutcome> out(tasks.size());
      parallel::make_openmp_evaluator(runner, threads)->evaluate(tasks, out);
      for (std::size_t i = 0; i < out.size(); ++i)
        expect_same(reference[i], out[i],
                    runner->kernel() + ", " + std::to_string(threads) + " threads, task " + std::to_string(i));
    }
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(BatchTrial, EvalCsvIsByteIdenticalWithSimdAutoAndOffAndSaysWhichKernelRan) {
  const test_util::TempDir dir("lrwalk_batch_trial", "eval");
  const std::string base = "eval " + std::string(kRoot) +
                           "/configs/genotypes/paper2d/lpd_seed3.yaml -n 20 --seed 6 --set time_cap=8 -j 2 ";
  const auto run = [&](const std::string& simd, const std::string& name) {
    const auto r = test_util::run_lrwalk(base + simd + " -o " + (dir.path() / (name + ".csv")).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  const std::string log_auto = run("", "auto");
  const std::string log_off = run("--simd off", "off");
  const std::string csv = file_text(dir.path() / "auto.csv");
  EXPECT_GT(csv.size(), 200u);
  EXPECT_EQ(csv, file_text(dir.path() / "off.csv"));
  EXPECT_NE(log_auto.find("trials on " + core::describe(core::best_simd_target())), std::string::npos) << log_auto;
  EXPECT_NE(log_off.find("trials on scalar"), std::string::npos) << log_off;
  EXPECT_EQ(test_util::run_lrwalk(base + "--simd fast -o " + (dir.path() / "bad.csv").string()).exit_code, 2);
}

TEST(BatchTrial, SimdTakesAutoOrOffAndNothingElse) {
  EXPECT_EQ(load_trial_config("", {"simd=off"}).simd, SimdMode::off);
  EXPECT_EQ(load_trial_config("", {}).simd, SimdMode::auto_select);
  try {
    load_trial_config("", {"simd=avx512"});
    ADD_FAILURE() << "simd=avx512 accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simd"), std::string::npos) << m;
    EXPECT_NE(m.find("off"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace lrwalk::trial
