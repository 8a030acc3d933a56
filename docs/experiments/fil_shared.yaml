# The pipeline's FIL stage (configs/paper2d/pipeline.yaml) with one terrain per generation shared
# by the members (stages[].shared_terrain; docs/REPRODUCTION.md E26), bootstrapped on the LPD
# winner of the shared-terrain LPD run of the same seed (docs/results/lpd_shared/seedS): does the
# reading that gave the LPD winner nearest the paper's do the same for FIL (the seed's pipeline
# FIL winner with a terrain per trial: docs/results/paper2d/seedS)?
#   lrwalk evolve docs/experiments/fil_shared.yaml --set seed=S \
#     --set 'stages[0].bootstrap_from=docs/results/lpd_shared/seedS/best_lpd.yaml' \
#     --out docs/results/fil_shared/seedS
seed: 2
runs: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: docs/results/lpd_shared/seed2/best_lpd.yaml   # run from the project root
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    shared_terrain: true
