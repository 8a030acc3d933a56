# FIL under a positive-work budget (docs/REPRODUCTION.md, experiment E6): can the FIL controller
# family walk our model at a C_mt near the paper's 0.044 when evolution selects for it directly?
# Fitness = distance before the actuators' positive work reaches trial.work_budget (the torque
# budget is set out of reach), so fitness is proportional to 1 / C_mt for a walker that does not
# fall. Bootstrapped on the shipped seed-2 LPD winner, 150 generations; tournament of the last 20
# elites on 20 terrains, the winner on 200 fresh terrains.
#   lrwalk evolve docs/experiments/fil_work.yaml --out DIR --set seed=S
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
  work_budget: 1500          # J: the LPD winner (C_mt 0.26) walks ~8 m on it, C_mt 0.05 ~44 m
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: configs/genotypes/paper2d/lpd_seed2.yaml   # run from the project root
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 150
    torque_budget: 1000000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    tournament: {elites: 20, terrains: 20, final_terrains: 200}
