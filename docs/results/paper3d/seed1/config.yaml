# resolved config (defaults filled in); run seed 1
seed: 1
runs: 1
seeds: []
threads: 0
checkpoint_every: 1
trial:
  model:
    torso:
      mass: 47.5
      com: 0.316
      inertia: 2.966
    thigh:
      mass: 7
      length: 0.43
      com: 0.186
      inertia: 0.134
    shank:
      mass: 3.26
      length: 0.43
      com: 0.186
      inertia: 0.055
    foot:
      mass: 1.02
      length: 0.21
      heel_to_instep: 0.052
      ankle_height: 0.068
      inertia: 0.005
    gravity: 9.81
    hip_limit:
      min: -1.0471975511965976
      max: 1.0471975511965976
      kp: 1000
      kd: 50
    knee_limit:
      min: -1.5707963267948966
      max: 0
      kp: 3000
      kd: 150
    ankle_limit:
      min: -0.7853981633974483
      max: 0.7853981633974483
      kp: 50
      kd: 2.5
    contact:
      k: 50000
      c: 2500
      kt: 50000
      ct: 2500
      mu_static: 1.2
      mu_kinetic: 0.6
  terrain:
    preset: paper2d
  torque_budget: 3000
  time_cap: 60
  work_budget: 0
  stall:
    window: 5
    min_progress: 0.05
  joint_limits: true
  integrator:
    method: semi_implicit_euler
    dt: 2e-04
    implicit_contact_damping: true
  fall:
    min_hip_height: 0.5
    max_torso_angle: 1
    knee_contact: true
    flight_grace: 0
  start:
    hip_x: 0
  simd: auto
trial3d:
  model:
    gravity: 9.81
    dt: 0.001
    torso:
      mass: 5.81
      length: 0.3
      depth: 0.1
      width: 0.2
      com: 0.15
    hip_link:
      mass: 0.219
      length: 0.083
      depth: 0.05
      height: 0.05
    pelvis_width: 0.166
    thigh:
      mass: 1.94
      length: 0.3155
      depth: 0.05
      width: 0.05
      com: 0.15775
    shank:
      mass: 0.26
      length: 0.2915
      depth: 0.04
      width: 0.04
      com: 0.14575
    foot:
      mass: 0.164
      length: 0.2
      width: 0.1
      thickness: 0.014
      heel_to_ankle: 0.05
      ankle_height: 0.043
    hip_add_limit:
      min: -0.35
      max: 0.35
      k: 5000
      c: 50
    hip_limit:
      min: -1.0471975511965976
      max: 1.0471975511965976
      k: 5000
      c: 50
    knee_limit:
      min: -1.5707963267948966
      max: 0
      k: 5000
      c: 50
    ankle_limit:
      min: -0.7853981633974483
      max: 0.7853981633974483
      k: 5000
      c: 50
    ankle_roll:
      k: 30
      c: 0.5
    contact:
      k: 50000
      c: 2500
      mu: 1.2
      sphere_radius: 0.005
    world_erp: 0.2
    world_cfm: 1e-10
    max_speed: 50
    max_angular_speed: 500
    grid_contact: true
    one_body_pelvis: true
  terrain:
    preset: slightly_rough
    length: 150
  torque_budget: 1000
  time_cap: 60
  stall:
    window: 5
    min_progress: 0.05
  fall:
    min_hip_height: 0.35
    max_flight: 0
    max_torso_pitch: 1
    max_torso_roll: 0.5
    body_contact: true
  start:
    left_stance: true
    hip_x: 0
    hip_y: 0
    torso_pitch: 0
    stance_hip: -0.1
    stance_knee: 0
    stance_ankle: 0.1
    swing_hip: -0.347464
    swing_knee: -0.432434
    swing_ankle: 0.779898
    hip_adduction: 0
    stance_rate: -1.71645
    swing_hip_rate: 1.37332
pd_population:
  kp: [300, 100, 300, 10, 300, 20]
  kd: [15, 0, 15, 0, 0, 1]
  set_min: -1
  set_max: 1
  init_min: -0.01
  init_max: 0.01
  alpha_min: 0.8
  alpha_max: 1.2
stages: [{name: sil, mask: paper_sil3d, init: bootstrap, bootstrap_sigma: 0.05, bootstrap_from: configs/genotypes/flame_lpd.yaml, generations: 500, torque_budget: 1000, strategy: {population: 150, parent_fraction: 0.2, elitism: false, p_crossover: 0.25, p_mutation: 0.25, sigma: 0.005, alpha_mutation: additive, alpha_tau: 0.1, t_init_sigma: 0.05, crossover_mask: first_parent}, tournament: {elites: 50, terrains: 20, final_terrains: 1000, terrain: ""}, terrain: ""}, {name: rough, mask: lpd, init: carry, bootstrap_sigma: 0.05, bootstrap_from: "", generations: 800, torque_budget: 1000, strategy: {population: 150, parent_fraction: 0.2, elitism: false, p_crossover: 0.25, p_mutation: 0.25, sigma: 0.005, alpha_mutation: additive, alpha_tau: 0.1, t_init_sigma: 0.05, crossover_mask: first_parent}, tournament: {elites: 50, terrains: 20, final_terrains: 1000, terrain: tournament_3d}, terrain: "", roughness: {from: 1, to: 10}}]
