# Trials of the paper's 2D FIL, SIL and RSIL stages (Solomon, Locascio & Hartmann 2012,
# Sections 2.7.2-2.7.3): rough terrain (Section 2.2), fitness = hip distance before a fall or
# before C_tau = 1000 N m s of joint torque cost is spent.
# Use: lrwalk eval GENOTYPE --config configs/trial/paper2d_fil.yaml --terrains 1000 --seed 1
# Every key is optional; the values below are the built-in defaults
# (include/lrwalk/trial/trial.hpp, where each key's unit, range and reason are documented),
# except torque_budget (default 3000 N m s, the LPD value).
terrain:
  preset: paper2d        # terrain/paper2d.yaml, a new profile per trial from {seed, trial}
torque_budget: 1000      # N m s, C_tau (Eq. 4)
time_cap: 60             # s, ends a walker that never spends its budget (not a fall)
stall:                   # ends a walker that stopped progressing (not a fall)
  window: 5              # s (0: off)
  min_progress: 0.05     # m of hip x per window
joint_limits: true       # Table 2 soft limits
integrator:
  method: semi_implicit_euler
  dt: 0.0002             # s, the paper's 0.2 ms
  implicit_contact_damping: true
fall:                    # a flight phase and a diverged state are always falls
  min_hip_height: 0.5    # m above the terrain under the hip (standing: 0.927 m)
  max_torso_angle: 1.0   # rad from the vertical
  knee_contact: true     # a knee or the hip in the ground is a fall
start:
  hip_x: 0.0             # m, standing pose, feet flat
