# RSIL on lrwalk's own reduced mask (configs/masks/lrwalk_rsil.yaml, from its 4 pruned runs;
# Section 2.7.5: "evolved from scratch ... biasing the LPD weights"), bootstrapped on the seed-4
# pipeline's LPD winner as that pipeline's FIL stage was (sigma 0.05, learning rates 1), with the
# same fitness (C_tau 1000 N m s or 2000 J of positive work, whichever first), 3000 generations,
# population 150, the paper's tournament: the RSIL row of Table 4 beside the seed-4 FIL winner.
#   lrwalk evolve docs/experiments/rsil_ours_both.yaml --out docs/results/rsil_both/seed4
seed: 4
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: rsil
    mask: lrwalk_rsil
    init: bootstrap
    bootstrap_from: configs/genotypes/paper2d/lpd_seed4.yaml   # run from the project root
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    work_budget: 2000
    strategy: {sigma: 0.005, alpha_mutation: additive}
