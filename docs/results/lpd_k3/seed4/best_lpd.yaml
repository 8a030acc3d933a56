# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 1.0776564428445952
learning_rates: {upper_body: 0.19234838388756456, inter_leg: 0.10902416593761372, stance_knee: 0.15928912875114826, swing_knee: 0.05281661684356759, stance_ankle: 0.2720338750810753, swing_ankle: 0.07820066644189921}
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
  upper_body: {phi_b: 1.6067365356729981, dphi_b: 0.701545286495836, bias: 0.6405051798912631}
  inter_leg: {phi_il: -2.1179652992468405, dphi_il: 0.04686973993375344, bias: 0.6443333342561717}
  stance_knee: {phi_k_st: -2.4963437707652516, dphi_k_st: -2.8119435847431777, bias: 2.555932270397932}
  swing_knee: {phi_k_sw: 0.04194232086870927, dphi_k_sw: -0.001291004387028215, bias: 0.029523590357161622}
  stance_ankle: {phi_a_st: -2.318973464799802, dphi_a_st: -0.037117850929073805, bias: -1.1350087526702017}
  swing_ankle: {phi_a_sw: -0.503920534144391, dphi_a_sw: -0.09987815133937734, bias: 0.02692522514641847}
init:
  upper_body: {phi_b: 0.05325141937386635, dphi_b: 0.014473838056722801, bias: 0.0282611144964381}
  inter_leg: {phi_il: -0.22071474752263034, dphi_il: 0.3332375669045176, bias: 0.3190984951175797}
  stance_knee: {phi_k_st: 0.07363241898542311, dphi_k_st: -0.9045091714005894, bias: -0.15066032395357462}
  swing_knee: {phi_k_sw: -0.3055014301736921, dphi_k_sw: -0.2287541368049063, bias: 0.11891698647057286}
  stance_ankle: {phi_a_st: -0.1182750896727902, dphi_a_st: -0.21343092815917022, bias: 0.4243295877863349}
  swing_ankle: {phi_a_sw: -0.24133371628129044, dphi_a_sw: -0.05415966799195777, bias: 0.060755348920195566}
