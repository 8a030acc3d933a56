# Flat ground (y = 0 everywhere): the paper's grid with the roughness scaled to 0. Used for
# gait initiation, sanity checks and tests. Keys and units: docs/TERRAIN.md.
# Use: lrwalk terrain flat --seed 1
spacing: 0.1      # m between profile points
step: 0.0176      # m, random-walk vertical step (scaled to 0 below)
smoothing: 5      # points in the centred moving average (odd)
flat_until: 0.2   # m
length: 500       # m
scale: 0.0        # no roughness: every height is exactly 0
