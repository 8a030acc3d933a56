// Whole-trial throughput of 2D evaluation with and without SIMD lanes (scripts/bench.sh):
//   BM_EvalSimdOverOff  the 2D trial runner's run_batch (what `lrwalk eval` runs on each thread)
//                       on the same 24 tasks of a shipped LPD walker (configs/genotypes/paper2d/
//                       lpd_seed2.yaml, budget 3000 N m s) on paper2d terrains, one thread, first
//                       with `simd: off` then with `simd: auto`, alternating in every iteration:
//                       counters off_trials_per_s, simd_trials_per_s (per second of this
//                       thread's CPU time) and their ratio simd_over_off
//                       (the outcomes are the same bits; tests/batch_trial_test.cpp).
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>
#include <vector>

#include "lrwalk/walker/walker.hpp"
#include "lrwalk/trial/runner2d.hpp"

namespace {
using namespace lrwalk;

void BM_EvalSimdOverOff(benchmark::State& st) {
  const control::Genotype g =
      walker::load_genotype(std::string(LRWALK_SOURCE_DIR) + "/configs/genotypes/paper2d/lpd_seed2.yaml");
  trial::TrialConfig on;
  trial::TrialConfig off = on;
  off.simd = trial::SimdMode::off;
  const auto runner_on = trial::make_trial2d_runner(on);
  const auto runner_off = trial::make_trial2d_runner(off);
  std::vector<trial::EvalTask> tasks(24);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    tasks[i].genotype = &g;
    tasks[i].terrain_key = {1, i, 0, 0};
    tasks[i].key_size = 2;
    tasks[i].torque_budget_Nms = 3000;
  }
  std::vector<trial::TrialOutcome> out(tasks.size());
  double off_s = 0.0, on_s = 0.0;
  // this thread's CPU time (the machine may be shared: wall time would count the others' work)
  const auto cpu_s = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const auto timed = [&](const trial::TrialRunner& r) {
    const double t0 = cpu_s();
    r.run_batch(tasks, out);
    benchmark::DoNotOptimize(out.data());
    return cpu_s() - t0;
  };
  for (auto _ : st) {
    off_s += timed(*runner_off);
    on_s += timed(*runner_on);
  }
  const double trials = static_cast<double>(tasks.size() * st.iterations());
  st.counters["off_trials_per_s"] = trials / off_s;
  st.counters["simd_trials_per_s"] = trials / on_s;
  st.counters["simd_over_off"] = off_s / on_s;
  st.SetLabel(runner_on->kernel());
}
BENCHMARK(BM_EvalSimdOverOff)->Unit(benchmark::kMillisecond);

}  // namespace
