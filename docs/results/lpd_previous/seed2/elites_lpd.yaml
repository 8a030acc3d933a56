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
    t_init: 0.4626173671227957
    learning_rates: {upper_body: 0.06929514571115149, inter_leg: 0.011704922748084101, stance_knee: 0.25227285330833216, swing_knee: 0.028432557896232197, stance_ankle: 0.07911200839034839, swing_ankle: 0.2246931320771407}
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
      upper_body: {phi_b: 1.103783220943259, dphi_b: 0.7644450322544135, bias: 0.49559025232460696}
      inter_leg: {phi_il: -1.5141222256324542, dphi_il: -0.534987361847392, bias: 0.7276459298814522}
      stance_knee: {phi_k_st: -2.2646941714813917, dphi_k_st: -2.3255569657478046, bias: 2.3036990886988815}
      swing_knee: {phi_k_sw: -0.007196409662685853, dphi_k_sw: -0.2672414019661703, bias: 0.1056464293419091}
      stance_ankle: {phi_a_st: -3.2466720417628543, dphi_a_st: 0.03328045371829927, bias: -0.24642435958095305}
      swing_ankle: {phi_a_sw: -1.19902991270801, dphi_a_sw: -0.5849787780082826, bias: 0.2023570706088655}
    init:
      upper_body: {phi_b: -0.0013693810150520614, dphi_b: -0.6106702165166827, bias: 0.20761326053785084}
      inter_leg: {phi_il: 0.2295632491085149, dphi_il: -0.040051258863845106, bias: -0.028214066291071687}
      stance_knee: {phi_k_st: 0.6922887323929816, dphi_k_st: 1.4863996924540368, bias: -0.08927884713345198}
      swing_knee: {phi_k_sw: 0.15512929814177523, dphi_k_sw: 0.29234593629377364, bias: -0.22570940375924192}
      stance_ankle: {phi_a_st: -0.07365393882336219, dphi_a_st: 0.20838956825394098, bias: 0.1406707070148907}
      swing_ankle: {phi_a_sw: 0.30616029075928913, dphi_a_sw: -0.5909958011470947, bias: -0.05535951575372158}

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
    t_init: 0.3982249729996703
    learning_rates: {upper_body: 0.2237266146097639, inter_leg: 0.0682281474015959, stance_knee: 0.14328099586777976, swing_knee: 0.17932394442933414, stance_ankle: 0.00408179937660854, swing_ankle: 0.640949735916273}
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
      upper_body: {phi_b: 1.0893877793347146, dphi_b: 0.7200196333227701, bias: 0.5054328697364978}
      inter_leg: {phi_il: -1.5170696832651478, dphi_il: -0.5325744997023115, bias: 0.7169862848654756}
      stance_knee: {phi_k_st: -2.25473806630924, dphi_k_st: -2.2787196785980264, bias: 2.294168769513364}
      swing_knee: {phi_k_sw: -0.01963459245125366, dphi_k_sw: -0.257967328169767, bias: 0.09021105457644162}
      stance_ankle: {phi_a_st: -3.243616570283207, dphi_a_st: 0.04659215976668336, bias: -0.2536291602231524}
      swing_ankle: {phi_a_sw: -1.1385107462229385, dphi_a_sw: -0.5127302742295532, bias: 0.1983689971335927}
    init:
      upper_body: {phi_b: 0.009486520610032367, dphi_b: -0.5685598194400118, bias: 0.19613906080428098}
      inter_leg: {phi_il: 0.2327658196496127, dphi_il: -0.03377401368282856, bias: -0.024646110083051634}
      stance_knee: {phi_k_st: 0.693828492041286, dphi_k_st: 1.4808618836916998, bias: -0.0901373309588389}
      swing_knee: {phi_k_sw: 0.1746584075897341, dphi_k_sw: 0.28971522130457833, bias: -0.2335754273496734}
      stance_ankle: {phi_a_st: -0.07603892288793836, dphi_a_st: 0.32755385173223633, bias: 0.14480402838316805}
      swing_ankle: {phi_a_sw: 0.3667603979746029, dphi_a_sw: -0.662520293592573, bias: -0.08545490323638225}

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
    t_init: 0.4350402035719849
    learning_rates: {upper_body: 0.11680482183303795, inter_leg: 0.17379954199132752, stance_knee: 0.1633055717420146, swing_knee: 0.004292749562086348, stance_ankle: 0.2877154789681657, swing_ankle: 0.0043102020735213895}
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
      upper_body: {phi_b: 1.0931158684064468, dphi_b: 0.7652913958366446, bias: 0.5131289313123893}
      inter_leg: {phi_il: -1.4581356417927622, dphi_il: -0.5088346667764555, bias: 0.7311136770021784}
      stance_knee: {phi_k_st: -2.288643731554021, dphi_k_st: -2.311095116519133, bias: 2.3218505127454625}
      swing_knee: {phi_k_sw: -0.0057182315058038925, dphi_k_sw: -0.25765675948031597, bias: 0.08382777165464919}
      stance_ankle: {phi_a_st: -3.2370391215585137, dphi_a_st: 0.03795533321443561, bias: -0.2802977846736823}
      swing_ankle: {phi_a_sw: -1.203169476331169, dphi_a_sw: -0.5618787379133099, bias: 0.14096296250714543}
    init:
      upper_body: {phi_b: -0.03683052768102457, dphi_b: -0.6064974754472565, bias: 0.22560293205922816}
      inter_leg: {phi_il: 0.21697285021601156, dphi_il: -0.08943344297573476, bias: -0.03345676420575386}
      stance_knee: {phi_k_st: 0.697763667326085, dphi_k_st: 1.4935180644116446, bias: -0.10196762394908149}
      swing_knee: {phi_k_sw: 0.1660890678761245, dphi_k_sw: 0.3201423194681232, bias: -0.2361197213691478}
      stance_ankle: {phi_a_st: -0.08321331706443268, dphi_a_st: 0.2712630415828327, bias: 0.08681773939341891}
      swing_ankle: {phi_a_sw: 0.31544047773217915, dphi_a_sw: -0.7041450442879388, bias: -0.028590470152506646}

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
    t_init: 0.4570160100170328
    learning_rates: {upper_body: 0.23575679579595987, inter_leg: 0.14041524486133972, stance_knee: 0.15239479499568478, swing_knee: 0.0068749332006741385, stance_ankle: 0.3000414076347303, swing_ankle: 0.36263779673709207}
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
      upper_body: {phi_b: 1.1261315885558, dphi_b: 0.8159024226594775, bias: 0.5039257981606616}
      inter_leg: {phi_il: -1.5511807087476341, dphi_il: -0.5101043942314742, bias: 0.7058849337891607}
      stance_knee: {phi_k_st: -2.2740625043545517, dphi_k_st: -2.3129922727072554, bias: 2.322699594052514}
      swing_knee: {phi_k_sw: -0.0054366948135268845, dphi_k_sw: -0.26223757207529275, bias: 0.08326655479531539}
      stance_ankle: {phi_a_st: -3.237819572586585, dphi_a_st: 0.010415996120476011, bias: -0.2720995692487991}
      swing_ankle: {phi_a_sw: -1.2992559132505874, dphi_a_sw: -0.5288139605476356, bias: 0.1505976380543649}
    init:
      upper_body: {phi_b: 0.015125417205716904, dphi_b: -0.5053707975508539, bias: 0.2377306563266597}
      inter_leg: {phi_il: 0.22867198566989275, dphi_il: -0.07995135454634968, bias: -0.03119435221743436}
      stance_knee: {phi_k_st: 0.664027123959254, dphi_k_st: 1.4846498331831508, bias: -0.11875041412266553}
      swing_knee: {phi_k_sw: 0.16634315664511953, dphi_k_sw: 0.2721447077550441, bias: -0.23679856022070395}
      stance_ankle: {phi_a_st: -0.07241465602782324, dphi_a_st: 0.2998243436797432, bias: 0.06327950356638504}
      swing_ankle: {phi_a_sw: 0.15393286067295367, dphi_a_sw: -0.6831874545781407, bias: -0.027017511963857474}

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
    t_init: 0.3383228424126604
    learning_rates: {upper_body: 0.028715867033694276, inter_leg: 0.19022068431896344, stance_knee: 0.008629329172382169, swing_knee: 0.18066322656138578, stance_ankle: 0.007978159758254236, swing_ankle: 0.3286005854787213}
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
      upper_body: {phi_b: 1.0999057493651956, dphi_b: 0.7982549205450319, bias: 0.4857412019123733}
      inter_leg: {phi_il: -1.554813543096647, dphi_il: -0.5259302728525276, bias: 0.7047122978221139}
      stance_knee: {phi_k_st: -2.2811505062309556, dphi_k_st: -2.304047264533502, bias: 2.3232340399692815}
      swing_knee: {phi_k_sw: -0.014465490772658731, dphi_k_sw: -0.29411989677554684, bias: 0.07319046806579954}
      stance_ankle: {phi_a_st: -3.2429157916592826, dphi_a_st: 0.008951599005669908, bias: -0.27265960490942054}
      swing_ankle: {phi_a_sw: -1.2750090177498927, dphi_a_sw: -0.6007000237484644, bias: 0.2478287989479919}
    init:
      upper_body: {phi_b: -0.01889662360059659, dphi_b: -0.5244535741288463, bias: 0.20939414317500735}
      inter_leg: {phi_il: 0.23893031737754358, dphi_il: -0.0917098140539943, bias: -0.025113772449163248}
      stance_knee: {phi_k_st: 0.6909557084160588, dphi_k_st: 1.486819524490404, bias: -0.09996428895640443}
      swing_knee: {phi_k_sw: 0.14154074376890088, dphi_k_sw: 0.30210813066627495, bias: -0.2353948816085545}
      stance_ankle: {phi_a_st: -0.07034203879301643, dphi_a_st: 0.296180178264968, bias: 0.09098333477897365}
      swing_ankle: {phi_a_sw: 0.1779922387914831, dphi_a_sw: -0.684251766536598, bias: -0.054093377906779996}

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
    t_init: 0.43035229366787947
    learning_rates: {upper_body: 0.2681808819899301, inter_leg: 0.2423488116335772, stance_knee: 0.1832111303513319, swing_knee: 0.024750895399261324, stance_ankle: 0.21525764054652408, swing_ankle: 0.3336248230722692}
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
      upper_body: {phi_b: 1.122709440265533, dphi_b: 0.7958201799076138, bias: 0.4948443500328707}
      inter_leg: {phi_il: -1.5580016479691092, dphi_il: -0.5508927149496128, bias: 0.7224955655775602}
      stance_knee: {phi_k_st: -2.2820105790486154, dphi_k_st: -2.3183218674342125, bias: 2.3272531001294743}
      swing_knee: {phi_k_sw: -0.014293942703514428, dphi_k_sw: -0.254144777968503, bias: 0.05459601909087812}
      stance_ankle: {phi_a_st: -3.2860402904976773, dphi_a_st: 0.058870725382945174, bias: -0.3017052255313254}
      swing_ankle: {phi_a_sw: -1.2872033406654948, dphi_a_sw: -0.5921809854496735, bias: 0.09028148058958643}
    init:
      upper_body: {phi_b: -0.044360188331518544, dphi_b: -0.5651587356589658, bias: 0.17072738967347065}
      inter_leg: {phi_il: 0.20183573414840936, dphi_il: -0.05142883015137968, bias: -0.01813757283616651}
      stance_knee: {phi_k_st: 0.6534243331496518, dphi_k_st: 1.514116366876002, bias: -0.08113017165045551}
      swing_knee: {phi_k_sw: 0.15894355638733684, dphi_k_sw: 0.31229291473052606, bias: -0.2325636275549478}
      stance_ankle: {phi_a_st: -0.09191634902418883, dphi_a_st: 0.25726884758614077, bias: 0.19254829722420638}
      swing_ankle: {phi_a_sw: 0.1849430041443091, dphi_a_sw: -0.6369215202067618, bias: -0.039616027065877496}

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
    t_init: 0.6167927617767727
    learning_rates: {upper_body: 0.07568523878550665, inter_leg: 0.17952569818624178, stance_knee: 0.083310938753107, swing_knee: 0.25442697467896364, stance_ankle: 0.04444079562853941, swing_ankle: 0.18893511158741594}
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
      upper_body: {phi_b: 1.080679144643988, dphi_b: 0.8207948251193841, bias: 0.5115551896973459}
      inter_leg: {phi_il: -1.5026523428063823, dphi_il: -0.5524960702827495, bias: 0.7335616506628543}
      stance_knee: {phi_k_st: -2.248408174615903, dphi_k_st: -2.2185185540778756, bias: 2.28662245436568}
      swing_knee: {phi_k_sw: -0.01629150446253441, dphi_k_sw: -0.2588501451575749, bias: 0.09304130297456006}
      stance_ankle: {phi_a_st: -3.25237279486302, dphi_a_st: 0.013604107955522115, bias: -0.3493030246417995}
      swing_ankle: {phi_a_sw: -1.2415191114093211, dphi_a_sw: -0.4983568511665708, bias: 0.2458008258875993}
    init:
      upper_body: {phi_b: -0.030905897554044198, dphi_b: -0.5802405646500276, bias: 0.19187636036109074}
      inter_leg: {phi_il: 0.29354098113203825, dphi_il: -0.1036209203209191, bias: -0.09778854636111842}
      stance_knee: {phi_k_st: 0.6503192727258207, dphi_k_st: 1.4380345197916116, bias: -0.09873351377849311}
      swing_knee: {phi_k_sw: 0.11586622467007487, dphi_k_sw: 0.2549976282986649, bias: -0.22862817170772173}
      stance_ankle: {phi_a_st: -0.06288789197821483, dphi_a_st: 0.27813632629816026, bias: 0.16705629617252213}
      swing_ankle: {phi_a_sw: 0.29675568864162194, dphi_a_sw: -0.7066825118626694, bias: -0.07093529260052533}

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
    t_init: 0.39487103750689545
    learning_rates: {upper_body: 0.6957793424286577, inter_leg: 0.06926885638007878, stance_knee: 0.3627000452898136, swing_knee: 0.12145336211350018, stance_ankle: 0.00937554883449776, swing_ankle: 0.3015527587937627}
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
      upper_body: {phi_b: 1.132347834213787, dphi_b: 0.7249615405102555, bias: 0.5615563209624358}
      inter_leg: {phi_il: -1.51243394479167, dphi_il: -0.5402765883793578, bias: 0.7477781147240985}
      stance_knee: {phi_k_st: -2.285525645233058, dphi_k_st: -2.243621303225817, bias: 2.3127184751747314}
      swing_knee: {phi_k_sw: -0.01623787105957079, dphi_k_sw: -0.22778725444364586, bias: 0.12599321194859858}
      stance_ankle: {phi_a_st: -3.2418696342642255, dphi_a_st: 0.0370026788330307, bias: -0.26042194610787534}
      swing_ankle: {phi_a_sw: -1.2323040029368124, dphi_a_sw: -0.6000295963615474, bias: 0.2314326436140241}
    init:
      upper_body: {phi_b: 0.04265169105402759, dphi_b: -0.6476420852587306, bias: 0.3313284125109941}
      inter_leg: {phi_il: 0.22844937649889197, dphi_il: -0.040334017656347435, bias: -0.012612359128003233}
      stance_knee: {phi_k_st: 0.7052514466542983, dphi_k_st: 1.5078900704325058, bias: -0.10322846334659821}
      swing_knee: {phi_k_sw: 0.14906433877122402, dphi_k_sw: 0.27076751968899365, bias: -0.23672089001178198}
      stance_ankle: {phi_a_st: -0.06818163435937674, dphi_a_st: 0.20894779210083647, bias: 0.1316889248443079}
      swing_ankle: {phi_a_sw: 0.40321756842837503, dphi_a_sw: -0.5748186784959134, bias: 0.04296059560244736}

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
    t_init: 0.3462739877002444
    learning_rates: {upper_body: 0.3132353986433335, inter_leg: 0.24195857025112832, stance_knee: 0.1656512203841035, swing_knee: 0.05476589416989851, stance_ankle: 0.14970693047125894, swing_ankle: 0.034821598581005225}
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
      upper_body: {phi_b: 1.0835134486248037, dphi_b: 0.7807720116185797, bias: 0.44577177254632444}
      inter_leg: {phi_il: -1.5193154891506906, dphi_il: -0.534427945719383, bias: 0.7157980396488606}
      stance_knee: {phi_k_st: -2.326100108678134, dphi_k_st: -2.306665172692245, bias: 2.3117924324792076}
      swing_knee: {phi_k_sw: -0.016302306801050243, dphi_k_sw: -0.23875582776079574, bias: 0.05614822559087874}
      stance_ankle: {phi_a_st: -3.2731530400972035, dphi_a_st: 0.03652823068147027, bias: -0.30826843757100253}
      swing_ankle: {phi_a_sw: -1.2899987487782076, dphi_a_sw: -0.5819404771323652, bias: 0.08329920643897432}
    init:
      upper_body: {phi_b: -0.03228282754105165, dphi_b: -0.5896965291853742, bias: 0.1991449162365552}
      inter_leg: {phi_il: 0.19511594809246297, dphi_il: -0.05642470299153593, bias: -0.03569548444712918}
      stance_knee: {phi_k_st: 0.6395793538051946, dphi_k_st: 1.5050187752862225, bias: -0.040158865970329805}
      swing_knee: {phi_k_sw: 0.15946760569349888, dphi_k_sw: 0.26302959937911813, bias: -0.23054454662433552}
      stance_ankle: {phi_a_st: -0.0639908980125124, dphi_a_st: 0.21490490205337545, bias: 0.18592267037035845}
      swing_ankle: {phi_a_sw: 0.16688562625046688, dphi_a_sw: -0.6537464926015322, bias: -0.04920231620052748}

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
    t_init: 0.21693826293580362
    learning_rates: {upper_body: 0.21312517973157452, inter_leg: 0.22615008295881, stance_knee: 0.14035368369013573, swing_knee: 0.14795963941589108, stance_ankle: 0.03129481574242689, swing_ankle: 0.3985862542776595}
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
      upper_body: {phi_b: 1.096843094059416, dphi_b: 0.7686565473589514, bias: 0.49872241274106505}
      inter_leg: {phi_il: -1.4805266314857144, dphi_il: -0.5350690172123362, bias: 0.7048029588497438}
      stance_knee: {phi_k_st: -2.2633987609144866, dphi_k_st: -2.3063094252319973, bias: 2.3128428214889967}
      swing_knee: {phi_k_sw: 0.004989297552204265, dphi_k_sw: -0.22992837254923826, bias: 0.07667294290623049}
      stance_ankle: {phi_a_st: -3.242867017300788, dphi_a_st: 0.020178479959050536, bias: -0.25721734062367585}
      swing_ankle: {phi_a_sw: -1.2455995498606252, dphi_a_sw: -0.5674303678630378, bias: 0.20034745730583053}
    init:
      upper_body: {phi_b: -0.047083538022028644, dphi_b: -0.5849664324394869, bias: 0.17075470198571513}
      inter_leg: {phi_il: 0.219699558699613, dphi_il: -0.03727321945691496, bias: -0.019873632653012143}
      stance_knee: {phi_k_st: 0.6489802578640266, dphi_k_st: 1.5057458344481642, bias: -0.11043352015484259}
      swing_knee: {phi_k_sw: 0.12027598924419328, dphi_k_sw: 0.2643503790793856, bias: -0.23217245708608603}
      stance_ankle: {phi_a_st: -0.05664292310492698, dphi_a_st: 0.38375594170304567, bias: 0.11165429490250005}
      swing_ankle: {phi_a_sw: 0.3922189406541066, dphi_a_sw: -0.6462192769066842, bias: 0.07916457846865077}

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
    t_init: 0.3666386422627118
    learning_rates: {upper_body: 0.03348077519438876, inter_leg: 0.07519276487910499, stance_knee: 0.1195183028309944, swing_knee: 0.16222768074090996, stance_ankle: 0.2847884919940361, swing_ankle: 0.27242950356303575}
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
      upper_body: {phi_b: 1.085293030721107, dphi_b: 0.7689361513969666, bias: 0.5282319015193704}
      inter_leg: {phi_il: -1.4992484236655081, dphi_il: -0.5360908656787355, bias: 0.7233315191280064}
      stance_knee: {phi_k_st: -2.248237779976742, dphi_k_st: -2.2874195156945243, bias: 2.3039011254029598}
      swing_knee: {phi_k_sw: -0.011976119542616024, dphi_k_sw: -0.22044718871695929, bias: 0.09895466319513667}
      stance_ankle: {phi_a_st: -3.2407387227000735, dphi_a_st: 0.004428038212125766, bias: -0.26353383722633544}
      swing_ankle: {phi_a_sw: -1.2020312547294274, dphi_a_sw: -0.6018835714949836, bias: 0.17460388926649395}
    init:
      upper_body: {phi_b: -0.030207691658421194, dphi_b: -0.5665934282726552, bias: 0.2158861860744107}
      inter_leg: {phi_il: 0.280879978319468, dphi_il: -0.066655778241312, bias: -0.07399062964361121}
      stance_knee: {phi_k_st: 0.6975660652335414, dphi_k_st: 1.5224235364357626, bias: -0.10456390377826388}
      swing_knee: {phi_k_sw: 0.17024180506205833, dphi_k_sw: 0.26133707038462317, bias: -0.23441935435440253}
      stance_ankle: {phi_a_st: -0.0703220288745658, dphi_a_st: 0.3121807532043992, bias: 0.176169932229135}
      swing_ankle: {phi_a_sw: 0.3638503105660715, dphi_a_sw: -0.5770868388290884, bias: -0.023533140775414865}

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
    t_init: 0.4467811260327469
    learning_rates: {upper_body: 0.09241449226274166, inter_leg: 0.06495347143774406, stance_knee: 0.006029071505256497, swing_knee: 0.1932797426709475, stance_ankle: 0.3190659216925338, swing_ankle: 0.31936630255535103}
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
      upper_body: {phi_b: 1.0857453844694178, dphi_b: 0.7694964304134154, bias: 0.5265863120101647}
      inter_leg: {phi_il: -1.497425311850456, dphi_il: -0.5450418007713729, bias: 0.7278389357943554}
      stance_knee: {phi_k_st: -2.2561661413002585, dphi_k_st: -2.287746116327759, bias: 2.3043926891693682}
      swing_knee: {phi_k_sw: -0.015147276082409714, dphi_k_sw: -0.22553152492069892, bias: 0.12389579271355833}
      stance_ankle: {phi_a_st: -3.2719067109745623, dphi_a_st: 0.04817215222861188, bias: -0.20443093828620204}
      swing_ankle: {phi_a_sw: -1.1754156352998604, dphi_a_sw: -0.6006500861645021, bias: 0.18185448405195884}
    init:
      upper_body: {phi_b: -0.035053347845269665, dphi_b: -0.5686637667720987, bias: 0.20493366072714736}
      inter_leg: {phi_il: 0.2833025600055909, dphi_il: -0.06336778724382801, bias: -0.0745585782888451}
      stance_knee: {phi_k_st: 0.651907828903161, dphi_k_st: 1.5227984903099256, bias: -0.10420952647959678}
      swing_knee: {phi_k_sw: 0.1363421596040593, dphi_k_sw: 0.2761793462273232, bias: -0.2519154837454366}
      stance_ankle: {phi_a_st: -0.07368806933903428, dphi_a_st: 0.20280953974392457, bias: 0.14233159488391758}
      swing_ankle: {phi_a_sw: 0.3938964058032797, dphi_a_sw: -0.5982886450598739, bias: -0.013983111752611457}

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
    t_init: 0.3601328377860805
    learning_rates: {upper_body: 0.1226286042252482, inter_leg: 0.14180016842526136, stance_knee: 0.16491059969006605, swing_knee: 0.164959744453676, stance_ankle: 0.04135755096402284, swing_ankle: 0.29288533874086314}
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
      upper_body: {phi_b: 1.1386612452734626, dphi_b: 0.7921496376596023, bias: 0.48807781866362115}
      inter_leg: {phi_il: -1.5426004258699217, dphi_il: -0.5274688540015969, bias: 0.7093130079293946}
      stance_knee: {phi_k_st: -2.2938298031185576, dphi_k_st: -2.29836687628994, bias: 2.326045938284092}
      swing_knee: {phi_k_sw: -0.007947555113366658, dphi_k_sw: -0.23938588525088517, bias: 0.04712707842681866}
      stance_ankle: {phi_a_st: -3.2576134077854997, dphi_a_st: 0.027731996501936577, bias: -0.30559916978178464}
      swing_ankle: {phi_a_sw: -1.2632881551887605, dphi_a_sw: -0.5921245044590631, bias: 0.18231843684172797}
    init:
      upper_body: {phi_b: 0.035359421644372495, dphi_b: -0.5789191724834354, bias: 0.17199856681825723}
      inter_leg: {phi_il: 0.2524830575407873, dphi_il: -0.04742455826936673, bias: -0.028907404178114313}
      stance_knee: {phi_k_st: 0.6571770641851076, dphi_k_st: 1.5013513012999593, bias: -0.08726081011814589}
      swing_knee: {phi_k_sw: 0.1266476305580869, dphi_k_sw: 0.26683207611870324, bias: -0.24821795247844358}
      stance_ankle: {phi_a_st: -0.08204431076403237, dphi_a_st: 0.36438011018041766, bias: 0.21056153414585468}
      swing_ankle: {phi_a_sw: 0.11927286703458194, dphi_a_sw: -0.6185422184878757, bias: -0.03426678890144892}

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
    t_init: 0.4546748789108602
    learning_rates: {upper_body: 0.08030368438059662, inter_leg: 0.32094506270847745, stance_knee: 0.27164162275408854, swing_knee: 0.14936185068942306, stance_ankle: 0.015243819173625418, swing_ankle: 0.6105878158978019}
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
      upper_body: {phi_b: 1.1114282639716089, dphi_b: 0.8118124649749303, bias: 0.4676400069498281}
      inter_leg: {phi_il: -1.5626303149077088, dphi_il: -0.5292318110342974, bias: 0.6803089884308613}
      stance_knee: {phi_k_st: -2.2535002741268877, dphi_k_st: -2.3276892793255928, bias: 2.316477075986628}
      swing_knee: {phi_k_sw: -0.019216604223621377, dphi_k_sw: -0.24064093925804542, bias: 0.1063994942225078}
      stance_ankle: {phi_a_st: -3.220753165319245, dphi_a_st: 0.007708720092559436, bias: -0.29657770158332103}
      swing_ankle: {phi_a_sw: -1.1933614975545026, dphi_a_sw: -0.6499622092631081, bias: 0.20313775659417538}
    init:
      upper_body: {phi_b: 0.0016167423210866625, dphi_b: -0.5553954500453787, bias: 0.17184536918115617}
      inter_leg: {phi_il: 0.19059547650399608, dphi_il: -0.04317519880557611, bias: -0.037432683317005694}
      stance_knee: {phi_k_st: 0.6815017438039157, dphi_k_st: 1.5159572759322566, bias: -0.1253234026449657}
      swing_knee: {phi_k_sw: 0.14309888963664466, dphi_k_sw: 0.27472490914997294, bias: -0.23494334483905996}
      stance_ankle: {phi_a_st: -0.053511384143957924, dphi_a_st: 0.33983613138962904, bias: 0.20524836106865835}
      swing_ankle: {phi_a_sw: 0.3540462722796899, dphi_a_sw: -0.5978746391440947, bias: 0.02137771014036081}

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
    t_init: 0.4858446147986722
    learning_rates: {upper_body: 0.08961959607789186, inter_leg: 0.01101090454906372, stance_knee: 0.1265675720015398, swing_knee: 0.023710763967720316, stance_ankle: 0.053974213846962965, swing_ankle: 0.29190426538391223}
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
      upper_body: {phi_b: 1.1455438309101507, dphi_b: 0.7823700333898194, bias: 0.5141946329202006}
      inter_leg: {phi_il: -1.5256717936077233, dphi_il: -0.5276238353023011, bias: 0.7039558355097696}
      stance_knee: {phi_k_st: -2.2352950004006176, dphi_k_st: -2.3120910468062084, bias: 2.3273356819602617}
      swing_knee: {phi_k_sw: 0.0019098790102123676, dphi_k_sw: -0.22487666423014688, bias: 0.06618975544246652}
      stance_ankle: {phi_a_st: -3.2468986754398226, dphi_a_st: 0.03509903947925707, bias: -0.3022872665413433}
      swing_ankle: {phi_a_sw: -1.2004935612853538, dphi_a_sw: -0.5431669305952961, bias: 0.14255675093927705}
    init:
      upper_body: {phi_b: 0.04163720460605941, dphi_b: -0.5727846377714293, bias: 0.26064973446063}
      inter_leg: {phi_il: 0.2580919094992922, dphi_il: -0.0671107522490449, bias: -0.036387182778928974}
      stance_knee: {phi_k_st: 0.7009420047861209, dphi_k_st: 1.5075829159024403, bias: -0.08865096796349414}
      swing_knee: {phi_k_sw: 0.14262655484743705, dphi_k_sw: 0.2665723682559238, bias: -0.226348144446712}
      stance_ankle: {phi_a_st: -0.08703487925232987, dphi_a_st: 0.2080105740906318, bias: 0.1737634478275338}
      swing_ankle: {phi_a_sw: 0.3880830197979689, dphi_a_sw: -0.6334526761307385, bias: -0.037269651837329304}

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
    t_init: 0.3906210636804993
    learning_rates: {upper_body: 0.10387779245572701, inter_leg: 0.47517220197192067, stance_knee: 0.05603414456599669, swing_knee: 0.18395335022519144, stance_ankle: 0.023292162448640873, swing_ankle: 0.21587789021424184}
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
      upper_body: {phi_b: 1.1158197728858272, dphi_b: 0.7832010515782992, bias: 0.5158112308549138}
      inter_leg: {phi_il: -1.5265055082370278, dphi_il: -0.5563084772339427, bias: 0.7043217722293285}
      stance_knee: {phi_k_st: -2.226506936220353, dphi_k_st: -2.2848002368144993, bias: 2.29918250695735}
      swing_knee: {phi_k_sw: -0.019503727804476127, dphi_k_sw: -0.24571664433309984, bias: 0.07327477947791083}
      stance_ankle: {phi_a_st: -3.2429628871949525, dphi_a_st: 0.035019172829780586, bias: -0.25580048017994866}
      swing_ankle: {phi_a_sw: -1.199087942876735, dphi_a_sw: -0.5978978762642038, bias: 0.17870072697412204}
    init:
      upper_body: {phi_b: -0.01826819403625384, dphi_b: -0.5789610988491696, bias: 0.20893800074164298}
      inter_leg: {phi_il: 0.18820818983665397, dphi_il: -0.013424781740172139, bias: -0.03665221959352083}
      stance_knee: {phi_k_st: 0.6953956066031399, dphi_k_st: 1.5312040864287204, bias: -0.08936786982136212}
      swing_knee: {phi_k_sw: 0.13016146227235179, dphi_k_sw: 0.33204478142683014, bias: -0.2305186696159978}
      stance_ankle: {phi_a_st: -0.08795393999417815, dphi_a_st: 0.21040835456318951, bias: 0.08666298710916864}
      swing_ankle: {phi_a_sw: 0.4078892775189893, dphi_a_sw: -0.5761902373395361, bias: -0.04077164877101107}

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
    t_init: 0.2724078541659377
    learning_rates: {upper_body: 0.17107974717388227, inter_leg: 0.13568296609575795, stance_knee: 0.07952324091637261, swing_knee: 0.18264929910046418, stance_ankle: 0.09437594883216019, swing_ankle: 0.17374658675659846}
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
      upper_body: {phi_b: 1.1516960894843982, dphi_b: 0.779293526935137, bias: 0.4570522831423248}
      inter_leg: {phi_il: -1.5077260950601992, dphi_il: -0.5458295399871407, bias: 0.6975885570758257}
      stance_knee: {phi_k_st: -2.295383746349126, dphi_k_st: -2.3129826409703287, bias: 2.331921686868972}
      swing_knee: {phi_k_sw: 0.004842693959509442, dphi_k_sw: -0.207648949059134, bias: 0.07401963922038023}
      stance_ankle: {phi_a_st: -3.2589027580577894, dphi_a_st: 0.0607267987271998, bias: -0.2465980320954302}
      swing_ankle: {phi_a_sw: -1.1900229991160691, dphi_a_sw: -0.5945117782324749, bias: 0.18628562302638108}
    init:
      upper_body: {phi_b: 0.039268522797940034, dphi_b: -0.5650258737499236, bias: 0.272133394003381}
      inter_leg: {phi_il: 0.3138831426555772, dphi_il: -0.008907062717578589, bias: 0.00550150805524992}
      stance_knee: {phi_k_st: 0.648683530674864, dphi_k_st: 1.5077777889351613, bias: -0.09486154658926066}
      swing_knee: {phi_k_sw: 0.12693243903989648, dphi_k_sw: 0.2625896101576646, bias: -0.24315842713362254}
      stance_ankle: {phi_a_st: -0.06736732481502027, dphi_a_st: 0.2101958826072256, bias: 0.10726109819938232}
      swing_ankle: {phi_a_sw: 0.3952896326886186, dphi_a_sw: -0.6535400363616936, bias: -0.030115003427947838}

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
    t_init: 0.42374938016528746
    learning_rates: {upper_body: 0.011873544014772624, inter_leg: 0.1409237648727255, stance_knee: 0.06431497962905627, swing_knee: 0.2442516705057483, stance_ankle: 0.4514482144469861, swing_ankle: 0.27426037700435946}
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
      upper_body: {phi_b: 1.1356392567120233, dphi_b: 0.758765788313152, bias: 0.5080361811307484}
      inter_leg: {phi_il: -1.4787589595411232, dphi_il: -0.5551466596892028, bias: 0.6727894257935342}
      stance_knee: {phi_k_st: -2.263801715756491, dphi_k_st: -2.3188041408817694, bias: 2.2955081521077125}
      swing_knee: {phi_k_sw: -0.0054411033888585696, dphi_k_sw: -0.24632796634736348, bias: 0.09942728948329865}
      stance_ankle: {phi_a_st: -3.2427706781222327, dphi_a_st: 0.017335908776548066, bias: -0.22526344163441586}
      swing_ankle: {phi_a_sw: -1.1762930452337574, dphi_a_sw: -0.5924360734006612, bias: 0.16390997980371802}
    init:
      upper_body: {phi_b: -0.023093094401691407, dphi_b: -0.5062690486734707, bias: 0.15687765763113246}
      inter_leg: {phi_il: 0.20969226050553327, dphi_il: -0.0500641916934175, bias: -0.03947190696467448}
      stance_knee: {phi_k_st: 0.6563910994442975, dphi_k_st: 1.5357847432442908, bias: -0.0865701385515278}
      swing_knee: {phi_k_sw: 0.1337923715603504, dphi_k_sw: 0.317939541738284, bias: -0.2057944374668613}
      stance_ankle: {phi_a_st: -0.08339268045199048, dphi_a_st: 0.18695348373142756, bias: 0.14280264688979022}
      swing_ankle: {phi_a_sw: 0.3869348231518258, dphi_a_sw: -0.5963121211854159, bias: -0.04029844361834341}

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
    t_init: 0.4829943295903557
    learning_rates: {upper_body: 0.04249824681286404, inter_leg: 0.37393120857587403, stance_knee: 0.16754559992324883, swing_knee: 0.008949804973099343, stance_ankle: 0.12181835751073673, swing_ankle: 0.30404066889410003}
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
      upper_body: {phi_b: 1.139406676521881, dphi_b: 0.7816877300685765, bias: 0.49407269274070004}
      inter_leg: {phi_il: -1.4862214084194256, dphi_il: -0.5412074325953588, bias: 0.6853286665594204}
      stance_knee: {phi_k_st: -2.247514714581588, dphi_k_st: -2.289713786974964, bias: 2.30136319354706}
      swing_knee: {phi_k_sw: -0.02254868081526311, dphi_k_sw: -0.2728192353101627, bias: 0.09323882843750002}
      stance_ankle: {phi_a_st: -3.251503641253366, dphi_a_st: 0.0484872171956951, bias: -0.225670283925362}
      swing_ankle: {phi_a_sw: -1.2963478620169726, dphi_a_sw: -0.5361074702095808, bias: 0.14213543861405456}
    init:
      upper_body: {phi_b: 0.032231175926907676, dphi_b: -0.5544230037778428, bias: 0.1643189054486796}
      inter_leg: {phi_il: 0.2735893572226243, dphi_il: -0.03345194606804959, bias: -0.026486099527834914}
      stance_knee: {phi_k_st: 0.6487264975105137, dphi_k_st: 1.511881181997962, bias: -0.09735869390697453}
      swing_knee: {phi_k_sw: 0.14353129487684416, dphi_k_sw: 0.24149034556614318, bias: -0.23232487822278405}
      stance_ankle: {phi_a_st: -0.058313783537390536, dphi_a_st: 0.2323237610024165, bias: 0.15095763636584547}
      swing_ankle: {phi_a_sw: 0.13822788414396806, dphi_a_sw: -0.6369740857174603, bias: 0.032305193237199346}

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
    t_init: 0.4796409434143951
    learning_rates: {upper_body: 0.07775946967236824, inter_leg: 0.3571082176403153, stance_knee: 0.004169997930453251, swing_knee: 0.1539241697736255, stance_ankle: 0.1093528980678243, swing_ankle: 0.15704197912340134}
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
      upper_body: {phi_b: 1.1233854531812226, dphi_b: 0.7584410609898101, bias: 0.4869237399680817}
      inter_leg: {phi_il: -1.5168554621929582, dphi_il: -0.5487850599066708, bias: 0.7282499790671938}
      stance_knee: {phi_k_st: -2.2567946428263426, dphi_k_st: -2.319131944097056, bias: 2.287969576037768}
      swing_knee: {phi_k_sw: -0.04411288719623178, dphi_k_sw: -0.24334570136218153, bias: 0.056303518024087326}
      stance_ankle: {phi_a_st: -3.231771046430269, dphi_a_st: 0.025383633936444498, bias: -0.31006537905232345}
      swing_ankle: {phi_a_sw: -1.1613924621331755, dphi_a_sw: -0.6106511323851724, bias: 0.14538426355340295}
    init:
      upper_body: {phi_b: 0.022885031482549948, dphi_b: -0.5799298565195856, bias: 0.18090783319545634}
      inter_leg: {phi_il: 0.14490212148036183, dphi_il: -0.06548446977481479, bias: -0.018596755589396295}
      stance_knee: {phi_k_st: 0.6471190823206433, dphi_k_st: 1.5358071598238976, bias: -0.06608270400042467}
      swing_knee: {phi_k_sw: 0.14990402056593732, dphi_k_sw: 0.30564951779861854, bias: -0.20576566627641588}
      stance_ankle: {phi_a_st: -0.07339045038121579, dphi_a_st: 0.2460902106505402, bias: 0.06880829520160943}
      swing_ankle: {phi_a_sw: 0.386001786632193, dphi_a_sw: -0.5812623932154222, bias: -0.02736613789660763}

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
    t_init: 0.357875241002355
    learning_rates: {upper_body: 0.22916538918769983, inter_leg: 0.16726116342640682, stance_knee: 0.05883757519726528, swing_knee: 0.0025469630824690656, stance_ankle: 0.06952869172723915, swing_ankle: 0.19679720705850345}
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
      upper_body: {phi_b: 1.1388655202437796, dphi_b: 0.7608775980166913, bias: 0.49024912139447097}
      inter_leg: {phi_il: -1.515639690268111, dphi_il: -0.5686766548460237, bias: 0.6630078858474819}
      stance_knee: {phi_k_st: -2.264076882919064, dphi_k_st: -2.273301435361661, bias: 2.2914752131419482}
      swing_knee: {phi_k_sw: -0.02196868257645565, dphi_k_sw: -0.2405547802413615, bias: 0.09407500456289812}
      stance_ankle: {phi_a_st: -3.2396731435136665, dphi_a_st: 0.0333978947496258, bias: -0.23513992483282545}
      swing_ankle: {phi_a_sw: -1.2925176097232294, dphi_a_sw: -0.6097926180871017, bias: 0.19752095914049933}
    init:
      upper_body: {phi_b: 0.02818397192658724, dphi_b: -0.5715629428927609, bias: 0.22780354536031935}
      inter_leg: {phi_il: 0.298161172318323, dphi_il: -0.052486154096248676, bias: -0.02758011225491158}
      stance_knee: {phi_k_st: 0.6495555812645917, dphi_k_st: 1.5264671517267807, bias: -0.06622539499805963}
      swing_knee: {phi_k_sw: 0.1439972603856842, dphi_k_sw: 0.2684236992042225, bias: -0.2321041732135706}
      stance_ankle: {phi_a_st: -0.0717303514940642, dphi_a_st: 0.23586427329607157, bias: 0.12100288260310799}
      swing_ankle: {phi_a_sw: 0.13544349111887452, dphi_a_sw: -0.5799647767490205, bias: 0.051352519587385875}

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
    t_init: 0.34020678634960827
    learning_rates: {upper_body: 0.138512536049491, inter_leg: 0.21619281980698826, stance_knee: 0.2112479198517644, swing_knee: 0.027311950652884616, stance_ankle: 0.02862894123855645, swing_ankle: 0.12321851891176334}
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
      upper_body: {phi_b: 1.14326274564229, dphi_b: 0.7507312754255995, bias: 0.47632105518157575}
      inter_leg: {phi_il: -1.5078929103088503, dphi_il: -0.5844047995360862, bias: 0.6572568485927464}
      stance_knee: {phi_k_st: -2.2688636499047026, dphi_k_st: -2.2849151195172803, bias: 2.3325044785720785}
      swing_knee: {phi_k_sw: -0.020906736990547934, dphi_k_sw: -0.21453377147164995, bias: 0.09318791748322564}
      stance_ankle: {phi_a_st: -3.22684903133898, dphi_a_st: 0.032681252755763335, bias: -0.23535308579342576}
      swing_ankle: {phi_a_sw: -1.1743030276954214, dphi_a_sw: -0.6118165658388913, bias: 0.19454476168886617}
    init:
      upper_body: {phi_b: 0.023048242641266536, dphi_b: -0.582860127970282, bias: 0.23428738533218532}
      inter_leg: {phi_il: 0.25194071087515896, dphi_il: -0.05403762852912379, bias: -0.02559917666867863}
      stance_knee: {phi_k_st: 0.6392212489225486, dphi_k_st: 1.5291708244138935, bias: -0.0780099080852738}
      swing_knee: {phi_k_sw: 0.1440788991123613, dphi_k_sw: 0.29771088916675115, bias: -0.23101679764002614}
      stance_ankle: {phi_a_st: -0.07245638190603873, dphi_a_st: 0.20841275677603052, bias: 0.11981239172626852}
      swing_ankle: {phi_a_sw: 0.37909355920122295, dphi_a_sw: -0.5867155934110247, bias: 0.040785382561236073}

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
    t_init: 0.37070982262653096
    learning_rates: {upper_body: 0.23910686842880835, inter_leg: 0.35808151404165744, stance_knee: 0.05673388176721542, swing_knee: 0.020345987927964455, stance_ankle: 0.023753178454383753, swing_ankle: 0.14807124791846754}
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
      upper_body: {phi_b: 1.1466322430330957, dphi_b: 0.7607866314956068, bias: 0.47351085128745674}
      inter_leg: {phi_il: -1.5234398247974015, dphi_il: -0.5738811690923046, bias: 0.6968215997166012}
      stance_knee: {phi_k_st: -2.2705231208779235, dphi_k_st: -2.2833997087346187, bias: 2.3335221294370077}
      swing_knee: {phi_k_sw: -0.021696016726065158, dphi_k_sw: -0.21507343048402305, bias: 0.09077491205781384}
      stance_ankle: {phi_a_st: -3.2581757804998936, dphi_a_st: 0.03406572126262967, bias: -0.23571786381048515}
      swing_ankle: {phi_a_sw: -1.1882496033676366, dphi_a_sw: -0.606607557347037, bias: 0.16803497146339733}
    init:
      upper_body: {phi_b: 0.024772209119907445, dphi_b: -0.5894889227396476, bias: 0.22920929886231137}
      inter_leg: {phi_il: 0.2625348957452636, dphi_il: -0.09392106888102117, bias: -0.007475955201786616}
      stance_knee: {phi_k_st: 0.6471577362864323, dphi_k_st: 1.530351575539478, bias: -0.08228879713360107}
      swing_knee: {phi_k_sw: 0.14872128860075873, dphi_k_sw: 0.29969814210347, bias: -0.20541107851424723}
      stance_ankle: {phi_a_st: -0.0865962483229967, dphi_a_st: 0.20792328309099864, bias: 0.12023437910318173}
      swing_ankle: {phi_a_sw: 0.3805106884299572, dphi_a_sw: -0.5957557395330623, bias: -0.033421542638797076}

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
    t_init: 0.41529076595848413
    learning_rates: {upper_body: 0.10649092544939989, inter_leg: 0.3114010481873665, stance_knee: 0.19546112369699226, swing_knee: 0.0016420526619839587, stance_ankle: 0.06340756078708305, swing_ankle: 0.2341013404153031}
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
      upper_body: {phi_b: 1.1550040151472176, dphi_b: 0.8067292522118955, bias: 0.47687392208655655}
      inter_leg: {phi_il: -1.5332507822484802, dphi_il: -0.5922541908877736, bias: 0.6914801382634137}
      stance_knee: {phi_k_st: -2.2529310787566788, dphi_k_st: -2.3092307989571372, bias: 2.2928957183784062}
      swing_knee: {phi_k_sw: -0.022734221953530014, dphi_k_sw: -0.23116343502427616, bias: 0.09373487335180386}
      stance_ankle: {phi_a_st: -3.232734831879268, dphi_a_st: 0.048129159450548915, bias: -0.2216637421678427}
      swing_ankle: {phi_a_sw: -1.2607568361129349, dphi_a_sw: -0.6055409566350753, bias: 0.15546267445228618}
    init:
      upper_body: {phi_b: 0.04486268307022414, dphi_b: -0.546393837231517, bias: 0.18318920788847895}
      inter_leg: {phi_il: 0.29221320887104957, dphi_il: -0.06906029291209984, bias: -0.028434212113590252}
      stance_knee: {phi_k_st: 0.64919269886799, dphi_k_st: 1.5530174983432088, bias: -0.1346731380042245}
      swing_knee: {phi_k_sw: 0.14787544021013074, dphi_k_sw: 0.28745622702661117, bias: -0.20443657403032747}
      stance_ankle: {phi_a_st: -0.06682980153111251, dphi_a_st: 0.22030063813159456, bias: 0.22189302139616643}
      swing_ankle: {phi_a_sw: 0.1384390015173216, dphi_a_sw: -0.6624949888009986, bias: 0.014297093430999715}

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
    t_init: 0.32483745301016553
    learning_rates: {upper_body: 0.0049607129870552664, inter_leg: 0.09363416539114049, stance_knee: 0.10614778232089439, swing_knee: 0.11103552551334325, stance_ankle: 0.017206964072807945, swing_ankle: 0.14177003633171056}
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
      upper_body: {phi_b: 1.1329239202918562, dphi_b: 0.7612046710639233, bias: 0.491473033598722}
      inter_leg: {phi_il: -1.4985238961818212, dphi_il: -0.5645019913306237, bias: 0.7091342070807088}
      stance_knee: {phi_k_st: -2.229927020234613, dphi_k_st: -2.2536926020529857, bias: 2.266168964813037}
      swing_knee: {phi_k_sw: -0.03495213354958343, dphi_k_sw: -0.2441825140195802, bias: 0.0603302187427161}
      stance_ankle: {phi_a_st: -3.214843226382757, dphi_a_st: 0.029574499037726958, bias: -0.2325011989011961}
      swing_ankle: {phi_a_sw: -1.16900991050617, dphi_a_sw: -0.6432405217543372, bias: 0.14278418004436758}
    init:
      upper_body: {phi_b: 0.02552405013686631, dphi_b: -0.571683558423005, bias: 0.24049720147477816}
      inter_leg: {phi_il: 0.28058572094172324, dphi_il: -0.05132628380957934, bias: -0.03242359423734653}
      stance_knee: {phi_k_st: 0.6391204847080763, dphi_k_st: 1.5401552326312782, bias: -0.08031876811549074}
      swing_knee: {phi_k_sw: 0.16571491043185116, dphi_k_sw: 0.2744820219424903, bias: -0.20890313695037696}
      stance_ankle: {phi_a_st: -0.05467127226593322, dphi_a_st: 0.24145679910949125, bias: 0.1210938476284378}
      swing_ankle: {phi_a_sw: 0.3682422271564252, dphi_a_sw: -0.5909376720934538, bias: 0.052432402758965956}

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
    t_init: 0.4318329021501534
    learning_rates: {upper_body: 0.016354845288580874, inter_leg: 0.010571786220116175, stance_knee: 0.14851781428522293, swing_knee: 0.009995080183234698, stance_ankle: 0.13004688531738906, swing_ankle: 0.11459117065196389}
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
      upper_body: {phi_b: 1.133548208445525, dphi_b: 0.7624558776258007, bias: 0.48482081415335226}
      inter_leg: {phi_il: -1.4942358046687814, dphi_il: -0.55720237089593, bias: 0.7097548894135255}
      stance_knee: {phi_k_st: -2.2455842932331485, dphi_k_st: -2.2920443868304514, bias: 2.2942526102854632}
      swing_knee: {phi_k_sw: 0.005611079000821037, dphi_k_sw: -0.24628327631208996, bias: 0.05923974513536587}
      stance_ankle: {phi_a_st: -3.2071796799683785, dphi_a_st: 0.04185042955094379, bias: -0.23201701317536005}
      swing_ankle: {phi_a_sw: -1.1640376546724445, dphi_a_sw: -0.6499975262050971, bias: 0.21237852591003026}
    init:
      upper_body: {phi_b: 0.02241863092033136, dphi_b: -0.5724376460091579, bias: 0.18754694321104737}
      inter_leg: {phi_il: 0.28247188567673653, dphi_il: -0.04675750743878978, bias: -0.025461763152030543}
      stance_knee: {phi_k_st: 0.6367443100916992, dphi_k_st: 1.5162182677883165, bias: -0.08934685837899342}
      swing_knee: {phi_k_sw: 0.11194917117650666, dphi_k_sw: 0.31429323205545295, bias: -0.20925196440936036}
      stance_ankle: {phi_a_st: -0.05610243224235776, dphi_a_st: 0.2437212282933011, bias: 0.14381415680141613}
      swing_ankle: {phi_a_sw: 0.36855371365986195, dphi_a_sw: -0.5994444914365157, bias: 0.04850983908479749}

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
    t_init: 0.35124332818898624
    learning_rates: {upper_body: 0.11404083104636237, inter_leg: 0.1313133076043762, stance_knee: 0.17017963720263224, swing_knee: 0.03376333669728607, stance_ankle: 0.003338443848773326, swing_ankle: 0.004442713632423795}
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
      upper_body: {phi_b: 1.1397790717895218, dphi_b: 0.7830072146961461, bias: 0.4870665294899714}
      inter_leg: {phi_il: -1.4927592599926789, dphi_il: -0.5790336576457943, bias: 0.7122833500468742}
      stance_knee: {phi_k_st: -2.2502232692480573, dphi_k_st: -2.314471911569377, bias: 2.2701907595467907}
      swing_knee: {phi_k_sw: 0.004969750533915443, dphi_k_sw: -0.24065228916995962, bias: 0.06587810109356394}
      stance_ankle: {phi_a_st: -3.234810284426412, dphi_a_st: 0.041118183482003016, bias: -0.22164956914915074}
      swing_ankle: {phi_a_sw: -1.2813142605214283, dphi_a_sw: -0.627237045794926, bias: 0.14125805502343816}
    init:
      upper_body: {phi_b: -0.011090144087082414, dphi_b: -0.5756361606420957, bias: 0.17475396567779017}
      inter_leg: {phi_il: 0.32480832461589576, dphi_il: -0.08571497541557085, bias: -0.050871128467170054}
      stance_knee: {phi_k_st: 0.6406923751056725, dphi_k_st: 1.5239674526747293, bias: -0.0788646738594988}
      swing_knee: {phi_k_sw: 0.11525029010066017, dphi_k_sw: 0.2652723838257257, bias: -0.18968677603917175}
      stance_ankle: {phi_a_st: -0.0807115471956773, dphi_a_st: 0.2229426203634784, bias: 0.1425553013347102}
      swing_ankle: {phi_a_sw: 0.1431524647547427, dphi_a_sw: -0.5813782688717639, bias: 0.045195585188664227}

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
    t_init: 0.42360350871912045
    learning_rates: {upper_body: 0.05050928399276007, inter_leg: 0.18989065236660163, stance_knee: 0.10485936590068383, swing_knee: 0.13131524110714593, stance_ankle: 0.19134401529567455, swing_ankle: 0.1650745580239199}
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
      upper_body: {phi_b: 1.1291731480585139, dphi_b: 0.7583298189615083, bias: 0.4807133847801006}
      inter_leg: {phi_il: -1.4888952548210124, dphi_il: -0.5680262000986633, bias: 0.7050740876717975}
      stance_knee: {phi_k_st: -2.239619428775616, dphi_k_st: -2.271071757678927, bias: 2.278980392115063}
      swing_knee: {phi_k_sw: -0.00010621067320944026, dphi_k_sw: -0.2146562482502579, bias: 0.087772674977941}
      stance_ankle: {phi_a_st: -3.226782198749511, dphi_a_st: 0.011072159783390585, bias: -0.20149261985769465}
      swing_ankle: {phi_a_sw: -1.2304963887397289, dphi_a_sw: -0.6574940421421528, bias: 0.20431096908688717}
    init:
      upper_body: {phi_b: 0.01587973411038883, dphi_b: -0.581767922213768, bias: 0.16418150584076485}
      inter_leg: {phi_il: 0.2851411831652006, dphi_il: -0.0446767880458986, bias: -0.06982648295563469}
      stance_knee: {phi_k_st: 0.6344425222298802, dphi_k_st: 1.5314462332316447, bias: -0.07658842180819747}
      swing_knee: {phi_k_sw: 0.12439462530004951, dphi_k_sw: 0.23205259202242096, bias: -0.17566208635535518}
      stance_ankle: {phi_a_st: -0.0662835581666066, dphi_a_st: 0.15495007039948083, bias: 0.13898205883581566}
      swing_ankle: {phi_a_sw: 0.13960795880591526, dphi_a_sw: -0.582909238382691, bias: 0.10907638934131492}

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
    t_init: 0.40497711150169624
    learning_rates: {upper_body: 0.14786524858425495, inter_leg: 0.3783289591350711, stance_knee: 0.16868367076907867, swing_knee: 0.17456439354098918, stance_ankle: 0.01849343858861524, swing_ankle: 0.23169072227587617}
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
      upper_body: {phi_b: 1.120445124000157, dphi_b: 0.7421004399540853, bias: 0.4849839156444651}
      inter_leg: {phi_il: -1.513711828527705, dphi_il: -0.5683385445328601, bias: 0.6947138651863174}
      stance_knee: {phi_k_st: -2.284152857383729, dphi_k_st: -2.2917542805803204, bias: 2.2659052504403405}
      swing_knee: {phi_k_sw: -0.02988038518548373, dphi_k_sw: -0.25261898324899557, bias: 0.0788091851645287}
      stance_ankle: {phi_a_st: -3.2186560451642596, dphi_a_st: 0.036800932531013845, bias: -0.21887196155943311}
      swing_ankle: {phi_a_sw: -1.1583252809473799, dphi_a_sw: -0.6380097848897869, bias: 0.17926711786672547}
    init:
      upper_body: {phi_b: 0.022416731761808636, dphi_b: -0.5803586381407466, bias: 0.18054636047630185}
      inter_leg: {phi_il: 0.29256421235752733, dphi_il: -0.03259177438826807, bias: 0.01177521197313259}
      stance_knee: {phi_k_st: 0.6879254107856259, dphi_k_st: 1.5272836965819285, bias: -0.058401943098916456}
      swing_knee: {phi_k_sw: 0.14778681437573574, dphi_k_sw: 0.2279778583246834, bias: -0.2229652625961159}
      stance_ankle: {phi_a_st: -0.05907639766616249, dphi_a_st: 0.24713732589259904, bias: 0.15008159634113796}
      swing_ankle: {phi_a_sw: 0.3540972867393636, dphi_a_sw: -0.6015630566030261, bias: 0.038040018751239996}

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
    t_init: 0.45102822242502627
    learning_rates: {upper_body: 0.2046773437990522, inter_leg: 0.01894119146930244, stance_knee: 0.15547182526463602, swing_knee: 0.13460089080184381, stance_ankle: 0.512833129804428, swing_ankle: 0.40155946536203596}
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
      upper_body: {phi_b: 1.0951118603468462, dphi_b: 0.7546248322367769, bias: 0.5002095661191798}
      inter_leg: {phi_il: -1.4841265897088882, dphi_il: -0.5615846863033576, bias: 0.7082145166877231}
      stance_knee: {phi_k_st: -2.2661211893789392, dphi_k_st: -2.2907001525946344, bias: 2.308670219558096}
      swing_knee: {phi_k_sw: 0.001147039173135517, dphi_k_sw: -0.23885932840585106, bias: 0.08345240815718906}
      stance_ankle: {phi_a_st: -3.2427025953842694, dphi_a_st: 0.004975011699279379, bias: -0.21231845113812678}
      swing_ankle: {phi_a_sw: -1.2152837488762414, dphi_a_sw: -0.661404706492283, bias: 0.21228688307309496}
    init:
      upper_body: {phi_b: -0.005034735630325153, dphi_b: -0.576963945700663, bias: 0.21769227580661732}
      inter_leg: {phi_il: 0.2768876280511206, dphi_il: -0.04590172711165081, bias: -0.06770563297132261}
      stance_knee: {phi_k_st: 0.6765384989545772, dphi_k_st: 1.5232398725831464, bias: -0.0785848158507987}
      swing_knee: {phi_k_sw: 0.11588465353594432, dphi_k_sw: 0.2510942220535417, bias: -0.21879622582162533}
      stance_ankle: {phi_a_st: -0.17300191034157386, dphi_a_st: 0.20395541085373833, bias: 0.0954682322972233}
      swing_ankle: {phi_a_sw: 0.35041988507488436, dphi_a_sw: -0.5357045878459415, bias: 0.07376343798003383}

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
    t_init: 0.37222320501934636
    learning_rates: {upper_body: 0.07503030867843469, inter_leg: 0.21515925136897412, stance_knee: 0.0933502192340281, swing_knee: 0.04157903821576484, stance_ankle: 0.14291420238189678, swing_ankle: 0.18235453840082266}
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
      upper_body: {phi_b: 1.1262881604408568, dphi_b: 0.7847941402153125, bias: 0.5037572243365925}
      inter_leg: {phi_il: -1.5147100833489962, dphi_il: -0.5330017050039167, bias: 0.7455063597010827}
      stance_knee: {phi_k_st: -2.244905022576538, dphi_k_st: -2.2458534709019125, bias: 2.2827399888459343}
      swing_knee: {phi_k_sw: -0.01508511096507462, dphi_k_sw: -0.20991095170968724, bias: 0.06363674855706561}
      stance_ankle: {phi_a_st: -3.267932097608462, dphi_a_st: 0.03340075860169902, bias: -0.23999173606710006}
      swing_ankle: {phi_a_sw: -1.2470011351120287, dphi_a_sw: -0.6325029764226319, bias: 0.12999443808255481}
    init:
      upper_body: {phi_b: 0.0073703244724585976, dphi_b: -0.5842042131543852, bias: 0.17396308415483708}
      inter_leg: {phi_il: 0.3244254046868389, dphi_il: -0.10016585371234293, bias: 0.0421496729517906}
      stance_knee: {phi_k_st: 0.6567273369963067, dphi_k_st: 1.53140151673117, bias: -0.06448776540411431}
      swing_knee: {phi_k_sw: 0.16583472699136914, dphi_k_sw: 0.305481734516667, bias: -0.2027946762053537}
      stance_ankle: {phi_a_st: -0.11339687020532983, dphi_a_st: 0.2734251001917538, bias: 0.13408709330955984}
      swing_ankle: {phi_a_sw: 0.14491644356225467, dphi_a_sw: -0.5747565365923878, bias: -0.054845945820419024}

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
    t_init: 0.320732110209039
    learning_rates: {upper_body: 0.05159427799781455, inter_leg: 0.156529008638633, stance_knee: 0.13643449503172644, swing_knee: 0.02811447849096747, stance_ankle: 0.0007490101241076769, swing_ankle: 0.3050202944493847}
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
      upper_body: {phi_b: 1.1244797081624855, dphi_b: 0.8017797056768293, bias: 0.5047457786134029}
      inter_leg: {phi_il: -1.5249403413005123, dphi_il: -0.5727439809638465, bias: 0.7133614657723348}
      stance_knee: {phi_k_st: -2.2419943218672618, dphi_k_st: -2.239246027839656, bias: 2.2697589216789957}
      swing_knee: {phi_k_sw: -0.010441132620951867, dphi_k_sw: -0.24034801756976323, bias: 0.06636840648852156}
      stance_ankle: {phi_a_st: -3.2849160064749174, dphi_a_st: 0.03252926193327752, bias: -0.21909736352924078}
      swing_ankle: {phi_a_sw: -1.2414163438487527, dphi_a_sw: -0.6375643718386996, bias: 0.1768742727541633}
    init:
      upper_body: {phi_b: 0.005574551895895929, dphi_b: -0.5364202764492921, bias: 0.1539711289804064}
      inter_leg: {phi_il: 0.32976340371752627, dphi_il: -0.051820102084547355, bias: 0.023370448868985587}
      stance_knee: {phi_k_st: 0.6323160313568884, dphi_k_st: 1.5381043863125514, bias: -0.08550890901055835}
      swing_knee: {phi_k_sw: 0.11919483412640136, dphi_k_sw: 0.2654561199314827, bias: -0.18901852342865744}
      stance_ankle: {phi_a_st: -0.05091382965823787, dphi_a_st: 0.23405397762910032, bias: 0.14360566960976442}
      swing_ankle: {phi_a_sw: 0.14560672533343477, dphi_a_sw: -0.5828046737549536, bias: -0.06057047300534439}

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
    t_init: 0.44827157093998093
    learning_rates: {upper_body: 0.2908098702884039, inter_leg: 0.04545409293317676, stance_knee: 0.03784746939339732, swing_knee: 0.4046702632704111, stance_ankle: 0.2273715118199035, swing_ankle: 0.06429262667485164}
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
      upper_body: {phi_b: 1.1282821610187945, dphi_b: 0.7741583736125723, bias: 0.49324053452043604}
      inter_leg: {phi_il: -1.511978384708343, dphi_il: -0.5595042781418127, bias: 0.7059744202120457}
      stance_knee: {phi_k_st: -2.2389494571514956, dphi_k_st: -2.329845393839301, bias: 2.2675879250755964}
      swing_knee: {phi_k_sw: -0.0016926463412502103, dphi_k_sw: -0.24629815588998993, bias: 0.08340195695125059}
      stance_ankle: {phi_a_st: -3.3098561943789546, dphi_a_st: 0.019082903798870295, bias: -0.27441896055285664}
      swing_ankle: {phi_a_sw: -1.2283191298756553, dphi_a_sw: -0.6526735379419797, bias: 0.2099642023146056}
    init:
      upper_body: {phi_b: 0.013373208830987228, dphi_b: -0.5512661411743757, bias: 0.18413781616930092}
      inter_leg: {phi_il: 0.3339725550732857, dphi_il: -0.05576182123223338, bias: 0.016789749499179236}
      stance_knee: {phi_k_st: 0.6283752455663064, dphi_k_st: 1.5391383570355104, bias: -0.07927504528635228}
      swing_knee: {phi_k_sw: 0.13687449159787285, dphi_k_sw: 0.2584370344477306, bias: -0.1690996929322423}
      stance_ankle: {phi_a_st: -0.049972649857137154, dphi_a_st: 0.2255102628791073, bias: 0.15457623531343959}
      swing_ankle: {phi_a_sw: 0.11502173264495726, dphi_a_sw: -0.5944417924133693, bias: 0.04504714904365735}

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
    t_init: 0.3549350627684862
    learning_rates: {upper_body: 0.4690748629518909, inter_leg: 0.009968407444605861, stance_knee: 0.018744457582809106, swing_knee: 0.21244280271294405, stance_ankle: 0.2887521315577474, swing_ankle: 0.28150656382657324}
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
      upper_body: {phi_b: 1.1354314096659945, dphi_b: 0.8694426780425364, bias: 0.5704048679442719}
      inter_leg: {phi_il: -1.493544719087755, dphi_il: -0.514738491273771, bias: 0.7331210651511181}
      stance_knee: {phi_k_st: -2.230706979431318, dphi_k_st: -2.2437213440748733, bias: 2.2730359028958897}
      swing_knee: {phi_k_sw: -0.037538084952576135, dphi_k_sw: -0.21040943197676276, bias: 0.0896311326989886}
      stance_ankle: {phi_a_st: -3.3114740770134614, dphi_a_st: 0.01586581563298503, bias: -0.27838892475127297}
      swing_ankle: {phi_a_sw: -1.2646093967995244, dphi_a_sw: -0.6497227872506964, bias: 0.1691031221329378}
    init:
      upper_body: {phi_b: -0.012428159335738858, dphi_b: -0.5581372598573009, bias: 0.21538333589017805}
      inter_leg: {phi_il: 0.29221986705256525, dphi_il: -0.07326924656470846, bias: -0.03988736495812218}
      stance_knee: {phi_k_st: 0.6424447486025034, dphi_k_st: 1.5493544467851854, bias: -0.07085280176702204}
      swing_knee: {phi_k_sw: 0.16883918954675425, dphi_k_sw: 0.24632768486022352, bias: -0.1602501646332844}
      stance_ankle: {phi_a_st: 0.01157633898039118, dphi_a_st: 0.2516608620703939, bias: 0.09819002881919214}
      swing_ankle: {phi_a_sw: 0.13963459015204327, dphi_a_sw: -0.5848190370179885, bias: 0.050724218315401304}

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
    t_init: 0.4833078473903358
    learning_rates: {upper_body: 0.0203128343365417, inter_leg: 0.17219460311219625, stance_knee: 0.005975917329071937, swing_knee: 0.17978007758998155, stance_ankle: 0.16110613190964798, swing_ankle: 0.349278774489775}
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
      upper_body: {phi_b: 1.1254853644547003, dphi_b: 0.7998464359302249, bias: 0.511426694225407}
      inter_leg: {phi_il: -1.5239816463808114, dphi_il: -0.5681646036494622, bias: 0.708799741203781}
      stance_knee: {phi_k_st: -2.2391451806212546, dphi_k_st: -2.250392271840017, bias: 2.2537298221425424}
      swing_knee: {phi_k_sw: -0.01947701519206503, dphi_k_sw: -0.24064003284012567, bias: 0.07777620627462042}
      stance_ankle: {phi_a_st: -3.3068964323384895, dphi_a_st: 0.04099241646245814, bias: -0.2577236392050622}
      swing_ankle: {phi_a_sw: -1.3395801823353133, dphi_a_sw: -0.6246422909542163, bias: 0.16676232572041952}
    init:
      upper_body: {phi_b: -0.01825325891138065, dphi_b: -0.5522908706819829, bias: 0.15625277319974457}
      inter_leg: {phi_il: 0.2777143725228384, dphi_il: -0.07502619989988836, bias: -0.043841356414458646}
      stance_knee: {phi_k_st: 0.6746436510978405, dphi_k_st: 1.5569303819213511, bias: -0.07840778047029708}
      swing_knee: {phi_k_sw: 0.12973947475265632, dphi_k_sw: 0.25654586111347133, bias: -0.15088132290488068}
      stance_ankle: {phi_a_st: -0.034313627603893615, dphi_a_st: 0.2240184854416289, bias: 0.15637857538049205}
      swing_ankle: {phi_a_sw: 0.18554931136673772, dphi_a_sw: -0.5710875537999309, bias: 0.001671663250068945}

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
    t_init: 0.3374871945856719
    learning_rates: {upper_body: 0.022488407746705446, inter_leg: 0.10529756315838196, stance_knee: 0.04368968579828743, swing_knee: 0.4455328484903687, stance_ankle: 0.08108792962819124, swing_ankle: 0.2267129746402719}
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
      upper_body: {phi_b: 1.1242530279934642, dphi_b: 0.8001226023342178, bias: 0.5171363698948778}
      inter_leg: {phi_il: -1.5309714384605655, dphi_il: -0.5772044752242025, bias: 0.7403772156155443}
      stance_knee: {phi_k_st: -2.232055854372417, dphi_k_st: -2.2394297193224557, bias: 2.2678580879486656}
      swing_knee: {phi_k_sw: -0.008299061492123207, dphi_k_sw: -0.26887612384063425, bias: 0.06825263641848078}
      stance_ankle: {phi_a_st: -3.285161499287401, dphi_a_st: 0.050553832009886404, bias: -0.248785709167078}
      swing_ankle: {phi_a_sw: -1.2288375546371144, dphi_a_sw: -0.6531517307887647, bias: 0.18482446331980756}
    init:
      upper_body: {phi_b: -0.01949503702730249, dphi_b: -0.5354234944929799, bias: 0.1770716559006106}
      inter_leg: {phi_il: 0.3293695677484628, dphi_il: -0.08435718580776914, bias: -0.047481033537474994}
      stance_knee: {phi_k_st: 0.6412702758887916, dphi_k_st: 1.550951728044729, bias: -0.07615305571590841}
      swing_knee: {phi_k_sw: 0.11893768241996054, dphi_k_sw: 0.24648893913810532, bias: -0.18994687272110852}
      stance_ankle: {phi_a_st: -0.045322234536510395, dphi_a_st: 0.22509113819301343, bias: 0.17280360833365718}
      swing_ankle: {phi_a_sw: 0.11080628047972158, dphi_a_sw: -0.5935802834603954, bias: -0.08328533682090387}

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
    t_init: 0.35454332171685493
    learning_rates: {upper_body: 0.2731190400065, inter_leg: 0.038031326139848144, stance_knee: 0.0672027520556438, swing_knee: 0.18500107860146614, stance_ankle: 0.16317000540044901, swing_ankle: 0.15496258215088637}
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
      upper_body: {phi_b: 1.1324433109637118, dphi_b: 0.8022263396013527, bias: 0.520797592185235}
      inter_leg: {phi_il: -1.5338021604375622, dphi_il: -0.5784592812202561, bias: 0.7415470966617862}
      stance_knee: {phi_k_st: -2.2266807600836533, dphi_k_st: -2.239579022058918, bias: 2.2565855659746545}
      swing_knee: {phi_k_sw: -0.03166420843780968, dphi_k_sw: -0.2333277746014637, bias: 0.06491118884058897}
      stance_ankle: {phi_a_st: -3.2856997127239467, dphi_a_st: 0.038472326806997435, bias: -0.20213486648343773}
      swing_ankle: {phi_a_sw: -1.3337930705095633, dphi_a_sw: -0.6484104657216315, bias: 0.1951178310462766}
    init:
      upper_body: {phi_b: 0.013407540621476595, dphi_b: -0.5242739201011536, bias: 0.17959322949190096}
      inter_leg: {phi_il: 0.33024174353270025, dphi_il: -0.08944173219061777, bias: -0.04485878298497982}
      stance_knee: {phi_k_st: 0.642663022087887, dphi_k_st: 1.5414702957117388, bias: -0.07438983226534006}
      swing_knee: {phi_k_sw: 0.1266590035334013, dphi_k_sw: 0.25848480776712457, bias: -0.189670274964605}
      stance_ankle: {phi_a_st: -0.04327169811307004, dphi_a_st: 0.22387328513525925, bias: 0.15328420952476648}
      swing_ankle: {phi_a_sw: 0.2036315092555665, dphi_a_sw: -0.5545440131331045, bias: -0.06958058071516927}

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
    t_init: 0.43736227758274304
    learning_rates: {upper_body: 0.14171304495483789, inter_leg: 0.03156707061299517, stance_knee: 0.028400435364941377, swing_knee: 0.10447335993416204, stance_ankle: 0.04205667180609645, swing_ankle: 0.2264329865609257}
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
      upper_body: {phi_b: 1.118317050268043, dphi_b: 0.8105730112952536, bias: 0.480571786575467}
      inter_leg: {phi_il: -1.5253987798357693, dphi_il: -0.564565034584632, bias: 0.7258404652171241}
      stance_knee: {phi_k_st: -2.223069938964289, dphi_k_st: -2.2632991318749496, bias: 2.2849300757865723}
      swing_knee: {phi_k_sw: 0.005928663960150929, dphi_k_sw: -0.1902145093681482, bias: 0.07266245214305611}
      stance_ankle: {phi_a_st: -3.2937797703118226, dphi_a_st: 0.04888440599944159, bias: -0.22050014540038254}
      swing_ankle: {phi_a_sw: -1.2617018765970243, dphi_a_sw: -0.6205351914584192, bias: 0.16935946039481375}
    init:
      upper_body: {phi_b: 0.018954504897044824, dphi_b: -0.5427772675097394, bias: 0.18829145511048492}
      inter_leg: {phi_il: 0.3085492919978723, dphi_il: -0.047458248414874324, bias: 0.019971784574967802}
      stance_knee: {phi_k_st: 0.5811429106165452, dphi_k_st: 1.5389774227033015, bias: -0.09630967222756677}
      swing_knee: {phi_k_sw: 0.12420066651087532, dphi_k_sw: 0.20865117110198414, bias: -0.21559585582950785}
      stance_ankle: {phi_a_st: -0.04573185060356733, dphi_a_st: 0.23664210093475446, bias: 0.15195926703595403}
      swing_ankle: {phi_a_sw: 0.1254306263165126, dphi_a_sw: -0.5776396799374475, bias: -0.08109884935193704}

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
    t_init: 0.5174331681024024
    learning_rates: {upper_body: 0.04552072748992501, inter_leg: 0.04693270922467732, stance_knee: 0.12280091500773586, swing_knee: 0.24987608676259693, stance_ankle: 0.2030310654960537, swing_ankle: 0.1705899797637661}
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
      upper_body: {phi_b: 1.119670147918496, dphi_b: 0.7963982394363307, bias: 0.4977819016463312}
      inter_leg: {phi_il: -1.5161149474244142, dphi_il: -0.5647752136640894, bias: 0.7397434814941835}
      stance_knee: {phi_k_st: -2.2280904264244956, dphi_k_st: -2.2646938322488137, bias: 2.269097279872408}
      swing_knee: {phi_k_sw: -0.030695175544602993, dphi_k_sw: -0.21988112372790558, bias: 0.07848352872924366}
      stance_ankle: {phi_a_st: -3.215306759404227, dphi_a_st: 0.05863286160476679, bias: -0.259147515802347}
      swing_ankle: {phi_a_sw: -1.2586647572122105, dphi_a_sw: -0.6475740136510089, bias: 0.1454877280753836}
    init:
      upper_body: {phi_b: -0.01935083710126854, dphi_b: -0.5407872728125946, bias: 0.18249285019864447}
      inter_leg: {phi_il: 0.3162215593310376, dphi_il: -0.04083648851744483, bias: 0.024748391393488983}
      stance_knee: {phi_k_st: 0.6419742066188442, dphi_k_st: 1.5348919578850944, bias: -0.05936131457496638}
      swing_knee: {phi_k_sw: 0.12844268701923264, dphi_k_sw: 0.2674840935083585, bias: -0.15839636757452677}
      stance_ankle: {phi_a_st: -0.044224849968481555, dphi_a_st: 0.23236998375890003, bias: 0.134425641320831}
      swing_ankle: {phi_a_sw: 0.1638830090256651, dphi_a_sw: -0.5761223199878147, bias: 0.03679046524472515}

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
    t_init: 0.45596375604493666
    learning_rates: {upper_body: 0.16304320508069614, inter_leg: 0.1444001657588601, stance_knee: 0.08826320607157058, swing_knee: 0.1367244984726129, stance_ankle: 0.05465823600852904, swing_ankle: 0.14451136990513586}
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
      upper_body: {phi_b: 1.1229719042053288, dphi_b: 0.7908142660274118, bias: 0.5050933229993801}
      inter_leg: {phi_il: -1.5118649543651832, dphi_il: -0.5585506358584357, bias: 0.7285328514495668}
      stance_knee: {phi_k_st: -2.2447595231371236, dphi_k_st: -2.266979672762313, bias: 2.280191253726596}
      swing_knee: {phi_k_sw: -0.004010819220524986, dphi_k_sw: -0.25238922683657344, bias: 0.07851864647237501}
      stance_ankle: {phi_a_st: -3.28181337843632, dphi_a_st: 0.028140158964469395, bias: -0.27903766452605894}
      swing_ankle: {phi_a_sw: -1.2727014133553836, dphi_a_sw: -0.5274891442040431, bias: 0.21434975194617759}
    init:
      upper_body: {phi_b: -0.0321518454734565, dphi_b: -0.5312975429429388, bias: 0.18031033137290423}
      inter_leg: {phi_il: 0.3155808764710743, dphi_il: -0.04701493588075351, bias: 0.03639763073887723}
      stance_knee: {phi_k_st: 0.6916734283682727, dphi_k_st: 1.545305740370696, bias: -0.11072516440071822}
      swing_knee: {phi_k_sw: 0.10760346188379834, dphi_k_sw: 0.23526112045932834, bias: -0.20775015101041547}
      stance_ankle: {phi_a_st: -0.04361765876824281, dphi_a_st: 0.2300299466793884, bias: 0.15889468519708233}
      swing_ankle: {phi_a_sw: 0.11035358613113945, dphi_a_sw: -0.5942014673589775, bias: -0.048869982719552514}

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
    t_init: 0.4647202635643387
    learning_rates: {upper_body: 0.11459221417670212, inter_leg: 0.13290683479984147, stance_knee: 0.12332840222319716, swing_knee: 0.19453347447930017, stance_ankle: 0.05466097527732407, swing_ankle: 0.30416513873114825}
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
      upper_body: {phi_b: 1.1201527304034344, dphi_b: 0.7536776897273324, bias: 0.48829703386199214}
      inter_leg: {phi_il: -1.4767166797979394, dphi_il: -0.57597186944377, bias: 0.7370531617797387}
      stance_knee: {phi_k_st: -2.2042669399547816, dphi_k_st: -2.2822445325717986, bias: 2.2664784401410274}
      swing_knee: {phi_k_sw: -0.02116270696541133, dphi_k_sw: -0.22651272110925164, bias: 0.06355816326621673}
      stance_ankle: {phi_a_st: -3.2958018234705424, dphi_a_st: 0.029365212207243543, bias: -0.2461595101967104}
      swing_ankle: {phi_a_sw: -1.2311807055882424, dphi_a_sw: -0.6177864127030085, bias: 0.18064138723225642}
    init:
      upper_body: {phi_b: 0.016062615244393896, dphi_b: -0.5927381852865334, bias: 0.15538005078212463}
      inter_leg: {phi_il: 0.2841342462080461, dphi_il: -0.07977347988789939, bias: -0.05633881421466783}
      stance_knee: {phi_k_st: 0.5763447146639602, dphi_k_st: 1.540506972607225, bias: -0.07711779715323565}
      swing_knee: {phi_k_sw: 0.10256770019060703, dphi_k_sw: 0.2498936625052021, bias: -0.2167418543460931}
      stance_ankle: {phi_a_st: -0.04856653579058402, dphi_a_st: 0.23291998041047404, bias: 0.09076441028718568}
      swing_ankle: {phi_a_sw: 0.14356882313840705, dphi_a_sw: -0.5854728944831666, bias: -0.0267970400465031}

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
    t_init: 0.3507898674047555
    learning_rates: {upper_body: 0.3596963500707685, inter_leg: 0.16040883157303373, stance_knee: 0.21231038950568404, swing_knee: 0.012483493735850698, stance_ankle: 0.264650028738402, swing_ankle: 0.35226805163326214}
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
      upper_body: {phi_b: 1.1254649347265455, dphi_b: 0.7300513319529492, bias: 0.5137901718472666}
      inter_leg: {phi_il: -1.5175732862082418, dphi_il: -0.5606775420575547, bias: 0.7438087346875838}
      stance_knee: {phi_k_st: -2.2263217464891234, dphi_k_st: -2.237319145236548, bias: 2.2708515944503143}
      swing_knee: {phi_k_sw: -0.02084541444695211, dphi_k_sw: -0.2658344485336131, bias: 0.07838572143210232}
      stance_ankle: {phi_a_st: -3.261452777899526, dphi_a_st: 0.07827423166733102, bias: -0.28827701832914887}
      swing_ankle: {phi_a_sw: -1.26642092846179, dphi_a_sw: -0.6491861664843664, bias: 0.14393332164104422}
    init:
      upper_body: {phi_b: 0.029287819116633064, dphi_b: -0.5824018310246967, bias: 0.17518104119589198}
      inter_leg: {phi_il: 0.3178270540922137, dphi_il: -0.03962132003690632, bias: -0.029377233295509737}
      stance_knee: {phi_k_st: 0.6495062103656685, dphi_k_st: 1.5466793804359675, bias: -0.07072764792895314}
      swing_knee: {phi_k_sw: 0.1064902176145305, dphi_k_sw: 0.2692906094300685, bias: -0.16767755383299718}
      stance_ankle: {phi_a_st: -0.005591118795857743, dphi_a_st: 0.25242276638270417, bias: 0.11434822688662473}
      swing_ankle: {phi_a_sw: 0.15628396698944544, dphi_a_sw: -0.6180270857829177, bias: 0.06908801488431981}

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
    t_init: 0.35391851075285685
    learning_rates: {upper_body: 0.0016659369262599227, inter_leg: 0.06923479420896876, stance_knee: 0.011818902770049641, swing_knee: 0.15197110401132685, stance_ankle: 0.05231490258323191, swing_ankle: 0.2943421914281327}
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
      upper_body: {phi_b: 1.1451125299767206, dphi_b: 0.7849935455021726, bias: 0.5328555543828215}
      inter_leg: {phi_il: -1.513220402952413, dphi_il: -0.5918468077293003, bias: 0.7309767997414723}
      stance_knee: {phi_k_st: -2.2221301900396035, dphi_k_st: -2.23740606931333, bias: 2.2889040788746673}
      swing_knee: {phi_k_sw: -0.008803548313732906, dphi_k_sw: -0.2399832637891717, bias: 0.056951993359633246}
      stance_ankle: {phi_a_st: -3.263112346968409, dphi_a_st: 0.010070419877918178, bias: -0.25108789994299985}
      swing_ankle: {phi_a_sw: -1.2238823425964593, dphi_a_sw: -0.5655582204894065, bias: 0.19159293404101108}
    init:
      upper_body: {phi_b: 0.023062145169373, dphi_b: -0.5818413753981898, bias: 0.18371815478747605}
      inter_leg: {phi_il: 0.31497482993573256, dphi_il: -0.05720844015217783, bias: -0.03463187348217829}
      stance_knee: {phi_k_st: 0.6489309125822262, dphi_k_st: 1.54717700738156, bias: -0.09055936013779012}
      swing_knee: {phi_k_sw: 0.1010306764430073, dphi_k_sw: 0.23734116462945093, bias: -0.17896273928385528}
      stance_ankle: {phi_a_st: -0.0774495052420103, dphi_a_st: 0.20517158608120684, bias: 0.16260034726831524}
      swing_ankle: {phi_a_sw: 0.09656017466904614, dphi_a_sw: -0.6134510138330285, bias: -0.08646592882017655}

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
    t_init: 0.4450050434243226
    learning_rates: {upper_body: 0.07810579291259971, inter_leg: 0.2662937594008352, stance_knee: 0.0765462362147678, swing_knee: 0.10981299966539487, stance_ankle: 0.037769615005840626, swing_ankle: 0.21711535303901253}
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
      upper_body: {phi_b: 1.1178833907166288, dphi_b: 0.7932601811169104, bias: 0.4979538977566661}
      inter_leg: {phi_il: -1.4902103902942547, dphi_il: -0.5498104186230959, bias: 0.6977661388489775}
      stance_knee: {phi_k_st: -2.2369854438030337, dphi_k_st: -2.263942869963224, bias: 2.2734552857209507}
      swing_knee: {phi_k_sw: -0.018726249470407755, dphi_k_sw: -0.24175537976607944, bias: 0.09437668733243254}
      stance_ankle: {phi_a_st: -3.310893389768583, dphi_a_st: 0.0410044101627737, bias: -0.27110487513021464}
      swing_ankle: {phi_a_sw: -1.367906437081101, dphi_a_sw: -0.7076205139393545, bias: 0.15855405909740183}
    init:
      upper_body: {phi_b: 0.018698372845764484, dphi_b: -0.5122079033563496, bias: 0.17768468780077165}
      inter_leg: {phi_il: 0.2730228895239577, dphi_il: -0.05694945068304918, bias: -0.018715672637341457}
      stance_knee: {phi_k_st: 0.6591812229360221, dphi_k_st: 1.5543435365180884, bias: -0.0846342332285591}
      swing_knee: {phi_k_sw: 0.12177402390584452, dphi_k_sw: 0.27552732936433644, bias: -0.20946610935687995}
      stance_ankle: {phi_a_st: -0.03551704206784697, dphi_a_st: 0.23755680014159022, bias: 0.08131449682021949}
      swing_ankle: {phi_a_sw: 0.21669022527874066, dphi_a_sw: -0.6370026067313449, bias: -0.05506365210207424}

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
    t_init: 0.33828437726225546
    learning_rates: {upper_body: 0.01874952782978881, inter_leg: 0.014037958952782037, stance_knee: 0.07974913367493376, swing_knee: 0.07234282312308696, stance_ankle: 0.02144103640395338, swing_ankle: 0.2400924772904494}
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
      upper_body: {phi_b: 1.1184603282797674, dphi_b: 0.7379634107871053, bias: 0.47906778402991396}
      inter_leg: {phi_il: -1.502987921403576, dphi_il: -0.5837027834739252, bias: 0.7240406385471735}
      stance_knee: {phi_k_st: -2.2389801039953463, dphi_k_st: -2.253358213002138, bias: 2.2988353696476427}
      swing_knee: {phi_k_sw: -0.00452053606177408, dphi_k_sw: -0.26936715960100643, bias: 0.07264680584122908}
      stance_ankle: {phi_a_st: -3.28835287863826, dphi_a_st: 0.03957709365966673, bias: -0.27332837246989294}
      swing_ankle: {phi_a_sw: -1.2629212238266407, dphi_a_sw: -0.5490012846643342, bias: 0.23885139424125046}
    init:
      upper_body: {phi_b: 0.02518574169711263, dphi_b: -0.5826335429692762, bias: 0.19320387501963734}
      inter_leg: {phi_il: 0.35306641831018454, dphi_il: -0.0966613374626669, bias: 0.01746644809352708}
      stance_knee: {phi_k_st: 0.6373230893494477, dphi_k_st: 1.5466135587582852, bias: -0.09394797490029319}
      swing_knee: {phi_k_sw: 0.12201697143770013, dphi_k_sw: 0.27188730929927435, bias: -0.20424342967280956}
      stance_ankle: {phi_a_st: 0.004542721116546557, dphi_a_st: 0.2441623338588446, bias: 0.1333092759168376}
      swing_ankle: {phi_a_sw: 0.14146107574788466, dphi_a_sw: -0.6070584974372102, bias: -0.032866082534802644}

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
    t_init: 0.47235904758878433
    learning_rates: {upper_body: 0.07810579291259971, inter_leg: 0.19171764667600188, stance_knee: 0.05160414990923212, swing_knee: 0.10981299966539487, stance_ankle: 0.037769615005840626, swing_ankle: 0.3537076563293653}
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
      upper_body: {phi_b: 1.1178833907166288, dphi_b: 0.7445546538144723, bias: 0.4979538977566661}
      inter_leg: {phi_il: -1.5047859198646063, dphi_il: -0.5845152582179794, bias: 0.7252550850359979}
      stance_knee: {phi_k_st: -2.228758768852712, dphi_k_st: -2.263942869963224, bias: 2.2734552857209507}
      swing_knee: {phi_k_sw: -0.018726249470407755, dphi_k_sw: -0.24175537976607944, bias: 0.09437668733243254}
      stance_ankle: {phi_a_st: -3.2633625237419843, dphi_a_st: 0.0410044101627737, bias: -0.26023854650391925}
      swing_ankle: {phi_a_sw: -1.2250090744610784, dphi_a_sw: -0.7076205139393545, bias: 0.15855405909740183}
    init:
      upper_body: {phi_b: 0.018698372845764484, dphi_b: -0.5845256150007342, bias: 0.17768468780077165}
      inter_leg: {phi_il: 0.3531813229585336, dphi_il: -0.09476888232961939, bias: 0.018977621543705574}
      stance_knee: {phi_k_st: 0.6673087440112183, dphi_k_st: 1.5543435365180884, bias: -0.0846342332285591}
      swing_knee: {phi_k_sw: 0.12177402390584452, dphi_k_sw: 0.27552732936433644, bias: -0.20946610935687995}
      stance_ankle: {phi_a_st: -0.029451995512991117, dphi_a_st: 0.23755680014159022, bias: 0.11359457112879703}
      swing_ankle: {phi_a_sw: 0.10696767700034676, dphi_a_sw: -0.6370026067313449, bias: -0.05506365210207424}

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
    t_init: 0.32545707671525254
    learning_rates: {upper_body: 0.244463676949145, inter_leg: 0.1476174492977884, stance_knee: 0.18817465877461206, swing_knee: 0.223238501192902, stance_ankle: 0.03845360607127804, swing_ankle: 0.014799153568878898}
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
      upper_body: {phi_b: 1.1124302641977257, dphi_b: 0.7620872988863335, bias: 0.4567614164836369}
      inter_leg: {phi_il: -1.5314503600456901, dphi_il: -0.6089891538333996, bias: 0.7122631007705986}
      stance_knee: {phi_k_st: -2.209862262760916, dphi_k_st: -2.2742147353598066, bias: 2.2603656956675544}
      swing_knee: {phi_k_sw: -0.01692253614140368, dphi_k_sw: -0.21663049021322248, bias: 0.07831200608490915}
      stance_ankle: {phi_a_st: -3.3000702384673355, dphi_a_st: 0.038962584480161315, bias: -0.27707664741569094}
      swing_ankle: {phi_a_sw: -1.263739962437237, dphi_a_sw: -0.6855015498856578, bias: 0.17762070377600106}
    init:
      upper_body: {phi_b: 0.02176562460805741, dphi_b: -0.5981936696180397, bias: 0.19074025887828377}
      inter_leg: {phi_il: 0.340874379274889, dphi_il: -0.08885727582964666, bias: 0.011615314852397309}
      stance_knee: {phi_k_st: 0.6402382481535489, dphi_k_st: 1.5241887544775015, bias: -0.06781969771491078}
      swing_knee: {phi_k_sw: 0.08713319133467448, dphi_k_sw: 0.2040954104682452, bias: -0.2026272995871058}
      stance_ankle: {phi_a_st: -0.031811320341474776, dphi_a_st: 0.22398315938251426, bias: 0.14328888960580524}
      swing_ankle: {phi_a_sw: 0.12788030320763158, dphi_a_sw: -0.5382080433114914, bias: 0.020762651376583646}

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
    t_init: 0.4740923706189507
    learning_rates: {upper_body: 0.051110951157058285, inter_leg: 0.1850225843602546, stance_knee: 0.05512621549473583, swing_knee: 0.021830106052238812, stance_ankle: 0.06308277177860959, swing_ankle: 0.05277729712242006}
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
      upper_body: {phi_b: 1.1157139923788608, dphi_b: 0.743021349123516, bias: 0.5045920751601393}
      inter_leg: {phi_il: -1.5187333671168493, dphi_il: -0.5840273182849219, bias: 0.7118844734337659}
      stance_knee: {phi_k_st: -2.239473493210823, dphi_k_st: -2.2635983110959175, bias: 2.2753326320325167}
      swing_knee: {phi_k_sw: -0.019074074348228623, dphi_k_sw: -0.24088065849508228, bias: 0.09643986395238882}
      stance_ankle: {phi_a_st: -3.2523495803830356, dphi_a_st: 0.03802772521953708, bias: -0.26459998478878854}
      swing_ankle: {phi_a_sw: -1.2114997851415694, dphi_a_sw: -0.7049481780601433, bias: 0.1873710490193193}
    init:
      upper_body: {phi_b: 0.017889134154368762, dphi_b: -0.5853499971628109, bias: 0.18641577623315955}
      inter_leg: {phi_il: 0.36099501442334575, dphi_il: -0.08484840717030834, bias: 0.034798868602890005}
      stance_knee: {phi_k_st: 0.6608242383206353, dphi_k_st: 1.5601236748776364, bias: -0.08518859226250908}
      swing_knee: {phi_k_sw: 0.10603740431207961, dphi_k_sw: 0.276548092373388, bias: -0.20980713283510288}
      stance_ankle: {phi_a_st: -0.08474466943618375, dphi_a_st: 0.2357031179051379, bias: 0.14797278874160494}
      swing_ankle: {phi_a_sw: 0.10237438432995223, dphi_a_sw: -0.6418712105825736, bias: 0.017538778364384257}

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
    t_init: 0.38823154166274526
    learning_rates: {upper_body: 0.2919959436589884, inter_leg: 0.09318334805036334, stance_knee: 0.12038198821473621, swing_knee: 0.22805942401814677, stance_ankle: 0.055788001959920695, swing_ankle: 0.004499050380005502}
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
      upper_body: {phi_b: 1.1177318093265485, dphi_b: 0.7678176078652237, bias: 0.4779481534183584}
      inter_leg: {phi_il: -1.5149878642515147, dphi_il: -0.621526043700045, bias: 0.7055318193901884}
      stance_knee: {phi_k_st: -2.21384061635597, dphi_k_st: -2.2400011421361343, bias: 2.2713378203682644}
      swing_knee: {phi_k_sw: -0.013705124855168376, dphi_k_sw: -0.19775229869312713, bias: 0.0983196897467971}
      stance_ankle: {phi_a_st: -3.294497221359354, dphi_a_st: 0.0256832540255949, bias: -0.279068225545695}
      swing_ankle: {phi_a_sw: -1.2640749010055137, dphi_a_sw: -0.6862655733213194, bias: 0.20648485725982854}
    init:
      upper_body: {phi_b: 0.03418795257784569, dphi_b: -0.5972025501029319, bias: 0.2165155721395999}
      inter_leg: {phi_il: 0.3328959892262572, dphi_il: -0.07130350528771402, bias: 0.009232790175828681}
      stance_knee: {phi_k_st: 0.6572282726084689, dphi_k_st: 1.5330639936940602, bias: -0.0990402276744532}
      swing_knee: {phi_k_sw: 0.11613614509655826, dphi_k_sw: 0.2099895653524002, bias: -0.21884169769011189}
      stance_ankle: {phi_a_st: 0.007133743175229061, dphi_a_st: 0.20107798613639719, bias: 0.13887307484917621}
      swing_ankle: {phi_a_sw: 0.12807165853036453, dphi_a_sw: -0.5374827272547477, bias: 0.026784843175143375}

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
    t_init: 0.45200282193331587
    learning_rates: {upper_body: 0.0007976892691896678, inter_leg: 0.019617478936077598, stance_knee: 0.11691687371888615, swing_knee: 0.1122695830145587, stance_ankle: 0.050559266605460944, swing_ankle: 0.08604647711992425}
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
      upper_body: {phi_b: 1.1147998777578148, dphi_b: 0.7931826351984003, bias: 0.49724101619217687}
      inter_leg: {phi_il: -1.4919492424941228, dphi_il: -0.556564134472118, bias: 0.7229511583110197}
      stance_knee: {phi_k_st: -2.2438551044057315, dphi_k_st: -2.2597005289314134, bias: 2.260158419361298}
      swing_knee: {phi_k_sw: -0.02048890240300498, dphi_k_sw: -0.24300651796474146, bias: 0.07185960081474461}
      stance_ankle: {phi_a_st: -3.2921413234368546, dphi_a_st: 0.02271628219679859, bias: -0.26807576624225177}
      swing_ankle: {phi_a_sw: -1.3816552198146335, dphi_a_sw: -0.6524251627246754, bias: 0.20024651738583274}
    init:
      upper_body: {phi_b: 0.025548398387954353, dphi_b: -0.5144687393204868, bias: 0.1760548640148289}
      inter_leg: {phi_il: 0.3509633555710749, dphi_il: -0.056754113951737406, bias: 0.013131079072884811}
      stance_knee: {phi_k_st: 0.6448088779785897, dphi_k_st: 1.5217799328105923, bias: -0.1049470735367919}
      swing_knee: {phi_k_sw: 0.09865632342707248, dphi_k_sw: 0.27045408691473827, bias: -0.17006903135464302}
      stance_ankle: {phi_a_st: -0.001219487961439086, dphi_a_st: 0.20380894849986472, bias: 0.1352441208193028}
      swing_ankle: {phi_a_sw: 0.2372255211975643, dphi_a_sw: -0.606588132011782, bias: -0.059606471519864264}

