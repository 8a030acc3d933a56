# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  rsil:
    winner: best_rsil.yaml
    connections: 32
    nonlocal_connections: 14
    tournament_mean_fitness_m: 12.80848724326243
    final_terrains: 1000
    fall_pct: 22.8
    fitness_m: {mean: 12.751506425952178, sd: 4.597085572832929, n: 1000}
    cmt: {mean: 0.20498393400933432, sd: 0.03827978641023822, n: 1000}
    speed_mps: {mean: 1.340196069263767, sd: 0.024510381678176832, n: 772}   # non-falling trials
    step_length_m: {mean: 1.107658321821631, sd: 0.02205655798684929, n: 772}
    double_stance_pct: {mean: 13.324799158174205, sd: 0.6172403433971282, n: 772}
