# tournament candidates: the best of each of the stage's last generations
- generation: 450
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20772240927027083
    learning_rates: {upper_body: 0.14225916742302558, inter_leg: 0.3095378992787617, stance_knee: 0.04262366926192569, swing_knee: 0.24726187276009665, stance_ankle: 0.10598365281105672, swing_ankle: 0.08883319741539426}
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
      upper_body: {phi_b: 1.1323419725078796, dphi_b: 0.4205460920501178, bias: 0.5348441029799819}
      inter_leg: {phi_il: -1.4870773463246483, dphi_il: -0.3834181591271041, bias: 0.6628807524592994}
      stance_knee: {phi_k_st: -2.1548915778065174, dphi_k_st: -2.660778144865952, bias: 2.199601094725817}
      swing_knee: {phi_k_sw: -0.09797137759256896, dphi_k_sw: -0.21091723530202322, bias: 0.14200519833104566}
      stance_ankle: {phi_a_st: -2.582550724265657, dphi_a_st: -0.0415524797208074, bias: -0.4076714365062336}
      swing_ankle: {phi_a_sw: -0.22790737299592553, dphi_a_sw: -0.17149105583573745, bias: 0.08745525369977143}
    init:
      upper_body: {phi_b: 0.4533020111861752, dphi_b: -0.08927208328182085, bias: -0.45461981286124775}
      inter_leg: {phi_il: 0.05780685430076078, dphi_il: 0.7354853244574094, bias: -0.08698483770356591}
      stance_knee: {phi_k_st: -0.08838430641085339, dphi_k_st: -0.06150985440388809, bias: -0.30573009322718697}
      swing_knee: {phi_k_sw: -0.24636534975239646, dphi_k_sw: 0.004387800233078082, bias: 0.18553453130005124}
      stance_ankle: {phi_a_st: 0.0937659236897445, dphi_a_st: -0.41860582409657104, bias: -0.046552360069916546}
      swing_ankle: {phi_a_sw: 0.33092965069383473, dphi_a_sw: -0.14292508122256692, bias: -0.062087936202192634}

- generation: 451
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19167869395838755
    learning_rates: {upper_body: 0.15841243461317292, inter_leg: 0.24304800079562788, stance_knee: 0.015514242576983805, swing_knee: 0.28394168368590544, stance_ankle: 0.2258393074210808, swing_ankle: 0.03806214160379352}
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
      upper_body: {phi_b: 1.1360216134640095, dphi_b: 0.4815961276033393, bias: 0.5575632150431186}
      inter_leg: {phi_il: -1.5010365362467275, dphi_il: -0.34668731777082157, bias: 0.6515181613522762}
      stance_knee: {phi_k_st: -2.141494286415958, dphi_k_st: -2.7222488831531146, bias: 2.2142784327543357}
      swing_knee: {phi_k_sw: -0.10375914824238736, dphi_k_sw: -0.3184230173940572, bias: 0.1552603446285295}
      stance_ankle: {phi_a_st: -2.5258489173784695, dphi_a_st: 0.012707515848464766, bias: -0.4066316249667619}
      swing_ankle: {phi_a_sw: -0.1639637029613002, dphi_a_sw: -0.2480179811834638, bias: 0.07266895036527196}
    init:
      upper_body: {phi_b: 0.4450859074520755, dphi_b: -0.06577798732767343, bias: -0.38962752539839696}
      inter_leg: {phi_il: 0.04066040208785986, dphi_il: 0.7844265022356166, bias: -0.08119667544751633}
      stance_knee: {phi_k_st: -0.19129781603949203, dphi_k_st: -0.05032368499978357, bias: -0.299022136727151}
      swing_knee: {phi_k_sw: -0.2185608808314999, dphi_k_sw: -0.07251418815455635, bias: 0.1599391693809539}
      stance_ankle: {phi_a_st: 0.1487839013618144, dphi_a_st: -0.3470921116657893, bias: -0.03152930325348853}
      swing_ankle: {phi_a_sw: 0.36022427429361986, dphi_a_sw: -0.12868541622784022, bias: -0.023696883690608326}

- generation: 452
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.024989702050501605
    learning_rates: {upper_body: 0.14099382992186202, inter_leg: 0.33296786256152183, stance_knee: 0.07866789593449194, swing_knee: 0.059590967993378464, stance_ankle: 0.06585598548938998, swing_ankle: 0.05998833115011682}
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
      upper_body: {phi_b: 1.1256506321003112, dphi_b: 0.4594649132905487, bias: 0.5073143646748038}
      inter_leg: {phi_il: -1.5064895871949224, dphi_il: -0.4617897011714335, bias: 0.7159385225212497}
      stance_knee: {phi_k_st: -2.1529226174324463, dphi_k_st: -2.6648494114045795, bias: 2.202803961964821}
      swing_knee: {phi_k_sw: -0.06978119283434962, dphi_k_sw: -0.22786945902240166, bias: 0.14572834545833793}
      stance_ankle: {phi_a_st: -2.5685533830133167, dphi_a_st: 0.005749403340082211, bias: -0.3747104201545067}
      swing_ankle: {phi_a_sw: -0.17682538999552155, dphi_a_sw: -0.13120243682657437, bias: 0.07455165963679221}
    init:
      upper_body: {phi_b: 0.4524571998873943, dphi_b: -0.07469846061621295, bias: -0.4593052898515333}
      inter_leg: {phi_il: 0.07360523515586055, dphi_il: 0.8177535566851708, bias: -0.07759682876386689}
      stance_knee: {phi_k_st: -0.21183542846786077, dphi_k_st: -0.049996933852848334, bias: -0.3097165007455526}
      swing_knee: {phi_k_sw: -0.24294353190970852, dphi_k_sw: -0.021554933117974417, bias: 0.19878957410677825}
      stance_ankle: {phi_a_st: 0.13580453003865536, dphi_a_st: -0.36309052701490424, bias: -0.08124180812925337}
      swing_ankle: {phi_a_sw: 0.3653595155733873, dphi_a_sw: -0.19526643228426446, bias: -0.026716636903796973}

- generation: 453
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.259898084801284
    learning_rates: {upper_body: 0.38342700115378064, inter_leg: 0.2416938811338515, stance_knee: 0.08753678059543894, swing_knee: 0.17272309224498233, stance_ankle: 0.06417151916828397, swing_ankle: 0.05740607626504688}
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
      upper_body: {phi_b: 1.1151066687558429, dphi_b: 0.4257856678510723, bias: 0.5062077134276982}
      inter_leg: {phi_il: -1.52724805192022, dphi_il: -0.46744836973143084, bias: 0.7042867877176623}
      stance_knee: {phi_k_st: -2.15201405341681, dphi_k_st: -2.6663930703929544, bias: 2.2096186423694375}
      swing_knee: {phi_k_sw: -0.08629098958586164, dphi_k_sw: -0.22565273701044788, bias: 0.1477859185626845}
      stance_ankle: {phi_a_st: -2.58751636214415, dphi_a_st: -0.002631990101451774, bias: -0.39578250853311353}
      swing_ankle: {phi_a_sw: -0.18420254696642194, dphi_a_sw: -0.25184553624006734, bias: 0.07543706643892234}
    init:
      upper_body: {phi_b: 0.5000261475492793, dphi_b: -0.05919228658546188, bias: -0.45906452192983555}
      inter_leg: {phi_il: 0.08005495916299273, dphi_il: 0.8100770375345111, bias: -0.09520212716668067}
      stance_knee: {phi_k_st: -0.20674342074809143, dphi_k_st: -0.05420947457607511, bias: -0.30707529476836}
      swing_knee: {phi_k_sw: -0.2708067670829442, dphi_k_sw: -0.011626977070701868, bias: 0.2107050017591212}
      stance_ankle: {phi_a_st: 0.13617071853914078, dphi_a_st: -0.36584788702235105, bias: -0.04240432693402015}
      swing_ankle: {phi_a_sw: 0.36037170075003727, dphi_a_sw: -0.12723189846507657, bias: -0.026374001980898128}

- generation: 454
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2800676104750438
    learning_rates: {upper_body: 0.12574849917753314, inter_leg: 0.24955670485193243, stance_knee: 0.04955036247424566, swing_knee: 0.0715538219199911, stance_ankle: 0.0652039105894578, swing_ankle: 0.10618136798540893}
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
      upper_body: {phi_b: 1.1402877293310183, dphi_b: 0.43564920739366925, bias: 0.5100184378140062}
      inter_leg: {phi_il: -1.483685241827862, dphi_il: -0.4653698843745144, bias: 0.7004962802170586}
      stance_knee: {phi_k_st: -2.154112571378841, dphi_k_st: -2.714263289913198, bias: 2.197946558010891}
      swing_knee: {phi_k_sw: -0.11048013153940396, dphi_k_sw: -0.21422558449808243, bias: 0.17007400101774034}
      stance_ankle: {phi_a_st: -2.592898570626187, dphi_a_st: 0.012600366643942873, bias: -0.4051951095876}
      swing_ankle: {phi_a_sw: -0.1866757705670127, dphi_a_sw: -0.21035220196523152, bias: 0.08143631500726062}
    init:
      upper_body: {phi_b: 0.44968139035322824, dphi_b: -0.07347498905060669, bias: -0.4569038752445255}
      inter_leg: {phi_il: 0.05930300442065646, dphi_il: 0.8061644504032511, bias: -0.047658547709145654}
      stance_knee: {phi_k_st: -0.21800911927782513, dphi_k_st: 0.08964625691495365, bias: -0.30330210985236805}
      swing_knee: {phi_k_sw: -0.20165488354605884, dphi_k_sw: -0.002497928052148207, bias: 0.21085879139381727}
      stance_ankle: {phi_a_st: 0.13352198570727272, dphi_a_st: -0.3442388652781669, bias: -0.049389464345618736}
      swing_ankle: {phi_a_sw: 0.3624697424878277, dphi_a_sw: -0.10524004203001557, bias: -0.014122981305451981}

- generation: 455
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14428820815342866
    learning_rates: {upper_body: 0.38342700115378064, inter_leg: 0.3560721464801313, stance_knee: 0.11427030795313303, swing_knee: 0.10190425946245121, stance_ankle: 0.006969131370012649, swing_ankle: 0.21566665189214324}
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
      upper_body: {phi_b: 1.1321500839932936, dphi_b: 0.4257856678510723, bias: 0.5101772251161198}
      inter_leg: {phi_il: -1.52724805192022, dphi_il: -0.46744836973143084, bias: 0.6975442847745771}
      stance_knee: {phi_k_st: -2.141890087748472, dphi_k_st: -2.6663930703929544, bias: 2.199609251531708}
      swing_knee: {phi_k_sw: -0.10506846886270078, dphi_k_sw: -0.24537880980170895, bias: 0.14441786969102577}
      stance_ankle: {phi_a_st: -2.5848147848956624, dphi_a_st: 0.006883998160466297, bias: -0.39578250853311353}
      swing_ankle: {phi_a_sw: -0.18556035205656876, dphi_a_sw: -0.15890309670447508, bias: 0.06331500069585874}
    init:
      upper_body: {phi_b: 0.4631614370815208, dphi_b: -0.05919228658546188, bias: -0.43827132018752274}
      inter_leg: {phi_il: 0.08005495916299273, dphi_il: 0.8100770375345111, bias: -0.02452359861920005}
      stance_knee: {phi_k_st: -0.08018725950311749, dphi_k_st: -0.05420947457607511, bias: -0.3169445102281533}
      swing_knee: {phi_k_sw: -0.20939824945402366, dphi_k_sw: -0.03969953913219118, bias: 0.2012601077195464}
      stance_ankle: {phi_a_st: 0.11046807145810353, dphi_a_st: -0.37306576274598924, bias: -0.04240432693402015}
      swing_ankle: {phi_a_sw: 0.3619820605329216, dphi_a_sw: -0.20656587931601209, bias: -0.02425414619794125}

- generation: 456
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.18761162484137103
    learning_rates: {upper_body: 0.3623838671306058, inter_leg: 0.30384143792428214, stance_knee: 0.10860682203996573, swing_knee: 0.0811466818553336, stance_ankle: 0.0770227140983098, swing_ankle: 0.1930028411022504}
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
      upper_body: {phi_b: 1.1266735131710144, dphi_b: 0.43092983838459775, bias: 0.5107207660880575}
      inter_leg: {phi_il: -1.5370612688700112, dphi_il: -0.46881211254225696, bias: 0.701749599320098}
      stance_knee: {phi_k_st: -2.1349980139186573, dphi_k_st: -2.673486332548211, bias: 2.2026216738564983}
      swing_knee: {phi_k_sw: -0.10391030787430644, dphi_k_sw: -0.23799983730672966, bias: 0.1374203563188707}
      stance_ankle: {phi_a_st: -2.589164566483121, dphi_a_st: 0.001260398278128641, bias: -0.3938135827302056}
      swing_ankle: {phi_a_sw: -0.1888639151526893, dphi_a_sw: -0.16034714882219975, bias: 0.054744936964961036}
    init:
      upper_body: {phi_b: 0.4394155571057162, dphi_b: -0.05135776722518246, bias: -0.4466042960608317}
      inter_leg: {phi_il: 0.09164346764724951, dphi_il: 0.8232924109882099, bias: 0.011251482632546096}
      stance_knee: {phi_k_st: -0.0800088805271568, dphi_k_st: -0.0509437149115693, bias: -0.315836743224961}
      swing_knee: {phi_k_sw: -0.2178676749604219, dphi_k_sw: -0.040493228497856526, bias: 0.20749148116783486}
      stance_ankle: {phi_a_st: 0.11100776250767361, dphi_a_st: -0.37329800289958354, bias: -0.04297631690895173}
      swing_ankle: {phi_a_sw: 0.36830283898518057, dphi_a_sw: -0.20827190486328062, bias: -0.03723648749590079}

- generation: 457
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09720805704923022
    learning_rates: {upper_body: 0.12574849917753314, inter_leg: 0.3181976442329464, stance_knee: 0.14892196634049237, swing_knee: 0.2740422170663944, stance_ankle: 0.0652039105894578, swing_ankle: 0.1470564940508637}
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
      upper_body: {phi_b: 1.1255626169996253, dphi_b: 0.4696390197425461, bias: 0.5117566317915435}
      inter_leg: {phi_il: -1.5482685410350756, dphi_il: -0.4839256116444349, bias: 0.7072947211749399}
      stance_knee: {phi_k_st: -2.148894926939441, dphi_k_st: -2.704071907768318, bias: 2.197946558010891}
      swing_knee: {phi_k_sw: -0.11048013153940396, dphi_k_sw: -0.21422558449808243, bias: 0.14789916505514447}
      stance_ankle: {phi_a_st: -2.595162306985943, dphi_a_st: 0.0124279953081893, bias: -0.4051951095876}
      swing_ankle: {phi_a_sw: -0.20617297062938508, dphi_a_sw: -0.2576516062619996, bias: 0.08143631500726062}
    init:
      upper_body: {phi_b: 0.45954916761866277, dphi_b: -0.11605576988650816, bias: -0.47330027259933066}
      inter_leg: {phi_il: 0.11708119741062831, dphi_il: 0.8561466446888147, bias: -0.03334040652840056}
      stance_knee: {phi_k_st: -0.22121217122448034, dphi_k_st: 0.02573932912624355, bias: -0.30330210985236805}
      swing_knee: {phi_k_sw: -0.20165488354605884, dphi_k_sw: -0.002497928052148207, bias: 0.16931321087786227}
      stance_ankle: {phi_a_st: 0.1288699835659785, dphi_a_st: -0.3321439535272875, bias: -0.049389464345618736}
      swing_ankle: {phi_a_sw: 0.32257018110125346, dphi_a_sw: -0.1487212243880147, bias: -0.014122981305451981}

- generation: 458
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29991591935237133
    learning_rates: {upper_body: 0.1640483044756121, inter_leg: 0.323850119974102, stance_knee: 0.14091579039477092, swing_knee: 0.16765188895405664, stance_ankle: 0.01025395533865349, swing_ankle: 0.24518406557690892}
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
      upper_body: {phi_b: 1.1232537047603164, dphi_b: 0.4562676111276333, bias: 0.5180859090669407}
      inter_leg: {phi_il: -1.570621767384273, dphi_il: -0.4400317908767211, bias: 0.6917850843489373}
      stance_knee: {phi_k_st: -2.1422842054827176, dphi_k_st: -2.719379745893732, bias: 2.22056136098632}
      swing_knee: {phi_k_sw: -0.11362539988872733, dphi_k_sw: -0.2279714501943931, bias: 0.1282972558451344}
      stance_ankle: {phi_a_st: -2.5944991426882944, dphi_a_st: 0.015674203065918775, bias: -0.40443519940416545}
      swing_ankle: {phi_a_sw: -0.17285168574709128, dphi_a_sw: -0.26448474486558593, bias: 0.06044965736877279}
    init:
      upper_body: {phi_b: 0.4569893433877615, dphi_b: -0.11276402900229164, bias: -0.46788982425390796}
      inter_leg: {phi_il: 0.1153762792185569, dphi_il: 0.749674527345956, bias: -0.033577754051535694}
      stance_knee: {phi_k_st: -0.21417448631975866, dphi_k_st: -0.07264407388816936, bias: -0.3011090713338589}
      swing_knee: {phi_k_sw: -0.22372811959833044, dphi_k_sw: 0.007613665048661832, bias: 0.17751347005415907}
      stance_ankle: {phi_a_st: 0.12895913204868342, dphi_a_st: -0.350041155279972, bias: -0.04954498018506819}
      swing_ankle: {phi_a_sw: 0.3521374551371937, dphi_a_sw: -0.1388680957255118, bias: -0.033797406854505746}

- generation: 459
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2728566175678685
    learning_rates: {upper_body: 0.11991961425850539, inter_leg: 0.27628689782613847, stance_knee: 0.3109869122271311, swing_knee: 0.2414920464581381, stance_ankle: 0.28178952471565266, swing_ankle: 0.3340901258926239}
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
      upper_body: {phi_b: 1.1245906922053435, dphi_b: 0.4358560549513457, bias: 0.5035436877006841}
      inter_leg: {phi_il: -1.5059679535470876, dphi_il: -0.48787627483144563, bias: 0.7014803712113943}
      stance_knee: {phi_k_st: -2.1310258030179527, dphi_k_st: -2.7083536172619413, bias: 2.206933500755061}
      swing_knee: {phi_k_sw: -0.11571172132206355, dphi_k_sw: -0.22591767290273912, bias: 0.14722345789142016}
      stance_ankle: {phi_a_st: -2.5744386378932704, dphi_a_st: 0.01595556032035076, bias: -0.4214052806847427}
      swing_ankle: {phi_a_sw: -0.16165755501184265, dphi_a_sw: -0.25553039814902756, bias: 0.06412230693616632}
    init:
      upper_body: {phi_b: 0.42588962862234286, dphi_b: -0.07995127780369997, bias: -0.43747261559912587}
      inter_leg: {phi_il: 0.03813941785533353, dphi_il: 0.8867761628271542, bias: -0.10747747972734159}
      stance_knee: {phi_k_st: -0.29140950689150313, dphi_k_st: 0.032859845364420416, bias: -0.2974656722385191}
      swing_knee: {phi_k_sw: -0.19430675667006803, dphi_k_sw: 0.00503190723771498, bias: 0.1690444921821474}
      stance_ankle: {phi_a_st: 0.09075453032257844, dphi_a_st: -0.37820395859945266, bias: -0.025467361751804616}
      swing_ankle: {phi_a_sw: 0.3414946582967503, dphi_a_sw: -0.14932670778377571, bias: -0.0004967439625818519}

- generation: 460
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13182580636691818
    learning_rates: {upper_body: 0.0848907367666879, inter_leg: 0.2287802875224797, stance_knee: 0.19344131304724824, swing_knee: 0.2940978257473865, stance_ankle: 0.003939714367987089, swing_ankle: 0.108152339842664}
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
      upper_body: {phi_b: 1.1134477843276092, dphi_b: 0.43011318090339873, bias: 0.49793056980522044}
      inter_leg: {phi_il: -1.496814755151369, dphi_il: -0.4655669628308923, bias: 0.6853566115275113}
      stance_knee: {phi_k_st: -2.1568804452496275, dphi_k_st: -2.745077060577124, bias: 2.2057884041720426}
      swing_knee: {phi_k_sw: -0.10574039201179304, dphi_k_sw: -0.2056705578988407, bias: 0.14463552224876502}
      stance_ankle: {phi_a_st: -2.557536682839474, dphi_a_st: 0.012410515566369686, bias: -0.3903652041151842}
      swing_ankle: {phi_a_sw: -0.1932255659435342, dphi_a_sw: -0.12898953767283686, bias: 0.07899562988264698}
    init:
      upper_body: {phi_b: 0.4542456729672017, dphi_b: -0.09325797357713361, bias: -0.47559670297541423}
      inter_leg: {phi_il: 0.12409226176623687, dphi_il: 0.8445587596727975, bias: -0.10514453512259105}
      stance_knee: {phi_k_st: -0.22072040080944771, dphi_k_st: -0.038228229948394137, bias: -0.2900525504861648}
      swing_knee: {phi_k_sw: -0.1803217991131391, dphi_k_sw: -0.01438802074365725, bias: 0.19868133775527203}
      stance_ankle: {phi_a_st: 0.14078614542205656, dphi_a_st: -0.3394854334847268, bias: -0.09063988119388981}
      swing_ankle: {phi_a_sw: 0.31826670052563427, dphi_a_sw: -0.1553690916359054, bias: -0.04321327615281717}

- generation: 461
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17917462434450018
    learning_rates: {upper_body: 0.057775204206200165, inter_leg: 0.15277889839502878, stance_knee: 0.039775795685731766, swing_knee: 0.30135328047310855, stance_ankle: 0.006944792411066131, swing_ankle: 0.2394311711787014}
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
      upper_body: {phi_b: 1.1107111077275247, dphi_b: 0.4317681826713518, bias: 0.5074232567974636}
      inter_leg: {phi_il: -1.50398641438008, dphi_il: -0.4624021376049743, bias: 0.6895612559109133}
      stance_knee: {phi_k_st: -2.159387686688419, dphi_k_st: -2.7446036073911397, bias: 2.2064834224916736}
      swing_knee: {phi_k_sw: -0.10772112068291964, dphi_k_sw: -0.23219323689848717, bias: 0.15489871544672276}
      stance_ankle: {phi_a_st: -2.5580354959931633, dphi_a_st: 0.013958849604667844, bias: -0.39047901537748975}
      swing_ankle: {phi_a_sw: -0.1837453881569786, dphi_a_sw: -0.11637039441984479, bias: 0.09929445941119303}
    init:
      upper_body: {phi_b: 0.4575464264628573, dphi_b: -0.0760644643458318, bias: -0.47843097247646116}
      inter_leg: {phi_il: 0.10856693179713496, dphi_il: 0.8074919602905006, bias: -0.1093803106050055}
      stance_knee: {phi_k_st: -0.2191091431559699, dphi_k_st: -0.03830913144436634, bias: -0.2859561322591285}
      swing_knee: {phi_k_sw: -0.27402029783039306, dphi_k_sw: -0.007450809240609459, bias: 0.2293890035125702}
      stance_ankle: {phi_a_st: 0.14120681852753653, dphi_a_st: -0.3449147774152692, bias: -0.09085111502523152}
      swing_ankle: {phi_a_sw: 0.3429428516707021, dphi_a_sw: -0.14932970384141614, bias: -0.02999689886082236}

- generation: 462
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.22663473715401816
    learning_rates: {upper_body: 0.1478422026695736, inter_leg: 0.3167219190756856, stance_knee: 0.05914205907278264, swing_knee: 0.03200690189795487, stance_ankle: 0.07439679164035495, swing_ankle: 0.1936172031820838}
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
      upper_body: {phi_b: 1.1036454040773265, dphi_b: 0.4268530164290668, bias: 0.5156383870328144}
      inter_leg: {phi_il: -1.4463333583620464, dphi_il: -0.45790583081294106, bias: 0.6951706988146539}
      stance_knee: {phi_k_st: -2.1304199312712946, dphi_k_st: -2.710681868839832, bias: 2.200003730033657}
      swing_knee: {phi_k_sw: -0.08757629698842836, dphi_k_sw: -0.2201758909295543, bias: 0.13280167531466666}
      stance_ankle: {phi_a_st: -2.561881499296935, dphi_a_st: 0.01371103507265492, bias: -0.3929832932738031}
      swing_ankle: {phi_a_sw: -0.1946149142165419, dphi_a_sw: -0.12513899119475488, bias: 0.05804410559950686}
    init:
      upper_body: {phi_b: 0.49933018749160346, dphi_b: -0.08170028521581851, bias: -0.4842469094025934}
      inter_leg: {phi_il: 0.06563269940043831, dphi_il: 0.8575851638446378, bias: -0.1230921575625645}
      stance_knee: {phi_k_st: -0.22086531543160343, dphi_k_st: 0.09234824747053778, bias: -0.29488132385538335}
      swing_knee: {phi_k_sw: -0.1844952420550255, dphi_k_sw: -0.01601596683281962, bias: 0.20343473042102853}
      stance_ankle: {phi_a_st: 0.1411552152444251, dphi_a_st: -0.33708843330429866, bias: -0.09158066058266089}
      swing_ankle: {phi_a_sw: 0.37207408851433055, dphi_a_sw: -0.15736889036285082, bias: 0.00015300589708524322}

- generation: 463
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.21706017033423147
    learning_rates: {upper_body: 0.03066669270518902, inter_leg: 0.15466576529657486, stance_knee: 0.15173814554755996, swing_knee: 0.04477199872389849, stance_ankle: 0.1426297189844874, swing_ankle: 0.12726930601994035}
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
      upper_body: {phi_b: 1.1105664729763944, dphi_b: 0.4295631018772973, bias: 0.5074816118528062}
      inter_leg: {phi_il: -1.5124867921629468, dphi_il: -0.49612524872526065, bias: 0.6806503284791184}
      stance_knee: {phi_k_st: -2.1392882375152222, dphi_k_st: -2.7204543409893365, bias: 2.202557249580478}
      swing_knee: {phi_k_sw: -0.10439450902132304, dphi_k_sw: -0.22336799202349736, bias: 0.1673574552979904}
      stance_ankle: {phi_a_st: -2.593986476364798, dphi_a_st: -0.0046992715320566605, bias: -0.39755779948548764}
      swing_ankle: {phi_a_sw: -0.1858354235754336, dphi_a_sw: -0.14269066526996502, bias: 0.05950972383085586}
    init:
      upper_body: {phi_b: 0.5063584126781033, dphi_b: -0.08546665164938967, bias: -0.4886707837339236}
      inter_leg: {phi_il: 0.10772917763089085, dphi_il: 0.8857898740785763, bias: -0.10466803320027468}
      stance_knee: {phi_k_st: -0.23067464018695485, dphi_k_st: -0.05032943927204021, bias: -0.3035755308361487}
      swing_knee: {phi_k_sw: -0.27520613175704295, dphi_k_sw: 0.0064378965290000775, bias: 0.20666185173252202}
      stance_ankle: {phi_a_st: 0.13616216147792262, dphi_a_st: -0.3612493871521339, bias: -0.04253804999597919}
      swing_ankle: {phi_a_sw: 0.3561771999817706, dphi_a_sw: -0.13811814785205834, bias: -0.039709894344329894}

- generation: 464
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.21706017033423147
    learning_rates: {upper_body: 0.03066669270518902, inter_leg: 0.37207067774578106, stance_knee: 0.03548773383674306, swing_knee: 0.04477199872389849, stance_ankle: 0.1426297189844874, swing_ankle: 0.04166964383750372}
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
      upper_body: {phi_b: 1.1039312314846004, dphi_b: 0.4295631018772973, bias: 0.5074816118528062}
      inter_leg: {phi_il: -1.4349728763629885, dphi_il: -0.49612524872526065, bias: 0.6806503284791184}
      stance_knee: {phi_k_st: -2.1392882375152222, dphi_k_st: -2.7204543409893365, bias: 2.202557249580478}
      swing_knee: {phi_k_sw: -0.10439450902132304, dphi_k_sw: -0.21631758456315836, bias: 0.14052018434749713}
      stance_ankle: {phi_a_st: -2.5540027942502284, dphi_a_st: -0.0046992715320566605, bias: -0.38623113319473795}
      swing_ankle: {phi_a_sw: -0.1858354235754336, dphi_a_sw: -0.14261532538130473, bias: 0.05950972383085586}
    init:
      upper_body: {phi_b: 0.4987048917179714, dphi_b: -0.08546665164938967, bias: -0.4886707837339236}
      inter_leg: {phi_il: 0.10771116722888574, dphi_il: 0.8857898740785763, bias: -0.10466803320027468}
      stance_knee: {phi_k_st: -0.23067464018695485, dphi_k_st: -0.05032943927204021, bias: -0.3035755308361487}
      swing_knee: {phi_k_sw: -0.27520613175704295, dphi_k_sw: 0.004470398453337235, bias: 0.21107836778420025}
      stance_ankle: {phi_a_st: 0.158060015809421, dphi_a_st: -0.3612493871521339, bias: -0.07467335608555734}
      swing_ankle: {phi_a_sw: 0.3561771999817706, dphi_a_sw: -0.14546291267070827, bias: -0.039709894344329894}

- generation: 465
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20019848618337632
    learning_rates: {upper_body: 0.030354680929565458, inter_leg: 0.3463376504565481, stance_knee: 0.010021634071399704, swing_knee: 0.05127438964157131, stance_ankle: 0.1340558110731398, swing_ankle: 0.10279337657814827}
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
      upper_body: {phi_b: 1.1048741399516395, dphi_b: 0.42761820622653895, bias: 0.506745360547364}
      inter_leg: {phi_il: -1.4179881524181592, dphi_il: -0.491702749760942, bias: 0.6831395312463894}
      stance_knee: {phi_k_st: -2.140124377605268, dphi_k_st: -2.7210237331984177, bias: 2.202236851376577}
      swing_knee: {phi_k_sw: -0.10635683012384253, dphi_k_sw: -0.22163050222936345, bias: 0.13626091349982683}
      stance_ankle: {phi_a_st: -2.561210494369481, dphi_a_st: -0.0033653269397701385, bias: -0.38187296420059574}
      swing_ankle: {phi_a_sw: -0.18509131525678138, dphi_a_sw: -0.1431011205867628, bias: 0.05661898572762884}
    init:
      upper_body: {phi_b: 0.49609496440734047, dphi_b: -0.08363443415561082, bias: -0.4870336420589293}
      inter_leg: {phi_il: 0.11149522332912037, dphi_il: 0.8703297225157784, bias: -0.09552691559552325}
      stance_knee: {phi_k_st: -0.23087892260532658, dphi_k_st: -0.0505440917987598, bias: -0.3037119398555423}
      swing_knee: {phi_k_sw: -0.2780393370162835, dphi_k_sw: 0.0051110290531128765, bias: 0.21223262981430965}
      stance_ankle: {phi_a_st: 0.14103055898958256, dphi_a_st: -0.3550498820329094, bias: -0.07567293920067651}
      swing_ankle: {phi_a_sw: 0.35111775339489953, dphi_a_sw: -0.14877588682718734, bias: -0.0424443342938139}

- generation: 466
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2085966629143824
    learning_rates: {upper_body: 0.05742789342915709, inter_leg: 0.20804679319999433, stance_knee: 0.011019400053259819, swing_knee: 0.15765113936624695, stance_ankle: 0.2192438581304052, swing_ankle: 0.06591867335131887}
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
      upper_body: {phi_b: 1.1391570943781264, dphi_b: 0.4307765837795464, bias: 0.5083966381045467}
      inter_leg: {phi_il: -1.429909062805089, dphi_il: -0.4438907289052208, bias: 0.6892327892362818}
      stance_knee: {phi_k_st: -2.1382475953580444, dphi_k_st: -2.7198711039768093, bias: 2.2030713984664927}
      swing_knee: {phi_k_sw: -0.11591156405667674, dphi_k_sw: -0.2021638627647444, bias: 0.14997307378820435}
      stance_ankle: {phi_a_st: -2.571606029313572, dphi_a_st: 0.019320661391689052, bias: -0.3797007791452677}
      swing_ankle: {phi_a_sw: -0.18709882170759876, dphi_a_sw: -0.1445734976328054, bias: 0.05731036236401909}
    init:
      upper_body: {phi_b: 0.5084108578298626, dphi_b: -0.08635946585812578, bias: -0.4935472023259584}
      inter_leg: {phi_il: 0.1306039191659737, dphi_il: 0.8242212176453754, bias: -0.10565458691971923}
      stance_knee: {phi_k_st: -0.23116826053640555, dphi_k_st: -0.05202101444411651, bias: -0.30283637901961447}
      swing_knee: {phi_k_sw: -0.26282666880363, dphi_k_sw: -0.08337686918661903, bias: 0.20697579722708934}
      stance_ankle: {phi_a_st: 0.12258807684562516, dphi_a_st: -0.34119469148818055, bias: -0.08858695582361582}
      swing_ankle: {phi_a_sw: 0.3539821447121387, dphi_a_sw: -0.14653659395737928, bias: -0.04382866410436849}

- generation: 467
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14331882306351335
    learning_rates: {upper_body: 0.14093898480885797, inter_leg: 0.24374978362486469, stance_knee: 0.05384722002377711, swing_knee: 0.012770047835322651, stance_ankle: 0.06322584357993537, swing_ankle: 0.07667790682219855}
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
      upper_body: {phi_b: 1.0710825735432992, dphi_b: 0.4175940264897199, bias: 0.5119803960006646}
      inter_leg: {phi_il: -1.430292901923285, dphi_il: -0.5142990483454519, bias: 0.7124924385875995}
      stance_knee: {phi_k_st: -2.170402344656443, dphi_k_st: -2.7044583536675426, bias: 2.1981814511509206}
      swing_knee: {phi_k_sw: -0.09224531505938899, dphi_k_sw: -0.24120171271559276, bias: 0.15396477766566077}
      stance_ankle: {phi_a_st: -2.58565962837612, dphi_a_st: -0.015862788884155106, bias: -0.3922607921021659}
      swing_ankle: {phi_a_sw: -0.16030585665441274, dphi_a_sw: -0.22532133690194897, bias: 0.07262595326773354}
    init:
      upper_body: {phi_b: 0.5112646350267774, dphi_b: -0.07713082707947735, bias: -0.4289998540377725}
      inter_leg: {phi_il: 0.030340822981156607, dphi_il: 0.7904910936750579, bias: -0.11935038864836604}
      stance_knee: {phi_k_st: -0.21910302395382422, dphi_k_st: 0.09360599674693937, bias: -0.2870741458963923}
      swing_knee: {phi_k_sw: -0.21644065900381573, dphi_k_sw: -0.021416728652000522, bias: 0.2107954192922334}
      stance_ankle: {phi_a_st: 0.10580841312790593, dphi_a_st: -0.27863056590535223, bias: -0.07731805908615455}
      swing_ankle: {phi_a_sw: 0.3475524216161018, dphi_a_sw: -0.19210643746432504, bias: -0.04837316036284146}

- generation: 468
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.36989247157117977
    learning_rates: {upper_body: 0.009109558317563153, inter_leg: 0.5983977653896712, stance_knee: 0.08193274522597911, swing_knee: 0.19210889628586403, stance_ankle: 0.23225759920455524, swing_ankle: 0.13324491103266184}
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
      upper_body: {phi_b: 1.10593620266252, dphi_b: 0.4271389641300682, bias: 0.5130352451242793}
      inter_leg: {phi_il: -1.4491439424554817, dphi_il: -0.501976954936479, bias: 0.6771518495232018}
      stance_knee: {phi_k_st: -2.106034199026287, dphi_k_st: -2.690779831499623, bias: 2.1837767609746748}
      swing_knee: {phi_k_sw: -0.07280732074682002, dphi_k_sw: -0.21516538761554277, bias: 0.1385863059377803}
      stance_ankle: {phi_a_st: -2.532660344301589, dphi_a_st: 0.008621785356152486, bias: -0.3428026356446244}
      swing_ankle: {phi_a_sw: -0.18476781578759724, dphi_a_sw: -0.2239357343609925, bias: 0.07340031031704282}
    init:
      upper_body: {phi_b: 0.5001894938386117, dphi_b: -0.077387195946915, bias: -0.4272937705664241}
      inter_leg: {phi_il: 0.15941086431674645, dphi_il: 0.8301010806432382, bias: -0.13058693157900594}
      stance_knee: {phi_k_st: -0.20780858559030826, dphi_k_st: -0.05946995874655319, bias: -0.2935554693314882}
      swing_knee: {phi_k_sw: -0.22022923398558547, dphi_k_sw: 0.02397131920319785, bias: 0.21429964656470815}
      stance_ankle: {phi_a_st: 0.15490169437226609, dphi_a_st: -0.385847418021654, bias: -0.07999367759970998}
      swing_ankle: {phi_a_sw: 0.34326622062720197, dphi_a_sw: -0.08449491081553827, bias: -0.05446350779081431}

- generation: 469
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.27953185208523657
    learning_rates: {upper_body: 0.1159699558980398, inter_leg: 0.1285871591955388, stance_knee: 0.044801193532228833, swing_knee: 0.1287976834658029, stance_ankle: 0.10476699928766647, swing_ankle: 0.08513870285181892}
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
      upper_body: {phi_b: 1.116237776684128, dphi_b: 0.4281395833692924, bias: 0.4958016816737026}
      inter_leg: {phi_il: -1.4864987031256025, dphi_il: -0.4772207189064976, bias: 0.6644725161868748}
      stance_knee: {phi_k_st: -2.145469100099337, dphi_k_st: -2.713530906499933, bias: 2.19986315952168}
      swing_knee: {phi_k_sw: -0.10880606470466524, dphi_k_sw: -0.23039771230547748, bias: 0.14986989649815285}
      stance_ankle: {phi_a_st: -2.5360491020788176, dphi_a_st: 0.005287325630269479, bias: -0.3894160779636591}
      swing_ankle: {phi_a_sw: -0.1939635254894425, dphi_a_sw: -0.13212008030386416, bias: 0.06007428680900302}
    init:
      upper_body: {phi_b: 0.5219429965542621, dphi_b: -0.08678396327162716, bias: -0.4951129156732796}
      inter_leg: {phi_il: 0.1710160916132127, dphi_il: 0.9554855572746435, bias: -0.12327319974886672}
      stance_knee: {phi_k_st: -0.23402846187670487, dphi_k_st: -0.06206093531711585, bias: -0.298620519606932}
      swing_knee: {phi_k_sw: -0.26803041509613423, dphi_k_sw: 0.01934173619749053, bias: 0.19964347419111556}
      stance_ankle: {phi_a_st: 0.13937772827908287, dphi_a_st: -0.3424966456630298, bias: -0.08544151940320686}
      swing_ankle: {phi_a_sw: 0.35795671212751495, dphi_a_sw: -0.14494788947319842, bias: -0.04073403746849102}

- generation: 470
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23808733574577295
    learning_rates: {upper_body: 0.22336490775616985, inter_leg: 0.21434106350950255, stance_knee: 0.1617937722164034, swing_knee: 0.3554444648673841, stance_ankle: 0.2131293624944124, swing_ankle: 0.11444774708229959}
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
      upper_body: {phi_b: 1.1039999467518706, dphi_b: 0.43735829540900384, bias: 0.5061941698496413}
      inter_leg: {phi_il: -1.5509179257782417, dphi_il: -0.43926766736186657, bias: 0.7030728565908783}
      stance_knee: {phi_k_st: -2.1378415114237095, dphi_k_st: -2.718488000830737, bias: 2.1973294208982743}
      swing_knee: {phi_k_sw: -0.0998401081589286, dphi_k_sw: -0.19663926595283945, bias: 0.13808884590992748}
      stance_ankle: {phi_a_st: -2.556396706040482, dphi_a_st: 0.011827741244231728, bias: -0.39894041002262565}
      swing_ankle: {phi_a_sw: -0.18515103937422708, dphi_a_sw: -0.1463859692220489, bias: 0.05767368497698192}
    init:
      upper_body: {phi_b: 0.49894011183572534, dphi_b: -0.017556239164130086, bias: -0.49010645225736527}
      inter_leg: {phi_il: 0.11431199518639293, dphi_il: 0.8427933573622122, bias: -0.09551192438168271}
      stance_knee: {phi_k_st: -0.2258448411758, dphi_k_st: -0.051816084145766675, bias: -0.29802444696757496}
      swing_knee: {phi_k_sw: -0.16634394185300266, dphi_k_sw: 0.013458964077666384, bias: 0.19414090528550554}
      stance_ankle: {phi_a_st: 0.14267878871146683, dphi_a_st: -0.3398683717895066, bias: -0.10109425894455695}
      swing_ankle: {phi_a_sw: 0.36133448367315346, dphi_a_sw: -0.13999168608633722, bias: -0.050375407721322575}

- generation: 471
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14817337007108441
    learning_rates: {upper_body: 0.016773187567191462, inter_leg: 0.420166481652949, stance_knee: 0.013021527813531966, swing_knee: 0.020359753111222442, stance_ankle: 0.22218961829643655, swing_ankle: 0.014511623149759702}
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
      upper_body: {phi_b: 1.1052515939513616, dphi_b: 0.42390911313999796, bias: 0.5039144115743812}
      inter_leg: {phi_il: -1.364283585365665, dphi_il: -0.5036723048121502, bias: 0.6778937206842354}
      stance_knee: {phi_k_st: -2.1380383623561245, dphi_k_st: -2.719708833222511, bias: 2.200898376649481}
      swing_knee: {phi_k_sw: -0.11277974697665773, dphi_k_sw: -0.22125651586632542, bias: 0.15132858672107874}
      stance_ankle: {phi_a_st: -2.546631100210222, dphi_a_st: -0.032775631730462856, bias: -0.39241116457305736}
      swing_ankle: {phi_a_sw: -0.1852730308865848, dphi_a_sw: -0.13577282996820245, bias: 0.058824854551092744}
    init:
      upper_body: {phi_b: 0.49743996884861846, dphi_b: -0.08941472720544258, bias: -0.4837576523443489}
      inter_leg: {phi_il: 0.19027949532828628, dphi_il: 0.9227849171543033, bias: -0.12685873332237324}
      stance_knee: {phi_k_st: -0.23300257612059225, dphi_k_st: -0.051187681080750336, bias: -0.3015320804747425}
      swing_knee: {phi_k_sw: -0.26704369557088314, dphi_k_sw: 0.014764172012992, bias: 0.1992350182536981}
      stance_ankle: {phi_a_st: 0.18407441938776947, dphi_a_st: -0.3909774225736631, bias: -0.0941105903184674}
      swing_ankle: {phi_a_sw: 0.356340360543101, dphi_a_sw: -0.15012888099364524, bias: -0.04389317097250619}

- generation: 472
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0208370340071758
    learning_rates: {upper_body: 0.009662098228244102, inter_leg: 0.4266797377089418, stance_knee: 0.14477633759297032, swing_knee: 0.13152618460345183, stance_ankle: 0.05483836319445107, swing_ankle: 0.14251344209953412}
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
      upper_body: {phi_b: 1.1161799433628825, dphi_b: 0.4570586843158218, bias: 0.4926377086759876}
      inter_leg: {phi_il: -1.4414141650577794, dphi_il: -0.5254507665476889, bias: 0.7036417117174134}
      stance_knee: {phi_k_st: -2.106502520255425, dphi_k_st: -2.7157149893914734, bias: 2.1736005802747185}
      swing_knee: {phi_k_sw: -0.11296702125738828, dphi_k_sw: -0.18848475036478995, bias: 0.14531252251630164}
      stance_ankle: {phi_a_st: -2.5759350933387997, dphi_a_st: 0.022517228028966635, bias: -0.3950739705604537}
      swing_ankle: {phi_a_sw: -0.18040967988618206, dphi_a_sw: -0.13167626061388876, bias: 0.054870541122028}
    init:
      upper_body: {phi_b: 0.4508071845443775, dphi_b: -0.030489377268445538, bias: -0.45886622881709505}
      inter_leg: {phi_il: 0.15014687447473454, dphi_il: 0.8133595718567876, bias: -0.0462300724511306}
      stance_knee: {phi_k_st: -0.2326771161747621, dphi_k_st: 0.07873120502429039, bias: -0.2973852741767813}
      swing_knee: {phi_k_sw: -0.2591649394974905, dphi_k_sw: -0.01381513054060172, bias: 0.19271040165814665}
      stance_ankle: {phi_a_st: 0.1207016638176211, dphi_a_st: -0.35597367439621025, bias: -0.038494173284625934}
      swing_ankle: {phi_a_sw: 0.33333426309169234, dphi_a_sw: -0.12431667161875602, bias: 0.010010280526778175}

- generation: 473
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2976880770421042
    learning_rates: {upper_body: 0.07739520645829973, inter_leg: 0.25253379942347876, stance_knee: 0.14266269403618237, swing_knee: 0.05939442202579057, stance_ankle: 0.29666778822728557, swing_ankle: 0.23022229236449662}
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
      upper_body: {phi_b: 1.1100652322163307, dphi_b: 0.3996661188617024, bias: 0.48505156881024775}
      inter_leg: {phi_il: -1.5674460901187017, dphi_il: -0.4308824336450308, bias: 0.7074791556205475}
      stance_knee: {phi_k_st: -2.184286058222704, dphi_k_st: -2.709385462692953, bias: 2.193586138514002}
      swing_knee: {phi_k_sw: -0.12760856622989658, dphi_k_sw: -0.21225358748785406, bias: 0.13155922622928987}
      stance_ankle: {phi_a_st: -2.5617557259364783, dphi_a_st: 0.029911515973448894, bias: -0.37376610885558054}
      swing_ankle: {phi_a_sw: -0.16761124041997488, dphi_a_sw: -0.15647083971468573, bias: 0.04720046325328429}
    init:
      upper_body: {phi_b: 0.5110368598501577, dphi_b: -0.08601600260115218, bias: -0.4995655026964497}
      inter_leg: {phi_il: 0.049747837676677384, dphi_il: 0.8613084415417729, bias: -0.10745893468812975}
      stance_knee: {phi_k_st: -0.21860938231505367, dphi_k_st: -0.04647343975824558, bias: -0.2738796437248217}
      swing_knee: {phi_k_sw: -0.22992486014699076, dphi_k_sw: -0.01940390853171308, bias: 0.21923667455897772}
      stance_ankle: {phi_a_st: 0.09942149284273481, dphi_a_st: -0.3458569052304274, bias: -0.07286373453443373}
      swing_ankle: {phi_a_sw: 0.34699384112481585, dphi_a_sw: -0.1839091036613562, bias: -0.019976048840316972}

- generation: 474
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2655965717323116
    learning_rates: {upper_body: 0.09386766965012766, inter_leg: 0.20282609622762543, stance_knee: 0.3351840726272045, swing_knee: 0.13449596910035808, stance_ankle: 0.300754455084069, swing_ankle: 0.19162367691903992}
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
      upper_body: {phi_b: 1.1080515082087992, dphi_b: 0.4615956125311565, bias: 0.5257681806303811}
      inter_leg: {phi_il: -1.5710051336294963, dphi_il: -0.429690605689048, bias: 0.7055429768909781}
      stance_knee: {phi_k_st: -2.1755967238353513, dphi_k_st: -2.7048833865855726, bias: 2.203481467593463}
      swing_knee: {phi_k_sw: -0.09617478287755121, dphi_k_sw: -0.2136396136264247, bias: 0.13444517360896843}
      stance_ankle: {phi_a_st: -2.562345563349032, dphi_a_st: -0.02446726158364527, bias: -0.3712022738674763}
      swing_ankle: {phi_a_sw: -0.2038449634387352, dphi_a_sw: -0.1662404685378743, bias: 0.03621376938737275}
    init:
      upper_body: {phi_b: 0.5098419868030158, dphi_b: -0.019822668602437657, bias: -0.48022269495893344}
      inter_leg: {phi_il: 0.05153417823311565, dphi_il: 0.8415705668990722, bias: -0.11656932385721687}
      stance_knee: {phi_k_st: -0.21516757682886012, dphi_k_st: -0.06383212423033499, bias: -0.29145663386618326}
      swing_knee: {phi_k_sw: -0.1990090480698294, dphi_k_sw: -0.021402136763989523, bias: 0.22094524259427764}
      stance_ankle: {phi_a_st: 0.10926084319316039, dphi_a_st: -0.3715490837269588, bias: -0.08349679818407067}
      swing_ankle: {phi_a_sw: 0.36334386184139617, dphi_a_sw: -0.19700015241813246, bias: -0.04594813334670254}

- generation: 475
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17993999091368745
    learning_rates: {upper_body: 0.07384254962143048, inter_leg: 0.2952558019620956, stance_knee: 0.2293456799319023, swing_knee: 0.12252895876417816, stance_ankle: 0.03729018510551637, swing_ankle: 0.09882473796205658}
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
      upper_body: {phi_b: 1.1328435811714581, dphi_b: 0.4195953212610362, bias: 0.5299881069767174}
      inter_leg: {phi_il: -1.5202216948626683, dphi_il: -0.4219877107240591, bias: 0.6896362458034253}
      stance_knee: {phi_k_st: -2.1781501279274145, dphi_k_st: -2.7323526665353834, bias: 2.1849230763684178}
      swing_knee: {phi_k_sw: -0.07878869370136168, dphi_k_sw: -0.18706680322790278, bias: 0.13290748848897904}
      stance_ankle: {phi_a_st: -2.5819308799822314, dphi_a_st: 0.0011827462330608442, bias: -0.40878052931004516}
      swing_ankle: {phi_a_sw: -0.18805869728775515, dphi_a_sw: -0.13797432052595274, bias: 0.05423449807138347}
    init:
      upper_body: {phi_b: 0.4585465060616769, dphi_b: -0.08888239183340271, bias: -0.4435356541606521}
      inter_leg: {phi_il: 0.07447886554740589, dphi_il: 0.8132514837947269, bias: -0.03463245244218067}
      stance_knee: {phi_k_st: -0.2004568141865535, dphi_k_st: -0.036120268974994575, bias: -0.2931990748839049}
      swing_knee: {phi_k_sw: -0.27440714878961014, dphi_k_sw: -0.032933082257553606, bias: 0.2038888443730289}
      stance_ankle: {phi_a_st: 0.12037793524082693, dphi_a_st: -0.4305329646791086, bias: -0.08060341830794353}
      swing_ankle: {phi_a_sw: 0.3412213576571341, dphi_a_sw: -0.14615419609228034, bias: -0.04054958446154993}

- generation: 476
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.24523719581911987
    learning_rates: {upper_body: 0.02310843966019847, inter_leg: 0.16525428559517394, stance_knee: 0.2542998559840184, swing_knee: 0.0771760151856638, stance_ankle: 0.2994814670849234, swing_ankle: 0.058089308344613746}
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
      upper_body: {phi_b: 1.1331333457416823, dphi_b: 0.4174590867702879, bias: 0.5114511968546052}
      inter_leg: {phi_il: -1.5489291339626814, dphi_il: -0.4455656967916038, bias: 0.6972935445442459}
      stance_knee: {phi_k_st: -2.191901505672833, dphi_k_st: -2.7322246822989222, bias: 2.2293599359957263}
      swing_knee: {phi_k_sw: -0.1259342659718621, dphi_k_sw: -0.20736134149359847, bias: 0.14562692025198165}
      stance_ankle: {phi_a_st: -2.585631805347778, dphi_a_st: 0.039975383087761406, bias: -0.3994540572142122}
      swing_ankle: {phi_a_sw: -0.18235616534772606, dphi_a_sw: -0.13527652177992727, bias: 0.03924745717153654}
    init:
      upper_body: {phi_b: 0.5231498464867148, dphi_b: -0.05791891687025093, bias: -0.4871627993303611}
      inter_leg: {phi_il: 0.0763981074799676, dphi_il: 0.761105039308057, bias: -0.0674140382094693}
      stance_knee: {phi_k_st: -0.17993783437853847, dphi_k_st: -0.09799278498449884, bias: -0.28955684951959965}
      swing_knee: {phi_k_sw: -0.24524050642891473, dphi_k_sw: 0.026435476507013358, bias: 0.2092596747864118}
      stance_ankle: {phi_a_st: 0.11237948370205231, dphi_a_st: -0.2982768800502843, bias: -0.09345283490682621}
      swing_ankle: {phi_a_sw: 0.35040252725529675, dphi_a_sw: -0.1344629836762198, bias: -0.03709313207647957}

- generation: 477
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23824671440940323
    learning_rates: {upper_body: 0.14713494083978265, inter_leg: 0.32277624691098405, stance_knee: 0.005857439810565364, swing_knee: 0.032817306910260996, stance_ankle: 0.04494199167490097, swing_ankle: 0.4384930763667009}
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
      upper_body: {phi_b: 1.0883771330876222, dphi_b: 0.42642448314715375, bias: 0.5069732552756819}
      inter_leg: {phi_il: -1.596735059033094, dphi_il: -0.43601247014099215, bias: 0.6954243495792694}
      stance_knee: {phi_k_st: -2.177878615986927, dphi_k_st: -2.7263593307354452, bias: 2.249749657341429}
      swing_knee: {phi_k_sw: -0.09181060970378842, dphi_k_sw: -0.23957227769601677, bias: 0.16648822715531209}
      stance_ankle: {phi_a_st: -2.575657857504416, dphi_a_st: 0.0008170449091926548, bias: -0.4022673879406153}
      swing_ankle: {phi_a_sw: -0.19589491760183242, dphi_a_sw: -0.14173538918033246, bias: 0.06173861641303622}
    init:
      upper_body: {phi_b: 0.4284582858126624, dphi_b: -0.08777034425245064, bias: -0.4888136430124407}
      inter_leg: {phi_il: 0.04146287599841675, dphi_il: 0.8663852009072427, bias: -0.02839757848856423}
      stance_knee: {phi_k_st: -0.20598204605762455, dphi_k_st: -0.011810864850808915, bias: -0.2834398399528685}
      swing_knee: {phi_k_sw: -0.264386402367997, dphi_k_sw: -0.10734193800483033, bias: 0.19408731843424482}
      stance_ankle: {phi_a_st: 0.1339367314925361, dphi_a_st: -0.42450144174069876, bias: -0.10109586358732607}
      swing_ankle: {phi_a_sw: 0.3642565982943485, dphi_a_sw: -0.08587841628650912, bias: -0.10498051244201469}

- generation: 478
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.35005078723240785
    learning_rates: {upper_body: 0.001039357046074437, inter_leg: 0.08079057241853926, stance_knee: 0.41722759867842674, swing_knee: 0.06195487229281852, stance_ankle: 0.13287679042632072, swing_ankle: 0.22139770365178546}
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
      upper_body: {phi_b: 1.1456266604105878, dphi_b: 0.41277719905292914, bias: 0.5079170703474496}
      inter_leg: {phi_il: -1.5739533883236279, dphi_il: -0.49722412242823383, bias: 0.7057849971919589}
      stance_knee: {phi_k_st: -2.1326061342375326, dphi_k_st: -2.6972744056174096, bias: 2.169465696753472}
      swing_knee: {phi_k_sw: -0.0887207829269418, dphi_k_sw: -0.20649123742809852, bias: 0.13553804000079628}
      stance_ankle: {phi_a_st: -2.6084839681276133, dphi_a_st: 0.01647774752137686, bias: -0.39479630835234764}
      swing_ankle: {phi_a_sw: -0.22738906189535826, dphi_a_sw: -0.15239447000707684, bias: 0.050726092246067674}
    init:
      upper_body: {phi_b: 0.5308702782121677, dphi_b: -0.09269139193900384, bias: -0.48529121865399577}
      inter_leg: {phi_il: 0.11815451651249949, dphi_il: 0.8192167311236407, bias: -0.07067648461418492}
      stance_knee: {phi_k_st: -0.2384144371354962, dphi_k_st: -0.09695442958123895, bias: -0.28425080693660953}
      swing_knee: {phi_k_sw: -0.2744607840739891, dphi_k_sw: 0.01657597387551183, bias: 0.22284829614518928}
      stance_ankle: {phi_a_st: 0.1353717808390786, dphi_a_st: -0.3423429693242335, bias: -0.10754475926893854}
      swing_ankle: {phi_a_sw: 0.4064868947759738, dphi_a_sw: -0.15112161725248857, bias: -0.03534067659547607}

- generation: 479
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.194843125357512
    learning_rates: {upper_body: 0.06070485107979741, inter_leg: 0.44583999738174696, stance_knee: 0.44761404912814373, swing_knee: 0.00365268034241209, stance_ankle: 0.22300310939012807, swing_ankle: 0.04414172922733296}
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
      upper_body: {phi_b: 1.1346405234368755, dphi_b: 0.49089571072435256, bias: 0.4949540177731103}
      inter_leg: {phi_il: -1.616905188630207, dphi_il: -0.4733057743067455, bias: 0.7278596008762159}
      stance_knee: {phi_k_st: -2.2028736640686963, dphi_k_st: -2.6748231041321704, bias: 2.2443760850877648}
      swing_knee: {phi_k_sw: -0.11495965612055133, dphi_k_sw: -0.24075298031061934, bias: 0.14706452801987965}
      stance_ankle: {phi_a_st: -2.582368707006504, dphi_a_st: -0.0025067817442784995, bias: -0.38823122417224926}
      swing_ankle: {phi_a_sw: -0.18034835201642535, dphi_a_sw: -0.13345920633746186, bias: 0.05782734007856734}
    init:
      upper_body: {phi_b: 0.5197822271241753, dphi_b: -0.011657972503119125, bias: -0.49099818276489476}
      inter_leg: {phi_il: 0.08869635994936502, dphi_il: 0.8480420714949854, bias: -0.07503953988012975}
      stance_knee: {phi_k_st: -0.20694733307271676, dphi_k_st: -0.05079751819920368, bias: -0.3069783237577891}
      swing_knee: {phi_k_sw: -0.25271230926845023, dphi_k_sw: -0.10384965750889483, bias: 0.1968683054703883}
      stance_ankle: {phi_a_st: 0.14177013989460513, dphi_a_st: -0.42264898660866584, bias: -0.07359535398155219}
      swing_ankle: {phi_a_sw: 0.35110236631657155, dphi_a_sw: -0.13377369462357264, bias: -0.033345821680588694}

- generation: 480
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23552812427061837
    learning_rates: {upper_body: 0.06781686618744602, inter_leg: 0.1796999268488216, stance_knee: 0.26071347055100524, swing_knee: 0.14734383449020227, stance_ankle: 0.16602165316365433, swing_ankle: 0.14768886817764332}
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
      upper_body: {phi_b: 1.1480709890361633, dphi_b: 0.4382044186995497, bias: 0.5309465006396623}
      inter_leg: {phi_il: -1.5685493574618947, dphi_il: -0.4658272538228911, bias: 0.7143448965748658}
      stance_knee: {phi_k_st: -2.1457356014074582, dphi_k_st: -2.735365306463677, bias: 2.191519897631324}
      swing_knee: {phi_k_sw: -0.13137111194434908, dphi_k_sw: -0.2225557463562146, bias: 0.14108984695279675}
      stance_ankle: {phi_a_st: -2.591080948090824, dphi_a_st: 0.0159337957973263, bias: -0.3675489858113275}
      swing_ankle: {phi_a_sw: -0.14952444322914415, dphi_a_sw: -0.1536377294850931, bias: 0.05623979110845486}
    init:
      upper_body: {phi_b: 0.5124993614733679, dphi_b: -0.0538599748758134, bias: -0.44321062239252795}
      inter_leg: {phi_il: 0.11338505457036738, dphi_il: 0.8304573839215409, bias: -0.03684927413827322}
      stance_knee: {phi_k_st: -0.2573350075486116, dphi_k_st: 0.0015378368368198338, bias: -0.32087727356846907}
      swing_knee: {phi_k_sw: -0.24461789654114557, dphi_k_sw: 0.025697469288336397, bias: 0.18484490946581492}
      stance_ankle: {phi_a_st: 0.1137018645560987, dphi_a_st: -0.3167531456851193, bias: -0.10392317293442645}
      swing_ankle: {phi_a_sw: 0.3811130954250082, dphi_a_sw: -0.20295819355532715, bias: -0.05181424805667281}

- generation: 481
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1868092386454163
    learning_rates: {upper_body: 0.06426424302185631, inter_leg: 0.1702110401590825, stance_knee: 0.037743436684981944, swing_knee: 0.09519438455827893, stance_ankle: 0.029001682369809795, swing_ankle: 0.07223163792996791}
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
      upper_body: {phi_b: 1.1121565979343866, dphi_b: 0.42087832024217137, bias: 0.5385451195297939}
      inter_leg: {phi_il: -1.5248074542169787, dphi_il: -0.3870704438331868, bias: 0.7145149716523564}
      stance_knee: {phi_k_st: -2.18033005573998, dphi_k_st: -2.7077045421861423, bias: 2.2253963915646535}
      swing_knee: {phi_k_sw: -0.11985145370221291, dphi_k_sw: -0.23376491605225413, bias: 0.13870179940133487}
      stance_ankle: {phi_a_st: -2.5993086030061554, dphi_a_st: -0.0034212109904352976, bias: -0.37957541396630934}
      swing_ankle: {phi_a_sw: -0.18136013726849798, dphi_a_sw: -0.1527304247047651, bias: 0.0652026926715083}
    init:
      upper_body: {phi_b: 0.515199900426207, dphi_b: -0.07305438736458342, bias: -0.43601309438899116}
      inter_leg: {phi_il: 0.09612069974549553, dphi_il: 0.7993699666161463, bias: -0.05339542685411128}
      stance_knee: {phi_k_st: -0.2102828127385894, dphi_k_st: -0.03782751237600188, bias: -0.27671772103758346}
      swing_knee: {phi_k_sw: -0.2608771168888976, dphi_k_sw: -0.10005143256002497, bias: 0.21197465268756338}
      stance_ankle: {phi_a_st: 0.13767104801331553, dphi_a_st: -0.42505018116121723, bias: -0.078369997652601}
      swing_ankle: {phi_a_sw: 0.3840406398216231, dphi_a_sw: -0.20048483179421753, bias: -0.04387584062470403}

- generation: 482
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3379390558943761
    learning_rates: {upper_body: 0.018522582087156486, inter_leg: 0.3011210896844451, stance_knee: 0.4262893883797348, swing_knee: 0.06912779205307024, stance_ankle: 0.14714425349438717, swing_ankle: 0.13356719085375038}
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
      upper_body: {phi_b: 1.138062843950807, dphi_b: 0.44441292489774054, bias: 0.5316614052916051}
      inter_leg: {phi_il: -1.5200620573732955, dphi_il: -0.44495912178699826, bias: 0.6795455705052271}
      stance_knee: {phi_k_st: -2.1554040561711876, dphi_k_st: -2.700739754597457, bias: 2.215576624569885}
      swing_knee: {phi_k_sw: -0.11380579868279159, dphi_k_sw: -0.18590823413249905, bias: 0.144125789679436}
      stance_ankle: {phi_a_st: -2.6044080806790144, dphi_a_st: -0.025097462310409182, bias: -0.3827587037221206}
      swing_ankle: {phi_a_sw: -0.19800157538949273, dphi_a_sw: -0.1445239397097534, bias: 0.07220492633169388}
    init:
      upper_body: {phi_b: 0.5085981649408459, dphi_b: -0.00964489065439018, bias: -0.43918581977970844}
      inter_leg: {phi_il: 0.06237630112908356, dphi_il: 0.8548695203517324, bias: 0.012818580870395599}
      stance_knee: {phi_k_st: -0.2145508868046199, dphi_k_st: -0.07889277340628595, bias: -0.2808360019570422}
      swing_knee: {phi_k_sw: -0.2484425269203143, dphi_k_sw: -0.02054029534849608, bias: 0.1924199676537001}
      stance_ankle: {phi_a_st: 0.10916391422389084, dphi_a_st: -0.3061687986265706, bias: -0.08580796207725938}
      swing_ankle: {phi_a_sw: 0.37009726013371513, dphi_a_sw: -0.14618071818740921, bias: -0.034324232343503035}

- generation: 483
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29265986212836653
    learning_rates: {upper_body: 0.04604896122901627, inter_leg: 0.031170108878740936, stance_knee: 0.30372524856505523, swing_knee: 0.017581880746927465, stance_ankle: 0.01353260898760899, swing_ankle: 0.20157125871517334}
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
      upper_body: {phi_b: 1.1298924335984855, dphi_b: 0.41857983863099885, bias: 0.5252589119279272}
      inter_leg: {phi_il: -1.5047457196678713, dphi_il: -0.43653705043733804, bias: 0.7014471946048708}
      stance_knee: {phi_k_st: -2.153651738996513, dphi_k_st: -2.7056823909514023, bias: 2.222655770616457}
      swing_knee: {phi_k_sw: -0.11183211238317882, dphi_k_sw: -0.23168864989578603, bias: 0.13257939517987552}
      stance_ankle: {phi_a_st: -2.6031163487373434, dphi_a_st: 0.003352046880073721, bias: -0.36591311343722643}
      swing_ankle: {phi_a_sw: -0.19623784595408236, dphi_a_sw: -0.16635567026693202, bias: 0.03899419039874897}
    init:
      upper_body: {phi_b: 0.45134987726543235, dphi_b: -0.05400645198995673, bias: -0.4299188023644495}
      inter_leg: {phi_il: 0.24230451735484612, dphi_il: 0.8472676243465437, bias: -0.06506143605925202}
      stance_knee: {phi_k_st: -0.22991943514705732, dphi_k_st: -0.03028911743642221, bias: -0.2776909134575389}
      swing_knee: {phi_k_sw: -0.24992637590791134, dphi_k_sw: -0.05103234299590444, bias: 0.20283782426965566}
      stance_ankle: {phi_a_st: 0.14579907025283617, dphi_a_st: -0.33099806362118483, bias: -0.061524574846476346}
      swing_ankle: {phi_a_sw: 0.34626998555971567, dphi_a_sw: -0.21700077184699726, bias: -0.05995908451444641}

- generation: 484
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.25349977515064975
    learning_rates: {upper_body: 0.3129992224044865, inter_leg: 0.05358694925220754, stance_knee: 0.43709221563867345, swing_knee: 0.05128866501755943, stance_ankle: 0.011809249822469673, swing_ankle: 0.2528097130599982}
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
      upper_body: {phi_b: 1.137063138604513, dphi_b: 0.42671791021889166, bias: 0.5313403776897067}
      inter_leg: {phi_il: -1.4788340596276486, dphi_il: -0.4356702804467131, bias: 0.7029458790970967}
      stance_knee: {phi_k_st: -2.1668290488141007, dphi_k_st: -2.7063825539603115, bias: 2.2216994981710916}
      swing_knee: {phi_k_sw: -0.10900133007431752, dphi_k_sw: -0.23084987806625143, bias: 0.13247239557665194}
      stance_ankle: {phi_a_st: -2.603009704387337, dphi_a_st: 0.003991265524747811, bias: -0.3843060028075712}
      swing_ankle: {phi_a_sw: -0.2245466973720167, dphi_a_sw: -0.1757496609496035, bias: 0.035621948091275765}
    init:
      upper_body: {phi_b: 0.4487656719355674, dphi_b: 0.0006972545232429208, bias: -0.4379515271725021}
      inter_leg: {phi_il: 0.12713862128135336, dphi_il: 0.8446295058037222, bias: -0.06275403125002282}
      stance_knee: {phi_k_st: -0.21585818390332184, dphi_k_st: -0.08314832585341426, bias: -0.30361204112786555}
      swing_knee: {phi_k_sw: -0.25188986322959067, dphi_k_sw: -0.05360988194971667, bias: 0.19941897828730473}
      stance_ankle: {phi_a_st: 0.14499346620683268, dphi_a_st: -0.3324040930867188, bias: -0.07982965811675241}
      swing_ankle: {phi_a_sw: 0.3370522103233261, dphi_a_sw: -0.2302022417735299, bias: -0.057920628539408776}

- generation: 485
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.018353848648515664
    learning_rates: {upper_body: 0.07473025589157214, inter_leg: 0.1480648043795474, stance_knee: 0.18520021417480814, swing_knee: 0.10456702162981173, stance_ankle: 0.23446159604999978, swing_ankle: 0.24978781906403533}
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
      upper_body: {phi_b: 1.128556837566093, dphi_b: 0.4186818782381581, bias: 0.5166187961022171}
      inter_leg: {phi_il: -1.521013352663752, dphi_il: -0.42239739224871625, bias: 0.677390501504922}
      stance_knee: {phi_k_st: -2.1618435227615156, dphi_k_st: -2.7600378531704943, bias: 2.258770409020888}
      swing_knee: {phi_k_sw: -0.12094563820109266, dphi_k_sw: -0.21459461349616812, bias: 0.16214673984220138}
      stance_ankle: {phi_a_st: -2.612161349862497, dphi_a_st: -0.0011004651851394907, bias: -0.37419724846777697}
      swing_ankle: {phi_a_sw: -0.16581857074373405, dphi_a_sw: -0.11859854141552617, bias: 0.04931715522834276}
    init:
      upper_body: {phi_b: 0.45600406187166515, dphi_b: -0.050883294757633264, bias: -0.42810447920183}
      inter_leg: {phi_il: 0.2786144326367089, dphi_il: 0.824476065739282, bias: -0.0623496080693573}
      stance_knee: {phi_k_st: -0.26818113878475025, dphi_k_st: -0.04698048881018724, bias: -0.2702393185051758}
      swing_knee: {phi_k_sw: -0.2592252736069606, dphi_k_sw: 0.02606954119665766, bias: 0.19585239870981597}
      stance_ankle: {phi_a_st: 0.1476040784968186, dphi_a_st: -0.2967940324206431, bias: -0.12671046458055304}
      swing_ankle: {phi_a_sw: 0.40253288574992174, dphi_a_sw: -0.20470771644585214, bias: -0.054990286233056955}

- generation: 486
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17297529027726377
    learning_rates: {upper_body: 0.06349666210691003, inter_leg: 0.04915165187446202, stance_knee: 0.32555420858248624, swing_knee: 0.15410383654427873, stance_ankle: 0.28416148076742026, swing_ankle: 0.1835698407678324}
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
      upper_body: {phi_b: 1.16075744748511, dphi_b: 0.4864530944548432, bias: 0.5237413350815037}
      inter_leg: {phi_il: -1.5016482612512554, dphi_il: -0.5212968816980311, bias: 0.6809753547592329}
      stance_knee: {phi_k_st: -2.1848106475377502, dphi_k_st: -2.71261073782939, bias: 2.2284292223131197}
      swing_knee: {phi_k_sw: -0.09724864201986912, dphi_k_sw: -0.24160293722474463, bias: 0.14766514556295596}
      stance_ankle: {phi_a_st: -2.598574710072044, dphi_a_st: 0.008706438983099592, bias: -0.38443676171694013}
      swing_ankle: {phi_a_sw: -0.1903233895970573, dphi_a_sw: -0.15214991898289765, bias: 0.08692753737642618}
    init:
      upper_body: {phi_b: 0.5189603915013606, dphi_b: -0.014150623303691944, bias: -0.4305840081427044}
      inter_leg: {phi_il: 0.24576566012436513, dphi_il: 0.8574779813719164, bias: -0.06718027559523362}
      stance_knee: {phi_k_st: -0.18456871479549702, dphi_k_st: -0.007075315097445136, bias: -0.2651297947045423}
      swing_knee: {phi_k_sw: -0.23094308759142265, dphi_k_sw: -0.120772854353852, bias: 0.20995436871390294}
      stance_ankle: {phi_a_st: 0.1340362493628294, dphi_a_st: -0.4629116485988313, bias: -0.0857319283270461}
      swing_ankle: {phi_a_sw: 0.3978240795638094, dphi_a_sw: -0.2166814192144987, bias: -0.02314143156399161}

- generation: 487
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.33899494409416603
    learning_rates: {upper_body: 0.11398713734172584, inter_leg: 0.23993576347752418, stance_knee: 0.4555479939688975, swing_knee: 0.07230490312488219, stance_ankle: 0.2547009302917802, swing_ankle: 0.06657128823193784}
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
      upper_body: {phi_b: 1.1367477167532527, dphi_b: 0.42340371386885817, bias: 0.5259385089785932}
      inter_leg: {phi_il: -1.5103144355059792, dphi_il: -0.4505783971162711, bias: 0.6898482234827605}
      stance_knee: {phi_k_st: -2.157954749011331, dphi_k_st: -2.695843501295432, bias: 2.1990104625644538}
      swing_knee: {phi_k_sw: -0.10449276668900803, dphi_k_sw: -0.182026303422804, bias: 0.15493426959851364}
      stance_ankle: {phi_a_st: -2.5876286361417855, dphi_a_st: -0.027013653632249387, bias: -0.3666393752083167}
      swing_ankle: {phi_a_sw: -0.19415129094847042, dphi_a_sw: -0.10004001199895313, bias: 0.05499917695330139}
    init:
      upper_body: {phi_b: 0.5037856864594075, dphi_b: -0.05022593308009626, bias: -0.4273866700368934}
      inter_leg: {phi_il: 0.26340981197342245, dphi_il: 0.8068609833249016, bias: -0.04325058259629788}
      stance_knee: {phi_k_st: -0.1944537426962412, dphi_k_st: -0.015119692073268706, bias: -0.2666455379639394}
      swing_knee: {phi_k_sw: -0.25248999241285774, dphi_k_sw: -0.016020909554373977, bias: 0.21119591344813518}
      stance_ankle: {phi_a_st: 0.12431478024320312, dphi_a_st: -0.308214964354782, bias: -0.07799958729830385}
      swing_ankle: {phi_a_sw: 0.356942567583417, dphi_a_sw: -0.12348054135416456, bias: -0.028670596647255034}

- generation: 488
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.224538100284087
    learning_rates: {upper_body: 0.015572776337830975, inter_leg: 0.2486188314688581, stance_knee: 0.13092881232370673, swing_knee: 0.11745859873587416, stance_ankle: 0.12607612306494215, swing_ankle: 0.2498478428601449}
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
      upper_body: {phi_b: 1.1304988405309406, dphi_b: 0.4255110233776154, bias: 0.5286311617204713}
      inter_leg: {phi_il: -1.5201529577884743, dphi_il: -0.4577174635853229, bias: 0.6974183991732769}
      stance_knee: {phi_k_st: -2.188510253754403, dphi_k_st: -2.695170976665012, bias: 2.2238577593522013}
      swing_knee: {phi_k_sw: -0.09537172607331133, dphi_k_sw: -0.2350088316537806, bias: 0.13609859259526974}
      stance_ankle: {phi_a_st: -2.612422214067889, dphi_a_st: 0.007011760254493573, bias: -0.3754462863230622}
      swing_ankle: {phi_a_sw: -0.22946822096469838, dphi_a_sw: -0.09709884142227565, bias: 0.09296131855562051}
    init:
      upper_body: {phi_b: 0.44171131914049466, dphi_b: -0.05365874057768007, bias: -0.4418084990412276}
      inter_leg: {phi_il: 0.2805546839100878, dphi_il: 0.8532268418602705, bias: 0.0016954944952959831}
      stance_knee: {phi_k_st: -0.2416422594370417, dphi_k_st: -0.03673945481949773, bias: -0.2778614970083466}
      swing_knee: {phi_k_sw: -0.25109688036193667, dphi_k_sw: 0.04974284101801532, bias: 0.2102549480887535}
      stance_ankle: {phi_a_st: 0.14841628541968926, dphi_a_st: -0.3109173148892801, bias: -0.07415391786398257}
      swing_ankle: {phi_a_sw: 0.3602969422921619, dphi_a_sw: -0.24802037920329367, bias: -0.039221979615586135}

- generation: 489
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29460909490549847
    learning_rates: {upper_body: 0.11398713734172584, inter_leg: 0.16753420482824966, stance_knee: 0.29547106380105775, swing_knee: 0.11472317581146216, stance_ankle: 0.12717094237041524, swing_ankle: 0.25627418336757135}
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
      upper_body: {phi_b: 1.137493655962029, dphi_b: 0.4836411722134774, bias: 0.535852592589872}
      inter_leg: {phi_il: -1.5158005242479953, dphi_il: -0.4083356918311925, bias: 0.7060782797048043}
      stance_knee: {phi_k_st: -2.1929166243518003, dphi_k_st: -2.7213040893053093, bias: 2.2256001064260027}
      swing_knee: {phi_k_sw: -0.10449276668900803, dphi_k_sw: -0.182026303422804, bias: 0.14217079645648975}
      stance_ankle: {phi_a_st: -2.6122916860118552, dphi_a_st: 0.010232365008222399, bias: -0.40802383232654427}
      swing_ankle: {phi_a_sw: -0.2126126916607108, dphi_a_sw: -0.10566547418563266, bias: 0.1032336554728303}
    init:
      upper_body: {phi_b: 0.4519226302304901, dphi_b: -0.056902898968483585, bias: -0.4323501419055037}
      inter_leg: {phi_il: 0.26096483937987675, dphi_il: 0.8072087257607248, bias: 0.015395317046976309}
      stance_knee: {phi_k_st: -0.17666745789954683, dphi_k_st: -0.04205582889680826, bias: -0.2574092567145965}
      swing_knee: {phi_k_sw: -0.25248999241285774, dphi_k_sw: -0.016020909554373977, bias: 0.21573996165103687}
      stance_ankle: {phi_a_st: 0.136512062706347, dphi_a_st: -0.31950929978106657, bias: -0.05326959084000683}
      swing_ankle: {phi_a_sw: 0.3691624915616513, dphi_a_sw: -0.20663390863417294, bias: -0.019147534658624604}

- generation: 490
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.40104785505511636
    learning_rates: {upper_body: 0.24743003804198188, inter_leg: 0.13585387592210668, stance_knee: 0.4701943485394967, swing_knee: 0.03477043716011361, stance_ankle: 0.11493308748458506, swing_ankle: 0.1001151549709391}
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
      upper_body: {phi_b: 1.0972050173788208, dphi_b: 0.41719430961568593, bias: 0.49222431651071874}
      inter_leg: {phi_il: -1.50886465612401, dphi_il: -0.42627453370041885, bias: 0.6729953458186573}
      stance_knee: {phi_k_st: -2.1650662985768396, dphi_k_st: -2.7568871540326847, bias: 2.2187139093400137}
      swing_knee: {phi_k_sw: -0.09146337216843252, dphi_k_sw: -0.21425553464722308, bias: 0.13075336434939785}
      stance_ankle: {phi_a_st: -2.568225094014351, dphi_a_st: 0.008916983018919394, bias: -0.3739749766384649}
      swing_ankle: {phi_a_sw: -0.1849335531088885, dphi_a_sw: -0.1580690528125312, bias: 0.0709024660846896}
    init:
      upper_body: {phi_b: 0.4396707618513245, dphi_b: -0.008066869700477744, bias: -0.4726176471429258}
      inter_leg: {phi_il: 0.046664586287796184, dphi_il: 0.7978561873687586, bias: -0.06648074817264615}
      stance_knee: {phi_k_st: -0.13461776324804603, dphi_k_st: -0.05857584822603951, bias: -0.37816498522337116}
      swing_knee: {phi_k_sw: -0.23931161671929221, dphi_k_sw: 0.018551485168577724, bias: 0.2108872475932049}
      stance_ankle: {phi_a_st: 0.11145617165995797, dphi_a_st: -0.33798679387929165, bias: -0.07048859159638737}
      swing_ankle: {phi_a_sw: 0.38411784151947775, dphi_a_sw: -0.22115278378466663, bias: -0.03850300116694754}

- generation: 491
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23949852143214856
    learning_rates: {upper_body: 0.20875347477119327, inter_leg: 0.22748190556719475, stance_knee: 0.2587666364857174, swing_knee: 0.050331798208751416, stance_ankle: 0.17482958929335682, swing_ankle: 0.17488438388873054}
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
      upper_body: {phi_b: 1.137544114392169, dphi_b: 0.42166470036247045, bias: 0.5316311760867756}
      inter_leg: {phi_il: -1.5418894355355905, dphi_il: -0.4308067436294696, bias: 0.6959243615686439}
      stance_knee: {phi_k_st: -2.21785293805082, dphi_k_st: -2.73256423411681, bias: 2.2285134858501725}
      swing_knee: {phi_k_sw: -0.09658062951423793, dphi_k_sw: -0.23961859200107719, bias: 0.15547956247877787}
      stance_ankle: {phi_a_st: -2.5827635430160476, dphi_a_st: -0.0035816879614635685, bias: -0.3925107958937353}
      swing_ankle: {phi_a_sw: -0.19914074664478448, dphi_a_sw: -0.19945720222952518, bias: 0.05225018137496012}
    init:
      upper_body: {phi_b: 0.4585655921260443, dphi_b: -0.08239261099164523, bias: -0.4617558812717388}
      inter_leg: {phi_il: 0.2927277148571656, dphi_il: 0.8310845934516228, bias: 0.020936000790935192}
      stance_knee: {phi_k_st: -0.16481474961490986, dphi_k_st: -0.027134658548917757, bias: -0.23360438968240918}
      swing_knee: {phi_k_sw: -0.27960037502560225, dphi_k_sw: 0.03189377151143851, bias: 0.19104526026066215}
      stance_ankle: {phi_a_st: 0.1228095668768047, dphi_a_st: -0.2922153304979678, bias: -0.08736320589715481}
      swing_ankle: {phi_a_sw: 0.35154554828013873, dphi_a_sw: -0.24011017705597082, bias: -0.0394141235917996}

- generation: 492
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20708659139568947
    learning_rates: {upper_body: 0.22986387133063255, inter_leg: 0.2826101438294569, stance_knee: 0.33228550120600614, swing_knee: 0.040350647985963585, stance_ankle: 0.163717696412449, swing_ankle: 0.2051145103731529}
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
      upper_body: {phi_b: 1.1150959853859246, dphi_b: 0.4354846461962503, bias: 0.5166972110930639}
      inter_leg: {phi_il: -1.549112738958355, dphi_il: -0.4504667035141318, bias: 0.7187524652079403}
      stance_knee: {phi_k_st: -2.2027202538456154, dphi_k_st: -2.7325615135413712, bias: 2.19703511435809}
      swing_knee: {phi_k_sw: -0.09607739031689988, dphi_k_sw: -0.24027529576972645, bias: 0.1528399033707372}
      stance_ankle: {phi_a_st: -2.5692726032896016, dphi_a_st: 0.00288547986451177, bias: -0.3806480313639323}
      swing_ankle: {phi_a_sw: -0.200340461986793, dphi_a_sw: -0.19755086875272915, bias: 0.05800188113885712}
    init:
      upper_body: {phi_b: 0.4566192622972224, dphi_b: -0.1022689796641737, bias: -0.45554511456380187}
      inter_leg: {phi_il: 0.2705669421856496, dphi_il: 0.8540625911836999, bias: 0.020918452900288702}
      stance_knee: {phi_k_st: -0.17705818050178723, dphi_k_st: -0.06016672893436183, bias: -0.23563359048664193}
      swing_knee: {phi_k_sw: -0.2795256874063135, dphi_k_sw: 0.02981964409840206, bias: 0.19118373127122731}
      stance_ankle: {phi_a_st: 0.1235565090214388, dphi_a_st: -0.2992653860724669, bias: -0.08500347922444042}
      swing_ankle: {phi_a_sw: 0.3478121355659025, dphi_a_sw: -0.24351305646041088, bias: -0.028758867277075485}

- generation: 493
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2247681833610418
    learning_rates: {upper_body: 0.03713261229485257, inter_leg: 0.20900252480609655, stance_knee: 0.22214319302901506, swing_knee: 0.06802383670202283, stance_ankle: 0.22457377500239445, swing_ankle: 0.047737167908776836}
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
      upper_body: {phi_b: 1.132653970010034, dphi_b: 0.47423369549809985, bias: 0.5179382499169612}
      inter_leg: {phi_il: -1.5208473354202827, dphi_il: -0.3916864894304126, bias: 0.6900462457048576}
      stance_knee: {phi_k_st: -2.217044664498195, dphi_k_st: -2.7083311226940343, bias: 2.227486923063331}
      swing_knee: {phi_k_sw: -0.115578890712565, dphi_k_sw: -0.22021894406311593, bias: 0.14027161060569127}
      stance_ankle: {phi_a_st: -2.641217387514504, dphi_a_st: 0.011122295946402745, bias: -0.3956464473523382}
      swing_ankle: {phi_a_sw: -0.21209332609709944, dphi_a_sw: -0.09282737253588229, bias: 0.08084254663017852}
    init:
      upper_body: {phi_b: 0.45177863219730147, dphi_b: -0.036565176894789164, bias: -0.4274759843087742}
      inter_leg: {phi_il: 0.21467003042715785, dphi_il: 0.8376128530060559, bias: -0.05062641114779569}
      stance_knee: {phi_k_st: -0.13700574977203406, dphi_k_st: -0.14188300473358584, bias: -0.2656301343553927}
      swing_knee: {phi_k_sw: -0.2429905287161158, dphi_k_sw: 0.04043258272102398, bias: 0.22650306454616248}
      stance_ankle: {phi_a_st: 0.18118350784249707, dphi_a_st: -0.32121316135786543, bias: -0.09140359810434397}
      swing_ankle: {phi_a_sw: 0.36762498976612423, dphi_a_sw: -0.19624557769375256, bias: -0.030361955717705863}

- generation: 494
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1838457145560306
    learning_rates: {upper_body: 0.06873476853999984, inter_leg: 0.08381529837632502, stance_knee: 0.38069176875272664, swing_knee: 0.03606654845587849, stance_ankle: 0.0452624873667207, swing_ankle: 0.022001845935829184}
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
      upper_body: {phi_b: 1.1304056616164515, dphi_b: 0.485459933470207, bias: 0.5345750025403441}
      inter_leg: {phi_il: -1.495078686404245, dphi_il: -0.43189943948856374, bias: 0.6867319693168318}
      stance_knee: {phi_k_st: -2.1588173983916445, dphi_k_st: -2.768640900077194, bias: 2.2152119095722416}
      swing_knee: {phi_k_sw: -0.11243185923209073, dphi_k_sw: -0.18993720009465073, bias: 0.14876721253275016}
      stance_ankle: {phi_a_st: -2.5921495427257923, dphi_a_st: 0.009025576753723816, bias: -0.395348708111218}
      swing_ankle: {phi_a_sw: -0.20850620669436398, dphi_a_sw: -0.10042010797541633, bias: 0.07918716854604076}
    init:
      upper_body: {phi_b: 0.4455668909066399, dphi_b: -0.042844705469191086, bias: -0.4614869814534595}
      inter_leg: {phi_il: 0.18943254999567008, dphi_il: 0.833700521537594, bias: -0.05690143622856566}
      stance_knee: {phi_k_st: -0.13251229753944407, dphi_k_st: -0.10551998853670658, bias: -0.24463140079614712}
      swing_knee: {phi_k_sw: -0.25174325563608746, dphi_k_sw: -0.013490600833736904, bias: 0.19273039814568294}
      stance_ankle: {phi_a_st: 0.12640798181580454, dphi_a_st: -0.3186118852850559, bias: -0.08751816707232872}
      swing_ankle: {phi_a_sw: 0.3811407197587843, dphi_a_sw: -0.22697802396397407, bias: -0.026866009094172912}

- generation: 495
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1975928819107672
    learning_rates: {upper_body: 0.09649374538047001, inter_leg: 0.12047782466169242, stance_knee: 0.2707487651031896, swing_knee: 0.2900165157705186, stance_ankle: 0.17064647434589736, swing_ankle: 0.0828172259979725}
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
      upper_body: {phi_b: 1.1349825137135177, dphi_b: 0.48049333755391704, bias: 0.5194320526648902}
      inter_leg: {phi_il: -1.5318117476159818, dphi_il: -0.44184412947758467, bias: 0.7001327584498129}
      stance_knee: {phi_k_st: -2.116499389175306, dphi_k_st: -2.7045572708686563, bias: 2.224782681336986}
      swing_knee: {phi_k_sw: -0.1079173674066402, dphi_k_sw: -0.210351425913364, bias: 0.15297652972145434}
      stance_ankle: {phi_a_st: -2.587245871925716, dphi_a_st: 0.02204157662919884, bias: -0.38794786496413497}
      swing_ankle: {phi_a_sw: -0.2055241303436782, dphi_a_sw: -0.16485267593703745, bias: 0.08701114679175424}
    init:
      upper_body: {phi_b: 0.4532326678232743, dphi_b: -0.04419079918175657, bias: -0.44244122876419983}
      inter_leg: {phi_il: 0.22444625213198635, dphi_il: 0.8088737056784143, bias: -0.0495428566579303}
      stance_knee: {phi_k_st: -0.21191367553253576, dphi_k_st: -0.058460782301782956, bias: -0.2441748740527047}
      swing_knee: {phi_k_sw: -0.24066400748286967, dphi_k_sw: 0.013209791162718497, bias: 0.1912247550938517}
      stance_ankle: {phi_a_st: 0.14560444499333206, dphi_a_st: -0.33813539255403924, bias: -0.07257880758959123}
      swing_ankle: {phi_a_sw: 0.36722909182770785, dphi_a_sw: -0.17948973815239627, bias: -0.030674494374339504}

- generation: 496
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3517919912370343
    learning_rates: {upper_body: 0.11223366954846756, inter_leg: 0.2403027939263476, stance_knee: 0.2752549963429656, swing_knee: 0.2615561163712445, stance_ankle: 0.2544405824042215, swing_ankle: 0.015172520986756675}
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
      upper_body: {phi_b: 1.1112559233591526, dphi_b: 0.4713960221851383, bias: 0.5113988933475521}
      inter_leg: {phi_il: -1.541751724351366, dphi_il: -0.4700095719306951, bias: 0.6708728449615379}
      stance_knee: {phi_k_st: -2.169093924038414, dphi_k_st: -2.7289607679019077, bias: 2.1910151762578787}
      swing_knee: {phi_k_sw: -0.10280518356519905, dphi_k_sw: -0.21767706390084993, bias: 0.14278337820220988}
      stance_ankle: {phi_a_st: -2.600579223961459, dphi_a_st: 0.009163015433908454, bias: -0.4099765957581218}
      swing_ankle: {phi_a_sw: -0.211572351727309, dphi_a_sw: -0.1923626372893841, bias: 0.05014065439237948}
    init:
      upper_body: {phi_b: 0.45158839888833197, dphi_b: -0.036071839941239, bias: -0.4340827112080346}
      inter_leg: {phi_il: 0.2846819487523172, dphi_il: 0.8242273521703455, bias: -0.02042209284738082}
      stance_knee: {phi_k_st: -0.13165138272569388, dphi_k_st: -0.05687535865866192, bias: -0.22545441545159753}
      swing_knee: {phi_k_sw: -0.27595845880992553, dphi_k_sw: -0.02416599407587476, bias: 0.2139225916783971}
      stance_ankle: {phi_a_st: 0.07964078139683889, dphi_a_st: -0.33681758535785944, bias: -0.09897330091053111}
      swing_ankle: {phi_a_sw: 0.3690239996704968, dphi_a_sw: -0.25446411025136856, bias: -0.05402187518973779}

- generation: 497
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.22036819975770694
    learning_rates: {upper_body: 0.09201064055541079, inter_leg: 0.2127626951130939, stance_knee: 0.016481337206544926, swing_knee: 0.11627121395124472, stance_ankle: 0.15443400215559744, swing_ankle: 0.013235999573644002}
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
      upper_body: {phi_b: 1.1445527480531568, dphi_b: 0.5054640961267075, bias: 0.5160025376247626}
      inter_leg: {phi_il: -1.5295914087315863, dphi_il: -0.432617648186631, bias: 0.6764125947240734}
      stance_knee: {phi_k_st: -2.138197049849574, dphi_k_st: -2.723398547500797, bias: 2.1551335933829807}
      swing_knee: {phi_k_sw: -0.10866670515500156, dphi_k_sw: -0.2131111546349726, bias: 0.14564984229218583}
      stance_ankle: {phi_a_st: -2.575554019427126, dphi_a_st: -0.026610219868132896, bias: -0.38697045097391247}
      swing_ankle: {phi_a_sw: -0.2000730729222872, dphi_a_sw: -0.08555252744670874, bias: 0.08613651185220951}
    init:
      upper_body: {phi_b: 0.447515847701219, dphi_b: -0.05274574674203715, bias: -0.438804071967337}
      inter_leg: {phi_il: 0.24795671619447873, dphi_il: 0.8040277399990227, bias: -0.06517350501762856}
      stance_knee: {phi_k_st: -0.2140559658346156, dphi_k_st: -0.04460795661325742, bias: -0.2893335874548428}
      swing_knee: {phi_k_sw: -0.22682986734008664, dphi_k_sw: 0.03814430186899049, bias: 0.20641707971501644}
      stance_ankle: {phi_a_st: 0.1094816025633552, dphi_a_st: -0.36846743577560137, bias: -0.10511206233176418}
      swing_ankle: {phi_a_sw: 0.355961895836962, dphi_a_sw: -0.21405124691351884, bias: -0.030620513941340962}

- generation: 498
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.31675238606996226
    learning_rates: {upper_body: 0.09515423498832118, inter_leg: 0.032599436771059795, stance_knee: 0.38164276480088083, swing_knee: 0.11733528380669406, stance_ankle: 0.2317543953693123, swing_ankle: 0.102901813403696}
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
      upper_body: {phi_b: 1.1288808271924111, dphi_b: 0.49374759586005634, bias: 0.5183256972256679}
      inter_leg: {phi_il: -1.50811926920759, dphi_il: -0.4488536249841195, bias: 0.7044007224709777}
      stance_knee: {phi_k_st: -2.198451950963977, dphi_k_st: -2.7033961369296216, bias: 2.255405204826482}
      swing_knee: {phi_k_sw: -0.09812602143380329, dphi_k_sw: -0.19270615503009314, bias: 0.14278096413003027}
      stance_ankle: {phi_a_st: -2.574889948771547, dphi_a_st: -0.0011316761211832447, bias: -0.4012824444650521}
      swing_ankle: {phi_a_sw: -0.19529204056415903, dphi_a_sw: -0.10177283662252061, bias: 0.08223864877264282}
    init:
      upper_body: {phi_b: 0.4862082413546718, dphi_b: -0.03134769924308304, bias: -0.42421937686098704}
      inter_leg: {phi_il: 0.21070478819568023, dphi_il: 0.831060875759636, bias: -0.056705685294816864}
      stance_knee: {phi_k_st: -0.11473989058955392, dphi_k_st: -0.04332621812403374, bias: -0.25722754281311355}
      swing_knee: {phi_k_sw: -0.3030944262895625, dphi_k_sw: -0.03143318634814201, bias: 0.19352567543753857}
      stance_ankle: {phi_a_st: 0.1954183587884486, dphi_a_st: -0.42792403918898914, bias: -0.07834264534489185}
      swing_ankle: {phi_a_sw: 0.3402250091745632, dphi_a_sw: -0.20164683223308064, bias: -0.029983549502545812}

- generation: 499
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14488152786404407
    learning_rates: {upper_body: 0.058396684656337156, inter_leg: 0.13972302276123255, stance_knee: 0.40309042148327895, swing_knee: 0.3097194151237954, stance_ankle: 0.10053324141787298, swing_ankle: 0.0902455957468273}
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
      upper_body: {phi_b: 1.134199584247872, dphi_b: 0.48115839116611997, bias: 0.5434437776492496}
      inter_leg: {phi_il: -1.5204200795493845, dphi_il: -0.4275366979326363, bias: 0.6964337327156863}
      stance_knee: {phi_k_st: -2.1330443898984166, dphi_k_st: -2.7319795116043397, bias: 2.173915701484413}
      swing_knee: {phi_k_sw: -0.11626784886603786, dphi_k_sw: -0.1994616028635583, bias: 0.17992370764358467}
      stance_ankle: {phi_a_st: -2.559494267461403, dphi_a_st: 0.005102540602519202, bias: -0.4045706237577725}
      swing_ankle: {phi_a_sw: -0.1977483274462496, dphi_a_sw: -0.1717621417337611, bias: 0.08300967481914802}
    init:
      upper_body: {phi_b: 0.44875040502367747, dphi_b: -0.03990003832551895, bias: -0.43881120650404926}
      inter_leg: {phi_il: 0.23820724341489646, dphi_il: 0.8063684369999529, bias: -0.017849037599704146}
      stance_knee: {phi_k_st: -0.24606881032063435, dphi_k_st: -0.060049418767836066, bias: -0.3196173493673656}
      swing_knee: {phi_k_sw: -0.24456296261880453, dphi_k_sw: 0.00732371808488478, bias: 0.1782038086823058}
      stance_ankle: {phi_a_st: 0.08339089327629613, dphi_a_st: -0.31454381019559563, bias: -0.05380625126431166}
      swing_ankle: {phi_a_sw: 0.3729856673441153, dphi_a_sw: -0.1833099423951856, bias: -0.03315786390443119}

