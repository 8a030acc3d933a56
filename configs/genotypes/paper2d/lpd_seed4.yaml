# The LPD tournament winner of the 2D pipeline with both budgets, seed 4 (lrwalk evolve
# configs/paper2d/pipeline_both.yaml --set seed=4; docs/results/paper2d_both/seed4, docs/RESULTS.md): its
# LPD stage is the paper's (torque budget only). lrwalk eval configs/genotypes/paper2d/lpd_seed4.yaml --terrains 1000 --seed S
# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 2d
mask: lpd
output: torque
output_scale: 100   # N m per unit of network output
gait_initiation: true
t_init: 0.5813851266463316
learning_rates: {upper_body: 0.30423485523771354, inter_leg: 0.23224589309603205, stance_knee: 0.07598315874434913, swing_knee: 0.17493169884448384, stance_ankle: 0.13972808001872974, swing_ankle: 0.1094492112957038}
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
  upper_body: {phi_b: 1.3534505844749987, dphi_b: 1.9223347978395733, bias: 0.8582648099483062}
  inter_leg: {phi_il: -2.108766607113229, dphi_il: -0.9681796019097284, bias: 1.1220308591709982}
  stance_knee: {phi_k_st: -2.106352569651664, dphi_k_st: -2.5656209821666467, bias: 2.1347643662572837}
  swing_knee: {phi_k_sw: -0.10162170458203115, dphi_k_sw: -0.21754230961121054, bias: 0.11361893134062633}
  stance_ankle: {phi_a_st: -3.10449023367527, dphi_a_st: -0.10684377241257724, bias: -0.4753294385006047}
  swing_ankle: {phi_a_sw: -0.13936254618208643, dphi_a_sw: -0.05900627521060863, bias: 0.05845861564539214}
init:
  upper_body: {phi_b: -0.0705669241935093, dphi_b: -0.5718936809546167, bias: 0.08020737506636437}
  inter_leg: {phi_il: 0.28191199862704536, dphi_il: 0.0011822505868190857, bias: 0.2421367913522236}
  stance_knee: {phi_k_st: -0.024427947423640173, dphi_k_st: 0.49125834768340465, bias: 0.19085640323097344}
  swing_knee: {phi_k_sw: 0.3489198288303092, dphi_k_sw: -0.12862000184943548, bias: -0.21038345143025486}
  stance_ankle: {phi_a_st: 0.8048425396545048, dphi_a_st: -0.33317260481618244, bias: 0.08569926692766441}
  swing_ankle: {phi_a_sw: 0.10381704395587216, dphi_a_sw: -0.12282315115052173, bias: 0.1237038940506244}
