# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 4
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 18.441378734419747
    final_terrains: 1000
    fall_pct: 41.2
    fitness_m: {mean: 19.224992964497194, sd: 8.800806210032022, n: 1000}
    cmt: {mean: 0.2719837593977231, sd: 0.033184475305007545, n: 1000}
    speed_mps: {mean: 1.603485793815367, sd: 0.07239578898903538, n: 588}   # non-falling trials
    step_length_m: {mean: 0.8763171597564472, sd: 0.03357155080109118, n: 588}
    double_stance_pct: {mean: 10.430377317891514, sd: 1.1610567801485343, n: 588}
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 17.40311453479476
    final_terrains: 1000
    fall_pct: 26.4
    fitness_m: {mean: 15.555371580691787, sd: 5.440561394811276, n: 1000}
    cmt: {mean: 0.17800006894419598, sd: 0.06639960970631566, n: 1000}
    speed_mps: {mean: 1.4951361696342942, sd: 0.03178248067803367, n: 736}   # non-falling trials
    step_length_m: {mean: 1.0234395924984878, sd: 0.01700404651276507, n: 736}
    double_stance_pct: {mean: 8.84026851060754, sd: 0.6921815085780286, n: 736}
  prune:
    winner: best_prune.yaml
    connections: 47
    nonlocal_connections: 29
    tournament_mean_fitness_m: 15.8031464380846
    final_terrains: 1000
    fall_pct: 18.4
    fitness_m: {mean: 14.921632614753893, sd: 5.465118612762665, n: 1000}
    cmt: {mean: 0.18715378479974687, sd: 0.18671399295529503, n: 1000}
    speed_mps: {mean: 1.39215278896617, sd: 0.026770543786567805, n: 816}   # non-falling trials
    step_length_m: {mean: 1.0033995048093192, sd: 0.017494349410650253, n: 816}
    double_stance_pct: {mean: 9.31073689498931, sd: 0.5741494154489025, n: 816}
  post_prune:
    winner: best_post_prune.yaml
    connections: 46
    nonlocal_connections: 28
    tournament_mean_fitness_m: 13.091299800587686
    final_terrains: 1000
    fall_pct: 35.1
    fitness_m: {mean: 12.838193215360777, sd: 6.836194929223929, n: 1000}
    cmt: {mean: 0.19766190297405448, sd: 0.07357372801079728, n: 1000}
    speed_mps: {mean: 1.452034157752303, sd: 0.024034404224098332, n: 649}   # non-falling trials
    step_length_m: {mean: 1.0237271990253378, sd: 0.015469426569638895, n: 649}
    double_stance_pct: {mean: 10.775998936914977, sd: 0.7186010858119193, n: 649}
