// Throughput of whole 3D trials: the shipped bootstrap walker (configs/genotypes/flame_lpd.yaml)
// on slightly rough heightfields, one trial per iteration on a fixed set of terrains (the
// terrain generation is timed too, as in evolution). Counters: trials/s, simulated steps/s and
// ns per simulated step, to set against BM_Flame3dStandingStep (bare ODE steps) of the same run.
// The argument picks the model path (docs/MODEL3D.md "Speed"): 0 the current one, 1 the
// closed-form grid contact only, 2 the one-body pelvis only, 3 both (the fast path); compare
// ns_per_step within one run (scripts/bench.sh --benchmark_filter=Trial3d).
#include <benchmark/benchmark.h>

#include <cmath>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial3d/trial3d.hpp"
#include "lrwalk/walker/walker.hpp"

namespace lrwalk {
namespace {

void BM_Trial3dBootstrapWalker(benchmark::State& st) {
  const control::Genotype g =
      walker::load_genotype(std::string(LRWALK_SOURCE_DIR) + "/configs/genotypes/flame_lpd.yaml");
  trial3d::Trial3dConfig cfg;
  cfg.model.grid_contact = (st.range(0) & 1) != 0;
  cfg.model.one_body_pelvis = (st.range(0) & 2) != 0;
  const auto runner = trial3d::make_trial3d_runner(cfg);
  runner->prepare_thread();
  std::uint64_t i = 0;
  double steps = 0.0, trials = 0.0;
  for (auto _ : st) {
    trial::EvalTask t{&g, {1, 0, i++ % 8, 0}, cfg.torque_budget_Nms};
    const trial::TrialOutcome o = runner->run(t);
    steps += std::round(o.sim_time_s / cfg.model.dt_s);
    trials += 1.0;
    benchmark::DoNotOptimize(o);
  }
  st.counters["trials_per_s"] = benchmark::Counter(trials, benchmark::Counter::kIsRate);
  st.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  // kIsRate | kInvert: time / value, so value = steps * 1e-9 gives ns per step
  st.counters["ns_per_step"] = benchmark::Counter(
      steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Trial3dBootstrapWalker)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lrwalk
