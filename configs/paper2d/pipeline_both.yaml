# The paper's 2D pipeline with one documented deviation (docs/REPRODUCTION.md E8, E9): from the
# FIL stage on, every evaluation also ends once the actuators' positive work reaches 2000 J, beside
# the paper's torque budget (C_tau 1000 N m s), whichever comes first. E9 found that this budget
# steers FIL to walkers better on the paper's own fitness, its falls and its C_mt than the torque
# budget alone does in our model. The LPD stage is the paper's. Everything else is
# configs/paper2d/pipeline.yaml; its comments say which reading each key states.
#   lrwalk evolve configs/paper2d/pipeline_both.yaml --set seed=S --out docs/results/paper2d_both/seedS
seed: 1
runs: 1
threads: 0
pd_population: {init_min: -0.01, init_max: 0.01}
trial:
  terrain: {preset: paper2d}
  time_cap: 120              # s; ours (the paper gives only the torque budget)
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 500
    torque_budget: 3000
    strategy: {sigma: 0.05, alpha_mutation: additive}
    # not the paper's (docs/REPRODUCTION.md E18): a population that has not walked 10 m by
    # generation 30 starts again from a new PD population (at most 3 times)
    restart: {after: 30, min_fitness: 10, max: 3}
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    work_budget: 2000          # J; the deviation
    strategy: {sigma: 0.005, alpha_mutation: additive}
  - name: prune
    init: carry
    generations: 5000          # upper bound; the stop rule ends it (paper: 353-854)
    torque_budget: 1000
    work_budget: 2000          # J; the deviation
    strategy: {sigma: 0.005, alpha_mutation: additive}
    prune: {every: 10, recent: 10, reference: 50, stop_ratio: 0.9}
  - name: post_prune
    init: carry
    generations: 200
    torque_budget: 1000
    work_budget: 2000          # J; the deviation
    strategy: {sigma: 0.005, alpha_mutation: additive}
