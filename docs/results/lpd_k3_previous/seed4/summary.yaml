# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 22.338208702748886
    final_terrains: 1000
    fall_pct: 23.5
    fitness_m: {mean: 22.469985297473983, sd: 6.313059449731601, n: 1000}
    cmt: {mean: 0.2725559877845719, sd: 0.024977618633245942, n: 1000}
    speed_mps: {mean: 1.562866404834128, sd: 0.054096758665617736, n: 765}   # non-falling trials
    step_length_m: {mean: 0.8618685013084468, sd: 0.0351550156202342, n: 765}
    double_stance_pct: {mean: 10.369512516495488, sd: 0.7557046039881355, n: 765}
