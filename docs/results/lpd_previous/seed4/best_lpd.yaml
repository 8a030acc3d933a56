# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.27680174973917954
learning_rates: {upper_body: 0.05503655763825288, inter_leg: 0.2570260453125073, stance_knee: 0.1487106252257298, swing_knee: 0.08414720250205801, stance_ankle: 0.008977322639443112, swing_ankle: 0.24864272340541263}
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
  upper_body: {phi_b: 1.1610435782068265, dphi_b: 0.8947135976462638, bias: 0.5863163906878156}
  inter_leg: {phi_il: -1.9309196102551287, dphi_il: -1.0811716253104369, bias: 1.0688947174817796}
  stance_knee: {phi_k_st: -2.7078193322734845, dphi_k_st: -2.2668715610770396, bias: 2.7395245923566014}
  swing_knee: {phi_k_sw: -0.14231624816981478, dphi_k_sw: -0.20962195379219586, bias: 0.16479358307210845}
  stance_ankle: {phi_a_st: -2.500577042180073, dphi_a_st: -0.001510859322187008, bias: -0.3887547360492889}
  swing_ankle: {phi_a_sw: -0.12877870851414636, dphi_a_sw: -0.07256053426501011, bias: 0.06124513618036148}
init:
  upper_body: {phi_b: -0.20908988769298198, dphi_b: 0.14902639041011387, bias: -0.33365790534447365}
  inter_leg: {phi_il: 0.3264028382139665, dphi_il: 0.30854984721649414, bias: 0.7017317628052223}
  stance_knee: {phi_k_st: 0.21832751553890933, dphi_k_st: -0.1842344303390197, bias: -0.23824782353541185}
  swing_knee: {phi_k_sw: -0.2165332126462937, dphi_k_sw: 0.3608722275186384, bias: -0.5731233288850938}
  stance_ankle: {phi_a_st: 0.4317210665099023, dphi_a_st: 0.40288259794059, bias: -0.16618330002943324}
  swing_ankle: {phi_a_sw: -0.46527414783551396, dphi_a_sw: 0.012272262359649322, bias: -0.05904690780691414}
