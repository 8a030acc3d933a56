// lrwalk calibrate: the normalisation measured on a non-falling trial, the behaviour unchanged.
#include "lrwalk/trial/calibrate.hpp"

#include <gtest/gtest.h>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::trial {
namespace {

TEST(Calibrate, MeasuresRangesAndKeepsTheControllersBehaviour) {
  const auto g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                        "/configs/genotypes/stand_lpd.yaml");
  TrialConfig c;
  c.terrain.preset = "flat";
  c.stall.window_s = 0.0;
  c.time_cap_s = 3.0;
  const Calibration cal = calibrate(g, c, 1, 3);
  ASSERT_TRUE(cal.found);
  EXPECT_EQ(cal.trial_index, 0);
  const auto& l = g.layout;
  for (int i = 0; i < l.num_inputs(); ++i) {
    if (i == l.bias || !(cal.hi[i] > cal.lo[i])) continue;
    // the measured range maps onto [-1, 1]
    const auto& nz = cal.genotype.normalisation;
    EXPECT_NEAR(nz.scale[i] * cal.lo[i] + nz.shift[i], -1.0, 1e-9) << l.inputs[i];
    EXPECT_NEAR(nz.scale[i] * cal.hi[i] + nz.shift[i], 1.0, 1e-9) << l.inputs[i];
  }
  // the calibrated genotype walks (here: stands) the same trial the same way
  const TrialOutcome a = run_trial_on_terrain(g, c, 1, 0);
  const TrialOutcome b = run_trial_on_terrain(cal.genotype, c, 1, 0);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_NEAR(a.distance_m, b.distance_m, 1e-6);
  EXPECT_NEAR(a.torque_cost_Nms, b.torque_cost_Nms, 1e-6 * a.torque_cost_Nms);
  // and it survives a file round trip
  EXPECT_EQ(control::genotype_to_yaml(walker::parse_genotype(control::genotype_to_yaml(cal.genotype), "m")),
            control::genotype_to_yaml(cal.genotype));
}

TEST(Calibrate, ReportsWhenEveryTrialFalls) {
  const auto g = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                        "/configs/genotypes/step_lpd.yaml");
  TrialConfig c;
  c.time_cap_s = 3.0;
  EXPECT_FALSE(calibrate(g, c, 1, 2).found);
}

}  // namespace
}  // namespace lrwalk::trial
