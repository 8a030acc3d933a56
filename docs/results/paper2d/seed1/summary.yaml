# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 1
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 3.3293767504288914
    final_terrains: 1000
    fall_pct: 96.1
    fitness_m: {mean: 3.271529655867768, sd: 0.5122122592345473, n: 1000}
    cmt: {mean: 10.238726829648503, sd: 10.616133955127339, n: 1000}
    speed_mps: {mean: 0.4316111205583037, sd: 0.06952502745931492, n: 39}   # non-falling trials
    step_length_m: {mean: nan, sd: nan, n: 0}
    double_stance_pct: {mean: 90.39580594352834, sd: 10.656639604932575, n: 39}
