#include "lrwalk/trial/evaluate.hpp"

#include <omp.h>

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "lrwalk/core/io.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/core/stats.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::trial {

terrain::Terrain2dParams trial_terrain_params(const TrialConfig& config) {
  return with_terrain_length(terrain::load_terrain_preset(config.terrain.preset), config.terrain);
}

terrain::Profile trial_terrain(const terrain::Terrain2dParams& params, std::uint64_t seed,
                               int index) {
  Rng rng(StreamPurpose::terrain, {seed, static_cast<std::uint64_t>(index)});
  return terrain::generate_profile(params, rng);
}

TrialOutcome run_trial_on_terrain(const control::Genotype& genotype, const TrialConfig& config,
                                  std::uint64_t seed, int index, KinematicsSink* sink) {
  const model2d::Model2d model = model2d::make_model(config.model);
  const control::LinearReactiveController controller(genotype);
  const terrain::Profile ground = trial_terrain(trial_terrain_params(config), seed, index);
  return run_trial(model, controller, ground, config, sink);
}

std::vector<TrialOutcome> evaluate_on_terrains(const control::Genotype& genotype,
                                               const TrialConfig& config, std::uint64_t seed,
                                               int n_terrains, int threads) {
  if (genotype.layout.num_inputs() != trial::kNumInputs2d ||
      genotype.layout.num_networks() != trial::kNumNetworks2d)
    throw std::invalid_argument("evaluate_on_terrains: not a 2D genotype (model '" +
                                genotype.layout.model + "')");
  if (n_terrains <= 0) return {};
  // everything shared is built once and only read by the threads
  const model2d::Model2d model = model2d::make_model(config.model);
  const control::LinearReactiveController controller(genotype);
  const terrain::Terrain2dParams params = trial_terrain_params(config);
  const int n_threads = threads > 0 ? threads : omp_get_max_threads();

  std::vector<TrialOutcome> out(static_cast<std::size_t>(n_terrains));
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic) num_threads(n_threads)
  for (int i = 0; i < n_terrains; ++i) {
    try {
      const terrain::Profile ground = trial_terrain(params, seed, i);
      out[static_cast<std::size_t>(i)] = run_trial(model, controller, ground, config);
    } catch (...) {
      // exceptions must not leave an OpenMP region; keep the first and rethrow after it
#pragma omp critical(lrwalk_evaluate_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

MetricStats metric_stats(std::span<const double> values) {
  const MeanSd m = mean_sd_if(values, [](double x) { return std::isfinite(x); });
  MetricStats s;
  s.n = m.n;
  s.mean = m.mean;
  s.sd = m.sd;
  return s;
}

TrialSummary summarise(std::span<const TrialOutcome> outcomes) {
  TrialSummary s;
  s.trials = static_cast<int>(outcomes.size());
  for (const TrialOutcome& o : outcomes) {
    s.falls += o.fell ? 1 : 0;
    ++s.end_reasons[static_cast<std::size_t>(o.reason)];
    ++s.fall_causes[static_cast<std::size_t>(o.fall_cause)];
    s.stance_phases += o.stance_phases;
    s.stance_breaks += o.stance_breaks;
    s.swing_scuffs += o.swing_scuffs;
  }
  s.fall_pct = s.trials > 0 ? 100.0 * s.falls / s.trials : std::numeric_limits<double>::quiet_NaN();
  // one metric over all trials, or over the ones that did not fall
  std::vector<double> v;
  v.reserve(outcomes.size());
  auto stats = [&](auto field, bool walking_only) {
    v.clear();
    for (const TrialOutcome& o : outcomes)
      if (!walking_only || !o.fell) v.push_back(static_cast<double>(field(o)));
    return metric_stats(v);
  };
  s.fitness_m = stats([](const TrialOutcome& o) { return o.fitness_m; }, false);
  s.distance_m = stats([](const TrialOutcome& o) { return o.distance_m; }, false);
  s.cmt = stats([](const TrialOutcome& o) { return o.cmt; }, false);
  s.cmt_net_power = stats([](const TrialOutcome& o) { return o.cmt_net_power; }, false);
  s.cmt_joint_net = stats([](const TrialOutcome& o) { return o.cmt_joint_net; }, false);
  s.cmt_net = stats([](const TrialOutcome& o) { return o.cmt_net; }, false);
  s.mean_speed_mps = stats([](const TrialOutcome& o) { return o.mean_speed_mps; }, false);
  s.step_length_m = stats([](const TrialOutcome& o) { return o.step_length_m; }, false);
  s.double_stance_pct = stats([](const TrialOutcome& o) { return o.double_stance_pct; }, false);
  s.heel_strikes = stats([](const TrialOutcome& o) { return o.heel_strikes; }, false);
  s.torque_cost_Nms = stats([](const TrialOutcome& o) { return o.torque_cost_Nms; }, false);
  s.sim_time_s = stats([](const TrialOutcome& o) { return o.sim_time_s; }, false);
  s.walking_cmt = stats([](const TrialOutcome& o) { return o.cmt; }, true);
  s.walking_cmt_net_power = stats([](const TrialOutcome& o) { return o.cmt_net_power; }, true);
  s.walking_cmt_joint_net = stats([](const TrialOutcome& o) { return o.cmt_joint_net; }, true);
  s.walking_cmt_net = stats([](const TrialOutcome& o) { return o.cmt_net; }, true);
  s.walking_speed_mps = stats([](const TrialOutcome& o) { return o.mean_speed_mps; }, true);
  s.walking_step_length_m = stats([](const TrialOutcome& o) { return o.step_length_m; }, true);
  s.walking_double_stance_pct =
      stats([](const TrialOutcome& o) { return o.double_stance_pct; }, true);
  return s;
}

namespace {

CsvRow trials_header_row() {
  CsvRow r;
  for (const char* n : {"trial", "seed", "fitness_m", "fell", "end_reason", "cmt", "speed_mps",
                        "step_length_m", "double_stance_pct", "heel_strikes", "torque_cost_Nms",
                        "sim_time_s"})
    r.add(n);
  return r;
}

CsvRow trials_row(int index, std::uint64_t seed, const TrialOutcome& o) {
  CsvRow r;
  r.add(index).add(std::to_string(seed)).add(o.fitness_m).add(o.fell ? 1 : 0);
  r.add(enum_name(o.reason)).add(o.cmt).add(o.mean_speed_mps).add(o.step_length_m);
  r.add(o.double_stance_pct).add(o.heel_strikes).add(o.torque_cost_Nms).add(o.sim_time_s);
  return r;
}

}  // namespace

std::string trials_csv_header() { return trials_header_row().take(); }

std::string trials_csv_row(int index, std::uint64_t seed, const TrialOutcome& o) {
  return trials_row(index, seed, o).take();
}

std::string eval_csv_header() {
  return trials_header_row()
      .add("fall_cause")
      .add("stance_phases")
      .add("stance_breaks")
      .add("swing_scuffs")
      .add("cmt_net_power")
      .add("cmt_joint_net")
      .add("cmt_net")
      .take();
}

std::string eval_csv_row(int index, std::uint64_t seed, const TrialOutcome& o) {
  return trials_row(index, seed, o)
      .add(enum_name(o.fall_cause))
      .add(o.stance_phases)
      .add(o.stance_breaks)
      .add(o.swing_scuffs)
      .add(o.cmt_net_power)
      .add(o.cmt_joint_net)
      .add(o.cmt_net)
      .take();
}

}  // namespace lrwalk::trial
