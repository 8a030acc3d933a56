# Does walking evolve from the paper's PD population? (docs/REPRODUCTION.md, experiment E5): the
# LPD stage cut to 40 generations with a small tournament; a seed "walks" when its generation best
# reaches 10 m. Run on seeds 1..N with the cell's --set overrides (scripts/dev/cells.py tabulates).
seed: 1
threads: 1
trial:
  terrain: {preset: paper2d}
  time_cap: 60
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 40
    torque_budget: 3000
    strategy: {sigma: 0.05}
    tournament: {elites: 5, terrains: 5, final_terrains: 20}
