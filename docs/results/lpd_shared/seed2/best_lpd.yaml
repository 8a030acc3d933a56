# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.5047489551204246
learning_rates: {upper_body: 0.13674409952310007, inter_leg: 0.3449094462219937, stance_knee: 0.16417841263041727, swing_knee: 0.06623680674762958, stance_ankle: 0.2826209035569427, swing_ankle: 0.07051931107648722}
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
  upper_body: {phi_b: 1.4896131657225238, dphi_b: 2.4534953494138385, bias: 0.9852419169844033}
  inter_leg: {phi_il: -1.6201591435688942, dphi_il: -1.028801567106569, bias: 1.1027923186124842}
  stance_knee: {phi_k_st: -2.154201718126967, dphi_k_st: -4.497806646504371, bias: 2.2300085819868634}
  swing_knee: {phi_k_sw: 0.00306338600870571, dphi_k_sw: -0.22069375419286377, bias: 0.05611738833744845}
  stance_ankle: {phi_a_st: -2.973919793578843, dphi_a_st: -0.06300387717133851, bias: -0.48871994010309733}
  swing_ankle: {phi_a_sw: -0.251671812826359, dphi_a_sw: -0.24308926188622604, bias: 0.03615630945311474}
init:
  upper_body: {phi_b: -0.4323915329944987, dphi_b: 0.033037539091112185, bias: 1.3067870145177864}
  inter_leg: {phi_il: 0.5329388960026551, dphi_il: 0.12133014409115317, bias: 0.3804147237249846}
  stance_knee: {phi_k_st: -0.7995618531741073, dphi_k_st: -0.868020841229643, bias: 0.6479522213138795}
  swing_knee: {phi_k_sw: 0.379721334650323, dphi_k_sw: -0.3458754021416378, bias: 0.23868192624289006}
  stance_ankle: {phi_a_st: -0.4310926881306947, dphi_a_st: -0.3596288774621766, bias: 0.4553279273207987}
  swing_ankle: {phi_a_sw: -0.31589593770277374, dphi_a_sw: -0.3765314252185427, bias: 0.08608592973850263}
