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
