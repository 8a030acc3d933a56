# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 19.863425549412376
    final_terrains: 1000
    fall_pct: 44.8
    fitness_m: {mean: 18.887323178488437, sd: 9.207450532050334, n: 1000}
    cmt: {mean: 0.2934415300834875, sd: 0.07424473823938137, n: 1000}
    speed_mps: {mean: 1.6533832810844478, sd: 0.06443846318499614, n: 552}   # non-falling trials
    step_length_m: {mean: 0.8969108070418657, sd: 0.02600906962841849, n: 552}
    double_stance_pct: {mean: 9.611209811121793, sd: 0.9948412907999579, n: 552}
