# Standing still: the static standing pose (legs side by side, feet flat) held by PD torques on
# flat ground, with the default integrator (semi-implicit Euler, 0.2 ms, implicit contact damping).
model: {kind: 2d}
terrain: {kind: flat}
controller: {kind: pd_pose}    # holds the initial joint angles
joint_limits: true
initial_state: {pose: standing}
duration: 3.0
output: {every: 50}            # one row per 10 ms
