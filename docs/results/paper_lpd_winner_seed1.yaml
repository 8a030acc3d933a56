# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.01976618587790943
learning_rates: {upper_body: 0.08897938808691468, inter_leg: 0.05424870402193446, stance_knee: 0.21406060982734534, swing_knee: 0.006427574249713548, stance_ankle: 0.1417895427082251, swing_ankle: 0.0018239913986393473}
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
  upper_body: {phi_b: 1.2938350328965238, dphi_b: 0.70360305136355, bias: 1.006303941272452}
  inter_leg: {phi_il: -1.6223431109288855, dphi_il: 0.025944094483619833, bias: 0.8959274454948617}
  stance_knee: {phi_k_st: -2.3153255195589524, dphi_k_st: -2.1931882929182316, bias: 3.156074135984494}
  swing_knee: {phi_k_sw: -0.020427599606432024, dphi_k_sw: 0.0016340144707073902, bias: 0.03406226597591381}
  stance_ankle: {phi_a_st: -2.748084323204382, dphi_a_st: -0.4122563672341359, bias: -0.7914779279036064}
  swing_ankle: {phi_a_sw: -0.30461677275024746, dphi_a_sw: -0.5424015783973077, bias: 0.14043297737174526}
init:
  upper_body: {phi_b: -0.4719468220950074, dphi_b: -0.12669419928191228, bias: 0.8497685459901377}
  inter_leg: {phi_il: 0.7818313674504056, dphi_il: 0.6780956827775264, bias: 0.9206156156810036}
  stance_knee: {phi_k_st: -0.7490835503741942, dphi_k_st: -1.5521200076912547, bias: -0.3333418137139148}
  swing_knee: {phi_k_sw: 0.40806148254654157, dphi_k_sw: -0.13969758395381798, bias: 0.5018538103911427}
  stance_ankle: {phi_a_st: 0.42177826760004733, dphi_a_st: 0.10446767315765443, bias: -0.5439525543777233}
  swing_ankle: {phi_a_sw: -0.07861287284388843, dphi_a_sw: -0.054192536906822644, bias: 0.08521474096207056}
