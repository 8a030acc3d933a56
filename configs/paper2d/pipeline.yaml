# The paper's 2D pipeline (Sections 2.7.3-2.7.5): LPD (500 generations, C_tau 3000 N m s,
# sigma 0.05) -> FIL bootstrapped on the LPD winner (3000 generations, C_tau 1000, sigma 0.005)
# -> pruning (one random non-local link off every member but the elite every 10th generation,
# until the median of the last 10 elites drops below 90% of the median elite of the last 50 FIL
# generations) -> post-pruning (200 generations on the reduced masks). Each stage ends with the
# paper's tournament: the elites of its last 50 generations on 20 new terrains, the winner on 1000.
# The paper ran 50 such runs: set `runs: 50` (each gets its own directory and seed).
#
# Where the paper can be read more than one way, this config states the reading that
# docs/REPRODUCTION.md found to reproduce it (each key's old value gives the old behaviour):
# - joint limits 10x Table 2's gains (lrwalk's model defaults, configs/models/human2d.yaml), so that the knee overshoots its limit by < 1 deg "typically"
#   (Section 2.3) instead of the 8-22 deg Table 2's numbers allow under walking loads;
# - gait-initiation weights in [-0.01, 0.01] (units of output_scale = 100 N m): the paper's
#   [-1, 1] read in N m per normalised input;
# - learning rates mutated like every other gene (additive Gaussian, kept > 0), and reset to 1
#   at the FIL bootstrap instead of inheriting the LPD winner's.
# - in pruning, a crossover child has its first parent's connections (strategy.crossover_mask:
#   first_parent, the default), which prunes at the paper's pace; per_connection let crossover
#   restore pruned connections and pruning stalled.
seed: 1
runs: 1
threads: 0
pd_population: {init_min: -0.01, init_max: 0.01}
trial:
  terrain: {preset: paper2d}
  time_cap: 120              # s; ours (the paper gives only the torque budget)
stages:
  - name: lpd
    mask: lpd
    init: pd
    generations: 500
    torque_budget: 3000
    strategy: {sigma: 0.05, alpha_mutation: additive}
    # not the paper's (docs/REPRODUCTION.md E18): a population that has not walked 10 m by
    # generation 30 starts again from a new PD population (at most 3 times)
    restart: {after: 30, min_fitness: 10, max: 3}
  - name: fil
    mask: fil
    init: bootstrap
    bootstrap_sigma: 0.05
    bootstrap_learning_rate: 1
    generations: 3000
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
  - name: prune
    init: carry
    generations: 5000          # upper bound; the stop rule ends it (paper: 353-854)
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
    prune: {every: 10, recent: 10, reference: 50, stop_ratio: 0.9}
  - name: post_prune
    init: carry
    generations: 200
    torque_budget: 1000
    strategy: {sigma: 0.005, alpha_mutation: additive}
