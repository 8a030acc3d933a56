# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.542891250069395
    final_terrains: 1000
    fall_pct: 11.4
    fitness_m: {mean: 16.837732516057322, sd: 3.4955112077640123, n: 1000}
    cmt: {mean: 0.2630300592427772, sd: 0.03740300209878527, n: 1000}
    speed_mps: {mean: 1.6082963770420684, sd: 0.013437894317855846, n: 886}   # non-falling trials
    step_length_m: {mean: 1.1432187365588837, sd: 0.012227036831363143, n: 886}
    double_stance_pct: {mean: 13.579090725705836, sd: 0.41221274811651454, n: 886}
