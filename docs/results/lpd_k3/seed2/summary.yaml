# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 21.548649927130626
    final_terrains: 1000
    fall_pct: 18.1
    fitness_m: {mean: 21.868356894909212, sd: 6.128177359832377, n: 1000}
    cmt: {mean: 0.30271496700591793, sd: 0.02827587192564062, n: 1000}
    speed_mps: {mean: 1.622755881624475, sd: 0.05689382877013676, n: 819}   # non-falling trials
    step_length_m: {mean: 0.8994290149437476, sd: 0.025565491087857144, n: 819}
    double_stance_pct: {mean: 9.549296032879937, sd: 0.9549007004465077, n: 819}
