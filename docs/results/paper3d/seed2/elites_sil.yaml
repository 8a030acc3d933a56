# tournament candidates: the best of each of the stage's last generations
- generation: 450
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9525227763918784, inter_leg: 1.0405926224170878, stance_knee: 1.0247327854829935, swing_knee: 1.0845441430884146, stance_ankle: 0.9992708698065287, swing_ankle: 0.8702412881963505, hip_adduction: 1.0394395799314409}
    pd_gains:
      upper_body: {kp: 36.751000901387826, kd: 1.0814152674542845}
      inter_leg: {kp: 28.133131366520054, kd: 0.334361616151923}
      stance_knee: {kp: 39.576624249116115, kd: 1.1374182962063037}
      swing_knee: {kp: 2.512438010116721, kd: 0.04178248924679316}
      stance_ankle: {kp: 34.33458458231654, kd: 0.45311547373949523}
      swing_ankle: {kp: 6.707498486492366, kd: 0.368709881486966}
      hip_adduction: {kp: 15.589824942956236, kd: 1.12123921607386}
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
      upper_body: {phi_b: 0.13515065150006828, phi_a_st: 0.085289961073203, dphi_b: -0.21470684345922136, dphi_k_st: 0.1204112746595828, dphi_k_sw: 0.06203418799850078, dphi_a_st: 0.014100933905345937, bias: -0.25688316221485197}
      inter_leg: {phi_t_st: 0.22129828069952737, phi_il: -0.04937995234118115, phi_k_st: 0.08405003253298371, phi_k_sw: -0.09132847033002903, phi_a_st: 0.17489918553193035, dphi_il: -0.3820047090098174, bias: 0.7603217616308807}
      stance_knee: {phi_k_st: -0.06545615613437555, dphi_k_st: -0.009401625784572662, bias: 0.05903277400081734}
      swing_knee: {phi_k_sw: 0.12434366625190804, dphi_k_sw: 0.00034160158346980673, bias: -0.1595126762778413}
      stance_ankle: {phi_b: 0.0850726108590201, phi_k_st: -0.00894156910024746, phi_a_st: 0.162350965587278, phi_a_sw: 0.12324744646654293, dphi_t_st: 0.08356930549202649, dphi_il: 0.09864264924539175, dphi_k_st: -0.08121042159662775, dphi_a_st: 0.0462459614069484, dphi_a_sw: 0.034490753483796766, bias: -0.37827618147177683}
      swing_ankle: {phi_a_sw: 0.009951649252237713, dphi_a_sw: 0.14531615623134495, bias: 0.04255147522761341}
      hip_adduction: {phi_a_st: 0.06931467293879365, dphi_a_st: 0.0061851682870148385, phi_roll: 0.01185899096305726, phi_yaw: -0.0695658468317297, phi_add: 0.09964376759344815, dphi_roll: 0.3795684505951746, dphi_yaw: 0.12220057159061233, dphi_add: 0.02095961186886634, bias: 0.17055572360624735}

- generation: 451
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9602500039509907, inter_leg: 1.0241194017498685, stance_knee: 1.01917828448404, swing_knee: 1.0775893191161923, stance_ankle: 0.9637240278557042, swing_ankle: 0.8765116616488084, hip_adduction: 1.0182784831834217}
    pd_gains:
      upper_body: {kp: 36.786860683549094, kd: 1.0860883888821269}
      inter_leg: {kp: 28.16071239327898, kd: 0.3380726924899452}
      stance_knee: {kp: 39.59776358311631, kd: 1.1631597035548562}
      swing_knee: {kp: 2.5552270262945314, kd: 0.04974233475481431}
      stance_ankle: {kp: 34.33753095410338, kd: 0.4420069078555292}
      swing_ankle: {kp: 6.703094227544636, kd: 0.37594667572235557}
      hip_adduction: {kp: 15.590813665105191, kd: 1.1311373675484027}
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
      upper_body: {phi_b: 0.13008661718292963, phi_a_st: 0.09546554798930539, dphi_b: -0.18597683156518774, dphi_k_st: 0.1295955591299354, dphi_k_sw: 0.06538553354608587, dphi_a_st: 0.016302841103744616, bias: -0.2587263338752903}
      inter_leg: {phi_t_st: 0.23063616547716534, phi_il: -0.06519856123471625, phi_k_st: 0.09358874661345651, phi_k_sw: -0.09170359290831652, phi_a_st: 0.16240688512175963, dphi_il: -0.3956362334209245, bias: 0.7718222647621857}
      stance_knee: {phi_k_st: -0.0557838789083028, dphi_k_st: -0.014432065182198162, bias: 0.05949906230960452}
      swing_knee: {phi_k_sw: 0.10801591777845754, dphi_k_sw: 0.003779843511281744, bias: -0.2256325713600974}
      stance_ankle: {phi_b: 0.10709525552043521, phi_k_st: -0.004811061011163353, phi_a_st: 0.16424432538910314, phi_a_sw: 0.12221372871807093, dphi_t_st: 0.06538962280933454, dphi_il: 0.08151181734108523, dphi_k_st: -0.09596340893828098, dphi_a_st: 0.03975148842511354, dphi_a_sw: 0.04046021400836213, bias: -0.38511757567807026}
      swing_ankle: {phi_a_sw: -0.010646900805639343, dphi_a_sw: 0.15949406347957432, bias: 0.04692863148620649}
      hip_adduction: {phi_a_st: 0.054617704877404305, dphi_a_st: 0.02139928239461905, phi_roll: 0.018430133920470593, phi_yaw: -0.0779946579447116, phi_add: 0.1140740707230498, dphi_roll: 0.37664418230597735, dphi_yaw: 0.13254652600652514, dphi_add: 0.004703961094259482, bias: 0.19171245988627328}

- generation: 452
  genotype: |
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

- generation: 453
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9652684424978307, inter_leg: 1.0322174455240551, stance_knee: 1.0082857840286092, swing_knee: 1.0507198517424177, stance_ankle: 1.0077697341228722, swing_ankle: 0.8612143764765702, hip_adduction: 1.030809127644964}
    pd_gains:
      upper_body: {kp: 36.76399118068353, kd: 1.0610314190273873}
      inter_leg: {kp: 28.1549620825317, kd: 0.3373998362710639}
      stance_knee: {kp: 39.571490121570044, kd: 1.1634152473825334}
      swing_knee: {kp: 2.555437992951305, kd: 0.058721519926328916}
      stance_ankle: {kp: 34.3389480076234, kd: 0.43204715532075794}
      swing_ankle: {kp: 6.70926995669185, kd: 0.3777632471029919}
      hip_adduction: {kp: 15.595626638867342, kd: 1.145879895707158}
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
      upper_body: {phi_b: 0.14883530360023428, phi_a_st: 0.08871798690741811, dphi_b: -0.17679375615697474, dphi_k_st: 0.03041651658439814, dphi_k_sw: 0.05310644647583985, dphi_a_st: -0.0023548848172518953, bias: -0.263886132162736}
      inter_leg: {phi_t_st: 0.21723087647516715, phi_il: -0.056041547294581565, phi_k_st: 0.06412575484672733, phi_k_sw: -0.10569867845492732, phi_a_st: 0.14277382723510884, dphi_il: -0.3811064271760986, bias: 0.7800329883317889}
      stance_knee: {phi_k_st: -0.04606118620414746, dphi_k_st: -0.007645926489623428, bias: 0.05132595071548439}
      swing_knee: {phi_k_sw: 0.16034730998056415, dphi_k_sw: 0.010041321868000684, bias: -0.18343802739292167}
      stance_ankle: {phi_b: 0.09765601852431757, phi_k_st: -0.019090659943215058, phi_a_st: 0.10967633849599856, phi_a_sw: 0.15066967163463588, dphi_t_st: 0.04157528672045186, dphi_il: 0.10584062400297253, dphi_k_st: -0.1132105102126586, dphi_a_st: 0.029923648607129327, dphi_a_sw: 0.025401212693983124, bias: -0.3779757940408599}
      swing_ankle: {phi_a_sw: -0.019448448666794238, dphi_a_sw: 0.13611606144881583, bias: 0.05124816932249528}
      hip_adduction: {phi_a_st: 0.0653971046117938, dphi_a_st: 0.06221513146731724, phi_roll: 0.03247396866972382, phi_yaw: -0.09243064319957854, phi_add: 0.11444687295203497, dphi_roll: 0.3623138094391322, dphi_yaw: 0.1157455302712485, dphi_add: 0.04824197224141661, bias: 0.18450528847675846}

- generation: 454
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934604727936924, inter_leg: 1.0533563543596733, stance_knee: 1.0063738136928613, swing_knee: 1.0554763640031353, stance_ankle: 1.0084093542185266, swing_ankle: 0.9057704328635785, hip_adduction: 1.0438510607716267}
    pd_gains:
      upper_body: {kp: 36.760122650092065, kd: 1.0919959201239313}
      inter_leg: {kp: 28.125518386998476, kd: 0.27288980159548043}
      stance_knee: {kp: 39.596915252003654, kd: 1.1288625361370368}
      swing_knee: {kp: 2.5542439273271, kd: 0.06340511365102633}
      stance_ankle: {kp: 34.307471743196125, kd: 0.4530874233522494}
      swing_ankle: {kp: 6.689190205568685, kd: 0.35659860382096004}
      hip_adduction: {kp: 15.635910831588424, kd: 1.124638470035588}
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
      upper_body: {phi_b: 0.13784993040186996, phi_a_st: 0.10219786243170316, dphi_b: -0.1816639515332228, dphi_k_st: 0.09279152260717496, dphi_k_sw: 0.061831533928638494, dphi_a_st: 0.007873491973051412, bias: -0.2743762724236165}
      inter_leg: {phi_t_st: 0.22333627582132426, phi_il: -0.07827994844139186, phi_k_st: 0.0637162470859778, phi_k_sw: -0.10424499328779901, phi_a_st: 0.14632839153986893, dphi_il: -0.410896992768125, bias: 0.7878189476893608}
      stance_knee: {phi_k_st: -0.06551425207409271, dphi_k_st: 0.0003543832769304957, bias: 0.05850247722124476}
      swing_knee: {phi_k_sw: 0.15443214378906045, dphi_k_sw: -0.0025411238336354677, bias: -0.17394377494578406}
      stance_ankle: {phi_b: 0.0767764771162533, phi_k_st: -0.018212261573435237, phi_a_st: 0.14589136188164656, phi_a_sw: 0.15502160141108687, dphi_t_st: 0.05841445483392055, dphi_il: 0.09885990878136702, dphi_k_st: -0.11769659554196744, dphi_a_st: 0.021943866781090157, dphi_a_sw: 0.03995412610721806, bias: -0.3969542553717254}
      swing_ankle: {phi_a_sw: -0.038477607569255584, dphi_a_sw: 0.17407816706245044, bias: 0.03750305684210386}
      hip_adduction: {phi_a_st: 0.10142577097837471, dphi_a_st: 0.013933107985841863, phi_roll: -0.014888495846018084, phi_yaw: -0.0842831108902729, phi_add: 0.1365236670072467, dphi_roll: 0.346705798739106, dphi_yaw: 0.13353096893871697, dphi_add: 0.013250399431303078, bias: 0.1788156919185609}

- generation: 455
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.954517618831933, inter_leg: 1.031966604672487, stance_knee: 1.0331641277008183, swing_knee: 1.0651036242953094, stance_ankle: 1.0017940543785968, swing_ankle: 0.8880452557620173, hip_adduction: 1.0210589859865729}
    pd_gains:
      upper_body: {kp: 36.795782118234975, kd: 1.0747263942795633}
      inter_leg: {kp: 28.128514663704376, kd: 0.2865822673154396}
      stance_knee: {kp: 39.59971610449692, kd: 1.1292962746144408}
      swing_knee: {kp: 2.563109874102402, kd: 0.03775761218110628}
      stance_ankle: {kp: 34.34577466273149, kd: 0.4354725168455356}
      swing_ankle: {kp: 6.701205935556651, kd: 0.35796369788879656}
      hip_adduction: {kp: 15.606335848328367, kd: 1.1258371104298188}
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
      upper_body: {phi_b: 0.13072443092701408, phi_a_st: 0.09295716090782015, dphi_b: -0.16886523110869844, dphi_k_st: 0.024609171951318558, dphi_k_sw: 0.05316630515108051, dphi_a_st: 0.0013958131362150805, bias: -0.2697439940537141}
      inter_leg: {phi_t_st: 0.24371712201915827, phi_il: -0.042741904236330015, phi_k_st: 0.06708206169248514, phi_k_sw: -0.07729503428824824, phi_a_st: 0.17509811932955274, dphi_il: -0.3953872723360083, bias: 0.7768826290508115}
      stance_knee: {phi_k_st: -0.06150202932234841, dphi_k_st: -0.01111437844665539, bias: 0.06269712828576207}
      swing_knee: {phi_k_sw: 0.10224976465837585, dphi_k_sw: 0.012577268183169727, bias: -0.18414286938020472}
      stance_ankle: {phi_b: 0.09899691992850027, phi_k_st: -0.005500276290027428, phi_a_st: 0.1464461204748742, phi_a_sw: 0.15565744491347766, dphi_t_st: 0.055166265353210564, dphi_il: 0.08158540338047612, dphi_k_st: -0.11755857835851002, dphi_a_st: 0.03733505973336775, dphi_a_sw: 0.03707036635687406, bias: -0.37670329080960974}
      swing_ankle: {phi_a_sw: -0.007139568514302392, dphi_a_sw: 0.1538941793108217, bias: 0.048530753705172396}
      hip_adduction: {phi_a_st: 0.050193685445385605, dphi_a_st: 0.003224888551462682, phi_roll: 0.014872375652073224, phi_yaw: -0.08270560817282824, phi_add: 0.11116086253727332, dphi_roll: 0.3731436354128364, dphi_yaw: 0.14977607334830817, dphi_add: 0.004068246898746668, bias: 0.20624521687580416}

- generation: 456
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463125566472905, inter_leg: 1.0217276816906662, stance_knee: 1.0175877725501594, swing_knee: 1.0688817394291699, stance_ankle: 0.9948925262297161, swing_ankle: 0.8893281719338011, hip_adduction: 1.0359497713275552}
    pd_gains:
      upper_body: {kp: 36.773997119435016, kd: 1.065768859800906}
      inter_leg: {kp: 28.17257563816282, kd: 0.29162719333449066}
      stance_knee: {kp: 39.59687961585272, kd: 1.129699161663772}
      swing_knee: {kp: 2.548952560879142, kd: 0.03971920196389089}
      stance_ankle: {kp: 34.33686746692776, kd: 0.43721403198233916}
      swing_ankle: {kp: 6.699846458860239, kd: 0.3570682497649531}
      hip_adduction: {kp: 15.606103250617164, kd: 1.1364465279876188}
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
      upper_body: {phi_b: 0.13455378872054347, phi_a_st: 0.08620122583317609, dphi_b: -0.1958178635617885, dphi_k_st: 0.04328665084714941, dphi_k_sw: 0.06564255424754012, dphi_a_st: 0.011376056001447447, bias: -0.25924464342488707}
      inter_leg: {phi_t_st: 0.21610473054809984, phi_il: -0.06368051390062086, phi_k_st: 0.08374888221589763, phi_k_sw: -0.10200275263068238, phi_a_st: 0.16532019098256137, dphi_il: -0.4104131953880794, bias: 0.7860097273405232}
      stance_knee: {phi_k_st: -0.06612088670439924, dphi_k_st: -0.029846604770613135, bias: 0.06625458534010678}
      swing_knee: {phi_k_sw: 0.11840265240942695, dphi_k_sw: -0.002882877286521485, bias: -0.19111900372663707}
      stance_ankle: {phi_b: 0.10233661628669856, phi_k_st: -0.011339194476113836, phi_a_st: 0.16706410206349148, phi_a_sw: 0.14376610285453792, dphi_t_st: 0.04942760822686704, dphi_il: 0.09076224555609255, dphi_k_st: -0.104909791471993, dphi_a_st: 0.03613223104308072, dphi_a_sw: 0.03995723517496489, bias: -0.36626680315134724}
      swing_ankle: {phi_a_sw: 0.011641539203593548, dphi_a_sw: 0.14133212918121157, bias: 0.03242556364361731}
      hip_adduction: {phi_a_st: 0.0894724622682227, dphi_a_st: 0.027795535058553977, phi_roll: -0.015078158483401407, phi_yaw: -0.09161861395109201, phi_add: 0.09504222111718899, dphi_roll: 0.3740574299525832, dphi_yaw: 0.12982312389570955, dphi_add: 0.006383283587128006, bias: 0.1561328940374875}

- generation: 457
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267611214836425, inter_leg: 1.043820979086222, stance_knee: 1.0170505834596073, swing_knee: 1.0571658885263135, stance_ankle: 1.0051025800030966, swing_ankle: 0.8904053647302413, hip_adduction: 1.0312351321093522}
    pd_gains:
      upper_body: {kp: 36.774389660983616, kd: 1.0931703180518613}
      inter_leg: {kp: 28.100654360215273, kd: 0.26660020888263836}
      stance_knee: {kp: 39.59362949501532, kd: 1.125397763200058}
      swing_knee: {kp: 2.5550812811649757, kd: 0.03669564940128363}
      stance_ankle: {kp: 34.29271646297129, kd: 0.4568666572558346}
      swing_ankle: {kp: 6.697631385732814, kd: 0.35437466521268945}
      hip_adduction: {kp: 15.642607340274774, kd: 1.1335491572692709}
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
      upper_body: {phi_b: 0.14643799367820942, phi_a_st: 0.11227939537025608, dphi_b: -0.18940751122200647, dphi_k_st: 0.11080426961123546, dphi_k_sw: 0.06841957522655996, dphi_a_st: 0.010146902592292539, bias: -0.2449217514653552}
      inter_leg: {phi_t_st: 0.2258371375643235, phi_il: -0.05954321323799041, phi_k_st: 0.08580310007141356, phi_k_sw: -0.1117586924369679, phi_a_st: 0.1318891412929196, dphi_il: -0.41657168216162005, bias: 0.7952299362203605}
      stance_knee: {phi_k_st: -0.06453821358256821, dphi_k_st: -0.005469853424285678, bias: 0.06175981339063843}
      swing_knee: {phi_k_sw: 0.16068772691432562, dphi_k_sw: 0.029389945713772524, bias: -0.18589890310525478}
      stance_ankle: {phi_b: 0.09540867556466806, phi_k_st: -0.013361509026965208, phi_a_st: 0.147968689009041, phi_a_sw: 0.15547091466612148, dphi_t_st: 0.04575843057707094, dphi_il: 0.09816795634553868, dphi_k_st: -0.12410526527678038, dphi_a_st: 0.03723456252014448, dphi_a_sw: 0.045330036042161334, bias: -0.3817712948308868}
      swing_ankle: {phi_a_sw: -0.031088223867843646, dphi_a_sw: 0.17037499136117396, bias: 0.035378976710136234}
      hip_adduction: {phi_a_st: 0.05585309515739972, dphi_a_st: 0.007090119129074989, phi_roll: -0.00042319858115274535, phi_yaw: -0.08671315402006274, phi_add: 0.14283840633823214, dphi_roll: 0.38236466487071774, dphi_yaw: 0.13294265160871177, dphi_add: -0.003941232812333149, bias: 0.18470272998386297}

- generation: 458
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9264880903136649, inter_leg: 1.0362735600802269, stance_knee: 1.0094076626440929, swing_knee: 1.0527723507895632, stance_ankle: 1.00641324571998, swing_ankle: 0.8987004080713534, hip_adduction: 1.021748462871326}
    pd_gains:
      upper_body: {kp: 36.78537313565744, kd: 1.090105592623399}
      inter_leg: {kp: 28.10086146453632, kd: 0.2732361675658722}
      stance_knee: {kp: 39.59028662679086, kd: 1.1272903841856867}
      swing_knee: {kp: 2.5471303734114574, kd: 0.04547513321577527}
      stance_ankle: {kp: 34.29447297299956, kd: 0.4575077506108061}
      swing_ankle: {kp: 6.697965629546599, kd: 0.3577994900494943}
      hip_adduction: {kp: 15.641560267355336, kd: 1.1285023972787254}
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
      upper_body: {phi_b: 0.14180060499092464, phi_a_st: 0.10709490899068423, dphi_b: -0.19357281564136877, dphi_k_st: 0.11959691542226353, dphi_k_sw: 0.07878986399245609, dphi_a_st: 0.006381177047055311, bias: -0.248663592440248}
      inter_leg: {phi_t_st: 0.22336162039721813, phi_il: -0.06102216996235072, phi_k_st: 0.08118888853910937, phi_k_sw: -0.12023893292494077, phi_a_st: 0.13717214475116446, dphi_il: -0.42019511826577527, bias: 0.7983594194706923}
      stance_knee: {phi_k_st: -0.06423895095224874, dphi_k_st: 7.715284827822851e-05, bias: 0.06551582957872223}
      swing_knee: {phi_k_sw: 0.15802003163721356, dphi_k_sw: 0.02893083299190831, bias: -0.18130085975435717}
      stance_ankle: {phi_b: 0.09332963809675039, phi_k_st: -0.020356396806416557, phi_a_st: 0.15356446816994962, phi_a_sw: 0.15672616588110022, dphi_t_st: 0.039963395871644165, dphi_il: 0.10393476717567278, dphi_k_st: -0.12478540363354068, dphi_a_st: 0.03679293983614278, dphi_a_sw: 0.049040411948648534, bias: -0.38880528318601737}
      swing_ankle: {phi_a_sw: -0.019159393960294535, dphi_a_sw: 0.17181218965426012, bias: 0.034664592636357225}
      hip_adduction: {phi_a_st: 0.057390728018873, dphi_a_st: 0.011807910850124118, phi_roll: -0.004200494366062554, phi_yaw: -0.0771661141589825, phi_add: 0.14928622134464187, dphi_roll: 0.386648119796025, dphi_yaw: 0.13820859444335795, dphi_add: -0.0012611035241337529, bias: 0.18872790525058564}

- generation: 459
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9638626475694693, inter_leg: 1.0192090818827277, stance_knee: 1.0332031641279427, swing_knee: 1.0821573499723718, stance_ankle: 0.9829067254867924, swing_ankle: 0.8858254974026988, hip_adduction: 1.0270850590391933}
    pd_gains:
      upper_body: {kp: 36.77782731069374, kd: 1.079487792981465}
      inter_leg: {kp: 28.124855852632663, kd: 0.26847821333308064}
      stance_knee: {kp: 39.58696278373335, kd: 1.1318349636622786}
      swing_knee: {kp: 2.539267805406385, kd: 0.049412298246819766}
      stance_ankle: {kp: 34.34183256557143, kd: 0.44892860200867735}
      swing_ankle: {kp: 6.6982050748939095, kd: 0.34614065152490625}
      hip_adduction: {kp: 15.613598623084602, kd: 1.1201064625744723}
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
      upper_body: {phi_b: 0.14580502483309654, phi_a_st: 0.09590827276529837, dphi_b: -0.17741562897135088, dphi_k_st: 0.022788439791729235, dphi_k_sw: 0.05365929637478668, dphi_a_st: -0.003194749701913111, bias: -0.2691051205693832}
      inter_leg: {phi_t_st: 0.22193682976581303, phi_il: -0.06841877240410067, phi_k_st: 0.09243880383737602, phi_k_sw: -0.08862082976571926, phi_a_st: 0.16153006810164272, dphi_il: -0.42432036970969506, bias: 0.7744776704550486}
      stance_knee: {phi_k_st: -0.05187261311330525, dphi_k_st: -0.00011759156113892526, bias: 0.04305371348672301}
      swing_knee: {phi_k_sw: 0.12664024634121385, dphi_k_sw: 0.01166773737179022, bias: -0.20571564091872607}
      stance_ankle: {phi_b: 0.08979389838395141, phi_k_st: -0.004575037195769435, phi_a_st: 0.15322027824429993, phi_a_sw: 0.15793310525478385, dphi_t_st: 0.056922385916261475, dphi_il: 0.09553524960335091, dphi_k_st: -0.10579783050444126, dphi_a_st: 0.03618680613855603, dphi_a_sw: 0.036236014777215025, bias: -0.3782771728736426}
      swing_ankle: {phi_a_sw: -0.025163094324263096, dphi_a_sw: 0.1774668209031751, bias: 0.06076792626389935}
      hip_adduction: {phi_a_st: 0.044056638021935574, dphi_a_st: 0.0508408330991872, phi_roll: 0.021507326371453313, phi_yaw: -0.06966980549779013, phi_add: 0.1332003534942906, dphi_roll: 0.3611376242065063, dphi_yaw: 0.1228851638418125, dphi_add: 0.019396759927399084, bias: 0.18513340674123768}

- generation: 460
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639118681361833, inter_leg: 1.0156448906821969, stance_knee: 1.0422032944246826, swing_knee: 1.089364237285208, stance_ankle: 0.9983980312186533, swing_ankle: 0.8824093614681233, hip_adduction: 1.0175858678963106}
    pd_gains:
      upper_body: {kp: 36.76704948253621, kd: 1.0797224975546587}
      inter_leg: {kp: 28.126755718846585, kd: 0.31746785003130307}
      stance_knee: {kp: 39.5980639184529, kd: 1.1251679789382187}
      swing_knee: {kp: 2.5522179795575513, kd: 0.05817757954118014}
      stance_ankle: {kp: 34.34548244143417, kd: 0.4482246196536957}
      swing_ankle: {kp: 6.707782315781142, kd: 0.3980061314598941}
      hip_adduction: {kp: 15.602347885956615, kd: 1.1132357263092025}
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
      upper_body: {phi_b: 0.1511028114052535, phi_a_st: 0.10557817152553876, dphi_b: -0.17904285201052278, dphi_k_st: 0.13963634486695192, dphi_k_sw: 0.0708514127540531, dphi_a_st: 0.018393966324618424, bias: -0.2672790838758789}
      inter_leg: {phi_t_st: 0.2010970097387226, phi_il: -0.08063410263294499, phi_k_st: 0.0810043381391441, phi_k_sw: -0.10954786874853494, phi_a_st: 0.15966653946565154, dphi_il: -0.42933860603613994, bias: 0.7865486148535417}
      stance_knee: {phi_k_st: -0.06342387319516544, dphi_k_st: -0.024448332782255645, bias: 0.055828212597213225}
      swing_knee: {phi_k_sw: 0.10118328971270238, dphi_k_sw: 0.007223320911191822, bias: -0.21036415357379315}
      stance_ankle: {phi_b: 0.11180501515084058, phi_k_st: -0.008619980214577353, phi_a_st: 0.15562098654662193, phi_a_sw: 0.12936419280961436, dphi_t_st: 0.04594941558905123, dphi_il: 0.0750238033525316, dphi_k_st: -0.10134251548783665, dphi_a_st: 0.03534046311117164, dphi_a_sw: 0.04116968040122462, bias: -0.3722938663126851}
      swing_ankle: {phi_a_sw: -0.009062122091107554, dphi_a_sw: 0.1587000210087274, bias: 0.029237348428786114}
      hip_adduction: {phi_a_st: 0.06293073926635882, dphi_a_st: 0.0200813436427444, phi_roll: 0.026194853480212454, phi_yaw: -0.07753475707414338, phi_add: 0.13281570305847903, dphi_roll: 0.37796672388187597, dphi_yaw: 0.10218687386660079, dphi_add: 0.01645066693653971, bias: 0.20212355857519068}

- generation: 461
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9274438422236321, inter_leg: 1.0299479585024318, stance_knee: 1.0008236077063568, swing_knee: 1.0870109789916382, stance_ankle: 1.0068203411000713, swing_ankle: 0.8722192190084063, hip_adduction: 1.0251911034399184}
    pd_gains:
      upper_body: {kp: 36.76036802470923, kd: 1.1015270926649943}
      inter_leg: {kp: 28.12557537616573, kd: 0.28645665545147037}
      stance_knee: {kp: 39.57827977589907, kd: 1.153506465268295}
      swing_knee: {kp: 2.5695713330004697, kd: 0.035390615028308446}
      stance_ankle: {kp: 34.34730649852121, kd: 0.44790485132210034}
      swing_ankle: {kp: 6.696593245781021, kd: 0.34089985405113166}
      hip_adduction: {kp: 15.631709992404561, kd: 1.1381122502592211}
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
      upper_body: {phi_b: 0.134952360061281, phi_a_st: 0.11125981540908411, dphi_b: -0.16675551110005532, dphi_k_st: 0.12750533504836833, dphi_k_sw: 0.07436484863121742, dphi_a_st: -0.005811636472026883, bias: -0.26416403115762666}
      inter_leg: {phi_t_st: 0.2185633167713856, phi_il: -0.06267032543058486, phi_k_st: 0.057377059930404685, phi_k_sw: -0.10058653369058251, phi_a_st: 0.11881484238598307, dphi_il: -0.42064869287824436, bias: 0.7768093944724003}
      stance_knee: {phi_k_st: -0.038134106067483645, dphi_k_st: -0.005775875143849052, bias: 0.04330066763026632}
      swing_knee: {phi_k_sw: 0.12410412185161493, dphi_k_sw: -0.018758455834149205, bias: -0.18505212413489475}
      stance_ankle: {phi_b: 0.09315765706896544, phi_k_st: -0.017041704048384832, phi_a_st: 0.15233738190749682, phi_a_sw: 0.15189147889072938, dphi_t_st: 0.04660429750587128, dphi_il: 0.08303735843991523, dphi_k_st: -0.12445412329301841, dphi_a_st: 0.037841701396091144, dphi_a_sw: 0.04446475499733919, bias: -0.38494218040892636}
      swing_ankle: {phi_a_sw: -0.022971591809223545, dphi_a_sw: 0.1515551879693461, bias: 0.03952504445606733}
      hip_adduction: {phi_a_st: 0.04895616441612359, dphi_a_st: 0.035280562801851954, phi_roll: 0.0056924848653362135, phi_yaw: -0.060289380701875, phi_add: 0.11326487997473954, dphi_roll: 0.3793614887373092, dphi_yaw: 0.13540970878544067, dphi_add: 0.012063090522194949, bias: 0.18312293191448809}

- generation: 462
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9611822246673725, inter_leg: 1.0217050271219408, stance_knee: 1.06098941958121, swing_knee: 1.081477774063126, stance_ankle: 0.9944944026821618, swing_ankle: 0.8904455717208484, hip_adduction: 1.0255861824461519}
    pd_gains:
      upper_body: {kp: 36.75788754119812, kd: 1.037081830782718}
      inter_leg: {kp: 28.12640142028203, kd: 0.3232805664640182}
      stance_knee: {kp: 39.58839667199003, kd: 1.14028106100931}
      swing_knee: {kp: 2.5484524859219997, kd: 0.0604522200588766}
      stance_ankle: {kp: 34.31400633659402, kd: 0.4558519144197293}
      swing_ankle: {kp: 6.692210818307714, kd: 0.347948301989878}
      hip_adduction: {kp: 15.609353708906255, kd: 1.1210261248252593}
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
      upper_body: {phi_b: 0.13692955173648458, phi_a_st: 0.09302168334921329, dphi_b: -0.1476320616934648, dphi_k_st: 0.12636627588290902, dphi_k_sw: 0.05678013484193554, dphi_a_st: -0.019599950083124082, bias: -0.27574792569788886}
      inter_leg: {phi_t_st: 0.208975438188159, phi_il: -0.0686748380006645, phi_k_st: 0.09092010983366396, phi_k_sw: -0.10136712893079165, phi_a_st: 0.15376130566540328, dphi_il: -0.3768792548162035, bias: 0.7868378829000949}
      stance_knee: {phi_k_st: -0.07992431663700657, dphi_k_st: -0.026870312685110254, bias: 0.07479113755274247}
      swing_knee: {phi_k_sw: 0.11198067745101019, dphi_k_sw: 0.007204739005911049, bias: -0.22853547493246526}
      stance_ankle: {phi_b: 0.10000304225822708, phi_k_st: -0.0158343357309701, phi_a_st: 0.1715927243700703, phi_a_sw: 0.1520685519217934, dphi_t_st: 0.06015426166573643, dphi_il: 0.09506804077044807, dphi_k_st: -0.0872235185383656, dphi_a_st: 0.03594413194633401, dphi_a_sw: 0.03815544641505078, bias: -0.3615891358534094}
      swing_ankle: {phi_a_sw: -0.020312564363801428, dphi_a_sw: 0.16594724918615233, bias: 0.03468374379662908}
      hip_adduction: {phi_a_st: 0.06300795158863111, dphi_a_st: 0.01852554654307198, phi_roll: 0.02272591126485346, phi_yaw: -0.06754639589788361, phi_add: 0.12644474437946807, dphi_roll: 0.3604024906462532, dphi_yaw: 0.12206747665444058, dphi_add: 0.014799878396263991, bias: 0.1968434600913299}

- generation: 463
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295362382047947, inter_leg: 1.0212063865209042, stance_knee: 1.0142151351355413, swing_knee: 1.079595418954809, stance_ankle: 1.0045282616790019, swing_ankle: 0.9065506441581371, hip_adduction: 1.0345292878433112}
    pd_gains:
      upper_body: {kp: 36.781867146691845, kd: 1.0876223580707032}
      inter_leg: {kp: 28.152368402349428, kd: 0.34813217163992044}
      stance_knee: {kp: 39.58957258275801, kd: 1.1306423100401952}
      swing_knee: {kp: 2.5740781124052865, kd: 0.03330228456719701}
      stance_ankle: {kp: 34.34225256337252, kd: 0.46107090840604514}
      swing_ankle: {kp: 6.6872246532793564, kd: 0.36465589829961953}
      hip_adduction: {kp: 15.598469445575342, kd: 1.1486920892615136}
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
      upper_body: {phi_b: 0.12817714311659412, phi_a_st: 0.10255095116436867, dphi_b: -0.16677463903803016, dphi_k_st: 0.13263566452025816, dphi_k_sw: 0.06254859313180595, dphi_a_st: 0.021977234294450625, bias: -0.25665240988599547}
      inter_leg: {phi_t_st: 0.22155053349637582, phi_il: -0.07514770771161271, phi_k_st: 0.07146758432646477, phi_k_sw: -0.10554054441905342, phi_a_st: 0.17694075391652264, dphi_il: -0.4082556667586662, bias: 0.7978548972390872}
      stance_knee: {phi_k_st: -0.06371945224225933, dphi_k_st: -0.031339137992218546, bias: 0.050810439177456326}
      swing_knee: {phi_k_sw: 0.14109453450883086, dphi_k_sw: -0.00045061418175999617, bias: -0.18368603042701565}
      stance_ankle: {phi_b: 0.11081342779619237, phi_k_st: -0.013883499793653751, phi_a_st: 0.16590945388116377, phi_a_sw: 0.10236081031740203, dphi_t_st: 0.06024492679502875, dphi_il: 0.09038879002463925, dphi_k_st: -0.07260962993917502, dphi_a_st: 0.033629233646604396, dphi_a_sw: 0.03270156886858936, bias: -0.38561101579805485}
      swing_ankle: {phi_a_sw: 0.027545647206824564, dphi_a_sw: 0.18527747919386234, bias: 0.052169680272924714}
      hip_adduction: {phi_a_st: 0.08081964977212235, dphi_a_st: 0.013530310564850566, phi_roll: 0.03233700503271004, phi_yaw: -0.09232117446641278, phi_add: 0.1515806963548128, dphi_roll: 0.3641275200148834, dphi_yaw: 0.12852091242168637, dphi_add: -0.0001470744738934866, bias: 0.19328541547266145}

- generation: 464
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9301620320606647, inter_leg: 1.0172117706485813, stance_knee: 1.021417718773296, swing_knee: 1.0682501887037437, stance_ankle: 1.005415883903517, swing_ankle: 0.9063968586798568, hip_adduction: 1.0290426276753735}
    pd_gains:
      upper_body: {kp: 36.78708989574383, kd: 1.0735286059833793}
      inter_leg: {kp: 28.15738248746597, kd: 0.3464480646927763}
      stance_knee: {kp: 39.616147876045865, kd: 1.1173571523696546}
      swing_knee: {kp: 2.556594207123346, kd: 0.05733109451239691}
      stance_ankle: {kp: 34.321070877798185, kd: 0.42891347652791356}
      swing_ankle: {kp: 6.699539643780848, kd: 0.37068888321558585}
      hip_adduction: {kp: 15.598449755214888, kd: 1.1558752352561978}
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
      upper_body: {phi_b: 0.15176986055162914, phi_a_st: 0.10831592108211616, dphi_b: -0.1813309523562986, dphi_k_st: 0.13069000358137378, dphi_k_sw: 0.06827962178763507, dphi_a_st: 0.03023859112763204, bias: -0.2523919652692235}
      inter_leg: {phi_t_st: 0.22410177578221968, phi_il: -0.06892617126280644, phi_k_st: 0.06332343571278394, phi_k_sw: -0.10138705549477055, phi_a_st: 0.1493096132616737, dphi_il: -0.4125902394143568, bias: 0.7875269431429783}
      stance_knee: {phi_k_st: -0.08117834140554886, dphi_k_st: 0.014035901139683553, bias: 0.05245486218923868}
      swing_knee: {phi_k_sw: 0.14520020962289695, dphi_k_sw: -0.006629858020454723, bias: -0.18203655204463498}
      stance_ankle: {phi_b: 0.0910641021392598, phi_k_st: -0.011319272588414768, phi_a_st: 0.16282152627087104, phi_a_sw: 0.14206295155552573, dphi_t_st: 0.044651055310973006, dphi_il: 0.08821380265003867, dphi_k_st: -0.09029537596520595, dphi_a_st: 0.025413133515803092, dphi_a_sw: 0.05176369673390743, bias: -0.3947311305966537}
      swing_ankle: {phi_a_sw: 0.026544494209061922, dphi_a_sw: 0.16110194294501667, bias: 0.03618502953798672}
      hip_adduction: {phi_a_st: 0.06319767864399714, dphi_a_st: 0.02106294044113806, phi_roll: 0.04515748800814129, phi_yaw: -0.09003076172737526, phi_add: 0.15065916435301382, dphi_roll: 0.3666724581434054, dphi_yaw: 0.1403719267163601, dphi_add: -0.0014616930128739081, bias: 0.18852267240993464}

- generation: 465
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9383861295115368, inter_leg: 1.0098139158490647, stance_knee: 0.993810423033697, swing_knee: 1.0607090866081228, stance_ankle: 0.9915039838385435, swing_ankle: 0.894818355382815, hip_adduction: 1.0551073672917823}
    pd_gains:
      upper_body: {kp: 36.76151112300324, kd: 1.0926219671742912}
      inter_leg: {kp: 28.147743067023, kd: 0.27093045532859655}
      stance_knee: {kp: 39.59687127289222, kd: 1.0963465539909385}
      swing_knee: {kp: 2.5626806798380843, kd: 0.056609371565876324}
      stance_ankle: {kp: 34.328626737629456, kd: 0.43618500233243873}
      swing_ankle: {kp: 6.69723407170266, kd: 0.3673402993830239}
      hip_adduction: {kp: 15.658853721166146, kd: 1.1420214865571332}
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
      upper_body: {phi_b: 0.15212257475341834, phi_a_st: 0.092927747211594, dphi_b: -0.1934486152842087, dphi_k_st: 0.08449343985384966, dphi_k_sw: 0.060957127005496714, dphi_a_st: 0.004496089839769848, bias: -0.2664993440580007}
      inter_leg: {phi_t_st: 0.20595054875838487, phi_il: -0.06650851364455193, phi_k_st: 0.0873335531715032, phi_k_sw: -0.11894805846439936, phi_a_st: 0.11106677196084726, dphi_il: -0.4101145804261677, bias: 0.759703923465644}
      stance_knee: {phi_k_st: -0.03618454717609732, dphi_k_st: 0.0037015526060700174, bias: 0.039762623468002405}
      swing_knee: {phi_k_sw: 0.13686349560362757, dphi_k_sw: 0.012578579529093591, bias: -0.18808712185472012}
      stance_ankle: {phi_b: 0.09700113069040725, phi_k_st: -0.015944498225025607, phi_a_st: 0.15677505949418707, phi_a_sw: 0.21055872500108214, dphi_t_st: 0.05219620139710169, dphi_il: 0.09985233067077542, dphi_k_st: -0.1275123198873158, dphi_a_st: 0.019899886126542202, dphi_a_sw: 0.050492765464400284, bias: -0.3850171107405985}
      swing_ankle: {phi_a_sw: -6.442556094169924e-05, dphi_a_sw: 0.17404544787295967, bias: 0.020800515050223786}
      hip_adduction: {phi_a_st: 0.05171317326255704, dphi_a_st: 0.02065038621089384, phi_roll: 0.0007486208217527132, phi_yaw: -0.07527006735185043, phi_add: 0.1318694744934828, dphi_roll: 0.3814453005980785, dphi_yaw: 0.11004589321773277, dphi_add: 0.00729186402278954, bias: 0.19343156516271165}

- generation: 466
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9550288058347292, inter_leg: 1.0276566187751315, stance_knee: 1.0038124925549547, swing_knee: 1.0928003158802826, stance_ankle: 1.012941280337913, swing_ankle: 0.895116085860712, hip_adduction: 1.0464271148982602}
    pd_gains:
      upper_body: {kp: 36.76599245848987, kd: 1.0978858637172406}
      inter_leg: {kp: 28.13781755023225, kd: 0.32067485698714904}
      stance_knee: {kp: 39.60345686669991, kd: 1.1308322329456482}
      swing_knee: {kp: 2.5302189581461665, kd: 0.04437508371382198}
      stance_ankle: {kp: 34.31586633225815, kd: 0.44954134160655196}
      swing_ankle: {kp: 6.697606309179939, kd: 0.3389075579675819}
      hip_adduction: {kp: 15.60474420014559, kd: 1.1507712868091071}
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
      upper_body: {phi_b: 0.1447894314779642, phi_a_st: 0.10861584165001256, dphi_b: -0.18155938632778396, dphi_k_st: 0.15098808596637817, dphi_k_sw: 0.07822069348088996, dphi_a_st: 0.026580850003730245, bias: -0.2661920591840156}
      inter_leg: {phi_t_st: 0.2147289097646113, phi_il: -0.07251167350821025, phi_k_st: 0.06709379645736877, phi_k_sw: -0.10443796624032126, phi_a_st: 0.11589848971885319, dphi_il: -0.43490716315137073, bias: 0.7969583638366108}
      stance_knee: {phi_k_st: -0.04520462891449577, dphi_k_st: 0.010260080588159203, bias: 0.044267892082518065}
      swing_knee: {phi_k_sw: 0.12189142787225979, dphi_k_sw: -0.008106423163440568, bias: -0.16744836217576262}
      stance_ankle: {phi_b: 0.10785562479418946, phi_k_st: -0.004270189833152929, phi_a_st: 0.15916082726388497, phi_a_sw: 0.13521125746762866, dphi_t_st: 0.0470887016757954, dphi_il: 0.08180067326852403, dphi_k_st: -0.1124886147114849, dphi_a_st: 0.017473845109935472, dphi_a_sw: 0.06178844480432848, bias: -0.36864870514705733}
      swing_ankle: {phi_a_sw: -0.013876552451511743, dphi_a_sw: 0.1422265387761546, bias: 0.02772473717480635}
      hip_adduction: {phi_a_st: 0.08791150310133052, dphi_a_st: 0.04821979838845798, phi_roll: 0.02122652061402467, phi_yaw: -0.09372275198004809, phi_add: 0.09973556540559496, dphi_roll: 0.3915956322618682, dphi_yaw: 0.0804439913983989, dphi_add: 0.014612348453483118, bias: 0.1600830060976558}

- generation: 467
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429910987825719, inter_leg: 1.0133618609998938, stance_knee: 0.9785697722785881, swing_knee: 1.0979822058478599, stance_ankle: 0.9964439710905445, swing_ankle: 0.8914574453004741, hip_adduction: 1.0504378872583298}
    pd_gains:
      upper_body: {kp: 36.76043204820619, kd: 1.0720643240760537}
      inter_leg: {kp: 28.139157251113062, kd: 0.3695318541804434}
      stance_knee: {kp: 39.605281785692775, kd: 1.1135655672592695}
      swing_knee: {kp: 2.526499732603767, kd: 0.04680831725212292}
      stance_ankle: {kp: 34.284252461236804, kd: 0.45031326988602455}
      swing_ankle: {kp: 6.677827391768788, kd: 0.36934949816170504}
      hip_adduction: {kp: 15.59052890188907, kd: 1.14465294538892}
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
      upper_body: {phi_b: 0.15084742446189345, phi_a_st: 0.08147317991533183, dphi_b: -0.18626523527137678, dphi_k_st: 0.14308493218388627, dphi_k_sw: 0.06410398053751383, dphi_a_st: -0.008869681912981934, bias: -0.2642245087707181}
      inter_leg: {phi_t_st: 0.21789563793071307, phi_il: -0.08627863115629252, phi_k_st: 0.05987750609522613, phi_k_sw: -0.10470665611471808, phi_a_st: 0.1340147221158326, dphi_il: -0.3899955947466138, bias: 0.7736188455222794}
      stance_knee: {phi_k_st: -0.03894093217924562, dphi_k_st: -0.03603227329787506, bias: 0.03090840607584062}
      swing_knee: {phi_k_sw: 0.14548538063013547, dphi_k_sw: 0.008700481352012523, bias: -0.18349504719200257}
      stance_ankle: {phi_b: 0.09694291088311874, phi_k_st: -0.010858303578398964, phi_a_st: 0.14759872540890293, phi_a_sw: 0.12355851889579879, dphi_t_st: 0.05653886204113717, dphi_il: 0.07688538450441408, dphi_k_st: -0.10025533972609285, dphi_a_st: 0.017860505329673478, dphi_a_sw: 0.03934367980098975, bias: -0.3757230626004671}
      swing_ankle: {phi_a_sw: -0.03758912650552801, dphi_a_sw: 0.14259314480468932, bias: 0.020730763564416065}
      hip_adduction: {phi_a_st: 0.0782099194176463, dphi_a_st: 0.027891705878957895, phi_roll: 0.020941422509833156, phi_yaw: -0.08514940445949895, phi_add: 0.12701753701924082, dphi_roll: 0.36906689567902784, dphi_yaw: 0.06883298888152298, dphi_add: 0.017604969740941705, bias: 0.19513369399609426}

- generation: 468
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930404767040443, inter_leg: 1.035074947100133, stance_knee: 1.0363060262893686, swing_knee: 1.0921324452929035, stance_ankle: 1.0004337196155568, swing_ankle: 0.9068242753352066, hip_adduction: 1.024268628214071}
    pd_gains:
      upper_body: {kp: 36.76512212599983, kd: 1.09590913864781}
      inter_leg: {kp: 28.138982143089763, kd: 0.3126655159413737}
      stance_knee: {kp: 39.599824282804704, kd: 1.1129894170650714}
      swing_knee: {kp: 2.5488755501195937, kd: 0.043794914706068014}
      stance_ankle: {kp: 34.33241607997618, kd: 0.45077214451862824}
      swing_ankle: {kp: 6.674555022416339, kd: 0.3525180468749894}
      hip_adduction: {kp: 15.644400361994483, kd: 1.1430890090025883}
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
      upper_body: {phi_b: 0.1474718306619957, phi_a_st: 0.10494083722000615, dphi_b: -0.18037952451186334, dphi_k_st: 0.11836865543117862, dphi_k_sw: 0.07250868385533019, dphi_a_st: 0.03222249745826173, bias: -0.2714475430308801}
      inter_leg: {phi_t_st: 0.21686986568956249, phi_il: -0.07577738370839852, phi_k_st: 0.07615777724139833, phi_k_sw: -0.10971604029322274, phi_a_st: 0.14950295114517195, dphi_il: -0.44573643141181174, bias: 0.7770150665392164}
      stance_knee: {phi_k_st: -0.04788330292369362, dphi_k_st: -0.023579814071472652, bias: 0.0432461161586624}
      swing_knee: {phi_k_sw: 0.09309701883563652, dphi_k_sw: -0.003242906239529941, bias: -0.17537950882625086}
      stance_ankle: {phi_b: 0.11029044206615335, phi_k_st: 0.008838295546782761, phi_a_st: 0.16555088416469468, phi_a_sw: 0.14948163821508137, dphi_t_st: 0.04297992893169694, dphi_il: 0.08068889069286427, dphi_k_st: -0.10295305478307334, dphi_a_st: 0.02469182306966393, dphi_a_sw: 0.030176323489965417, bias: -0.38658345153083795}
      swing_ankle: {phi_a_sw: 0.02829855642026596, dphi_a_sw: 0.14425776395410084, bias: 0.05421240250103957}
      hip_adduction: {phi_a_st: 0.06828718931253452, dphi_a_st: 0.016046773444617496, phi_roll: 0.03212617388175679, phi_yaw: -0.09245324263279658, phi_add: 0.09907642243436372, dphi_roll: 0.3753240705410205, dphi_yaw: 0.07249110407682233, dphi_add: 0.005262042409912682, bias: 0.1555672918663369}

- generation: 469
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930404767040443, inter_leg: 1.0025148045504793, stance_knee: 1.051517371375475, swing_knee: 1.0593993220285283, stance_ankle: 1.0004337196155568, swing_ankle: 0.9068242753352066, hip_adduction: 1.024268628214071}
    pd_gains:
      upper_body: {kp: 36.76512212599983, kd: 1.1029049255791195}
      inter_leg: {kp: 28.138982143089763, kd: 0.328529344179519}
      stance_knee: {kp: 39.613556032106004, kd: 1.1129894170650714}
      swing_knee: {kp: 2.55445705179401, kd: 0.052254312724486524}
      stance_ankle: {kp: 34.346362433193626, kd: 0.44805398548229924}
      swing_ankle: {kp: 6.710788194290804, kd: 0.3902929897011542}
      hip_adduction: {kp: 15.644400361994483, kd: 1.1430890090025883}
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
      upper_body: {phi_b: 0.1474718306619957, phi_a_st: 0.08968457726986015, dphi_b: -0.20045997764033052, dphi_k_st: 0.11836865543117862, dphi_k_sw: 0.06627724745518582, dphi_a_st: 0.04146926937660166, bias: -0.2714475430308801}
      inter_leg: {phi_t_st: 0.21352588266519604, phi_il: -0.07577738370839852, phi_k_st: 0.08319195017741896, phi_k_sw: -0.12121148095806239, phi_a_st: 0.13310240717990227, dphi_il: -0.44573643141181174, bias: 0.77910760768448}
      stance_knee: {phi_k_st: -0.04788330292369362, dphi_k_st: -0.03603689345781829, bias: 0.07010838745566643}
      swing_knee: {phi_k_sw: 0.09309701883563652, dphi_k_sw: -0.003242906239529941, bias: -0.1866160444592659}
      stance_ankle: {phi_b: 0.11029044206615335, phi_k_st: 0.008838295546782761, phi_a_st: 0.16555088416469468, phi_a_sw: 0.13002379170786382, dphi_t_st: 0.0723214653633349, dphi_il: 0.08068889069286427, dphi_k_st: -0.0942547995639652, dphi_a_st: 0.02469182306966393, dphi_a_sw: 0.0491470789375494, bias: -0.36384167340518286}
      swing_ankle: {phi_a_sw: 0.023649679707111494, dphi_a_sw: 0.17010152439453974, bias: 0.021409950775485825}
      hip_adduction: {phi_a_st: 0.06828718931253452, dphi_a_st: 0.016046773444617496, phi_roll: 0.03212617388175679, phi_yaw: -0.09245324263279658, phi_add: 0.09907642243436372, dphi_roll: 0.3814622397218458, dphi_yaw: 0.07249110407682233, dphi_add: 0.005262042409912682, bias: 0.15733722147837875}

- generation: 470
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9504597177775332, inter_leg: 1.0411201137719004, stance_knee: 0.9626318362878653, swing_knee: 1.087636714887697, stance_ankle: 1.0205976673223927, swing_ankle: 0.8918333357682173, hip_adduction: 1.0441654970766192}
    pd_gains:
      upper_body: {kp: 36.78116436452484, kd: 1.1080317039548062}
      inter_leg: {kp: 28.116888509139738, kd: 0.2932990910600042}
      stance_knee: {kp: 39.60476875755045, kd: 1.1045349151886499}
      swing_knee: {kp: 2.569195941061259, kd: 0.051217821045470686}
      stance_ankle: {kp: 34.33268969436686, kd: 0.45089003487224383}
      swing_ankle: {kp: 6.698195442332784, kd: 0.3525525489085389}
      hip_adduction: {kp: 15.675219260081706, kd: 1.1510530324558188}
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
      upper_body: {phi_b: 0.1427294032177415, phi_a_st: 0.09218367886567885, dphi_b: -0.1750600527719921, dphi_k_st: 0.13611124815063924, dphi_k_sw: 0.07863085361570378, dphi_a_st: 0.010969499295706413, bias: -0.2466190775376739}
      inter_leg: {phi_t_st: 0.22143978245775342, phi_il: -0.06702326208473054, phi_k_st: 0.0690256090513703, phi_k_sw: -0.12093970667124926, phi_a_st: 0.13863315430310977, dphi_il: -0.39704068802334247, bias: 0.7794056837585448}
      stance_knee: {phi_k_st: -0.06185433423196486, dphi_k_st: -0.03930613012118877, bias: 0.0790196893776431}
      swing_knee: {phi_k_sw: 0.15185332903854568, dphi_k_sw: 0.0026913348263048276, bias: -0.17258500973749136}
      stance_ankle: {phi_b: 0.10934501846176801, phi_k_st: -0.0001685630979003554, phi_a_st: 0.13753731609416506, phi_a_sw: 0.14255929103084428, dphi_t_st: 0.05510775065816711, dphi_il: 0.09322849331567594, dphi_k_st: -0.1010800820003017, dphi_a_st: 0.04781065744634208, dphi_a_sw: 0.016380098393160545, bias: -0.3760818174490428}
      swing_ankle: {phi_a_sw: -0.0259094845430374, dphi_a_sw: 0.16946321758346417, bias: 0.05692005972495193}
      hip_adduction: {phi_a_st: 0.07696485465236351, dphi_a_st: 0.01836385128576619, phi_roll: 0.007235791601984036, phi_yaw: -0.0857407694438155, phi_add: 0.12274699459666762, dphi_roll: 0.39129011600409824, dphi_yaw: 0.08458889809899052, dphi_add: 0.02320665038075988, bias: 0.19245786886997826}

- generation: 471
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461072216120545, inter_leg: 1.022801328560566, stance_knee: 0.9724757768381666, swing_knee: 1.1017254491908541, stance_ankle: 1.0004894647717413, swing_ankle: 0.9121097832731699, hip_adduction: 1.0638593492047455}
    pd_gains:
      upper_body: {kp: 36.75960269685698, kd: 1.0899761917710462}
      inter_leg: {kp: 28.118789473166625, kd: 0.37211721763160155}
      stance_knee: {kp: 39.620330344659045, kd: 1.10859913350488}
      swing_knee: {kp: 2.5094210892215685, kd: 0.04653751452238513}
      stance_ankle: {kp: 34.33044338117092, kd: 0.4504901903622705}
      swing_ankle: {kp: 6.72001271420743, kd: 0.3488622490373962}
      hip_adduction: {kp: 15.622849985932207, kd: 1.1501936246993403}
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
      upper_body: {phi_b: 0.13231417001879248, phi_a_st: 0.09094213473105738, dphi_b: -0.1979903372059578, dphi_k_st: 0.14021367901377502, dphi_k_sw: 0.06733234512621634, dphi_a_st: 0.03438629026511016, bias: -0.2705495838307467}
      inter_leg: {phi_t_st: 0.21303104393795838, phi_il: -0.0736778969802072, phi_k_st: 0.0739990241245886, phi_k_sw: -0.1185071848090416, phi_a_st: 0.13878220340643205, dphi_il: -0.42354923749486373, bias: 0.8060265072627516}
      stance_knee: {phi_k_st: -0.09227375848549975, dphi_k_st: -0.02342550065038042, bias: 0.09603082122672821}
      swing_knee: {phi_k_sw: 0.12865126150413111, dphi_k_sw: -0.0032927235098676243, bias: -0.19740002974565238}
      stance_ankle: {phi_b: 0.09992657610343285, phi_k_st: -0.01265089603117476, phi_a_st: 0.15280919586452585, phi_a_sw: 0.13040657558508645, dphi_t_st: 0.049816988422167724, dphi_il: 0.09479412062521556, dphi_k_st: -0.10040970016567065, dphi_a_st: 0.022449339020213073, dphi_a_sw: 0.043165998825528955, bias: -0.37680233967925675}
      swing_ankle: {phi_a_sw: -0.051743584928271184, dphi_a_sw: 0.19158429745485384, bias: 0.020134016744581287}
      hip_adduction: {phi_a_st: 0.07098787803833147, dphi_a_st: 0.031553093343470666, phi_roll: 0.018639149390796438, phi_yaw: -0.09093643641695619, phi_add: 0.15255186609257926, dphi_roll: 0.38223972730823225, dphi_yaw: 0.15367194392452185, dphi_add: 0.02318786755717874, bias: 0.20001352421807997}

- generation: 472
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9637741865616223, inter_leg: 0.9956015241190954, stance_knee: 1.0470842973571821, swing_knee: 1.0500906300505544, stance_ankle: 1.0151658208205983, swing_ankle: 0.9169806816482029, hip_adduction: 1.0385703039629073}
    pd_gains:
      upper_body: {kp: 36.76149033499688, kd: 1.0907630387031138}
      inter_leg: {kp: 28.133977224165605, kd: 0.33410075557673014}
      stance_knee: {kp: 39.597809917247126, kd: 1.0725495636782405}
      swing_knee: {kp: 2.4985669412861373, kd: 0.042762768294123746}
      stance_ankle: {kp: 34.339268417205226, kd: 0.4651871280788572}
      swing_ankle: {kp: 6.714426441823083, kd: 0.3902460885680213}
      hip_adduction: {kp: 15.587884105964866, kd: 1.1475343234670068}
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
      upper_body: {phi_b: 0.14242019901269679, phi_a_st: 0.08109610881793747, dphi_b: -0.1985322458224922, dphi_k_st: 0.12576409290515, dphi_k_sw: 0.0752547517891679, dphi_a_st: 0.03755739006118986, bias: -0.26533443715379756}
      inter_leg: {phi_t_st: 0.22288303685181132, phi_il: -0.07011697760349071, phi_k_st: 0.06865312558452727, phi_k_sw: -0.10754087830093254, phi_a_st: 0.13967892120056424, dphi_il: -0.40584911871778456, bias: 0.7774280343615765}
      stance_knee: {phi_k_st: -0.08573035027134887, dphi_k_st: -0.03732744700933849, bias: 0.06767438262416958}
      swing_knee: {phi_k_sw: 0.12798354564171194, dphi_k_sw: 0.019987582061954546, bias: -0.17527146323323278}
      stance_ankle: {phi_b: 0.09201566270670677, phi_k_st: -0.006262523926750332, phi_a_st: 0.1564540496234412, phi_a_sw: 0.10935480112599752, dphi_t_st: 0.06198014584438727, dphi_il: 0.08681333635954365, dphi_k_st: -0.11850354632902642, dphi_a_st: 0.0320772406447809, dphi_a_sw: 0.024562953338353927, bias: -0.38633693329379765}
      swing_ankle: {phi_a_sw: 0.0220856274787777, dphi_a_sw: 0.16349628357621998, bias: 0.0355790009440752}
      hip_adduction: {phi_a_st: 0.07948017383493472, dphi_a_st: 0.017737595967401758, phi_roll: 0.01872600433384377, phi_yaw: -0.09825153974283374, phi_add: 0.10195160835600431, dphi_roll: 0.371761656714262, dphi_yaw: 0.10413824916244625, dphi_add: 0.0347391990127833, bias: 0.16240819773139195}

- generation: 473
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9522192146677052, inter_leg: 1.0164965513047621, stance_knee: 0.984548541452187, swing_knee: 1.1029948739224555, stance_ankle: 1.0024123050170506, swing_ankle: 0.9313417470503721, hip_adduction: 1.0535597180528933}
    pd_gains:
      upper_body: {kp: 36.78063335340233, kd: 1.0923716222851887}
      inter_leg: {kp: 28.1374834494812, kd: 0.33088667885913786}
      stance_knee: {kp: 39.61210510504368, kd: 1.1054323386501381}
      swing_knee: {kp: 2.539304427534713, kd: 0.03423999173614524}
      stance_ankle: {kp: 34.30846035002086, kd: 0.4524749847523126}
      swing_ankle: {kp: 6.676587206777191, kd: 0.35988975503865694}
      hip_adduction: {kp: 15.60003137620811, kd: 1.1540431441267385}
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
      upper_body: {phi_b: 0.13272902052446434, phi_a_st: 0.09555040675261878, dphi_b: -0.18722456454529326, dphi_k_st: 0.1312509099545672, dphi_k_sw: 0.08707307454416391, dphi_a_st: 0.02996121268587047, bias: -0.27767211989340274}
      inter_leg: {phi_t_st: 0.2108535503101826, phi_il: -0.0510122456584601, phi_k_st: 0.08564057942779092, phi_k_sw: -0.11942031732743508, phi_a_st: 0.1343277191325789, dphi_il: -0.42194737586264003, bias: 0.7608894738366199}
      stance_knee: {phi_k_st: -0.046215013875308214, dphi_k_st: -0.005480031052716148, bias: 0.04447927108015635}
      swing_knee: {phi_k_sw: 0.14203207964098558, dphi_k_sw: 0.007613455839244594, bias: -0.1690126806278448}
      stance_ankle: {phi_b: 0.09807135964400104, phi_k_st: -0.006291279037937886, phi_a_st: 0.15185610070256875, phi_a_sw: 0.13615806043153256, dphi_t_st: 0.05061051611614167, dphi_il: 0.09241558372588654, dphi_k_st: -0.07212531563936135, dphi_a_st: 0.030238379821782888, dphi_a_sw: 0.02417074098136543, bias: -0.3926780013372203}
      swing_ankle: {phi_a_sw: -0.02796506560676003, dphi_a_sw: 0.20086395507418692, bias: 0.01474921927816991}
      hip_adduction: {phi_a_st: 0.05958318404098301, dphi_a_st: 0.00737416995204505, phi_roll: 0.02114097669784316, phi_yaw: -0.07731390784721284, phi_add: 0.13132046447045223, dphi_roll: 0.38608420121191206, dphi_yaw: 0.1242874286136736, dphi_add: 0.02249494102905531, bias: 0.19425252368389986}

- generation: 474
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9552147459017131, inter_leg: 0.9908043020109834, stance_knee: 1.0623544547275225, swing_knee: 1.083105487527378, stance_ankle: 1.0151658208205983, swing_ankle: 0.9061211327853947, hip_adduction: 1.049939548196658}
    pd_gains:
      upper_body: {kp: 36.7701735955584, kd: 1.0884257738692926}
      inter_leg: {kp: 28.133977224165605, kd: 0.22575248547533305}
      stance_knee: {kp: 39.60873323552662, kd: 1.112838506536353}
      swing_knee: {kp: 2.5727050172684613, kd: 0.05350806217268114}
      stance_ankle: {kp: 34.339268417205226, kd: 0.45837728303081166}
      swing_ankle: {kp: 6.6920775781299335, kd: 0.3622246215744085}
      hip_adduction: {kp: 15.600853637912705, kd: 1.1586447820845525}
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
      upper_body: {phi_b: 0.1289995073340284, phi_a_st: 0.08109610881793747, dphi_b: -0.178791327346284, dphi_k_st: 0.11221719257974286, dphi_k_sw: 0.0752547517891679, dphi_a_st: 0.03755739006118986, bias: -0.26533443715379756}
      inter_leg: {phi_t_st: 0.21840438732018236, phi_il: -0.07011697760349071, phi_k_st: 0.06865312558452727, phi_k_sw: -0.11520589316644897, phi_a_st: 0.13967892120056424, dphi_il: -0.40584911871778456, bias: 0.7774280343615765}
      stance_knee: {phi_k_st: -0.03467128726714125, dphi_k_st: 0.00979646535030149, bias: 0.03663110472536352}
      swing_knee: {phi_k_sw: 0.14190208594059986, dphi_k_sw: 0.01713286937683517, bias: -0.18719814568708817}
      stance_ankle: {phi_b: 0.09201566270670677, phi_k_st: -0.0007374546015385553, phi_a_st: 0.1540464342281795, phi_a_sw: 0.14146893985321313, dphi_t_st: 0.05514108551724489, dphi_il: 0.08681333635954365, dphi_k_st: -0.10391573827217788, dphi_a_st: 0.04685297106928696, dphi_a_sw: 0.027082595747586796, bias: -0.39043643478946183}
      swing_ankle: {phi_a_sw: 0.0220856274787777, dphi_a_sw: 0.17609308662101478, bias: 0.04028576664736184}
      hip_adduction: {phi_a_st: 0.05715966447195362, dphi_a_st: 0.017737595967401758, phi_roll: 0.011707219571067247, phi_yaw: -0.0773679329516195, phi_add: 0.15207263397505652, dphi_roll: 0.371761656714262, dphi_yaw: 0.07844997041945538, dphi_add: 0.0347391990127833, bias: 0.15105711854579756}

- generation: 475
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9387614576652088, inter_leg: 0.9940657556766058, stance_knee: 1.058092319556454, swing_knee: 1.0487397374066285, stance_ankle: 0.9915536347093435, swing_ankle: 0.8950712570444086, hip_adduction: 1.0327264419251312}
    pd_gains:
      upper_body: {kp: 36.78143251337883, kd: 1.0938884721252686}
      inter_leg: {kp: 28.134405212261388, kd: 0.32315874866311345}
      stance_knee: {kp: 39.60692508265016, kd: 1.0997578132579393}
      swing_knee: {kp: 2.503480101275476, kd: 0.0660763813484689}
      stance_ankle: {kp: 34.3375557821984, kd: 0.4870702983461354}
      swing_ankle: {kp: 6.6732060941908395, kd: 0.36129259913598355}
      hip_adduction: {kp: 15.68339590357748, kd: 1.1347734982924669}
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
      upper_body: {phi_b: 0.1416775609416236, phi_a_st: 0.11831066030826143, dphi_b: -0.19177314404057302, dphi_k_st: 0.12292208152666861, dphi_k_sw: 0.06173666649294853, dphi_a_st: 0.020476509788980954, bias: -0.27258921670262715}
      inter_leg: {phi_t_st: 0.22035793677353716, phi_il: -0.06481811752791294, phi_k_st: 0.061762235184824876, phi_k_sw: -0.10129497681290411, phi_a_st: 0.13466959902734468, dphi_il: -0.40830532285344184, bias: 0.7941517706920758}
      stance_knee: {phi_k_st: -0.05658607466878918, dphi_k_st: -0.035744880615691296, bias: 0.06303167360166259}
      swing_knee: {phi_k_sw: 0.1173166313722876, dphi_k_sw: 0.03574780462497335, bias: -0.18796838220109527}
      stance_ankle: {phi_b: 0.0972333779496335, phi_k_st: -0.016188230919800563, phi_a_st: 0.15238992941416427, phi_a_sw: 0.1321587925067907, dphi_t_st: 0.048426558864920255, dphi_il: 0.09054337502936942, dphi_k_st: -0.06602025520860512, dphi_a_st: 0.02701681524246219, dphi_a_sw: 0.036882691916117885, bias: -0.37407373001260297}
      swing_ankle: {phi_a_sw: 0.02245276424860802, dphi_a_sw: 0.1739658517834397, bias: 0.02191224391314011}
      hip_adduction: {phi_a_st: 0.04259394242667028, dphi_a_st: -0.0020499276977944117, phi_roll: 0.03296531285834184, phi_yaw: -0.10695317330855961, phi_add: 0.12172759438947443, dphi_roll: 0.36893526394872356, dphi_yaw: 0.10904940630193141, dphi_add: 0.012968332962220403, bias: 0.16155697972454272}

- generation: 476
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942377327515565, inter_leg: 0.9921055391915584, stance_knee: 1.0489717352122945, swing_knee: 1.0490162800587794, stance_ankle: 0.9976728534212777, swing_ankle: 0.8767286752700957, hip_adduction: 1.0249299084650791}
    pd_gains:
      upper_body: {kp: 36.774537919589264, kd: 1.090422731368044}
      inter_leg: {kp: 28.14079943743957, kd: 0.32080279629631264}
      stance_knee: {kp: 39.607611307428144, kd: 1.1026087803030864}
      swing_knee: {kp: 2.509003342039631, kd: 0.07023863822498856}
      stance_ankle: {kp: 34.333491850294635, kd: 0.4613820742400508}
      swing_ankle: {kp: 6.672651681635637, kd: 0.36845850574120664}
      hip_adduction: {kp: 15.687075510199444, kd: 1.1319367209016375}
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
      upper_body: {phi_b: 0.14321738489411334, phi_a_st: 0.08273419954443981, dphi_b: -0.16704811050930207, dphi_k_st: 0.12203534074486384, dphi_k_sw: 0.05739135417971643, dphi_a_st: 0.02835098117937573, bias: -0.2725934195908279}
      inter_leg: {phi_t_st: 0.2128451841740485, phi_il: -0.06606239487429054, phi_k_st: 0.06516703891357477, phi_k_sw: -0.10864855756058585, phi_a_st: 0.13196161820445423, dphi_il: -0.41209857089996016, bias: 0.7918640364710668}
      stance_knee: {phi_k_st: -0.06074273254092612, dphi_k_st: -0.03753429499178637, bias: 0.05929112221291918}
      swing_knee: {phi_k_sw: 0.11851763002102401, dphi_k_sw: 0.028241235112682214, bias: -0.19507117539950836}
      stance_ankle: {phi_b: 0.11597390088426773, phi_k_st: -0.01567765392614174, phi_a_st: 0.17019443656278144, phi_a_sw: 0.14725032543117847, dphi_t_st: 0.05434362176094208, dphi_il: 0.09766263824203826, dphi_k_st: -0.061791948848315015, dphi_a_st: 0.023421287296238325, dphi_a_sw: 0.03919793185470389, bias: -0.3696334059832972}
      swing_ankle: {phi_a_sw: 0.023221468607952482, dphi_a_sw: 0.17100771797558362, bias: 0.02524689084757017}
      hip_adduction: {phi_a_st: 0.04696844863163876, dphi_a_st: -0.01239325806259281, phi_roll: 0.0029509645677022562, phi_yaw: -0.06902251508931058, phi_add: 0.14851414640161137, dphi_roll: 0.37503290418774976, dphi_yaw: 0.12918887814023042, dphi_add: 0.015734133806333334, bias: 0.16604471896516548}

- generation: 477
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393475058086049, inter_leg: 1.0403479433409548, stance_knee: 1.0574142883912188, swing_knee: 1.0395937570516345, stance_ankle: 1.0220986545021855, swing_ankle: 0.905920600929304, hip_adduction: 1.0409139087970087}
    pd_gains:
      upper_body: {kp: 36.76693250330675, kd: 1.0815905536324508}
      inter_leg: {kp: 28.104962460999857, kd: 0.27149239816419696}
      stance_knee: {kp: 39.60312819827173, kd: 1.1169969580765153}
      swing_knee: {kp: 2.570258262670447, kd: 0.0520612616356302}
      stance_ankle: {kp: 34.31028356520556, kd: 0.4583682790266816}
      swing_ankle: {kp: 6.694523605022312, kd: 0.35426020591896795}
      hip_adduction: {kp: 15.604893992975592, kd: 1.1596253096226479}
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
      upper_body: {phi_b: 0.13465058854395998, phi_a_st: 0.09605820441262103, dphi_b: -0.1888765446821552, dphi_k_st: 0.12935783757482852, dphi_k_sw: 0.05497294163468095, dphi_a_st: 0.01755907552224629, bias: -0.2546205613930872}
      inter_leg: {phi_t_st: 0.2194505860561618, phi_il: -0.057044392455048595, phi_k_st: 0.06301266510691643, phi_k_sw: -0.13493129099736623, phi_a_st: 0.12641042791755341, dphi_il: -0.4364130799305179, bias: 0.7754338105572849}
      stance_knee: {phi_k_st: -0.04593840495614069, dphi_k_st: 0.013042686715726, bias: 0.03931712606469458}
      swing_knee: {phi_k_sw: 0.10324502463001703, dphi_k_sw: 0.02002736499298135, bias: -0.188230834857271}
      stance_ankle: {phi_b: 0.1000050032263028, phi_k_st: 0.018237124934285247, phi_a_st: 0.16140651129548078, phi_a_sw: 0.1277482154405644, dphi_t_st: 0.050069590806770654, dphi_il: 0.08784721882849372, dphi_k_st: -0.13817638315733466, dphi_a_st: 0.0425057618305993, dphi_a_sw: 0.035427216320418856, bias: -0.4042115602810128}
      swing_ankle: {phi_a_sw: 0.023724816923409428, dphi_a_sw: 0.1740502155132724, bias: 0.03781646333965207}
      hip_adduction: {phi_a_st: 0.05225548147024139, dphi_a_st: 0.0025668787235423986, phi_roll: 0.02785471159978935, phi_yaw: -0.0827831782645593, phi_add: 0.13194833716400295, dphi_roll: 0.3664442031937134, dphi_yaw: 0.07234064542254169, dphi_add: 0.039777013674436916, bias: 0.16468568037463321}

- generation: 478
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9516493458740555, inter_leg: 1.0425469053964531, stance_knee: 1.0496426247768271, swing_knee: 1.0490245093882042, stance_ankle: 0.9879822719417736, swing_ankle: 0.9067135021426107, hip_adduction: 1.0424650234677673}
    pd_gains:
      upper_body: {kp: 36.80251571860537, kd: 1.0949200297341184}
      inter_leg: {kp: 28.12835778625177, kd: 0.3135280159485502}
      stance_knee: {kp: 39.59188876111045, kd: 1.1107194622432748}
      swing_knee: {kp: 2.543325813390916, kd: 0.0578444195026576}
      stance_ankle: {kp: 34.33126594998172, kd: 0.46768349174459056}
      swing_ankle: {kp: 6.691301188027607, kd: 0.39840923195100775}
      hip_adduction: {kp: 15.592955874365925, kd: 1.1812327020819289}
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
      upper_body: {phi_b: 0.14804917167759893, phi_a_st: 0.08123911421549394, dphi_b: -0.1595018513543278, dphi_k_st: 0.12448713169005242, dphi_k_sw: 0.06401190642259748, dphi_a_st: 0.03334936684471084, bias: -0.261650660256826}
      inter_leg: {phi_t_st: 0.23854892038585016, phi_il: -0.08138367489467288, phi_k_st: 0.0665342712101704, phi_k_sw: -0.12882526400688538, phi_a_st: 0.09116565751789438, dphi_il: -0.41027200364298255, bias: 0.7925148084239344}
      stance_knee: {phi_k_st: -0.03823976609440766, dphi_k_st: -0.0024940042017720654, bias: 0.06635972063007141}
      swing_knee: {phi_k_sw: 0.11165314198707534, dphi_k_sw: 0.004929399294993616, bias: -0.1767376446914498}
      stance_ankle: {phi_b: 0.10589261387042166, phi_k_st: -0.003969407466968746, phi_a_st: 0.15157468051613673, phi_a_sw: 0.13892897670070758, dphi_t_st: 0.04351766097909498, dphi_il: 0.08366292169214955, dphi_k_st: -0.11667150615291481, dphi_a_st: 0.037038557360986074, dphi_a_sw: 0.030850609598788215, bias: -0.38445457154877866}
      swing_ankle: {phi_a_sw: 0.009628321810017472, dphi_a_sw: 0.1810827774939789, bias: 0.03292447066198577}
      hip_adduction: {phi_a_st: 0.05909832866640794, dphi_a_st: 0.019417471025691847, phi_roll: 0.0008321237398696976, phi_yaw: -0.06227711795464693, phi_add: 0.10741545697735087, dphi_roll: 0.3827324444477063, dphi_yaw: 0.1159981582429407, dphi_add: 0.03969079843397077, bias: 0.15758304433226145}

- generation: 479
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9141440298841838, inter_leg: 0.9850470070759555, stance_knee: 1.0517373332626698, swing_knee: 1.1043951909055556, stance_ankle: 0.9963257703864571, swing_ankle: 0.9024193059065967, hip_adduction: 1.0369873303212054}
    pd_gains:
      upper_body: {kp: 36.76683948135189, kd: 1.0841175246760801}
      inter_leg: {kp: 28.134349528764222, kd: 0.3706769048892266}
      stance_knee: {kp: 39.595252674920125, kd: 1.1080344394631745}
      swing_knee: {kp: 2.5102608565360125, kd: 0.04976864467515319}
      stance_ankle: {kp: 34.31245073283208, kd: 0.4744442108130437}
      swing_ankle: {kp: 6.675775523763784, kd: 0.40596761759597827}
      hip_adduction: {kp: 15.58754598828104, kd: 1.134974881533157}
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
      upper_body: {phi_b: 0.13198576085398775, phi_a_st: 0.11621951801888497, dphi_b: -0.18355956621683564, dphi_k_st: 0.12813154946663957, dphi_k_sw: 0.07844777736816262, dphi_a_st: 0.03545318483141216, bias: -0.2727828431300083}
      inter_leg: {phi_t_st: 0.2281896988253351, phi_il: -0.07254778578044618, phi_k_st: 0.07331508020137768, phi_k_sw: -0.10281432491332629, phi_a_st: 0.11261747964489736, dphi_il: -0.390441482779415, bias: 0.771325990959674}
      stance_knee: {phi_k_st: -0.04241283652284799, dphi_k_st: -0.02855734232901231, bias: 0.03738839185161765}
      swing_knee: {phi_k_sw: 0.10888318719579562, dphi_k_sw: 0.03853855388317502, bias: -0.1808815617819577}
      stance_ankle: {phi_b: 0.09708994146904629, phi_k_st: -0.018330210624736637, phi_a_st: 0.1598228028557703, phi_a_sw: 0.13030419860103865, dphi_t_st: 0.05669207478128584, dphi_il: 0.08899235469206142, dphi_k_st: -0.06418816017564492, dphi_a_st: 0.03384871402610676, dphi_a_sw: 0.03038436381170695, bias: -0.3660104776804702}
      swing_ankle: {phi_a_sw: 0.023440711363980682, dphi_a_sw: 0.16954869211757792, bias: 0.035278982249764064}
      hip_adduction: {phi_a_st: 0.06692358664782626, dphi_a_st: 0.0011940205459044398, phi_roll: 0.035277235343230656, phi_yaw: -0.057582245011156656, phi_add: 0.14817280733500915, dphi_roll: 0.3891755125462458, dphi_yaw: 0.10973560404303272, dphi_add: 0.01131140062841633, bias: 0.16593667442027096}

- generation: 480
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9316483106001523, inter_leg: 1.0368049761090548, stance_knee: 1.0616566364982736, swing_knee: 1.0281244953182682, stance_ankle: 1.0126325473097824, swing_ankle: 0.8986705849512858, hip_adduction: 1.033459152097281}
    pd_gains:
      upper_body: {kp: 36.77588432140137, kd: 1.0816604116530635}
      inter_leg: {kp: 28.11491139462714, kd: 0.2696632906854166}
      stance_knee: {kp: 39.59116590919353, kd: 1.1288296827712871}
      swing_knee: {kp: 2.56834220787472, kd: 0.051998160183618976}
      stance_ankle: {kp: 34.314156745600656, kd: 0.45830148306188917}
      swing_ankle: {kp: 6.697741115786804, kd: 0.3588888419526185}
      hip_adduction: {kp: 15.598833730429469, kd: 1.1552471953560186}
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
      upper_body: {phi_b: 0.1417473533604737, phi_a_st: 0.1065658362439312, dphi_b: -0.19055245160261172, dphi_k_st: 0.13789943399911908, dphi_k_sw: 0.05779524301388941, dphi_a_st: 0.015706941565515945, bias: -0.25071134608870016}
      inter_leg: {phi_t_st: 0.22178688915066322, phi_il: -0.059997852755498425, phi_k_st: 0.06253272510619935, phi_k_sw: -0.12638829164151033, phi_a_st: 0.11918039174406636, dphi_il: -0.42890579396740786, bias: 0.7759828778305764}
      stance_knee: {phi_k_st: -0.03072754448265486, dphi_k_st: 0.012083748047412435, bias: 0.03207417391409256}
      swing_knee: {phi_k_sw: 0.09620920406323788, dphi_k_sw: 0.016302463967823727, bias: -0.1911385385978319}
      stance_ankle: {phi_b: 0.09564028853779584, phi_k_st: 0.01524674930355706, phi_a_st: 0.16536476731317717, phi_a_sw: 0.12178006930412469, dphi_t_st: 0.05529982500949152, dphi_il: 0.0785942886403105, dphi_k_st: -0.13966123604441552, dphi_a_st: 0.042003819382945215, dphi_a_sw: 0.04670382654479534, bias: -0.41735867017941325}
      swing_ankle: {phi_a_sw: 0.016839949941427318, dphi_a_sw: 0.17501470886475085, bias: 0.02698406192021198}
      hip_adduction: {phi_a_st: 0.0688144946682682, dphi_a_st: 0.004853330240736108, phi_roll: 0.02140749676013951, phi_yaw: -0.06652870920763851, phi_add: 0.129167590427609, dphi_roll: 0.3580727519215395, dphi_yaw: 0.06886286170774596, dphi_add: 0.03602834152623056, bias: 0.16743825432393278}

- generation: 481
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9552068590971345, inter_leg: 1.0041971756567936, stance_knee: 0.9878492236091623, swing_knee: 1.0787944819457738, stance_ankle: 0.9980551521459197, swing_ankle: 0.8910857845976721, hip_adduction: 1.0468105870697528}
    pd_gains:
      upper_body: {kp: 36.761028925028604, kd: 1.0761633280046325}
      inter_leg: {kp: 28.124541768062137, kd: 0.31293084435290064}
      stance_knee: {kp: 39.64252926016503, kd: 1.0974221293848556}
      swing_knee: {kp: 2.550931728665236, kd: 0.0576862496164035}
      stance_ankle: {kp: 34.34249070695714, kd: 0.44833928415500723}
      swing_ankle: {kp: 6.7159220385768, kd: 0.3860412462966923}
      hip_adduction: {kp: 15.575330795493302, kd: 1.1317267965400581}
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
      upper_body: {phi_b: 0.1437590915337865, phi_a_st: 0.08506832707340936, dphi_b: -0.17400295535312582, dphi_k_st: 0.15482047611270108, dphi_k_sw: 0.07848781153282669, dphi_a_st: 0.017749478351314994, bias: -0.24953047975794843}
      inter_leg: {phi_t_st: 0.22045925677494677, phi_il: -0.07878799452069367, phi_k_st: 0.071554034786561, phi_k_sw: -0.10680667407990113, phi_a_st: 0.11158028361056983, dphi_il: -0.38046284232242245, bias: 0.7822240075673847}
      stance_knee: {phi_k_st: -0.05143699530744368, dphi_k_st: -0.014968555276689156, bias: 0.06729259681624285}
      swing_knee: {phi_k_sw: 0.13373496073247845, dphi_k_sw: -0.014937045143635648, bias: -0.1888779384588529}
      stance_ankle: {phi_b: 0.11168212519314061, phi_k_st: -0.005056755962053013, phi_a_st: 0.13809737825636362, phi_a_sw: 0.14612941310564934, dphi_t_st: 0.05041331514667523, dphi_il: 0.10495333395404961, dphi_k_st: -0.08232524979707934, dphi_a_st: 0.03880913786877297, dphi_a_sw: 0.030687936675271935, bias: -0.38016607915041256}
      swing_ankle: {phi_a_sw: 0.016509374268983773, dphi_a_sw: 0.16551774745801032, bias: 0.021151445187107414}
      hip_adduction: {phi_a_st: 0.06856129158689699, dphi_a_st: 0.039002955963380326, phi_roll: 0.0045598518019566315, phi_yaw: -0.09243795426906042, phi_add: 0.10287530964161613, dphi_roll: 0.37197833121988294, dphi_yaw: 0.11592102318996542, dphi_add: 0.026024363175506913, bias: 0.1605493105227733}

- generation: 482
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9470317156668435, inter_leg: 0.9862538214879957, stance_knee: 1.0434630766644557, swing_knee: 1.1184471174193769, stance_ankle: 1.0045598770918163, swing_ankle: 0.9014707573623968, hip_adduction: 1.05491068946282}
    pd_gains:
      upper_body: {kp: 36.75821733606867, kd: 1.0934040279785262}
      inter_leg: {kp: 28.133746679240087, kd: 0.3487472779131263}
      stance_knee: {kp: 39.62659835816569, kd: 1.0993330679553268}
      swing_knee: {kp: 2.503167230802664, kd: 0.04100253099068357}
      stance_ankle: {kp: 34.34187162877482, kd: 0.48606448860160484}
      swing_ankle: {kp: 6.691823944010662, kd: 0.37728496139922363}
      hip_adduction: {kp: 15.56512831909128, kd: 1.1312135777065102}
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
      upper_body: {phi_b: 0.12252273110453428, phi_a_st: 0.08158678342636166, dphi_b: -0.17834557353503605, dphi_k_st: 0.16178020830398754, dphi_k_sw: 0.05988047304842102, dphi_a_st: 0.014076259890694356, bias: -0.2793772917399366}
      inter_leg: {phi_t_st: 0.23690366136564311, phi_il: -0.06418887117102827, phi_k_st: 0.08896311861970778, phi_k_sw: -0.09618038275420944, phi_a_st: 0.1210562799673363, dphi_il: -0.3916609965368771, bias: 0.7655307900528044}
      stance_knee: {phi_k_st: -0.016933768098501598, dphi_k_st: 0.010450110856338282, bias: 0.029188687121390475}
      swing_knee: {phi_k_sw: 0.08936549157892167, dphi_k_sw: 0.0015800912811731924, bias: -0.18968495046818146}
      stance_ankle: {phi_b: 0.11305910453390255, phi_k_st: -0.011936770461013654, phi_a_st: 0.14553806471007927, phi_a_sw: 0.14328537920409987, dphi_t_st: 0.03656127395411894, dphi_il: 0.09638220835397605, dphi_k_st: -0.04812755743069233, dphi_a_st: 0.03757619403701908, dphi_a_sw: 0.031892096247017034, bias: -0.3772635315945069}
      swing_ankle: {phi_a_sw: 0.04066956699852975, dphi_a_sw: 0.19764882740629913, bias: 0.02961546203356237}
      hip_adduction: {phi_a_st: 0.0592999231911608, dphi_a_st: 0.0022335773180434974, phi_roll: 0.015076592976410407, phi_yaw: -0.07053262144604396, phi_add: 0.08634456589084626, dphi_roll: 0.36101830456473055, dphi_yaw: 0.14392936350194913, dphi_add: 0.03951885170957357, bias: 0.1709123348256362}

- generation: 483
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9575355285563221, inter_leg: 0.9885745177486404, stance_knee: 1.0397455271988574, swing_knee: 1.1115939167568578, stance_ankle: 0.9938351063097342, swing_ankle: 0.8976713114333579, hip_adduction: 1.0657856370295133}
    pd_gains:
      upper_body: {kp: 36.751480008578866, kd: 1.1069837131455342}
      inter_leg: {kp: 28.138356943339318, kd: 0.3502516733746975}
      stance_knee: {kp: 39.621457061350235, kd: 1.0928380924800685}
      swing_knee: {kp: 2.5050111640332307, kd: 0.03958644915533374}
      stance_ankle: {kp: 34.331727107118695, kd: 0.48888308796626273}
      swing_ankle: {kp: 6.686434881835482, kd: 0.3774947342119305}
      hip_adduction: {kp: 15.55792854832213, kd: 1.1266744617783868}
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
      upper_body: {phi_b: 0.12154679016512593, phi_a_st: 0.07720116438722814, dphi_b: -0.17939636162576095, dphi_k_st: 0.1682315295149959, dphi_k_sw: 0.05977047655338905, dphi_a_st: 0.02210483794951657, bias: -0.2871376663013948}
      inter_leg: {phi_t_st: 0.22658991090460034, phi_il: -0.0603279709245126, phi_k_st: 0.08445508198849058, phi_k_sw: -0.10318518847257324, phi_a_st: 0.12685521204665887, dphi_il: -0.3961476005250051, bias: 0.765343555620589}
      stance_knee: {phi_k_st: -0.018404409292802855, dphi_k_st: 0.011378967487466547, bias: 0.0316847878058719}
      swing_knee: {phi_k_sw: 0.0990250941062705, dphi_k_sw: 0.0011130166180302373, bias: -0.18814885905690418}
      stance_ankle: {phi_b: 0.1070557365499928, phi_k_st: 0.00016558766076010638, phi_a_st: 0.15801060093515545, phi_a_sw: 0.15285948249391834, dphi_t_st: 0.05671340240469548, dphi_il: 0.09909808326741011, dphi_k_st: -0.057251904132689206, dphi_a_st: 0.03242366797472895, dphi_a_sw: 0.03325867162769797, bias: -0.38544569943233453}
      swing_ankle: {phi_a_sw: 0.042867884232368945, dphi_a_sw: 0.19315555323691114, bias: 0.025401519727091877}
      hip_adduction: {phi_a_st: 0.05226447173292058, dphi_a_st: -0.0063197292378737125, phi_roll: 0.009290568458589058, phi_yaw: -0.07613423010077562, phi_add: 0.08579419692444315, dphi_roll: 0.37343317899987477, dphi_yaw: 0.14455909433153183, dphi_add: 0.022989157241147206, bias: 0.16138882568758334}

- generation: 484
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9510451217255618, inter_leg: 0.9886755830684181, stance_knee: 1.0424870886340951, swing_knee: 1.106313741683825, stance_ankle: 0.9876143301816042, swing_ankle: 0.8988423314750393, hip_adduction: 1.0650710930714822}
    pd_gains:
      upper_body: {kp: 36.751924663275446, kd: 1.1003323834508294}
      inter_leg: {kp: 28.12949671147143, kd: 0.34327142230964636}
      stance_knee: {kp: 39.62847849222202, kd: 1.0992021561821892}
      swing_knee: {kp: 2.5000500869989364, kd: 0.04209385104900101}
      stance_ankle: {kp: 34.34080534723244, kd: 0.4823057551424608}
      swing_ankle: {kp: 6.684012557426662, kd: 0.37062703224119353}
      hip_adduction: {kp: 15.563174321171797, kd: 1.1213870307701927}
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
      upper_body: {phi_b: 0.12485669145926435, phi_a_st: 0.07585587630499695, dphi_b: -0.17392907426546758, dphi_k_st: 0.16823824196655346, dphi_k_sw: 0.06011708453148957, dphi_a_st: 0.021964852097859, bias: -0.29056055649943724}
      inter_leg: {phi_t_st: 0.22573536358927257, phi_il: -0.06910154362386949, phi_k_st: 0.08354627313784271, phi_k_sw: -0.09274566481816833, phi_a_st: 0.1253958373362371, dphi_il: -0.39889551320216127, bias: 0.774501372151887}
      stance_knee: {phi_k_st: -0.026454612848145147, dphi_k_st: 0.011237198115507534, bias: 0.03772457450357957}
      swing_knee: {phi_k_sw: 0.10298139244037519, dphi_k_sw: 0.007029495595854295, bias: -0.18219902329027785}
      stance_ankle: {phi_b: 0.10469184484070555, phi_k_st: 0.006450187198323446, phi_a_st: 0.1605625377013561, phi_a_sw: 0.1606906084838238, dphi_t_st: 0.05917795063029135, dphi_il: 0.10344419377985191, dphi_k_st: -0.05553678802294131, dphi_a_st: 0.030312447852999126, dphi_a_sw: 0.033052657866878804, bias: -0.3877915447554236}
      swing_ankle: {phi_a_sw: 0.04446179935875487, dphi_a_sw: 0.19141743587866653, bias: 0.03145418285141338}
      hip_adduction: {phi_a_st: 0.05392823154352242, dphi_a_st: -0.0075411559734572834, phi_roll: 0.005541339439368178, phi_yaw: -0.0792680722694427, phi_add: 0.08686448555644748, dphi_roll: 0.3780827885669726, dphi_yaw: 0.14647846590514085, dphi_add: 0.02681871945267795, bias: 0.1634085594873613}

- generation: 485
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9737021668696733, inter_leg: 0.9892396205183285, stance_knee: 1.0551936256505827, swing_knee: 1.1036772803659203, stance_ankle: 0.976144153474911, swing_ankle: 0.8587209265278899, hip_adduction: 1.0498033387607089}
    pd_gains:
      upper_body: {kp: 36.76199550191072, kd: 1.0857447306928525}
      inter_leg: {kp: 28.137693875086395, kd: 0.24083552371172454}
      stance_knee: {kp: 39.61753422263424, kd: 1.0913422639989216}
      swing_knee: {kp: 2.513462840112061, kd: 0.05600497783767078}
      stance_ankle: {kp: 34.32896217294916, kd: 0.4647713554015954}
      swing_ankle: {kp: 6.672935370538469, kd: 0.3854625706752047}
      hip_adduction: {kp: 15.593449514945481, kd: 1.1312198695730555}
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
      upper_body: {phi_b: 0.15278454105193015, phi_a_st: 0.09131273103501258, dphi_b: -0.18008506313315142, dphi_k_st: 0.13026592941906887, dphi_k_sw: 0.07209792415879247, dphi_a_st: 0.030651369796277122, bias: -0.25253842755031186}
      inter_leg: {phi_t_st: 0.23419945036303427, phi_il: -0.03701720647008149, phi_k_st: 0.06594637493666523, phi_k_sw: -0.10560308235221448, phi_a_st: 0.13305111068429232, dphi_il: -0.3839010050464408, bias: 0.7693971425599153}
      stance_knee: {phi_k_st: -0.05480770240907519, dphi_k_st: -0.025409699749641648, bias: 0.050297292836990415}
      swing_knee: {phi_k_sw: 0.10117040172020335, dphi_k_sw: -0.010573731121793774, bias: -0.1563078286896325}
      stance_ankle: {phi_b: 0.09906827407433781, phi_k_st: 0.0013290353329384877, phi_a_st: 0.1901604996419181, phi_a_sw: 0.12819433026695312, dphi_t_st: 0.06326050977268101, dphi_il: 0.0815902287813215, dphi_k_st: -0.0994561192434912, dphi_a_st: 0.03937151354853962, dphi_a_sw: 0.03206673199699752, bias: -0.3803910890163969}
      swing_ankle: {phi_a_sw: 0.02418060616099516, dphi_a_sw: 0.14045667581062654, bias: 0.021136638063471106}
      hip_adduction: {phi_a_st: 0.06319328398247964, dphi_a_st: 0.03693014249350875, phi_roll: -0.005544822851663081, phi_yaw: -0.08173106279902027, phi_add: 0.15632847565815455, dphi_roll: 0.37161525186181793, dphi_yaw: 0.11999623411245333, dphi_add: 0.0346523594308844, bias: 0.17598333124845905}

- generation: 486
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9736002412778, inter_leg: 1.0441686878636944, stance_knee: 1.0566988494418008, swing_knee: 1.1049850506933596, stance_ankle: 0.9712430939658488, swing_ankle: 0.8693129786378992, hip_adduction: 1.0473500772620061}
    pd_gains:
      upper_body: {kp: 36.75746137183969, kd: 1.0628016681566994}
      inter_leg: {kp: 28.138973516099636, kd: 0.231772958111055}
      stance_knee: {kp: 39.63141502973602, kd: 1.0876749851136416}
      swing_knee: {kp: 2.566934923335731, kd: 0.05641242312707747}
      stance_ankle: {kp: 34.31564169372783, kd: 0.4665764478949296}
      swing_ankle: {kp: 6.687883292229574, kd: 0.3686716594831745}
      hip_adduction: {kp: 15.668597433813247, kd: 1.1445955485389023}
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
      upper_body: {phi_b: 0.1266587790553537, phi_a_st: 0.08072885987864807, dphi_b: -0.16389273066539323, dphi_k_st: 0.1725805984891307, dphi_k_sw: 0.075729351620011, dphi_a_st: 0.004392589608903633, bias: -0.284652469501031}
      inter_leg: {phi_t_st: 0.21016086373505535, phi_il: -0.09035574341384178, phi_k_st: 0.06811998277711613, phi_k_sw: -0.09749923305760759, phi_a_st: 0.10867704350748109, dphi_il: -0.43942121267675094, bias: 0.764436496015198}
      stance_knee: {phi_k_st: -0.07572021258368239, dphi_k_st: -0.026531387622564427, bias: 0.07834824959894778}
      swing_knee: {phi_k_sw: 0.1501673816088506, dphi_k_sw: 0.04432929047288948, bias: -0.1628625553912458}
      stance_ankle: {phi_b: 0.10021228788469445, phi_k_st: -0.01061763604990922, phi_a_st: 0.12076724470506477, phi_a_sw: 0.12724898487713804, dphi_t_st: 0.06562374954095175, dphi_il: 0.09388094602199348, dphi_k_st: -0.06292052563379995, dphi_a_st: 0.03512627281636185, dphi_a_sw: 0.0274454736677857, bias: -0.37165191080992493}
      swing_ankle: {phi_a_sw: -0.008185761591833639, dphi_a_sw: 0.1768562110637315, bias: 0.04340380020530762}
      hip_adduction: {phi_a_st: 0.061740656888311554, dphi_a_st: 0.018976675092786697, phi_roll: 0.013053190479343934, phi_yaw: -0.0911473928636878, phi_add: 0.08926459792071978, dphi_roll: 0.3966579440186136, dphi_yaw: 0.14152345963102989, dphi_add: 0.01849744320483892, bias: 0.1611910031856213}

- generation: 487
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.968764191217663, inter_leg: 1.0128353692223964, stance_knee: 0.9914674410291717, swing_knee: 1.0662878853900042, stance_ankle: 0.9880029540488264, swing_ankle: 0.8970855620379484, hip_adduction: 1.0435558759086874}
    pd_gains:
      upper_body: {kp: 36.758537953023215, kd: 1.1044332917838975}
      inter_leg: {kp: 28.126827141053788, kd: 0.3205306672609877}
      stance_knee: {kp: 39.624657636687864, kd: 1.1005707388843498}
      swing_knee: {kp: 2.526975864397958, kd: 0.052543159166672807}
      stance_ankle: {kp: 34.344188459357966, kd: 0.4731003251280539}
      swing_ankle: {kp: 6.67314606459342, kd: 0.38941842557911915}
      hip_adduction: {kp: 15.691061188537574, kd: 1.1264130498912948}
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
      upper_body: {phi_b: 0.14619851123288438, phi_a_st: 0.09316061695531136, dphi_b: -0.17959297733371282, dphi_k_st: 0.15224679912277544, dphi_k_sw: 0.09271429474565511, dphi_a_st: 0.0452868846537478, bias: -0.26663031064882103}
      inter_leg: {phi_t_st: 0.22248132408839258, phi_il: -0.056185054211288055, phi_k_st: 0.050088741107893124, phi_k_sw: -0.10368763400262904, phi_a_st: 0.14236792093102682, dphi_il: -0.4029104530610405, bias: 0.8074995987851035}
      stance_knee: {phi_k_st: -0.053149854111134515, dphi_k_st: -0.02280619676512141, bias: 0.05122655922274251}
      swing_knee: {phi_k_sw: 0.14656581027307214, dphi_k_sw: 0.004133388718806077, bias: -0.18333551806173826}
      stance_ankle: {phi_b: 0.10848377874029386, phi_k_st: -0.000751722367833026, phi_a_st: 0.149682740898613, phi_a_sw: 0.13365562137601272, dphi_t_st: 0.04828691387230177, dphi_il: 0.0998080721715958, dphi_k_st: -0.047316787698623526, dphi_a_st: 0.024885909217535123, dphi_a_sw: 0.03345517769834148, bias: -0.37957522486451173}
      swing_ankle: {phi_a_sw: 0.0033319315541633855, dphi_a_sw: 0.16355110296132996, bias: 0.04437630938628725}
      hip_adduction: {phi_a_st: 0.06359878531919068, dphi_a_st: 0.04972519179053559, phi_roll: 0.03155282604476229, phi_yaw: -0.10125243909680286, phi_add: 0.13350296607439732, dphi_roll: 0.3794960413222775, dphi_yaw: 0.1266516632061678, dphi_add: -0.014591427103142533, bias: 0.18198012050236806}

- generation: 488
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9348807784560409, inter_leg: 1.005175232576615, stance_knee: 1.0268398249159398, swing_knee: 1.0813401540648373, stance_ankle: 1.013904467235354, swing_ankle: 0.8990057779674718, hip_adduction: 1.0418622986787272}
    pd_gains:
      upper_body: {kp: 36.75530258952374, kd: 1.0819189378457288}
      inter_leg: {kp: 28.162175868658277, kd: 0.31113523168879476}
      stance_knee: {kp: 39.63036523088274, kd: 1.0974823215230836}
      swing_knee: {kp: 2.5332915701677123, kd: 0.04777687546685909}
      stance_ankle: {kp: 34.339530069998965, kd: 0.4915037532902437}
      swing_ankle: {kp: 6.6576486969078505, kd: 0.3932513617159526}
      hip_adduction: {kp: 15.600824938615757, kd: 1.1626897519956731}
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
      upper_body: {phi_b: 0.14200221171613533, phi_a_st: 0.08368378880325232, dphi_b: -0.168273409739444, dphi_k_st: 0.11539591199674683, dphi_k_sw: 0.07432199426368122, dphi_a_st: 0.018059484567902545, bias: -0.2612011105573703}
      inter_leg: {phi_t_st: 0.21253949954641657, phi_il: -0.08056858292006559, phi_k_st: 0.04810402776017541, phi_k_sw: -0.0869996578224866, phi_a_st: 0.10636938283991096, dphi_il: -0.41400916657263676, bias: 0.7901430765291693}
      stance_knee: {phi_k_st: -0.0451413487856607, dphi_k_st: -0.007504578329436423, bias: 0.07322671188637013}
      swing_knee: {phi_k_sw: 0.11775186021633166, dphi_k_sw: -0.03435933095883071, bias: -0.18039237996727644}
      stance_ankle: {phi_b: 0.09334993651208394, phi_k_st: -0.00044330072430351494, phi_a_st: 0.15156155212598316, phi_a_sw: 0.11668015945332909, dphi_t_st: 0.061494670829903446, dphi_il: 0.10624697618844782, dphi_k_st: -0.04561504560352431, dphi_a_st: 0.03470496243625219, dphi_a_sw: 0.0320808177906184, bias: -0.40408775253464957}
      swing_ankle: {phi_a_sw: 0.017818028861983335, dphi_a_sw: 0.14753404172427256, bias: 0.05053393858642926}
      hip_adduction: {phi_a_st: 0.06291741832408744, dphi_a_st: 0.03490627542712981, phi_roll: 0.022168316053611727, phi_yaw: -0.09130340836058462, phi_add: 0.137154405462244, dphi_roll: 0.369389534850604, dphi_yaw: 0.12103686679155821, dphi_add: -0.007969839133945214, bias: 0.16165778059351188}

- generation: 489
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184912348237678, inter_leg: 1.0149127961121758, stance_knee: 0.9778451093618313, swing_knee: 1.1003969313243833, stance_ankle: 1.0096481703878448, swing_ankle: 0.877623265294815, hip_adduction: 1.0606624609144806}
    pd_gains:
      upper_body: {kp: 36.7852849413693, kd: 1.0668183666380207}
      inter_leg: {kp: 28.110320031256798, kd: 0.3232818455513694}
      stance_knee: {kp: 39.63115503945026, kd: 1.0929330427232562}
      swing_knee: {kp: 2.512847896164583, kd: 0.06517962276015479}
      stance_ankle: {kp: 34.319466730375204, kd: 0.4544844461725918}
      swing_ankle: {kp: 6.680765543722806, kd: 0.3839412194045149}
      hip_adduction: {kp: 15.703861779570978, kd: 1.117066246104112}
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
      upper_body: {phi_b: 0.15301502693965888, phi_a_st: 0.08825847688395563, dphi_b: -0.1660595642216739, dphi_k_st: 0.12776922014521494, dphi_k_sw: 0.08437876158792165, dphi_a_st: 0.03439294015294715, bias: -0.264053882126212}
      inter_leg: {phi_t_st: 0.22039822468870188, phi_il: -0.06784169872207325, phi_k_st: 0.06587631620656192, phi_k_sw: -0.12198340948523254, phi_a_st: 0.12524745248868172, dphi_il: -0.40161872285728556, bias: 0.8014209499701247}
      stance_knee: {phi_k_st: -0.06574691558574557, dphi_k_st: -0.027532895426632883, bias: 0.059109507849246394}
      swing_knee: {phi_k_sw: 0.10031998679390254, dphi_k_sw: -0.008766964460156654, bias: -0.18193178540959212}
      stance_ankle: {phi_b: 0.08883979760649709, phi_k_st: -0.005934919709920756, phi_a_st: 0.1865864912267906, phi_a_sw: 0.13727572688603856, dphi_t_st: 0.06548214906492131, dphi_il: 0.09756010053991031, dphi_k_st: -0.07921207660206983, dphi_a_st: 0.03277239507315875, dphi_a_sw: 0.04750881204683566, bias: -0.4006274797198544}
      swing_ankle: {phi_a_sw: 0.01787616739765401, dphi_a_sw: 0.17253450161095069, bias: 0.043495301452100836}
      hip_adduction: {phi_a_st: 0.07641196863848318, dphi_a_st: 0.02265609054007258, phi_roll: 0.03375530406835941, phi_yaw: -0.0752332290871907, phi_add: 0.12737248119926506, dphi_roll: 0.3928874548316367, dphi_yaw: 0.12922880386345612, dphi_add: -0.014870522374054387, bias: 0.19273636717660508}

- generation: 490
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9748107945994736, inter_leg: 1.0018207911374504, stance_knee: 0.9867844392948371, swing_knee: 1.0606271811118229, stance_ankle: 0.9861859344631929, swing_ankle: 0.9094948429010525, hip_adduction: 1.0514548239858283}
    pd_gains:
      upper_body: {kp: 36.76096706415601, kd: 1.1132637448764575}
      inter_leg: {kp: 28.151539972767814, kd: 0.36632039417002576}
      stance_knee: {kp: 39.64344594451047, kd: 1.1002053230145086}
      swing_knee: {kp: 2.5296493251417806, kd: 0.044444357386000694}
      stance_ankle: {kp: 34.346133948627305, kd: 0.46708577639749915}
      swing_ankle: {kp: 6.667638304597873, kd: 0.38995303546069027}
      hip_adduction: {kp: 15.678592505353112, kd: 1.1262517549039441}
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
      upper_body: {phi_b: 0.14075771728341804, phi_a_st: 0.0918921233786007, dphi_b: -0.17169806072097643, dphi_k_st: 0.12289606971464638, dphi_k_sw: 0.07709712674633504, dphi_a_st: 0.04008810977561214, bias: -0.2616786412420455}
      inter_leg: {phi_t_st: 0.22473944372777663, phi_il: -0.06572653159243626, phi_k_st: 0.0639224400183598, phi_k_sw: -0.10228091604443777, phi_a_st: 0.1410955897299225, dphi_il: -0.3979380073846524, bias: 0.8008069548019954}
      stance_knee: {phi_k_st: -0.04862622937541674, dphi_k_st: -0.027464601644503987, bias: 0.0593804268437354}
      swing_knee: {phi_k_sw: 0.1229581121363615, dphi_k_sw: -0.016450260641833078, bias: -0.18077681038607588}
      stance_ankle: {phi_b: 0.11200113066607167, phi_k_st: -0.0076314180854836055, phi_a_st: 0.16385862432003087, phi_a_sw: 0.11904466145483053, dphi_t_st: 0.03540906653060402, dphi_il: 0.10393222298674767, dphi_k_st: -0.049856565297525704, dphi_a_st: 0.022342813667737847, dphi_a_sw: 0.04060251445905339, bias: -0.3901304375938391}
      swing_ankle: {phi_a_sw: 0.00961943542282366, dphi_a_sw: 0.16867209077570633, bias: 0.03953167381466514}
      hip_adduction: {phi_a_st: 0.09105050831585197, dphi_a_st: 0.0037114459439988776, phi_roll: 0.027176367664314516, phi_yaw: -0.07173625310716517, phi_add: 0.16542575765419779, dphi_roll: 0.37280344973019236, dphi_yaw: 0.11257223730290772, dphi_add: -0.014738485463052193, bias: 0.19612351711236578}

- generation: 491
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9665590830997195, inter_leg: 1.059957229083536, stance_knee: 1.035682636405185, swing_knee: 1.067831571176952, stance_ankle: 0.9932434999603654, swing_ankle: 0.8936754792568957, hip_adduction: 1.0526792284431117}
    pd_gains:
      upper_body: {kp: 36.78368803699542, kd: 1.1123030294985028}
      inter_leg: {kp: 28.144151284795612, kd: 0.3337503631321776}
      stance_knee: {kp: 39.652049804998214, kd: 1.0813582059387385}
      swing_knee: {kp: 2.54036643996463, kd: 0.05984924065716234}
      stance_ankle: {kp: 34.35181613144454, kd: 0.45531886120083387}
      swing_ankle: {kp: 6.679774322316372, kd: 0.432458543827891}
      hip_adduction: {kp: 15.61255514635923, kd: 1.1345650317310356}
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
      upper_body: {phi_b: 0.14099940701753283, phi_a_st: 0.07205423690592953, dphi_b: -0.1581544991344114, dphi_k_st: 0.09594774151635117, dphi_k_sw: 0.08149755060442297, dphi_a_st: 0.05989503818279467, bias: -0.2716582733973811}
      inter_leg: {phi_t_st: 0.22076349774586532, phi_il: -0.07007090550818128, phi_k_st: 0.043775110809238446, phi_k_sw: -0.0987547495303644, phi_a_st: 0.1254052321785017, dphi_il: -0.39941089627940835, bias: 0.7891406205292638}
      stance_knee: {phi_k_st: -0.0361199603639247, dphi_k_st: -0.021080505957889798, bias: 0.042154958618012335}
      swing_knee: {phi_k_sw: 0.1171281598969202, dphi_k_sw: 0.017187941311575795, bias: -0.1683288292424009}
      stance_ankle: {phi_b: 0.09809255350490341, phi_k_st: 0.004222214944502457, phi_a_st: 0.17824512727814382, phi_a_sw: 0.1478618076659302, dphi_t_st: 0.06518086583419216, dphi_il: 0.09465536277615057, dphi_k_st: -0.0507875551505065, dphi_a_st: 0.026531535327471788, dphi_a_sw: 0.036194821792965674, bias: -0.39775467597547337}
      swing_ankle: {phi_a_sw: 0.06500471587982026, dphi_a_sw: 0.18097428054949047, bias: 0.026005498175104756}
      hip_adduction: {phi_a_st: 0.06825137912639419, dphi_a_st: 0.03045316165512401, phi_roll: 0.029458286361644617, phi_yaw: -0.06732611175956778, phi_add: 0.14758915210669757, dphi_roll: 0.38261870763073397, dphi_yaw: 0.12395459030354727, dphi_add: -0.05377706371569986, bias: 0.17535469201281725}

- generation: 492
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280067989308617, inter_leg: 1.0017360798646988, stance_knee: 1.0437840388998523, swing_knee: 1.0383272204243041, stance_ankle: 1.0051458851521757, swing_ankle: 0.9186539782967865, hip_adduction: 1.0448304175749525}
    pd_gains:
      upper_body: {kp: 36.756699061760735, kd: 1.0866798374024877}
      inter_leg: {kp: 28.135060056542, kd: 0.2268545467278521}
      stance_knee: {kp: 39.61333675091217, kd: 1.0896610473573232}
      swing_knee: {kp: 2.5647868657232102, kd: 0.054902487620506056}
      stance_ankle: {kp: 34.33677122016417, kd: 0.4599720921514138}
      swing_ankle: {kp: 6.658220738015735, kd: 0.4133592924226358}
      hip_adduction: {kp: 15.669564725404163, kd: 1.1329348410624325}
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
      upper_body: {phi_b: 0.1392862509105412, phi_a_st: 0.07412487548204715, dphi_b: -0.16048945463435507, dphi_k_st: 0.13615177859499297, dphi_k_sw: 0.07331519800224284, dphi_a_st: 0.04659599548051865, bias: -0.2599385157723969}
      inter_leg: {phi_t_st: 0.22857042809695408, phi_il: -0.06127195582698682, phi_k_st: 0.05012087716610582, phi_k_sw: -0.09709029857488688, phi_a_st: 0.1286289620031073, dphi_il: -0.4194008498848861, bias: 0.7940665015997777}
      stance_knee: {phi_k_st: -0.0411427945271653, dphi_k_st: -0.0235016459250252, bias: 0.053873479736618976}
      swing_knee: {phi_k_sw: 0.1349461205546293, dphi_k_sw: -0.0027025014647001654, bias: -0.2048850399338665}
      stance_ankle: {phi_b: 0.09726644759342197, phi_k_st: -0.002701935759850346, phi_a_st: 0.15222660596560814, phi_a_sw: 0.13875354577958007, dphi_t_st: 0.061559090163015, dphi_il: 0.10386715948642393, dphi_k_st: -0.06644079745634654, dphi_a_st: 0.036373959683155085, dphi_a_sw: 0.02797233436059994, bias: -0.39574669308961813}
      swing_ankle: {phi_a_sw: 0.0676459423199933, dphi_a_sw: 0.17224978864174173, bias: 0.05302983305723763}
      hip_adduction: {phi_a_st: 0.09759545848704275, dphi_a_st: 0.006441003622802364, phi_roll: 0.039503903006235304, phi_yaw: -0.07505027908621696, phi_add: 0.16544477754479314, dphi_roll: 0.38429266783772015, dphi_yaw: 0.1381521218452043, dphi_add: -0.014004501848330225, bias: 0.17052986066818598}

- generation: 493
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313424128347867, inter_leg: 1.017707141452918, stance_knee: 1.0373735519133507, swing_knee: 1.0403595092077909, stance_ankle: 1.0055010464795198, swing_ankle: 0.9066455120283974, hip_adduction: 1.0343515362281306}
    pd_gains:
      upper_body: {kp: 36.75676630602975, kd: 1.0888029999655866}
      inter_leg: {kp: 28.12756780499739, kd: 0.21795920030858343}
      stance_knee: {kp: 39.61297426091071, kd: 1.0902224729751833}
      swing_knee: {kp: 2.564556458678556, kd: 0.057656437185147374}
      stance_ankle: {kp: 34.341414568163934, kd: 0.4647919636387837}
      swing_ankle: {kp: 6.65647136878791, kd: 0.4134569187596959}
      hip_adduction: {kp: 15.716322314889922, kd: 1.1442716502102128}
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
      upper_body: {phi_b: 0.1425661982943667, phi_a_st: 0.06974936705340194, dphi_b: -0.1731262911477349, dphi_k_st: 0.1351968714963588, dphi_k_sw: 0.07628058404571868, dphi_a_st: 0.03492934045401771, bias: -0.26905453306971155}
      inter_leg: {phi_t_st: 0.23736747095680036, phi_il: -0.07057793116157951, phi_k_st: 0.06648533692149006, phi_k_sw: -0.09566430031454161, phi_a_st: 0.12724384139201184, dphi_il: -0.41573052135496863, bias: 0.7976756582503999}
      stance_knee: {phi_k_st: -0.031116144691823777, dphi_k_st: -0.029157625891539102, bias: 0.04901195732092659}
      swing_knee: {phi_k_sw: 0.13947867789808852, dphi_k_sw: -0.011403404971227347, bias: -0.19735292982349342}
      stance_ankle: {phi_b: 0.10497232940249009, phi_k_st: 0.0016496882831213708, phi_a_st: 0.15361990445136509, phi_a_sw: 0.1323980415680718, dphi_t_st: 0.025756073940792826, dphi_il: 0.10947042684847005, dphi_k_st: -0.09945448856439339, dphi_a_st: 0.021821238066273813, dphi_a_sw: 0.02475025199360011, bias: -0.41989568194556065}
      swing_ankle: {phi_a_sw: 0.07159176698953466, dphi_a_sw: 0.1636640456507754, bias: 0.04730986968285499}
      hip_adduction: {phi_a_st: 0.05696369736488812, dphi_a_st: 0.04495769669769332, phi_roll: 0.04269735784109616, phi_yaw: -0.0765777080578756, phi_add: 0.13346141920730076, dphi_roll: 0.3702529000809415, dphi_yaw: 0.11115363316218942, dphi_add: -0.006787293941124328, bias: 0.17578684551238866}

- generation: 494
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9242860475691854, inter_leg: 1.0207119148704005, stance_knee: 1.0312844504651315, swing_knee: 1.0520229631412632, stance_ankle: 1.032831137238816, swing_ankle: 0.8870410421851084, hip_adduction: 1.0547194066112815}
    pd_gains:
      upper_body: {kp: 36.752015514333856, kd: 1.08631971991216}
      inter_leg: {kp: 28.143183154570945, kd: 0.22898236219857226}
      stance_knee: {kp: 39.615578920033954, kd: 1.0727332927453026}
      swing_knee: {kp: 2.5647046769458313, kd: 0.050682223525363425}
      stance_ankle: {kp: 34.336475538569715, kd: 0.43582495345944194}
      swing_ankle: {kp: 6.679328302772092, kd: 0.35641443221385133}
      hip_adduction: {kp: 15.624796077115523, kd: 1.1448211226707208}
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
      upper_body: {phi_b: 0.13280712853142695, phi_a_st: 0.05312724732163445, dphi_b: -0.1820630615110033, dphi_k_st: 0.1375005831426493, dphi_k_sw: 0.05951184428680395, dphi_a_st: 0.04945125230572212, bias: -0.2641158294143362}
      inter_leg: {phi_t_st: 0.21816267476989054, phi_il: -0.07901478960322364, phi_k_st: 0.0697270197689873, phi_k_sw: -0.09335809334696357, phi_a_st: 0.13759305567230884, dphi_il: -0.4013862378985235, bias: 0.7663568918265341}
      stance_knee: {phi_k_st: -0.05469082974762297, dphi_k_st: -0.020116838704496327, bias: 0.04986960334276861}
      swing_knee: {phi_k_sw: 0.1439475214524928, dphi_k_sw: 0.008903515195382511, bias: -0.15968232693944517}
      stance_ankle: {phi_b: 0.09565811545041251, phi_k_st: -0.006311064778553212, phi_a_st: 0.1638497246935163, phi_a_sw: 0.13067073588098438, dphi_t_st: 0.05806635536395043, dphi_il: 0.10727719710589201, dphi_k_st: -0.049678404933895345, dphi_a_st: 0.024920797254238052, dphi_a_sw: 0.03549122105544667, bias: -0.3952167672484228}
      swing_ankle: {phi_a_sw: 0.019221204439190547, dphi_a_sw: 0.1677285838572419, bias: 0.042729600477653985}
      hip_adduction: {phi_a_st: 0.06453108925725864, dphi_a_st: 0.04733961669404267, phi_roll: 0.051013248394335776, phi_yaw: -0.0924067039224764, phi_add: 0.15721844264016538, dphi_roll: 0.37780077845153953, dphi_yaw: 0.1387589751091138, dphi_add: -0.018618653690966935, bias: 0.1885791932107068}

- generation: 495
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9422097079237077, inter_leg: 1.030579946898122, stance_knee: 1.017447901566186, swing_knee: 1.0713321057163174, stance_ankle: 0.9693429362115701, swing_ankle: 0.8588846452250704, hip_adduction: 1.0348009927277684}
    pd_gains:
      upper_body: {kp: 36.73227928100085, kd: 1.092207805324611}
      inter_leg: {kp: 28.127383559162727, kd: 0.3255522337407374}
      stance_knee: {kp: 39.64665116655511, kd: 1.0895926167047043}
      swing_knee: {kp: 2.5296823756731524, kd: 0.06015451108069555}
      stance_ankle: {kp: 34.34346481245606, kd: 0.4589543628262742}
      swing_ankle: {kp: 6.675397426493273, kd: 0.37251931535730454}
      hip_adduction: {kp: 15.620939252736523, kd: 1.1472078557188357}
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
      upper_body: {phi_b: 0.1395312039919628, phi_a_st: 0.06969091623185189, dphi_b: -0.18260168749705935, dphi_k_st: 0.14407335240141514, dphi_k_sw: 0.08882896086356909, dphi_a_st: 0.042143780376749915, bias: -0.26435594871096363}
      inter_leg: {phi_t_st: 0.22576735688205868, phi_il: -0.058923450959394344, phi_k_st: 0.06651423460917225, phi_k_sw: -0.09453606932604293, phi_a_st: 0.12665010655531342, dphi_il: -0.38510134070279467, bias: 0.8001917115746037}
      stance_knee: {phi_k_st: -0.04013767482442199, dphi_k_st: -0.008148420641226239, bias: 0.04998572772935385}
      swing_knee: {phi_k_sw: 0.13268708286573191, dphi_k_sw: 0.008016379225654992, bias: -0.18597429584730507}
      stance_ankle: {phi_b: 0.08825643782925079, phi_k_st: -0.006764019923743274, phi_a_st: 0.16418304059620306, phi_a_sw: 0.12449079381754158, dphi_t_st: 0.05757451304204688, dphi_il: 0.10630494671601524, dphi_k_st: -0.06545851248414014, dphi_a_st: 0.02609049128166887, dphi_a_sw: 0.04746532366703937, bias: -0.414158048310604}
      swing_ankle: {phi_a_sw: 0.05782423663761679, dphi_a_sw: 0.1510590925133939, bias: 0.031774887889751066}
      hip_adduction: {phi_a_st: 0.07873395531416134, dphi_a_st: 0.05403945918427887, phi_roll: 0.02869655404546461, phi_yaw: -0.06058032131526956, phi_add: 0.15201014065006607, dphi_roll: 0.3647024024571815, dphi_yaw: 0.11963435505825028, dphi_add: -0.010323457409374223, bias: 0.18762251247965275}

- generation: 496
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.983808275198159, inter_leg: 1.0497267464521542, stance_knee: 0.9984233357932766, swing_knee: 1.0693506191419182, stance_ankle: 0.9679569783846023, swing_ankle: 0.872523715408018, hip_adduction: 1.0513764608189664}
    pd_gains:
      upper_body: {kp: 36.733197884530284, kd: 1.0995883772308261}
      inter_leg: {kp: 28.137670348581764, kd: 0.22222680504997527}
      stance_knee: {kp: 39.616713168877446, kd: 1.1001733885360436}
      swing_knee: {kp: 2.5663618043628382, kd: 0.05428298412405719}
      stance_ankle: {kp: 34.35572538706341, kd: 0.44467000843239124}
      swing_ankle: {kp: 6.661759306321906, kd: 0.4057980776798896}
      hip_adduction: {kp: 15.605059102126935, kd: 1.1665411874379}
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
      upper_body: {phi_b: 0.14190252207252985, phi_a_st: 0.07085746414206087, dphi_b: -0.1762019422707932, dphi_k_st: 0.143256309757896, dphi_k_sw: 0.08536895804597008, dphi_a_st: 0.025120896155264832, bias: -0.27904370142285545}
      inter_leg: {phi_t_st: 0.23832310045268468, phi_il: -0.07192606951299421, phi_k_st: 0.05593653686950834, phi_k_sw: -0.10328510376686546, phi_a_st: 0.12228900426415479, dphi_il: -0.4112951862252014, bias: 0.8069959112198067}
      stance_knee: {phi_k_st: -0.03615138120658363, dphi_k_st: -0.025271806826566993, bias: 0.030985853051277178}
      swing_knee: {phi_k_sw: 0.13204424172483153, dphi_k_sw: -0.011829211379472014, bias: -0.1741884610069598}
      stance_ankle: {phi_b: 0.09140416367390987, phi_k_st: 0.0042140961440518265, phi_a_st: 0.15754720546789963, phi_a_sw: 0.12109986104541133, dphi_t_st: 0.05925082246983401, dphi_il: 0.09485797689690552, dphi_k_st: -0.11585707472051378, dphi_a_st: 0.039740533045291626, dphi_a_sw: 0.039042077277048406, bias: -0.4151622100424079}
      swing_ankle: {phi_a_sw: 0.05505897121487975, dphi_a_sw: 0.1664882797726426, bias: 0.05591897447655069}
      hip_adduction: {phi_a_st: 0.061468405478987354, dphi_a_st: 0.0005443904953529701, phi_roll: 0.019775518379343892, phi_yaw: -0.07616002136200756, phi_add: 0.14034587483759053, dphi_roll: 0.39672025736565436, dphi_yaw: 0.12423305206923137, dphi_add: -0.01148497864912107, bias: 0.20543683242727023}

- generation: 497
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9777260199078995, inter_leg: 1.0502233777818926, stance_knee: 1.0328493558572867, swing_knee: 1.0581086030510223, stance_ankle: 1.0118295384590743, swing_ankle: 0.9355031996178573, hip_adduction: 1.0393232136379646}
    pd_gains:
      upper_body: {kp: 36.757597387635954, kd: 1.0878485141327563}
      inter_leg: {kp: 28.144655931652476, kd: 0.21367139203005345}
      stance_knee: {kp: 39.612888872762895, kd: 1.0829533720845939}
      swing_knee: {kp: 2.558415188045615, kd: 0.03904274831823783}
      stance_ankle: {kp: 34.34824847374472, kd: 0.4652124110248462}
      swing_ankle: {kp: 6.6715256408438455, kd: 0.42076708383763706}
      hip_adduction: {kp: 15.616824398960478, kd: 1.131494418554651}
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
      upper_body: {phi_b: 0.12770832248800051, phi_a_st: 0.04428633709566342, dphi_b: -0.14686908285869887, dphi_k_st: 0.12123166620774474, dphi_k_sw: 0.0674458684296604, dphi_a_st: 0.03754036827978115, bias: -0.26962911958361435}
      inter_leg: {phi_t_st: 0.24563831833491667, phi_il: -0.043504744528722446, phi_k_st: 0.05524202021104669, phi_k_sw: -0.09990067573856716, phi_a_st: 0.12970637383425565, dphi_il: -0.40695966294612074, bias: 0.793293998916303}
      stance_knee: {phi_k_st: -0.04889710616708531, dphi_k_st: -0.015452538715584184, bias: 0.05407544467304081}
      swing_knee: {phi_k_sw: 0.1483853658308502, dphi_k_sw: 0.013985757914362788, bias: -0.15424169379994132}
      stance_ankle: {phi_b: 0.09705828229962166, phi_k_st: 0.007006806308134854, phi_a_st: 0.1686982906913885, phi_a_sw: 0.1264154871500557, dphi_t_st: 0.059604669874917235, dphi_il: 0.10525104538919577, dphi_k_st: -0.08243465199336761, dphi_a_st: 0.024122958353409146, dphi_a_sw: 0.02745079812603268, bias: -0.40466154308119107}
      swing_ankle: {phi_a_sw: 0.04199957701275531, dphi_a_sw: 0.1729759745939467, bias: 0.02160109484188244}
      hip_adduction: {phi_a_st: 0.07617731276416834, dphi_a_st: 0.05464270718027948, phi_roll: 0.009629087062445004, phi_yaw: -0.0609650701414899, phi_add: 0.16171267012924126, dphi_roll: 0.4014461498642203, dphi_yaw: 0.1447447912980129, dphi_add: -0.02747298557177032, bias: 0.20075918411935872}

- generation: 498
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9805253259227747, inter_leg: 1.0225134398357356, stance_knee: 0.9702899799277592, swing_knee: 1.0833104247413896, stance_ankle: 0.9911433013002807, swing_ankle: 0.8937027262029208, hip_adduction: 1.0256007770802282}
    pd_gains:
      upper_body: {kp: 36.7238735232949, kd: 1.097985662856378}
      inter_leg: {kp: 28.129345273412323, kd: 0.23367210558655233}
      stance_knee: {kp: 39.65290014038094, kd: 1.108499099129654}
      swing_knee: {kp: 2.5751650604666545, kd: 0.048984804623482536}
      stance_ankle: {kp: 34.35367996940537, kd: 0.452612556346099}
      swing_ankle: {kp: 6.649993972313884, kd: 0.40263166433714703}
      hip_adduction: {kp: 15.632592222065814, kd: 1.1382280231277273}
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
      upper_body: {phi_b: 0.13008817319849833, phi_a_st: 0.06472597533848104, dphi_b: -0.17734181440430638, dphi_k_st: 0.13661741857511775, dphi_k_sw: 0.06489136431316968, dphi_a_st: 0.03602603183638308, bias: -0.2669710876604046}
      inter_leg: {phi_t_st: 0.22798150462609706, phi_il: -0.061911133054146195, phi_k_st: 0.06571671631251605, phi_k_sw: -0.12224801783038444, phi_a_st: 0.14349908952865825, dphi_il: -0.41692432907346594, bias: 0.8045804555904464}
      stance_knee: {phi_k_st: -0.03735960166183568, dphi_k_st: -0.0071285463372344655, bias: 0.04559008164935825}
      swing_knee: {phi_k_sw: 0.11698269047674593, dphi_k_sw: 0.0071400114066609306, bias: -0.17203752002303438}
      stance_ankle: {phi_b: 0.10805193144553842, phi_k_st: -0.006506830279443534, phi_a_st: 0.16062342145415115, phi_a_sw: 0.13092930809820613, dphi_t_st: 0.03469928331264785, dphi_il: 0.11434089935840523, dphi_k_st: -0.07079993636706619, dphi_a_st: 0.03556810855640327, dphi_a_sw: 0.0418152870435006, bias: -0.40848561611361717}
      swing_ankle: {phi_a_sw: 0.07565819278449668, dphi_a_sw: 0.16800578851707113, bias: 0.07483632055274056}
      hip_adduction: {phi_a_st: 0.06967965671900113, dphi_a_st: 0.04339522836289041, phi_roll: 0.05008678047482885, phi_yaw: -0.0879020090093785, phi_add: 0.11682500089434865, dphi_roll: 0.40271518420891245, dphi_yaw: 0.13332120304749706, dphi_add: 0.027830143178737825, bias: 0.1576269890270799}

- generation: 499
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9727911480253767, inter_leg: 1.0536751754992508, stance_knee: 1.0520538001869466, swing_knee: 1.0988904332116485, stance_ankle: 1.0211459459149264, swing_ankle: 0.8988572867315175, hip_adduction: 1.0517976349727538}
    pd_gains:
      upper_body: {kp: 36.76733370005889, kd: 1.0754179262196724}
      inter_leg: {kp: 28.113118543201683, kd: 0.3207834355613316}
      stance_knee: {kp: 39.63187899058958, kd: 1.1077744961930125}
      swing_knee: {kp: 2.553749125970911, kd: 0.05445767109191787}
      stance_ankle: {kp: 34.329913374362185, kd: 0.43825730275208785}
      swing_ankle: {kp: 6.6706335901861555, kd: 0.35821205037221016}
      hip_adduction: {kp: 15.629660385251206, kd: 1.107462691328372}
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
      upper_body: {phi_b: 0.1482217078763732, phi_a_st: 0.056750639567059405, dphi_b: -0.17008525807091981, dphi_k_st: 0.15882121387566456, dphi_k_sw: 0.08433898667321464, dphi_a_st: 0.018540842014659727, bias: -0.2641850168886636}
      inter_leg: {phi_t_st: 0.21690959917096, phi_il: -0.06438633390090122, phi_k_st: 0.03181428162913861, phi_k_sw: -0.09766327346775974, phi_a_st: 0.12059486068246893, dphi_il: -0.3932810002980827, bias: 0.8110506024182491}
      stance_knee: {phi_k_st: -0.01568032552802563, dphi_k_st: -0.02683553906873539, bias: 0.023372640609804318}
      swing_knee: {phi_k_sw: 0.12485399914289493, dphi_k_sw: 0.014165594170412719, bias: -0.21750976276329279}
      stance_ankle: {phi_b: 0.0825540089712845, phi_k_st: -0.0011551449833144645, phi_a_st: 0.17832300520522684, phi_a_sw: 0.13509916854841042, dphi_t_st: 0.05456051017980528, dphi_il: 0.0727770805919371, dphi_k_st: -0.08234768417737202, dphi_a_st: 0.029350062397368877, dphi_a_sw: 0.046675060281523274, bias: -0.39931593526900516}
      swing_ankle: {phi_a_sw: 0.022287176805581715, dphi_a_sw: 0.17503962426849828, bias: 0.03353095116662053}
      hip_adduction: {phi_a_st: 0.04634028287360809, dphi_a_st: 0.05906540085849066, phi_roll: 0.054975843350813756, phi_yaw: -0.08641093796580494, phi_add: 0.12401912903642605, dphi_roll: 0.36873754626408006, dphi_yaw: 0.07569595483117797, dphi_add: -0.013859091316397995, bias: 0.16821814093679088}

