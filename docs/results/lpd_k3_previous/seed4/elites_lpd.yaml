# tournament candidates: the best of each of the stage's last generations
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
    t_init: 0.7267392916905384
    learning_rates: {upper_body: 0.04916280640192169, inter_leg: 0.12092841000752703, stance_knee: 0.2761433891523859, swing_knee: 0.001975171631697456, stance_ankle: 0.22793470953061706, swing_ankle: 0.23648923084442955}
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
      upper_body: {phi_b: 1.3251813436472624, dphi_b: 1.40326646554788, bias: 0.7598024747168778}
      inter_leg: {phi_il: -1.7073810773999971, dphi_il: -0.809433830232375, bias: 0.9184113951302126}
      stance_knee: {phi_k_st: -2.7727255241253608, dphi_k_st: -2.078480678414214, bias: 2.8549810099902544}
      swing_knee: {phi_k_sw: -0.012729253318882014, dphi_k_sw: -0.24773906147186767, bias: 0.0752645421473606}
      stance_ankle: {phi_a_st: -2.9024192928036494, dphi_a_st: -0.020322203320105387, bias: -0.39925898371161983}
      swing_ankle: {phi_a_sw: -0.33621797590564567, dphi_a_sw: -0.09319815465726648, bias: 0.03287186283297789}
    init:
      upper_body: {phi_b: 0.06819367680018518, dphi_b: 0.14761456304582507, bias: 0.1407397758728163}
      inter_leg: {phi_il: 0.07549321900741043, dphi_il: -0.5279263862422409, bias: -0.24456292897242818}
      stance_knee: {phi_k_st: 0.22347462441764315, dphi_k_st: 0.23698174122584556, bias: 0.24128478768352943}
      swing_knee: {phi_k_sw: -0.0891996039555017, dphi_k_sw: -0.15676067243575748, bias: -0.14117996134723687}
      stance_ankle: {phi_a_st: -0.16024141988103016, dphi_a_st: -0.527997862707707, bias: 0.7952125157783374}
      swing_ankle: {phi_a_sw: 0.08121451974703393, dphi_a_sw: 0.1115852783659334, bias: 0.271103453486157}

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
    t_init: 0.6609585465984218
    learning_rates: {upper_body: 0.054885693832549445, inter_leg: 0.10397472629501746, stance_knee: 0.08129209569024393, swing_knee: 0.07108260178879743, stance_ankle: 0.06958604516856559, swing_ankle: 0.2527824819299987}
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
      upper_body: {phi_b: 1.2841046406912955, dphi_b: 1.3744083330301218, bias: 0.7416560554897957}
      inter_leg: {phi_il: -1.6937622893461728, dphi_il: -0.7784299799515995, bias: 0.9119797011527127}
      stance_knee: {phi_k_st: -2.8183526115869224, dphi_k_st: -2.094707133712898, bias: 2.8746644051946557}
      swing_knee: {phi_k_sw: -0.014619239024744622, dphi_k_sw: -0.24652813428409967, bias: 0.0711236085514932}
      stance_ankle: {phi_a_st: -2.9040789570112575, dphi_a_st: -0.013771716460701543, bias: -0.42201682178894806}
      swing_ankle: {phi_a_sw: -0.25207437595692944, dphi_a_sw: -0.047567522883306915, bias: 0.04046056925469024}
    init:
      upper_body: {phi_b: 0.0750471182025988, dphi_b: 0.09336036393122957, bias: 0.14892979132118334}
      inter_leg: {phi_il: 0.0787757038971778, dphi_il: -0.5232514606356591, bias: -0.2405846195026779}
      stance_knee: {phi_k_st: 0.1975332611527356, dphi_k_st: 0.3077722789147052, bias: 0.18951151394276974}
      swing_knee: {phi_k_sw: -0.08940914951425487, dphi_k_sw: -0.15694490703692598, bias: -0.12419146817311098}
      stance_ankle: {phi_a_st: -0.17614046469620243, dphi_a_st: -0.5130056851630252, bias: 0.8070466841398577}
      swing_ankle: {phi_a_sw: 0.10562097799184081, dphi_a_sw: 0.1315579695825096, bias: 0.2027798450128913}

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
    t_init: 0.6609585465984218
    learning_rates: {upper_body: 0.054885693832549445, inter_leg: 0.10397472629501746, stance_knee: 0.08129209569024393, swing_knee: 0.07108260178879743, stance_ankle: 0.06958604516856559, swing_ankle: 0.2527824819299987}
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
      upper_body: {phi_b: 1.2841046406912955, dphi_b: 1.3744083330301218, bias: 0.7416560554897957}
      inter_leg: {phi_il: -1.6937622893461728, dphi_il: -0.7784299799515995, bias: 0.9119797011527127}
      stance_knee: {phi_k_st: -2.8183526115869224, dphi_k_st: -2.094707133712898, bias: 2.8746644051946557}
      swing_knee: {phi_k_sw: -0.014619239024744622, dphi_k_sw: -0.24652813428409967, bias: 0.0711236085514932}
      stance_ankle: {phi_a_st: -2.9040789570112575, dphi_a_st: -0.013771716460701543, bias: -0.42201682178894806}
      swing_ankle: {phi_a_sw: -0.25207437595692944, dphi_a_sw: -0.047567522883306915, bias: 0.04046056925469024}
    init:
      upper_body: {phi_b: 0.0750471182025988, dphi_b: 0.09336036393122957, bias: 0.14892979132118334}
      inter_leg: {phi_il: 0.0787757038971778, dphi_il: -0.5232514606356591, bias: -0.2405846195026779}
      stance_knee: {phi_k_st: 0.1975332611527356, dphi_k_st: 0.3077722789147052, bias: 0.18951151394276974}
      swing_knee: {phi_k_sw: -0.08940914951425487, dphi_k_sw: -0.15694490703692598, bias: -0.12419146817311098}
      stance_ankle: {phi_a_st: -0.17614046469620243, dphi_a_st: -0.5130056851630252, bias: 0.8070466841398577}
      swing_ankle: {phi_a_sw: 0.10562097799184081, dphi_a_sw: 0.1315579695825096, bias: 0.2027798450128913}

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
    t_init: 0.6629276420932799
    learning_rates: {upper_body: 0.010681888414102055, inter_leg: 0.12433948187032962, stance_knee: 0.349377668429742, swing_knee: 0.18518613376847168, stance_ankle: 0.03820089460152486, swing_ankle: 0.32399795229952466}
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
      upper_body: {phi_b: 1.283238143116216, dphi_b: 1.3717257878338627, bias: 0.7424598751060278}
      inter_leg: {phi_il: -1.7051958196655712, dphi_il: -0.8150716905859846, bias: 0.9340502883767093}
      stance_knee: {phi_k_st: -2.784144421809172, dphi_k_st: -2.1349263915750525, bias: 2.855456894408508}
      swing_knee: {phi_k_sw: -0.05037489411156001, dphi_k_sw: -0.24031891502091207, bias: 0.06572830493648008}
      stance_ankle: {phi_a_st: -2.9171318210428723, dphi_a_st: -0.019350036378664927, bias: -0.45695787245568564}
      swing_ankle: {phi_a_sw: -0.22566922091428723, dphi_a_sw: -0.07489558240770489, bias: 0.04805884413634068}
    init:
      upper_body: {phi_b: 0.07426848640483952, dphi_b: 0.18561343488593243, bias: 0.15029941528846558}
      inter_leg: {phi_il: 0.06435689873392908, dphi_il: -0.516195237975766, bias: -0.2578286394022623}
      stance_knee: {phi_k_st: 0.19208063914867352, dphi_k_st: 0.24522247188858987, bias: 0.1861108157700845}
      swing_knee: {phi_k_sw: -0.04807577519038763, dphi_k_sw: -0.14385340210740158, bias: -0.13812545399510906}
      stance_ankle: {phi_a_st: -0.15762147589410835, dphi_a_st: -0.5435540457977873, bias: 0.7926569765719911}
      swing_ankle: {phi_a_sw: 0.04830751487051686, dphi_a_sw: 0.09204547924349829, bias: 0.24936841567640053}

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
    t_init: 0.6172731956509203
    learning_rates: {upper_body: 0.07419216116501788, inter_leg: 0.027542793536820882, stance_knee: 0.24564917339915734, swing_knee: 0.16049322443415243, stance_ankle: 0.06596657769479955, swing_ankle: 0.24020477072427715}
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
      upper_body: {phi_b: 1.3344872263050218, dphi_b: 1.394218573126796, bias: 0.7592635661781038}
      inter_leg: {phi_il: -1.6984000811820412, dphi_il: -0.8270158167991982, bias: 0.9308531137639274}
      stance_knee: {phi_k_st: -2.822270229119305, dphi_k_st: -2.04588910337741, bias: 2.8612905423278283}
      swing_knee: {phi_k_sw: -0.011489917358158814, dphi_k_sw: -0.24718201322101258, bias: 0.06820956740962188}
      stance_ankle: {phi_a_st: -2.9028566789582353, dphi_a_st: -0.024139694143630222, bias: -0.39780891559369325}
      swing_ankle: {phi_a_sw: -0.26103410728298126, dphi_a_sw: -0.05639438857574434, bias: 0.027057986287591325}
    init:
      upper_body: {phi_b: 0.0803003965318219, dphi_b: 0.09705199048832494, bias: 0.14235327282475393}
      inter_leg: {phi_il: 0.05862646729298169, dphi_il: -0.5341290979745916, bias: -0.22192146604097257}
      stance_knee: {phi_k_st: 0.2240849815610147, dphi_k_st: 0.2971353661379831, bias: 0.20468202047947437}
      swing_knee: {phi_k_sw: -0.10053526823811887, dphi_k_sw: -0.11778192140616767, bias: -0.15747305721321114}
      stance_ankle: {phi_a_st: -0.18009405987024144, dphi_a_st: -0.574471468694019, bias: 0.8067263407266838}
      swing_ankle: {phi_a_sw: 0.11347943130096164, dphi_a_sw: 0.055809496136019925, bias: 0.2712163261666725}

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
    t_init: 0.6734574115289985
    learning_rates: {upper_body: 0.10285785880135563, inter_leg: 0.16075638149997096, stance_knee: 0.15339768254402691, swing_knee: 0.0011791217672176835, stance_ankle: 0.14503979017217639, swing_ankle: 0.0836422789257777}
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
      upper_body: {phi_b: 1.277777514700323, dphi_b: 1.3810904655169132, bias: 0.7284441742817718}
      inter_leg: {phi_il: -1.6858153278061103, dphi_il: -0.824856540213499, bias: 0.9301012762162395}
      stance_knee: {phi_k_st: -2.8193228683634346, dphi_k_st: -2.033218157726206, bias: 2.9025749486192303}
      swing_knee: {phi_k_sw: -0.016598728501597892, dphi_k_sw: -0.24783031723450927, bias: 0.061888764327262605}
      stance_ankle: {phi_a_st: -2.8989905084309036, dphi_a_st: -0.02267250531273224, bias: -0.43781558595740866}
      swing_ankle: {phi_a_sw: -0.23940575405120088, dphi_a_sw: -0.03318224939247026, bias: 0.0569909407436984}
    init:
      upper_body: {phi_b: 0.09025768325865963, dphi_b: 0.10072689992856088, bias: 0.1412091126148873}
      inter_leg: {phi_il: 0.07038703064429212, dphi_il: -0.49246784348322376, bias: -0.28045065783313794}
      stance_knee: {phi_k_st: 0.24617592284327525, dphi_k_st: 0.30460726226702967, bias: 0.18122403673341891}
      swing_knee: {phi_k_sw: -0.08789278437274345, dphi_k_sw: -0.12587381216137772, bias: -0.13852881226944103}
      stance_ankle: {phi_a_st: -0.1613259608203523, dphi_a_st: -0.5609607518129168, bias: 0.8353260729049365}
      swing_ankle: {phi_a_sw: 0.0537424977383842, dphi_a_sw: 0.055157198778688105, bias: 0.24639360011219252}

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
    t_init: 0.5778915146536749
    learning_rates: {upper_body: 0.15764151145861371, inter_leg: 0.3297339023770406, stance_knee: 0.21828100689694768, swing_knee: 0.041604269611963826, stance_ankle: 0.044017167111905425, swing_ankle: 0.4826987511807114}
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
      upper_body: {phi_b: 1.3227286001509602, dphi_b: 1.3718248490050784, bias: 0.7523274447917216}
      inter_leg: {phi_il: -1.704485412441712, dphi_il: -0.7939529776069829, bias: 0.8803542089756919}
      stance_knee: {phi_k_st: -2.7981444270575473, dphi_k_st: -2.0237042515437866, bias: 2.8997845898045873}
      swing_knee: {phi_k_sw: 0.00421720324629413, dphi_k_sw: -0.24976803622893973, bias: 0.06689665503100575}
      stance_ankle: {phi_a_st: -2.9023914530978647, dphi_a_st: -0.018972591608995774, bias: -0.4720172712849611}
      swing_ankle: {phi_a_sw: -0.2502130035158499, dphi_a_sw: -0.05562027712359706, bias: 0.03128661216910836}
    init:
      upper_body: {phi_b: 0.09735721749082578, dphi_b: 0.06574185242209277, bias: 0.1507814862038104}
      inter_leg: {phi_il: 0.049377351236357406, dphi_il: -0.5742727539220254, bias: -0.21808387917258237}
      stance_knee: {phi_k_st: 0.21700597999478227, dphi_k_st: 0.29053966641232626, bias: 0.1808322893774711}
      swing_knee: {phi_k_sw: -0.09738869999484605, dphi_k_sw: -0.1594108512954139, bias: -0.1554740913674536}
      stance_ankle: {phi_a_st: -0.18117938511147164, dphi_a_st: -0.5259223243216002, bias: 0.8020302965695231}
      swing_ankle: {phi_a_sw: 0.13000053570443534, dphi_a_sw: 0.17234692273169164, bias: 0.264681977820126}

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
    t_init: 0.6347460194473848
    learning_rates: {upper_body: 0.06946645918599739, inter_leg: 0.04382782846482723, stance_knee: 0.15983696380498244, swing_knee: 0.0855787017896846, stance_ankle: 0.14216833532153972, swing_ankle: 0.01645783124409536}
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
      upper_body: {phi_b: 1.2781228117804682, dphi_b: 1.3845366686553413, bias: 0.7261282399026742}
      inter_leg: {phi_il: -1.6935056577065222, dphi_il: -0.8278584503386894, bias: 0.9324810273050514}
      stance_knee: {phi_k_st: -2.811496080363985, dphi_k_st: -2.0335131613249, bias: 2.9074366096662576}
      swing_knee: {phi_k_sw: -0.007801029968083163, dphi_k_sw: -0.25163144520050756, bias: 0.06204325033488833}
      stance_ankle: {phi_a_st: -2.909576625307426, dphi_a_st: -0.021943807775252972, bias: -0.43335589495046717}
      swing_ankle: {phi_a_sw: -0.24065612825932126, dphi_a_sw: -0.08817175602207479, bias: 0.057276341473425536}
    init:
      upper_body: {phi_b: 0.08878361635539181, dphi_b: 0.10365913995195539, bias: 0.13756697228366122}
      inter_leg: {phi_il: 0.03082926989602007, dphi_il: -0.4932248325778648, bias: -0.292846389906915}
      stance_knee: {phi_k_st: 0.25486166767988666, dphi_k_st: 0.3085766089262687, bias: 0.1773232623055378}
      swing_knee: {phi_k_sw: -0.0861926227513727, dphi_k_sw: -0.12775871174087725, bias: -0.13986748176945626}
      stance_ankle: {phi_a_st: -0.16723007461829678, dphi_a_st: -0.5599229153545078, bias: 0.8189831058489871}
      swing_ankle: {phi_a_sw: 0.054608021238472575, dphi_a_sw: 0.06004595876442936, bias: 0.24490799477991068}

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
    t_init: 0.6341499177148202
    learning_rates: {upper_body: 0.1176860304459088, inter_leg: 0.10728064811982094, stance_knee: 0.011762042797728856, swing_knee: 0.004336495433372743, stance_ankle: 0.30606086014165246, swing_ankle: 0.4051218322598519}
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
      upper_body: {phi_b: 1.3051017428445786, dphi_b: 1.4140872607320165, bias: 0.7350533661557388}
      inter_leg: {phi_il: -1.6990072460605707, dphi_il: -0.8233232084105584, bias: 0.9279738062543716}
      stance_knee: {phi_k_st: -2.815992484671549, dphi_k_st: -2.127287845083302, bias: 2.865627159535562}
      swing_knee: {phi_k_sw: -0.039996680606258314, dphi_k_sw: -0.2456553811008466, bias: 0.05998745397855668}
      stance_ankle: {phi_a_st: -2.9079744979032554, dphi_a_st: -0.003908425713692552, bias: -0.4948436729786728}
      swing_ankle: {phi_a_sw: -0.26154848859235447, dphi_a_sw: -0.03941475864917511, bias: 0.06347844054201819}
    init:
      upper_body: {phi_b: 0.07772074230643809, dphi_b: 0.10297451187512863, bias: 0.14985038549805227}
      inter_leg: {phi_il: 0.09296721628353327, dphi_il: -0.5383205537508975, bias: -0.24969717590399473}
      stance_knee: {phi_k_st: 0.22614066420096243, dphi_k_st: 0.24326511271185006, bias: 0.19887414314094468}
      swing_knee: {phi_k_sw: -0.05376844247998675, dphi_k_sw: -0.14734589276928484, bias: -0.1259677686015489}
      stance_ankle: {phi_a_st: -0.16782333327925136, dphi_a_st: -0.5680552107402016, bias: 0.8210654915108672}
      swing_ankle: {phi_a_sw: 0.024649553348534164, dphi_a_sw: -0.0003592602700981662, bias: 0.22714776973204792}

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
    t_init: 0.7134152544378471
    learning_rates: {upper_body: 0.2434388942663058, inter_leg: 0.11452197617238842, stance_knee: 0.04498983589511482, swing_knee: 0.03812244119589944, stance_ankle: 0.16079455351640082, swing_ankle: 0.06057700498301236}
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
      upper_body: {phi_b: 1.2616107776235341, dphi_b: 1.4256672567612139, bias: 0.7136813196657429}
      inter_leg: {phi_il: -1.68867311599477, dphi_il: -0.8249050308195126, bias: 0.9297351438314068}
      stance_knee: {phi_k_st: -2.830684280480257, dphi_k_st: -2.05990600599351, bias: 2.8846612777161673}
      swing_knee: {phi_k_sw: -0.043412129765016245, dphi_k_sw: -0.24886615687243704, bias: 0.06178733896914192}
      stance_ankle: {phi_a_st: -2.906028453952482, dphi_a_st: -0.009557693712719296, bias: -0.47462466573501044}
      swing_ankle: {phi_a_sw: -0.23583865202534116, dphi_a_sw: -0.08501787930546524, bias: 0.027167295302786252}
    init:
      upper_body: {phi_b: 0.06113493425444086, dphi_b: 0.08704093871459247, bias: 0.1266445603798477}
      inter_leg: {phi_il: 0.0580172069801744, dphi_il: -0.5646046093498277, bias: -0.28814728056194994}
      stance_knee: {phi_k_st: 0.21236939304512067, dphi_k_st: 0.31970659847177746, bias: 0.17867971987711742}
      swing_knee: {phi_k_sw: -0.0540486167048005, dphi_k_sw: -0.15367419202593563, bias: -0.14075106061580422}
      stance_ankle: {phi_a_st: -0.17113862231798246, dphi_a_st: -0.5639375443461011, bias: 0.7888660644200375}
      swing_ankle: {phi_a_sw: 0.04938873987676363, dphi_a_sw: 0.057584482737151776, bias: 0.2595955669956829}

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
    t_init: 0.7293899637394213
    learning_rates: {upper_body: 0.25454617582652594, inter_leg: 0.07316768051635122, stance_knee: 0.09122183535951434, swing_knee: 0.03576616650075359, stance_ankle: 0.15641664352701876, swing_ankle: 0.009489199860987695}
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
      upper_body: {phi_b: 1.2580638330199234, dphi_b: 1.4199530698202467, bias: 0.7310131570128869}
      inter_leg: {phi_il: -1.676303905117882, dphi_il: -0.8296893996394207, bias: 0.9308241908432645}
      stance_knee: {phi_k_st: -2.8365346146513017, dphi_k_st: -2.052301164128108, bias: 2.8772003087276103}
      swing_knee: {phi_k_sw: -0.047850565653368274, dphi_k_sw: -0.2500747585670883, bias: 0.061663748025971105}
      stance_ankle: {phi_a_st: -2.895266780757765, dphi_a_st: -0.012364323837330998, bias: -0.4763304863798199}
      swing_ankle: {phi_a_sw: -0.24305667597712546, dphi_a_sw: -0.08337411515817698, bias: 0.02915220784634459}
    init:
      upper_body: {phi_b: 0.05936740118254918, dphi_b: 0.09926634395108219, bias: 0.1513619069038332}
      inter_leg: {phi_il: 0.06652051428311034, dphi_il: -0.5498193437782627, bias: -0.28727677125402684}
      stance_knee: {phi_k_st: 0.21229817468301163, dphi_k_st: 0.31734103800482844, bias: 0.17681717076108086}
      swing_knee: {phi_k_sw: -0.053891709261743706, dphi_k_sw: -0.14502729253557406, bias: -0.1429044409904947}
      stance_ankle: {phi_a_st: -0.16855660530135247, dphi_a_st: -0.5541708065372927, bias: 0.799851133073247}
      swing_ankle: {phi_a_sw: 0.04786960087583835, dphi_a_sw: 0.06156963120509126, bias: 0.25940681598681165}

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
    t_init: 0.6267633442308
    learning_rates: {upper_body: 0.22443112079983932, inter_leg: 0.09311938062689074, stance_knee: 0.12268095199859391, swing_knee: 0.011656484013438724, stance_ankle: 0.12426125137223662, swing_ankle: 0.07219963005002876}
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
      upper_body: {phi_b: 1.2905144376606317, dphi_b: 1.4277132809602728, bias: 0.7176098055683674}
      inter_leg: {phi_il: -1.6853941974013293, dphi_il: -0.8324100227861649, bias: 0.9166283189315225}
      stance_knee: {phi_k_st: -2.8312204486672328, dphi_k_st: -2.1019772609042384, bias: 2.882755516388471}
      swing_knee: {phi_k_sw: -0.04869520591935567, dphi_k_sw: -0.24863775037427177, bias: 0.06292981410533742}
      stance_ankle: {phi_a_st: -2.893421732920249, dphi_a_st: -0.019428029277839463, bias: -0.48074931558710243}
      swing_ankle: {phi_a_sw: -0.289347929422533, dphi_a_sw: -0.08719386706310366, bias: 0.0667153532112269}
    init:
      upper_body: {phi_b: 0.0759704110593985, dphi_b: 0.09898306866219242, bias: 0.14290735111287994}
      inter_leg: {phi_il: 0.063968670656802, dphi_il: -0.5531856333038917, bias: -0.2862000348081394}
      stance_knee: {phi_k_st: 0.2501665073261772, dphi_k_st: 0.27373114443816643, bias: 0.17176674131675457}
      swing_knee: {phi_k_sw: -0.05388527888666821, dphi_k_sw: -0.14533674339084524, bias: -0.1446640045779694}
      stance_ankle: {phi_a_st: -0.16379481758966674, dphi_a_st: -0.555080714362835, bias: 0.7934995232025397}
      swing_ankle: {phi_a_sw: 0.0017773762977579466, dphi_a_sw: 0.06402489672985005, bias: 0.2630314985036685}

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
    t_init: 0.6267633442308
    learning_rates: {upper_body: 0.22443112079983932, inter_leg: 0.09311938062689074, stance_knee: 0.12268095199859391, swing_knee: 0.011656484013438724, stance_ankle: 0.12426125137223662, swing_ankle: 0.07219963005002876}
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
      upper_body: {phi_b: 1.2905144376606317, dphi_b: 1.4277132809602728, bias: 0.7176098055683674}
      inter_leg: {phi_il: -1.6853941974013293, dphi_il: -0.8324100227861649, bias: 0.9166283189315225}
      stance_knee: {phi_k_st: -2.8312204486672328, dphi_k_st: -2.1019772609042384, bias: 2.882755516388471}
      swing_knee: {phi_k_sw: -0.04869520591935567, dphi_k_sw: -0.24863775037427177, bias: 0.06292981410533742}
      stance_ankle: {phi_a_st: -2.893421732920249, dphi_a_st: -0.019428029277839463, bias: -0.48074931558710243}
      swing_ankle: {phi_a_sw: -0.289347929422533, dphi_a_sw: -0.08719386706310366, bias: 0.0667153532112269}
    init:
      upper_body: {phi_b: 0.0759704110593985, dphi_b: 0.09898306866219242, bias: 0.14290735111287994}
      inter_leg: {phi_il: 0.063968670656802, dphi_il: -0.5531856333038917, bias: -0.2862000348081394}
      stance_knee: {phi_k_st: 0.2501665073261772, dphi_k_st: 0.27373114443816643, bias: 0.17176674131675457}
      swing_knee: {phi_k_sw: -0.05388527888666821, dphi_k_sw: -0.14533674339084524, bias: -0.1446640045779694}
      stance_ankle: {phi_a_st: -0.16379481758966674, dphi_a_st: -0.555080714362835, bias: 0.7934995232025397}
      swing_ankle: {phi_a_sw: 0.0017773762977579466, dphi_a_sw: 0.06402489672985005, bias: 0.2630314985036685}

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
    t_init: 0.5971131528719001
    learning_rates: {upper_body: 0.07371206599519647, inter_leg: 0.017816717321047428, stance_knee: 0.13177070029444404, swing_knee: 0.0025960786071700104, stance_ankle: 0.20223511355126098, swing_ankle: 0.5126799232312299}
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
      upper_body: {phi_b: 1.2965600397648918, dphi_b: 1.3923749173704503, bias: 0.711193604577464}
      inter_leg: {phi_il: -1.6859778763294069, dphi_il: -0.8328995163194366, bias: 0.915818441632032}
      stance_knee: {phi_k_st: -2.819784652818672, dphi_k_st: -2.127221150798692, bias: 2.88783330900286}
      swing_knee: {phi_k_sw: -0.0486600162654157, dphi_k_sw: -0.24261041443564338, bias: 0.06302779232708555}
      stance_ankle: {phi_a_st: -2.888555465530425, dphi_a_st: -0.02250663362227458, bias: -0.4782250939534507}
      swing_ankle: {phi_a_sw: -0.25161214365308904, dphi_a_sw: -0.11832135654102045, bias: 0.03638513332239197}
    init:
      upper_body: {phi_b: 0.07786014839425291, dphi_b: 0.10178095765340256, bias: 0.1530859815724459}
      inter_leg: {phi_il: 0.06430409172172516, dphi_il: -0.5546019729315695, bias: -0.28560992411111835}
      stance_knee: {phi_k_st: 0.24972651867794474, dphi_k_st: 0.23821807718418453, bias: 0.1732704121991709}
      swing_knee: {phi_k_sw: -0.05408539084194901, dphi_k_sw: -0.13089999597066418, bias: -0.1449056414843154}
      stance_ankle: {phi_a_st: -0.18369344686958852, dphi_a_st: -0.5450383787159105, bias: 0.8240810133974338}
      swing_ankle: {phi_a_sw: 0.16993635237540852, dphi_a_sw: 0.013109890806356564, bias: 0.2503356567629139}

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
    t_init: 0.6772500013719942
    learning_rates: {upper_body: 0.11956532464205427, inter_leg: 0.1037865047725996, stance_knee: 0.0813687827509831, swing_knee: 0.28845300693282333, stance_ankle: 0.20518343494804636, swing_ankle: 0.047593329563259325}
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
      upper_body: {phi_b: 1.3104363225363742, dphi_b: 1.3851018704956115, bias: 0.7105486036811707}
      inter_leg: {phi_il: -1.7181850217667745, dphi_il: -0.8290118908803544, bias: 0.91295094084402}
      stance_knee: {phi_k_st: -2.841952552099883, dphi_k_st: -2.1358403179762346, bias: 2.88405108510482}
      swing_knee: {phi_k_sw: -0.024941425907795453, dphi_k_sw: -0.2765416817377003, bias: 0.044641753644523}
      stance_ankle: {phi_a_st: -2.887959130402362, dphi_a_st: -0.0063192714038116694, bias: -0.48489953723020207}
      swing_ankle: {phi_a_sw: -0.22131620005117172, dphi_a_sw: -0.09012592336391012, bias: 0.05755030877892958}
    init:
      upper_body: {phi_b: 0.10682964528331364, dphi_b: 0.10381057815986056, bias: 0.0976635086947796}
      inter_leg: {phi_il: 0.07690953106990996, dphi_il: -0.5326925823492511, bias: -0.29185196069558}
      stance_knee: {phi_k_st: 0.269142717635342, dphi_k_st: 0.2488865251541762, bias: 0.1622448567322115}
      swing_knee: {phi_k_sw: -0.1059824326975532, dphi_k_sw: -0.14273807286269827, bias: -0.15939811127281578}
      stance_ankle: {phi_a_st: -0.1862118590945166, dphi_a_st: -0.4866228531951999, bias: 0.8132961627136813}
      swing_ankle: {phi_a_sw: 0.08728112692983993, dphi_a_sw: 0.06777366108094836, bias: 0.24399033815098467}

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
    t_init: 0.641495915738666
    learning_rates: {upper_body: 0.17921514536141214, inter_leg: 0.04709016554171901, stance_knee: 0.0862075839191552, swing_knee: 0.0011969326497718578, stance_ankle: 0.09204777131560886, swing_ankle: 0.5241683170079282}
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
      upper_body: {phi_b: 1.2890994245810983, dphi_b: 1.4199901442736933, bias: 0.7081686086485613}
      inter_leg: {phi_il: -1.688497983965024, dphi_il: -0.8368002537100927, bias: 0.9286465522157916}
      stance_knee: {phi_k_st: -2.8133206014257612, dphi_k_st: -2.1315043180397772, bias: 2.884660078145637}
      swing_knee: {phi_k_sw: -0.04854962931525952, dphi_k_sw: -0.24254728602242798, bias: 0.0646576364794951}
      stance_ankle: {phi_a_st: -2.882694942490392, dphi_a_st: -0.02129847882194982, bias: -0.4703055077672503}
      swing_ankle: {phi_a_sw: -0.3248366773448225, dphi_a_sw: -0.1363251881583363, bias: 0.10675224810738757}
    init:
      upper_body: {phi_b: 0.0714431013228721, dphi_b: 0.10105528867491623, bias: 0.15013367759343654}
      inter_leg: {phi_il: 0.0629940848227833, dphi_il: -0.5531029567689526, bias: -0.283229527300997}
      stance_knee: {phi_k_st: 0.22555288712138793, dphi_k_st: 0.23909282851296215, bias: 0.17032599065635726}
      swing_knee: {phi_k_sw: -0.04852364520376927, dphi_k_sw: -0.13095737263157065, bias: -0.16720200013989414}
      stance_ankle: {phi_a_st: -0.18224721610160052, dphi_a_st: -0.547291990741645, bias: 0.821518309289001}
      swing_ankle: {phi_a_sw: -0.015214670486508628, dphi_a_sw: 0.010263896754527373, bias: 0.3079271737208244}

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
    t_init: 0.5630049942833149
    learning_rates: {upper_body: 0.0834104275107679, inter_leg: 0.07959570779523674, stance_knee: 0.13541134517005993, swing_knee: 0.002704613271438122, stance_ankle: 0.04467576545913189, swing_ankle: 0.03697191669972861}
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
      upper_body: {phi_b: 1.297481331452796, dphi_b: 1.393715496330925, bias: 0.7211202963338261}
      inter_leg: {phi_il: -1.70260285313166, dphi_il: -0.8310054473711475, bias: 0.9322411376103433}
      stance_knee: {phi_k_st: -2.8109166141936326, dphi_k_st: -2.1076125177612908, bias: 2.880394488384919}
      swing_knee: {phi_k_sw: -0.05118782361752411, dphi_k_sw: -0.2426767321058355, bias: 0.06144028334788324}
      stance_ankle: {phi_a_st: -2.897572050688018, dphi_a_st: -0.015086927234062672, bias: -0.4786291858798731}
      swing_ankle: {phi_a_sw: -0.24922888240558674, dphi_a_sw: -0.03962967512938241, bias: 0.061352865987965785}
    init:
      upper_body: {phi_b: 0.0782410886446384, dphi_b: 0.11086418559533694, bias: 0.15515712485798241}
      inter_leg: {phi_il: 0.02748469167580098, dphi_il: -0.5537396093320827, bias: -0.2885679322338842}
      stance_knee: {phi_k_st: 0.22362341097029032, dphi_k_st: 0.2587427854294462, bias: 0.1857787109749213}
      swing_knee: {phi_k_sw: -0.05260738515727717, dphi_k_sw: -0.13096556064121276, bias: -0.16772945620047966}
      stance_ankle: {phi_a_st: -0.17971632303585222, dphi_a_st: -0.5475355942703629, bias: 0.8146955181706902}
      swing_ankle: {phi_a_sw: 0.1695135778551217, dphi_a_sw: -7.187846308337107e-05, bias: 0.26244681230802797}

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
    t_init: 0.6692399407720132
    learning_rates: {upper_body: 0.06786295905769105, inter_leg: 0.19438038035651095, stance_knee: 0.05227735377981098, swing_knee: 0.1168039059419997, stance_ankle: 0.05465329355822415, swing_ankle: 0.01031772712353413}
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
      upper_body: {phi_b: 1.292284313017588, dphi_b: 1.3708962604259352, bias: 0.7244140013857399}
      inter_leg: {phi_il: -1.6747236464626722, dphi_il: -0.8249223158584094, bias: 0.918685974512679}
      stance_knee: {phi_k_st: -2.845134494391386, dphi_k_st: -2.1331183745045603, bias: 2.914941056582356}
      swing_knee: {phi_k_sw: -0.010323868275770118, dphi_k_sw: -0.23429684446665494, bias: 0.060249106238907925}
      stance_ankle: {phi_a_st: -2.890008215680245, dphi_a_st: -0.007926496039588855, bias: -0.4636044862066878}
      swing_ankle: {phi_a_sw: -0.2265017154158523, dphi_a_sw: -0.08437977151152527, bias: 0.03764767487666202}
    init:
      upper_body: {phi_b: 0.08995332888537669, dphi_b: 0.0920119925040042, bias: 0.12051198520481093}
      inter_leg: {phi_il: 0.017949974290637983, dphi_il: -0.5861752943930283, bias: -0.28464543271235637}
      stance_knee: {phi_k_st: 0.2078730793751056, dphi_k_st: 0.251689619869994, bias: 0.18161983248876937}
      swing_knee: {phi_k_sw: -0.09714843929951462, dphi_k_sw: -0.15779964916544487, bias: -0.169374889160531}
      stance_ankle: {phi_a_st: -0.17677478597443166, dphi_a_st: -0.4857659403004912, bias: 0.8090160625058611}
      swing_ankle: {phi_a_sw: 0.10491475210251378, dphi_a_sw: 0.053191244365674406, bias: 0.24930759708095723}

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
    t_init: 0.6210620195676074
    learning_rates: {upper_body: 0.03087229421030557, inter_leg: 0.1314991338389016, stance_knee: 0.0009505143472960734, swing_knee: 0.0825615315789664, stance_ankle: 0.32340562672881135, swing_ankle: 0.07139364476857424}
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
      upper_body: {phi_b: 1.2911265890796733, dphi_b: 1.4488274297251353, bias: 0.7223054423162459}
      inter_leg: {phi_il: -1.6932901116258798, dphi_il: -0.8183820996355057, bias: 0.9302148611210043}
      stance_knee: {phi_k_st: -2.842041535196831, dphi_k_st: -2.050607887886734, bias: 2.9157074573360635}
      swing_knee: {phi_k_sw: -0.009958507884986218, dphi_k_sw: -0.25200810806683493, bias: 0.061978171661823525}
      stance_ankle: {phi_a_st: -2.980191824747451, dphi_a_st: -0.009483405663937622, bias: -0.46784803021592136}
      swing_ankle: {phi_a_sw: -0.21409758815825655, dphi_a_sw: -0.06462003590322238, bias: 0.03268437463404451}
    init:
      upper_body: {phi_b: 0.053614085038389554, dphi_b: 0.10129150531587702, bias: 0.1284237785520043}
      inter_leg: {phi_il: 0.016934066949818638, dphi_il: -0.5448717648692204, bias: -0.28840307360172734}
      stance_knee: {phi_k_st: 0.21226677783281314, dphi_k_st: 0.3184485323717583, bias: 0.18736707786976384}
      swing_knee: {phi_k_sw: -0.08288183555478226, dphi_k_sw: -0.14598885851996368, bias: -0.16907544208225758}
      stance_ankle: {phi_a_st: -0.17089088556747223, dphi_a_st: -0.49467838286463206, bias: 0.8039349919861216}
      swing_ankle: {phi_a_sw: 0.10260082934610329, dphi_a_sw: 0.11656886296467289, bias: 0.26264088255609774}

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
    t_init: 0.5494871674672974
    learning_rates: {upper_body: 0.20739761255041125, inter_leg: 0.044257047375109305, stance_knee: 0.001472852784335264, swing_knee: 0.03813773996794701, stance_ankle: 0.28561167558977657, swing_ankle: 0.01595997613532615}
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
      upper_body: {phi_b: 1.2846398402066095, dphi_b: 1.3945167138629468, bias: 0.7266395243654405}
      inter_leg: {phi_il: -1.7010210334826321, dphi_il: -0.8358062666521279, bias: 0.9330734354794783}
      stance_knee: {phi_k_st: -2.8192422322843442, dphi_k_st: -2.1330279864048047, bias: 2.869473872993759}
      swing_knee: {phi_k_sw: -0.05079320560643759, dphi_k_sw: -0.24337226625433434, bias: 0.061810065679727764}
      stance_ankle: {phi_a_st: -2.8643878677239782, dphi_a_st: -0.03520236975852516, bias: -0.4808829294512102}
      swing_ankle: {phi_a_sw: -0.23640317859906634, dphi_a_sw: -0.04170999620275053, bias: 0.05317035059589606}
    init:
      upper_body: {phi_b: 0.04873608563206614, dphi_b: 0.09167606797191565, bias: 0.12728120217590658}
      inter_leg: {phi_il: 0.005599165722600391, dphi_il: -0.5517968958350615, bias: -0.2892989344547548}
      stance_knee: {phi_k_st: 0.2497051760071682, dphi_k_st: 0.2546143370958535, bias: 0.15688563576843165}
      swing_knee: {phi_k_sw: -0.04884742254408127, dphi_k_sw: -0.133466522632548, bias: -0.16706969027077714}
      stance_ankle: {phi_a_st: -0.16286317020549007, dphi_a_st: -0.5617865836632645, bias: 0.8363063293512237}
      swing_ankle: {phi_a_sw: 0.10458869317072338, dphi_a_sw: 0.04700894483940282, bias: 0.2384336071020241}

- generation: 500
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6510979062928214
    learning_rates: {upper_body: 0.15473782320418342, inter_leg: 0.1365077587427332, stance_knee: 0.014514963186354958, swing_knee: 0.1292743113024845, stance_ankle: 0.40493863211297343, swing_ankle: 0.02642368712038984}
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
      upper_body: {phi_b: 1.2687993947813854, dphi_b: 1.4245995985185573, bias: 0.7267545480842575}
      inter_leg: {phi_il: -1.7111106595199648, dphi_il: -0.8259784168976225, bias: 0.9249023603131683}
      stance_knee: {phi_k_st: -2.8380667520223968, dphi_k_st: -2.123711743210165, bias: 2.898749161974977}
      swing_knee: {phi_k_sw: -0.00866501483211066, dphi_k_sw: -0.2352202399256242, bias: 0.05648644321409799}
      stance_ankle: {phi_a_st: -2.8116028325694087, dphi_a_st: -0.056834096129205244, bias: -0.5157473137042237}
      swing_ankle: {phi_a_sw: -0.23833127663644962, dphi_a_sw: -0.06480523585475581, bias: 0.04580947444420221}
    init:
      upper_body: {phi_b: 0.0639883463174309, dphi_b: 0.07739316519045145, bias: 0.13241108223122428}
      inter_leg: {phi_il: -2.516097530329362e-05, dphi_il: -0.4977738545150319, bias: -0.3001453711982694}
      stance_knee: {phi_k_st: 0.20987341617853691, dphi_k_st: 0.24790102810413298, bias: 0.17564769978551914}
      swing_knee: {phi_k_sw: -0.07471061054035989, dphi_k_sw: -0.12228473825301125, bias: -0.17073836586335447}
      stance_ankle: {phi_a_st: -0.21648631636416799, dphi_a_st: -0.46751715807164573, bias: 0.8589018510377113}
      swing_ankle: {phi_a_sw: 0.05234543899474376, dphi_a_sw: 0.09381099430683872, bias: 0.2673082920276369}

- generation: 501
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6497156422025716
    learning_rates: {upper_body: 0.22354551757996327, inter_leg: 0.15778669865801404, stance_knee: 0.06888764682921569, swing_knee: 0.02504282772070561, stance_ankle: 0.41589595749749053, swing_ankle: 0.004294493781403135}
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
      upper_body: {phi_b: 1.3117703409564747, dphi_b: 1.4457679914768427, bias: 0.7046374393122864}
      inter_leg: {phi_il: -1.6964413417133632, dphi_il: -0.8360030574717447, bias: 0.9273807388203453}
      stance_knee: {phi_k_st: -2.8151107782885165, dphi_k_st: -2.136326874161574, bias: 2.86958771491227}
      swing_knee: {phi_k_sw: -0.049930539364104236, dphi_k_sw: -0.24137899711878882, bias: 0.06252359078061229}
      stance_ankle: {phi_a_st: -2.9108555453764744, dphi_a_st: -0.05443151406276437, bias: -0.4496850925266828}
      swing_ankle: {phi_a_sw: -0.23673226603656, dphi_a_sw: -0.04243382887781215, bias: 0.05386475508132157}
    init:
      upper_body: {phi_b: 0.04358007848601572, dphi_b: 0.10542865306325803, bias: 0.14520423218533984}
      inter_leg: {phi_il: 0.0115246437981738, dphi_il: -0.5544899567226322, bias: -0.28768077363034406}
      stance_knee: {phi_k_st: 0.2504806337491231, dphi_k_st: 0.2591817094899388, bias: 0.1574585598313594}
      swing_knee: {phi_k_sw: -0.04952286401351779, dphi_k_sw: -0.13425684063706442, bias: -0.16718521134086378}
      stance_ankle: {phi_a_st: -0.16999310273729262, dphi_a_st: -0.5911968359452768, bias: 0.8667374296949201}
      swing_ankle: {phi_a_sw: 0.1047525119423325, dphi_a_sw: 0.04680335732044651, bias: 0.23886037914370328}

- generation: 502
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6057809177276645
    learning_rates: {upper_body: 0.2769147916664445, inter_leg: 0.1558899321182922, stance_knee: 0.09122487334759519, swing_knee: 0.104776926012706, stance_ankle: 0.2137004727105064, swing_ankle: 0.17959699015808459}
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
      upper_body: {phi_b: 1.2617304582505622, dphi_b: 1.3989817079200852, bias: 0.7416175642146017}
      inter_leg: {phi_il: -1.6910951856510756, dphi_il: -0.8198117051829329, bias: 0.9361398197503005}
      stance_knee: {phi_k_st: -2.846982983920578, dphi_k_st: -2.0432536132100134, bias: 2.8994945184367364}
      swing_knee: {phi_k_sw: -0.010871718793211133, dphi_k_sw: -0.23909954365967498, bias: 0.06618332688575891}
      stance_ankle: {phi_a_st: -2.8711867089494847, dphi_a_st: -0.03330663869838802, bias: -0.5524805633320816}
      swing_ankle: {phi_a_sw: -0.23631374472943795, dphi_a_sw: -0.05688827686636732, bias: 0.02250885844430972}
    init:
      upper_body: {phi_b: 0.03203079818363275, dphi_b: 0.08531593640560381, bias: 0.15399537989464496}
      inter_leg: {phi_il: 0.022717314529027654, dphi_il: -0.5448885908357275, bias: -0.20404691125131022}
      stance_knee: {phi_k_st: 0.2111088334038791, dphi_k_st: 0.33058369434573787, bias: 0.18844721827305777}
      swing_knee: {phi_k_sw: -0.07880106328200422, dphi_k_sw: -0.1478745325973691, bias: -0.15532282205274722}
      stance_ankle: {phi_a_st: -0.17680300920711123, dphi_a_st: -0.4965247313931705, bias: 0.8594829855606541}
      swing_ankle: {phi_a_sw: 0.10668916835374945, dphi_a_sw: 0.08240462247131947, bias: 0.2596072351496501}

- generation: 503
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6532866518175794
    learning_rates: {upper_body: 0.2979963722075472, inter_leg: 0.12060522550063513, stance_knee: 0.1647522974964173, swing_knee: 0.12821371434876436, stance_ankle: 0.0029426891979364694, swing_ankle: 0.055924775850207484}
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
      upper_body: {phi_b: 1.2823573047749082, dphi_b: 1.431454204922516, bias: 0.7089724947698202}
      inter_leg: {phi_il: -1.7065966458674098, dphi_il: -0.8313671629295992, bias: 0.9183007903033726}
      stance_knee: {phi_k_st: -2.832479840610145, dphi_k_st: -2.040226001132541, bias: 2.92358657709661}
      swing_knee: {phi_k_sw: -0.02566591355788759, dphi_k_sw: -0.23701830468961582, bias: 0.0640750310144271}
      stance_ankle: {phi_a_st: -2.9815977602279324, dphi_a_st: -0.04795403401954322, bias: -0.5045901223465239}
      swing_ankle: {phi_a_sw: -0.2380905675829111, dphi_a_sw: -0.06380122038271735, bias: 0.05001369103852593}
    init:
      upper_body: {phi_b: 0.08195326699855651, dphi_b: 0.08678695021950697, bias: 0.13494232461234903}
      inter_leg: {phi_il: 0.004018891237386808, dphi_il: -0.4818152914641997, bias: -0.2813730317313553}
      stance_knee: {phi_k_st: 0.22324036074153428, dphi_k_st: 0.3326163939812457, bias: 0.18117890723103336}
      swing_knee: {phi_k_sw: -0.10069984276191798, dphi_k_sw: -0.1204023599028214, bias: -0.15920302846842174}
      stance_ankle: {phi_a_st: -0.17089459348602726, dphi_a_st: -0.5186688212302075, bias: 0.8997388274308163}
      swing_ankle: {phi_a_sw: 0.05458105643808488, dphi_a_sw: 0.10047574806388372, bias: 0.26090355797688414}

- generation: 504
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7156312421540895
    learning_rates: {upper_body: 0.24809173770670986, inter_leg: 0.2214256600924335, stance_knee: 0.05479289855598397, swing_knee: 0.059377721251079554, stance_ankle: 0.0643875221003726, swing_ankle: 0.05834922782784034}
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
      upper_body: {phi_b: 1.2889700386442855, dphi_b: 1.3945601276646895, bias: 0.7169443977028539}
      inter_leg: {phi_il: -1.6871637883257056, dphi_il: -0.8043971104349751, bias: 0.9179207386204512}
      stance_knee: {phi_k_st: -2.8356839440892943, dphi_k_st: -2.129389379591975, bias: 2.895506806780348}
      swing_knee: {phi_k_sw: -0.021339010604205462, dphi_k_sw: -0.24432890930707815, bias: 0.06049763537381491}
      stance_ankle: {phi_a_st: -2.817495489953691, dphi_a_st: -0.05734105721979445, bias: -0.4455588510571753}
      swing_ankle: {phi_a_sw: -0.2394824879262772, dphi_a_sw: -0.05385731547703947, bias: 0.0540653057716353}
    init:
      upper_body: {phi_b: 0.0939194817464896, dphi_b: 0.07076571160388857, bias: 0.149947314156164}
      inter_leg: {phi_il: 0.03666788649046248, dphi_il: -0.5382995441002469, bias: -0.23379546527608594}
      stance_knee: {phi_k_st: 0.21741402234373258, dphi_k_st: 0.21432111154616185, bias: 0.1537553530184585}
      swing_knee: {phi_k_sw: -0.0666868277813982, dphi_k_sw: -0.12325551077124332, bias: -0.1426964559509509}
      stance_ankle: {phi_a_st: -0.2344797871390051, dphi_a_st: -0.47188487359886033, bias: 0.8514660903116683}
      swing_ankle: {phi_a_sw: 0.05544024655452804, dphi_a_sw: 0.07634723620021398, bias: 0.25936598905913316}

- generation: 505
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7559645740321058
    learning_rates: {upper_body: 0.03880844717881468, inter_leg: 0.0615685641487275, stance_knee: 0.0611391769382779, swing_knee: 0.20004544593620022, stance_ankle: 0.18761048949094056, swing_ankle: 0.05237299551163973}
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
      upper_body: {phi_b: 1.2828864730361988, dphi_b: 1.3748949096061787, bias: 0.7077497484874198}
      inter_leg: {phi_il: -1.7121971280658803, dphi_il: -0.7984789760737099, bias: 0.9264799674251163}
      stance_knee: {phi_k_st: -2.818418479404454, dphi_k_st: -2.1620337483954595, bias: 2.8935619748552783}
      swing_knee: {phi_k_sw: -0.012244346279051556, dphi_k_sw: -0.22897555947234596, bias: 0.073995670755202}
      stance_ankle: {phi_a_st: -2.8696598527886454, dphi_a_st: -0.025330617747294934, bias: -0.5199924662499458}
      swing_ankle: {phi_a_sw: -0.3311058521760239, dphi_a_sw: -0.064493553207127, bias: 0.042952781457054605}
    init:
      upper_body: {phi_b: 0.10113934728840376, dphi_b: 0.07748666216861108, bias: 0.11683842646621256}
      inter_leg: {phi_il: -0.015484585806654141, dphi_il: -0.5148919263670788, bias: -0.19501074176495825}
      stance_knee: {phi_k_st: 0.22707523176476513, dphi_k_st: 0.2532736252608432, bias: 0.18443945987409519}
      swing_knee: {phi_k_sw: -0.0864960619265301, dphi_k_sw: -0.11444248655183521, bias: -0.16545145518495757}
      stance_ankle: {phi_a_st: -0.19609237971402793, dphi_a_st: -0.49408902171787206, bias: 0.8460582561386781}
      swing_ankle: {phi_a_sw: -0.016232300515366862, dphi_a_sw: 0.09910402213211618, bias: 0.2648844912359732}

- generation: 506
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.713387951137482
    learning_rates: {upper_body: 0.3528506692137495, inter_leg: 0.12112416781607928, stance_knee: 0.026471296175020476, swing_knee: 0.20631909692221365, stance_ankle: 0.23902623079175128, swing_ankle: 0.03294925021989559}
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
      upper_body: {phi_b: 1.3072059029042185, dphi_b: 1.4040069572512512, bias: 0.7393547495532468}
      inter_leg: {phi_il: -1.6817246929906418, dphi_il: -0.8167257850968263, bias: 0.9121166376253524}
      stance_knee: {phi_k_st: -2.824700292590506, dphi_k_st: -2.1131731413111976, bias: 2.8899945259294504}
      swing_knee: {phi_k_sw: -0.03939934475106011, dphi_k_sw: -0.24934088774737032, bias: 0.04786264675666693}
      stance_ankle: {phi_a_st: -3.011512828082635, dphi_a_st: 0.009601255802001368, bias: -0.5041707769769228}
      swing_ankle: {phi_a_sw: -0.21128424529990644, dphi_a_sw: -0.03922139105231159, bias: 0.03322484814182477}
    init:
      upper_body: {phi_b: 0.0758480129097103, dphi_b: 0.07049981258333432, bias: 0.09607290496260455}
      inter_leg: {phi_il: 0.04903297572492605, dphi_il: -0.5439847222915458, bias: -0.19701150160556682}
      stance_knee: {phi_k_st: 0.21408016483456643, dphi_k_st: 0.2517413893277951, bias: 0.17424248830173605}
      swing_knee: {phi_k_sw: -0.08503780911686352, dphi_k_sw: -0.11621604681599947, bias: -0.16344726674578977}
      stance_ankle: {phi_a_st: -0.10406548207209029, dphi_a_st: -0.5237453484010978, bias: 0.8006346790159626}
      swing_ankle: {phi_a_sw: 0.040304795501796144, dphi_a_sw: 0.06884178160574353, bias: 0.31214969205656645}

- generation: 507
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7388462388969467
    learning_rates: {upper_body: 0.19604223787949346, inter_leg: 0.018406941031938545, stance_knee: 0.10808654488423688, swing_knee: 0.10691037761044858, stance_ankle: 0.44952911999173156, swing_ankle: 0.025092209388230202}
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
      upper_body: {phi_b: 1.2808385552993784, dphi_b: 1.3680981367166736, bias: 0.7215895940964182}
      inter_leg: {phi_il: -1.6796269703330833, dphi_il: -0.8043757941823586, bias: 0.9118917110497959}
      stance_knee: {phi_k_st: -2.8219106718725815, dphi_k_st: -2.121366786002984, bias: 2.8542206407224024}
      swing_knee: {phi_k_sw: -0.018640331003197695, dphi_k_sw: -0.2194733165214702, bias: 0.07251501750240472}
      stance_ankle: {phi_a_st: -2.9516010893646567, dphi_a_st: -0.04691906394700377, bias: -0.5134838713901135}
      swing_ankle: {phi_a_sw: -0.2430709807532187, dphi_a_sw: -0.06132437105288798, bias: 0.05210340893211158}
    init:
      upper_body: {phi_b: 0.09792980274354635, dphi_b: 0.08787156872087162, bias: 0.1301059393509189}
      inter_leg: {phi_il: 0.0037176368459296686, dphi_il: -0.5651352277049558, bias: -0.19672700605446977}
      stance_knee: {phi_k_st: 0.24971176277254686, dphi_k_st: 0.24322184065279182, bias: 0.1851652539981673}
      swing_knee: {phi_k_sw: -0.07864288807793837, dphi_k_sw: -0.1185477357547331, bias: -0.15802693988104735}
      stance_ankle: {phi_a_st: -0.1408749855251574, dphi_a_st: -0.5737324243142348, bias: 0.7847990630455597}
      swing_ankle: {phi_a_sw: 0.10418829131103345, dphi_a_sw: 0.07448357885742343, bias: 0.26461447305062075}

- generation: 508
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5674724577488903
    learning_rates: {upper_body: 0.05817306280566391, inter_leg: 0.032977638774956824, stance_knee: 0.003627171498374694, swing_knee: 0.0822918439723711, stance_ankle: 0.01369152407755965, swing_ankle: 0.011163350434124156}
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
      upper_body: {phi_b: 1.2592405922866745, dphi_b: 1.3622915247871585, bias: 0.7130772994645896}
      inter_leg: {phi_il: -1.685490028352321, dphi_il: -0.7890127357168962, bias: 0.9249924433745196}
      stance_knee: {phi_k_st: -2.807256146781611, dphi_k_st: -2.1561528753076273, bias: 2.8559651407919326}
      swing_knee: {phi_k_sw: -0.008954635525065289, dphi_k_sw: -0.2366283742940263, bias: 0.08022919277998254}
      stance_ankle: {phi_a_st: -2.9649634932520295, dphi_a_st: -0.018394404427836637, bias: -0.48885247870929927}
      swing_ankle: {phi_a_sw: -0.23516747203531269, dphi_a_sw: -0.05859612686705674, bias: 0.027896470145263592}
    init:
      upper_body: {phi_b: 0.09235338678673541, dphi_b: 0.10750753183615176, bias: 0.12287353073995187}
      inter_leg: {phi_il: -0.002697164306931849, dphi_il: -0.5459694177202703, bias: -0.2817275560482392}
      stance_knee: {phi_k_st: 0.2529796568009815, dphi_k_st: 0.254201011617398, bias: 0.18889409937628104}
      swing_knee: {phi_k_sw: -0.08005374017173676, dphi_k_sw: -0.12618489433484129, bias: -0.1578244568579877}
      stance_ankle: {phi_a_st: -0.12321013266353086, dphi_a_st: -0.6376956999008152, bias: 0.8038141451973618}
      swing_ankle: {phi_a_sw: 0.10247084787275697, dphi_a_sw: 0.08618841924892509, bias: 0.2507169948946678}

- generation: 509
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.504499980419939
    learning_rates: {upper_body: 0.06507471243655147, inter_leg: 0.08546051797098332, stance_knee: 0.09078358091610675, swing_knee: 0.23198803488832542, stance_ankle: 0.272213209225562, swing_ankle: 0.005049096790027401}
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
      upper_body: {phi_b: 1.2778932771207798, dphi_b: 1.3761562911162437, bias: 0.71844060586321}
      inter_leg: {phi_il: -1.7005198583731977, dphi_il: -0.8153662642692813, bias: 0.9051705286683271}
      stance_knee: {phi_k_st: -2.816009714385001, dphi_k_st: -2.1430242038672125, bias: 2.9139958992526305}
      swing_knee: {phi_k_sw: -0.034553475674431774, dphi_k_sw: -0.2682421475343264, bias: 0.08001027252532522}
      stance_ankle: {phi_a_st: -3.0215531762668655, dphi_a_st: 0.01100342299395626, bias: -0.4921639268841578}
      swing_ankle: {phi_a_sw: -0.22443735732811718, dphi_a_sw: -0.057264420496724776, bias: 0.05511172607557296}
    init:
      upper_body: {phi_b: 0.09377415902322861, dphi_b: 0.06693657798567179, bias: 0.12245041142059594}
      inter_leg: {phi_il: -0.02644004516327522, dphi_il: -0.5508597034541245, bias: -0.2543229565938706}
      stance_knee: {phi_k_st: 0.2129059393171544, dphi_k_st: 0.2351509885393841, bias: 0.16507897682070377}
      swing_knee: {phi_k_sw: -0.09359978276654346, dphi_k_sw: -0.11761617841814953, bias: -0.16344458813430784}
      stance_ankle: {phi_a_st: -0.1468649096556729, dphi_a_st: -0.5416925500370406, bias: 0.7769974467708307}
      swing_ankle: {phi_a_sw: 0.019015198705711334, dphi_a_sw: 0.05437861727679233, bias: 0.26508559188183667}

- generation: 510
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6726073181600801
    learning_rates: {upper_body: 0.04861234055549429, inter_leg: 0.006414138935663033, stance_knee: 0.008949475548969351, swing_knee: 0.11371959512919297, stance_ankle: 0.3729840309631471, swing_ankle: 0.023875734800520035}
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
      upper_body: {phi_b: 1.2714968794144186, dphi_b: 1.3817558935797387, bias: 0.7166172306728146}
      inter_leg: {phi_il: -1.6845883594452478, dphi_il: -0.8531115465711523, bias: 0.917157237571082}
      stance_knee: {phi_k_st: -2.8356324785917986, dphi_k_st: -2.1275805494270648, bias: 2.910655079848555}
      swing_knee: {phi_k_sw: -0.05219704931844812, dphi_k_sw: -0.2255072500207988, bias: 0.06462620057605563}
      stance_ankle: {phi_a_st: -3.013421900621952, dphi_a_st: -0.039642361467198683, bias: -0.5185857369810646}
      swing_ankle: {phi_a_sw: -0.22742289967955268, dphi_a_sw: -0.07730421339912312, bias: 0.04681249503793618}
    init:
      upper_body: {phi_b: 0.06726741562758261, dphi_b: 0.07859552065657276, bias: 0.14724463161946105}
      inter_leg: {phi_il: 0.021138354744007253, dphi_il: -0.4733407004080939, bias: -0.18440614953177983}
      stance_knee: {phi_k_st: 0.2319015606449932, dphi_k_st: 0.23416570519079374, bias: 0.16545711480690475}
      swing_knee: {phi_k_sw: -0.0852534238298503, dphi_k_sw: -0.1096427602190763, bias: -0.13634766346487587}
      stance_ankle: {phi_a_st: -0.1298986652297771, dphi_a_st: -0.49746128593839484, bias: 0.757678906669851}
      swing_ankle: {phi_a_sw: 0.15216364794282033, dphi_a_sw: 0.08195202589063164, bias: 0.26196016407663586}

- generation: 511
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6726073181600801
    learning_rates: {upper_body: 0.04861234055549429, inter_leg: 0.006414138935663033, stance_knee: 0.008949475548969351, swing_knee: 0.11371959512919297, stance_ankle: 0.3729840309631471, swing_ankle: 0.023875734800520035}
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
      upper_body: {phi_b: 1.2714968794144186, dphi_b: 1.3817558935797387, bias: 0.7166172306728146}
      inter_leg: {phi_il: -1.6845883594452478, dphi_il: -0.8531115465711523, bias: 0.917157237571082}
      stance_knee: {phi_k_st: -2.8356324785917986, dphi_k_st: -2.1275805494270648, bias: 2.910655079848555}
      swing_knee: {phi_k_sw: -0.05219704931844812, dphi_k_sw: -0.2255072500207988, bias: 0.06462620057605563}
      stance_ankle: {phi_a_st: -3.013421900621952, dphi_a_st: -0.039642361467198683, bias: -0.5185857369810646}
      swing_ankle: {phi_a_sw: -0.22742289967955268, dphi_a_sw: -0.07730421339912312, bias: 0.04681249503793618}
    init:
      upper_body: {phi_b: 0.06726741562758261, dphi_b: 0.07859552065657276, bias: 0.14724463161946105}
      inter_leg: {phi_il: 0.021138354744007253, dphi_il: -0.4733407004080939, bias: -0.18440614953177983}
      stance_knee: {phi_k_st: 0.2319015606449932, dphi_k_st: 0.23416570519079374, bias: 0.16545711480690475}
      swing_knee: {phi_k_sw: -0.0852534238298503, dphi_k_sw: -0.1096427602190763, bias: -0.13634766346487587}
      stance_ankle: {phi_a_st: -0.1298986652297771, dphi_a_st: -0.49746128593839484, bias: 0.757678906669851}
      swing_ankle: {phi_a_sw: 0.15216364794282033, dphi_a_sw: 0.08195202589063164, bias: 0.26196016407663586}

- generation: 512
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6368346245929373
    learning_rates: {upper_body: 0.2518735032408904, inter_leg: 0.16264964180956032, stance_knee: 0.014992837874173298, swing_knee: 0.0550272716093955, stance_ankle: 0.5305498190904911, swing_ankle: 0.1466500150274833}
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
      upper_body: {phi_b: 1.2434409758599754, dphi_b: 1.3552349837726514, bias: 0.74145461489277}
      inter_leg: {phi_il: -1.6754419685162787, dphi_il: -0.7962038375408517, bias: 0.9121717925591935}
      stance_knee: {phi_k_st: -2.8148547496576724, dphi_k_st: -2.107255033219535, bias: 2.884444549351381}
      swing_knee: {phi_k_sw: -0.03463903790502461, dphi_k_sw: -0.23359071710349225, bias: 0.07861116229582749}
      stance_ankle: {phi_a_st: -2.94485493236505, dphi_a_st: -0.047612208219675815, bias: -0.5093939839559619}
      swing_ankle: {phi_a_sw: -0.22311655288718235, dphi_a_sw: -0.07781191154170115, bias: 0.04638106136365822}
    init:
      upper_body: {phi_b: 0.09257414048156218, dphi_b: 0.023233937812541988, bias: 0.16121567718212265}
      inter_leg: {phi_il: -0.022910506424778765, dphi_il: -0.5615423220327084, bias: -0.2619782251443797}
      stance_knee: {phi_k_st: 0.2228550606793482, dphi_k_st: 0.22484289030064217, bias: 0.1805604672110498}
      swing_knee: {phi_k_sw: -0.09850399355276122, dphi_k_sw: -0.10505697111468448, bias: -0.1810702785390322}
      stance_ankle: {phi_a_st: -0.19790863353967708, dphi_a_st: -0.6355648136132412, bias: 0.8293569025651599}
      swing_ankle: {phi_a_sw: 0.02458562464786409, dphi_a_sw: 0.08492457154667907, bias: 0.2774106915046134}

- generation: 513
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5990692131840603
    learning_rates: {upper_body: 0.06905852879178646, inter_leg: 0.2839558877744775, stance_knee: 0.1572348422994052, swing_knee: 0.11719477191401573, stance_ankle: 0.36485117801213235, swing_ankle: 0.061988238787277106}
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
      upper_body: {phi_b: 1.2705569428341914, dphi_b: 1.4197735691304492, bias: 0.7027239481174238}
      inter_leg: {phi_il: -1.6673705153990634, dphi_il: -0.8301707254499009, bias: 0.9202226111211153}
      stance_knee: {phi_k_st: -2.8438292878204448, dphi_k_st: -2.1169088019340396, bias: 2.903087273448007}
      swing_knee: {phi_k_sw: -0.04850318924203517, dphi_k_sw: -0.2457845532631331, bias: 0.05563107679847163}
      stance_ankle: {phi_a_st: -2.930756245287774, dphi_a_st: 0.002365043718921305, bias: -0.48868227349198845}
      swing_ankle: {phi_a_sw: -0.22041091565588705, dphi_a_sw: -0.09245430398776006, bias: 0.05276952856672068}
    init:
      upper_body: {phi_b: 0.09244165065600705, dphi_b: 0.08017760123154982, bias: 0.16070569419238662}
      inter_leg: {phi_il: -0.01508443290413582, dphi_il: -0.563470496609074, bias: -0.27909478272874416}
      stance_knee: {phi_k_st: 0.21227286089959196, dphi_k_st: 0.23919225951891943, bias: 0.18827343749262274}
      swing_knee: {phi_k_sw: -0.08905864074626972, dphi_k_sw: -0.1016918836132965, bias: -0.13681677397401035}
      stance_ankle: {phi_a_st: -0.12152932906812453, dphi_a_st: -0.6542049263380786, bias: 0.8646067506639533}
      swing_ankle: {phi_a_sw: 0.09249453053027941, dphi_a_sw: 0.05883036061063886, bias: 0.27951515638798974}

- generation: 514
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6709690525985351
    learning_rates: {upper_body: 0.1620647576548078, inter_leg: 0.33386859784867257, stance_knee: 0.033141042431860036, swing_knee: 0.025197434239770687, stance_ankle: 0.5168689517264629, swing_ankle: 0.1187181572523915}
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
      upper_body: {phi_b: 1.2607161752273857, dphi_b: 1.4185865588298934, bias: 0.705530321458616}
      inter_leg: {phi_il: -1.670730660740017, dphi_il: -0.8024617133387018, bias: 0.9152583797713114}
      stance_knee: {phi_k_st: -2.798172188144502, dphi_k_st: -2.1529231935988684, bias: 2.892243263584314}
      swing_knee: {phi_k_sw: -0.035495547608814924, dphi_k_sw: -0.23482314328637122, bias: 0.08111543692959364}
      stance_ankle: {phi_a_st: -2.956620701394241, dphi_a_st: -0.023084210268677498, bias: -0.5067639551304725}
      swing_ankle: {phi_a_sw: -0.21538181016169627, dphi_a_sw: -0.07769064654908416, bias: 0.036232003415273134}
    init:
      upper_body: {phi_b: 0.0847253701560285, dphi_b: 0.0885260097686439, bias: 0.12342203854848922}
      inter_leg: {phi_il: 0.012869113552841756, dphi_il: -0.5240056558764756, bias: -0.2597825618400898}
      stance_knee: {phi_k_st: 0.4153608557209035, dphi_k_st: 0.2617981576601568, bias: 0.17803027396267618}
      swing_knee: {phi_k_sw: -0.08013672967961175, dphi_k_sw: -0.10616890832627104, bias: -0.1645398637423131}
      stance_ankle: {phi_a_st: -0.1924074957191175, dphi_a_st: -0.6321267510343979, bias: 0.8984347262037935}
      swing_ankle: {phi_a_sw: 0.09166874041818311, dphi_a_sw: 0.09286749239911393, bias: 0.28001072933368276}

- generation: 515
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6656335537363206
    learning_rates: {upper_body: 0.1624248619722214, inter_leg: 0.01111280928865024, stance_knee: 0.030491321392275, swing_knee: 0.25069227706406855, stance_ankle: 0.5352716121409165, swing_ankle: 0.1570221119571114}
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
      upper_body: {phi_b: 1.270232891603867, dphi_b: 1.4991137229681128, bias: 0.7090513601056945}
      inter_leg: {phi_il: -1.690521503614788, dphi_il: -0.8023640575571265, bias: 0.9053850466896823}
      stance_knee: {phi_k_st: -2.840057333333865, dphi_k_st: -2.1046067690600805, bias: 2.890970317381679}
      swing_knee: {phi_k_sw: -0.02815142663759001, dphi_k_sw: -0.2212072021972486, bias: 0.0849091883894258}
      stance_ankle: {phi_a_st: -2.9210875452096405, dphi_a_st: -0.0180368598162022, bias: -0.4929441018824169}
      swing_ankle: {phi_a_sw: -0.2412655327408116, dphi_a_sw: -0.039258579097939374, bias: 0.040474791504883895}
    init:
      upper_body: {phi_b: 0.09309176209465363, dphi_b: 0.13220541696557092, bias: 0.13415149150692351}
      inter_leg: {phi_il: -0.024313538486034007, dphi_il: -0.5752341580848888, bias: -0.292285565149152}
      stance_knee: {phi_k_st: 0.20707838604459763, dphi_k_st: 0.22951688469454812, bias: 0.17058835552808907}
      swing_knee: {phi_k_sw: -0.04384660263043208, dphi_k_sw: -0.11427474452711942, bias: -0.1265494406399209}
      stance_ankle: {phi_a_st: -0.14830882960672595, dphi_a_st: -0.5263390359579035, bias: 0.7638881333362871}
      swing_ankle: {phi_a_sw: 0.08185061641101316, dphi_a_sw: 0.04356221848932928, bias: 0.23762966688391216}

- generation: 516
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6737841692086323
    learning_rates: {upper_body: 0.30959742264607254, inter_leg: 0.2979279459960276, stance_knee: 0.13906198163191744, swing_knee: 0.12520144322662413, stance_ankle: 0.15361126535451686, swing_ankle: 0.07614299092278562}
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
      upper_body: {phi_b: 1.3059663420284666, dphi_b: 1.3510221629440204, bias: 0.7194166058384975}
      inter_leg: {phi_il: -1.66269782727121, dphi_il: -0.8373562658823941, bias: 0.9057197203067867}
      stance_knee: {phi_k_st: -2.8260051214556206, dphi_k_st: -2.1403069087195696, bias: 2.890191183395579}
      swing_knee: {phi_k_sw: -0.03546779653159305, dphi_k_sw: -0.235220228949048, bias: 0.06143968330306065}
      stance_ankle: {phi_a_st: -2.987521581663441, dphi_a_st: -0.01942056021483162, bias: -0.5137649768610183}
      swing_ankle: {phi_a_sw: -0.21690865305504428, dphi_a_sw: -0.07302521414367635, bias: 0.020764214690046957}
    init:
      upper_body: {phi_b: 0.09700265262174214, dphi_b: 0.08144814115197627, bias: 0.17979818771357917}
      inter_leg: {phi_il: -0.021087561999618143, dphi_il: -0.5317934428615186, bias: -0.22822855931996208}
      stance_knee: {phi_k_st: 0.21687930976614567, dphi_k_st: 0.22354772086196226, bias: 0.18904063964251216}
      swing_knee: {phi_k_sw: -0.10085140519799243, dphi_k_sw: -0.10383250696395312, bias: -0.16104603930934402}
      stance_ankle: {phi_a_st: -0.20130326588703712, dphi_a_st: -0.5009090176529687, bias: 0.9017319402886619}
      swing_ankle: {phi_a_sw: 0.09160047676976, dphi_a_sw: 0.09354036287287193, bias: 0.25191785449066856}

- generation: 517
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6953689246339005
    learning_rates: {upper_body: 0.012017355306898209, inter_leg: 0.009437262023165593, stance_knee: 0.03459509335855761, swing_knee: 0.1691779655166153, stance_ankle: 0.02670021335527329, swing_ankle: 0.0064384268302063626}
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
      upper_body: {phi_b: 1.257923509079623, dphi_b: 1.413672788328179, bias: 0.7176941836002249}
      inter_leg: {phi_il: -1.7010487932994813, dphi_il: -0.8052496672351623, bias: 0.914129244364831}
      stance_knee: {phi_k_st: -2.828942160040952, dphi_k_st: -2.129335758206906, bias: 2.8799230249213994}
      swing_knee: {phi_k_sw: -0.026910609977703625, dphi_k_sw: -0.23555828989885416, bias: 0.08383566629674433}
      stance_ankle: {phi_a_st: -2.9935817921260734, dphi_a_st: -0.03410867831752585, bias: -0.49033825472495124}
      swing_ankle: {phi_a_sw: -0.21333605908550649, dphi_a_sw: -0.07680601861057094, bias: 0.02218294383571051}
    init:
      upper_body: {phi_b: 0.08704254878014421, dphi_b: 0.08023054135975066, bias: 0.14286522705848123}
      inter_leg: {phi_il: -0.017645041777351, dphi_il: -0.5292451677047203, bias: -0.264334671922763}
      stance_knee: {phi_k_st: 0.22141148842666972, dphi_k_st: 0.20044604128974408, bias: 0.18484745970673502}
      swing_knee: {phi_k_sw: -0.10307088616295715, dphi_k_sw: -0.09890037370362204, bias: -0.21630264385549378}
      stance_ankle: {phi_a_st: -0.12701924500689904, dphi_a_st: -0.5246063768273298, bias: 0.8197782906513966}
      swing_ankle: {phi_a_sw: 0.17032050742984436, dphi_a_sw: 0.09016730452258427, bias: 0.24868843437659438}

- generation: 518
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7459958864889106
    learning_rates: {upper_body: 0.05435360385713142, inter_leg: 0.036340509777135266, stance_knee: 0.05817476905272548, swing_knee: 0.19639788144988277, stance_ankle: 0.33365277342078575, swing_ankle: 0.08544705242092279}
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
      upper_body: {phi_b: 1.2569626172252149, dphi_b: 1.4113320967386118, bias: 0.705306782363544}
      inter_leg: {phi_il: -1.701010136731545, dphi_il: -0.8061661993331084, bias: 0.9178187197963473}
      stance_knee: {phi_k_st: -2.828062916982631, dphi_k_st: -2.1336604333513005, bias: 2.8991820478598265}
      swing_knee: {phi_k_sw: -0.020302835578606876, dphi_k_sw: -0.2555761490606545, bias: 0.08838053362343487}
      stance_ankle: {phi_a_st: -2.9321408021718063, dphi_a_st: -0.042983623145592675, bias: -0.420361484057065}
      swing_ankle: {phi_a_sw: -0.21395429659078838, dphi_a_sw: -0.08169007617568963, bias: 0.03506327696457543}
    init:
      upper_body: {phi_b: 0.08981556556946577, dphi_b: 0.07865494810409793, bias: 0.15671748503240163}
      inter_leg: {phi_il: -0.01775475966255491, dphi_il: -0.5297155582466485, bias: -0.26629729274443686}
      stance_knee: {phi_k_st: 0.2228998628657311, dphi_k_st: 0.2212576935417908, bias: 0.19225786414714852}
      swing_knee: {phi_k_sw: -0.0980529993236465, dphi_k_sw: -0.09517404031322611, bias: -0.20528448846185046}
      stance_ankle: {phi_a_st: -0.20273463350537876, dphi_a_st: -0.4922791915366751, bias: 0.732165275673473}
      swing_ankle: {phi_a_sw: 0.10783553580732734, dphi_a_sw: 0.09131510268742245, bias: 0.2778018676461754}

- generation: 519
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7566104562186988
    learning_rates: {upper_body: 0.26734281986461933, inter_leg: 0.03613355526137534, stance_knee: 0.10569081923213483, swing_knee: 0.19904877126534232, stance_ankle: 0.37902657605518886, swing_ankle: 0.19135353147094603}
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
      upper_body: {phi_b: 1.2441246245070052, dphi_b: 1.475191469147077, bias: 0.7201550491456574}
      inter_leg: {phi_il: -1.7010022504533941, dphi_il: -0.7894586487378943, bias: 0.9065503429703142}
      stance_knee: {phi_k_st: -2.780826338359998, dphi_k_st: -2.140219117089072, bias: 2.893657562361837}
      swing_knee: {phi_k_sw: -0.03351812978537735, dphi_k_sw: -0.22633695421472935, bias: 0.10216016214089396}
      stance_ankle: {phi_a_st: -2.990660291153386, dphi_a_st: -0.09463297065477355, bias: -0.5725642700219015}
      swing_ankle: {phi_a_sw: -0.21088363829868256, dphi_a_sw: -0.08066902791664797, bias: 0.038120179853983256}
    init:
      upper_body: {phi_b: 0.03377510340957091, dphi_b: 0.11515618321721746, bias: 0.12854371749972376}
      inter_leg: {phi_il: -0.017703425965248775, dphi_il: -0.5499180208607769, bias: -0.2842719773641078}
      stance_knee: {phi_k_st: 0.40682963411185075, dphi_k_st: 0.22530389175890375, bias: 0.1851124619493336}
      swing_knee: {phi_k_sw: -0.08463470091093943, dphi_k_sw: -0.09367230523194643, bias: -0.1418941032664333}
      stance_ankle: {phi_a_st: -0.12683862982503652, dphi_a_st: -0.5022207778659764, bias: 0.8666593830138449}
      swing_ankle: {phi_a_sw: 0.09464030560457833, dphi_a_sw: 0.0747331906855895, bias: 0.2691824719016379}

- generation: 520
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5918349672981205
    learning_rates: {upper_body: 0.10136601091142455, inter_leg: 0.14246764083287916, stance_knee: 9.034866479620124e-05, swing_knee: 0.14066992615328136, stance_ankle: 0.49865511788886163, swing_ankle: 0.0005680407289662404}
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
      upper_body: {phi_b: 1.2188148084015917, dphi_b: 1.4072819268257162, bias: 0.7066431963271288}
      inter_leg: {phi_il: -1.6727365637607292, dphi_il: -0.8040938809396947, bias: 0.9375320881774388}
      stance_knee: {phi_k_st: -2.8280537082882273, dphi_k_st: -2.1304123911577895, bias: 2.907633701211319}
      swing_knee: {phi_k_sw: -0.027178440326852158, dphi_k_sw: -0.2545293012072639, bias: 0.06486912628407324}
      stance_ankle: {phi_a_st: -2.9344480949220793, dphi_a_st: -0.09632965721947773, bias: -0.47124073959383916}
      swing_ankle: {phi_a_sw: -0.21393978716722753, dphi_a_sw: -0.05101319433753993, bias: 0.035038277192356644}
    init:
      upper_body: {phi_b: 0.15399793223647207, dphi_b: 0.0720645183887995, bias: 0.15309615369578666}
      inter_leg: {phi_il: 0.03424827993819596, dphi_il: -0.542518059941321, bias: -0.24989787402617042}
      stance_knee: {phi_k_st: 0.22289892767887515, dphi_k_st: 0.22761575853524646, bias: 0.17562708102141888}
      swing_knee: {phi_k_sw: -0.0976161957709848, dphi_k_sw: -0.08471118043179775, bias: -0.1599251182156224}
      stance_ankle: {phi_a_st: -0.17394445132096667, dphi_a_st: -0.505498073022797, bias: 0.9149848053713927}
      swing_ankle: {phi_a_sw: 0.1078707217149968, dphi_a_sw: 0.10892901223932405, bias: 0.27777885262240504}

- generation: 521
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7459958864889106
    learning_rates: {upper_body: 0.10136601091142455, inter_leg: 0.05771834184235407, stance_knee: 0.33018026041612347, swing_knee: 0.30421597517050425, stance_ankle: 0.21701712470881826, swing_ankle: 0.08544705242092279}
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
      upper_body: {phi_b: 1.2188148084015917, dphi_b: 1.4072819268257162, bias: 0.7066431963271288}
      inter_leg: {phi_il: -1.701010136731545, dphi_il: -0.8040938809396947, bias: 0.9117287816753165}
      stance_knee: {phi_k_st: -2.8280537082882273, dphi_k_st: -2.1304123911577895, bias: 2.907633701211319}
      swing_knee: {phi_k_sw: -0.020302835578606876, dphi_k_sw: -0.2545293012072639, bias: 0.08838053362343487}
      stance_ankle: {phi_a_st: -2.934358578324021, dphi_a_st: -0.042983623145592675, bias: -0.47124073959383916}
      swing_ankle: {phi_a_sw: -0.21393978716722753, dphi_a_sw: -0.07427524971462562, bias: 0.035038277192356644}
    init:
      upper_body: {phi_b: 0.15399793223647207, dphi_b: 0.0720645183887995, bias: 0.15309615369578666}
      inter_leg: {phi_il: -0.01775475966255491, dphi_il: -0.542518059941321, bias: -0.2610099442475301}
      stance_knee: {phi_k_st: 0.22289892767887515, dphi_k_st: 0.22761575853524646, bias: 0.17562708102141888}
      swing_knee: {phi_k_sw: -0.0980529993236465, dphi_k_sw: -0.08471118043179775, bias: -0.20528448846185046}
      stance_ankle: {phi_a_st: -0.14681362090961209, dphi_a_st: -0.4922791915366751, bias: 0.9149848053713927}
      swing_ankle: {phi_a_sw: 0.1078707217149968, dphi_a_sw: 0.0941589563694245, bias: 0.27777885262240504}

- generation: 522
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.733661113763266
    learning_rates: {upper_body: 0.0009092878757395299, inter_leg: 0.20256648874741207, stance_knee: 0.0156136654600162, swing_knee: 0.2202264295126403, stance_ankle: 0.5240426778947708, swing_ankle: 0.005505744689595041}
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
      upper_body: {phi_b: 1.2569430721640735, dphi_b: 1.3890609142649546, bias: 0.7033780335822669}
      inter_leg: {phi_il: -1.712084483121334, dphi_il: -0.8164963815464674, bias: 0.9131847777593176}
      stance_knee: {phi_k_st: -2.831991980122418, dphi_k_st: -2.1428671605294998, bias: 2.897644039835804}
      swing_knee: {phi_k_sw: -0.040307148206470536, dphi_k_sw: -0.2440919573636106, bias: 0.09962447791415391}
      stance_ankle: {phi_a_st: -2.9346105556579336, dphi_a_st: -0.053352626657243885, bias: -0.532576257916692}
      swing_ankle: {phi_a_sw: -0.21283180204540467, dphi_a_sw: -0.07714082275216533, bias: 0.03490255390663581}
    init:
      upper_body: {phi_b: 0.08985088432774627, dphi_b: 0.04219016618415107, bias: 0.14718623156828325}
      inter_leg: {phi_il: -0.005870004866387944, dphi_il: -0.5142128990882451, bias: -0.27821258744589117}
      stance_knee: {phi_k_st: 0.22106081233893482, dphi_k_st: 0.2023216195454789, bias: 0.19167455683092335}
      swing_knee: {phi_k_sw: -0.10216228310395523, dphi_k_sw: -0.07945234896268288, bias: -0.19205078345720564}
      stance_ankle: {phi_a_st: -0.1787620256930067, dphi_a_st: -0.4400874020042269, bias: 0.7022642719781319}
      swing_ankle: {phi_a_sw: 0.10697834177380781, dphi_a_sw: 0.09054708816345089, bias: 0.27751022868865827}

- generation: 523
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7524951221912825
    learning_rates: {upper_body: 0.2947425777716457, inter_leg: 0.14716921792441662, stance_knee: 0.23290151234450876, swing_knee: 0.3883321632452421, stance_ankle: 0.002299513356384158, swing_ankle: 0.2891912111760409}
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
      upper_body: {phi_b: 1.254619550034066, dphi_b: 1.4073713740225005, bias: 0.6952053134273125}
      inter_leg: {phi_il: -1.7292398345759525, dphi_il: -0.7984551107507988, bias: 0.9362121001398594}
      stance_knee: {phi_k_st: -2.797476868948565, dphi_k_st: -2.1371026808092384, bias: 2.8953033577974043}
      swing_knee: {phi_k_sw: -0.06980131832716713, dphi_k_sw: -0.2516991690155457, bias: 0.09564659544243864}
      stance_ankle: {phi_a_st: -2.883421605564688, dphi_a_st: -0.03648696123736953, bias: -0.5290130890859057}
      swing_ankle: {phi_a_sw: -0.2545406323489438, dphi_a_sw: -0.10402210024103635, bias: 0.013110200557974546}
    init:
      upper_body: {phi_b: 0.06042847302643016, dphi_b: 0.0444453172774945, bias: 0.1323762938425617}
      inter_leg: {phi_il: 0.046513785569909635, dphi_il: -0.5418760637679558, bias: -0.19486780084652575}
      stance_knee: {phi_k_st: 0.20040595569301692, dphi_k_st: 0.24508670572306046, bias: 0.18648021352764207}
      swing_knee: {phi_k_sw: -0.07182667800810794, dphi_k_sw: -0.1080692683332662, bias: -0.08453010089219512}
      stance_ankle: {phi_a_st: -0.1471154634001617, dphi_a_st: -0.5217065453072027, bias: 0.9208661386955801}
      swing_ankle: {phi_a_sw: 0.16093931130382455, dphi_a_sw: 0.10875447078037669, bias: 0.29345317425277373}

- generation: 524
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7900033453587317
    learning_rates: {upper_body: 0.13200245206575661, inter_leg: 0.08356652859759865, stance_knee: 0.11909719889393902, swing_knee: 0.29890798121794243, stance_ankle: 0.24960873654908633, swing_ankle: 0.2516195995785629}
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
      upper_body: {phi_b: 1.2497122483725442, dphi_b: 1.4179024607316724, bias: 0.7136211457438022}
      inter_leg: {phi_il: -1.7246131556212194, dphi_il: -0.8142734893184317, bias: 0.9302414062058162}
      stance_knee: {phi_k_st: -2.8088034652139595, dphi_k_st: -2.169438993877939, bias: 2.916515828521631}
      swing_knee: {phi_k_sw: 0.019107331927180067, dphi_k_sw: -0.24547015763620728, bias: 0.0773924891501572}
      stance_ankle: {phi_a_st: -2.8698887446576924, dphi_a_st: -0.05291493045059625, bias: -0.5017396599570182}
      swing_ankle: {phi_a_sw: -0.2352935552465306, dphi_a_sw: -0.08410445509500579, bias: 0.014425683187076658}
    init:
      upper_body: {phi_b: 0.09320369918985015, dphi_b: 0.08736925685969747, bias: 0.13839262830144713}
      inter_leg: {phi_il: 0.03727069310280846, dphi_il: -0.5317781533467512, bias: -0.17770393036614246}
      stance_knee: {phi_k_st: 0.22447203165782806, dphi_k_st: 0.19394110530524786, bias: 0.20629502690032062}
      swing_knee: {phi_k_sw: -0.12196421136324287, dphi_k_sw: -0.11234422835498131, bias: -0.11129617198262004}
      stance_ankle: {phi_a_st: -0.13877385544999257, dphi_a_st: -0.5324009336019695, bias: 0.8973151336152063}
      swing_ankle: {phi_a_sw: 0.20873032674377942, dphi_a_sw: 0.10739787226331422, bias: 0.2643852768667921}

- generation: 525
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6299686695215675
    learning_rates: {upper_body: 0.27844625612542434, inter_leg: 0.08475750405270527, stance_knee: 0.07719376864522928, swing_knee: 0.21936538751156626, stance_ankle: 0.3011001690866137, swing_ankle: 0.26833747637701294}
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
      upper_body: {phi_b: 1.2584515479113385, dphi_b: 1.3459287922462577, bias: 0.7166493935755849}
      inter_leg: {phi_il: -1.708298461102574, dphi_il: -0.8322822821593924, bias: 0.9137163506681358}
      stance_knee: {phi_k_st: -2.830111786657367, dphi_k_st: -2.1370420739658393, bias: 2.9032613877385502}
      swing_knee: {phi_k_sw: -0.05684084322710784, dphi_k_sw: -0.25167286196744604, bias: 0.0944290450706575}
      stance_ankle: {phi_a_st: -2.9641193613816745, dphi_a_st: -0.056377428798123935, bias: -0.45732046288564004}
      swing_ankle: {phi_a_sw: -0.2543977309838913, dphi_a_sw: -0.07844279947745103, bias: 0.05182691911339114}
    init:
      upper_body: {phi_b: 0.11522205354326572, dphi_b: 0.05452749340476236, bias: 0.1687914964820451}
      inter_leg: {phi_il: -0.021914747600326585, dphi_il: -0.5164971451171728, bias: -0.2627711016451203}
      stance_knee: {phi_k_st: 0.2060499084004379, dphi_k_st: 0.2277795820643718, bias: 0.1814292757507573}
      swing_knee: {phi_k_sw: -0.06331311677669378, dphi_k_sw: -0.047413267471247376, bias: -0.16541977622575382}
      stance_ankle: {phi_a_st: -0.1232032576094309, dphi_a_st: -0.47235255682349847, bias: 0.9243917420751894}
      swing_ankle: {phi_a_sw: 0.04153725677906782, dphi_a_sw: 0.08679740680263154, bias: 0.29111579446424113}

- generation: 526
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7133713711125433
    learning_rates: {upper_body: 0.02059206330369721, inter_leg: 0.3152119806289982, stance_knee: 0.184958700713643, swing_knee: 0.23400603453521843, stance_ankle: 0.42867952294391487, swing_ankle: 0.06880533130198609}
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
      upper_body: {phi_b: 1.255748517840756, dphi_b: 1.4907414784771316, bias: 0.7051848536911879}
      inter_leg: {phi_il: -1.6748578786142314, dphi_il: -0.8771194781995464, bias: 0.89383381536772}
      stance_knee: {phi_k_st: -2.8305681743486297, dphi_k_st: -2.160018963989668, bias: 2.8887643524010933}
      swing_knee: {phi_k_sw: -0.01942324320630102, dphi_k_sw: -0.2096342875815416, bias: 0.10138572823876871}
      stance_ankle: {phi_a_st: -2.9335195822876097, dphi_a_st: -0.0077442399722249325, bias: -0.5026679931507526}
      swing_ankle: {phi_a_sw: -0.2692663561575519, dphi_a_sw: -0.06364336270203401, bias: 0.05026166275810812}
    init:
      upper_body: {phi_b: 0.08292561729590979, dphi_b: 0.12949257740689638, bias: 0.15737777846598555}
      inter_leg: {phi_il: 0.06338939895457456, dphi_il: -0.5524180845416541, bias: -0.18257355872298484}
      stance_knee: {phi_k_st: 0.20657065769711425, dphi_k_st: 0.1842685196968213, bias: 0.1904060882461765}
      swing_knee: {phi_k_sw: -0.11490317133312031, dphi_k_sw: -0.10613273888931972, bias: -0.16182870560595827}
      stance_ankle: {phi_a_st: -0.15857510169723749, dphi_a_st: -0.5342249110518181, bias: 0.8773081355553191}
      swing_ankle: {phi_a_sw: 0.09223773111606379, dphi_a_sw: 0.09503905139419412, bias: 0.26674972680563785}

- generation: 527
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7133713711125433
    learning_rates: {upper_body: 0.02059206330369721, inter_leg: 0.3127222281228623, stance_knee: 0.184958700713643, swing_knee: 0.23400603453521843, stance_ankle: 0.42867952294391487, swing_ankle: 0.06880533130198609}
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
      upper_body: {phi_b: 1.255748517840756, dphi_b: 1.5080661949947527, bias: 0.7009241182503633}
      inter_leg: {phi_il: -1.6582319960175245, dphi_il: -0.8771194781995464, bias: 0.89383381536772}
      stance_knee: {phi_k_st: -2.8305681743486297, dphi_k_st: -2.160018963989668, bias: 2.8887643524010933}
      swing_knee: {phi_k_sw: -0.01942324320630102, dphi_k_sw: -0.23950614897923705, bias: 0.10138572823876871}
      stance_ankle: {phi_a_st: -2.9335195822876097, dphi_a_st: -0.0077442399722249325, bias: -0.482229994129706}
      swing_ankle: {phi_a_sw: -0.2165292585996768, dphi_a_sw: -0.06364336270203401, bias: 0.05026166275810812}
    init:
      upper_body: {phi_b: 0.08292561729590979, dphi_b: 0.11667143352821287, bias: 0.15451791864384518}
      inter_leg: {phi_il: 0.03374513158432324, dphi_il: -0.5524180845416541, bias: -0.18257355872298484}
      stance_knee: {phi_k_st: 0.20657065769711425, dphi_k_st: 0.1842685196968213, bias: 0.1904060882461765}
      swing_knee: {phi_k_sw: -0.11490317133312031, dphi_k_sw: -0.11692766709783083, bias: -0.16182870560595827}
      stance_ankle: {phi_a_st: -0.15857510169723749, dphi_a_st: -0.5342249110518181, bias: 0.8671543037360968}
      swing_ankle: {phi_a_sw: 0.11873041776383111, dphi_a_sw: 0.09503905139419412, bias: 0.26674972680563785}

- generation: 528
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7586389948612934
    learning_rates: {upper_body: 0.26816864279036584, inter_leg: 0.3554572387333068, stance_knee: 0.09601438011152783, swing_knee: 0.1403206192765556, stance_ankle: 0.6582712186767303, swing_ankle: 0.3265533717878205}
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
      upper_body: {phi_b: 1.2424733189301678, dphi_b: 1.5036148066888875, bias: 0.6788756761918233}
      inter_leg: {phi_il: -1.6657444004148678, dphi_il: -0.7901327252544911, bias: 0.9174869797109007}
      stance_knee: {phi_k_st: -2.8419892506693776, dphi_k_st: -2.0938491647575628, bias: 2.8900625118185808}
      swing_knee: {phi_k_sw: -0.005493367891548102, dphi_k_sw: -0.24267052000771017, bias: 0.07096372658952067}
      stance_ankle: {phi_a_st: -2.876246787108604, dphi_a_st: 0.002902072260137417, bias: -0.46064711876411385}
      swing_ankle: {phi_a_sw: -0.18735874139679384, dphi_a_sw: -0.07348318290331277, bias: 0.04026256588445867}
    init:
      upper_body: {phi_b: 0.0747862822302432, dphi_b: 0.11939700353632501, bias: 0.18232628370234644}
      inter_leg: {phi_il: -0.042085628446528335, dphi_il: -0.4633946238616466, bias: -0.2622959368172789}
      stance_knee: {phi_k_st: 0.23240453608469122, dphi_k_st: 0.2645999078507033, bias: 0.19482352336394104}
      swing_knee: {phi_k_sw: -0.1248025096432656, dphi_k_sw: -0.06264263336830377, bias: -0.18314467067950202}
      stance_ankle: {phi_a_st: -0.167585962837393, dphi_a_st: -0.4722349294374851, bias: 0.717966199618956}
      swing_ankle: {phi_a_sw: 0.05450216420593272, dphi_a_sw: 0.11488881890569048, bias: 0.26221670330932134}

- generation: 529
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7127465096920127
    learning_rates: {upper_body: 0.35007936172449017, inter_leg: 0.2796467938221262, stance_knee: 0.23197467040876849, swing_knee: 0.166751402575023, stance_ankle: 0.2674741681784897, swing_ankle: 0.08818812120914206}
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
      upper_body: {phi_b: 1.2614141074523157, dphi_b: 1.4309319490757073, bias: 0.7012155355974705}
      inter_leg: {phi_il: -1.7444734643447097, dphi_il: -0.7749948508390078, bias: 0.9248724583128096}
      stance_knee: {phi_k_st: -2.8147838496130455, dphi_k_st: -2.160514358333198, bias: 2.906206924788286}
      swing_knee: {phi_k_sw: -0.02961612376250182, dphi_k_sw: -0.25130655658053, bias: 0.050149474700561886}
      stance_ankle: {phi_a_st: -2.9392779258228097, dphi_a_st: -0.059777960879492956, bias: -0.4086124893183786}
      swing_ankle: {phi_a_sw: -0.23051699380140153, dphi_a_sw: -0.0657956450357881, bias: 0.03685690922691014}
    init:
      upper_body: {phi_b: 0.15309628509996226, dphi_b: 0.07807481487308951, bias: 0.1684564101374332}
      inter_leg: {phi_il: -0.043649879174334424, dphi_il: -0.4716074824297822, bias: -0.2017999201126489}
      stance_knee: {phi_k_st: 0.16590072532510697, dphi_k_st: 0.20234441886280777, bias: 0.18682822741665517}
      swing_knee: {phi_k_sw: -0.13346881487470313, dphi_k_sw: -0.027736881084239197, bias: -0.13190904378229285}
      stance_ankle: {phi_a_st: -0.15015121446620444, dphi_a_st: -0.4958711863953637, bias: 0.7612077091260847}
      swing_ankle: {phi_a_sw: 0.2110368281371609, dphi_a_sw: 0.0825006298678792, bias: 0.299680925219565}

