# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.886855390273756
learning_rates: {upper_body: 0.0399576332021676, inter_leg: 0.3638752402425644, stance_knee: 0.14373480462153848, swing_knee: 0.07417055737532166, stance_ankle: 0.021407150234120882, swing_ankle: 0.3118645020464865}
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
  upper_body: {phi_b: 1.2643246892875448, dphi_b: 2.3124225622056165, bias: 0.8299208449124063}
  inter_leg: {phi_il: -1.9988420473028201, dphi_il: -0.6816586081040529, bias: 1.1091818762589483}
  stance_knee: {phi_k_st: -2.387948194105627, dphi_k_st: -2.363776787824721, bias: 2.48093823921413}
  swing_knee: {phi_k_sw: -0.00701812929390633, dphi_k_sw: -0.27549452380339956, bias: 0.09641688376057514}
  stance_ankle: {phi_a_st: -2.897073372554761, dphi_a_st: -0.048414743665631796, bias: -0.4646415567142639}
  swing_ankle: {phi_a_sw: -0.3237424341140782, dphi_a_sw: -0.13765325345047105, bias: 0.04981036417412414}
init:
  upper_body: {phi_b: 0.025415074951752745, dphi_b: 0.440493004080481, bias: 0.015403439963939952}
  inter_leg: {phi_il: 0.07859721535845116, dphi_il: -0.5519523528944114, bias: -0.042959115139950585}
  stance_knee: {phi_k_st: -0.28311788028836454, dphi_k_st: 0.7210500120817117, bias: 0.4681051633529871}
  swing_knee: {phi_k_sw: 0.2553921821995037, dphi_k_sw: 0.44432080762469733, bias: -0.07028724094834503}
  stance_ankle: {phi_a_st: -0.3381284735647871, dphi_a_st: -0.040217603761892366, bias: 0.21965975416460723}
  swing_ankle: {phi_a_sw: -0.28703055264864635, dphi_a_sw: -0.21118432289712322, bias: 0.015804428295196966}
