#include "lrwalk/evolve/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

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

// The first population of a stage that does not carry one over (of its attempt
// s.stage_restarts when it was restarted).
std::vector<Genotype> first_population(const ExperimentConfig& cfg, const RunState& s,
                                       std::uint64_t seed) {
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(s.stage)];
  const auto& layout = experiment_layout(cfg);
  const int pop_size = cfg.stages[0].strategy.population;
  std::vector<Genotype> population;
  const auto attempt = static_cast<std::uint64_t>(s.stage_restarts);
  const auto mask = control::mask_by_name(st.mask, layout);
  // resolved once here, not at every genotype write (a path to a mask file becomes its portable name)
  const std::string mask_name = control::portable_mask_name(st.mask, mask, layout);
  if (st.init == StageInit::pd) {
    population = pd_lpd_population(layout, cfg.pd_population, pop_size, seed, attempt);
    if (!(mask == control::ConnectionMask::lpd(layout)))
      for (auto& g : population) {
        g.mask = mask;
        g.mask_name = mask_name;
      }
  } else if (st.init == StageInit::bootstrap) {
    const Genotype centre = st.bootstrap_from.empty()
                                ? s.winners.at(cfg.stages[static_cast<std::size_t>(s.stage) - 1].name)
                                : walker::load_genotype(st.bootstrap_from);
    population = bootstrap_population(centre, mask, mask_name,
                                      st.bootstrap_sigma, pop_size, seed,
                                      static_cast<std::uint64_t>(s.stage), false, attempt);
    if (st.bootstrap_learning_rate)
      for (auto& g : population)
        for (auto& a : g.learning_rate) a = *st.bootstrap_learning_rate;
  }
  return population;
}

// One session of a run (a start, or a resume up to the end or a stop), cut into its steps:
// open the run directory, begin a stage, run a generation (prune, evaluate, record, keep the
// elite, breed, checkpoint, report), end a stage (the tournament). The order of the steps' writes
// is the run directory's contract (run_directory.hpp): a resume continues byte for byte.
class RunSession {
 public:
  RunSession(const ExperimentConfig& cfg, std::uint64_t seed, const std::string& run_dir,
             parallel::Evaluator& ev, const Progress& progress, const std::atomic<bool>* stop)
      : cfg_(cfg), seed_(seed), run_dir_(run_dir), dir_(run_dir), ev_(ev), progress_(progress),
        stop_(stop) {}

  // the whole session: true when the run is complete, false when the stop flag ended it
  bool run(bool resume) {
    if (!open(resume)) return true;
    for (; s_.stage < num_stages(); ++s_.stage) {
      const StageConfig& st = cfg_.stages[static_cast<std::size_t>(s_.stage)];
      const int evolution_terrain = stage_terrain_index(cfg_, s_.stage, false);
      begin_stage(st);
      bool stage_over = s_.stage_generation >= st.generations;
      while (!stage_over) {
        stage_over = run_generation(st, evolution_terrain);
        if (stopped() && !stage_over) {
          save();
          say_stopped();
          return false;
        }
      }
      end_stage(st);
      if (stopped() && s_.stage + 1 < num_stages()) {
        say_stopped();
        return false;
      }
    }
    return true;
  }

 private:
  int num_stages() const { return static_cast<int>(cfg_.stages.size()); }
  void say(const std::string& m) const {
    if (progress_.message) progress_.message(m);
  }
  void say_stopped() const { say("stopped; resume with: lrwalk evolve --resume " + run_dir_); }
  bool stopped() const { return stop_ && stop_->load(); }
  void save() { dir_.write_checkpoint(s_, hashes_); }

  // starts the run directory, or reads it back for a resume (the state, the results of the
  // stages done, the files cut back to the checkpoint); false when nothing is left to run
  bool open(bool resume) {
    const std::string config_text = write_config(cfg_);
    if (resume) {
      std::tie(s_, hashes_) = dir_.read_checkpoint(cfg_, config_text, seed_);
      dir_.remove_stale_temporaries([&](const std::string& m) { say(m); });
      if (s_.stage >= num_stages()) {
        say("run in " + run_dir_ + " is already complete; nothing to resume");
        return false;
      }
      read_done_stages();
      dir_.cut_back_to(s_, cfg_);
      say("resuming at stage '" + cfg_.stages[static_cast<std::size_t>(s_.stage)].name +
          "', generation " + std::to_string(s_.stage_generation));
    } else {
      hashes_ = dir_.start(config_text, seed_);
    }
    s_.run_seed = seed_;
    return true;
  }

  // winners of stages completed before a resume are in the state, their final figures (for
  // summary.yaml) in their final_<stage>.csv
  void read_done_stages() {
    for (int k = 0; k < s_.stage; ++k) {
      const StageConfig& st = cfg_.stages[static_cast<std::size_t>(k)];
      StageResult r;
      r.name = st.name;
      r.winner = s_.winners.at(r.name);
      if (const auto it = s_.winner_means.find(r.name); it != s_.winner_means.end())
        r.winner_tournament_mean = it->second;
      if (st.tournament.final_terrains > 0)
        r.final_outcomes = dir_.read_final(r.name, st.tournament.final_terrains, seed_);
      results_.push_back(std::move(r));
    }
  }

  // the first population of a stage not begun yet (carry: the population bred at the end of the
  // previous stage goes on), and the stage's announcement
  void begin_stage(const StageConfig& st) {
    if (!s_.stage_started) {
      s_.stage_restarts = 0;
      if (st.init != StageInit::carry) s_.population = first_population(cfg_, s_, seed_);
      s_.stage_started = true;
      clear_stage_progress();
      save();
    }
    stage_wall_s_ = 0.0;
    stage_gens_this_session_ = 0;
    say("stage '" + st.name + "' (" + std::to_string(st.generations) + " generations" +
        (st.prune ? " at most, pruning" : "") +
        (st.init == StageInit::carry ? ", masks carried over" : ", mask " + st.mask) +
        ", C_tau " + fmt(st.torque_budget_Nms) + " N m s)");
  }

  // one generation; true when it ends the stage's evolution
  bool run_generation(const StageConfig& st, int evolution_terrain) {
    const auto t0 = std::chrono::steady_clock::now();
    prune_population(st);
    const std::vector<TrialOutcome> out = evaluate_population(st, evolution_terrain);
    const std::vector<double> fit = member_fitness(st, out);
    const int best = rank_by_fitness(fit)[0];
    GenerationRecord rec = generation_record(st, out, fit, best);
    keep_elite(st, best, fit[best]);
    if (st.prune) dir_.append_pruning(rec, s_.population[static_cast<std::size_t>(best)]);
    ++s_.stage_generation;
    ++s_.generation;
    bool stage_over = s_.stage_generation >= st.generations;
    if (pruning_stops(st)) stage_over = true;
    if (!stage_over && restart_due(st)) {
      restart_stage(st);
    } else {
      // breed the next population (it continues into a carried stage)
      s_.population = next_generation(s_.population, fit, st.strategy, seed_,
                                      static_cast<std::uint64_t>(s_.generation - 1));
    }
    rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    dir_.append_generation(rec);
    ++s_.generation_rows;
    if (stage_over) s_.stage_generation = st.generations;  // marks the stage's evolution done
    if (stage_over || s_.generation % cfg_.checkpoint_every == 0) save();
    report(st, rec, out.size());
    return stage_over;
  }

  // the restart rule (StageConfig::restart): the stage's best is still short of min_fitness
  // after `after` generations, and restarts are left
  bool restart_due(const StageConfig& st) const {
    return st.restart && s_.stage_restarts < st.restart->max &&
           s_.stage_generation == st.restart->after && stage_best() < st.restart->min_fitness_m;
  }

  // the stage begins again: a new first population, its generations, elites and ramp from 0
  void restart_stage(const StageConfig& st) {
    char best[64];
    std::snprintf(best, sizeof best, "%.2f m < %g m", stage_best(), st.restart->min_fitness_m);
    say("stage '" + st.name + "' restarts (attempt " + std::to_string(s_.stage_restarts + 2) +
        "): its best " + best + " after " + std::to_string(st.restart->after) + " generations");
    ++s_.stage_restarts;
    s_.population = first_population(cfg_, s_, seed_);
    clear_stage_progress();
  }

  // the best fitness of the stage's generations so far (of its current attempt)
  double stage_best() const {
    return *std::max_element(s_.elite_fitness.begin(), s_.elite_fitness.end());
  }

  // a stage (or its new attempt) begins: no generations, no elites yet
  void clear_stage_progress() {
    s_.stage_generation = 0;
    s_.elites.clear();
    s_.elite_generation.clear();
    s_.elite_fitness.clear();
  }

  // pruning: every `every`-th generation, one link off each member but the elite
  void prune_population(const StageConfig& st) {
    if (!st.prune || s_.stage_generation % st.prune->every != 0) return;
    for (std::size_t i = st.strategy.elitism ? 1 : 0; i < s_.population.size(); ++i) {
      Rng rng(StreamPurpose::pruning, {seed_, static_cast<std::uint64_t>(s_.generation), i});
      prune_one(s_.population[i], rng);
    }
  }

  // each member on stage.evaluation_terrains fresh terrains: trial j of member i is task
  // i + j * population, on the terrain of stream index i + j * population (a terrain of its own)
  // or j (shared_terrain: the generation's j-th terrain, the same for every member)
  std::vector<TrialOutcome> evaluate_population(const StageConfig& st, int evolution_terrain) {
    const Ground ground{evolution_terrain, st.roughness_at(s_.stage_generation)};
    const std::size_t n = s_.population.size();
    std::vector<trial::EvalTask> tasks(n * static_cast<std::size_t>(st.evaluation_terrains));
    for (std::size_t t = 0; t < tasks.size(); ++t)
      tasks[t] = stage_task(st, s_.population[t % n], trial::TerrainKind::evolution, seed_,
                            static_cast<std::uint64_t>(s_.generation),
                            st.shared_terrain ? t / n : t, ground);
    std::vector<TrialOutcome> out(tasks.size());
    ev_.evaluate(tasks, out);
    s_.evaluations += static_cast<long long>(tasks.size());
    return out;
  }

  // each member's fitness: its distance, or its mean distance over its evaluation terrains
  std::vector<double> member_fitness(const StageConfig& st,
                                     const std::vector<TrialOutcome>& out) const {
    const std::size_t n = s_.population.size();
    std::vector<double> fit(n);
    for (std::size_t i = 0; i < n; ++i) {
      double sum = out[i].fitness_m;  // one terrain: exactly the distance (x / 1 == x)
      for (int j = 1; j < st.evaluation_terrains; ++j)
        sum += out[i + static_cast<std::size_t>(j) * n].fitness_m;
      fit[i] = sum / st.evaluation_terrains;
    }
    return fit;
  }

  // the generation's row of generations.csv (all but its wall time); fall_pct over all trials
  GenerationRecord generation_record(const StageConfig& st, const std::vector<TrialOutcome>& out,
                                     const std::vector<double>& fit, int best) const {
    double conn = 0;
    int falls = 0;
    for (const TrialOutcome& o : out) falls += o.fell;
    for (const Genotype& g : s_.population) conn += g.mask.count();
    const MeanSd fitness = mean_sd(fit);
    GenerationRecord rec;
    rec.generation = s_.generation;
    rec.stage = st.name;
    rec.stage_generation = s_.stage_generation;
    rec.max_fitness = fit[static_cast<std::size_t>(best)];
    rec.mean_fitness = fitness.mean;
    rec.sd_fitness = fitness.sd;
    rec.fall_pct = 100.0 * falls / static_cast<double>(out.size());
    rec.evaluations = s_.evaluations;
    rec.elite_connections = s_.population[static_cast<std::size_t>(best)].mask.count();
    rec.mean_connections = conn / static_cast<double>(fit.size());
    return rec;
  }

  // the generation's best for the tournament (the last tournament.elites of them) and the
  // pruning rule (all of the stage's)
  void keep_elite(const StageConfig& st, int best, double fitness) {
    s_.elite_fitness.push_back(fitness);
    s_.elites.push_back(s_.population[static_cast<std::size_t>(best)]);
    s_.elite_generation.push_back(s_.generation);
    if (static_cast<int>(s_.elites.size()) > st.tournament.elites) {
      s_.elites.erase(s_.elites.begin());
      s_.elite_generation.erase(s_.elite_generation.begin());
    }
  }

  // the stop rule of a pruning stage: the median of the recent elites fell below stop_ratio
  // times that of the previous stage's
  bool pruning_stops(const StageConfig& st) const {
    if (!st.prune || static_cast<int>(s_.elite_fitness.size()) < st.prune->recent) return false;
    const std::vector<double> recent(s_.elite_fitness.end() - st.prune->recent,
                                     s_.elite_fitness.end());
    if (!pruning_should_stop(recent, s_.previous_elite_fitness, st.prune->stop_ratio))
      return false;
    say("pruning stopped at stage generation " + std::to_string(s_.stage_generation) +
        ": median of the last " + std::to_string(st.prune->recent) + " elites " +
        fmt(median(recent)) + " m < " + fmt(st.prune->stop_ratio) + " x " +
        fmt(median(s_.previous_elite_fitness)) + " m");
    return true;
  }

  // the progress line: evaluations per second and the time left at the pace of this session's
  // generations of the current stage (a pruning stage, this one or a later one, counts at its
  // maximum length)
  void report(const StageConfig& st, const GenerationRecord& rec, std::size_t tasks) {
    stage_wall_s_ += rec.wall_s;
    ++stage_gens_this_session_;
    if (!progress_.generation) return;
    const double per_gen = stage_wall_s_ / static_cast<double>(stage_gens_this_session_);
    Eta eta;
    eta.stage_s = per_gen * (st.generations - s_.stage_generation);
    eta.run_s = eta.stage_s;
    eta.run_is_bound = st.prune.has_value();
    for (std::size_t k = static_cast<std::size_t>(s_.stage) + 1; k < cfg_.stages.size(); ++k) {
      eta.run_s += per_gen * cfg_.stages[k].generations;
      eta.run_is_bound = eta.run_is_bound || cfg_.stages[k].prune.has_value();
    }
    progress_.generation(rec, static_cast<double>(tasks) / rec.wall_s, eta);
  }

  // the stage's winner: the pruning reference for a stage that follows, the tournament, the
  // summary, and a checkpoint that points at the next stage
  void end_stage(const StageConfig& st) {
    // the pruning reference: the elites of this stage's last `reference` generations, for a
    // pruning stage that follows (50, the paper's window, otherwise)
    const bool next_prunes = s_.stage + 1 < num_stages() &&
                             cfg_.stages[static_cast<std::size_t>(s_.stage) + 1].prune.has_value();
    const long window = std::min<long>(
        static_cast<long>(s_.elite_fitness.size()),
        next_prunes ? cfg_.stages[static_cast<std::size_t>(s_.stage) + 1].prune->reference : 50);
    s_.previous_elite_fitness.assign(s_.elite_fitness.end() - window, s_.elite_fitness.end());
    say("tournament of stage '" + st.name + "': " + std::to_string(s_.elites.size()) +
        " elites on " + std::to_string(st.tournament.terrains) + " terrains, winner on " +
        std::to_string(st.tournament.final_terrains));
    const Elites elites{s_.elites, s_.elite_generation};
    dir_.write_elites(st.name, elites);
    StageResult r = run_tournament(elites, cfg_, s_.stage, seed_, st.tournament.terrains,
                                   st.tournament.final_terrains, ev_, dir_, "");
    s_.winners[st.name] = r.winner;
    s_.winner_means[st.name] = r.winner_tournament_mean;
    results_.push_back(std::move(r));
    dir_.write_summary(results_, seed_);
    s_.stage_started = false;
    // the state now points at the next stage
    ++s_.stage;
    save();
    --s_.stage;
  }

  const ExperimentConfig& cfg_;
  const std::uint64_t seed_;
  const std::string run_dir_;
  const RunDirectory dir_;
  parallel::Evaluator& ev_;
  const Progress& progress_;
  const std::atomic<bool>* stop_;
  RunState s_;
  ConfigHashes hashes_;
  std::vector<StageResult> results_;
  double stage_wall_s_ = 0.0;          // this session's generations of the current stage
  long long stage_gens_this_session_ = 0;
};

}  // namespace

bool run_experiment(const ExperimentConfig& cfg, std::uint64_t seed, const std::string& run_dir,
                    parallel::Evaluator& ev, bool resume, const Progress& progress,
                    const std::atomic<bool>* stop) {
  return RunSession(cfg, seed, run_dir, ev, progress, stop).run(resume);
}

}  // namespace lrwalk::evolve
