# The paper's FIL stage at full length with a positive-work budget beside the torque budget
# (docs/REPRODUCTION.md, E8 and E9): bootstrapped on the shipped seed-2 LPD winner as the paper's
# pipeline does (sigma 0.05, learning rates reset to 1), 3000 generations, C_tau 1000 N m s or
# 2000 J of positive actuator work per trial, whichever comes first; the paper's tournament (the
# last 50 generations' elites on 20 terrains, the winner on 1000).
#   lrwalk evolve docs/experiments/fil_both_full.yaml --out docs/results/fil_both/seedS --set seed=S
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
  work_budget: 2000          # J
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: configs/genotypes/paper2d/lpd_seed2.yaml   # run from the project root
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
