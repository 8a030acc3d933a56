// Speed of the 2D model: ns per simulated step (scripts/bench.sh).
#include <benchmark/benchmark.h>

#include "lrwalk/model2d/integrator.hpp"

namespace {
using namespace lrwalk::model2d;

State2d flying_state() {
  State2d s;
  s.q << 0.1, 1.5, 0.1, 0.3, -0.5, 0.2, -0.2, -0.1, -0.1;
  s.qd << 0.5, 0.2, 0.5, 2, -3, 1, -1, 1.5, -0.5;
  return s;
}

void BM_FreeFlightStep(benchmark::State& st) {
  const Model2d model = make_model(Human2dParams{});
  IntegratorConfig cfg;
  State2d s = flying_state();
  const Joint6 tau = Joint6::Zero();
  for (auto _ : st) {
    step(model, nullptr, s, tau, cfg, false);
    benchmark::DoNotOptimize(s.q.data());
    if (s.t_s > 0.2) s = flying_state();
  }
}
BENCHMARK(BM_FreeFlightStep);

}  // namespace

BENCHMARK_MAIN();
