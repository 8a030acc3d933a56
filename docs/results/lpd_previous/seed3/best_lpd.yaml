# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.2247681833610418
learning_rates: {upper_body: 0.03713261229485257, inter_leg: 0.20900252480609655, stance_knee: 0.22214319302901506, swing_knee: 0.06802383670202283, stance_ankle: 0.22457377500239445, swing_ankle: 0.047737167908776836}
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
  upper_body: {phi_b: 1.132653970010034, dphi_b: 0.47423369549809985, bias: 0.5179382499169612}
  inter_leg: {phi_il: -1.5208473354202827, dphi_il: -0.3916864894304126, bias: 0.6900462457048576}
  stance_knee: {phi_k_st: -2.217044664498195, dphi_k_st: -2.7083311226940343, bias: 2.227486923063331}
  swing_knee: {phi_k_sw: -0.115578890712565, dphi_k_sw: -0.22021894406311593, bias: 0.14027161060569127}
  stance_ankle: {phi_a_st: -2.641217387514504, dphi_a_st: 0.011122295946402745, bias: -0.3956464473523382}
  swing_ankle: {phi_a_sw: -0.21209332609709944, dphi_a_sw: -0.09282737253588229, bias: 0.08084254663017852}
init:
  upper_body: {phi_b: 0.45177863219730147, dphi_b: -0.036565176894789164, bias: -0.4274759843087742}
  inter_leg: {phi_il: 0.21467003042715785, dphi_il: 0.8376128530060559, bias: -0.05062641114779569}
  stance_knee: {phi_k_st: -0.13700574977203406, dphi_k_st: -0.14188300473358584, bias: -0.2656301343553927}
  swing_knee: {phi_k_sw: -0.2429905287161158, dphi_k_sw: 0.04043258272102398, bias: 0.22650306454616248}
  stance_ankle: {phi_a_st: 0.18118350784249707, dphi_a_st: -0.32121316135786543, bias: -0.09140359810434397}
  swing_ankle: {phi_a_sw: 0.36762498976612423, dphi_a_sw: -0.19624557769375256, bias: -0.030361955717705863}
