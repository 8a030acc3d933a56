# Does a tighter work budget lower C_mt? (docs/REPRODUCTION.md, E20). The three full-length FIL
# runs with both budgets (C_tau 1000 N m s or 2000 J) stop at the same C_mt, 0.157, and on their
# final terrains half of the trials that do not fall end on the work budget: the walkers sit where
# the two budgets run out together, 2000 J over the ~18.5 m the torque budget buys. This is the
# FIL stage bootstrapped on that walker (configs/genotypes/paper2d/fil_best.yaml, sigma 0.005,
# learning rates inherited, ~1) for 150 generations with the work budget given by --set.
#   lrwalk evolve docs/experiments/fil_tighter_work.yaml --out DIR --set seed=S --set trial.work_budget=J
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
  work_budget: 2000          # J; the experiment sets 2000 (control), 1400, 1000
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: configs/genotypes/paper2d/fil_best.yaml   # run from the project root
    bootstrap_sigma: 0.005
    generations: 150
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    tournament: {elites: 20, terrains: 20, final_terrains: 200}
