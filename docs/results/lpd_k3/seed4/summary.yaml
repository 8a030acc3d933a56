# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 22.34707467565424
    final_terrains: 1000
    fall_pct: 29.3
    fitness_m: {mean: 21.65176681461784, sd: 7.173147170045208, n: 1000}
    cmt: {mean: 0.34152265283096883, sd: 0.018317881686846255, n: 1000}
    speed_mps: {mean: 1.6398433823702414, sd: 0.05117369192997506, n: 707}   # non-falling trials
    step_length_m: {mean: 0.6747713203285658, sd: 0.022736919471102957, n: 707}
    double_stance_pct: {mean: 16.137392513961082, sd: 1.162161239134537, n: 707}
