# The pipeline's LPD stage (configs/paper2d/pipeline.yaml) at full length with each member's
# fitness the mean over three terrains (docs/REPRODUCTION.md E19 at 500 generations): do the LPD
# winners fall less than the one-terrain winners of the same seeds (docs/results/paper2d/seed2,
# seed3: 38.4 % and 44.8 % on 1000 terrains), and at what C_mt?
#   lrwalk evolve docs/experiments/lpd_full_k3.yaml --set seed=S --out docs/results/lpd_k3/seedS
seed: 2
runs: 1
threads: 1
pd_population: {init_min: -0.01, init_max: 0.01}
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
    restart: {after: 30, min_fitness: 10, max: 3}
    evaluation_terrains: 3
