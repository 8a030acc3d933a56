#include "lrwalk/evolve/experiment_config.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <vector>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/data_dir.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  YamlDoc doc = load_yaml_file(path);
  for (const auto& o : overrides) apply_override(doc, o);
  ExperimentConfig c = read_config<ExperimentConfig>(doc);
  const auto line = [&](const char* key) { return detail::node_line(doc.root[key]); };
  if (c.stages.empty())
    throw InputError(doc.file, line("stages"), "stages", "a list of at least one stage", "none");
  const auto& layout = experiment_layout(c);
  std::set<std::string> names;
  for (std::size_t s = 0; s < c.stages.size(); ++s) {
    const StageConfig& st = c.stages[s];
    const std::string key = "stages[" + std::to_string(s) + "]";
    const int ln = detail::node_line(doc.root["stages"][s]);
    if (st.name.empty() || !names.insert(st.name).second)
      throw InputError(doc.file, ln, key + ".name", "a unique stage name", "'" + st.name + "'");
    if (c.trial3d && st.work_budget_J)
      throw InputError(doc.file, ln, key + ".work_budget", "no work_budget in a 3D run (the 3D "
                       "trial has only the torque budget)", std::to_string(*st.work_budget_J));
    if (c.trial3d && st.init == StageInit::pd)
      throw InputError(doc.file, ln, key + ".init",
                       "bootstrap (Section 2.7.4: 3D runs start from a hand-chosen genotype, "
                       "bootstrap_from) or carry", "pd (the 2D PD population)");
    if (s == 0 && st.init == StageInit::carry)
      throw InputError(doc.file, ln, key + ".init", "pd or bootstrap for the first stage", "carry");
    if (st.init != StageInit::carry) {
      try {
        (void)control::mask_by_name(st.mask, layout);
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + ".mask", "lpd, fil or a mask file", e.what());
      }
    }
    if (st.init == StageInit::bootstrap && s == 0 && st.bootstrap_from.empty())
      throw InputError(doc.file, ln, key + ".init",
                       "a previous stage whose winner the population is centred on, or "
                       "bootstrap_from: GENOTYPE", "bootstrap");
    if (!st.bootstrap_from.empty()) {
      // a relative path: from the working directory, else beside the config or in a directory
      // above it (a run directory's config.yaml names the file as the run was started, from the
      // project root: docs/results/R/config.yaml finds docs/... from anywhere), else in the data
      // directory (configs/genotypes/... from anywhere; core/data_dir.hpp)
      namespace fs = std::filesystem;
      const fs::path given(st.bootstrap_from);
      if (given.is_relative() && !fs::exists(given)) {
        std::vector<fs::path> bases{fs::absolute(fs::path(path)).parent_path()};
        while (bases.back() != bases.back().parent_path())  // up to the root
          bases.push_back(bases.back().parent_path());
        bases.push_back(data_dir());
        for (const fs::path& base : bases)
          if (fs::exists(base / given)) {
            c.stages[s].bootstrap_from = (base / given).lexically_normal().string();
            break;
          }
      }
      std::string model;
      try {
        model = walker::load_genotype(st.bootstrap_from).layout.model;
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + ".bootstrap_from", "a genotype file", e.what());
      }
      if (model != layout.model)
        throw InputError(doc.file, ln, key + ".bootstrap_from",
                         "a genotype of model " + layout.model + " (as the experiment's trial" +
                             (c.trial3d ? "3d" : "") + ")",
                         "model " + model);
    }
    if (st.restart && st.init == StageInit::carry)
      throw InputError(doc.file, ln, key + ".restart",
                       "a stage that draws its first population (init pd or bootstrap)",
                       "restart in a carried stage");
    if (st.restart && st.restart->after >= st.generations)
      throw InputError(doc.file, ln, key + ".restart.after",
                       "fewer than the stage's " + std::to_string(st.generations) + " generations",
                       std::to_string(st.restart->after));
    if (st.prune && s == 0)
      throw InputError(doc.file, ln, key + ".prune", "a previous stage (the pruning reference)",
                       "pruning in the first stage");
    if (st.strategy.p_crossover + st.strategy.p_mutation > 1.0)
      throw InputError(doc.file, ln, key + ".strategy", "p_crossover + p_mutation <= 1",
                       std::to_string(st.strategy.p_crossover + st.strategy.p_mutation));
    for (const auto& [sub, name] : {std::pair{".terrain", &st.terrain},
                                    std::pair{".tournament.terrain", &st.tournament.terrain}}) {
      if (name->empty()) continue;
      try {
        if (c.trial3d)
          (void)trial3d::trial_terrain_params(*c.trial3d, *name);
        else
          (void)terrain::load_terrain_preset(*name);
      } catch (const InputError& e) {
        throw InputError(doc.file, ln, key + sub,
                         c.trial3d ? "a heightfield preset" : "a 2D terrain preset", e.what());
      }
    }
    if (st.strategy.population != c.stages[0].strategy.population)
      throw InputError(doc.file, ln, key + ".strategy.population",
                       "the same population size in every stage",
                       std::to_string(st.strategy.population));
  }
  if (c.trial3d)
    trial3d::check_trial3d_config(*c.trial3d, doc, "trial3d.");
  else
    trial::check_trial_config(c.trial, doc, "trial.");
  if (c.pd_population.kp_Nm_per_rad.size() != 6 || c.pd_population.kd_Nms_per_rad.size() != 6)
    throw InputError(doc.file, line("pd_population"), "pd_population.kp/kd", "6 values each",
                     "another count");
  return c;
}

namespace {
// the experiment's walker: the Flame walker with a trial3d config, else the planar one
walker::Walker experiment_walker(const ExperimentConfig& c) {
  return c.trial3d ? walker::Walker::flame : walker::Walker::planar;
}
}  // namespace

const control::ChannelLayout& experiment_layout(const ExperimentConfig& c) {
  return walker::layout(experiment_walker(c));
}

namespace {
const std::string& trial_preset(const ExperimentConfig& c) {
  return c.trial3d ? c.trial3d->terrain.preset : c.trial.terrain.preset;
}
}  // namespace

std::vector<std::string> experiment_terrains(const ExperimentConfig& c) {
  std::vector<std::string> names{trial_preset(c)};
  const auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const auto& st : c.stages) {
    add(st.terrain);
    add(st.tournament.terrain);
  }
  return names;
}

int stage_terrain_index(const ExperimentConfig& c, int stage, bool tournament) {
  const StageConfig& st = c.stages.at(static_cast<std::size_t>(stage));
  std::string name = tournament && !st.tournament.terrain.empty() ? st.tournament.terrain : st.terrain;
  if (name.empty()) name = trial_preset(c);
  const auto names = experiment_terrains(c);
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

std::shared_ptr<const trial::TrialRunner> make_experiment_runner(const ExperimentConfig& c) {
  auto names = experiment_terrains(c);
  names.erase(names.begin());
  switch (experiment_walker(c)) {
    case walker::Walker::flame:
      return trial3d::make_trial3d_runner(*c.trial3d, names);
    case walker::Walker::planar:
      break;
  }
  return trial::make_trial2d_runner(c.trial, names);
}

trial::EvalTask stage_task(const StageConfig& stage, const control::Genotype& g,
                           trial::TerrainKind kind, std::uint64_t seed, std::uint64_t round,
                           std::uint64_t index, Ground ground) {
  trial::EvalTask t;
  t.genotype = &g;
  t.terrain_key = {seed, round, index, static_cast<std::uint64_t>(kind)};
  t.torque_budget_Nms = stage.torque_budget_Nms;
  t.terrain = ground.terrain;
  t.roughness = ground.roughness;
  t.key_size = 4;
  t.work_budget_J = stage.work_budget_J.value_or(-1.0);
  return t;
}

}  // namespace lrwalk::evolve
