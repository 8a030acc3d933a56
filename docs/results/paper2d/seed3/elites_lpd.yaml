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
    t_init: 0.5185327605967496
    learning_rates: {upper_body: 0.08408080788745703, inter_leg: 0.1744587878153792, stance_knee: 0.22912934106815874, swing_knee: 0.04958299485404678, stance_ankle: 0.14233062968357535, swing_ankle: 0.04106906981413844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1867850719904087, dphi_b: 2.18045819767243, bias: 0.6756499357134595}
      inter_leg: {phi_il: -2.064486614545635, dphi_il: -1.0532921689799921, bias: 1.1410112990110284}
      stance_knee: {phi_k_st: -3.1451378794657106, dphi_k_st: -1.9987515246295213, bias: 3.1646442476296976}
      swing_knee: {phi_k_sw: -0.03186423870680202, dphi_k_sw: -0.30713918556827846, bias: 0.04731887102095778}
      stance_ankle: {phi_a_st: -3.062516888424239, dphi_a_st: -0.06470669791671337, bias: -0.49296544659905717}
      swing_ankle: {phi_a_sw: -0.3397817931398356, dphi_a_sw: -0.23996260036088207, bias: 0.07971326689073135}
    init:
      upper_body: {phi_b: -0.14415776816920217, dphi_b: -1.0938751160054567, bias: 0.09926909759982504}
      inter_leg: {phi_il: 0.15067823952608717, dphi_il: 0.08711643826479985, bias: 0.18067503945427635}
      stance_knee: {phi_k_st: 0.32193024819707744, dphi_k_st: 0.35090580011808714, bias: -0.14364671472893595}
      swing_knee: {phi_k_sw: 0.1380972263756805, dphi_k_sw: -0.3779214950401566, bias: 0.1468381871401783}
      stance_ankle: {phi_a_st: -0.2335903720995682, dphi_a_st: -0.6933063703000527, bias: 0.3464855689292301}
      swing_ankle: {phi_a_sw: 0.012102023259942382, dphi_a_sw: -0.04035312239393002, bias: 0.39300692139864557}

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
    t_init: 0.5185327605967496
    learning_rates: {upper_body: 0.08408080788745703, inter_leg: 0.1744587878153792, stance_knee: 0.22912934106815874, swing_knee: 0.04958299485404678, stance_ankle: 0.14233062968357535, swing_ankle: 0.04106906981413844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1867850719904087, dphi_b: 2.18045819767243, bias: 0.6756499357134595}
      inter_leg: {phi_il: -2.064486614545635, dphi_il: -1.0532921689799921, bias: 1.1410112990110284}
      stance_knee: {phi_k_st: -3.1451378794657106, dphi_k_st: -1.9987515246295213, bias: 3.1646442476296976}
      swing_knee: {phi_k_sw: -0.03186423870680202, dphi_k_sw: -0.30713918556827846, bias: 0.04731887102095778}
      stance_ankle: {phi_a_st: -3.062516888424239, dphi_a_st: -0.06470669791671337, bias: -0.49296544659905717}
      swing_ankle: {phi_a_sw: -0.3397817931398356, dphi_a_sw: -0.23996260036088207, bias: 0.07971326689073135}
    init:
      upper_body: {phi_b: -0.14415776816920217, dphi_b: -1.0938751160054567, bias: 0.09926909759982504}
      inter_leg: {phi_il: 0.15067823952608717, dphi_il: 0.08711643826479985, bias: 0.18067503945427635}
      stance_knee: {phi_k_st: 0.32193024819707744, dphi_k_st: 0.35090580011808714, bias: -0.14364671472893595}
      swing_knee: {phi_k_sw: 0.1380972263756805, dphi_k_sw: -0.3779214950401566, bias: 0.1468381871401783}
      stance_ankle: {phi_a_st: -0.2335903720995682, dphi_a_st: -0.6933063703000527, bias: 0.3464855689292301}
      swing_ankle: {phi_a_sw: 0.012102023259942382, dphi_a_sw: -0.04035312239393002, bias: 0.39300692139864557}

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
    t_init: 0.4896058661529741
    learning_rates: {upper_body: 0.03893625746462043, inter_leg: 0.09174944106538518, stance_knee: 0.07102941093299654, swing_knee: 0.0685639710644407, stance_ankle: 0.0486863797062179, swing_ankle: 0.0639517932478994}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.258127959343762, dphi_b: 2.150705991661624, bias: 0.7187106083793859}
      inter_leg: {phi_il: -2.0849628504710074, dphi_il: -0.9917801969107174, bias: 1.1073118312666792}
      stance_knee: {phi_k_st: -3.1354638990522234, dphi_k_st: -1.9818304256044164, bias: 3.153717020808588}
      swing_knee: {phi_k_sw: -0.02980642142864271, dphi_k_sw: -0.2986018923641485, bias: 0.08304218094197834}
      stance_ankle: {phi_a_st: -2.9716986892397155, dphi_a_st: -0.05384490538755692, bias: -0.47188841985093116}
      swing_ankle: {phi_a_sw: -0.36151653766015895, dphi_a_sw: -0.2673135304564222, bias: 0.050095011545290155}
    init:
      upper_body: {phi_b: -0.15635676286149655, dphi_b: -1.16995269743885, bias: 0.14869766422338837}
      inter_leg: {phi_il: 0.1440001642759995, dphi_il: 0.113568293189191, bias: 0.19155949103061892}
      stance_knee: {phi_k_st: 0.31745826978318814, dphi_k_st: 0.3580815800659365, bias: -0.12565102907857795}
      swing_knee: {phi_k_sw: 0.1361574091108001, dphi_k_sw: -0.37860921346853355, bias: 0.14178542230577387}
      stance_ankle: {phi_a_st: -0.23932598098734195, dphi_a_st: -0.6920988409321926, bias: 0.34516190240158745}
      swing_ankle: {phi_a_sw: -0.020773176568456116, dphi_a_sw: -0.033217348951819256, bias: 0.3366037216411045}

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
    t_init: 0.4348843148606393
    learning_rates: {upper_body: 0.08220108457988097, inter_leg: 0.20749768408799907, stance_knee: 0.13182667626615646, swing_knee: 0.05670436315306848, stance_ankle: 0.07142080341989102, swing_ankle: 0.15256305761280536}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2160262045446193, dphi_b: 2.2751490586323273, bias: 0.6860962295957851}
      inter_leg: {phi_il: -2.0852755587860115, dphi_il: -1.0015225472308482, bias: 1.1297518006751741}
      stance_knee: {phi_k_st: -3.0993169200971815, dphi_k_st: -1.9923227153902043, bias: 3.180318803907932}
      swing_knee: {phi_k_sw: -0.04509377217328059, dphi_k_sw: -0.27900597582288095, bias: 0.07354188690304257}
      stance_ankle: {phi_a_st: -2.969406957093975, dphi_a_st: -0.0688720219258506, bias: -0.47629690588535406}
      swing_ankle: {phi_a_sw: -0.34414448654566615, dphi_a_sw: -0.25179040275222214, bias: 0.07168563660795366}
    init:
      upper_body: {phi_b: -0.12360689493452179, dphi_b: -1.1467828052632818, bias: 0.10163883388103384}
      inter_leg: {phi_il: 0.1406528890523818, dphi_il: 0.11023093804228819, bias: 0.16265715535485054}
      stance_knee: {phi_k_st: 0.3447272349209842, dphi_k_st: 0.3564706077807277, bias: -0.09631606284982365}
      swing_knee: {phi_k_sw: 0.1344128643965965, dphi_k_sw: -0.3157092401063494, bias: 0.14944611266647623}
      stance_ankle: {phi_a_st: -0.24115993442372854, dphi_a_st: -0.6897236159736411, bias: 0.3267942389712135}
      swing_ankle: {phi_a_sw: -0.03593774733064755, dphi_a_sw: -0.04198801803306613, bias: 0.3836076911767344}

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
    t_init: 0.4776713162595235
    learning_rates: {upper_body: 0.2156131727716776, inter_leg: 0.09146147823711634, stance_knee: 0.13331473355213821, swing_knee: 0.03430487172407762, stance_ankle: 0.10643235887063321, swing_ankle: 0.1701421976250271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2428072534367818, dphi_b: 2.2942365561774385, bias: 0.7326820637782506}
      inter_leg: {phi_il: -2.0216593848103335, dphi_il: -1.0542236479008722, bias: 1.1467884818870002}
      stance_knee: {phi_k_st: -3.0868733132435127, dphi_k_st: -2.0274517419626883, bias: 3.1590124933458936}
      swing_knee: {phi_k_sw: -0.03451756047114509, dphi_k_sw: -0.2739785275708193, bias: 0.06477306849541242}
      stance_ankle: {phi_a_st: -2.933974504349177, dphi_a_st: -0.04052713315421141, bias: -0.494546667773204}
      swing_ankle: {phi_a_sw: -0.3409231197697144, dphi_a_sw: -0.26122081118772644, bias: 0.08326714996400847}
    init:
      upper_body: {phi_b: -0.12193557680636113, dphi_b: -1.1779116094880875, bias: 0.15270362088246806}
      inter_leg: {phi_il: 0.15104903098492647, dphi_il: 0.11449460475497446, bias: 0.15560731030545233}
      stance_knee: {phi_k_st: 0.4102738559213375, dphi_k_st: 0.3518679211317264, bias: -0.1477170025182324}
      swing_knee: {phi_k_sw: 0.08876731995036186, dphi_k_sw: -0.2794698887514059, bias: 0.15195342791950028}
      stance_ankle: {phi_a_st: -0.38530659747067725, dphi_a_st: -0.6857411627453269, bias: 0.3743736684741321}
      swing_ankle: {phi_a_sw: -0.05415551533763835, dphi_a_sw: -0.0011381266235660076, bias: 0.3975835313612156}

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
    t_init: 0.44555304306029403
    learning_rates: {upper_body: 0.34962587159551595, inter_leg: 0.004079292514168804, stance_knee: 0.45965894845399047, swing_knee: 0.049636922014231526, stance_ankle: 0.04506748063840309, swing_ankle: 0.12383565603431446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2168358477903094, dphi_b: 2.200327622536543, bias: 0.6977152675677427}
      inter_leg: {phi_il: -2.111693757996949, dphi_il: -1.057394264555859, bias: 1.1418267777025812}
      stance_knee: {phi_k_st: -3.1041052948258496, dphi_k_st: -2.0151597878195933, bias: 3.2054637157475057}
      swing_knee: {phi_k_sw: -0.06500144574670841, dphi_k_sw: -0.26280370872258424, bias: 0.07111607816484233}
      stance_ankle: {phi_a_st: -2.968873288883059, dphi_a_st: -0.06992717059948374, bias: -0.48819808579282054}
      swing_ankle: {phi_a_sw: -0.33324656174540257, dphi_a_sw: -0.22973572842773626, bias: 0.07935674641258439}
    init:
      upper_body: {phi_b: -0.17267548223238366, dphi_b: -1.1472920355988379, bias: 0.11127515544585581}
      inter_leg: {phi_il: 0.15388951297783307, dphi_il: 0.08600050163671895, bias: 0.1788354674390473}
      stance_knee: {phi_k_st: 0.3161059558041631, dphi_k_st: 0.32850528672243295, bias: -0.12105694506256241}
      swing_knee: {phi_k_sw: 0.062093925511376914, dphi_k_sw: -0.3268177792824264, bias: 0.14974355090901928}
      stance_ankle: {phi_a_st: -0.25707621003834885, dphi_a_st: -0.698601717218174, bias: 0.326673691258567}
      swing_ankle: {phi_a_sw: 0.007168044136659489, dphi_a_sw: -0.03056663067241468, bias: 0.4043952498875561}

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
    t_init: 0.51545546953296
    learning_rates: {upper_body: 0.013198908020475256, inter_leg: 0.028770837540790628, stance_knee: 0.16615545518787528, swing_knee: 0.006021603201538283, stance_ankle: 0.04758347161314133, swing_ankle: 0.16042700779634936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2419699880309023, dphi_b: 2.1476597618884012, bias: 0.7336890416044154}
      inter_leg: {phi_il: -2.0260207111817836, dphi_il: -1.059491161554377, bias: 1.143552962903996}
      stance_knee: {phi_k_st: -3.1098769713886796, dphi_k_st: -1.9823847293402967, bias: 3.1491638906566273}
      swing_knee: {phi_k_sw: -0.035529390993958965, dphi_k_sw: -0.2723366899994773, bias: 0.06374705780156666}
      stance_ankle: {phi_a_st: -2.932617959870468, dphi_a_st: -0.056070911297961976, bias: -0.4894313645174201}
      swing_ankle: {phi_a_sw: -0.3588277651675711, dphi_a_sw: -0.2622811811351842, bias: 0.07325848393169329}
    init:
      upper_body: {phi_b: -0.12177400533201783, dphi_b: -1.1622920657662568, bias: 0.15316713067474663}
      inter_leg: {phi_il: 0.1438135475517803, dphi_il: 0.11526709154840536, bias: 0.15004486141712225}
      stance_knee: {phi_k_st: 0.4225861258893293, dphi_k_st: 0.367903091058858, bias: -0.144487238526909}
      swing_knee: {phi_k_sw: 0.09082599621789521, dphi_k_sw: -0.2822274518147837, bias: 0.15179131744314142}
      stance_ankle: {phi_a_st: -0.3787921004760694, dphi_a_st: -0.6895287066711748, bias: 0.3682325344453849}
      swing_ankle: {phi_a_sw: -0.050653411357447886, dphi_a_sw: -7.689272035722814e-05, bias: 0.3960075290223772}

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
    t_init: 0.6095875691902598
    learning_rates: {upper_body: 0.09090196265022117, inter_leg: 0.08114952196539947, stance_knee: 0.1013263928398881, swing_knee: 0.05302228615277456, stance_ankle: 0.21999027333874463, swing_ankle: 0.10328895917718262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1992632383981903, dphi_b: 2.2595870773048587, bias: 0.7342499694478627}
      inter_leg: {phi_il: -2.018093579436286, dphi_il: -1.0344252480112253, bias: 1.1680260117259362}
      stance_knee: {phi_k_st: -3.0940900658723915, dphi_k_st: -1.985860214186266, bias: 3.174227580768638}
      swing_knee: {phi_k_sw: -0.06392920455061109, dphi_k_sw: -0.2635221252268988, bias: 0.06251269645720317}
      stance_ankle: {phi_a_st: -3.0634111349230415, dphi_a_st: -0.05365678718450744, bias: -0.460678371821419}
      swing_ankle: {phi_a_sw: -0.35094557505820484, dphi_a_sw: -0.2334810235964189, bias: 0.11831438151721743}
    init:
      upper_body: {phi_b: -0.1426586812084893, dphi_b: -1.1535050559061544, bias: 0.12725100044558912}
      inter_leg: {phi_il: 0.13498685873873037, dphi_il: 0.09551700772039343, bias: 0.18883994476863503}
      stance_knee: {phi_k_st: 0.37166321334804675, dphi_k_st: 0.3480882666215805, bias: -0.14718378625603373}
      swing_knee: {phi_k_sw: 0.06476046510584832, dphi_k_sw: -0.28590011007882576, bias: 0.1508868387485142}
      stance_ankle: {phi_a_st: -0.23965750052505502, dphi_a_st: -0.7018199745533564, bias: 0.34875818459159924}
      swing_ankle: {phi_a_sw: 0.0020154319815194636, dphi_a_sw: 0.009088302822006514, bias: 0.3936994083300828}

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
    t_init: 0.5308803990778127
    learning_rates: {upper_body: 0.015575305268735573, inter_leg: 0.19846740616606554, stance_knee: 0.13410161248343289, swing_knee: 0.10330061135947753, stance_ankle: 0.13990977173012142, swing_ankle: 0.01710211651278573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.206927172451886, dphi_b: 2.1806313976544383, bias: 0.6642308785107851}
      inter_leg: {phi_il: -2.09820777677142, dphi_il: -1.0278710815912002, bias: 1.129031443091215}
      stance_knee: {phi_k_st: -3.1186575291069967, dphi_k_st: -1.9998473582236518, bias: 3.1710300386345875}
      swing_knee: {phi_k_sw: -0.04364486259859262, dphi_k_sw: -0.27679217682023466, bias: 0.049252527150653785}
      stance_ankle: {phi_a_st: -3.057017327661799, dphi_a_st: -0.0881964522895621, bias: -0.4750350696024297}
      swing_ankle: {phi_a_sw: -0.3754925089957155, dphi_a_sw: -0.2577846764535937, bias: 0.0763449523863664}
    init:
      upper_body: {phi_b: -0.13908368685615174, dphi_b: -1.1894169297520238, bias: 0.1021332498907533}
      inter_leg: {phi_il: 0.1563148528026622, dphi_il: 0.1264946032341386, bias: 0.1668139725481412}
      stance_knee: {phi_k_st: 0.2760170284797421, dphi_k_st: 0.34662083353231027, bias: -0.12444082076655086}
      swing_knee: {phi_k_sw: 0.14250733467370036, dphi_k_sw: -0.291590326859289, bias: 0.12456582953218791}
      stance_ankle: {phi_a_st: -0.24404799231492863, dphi_a_st: -0.6716706008840347, bias: 0.33547573658455715}
      swing_ankle: {phi_a_sw: -0.01495291252047963, dphi_a_sw: -0.043851363983363686, bias: 0.3736541855922952}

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
    t_init: 0.5866709632855172
    learning_rates: {upper_body: 0.03731900519987026, inter_leg: 0.08114952196539947, stance_knee: 0.2262684007519015, swing_knee: 0.05302228615277456, stance_ankle: 0.007874179862978, swing_ankle: 0.10328895917718262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.199884346241758, dphi_b: 2.2595870773048587, bias: 0.7342499694478627}
      inter_leg: {phi_il: -2.018093579436286, dphi_il: -1.0344252480112253, bias: 1.1680260117259362}
      stance_knee: {phi_k_st: -3.0940900658723915, dphi_k_st: -1.9986915561211969, bias: 3.169836164279921}
      swing_knee: {phi_k_sw: -0.057284692701445955, dphi_k_sw: -0.2559476140727059, bias: 0.06251269645720317}
      stance_ankle: {phi_a_st: -2.9690018429665197, dphi_a_st: -0.06881664210876906, bias: -0.4603481696351111}
      swing_ankle: {phi_a_sw: -0.35465857084480884, dphi_a_sw: -0.2334810235964189, bias: 0.12482638542344308}
    init:
      upper_body: {phi_b: -0.14210504022053305, dphi_b: -1.1535050559061544, bias: 0.12725100044558912}
      inter_leg: {phi_il: 0.13498685873873037, dphi_il: 0.09551700772039343, bias: 0.18883994476863503}
      stance_knee: {phi_k_st: 0.37166321334804675, dphi_k_st: 0.36053448386489517, bias: -0.15430201638340427}
      swing_knee: {phi_k_sw: 0.08679580767629748, dphi_k_sw: -0.29434383547160836, bias: 0.1508868387485142}
      stance_ankle: {phi_a_st: -0.2402624438665419, dphi_a_st: -0.6913473901739375, bias: 0.34924075879606725}
      swing_ankle: {phi_a_sw: -0.003457283213173387, dphi_a_sw: 0.009088302822006514, bias: 0.3858448811288958}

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
    t_init: 0.7237797850098485
    learning_rates: {upper_body: 0.12127334578708887, inter_leg: 0.002889283799190394, stance_knee: 0.2911116529646532, swing_knee: 0.04366315758447936, stance_ankle: 0.1918614362811495, swing_ankle: 0.18134287731935506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2117032393845546, dphi_b: 2.2015920648122327, bias: 0.6691542379915415}
      inter_leg: {phi_il: -2.0395607119392922, dphi_il: -1.0823617279555593, bias: 1.1944087744263892}
      stance_knee: {phi_k_st: -3.0938329564958114, dphi_k_st: -1.9345464005028274, bias: 3.1619767271873083}
      swing_knee: {phi_k_sw: -0.05022173022601037, dphi_k_sw: -0.2604902455748603, bias: 0.053026008644728596}
      stance_ankle: {phi_a_st: -2.971319110263758, dphi_a_st: -0.044187235909268034, bias: -0.48105561294156507}
      swing_ankle: {phi_a_sw: -0.33666882937241055, dphi_a_sw: -0.20820077182544297, bias: 0.09566711301424667}
    init:
      upper_body: {phi_b: -0.15084334647689396, dphi_b: -1.1722884061296666, bias: 0.09720651884119909}
      inter_leg: {phi_il: 0.10209046615516881, dphi_il: 0.08556429030732841, bias: 0.1138158598523554}
      stance_knee: {phi_k_st: 0.3283086233989367, dphi_k_st: 0.3582542955944517, bias: -0.0863014077089522}
      swing_knee: {phi_k_sw: 0.09734296900256201, dphi_k_sw: -0.28251960699289397, bias: 0.1314828634256607}
      stance_ankle: {phi_a_st: -0.29620326028236965, dphi_a_st: -0.7071090443200853, bias: 0.36637601064365716}
      swing_ankle: {phi_a_sw: -0.057290962159471624, dphi_a_sw: -0.03253347237668808, bias: 0.32737612868024474}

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
    t_init: 0.6689199222282496
    learning_rates: {upper_body: 0.016375278932518444, inter_leg: 0.13845073649721273, stance_knee: 0.20952503130314223, swing_knee: 0.0022916056805217105, stance_ankle: 0.01603037515110596, swing_ankle: 0.1728704553310102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1574662437193244, dphi_b: 2.1920523636346694, bias: 0.6703856723429823}
      inter_leg: {phi_il: -2.0375116817353245, dphi_il: -1.0834649550390103, bias: 1.1789829410863684}
      stance_knee: {phi_k_st: -3.12193301440772, dphi_k_st: -1.9954376637997273, bias: 3.1725863524947795}
      swing_knee: {phi_k_sw: -0.04178255161791795, dphi_k_sw: -0.26454903907749555, bias: 0.06117041415541877}
      stance_ankle: {phi_a_st: -2.976050369685713, dphi_a_st: -0.06425439325063316, bias: -0.4791420377551017}
      swing_ankle: {phi_a_sw: -0.31452473781932777, dphi_a_sw: -0.21100542806840178, bias: 0.10333907590609467}
    init:
      upper_body: {phi_b: -0.1600555846042573, dphi_b: -1.1771866101785073, bias: 0.08310308287735958}
      inter_leg: {phi_il: 0.10424974017993528, dphi_il: 0.09245975757038444, bias: 0.11159604715597578}
      stance_knee: {phi_k_st: 0.3251656183947252, dphi_k_st: 0.3327622378276188, bias: -0.0857017965110652}
      swing_knee: {phi_k_sw: 0.08628845522489066, dphi_k_sw: -0.28193734317153774, bias: 0.15315602619682}
      stance_ankle: {phi_a_st: -0.2855639485259376, dphi_a_st: -0.7021678046605332, bias: 0.3722521128626892}
      swing_ankle: {phi_a_sw: -0.07290581627424181, dphi_a_sw: -0.07326536697855546, bias: 0.3998283356369939}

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
    t_init: 0.5520354520142166
    learning_rates: {upper_body: 0.031496945644391705, inter_leg: 0.26937671842405647, stance_knee: 0.12301183833868419, swing_knee: 0.08436580945325346, stance_ankle: 0.28055504388266267, swing_ankle: 0.2934001160207407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.170582485085691, dphi_b: 2.18305265992584, bias: 0.6778433823189588}
      inter_leg: {phi_il: -2.028549274718671, dphi_il: -1.060208070726097, bias: 1.154129090128796}
      stance_knee: {phi_k_st: -3.092741767152074, dphi_k_st: -1.9864799919672698, bias: 3.1380453717481136}
      swing_knee: {phi_k_sw: -0.04513113672075467, dphi_k_sw: -0.27163734247476845, bias: 0.06362801321860181}
      stance_ankle: {phi_a_st: -3.0404224184474833, dphi_a_st: -0.043002433284334014, bias: -0.4842025611545891}
      swing_ankle: {phi_a_sw: -0.3486765177889892, dphi_a_sw: -0.21510648224606524, bias: 0.04179741487843659}
    init:
      upper_body: {phi_b: -0.16047783432027185, dphi_b: -1.1706252365203926, bias: 0.13010585552873452}
      inter_leg: {phi_il: 0.07073641082973073, dphi_il: 0.10372203549212121, bias: 0.22644764891177296}
      stance_knee: {phi_k_st: 0.4414598304183587, dphi_k_st: 0.3331212246932181, bias: -0.15020182038255997}
      swing_knee: {phi_k_sw: 0.08062084259984939, dphi_k_sw: -0.331920416980377, bias: 0.14574337189227324}
      stance_ankle: {phi_a_st: -0.24398360291087712, dphi_a_st: -0.6955050191198932, bias: 0.37217718160742985}
      swing_ankle: {phi_a_sw: 0.011849917816660704, dphi_a_sw: -0.023623438447095284, bias: 0.34240115671809107}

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
    t_init: 0.5730850353720848
    learning_rates: {upper_body: 0.144356401840215, inter_leg: 0.03744843755960933, stance_knee: 0.0032024611343227684, swing_knee: 0.020669443159715976, stance_ankle: 0.439364608253721, swing_ankle: 0.10490658264109025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1972851454016225, dphi_b: 2.254994067968894, bias: 0.6932861641117156}
      inter_leg: {phi_il: -2.021052018374533, dphi_il: -1.0224271609001097, bias: 1.1215048685470963}
      stance_knee: {phi_k_st: -3.1146563581157456, dphi_k_st: -1.9830844481296344, bias: 3.172143995375106}
      swing_knee: {phi_k_sw: -0.05162913922817521, dphi_k_sw: -0.2852626257352222, bias: 0.058301469252045844}
      stance_ankle: {phi_a_st: -3.0654446672147166, dphi_a_st: -0.09763340453605257, bias: -0.498958311043538}
      swing_ankle: {phi_a_sw: -0.3421539147005564, dphi_a_sw: -0.23186899008043138, bias: 0.0841991704981151}
    init:
      upper_body: {phi_b: -0.13857281542195904, dphi_b: -1.1494535188171617, bias: 0.11681223355165446}
      inter_leg: {phi_il: 0.13950436218592924, dphi_il: 0.1091149602664344, bias: 0.18777713018121775}
      stance_knee: {phi_k_st: 0.2777843314440039, dphi_k_st: 0.3533795515985532, bias: -0.1438400001616686}
      swing_knee: {phi_k_sw: 0.0707829549673711, dphi_k_sw: -0.3676842755106737, bias: 0.13656822527070814}
      stance_ankle: {phi_a_st: -0.21877119978316326, dphi_a_st: -0.6897181357739516, bias: 0.3373623423488341}
      swing_ankle: {phi_a_sw: -0.003048515331348594, dphi_a_sw: -0.03487745715602923, bias: 0.37422984396365816}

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
    t_init: 0.6713946691698159
    learning_rates: {upper_body: 0.07683810366446608, inter_leg: 0.084323641352077, stance_knee: 0.2993657231760782, swing_knee: 0.11983497217232596, stance_ankle: 0.1365893833831498, swing_ankle: 0.2261068579231176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.170582485085691, dphi_b: 2.1463821910680023, bias: 0.6656809687086026}
      inter_leg: {phi_il: -2.040714229718796, dphi_il: -1.0085123150661197, bias: 1.154129090128796}
      stance_knee: {phi_k_st: -3.1240897045490272, dphi_k_st: -1.9903114251540268, bias: 3.2074648921976627}
      swing_knee: {phi_k_sw: -0.04513113672075467, dphi_k_sw: -0.2616016304502633, bias: 0.059278678173555366}
      stance_ankle: {phi_a_st: -2.9765854799119014, dphi_a_st: -0.04587207294144119, bias: -0.4842025611545891}
      swing_ankle: {phi_a_sw: -0.309618835384411, dphi_a_sw: -0.2257141553926159, bias: 0.054005062859584486}
    init:
      upper_body: {phi_b: -0.16047783432027185, dphi_b: -1.184553773200504, bias: 0.09211234602494317}
      inter_leg: {phi_il: 0.10599307577342305, dphi_il: 0.12186985977220141, bias: 0.22644764891177296}
      stance_knee: {phi_k_st: 0.3158438308925408, dphi_k_st: 0.32059346321958276, bias: -0.14511123705248247}
      swing_knee: {phi_k_sw: 0.08062084259984939, dphi_k_sw: -0.2830698874300369, bias: 0.1426080667403724}
      stance_ankle: {phi_a_st: -0.2528822867348722, dphi_a_st: -0.6855012862486896, bias: 0.37217718160742985}
      swing_ankle: {phi_a_sw: -0.09312592019378643, dphi_a_sw: -0.020998869392657406, bias: 0.3911135761812579}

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
    t_init: 0.5154437188275318
    learning_rates: {upper_body: 0.28415040857790713, inter_leg: 0.11319717119135733, stance_knee: 0.25067011887357543, swing_knee: 0.13553786618931443, stance_ankle: 0.098535899319488, swing_ankle: 0.28093729297400105}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1802639383414817, dphi_b: 2.25255658015874, bias: 0.6472659252071241}
      inter_leg: {phi_il: -2.0187695845742737, dphi_il: -1.0884331346518676, bias: 1.1157568559020012}
      stance_knee: {phi_k_st: -3.0857503303009874, dphi_k_st: -1.9813442207477487, bias: 3.1612982374852763}
      swing_knee: {phi_k_sw: -0.056815558198687846, dphi_k_sw: -0.27656605194263856, bias: 0.05587048357287544}
      stance_ankle: {phi_a_st: -3.0648515109968275, dphi_a_st: -0.05865865373068293, bias: -0.47222666072331293}
      swing_ankle: {phi_a_sw: -0.33052595035698995, dphi_a_sw: -0.2585622254246059, bias: 0.08755030980749126}
    init:
      upper_body: {phi_b: -0.14611122424753806, dphi_b: -1.1508022901345984, bias: 0.11465462923107397}
      inter_leg: {phi_il: 0.14169907986460747, dphi_il: 0.07865793206003553, bias: 0.19056135153264153}
      stance_knee: {phi_k_st: 0.37125581961180204, dphi_k_st: 0.3472457040180238, bias: -0.16121259396558696}
      swing_knee: {phi_k_sw: 0.05475827784761676, dphi_k_sw: -0.36915271950526424, bias: 0.14065907418585827}
      stance_ankle: {phi_a_st: -0.22339618137829173, dphi_a_st: -0.723308354993194, bias: 0.38542093790712517}
      swing_ankle: {phi_a_sw: -0.07396869857108801, dphi_a_sw: -0.0319899456943798, bias: 0.3961097006726012}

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
    t_init: 0.5466409419409135
    learning_rates: {upper_body: 0.3312877316433438, inter_leg: 0.09794480833154565, stance_knee: 0.2649817349170065, swing_knee: 0.0863682448503231, stance_ankle: 0.18373417047233084, swing_ankle: 0.04820925252514005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.178775130153063, dphi_b: 2.1910924117973054, bias: 0.6577719843768495}
      inter_leg: {phi_il: -2.031998806231285, dphi_il: -1.0712345260417504, bias: 1.1187343107637635}
      stance_knee: {phi_k_st: -3.0904101456422994, dphi_k_st: -2.0046765825101445, bias: 3.169152860589117}
      swing_knee: {phi_k_sw: -0.05273387112540895, dphi_k_sw: -0.28988670106250425, bias: 0.051774208783585296}
      stance_ankle: {phi_a_st: -2.977199066234456, dphi_a_st: -0.06652675150994296, bias: -0.49533541515659524}
      swing_ankle: {phi_a_sw: -0.3324122063697807, dphi_a_sw: -0.2501930560730824, bias: 0.0857717937379711}
    init:
      upper_body: {phi_b: -0.16281899649749956, dphi_b: -1.1387719159240672, bias: 0.14370114305729306}
      inter_leg: {phi_il: 0.07421329091820449, dphi_il: 0.10717429217843275, bias: 0.19140343368086077}
      stance_knee: {phi_k_st: 0.3629022747978256, dphi_k_st: 0.3651610673990843, bias: -0.10429730469576502}
      swing_knee: {phi_k_sw: 0.05457469079402487, dphi_k_sw: -0.3505555519635641, bias: 0.14247359945058444}
      stance_ankle: {phi_a_st: -0.2254723605364987, dphi_a_st: -0.694397156035076, bias: 0.36687017656102106}
      swing_ankle: {phi_a_sw: -0.05841992749395462, dphi_a_sw: -0.008894232273215518, bias: 0.3977769054968345}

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
    t_init: 0.591912265478015
    learning_rates: {upper_body: 0.3582878535584071, inter_leg: 0.06441602318717614, stance_knee: 0.2077955626597931, swing_knee: 0.10853381270270739, stance_ankle: 0.19798608233860054, swing_ankle: 0.02300145712656218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1541511219910099, dphi_b: 2.186409459436396, bias: 0.6337575646757976}
      inter_leg: {phi_il: -2.0305519685510554, dphi_il: -1.085814170480432, bias: 1.11939799028307}
      stance_knee: {phi_k_st: -3.0937631236468524, dphi_k_st: -2.00974484640266, bias: 3.16148163494843}
      swing_knee: {phi_k_sw: -0.04532743274552993, dphi_k_sw: -0.2859130552080811, bias: 0.07549126440619326}
      stance_ankle: {phi_a_st: -2.9608253991785225, dphi_a_st: -0.04896249552744704, bias: -0.5098031743617384}
      swing_ankle: {phi_a_sw: -0.33216955596695447, dphi_a_sw: -0.2559010366271604, bias: 0.05007712867796962}
    init:
      upper_body: {phi_b: -0.17206125189819108, dphi_b: -1.122456545719651, bias: 0.15511793826994671}
      inter_leg: {phi_il: 0.06960226742780103, dphi_il: 0.12456594138223707, bias: 0.18784396473538714}
      stance_knee: {phi_k_st: 0.36282627301074144, dphi_k_st: 0.3763718931098419, bias: -0.09040677090357585}
      swing_knee: {phi_k_sw: 0.056541406664051184, dphi_k_sw: -0.3468472227599505, bias: 0.13571569661810878}
      stance_ankle: {phi_a_st: -0.1961044580692489, dphi_a_st: -0.6913176167492827, bias: 0.35901127809448685}
      swing_ankle: {phi_a_sw: -0.05836347418679733, dphi_a_sw: -0.015040395818482299, bias: 0.41599739110235007}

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
    t_init: 0.500029050345219
    learning_rates: {upper_body: 0.3434142747191692, inter_leg: 0.272307900851154, stance_knee: 0.11219873358636195, swing_knee: 0.04263700041471864, stance_ankle: 0.17591205960353867, swing_ankle: 0.2246287036255379}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2402648243242367, dphi_b: 2.128057248847328, bias: 0.7037027180454717}
      inter_leg: {phi_il: -2.1148017964520447, dphi_il: -1.0674686682313288, bias: 1.1235244742880581}
      stance_knee: {phi_k_st: -3.0836033476371902, dphi_k_st: -1.987984414121331, bias: 3.1439433570753033}
      swing_knee: {phi_k_sw: -0.05100141145236435, dphi_k_sw: -0.290074176932222, bias: 0.08509858318091743}
      stance_ankle: {phi_a_st: -2.993154196296025, dphi_a_st: -0.0829457055204022, bias: -0.43242460683534845}
      swing_ankle: {phi_a_sw: -0.33955423169628035, dphi_a_sw: -0.24990725291528637, bias: 0.10539857389556302}
    init:
      upper_body: {phi_b: -0.1342044239971672, dphi_b: -1.1940034787241447, bias: 0.13149417417039935}
      inter_leg: {phi_il: 0.1903281075627078, dphi_il: 0.10577105490430384, bias: 0.14983576879644578}
      stance_knee: {phi_k_st: 0.2734341722683731, dphi_k_st: 0.37225885644274276, bias: -0.08698819062073632}
      swing_knee: {phi_k_sw: 0.06871943076938129, dphi_k_sw: -0.3536510085974891, bias: 0.1636152130142752}
      stance_ankle: {phi_a_st: -0.22746506640755101, dphi_a_st: -0.703075765244557, bias: 0.3294393994587662}
      swing_ankle: {phi_a_sw: -0.0636449412498283, dphi_a_sw: -0.009157690881232194, bias: 0.3948855725215801}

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
    t_init: 0.4571368556687781
    learning_rates: {upper_body: 0.34753944448773105, inter_leg: 0.3375983976063635, stance_knee: 0.1071132482084019, swing_knee: 0.15677725269150314, stance_ankle: 0.31528164688689136, swing_ankle: 0.020466238025865204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1606964297740212, dphi_b: 2.1663480214379742, bias: 0.5778866354442718}
      inter_leg: {phi_il: -2.022078739783725, dphi_il: -1.0926318824049193, bias: 1.0990532387060028}
      stance_knee: {phi_k_st: -3.113940161784745, dphi_k_st: -1.980467119780873, bias: 3.1737147809982447}
      swing_knee: {phi_k_sw: -0.059139571692865794, dphi_k_sw: -0.2642752449535952, bias: 0.06471575822134505}
      stance_ankle: {phi_a_st: -2.9381077125219606, dphi_a_st: -0.022428509830977775, bias: -0.4580691656990135}
      swing_ankle: {phi_a_sw: -0.33901000534102665, dphi_a_sw: -0.21116990953840023, bias: 0.049748414919574234}
    init:
      upper_body: {phi_b: -0.12946771925604855, dphi_b: -1.1402801333097758, bias: 0.10929881325708225}
      inter_leg: {phi_il: 0.10261310829409104, dphi_il: 0.1503744810268748, bias: 0.1941176815032004}
      stance_knee: {phi_k_st: 0.28169801059574096, dphi_k_st: 0.33111060328676595, bias: -0.11740969917568211}
      swing_knee: {phi_k_sw: 0.11460746995359265, dphi_k_sw: -0.2872628327210014, bias: 0.12289732744807463}
      stance_ankle: {phi_a_st: -0.30205363389565415, dphi_a_st: -0.6855116331371344, bias: 0.26002244459690993}
      swing_ankle: {phi_a_sw: -0.04579181633958746, dphi_a_sw: -0.03868296195810404, bias: 0.41697202088528507}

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
    t_init: 0.4366744053504062
    learning_rates: {upper_body: 0.2953976913889126, inter_leg: 0.3009302838450731, stance_knee: 0.09478935880633861, swing_knee: 0.10802298904204163, stance_ankle: 0.2735423085729558, swing_ankle: 0.12631668521714653}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1417695775675418, dphi_b: 2.140744788467919, bias: 0.5523009836546519}
      inter_leg: {phi_il: -2.008356053980313, dphi_il: -1.1446035248623627, bias: 1.1146313090798758}
      stance_knee: {phi_k_st: -3.1164186260341165, dphi_k_st: -1.9767399143275215, bias: 3.177026622672616}
      swing_knee: {phi_k_sw: -0.06115415310311383, dphi_k_sw: -0.25782454545557626, bias: 0.06028686229275519}
      stance_ankle: {phi_a_st: -2.9375674724738348, dphi_a_st: -0.009129953795170023, bias: -0.44508727171929474}
      swing_ankle: {phi_a_sw: -0.3320716935565936, dphi_a_sw: -0.20703091220394085, bias: 0.04122449723709589}
    init:
      upper_body: {phi_b: -0.12235466594484558, dphi_b: -1.150508399179026, bias: 0.10948356485633493}
      inter_leg: {phi_il: 0.10618157876614531, dphi_il: 0.18082569295867237, bias: 0.21544453207740774}
      stance_knee: {phi_k_st: 0.2774352964403216, dphi_k_st: 0.3345304613012088, bias: -0.117888510948922}
      swing_knee: {phi_k_sw: 0.1269949392252129, dphi_k_sw: -0.2814459357203525, bias: 0.1154732417102028}
      stance_ankle: {phi_a_st: -0.3092539223121391, dphi_a_st: -0.6907040959432602, bias: 0.23825081507219006}
      swing_ankle: {phi_a_sw: -0.04621342906971238, dphi_a_sw: -0.03197792392036856, bias: 0.4150825274573795}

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
    t_init: 0.6751665910952892
    learning_rates: {upper_body: 0.0914945818499542, inter_leg: 0.30843749715105784, stance_knee: 0.20323007745955196, swing_knee: 0.061048861130360794, stance_ankle: 0.36208177027740496, swing_ankle: 0.1909886505213147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2513951105530723, dphi_b: 2.1791452350070415, bias: 0.6713994428951201}
      inter_leg: {phi_il: -2.1127473051132917, dphi_il: -1.0016143386377596, bias: 1.1190791990470337}
      stance_knee: {phi_k_st: -3.059312512433417, dphi_k_st: -1.9963833714067822, bias: 3.1637427236457176}
      swing_knee: {phi_k_sw: -0.06002868932101756, dphi_k_sw: -0.27140072544923083, bias: 0.06565266054019939}
      stance_ankle: {phi_a_st: -2.953313813137026, dphi_a_st: -0.06575981140890307, bias: -0.4323348111081374}
      swing_ankle: {phi_a_sw: -0.3184277459427366, dphi_a_sw: -0.13850894644373507, bias: 0.06712017363072971}
    init:
      upper_body: {phi_b: -0.15376187439616976, dphi_b: -1.1726227039482564, bias: 0.11335899808174056}
      inter_leg: {phi_il: 0.18171057336094107, dphi_il: 0.11113801071847532, bias: 0.16256518257963806}
      stance_knee: {phi_k_st: 0.34226924084914034, dphi_k_st: 0.3494380538052372, bias: -0.15132620473660313}
      swing_knee: {phi_k_sw: 0.13309239791094768, dphi_k_sw: -0.2943134694725533, bias: 0.15226753319276992}
      stance_ankle: {phi_a_st: -0.3082852778952414, dphi_a_st: -0.6594439663207508, bias: 0.35608666819646156}
      swing_ankle: {phi_a_sw: -0.04256703576140265, dphi_a_sw: -0.03144212244024341, bias: 0.3573460494464092}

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
    t_init: 0.5721394420331987
    learning_rates: {upper_body: 0.11331031407977357, inter_leg: 0.39889934801586285, stance_knee: 0.22281435389706042, swing_knee: 0.08231143907762717, stance_ankle: 0.26278053928097445, swing_ankle: 0.29753681267649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2501100872086792, dphi_b: 2.1794002724743784, bias: 0.670841560359593}
      inter_leg: {phi_il: -2.135635219973455, dphi_il: -1.0272804167504295, bias: 1.0969077782920564}
      stance_knee: {phi_k_st: -3.045875526081194, dphi_k_st: -2.005860473765727, bias: 3.1793914590687558}
      swing_knee: {phi_k_sw: -0.04238533420555875, dphi_k_sw: -0.2718518671693091, bias: 0.06193982122970054}
      stance_ankle: {phi_a_st: -2.9627823512927085, dphi_a_st: -0.06815803171957753, bias: -0.4829695086271441}
      swing_ankle: {phi_a_sw: -0.3332408014453872, dphi_a_sw: -0.25945805006361733, bias: 0.08228672991113999}
    init:
      upper_body: {phi_b: -0.15734383486074618, dphi_b: -1.1738027051754463, bias: 0.11245661666054896}
      inter_leg: {phi_il: 0.17982648115131877, dphi_il: 0.12575922754071722, bias: 0.26302321832880404}
      stance_knee: {phi_k_st: 0.3802466609390361, dphi_k_st: 0.30881453294346267, bias: -0.15764680634313993}
      swing_knee: {phi_k_sw: 0.1476782526620418, dphi_k_sw: -0.2914145688737046, bias: 0.1156313641995914}
      stance_ankle: {phi_a_st: -0.3376874591847577, dphi_a_st: -0.7299284204817367, bias: 0.3141421011537476}
      swing_ankle: {phi_a_sw: -0.03462121589775325, dphi_a_sw: -0.029974151579623128, bias: 0.36781871620376}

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
    t_init: 0.4965830666195592
    learning_rates: {upper_body: 0.29345589598949395, inter_leg: 0.3234400207592471, stance_knee: 0.08212740415734764, swing_knee: 0.10972126104624999, stance_ankle: 0.2875713299026939, swing_ankle: 0.0004443847308323503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.263181913932903, dphi_b: 2.138559135424542, bias: 0.6971158232970764}
      inter_leg: {phi_il: -2.002496899339965, dphi_il: -1.0077321406740762, bias: 1.0924546708721494}
      stance_knee: {phi_k_st: -3.1147142272627946, dphi_k_st: -1.9911606484067634, bias: 3.1602885124223254}
      swing_knee: {phi_k_sw: -0.052615354178226784, dphi_k_sw: -0.24772316297358085, bias: 0.07254383351571614}
      stance_ankle: {phi_a_st: -2.952264099268083, dphi_a_st: -0.0044264765742968015, bias: -0.44320805989107914}
      swing_ankle: {phi_a_sw: -0.3457277640308586, dphi_a_sw: -0.2182778620300652, bias: 0.04077992988873466}
    init:
      upper_body: {phi_b: -0.16455377054888815, dphi_b: -1.1411453191146965, bias: 0.1441382438671777}
      inter_leg: {phi_il: 0.11872904489254248, dphi_il: 0.19709222179080996, bias: 0.13954957134530152}
      stance_knee: {phi_k_st: 0.2693052218190745, dphi_k_st: 0.3709176449575753, bias: -0.1478784385764118}
      swing_knee: {phi_k_sw: 0.14609889783382343, dphi_k_sw: -0.2750656354932899, bias: 0.12630852732905865}
      stance_ankle: {phi_a_st: -0.3166834499889088, dphi_a_st: -0.6855319298433585, bias: 0.3319630032951948}
      swing_ankle: {phi_a_sw: -0.0731347520357708, dphi_a_sw: -0.032993722771619084, bias: 0.41305703098093344}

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
    t_init: 0.4644915613097666
    learning_rates: {upper_body: 0.039026194943536006, inter_leg: 0.1175007624017355, stance_knee: 0.19808711133348095, swing_knee: 0.1848228081208175, stance_ankle: 0.29165799675947734, swing_ankle: 0.03815423071462434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2623446929176874, dphi_b: 2.2333511122072984, bias: 0.670056977052092}
      inter_leg: {phi_il: -2.004558716501155, dphi_il: -1.0070416935566475, bias: 1.0913330081221297}
      stance_knee: {phi_k_st: -3.109579003698291, dphi_k_st: -1.9743474872166533, bias: 3.1920146920648724}
      swing_knee: {phi_k_sw: -0.048376709252975145, dphi_k_sw: -0.21911112712743716, bias: 0.06052410972327102}
      stance_ankle: {phi_a_st: -2.952836096773859, dphi_a_st: -0.007457731585935415, bias: -0.44072176928420076}
      swing_ankle: {phi_a_sw: -0.36515871528194377, dphi_a_sw: -0.22022309488494704, bias: 0.06408551891010213}
    init:
      upper_body: {phi_b: -0.16505054807244174, dphi_b: -1.1402255695871932, bias: 0.1256855627737731}
      inter_leg: {phi_il: 0.11976390372577209, dphi_il: 0.18565772020623852, bias: 0.13427176097940616}
      stance_knee: {phi_k_st: 0.2713392603137678, dphi_k_st: 0.33527433024633013, bias: -0.1609194903172254}
      swing_knee: {phi_k_sw: 0.1300165350346486, dphi_k_sw: -0.2927114658051301, bias: 0.15477863566186395}
      stance_ankle: {phi_a_st: -0.30714169536446734, dphi_a_st: -0.7263995928617415, bias: 0.3216515415992999}
      swing_ankle: {phi_a_sw: -0.044476689978295986, dphi_a_sw: -0.03560028424978895, bias: 0.3745273403043413}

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
    t_init: 0.3941571364147518
    learning_rates: {upper_body: 0.06143948743436596, inter_leg: 0.10530923761705989, stance_knee: 0.2334892949389484, swing_knee: 0.009517775486624604, stance_ankle: 0.4298737548410331, swing_ankle: 0.35173310322007173}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2150191068848852, dphi_b: 2.1737174620187716, bias: 0.6855701910242213}
      inter_leg: {phi_il: -2.113018925941299, dphi_il: -1.0144988421831624, bias: 1.1541102315019178}
      stance_knee: {phi_k_st: -3.071243086569654, dphi_k_st: -1.9832661359912631, bias: 3.141880233093104}
      swing_knee: {phi_k_sw: -0.04110875079860999, dphi_k_sw: -0.28751868816630927, bias: 0.05984459268275273}
      stance_ankle: {phi_a_st: -2.98587152410661, dphi_a_st: -0.01644367552833658, bias: -0.5445010919749791}
      swing_ankle: {phi_a_sw: -0.3216248346062924, dphi_a_sw: -0.19752898349301876, bias: 0.05201709273894516}
    init:
      upper_body: {phi_b: -0.15097853075325646, dphi_b: -1.1595705209141682, bias: 0.169991765996022}
      inter_leg: {phi_il: 0.18069152239675768, dphi_il: 0.1341252711085934, bias: 0.21791801586084186}
      stance_knee: {phi_k_st: 0.36575338297294196, dphi_k_st: 0.3521428119472225, bias: -0.15011889873819892}
      swing_knee: {phi_k_sw: 0.15972708610677774, dphi_k_sw: -0.34890174818912817, bias: 0.1464562210765869}
      stance_ankle: {phi_a_st: -0.20959149392456125, dphi_a_st: -0.722293851029279, bias: 0.4206895504326763}
      swing_ankle: {phi_a_sw: 0.04172653454135124, dphi_a_sw: 0.029385671779329277, bias: 0.3895830008553778}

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
    t_init: 0.4525344054708306
    learning_rates: {upper_body: 0.2595978579760337, inter_leg: 0.02270648379823735, stance_knee: 0.04071612869278821, swing_knee: 0.04763821239533889, stance_ankle: 0.3888127475316225, swing_ankle: 0.326810183153184}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2792495752997806, dphi_b: 2.166468803613766, bias: 0.7195112109017727}
      inter_leg: {phi_il: -2.0309893208964813, dphi_il: -1.0208594179008497, bias: 1.147876451104027}
      stance_knee: {phi_k_st: -3.1234436975441944, dphi_k_st: -1.9968487256764578, bias: 3.168980578222984}
      swing_knee: {phi_k_sw: -0.05657451319295292, dphi_k_sw: -0.2482660398999006, bias: 0.0727209110982099}
      stance_ankle: {phi_a_st: -2.9593695373976976, dphi_a_st: 0.01133723645493771, bias: -0.4650427361811353}
      swing_ankle: {phi_a_sw: -0.3453518022310837, dphi_a_sw: -0.21633824008212396, bias: 0.03549315958590449}
    init:
      upper_body: {phi_b: -0.1723701669346975, dphi_b: -1.1655390245048132, bias: 0.13362502142817775}
      inter_leg: {phi_il: 0.16402020378213186, dphi_il: 0.13951896993299304, bias: 0.16832742658514835}
      stance_knee: {phi_k_st: 0.29057861022408066, dphi_k_st: 0.3700589405714071, bias: -0.14520531959225377}
      swing_knee: {phi_k_sw: 0.14614855452109493, dphi_k_sw: -0.2796144423772777, bias: 0.17180452759620735}
      stance_ankle: {phi_a_st: -0.33295188538671794, dphi_a_st: -0.6886393731364622, bias: 0.4060133451645425}
      swing_ankle: {phi_a_sw: -0.07130715385418025, dphi_a_sw: -0.028844045223689174, bias: 0.41420075252300004}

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
    t_init: 0.6419005383914881
    learning_rates: {upper_body: 0.28735407364401144, inter_leg: 0.13028835992828164, stance_knee: 0.19167913367098902, swing_knee: 0.11371945740427211, stance_ankle: 0.3716948160616544, swing_ankle: 0.28289377842814906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2558200814136626, dphi_b: 2.277776602467465, bias: 0.6709062976247614}
      inter_leg: {phi_il: -2.040637022111282, dphi_il: -0.9983080646471225, bias: 1.1541871141486686}
      stance_knee: {phi_k_st: -3.046604190942714, dphi_k_st: -1.9871630407397969, bias: 3.1399228905558823}
      swing_knee: {phi_k_sw: -0.05358442777953265, dphi_k_sw: -0.18717974993718844, bias: 0.06359947550193296}
      stance_ankle: {phi_a_st: -2.937650007108843, dphi_a_st: -0.026551442517063182, bias: -0.4749481260774216}
      swing_ankle: {phi_a_sw: -0.3581991654167224, dphi_a_sw: -0.16520585733488707, bias: 0.05325457807707758}
    init:
      upper_body: {phi_b: -0.16872899249216605, dphi_b: -1.1326986389794809, bias: 0.12019601458282693}
      inter_leg: {phi_il: 0.13739970313904257, dphi_il: 0.11600843435361155, bias: 0.19558176012546527}
      stance_knee: {phi_k_st: 0.3853121316974655, dphi_k_st: 0.348002030146394, bias: -0.07005886651332525}
      swing_knee: {phi_k_sw: 0.1791824784793649, dphi_k_sw: -0.2813825068788555, bias: 0.14074256731091844}
      stance_ankle: {phi_a_st: -0.34207238796712425, dphi_a_st: -0.6144350940068772, bias: 0.39746514790549314}
      swing_ankle: {phi_a_sw: -0.04779012186092885, dphi_a_sw: 0.025791817776395453, bias: 0.3608080299720091}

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
    t_init: 0.49031171390630585
    learning_rates: {upper_body: 0.21644296857347342, inter_leg: 0.18419786217681308, stance_knee: 0.010283746702799128, swing_knee: 0.11895533277155518, stance_ankle: 0.3208064354278675, swing_ankle: 0.31151737588299705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2287340285698984, dphi_b: 2.1989756164945513, bias: 0.6596087045451083}
      inter_leg: {phi_il: -2.0444288741188563, dphi_il: -1.0160408777188776, bias: 1.1328294509562025}
      stance_knee: {phi_k_st: -3.0300115224979605, dphi_k_st: -1.9848967682677563, bias: 3.1186972896908327}
      swing_knee: {phi_k_sw: -0.04978219716303701, dphi_k_sw: -0.26674461808449085, bias: 0.059889046001085335}
      stance_ankle: {phi_a_st: -3.0052311885571603, dphi_a_st: -0.024315159743206846, bias: -0.5292858937490726}
      swing_ankle: {phi_a_sw: -0.36878610311612575, dphi_a_sw: -0.2606304204482165, bias: 0.042486698698063055}
    init:
      upper_body: {phi_b: -0.14277517674126977, dphi_b: -1.2193082454188653, bias: 0.16169323455346765}
      inter_leg: {phi_il: 0.1584751507724227, dphi_il: 0.12052813134252158, bias: 0.18132201925807692}
      stance_knee: {phi_k_st: 0.3628997669081664, dphi_k_st: 0.37224287176821785, bias: -0.1334444099211948}
      swing_knee: {phi_k_sw: 0.13441623503912517, dphi_k_sw: -0.3129856752765149, bias: 0.14414094732371371}
      stance_ankle: {phi_a_st: -0.3320167035002543, dphi_a_st: -0.6526273479778566, bias: 0.3822770964226001}
      swing_ankle: {phi_a_sw: 0.012172336396062255, dphi_a_sw: -0.017569677846363842, bias: 0.37205985537190356}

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
    t_init: 0.4656824426310822
    learning_rates: {upper_body: 0.08708010878206228, inter_leg: 0.2679240161007607, stance_knee: 0.3349963752190223, swing_knee: 0.014366720941765887, stance_ankle: 0.395288712130825, swing_ankle: 0.209782452137596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.243177032614227, dphi_b: 2.1998779288382355, bias: 0.6694028045519947}
      inter_leg: {phi_il: -2.128374361458639, dphi_il: -0.9925702999783583, bias: 1.1610431960739354}
      stance_knee: {phi_k_st: -3.056591815779977, dphi_k_st: -1.9750829965730616, bias: 3.126016262708864}
      swing_knee: {phi_k_sw: -0.03639374604492604, dphi_k_sw: -0.2830958742247327, bias: 0.057965296137496014}
      stance_ankle: {phi_a_st: -3.0255810827656116, dphi_a_st: -0.008239549105419689, bias: -0.4980390011131335}
      swing_ankle: {phi_a_sw: -0.3692016864583901, dphi_a_sw: -0.2850218658183581, bias: 0.05778150636496007}
    init:
      upper_body: {phi_b: -0.16525291020701455, dphi_b: -1.170841814755634, bias: 0.10748582682592461}
      inter_leg: {phi_il: 0.19964811682359365, dphi_il: 0.13464888016904816, bias: 0.1735474450618752}
      stance_knee: {phi_k_st: 0.39033389113628414, dphi_k_st: 0.3344962180537513, bias: -0.15271831237722822}
      swing_knee: {phi_k_sw: 0.16082439242130206, dphi_k_sw: -0.30355546938546335, bias: 0.14396388250702472}
      stance_ankle: {phi_a_st: -0.2753856531772798, dphi_a_st: -0.7275802076250387, bias: 0.42865998541182243}
      swing_ankle: {phi_a_sw: -0.04983069424138086, dphi_a_sw: -0.013239521845484794, bias: 0.4222492504187438}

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
    t_init: 0.7068487808139343
    learning_rates: {upper_body: 0.2939415835355369, inter_leg: 0.058135588469187656, stance_knee: 0.03481820423717964, swing_knee: 0.1661368137347812, stance_ankle: 0.32888948940577156, swing_ankle: 0.38314370559065075}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2294087925152974, dphi_b: 2.2000434462610428, bias: 0.6524460168884649}
      inter_leg: {phi_il: -2.0259295805643975, dphi_il: -1.0154401790250325, bias: 1.135386198803918}
      stance_knee: {phi_k_st: -3.1013859203509297, dphi_k_st: -1.9721068565439908, bias: 3.1401381524353744}
      swing_knee: {phi_k_sw: -0.05119854489109838, dphi_k_sw: -0.2738763724516763, bias: 0.058921674875193314}
      stance_ankle: {phi_a_st: -2.9584717371572014, dphi_a_st: -0.00272059992120903, bias: -0.4799053374834458}
      swing_ankle: {phi_a_sw: -0.3762517511545004, dphi_a_sw: -0.16843277353397562, bias: 0.06161683570440844}
    init:
      upper_body: {phi_b: -0.14059626277666243, dphi_b: -1.2363112464876371, bias: 0.09814454085104055}
      inter_leg: {phi_il: 0.20745422207069988, dphi_il: 0.125802879677206, bias: 0.18621648305062616}
      stance_knee: {phi_k_st: 0.3971424768893943, dphi_k_st: 0.36115600863166447, bias: -0.14359951179712496}
      swing_knee: {phi_k_sw: 0.16828801461449222, dphi_k_sw: -0.3217713040296307, bias: 0.1081567486733063}
      stance_ankle: {phi_a_st: -0.3138845181822832, dphi_a_st: -0.6012659784741193, bias: 0.32815382882249977}
      swing_ankle: {phi_a_sw: 0.009430562362319712, dphi_a_sw: 0.0035211265772642627, bias: 0.3688645684123823}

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
    t_init: 0.7068487808139343
    learning_rates: {upper_body: 0.2939415835355369, inter_leg: 0.058135588469187656, stance_knee: 0.03481820423717964, swing_knee: 0.1661368137347812, stance_ankle: 0.32888948940577156, swing_ankle: 0.38314370559065075}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2294087925152974, dphi_b: 2.2000434462610428, bias: 0.6524460168884649}
      inter_leg: {phi_il: -2.0259295805643975, dphi_il: -1.0154401790250325, bias: 1.135386198803918}
      stance_knee: {phi_k_st: -3.1013859203509297, dphi_k_st: -1.9721068565439908, bias: 3.1401381524353744}
      swing_knee: {phi_k_sw: -0.05119854489109838, dphi_k_sw: -0.2738763724516763, bias: 0.058921674875193314}
      stance_ankle: {phi_a_st: -2.9584717371572014, dphi_a_st: -0.00272059992120903, bias: -0.4799053374834458}
      swing_ankle: {phi_a_sw: -0.3762517511545004, dphi_a_sw: -0.16843277353397562, bias: 0.06161683570440844}
    init:
      upper_body: {phi_b: -0.14059626277666243, dphi_b: -1.2363112464876371, bias: 0.09814454085104055}
      inter_leg: {phi_il: 0.20745422207069988, dphi_il: 0.125802879677206, bias: 0.18621648305062616}
      stance_knee: {phi_k_st: 0.3971424768893943, dphi_k_st: 0.36115600863166447, bias: -0.14359951179712496}
      swing_knee: {phi_k_sw: 0.16828801461449222, dphi_k_sw: -0.3217713040296307, bias: 0.1081567486733063}
      stance_ankle: {phi_a_st: -0.3138845181822832, dphi_a_st: -0.6012659784741193, bias: 0.32815382882249977}
      swing_ankle: {phi_a_sw: 0.009430562362319712, dphi_a_sw: 0.0035211265772642627, bias: 0.3688645684123823}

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
    t_init: 0.47626918400563845
    learning_rates: {upper_body: 0.10095925595792413, inter_leg: 0.36895896748041146, stance_knee: 0.05023798256097109, swing_knee: 0.10970549435760905, stance_ankle: 0.08827367288860699, swing_ankle: 0.143954980058958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.255572806923851, dphi_b: 2.212626640474606, bias: 0.6769879504524672}
      inter_leg: {phi_il: -2.013634284471799, dphi_il: -1.0104630769022216, bias: 1.087215075670482}
      stance_knee: {phi_k_st: -3.110364068306887, dphi_k_st: -1.9918333495554135, bias: 3.1707351095126746}
      swing_knee: {phi_k_sw: -0.07925959263683437, dphi_k_sw: -0.3053577453950714, bias: 0.06739920409746517}
      stance_ankle: {phi_a_st: -3.0222325607465677, dphi_a_st: -0.026380850512178106, bias: -0.4676199273359753}
      swing_ankle: {phi_a_sw: -0.3735708959260613, dphi_a_sw: -0.14048177502180711, bias: 0.07909852025253586}
    init:
      upper_body: {phi_b: -0.14226892023489415, dphi_b: -1.2405748107773347, bias: 0.12556046425962503}
      inter_leg: {phi_il: 0.20487675920943865, dphi_il: 0.15665006565698808, bias: 0.21157836230906513}
      stance_knee: {phi_k_st: 0.24746205354106043, dphi_k_st: 0.3792010891296553, bias: -0.14052944942339465}
      swing_knee: {phi_k_sw: 0.11641634809062004, dphi_k_sw: -0.2858580145083525, bias: 0.16729356890122563}
      stance_ankle: {phi_a_st: -0.29838652161229434, dphi_a_st: -0.6667645302462317, bias: 0.3923544113707992}
      swing_ankle: {phi_a_sw: -0.04489408332939288, dphi_a_sw: -0.025259534502062916, bias: 0.34324044814463806}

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
    t_init: 0.5017347599993854
    learning_rates: {upper_body: 0.045224922689339794, inter_leg: 0.1411810644489083, stance_knee: 0.00904908862810258, swing_knee: 0.013622641813781854, stance_ankle: 0.1962194429588944, swing_ankle: 0.22012587524112323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2542313457207674, dphi_b: 2.206902204131279, bias: 0.6276298479203178}
      inter_leg: {phi_il: -2.0301402341824213, dphi_il: -1.0085553904505764, bias: 1.086959390739785}
      stance_knee: {phi_k_st: -3.1063074922250804, dphi_k_st: -2.0039426133677525, bias: 3.1682219484728398}
      swing_knee: {phi_k_sw: -0.07956582983616037, dphi_k_sw: -0.25170226378839217, bias: 0.08077587975087956}
      stance_ankle: {phi_a_st: -3.036230697884557, dphi_a_st: -0.0039235809708636875, bias: -0.49633577564467696}
      swing_ankle: {phi_a_sw: -0.25362663625519893, dphi_a_sw: -0.14446938132160123, bias: 0.05466644312848588}
    init:
      upper_body: {phi_b: -0.14005417274652315, dphi_b: -1.244159451063457, bias: 0.11063085973436963}
      inter_leg: {phi_il: 0.2131204339720383, dphi_il: 0.20067612843474122, bias: 0.16481966423041583}
      stance_knee: {phi_k_st: 0.2521149016278622, dphi_k_st: 0.37199991666482674, bias: -0.14471460244532694}
      swing_knee: {phi_k_sw: 0.08205501951878054, dphi_k_sw: -0.28475214312609265, bias: 0.12999379677821973}
      stance_ankle: {phi_a_st: -0.27907648478678876, dphi_a_st: -0.6717741257042853, bias: 0.37179727181977784}
      swing_ankle: {phi_a_sw: -0.09037924086828344, dphi_a_sw: -0.03846993988884656, bias: 0.38517898601669015}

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
    t_init: 0.4898886882422316
    learning_rates: {upper_body: 0.02590186239843048, inter_leg: 0.19933579817658892, stance_knee: 0.015732726537466633, swing_knee: 0.041310987621360276, stance_ankle: 0.359686346531704, swing_ankle: 0.17291992657527366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.253809411353948, dphi_b: 2.2304060362940676, bias: 0.676568054404502}
      inter_leg: {phi_il: -2.0573197959258365, dphi_il: -1.0137158461442075, bias: 1.0845106577970443}
      stance_knee: {phi_k_st: -3.098290002607069, dphi_k_st: -1.9925977253845226, bias: 3.1695379903182554}
      swing_knee: {phi_k_sw: -0.060236788601204495, dphi_k_sw: -0.26034779608821806, bias: 0.08336481753990678}
      stance_ankle: {phi_a_st: -3.045165691008602, dphi_a_st: 0.0011613337738803318, bias: -0.5136164949981309}
      swing_ankle: {phi_a_sw: -0.3559529444985133, dphi_a_sw: -0.14055835206083234, bias: 0.03780778691360144}
    init:
      upper_body: {phi_b: -0.1398263554603034, dphi_b: -1.247404417553269, bias: 0.127327027928111}
      inter_leg: {phi_il: 0.18784326492977893, dphi_il: 0.12023399700418202, bias: 0.16099444088723336}
      stance_knee: {phi_k_st: 0.39805447064003247, dphi_k_st: 0.38092121222270936, bias: -0.14036275158366482}
      swing_knee: {phi_k_sw: 0.17578301338663108, dphi_k_sw: -0.27540058233250986, bias: 0.12800796131542835}
      stance_ankle: {phi_a_st: -0.28210924112106417, dphi_a_st: -0.6681239335770374, bias: 0.36181181884635394}
      swing_ankle: {phi_a_sw: -0.004348741452690547, dphi_a_sw: -0.05463353592455664, bias: 0.40717362838947907}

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
    t_init: 0.6006606815367044
    learning_rates: {upper_body: 0.3760333691739833, inter_leg: 0.22348632927153914, stance_knee: 0.08323150270469593, swing_knee: 0.046135118570425765, stance_ankle: 0.1769380363457091, swing_ankle: 0.030772840469916758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2213265578584938, dphi_b: 2.2299824134897475, bias: 0.6978811825321839}
      inter_leg: {phi_il: -2.061871193770666, dphi_il: -1.001204970081574, bias: 1.1460511489305096}
      stance_knee: {phi_k_st: -3.091958776206861, dphi_k_st: -1.9978314189988708, bias: 3.140571262510363}
      swing_knee: {phi_k_sw: -0.04765513256503264, dphi_k_sw: -0.2613695494908995, bias: 0.06491369129479001}
      stance_ankle: {phi_a_st: -2.9889635991334313, dphi_a_st: -0.018864628289713945, bias: -0.5520828055937202}
      swing_ankle: {phi_a_sw: -0.3870896030504436, dphi_a_sw: -0.26219847850442873, bias: 0.050044843248878465}
    init:
      upper_body: {phi_b: -0.18688306190430884, dphi_b: -1.1797541600232715, bias: 0.10718147871083794}
      inter_leg: {phi_il: 0.1983354089837955, dphi_il: 0.08709104879483859, bias: 0.19212312263524667}
      stance_knee: {phi_k_st: 0.2477087189323343, dphi_k_st: 0.3754763378333594, bias: -0.1105325579305256}
      swing_knee: {phi_k_sw: 0.13710728929176513, dphi_k_sw: -0.33143240949493474, bias: 0.14162100982467501}
      stance_ankle: {phi_a_st: -0.3156117680475433, dphi_a_st: -0.6205036210552334, bias: 0.40539014503858295}
      swing_ankle: {phi_a_sw: -0.027938901190730066, dphi_a_sw: 0.00842531180658777, bias: 0.38617006752591515}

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
    t_init: 0.5420760681612432
    learning_rates: {upper_body: 0.2605141345539599, inter_leg: 0.08503890100424279, stance_knee: 0.02190107603447533, swing_knee: 0.1497150001697416, stance_ankle: 0.19257923420863524, swing_ankle: 0.0527305735323993}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.199778018579733, dphi_b: 2.0789689032051624, bias: 0.6698186041622329}
      inter_leg: {phi_il: -2.023157287105565, dphi_il: -1.0295202291842984, bias: 1.1153829036526834}
      stance_knee: {phi_k_st: -3.051201025972377, dphi_k_st: -1.9855998029692103, bias: 3.1451737672065216}
      swing_knee: {phi_k_sw: -0.05195244470382482, dphi_k_sw: -0.28415135678971104, bias: 0.05431100621501006}
      stance_ankle: {phi_a_st: -2.9270891050387875, dphi_a_st: -0.04322492564079357, bias: -0.5216694861754401}
      swing_ankle: {phi_a_sw: -0.37257702853763025, dphi_a_sw: -0.2611605590490155, bias: 0.06520013282516493}
    init:
      upper_body: {phi_b: -0.08095898012240649, dphi_b: -1.1075385831248197, bias: 0.1612775368358365}
      inter_leg: {phi_il: 0.2045926150479415, dphi_il: 0.06600224435109503, bias: 0.20813885546216762}
      stance_knee: {phi_k_st: 0.4027993917245613, dphi_k_st: 0.3452542797748666, bias: -0.15061781766040036}
      swing_knee: {phi_k_sw: 0.1653131318662488, dphi_k_sw: -0.2783627053736578, bias: 0.16099753287039698}
      stance_ankle: {phi_a_st: -0.2991339519923542, dphi_a_st: -0.6687419136710034, bias: 0.41243890604186756}
      swing_ankle: {phi_a_sw: -0.03328782138905699, dphi_a_sw: -0.015332023010420227, bias: 0.4624829920038687}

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
    t_init: 0.43279687358871166
    learning_rates: {upper_body: 0.07724821753589192, inter_leg: 0.3628973662365429, stance_knee: 0.028336892538323555, swing_knee: 0.12617324996681586, stance_ankle: 0.2246061403652576, swing_ankle: 0.08995324745590264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2277594331516892, dphi_b: 2.269669787260225, bias: 0.6690769036536807}
      inter_leg: {phi_il: -2.088610645869532, dphi_il: -0.9859753826789885, bias: 1.1418517074867773}
      stance_knee: {phi_k_st: -3.1141903015489802, dphi_k_st: -1.9943790387907727, bias: 3.2182256602509924}
      swing_knee: {phi_k_sw: -0.054837321842155354, dphi_k_sw: -0.25147756684005707, bias: 0.06153769697992011}
      stance_ankle: {phi_a_st: -3.003629734186909, dphi_a_st: -0.02838021231425166, bias: -0.5383755574288012}
      swing_ankle: {phi_a_sw: -0.3471527063345017, dphi_a_sw: -0.2517310368385576, bias: 0.06804233662008459}
    init:
      upper_body: {phi_b: -0.21437186758437468, dphi_b: -1.2044548397228672, bias: 0.11171915216128546}
      inter_leg: {phi_il: 0.18791838099296262, dphi_il: 0.18503226539447246, bias: 0.1749238112897048}
      stance_knee: {phi_k_st: 0.25298305866493753, dphi_k_st: 0.3837933582712051, bias: -0.13142083707447694}
      swing_knee: {phi_k_sw: 0.12815718801358844, dphi_k_sw: -0.3177153347948395, bias: 0.18705134765399015}
      stance_ankle: {phi_a_st: -0.33002464930106523, dphi_a_st: -0.6790933312268941, bias: 0.4098159227759766}
      swing_ankle: {phi_a_sw: -0.049377617351645274, dphi_a_sw: -0.034400527981721045, bias: 0.331828795452128}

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
    t_init: 0.4524619721333043
    learning_rates: {upper_body: 0.32604122035904365, inter_leg: 0.34459335918725464, stance_knee: 0.031689669005088884, swing_knee: 0.05823487554501458, stance_ankle: 0.11643285006870051, swing_ankle: 0.04278761340802323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2390069263505794, dphi_b: 2.265748493290789, bias: 0.7218025892211736}
      inter_leg: {phi_il: -2.1414239188506308, dphi_il: -1.0133819551378587, bias: 1.1371541715044136}
      stance_knee: {phi_k_st: -3.115811413520268, dphi_k_st: -1.9954483048387206, bias: 3.1736071539852424}
      swing_knee: {phi_k_sw: -0.04080184887310923, dphi_k_sw: -0.2842110810027229, bias: 0.05036773934756686}
      stance_ankle: {phi_a_st: -2.9497328060442336, dphi_a_st: -0.040423354682316164, bias: -0.5512631025471534}
      swing_ankle: {phi_a_sw: -0.39189647667411853, dphi_a_sw: -0.15579631450136416, bias: 0.0634717906496953}
    init:
      upper_body: {phi_b: -0.16511065401864605, dphi_b: -1.1940389105160047, bias: 0.09539753662660898}
      inter_leg: {phi_il: 0.14763676824735644, dphi_il: 0.08811208723247538, bias: 0.16351046662358754}
      stance_knee: {phi_k_st: 0.25723569877021046, dphi_k_st: 0.37032072493682894, bias: -0.14502594050843903}
      swing_knee: {phi_k_sw: 0.10960543127005817, dphi_k_sw: -0.307258821538192, bias: 0.16053855965449043}
      stance_ankle: {phi_a_st: -0.34059813944820305, dphi_a_st: -0.6880781289983037, bias: 0.4144803656959115}
      swing_ankle: {phi_a_sw: -0.025114368055981506, dphi_a_sw: -0.03211889805843264, bias: 0.3408322840918658}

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
    t_init: 0.43279687358871166
    learning_rates: {upper_body: 0.5578070596619694, inter_leg: 0.2039795345197707, stance_knee: 0.2151211744634328, swing_knee: 0.12617324996681586, stance_ankle: 0.19242428941095197, swing_ankle: 0.033396007456380314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.232336520486173, dphi_b: 2.2091603742987904, bias: 0.6899439551480983}
      inter_leg: {phi_il: -2.0695059082938916, dphi_il: -1.0095554171527004, bias: 1.1666669305827886}
      stance_knee: {phi_k_st: -3.122559590146042, dphi_k_st: -1.9943790387907727, bias: 3.2196057029411564}
      swing_knee: {phi_k_sw: -0.04801993969238793, dphi_k_sw: -0.27563376567460873, bias: 0.06438064754105467}
      stance_ankle: {phi_a_st: -2.9883099759743983, dphi_a_st: -0.023036444402168753, bias: -0.38806550205086776}
      swing_ankle: {phi_a_sw: -0.38408726819465255, dphi_a_sw: -0.24412481158342858, bias: 0.0686566052534256}
    init:
      upper_body: {phi_b: -0.1393073496207429, dphi_b: -1.2406999008867243, bias: 0.17840588678931965}
      inter_leg: {phi_il: 0.16405818724017823, dphi_il: 0.20163449338780584, bias: 0.1932493308534994}
      stance_knee: {phi_k_st: 0.25577555851402267, dphi_k_st: 0.3837933582712051, bias: -0.13609119944766349}
      swing_knee: {phi_k_sw: 0.13455721848695268, dphi_k_sw: -0.315827565404675, bias: 0.17641434587131385}
      stance_ankle: {phi_a_st: -0.28800690017125125, dphi_a_st: -0.6585260810533229, bias: 0.4498090600100187}
      swing_ankle: {phi_a_sw: -0.025834048469396194, dphi_a_sw: 0.017540349820222706, bias: 0.38583219779939126}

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
    t_init: 0.5459074363793607
    learning_rates: {upper_body: 0.5711589101555998, inter_leg: 0.25175494509474855, stance_knee: 0.0104682672945598, swing_knee: 0.19458181255807894, stance_ankle: 0.12916271346653796, swing_ankle: 0.12393660594603892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.1808871745900509, dphi_b: 2.24744969902793, bias: 0.6407694260238037}
      inter_leg: {phi_il: -2.094301099644913, dphi_il: -1.042057323368213, bias: 1.1329452104140694}
      stance_knee: {phi_k_st: -3.127230126213023, dphi_k_st: -1.9958435753994062, bias: 3.1706742538470367}
      swing_knee: {phi_k_sw: -0.03193210673361456, dphi_k_sw: -0.3001838946365797, bias: 0.06552950380884587}
      stance_ankle: {phi_a_st: -2.9431327650754584, dphi_a_st: -0.0222946270233636, bias: -0.5586962828193761}
      swing_ankle: {phi_a_sw: -0.40774068425223237, dphi_a_sw: -0.16394015390777247, bias: 0.06383625677924035}
    init:
      upper_body: {phi_b: -0.14348135102691395, dphi_b: -1.2071705658806704, bias: 0.14054986051566937}
      inter_leg: {phi_il: 0.17553833334844612, dphi_il: 0.07108280406933938, bias: 0.12501979018747378}
      stance_knee: {phi_k_st: 0.2502146570062489, dphi_k_st: 0.39310330093653545, bias: -0.15549052173371763}
      swing_knee: {phi_k_sw: 0.1449563424762124, dphi_k_sw: -0.33339825484429864, bias: 0.17452824244847404}
      stance_ankle: {phi_a_st: -0.3521848330863292, dphi_a_st: -0.6518156780949977, bias: 0.4425194460976486}
      swing_ankle: {phi_a_sw: -0.02588707235654854, dphi_a_sw: -0.02734896726227025, bias: 0.3364964864170901}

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
    t_init: 0.5259968284528999
    learning_rates: {upper_body: 0.1765749619682442, inter_leg: 0.27747137780403947, stance_knee: 0.030905013774911963, swing_knee: 0.028438051538491587, stance_ankle: 0.40919404469352993, swing_ankle: 0.08791688803624922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.234733750819692, dphi_b: 2.0538907740004033, bias: 0.730548585999024}
      inter_leg: {phi_il: -2.1455445260519532, dphi_il: -0.9920901218852319, bias: 1.1436128592139498}
      stance_knee: {phi_k_st: -3.1046523601478597, dphi_k_st: -2.0034931051075477, bias: 3.177557639735177}
      swing_knee: {phi_k_sw: -0.0710111592466927, dphi_k_sw: -0.2763583864850842, bias: 0.0918910282174769}
      stance_ankle: {phi_a_st: -2.987683649048204, dphi_a_st: -0.08759722161406348, bias: -0.5384049676824204}
      swing_ankle: {phi_a_sw: -0.3219982360356318, dphi_a_sw: -0.09524752391051829, bias: 0.08139897553306842}
    init:
      upper_body: {phi_b: -0.1648649951175512, dphi_b: -1.0784855170100744, bias: 0.167288061191801}
      inter_leg: {phi_il: 0.17636579077115475, dphi_il: 0.1934019951697949, bias: 0.14842441506027257}
      stance_knee: {phi_k_st: 0.38646370431989857, dphi_k_st: 0.3874245395417477, bias: -0.13699574218214042}
      swing_knee: {phi_k_sw: 0.13459413847850862, dphi_k_sw: -0.3342414542042858, bias: 0.11875885148163051}
      stance_ankle: {phi_a_st: -0.26400742747694983, dphi_a_st: -0.6779725283693478, bias: 0.4216700925873473}
      swing_ankle: {phi_a_sw: -0.07471764847149391, dphi_a_sw: 0.022694534575770482, bias: 0.3461403882065244}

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
    t_init: 0.4928156049992026
    learning_rates: {upper_body: 0.06231070498026166, inter_leg: 0.18451459073142762, stance_knee: 0.012611101577509318, swing_knee: 0.3237731677454151, stance_ankle: 0.051804628006003044, swing_ankle: 0.34901454032077167}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.251201978171721, dphi_b: 2.2603679855888603, bias: 0.6909451593901259}
      inter_leg: {phi_il: -2.058996993761086, dphi_il: -1.0059619990636364, bias: 1.1048359463802255}
      stance_knee: {phi_k_st: -3.1024956811579893, dphi_k_st: -2.0275129228346334, bias: 3.1670720417965237}
      swing_knee: {phi_k_sw: -0.03645295747013498, dphi_k_sw: -0.26679811393958824, bias: 0.06861705133787427}
      stance_ankle: {phi_a_st: -3.00884254603768, dphi_a_st: -0.01413039663208864, bias: -0.5543088277366875}
      swing_ankle: {phi_a_sw: -0.3818732969881668, dphi_a_sw: -0.23971054901361738, bias: 0.06409449222141786}
    init:
      upper_body: {phi_b: -0.19099383026785724, dphi_b: -1.2132202251642834, bias: 0.18013814206275905}
      inter_leg: {phi_il: 0.16424928365311878, dphi_il: 0.2781053143252994, bias: 0.1669963729863165}
      stance_knee: {phi_k_st: 0.37831078742794694, dphi_k_st: 0.35653619189368607, bias: -0.1417385596911952}
      swing_knee: {phi_k_sw: 0.10991852339312046, dphi_k_sw: -0.3129515051477119, bias: 0.1733790039058824}
      stance_ankle: {phi_a_st: -0.20389776096418527, dphi_a_st: -0.6799614785215805, bias: 0.42339026643067385}
      swing_ankle: {phi_a_sw: -0.016735302223883745, dphi_a_sw: 0.020733054647429538, bias: 0.27541341974005507}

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
    t_init: 0.4751532898012709
    learning_rates: {upper_body: 0.1687430779901941, inter_leg: 0.3849494199529059, stance_knee: 0.1546065370737246, swing_knee: 0.05754996473529428, stance_ankle: 0.4456094309691594, swing_ankle: 0.0034131431647171223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.230520921601486, dphi_b: 2.0626337445388785, bias: 0.7153254533978922}
      inter_leg: {phi_il: -2.1323867349777217, dphi_il: -1.0321136115275815, bias: 1.1740538215805145}
      stance_knee: {phi_k_st: -3.143753988090741, dphi_k_st: -1.991523429173945, bias: 3.171044537943114}
      swing_knee: {phi_k_sw: -0.06938204343056492, dphi_k_sw: -0.272518169593814, bias: 0.06850072730358414}
      stance_ankle: {phi_a_st: -3.0317939038046977, dphi_a_st: -0.00952412768994313, bias: -0.44237343553607134}
      swing_ankle: {phi_a_sw: -0.322493490279559, dphi_a_sw: -0.09426187781890046, bias: 0.08463921052033416}
    init:
      upper_body: {phi_b: -0.13905064431337064, dphi_b: -1.0825879001104723, bias: 0.1872027939450956}
      inter_leg: {phi_il: 0.18230560361077733, dphi_il: 0.21689157282461727, bias: 0.16380093397338533}
      stance_knee: {phi_k_st: 0.2379926279879931, dphi_k_st: 0.3866482683242553, bias: -0.15038759060382412}
      swing_knee: {phi_k_sw: 0.13336545778240877, dphi_k_sw: -0.33553046096596667, bias: 0.1688521292625458}
      stance_ankle: {phi_a_st: -0.2827667082397266, dphi_a_st: -0.6746469325277324, bias: 0.30551479934718684}
      swing_ankle: {phi_a_sw: -0.07669602634025194, dphi_a_sw: 0.021041983284543292, bias: 0.35224862798884843}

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
    t_init: 0.5576192191260896
    learning_rates: {upper_body: 0.19426108558506683, inter_leg: 0.11008854462617143, stance_knee: 0.12492328977851705, swing_knee: 0.020675793640652848, stance_ankle: 0.17212676525793175, swing_ankle: 0.16136908911198025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.202615256669091, dphi_b: 2.2791559179079326, bias: 0.665877736881659}
      inter_leg: {phi_il: -2.0364247982547448, dphi_il: -0.9968171121829169, bias: 1.1220930638335285}
      stance_knee: {phi_k_st: -3.1158582962400936, dphi_k_st: -2.0087399091505924, bias: 3.155863621554156}
      swing_knee: {phi_k_sw: -0.0507576152583666, dphi_k_sw: -0.25790304711910655, bias: 0.0813726697319147}
      stance_ankle: {phi_a_st: -2.98773329839602, dphi_a_st: -0.04627714093857095, bias: -0.41822819118417354}
      swing_ankle: {phi_a_sw: -0.38953047623453524, dphi_a_sw: -0.2770293430514928, bias: 0.05238815048137171}
    init:
      upper_body: {phi_b: -0.12873772225279634, dphi_b: -1.2149022865102066, bias: 0.15006855560449978}
      inter_leg: {phi_il: 0.25870116509030955, dphi_il: 0.18747908441788055, bias: 0.17331865001152444}
      stance_knee: {phi_k_st: 0.40279715343665906, dphi_k_st: 0.3925755633204821, bias: -0.14916644085467132}
      swing_knee: {phi_k_sw: 0.16452369698839686, dphi_k_sw: -0.3687916484024193, bias: 0.12846677488934075}
      stance_ankle: {phi_a_st: -0.22017613355201632, dphi_a_st: -0.6438661339625222, bias: 0.35076019040731393}
      swing_ankle: {phi_a_sw: -0.024182340409510183, dphi_a_sw: -0.020913180558736547, bias: 0.327362095317204}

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
    t_init: 0.6112825273493775
    learning_rates: {upper_body: 0.5797331767580198, inter_leg: 0.4313443481958497, stance_knee: 0.23739061134643252, swing_knee: 0.0047679825083310375, stance_ankle: 0.1331068828246697, swing_ankle: 0.20623847324623404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2616699429944427, dphi_b: 2.3060285353640095, bias: 0.7569581814757926}
      inter_leg: {phi_il: -2.1027991733429583, dphi_il: -0.967975379857147, bias: 1.1123968955508783}
      stance_knee: {phi_k_st: -3.0835361736176643, dphi_k_st: -2.0222051892186257, bias: 3.1556541364248334}
      swing_knee: {phi_k_sw: -0.055039388613270276, dphi_k_sw: -0.25231119303414684, bias: 0.08188990045997745}
      stance_ankle: {phi_a_st: -3.0165631290167734, dphi_a_st: -0.0396747978190341, bias: -0.5560633809859752}
      swing_ankle: {phi_a_sw: -0.3704960065954397, dphi_a_sw: -0.15750505599284706, bias: 0.018755198895445246}
    init:
      upper_body: {phi_b: -0.21007739589860286, dphi_b: -1.2532737016365376, bias: 0.040201165246008655}
      inter_leg: {phi_il: 0.2774854508165609, dphi_il: 0.08847973402724632, bias: 0.023109237373323203}
      stance_knee: {phi_k_st: 0.348295024690108, dphi_k_st: 0.3667889180045199, bias: -0.14611101110846575}
      swing_knee: {phi_k_sw: 0.12216297144156044, dphi_k_sw: -0.2203602053855394, bias: 0.14690737348947963}
      stance_ankle: {phi_a_st: -0.20145379628383075, dphi_a_st: -0.6457236005256395, bias: 0.41009672975195766}
      swing_ankle: {phi_a_sw: -0.048055803613527556, dphi_a_sw: -0.035904318218559064, bias: 0.29554857027661396}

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
    t_init: 0.5467174736109595
    learning_rates: {upper_body: 0.24878273981462218, inter_leg: 0.2583501350861512, stance_knee: 0.06888098409972879, swing_knee: 0.17915086300956024, stance_ankle: 0.02751144040047765, swing_ankle: 0.10658402074303613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2223599970620551, dphi_b: 2.288024201768226, bias: 0.7199605319131387}
      inter_leg: {phi_il: -2.0080198958192477, dphi_il: -0.9801093515168251, bias: 1.1180918050636186}
      stance_knee: {phi_k_st: -3.0670981560734467, dphi_k_st: -2.0114874088961776, bias: 3.14884465063165}
      swing_knee: {phi_k_sw: -0.058117826547901964, dphi_k_sw: -0.27909590280660174, bias: 0.07278686587310948}
      stance_ankle: {phi_a_st: -2.994071688208182, dphi_a_st: -0.049663620036968656, bias: -0.38906862259108943}
      swing_ankle: {phi_a_sw: -0.39444867526640426, dphi_a_sw: -0.2842052491309679, bias: 0.041607866377036784}
    init:
      upper_body: {phi_b: -0.15476958329429086, dphi_b: -1.2146881909421345, bias: 0.10710664840384758}
      inter_leg: {phi_il: 0.25245294368733306, dphi_il: 0.20628745091858774, bias: 0.18643104670168403}
      stance_knee: {phi_k_st: 0.3880613561633669, dphi_k_st: 0.40503217165563526, bias: -0.1499062841758565}
      swing_knee: {phi_k_sw: 0.12193161002303955, dphi_k_sw: -0.3486721568687057, bias: 0.11827506733883154}
      stance_ankle: {phi_a_st: -0.22259371444444895, dphi_a_st: -0.6293492704835482, bias: 0.48649178717457026}
      swing_ankle: {phi_a_sw: 0.03910778444425954, dphi_a_sw: -0.02614132124829717, bias: 0.31015804628626753}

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
    t_init: 0.42909168231281836
    learning_rates: {upper_body: 0.0351815866292427, inter_leg: 0.6360290057400021, stance_knee: 0.04002525421953243, swing_knee: 0.07947271519954315, stance_ankle: 0.1285882562180674, swing_ankle: 0.0811277886755024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2079778640931502, dphi_b: 2.1537202941829956, bias: 0.6646818527214499}
      inter_leg: {phi_il: -2.0907456840528296, dphi_il: -1.0024924302876206, bias: 1.1199553501101585}
      stance_knee: {phi_k_st: -3.1012307202469698, dphi_k_st: -2.038529881812484, bias: 3.177860455352791}
      swing_knee: {phi_k_sw: -0.05106219690782554, dphi_k_sw: -0.2750956450828954, bias: 0.08635328790963942}
      stance_ankle: {phi_a_st: -2.9576937149183906, dphi_a_st: -0.021239053256499784, bias: -0.534342441190443}
      swing_ankle: {phi_a_sw: -0.3973169326097773, dphi_a_sw: -0.11727346005087581, bias: 0.05522199341835409}
    init:
      upper_body: {phi_b: -0.12119752620371649, dphi_b: -1.1917708905294904, bias: 0.15471483690291452}
      inter_leg: {phi_il: 0.2285950008388705, dphi_il: 0.21491268507164307, bias: 0.2043694052761979}
      stance_knee: {phi_k_st: 0.37500830876521507, dphi_k_st: 0.37376391793208197, bias: -0.15169351956853525}
      swing_knee: {phi_k_sw: 0.1267499526893059, dphi_k_sw: -0.33181018113973015, bias: 0.14817343979989708}
      stance_ankle: {phi_a_st: -0.3349573294358599, dphi_a_st: -0.6385668486192542, bias: 0.4333700317477323}
      swing_ankle: {phi_a_sw: -0.01955393229485997, dphi_a_sw: -0.011636342010754103, bias: 0.3036563420485822}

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
    t_init: 0.5618937075725838
    learning_rates: {upper_body: 0.2633227326145302, inter_leg: 0.13841745799659422, stance_knee: 0.18869764178710546, swing_knee: 0.07448529567400827, stance_ankle: 0.12329420475490563, swing_ankle: 0.3361689739935624}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2557314137046518, dphi_b: 2.319659267619971, bias: 0.6974555841935282}
      inter_leg: {phi_il: -2.062368767710437, dphi_il: -1.02315776748173, bias: 1.1190706556651748}
      stance_knee: {phi_k_st: -3.1015032373149904, dphi_k_st: -1.9997403705433148, bias: 3.1883821335635583}
      swing_knee: {phi_k_sw: -0.056275499332832546, dphi_k_sw: -0.2853736014276912, bias: 0.08482828737010953}
      stance_ankle: {phi_a_st: -3.0115189975696293, dphi_a_st: -0.04770608664944197, bias: -0.4434656140642499}
      swing_ankle: {phi_a_sw: -0.41262057696057275, dphi_a_sw: -0.15194674971928263, bias: 0.0730261666779723}
    init:
      upper_body: {phi_b: -0.09234235749672685, dphi_b: -1.2285916741091052, bias: 0.1430700675667659}
      inter_leg: {phi_il: 0.17669227802315396, dphi_il: 0.057195557043505735, bias: 0.11701661813834037}
      stance_knee: {phi_k_st: 0.37332925682057266, dphi_k_st: 0.4049990023581335, bias: -0.13486235655548667}
      swing_knee: {phi_k_sw: 0.13060466968755946, dphi_k_sw: -0.33899469552749856, bias: 0.1365829326822437}
      stance_ankle: {phi_a_st: -0.18677511177090297, dphi_a_st: -0.6414409381029109, bias: 0.3275498311626696}
      swing_ankle: {phi_a_sw: -0.016403992713356165, dphi_a_sw: 0.03220196243093893, bias: 0.2703144997088719}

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
    t_init: 0.41098722369811835
    learning_rates: {upper_body: 0.28355787892172485, inter_leg: 0.09050435209108733, stance_knee: 0.17436502411244448, swing_knee: 0.1117764745189984, stance_ankle: 0.22737416107548974, swing_ankle: 0.1786282137934809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.230438185570636, dphi_b: 2.064923113741511, bias: 0.6923961309410989}
      inter_leg: {phi_il: -2.027303722497514, dphi_il: -0.9892431628647496, bias: 1.1506190420001408}
      stance_knee: {phi_k_st: -3.0695859958841125, dphi_k_st: -2.0228382011958015, bias: 3.175875231496916}
      swing_knee: {phi_k_sw: -0.045139704033005865, dphi_k_sw: -0.28218354087366276, bias: 0.06933445156999284}
      stance_ankle: {phi_a_st: -3.0330888976626516, dphi_a_st: -0.06014983614460799, bias: -0.3918443490453042}
      swing_ankle: {phi_a_sw: -0.3801892664549098, dphi_a_sw: -0.2625084623433169, bias: 0.04659936588247378}
    init:
      upper_body: {phi_b: -0.0828560935846921, dphi_b: -1.1392261802093084, bias: 0.10051170944023058}
      inter_leg: {phi_il: 0.25548036348120756, dphi_il: 0.21670290270888684, bias: 0.06880537674609154}
      stance_knee: {phi_k_st: 0.39773237684841245, dphi_k_st: 0.41778785148130126, bias: -0.19464876186186136}
      swing_knee: {phi_k_sw: 0.08950028597897942, dphi_k_sw: -0.28588219282446686, bias: 0.13268867656664393}
      stance_ankle: {phi_a_st: -0.27255940501541065, dphi_a_st: -0.6297719884798287, bias: 0.4408354172940826}
      swing_ankle: {phi_a_sw: 0.029533365460274557, dphi_a_sw: -0.010259760392726408, bias: 0.34298750472829215}

