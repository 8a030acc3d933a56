# RSIL runs (Section 2.7.5): the reduced mask kept by the threshold analysis (connections that
# survived pruning in >= 80% of runs; `lrwalk rsil-mask RUN_DIR...` writes it from our own runs,
# configs/masks/paper_rsil.yaml is the one from the paper's Table 3), evolved "from scratch while
# again biasing the LPD weights": an LPD stage, then the RSIL stage bootstrapped on its winner.
# The paper ran 10 RSIL runs for 3000 generations.
seed: 101
runs: 1
threads: 0
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 500
    torque_budget: 3000
    strategy: {sigma: 0.05}
  - name: rsil
    mask: paper_rsil
    init: bootstrap
    bootstrap_sigma: 0.05
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005}
