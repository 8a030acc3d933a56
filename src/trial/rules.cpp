#include "lrwalk/trial/rules.hpp"

namespace lrwalk::trial {

void check_trial_rules(const TrialRules& r, double dt_s, const std::string& dt_key,
                       const YamlDoc& doc, const std::string& prefix,
                       const std::function<void(const std::string&)>& load_terrain,
                       const std::string& expected_terrain) {
  if (r.time_cap_s / dt_s > 1e9)
    fail_at_key(doc, prefix + "time_cap", "at most 1e9 steps of " + dt_key,
                std::to_string(r.time_cap_s) + " s");
  try {
    load_terrain(r.terrain.preset);
  } catch (const InputError& e) {
    fail_at_key(doc, prefix + "terrain.preset", expected_terrain, e.what());
  }
}

}  // namespace lrwalk::trial
