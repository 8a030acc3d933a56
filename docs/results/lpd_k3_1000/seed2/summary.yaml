# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 20.153875076045374
    final_terrains: 1000
    fall_pct: 18.8
    fitness_m: {mean: 22.72974980242259, sd: 6.502663460959667, n: 1000}
    cmt: {mean: 0.3007890744089208, sd: 0.030788234296957016, n: 1000}
    speed_mps: {mean: 1.6609798879051034, sd: 0.05561526749956812, n: 812}   # non-falling trials
    step_length_m: {mean: 0.8947929534567606, sd: 0.025505083637665106, n: 812}
    double_stance_pct: {mean: 10.177648926433148, sd: 0.8436706363325964, n: 812}
