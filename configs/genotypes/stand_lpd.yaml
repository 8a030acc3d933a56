# Hand-built LPD genotype (no evolution): PD controllers holding the standing pose
# (lean 0.0544 rad at the ankles, model2d::standing_lean_rad) on every network.
# It stands on flat ground for the whole time cap (and on paper2d, whose first
# 0.2 m are flat): lrwalk eval configs/genotypes/stand_lpd.yaml --terrains 10 --seed 1
#   --set terrain.preset=flat --set stall.window=0 --set time_cap=30   (no fall; ends at the
#   time cap; holding the pose costs ~80 N m, so the default 3000 N m s budget lasts 37 s)
# Made by: lrwalk pd-genotype --kp 1000,1000,1000,1000,2000,2000 --kd 100,100,100,100,60,60 --set-point -0.0544,0,0,0,0.0544,0.0544 --out configs/genotypes/stand_lpd.yaml
# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: false
learning_rates: {upper_body: 1, inter_leg: 1, stance_knee: 1, swing_knee: 1, stance_ankle: 1, swing_ankle: 1}
normalisation:
  phi_b: {scale: 2, shift: -0}
  phi_t_st: {scale: 1, shift: -0}
  phi_il: {scale: 0.6666666666666666, shift: -0}
  phi_k_st: {scale: 1.2732395447351628, shift: 1}
  phi_k_sw: {scale: 1.2732395447351628, shift: 1}
  phi_a_st: {scale: 1.2732395447351628, shift: -0}
  phi_a_sw: {scale: 1.2732395447351628, shift: -0}
  dphi_b: {scale: 0.3333333333333333, shift: -0}
  dphi_t_st: {scale: 0.25, shift: -0}
  dphi_il: {scale: 0.1, shift: -0}
  dphi_k_st: {scale: 0.06666666666666667, shift: -0}
  dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
  dphi_a_st: {scale: 0.1, shift: -0}
  dphi_a_sw: {scale: 0.1, shift: -0}
  DS: {scale: 2, shift: -1}
walk:
  upper_body: {phi_b: 5, dphi_b: 3, bias: 0.5439999999999999}
  inter_leg: {phi_il: -15, dphi_il: -10, bias: 0}
  stance_knee: {phi_k_st: -7.853981633974483, dphi_k_st: -15, bias: 7.853981633974483}
  swing_knee: {phi_k_sw: -7.853981633974483, dphi_k_sw: -15, bias: 7.853981633974483}
  stance_ankle: {phi_a_st: -15.707963267948966, dphi_a_st: -5.999999999999999, bias: 1.0879999999999999}
  swing_ankle: {phi_a_sw: -15.707963267948966, dphi_a_sw: -5.999999999999999, bias: 1.0879999999999999}
