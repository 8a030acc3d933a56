# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 1
stages:
  sil:
    winner: best_sil.yaml
    connections: 42
    nonlocal_connections: 21
    tournament_mean_fitness_m: 77.05997947731643
    final_terrains: 1000
    fall_pct: 5.4
    fitness_m: {mean: 75.95631515126496, sd: 5.514293179127741, n: 1000}
    cmt: {mean: 0.28608492313309675, sd: 0.0007553769231169234, n: 1000}
    speed_mps: {mean: 2.2239437330869105, sd: 0.003428214393893637, n: 946}   # non-falling trials
    step_length_m: {mean: 0.561384087433277, sd: 0.0006619583596687907, n: 946}
    double_stance_pct: {mean: 4.103037100959299, sd: 0.036521291967110736, n: 946}
  rough:
    winner: best_rough.yaml
    connections: 42
    nonlocal_connections: 21
    tournament_mean_fitness_m: 50.256894398092115
    final_terrains: 1000
    fall_pct: 69.4
    fitness_m: {mean: 42.97632332161398, sd: 19.98286366156739, n: 1000}
    cmt: {mean: 0.3054457370369458, sd: 0.009172787650644292, n: 1000}
    speed_mps: {mean: 1.6212746734007102, sd: 0.010003228249247256, n: 306}   # non-falling trials
    step_length_m: {mean: 0.5107306681023711, sd: 0.001922803031262094, n: 306}
    double_stance_pct: {mean: 3.0538965932551383, sd: 0.05421100636893733, n: 306}
