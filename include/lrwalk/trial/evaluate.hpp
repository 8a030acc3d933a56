// A genotype evaluated on many random terrains (Section 3.3: the tournament winner is tested on
// 1000 fitness evaluations), in parallel, and the statistics the paper reports over them:
// fall percentage, C_mt (Table 4), speed, step length and double stance (Table 5).
//
// Trial i walks on the terrain drawn from the stream Rng(StreamPurpose::terrain, {seed, i}); the
// trials are independent and stored by index, so the outcomes are bitwise identical for any
// number of threads.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

/// The terrain generator settings of a config: the preset's parameters with terrain.length
/// applied. Throws InputError for an unknown preset.
terrain::Terrain2dParams trial_terrain_params(const TrialConfig& config);

/// The ground of trial `index` of a run with `seed`: generate_profile(params, Rng(terrain,
/// {seed, index})).
terrain::Profile trial_terrain(const terrain::Terrain2dParams& params, std::uint64_t seed,
                               int index);

/// Runs trial `index` alone (as evaluate_on_terrains would), optionally with a kinematics sink.
TrialOutcome run_trial_on_terrain(const control::Genotype& genotype, const TrialConfig& config,
                                  std::uint64_t seed, int index, KinematicsSink* sink = nullptr);

/// Runs n_terrains trials of the genotype, trial i on trial_terrain(params, seed, i), with
/// `threads` OpenMP threads (<= 0: all, as OMP_NUM_THREADS or the core count). Result i belongs
/// to trial i. Throws std::invalid_argument for a genotype that is not a 2D genotype and
/// InputError for an unknown terrain preset.
std::vector<TrialOutcome> evaluate_on_terrains(const control::Genotype& genotype,
                                               const TrialConfig& config, std::uint64_t seed,
                                               int n_terrains, int threads);

/// Mean and standard deviation of the finite values of one metric (NaN values, the undefined
/// metrics of TrialOutcome, are left out and not counted).
struct MetricStats {
  int n = 0;          ///< finite values used
  double mean = 0.0;  ///< NaN when n == 0
  double sd = 0.0;    ///< sample standard deviation (n - 1); 0 when n == 1, NaN when n == 0
};
MetricStats metric_stats(std::span<const double> values);

/// Statistics over a set of trials. The gait metrics are also given over the non-falling trials
/// only, as in the paper's Table 5 ("100 successful walking trials").
struct TrialSummary {
  int trials = 0;
  int falls = 0;
  double fall_pct = 0.0;  ///< 100 falls / trials (the stability metric of Section 3.3)
  std::array<int, kNumEndReasons> end_reasons{};  ///< count per EndReason (enum order)
  std::array<int, kNumFallCauses> fall_causes{};  ///< count per FallCause (enum order)
  int stance_phases = 0;  ///< sum over the trials (3D)
  int stance_breaks = 0;  ///< stance phases with a contact break, sum over the trials (3D)
  int swing_scuffs = 0;   ///< swing-foot scuffs, sum over the trials (3D)
  // over all trials
  MetricStats fitness_m, distance_m, cmt, mean_speed_mps, step_length_m, double_stance_pct,
      heel_strikes, torque_cost_Nms, sim_time_s;
  MetricStats cmt_net_power, cmt_joint_net, cmt_net;  ///< the lenient readings of C_mt
  // over the trials that did not fall
  MetricStats walking_cmt, walking_speed_mps, walking_step_length_m, walking_double_stance_pct;
  MetricStats walking_cmt_net_power, walking_cmt_joint_net, walking_cmt_net;
};
TrialSummary summarise(std::span<const TrialOutcome> outcomes);

/// CSV of per-trial outcomes: trial, seed, fitness_m, fell, end_reason, cmt, speed_mps,
/// step_length_m, double_stance_pct, heel_strikes, torque_cost_Nms, sim_time_s (a run
/// directory's final_<stage>.csv).
std::string trials_csv_header();
std::string trials_csv_row(int index, std::uint64_t seed, const TrialOutcome& outcome);
/// The CSV of `lrwalk eval`: the columns above, then fall_cause, stance_phases, stance_breaks,
/// swing_scuffs, cmt_net_power, cmt_joint_net, cmt_net (TrialOutcome).
std::string eval_csv_header();
std::string eval_csv_row(int index, std::uint64_t seed, const TrialOutcome& outcome);

}  // namespace lrwalk::trial
