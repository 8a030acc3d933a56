// The rules of a trial that the 2D and the 3D walker share (Section 2.7.2): the ground it walks
// on, its joint torque budget C_tau (Eq. 4), its time cap and the stall rule. Both trial configs
// (trial.hpp's TrialConfig, trial3d/trial3d.hpp's Trial3dConfig) are made of one TrialRules, with
// the same keys in both files; and the one loader of a trial config file.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lrwalk/control/roles.hpp"
#include "lrwalk/core/config.hpp"

namespace lrwalk::trial {

/// The ground of a trial: a terrain preset (terrain/<name>.yaml: a 2D profile such as paper2d or
/// flat, a 3D heightfield such as slightly_rough, rough_max, tournament_3d) or a preset file,
/// generated anew for every trial from the trial's seed (evaluate.hpp, runner.hpp).
struct TrialTerrainConfig {
  std::string preset;
  std::optional<double> length_m;  ///< overrides the preset's length, m, > 0
  template <class V>
  void visit(V& v) {
    v("preset", preset);
    v("length", length_m, above(0, "m"));
  }
};

/// Ends a trial in which the walker stopped making progress (e.g. stands still, or shuffles on
/// the spot): the hip advanced less than min_progress in x over the last `window` seconds.
/// Not a fall: the trial ends with the distance covered so far. The hip x is sampled 50 times per
/// window (the window is rounded to a whole number of integrator steps per sample) and the rule
/// is checked at every sample from t = window on.
struct StallConfig {
  double window_s = 5.0;         ///< s, >= 0; 0 disables the rule
  double min_progress_m = 0.05;  ///< m, >= 0
  template <class V>
  void visit(V& v) {
    v("window", window_s, at_least(0, "s"));
    v("min_progress", min_progress_m, at_least(0, "m"));
  }
};

/// The shared rules. Each walker's trial config derives from it and gives the defaults of its
/// walker (2D: paper2d and 3000 N m s; 3D: slightly_rough and 1000 N m s).
struct TrialRules {
  TrialTerrainConfig terrain;
  double torque_budget_Nms = 1000;  ///< C_tau, N m s, > 0 (Section 2.7.3)
  double time_cap_s = 60;           ///< s, > 0: a walker that never spends its budget ends here
  StallConfig stall;
  /// Which leg is the stance leg while both feet touch (Section 2.4; control/roles.hpp): the
  /// trailing one (the default, the words as written) or the previous stance leg
  control::DoubleStanceRule double_stance_roles = control::DoubleStanceRule::trailing;

  /// Visits the rules' keys in the order of a trial config file: terrain, torque_budget,
  /// time_cap, then the walker's own keys that sit among them (`between(v)`: the 2D work
  /// budget), then stall and double_stance_roles.
  template <class V, class Between>
  void visit_rules(V& v, Between between) {
    v("terrain", terrain);
    v("torque_budget", torque_budget_Nms, above(0, "N m s"));
    v("time_cap", time_cap_s, above(0, "s"));
    between(v);
    v("stall", stall);
    v("double_stance_roles", double_stance_roles);
  }
  template <class V>
  void visit_rules(V& v) {
    visit_rules(v, [](V&) {});
  }

  /// The steps of a trial at the time cap with integrator step dt: time_cap / dt rounded, >= 1.
  long long max_steps(double dt_s) const {
    return std::max(1LL, std::llround(time_cap_s / dt_s));
  }
};

/// The cross-field checks of the rules of a trial config read from doc, whose keys sit under
/// key_prefix (e.g. "trial." in an experiment config): at most 1e9 steps of dt (named dt_key in
/// the message) to the time cap, and a terrain preset that load_terrain(preset) can load (a
/// failure is reported as `expected_terrain`). Throws InputError.
void check_trial_rules(const TrialRules& rules, double dt_s, const std::string& dt_key,
                       const YamlDoc& doc, const std::string& key_prefix,
                       const std::function<void(const std::string& preset)>& load_terrain,
                       const std::string& expected_terrain);

/// A preset's terrain generator parameters (terrain::Terrain2dParams or Terrain3dParams) with the
/// rules' terrain.length applied, validated (InputError on "terrain.length").
template <class TerrainParams>
TerrainParams with_terrain_length(TerrainParams params, const TrialTerrainConfig& terrain) {
  if (terrain.length_m) params.length_m = *terrain.length_m;
  validate(params, "terrain.length");
  return params;
}

/// Reads a trial config file of either walker (empty path: the built-in defaults, named
/// defaults_name in messages) with `--set key=value` overrides, and runs check(config, doc, "")
/// on it. Throws InputError naming file, line and key.
template <class TrialConfigT, class Check>
TrialConfigT load_trial_config_file(const std::string& path,
                                    const std::vector<std::string>& overrides,
                                    const std::string& defaults_name, Check check) {
  YamlDoc doc = path.empty() ? parse_yaml_text("{}", defaults_name) : load_yaml_file(path);
  for (const auto& o : overrides) apply_override(doc, o);
  TrialConfigT c = read_config<TrialConfigT>(doc);
  check(c, doc, "");
  return c;
}

}  // namespace lrwalk::trial
