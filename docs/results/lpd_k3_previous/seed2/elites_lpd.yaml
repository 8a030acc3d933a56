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
    t_init: 0.7130786536891565
    learning_rates: {upper_body: 0.0735660645739902, inter_leg: 0.1875176443281837, stance_knee: 0.31314767188268827, swing_knee: 0.26325549896509365, stance_ankle: 0.08301147397349526, swing_ankle: 0.16361705084583333}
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
      upper_body: {phi_b: 0.969876383590822, dphi_b: 1.2240435207090774, bias: 0.43510326098611096}
      inter_leg: {phi_il: -1.5349940830870905, dphi_il: -0.6258983901582176, bias: 0.8120713680954712}
      stance_knee: {phi_k_st: -2.2605868341246063, dphi_k_st: -2.611109922607571, bias: 2.3066539309250635}
      swing_knee: {phi_k_sw: -0.06946785612795178, dphi_k_sw: -0.2221217344063736, bias: 0.10354062797559727}
      stance_ankle: {phi_a_st: -2.869601869438397, dphi_a_st: -0.03476520929506035, bias: -0.44514268101326393}
      swing_ankle: {phi_a_sw: -0.107716974431463, dphi_a_sw: -0.10686213268083895, bias: 0.03763309554719763}
    init:
      upper_body: {phi_b: 0.058260418074598884, dphi_b: -0.20687053327641022, bias: 0.18718649748755659}
      inter_leg: {phi_il: 0.12343937281184907, dphi_il: 0.1312666916969984, bias: 0.023638917653837993}
      stance_knee: {phi_k_st: 0.24155475623797115, dphi_k_st: 0.1380072571526133, bias: 0.14746845101065598}
      swing_knee: {phi_k_sw: 0.08687873992133889, dphi_k_sw: 0.10981046147382302, bias: -0.27860465083838365}
      stance_ankle: {phi_a_st: -0.47796228773644717, dphi_a_st: 0.2875796903119851, bias: 0.13100992903821815}
      swing_ankle: {phi_a_sw: 0.057574924951001326, dphi_a_sw: -0.33690582144176157, bias: -0.08795636895322556}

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
    t_init: 0.6134684765795255
    learning_rates: {upper_body: 0.09736025136389484, inter_leg: 0.13172219862111456, stance_knee: 0.41998056750133156, swing_knee: 0.2018414469258641, stance_ankle: 0.08411071233339933, swing_ankle: 0.13787204667135433}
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
      upper_body: {phi_b: 0.9997655424417259, dphi_b: 1.3016807049546013, bias: 0.46173627578477533}
      inter_leg: {phi_il: -1.5361519727599193, dphi_il: -0.611061095569394, bias: 0.8012429376006865}
      stance_knee: {phi_k_st: -2.2498619205027524, dphi_k_st: -2.627096573894873, bias: 2.3255772204411627}
      swing_knee: {phi_k_sw: -0.1136857580744486, dphi_k_sw: -0.20378119670924574, bias: 0.09968678961045781}
      stance_ankle: {phi_a_st: -2.8656695036733377, dphi_a_st: -0.03072212791755464, bias: -0.4143668775672608}
      swing_ankle: {phi_a_sw: -0.1325291478802791, dphi_a_sw: -0.07422054777792698, bias: 0.07099189365328427}
    init:
      upper_body: {phi_b: 0.08668147990449668, dphi_b: -0.20653203585914953, bias: 0.2077111217535416}
      inter_leg: {phi_il: 0.08094859135266781, dphi_il: 0.05575147971675723, bias: 0.042862524733125136}
      stance_knee: {phi_k_st: 0.18724486025349132, dphi_k_st: 0.26277431512511695, bias: 0.14772311687837333}
      swing_knee: {phi_k_sw: 0.1910455858644023, dphi_k_sw: 0.20459087344750085, bias: -0.2923159451138838}
      stance_ankle: {phi_a_st: -0.46829737872349353, dphi_a_st: 0.298579580216347, bias: 0.16152868743432305}
      swing_ankle: {phi_a_sw: 0.06547213485827513, dphi_a_sw: -0.307951263653978, bias: 0.025683978347305143}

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
    t_init: 0.5835198341478219
    learning_rates: {upper_body: 0.13912042563123983, inter_leg: 0.09860076050734337, stance_knee: 0.08209673098022663, swing_knee: 0.35035988130293727, stance_ankle: 0.02126957237234204, swing_ankle: 0.156605430984588}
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
      upper_body: {phi_b: 0.99086893259677, dphi_b: 1.2765003922628777, bias: 0.45698373013305715}
      inter_leg: {phi_il: -1.5370791228251441, dphi_il: -0.6267565238377495, bias: 0.8012245352647374}
      stance_knee: {phi_k_st: -2.2158144277474783, dphi_k_st: -2.3786672237418047, bias: 2.2839234522859004}
      swing_knee: {phi_k_sw: -0.10292273723141517, dphi_k_sw: -0.20290944309941494, bias: 0.10713095446955209}
      stance_ankle: {phi_a_st: -2.859558965206394, dphi_a_st: -0.09040401681669154, bias: -0.42116756679481276}
      swing_ankle: {phi_a_sw: -0.11988398591783955, dphi_a_sw: -0.07089965810599015, bias: 0.05182772865722551}
    init:
      upper_body: {phi_b: 0.09065808910260643, dphi_b: -0.24383511189543566, bias: 0.17464040730616573}
      inter_leg: {phi_il: 0.08489080732050451, dphi_il: 0.14147044713874085, bias: 0.03755260033788422}
      stance_knee: {phi_k_st: 0.20103296779965893, dphi_k_st: 0.143270593315607, bias: 0.15643523174452728}
      swing_knee: {phi_k_sw: 0.17312068167151426, dphi_k_sw: 0.16700916668578056, bias: -0.3100342084673812}
      stance_ankle: {phi_a_st: -0.4719862940081089, dphi_a_st: 0.1422747640620811, bias: 0.1668288612689689}
      swing_ankle: {phi_a_sw: 0.04035993290339309, dphi_a_sw: -0.30140913167682204, bias: 0.01576367122247438}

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
    t_init: 0.6696471297077131
    learning_rates: {upper_body: 0.22347246092089312, inter_leg: 0.06705928132463845, stance_knee: 0.08098962795019485, swing_knee: 0.3205199142553579, stance_ankle: 0.08509232162552166, swing_ankle: 0.13972474007609836}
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
      upper_body: {phi_b: 0.9997602092304485, dphi_b: 1.2815128767670119, bias: 0.46531558133486256}
      inter_leg: {phi_il: -1.5443629513100459, dphi_il: -0.6329421880954118, bias: 0.80140443123581}
      stance_knee: {phi_k_st: -2.217273861425862, dphi_k_st: -2.375922857788523, bias: 2.287865243158194}
      swing_knee: {phi_k_sw: -0.10229208642677684, dphi_k_sw: -0.2113017426713876, bias: 0.10729334680531191}
      stance_ankle: {phi_a_st: -2.863779075465327, dphi_a_st: -0.09009537821069115, bias: -0.4270990319307603}
      swing_ankle: {phi_a_sw: -0.11515725797874837, dphi_a_sw: -0.07801183776435985, bias: 0.05020610563862803}
    init:
      upper_body: {phi_b: 0.09004615786527224, dphi_b: -0.2136378867790474, bias: 0.1724382374626343}
      inter_leg: {phi_il: 0.07930790473579791, dphi_il: 0.1439437030576756, bias: 0.04310286212099745}
      stance_knee: {phi_k_st: 0.20606570825483156, dphi_k_st: 0.1438072479491521, bias: 0.16057134676348944}
      swing_knee: {phi_k_sw: 0.18019041377117206, dphi_k_sw: 0.20897548623174766, bias: -0.303271740932098}
      stance_ankle: {phi_a_st: -0.4644280625051874, dphi_a_st: 0.1450551340239566, bias: 0.16929878507861812}
      swing_ankle: {phi_a_sw: 0.0408432257431244, dphi_a_sw: -0.3033805276672013, bias: 0.02449673097731883}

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
    t_init: 0.6585999356035701
    learning_rates: {upper_body: 0.11072704124867655, inter_leg: 0.3845204498759048, stance_knee: 0.3322348599142039, swing_knee: 0.08818668213256624, stance_ankle: 0.07853436982621002, swing_ankle: 0.1289322808718115}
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
      upper_body: {phi_b: 0.9849719945251267, dphi_b: 1.219258338438462, bias: 0.42552727268699697}
      inter_leg: {phi_il: -1.5571635891982771, dphi_il: -0.5808857692314154, bias: 0.800018337993195}
      stance_knee: {phi_k_st: -2.2847511341989946, dphi_k_st: -2.6510096235773983, bias: 2.338940629236526}
      swing_knee: {phi_k_sw: -0.05609133802292493, dphi_k_sw: -0.22442422843771706, bias: 0.09115320922233262}
      stance_ankle: {phi_a_st: -2.8636829742495777, dphi_a_st: -0.03914743750343406, bias: -0.4250166625260221}
      swing_ankle: {phi_a_sw: -0.13506516954688855, dphi_a_sw: -0.09382578386549362, bias: 0.04852711830554456}
    init:
      upper_body: {phi_b: 0.11538405900507688, dphi_b: -0.2278328511066695, bias: 0.17492070716772437}
      inter_leg: {phi_il: 0.08306866835645912, dphi_il: 0.0813049097168707, bias: 0.06674755595972073}
      stance_knee: {phi_k_st: 0.09024141197435315, dphi_k_st: 0.3649801399033504, bias: 0.08819312084974855}
      swing_knee: {phi_k_sw: 0.09065250847935098, dphi_k_sw: 0.10555139504995836, bias: -0.2956961723594788}
      stance_ankle: {phi_a_st: -0.4679086550271017, dphi_a_st: 0.29767095503644275, bias: 0.17739954900865554}
      swing_ankle: {phi_a_sw: 0.05803836231095815, dphi_a_sw: -0.35000478322603146, bias: 0.03888061989090583}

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
    t_init: 0.739016193691223
    learning_rates: {upper_body: 0.11043261587411049, inter_leg: 0.3070557817260958, stance_knee: 0.13556377084785806, swing_knee: 0.32620188623478574, stance_ankle: 0.03351845739626538, swing_ankle: 0.14088722249099112}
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
      upper_body: {phi_b: 0.9556073904413559, dphi_b: 1.188245365564024, bias: 0.4250674535021961}
      inter_leg: {phi_il: -1.5469872297256284, dphi_il: -0.633558870073692, bias: 0.828736203873028}
      stance_knee: {phi_k_st: -2.2134404755207058, dphi_k_st: -2.6799545237494877, bias: 2.2470748737088755}
      swing_knee: {phi_k_sw: -0.07976067624442225, dphi_k_sw: -0.22425522394024613, bias: 0.10103997136484126}
      stance_ankle: {phi_a_st: -2.8892301725801777, dphi_a_st: -0.03816281776580305, bias: -0.45112750248943423}
      swing_ankle: {phi_a_sw: -0.1199681941782268, dphi_a_sw: -0.07238984610776444, bias: 0.05750611428089037}
    init:
      upper_body: {phi_b: 0.10146805070976964, dphi_b: -0.21643421139426744, bias: 0.18343805623858683}
      inter_leg: {phi_il: 0.1904464582324766, dphi_il: 0.1356972373221127, bias: 0.06152534194998663}
      stance_knee: {phi_k_st: 0.2367969399483774, dphi_k_st: 0.2574006136929313, bias: 0.15415271827220925}
      swing_knee: {phi_k_sw: 0.14236749978634064, dphi_k_sw: 0.1790723615460393, bias: -0.25429339304595394}
      stance_ankle: {phi_a_st: -0.5010894873845116, dphi_a_st: 0.2973231078361062, bias: 0.13026180762842515}
      swing_ankle: {phi_a_sw: 0.07473282699591312, dphi_a_sw: -0.3180605922826249, bias: 0.03534542821881418}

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
    t_init: 0.6343423027608358
    learning_rates: {upper_body: 0.3476778374091823, inter_leg: 0.1446109430430254, stance_knee: 0.19039717511306717, swing_knee: 0.12127083610998252, stance_ankle: 0.2514273793260523, swing_ankle: 0.08186654420348685}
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
      upper_body: {phi_b: 1.0030269719859248, dphi_b: 1.267962614624346, bias: 0.4833575802658233}
      inter_leg: {phi_il: -1.5161361370757827, dphi_il: -0.61797669229052, bias: 0.8114880718286648}
      stance_knee: {phi_k_st: -2.2044923098400933, dphi_k_st: -2.3772276118123625, bias: 2.237332324954368}
      swing_knee: {phi_k_sw: -0.10100370531592756, dphi_k_sw: -0.1828376140513887, bias: 0.12753612508286416}
      stance_ankle: {phi_a_st: -2.838678826594936, dphi_a_st: -0.09904433497813032, bias: -0.45790056397690393}
      swing_ankle: {phi_a_sw: -0.12028961036032297, dphi_a_sw: -0.07443180412469826, bias: 0.04616695828116184}
    init:
      upper_body: {phi_b: 0.09363583231083562, dphi_b: -0.23596315212384447, bias: 0.2015986516164195}
      inter_leg: {phi_il: 0.03469815935126972, dphi_il: 0.14693845438067443, bias: 0.039873520262917364}
      stance_knee: {phi_k_st: 0.23365448788277263, dphi_k_st: 0.13243208151946118, bias: 0.2579457030005117}
      swing_knee: {phi_k_sw: 0.18477069224339648, dphi_k_sw: 0.23452483218460188, bias: -0.3077083580977527}
      stance_ankle: {phi_a_st: -0.4582376255490877, dphi_a_st: 0.1405994128805272, bias: 0.1498977488583457}
      swing_ankle: {phi_a_sw: 0.06953568855360473, dphi_a_sw: -0.2898191861573452, bias: 0.04491499313179091}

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
    t_init: 0.6708300831117838
    learning_rates: {upper_body: 0.07820673305147097, inter_leg: 0.0681331559413682, stance_knee: 0.25742777490975544, swing_knee: 0.06173669257802837, stance_ankle: 0.1487917410200495, swing_ankle: 0.09812387412770127}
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
      upper_body: {phi_b: 1.0093950173671062, dphi_b: 1.2749934073169042, bias: 0.46035201422078426}
      inter_leg: {phi_il: -1.555179145354304, dphi_il: -0.6216249020446034, bias: 0.7977860245140406}
      stance_knee: {phi_k_st: -2.23271691131249, dphi_k_st: -2.396385874542724, bias: 2.2766066680124655}
      swing_knee: {phi_k_sw: -0.08853679386823535, dphi_k_sw: -0.22859306355983272, bias: 0.10200468579027652}
      stance_ankle: {phi_a_st: -2.846334315406164, dphi_a_st: -0.06992042587715783, bias: -0.3970022443604304}
      swing_ankle: {phi_a_sw: -0.1187795253820056, dphi_a_sw: -0.07672163660113801, bias: 0.05449494414708804}
    init:
      upper_body: {phi_b: 0.09990406399629076, dphi_b: -0.22656084933219753, bias: 0.17235799808531316}
      inter_leg: {phi_il: 0.09056494662930373, dphi_il: 0.16070749435918605, bias: 0.06046995442740905}
      stance_knee: {phi_k_st: 0.14578543823914722, dphi_k_st: 0.1303924072767201, bias: 0.16694622233892809}
      swing_knee: {phi_k_sw: 0.15042103749592167, dphi_k_sw: 0.10472597074429792, bias: -0.30229564428994476}
      stance_ankle: {phi_a_st: -0.4703988002507164, dphi_a_st: 0.2771690220864207, bias: 0.17323459505241365}
      swing_ankle: {phi_a_sw: 0.041612088481715534, dphi_a_sw: -0.2903778867498932, bias: 0.033388853269827413}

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
    t_init: 0.7443591126300196
    learning_rates: {upper_body: 0.09266097775800086, inter_leg: 0.12096688839709505, stance_knee: 0.2539249355728601, swing_knee: 0.07215800296102878, stance_ankle: 0.02524917054916817, swing_ankle: 0.02975836486206908}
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
      upper_body: {phi_b: 0.9749066864287548, dphi_b: 1.2757017933342847, bias: 0.4606994297589072}
      inter_leg: {phi_il: -1.5591507493982744, dphi_il: -0.6179794044885542, bias: 0.8127818523348139}
      stance_knee: {phi_k_st: -2.226390138690843, dphi_k_st: -2.379650883307162, bias: 2.275746427727689}
      swing_knee: {phi_k_sw: -0.05737915328477345, dphi_k_sw: -0.22340507656141886, bias: 0.10887190764164122}
      stance_ankle: {phi_a_st: -2.876040271434491, dphi_a_st: -0.07152440198422164, bias: -0.4236243597387422}
      swing_ankle: {phi_a_sw: -0.11605329853562035, dphi_a_sw: -0.07757376566656357, bias: 0.043840367753434764}
    init:
      upper_body: {phi_b: 0.12360609148785474, dphi_b: -0.21341185023709505, bias: 0.17435714424386475}
      inter_leg: {phi_il: 0.10848133314661282, dphi_il: 0.1700821983756524, bias: 0.040408464534926296}
      stance_knee: {phi_k_st: 0.1960972431916432, dphi_k_st: 0.10275847018590235, bias: 0.1578464480913085}
      swing_knee: {phi_k_sw: 0.12785801947523262, dphi_k_sw: 0.11210510264988886, bias: -0.2730006148440514}
      stance_ankle: {phi_a_st: -0.4778990080721209, dphi_a_st: 0.2754048911350266, bias: 0.16746147544608814}
      swing_ankle: {phi_a_sw: 0.056576004901732105, dphi_a_sw: -0.28651760380219476, bias: -0.09022420829261606}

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
    t_init: 0.6271669523521419
    learning_rates: {upper_body: 0.42565705449452007, inter_leg: 0.2541850975664384, stance_knee: 0.2888801525644462, swing_knee: 0.13082451307072762, stance_ankle: 0.01770255178605846, swing_ankle: 0.09435066021463599}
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
      upper_body: {phi_b: 1.0141462292055967, dphi_b: 1.2456495160958347, bias: 0.46495983748927694}
      inter_leg: {phi_il: -1.5559923321074345, dphi_il: -0.627864811334186, bias: 0.793654142987888}
      stance_knee: {phi_k_st: -2.2421930430805226, dphi_k_st: -2.540951352826304, bias: 2.246612070414866}
      swing_knee: {phi_k_sw: -0.08316886864681249, dphi_k_sw: -0.23706703831863274, bias: 0.1024548307637098}
      stance_ankle: {phi_a_st: -2.8672492294647793, dphi_a_st: -0.070760702891971, bias: -0.39620984703013956}
      swing_ankle: {phi_a_sw: -0.13043365174920818, dphi_a_sw: -0.0783783357726629, bias: 0.0534578734704169}
    init:
      upper_body: {phi_b: 0.07969265845479556, dphi_b: -0.2043021873968414, bias: 0.16292494295910048}
      inter_leg: {phi_il: 0.16174903601375798, dphi_il: 0.11010617403996728, bias: 0.04609214359427451}
      stance_knee: {phi_k_st: 0.13905129157745785, dphi_k_st: 0.30611871486127457, bias: 0.15237616491659683}
      swing_knee: {phi_k_sw: 0.1446548392415403, dphi_k_sw: 0.10131612503514963, bias: -0.3059643335355482}
      stance_ankle: {phi_a_st: -0.47227078724778876, dphi_a_st: 0.2765573031912112, bias: 0.17421816345776164}
      swing_ankle: {phi_a_sw: 0.06933174023964866, dphi_a_sw: -0.33853574877502024, bias: 0.039080446416962775}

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
    t_init: 0.6153450586524609
    learning_rates: {upper_body: 0.09353990376187855, inter_leg: 0.17479716351945224, stance_knee: 0.17603725365926026, swing_knee: 0.3212500681318446, stance_ankle: 0.33363825522789603, swing_ankle: 0.01878998851536836}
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
      upper_body: {phi_b: 0.9929562731001151, dphi_b: 1.275164150151824, bias: 0.4454080984219192}
      inter_leg: {phi_il: -1.5467190327538054, dphi_il: -0.6235126773013033, bias: 0.7962294249486894}
      stance_knee: {phi_k_st: -2.321614932160318, dphi_k_st: -2.637122413347984, bias: 2.358748825997808}
      swing_knee: {phi_k_sw: -0.07009445602010747, dphi_k_sw: -0.2267280561587593, bias: 0.10338799401544706}
      stance_ankle: {phi_a_st: -2.8639053326980637, dphi_a_st: -0.05940857032116791, bias: -0.4524735047000313}
      swing_ankle: {phi_a_sw: -0.12392285119682879, dphi_a_sw: -0.08361042707226785, bias: 0.030782517095787904}
    init:
      upper_body: {phi_b: 0.11045124055535804, dphi_b: -0.23914105529279622, bias: 0.1749339430288835}
      inter_leg: {phi_il: 0.03697489664836359, dphi_il: 0.1714664143385385, bias: 0.024973369518617294}
      stance_knee: {phi_k_st: 0.10388746278470831, dphi_k_st: 0.34450199983412955, bias: 0.09662835351858823}
      swing_knee: {phi_k_sw: 0.16700337908234006, dphi_k_sw: 0.13864739474337276, bias: -0.29411546647578013}
      stance_ankle: {phi_a_st: -0.4616585800897517, dphi_a_st: 0.22254897803930487, bias: 0.1503778001694951}
      swing_ankle: {phi_a_sw: 0.06563447231101803, dphi_a_sw: -0.3571081013555212, bias: -0.1014959306700673}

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
    t_init: 0.662219091516378
    learning_rates: {upper_body: 0.4458670952536729, inter_leg: 0.3059098914261499, stance_knee: 0.27754101221573174, swing_knee: 0.010355427701808771, stance_ankle: 0.3008330394913483, swing_ankle: 0.12289588601419092}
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
      upper_body: {phi_b: 0.9954614142479363, dphi_b: 1.2643554597574989, bias: 0.4507685069026227}
      inter_leg: {phi_il: -1.5366265481872254, dphi_il: -0.64200131510401, bias: 0.8081171898384462}
      stance_knee: {phi_k_st: -2.2614483587103287, dphi_k_st: -2.5100714870350873, bias: 2.281578248506307}
      swing_knee: {phi_k_sw: -0.08617338296854153, dphi_k_sw: -0.24252558372310679, bias: 0.14164423096152465}
      stance_ankle: {phi_a_st: -2.860541098674817, dphi_a_st: -0.0829387490536539, bias: -0.4252587039538401}
      swing_ankle: {phi_a_sw: -0.13234501446651784, dphi_a_sw: -0.08242242386536931, bias: 0.0339322535077826}
    init:
      upper_body: {phi_b: 0.1140956075435472, dphi_b: -0.23173866482419056, bias: 0.15332158140542496}
      inter_leg: {phi_il: 0.1727470720736849, dphi_il: 0.10909296244185267, bias: 0.0035434429316385345}
      stance_knee: {phi_k_st: 0.1417394433080748, dphi_k_st: 0.3356056618307412, bias: 0.26611825650864845}
      swing_knee: {phi_k_sw: 0.15188771512205096, dphi_k_sw: 0.09397370289115671, bias: -0.3172295822719098}
      stance_ankle: {phi_a_st: -0.45409024569529133, dphi_a_st: 0.2806893369402078, bias: 0.16225885521608585}
      swing_ankle: {phi_a_sw: 0.07576651025535201, dphi_a_sw: -0.3403232115967978, bias: 0.0345327145183952}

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
    t_init: 0.6072895780899225
    learning_rates: {upper_body: 0.094002752792898, inter_leg: 0.41142337986894273, stance_knee: 0.25808381695616156, swing_knee: 0.02533680475940986, stance_ankle: 0.05569103581578103, swing_ankle: 0.12502870416992523}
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
      upper_body: {phi_b: 0.9802588776076595, dphi_b: 1.2106284958322417, bias: 0.4443924378716026}
      inter_leg: {phi_il: -1.5827532876052859, dphi_il: -0.5652639133176317, bias: 0.787937587366094}
      stance_knee: {phi_k_st: -2.288470843829106, dphi_k_st: -2.63765452297525, bias: 2.378909078091925}
      swing_knee: {phi_k_sw: -0.07915740035361217, dphi_k_sw: -0.22182672114765153, bias: 0.10411272037154828}
      stance_ankle: {phi_a_st: -2.8796022463132744, dphi_a_st: -0.058584421463421923, bias: -0.4226647099889265}
      swing_ankle: {phi_a_sw: -0.11326903643979343, dphi_a_sw: -0.08046602094552022, bias: 0.03475962345726299}
    init:
      upper_body: {phi_b: 0.09513671102166364, dphi_b: -0.2611838323273947, bias: 0.17752167352548273}
      inter_leg: {phi_il: 0.09432865194489866, dphi_il: 0.1943785027073822, bias: 0.032218940101788204}
      stance_knee: {phi_k_st: 0.09493503353071983, dphi_k_st: 0.3516421257551201, bias: 0.09797160164942527}
      swing_knee: {phi_k_sw: 0.17437444633891794, dphi_k_sw: 0.20366418528124028, bias: -0.27370533888793586}
      stance_ankle: {phi_a_st: -0.4616497011926764, dphi_a_st: 0.22143553896566642, bias: 0.15984118326877933}
      swing_ankle: {phi_a_sw: 0.0583345574096629, dphi_a_sw: -0.2855342431475882, bias: -0.11846384827321058}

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
    t_init: 0.726901246538325
    learning_rates: {upper_body: 0.10613211941195141, inter_leg: 0.28511263693932054, stance_knee: 0.27066177710996514, swing_knee: 0.020412990274011077, stance_ankle: 0.25142486044763845, swing_ankle: 0.08430463545270976}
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
      upper_body: {phi_b: 0.9640427767953597, dphi_b: 1.273630977419411, bias: 0.4458464594393682}
      inter_leg: {phi_il: -1.524316713465128, dphi_il: -0.6457205433617088, bias: 0.823484275446152}
      stance_knee: {phi_k_st: -2.247334544321057, dphi_k_st: -2.433900889354841, bias: 2.3588375042222283}
      swing_knee: {phi_k_sw: -0.08570414947169544, dphi_k_sw: -0.24812448802148396, bias: 0.11712954929027963}
      stance_ankle: {phi_a_st: -2.885873904818123, dphi_a_st: -0.029752782124592175, bias: -0.41610600500676864}
      swing_ankle: {phi_a_sw: -0.1287031466960747, dphi_a_sw: -0.0851965524000257, bias: 0.04159027349035771}
    init:
      upper_body: {phi_b: 0.07799680617646315, dphi_b: -0.23926143853385984, bias: 0.1590935969246427}
      inter_leg: {phi_il: 0.12273831143146452, dphi_il: 0.1522246477072427, bias: 0.006261871713914206}
      stance_knee: {phi_k_st: 0.13521749032512895, dphi_k_st: 0.1344637938576645, bias: 0.11178120947683429}
      swing_knee: {phi_k_sw: 0.15118218751083412, dphi_k_sw: 0.10180929515443927, bias: -0.30160891044171895}
      stance_ankle: {phi_a_st: -0.47650610407403154, dphi_a_st: 0.3564728354229339, bias: 0.16971507241864553}
      swing_ankle: {phi_a_sw: 0.06865489307102504, dphi_a_sw: -0.30305758859197457, bias: 0.04537295108633853}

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
    t_init: 0.6065899078629989
    learning_rates: {upper_body: 0.008930286268605508, inter_leg: 0.15077904965126776, stance_knee: 0.22407810764502445, swing_knee: 0.11974293805424363, stance_ankle: 0.012865046983667961, swing_ankle: 0.058658186736479434}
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
      upper_body: {phi_b: 0.9707741372175118, dphi_b: 1.2980489116719558, bias: 0.434824325933467}
      inter_leg: {phi_il: -1.575987836512384, dphi_il: -0.6497419673342213, bias: 0.8039157163402477}
      stance_knee: {phi_k_st: -2.2717261083406157, dphi_k_st: -2.613702584443398, bias: 2.3570190246864415}
      swing_knee: {phi_k_sw: -0.08541490357684932, dphi_k_sw: -0.22505136970190412, bias: 0.1045371683591226}
      stance_ankle: {phi_a_st: -2.8847886051630143, dphi_a_st: -0.05943177122507927, bias: -0.4224770844852923}
      swing_ankle: {phi_a_sw: -0.11182514762626952, dphi_a_sw: -0.07013943306612011, bias: 0.06099609934273186}
    init:
      upper_body: {phi_b: 0.10253952596199827, dphi_b: -0.25748812980276276, bias: 0.1613526324261952}
      inter_leg: {phi_il: 0.07971486397106459, dphi_il: 0.14658084107690955, bias: 0.00880823496590016}
      stance_knee: {phi_k_st: 0.13087928782123515, dphi_k_st: 0.3301678355938547, bias: 0.09286759774141119}
      swing_knee: {phi_k_sw: 0.18061316410164668, dphi_k_sw: 0.2029874214118606, bias: -0.2803012724105579}
      stance_ankle: {phi_a_st: -0.45636430749162177, dphi_a_st: 0.3280138445138161, bias: 0.16023565656625968}
      swing_ankle: {phi_a_sw: 0.05936929602803363, dphi_a_sw: -0.2943058133455296, bias: 0.04974941513007282}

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
    t_init: 0.7183865447201946
    learning_rates: {upper_body: 0.049294746032994996, inter_leg: 0.009409376809660419, stance_knee: 0.07293527939594187, swing_knee: 0.05843220647713003, stance_ankle: 0.08858424463940731, swing_ankle: 0.0022273874009651126}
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
      upper_body: {phi_b: 1.0077952137536155, dphi_b: 1.1971471199652666, bias: 0.4459162031603593}
      inter_leg: {phi_il: -1.611408373128255, dphi_il: -0.6490376693330017, bias: 0.8151468729834627}
      stance_knee: {phi_k_st: -2.234693890197663, dphi_k_st: -2.6582209709870916, bias: 2.3322381251473647}
      swing_knee: {phi_k_sw: -0.08920772639342912, dphi_k_sw: -0.24696937764151486, bias: 0.1349589440348491}
      stance_ankle: {phi_a_st: -2.8975926432569707, dphi_a_st: -0.05905956239926849, bias: -0.4152662317917134}
      swing_ankle: {phi_a_sw: -0.11667406528964039, dphi_a_sw: -0.07036740169600449, bias: 0.07027991693266214}
    init:
      upper_body: {phi_b: 0.1273150955668058, dphi_b: -0.21760322160236703, bias: 0.1560950742541089}
      inter_leg: {phi_il: 0.018903046199440186, dphi_il: 0.1526777189931128, bias: 0.007718902298843997}
      stance_knee: {phi_k_st: 0.15513483850973667, dphi_k_st: 0.37690041995750395, bias: 0.09661759592976041}
      swing_knee: {phi_k_sw: 0.19919511037038432, dphi_k_sw: 0.11095967764719951, bias: -0.3098401943353585}
      stance_ankle: {phi_a_st: -0.4523191907615783, dphi_a_st: 0.3185913126139671, bias: 0.13825791540656587}
      swing_ankle: {phi_a_sw: 0.07979469653927104, dphi_a_sw: -0.279769522393017, bias: 0.04496601419138986}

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
    t_init: 0.7404417568790627
    learning_rates: {upper_body: 0.18606041753510705, inter_leg: 0.026705589782059697, stance_knee: 0.22891606297199335, swing_knee: 0.03927985651268816, stance_ankle: 0.17857964835690604, swing_ankle: 0.15998113907605221}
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
      upper_body: {phi_b: 0.9771406631918338, dphi_b: 1.3196546164399696, bias: 0.42357595417216864}
      inter_leg: {phi_il: -1.5617416754917777, dphi_il: -0.6324181420877034, bias: 0.8107004775207313}
      stance_knee: {phi_k_st: -2.2928493049069543, dphi_k_st: -2.526800234554498, bias: 2.3420707822320117}
      swing_knee: {phi_k_sw: -0.08576280439645638, dphi_k_sw: -0.2233957378744355, bias: 0.12847264167607136}
      stance_ankle: {phi_a_st: -2.8179635098699896, dphi_a_st: -0.058971073565608156, bias: -0.4340235667376329}
      swing_ankle: {phi_a_sw: -0.1823628336296764, dphi_a_sw: -0.0694768731934276, bias: 0.07211466763907658}
    init:
      upper_body: {phi_b: 0.09848851072764035, dphi_b: -0.16201180580980634, bias: 0.1788000496021187}
      inter_leg: {phi_il: 0.0970432390414211, dphi_il: 0.1125483374561585, bias: 0.09139203537893582}
      stance_knee: {phi_k_st: 0.10367125225738212, dphi_k_st: 0.20510184387841113, bias: 0.12295283986018457}
      swing_knee: {phi_k_sw: 0.14663483957199433, dphi_k_sw: 0.12725647983047905, bias: -0.3092168234185274}
      stance_ankle: {phi_a_st: -0.5202750914520093, dphi_a_st: 0.3119197868150256, bias: 0.1686757183481897}
      swing_ankle: {phi_a_sw: 0.12208245971888303, dphi_a_sw: -0.3088013926689675, bias: -0.11028727853852106}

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
    t_init: 0.6935350257845011
    learning_rates: {upper_body: 0.06961830870198282, inter_leg: 0.12496123174389326, stance_knee: 0.1748922844164221, swing_knee: 0.25490453253531864, stance_ankle: 0.1312980907355773, swing_ankle: 0.06813986042313844}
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
      upper_body: {phi_b: 0.9817281402899365, dphi_b: 1.2742815917756505, bias: 0.4275749000355239}
      inter_leg: {phi_il: -1.6079114676823145, dphi_il: -0.664888682001948, bias: 0.8338433183663372}
      stance_knee: {phi_k_st: -2.222790944344706, dphi_k_st: -2.5211868724624145, bias: 2.314348720823327}
      swing_knee: {phi_k_sw: -0.12184020823848485, dphi_k_sw: -0.21318816713993427, bias: 0.11566004273748678}
      stance_ankle: {phi_a_st: -2.8871848615120186, dphi_a_st: -0.060907226812997144, bias: -0.4170396996550147}
      swing_ankle: {phi_a_sw: -0.11916631508386424, dphi_a_sw: -0.0891369783764132, bias: 0.04084189998058272}
    init:
      upper_body: {phi_b: 0.11012374405034216, dphi_b: -0.12443745488040833, bias: 0.17842221281520235}
      inter_leg: {phi_il: 0.014159144074137868, dphi_il: 0.14010852364882748, bias: -0.0017277849244225207}
      stance_knee: {phi_k_st: 0.15478722033476272, dphi_k_st: 0.18736123709964528, bias: 0.24110035669590427}
      swing_knee: {phi_k_sw: 0.19252124119151007, dphi_k_sw: 0.19512289556587886, bias: -0.2634823181645343}
      stance_ankle: {phi_a_st: -0.45462936045188856, dphi_a_st: 0.11756950026857485, bias: 0.15767364688425214}
      swing_ankle: {phi_a_sw: 0.067986208726876, dphi_a_sw: -0.28567645080548043, bias: -0.0881629218925747}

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
    t_init: 0.547089945239667
    learning_rates: {upper_body: 0.0039369094513566835, inter_leg: 0.4670319928002901, stance_knee: 0.10777684450549621, swing_knee: 0.06417565461870858, stance_ankle: 0.27317606730064914, swing_ankle: 0.02472615336776328}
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
      upper_body: {phi_b: 0.9704912450530125, dphi_b: 1.229257133230235, bias: 0.44516785675623133}
      inter_leg: {phi_il: -1.543680331638511, dphi_il: -0.6640729504150621, bias: 0.8115149087993597}
      stance_knee: {phi_k_st: -2.3049876768525457, dphi_k_st: -2.5401216246376612, bias: 2.340105533461273}
      swing_knee: {phi_k_sw: -0.09224771357105782, dphi_k_sw: -0.2053716980708145, bias: 0.11768607707953262}
      stance_ankle: {phi_a_st: -2.8811107655567803, dphi_a_st: -0.06828040011327782, bias: -0.37997342266529405}
      swing_ankle: {phi_a_sw: -0.13236256990490977, dphi_a_sw: -0.07422100781157832, bias: 0.07247629341850455}
    init:
      upper_body: {phi_b: 0.10841301816622144, dphi_b: -0.2395410779957964, bias: 0.14886813194598747}
      inter_leg: {phi_il: 0.14586223412445729, dphi_il: 0.13476659758754966, bias: 0.023340008107750866}
      stance_knee: {phi_k_st: 0.07031919310248332, dphi_k_st: 0.37980493152532, bias: 0.08839179035459037}
      swing_knee: {phi_k_sw: 0.19307718821776212, dphi_k_sw: 0.20645383179020646, bias: -0.2553720532736466}
      stance_ankle: {phi_a_st: -0.47052461016152536, dphi_a_st: 0.32464009062770577, bias: 0.1223384958675048}
      swing_ankle: {phi_a_sw: 0.08228064093628693, dphi_a_sw: -0.305938998984514, bias: 0.04208685726977323}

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
    t_init: 0.660784304341956
    learning_rates: {upper_body: 0.1344157893509098, inter_leg: 0.11132268352009925, stance_knee: 0.2580367583172726, swing_knee: 0.07817318917345388, stance_ankle: 0.12811020543000548, swing_ankle: 0.01193178275734792}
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
      upper_body: {phi_b: 0.9726005470271507, dphi_b: 1.2744726036223692, bias: 0.4050063371600657}
      inter_leg: {phi_il: -1.536117727221431, dphi_il: -0.659867691697677, bias: 0.7993500183109443}
      stance_knee: {phi_k_st: -2.3068428129376275, dphi_k_st: -2.414967484232525, bias: 2.360064513233176}
      swing_knee: {phi_k_sw: -0.08778585624068354, dphi_k_sw: -0.22906943127535193, bias: 0.10175901726261678}
      stance_ankle: {phi_a_st: -2.889697009614867, dphi_a_st: -0.054372448361794154, bias: -0.4171242997336672}
      swing_ankle: {phi_a_sw: -0.12084659700718951, dphi_a_sw: -0.08769774928462302, bias: 0.03479759431400606}
    init:
      upper_body: {phi_b: 0.08893837722978057, dphi_b: -0.15395293825929554, bias: 0.19379758222363752}
      inter_leg: {phi_il: 0.08443678562578678, dphi_il: 0.06700290887544431, bias: 0.0734843032170638}
      stance_knee: {phi_k_st: 0.1408464971302207, dphi_k_st: 0.06464135235265574, bias: 0.14161446289443233}
      swing_knee: {phi_k_sw: 0.14964863041133733, dphi_k_sw: 0.11908034724173001, bias: -0.270918885021833}
      stance_ankle: {phi_a_st: -0.4934366741635709, dphi_a_st: 0.3503196734471492, bias: 0.16432037259920756}
      swing_ankle: {phi_a_sw: 0.07281305098589771, dphi_a_sw: -0.28383403493592485, bias: -0.11249830035155449}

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
    t_init: 0.6379790235533946
    learning_rates: {upper_body: 0.050422757259312126, inter_leg: 0.07026441636594535, stance_knee: 0.2705525779621827, swing_knee: 0.04070081403774223, stance_ankle: 0.14079771317637368, swing_ankle: 0.15018483877006228}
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
      upper_body: {phi_b: 0.962886111803783, dphi_b: 1.241108609345486, bias: 0.41857471098416593}
      inter_leg: {phi_il: -1.551139134844379, dphi_il: -0.604216987595642, bias: 0.8133369275380287}
      stance_knee: {phi_k_st: -2.2840069576785638, dphi_k_st: -2.53083314973903, bias: 2.3403436776697264}
      swing_knee: {phi_k_sw: -0.09115543655403067, dphi_k_sw: -0.2271437009668474, bias: 0.10304885037444146}
      stance_ankle: {phi_a_st: -2.900789901480083, dphi_a_st: -0.013792472790088186, bias: -0.39739129118020733}
      swing_ankle: {phi_a_sw: -0.19575563503838642, dphi_a_sw: -0.05249669337569561, bias: 0.06115170261843905}
    init:
      upper_body: {phi_b: 0.08257685824738932, dphi_b: -0.24966131081612908, bias: 0.17430360498195477}
      inter_leg: {phi_il: 0.14281611271588796, dphi_il: 0.09983312791077008, bias: 0.019505225748295753}
      stance_knee: {phi_k_st: 0.06628725402065391, dphi_k_st: 0.19473888779952192, bias: 0.12119194550126769}
      swing_knee: {phi_k_sw: 0.1498533670010582, dphi_k_sw: 0.13654371555677006, bias: -0.2724604695935557}
      stance_ankle: {phi_a_st: -0.4833199878880155, dphi_a_st: 0.2816173933642638, bias: 0.15815694907141678}
      swing_ankle: {phi_a_sw: 0.10189662455890619, dphi_a_sw: -0.31818362738088896, bias: -0.11809315259456875}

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
    t_init: 0.6640292905913293
    learning_rates: {upper_body: 0.12008625506906816, inter_leg: 0.016826355366314306, stance_knee: 0.07411222993989926, swing_knee: 0.17734173987873952, stance_ankle: 0.019081684300758125, swing_ankle: 0.19338384134134665}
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
      upper_body: {phi_b: 0.9792646953478927, dphi_b: 1.179946240257609, bias: 0.42592158422337556}
      inter_leg: {phi_il: -1.534413515430664, dphi_il: -0.6259223326548138, bias: 0.791188822241859}
      stance_knee: {phi_k_st: -2.226089614061789, dphi_k_st: -2.5510628229015655, bias: 2.268960769890147}
      swing_knee: {phi_k_sw: -0.09153588595858539, dphi_k_sw: -0.1890634616047303, bias: 0.1356782803383973}
      stance_ankle: {phi_a_st: -2.8757682585648703, dphi_a_st: -0.10715083400788343, bias: -0.40266172581894544}
      swing_ankle: {phi_a_sw: -0.13045399399959556, dphi_a_sw: -0.0679325790287283, bias: 0.04253212355483817}
    init:
      upper_body: {phi_b: 0.07114184179705374, dphi_b: -0.23061618331216444, bias: 0.1878285374058604}
      inter_leg: {phi_il: 0.08041621297205272, dphi_il: 0.16672482400931013, bias: 0.10825007403665018}
      stance_knee: {phi_k_st: 0.1640190353967638, dphi_k_st: 0.37328694534860973, bias: 0.18081576656058113}
      swing_knee: {phi_k_sw: 0.1518627549076773, dphi_k_sw: 0.2200831611079078, bias: -0.29358498517548304}
      stance_ankle: {phi_a_st: -0.4505536548368706, dphi_a_st: 0.14985784331536342, bias: 0.16071866560284542}
      swing_ankle: {phi_a_sw: 0.0618961308650863, dphi_a_sw: -0.3036357128576887, bias: -0.1326443709300214}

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
    t_init: 0.7600074668167811
    learning_rates: {upper_body: 0.10918448448651459, inter_leg: 0.2583583480236642, stance_knee: 0.32971579404653667, swing_knee: 0.029925048442485756, stance_ankle: 0.03005814872151348, swing_ankle: 0.02745275046168676}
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
      upper_body: {phi_b: 0.9808033246562488, dphi_b: 1.1845378643964153, bias: 0.4246383477128663}
      inter_leg: {phi_il: -1.5456307243247818, dphi_il: -0.5998110267298374, bias: 0.8085092215759219}
      stance_knee: {phi_k_st: -2.2357338296978297, dphi_k_st: -2.542255830431668, bias: 2.2748749705854023}
      swing_knee: {phi_k_sw: -0.07931308887441664, dphi_k_sw: -0.18985719657325906, bias: 0.10455581787166833}
      stance_ankle: {phi_a_st: -2.8726402615018376, dphi_a_st: -0.10539887645998905, bias: -0.4031233293853131}
      swing_ankle: {phi_a_sw: -0.13303972125661967, dphi_a_sw: -0.06696681685484275, bias: 0.027821416043506107}
    init:
      upper_body: {phi_b: 0.07192906465049713, dphi_b: -0.2336431207833295, bias: 0.1855097070977456}
      inter_leg: {phi_il: 0.0880599923752506, dphi_il: 0.16167231613884592, bias: 0.05122753909270742}
      stance_knee: {phi_k_st: 0.210142888579596, dphi_k_st: 0.38014902287295177, bias: 0.15594848696926086}
      swing_knee: {phi_k_sw: 0.14410801823926678, dphi_k_sw: 0.22300602927284205, bias: -0.27006846790760514}
      stance_ankle: {phi_a_st: -0.4677901106309474, dphi_a_st: 0.14923844524835483, bias: 0.16125266400471056}
      swing_ankle: {phi_a_sw: 0.062158869888599, dphi_a_sw: -0.30531177677363636, bias: -0.1125285546252362}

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
    t_init: 0.7500810030161253
    learning_rates: {upper_body: 0.05817152517035265, inter_leg: 0.11918229574987423, stance_knee: 0.34628039061008253, swing_knee: 0.0007547835553817642, stance_ankle: 0.041307374036868655, swing_ankle: 0.08247606764366512}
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
      upper_body: {phi_b: 0.9662826068273307, dphi_b: 1.1718067459217048, bias: 0.41285743697287697}
      inter_leg: {phi_il: -1.5267045148917713, dphi_il: -0.6457436006005043, bias: 0.7910447579689834}
      stance_knee: {phi_k_st: -2.234950717283468, dphi_k_st: -2.600017353652625, bias: 2.3051336878896356}
      swing_knee: {phi_k_sw: -0.08320369584613577, dphi_k_sw: -0.24854325822457388, bias: 0.09993401883439285}
      stance_ankle: {phi_a_st: -2.875903297378146, dphi_a_st: -0.011659360674841628, bias: -0.4399272337866169}
      swing_ankle: {phi_a_sw: -0.19152567700112172, dphi_a_sw: -0.0537010409721421, bias: 0.04950843519288032}
    init:
      upper_body: {phi_b: 0.0705723142032779, dphi_b: -0.2340196772327655, bias: 0.17195686718197858}
      inter_leg: {phi_il: 0.0987065093637504, dphi_il: 0.07117460125470941, bias: 0.06954641227789565}
      stance_knee: {phi_k_st: 0.173800368117259, dphi_k_st: 0.390062494764823, bias: 0.211818603514084}
      swing_knee: {phi_k_sw: 0.14569935049491994, dphi_k_sw: 0.09534290528383083, bias: -0.24704423220235808}
      stance_ankle: {phi_a_st: -0.4505033123665817, dphi_a_st: 0.2788050498370629, bias: 0.16167733409903237}
      swing_ankle: {phi_a_sw: 0.08737660459212993, dphi_a_sw: -0.32029667812717943, bias: -0.0879830993785863}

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
    t_init: 0.6690383495934736
    learning_rates: {upper_body: 0.033446612930180857, inter_leg: 0.07459064144230497, stance_knee: 0.31484286510378123, swing_knee: 0.09026164047377891, stance_ankle: 0.10732361423445129, swing_ankle: 0.10966902413414864}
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
      upper_body: {phi_b: 0.9646956280935712, dphi_b: 1.2375529284486395, bias: 0.44317346740824454}
      inter_leg: {phi_il: -1.5556803262161119, dphi_il: -0.6060177764510999, bias: 0.8098850570006836}
      stance_knee: {phi_k_st: -2.291600885674522, dphi_k_st: -2.532441513745428, bias: 2.302258106046326}
      swing_knee: {phi_k_sw: -0.08543203329759765, dphi_k_sw: -0.2252619626912937, bias: 0.11356921174174162}
      stance_ankle: {phi_a_st: -2.918224386142641, dphi_a_st: -0.12078722434462905, bias: -0.40511270523740317}
      swing_ankle: {phi_a_sw: -0.19546530763450945, dphi_a_sw: -0.05310543874753844, bias: 0.04559440350021257}
    init:
      upper_body: {phi_b: 0.06353095247038462, dphi_b: -0.2663525514754711, bias: 0.14300326099722496}
      inter_leg: {phi_il: 0.1412338726002744, dphi_il: 0.10838540707806614, bias: 0.021323089009566636}
      stance_knee: {phi_k_st: 0.03474177952022789, dphi_k_st: 0.2148944375199796, bias: 0.16284226465485618}
      swing_knee: {phi_k_sw: 0.13725595235578694, dphi_k_sw: 0.11174038425764511, bias: -0.3063448833935154}
      stance_ankle: {phi_a_st: -0.4750776957488488, dphi_a_st: 0.14332966360615676, bias: 0.16988949967384676}
      swing_ankle: {phi_a_sw: 0.13310561301322943, dphi_a_sw: -0.3185653217945092, bias: -0.11055689489366612}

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
    t_init: 0.8004128148526455
    learning_rates: {upper_body: 0.15969421622425523, inter_leg: 0.07273612576514948, stance_knee: 0.2744937100305553, swing_knee: 0.005602440380914677, stance_ankle: 0.09555007314849695, swing_ankle: 0.08680289416355552}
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
      upper_body: {phi_b: 0.9627881076041365, dphi_b: 1.27764277474796, bias: 0.3978064208463404}
      inter_leg: {phi_il: -1.5408779912922455, dphi_il: -0.6960340345360889, bias: 0.8019926235634828}
      stance_knee: {phi_k_st: -2.2212858460315656, dphi_k_st: -2.532020861646577, bias: 2.291987382508053}
      swing_knee: {phi_k_sw: -0.09023421282276303, dphi_k_sw: -0.23485860592631663, bias: 0.10921684923778431}
      stance_ankle: {phi_a_st: -2.8772425957281986, dphi_a_st: -0.10408438731800224, bias: -0.44047765510663445}
      swing_ankle: {phi_a_sw: -0.2092591862797869, dphi_a_sw: -0.06384556227036033, bias: 0.03288713802257109}
    init:
      upper_body: {phi_b: 0.09421956915853963, dphi_b: -0.1262500384681468, bias: 0.21751262714757083}
      inter_leg: {phi_il: 0.10054564823277838, dphi_il: 0.09044442982579647, bias: 0.03891153125549632}
      stance_knee: {phi_k_st: 0.14697292633954787, dphi_k_st: 0.1929166205352762, bias: 0.2018313096864583}
      swing_knee: {phi_k_sw: 0.15722146031464015, dphi_k_sw: 0.130171765593232, bias: -0.26895702440548336}
      stance_ankle: {phi_a_st: -0.43488786018083414, dphi_a_st: 0.15241144174325832, bias: 0.13316014996967313}
      swing_ankle: {phi_a_sw: 0.09313064678820775, dphi_a_sw: -0.26784645980622906, bias: -0.1260792047218451}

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
    t_init: 0.6569933173145166
    learning_rates: {upper_body: 0.1108015875464696, inter_leg: 0.09964881882082954, stance_knee: 0.2996336446508797, swing_knee: 0.20468218431208718, stance_ankle: 0.1035488643579808, swing_ankle: 0.10774957342971225}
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
      upper_body: {phi_b: 0.9617312447421695, dphi_b: 1.1847455234627857, bias: 0.4003282643229628}
      inter_leg: {phi_il: -1.521959535908641, dphi_il: -0.6738528358050883, bias: 0.799349011012299}
      stance_knee: {phi_k_st: -2.2963781884603724, dphi_k_st: -2.5172219953128745, bias: 2.3388028432350154}
      swing_knee: {phi_k_sw: -0.0810703972853472, dphi_k_sw: -0.23409776897162912, bias: 0.09994733790158991}
      stance_ankle: {phi_a_st: -2.916080816432261, dphi_a_st: -0.11895254398996652, bias: -0.3971200380880939}
      swing_ankle: {phi_a_sw: -0.170310921166516, dphi_a_sw: -0.04959236344030286, bias: 0.039017805860451185}
    init:
      upper_body: {phi_b: 0.06518425289814467, dphi_b: -0.2211697407439561, bias: 0.1921096776179135}
      inter_leg: {phi_il: 0.09143563183839273, dphi_il: 0.07107532561815116, bias: 0.0675747499050021}
      stance_knee: {phi_k_st: 0.012479788898974838, dphi_k_st: 0.17399260809097383, bias: 0.09953109457099231}
      swing_knee: {phi_k_sw: 0.14531845070212557, dphi_k_sw: 0.10945701630418636, bias: -0.26583397107510176}
      stance_ankle: {phi_a_st: -0.4715942578768461, dphi_a_st: 0.12647635021835085, bias: 0.15612386142518642}
      swing_ankle: {phi_a_sw: 0.11200865282635819, dphi_a_sw: -0.3157851011759039, bias: -0.11518604223293413}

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
    t_init: 0.6902789946611837
    learning_rates: {upper_body: 0.026920258014302145, inter_leg: 0.05163307599971369, stance_knee: 0.0372137336375515, swing_knee: 0.1593203894788046, stance_ankle: 0.05748632335403253, swing_ankle: 0.3432385475719473}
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
      upper_body: {phi_b: 0.9667082987125477, dphi_b: 1.1730539754139155, bias: 0.42582790528673026}
      inter_leg: {phi_il: -1.5395402327781633, dphi_il: -0.646956758471928, bias: 0.8140778620123669}
      stance_knee: {phi_k_st: -2.2310178555235542, dphi_k_st: -2.5194070356707057, bias: 2.2777537206330676}
      swing_knee: {phi_k_sw: -0.08742133754963215, dphi_k_sw: -0.22237475727549805, bias: 0.12550591248050502}
      stance_ankle: {phi_a_st: -2.8889753982530064, dphi_a_st: -0.06698729039666833, bias: -0.4305655544061473}
      swing_ankle: {phi_a_sw: -0.21420333567032246, dphi_a_sw: -0.0996725109495428, bias: 0.03854367238056721}
    init:
      upper_body: {phi_b: 0.05798423647064766, dphi_b: -0.219987346456237, bias: 0.1736811303405471}
      inter_leg: {phi_il: 0.09289292824608214, dphi_il: 0.06831737506209547, bias: 0.02990328028077613}
      stance_knee: {phi_k_st: 0.14700206119760428, dphi_k_st: 0.20237152161812563, bias: 0.1643002783379814}
      swing_knee: {phi_k_sw: 0.14189222629605444, dphi_k_sw: 0.13003126401751935, bias: -0.2982832636539091}
      stance_ankle: {phi_a_st: -0.47136581112976644, dphi_a_st: 0.2659001198178926, bias: 0.1758072304929556}
      swing_ankle: {phi_a_sw: 0.1315532413323017, dphi_a_sw: -0.2946109341504787, bias: -0.11576475174674151}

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
    t_init: 0.6533237865959838
    learning_rates: {upper_body: 0.0013654346959965091, inter_leg: 0.2081986893079681, stance_knee: 0.023057389849206952, swing_knee: 0.06930844925672988, stance_ankle: 0.0010325672149514298, swing_ankle: 0.015030933684292654}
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
      upper_body: {phi_b: 0.965932245352416, dphi_b: 1.1781177506299487, bias: 0.4089963012824535}
      inter_leg: {phi_il: -1.567722289033413, dphi_il: -0.6172291609155242, bias: 0.7939043565269602}
      stance_knee: {phi_k_st: -2.2500529390625528, dphi_k_st: -2.5141114450089206, bias: 2.3082833587576492}
      swing_knee: {phi_k_sw: -0.08174890805678688, dphi_k_sw: -0.23689458528111837, bias: 0.10347334122110163}
      stance_ankle: {phi_a_st: -2.8982057025599355, dphi_a_st: -0.061596133209035224, bias: -0.39595393704237825}
      swing_ankle: {phi_a_sw: -0.1772215806617493, dphi_a_sw: -0.08620127871560691, bias: 0.04674138666010711}
    init:
      upper_body: {phi_b: 0.06058600432743005, dphi_b: -0.2093107205859716, bias: 0.20141307792221366}
      inter_leg: {phi_il: 0.08890861490884729, dphi_il: 0.10865114764883514, bias: 0.07069194124502814}
      stance_knee: {phi_k_st: 0.22087659076010951, dphi_k_st: 0.21251433255170807, bias: 0.18051974377086644}
      swing_knee: {phi_k_sw: 0.19135040943053305, dphi_k_sw: 0.10648862613153603, bias: -0.24051008883208974}
      stance_ankle: {phi_a_st: -0.48472565218403907, dphi_a_st: 0.26457722202142653, bias: 0.15235753347304692}
      swing_ankle: {phi_a_sw: 0.10632077673580127, dphi_a_sw: -0.29735695117215105, bias: -0.12049366830073457}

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
    t_init: 0.6425600273496643
    learning_rates: {upper_body: 0.11081984715773721, inter_leg: 0.21735947216581472, stance_knee: 0.1581475059467349, swing_knee: 0.01678658192787008, stance_ankle: 0.05617066347998463, swing_ankle: 0.0033959699207126853}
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
      upper_body: {phi_b: 0.9450022917557903, dphi_b: 1.1824610959871005, bias: 0.41048477448540927}
      inter_leg: {phi_il: -1.567851294795611, dphi_il: -0.6727747562881573, bias: 0.8027980258730608}
      stance_knee: {phi_k_st: -2.233364709030737, dphi_k_st: -2.5425691366449374, bias: 2.308498923818286}
      swing_knee: {phi_k_sw: -0.09271833459995445, dphi_k_sw: -0.23207286943805933, bias: 0.137569223581352}
      stance_ankle: {phi_a_st: -2.907266222304618, dphi_a_st: -0.11434763387685126, bias: -0.4165295052766576}
      swing_ankle: {phi_a_sw: -0.18461355543977667, dphi_a_sw: -0.04019297142871154, bias: 0.04984087716111789}
    init:
      upper_body: {phi_b: 0.07138048867557516, dphi_b: -0.2143244245291938, bias: 0.20664756764960912}
      inter_leg: {phi_il: 0.1229046055667839, dphi_il: 0.07133634258154223, bias: 0.09761275362643787}
      stance_knee: {phi_k_st: 0.15951971137814341, dphi_k_st: 0.19685973391333267, bias: 0.17823988167957053}
      swing_knee: {phi_k_sw: 0.15171814466732883, dphi_k_sw: 0.11377453264510472, bias: -0.2935778098966339}
      stance_ankle: {phi_a_st: -0.4703096138298262, dphi_a_st: 0.12516307134642718, bias: 0.17583831788116555}
      swing_ankle: {phi_a_sw: 0.08465959066176909, dphi_a_sw: -0.3203255878948871, bias: -0.12866620563400838}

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
    t_init: 0.6033599114666874
    learning_rates: {upper_body: 0.02074672349399799, inter_leg: 0.23634951664722073, stance_knee: 0.22322196066662991, swing_knee: 0.1275789483721837, stance_ankle: 0.16161457651333033, swing_ankle: 0.41654172387399974}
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
      upper_body: {phi_b: 0.9438158326899881, dphi_b: 1.2472718456408582, bias: 0.39969110245572637}
      inter_leg: {phi_il: -1.5534111077094601, dphi_il: -0.6974220929799528, bias: 0.8244394488654523}
      stance_knee: {phi_k_st: -2.301830809712289, dphi_k_st: -2.531538235637811, bias: 2.337491914921521}
      swing_knee: {phi_k_sw: -0.10513100268934707, dphi_k_sw: -0.27487686513417864, bias: 0.10778375524954903}
      stance_ankle: {phi_a_st: -2.931297398854264, dphi_a_st: -0.06312412526898913, bias: -0.4143457072750558}
      swing_ankle: {phi_a_sw: -0.1800201696786572, dphi_a_sw: -0.07833455004377189, bias: 0.04453753102157149}
    init:
      upper_body: {phi_b: 0.07150277241707978, dphi_b: -0.26412045241221455, bias: 0.18773807358031033}
      inter_leg: {phi_il: 0.14659051633813125, dphi_il: 0.06878401788344456, bias: 0.06115935439675495}
      stance_knee: {phi_k_st: 0.012986916205158926, dphi_k_st: 0.1927432715528448, bias: 0.1257341525189681}
      swing_knee: {phi_k_sw: 0.15628050055562887, dphi_k_sw: 0.13119355808228195, bias: -0.25947360397496083}
      stance_ankle: {phi_a_st: -0.44238557625772307, dphi_a_st: 0.27326108834473206, bias: 0.1703142466582523}
      swing_ankle: {phi_a_sw: 0.08343853414455146, dphi_a_sw: -0.30328053214456224, bias: -0.1138415692868845}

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
    t_init: 0.6242873126730958
    learning_rates: {upper_body: 0.20879162324285921, inter_leg: 0.01909188097324216, stance_knee: 0.02402369219274848, swing_knee: 0.09247494716124292, stance_ankle: 0.009172961590756402, swing_ankle: 0.016712888151626817}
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
      upper_body: {phi_b: 0.9918838912260699, dphi_b: 1.257076258774867, bias: 0.43224881154230854}
      inter_leg: {phi_il: -1.5411727857134299, dphi_il: -0.6475326993272588, bias: 0.7908842605988619}
      stance_knee: {phi_k_st: -2.2947975128175946, dphi_k_st: -2.4915216141800878, bias: 2.337262564822825}
      swing_knee: {phi_k_sw: -0.09239141869575307, dphi_k_sw: -0.260159401376879, bias: 0.10481249880588049}
      stance_ankle: {phi_a_st: -2.919832610718366, dphi_a_st: -0.07116923846058182, bias: -0.4010810153209461}
      swing_ankle: {phi_a_sw: -0.17742153527717022, dphi_a_sw: -0.059039296196312915, bias: 0.04138852527925587}
    init:
      upper_body: {phi_b: 0.09373151775359054, dphi_b: -0.27065096137465167, bias: 0.19589914540756148}
      inter_leg: {phi_il: 0.08943363242116716, dphi_il: 0.13645025024576782, bias: 0.0692963723905193}
      stance_knee: {phi_k_st: 0.00877120591942089, dphi_k_st: 0.1541743428691876, bias: 0.18827597574024735}
      swing_knee: {phi_k_sw: 0.15068649321346608, dphi_k_sw: 0.08497449987547138, bias: -0.24289250803980922}
      stance_ankle: {phi_a_st: -0.45994584641369873, dphi_a_st: 0.25895623239399523, bias: 0.16211144224164342}
      swing_ankle: {phi_a_sw: 0.08628653774427475, dphi_a_sw: -0.26098645095169487, bias: -0.1149879576985064}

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
    t_init: 0.5936413388841218
    learning_rates: {upper_body: 0.2786843540060026, inter_leg: 0.13765317624459794, stance_knee: 0.12107052705001028, swing_knee: 0.14863068936382545, stance_ankle: 0.17884553321774324, swing_ankle: 0.001987321419256817}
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
      upper_body: {phi_b: 0.9746847102060904, dphi_b: 1.1953472690406965, bias: 0.3963562695056232}
      inter_leg: {phi_il: -1.5595987922006707, dphi_il: -0.6497971117457437, bias: 0.7892422640160718}
      stance_knee: {phi_k_st: -2.2899749894253945, dphi_k_st: -2.4708425998209047, bias: 2.351262531198666}
      swing_knee: {phi_k_sw: -0.06712216678110522, dphi_k_sw: -0.24557508712554593, bias: 0.0930313105303748}
      stance_ankle: {phi_a_st: -2.88224747600662, dphi_a_st: -0.07317537949307014, bias: -0.4395499224191214}
      swing_ankle: {phi_a_sw: -0.19490720346318474, dphi_a_sw: -0.03941996931523366, bias: 0.03775191143607685}
    init:
      upper_body: {phi_b: 0.09425688859768248, dphi_b: -0.22124881120052678, bias: 0.22170218052188237}
      inter_leg: {phi_il: 0.11415218896784593, dphi_il: 0.08827689372373856, bias: 0.0698619870836358}
      stance_knee: {phi_k_st: -0.009078435927993605, dphi_k_st: 0.14003913901470602, bias: 0.12478675820388699}
      swing_knee: {phi_k_sw: 0.14806795032789294, dphi_k_sw: 0.07029130060650586, bias: -0.2808533341857837}
      stance_ankle: {phi_a_st: -0.46018561994211005, dphi_a_st: 0.2784261735894913, bias: 0.14237384625843696}
      swing_ankle: {phi_a_sw: 0.0984969635927319, dphi_a_sw: -0.32894815882619727, bias: 0.019646922242422288}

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
    t_init: 0.5941809874960275
    learning_rates: {upper_body: 0.19970856605831758, inter_leg: 0.05099012768008388, stance_knee: 0.054489744293339124, swing_knee: 0.06631151119099023, stance_ankle: 0.10958666284692074, swing_ankle: 0.4624523089287952}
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
      upper_body: {phi_b: 0.958099787785333, dphi_b: 1.2341179206904176, bias: 0.4011930409165068}
      inter_leg: {phi_il: -1.545487128808907, dphi_il: -0.6936725613986071, bias: 0.8120988472663808}
      stance_knee: {phi_k_st: -2.2266035716451733, dphi_k_st: -2.517238778824981, bias: 2.3170445568521507}
      swing_knee: {phi_k_sw: -0.08576832333199987, dphi_k_sw: -0.2737737274677295, bias: 0.10133799636663306}
      stance_ankle: {phi_a_st: -2.897058058444839, dphi_a_st: -0.07131179727451456, bias: -0.4156007957710176}
      swing_ankle: {phi_a_sw: -0.12391336069420919, dphi_a_sw: -0.18313097811833612, bias: 0.04282659641577261}
    init:
      upper_body: {phi_b: 0.07043398848722497, dphi_b: -0.2860006444546037, bias: 0.2200772010564358}
      inter_leg: {phi_il: 0.06677840823224622, dphi_il: 0.0773985072210395, bias: 0.09048268989091389}
      stance_knee: {phi_k_st: 0.1527537103521055, dphi_k_st: 0.1371222710944126, bias: 0.1126805457696504}
      swing_knee: {phi_k_sw: 0.18212945730139515, dphi_k_sw: 0.12013400723307863, bias: -0.23584089996441082}
      stance_ankle: {phi_a_st: -0.4995633283434013, dphi_a_st: 0.2708507656608223, bias: 0.17949095736824885}
      swing_ankle: {phi_a_sw: 0.10355884481321707, dphi_a_sw: -0.33811573294622727, bias: -0.09916050662304902}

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
    t_init: 0.5028500417113724
    learning_rates: {upper_body: 0.19057918100849347, inter_leg: 0.05289349150667877, stance_knee: 0.01585444430043137, swing_knee: 0.22394937211531857, stance_ankle: 0.07764376757511289, swing_ankle: 0.0745445752378504}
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
      upper_body: {phi_b: 0.9626981057469026, dphi_b: 1.1800937801317468, bias: 0.3877591663218456}
      inter_leg: {phi_il: -1.5030800655561514, dphi_il: -0.6706329764067075, bias: 0.7852011037039707}
      stance_knee: {phi_k_st: -2.2269529658761087, dphi_k_st: -2.528502258192841, bias: 2.312911376545392}
      swing_knee: {phi_k_sw: -0.09026758008443023, dphi_k_sw: -0.23233456548419038, bias: 0.11780258245090637}
      stance_ankle: {phi_a_st: -2.865746311625607, dphi_a_st: -0.06891306291610375, bias: -0.4405607541821361}
      swing_ankle: {phi_a_sw: -0.19720415304190284, dphi_a_sw: -0.052975264971761735, bias: 0.05985081820916102}
    init:
      upper_body: {phi_b: 0.05905195799489936, dphi_b: -0.2167063159650925, bias: 0.2279803574398189}
      inter_leg: {phi_il: 0.09129414858140013, dphi_il: 0.1402685515573424, bias: 0.07773788263733647}
      stance_knee: {phi_k_st: 0.1752163442296582, dphi_k_st: 0.18552062455029747, bias: 0.17206179181674564}
      swing_knee: {phi_k_sw: 0.1406401728797615, dphi_k_sw: 0.07804124477521637, bias: -0.26809459985364364}
      stance_ankle: {phi_a_st: -0.45068894232312867, dphi_a_st: 0.2693229166578335, bias: 0.14752114240326175}
      swing_ankle: {phi_a_sw: 0.0884856264789409, dphi_a_sw: -0.3309136223953132, bias: -0.11623154430224704}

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
    t_init: 0.7534494915414145
    learning_rates: {upper_body: 0.052481176706063226, inter_leg: 0.06871014611312978, stance_knee: 0.2576940217519881, swing_knee: 0.22143515311831705, stance_ankle: 0.12538020606543693, swing_ankle: 0.10943198259598391}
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
      upper_body: {phi_b: 0.977721105103789, dphi_b: 1.180009735400583, bias: 0.4118102265910271}
      inter_leg: {phi_il: -1.5601549916827633, dphi_il: -0.6487839343844521, bias: 0.7890803221968843}
      stance_knee: {phi_k_st: -2.26015002614037, dphi_k_st: -2.572127428045145, bias: 2.290312047153636}
      swing_knee: {phi_k_sw: -0.07930283383657068, dphi_k_sw: -0.2563889629708973, bias: 0.09793032113980714}
      stance_ankle: {phi_a_st: -2.9022359995636395, dphi_a_st: -0.07512880913832154, bias: -0.3964099947781878}
      swing_ankle: {phi_a_sw: -0.18099101785145, dphi_a_sw: -0.046808382656241876, bias: 0.05274802968819563}
    init:
      upper_body: {phi_b: 0.07940824218888042, dphi_b: -0.22830043795760568, bias: 0.19732753054375105}
      inter_leg: {phi_il: 0.09469813220252676, dphi_il: 0.17884819348474737, bias: 0.09787769030641241}
      stance_knee: {phi_k_st: 0.1920685496171623, dphi_k_st: 0.09553038231820786, bias: 0.19813875605003112}
      swing_knee: {phi_k_sw: 0.13807799421271816, dphi_k_sw: 0.07190383775435016, bias: -0.25622384092990247}
      stance_ankle: {phi_a_st: -0.4815788339361098, dphi_a_st: 0.27017143678124217, bias: 0.15869557215144448}
      swing_ankle: {phi_a_sw: 0.08631258592569463, dphi_a_sw: -0.30311825750152693, bias: -0.11715264015768072}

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
    t_init: 0.7405933081519981
    learning_rates: {upper_body: 0.07296400607944792, inter_leg: 0.3587478961047079, stance_knee: 0.18365364964887634, swing_knee: 0.04011291696054517, stance_ankle: 0.07440683271339726, swing_ankle: 0.077081869313215}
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
      upper_body: {phi_b: 0.9629881171287911, dphi_b: 1.1855914114709083, bias: 0.4086627249019587}
      inter_leg: {phi_il: -1.5542706387370584, dphi_il: -0.6277059509119937, bias: 0.7825863044790089}
      stance_knee: {phi_k_st: -2.2642555698209965, dphi_k_st: -2.518504962210202, bias: 2.3010522577919366}
      swing_knee: {phi_k_sw: -0.07208860140742535, dphi_k_sw: -0.24149880734521725, bias: 0.08856145417679638}
      stance_ankle: {phi_a_st: -2.8943807146572325, dphi_a_st: -0.11427126529171952, bias: -0.46021655058134747}
      swing_ankle: {phi_a_sw: -0.19347349482119897, dphi_a_sw: -0.06983076595769298, bias: 0.061145748287080894}
    init:
      upper_body: {phi_b: 0.06448153993679608, dphi_b: -0.20672878349622315, bias: 0.20758800666310395}
      inter_leg: {phi_il: 0.11073200887264913, dphi_il: 0.15688557672079648, bias: 0.05621216330820038}
      stance_knee: {phi_k_st: 0.18801217992343447, dphi_k_st: 0.11514565232711156, bias: 0.18081980944237158}
      swing_knee: {phi_k_sw: 0.15373501351310614, dphi_k_sw: 0.1445481262741015, bias: -0.23220288904009773}
      stance_ankle: {phi_a_st: -0.4995876416701475, dphi_a_st: 0.12471679192750906, bias: 0.15462251942527683}
      swing_ankle: {phi_a_sw: 0.10485233267561814, dphi_a_sw: -0.2504006844193059, bias: -0.11960771187971422}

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
    t_init: 0.7405933081519981
    learning_rates: {upper_body: 0.07296400607944792, inter_leg: 0.3587478961047079, stance_knee: 0.18365364964887634, swing_knee: 0.04011291696054517, stance_ankle: 0.07440683271339726, swing_ankle: 0.077081869313215}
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
      upper_body: {phi_b: 0.9629881171287911, dphi_b: 1.1855914114709083, bias: 0.4086627249019587}
      inter_leg: {phi_il: -1.5542706387370584, dphi_il: -0.6277059509119937, bias: 0.7825863044790089}
      stance_knee: {phi_k_st: -2.2642555698209965, dphi_k_st: -2.518504962210202, bias: 2.3010522577919366}
      swing_knee: {phi_k_sw: -0.07208860140742535, dphi_k_sw: -0.24149880734521725, bias: 0.08856145417679638}
      stance_ankle: {phi_a_st: -2.8943807146572325, dphi_a_st: -0.11427126529171952, bias: -0.46021655058134747}
      swing_ankle: {phi_a_sw: -0.19347349482119897, dphi_a_sw: -0.06983076595769298, bias: 0.061145748287080894}
    init:
      upper_body: {phi_b: 0.06448153993679608, dphi_b: -0.20672878349622315, bias: 0.20758800666310395}
      inter_leg: {phi_il: 0.11073200887264913, dphi_il: 0.15688557672079648, bias: 0.05621216330820038}
      stance_knee: {phi_k_st: 0.18801217992343447, dphi_k_st: 0.11514565232711156, bias: 0.18081980944237158}
      swing_knee: {phi_k_sw: 0.15373501351310614, dphi_k_sw: 0.1445481262741015, bias: -0.23220288904009773}
      stance_ankle: {phi_a_st: -0.4995876416701475, dphi_a_st: 0.12471679192750906, bias: 0.15462251942527683}
      swing_ankle: {phi_a_sw: 0.10485233267561814, dphi_a_sw: -0.2504006844193059, bias: -0.11960771187971422}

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
    t_init: 0.7328790658248495
    learning_rates: {upper_body: 0.0910031478971649, inter_leg: 0.12155178514320707, stance_knee: 0.07464243679950334, swing_knee: 0.24728328372493355, stance_ankle: 0.17675449629093765, swing_ankle: 0.16230544771148167}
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
      upper_body: {phi_b: 0.9574410712199849, dphi_b: 1.201468860778115, bias: 0.41792208740628034}
      inter_leg: {phi_il: -1.5035241311666099, dphi_il: -0.6890290040011622, bias: 0.8344482705838187}
      stance_knee: {phi_k_st: -2.2330465125007715, dphi_k_st: -2.532588310125762, bias: 2.3123758761857838}
      swing_knee: {phi_k_sw: -0.06707006325023984, dphi_k_sw: -0.23713179645062982, bias: 0.0820027353308821}
      stance_ankle: {phi_a_st: -2.8761282701373103, dphi_a_st: -0.1176126207404559, bias: -0.386275681679155}
      swing_ankle: {phi_a_sw: -0.20071093020073957, dphi_a_sw: -0.046159667813432455, bias: 0.030705501127242314}
    init:
      upper_body: {phi_b: 0.0738175236611276, dphi_b: -0.2292233038180877, bias: 0.2173662574039043}
      inter_leg: {phi_il: 0.09469679410448097, dphi_il: 0.11798662272422786, bias: 0.06892159347944425}
      stance_knee: {phi_k_st: 0.17093515751621308, dphi_k_st: 0.10734991358474918, bias: 0.19579786615087028}
      swing_knee: {phi_k_sw: 0.12963957839063803, dphi_k_sw: 0.15870495842618942, bias: -0.21383850962826184}
      stance_ankle: {phi_a_st: -0.4687832132146461, dphi_a_st: 0.11692649185516997, bias: 0.12544271935448773}
      swing_ankle: {phi_a_sw: 0.11157210570704189, dphi_a_sw: -0.26089059019493277, bias: -0.11702752595285233}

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
    t_init: 0.7433666363579732
    learning_rates: {upper_body: 0.08829480246446536, inter_leg: 0.16365965817924005, stance_knee: 0.05909214196120927, swing_knee: 0.18105710530087316, stance_ankle: 0.2342054130290239, swing_ankle: 0.2046673673299519}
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
      upper_body: {phi_b: 0.9635256013162183, dphi_b: 1.179757885101985, bias: 0.4096178275711183}
      inter_leg: {phi_il: -1.4962680861983908, dphi_il: -0.6430132210716061, bias: 0.7773053608422746}
      stance_knee: {phi_k_st: -2.2386123705877026, dphi_k_st: -2.568169965667283, bias: 2.3030036093135}
      swing_knee: {phi_k_sw: -0.0886846577441404, dphi_k_sw: -0.24832981893927494, bias: 0.10435222089232321}
      stance_ankle: {phi_a_st: -2.8503426310645583, dphi_a_st: -0.06526563323950894, bias: -0.40404789580528977}
      swing_ankle: {phi_a_sw: -0.18578000057437943, dphi_a_sw: -0.0355130405923503, bias: 0.05475264807823147}
    init:
      upper_body: {phi_b: 0.07014388521397802, dphi_b: -0.21484953489285163, bias: 0.2142011380970593}
      inter_leg: {phi_il: 0.09877823688265137, dphi_il: 0.07569482181917178, bias: 0.06112968992085603}
      stance_knee: {phi_k_st: 0.19037818827424596, dphi_k_st: 0.23692550150278904, bias: 0.19674024516203842}
      swing_knee: {phi_k_sw: 0.14088757541120367, dphi_k_sw: 0.09362308809232904, bias: -0.24635880412372366}
      stance_ankle: {phi_a_st: -0.5199487955073561, dphi_a_st: 0.34378163716827836, bias: 0.16140868467818903}
      swing_ankle: {phi_a_sw: 0.10463348696355644, dphi_a_sw: -0.3173118026136468, bias: -0.10283126725563117}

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
    t_init: 0.7197857263709988
    learning_rates: {upper_body: 0.033402304011479596, inter_leg: 0.1790624994714046, stance_knee: 0.015161295059264609, swing_knee: 0.002928840830158, stance_ankle: 0.19291855972619631, swing_ankle: 0.010074731784993234}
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
      upper_body: {phi_b: 0.9652343425214951, dphi_b: 1.1891542382524412, bias: 0.4046436473858126}
      inter_leg: {phi_il: -1.4984138930690194, dphi_il: -0.700548859890746, bias: 0.7960204398795623}
      stance_knee: {phi_k_st: -2.2474896793727934, dphi_k_st: -2.5784580362446796, bias: 2.3089225886659612}
      swing_knee: {phi_k_sw: -0.10140726907636385, dphi_k_sw: -0.23104404317358707, bias: 0.0915153044477981}
      stance_ankle: {phi_a_st: -2.903139561805035, dphi_a_st: -0.07179963060599558, bias: -0.3968870677591102}
      swing_ankle: {phi_a_sw: -0.18204421017533026, dphi_a_sw: -0.047347822521986535, bias: 0.05573089752248183}
    init:
      upper_body: {phi_b: 0.07364237182012714, dphi_b: -0.19862635778469387, bias: 0.21282679724226472}
      inter_leg: {phi_il: 0.1009125399980245, dphi_il: 0.05538054305836226, bias: 0.08452700350091924}
      stance_knee: {phi_k_st: 0.13119344858305806, dphi_k_st: 0.2506696643516465, bias: 0.19494106400601402}
      swing_knee: {phi_k_sw: 0.13241641180777738, dphi_k_sw: 0.11692350675478903, bias: -0.28670383182698017}
      stance_ankle: {phi_a_st: -0.4949095942660717, dphi_a_st: 0.26302993058748586, bias: 0.1376401668553854}
      swing_ankle: {phi_a_sw: 0.11555493092315128, dphi_a_sw: -0.3242776605096461, bias: -0.12990687801008557}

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
    t_init: 0.751254659581858
    learning_rates: {upper_body: 0.008919550565762484, inter_leg: 0.11942563706482895, stance_knee: 0.04879110069577551, swing_knee: 0.0305129919578839, stance_ankle: 0.21172713052838638, swing_ankle: 0.04618053711763399}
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
      upper_body: {phi_b: 0.9651145538152909, dphi_b: 1.1890619433713994, bias: 0.4041510684311616}
      inter_leg: {phi_il: -1.4995104636502734, dphi_il: -0.7049078456570932, bias: 0.7988049029984439}
      stance_knee: {phi_k_st: -2.2463953740716245, dphi_k_st: -2.5804774048686623, bias: 2.306748404454297}
      swing_knee: {phi_k_sw: -0.10020432942997573, dphi_k_sw: -0.2292465354774481, bias: 0.09168185062119312}
      stance_ankle: {phi_a_st: -2.890917865156161, dphi_a_st: -0.07346628416441574, bias: -0.4060600138895015}
      swing_ankle: {phi_a_sw: -0.1809534003383228, dphi_a_sw: -0.04547896889597635, bias: 0.052747760810181475}
    init:
      upper_body: {phi_b: 0.07373732984310934, dphi_b: -0.1984619828959195, bias: 0.21378764982370127}
      inter_leg: {phi_il: 0.09467117929475388, dphi_il: 0.05124569954676116, bias: 0.08899142290781548}
      stance_knee: {phi_k_st: 0.12963817660365368, dphi_k_st: 0.24787016855202085, bias: 0.19615820765386524}
      swing_knee: {phi_k_sw: 0.1316348735149502, dphi_k_sw: 0.11709598088398875, bias: -0.2875815169847128}
      stance_ankle: {phi_a_st: -0.49697144014128897, dphi_a_st: 0.25853321450063704, bias: 0.12987171189548405}
      swing_ankle: {phi_a_sw: 0.11507364938337432, dphi_a_sw: -0.3288082684422604, bias: -0.13466634813594497}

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
    t_init: 0.7288570278451064
    learning_rates: {upper_body: 0.051185327435939516, inter_leg: 0.06027774152256923, stance_knee: 0.14444353468198368, swing_knee: 0.32226038157702586, stance_ankle: 0.4256984585065329, swing_ankle: 0.1222935780998431}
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
      upper_body: {phi_b: 0.9794852361730001, dphi_b: 1.172314690768984, bias: 0.4078769011211437}
      inter_leg: {phi_il: -1.5550310033840284, dphi_il: -0.6778105436662352, bias: 0.8002955550994775}
      stance_knee: {phi_k_st: -2.247097001167759, dphi_k_st: -2.658866367214964, bias: 2.315119819909622}
      swing_knee: {phi_k_sw: -0.09440898894278743, dphi_k_sw: -0.25346908998572376, bias: 0.07757830145459349}
      stance_ankle: {phi_a_st: -2.838835946257466, dphi_a_st: -0.05192753553207695, bias: -0.4124240740499676}
      swing_ankle: {phi_a_sw: -0.17337555652142922, dphi_a_sw: -0.06735603410741717, bias: 0.03718055446515472}
    init:
      upper_body: {phi_b: 0.10277403572553855, dphi_b: -0.21774050586063645, bias: 0.17569504844357786}
      inter_leg: {phi_il: 0.19815040140714427, dphi_il: 0.07466169606308526, bias: 0.0925704922753759}
      stance_knee: {phi_k_st: 0.18982136640314892, dphi_k_st: 0.3727597586639031, bias: 0.1898063188991004}
      swing_knee: {phi_k_sw: 0.13800716642312433, dphi_k_sw: 0.06172002879090768, bias: -0.23309975405368383}
      stance_ankle: {phi_a_st: -0.4595462487359891, dphi_a_st: 0.3321233542613189, bias: 0.11840824617227352}
      swing_ankle: {phi_a_sw: 0.13118928688480289, dphi_a_sw: -0.2686471057114533, bias: -0.1381229885260214}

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
    t_init: 0.7045968823913417
    learning_rates: {upper_body: 0.004079388943594988, inter_leg: 0.13472806552099956, stance_knee: 0.4804754495573799, swing_knee: 0.2092183913752106, stance_ankle: 0.27629331266212087, swing_ankle: 0.003373916228091703}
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
      upper_body: {phi_b: 0.976616344258416, dphi_b: 1.1713111415803679, bias: 0.4074241292207771}
      inter_leg: {phi_il: -1.481482856575233, dphi_il: -0.6887488629962882, bias: 0.7931245838819826}
      stance_knee: {phi_k_st: -2.2648910517858303, dphi_k_st: -2.543814538817449, bias: 2.3145872741146594}
      swing_knee: {phi_k_sw: -0.05987933961433058, dphi_k_sw: -0.22797296688752525, bias: 0.08456918692745005}
      stance_ankle: {phi_a_st: -2.8610995966185255, dphi_a_st: -0.025710084139318468, bias: -0.44463063735063824}
      swing_ankle: {phi_a_sw: -0.17563829430925026, dphi_a_sw: -0.0713896081698265, bias: 0.033052983287313535}
    init:
      upper_body: {phi_b: 0.10098384403203127, dphi_b: -0.206165615957552, bias: 0.18013105721868847}
      inter_leg: {phi_il: 0.08841267551241648, dphi_il: 0.04320372519674015, bias: 0.07480665626416987}
      stance_knee: {phi_k_st: 0.1907525710624559, dphi_k_st: 0.20753560210474004, bias: 0.19297046758480102}
      swing_knee: {phi_k_sw: 0.13629631415637664, dphi_k_sw: 0.09434881421977681, bias: -0.22676821888408072}
      stance_ankle: {phi_a_st: -0.5041991719380082, dphi_a_st: 0.2842002758772427, bias: 0.16664361607142367}
      swing_ankle: {phi_a_sw: 0.1106824282591702, dphi_a_sw: -0.27374896382314556, bias: -0.11328762956206227}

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
    t_init: 0.6851923816782294
    learning_rates: {upper_body: 0.0233236829661977, inter_leg: 0.13472806552099956, stance_knee: 0.009423132603544465, swing_knee: 0.2092183913752106, stance_ankle: 0.27629331266212087, swing_ankle: 0.003373916228091703}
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
      upper_body: {phi_b: 0.976616344258416, dphi_b: 1.1713111415803679, bias: 0.428082777078412}
      inter_leg: {phi_il: -1.4791758061942717, dphi_il: -0.6035336970891227, bias: 0.7931245838819826}
      stance_knee: {phi_k_st: -2.2648910517858303, dphi_k_st: -2.543814538817449, bias: 2.343196640803974}
      swing_knee: {phi_k_sw: -0.05987933961433058, dphi_k_sw: -0.22797296688752525, bias: 0.09077317879199193}
      stance_ankle: {phi_a_st: -2.852131925243042, dphi_a_st: -0.025710084139318468, bias: -0.44463063735063824}
      swing_ankle: {phi_a_sw: -0.17563829430925026, dphi_a_sw: -0.0713896081698265, bias: 0.031413057442401845}
    init:
      upper_body: {phi_b: 0.10098384403203127, dphi_b: -0.206165615957552, bias: 0.20292908923611616}
      inter_leg: {phi_il: 0.09303227623841454, dphi_il: 0.0329744584793677, bias: 0.07480665626416987}
      stance_knee: {phi_k_st: 0.1907525710624559, dphi_k_st: 0.20753560210474004, bias: 0.18729715233892727}
      swing_knee: {phi_k_sw: 0.13629631415637664, dphi_k_sw: 0.09434881421977681, bias: -0.2363350303887347}
      stance_ankle: {phi_a_st: -0.48453729899443954, dphi_a_st: 0.2842002758772427, bias: 0.16664361607142367}
      swing_ankle: {phi_a_sw: 0.1106824282591702, dphi_a_sw: -0.27374896382314556, bias: -0.1142395209893732}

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
    t_init: 0.7116306884569754
    learning_rates: {upper_body: 0.031049586331378776, inter_leg: 0.10756418670218298, stance_knee: 0.37210641091342467, swing_knee: 0.2548222410534513, stance_ankle: 0.2688271584032382, swing_ankle: 0.010012282018818514}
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
      upper_body: {phi_b: 0.9809463368756837, dphi_b: 1.1708727003602786, bias: 0.4074306793453355}
      inter_leg: {phi_il: -1.4762753843494731, dphi_il: -0.6861665466582674, bias: 0.7901189383265125}
      stance_knee: {phi_k_st: -2.2395688555897952, dphi_k_st: -2.665765033933794, bias: 2.287979742025896}
      swing_knee: {phi_k_sw: -0.09566434622365692, dphi_k_sw: -0.22916974514908411, bias: 0.08041616788843545}
      stance_ankle: {phi_a_st: -2.8442740079925595, dphi_a_st: -0.023651664679546366, bias: -0.45661675320675826}
      swing_ankle: {phi_a_sw: -0.17823499673124862, dphi_a_sw: -0.04925638635402493, bias: 0.016471896646682117}
    init:
      upper_body: {phi_b: 0.10075276033467204, dphi_b: -0.20800334292827333, bias: 0.17935308166024505}
      inter_leg: {phi_il: 0.0769883028517886, dphi_il: 0.043753609810965814, bias: 0.14784841067658558}
      stance_knee: {phi_k_st: 0.20824929354567906, dphi_k_st: 0.43822959159671143, bias: 0.1887743792664502}
      swing_knee: {phi_k_sw: 0.11130948708555703, dphi_k_sw: 0.10570365090404306, bias: -0.19639973539780026}
      stance_ankle: {phi_a_st: -0.4578763920070758, dphi_a_st: 0.28621543983113307, bias: 0.16473877984998067}
      swing_ankle: {phi_a_sw: 0.08931376565478572, dphi_a_sw: -0.24565003464206084, bias: -0.15168372805432553}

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
    t_init: 0.6503747846890527
    learning_rates: {upper_body: 0.24161972460894904, inter_leg: 0.12134431545370643, stance_knee: 0.03412312469445258, swing_knee: 0.17704380060094957, stance_ankle: 0.2360296327357733, swing_ankle: 0.1884088172347449}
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
      upper_body: {phi_b: 0.9724352583032357, dphi_b: 1.1809231666874411, bias: 0.4086663591328955}
      inter_leg: {phi_il: -1.5206079881132688, dphi_il: -0.6258340571802954, bias: 0.7801856180015982}
      stance_knee: {phi_k_st: -2.270236910737768, dphi_k_st: -2.5713618483574257, bias: 2.311747849852024}
      swing_knee: {phi_k_sw: -0.07374860955154351, dphi_k_sw: -0.2187237309148943, bias: 0.09125384492901407}
      stance_ankle: {phi_a_st: -2.8647822300613948, dphi_a_st: -0.027457298778795998, bias: -0.44893197189654516}
      swing_ankle: {phi_a_sw: -0.18742467491453055, dphi_a_sw: -0.05666422513014725, bias: 0.0538089019889717}
    init:
      upper_body: {phi_b: 0.08964634503042251, dphi_b: -0.17963869319258355, bias: 0.21566253766774834}
      inter_leg: {phi_il: 0.09848447517305171, dphi_il: 0.07730846522197439, bias: 0.04768291328214778}
      stance_knee: {phi_k_st: 0.19468610013809493, dphi_k_st: 0.22916646336873797, bias: 0.19605630569749397}
      swing_knee: {phi_k_sw: 0.13498170345047064, dphi_k_sw: 0.0843522307246363, bias: -0.19982447255036032}
      stance_ankle: {phi_a_st: -0.43530783907916726, dphi_a_st: 0.27604610042297756, bias: 0.16559729643376309}
      swing_ankle: {phi_a_sw: 0.081282408129958, dphi_a_sw: -0.3220230531761825, bias: -0.1134347777313899}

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
    t_init: 0.6427163035636354
    learning_rates: {upper_body: 0.1665116575440591, inter_leg: 0.11477735792761648, stance_knee: 0.0820508081293008, swing_knee: 0.17871189837778428, stance_ankle: 0.37241203073953555, swing_ankle: 0.0702969558616461}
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
      upper_body: {phi_b: 0.9608529400328477, dphi_b: 1.1932668341257036, bias: 0.402957401879975}
      inter_leg: {phi_il: -1.52612008270916, dphi_il: -0.6128464906839841, bias: 0.7728565893737945}
      stance_knee: {phi_k_st: -2.271403393143097, dphi_k_st: -2.5720078189585136, bias: 2.3100659857067503}
      swing_knee: {phi_k_sw: -0.06459740369007794, dphi_k_sw: -0.2205852253574139, bias: 0.10281424144003193}
      stance_ankle: {phi_a_st: -2.84916301503426, dphi_a_st: -0.0532462626537204, bias: -0.43124123059592095}
      swing_ankle: {phi_a_sw: -0.18316918110068448, dphi_a_sw: -0.05740904529888777, bias: 0.05041505921752087}
    init:
      upper_body: {phi_b: 0.0837641255957317, dphi_b: -0.16532249610623664, bias: 0.22585454856664558}
      inter_leg: {phi_il: 0.09552078954953895, dphi_il: 0.07179125792503187, bias: 0.042372301468281096}
      stance_knee: {phi_k_st: 0.19235013767201417, dphi_k_st: 0.2323767129443339, bias: 0.19581647603553673}
      swing_knee: {phi_k_sw: 0.13333622375926918, dphi_k_sw: 0.09979579005910304, bias: -0.20181277192863814}
      stance_ankle: {phi_a_st: -0.4658058452679789, dphi_a_st: 0.2861359812759726, bias: 0.14674005921326058}
      swing_ankle: {phi_a_sw: 0.07942458743623354, dphi_a_sw: -0.3212454873091656, bias: -0.11170347982918238}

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
    t_init: 0.6398547349263976
    learning_rates: {upper_body: 0.08069392268422941, inter_leg: 0.09617061120116306, stance_knee: 0.003878190307377294, swing_knee: 0.10561327226678721, stance_ankle: 0.24162912553438248, swing_ankle: 0.1582415916265787}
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
      upper_body: {phi_b: 0.9608221368958578, dphi_b: 1.1577992271524562, bias: 0.3927444166837743}
      inter_leg: {phi_il: -1.4933262927605049, dphi_il: -0.6300190109835153, bias: 0.7701326854354842}
      stance_knee: {phi_k_st: -2.2664916447404306, dphi_k_st: -2.5744819089564985, bias: 2.3124433423529296}
      swing_knee: {phi_k_sw: -0.07501856280346916, dphi_k_sw: -0.22137569431418055, bias: 0.09818276232673007}
      stance_ankle: {phi_a_st: -2.8447925778983136, dphi_a_st: -0.017233223429629494, bias: -0.44319829978934405}
      swing_ankle: {phi_a_sw: -0.1975210219567993, dphi_a_sw: -0.05000638486865334, bias: 0.062114120891408275}
    init:
      upper_body: {phi_b: 0.08804237625163677, dphi_b: -0.21901956952757365, bias: 0.1985496824426438}
      inter_leg: {phi_il: 0.07877585865035246, dphi_il: 0.09116116344998623, bias: 0.04160685163330028}
      stance_knee: {phi_k_st: 0.19472926329314152, dphi_k_st: 0.22872606316730504, bias: 0.19313694968311793}
      swing_knee: {phi_k_sw: 0.1330522498991431, dphi_k_sw: 0.0998019731016678, bias: -0.1970608539320888}
      stance_ankle: {phi_a_st: -0.47308420339500407, dphi_a_st: 0.26177393153501405, bias: 0.22108321215502064}
      swing_ankle: {phi_a_sw: 0.0796615047235303, dphi_a_sw: -0.31917170626378355, bias: -0.1054479722419939}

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
    t_init: 0.6398547349263976
    learning_rates: {upper_body: 0.08069392268422941, inter_leg: 0.09617061120116306, stance_knee: 0.003878190307377294, swing_knee: 0.10561327226678721, stance_ankle: 0.24162912553438248, swing_ankle: 0.1582415916265787}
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
      upper_body: {phi_b: 0.9608221368958578, dphi_b: 1.1577992271524562, bias: 0.3927444166837743}
      inter_leg: {phi_il: -1.4933262927605049, dphi_il: -0.6300190109835153, bias: 0.7701326854354842}
      stance_knee: {phi_k_st: -2.2664916447404306, dphi_k_st: -2.5744819089564985, bias: 2.3124433423529296}
      swing_knee: {phi_k_sw: -0.07501856280346916, dphi_k_sw: -0.22137569431418055, bias: 0.09818276232673007}
      stance_ankle: {phi_a_st: -2.8447925778983136, dphi_a_st: -0.017233223429629494, bias: -0.44319829978934405}
      swing_ankle: {phi_a_sw: -0.1975210219567993, dphi_a_sw: -0.05000638486865334, bias: 0.062114120891408275}
    init:
      upper_body: {phi_b: 0.08804237625163677, dphi_b: -0.21901956952757365, bias: 0.1985496824426438}
      inter_leg: {phi_il: 0.07877585865035246, dphi_il: 0.09116116344998623, bias: 0.04160685163330028}
      stance_knee: {phi_k_st: 0.19472926329314152, dphi_k_st: 0.22872606316730504, bias: 0.19313694968311793}
      swing_knee: {phi_k_sw: 0.1330522498991431, dphi_k_sw: 0.0998019731016678, bias: -0.1970608539320888}
      stance_ankle: {phi_a_st: -0.47308420339500407, dphi_a_st: 0.26177393153501405, bias: 0.22108321215502064}
      swing_ankle: {phi_a_sw: 0.0796615047235303, dphi_a_sw: -0.31917170626378355, bias: -0.1054479722419939}

