# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.286341902772565
learning_rates: {upper_body: 0.19866018159152876, inter_leg: 0.30271434706892375, stance_knee: 0.2693106392952466, swing_knee: 0.03295475627044489, stance_ankle: 0.02317042136534007, swing_ankle: 0.16244421285154065}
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
  upper_body: {phi_b: 1.0421775553391057, dphi_b: 0.6309763201257044, bias: 0.46921544821258193}
  inter_leg: {phi_il: -1.7961786820477663, dphi_il: -0.805306964302948, bias: 0.9465358839994117}
  stance_knee: {phi_k_st: -1.8740274358352815, dphi_k_st: -3.153901486540204, bias: 1.8980386459718108}
  swing_knee: {phi_k_sw: -0.10319787286906155, dphi_k_sw: -0.16469876889629287, bias: 0.15188177567572927}
  stance_ankle: {phi_a_st: -2.9858629699724175, dphi_a_st: 0.01937968965805949, bias: -0.3642521475583561}
  swing_ankle: {phi_a_sw: -0.1962603305438757, dphi_a_sw: -0.16047068079258223, bias: 0.07830923182389933}
init:
  upper_body: {phi_b: 0.287918092655986, dphi_b: 0.2703235351022, bias: -0.024230163814233943}
  inter_leg: {phi_il: 0.16706164766512632, dphi_il: -0.23327116176211574, bias: 0.388041173061274}
  stance_knee: {phi_k_st: -0.6378394842659751, dphi_k_st: -1.340747110162887, bias: 0.6073173545947209}
  swing_knee: {phi_k_sw: -0.3337334820865678, dphi_k_sw: -0.4470395721015351, bias: -0.21152261228556454}
  stance_ankle: {phi_a_st: -1.975648345901538, dphi_a_st: 0.18782867187820537, bias: -0.26231240906973474}
  swing_ankle: {phi_a_sw: -0.008023157330164553, dphi_a_sw: -0.6583302808727354, bias: -0.18465743717164856}
