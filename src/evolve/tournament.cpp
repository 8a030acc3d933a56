#include "lrwalk/evolve/tournament.hpp"

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/evaluate.hpp"

namespace lrwalk::evolve {

using control::Genotype;
using trial::TrialOutcome;

Ground tournament_ground(const ExperimentConfig& cfg, int stage) {
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(stage)];
  const double roughness = st.tournament.terrain.empty() ? st.roughness_at(st.generations - 1) : 1.0;
  return {stage_terrain_index(cfg, stage, true), roughness};
}

StageResult run_tournament(const Elites& elites, const ExperimentConfig& cfg, int stage_index,
                           std::uint64_t seed, int tournament_terrains, int final_terrains,
                           parallel::Evaluator& ev, const RunDirectory& dir,
                           const std::string& suffix) {
  const StageConfig& st = cfg.stages[static_cast<std::size_t>(stage_index)];
  const Ground ground = tournament_ground(cfg, stage_index);
  const auto round = static_cast<std::uint64_t>(stage_index);
  // distinct candidates (elitism copies the same best for many generations)
  std::vector<int> cand;
  std::vector<std::string> texts;
  for (int i = 0; i < static_cast<int>(elites.genotypes.size()); ++i) {
    std::string t = control::genotype_to_yaml(elites.genotypes[i]);
    bool dup = false;
    for (const auto& u : texts) dup = dup || u == t;
    if (!dup) {
      cand.push_back(i);
      texts.push_back(std::move(t));
    }
  }
  // every candidate on the same new terrains
  const int nt = tournament_terrains;
  std::vector<trial::EvalTask> tasks;
  for (int c : cand)
    for (int j = 0; j < nt; ++j)
      tasks.push_back(stage_task(st, elites.genotypes[c], trial::TerrainKind::tournament, seed,
                                 round, static_cast<std::uint64_t>(j), ground));
  std::vector<TrialOutcome> out(tasks.size());
  ev.evaluate(tasks, out);
  std::vector<TournamentRow> rows;
  int best = 0;
  double best_mean = -1e300;
  for (std::size_t k = 0; k < cand.size(); ++k) {
    std::vector<TrialOutcome> mine(out.begin() + static_cast<long>(k * nt),
                                   out.begin() + static_cast<long>((k + 1) * nt));
    const trial::TrialSummary s = trial::summarise(mine);
    rows.push_back({elites.generations[cand[k]], s.fitness_m.mean, s.fitness_m.sd, s.fall_pct});
    if (s.fitness_m.mean > best_mean) {
      best_mean = s.fitness_m.mean;
      best = static_cast<int>(k);
    }
  }
  dir.write_tournament(st.name, suffix, rows);
  StageResult r;
  r.name = st.name;
  r.winner = elites.genotypes[cand[best]];
  r.winner_tournament_mean = best_mean;
  // the winner on many new terrains
  if (final_terrains > 0) {
    std::vector<trial::EvalTask> ft;
    for (int j = 0; j < final_terrains; ++j)
      ft.push_back(stage_task(st, r.winner, trial::TerrainKind::final, seed, round,
                              static_cast<std::uint64_t>(j), ground));
    r.final_outcomes.resize(ft.size());
    ev.evaluate(ft, r.final_outcomes);
    dir.write_final(st.name, suffix, seed, r.final_outcomes);
  }
  dir.write_best(st.name, suffix, r.winner);
  return r;
}

StageResult rerun_tournament(const std::string& run_dir, const std::string& stage,
                             int tournament_terrains, int final_terrains, std::uint64_t seed,
                             parallel::Evaluator& evaluator) {
  const RunDirectory dir(run_dir);
  const ExperimentConfig cfg = dir.load_config();
  int idx = -1;
  for (std::size_t k = 0; k < cfg.stages.size(); ++k)
    if (cfg.stages[k].name == stage) idx = static_cast<int>(k);
  if (idx < 0) throw InputError(run_dir + ": no stage '" + stage + "' in config.yaml");
  const Elites elites = dir.read_elites(stage);
  if (elites.genotypes.empty())
    throw InputError(run_dir + ": stage '" + stage + "' has no candidates");
  return run_tournament(elites, cfg, idx, seed, tournament_terrains, final_terrains, evaluator,
                        dir, "_rerun_seed" + std::to_string(seed));
}

}  // namespace lrwalk::evolve
