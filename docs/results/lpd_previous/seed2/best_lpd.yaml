# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.42360350871912045
learning_rates: {upper_body: 0.05050928399276007, inter_leg: 0.18989065236660163, stance_knee: 0.10485936590068383, swing_knee: 0.13131524110714593, stance_ankle: 0.19134401529567455, swing_ankle: 0.1650745580239199}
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
  upper_body: {phi_b: 1.1291731480585139, dphi_b: 0.7583298189615083, bias: 0.4807133847801006}
  inter_leg: {phi_il: -1.4888952548210124, dphi_il: -0.5680262000986633, bias: 0.7050740876717975}
  stance_knee: {phi_k_st: -2.239619428775616, dphi_k_st: -2.271071757678927, bias: 2.278980392115063}
  swing_knee: {phi_k_sw: -0.00010621067320944026, dphi_k_sw: -0.2146562482502579, bias: 0.087772674977941}
  stance_ankle: {phi_a_st: -3.226782198749511, dphi_a_st: 0.011072159783390585, bias: -0.20149261985769465}
  swing_ankle: {phi_a_sw: -1.2304963887397289, dphi_a_sw: -0.6574940421421528, bias: 0.20431096908688717}
init:
  upper_body: {phi_b: 0.01587973411038883, dphi_b: -0.581767922213768, bias: 0.16418150584076485}
  inter_leg: {phi_il: 0.2851411831652006, dphi_il: -0.0446767880458986, bias: -0.06982648295563469}
  stance_knee: {phi_k_st: 0.6344425222298802, dphi_k_st: 1.5314462332316447, bias: -0.07658842180819747}
  swing_knee: {phi_k_sw: 0.12439462530004951, dphi_k_sw: 0.23205259202242096, bias: -0.17566208635535518}
  stance_ankle: {phi_a_st: -0.0662835581666066, dphi_a_st: 0.15495007039948083, bias: 0.13898205883581566}
  swing_ankle: {phi_a_sw: 0.13960795880591526, dphi_a_sw: -0.582909238382691, bias: 0.10907638934131492}
