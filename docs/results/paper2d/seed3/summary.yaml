# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 3
stages:
  lpd:
    winner: best_lpd.yaml
    connections: 18
    nonlocal_connections: 0
    tournament_mean_fitness_m: 19.863425549412376
    final_terrains: 1000
    fall_pct: 44.8
    fitness_m: {mean: 18.887323178488437, sd: 9.207450532050334, n: 1000}
    cmt: {mean: 0.2934415300834875, sd: 0.07424473823938137, n: 1000}
    speed_mps: {mean: 1.6533832810844478, sd: 0.06443846318499614, n: 552}   # non-falling trials
    step_length_m: {mean: 0.8969108070418657, sd: 0.02600906962841849, n: 552}
    double_stance_pct: {mean: 9.611209811121793, sd: 0.9948412907999579, n: 552}
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 19.373553862665286
    final_terrains: 1000
    fall_pct: 25.2
    fitness_m: {mean: 16.80091113894144, sd: 5.11750623001379, n: 1000}
    cmt: {mean: 0.26393633560320084, sd: 0.03308269548749509, n: 1000}
    speed_mps: {mean: 1.6400215363192965, sd: 0.05944373562686202, n: 748}   # non-falling trials
    step_length_m: {mean: 1.2028383264720532, sd: 0.01952917434404364, n: 748}
    double_stance_pct: {mean: 9.99251177983774, sd: 3.016473212213841, n: 748}
  prune:
    winner: best_prune.yaml
    connections: 48
    nonlocal_connections: 30
    tournament_mean_fitness_m: 18.290278687614332
    final_terrains: 1000
    fall_pct: 21.8
    fitness_m: {mean: 16.086817411573513, sd: 4.943779188397691, n: 1000}
    cmt: {mean: 0.26582716130852185, sd: 0.026623373249566172, n: 1000}
    speed_mps: {mean: 1.5564225363573192, sd: 0.10277417814478836, n: 782}   # non-falling trials
    step_length_m: {mean: 1.165456512028067, sd: 0.021069091764126892, n: 782}
    double_stance_pct: {mean: 11.502524495727416, sd: 6.094237542663801, n: 782}
  post_prune:
    winner: best_post_prune.yaml
    connections: 45
    nonlocal_connections: 27
    tournament_mean_fitness_m: 17.63397293303797
    final_terrains: 1000
    fall_pct: 5
    fitness_m: {mean: 18.065895411606213, sd: 3.0277188942522186, n: 1000}
    cmt: {mean: 0.2522447812586481, sd: 0.019069580548377593, n: 1000}
    speed_mps: {mean: 1.6100904999078323, sd: 0.10671575192204936, n: 950}   # non-falling trials
    step_length_m: {mean: 1.1606648275903837, sd: 0.019536850398317658, n: 950}
    double_stance_pct: {mean: 12.06773011920411, sd: 6.218254323337142, n: 950}
