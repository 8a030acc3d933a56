# resolved config (defaults filled in); run seed 4
seed: 4
runs: 1
seeds: []
threads: 1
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
      damping: always
    knee_limit:
      min: -1.5707963267948966
      max: 0
      kp: 3000
      kd: 150
      damping: always
    ankle_limit:
      min: -0.7853981633974483
      max: 0.7853981633974483
      kp: 50
      kd: 2.5
      damping: always
    contact:
      k: 50000
      c: 2500
      kt: 50000
      ct: 2500
      mu_static: 1.2
      mu_kinetic: 0.6
      damper: push_only
  terrain:
    preset: paper2d
  torque_budget: 3000
  time_cap: 120
  work_budget: 0
  stall:
    window: 5
    min_progress: 0.05
  double_stance_roles: previous
  joint_limits: true
  count_limit_torques: false
  torque_cost: joint_motors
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
pd_population:
  kp: [300, 100, 300, 10, 300, 20]
  kd: [15, 0, 15, 0, 0, 1]
  set_min: -1
  set_max: 1
  init_min: -0.01
  init_max: 0.01
  alpha_min: 0.8
  alpha_max: 1.2
  output_scale: 100
stages: [{name: lpd, mask: lpd, init: pd, bootstrap_sigma: 0.05, bootstrap_from: "", generations: 500, torque_budget: 3000, strategy: {population: 150, parent_fraction: 0.2, elitism: true, p_crossover: 0.25, p_mutation: 0.25, sigma: 0.05, alpha_mutation: additive, alpha_tau: 0.1, t_init_sigma: 0.05, crossover_mask: first_parent}, tournament: {elites: 50, terrains: 20, final_terrains: 1000, terrain: ""}, terrain: "", restart: {after: 30, min_fitness: 10, max: 3}, evaluation_terrains: 3, shared_terrain: false}]
