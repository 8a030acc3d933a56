// Golden regressions: shipped genotypes on fixed terrains give these exact bits. A change that
// moves any of them changes every evolved result, so it must be deliberate (update the values
// and say why in the commit). The 2D values were produced by the session-1 code (commit
// d2172f7) and are unchanged by the later refactors; the 3D values by the first 3D version.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/evaluate.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk {
namespace {

struct Golden {
  double fitness_m, torque_cost_Nms, sim_time_s;
  trial::EndReason reason;
};

void expect_golden(const trial::TrialOutcome& o, const Golden& g, int i) {
  SCOPED_TRACE("trial " + std::to_string(i));
  EXPECT_EQ(o.fitness_m, g.fitness_m);  // exact: the same bits
  EXPECT_EQ(o.torque_cost_Nms, g.torque_cost_Nms);
  EXPECT_EQ(o.sim_time_s, g.sim_time_s);
  EXPECT_EQ(o.reason, g.reason);
}

// the first three trials of an evaluation
void expect_golden(const std::vector<trial::TrialOutcome>& out, const Golden (&golden)[3]) {
  ASSERT_GE(out.size(), 3u);
  for (int i = 0; i < 3; ++i) expect_golden(out[static_cast<std::size_t>(i)], golden[i], i);
}

const std::string kRoot = LRWALK_SOURCE_DIR;

// lrwalk eval configs/genotypes/paper2d/<file> -n 3 --seed 5 (with cfg's --set)
void expect_shipped_2d(const std::string& file, const trial::TrialConfig& cfg,
                       const Golden (&golden)[3]) {
  SCOPED_TRACE(file);
  const auto g = walker::load_genotype(kRoot + "/configs/genotypes/paper2d/" + file);
  expect_golden(trial::evaluate_on_terrains(g, cfg, 5, 3, 2), golden);
}

// lrwalk eval docs/results/paper_lpd_winner_seed1.yaml -n 6 --seed 5 --set model.hip_limit.kp=100
//   --set model.hip_limit.kd=5 (and knee 300/15, ankle 5/0.25) (trials 0, 1, 2): the session-1
// winner, evolved and pinned with Table 2's joint-limit gains as printed
TEST(Golden, PaperLpdWinnerOnPaperTerrain) {
  const auto g = walker::load_genotype(kRoot + "/docs/results/paper_lpd_winner_seed1.yaml");
  const auto cfg = trial::load_trial_config(
      "", {"model.hip_limit.kp=100", "model.hip_limit.kd=5", "model.knee_limit.kp=300",
           "model.knee_limit.kd=15", "model.ankle_limit.kp=5", "model.ankle_limit.kd=0.25"});
  const Golden golden[] = {
      {8.202721671822905, 1175.102806958274, 5.454400000002662, trial::EndReason::flight},
      {17.390012786450118, 2048.8222765586384, 9.785200000003872, trial::EndReason::flight},
      {26.069140202544467, 3000.004222124585, 14.322199999993298, trial::EndReason::budget}};
  expect_golden(trial::evaluate_on_terrains(g, cfg, 5, 3, 2), golden);
}

// lrwalk eval configs/genotypes/paper2d/lpd_seed<S>.yaml -n 3 --seed 5: the shipped LPD winners
// of the paper pipeline (session 3 defaults: 10x Table 2 limit gains; seed 4 from
// pipeline_both.yaml, whose LPD stage is the paper's, session 9)
TEST(Golden, ShippedPaper2dLpdWinners) {
  const Golden seed2[] = {
      {8.153940185898039, 1014.0360632845188, 5.298800000002333, trial::EndReason::flight},
      {26.797504606870138, 3000.0048187507255, 15.71599999999005, trial::EndReason::budget},
      {13.676205867288258, 1614.1261144195137, 8.651600000006514, trial::EndReason::flight}};
  const Golden seed3[] = {
      {8.88781493876002, 1074.616477113952, 5.737400000003259, trial::EndReason::hip_low},
      {27.162749081878445, 3000.015503582087, 15.344799999990915, trial::EndReason::budget},
      {26.17246795689904, 3000.003869135988, 15.58259999999036, trial::EndReason::budget}};
  const Golden seed4[] = {
      {8.193804026192486, 1045.5107486293223, 5.5098000000027785, trial::EndReason::flight},
      {26.794503280443685, 3000.0940751442968, 15.44979999999067, trial::EndReason::budget},
      {25.391253631964556, 3000.0213726663223, 15.72919999999002, trial::EndReason::budget}};
  expect_shipped_2d("lpd_seed2.yaml", trial::TrialConfig{}, seed2);
  expect_shipped_2d("lpd_seed3.yaml", trial::TrialConfig{}, seed3);
  expect_shipped_2d("lpd_seed4.yaml", trial::TrialConfig{}, seed4);
}

// lrwalk eval configs/genotypes/paper2d/<file> -n 3 --seed 5 --set torque_budget=1000: the shipped
// FIL walkers: fil_best.yaml (session 8, docs/REPRODUCTION.md E9), the FIL winners of the paper
// pipeline, seeds 2 and 3 (sessions 6 and 7: 500 LPD + 3000 FIL generations), seed 3's
// post-pruning (SIL) winner (session 7), and the FIL winner of pipeline_both.yaml, seed 4
// (session 10)
TEST(Golden, ShippedPaper2dFilWalkers) {
  const Golden best[] = {
      {17.745018785641992, 1000.0258578989839, 11.655399999999513, trial::EndReason::budget},
      {17.93137945308671, 975.349660949341, 11.50699999999986, trial::EndReason::flight},
      {17.208233305042437, 1000.0184572970605, 11.542999999999775, trial::EndReason::budget}};
  const Golden seed2[] = {
      {14.08137258506776, 821.3810110164525, 8.31900000000729, trial::EndReason::flight},
      {3.0891510177654027, 188.49059245163866, 2.3269999999997766, trial::EndReason::flight},
      {20.109010580610477, 1000.0033157893248, 12.015199999998675, trial::EndReason::budget}};
  const Golden seed3[] = {
      {18.90308454211144, 1000.0050436497802, 11.601999999999638, trial::EndReason::budget},
      {17.848710038285386, 905.8814599517633, 10.547200000002096, trial::EndReason::flight},
      {19.615082917190534, 1000.007944466945, 11.831199999999104, trial::EndReason::budget}};
  const Golden sil3[] = {
      {5.583680670926549, 334.33349379183966, 3.756799999999619, trial::EndReason::flight},
      {19.426733432182377, 1000.0006664362521, 11.704799999999398, trial::EndReason::budget},
      {18.927362821130153, 1000.0000292959148, 11.688199999999437, trial::EndReason::budget}};
  const Golden seed4[] = {
      {7.7803084967130385, 550.9632774837131, 5.612200000002995, trial::EndReason::flight},
      {19.05905470055612, 1000.0031003494681, 12.519999999997498, trial::EndReason::budget},
      {3.528983130865857, 245.92832856055225, 2.8109999999997233, trial::EndReason::flight}};
  const auto cfg = trial::load_trial_config("", {"torque_budget=1000"});
  expect_shipped_2d("fil_best.yaml", cfg, best);
  expect_shipped_2d("fil_seed4.yaml", cfg, seed4);
  expect_shipped_2d("fil_seed2.yaml", cfg, seed2);
  expect_shipped_2d("fil_seed3.yaml", cfg, seed3);
  expect_shipped_2d("sil_seed3.yaml", cfg, sil3);
}

// The first three trials of `lrwalk eval <genotype> -c configs/trial/paper3d.yaml -n 3 --seed 5
// --set <sets>...`
void expect_3d(const std::string& genotype, const std::vector<std::string>& sets,
               const Golden (&golden)[3]) {
  SCOPED_TRACE(genotype);
  const auto g = walker::load_genotype(kRoot + "/" + genotype);
  auto cfg = trial3d::load_trial3d_config(kRoot + "/configs/trial/paper3d.yaml", sets);
  const auto runner = trial3d::make_trial3d_runner(cfg);
  runner->prepare_thread();
  for (int i = 0; i < 3; ++i) {
    const trial::EvalTask t{&g, {5, static_cast<std::uint64_t>(i), 0, 0}, cfg.torque_budget_Nms,
                               0, 1.0, 2};
    expect_golden(runner->run(t), golden[i], i);
  }
}

// lrwalk eval configs/genotypes/flame_lpd.yaml -c configs/trial/paper3d.yaml -n 3 --seed 5
//   --set time_cap=8 --set terrain.length=60 [overrides] (the presets' 60 m terrains, on which
//   these values were recorded before the trial config asked for 150 m)
void expect_flame_bootstrap(const std::vector<std::string>& overrides, const Golden (&golden)[3]) {
  std::vector<std::string> sets{"time_cap=8", "terrain.length=60"};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  expect_3d("configs/genotypes/flame_lpd.yaml", sets, golden);
}

// the original path (ODE's heightfield collider, welded hip links, 5 ms flight grace)
TEST(Golden, FlameBootstrapOnSlightlyRoughTerrain) {
  expect_flame_bootstrap(
      {"model.grid_contact=false", "model.one_body_pelvis=false", "fall.max_flight=0.005"}, {{14.122838187081378, 359.38833324376446, 8.000000000001005, trial::EndReason::time_cap},
           {14.081620712007977, 358.2786091449782, 8.000000000001005, trial::EndReason::time_cap},
           {9.613882568515834, 247.6270409397254, 5.79600000000027, trial::EndReason::flight}});
}

// the fast path (docs/MODEL3D.md "Speed"): other physics to rounding, so its own values (with
// the 5 ms flight grace they were recorded with)
TEST(Golden, FlameBootstrapOnSlightlyRoughTerrainFastPath) {
  expect_flame_bootstrap({"fall.max_flight=0.005"},
                         {{14.13692474194576, 359.91279041247805, 8.000000000001005, trial::EndReason::time_cap},
                          {14.077118321211538, 358.0532839044363, 8.000000000001005, trial::EndReason::time_cap},
                          {13.76357085620862, 356.47020219930306, 8.000000000001005, trial::EndReason::time_cap}});
}

// the SIL stage's tournament winner of docs/results/paper3d/seed1 (session 13)
TEST(Golden, ShippedPaper3dSilWinner) {
  const Golden sil[] = {
      {12.190193520362275, 172.65098191276542, 6.000000000000338, trial::EndReason::time_cap},
      {12.190617652391243, 172.68614245072555, 6.000000000000338, trial::EndReason::time_cap},
      {12.229485949737272, 171.2185423074132, 6.000000000000338, trial::EndReason::time_cap}};
  // lrwalk eval configs/genotypes/paper3d/sil_best.yaml -c configs/trial/paper3d.yaml -n 3
  //   --seed 5 --set time_cap=6: its first 6 s
  expect_3d("configs/genotypes/paper3d/sil_best.yaml", {"time_cap=6"}, sil);
}

// the SIL winner of the second paper-length run (docs/results/paper3d/seed2), the same way
TEST(Golden, ShippedPaper3dSilWinnerOfSeed2) {
  const Golden sil[] = {
      {13.308002810058904, 197.1216791956165, 6.000000000000338, trial::EndReason::time_cap},
      {13.268585717148015, 197.02929403104505, 6.000000000000338, trial::EndReason::time_cap},
      {13.310004677366711, 197.2115769787941, 6.000000000000338, trial::EndReason::time_cap}};
  expect_3d("configs/genotypes/paper3d/sil_seed2.yaml", {"time_cap=6"}, sil);
}

// the curriculum stage's tournament winner of docs/results/paper3d/seed1 (session 18), on the
// tournament terrain it was chosen on
TEST(Golden, ShippedPaper3dCurriculumWinner) {
  const Golden rough[] = {
      {9.330579594046961, 148.46694656041194, 6.000000000000338, trial::EndReason::time_cap},
      {9.25677544371342, 148.9586687928291, 6.000000000000338, trial::EndReason::time_cap},
      {9.491498390707877, 148.5167650072824, 6.000000000000338, trial::EndReason::time_cap}};
  // lrwalk eval configs/genotypes/paper3d/rough_best.yaml -c configs/trial/paper3d.yaml -n 3
  //   --seed 5 --set time_cap=6 --set terrain.preset=tournament_3d
  expect_3d("configs/genotypes/paper3d/rough_best.yaml",
            {"time_cap=6", "terrain.preset=tournament_3d"}, rough);
}

}  // namespace
}  // namespace lrwalk
