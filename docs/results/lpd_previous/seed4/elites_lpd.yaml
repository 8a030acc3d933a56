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
    t_init: 0.16034029912047953
    learning_rates: {upper_body: 0.22448434142291007, inter_leg: 0.03769724141811108, stance_knee: 0.15405128035833376, swing_knee: 0.04100857048361134, stance_ankle: 0.014123217481877344, swing_ankle: 0.08632769475676118}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1205282903894649, dphi_b: 0.8978075760474978, bias: 0.6133540174514481}
      inter_leg: {phi_il: -1.9125064065398443, dphi_il: -1.022504703873491, bias: 1.0795370371422184}
      stance_knee: {phi_k_st: -2.71172089255005, dphi_k_st: -2.2643784746974918, bias: 2.743720659989073}
      swing_knee: {phi_k_sw: -0.15521389770832278, dphi_k_sw: -0.19937649299453367, bias: 0.1736419770329839}
      stance_ankle: {phi_a_st: -2.5183024272319066, dphi_a_st: -0.03724288601783432, bias: -0.40327145567632927}
      swing_ankle: {phi_a_sw: -0.10305029635578715, dphi_a_sw: -0.0652789985411909, bias: 0.05944460433893345}
    init:
      upper_body: {phi_b: -0.2592654095221685, dphi_b: 0.1778550440742346, bias: -0.2776358791269834}
      inter_leg: {phi_il: 0.28554533520168407, dphi_il: 0.3301628471853434, bias: 0.6939562596327004}
      stance_knee: {phi_k_st: 0.28587589345389935, dphi_k_st: -0.21237980671465084, bias: -0.27475784554988886}
      swing_knee: {phi_k_sw: -0.21188534617826585, dphi_k_sw: 0.28608545020309917, bias: -0.5725538356644178}
      stance_ankle: {phi_a_st: 0.4336114101283337, dphi_a_st: 0.3747447638228337, bias: -0.2026451197534663}
      swing_ankle: {phi_a_sw: -0.44800835433046027, dphi_a_sw: -0.027889306027645354, bias: -0.14728322878057162}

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
    t_init: 0.3210229053765476
    learning_rates: {upper_body: 0.0041823355195632775, inter_leg: 0.028350075595691346, stance_knee: 0.21362936129966015, swing_knee: 0.14917804474779928, stance_ankle: 0.07280511474932679, swing_ankle: 0.04767772824320081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1591901026966944, dphi_b: 0.9380968449429843, bias: 0.6208967121875921}
      inter_leg: {phi_il: -1.9380425713249831, dphi_il: -1.007500474666202, bias: 1.0640030784644239}
      stance_knee: {phi_k_st: -2.741105521339879, dphi_k_st: -2.2486861711546706, bias: 2.7594284882137257}
      swing_knee: {phi_k_sw: -0.14641999266464373, dphi_k_sw: -0.17111443953419203, bias: 0.16672156825713894}
      stance_ankle: {phi_a_st: -2.5140336374611048, dphi_a_st: -0.037901562434614365, bias: -0.39660891290811096}
      swing_ankle: {phi_a_sw: -0.13567041961070345, dphi_a_sw: -0.1105353234085204, bias: 0.06386050785591994}
    init:
      upper_body: {phi_b: -0.24570249340935646, dphi_b: 0.36679648802753234, bias: -0.32786181151207955}
      inter_leg: {phi_il: 0.31841470044629105, dphi_il: 0.41921779425126954, bias: 0.687684302102953}
      stance_knee: {phi_k_st: 0.18777158401932836, dphi_k_st: -0.011456629348801654, bias: -0.24008183064024327}
      swing_knee: {phi_k_sw: -0.20344820451328866, dphi_k_sw: 0.3101796093809765, bias: -0.6159408592972616}
      stance_ankle: {phi_a_st: 0.41066490146608187, dphi_a_st: 0.3903797910736175, bias: -0.17889583033305373}
      swing_ankle: {phi_a_sw: -0.48250103628886654, dphi_a_sw: -0.07561470377579949, bias: -0.20421650964578417}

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
    t_init: 0.22349612406812985
    learning_rates: {upper_body: 0.1806754575444691, inter_leg: 0.1600764103357308, stance_knee: 0.11203402566816395, swing_knee: 0.13947677000243705, stance_ankle: 0.05061858487671386, swing_ankle: 0.08632769475676118}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.15533324390945, dphi_b: 0.9496278797878428, bias: 0.6201860858621475}
      inter_leg: {phi_il: -1.9406440096806874, dphi_il: -1.0648007842920408, bias: 1.074601774638965}
      stance_knee: {phi_k_st: -2.6953228364962487, dphi_k_st: -2.2643784746974918, bias: 2.736050727398059}
      swing_knee: {phi_k_sw: -0.14763565336492565, dphi_k_sw: -0.1614734901021353, bias: 0.18069949311834965}
      stance_ankle: {phi_a_st: -2.547733636288055, dphi_a_st: -0.03724288601783432, bias: -0.38072273196390616}
      swing_ankle: {phi_a_sw: -0.12040935453558939, dphi_a_sw: -0.06973541310240894, bias: 0.059670617177588696}
    init:
      upper_body: {phi_b: -0.23546679543941101, dphi_b: 0.3564899294916989, bias: -0.35246437735341896}
      inter_leg: {phi_il: 0.3141758549752487, dphi_il: 0.3234240325914363, bias: 0.6875452721490338}
      stance_knee: {phi_k_st: 0.4185649039601047, dphi_k_st: -0.21237980671465084, bias: -0.20292927409982497}
      swing_knee: {phi_k_sw: -0.1546038616457514, dphi_k_sw: 0.30840090448766444, bias: -0.6399626634038187}
      stance_ankle: {phi_a_st: 0.39537180698096114, dphi_a_st: 0.3747447638228337, bias: -0.18881206406597123}
      swing_ankle: {phi_a_sw: -0.44364368927745074, dphi_a_sw: -0.044438321999747066, bias: -0.17497693447781087}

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
    t_init: 0.2411663905578195
    learning_rates: {upper_body: 0.02637880391652665, inter_leg: 0.1595998883510944, stance_knee: 0.21790779739656965, swing_knee: 0.20906662653037017, stance_ankle: 0.23430658033818869, swing_ankle: 0.3158041471198952}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1512727494758308, dphi_b: 0.9204232669129299, bias: 0.5902198667308164}
      inter_leg: {phi_il: -1.9854610878078738, dphi_il: -1.0365541163540246, bias: 1.0535531958613908}
      stance_knee: {phi_k_st: -2.6689730041016997, dphi_k_st: -2.2720743554240683, bias: 2.760580298130566}
      swing_knee: {phi_k_sw: -0.137968031179878, dphi_k_sw: -0.21621955219017114, bias: 0.16767526000374208}
      stance_ankle: {phi_a_st: -2.52209617872173, dphi_a_st: -0.0599308911753588, bias: -0.3694550253541246}
      swing_ankle: {phi_a_sw: -0.15872236627775335, dphi_a_sw: -0.02736746670135355, bias: 0.051355984652354955}
    init:
      upper_body: {phi_b: -0.2274770305430972, dphi_b: 0.18340237054045777, bias: -0.3338400409222464}
      inter_leg: {phi_il: 0.37743210072718, dphi_il: 0.36426050111840097, bias: 0.6724646800120768}
      stance_knee: {phi_k_st: 0.1738680443041761, dphi_k_st: -0.033425306411638045, bias: -0.274248226172127}
      swing_knee: {phi_k_sw: -0.1886680275648953, dphi_k_sw: 0.3643468653765584, bias: -0.5601714694887979}
      stance_ankle: {phi_a_st: 0.38601804208618384, dphi_a_st: 0.348550833277653, bias: -0.14657835439098169}
      swing_ankle: {phi_a_sw: -0.49855727104308484, dphi_a_sw: -0.048613903615736434, bias: -0.18312965660389946}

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
    t_init: 0.1082700067140992
    learning_rates: {upper_body: 0.21503176746157093, inter_leg: 0.14038455301032138, stance_knee: 0.007369602172007841, swing_knee: 0.10241078396866449, stance_ankle: 0.15796667276349813, swing_ankle: 0.008999360534180819}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1642588659622553, dphi_b: 0.8833274404794913, bias: 0.6016107616978498}
      inter_leg: {phi_il: -1.9516956065501314, dphi_il: -1.05793228619903, bias: 1.0665730338376156}
      stance_knee: {phi_k_st: -2.6390712959933813, dphi_k_st: -2.2613608469176483, bias: 2.7279892914748847}
      swing_knee: {phi_k_sw: -0.11759985261198158, dphi_k_sw: -0.13905603992452661, bias: 0.17058012155886168}
      stance_ankle: {phi_a_st: -2.548409741190507, dphi_a_st: -0.023347234560068316, bias: -0.40909021792601674}
      swing_ankle: {phi_a_sw: -0.12169693361753346, dphi_a_sw: -0.08149443668501848, bias: 0.05888059356042414}
    init:
      upper_body: {phi_b: -0.2004947962297995, dphi_b: 0.1323801602634391, bias: -0.3232278591033989}
      inter_leg: {phi_il: 0.3252680820807997, dphi_il: 0.31210684972155445, bias: 0.7008706968256135}
      stance_knee: {phi_k_st: 0.19775787648783402, dphi_k_st: -0.02312416644369464, bias: -0.20254542530145458}
      swing_knee: {phi_k_sw: -0.24379574874734877, dphi_k_sw: 0.3062086720430999, bias: -0.6319610340045423}
      stance_ankle: {phi_a_st: 0.3940454295964654, dphi_a_st: 0.3682211839971267, bias: -0.15811265727372129}
      swing_ankle: {phi_a_sw: -0.45058194244352834, dphi_a_sw: -0.05900604623904553, bias: -0.1763262117924036}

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
    t_init: 0.24661703928437287
    learning_rates: {upper_body: 0.32293868910815243, inter_leg: 0.1348193155465358, stance_knee: 0.10089949098934908, swing_knee: 0.1764121242930069, stance_ankle: 0.027503178015219915, swing_ankle: 0.20084896020034276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1306105303170644, dphi_b: 0.9218499275277902, bias: 0.6047857560062382}
      inter_leg: {phi_il: -1.9360613763176842, dphi_il: -1.0620523661742007, bias: 1.0829411738866168}
      stance_knee: {phi_k_st: -2.7006621951286554, dphi_k_st: -2.2309424206047006, bias: 2.7834161324754607}
      swing_knee: {phi_k_sw: -0.15911356334409238, dphi_k_sw: -0.15336319282024893, bias: 0.1467191102680325}
      stance_ankle: {phi_a_st: -2.545092498470785, dphi_a_st: -0.0547091888606951, bias: -0.38439391521614935}
      swing_ankle: {phi_a_sw: -0.11809005084344164, dphi_a_sw: -0.10504254052778184, bias: 0.0745549067491929}
    init:
      upper_body: {phi_b: -0.24176195144528045, dphi_b: 0.22700924104469117, bias: -0.34479616547374065}
      inter_leg: {phi_il: 0.3099826277598499, dphi_il: 0.3155918300000529, bias: 0.681398961567058}
      stance_knee: {phi_k_st: 0.40500334251417397, dphi_k_st: -0.03876642778637594, bias: -0.13073621801940324}
      swing_knee: {phi_k_sw: -0.20663980281832559, dphi_k_sw: 0.295278556257336, bias: -0.6302089951797748}
      stance_ankle: {phi_a_st: 0.3971069325536638, dphi_a_st: 0.3650995623171206, bias: -0.2044459589466783}
      swing_ankle: {phi_a_sw: -0.4316661296132547, dphi_a_sw: -0.04401800728655189, bias: -0.15543394895635904}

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
    t_init: 0.15979918975538518
    learning_rates: {upper_body: 0.025503570324019835, inter_leg: 0.11094841267227866, stance_knee: 0.08564306437003663, swing_knee: 0.05265241315496607, stance_ankle: 0.20372414635196853, swing_ankle: 0.3040539573557761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1525177331448937, dphi_b: 0.8997625700331727, bias: 0.6171864016382556}
      inter_leg: {phi_il: -1.9327116646168063, dphi_il: -1.0314887797949102, bias: 1.0827454820763942}
      stance_knee: {phi_k_st: -2.642503171207523, dphi_k_st: -2.225802054873072, bias: 2.7379001869922437}
      swing_knee: {phi_k_sw: -0.14697455857378056, dphi_k_sw: -0.19428135475596658, bias: 0.16167282702576694}
      stance_ankle: {phi_a_st: -2.703960456282259, dphi_a_st: 0.008773040495312391, bias: -0.38539536334424856}
      swing_ankle: {phi_a_sw: -0.14024180501545366, dphi_a_sw: -0.04323345542897755, bias: 0.05707219492423258}
    init:
      upper_body: {phi_b: -0.21027492699701072, dphi_b: 0.1832249775563903, bias: -0.3384911062106465}
      inter_leg: {phi_il: 0.26976789781265514, dphi_il: 0.31067117491688295, bias: 0.7007520825307939}
      stance_knee: {phi_k_st: 0.19276331807823352, dphi_k_st: -0.1851333536983918, bias: -0.2500483474438584}
      swing_knee: {phi_k_sw: -0.21739761233783142, dphi_k_sw: 0.31610572349340466, bias: -0.5710774666950146}
      stance_ankle: {phi_a_st: 0.29512716512852166, dphi_a_st: 0.39319121145784725, bias: -0.16010049027263043}
      swing_ankle: {phi_a_sw: -0.4494970638753744, dphi_a_sw: -0.018011303358698758, bias: -0.15783671171586347}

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
    t_init: 0.08406563483360187
    learning_rates: {upper_body: 0.21941056400060577, inter_leg: 0.46826508070640593, stance_knee: 0.04013968553929639, swing_knee: 0.21196267546689704, stance_ankle: 0.18554212795302658, swing_ankle: 0.15848095507813192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1222991820318042, dphi_b: 0.9285717605925758, bias: 0.5459857253051769}
      inter_leg: {phi_il: -1.9486905370962984, dphi_il: -1.037565727356738, bias: 1.0698852637702438}
      stance_knee: {phi_k_st: -2.7040189541113535, dphi_k_st: -2.2665320066165866, bias: 2.746328249973734}
      swing_knee: {phi_k_sw: -0.1491105758741082, dphi_k_sw: -0.17214725325019592, bias: 0.18365281969558378}
      stance_ankle: {phi_a_st: -2.525719847769238, dphi_a_st: -0.0672508156662521, bias: -0.41031258537807974}
      swing_ankle: {phi_a_sw: -0.14808269829356754, dphi_a_sw: -0.036528269527029575, bias: 0.07254369994301829}
    init:
      upper_body: {phi_b: -0.280021246934415, dphi_b: 0.3923173762844834, bias: -0.3436789901653296}
      inter_leg: {phi_il: 0.3246579969739839, dphi_il: 0.346514169130712, bias: 0.6612059275402102}
      stance_knee: {phi_k_st: 0.4146309062498337, dphi_k_st: -0.03698565198793944, bias: -0.24894135872987486}
      swing_knee: {phi_k_sw: -0.16577134877406288, dphi_k_sw: 0.29060344854128045, bias: -0.6366457019357352}
      stance_ankle: {phi_a_st: 0.4517152882310987, dphi_a_st: 0.3560215467571326, bias: -0.16712816150860432}
      swing_ankle: {phi_a_sw: -0.48454228257719384, dphi_a_sw: -0.016783071975488312, bias: -0.038604680107518004}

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
    t_init: 0.27056318580636657
    learning_rates: {upper_body: 0.09743375466118688, inter_leg: 0.2817357235077705, stance_knee: 0.18193943960536613, swing_knee: 0.13954274411948422, stance_ankle: 0.27387550474875993, swing_ankle: 0.18938999815439372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.166822692114388, dphi_b: 0.8827313675969741, bias: 0.5971639702196265}
      inter_leg: {phi_il: -1.983769306581787, dphi_il: -1.0572649272224424, bias: 1.0397403012324544}
      stance_knee: {phi_k_st: -2.7038949449838583, dphi_k_st: -2.2642429836607536, bias: 2.822909995825307}
      swing_knee: {phi_k_sw: -0.1364618480596739, dphi_k_sw: -0.19063807153395468, bias: 0.17916801672535074}
      stance_ankle: {phi_a_st: -2.515637731816895, dphi_a_st: 0.0038877088751327576, bias: -0.3680399688037436}
      swing_ankle: {phi_a_sw: -0.12029854011205211, dphi_a_sw: -0.06487188579781049, bias: 0.06806852890527262}
    init:
      upper_body: {phi_b: -0.2044753552727118, dphi_b: 0.13091271128097579, bias: -0.340134992275517}
      inter_leg: {phi_il: 0.24710120193277624, dphi_il: 0.29812292998469475, bias: 0.6702290785258876}
      stance_knee: {phi_k_st: 0.22003823714691229, dphi_k_st: -0.1960868591541078, bias: -0.2154940183054962}
      swing_knee: {phi_k_sw: -0.19692142491420947, dphi_k_sw: 0.2823755002909635, bias: -0.5550577896450913}
      stance_ankle: {phi_a_st: 0.4340274633373815, dphi_a_st: 0.35151032116045106, bias: -0.1683742761511272}
      swing_ankle: {phi_a_sw: -0.5004224725559577, dphi_a_sw: -0.042648019337086916, bias: -0.04283275676573763}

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
    t_init: 0.19921287053779455
    learning_rates: {upper_body: 0.0338716656752942, inter_leg: 0.2802480862510481, stance_knee: 0.0705023513130362, swing_knee: 0.19529690205737363, stance_ankle: 0.18181026605792366, swing_ankle: 0.24977189137412406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1694746942191039, dphi_b: 0.9242771877022851, bias: 0.641042590248644}
      inter_leg: {phi_il: -1.942243789705189, dphi_il: -1.0880052724154134, bias: 1.1048572870045374}
      stance_knee: {phi_k_st: -2.7107495035849967, dphi_k_st: -2.225802054873072, bias: 2.7354886364910485}
      swing_knee: {phi_k_sw: -0.14697455857378056, dphi_k_sw: -0.21138005861853668, bias: 0.16283639721174198}
      stance_ankle: {phi_a_st: -2.703960456282259, dphi_a_st: -0.02931571219253496, bias: -0.3894232531890403}
      swing_ankle: {phi_a_sw: -0.12764608684483342, dphi_a_sw: -0.07527697464050523, bias: 0.06612567723126866}
    init:
      upper_body: {phi_b: -0.22567086721747975, dphi_b: 0.2337547787068698, bias: -0.28703681619942123}
      inter_leg: {phi_il: 0.29365046093247843, dphi_il: 0.3050799443170669, bias: 0.6425073550865134}
      stance_knee: {phi_k_st: 0.20808508919059807, dphi_k_st: -0.1851333536983918, bias: -0.3003105368996281}
      swing_knee: {phi_k_sw: -0.21739761233783142, dphi_k_sw: 0.35691385330757525, bias: -0.5702142989167817}
      stance_ankle: {phi_a_st: 0.29512716512852166, dphi_a_st: 0.39992256653259567, bias: -0.1671234724364696}
      swing_ankle: {phi_a_sw: -0.4175160099786736, dphi_a_sw: -0.014379465824418097, bias: -0.16038124660333372}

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
    t_init: 0.2238741341170981
    learning_rates: {upper_body: 0.004228210961960181, inter_leg: 0.08629874302925225, stance_knee: 0.1452350723196106, swing_knee: 0.02977749447390862, stance_ankle: 0.22446323679696314, swing_ankle: 0.3041611233180962}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1706705117150369, dphi_b: 0.9244205739323476, bias: 0.5893852006768809}
      inter_leg: {phi_il: -1.971759005742099, dphi_il: -1.081353921212869, bias: 1.084102087289765}
      stance_knee: {phi_k_st: -2.7096938999918536, dphi_k_st: -2.2256908556118966, bias: 2.747169863877454}
      swing_knee: {phi_k_sw: -0.1538922194940809, dphi_k_sw: -0.19402748536209066, bias: 0.14765596855193072}
      stance_ankle: {phi_a_st: -2.692174394554323, dphi_a_st: 0.0008966130580068771, bias: -0.3846467954598099}
      swing_ankle: {phi_a_sw: -0.16349992427722992, dphi_a_sw: -0.05068329105703672, bias: 0.056982241642955594}
    init:
      upper_body: {phi_b: -0.22449883720953318, dphi_b: 0.23045734811941154, bias: -0.33512442713045487}
      inter_leg: {phi_il: 0.3294398203803373, dphi_il: 0.3083171029644137, bias: 0.700374835560332}
      stance_knee: {phi_k_st: 0.2680357417582297, dphi_k_st: -0.042349294940821965, bias: -0.30171666648999673}
      swing_knee: {phi_k_sw: -0.166355624859003, dphi_k_sw: 0.3126627488545261, bias: -0.6434869861523804}
      stance_ankle: {phi_a_st: 0.2981473014919474, dphi_a_st: 0.41692533367849566, bias: -0.13017987117028398}
      swing_ankle: {phi_a_sw: -0.4085792159737242, dphi_a_sw: 0.029891561924974337, bias: -0.14718514622800016}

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
    t_init: 0.12412476786603849
    learning_rates: {upper_body: 0.20660856636189914, inter_leg: 0.31876148531767834, stance_knee: 0.15325657112700264, swing_knee: 0.06140296203682532, stance_ankle: 0.01505743708850854, swing_ankle: 0.12101452553565638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.155467995333659, dphi_b: 0.8810754036729844, bias: 0.6210608836126406}
      inter_leg: {phi_il: -2.0021444112613502, dphi_il: -1.0492149245691362, bias: 1.1059022432627226}
      stance_knee: {phi_k_st: -2.7105214293262523, dphi_k_st: -2.26639549212776, bias: 2.825427180993054}
      swing_knee: {phi_k_sw: -0.16070810251434586, dphi_k_sw: -0.2027497804984594, bias: 0.18633321552155357}
      stance_ankle: {phi_a_st: -2.5198893043758246, dphi_a_st: -0.001097866696207705, bias: -0.36773175638540667}
      swing_ankle: {phi_a_sw: -0.14632338658533503, dphi_a_sw: -0.09075954801602602, bias: 0.059318418275724163}
    init:
      upper_body: {phi_b: -0.21491917782193443, dphi_b: 0.12877855360556145, bias: -0.3498948999892423}
      inter_leg: {phi_il: 0.26440379041390594, dphi_il: 0.25141545683664446, bias: 0.6628537421977003}
      stance_knee: {phi_k_st: 0.22580053451646187, dphi_k_st: -0.18306036366331252, bias: -0.22912903579852162}
      swing_knee: {phi_k_sw: -0.16415914527453307, dphi_k_sw: 0.2969085855366546, bias: -0.5530804014856343}
      stance_ankle: {phi_a_st: 0.49658278814980567, dphi_a_st: 0.4046984923877011, bias: -0.16960299903342319}
      swing_ankle: {phi_a_sw: -0.5002629820479845, dphi_a_sw: -0.07612430508633776, bias: -0.1632237072979057}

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
    t_init: 0.12412476786603849
    learning_rates: {upper_body: 0.20660856636189914, inter_leg: 0.31876148531767834, stance_knee: 0.15325657112700264, swing_knee: 0.06140296203682532, stance_ankle: 0.01505743708850854, swing_ankle: 0.12101452553565638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.155467995333659, dphi_b: 0.8810754036729844, bias: 0.6210608836126406}
      inter_leg: {phi_il: -2.0021444112613502, dphi_il: -1.0492149245691362, bias: 1.1059022432627226}
      stance_knee: {phi_k_st: -2.7105214293262523, dphi_k_st: -2.26639549212776, bias: 2.825427180993054}
      swing_knee: {phi_k_sw: -0.16070810251434586, dphi_k_sw: -0.2027497804984594, bias: 0.18633321552155357}
      stance_ankle: {phi_a_st: -2.5198893043758246, dphi_a_st: -0.001097866696207705, bias: -0.36773175638540667}
      swing_ankle: {phi_a_sw: -0.14632338658533503, dphi_a_sw: -0.09075954801602602, bias: 0.059318418275724163}
    init:
      upper_body: {phi_b: -0.21491917782193443, dphi_b: 0.12877855360556145, bias: -0.3498948999892423}
      inter_leg: {phi_il: 0.26440379041390594, dphi_il: 0.25141545683664446, bias: 0.6628537421977003}
      stance_knee: {phi_k_st: 0.22580053451646187, dphi_k_st: -0.18306036366331252, bias: -0.22912903579852162}
      swing_knee: {phi_k_sw: -0.16415914527453307, dphi_k_sw: 0.2969085855366546, bias: -0.5530804014856343}
      stance_ankle: {phi_a_st: 0.49658278814980567, dphi_a_st: 0.4046984923877011, bias: -0.16960299903342319}
      swing_ankle: {phi_a_sw: -0.5002629820479845, dphi_a_sw: -0.07612430508633776, bias: -0.1632237072979057}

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
    t_init: 0.27680174973917954
    learning_rates: {upper_body: 0.05503655763825288, inter_leg: 0.2570260453125073, stance_knee: 0.1487106252257298, swing_knee: 0.08414720250205801, stance_ankle: 0.008977322639443112, swing_ankle: 0.24864272340541263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1610435782068265, dphi_b: 0.8947135976462638, bias: 0.5863163906878156}
      inter_leg: {phi_il: -1.9309196102551287, dphi_il: -1.0811716253104369, bias: 1.0688947174817796}
      stance_knee: {phi_k_st: -2.7078193322734845, dphi_k_st: -2.2668715610770396, bias: 2.7395245923566014}
      swing_knee: {phi_k_sw: -0.14231624816981478, dphi_k_sw: -0.20962195379219586, bias: 0.16479358307210845}
      stance_ankle: {phi_a_st: -2.500577042180073, dphi_a_st: -0.001510859322187008, bias: -0.3887547360492889}
      swing_ankle: {phi_a_sw: -0.12877870851414636, dphi_a_sw: -0.07256053426501011, bias: 0.06124513618036148}
    init:
      upper_body: {phi_b: -0.20908988769298198, dphi_b: 0.14902639041011387, bias: -0.33365790534447365}
      inter_leg: {phi_il: 0.3264028382139665, dphi_il: 0.30854984721649414, bias: 0.7017317628052223}
      stance_knee: {phi_k_st: 0.21832751553890933, dphi_k_st: -0.1842344303390197, bias: -0.23824782353541185}
      swing_knee: {phi_k_sw: -0.2165332126462937, dphi_k_sw: 0.3608722275186384, bias: -0.5731233288850938}
      stance_ankle: {phi_a_st: 0.4317210665099023, dphi_a_st: 0.40288259794059, bias: -0.16618330002943324}
      swing_ankle: {phi_a_sw: -0.46527414783551396, dphi_a_sw: 0.012272262359649322, bias: -0.05904690780691414}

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
    t_init: 0.29990120046695984
    learning_rates: {upper_body: 0.28961435645960754, inter_leg: 0.07343087471748745, stance_knee: 0.17057749467747735, swing_knee: 0.17893152398820905, stance_ankle: 0.35820391658735584, swing_ankle: 0.10276798714497298}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1347803299793227, dphi_b: 0.9625837852971837, bias: 0.614693387751129}
      inter_leg: {phi_il: -1.9671745737643567, dphi_il: -0.9740189971674081, bias: 1.0680126810818729}
      stance_knee: {phi_k_st: -2.6712616763397348, dphi_k_st: -2.293074793793915, bias: 2.75437744661533}
      swing_knee: {phi_k_sw: -0.1172094632510931, dphi_k_sw: -0.17916440870306982, bias: 0.15546820288590024}
      stance_ankle: {phi_a_st: -2.6791319966963334, dphi_a_st: -0.015958460719203447, bias: -0.3670475785855492}
      swing_ankle: {phi_a_sw: -0.16824512739574196, dphi_a_sw: -0.046422164488587506, bias: 0.07112929573448741}
    init:
      upper_body: {phi_b: -0.3365571472326584, dphi_b: 0.390928831921438, bias: -0.31330850470120053}
      inter_leg: {phi_il: 0.35710600546957877, dphi_il: 0.29577397102509595, bias: 0.6776331068139037}
      stance_knee: {phi_k_st: 0.2064622475939687, dphi_k_st: -0.21521386507148343, bias: -0.2307825907065066}
      swing_knee: {phi_k_sw: -0.24219398715372106, dphi_k_sw: 0.2893105946682852, bias: -0.5481755037273273}
      stance_ankle: {phi_a_st: 0.29039805766169485, dphi_a_st: 0.31278589481626035, bias: -0.23051285984901926}
      swing_ankle: {phi_a_sw: -0.40432318320705507, dphi_a_sw: -0.02182166154360396, bias: -0.055686821536672364}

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
    t_init: 0.01354047001556058
    learning_rates: {upper_body: 0.1727213052355914, inter_leg: 0.08005925247525394, stance_knee: 0.17364317109665034, swing_knee: 0.10604454276348611, stance_ankle: 0.10663823840680305, swing_ankle: 0.0361156866126915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1445289159064165, dphi_b: 0.8907693344318478, bias: 0.6153736981593717}
      inter_leg: {phi_il: -1.9284826341604617, dphi_il: -1.0569338329935951, bias: 1.0815528284722442}
      stance_knee: {phi_k_st: -2.6314032202511237, dphi_k_st: -2.3260283844059715, bias: 2.7192263921920636}
      swing_knee: {phi_k_sw: -0.14981445018861275, dphi_k_sw: -0.1936531630213624, bias: 0.18478564950396856}
      stance_ankle: {phi_a_st: -2.5328959334910963, dphi_a_st: -0.036927010456350676, bias: -0.3840163973072739}
      swing_ankle: {phi_a_sw: -0.10646622814813482, dphi_a_sw: -0.05340708218213111, bias: 0.06451834533091097}
    init:
      upper_body: {phi_b: -0.1910466097135032, dphi_b: 0.1496536746972834, bias: -0.3427720239004703}
      inter_leg: {phi_il: 0.265494523079353, dphi_il: 0.36790614912637215, bias: 0.6642121903544856}
      stance_knee: {phi_k_st: 0.21115446979677097, dphi_k_st: -0.05746481965856903, bias: -0.2374222600217969}
      swing_knee: {phi_k_sw: -0.17403750393183465, dphi_k_sw: 0.27045543180153586, bias: -0.531023602592355}
      stance_ankle: {phi_a_st: 0.5036255771713326, dphi_a_st: 0.4178922389925556, bias: -0.17289082820062876}
      swing_ankle: {phi_a_sw: -0.4149117761719545, dphi_a_sw: -0.01116189600250557, bias: -0.1562416710024009}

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
    t_init: 0.4901539273992545
    learning_rates: {upper_body: 0.03957212855344469, inter_leg: 0.3302739931492258, stance_knee: 0.015197047535953467, swing_knee: 0.01471960931753162, stance_ankle: 0.15247310285619725, swing_ankle: 0.2935893874315045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1519844863826025, dphi_b: 0.8439737437055336, bias: 0.6062738116441039}
      inter_leg: {phi_il: -1.9775558119520606, dphi_il: -1.0543985848283226, bias: 1.0942136784286158}
      stance_knee: {phi_k_st: -2.6675004114721856, dphi_k_st: -2.2263531683307054, bias: 2.742913241377886}
      swing_knee: {phi_k_sw: -0.14523829074737904, dphi_k_sw: -0.1930182640161344, bias: 0.15286085330774496}
      stance_ankle: {phi_a_st: -2.6434198757340086, dphi_a_st: -0.008275777826894495, bias: -0.4321227095317958}
      swing_ankle: {phi_a_sw: -0.173066349313226, dphi_a_sw: -0.16619116398916484, bias: 0.04151198123397801}
    init:
      upper_body: {phi_b: -0.2387653896383473, dphi_b: 0.15489843539438405, bias: -0.3320267403255539}
      inter_leg: {phi_il: 0.2815160390870149, dphi_il: 0.2614480602673208, bias: 0.7029418562105015}
      stance_knee: {phi_k_st: 0.20686646349025886, dphi_k_st: -0.06284738127904875, bias: -0.23876607556464902}
      swing_knee: {phi_k_sw: -0.21799914094948666, dphi_k_sw: 0.2883624960827054, bias: -0.5797999442061361}
      stance_ankle: {phi_a_st: 0.261979742671671, dphi_a_st: 0.4000864182275339, bias: -0.1663455419931524}
      swing_ankle: {phi_a_sw: -0.37179282300922917, dphi_a_sw: -0.06131035093287312, bias: -0.03204067055908052}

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
    t_init: 0.2538437643191104
    learning_rates: {upper_body: 0.0857901864990452, inter_leg: 0.33585774199096713, stance_knee: 0.12312907084429338, swing_knee: 0.012275736848482682, stance_ankle: 0.16562501714174835, swing_ankle: 0.21858693613251656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1884085271676514, dphi_b: 0.9079681252713582, bias: 0.6208862366940974}
      inter_leg: {phi_il: -1.983308720281868, dphi_il: -1.0806236202880184, bias: 1.0530381193206362}
      stance_knee: {phi_k_st: -2.6942279176636688, dphi_k_st: -2.3057268073770536, bias: 2.7448273501317866}
      swing_knee: {phi_k_sw: -0.1433772818052112, dphi_k_sw: -0.20826379131940775, bias: 0.16478165410343987}
      stance_ankle: {phi_a_st: -2.5027924498824725, dphi_a_st: 0.0018926422722205139, bias: -0.35969091978739703}
      swing_ankle: {phi_a_sw: -0.12877870851414636, dphi_a_sw: -0.07880201018252514, bias: 0.06425843861019725}
    init:
      upper_body: {phi_b: -0.18881640416403286, dphi_b: 0.16158739106305536, bias: -0.3282851808807346}
      inter_leg: {phi_il: 0.26376309351099986, dphi_il: 0.3024048117284898, bias: 0.6254341459555471}
      stance_knee: {phi_k_st: 0.4065199798982294, dphi_k_st: -0.019965767354130855, bias: -0.23959160681292052}
      swing_knee: {phi_k_sw: -0.21765430829407176, dphi_k_sw: 0.2987762425490436, bias: -0.5701522567648861}
      stance_ankle: {phi_a_st: 0.43475108648954386, dphi_a_st: 0.4204845792611195, bias: -0.1511746943863979}
      swing_ankle: {phi_a_sw: -0.46527414783551396, dphi_a_sw: -0.07064674034712015, bias: -0.0598915582822337}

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
    t_init: 0.37193357510482766
    learning_rates: {upper_body: 0.15611071559574907, inter_leg: 0.10889320941130862, stance_knee: 0.05715774219272311, swing_knee: 0.02368423775932736, stance_ankle: 0.03882100360395889, swing_ankle: 0.26835060147529527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1565485609314419, dphi_b: 0.8942093738457854, bias: 0.6202608901421038}
      inter_leg: {phi_il: -1.952423933368858, dphi_il: -1.0975961892169364, bias: 1.0959231671759468}
      stance_knee: {phi_k_st: -2.732265947439414, dphi_k_st: -2.274917538327362, bias: 2.7288355204414487}
      swing_knee: {phi_k_sw: -0.1386446575730138, dphi_k_sw: -0.19179160436689685, bias: 0.1699889251865221}
      stance_ankle: {phi_a_st: -2.5027179631234477, dphi_a_st: -0.00477408719035106, bias: -0.39467261981079765}
      swing_ankle: {phi_a_sw: -0.1634541017490463, dphi_a_sw: -0.11879222401377999, bias: 0.04956257896435187}
    init:
      upper_body: {phi_b: -0.22695831337591235, dphi_b: 0.08360419291200977, bias: -0.36197283956635734}
      inter_leg: {phi_il: 0.3581642716474028, dphi_il: 0.3121180215160479, bias: 0.6946775507684628}
      stance_knee: {phi_k_st: 0.20984620105157456, dphi_k_st: -0.1764902912529645, bias: -0.23073637248522147}
      swing_knee: {phi_k_sw: -0.21263086074325477, dphi_k_sw: 0.3067573956255135, bias: -0.5933676289781346}
      stance_ankle: {phi_a_st: 0.4296540661302742, dphi_a_st: 0.4089277082020363, bias: -0.1254229936298796}
      swing_ankle: {phi_a_sw: -0.5277167859084012, dphi_a_sw: -0.05599676531855767, bias: -0.18901730395617927}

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
    t_init: 0.30273906772030756
    learning_rates: {upper_body: 0.09619584242233085, inter_leg: 0.34095104007390137, stance_knee: 0.10164126548337413, swing_knee: 0.08782528473858764, stance_ankle: 0.029964490385922027, swing_ankle: 0.13929354841994493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1806599848938761, dphi_b: 0.8807252577619261, bias: 0.6223973012347448}
      inter_leg: {phi_il: -1.9927468951234104, dphi_il: -1.0598561725523852, bias: 1.064822857925928}
      stance_knee: {phi_k_st: -2.6891241644206696, dphi_k_st: -2.2364396826490913, bias: 2.753538953864549}
      swing_knee: {phi_k_sw: -0.1426906280214605, dphi_k_sw: -0.18829480231555412, bias: 0.17926522543316056}
      stance_ankle: {phi_a_st: -2.5027832130132577, dphi_a_st: 0.002130106725392225, bias: -0.3573982942700619}
      swing_ankle: {phi_a_sw: -0.14206278759916743, dphi_a_sw: -0.09077858507068999, bias: 0.06468658282692742}
    init:
      upper_body: {phi_b: -0.2035086320979748, dphi_b: 0.13006053448021657, bias: -0.37165135358610735}
      inter_leg: {phi_il: 0.3048094175426789, dphi_il: 0.30109195443202047, bias: 0.6231149684469518}
      stance_knee: {phi_k_st: 0.19961851665087957, dphi_k_st: -0.07183460602112778, bias: -0.2441628838251027}
      swing_knee: {phi_k_sw: -0.21694369680923245, dphi_k_sw: 0.2941749159486145, bias: -0.5390175927551778}
      stance_ankle: {phi_a_st: 0.42908602147665603, dphi_a_st: 0.4206760705132436, bias: -0.15257904698428523}
      swing_ankle: {phi_a_sw: -0.48349950138635783, dphi_a_sw: -0.04705053559137487, bias: -0.059104303402342066}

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
    t_init: 0.2269881497965561
    learning_rates: {upper_body: 0.004943817620306712, inter_leg: 0.02247376035388328, stance_knee: 0.18037288495478354, swing_knee: 0.06995371773766752, stance_ankle: 0.023626587080915952, swing_ankle: 0.14845563298721026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.162827162738181, dphi_b: 0.8435191627134725, bias: 0.6214539063250761}
      inter_leg: {phi_il: -1.923433817268328, dphi_il: -1.0431396323827415, bias: 1.083288871179308}
      stance_knee: {phi_k_st: -2.67374086398742, dphi_k_st: -2.257283812236318, bias: 2.7236192061214872}
      swing_knee: {phi_k_sw: -0.13933643644211618, dphi_k_sw: -0.1991485172929415, bias: 0.163634355336864}
      stance_ankle: {phi_a_st: -2.6898606081755134, dphi_a_st: -0.004211276410774153, bias: -0.39579919938834046}
      swing_ankle: {phi_a_sw: -0.13659141111583092, dphi_a_sw: -0.110615319258556, bias: 0.06831282555325884}
    init:
      upper_body: {phi_b: -0.2149926146930108, dphi_b: 0.15446798548409096, bias: -0.2893360718609325}
      inter_leg: {phi_il: 0.3177573835506635, dphi_il: 0.37064745737075583, bias: 0.686413733026423}
      stance_knee: {phi_k_st: 0.18317130227402034, dphi_k_st: -0.15242403108956637, bias: -0.248664802702079}
      swing_knee: {phi_k_sw: -0.16647455594705776, dphi_k_sw: 0.2965248218838557, bias: -0.5695824305640572}
      stance_ankle: {phi_a_st: 0.2625980386606295, dphi_a_st: 0.40986726799486334, bias: -0.12370839039411906}
      swing_ankle: {phi_a_sw: -0.45004252363654146, dphi_a_sw: -0.06917307028931927, bias: -0.07395474261078178}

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
    t_init: 0.2269881497965561
    learning_rates: {upper_body: 0.16066096921979575, inter_leg: 0.6846464274478751, stance_knee: 0.037701181727496175, swing_knee: 0.06653451382452022, stance_ankle: 0.37891146063601144, swing_ankle: 0.21347810177436422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1818084128935338, dphi_b: 0.9059825378699737, bias: 0.613408674184457}
      inter_leg: {phi_il: -1.989727917490587, dphi_il: -1.0667787869440208, bias: 1.0446177019054148}
      stance_knee: {phi_k_st: -2.6735303381011466, dphi_k_st: -2.311291117168461, bias: 2.7465103103268715}
      swing_knee: {phi_k_sw: -0.14886463028426106, dphi_k_sw: -0.1976256848355444, bias: 0.17612772047517522}
      stance_ankle: {phi_a_st: -2.654497774988814, dphi_a_st: 0.004545171369577382, bias: -0.4035979876152499}
      swing_ankle: {phi_a_sw: -0.11747830437584637, dphi_a_sw: -0.09739479323330158, bias: 0.056405137062231346}
    init:
      upper_body: {phi_b: -0.1730873205849685, dphi_b: 0.11201733820585663, bias: -0.27916773546841345}
      inter_leg: {phi_il: 0.23170659550409523, dphi_il: 0.2994317916399668, bias: 0.670905658619549}
      stance_knee: {phi_k_st: 0.21005597564172163, dphi_k_st: -0.022788918574624346, bias: -0.24634748016563252}
      swing_knee: {phi_k_sw: -0.17633295647214717, dphi_k_sw: 0.29468369437400266, bias: -0.5488658018076352}
      stance_ankle: {phi_a_st: 0.229422520171195, dphi_a_st: 0.38498546617712215, bias: -0.14346907078681878}
      swing_ankle: {phi_a_sw: -0.5234956026419477, dphi_a_sw: -0.09501744803094962, bias: -0.07200321885197114}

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
    t_init: 0.23148606664137547
    learning_rates: {upper_body: 0.0389107024474177, inter_leg: 0.30812493830103377, stance_knee: 0.10893479838502844, swing_knee: 0.022696593806642525, stance_ankle: 0.07038594419546546, swing_ankle: 0.27317264880532643}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1616899259688327, dphi_b: 0.9020390121065172, bias: 0.6124383566374559}
      inter_leg: {phi_il: -1.972434151393592, dphi_il: -1.0303249505608072, bias: 1.0641602143309739}
      stance_knee: {phi_k_st: -2.673342513993491, dphi_k_st: -2.2374732355612297, bias: 2.734074095614262}
      swing_knee: {phi_k_sw: -0.13990721264463182, dphi_k_sw: -0.19619690636190512, bias: 0.18319633285573347}
      stance_ankle: {phi_a_st: -2.4988461171366225, dphi_a_st: -0.001127040258301441, bias: -0.3984519725237244}
      swing_ankle: {phi_a_sw: -0.13806424501911002, dphi_a_sw: -0.04934968464453035, bias: 0.06177020890004091}
    init:
      upper_body: {phi_b: -0.21358486212259278, dphi_b: 0.16159119202734898, bias: -0.2987196540196462}
      inter_leg: {phi_il: 0.33343629649554696, dphi_il: 0.29803077237307196, bias: 0.6834873214725097}
      stance_knee: {phi_k_st: 0.19714966970203074, dphi_k_st: -0.06611129520587737, bias: -0.24308371559046374}
      swing_knee: {phi_k_sw: -0.16567579660506426, dphi_k_sw: 0.2977644664671781, bias: -0.5350867349049165}
      stance_ankle: {phi_a_st: 0.42181977026136463, dphi_a_st: 0.4264626781083767, bias: -0.14544052385352624}
      swing_ankle: {phi_a_sw: -0.4976045689918217, dphi_a_sw: 0.04072185290647601, bias: -0.07973972960861038}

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
    t_init: 0.2764731929179042
    learning_rates: {upper_body: 0.20754481595232485, inter_leg: 0.10337256748442288, stance_knee: 0.1632849519814827, swing_knee: 0.05163237636546021, stance_ankle: 0.42582426156240505, swing_ankle: 0.23676697658743268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1820391787268791, dphi_b: 0.8773812622297358, bias: 0.6149741041979475}
      inter_leg: {phi_il: -1.9913232208922464, dphi_il: -1.076327750489301, bias: 1.0387876663077642}
      stance_knee: {phi_k_st: -2.702393697694286, dphi_k_st: -2.2955410704443713, bias: 2.7543597672911777}
      swing_knee: {phi_k_sw: -0.15016725723582328, dphi_k_sw: -0.1993789411610578, bias: 0.17858927594853255}
      stance_ankle: {phi_a_st: -2.640143740100434, dphi_a_st: -0.012475377784260253, bias: -0.37716656718893077}
      swing_ankle: {phi_a_sw: -0.11258443833959, dphi_a_sw: -0.08576970879003354, bias: 0.04092817483222984}
    init:
      upper_body: {phi_b: -0.14144413042534515, dphi_b: 0.10673960307813586, bias: -0.2811584137280528}
      inter_leg: {phi_il: 0.15892539132629843, dphi_il: 0.2951203464627559, bias: 0.619942804275986}
      stance_knee: {phi_k_st: 0.13123216236291554, dphi_k_st: -0.03345226766950067, bias: -0.25598528849559704}
      swing_knee: {phi_k_sw: -0.1748654254314683, dphi_k_sw: 0.30261739435081303, bias: -0.5483265231161768}
      stance_ankle: {phi_a_st: 0.23593446982373234, dphi_a_st: 0.4071401767169949, bias: -0.12551081378982526}
      swing_ankle: {phi_a_sw: -0.5259832176928934, dphi_a_sw: -0.05075129504049396, bias: -0.05409798242470984}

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
    t_init: 0.16724918687374463
    learning_rates: {upper_body: 0.10476574545342758, inter_leg: 0.08931606556172841, stance_knee: 0.114486441131602, swing_knee: 0.006631153019023768, stance_ankle: 0.007908003041180688, swing_ankle: 0.23641373457054243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.171907572216886, dphi_b: 0.9158295590640216, bias: 0.5883618158641839}
      inter_leg: {phi_il: -1.9270640519339157, dphi_il: -1.1153043887126066, bias: 1.0823794973495158}
      stance_knee: {phi_k_st: -2.694563240584267, dphi_k_st: -2.2181559929121013, bias: 2.7651405909194353}
      swing_knee: {phi_k_sw: -0.12081864057765598, dphi_k_sw: -0.1854988941731799, bias: 0.16278189577010607}
      stance_ankle: {phi_a_st: -2.497962978519355, dphi_a_st: -0.06890467460192243, bias: -0.4102364982996257}
      swing_ankle: {phi_a_sw: -0.1488741937170372, dphi_a_sw: -0.07394335593340073, bias: 0.07591248897591546}
    init:
      upper_body: {phi_b: -0.23744415926218057, dphi_b: 0.14718193505102303, bias: -0.3310804795020537}
      inter_leg: {phi_il: 0.31724289353332613, dphi_il: 0.4047645299390223, bias: 0.6770885157498114}
      stance_knee: {phi_k_st: 0.20428459299856608, dphi_k_st: -0.14389624635291162, bias: -0.24600233595917995}
      swing_knee: {phi_k_sw: -0.15671604004715314, dphi_k_sw: 0.2507635738082997, bias: -0.5817732196629709}
      stance_ankle: {phi_a_st: 0.43033546940014117, dphi_a_st: 0.35463731245673397, bias: -0.23524491643663442}
      swing_ankle: {phi_a_sw: -0.48333796538287116, dphi_a_sw: -0.0894412193856001, bias: -0.014266818664866222}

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
    t_init: 0.21020652665928272
    learning_rates: {upper_body: 0.023216672571854752, inter_leg: 0.11846297932046859, stance_knee: 0.06041146353792393, swing_knee: 0.029906295335288487, stance_ankle: 0.0017798524708018681, swing_ankle: 0.19465039579157362}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1641357731575188, dphi_b: 0.8639961736267101, bias: 0.6096400615586163}
      inter_leg: {phi_il: -1.9438830668913185, dphi_il: -1.11825540740423, bias: 1.0653367120430404}
      stance_knee: {phi_k_st: -2.6743984426328886, dphi_k_st: -2.3550945156961745, bias: 2.721320671365221}
      swing_knee: {phi_k_sw: -0.12877936801159276, dphi_k_sw: -0.19752538529904232, bias: 0.16485110356796717}
      stance_ankle: {phi_a_st: -2.6782133794406615, dphi_a_st: -0.06922338268569893, bias: -0.4096348750739854}
      swing_ankle: {phi_a_sw: -0.1790227846855521, dphi_a_sw: -0.09354899935710698, bias: 0.07050920103570167}
    init:
      upper_body: {phi_b: -0.208544671847252, dphi_b: 0.21425770943076483, bias: -0.28472926465939774}
      inter_leg: {phi_il: 0.3320804380799564, dphi_il: 0.4015756468941585, bias: 0.6104776381517659}
      stance_knee: {phi_k_st: 0.22455233588149207, dphi_k_st: 0.057406527985802695, bias: -0.24613508757633804}
      swing_knee: {phi_k_sw: -0.1853109685673056, dphi_k_sw: 0.30417689359873545, bias: -0.5713780891565751}
      stance_ankle: {phi_a_st: 0.2730071854392423, dphi_a_st: 0.3548232248950009, bias: -0.23603395743942904}
      swing_ankle: {phi_a_sw: -0.5420862811874381, dphi_a_sw: -0.08349833840535556, bias: -0.06126355774630779}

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
    t_init: 0.0726581069369861
    learning_rates: {upper_body: 0.0091556658729232, inter_leg: 0.5747582971367474, stance_knee: 0.06041146353792393, swing_knee: 0.029906295335288487, stance_ankle: 0.06007670334346599, swing_ankle: 0.08957562544662856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1625199692976729, dphi_b: 0.8637833859250529, bias: 0.6110194302389169}
      inter_leg: {phi_il: -1.9438830668913185, dphi_il: -1.0505338224458975, bias: 1.0728646275696079}
      stance_knee: {phi_k_st: -2.6710284149543373, dphi_k_st: -2.3550945156961745, bias: 2.7665707818698486}
      swing_knee: {phi_k_sw: -0.12877936801159276, dphi_k_sw: -0.1967993072290143, bias: 0.16485110356796717}
      stance_ankle: {phi_a_st: -2.6263079116929204, dphi_a_st: 0.002944497297936493, bias: -0.39908901246341616}
      swing_ankle: {phi_a_sw: -0.1790227846855521, dphi_a_sw: -0.06495838894593658, bias: 0.07050920103570167}
    init:
      upper_body: {phi_b: -0.21448686284069604, dphi_b: 0.21396285559509684, bias: -0.2843250813837385}
      inter_leg: {phi_il: 0.3320804380799564, dphi_il: 0.3650225527496439, bias: 0.6135060650869525}
      stance_knee: {phi_k_st: 0.2254119888206911, dphi_k_st: 0.057406527985802695, bias: -0.24886030428059613}
      swing_knee: {phi_k_sw: -0.1853109685673056, dphi_k_sw: 0.30396844876003515, bias: -0.5713780891565751}
      stance_ankle: {phi_a_st: 0.25722992573616155, dphi_a_st: 0.42010025813808144, bias: -0.140254983083781}
      swing_ankle: {phi_a_sw: -0.5420862811874381, dphi_a_sw: -0.05738583012648785, bias: -0.06126355774630779}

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
    t_init: 0.148567703444289
    learning_rates: {upper_body: 0.03991280829976141, inter_leg: 0.03602642040734175, stance_knee: 0.1996913284181323, swing_knee: 0.13761290285643143, stance_ankle: 0.08876775729672193, swing_ankle: 0.21577094850422984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1593424437108306, dphi_b: 0.9160199399209423, bias: 0.5916195256774142}
      inter_leg: {phi_il: -1.9277178907190018, dphi_il: -1.11820497797384, bias: 1.0632938411761421}
      stance_knee: {phi_k_st: -2.6827691514268723, dphi_k_st: -2.2540999501250405, bias: 2.7646121025090165}
      swing_knee: {phi_k_sw: -0.13515192927773909, dphi_k_sw: -0.18811875902083328, bias: 0.17582215596393366}
      stance_ankle: {phi_a_st: -2.503795886070521, dphi_a_st: -0.06365758057432598, bias: -0.4165677702008705}
      swing_ankle: {phi_a_sw: -0.12571201157078038, dphi_a_sw: -0.06672628197718412, bias: 0.08530212993392067}
    init:
      upper_body: {phi_b: -0.20445602946421568, dphi_b: 0.14078897147817002, bias: -0.3248526117439552}
      inter_leg: {phi_il: 0.3268283712046594, dphi_il: 0.4137823479355276, bias: 0.6823448077619612}
      stance_knee: {phi_k_st: 0.16940420971839926, dphi_k_st: -0.07057107419963915, bias: -0.25871590875216094}
      swing_knee: {phi_k_sw: -0.1914750324444204, dphi_k_sw: 0.25160043309260294, bias: -0.5938874370494303}
      stance_ankle: {phi_a_st: 0.4201612664755436, dphi_a_st: 0.3532323000366472, bias: -0.14219961920940058}
      swing_ankle: {phi_a_sw: -0.4235044680197532, dphi_a_sw: -0.10288098584492543, bias: -0.01284488580666349}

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
    t_init: 0.24928200390697955
    learning_rates: {upper_body: 0.04461121568419698, inter_leg: 0.18157870516448651, stance_knee: 0.0981454660127989, swing_knee: 0.18382453922752373, stance_ankle: 0.02308246926798616, swing_ankle: 0.2025490183959341}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1969604572727466, dphi_b: 0.8862638937210411, bias: 0.6313426610188685}
      inter_leg: {phi_il: -1.933057442286384, dphi_il: -1.0497766106425297, bias: 1.0528950330337703}
      stance_knee: {phi_k_st: -2.6850261227193166, dphi_k_st: -2.290052098035092, bias: 2.750310014338718}
      swing_knee: {phi_k_sw: -0.15432661653641638, dphi_k_sw: -0.19382084593561125, bias: 0.18565089994982334}
      stance_ankle: {phi_a_st: -2.6949595198255705, dphi_a_st: 0.006509057389694348, bias: -0.40238485085061176}
      swing_ankle: {phi_a_sw: -0.1466563927546025, dphi_a_sw: -0.12601359012831362, bias: 0.05207413868254075}
    init:
      upper_body: {phi_b: -0.2141034861305458, dphi_b: 0.185401146740546, bias: -0.29959387049833763}
      inter_leg: {phi_il: 0.34970925386301854, dphi_il: 0.3939953611915592, bias: 0.6200528283194744}
      stance_knee: {phi_k_st: 0.25768689585198545, dphi_k_st: -0.01609176486021819, bias: -0.2333674283929057}
      swing_knee: {phi_k_sw: -0.17114184498452326, dphi_k_sw: 0.2803704798168088, bias: -0.53218127618493}
      stance_ankle: {phi_a_st: 0.2705025458393186, dphi_a_st: 0.4143252831888363, bias: -0.13838840909530392}
      swing_ankle: {phi_a_sw: -0.4510530057213658, dphi_a_sw: -0.10626929049996942, bias: -0.07042621437275012}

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
    t_init: 0.26895896144507964
    learning_rates: {upper_body: 0.11163420813718351, inter_leg: 0.021073448938634005, stance_knee: 0.03273944863500854, swing_knee: 0.06182633812364509, stance_ankle: 0.08737747941015483, swing_ankle: 0.1379909014972227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.168647619053326, dphi_b: 0.9104903774249257, bias: 0.6071016741068466}
      inter_leg: {phi_il: -1.9340725132670291, dphi_il: -1.1003742195120165, bias: 1.0542182092943568}
      stance_knee: {phi_k_st: -2.722327471063271, dphi_k_st: -2.2183523516586097, bias: 2.7173868494400346}
      swing_knee: {phi_k_sw: -0.13261473086261935, dphi_k_sw: -0.19554970416952477, bias: 0.16834667777417978}
      stance_ankle: {phi_a_st: -2.4947687080734493, dphi_a_st: -0.001330299301254773, bias: -0.3608641361138872}
      swing_ankle: {phi_a_sw: -0.1328800743369515, dphi_a_sw: -0.060123966730641944, bias: 0.07753300044074717}
    init:
      upper_body: {phi_b: -0.2588294180089566, dphi_b: 0.1535527627445543, bias: -0.2575866576287235}
      inter_leg: {phi_il: 0.3166844656284892, dphi_il: 0.14857277876744537, bias: 0.6110388181739901}
      stance_knee: {phi_k_st: 0.1597879912850872, dphi_k_st: -0.14948641770500673, bias: -0.28024478860220503}
      swing_knee: {phi_k_sw: -0.14859318182914433, dphi_k_sw: 0.2926049610983625, bias: -0.5209724514183298}
      stance_ankle: {phi_a_st: 0.43197020644001916, dphi_a_st: 0.38090996414368816, bias: -0.10042835171632765}
      swing_ankle: {phi_a_sw: -0.4635526835820401, dphi_a_sw: -0.08433177686534603, bias: -0.16018530157458957}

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
    t_init: 0.08104905730887993
    learning_rates: {upper_body: 0.0709765462641513, inter_leg: 0.23410264569284428, stance_knee: 0.01746821381174945, swing_knee: 0.0025889779157715447, stance_ankle: 0.18164389507141035, swing_ankle: 0.18596923642407628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1996184278948905, dphi_b: 0.8720503836609433, bias: 0.6247558581963911}
      inter_leg: {phi_il: -1.9366870888883387, dphi_il: -1.055455643716358, bias: 1.0399702847458874}
      stance_knee: {phi_k_st: -2.671144224953863, dphi_k_st: -2.2327641280676085, bias: 2.72318505120886}
      swing_knee: {phi_k_sw: -0.14386752243462458, dphi_k_sw: -0.1865587984034193, bias: 0.1758511263972155}
      stance_ankle: {phi_a_st: -2.7049997318809513, dphi_a_st: -0.09510732722874755, bias: -0.41409614911112447}
      swing_ankle: {phi_a_sw: -0.15924046536809883, dphi_a_sw: -0.05249718259557705, bias: 0.06340459664447472}
    init:
      upper_body: {phi_b: -0.2188101715386055, dphi_b: 0.14259200711594278, bias: -0.3003407942258203}
      inter_leg: {phi_il: 0.3397894013555762, dphi_il: 0.3676385761690716, bias: 0.6723883384567475}
      stance_knee: {phi_k_st: 0.20146565373113642, dphi_k_st: -0.0634676444220759, bias: -0.2452442748022741}
      swing_knee: {phi_k_sw: -0.1894246014599936, dphi_k_sw: 0.24234151739649512, bias: -0.5536353938072281}
      stance_ankle: {phi_a_st: 0.28409581559768937, dphi_a_st: 0.3621289925184574, bias: -0.1596825103583944}
      swing_ankle: {phi_a_sw: -0.5098405776850582, dphi_a_sw: -0.09014301658751586, bias: -0.045865459594994995}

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
    t_init: 0.18806826885800923
    learning_rates: {upper_body: 0.081460156084178, inter_leg: 0.013972721514145168, stance_knee: 0.08004928184246807, swing_knee: 0.17506684764176386, stance_ankle: 0.171960537122993, swing_ankle: 0.24793387210963502}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1816044875397131, dphi_b: 0.8666816152652863, bias: 0.6270334070940984}
      inter_leg: {phi_il: -1.92718124185558, dphi_il: -1.050733361557275, bias: 1.0392211693243314}
      stance_knee: {phi_k_st: -2.678293376819169, dphi_k_st: -2.2938960436377043, bias: 2.72944613972504}
      swing_knee: {phi_k_sw: -0.14282841689276887, dphi_k_sw: -0.1738505265213405, bias: 0.1638707767212294}
      stance_ankle: {phi_a_st: -2.4882035902916426, dphi_a_st: 0.0221588519998696, bias: -0.3955919554585818}
      swing_ankle: {phi_a_sw: -0.0960795756412339, dphi_a_sw: -0.08665700491836896, bias: 0.05495201708922081}
    init:
      upper_body: {phi_b: -0.18695744337312772, dphi_b: 0.20994286437518375, bias: -0.27679597028576214}
      inter_leg: {phi_il: 0.3007264353498787, dphi_il: 0.39324763022841724, bias: 0.6664954379380423}
      stance_knee: {phi_k_st: 0.14827046721395173, dphi_k_st: -0.016983912120105346, bias: -0.25158739482276854}
      swing_knee: {phi_k_sw: -0.18002979853563852, dphi_k_sw: 0.2701193918235011, bias: -0.5033438962829664}
      stance_ankle: {phi_a_st: 0.4307702863331338, dphi_a_st: 0.3991303835706044, bias: -0.1385462634887513}
      swing_ankle: {phi_a_sw: -0.47484212768401324, dphi_a_sw: -0.09242117744363311, bias: -0.027258970370565124}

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
    t_init: 0.0920825066232349
    learning_rates: {upper_body: 0.045644093057828086, inter_leg: 0.006026005315289587, stance_knee: 0.13405924532964353, swing_knee: 0.049412325842104754, stance_ankle: 0.13533197835972777, swing_ankle: 0.029890818811879334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1805496369866944, dphi_b: 0.9138109147718787, bias: 0.62672829384454}
      inter_leg: {phi_il: -1.9353521190414926, dphi_il: -1.113865154133314, bias: 1.094916488556897}
      stance_knee: {phi_k_st: -2.665082805086034, dphi_k_st: -2.2548033511760353, bias: 2.7193137511992194}
      swing_knee: {phi_k_sw: -0.13720286648390267, dphi_k_sw: -0.18800025768754774, bias: 0.17063770884712454}
      stance_ankle: {phi_a_st: -2.5032351459727025, dphi_a_st: -0.05224032001525979, bias: -0.39001544286393824}
      swing_ankle: {phi_a_sw: -0.14838567635623579, dphi_a_sw: -0.05768723439554486, bias: 0.0751300478731755}
    init:
      upper_body: {phi_b: -0.23231992961992587, dphi_b: 0.18494383286875973, bias: -0.2904585204314073}
      inter_leg: {phi_il: 0.3509804966487879, dphi_il: 0.38509447596239293, bias: 0.6243559952262001}
      stance_knee: {phi_k_st: 0.20904582348073103, dphi_k_st: -0.09547113422645671, bias: -0.25358317036546735}
      swing_knee: {phi_k_sw: -0.203850575633486, dphi_k_sw: 0.2949517481296036, bias: -0.522284291844635}
      stance_ankle: {phi_a_st: 0.38203767504236985, dphi_a_st: 0.403033285481995, bias: -0.1437712223040425}
      swing_ankle: {phi_a_sw: -0.5761412892072887, dphi_a_sw: -0.025658157984903587, bias: -0.058979874127540174}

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
    t_init: 0.08062071217839864
    learning_rates: {upper_body: 0.028424755121922357, inter_leg: 0.012472410211628517, stance_knee: 0.024750597287580573, swing_knee: 0.114862171884884, stance_ankle: 0.10898338345689759, swing_ankle: 0.25351161542179085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2062223148512352, dphi_b: 0.9117584100558711, bias: 0.6205956689790403}
      inter_leg: {phi_il: -1.926534151791845, dphi_il: -1.041964102597294, bias: 1.0307116810373842}
      stance_knee: {phi_k_st: -2.6768041826145708, dphi_k_st: -2.36974764643404, bias: 2.723871912011594}
      swing_knee: {phi_k_sw: -0.13707848308575302, dphi_k_sw: -0.2097694502216431, bias: 0.18337821996683956}
      stance_ankle: {phi_a_st: -2.6941617276888694, dphi_a_st: 0.021272773682355244, bias: -0.4015870480297083}
      swing_ankle: {phi_a_sw: -0.18131493741691798, dphi_a_sw: -0.044775116723122364, bias: 0.06479565518527003}
    init:
      upper_body: {phi_b: -0.20745464504595473, dphi_b: 0.1599635959490825, bias: -0.285472819798662}
      inter_leg: {phi_il: 0.30194300952437286, dphi_il: 0.3478817707039215, bias: 0.6612553542056556}
      stance_knee: {phi_k_st: 0.17546990742760218, dphi_k_st: 0.05472891571191538, bias: -0.24477697245883503}
      swing_knee: {phi_k_sw: -0.1371027381378981, dphi_k_sw: 0.3083027191734432, bias: -0.5360755871516347}
      stance_ankle: {phi_a_st: 0.26747743400492957, dphi_a_st: 0.4029777095256228, bias: -0.1446577275450975}
      swing_ankle: {phi_a_sw: -0.5073429154087304, dphi_a_sw: -0.0761884342603828, bias: -0.019485241498197782}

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
    t_init: 0.2048951150097409
    learning_rates: {upper_body: 0.2137392323094023, inter_leg: 0.02370387514370674, stance_knee: 0.09661787577148798, swing_knee: 0.1559716018780814, stance_ankle: 0.0343603556164661, swing_ankle: 0.2581255161929585}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.205831494578526, dphi_b: 0.9154847037508496, bias: 0.6499854665177962}
      inter_leg: {phi_il: -1.937374519852208, dphi_il: -1.063480583573857, bias: 1.0811153641213584}
      stance_knee: {phi_k_st: -2.6806934627955417, dphi_k_st: -2.2303807021154545, bias: 2.7352856172365727}
      swing_knee: {phi_k_sw: -0.14956940855129802, dphi_k_sw: -0.1616728532887054, bias: 0.1881014570093735}
      stance_ankle: {phi_a_st: -2.6939288995254653, dphi_a_st: 0.03324218693273985, bias: -0.40489036845455456}
      swing_ankle: {phi_a_sw: -0.17575935447035984, dphi_a_sw: -0.07046875242219909, bias: 0.07739923465143272}
    init:
      upper_body: {phi_b: -0.2105430819542662, dphi_b: 0.12776847879311298, bias: -0.28435017433285453}
      inter_leg: {phi_il: 0.3619259096243595, dphi_il: 0.36100041639131847, bias: 0.6121118746011206}
      stance_knee: {phi_k_st: 0.21597968136381582, dphi_k_st: -0.15377814083915434, bias: -0.24296011603827133}
      swing_knee: {phi_k_sw: -0.1789657532569056, dphi_k_sw: 0.25288526757152546, bias: -0.5558266901984534}
      stance_ankle: {phi_a_st: 0.2689092573495408, dphi_a_st: 0.4122901670327814, bias: -0.15455889443119308}
      swing_ankle: {phi_a_sw: -0.48186403329046545, dphi_a_sw: -0.09554974102629836, bias: -0.02773129630530982}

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
    t_init: 0.19468361954414584
    learning_rates: {upper_body: 0.06328797238217694, inter_leg: 0.041305154826497825, stance_knee: 0.03177414615008307, swing_knee: 0.11538730531420266, stance_ankle: 0.23492787017184447, swing_ankle: 0.08899927887908773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.212330584939761, dphi_b: 0.8514046128510374, bias: 0.6246901676312231}
      inter_leg: {phi_il: -1.9482158500319413, dphi_il: -1.0969281433457243, bias: 1.042576491104527}
      stance_knee: {phi_k_st: -2.682308432392166, dphi_k_st: -2.227528828706955, bias: 2.75529980374093}
      swing_knee: {phi_k_sw: -0.15776931747505654, dphi_k_sw: -0.18725097954362735, bias: 0.1649932726938908}
      stance_ankle: {phi_a_st: -2.4358693188413114, dphi_a_st: -0.002467251724988089, bias: -0.44475357157012385}
      swing_ankle: {phi_a_sw: -0.14839808690698, dphi_a_sw: -0.05995825037927819, bias: 0.04462535311446179}
    init:
      upper_body: {phi_b: -0.2183344192824399, dphi_b: 0.14081562679369472, bias: -0.28162300353757685}
      inter_leg: {phi_il: 0.3288672367927084, dphi_il: 0.2498710130112122, bias: 0.673595033465203}
      stance_knee: {phi_k_st: 0.17297025030128244, dphi_k_st: -0.07256998308200246, bias: -0.2286513949849993}
      swing_knee: {phi_k_sw: -0.19561352255652023, dphi_k_sw: 0.30259439001713134, bias: -0.5512663341065192}
      stance_ankle: {phi_a_st: 0.45308296656108515, dphi_a_st: 0.4241597468238377, bias: -0.17287680212664627}
      swing_ankle: {phi_a_sw: -0.5339218827678727, dphi_a_sw: -0.07832019810502855, bias: -0.03854384194127957}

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
    t_init: 0.22533965487953123
    learning_rates: {upper_body: 0.20150229934561323, inter_leg: 0.06802667977117331, stance_knee: 0.0542579355472725, swing_knee: 0.13166368204225837, stance_ankle: 0.24851537716168443, swing_ankle: 0.45843289925689984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1940328967703355, dphi_b: 0.9308804452205653, bias: 0.6374702022448372}
      inter_leg: {phi_il: -1.9443622562060163, dphi_il: -1.0577662581118668, bias: 1.0913244152460826}
      stance_knee: {phi_k_st: -2.682698637916104, dphi_k_st: -2.229831811622547, bias: 2.744716584199647}
      swing_knee: {phi_k_sw: -0.15920255990943336, dphi_k_sw: -0.18523123938155928, bias: 0.17286903344079457}
      stance_ankle: {phi_a_st: -2.473544420456637, dphi_a_st: 0.0035628750287552864, bias: -0.39800377683478305}
      swing_ankle: {phi_a_sw: -0.09992995850554609, dphi_a_sw: -0.06029020307029371, bias: 0.040633495723226}
    init:
      upper_body: {phi_b: -0.20670030367220799, dphi_b: 0.158059771258716, bias: -0.30216796239103083}
      inter_leg: {phi_il: 0.3303453069912807, dphi_il: 0.37429625786720894, bias: 0.6641644997716063}
      stance_knee: {phi_k_st: 0.17182449412696552, dphi_k_st: -0.07496508556375085, bias: -0.24849269186006556}
      swing_knee: {phi_k_sw: -0.20872270182502276, dphi_k_sw: 0.3021391763881887, bias: -0.5519263290641666}
      stance_ankle: {phi_a_st: 0.4287791049892553, dphi_a_st: 0.3940286161203889, bias: -0.13104324144683963}
      swing_ankle: {phi_a_sw: -0.5498878698665491, dphi_a_sw: -0.03339287443255919, bias: 0.0034414286852957193}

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
    t_init: 0.2287825230075691
    learning_rates: {upper_body: 0.022601630469231387, inter_leg: 0.10298378183017803, stance_knee: 0.19156625051981846, swing_knee: 0.032841799154392046, stance_ankle: 0.48951209526358525, swing_ankle: 0.21812839763819852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.183620758314267, dphi_b: 0.9309420873960047, bias: 0.6349356270500077}
      inter_leg: {phi_il: -1.949459142900822, dphi_il: -1.1192883566608416, bias: 1.0805885187113498}
      stance_knee: {phi_k_st: -2.7047086412433514, dphi_k_st: -2.2294593368887687, bias: 2.7571481855464186}
      swing_knee: {phi_k_sw: -0.1659968314478733, dphi_k_sw: -0.18591326260176394, bias: 0.15768997750352876}
      stance_ankle: {phi_a_st: -2.5035942812530494, dphi_a_st: 0.008945859284714613, bias: -0.3426309970856223}
      swing_ankle: {phi_a_sw: -0.1642957605196625, dphi_a_sw: -0.04348212787682631, bias: 0.08245916995782446}
    init:
      upper_body: {phi_b: -0.26693733060843167, dphi_b: 0.1679316296810801, bias: -0.3001608683327419}
      inter_leg: {phi_il: 0.35689742419936415, dphi_il: 0.40254244630428404, bias: 0.607736469365695}
      stance_knee: {phi_k_st: 0.1161636497280907, dphi_k_st: -0.054765950048448794, bias: -0.20770746171302895}
      swing_knee: {phi_k_sw: -0.24704065456506563, dphi_k_sw: 0.30254177545121547, bias: -0.5306588288367786}
      stance_ankle: {phi_a_st: 0.3871372491748379, dphi_a_st: 0.3817809297265883, bias: -0.09590309933435966}
      swing_ankle: {phi_a_sw: -0.40050730797913264, dphi_a_sw: -0.10549018650103081, bias: -0.06795060499980093}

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
    t_init: 0.13068306974510255
    learning_rates: {upper_body: 0.0014282757553045339, inter_leg: 0.15221501708768043, stance_knee: 0.23887871808963093, swing_knee: 0.21618350423828214, stance_ankle: 0.003110686104663689, swing_ankle: 0.04037662285084888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1885006973405572, dphi_b: 0.8521747304717991, bias: 0.6195882915711657}
      inter_leg: {phi_il: -1.9656430900050363, dphi_il: -1.0611205379143336, bias: 1.046859808339123}
      stance_knee: {phi_k_st: -2.6794334115852756, dphi_k_st: -2.2327194431696653, bias: 2.741097659951416}
      swing_knee: {phi_k_sw: -0.15593682623350055, dphi_k_sw: -0.2126318844526096, bias: 0.17259293748542076}
      stance_ankle: {phi_a_st: -2.423658354304924, dphi_a_st: 0.011290593115522694, bias: -0.40698910457422105}
      swing_ankle: {phi_a_sw: -0.15123347748329544, dphi_a_sw: -0.051682874681440026, bias: 0.07175424217339445}
    init:
      upper_body: {phi_b: -0.26116499766697393, dphi_b: 0.1259422401109374, bias: -0.2958627749117028}
      inter_leg: {phi_il: 0.30028777622235936, dphi_il: 0.3811343094274189, bias: 0.6795918384949828}
      stance_knee: {phi_k_st: 0.19658391485942925, dphi_k_st: -0.06999232115128148, bias: -0.2424653959984175}
      swing_knee: {phi_k_sw: -0.2009730581457621, dphi_k_sw: 0.2349450467085814, bias: -0.547767498543934}
      stance_ankle: {phi_a_st: 0.41426803176387705, dphi_a_st: 0.4145944735363853, bias: -0.17170444851774572}
      swing_ankle: {phi_a_sw: -0.5269095071098194, dphi_a_sw: -0.10406864780427223, bias: -0.04590575344743394}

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
    t_init: 0.18946498680571594
    learning_rates: {upper_body: 0.05291537129012966, inter_leg: 0.19069815682309088, stance_knee: 0.22274769936676386, swing_knee: 0.03165176957760336, stance_ankle: 0.1262005681688417, swing_ankle: 0.03306610347067919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1802872990430127, dphi_b: 0.851609208333032, bias: 0.6344236421258936}
      inter_leg: {phi_il: -1.9347647766601435, dphi_il: -1.1251460683293193, bias: 1.0823204540422144}
      stance_knee: {phi_k_st: -2.6730359974395754, dphi_k_st: -2.224390093111675, bias: 2.7743357454735067}
      swing_knee: {phi_k_sw: -0.16648317532906048, dphi_k_sw: -0.17031467887874174, bias: 0.20153182120068588}
      stance_ankle: {phi_a_st: -2.6998971448926183, dphi_a_st: -0.0016481982655517395, bias: -0.4535782598195521}
      swing_ankle: {phi_a_sw: -0.1514682022012305, dphi_a_sw: -0.054722984359751876, bias: 0.08132568513225454}
    init:
      upper_body: {phi_b: -0.2011984229163979, dphi_b: 0.12598306671669884, bias: -0.2934410004723321}
      inter_leg: {phi_il: 0.3544988290698441, dphi_il: 0.3942846550311478, bias: 0.6179767235410925}
      stance_knee: {phi_k_st: 0.19622317478583032, dphi_k_st: -0.14634595824313776, bias: -0.21475290819592688}
      swing_knee: {phi_k_sw: -0.191655453556137, dphi_k_sw: 0.2502603352160341, bias: -0.5505010376195907}
      stance_ankle: {phi_a_st: 0.2629597996413659, dphi_a_st: 0.42189491412081137, bias: -0.17076708882041233}
      swing_ankle: {phi_a_sw: -0.5270503303836261, dphi_a_sw: -0.10600524615297525, bias: -0.018602004704941992}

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
    t_init: 0.048215148704043545
    learning_rates: {upper_body: 0.0013264520378008793, inter_leg: 0.04025998874384726, stance_knee: 0.38148977118496435, swing_knee: 0.2645304391810652, stance_ankle: 0.0252063060830275, swing_ankle: 0.37909621874875116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1875434554329714, dphi_b: 0.8501098906898905, bias: 0.6179944415611683}
      inter_leg: {phi_il: -1.9527835761057784, dphi_il: -1.0600291647899613, bias: 1.0462234750265438}
      stance_knee: {phi_k_st: -2.67812399438731, dphi_k_st: -2.1936550601115674, bias: 2.7308549279465897}
      swing_knee: {phi_k_sw: -0.14474725740074307, dphi_k_sw: -0.16994348440447585, bias: 0.1911741376380626}
      stance_ankle: {phi_a_st: -2.6927300175034765, dphi_a_st: 0.010872581544223714, bias: -0.3588109027965116}
      swing_ankle: {phi_a_sw: -0.2105534455760032, dphi_a_sw: -0.05031077734665422, bias: 0.07100562430949002}
    init:
      upper_body: {phi_b: -0.19810876840424665, dphi_b: 0.12741175257045453, bias: -0.29537229825686734}
      inter_leg: {phi_il: 0.33026386872273117, dphi_il: 0.38113859482817325, bias: 0.68145086138131}
      stance_knee: {phi_k_st: 0.24760254393846476, dphi_k_st: -0.16794811347735866, bias: -0.24015731738416826}
      swing_knee: {phi_k_sw: -0.20098954292208246, dphi_k_sw: 0.24847521246228654, bias: -0.519669018028255}
      stance_ankle: {phi_a_st: 0.2691920647654687, dphi_a_st: 0.4153077159672997, bias: -0.1130078382343976}
      swing_ankle: {phi_a_sw: -0.5017177342579684, dphi_a_sw: -0.10992866049718145, bias: 0.02993536239453875}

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
    t_init: 0.10290449843060573
    learning_rates: {upper_body: 0.03827431316452255, inter_leg: 0.25420497251381713, stance_knee: 0.030126068337930963, swing_knee: 0.14731830013981262, stance_ankle: 0.1552465001059493, swing_ankle: 0.07140083807395527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2107717168105525, dphi_b: 0.8507988180479945, bias: 0.6330451610866812}
      inter_leg: {phi_il: -1.9342472236909667, dphi_il: -1.05799770755927, bias: 1.0415960351710345}
      stance_knee: {phi_k_st: -2.6914972838325575, dphi_k_st: -2.2252919519235705, bias: 2.741029861024887}
      swing_knee: {phi_k_sw: -0.13797444437260578, dphi_k_sw: -0.19442892309872975, bias: 0.20249765924278623}
      stance_ankle: {phi_a_st: -2.4613692767647968, dphi_a_st: 0.00021369096542436588, bias: -0.42212278623732935}
      swing_ankle: {phi_a_sw: -0.15166586707408009, dphi_a_sw: -0.052081557370644224, bias: 0.08127562428158966}
    init:
      upper_body: {phi_b: -0.19640509962976327, dphi_b: 0.1253440886503704, bias: -0.29357665492777324}
      inter_leg: {phi_il: 0.36372117993480113, dphi_il: 0.3556146148296014, bias: 0.6771704907486513}
      stance_knee: {phi_k_st: 0.2601095130809411, dphi_k_st: -0.1498297586842334, bias: -0.2022033675106302}
      swing_knee: {phi_k_sw: -0.16925633843616034, dphi_k_sw: 0.29153991099682536, bias: -0.5431090534373747}
      stance_ankle: {phi_a_st: 0.447660752803236, dphi_a_st: 0.4212808251931003, bias: -0.16228018990581775}
      swing_ankle: {phi_a_sw: -0.5297263257257601, dphi_a_sw: -0.10617390279372706, bias: -0.006145845462375663}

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
    t_init: 0.23646035841936347
    learning_rates: {upper_body: 0.06565839389786282, inter_leg: 0.12604733738011495, stance_knee: 0.08907035229758961, swing_knee: 0.30420906535056347, stance_ankle: 0.032379481710815304, swing_ankle: 0.08059256258714179}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1855750790517232, dphi_b: 0.8496908729939762, bias: 0.613515086931532}
      inter_leg: {phi_il: -1.9675701542836481, dphi_il: -1.0934632101210506, bias: 1.0450893186857029}
      stance_knee: {phi_k_st: -2.685518277719655, dphi_k_st: -2.2197596739046976, bias: 2.762629085118666}
      swing_knee: {phi_k_sw: -0.13281129173265876, dphi_k_sw: -0.1972080978996151, bias: 0.1573443746518842}
      stance_ankle: {phi_a_st: -2.428210879237451, dphi_a_st: 0.013996550645298284, bias: -0.4125409102783757}
      swing_ankle: {phi_a_sw: -0.1550519921359459, dphi_a_sw: -0.04771765712924746, bias: 0.05411378655511163}
    init:
      upper_body: {phi_b: -0.27337931042225233, dphi_b: 0.1195808847711087, bias: -0.28031255812398126}
      inter_leg: {phi_il: 0.3531315896745043, dphi_il: 0.4254771672854057, bias: 0.6538567303441807}
      stance_knee: {phi_k_st: 0.18049117292457148, dphi_k_st: -0.047125059297350474, bias: -0.2495306807088132}
      swing_knee: {phi_k_sw: -0.16509484067685723, dphi_k_sw: 0.23866005553528763, bias: -0.5273500968801563}
      stance_ankle: {phi_a_st: 0.42194302651067395, dphi_a_st: 0.40859504654062256, bias: -0.1713213572469156}
      swing_ankle: {phi_a_sw: -0.5202550886285542, dphi_a_sw: -0.10669566881818279, bias: -0.03299153237500597}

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
    t_init: 0.2467684092744264
    learning_rates: {upper_body: 0.1353076001245937, inter_leg: 0.10288747529467349, stance_knee: 0.030126068337930963, swing_knee: 0.30534680711992007, stance_ankle: 0.0029844285123613624, swing_ankle: 0.07140083807395527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1974757255572945, dphi_b: 0.8507988180479945, bias: 0.6252252500109264}
      inter_leg: {phi_il: -1.954540311072887, dphi_il: -1.05799770755927, bias: 1.045798543061406}
      stance_knee: {phi_k_st: -2.664751697950452, dphi_k_st: -2.221268897501258, bias: 2.747739075285175}
      swing_knee: {phi_k_sw: -0.14288826212263928, dphi_k_sw: -0.17140612780424702, bias: 0.18120501098071523}
      stance_ankle: {phi_a_st: -2.4613692767647968, dphi_a_st: 0.00021369096542436588, bias: -0.40519702441987815}
      swing_ankle: {phi_a_sw: -0.15166586707408009, dphi_a_sw: -0.04148442117926882, bias: 0.06881904879678578}
    init:
      upper_body: {phi_b: -0.22413093870741302, dphi_b: 0.1253440886503704, bias: -0.3027120204757122}
      inter_leg: {phi_il: 0.3903087066314088, dphi_il: 0.3556146148296014, bias: 0.6888591853405994}
      stance_knee: {phi_k_st: 0.17186280929905084, dphi_k_st: -0.10693297767180703, bias: -0.23416131578184474}
      swing_knee: {phi_k_sw: -0.16529157271477335, dphi_k_sw: 0.28679894968230446, bias: -0.5487240861971737}
      stance_ankle: {phi_a_st: 0.447660752803236, dphi_a_st: 0.4212808251931003, bias: -0.16475342211420513}
      swing_ankle: {phi_a_sw: -0.5297263257257601, dphi_a_sw: -0.08346446312693187, bias: 0.0335427105555288}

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
    t_init: 0.15631377841383876
    learning_rates: {upper_body: 0.0254161340418674, inter_leg: 0.011836722896547525, stance_knee: 0.13158787423633367, swing_knee: 0.05925377105431749, stance_ankle: 0.05582863460214262, swing_ankle: 0.015408653788927154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1953909028946799, dphi_b: 0.9443189242593255, bias: 0.6136642234676488}
      inter_leg: {phi_il: -1.9600846397451879, dphi_il: -1.0277427504791978, bias: 1.0395504912640157}
      stance_knee: {phi_k_st: -2.678923165060306, dphi_k_st: -2.22015976029746, bias: 2.771052485830672}
      swing_knee: {phi_k_sw: -0.13478011716027233, dphi_k_sw: -0.18523703745166245, bias: 0.1792653247410141}
      stance_ankle: {phi_a_st: -2.692197298624235, dphi_a_st: -0.0009510858641212242, bias: -0.4078731524883252}
      swing_ankle: {phi_a_sw: -0.15104246352760006, dphi_a_sw: -0.052396643722876654, bias: 0.08386058534275226}
    init:
      upper_body: {phi_b: -0.22200024394942158, dphi_b: 0.1499667629174229, bias: -0.2875152006448246}
      inter_leg: {phi_il: 0.3918811535977139, dphi_il: 0.33468180628602184, bias: 0.6917446256620486}
      stance_knee: {phi_k_st: 0.22532352210879097, dphi_k_st: -0.11358873235857617, bias: -0.23621042334716905}
      swing_knee: {phi_k_sw: -0.19124036829518137, dphi_k_sw: 0.28806225367590066, bias: -0.5264219597880242}
      stance_ankle: {phi_a_st: 0.27210750706931575, dphi_a_st: 0.43760281036543547, bias: -0.16359321571415986}
      swing_ankle: {phi_a_sw: -0.5074188949153945, dphi_a_sw: -0.11758221743045777, bias: 0.028288192698699307}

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
    t_init: 0.23804912578828594
    learning_rates: {upper_body: 0.5809823488009953, inter_leg: 0.07828086319864835, stance_knee: 0.09980093967158032, swing_knee: 0.214178422728772, stance_ankle: 0.010758826901253161, swing_ankle: 0.28668642751461243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2014655646000827, dphi_b: 0.9233980863604866, bias: 0.6278622628246543}
      inter_leg: {phi_il: -1.9443064263527206, dphi_il: -1.0557024856079111, bias: 1.0502489423831}
      stance_knee: {phi_k_st: -2.690842364103208, dphi_k_st: -2.2790974652376965, bias: 2.7258699278665866}
      swing_knee: {phi_k_sw: -0.15693397866191255, dphi_k_sw: -0.16485294778986564, bias: 0.16782117007128017}
      stance_ankle: {phi_a_st: -2.6938631115401135, dphi_a_st: 0.029024183463358173, bias: -0.4059167904730012}
      swing_ankle: {phi_a_sw: -0.17255248412919974, dphi_a_sw: -0.081099737639318, bias: 0.0877236725338976}
    init:
      upper_body: {phi_b: -0.1672497018989262, dphi_b: 0.1260483605483561, bias: -0.34196904867528993}
      inter_leg: {phi_il: 0.3580724619423098, dphi_il: 0.3413185503439511, bias: 0.6809527809007971}
      stance_knee: {phi_k_st: 0.16908933826761585, dphi_k_st: -0.06457128320417542, bias: -0.21215585355971386}
      swing_knee: {phi_k_sw: -0.16040445696603114, dphi_k_sw: 0.2395059034624555, bias: -0.5009842517671665}
      stance_ankle: {phi_a_st: 0.2704908754681154, dphi_a_st: 0.4111616770684617, bias: -0.162354866167911}
      swing_ankle: {phi_a_sw: -0.5448667649458883, dphi_a_sw: -0.11123309017142621, bias: 0.011529154524571879}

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
    t_init: 0.15745093503707594
    learning_rates: {upper_body: 0.06252657807843724, inter_leg: 0.007158870509011088, stance_knee: 0.13575425490736345, swing_knee: 0.3882907689382742, stance_ankle: 0.2926429877826592, swing_ankle: 0.15190709640426903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2006250034129997, dphi_b: 0.8708926748452487, bias: 0.6180732763509783}
      inter_leg: {phi_il: -1.94588953529607, dphi_il: -1.030272900936235, bias: 1.0354154633985806}
      stance_knee: {phi_k_st: -2.7119712950575288, dphi_k_st: -2.2219548125888484, bias: 2.7450902084441706}
      swing_knee: {phi_k_sw: -0.1555241130851078, dphi_k_sw: -0.15579401373446666, bias: 0.1993670919893152}
      stance_ankle: {phi_a_st: -2.46774266005557, dphi_a_st: 0.0244116706882212, bias: -0.40155840867636133}
      swing_ankle: {phi_a_sw: -0.204432732418181, dphi_a_sw: -0.05649408125964313, bias: 0.0691329205288887}
    init:
      upper_body: {phi_b: -0.2305997721254507, dphi_b: 0.12974321869396913, bias: -0.2887314999126286}
      inter_leg: {phi_il: 0.33314227247509864, dphi_il: 0.33985071098512326, bias: 0.6808959967070582}
      stance_knee: {phi_k_st: 0.14486654116789965, dphi_k_st: -0.11039712493962785, bias: -0.22585159719833525}
      swing_knee: {phi_k_sw: -0.15655122367086463, dphi_k_sw: 0.22818442691711555, bias: -0.5552867411162001}
      stance_ankle: {phi_a_st: 0.4180585381804441, dphi_a_st: 0.35906345974331055, bias: -0.15800170722829546}
      swing_ankle: {phi_a_sw: -0.5626768344990509, dphi_a_sw: -0.11491937865317599, bias: 0.042988403169474027}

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
    t_init: 0.12941931478651605
    learning_rates: {upper_body: 0.24026853145628052, inter_leg: 0.07882865816646512, stance_knee: 0.20788578254894777, swing_knee: 0.09830940367391167, stance_ankle: 0.21977356404358814, swing_ankle: 0.28631777146001863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.199503622087947, dphi_b: 0.8486265678011469, bias: 0.6200778607375096}
      inter_leg: {phi_il: -1.984222506942947, dphi_il: -1.0626631184235058, bias: 1.059598918624293}
      stance_knee: {phi_k_st: -2.69241994849389, dphi_k_st: -2.192696895689633, bias: 2.7193613136441783}
      swing_knee: {phi_k_sw: -0.13866623625704802, dphi_k_sw: -0.1807867639123109, bias: 0.17476440020453068}
      stance_ankle: {phi_a_st: -2.7131895253764835, dphi_a_st: 0.002340438010433663, bias: -0.4184688604738487}
      swing_ankle: {phi_a_sw: -0.16098021714426702, dphi_a_sw: -0.06333216961064297, bias: 0.06877184704725958}
    init:
      upper_body: {phi_b: -0.20573236800731745, dphi_b: 0.14471468409890112, bias: -0.3141821843668947}
      inter_leg: {phi_il: 0.33448266711222907, dphi_il: 0.37269992650957734, bias: 0.6285192238813249}
      stance_knee: {phi_k_st: 0.1613588877043237, dphi_k_st: -0.05686747191942215, bias: -0.21879268999453505}
      swing_knee: {phi_k_sw: -0.20896679430191326, dphi_k_sw: 0.2749318399849531, bias: -0.52303859052112}
      stance_ankle: {phi_a_st: 0.2978725609940466, dphi_a_st: 0.40758684722012534, bias: -0.1336889505837996}
      swing_ankle: {phi_a_sw: -0.5419254630942871, dphi_a_sw: -0.06732120939978943, bias: 0.019883056789428845}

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
    t_init: 0.23652228617793436
    learning_rates: {upper_body: 0.18577685370508737, inter_leg: 0.08107443628538225, stance_knee: 0.17640424676863434, swing_knee: 0.05925377105431749, stance_ankle: 0.033627160403970416, swing_ankle: 0.1274776167645348}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2042056162108903, dphi_b: 0.9448733105987737, bias: 0.6243761908426921}
      inter_leg: {phi_il: -1.9540648520800779, dphi_il: -1.0577020160696773, bias: 1.0359613653952446}
      stance_knee: {phi_k_st: -2.6641079688327904, dphi_k_st: -2.212209589575998, bias: 2.7439148296013145}
      swing_knee: {phi_k_sw: -0.13219970759291824, dphi_k_sw: -0.17292105988534004, bias: 0.15984091734506528}
      stance_ankle: {phi_a_st: -2.4780583859729894, dphi_a_st: -0.03310922354522344, bias: -0.41623305777237996}
      swing_ankle: {phi_a_sw: -0.16447089501198012, dphi_a_sw: -0.11428757635854478, bias: 0.07316722760170097}
    init:
      upper_body: {phi_b: -0.22091992048702544, dphi_b: 0.13940656949434646, bias: -0.2862588273860395}
      inter_leg: {phi_il: 0.353221449787343, dphi_il: 0.3744789331930687, bias: 0.682443648641131}
      stance_knee: {phi_k_st: 0.1622954430922163, dphi_k_st: -0.09518637550815488, bias: -0.19844352014593492}
      swing_knee: {phi_k_sw: -0.1953441398213894, dphi_k_sw: 0.23655158631173334, bias: -0.5198534763018475}
      stance_ankle: {phi_a_st: 0.4310734639735742, dphi_a_st: 0.45519459723063416, bias: -0.1686652915268535}
      swing_ankle: {phi_a_sw: -0.5024539373727283, dphi_a_sw: -0.03080479033746402, bias: 0.11353475416076225}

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
    t_init: 0.2504318147406965
    learning_rates: {upper_body: 0.023413526993087977, inter_leg: 0.033276419382423116, stance_knee: 0.306744185034004, swing_knee: 0.2549004959814483, stance_ankle: 0.019256461643038902, swing_ankle: 0.10889037009450073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.1886054446714687, dphi_b: 0.9402421690691309, bias: 0.6240950775364661}
      inter_leg: {phi_il: -1.971988855565409, dphi_il: -1.103555301246755, bias: 1.0835548437242044}
      stance_knee: {phi_k_st: -2.651903167593011, dphi_k_st: -2.2159878700038287, bias: 2.7222841724736617}
      swing_knee: {phi_k_sw: -0.17309934467179933, dphi_k_sw: -0.19337687812694654, bias: 0.17015569165513922}
      stance_ankle: {phi_a_st: -2.6931457481297407, dphi_a_st: 0.0009036037901445102, bias: -0.40880689220648153}
      swing_ankle: {phi_a_sw: -0.15040107657896123, dphi_a_sw: -0.07171980420912975, bias: 0.06847296503732575}
    init:
      upper_body: {phi_b: -0.2370865689377799, dphi_b: 0.13639300552341455, bias: -0.28909260133927833}
      inter_leg: {phi_il: 0.3957745557341248, dphi_il: 0.4223158136469979, bias: 0.709599559593917}
      stance_knee: {phi_k_st: 0.24470304564070688, dphi_k_st: -0.08644192173863283, bias: -0.2602621437244561}
      swing_knee: {phi_k_sw: -0.23003433716612748, dphi_k_sw: 0.2987528208895199, bias: -0.5747638320587884}
      stance_ankle: {phi_a_st: 0.2611616254041679, dphi_a_st: 0.4495818933897679, bias: -0.18631653899276718}
      swing_ankle: {phi_a_sw: -0.4968149347157472, dphi_a_sw: -0.10575107385847361, bias: 0.02011670973809368}

