#include "lrwalk/trial/calibrate.hpp"

#include <algorithm>
#include <limits>

#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial/sensors.hpp"

namespace lrwalk::trial {

namespace {
// records the range of every sensor channel the controller saw
class RangeSink final : public KinematicsSink {
 public:
  explicit RangeSink(int n)
      : lo(n, std::numeric_limits<double>::infinity()),
        hi(n, -std::numeric_limits<double>::infinity()),
        raw_(n) {}
  void record(const KinematicsSample& s) override {
    trial::sense(s.q, s.qd, s.roles, raw_);
    for (std::size_t i = 0; i < raw_.size(); ++i) {
      lo[i] = std::min(lo[i], raw_[i]);
      hi[i] = std::max(hi[i], raw_[i]);
    }
  }
  std::vector<double> lo, hi;

 private:
  std::vector<double> raw_;
};
}  // namespace

Calibration calibrate(const control::Genotype& g, const TrialConfig& config, std::uint64_t seed,
                      int max_trials) {
  Calibration c;
  c.genotype = g;
  const int n = g.layout.num_inputs();
  for (int k = 0; k < max_trials; ++k) {
    RangeSink sink(n);
    const TrialOutcome o = run_trial_on_terrain(g, config, seed, k, &sink);
    if (o.fell) continue;
    c.found = true;
    c.trial_index = k;
    c.lo = sink.lo;
    c.hi = sink.hi;
    // the bias keeps scale 1, shift 0; a channel that never changed (e.g. DS in a trial without
    // double stance) keeps its old normalisation
    control::Normalisation nz = g.normalisation;
    const control::Normalisation measured = control::Normalisation::from_ranges(c.lo, c.hi);
    for (int i = 0; i < n; ++i)
      if (i != g.layout.bias && c.hi[i] > c.lo[i]) {
        nz.scale[i] = measured.scale[i];
        nz.shift[i] = measured.shift[i];
      }
    c.genotype.w_walk = control::renormalise_weights(g.w_walk, g.layout, g.normalisation, nz);
    c.genotype.w_init = control::renormalise_weights(g.w_init, g.layout, g.normalisation, nz);
    c.genotype.normalisation = nz;
    break;
  }
  return c;
}

}  // namespace lrwalk::trial
