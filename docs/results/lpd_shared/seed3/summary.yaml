# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 18.21680431022247
    final_terrains: 1000
    fall_pct: 48.7
    fitness_m: {mean: 17.425737437735055, sd: 8.752775563736511, n: 1000}
    cmt: {mean: 0.27504823195385636, sd: 0.05072104048580033, n: 1000}
    speed_mps: {mean: 1.427122434811038, sd: 0.06526439137602663, n: 513}   # non-falling trials
    step_length_m: {mean: 0.8552232361810919, sd: 0.0274157145666035, n: 513}
    double_stance_pct: {mean: 10.78178819217851, sd: 1.205819059668755, n: 513}
