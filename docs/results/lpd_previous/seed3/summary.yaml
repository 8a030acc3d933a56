# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 21.664372460823106
    final_terrains: 1000
    fall_pct: 36.7
    fitness_m: {mean: 19.622345914762302, sd: 9.26691745272376, n: 1000}
    cmt: {mean: 0.2655711483956793, sd: 0.04118314659457372, n: 1000}
    speed_mps: {mean: 1.4431322900472845, sd: 0.06376178415127212, n: 633}   # non-falling trials
    step_length_m: {mean: 0.8262075797858975, sd: 0.03284685083540187, n: 633}
    double_stance_pct: {mean: 13.766611312425532, sd: 1.3170255277723824, n: 633}
