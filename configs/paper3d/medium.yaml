# A medium version of configs/paper3d/pipeline.yaml (~45 min on 2 cores): the same stages, mask,
# bootstrap and strategy, with population 60, 150 + 150 generations (the curriculum over 150, not
# 800), a 30 s time cap and smaller tournaments. docs/RESULTS.md reports its run.
# Run: scripts/lrwalk evolve configs/paper3d/medium.yaml      (from the repository root)
seed: 1
runs: 1
threads: 0
trial3d:
  # 150 m of terrain (the presets have 60): our walkers reach 60 m before spending C_tau = 1000
  # N m s, and a trial that reaches the end ends there (terrain_end, docs/MODEL3D.md)
  terrain: {preset: slightly_rough, length: 150}
  time_cap: 30
stages:
  - name: sil
    mask: paper_sil3d
    init: bootstrap
    bootstrap_from: configs/genotypes/flame_lpd.yaml
    bootstrap_sigma: 0.05
    generations: 150
    torque_budget: 1000
    strategy: {population: 60, elitism: false, sigma: 0.005}
    tournament: {elites: 20, terrains: 10, final_terrains: 200}
  - name: rough
    init: carry
    generations: 150
    torque_budget: 1000
    roughness: {from: 1, to: 10}
    strategy: {population: 60, elitism: false, sigma: 0.005}
    tournament: {elites: 20, terrains: 10, final_terrains: 200, terrain: tournament_3d}
