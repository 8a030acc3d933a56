# lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
# Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
lrwalk_genotype: 1
model: 3d
mask: paper_sil3d
output: angle
output_scale: 1   # rad per unit of network output
gait_initiation: false
learning_rates: {upper_body: 0.9718339424141021, inter_leg: 1.0238430533486211, stance_knee: 1.0181283629839266, swing_knee: 1.0696953703782777, stance_ankle: 1.019827283746351, swing_ankle: 0.8599447763170502, hip_adduction: 1.0276475540511367}
pd_gains:
  upper_body: {kp: 36.75908694919518, kd: 1.0800748800237079}
  inter_leg: {kp: 28.127860169094156, kd: 0.29603880102820274}
  stance_knee: {kp: 39.56415696416146, kd: 1.112198302611212}
  swing_knee: {kp: 2.555459188325417, kd: 0.051010945122014276}
  stance_ankle: {kp: 34.32168042067415, kd: 0.4412183213782326}
  swing_ankle: {kp: 6.71052245640515, kd: 0.3613796952259465}
  hip_adduction: {kp: 15.625668522326395, kd: 1.130588370371788}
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
  upper_body: {phi_b: 0.1344262653713868, phi_a_st: 0.0962801948447569, dphi_b: -0.21668563225538556, dphi_k_st: 0.12444112017377061, dphi_k_sw: 0.07872614028177541, dphi_a_st: 0.013080422521556927, bias: -0.26338467465159543}
  inter_leg: {phi_t_st: 0.24827460829669507, phi_il: -0.06835774242886654, phi_k_st: 0.0768289543292995, phi_k_sw: -0.0832798014414535, phi_a_st: 0.1583201554265711, dphi_il: -0.38741795065616713, bias: 0.7871308864034275}
  stance_knee: {phi_k_st: -0.07625799426099515, dphi_k_st: 0.003934773250825194, bias: 0.08213066405387973}
  swing_knee: {phi_k_sw: 0.10545300868168854, dphi_k_sw: 0.0046176930210527515, bias: -0.18955378004701776}
  stance_ankle: {phi_b: 0.09052558782351577, phi_k_st: -0.03418142505318712, phi_a_st: 0.14083743679724697, phi_a_sw: 0.13643930959089443, dphi_t_st: 0.04180087008831906, dphi_il: 0.0928691178927487, dphi_k_st: -0.11636500207040813, dphi_a_st: 0.03626955500331698, dphi_a_sw: 0.03172892741165084, bias: -0.3700875992357809}
  swing_ankle: {phi_a_sw: -0.02263282944068987, dphi_a_sw: 0.14156279221158058, bias: 0.07262146014906455}
  hip_adduction: {phi_a_st: 0.06451401448091383, dphi_a_st: 0.024464393378670925, phi_roll: 0.0037230005993443213, phi_yaw: -0.08017984148229353, phi_add: 0.1383442629778761, dphi_roll: 0.3629419266559828, dphi_yaw: 0.11129005438960776, dphi_add: 0.027875411193374763, bias: 0.16487946471407683}
