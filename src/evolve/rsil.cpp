#include "lrwalk/evolve/rsil.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/config.hpp"
#include "lrwalk/evolve/experiment.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::evolve {

SurvivalTable survival_frequencies(const std::vector<control::ConnectionMask>& masks) {
  SurvivalTable t;
  t.runs = static_cast<int>(masks.size());
  if (masks.empty()) return t;
  const int nn = masks[0].num_networks(), ni = masks[0].num_inputs();
  t.frequency.assign(nn, std::vector<double>(ni, 0.0));
  for (const auto& m : masks)
    for (int n = 0; n < nn; ++n)
      for (int i = 0; i < ni; ++i) t.frequency[n][i] += m(n, i) ? 1.0 : 0.0;
  for (auto& row : t.frequency)
    for (double& f : row) f /= static_cast<double>(masks.size());
  return t;
}

SurvivalTable read_survival_table(const std::string& path, const control::ChannelLayout& l,
                                  const std::string& key) {
  const YamlDoc doc = load_yaml_file(path);
  const YAML::Node t = doc.root[key];
  // a const node's missing key is an invalid node: ask IsDefined() before anything else
  if (!t.IsDefined() || !t.IsMap() || !t["frequency"].IsDefined() || !t["frequency"].IsMap())
    throw InputError(path, detail::node_line(t.IsDefined() ? t : doc.root), key,
                     "a survival table: a map '" + key + "' with 'frequency' rows (the layout of "
                     "docs/paper-results.yaml)",
                     t.IsDefined() ? detail::node_text(t) : "no key '" + key + "'");
  SurvivalTable out;
  out.runs = 0;
  out.frequency.assign(l.num_networks(), std::vector<double>(l.num_inputs(), 0.0));
  for (int i = 0; i < l.num_inputs(); ++i) {
    const YAML::Node row = t["frequency"][l.inputs[i]];
    if (!row.IsDefined() || !row.IsSequence() || static_cast<int>(row.size()) != l.num_networks())
      throw InputError(path, detail::node_line(row.IsDefined() ? row : t["frequency"]),
                       key + ".frequency." + l.inputs[i],
                       "a list of " + std::to_string(l.num_networks()) + " frequencies",
                       detail::node_text(row));
    for (int n = 0; n < l.num_networks(); ++n) {
      double f = 0;
      if (!row[n].IsScalar() || !YAML::convert<double>::decode(row[n], f) || !(f >= 0 && f <= 1))
        throw InputError(path, detail::node_line(row[n]),
                         key + ".frequency." + l.inputs[i] + "[" + std::to_string(n) + "]",
                         "a frequency in [0, 1]", detail::node_text(row[n]));
      out.frequency[n][i] = f;
    }
  }
  return out;
}

control::ConnectionMask threshold_mask(const SurvivalTable& t, const control::ChannelLayout& l,
                                       double threshold) {
  control::ConnectionMask m = control::ConnectionMask::lpd(l);
  for (int n = 0; n < l.num_networks(); ++n)
    for (int i = 0; i < l.num_inputs(); ++i)
      // >= with a rounding margin: 0.80 survives a threshold of 0.8 (40 of 50 runs)
      if (t.frequency[n][i] >= threshold - 1e-9) m.set(n, i, true);
  return m;
}

control::ConnectionMask run_final_mask(const std::string& run_dir, const std::string& stage) {
  namespace fs = std::filesystem;
  std::string name = stage;
  if (name.empty()) {
    const auto cfg = load_experiment_config((fs::path(run_dir) / "config.yaml").string());
    name = cfg.stages.back().name;
  }
  const fs::path best = fs::path(run_dir) / ("best_" + name + ".yaml");
  if (!fs::exists(best))
    throw InputError(best.string() + ": no winner of stage '" + name + "' (has the run finished?)");
  return walker::load_genotype(best.string()).mask;
}

std::string survival_table_text(const SurvivalTable& t, const control::ChannelLayout& l) {
  std::ostringstream o;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-10s", "input");
  o << buf;
  for (const auto& n : l.networks) {
    std::snprintf(buf, sizeof buf, " %12s", n.c_str());
    o << buf;
  }
  o << "\n";
  for (int i = 0; i < l.num_inputs(); ++i) {
    std::snprintf(buf, sizeof buf, "%-10s", l.inputs[i].c_str());
    o << buf;
    for (int n = 0; n < l.num_networks(); ++n) {
      std::snprintf(buf, sizeof buf, " %12.2f", t.frequency[n][i]);
      o << buf;
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace lrwalk::evolve
