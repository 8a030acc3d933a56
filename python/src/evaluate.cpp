// Batch evaluation: many genotypes on many terrains in one call, on OpenMP threads with the GIL
// released, through the runner and evaluator `lrwalk eval` uses (trial3d/eval_trial.hpp,
// parallel/evaluator.hpp): the same task gives the same bits.
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "lrwalk/control/genotype.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial3d/eval_trial.hpp"

namespace lrwalk::py {

namespace {

using control::Genotype;
using trial::TrialOutcome;
using trial3d::EvalTrial;

// the trial of the genotypes' model (they must share it)
EvalTrial batch_trial(const std::vector<Genotype>& genotypes, const std::string& config,
                      const std::vector<std::string>& overrides) {
  if (genotypes.empty()) throw std::invalid_argument("evaluate: no genotypes");
  const std::string& model = genotypes.front().layout.model;
  for (const Genotype& g : genotypes)
    if (g.layout.model != model)
      throw std::invalid_argument("evaluate: genotypes of different models ('" + model +
                                  "' and '" + g.layout.model + "') in one call");
  return trial3d::load_eval_trial(model, config, overrides);
}

// runs the tasks without the GIL
std::vector<TrialOutcome> run(const EvalTrial& et, const std::vector<parallel::EvalTask>& tasks,
                              int threads) {
  std::vector<TrialOutcome> out(tasks.size());
  nb::gil_scoped_release release;
  parallel::make_openmp_evaluator(et.runner, threads)->evaluate(tasks, out);
  return out;
}

/// The names of an enum's codes in code order (enum_names' order), for the columns' code lists.
template <class Enum>
std::vector<std::string> code_names(Enum e) {
  std::vector<std::string> names;
  for (const auto& [code, name] : enum_names(e)) names.push_back(name);
  return names;
}

}  // namespace

nb::dict outcome_columns(const std::vector<TrialOutcome>& outcomes) {
  const std::size_t n = outcomes.size();
  std::vector<double> fitness, cmt, cmt_net_power, cmt_joint_net, cmt_net, speed, step, ds, cost,
      time, distance, work;
  std::vector<bool> fell_flags;
  std::vector<std::int8_t> reason, cause;
  std::vector<std::int32_t> strikes, stance_phases, stance_breaks, swing_scuffs;
  for (const TrialOutcome& o : outcomes) {
    fitness.push_back(o.fitness_m);
    fell_flags.push_back(o.fell);
    reason.push_back(static_cast<std::int8_t>(o.reason));
    cmt.push_back(o.cmt);
    cmt_net_power.push_back(o.cmt_net_power);
    cmt_joint_net.push_back(o.cmt_joint_net);
    cmt_net.push_back(o.cmt_net);
    speed.push_back(o.mean_speed_mps);
    step.push_back(o.step_length_m);
    ds.push_back(o.double_stance_pct);
    strikes.push_back(o.heel_strikes);
    cost.push_back(o.torque_cost_Nms);
    time.push_back(o.sim_time_s);
    distance.push_back(o.distance_m);
    work.push_back(o.positive_work_J);
    cause.push_back(static_cast<std::int8_t>(o.fall_cause));
    stance_phases.push_back(o.stance_phases);
    stance_breaks.push_back(o.stance_breaks);
    swing_scuffs.push_back(o.swing_scuffs);
  }
  std::vector<std::uint8_t> fell(fell_flags.begin(), fell_flags.end());
  nb::dict d;
  d["fitness_m"] = to_numpy(std::move(fitness), {n});
  d["fell"] = to_numpy(std::move(fell), {n});
  d["end_reason"] = to_numpy(std::move(reason), {n});
  d["cmt"] = to_numpy(std::move(cmt), {n});
  d["speed_mps"] = to_numpy(std::move(speed), {n});
  d["step_length_m"] = to_numpy(std::move(step), {n});
  d["double_stance_pct"] = to_numpy(std::move(ds), {n});
  d["heel_strikes"] = to_numpy(std::move(strikes), {n});
  d["torque_cost_Nms"] = to_numpy(std::move(cost), {n});
  d["sim_time_s"] = to_numpy(std::move(time), {n});
  d["distance_m"] = to_numpy(std::move(distance), {n});
  d["positive_work_J"] = to_numpy(std::move(work), {n});
  d["fall_cause"] = to_numpy(std::move(cause), {n});
  d["stance_phases"] = to_numpy(std::move(stance_phases), {n});
  d["stance_breaks"] = to_numpy(std::move(stance_breaks), {n});
  d["swing_scuffs"] = to_numpy(std::move(swing_scuffs), {n});
  d["cmt_net_power"] = to_numpy(std::move(cmt_net_power), {n});
  d["cmt_joint_net"] = to_numpy(std::move(cmt_joint_net), {n});
  d["cmt_net"] = to_numpy(std::move(cmt_net), {n});
  return d;
}

void bind_evaluate(nb::module_& m) {
  m.def("end_reason_names", [] { return code_names(trial::EndReason{}); },
        "The names of the end_reason codes (trial::EndReason order).");
  m.def("fall_cause_names", [] { return code_names(trial::FallCause{}); },
        "The names of the fall_cause codes (trial::FallCause order).");

  m.def("evaluate",
        [](const std::vector<Genotype>& genotypes,
           nb::ndarray<const std::uint64_t, nb::ndim<1>, nb::c_contig> seeds, int terrains,
           const std::string& config, const std::vector<std::string>& overrides, int threads) {
          if (terrains < 1) throw std::invalid_argument("evaluate: terrains must be >= 1");
          const EvalTrial et = batch_trial(genotypes, config, overrides);
          std::vector<parallel::EvalTask> tasks;
          tasks.reserve(genotypes.size() * seeds.shape(0) * static_cast<std::size_t>(terrains));
          for (const Genotype& g : genotypes)
            for (std::size_t s = 0; s < seeds.shape(0); ++s)
              for (int i = 0; i < terrains; ++i)
                tasks.push_back(trial3d::eval_task(et, g, seeds(s), static_cast<std::uint64_t>(i)));
          return outcome_columns(run(et, tasks, threads));
        },
        nb::arg("genotypes"), nb::arg("seeds"), nb::arg("terrains"), nb::arg("config"),
        nb::arg("overrides"), nb::arg("threads"),
        "Trial i of seed s for every genotype, in (genotype, seed, trial) order: the trials "
        "`lrwalk eval G --seed s --terrains N` runs. Returns outcome columns.");

  m.def("evaluate_keys",
        [](const std::vector<Genotype>& genotypes,
           nb::ndarray<const std::int64_t, nb::ndim<1>, nb::c_contig> genotype_index,
           nb::ndarray<const std::uint64_t, nb::shape<-1, 4>, nb::c_contig> keys, int key_size,
           std::optional<double> torque_budget_Nms, const std::string& config,
           const std::vector<std::string>& overrides, int threads) {
          if (key_size < 1 || key_size > 4)
            throw std::invalid_argument("evaluate_keys: key_size must be in [1, 4]");
          if (genotype_index.shape(0) != keys.shape(0))
            throw std::invalid_argument("evaluate_keys: genotype_index and keys differ in length");
          const EvalTrial et = batch_trial(genotypes, config, overrides);
          const double budget = torque_budget_Nms.value_or(et.torque_budget_Nms);
          if (!(budget > 0)) throw std::invalid_argument("evaluate_keys: torque budget must be > 0");
          std::vector<parallel::EvalTask> tasks(keys.shape(0));
          for (std::size_t t = 0; t < tasks.size(); ++t) {
            const std::int64_t gi = genotype_index(t);
            if (gi < 0 || gi >= static_cast<std::int64_t>(genotypes.size()))
              throw std::invalid_argument("evaluate_keys: genotype index out of range");
            tasks[t] = {&genotypes[static_cast<std::size_t>(gi)],
                        {keys(t, 0), keys(t, 1), keys(t, 2), keys(t, 3)},
                        budget, 0, 1.0, key_size};
          }
          return outcome_columns(run(et, tasks, threads));
        },
        nb::arg("genotypes"), nb::arg("genotype_index"), nb::arg("keys"), nb::arg("key_size"),
        nb::arg("torque_budget").none(), nb::arg("config"), nb::arg("overrides"),
        nb::arg("threads"),
        "Task t: genotypes[genotype_index[t]] on the terrain of stream keys[t, :key_size] (as "
        "parallel::EvalTask). Returns outcome columns.");
}

}  // namespace lrwalk::py
