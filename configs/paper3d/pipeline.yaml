# The paper's 3D experiment (Sections 2.7.3-2.7.4, 3.5) on the Flame walker (docs/MODEL3D.md):
#   stage 1 "sil":   the SIL mask of Section 2.5.3 (configs/masks/paper_sil3d.yaml: the six shared
#                    networks keep the 2D RSIL connections, hip adduction gets torso roll and yaw,
#                    its own angle and the stance ankle angle with their rates), bootstrapped from
#                    a hand-chosen LPD genotype (configs/genotypes/flame_lpd.yaml: increasing
#                    inter-leg angle, locked stance knee; every other weight zero); no elitism;
#                    C_tau = 1000 N m s; sigma as in 2D FIL; on slightly rough terrain (r = 0.002,
#                    ~0.36 % leg length).
#   stage 2 "rough": the curriculum of Section 3.5.2, the terrain roughness raised ten-fold
#                    (0.36 % -> 3.55 % leg length, r 0.002 -> 0.02) over 800 generations; the
#                    tournament on tournament_3d (r = 0.01, ~2 % leg length).
# Run: scripts/lrwalk evolve configs/paper3d/pipeline.yaml      (from the repository root)
# A shorter run that fits a workstation session: configs/paper3d/quick.yaml.
seed: 1
runs: 1
threads: 0
trial3d:
  # 150 m of terrain (the presets have 60): our walkers reach 60 m before spending C_tau = 1000
  # N m s, and a trial that reaches the end ends there (terrain_end, docs/MODEL3D.md)
  terrain: {preset: slightly_rough, length: 150}
  time_cap: 60
stages:
  - name: sil
    mask: paper_sil3d
    init: bootstrap
    bootstrap_from: configs/genotypes/flame_lpd.yaml
    bootstrap_sigma: 0.05
    generations: 500
    torque_budget: 1000
    strategy: {population: 150, elitism: false, sigma: 0.005}
    tournament: {elites: 50, terrains: 20, final_terrains: 1000}
  - name: rough
    init: carry
    generations: 800
    torque_budget: 1000
    roughness: {from: 1, to: 10}
    strategy: {population: 150, elitism: false, sigma: 0.005}
    tournament: {elites: 50, terrains: 20, final_terrains: 1000, terrain: tournament_3d}
