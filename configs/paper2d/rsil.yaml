# RSIL runs (Section 2.7.5): the reduced mask kept by the threshold analysis (connections that
# survived pruning in >= 80% of runs; `lrwalk rsil-mask RUN_DIR...` writes it from our own runs,
# configs/masks/paper_rsil.yaml is the one from the paper's Table 3), evolved "from scratch while
# again biasing the LPD weights": an LPD stage, then the RSIL stage bootstrapped on its winner.
# The paper ran 10 RSIL runs for 3000 generations. The LPD stage and the bootstrap are the
# pipeline's (configs/paper2d/pipeline.yaml), with our readings of docs/REPRODUCTION.md.
seed: 101
runs: 1
threads: 0
pd_population: {init_min: -0.01, init_max: 0.01}   # as configs/paper2d/pipeline.yaml
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 500
    torque_budget: 3000
    strategy: {sigma: 0.05, alpha_mutation: additive}
    restart: {after: 30, min_fitness: 10, max: 3}    # not the paper's (docs/REPRODUCTION.md E18)
  - name: rsil
    mask: paper_rsil
    init: bootstrap
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
