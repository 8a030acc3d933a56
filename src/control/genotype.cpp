#include "lrwalk/control/genotype.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace lrwalk::control {

Normalisation Normalisation::from_ranges(const std::vector<double>& lo,
                                         const std::vector<double>& hi) {
  Normalisation n;
  n.scale.resize(lo.size());
  n.shift.resize(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const double span = hi[i] - lo[i];
    if (!(span > 0.0)) {
      n.scale[i] = 1.0;
      n.shift[i] = 0.0;
    } else {
      n.scale[i] = 2.0 / span;
      n.shift[i] = -(hi[i] + lo[i]) / span;
    }
  }
  return n;
}

Normalisation Normalisation::defaults(const ChannelLayout& layout) {
  constexpr double pi = std::numbers::pi;
  // physical ranges of the channels (rad, rad/s): joint limits of Table 2 for joint angles,
  // generous bounds seen in walking for absolute angles and rates
  static const std::map<std::string, std::pair<double, double>> range = {
      {"phi_b", {-0.5, 0.5}},          {"dphi_b", {-3, 3}},
      {"phi_t_st", {-1.0, 1.0}},       {"dphi_t_st", {-4, 4}},
      {"phi_il", {-1.5, 1.5}},         {"dphi_il", {-10, 10}},
      {"phi_k_st", {-pi / 2, 0}},      {"dphi_k_st", {-15, 15}},
      {"phi_k_sw", {-pi / 2, 0}},      {"dphi_k_sw", {-15, 15}},
      {"phi_a_st", {-pi / 4, pi / 4}}, {"dphi_a_st", {-10, 10}},
      {"phi_a_sw", {-pi / 4, pi / 4}}, {"dphi_a_sw", {-10, 10}},
      {"phi_roll", {-0.3, 0.3}},       {"dphi_roll", {-3, 3}},
      {"phi_yaw", {-0.3, 0.3}},        {"dphi_yaw", {-3, 3}},
      {"phi_add", {-0.3, 0.3}},        {"dphi_add", {-3, 3}},
      {"phi_ar_st", {-0.3, 0.3}},      {"dphi_ar_st", {-5, 5}},
      {"phi_ar_sw", {-0.3, 0.3}},      {"dphi_ar_sw", {-5, 5}},
      {"DS", {0, 1}},
  };
  std::vector<double> lo(layout.inputs.size(), 0.0), hi(layout.inputs.size(), 0.0);
  for (std::size_t i = 0; i < layout.inputs.size(); ++i) {
    const auto it = range.find(layout.inputs[i]);
    if (static_cast<int>(i) == layout.bias) continue;  // bias: scale 1, shift 0
    const auto r = it == range.end() ? std::pair{-1.0, 1.0} : it->second;
    lo[i] = r.first;
    hi[i] = r.second;
  }
  return from_ranges(lo, hi);
}

Genotype Genotype::zeros(const ChannelLayout& layout, const ConnectionMask& mask,
                         OutputMode output, bool gait_initiation) {
  Genotype g;
  g.layout = layout;
  g.mask = mask;
  g.mask_name = mask == ConnectionMask::lpd(layout)   ? "lpd"
                : mask == ConnectionMask::fil(layout) ? "fil"
                                                      : "custom";
  g.output = output;
  g.output_scale = output == OutputMode::torque ? 100.0 : 1.0;
  g.normalisation = Normalisation::defaults(layout);
  const int n = layout.num_networks(), m = layout.num_inputs();
  g.w_walk = WeightMatrix::Zero(n, m);
  g.w_init = WeightMatrix::Zero(n, m);
  g.gait_initiation = gait_initiation;
  g.learning_rate.assign(n, 1.0);
  if (output == OutputMode::angle) {
    g.kp.assign(n, 0.0);
    g.kd.assign(n, 0.0);
  }
  return g;
}

void Genotype::apply_mask() {
  for (int n = 0; n < mask.num_networks(); ++n)
    for (int i = 0; i < mask.num_inputs(); ++i)
      if (!mask(n, i)) w_walk(n, i) = w_init(n, i) = 0.0;
}

void Genotype::check() const {
  const int n = layout.num_networks(), m = layout.num_inputs();
  auto fail = [](const std::string& s) { throw std::invalid_argument(s); };
  if (mask.num_networks() != n || mask.num_inputs() != m) fail("mask size does not match layout");
  if (w_walk.rows() != n || w_walk.cols() != m) fail("walking weights size does not match layout");
  if (w_init.rows() != n || w_init.cols() != m) fail("initiation weights size does not match layout");
  if (static_cast<int>(normalisation.scale.size()) != m ||
      static_cast<int>(normalisation.shift.size()) != m)
    fail("normalisation size does not match layout");
  if (static_cast<int>(learning_rate.size()) != n) fail("one learning rate per network expected");
  if (output == OutputMode::angle &&
      (static_cast<int>(kp.size()) != n || static_cast<int>(kd.size()) != n))
    fail("angle output needs kp and kd per network");
  if (!(output_scale > 0.0) || !std::isfinite(output_scale)) fail("output_scale must be > 0");
  if (!mask.has_all_local(layout)) fail("the mask must keep every local angle, rate and bias");
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < m; ++i) {
      if (!std::isfinite(w_walk(a, i)) || !std::isfinite(w_init(a, i))) fail("non-finite weight");
      if (!mask(a, i) && (w_walk(a, i) != 0.0 || w_init(a, i) != 0.0))
        fail("weight " + layout.networks[a] + "." + layout.inputs[i] + " is masked but not zero");
    }
  if (gait_initiation && !(t_init_s >= 0.0 && t_init_s <= 2.0)) fail("t_init outside [0, 2] s");
  for (double a : learning_rate)
    if (!(a > 0.0) || !std::isfinite(a)) fail("learning rates must be > 0");
}

WeightMatrix pd_equivalent_weights(const ChannelLayout& l, const Normalisation& nz,
                                   const std::vector<double>& kp, const std::vector<double>& kd,
                                   const std::vector<double>& set_point, double output_scale) {
  WeightMatrix w = WeightMatrix::Zero(l.num_networks(), l.num_inputs());
  for (int n = 0; n < l.num_networks(); ++n) {
    const int a = l.local_angle[n], r = l.local_rate[n];
    const double g = -static_cast<double>(l.drive_sign[n]) / output_scale;
    // tau = g (kp phi + kd phi' - kp set) with phi = (x_a - shift_a) / scale_a etc.
    w(n, a) = g * kp[n] / nz.scale[a];
    w(n, r) = g * kd[n] / nz.scale[r];
    w(n, l.bias) = -g * kp[n] * set_point[n] - w(n, a) * nz.shift[a] - w(n, r) * nz.shift[r];
  }
  return w;
}

WeightMatrix renormalise_weights(const WeightMatrix& w, const ChannelLayout& l,
                                 const Normalisation& from, const Normalisation& to) {
  WeightMatrix out = w;
  for (int n = 0; n < w.rows(); ++n) {
    double bias_shift = 0.0;
    for (int i = 0; i < w.cols(); ++i) {
      if (i == l.bias || w(n, i) == 0.0) continue;
      // W x = W a/a' (x' - b') + W b
      const double ratio = from.scale[i] / to.scale[i];
      out(n, i) = w(n, i) * ratio;
      bias_shift += w(n, i) * (from.shift[i] - ratio * to.shift[i]);
    }
    out(n, l.bias) += bias_shift;
  }
  return out;
}

std::vector<Gene> gene_layout(const Genotype& g) {
  std::vector<Gene> genes;
  const auto& l = g.layout;
  auto weights = [&](Gene::Kind kind, const char* prefix) {
    for (int n = 0; n < l.num_networks(); ++n)
      for (int i = 0; i < l.num_inputs(); ++i)
        if (g.mask(n, i))
          genes.push_back({kind, n, i, std::string(prefix) + "." + l.networks[n] + "." + l.inputs[i]});
  };
  weights(Gene::Kind::walk, "walk");
  if (g.gait_initiation) {
    weights(Gene::Kind::init, "init");
    genes.push_back({Gene::Kind::t_init, -1, -1, "t_init"});
  }
  for (int n = 0; n < l.num_networks(); ++n)
    genes.push_back({Gene::Kind::learning_rate, n, -1, "alpha." + l.networks[n]});
  if (g.output == OutputMode::angle)
    for (int n = 0; n < l.num_networks(); ++n) {
      genes.push_back({Gene::Kind::kp, n, -1, "kp." + l.networks[n]});
      genes.push_back({Gene::Kind::kd, n, -1, "kd." + l.networks[n]});
    }
  return genes;
}

double gene_value(const Genotype& g, const Gene& e) {
  switch (e.kind) {
    case Gene::Kind::walk: return g.w_walk(e.network, e.input);
    case Gene::Kind::init: return g.w_init(e.network, e.input);
    case Gene::Kind::t_init: return g.t_init_s;
    case Gene::Kind::learning_rate: return g.learning_rate[e.network];
    case Gene::Kind::kp: return g.kp[e.network];
    case Gene::Kind::kd: return g.kd[e.network];
  }
  return 0.0;
}

void set_gene_value(Genotype& g, const Gene& e, double v) {
  switch (e.kind) {
    case Gene::Kind::walk: g.w_walk(e.network, e.input) = v; break;
    case Gene::Kind::init: g.w_init(e.network, e.input) = v; break;
    case Gene::Kind::t_init: g.t_init_s = v; break;
    case Gene::Kind::learning_rate: g.learning_rate[e.network] = v; break;
    case Gene::Kind::kp: g.kp[e.network] = v; break;
    case Gene::Kind::kd: g.kd[e.network] = v; break;
  }
}

}  // namespace lrwalk::control
