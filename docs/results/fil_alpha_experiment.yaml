# FIL from the LPD winner of our paper run (configs/paper2d/pipeline.yaml, seed 1), to compare learning-rate self-adaptation settings
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: docs/results/paper_lpd_winner_seed1.yaml   # run from the project root
    bootstrap_sigma: 0.05
    generations: 150
    torque_budget: 1000
    strategy: {sigma: 0.005}
    tournament: {elites: 20, terrains: 20, final_terrains: 100}
