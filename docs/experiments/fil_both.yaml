# FIL under both budgets (docs/REPRODUCTION.md, experiment E8): a trial ends at C_tau 1000 N m s (the
# paper's) or at 2000 J of positive actuator work, whichever comes first, so a walker must be
# efficient in torque cost and in work to go far. Bootstrapped on the seed-2 paper run's FIL elite of
# generation 510 (C_mt 0.29, 14 m on the torque budget alone, 2650 J of work for it); 150
# generations; tournament of the last 20 elites on 20 terrains, the winner on 200 fresh terrains.
#   lrwalk evolve docs/experiments/fil_both.yaml --out DIR --set seed=S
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
    bootstrap_from: docs/experiments/fil_seed2_gen510_elite.yaml   # run from the project root
    bootstrap_sigma: 0.005
    generations: 150
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    tournament: {elites: 20, terrains: 20, final_terrains: 200}
