// The hand-built genotypes in configs/genotypes/ do what their headers say.
#include <gtest/gtest.h>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk::trial {
namespace {

const std::string kDir = std::string(LRWALK_SOURCE_DIR) + "/configs/genotypes/";

TEST(ShippedGenotypes, StandLpdStandsOnFlatGroundForTheWholeTimeCap) {
  const auto g = walker::load_genotype(kDir + "stand_lpd.yaml");
  EXPECT_EQ(g.mask_name, "lpd");
  TrialConfig c;
  c.terrain.preset = "flat";
  c.stall.window_s = 0.0;
  c.time_cap_s = 30.0;
  const auto out = evaluate_on_terrains(g, c, 1, 2, 2);
  for (const auto& o : out) {
    EXPECT_FALSE(o.fell);
    EXPECT_EQ(o.reason, EndReason::time_cap);
    EXPECT_NEAR(o.sim_time_s, 30.0, 1e-6);
    EXPECT_LT(std::abs(o.distance_m), 0.05);
  }
}

TEST(ShippedGenotypes, StepLpdTakesOneRealStepByGaitInitiation) {
  const auto g = walker::load_genotype(kDir + "step_lpd.yaml");
  EXPECT_TRUE(g.gait_initiation);
  TrialConfig c;  // paper2d terrain: the first step lands on the flat start
  const auto out = evaluate_on_terrains(g, c, 1, 4, 2);
  for (const auto& o : out) {
    EXPECT_GE(o.heel_strikes, 1);
    EXPECT_GT(o.distance_m, 0.5);
  }
}

}  // namespace
}  // namespace lrwalk::trial
