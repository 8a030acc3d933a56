# Does selection on three terrains make an efficient LPD walker robust without making it costly?
# (docs/REPRODUCTION.md, E24). From scratch, three terrains per evaluation give LPD winners that
# fall half as often but cost a fifth more (E19: 18.1 % falls at C_mt 0.297 against 38.4 % at
# 0.249), and no elite of either run meets both targets (E23). Here the population starts around
# an efficient one-terrain LPD winner (the paper's start for FIL: a bootstrapped population) and is
# selected on the mean of k terrains with small mutations, so that it stays in that gait's basin.
#   lrwalk evolve docs/experiments/lpd_robust_finetune.yaml --out DIR --set seed=S \
#     --set 'stages[0].bootstrap_from=configs/genotypes/paper2d/lpd_seedN.yaml' \
#     --set 'stages[0].evaluation_terrains=K'
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: lpd
    mask: lpd
    init: bootstrap
    bootstrap_from: configs/genotypes/paper2d/lpd_seed2.yaml   # run from the project root
    bootstrap_sigma: 0.01
    generations: 100
    torque_budget: 3000
    evaluation_terrains: 3   # the experiment sets 3, and 1 for the control
    strategy: {sigma: 0.01, alpha_mutation: additive}
    tournament: {elites: 20, terrains: 20, final_terrains: 300}
