# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.6640292905913293
learning_rates: {upper_body: 0.12008625506906816, inter_leg: 0.016826355366314306, stance_knee: 0.07411222993989926, swing_knee: 0.17734173987873952, stance_ankle: 0.019081684300758125, swing_ankle: 0.19338384134134665}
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
  upper_body: {phi_b: 0.9792646953478927, dphi_b: 1.179946240257609, bias: 0.42592158422337556}
  inter_leg: {phi_il: -1.534413515430664, dphi_il: -0.6259223326548138, bias: 0.791188822241859}
  stance_knee: {phi_k_st: -2.226089614061789, dphi_k_st: -2.5510628229015655, bias: 2.268960769890147}
  swing_knee: {phi_k_sw: -0.09153588595858539, dphi_k_sw: -0.1890634616047303, bias: 0.1356782803383973}
  stance_ankle: {phi_a_st: -2.8757682585648703, dphi_a_st: -0.10715083400788343, bias: -0.40266172581894544}
  swing_ankle: {phi_a_sw: -0.13045399399959556, dphi_a_sw: -0.0679325790287283, bias: 0.04253212355483817}
init:
  upper_body: {phi_b: 0.07114184179705374, dphi_b: -0.23061618331216444, bias: 0.1878285374058604}
  inter_leg: {phi_il: 0.08041621297205272, dphi_il: 0.16672482400931013, bias: 0.10825007403665018}
  stance_knee: {phi_k_st: 0.1640190353967638, dphi_k_st: 0.37328694534860973, bias: 0.18081576656058113}
  swing_knee: {phi_k_sw: 0.1518627549076773, dphi_k_sw: 0.2200831611079078, bias: -0.29358498517548304}
  stance_ankle: {phi_a_st: -0.4505536548368706, dphi_a_st: 0.14985784331536342, bias: 0.16071866560284542}
  swing_ankle: {phi_a_sw: 0.0618961308650863, dphi_a_sw: -0.3036357128576887, bias: -0.1326443709300214}
