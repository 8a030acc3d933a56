#include "lrwalk/evolve/experiment.hpp"

#include <algorithm>
#include <chrono>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/core/stats.hpp"
#include "lrwalk/evolve/pruning.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

using control::Genotype;
using trial::TrialOutcome;

namespace {

std::string fmt(double x) { return format_double(x); }

// The first population of a stage that does not carry one over.
std::vector<Genotype> first_population(const ExperimentConfig& cfg, const RunState& s,
                                       std::uint64_t seed) {
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(s.stage)];
  const auto& layout = experiment_layout(cfg);
  const int pop_size = cfg.stages[0].strategy.population;
  std::vector<Genotype> population;
  if (st.init == StageInit::pd) {
    population = pd_lpd_population(layout, cfg.pd_population, pop_size, seed);
    const auto mask = control::mask_by_name(st.mask, layout);
    if (!(mask == control::ConnectionMask::lpd(layout)))
      for (auto& g : population) {
        g.mask = mask;
        g.mask_name = st.mask;
      }
  } else if (st.init == StageInit::bootstrap) {
    const Genotype centre = st.bootstrap_from.empty()
                                ? s.winners.at(cfg.stages[static_cast<std::size_t>(s.stage) - 1].name)
                                : walker::load_genotype(st.bootstrap_from);
    population = bootstrap_population(centre, control::mask_by_name(st.mask, layout), st.mask,
                                      st.bootstrap_sigma, pop_size, seed,
                                      static_cast<std::uint64_t>(s.stage), false);
    if (st.bootstrap_learning_rate)
      for (auto& g : population)
        for (auto& a : g.learning_rate) a = *st.bootstrap_learning_rate;
  }
  return population;
}

}  // namespace

bool run_experiment(const ExperimentConfig& cfg, std::uint64_t seed, const std::string& run_dir,
                    parallel::Evaluator& ev, bool resume, const Progress& progress,
                    const std::atomic<bool>* stop) {
  const RunDirectory dir(run_dir);
  const std::string config_text = write_config(cfg);
  auto say = [&](const std::string& m) {
    if (progress.message) progress.message(m);
  };

  ConfigHashes hashes;
  RunState s;
  std::vector<StageResult> results;
  if (resume) {
    std::tie(s, hashes) = dir.read_checkpoint(cfg, config_text, seed);
    dir.remove_stale_temporaries(say);
    if (s.stage >= static_cast<int>(cfg.stages.size())) {
      say("run in " + run_dir + " is already complete; nothing to resume");
      return true;
    }
    // winners of stages completed before a resume are in the state, their final figures (for
    // summary.yaml) in their final_<stage>.csv
    for (int k = 0; k < s.stage; ++k) {
      const StageConfig& st = cfg.stages[static_cast<std::size_t>(k)];
      StageResult r;
      r.name = st.name;
      r.winner = s.winners.at(r.name);
      if (const auto it = s.winner_means.find(r.name); it != s.winner_means.end())
        r.winner_tournament_mean = it->second;
      if (st.tournament.final_terrains > 0)
        r.final_outcomes = dir.read_final(r.name, st.tournament.final_terrains, seed);
      results.push_back(std::move(r));
    }
    dir.cut_back_to(s, cfg);
    say("resuming at stage '" + cfg.stages[s.stage].name + "', generation " +
        std::to_string(s.stage_generation));
  } else {
    hashes = dir.start(config_text, seed);
  }
  s.run_seed = seed;
  auto save = [&]() { dir.write_checkpoint(s, hashes); };

  const auto t_run = std::chrono::steady_clock::now();
  long long gens_this_session = 0;

  for (; s.stage < static_cast<int>(cfg.stages.size()); ++s.stage) {
    const StageConfig& st = cfg.stages[s.stage];
    const int evolution_terrain = stage_terrain_index(cfg, s.stage, false);
    // first population of the stage
    if (!s.stage_started) {
      // carry: the population bred at the end of the previous stage goes on
      if (st.init != StageInit::carry) s.population = first_population(cfg, s, seed);
      s.stage_started = true;
      s.stage_generation = 0;
      s.elites.clear();
      s.elite_generation.clear();
      s.elite_fitness.clear();
      save();
    }
    say("stage '" + st.name + "' (" + std::to_string(st.generations) + " generations" +
        (st.prune ? " at most, pruning" : "") +
        (st.init == StageInit::carry ? ", masks carried over" : ", mask " + st.mask) + ", C_tau " +
        fmt(st.torque_budget_Nms) + " N m s)");

    bool stage_over = s.stage_generation >= st.generations;
    while (!stage_over) {
      const auto t0 = std::chrono::steady_clock::now();
      // pruning: every `every`-th generation, one link off each member but the elite
      if (st.prune && s.stage_generation % st.prune->every == 0)
        for (std::size_t i = st.strategy.elitism ? 1 : 0; i < s.population.size(); ++i) {
          Rng rng(StreamPurpose::pruning, {seed, static_cast<std::uint64_t>(s.generation), i});
          prune_one(s.population[i], rng);
        }
      // evaluate: each member on a fresh terrain of its own
      const Ground ground{evolution_terrain, st.roughness_at(s.stage_generation)};
      std::vector<trial::EvalTask> tasks(s.population.size());
      for (std::size_t i = 0; i < tasks.size(); ++i)
        tasks[i] = stage_task(st, s.population[i], trial::TerrainKind::evolution, seed,
                              static_cast<std::uint64_t>(s.generation), i, ground);
      std::vector<TrialOutcome> out(tasks.size());
      ev.evaluate(tasks, out);
      s.evaluations += static_cast<long long>(tasks.size());

      // statistics of the generation
      std::vector<double> fit(out.size());
      double conn = 0;
      int falls = 0;
      for (std::size_t i = 0; i < out.size(); ++i) {
        fit[i] = out[i].fitness_m;
        falls += out[i].fell;
        conn += s.population[i].mask.count();
      }
      const MeanSd fitness = mean_sd(fit);
      const int best = rank_by_fitness(fit)[0];
      GenerationRecord rec;
      rec.generation = s.generation;
      rec.stage = st.name;
      rec.stage_generation = s.stage_generation;
      rec.max_fitness = fit[best];
      rec.mean_fitness = fitness.mean;
      rec.sd_fitness = fitness.sd;
      rec.fall_pct = 100.0 * falls / static_cast<double>(fit.size());
      rec.evaluations = s.evaluations;
      rec.elite_connections = s.population[best].mask.count();
      rec.mean_connections = conn / static_cast<double>(fit.size());

      // elites for the tournament and the pruning rule
      s.elite_fitness.push_back(fit[best]);
      s.elites.push_back(s.population[best]);
      s.elite_generation.push_back(s.generation);
      if (static_cast<int>(s.elites.size()) > st.tournament.elites) {
        s.elites.erase(s.elites.begin());
        s.elite_generation.erase(s.elite_generation.begin());
      }
      if (st.prune) dir.append_pruning(rec, s.population[best]);
      ++s.stage_generation;
      ++s.generation;
      stage_over = s.stage_generation >= st.generations;
      if (st.prune && static_cast<int>(s.elite_fitness.size()) >= st.prune->recent) {
        const std::vector<double> recent(s.elite_fitness.end() - st.prune->recent,
                                         s.elite_fitness.end());
        if (pruning_should_stop(recent, s.previous_elite_fitness, st.prune->stop_ratio)) {
          stage_over = true;
          say("pruning stopped at stage generation " + std::to_string(s.stage_generation) +
              ": median of the last " + std::to_string(st.prune->recent) + " elites " +
              fmt(median(recent)) + " m < " + fmt(st.prune->stop_ratio) + " x " +
              fmt(median(s.previous_elite_fitness)) + " m");
        }
      }
      // breed the next population (it continues into a carried stage)
      s.population = next_generation(s.population, fit, st.strategy, seed,
                                     static_cast<std::uint64_t>(s.generation - 1));
      rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      dir.append_generation(rec);
      ++s.generation_rows;
      ++gens_this_session;
      if (stage_over) s.stage_generation = st.generations;  // marks the stage's evolution done
      if (stage_over || s.generation % cfg.checkpoint_every == 0) save();
      if (progress.generation) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_run).count();
        long long left = st.generations - s.stage_generation;
        for (std::size_t k = s.stage + 1; k < cfg.stages.size(); ++k) left += cfg.stages[k].generations;
        const double per_gen = el / static_cast<double>(gens_this_session);
        progress.generation(rec, static_cast<double>(tasks.size()) / rec.wall_s,
                            per_gen * static_cast<double>(left));
      }
      if (stop && stop->load() && !stage_over) {
        save();
        say("stopped; resume with: lrwalk evolve --resume " + run_dir);
        return false;
      }
    }
    // the stage's winner
    // the pruning reference: the elites of this stage's last `reference` generations, for a
    // pruning stage that follows (50, the paper's window, otherwise)
    const bool next_prunes = s.stage + 1 < static_cast<int>(cfg.stages.size()) &&
                             cfg.stages[s.stage + 1].prune.has_value();
    const long window = std::min<long>(static_cast<long>(s.elite_fitness.size()),
                                       next_prunes ? cfg.stages[s.stage + 1].prune->reference : 50);
    s.previous_elite_fitness.assign(s.elite_fitness.end() - window, s.elite_fitness.end());
    say("tournament of stage '" + st.name + "': " + std::to_string(s.elites.size()) +
        " elites on " + std::to_string(st.tournament.terrains) + " terrains, winner on " +
        std::to_string(st.tournament.final_terrains));
    const Elites elites{s.elites, s.elite_generation};
    dir.write_elites(st.name, elites);
    StageResult r = run_tournament(elites, cfg, s.stage, seed, st.tournament.terrains,
                                   st.tournament.final_terrains, ev, dir, "");
    s.winners[st.name] = r.winner;
    s.winner_means[st.name] = r.winner_tournament_mean;
    results.push_back(std::move(r));
    dir.write_summary(results, seed);
    s.stage_started = false;
    // the state now points at the next stage
    ++s.stage;
    save();
    --s.stage;
    if (stop && stop->load() && s.stage + 1 < static_cast<int>(cfg.stages.size())) {
      say("stopped; resume with: lrwalk evolve --resume " + run_dir);
      return false;
    }
  }
  return true;
}

}  // namespace lrwalk::evolve
