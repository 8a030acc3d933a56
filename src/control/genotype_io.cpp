#include "lrwalk/control/genotype_io.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lrwalk/core/config.hpp"
#include "lrwalk/core/data_dir.hpp"
#include "lrwalk/core/io.hpp"

namespace lrwalk::control {

namespace {

constexpr int kFormatVersion = 1;
const std::set<std::string> kTopKeys = {"lrwalk_genotype", "model",      "mask",
                                        "output",          "gait_initiation", "t_init", "output_scale",
                                        "learning_rates",  "normalisation", "walk",
                                        "init",            "pd_gains",   "comment"};

// located errors and typed reads for one document
struct Reader {
  const YamlDoc& doc;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& expected,
                         const std::string& actual) const {
    throw InputError(doc.file, detail::node_line(n), key, expected, actual);
  }
  double number(const YAML::Node& n, const std::string& key) const {
    double x = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, x) || !std::isfinite(x))
      fail(n, key, "a finite number", detail::node_text(n));
    return x;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "a name", detail::node_text(n));
    return n.Scalar();
  }
  // the map under key (an empty node when absent and not required)
  YAML::Node map(const YAML::Node& parent, const std::string& key, bool required) const {
    YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
      if (required) fail(parent, key, "a map '" + key + "'", "nothing");
      return YAML::Node();
    }
    if (!n.IsMap()) fail(n, key, "a map", detail::node_text(n));
    return n;
  }
  // {network: value} for every network of the layout
  template <class F>
  void per_network(const YAML::Node& node, const std::string& path, const ChannelLayout& l,
                   F&& each) const {
    std::set<int> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const int n = l.network_index(name);
      if (n < 0)
        fail(it->first, path + "." + name, "a network (" + join(l.networks) + ")",
             "'" + name + "'");
      seen.insert(n);
      each(n, it->second, path + "." + name);
    }
    for (int n = 0; n < l.num_networks(); ++n)
      if (!seen.count(n))
        fail(node, path, "an entry for every network (" + join(l.networks) + ")",
             "none for '" + l.networks[n] + "'");
  }
};

// {network: {input: weight}}: with define_mask the keys present define the connections,
// otherwise every key must be a connection of the mask
void read_weights(const Reader& r, const YAML::Node& node, const std::string& path,
                  const ChannelLayout& l, WeightMatrix& w, ConnectionMask& mask, bool define_mask) {
  r.per_network(node, path, l, [&](int n, const YAML::Node& row, const std::string& key) {
    if (!row.IsMap()) r.fail(row, key, "a map of input: weight", detail::node_text(row));
    std::set<int> seen;
    for (auto it = row.begin(); it != row.end(); ++it) {
      const std::string in = it->first.as<std::string>();
      const int i = l.input_index(in);
      const std::string k = key + "." + in;
      if (i < 0) r.fail(it->first, k, "an input (" + join(l.inputs) + ")", "'" + in + "'");
      if (define_mask) mask.set(n, i, true);
      else if (!mask(n, i))
        r.fail(it->first, k, "a connection listed under 'walk'", "'" + in + "' not connected");
      seen.insert(i);
      w(n, i) = r.number(it->second, k);
    }
    if (!define_mask)
      for (int i = 0; i < l.num_inputs(); ++i)
        if (mask(n, i) && !seen.count(i))
          r.fail(row, key, "the same connections as 'walk'", "'" + l.inputs[i] + "' missing");
  });
}

std::filesystem::path masks_dir() {
  if (const char* d = std::getenv("LRWALK_MASK_DIR")) return d;
  return data_path("configs/masks");
}

std::string fmt(double x) { return format_double(x); }

}  // namespace

Genotype parse_genotype(const std::string& text, const std::string& name, KnownLayouts layouts) {
  const YamlDoc doc = parse_yaml_text(text, name);
  const Reader r{doc};
  const YAML::Node& root = doc.root;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!kTopKeys.count(k))
      r.fail(it->first, k, "a genotype key (model, mask, output, walk, ...)", "unknown key '" + k + "'");
  }
  // format and model
  const YAML::Node version = root["lrwalk_genotype"];
  if (!version.IsDefined() || r.number(version, "lrwalk_genotype") != kFormatVersion)
    r.fail(version.IsDefined() ? version : root, "lrwalk_genotype",
           "format version " + std::to_string(kFormatVersion), detail::node_text(version));
  const std::string model = root["model"].IsDefined() ? r.text(root["model"], "model") : "2d";
  const ChannelLayout* layout = nullptr;
  std::string kinds;
  for (const ChannelLayout* known : layouts) {
    if (known->model == model) layout = known;
    kinds += (kinds.empty() ? "" : " or ") + known->model;
  }
  if (!layout) r.fail(root["model"], "model", "a model kind (" + kinds + ")", "'" + model + "'");
  const ChannelLayout& l = *layout;

  // output mode and initiation
  OutputMode output = OutputMode::torque;
  if (root["output"].IsDefined()) {
    const std::string o = r.text(root["output"], "output");
    if (o == "torque") output = OutputMode::torque;
    else if (o == "angle") output = OutputMode::angle;
    else r.fail(root["output"], "output", "torque | angle", "'" + o + "'");
  }
  bool gait_initiation = l.model == "2d";
  if (root["gait_initiation"].IsDefined() &&
      !YAML::convert<bool>::decode(root["gait_initiation"], gait_initiation))
    r.fail(root["gait_initiation"], "gait_initiation", "true or false",
           detail::node_text(root["gait_initiation"]));

  Genotype g = Genotype::zeros(l, ConnectionMask(l.num_networks(), l.num_inputs(), false), output,
                               gait_initiation);
  if (root["output_scale"].IsDefined()) {
    g.output_scale = r.number(root["output_scale"], "output_scale");
    if (!(g.output_scale > 0.0))
      r.fail(root["output_scale"], "output_scale", "a scale > 0 (N m or rad per unit output)",
             root["output_scale"].Scalar());
  }
  // walking weights define the connections
  read_weights(r, r.map(root, "walk", true), "walk", l, g.w_walk, g.mask, true);
  if (!g.mask.has_all_local(l))
    r.fail(root["walk"], "walk", "every network to keep its local angle, local rate and bias",
           "a network without them");
  // the mask name must agree with the connections
  g.mask_name = root["mask"].IsDefined() ? r.text(root["mask"], "mask") : "custom";
  if (g.mask_name != "custom") {
    ConnectionMask named;
    try {
      named = mask_by_name(g.mask_name, l);
    } catch (const InputError& e) {
      r.fail(root["mask"], "mask", "lpd, fil, custom or a mask file", e.what());
    }
    if (!(named == g.mask))
      r.fail(root["mask"], "mask", "the connections under 'walk' to be those of mask '" +
                                       g.mask_name + "' (or mask: custom)",
             std::to_string(g.mask.count()) + " connections, the mask has " +
                 std::to_string(named.count()));
  }
  if (gait_initiation) {
    read_weights(r, r.map(root, "init", true), "init", l, g.w_init, g.mask, false);
    if (!root["t_init"].IsDefined()) r.fail(root, "t_init", "t_init in [0, 2] s", "nothing");
    g.t_init_s = r.number(root["t_init"], "t_init");
    if (!(g.t_init_s >= 0.0 && g.t_init_s <= 2.0))
      r.fail(root["t_init"], "t_init", "a number in [0, 2] s", root["t_init"].Scalar());
  } else if (root["init"].IsDefined() || root["t_init"].IsDefined()) {
    r.fail(root["init"].IsDefined() ? root["init"] : root["t_init"], "init",
           "no initiation weights (gait_initiation: false)", "init or t_init given");
  }
  // learning rates
  if (const YAML::Node lr = r.map(root, "learning_rates", false); lr.IsDefined())
    r.per_network(lr, "learning_rates", l, [&](int n, const YAML::Node& v, const std::string& k) {
      g.learning_rate[n] = r.number(v, k);
      if (!(g.learning_rate[n] > 0.0)) r.fail(v, k, "a learning rate > 0", v.Scalar());
    });
  // normalisation (inputs not listed keep the defaults; the bias is never normalised)
  if (const YAML::Node nz = r.map(root, "normalisation", false); nz.IsDefined())
    for (auto it = nz.begin(); it != nz.end(); ++it) {
      const std::string in = it->first.as<std::string>();
      const std::string k = "normalisation." + in;
      const int i = l.input_index(in);
      if (i < 0 || i == l.bias)
        r.fail(it->first, k, "an input other than bias (" + join(l.inputs) + ")", "'" + in + "'");
      if (!it->second.IsMap() || !it->second["scale"].IsDefined() || !it->second["shift"].IsDefined() ||
          it->second.size() != 2)
        r.fail(it->second, k, "{scale: ..., shift: ...}", detail::node_text(it->second));
      g.normalisation.scale[i] = r.number(it->second["scale"], k + ".scale");
      g.normalisation.shift[i] = r.number(it->second["shift"], k + ".shift");
      if (g.normalisation.scale[i] == 0.0)
        r.fail(it->second["scale"], k + ".scale", "a non-zero scale", "0");
    }
  // PD gains of the angle output
  if (output == OutputMode::angle) {
    r.per_network(r.map(root, "pd_gains", true), "pd_gains", l,
                  [&](int n, const YAML::Node& v, const std::string& k) {
                    if (!v.IsMap() || !v["kp"].IsDefined() || !v["kd"].IsDefined() || v.size() != 2)
                      r.fail(v, k, "{kp: ..., kd: ...}", detail::node_text(v));
                    g.kp[n] = r.number(v["kp"], k + ".kp");
                    g.kd[n] = r.number(v["kd"], k + ".kd");
                  });
  } else if (root["pd_gains"].IsDefined()) {
    r.fail(root["pd_gains"], "pd_gains", "no PD gains with output: torque", "pd_gains given");
  }
  try {
    g.check();
  } catch (const std::invalid_argument& e) {
    throw InputError(doc.file, 0, "", "a consistent genotype", e.what());
  }
  return g;
}

Genotype load_genotype(const std::string& path, KnownLayouts layouts) {
  std::string text;
  if (!read_text_file(path, text)) throw InputError(path + ": cannot open genotype file");
  return parse_genotype(text, path, layouts);
}

// A mask file that only resolves from where the experiment ran becomes `custom` (the run
// directory's config.yaml names the file). Reading the line back gives the same line, so a
// resumed run writes the same bytes as one never stopped.
std::string portable_mask_name(const std::string& name, const ConnectionMask& mask,
                               const ChannelLayout& layout) {
  if (name == "lpd" || name == "fil" || name == "custom") return name;
  const std::filesystem::path as_path = name;
  if (as_path.extension() != ".yaml" && !as_path.has_parent_path()) return name;  // a shipped name
  const std::filesystem::path shipped = masks_dir() / (as_path.stem().string() + ".yaml");
  try {
    if (std::filesystem::exists(shipped) && load_mask(shipped.string(), layout) == mask)
      return as_path.stem().string();
  } catch (const InputError&) {
    // not a mask of this layout: written as custom below
  }
  return "custom";
}

std::string genotype_to_yaml(const Genotype& g) {
  const auto& l = g.layout;
  std::ostringstream o;
  o << "# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).\n"
    << "# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).\n";
  o << "lrwalk_genotype: " << kFormatVersion << "\n";
  o << "model: " << l.model << "\n";
  o << "mask: " << portable_mask_name(g.mask_name, g.mask, g.layout) << "\n";
  o << "output: " << enum_name(g.output) << "\n";
  o << "output_scale: " << fmt(g.output_scale) << "   # "
    << (g.output == OutputMode::torque ? "N m" : "rad") << " per unit of network output\n";
  o << "gait_initiation: " << (g.gait_initiation ? "true" : "false") << "\n";
  if (g.gait_initiation) o << "t_init: " << fmt(g.t_init_s) << "\n";
  o << "learning_rates: {";
  for (int n = 0; n < l.num_networks(); ++n)
    o << (n ? ", " : "") << l.networks[n] << ": " << fmt(g.learning_rate[n]);
  o << "}\n";
  if (g.output == OutputMode::angle) {
    o << "pd_gains:\n";
    for (int n = 0; n < l.num_networks(); ++n)
      o << "  " << l.networks[n] << ": {kp: " << fmt(g.kp[n]) << ", kd: " << fmt(g.kd[n]) << "}\n";
  }
  o << "normalisation:\n";
  for (int i = 0; i < l.num_inputs(); ++i)
    if (i != l.bias)
      o << "  " << l.inputs[i] << ": {scale: " << fmt(g.normalisation.scale[i])
        << ", shift: " << fmt(g.normalisation.shift[i]) << "}\n";
  auto weights = [&](const char* key, const WeightMatrix& w) {
    o << key << ":\n";
    for (int n = 0; n < l.num_networks(); ++n) {
      o << "  " << l.networks[n] << ": {";
      bool first = true;
      for (int i = 0; i < l.num_inputs(); ++i)
        if (g.mask(n, i)) {
          o << (first ? "" : ", ") << l.inputs[i] << ": " << fmt(w(n, i));
          first = false;
        }
      o << "}\n";
    }
  };
  weights("walk", g.w_walk);
  if (g.gait_initiation) weights("init", g.w_init);
  return o.str();
}

void save_genotype(const Genotype& g, const std::string& path) {
  write_file_atomic(path, genotype_to_yaml(g));
}

ConnectionMask load_mask(const std::string& path, const ChannelLayout& l) {
  const YamlDoc doc = load_yaml_file(path);
  const Reader r{doc};
  for (auto it = doc.root.begin(); it != doc.root.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (k != "model" && k != "networks" && k != "mask" && k != "comment")
      r.fail(it->first, k, "model, networks or mask", "unknown key '" + k + "'");
  }
  if (doc.root["model"].IsDefined() && r.text(doc.root["model"], "model") != l.model)
    r.fail(doc.root["model"], "model", "model " + l.model, doc.root["model"].Scalar());
  // column order: the layout's networks unless a header names them
  std::vector<int> column(l.num_networks());
  for (int n = 0; n < l.num_networks(); ++n) column[n] = n;
  if (const YAML::Node h = doc.root["networks"]; h.IsDefined()) {
    if (!h.IsSequence() || static_cast<int>(h.size()) != l.num_networks())
      r.fail(h, "networks", "a list of the " + std::to_string(l.num_networks()) + " networks",
             detail::node_text(h));
    for (std::size_t c = 0; c < h.size(); ++c) {
      column[c] = l.network_index(r.text(h[c], "networks"));
      if (column[c] < 0)
        r.fail(h[c], "networks", "a network (" + join(l.networks) + ")", h[c].Scalar());
    }
  }
  const YAML::Node table = r.map(doc.root, "mask", true);
  ConnectionMask m(l.num_networks(), l.num_inputs(), false);
  std::set<int> seen;
  for (auto it = table.begin(); it != table.end(); ++it) {
    const std::string in = it->first.as<std::string>();
    const int i = l.input_index(in);
    const std::string k = "mask." + in;
    if (i < 0) r.fail(it->first, k, "an input (" + join(l.inputs) + ")", "'" + in + "'");
    if (!it->second.IsSequence() || static_cast<int>(it->second.size()) != l.num_networks())
      r.fail(it->second, k, "a list of " + std::to_string(l.num_networks()) + " values 0 or 1",
             detail::node_text(it->second));
    for (std::size_t c = 0; c < it->second.size(); ++c) {
      const double v = r.number(it->second[c], k);
      if (v != 0.0 && v != 1.0) r.fail(it->second[c], k, "0 or 1", it->second[c].Scalar());
      m.set(column[c], i, v == 1.0);
    }
    seen.insert(i);
  }
  for (int i = 0; i < l.num_inputs(); ++i)
    if (!seen.count(i)) r.fail(table, "mask", "a row for every input", "no row '" + l.inputs[i] + "'");
  if (!m.has_all_local(l))
    r.fail(table, "mask", "every local angle, local rate and bias connected", "one missing");
  return m;
}

std::string mask_to_yaml(const ConnectionMask& m, const ChannelLayout& l,
                         const std::string& comment) {
  std::ostringstream o;
  if (!comment.empty()) {
    std::istringstream c(comment);
    for (std::string line; std::getline(c, line);) o << "# " << line << "\n";
  }
  o << "model: " << l.model << "\n";
  o << "networks: [" << join(l.networks) << "]\n";
  o << "mask:\n";
  for (int i = 0; i < l.num_inputs(); ++i) {
    o << "  " << l.inputs[i] << ":" << std::string(10 - std::min<std::size_t>(9, l.inputs[i].size()), ' ') << "[";
    for (int n = 0; n < l.num_networks(); ++n) o << (n ? ", " : "") << (m(n, i) ? 1 : 0);
    o << "]\n";
  }
  return o.str();
}

ConnectionMask mask_by_name(const std::string& name, const ChannelLayout& l) {
  if (name == "lpd") return ConnectionMask::lpd(l);
  if (name == "fil") return ConnectionMask::fil(l);
  std::filesystem::path p = name;
  if (!std::filesystem::exists(p)) p = masks_dir() / (name + ".yaml");
  if (!std::filesystem::exists(p))
    throw InputError("mask '" + name + "': no such mask (lpd, fil, or a file in " +
                     masks_dir().string() + ")");
  return load_mask(p.string(), l);
}

}  // namespace lrwalk::control
