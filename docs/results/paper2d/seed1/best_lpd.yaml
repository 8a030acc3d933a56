# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 1.4368156458946997
learning_rates: {upper_body: 0.18739183911632956, inter_leg: 0.056865595026625415, stance_knee: 0.5694695967084878, swing_knee: 0.09305120151289409, stance_ankle: 0.2995598511909731, swing_ankle: 0.11479956309603825}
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
  upper_body: {phi_b: 1.599078886621907, dphi_b: 0.5779987538560202, bias: -0.36064360319052163}
  inter_leg: {phi_il: -2.003110995070091, dphi_il: 0.3424241904434363, bias: 0.6508161654605675}
  stance_knee: {phi_k_st: -3.5211477501309303, dphi_k_st: -2.6504294400589097, bias: 2.611673970431834}
  swing_knee: {phi_k_sw: -1.2606888219005368, dphi_k_sw: -0.3690871526455955, bias: 0.23471980255549754}
  stance_ankle: {phi_a_st: -1.9881035581812687, dphi_a_st: -0.15460458572621655, bias: -1.7396549484066621}
  swing_ankle: {phi_a_sw: -0.8316332712656115, dphi_a_sw: 0.09947286560925056, bias: -0.418255939686036}
init:
  upper_body: {phi_b: 0.363546711912564, dphi_b: 0.831105385749315, bias: 0.273549039540196}
  inter_leg: {phi_il: 1.5256428077270658, dphi_il: -1.6136585458718136, bias: 1.3210734022514121}
  stance_knee: {phi_k_st: -0.936720455674713, dphi_k_st: -0.5205424147823449, bias: 1.1586312412836066}
  swing_knee: {phi_k_sw: 0.4503048834119671, dphi_k_sw: -0.6681866966271828, bias: -0.5716039206665894}
  stance_ankle: {phi_a_st: 0.11829348113310749, dphi_a_st: -0.5179025227807271, bias: 0.640545881262488}
  swing_ankle: {phi_a_sw: 0.4272716677493426, dphi_a_sw: -1.00779967854225, bias: 0.9087622482437137}
