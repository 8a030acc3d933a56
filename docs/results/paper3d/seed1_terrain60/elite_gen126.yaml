# The last elite of the checkpoint at SIL generation 127 of docs/results/paper3d/seed1_terrain60 (the
# elite of generation 126), kept to reproduce docs/MODEL3D.md "terrain_end": 27 of 40 trials reach the
# end of the 60 m terrain.
# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 3d
mask: paper_sil3d
output: angle
output_scale: 1   # rad per unit of network output
gait_initiation: false
learning_rates: {upper_body: 1.0161674384272241, inter_leg: 0.9646879392564922, stance_knee: 0.9574919667737352, swing_knee: 0.990481971018203, stance_ankle: 0.9506900368924471, swing_ankle: 0.9300765148003516, hip_adduction: 1.0279381601941344}
pd_gains:
  upper_body: {kp: 36.76323250249537, kd: 1.089356422512763}
  inter_leg: {kp: 28.001340663686406, kd: 0.1322017121500255}
  stance_knee: {kp: 39.673003006576714, kd: 1.3818422626712537}
  swing_knee: {kp: 2.691558281943137, kd: 0.07760040712363406}
  stance_ankle: {kp: 34.3021643953209, kd: 0.4877233544975005}
  swing_ankle: {kp: 6.859472085692918, kd: 0.46669400934610344}
  hip_adduction: {kp: 15.595014854070333, kd: 1.1602962764974925}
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
  upper_body: {phi_b: 0.08640532852214965, phi_a_st: -0.1166572164729219, dphi_b: -0.07313680248545718, dphi_k_st: 0.030305606975411552, dphi_k_sw: -0.01100733889270102, dphi_a_st: 0.01938131250384545, bias: -0.39545629760955503}
  inter_leg: {phi_t_st: -0.04892929443802425, phi_il: 0.0920622802492909, phi_k_st: -0.1318972522615091, phi_k_sw: -0.10260889801179526, phi_a_st: -0.003282643259706188, dphi_il: -0.10618764242356694, bias: 0.5840256556297857}
  stance_knee: {phi_k_st: 0.011812751929578768, dphi_k_st: -0.018350841524517856, bias: 0.08165775354189231}
  swing_knee: {phi_k_sw: 0.015431625068885048, dphi_k_sw: -0.04415218478359725, bias: -0.16343194988713391}
  stance_ankle: {phi_b: -0.024914729653198086, phi_k_st: 0.06140128985776863, phi_a_st: 0.13275621278156222, phi_a_sw: 0.11696120684616207, dphi_t_st: -0.015661400152660414, dphi_il: -0.0057900791836663235, dphi_k_st: 0.029662331548099177, dphi_a_st: 0.0029949734528096988, dphi_a_sw: -0.012116279474719768, bias: -0.5508372292404725}
  swing_ankle: {phi_a_sw: 0.0023233807997333805, dphi_a_sw: 0.005701657937614631, bias: 0.04821612334604571}
  hip_adduction: {phi_a_st: 0.053447108231139184, dphi_a_st: -0.03139362785200116, phi_roll: -0.004978501627170584, phi_yaw: -0.13261920581418898, phi_add: -0.010528616450991662, dphi_roll: 0.07946250407661179, dphi_yaw: 0.0681659279890626, dphi_add: -0.034157077410815626, bias: 0.1783030001159665}
