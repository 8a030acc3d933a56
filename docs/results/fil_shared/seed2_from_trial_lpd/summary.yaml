# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.41258953512899
    final_terrains: 1000
    fall_pct: 29.7
    fitness_m: {mean: 16.325444250785207, sd: 7.31270107740887, n: 1000}
    cmt: {mean: 0.30718098106588154, sd: 0.05018634303150959, n: 1000}
    speed_mps: {mean: 1.7190256277072122, sd: 0.02669934337432765, n: 703}   # non-falling trials
    step_length_m: {mean: 1.1807565342754511, sd: 0.014897387045934924, n: 703}
    double_stance_pct: {mean: 12.709032829265633, sd: 0.5338807652566633, n: 703}
