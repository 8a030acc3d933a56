# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 1
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.94719308182838
    final_terrains: 100
    fall_pct: 32
    fitness_m: {mean: 17.053365712407388, sd: 6.133746684183272, n: 100}
    cmt: {mean: 0.2606977486462666, sd: 0.05448475998922444, n: 100}
    speed_mps: {mean: 1.6757443759870885, sd: 0.02002882281009899, n: 68}   # non-falling trials
    step_length_m: {mean: 1.1692427388096172, sd: 0.012902038105998532, n: 68}
    double_stance_pct: {mean: 11.958858636247601, sd: 0.5744949339102886, n: 68}
  prune:
    winner: best_prune.yaml
    connections: 60
    nonlocal_connections: 42
    tournament_mean_fitness_m: 18.76398713961148
    final_terrains: 1000
    fall_pct: 39.4
    fitness_m: {mean: 14.57081959234182, sd: 7.9056855574794405, n: 1000}
    cmt: {mean: 0.2953610412364852, sd: 0.08281461002101598, n: 1000}
    speed_mps: {mean: 1.6991474262360446, sd: 0.016762634162547845, n: 606}   # non-falling trials
    step_length_m: {mean: 1.1475484116046701, sd: 0.011096185169775754, n: 606}
    double_stance_pct: {mean: 12.644713558568956, sd: 0.4671527096446957, n: 606}
  post_prune:
    winner: best_post_prune.yaml
    connections: 58
    nonlocal_connections: 40
    tournament_mean_fitness_m: 19.60540888475909
    final_terrains: 1000
    fall_pct: 32.2
    fitness_m: {mean: 16.921067379026145, sd: 6.212233395935831, n: 1000}
    cmt: {mean: 0.2579714654683232, sd: 0.04157640008826475, n: 1000}
    speed_mps: {mean: 1.6900553314603057, sd: 0.012854847066173809, n: 678}   # non-falling trials
    step_length_m: {mean: 1.1671258801833264, sd: 0.010628208526874386, n: 678}
    double_stance_pct: {mean: 11.801890896650074, sd: 0.5264996725565597, n: 678}
