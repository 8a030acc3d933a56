# A short version of configs/paper3d/pipeline.yaml that fits a 2-core workstation session
# (~15 min): the same stages, mask, bootstrap and strategy, with a smaller population, fewer
# generations, a 30 s time cap and smaller tournaments. docs/RESULTS.md reports its run.
# Run: scripts/lrwalk evolve configs/paper3d/quick.yaml      (from the repository root)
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
    generations: 60
    torque_budget: 1000
    strategy: {population: 40, elitism: false, sigma: 0.005}
    tournament: {elites: 10, terrains: 10, final_terrains: 100}
  - name: rough
    init: carry
    generations: 60
    torque_budget: 1000
    roughness: {from: 1, to: 10}
    strategy: {population: 40, elitism: false, sigma: 0.005}
    tournament: {elites: 10, terrains: 10, final_terrains: 100, terrain: tournament_3d}
