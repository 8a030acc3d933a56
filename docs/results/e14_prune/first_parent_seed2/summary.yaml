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
  prune:
    winner: best_prune.yaml
    connections: 54
    nonlocal_connections: 36
    tournament_mean_fitness_m: 17.472865467195227
    final_terrains: 1000
    fall_pct: 26.1
    fitness_m: {mean: 15.62234789279805, sd: 6.715535269961362, n: 1000}
    cmt: {mean: 0.2677581955664272, sd: 0.06527237558432364, n: 1000}
    speed_mps: {mean: 1.6845447081987517, sd: 0.021325525020723053, n: 739}   # non-falling trials
    step_length_m: {mean: 1.1441990513739946, sd: 0.01306553036977068, n: 739}
    double_stance_pct: {mean: 11.493801778581886, sd: 0.40142359046757786, n: 739}
  post_prune:
    winner: best_post_prune.yaml
    connections: 51
    nonlocal_connections: 33
    tournament_mean_fitness_m: 17.069713845838166
    final_terrains: 1000
    fall_pct: 35.1
    fitness_m: {mean: 15.62014318138516, sd: 7.675779942497779, n: 1000}
    cmt: {mean: 0.28924002774651664, sd: 0.08476419219334413, n: 1000}
    speed_mps: {mean: 1.7156934139703521, sd: 0.016316536626102454, n: 649}   # non-falling trials
    step_length_m: {mean: 1.1554592309391776, sd: 0.01068792040096614, n: 649}
    double_stance_pct: {mean: 12.040408071485805, sd: 0.4098200493688762, n: 649}
