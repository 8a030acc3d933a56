# Quickstart: the paper's LPD stage, short. From the paper's PD-initialised population (no
# hand-tuned walker), evolve local PD controllers that walk over the paper's rough terrain.
# scripts/lrwalk evolve configs/quickstart.yaml
seed: 1
threads: 0                     # all cores
trial:
  terrain: {preset: paper2d}
  time_cap: 30                 # s
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 60
    torque_budget: 3000        # N m s (the paper's LPD value)
    strategy: {sigma: 0.05}
    tournament: {elites: 20, terrains: 20, final_terrains: 100}
