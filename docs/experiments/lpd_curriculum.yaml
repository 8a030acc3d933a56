# docs/REPRODUCTION.md, E12: does a smoother start make walking evolve on every seed? The LPD stage of
# docs/experiments/lpd_bootstrap.yaml split in two: 20 generations on terrain whose heights ramp from
# 0.1 to 1 times the paper's (stages[].roughness), then the rest on the paper's terrain (carry). A seed "walks" when its generation best reaches 10 m.
#   lrwalk evolve docs/experiments/lpd_curriculum.yaml --out DIR --set seed=S
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 60
stages:
  - name: lpd_smooth
    mask: lpd
    init: pd
    generations: 20
    torque_budget: 3000
    roughness: {from: 0.1, to: 1}
    strategy: {sigma: 0.05}
    tournament: {elites: 1, terrains: 1, final_terrains: 0}
  - name: lpd
    init: carry
    generations: 20
    torque_budget: 3000
    strategy: {sigma: 0.05}
    tournament: {elites: 5, terrains: 5, final_terrains: 20}
