# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 2
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 19.911077753418876
    final_terrains: 1000
    fall_pct: 15.5
    fitness_m: {mean: 20.767975984640252, sd: 5.02826697304713, n: 1000}
    cmt: {mean: 0.2705357019090789, sd: 0.03848722298540363, n: 1000}
    speed_mps: {mean: 1.4183717183610836, sd: 0.06329061712849159, n: 845}   # non-falling trials
    step_length_m: {mean: 0.9382927185921395, sd: 0.023869865346571328, n: 845}
    double_stance_pct: {mean: 9.92521444104808, sd: 0.8080410946853561, n: 845}
