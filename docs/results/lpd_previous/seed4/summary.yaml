# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 21.615907075554055
    final_terrains: 1000
    fall_pct: 25.9
    fitness_m: {mean: 21.510185894851286, sd: 6.8060486877374835, n: 1000}
    cmt: {mean: 0.28345771478543547, sd: 0.06760018065957854, n: 1000}
    speed_mps: {mean: 1.4553280231284003, sd: 0.08374065446465505, n: 741}   # non-falling trials
    step_length_m: {mean: 0.8315844011950528, sd: 0.04286437323160076, n: 741}
    double_stance_pct: {mean: 13.489710747091284, sd: 1.4913204730520953, n: 741}
