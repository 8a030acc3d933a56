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
    t_init: 0.20023334667603987
    learning_rates: {upper_body: 0.000770835828646399, inter_leg: 0.5506808647201664, stance_knee: 0.03513568111633946, swing_knee: 0.3105395858180001, stance_ankle: 0.2379316789567924, swing_ankle: 0.14380588438892056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4657830756730998, dphi_b: 2.3600216997814116, bias: 1.0035136280644914}
      inter_leg: {phi_il: -1.7089821083903864, dphi_il: -1.2048835731123162, bias: 1.1078263347271433}
      stance_knee: {phi_k_st: -2.1733494610844466, dphi_k_st: -4.515704561758851, bias: 2.2416800435901356}
      swing_knee: {phi_k_sw: 0.013960379986443328, dphi_k_sw: -0.20492451090872627, bias: 0.06533898588392678}
      stance_ankle: {phi_a_st: -2.8522910379875817, dphi_a_st: -0.07463302919384693, bias: -0.49259481759938234}
      swing_ankle: {phi_a_sw: -0.24982437996546886, dphi_a_sw: -0.224298233154099, bias: 0.04922101239283826}
    init:
      upper_body: {phi_b: -0.5286342661591877, dphi_b: 0.16281947039305605, bias: 1.3004137142186716}
      inter_leg: {phi_il: -0.0490004879221357, dphi_il: 0.5032285904979988, bias: -0.013680428825547965}
      stance_knee: {phi_k_st: -0.7834294103744835, dphi_k_st: -0.8404555080873032, bias: 0.6163046081684354}
      swing_knee: {phi_k_sw: 0.4776792878177942, dphi_k_sw: -0.3565719230562613, bias: 0.29418321251962437}
      stance_ankle: {phi_a_st: -0.20875554948856687, dphi_a_st: -0.3980323765514444, bias: 0.5591201305091297}
      swing_ankle: {phi_a_sw: -0.3331358434024919, dphi_a_sw: -0.3883647723526698, bias: 0.018025878955182647}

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
    t_init: 0.17102052860778993
    learning_rates: {upper_body: 0.11845920869727854, inter_leg: 0.2169508991769381, stance_knee: 0.2518880459501467, swing_knee: 0.2603569508045741, stance_ankle: 0.2884613578389637, swing_ankle: 0.10925325371121203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4649731461208217, dphi_b: 2.5150046524753975, bias: 0.9544665206590095}
      inter_leg: {phi_il: -1.740529254699991, dphi_il: -1.1382629732743248, bias: 1.028294995983546}
      stance_knee: {phi_k_st: -2.2132163724574485, dphi_k_st: -4.494402903694523, bias: 2.2489544424123817}
      swing_knee: {phi_k_sw: 0.03000836113252526, dphi_k_sw: -0.22926608658265266, bias: 0.07001278931237892}
      stance_ankle: {phi_a_st: -2.945624934501978, dphi_a_st: -0.03343178709371617, bias: -0.46856530297419224}
      swing_ankle: {phi_a_sw: -0.21828601447105506, dphi_a_sw: -0.27794229234581214, bias: 0.05755930746110194}
    init:
      upper_body: {phi_b: -0.529219630546355, dphi_b: 0.1754737134458421, bias: 1.2674821238412899}
      inter_leg: {phi_il: 0.5405464478676557, dphi_il: 0.6751061390660774, bias: 0.35251794509288664}
      stance_knee: {phi_k_st: -0.7370134697624767, dphi_k_st: -0.8300330302492476, bias: 0.6649380544830575}
      swing_knee: {phi_k_sw: 0.4061420634276246, dphi_k_sw: -0.286850915916778, bias: 0.27359446134264814}
      stance_ankle: {phi_a_st: -0.4226170474078996, dphi_a_st: -0.3444872333743664, bias: 0.4817870470192424}
      swing_ankle: {phi_a_sw: -0.32913754046956495, dphi_a_sw: -0.32446675413171056, bias: -0.046394090943854806}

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
    t_init: 0.4670880743511845
    learning_rates: {upper_body: 0.28809244185412347, inter_leg: 0.6957413478360114, stance_knee: 0.23142775895962636, swing_knee: 0.2968561013904695, stance_ankle: 0.5166046724116454, swing_ankle: 0.37104560327890435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4332382062572568, dphi_b: 2.313122337479227, bias: 0.9695970326189391}
      inter_leg: {phi_il: -1.6119351914787217, dphi_il: -1.1663270999914461, bias: 1.0696084406599853}
      stance_knee: {phi_k_st: -2.1560365240778068, dphi_k_st: -4.524098830004965, bias: 2.233606138580405}
      swing_knee: {phi_k_sw: -0.016948749272515416, dphi_k_sw: -0.21423663962851106, bias: 0.06978586671528009}
      stance_ankle: {phi_a_st: -2.9959486861901654, dphi_a_st: -0.09585115272923334, bias: -0.5434320712272539}
      swing_ankle: {phi_a_sw: -0.3163881562274273, dphi_a_sw: -0.22268520913593953, bias: 0.04822271371394412}
    init:
      upper_body: {phi_b: -0.5394132135400851, dphi_b: 0.18592832588153174, bias: 1.3316539500028137}
      inter_leg: {phi_il: 0.5405188121895428, dphi_il: 0.6119789528882905, bias: 0.40049178079031517}
      stance_knee: {phi_k_st: -0.759326886682188, dphi_k_st: -0.851727430550196, bias: 0.6587195873180364}
      swing_knee: {phi_k_sw: 0.4701787602240812, dphi_k_sw: -0.4246544907417218, bias: 0.2852304236372527}
      stance_ankle: {phi_a_st: -0.3898177589227669, dphi_a_st: -0.4395952713261546, bias: 0.6129566568579943}
      swing_ankle: {phi_a_sw: -0.3532231197839712, dphi_a_sw: -0.4005951310160487, bias: -0.05102098742654255}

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
    t_init: 0.6233470786130438
    learning_rates: {upper_body: 0.13615691540641814, inter_leg: 0.25400735506671224, stance_knee: 0.48232448433630315, swing_knee: 0.06693739219025757, stance_ankle: 0.5365093033515761, swing_ankle: 0.009411471848171746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4863066549137443, dphi_b: 2.4222812919957675, bias: 0.99343716181336}
      inter_leg: {phi_il: -1.7550110557273024, dphi_il: -0.954891334839151, bias: 0.9805497392698939}
      stance_knee: {phi_k_st: -2.2216562789240557, dphi_k_st: -4.492541124539349, bias: 2.2175151382481997}
      swing_knee: {phi_k_sw: 0.020761653631195056, dphi_k_sw: -0.1936828741722014, bias: 0.06336655091760122}
      stance_ankle: {phi_a_st: -2.9771419518196836, dphi_a_st: 0.011426623758379582, bias: -0.5274059480279669}
      swing_ankle: {phi_a_sw: -0.21802601494884238, dphi_a_sw: -0.21620412701241803, bias: 0.05673499164618608}
    init:
      upper_body: {phi_b: -0.5028559568437294, dphi_b: 0.013647945945460505, bias: 1.2741941870577103}
      inter_leg: {phi_il: 0.02338619769540424, dphi_il: -0.014030598168622073, bias: 0.4071696824935012}
      stance_knee: {phi_k_st: -0.7867327216161131, dphi_k_st: -0.9104224002169254, bias: 0.6713350559943223}
      swing_knee: {phi_k_sw: 0.4703577306651626, dphi_k_sw: -0.3453498884947264, bias: 0.31911887600440564}
      stance_ankle: {phi_a_st: -0.48296053220185164, dphi_a_st: -0.4496625185578864, bias: 0.49788547218477996}
      swing_ankle: {phi_a_sw: -0.3392569444529111, dphi_a_sw: -0.4391650295095265, bias: 0.00586323936372126}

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
    t_init: 0.284094333104552
    learning_rates: {upper_body: 0.17335057132966844, inter_leg: 0.2169508991769381, stance_knee: 0.20876838788455632, swing_knee: 0.1529435723276762, stance_ankle: 0.27340493037904107, swing_ankle: 0.17445335889559274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4987139895975476, dphi_b: 2.43924833454689, bias: 0.9544665206590095}
      inter_leg: {phi_il: -1.740529254699991, dphi_il: -1.1806754210750732, bias: 1.0261465259902622}
      stance_knee: {phi_k_st: -2.170049317771091, dphi_k_st: -4.494402903694523, bias: 2.2062442430140634}
      swing_knee: {phi_k_sw: 0.03641653477270547, dphi_k_sw: -0.2648196180584451, bias: 0.0641082335156732}
      stance_ankle: {phi_a_st: -2.945624934501978, dphi_a_st: -0.10262595826911454, bias: -0.4272403843905833}
      swing_ankle: {phi_a_sw: -0.251106943500058, dphi_a_sw: -0.2718485533935124, bias: 0.05755930746110194}
    init:
      upper_body: {phi_b: -0.4721081396262705, dphi_b: 0.04961704768218796, bias: 1.2674821238412899}
      inter_leg: {phi_il: 0.5405464478676557, dphi_il: 0.4314076524850274, bias: 0.3606438271207323}
      stance_knee: {phi_k_st: -0.8079475746375206, dphi_k_st: -0.8300330302492476, bias: 0.6687812786555006}
      swing_knee: {phi_k_sw: 0.5198525317028098, dphi_k_sw: -0.33455571312028376, bias: 0.23882789181033953}
      stance_ankle: {phi_a_st: -0.4226170474078996, dphi_a_st: -0.2954945671284698, bias: 0.4313485165572373}
      swing_ankle: {phi_a_sw: -0.314226553834842, dphi_a_sw: -0.333104447621371, bias: -0.046394090943854806}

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
    t_init: 0.5967758740327004
    learning_rates: {upper_body: 0.21348584579917065, inter_leg: 0.41997613933506106, stance_knee: 0.5373257730127322, swing_knee: 0.26801792638886274, stance_ankle: 0.4893538554784237, swing_ankle: 0.5630090174705558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4600496593268648, dphi_b: 2.4331104035564994, bias: 0.9694468081905667}
      inter_leg: {phi_il: -1.6596681174838035, dphi_il: -0.986416450048103, bias: 0.9748774249588438}
      stance_knee: {phi_k_st: -2.1137371848847475, dphi_k_st: -4.490406278562938, bias: 2.149291467975063}
      swing_knee: {phi_k_sw: 0.03224084196724271, dphi_k_sw: -0.2782759488129283, bias: 0.06979105359592158}
      stance_ankle: {phi_a_st: -2.911952183536678, dphi_a_st: -0.1352126317108136, bias: -0.5599990413096624}
      swing_ankle: {phi_a_sw: -0.21560631404672723, dphi_a_sw: -0.21794565507673352, bias: 0.07072593830834056}
    init:
      upper_body: {phi_b: -0.4538218254942029, dphi_b: 0.006536707941840466, bias: 1.294586257660389}
      inter_leg: {phi_il: 0.1591335570876336, dphi_il: 0.03955598448119849, bias: 0.3832390216449968}
      stance_knee: {phi_k_st: -0.8079590079632479, dphi_k_st: -0.8138772454962702, bias: 0.6616351377460368}
      swing_knee: {phi_k_sw: 0.4863322715416303, dphi_k_sw: -0.3113991047724378, bias: 0.26555627127971043}
      stance_ankle: {phi_a_st: -0.3473858067873002, dphi_a_st: -0.46909767444394634, bias: 0.4184717572713443}
      swing_ankle: {phi_a_sw: -0.34196260195886335, dphi_a_sw: -0.38015284093358503, bias: 0.053407048129681896}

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
    t_init: 0.5674712903440731
    learning_rates: {upper_body: 0.22749187637074347, inter_leg: 0.6522686775018764, stance_knee: 0.12364266796679142, swing_knee: 0.07154638699504652, stance_ankle: 0.3976809539988798, swing_ankle: 0.10229022555611592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4651554148045047, dphi_b: 2.3146455948070144, bias: 1.0027034216438515}
      inter_leg: {phi_il: -1.6829388456790328, dphi_il: -0.9611851803056439, bias: 1.025997956751539}
      stance_knee: {phi_k_st: -2.13560802129537, dphi_k_st: -4.529728227965997, bias: 2.187973832808636}
      swing_knee: {phi_k_sw: 0.00589472133735446, dphi_k_sw: -0.2697273331878705, bias: 0.0549633578784095}
      stance_ankle: {phi_a_st: -2.9012788328422965, dphi_a_st: 0.006504753912043424, bias: -0.4737891360067969}
      swing_ankle: {phi_a_sw: -0.3037811597489934, dphi_a_sw: -0.2146524128463268, bias: 0.06632313190584511}
    init:
      upper_body: {phi_b: -0.4595466141620733, dphi_b: 0.1740645128584309, bias: 1.311656897727965}
      inter_leg: {phi_il: 0.49924396893673967, dphi_il: 0.013160279312953951, bias: 0.009859240994092432}
      stance_knee: {phi_k_st: -0.6944053636455703, dphi_k_st: -0.8253666142568633, bias: 0.6727777574391424}
      swing_knee: {phi_k_sw: 0.37323809554829124, dphi_k_sw: -0.3365865854971176, bias: 0.30212851894969794}
      stance_ankle: {phi_a_st: -0.421073638913089, dphi_a_st: -0.4285854523203333, bias: 0.5065938430914665}
      swing_ankle: {phi_a_sw: -0.3430580633103415, dphi_a_sw: -0.3808647127321254, bias: 0.08124426257191542}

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
    t_init: 0.39667332139947287
    learning_rates: {upper_body: 0.33936331973994677, inter_leg: 0.35172522565766984, stance_knee: 0.2316543364704427, swing_knee: 0.3130690987946097, stance_ankle: 0.48529332070408715, swing_ankle: 0.018721494818865776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4789103809761253, dphi_b: 2.452246737277844, bias: 0.9649080621032625}
      inter_leg: {phi_il: -1.6975423147779565, dphi_il: -1.20663469605174, bias: 1.048089697198308}
      stance_knee: {phi_k_st: -2.1509817836526213, dphi_k_st: -4.505715645038461, bias: 2.2197715637121984}
      swing_knee: {phi_k_sw: 0.05441057991959837, dphi_k_sw: -0.23770907808853556, bias: 0.06712532700883647}
      stance_ankle: {phi_a_st: -2.9248659115987796, dphi_a_st: -0.07378548872399555, bias: -0.5241537881678389}
      swing_ankle: {phi_a_sw: -0.2823602601540089, dphi_a_sw: -0.2199749994168511, bias: 0.026836336886415894}
    init:
      upper_body: {phi_b: -0.4747592375353485, dphi_b: 0.06105875172779962, bias: 1.231025352111616}
      inter_leg: {phi_il: 0.07345240121705664, dphi_il: 0.7149075099427472, bias: 0.44571899268795434}
      stance_knee: {phi_k_st: -0.8054137152137825, dphi_k_st: -0.8677515518879299, bias: 0.6743788062194302}
      swing_knee: {phi_k_sw: 0.5020357556690106, dphi_k_sw: -0.2939714968681474, bias: 0.2549242349630355}
      stance_ankle: {phi_a_st: -0.4523901987228731, dphi_a_st: -0.30484155913459327, bias: 0.3948227766990824}
      swing_ankle: {phi_a_sw: -0.31949603586594016, dphi_a_sw: -0.43493126859428216, bias: 0.07113336550443002}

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
    t_init: 0.566438622189071
    learning_rates: {upper_body: 0.21348584579917065, inter_leg: 0.3141888966084031, stance_knee: 0.13137186122656958, swing_knee: 0.3919801230330072, stance_ankle: 0.3108302905558644, swing_ankle: 0.21210736975701097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4936332128132033, dphi_b: 2.4352199838588944, bias: 0.9694468081905667}
      inter_leg: {phi_il: -1.6717637000510297, dphi_il: -1.0810056783832565, bias: 1.0578174123942603}
      stance_knee: {phi_k_st: -2.170847424183044, dphi_k_st: -4.477692015418236, bias: 2.2203244139679277}
      swing_knee: {phi_k_sw: 0.025504312128769233, dphi_k_sw: -0.2259732323635373, bias: 0.04586700793028376}
      stance_ankle: {phi_a_st: -2.9062335080258173, dphi_a_st: -0.1352126317108136, bias: -0.45667878091332126}
      swing_ankle: {phi_a_sw: -0.2226018723953576, dphi_a_sw: -0.22752280882675857, bias: 0.048935332523329836}
    init:
      upper_body: {phi_b: -0.4766768199406412, dphi_b: 0.006424426162017714, bias: 1.294586257660389}
      inter_leg: {phi_il: 0.09058548398565532, dphi_il: 0.07870869022362478, bias: 0.3926920472988165}
      stance_knee: {phi_k_st: -0.8143993254492279, dphi_k_st: -0.869855007989021, bias: 0.6492077508617988}
      swing_knee: {phi_k_sw: 0.4860674901248452, dphi_k_sw: -0.27631806292294187, bias: 0.2425266664093247}
      stance_ankle: {phi_a_st: -0.377612765708743, dphi_a_st: -0.46909767444394634, bias: 0.5243564080076025}
      swing_ankle: {phi_a_sw: -0.36996598065266983, dphi_a_sw: -0.4314050820260953, bias: -0.0355420131802091}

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
    t_init: 0.5500163706663748
    learning_rates: {upper_body: 0.10885152699136703, inter_leg: 0.5727919305381504, stance_knee: 0.04205620795260879, swing_knee: 0.379095330705597, stance_ankle: 0.32179199185845103, swing_ankle: 0.3860616412130623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.484449973518805, dphi_b: 2.335081042831374, bias: 0.9523338649553845}
      inter_leg: {phi_il: -1.7002153601569008, dphi_il: -1.0876300985461507, bias: 0.9847891272719701}
      stance_knee: {phi_k_st: -2.1340557391774957, dphi_k_st: -4.506534937193758, bias: 2.2036051579772136}
      swing_knee: {phi_k_sw: 0.010511573262973473, dphi_k_sw: -0.20645039493006764, bias: 0.08981298881514166}
      stance_ankle: {phi_a_st: -3.0345428574088373, dphi_a_st: -0.09233035291227712, bias: -0.4031749015031292}
      swing_ankle: {phi_a_sw: -0.23245609709694873, dphi_a_sw: -0.27315577667953717, bias: 0.09831201670423306}
    init:
      upper_body: {phi_b: -0.4807229152447628, dphi_b: 0.20054543811193168, bias: 1.2609231337077225}
      inter_leg: {phi_il: -0.032045303885878236, dphi_il: 0.11859585396730445, bias: 0.36824115764893894}
      stance_knee: {phi_k_st: -0.7808714831003286, dphi_k_st: -0.8277336199258182, bias: 0.6807274180134091}
      swing_knee: {phi_k_sw: 0.355624401435719, dphi_k_sw: -0.3171194444855155, bias: 0.27796780157145856}
      stance_ankle: {phi_a_st: -0.40009340230106116, dphi_a_st: -0.3155964787570659, bias: 0.3807651201820625}
      swing_ankle: {phi_a_sw: -0.33877932585061915, dphi_a_sw: -0.5612460652130512, bias: 0.05044987290504351}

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
    t_init: 0.517045066864631
    learning_rates: {upper_body: 0.08502613505001287, inter_leg: 0.48352022048205473, stance_knee: 0.28120668184716574, swing_knee: 0.12762097995023128, stance_ankle: 0.40295067092414494, swing_ankle: 0.2929258652311917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4747777097721748, dphi_b: 2.3374686892662897, bias: 0.9846885075579834}
      inter_leg: {phi_il: -1.6968190849147995, dphi_il: -1.0654369121981662, bias: 1.0403131030709143}
      stance_knee: {phi_k_st: -2.177479942527706, dphi_k_st: -4.471721485290954, bias: 2.2382229520679298}
      swing_knee: {phi_k_sw: -0.018431224907825186, dphi_k_sw: -0.1725942369232816, bias: 0.07008589686075438}
      stance_ankle: {phi_a_st: -2.9455144087441774, dphi_a_st: -0.057795472704301805, bias: -0.5393603648465249}
      swing_ankle: {phi_a_sw: -0.23767561142313073, dphi_a_sw: -0.20936679001386183, bias: 0.08550797121419172}
    init:
      upper_body: {phi_b: -0.47766342392747857, dphi_b: 0.16404673855232746, bias: 1.303917538519952}
      inter_leg: {phi_il: 0.4823855427541287, dphi_il: 0.6625390459449733, bias: 0.40878371257135443}
      stance_knee: {phi_k_st: -0.794977074334784, dphi_k_st: -0.8681582064527512, bias: 0.631951477132893}
      swing_knee: {phi_k_sw: 0.4753614752466939, dphi_k_sw: -0.4269468102925513, bias: 0.33113815351663667}
      stance_ankle: {phi_a_st: -0.35735391501577973, dphi_a_st: -0.47795836412545845, bias: 0.39008897961044603}
      swing_ankle: {phi_a_sw: -0.2960900445485949, dphi_a_sw: -0.3711691227989379, bias: -0.03269412426306606}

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
    t_init: 0.3942802415392967
    learning_rates: {upper_body: 0.01725058926894621, inter_leg: 0.394571988563017, stance_knee: 0.040989522323394964, swing_knee: 0.08246240054217754, stance_ankle: 0.42083286166822, swing_ankle: 0.24493863408742714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4716171506301894, dphi_b: 2.438921722047227, bias: 1.0371495153394068}
      inter_leg: {phi_il: -1.7191130518867728, dphi_il: -1.0640453128312082, bias: 1.032076757387874}
      stance_knee: {phi_k_st: -2.173966065804914, dphi_k_st: -4.4794575067685845, bias: 2.202141178561669}
      swing_knee: {phi_k_sw: 0.004159747703648756, dphi_k_sw: -0.22049610141994502, bias: 0.07540283243410573}
      stance_ankle: {phi_a_st: -2.945810968349649, dphi_a_st: -0.06562629467972214, bias: -0.5080075051542357}
      swing_ankle: {phi_a_sw: -0.24297672347405433, dphi_a_sw: -0.20044661681658416, bias: 0.0638277251288082}
    init:
      upper_body: {phi_b: -0.510319757407144, dphi_b: 0.012330374874155236, bias: 1.3492032782639871}
      inter_leg: {phi_il: 0.5236023858841992, dphi_il: 0.07434744094420644, bias: 0.4297556871083265}
      stance_knee: {phi_k_st: -0.6621383313800692, dphi_k_st: -0.8702571228838245, bias: 0.6482596087235379}
      swing_knee: {phi_k_sw: 0.37300784939431647, dphi_k_sw: -0.29174197622522396, bias: 0.33350655362748555}
      stance_ankle: {phi_a_st: -0.49348779207374144, dphi_a_st: -0.39115274749237605, bias: 0.5355053828042848}
      swing_ankle: {phi_a_sw: -0.38685555015311435, dphi_a_sw: -0.37969472138709015, bias: 0.07541686775772947}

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
    t_init: 0.6231375887083368
    learning_rates: {upper_body: 0.09447306520425473, inter_leg: 0.5705507155577224, stance_knee: 0.11680916654630244, swing_knee: 0.11398568204373995, stance_ankle: 0.33845621904185835, swing_ankle: 0.32383995644521335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.481712911241132, dphi_b: 2.4100668513334127, bias: 0.9755023661498053}
      inter_leg: {phi_il: -1.8274775992402117, dphi_il: -1.1902620960538182, bias: 1.0096170107789182}
      stance_knee: {phi_k_st: -2.193316501563309, dphi_k_st: -4.451300283096899, bias: 2.2255502268303204}
      swing_knee: {phi_k_sw: -0.016081884380480742, dphi_k_sw: -0.23353434986323343, bias: 0.09163217277716099}
      stance_ankle: {phi_a_st: -2.9205730395012117, dphi_a_st: -0.13376485035915053, bias: -0.5089835342331946}
      swing_ankle: {phi_a_sw: -0.22398817203761218, dphi_a_sw: -0.2089124270005599, bias: 0.09403874314391653}
    init:
      upper_body: {phi_b: -0.4765360359525343, dphi_b: -0.013059807431690407, bias: 1.2989777049792945}
      inter_leg: {phi_il: 0.5226782813321379, dphi_il: 0.659931484403314, bias: 0.34541795577396744}
      stance_knee: {phi_k_st: -0.6888656172073617, dphi_k_st: -0.8552450611168197, bias: 0.6568488781094787}
      swing_knee: {phi_k_sw: 0.46795721345324354, dphi_k_sw: -0.3414688677157043, bias: 0.2810488763949827}
      stance_ankle: {phi_a_st: -0.39915864789864774, dphi_a_st: -0.44034217876715037, bias: 0.4232291423876651}
      swing_ankle: {phi_a_sw: -0.32737053452306286, dphi_a_sw: -0.3509443253015965, bias: -0.03118672307865058}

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
    t_init: 0.6078215975209728
    learning_rates: {upper_body: 0.0804515537798297, inter_leg: 0.5165138259615154, stance_knee: 0.2886206598582056, swing_knee: 0.09681270553576918, stance_ankle: 0.26564151207454534, swing_ankle: 0.37369588347342053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4906477844017243, dphi_b: 2.437885682561839, bias: 0.9967357066021374}
      inter_leg: {phi_il: -1.6047428633480871, dphi_il: -1.0888209705453078, bias: 1.056721358989643}
      stance_knee: {phi_k_st: -2.198862478859984, dphi_k_st: -4.472084084118115, bias: 2.241996282159741}
      swing_knee: {phi_k_sw: 0.002934079657075623, dphi_k_sw: -0.22306178071005495, bias: 0.06231669957538273}
      stance_ankle: {phi_a_st: -3.003288899715918, dphi_a_st: -0.04041272227854164, bias: -0.491555688417292}
      swing_ankle: {phi_a_sw: -0.2297148593883802, dphi_a_sw: -0.22295994226648344, bias: 0.037658872606164316}
    init:
      upper_body: {phi_b: -0.5077881062372056, dphi_b: 0.03384231769123816, bias: 1.2584176815074315}
      inter_leg: {phi_il: 0.40064031532664063, dphi_il: 0.696138490102468, bias: 0.35199962108347765}
      stance_knee: {phi_k_st: -0.7987536091139463, dphi_k_st: -0.8973466511427185, bias: 0.6165571737378057}
      swing_knee: {phi_k_sw: 0.3877722313566233, dphi_k_sw: -0.25351965976758273, bias: 0.3032586564668877}
      stance_ankle: {phi_a_st: -0.3813339278525767, dphi_a_st: -0.44052259746938094, bias: 0.4259138143004106}
      swing_ankle: {phi_a_sw: -0.3008846182735903, dphi_a_sw: -0.3845705571498324, bias: 0.01006194048427099}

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
    t_init: 0.6046458843818774
    learning_rates: {upper_body: 0.17056508368050913, inter_leg: 0.48713735215907333, stance_knee: 0.4080742762740064, swing_knee: 0.26757596505169245, stance_ankle: 0.35828303361392366, swing_ankle: 0.28454862645668055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.468621878236919, dphi_b: 2.335323160868188, bias: 0.9995511937335334}
      inter_leg: {phi_il: -1.6457340279960844, dphi_il: -1.1302221253258016, bias: 1.0213909039454476}
      stance_knee: {phi_k_st: -2.208245116103738, dphi_k_st: -4.462771508728312, bias: 2.2379695545153933}
      swing_knee: {phi_k_sw: 0.00951105623852988, dphi_k_sw: -0.17058867907704783, bias: 0.06466992489924386}
      stance_ankle: {phi_a_st: -2.969367086478828, dphi_a_st: -0.10352544059762786, bias: -0.5615604449840124}
      swing_ankle: {phi_a_sw: -0.24661103321924005, dphi_a_sw: -0.2507592993611562, bias: 0.05629884438354853}
    init:
      upper_body: {phi_b: -0.504859415944589, dphi_b: 0.16435013209765942, bias: 1.3237806545361597}
      inter_leg: {phi_il: 0.47931214627349167, dphi_il: 0.6064952993387855, bias: 0.4075173477938982}
      stance_knee: {phi_k_st: -0.8036839358507297, dphi_k_st: -0.8771316614950057, bias: 0.6589724186693635}
      swing_knee: {phi_k_sw: 0.3609929377394493, dphi_k_sw: -0.39914697283655476, bias: 0.3395320831660003}
      stance_ankle: {phi_a_st: -0.38370138168137863, dphi_a_st: -0.45939649885483885, bias: 0.37458493724656444}
      swing_ankle: {phi_a_sw: -0.40575603490664525, dphi_a_sw: -0.3494396944264378, bias: -0.0032848358034152907}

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
    t_init: 0.5466741970229558
    learning_rates: {upper_body: 0.16363865991076235, inter_leg: 0.5956397937049291, stance_knee: 0.34225747442329457, swing_knee: 0.1156061700530204, stance_ankle: 0.31317711352452443, swing_ankle: 0.0805149893896795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5105078906726235, dphi_b: 2.447110913511283, bias: 0.9783829217257494}
      inter_leg: {phi_il: -1.7120971586705673, dphi_il: -1.1301588130471942, bias: 1.0607631225542073}
      stance_knee: {phi_k_st: -2.1669746467705466, dphi_k_st: -4.453221252667153, bias: 2.1929566115300125}
      swing_knee: {phi_k_sw: -0.01097005144162037, dphi_k_sw: -0.21199836929716023, bias: 0.051088140237940546}
      stance_ankle: {phi_a_st: -2.997551853273011, dphi_a_st: -0.08144921252613684, bias: -0.40347847656406444}
      swing_ankle: {phi_a_sw: -0.22505915624627712, dphi_a_sw: -0.2281605538586033, bias: 0.062310490078281294}
    init:
      upper_body: {phi_b: -0.4719988908787472, dphi_b: 0.05999381179611944, bias: 1.3096865436055678}
      inter_leg: {phi_il: 0.4970788306640803, dphi_il: 0.22612184804618146, bias: 0.3941822120780207}
      stance_knee: {phi_k_st: -0.6336483874342386, dphi_k_st: -0.863198638438345, bias: 0.6387385336491662}
      swing_knee: {phi_k_sw: 0.34149302714758817, dphi_k_sw: -0.3515697760852555, bias: 0.23828200681249026}
      stance_ankle: {phi_a_st: -0.4764930505518835, dphi_a_st: -0.4970175800470288, bias: 0.40647343398923935}
      swing_ankle: {phi_a_sw: -0.324540397869031, dphi_a_sw: -0.3607960425372613, bias: 0.025626602468773678}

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
    t_init: 0.5895962066602666
    learning_rates: {upper_body: 0.17036550471176626, inter_leg: 0.6396441494193515, stance_knee: 0.08520061290374434, swing_knee: 0.16150864104163623, stance_ankle: 0.3806317835600303, swing_ankle: 0.37864992108624507}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4735966974541337, dphi_b: 2.435601126557016, bias: 0.9627107069607576}
      inter_leg: {phi_il: -1.8437351432513138, dphi_il: -1.1463322656904742, bias: 1.050085569846015}
      stance_knee: {phi_k_st: -2.19402777621515, dphi_k_st: -4.4777812912062265, bias: 2.217481422543695}
      swing_knee: {phi_k_sw: -0.009940266610697919, dphi_k_sw: -0.24522017561432063, bias: 0.07458171580926859}
      stance_ankle: {phi_a_st: -2.9517683650975894, dphi_a_st: -0.09598537062822744, bias: -0.41718117913385194}
      swing_ankle: {phi_a_sw: -0.23211829894672203, dphi_a_sw: -0.2899609206696069, bias: 0.08956825090882511}
    init:
      upper_body: {phi_b: -0.4476379540914539, dphi_b: 0.031996010316573995, bias: 1.2477821486687146}
      inter_leg: {phi_il: 0.5758377413176335, dphi_il: 0.14182478054746345, bias: 0.38329407396059306}
      stance_knee: {phi_k_st: -0.7754322755409199, dphi_k_st: -0.8655723173851896, bias: 0.6631771813180606}
      swing_knee: {phi_k_sw: 0.37196913639397583, dphi_k_sw: -0.3352822245612407, bias: 0.22882523679817257}
      stance_ankle: {phi_a_st: -0.38414188178667086, dphi_a_st: -0.42563939956796853, bias: 0.4028764478474892}
      swing_ankle: {phi_a_sw: -0.3424782298095774, dphi_a_sw: -0.5879640157862789, bias: 0.00411102194270057}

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
    t_init: 0.5080704786375333
    learning_rates: {upper_body: 0.12171641607336253, inter_leg: 0.3082853274794495, stance_knee: 0.17563361628475446, swing_knee: 0.16035385105039918, stance_ankle: 0.48750450199009865, swing_ankle: 0.3716450270957098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4926371112198686, dphi_b: 2.445024106054176, bias: 0.9788883272763905}
      inter_leg: {phi_il: -1.5966794552159005, dphi_il: -1.162303629970791, bias: 0.9740295818494744}
      stance_knee: {phi_k_st: -2.160462039649128, dphi_k_st: -4.4553434668614145, bias: 2.2240736181022434}
      swing_knee: {phi_k_sw: 0.0019440509419371777, dphi_k_sw: -0.21659358337883, bias: 0.0793312934043895}
      stance_ankle: {phi_a_st: -2.889019045793363, dphi_a_st: -0.07630271612748944, bias: -0.5000051912728833}
      swing_ankle: {phi_a_sw: -0.2373189113535201, dphi_a_sw: -0.24264769751531243, bias: 0.047702422652698466}
    init:
      upper_body: {phi_b: -0.43982013884437904, dphi_b: 0.011270035963825809, bias: 1.3043796378498806}
      inter_leg: {phi_il: 0.5200770781152267, dphi_il: 0.12408817275606694, bias: 0.2936770122116773}
      stance_knee: {phi_k_st: -0.7908187325941288, dphi_k_st: -0.835602987789897, bias: 0.6765318545586253}
      swing_knee: {phi_k_sw: 0.38306717933201256, dphi_k_sw: -0.3559172575717032, bias: 0.31838191295558244}
      stance_ankle: {phi_a_st: -0.5085997439196731, dphi_a_st: -0.41332286789666317, bias: 0.45954075339604816}
      swing_ankle: {phi_a_sw: -0.32313518428440635, dphi_a_sw: -0.3513583845792944, bias: 0.09308937536121573}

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
    t_init: 0.5925952779235618
    learning_rates: {upper_body: 0.1665693027226553, inter_leg: 0.5967652495383916, stance_knee: 0.3065246010494692, swing_knee: 0.21697235408871196, stance_ankle: 0.32746526444507457, swing_ankle: 0.1774061534392444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4798990517804667, dphi_b: 2.470933221443777, bias: 0.9566501729984405}
      inter_leg: {phi_il: -1.7294067476486237, dphi_il: -1.1147230072069574, bias: 1.0559032703918525}
      stance_knee: {phi_k_st: -2.1679331089317873, dphi_k_st: -4.457699309300065, bias: 2.1691068317974027}
      swing_knee: {phi_k_sw: -0.0008501522282833482, dphi_k_sw: -0.20615791163859065, bias: 0.06526330363089383}
      stance_ankle: {phi_a_st: -3.022667217540543, dphi_a_st: -0.0406950338810034, bias: -0.40786463493407904}
      swing_ankle: {phi_a_sw: -0.21180493206485335, dphi_a_sw: -0.21940018080292278, bias: 0.07528158512870975}
    init:
      upper_body: {phi_b: -0.490105053556883, dphi_b: 0.05383412632417615, bias: 1.300649546464434}
      inter_leg: {phi_il: 0.5012981846787425, dphi_il: 0.23634451086316532, bias: 0.37979396645751856}
      stance_knee: {phi_k_st: -0.634355257893377, dphi_k_st: -0.8405185673382956, bias: 0.6516720001729951}
      swing_knee: {phi_k_sw: 0.3617994583252385, dphi_k_sw: -0.3876572762819244, bias: 0.21305219965284714}
      stance_ankle: {phi_a_st: -0.47811887069632536, dphi_a_st: -0.5156393956845489, bias: 0.43805067286413957}
      swing_ankle: {phi_a_sw: -0.321045216452517, dphi_a_sw: -0.3730398001811637, bias: 0.02704368737134652}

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
    t_init: 0.5047489551204246
    learning_rates: {upper_body: 0.13674409952310007, inter_leg: 0.3449094462219937, stance_knee: 0.16417841263041727, swing_knee: 0.06623680674762958, stance_ankle: 0.2826209035569427, swing_ankle: 0.07051931107648722}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4896131657225238, dphi_b: 2.4534953494138385, bias: 0.9852419169844033}
      inter_leg: {phi_il: -1.6201591435688942, dphi_il: -1.028801567106569, bias: 1.1027923186124842}
      stance_knee: {phi_k_st: -2.154201718126967, dphi_k_st: -4.497806646504371, bias: 2.2300085819868634}
      swing_knee: {phi_k_sw: 0.00306338600870571, dphi_k_sw: -0.22069375419286377, bias: 0.05611738833744845}
      stance_ankle: {phi_a_st: -2.973919793578843, dphi_a_st: -0.06300387717133851, bias: -0.48871994010309733}
      swing_ankle: {phi_a_sw: -0.251671812826359, dphi_a_sw: -0.24308926188622604, bias: 0.03615630945311474}
    init:
      upper_body: {phi_b: -0.4323915329944987, dphi_b: 0.033037539091112185, bias: 1.3067870145177864}
      inter_leg: {phi_il: 0.5329388960026551, dphi_il: 0.12133014409115317, bias: 0.3804147237249846}
      stance_knee: {phi_k_st: -0.7995618531741073, dphi_k_st: -0.868020841229643, bias: 0.6479522213138795}
      swing_knee: {phi_k_sw: 0.379721334650323, dphi_k_sw: -0.3458754021416378, bias: 0.23868192624289006}
      stance_ankle: {phi_a_st: -0.4310926881306947, dphi_a_st: -0.3596288774621766, bias: 0.4553279273207987}
      swing_ankle: {phi_a_sw: -0.31589593770277374, dphi_a_sw: -0.3765314252185427, bias: 0.08608592973850263}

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
    t_init: 0.5129681921028035
    learning_rates: {upper_body: 0.19228544346104617, inter_leg: 0.33552718246898033, stance_knee: 0.17047824296414482, swing_knee: 0.1791812039788941, stance_ankle: 0.20393403416680225, swing_ankle: 0.40704954135858207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4803447847077051, dphi_b: 2.356082555179877, bias: 1.0095795311649447}
      inter_leg: {phi_il: -1.6260579865511253, dphi_il: -1.15367208870381, bias: 1.0530226783991523}
      stance_knee: {phi_k_st: -2.147327764442482, dphi_k_st: -4.503956428166894, bias: 2.2256596509954054}
      swing_knee: {phi_k_sw: -0.019401921335512985, dphi_k_sw: -0.2206894814293351, bias: 0.07107215006045431}
      stance_ankle: {phi_a_st: -2.9764323692918633, dphi_a_st: -0.03866951314883539, bias: -0.49119143875761245}
      swing_ankle: {phi_a_sw: -0.26147368777943486, dphi_a_sw: -0.21978829126088031, bias: 0.050397867223275605}
    init:
      upper_body: {phi_b: -0.5004344988237895, dphi_b: 0.17480104967138904, bias: 1.2718832204433352}
      inter_leg: {phi_il: 0.3278846404616233, dphi_il: 0.6943022970734566, bias: 0.45662173410494195}
      stance_knee: {phi_k_st: -0.7934529934219118, dphi_k_st: -0.9626250008573413, bias: 0.6451944170433194}
      swing_knee: {phi_k_sw: 0.36256025496669136, dphi_k_sw: -0.27655906031853117, bias: 0.25972432771427606}
      stance_ankle: {phi_a_st: -0.43129245399801697, dphi_a_st: -0.3687063269393797, bias: 0.3886163644469482}
      swing_ankle: {phi_a_sw: -0.2884507238118567, dphi_a_sw: -0.36597932135949335, bias: 0.009414531300627558}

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
    t_init: 0.5783282161225994
    learning_rates: {upper_body: 0.12629442554562087, inter_leg: 0.36854957059469706, stance_knee: 0.1472822948525966, swing_knee: 0.0034731482433353195, stance_ankle: 0.566016417837771, swing_ankle: 0.0785748221612562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4918110914606673, dphi_b: 2.441482775082034, bias: 0.9810251506728571}
      inter_leg: {phi_il: -1.6259966888464565, dphi_il: -1.0278678829884278, bias: 1.0123357787988554}
      stance_knee: {phi_k_st: -2.160534549619633, dphi_k_st: -4.483539190143907, bias: 2.240016256724299}
      swing_knee: {phi_k_sw: 0.0031046103461411126, dphi_k_sw: -0.2252587123796061, bias: 0.056001219330524536}
      stance_ankle: {phi_a_st: -2.952947827375667, dphi_a_st: -0.015440506642635451, bias: -0.4754733965914408}
      swing_ankle: {phi_a_sw: -0.24366713302331627, dphi_a_sw: -0.211793404360883, bias: 0.05527388455123142}
    init:
      upper_body: {phi_b: -0.4316920115832673, dphi_b: 0.0432921672244927, bias: 1.318519669890883}
      inter_leg: {phi_il: 0.49050434079651206, dphi_il: 0.14888450387150912, bias: 0.38670425730993585}
      stance_knee: {phi_k_st: -0.7038214196322157, dphi_k_st: -0.89881975036142, bias: 0.6393822104356787}
      swing_knee: {phi_k_sw: 0.3798977910253926, dphi_k_sw: -0.454754366465531, bias: 0.23876399559456507}
      stance_ankle: {phi_a_st: -0.4023007458432492, dphi_a_st: -0.4735424420742782, bias: 0.4798125147508482}
      swing_ankle: {phi_a_sw: -0.3220357037624575, dphi_a_sw: -0.35142220153074405, bias: -0.10058068076289793}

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
    t_init: 0.765144470979127
    learning_rates: {upper_body: 0.12502174339999206, inter_leg: 0.2259944050914855, stance_knee: 0.107972989524187, swing_knee: 0.15485922282937284, stance_ankle: 0.48329240009157826, swing_ankle: 0.46295394924206484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.459494756394433, dphi_b: 2.444342152628019, bias: 0.9875140638839051}
      inter_leg: {phi_il: -1.6736930372073908, dphi_il: -1.085174728013885, bias: 1.0490037903914808}
      stance_knee: {phi_k_st: -2.1654761488948497, dphi_k_st: -4.472846959511077, bias: 2.19194843175236}
      swing_knee: {phi_k_sw: -0.012247134253269006, dphi_k_sw: -0.21663278907529365, bias: 0.08038099639014122}
      stance_ankle: {phi_a_st: -3.041491040873389, dphi_a_st: 0.008895448825776212, bias: -0.4710171352353981}
      swing_ankle: {phi_a_sw: -0.25812442428380983, dphi_a_sw: -0.3117112271293828, bias: 0.049316709101634056}
    init:
      upper_body: {phi_b: -0.4786511195008913, dphi_b: 0.027677993340000085, bias: 1.3078212348309521}
      inter_leg: {phi_il: 0.4616316589470112, dphi_il: -0.08613833125522934, bias: 0.42995030555592345}
      stance_knee: {phi_k_st: -0.7315525542985984, dphi_k_st: -0.898288853952511, bias: 0.6600333280702697}
      swing_knee: {phi_k_sw: 0.3520597002454335, dphi_k_sw: -0.24945268731544828, bias: 0.24652743826174747}
      stance_ankle: {phi_a_st: -0.3737192247453259, dphi_a_st: -0.30648106853377527, bias: 0.4006908565809201}
      swing_ankle: {phi_a_sw: -0.27133762045223975, dphi_a_sw: -0.3304813151859383, bias: 0.05050025428322879}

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
    t_init: 0.5338012835973556
    learning_rates: {upper_body: 0.13393410209688705, inter_leg: 0.3985703732089882, stance_knee: 0.3153258309391628, swing_knee: 0.01294411407268586, stance_ankle: 0.2545860244779526, swing_ankle: 0.38717039977251727}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.477983174508379, dphi_b: 2.467776728499726, bias: 0.9820304312869254}
      inter_leg: {phi_il: -1.7679938522636727, dphi_il: -1.0583564035826794, bias: 1.1030350791616286}
      stance_knee: {phi_k_st: -2.1644406210215545, dphi_k_st: -4.484329014035739, bias: 2.2035898114193566}
      swing_knee: {phi_k_sw: -0.015620027635149981, dphi_k_sw: -0.18864552622463845, bias: 0.07836356448630323}
      stance_ankle: {phi_a_st: -3.0580895894173734, dphi_a_st: -0.05828297587009835, bias: -0.44967275549428254}
      swing_ankle: {phi_a_sw: -0.294210349121642, dphi_a_sw: -0.26134791879704466, bias: 0.030219365663596648}
    init:
      upper_body: {phi_b: -0.48542223527410305, dphi_b: 0.03580292782914367, bias: 1.330280377975329}
      inter_leg: {phi_il: 0.5246676357664527, dphi_il: 0.09603430056705202, bias: 0.441375017330177}
      stance_knee: {phi_k_st: -0.6833332000583224, dphi_k_st: -0.9108506932477938, bias: 0.6530782012468318}
      swing_knee: {phi_k_sw: 0.34205518350352887, dphi_k_sw: -0.43998000178064595, bias: 0.3122434893755229}
      stance_ankle: {phi_a_st: -0.3609934283893325, dphi_a_st: -0.3015193870018066, bias: 0.420547091870209}
      swing_ankle: {phi_a_sw: -0.4202917234254397, dphi_a_sw: -0.3103448422230907, bias: 0.0907930531107931}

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
    t_init: 0.7149718567328806
    learning_rates: {upper_body: 0.04644201906954974, inter_leg: 0.3711916736875651, stance_knee: 0.35662252314873544, swing_knee: 0.1167090848717123, stance_ankle: 0.35151632728012194, swing_ankle: 0.34586450915587197}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.481369769445285, dphi_b: 2.457247768219667, bias: 0.9842886811014528}
      inter_leg: {phi_il: -1.6190243351297882, dphi_il: -1.0212174741434248, bias: 1.0037996549075932}
      stance_knee: {phi_k_st: -2.1357230175547786, dphi_k_st: -4.483210189265252, bias: 2.2376168985558884}
      swing_knee: {phi_k_sw: -0.012305621223353384, dphi_k_sw: -0.17720941403982318, bias: 0.08082945212353679}
      stance_ankle: {phi_a_st: -3.020497115479018, dphi_a_st: -0.02994182205398941, bias: -0.4557930319770612}
      swing_ankle: {phi_a_sw: -0.28189258932509337, dphi_a_sw: -0.1915843815642595, bias: 0.00925648531888422}
    init:
      upper_body: {phi_b: -0.5162642000816988, dphi_b: 0.040725721844696215, bias: 1.2667890151503716}
      inter_leg: {phi_il: 0.4375869279359056, dphi_il: 0.09488776569760236, bias: 0.4607328667357878}
      stance_knee: {phi_k_st: -0.7493799155641525, dphi_k_st: -0.8738661928575755, bias: 0.6737684241069531}
      swing_knee: {phi_k_sw: 0.3743928190395516, dphi_k_sw: -0.43667806039831925, bias: 0.31256947743239216}
      stance_ankle: {phi_a_st: -0.40322081691788664, dphi_a_st: -0.2730269065589024, bias: 0.43989857286743994}
      swing_ankle: {phi_a_sw: -0.43886507968710003, dphi_a_sw: -0.32372053907965365, bias: 0.0008912915336557817}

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
    t_init: 0.6516083645555611
    learning_rates: {upper_body: 0.1381553938789231, inter_leg: 0.3588714840285949, stance_knee: 0.23913170339646736, swing_knee: 0.031539505170049956, stance_ankle: 0.2832282095857946, swing_ankle: 0.4420629771519729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4787840772369572, dphi_b: 2.4676781361002407, bias: 0.9893536834130606}
      inter_leg: {phi_il: -1.7605729925125553, dphi_il: -1.0916689342614525, bias: 1.1030246045777503}
      stance_knee: {phi_k_st: -2.176743353372024, dphi_k_st: -4.485055451811071, bias: 2.217324932501965}
      swing_knee: {phi_k_sw: -0.0008694185611065781, dphi_k_sw: -0.17251545481550534, bias: 0.079314687306478}
      stance_ankle: {phi_a_st: -3.063746104223044, dphi_a_st: -0.05829295352284603, bias: -0.45775026028779736}
      swing_ankle: {phi_a_sw: -0.305748944864773, dphi_a_sw: -0.192551921071058, bias: 0.052109252050763416}
    init:
      upper_body: {phi_b: -0.4827674058040752, dphi_b: 0.03253404407470918, bias: 1.2850940613026207}
      inter_leg: {phi_il: 0.5002014099198889, dphi_il: 0.12144249411752533, bias: 0.4544991403106958}
      stance_knee: {phi_k_st: -0.6804328278202526, dphi_k_st: -0.9115971660955696, bias: 0.6769537401772334}
      swing_knee: {phi_k_sw: 0.3929727640775611, dphi_k_sw: -0.44020629601524075, bias: 0.3112203305461307}
      stance_ankle: {phi_a_st: -0.3690401255454393, dphi_a_st: -0.4339774703422912, bias: 0.42360169908424233}
      swing_ankle: {phi_a_sw: -0.42289947325154853, dphi_a_sw: -0.39624320574684724, bias: 0.031184589729916244}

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
    t_init: 0.6516083645555611
    learning_rates: {upper_body: 0.1381553938789231, inter_leg: 0.3588714840285949, stance_knee: 0.23913170339646736, swing_knee: 0.031539505170049956, stance_ankle: 0.4809711531206254, swing_ankle: 0.3553000458180837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4868022182985199, dphi_b: 2.4676781361002407, bias: 0.9893536834130606}
      inter_leg: {phi_il: -1.7605729925125553, dphi_il: -1.140326913080879, bias: 1.1030246045777503}
      stance_knee: {phi_k_st: -2.176743353372024, dphi_k_st: -4.485055451811071, bias: 2.220636215302499}
      swing_knee: {phi_k_sw: -0.0008694185611065781, dphi_k_sw: -0.1993963559243336, bias: 0.061407897862366216}
      stance_ankle: {phi_a_st: -3.023013858622761, dphi_a_st: -0.05829295352284603, bias: -0.48763294055854584}
      swing_ankle: {phi_a_sw: -0.29887131939332906, dphi_a_sw: -0.192551921071058, bias: 0.052109252050763416}
    init:
      upper_body: {phi_b: -0.5312069304700737, dphi_b: 0.03253404407470918, bias: 1.2850940613026207}
      inter_leg: {phi_il: 0.5002014099198889, dphi_il: 0.6433656172318888, bias: 0.4544991403106958}
      stance_knee: {phi_k_st: -0.6804328278202526, dphi_k_st: -0.9115971660955696, bias: 0.6622825235372551}
      swing_knee: {phi_k_sw: 0.3929727640775611, dphi_k_sw: -0.28104310159355306, bias: 0.23696527876476658}
      stance_ankle: {phi_a_st: -0.4116627522642387, dphi_a_st: -0.4339774703422912, bias: 0.38602116811840087}
      swing_ankle: {phi_a_sw: -0.42501836438499474, dphi_a_sw: -0.39624320574684724, bias: 0.031184589729916244}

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
    t_init: 0.5416044739364744
    learning_rates: {upper_body: 0.14298505375991116, inter_leg: 0.2742271245750525, stance_knee: 0.007275442012224645, swing_knee: 0.002988395778042434, stance_ankle: 0.19410508856819755, swing_ankle: 0.3586634633974058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4711696711796913, dphi_b: 2.460724594149138, bias: 0.9848998194610157}
      inter_leg: {phi_il: -1.7396038426239895, dphi_il: -1.0035709566159383, bias: 1.1050880449190437}
      stance_knee: {phi_k_st: -2.142982929079057, dphi_k_st: -4.490410984863199, bias: 2.1898555402652726}
      swing_knee: {phi_k_sw: 0.003073332558803648, dphi_k_sw: -0.21855496576191888, bias: 0.05619388740266013}
      stance_ankle: {phi_a_st: -3.0605364965519266, dphi_a_st: -0.01361569695044603, bias: -0.4130264263497907}
      swing_ankle: {phi_a_sw: -0.32322634758406815, dphi_a_sw: -0.19549230477857243, bias: 0.08974523729559465}
    init:
      upper_body: {phi_b: -0.49417111362495036, dphi_b: 0.024629866252890115, bias: 1.3247338900583492}
      inter_leg: {phi_il: 0.5120237773629499, dphi_il: 0.10109475494132436, bias: 0.4808529724498815}
      stance_knee: {phi_k_st: -0.7066225661599164, dphi_k_st: -0.9176509256481244, bias: 0.7022800817509702}
      swing_knee: {phi_k_sw: 0.36222212173818136, dphi_k_sw: -0.3386669990796845, bias: 0.23336710518187434}
      stance_ankle: {phi_a_st: -0.3568045731571874, dphi_a_st: -0.40869324264615303, bias: 0.39337362835789647}
      swing_ankle: {phi_a_sw: -0.41756324589185495, dphi_a_sw: -0.31471781343757477, bias: 0.06284461157234762}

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
    t_init: 0.5954210794395535
    learning_rates: {upper_body: 0.13792862519953591, inter_leg: 0.32323376369930784, stance_knee: 0.10922570357807042, swing_knee: 0.00904590703458957, stance_ankle: 0.11150680399871518, swing_ankle: 0.40145991688082766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4850085887992404, dphi_b: 2.467129065885133, bias: 0.9835527886464465}
      inter_leg: {phi_il: -1.7651217537953647, dphi_il: -1.117607557189182, bias: 1.0766448443515388}
      stance_knee: {phi_k_st: -2.176815938762862, dphi_k_st: -4.468251435349987, bias: 2.2352235952493946}
      swing_knee: {phi_k_sw: -0.0016174652998394987, dphi_k_sw: -0.18984022514226412, bias: 0.06585604581482545}
      stance_ankle: {phi_a_st: -3.0533386512313436, dphi_a_st: -0.14124974874159105, bias: -0.516486263687903}
      swing_ankle: {phi_a_sw: -0.28311790905888906, dphi_a_sw: -0.23397629269177836, bias: 0.046030192346012494}
    init:
      upper_body: {phi_b: -0.5558367989272366, dphi_b: 0.020575436278199577, bias: 1.2819628194611656}
      inter_leg: {phi_il: 0.519132071023068, dphi_il: 0.09771377453565615, bias: 0.43637728698804}
      stance_knee: {phi_k_st: -0.6895857485900136, dphi_k_st: -0.9129621187228094, bias: 0.6940027736594138}
      swing_knee: {phi_k_sw: 0.3850811907068759, dphi_k_sw: -0.4487578486770045, bias: 0.23960944371145335}
      stance_ankle: {phi_a_st: -0.3859122239164206, dphi_a_st: -0.3966179656341051, bias: 0.3800528052207424}
      swing_ankle: {phi_a_sw: -0.3900667114441734, dphi_a_sw: -0.4326290700755351, bias: 0.07509944922750375}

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
    t_init: 0.6341193370774423
    learning_rates: {upper_body: 0.04569176174697821, inter_leg: 0.44245038307360063, stance_knee: 0.08779845301672104, swing_knee: 0.07865930483719052, stance_ankle: 0.29604992403544067, swing_ankle: 0.4003996985519649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4908323249752478, dphi_b: 2.4441982124650967, bias: 0.9855546117713073}
      inter_leg: {phi_il: -1.7480348032685025, dphi_il: -1.137535956352586, bias: 1.0746239370533661}
      stance_knee: {phi_k_st: -2.181154720417441, dphi_k_st: -4.47515485123761, bias: 2.2039268094837925}
      swing_knee: {phi_k_sw: -0.0018514501495217504, dphi_k_sw: -0.18864698020100984, bias: 0.06306651485011118}
      stance_ankle: {phi_a_st: -3.023921249962974, dphi_a_st: -0.028281187969810113, bias: -0.44598655674659715}
      swing_ankle: {phi_a_sw: -0.2803683570772329, dphi_a_sw: -0.1630257921053844, bias: 0.05682099584070136}
    init:
      upper_body: {phi_b: -0.5281948590961931, dphi_b: 0.038426241859763614, bias: 1.2843840613383595}
      inter_leg: {phi_il: 0.4890775793273584, dphi_il: 0.6505868574061157, bias: 0.34728869880628016}
      stance_knee: {phi_k_st: -0.6807772956283065, dphi_k_st: -0.9096192974945436, bias: 0.6657778253361969}
      swing_knee: {phi_k_sw: 0.3850348956251136, dphi_k_sw: -0.4323585069053632, bias: 0.2408995810047025}
      stance_ankle: {phi_a_st: -0.40457630040496073, dphi_a_st: -0.40453651763869014, bias: 0.42793479461692174}
      swing_ankle: {phi_a_sw: -0.43443218221019814, dphi_a_sw: -0.33229200160425254, bias: 0.05417751812533472}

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
    t_init: 0.6137806749710345
    learning_rates: {upper_body: 0.019998669708641628, inter_leg: 0.454240081422676, stance_knee: 0.19216858590158917, swing_knee: 0.11159407044319143, stance_ankle: 0.3370261065372838, swing_ankle: 0.43794914702534216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4922246676044304, dphi_b: 2.4453744942748337, bias: 0.9848182681027801}
      inter_leg: {phi_il: -1.7041080247881302, dphi_il: -1.1509332159249936, bias: 1.05358364539478}
      stance_knee: {phi_k_st: -2.1820594694011555, dphi_k_st: -4.479960077061509, bias: 2.203394620002397}
      swing_knee: {phi_k_sw: 0.0008942086447555158, dphi_k_sw: -0.19515017326302175, bias: 0.062381251877014945}
      stance_ankle: {phi_a_st: -3.0187789957248885, dphi_a_st: -0.03977901038344771, bias: -0.44297078270051654}
      swing_ankle: {phi_a_sw: -0.31223581201383843, dphi_a_sw: -0.20236658717350764, bias: 0.056019390542465686}
    init:
      upper_body: {phi_b: -0.5258250990622495, dphi_b: 0.038406837376779045, bias: 1.2848139683674145}
      inter_leg: {phi_il: 0.5035818783040831, dphi_il: 0.6558024747607476, bias: 0.37667753361801426}
      stance_knee: {phi_k_st: -0.6823118536573909, dphi_k_st: -0.9162305040735595, bias: 0.656396162899252}
      swing_knee: {phi_k_sw: 0.37921754196336604, dphi_k_sw: -0.4374505764770555, bias: 0.23929402456286217}
      stance_ankle: {phi_a_st: -0.3851839707876639, dphi_a_st: -0.4230686356500594, bias: 0.42952779393195584}
      swing_ankle: {phi_a_sw: -0.40908587107349187, dphi_a_sw: -0.3360882328534568, bias: 0.08048358073688927}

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
    t_init: 0.5786799483216181
    learning_rates: {upper_body: 0.06057168418734669, inter_leg: 0.5013099064716242, stance_knee: 0.3067011303356041, swing_knee: 0.07558198681280191, stance_ankle: 0.5233948233831797, swing_ankle: 0.20979162592241904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4607493792576056, dphi_b: 2.454924487167515, bias: 1.008474093290451}
      inter_leg: {phi_il: -1.7627854505980998, dphi_il: -1.040084566726939, bias: 1.0815015759754072}
      stance_knee: {phi_k_st: -2.1475423795911066, dphi_k_st: -4.450745364426167, bias: 2.1772298413435274}
      swing_knee: {phi_k_sw: -0.010658453493981025, dphi_k_sw: -0.18259137407593112, bias: 0.06547488322652653}
      stance_ankle: {phi_a_st: -3.0342188720406975, dphi_a_st: 0.00032130876280236573, bias: -0.4665935435508461}
      swing_ankle: {phi_a_sw: -0.2089636633571725, dphi_a_sw: -0.30595549444171893, bias: 0.052812546780764226}
    init:
      upper_body: {phi_b: -0.43377809209960955, dphi_b: 0.029073923027627038, bias: 1.2880479896180121}
      inter_leg: {phi_il: 0.6206026156616449, dphi_il: 0.09482030609420358, bias: 0.502292727737002}
      stance_knee: {phi_k_st: -0.7304581946409336, dphi_k_st: -0.9164136008191592, bias: 0.6859892514347387}
      swing_knee: {phi_k_sw: 0.39047989573744574, dphi_k_sw: -0.4450010190151689, bias: 0.26799853579352795}
      stance_ankle: {phi_a_st: -0.3530827950024694, dphi_a_st: -0.4793287184116815, bias: 0.37949895836946285}
      swing_ankle: {phi_a_sw: -0.2726733042852253, dphi_a_sw: -0.4048054584547167, bias: -0.0977213157416404}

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
    t_init: 0.5086920204012297
    learning_rates: {upper_body: 0.15482257067752606, inter_leg: 0.38415240302881554, stance_knee: 0.3033341502927172, swing_knee: 0.11312505426662021, stance_ankle: 0.15941127190082435, swing_ankle: 0.0906976103399316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4943147434976047, dphi_b: 2.443913262901551, bias: 0.9868200113142575}
      inter_leg: {phi_il: -1.7149271296683344, dphi_il: -1.020140496543453, bias: 1.073864109066273}
      stance_knee: {phi_k_st: -2.1724047784691054, dphi_k_st: -4.4407551329470625, bias: 2.21177321779598}
      swing_knee: {phi_k_sw: -0.009724242245536694, dphi_k_sw: -0.17831292828455322, bias: 0.06264742259605523}
      stance_ankle: {phi_a_st: -2.966512302536398, dphi_a_st: 0.006734747756294571, bias: -0.47189097679449954}
      swing_ankle: {phi_a_sw: -0.31298785803116846, dphi_a_sw: -0.2194755915726333, bias: 0.05076419506012777}
    init:
      upper_body: {phi_b: -0.526929626850898, dphi_b: 0.02813844044565469, bias: 1.2910112947651626}
      inter_leg: {phi_il: 0.5123088455924889, dphi_il: 0.09434142739608942, bias: 0.36150435163670147}
      stance_knee: {phi_k_st: -0.6651560958708734, dphi_k_st: -0.8644055703046178, bias: 0.670747118655856}
      swing_knee: {phi_k_sw: 0.37520791620374244, dphi_k_sw: -0.4415048365461556, bias: 0.24403809865537707}
      stance_ankle: {phi_a_st: -0.29322814842379014, dphi_a_st: -0.4072653757618983, bias: 0.4450574482411329}
      swing_ankle: {phi_a_sw: -0.39159862092363734, dphi_a_sw: -0.34407557935170935, bias: -0.10506135049579206}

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
    t_init: 0.4341624947643212
    learning_rates: {upper_body: 0.21094005822924888, inter_leg: 0.47446609394050104, stance_knee: 0.3147458056499139, swing_knee: 0.07244054752752163, stance_ankle: 0.37254077032349053, swing_ankle: 0.09486153622831392}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4883278339010624, dphi_b: 2.4853553637280528, bias: 0.999680412847426}
      inter_leg: {phi_il: -1.6985310123216393, dphi_il: -1.0183485887660375, bias: 1.0323548636525417}
      stance_knee: {phi_k_st: -2.175479985759529, dphi_k_st: -4.449336986597081, bias: 2.2302273793564376}
      swing_knee: {phi_k_sw: -0.008255138621542599, dphi_k_sw: -0.18388663198936403, bias: 0.07321280302789923}
      stance_ankle: {phi_a_st: -2.9753425722774263, dphi_a_st: 0.008472133160063847, bias: -0.47049101211177774}
      swing_ankle: {phi_a_sw: -0.2979548795000744, dphi_a_sw: -0.2125582697611746, bias: 0.06306006254800847}
    init:
      upper_body: {phi_b: -0.43810549311160596, dphi_b: 0.004187497654995637, bias: 1.2772071712147386}
      inter_leg: {phi_il: 0.42681433722900036, dphi_il: 0.03412000665746208, bias: 0.38110854791859927}
      stance_knee: {phi_k_st: -0.7384772129322753, dphi_k_st: -0.8658274121139533, bias: 0.6567133789325761}
      swing_knee: {phi_k_sw: 0.37559055706042993, dphi_k_sw: -0.4418495634572979, bias: 0.31942091203480844}
      stance_ankle: {phi_a_st: -0.28909953461457233, dphi_a_st: -0.41021530537219014, bias: 0.4302334652771331}
      swing_ankle: {phi_a_sw: -0.44238174770395783, dphi_a_sw: -0.34294659602044525, bias: 0.02456736136406076}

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
    t_init: 0.4974789259823968
    learning_rates: {upper_body: 0.1460007075271582, inter_leg: 0.5256509185253055, stance_knee: 0.02275891079396615, swing_knee: 0.02779597062432132, stance_ankle: 0.3401318479553514, swing_ankle: 0.04346951947427312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4473186778365041, dphi_b: 2.4505521751776356, bias: 0.9926664274900485}
      inter_leg: {phi_il: -1.5534002148718526, dphi_il: -1.1324656460246718, bias: 1.0367243739747944}
      stance_knee: {phi_k_st: -2.169749808617768, dphi_k_st: -4.496702166508413, bias: 2.2082122894323306}
      swing_knee: {phi_k_sw: -0.008772491158045527, dphi_k_sw: -0.18136449041884198, bias: 0.06345281685562681}
      stance_ankle: {phi_a_st: -2.9674758714883476, dphi_a_st: -0.012989520304745544, bias: -0.4359347434862646}
      swing_ankle: {phi_a_sw: -0.31551267326415844, dphi_a_sw: -0.220810703725515, bias: 0.10142242551096103}
    init:
      upper_body: {phi_b: -0.5401690981563743, dphi_b: 0.06396649670971243, bias: 1.2985467590986746}
      inter_leg: {phi_il: 0.49001722615722804, dphi_il: 0.6392345791115691, bias: 0.34331816116847275}
      stance_knee: {phi_k_st: -0.6683345589005241, dphi_k_st: -0.9141171650750988, bias: 0.6722179415525991}
      swing_knee: {phi_k_sw: 0.38113215528276284, dphi_k_sw: -0.44745657775748865, bias: 0.24543540971165168}
      stance_ankle: {phi_a_st: -0.2965913194034916, dphi_a_st: -0.40947940680212935, bias: 0.4263243901741833}
      swing_ankle: {phi_a_sw: -0.4509166252325769, dphi_a_sw: -0.3441858336601139, bias: 0.04589632678384203}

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
    t_init: 0.5246389425952307
    learning_rates: {upper_body: 0.13213833286383503, inter_leg: 0.4822072270260884, stance_knee: 0.1290583613993115, swing_knee: 0.06338594825991364, stance_ankle: 0.35970046029589, swing_ankle: 0.16174303292434908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5155539545968404, dphi_b: 2.445112829667624, bias: 0.9957240642830132}
      inter_leg: {phi_il: -1.592809711042583, dphi_il: -1.141995951269378, bias: 1.065385929675936}
      stance_knee: {phi_k_st: -2.177814276545423, dphi_k_st: -4.509030862407854, bias: 2.241130901009586}
      swing_knee: {phi_k_sw: -0.022161324637861343, dphi_k_sw: -0.17755159976886556, bias: 0.06595369715204799}
      stance_ankle: {phi_a_st: -3.0744553623413693, dphi_a_st: 0.0008624292406843505, bias: -0.40545203366177407}
      swing_ankle: {phi_a_sw: -0.34470528427570246, dphi_a_sw: -0.3010741288789439, bias: 0.0712800285978086}
    init:
      upper_body: {phi_b: -0.4693113816337702, dphi_b: 0.030483913083011786, bias: 1.312867010590844}
      inter_leg: {phi_il: 0.5257872257523706, dphi_il: 0.5986861425997244, bias: 0.3339522412485718}
      stance_knee: {phi_k_st: -0.6891830251096269, dphi_k_st: -0.9135383222997701, bias: 0.6759441730427364}
      swing_knee: {phi_k_sw: 0.3837037967315524, dphi_k_sw: -0.4603488600159178, bias: 0.25973957073178733}
      stance_ankle: {phi_a_st: -0.33498828919029433, dphi_a_st: -0.38974988523169174, bias: 0.42412339659840737}
      swing_ankle: {phi_a_sw: -0.4375414550444792, dphi_a_sw: -0.41610213319089967, bias: 0.031303193820752306}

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
    t_init: 0.40556349469975916
    learning_rates: {upper_body: 0.08335205518782876, inter_leg: 0.39969155754269053, stance_knee: 0.03135417554516447, swing_knee: 0.22685727987488427, stance_ankle: 0.2290597348032993, swing_ankle: 0.1589540126270333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4789525848313076, dphi_b: 2.4812927709050037, bias: 1.0242070050019574}
      inter_leg: {phi_il: -1.7168454219838374, dphi_il: -1.1298885479709506, bias: 1.1198150269988716}
      stance_knee: {phi_k_st: -2.1437607034689, dphi_k_st: -4.475447239910725, bias: 2.1858055844926882}
      swing_knee: {phi_k_sw: -0.009779162340250728, dphi_k_sw: -0.20553999696553626, bias: 0.062209535769175574}
      stance_ankle: {phi_a_st: -2.9984890672067093, dphi_a_st: 0.005964289071696513, bias: -0.4824225550043931}
      swing_ankle: {phi_a_sw: -0.30986812854479895, dphi_a_sw: -0.24759394318459121, bias: 0.034055685465731046}
    init:
      upper_body: {phi_b: -0.42021252500900186, dphi_b: 0.019612426897720275, bias: 1.3057643841756739}
      inter_leg: {phi_il: 0.6100430169881819, dphi_il: 0.559232645985289, bias: 0.33269961291439254}
      stance_knee: {phi_k_st: -0.7381817497051841, dphi_k_st: -0.8934620640138242, bias: 0.6772750826739341}
      swing_knee: {phi_k_sw: 0.37436931138990515, dphi_k_sw: -0.44855330043524366, bias: 0.2678818567882697}
      stance_ankle: {phi_a_st: -0.30991271053306163, dphi_a_st: -0.3692520981014767, bias: 0.40602486891486156}
      swing_ankle: {phi_a_sw: -0.38822291374016826, dphi_a_sw: -0.4266659847696068, bias: 0.08939767057301096}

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
    t_init: 0.4179050418754764
    learning_rates: {upper_body: 0.265310356030193, inter_leg: 0.4222140943153898, stance_knee: 0.08964260332536947, swing_knee: 0.03153995340677932, stance_ankle: 0.32502281193079924, swing_ankle: 0.12208618949133013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4903621921329975, dphi_b: 2.4831329372301645, bias: 1.0004038911227213}
      inter_leg: {phi_il: -1.6071124327730113, dphi_il: -1.1123963532223475, bias: 1.0422971061316577}
      stance_knee: {phi_k_st: -2.1815419105625393, dphi_k_st: -4.512169151912962, bias: 2.230075624448734}
      swing_knee: {phi_k_sw: -0.01110016118232271, dphi_k_sw: -0.1811768408055702, bias: 0.06169045538628881}
      stance_ankle: {phi_a_st: -3.0689813908422083, dphi_a_st: -0.02516272563145265, bias: -0.46616103918207785}
      swing_ankle: {phi_a_sw: -0.30855580677616357, dphi_a_sw: -0.2345401419694768, bias: 0.05246146672318236}
    init:
      upper_body: {phi_b: -0.4992946994079461, dphi_b: 0.04611942314948044, bias: 1.3198373550920806}
      inter_leg: {phi_il: 0.4865793744495677, dphi_il: 0.6234902935781202, bias: 0.5416111630993934}
      stance_knee: {phi_k_st: -0.6562935604899767, dphi_k_st: -0.9165811461950703, bias: 0.6729052498142126}
      swing_knee: {phi_k_sw: 0.3816294625504009, dphi_k_sw: -0.45643368085262415, bias: 0.2626903284501487}
      stance_ankle: {phi_a_st: -0.4705474217544785, dphi_a_st: -0.42929564905397644, bias: 0.3594349316283551}
      swing_ankle: {phi_a_sw: -0.40230652347559515, dphi_a_sw: -0.4313249149743919, bias: 0.024581957005173172}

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
    t_init: 0.52060858210279
    learning_rates: {upper_body: 0.0458845941481647, inter_leg: 0.32185762424977693, stance_knee: 0.11133383926530324, swing_knee: 0.10209471480458089, stance_ankle: 0.3700253932981035, swing_ankle: 0.34507225010044207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4987129930842833, dphi_b: 2.4412890359266846, bias: 0.9841457456096742}
      inter_leg: {phi_il: -1.6397314687653783, dphi_il: -1.1850398914242084, bias: 1.0448525963029354}
      stance_knee: {phi_k_st: -2.1747641413214747, dphi_k_st: -4.50827386721074, bias: 2.1955167644020435}
      swing_knee: {phi_k_sw: -0.021478278912093536, dphi_k_sw: -0.18711093098194903, bias: 0.06187873891438446}
      stance_ankle: {phi_a_st: -2.9688125463615305, dphi_a_st: -0.03335165695727721, bias: -0.41451151473610137}
      swing_ankle: {phi_a_sw: -0.2782698442816325, dphi_a_sw: -0.17728539455820658, bias: 0.09378017612745855}
    init:
      upper_body: {phi_b: -0.490172719452963, dphi_b: 0.03833413274509419, bias: 1.2870466248268142}
      inter_leg: {phi_il: 0.51101870216661, dphi_il: 0.6165151557550327, bias: 0.5324418931930057}
      stance_knee: {phi_k_st: -0.6757296845682009, dphi_k_st: -0.9077367860709873, bias: 0.6611154520887832}
      swing_knee: {phi_k_sw: 0.3688753017084489, dphi_k_sw: -0.42908722535579, bias: 0.25341563956666213}
      stance_ankle: {phi_a_st: -0.30876321395532025, dphi_a_st: -0.3803793296901578, bias: 0.3749978053759169}
      swing_ankle: {phi_a_sw: -0.24869593956087202, dphi_a_sw: -0.3265915069625951, bias: -0.1619059621965739}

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
    t_init: 0.4156743890098105
    learning_rates: {upper_body: 0.026011630779289464, inter_leg: 0.34130139990313896, stance_knee: 0.14729902255135716, swing_knee: 0.11091405812478675, stance_ankle: 0.26751414485062236, swing_ankle: 0.01899860005066418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5073507915658109, dphi_b: 2.468377194997209, bias: 0.9929198089340439}
      inter_leg: {phi_il: -1.648509419120999, dphi_il: -1.1383590084633297, bias: 1.0199226679936617}
      stance_knee: {phi_k_st: -2.1733875806427587, dphi_k_st: -4.455990532662182, bias: 2.2288986371085375}
      swing_knee: {phi_k_sw: 0.0008797005115850163, dphi_k_sw: -0.2024715757618681, bias: 0.062462434656742886}
      stance_ankle: {phi_a_st: -2.965756151391367, dphi_a_st: -0.08311372515970382, bias: -0.40713788680128843}
      swing_ankle: {phi_a_sw: -0.3264285567168703, dphi_a_sw: -0.21894871246292388, bias: 0.07379867432946384}
    init:
      upper_body: {phi_b: -0.5280590869561755, dphi_b: 0.038674075850212083, bias: 1.2861467136643698}
      inter_leg: {phi_il: 0.4104830591299044, dphi_il: 0.596656364982976, bias: 0.38954323073298225}
      stance_knee: {phi_k_st: -0.6698795798934499, dphi_k_st: -0.8367803290792468, bias: 0.6849033548459869}
      swing_knee: {phi_k_sw: 0.38048974640818456, dphi_k_sw: -0.4558869260517211, bias: 0.25397230219207967}
      stance_ankle: {phi_a_st: -0.30816547630640967, dphi_a_st: -0.41401400808984207, bias: 0.359917583969964}
      swing_ankle: {phi_a_sw: -0.40109730125474796, dphi_a_sw: -0.3348293638285227, bias: 0.03312631545075486}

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
    t_init: 0.369005453176975
    learning_rates: {upper_body: 0.047085322072149285, inter_leg: 0.4322049529429808, stance_knee: 0.09030246641820136, swing_knee: 0.08786676200293742, stance_ankle: 0.44339713403495956, swing_ankle: 0.16698777883379293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4989606496131958, dphi_b: 2.43874820553989, bias: 0.9843556597825887}
      inter_leg: {phi_il: -1.5776218368744177, dphi_il: -1.1572652788250306, bias: 1.0220286794885067}
      stance_knee: {phi_k_st: -2.1818866781311286, dphi_k_st: -4.507410786994065, bias: 2.2429473852067816}
      swing_knee: {phi_k_sw: -0.0053945729965517225, dphi_k_sw: -0.1778180061749869, bias: 0.06057091425855705}
      stance_ankle: {phi_a_st: -2.9632436811660394, dphi_a_st: 0.027546419888704737, bias: -0.4237834867615353}
      swing_ankle: {phi_a_sw: -0.3039684459266558, dphi_a_sw: -0.223933923975941, bias: 0.03370330166270807}
    init:
      upper_body: {phi_b: -0.4732461965589607, dphi_b: 0.039229860171617004, bias: 1.2872908978454471}
      inter_leg: {phi_il: 0.5152276100876365, dphi_il: 0.6604116140190307, bias: 0.5210121618780982}
      stance_knee: {phi_k_st: -0.6540731770744621, dphi_k_st: -0.9090957378918214, bias: 0.6800009685877016}
      swing_knee: {phi_k_sw: 0.3769334961305299, dphi_k_sw: -0.44933367135875685, bias: 0.2617542223298366}
      stance_ankle: {phi_a_st: -0.31262419983395934, dphi_a_st: -0.41113224019021294, bias: 0.33011570995135375}
      swing_ankle: {phi_a_sw: -0.4147378197382214, dphi_a_sw: -0.3436357669881969, bias: 0.020438243482959143}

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
    t_init: 0.5840265302830991
    learning_rates: {upper_body: 0.09771469411334378, inter_leg: 0.4356092551398238, stance_knee: 0.15221424936450562, swing_knee: 0.00399900990127158, stance_ankle: 0.2950695633641098, swing_ankle: 0.16477058547034729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4975222889214883, dphi_b: 2.429345049601983, bias: 0.9821273612197925}
      inter_leg: {phi_il: -1.6083984000712177, dphi_il: -1.1258142050197946, bias: 1.070104020381591}
      stance_knee: {phi_k_st: -2.16404578568459, dphi_k_st: -4.4933888713298105, bias: 2.2292859312524866}
      swing_knee: {phi_k_sw: -0.00691766591170863, dphi_k_sw: -0.1799986055206394, bias: 0.06714539223844374}
      stance_ankle: {phi_a_st: -3.0369104619857037, dphi_a_st: -0.01084618489299298, bias: -0.435383915579201}
      swing_ankle: {phi_a_sw: -0.3209197981311721, dphi_a_sw: -0.2194248639905807, bias: 0.07604144560557767}
    init:
      upper_body: {phi_b: -0.49719663617889587, dphi_b: 0.014698549662831704, bias: 1.3120162315529724}
      inter_leg: {phi_il: 0.5199661968609, dphi_il: 0.6019375029458085, bias: 0.31886894836712565}
      stance_knee: {phi_k_st: -0.6747933563092269, dphi_k_st: -0.8753790626345803, bias: 0.6618868171958601}
      swing_knee: {phi_k_sw: 0.38268193717857185, dphi_k_sw: -0.46032622657740996, bias: 0.25844389321012495}
      stance_ankle: {phi_a_st: -0.4176893971298111, dphi_a_st: -0.37138834662968384, bias: 0.34205043030351445}
      swing_ankle: {phi_a_sw: -0.3572645991197435, dphi_a_sw: -0.380414469553957, bias: -0.1187149224608905}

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
    t_init: 0.47387601173571203
    learning_rates: {upper_body: 0.2382761234870595, inter_leg: 0.4996648659279358, stance_knee: 0.16788804817178501, swing_knee: 0.14280602040109514, stance_ankle: 0.09288018474992346, swing_ankle: 0.2246954952273232}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5120345039254812, dphi_b: 2.4351606691846857, bias: 0.9489732970905106}
      inter_leg: {phi_il: -1.6678358551168149, dphi_il: -1.1742884174523713, bias: 1.017712528492654}
      stance_knee: {phi_k_st: -2.16352193407946, dphi_k_st: -4.491968881077198, bias: 2.2241301788184415}
      swing_knee: {phi_k_sw: -0.015329144933440658, dphi_k_sw: -0.17177010134254292, bias: 0.08075407943342397}
      stance_ankle: {phi_a_st: -2.973250589666238, dphi_a_st: -0.03723804717311904, bias: -0.44012106143329505}
      swing_ankle: {phi_a_sw: -0.34553050787977724, dphi_a_sw: -0.2154679036117824, bias: 0.0845523475138079}
    init:
      upper_body: {phi_b: -0.4994401136259208, dphi_b: 0.053006134089283966, bias: 1.3005789845697693}
      inter_leg: {phi_il: 0.589082006854668, dphi_il: 0.5983673507862036, bias: 0.2928608730988831}
      stance_knee: {phi_k_st: -0.6559376738078782, dphi_k_st: -0.8669276037290037, bias: 0.6603364540932011}
      swing_knee: {phi_k_sw: 0.3662848319366065, dphi_k_sw: -0.4604361087295772, bias: 0.26329577786687003}
      stance_ankle: {phi_a_st: -0.29725852163305894, dphi_a_st: -0.3928893313962026, bias: 0.3330831970725007}
      swing_ankle: {phi_a_sw: -0.24205861869147838, dphi_a_sw: -0.4811932042848742, bias: -0.08320784857128158}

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
    t_init: 0.5381338810608968
    learning_rates: {upper_body: 0.05853332133004042, inter_leg: 0.5701766854738927, stance_knee: 0.1862291323848572, swing_knee: 0.07614679206164011, stance_ankle: 0.4330530117531602, swing_ankle: 0.13687230940332656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4964051150962188, dphi_b: 2.4519867913465476, bias: 0.97076915419591}
      inter_leg: {phi_il: -1.6610842377230564, dphi_il: -1.1001326622923528, bias: 1.0697394521136387}
      stance_knee: {phi_k_st: -2.178802205717221, dphi_k_st: -4.4989399331545705, bias: 2.203788422921779}
      swing_knee: {phi_k_sw: 0.009019223772110816, dphi_k_sw: -0.17769914180589427, bias: 0.056601424744426455}
      stance_ankle: {phi_a_st: -2.964202925541916, dphi_a_st: -0.0245914253370544, bias: -0.43222203863971537}
      swing_ankle: {phi_a_sw: -0.309407167456486, dphi_a_sw: -0.2401173042868746, bias: 0.06227753675377983}
    init:
      upper_body: {phi_b: -0.48442457191218335, dphi_b: 0.031414200026455105, bias: 1.2846681241209679}
      inter_leg: {phi_il: 0.43603966818171275, dphi_il: 0.6206538607958676, bias: 0.3728655863656755}
      stance_knee: {phi_k_st: -0.7404538450048888, dphi_k_st: -0.928241422847006, bias: 0.6563117233971283}
      swing_knee: {phi_k_sw: 0.3796294426413306, dphi_k_sw: -0.4523828974949952, bias: 0.25974350442451155}
      stance_ankle: {phi_a_st: -0.3141496484493077, dphi_a_st: -0.4004481367077771, bias: 0.4193995803791195}
      swing_ankle: {phi_a_sw: -0.39513352147374736, dphi_a_sw: -0.32569001885326315, bias: 0.053946162179240524}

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
    t_init: 0.4106743730964935
    learning_rates: {upper_body: 0.0716664600532472, inter_leg: 0.5344148911300113, stance_knee: 0.22035416309466604, swing_knee: 0.26819166797770333, stance_ankle: 0.40182247950397965, swing_ankle: 0.13191366453728523}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4924788377539804, dphi_b: 2.430012936130055, bias: 0.9804028486736098}
      inter_leg: {phi_il: -1.5812045167775488, dphi_il: -1.205625782437298, bias: 1.0148132136426633}
      stance_knee: {phi_k_st: -2.1796261101143286, dphi_k_st: -4.489289485486452, bias: 2.2202500890315484}
      swing_knee: {phi_k_sw: -0.0053025875683441505, dphi_k_sw: -0.20562317651895914, bias: 0.06397743465762748}
      stance_ankle: {phi_a_st: -3.076707475703307, dphi_a_st: -0.05285401385088166, bias: -0.41711126213344446}
      swing_ankle: {phi_a_sw: -0.30800408009623403, dphi_a_sw: -0.20997529288563344, bias: 0.0822212772304389}
    init:
      upper_body: {phi_b: -0.5297219643650981, dphi_b: 0.01840709428931099, bias: 1.283663493769724}
      inter_leg: {phi_il: 0.46087191446035225, dphi_il: 0.712866287264807, bias: 0.5511914442269571}
      stance_knee: {phi_k_st: -0.6642257859122143, dphi_k_st: -0.8681725157298346, bias: 0.7023939662666108}
      swing_knee: {phi_k_sw: 0.3926954801136809, dphi_k_sw: -0.45814205593404966, bias: 0.2514006173397871}
      stance_ankle: {phi_a_st: -0.3999626065839465, dphi_a_st: -0.46526275738269957, bias: 0.38250041051556}
      swing_ankle: {phi_a_sw: -0.3460000632465347, dphi_a_sw: -0.3291429659783229, bias: -0.13391395804108852}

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
    t_init: 0.4106743730964935
    learning_rates: {upper_body: 0.0716664600532472, inter_leg: 0.5344148911300113, stance_knee: 0.22035416309466604, swing_knee: 0.26819166797770333, stance_ankle: 0.40182247950397965, swing_ankle: 0.13191366453728523}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4924788377539804, dphi_b: 2.430012936130055, bias: 0.9804028486736098}
      inter_leg: {phi_il: -1.5812045167775488, dphi_il: -1.205625782437298, bias: 1.0148132136426633}
      stance_knee: {phi_k_st: -2.1796261101143286, dphi_k_st: -4.489289485486452, bias: 2.2202500890315484}
      swing_knee: {phi_k_sw: -0.0053025875683441505, dphi_k_sw: -0.20562317651895914, bias: 0.06397743465762748}
      stance_ankle: {phi_a_st: -3.076707475703307, dphi_a_st: -0.05285401385088166, bias: -0.41711126213344446}
      swing_ankle: {phi_a_sw: -0.30800408009623403, dphi_a_sw: -0.20997529288563344, bias: 0.0822212772304389}
    init:
      upper_body: {phi_b: -0.5297219643650981, dphi_b: 0.01840709428931099, bias: 1.283663493769724}
      inter_leg: {phi_il: 0.46087191446035225, dphi_il: 0.712866287264807, bias: 0.5511914442269571}
      stance_knee: {phi_k_st: -0.6642257859122143, dphi_k_st: -0.8681725157298346, bias: 0.7023939662666108}
      swing_knee: {phi_k_sw: 0.3926954801136809, dphi_k_sw: -0.45814205593404966, bias: 0.2514006173397871}
      stance_ankle: {phi_a_st: -0.3999626065839465, dphi_a_st: -0.46526275738269957, bias: 0.38250041051556}
      swing_ankle: {phi_a_sw: -0.3460000632465347, dphi_a_sw: -0.3291429659783229, bias: -0.13391395804108852}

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
    t_init: 0.30706567603899276
    learning_rates: {upper_body: 0.1031853527746012, inter_leg: 0.39318600771931217, stance_knee: 0.09861863384925992, swing_knee: 0.015065557382429977, stance_ankle: 0.37906289630168105, swing_ankle: 0.1969229555829273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5193592731132963, dphi_b: 2.470701974851752, bias: 0.9491871258323119}
      inter_leg: {phi_il: -1.660681089400592, dphi_il: -1.1293933442429152, bias: 1.0032167541362145}
      stance_knee: {phi_k_st: -2.1685938760929755, dphi_k_st: -4.514948297453399, bias: 2.2060801258201406}
      swing_knee: {phi_k_sw: 0.013341144792259074, dphi_k_sw: -0.1950520042807925, bias: 0.06314525473268605}
      stance_ankle: {phi_a_st: -2.934906868183931, dphi_a_st: 0.012527417291764917, bias: -0.4079904280249456}
      swing_ankle: {phi_a_sw: -0.30248225713667876, dphi_a_sw: -0.18768783489079072, bias: 0.09631513704078232}
    init:
      upper_body: {phi_b: -0.4734591269052707, dphi_b: 0.06807975907750083, bias: 1.3095658276080362}
      inter_leg: {phi_il: 0.4769228787576552, dphi_il: 0.6173195370753999, bias: 0.35689482131677236}
      stance_knee: {phi_k_st: -0.6703506740282777, dphi_k_st: -0.9212900927331469, bias: 0.6360134549205743}
      swing_knee: {phi_k_sw: 0.37515062080696226, dphi_k_sw: -0.4634746280250394, bias: 0.264228300171629}
      stance_ankle: {phi_a_st: -0.2871575429923935, dphi_a_st: -0.3880284896426708, bias: 0.3660980290662828}
      swing_ankle: {phi_a_sw: -0.435553107977894, dphi_a_sw: -0.3286890064834222, bias: -0.07440120482648056}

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
    t_init: 0.39229724057426807
    learning_rates: {upper_body: 0.039369515610672895, inter_leg: 0.43544848575791983, stance_knee: 0.2330725269782557, swing_knee: 0.03161634574499403, stance_ankle: 0.31793169721161757, swing_ankle: 0.011238554792854516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.49039807319948, dphi_b: 2.453494536425222, bias: 0.9847720914226609}
      inter_leg: {phi_il: -1.585579279086586, dphi_il: -1.1763560958331403, bias: 1.0553231238499368}
      stance_knee: {phi_k_st: -2.1782767527163807, dphi_k_st: -4.470992698554283, bias: 2.22423871440451}
      swing_knee: {phi_k_sw: 0.0017522942957363973, dphi_k_sw: -0.17890543243775409, bias: 0.059287147151275074}
      stance_ankle: {phi_a_st: -3.07246742518294, dphi_a_st: -0.04486760967672171, bias: -0.3934572348789679}
      swing_ankle: {phi_a_sw: -0.31332364295884085, dphi_a_sw: -0.21084142913222115, bias: 0.06788737648441605}
    init:
      upper_body: {phi_b: -0.5019647686206338, dphi_b: 0.030957443189768466, bias: 1.3027378314015299}
      inter_leg: {phi_il: 0.44022390223757407, dphi_il: 0.722862064809309, bias: 0.43060137041638774}
      stance_knee: {phi_k_st: -0.7122191168970512, dphi_k_st: -0.8702427953217671, bias: 0.7085935434709875}
      swing_knee: {phi_k_sw: 0.3769420237202762, dphi_k_sw: -0.45445056065167294, bias: 0.2879403630134082}
      stance_ankle: {phi_a_st: -0.35537387502033135, dphi_a_st: -0.36055147426376133, bias: 0.4116729727958579}
      swing_ankle: {phi_a_sw: -0.38110442898238056, dphi_a_sw: -0.3861137228091484, bias: 0.05627881753590788}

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
    t_init: 0.33487306586617444
    learning_rates: {upper_body: 0.054964970607186234, inter_leg: 0.4462691022411777, stance_knee: 0.21166095430568785, swing_knee: 0.06105385268674746, stance_ankle: 0.34537495766605336, swing_ankle: 0.04801855616356246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4939764157152589, dphi_b: 2.4511769524566507, bias: 0.982089673467438}
      inter_leg: {phi_il: -1.615758946925333, dphi_il: -1.1891025475127877, bias: 1.0519880499277903}
      stance_knee: {phi_k_st: -2.166008003362828, dphi_k_st: -4.476189566729329, bias: 2.2111820992508093}
      swing_knee: {phi_k_sw: -5.708610814445132e-05, dphi_k_sw: -0.17798744471973169, bias: 0.061149795628494985}
      stance_ankle: {phi_a_st: -3.0866621619036, dphi_a_st: -0.038146308087915304, bias: -0.39012454474453895}
      swing_ankle: {phi_a_sw: -0.30903833621721716, dphi_a_sw: -0.21824450136098886, bias: 0.070096322091542}
    init:
      upper_body: {phi_b: -0.5031346640000773, dphi_b: 0.03368549263136333, bias: 1.3041348707892462}
      inter_leg: {phi_il: 0.46841981132796207, dphi_il: 0.7042816562086713, bias: 0.42801661621669435}
      stance_knee: {phi_k_st: -0.7193800413988776, dphi_k_st: -0.8889081651239932, bias: 0.686169506115774}
      swing_knee: {phi_k_sw: 0.3757508296889457, dphi_k_sw: -0.45532358076930324, bias: 0.28775759774603166}
      stance_ankle: {phi_a_st: -0.318148930816439, dphi_a_st: -0.3672960325082461, bias: 0.40777524879856936}
      swing_ankle: {phi_a_sw: -0.38185974548887636, dphi_a_sw: -0.38777409245741823, bias: 0.05683424880071593}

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
    t_init: 0.5408389323401577
    learning_rates: {upper_body: 0.0153692619718186, inter_leg: 0.4483706192370671, stance_knee: 0.02304017384813175, swing_knee: 0.09485300686078757, stance_ankle: 0.4569287611025418, swing_ankle: 0.0548375276805521}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5017978616208998, dphi_b: 2.451234704164223, bias: 0.983018350701842}
      inter_leg: {phi_il: -1.6069030067357073, dphi_il: -1.1968710995267122, bias: 1.0738613987518444}
      stance_knee: {phi_k_st: -2.1905884878383124, dphi_k_st: -4.47590481816962, bias: 2.211260960216884}
      swing_knee: {phi_k_sw: -0.0042268669258308175, dphi_k_sw: -0.16597249223409397, bias: 0.06728030508902054}
      stance_ankle: {phi_a_st: -2.9671639979949864, dphi_a_st: -0.037209680027681595, bias: -0.4204811154859362}
      swing_ankle: {phi_a_sw: -0.3104954958821304, dphi_a_sw: -0.21898004991880116, bias: 0.07282354127235462}
    init:
      upper_body: {phi_b: -0.48226934199632715, dphi_b: 0.03431691708375312, bias: 1.3035375691749793}
      inter_leg: {phi_il: 0.49805155197115925, dphi_il: 0.7082524031003797, bias: 0.46957066142693443}
      stance_knee: {phi_k_st: -0.6522755475525042, dphi_k_st: -0.8887780208052427, bias: 0.6853436669414695}
      swing_knee: {phi_k_sw: 0.4147193259410126, dphi_k_sw: -0.4533340345860329, bias: 0.26254338637016483}
      stance_ankle: {phi_a_st: -0.306656085518045, dphi_a_st: -0.3591633835476038, bias: 0.4098375882806539}
      swing_ankle: {phi_a_sw: -0.3760181593587069, dphi_a_sw: -0.3912553748915265, bias: 0.05791089047179132}

