# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.9080093837686364
learning_rates: {upper_body: 0.16792158973285073, inter_leg: 0.012239143259572434, stance_knee: 0.4112047758437737, swing_knee: 0.05926726915436282, stance_ankle: 0.10836965539868335, swing_ankle: 0.22502068124111615}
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
  upper_body: {phi_b: 1.5305168483455833, dphi_b: 3.212412609708912, bias: 1.0675174499150306}
  inter_leg: {phi_il: -2.081401739407331, dphi_il: -1.0097972631613428, bias: 1.2070337355175818}
  stance_knee: {phi_k_st: -1.768262119086821, dphi_k_st: -3.6889983955987553, bias: 1.8162873808991677}
  swing_knee: {phi_k_sw: -0.04316272720506553, dphi_k_sw: -0.31498068737891344, bias: 0.037552065350917783}
  stance_ankle: {phi_a_st: -3.8164533406797987, dphi_a_st: -0.024071495584009856, bias: -0.3993502861421871}
  swing_ankle: {phi_a_sw: -0.7763230926173948, dphi_a_sw: -0.5934380732383435, bias: 0.07006150691811448}
init:
  upper_body: {phi_b: 0.8841266660688359, dphi_b: 1.3993203316911342, bias: 0.7607692891695321}
  inter_leg: {phi_il: 0.031133393177899933, dphi_il: 0.15275873994471983, bias: 0.04070760684169054}
  stance_knee: {phi_k_st: -0.816253548521488, dphi_k_st: 0.7935644390795209, bias: 1.180417897684276}
  swing_knee: {phi_k_sw: -0.4554976557631114, dphi_k_sw: 0.8900845276972003, bias: 0.5540260802354581}
  stance_ankle: {phi_a_st: 0.6069816595000248, dphi_a_st: -0.8990880978289347, bias: 0.44757780979421335}
  swing_ankle: {phi_a_sw: -0.8714604368103617, dphi_a_sw: 0.035015105240936456, bias: 0.07542280066819912}
