# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.7459958864889106
learning_rates: {upper_body: 0.05435360385713142, inter_leg: 0.036340509777135266, stance_knee: 0.05817476905272548, swing_knee: 0.19639788144988277, stance_ankle: 0.33365277342078575, swing_ankle: 0.08544705242092279}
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
  upper_body: {phi_b: 1.2569626172252149, dphi_b: 1.4113320967386118, bias: 0.705306782363544}
  inter_leg: {phi_il: -1.701010136731545, dphi_il: -0.8061661993331084, bias: 0.9178187197963473}
  stance_knee: {phi_k_st: -2.828062916982631, dphi_k_st: -2.1336604333513005, bias: 2.8991820478598265}
  swing_knee: {phi_k_sw: -0.020302835578606876, dphi_k_sw: -0.2555761490606545, bias: 0.08838053362343487}
  stance_ankle: {phi_a_st: -2.9321408021718063, dphi_a_st: -0.042983623145592675, bias: -0.420361484057065}
  swing_ankle: {phi_a_sw: -0.21395429659078838, dphi_a_sw: -0.08169007617568963, bias: 0.03506327696457543}
init:
  upper_body: {phi_b: 0.08981556556946577, dphi_b: 0.07865494810409793, bias: 0.15671748503240163}
  inter_leg: {phi_il: -0.01775475966255491, dphi_il: -0.5297155582466485, bias: -0.26629729274443686}
  stance_knee: {phi_k_st: 0.2228998628657311, dphi_k_st: 0.2212576935417908, bias: 0.19225786414714852}
  swing_knee: {phi_k_sw: -0.0980529993236465, dphi_k_sw: -0.09517404031322611, bias: -0.20528448846185046}
  stance_ankle: {phi_a_st: -0.20273463350537876, dphi_a_st: -0.4922791915366751, bias: 0.732165275673473}
  swing_ankle: {phi_a_sw: 0.10783553580732734, dphi_a_sw: 0.09131510268742245, bias: 0.2778018676461754}
