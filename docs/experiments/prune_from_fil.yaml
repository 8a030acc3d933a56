# E14 (docs/REPRODUCTION.md): the paper's pruning (Section 2.7.5) continued from a finished FIL
# run's winner: 50 FIL generations bootstrapped on it (the stop rule's reference: the median
# elite of a stage's last 50 generations), then pruning until the stop rule, then 200
# post-pruning generations. `--set stages[1].strategy.crossover_mask=M` and the same for
# stages[2], M one of first_parent (the default), per_connection, intersection: E14's three arms.
seed: 1
runs: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120              # s; as configs/paper2d/pipeline.yaml
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: docs/results/paper2d/seed2/best_fil.yaml
    bootstrap_sigma: 0.005
    generations: 50
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
  - name: prune
    init: carry
    generations: 2000          # upper bound; the stop rule ends it (paper: 353-854)
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    prune: {every: 10, recent: 10, reference: 50, stop_ratio: 0.9}
  - name: post_prune
    init: carry
    generations: 200
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
