# Quickstart: the paper's LPD stage, short. From the paper's PD-initialised population (no
# hand-tuned walker), evolve local PD controllers that walk over the paper's rough terrain.
# scripts/lrwalk evolve configs/quickstart.yaml
# Seed 2: with the default (10x Table 2) joint limits walking evolves within 30-60 generations on
# about two seeds in three (docs/REPRODUCTION.md, E5); seed 1 is one where it does not.
seed: 2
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
