# A passive walker (no torques) released from standing on the paper's rough terrain: it collapses
# onto the joint limits and the ground. Shows contact, limits and terrain together.
model: {kind: 2d}
terrain: {kind: paper2d, seed: 7}
controller: {kind: none}
joint_limits: true
initial_state: {pose: standing, hip_x: 0.0}
duration: 2.0
output: {every: 25}
