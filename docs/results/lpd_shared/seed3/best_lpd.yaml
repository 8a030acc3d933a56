# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.599312382500461
learning_rates: {upper_body: 0.11595221544761301, inter_leg: 0.14641693775660067, stance_knee: 1.0132542364173263, swing_knee: 0.06510795520719559, stance_ankle: 0.31674475148201914, swing_ankle: 0.12437976511521288}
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
  upper_body: {phi_b: 1.3031671743712694, dphi_b: 1.6413937962639082, bias: 0.539376718801066}
  inter_leg: {phi_il: -1.7202330794250822, dphi_il: -0.3861115169945531, bias: 0.7961312621074758}
  stance_knee: {phi_k_st: -2.0135236202876916, dphi_k_st: -2.772458322098981, bias: 1.995822821814702}
  swing_knee: {phi_k_sw: 0.048636085222225345, dphi_k_sw: -0.016358690704208347, bias: 0.03591127097748795}
  stance_ankle: {phi_a_st: -2.9064064499028217, dphi_a_st: 0.03464807734836943, bias: -0.48522297626647676}
  swing_ankle: {phi_a_sw: -0.5999739088660889, dphi_a_sw: -0.2365782565578185, bias: -0.00102033373078614}
init:
  upper_body: {phi_b: -0.9126842138857879, dphi_b: -0.3421188342366172, bias: 0.019035142370206024}
  inter_leg: {phi_il: -0.32893170111906966, dphi_il: 0.026356643191760912, bias: 0.023830407427985274}
  stance_knee: {phi_k_st: 0.7326959441057901, dphi_k_st: 0.623823527762259, bias: -0.07124011520776036}
  swing_knee: {phi_k_sw: 0.37727178685313023, dphi_k_sw: 0.15447379335075842, bias: 0.1188298528716052}
  stance_ankle: {phi_a_st: -0.30341325962083204, dphi_a_st: -0.5163547411649139, bias: 0.308987714529961}
  swing_ankle: {phi_a_sw: -0.05389245670225799, dphi_a_sw: -0.7101397788570473, bias: 0.47040603142941706}
