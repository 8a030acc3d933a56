# The paper's 2D pipeline (Sections 2.7.3-2.7.5): LPD (500 generations, C_tau 3000 N m s,
# sigma 0.05) -> FIL bootstrapped on the LPD winner (3000 generations, C_tau 1000, sigma 0.005)
# -> pruning (one random non-local link off every member but the elite every 10th generation,
# until the median of the last 10 elites drops below 90% of the median elite of the last 50 FIL
# generations) -> post-pruning (200 generations on the reduced masks). Each stage ends with the
# paper's tournament: the elites of its last 50 generations on 20 new terrains, the winner on 1000.
# The paper ran 50 such runs: set `runs: 50` (each gets its own directory and seed).
seed: 1
runs: 1
threads: 0
trial:
  terrain: {preset: paper2d}
  time_cap: 120              # s; ours (the paper gives only the torque budget)
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 500
    torque_budget: 3000
    strategy: {sigma: 0.05}
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_sigma: 0.05
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005}
  - name: prune
    init: carry
    generations: 5000          # upper bound; the stop rule ends it (paper: 353-854)
    torque_budget: 1000
    strategy: {sigma: 0.005}
    prune: {every: 10, recent: 10, reference: 50, stop_ratio: 0.9}
  - name: post_prune
    init: carry
    generations: 200
    torque_budget: 1000
    strategy: {sigma: 0.005}
