# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 17.46069179432365
    final_terrains: 1000
    fall_pct: 38.4
    fitness_m: {mean: 19.87758209155243, sd: 8.296871399415641, n: 1000}
    cmt: {mean: 0.2611425311973125, sd: 0.03604905625788781, n: 1000}
    speed_mps: {mean: 1.5906860051384992, sd: 0.06595328436326256, n: 616}   # non-falling trials
    step_length_m: {mean: 0.9066912057068915, sd: 0.027019361585318355, n: 616}
    double_stance_pct: {mean: 8.966630306510185, sd: 1.154762530753247, n: 616}
