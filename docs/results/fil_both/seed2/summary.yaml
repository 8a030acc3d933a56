# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 17.346061711585797
    final_terrains: 1000
    fall_pct: 5.9
    fitness_m: {mean: 17.093547715881556, sd: 2.578886885461308, n: 1000}
    cmt: {mean: 0.16060421963116406, sd: 0.020207303200342537, n: 1000}
    speed_mps: {mean: 1.5220592837732074, sd: 0.023159170313619602, n: 941}   # non-falling trials
    step_length_m: {mean: 1.0649610892466883, sd: 0.016567704273002904, n: 941}
    double_stance_pct: {mean: 8.230748202205534, sd: 0.7924982024745945, n: 941}
