// The staged pipeline end to end (evolve/experiment): the files of a run, thread-count and
// SIMD independence, stage work budgets, stop / crash and resume equal to an uninterrupted run,
// and the wiring of every generation against the public operators.
#include <gtest/gtest.h>

#include "evolve_fixtures.hpp"
#include "lrwalk/core/stats.hpp"

namespace lrwalk::evolve {
namespace {

using namespace lrwalk::evolve::test;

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

// The restart rule (StageConfig::restart, docs/REPRODUCTION.md E18).
ExperimentConfig restarting_config(const std::string& min_fitness) {
  return tiny_config({"stages[0].generations=4", "stages[0].restart.after=1",
                      "stages[0].restart.min_fitness=" + min_fitness, "stages[0].restart.max=2"});
}

TEST(Experiment, ARestartThatIsNotDueChangesNothing) {
  // every generation's best walks further than 1 mm: no restart, the run of the plain config
  const fs::path with = fresh_dir("restart_not_due"), without = fresh_dir("restart_plain");
  ASSERT_TRUE(run(restarting_config("0.001"), with, false, 2));
  ASSERT_TRUE(run(tiny_config({"stages[0].generations=4"}), without, false, 2));
  auto a = outputs(with), b = outputs(without);
  for (const char* name : {"config.yaml", "checkpoint.yaml"}) {
    EXPECT_NE(a.at(name), b.at(name));  // the restart key, and the config hash
    a.erase(name);
    b.erase(name);
  }
  EXPECT_EQ(a, b);
}

TEST(Experiment, AStageThatDoesNotWalkBeginsAgainFromANewPopulation) {
  // no walker reaches 1 km: after its first generation the stage begins again, twice, then runs
  // its 4 generations; the run's generations go on
  const fs::path dir = fresh_dir("restart_due");
  std::vector<std::string> messages;
  RunHooks hooks;
  hooks.messages = &messages;
  ASSERT_TRUE(run(restarting_config("1000"), dir, false, 2, hooks));
  const CsvTable g = csv(dir / "generations.csv");
  std::vector<int> lpd_stage_gens;
  std::vector<std::string> lpd_best;
  for (std::size_t k = 0; k < g.rows.size(); ++k) {
    EXPECT_EQ(std::stoll(g.rows[k][g.col("generation")]), static_cast<long long>(k));
    if (g.rows[k][g.col("stage")] != "lpd") continue;
    lpd_stage_gens.push_back(std::stoi(g.rows[k][g.col("stage_generation")]));
    lpd_best.push_back(g.rows[k][g.col("max_fitness")]);
  }
  EXPECT_EQ(lpd_stage_gens, (std::vector<int>{0, 0, 0, 1, 2, 3}));
  // each attempt's first population is new
  EXPECT_NE(lpd_best[0], lpd_best[1]);
  EXPECT_NE(lpd_best[1], lpd_best[2]);
  int restarts = 0;
  for (const auto& m : messages) restarts += m.find("stage 'lpd' restarts (attempt") == 0;
  EXPECT_EQ(restarts, 2);
  // the tournament holds the last attempt's elites only
  const YAML::Node elites = YAML::LoadFile((dir / "elites_lpd.yaml").string());
  EXPECT_TRUE(elites.IsDefined());
  EXPECT_TRUE(fs::exists(dir / "best_fil.yaml"));

  // stopped just after the first restart and after the second, then resumed: the same bytes
  const fs::path resumed = fresh_dir("restart_resumed");
  RunHooks first, second;
  first.stop_when = [](const GenerationRecord& r) { return r.generation == 0; };
  second.stop_when = [](const GenerationRecord& r) { return r.generation == 1; };
  EXPECT_FALSE(run(restarting_config("1000"), resumed, false, 1, first));
  EXPECT_NE(read(resumed / "checkpoint.yaml").find("stage_restarts: 1"), std::string::npos);
  EXPECT_FALSE(run(restarting_config("1000"), resumed, true, 1, second));
  EXPECT_TRUE(run(restarting_config("1000"), resumed, true, 2));
  expect_same_outputs(dir, resumed);
}

TEST(Experiment, ARestartNeedsAStageThatDrawsItsPopulation) {
  EXPECT_NE(input_error_of([] { (void)tiny_config({"stages[2].restart.after=1"}); })
                .find("stages[2].restart"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { (void)tiny_config({"stages[0].restart.after=3"}); })
                .find("stages[0].restart.after"),
            std::string::npos);
}

// evaluation_terrains (docs/REPRODUCTION.md E19): each member walks k terrains, its fitness the
// mean; the first generation's best and mean, recomputed from the trials themselves
TEST(Experiment, AMemberOnSeveralTerrainsHasItsMeanDistanceAsFitness) {
  const fs::path dir = fresh_dir("evaluation_terrains");
  const ExperimentConfig cfg = tiny_config({"stages[0].evaluation_terrains=3"});
  ASSERT_TRUE(run(cfg, dir, false, 2));
  const CsvTable g = csv(dir / "generations.csv");
  EXPECT_EQ(std::stoll(g.rows[0][g.col("evaluations")]), 36);
  EXPECT_EQ(std::stoll(g.rows[3][g.col("evaluations")]), 3 * 36 + 12);  // fil: one terrain again

  const auto pd = pd_lpd_population(L(), cfg.pd_population, 12, kSeed);
  std::vector<trial::EvalTask> tasks(36);
  for (std::size_t t = 0; t < 36; ++t)
    tasks[t] = stage_task(cfg.stages[0], pd[t % 12], trial::TerrainKind::evolution, kSeed, 0, t,
                          Ground{});
  std::vector<trial::TrialOutcome> out(36);
  parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial))->evaluate(tasks, out);
  std::vector<double> fit(12);
  int falls = 0;
  for (std::size_t i = 0; i < 12; ++i)
    fit[i] = (out[i].fitness_m + out[i + 12].fitness_m + out[i + 24].fitness_m) / 3;
  for (const auto& o : out) falls += o.fell;
  EXPECT_EQ(std::stod(g.rows[0][g.col("max_fitness")]), *std::max_element(fit.begin(), fit.end()));
  EXPECT_EQ(std::stod(g.rows[0][g.col("mean_fitness")]), mean_sd(fit).mean);
  EXPECT_EQ(std::stod(g.rows[0][g.col("fall_pct")]), 100.0 * falls / 36.0);
  // and the three trials of a member differ (three terrains, not one three times)
  EXPECT_NE(out[0].fitness_m, out[12].fitness_m);
}

TEST(Experiment, SharedTerrainsPutEveryMemberOfAGenerationOnItsTerrains) {
  const fs::path dir = fresh_dir("shared_terrain");
  const ExperimentConfig cfg =
      tiny_config({"stages[0].evaluation_terrains=2", "stages[0].shared_terrain=true"});
  ASSERT_TRUE(run(cfg, dir, false, 2));
  const CsvTable g = csv(dir / "generations.csv");
  // generation 0 by hand: trial j of every member on terrain stream j
  const auto pd = pd_lpd_population(L(), cfg.pd_population, 12, kSeed);
  std::vector<trial::EvalTask> tasks(24);
  for (std::size_t t = 0; t < 24; ++t)
    tasks[t] = stage_task(cfg.stages[0], pd[t % 12], trial::TerrainKind::evolution, kSeed, 0,
                          t / 12, Ground{});
  std::vector<trial::TrialOutcome> out(24);
  parallel::make_serial_evaluator(trial::make_trial2d_runner(cfg.trial))->evaluate(tasks, out);
  std::vector<double> fit(12);
  for (std::size_t i = 0; i < 12; ++i) fit[i] = (out[i].fitness_m + out[i + 12].fitness_m) / 2;
  EXPECT_EQ(std::stod(g.rows[0][g.col("max_fitness")]), *std::max_element(fit.begin(), fit.end()));
  EXPECT_EQ(std::stod(g.rows[0][g.col("mean_fitness")]), mean_sd(fit).mean);
  // the two terrains of a generation differ, and the run differs from one on terrains of their own
  bool terrains_differ = false;
  for (std::size_t i = 0; i < 12; ++i) terrains_differ |= out[i].fitness_m != out[i + 12].fitness_m;
  EXPECT_TRUE(terrains_differ);
  const fs::path own = fresh_dir("own_terrains");
  ASSERT_TRUE(run(tiny_config({"stages[0].evaluation_terrains=2"}), own, false, 2));
  EXPECT_NE(csv(own / "generations.csv").rows[0][g.col("mean_fitness")],
            g.rows[0][g.col("mean_fitness")]);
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


}  // namespace
}  // namespace lrwalk::evolve
