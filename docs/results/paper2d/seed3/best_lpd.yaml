# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.5618937075725838
learning_rates: {upper_body: 0.2633227326145302, inter_leg: 0.13841745799659422, stance_knee: 0.18869764178710546, swing_knee: 0.07448529567400827, stance_ankle: 0.12329420475490563, swing_ankle: 0.3361689739935624}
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
  upper_body: {phi_b: 1.2557314137046518, dphi_b: 2.319659267619971, bias: 0.6974555841935282}
  inter_leg: {phi_il: -2.062368767710437, dphi_il: -1.02315776748173, bias: 1.1190706556651748}
  stance_knee: {phi_k_st: -3.1015032373149904, dphi_k_st: -1.9997403705433148, bias: 3.1883821335635583}
  swing_knee: {phi_k_sw: -0.056275499332832546, dphi_k_sw: -0.2853736014276912, bias: 0.08482828737010953}
  stance_ankle: {phi_a_st: -3.0115189975696293, dphi_a_st: -0.04770608664944197, bias: -0.4434656140642499}
  swing_ankle: {phi_a_sw: -0.41262057696057275, dphi_a_sw: -0.15194674971928263, bias: 0.0730261666779723}
init:
  upper_body: {phi_b: -0.09234235749672685, dphi_b: -1.2285916741091052, bias: 0.1430700675667659}
  inter_leg: {phi_il: 0.17669227802315396, dphi_il: 0.057195557043505735, bias: 0.11701661813834037}
  stance_knee: {phi_k_st: 0.37332925682057266, dphi_k_st: 0.4049990023581335, bias: -0.13486235655548667}
  swing_knee: {phi_k_sw: 0.13060466968755946, dphi_k_sw: -0.33899469552749856, bias: 0.1365829326822437}
  stance_ankle: {phi_a_st: -0.18677511177090297, dphi_a_st: -0.6414409381029109, bias: 0.3275498311626696}
  swing_ankle: {phi_a_sw: -0.016403992713356165, dphi_a_sw: 0.03220196243093893, bias: 0.2703144997088719}
