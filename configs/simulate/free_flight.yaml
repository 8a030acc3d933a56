# The issue's example: the walker tumbling in free flight (no ground, no torques, no limits),
# integrated with RK4. Total energy must stay constant (see the summary).
model: {kind: 2d}
terrain: {kind: none}          # none | flat | a preset name, with seed
controller: {kind: none}
joint_limits: false
initial_state:
  q:  [0.1, 1.5, 0.1, 0.3, -0.5, 0.2, -0.2, -0.1, -0.1]
  qd: [0.5, 0.2, 0.5, 2, -3, 1, -1, 1.5, -0.5]
integrator: {method: rk4, dt: 1.0e-4}
duration: 0.5
output: {every: 1}
