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
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 18.568458057272014
    final_terrains: 1000
    fall_pct: 40
    fitness_m: {mean: 15.673083694225287, sd: 6.999405959824713, n: 1000}
    cmt: {mean: 0.27182029915755224, sd: 0.051170664949306034, n: 1000}
    speed_mps: {mean: 1.700830046778705, sd: 0.05059636291718581, n: 600}   # non-falling trials
    step_length_m: {mean: 1.1852064548962196, sd: 0.014344249624985286, n: 600}
    double_stance_pct: {mean: 12.055880129718094, sd: 3.1481534023349895, n: 600}
