# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  sil:
    winner: best_sil.yaml
    connections: 42
    nonlocal_connections: 21
    tournament_mean_fitness_m: 75.66303593802851
    final_terrains: 1000
    fall_pct: 7.4
    fitness_m: {mean: 71.37932036076063, sd: 16.523851833357792, n: 1000}
    cmt: {mean: 0.2903765385037941, sd: 0.01327875310307311, n: 1000}
    speed_mps: {mean: 2.5734770444035324, sd: 0.005367715559838456, n: 926}   # non-falling trials
    step_length_m: {mean: 0.7319329257319318, sd: 0.00226367748864984, n: 926}
    double_stance_pct: {mean: 6.419611899942217, sd: 0.03370097651867476, n: 926}
