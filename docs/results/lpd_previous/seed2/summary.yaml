# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 19.089589050748124
    final_terrains: 1000
    fall_pct: 49.7
    fitness_m: {mean: 17.569113426776774, sd: 9.415015829380344, n: 1000}
    cmt: {mean: 0.25756906122347734, sd: 0.079286531796257, n: 1000}
    speed_mps: {mean: 1.4635612374176128, sd: 0.07364962151304341, n: 503}   # non-falling trials
    step_length_m: {mean: 0.865140383085876, sd: 0.03137904009916804, n: 503}
    double_stance_pct: {mean: 10.574437566541084, sd: 1.1410552812771817, n: 503}
