# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.486192915951104
    final_terrains: 1000
    fall_pct: 30.6
    fitness_m: {mean: 14.877564270801862, sd: 5.893119065200729, n: 1000}
    cmt: {mean: 0.1734160563834849, sd: 0.035291389355962, n: 1000}
    speed_mps: {mean: 1.4554468315675095, sd: 0.022416603022615417, n: 694}   # non-falling trials
    step_length_m: {mean: 1.0734009421796362, sd: 0.01514490619578621, n: 694}
    double_stance_pct: {mean: 9.211946728380855, sd: 0.5229078455757683, n: 694}
