# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.3404743384115532
learning_rates: {upper_body: 0.01657588278063399, inter_leg: 0.06783015193220004, stance_knee: 0.5439973042704263, swing_knee: 0.06348682870874127, stance_ankle: 0.09595138928048044, swing_ankle: 0.0637683357210983}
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
  upper_body: {phi_b: 0.9747439506466381, dphi_b: 0.809722679985767, bias: 0.43432281714385335}
  inter_leg: {phi_il: -1.575808418763248, dphi_il: -0.5978009798669232, bias: 0.8286400810996786}
  stance_knee: {phi_k_st: -2.0221454627020163, dphi_k_st: -3.5017477907940786, bias: 2.093281727332943}
  swing_knee: {phi_k_sw: -0.050486337394025624, dphi_k_sw: -0.2264013311973079, bias: 0.12064860315515996}
  stance_ankle: {phi_a_st: -2.51426960767902, dphi_a_st: -0.0626181515091582, bias: -0.39832885774960586}
  swing_ankle: {phi_a_sw: -0.2269564557852345, dphi_a_sw: -0.06794769467537456, bias: 0.04850979464256243}
init:
  upper_body: {phi_b: -0.7476095303208853, dphi_b: 0.27967690379821036, bias: 0.32900871462178155}
  inter_leg: {phi_il: 0.014648967696382591, dphi_il: 0.011308930070587036, bias: -0.07720596987055056}
  stance_knee: {phi_k_st: -0.10827753391719247, dphi_k_st: 0.12122452132795075, bias: 0.5816757018993844}
  swing_knee: {phi_k_sw: -0.12487321263792936, dphi_k_sw: 0.3836529906889397, bias: 0.0694069541551569}
  stance_ankle: {phi_a_st: 0.035064108714127136, dphi_a_st: 0.1986144604795972, bias: 0.22029302803458697}
  swing_ankle: {phi_a_sw: 0.035320584010241365, dphi_a_sw: -0.08611302436779829, bias: 0.14315356786418373}
