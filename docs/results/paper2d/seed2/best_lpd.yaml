# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.7605599328389164
learning_rates: {upper_body: 0.19433901050872307, inter_leg: 0.23146215701930847, stance_knee: 0.40409340952640294, swing_knee: 0.01831131156142003, stance_ankle: 0.021180777324058778, swing_ankle: 0.12090704337797008}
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
  upper_body: {phi_b: 1.3135734300024176, dphi_b: 2.2743655258954716, bias: 0.7936207521253578}
  inter_leg: {phi_il: -1.7785023503635415, dphi_il: -0.7596677256856853, bias: 0.966308097413611}
  stance_knee: {phi_k_st: -2.2883228514601575, dphi_k_st: -2.388042606331809, bias: 2.289553830257512}
  swing_knee: {phi_k_sw: -0.004179987573739781, dphi_k_sw: -0.2525293443836642, bias: 0.07937590567698395}
  stance_ankle: {phi_a_st: -3.1668585208900173, dphi_a_st: -0.005051617359711974, bias: -0.46417845675997477}
  swing_ankle: {phi_a_sw: -0.2703797018439445, dphi_a_sw: -0.14847572725013478, bias: 0.09161725300964851}
init:
  upper_body: {phi_b: -1.1286404237388725, dphi_b: 0.7584292593320137, bias: -0.0319194799975303}
  inter_leg: {phi_il: -0.0976322836951535, dphi_il: 0.23177287485465936, bias: 0.07124889858479344}
  stance_knee: {phi_k_st: 0.6872391921879468, dphi_k_st: 0.37040290086631905, bias: -0.16101305064907281}
  swing_knee: {phi_k_sw: -0.06385540924561736, dphi_k_sw: -0.38437824977829094, bias: 0.17554177453114933}
  stance_ankle: {phi_a_st: -0.03011561533487635, dphi_a_st: -0.4090139374975577, bias: 0.7496325216742601}
  swing_ankle: {phi_a_sw: 0.024880464484899743, dphi_a_sw: 0.31108302204715593, bias: -0.02833294509458699}
