# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 14.497184185326194
    final_terrains: 100
    fall_pct: 39
    fitness_m: {mean: 16.12338283732491, sd: 6.673852384048261, n: 100}
    cmt: {mean: 0.2741712767470403, sd: 0.047815156556454005, n: 100}
    speed_mps: {mean: 1.7124827396753384, sd: 0.022833572789751084, n: 61}   # non-falling trials
    step_length_m: {mean: 1.185096004540187, sd: 0.011979741362455486, n: 61}
    double_stance_pct: {mean: 11.920156770860658, sd: 0.4972673807609709, n: 61}
