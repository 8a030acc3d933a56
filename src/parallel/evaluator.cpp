#include "lrwalk/parallel/evaluator.hpp"

#include <omp.h>

#include "lrwalk/control/controller.hpp"
#include "lrwalk/core/rng.hpp"
#include "lrwalk/terrain/generate2d.hpp"
#include "lrwalk/terrain/presets.hpp"
#include "lrwalk/trial/evaluate.hpp"

namespace lrwalk::parallel {

namespace {

terrain::Terrain2dParams terrain_params(const trial::TrialConfig& c) {
  return trial::trial_terrain_params(c);
}

terrain::Profile ground_for(const terrain::Terrain2dParams& p, const EvalTask& t) {
  Rng rng(StreamPurpose::terrain,
          {t.terrain_key[0], t.terrain_key[1], t.terrain_key[2], t.terrain_key[3]});
  return terrain::generate_profile(p, rng);
}

trial::TrialOutcome run_one(const model2d::Model2d& model, const trial::TrialConfig& base,
                            const terrain::Terrain2dParams& tp, const EvalTask& t) {
  trial::TrialConfig cfg = base;
  cfg.torque_budget_Nms = t.torque_budget_Nms;
  const control::LinearReactiveController controller(*t.genotype);
  return trial::run_trial(model, controller, ground_for(tp, t), cfg);
}

class OpenMpEvaluator final : public Evaluator {
 public:
  OpenMpEvaluator(const trial::TrialConfig& c, int threads)
      : config_(c), terrain_(terrain_params(c)), model_(model2d::make_model(c.model)),
        threads_(threads > 0 ? threads : omp_get_max_threads()) {}
  void evaluate(std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> out) override {
    const auto n = static_cast<long long>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_)
    for (long long i = 0; i < n; ++i) out[i] = run_one(model_, config_, terrain_, tasks[i]);
    trials_ += n;
  }

 private:
  trial::TrialConfig config_;
  terrain::Terrain2dParams terrain_;
  model2d::Model2d model_;
  int threads_;
};

}  // namespace

std::unique_ptr<Evaluator> make_openmp_evaluator(const trial::TrialConfig& config, int threads) {
  return std::make_unique<OpenMpEvaluator>(config, threads);
}

std::unique_ptr<Evaluator> make_serial_evaluator(const trial::TrialConfig& config) {
  return std::make_unique<OpenMpEvaluator>(config, 1);
}

}  // namespace lrwalk::parallel
