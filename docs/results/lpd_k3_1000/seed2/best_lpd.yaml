# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.9315364913576016
learning_rates: {upper_body: 0.48870928770792665, inter_leg: 0.13229318518884112, stance_knee: 0.039533943364356144, swing_knee: 0.06960002474298589, stance_ankle: 0.14650908933646706, swing_ankle: 0.15812884619585596}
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
  upper_body: {phi_b: 1.293535825907888, dphi_b: 2.240887554204416, bias: 0.8638865887661951}
  inter_leg: {phi_il: -2.0050901382750124, dphi_il: -0.6825031259954005, bias: 1.080489333785149}
  stance_knee: {phi_k_st: -2.4825983638685223, dphi_k_st: -2.4665857799728483, bias: 2.5268174781716333}
  swing_knee: {phi_k_sw: -0.055665250448632346, dphi_k_sw: -0.27503599052667016, bias: 0.09596349818715064}
  stance_ankle: {phi_a_st: -2.9505431541047704, dphi_a_st: -0.07574380177225509, bias: -0.49926582663027297}
  swing_ankle: {phi_a_sw: -0.16727956194092394, dphi_a_sw: -0.06085460618213029, bias: 0.04178375739199456}
init:
  upper_body: {phi_b: -0.13596432222513324, dphi_b: 0.1685428112994768, bias: 0.05185264947700581}
  inter_leg: {phi_il: 0.1375583057298164, dphi_il: -0.4196337148390887, bias: 0.21661656945509433}
  stance_knee: {phi_k_st: -0.1583115726333103, dphi_k_st: 0.6144630240322962, bias: 0.5302250102443694}
  swing_knee: {phi_k_sw: -0.06848146142053603, dphi_k_sw: 0.5071429039194231, bias: 0.14370011699791577}
  stance_ankle: {phi_a_st: -0.09023550969718255, dphi_a_st: -0.30425471451395475, bias: 0.5982088208780217}
  swing_ankle: {phi_a_sw: -0.5489071471239164, dphi_a_sw: -0.2759716918950495, bias: 0.02337209668460371}
