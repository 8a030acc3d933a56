# lrwalk evolve: per stage, the tournament winner and its figures on the final terrains
seed: 1
stages:
  fil:
    winner: best_fil.yaml
    connections: 96
    nonlocal_connections: 78
    tournament_mean_fitness_m: 16.94719308182838
    final_terrains: 100
    fall_pct: 32
    fitness_m: {mean: 17.053365712407388, sd: 6.133746684183272, n: 100}
    cmt: {mean: 0.2606977486462666, sd: 0.05448475998922444, n: 100}
    speed_mps: {mean: 1.6757443759870885, sd: 0.02002882281009899, n: 68}   # non-falling trials
    step_length_m: {mean: 1.1692427388096172, sd: 0.012902038105998532, n: 68}
    double_stance_pct: {mean: 11.958858636247601, sd: 0.5744949339102886, n: 68}
  prune:
    winner: best_prune.yaml
    connections: 73
    nonlocal_connections: 55
    tournament_mean_fitness_m: 19.389142917325476
    final_terrains: 1000
    fall_pct: 27.3
    fitness_m: {mean: 15.812396473403924, sd: 7.102394698250921, n: 1000}
    cmt: {mean: 0.2856462743071843, sd: 0.06292286578000231, n: 1000}
    speed_mps: {mean: 1.7176472523351225, sd: 0.018655902256962727, n: 727}   # non-falling trials
    step_length_m: {mean: 1.1468213770862399, sd: 0.012673267469615106, n: 727}
    double_stance_pct: {mean: 12.438897207054353, sd: 0.32395331086294443, n: 727}
  post_prune:
    winner: best_post_prune.yaml
    connections: 59
    nonlocal_connections: 41
    tournament_mean_fitness_m: 18.027877180484346
    final_terrains: 1000
    fall_pct: 39.8
    fitness_m: {mean: 15.094253719333214, sd: 7.0493196883811855, n: 1000}
    cmt: {mean: 0.2811765937159276, sd: 0.0573906244897291, n: 1000}
    speed_mps: {mean: 1.7252205957657583, sd: 0.027551763357537555, n: 602}   # non-falling trials
    step_length_m: {mean: 1.1846045994356211, sd: 0.011971061168892072, n: 602}
    double_stance_pct: {mean: 11.86998904444741, sd: 1.5772779030531139, n: 602}
