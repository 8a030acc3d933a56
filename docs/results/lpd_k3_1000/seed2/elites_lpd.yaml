# tournament candidates: the best of each of the stage's last generations
- generation: 950
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.878510752974548
    learning_rates: {upper_body: 0.06743308948838404, inter_leg: 0.31453997393137645, stance_knee: 0.2185898723605818, swing_knee: 0.16492359917058244, stance_ankle: 0.06142556334251019, swing_ankle: 0.3384985301919649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2951501249091244, dphi_b: 2.2748837987008073, bias: 0.846473981291704}
      inter_leg: {phi_il: -1.9304165386513699, dphi_il: -0.6625948167025058, bias: 1.0765214464539705}
      stance_knee: {phi_k_st: -2.435742568476112, dphi_k_st: -2.338250188908186, bias: 2.527884934355278}
      swing_knee: {phi_k_sw: -0.03977545023479021, dphi_k_sw: -0.22790626065807096, bias: 0.0862554117181467}
      stance_ankle: {phi_a_st: -2.9871645211059805, dphi_a_st: -0.06220507808757922, bias: -0.4897550300974447}
      swing_ankle: {phi_a_sw: -0.13865910574504725, dphi_a_sw: -0.0980759040562941, bias: 0.061394361153310234}
    init:
      upper_body: {phi_b: -0.09267218583343535, dphi_b: 0.18158221710489833, bias: 0.07401337583543306}
      inter_leg: {phi_il: 0.15128792071942054, dphi_il: -0.40117629190375476, bias: 0.2262512340574534}
      stance_knee: {phi_k_st: -0.19300843176008672, dphi_k_st: 0.6620943290940622, bias: 0.5426218307829013}
      swing_knee: {phi_k_sw: -0.07031186314198966, dphi_k_sw: 0.5152843622346306, bias: 0.13225283328615292}
      stance_ankle: {phi_a_st: -0.13233998959922796, dphi_a_st: -0.3404623742118857, bias: 0.6278232529848359}
      swing_ankle: {phi_a_sw: -0.6027606053828067, dphi_a_sw: -0.30827863897942764, bias: 0.025817606799575097}

- generation: 951
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.825165546933715
    learning_rates: {upper_body: 0.18719759683267706, inter_leg: 0.20623734399573523, stance_knee: 0.1447363597901258, swing_knee: 0.031372045313054715, stance_ankle: 0.04091962941913357, swing_ankle: 0.3447512392692922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.287716997861078, dphi_b: 2.253226596704135, bias: 0.8456412245531713}
      inter_leg: {phi_il: -2.067075995151173, dphi_il: -0.6677388602411947, bias: 1.0254646591046654}
      stance_knee: {phi_k_st: -2.4965884111590935, dphi_k_st: -2.4113998788447764, bias: 2.538676858581217}
      swing_knee: {phi_k_sw: -0.10663945267263404, dphi_k_sw: -0.2939806363132615, bias: 0.10403321181973371}
      stance_ankle: {phi_a_st: -2.988067287069513, dphi_a_st: -0.018452887208304306, bias: -0.5665542748753486}
      swing_ankle: {phi_a_sw: -0.18726073476237617, dphi_a_sw: -0.043675266149704836, bias: 0.060257399127047244}
    init:
      upper_body: {phi_b: -0.10428428671640724, dphi_b: 0.24483651313759214, bias: 0.06841619832174342}
      inter_leg: {phi_il: 0.15056675987194576, dphi_il: -0.3926213357000704, bias: 0.08984850248687164}
      stance_knee: {phi_k_st: -0.170997922604526, dphi_k_st: 0.6531099807021153, bias: 0.5526126995008913}
      swing_knee: {phi_k_sw: 0.05854862755101865, dphi_k_sw: 0.5795555755581253, bias: 0.1325840979704499}
      stance_ankle: {phi_a_st: -0.13076416737939295, dphi_a_st: -0.3343141635506075, bias: 0.6721018585352746}
      swing_ankle: {phi_a_sw: -0.5805279009049277, dphi_a_sw: -0.27963742132687297, bias: 0.019259718628926618}

- generation: 952
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9247729097249493
    learning_rates: {upper_body: 0.42334122656469625, inter_leg: 0.0037776415090978455, stance_knee: 0.09829856017767102, swing_knee: 0.10841492036853369, stance_ankle: 0.10378729077723625, swing_ankle: 0.3539796416725242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2925541729118546, dphi_b: 2.2589622779668277, bias: 0.8852176862295886}
      inter_leg: {phi_il: -2.0175585696047893, dphi_il: -0.6471156958519501, bias: 1.076747768876397}
      stance_knee: {phi_k_st: -2.4446583060047686, dphi_k_st: -2.4660124715807568, bias: 2.5362173443998266}
      swing_knee: {phi_k_sw: -0.04002306816247007, dphi_k_sw: -0.2733223614347228, bias: 0.08726073411340829}
      stance_ankle: {phi_a_st: -2.988108686798524, dphi_a_st: -0.06411226576024942, bias: -0.5614595436017116}
      swing_ankle: {phi_a_sw: -0.12471405831540747, dphi_a_sw: -0.06273127845187482, bias: 0.05569995180953297}
    init:
      upper_body: {phi_b: -0.06749683897389823, dphi_b: 0.1820111974809737, bias: 0.07186046362323426}
      inter_leg: {phi_il: 0.20586097029546582, dphi_il: -0.36140074337692757, bias: 0.22652523211460596}
      stance_knee: {phi_k_st: -0.1944040884220473, dphi_k_st: 0.6008602997855966, bias: 0.5399318680157054}
      swing_knee: {phi_k_sw: -0.07230168255827607, dphi_k_sw: 0.5054427720489925, bias: 0.11243476449038738}
      stance_ankle: {phi_a_st: -0.12684492353836055, dphi_a_st: -0.35012012134179865, bias: 0.6619607147269847}
      swing_ankle: {phi_a_sw: -0.603900723507989, dphi_a_sw: -0.2875363717775261, bias: 0.033758465765038874}

- generation: 953
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9172373062587225
    learning_rates: {upper_body: 0.31331103944889327, inter_leg: 0.08957219704901032, stance_knee: 0.04260123761739479, swing_knee: 0.20848281643272634, stance_ankle: 0.15550008532646548, swing_ankle: 0.150771602900644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2996596869990558, dphi_b: 2.2394573254131735, bias: 0.8311216133289558}
      inter_leg: {phi_il: -2.0495314508936575, dphi_il: -0.6686551109505026, bias: 1.0827678167217445}
      stance_knee: {phi_k_st: -2.487724241679902, dphi_k_st: -2.4389951856486976, bias: 2.5260874080925055}
      swing_knee: {phi_k_sw: -0.04215345855668964, dphi_k_sw: -0.22653975980369495, bias: 0.08536256607933308}
      stance_ankle: {phi_a_st: -2.9366585849646056, dphi_a_st: -0.08188880462937455, bias: -0.5327524748690722}
      swing_ankle: {phi_a_sw: -0.1490144270565581, dphi_a_sw: -0.10101654436782768, bias: 0.04765944758742199}
    init:
      upper_body: {phi_b: -0.07043197869106217, dphi_b: 0.24773152360915304, bias: 0.06598028024355802}
      inter_leg: {phi_il: 0.12526850589680638, dphi_il: -0.4065230782546404, bias: 0.20816955813633203}
      stance_knee: {phi_k_st: -0.16216384431630193, dphi_k_st: 0.6393693789795398, bias: 0.537554341993123}
      swing_knee: {phi_k_sw: -0.06280218982976947, dphi_k_sw: 0.4976790336514383, bias: 0.11186181050060291}
      stance_ankle: {phi_a_st: -0.09671490407438822, dphi_a_st: -0.30889596611831605, bias: 0.6300309359372063}
      swing_ankle: {phi_a_sw: -0.5907994381598661, dphi_a_sw: -0.21779151435920843, bias: 0.02514884695503443}

- generation: 954
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9111924509626113
    learning_rates: {upper_body: 0.3533659338387194, inter_leg: 0.12531149461131968, stance_knee: 0.06612551505548776, swing_knee: 0.23672609946734965, stance_ankle: 0.15219159130339432, swing_ankle: 0.15754916435256383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3047537042398687, dphi_b: 2.27761026889066, bias: 0.8089865169295178}
      inter_leg: {phi_il: -2.0477389566799755, dphi_il: -0.6616101244417681, bias: 1.0754259567316233}
      stance_knee: {phi_k_st: -2.4924470216865293, dphi_k_st: -2.43806417097411, bias: 2.525064038863953}
      swing_knee: {phi_k_sw: -0.06061443021011188, dphi_k_sw: -0.23152435601474536, bias: 0.07100840904029275}
      stance_ankle: {phi_a_st: -2.940552129192514, dphi_a_st: -0.08886033237081892, bias: -0.5374411392248186}
      swing_ankle: {phi_a_sw: -0.1387073397466705, dphi_a_sw: -0.093775690356591, bias: 0.05286645069745504}
    init:
      upper_body: {phi_b: -0.06345512519923305, dphi_b: 0.2613842396367498, bias: 0.08760314289103267}
      inter_leg: {phi_il: 0.12351101495914484, dphi_il: -0.40490841355223495, bias: 0.20730167718693088}
      stance_knee: {phi_k_st: -0.16088383067359152, dphi_k_st: 0.6413821511526909, bias: 0.5327711507012114}
      swing_knee: {phi_k_sw: -0.07883597648961282, dphi_k_sw: 0.4885532656294648, bias: 0.10315384506736602}
      stance_ankle: {phi_a_st: -0.09750473693741832, dphi_a_st: -0.3078650380063259, bias: 0.6311355692428251}
      swing_ankle: {phi_a_sw: -0.5874746982650098, dphi_a_sw: -0.20686650759078956, bias: 0.020380808166305414}

- generation: 955
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8850631527408572
    learning_rates: {upper_body: 0.4426340346255535, inter_leg: 0.31590856911316134, stance_knee: 0.11656732843578091, swing_knee: 0.2724095096129352, stance_ankle: 0.28171018806912673, swing_ankle: 0.0843804528192307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.28205394507663, dphi_b: 2.1249026246907072, bias: 0.8490558928391898}
      inter_leg: {phi_il: -2.0732367298293353, dphi_il: -0.6091809892819678, bias: 1.0751674011974905}
      stance_knee: {phi_k_st: -2.418959525506814, dphi_k_st: -2.3650879271286653, bias: 2.5197346383905868}
      swing_knee: {phi_k_sw: -0.04469188008143856, dphi_k_sw: -0.2648150939725895, bias: 0.09396339331637477}
      stance_ankle: {phi_a_st: -3.0068292623141835, dphi_a_st: -0.05581715045165561, bias: -0.5322393699569742}
      swing_ankle: {phi_a_sw: -0.15926350602722958, dphi_a_sw: -0.10305793107112189, bias: 0.04608171803570121}
    init:
      upper_body: {phi_b: -0.15605841433387146, dphi_b: 0.2982672393028786, bias: 0.05501165375005148}
      inter_leg: {phi_il: 0.08158119113120495, dphi_il: -0.3444754571516544, bias: 0.20195192734096815}
      stance_knee: {phi_k_st: -0.21553259630665425, dphi_k_st: 0.6282724797537448, bias: 0.5528281547945693}
      swing_knee: {phi_k_sw: -0.1241738741710901, dphi_k_sw: 0.5509146722618724, bias: 0.12470075591684887}
      stance_ankle: {phi_a_st: -0.10758335012425757, dphi_a_st: -0.34273197561958224, bias: 0.7052971082599718}
      swing_ankle: {phi_a_sw: -0.5725317370103061, dphi_a_sw: -0.24379129185959128, bias: 0.03241131208163914}

- generation: 956
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.885872583038983
    learning_rates: {upper_body: 0.4504222230477738, inter_leg: 0.005738485620849849, stance_knee: 0.13911732689497097, swing_knee: 0.15887356363678173, stance_ankle: 0.11006465576082156, swing_ankle: 0.05714151908936237}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2744192316747072, dphi_b: 2.144168073671849, bias: 0.8716442815798349}
      inter_leg: {phi_il: -2.0114576927551022, dphi_il: -0.644798789186764, bias: 1.0561512525117622}
      stance_knee: {phi_k_st: -2.4692829184271585, dphi_k_st: -2.4141351616795252, bias: 2.5659018686958515}
      swing_knee: {phi_k_sw: -0.041381521393754374, dphi_k_sw: -0.2408626609235376, bias: 0.08614090253058132}
      stance_ankle: {phi_a_st: -2.9386827306360623, dphi_a_st: -0.10433122159552993, bias: -0.5331394484687676}
      swing_ankle: {phi_a_sw: -0.15651271578327985, dphi_a_sw: -0.05007764017018722, bias: 0.0527916496346378}
    init:
      upper_body: {phi_b: -0.027647588055944194, dphi_b: 0.25829078615610057, bias: 0.05432891919092703}
      inter_leg: {phi_il: 0.20458910176578166, dphi_il: -0.3568010380417879, bias: 0.16353192992433851}
      stance_knee: {phi_k_st: -0.21290156721697978, dphi_k_st: 0.6833418534742554, bias: 0.5478307153130406}
      swing_knee: {phi_k_sw: -0.07606993858810115, dphi_k_sw: 0.46890379225926604, bias: 0.12173200609824612}
      stance_ankle: {phi_a_st: -0.1724410994236692, dphi_a_st: -0.27248595963524114, bias: 0.6937329498466419}
      swing_ankle: {phi_a_sw: -0.5732701487015892, dphi_a_sw: -0.28119385306942796, bias: 0.04463277233245838}

- generation: 957
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8162732328657462
    learning_rates: {upper_body: 0.012982679357703156, inter_leg: 0.2635328848486456, stance_knee: 0.024510904861233092, swing_knee: 0.07917494892727672, stance_ankle: 0.13998731779106297, swing_ankle: 0.33860108762669133}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2496299994764744, dphi_b: 2.3118785421107746, bias: 0.8302054531446392}
      inter_leg: {phi_il: -2.0066424019418525, dphi_il: -0.6432543827137478, bias: 1.0511751254358017}
      stance_knee: {phi_k_st: -2.4558471923381746, dphi_k_st: -2.4088552713737412, bias: 2.5263114950676875}
      swing_knee: {phi_k_sw: -0.047879146228866035, dphi_k_sw: -0.2652802618587631, bias: 0.0941913488220771}
      stance_ankle: {phi_a_st: -2.9522149111184914, dphi_a_st: -0.07142412687237047, bias: -0.5255715565310018}
      swing_ankle: {phi_a_sw: -0.14598114124084952, dphi_a_sw: -0.05351767945339239, bias: 0.05645572449151773}
    init:
      upper_body: {phi_b: -0.1322861808074976, dphi_b: 0.16135776338631924, bias: 0.0588885200946009}
      inter_leg: {phi_il: 0.22066982293288376, dphi_il: -0.3799791422091786, bias: 0.1423822875651452}
      stance_knee: {phi_k_st: -0.24746865679502789, dphi_k_st: 0.6648700135836086, bias: 0.5429822950463826}
      swing_knee: {phi_k_sw: 0.017667787089384764, dphi_k_sw: 0.5507398085716165, bias: 0.11925017774240432}
      stance_ankle: {phi_a_st: -0.16895817060512627, dphi_a_st: -0.36134312569572064, bias: 0.6230819902922301}
      swing_ankle: {phi_a_sw: -0.6196906331583928, dphi_a_sw: -0.2916376999982369, bias: 0.03202194706468665}

- generation: 958
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9315364913576016
    learning_rates: {upper_body: 0.48870928770792665, inter_leg: 0.13229318518884112, stance_knee: 0.039533943364356144, swing_knee: 0.06960002474298589, stance_ankle: 0.14650908933646706, swing_ankle: 0.15812884619585596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.293535825907888, dphi_b: 2.240887554204416, bias: 0.8638865887661951}
      inter_leg: {phi_il: -2.0050901382750124, dphi_il: -0.6825031259954005, bias: 1.080489333785149}
      stance_knee: {phi_k_st: -2.4825983638685223, dphi_k_st: -2.4665857799728483, bias: 2.5268174781716333}
      swing_knee: {phi_k_sw: -0.055665250448632346, dphi_k_sw: -0.27503599052667016, bias: 0.09596349818715064}
      stance_ankle: {phi_a_st: -2.9505431541047704, dphi_a_st: -0.07574380177225509, bias: -0.49926582663027297}
      swing_ankle: {phi_a_sw: -0.16727956194092394, dphi_a_sw: -0.06085460618213029, bias: 0.04178375739199456}
    init:
      upper_body: {phi_b: -0.13596432222513324, dphi_b: 0.1685428112994768, bias: 0.05185264947700581}
      inter_leg: {phi_il: 0.1375583057298164, dphi_il: -0.4196337148390887, bias: 0.21661656945509433}
      stance_knee: {phi_k_st: -0.1583115726333103, dphi_k_st: 0.6144630240322962, bias: 0.5302250102443694}
      swing_knee: {phi_k_sw: -0.06848146142053603, dphi_k_sw: 0.5071429039194231, bias: 0.14370011699791577}
      stance_ankle: {phi_a_st: -0.09023550969718255, dphi_a_st: -0.30425471451395475, bias: 0.5982088208780217}
      swing_ankle: {phi_a_sw: -0.5489071471239164, dphi_a_sw: -0.2759716918950495, bias: 0.02337209668460371}

- generation: 959
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8978924955359268
    learning_rates: {upper_body: 0.3253755550102165, inter_leg: 0.14075261081301466, stance_knee: 0.14867322943762865, swing_knee: 0.12512080345130694, stance_ankle: 0.16089651510051525, swing_ankle: 0.19264532670025022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2753324271707298, dphi_b: 2.311743723551065, bias: 0.866759341528903}
      inter_leg: {phi_il: -2.0296190065014232, dphi_il: -0.6666307159174973, bias: 1.0627743850532085}
      stance_knee: {phi_k_st: -2.491984904866106, dphi_k_st: -2.4227689333887636, bias: 2.5257016671869508}
      swing_knee: {phi_k_sw: -0.052643634730905144, dphi_k_sw: -0.2695897856069546, bias: 0.09665358992781631}
      stance_ankle: {phi_a_st: -3.007858840421671, dphi_a_st: -0.07162098841499909, bias: -0.5479531694447033}
      swing_ankle: {phi_a_sw: -0.1481799147854399, dphi_a_sw: -0.1051223341280646, bias: 0.03814141403833283}
    init:
      upper_body: {phi_b: -0.13907523885484696, dphi_b: 0.22133668499962014, bias: 0.024483823263952036}
      inter_leg: {phi_il: 0.21548233197973032, dphi_il: -0.3974394292977464, bias: 0.22122008347071664}
      stance_knee: {phi_k_st: -0.16855167915051691, dphi_k_st: 0.6595220786118889, bias: 0.533397967616939}
      swing_knee: {phi_k_sw: -0.08454664731678194, dphi_k_sw: 0.489826581982993, bias: 0.11825747471079638}
      stance_ankle: {phi_a_st: -0.15348170668711314, dphi_a_st: -0.3531014157477164, bias: 0.6954092976624489}
      swing_ankle: {phi_a_sw: -0.5961294842890752, dphi_a_sw: -0.25156035179579533, bias: 0.023354573721560436}

- generation: 960
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9581451582295959
    learning_rates: {upper_body: 0.5353623094561508, inter_leg: 0.21110097889711815, stance_knee: 0.08812650410758234, swing_knee: 0.15456065274750616, stance_ankle: 0.3887676160137814, swing_ankle: 0.30429998991726115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2949248147505246, dphi_b: 2.3173489058227994, bias: 0.8681030949629168}
      inter_leg: {phi_il: -2.0521059644803157, dphi_il: -0.6805803304894662, bias: 1.0623137022320988}
      stance_knee: {phi_k_st: -2.448848737667419, dphi_k_st: -2.4473744718091845, bias: 2.531091753913445}
      swing_knee: {phi_k_sw: -0.03720324596674872, dphi_k_sw: -0.26293093839595516, bias: 0.09562436424045835}
      stance_ankle: {phi_a_st: -3.0061862742647123, dphi_a_st: -0.07063218943896536, bias: -0.5564986260606287}
      swing_ankle: {phi_a_sw: -0.1466919492197996, dphi_a_sw: -0.0959099329690067, bias: 0.026482246426792595}
    init:
      upper_body: {phi_b: -0.07326122135598376, dphi_b: 0.14762959813612891, bias: 0.05744238045722744}
      inter_leg: {phi_il: 0.09316395574805796, dphi_il: -0.31629467696434016, bias: 0.12137162487704901}
      stance_knee: {phi_k_st: -0.24301789781051022, dphi_k_st: 0.6312947150665194, bias: 0.5707385323289039}
      swing_knee: {phi_k_sw: -0.036233351633047264, dphi_k_sw: 0.5478981418562576, bias: 0.1049221873126389}
      stance_ankle: {phi_a_st: -0.10959530687774888, dphi_a_st: -0.36341617149280653, bias: 0.6680936221632671}
      swing_ankle: {phi_a_sw: -0.55551151672786, dphi_a_sw: -0.27640487758114507, bias: 0.06487748435279499}

- generation: 961
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9936180150171681
    learning_rates: {upper_body: 0.5204047952203856, inter_leg: 0.22161985533528675, stance_knee: 0.07811571747507295, swing_knee: 0.2281012160292505, stance_ankle: 0.20275061882144865, swing_ankle: 0.22192921840257462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2865251244015383, dphi_b: 2.279676891612412, bias: 0.8999326826865357}
      inter_leg: {phi_il: -2.052057389840587, dphi_il: -0.7067225206519324, bias: 1.1056819637740343}
      stance_knee: {phi_k_st: -2.4909509186190792, dphi_k_st: -2.468427442422447, bias: 2.5319236394013767}
      swing_knee: {phi_k_sw: -0.06592941713521543, dphi_k_sw: -0.21703648698454348, bias: 0.0984021116586166}
      stance_ankle: {phi_a_st: -2.950541681745139, dphi_a_st: -0.06938590952532202, bias: -0.5723987918671793}
      swing_ankle: {phi_a_sw: -0.165754861235257, dphi_a_sw: -0.062272905065060585, bias: 0.05595782415426587}
    init:
      upper_body: {phi_b: -0.1368096400976532, dphi_b: 0.3076978605245759, bias: 0.07114113371696859}
      inter_leg: {phi_il: 0.16167855911592277, dphi_il: -0.443177535807518, bias: 0.11046897787744718}
      stance_knee: {phi_k_st: -0.16106201146789423, dphi_k_st: 0.6279375946959591, bias: 0.526512445540512}
      swing_knee: {phi_k_sw: -0.06509150196862333, dphi_k_sw: 0.4845687560085987, bias: 0.1262691380256473}
      stance_ankle: {phi_a_st: -0.08996969349541958, dphi_a_st: -0.3156426512731486, bias: 0.6032445463651178}
      swing_ankle: {phi_a_sw: -0.5846155835583199, dphi_a_sw: -0.2323757272768971, bias: 0.0285739840053233}

- generation: 962
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0981575381980786
    learning_rates: {upper_body: 0.2853413272641162, inter_leg: 0.31765777616749186, stance_knee: 0.08707459242673479, swing_knee: 0.2177938194134595, stance_ankle: 0.2010628445853586, swing_ankle: 0.17150396207798208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.304445915915744, dphi_b: 2.279367369716448, bias: 0.8785884322652138}
      inter_leg: {phi_il: -2.041947810445142, dphi_il: -0.6641145675310844, bias: 1.0925667869258364}
      stance_knee: {phi_k_st: -2.449817246959231, dphi_k_st: -2.4768590171816074, bias: 2.521736733710546}
      swing_knee: {phi_k_sw: -0.0746050184010924, dphi_k_sw: -0.21513863172949726, bias: 0.09098239217709754}
      stance_ankle: {phi_a_st: -2.9910898531104926, dphi_a_st: -0.04553753078336186, bias: -0.541994058587288}
      swing_ankle: {phi_a_sw: -0.1445175915558587, dphi_a_sw: -0.1025546299433072, bias: 0.031816852543961174}
    init:
      upper_body: {phi_b: -0.10860686252388582, dphi_b: 0.2823061858712476, bias: 0.08262326327991698}
      inter_leg: {phi_il: 0.11145240840642898, dphi_il: -0.3376986306026635, bias: 0.15549184546199124}
      stance_knee: {phi_k_st: -0.2139147773634903, dphi_k_st: 0.6211926993801579, bias: 0.5790462146842842}
      swing_knee: {phi_k_sw: -0.05644746218024424, dphi_k_sw: 0.5294886515181141, bias: 0.1085182027549552}
      stance_ankle: {phi_a_st: -0.14609079258822744, dphi_a_st: -0.3081836841685389, bias: 0.698399374291005}
      swing_ankle: {phi_a_sw: -0.5428973739327568, dphi_a_sw: -0.22191303508539562, bias: 0.07091004707530081}

- generation: 963
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0543912527214594
    learning_rates: {upper_body: 0.2330386262393002, inter_leg: 0.31158377722475794, stance_knee: 0.1623703172965136, swing_knee: 0.15820242798648376, stance_ankle: 0.18770213673325414, swing_ankle: 0.05186337284853416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3162984866380303, dphi_b: 2.286001824144306, bias: 0.8814459191735234}
      inter_leg: {phi_il: -2.0454915100169218, dphi_il: -0.6753292011173829, bias: 1.0627867812179033}
      stance_knee: {phi_k_st: -2.448611814343346, dphi_k_st: -2.4762904777258283, bias: 2.5150992504210343}
      swing_knee: {phi_k_sw: -0.01608798196394936, dphi_k_sw: -0.2121196786102844, bias: 0.09526649105208589}
      stance_ankle: {phi_a_st: -2.9372842429487624, dphi_a_st: -0.04974499798959113, bias: -0.5553426603916641}
      swing_ankle: {phi_a_sw: -0.14884684328276654, dphi_a_sw: -0.084450197502515, bias: 0.04158378454540337}
    init:
      upper_body: {phi_b: -0.11179662564713802, dphi_b: 0.18120935809416291, bias: 0.10183043651457109}
      inter_leg: {phi_il: 0.1034874408884463, dphi_il: -0.3478147829596179, bias: 0.22975435102531427}
      stance_knee: {phi_k_st: -0.2048289202385324, dphi_k_st: 0.617192129570913, bias: 0.5262632966654595}
      swing_knee: {phi_k_sw: -0.05938909293104375, dphi_k_sw: 0.5230641775075763, bias: 0.11529013572739288}
      stance_ankle: {phi_a_st: -0.11693172274806171, dphi_a_st: -0.29511275057938685, bias: 0.7065152276242962}
      swing_ankle: {phi_a_sw: -0.5910655985549468, dphi_a_sw: -0.22879548753114348, bias: -0.0033073007886329437}

- generation: 964
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.985465305476543
    learning_rates: {upper_body: 0.22675817152043393, inter_leg: 0.163635560934549, stance_knee: 0.042012754434077815, swing_knee: 0.04457591303162285, stance_ankle: 0.00910484917364178, swing_ankle: 0.015294326077143167}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2582226346764316, dphi_b: 2.254831994859124, bias: 0.8419752296727904}
      inter_leg: {phi_il: -2.055172427511146, dphi_il: -0.6805797253925338, bias: 1.0819161835769138}
      stance_knee: {phi_k_st: -2.445356812824513, dphi_k_st: -2.468263190342463, bias: 2.5298794597784724}
      swing_knee: {phi_k_sw: -0.05768921127138812, dphi_k_sw: -0.2146142808248305, bias: 0.090128601185951}
      stance_ankle: {phi_a_st: -2.9937194229916604, dphi_a_st: -0.12864223477415807, bias: -0.5657453980803203}
      swing_ankle: {phi_a_sw: -0.12824847981515197, dphi_a_sw: -0.11004794663059665, bias: 0.034393584114615815}
    init:
      upper_body: {phi_b: -0.09020638114736212, dphi_b: 0.2841394228787464, bias: 0.039658489292775566}
      inter_leg: {phi_il: 0.15000185287352133, dphi_il: -0.3934252502822875, bias: 0.22286501377168505}
      stance_knee: {phi_k_st: -0.22582941899280173, dphi_k_st: 0.624468659244995, bias: 0.5310585570717886}
      swing_knee: {phi_k_sw: -0.06936210073248897, dphi_k_sw: 0.4814818645154537, bias: 0.10848795895879054}
      stance_ankle: {phi_a_st: -0.11824131398870472, dphi_a_st: -0.3201922862270589, bias: 0.6049636902977192}
      swing_ankle: {phi_a_sw: -0.5958857517769457, dphi_a_sw: -0.25713418043372915, bias: 0.05672552523901915}

- generation: 965
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9707886731974267
    learning_rates: {upper_body: 0.2916560826191953, inter_leg: 0.06127900965368342, stance_knee: 0.005961784866474751, swing_knee: 0.05960204221377033, stance_ankle: 0.08049189235354448, swing_ankle: 0.05630110423411218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2798412611942387, dphi_b: 2.3484744904007675, bias: 0.8965319604171491}
      inter_leg: {phi_il: -2.019231196216844, dphi_il: -0.6774120889701802, bias: 1.086322559448466}
      stance_knee: {phi_k_st: -2.5055332451811174, dphi_k_st: -2.455454050298257, bias: 2.5347734336457255}
      swing_knee: {phi_k_sw: -0.02213980165764646, dphi_k_sw: -0.25193022924544817, bias: 0.08948686824746067}
      stance_ankle: {phi_a_st: -2.939698099994664, dphi_a_st: -0.06047171870315957, bias: -0.565690134279251}
      swing_ankle: {phi_a_sw: -0.12449092253229986, dphi_a_sw: -0.09526912961074623, bias: 0.0471987288000217}
    init:
      upper_body: {phi_b: -0.09292366063276296, dphi_b: 0.24826705856482162, bias: 0.10301633689201499}
      inter_leg: {phi_il: 0.1348282090434038, dphi_il: -0.3787521352164246, bias: 0.22228874174668806}
      stance_knee: {phi_k_st: -0.16657835778729227, dphi_k_st: 0.6074375398172959, bias: 0.5381622162319115}
      swing_knee: {phi_k_sw: -0.07874316539365596, dphi_k_sw: 0.5126300006867742, bias: 0.10521386988295679}
      stance_ankle: {phi_a_st: -0.08256955511276781, dphi_a_st: -0.35101295033945984, bias: 0.7108730024499955}
      swing_ankle: {phi_a_sw: -0.608932165064334, dphi_a_sw: -0.2223867143300462, bias: 0.06245447699880369}

- generation: 966
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9103845326885859
    learning_rates: {upper_body: 0.42775538859192186, inter_leg: 0.3982994922152133, stance_knee: 0.015790843523378947, swing_knee: 0.19431293839110436, stance_ankle: 0.1799996207176733, swing_ankle: 0.0572170275210699}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3042932556473676, dphi_b: 2.3215340961676953, bias: 0.9040434198781098}
      inter_leg: {phi_il: -2.0364485596743025, dphi_il: -0.7234636640088562, bias: 1.1139179374316668}
      stance_knee: {phi_k_st: -2.4441056287607696, dphi_k_st: -2.4803849602248156, bias: 2.51850425973965}
      swing_knee: {phi_k_sw: -0.061644504099878664, dphi_k_sw: -0.2758770919660891, bias: 0.09128549744322235}
      stance_ankle: {phi_a_st: -2.920044723508608, dphi_a_st: -0.040332930212485234, bias: -0.5291464801897137}
      swing_ankle: {phi_a_sw: -0.12289890520994876, dphi_a_sw: -0.11486512171007861, bias: 0.03952790066505467}
    init:
      upper_body: {phi_b: -0.06638244210703724, dphi_b: 0.14880321076548936, bias: 0.11064596550407832}
      inter_leg: {phi_il: 0.11572735434123436, dphi_il: -0.3971287571635631, bias: 0.17059221841303038}
      stance_knee: {phi_k_st: -0.2034733868508899, dphi_k_st: 0.5967406694774385, bias: 0.5119311832084454}
      swing_knee: {phi_k_sw: -0.058900330313439594, dphi_k_sw: 0.5023363726317149, bias: 0.11273967260309017}
      stance_ankle: {phi_a_st: -0.10299675767658306, dphi_a_st: -0.3109522964482935, bias: 0.7110853882840044}
      swing_ankle: {phi_a_sw: -0.5729974687055323, dphi_a_sw: -0.2529770401392608, bias: -0.005740984712626099}

- generation: 967
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9330216025092934
    learning_rates: {upper_body: 0.26140123482755856, inter_leg: 0.2410336719346867, stance_knee: 0.01795489562862017, swing_knee: 0.21080256227829922, stance_ankle: 0.06255278227921064, swing_ankle: 0.009351312970811662}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2631385438543103, dphi_b: 2.2560091593516955, bias: 0.8845881861012427}
      inter_leg: {phi_il: -2.0290640158197086, dphi_il: -0.6631821841784641, bias: 1.090219546588327}
      stance_knee: {phi_k_st: -2.452688145677348, dphi_k_st: -2.4669351221839855, bias: 2.5144292386737184}
      swing_knee: {phi_k_sw: -0.02023552663796741, dphi_k_sw: -0.22932429022819661, bias: 0.10725924180170109}
      stance_ankle: {phi_a_st: -2.934169920049308, dphi_a_st: -0.06188902793547402, bias: -0.5447855781754214}
      swing_ankle: {phi_a_sw: -0.15465447562214502, dphi_a_sw: -0.05463249034997083, bias: 0.04337643364257098}
    init:
      upper_body: {phi_b: -0.06802078543789386, dphi_b: 0.28759048140984345, bias: 0.0771487508105537}
      inter_leg: {phi_il: 0.13599619189782133, dphi_il: -0.40244940889416286, bias: 0.16373243029292478}
      stance_knee: {phi_k_st: -0.2168670106236086, dphi_k_st: 0.6304594497213923, bias: 0.5240542694747167}
      swing_knee: {phi_k_sw: -0.07803223690338551, dphi_k_sw: 0.5263275395259347, bias: 0.08328963920269422}
      stance_ankle: {phi_a_st: -0.11785613251709917, dphi_a_st: -0.3523944789690885, bias: 0.7152166653853652}
      swing_ankle: {phi_a_sw: -0.596916222290329, dphi_a_sw: -0.26466757052628, bias: 0.010590074278154714}

- generation: 968
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9330216025092934
    learning_rates: {upper_body: 0.26140123482755856, inter_leg: 0.2410336719346867, stance_knee: 0.01795489562862017, swing_knee: 0.21080256227829922, stance_ankle: 0.06255278227921064, swing_ankle: 0.009351312970811662}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2631385438543103, dphi_b: 2.2560091593516955, bias: 0.8845881861012427}
      inter_leg: {phi_il: -2.0290640158197086, dphi_il: -0.6631821841784641, bias: 1.090219546588327}
      stance_knee: {phi_k_st: -2.452688145677348, dphi_k_st: -2.4669351221839855, bias: 2.5144292386737184}
      swing_knee: {phi_k_sw: -0.02023552663796741, dphi_k_sw: -0.22932429022819661, bias: 0.10725924180170109}
      stance_ankle: {phi_a_st: -2.934169920049308, dphi_a_st: -0.06188902793547402, bias: -0.5447855781754214}
      swing_ankle: {phi_a_sw: -0.15465447562214502, dphi_a_sw: -0.05463249034997083, bias: 0.04337643364257098}
    init:
      upper_body: {phi_b: -0.06802078543789386, dphi_b: 0.28759048140984345, bias: 0.0771487508105537}
      inter_leg: {phi_il: 0.13599619189782133, dphi_il: -0.40244940889416286, bias: 0.16373243029292478}
      stance_knee: {phi_k_st: -0.2168670106236086, dphi_k_st: 0.6304594497213923, bias: 0.5240542694747167}
      swing_knee: {phi_k_sw: -0.07803223690338551, dphi_k_sw: 0.5263275395259347, bias: 0.08328963920269422}
      stance_ankle: {phi_a_st: -0.11785613251709917, dphi_a_st: -0.3523944789690885, bias: 0.7152166653853652}
      swing_ankle: {phi_a_sw: -0.596916222290329, dphi_a_sw: -0.26466757052628, bias: 0.010590074278154714}

- generation: 969
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8093353834699833
    learning_rates: {upper_body: 0.26064157807102467, inter_leg: 0.3807808371531353, stance_knee: 0.026372088589780476, swing_knee: 0.2471933089109528, stance_ankle: 0.2085953082146911, swing_ankle: 0.12060925047403372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.339361336335568, dphi_b: 2.3452582072387096, bias: 0.8972483138433013}
      inter_leg: {phi_il: -2.0630391220920044, dphi_il: -0.7392388457756527, bias: 1.098452248820704}
      stance_knee: {phi_k_st: -2.4702402751319905, dphi_k_st: -2.4836514473151112, bias: 2.519598486270877}
      swing_knee: {phi_k_sw: -0.06990780118907754, dphi_k_sw: -0.27611438452869286, bias: 0.08285624956175816}
      stance_ankle: {phi_a_st: -2.894678492664848, dphi_a_st: -0.030375707677840445, bias: -0.5403962182690137}
      swing_ankle: {phi_a_sw: -0.16166275466255556, dphi_a_sw: -0.1154902690522273, bias: 0.0424445469222721}
    init:
      upper_body: {phi_b: -0.04423747333309254, dphi_b: 0.1329927606887509, bias: 0.1209035309168107}
      inter_leg: {phi_il: 0.10786102395434835, dphi_il: -0.4118130251884983, bias: 0.16573188379386805}
      stance_knee: {phi_k_st: -0.12972269711100015, dphi_k_st: 0.5962053027760981, bias: 0.5108921008844415}
      swing_knee: {phi_k_sw: -0.07931169537838606, dphi_k_sw: 0.4764547209750706, bias: 0.1498874104992896}
      stance_ankle: {phi_a_st: -0.10063216025037823, dphi_a_st: -0.3135013107830188, bias: 0.6975930566321491}
      swing_ankle: {phi_a_sw: -0.5787326269865263, dphi_a_sw: -0.25025072017533606, bias: 0.055968456554053476}

- generation: 970
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8039303542196039
    learning_rates: {upper_body: 0.18615723232967785, inter_leg: 0.34450785028238334, stance_knee: 0.009895500904229106, swing_knee: 0.24271868589607337, stance_ankle: 0.24051978536952162, swing_ankle: 0.10783108324542279}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3159520016246362, dphi_b: 2.306163792560091, bias: 0.8922171317451354}
      inter_leg: {phi_il: -2.02537316377549, dphi_il: -0.7453654479902636, bias: 1.1084274735679076}
      stance_knee: {phi_k_st: -2.450758886113301, dphi_k_st: -2.484232933814204, bias: 2.5197944326822936}
      swing_knee: {phi_k_sw: -0.07505578261879095, dphi_k_sw: -0.2715171543103692, bias: 0.07509671808162907}
      stance_ankle: {phi_a_st: -2.90976256973202, dphi_a_st: -0.057749931064544895, bias: -0.5172809260331795}
      swing_ankle: {phi_a_sw: -0.15378018173679772, dphi_a_sw: -0.11126668755461365, bias: 0.048056778745129196}
    init:
      upper_body: {phi_b: 0.03808453782688892, dphi_b: 0.1462006312500196, bias: 0.11669277836226817}
      inter_leg: {phi_il: 0.14736344825739897, dphi_il: -0.41121182792856403, bias: 0.22308171301706173}
      stance_knee: {phi_k_st: -0.21871397804233592, dphi_k_st: 0.5968459842070697, bias: 0.5103665338051316}
      swing_knee: {phi_k_sw: -0.07519649446517182, dphi_k_sw: 0.49104264966130867, bias: 0.14512154087000773}
      stance_ankle: {phi_a_st: -0.08525508361502926, dphi_a_st: -0.3527181734681379, bias: 0.6929129261090691}
      swing_ankle: {phi_a_sw: -0.5772368963111383, dphi_a_sw: -0.24659879449084882, bias: 0.0730158952020594}

- generation: 971
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9252306833911501
    learning_rates: {upper_body: 0.24073056016932567, inter_leg: 0.24164787853760336, stance_knee: 0.025860924469420142, swing_knee: 0.35478483115888515, stance_ankle: 0.04178863059648066, swing_ankle: 0.0011747157201139318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.307535101040341, dphi_b: 2.3160450175915033, bias: 0.8775650870921622}
      inter_leg: {phi_il: -2.038049172338253, dphi_il: -0.7226456250569423, bias: 1.0749302735637392}
      stance_knee: {phi_k_st: -2.4663496158320215, dphi_k_st: -2.47990215344235, bias: 2.516447851500465}
      swing_knee: {phi_k_sw: -0.07407662781326069, dphi_k_sw: -0.27519154854872585, bias: 0.09256398967767858}
      stance_ankle: {phi_a_st: -2.9345625526325323, dphi_a_st: -0.04199314838750236, bias: -0.5393255333649264}
      swing_ankle: {phi_a_sw: -0.14753051622479119, dphi_a_sw: -0.06485041171222243, bias: 0.04748144391471137}
    init:
      upper_body: {phi_b: -0.057286949563048514, dphi_b: 0.25272352165309137, bias: 0.06881481536304089}
      inter_leg: {phi_il: 0.13197192395636062, dphi_il: -0.3887001486376448, bias: 0.2179946437247076}
      stance_knee: {phi_k_st: -0.13437392033581425, dphi_k_st: 0.5992759291958906, bias: 0.5256351584580883}
      swing_knee: {phi_k_sw: -0.08789833507844136, dphi_k_sw: 0.48762536423381214, bias: 0.1408268369775015}
      stance_ankle: {phi_a_st: -0.11982008802062041, dphi_a_st: -0.31061577182618344, bias: 0.7178366439693177}
      swing_ankle: {phi_a_sw: -0.5750994188075319, dphi_a_sw: -0.2713034557315054, bias: 0.05333079442839867}

- generation: 972
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9999760443812139
    learning_rates: {upper_body: 0.492111485300124, inter_leg: 0.138435543701726, stance_knee: 0.025629278047552568, swing_knee: 0.061814843493871285, stance_ankle: 0.09958708614065911, swing_ankle: 0.11581313229040657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2634223385491092, dphi_b: 2.3267333626077003, bias: 0.8592725147136248}
      inter_leg: {phi_il: -2.0194073762500886, dphi_il: -0.7018557394340745, bias: 1.0807506240695979}
      stance_knee: {phi_k_st: -2.469980543731282, dphi_k_st: -2.454384456264676, bias: 2.5134135204530046}
      swing_knee: {phi_k_sw: -0.053240844559414, dphi_k_sw: -0.25852105418123594, bias: 0.10015391232641105}
      stance_ankle: {phi_a_st: -2.9031033441127874, dphi_a_st: -0.057890803847260405, bias: -0.5381796732177132}
      swing_ankle: {phi_a_sw: -0.16318402986281347, dphi_a_sw: -0.05504325692816743, bias: 0.052230050389313304}
    init:
      upper_body: {phi_b: -0.08192654070593641, dphi_b: 0.09987225386307877, bias: 0.06508171565722974}
      inter_leg: {phi_il: 0.13407044939278592, dphi_il: -0.4393856961739322, bias: 0.2237711743908172}
      stance_knee: {phi_k_st: -0.22563453602905356, dphi_k_st: 0.6069627891617707, bias: 0.5232354783931705}
      swing_knee: {phi_k_sw: -0.08061587300184488, dphi_k_sw: 0.5060422053826695, bias: 0.08585363771608089}
      stance_ankle: {phi_a_st: -0.12503453906747772, dphi_a_st: -0.33732053367429315, bias: 0.6639052518462101}
      swing_ankle: {phi_a_sw: -0.6032045884620579, dphi_a_sw: -0.2590836505216743, bias: 0.005824568807971492}

- generation: 973
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8658890300485571
    learning_rates: {upper_body: 0.22892501322416256, inter_leg: 0.17981946919284453, stance_knee: 0.050676982365840666, swing_knee: 0.07630670068934796, stance_ankle: 0.05785560401083067, swing_ankle: 0.0691252881083094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3157343993780592, dphi_b: 2.204514348237812, bias: 0.8814348966564012}
      inter_leg: {phi_il: -2.0480685752949785, dphi_il: -0.694435225136041, bias: 1.0704895245153458}
      stance_knee: {phi_k_st: -2.468500405344576, dphi_k_st: -2.4667092841861034, bias: 2.518671686011396}
      swing_knee: {phi_k_sw: -0.08753423783311749, dphi_k_sw: -0.2699740226627062, bias: 0.10240954022654972}
      stance_ankle: {phi_a_st: -2.935046943024749, dphi_a_st: -0.04877711027061619, bias: -0.5395864356665205}
      swing_ankle: {phi_a_sw: -0.1488521618284062, dphi_a_sw: -0.05795450441993235, bias: 0.04789205048023407}
    init:
      upper_body: {phi_b: -0.03403608628709613, dphi_b: 0.2764487130170619, bias: 0.06544011665769166}
      inter_leg: {phi_il: 0.13343206069519314, dphi_il: -0.3947673310053439, bias: 0.20600654560082568}
      stance_knee: {phi_k_st: -0.1395850109092313, dphi_k_st: 0.6289290856085598, bias: 0.5228119852715291}
      swing_knee: {phi_k_sw: -0.0852790911116727, dphi_k_sw: 0.4853178819398381, bias: 0.1525507939980391}
      stance_ankle: {phi_a_st: -0.12263950851649623, dphi_a_st: -0.30376418238995023, bias: 0.7196942368544964}
      swing_ankle: {phi_a_sw: -0.571770446995371, dphi_a_sw: -0.2679132738538889, bias: 0.051355283167246114}

- generation: 974
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0789881321354593
    learning_rates: {upper_body: 0.04198200303747082, inter_leg: 0.1646460393896975, stance_knee: 0.08082618799110622, swing_knee: 0.04940559573449796, stance_ankle: 0.017794044465283494, swing_ankle: 0.11532516842853822}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2871928319686337, dphi_b: 2.329073088716088, bias: 0.8627657771201822}
      inter_leg: {phi_il: -2.043883387901987, dphi_il: -0.6768674797843125, bias: 1.0873983775798193}
      stance_knee: {phi_k_st: -2.464192277940781, dphi_k_st: -2.4536198977835944, bias: 2.514436217779319}
      swing_knee: {phi_k_sw: -0.06970075961767648, dphi_k_sw: -0.21834429563791707, bias: 0.09904756296293658}
      stance_ankle: {phi_a_st: -2.9034094114163933, dphi_a_st: -0.05941333635095972, bias: -0.5402273988389966}
      swing_ankle: {phi_a_sw: -0.14146103027288529, dphi_a_sw: -0.049674541102895306, bias: 0.04714782998161209}
    init:
      upper_body: {phi_b: -0.06998047072157469, dphi_b: 0.2543858600907726, bias: 0.059465246620586276}
      inter_leg: {phi_il: 0.14236958358209278, dphi_il: -0.4136750521304811, bias: 0.22420558735288507}
      stance_knee: {phi_k_st: -0.22080078241943857, dphi_k_st: 0.6088479544390664, bias: 0.5280741675021989}
      swing_knee: {phi_k_sw: -0.07781432468631662, dphi_k_sw: 0.5307640126465191, bias: 0.12743835369380999}
      stance_ankle: {phi_a_st: -0.13049809758524392, dphi_a_st: -0.33516062303045885, bias: 0.6692839561613806}
      swing_ankle: {phi_a_sw: -0.5954895885622371, dphi_a_sw: -0.2714461881693913, bias: 0.05375833928220902}

- generation: 975
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9878635223146112
    learning_rates: {upper_body: 0.004965260176941662, inter_leg: 0.1033638015704588, stance_knee: 0.11181827617817368, swing_knee: 0.03424298343306796, stance_ankle: 0.0470068231687347, swing_ankle: 0.1501028440078908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3013924631748388, dphi_b: 2.3314472494862692, bias: 0.8621646940273242}
      inter_leg: {phi_il: -2.018946680929942, dphi_il: -0.6854598144878775, bias: 1.0952897386668101}
      stance_knee: {phi_k_st: -2.461720389741911, dphi_k_st: -2.462384414112226, bias: 2.518479637614424}
      swing_knee: {phi_k_sw: -0.06982065035800011, dphi_k_sw: -0.23082258380315643, bias: 0.10054565704128744}
      stance_ankle: {phi_a_st: -2.900730969325465, dphi_a_st: -0.05731552922508966, bias: -0.5352209006416353}
      swing_ankle: {phi_a_sw: -0.1305497431735421, dphi_a_sw: -0.07149615565975367, bias: 0.05478180853782027}
    init:
      upper_body: {phi_b: -0.06528550632568254, dphi_b: 0.25484290281362654, bias: 0.06302313325176859}
      inter_leg: {phi_il: 0.14576872023024423, dphi_il: -0.4224196877543556, bias: 0.2231090440995137}
      stance_knee: {phi_k_st: -0.22406536170197333, dphi_k_st: 0.6162946425196422, bias: 0.5250188026876503}
      swing_knee: {phi_k_sw: -0.07646084806732796, dphi_k_sw: 0.527204836216942, bias: 0.1324931955637709}
      stance_ankle: {phi_a_st: -0.13630698275647363, dphi_a_st: -0.3370508717633327, bias: 0.6632876656963073}
      swing_ankle: {phi_a_sw: -0.5699616298051899, dphi_a_sw: -0.2564252101624108, bias: 0.04928852467766763}

- generation: 976
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.923771437016087
    learning_rates: {upper_body: 0.1707309851880824, inter_leg: 0.21451060522133883, stance_knee: 0.08447920077413837, swing_knee: 0.031862812056849696, stance_ankle: 0.02969093128715329, swing_ankle: 0.051590482918110844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2884231132367905, dphi_b: 2.2477454542857207, bias: 0.8859987833183948}
      inter_leg: {phi_il: -2.0091260486754443, dphi_il: -0.7613843554760014, bias: 1.0929486080943902}
      stance_knee: {phi_k_st: -2.503325191033373, dphi_k_st: -2.4798518780574574, bias: 2.527238952081042}
      swing_knee: {phi_k_sw: -0.013652601633127232, dphi_k_sw: -0.27154868019739725, bias: 0.09078611735349607}
      stance_ankle: {phi_a_st: -2.9594905797908577, dphi_a_st: -0.057565852640383205, bias: -0.5047769151332699}
      swing_ankle: {phi_a_sw: -0.12377029784183088, dphi_a_sw: -0.03851397701588143, bias: 0.04050265321379054}
    init:
      upper_body: {phi_b: -0.04433790052724972, dphi_b: 0.3246350856160305, bias: -0.017139961266321398}
      inter_leg: {phi_il: 0.09494389908547074, dphi_il: -0.48369828351610006, bias: 0.14676887854880558}
      stance_knee: {phi_k_st: -0.10039092474817152, dphi_k_st: 0.5794384183591084, bias: 0.5202658749076859}
      swing_knee: {phi_k_sw: -0.09206880474451838, dphi_k_sw: 0.475918006416765, bias: 0.14302109324076032}
      stance_ankle: {phi_a_st: -0.04518095062206587, dphi_a_st: -0.34389879614873714, bias: 0.6551025543042095}
      swing_ankle: {phi_a_sw: -0.5972898410634147, dphi_a_sw: -0.21122907488244713, bias: 0.05108160332848808}

- generation: 977
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6938976475729872
    learning_rates: {upper_body: 0.18216347218133586, inter_leg: 0.2928476282597508, stance_knee: 0.08813633798044261, swing_knee: 0.09780622190223978, stance_ankle: 0.16381654102954518, swing_ankle: 0.058870746873278715}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2984957529846248, dphi_b: 2.202369993433308, bias: 0.877547065128672}
      inter_leg: {phi_il: -2.017159096208574, dphi_il: -0.7808403654573247, bias: 1.035065955326422}
      stance_knee: {phi_k_st: -2.4677237842032524, dphi_k_st: -2.5259766897539118, bias: 2.5427509001935853}
      swing_knee: {phi_k_sw: -0.04401302727932876, dphi_k_sw: -0.23003602516282137, bias: 0.09843272530167235}
      stance_ankle: {phi_a_st: -2.9607596939005507, dphi_a_st: -0.07073091646880442, bias: -0.5382750232411372}
      swing_ankle: {phi_a_sw: -0.14148031060300117, dphi_a_sw: -0.052386931692965405, bias: 0.0416885867550054}
    init:
      upper_body: {phi_b: -0.08087222645249695, dphi_b: 0.2855372545477867, bias: 0.05891147579677129}
      inter_leg: {phi_il: 0.13699089462601788, dphi_il: -0.45646627224638875, bias: 0.1878690375032528}
      stance_knee: {phi_k_st: -0.19486732949707122, dphi_k_st: 0.5769509266613817, bias: 0.5317977325269734}
      swing_knee: {phi_k_sw: -0.0911550588254946, dphi_k_sw: 0.541651300170634, bias: 0.1590618744212115}
      stance_ankle: {phi_a_st: -0.06515900158641176, dphi_a_st: -0.32926227941462166, bias: 0.7060151463882948}
      swing_ankle: {phi_a_sw: -0.5690386717994442, dphi_a_sw: -0.26286281632004044, bias: 0.05200343071157197}

- generation: 978
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0843531353891696
    learning_rates: {upper_body: 0.2091793519428753, inter_leg: 0.2810358678503173, stance_knee: 0.16482593884791755, swing_knee: 0.06606096799311335, stance_ankle: 0.27469160425478845, swing_ankle: 0.14284445023230125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2813032095606611, dphi_b: 2.3542070326318583, bias: 0.8822728507477633}
      inter_leg: {phi_il: -2.0389226205864586, dphi_il: -0.7471438550666588, bias: 1.0760529198890074}
      stance_knee: {phi_k_st: -2.4987492075215076, dphi_k_st: -2.5214272687374586, bias: 2.5449623682182843}
      swing_knee: {phi_k_sw: -0.055036859975252886, dphi_k_sw: -0.27794911079669465, bias: 0.10865926970387627}
      stance_ankle: {phi_a_st: -2.879941280819053, dphi_a_st: -0.06486242700994371, bias: -0.5634687525148921}
      swing_ankle: {phi_a_sw: -0.138274099030389, dphi_a_sw: -0.06037358696882618, bias: 0.05131513764026182}
    init:
      upper_body: {phi_b: -0.07375923989722843, dphi_b: 0.22625334757335588, bias: 0.03178002005631035}
      inter_leg: {phi_il: 0.13606500934975424, dphi_il: -0.4340360623719867, bias: 0.19967028680761895}
      stance_knee: {phi_k_st: -0.3250771412018715, dphi_k_st: 0.5819142979830296, bias: 0.5446379342725384}
      swing_knee: {phi_k_sw: -0.0827269662145536, dphi_k_sw: 0.5277939965041131, bias: 0.15559399099075957}
      stance_ankle: {phi_a_st: -0.14166654222710562, dphi_a_st: -0.29578511852958567, bias: 0.6910346771403172}
      swing_ankle: {phi_a_sw: -0.6067426942973779, dphi_a_sw: -0.29237521687459095, bias: 0.08677909116511807}

- generation: 979
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8818749647398268
    learning_rates: {upper_body: 0.1778472789339162, inter_leg: 0.16331984457666834, stance_knee: 0.14752579562534696, swing_knee: 0.05592484111336159, stance_ankle: 0.1611230166071943, swing_ankle: 0.17340467884599398}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3105649832013957, dphi_b: 2.3260149955594267, bias: 0.8616638382822353}
      inter_leg: {phi_il: -2.0099584276680704, dphi_il: -0.746591520631765, bias: 1.0804264893586202}
      stance_knee: {phi_k_st: -2.4675532030993046, dphi_k_st: -2.484163783858455, bias: 2.5123925483467007}
      swing_knee: {phi_k_sw: -0.05198343539338968, dphi_k_sw: -0.21296013789965232, bias: 0.09856591976353288}
      stance_ankle: {phi_a_st: -2.963574020397719, dphi_a_st: -0.05505596084803069, bias: -0.5445569693005742}
      swing_ankle: {phi_a_sw: -0.13360526542945897, dphi_a_sw: -0.05410739633982305, bias: 0.0482813847909733}
    init:
      upper_body: {phi_b: -0.028417299720827943, dphi_b: 0.24626401567585582, bias: 0.06500220652421353}
      inter_leg: {phi_il: 0.1448728092400805, dphi_il: -0.4034809185020304, bias: 0.2340493743055467}
      stance_knee: {phi_k_st: -0.20096605062012912, dphi_k_st: 0.58423344005154, bias: 0.5261595614013481}
      swing_knee: {phi_k_sw: -0.08642144952751063, dphi_k_sw: 0.5348568352341012, bias: 0.12694971110769918}
      stance_ankle: {phi_a_st: -0.04383120955468074, dphi_a_st: -0.3392774360872017, bias: 0.7122444987997424}
      swing_ankle: {phi_a_sw: -0.5773657428573671, dphi_a_sw: -0.2820152304768041, bias: 0.06053316617491689}

- generation: 980
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8266452245039418
    learning_rates: {upper_body: 0.08766425811261161, inter_leg: 0.20893177660226056, stance_knee: 0.0856343565273633, swing_knee: 0.04263928169868041, stance_ankle: 0.041575803580932574, swing_ankle: 0.18558369176090717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2830348844191597, dphi_b: 2.3547246470116527, bias: 0.8617412130457994}
      inter_leg: {phi_il: -2.045711077912034, dphi_il: -0.7825343629079224, bias: 1.1168805834399407}
      stance_knee: {phi_k_st: -2.5098101281757517, dphi_k_st: -2.4779806888843536, bias: 2.53218325981418}
      swing_knee: {phi_k_sw: -0.07014772763791106, dphi_k_sw: -0.28118387823777485, bias: 0.08839192744524008}
      stance_ankle: {phi_a_st: -2.902367023246516, dphi_a_st: -0.061397583054687545, bias: -0.5461390647569498}
      swing_ankle: {phi_a_sw: -0.13373738047810318, dphi_a_sw: -0.06322664827922632, bias: 0.05612374768198944}
    init:
      upper_body: {phi_b: -0.03426578723915061, dphi_b: 0.23284203268545273, bias: 0.05888593065441581}
      inter_leg: {phi_il: 0.14201499202741638, dphi_il: -0.4852937189096364, bias: 0.17141394992605602}
      stance_knee: {phi_k_st: -0.10562476497071044, dphi_k_st: 0.5695446252019161, bias: 0.5195977084533471}
      swing_knee: {phi_k_sw: -0.07475213714361194, dphi_k_sw: 0.4746341552898768, bias: 0.14444852237754352}
      stance_ankle: {phi_a_st: -0.13239590035584387, dphi_a_st: -0.3441163598331554, bias: 0.7126135469541743}
      swing_ankle: {phi_a_sw: -0.584421826700026, dphi_a_sw: -0.2576130193792021, bias: 0.06757407937773344}

- generation: 981
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9075733209967144
    learning_rates: {upper_body: 0.12943815886041374, inter_leg: 0.22279789511753945, stance_knee: 0.162351932509484, swing_knee: 0.02097415777510797, stance_ankle: 0.06092956935032999, swing_ankle: 0.12759643382951233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2921775440158676, dphi_b: 2.337185642089269, bias: 0.8677292842352909}
      inter_leg: {phi_il: -2.02510718403154, dphi_il: -0.7963547368147537, bias: 1.1111407190760751}
      stance_knee: {phi_k_st: -2.513947489138763, dphi_k_st: -2.484258201632239, bias: 2.5213493696439757}
      swing_knee: {phi_k_sw: -0.07369248048691986, dphi_k_sw: -0.2718211906527395, bias: 0.08847947289448721}
      stance_ankle: {phi_a_st: -2.90076080548273, dphi_a_st: -0.05322895851796735, bias: -0.5398521785229161}
      swing_ankle: {phi_a_sw: -0.13814450541253895, dphi_a_sw: -0.03802553555930021, bias: 0.04669778424489861}
    init:
      upper_body: {phi_b: -0.060316513170868766, dphi_b: 0.21384804721868048, bias: 0.06051997465872262}
      inter_leg: {phi_il: 0.08623442727174295, dphi_il: -0.48789989261750577, bias: 0.18331742448702842}
      stance_knee: {phi_k_st: -0.10456240140795783, dphi_k_st: 0.5680337353712694, bias: 0.5141889406397185}
      swing_knee: {phi_k_sw: -0.07818049315337527, dphi_k_sw: 0.47725354936066705, bias: 0.14595576164643417}
      stance_ankle: {phi_a_st: -0.13421154310330838, dphi_a_st: -0.3450550512320823, bias: 0.7059033395981195}
      swing_ankle: {phi_a_sw: -0.6130368781172713, dphi_a_sw: -0.2876188049673353, bias: 0.04564414959382993}

- generation: 982
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8063241249876781
    learning_rates: {upper_body: 0.29542003535443884, inter_leg: 0.06537135243983067, stance_knee: 0.1753812691865242, swing_knee: 0.3654260298771465, stance_ankle: 0.07329557704384078, swing_ankle: 0.11124765302700207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.282839268283122, dphi_b: 2.3228945968306625, bias: 0.853909904294795}
      inter_leg: {phi_il: -2.008646869685893, dphi_il: -0.7381369503364728, bias: 1.0915629973889558}
      stance_knee: {phi_k_st: -2.46059238216148, dphi_k_st: -2.4450760485662886, bias: 2.540498363826079}
      swing_knee: {phi_k_sw: -0.05414563047806087, dphi_k_sw: -0.19798131048218212, bias: 0.09002601139919938}
      stance_ankle: {phi_a_st: -2.968359813510708, dphi_a_st: -0.040382140102547495, bias: -0.5512139810290434}
      swing_ankle: {phi_a_sw: -0.12023661503927843, dphi_a_sw: -0.03797087568048619, bias: 0.05473029934970387}
    init:
      upper_body: {phi_b: -0.03678815972854182, dphi_b: 0.25815333524141115, bias: 0.08369187391425432}
      inter_leg: {phi_il: 0.15090904161137358, dphi_il: -0.43303069899295693, bias: 0.191025221634843}
      stance_knee: {phi_k_st: -0.23832764220527666, dphi_k_st: 0.5967306196867737, bias: 0.5163248459498103}
      swing_knee: {phi_k_sw: -0.11113707867921571, dphi_k_sw: 0.5546487295236419, bias: 0.13747253446840793}
      stance_ankle: {phi_a_st: -0.04259920981477422, dphi_a_st: -0.33813719396679826, bias: 0.7062075715854332}
      swing_ankle: {phi_a_sw: -0.602945858825487, dphi_a_sw: -0.2807712087109151, bias: 0.053053601875145594}

- generation: 983
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9046804998627027
    learning_rates: {upper_body: 0.3170492686003541, inter_leg: 0.31698274277613114, stance_knee: 0.18117934198919497, swing_knee: 0.023777152120052644, stance_ankle: 0.10899115692502001, swing_ankle: 0.2611838727244544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2801215451536456, dphi_b: 2.2313908671566507, bias: 0.8460653047654904}
      inter_leg: {phi_il: -1.9808708596113689, dphi_il: -0.7580559714366455, bias: 1.0557051535463893}
      stance_knee: {phi_k_st: -2.4678917232183886, dphi_k_st: -2.4617862941823314, bias: 2.5368411340166377}
      swing_knee: {phi_k_sw: -0.06571533958906059, dphi_k_sw: -0.2804081338124313, bias: 0.08374227506474649}
      stance_ankle: {phi_a_st: -2.8914775525321383, dphi_a_st: -0.037287824707685144, bias: -0.5235529264680688}
      swing_ankle: {phi_a_sw: -0.12373680697792991, dphi_a_sw: -0.07155679772456823, bias: 0.04444938481115016}
    init:
      upper_body: {phi_b: -0.03363373770539823, dphi_b: 0.15367392859009257, bias: 0.08961303023127407}
      inter_leg: {phi_il: 0.21667247974525414, dphi_il: -0.3939662062245094, bias: 0.21791109407702142}
      stance_knee: {phi_k_st: -0.19677395725864072, dphi_k_st: 0.5844707112977713, bias: 0.5659390340449858}
      swing_knee: {phi_k_sw: -0.0774047209715402, dphi_k_sw: 0.4703738380705606, bias: 0.14681882248225026}
      stance_ankle: {phi_a_st: -0.08643617146900137, dphi_a_st: -0.3409129153471969, bias: 0.7073521165660894}
      swing_ankle: {phi_a_sw: -0.5969065481039546, dphi_a_sw: -0.26168813812924097, bias: 0.06751607870303312}

- generation: 984
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0460615886806555
    learning_rates: {upper_body: 0.17369120179697822, inter_leg: 0.4034901528877084, stance_knee: 0.30542261561953554, swing_knee: 0.024083995412779106, stance_ankle: 0.2503513622236883, swing_ankle: 0.04364155874406994}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3592735020272022, dphi_b: 2.2597770678335105, bias: 0.9072920362809329}
      inter_leg: {phi_il: -2.0272084854008705, dphi_il: -0.7689565830789561, bias: 1.006296720556468}
      stance_knee: {phi_k_st: -2.4636642727826294, dphi_k_st: -2.4578739452379335, bias: 2.5434721005382106}
      swing_knee: {phi_k_sw: -0.06438918871052844, dphi_k_sw: -0.2335781634848162, bias: 0.10554950354788564}
      stance_ankle: {phi_a_st: -2.9693189627710175, dphi_a_st: -0.06342284772082475, bias: -0.5265526066390364}
      swing_ankle: {phi_a_sw: -0.12688975000856503, dphi_a_sw: -0.04985017218023277, bias: 0.06640476652769953}
    init:
      upper_body: {phi_b: -0.023758790404734324, dphi_b: 0.316703400384677, bias: 0.036353209842319135}
      inter_leg: {phi_il: 0.09947220823875438, dphi_il: -0.43249182786358853, bias: 0.18086687129651907}
      stance_knee: {phi_k_st: -0.23159033872946672, dphi_k_st: 0.5934297599071743, bias: 0.5211829905050573}
      swing_knee: {phi_k_sw: -0.07946625738879874, dphi_k_sw: 0.5158548369454514, bias: 0.14735769921721661}
      stance_ankle: {phi_a_st: -0.032446863984130034, dphi_a_st: -0.3307966248699513, bias: 0.6627527237824207}
      swing_ankle: {phi_a_sw: -0.602534200923301, dphi_a_sw: -0.27519672966014025, bias: 0.05940316782647506}

- generation: 985
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1536292569925402
    learning_rates: {upper_body: 0.4509779639802298, inter_leg: 0.3223277504936194, stance_knee: 0.2484298985287099, swing_knee: 0.26692815635329165, stance_ankle: 0.22159086647112047, swing_ankle: 0.05925745507593557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2863467088408471, dphi_b: 2.3769606744992937, bias: 0.8455554939601155}
      inter_leg: {phi_il: -1.955572627774355, dphi_il: -0.770191728844276, bias: 1.0359935159189222}
      stance_knee: {phi_k_st: -2.4942148008698983, dphi_k_st: -2.463125473455152, bias: 2.544523368398609}
      swing_knee: {phi_k_sw: -0.0818323186489438, dphi_k_sw: -0.243465911969798, bias: 0.08967380311570537}
      stance_ankle: {phi_a_st: -2.972014935680228, dphi_a_st: -0.08116177805796082, bias: -0.5374850425198495}
      swing_ankle: {phi_a_sw: -0.12487246335040997, dphi_a_sw: -0.043128719870059465, bias: 0.06140948640440902}
    init:
      upper_body: {phi_b: -0.0330379391092448, dphi_b: 0.17571873820140993, bias: 0.07713325325071782}
      inter_leg: {phi_il: 0.20365272740015491, dphi_il: -0.3983587321300369, bias: 0.17947338506732505}
      stance_knee: {phi_k_st: -0.1928971150823194, dphi_k_st: 0.6051504032982671, bias: 0.5291530959822067}
      swing_knee: {phi_k_sw: -0.07351285556930116, dphi_k_sw: 0.4668482120190474, bias: 0.13727720615611932}
      stance_ankle: {phi_a_st: -0.11529639248755967, dphi_a_st: -0.3495304809593647, bias: 0.6950753538233154}
      swing_ankle: {phi_a_sw: -0.6001892173885109, dphi_a_sw: -0.29166254610501907, bias: 0.06417401736898601}

- generation: 986
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0029254425290213
    learning_rates: {upper_body: 0.20611605054430615, inter_leg: 0.16680422597530284, stance_knee: 0.2784901990864794, swing_knee: 0.13412086646436558, stance_ankle: 0.14605370133874665, swing_ankle: 0.061629578987809575}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3161256493567655, dphi_b: 2.241236043060224, bias: 0.8760039029348146}
      inter_leg: {phi_il: -1.9505351627884726, dphi_il: -0.752041407197373, bias: 1.0339657470406691}
      stance_knee: {phi_k_st: -2.493582457307904, dphi_k_st: -2.478630896471705, bias: 2.553993538084306}
      swing_knee: {phi_k_sw: -0.05616085279581926, dphi_k_sw: -0.24847424221679806, bias: 0.09078577607867391}
      stance_ankle: {phi_a_st: -2.9802000080671562, dphi_a_st: -0.08428125537546367, bias: -0.5302686520908059}
      swing_ankle: {phi_a_sw: -0.1277758363301485, dphi_a_sw: -0.04674901831182065, bias: 0.05528028791343601}
    init:
      upper_body: {phi_b: -0.007170733441965845, dphi_b: 0.31053254861713714, bias: 0.07854465658913415}
      inter_leg: {phi_il: 0.19679119932838088, dphi_il: -0.3964273848284445, bias: 0.16938476827327292}
      stance_knee: {phi_k_st: -0.2302928213331101, dphi_k_st: 0.5500069200263421, bias: 0.517796325844623}
      swing_knee: {phi_k_sw: -0.05219918796973105, dphi_k_sw: 0.46549567790581675, bias: 0.12671992419259423}
      stance_ankle: {phi_a_st: -0.11398752995352815, dphi_a_st: -0.34219893989739775, bias: 0.6658576304850136}
      swing_ankle: {phi_a_sw: -0.602791379900049, dphi_a_sw: -0.26249320872285475, bias: 0.05718642319175298}

- generation: 987
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.902221953882683
    learning_rates: {upper_body: 0.28097955695392063, inter_leg: 0.08595889544421717, stance_knee: 0.14817980192391095, swing_knee: 0.15880888334209342, stance_ankle: 0.2359355836130631, swing_ankle: 0.1367826230949461}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3336529134768291, dphi_b: 2.250107098708103, bias: 0.8529046384163493}
      inter_leg: {phi_il: -1.9460462947862154, dphi_il: -0.7400108425937802, bias: 1.0270291905737385}
      stance_knee: {phi_k_st: -2.490210762358327, dphi_k_st: -2.4905135211275446, bias: 2.5456664808921157}
      swing_knee: {phi_k_sw: -0.04786677125250381, dphi_k_sw: -0.21711423557878337, bias: 0.07599360365390151}
      stance_ankle: {phi_a_st: -2.970851244904124, dphi_a_st: -0.10058174948203144, bias: -0.5256049319782815}
      swing_ankle: {phi_a_sw: -0.13166102059715656, dphi_a_sw: -0.06070297419995154, bias: 0.06487708854966352}
    init:
      upper_body: {phi_b: -0.008029479107455521, dphi_b: 0.27492711106719214, bias: 0.08030608727738733}
      inter_leg: {phi_il: 0.20251078675724624, dphi_il: -0.4038702294017457, bias: 0.17951438238184844}
      stance_knee: {phi_k_st: -0.1825230066479037, dphi_k_st: 0.5698389008911902, bias: 0.5317030084910829}
      swing_knee: {phi_k_sw: -0.07181543203492348, dphi_k_sw: 0.4558559584030655, bias: 0.12742930916067877}
      stance_ankle: {phi_a_st: -0.10080283051569887, dphi_a_st: -0.3467850256471504, bias: 0.6624275166919624}
      swing_ankle: {phi_a_sw: -0.600035226663066, dphi_a_sw: -0.26450976853361896, bias: 0.07080828287361121}

- generation: 988
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8447771563038248
    learning_rates: {upper_body: 0.35311092069374195, inter_leg: 0.48528661483960905, stance_knee: 0.028589301655090556, swing_knee: 0.2731445691691935, stance_ankle: 0.04761580128122342, swing_ankle: 0.010545611361387121}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3017402677514507, dphi_b: 2.3441024407285735, bias: 0.8820766492088257}
      inter_leg: {phi_il: -2.0435703746587803, dphi_il: -0.7353382752855694, bias: 1.0547886392923245}
      stance_knee: {phi_k_st: -2.476198541266777, dphi_k_st: -2.496691633204215, bias: 2.52232545946454}
      swing_knee: {phi_k_sw: -0.05515753292561533, dphi_k_sw: -0.2718564084846484, bias: 0.07729317924803959}
      stance_ankle: {phi_a_st: -2.9640798355083926, dphi_a_st: -0.05392896074823043, bias: -0.5083118418405781}
      swing_ankle: {phi_a_sw: -0.14101302627196066, dphi_a_sw: -0.06339053169440319, bias: 0.046499400932816584}
    init:
      upper_body: {phi_b: -0.060072322649828855, dphi_b: 0.24483595876300626, bias: 0.07835112512648451}
      inter_leg: {phi_il: 0.13569677303049585, dphi_il: -0.3760898638154722, bias: 0.2562643533779681}
      stance_knee: {phi_k_st: -0.21089916244214377, dphi_k_st: 0.5918226248535075, bias: 0.5251138640781452}
      swing_knee: {phi_k_sw: -0.1659497228200197, dphi_k_sw: 0.4928833407778277, bias: 0.14160883907523722}
      stance_ankle: {phi_a_st: -0.041117530815622146, dphi_a_st: -0.35098821623669474, bias: 0.644913402816583}
      swing_ankle: {phi_a_sw: -0.6028334132515308, dphi_a_sw: -0.24857787108735535, bias: 0.053086015565430966}

- generation: 989
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.789683694414968
    learning_rates: {upper_body: 0.1902170032674933, inter_leg: 0.46648243179923654, stance_knee: 0.1018532514263844, swing_knee: 0.013553029857672781, stance_ankle: 0.2576771995310014, swing_ankle: 0.2161638617585327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3533697737076285, dphi_b: 2.3626100706610558, bias: 0.8501487118958858}
      inter_leg: {phi_il: -2.0396899649043303, dphi_il: -0.7482820256988881, bias: 1.006298753439876}
      stance_knee: {phi_k_st: -2.487136190281677, dphi_k_st: -2.504144593178782, bias: 2.5153834827832444}
      swing_knee: {phi_k_sw: -0.05578142864009457, dphi_k_sw: -0.2372986772903237, bias: 0.10632033114456785}
      stance_ankle: {phi_a_st: -2.9807833661900345, dphi_a_st: -0.0665108129795989, bias: -0.5044093828721073}
      swing_ankle: {phi_a_sw: -0.1203598977352006, dphi_a_sw: -0.02679817946502489, bias: 0.05402350010043807}
    init:
      upper_body: {phi_b: -0.04349789300206487, dphi_b: 0.21824571904569273, bias: 0.09039298002966427}
      inter_leg: {phi_il: 0.21007782834186853, dphi_il: -0.39004602745054845, bias: 0.06165009058987341}
      stance_knee: {phi_k_st: -0.1803824089132079, dphi_k_st: 0.5300012828627275, bias: 0.5178690853111863}
      swing_knee: {phi_k_sw: -0.08560793883406007, dphi_k_sw: 0.5052240834943292, bias: 0.12376259609311237}
      stance_ankle: {phi_a_st: -0.04230528594423756, dphi_a_st: -0.3585621245096038, bias: 0.6797274730276393}
      swing_ankle: {phi_a_sw: -0.5959682385344083, dphi_a_sw: -0.2972327705443436, bias: 0.07304647417436615}

- generation: 990
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0933087244131525
    learning_rates: {upper_body: 0.40819962290510586, inter_leg: 0.07429018371774535, stance_knee: 0.2790652874774171, swing_knee: 0.27614314648996713, stance_ankle: 0.20537374042858572, swing_ankle: 0.0896418590371876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2973453065089715, dphi_b: 2.237085184539298, bias: 0.8818130054975131}
      inter_leg: {phi_il: -2.0522623385899155, dphi_il: -0.7857968888873884, bias: 1.0841365669353047}
      stance_knee: {phi_k_st: -2.4480306246641383, dphi_k_st: -2.4437265721213803, bias: 2.555177492048166}
      swing_knee: {phi_k_sw: -0.08211555020656633, dphi_k_sw: -0.2523543452873613, bias: 0.07795902785981007}
      stance_ankle: {phi_a_st: -2.990032227778813, dphi_a_st: -0.0864727720734746, bias: -0.48842429411159827}
      swing_ankle: {phi_a_sw: -0.12818514233226103, dphi_a_sw: -0.042089404841419764, bias: 0.04818740675099752}
    init:
      upper_body: {phi_b: -0.01595766563634478, dphi_b: 0.2843854504583907, bias: 0.05731112910384454}
      inter_leg: {phi_il: 0.1738511932068964, dphi_il: -0.39820347104619036, bias: 0.2651944634053594}
      stance_knee: {phi_k_st: -0.21119728940138124, dphi_k_st: 0.5087378509347942, bias: 0.5009594706876492}
      swing_knee: {phi_k_sw: -0.0818910967854707, dphi_k_sw: 0.4712509543593441, bias: 0.1696980347836505}
      stance_ankle: {phi_a_st: -0.13253006210007984, dphi_a_st: -0.32473435174193443, bias: 0.6868024733985933}
      swing_ankle: {phi_a_sw: -0.5950518552860646, dphi_a_sw: -0.2607733191235221, bias: 0.03497954983507928}

- generation: 991
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8981878854308039
    learning_rates: {upper_body: 0.18405510314653878, inter_leg: 0.1066658626214719, stance_knee: 0.14508997544393326, swing_knee: 0.11922922079915789, stance_ankle: 0.0694237708091639, swing_ankle: 0.0594392811090855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.314450792808401, dphi_b: 2.337941058194422, bias: 0.8447362169559606}
      inter_leg: {phi_il: -2.066850752676004, dphi_il: -0.7366089642396274, bias: 1.0972380062284004}
      stance_knee: {phi_k_st: -2.486091536212727, dphi_k_st: -2.4350850713366103, bias: 2.5202725263479415}
      swing_knee: {phi_k_sw: -0.041198408751473264, dphi_k_sw: -0.24006853584753549, bias: 0.08799954505166482}
      stance_ankle: {phi_a_st: -2.996800782177016, dphi_a_st: -0.03531661708087686, bias: -0.5170159628947539}
      swing_ankle: {phi_a_sw: -0.1472881327027413, dphi_a_sw: -0.044534545900723685, bias: 0.03995672196884065}
    init:
      upper_body: {phi_b: -0.0657709850371117, dphi_b: 0.2118209848560681, bias: 0.09810211685892795}
      inter_leg: {phi_il: 0.13054346647578127, dphi_il: -0.40526041961891024, bias: 0.1544609525893787}
      stance_knee: {phi_k_st: -0.16679015134872785, dphi_k_st: 0.5341123398016197, bias: 0.5268575757494487}
      swing_knee: {phi_k_sw: -0.0968845570129873, dphi_k_sw: 0.44784642575483163, bias: 0.11392809095409462}
      stance_ankle: {phi_a_st: -0.1003641580931878, dphi_a_st: -0.3212732766233649, bias: 0.6629086714794376}
      swing_ankle: {phi_a_sw: -0.6019292063641785, dphi_a_sw: -0.2501906597215426, bias: 0.07754391107740295}

- generation: 992
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1054094916369008
    learning_rates: {upper_body: 0.12626873689536383, inter_leg: 0.3896119464351559, stance_knee: 0.08432275910976653, swing_knee: 0.0960328550401676, stance_ankle: 0.1541159502958906, swing_ankle: 0.02070894959423629}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.329924517611831, dphi_b: 2.2571625361960894, bias: 0.8662868719683756}
      inter_leg: {phi_il: -2.083176794830836, dphi_il: -0.7439646688855033, bias: 1.0301676008190728}
      stance_knee: {phi_k_st: -2.4845917569485785, dphi_k_st: -2.459559346240685, bias: 2.5116305214289336}
      swing_knee: {phi_k_sw: -0.05243443280275407, dphi_k_sw: -0.2455879433540896, bias: 0.08894007330324766}
      stance_ankle: {phi_a_st: -3.0087320261972397, dphi_a_st: -0.0438026019523679, bias: -0.5097918724672085}
      swing_ankle: {phi_a_sw: -0.13432694556462038, dphi_a_sw: -0.040621542979915416, bias: 0.05402799940643433}
    init:
      upper_body: {phi_b: -0.04196172997685129, dphi_b: 0.3002520217193889, bias: 0.06723423899293306}
      inter_leg: {phi_il: 0.22552360132662172, dphi_il: -0.3910362224971424, bias: 0.18208077985765772}
      stance_knee: {phi_k_st: -0.1808289431010568, dphi_k_st: 0.5544621711686921, bias: 0.5133457867835025}
      swing_knee: {phi_k_sw: -0.0742306087773583, dphi_k_sw: 0.4981570961163718, bias: 0.1471214868525326}
      stance_ankle: {phi_a_st: -0.11517826853565984, dphi_a_st: -0.3446928807995409, bias: 0.6764204602723383}
      swing_ankle: {phi_a_sw: -0.598986978792837, dphi_a_sw: -0.295107510235489, bias: 0.05227005787826682}

- generation: 993
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9201701926963989
    learning_rates: {upper_body: 0.16809181049751837, inter_leg: 0.0717156368699841, stance_knee: 0.14923041864979655, swing_knee: 0.3712199970067696, stance_ankle: 0.009839521406461174, swing_ankle: 0.19411886296300826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3641650002323915, dphi_b: 2.304806720149925, bias: 0.8609330962817452}
      inter_leg: {phi_il: -2.026485537612869, dphi_il: -0.771676571936126, bias: 1.030166799962777}
      stance_knee: {phi_k_st: -2.4706940236768453, dphi_k_st: -2.5066322296273613, bias: 2.5578128054429343}
      swing_knee: {phi_k_sw: 0.0021411909177825005, dphi_k_sw: -0.2875998151140313, bias: 0.05605803262842165}
      stance_ankle: {phi_a_st: -2.9706031178674026, dphi_a_st: -0.07677562764926579, bias: -0.5024550329816395}
      swing_ankle: {phi_a_sw: -0.12388101861495346, dphi_a_sw: -0.04261445453413846, bias: 0.04892652090287695}
    init:
      upper_body: {phi_b: -0.039141417584616076, dphi_b: 0.2195621802080741, bias: 0.048241395901296974}
      inter_leg: {phi_il: 0.1569818321156028, dphi_il: -0.4097772882549857, bias: 0.21949616220988172}
      stance_knee: {phi_k_st: -0.19503440003181333, dphi_k_st: 0.572478608393878, bias: 0.5532655713712604}
      swing_knee: {phi_k_sw: -0.1884532417450132, dphi_k_sw: 0.37612251098806815, bias: 0.10018152543832022}
      stance_ankle: {phi_a_st: -0.09293713302555437, dphi_a_st: -0.37248863508448976, bias: 0.7077106380612863}
      swing_ankle: {phi_a_sw: -0.5909688257363301, dphi_a_sw: -0.26307583402450174, bias: 0.08179826057408057}

- generation: 994
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.86350782377589
    learning_rates: {upper_body: 0.15951610296482738, inter_leg: 0.28333781750936426, stance_knee: 0.14046791960419433, swing_knee: 0.023131585012304938, stance_ankle: 0.12709841427485583, swing_ankle: 0.08289899512393901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3040401085236961, dphi_b: 2.3564319666963076, bias: 0.8252812730499545}
      inter_leg: {phi_il: -1.965593176930472, dphi_il: -0.740815237578298, bias: 1.0139922750950403}
      stance_knee: {phi_k_st: -2.488588156646294, dphi_k_st: -2.4878945605830918, bias: 2.5515322400701512}
      swing_knee: {phi_k_sw: -0.04817750157804017, dphi_k_sw: -0.2386452734063347, bias: 0.09482208675775335}
      stance_ankle: {phi_a_st: -2.9984749640840995, dphi_a_st: -0.03337592746734247, bias: -0.5040422906337899}
      swing_ankle: {phi_a_sw: -0.14282974470254234, dphi_a_sw: -0.03544451099174551, bias: 0.039837725261364976}
    init:
      upper_body: {phi_b: -0.10214801434697232, dphi_b: 0.2195309583323579, bias: 0.10349620910730091}
      inter_leg: {phi_il: 0.19124010542131284, dphi_il: -0.40535976998906925, bias: 0.13618807633132746}
      stance_knee: {phi_k_st: -0.15174989802198696, dphi_k_st: 0.5245945595461233, bias: 0.5486578682445808}
      swing_knee: {phi_k_sw: -0.09533584660129775, dphi_k_sw: 0.5288797457590673, bias: 0.14634437053862714}
      stance_ankle: {phi_a_st: -0.11057144077875919, dphi_a_st: -0.3509261608885624, bias: 0.7123302114392929}
      swing_ankle: {phi_a_sw: -0.6001523546382271, dphi_a_sw: -0.3034128418020799, bias: 0.07475254325384062}

- generation: 995
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.80957453819056
    learning_rates: {upper_body: 0.04307325901557856, inter_leg: 0.14876763889649353, stance_knee: 0.22935758173959353, swing_knee: 0.07534465523696562, stance_ankle: 0.13894122858077607, swing_ankle: 0.04170326696110291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.362653649400669, dphi_b: 2.261216427573152, bias: 0.840608906322781}
      inter_leg: {phi_il: -1.9985476499685022, dphi_il: -0.7493928075080959, bias: 1.033609867991802}
      stance_knee: {phi_k_st: -2.4739114358503156, dphi_k_st: -2.446358606058464, bias: 2.5577325815148115}
      swing_knee: {phi_k_sw: -0.08396525097421324, dphi_k_sw: -0.24712424949402756, bias: 0.08119930969192347}
      stance_ankle: {phi_a_st: -2.966232401099604, dphi_a_st: -0.03046724241814651, bias: -0.5069135075765946}
      swing_ankle: {phi_a_sw: -0.12374704596308705, dphi_a_sw: -0.0343180279255452, bias: 0.05619873064837929}
    init:
      upper_body: {phi_b: -0.05506589094174688, dphi_b: 0.2958713763427069, bias: 0.0946359011204923}
      inter_leg: {phi_il: 0.1955556455808521, dphi_il: -0.38431912800588025, bias: 0.20950127305779423}
      stance_knee: {phi_k_st: -0.1745033015276143, dphi_k_st: 0.537625599508041, bias: 0.5484299388464334}
      swing_knee: {phi_k_sw: -0.025200337229357786, dphi_k_sw: 0.5029575650125443, bias: 0.16101455322347935}
      stance_ankle: {phi_a_st: -0.13131604839537658, dphi_a_st: -0.3484829405468358, bias: 0.6722529002969313}
      swing_ankle: {phi_a_sw: -0.6202445413357957, dphi_a_sw: -0.2810735810035933, bias: 0.08023161125571125}

- generation: 996
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9744056865344387
    learning_rates: {upper_body: 0.20941298702122713, inter_leg: 0.31796453432606425, stance_knee: 0.01837317000805805, swing_knee: 0.14713853629124535, stance_ankle: 0.03798650746611754, swing_ankle: 0.054543571895868156}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.376016368859721, dphi_b: 2.2790561342378006, bias: 0.909556096052831}
      inter_leg: {phi_il: -2.003791822936269, dphi_il: -0.8296644621700316, bias: 1.076420297135795}
      stance_knee: {phi_k_st: -2.479537018561568, dphi_k_st: -2.4974106681096915, bias: 2.5666588848404426}
      swing_knee: {phi_k_sw: -0.04511162287106327, dphi_k_sw: -0.2739104585422404, bias: 0.09459358864687767}
      stance_ankle: {phi_a_st: -2.9653284134798845, dphi_a_st: -0.030401373451605786, bias: -0.5112568903097358}
      swing_ankle: {phi_a_sw: -0.12360953062336216, dphi_a_sw: -0.07247728237125678, bias: 0.06229164366105383}
    init:
      upper_body: {phi_b: -0.09632738301256079, dphi_b: 0.21981293025745394, bias: 0.08290261648495938}
      inter_leg: {phi_il: 0.14112380026868782, dphi_il: -0.3779577324929122, bias: 0.20916448029456106}
      stance_knee: {phi_k_st: -0.1763970938494151, dphi_k_st: 0.5801257551271731, bias: 0.5263639666558795}
      swing_knee: {phi_k_sw: -0.04530136059440321, dphi_k_sw: 0.49040314466192053, bias: 0.16257063452761783}
      stance_ankle: {phi_a_st: -0.1353996367534466, dphi_a_st: -0.34571243068398916, bias: 0.6139316175903891}
      swing_ankle: {phi_a_sw: -0.5585642903407464, dphi_a_sw: -0.2634677315280732, bias: 0.08071304129747998}

- generation: 997
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.910487921266037
    learning_rates: {upper_body: 0.16803886291392758, inter_leg: 0.4690022778850344, stance_knee: 0.005331975748885082, swing_knee: 0.1730634424655324, stance_ankle: 0.036603271497048756, swing_ankle: 0.1864316065315067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3311937168836503, dphi_b: 2.1981101048143885, bias: 0.8514887178988327}
      inter_leg: {phi_il: -2.0346044195335415, dphi_il: -0.8612673115935712, bias: 1.0781806504315945}
      stance_knee: {phi_k_st: -2.4759102054419837, dphi_k_st: -2.5089933363861365, bias: 2.5542035704768566}
      swing_knee: {phi_k_sw: -0.0609530414606288, dphi_k_sw: -0.27245367048363134, bias: 0.08622095570819108}
      stance_ankle: {phi_a_st: -2.986289197165543, dphi_a_st: -0.03858277547671295, bias: -0.5078102745317572}
      swing_ankle: {phi_a_sw: -0.10363499724365681, dphi_a_sw: -0.03555125205937442, bias: 0.04683186179009433}
    init:
      upper_body: {phi_b: -0.03081041268162457, dphi_b: 0.31534533671245174, bias: 0.08347435507349157}
      inter_leg: {phi_il: 0.09567534354237443, dphi_il: -0.3455054882030871, bias: 0.2712539418061755}
      stance_knee: {phi_k_st: -0.17816781601548046, dphi_k_st: 0.5292455481849339, bias: 0.5515851823417667}
      swing_knee: {phi_k_sw: -0.09809256181114218, dphi_k_sw: 0.4547735556172817, bias: 0.13050414332419233}
      stance_ankle: {phi_a_st: -0.08273810930162999, dphi_a_st: -0.3449319482250406, bias: 0.6917746144473447}
      swing_ankle: {phi_a_sw: -0.5898240450104004, dphi_a_sw: -0.28136041327247036, bias: 0.058540119369383754}

- generation: 998
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7972208571624215
    learning_rates: {upper_body: 0.008691338444849518, inter_leg: 0.17604162444945248, stance_knee: 0.1998942357626061, swing_knee: 0.1508547648230985, stance_ankle: 0.08607315150077066, swing_ankle: 0.1442612503434136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3313758167607956, dphi_b: 2.3312399026700548, bias: 0.858193879648477}
      inter_leg: {phi_il: -2.1192809657258067, dphi_il: -0.7761198297280515, bias: 1.0720616910643548}
      stance_knee: {phi_k_st: -2.453040617559884, dphi_k_st: -2.4973844868217436, bias: 2.5142816219027537}
      swing_knee: {phi_k_sw: -0.08508079037110675, dphi_k_sw: -0.26770290496255755, bias: 0.10123714233248052}
      stance_ankle: {phi_a_st: -2.9893594122833567, dphi_a_st: -0.03515268250660561, bias: -0.5175526878907271}
      swing_ankle: {phi_a_sw: -0.15161828909968167, dphi_a_sw: -0.0789985307236635, bias: 0.05483718593477634}
    init:
      upper_body: {phi_b: 0.0008847689221323598, dphi_b: 0.20810099960021458, bias: 0.08522555985108071}
      inter_leg: {phi_il: 0.2557866798371499, dphi_il: -0.3871664722424381, bias: 0.15389322424371343}
      stance_knee: {phi_k_st: -0.18150331717223644, dphi_k_st: 0.534991853027266, bias: 0.5202750911049356}
      swing_knee: {phi_k_sw: -0.10769425319732556, dphi_k_sw: 0.5079128358469587, bias: 0.13091891084557636}
      stance_ankle: {phi_a_st: -0.08003093910998302, dphi_a_st: -0.3528182858768693, bias: 0.6300725642085039}
      swing_ankle: {phi_a_sw: -0.5690014872808077, dphi_a_sw: -0.22744686488741456, bias: 0.05574732268791922}

- generation: 999
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9591313683367494
    learning_rates: {upper_body: 0.05768890541424787, inter_leg: 0.011418022412217378, stance_knee: 0.17250332083333073, swing_knee: 0.086175393512209, stance_ankle: 0.13738505736987724, swing_ankle: 0.02041600544665933}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3136813515734678, dphi_b: 2.2638579794962976, bias: 0.8420128905295488}
      inter_leg: {phi_il: -1.9589142216982174, dphi_il: -0.7254627593010998, bias: 1.0525490849315882}
      stance_knee: {phi_k_st: -2.481822676089781, dphi_k_st: -2.4593704723378833, bias: 2.523982745094109}
      swing_knee: {phi_k_sw: -0.09837813322838146, dphi_k_sw: -0.26839968356475613, bias: 0.07666127639442727}
      stance_ankle: {phi_a_st: -2.9453051034396283, dphi_a_st: -0.04391456441198187, bias: -0.48401212213544514}
      swing_ankle: {phi_a_sw: -0.14165649344993303, dphi_a_sw: -0.08448448219132076, bias: 0.05177392298736703}
    init:
      upper_body: {phi_b: -0.08090668263295595, dphi_b: 0.2935765785681365, bias: 0.08914159239772322}
      inter_leg: {phi_il: 0.17849331543213903, dphi_il: -0.46427959359323945, bias: 0.20186687236434878}
      stance_knee: {phi_k_st: -0.16537402791953698, dphi_k_st: 0.5268513698312809, bias: 0.5114620137456557}
      swing_knee: {phi_k_sw: -0.09015758793917932, dphi_k_sw: 0.4984501486493311, bias: 0.1558590225587097}
      stance_ankle: {phi_a_st: -0.03120031292282542, dphi_a_st: -0.300471067744118, bias: 0.6698420898794128}
      swing_ankle: {phi_a_sw: -0.5984068846652533, dphi_a_sw: -0.23280954489673883, bias: 0.051436552580772114}

