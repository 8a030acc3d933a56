# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 20.79081783116132
    final_terrains: 1000
    fall_pct: 40.2
    fitness_m: {mean: 19.59693806851973, sd: 9.127001577056497, n: 1000}
    cmt: {mean: 0.29348203629542025, sd: 0.06140883806964566, n: 1000}
    speed_mps: {mean: 1.6891600958275332, sd: 0.05669855113162561, n: 598}   # non-falling trials
    step_length_m: {mean: 0.9259881858974064, sd: 0.024582253504393914, n: 598}
    double_stance_pct: {mean: 7.1197958045892795, sd: 0.8590688892398926, n: 598}
