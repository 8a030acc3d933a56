# FIL from the paper run's LPD winner, to compare learning-rate self-adaptation settings
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 120
stages:
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_from: /work/paper_runs/pipeline_seed1/best_lpd.yaml
    bootstrap_sigma: 0.05
    generations: 150
    torque_budget: 1000
    strategy: {sigma: 0.005}
    tournament: {elites: 20, terrains: 20, final_terrains: 100}
