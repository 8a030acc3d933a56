# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lrwalk_rsil
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.29629835804008847
learning_rates: {upper_body: 1.0667723317428888, inter_leg: 1.1706815485197546, stance_knee: 1.156876687635066, swing_knee: 0.722012295498907, stance_ankle: 0.9811786703833411, swing_ankle: 1.1631155192877656}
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
  upper_body: {phi_b: 1.0118662340207951, phi_k_st: -0.11053126836715312, phi_k_sw: -0.29791282125666074, dphi_b: 1.6517018528720357, bias: 0.30913280362886597}
  inter_leg: {phi_t_st: -0.6461863695636508, phi_il: -1.66732610880661, phi_k_st: -0.5267789377211834, phi_a_sw: 0.7679274809477393, dphi_b: 0.25583869694660255, dphi_il: -1.572881363594459, bias: 0.996461063179321}
  stance_knee: {phi_k_st: -2.1322009095786445, dphi_k_st: -2.4433816546966214, bias: 2.131360215625268}
  swing_knee: {phi_k_st: 0.05337297423543304, phi_k_sw: -0.16859706542213188, dphi_t_st: -0.35911998384175864, dphi_il: -0.5183881548995755, dphi_k_sw: -0.4701243273177276, bias: 0.006158061933519713}
  stance_ankle: {phi_k_sw: -0.6552558723064428, phi_a_st: -2.938674801170294, phi_a_sw: 0.3851271182595867, dphi_a_st: 0.11555388180148776, DS: -0.670573197294151, bias: -0.07893444897491232}
  swing_ankle: {phi_a_sw: -0.7381799288060391, dphi_t_st: 0.18048915731815776, dphi_a_sw: -0.7310889395256436, DS: -0.5050219086778699, bias: 0.2416377828088472}
init:
  upper_body: {phi_b: 0.015224414674628896, phi_k_st: 0.19694380580222898, phi_k_sw: -0.09777334989533323, dphi_b: -0.4240929839767752, bias: -0.19168290980128222}
  inter_leg: {phi_t_st: -0.08067290515658428, phi_il: -0.023356640285318347, phi_k_st: -0.0346349848604402, phi_a_sw: -0.24553637931797373, dphi_b: 0.056208364611666894, dphi_il: 0.0797435999711674, bias: 0.15940610372885453}
  stance_knee: {phi_k_st: -0.06284325062484178, dphi_k_st: 0.6570443279985849, bias: 0.18473472493663967}
  swing_knee: {phi_k_st: 0.05086618837304356, phi_k_sw: 0.008698295820491656, dphi_t_st: -0.03687763206427503, dphi_il: 0.28000000963058186, dphi_k_sw: -0.2746270033402766, bias: -0.3828631917488168}
  stance_ankle: {phi_k_sw: 0.22272665920656068, phi_a_st: 0.7552161749690722, phi_a_sw: -0.12489790267863606, dphi_a_st: -0.7754575165437005, DS: 0.07180370772503479, bias: -0.22094332759004734}
  swing_ankle: {phi_a_sw: -0.2111603992836006, dphi_t_st: -0.6068066299239782, dphi_a_sw: -0.09984351336022977, DS: 0.07358527536703321, bias: 0.14997251360832212}
