# Hand-built LPD genotype (no evolution) that takes one real step from the standing
# pose by gait initiation (Eq. 3): the initiation weights hold the standing pose, the
# walking weights lean the torso forward (-0.25 rad), drive the inter-leg angle to
# 0.6 rad, bend the swing knee (-0.6 rad) and lift the swing toe (0.4 rad); over
# t_init = 0.6 s the blend lifts the right foot, swings it forward and it strikes
# ahead (one heel strike), after which the walker falls (it has no walking gait).
# Made by: lrwalk pd-genotype --kp 1000,300,1000,100,1000,50 --kd 100,10,100,10,60,5 --set-point -0.25,0.6,0,-0.6,0.05,0.4 --init-set-point -0.0544,0,0,0,0.0544,0.0544 --init-kp 1000,1000,1000,1000,2000,2000 --init-kd 100,100,100,100,60,60 --t-init 0.6 --out configs/genotypes/step_lpd.yaml
# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.6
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
  upper_body: {phi_b: 5, dphi_b: 3, bias: 2.5}
  inter_leg: {phi_il: -4.5, dphi_il: -1, bias: 1.7999999999999998}
  stance_knee: {phi_k_st: -7.853981633974483, dphi_k_st: -15, bias: 7.853981633974483}
  swing_knee: {phi_k_sw: -0.7853981633974483, dphi_k_sw: -1.5, bias: 0.1853981633974483}
  stance_ankle: {phi_a_st: -7.853981633974483, dphi_a_st: -5.999999999999999, bias: 0.5}
  swing_ankle: {phi_a_sw: -0.39269908169872414, dphi_a_sw: -0.5, bias: 0.2}
init:
  upper_body: {phi_b: 5, dphi_b: 3, bias: 0.5439999999999999}
  inter_leg: {phi_il: -15, dphi_il: -10, bias: 0}
  stance_knee: {phi_k_st: -7.853981633974483, dphi_k_st: -15, bias: 7.853981633974483}
  swing_knee: {phi_k_sw: -7.853981633974483, dphi_k_sw: -15, bias: 7.853981633974483}
  stance_ankle: {phi_a_st: -15.707963267948966, dphi_a_st: -5.999999999999999, bias: 1.0879999999999999}
  swing_ankle: {phi_a_sw: -15.707963267948966, dphi_a_sw: -5.999999999999999, bias: 1.0879999999999999}
