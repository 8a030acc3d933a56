# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 3d
mask: paper_sil3d
output: angle
output_scale: 1   # rad per unit of network output
gait_initiation: false
learning_rates: {upper_body: 0.7439923914362494, inter_leg: 0.9043796779718706, stance_knee: 1.0246902874331858, swing_knee: 1.0402046560704656, stance_ankle: 1.1008030543167096, swing_ankle: 1.0504947243550085, hip_adduction: 1.0049731947265308}
pd_gains:
  upper_body: {kp: 37.055551090911585, kd: 1.2184082067766986}
  inter_leg: {kp: 28.08462290458188, kd: 0.28942271980405393}
  stance_knee: {kp: 39.68597889288214, kd: 1.1921605688980286}
  swing_knee: {kp: 2.923631246765208, kd: 0.1444541876744245}
  stance_ankle: {kp: 34.490194183190226, kd: 0.45825750215327304}
  swing_ankle: {kp: 7.013338966920239, kd: 0.25786976225127206}
  hip_adduction: {kp: 15.37956229361694, kd: 1.0718322479239841}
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
  phi_roll: {scale: 3.3333333333333335, shift: -0}
  phi_yaw: {scale: 3.3333333333333335, shift: -0}
  phi_add: {scale: 3.3333333333333335, shift: -0}
  phi_ar_st: {scale: 3.3333333333333335, shift: -0}
  phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
  dphi_roll: {scale: 0.3333333333333333, shift: -0}
  dphi_yaw: {scale: 0.3333333333333333, shift: -0}
  dphi_add: {scale: 0.3333333333333333, shift: -0}
  dphi_ar_st: {scale: 0.2, shift: -0}
  dphi_ar_sw: {scale: 0.2, shift: -0}
  DS: {scale: 2, shift: -1}
walk:
  upper_body: {phi_b: 0.18744989819116772, phi_a_st: -0.48438238488128793, dphi_b: -0.015619791605626638, dphi_k_st: 0.20889156682601454, dphi_k_sw: 0.009967252469170058, dphi_a_st: 0.13412627470117455, bias: -0.3742161036207908}
  inter_leg: {phi_t_st: 0.05484953864296218, phi_il: 0.16572908041431486, phi_k_st: 0.025131247922383804, phi_k_sw: 0.019546707174296244, phi_a_st: 0.23972239558712222, dphi_il: -0.41788312738428685, bias: 0.4841225869064592}
  stance_knee: {phi_k_st: -0.08444249587827726, dphi_k_st: 0.208709613450457, bias: 0.07571977470592364}
  swing_knee: {phi_k_sw: 0.1532363623184405, dphi_k_sw: 0.03590595994319078, bias: -0.3082190232101932}
  stance_ankle: {phi_b: -0.16797139302743125, phi_k_st: -0.06814000337279634, phi_a_st: -0.011181756433769398, phi_a_sw: 0.06360513743792301, dphi_t_st: 0.2894327511230201, dphi_il: -0.15175981781608677, dphi_k_st: -0.2035286114667329, dphi_a_st: -0.0748203464190782, dphi_a_sw: 0.0642903736913396, bias: -0.56808510904876}
  swing_ankle: {phi_a_sw: -0.1000371797579049, dphi_a_sw: -0.006933605822747898, bias: 0.05501905745733705}
  hip_adduction: {phi_a_st: 0.15000074547647863, dphi_a_st: -0.14147331573474084, phi_roll: 0.15519020863657154, phi_yaw: -0.04332801628059111, phi_add: 0.29060759237224165, dphi_roll: 0.24526922782738192, dphi_yaw: 0.06954915077538447, dphi_add: 0.10879442366279081, bias: 0.11203490616945565}
