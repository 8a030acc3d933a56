// Speed of the 2D model: ns per simulated step (scripts/bench.sh).
//
// One iteration is one step of model2d::step (or one evaluation of the dynamics for the
// BM_*Eval pair), so the Time column and the per_step counter are the time of one step, and
// items_per_second counts steps. The cases:
//   BM_FreeFlightStep/<method>  no ground, no torques, no joint limits, from a tumbling state
//                               (reset every 0.2 s of simulated time);
//   BM_StandingStep/<method>    the standing pose on flat ground, all four contact points
//                               touching, joint limits on, held by the PD pose controller
//                               (sim::pd_pose_torque, default gains, target = initial angles);
//   BM_TextbookTmtEval          the textbook TMT (reference_tmt.hpp) for the free-flight state,
//   BM_FastDynamicsEval         evaluate_dynamics for the same state: the baseline of the same run,
//                               their ratio is printed below the table;
//   BM_WalkerStep/<case>/<kernel>  16 walkers, each one semi-implicit Euler step per iteration,
//                               by model2d::step one by one (kernel "scalar") or by
//                               model2d::step_batch on every compiled SIMD target the CPU runs
//                               ("avx512", "avx2", ...); per_walker_step is the time of one
//                               walker-step and the ratios scalar / batched are printed below the
//                               table. Cases: free_flight (tumbling, no ground contact), standing
//                               (four contacts, PD pose torques as BM_StandingStep), mixed (the
//                               walkers of tests/batch_test.cpp: perturbed starts on rough
//                               terrains, each lane in its own contact state; restarted every
//                               0.2 s or on a fall).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/model2d/batch.hpp"
#include "lrwalk/model2d/integrator.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/model2d/reference_tmt.hpp"
#include "lrwalk/sim/simulation.hpp"

namespace {
using namespace lrwalk;
using namespace lrwalk::model2d;

constexpr double kResetAfter_s = 0.2;

State2d flying_state() {
  State2d s;
  s.q << 0.1, 1.5, 0.1, 0.3, -0.5, 0.2, -0.2, -0.1, -0.1;
  s.qd << 0.5, 0.2, 0.5, 2, -3, 1, -1, 1.5, -0.5;
  return s;
}

// time per step (an inverted rate: CPU time / iterations, printed with its unit)
void set_step_counters(benchmark::State& st) {
  st.SetItemsProcessed(st.iterations());
  st.counters["per_step"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate |
                                  benchmark::Counter::kInvert);
}

void BM_FreeFlightStep(benchmark::State& st, IntegratorMethod method) {
  const Model2d model = make_model(Human2dParams{});
  IntegratorConfig cfg;
  cfg.method = method;
  const State2d start = flying_state();
  State2d s = start;
  const Joint6 tau = Joint6::Zero();
  for (auto _ : st) {
    if (step(model, nullptr, s, tau, cfg, false) != StepStatus::ok) {
      st.SkipWithError("free flight diverged");
      break;
    }
    benchmark::DoNotOptimize(s.q.data());
    if (s.t_s > kResetAfter_s) s = start;
  }
  set_step_counters(st);
}
BENCHMARK_CAPTURE(BM_FreeFlightStep, semi_implicit_euler, IntegratorMethod::semi_implicit_euler);
BENCHMARK_CAPTURE(BM_FreeFlightStep, euler, IntegratorMethod::euler);
BENCHMARK_CAPTURE(BM_FreeFlightStep, rk4, IntegratorMethod::rk4);

void BM_StandingStep(benchmark::State& st, IntegratorMethod method) {
  const Model2d model = make_model(Human2dParams{});
  const terrain::Profile ground = terrain::Profile::flat(0.0);
  IntegratorConfig cfg;
  cfg.method = method;
  const sim::ControllerConfig pd;  // default gains
  const State2d start = standing_state(model, 0.0, 0.0);
  const Joint6 target = start.q.segment<kNumJoints>(kHipL);
  // the case only measures what it says if all four points carry the walker
  const auto all_touching = [&](const State2d& s) {
    DynamicsEval ev;
    auto contacts = s.contacts;
    evaluate_dynamics(model, &ground, s.q, s.qd, sim::pd_pose_torque(pd, target, s.q, s.qd),
                      contacts, false, DynamicsOptions{}, ev);
    for (const ContactPointResult& c : ev.contacts)
      if (!c.touching) return false;
    return true;
  };
  if (!all_touching(start)) {
    st.SkipWithError("standing state does not touch the ground with all four points");
    return;
  }
  State2d s = start;
  for (auto _ : st) {
    const Joint6 tau = sim::pd_pose_torque(pd, target, s.q, s.qd);
    if (step(model, &ground, s, tau, cfg, true) != StepStatus::ok) {
      st.SkipWithError("standing diverged");
      break;
    }
    benchmark::DoNotOptimize(s.q.data());
    if (s.t_s > kResetAfter_s) {
      if (!all_touching(s)) {
        st.SkipWithError("a contact point lifted off while standing");
        break;
      }
      s = start;
    }
  }
  set_step_counters(st);
}
BENCHMARK_CAPTURE(BM_StandingStep, semi_implicit_euler, IntegratorMethod::semi_implicit_euler);
BENCHMARK_CAPTURE(BM_StandingStep, euler, IntegratorMethod::euler);
BENCHMARK_CAPTURE(BM_StandingStep, rk4, IntegratorMethod::rk4);

// accelerations of the free-flight state by the textbook TMT
void BM_TextbookTmtEval(benchmark::State& st) {
  const Model2d model = make_model(Human2dParams{});
  const State2d s = flying_state();
  const std::array<PointForce, kNumContactPoints> no_forces{Vec2::Zero(), Vec2::Zero(),
                                                            Vec2::Zero(), Vec2::Zero()};
  for (auto _ : st) {
    const ReferenceTmt r = reference_tmt(model, s.q, s.qd, Joint6::Zero(), no_forces);
    benchmark::DoNotOptimize(r.qdd.data());
  }
  set_step_counters(st);
}
BENCHMARK(BM_TextbookTmtEval);

// the same accelerations by the fast formulation
void BM_FastDynamicsEval(benchmark::State& st) {
  const Model2d model = make_model(Human2dParams{});
  State2d s = flying_state();
  DynamicsOptions opt;
  opt.joint_limits = false;
  DynamicsEval ev;
  for (auto _ : st) {
    evaluate_dynamics(model, nullptr, s.q, s.qd, Joint6::Zero(), s.contacts, false, opt, ev);
    benchmark::DoNotOptimize(ev.qdd.data());
  }
  set_step_counters(st);
}
BENCHMARK(BM_FastDynamicsEval);

// The walkers of one BM_WalkerStep case: their grounds, starts and how torques are chosen.
enum class WalkerCase { free_flight, standing, mixed };
constexpr int kBatchWalkers = 16;

struct WalkerScene {
  Model2d model = make_model(Human2dParams{});
  std::vector<terrain::Profile> terrains;
  std::vector<const terrain::Profile*> grounds;
  std::vector<State2d> starts;
  std::vector<Joint6> tau;
  bool joint_limits = true;
  bool pd = false;  // PD pose torques towards the start (standing), else the constant tau
  sim::ControllerConfig pd_gains;

  explicit WalkerScene(WalkerCase c) {
    Rng rng(StreamPurpose::test, {2, static_cast<std::uint64_t>(c)});
    terrains.reserve(kBatchWalkers);
    for (int w = 0; w < kBatchWalkers; ++w) {
      if (c == WalkerCase::mixed) {
        terrain::Terrain2dParams p;
        p.length_m = 8.0;
        p.roughness_scale = 1.0 + w % 4;
        terrains.push_back(terrain::profile_for_seed(p, 100 + static_cast<std::uint64_t>(w)));
      } else {
        // free flight: ground far below (never looked up, as with no ground)
        terrains.push_back(terrain::Profile::flat(c == WalkerCase::free_flight ? -100.0 : 0.0));
      }
      State2d s;
      if (c == WalkerCase::free_flight) {
        s = flying_state();
        for (int i = 0; i < kNumCoords; ++i) s.qd[i] += rng.uniform(-0.2, 0.2);
      } else {
        const double x = c == WalkerCase::mixed ? rng.uniform(0.0, 3.0) : 0.0;
        s = standing_state(model, x, terrains.back().height(x));
        if (c == WalkerCase::mixed) {
          for (int i = kTorso; i < kNumCoords; ++i) s.q[i] += rng.uniform(-0.2, 0.2);
          s.q[kY] += rng.uniform(-0.005, 0.03);
          for (int i = 0; i < kNumCoords; ++i) s.qd[i] = rng.uniform(-1.0, 1.0);
        }
      }
      starts.push_back(s);
      Joint6 t = Joint6::Zero();
      if (c == WalkerCase::mixed)
        for (int j = 0; j < kNumJoints; ++j) t[j] = rng.uniform(-30.0, 30.0);
      tau.push_back(t);
    }
    for (const auto& t : terrains) grounds.push_back(&t);
    joint_limits = c != WalkerCase::free_flight;
    pd = c == WalkerCase::standing;
  }
  // torques of walker w in state s
  void torques(const std::vector<State2d>& states) {
    if (!pd) return;
    for (int w = 0; w < kBatchWalkers; ++w)
      tau[w] = sim::pd_pose_torque(pd_gains, starts[w].q.segment<kNumJoints>(kHipL), states[w].q,
                                   states[w].qd);
  }
  // a walker that has run 0.2 s, diverged or fallen starts again
  void restart(std::vector<State2d>& states, const std::vector<StepStatus>& status) const {
    for (int w = 0; w < kBatchWalkers; ++w)
      if (status[w] != StepStatus::ok || states[w].t_s > kResetAfter_s || states[w].q[kY] < 0.5)
        states[w] = starts[w];
  }
};

// kernel: nullptr = scalar step() walker by walker
void BM_WalkerStep(benchmark::State& st, WalkerCase c, const core::SimdTarget* kernel) {
  WalkerScene scene(c);
  const IntegratorConfig cfg;
  std::vector<State2d> s = scene.starts;
  std::vector<StepStatus> status(s.size(), StepStatus::ok);
  for (auto _ : st) {
    scene.torques(s);
    if (kernel == nullptr) {
      for (int w = 0; w < kBatchWalkers; ++w)
        status[w] = step(scene.model, scene.grounds[w], s[w], scene.tau[w], cfg, scene.joint_limits);
    } else {
      step_batch(*kernel, scene.model, scene.grounds, s, scene.tau, cfg, scene.joint_limits, status);
    }
    benchmark::DoNotOptimize(s.data());
    scene.restart(s, status);
  }
  st.SetItemsProcessed(st.iterations() * kBatchWalkers);
  st.counters["per_walker_step"] =
      benchmark::Counter(kBatchWalkers, benchmark::Counter::kIsIterationInvariantRate |
                                            benchmark::Counter::kInvert);
}

// one case per (walker case, kernel), registered at start-up for the CPU's targets
void register_walker_steps() {
  static const std::vector<core::SimdTarget> targets = core::supported_simd_targets();
  for (const auto& [c, name] : {std::pair{WalkerCase::free_flight, "free_flight"},
                                std::pair{WalkerCase::standing, "standing"},
                                std::pair{WalkerCase::mixed, "mixed"}}) {
    benchmark::RegisterBenchmark((std::string("BM_WalkerStep/") + name + "/scalar").c_str(),
                                 BM_WalkerStep, c, nullptr);
    for (const core::SimdTarget& t : targets)
      benchmark::RegisterBenchmark((std::string("BM_WalkerStep/") + name + "/" + t.name).c_str(),
                                   BM_WalkerStep, c, &t);
  }
}

// The console table, then the ratio textbook / fast of the two evaluations (medians when
// --benchmark_repetitions gives them, else the mean of the runs).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const std::string& name = r.run_name.function_name;
      if (name.rfind("BM_WalkerStep/", 0) == 0) {
        Time& t = walker_[name.substr(std::string("BM_WalkerStep/").size())];
        const double ns = r.GetAdjustedCPUTime() / kBatchWalkers;
        if (r.run_type == Run::RT_Aggregate) {
          if (r.aggregate_name == "median") t.median = ns;
        } else {
          t.sum += ns;
          ++t.count;
        }
        continue;
      }
      Time* t = name == "BM_TextbookTmtEval" ? &textbook_
                : name == "BM_FastDynamicsEval" ? &fast_
                                                : nullptr;
      if (t == nullptr) continue;
      const double ns = r.GetAdjustedCPUTime();  // in the run's time unit (ns by default)
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name == "median") t->median = ns;
      } else {
        t->sum += ns;
        ++t->count;
      }
    }
  }
  void print_ratio() const {
    const double tb = textbook_.value(), fa = fast_.value();
    if (tb > 0.0 && fa > 0.0)
      std::printf("textbook TMT / fast evaluate_dynamics: %.1f ns / %.1f ns = %.1fx\n", tb, fa,
                  tb / fa);
    // per walker-step: scalar step() / step_batch on each target, per case
    for (const auto& [key, t] : walker_) {
      const auto slash = key.find('/');
      const std::string c = key.substr(0, slash), kernel = key.substr(slash + 1);
      const auto scalar = walker_.find(c + "/scalar");
      if (kernel == "scalar" || scalar == walker_.end()) continue;
      const double sc = scalar->second.value(), ba = t.value();
      if (sc > 0.0 && ba > 0.0)
        std::printf("walker-step %s: scalar / %s = %.1f ns / %.1f ns = %.1fx\n", c.c_str(),
                    kernel.c_str(), sc, ba, sc / ba);
    }
  }

 private:
  struct Time {
    double median = 0.0, sum = 0.0;
    int count = 0;
    double value() const { return median > 0.0 ? median : count > 0 ? sum / count : 0.0; }
  };
  Time textbook_, fast_;
  std::map<std::string, Time> walker_;  // "<case>/<kernel>" -> ns per walker-step
};

}  // namespace

int main(int argc, char** argv) {
  // the ratio line goes with the console table only; json/csv output stays plain
  bool console = true, warmup_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--benchmark_format=", 0) == 0 && arg != "--benchmark_format=console")
      console = false;
    if (arg.rfind("--benchmark_min_warmup_time=", 0) == 0) warmup_given = true;
  }
  // a short warm-up before each case (the first case otherwise runs on a cold, slow core)
  std::vector<char*> args(argv, argv + argc);
  std::string warmup = "--benchmark_min_warmup_time=0.1";
  if (!warmup_given) args.insert(args.begin() + 1, warmup.data());
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  argc = n;
  argv = args.data();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_walker_steps();
  if (console) {
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratio();
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
