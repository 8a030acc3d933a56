# The 3D trial of Sections 2.6-2.7 and 3.5 (Flame walker in ODE, docs/MODEL3D.md): slightly
# rough heightfield terrain, C_tau = 1000 N m s, the fixed start state with the swing foot in
# the air. Use: lrwalk eval GENOTYPE3D -c configs/trial/paper3d.yaml -n 100 --seed 1
# 150 m of terrain (the presets have 60): our walkers reach 60 m before spending C_tau = 1000
# N m s, and a trial that reaches the end ends there (terrain_end, docs/MODEL3D.md)
terrain: {preset: slightly_rough, length: 150}
torque_budget: 1000
time_cap: 60
