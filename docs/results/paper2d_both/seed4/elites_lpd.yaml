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
    t_init: 0.6410465235034988
    learning_rates: {upper_body: 0.23491515007377775, inter_leg: 0.13481193144293865, stance_knee: 0.08962658207443955, swing_knee: 0.018047663504068973, stance_ankle: 0.19605998502555022, swing_ankle: 0.13025923791600935}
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
      upper_body: {phi_b: 1.3369086963444212, dphi_b: 1.8105812470861589, bias: 0.8286413859168157}
      inter_leg: {phi_il: -2.1320761700923363, dphi_il: -1.0084313421341922, bias: 1.1015604386721043}
      stance_knee: {phi_k_st: -2.098859347693452, dphi_k_st: -2.526759478171686, bias: 2.1610476564351053}
      swing_knee: {phi_k_sw: -0.09045493187481558, dphi_k_sw: -0.20680614802463113, bias: 0.12431809636904033}
      stance_ankle: {phi_a_st: -3.144019167808496, dphi_a_st: -0.09540202363684944, bias: -0.4549314544302882}
      swing_ankle: {phi_a_sw: -0.12942488897835197, dphi_a_sw: -0.06801538302580712, bias: 0.0344811800731832}
    init:
      upper_body: {phi_b: -0.044144201772137265, dphi_b: -0.7066967406561796, bias: 0.10160886582359972}
      inter_leg: {phi_il: 0.27713745586263727, dphi_il: 0.03839366656980592, bias: 0.2667919483478762}
      stance_knee: {phi_k_st: -0.04740948514445021, dphi_k_st: 0.46078221663638314, bias: 0.15625127594074095}
      swing_knee: {phi_k_sw: 0.3398916419433808, dphi_k_sw: -0.1133369673847497, bias: -0.21865939489191663}
      stance_ankle: {phi_a_st: 0.8521616876339064, dphi_a_st: -0.371509601323341, bias: 0.10970513416932608}
      swing_ankle: {phi_a_sw: 0.09879906877236098, dphi_a_sw: -0.06480048278921903, bias: 0.11360931030945202}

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
    t_init: 0.6410465235034988
    learning_rates: {upper_body: 0.10849806221733495, inter_leg: 0.02768609938868865, stance_knee: 0.060101044129211, swing_knee: 0.15224195521385098, stance_ankle: 0.11043151034273099, swing_ankle: 0.13025923791600935}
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
      upper_body: {phi_b: 1.3378063756174094, dphi_b: 1.8987073190737533, bias: 0.8286413859168157}
      inter_leg: {phi_il: -2.1320761700923363, dphi_il: -1.0084313421341922, bias: 1.1015604386721043}
      stance_knee: {phi_k_st: -2.098859347693452, dphi_k_st: -2.578145519984515, bias: 2.1277920672493447}
      swing_knee: {phi_k_sw: -0.0829850944569964, dphi_k_sw: -0.20680614802463113, bias: 0.10303901668167917}
      stance_ankle: {phi_a_st: -3.081701748383964, dphi_a_st: -0.1250547163034995, bias: -0.4549314544302882}
      swing_ankle: {phi_a_sw: -0.11657136397523367, dphi_a_sw: -0.04409205583925629, bias: 0.04680612516031142}
    init:
      upper_body: {phi_b: -0.06355749944219861, dphi_b: -0.5718460745329078, bias: 0.10160886582359972}
      inter_leg: {phi_il: 0.27713745586263727, dphi_il: 0.03839366656980592, bias: 0.2667919483478762}
      stance_knee: {phi_k_st: -0.04740948514445021, dphi_k_st: 0.5056898118669625, bias: 0.15016055769037526}
      swing_knee: {phi_k_sw: 0.29685584173004237, dphi_k_sw: -0.1133369673847497, bias: -0.2196614691075093}
      stance_ankle: {phi_a_st: 0.8178747762321138, dphi_a_st: -0.4403585046423019, bias: 0.10970513416932608}
      swing_ankle: {phi_a_sw: 0.07403923748860711, dphi_a_sw: -0.1260650506830243, bias: 0.09952689709811749}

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
    t_init: 0.7108550648480666
    learning_rates: {upper_body: 0.08846859474610846, inter_leg: 0.009310591670922568, stance_knee: 0.0332442602501771, swing_knee: 0.45776933160880623, stance_ankle: 0.03147901157726498, swing_ankle: 0.03845662726576445}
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
      upper_body: {phi_b: 1.3580027991725139, dphi_b: 1.8972566606760377, bias: 0.8555986617155044}
      inter_leg: {phi_il: -2.1207477146536906, dphi_il: -0.9700788784172084, bias: 1.1066503593120138}
      stance_knee: {phi_k_st: -2.114054726400124, dphi_k_st: -2.5556936637534355, bias: 2.1242666400392145}
      swing_knee: {phi_k_sw: -0.07386853489090883, dphi_k_sw: -0.19388122600254187, bias: 0.09672662332492493}
      stance_ankle: {phi_a_st: -3.104209296962046, dphi_a_st: -0.09199038147824173, bias: -0.4514935250595477}
      swing_ankle: {phi_a_sw: -0.11675724998380238, dphi_a_sw: -0.11255951286231457, bias: 0.04766479294973979}
    init:
      upper_body: {phi_b: -0.08520002793232442, dphi_b: -0.5655441356095167, bias: 0.07781574453063632}
      inter_leg: {phi_il: 0.26970207128263446, dphi_il: 0.03532680106133198, bias: 0.25421347661107874}
      stance_knee: {phi_k_st: -0.03686262318075865, dphi_k_st: 0.5164433432891267, bias: 0.18608792783668066}
      swing_knee: {phi_k_sw: 0.3033219270414703, dphi_k_sw: -0.08993900967200293, bias: -0.22845536870800387}
      stance_ankle: {phi_a_st: 0.8286121071686631, dphi_a_st: -0.3806160706155794, bias: 0.07885102789298015}
      swing_ankle: {phi_a_sw: 0.07459169729274685, dphi_a_sw: -0.08216982027614719, bias: 0.09951866987139836}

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
    t_init: 0.7108550648480666
    learning_rates: {upper_body: 0.08846859474610846, inter_leg: 0.009310591670922568, stance_knee: 0.0332442602501771, swing_knee: 0.45776933160880623, stance_ankle: 0.03147901157726498, swing_ankle: 0.03845662726576445}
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
      upper_body: {phi_b: 1.3580027991725139, dphi_b: 1.8972566606760377, bias: 0.8555986617155044}
      inter_leg: {phi_il: -2.1207477146536906, dphi_il: -0.9700788784172084, bias: 1.1066503593120138}
      stance_knee: {phi_k_st: -2.114054726400124, dphi_k_st: -2.5556936637534355, bias: 2.1242666400392145}
      swing_knee: {phi_k_sw: -0.07386853489090883, dphi_k_sw: -0.19388122600254187, bias: 0.09672662332492493}
      stance_ankle: {phi_a_st: -3.104209296962046, dphi_a_st: -0.09199038147824173, bias: -0.4514935250595477}
      swing_ankle: {phi_a_sw: -0.11675724998380238, dphi_a_sw: -0.11255951286231457, bias: 0.04766479294973979}
    init:
      upper_body: {phi_b: -0.08520002793232442, dphi_b: -0.5655441356095167, bias: 0.07781574453063632}
      inter_leg: {phi_il: 0.26970207128263446, dphi_il: 0.03532680106133198, bias: 0.25421347661107874}
      stance_knee: {phi_k_st: -0.03686262318075865, dphi_k_st: 0.5164433432891267, bias: 0.18608792783668066}
      swing_knee: {phi_k_sw: 0.3033219270414703, dphi_k_sw: -0.08993900967200293, bias: -0.22845536870800387}
      stance_ankle: {phi_a_st: 0.8286121071686631, dphi_a_st: -0.3806160706155794, bias: 0.07885102789298015}
      swing_ankle: {phi_a_sw: 0.07459169729274685, dphi_a_sw: -0.08216982027614719, bias: 0.09951866987139836}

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
    t_init: 0.6646813944451102
    learning_rates: {upper_body: 0.00854841851471018, inter_leg: 0.11509678678998428, stance_knee: 0.21034458033581513, swing_knee: 0.05075248847581288, stance_ankle: 0.16908761655039184, swing_ankle: 0.2504535919499654}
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
      upper_body: {phi_b: 1.3434682114996879, dphi_b: 1.8067893266606079, bias: 0.8503595665284149}
      inter_leg: {phi_il: -2.1289710312493875, dphi_il: -0.9568048982948087, bias: 1.0962896954750223}
      stance_knee: {phi_k_st: -2.1053969993569326, dphi_k_st: -2.5735369501282626, bias: 2.1246937080968276}
      swing_knee: {phi_k_sw: -0.10601891497697542, dphi_k_sw: -0.208661271419013, bias: 0.1218701181845565}
      stance_ankle: {phi_a_st: -3.0984548451951293, dphi_a_st: -0.10184272467971267, bias: -0.43331251526900516}
      swing_ankle: {phi_a_sw: -0.11489752311052162, dphi_a_sw: -0.06772705845933885, bias: 0.02760932493090381}
    init:
      upper_body: {phi_b: -0.09092143197740231, dphi_b: -0.7072042754201704, bias: 0.09358991843082566}
      inter_leg: {phi_il: 0.26717715807385556, dphi_il: 0.02952372082014394, bias: 0.23196374308473588}
      stance_knee: {phi_k_st: -0.03891070040794399, dphi_k_st: 0.49577727346808903, bias: 0.16049053995203547}
      swing_knee: {phi_k_sw: 0.33067458725208204, dphi_k_sw: -0.11128795384035985, bias: -0.21787125976289598}
      stance_ankle: {phi_a_st: 0.8216597505078823, dphi_a_st: -0.34255181592793515, bias: 0.06798030471472989}
      swing_ankle: {phi_a_sw: 0.08186845430584697, dphi_a_sw: -0.07465506556714234, bias: 0.1164725701662541}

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
    t_init: 0.6410465235034988
    learning_rates: {upper_body: 0.05274053190931087, inter_leg: 0.10926339271201846, stance_knee: 0.08962658207443955, swing_knee: 0.0827020959547673, stance_ankle: 0.06420067364322006, swing_ankle: 0.02640841929736082}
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
      upper_body: {phi_b: 1.3411826887156555, dphi_b: 1.9230284330489698, bias: 0.8497636019957496}
      inter_leg: {phi_il: -2.125427634897107, dphi_il: -1.0084313421341922, bias: 1.0967951674296958}
      stance_knee: {phi_k_st: -2.0990979740582185, dphi_k_st: -2.587650238014249, bias: 2.1262624735644566}
      swing_knee: {phi_k_sw: -0.10283622109117369, dphi_k_sw: -0.2449971999165928, bias: 0.11469216365312629}
      stance_ankle: {phi_a_st: -3.1231000849649098, dphi_a_st: -0.10799031087458247, bias: -0.449181405447141}
      swing_ankle: {phi_a_sw: -0.12970164625033914, dphi_a_sw: -0.07667178403996655, bias: 0.04606070182849124}
    init:
      upper_body: {phi_b: -0.10039812756419388, dphi_b: -0.5719273522596638, bias: 0.0899907686903395}
      inter_leg: {phi_il: 0.25764261502065794, dphi_il: 0.03839366656980592, bias: 0.22516137731968822}
      stance_knee: {phi_k_st: -0.023517575687848728, dphi_k_st: 0.5100385002093941, bias: 0.16982855722693205}
      swing_knee: {phi_k_sw: 0.3243522077550953, dphi_k_sw: -0.1411284440918939, bias: -0.2196233325662086}
      stance_ankle: {phi_a_st: 0.7865248713137025, dphi_a_st: -0.3244597636306664, bias: 0.06528269704367443}
      swing_ankle: {phi_a_sw: 0.07098479692944899, dphi_a_sw: -0.05778194156394282, bias: 0.11803386258862614}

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
    t_init: 0.676763738826839
    learning_rates: {upper_body: 0.019114514065086984, inter_leg: 0.16660704687704758, stance_knee: 0.07104760410921657, swing_knee: 0.10125140798775921, stance_ankle: 0.16100948991683306, swing_ankle: 0.018778987309888546}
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
      upper_body: {phi_b: 1.3450561710474183, dphi_b: 1.9251224159643192, bias: 0.852259499650537}
      inter_leg: {phi_il: -2.128870666873552, dphi_il: -1.0160317848233373, bias: 1.088595465773343}
      stance_knee: {phi_k_st: -2.104884184794035, dphi_k_st: -2.5947521728151313, bias: 2.1425629134076343}
      swing_knee: {phi_k_sw: -0.10374997428731238, dphi_k_sw: -0.2399146654479465, bias: 0.09033243316629938}
      stance_ankle: {phi_a_st: -3.124387598711061, dphi_a_st: -0.1133171396959692, bias: -0.4392780225200443}
      swing_ankle: {phi_a_sw: -0.11388561568129187, dphi_a_sw: -0.06789503712005893, bias: 0.04559192844430366}
    init:
      upper_body: {phi_b: -0.07184034259324922, dphi_b: -0.5699826840574098, bias: 0.09549764347270807}
      inter_leg: {phi_il: 0.24758423105273053, dphi_il: 0.04511904848970745, bias: 0.23495323854070613}
      stance_knee: {phi_k_st: -0.04749188103253406, dphi_k_st: 0.5144909729317165, bias: 0.17641313978228648}
      swing_knee: {phi_k_sw: 0.3249205568268145, dphi_k_sw: -0.1423193734970074, bias: -0.23326619061497372}
      stance_ankle: {phi_a_st: 0.7889949943656914, dphi_a_st: -0.44673632693138143, bias: 0.06771433075707695}
      swing_ankle: {phi_a_sw: 0.08067305680004071, dphi_a_sw: -0.07315056839465639, bias: 0.11939083252038321}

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
    t_init: 0.5041357077231693
    learning_rates: {upper_body: 0.24601898574369171, inter_leg: 0.16081541939067576, stance_knee: 0.014006673854219151, swing_knee: 0.40335072492266133, stance_ankle: 0.2625386138884097, swing_ankle: 0.08446427339385643}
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
      upper_body: {phi_b: 1.3511896708146984, dphi_b: 1.951761353060129, bias: 0.8104241679809516}
      inter_leg: {phi_il: -2.144019293452699, dphi_il: -1.015192340622123, bias: 1.1004175048881115}
      stance_knee: {phi_k_st: -2.1027239854611337, dphi_k_st: -2.573345929057105, bias: 2.1383466640636972}
      swing_knee: {phi_k_sw: -0.09593320926887343, dphi_k_sw: -0.22230110164796169, bias: 0.0908957793173773}
      stance_ankle: {phi_a_st: -3.116591741276572, dphi_a_st: -0.13155609633474477, bias: -0.45837048589825313}
      swing_ankle: {phi_a_sw: -0.14202891757341055, dphi_a_sw: -0.05226662587417826, bias: 0.042810173169774896}
    init:
      upper_body: {phi_b: -0.08797651074505376, dphi_b: -0.5816612190621987, bias: 0.11350099687240342}
      inter_leg: {phi_il: 0.2731897491658779, dphi_il: 0.055462043811945416, bias: 0.22181112151849683}
      stance_knee: {phi_k_st: -0.06807153029915886, dphi_k_st: 0.486128249305567, bias: 0.15719234870810267}
      swing_knee: {phi_k_sw: 0.3432158414540798, dphi_k_sw: -0.060576104044272466, bias: -0.2213522460950805}
      stance_ankle: {phi_a_st: 0.802901781936586, dphi_a_st: -0.38995469162783375, bias: 0.1375425376302383}
      swing_ankle: {phi_a_sw: 0.09840575284988613, dphi_a_sw: -0.13097455928013527, bias: 0.12300286652440688}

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
    t_init: 0.7188817254990406
    learning_rates: {upper_body: 0.18060116684530153, inter_leg: 0.07008102242906458, stance_knee: 0.0508282497336258, swing_knee: 0.14171301270952041, stance_ankle: 0.2625372645113236, swing_ankle: 0.043150880534351815}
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
      upper_body: {phi_b: 1.3551544723647602, dphi_b: 1.9067904143794965, bias: 0.8556042655078683}
      inter_leg: {phi_il: -2.1281009714099834, dphi_il: -0.9389493873589717, bias: 1.086565655887081}
      stance_knee: {phi_k_st: -2.107558990617885, dphi_k_st: -2.5636296245458583, bias: 2.1551978817912816}
      swing_knee: {phi_k_sw: -0.07079936296749542, dphi_k_sw: -0.17931999395043816, bias: 0.10864114931148437}
      stance_ankle: {phi_a_st: -3.1051849042332957, dphi_a_st: -0.06399352871045741, bias: -0.4052512566366014}
      swing_ankle: {phi_a_sw: -0.1454182536993332, dphi_a_sw: -0.06774140644846308, bias: 0.044460245219738556}
    init:
      upper_body: {phi_b: -0.05518310356852981, dphi_b: -0.548409815471633, bias: 0.08280584927615932}
      inter_leg: {phi_il: 0.24942054775517436, dphi_il: 0.01228083567637535, bias: 0.23504241319390953}
      stance_knee: {phi_k_st: -0.03525895037785949, dphi_k_st: 0.505392740992151, bias: 0.16480617651260573}
      swing_knee: {phi_k_sw: 0.3060787246926962, dphi_k_sw: -0.08164159766511396, bias: -0.24379323407788633}
      stance_ankle: {phi_a_st: 0.8028666315898201, dphi_a_st: -0.372649271958707, bias: 0.09739144385155936}
      swing_ankle: {phi_a_sw: 0.11260544892159455, dphi_a_sw: -0.07183146196934732, bias: 0.09129845664974516}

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
    t_init: 0.698900557973036
    learning_rates: {upper_body: 0.2980874937666218, inter_leg: 0.21975305149482982, stance_knee: 0.04034579100416342, swing_knee: 0.43524448697593493, stance_ankle: 0.30438970415830174, swing_ankle: 0.031148086837642835}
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
      upper_body: {phi_b: 1.3646883988477654, dphi_b: 1.9389351783018725, bias: 0.8145630802311183}
      inter_leg: {phi_il: -2.125471968080458, dphi_il: -1.0151354392054515, bias: 1.0814798551612157}
      stance_knee: {phi_k_st: -2.1044714825438366, dphi_k_st: -2.5753715671074504, bias: 2.1390763772891903}
      swing_knee: {phi_k_sw: -0.11387706183462318, dphi_k_sw: -0.18062310002023502, bias: 0.11781542142967733}
      stance_ankle: {phi_a_st: -3.1161585769094247, dphi_a_st: -0.10910415949725229, bias: -0.4451610424917965}
      swing_ankle: {phi_a_sw: -0.15652419617662264, dphi_a_sw: -0.053975073263075636, bias: 0.0418551316793193}
    init:
      upper_body: {phi_b: -0.09282307922748077, dphi_b: -0.5473530954348409, bias: 0.052373693182343965}
      inter_leg: {phi_il: 0.2608610365914354, dphi_il: 0.042920635923019, bias: 0.23685494472804658}
      stance_knee: {phi_k_st: -0.07303305844661014, dphi_k_st: 0.48498574914372694, bias: 0.1589505719095979}
      swing_knee: {phi_k_sw: 0.3243322002876765, dphi_k_sw: -0.07328047018691218, bias: -0.2164627130527596}
      stance_ankle: {phi_a_st: 0.8048891707976576, dphi_a_st: -0.323475175265165, bias: 0.09469446163258655}
      swing_ankle: {phi_a_sw: 0.08040486477811348, dphi_a_sw: -0.1314776710113557, bias: 0.12174252896126683}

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
    t_init: 0.4574242460179711
    learning_rates: {upper_body: 0.17887712148541543, inter_leg: 0.3161469117243442, stance_knee: 0.15540972080552226, swing_knee: 0.03888337644394298, stance_ankle: 0.10478166593708835, swing_ankle: 0.06608522109837593}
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
      upper_body: {phi_b: 1.333046713276554, dphi_b: 1.9013703365201313, bias: 0.8427531024457305}
      inter_leg: {phi_il: -2.112079789860856, dphi_il: -0.9271209027988746, bias: 1.06500533355915}
      stance_knee: {phi_k_st: -2.1005684498818993, dphi_k_st: -2.514167857207531, bias: 2.1316028117882553}
      swing_knee: {phi_k_sw: -0.08787269533244112, dphi_k_sw: -0.20398010783248224, bias: 0.09351223068167372}
      stance_ankle: {phi_a_st: -3.116200196995749, dphi_a_st: -0.11974123956091658, bias: -0.4377920716685639}
      swing_ankle: {phi_a_sw: -0.13884803077858213, dphi_a_sw: -0.11009812379293074, bias: 0.053502966244369565}
    init:
      upper_body: {phi_b: -0.0783976443763679, dphi_b: -0.5861031209295938, bias: 0.05661140549489295}
      inter_leg: {phi_il: 0.2747942102778203, dphi_il: 0.032111729039339905, bias: 0.22724656887205633}
      stance_knee: {phi_k_st: -0.026827057835980946, dphi_k_st: 0.4954317579852218, bias: 0.14593133402498273}
      swing_knee: {phi_k_sw: 0.34041645688465516, dphi_k_sw: -0.05559845528347444, bias: -0.21921932473422603}
      stance_ankle: {phi_a_st: 0.7950419378838381, dphi_a_st: -0.2974533756330502, bias: 0.13336493023928275}
      swing_ankle: {phi_a_sw: 0.10107017188817355, dphi_a_sw: -0.03739550527358962, bias: 0.11021750083896224}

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
    t_init: 0.5290950317457555
    learning_rates: {upper_body: 0.21551487885083237, inter_leg: 0.19865200516343984, stance_knee: 0.197747325182133, swing_knee: 0.02211630394177816, stance_ankle: 0.36419554944559457, swing_ankle: 0.014003190776642783}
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
      upper_body: {phi_b: 1.3530064310475975, dphi_b: 1.9166077600243767, bias: 0.878069957275106}
      inter_leg: {phi_il: -2.123820923638553, dphi_il: -0.9601277261940591, bias: 1.1184321303524636}
      stance_knee: {phi_k_st: -2.0854672283188656, dphi_k_st: -2.5310696461652524, bias: 2.1240515089724576}
      swing_knee: {phi_k_sw: -0.08633308443578966, dphi_k_sw: -0.25003900600791135, bias: 0.09446344821753036}
      stance_ankle: {phi_a_st: -3.1454598180934994, dphi_a_st: -0.10204428647828455, bias: -0.4326888268806415}
      swing_ankle: {phi_a_sw: -0.1419321595652897, dphi_a_sw: -0.06671978169778682, bias: 0.04224026685701854}
    init:
      upper_body: {phi_b: -0.07984996747012651, dphi_b: -0.6436940267790753, bias: 0.0865261453985724}
      inter_leg: {phi_il: 0.26812255437131627, dphi_il: 0.04585459671222705, bias: 0.19447161093463272}
      stance_knee: {phi_k_st: -0.01936229966689302, dphi_k_st: 0.48841264580408533, bias: 0.17653691551039735}
      swing_knee: {phi_k_sw: 0.23397317743283497, dphi_k_sw: -0.04071076067325506, bias: -0.2203335722120354}
      stance_ankle: {phi_a_st: 0.9134419200290552, dphi_a_st: -0.29214225413019657, bias: 0.09228561705492111}
      swing_ankle: {phi_a_sw: 0.09953271180531505, dphi_a_sw: -0.1569007640817896, bias: 0.08682098382151335}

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
    t_init: 0.6102750099692507
    learning_rates: {upper_body: 0.14436859033197866, inter_leg: 0.05476750514770917, stance_knee: 0.18990945001711595, swing_knee: 0.08112214931831328, stance_ankle: 0.2501632134174575, swing_ankle: 0.08105729244847296}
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
      upper_body: {phi_b: 1.3322872467625662, dphi_b: 1.9124084155283523, bias: 0.8804231526186957}
      inter_leg: {phi_il: -2.1209104374059216, dphi_il: -0.9628020570418456, bias: 1.1201298715059418}
      stance_knee: {phi_k_st: -2.0970095073401236, dphi_k_st: -2.548029846294012, bias: 2.1287748334136163}
      swing_knee: {phi_k_sw: -0.0907950487532546, dphi_k_sw: -0.2528293700344514, bias: 0.09366850980896993}
      stance_ankle: {phi_a_st: -3.16366899273755, dphi_a_st: -0.13209638235827523, bias: -0.4530731807231097}
      swing_ankle: {phi_a_sw: -0.14709120513008034, dphi_a_sw: -0.06841285846229003, bias: 0.054217462843211196}
    init:
      upper_body: {phi_b: -0.08682711315239156, dphi_b: -0.6186056423591872, bias: 0.08671840058043305}
      inter_leg: {phi_il: 0.2723232497169963, dphi_il: 0.0629474526889476, bias: 0.20984640095331591}
      stance_knee: {phi_k_st: -0.03875673871526834, dphi_k_st: 0.4876128487532718, bias: 0.17088303009911981}
      swing_knee: {phi_k_sw: 0.23266463552579014, dphi_k_sw: -0.04473352378911061, bias: -0.2149957369690141}
      stance_ankle: {phi_a_st: 0.9074040729431377, dphi_a_st: -0.3081399917742375, bias: 0.09381042439270275}
      swing_ankle: {phi_a_sw: 0.11068624612577527, dphi_a_sw: -0.15290713222295998, bias: 0.08646750827156674}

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
    t_init: 0.6154197697746713
    learning_rates: {upper_body: 0.18036144537289445, inter_leg: 0.10054935736058587, stance_knee: 0.07810516944498445, swing_knee: 0.0927565177985013, stance_ankle: 0.12373970319771427, swing_ankle: 0.05551780412333225}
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
      upper_body: {phi_b: 1.3452334778479607, dphi_b: 1.8910802682392052, bias: 0.8632798725572839}
      inter_leg: {phi_il: -2.1219895829381974, dphi_il: -0.9438982991400312, bias: 1.1214932062523544}
      stance_knee: {phi_k_st: -2.0956921961704014, dphi_k_st: -2.5626214299119803, bias: 2.1622295334221806}
      swing_knee: {phi_k_sw: -0.09638600720931127, dphi_k_sw: -0.21495690201578785, bias: 0.10318167514191783}
      stance_ankle: {phi_a_st: -3.110430499389644, dphi_a_st: -0.13242581351217608, bias: -0.4705533764698063}
      swing_ankle: {phi_a_sw: -0.14680106146522814, dphi_a_sw: -0.06208469235180236, bias: 0.053563420758192565}
    init:
      upper_body: {phi_b: -0.05666373308089658, dphi_b: -0.6206973138717572, bias: 0.0569745767769735}
      inter_leg: {phi_il: 0.2458952762079765, dphi_il: 0.018501669924811046, bias: 0.24217547977725046}
      stance_knee: {phi_k_st: -0.0340461023173992, dphi_k_st: 0.5073560676142228, bias: 0.16082635230106868}
      swing_knee: {phi_k_sw: 0.3556578101861886, dphi_k_sw: -0.06378962845356315, bias: -0.22321289537719857}
      stance_ankle: {phi_a_st: 0.7944689613368797, dphi_a_st: -0.3004161990914786, bias: 0.07588501217914419}
      swing_ankle: {phi_a_sw: 0.10843422328746835, dphi_a_sw: -0.1313895865755885, bias: 0.09467925124666413}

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
    t_init: 0.7240808068107383
    learning_rates: {upper_body: 0.07071803988772073, inter_leg: 0.1367971568722541, stance_knee: 0.13789735510572693, swing_knee: 0.14841086671030596, stance_ankle: 0.10142432184108821, swing_ankle: 0.08095209957273664}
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
      upper_body: {phi_b: 1.3488368488489346, dphi_b: 1.9378851694653967, bias: 0.8472736251013915}
      inter_leg: {phi_il: -2.0749851036054445, dphi_il: -0.9637483824632199, bias: 1.1003837509659495}
      stance_knee: {phi_k_st: -2.111886851805491, dphi_k_st: -2.495750756576755, bias: 2.1343283014429915}
      swing_knee: {phi_k_sw: -0.08885746282629568, dphi_k_sw: -0.27376457255447934, bias: 0.10350188738732286}
      stance_ankle: {phi_a_st: -3.1053844971900877, dphi_a_st: -0.09783462830905326, bias: -0.4236857810651105}
      swing_ankle: {phi_a_sw: -0.16307995738002, dphi_a_sw: -0.062265070780383694, bias: 0.045675449529831096}
    init:
      upper_body: {phi_b: -0.056794400573296724, dphi_b: -0.5268787964578363, bias: 0.06679567190838512}
      inter_leg: {phi_il: 0.30622730902583684, dphi_il: 0.05340365732499541, bias: 0.20930880180908074}
      stance_knee: {phi_k_st: -0.06394331136457762, dphi_k_st: 0.5043586259094173, bias: 0.1666060228009022}
      swing_knee: {phi_k_sw: 0.29883949690006945, dphi_k_sw: -0.03054942182614665, bias: -0.22292430344223646}
      stance_ankle: {phi_a_st: 0.7888536883832213, dphi_a_st: -0.2942405390789341, bias: 0.09155938494382078}
      swing_ankle: {phi_a_sw: 0.08801363823571809, dphi_a_sw: -0.15419200431849373, bias: 0.09266279938061411}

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
    t_init: 0.6099267334700648
    learning_rates: {upper_body: 0.11556943518901282, inter_leg: 0.20993903495699837, stance_knee: 0.06627075152802128, swing_knee: 0.12045963619175597, stance_ankle: 0.1264776818315041, swing_ankle: 0.11863817920792899}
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
      upper_body: {phi_b: 1.3721768359258506, dphi_b: 1.9090426792252277, bias: 0.8313482568215432}
      inter_leg: {phi_il: -2.129322321588028, dphi_il: -1.0253281771323561, bias: 1.1158984587601064}
      stance_knee: {phi_k_st: -2.0885492083407815, dphi_k_st: -2.5621592163497384, bias: 2.1269413824511676}
      swing_knee: {phi_k_sw: -0.09041516689639181, dphi_k_sw: -0.25844815386985937, bias: 0.08300056491349334}
      stance_ankle: {phi_a_st: -3.1388512653130762, dphi_a_st: -0.14345203016036157, bias: -0.48515897399336216}
      swing_ankle: {phi_a_sw: -0.1529751459255257, dphi_a_sw: -0.03752524370471833, bias: 0.04952985110479004}
    init:
      upper_body: {phi_b: -0.06838201589809222, dphi_b: -0.6121163696810401, bias: 0.045753820356951067}
      inter_leg: {phi_il: 0.2779848866512261, dphi_il: 0.09002076247785601, bias: 0.25624024037286325}
      stance_knee: {phi_k_st: -0.028845310397658773, dphi_k_st: 0.5021166775188515, bias: 0.19010806668917668}
      swing_knee: {phi_k_sw: 0.2259268273461133, dphi_k_sw: -0.037797449713446174, bias: -0.1871033986369917}
      stance_ankle: {phi_a_st: 0.7780240601076313, dphi_a_st: -0.2906257428662508, bias: 0.06620315779304635}
      swing_ankle: {phi_a_sw: 0.11319385887010083, dphi_a_sw: -0.18305854546840258, bias: 0.11101473868388345}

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
    t_init: 0.6099267334700648
    learning_rates: {upper_body: 0.11556943518901282, inter_leg: 0.20993903495699837, stance_knee: 0.16532907996476628, swing_knee: 0.12045963619175597, stance_ankle: 0.16898633618241432, swing_ankle: 0.2753708187577518}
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
      upper_body: {phi_b: 1.3721768359258506, dphi_b: 1.9090426792252277, bias: 0.8560869818897369}
      inter_leg: {phi_il: -2.129322321588028, dphi_il: -1.0253281771323561, bias: 1.1140882545607513}
      stance_knee: {phi_k_st: -2.0885492083407815, dphi_k_st: -2.522646402306623, bias: 2.1269413824511676}
      swing_knee: {phi_k_sw: -0.07943820949741813, dphi_k_sw: -0.25844815386985937, bias: 0.08300056491349334}
      stance_ankle: {phi_a_st: -3.1388512653130762, dphi_a_st: -0.11827343086373344, bias: -0.48515897399336216}
      swing_ankle: {phi_a_sw: -0.14372046028081992, dphi_a_sw: -0.03752524370471833, bias: 0.048993121506850465}
    init:
      upper_body: {phi_b: -0.06838201589809222, dphi_b: -0.6121163696810401, bias: 0.009857591137529976}
      inter_leg: {phi_il: 0.2779848866512261, dphi_il: 0.09002076247785601, bias: 0.2148879636429846}
      stance_knee: {phi_k_st: -0.028845310397658773, dphi_k_st: 0.5202051379301358, bias: 0.19010806668917668}
      swing_knee: {phi_k_sw: 0.28559604942059946, dphi_k_sw: -0.037797449713446174, bias: -0.1871033986369917}
      stance_ankle: {phi_a_st: 0.7780240601076313, dphi_a_st: -0.3436683392550396, bias: 0.06620315779304635}
      swing_ankle: {phi_a_sw: 0.07674552761292044, dphi_a_sw: -0.18305854546840258, bias: 0.09739870005774036}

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
    t_init: 0.7221259688408114
    learning_rates: {upper_body: 0.26410461545566144, inter_leg: 0.14941894388659166, stance_knee: 0.11383481593202582, swing_knee: 0.03375625876607158, stance_ankle: 0.09267050474029864, swing_ankle: 0.03565462239217249}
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
      upper_body: {phi_b: 1.3817950117472282, dphi_b: 1.880735216508444, bias: 0.8828586531785446}
      inter_leg: {phi_il: -2.0879051177086936, dphi_il: -1.0492147781412324, bias: 1.1162271056088497}
      stance_knee: {phi_k_st: -2.0829701398827165, dphi_k_st: -2.5639734456953747, bias: 2.1531916547351515}
      swing_knee: {phi_k_sw: -0.06571795980663485, dphi_k_sw: -0.19382081033357546, bias: 0.08608241776961853}
      stance_ankle: {phi_a_st: -3.0847893632283196, dphi_a_st: -0.07757841179517994, bias: -0.4774046488141854}
      swing_ankle: {phi_a_sw: -0.14459005710561595, dphi_a_sw: -0.06587952072641551, bias: 0.05355406415879064}
    init:
      upper_body: {phi_b: -0.11025092924057331, dphi_b: -0.6238396075374172, bias: 0.05196428516936884}
      inter_leg: {phi_il: 0.26106877608249546, dphi_il: 0.0855915339636566, bias: 0.2430766046383156}
      stance_knee: {phi_k_st: -0.0007427017644888725, dphi_k_st: 0.4967661724564813, bias: 0.1645132793499795}
      swing_knee: {phi_k_sw: 0.2870440520884838, dphi_k_sw: -0.07001565709140285, bias: -0.23862595257759206}
      stance_ankle: {phi_a_st: 0.8113545238509666, dphi_a_st: -0.27794333682642497, bias: 0.08226298752773936}
      swing_ankle: {phi_a_sw: 0.10768406620148972, dphi_a_sw: -0.12557682600507483, bias: 0.09298905501409417}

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
    t_init: 0.5751320066578263
    learning_rates: {upper_body: 0.25557655954377445, inter_leg: 0.11437661046346677, stance_knee: 0.1531522628271547, swing_knee: 0.24174511707855015, stance_ankle: 0.054972141401908564, swing_ankle: 0.011719006635881421}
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
      upper_body: {phi_b: 1.3286274925629866, dphi_b: 1.89195381287701, bias: 0.8710156868202326}
      inter_leg: {phi_il: -2.1204852064603426, dphi_il: -1.0529447130933502, bias: 1.1559846405129666}
      stance_knee: {phi_k_st: -2.086145392867934, dphi_k_st: -2.5780896960272366, bias: 2.153812294118859}
      swing_knee: {phi_k_sw: -0.09764115497458833, dphi_k_sw: -0.1904810065812242, bias: 0.10883983914500686}
      stance_ankle: {phi_a_st: -3.160388631833176, dphi_a_st: -0.11181720743620895, bias: -0.49282416850616195}
      swing_ankle: {phi_a_sw: -0.13611720721721948, dphi_a_sw: -0.07160923824511309, bias: 0.06850613769284612}
    init:
      upper_body: {phi_b: -0.06038743789636949, dphi_b: -0.6117200466193238, bias: 0.029994850917553953}
      inter_leg: {phi_il: 0.27471330787077874, dphi_il: 0.08974233810826626, bias: 0.20946158747880375}
      stance_knee: {phi_k_st: -0.06905481167370149, dphi_k_st: 0.542780373135978, bias: 0.1489855412477598}
      swing_knee: {phi_k_sw: 0.2098618159750485, dphi_k_sw: -0.08284477864392809, bias: -0.22254290885962988}
      stance_ankle: {phi_a_st: 0.8915930780863811, dphi_a_st: -0.3093859864949809, bias: 0.11198172833121904}
      swing_ankle: {phi_a_sw: 0.15676018402090458, dphi_a_sw: -0.1301485772718582, bias: 0.13629179275389314}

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
    t_init: 0.5848537144211166
    learning_rates: {upper_body: 0.31946348316215734, inter_leg: 0.3846228339723073, stance_knee: 0.3727338141917531, swing_knee: 0.1336975167073125, stance_ankle: 0.30546251360652366, swing_ankle: 0.17332236145515517}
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
      upper_body: {phi_b: 1.3180317674554198, dphi_b: 1.9528157387481329, bias: 0.8456870773943247}
      inter_leg: {phi_il: -2.112704121252937, dphi_il: -1.052587072437643, bias: 1.1043686202250027}
      stance_knee: {phi_k_st: -2.119880667082305, dphi_k_st: -2.6208976609596792, bias: 2.1579155114295334}
      swing_knee: {phi_k_sw: -0.08048256690622012, dphi_k_sw: -0.22884146961292023, bias: 0.1150501420464391}
      stance_ankle: {phi_a_st: -3.156596073930328, dphi_a_st: -0.09227836420411278, bias: -0.5061729591626287}
      swing_ankle: {phi_a_sw: -0.12161197967840791, dphi_a_sw: -0.08981799014705948, bias: 0.04304024465546018}
    init:
      upper_body: {phi_b: -0.012085660393864838, dphi_b: -0.5096639277174497, bias: 0.02812819507909708}
      inter_leg: {phi_il: 0.2896148757578884, dphi_il: 0.039502762558783024, bias: 0.2561077421708709}
      stance_knee: {phi_k_st: -0.06388372752392088, dphi_k_st: 0.5505423647052272, bias: 0.18137112803599553}
      swing_knee: {phi_k_sw: 0.29080479591800856, dphi_k_sw: -0.058667143595611565, bias: -0.24653957692668052}
      stance_ankle: {phi_a_st: 0.7859358727251736, dphi_a_st: -0.2943949672875411, bias: 0.10539463813977638}
      swing_ankle: {phi_a_sw: 0.157835853737287, dphi_a_sw: -0.12981513217189555, bias: 0.10436180093877917}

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
    t_init: 0.5850909943785968
    learning_rates: {upper_body: 0.4411406476291271, inter_leg: 0.15721855449022076, stance_knee: 0.21079083414320965, swing_knee: 0.02166880557908355, stance_ankle: 0.19899960403420017, swing_ankle: 0.02897828552488988}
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
      upper_body: {phi_b: 1.3567412140016133, dphi_b: 1.9879585884510045, bias: 0.8629516445086158}
      inter_leg: {phi_il: -2.0805507088171455, dphi_il: -1.042199365215004, bias: 1.1205222955636087}
      stance_knee: {phi_k_st: -2.0989511466244806, dphi_k_st: -2.5760486213395457, bias: 2.174384059427268}
      swing_knee: {phi_k_sw: -0.09700584615897276, dphi_k_sw: -0.2513750820804625, bias: 0.10331103671270557}
      stance_ankle: {phi_a_st: -3.1368931779762996, dphi_a_st: -0.10535044907222493, bias: -0.41655672856664433}
      swing_ankle: {phi_a_sw: -0.15766871428456808, dphi_a_sw: -0.06485293335016996, bias: 0.05036187069546517}
    init:
      upper_body: {phi_b: -0.06709141142195187, dphi_b: -0.5872833933847619, bias: 0.05717647606946499}
      inter_leg: {phi_il: 0.27859266413638195, dphi_il: 0.09081314903186352, bias: 0.21285185731575146}
      stance_knee: {phi_k_st: -0.041785627607135445, dphi_k_st: 0.504670799970907, bias: 0.15753095853014965}
      swing_knee: {phi_k_sw: 0.35439862585708165, dphi_k_sw: -0.05441083527894915, bias: -0.2230018922165668}
      stance_ankle: {phi_a_st: 0.7948678252456988, dphi_a_st: -0.3105298508656796, bias: 0.09281385704187842}
      swing_ankle: {phi_a_sw: 0.08852156540412778, dphi_a_sw: -0.13280764612743, bias: 0.10122187720349822}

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
    t_init: 0.5925463484997874
    learning_rates: {upper_body: 0.3100078082743845, inter_leg: 0.03722693496547092, stance_knee: 0.03888376177970879, swing_knee: 0.08517517418860335, stance_ankle: 0.31859666905743633, swing_ankle: 0.033196604586419313}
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
      upper_body: {phi_b: 1.3332570286967709, dphi_b: 1.8920315169363742, bias: 0.8824164223211568}
      inter_leg: {phi_il: -2.124469872037818, dphi_il: -0.9258868704208489, bias: 1.1091955390726278}
      stance_knee: {phi_k_st: -2.0992175116278187, dphi_k_st: -2.5223787351660882, bias: 2.1573557034228874}
      swing_knee: {phi_k_sw: -0.07523324123362342, dphi_k_sw: -0.25348503160477553, bias: 0.07748958967383088}
      stance_ankle: {phi_a_st: -3.1785265837527255, dphi_a_st: -0.0893374148629213, bias: -0.4537868998731888}
      swing_ankle: {phi_a_sw: -0.1439432699613943, dphi_a_sw: -0.07276122206428938, bias: 0.056205193097915634}
    init:
      upper_body: {phi_b: -0.03511690892697885, dphi_b: -0.6004001569579183, bias: 0.046539729336017605}
      inter_leg: {phi_il: 0.26535829425778557, dphi_il: 0.006587530122329955, bias: 0.214695396335655}
      stance_knee: {phi_k_st: -0.043360712676010785, dphi_k_st: 0.5183231466073371, bias: 0.1783200733693871}
      swing_knee: {phi_k_sw: 0.2870364331764043, dphi_k_sw: -0.05285507878067079, bias: -0.2073875014691342}
      stance_ankle: {phi_a_st: 0.8910454826671131, dphi_a_st: -0.33324889657007173, bias: 0.04401044093718769}
      swing_ankle: {phi_a_sw: 0.11469700577985902, dphi_a_sw: -0.1691759918717382, bias: 0.09274103733760745}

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
    t_init: 0.5799757079083067
    learning_rates: {upper_body: 0.08130181612827822, inter_leg: 0.31862560341976753, stance_knee: 0.090398705249829, swing_knee: 0.1397686296259598, stance_ankle: 0.15374087210005707, swing_ankle: 0.2286436081546624}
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
      upper_body: {phi_b: 1.3563290771653709, dphi_b: 1.8838259300504647, bias: 0.8509427428039444}
      inter_leg: {phi_il: -2.143870208994495, dphi_il: -1.0043471151439574, bias: 1.1072606495520791}
      stance_knee: {phi_k_st: -2.108715002620139, dphi_k_st: -2.5856594851250847, bias: 2.1673521302118908}
      swing_knee: {phi_k_sw: -0.07892783781686862, dphi_k_sw: -0.2319155507803417, bias: 0.08537735575007263}
      stance_ankle: {phi_a_st: -3.150602489184269, dphi_a_st: -0.08181928357976627, bias: -0.4503920945374972}
      swing_ankle: {phi_a_sw: -0.12577678985083302, dphi_a_sw: -0.04397350533791486, bias: 0.08155156587395276}
    init:
      upper_body: {phi_b: -0.06014922526106642, dphi_b: -0.6010742079658574, bias: 0.06298168115562527}
      inter_leg: {phi_il: 0.30450449478556124, dphi_il: 0.07254749601317796, bias: 0.18873812956387664}
      stance_knee: {phi_k_st: -0.0013034389976206789, dphi_k_st: 0.5081286570182239, bias: 0.19722963256335183}
      swing_knee: {phi_k_sw: 0.3313360546414782, dphi_k_sw: -0.042996027784091215, bias: -0.22870124342000012}
      stance_ankle: {phi_a_st: 0.9159707083963277, dphi_a_st: -0.35426206890658735, bias: 0.07072638582410293}
      swing_ankle: {phi_a_sw: 0.07581940645628833, dphi_a_sw: -0.18471075263177053, bias: 0.0803329053844315}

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
    t_init: 0.5635084284977341
    learning_rates: {upper_body: 0.4411406476291271, inter_leg: 0.3408108736378567, stance_knee: 0.13806568881372794, swing_knee: 0.0770049173620033, stance_ankle: 0.19899960403420017, swing_ankle: 0.043304785834582096}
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
      upper_body: {phi_b: 1.3414121614562675, dphi_b: 1.9085126893889572, bias: 0.8431117306914027}
      inter_leg: {phi_il: -2.077825569572141, dphi_il: -1.0451476948465925, bias: 1.0617446148420377}
      stance_knee: {phi_k_st: -2.0949341700958626, dphi_k_st: -2.572960907950912, bias: 2.144265196591322}
      swing_knee: {phi_k_sw: -0.09500948117612551, dphi_k_sw: -0.2408718934022753, bias: 0.10303967660737845}
      stance_ankle: {phi_a_st: -3.170565172921705, dphi_a_st: -0.11630337151477436, bias: -0.4763164056468003}
      swing_ankle: {phi_a_sw: -0.15766871428456808, dphi_a_sw: -0.06485293335016996, bias: 0.06576058674449063}
    init:
      upper_body: {phi_b: -0.029543042240520803, dphi_b: -0.6529573953464811, bias: 0.06796416319893275}
      inter_leg: {phi_il: 0.2771270291613679, dphi_il: 0.10217360368155179, bias: 0.1756903478525951}
      stance_knee: {phi_k_st: -0.02217611237442561, dphi_k_st: 0.5130771052823456, bias: 0.1810713814484861}
      swing_knee: {phi_k_sw: 0.3002479331825141, dphi_k_sw: -0.042761684560538055, bias: -0.25850671770825634}
      stance_ankle: {phi_a_st: 0.920229722680523, dphi_a_st: -0.32506592411424773, bias: 0.07092128409250867}
      swing_ankle: {phi_a_sw: 0.08852156540412778, dphi_a_sw: -0.13280764612743, bias: 0.10088041543646728}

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
    t_init: 0.59591843943662
    learning_rates: {upper_body: 0.3384478186013609, inter_leg: 0.30039980811505507, stance_knee: 0.14652838571484167, swing_knee: 0.013727569214512542, stance_ankle: 0.32479825279498215, swing_ankle: 0.0455610331141664}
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
      upper_body: {phi_b: 1.3441566498286897, dphi_b: 1.9110112398670136, bias: 0.8382507617552003}
      inter_leg: {phi_il: -2.0543702587467574, dphi_il: -1.0637840756227113, bias: 1.0665645592818838}
      stance_knee: {phi_k_st: -2.106495737016783, dphi_k_st: -2.5673781669678246, bias: 2.141834345211208}
      swing_knee: {phi_k_sw: -0.09473984307568398, dphi_k_sw: -0.24033994979776535, bias: 0.10265503429625966}
      stance_ankle: {phi_a_st: -3.187691734187892, dphi_a_st: -0.13273725901740518, bias: -0.46689750164808097}
      swing_ankle: {phi_a_sw: -0.1569230327503744, dphi_a_sw: -0.06420582205619237, bias: 0.06684880147867081}
    init:
      upper_body: {phi_b: -0.04127298143699292, dphi_b: -0.6614500978637763, bias: 0.08238636067075394}
      inter_leg: {phi_il: 0.26841941089591054, dphi_il: 0.10707573561657777, bias: 0.20451494205448817}
      stance_knee: {phi_k_st: -0.021878872020932975, dphi_k_st: 0.5116498564079264, bias: 0.19340945644633836}
      swing_knee: {phi_k_sw: 0.29945499416959465, dphi_k_sw: -0.04338046228200611, bias: -0.26018625494213415}
      stance_ankle: {phi_a_st: 0.9331587325372299, dphi_a_st: -0.3159793237622734, bias: 0.07117371649860317}
      swing_ankle: {phi_a_sw: 0.0920881483807108, dphi_a_sw: -0.13366151873926743, bias: 0.09634091750418897}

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
    t_init: 0.612338841363509
    learning_rates: {upper_body: 0.2267941526916819, inter_leg: 0.30088016245759874, stance_knee: 0.24201936770061092, swing_knee: 0.08965953626619474, stance_ankle: 0.3654791551637312, swing_ankle: 0.07729029782438952}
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
      upper_body: {phi_b: 1.343902373532812, dphi_b: 1.9056018833023223, bias: 0.8456077516770653}
      inter_leg: {phi_il: -2.0524261578841796, dphi_il: -1.0592351510371902, bias: 1.0688774559136578}
      stance_knee: {phi_k_st: -2.095489342891053, dphi_k_st: -2.5549028034866614, bias: 2.1631253144059603}
      swing_knee: {phi_k_sw: -0.09263054369403434, dphi_k_sw: -0.23723781792454807, bias: 0.10217929208164359}
      stance_ankle: {phi_a_st: -3.1912769536137406, dphi_a_st: -0.15277160085035008, bias: -0.4799732322707104}
      swing_ankle: {phi_a_sw: -0.1610293358058773, dphi_a_sw: -0.061745355417473044, bias: 0.06891927228547357}
    init:
      upper_body: {phi_b: -0.04575647116739913, dphi_b: -0.6753228467894823, bias: 0.06725502584883405}
      inter_leg: {phi_il: 0.28374316007986555, dphi_il: 0.1245425022877281, bias: 0.21766682552354036}
      stance_knee: {phi_k_st: -0.03535144853867169, dphi_k_st: 0.5064864993911881, bias: 0.1848007085639874}
      swing_knee: {phi_k_sw: 0.2984375390909753, dphi_k_sw: -0.04942716870894153, bias: -0.24843458316473585}
      stance_ankle: {phi_a_st: 0.956745496966905, dphi_a_st: -0.2876564556011877, bias: 0.08313618117022151}
      swing_ankle: {phi_a_sw: 0.09358924637736511, dphi_a_sw: -0.135066010333237, bias: 0.09500852609712868}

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
    t_init: 0.5625636614548347
    learning_rates: {upper_body: 0.27412497954761117, inter_leg: 0.17420394849391418, stance_knee: 0.2217831943506085, swing_knee: 0.18176334022460444, stance_ankle: 0.19811280006981719, swing_ankle: 0.13085587704844714}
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
      upper_body: {phi_b: 1.3504761135913175, dphi_b: 1.9320588757274153, bias: 0.8700407415498282}
      inter_leg: {phi_il: -2.0884272017685874, dphi_il: -1.062643792143041, bias: 1.1075686347161333}
      stance_knee: {phi_k_st: -2.0969545216006003, dphi_k_st: -2.5709398353679007, bias: 2.1606115637686676}
      swing_knee: {phi_k_sw: -0.09911012096446356, dphi_k_sw: -0.24889186766489232, bias: 0.09368468118942692}
      stance_ankle: {phi_a_st: -3.1311595168721382, dphi_a_st: -0.149368737302051, bias: -0.46834900251722655}
      swing_ankle: {phi_a_sw: -0.17265369936382557, dphi_a_sw: -0.04967289484661072, bias: 0.0503773165792388}
    init:
      upper_body: {phi_b: -0.02671530984337359, dphi_b: -0.5953942194328451, bias: 0.017649465339959272}
      inter_leg: {phi_il: 0.30911934123415113, dphi_il: 0.115891497655408, bias: 0.21532923754608155}
      stance_knee: {phi_k_st: -0.012543699440013479, dphi_k_st: 0.48619513263108144, bias: 0.23651079986650791}
      swing_knee: {phi_k_sw: 0.34621480077137035, dphi_k_sw: -0.05322861538547009, bias: -0.2236733694922157}
      stance_ankle: {phi_a_st: 0.9194339238093334, dphi_a_st: -0.3815564379723133, bias: 0.08498702004223967}
      swing_ankle: {phi_a_sw: 0.07122247536498887, dphi_a_sw: -0.13693923355098975, bias: 0.08511227647222323}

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
    t_init: 0.6468123460472864
    learning_rates: {upper_body: 0.022383243531627836, inter_leg: 0.13719422209315565, stance_knee: 0.12935821306608386, swing_knee: 0.1686908702901368, stance_ankle: 0.30883575500434923, swing_ankle: 0.22530589781039612}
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
      upper_body: {phi_b: 1.3748941729757413, dphi_b: 1.91415734435898, bias: 0.8592499957733261}
      inter_leg: {phi_il: -2.094541119938922, dphi_il: -1.0762640144302673, bias: 1.105062420388089}
      stance_knee: {phi_k_st: -2.132770835905985, dphi_k_st: -2.5546576418376956, bias: 2.1599186585053722}
      swing_knee: {phi_k_sw: -0.09381925013581517, dphi_k_sw: -0.22802278164804868, bias: 0.09212971131386917}
      stance_ankle: {phi_a_st: -3.1687380547369095, dphi_a_st: -0.16737445351972938, bias: -0.4147675625880884}
      swing_ankle: {phi_a_sw: -0.16351331223724536, dphi_a_sw: -0.05804186707054368, bias: 0.05778555631408955}
    init:
      upper_body: {phi_b: -0.02511790493017175, dphi_b: -0.5792080145236883, bias: 0.008366523029287727}
      inter_leg: {phi_il: 0.2771864054777645, dphi_il: 0.09893944549593287, bias: 0.20258103823137188}
      stance_knee: {phi_k_st: -0.04391036890295209, dphi_k_st: 0.5108341414183961, bias: 0.22034906055801773}
      swing_knee: {phi_k_sw: 0.34167388229789475, dphi_k_sw: -0.05124243404918797, bias: -0.23701122974379754}
      stance_ankle: {phi_a_st: 0.9134005071956587, dphi_a_st: -0.3668557844329621, bias: 0.055529937563667094}
      swing_ankle: {phi_a_sw: 0.0551009445912366, dphi_a_sw: -0.10602503106915837, bias: 0.09384952603756286}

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
    t_init: 0.43928417744407217
    learning_rates: {upper_body: 0.2320223525302737, inter_leg: 0.2826781254626, stance_knee: 0.16209618840539522, swing_knee: 0.084015729537507, stance_ankle: 0.12734583691757909, swing_ankle: 0.20544706423697856}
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
      upper_body: {phi_b: 1.356919329697726, dphi_b: 1.817893287059208, bias: 0.8756014139060782}
      inter_leg: {phi_il: -2.1275629814645174, dphi_il: -1.0425015729185299, bias: 1.1173566207260126}
      stance_knee: {phi_k_st: -2.1323801447123554, dphi_k_st: -2.5696108513063955, bias: 2.156279670140015}
      swing_knee: {phi_k_sw: -0.06446658440288297, dphi_k_sw: -0.1590089911274882, bias: 0.09107332877571803}
      stance_ankle: {phi_a_st: -3.0911158388685798, dphi_a_st: -0.1539607027987758, bias: -0.4069795945016213}
      swing_ankle: {phi_a_sw: -0.1234268153528238, dphi_a_sw: -0.051443564748420385, bias: 0.0485157482905366}
    init:
      upper_body: {phi_b: -0.07277977328410504, dphi_b: -0.5854363551332448, bias: 0.06613113997238268}
      inter_leg: {phi_il: 0.2560930339622275, dphi_il: 0.07554519664993932, bias: 0.23628848812158176}
      stance_knee: {phi_k_st: -0.06301320463552627, dphi_k_st: 0.5001282372887732, bias: 0.20440803111508035}
      swing_knee: {phi_k_sw: 0.34166768695297317, dphi_k_sw: -0.07818527176093894, bias: -0.20085348946292955}
      stance_ankle: {phi_a_st: 0.7872563883069531, dphi_a_st: -0.3427239944473691, bias: 0.06549719714499447}
      swing_ankle: {phi_a_sw: 0.09929361896853858, dphi_a_sw: -0.1408004804008234, bias: 0.11246926841254307}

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
    t_init: 0.6797634160696785
    learning_rates: {upper_body: 0.3791403007215868, inter_leg: 0.11747636086922014, stance_knee: 0.09060029731972057, swing_knee: 0.015059171658733099, stance_ankle: 0.0801301988342889, swing_ankle: 0.14998639926315235}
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
      upper_body: {phi_b: 1.3469615075069097, dphi_b: 1.9618058774285043, bias: 0.8457433907261788}
      inter_leg: {phi_il: -2.1309047440820605, dphi_il: -1.0467697716963416, bias: 1.1159326628494421}
      stance_knee: {phi_k_st: -2.0985591109138126, dphi_k_st: -2.5980452406338324, bias: 2.184413087371756}
      swing_knee: {phi_k_sw: -0.08809551039889349, dphi_k_sw: -0.2394657029642955, bias: 0.08622029761444865}
      stance_ankle: {phi_a_st: -3.168411366869011, dphi_a_st: -0.07720051816258346, bias: -0.44411073299092224}
      swing_ankle: {phi_a_sw: -0.16397293303074628, dphi_a_sw: -0.0636498263214595, bias: 0.051669141452592215}
    init:
      upper_body: {phi_b: -0.04787636759134765, dphi_b: -0.5548935172796626, bias: 0.10802538098401782}
      inter_leg: {phi_il: 0.27868737556999074, dphi_il: 0.06916306863340993, bias: 0.2242848484770996}
      stance_knee: {phi_k_st: -0.01749414255784911, dphi_k_st: 0.48720167225897365, bias: 0.25526878426898997}
      swing_knee: {phi_k_sw: 0.2321676917930884, dphi_k_sw: -0.0710381009849143, bias: -0.2150291128636854}
      stance_ankle: {phi_a_st: 0.9340121511572334, dphi_a_st: -0.3675351003393071, bias: 0.13024557149597338}
      swing_ankle: {phi_a_sw: 0.047100475455000096, dphi_a_sw: -0.13444685118800045, bias: 0.11110413113202607}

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
    t_init: 0.6488253229335348
    learning_rates: {upper_body: 0.25610611607434164, inter_leg: 0.15004834848951099, stance_knee: 0.3649829853621155, swing_knee: 0.06639291136958897, stance_ankle: 0.48783201895170825, swing_ankle: 0.021667521235244014}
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
      upper_body: {phi_b: 1.3107095190432134, dphi_b: 1.9016240425249864, bias: 0.8565184041255498}
      inter_leg: {phi_il: -2.136400866489886, dphi_il: -0.8829026752541689, bias: 1.0564872828284244}
      stance_knee: {phi_k_st: -2.104138852323708, dphi_k_st: -2.592194212843743, bias: 2.1739955199375993}
      swing_knee: {phi_k_sw: -0.08500348263660694, dphi_k_sw: -0.24956177067199675, bias: 0.11872273951395688}
      stance_ankle: {phi_a_st: -3.0917302128341126, dphi_a_st: -0.23917862445924892, bias: -0.4301152360331373}
      swing_ankle: {phi_a_sw: -0.15212610413938285, dphi_a_sw: -0.06264146221681449, bias: 0.046696949628198064}
    init:
      upper_body: {phi_b: -0.022229996277750172, dphi_b: -0.576263540497729, bias: 0.10530928905656824}
      inter_leg: {phi_il: 0.2775535657658975, dphi_il: 0.13218299143641943, bias: 0.1846245665723913}
      stance_knee: {phi_k_st: -0.06976820391113646, dphi_k_st: 0.5093618527440343, bias: 0.2005864564635835}
      swing_knee: {phi_k_sw: 0.22144653619668228, dphi_k_sw: -0.05976445653206602, bias: -0.22125649243539264}
      stance_ankle: {phi_a_st: 0.7989829333613329, dphi_a_st: -0.3594476152762738, bias: 0.08384933742874418}
      swing_ankle: {phi_a_sw: 0.05848048265038874, dphi_a_sw: -0.1308830804996438, bias: 0.10741522423993362}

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
    t_init: 0.658416562256489
    learning_rates: {upper_body: 0.3153681801470414, inter_leg: 0.0057124404097330245, stance_knee: 0.20958251001471834, swing_knee: 0.1854111659721068, stance_ankle: 0.1482201732366771, swing_ankle: 0.03483394115743594}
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
      upper_body: {phi_b: 1.3763302907606347, dphi_b: 1.917565466136536, bias: 0.8676765864732499}
      inter_leg: {phi_il: -2.1062660186606528, dphi_il: -1.074160362544244, bias: 1.0992143908780818}
      stance_knee: {phi_k_st: -2.0911329639410607, dphi_k_st: -2.5859806281018334, bias: 2.1423710434803747}
      swing_knee: {phi_k_sw: -0.10261560551296356, dphi_k_sw: -0.25246911470540045, bias: 0.08145503389917987}
      stance_ankle: {phi_a_st: -3.0325174710731777, dphi_a_st: -0.13297714220893023, bias: -0.505864511730347}
      swing_ankle: {phi_a_sw: -0.11787484433514636, dphi_a_sw: -0.09291606021873333, bias: 0.05837670780429026}
    init:
      upper_body: {phi_b: 0.018104425766307483, dphi_b: -0.5651931077610062, bias: 0.034662188277320566}
      inter_leg: {phi_il: 0.2830539854553523, dphi_il: -0.02437207819497437, bias: 0.18251608253188986}
      stance_knee: {phi_k_st: -0.04306447649838582, dphi_k_st: 0.5099986719277007, bias: 0.1446767762123144}
      swing_knee: {phi_k_sw: 0.21810192276399146, dphi_k_sw: -0.05781318642037775, bias: -0.21798484515475222}
      stance_ankle: {phi_a_st: 0.7985739402940905, dphi_a_st: -0.3213190702823696, bias: 0.057247416558664325}
      swing_ankle: {phi_a_sw: 0.05110432011472261, dphi_a_sw: -0.09016520638592708, bias: 0.08974087037039566}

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
    t_init: 0.6455720660327336
    learning_rates: {upper_body: 0.48321934860595156, inter_leg: 0.0743045411476968, stance_knee: 0.19386604633590973, swing_knee: 0.15958973314560507, stance_ankle: 0.1372265068820975, swing_ankle: 0.18377003596967506}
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
      upper_body: {phi_b: 1.3348203347103489, dphi_b: 1.9116666757172047, bias: 0.8554616835476444}
      inter_leg: {phi_il: -2.1223737261020577, dphi_il: -0.8960693058884995, bias: 1.0846023787401997}
      stance_knee: {phi_k_st: -2.0889377669672546, dphi_k_st: -2.593256654658077, bias: 2.1502202616684167}
      swing_knee: {phi_k_sw: -0.060948781353675596, dphi_k_sw: -0.24772170561502554, bias: 0.08224892319188877}
      stance_ankle: {phi_a_st: -3.1530059843881273, dphi_a_st: -0.11307897214028076, bias: -0.38690665272349556}
      swing_ankle: {phi_a_sw: -0.12373507066231221, dphi_a_sw: -0.09652420346541454, bias: 0.055050137787969466}
    init:
      upper_body: {phi_b: -0.1082374239124388, dphi_b: -0.5772826982885383, bias: 0.0861693015416618}
      inter_leg: {phi_il: 0.27782233632958253, dphi_il: 0.06741614376306633, bias: 0.17066358483664115}
      stance_knee: {phi_k_st: 0.0015459568376142412, dphi_k_st: 0.49684941865131754, bias: 0.2319534010328134}
      swing_knee: {phi_k_sw: 0.2136666334096172, dphi_k_sw: -0.06097897623441835, bias: -0.21181119137084037}
      stance_ankle: {phi_a_st: 0.9799743448278518, dphi_a_st: -0.3831765041863855, bias: 0.08339743270125459}
      swing_ankle: {phi_a_sw: 0.0335091653105333, dphi_a_sw: -0.09959778846114282, bias: 0.08189883415176885}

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
    t_init: 0.6298391492932676
    learning_rates: {upper_body: 0.3342024883663717, inter_leg: 0.2464084949771161, stance_knee: 0.35563420668075824, swing_knee: 0.15958973314560507, stance_ankle: 0.4411491008050622, swing_ankle: 0.18377003596967506}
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
      upper_body: {phi_b: 1.3165274478074267, dphi_b: 1.9116666757172047, bias: 0.8700288055115437}
      inter_leg: {phi_il: -2.1223737261020577, dphi_il: -0.9974783190867681, bias: 1.0846023787401997}
      stance_knee: {phi_k_st: -2.108655690370062, dphi_k_st: -2.5728759023029464, bias: 2.1502202616684167}
      swing_knee: {phi_k_sw: -0.06779569418898782, dphi_k_sw: -0.24772170561502554, bias: 0.11702275478226529}
      stance_ankle: {phi_a_st: -3.10336124992542, dphi_a_st: -0.11307897214028076, bias: -0.439843927453054}
      swing_ankle: {phi_a_sw: -0.12373507066231221, dphi_a_sw: -0.048750651840520944, bias: 0.04544874504960286}
    init:
      upper_body: {phi_b: -0.14382768548005884, dphi_b: -0.5772826982885383, bias: 0.04600392040778537}
      inter_leg: {phi_il: 0.27782233632958253, dphi_il: -0.014355637943202462, bias: 0.17066358483664115}
      stance_knee: {phi_k_st: -0.0864700242405802, dphi_k_st: 0.5054785036327623, bias: 0.2319534010328134}
      swing_knee: {phi_k_sw: 0.23403811196008006, dphi_k_sw: -0.06097897623441835, bias: -0.21705117462551854}
      stance_ankle: {phi_a_st: 0.7817645794179268, dphi_a_st: -0.3831765041863855, bias: 0.09727645389463006}
      swing_ankle: {phi_a_sw: 0.0335091653105333, dphi_a_sw: -0.15504496154221964, bias: 0.10764059875365203}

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
    t_init: 0.6415889125693345
    learning_rates: {upper_body: 0.3245666266685924, inter_leg: 0.06941566499449926, stance_knee: 0.16371662936985262, swing_knee: 0.10318172802923532, stance_ankle: 0.061156029344621485, swing_ankle: 0.046259552708169185}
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
      upper_body: {phi_b: 1.3265745948591325, dphi_b: 1.905525427393099, bias: 0.8567968004794342}
      inter_leg: {phi_il: -2.134968970320863, dphi_il: -0.8988764892087351, bias: 1.0683359723965966}
      stance_knee: {phi_k_st: -2.1184573112567073, dphi_k_st: -2.5902084129840413, bias: 2.1812970853984055}
      swing_knee: {phi_k_sw: -0.11467896890310406, dphi_k_sw: -0.25305206559191096, bias: 0.11530878918431096}
      stance_ankle: {phi_a_st: -3.0993050602004217, dphi_a_st: -0.1466519058558144, bias: -0.46967712190052824}
      swing_ankle: {phi_a_sw: -0.1565519537129106, dphi_a_sw: -0.06262599340507177, bias: 0.04548811180228314}
    init:
      upper_body: {phi_b: -0.030021328093941268, dphi_b: -0.574186969575338, bias: 0.11786937331527897}
      inter_leg: {phi_il: 0.2829826758234427, dphi_il: 0.0267280115318988, bias: 0.1790831547589679}
      stance_knee: {phi_k_st: -0.03664861007076116, dphi_k_st: 0.5901535891432995, bias: 0.21506361921556005}
      swing_knee: {phi_k_sw: 0.3323853315960396, dphi_k_sw: -0.06330653138177689, bias: -0.21340746711892797}
      stance_ankle: {phi_a_st: 0.8535100573508719, dphi_a_st: -0.37522684631757575, bias: 0.050459106016060164}
      swing_ankle: {phi_a_sw: 0.061393690677294194, dphi_a_sw: -0.1417244373766704, bias: 0.10567687306584984}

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
    t_init: 0.7351772234757925
    learning_rates: {upper_body: 0.31028704227989434, inter_leg: 0.16717979085207774, stance_knee: 0.16371662936985262, swing_knee: 0.011558381251103186, stance_ankle: 0.18850715163529108, swing_ankle: 0.046259552708169185}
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
      upper_body: {phi_b: 1.3265745948591325, dphi_b: 1.902932604357001, bias: 0.8446206706486855}
      inter_leg: {phi_il: -2.134968970320863, dphi_il: -0.9216897786553032, bias: 1.0683359723965966}
      stance_knee: {phi_k_st: -2.1184573112567073, dphi_k_st: -2.637722507994096, bias: 2.1628038407044694}
      swing_knee: {phi_k_sw: -0.11467896890310406, dphi_k_sw: -0.25305206559191096, bias: 0.11530878918431096}
      stance_ankle: {phi_a_st: -3.0993050602004217, dphi_a_st: -0.2210961340434051, bias: -0.46967712190052824}
      swing_ankle: {phi_a_sw: -0.1565519537129106, dphi_a_sw: -0.06262599340507177, bias: 0.04548811180228314}
    init:
      upper_body: {phi_b: -0.030021328093941268, dphi_b: -0.5811914724262519, bias: 0.057221407701224636}
      inter_leg: {phi_il: 0.2829826758234427, dphi_il: 0.14425328432242113, bias: 0.1790831547589679}
      stance_knee: {phi_k_st: -0.03664861007076116, dphi_k_st: 0.4994361965615626, bias: 0.17107993824503528}
      swing_knee: {phi_k_sw: 0.3323853315960396, dphi_k_sw: -0.06330653138177689, bias: -0.21340746711892797}
      stance_ankle: {phi_a_st: 0.8535100573508719, dphi_a_st: -0.3241365944514435, bias: 0.050459106016060164}
      swing_ankle: {phi_a_sw: 0.061393690677294194, dphi_a_sw: -0.1417244373766704, bias: 0.10567687306584984}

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
    t_init: 0.6300047819767574
    learning_rates: {upper_body: 0.0019810736495636527, inter_leg: 0.0737453259400881, stance_knee: 0.3812497012426382, swing_knee: 0.051973118062783416, stance_ankle: 0.43725558385594104, swing_ankle: 0.0025109649576115153}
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
      upper_body: {phi_b: 1.2953342080309471, dphi_b: 1.90575487849684, bias: 0.8450498038118514}
      inter_leg: {phi_il: -2.102042683433186, dphi_il: -0.8980046452101114, bias: 1.067722353316116}
      stance_knee: {phi_k_st: -2.0824661440756813, dphi_k_st: -2.6235346291619597, bias: 2.17048068334859}
      swing_knee: {phi_k_sw: -0.08756726374951629, dphi_k_sw: -0.2455256858030346, bias: 0.12034051344332099}
      stance_ankle: {phi_a_st: -3.1298635621176016, dphi_a_st: -0.2354568389141101, bias: -0.49532218641840825}
      swing_ankle: {phi_a_sw: -0.15811115608183302, dphi_a_sw: -0.06302029708760658, bias: 0.05702479525732881}
    init:
      upper_body: {phi_b: -0.09339605299693737, dphi_b: -0.5701948316715955, bias: 0.12281747551982551}
      inter_leg: {phi_il: 0.2617821810442063, dphi_il: 0.02700554629637433, bias: 0.18936320468300163}
      stance_knee: {phi_k_st: -0.12241181466057459, dphi_k_st: 0.5738729871092261, bias: 0.16549702269318006}
      swing_knee: {phi_k_sw: 0.22721258489198143, dphi_k_sw: -0.0337609881337897, bias: -0.22680371452060602}
      stance_ankle: {phi_a_st: 0.8341367922054996, dphi_a_st: -0.3168372489236267, bias: 0.057648550773700506}
      swing_ankle: {phi_a_sw: 0.04631488697943146, dphi_a_sw: -0.14226945321946088, bias: 0.07699595518326288}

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
    t_init: 0.7601899922382794
    learning_rates: {upper_body: 0.18663336369589126, inter_leg: 0.09625867285682234, stance_knee: 0.028449196117397234, swing_knee: 0.06077855361962019, stance_ankle: 0.4941347157746529, swing_ankle: 0.15830427258888655}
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
      upper_body: {phi_b: 1.2952825119609774, dphi_b: 1.8967825953668722, bias: 0.8452894400847016}
      inter_leg: {phi_il: -2.122147488180369, dphi_il: -0.9118905716142061, bias: 1.0638896920660723}
      stance_knee: {phi_k_st: -2.118291418342273, dphi_k_st: -2.5476469823064085, bias: 2.167171584316628}
      swing_knee: {phi_k_sw: -0.11729592536171371, dphi_k_sw: -0.24655892468267843, bias: 0.11749430619509942}
      stance_ankle: {phi_a_st: -3.2050753901974627, dphi_a_st: -0.18826836249374712, bias: -0.35675783760576724}
      swing_ankle: {phi_a_sw: -0.10838696807706746, dphi_a_sw: -0.06090397117279056, bias: 0.067303488364969}
    init:
      upper_body: {phi_b: -0.0937961482935516, dphi_b: -0.5681134672301485, bias: 0.1223910366911545}
      inter_leg: {phi_il: 0.2869900323245587, dphi_il: 0.15176120886364114, bias: 0.1815390312315977}
      stance_knee: {phi_k_st: -0.036260217471638115, dphi_k_st: 0.5257213225229184, bias: 0.16925675930412357}
      swing_knee: {phi_k_sw: 0.32829229536638205, dphi_k_sw: -0.08240454766680158, bias: -0.23083545842618525}
      stance_ankle: {phi_a_st: 0.7148580122026927, dphi_a_st: -0.3554883658999509, bias: 0.05885428996582554}
      swing_ankle: {phi_a_sw: 0.0938044493937627, dphi_a_sw: -0.13845952495416453, bias: 0.06430958798914342}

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
    t_init: 0.7558705856998909
    learning_rates: {upper_body: 0.419686937653346, inter_leg: 0.04648705362989311, stance_knee: 0.053300478326786326, swing_knee: 0.09909012416059901, stance_ankle: 0.1993633290984395, swing_ankle: 0.05649947906581011}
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
      upper_body: {phi_b: 1.2871949368145235, dphi_b: 1.9629537246107154, bias: 0.838125437894386}
      inter_leg: {phi_il: -2.119042230613096, dphi_il: -0.9094221441996607, bias: 1.0738569125629538}
      stance_knee: {phi_k_st: -2.1354081349970846, dphi_k_st: -2.5901009726484494, bias: 2.2006496063417473}
      swing_knee: {phi_k_sw: -0.11806945983598009, dphi_k_sw: -0.24619892699019674, bias: 0.11961143784008385}
      stance_ankle: {phi_a_st: -3.086006940577213, dphi_a_st: -0.17064425768323915, bias: -0.47917271145056556}
      swing_ankle: {phi_a_sw: -0.09976113726078734, dphi_a_sw: -0.11114359829947681, bias: 0.051797641793701714}
    init:
      upper_body: {phi_b: -0.010450718594630688, dphi_b: -0.6122071566667076, bias: 0.11047139653813938}
      inter_leg: {phi_il: 0.28190474382716946, dphi_il: 0.13233555241596937, bias: 0.18321237524882641}
      stance_knee: {phi_k_st: -0.041809225973829495, dphi_k_st: 0.5954098285099919, bias: 0.2083469961082068}
      swing_knee: {phi_k_sw: 0.3267868773263824, dphi_k_sw: -0.07448777895506552, bias: -0.23249650936350783}
      stance_ankle: {phi_a_st: 0.8739029994581996, dphi_a_st: -0.2901971329209239, bias: 0.04690260216781677}
      swing_ankle: {phi_a_sw: 0.076288665871875, dphi_a_sw: -0.2847535366570423, bias: 0.1027811139122455}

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
    t_init: 0.6238237995143665
    learning_rates: {upper_body: 0.3993496275165584, inter_leg: 0.037459135050794526, stance_knee: 0.0328937782389893, swing_knee: 0.0028463471029418, stance_ankle: 0.38841048329380834, swing_ankle: 0.014083600925807226}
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
      upper_body: {phi_b: 1.2908890646027393, dphi_b: 1.9164548524619576, bias: 0.8899192636463135}
      inter_leg: {phi_il: -2.148475325466959, dphi_il: -0.8904663705711025, bias: 1.0917371779105676}
      stance_knee: {phi_k_st: -2.115562987498309, dphi_k_st: -2.587494482341912, bias: 2.153457448640005}
      swing_knee: {phi_k_sw: -0.11473138158400924, dphi_k_sw: -0.2344432709810867, bias: 0.10639289984950819}
      stance_ankle: {phi_a_st: -3.074298710464223, dphi_a_st: -0.1921122222661304, bias: -0.4335602991508156}
      swing_ankle: {phi_a_sw: -0.11441010642823624, dphi_a_sw: -0.10351081182143927, bias: 0.043305212958864095}
    init:
      upper_body: {phi_b: -0.0706619447504293, dphi_b: -0.5811524401604667, bias: 0.1370930901983946}
      inter_leg: {phi_il: 0.27462896930303965, dphi_il: 0.03538137744693919, bias: 0.17009326243487313}
      stance_knee: {phi_k_st: -0.04037112516142914, dphi_k_st: 0.582939888885067, bias: 0.17521626109362598}
      swing_knee: {phi_k_sw: 0.32695610760154115, dphi_k_sw: -0.08444306818389441, bias: -0.27250550769629106}
      stance_ankle: {phi_a_st: 0.766611830309763, dphi_a_st: -0.36794568370027364, bias: 0.05197696491398109}
      swing_ankle: {phi_a_sw: 0.09767627428776318, dphi_a_sw: -0.136374782366669, bias: 0.08817713027195821}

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
    t_init: 0.5325688922152785
    learning_rates: {upper_body: 0.2776566599545248, inter_leg: 0.04860918260396839, stance_knee: 0.060296241112811746, swing_knee: 0.2980736095393659, stance_ankle: 0.06351610953591408, swing_ankle: 0.0014807298131976777}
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
      upper_body: {phi_b: 1.367916754993249, dphi_b: 1.9146001246868543, bias: 0.8569802212920199}
      inter_leg: {phi_il: -2.1188033752657542, dphi_il: -0.9208053044336874, bias: 1.090193183201607}
      stance_knee: {phi_k_st: -2.1484036768199912, dphi_k_st: -2.638919811465095, bias: 2.163236178399257}
      swing_knee: {phi_k_sw: -0.05353520133483214, dphi_k_sw: -0.28974588033587867, bias: 0.0881517594103818}
      stance_ankle: {phi_a_st: -3.204200732808888, dphi_a_st: -0.22757142512038045, bias: -0.3943238034910129}
      swing_ankle: {phi_a_sw: -0.1758116188952847, dphi_a_sw: -0.06986708721566678, bias: 0.05067037675735826}
    init:
      upper_body: {phi_b: -0.04432949671793884, dphi_b: -0.5878908772916925, bias: 0.07652165900800702}
      inter_leg: {phi_il: 0.287903970613305, dphi_il: 0.149503554673724, bias: 0.1792418810205681}
      stance_knee: {phi_k_st: -0.03391843878633781, dphi_k_st: 0.5015893514961087, bias: 0.17568193348102032}
      swing_knee: {phi_k_sw: 0.1771684356139491, dphi_k_sw: -0.1104714285718548, bias: -0.20544788278929643}
      stance_ankle: {phi_a_st: 0.7128928234975458, dphi_a_st: -0.3131237552251229, bias: -0.0006058087888718626}
      swing_ankle: {phi_a_sw: 0.07105277885681796, dphi_a_sw: -0.12021440480063347, bias: 0.107355477319026}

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
    t_init: 0.6994601253915911
    learning_rates: {upper_body: 0.3063074200625039, inter_leg: 0.3872108569412983, stance_knee: 0.015464863907199367, swing_knee: 0.2923224075304792, stance_ankle: 0.28413279545931147, swing_ankle: 0.2861671605790551}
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
      upper_body: {phi_b: 1.3116614564875084, dphi_b: 1.9279350232106904, bias: 0.8868076046338051}
      inter_leg: {phi_il: -2.15407945567627, dphi_il: -0.9011331173813392, bias: 1.1269319446074801}
      stance_knee: {phi_k_st: -2.1272270878942114, dphi_k_st: -2.6403294718451713, bias: 2.153424469854255}
      swing_knee: {phi_k_sw: -0.08225051603083476, dphi_k_sw: -0.2326694190438798, bias: 0.12422465352785204}
      stance_ankle: {phi_a_st: -3.0266958560437693, dphi_a_st: -0.17924730233729058, bias: -0.46998686114014226}
      swing_ankle: {phi_a_sw: -0.1318572669993144, dphi_a_sw: -0.1018790070207221, bias: 0.06405504656410951}
    init:
      upper_body: {phi_b: 0.0018377645965125394, dphi_b: -0.6027847655888439, bias: 0.1328158568844872}
      inter_leg: {phi_il: 0.2830008525923449, dphi_il: 0.16253317637071416, bias: 0.21317504456861666}
      stance_knee: {phi_k_st: -0.06940516929102873, dphi_k_st: 0.5000507048741235, bias: 0.2255204556211909}
      swing_knee: {phi_k_sw: 0.3192114551519638, dphi_k_sw: -0.017718547393590005, bias: -0.21410622603198134}
      stance_ankle: {phi_a_st: 0.7705966800670215, dphi_a_st: -0.3277170229199582, bias: 0.07767006733081853}
      swing_ankle: {phi_a_sw: 0.05121613853970157, dphi_a_sw: -0.110703153550722, bias: 0.10085989115951907}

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
    t_init: 0.6576584707481415
    learning_rates: {upper_body: 0.1541129015285474, inter_leg: 0.07957050157083893, stance_knee: 0.16769859065083695, swing_knee: 0.001746546058480649, stance_ankle: 0.5049632509535981, swing_ankle: 0.25514024802715063}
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
      upper_body: {phi_b: 1.325901427186517, dphi_b: 1.8973488996069696, bias: 0.8459154192837687}
      inter_leg: {phi_il: -2.1494972199925266, dphi_il: -0.8884108411368529, bias: 1.0972538838303778}
      stance_knee: {phi_k_st: -2.1624906591624993, dphi_k_st: -2.5504200569637567, bias: 2.172731818546765}
      swing_knee: {phi_k_sw: -0.11258818311775702, dphi_k_sw: -0.24583878166266357, bias: 0.10938157729946073}
      stance_ankle: {phi_a_st: -3.008345374002399, dphi_a_st: -0.20584065655636546, bias: -0.488941175792722}
      swing_ankle: {phi_a_sw: -0.17042902063582635, dphi_a_sw: -0.08433385939588954, bias: 0.05329159882441327}
    init:
      upper_body: {phi_b: -0.06613178105829684, dphi_b: -0.55736738885923, bias: 0.12014299457270322}
      inter_leg: {phi_il: 0.2593405400877604, dphi_il: 0.02679351702472804, bias: 0.17418080591215096}
      stance_knee: {phi_k_st: -0.006763882945938519, dphi_k_st: 0.49149908212727206, bias: 0.21255656913266233}
      swing_knee: {phi_k_sw: 0.32224432325113084, dphi_k_sw: -0.0813571229150367, bias: -0.23342563620262125}
      stance_ankle: {phi_a_st: 0.7627045892070057, dphi_a_st: -0.35702581148361034, bias: 0.11552848641372504}
      swing_ankle: {phi_a_sw: 0.04650130855629783, dphi_a_sw: -0.14053668549089135, bias: 0.0874690523097911}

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
    t_init: 0.5226050095453683
    learning_rates: {upper_body: 0.2625774103717835, inter_leg: 0.03661333551130387, stance_knee: 0.23241200452813177, swing_knee: 0.17735240839961847, stance_ankle: 0.2680670668678876, swing_ankle: 0.12757568204588438}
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
      upper_body: {phi_b: 1.338284632665466, dphi_b: 1.9435557491822457, bias: 0.8400372171263888}
      inter_leg: {phi_il: -2.1390551148061125, dphi_il: -0.9825160695689291, bias: 1.0816245093059873}
      stance_knee: {phi_k_st: -2.1271911739460596, dphi_k_st: -2.5692846860856857, bias: 2.1653549241779375}
      swing_knee: {phi_k_sw: -0.06649778125531945, dphi_k_sw: -0.2432265409738747, bias: 0.10247260444575494}
      stance_ankle: {phi_a_st: -3.087793081665794, dphi_a_st: -0.1619090647853878, bias: -0.455592092314434}
      swing_ankle: {phi_a_sw: -0.1519249836856857, dphi_a_sw: -0.10235651531557896, bias: 0.05413269323761557}
    init:
      upper_body: {phi_b: -0.07317539675754503, dphi_b: -0.5561076501157458, bias: 0.12175606445114584}
      inter_leg: {phi_il: 0.25798341435716315, dphi_il: 0.0009959013622357678, bias: 0.16485267548094368}
      stance_knee: {phi_k_st: -0.02251119351328674, dphi_k_st: 0.5951983980598238, bias: 0.18029002967396243}
      swing_knee: {phi_k_sw: 0.2310423694811857, dphi_k_sw: -0.08233019480143915, bias: -0.24562950525983948}
      stance_ankle: {phi_a_st: 0.8637677038036558, dphi_a_st: -0.3518985720097666, bias: 0.04431823727846297}
      swing_ankle: {phi_a_sw: 0.020930037864063136, dphi_a_sw: -0.13633005817558913, bias: 0.0948062483774847}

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
    t_init: 0.5801476693842824
    learning_rates: {upper_body: 0.03832183594992566, inter_leg: 0.024604323393536645, stance_knee: 0.04591799796340462, swing_knee: 0.10342919907755298, stance_ankle: 0.5452110763633656, swing_ankle: 0.24748367352251507}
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
      upper_body: {phi_b: 1.3348839549665905, dphi_b: 1.9301873476568596, bias: 0.8783008113888414}
      inter_leg: {phi_il: -2.129935072431886, dphi_il: -0.9801158976875526, bias: 1.0760620470208484}
      stance_knee: {phi_k_st: -2.150962239832035, dphi_k_st: -2.551902564167682, bias: 2.1579995343993543}
      swing_knee: {phi_k_sw: -0.0706755272462105, dphi_k_sw: -0.24631241953924554, bias: 0.08789825023620876}
      stance_ankle: {phi_a_st: -3.1301629323246685, dphi_a_st: -0.19439059192145697, bias: -0.5773745951005145}
      swing_ankle: {phi_a_sw: -0.12300275318654741, dphi_a_sw: -0.09988429510719946, bias: 0.07068399678674489}
    init:
      upper_body: {phi_b: -0.055056069293810656, dphi_b: -0.5542008959582996, bias: 0.05097395283235591}
      inter_leg: {phi_il: 0.2657781666656202, dphi_il: -0.015606477190034522, bias: 0.1716257330639103}
      stance_knee: {phi_k_st: -0.013301253521537361, dphi_k_st: 0.506524634599089, bias: 0.2148587382976668}
      swing_knee: {phi_k_sw: 0.2241783666837705, dphi_k_sw: -0.07441327177008579, bias: -0.1755240930596914}
      stance_ankle: {phi_a_st: 0.8672422040554351, dphi_a_st: -0.3646584335883028, bias: 0.06750694582678422}
      swing_ankle: {phi_a_sw: 0.10301427456156613, dphi_a_sw: -0.13698105402126792, bias: 0.09660165772488036}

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
    t_init: 0.7509034520385433
    learning_rates: {upper_body: 0.184020232547021, inter_leg: 0.12141571327334422, stance_knee: 0.34186279982631673, swing_knee: 0.1742162541310981, stance_ankle: 0.14342332304822047, swing_ankle: 0.0680352979932422}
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
      upper_body: {phi_b: 1.338979690581727, dphi_b: 1.9470438833202397, bias: 0.8796666200706379}
      inter_leg: {phi_il: -2.1247372866441934, dphi_il: -0.9254231449798999, bias: 1.060915791123487}
      stance_knee: {phi_k_st: -2.105449985985477, dphi_k_st: -2.6048400927660174, bias: 2.1353294104504146}
      swing_knee: {phi_k_sw: -0.06692520016136698, dphi_k_sw: -0.2550467632655177, bias: 0.08829271929351}
      stance_ankle: {phi_a_st: -3.0831692151464187, dphi_a_st: -0.17875944805296046, bias: -0.6046746287566681}
      swing_ankle: {phi_a_sw: -0.08229204905804842, dphi_a_sw: -0.056344925265573824, bias: 0.039607141555337275}
    init:
      upper_body: {phi_b: -0.07298934637434162, dphi_b: -0.5415202103861119, bias: 0.0640198511915381}
      inter_leg: {phi_il: 0.25150388088544195, dphi_il: 0.14171504375225205, bias: 0.18273684587148276}
      stance_knee: {phi_k_st: -0.04438054178159137, dphi_k_st: 0.5688700020852547, bias: 0.18852165133321191}
      swing_knee: {phi_k_sw: 0.23481112345310745, dphi_k_sw: -0.07480814503330252, bias: -0.21455769586227594}
      stance_ankle: {phi_a_st: 0.8720051976010474, dphi_a_st: -0.36436145285397425, bias: 0.09960316651861544}
      swing_ankle: {phi_a_sw: 0.04725808702830081, dphi_a_sw: -0.2985962063431246, bias: 0.09605760211315227}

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
    t_init: 0.6841452619913779
    learning_rates: {upper_body: 0.184020232547021, inter_leg: 0.1845774244309607, stance_knee: 0.34186279982631673, swing_knee: 0.024651050287326413, stance_ankle: 0.14342332304822047, swing_ankle: 0.1970035198905929}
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
      upper_body: {phi_b: 1.338979690581727, dphi_b: 1.9182010778036547, bias: 0.8875137353430677}
      inter_leg: {phi_il: -2.1247372866441934, dphi_il: -0.9254231449798999, bias: 1.0624942727601878}
      stance_knee: {phi_k_st: -2.1021144489836296, dphi_k_st: -2.5717150326718072, bias: 2.1353294104504146}
      swing_knee: {phi_k_sw: -0.06692520016136698, dphi_k_sw: -0.26443147633175706, bias: 0.08829271929351}
      stance_ankle: {phi_a_st: -3.0831692151464187, dphi_a_st: -0.16454553535187844, bias: -0.6046746287566681}
      swing_ankle: {phi_a_sw: -0.08229204905804842, dphi_a_sw: -0.056344925265573824, bias: 0.039607141555337275}
    init:
      upper_body: {phi_b: -0.07298934637434162, dphi_b: -0.5393522886756461, bias: 0.03495024414541362}
      inter_leg: {phi_il: 0.25150388088544195, dphi_il: 0.14171504375225205, bias: 0.1653803813483139}
      stance_knee: {phi_k_st: -0.03810982628789272, dphi_k_st: 0.6036132732503156, bias: 0.18852165133321191}
      swing_knee: {phi_k_sw: 0.23481112345310745, dphi_k_sw: -0.09388061441953573, bias: -0.21455769586227594}
      stance_ankle: {phi_a_st: 0.8720051976010474, dphi_a_st: -0.3277094726239025, bias: 0.09960316651861544}
      swing_ankle: {phi_a_sw: 0.04725808702830081, dphi_a_sw: -0.2985962063431246, bias: 0.09605760211315227}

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
    t_init: 0.5915616100879248
    learning_rates: {upper_body: 0.184020232547021, inter_leg: 0.1845774244309607, stance_knee: 0.34186279982631673, swing_knee: 0.1297931351093299, stance_ankle: 0.23005821377554794, swing_ankle: 0.1970035198905929}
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
      upper_body: {phi_b: 1.338979690581727, dphi_b: 1.9182010778036547, bias: 0.8875137353430677}
      inter_leg: {phi_il: -2.1306121388665726, dphi_il: -0.9254231449798999, bias: 1.0624942727601878}
      stance_knee: {phi_k_st: -2.1021144489836296, dphi_k_st: -2.5717150326718072, bias: 2.131124076571786}
      swing_knee: {phi_k_sw: -0.07430001077050419, dphi_k_sw: -0.26443147633175706, bias: 0.09818138375873275}
      stance_ankle: {phi_a_st: -3.1417767753728887, dphi_a_st: -0.16454553535187844, bias: -0.6046746287566681}
      swing_ankle: {phi_a_sw: -0.08229204905804842, dphi_a_sw: -0.056344925265573824, bias: 0.039607141555337275}
    init:
      upper_body: {phi_b: -0.07298934637434162, dphi_b: -0.5393522886756461, bias: 0.03495024414541362}
      inter_leg: {phi_il: 0.25669665322029644, dphi_il: 0.14171504375225205, bias: 0.1653803813483139}
      stance_knee: {phi_k_st: -0.03810982628789272, dphi_k_st: 0.6036132732503156, bias: 0.19445053109097102}
      swing_knee: {phi_k_sw: 0.2260017316909024, dphi_k_sw: -0.09388061441953573, bias: -0.19875452390055523}
      stance_ankle: {phi_a_st: 0.9101679147104152, dphi_a_st: -0.3277094726239025, bias: 0.09960316651861544}
      swing_ankle: {phi_a_sw: 0.04725808702830081, dphi_a_sw: -0.2985962063431246, bias: 0.09605760211315227}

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
    t_init: 0.686486866011892
    learning_rates: {upper_body: 0.04962748989069795, inter_leg: 0.09712159842526497, stance_knee: 0.07512059619834345, swing_knee: 0.3749420867577431, stance_ankle: 0.539352564912107, swing_ankle: 0.3581051856822132}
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
      upper_body: {phi_b: 1.3114109956052225, dphi_b: 1.9260393350111054, bias: 0.8561866623913835}
      inter_leg: {phi_il: -2.146360573100299, dphi_il: -0.839851414950371, bias: 1.0826596924987557}
      stance_knee: {phi_k_st: -2.1337398274901194, dphi_k_st: -2.6459275985479245, bias: 2.1676531994737287}
      swing_knee: {phi_k_sw: -0.12329424092942462, dphi_k_sw: -0.26395585854686315, bias: 0.0927546017533882}
      stance_ankle: {phi_a_st: -3.0190572071647157, dphi_a_st: -0.21672428699303412, bias: -0.4685934137416225}
      swing_ankle: {phi_a_sw: -0.0851927304212463, dphi_a_sw: -0.09350535334085308, bias: 0.03686155442101678}
    init:
      upper_body: {phi_b: -0.10144283987217402, dphi_b: -0.5647330619477262, bias: 0.09899281695279114}
      inter_leg: {phi_il: 0.24718903405499631, dphi_il: -0.008393594626013462, bias: 0.14685204562651694}
      stance_knee: {phi_k_st: -0.05432782067925269, dphi_k_st: 0.5039941293259783, bias: 0.19008719058109014}
      swing_knee: {phi_k_sw: 0.31347490959960933, dphi_k_sw: -0.017823144936421842, bias: -0.21360779270488445}
      stance_ankle: {phi_a_st: 0.886314140989276, dphi_a_st: -0.36106720412554244, bias: 0.13537759912916297}
      swing_ankle: {phi_a_sw: 0.1309764646801402, dphi_a_sw: -0.16282556321555966, bias: 0.0567563782540049}

