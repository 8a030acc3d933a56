# The 2D rough terrain of Solomon, Locascio & Hartmann (2012), Section 2.2.
# Points every 0.1 m; heights are a random walk with steps of +-0.0176 m smoothed by a centred
# 5-point moving average, so |slope| <= atan(0.0176 / 0.1) = 9.98 deg (the paper's +-10 deg) and
# the step-to-step sd over 1 m is ~5.5% of the 0.928 m leg length (paper: ~5.4%).
# The ground is exactly flat (y = 0) up to x = 0.2 m, just beyond the standing walker's toes
# (x = 0.158 m). Keys and units: docs/TERRAIN.md. Use: lrwalk terrain paper2d --seed 1
spacing: 0.1      # m between profile points
step: 0.0176      # m, random-walk vertical step
smoothing: 5      # points in the centred moving average (odd)
flat_until: 0.2   # m, y = 0 for x <= this
length: 500       # m, profile from x = -2 m to here, flat beyond
scale: 1.0        # multiplies all heights
