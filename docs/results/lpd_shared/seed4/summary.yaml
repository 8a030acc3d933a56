# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 21.797220472667156
    final_terrains: 1000
    fall_pct: 45.9
    fitness_m: {mean: 19.412682252127446, sd: 8.204879282226402, n: 1000}
    cmt: {mean: 0.2671290517987649, sd: 0.03511252780217451, n: 1000}
    speed_mps: {mean: 1.461234850707075, sd: 0.07604008351410367, n: 541}   # non-falling trials
    step_length_m: {mean: 0.8376351194278083, sd: 0.03830884650079887, n: 541}
    double_stance_pct: {mean: 11.74068532614342, sd: 1.4556708963832052, n: 541}
