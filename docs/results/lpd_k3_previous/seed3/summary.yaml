# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 23.715735038385848
    final_terrains: 1000
    fall_pct: 18
    fitness_m: {mean: 23.071857997655556, sd: 5.457787774609299, n: 1000}
    cmt: {mean: 0.27071154587663876, sd: 0.04347252571690182, n: 1000}
    speed_mps: {mean: 1.5297512215113849, sd: 0.056638491979403176, n: 820}   # non-falling trials
    step_length_m: {mean: 0.8530618180293092, sd: 0.03616437696078139, n: 820}
    double_stance_pct: {mean: 12.718381864059092, sd: 0.9561637822289225, n: 820}
