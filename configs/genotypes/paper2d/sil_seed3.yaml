# The post-pruning tournament winner of the paper's 2D pipeline, seed 3 (lrwalk evolve
# configs/paper2d/pipeline.yaml --set seed=3; docs/results/paper2d/seed3, docs/RESULTS.md): 500 LPD +
# 3000 FIL + 878 pruning (crossover_mask: first_parent) + 200 post-pruning generations; 27 of the 78
# non-local connections (an SIL controller). lrwalk eval configs/genotypes/paper2d/sil_seed3.yaml
# --terrains 1000 --seed S --set torque_budget=1000
# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: custom
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.09489829155537773
learning_rates: {upper_body: 1.0228048377555399, inter_leg: 0.535977656885466, stance_knee: 1.1563132057219494, swing_knee: 0.4795095364015459, stance_ankle: 0.9646449212772406, swing_ankle: 1.279810576992084}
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
  upper_body: {phi_b: 1.4564404650727543, phi_t_st: 0.43952424766169595, phi_il: -0.3900847662739284, phi_k_st: -0.21624655865280762, phi_k_sw: -0.4267211315695126, phi_a_st: 0.1451639615985192, phi_a_sw: 0.6679195280161763, dphi_b: 2.2487086274521886, bias: 0.3426049023599738}
  inter_leg: {phi_t_st: -0.749443847556051, phi_il: -1.6874058059598709, phi_k_st: -0.4123948285787357, phi_a_st: 0.5947528965262061, phi_a_sw: 0.2634153396944943, dphi_b: 0.4765121755224256, dphi_il: -0.9933312063980353, bias: 0.9527194879329922}
  stance_knee: {phi_k_st: -3.0800554581990394, dphi_k_st: -2.310912856744998, bias: 3.103532274006185}
  swing_knee: {phi_b: -0.26915539021141077, phi_il: 0.19905741293922485, phi_k_st: 0.16592238007907548, phi_k_sw: -0.2365571069131569, phi_a_st: -0.28749373956312757, dphi_t_st: -0.2466031719667428, dphi_il: -0.326605724075811, dphi_k_sw: -0.5465318374508824, bias: -0.09760317733608373}
  stance_ankle: {phi_il: 0.3828762716722426, phi_k_st: 0.459840574200434, phi_k_sw: -1.0413092125226808, phi_a_st: -2.6712049572301626, phi_a_sw: 0.6042640344467387, dphi_t_st: 0.6918917005529838, dphi_a_st: -0.7895643239197728, dphi_a_sw: 1.5867650471310129, DS: -0.5276256205364689, bias: 0.21173372892556616}
  swing_ankle: {phi_k_sw: -0.21192048382744588, phi_a_sw: -0.23142641134198788, dphi_t_st: 0.2747864153849662, dphi_a_sw: -0.48427573257448686, DS: -0.26418432034051975, bias: 0.07835663766109341}
init:
  upper_body: {phi_b: -0.3691751515594878, phi_t_st: 0.19147966778331513, phi_il: -0.22346423992875958, phi_k_st: 0.027414254471696313, phi_k_sw: -0.04048616733831742, phi_a_st: -0.12640538652987846, phi_a_sw: -0.21311096933772017, dphi_b: -0.9215409928378756, bias: 0.16857366395380344}
  inter_leg: {phi_t_st: 0.13030453860314356, phi_il: 0.4626056405426466, phi_k_st: 0.097127945277483, phi_a_st: -0.017307215868523664, phi_a_sw: 0.23046302490605766, dphi_b: 0.07545078015204798, dphi_il: -0.026654029465755655, bias: -0.17105164239329057}
  stance_knee: {phi_k_st: 0.44671076688200817, dphi_k_st: 0.3073604254555327, bias: -0.08207041701686699}
  swing_knee: {phi_b: 0.23441235217810621, phi_il: 0.028623145404315875, phi_k_st: -0.12792718825258975, phi_k_sw: 0.27394251633129707, phi_a_st: 0.15268924987322424, dphi_t_st: 0.07326280840450804, dphi_il: -0.009647250896789066, dphi_k_sw: -0.2228435370268735, bias: 0.2157006187816203}
  stance_ankle: {phi_il: 0.06133279633293122, phi_k_st: 0.039225950074087204, phi_k_sw: 0.04074776066829843, phi_a_st: -0.6444877755515815, phi_a_sw: 0.40312296431204686, dphi_t_st: 0.09456862785347762, dphi_a_st: -0.616313225308109, dphi_a_sw: -0.3067210362436373, DS: 0.013712157846922835, bias: 0.6966247533762883}
  swing_ankle: {phi_k_sw: 0.032392539097629056, phi_a_sw: -0.4785287386360877, dphi_t_st: -0.05787314448108161, dphi_a_sw: -0.5025864370074469, DS: 0.3370920186919683, bias: 0.6396207241704233}
