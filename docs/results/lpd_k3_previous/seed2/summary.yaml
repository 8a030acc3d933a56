# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 23.240284386173222
    final_terrains: 1000
    fall_pct: 20.1
    fitness_m: {mean: 22.777687713113266, sd: 6.421603431600423, n: 1000}
    cmt: {mean: 0.26280004133420587, sd: 0.047173329781794365, n: 1000}
    speed_mps: {mean: 1.4969361745409537, sd: 0.05615962667146873, n: 799}   # non-falling trials
    step_length_m: {mean: 0.8495569943332314, sd: 0.03473765332413134, n: 799}
    double_stance_pct: {mean: 11.907667024623068, sd: 0.8784770793530902, n: 799}
