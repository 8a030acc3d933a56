# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 1
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.94719308182838
    final_terrains: 100
    fall_pct: 32
    fitness_m: {mean: 17.053365712407388, sd: 6.133746684183272, n: 100}
    cmt: {mean: 0.2606977486462666, sd: 0.05448475998922444, n: 100}
    speed_mps: {mean: 1.6757443759870885, sd: 0.02002882281009899, n: 68}   # non-falling trials
    step_length_m: {mean: 1.1692427388096172, sd: 0.012902038105998532, n: 68}
    double_stance_pct: {mean: 11.958858636247601, sd: 0.5744949339102886, n: 68}
