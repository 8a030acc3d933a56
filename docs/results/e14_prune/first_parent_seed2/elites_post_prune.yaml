# tournament candidates: the best of each of the stage's last generations
- generation: 775
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.004656075635713
    learning_rates: {upper_body: 1.0511192947765924, inter_leg: 0.7470815727614768, stance_knee: 1.0765868444842221, swing_knee: 0.3661326619644564, stance_ankle: 0.9172913758160358, swing_ankle: 0.5425492558022581}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6799151635264957, phi_t_st: 0.3775265823757284, phi_il: -0.4177245574125008, phi_k_st: -0.3162682368555323, phi_k_sw: -0.46071242194380413, phi_a_st: 0.4994258097058784, dphi_b: 1.8863327209088787, dphi_il: -0.39913320817166265, dphi_k_sw: 0.6180798538036099, bias: 0.67141635868466}
      inter_leg: {phi_t_st: -0.6956358184313065, phi_il: -1.533505645258965, phi_k_st: -0.24201253225029093, phi_k_sw: -0.40805648508285725, phi_a_st: 0.5341453061406187, phi_a_sw: 0.23607784672989168, dphi_b: 0.4693713513716107, dphi_il: -1.4402546681288237, DS: -0.10738406615028136, bias: 0.7975232421234217}
      stance_knee: {phi_k_st: -2.652662065846952, dphi_t_st: -0.37662272310781003, dphi_k_st: -2.0094312716940412, bias: 2.472521943849772}
      swing_knee: {phi_b: -0.4687939973382065, phi_il: 0.12689806370486467, phi_k_st: 0.07640982840381554, phi_k_sw: -0.22087572508938405, phi_a_st: -0.1809224736054439, phi_a_sw: -0.33802839020445613, dphi_t_st: -0.34782961138612156, dphi_il: -0.4786911864795207, dphi_k_sw: -0.4006407668215102, dphi_a_st: 0.12231322275060408, dphi_a_sw: -0.1565478792187636, bias: 0.16113317691716067}
      stance_ankle: {phi_k_sw: -0.9626240099630132, phi_a_st: -2.9616882662021093, phi_a_sw: 0.6698418890855562, dphi_a_st: -0.3010018841817963, dphi_a_sw: 1.0007566450919656, DS: -1.0066876692231452, bias: -0.39292493382188065}
      swing_ankle: {phi_il: -0.06930964404250765, phi_k_st: 0.16051049279974158, phi_a_sw: -0.4848888933065747, dphi_t_st: 0.27144905283242365, dphi_a_st: -0.17202416491859004, dphi_a_sw: -0.5840625796291037, DS: -0.41009680965121786, bias: 0.03561783769004976}
    init:
      upper_body: {phi_b: -1.3072571011408791, phi_t_st: -0.3304316649611978, phi_il: 0.1626304562215905, phi_k_st: 0.10247599692648529, phi_k_sw: 0.3313648943793718, phi_a_st: 0.06827014587062516, dphi_b: 0.7724372190918494, dphi_il: -0.16660068847918907, dphi_k_sw: 0.14721004975198443, bias: -0.2630616312292766}
      inter_leg: {phi_t_st: 0.07305956780985444, phi_il: -0.19481009706791355, phi_k_st: -0.01669567388670011, phi_k_sw: 0.1716692300113537, phi_a_st: -0.08587150813890336, phi_a_sw: -0.2120643494654154, dphi_b: -0.2755022321460796, dphi_il: 0.25796381669164503, DS: -0.28675154827256666, bias: 0.3219295664095487}
      stance_knee: {phi_k_st: 0.3979316556591199, dphi_t_st: 0.23127169409048137, dphi_k_st: 0.1722685786456905, bias: -0.05950842003777242}
      swing_knee: {phi_b: 0.20750475893726358, phi_il: -0.11818762198571947, phi_k_st: -0.13063010963018218, phi_k_sw: -0.0664959265507863, phi_a_st: 0.11750533502804268, phi_a_sw: 0.24497277962755046, dphi_t_st: 0.2964475790814363, dphi_il: -0.01960421706464984, dphi_k_sw: -0.524002919356618, dphi_a_st: -0.3370200306728452, dphi_a_sw: -0.14848509638042737, bias: 0.07899463172097758}
      stance_ankle: {phi_k_sw: 0.23292630465125744, phi_a_st: 0.20339159992383055, phi_a_sw: 0.34594218809960914, dphi_a_st: -0.5911813363766637, dphi_a_sw: 0.38816547507357935, DS: -0.39033275569100084, bias: 0.7649655785442736}
      swing_ankle: {phi_il: -0.09882221811929326, phi_k_st: -0.0001270826356695805, phi_a_sw: -0.27850035892307484, dphi_t_st: 0.05994237370446806, dphi_a_st: -0.12625327709485168, dphi_a_sw: -0.09626611997948768, DS: 0.1311680185962211, bias: -0.014340524534685137}

- generation: 776
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8887480253757626
    learning_rates: {upper_body: 1.0706951295364784, inter_leg: 0.7422093616012123, stance_knee: 1.0652307338841664, swing_knee: 0.38421467492555605, stance_ankle: 0.9031037637818872, swing_ankle: 0.5250866435283151}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6793203269206494, phi_t_st: 0.4132064545781776, phi_il: -0.4163836108114204, phi_k_st: -0.32502247154254504, phi_k_sw: -0.4877769483144743, phi_a_st: 0.42297628602004544, dphi_b: 1.8640496819988954, dphi_il: -0.38429608406724275, dphi_k_sw: 0.6150104984949633, bias: 0.7219931701472186}
      inter_leg: {phi_t_st: -0.6947501041079167, phi_il: -1.553376369936349, phi_k_st: -0.23504513013815018, phi_k_sw: -0.381774773081161, phi_a_st: 0.5360264372643501, phi_a_sw: 0.2234910594469274, dphi_b: 0.46470144663868246, dphi_il: -1.4390204328382816, DS: -0.09600745329648781, bias: 0.8077697816671718}
      stance_knee: {phi_k_st: -2.6973331046199625, dphi_t_st: -0.40181012258528803, dphi_k_st: -2.014075204402733, bias: 2.490276134544832}
      swing_knee: {phi_b: -0.46759742528659165, phi_il: 0.12811918695074662, phi_k_st: 0.06480343008112055, phi_k_sw: -0.22329731763730837, phi_a_st: -0.1532919213707837, phi_a_sw: -0.33838624425886166, dphi_t_st: -0.3501699153377457, dphi_il: -0.4865996366249557, dphi_k_sw: -0.3921930593421628, dphi_a_st: 0.11743469213484208, dphi_a_sw: -0.15236633747561937, bias: 0.15998498960630786}
      stance_ankle: {phi_k_sw: -0.9938661537080159, phi_a_st: -2.9395007671266797, phi_a_sw: 0.6673010574535956, dphi_a_st: -0.3297767097025442, dphi_a_sw: 0.9994265377901845, DS: -1.0291602712749535, bias: -0.29518117662079246}
      swing_ankle: {phi_il: -0.06806774261005781, phi_k_st: 0.16280053136339362, phi_a_sw: -0.5012195475369323, dphi_t_st: 0.27044642120406936, dphi_a_st: -0.17656259702092142, dphi_a_sw: -0.5801742806511423, DS: -0.4172895788087901, bias: 0.03725424363038642}
    init:
      upper_body: {phi_b: -1.3017594842506004, phi_t_st: -0.2783517694766325, phi_il: 0.14592113178798619, phi_k_st: 0.11360591543284336, phi_k_sw: 0.37896088030042174, phi_a_st: 0.043640131867949954, dphi_b: 0.8788365706717977, dphi_il: -0.13176764556697146, dphi_k_sw: 0.16491500804227535, bias: -0.25774214611771795}
      inter_leg: {phi_t_st: 0.03134848114227221, phi_il: -0.18195113276891065, phi_k_st: -0.010217380332433714, phi_k_sw: 0.17499721741300706, phi_a_st: -0.08184829205053584, phi_a_sw: -0.21900205237522213, dphi_b: -0.2619613835413856, dphi_il: 0.2784655729599947, DS: -0.26754976771892, bias: 0.29985456848698366}
      stance_knee: {phi_k_st: 0.3921694315751013, dphi_t_st: 0.2185303616208632, dphi_k_st: 0.16788742157602302, bias: -0.0875328097585199}
      swing_knee: {phi_b: 0.21352674418426762, phi_il: -0.12666205334710878, phi_k_st: -0.11620538330685214, phi_k_sw: -0.059719775812685345, phi_a_st: 0.09028255962271863, phi_a_sw: 0.2427518448934362, dphi_t_st: 0.29659808201207083, dphi_il: -0.022294943698840317, dphi_k_sw: -0.5290956989664776, dphi_a_st: -0.3353122566358263, dphi_a_sw: -0.15306703237197247, bias: 0.08383967030777068}
      stance_ankle: {phi_k_sw: 0.12123973752772363, phi_a_st: 0.18827735997505848, phi_a_sw: 0.3456101535658585, dphi_a_st: -0.669939153530841, dphi_a_sw: 0.3581636472455189, DS: -0.41569207499818495, bias: 0.7671844899947803}
      swing_ankle: {phi_il: -0.1039617860926246, phi_k_st: -0.00194229624426785, phi_a_sw: -0.2730225086000731, dphi_t_st: 0.052553173823257054, dphi_a_st: -0.11932044816430704, dphi_a_sw: -0.07189153655177348, DS: 0.12658773585549443, bias: -0.01466848238294578}

- generation: 777
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8887480253757626
    learning_rates: {upper_body: 1.0384118755087286, inter_leg: 0.7855956209244419, stance_knee: 1.0688222992987355, swing_knee: 0.35417881203560014, stance_ankle: 0.9031037637818872, swing_ankle: 0.5250866435283151}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6793203269206494, phi_t_st: 0.3984549628259138, phi_il: -0.4163836108114204, phi_k_st: -0.3425517827008727, phi_k_sw: -0.4702850637449139, phi_a_st: 0.463305222015817, dphi_b: 1.8640496819988954, dphi_il: -0.3752220422321599, dphi_k_sw: 0.5836060339606282, bias: 0.7219931701472186}
      inter_leg: {phi_t_st: -0.6947501041079167, phi_il: -1.553376369936349, phi_k_st: -0.23504513013815018, phi_k_sw: -0.381774773081161, phi_a_st: 0.5360264372643501, phi_a_sw: 0.2234910594469274, dphi_b: 0.5049570327159913, dphi_il: -1.4425980221799812, DS: -0.09600745329648781, bias: 0.8003198187160537}
      stance_knee: {phi_k_st: -2.6962641541181678, dphi_t_st: -0.40181012258528803, dphi_k_st: -2.014075204402733, bias: 2.5009588305098345}
      swing_knee: {phi_b: -0.46759742528659165, phi_il: 0.12703331513150382, phi_k_st: 0.06480343008112055, phi_k_sw: -0.22329731763730837, phi_a_st: -0.17575694993527402, phi_a_sw: -0.33838624425886166, dphi_t_st: -0.3501699153377457, dphi_il: -0.4784797240242454, dphi_k_sw: -0.3921930593421628, dphi_a_st: 0.12221826521582801, dphi_a_sw: -0.15236633747561937, bias: 0.15998498960630786}
      stance_ankle: {phi_k_sw: -0.9938661537080159, phi_a_st: -2.9395007671266797, phi_a_sw: 0.6673010574535956, dphi_a_st: -0.3306399087032813, dphi_a_sw: 0.9994265377901845, DS: -1.0291602712749535, bias: -0.29883395465469664}
      swing_ankle: {phi_il: -0.06806774261005781, phi_k_st: 0.1646353849112061, phi_a_sw: -0.5024224359596487, dphi_t_st: 0.27044642120406936, dphi_a_st: -0.16866879238223392, dphi_a_sw: -0.5801742806511423, DS: -0.4172895788087901, bias: 0.04375427682157605}
    init:
      upper_body: {phi_b: -1.3017594842506004, phi_t_st: -0.32021011652932185, phi_il: 0.14592113178798619, phi_k_st: 0.0815156857520328, phi_k_sw: 0.3457611257792983, phi_a_st: 0.05669167045503469, dphi_b: 0.8788365706717977, dphi_il: -0.14364495973277075, dphi_k_sw: 0.20219680729678388, bias: -0.25774214611771795}
      inter_leg: {phi_t_st: 0.03134848114227221, phi_il: -0.18195113276891065, phi_k_st: -0.010217380332433714, phi_k_sw: 0.17499721741300706, phi_a_st: -0.08184829205053584, phi_a_sw: -0.21900205237522213, dphi_b: -0.2502728784108254, dphi_il: 0.2740667608221728, DS: -0.26754976771892, bias: 0.3052299257177491}
      stance_knee: {phi_k_st: 0.40559359665186945, dphi_t_st: 0.2185303616208632, dphi_k_st: 0.16788742157602302, bias: -0.07559427930241448}
      swing_knee: {phi_b: 0.21352674418426762, phi_il: -0.13220041759697174, phi_k_st: -0.11620538330685214, phi_k_sw: -0.059719775812685345, phi_a_st: 0.13427044336270896, phi_a_sw: 0.2427518448934362, dphi_t_st: 0.29659808201207083, dphi_il: -0.02309677470929437, dphi_k_sw: -0.5290956989664776, dphi_a_st: -0.3383052951158232, dphi_a_sw: -0.15306703237197247, bias: 0.08383967030777068}
      stance_ankle: {phi_k_sw: 0.12123973752772363, phi_a_st: 0.18827735997505848, phi_a_sw: 0.3456101535658585, dphi_a_st: -0.6714919198847238, dphi_a_sw: 0.3581636472455189, DS: -0.41569207499818495, bias: 0.7752544743258521}
      swing_ankle: {phi_il: -0.1039617860926246, phi_k_st: -0.0031022599349584683, phi_a_sw: -0.26704937161460107, dphi_t_st: 0.052553173823257054, dphi_a_st: -0.11446398565656624, dphi_a_sw: -0.07189153655177348, DS: 0.12658773585549443, bias: -0.015546456974818228}

- generation: 778
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9572087890857879
    learning_rates: {upper_body: 1.0524834231175066, inter_leg: 0.8127873310462317, stance_knee: 1.070332053413671, swing_knee: 0.35513938704540154, stance_ankle: 0.9223335391288607, swing_ankle: 0.541868765589968}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6723390972741945, phi_t_st: 0.4204519807218013, phi_il: -0.3999414488228587, phi_k_st: -0.27275701346777464, phi_k_sw: -0.48471835624449555, phi_a_st: 0.5029652752340741, dphi_b: 1.888799452870475, dphi_il: -0.39745651323632575, dphi_k_sw: 0.5736459899134593, bias: 0.7109219011536353}
      inter_leg: {phi_t_st: -0.705735641229597, phi_il: -1.5525205164369038, phi_k_st: -0.24527234270638112, phi_k_sw: -0.3938372708234628, phi_a_st: 0.5425287379985518, phi_a_sw: 0.2159655043368575, dphi_b: 0.4621630245650656, dphi_il: -1.4374793262458283, DS: -0.09091507961029288, bias: 0.8165356025640367}
      stance_knee: {phi_k_st: -2.650212246333165, dphi_t_st: -0.3723096949812736, dphi_k_st: -1.9986638422992182, bias: 2.4829270977078126}
      swing_knee: {phi_b: -0.4637832365463709, phi_il: 0.1368756463237679, phi_k_st: 0.0687482019532224, phi_k_sw: -0.22670492553605928, phi_a_st: -0.16380450621180104, phi_a_sw: -0.35013503742522, dphi_t_st: -0.3390315108813282, dphi_il: -0.4743019934045652, dphi_k_sw: -0.3847922471407632, dphi_a_st: 0.12355032403845363, dphi_a_sw: -0.16683898583903023, bias: 0.15569006516633918}
      stance_ankle: {phi_k_sw: -0.9589143827687416, phi_a_st: -2.9611219983204475, phi_a_sw: 0.6696898785316728, dphi_a_st: -0.31273012765579244, dphi_a_sw: 1.0188817364896205, DS: -1.031251190691267, bias: -0.303820220790468}
      swing_ankle: {phi_il: -0.06781388005818026, phi_k_st: 0.15445146798502776, phi_a_sw: -0.4991835543273655, dphi_t_st: 0.2603818217708914, dphi_a_st: -0.158714893718851, dphi_a_sw: -0.5665365725217312, DS: -0.4122610259253452, bias: 0.053762400983394534}
    init:
      upper_body: {phi_b: -1.29578197882076, phi_t_st: -0.2780903000411732, phi_il: 0.15814277676144084, phi_k_st: 0.08550038446490953, phi_k_sw: 0.3334350089544991, phi_a_st: 0.0671390773745444, dphi_b: 0.9098207831367014, dphi_il: -0.1521263733050909, dphi_k_sw: 0.2126489696887248, bias: -0.23182131490042138}
      inter_leg: {phi_t_st: 0.0739265568970217, phi_il: -0.1828401824631545, phi_k_st: -0.013584591115494187, phi_k_sw: 0.1830068321817922, phi_a_st: -0.07841012078007567, phi_a_sw: -0.21731639460609184, dphi_b: -0.2892913573901593, dphi_il: 0.2622443412694231, DS: -0.2994122020246905, bias: 0.3036649174091237}
      stance_knee: {phi_k_st: 0.39987510674804794, dphi_t_st: 0.257466795089723, dphi_k_st: 0.1730875769359411, bias: -0.07784428668727066}
      swing_knee: {phi_b: 0.20711459076975386, phi_il: -0.11175490583640882, phi_k_st: -0.12969673370232696, phi_k_sw: -0.0637239387306781, phi_a_st: 0.09223089604664442, phi_a_sw: 0.24977497871698717, dphi_t_st: 0.2909296845772787, dphi_il: -0.029614236145460503, dphi_k_sw: -0.5175908820467663, dphi_a_st: -0.34154310452391146, dphi_a_sw: -0.1349337493139607, bias: 0.10095646719299939}
      stance_ankle: {phi_k_sw: 0.137458143019203, phi_a_st: 0.1913681420518832, phi_a_sw: 0.3401438520272964, dphi_a_st: -0.659868188682933, dphi_a_sw: 0.3687266027920117, DS: -0.38847987163664366, bias: 0.7622915961497408}
      swing_ankle: {phi_il: -0.1038016518569194, phi_k_st: 0.0021239924398197673, phi_a_sw: -0.27084058645966097, dphi_t_st: 0.062383690144543154, dphi_a_st: -0.11229859608933046, dphi_a_sw: -0.09927833853264462, DS: 0.12481374846487554, bias: -0.030373475132803324}

- generation: 779
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0009882691086607
    learning_rates: {upper_body: 1.0384118755087286, inter_leg: 0.7855956209244419, stance_knee: 1.0688222992987355, swing_knee: 0.35417881203560014, stance_ankle: 0.908147600490488, swing_ankle: 0.5444437763438335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6824769165391336, phi_t_st: 0.3984549628259138, phi_il: -0.4163836108114204, phi_k_st: -0.3363210719476554, phi_k_sw: -0.4702850637449139, phi_a_st: 0.463305222015817, dphi_b: 1.8640496819988954, dphi_il: -0.3752220422321599, dphi_k_sw: 0.6050493458632236, bias: 0.677295717725913}
      inter_leg: {phi_t_st: -0.6947501041079167, phi_il: -1.5366768957798167, phi_k_st: -0.23504513013815018, phi_k_sw: -0.3749829830217832, phi_a_st: 0.5360264372643501, phi_a_sw: 0.2234910594469274, dphi_b: 0.5049570327159913, dphi_il: -1.4425980221799812, DS: -0.10195888390151668, bias: 0.7980733924165092}
      stance_knee: {phi_k_st: -2.6562669553903544, dphi_t_st: -0.3772445103965884, dphi_k_st: -2.014075204402733, bias: 2.4692538534587487}
      swing_knee: {phi_b: -0.46759742528659165, phi_il: 0.12882294221219615, phi_k_st: 0.06480343008112055, phi_k_sw: -0.21811271096892282, phi_a_st: -0.17575694993527402, phi_a_sw: -0.33838624425886166, dphi_t_st: -0.3501699153377457, dphi_il: -0.47813535084783826, dphi_k_sw: -0.3935406909680246, dphi_a_st: 0.12543752105983227, dphi_a_sw: -0.1529624791307165, bias: 0.15998498960630786}
      stance_ankle: {phi_k_sw: -0.9742872778123768, phi_a_st: -2.9395007671266797, phi_a_sw: 0.6673010574535956, dphi_a_st: -0.3306399087032813, dphi_a_sw: 0.9994265377901845, DS: -1.0291602712749535, bias: -0.29883395465469664}
      swing_ankle: {phi_il: -0.07332638446628562, phi_k_st: 0.15783424536855983, phi_a_sw: -0.494173152170792, dphi_t_st: 0.25781828490620423, dphi_a_st: -0.16871266827066364, dphi_a_sw: -0.5663944153148603, DS: -0.4172895788087901, bias: 0.04375427682157605}
    init:
      upper_body: {phi_b: -1.2895442804941346, phi_t_st: -0.32021011652932185, phi_il: 0.14592113178798619, phi_k_st: 0.09711558396428815, phi_k_sw: 0.3457611257792983, phi_a_st: 0.05669167045503469, dphi_b: 0.8788365706717977, dphi_il: -0.14364495973277075, dphi_k_sw: 0.1584228070634952, bias: -0.23376688191869707}
      inter_leg: {phi_t_st: 0.03134848114227221, phi_il: -0.16274518776635888, phi_k_st: -0.010217380332433714, phi_k_sw: 0.18246511096654366, phi_a_st: -0.08184829205053584, phi_a_sw: -0.21900205237522213, dphi_b: -0.2502728784108254, dphi_il: 0.2740667608221728, DS: -0.2822849875331912, bias: 0.3229383474287208}
      stance_knee: {phi_k_st: 0.3766063564960932, dphi_t_st: 0.26687335381664123, dphi_k_st: 0.16788742157602302, bias: -0.050940399794503176}
      swing_knee: {phi_b: 0.21352674418426762, phi_il: -0.13153499914725963, phi_k_st: -0.11620538330685214, phi_k_sw: -0.06758102495123665, phi_a_st: 0.13427044336270896, phi_a_sw: 0.2427518448934362, dphi_t_st: 0.29659808201207083, dphi_il: -0.025710387832984245, dphi_k_sw: -0.5242205426401823, dphi_a_st: -0.3338150916384263, dphi_a_sw: -0.15042442314011878, bias: 0.08383967030777068}
      stance_ankle: {phi_k_sw: 0.11853505127878013, phi_a_st: 0.18827735997505848, phi_a_sw: 0.3456101535658585, dphi_a_st: -0.6714919198847238, dphi_a_sw: 0.3581636472455189, DS: -0.41569207499818495, bias: 0.7752544743258521}
      swing_ankle: {phi_il: -0.09756407655851011, phi_k_st: 4.717526800573479e-05, phi_a_sw: -0.29033241135539284, dphi_t_st: 0.05623647928359819, dphi_a_st: -0.13642551152748686, dphi_a_sw: -0.10038218310523017, DS: 0.12658773585549443, bias: -0.015546456974818228}

- generation: 780
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0009882691086607
    learning_rates: {upper_body: 1.0764940532238132, inter_leg: 0.7855956209244419, stance_knee: 1.0853739043398456, swing_knee: 0.35417881203560014, stance_ankle: 0.908147600490488, swing_ankle: 0.5444437763438335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6824769165391336, phi_t_st: 0.3984549628259138, phi_il: -0.4163836108114204, phi_k_st: -0.3363210719476554, phi_k_sw: -0.48854859481673013, phi_a_st: 0.4737248378832502, dphi_b: 1.8640496819988954, dphi_il: -0.4083986245528713, dphi_k_sw: 0.6050493458632236, bias: 0.677295717725913}
      inter_leg: {phi_t_st: -0.7026546483440754, phi_il: -1.5467996711482486, phi_k_st: -0.23504513013815018, phi_k_sw: -0.3816548619520551, phi_a_st: 0.5369482094536036, phi_a_sw: 0.2234910594469274, dphi_b: 0.5080782404339308, dphi_il: -1.4425980221799812, DS: -0.10195888390151668, bias: 0.7980733924165092}
      stance_knee: {phi_k_st: -2.6562669553903544, dphi_t_st: -0.3772445103965884, dphi_k_st: -2.014075204402733, bias: 2.4692538534587487}
      swing_knee: {phi_b: -0.46759742528659165, phi_il: 0.12882294221219615, phi_k_st: 0.06728947088425861, phi_k_sw: -0.21811271096892282, phi_a_st: -0.1555150427436696, phi_a_sw: -0.3461045071445945, dphi_t_st: -0.3501699153377457, dphi_il: -0.4767933404576763, dphi_k_sw: -0.3935406909680246, dphi_a_st: 0.12543752105983227, dphi_a_sw: -0.1529624791307165, bias: 0.15590209724539214}
      stance_ankle: {phi_k_sw: -0.9617731764066073, phi_a_st: -2.9728957964588494, phi_a_sw: 0.6673010574535956, dphi_a_st: -0.3306399087032813, dphi_a_sw: 1.011441128811422, DS: -1.0291602712749535, bias: -0.29883395465469664}
      swing_ankle: {phi_il: -0.07332638446628562, phi_k_st: 0.15783424536855983, phi_a_sw: -0.49623229379100947, dphi_t_st: 0.25781828490620423, dphi_a_st: -0.17049042702676456, dphi_a_sw: -0.5771308097663711, DS: -0.4157358360472068, bias: 0.04122478500995288}
    init:
      upper_body: {phi_b: -1.2895442804941346, phi_t_st: -0.32021011652932185, phi_il: 0.14592113178798619, phi_k_st: 0.09711558396428815, phi_k_sw: 0.3470275083817213, phi_a_st: 0.045834282911597315, dphi_b: 0.8788365706717977, dphi_il: -0.132445376250727, dphi_k_sw: 0.1584228070634952, bias: -0.23376688191869707}
      inter_leg: {phi_t_st: 0.07074009872447215, phi_il: -0.15372428666823593, phi_k_st: -0.010217380332433714, phi_k_sw: 0.17765748181457497, phi_a_st: -0.09803084374309332, phi_a_sw: -0.21900205237522213, dphi_b: -0.24867945526568414, dphi_il: 0.2740667608221728, DS: -0.2822849875331912, bias: 0.3229383474287208}
      stance_knee: {phi_k_st: 0.3766063564960932, dphi_t_st: 0.26687335381664123, dphi_k_st: 0.16788742157602302, bias: -0.050940399794503176}
      swing_knee: {phi_b: 0.21352674418426762, phi_il: -0.13153499914725963, phi_k_st: -0.12001566572710726, phi_k_sw: -0.06758102495123665, phi_a_st: 0.08753705176769437, phi_a_sw: 0.24437630383016304, dphi_t_st: 0.29659808201207083, dphi_il: -0.02652565768592562, dphi_k_sw: -0.5242205426401823, dphi_a_st: -0.3338150916384263, dphi_a_sw: -0.15042442314011878, bias: 0.08179194665328805}
      stance_ankle: {phi_k_sw: 0.10685910862128384, phi_a_st: 0.11265964147826144, phi_a_sw: 0.3456101535658585, dphi_a_st: -0.6714919198847238, dphi_a_sw: 0.36903863240938317, DS: -0.41569207499818495, bias: 0.7752544743258521}
      swing_ankle: {phi_il: -0.09756407655851011, phi_k_st: 4.717526800573479e-05, phi_a_sw: -0.29285881533027247, dphi_t_st: 0.05623647928359819, dphi_a_st: -0.13185959146246293, dphi_a_sw: -0.09769027357776248, DS: 0.1340206781239737, bias: -0.01350081793869581}

- generation: 781
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0111381482930129
    learning_rates: {upper_body: 1.06698815816473, inter_leg: 0.785286215881875, stance_knee: 1.0899346344178906, swing_knee: 0.3960341637792325, stance_ankle: 0.924206967218028, swing_ankle: 0.5462266281282647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6936719563377052, phi_t_st: 0.3929287993342845, phi_il: -0.43592443021281335, phi_k_st: -0.3114917726701946, phi_k_sw: -0.4785795575956583, phi_a_st: 0.4726739962279831, dphi_b: 1.909623187693661, dphi_il: -0.379628883573488, dphi_k_sw: 0.6131791751402478, bias: 0.6847716991133627}
      inter_leg: {phi_t_st: -0.7225845765500699, phi_il: -1.5340432640771238, phi_k_st: -0.2339814207136748, phi_k_sw: -0.37070545724430454, phi_a_st: 0.5391136068446343, phi_a_sw: 0.19969998601126895, dphi_b: 0.5006607752840507, dphi_il: -1.4595286817099502, DS: -0.10477469962779803, bias: 0.7864852295024773}
      stance_knee: {phi_k_st: -2.654736415583223, dphi_t_st: -0.35357690905486766, dphi_k_st: -2.011999232446636, bias: 2.49104772971925}
      swing_knee: {phi_b: -0.47647967140681735, phi_il: 0.12937894651337772, phi_k_st: 0.06403560180885301, phi_k_sw: -0.21822286893968182, phi_a_st: -0.16227266299476964, phi_a_sw: -0.3402208438279785, dphi_t_st: -0.3392530720948312, dphi_il: -0.48218980271229045, dphi_k_sw: -0.3940400135884241, dphi_a_st: 0.12027704381113753, dphi_a_sw: -0.15405732244176226, bias: 0.1589205512088489}
      stance_ankle: {phi_k_sw: -0.9450409283190756, phi_a_st: -2.9600538130255134, phi_a_sw: 0.6764449688393308, dphi_a_st: -0.3263710070132648, dphi_a_sw: 1.0044724782006735, DS: -1.0308570172420355, bias: -0.3008174830477317}
      swing_ankle: {phi_il: -0.07936760097928153, phi_k_st: 0.15929685656857853, phi_a_sw: -0.48801418151893744, dphi_t_st: 0.2605918906252182, dphi_a_st: -0.15644080768353066, dphi_a_sw: -0.5690199310337846, DS: -0.41145447299892735, bias: 0.054211931867057556}
    init:
      upper_body: {phi_b: -1.293118589316146, phi_t_st: -0.2892634885612773, phi_il: 0.21145220785593546, phi_k_st: 0.08588492078648993, phi_k_sw: 0.32128167596086865, phi_a_st: 0.05847432561391562, dphi_b: 0.8953809375106058, dphi_il: -0.12372989248495145, dphi_k_sw: 0.16534249032898157, bias: -0.234558611138558}
      inter_leg: {phi_t_st: 0.08051165506756361, phi_il: -0.1605226034729676, phi_k_st: 0.002354589704688807, phi_k_sw: 0.18723761054964005, phi_a_st: -0.06795383549206718, phi_a_sw: -0.2053416108091504, dphi_b: -0.24228438525034815, dphi_il: 0.2478186197828529, DS: -0.26934539753672093, bias: 0.32795144569459944}
      stance_knee: {phi_k_st: 0.39979207328425426, dphi_t_st: 0.2409578846404564, dphi_k_st: 0.1808137917014062, bias: -0.08891885609703457}
      swing_knee: {phi_b: 0.18524646943481962, phi_il: -0.13176173945806893, phi_k_st: -0.12261945231823912, phi_k_sw: -0.06435598101716902, phi_a_st: 0.10510723103007406, phi_a_sw: 0.24559160950946002, dphi_t_st: 0.30461693415420477, dphi_il: -0.02282937905104855, dphi_k_sw: -0.5323281083897619, dphi_a_st: -0.3315585365104922, dphi_a_sw: -0.14086760361365155, bias: 0.08621637726440412}
      stance_ankle: {phi_k_sw: 0.2216441184489165, phi_a_st: 0.10164439079004847, phi_a_sw: 0.3461927475008226, dphi_a_st: -0.6630617777588914, dphi_a_sw: 0.3648159669919152, DS: -0.3910274664615016, bias: 0.7657869885030603}
      swing_ankle: {phi_il: -0.08917887083476167, phi_k_st: -0.002970932297601819, phi_a_sw: -0.28542364596606024, dphi_t_st: 0.05253381323395825, dphi_a_st: -0.11310233710242502, dphi_a_sw: -0.09774790276257116, DS: 0.14526981034856565, bias: -0.01925284825585262}

- generation: 782
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0060604787506748
    learning_rates: {upper_body: 1.0450956553792967, inter_leg: 0.8059872413795226, stance_knee: 1.0878964870698422, swing_knee: 0.35936309549369, stance_ankle: 0.9032837838542567, swing_ankle: 0.5499919167008694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6877108951089015, phi_t_st: 0.38932975108284296, phi_il: -0.4154555365248147, phi_k_st: -0.33869415161057104, phi_k_sw: -0.4860974216115348, phi_a_st: 0.44707299593541294, dphi_b: 1.8932748062965545, dphi_il: -0.40179520537847124, dphi_k_sw: 0.6108279678798103, bias: 0.7030958988312607}
      inter_leg: {phi_t_st: -0.6985501489824784, phi_il: -1.5319626899218575, phi_k_st: -0.23841679016252076, phi_k_sw: -0.4030479242123671, phi_a_st: 0.5698949160706747, phi_a_sw: 0.20636922445077913, dphi_b: 0.4544711804400817, dphi_il: -1.4426212025918337, DS: -0.10404028622687607, bias: 0.7885457559023135}
      stance_knee: {phi_k_st: -2.651728967826698, dphi_t_st: -0.37243981818900657, dphi_k_st: -1.9681987640422103, bias: 2.5057224664394426}
      swing_knee: {phi_b: -0.4758865425202352, phi_il: 0.13519714368897864, phi_k_st: 0.06234177281603054, phi_k_sw: -0.21685091776512172, phi_a_st: -0.15901258938122237, phi_a_sw: -0.35757383338704857, dphi_t_st: -0.34712286988170077, dphi_il: -0.47589018976633746, dphi_k_sw: -0.3934833084672742, dphi_a_st: 0.12257519985559168, dphi_a_sw: -0.15789148650303764, bias: 0.16756051528196453}
      stance_ankle: {phi_k_sw: -0.9605232146741207, phi_a_st: -2.956007540931157, phi_a_sw: 0.6715993211799963, dphi_a_st: -0.32255617532269304, dphi_a_sw: 0.9839650324980497, DS: -1.0130631098022742, bias: -0.302563051658474}
      swing_ankle: {phi_il: -0.06674236546716653, phi_k_st: 0.1582528258466121, phi_a_sw: -0.4988795744512726, dphi_t_st: 0.2598425943484061, dphi_a_st: -0.17032635473520127, dphi_a_sw: -0.5684263059907688, DS: -0.4109920868273095, bias: 0.04356374514584613}
    init:
      upper_body: {phi_b: -1.300829781851752, phi_t_st: -0.31710313333085144, phi_il: 0.16914173272711863, phi_k_st: 0.10129549063315513, phi_k_sw: 0.32748831728515854, phi_a_st: 0.058376432574067, dphi_b: 0.7800692885629654, dphi_il: -0.1606403246846775, dphi_k_sw: 0.16318861609685983, bias: -0.2442500125952722}
      inter_leg: {phi_t_st: 0.08036460346234565, phi_il: -0.1678356212292711, phi_k_st: -0.030208722058316814, phi_k_sw: 0.1662190897878938, phi_a_st: -0.07674258200321984, phi_a_sw: -0.21445423646926282, dphi_b: -0.2867383726881927, dphi_il: 0.26892005202268787, DS: -0.29557443892147783, bias: 0.3198838862725695}
      stance_knee: {phi_k_st: 0.37772582268436045, dphi_t_st: 0.28308558554337104, dphi_k_st: 0.16826701516127582, bias: -0.08450196123132328}
      swing_knee: {phi_b: 0.19825094371041266, phi_il: -0.10861636929340068, phi_k_st: -0.12085232816833404, phi_k_sw: -0.06416527920739039, phi_a_st: 0.09148229088538869, phi_a_sw: 0.22984102370552434, dphi_t_st: 0.3015693297249291, dphi_il: -0.02560668106790962, dphi_k_sw: -0.5330086056279338, dphi_a_st: -0.33770289671028253, dphi_a_sw: -0.15265757495449284, bias: 0.08780649992487362}
      stance_ankle: {phi_k_sw: 0.11509081376651933, phi_a_st: 0.17557942753822312, phi_a_sw: 0.3550421322329053, dphi_a_st: -0.6903440326711431, dphi_a_sw: 0.3555746021667446, DS: -0.3860624142222741, bias: 0.7693749031050047}
      swing_ankle: {phi_il: -0.09857896505072834, phi_k_st: 0.005577558616583988, phi_a_sw: -0.2857954278132088, dphi_t_st: 0.039390140385629435, dphi_a_st: -0.14401871959064655, dphi_a_sw: -0.09838663129101792, DS: 0.14151144007603833, bias: -0.007458019101090673}

- generation: 783
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9884117264732483
    learning_rates: {upper_body: 1.0505633929367337, inter_leg: 0.7873417373156697, stance_knee: 1.0693090159958607, swing_knee: 0.35654854708986716, stance_ankle: 0.9286158885400306, swing_ankle: 0.5465195258009834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6842210041126495, phi_t_st: 0.3977299489529851, phi_il: -0.39190994365512405, phi_k_st: -0.3091088207488002, phi_k_sw: -0.47608301848463463, phi_a_st: 0.45802630463891164, dphi_b: 1.8729695249243068, dphi_il: -0.38329327519741163, dphi_k_sw: 0.6031952628289486, bias: 0.6649534847726677}
      inter_leg: {phi_t_st: -0.7055731346345994, phi_il: -1.5567558055228425, phi_k_st: -0.2406996285650848, phi_k_sw: -0.3913205076728413, phi_a_st: 0.5346658365549501, phi_a_sw: 0.2172539524704562, dphi_b: 0.49673209392120116, dphi_il: -1.4355359823401532, DS: -0.08700337521537149, bias: 0.7988855686968747}
      stance_knee: {phi_k_st: -2.679937853525556, dphi_t_st: -0.3711681746974887, dphi_k_st: -2.0304454794642606, bias: 2.4981855928809216}
      swing_knee: {phi_b: -0.47688150872896595, phi_il: 0.13688457325737036, phi_k_st: 0.06325191307594893, phi_k_sw: -0.22973756832038678, phi_a_st: -0.15554769075990849, phi_a_sw: -0.3461038367880638, dphi_t_st: -0.35021054346022734, dphi_il: -0.48351277560663625, dphi_k_sw: -0.38831960204862354, dphi_a_st: 0.10996957350648565, dphi_a_sw: -0.16700836148928147, bias: 0.1571316882511281}
      stance_ankle: {phi_k_sw: -0.9632099868278156, phi_a_st: -2.9524387287626275, phi_a_sw: 0.6625875753512871, dphi_a_st: -0.33642908631664914, dphi_a_sw: 0.9829546547492721, DS: -0.9988528663434689, bias: -0.28400007336058775}
      swing_ankle: {phi_il: -0.08107819418457217, phi_k_st: 0.15863321103650793, phi_a_sw: -0.4984688372956385, dphi_t_st: 0.25890109046026705, dphi_a_st: -0.16914495541043592, dphi_a_sw: -0.5881581124422836, DS: -0.41127748978804735, bias: 0.045658017556868}
    init:
      upper_body: {phi_b: -1.3022729142764242, phi_t_st: -0.27114324808833795, phi_il: 0.18661080501064034, phi_k_st: 0.10287105306333634, phi_k_sw: 0.3363035392604868, phi_a_st: 0.06150644976811436, dphi_b: 0.8221577526003031, dphi_il: -0.14743813254181337, dphi_k_sw: 0.1635449502363948, bias: -0.2470924598414011}
      inter_leg: {phi_t_st: 0.06878693282442928, phi_il: -0.16326765336681925, phi_k_st: -0.009497480615936842, phi_k_sw: 0.1762307808182966, phi_a_st: -0.09112319653254161, phi_a_sw: -0.21528210416863394, dphi_b: -0.26118458911295034, dphi_il: 0.27242615987111585, DS: -0.28967281982051474, bias: 0.321095776209458}
      stance_knee: {phi_k_st: 0.3824736083318658, dphi_t_st: 0.2754687745432746, dphi_k_st: 0.16979596875008793, bias: -0.08149852584377802}
      swing_knee: {phi_b: 0.19947623577569237, phi_il: -0.1082045332171509, phi_k_st: -0.11844374558505903, phi_k_sw: -0.07603050672625981, phi_a_st: 0.08858186479452854, phi_a_sw: 0.23801269638675243, dphi_t_st: 0.3037288976958786, dphi_il: -0.028284101092527235, dphi_k_sw: -0.5267652584350082, dphi_a_st: -0.33705739080309743, dphi_a_sw: -0.13875759758107803, bias: 0.06843879546722328}
      stance_ankle: {phi_k_sw: 0.11089560681152713, phi_a_st: 0.1882227940614629, phi_a_sw: 0.3102833936968152, dphi_a_st: -0.6677975917622487, dphi_a_sw: 0.35512572030628714, DS: -0.37143797633688186, bias: 0.7902154879821749}
      swing_ankle: {phi_il: -0.09791027438314195, phi_k_st: -0.009707040423290373, phi_a_sw: -0.26713914549992834, dphi_t_st: 0.04009075022755073, dphi_a_st: -0.1447667235055931, dphi_a_sw: -0.07990093920902738, DS: 0.12886580564746458, bias: -0.02533383532580215}

- generation: 784
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0815978355764628
    learning_rates: {upper_body: 1.0419330762892647, inter_leg: 0.822050412583679, stance_knee: 1.0861971193191569, swing_knee: 0.35935439328371943, stance_ankle: 0.8909869757399971, swing_ankle: 0.553491250339423}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6952285473508286, phi_t_st: 0.38922552403897426, phi_il: -0.4317709600078081, phi_k_st: -0.34277604687619945, phi_k_sw: -0.4863809397862083, phi_a_st: 0.4816290495836982, dphi_b: 1.8881511515205096, dphi_il: -0.3978297779014166, dphi_k_sw: 0.5914801052439342, bias: 0.6963911027931206}
      inter_leg: {phi_t_st: -0.7069240238799522, phi_il: -1.538853454619557, phi_k_st: -0.2414349717679744, phi_k_sw: -0.40729360575968393, phi_a_st: 0.5256312687588143, phi_a_sw: 0.20608841418660961, dphi_b: 0.47305800342814974, dphi_il: -1.4451570144857289, DS: -0.09195598764864465, bias: 0.8192419839687505}
      stance_knee: {phi_k_st: -2.6439451752476613, dphi_t_st: -0.3727381108977252, dphi_k_st: -1.967374891736996, bias: 2.487185819900808}
      swing_knee: {phi_b: -0.477280402553085, phi_il: 0.13604941530171988, phi_k_st: 0.06135943774220829, phi_k_sw: -0.2206368316314833, phi_a_st: -0.17405173004243216, phi_a_sw: -0.3531946628246114, dphi_t_st: -0.34945827788379014, dphi_il: -0.47625702626669725, dphi_k_sw: -0.39322526066869284, dphi_a_st: 0.12338070851104732, dphi_a_sw: -0.16090919090332717, bias: 0.15781814217700582}
      stance_ankle: {phi_k_sw: -0.95536213831408, phi_a_st: -2.9741575742229247, phi_a_sw: 0.6703411607797778, dphi_a_st: -0.3295219133209851, dphi_a_sw: 0.9833908143794705, DS: -1.016803301550569, bias: -0.33373715143718663}
      swing_ankle: {phi_il: -0.07928108716980177, phi_k_st: 0.16013335181797678, phi_a_sw: -0.4990755311690435, dphi_t_st: 0.26671637826958533, dphi_a_st: -0.1639893775481224, dphi_a_sw: -0.5928244994095079, DS: -0.41296143321557843, bias: 0.04902470281170728}
    init:
      upper_body: {phi_b: -1.2661441865569119, phi_t_st: -0.2820047696223879, phi_il: 0.17164903935458942, phi_k_st: 0.09490199200643773, phi_k_sw: 0.3244558935090283, phi_a_st: 0.059207466064361475, dphi_b: 0.9218211120926715, dphi_il: -0.15958714297700524, dphi_k_sw: 0.18110478423873214, bias: -0.24746945939732773}
      inter_leg: {phi_t_st: 0.07811979024524589, phi_il: -0.1730209426559708, phi_k_st: -0.032468888629215695, phi_k_sw: 0.14898413895801632, phi_a_st: -0.09800637491875493, phi_a_sw: -0.2130256083007637, dphi_b: -0.23025531355069495, dphi_il: 0.2712757990690549, DS: -0.28705560246123046, bias: 0.29394876716399904}
      stance_knee: {phi_k_st: 0.3678881509564579, dphi_t_st: 0.2807429014784931, dphi_k_st: 0.1693283332055311, bias: -0.09040894226180768}
      swing_knee: {phi_b: 0.19715063120302645, phi_il: -0.11318734334297287, phi_k_st: -0.123135805365728, phi_k_sw: -0.06363713801638303, phi_a_st: 0.1352727718617584, phi_a_sw: 0.23438385357860836, dphi_t_st: 0.29237506622900666, dphi_il: -0.029579480997046215, dphi_k_sw: -0.5295093118880673, dphi_a_st: -0.3373762687277153, dphi_a_sw: -0.15392833247175006, bias: 0.0754789548550692}
      stance_ankle: {phi_k_sw: 0.10863110433533134, phi_a_st: 0.11407452685321667, phi_a_sw: 0.34383627725590343, dphi_a_st: -0.6904357348143165, dphi_a_sw: 0.358942686091405, DS: -0.3899260218034643, bias: 0.7867966452219227}
      swing_ankle: {phi_il: -0.09098523737798153, phi_k_st: 0.0038408040807820683, phi_a_sw: -0.2888502913706653, dphi_t_st: 0.04690592153548391, dphi_a_st: -0.14628094204775846, dphi_a_sw: -0.08008348634590477, DS: 0.13307222035636102, bias: -0.008683556312002943}

- generation: 785
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9338615022641831
    learning_rates: {upper_body: 1.0362300536782796, inter_leg: 0.8147751618182539, stance_knee: 1.0879032626976806, swing_knee: 0.3464944343285688, stance_ankle: 0.9144669916681114, swing_ankle: 0.5224672261333178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.708558882634549, phi_t_st: 0.3939108822707195, phi_il: -0.46645908002671094, phi_k_st: -0.31326980490721373, phi_k_sw: -0.4714987792353146, phi_a_st: 0.48913199315305367, dphi_b: 1.9022139490280665, dphi_il: -0.4169756902564826, dphi_k_sw: 0.5971119327996547, bias: 0.7158629923206418}
      inter_leg: {phi_t_st: -0.7203680353931177, phi_il: -1.5417196024299162, phi_k_st: -0.23463149603800512, phi_k_sw: -0.3808535914961995, phi_a_st: 0.5307908921415098, phi_a_sw: 0.2066561056266973, dphi_b: 0.4888677895647816, dphi_il: -1.3896443394832623, DS: -0.09912462266417131, bias: 0.7989772510680829}
      stance_knee: {phi_k_st: -2.6700111901208254, dphi_t_st: -0.38204158364165963, dphi_k_st: -2.0116544686841484, bias: 2.49012392690644}
      swing_knee: {phi_b: -0.47103842309622523, phi_il: 0.12972829395436242, phi_k_st: 0.06810564237113295, phi_k_sw: -0.22514206670223655, phi_a_st: -0.16237891008074903, phi_a_sw: -0.3487424903608771, dphi_t_st: -0.3518161513600177, dphi_il: -0.4754710501563809, dphi_k_sw: -0.3986345101020299, dphi_a_st: 0.12409613850275901, dphi_a_sw: -0.15270739523831378, bias: 0.15695414786186562}
      stance_ankle: {phi_k_sw: -0.954744712945861, phi_a_st: -2.9587793316602142, phi_a_sw: 0.6928078507674356, dphi_a_st: -0.34418714447840837, dphi_a_sw: 0.9750240055475016, DS: -1.0060391775631963, bias: -0.372550879312935}
      swing_ankle: {phi_il: -0.0802522460088536, phi_k_st: 0.1670249381492159, phi_a_sw: -0.4938707406394077, dphi_t_st: 0.2617068481680737, dphi_a_st: -0.16481039893894933, dphi_a_sw: -0.5901317725609795, DS: -0.41143056193963856, bias: 0.048747198688189226}
    init:
      upper_body: {phi_b: -1.2804624704170005, phi_t_st: -0.27665355120294144, phi_il: 0.15779069179078112, phi_k_st: 0.11072846722280441, phi_k_sw: 0.3453420499135388, phi_a_st: 0.06559226343998023, dphi_b: 0.9144700198187675, dphi_il: -0.1500268138353813, dphi_k_sw: 0.15962126803852997, bias: -0.2363899617512673}
      inter_leg: {phi_t_st: 0.03634174589163057, phi_il: -0.18903864680739657, phi_k_st: -0.00390881177789813, phi_k_sw: 0.20093967924361464, phi_a_st: -0.08754804396719977, phi_a_sw: -0.21419818165298551, dphi_b: -0.2697811722813621, dphi_il: 0.2722650647038859, DS: -0.27805487197616463, bias: 0.3196172499660369}
      stance_knee: {phi_k_st: 0.38155294521074873, dphi_t_st: 0.23993423759475774, dphi_k_st: 0.12192453424807492, bias: -0.07158582936822402}
      swing_knee: {phi_b: 0.20601414942640184, phi_il: -0.1307266375982556, phi_k_st: -0.11685889153525691, phi_k_sw: -0.06620354982710996, phi_a_st: 0.10513280810202566, phi_a_sw: 0.23975239864793377, dphi_t_st: 0.30486294418365334, dphi_il: -0.020186045888398743, dphi_k_sw: -0.5202615655557108, dphi_a_st: -0.33897993675480614, dphi_a_sw: -0.15853213490406812, bias: 0.06492753367779029}
      stance_ankle: {phi_k_sw: 0.1292034941418241, phi_a_st: 0.18804619281236726, phi_a_sw: 0.3322747370217611, dphi_a_st: -0.6711682701437233, dphi_a_sw: 0.3749378582515106, DS: -0.3985545611586332, bias: 0.7712091699799137}
      swing_ankle: {phi_il: -0.10554327921179199, phi_k_st: -0.0012301310040090723, phi_a_sw: -0.2625803855532551, dphi_t_st: 0.04518438062458321, dphi_a_st: -0.11590755488095508, dphi_a_sw: -0.09968435883988133, DS: 0.13340470511901523, bias: -0.03683398707546228}

- generation: 786
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0628281842092688
    learning_rates: {upper_body: 1.043134869999511, inter_leg: 0.7857258932789505, stance_knee: 1.0628096187553537, swing_knee: 0.33875970579096304, stance_ankle: 0.92017352928604, swing_ankle: 0.5558844586692402}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6777066083827068, phi_t_st: 0.3972146534848994, phi_il: -0.40390323563445546, phi_k_st: -0.3175722614694884, phi_k_sw: -0.4838159565624842, phi_a_st: 0.48414932309670505, dphi_b: 1.9139386495712098, dphi_il: -0.39966863394974317, dphi_k_sw: 0.6108110966028221, bias: 0.7055088086045274}
      inter_leg: {phi_t_st: -0.7199047528744296, phi_il: -1.5356484606975032, phi_k_st: -0.24102633792805514, phi_k_sw: -0.388141696432453, phi_a_st: 0.5784553389916912, phi_a_sw: 0.21042136948542933, dphi_b: 0.4662348859193629, dphi_il: -1.4432834276404447, DS: -0.11703942733325573, bias: 0.7936765287251307}
      stance_knee: {phi_k_st: -2.650544303558848, dphi_t_st: -0.3743980471782272, dphi_k_st: -2.0040796817397726, bias: 2.494041294830104}
      swing_knee: {phi_b: -0.46974297329852915, phi_il: 0.13531768381156922, phi_k_st: 0.06985510924208922, phi_k_sw: -0.22829101968353094, phi_a_st: -0.1598635360219365, phi_a_sw: -0.35609785069154554, dphi_t_st: -0.3429826801245171, dphi_il: -0.48145306908077706, dphi_k_sw: -0.39654539585532994, dphi_a_st: 0.1238681484797623, dphi_a_sw: -0.15682198742507264, bias: 0.16368091890020725}
      stance_ankle: {phi_k_sw: -0.9580923534715663, phi_a_st: -2.9370610791633096, phi_a_sw: 0.6765951153309243, dphi_a_st: -0.30937654614988513, dphi_a_sw: 0.9908203809288234, DS: -0.9846584112271556, bias: -0.3807676937371464}
      swing_ankle: {phi_il: -0.0777913557316121, phi_k_st: 0.1583261366651798, phi_a_sw: -0.5030817536666252, dphi_t_st: 0.2492794521394873, dphi_a_st: -0.16356389100238158, dphi_a_sw: -0.5824035810617297, DS: -0.41237367021757626, bias: 0.0412093467326402}
    init:
      upper_body: {phi_b: -1.3127845442498578, phi_t_st: -0.31077869858835017, phi_il: 0.19867929355879255, phi_k_st: 0.08913809650673221, phi_k_sw: 0.34705082330378834, phi_a_st: 0.05768126852481714, dphi_b: 0.8953194517969781, dphi_il: -0.1473128118274865, dphi_k_sw: 0.15523943140764143, bias: -0.23428963852902276}
      inter_leg: {phi_t_st: 0.04240810180728938, phi_il: -0.15234459772023828, phi_k_st: -0.013433201844819456, phi_k_sw: 0.2154217692797103, phi_a_st: -0.08993230000811062, phi_a_sw: -0.2296280080523151, dphi_b: -0.2815736365726524, dphi_il: 0.28388798450517627, DS: -0.29726174286524515, bias: 0.30646916035060895}
      stance_knee: {phi_k_st: 0.37454637732711193, dphi_t_st: 0.2607065947956628, dphi_k_st: 0.17781247137786937, bias: -0.07419694942324788}
      swing_knee: {phi_b: 0.2183907962777831, phi_il: -0.12650689621379235, phi_k_st: -0.11419134533300593, phi_k_sw: -0.05871881475327181, phi_a_st: 0.08967091450807327, phi_a_sw: 0.22835470220504597, dphi_t_st: 0.3006863609451455, dphi_il: -0.022346840688117393, dphi_k_sw: -0.5315553066131009, dphi_a_st: -0.3353958341533045, dphi_a_sw: -0.16060872664972217, bias: 0.08860320025602371}
      stance_ankle: {phi_k_sw: 0.11152907248998684, phi_a_st: 0.162170745839541, phi_a_sw: 0.3482207435145889, dphi_a_st: -0.7011339409037256, dphi_a_sw: 0.34448219592800194, DS: -0.36858540287766695, bias: 0.7708000062244864}
      swing_ankle: {phi_il: -0.10143686640930534, phi_k_st: -0.004921830313799082, phi_a_sw: -0.26909713338901203, dphi_t_st: 0.05784496054085698, dphi_a_st: -0.11289517561823814, dphi_a_sw: -0.10343026611503643, DS: 0.13579926751118332, bias: -0.0037893259925403378}

- generation: 787
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9881333527162643
    learning_rates: {upper_body: 1.0263145578430943, inter_leg: 0.801459037268664, stance_knee: 1.0866450278890765, swing_knee: 0.3453991561101502, stance_ankle: 0.9073619993654942, swing_ankle: 0.5245724547518746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6684272006132774, phi_t_st: 0.3998070041393769, phi_il: -0.46853083195528916, phi_k_st: -0.3147637957640374, phi_k_sw: -0.4919481853095742, phi_a_st: 0.475389649453273, dphi_b: 1.9075993741112676, dphi_il: -0.411750575153799, dphi_k_sw: 0.618865361957657, bias: 0.7194878435922938}
      inter_leg: {phi_t_st: -0.7232288687499089, phi_il: -1.555794545169467, phi_k_st: -0.2395973391824436, phi_k_sw: -0.39358777313989857, phi_a_st: 0.5247341221681566, phi_a_sw: 0.20592913397925447, dphi_b: 0.48637554145098405, dphi_il: -1.3949974263638876, DS: -0.104508840150546, bias: 0.8047339882612151}
      stance_knee: {phi_k_st: -2.6641355850439736, dphi_t_st: -0.3939599953909994, dphi_k_st: -1.9698009552899236, bias: 2.49520385693193}
      swing_knee: {phi_b: -0.47222457265910117, phi_il: 0.13432453402463185, phi_k_st: 0.06046445838042499, phi_k_sw: -0.22343644953407962, phi_a_st: -0.17047054591990535, phi_a_sw: -0.34855304962296463, dphi_t_st: -0.34776777122407415, dphi_il: -0.47380028184946543, dphi_k_sw: -0.39635500849739097, dphi_a_st: 0.12404404999548231, dphi_a_sw: -0.1527371359001709, bias: 0.15957528080203506}
      stance_ankle: {phi_k_sw: -0.960322937739167, phi_a_st: -2.934769548493871, phi_a_sw: 0.6902105927611625, dphi_a_st: -0.3565317130676107, dphi_a_sw: 0.9920155845682702, DS: -0.9911945094388703, bias: -0.35608249363924355}
      swing_ankle: {phi_il: -0.07534769912125278, phi_k_st: 0.17016294843568497, phi_a_sw: -0.5018415760063921, dphi_t_st: 0.2596485190699374, dphi_a_st: -0.16122665709213277, dphi_a_sw: -0.5940497124139597, DS: -0.40544655312973793, bias: 0.045272641047001426}
    init:
      upper_body: {phi_b: -1.3043005519362902, phi_t_st: -0.26979038685127077, phi_il: 0.14426010476956158, phi_k_st: 0.11675635507263987, phi_k_sw: 0.3782160165766593, phi_a_st: 0.056441844225450205, dphi_b: 0.9181305053701778, dphi_il: -0.16102338741574065, dphi_k_sw: 0.18974473318828955, bias: -0.23994499098397168}
      inter_leg: {phi_t_st: 0.03558192975569736, phi_il: -0.20732938096758924, phi_k_st: -0.003342763939328872, phi_k_sw: 0.19812490769191973, phi_a_st: -0.09042572534346355, phi_a_sw: -0.21110403085384058, dphi_b: -0.26451285607487274, dphi_il: 0.2804778103885148, DS: -0.2777656180656383, bias: 0.31627019250149513}
      stance_knee: {phi_k_st: 0.3796272393571485, dphi_t_st: 0.2386700114246342, dphi_k_st: 0.1844585868423738, bias: -0.09606965261169617}
      swing_knee: {phi_b: 0.21767988316619774, phi_il: -0.10776246650053538, phi_k_st: -0.11643781967741719, phi_k_sw: -0.06740803682612195, phi_a_st: 0.1417905190925317, phi_a_sw: 0.23988467116869924, dphi_t_st: 0.3038334780520253, dphi_il: -0.023586290811336886, dphi_k_sw: -0.5235996715856125, dphi_a_st: -0.3357605414253632, dphi_a_sw: -0.15973266633770566, bias: 0.06340506350706157}
      stance_ankle: {phi_k_sw: 0.13164892807516332, phi_a_st: 0.1502392395216387, phi_a_sw: 0.3275816134533694, dphi_a_st: -0.6660847764123359, dphi_a_sw: 0.3450932786096625, DS: -0.3529348588410847, bias: 0.7812799159026587}
      swing_ankle: {phi_il: -0.09403697579139539, phi_k_st: -0.0031593303986754175, phi_a_sw: -0.27070638824389326, dphi_t_st: 0.0350857655525987, dphi_a_st: -0.10997649988020114, dphi_a_sw: -0.10350113518703032, DS: 0.1263419915503499, bias: -0.02805194872872881}

- generation: 788
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0210238737375492
    learning_rates: {upper_body: 1.0235271303559903, inter_leg: 0.7986174321480208, stance_knee: 1.0734779868095103, swing_knee: 0.3476289597767356, stance_ankle: 0.9066525596665203, swing_ankle: 0.5220583367508688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6621206805886328, phi_t_st: 0.43664915291860823, phi_il: -0.4102025683810805, phi_k_st: -0.3116668508078697, phi_k_sw: -0.48987370521907203, phi_a_st: 0.4686117244763014, dphi_b: 1.8803178564038283, dphi_il: -0.41640410717984455, dphi_k_sw: 0.6178165331001568, bias: 0.7109641209193255}
      inter_leg: {phi_t_st: -0.7198445509224269, phi_il: -1.5520389791093092, phi_k_st: -0.24321333975437157, phi_k_sw: -0.39147400191705506, phi_a_st: 0.5657971170436102, phi_a_sw: 0.18091421429423563, dphi_b: 0.4917107773955642, dphi_il: -1.4439088733808785, DS: -0.09223774720025298, bias: 0.803733782173567}
      stance_knee: {phi_k_st: -2.661688587432084, dphi_t_st: -0.3780041923319705, dphi_k_st: -1.9946799063788778, bias: 2.4911778460134184}
      swing_knee: {phi_b: -0.467991825466876, phi_il: 0.13428380557178046, phi_k_st: 0.06577902912517831, phi_k_sw: -0.22059897873918896, phi_a_st: -0.15603522151837462, phi_a_sw: -0.347303050779926, dphi_t_st: -0.351387197181356, dphi_il: -0.48652930139372197, dphi_k_sw: -0.398234608485409, dphi_a_st: 0.1262304731650308, dphi_a_sw: -0.1638647650030406, bias: 0.160284528295592}
      stance_ankle: {phi_k_sw: -0.9819041396643764, phi_a_st: -2.9379530410700125, phi_a_sw: 0.6865672556073816, dphi_a_st: -0.3623828678742048, dphi_a_sw: 0.9883261194584448, DS: -0.9932028540354952, bias: -0.345486196170782}
      swing_ankle: {phi_il: -0.08028553170706378, phi_k_st: 0.17065932765218805, phi_a_sw: -0.5030095302435933, dphi_t_st: 0.2607100853271768, dphi_a_st: -0.1705265919244857, dphi_a_sw: -0.5905350281605148, DS: -0.406192353131778, bias: 0.04974737596587401}
    init:
      upper_body: {phi_b: -1.3054369326515305, phi_t_st: -0.26534223028621756, phi_il: 0.19497710552801295, phi_k_st: 0.10030613414697268, phi_k_sw: 0.37476020881372424, phi_a_st: 0.05184225197372358, dphi_b: 0.7665694530735422, dphi_il: -0.156005111865056, dphi_k_sw: 0.1810348969025923, bias: -0.23018409638929271}
      inter_leg: {phi_t_st: 0.03474248585321456, phi_il: -0.21108328113386587, phi_k_st: 0.0014013291671821542, phi_k_sw: 0.1984637303982135, phi_a_st: -0.07454644573542682, phi_a_sw: -0.19902443423174065, dphi_b: -0.26490151122232536, dphi_il: 0.2643692219477434, DS: -0.2745143301595023, bias: 0.3114209923769823}
      stance_knee: {phi_k_st: 0.3919059989149088, dphi_t_st: 0.23863984089319376, dphi_k_st: 0.12271995277053258, bias: -0.10211130665603926}
      swing_knee: {phi_b: 0.19333764564867795, phi_il: -0.10623781908763692, phi_k_st: -0.11575814535042195, phi_k_sw: -0.06270606668503874, phi_a_st: 0.10219154432927481, phi_a_sw: 0.23927963520533038, dphi_t_st: 0.30078223539420196, dphi_il: -0.02491505610954563, dphi_k_sw: -0.5235063645946004, dphi_a_st: -0.33480158114511177, dphi_a_sw: -0.14907622710398882, bias: 0.06297035362965392}
      stance_ankle: {phi_k_sw: 0.11819629840923528, phi_a_st: 0.15541073903102023, phi_a_sw: 0.32821287436699303, dphi_a_st: -0.6591472752513147, dphi_a_sw: 0.3492172846078748, DS: -0.3521363623413924, bias: 0.7791700589992355}
      swing_ankle: {phi_il: -0.09736204121078705, phi_k_st: -0.0055678472169986394, phi_a_sw: -0.2666244011275574, dphi_t_st: 0.0538316516401287, dphi_a_st: -0.14528986960304283, dphi_a_sw: -0.1049762377571524, DS: 0.12582582272057058, bias: -0.027199132680352726}

- generation: 789
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9254553598784819
    learning_rates: {upper_body: 1.058026670598825, inter_leg: 0.7973225296833409, stance_knee: 1.090302273910185, swing_knee: 0.37919767317704517, stance_ankle: 0.8982499368686383, swing_ankle: 0.5411868162349995}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.709471818071515, phi_t_st: 0.40104704312240486, phi_il: -0.4751210212897696, phi_k_st: -0.29934982405699956, phi_k_sw: -0.48047907962780645, phi_a_st: 0.4501063235580136, dphi_b: 1.8748899775233616, dphi_il: -0.4213868085939601, dphi_k_sw: 0.5977845809973125, bias: 0.7191850692117567}
      inter_leg: {phi_t_st: -0.7368369329026377, phi_il: -1.5512933773148512, phi_k_st: -0.2512669390012882, phi_k_sw: -0.3764372753501616, phi_a_st: 0.5776757385790265, phi_a_sw: 0.20678174693985238, dphi_b: 0.487691584528504, dphi_il: -1.4225410463996577, DS: -0.08977397354492556, bias: 0.7944875425853127}
      stance_knee: {phi_k_st: -2.6857410064776612, dphi_t_st: -0.3835922381986474, dphi_k_st: -1.9873176510043447, bias: 2.474093812618199}
      swing_knee: {phi_b: -0.46463072459570054, phi_il: 0.12499927922882662, phi_k_st: 0.0702215674918938, phi_k_sw: -0.2265108596489643, phi_a_st: -0.15408994307843152, phi_a_sw: -0.3483711466829627, dphi_t_st: -0.3436393468966458, dphi_il: -0.4719694746713947, dphi_k_sw: -0.3856957219449185, dphi_a_st: 0.126782127112389, dphi_a_sw: -0.1618614964152985, bias: 0.15045397640445832}
      stance_ankle: {phi_k_sw: -0.9823255630367645, phi_a_st: -2.9907787598630504, phi_a_sw: 0.6946774967397422, dphi_a_st: -0.3117792704217718, dphi_a_sw: 1.0202522639686955, DS: -1.024942012129797, bias: -0.29979820360267556}
      swing_ankle: {phi_il: -0.07461555962241778, phi_k_st: 0.15265484347536637, phi_a_sw: -0.4977702822982415, dphi_t_st: 0.2651707083087322, dphi_a_st: -0.1671794087990389, dphi_a_sw: -0.5888290868814968, DS: -0.4252805917557954, bias: 0.05209215593312038}
    init:
      upper_body: {phi_b: -1.26624838301301, phi_t_st: -0.2649830080241691, phi_il: 0.13713643917211926, phi_k_st: 0.11627201631765288, phi_k_sw: 0.36243012282585785, phi_a_st: 0.06594043226041424, dphi_b: 0.8021741234830214, dphi_il: -0.150496861767355, dphi_k_sw: 0.17896989344478592, bias: -0.2290349990428186}
      inter_leg: {phi_t_st: 0.03604628030770862, phi_il: -0.19226386145747687, phi_k_st: -0.013700710344629398, phi_k_sw: 0.19640907810482064, phi_a_st: -0.0707994897088266, phi_a_sw: -0.2132427101465806, dphi_b: -0.2581571729479413, dphi_il: 0.2834220550826074, DS: -0.27590496323454106, bias: 0.32057447280209767}
      stance_knee: {phi_k_st: 0.3785591667281161, dphi_t_st: 0.2614069355988616, dphi_k_st: 0.1286045318399824, bias: -0.09331205026699405}
      swing_knee: {phi_b: 0.2002519729020044, phi_il: -0.13275857621874176, phi_k_st: -0.11633853057884792, phi_k_sw: -0.06404256760296013, phi_a_st: 0.10431044477206625, phi_a_sw: 0.23648623241549452, dphi_t_st: 0.2934519579822574, dphi_il: -0.016450844478116962, dphi_k_sw: -0.5239071957189921, dphi_a_st: -0.3358394848405209, dphi_a_sw: -0.14699657055598242, bias: 0.07000235458168443}
      stance_ankle: {phi_k_sw: 0.11705191587358481, phi_a_st: 0.09912743304704255, phi_a_sw: 0.3388017455605593, dphi_a_st: -0.6852141878601963, dphi_a_sw: 0.35403417609870075, DS: -0.38665008423733693, bias: 0.7702095934206508}
      swing_ankle: {phi_il: -0.09369398403468876, phi_k_st: -0.011581045432097597, phi_a_sw: -0.2941116797847831, dphi_t_st: 0.041496376227219696, dphi_a_st: -0.14650771690970169, dphi_a_sw: -0.09787374000948809, DS: 0.1150110341678938, bias: -0.036195063735646446}

- generation: 790
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9522361550174118
    learning_rates: {upper_body: 1.026865560071921, inter_leg: 0.7950678525908483, stance_knee: 1.0833660218275445, swing_knee: 0.3512043201127557, stance_ankle: 0.9107102973732933, swing_ankle: 0.5339579367052508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6762376083083654, phi_t_st: 0.4008299066033775, phi_il: -0.46702242540780387, phi_k_st: -0.3165064570774066, phi_k_sw: -0.4859483580031987, phi_a_st: 0.47001165360550784, dphi_b: 1.9090706094406458, dphi_il: -0.40743374082912404, dphi_k_sw: 0.6248369373756038, bias: 0.7184641476141782}
      inter_leg: {phi_t_st: -0.7192147367798994, phi_il: -1.5642395481570757, phi_k_st: -0.22923789164315872, phi_k_sw: -0.39446098308037963, phi_a_st: 0.5203147933219096, phi_a_sw: 0.1991165639071212, dphi_b: 0.4970587509020829, dphi_il: -1.3994346791442582, DS: -0.09911440885058885, bias: 0.810906300272059}
      stance_knee: {phi_k_st: -2.6723912155226186, dphi_t_st: -0.39236934578914573, dphi_k_st: -1.9702811868841679, bias: 2.474850673279526}
      swing_knee: {phi_b: -0.47273695265405424, phi_il: 0.13164950715436244, phi_k_st: 0.06421433414036672, phi_k_sw: -0.2223676636964225, phi_a_st: -0.1694838512236521, phi_a_sw: -0.3467561287233638, dphi_t_st: -0.35115705554510834, dphi_il: -0.4769341227963887, dphi_k_sw: -0.3957656225547123, dphi_a_st: 0.12739176828857418, dphi_a_sw: -0.14737578479663016, bias: 0.1554335404825297}
      stance_ankle: {phi_k_sw: -0.9720560577820303, phi_a_st: -2.9265193919969796, phi_a_sw: 0.6807708492067835, dphi_a_st: -0.3631072953920841, dphi_a_sw: 0.9797498776917059, DS: -0.992266893787211, bias: -0.35185415767922607}
      swing_ankle: {phi_il: -0.07354193249757981, phi_k_st: 0.16558095668433206, phi_a_sw: -0.510706772608875, dphi_t_st: 0.2570260360301936, dphi_a_st: -0.15860796067341287, dphi_a_sw: -0.5934316674139893, DS: -0.4061065514568862, bias: 0.0456379855860609}
    init:
      upper_body: {phi_b: -1.297807485430655, phi_t_st: -0.2678905892576296, phi_il: 0.1515871690329085, phi_k_st: 0.11489911611202591, phi_k_sw: 0.38932823037784303, phi_a_st: 0.04625304111515728, dphi_b: 0.9192186876665948, dphi_il: -0.15912494820306303, dphi_k_sw: 0.1815009874160842, bias: -0.2413064273463624}
      inter_leg: {phi_t_st: 0.025557708803878552, phi_il: -0.20508549507920532, phi_k_st: -0.004199589896395517, phi_k_sw: 0.19515890730246405, phi_a_st: -0.09890486482854739, phi_a_sw: -0.21601305783406236, dphi_b: -0.2553322088986221, dphi_il: 0.26726774007754867, DS: -0.2753615781825069, bias: 0.316505546308247}
      stance_knee: {phi_k_st: 0.37817020728986395, dphi_t_st: 0.2485279690699004, dphi_k_st: 0.1907786268588426, bias: -0.09176646424625452}
      swing_knee: {phi_b: 0.21396421739241012, phi_il: -0.10243555554303381, phi_k_st: -0.11690218309255952, phi_k_sw: -0.07030895565967825, phi_a_st: 0.1408283014886319, phi_a_sw: 0.24148725056551087, dphi_t_st: 0.3024196130134329, dphi_il: -0.017725404084274338, dphi_k_sw: -0.5219223900183301, dphi_a_st: -0.3361097062406652, dphi_a_sw: -0.16076075746857804, bias: 0.06111818420446802}
      stance_ankle: {phi_k_sw: 0.1259197853303318, phi_a_st: 0.16300705904616428, phi_a_sw: 0.3294398726228879, dphi_a_st: -0.674363008955758, dphi_a_sw: 0.3416136776316497, DS: -0.3724927168309424, bias: 0.7839331442415823}
      swing_ankle: {phi_il: -0.09147432983813397, phi_k_st: 0.0004114581890065953, phi_a_sw: -0.26732646077670064, dphi_t_st: 0.026143794459009946, dphi_a_st: -0.11386149730948983, dphi_a_sw: -0.11264196448857124, DS: 0.1333143456855788, bias: -0.03503947412504514}

- generation: 791
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9015912102206043
    learning_rates: {upper_body: 1.0218396141828965, inter_leg: 0.8054117672811174, stance_knee: 1.0906434467539554, swing_knee: 0.3468160687767652, stance_ankle: 0.9239771884325343, swing_ankle: 0.5160198237244908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6919417832058072, phi_t_st: 0.392970473752521, phi_il: -0.4713900191142833, phi_k_st: -0.32106803427544683, phi_k_sw: -0.5044997825405392, phi_a_st: 0.4701657247972658, dphi_b: 1.9177813026252244, dphi_il: -0.4097287053628148, dphi_k_sw: 0.6265543734672169, bias: 0.7148170374534366}
      inter_leg: {phi_t_st: -0.7289196364657348, phi_il: -1.5573927205135445, phi_k_st: -0.24070699432790163, phi_k_sw: -0.38471695951507384, phi_a_st: 0.5288777606990533, phi_a_sw: 0.20213382763091586, dphi_b: 0.4873280683644806, dphi_il: -1.394128115792733, DS: -0.10450300941781746, bias: 0.7948954247552206}
      stance_knee: {phi_k_st: -2.644364383914882, dphi_t_st: -0.3794366668659031, dphi_k_st: -1.9692337131774071, bias: 2.486530952191429}
      swing_knee: {phi_b: -0.4757910846637079, phi_il: 0.13641933271569442, phi_k_st: 0.060354444859282534, phi_k_sw: -0.22308570975479558, phi_a_st: -0.1605878667806486, phi_a_sw: -0.34624378895905616, dphi_t_st: -0.3467461905176398, dphi_il: -0.4757495862325429, dphi_k_sw: -0.397956543316804, dphi_a_st: 0.12398733574545283, dphi_a_sw: -0.15027857988743382, bias: 0.16287743484153672}
      stance_ankle: {phi_k_sw: -0.960492737067069, phi_a_st: -2.9339207677706276, phi_a_sw: 0.6876635754621623, dphi_a_st: -0.35532302649900405, dphi_a_sw: 0.9938100096800815, DS: -1.0144868206190891, bias: -0.3588559738450653}
      swing_ankle: {phi_il: -0.07172093986780684, phi_k_st: 0.17393789531306203, phi_a_sw: -0.5017063607882746, dphi_t_st: 0.25632933089661986, dphi_a_st: -0.15377012806820614, dphi_a_sw: -0.5926405567153469, DS: -0.405144648372698, bias: 0.042931210615083246}
    init:
      upper_body: {phi_b: -1.2771783084294297, phi_t_st: -0.2666589376197766, phi_il: 0.1570343550976212, phi_k_st: 0.1199984528484843, phi_k_sw: 0.3892043776549455, phi_a_st: 0.04723046479316208, dphi_b: 0.915138948417598, dphi_il: -0.15341007771981116, dphi_k_sw: 0.18601673835971647, bias: -0.2413168368405607}
      inter_leg: {phi_t_st: 0.02770912016417635, phi_il: -0.20560912085099603, phi_k_st: 0.0024390099162034137, phi_k_sw: 0.19383678487317876, phi_a_st: -0.09690221788992666, phi_a_sw: -0.20753490749031864, dphi_b: -0.26795761700442, dphi_il: 0.28130854916989523, DS: -0.2807469118044188, bias: 0.32194177974532273}
      stance_knee: {phi_k_st: 0.36893619849550213, dphi_t_st: 0.2713842643313459, dphi_k_st: 0.1778872390585819, bias: -0.09382172744321637}
      swing_knee: {phi_b: 0.21932924270853046, phi_il: -0.11284522857804608, phi_k_st: -0.1168171704803015, phi_k_sw: -0.07200558971513553, phi_a_st: 0.09759612418507128, phi_a_sw: 0.23995076132856963, dphi_t_st: 0.3039016396320189, dphi_il: -0.024879489219565898, dphi_k_sw: -0.52880617025803, dphi_a_st: -0.3287334379010265, dphi_a_sw: -0.1601412384796474, bias: 0.06011870801082441}
      stance_ankle: {phi_k_sw: 0.12177634071982066, phi_a_st: 0.13976083716522195, phi_a_sw: 0.3354976501049994, dphi_a_st: -0.669510624674441, dphi_a_sw: 0.3508992250829756, DS: -0.38350397875662107, bias: 0.7821638707793079}
      swing_ankle: {phi_il: -0.0945710432601906, phi_k_st: -0.0010085712493809202, phi_a_sw: -0.2693721707096692, dphi_t_st: 0.03210508573793623, dphi_a_st: -0.11036367873235062, dphi_a_sw: -0.09980926349882324, DS: 0.1297836892009024, bias: -0.024050930384407344}

- generation: 792
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9626417820341825
    learning_rates: {upper_body: 1.0474166488908934, inter_leg: 0.7832132337156372, stance_knee: 1.0677288642284786, swing_knee: 0.39602192335704617, stance_ankle: 0.88289387748146, swing_ankle: 0.5628393273245799}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.701813853600817, phi_t_st: 0.3970796882902408, phi_il: -0.4022982922132172, phi_k_st: -0.31564792079590837, phi_k_sw: -0.4663203100790787, phi_a_st: 0.4469247682574527, dphi_b: 1.8950043309555962, dphi_il: -0.4292213019248088, dphi_k_sw: 0.6005615627833147, bias: 0.7102202207815331}
      inter_leg: {phi_t_st: -0.7217203565207517, phi_il: -1.553101903430251, phi_k_st: -0.23032819764942525, phi_k_sw: -0.37933541461251197, phi_a_st: 0.5621815935485565, phi_a_sw: 0.1998116412544215, dphi_b: 0.48850239149232205, dphi_il: -1.4549435314996941, DS: -0.1105621303915155, bias: 0.7969110783998163}
      stance_knee: {phi_k_st: -2.651288000186218, dphi_t_st: -0.3565537083692465, dphi_k_st: -1.9973919241119082, bias: 2.4845488887364704}
      swing_knee: {phi_b: -0.46794656440349114, phi_il: 0.144237662824416, phi_k_st: 0.06954739292363486, phi_k_sw: -0.23641504910535116, phi_a_st: -0.18057242865747064, phi_a_sw: -0.3509919190952834, dphi_t_st: -0.34111059326340026, dphi_il: -0.48396647086767564, dphi_k_sw: -0.39321476664527644, dphi_a_st: 0.1288239611862305, dphi_a_sw: -0.14918392562525046, bias: 0.1659542987332015}
      stance_ankle: {phi_k_sw: -0.9826344906067391, phi_a_st: -2.9426410967308403, phi_a_sw: 0.6825342563805908, dphi_a_st: -0.30308179868842633, dphi_a_sw: 0.999928850289904, DS: -1.0243598539639966, bias: -0.3143479292768629}
      swing_ankle: {phi_il: -0.07948114084038953, phi_k_st: 0.15030939132253385, phi_a_sw: -0.4874190793799832, dphi_t_st: 0.2595539433494199, dphi_a_st: -0.16996445777325667, dphi_a_sw: -0.570515649241005, DS: -0.4133976618244586, bias: 0.05218921441815903}
    init:
      upper_body: {phi_b: -1.2585872086493826, phi_t_st: -0.2732638601598568, phi_il: 0.20375265762679487, phi_k_st: 0.09526055767571516, phi_k_sw: 0.3537115749774512, phi_a_st: 0.06731119502120325, dphi_b: 0.8843350013431043, dphi_il: -0.15005997721274536, dphi_k_sw: 0.177329956826425, bias: -0.23508108338059502}
      inter_leg: {phi_t_st: 0.03709242055991808, phi_il: -0.18573352345380426, phi_k_st: -0.037093056573056185, phi_k_sw: 0.2066155251913524, phi_a_st: -0.07920001898471993, phi_a_sw: -0.22643516344306772, dphi_b: -0.2649924888997595, dphi_il: 0.2954323756390758, DS: -0.30208120511552744, bias: 0.32627123700376687}
      stance_knee: {phi_k_st: 0.36167894336811146, dphi_t_st: 0.24883117778272684, dphi_k_st: 0.13304275385861133, bias: -0.09312734609831655}
      swing_knee: {phi_b: 0.1979784424506584, phi_il: -0.10416180974677632, phi_k_st: -0.11985895622384062, phi_k_sw: -0.05026087050767568, phi_a_st: 0.14290138626163046, phi_a_sw: 0.23505708366592576, dphi_t_st: 0.2965197537229238, dphi_il: -0.033068962873099975, dphi_k_sw: -0.5268240437142211, dphi_a_st: -0.3341478770431839, dphi_a_sw: -0.15240239280034185, bias: 0.06797831396748402}
      stance_ankle: {phi_k_sw: 0.10629230769199467, phi_a_st: 0.17163785009870647, phi_a_sw: 0.333044572677904, dphi_a_st: -0.7209619087966234, dphi_a_sw: 0.35168885179619175, DS: -0.39035590435676454, bias: 0.7604687206677101}
      swing_ankle: {phi_il: -0.1076546948777396, phi_k_st: -0.014454832227598125, phi_a_sw: -0.29421103412919053, dphi_t_st: 0.042551481019066056, dphi_a_st: -0.1382064771021532, dphi_a_sw: -0.09986527913777127, DS: 0.13042786971133347, bias: 0.0005787519719209558}

- generation: 793
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.013347743379819
    learning_rates: {upper_body: 1.019336093930677, inter_leg: 0.8291463138972471, stance_knee: 1.081704024143882, swing_knee: 0.32832284409896206, stance_ankle: 0.9323547183931608, swing_ankle: 0.5172882168682784}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6800877633443563, phi_t_st: 0.39607512435164405, phi_il: -0.411117677504663, phi_k_st: -0.3151359068019607, phi_k_sw: -0.4871532029606045, phi_a_st: 0.4588269790652154, dphi_b: 1.8962919562426512, dphi_il: -0.4178622614431506, dphi_k_sw: 0.6155722732528326, bias: 0.7002893639024049}
      inter_leg: {phi_t_st: -0.7254451210418027, phi_il: -1.5300474921902072, phi_k_st: -0.2405662771951181, phi_k_sw: -0.3713254974612332, phi_a_st: 0.558267174794925, phi_a_sw: 0.18562940150350205, dphi_b: 0.5003749797213555, dphi_il: -1.4248985573573518, DS: -0.1071338906056201, bias: 0.7970091107976645}
      stance_knee: {phi_k_st: -2.6800352174331126, dphi_t_st: -0.3688115648831659, dphi_k_st: -2.0058989490547443, bias: 2.5040682748868868}
      swing_knee: {phi_b: -0.46754359111615806, phi_il: 0.13844377419855572, phi_k_st: 0.06745203125086954, phi_k_sw: -0.22764541377986114, phi_a_st: -0.16301661429325354, phi_a_sw: -0.34289476849174955, dphi_t_st: -0.34748818986406294, dphi_il: -0.4816454182812516, dphi_k_sw: -0.3870537438893714, dphi_a_st: 0.121821884554664, dphi_a_sw: -0.14751547602883627, bias: 0.15564112180740883}
      stance_ankle: {phi_k_sw: -0.9799891202260463, phi_a_st: -2.9565761893228912, phi_a_sw: 0.6599304338264818, dphi_a_st: -0.3161475996209488, dphi_a_sw: 0.9909130209571507, DS: -1.0019384900375365, bias: -0.3224731440501398}
      swing_ankle: {phi_il: -0.08639569851564553, phi_k_st: 0.16983575423103883, phi_a_sw: -0.48511252619992906, dphi_t_st: 0.26722239974976875, dphi_a_st: -0.1585480353936445, dphi_a_sw: -0.5881747014769165, DS: -0.409694344917714, bias: 0.04572285982693348}
    init:
      upper_body: {phi_b: -1.3011968824312399, phi_t_st: -0.30643603950820203, phi_il: 0.18948326817225894, phi_k_st: 0.11841804411018349, phi_k_sw: 0.3864999777662903, phi_a_st: 0.041455959072729025, dphi_b: 0.7507331864431614, dphi_il: -0.1403794737398576, dphi_k_sw: 0.17987491030487315, bias: -0.22120315296923582}
      inter_leg: {phi_t_st: 0.04194786041940416, phi_il: -0.19883881915596469, phi_k_st: -0.015387569651388964, phi_k_sw: 0.19977118191634344, phi_a_st: -0.08719725931616454, phi_a_sw: -0.21670366099105337, dphi_b: -0.266201984177932, dphi_il: 0.2863984630898962, DS: -0.28130385805322083, bias: 0.32524526714751956}
      stance_knee: {phi_k_st: 0.4089909050493156, dphi_t_st: 0.2339525693207811, dphi_k_st: 0.1467231873317132, bias: -0.07879579867854415}
      swing_knee: {phi_b: 0.20856284661396363, phi_il: -0.10351869883525873, phi_k_st: -0.12421332018728293, phi_k_sw: -0.07425268042687545, phi_a_st: 0.11539979054386296, phi_a_sw: 0.22987685995281135, dphi_t_st: 0.30990672777301553, dphi_il: -0.025288041643622722, dphi_k_sw: -0.5242490449008055, dphi_a_st: -0.3400847350731624, dphi_a_sw: -0.1667632084541086, bias: 0.06820859222809962}
      stance_ankle: {phi_k_sw: 0.10241650857674779, phi_a_st: 0.1728202611900818, phi_a_sw: 0.3276945021194372, dphi_a_st: -0.6787933475496006, dphi_a_sw: 0.34459856145844553, DS: -0.40064676137301103, bias: 0.7878632548534804}
      swing_ankle: {phi_il: -0.08983395247264138, phi_k_st: 0.004876148935346476, phi_a_sw: -0.29446337764014674, dphi_t_st: 0.04398291657584967, dphi_a_st: -0.14807110007575736, dphi_a_sw: -0.0993696128957856, DS: 0.13208660383790902, bias: -0.02313698838001715}

- generation: 794
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9643061753048365
    learning_rates: {upper_body: 1.0644977038838985, inter_leg: 0.8331310416933679, stance_knee: 1.0776310993390044, swing_knee: 0.34424465333496435, stance_ankle: 0.9392509430299985, swing_ankle: 0.53213498601309}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7156244673838623, phi_t_st: 0.422005960967007, phi_il: -0.3881522484560847, phi_k_st: -0.29766513699724745, phi_k_sw: -0.47720298111958703, phi_a_st: 0.47376984177703346, dphi_b: 1.8868800136570296, dphi_il: -0.40759612985687965, dphi_k_sw: 0.5946147458291976, bias: 0.7057023632586663}
      inter_leg: {phi_t_st: -0.6946146774736686, phi_il: -1.5515378628953709, phi_k_st: -0.25057804117538285, phi_k_sw: -0.38309688546263587, phi_a_st: 0.5304419248598972, phi_a_sw: 0.19419844164147115, dphi_b: 0.4878110757726619, dphi_il: -1.4089390430430169, DS: -0.09082844614098756, bias: 0.800710185031544}
      stance_knee: {phi_k_st: -2.656222345720289, dphi_t_st: -0.3715035608322338, dphi_k_st: -2.016605423695555, bias: 2.50507595130261}
      swing_knee: {phi_b: -0.48040288611998994, phi_il: 0.131159782298956, phi_k_st: 0.0758762989750251, phi_k_sw: -0.22272556853266962, phi_a_st: -0.1526005670570696, phi_a_sw: -0.34210559430079196, dphi_t_st: -0.34740225535953023, dphi_il: -0.46946573877566367, dphi_k_sw: -0.39669487639482, dphi_a_st: 0.11769768023950962, dphi_a_sw: -0.16427424248615696, bias: 0.16478729515424162}
      stance_ankle: {phi_k_sw: -0.9740562648231899, phi_a_st: -2.982629719820405, phi_a_sw: 0.6884420103255731, dphi_a_st: -0.29602215600678256, dphi_a_sw: 1.0082560260437115, DS: -1.0007569919338763, bias: -0.29771699156586934}
      swing_ankle: {phi_il: -0.07768463282629239, phi_k_st: 0.15008500496722296, phi_a_sw: -0.49122059773981724, dphi_t_st: 0.26553195474468333, dphi_a_st: -0.16887769325802918, dphi_a_sw: -0.5827404601734529, DS: -0.41250355613756173, bias: 0.06628884740185621}
    init:
      upper_body: {phi_b: -1.2754492863711235, phi_t_st: -0.30956411974215203, phi_il: 0.19071374471436844, phi_k_st: 0.07618273965132126, phi_k_sw: 0.3256311678033383, phi_a_st: 0.040207779482210215, dphi_b: 0.8956034506304801, dphi_il: -0.158252709594103, dphi_k_sw: 0.18296891049677314, bias: -0.2481705229301915}
      inter_leg: {phi_t_st: 0.0713609321337778, phi_il: -0.2098192612734842, phi_k_st: -0.021241990322160523, phi_k_sw: 0.18508235012244179, phi_a_st: -0.09914348868733072, phi_a_sw: -0.2013498704302856, dphi_b: -0.2738551972946306, dphi_il: 0.25763601755999976, DS: -0.29799225373099725, bias: 0.31695743829530476}
      stance_knee: {phi_k_st: 0.37960095202111804, dphi_t_st: 0.27746400008020927, dphi_k_st: 0.11731198495684875, bias: -0.07368707862989594}
      swing_knee: {phi_b: 0.21533755792138004, phi_il: -0.14265566418131279, phi_k_st: -0.1215288125951523, phi_k_sw: -0.06949284651038568, phi_a_st: 0.10310245364193085, phi_a_sw: 0.23311542014989228, dphi_t_st: 0.2868482566527066, dphi_il: -0.015317774800016466, dphi_k_sw: -0.526790811318808, dphi_a_st: -0.3430910896813382, dphi_a_sw: -0.1486326390184472, bias: 0.05938472687234607}
      stance_ankle: {phi_k_sw: 0.11519806908996169, phi_a_st: 0.10175787061226683, phi_a_sw: 0.3234617086124694, dphi_a_st: -0.6951066715122194, dphi_a_sw: 0.34026354559102806, DS: -0.3953087486218938, bias: 0.7741617659344007}
      swing_ankle: {phi_il: -0.09882714086352443, phi_k_st: -0.01118790968492669, phi_a_sw: -0.29401779164891884, dphi_t_st: 0.040498768052507496, dphi_a_st: -0.14765873595087797, dphi_a_sw: -0.08141112840054442, DS: 0.13074834414843742, bias: -0.02945039670475649}

- generation: 795
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8707162473068076
    learning_rates: {upper_body: 1.0099202183599039, inter_leg: 0.8100851024456002, stance_knee: 1.0778241046051613, swing_knee: 0.3388233924174527, stance_ankle: 0.8813562769781229, swing_ankle: 0.5119943115853065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6816397658537383, phi_t_st: 0.38385924465397747, phi_il: -0.4849806294067185, phi_k_st: -0.32418039359583256, phi_k_sw: -0.4514051647911624, phi_a_st: 0.45122016112861263, dphi_b: 1.9200029308224682, dphi_il: -0.41329099079991727, dphi_k_sw: 0.6032636525199194, bias: 0.718808449898232}
      inter_leg: {phi_t_st: -0.7577016923197764, phi_il: -1.546257481110091, phi_k_st: -0.2343247033135098, phi_k_sw: -0.3916094316544431, phi_a_st: 0.5273557363273917, phi_a_sw: 0.204005456068874, dphi_b: 0.4921986029777123, dphi_il: -1.3988283356576758, DS: -0.10936617695054382, bias: 0.7948363545238045}
      stance_knee: {phi_k_st: -2.647691721500002, dphi_t_st: -0.385722619206912, dphi_k_st: -1.9110473762437639, bias: 2.4952121987897025}
      swing_knee: {phi_b: -0.4703959592113249, phi_il: 0.13129926888420185, phi_k_st: 0.07112556901617798, phi_k_sw: -0.22255665491706278, phi_a_st: -0.15101401797188366, phi_a_sw: -0.34947390850244614, dphi_t_st: -0.3424141685194457, dphi_il: -0.4857478528157056, dphi_k_sw: -0.3934024940118236, dphi_a_st: 0.11635170107912168, dphi_a_sw: -0.14820981896325858, bias: 0.15284128890291424}
      stance_ankle: {phi_k_sw: -0.9580920093016253, phi_a_st: -2.9383825495322022, phi_a_sw: 0.7071527963956193, dphi_a_st: -0.3556619398292636, dphi_a_sw: 0.9725372002416501, DS: -0.9477066333637163, bias: -0.3564559576585895}
      swing_ankle: {phi_il: -0.09074525552304387, phi_k_st: 0.14428446382983523, phi_a_sw: -0.4974077582234602, dphi_t_st: 0.26407572961625947, dphi_a_st: -0.16504415323215943, dphi_a_sw: -0.5970781265839364, DS: -0.4066954981730963, bias: 0.051835544432556155}
    init:
      upper_body: {phi_b: -1.2737810145030524, phi_t_st: -0.2754706832843085, phi_il: 0.14904527545602705, phi_k_st: 0.10306716003844346, phi_k_sw: 0.3645629333494728, phi_a_st: 0.07126993162705889, dphi_b: 0.9234959176082882, dphi_il: -0.15345992868066907, dphi_k_sw: 0.1541433849660281, bias: -0.24336317650120484}
      inter_leg: {phi_t_st: 0.03736107540603483, phi_il: -0.2106614804215474, phi_k_st: -0.00844509152731878, phi_k_sw: 0.19423490674080987, phi_a_st: -0.10059994329116938, phi_a_sw: -0.2215497510041638, dphi_b: -0.24955353883097425, dphi_il: 0.27852102120967387, DS: -0.2722737382549826, bias: 0.3139695895424527}
      stance_knee: {phi_k_st: 0.3757856061699346, dphi_t_st: 0.24183685794718315, dphi_k_st: 0.17564545951933988, bias: -0.07904182584583445}
      swing_knee: {phi_b: 0.22954369441886874, phi_il: -0.11185074157007913, phi_k_st: -0.11934080070026072, phi_k_sw: -0.05752887683550965, phi_a_st: 0.09980102984855137, phi_a_sw: 0.24136332963957602, dphi_t_st: 0.2978769414866841, dphi_il: -0.018387092408421537, dphi_k_sw: -0.5222711481326067, dphi_a_st: -0.3404407054386808, dphi_a_sw: -0.16216757338403492, bias: 0.07092453500197773}
      stance_ankle: {phi_k_sw: 0.1212429415545388, phi_a_st: 0.13651455815161448, phi_a_sw: 0.3299191485007672, dphi_a_st: -0.6630237105418039, dphi_a_sw: 0.3472694969411334, DS: -0.36181486561425535, bias: 0.7802770341421538}
      swing_ankle: {phi_il: -0.09916474814729839, phi_k_st: 0.003319487810512823, phi_a_sw: -0.23352450779638928, dphi_t_st: 0.041990837478443045, dphi_a_st: -0.11802670362794002, dphi_a_sw: -0.09116219614649504, DS: 0.12567274232796294, bias: -0.038899187114410726}

- generation: 796
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9794894938317191
    learning_rates: {upper_body: 1.0131739488523404, inter_leg: 0.8056917701890871, stance_knee: 1.080525636259264, swing_knee: 0.34357039779239956, stance_ankle: 0.9040505733670964, swing_ankle: 0.5113818104438007}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6585329786185796, phi_t_st: 0.40590663928304777, phi_il: -0.45348566132689216, phi_k_st: -0.314346236945939, phi_k_sw: -0.4797191846430038, phi_a_st: 0.45081304651166515, dphi_b: 1.9188935219867553, dphi_il: -0.4070318923395511, dphi_k_sw: 0.6402593016128946, bias: 0.7003480810637561}
      inter_leg: {phi_t_st: -0.7264286861124355, phi_il: -1.5322618327136177, phi_k_st: -0.23550501388696993, phi_k_sw: -0.3680310545846652, phi_a_st: 0.5652254353089182, phi_a_sw: 0.20915581262096355, dphi_b: 0.4962023204141709, dphi_il: -1.416991248052581, DS: -0.09202131664912348, bias: 0.8027656918216214}
      stance_knee: {phi_k_st: -2.669462188234411, dphi_t_st: -0.38618865002123953, dphi_k_st: -1.9920777897273587, bias: 2.4978109014802654}
      swing_knee: {phi_b: -0.4761982066827876, phi_il: 0.13894504595088647, phi_k_st: 0.06485649222985292, phi_k_sw: -0.22790029274430876, phi_a_st: -0.14968525318672155, phi_a_sw: -0.35382967103936264, dphi_t_st: -0.3497878208374858, dphi_il: -0.4816875469467489, dphi_k_sw: -0.3965328764500912, dphi_a_st: 0.11833606205314043, dphi_a_sw: -0.14896065847436163, bias: 0.16221533088531506}
      stance_ankle: {phi_k_sw: -0.9683393666234981, phi_a_st: -2.9290066531724825, phi_a_sw: 0.6729324492096097, dphi_a_st: -0.3118684939997377, dphi_a_sw: 0.9813717201489988, DS: -0.9892253332734722, bias: -0.30784123674557745}
      swing_ankle: {phi_il: -0.08225893700857709, phi_k_st: 0.15089296449002318, phi_a_sw: -0.5051664011745634, dphi_t_st: 0.2669413958396775, dphi_a_st: -0.16590641515085439, dphi_a_sw: -0.5899590410210782, DS: -0.4274979328232335, bias: 0.051682626824244876}
    init:
      upper_body: {phi_b: -1.295268869475654, phi_t_st: -0.2667502421227139, phi_il: 0.1363772859144557, phi_k_st: 0.10147437888681665, phi_k_sw: 0.3893916006131907, phi_a_st: 0.06083811140945193, dphi_b: 0.9086575550724386, dphi_il: -0.1522892896962325, dphi_k_sw: 0.1832232436348067, bias: -0.23881714272946833}
      inter_leg: {phi_t_st: 0.04621592834865946, phi_il: -0.19593947586070323, phi_k_st: -0.007828091837956123, phi_k_sw: 0.2007802078349604, phi_a_st: -0.08802231145283326, phi_a_sw: -0.2270330448120177, dphi_b: -0.2923578418632265, dphi_il: 0.25955555176244527, DS: -0.27478974035747256, bias: 0.32201577895601824}
      stance_knee: {phi_k_st: 0.41109408245650814, dphi_t_st: 0.2507154071932378, dphi_k_st: 0.11624796851453793, bias: -0.07482682445839554}
      swing_knee: {phi_b: 0.2248386041770932, phi_il: -0.10377916504207642, phi_k_st: -0.11799243020236853, phi_k_sw: -0.07221441171638546, phi_a_st: 0.09694712218818057, phi_a_sw: 0.2396712397202883, dphi_t_st: 0.3119226102494057, dphi_il: -0.02481893090008426, dphi_k_sw: -0.522383396047712, dphi_a_st: -0.3416346465777485, dphi_a_sw: -0.16598580461578766, bias: 0.07060480242070313}
      stance_ankle: {phi_k_sw: 0.11983011603946493, phi_a_st: 0.14684186921527148, phi_a_sw: 0.32982254033230085, dphi_a_st: -0.6818819940303125, dphi_a_sw: 0.3475438546620534, DS: -0.33825032601516153, bias: 0.7819779850276847}
      swing_ankle: {phi_il: -0.09052968391959411, phi_k_st: 0.0031659341153197403, phi_a_sw: -0.2903401966649691, dphi_t_st: 0.04036242852044398, dphi_a_st: -0.10624221579062765, dphi_a_sw: -0.10338388783041873, DS: 0.10966059490509039, bias: -0.02249836902996924}

- generation: 797
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0087410092412934
    learning_rates: {upper_body: 1.018462533521598, inter_leg: 0.8047302300579624, stance_knee: 1.0855162514849623, swing_knee: 0.3444768451803546, stance_ankle: 0.9117851153403033, swing_ankle: 0.5075872551385671}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6674343815178878, phi_t_st: 0.4078134528790424, phi_il: -0.4459202316869418, phi_k_st: -0.3034245960213027, phi_k_sw: -0.49884206645934215, phi_a_st: 0.45026035080772675, dphi_b: 1.918538034665072, dphi_il: -0.44035289460545846, dphi_k_sw: 0.6109925924970849, bias: 0.7215395955794873}
      inter_leg: {phi_t_st: -0.6983368090106583, phi_il: -1.5475107009113125, phi_k_st: -0.2332053989263526, phi_k_sw: -0.39384849177540987, phi_a_st: 0.5280977696114538, phi_a_sw: 0.19836243786145422, dphi_b: 0.4883765188231242, dphi_il: -1.400627445164871, DS: -0.11164103428114266, bias: 0.797320041262319}
      stance_knee: {phi_k_st: -2.648754052527942, dphi_t_st: -0.3892191301983572, dphi_k_st: -1.9956621260690608, bias: 2.4940259412132035}
      swing_knee: {phi_b: -0.47884618590053724, phi_il: 0.13952214213945663, phi_k_st: 0.05960380221218451, phi_k_sw: -0.22213549773907476, phi_a_st: -0.14744347159583293, phi_a_sw: -0.3555772879786198, dphi_t_st: -0.35310330439855003, dphi_il: -0.47860422583725193, dphi_k_sw: -0.3924729082617367, dphi_a_st: 0.12073205050934796, dphi_a_sw: -0.14518217663220437, bias: 0.15013669970199267}
      stance_ankle: {phi_k_sw: -0.9757817846466889, phi_a_st: -2.9462074675803867, phi_a_sw: 0.7046087835716363, dphi_a_st: -0.3566896951175338, dphi_a_sw: 0.9915717989493429, DS: -1.0055278846938467, bias: -0.35136885472580925}
      swing_ankle: {phi_il: -0.0789734221626667, phi_k_st: 0.14775832300253353, phi_a_sw: -0.49773831375366717, dphi_t_st: 0.2489953720135726, dphi_a_st: -0.1631725711687944, dphi_a_sw: -0.588196580485996, DS: -0.40755682246692015, bias: 0.045907847985393054}
    init:
      upper_body: {phi_b: -1.3023788342444966, phi_t_st: -0.2659407947079597, phi_il: 0.1354960960982349, phi_k_st: 0.10949510086719003, phi_k_sw: 0.38356669924116055, phi_a_st: 0.058373642674385176, dphi_b: 0.9377633877535584, dphi_il: -0.1467991719278589, dphi_k_sw: 0.1560298494840609, bias: -0.24748746409003847}
      inter_leg: {phi_t_st: 0.07646518083923028, phi_il: -0.21512513417833204, phi_k_st: -0.011560676359690287, phi_k_sw: 0.187033566261166, phi_a_st: -0.10731933359644527, phi_a_sw: -0.20784383193421485, dphi_b: -0.2770951192851806, dphi_il: 0.27912412311898904, DS: -0.24831444734534022, bias: 0.3178414351343205}
      stance_knee: {phi_k_st: 0.38356331086130485, dphi_t_st: 0.258472913210596, dphi_k_st: 0.13327223741819602, bias: -0.08343569162383445}
      swing_knee: {phi_b: 0.22318103615006293, phi_il: -0.10446910288291127, phi_k_st: -0.11732960539837149, phi_k_sw: -0.055493345155475896, phi_a_st: 0.09564782678103616, phi_a_sw: 0.24418133984762358, dphi_t_st: 0.30505468068700775, dphi_il: -0.020727962132927845, dphi_k_sw: -0.5228906388697087, dphi_a_st: -0.34164868135002213, dphi_a_sw: -0.16064724559850718, bias: 0.07142020046818574}
      stance_ankle: {phi_k_sw: 0.12203785575429513, phi_a_st: 0.15205335395827863, phi_a_sw: 0.33163793899342114, dphi_a_st: -0.6661309159170608, dphi_a_sw: 0.34495221602626097, DS: -0.3900691743952495, bias: 0.7838982492635292}
      swing_ankle: {phi_il: -0.09959992016315501, phi_k_st: 0.004480678549676676, phi_a_sw: -0.23235160463532917, dphi_t_st: 0.0444222921747456, dphi_a_st: -0.12023093777284341, dphi_a_sw: -0.10679839175206804, DS: 0.1277623113553984, bias: -0.028641379644346935}

- generation: 798
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0430272240532577
    learning_rates: {upper_body: 1.0245845852452735, inter_leg: 0.8316688697143099, stance_knee: 1.0709128170227555, swing_knee: 0.3374560977882622, stance_ankle: 0.9382648962281224, swing_ankle: 0.5234345389239206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6836970790853918, phi_t_st: 0.3995962465644529, phi_il: -0.4135335277292671, phi_k_st: -0.31357531190723703, phi_k_sw: -0.4966383240104316, phi_a_st: 0.45989834034565075, dphi_b: 1.9097998744302151, dphi_il: -0.42212592665345966, dphi_k_sw: 0.6308447134681545, bias: 0.710291078822483}
      inter_leg: {phi_t_st: -0.7235380610075802, phi_il: -1.5298242152669548, phi_k_st: -0.24813299850737514, phi_k_sw: -0.36744232295369056, phi_a_st: 0.5557193964723324, phi_a_sw: 0.1906444471933139, dphi_b: 0.4859524533914406, dphi_il: -1.4251220664341246, DS: -0.10940143349073789, bias: 0.7919616072771734}
      stance_knee: {phi_k_st: -2.6679980907058196, dphi_t_st: -0.3703327294010784, dphi_k_st: -1.993627621192205, bias: 2.499062013598457}
      swing_knee: {phi_b: -0.4673566523055781, phi_il: 0.1393126329011115, phi_k_st: 0.06852697059075355, phi_k_sw: -0.22773259322912112, phi_a_st: -0.16410515973485518, phi_a_sw: -0.3470722297952832, dphi_t_st: -0.3436699172249929, dphi_il: -0.4820880159919769, dphi_k_sw: -0.3893788780255104, dphi_a_st: 0.12170848799613727, dphi_a_sw: -0.14209838157780288, bias: 0.1607869703798442}
      stance_ankle: {phi_k_sw: -0.9780979645140897, phi_a_st: -2.945680738312549, phi_a_sw: 0.6611811633013336, dphi_a_st: -0.31474003577814874, dphi_a_sw: 0.9915731385485972, DS: -1.0043741962808832, bias: -0.34370680668464604}
      swing_ankle: {phi_il: -0.0907048968107725, phi_k_st: 0.17291609777199687, phi_a_sw: -0.47834151867760744, dphi_t_st: 0.26790909161924814, dphi_a_st: -0.16255020164972828, dphi_a_sw: -0.5921305617464083, DS: -0.40767820968960783, bias: 0.04608701983078597}
    init:
      upper_body: {phi_b: -1.3085156484207896, phi_t_st: -0.29302178346508284, phi_il: 0.19708665817566812, phi_k_st: 0.11461653304170688, phi_k_sw: 0.3772843552660896, phi_a_st: 0.06223318856110328, dphi_b: 0.751116737503055, dphi_il: -0.133484120451701, dphi_k_sw: 0.18308755733958862, bias: -0.23956540393360723}
      inter_leg: {phi_t_st: 0.03194862700715057, phi_il: -0.2062017799694003, phi_k_st: -0.0068976391023808595, phi_k_sw: 0.19554007497960618, phi_a_st: -0.09228502743355642, phi_a_sw: -0.21314683661228553, dphi_b: -0.2602985844404737, dphi_il: 0.2917789633872136, DS: -0.2923981571725558, bias: 0.33398223124026827}
      stance_knee: {phi_k_st: 0.40440641409399714, dphi_t_st: 0.23174902526521104, dphi_k_st: 0.13768366457969544, bias: -0.07114420316850559}
      swing_knee: {phi_b: 0.20504393505284838, phi_il: -0.10292137654987642, phi_k_st: -0.12650699371250732, phi_k_sw: -0.07519730676898148, phi_a_st: 0.11268943020752901, phi_a_sw: 0.2227093925214648, dphi_t_st: 0.3142172641358739, dphi_il: -0.030201932749923135, dphi_k_sw: -0.522947226984379, dphi_a_st: -0.33915398245899436, dphi_a_sw: -0.16519014352869202, bias: 0.06515551481786945}
      stance_ankle: {phi_k_sw: 0.1105514411443339, phi_a_st: 0.17712077025518588, phi_a_sw: 0.32117110641539875, dphi_a_st: -0.6740224210461295, dphi_a_sw: 0.34354866937165107, DS: -0.3967252660513743, bias: 0.7760602118257094}
      swing_ankle: {phi_il: -0.09407096709790162, phi_k_st: 0.004582690270744185, phi_a_sw: -0.2820907161271414, dphi_t_st: 0.03877903055698339, dphi_a_st: -0.14647680381589356, dphi_a_sw: -0.10387637632503154, DS: 0.14031199617156684, bias: -0.031911820971091964}

- generation: 799
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9872629440871825
    learning_rates: {upper_body: 1.0523958632278463, inter_leg: 0.8027687302720199, stance_knee: 1.1059531173075439, swing_knee: 0.3468575172669119, stance_ankle: 0.9100060036895992, swing_ankle: 0.5209975268798068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6956373053361518, phi_t_st: 0.3814058936862854, phi_il: -0.44356504475924985, phi_k_st: -0.3288395269347695, phi_k_sw: -0.4694158897428037, phi_a_st: 0.45893938565644327, dphi_b: 1.9056252062674026, dphi_il: -0.41350200975653806, dphi_k_sw: 0.6192488716504909, bias: 0.7316716122456262}
      inter_leg: {phi_t_st: -0.7023728653124008, phi_il: -1.5413912477490357, phi_k_st: -0.2405862434230568, phi_k_sw: -0.3844510886458512, phi_a_st: 0.5394546211660107, phi_a_sw: 0.20628690721841259, dphi_b: 0.5043784425874644, dphi_il: -1.4186628167075301, DS: -0.0805559075559049, bias: 0.8061770995836521}
      stance_knee: {phi_k_st: -2.6674453894109775, dphi_t_st: -0.3945698137525627, dphi_k_st: -1.9984881636369138, bias: 2.5006512161844503}
      swing_knee: {phi_b: -0.47070768038688826, phi_il: 0.13316769349382684, phi_k_st: 0.06183118566960423, phi_k_sw: -0.21471387499590358, phi_a_st: -0.15864422217936344, phi_a_sw: -0.33349553773543894, dphi_t_st: -0.34875395202690146, dphi_il: -0.48776081300976487, dphi_k_sw: -0.39690996607757, dphi_a_st: 0.11552767415276798, dphi_a_sw: -0.16606085001095217, bias: 0.16627924898556634}
      stance_ankle: {phi_k_sw: -0.9670622475880188, phi_a_st: -2.958431074084953, phi_a_sw: 0.7113379869870479, dphi_a_st: -0.3160944564977161, dphi_a_sw: 1.0035987652653917, DS: -0.9734812582229666, bias: -0.3691834149322065}
      swing_ankle: {phi_il: -0.07604081687772431, phi_k_st: 0.14001042488272616, phi_a_sw: -0.48377554517958515, dphi_t_st: 0.2618776250044533, dphi_a_st: -0.16918179165631736, dphi_a_sw: -0.571751223686964, DS: -0.4251787459537726, bias: 0.049239128071246405}
    init:
      upper_body: {phi_b: -1.2770900026197467, phi_t_st: -0.2708772604298077, phi_il: 0.17902981061871429, phi_k_st: 0.10372204704495329, phi_k_sw: 0.35078908986240165, phi_a_st: 0.07753143453849823, dphi_b: 0.9284718327641694, dphi_il: -0.16653864775379346, dphi_k_sw: 0.1671867094342956, bias: -0.2422615760834283}
      inter_leg: {phi_t_st: 0.0719674413859333, phi_il: -0.18446451870177558, phi_k_st: -0.012523504481608671, phi_k_sw: 0.1883175334629698, phi_a_st: -0.09652164280703344, phi_a_sw: -0.22536834844984927, dphi_b: -0.2733688720022274, dphi_il: 0.26536155698451425, DS: -0.2942909076446345, bias: 0.3162737884823757}
      stance_knee: {phi_k_st: 0.3694746527866585, dphi_t_st: 0.2814750303783567, dphi_k_st: 0.13156437485096267, bias: -0.09880698346933213}
      swing_knee: {phi_b: 0.20109653748378833, phi_il: -0.1154431674489881, phi_k_st: -0.11030262572527094, phi_k_sw: -0.06628276755483568, phi_a_st: 0.087923526438494, phi_a_sw: 0.23179368008417459, dphi_t_st: 0.2928507765878069, dphi_il: -0.03903727702604267, dphi_k_sw: -0.5231178795118107, dphi_a_st: -0.3365602364355488, dphi_a_sw: -0.1475957028622245, bias: 0.06815577729025175}
      stance_ankle: {phi_k_sw: 0.12946660561149045, phi_a_st: 0.16046527755896162, phi_a_sw: 0.31314150100545085, dphi_a_st: -0.7321939757423791, dphi_a_sw: 0.345126791577622, DS: -0.3573720528187318, bias: 0.7578017401753646}
      swing_ankle: {phi_il: -0.10194166079260802, phi_k_st: 0.007905696487980724, phi_a_sw: -0.29900855685356403, dphi_t_st: 0.0504157584655947, dphi_a_st: -0.13843594374798804, dphi_a_sw: -0.10016705585433758, DS: 0.13164620729476242, bias: 0.004281610520604429}

- generation: 800
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9998381696437376
    learning_rates: {upper_body: 1.0063529044060915, inter_leg: 0.8124969864992896, stance_knee: 1.090129610168439, swing_knee: 0.33229875664887365, stance_ankle: 0.9073788371901939, swing_ankle: 0.51005867623501}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.663700549979738, phi_t_st: 0.39570305106081455, phi_il: -0.4472421702236395, phi_k_st: -0.31023528327999306, phi_k_sw: -0.4713524176024933, phi_a_st: 0.44842239541993406, dphi_b: 1.8998981477979164, dphi_il: -0.4265851037635592, dphi_k_sw: 0.6070093821653981, bias: 0.6780795538468991}
      inter_leg: {phi_t_st: -0.7214461361204607, phi_il: -1.5445703722379078, phi_k_st: -0.23565586908673616, phi_k_sw: -0.3712637162649538, phi_a_st: 0.5190462826762384, phi_a_sw: 0.20623828632199714, dphi_b: 0.49944163383694207, dphi_il: -1.4109550881091353, DS: -0.08302926121041583, bias: 0.8002025989890972}
      stance_knee: {phi_k_st: -2.661689902199815, dphi_t_st: -0.3995399289319816, dphi_k_st: -1.9944443161411893, bias: 2.5107148507095887}
      swing_knee: {phi_b: -0.47392986799243086, phi_il: 0.13788115551887092, phi_k_st: 0.06032382685396598, phi_k_sw: -0.21751692567268333, phi_a_st: -0.14983016738236413, phi_a_sw: -0.3527694042508122, dphi_t_st: -0.34985538896977625, dphi_il: -0.48621494977437935, dphi_k_sw: -0.3979764437446165, dphi_a_st: 0.12497597299551251, dphi_a_sw: -0.15822847131966114, bias: 0.15428985643398518}
      stance_ankle: {phi_k_sw: -0.9574316590617957, phi_a_st: -2.9275465591841887, phi_a_sw: 0.7106185615225169, dphi_a_st: -0.3502910580975527, dphi_a_sw: 0.9618323954729776, DS: -0.999700375683295, bias: -0.29378541220262105}
      swing_ankle: {phi_il: -0.0667346653218536, phi_k_st: 0.14407371167764815, phi_a_sw: -0.5140408061520279, dphi_t_st: 0.25613909450295214, dphi_a_st: -0.16869450695360388, dphi_a_sw: -0.590337920715835, DS: -0.42191346104049793, bias: 0.055126354670193396}
    init:
      upper_body: {phi_b: -1.2813035261744152, phi_t_st: -0.27013497406195336, phi_il: 0.12497653602069059, phi_k_st: 0.09943180150134903, phi_k_sw: 0.39485181469116365, phi_a_st: 0.06369147807883818, dphi_b: 0.8877079719452233, dphi_il: -0.1310447169380994, dphi_k_sw: 0.14843197354242124, bias: -0.19957003836661158}
      inter_leg: {phi_t_st: 0.03673011237235474, phi_il: -0.18994422096463343, phi_k_st: -0.016011509285067022, phi_k_sw: 0.19943892267470742, phi_a_st: -0.10549346987420152, phi_a_sw: -0.24051360874145603, dphi_b: -0.2881430520219946, dphi_il: 0.26950927742154634, DS: -0.2756394665753075, bias: 0.31905422148455087}
      stance_knee: {phi_k_st: 0.38024715814874005, dphi_t_st: 0.2542402613651348, dphi_k_st: 0.14152794039692213, bias: -0.08249302885455968}
      swing_knee: {phi_b: 0.2222074809411594, phi_il: -0.10523979863954883, phi_k_st: -0.12116069998380236, phi_k_sw: -0.07031541392909736, phi_a_st: 0.09586836537909615, phi_a_sw: 0.2411891676740744, dphi_t_st: 0.31231487969355254, dphi_il: -0.018715407445864536, dphi_k_sw: -0.5260635750488932, dphi_a_st: -0.3439548843417197, dphi_a_sw: -0.15326713632450933, bias: 0.07063873340082441}
      stance_ankle: {phi_k_sw: 0.13634078117940712, phi_a_st: 0.14782563196768764, phi_a_sw: 0.3228495570577038, dphi_a_st: -0.6344521555254401, dphi_a_sw: 0.3505484603793563, DS: -0.3405489049746124, bias: 0.7776157078851879}
      swing_ankle: {phi_il: -0.10046133532326863, phi_k_st: 0.004397790829915139, phi_a_sw: -0.29975663160739746, dphi_t_st: 0.05417370077597869, dphi_a_st: -0.11674787916642629, dphi_a_sw: -0.10372756271658884, DS: 0.11733363499724032, bias: -0.018061219778776075}

- generation: 801
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9872629440871825
    learning_rates: {upper_body: 1.0523958632278463, inter_leg: 0.8027687302720199, stance_knee: 1.1059531173075439, swing_knee: 0.3468575172669119, stance_ankle: 0.9100060036895992, swing_ankle: 0.5209975268798068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.694690344112297, phi_t_st: 0.3814058936862854, phi_il: -0.44356504475924985, phi_k_st: -0.3288395269347695, phi_k_sw: -0.4724046513621181, phi_a_st: 0.45893938565644327, dphi_b: 1.9005566206491373, dphi_il: -0.41350200975653806, dphi_k_sw: 0.6090856667400514, bias: 0.7316716122456262}
      inter_leg: {phi_t_st: -0.7000539750625953, phi_il: -1.5429232565037634, phi_k_st: -0.2405862434230568, phi_k_sw: -0.3844510886458512, phi_a_st: 0.5722341095951805, phi_a_sw: 0.20657739350338067, dphi_b: 0.5043784425874644, dphi_il: -1.4186628167075301, DS: -0.0805559075559049, bias: 0.8015379196686001}
      stance_knee: {phi_k_st: -2.6674453894109775, dphi_t_st: -0.3774908457835837, dphi_k_st: -1.9984881636369138, bias: 2.492432526197968}
      swing_knee: {phi_b: -0.46183935666727355, phi_il: 0.13319299374080282, phi_k_st: 0.06141130445520715, phi_k_sw: -0.21471387499590358, phi_a_st: -0.15864422217936344, phi_a_sw: -0.3337052419111049, dphi_t_st: -0.34875395202690146, dphi_il: -0.47696304774477527, dphi_k_sw: -0.3972149293066796, dphi_a_st: 0.11552767415276798, dphi_a_sw: -0.16606085001095217, bias: 0.16627924898556634}
      stance_ankle: {phi_k_sw: -0.9760801978989408, phi_a_st: -2.963241565012223, phi_a_sw: 0.7113379869870479, dphi_a_st: -0.3160944564977161, dphi_a_sw: 1.0083112305969366, DS: -1.018362648102802, bias: -0.36749087552456916}
      swing_ankle: {phi_il: -0.07604081687772431, phi_k_st: 0.15263083630407437, phi_a_sw: -0.4802128687105861, dphi_t_st: 0.2689270992791145, dphi_a_st: -0.16918179165631736, dphi_a_sw: -0.571751223686964, DS: -0.4236855273591466, bias: 0.04823896411409759}
    init:
      upper_body: {phi_b: -1.2837049454502338, phi_t_st: -0.2708772604298077, phi_il: 0.17902981061871429, phi_k_st: 0.10372204704495329, phi_k_sw: 0.3395757848549423, phi_a_st: 0.07753143453849823, dphi_b: 0.9252682591379885, dphi_il: -0.16653864775379346, dphi_k_sw: 0.1852351376354432, bias: -0.2422615760834283}
      inter_leg: {phi_t_st: 0.07480145923973892, phi_il: -0.17511001395326425, phi_k_st: -0.012523504481608671, phi_k_sw: 0.1883175334629698, phi_a_st: -0.09569611414234325, phi_a_sw: -0.22161276350598022, dphi_b: -0.2733688720022274, dphi_il: 0.26536155698451425, DS: -0.2942909076446345, bias: 0.31745010999543066}
      stance_knee: {phi_k_st: 0.3694746527866585, dphi_t_st: 0.28802531796241365, dphi_k_st: 0.13156437485096267, bias: -0.09889512128062312}
      swing_knee: {phi_b: 0.20239304862579593, phi_il: -0.11607220700592737, phi_k_st: -0.1210897121520194, phi_k_sw: -0.06628276755483568, phi_a_st: 0.087923526438494, phi_a_sw: 0.2306791019230103, dphi_t_st: 0.2928507765878069, dphi_il: -0.018664508222397548, dphi_k_sw: -0.530122745132088, dphi_a_st: -0.3365602364355488, dphi_a_sw: -0.1475957028622245, bias: 0.06815577729025175}
      stance_ankle: {phi_k_sw: 0.12708466987251746, phi_a_st: 0.09926975908782544, phi_a_sw: 0.31314150100545085, dphi_a_st: -0.7321939757423791, dphi_a_sw: 0.33813774448563977, DS: -0.3812138751838866, bias: 0.7628940652638752}
      swing_ankle: {phi_il: -0.10194166079260802, phi_k_st: 0.0021476015182878183, phi_a_sw: -0.2997561221191276, dphi_t_st: 0.03356542803103321, dphi_a_st: -0.13843594374798804, dphi_a_sw: -0.10016705585433758, DS: 0.1366658932208792, bias: 0.0009630919080349711}

- generation: 802
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9426017693337883
    learning_rates: {upper_body: 1.0288749225250144, inter_leg: 0.8148251279207365, stance_knee: 1.0683968650686306, swing_knee: 0.34154779614275843, stance_ankle: 0.953889314035943, swing_ankle: 0.5268862217219262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7214969084493326, phi_t_st: 0.37434169112495, phi_il: -0.4157376428733566, phi_k_st: -0.3211592659757181, phi_k_sw: -0.4844388628955721, phi_a_st: 0.47390645091819245, dphi_b: 1.920696873063262, dphi_il: -0.43447160007930147, dphi_k_sw: 0.6045417276464146, bias: 0.7247809865838989}
      inter_leg: {phi_t_st: -0.6969612933968676, phi_il: -1.5244341867314422, phi_k_st: -0.23509681175168792, phi_k_sw: -0.39190299104930176, phi_a_st: 0.5615914721875879, phi_a_sw: 0.1999613637769391, dphi_b: 0.49693319721269913, dphi_il: -1.4195281318623834, DS: -0.09332991962232004, bias: 0.80301965133171}
      stance_knee: {phi_k_st: -2.6730096298947443, dphi_t_st: -0.39345374713693526, dphi_k_st: -1.9521814140628633, bias: 2.5010719190804465}
      swing_knee: {phi_b: -0.47511216939898465, phi_il: 0.137878678278274, phi_k_st: 0.06159426145738266, phi_k_sw: -0.22837947505926567, phi_a_st: -0.15080990280740142, phi_a_sw: -0.33887656664863713, dphi_t_st: -0.35333542694111675, dphi_il: -0.4763327767153947, dphi_k_sw: -0.3971670946709306, dphi_a_st: 0.11490147954334386, dphi_a_sw: -0.14693465997448604, bias: 0.15657273558102758}
      stance_ankle: {phi_k_sw: -0.9762245660260271, phi_a_st: -2.9701157749060045, phi_a_sw: 0.675339543125881, dphi_a_st: -0.32308438601400324, dphi_a_sw: 1.010027075139062, DS: -1.0371602383540888, bias: -0.3001239060738111}
      swing_ankle: {phi_il: -0.07793818086586016, phi_k_st: 0.15122951467959916, phi_a_sw: -0.5101365983733959, dphi_t_st: 0.25764863961812096, dphi_a_st: -0.15373086902339247, dphi_a_sw: -0.5949761220065994, DS: -0.4200105042415361, bias: 0.049460888976355}
    init:
      upper_body: {phi_b: -1.2766217128711834, phi_t_st: -0.30751031196110823, phi_il: 0.18405409031122413, phi_k_st: 0.12494104168215273, phi_k_sw: 0.35814948201778485, phi_a_st: 0.06327749012371936, dphi_b: 0.9146229652521898, dphi_il: -0.15979437138657088, dphi_k_sw: 0.19701176181153937, bias: -0.2209837500478819}
      inter_leg: {phi_t_st: 0.06838198574343152, phi_il: -0.20241649633554462, phi_k_st: -0.002715681795501565, phi_k_sw: 0.18395491640339995, phi_a_st: -0.0886967122114663, phi_a_sw: -0.23544893725839072, dphi_b: -0.2545885620077719, dphi_il: 0.2766224360022198, DS: -0.2816463616949356, bias: 0.32049299850745205}
      stance_knee: {phi_k_st: 0.37672139453965475, dphi_t_st: 0.25083701342701287, dphi_k_st: 0.17233368822459919, bias: -0.05927443847262478}
      swing_knee: {phi_b: 0.2204605229893432, phi_il: -0.09875751063774273, phi_k_st: -0.12402943421574417, phi_k_sw: -0.0566398591906668, phi_a_st: 0.10211834931325996, phi_a_sw: 0.23383452961794213, dphi_t_st: 0.30800095138491934, dphi_il: -0.01978339824019978, dphi_k_sw: -0.5193124564499547, dphi_a_st: -0.33578646098535075, dphi_a_sw: -0.15625879806507476, bias: 0.05433949913293711}
      stance_ankle: {phi_k_sw: 0.09952258834266939, phi_a_st: 0.09694527110095831, phi_a_sw: 0.3557506733737027, dphi_a_st: -0.6822246671911837, dphi_a_sw: 0.33308662783183024, DS: -0.3851217259412541, bias: 0.7837473324609523}
      swing_ankle: {phi_il: -0.09174766334095721, phi_k_st: 0.004319981757459207, phi_a_sw: -0.29798193661176814, dphi_t_st: 0.02123355783455787, dphi_a_st: -0.1493201232969463, dphi_a_sw: -0.09916211297920086, DS: 0.12648808629122124, bias: -0.023264905312860608}

- generation: 803
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0607431008373684
    learning_rates: {upper_body: 1.0606209713889783, inter_leg: 0.801108228061448, stance_knee: 1.08928227032306, swing_knee: 0.33691288024745525, stance_ankle: 0.9461437301954749, swing_ankle: 0.5251456633073098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6894513221991856, phi_t_st: 0.3981136595483119, phi_il: -0.41891137917912996, phi_k_st: -0.3312171093973832, phi_k_sw: -0.491319737165897, phi_a_st: 0.44127250433858406, dphi_b: 1.9151126539236984, dphi_il: -0.4269199935493867, dphi_k_sw: 0.6013916564152195, bias: 0.7163171289589872}
      inter_leg: {phi_t_st: -0.7384012525954823, phi_il: -1.5354476675274784, phi_k_st: -0.22024968026310732, phi_k_sw: -0.3859422113396085, phi_a_st: 0.5551048192711117, phi_a_sw: 0.1722766977711282, dphi_b: 0.48449234215687165, dphi_il: -1.4059079780123942, DS: -0.08238370425264648, bias: 0.7903266156711556}
      stance_knee: {phi_k_st: -2.6703717541615446, dphi_t_st: -0.3918182880345134, dphi_k_st: -1.992627374934284, bias: 2.4922038910781934}
      swing_knee: {phi_b: -0.4822123085879139, phi_il: 0.14603300223924326, phi_k_st: 0.06007861324017247, phi_k_sw: -0.21670182454599374, phi_a_st: -0.16800984349107675, phi_a_sw: -0.330738801319387, dphi_t_st: -0.3439179302700567, dphi_il: -0.47496145035908494, dphi_k_sw: -0.39097774512978833, dphi_a_st: 0.12273224550427698, dphi_a_sw: -0.1470721170847064, bias: 0.16527916333203768}
      stance_ankle: {phi_k_sw: -0.9924159791192185, phi_a_st: -2.9550772895703195, phi_a_sw: 0.6597569243257717, dphi_a_st: -0.3260894828720976, dphi_a_sw: 0.9899028619227468, DS: -1.007003260148982, bias: -0.311338584449265}
      swing_ankle: {phi_il: -0.0909829305564891, phi_k_st: 0.160599098776571, phi_a_sw: -0.4762485067585426, dphi_t_st: 0.26073618000927057, dphi_a_st: -0.16215925956613925, dphi_a_sw: -0.5924567013125568, DS: -0.4055117104991411, bias: 0.04174532437466075}
    init:
      upper_body: {phi_b: -1.3224065646958616, phi_t_st: -0.298147529692964, phi_il: 0.19989180450381827, phi_k_st: 0.10872325906185015, phi_k_sw: 0.3761585333581892, phi_a_st: 0.049598736593192375, dphi_b: 0.9325542478593994, dphi_il: -0.15602141589366683, dphi_k_sw: 0.20064128872332038, bias: -0.23889354091700235}
      inter_leg: {phi_t_st: 0.027257159413011187, phi_il: -0.20874546390533003, phi_k_st: -0.0015820652418229936, phi_k_sw: 0.20455905743898695, phi_a_st: -0.09838756913077097, phi_a_sw: -0.22597931376323876, dphi_b: -0.2663046790744881, dphi_il: 0.2517088500588491, DS: -0.27692814065799704, bias: 0.3181910906494163}
      stance_knee: {phi_k_st: 0.4025037581876854, dphi_t_st: 0.2544986990009153, dphi_k_st: 0.13304391127647552, bias: -0.0640298286575988}
      swing_knee: {phi_b: 0.22577585692123306, phi_il: -0.09740698477007813, phi_k_st: -0.12624449957028241, phi_k_sw: -0.06586596210585494, phi_a_st: 0.11269772476826363, phi_a_sw: 0.23065510337333017, dphi_t_st: 0.3158483218703961, dphi_il: -0.015564178935096576, dphi_k_sw: -0.5241223660601921, dphi_a_st: -0.33595657209210683, dphi_a_sw: -0.17331755486212214, bias: 0.0635858219084645}
      stance_ankle: {phi_k_sw: 0.10209715453114225, phi_a_st: 0.1760673331553529, phi_a_sw: 0.32729217487130385, dphi_a_st: -0.6851151696779222, dphi_a_sw: 0.34094358298619415, DS: -0.3996939910143458, bias: 0.8044232796360062}
      swing_ankle: {phi_il: -0.10033563172609049, phi_k_st: -0.014740631596582395, phi_a_sw: -0.2772676333785149, dphi_t_st: 0.04740477918759416, dphi_a_st: -0.14686640063378398, dphi_a_sw: -0.11442623742783986, DS: 0.14773172979419708, bias: -0.03155522672708969}

- generation: 804
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8931422048052751
    learning_rates: {upper_body: 1.0255785518985168, inter_leg: 0.7988476076682616, stance_knee: 1.0812989741461714, swing_knee: 0.34971090763958224, stance_ankle: 0.9114047575194959, swing_ankle: 0.5531995357485262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7102236873443497, phi_t_st: 0.3949372217718278, phi_il: -0.4419982790069618, phi_k_st: -0.32735096833337823, phi_k_sw: -0.4699243739806523, phi_a_st: 0.45440711739264295, dphi_b: 1.9185308183507763, dphi_il: -0.3969102745885265, dphi_k_sw: 0.5845024142759492, bias: 0.6990200235652155}
      inter_leg: {phi_t_st: -0.6992560408755978, phi_il: -1.544783312072125, phi_k_st: -0.22522147524511074, phi_k_sw: -0.39374080839617015, phi_a_st: 0.5489818842535245, phi_a_sw: 0.20849446306273517, dphi_b: 0.4961196179429484, dphi_il: -1.402736212157734, DS: -0.08424875734285833, bias: 0.7904198912769627}
      stance_knee: {phi_k_st: -2.7121960955855786, dphi_t_st: -0.3608896797765518, dphi_k_st: -1.9469333296389542, bias: 2.533490107938}
      swing_knee: {phi_b: -0.47852455930404014, phi_il: 0.13311013355664603, phi_k_st: 0.0545230983129184, phi_k_sw: -0.22742707370037107, phi_a_st: -0.15566398383357952, phi_a_sw: -0.3403374328405769, dphi_t_st: -0.3488978332538224, dphi_il: -0.4652274468188012, dphi_k_sw: -0.3932281013631428, dphi_a_st: 0.11394628572864636, dphi_a_sw: -0.17105180860273836, bias: 0.15264481023885285}
      stance_ankle: {phi_k_sw: -0.9705392105347854, phi_a_st: -2.935862964364851, phi_a_sw: 0.6834959618674258, dphi_a_st: -0.3348614526469812, dphi_a_sw: 0.9742306810929029, DS: -1.0136993311467943, bias: -0.284341333918408}
      swing_ankle: {phi_il: -0.08270331651940893, phi_k_st: 0.15497142109065412, phi_a_sw: -0.5145649453738398, dphi_t_st: 0.26682632034481507, dphi_a_st: -0.16861675619250646, dphi_a_sw: -0.5950002682408839, DS: -0.42222140686655213, bias: 0.04133680096983521}
    init:
      upper_body: {phi_b: -1.2816374634298624, phi_t_st: -0.2905423636778133, phi_il: 0.13628542535544586, phi_k_st: 0.09241761246666672, phi_k_sw: 0.3699923125608214, phi_a_st: 0.07756400116305628, dphi_b: 0.9314100782932122, dphi_il: -0.15123639253793833, dphi_k_sw: 0.20190985706317233, bias: -0.22968241769454825}
      inter_leg: {phi_t_st: 0.06674459476999722, phi_il: -0.21802353217744883, phi_k_st: 0.01309692006819686, phi_k_sw: 0.1918053323471112, phi_a_st: -0.08967194856860254, phi_a_sw: -0.2318472183174399, dphi_b: -0.25950943419239325, dphi_il: 0.27569221800285215, DS: -0.2766504301050816, bias: 0.3260275615365341}
      stance_knee: {phi_k_st: 0.37745612666804473, dphi_t_st: 0.2699912793737822, dphi_k_st: 0.18661513769679822, bias: -0.05549244509011378}
      swing_knee: {phi_b: 0.21995041041742316, phi_il: -0.14551338252348323, phi_k_st: -0.11140653981685668, phi_k_sw: -0.06871792859367797, phi_a_st: 0.08878043158162509, phi_a_sw: 0.22834736069540207, dphi_t_st: 0.2882018845475187, dphi_il: -0.01934803254151616, dphi_k_sw: -0.5284542429004878, dphi_a_st: -0.3361459018158756, dphi_a_sw: -0.14031917806969105, bias: 0.07558367350197558}
      stance_ankle: {phi_k_sw: 0.10951139042160145, phi_a_st: 0.15443149735435477, phi_a_sw: 0.3126448419917806, dphi_a_st: -0.6636074368129797, dphi_a_sw: 0.3385501625344716, DS: -0.3721015416712816, bias: 0.7883218894600315}
      swing_ankle: {phi_il: -0.0941849057135032, phi_k_st: 0.0036434086702768747, phi_a_sw: -0.29075090846728496, dphi_t_st: 0.05438326763513865, dphi_a_st: -0.10216061364398962, dphi_a_sw: -0.10263208252233674, DS: 0.10196009035297485, bias: 0.004179004275779362}

- generation: 805
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9066730300699728
    learning_rates: {upper_body: 1.0316470267770081, inter_leg: 0.793688042561923, stance_knee: 1.107545697345036, swing_knee: 0.35204139084618213, stance_ankle: 0.9119193341248297, swing_ankle: 0.49735861451055025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.679271211080137, phi_t_st: 0.3721501268375347, phi_il: -0.4471987489554008, phi_k_st: -0.3357034223538919, phi_k_sw: -0.4960778848107748, phi_a_st: 0.4499689895218562, dphi_b: 1.9149712977728095, dphi_il: -0.40054336644714683, dphi_k_sw: 0.5858535643175151, bias: 0.7055661652917075}
      inter_leg: {phi_t_st: -0.7231463728862636, phi_il: -1.525760853761535, phi_k_st: -0.2433463130164109, phi_k_sw: -0.37672624017306855, phi_a_st: 0.5595555279863998, phi_a_sw: 0.2127194398559577, dphi_b: 0.49955264092733725, dphi_il: -1.4043890529064187, DS: -0.09445734202499975, bias: 0.8057399687908329}
      stance_knee: {phi_k_st: -2.646354187300824, dphi_t_st: -0.385551822970667, dphi_k_st: -1.9710372816666013, bias: 2.4871690641074204}
      swing_knee: {phi_b: -0.47910300437932796, phi_il: 0.1300938164643144, phi_k_st: 0.0676255534122509, phi_k_sw: -0.2254847154220771, phi_a_st: -0.15052647502673838, phi_a_sw: -0.3466625551075302, dphi_t_st: -0.349567030572204, dphi_il: -0.48879991755824603, dphi_k_sw: -0.3901230546090977, dphi_a_st: 0.11916539236233087, dphi_a_sw: -0.15584832316357314, bias: 0.15798285407617785}
      stance_ankle: {phi_k_sw: -0.9736289581119727, phi_a_st: -2.969231284195008, phi_a_sw: 0.7043160689538127, dphi_a_st: -0.33217289845335213, dphi_a_sw: 1.0012922120734842, DS: -1.0241807187108491, bias: -0.3617153851747305}
      swing_ankle: {phi_il: -0.0879327767180795, phi_k_st: 0.1506940926389597, phi_a_sw: -0.5174781601908958, dphi_t_st: 0.266882418936348, dphi_a_st: -0.15616534141780167, dphi_a_sw: -0.5827096812223652, DS: -0.4268410718819219, bias: 0.04178770176628937}
    init:
      upper_body: {phi_b: -1.267637989605778, phi_t_st: -0.2507104805905428, phi_il: 0.12804721766794808, phi_k_st: 0.13318238015944914, phi_k_sw: 0.4072036820964177, phi_a_st: 0.0855128296810546, dphi_b: 0.9151271143648767, dphi_il: -0.1465577628433325, dphi_k_sw: 0.21028616083113372, bias: -0.25530030212335786}
      inter_leg: {phi_t_st: 0.02935027512749749, phi_il: -0.2040155824290464, phi_k_st: -0.013400934256447155, phi_k_sw: 0.20345962710651463, phi_a_st: -0.09563985990828874, phi_a_sw: -0.21187299213974378, dphi_b: -0.2578696204736568, dphi_il: 0.27565496658250477, DS: -0.2801707666377442, bias: 0.3226050618680103}
      stance_knee: {phi_k_st: 0.37111046078435483, dphi_t_st: 0.25329098583973764, dphi_k_st: 0.18536052774011355, bias: -0.06173017607491378}
      swing_knee: {phi_b: 0.2287956788830173, phi_il: -0.10546860113594024, phi_k_st: -0.12621965772655788, phi_k_sw: -0.06407559209174156, phi_a_st: 0.08278818818056637, phi_a_sw: 0.23894228068633835, dphi_t_st: 0.3039393519447306, dphi_il: -0.03656264033965965, dphi_k_sw: -0.5262656467555994, dphi_a_st: -0.33956613257566726, dphi_a_sw: -0.1596131832495143, bias: 0.07155215432401539}
      stance_ankle: {phi_k_sw: 0.11303632277677653, phi_a_st: 0.10183719919445867, phi_a_sw: 0.3209238379697518, dphi_a_st: -0.6617372964332241, dphi_a_sw: 0.3369275628099381, DS: -0.34235342847447003, bias: 0.7818542446516558}
      swing_ankle: {phi_il: -0.08780698810544836, phi_k_st: -0.0006397840448845041, phi_a_sw: -0.29430760616171087, dphi_t_st: 0.046892064743223744, dphi_a_st: -0.15384132487485241, dphi_a_sw: -0.1081112431646988, DS: 0.10717643367385556, bias: 0.0019170608030658828}

- generation: 806
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9644697290567902
    learning_rates: {upper_body: 1.0372922092857422, inter_leg: 0.7982847670431295, stance_knee: 1.1036096813962748, swing_knee: 0.3439264949105986, stance_ankle: 0.9000969360234384, swing_ankle: 0.4906468491735997}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.718441840001013, phi_t_st: 0.35958417888282057, phi_il: -0.45242838254794193, phi_k_st: -0.3343144639592199, phi_k_sw: -0.4853689632627603, phi_a_st: 0.4345230128592194, dphi_b: 1.9136091831552333, dphi_il: -0.4026045775471969, dphi_k_sw: 0.61333759895063, bias: 0.7150787438368176}
      inter_leg: {phi_t_st: -0.698043923277333, phi_il: -1.551630182285719, phi_k_st: -0.2425644849990232, phi_k_sw: -0.38878039433120426, phi_a_st: 0.5572207289948414, phi_a_sw: 0.20195157754025805, dphi_b: 0.4851815154634422, dphi_il: -1.422040074624804, DS: -0.10964640203091928, bias: 0.8010093736629148}
      stance_knee: {phi_k_st: -2.713368330610604, dphi_t_st: -0.39890119979472005, dphi_k_st: -2.0277420932533317, bias: 2.508648142585138}
      swing_knee: {phi_b: -0.4757022562470862, phi_il: 0.1342022098580779, phi_k_st: 0.06843211009887974, phi_k_sw: -0.21999769411837064, phi_a_st: -0.1510745986097507, phi_a_sw: -0.3449965291234701, dphi_t_st: -0.3505417703934982, dphi_il: -0.48731910201348155, dphi_k_sw: -0.3933405534682484, dphi_a_st: 0.1168291097330488, dphi_a_sw: -0.14672608521062835, bias: 0.15675762427456333}
      stance_ankle: {phi_k_sw: -0.9849844023201921, phi_a_st: -2.960803567615144, phi_a_sw: 0.706381679014997, dphi_a_st: -0.33588841351339704, dphi_a_sw: 0.9886435641764816, DS: -1.0390026010499713, bias: -0.2921943594170742}
      swing_ankle: {phi_il: -0.07634464253577958, phi_k_st: 0.1474251650732533, phi_a_sw: -0.5108210724441524, dphi_t_st: 0.2567952224022468, dphi_a_st: -0.165604554787186, dphi_a_sw: -0.5914394978657427, DS: -0.43540481046173135, bias: 0.04879526481942225}
    init:
      upper_body: {phi_b: -1.2795416590760733, phi_t_st: -0.24258686959690523, phi_il: 0.14729091813076162, phi_k_st: 0.13042272934216104, phi_k_sw: 0.4072709585636029, phi_a_st: 0.08556402590714123, dphi_b: 0.9223961363464075, dphi_il: -0.17607716261616493, dphi_k_sw: 0.1636391409216114, bias: -0.23911150986519586}
      inter_leg: {phi_t_st: 0.0799600949058671, phi_il: -0.1806727686484995, phi_k_st: -0.013543087692378209, phi_k_sw: 0.18139130997824945, phi_a_st: -0.08672132049912927, phi_a_sw: -0.21751947344392758, dphi_b: -0.262630536913917, dphi_il: 0.2660821560050573, DS: -0.277789277177064, bias: 0.31063832552804044}
      stance_knee: {phi_k_st: 0.3747308003995045, dphi_t_st: 0.2867442718894888, dphi_k_st: 0.17458622919367392, bias: -0.05692089338340739}
      swing_knee: {phi_b: 0.21472233861533283, phi_il: -0.10097973327471395, phi_k_st: -0.12755109097923145, phi_k_sw: -0.06801037875466062, phi_a_st: 0.08269513719237906, phi_a_sw: 0.23993463188165848, dphi_t_st: 0.31287397676353823, dphi_il: -0.039822591596673604, dphi_k_sw: -0.5321874391822016, dphi_a_st: -0.3491220356287821, dphi_a_sw: -0.15650840024386165, bias: 0.06927130314537107}
      stance_ankle: {phi_k_sw: 0.1067964731269795, phi_a_st: 0.10012965595113697, phi_a_sw: 0.31535868629906527, dphi_a_st: -0.6373740923701356, dphi_a_sw: 0.33283237829742696, DS: -0.38547105864855796, bias: 0.7791996751736914}
      swing_ankle: {phi_il: -0.10268458663765587, phi_k_st: 0.008551156384458436, phi_a_sw: -0.2987351872480134, dphi_t_st: 0.017252278641492834, dphi_a_st: -0.14882589071066538, dphi_a_sw: -0.10820818306907228, DS: 0.11324520833024111, bias: 0.009742303741078621}

- generation: 807
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0122759277443172
    learning_rates: {upper_body: 1.0245572617433647, inter_leg: 0.8120238887396894, stance_knee: 1.1106603924226177, swing_knee: 0.3377022511907498, stance_ankle: 0.9513707144847457, swing_ankle: 0.5055702557979413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6934775127064705, phi_t_st: 0.3675450976649227, phi_il: -0.41788418980800346, phi_k_st: -0.33700554846929187, phi_k_sw: -0.5034305527883186, phi_a_st: 0.4374656336527089, dphi_b: 1.914914663148737, dphi_il: -0.4236652545013579, dphi_k_sw: 0.5993842989713455, bias: 0.7148477422258603}
      inter_leg: {phi_t_st: -0.7193688549550931, phi_il: -1.542973669855626, phi_k_st: -0.24949381078553753, phi_k_sw: -0.38783129102914016, phi_a_st: 0.5525520970339575, phi_a_sw: 0.2136373919011889, dphi_b: 0.5010754185993895, dphi_il: -1.4253733500306625, DS: -0.08012558256366754, bias: 0.8040265400869989}
      stance_knee: {phi_k_st: -2.6797118213425435, dphi_t_st: -0.3877183345308976, dphi_k_st: -1.9991516103438167, bias: 2.49711194505558}
      swing_knee: {phi_b: -0.4813299720992598, phi_il: 0.1283725284786408, phi_k_st: 0.06073501929602661, phi_k_sw: -0.22799858453979624, phi_a_st: -0.15348169338048354, phi_a_sw: -0.3415606923447632, dphi_t_st: -0.34712210732116655, dphi_il: -0.48250467622803744, dphi_k_sw: -0.3948213471815407, dphi_a_st: 0.11388638062840711, dphi_a_sw: -0.16147147443672524, bias: 0.1601997361229082}
      stance_ankle: {phi_k_sw: -1.00343211184176, phi_a_st: -2.9443801901465454, phi_a_sw: 0.7057997087880572, dphi_a_st: -0.3490398071483902, dphi_a_sw: 1.0046578009026568, DS: -1.0302624254002901, bias: -0.36006461474973045}
      swing_ankle: {phi_il: -0.09224458706842976, phi_k_st: 0.16014482847219766, phi_a_sw: -0.47684043235416074, dphi_t_st: 0.262793135014272, dphi_a_st: -0.16269672926892678, dphi_a_sw: -0.5934457943613912, DS: -0.4024155398911599, bias: 0.04192293546417782}
    init:
      upper_body: {phi_b: -1.2982016741413784, phi_t_st: -0.24689526148361676, phi_il: 0.17929177085863776, phi_k_st: 0.10754934753926623, phi_k_sw: 0.38278850027357036, phi_a_st: 0.08525961654794645, dphi_b: 0.9141860304861029, dphi_il: -0.1544365168469939, dphi_k_sw: 0.15834758350535222, bias: -0.22454697773963547}
      inter_leg: {phi_t_st: 0.02879521734683146, phi_il: -0.2137596653319208, phi_k_st: -0.006918866442767865, phi_k_sw: 0.20089471142378082, phi_a_st: -0.08472490443001984, phi_a_sw: -0.21424354319197325, dphi_b: -0.2672491243675526, dphi_il: 0.27757357730529153, DS: -0.2760969350940996, bias: 0.31426367948035383}
      stance_knee: {phi_k_st: 0.3873915857892952, dphi_t_st: 0.2518268017313115, dphi_k_st: 0.14158141586825296, bias: -0.08637594934170142}
      swing_knee: {phi_b: 0.2292106079224853, phi_il: -0.1002613413675249, phi_k_st: -0.1286502798994252, phi_k_sw: -0.07598381746598576, phi_a_st: 0.08935301017262604, phi_a_sw: 0.24802281691604916, dphi_t_st: 0.31140112894271316, dphi_il: -0.017144668621777267, dphi_k_sw: -0.5315650548323941, dphi_a_st: -0.33792073095189884, dphi_a_sw: -0.1588367904346654, bias: 0.0619477627601192}
      stance_ankle: {phi_k_sw: 0.10114773082377032, phi_a_st: 0.14293834791495605, phi_a_sw: 0.3244127247908339, dphi_a_st: -0.6572789756837492, dphi_a_sw: 0.34627857276139323, DS: -0.35460525822885314, bias: 0.7841997124760987}
      swing_ankle: {phi_il: -0.08863893924515052, phi_k_st: -0.011472824292394823, phi_a_sw: -0.27373477380165834, dphi_t_st: 0.04716752172584095, dphi_a_st: -0.14577043751203253, dphi_a_sw: -0.11050309354525298, DS: 0.12949814522963018, bias: -0.03197082721852805}

- generation: 808
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8875102641334767
    learning_rates: {upper_body: 1.0470199785081682, inter_leg: 0.8178839443686213, stance_knee: 1.077594081814196, swing_knee: 0.330114504240585, stance_ankle: 0.9322102509737351, swing_ankle: 0.49568124672869324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6392045382229876, phi_t_st: 0.3874605665421379, phi_il: -0.41437592844624876, phi_k_st: -0.32911162276263767, phi_k_sw: -0.5016011771303439, phi_a_st: 0.44720036837132915, dphi_b: 1.9089045444084496, dphi_il: -0.3953122500493228, dphi_k_sw: 0.640152060365925, bias: 0.705596935879485}
      inter_leg: {phi_t_st: -0.7131743433601505, phi_il: -1.5473204037954544, phi_k_st: -0.25070203921261447, phi_k_sw: -0.3716959988037479, phi_a_st: 0.5579175952656585, phi_a_sw: 0.20607419675719063, dphi_b: 0.4810437011063772, dphi_il: -1.4205501299617822, DS: -0.10642746166483483, bias: 0.8042386923135719}
      stance_knee: {phi_k_st: -2.6659119872522687, dphi_t_st: -0.3898763144233121, dphi_k_st: -2.038028739771035, bias: 2.495938964056708}
      swing_knee: {phi_b: -0.4796518280920564, phi_il: 0.12936559788641674, phi_k_st: 0.06408776292645156, phi_k_sw: -0.22975613518796634, phi_a_st: -0.14828897052659243, phi_a_sw: -0.3410483964235459, dphi_t_st: -0.342356023894352, dphi_il: -0.4729943062787319, dphi_k_sw: -0.3935822400099221, dphi_a_st: 0.12087491709635868, dphi_a_sw: -0.13785980633612743, bias: 0.16270953740496377}
      stance_ankle: {phi_k_sw: -0.9710522562041842, phi_a_st: -2.9361662752268365, phi_a_sw: 0.6583303670992682, dphi_a_st: -0.33994944119629783, dphi_a_sw: 1.0081709151008986, DS: -1.0111852207045142, bias: -0.3143160969683685}
      swing_ankle: {phi_il: -0.06484333998190926, phi_k_st: 0.14776076607142868, phi_a_sw: -0.48769360453974364, dphi_t_st: 0.2655769335934659, dphi_a_st: -0.157010572334562, dphi_a_sw: -0.5864582747345963, DS: -0.4355101891145847, bias: 0.03693082807432544}
    init:
      upper_body: {phi_b: -1.2744918464209345, phi_t_st: -0.2754272109011179, phi_il: 0.1830790160169838, phi_k_st: 0.10225683445954337, phi_k_sw: 0.38068563683421847, phi_a_st: 0.08062805096852778, dphi_b: 0.9252784150641381, dphi_il: -0.17124533020686142, dphi_k_sw: 0.1939651766423182, bias: -0.23939844714978903}
      inter_leg: {phi_t_st: 0.029774131521333565, phi_il: -0.18324330961070978, phi_k_st: -0.016533216212543705, phi_k_sw: 0.21631879089728603, phi_a_st: -0.0918076278817788, phi_a_sw: -0.23409965902542082, dphi_b: -0.24870160792079027, dphi_il: 0.26434448602645316, DS: -0.28350421229337897, bias: 0.31459993521436014}
      stance_knee: {phi_k_st: 0.393592097039306, dphi_t_st: 0.23596163317562086, dphi_k_st: 0.17370598736680734, bias: -0.0861164859068083}
      swing_knee: {phi_b: 0.22376784237088335, phi_il: -0.10144577529596532, phi_k_st: -0.12455181556757582, phi_k_sw: -0.07560260203816763, phi_a_st: 0.08948351223372422, phi_a_sw: 0.24613831550146478, dphi_t_st: 0.3147304051720942, dphi_il: -0.020540233818641052, dphi_k_sw: -0.5197199083786516, dphi_a_st: -0.33997244953387973, dphi_a_sw: -0.16768026703892902, bias: 0.0669961996089393}
      stance_ankle: {phi_k_sw: 0.11981300305168377, phi_a_st: 0.14200936516818674, phi_a_sw: 0.31844280262434077, dphi_a_st: -0.6536810651209711, dphi_a_sw: 0.36370370515351913, DS: -0.39035448223540614, bias: 0.7807358549409127}
      swing_ankle: {phi_il: -0.10075126208213273, phi_k_st: 0.005748777091637966, phi_a_sw: -0.24969927673154846, dphi_t_st: 0.04618462764460556, dphi_a_st: -0.14649019974681562, dphi_a_sw: -0.10416151357412318, DS: 0.1148456653955257, bias: -0.030945185186272976}

- generation: 809
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0233463482351828
    learning_rates: {upper_body: 1.0189202556271217, inter_leg: 0.8042874801192696, stance_knee: 1.118859073066257, swing_knee: 0.33390233221629684, stance_ankle: 0.951582478535965, swing_ankle: 0.5048585430401529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6842884966487084, phi_t_st: 0.3685198127850164, phi_il: -0.41721096627281673, phi_k_st: -0.33549778722047546, phi_k_sw: -0.49899274844207564, phi_a_st: 0.44459799746015516, dphi_b: 1.9004449301009603, dphi_il: -0.4180225586968382, dphi_k_sw: 0.598008516926922, bias: 0.7221699118908315}
      inter_leg: {phi_t_st: -0.7221160821323886, phi_il: -1.539465877472906, phi_k_st: -0.2516024748306507, phi_k_sw: -0.38481654388491804, phi_a_st: 0.5543190164785735, phi_a_sw: 0.21998776386372862, dphi_b: 0.5014611322771348, dphi_il: -1.426580918397277, DS: -0.07939062479572843, bias: 0.8040309099323173}
      stance_knee: {phi_k_st: -2.679581652888776, dphi_t_st: -0.39135209641391355, dphi_k_st: -2.005551071903424, bias: 2.4934250130741087}
      swing_knee: {phi_b: -0.4805277948990083, phi_il: 0.12968909133496961, phi_k_st: 0.05932495807426782, phi_k_sw: -0.2290006119080768, phi_a_st: -0.1533215514188448, phi_a_sw: -0.3417765520896426, dphi_t_st: -0.3482833122310965, dphi_il: -0.48432076212420566, dphi_k_sw: -0.39449874026847137, dphi_a_st: 0.11241876380466809, dphi_a_sw: -0.16125309516924646, bias: 0.16171890717366746}
      stance_ankle: {phi_k_sw: -1.0099587065365883, phi_a_st: -2.943809794348321, phi_a_sw: 0.7102336516601732, dphi_a_st: -0.34358346188344724, dphi_a_sw: 1.0059328156243108, DS: -1.0302029708244622, bias: -0.36411766468743045}
      swing_ankle: {phi_il: -0.08982418764951468, phi_k_st: 0.16103375952290633, phi_a_sw: -0.4767032325320634, dphi_t_st: 0.2560709914423942, dphi_a_st: -0.16464402313468993, dphi_a_sw: -0.5967773759524578, DS: -0.40212486581745777, bias: 0.046508686050304074}
    init:
      upper_body: {phi_b: -1.2918055801971762, phi_t_st: -0.25029606001192856, phi_il: 0.1771326956481866, phi_k_st: 0.10485690795306325, phi_k_sw: 0.38224239776659963, phi_a_st: 0.08153537142082257, dphi_b: 0.9215320419315165, dphi_il: -0.15389518593577955, dphi_k_sw: 0.1572151058203506, bias: -0.23043890810956263}
      inter_leg: {phi_t_st: 0.02830689110893986, phi_il: -0.2171504855894211, phi_k_st: -0.0022806221509796554, phi_k_sw: 0.20096028759188098, phi_a_st: -0.08241767932475531, phi_a_sw: -0.21488262479564652, dphi_b: -0.2731951177096966, dphi_il: 0.279041490759132, DS: -0.2772207307198436, bias: 0.3161022795408343}
      stance_knee: {phi_k_st: 0.38721952975984975, dphi_t_st: 0.252450942285618, dphi_k_st: 0.13655769306070706, bias: -0.08299384121435933}
      swing_knee: {phi_b: 0.22847355254780102, phi_il: -0.09987142698600882, phi_k_st: -0.12859659899564466, phi_k_sw: -0.07498483611304678, phi_a_st: 0.09045242527583537, phi_a_sw: 0.2493887002777494, dphi_t_st: 0.31119660855243314, dphi_il: -0.01726410941357696, dphi_k_sw: -0.5303879274611549, dphi_a_st: -0.3419512306548707, dphi_a_sw: -0.1570408368497789, bias: 0.060315580651553034}
      stance_ankle: {phi_k_sw: 0.09763480050368913, phi_a_st: 0.13942789441952608, phi_a_sw: 0.3234089614987616, dphi_a_st: -0.6499014182086025, dphi_a_sw: 0.3435661077589654, DS: -0.3528098648478449, bias: 0.7863106755159861}
      swing_ankle: {phi_il: -0.08457555972324776, phi_k_st: -0.011629018895867689, phi_a_sw: -0.2736749352087843, dphi_t_st: 0.052104392377484834, dphi_a_st: -0.14358176977379145, dphi_a_sw: -0.1142097399199358, DS: 0.1286494874579193, bias: -0.03388788254130446}

- generation: 810
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8531250028379616
    learning_rates: {upper_body: 1.0000758752157726, inter_leg: 0.8235232408260784, stance_knee: 1.1054113628382698, swing_knee: 0.3289266907777272, stance_ankle: 0.9118643531899826, swing_ankle: 0.49551071330444046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6685710835075078, phi_t_st: 0.36273456914017027, phi_il: -0.4091269105725965, phi_k_st: -0.33204430274316915, phi_k_sw: -0.47358676725910565, phi_a_st: 0.4137407426321076, dphi_b: 1.9339675978118813, dphi_il: -0.40452891015527226, dphi_k_sw: 0.6405060514485613, bias: 0.706731667475208}
      inter_leg: {phi_t_st: -0.6914350370115572, phi_il: -1.5044647679291827, phi_k_st: -0.2262397057027148, phi_k_sw: -0.36650589090445634, phi_a_st: 0.5631019383269609, phi_a_sw: 0.2026381149658548, dphi_b: 0.49055451121313615, dphi_il: -1.4058405733975174, DS: -0.07475220136632559, bias: 0.8072697007597485}
      stance_knee: {phi_k_st: -2.670366235048361, dphi_t_st: -0.40078103262749354, dphi_k_st: -1.952768574357885, bias: 2.50907121124345}
      swing_knee: {phi_b: -0.4739116510473042, phi_il: 0.13887307844244057, phi_k_st: 0.05380697621820687, phi_k_sw: -0.22890865707114189, phi_a_st: -0.15150137814783324, phi_a_sw: -0.33567209359659617, dphi_t_st: -0.3467250569767263, dphi_il: -0.48693438253924465, dphi_k_sw: -0.39946552255640927, dphi_a_st: 0.11718765585124165, dphi_a_sw: -0.16811988423717558, bias: 0.1698174616196752}
      stance_ankle: {phi_k_sw: -0.9706678522175158, phi_a_st: -2.9325718084776993, phi_a_sw: 0.6622597808660016, dphi_a_st: -0.31484393204742495, dphi_a_sw: 0.9505054777814002, DS: -1.0335394184065838, bias: -0.31004792951236265}
      swing_ankle: {phi_il: -0.08713033701596036, phi_k_st: 0.14447529027721817, phi_a_sw: -0.5037550245600613, dphi_t_st: 0.2602093163951125, dphi_a_st: -0.1677112469633707, dphi_a_sw: -0.5822511470875642, DS: -0.4262140920617442, bias: 0.04857562440750006}
    init:
      upper_body: {phi_b: -1.2675437800920841, phi_t_st: -0.30780523408916405, phi_il: 0.1790747370325849, phi_k_st: 0.10533103378648005, phi_k_sw: 0.3692164010378984, phi_a_st: 0.07535356705719484, dphi_b: 0.9272786747521806, dphi_il: -0.13650691190988865, dphi_k_sw: 0.17508670862618575, bias: -0.2283016573579934}
      inter_leg: {phi_t_st: 0.07734791138057666, phi_il: -0.2177174558171051, phi_k_st: -0.00947750768658658, phi_k_sw: 0.21558328373070268, phi_a_st: -0.06795660066520388, phi_a_sw: -0.22427046184461633, dphi_b: -0.2610085079697014, dphi_il: 0.2776646541764422, DS: -0.28194451215094646, bias: 0.3248916794497449}
      stance_knee: {phi_k_st: 0.3832911614791455, dphi_t_st: 0.24407324645809847, dphi_k_st: 0.15371644357212694, bias: -0.07541808372645882}
      swing_knee: {phi_b: 0.22695270577894633, phi_il: -0.10337985535927885, phi_k_st: -0.1309785386527102, phi_k_sw: -0.058875195348278515, phi_a_st: 0.08737082632706022, phi_a_sw: 0.23369171111382947, dphi_t_st: 0.3125274153969743, dphi_il: -0.026575847441228068, dphi_k_sw: -0.5271738672170657, dphi_a_st: -0.3332894140332643, dphi_a_sw: -0.14037730606209606, bias: 0.06637517520769999}
      stance_ankle: {phi_k_sw: 0.10902939117077268, phi_a_st: 0.16456376121488278, phi_a_sw: 0.32940127361113014, dphi_a_st: -0.6670942356765142, dphi_a_sw: 0.31708361196927404, DS: -0.3889002020047508, bias: 0.7746345076402829}
      swing_ankle: {phi_il: -0.08809630073358891, phi_k_st: 0.00569475067073893, phi_a_sw: -0.29645128954856775, dphi_t_st: 0.02779465277517012, dphi_a_st: -0.15546427621443631, dphi_a_sw: -0.10047388292921342, DS: 0.1242928045612798, bias: 0.005043827693071002}

- generation: 811
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9066377292735044
    learning_rates: {upper_body: 1.0283839822549963, inter_leg: 0.8042148681384508, stance_knee: 1.0678589131778375, swing_knee: 0.35817633839300395, stance_ankle: 0.9400934906341966, swing_ankle: 0.5060755269457989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6943764421473861, phi_t_st: 0.37344760069389604, phi_il: -0.4326446098846965, phi_k_st: -0.33355818582314056, phi_k_sw: -0.5168083980260014, phi_a_st: 0.4485535699845571, dphi_b: 1.91001258653674, dphi_il: -0.4374834655096076, dphi_k_sw: 0.5943233071271131, bias: 0.730092320856965}
      inter_leg: {phi_t_st: -0.7051178520050791, phi_il: -1.5299531097182621, phi_k_st: -0.24266482076735324, phi_k_sw: -0.40308678254700764, phi_a_st: 0.5699046092215742, phi_a_sw: 0.17698977270797503, dphi_b: 0.48467684413262335, dphi_il: -1.4241252436716814, DS: -0.09145688854557385, bias: 0.800811712353553}
      stance_knee: {phi_k_st: -2.671775501240443, dphi_t_st: -0.3862333044578531, dphi_k_st: -1.9586192009659353, bias: 2.5133325113854514}
      swing_knee: {phi_b: -0.47593483425063837, phi_il: 0.14352252725885728, phi_k_st: 0.058297259526126924, phi_k_sw: -0.231104739237522, phi_a_st: -0.15174956841285145, phi_a_sw: -0.33941470364303183, dphi_t_st: -0.34562382199836933, dphi_il: -0.468172285520295, dphi_k_sw: -0.39938713060980546, dphi_a_st: 0.1121119372171696, dphi_a_sw: -0.14288880310701993, bias: 0.15864043814700238}
      stance_ankle: {phi_k_sw: -0.9986058336250317, phi_a_st: -2.9518069545232373, phi_a_sw: 0.7150455137538665, dphi_a_st: -0.3344661557310616, dphi_a_sw: 1.0142759240107364, DS: -1.0365207537509742, bias: -0.29945981116278736}
      swing_ankle: {phi_il: -0.07105482079304681, phi_k_st: 0.14936794890940308, phi_a_sw: -0.5052512932982998, dphi_t_st: 0.26034655418237873, dphi_a_st: -0.16625670562544095, dphi_a_sw: -0.578785776416129, DS: -0.41904464717831774, bias: 0.05346860692772893}
    init:
      upper_body: {phi_b: -1.304936400121159, phi_t_st: -0.3207237448138771, phi_il: 0.1664901602091721, phi_k_st: 0.11761486231377932, phi_k_sw: 0.3842536662697266, phi_a_st: 0.07162311694050211, dphi_b: 0.9187435536562676, dphi_il: -0.17247026915416375, dphi_k_sw: 0.1871375257644782, bias: -0.21738316830868684}
      inter_leg: {phi_t_st: 0.0624264856678605, phi_il: -0.17526658294511666, phi_k_st: -0.01702829093176129, phi_k_sw: 0.19378879032694715, phi_a_st: -0.08782944699748965, phi_a_sw: -0.22950337063439874, dphi_b: -0.2435438609352395, dphi_il: 0.2879446224014648, DS: -0.28847384323601444, bias: 0.32278921864430865}
      stance_knee: {phi_k_st: 0.3798088515588826, dphi_t_st: 0.2356062298944107, dphi_k_st: 0.1722840537988748, bias: -0.06463743962818669}
      swing_knee: {phi_b: 0.21292031490663235, phi_il: -0.10156220825625123, phi_k_st: -0.12238473041551595, phi_k_sw: -0.05567969588773163, phi_a_st: 0.09141908074864519, phi_a_sw: 0.23054933217009213, dphi_t_st: 0.310807158827593, dphi_il: -0.017667668564738982, dphi_k_sw: -0.5345251885915627, dphi_a_st: -0.33812480714928045, dphi_a_sw: -0.1569836608685789, bias: 0.0698560802707639}
      stance_ankle: {phi_k_sw: 0.08939309948646425, phi_a_st: 0.08861543901634884, phi_a_sw: 0.3236655802502397, dphi_a_st: -0.6267698653390344, dphi_a_sw: 0.3349542253548889, DS: -0.3747169674761987, bias: 0.7832625689391944}
      swing_ankle: {phi_il: -0.0880890849716663, phi_k_st: 0.011504400424717948, phi_a_sw: -0.29990661842531713, dphi_t_st: 0.03873951539009651, dphi_a_st: -0.1484436592106164, dphi_a_sw: -0.09167777879599913, DS: 0.12806796894736594, bias: -0.015435336400906441}

- generation: 812
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8958541328262606
    learning_rates: {upper_body: 1.0455623763046646, inter_leg: 0.8093086034622654, stance_knee: 1.0720410798170286, swing_knee: 0.3407057287229005, stance_ankle: 0.888989240049975, swing_ankle: 0.5046908088392158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7045101572321886, phi_t_st: 0.3965696579796119, phi_il: -0.4249240316114239, phi_k_st: -0.3325663082766149, phi_k_sw: -0.5219480013232735, phi_a_st: 0.45776712486964316, dphi_b: 1.9177513589855995, dphi_il: -0.4210157928912274, dphi_k_sw: 0.6042146623817757, bias: 0.7089204801593014}
      inter_leg: {phi_t_st: -0.7231477319551444, phi_il: -1.5219905495390238, phi_k_st: -0.2268215471708309, phi_k_sw: -0.39911773184937355, phi_a_st: 0.5549370694271891, phi_a_sw: 0.17633890876561795, dphi_b: 0.47569652701303616, dphi_il: -1.4261190836839823, DS: -0.0854528268704463, bias: 0.8059177215920198}
      stance_knee: {phi_k_st: -2.674944471809345, dphi_t_st: -0.4049502854156284, dphi_k_st: -1.993108091771306, bias: 2.487581857344216}
      swing_knee: {phi_b: -0.4733615855018479, phi_il: 0.14234198047925797, phi_k_st: 0.05944298503975508, phi_k_sw: -0.21910442906726443, phi_a_st: -0.1536590945207291, phi_a_sw: -0.33732038823990734, dphi_t_st: -0.3454293779311977, dphi_il: -0.4877839990166802, dphi_k_sw: -0.3955215834011964, dphi_a_st: 0.12030395154944498, dphi_a_sw: -0.163499288790461, bias: 0.16120496831502842}
      stance_ankle: {phi_k_sw: -0.9757227929470896, phi_a_st: -2.9615251602041774, phi_a_sw: 0.7115563322721178, dphi_a_st: -0.3093827670459337, dphi_a_sw: 1.0076483623488222, DS: -1.0235704338023066, bias: -0.287847971634453}
      swing_ankle: {phi_il: -0.07529519699260566, phi_k_st: 0.14940110009396024, phi_a_sw: -0.510276659305836, dphi_t_st: 0.2665610704908792, dphi_a_st: -0.1772827611618349, dphi_a_sw: -0.5728931521760423, DS: -0.4227021959077485, bias: 0.04987939991337486}
    init:
      upper_body: {phi_b: -1.3143326368657346, phi_t_st: -0.2705930058378762, phi_il: 0.19506964728356696, phi_k_st: 0.09655138577158968, phi_k_sw: 0.3920906403613516, phi_a_st: 0.06536738932317639, dphi_b: 0.8990138189779683, dphi_il: -0.1384008094875342, dphi_k_sw: 0.19030314977405696, bias: -0.21227238674196938}
      inter_leg: {phi_t_st: 0.036387355367011695, phi_il: -0.20555878187273646, phi_k_st: 0.018755327881237092, phi_k_sw: 0.19620617452115183, phi_a_st: -0.10366147519040372, phi_a_sw: -0.2292883064731457, dphi_b: -0.2666966082016626, dphi_il: 0.2891477857990776, DS: -0.28211892270380623, bias: 0.3467294355306574}
      stance_knee: {phi_k_st: 0.34661244253357726, dphi_t_st: 0.24208195276954286, dphi_k_st: 0.14889009480413778, bias: -0.07531016173695428}
      swing_knee: {phi_b: 0.22178210391355077, phi_il: -0.10018192709788148, phi_k_st: -0.12742680994228706, phi_k_sw: -0.062477616639808824, phi_a_st: 0.10467198101802155, phi_a_sw: 0.23364907951536373, dphi_t_st: 0.30814175920902626, dphi_il: -0.027886897231837383, dphi_k_sw: -0.5294927068364382, dphi_a_st: -0.33395402673140784, dphi_a_sw: -0.1523071323433876, bias: 0.05611549506086943}
      stance_ankle: {phi_k_sw: 0.11782354427509381, phi_a_st: 0.0861275480087166, phi_a_sw: 0.3303891152927628, dphi_a_st: -0.6686489151115681, dphi_a_sw: 0.3331829831233135, DS: -0.38915049649759503, bias: 0.7860640033722418}
      swing_ankle: {phi_il: -0.0890149428108828, phi_k_st: -0.009064036399939206, phi_a_sw: -0.2974822032699512, dphi_t_st: 0.020290526031426684, dphi_a_st: -0.14210954740226897, dphi_a_sw: -0.09769844737247425, DS: 0.12468459265410091, bias: -0.018660362810851202}

- generation: 813
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9955981458663454
    learning_rates: {upper_body: 1.03594653716378, inter_leg: 0.8073362224217114, stance_knee: 1.0699835768045005, swing_knee: 0.3579410422268622, stance_ankle: 0.9312181139424924, swing_ankle: 0.5032447544247778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6874490345729918, phi_t_st: 0.38384482727979363, phi_il: -0.4150343925460675, phi_k_st: -0.33796598504856523, phi_k_sw: -0.5046099655655282, phi_a_st: 0.4440156594391129, dphi_b: 1.9006259670846606, dphi_il: -0.44205612174344283, dphi_k_sw: 0.5822098102086479, bias: 0.712547427319077}
      inter_leg: {phi_t_st: -0.7144790447176405, phi_il: -1.5344764559433477, phi_k_st: -0.23691594481647077, phi_k_sw: -0.41871620658735204, phi_a_st: 0.5872427641678928, phi_a_sw: 0.1774056232214311, dphi_b: 0.5160973546771691, dphi_il: -1.4201749313693404, DS: -0.09195602215870849, bias: 0.8001209447413321}
      stance_knee: {phi_k_st: -2.6708859874721003, dphi_t_st: -0.38400628102614315, dphi_k_st: -1.9682722360121738, bias: 2.5022172147668225}
      swing_knee: {phi_b: -0.4779853869166087, phi_il: 0.13212109243597803, phi_k_st: 0.06485529173986622, phi_k_sw: -0.22477244237657978, phi_a_st: -0.15009752158907058, phi_a_sw: -0.33919500516094697, dphi_t_st: -0.34355668647328286, dphi_il: -0.46933519799547774, dphi_k_sw: -0.3901688254738575, dphi_a_st: 0.11973225092398261, dphi_a_sw: -0.15107691151584396, bias: 0.15218185184880403}
      stance_ankle: {phi_k_sw: -0.9733564783200458, phi_a_st: -2.959763058610701, phi_a_sw: 0.7268651119048757, dphi_a_st: -0.34838781615957914, dphi_a_sw: 0.9917953096296241, DS: -1.0277936379830162, bias: -0.3031827708446859}
      swing_ankle: {phi_il: -0.06898821105613072, phi_k_st: 0.1500499618889262, phi_a_sw: -0.517584988079224, dphi_t_st: 0.2749487076197454, dphi_a_st: -0.17788799615646092, dphi_a_sw: -0.5938725229362537, DS: -0.4354657931660219, bias: 0.04571239170837648}
    init:
      upper_body: {phi_b: -1.307815794632036, phi_t_st: -0.29350420015725454, phi_il: 0.18688071267744394, phi_k_st: 0.1088044821235604, phi_k_sw: 0.38638213922302034, phi_a_st: 0.08580901319976611, dphi_b: 0.9192921714924763, dphi_il: -0.1872966425483161, dphi_k_sw: 0.18511116624598348, bias: -0.21515149237348538}
      inter_leg: {phi_t_st: 0.0309340798026403, phi_il: -0.17866472727255736, phi_k_st: -0.005419494234744257, phi_k_sw: 0.1888763839402118, phi_a_st: -0.09204573951335465, phi_a_sw: -0.23574329726912926, dphi_b: -0.26106498770865766, dphi_il: 0.28451248328075984, DS: -0.2822678506541243, bias: 0.3270470483386764}
      stance_knee: {phi_k_st: 0.3656789728751967, dphi_t_st: 0.2382595977789319, dphi_k_st: 0.18942974534778007, bias: -0.09178656085392396}
      swing_knee: {phi_b: 0.21271221159588402, phi_il: -0.09945823580458484, phi_k_st: -0.12585184300115235, phi_k_sw: -0.07241683882439182, phi_a_st: 0.10379309917103609, phi_a_sw: 0.22820554769000065, dphi_t_st: 0.31322748654700466, dphi_il: -0.02090716075976136, dphi_k_sw: -0.5270990979170348, dphi_a_st: -0.34282047995834763, dphi_a_sw: -0.1645139508311592, bias: 0.06981850126140611}
      stance_ankle: {phi_k_sw: 0.09428383957213576, phi_a_st: 0.08838991976744064, phi_a_sw: 0.309416082397651, dphi_a_st: -0.6531667060485101, dphi_a_sw: 0.3404970547184287, DS: -0.37299787919551447, bias: 0.7724350679108885}
      swing_ankle: {phi_il: -0.08721283022632137, phi_k_st: 0.018990958364662656, phi_a_sw: -0.3027279700516792, dphi_t_st: 0.05084354381996111, dphi_a_st: -0.14773213540803884, dphi_a_sw: -0.0965029814504927, DS: 0.10863811477188297, bias: -0.03564552782680097}

- generation: 814
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9505564763877233
    learning_rates: {upper_body: 1.03766187540132, inter_leg: 0.8004736367258314, stance_knee: 1.0695103465454798, swing_knee: 0.3614314791188437, stance_ankle: 0.9218137553575414, swing_ankle: 0.5226635093491118}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.729622448026963, phi_t_st: 0.3803742195653363, phi_il: -0.43015523988898374, phi_k_st: -0.34236140948985616, phi_k_sw: -0.4744225584639392, phi_a_st: 0.46629652651482334, dphi_b: 1.9239591872159987, dphi_il: -0.4045103577411144, dphi_k_sw: 0.5969902287362321, bias: 0.7340126648255946}
      inter_leg: {phi_t_st: -0.7258083260171911, phi_il: -1.559470661719097, phi_k_st: -0.22086806034648945, phi_k_sw: -0.38818091367296326, phi_a_st: 0.5633922439072193, phi_a_sw: 0.18623155705843264, dphi_b: 0.5180291436049477, dphi_il: -1.4172402995055382, DS: -0.11443562053356986, bias: 0.7920451640271534}
      stance_knee: {phi_k_st: -2.665693022373196, dphi_t_st: -0.40242926908014687, dphi_k_st: -2.0063020229945567, bias: 2.4887220946896043}
      swing_knee: {phi_b: -0.4707625257944345, phi_il: 0.1309987691110292, phi_k_st: 0.05918015737350867, phi_k_sw: -0.2249209965705205, phi_a_st: -0.15997789432205364, phi_a_sw: -0.3319942436608459, dphi_t_st: -0.3465729180926195, dphi_il: -0.48014876625111086, dphi_k_sw: -0.3997524376089305, dphi_a_st: 0.12006892950499506, dphi_a_sw: -0.16327873892286493, bias: 0.1524302672876461}
      stance_ankle: {phi_k_sw: -0.9997685231271911, phi_a_st: -2.9781796327363566, phi_a_sw: 0.6938396305445785, dphi_a_st: -0.31546799827226313, dphi_a_sw: 1.0041833320148472, DS: -1.0149431021300699, bias: -0.2921713549543996}
      swing_ankle: {phi_il: -0.0733388620588801, phi_k_st: 0.14026933008117592, phi_a_sw: -0.511839049998371, dphi_t_st: 0.2696328185331167, dphi_a_st: -0.16435341178747692, dphi_a_sw: -0.5877599568701227, DS: -0.4178464323410029, bias: 0.0525978586404879}
    init:
      upper_body: {phi_b: -1.2906904505858317, phi_t_st: -0.26940387538636745, phi_il: 0.2041735733942817, phi_k_st: 0.1251897811042115, phi_k_sw: 0.3576685546706839, phi_a_st: 0.06552467608115316, dphi_b: 0.9085125261082716, dphi_il: -0.16252176287677764, dphi_k_sw: 0.17367469347076156, bias: -0.2150554715917799}
      inter_leg: {phi_t_st: 0.054841432428919874, phi_il: -0.19436391325492514, phi_k_st: 0.019149002296634573, phi_k_sw: 0.19048724403995307, phi_a_st: -0.10071714693874137, phi_a_sw: -0.22604911773576727, dphi_b: -0.24256383881180207, dphi_il: 0.2804508374774754, DS: -0.2651197978317953, bias: 0.33305696522382155}
      stance_knee: {phi_k_st: 0.3681825073598678, dphi_t_st: 0.2659880475623856, dphi_k_st: 0.12704577836750455, bias: -0.08922979340801357}
      swing_knee: {phi_b: 0.2342873604143557, phi_il: -0.1016570019105718, phi_k_st: -0.1223932330208821, phi_k_sw: -0.0734496194907859, phi_a_st: 0.09760847795756464, phi_a_sw: 0.23360619179112527, dphi_t_st: 0.306612313267734, dphi_il: -0.022163698758584406, dphi_k_sw: -0.5351854076606672, dphi_a_st: -0.3373546696005081, dphi_a_sw: -0.14582690070959786, bias: 0.06491874768737224}
      stance_ankle: {phi_k_sw: 0.0984768607748338, phi_a_st: 0.10345111764685197, phi_a_sw: 0.34348658478373456, dphi_a_st: -0.6869816918625613, dphi_a_sw: 0.3460668030784861, DS: -0.36026625071128926, bias: 0.773094246919876}
      swing_ankle: {phi_il: -0.09763557384804447, phi_k_st: -0.011853006677142574, phi_a_sw: -0.30351784717343616, dphi_t_st: 0.02658822421424214, dphi_a_st: -0.15735108147447463, dphi_a_sw: -0.09044004295549249, DS: 0.13623115374318254, bias: -0.025800307354494952}

- generation: 815
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9900648074766816
    learning_rates: {upper_body: 1.0109472014023073, inter_leg: 0.8012638498682165, stance_knee: 1.1114426962820059, swing_knee: 0.32893931416270605, stance_ankle: 0.908813258035524, swing_ankle: 0.516176302560894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.71038941418163, phi_t_st: 0.38186949015417654, phi_il: -0.4210996701746704, phi_k_st: -0.32742076536058484, phi_k_sw: -0.495722906307572, phi_a_st: 0.4491591108119938, dphi_b: 1.897873632191336, dphi_il: -0.45440001746297937, dphi_k_sw: 0.6343001073542298, bias: 0.7024114329357078}
      inter_leg: {phi_t_st: -0.6984306292334137, phi_il: -1.5371650615859553, phi_k_st: -0.21844481040793812, phi_k_sw: -0.3959825540249407, phi_a_st: 0.5621802271634764, phi_a_sw: 0.17555519630189576, dphi_b: 0.4986179290664188, dphi_il: -1.4351250878861508, DS: -0.08237899596743195, bias: 0.7970564113268134}
      stance_knee: {phi_k_st: -2.674605878646263, dphi_t_st: -0.3911524606134831, dphi_k_st: -2.0110539785663155, bias: 2.5034784281180706}
      swing_knee: {phi_b: -0.4744868979898079, phi_il: 0.13208660882801124, phi_k_st: 0.07473208725102164, phi_k_sw: -0.21767816232287318, phi_a_st: -0.15339740609239028, phi_a_sw: -0.3322896364968485, dphi_t_st: -0.35160477894240355, dphi_il: -0.4614647057836147, dphi_k_sw: -0.4001660901152221, dphi_a_st: 0.11263438440507112, dphi_a_sw: -0.1522653682498599, bias: 0.14890792243313228}
      stance_ankle: {phi_k_sw: -1.0105909472493266, phi_a_st: -2.986226429356931, phi_a_sw: 0.7020062475723087, dphi_a_st: -0.35677582193819146, dphi_a_sw: 1.0068050212576443, DS: -1.0278070232799823, bias: -0.3695589745888567}
      swing_ankle: {phi_il: -0.07471886748082296, phi_k_st: 0.15145451916118416, phi_a_sw: -0.5127042252399867, dphi_t_st: 0.25761359129211303, dphi_a_st: -0.1759522953753193, dphi_a_sw: -0.576892634420477, DS: -0.4226146723418281, bias: 0.05232214332927056}
    init:
      upper_body: {phi_b: -1.328750524755283, phi_t_st: -0.27285024667578633, phi_il: 0.12962811899139742, phi_k_st: 0.11850716853766655, phi_k_sw: 0.3841702309759891, phi_a_st: 0.06945575804638095, dphi_b: 0.9073012733505337, dphi_il: -0.1761330873997991, dphi_k_sw: 0.17227998100989647, bias: -0.2065164562066708}
      inter_leg: {phi_t_st: 0.03172292916434121, phi_il: -0.20722334373997126, phi_k_st: -0.008935648492267271, phi_k_sw: 0.20032482231207252, phi_a_st: -0.10352759616267425, phi_a_sw: -0.22043620853272783, dphi_b: -0.27383073456840634, dphi_il: 0.2861399990917837, DS: -0.2831040411192557, bias: 0.3394594074874072}
      stance_knee: {phi_k_st: 0.39462873919368885, dphi_t_st: 0.247578265119711, dphi_k_st: 0.1273498830714026, bias: -0.06288546333083611}
      swing_knee: {phi_b: 0.21569340348347935, phi_il: -0.10158535640307684, phi_k_st: -0.11785858302943027, phi_k_sw: -0.061455274661104266, phi_a_st: 0.10604353967037035, phi_a_sw: 0.23833851188364685, dphi_t_st: 0.30411147277467343, dphi_il: -0.025825684386079954, dphi_k_sw: -0.529741914367877, dphi_a_st: -0.35662748113956383, dphi_a_sw: -0.15424066011898108, bias: 0.06756129126942187}
      stance_ankle: {phi_k_sw: 0.08685246922292572, phi_a_st: 0.16982141234948084, phi_a_sw: 0.3309078182984378, dphi_a_st: -0.6576973580468329, dphi_a_sw: 0.3207928716431626, DS: -0.37948576415614366, bias: 0.7768122837112745}
      swing_ankle: {phi_il: -0.10649314348631456, phi_k_st: 0.012833857805104938, phi_a_sw: -0.29553950523043027, dphi_t_st: 0.018733120273371276, dphi_a_st: -0.13628436743018715, dphi_a_sw: -0.10355028134551063, DS: 0.14583186639488244, bias: -0.045707348686457545}

- generation: 816
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0332290053442672
    learning_rates: {upper_body: 1.0308950998031323, inter_leg: 0.7975337839711817, stance_knee: 1.1087803079564804, swing_knee: 0.3496776168340275, stance_ankle: 0.8927751873492881, swing_ankle: 0.5044617238342751}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6902527705331623, phi_t_st: 0.39365702660852586, phi_il: -0.4130332976132552, phi_k_st: -0.32584313710306634, phi_k_sw: -0.526447522815497, phi_a_st: 0.4489599282534783, dphi_b: 1.9140228800428887, dphi_il: -0.3935743475263918, dphi_k_sw: 0.6031983357209822, bias: 0.7362267150446025}
      inter_leg: {phi_t_st: -0.7026230118255123, phi_il: -1.5214562409574144, phi_k_st: -0.21901651591338114, phi_k_sw: -0.4017484152237434, phi_a_st: 0.5540970746669134, phi_a_sw: 0.18556307154527785, dphi_b: 0.510431480647734, dphi_il: -1.4211064552705526, DS: -0.09981125422610358, bias: 0.7957938867322751}
      stance_knee: {phi_k_st: -2.6827415907329044, dphi_t_st: -0.3908530186773976, dphi_k_st: -2.016399402735525, bias: 2.506002884830167}
      swing_knee: {phi_b: -0.474224477052448, phi_il: 0.12956484415541256, phi_k_st: 0.055525813849607766, phi_k_sw: -0.22351661746928203, phi_a_st: -0.1491997419269717, phi_a_sw: -0.3430097669272035, dphi_t_st: -0.3465210114047642, dphi_il: -0.46189097896690545, dphi_k_sw: -0.39482400664009193, dphi_a_st: 0.11801249294518779, dphi_a_sw: -0.16598664620151335, bias: 0.1644851932635027}
      stance_ankle: {phi_k_sw: -0.9877464994866374, phi_a_st: -2.968527868885724, phi_a_sw: 0.7052188428742927, dphi_a_st: -0.3238848261118883, dphi_a_sw: 0.9363742064571843, DS: -1.0387774151116433, bias: -0.28908520736278315}
      swing_ankle: {phi_il: -0.08038635868879884, phi_k_st: 0.14786715551616467, phi_a_sw: -0.5129339313585576, dphi_t_st: 0.26984967333588716, dphi_a_st: -0.1777968385552227, dphi_a_sw: -0.5763087679243167, DS: -0.4295838520422659, bias: 0.047637810074779526}
    init:
      upper_body: {phi_b: -1.3189255681182024, phi_t_st: -0.2595176004303309, phi_il: 0.19482591519382964, phi_k_st: 0.11264815832162159, phi_k_sw: 0.3969063861525365, phi_a_st: 0.05924367001566814, dphi_b: 0.9104086772682656, dphi_il: -0.13761113566114913, dphi_k_sw: 0.18327084868113916, bias: -0.22581591708127743}
      inter_leg: {phi_t_st: 0.029132940953940017, phi_il: -0.21059607201992692, phi_k_st: -0.00048394806133295705, phi_k_sw: 0.19659044077132734, phi_a_st: -0.10750635835075847, phi_a_sw: -0.21794672179384642, dphi_b: -0.25705072771557885, dphi_il: 0.28042126528262346, DS: -0.289524920752277, bias: 0.364991310445582}
      stance_knee: {phi_k_st: 0.35601206346669584, dphi_t_st: 0.2487823450833382, dphi_k_st: 0.12800065058874266, bias: -0.06102189136481893}
      swing_knee: {phi_b: 0.2229397628292579, phi_il: -0.09762168504882525, phi_k_st: -0.1256031262409133, phi_k_sw: -0.05632041226079332, phi_a_st: 0.10636855926130566, phi_a_sw: 0.2358038405282568, dphi_t_st: 0.3054534472637447, dphi_il: -0.020359070163358292, dphi_k_sw: -0.539556428456002, dphi_a_st: -0.33526125839832494, dphi_a_sw: -0.15212824452768844, bias: 0.057943880193461535}
      stance_ankle: {phi_k_sw: 0.11875553102664466, phi_a_st: 0.0932546308739719, phi_a_sw: 0.3189348083125881, dphi_a_st: -0.6854553984092495, dphi_a_sw: 0.320924396913109, DS: -0.33871376798479874, bias: 0.7658038706309171}
      swing_ankle: {phi_il: -0.0838561191893181, phi_k_st: -0.005600851352364862, phi_a_sw: -0.29130553456367553, dphi_t_st: 0.022911614355917875, dphi_a_st: -0.141851495985213, dphi_a_sw: -0.0976294258993834, DS: 0.13330792400692384, bias: -0.02507581568242564}

- generation: 817
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8922599396541439
    learning_rates: {upper_body: 1.0105058732281793, inter_leg: 0.7853659562117533, stance_knee: 1.1142288464901622, swing_knee: 0.33120973365277206, stance_ankle: 0.9094125385388567, swing_ankle: 0.488607772366178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.697118441239533, phi_t_st: 0.37850558642190896, phi_il: -0.4208818790041138, phi_k_st: -0.3161936641579514, phi_k_sw: -0.4910996032904368, phi_a_st: 0.4556836229873809, dphi_b: 1.9211261930785688, dphi_il: -0.42402112266309755, dphi_k_sw: 0.6079008103032452, bias: 0.7077085503919592}
      inter_leg: {phi_t_st: -0.7281394707356487, phi_il: -1.529734769805816, phi_k_st: -0.2350982433599417, phi_k_sw: -0.38395988549407617, phi_a_st: 0.5621876683707352, phi_a_sw: 0.20741699594554242, dphi_b: 0.496452982911736, dphi_il: -1.4160920435805402, DS: -0.09921052272171298, bias: 0.7982442667333562}
      stance_knee: {phi_k_st: -2.6845805705313577, dphi_t_st: -0.42435308879349837, dphi_k_st: -1.9602785974153867, bias: 2.501111001632155}
      swing_knee: {phi_b: -0.478328915510614, phi_il: 0.13758201790193195, phi_k_st: 0.0565544098999971, phi_k_sw: -0.2224988611747485, phi_a_st: -0.1502308802173827, phi_a_sw: -0.33881094964079844, dphi_t_st: -0.3423112653118971, dphi_il: -0.46659054259089017, dphi_k_sw: -0.39663085627665773, dphi_a_st: 0.11444418678603777, dphi_a_sw: -0.16592275545802193, bias: 0.15593620047162454}
      stance_ankle: {phi_k_sw: -1.0090291060501098, phi_a_st: -2.974139738153149, phi_a_sw: 0.7105845753167301, dphi_a_st: -0.345066064168796, dphi_a_sw: 1.0143345570111495, DS: -1.0238679859129551, bias: -0.39646956620229884}
      swing_ankle: {phi_il: -0.07093589706059676, phi_k_st: 0.1541099725530904, phi_a_sw: -0.5073531816996223, dphi_t_st: 0.26597972102340917, dphi_a_st: -0.14705629379003357, dphi_a_sw: -0.5625168240161087, DS: -0.4218616020609197, bias: 0.049645851822952995}
    init:
      upper_body: {phi_b: -1.3184727704966706, phi_t_st: -0.27646045818651355, phi_il: 0.13499124250497943, phi_k_st: 0.10731518444179342, phi_k_sw: 0.3520337792553996, phi_a_st: 0.06898224218809504, dphi_b: 0.8996043515239711, dphi_il: -0.13740518687114783, dphi_k_sw: 0.1669365950965195, bias: -0.20535432325494393}
      inter_leg: {phi_t_st: 0.03890324097558985, phi_il: -0.20390442725986527, phi_k_st: 0.025577223689069246, phi_k_sw: 0.200472883359413, phi_a_st: -0.08219712425542665, phi_a_sw: -0.2474951515755622, dphi_b: -0.27573337150863664, dphi_il: 0.3026651972490928, DS: -0.2765455906249755, bias: 0.31698531592828916}
      stance_knee: {phi_k_st: 0.3790440294205577, dphi_t_st: 0.24922665672573108, dphi_k_st: 0.22168733796842735, bias: -0.05955445449802307}
      swing_knee: {phi_b: 0.2111414826795733, phi_il: -0.0995862478169442, phi_k_st: -0.12232232009808572, phi_k_sw: -0.06238469044167241, phi_a_st: 0.08855845431524088, phi_a_sw: 0.23538457935450208, dphi_t_st: 0.3008363304446375, dphi_il: -0.021533802134523997, dphi_k_sw: -0.5376126657191185, dphi_a_st: -0.33628682744737504, dphi_a_sw: -0.15199144172996326, bias: 0.055190119475997654}
      stance_ankle: {phi_k_sw: 0.08991976705463246, phi_a_st: 0.09617229300652079, phi_a_sw: 0.3283462247415623, dphi_a_st: -0.6544018338448443, dphi_a_sw: 0.3491537515654972, DS: -0.3932607215149513, bias: 0.7411807064489225}
      swing_ankle: {phi_il: -0.07628571489246103, phi_k_st: -0.016064541920763356, phi_a_sw: -0.2987928926007975, dphi_t_st: 0.03673737011227662, dphi_a_st: -0.1458949360877135, dphi_a_sw: -0.09798436694581687, DS: 0.14038440337490501, bias: -0.020562665808743108}

- generation: 818
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8922599396541439
    learning_rates: {upper_body: 1.0105058732281793, inter_leg: 0.7853659562117533, stance_knee: 1.1142288464901622, swing_knee: 0.33120973365277206, stance_ankle: 0.9094125385388567, swing_ankle: 0.488607772366178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.697118441239533, phi_t_st: 0.37850558642190896, phi_il: -0.4208818790041138, phi_k_st: -0.3161936641579514, phi_k_sw: -0.4910996032904368, phi_a_st: 0.4556836229873809, dphi_b: 1.9211261930785688, dphi_il: -0.42402112266309755, dphi_k_sw: 0.6079008103032452, bias: 0.7077085503919592}
      inter_leg: {phi_t_st: -0.7281394707356487, phi_il: -1.529734769805816, phi_k_st: -0.2350982433599417, phi_k_sw: -0.38395988549407617, phi_a_st: 0.5621876683707352, phi_a_sw: 0.20741699594554242, dphi_b: 0.496452982911736, dphi_il: -1.4160920435805402, DS: -0.09921052272171298, bias: 0.7982442667333562}
      stance_knee: {phi_k_st: -2.6845805705313577, dphi_t_st: -0.42435308879349837, dphi_k_st: -1.9602785974153867, bias: 2.501111001632155}
      swing_knee: {phi_b: -0.478328915510614, phi_il: 0.13758201790193195, phi_k_st: 0.0565544098999971, phi_k_sw: -0.2224988611747485, phi_a_st: -0.1502308802173827, phi_a_sw: -0.33881094964079844, dphi_t_st: -0.3423112653118971, dphi_il: -0.46659054259089017, dphi_k_sw: -0.39663085627665773, dphi_a_st: 0.11444418678603777, dphi_a_sw: -0.16592275545802193, bias: 0.15593620047162454}
      stance_ankle: {phi_k_sw: -1.0090291060501098, phi_a_st: -2.974139738153149, phi_a_sw: 0.7105845753167301, dphi_a_st: -0.345066064168796, dphi_a_sw: 1.0143345570111495, DS: -1.0238679859129551, bias: -0.39646956620229884}
      swing_ankle: {phi_il: -0.07093589706059676, phi_k_st: 0.1541099725530904, phi_a_sw: -0.5073531816996223, dphi_t_st: 0.26597972102340917, dphi_a_st: -0.14705629379003357, dphi_a_sw: -0.5625168240161087, DS: -0.4218616020609197, bias: 0.049645851822952995}
    init:
      upper_body: {phi_b: -1.3184727704966706, phi_t_st: -0.27646045818651355, phi_il: 0.13499124250497943, phi_k_st: 0.10731518444179342, phi_k_sw: 0.3520337792553996, phi_a_st: 0.06898224218809504, dphi_b: 0.8996043515239711, dphi_il: -0.13740518687114783, dphi_k_sw: 0.1669365950965195, bias: -0.20535432325494393}
      inter_leg: {phi_t_st: 0.03890324097558985, phi_il: -0.20390442725986527, phi_k_st: 0.025577223689069246, phi_k_sw: 0.200472883359413, phi_a_st: -0.08219712425542665, phi_a_sw: -0.2474951515755622, dphi_b: -0.27573337150863664, dphi_il: 0.3026651972490928, DS: -0.2765455906249755, bias: 0.31698531592828916}
      stance_knee: {phi_k_st: 0.3790440294205577, dphi_t_st: 0.24922665672573108, dphi_k_st: 0.22168733796842735, bias: -0.05955445449802307}
      swing_knee: {phi_b: 0.2111414826795733, phi_il: -0.0995862478169442, phi_k_st: -0.12232232009808572, phi_k_sw: -0.06238469044167241, phi_a_st: 0.08855845431524088, phi_a_sw: 0.23538457935450208, dphi_t_st: 0.3008363304446375, dphi_il: -0.021533802134523997, dphi_k_sw: -0.5376126657191185, dphi_a_st: -0.33628682744737504, dphi_a_sw: -0.15199144172996326, bias: 0.055190119475997654}
      stance_ankle: {phi_k_sw: 0.08991976705463246, phi_a_st: 0.09617229300652079, phi_a_sw: 0.3283462247415623, dphi_a_st: -0.6544018338448443, dphi_a_sw: 0.3491537515654972, DS: -0.3932607215149513, bias: 0.7411807064489225}
      swing_ankle: {phi_il: -0.07628571489246103, phi_k_st: -0.016064541920763356, phi_a_sw: -0.2987928926007975, dphi_t_st: 0.03673737011227662, dphi_a_st: -0.1458949360877135, dphi_a_sw: -0.09798436694581687, DS: 0.14038440337490501, bias: -0.020562665808743108}

- generation: 819
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.925642320979718
    learning_rates: {upper_body: 1.0048661218948038, inter_leg: 0.8054073491332355, stance_knee: 1.087803695226567, swing_knee: 0.3485331017432085, stance_ankle: 0.8943823048284444, swing_ankle: 0.5087161370308482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6932164213137832, phi_t_st: 0.4007200033574377, phi_il: -0.43007306666618483, phi_k_st: -0.33530130504125416, phi_k_sw: -0.5254562894471358, phi_a_st: 0.4495385405701656, dphi_b: 1.9107119185496917, dphi_il: -0.40468126133612164, dphi_k_sw: 0.6283841875034162, bias: 0.7048944598880333}
      inter_leg: {phi_t_st: -0.7239610666258643, phi_il: -1.5306727713266575, phi_k_st: -0.22868094961973237, phi_k_sw: -0.37981493893492785, phi_a_st: 0.5764940750363985, phi_a_sw: 0.17882571502567896, dphi_b: 0.4753854318895678, dphi_il: -1.4262112380868786, DS: -0.08206393451078989, bias: 0.793732844926484}
      stance_knee: {phi_k_st: -2.684211609092643, dphi_t_st: -0.4057959952073161, dphi_k_st: -2.000407801653169, bias: 2.5093741238552316}
      swing_knee: {phi_b: -0.4768148635493033, phi_il: 0.13058451378162014, phi_k_st: 0.06445677277954841, phi_k_sw: -0.21861998959142181, phi_a_st: -0.1511151120893059, phi_a_sw: -0.3339739607060943, dphi_t_st: -0.34575758254135347, dphi_il: -0.4663229716599184, dphi_k_sw: -0.39504968661978346, dphi_a_st: 0.12723265758008132, dphi_a_sw: -0.14286421020518986, bias: 0.1570308949282419}
      stance_ankle: {phi_k_sw: -0.9956622646248567, phi_a_st: -2.965107719730389, phi_a_sw: 0.7145491221992005, dphi_a_st: -0.33257331449769173, dphi_a_sw: 1.0309305604337886, DS: -1.0320922249712199, bias: -0.31342827772721776}
      swing_ankle: {phi_il: -0.07285796058485992, phi_k_st: 0.15431361515672345, phi_a_sw: -0.5057240551320219, dphi_t_st: 0.26099436540693005, dphi_a_st: -0.18217367017671415, dphi_a_sw: -0.5841051798805518, DS: -0.4129609762374262, bias: 0.041921123469648866}
    init:
      upper_body: {phi_b: -1.3332390320136298, phi_t_st: -0.2731528991106958, phi_il: 0.2044799616559247, phi_k_st: 0.09733668602886392, phi_k_sw: 0.3901761129926149, phi_a_st: 0.05187338912110902, dphi_b: 0.9040621834714307, dphi_il: -0.14362239837121518, dphi_k_sw: 0.18180131755693843, bias: -0.22615963339111061}
      inter_leg: {phi_t_st: 0.03598055877432125, phi_il: -0.18132314499631158, phi_k_st: 0.021739873690151297, phi_k_sw: 0.191930943157166, phi_a_st: -0.08714900903767134, phi_a_sw: -0.22118356823827415, dphi_b: -0.27444779562289784, dphi_il: 0.28477654968553356, DS: -0.2867939092642459, bias: 0.3181233541449284}
      stance_knee: {phi_k_st: 0.3713274407542513, dphi_t_st: 0.23165533251031664, dphi_k_st: 0.1451570430207849, bias: -0.05859075041786307}
      swing_knee: {phi_b: 0.2156228903273481, phi_il: -0.10099477589868795, phi_k_st: -0.1235713866330735, phi_k_sw: -0.061109976628897444, phi_a_st: 0.1056638898193633, phi_a_sw: 0.22981225809608055, dphi_t_st: 0.31044629180907624, dphi_il: -0.02625770728923986, dphi_k_sw: -0.5320671954732297, dphi_a_st: -0.33489809788052133, dphi_a_sw: -0.15641701955058324, bias: 0.04349489830671171}
      stance_ankle: {phi_k_sw: 0.08288796722272192, phi_a_st: 0.09025856719621139, phi_a_sw: 0.31789323749378945, dphi_a_st: -0.6536166041359754, dphi_a_sw: 0.3458179737766941, DS: -0.3700676934306476, bias: 0.7783405297259753}
      swing_ankle: {phi_il: -0.0824456611546097, phi_k_st: -0.007347486010861494, phi_a_sw: -0.29957677114696774, dphi_t_st: 0.03439246650760422, dphi_a_st: -0.14079709252378808, dphi_a_sw: -0.08318865371533453, DS: 0.1300498570515817, bias: -0.03328509486618852}

- generation: 820
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.921803334748086
    learning_rates: {upper_body: 1.007252579792932, inter_leg: 0.8001610727109291, stance_knee: 1.1158910449420605, swing_knee: 0.34695623073094256, stance_ankle: 0.8954739346629647, swing_ankle: 0.5000087697019062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6981361094728376, phi_t_st: 0.4080519307548827, phi_il: -0.43336141482767704, phi_k_st: -0.32782678835357837, phi_k_sw: -0.5296784135521311, phi_a_st: 0.4539668447992539, dphi_b: 1.916478024089883, dphi_il: -0.4517015676208602, dphi_k_sw: 0.5970846560877975, bias: 0.7231471060527463}
      inter_leg: {phi_t_st: -0.7160240503635082, phi_il: -1.5300443149115124, phi_k_st: -0.23125205539091007, phi_k_sw: -0.39135607041710646, phi_a_st: 0.5780234228651574, phi_a_sw: 0.17824734728657102, dphi_b: 0.47692004180754494, dphi_il: -1.4255625011304796, DS: -0.09581872974922664, bias: 0.7939778827962215}
      stance_knee: {phi_k_st: -2.680325940954156, dphi_t_st: -0.4038314577949239, dphi_k_st: -1.9904980455244792, bias: 2.5173997452878427}
      swing_knee: {phi_b: -0.48032620477000715, phi_il: 0.1313148628857877, phi_k_st: 0.06706303301516849, phi_k_sw: -0.21897054812157365, phi_a_st: -0.154228282732692, phi_a_sw: -0.33526853113557104, dphi_t_st: -0.34597287783972713, dphi_il: -0.465685699247197, dphi_k_sw: -0.3924074048001601, dphi_a_st: 0.11800526434226187, dphi_a_sw: -0.1415528761295266, bias: 0.1574695225517457}
      stance_ankle: {phi_k_sw: -1.001095508814808, phi_a_st: -2.9579186929777452, phi_a_sw: 0.6765475968584798, dphi_a_st: -0.33010861167934397, dphi_a_sw: 1.0111854599083725, DS: -1.0330000239862502, bias: -0.3100271663526592}
      swing_ankle: {phi_il: -0.07451349173606167, phi_k_st: 0.15497027658726942, phi_a_sw: -0.5094533898302235, dphi_t_st: 0.25912489702059993, dphi_a_st: -0.18465317353246988, dphi_a_sw: -0.5841524784180067, DS: -0.4131273798716966, bias: 0.04831734756594391}
    init:
      upper_body: {phi_b: -1.3276171820738625, phi_t_st: -0.28260347614353193, phi_il: 0.20035325862615472, phi_k_st: 0.13109809700595174, phi_k_sw: 0.38859339221819716, phi_a_st: 0.05041323404370416, dphi_b: 0.9115316258447523, dphi_il: -0.16391270552033252, dphi_k_sw: 0.19158521661916764, bias: -0.22214041168461912}
      inter_leg: {phi_t_st: 0.06593367569704014, phi_il: -0.19410219645460544, phi_k_st: 0.024070171688894363, phi_k_sw: 0.1806929867762852, phi_a_st: -0.0816501697832559, phi_a_sw: -0.22260342194437066, dphi_b: -0.26686900117583207, dphi_il: 0.2807576750232828, DS: -0.2685514492304145, bias: 0.31963330510003596}
      stance_knee: {phi_k_st: 0.3692547166773584, dphi_t_st: 0.2253991816708581, dphi_k_st: 0.1465396351258996, bias: -0.05948026341735491}
      swing_knee: {phi_b: 0.21752338871542037, phi_il: -0.10045411943466033, phi_k_st: -0.12416945185770466, phi_k_sw: -0.0607338332300564, phi_a_st: 0.09804198454758974, phi_a_sw: 0.22705933557791969, dphi_t_st: 0.30773543279199933, dphi_il: -0.02660981655444809, dphi_k_sw: -0.5345219275476824, dphi_a_st: -0.33536644548040906, dphi_a_sw: -0.15615535894941288, bias: 0.041317843875127505}
      stance_ankle: {phi_k_sw: 0.08127529545372197, phi_a_st: 0.0875231810597816, phi_a_sw: 0.3514758366446661, dphi_a_st: -0.6492699367913525, dphi_a_sw: 0.3267785534284868, DS: -0.36353924985263814, bias: 0.7830768148781212}
      swing_ankle: {phi_il: -0.0823498507672328, phi_k_st: -0.01073829049270382, phi_a_sw: -0.30162422066493694, dphi_t_st: 0.03058203569000414, dphi_a_st: -0.13335694749248317, dphi_a_sw: -0.08357883615314299, DS: 0.13913198653120282, bias: -0.01894621294903954}

- generation: 821
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.925642320979718
    learning_rates: {upper_body: 1.0048661218948038, inter_leg: 0.7898253269501204, stance_knee: 1.1155078966478629, swing_knee: 0.35187181778426146, stance_ankle: 0.8965426815688731, swing_ankle: 0.4977017571394028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6932164213137832, phi_t_st: 0.4007200033574377, phi_il: -0.4277621892116776, phi_k_st: -0.33530130504125416, phi_k_sw: -0.5254562894471358, phi_a_st: 0.4688873796206198, dphi_b: 1.9107119185496917, dphi_il: -0.40468126133612164, dphi_k_sw: 0.6283841875034162, bias: 0.7220173278017034}
      inter_leg: {phi_t_st: -0.7140043161352674, phi_il: -1.5306727713266575, phi_k_st: -0.24092825310637958, phi_k_sw: -0.40329217920560473, phi_a_st: 0.5764940750363985, phi_a_sw: 0.2096691589547919, dphi_b: 0.4753854318895678, dphi_il: -1.4343307433189625, DS: -0.08206393451078989, bias: 0.793732844926484}
      stance_knee: {phi_k_st: -2.6703640689995196, dphi_t_st: -0.4283915001046663, dphi_k_st: -2.000407801653169, bias: 2.493477134505753}
      swing_knee: {phi_b: -0.4725342279972355, phi_il: 0.13058451378162014, phi_k_st: 0.06445677277954841, phi_k_sw: -0.22085919160952067, phi_a_st: -0.1511151120893059, phi_a_sw: -0.3339739607060943, dphi_t_st: -0.34575758254135347, dphi_il: -0.4635366827918049, dphi_k_sw: -0.39538587788259805, dphi_a_st: 0.1162649378539002, dphi_a_sw: -0.14286421020518986, bias: 0.15540299698316098}
      stance_ankle: {phi_k_sw: -0.9979953131213071, phi_a_st: -2.965107719730389, phi_a_sw: 0.7205562666365218, dphi_a_st: -0.33766193964953395, dphi_a_sw: 0.9400014291813907, DS: -1.0320922249712199, bias: -0.31342827772721776}
      swing_ankle: {phi_il: -0.07285796058485992, phi_k_st: 0.15341866343331462, phi_a_sw: -0.5074846240477484, dphi_t_st: 0.26099436540693005, dphi_a_st: -0.15033459717645525, dphi_a_sw: -0.5841051798805518, DS: -0.41947114667875823, bias: 0.04051677813737521}
    init:
      upper_body: {phi_b: -1.3332390320136298, phi_t_st: -0.2731528991106958, phi_il: 0.19547311635161907, phi_k_st: 0.09733668602886392, phi_k_sw: 0.3901761129926149, phi_a_st: 0.06761811166890838, dphi_b: 0.9040621834714307, dphi_il: -0.14362239837121518, dphi_k_sw: 0.18180131755693843, bias: -0.20734531682101495}
      inter_leg: {phi_t_st: 0.03338136153627561, phi_il: -0.18132314499631158, phi_k_st: -0.005488545624574166, phi_k_sw: 0.2002352936441704, phi_a_st: -0.08714900903767134, phi_a_sw: -0.248575544937126, dphi_b: -0.27444779562289784, dphi_il: 0.28758290480809423, DS: -0.2867939092642459, bias: 0.3181233541449284}
      stance_knee: {phi_k_st: 0.35305959555319366, dphi_t_st: 0.2613469868379976, dphi_k_st: 0.1451570430207849, bias: -0.05403899735119162}
      swing_knee: {phi_b: 0.22392277685230783, phi_il: -0.10099477589868795, phi_k_st: -0.1235713866330735, phi_k_sw: -0.06042060176874317, phi_a_st: 0.1056638898193633, phi_a_sw: 0.22981225809608055, dphi_t_st: 0.31044629180907624, dphi_il: -0.0245654020198726, dphi_k_sw: -0.5301576627592741, dphi_a_st: -0.3348813604432003, dphi_a_sw: -0.15641701955058324, bias: 0.0567730805029381}
      stance_ankle: {phi_k_sw: 0.09977033441467514, phi_a_st: 0.09025856719621139, phi_a_sw: 0.33052347240897084, dphi_a_st: -0.6466917150321245, dphi_a_sw: 0.3230084913805903, DS: -0.3700676934306476, bias: 0.7783405297259753}
      swing_ankle: {phi_il: -0.0824456611546097, phi_k_st: -0.014957212829496608, phi_a_sw: -0.2998377939858927, dphi_t_st: 0.03439246650760422, dphi_a_st: -0.14375836007961174, dphi_a_sw: -0.08318865371533453, DS: 0.13487000784129444, bias: -0.026892937690535166}

- generation: 822
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8920675288049128
    learning_rates: {upper_body: 1.0132674869284917, inter_leg: 0.8136768643831174, stance_knee: 1.0996735149557213, swing_knee: 0.3500857169968532, stance_ankle: 0.9096684703923645, swing_ankle: 0.5029390159246389}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6944020899487233, phi_t_st: 0.36697515185789886, phi_il: -0.4198909059121185, phi_k_st: -0.3243202577094999, phi_k_sw: -0.4752137331024262, phi_a_st: 0.4350123749033742, dphi_b: 1.909327931425345, dphi_il: -0.4438935536656998, dphi_k_sw: 0.6035929363969337, bias: 0.7109814201152937}
      inter_leg: {phi_t_st: -0.7213115429534811, phi_il: -1.5278764230877924, phi_k_st: -0.23341029656612164, phi_k_sw: -0.4140154354720073, phi_a_st: 0.5671349526095523, phi_a_sw: 0.18327909895000827, dphi_b: 0.47763358174507686, dphi_il: -1.4355026378300118, DS: -0.08447305913856891, bias: 0.7958503531973382}
      stance_knee: {phi_k_st: -2.679652035365645, dphi_t_st: -0.41493312458828163, dphi_k_st: -1.9829292573454618, bias: 2.5195549489174414}
      swing_knee: {phi_b: -0.47373604397229047, phi_il: 0.13027457675273904, phi_k_st: 0.06562561031653599, phi_k_sw: -0.2194965977691528, phi_a_st: -0.1478895001342217, phi_a_sw: -0.3343823340887776, dphi_t_st: -0.3489801914601782, dphi_il: -0.47897204620485273, dphi_k_sw: -0.3989392435438218, dphi_a_st: 0.10939833296456912, dphi_a_sw: -0.14544049351483854, bias: 0.156515982338362}
      stance_ankle: {phi_k_sw: -1.0006573251643895, phi_a_st: -2.9811235072590168, phi_a_sw: 0.6774170353428309, dphi_a_st: -0.3242529174490215, dphi_a_sw: 1.0354331568799995, DS: -1.027591528748471, bias: -0.3174197604531376}
      swing_ankle: {phi_il: -0.06705537798322117, phi_k_st: 0.15057183495458154, phi_a_sw: -0.5086480875378366, dphi_t_st: 0.25821868669332004, dphi_a_st: -0.17847351870044714, dphi_a_sw: -0.5794805891794763, DS: -0.43127896905851165, bias: 0.04818415250229325}
    init:
      upper_body: {phi_b: -1.3368819520281552, phi_t_st: -0.2931109128324446, phi_il: 0.13226012224987818, phi_k_st: 0.1264038507403791, phi_k_sw: 0.3456033245377571, phi_a_st: 0.05095344004047188, dphi_b: 0.9171564623828657, dphi_il: -0.1821816076476371, dphi_k_sw: 0.18641098883053545, bias: -0.20458639445759508}
      inter_leg: {phi_t_st: 0.04389183365673547, phi_il: -0.1641876435449054, phi_k_st: -0.018889477425901142, phi_k_sw: 0.19952604313009506, phi_a_st: -0.10129683552825942, phi_a_sw: -0.2286113701927574, dphi_b: -0.2719265153045673, dphi_il: 0.2963903732280632, DS: -0.29347457290714235, bias: 0.32924035876107766}
      stance_knee: {phi_k_st: 0.38018895416658444, dphi_t_st: 0.22328007118075208, dphi_k_st: 0.1419593257572169, bias: -0.07918674180222894}
      swing_knee: {phi_b: 0.22617613975641293, phi_il: -0.09925938438097576, phi_k_st: -0.12199387980784618, phi_k_sw: -0.060261068651671294, phi_a_st: 0.10744026156385107, phi_a_sw: 0.22378115136019078, dphi_t_st: 0.31251052239591276, dphi_il: -0.01373985795236854, dphi_k_sw: -0.531276519078565, dphi_a_st: -0.35761448278693336, dphi_a_sw: -0.15396301821603547, bias: 0.046139471021104606}
      stance_ankle: {phi_k_sw: 0.08900297354532341, phi_a_st: 0.15808837654748525, phi_a_sw: 0.33309430595632833, dphi_a_st: -0.6313230094639505, dphi_a_sw: 0.342381397089582, DS: -0.3722307333894245, bias: 0.7826142993662129}
      swing_ankle: {phi_il: -0.07989530382112632, phi_k_st: -0.002271638597756347, phi_a_sw: -0.2944057047101023, dphi_t_st: 0.03478160708217604, dphi_a_st: -0.13672585760779657, dphi_a_sw: -0.10132553402916136, DS: 0.11821796504704107, bias: -0.015726126987290562}

- generation: 823
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8710161730827043
    learning_rates: {upper_body: 0.982300788327935, inter_leg: 0.8309883021828879, stance_knee: 1.075058974925855, swing_knee: 0.3442387040916925, stance_ankle: 0.8919501118044633, swing_ankle: 0.4983097275313684}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.687174284078041, phi_t_st: 0.4352231979103855, phi_il: -0.43143742400835816, phi_k_st: -0.3322515902440296, phi_k_sw: -0.5163410674865831, phi_a_st: 0.4651366817034218, dphi_b: 1.9157936998832674, dphi_il: -0.441389276024796, dphi_k_sw: 0.6127726190171835, bias: 0.7143344708189169}
      inter_leg: {phi_t_st: -0.7299704175755989, phi_il: -1.513026664539408, phi_k_st: -0.22448306311455857, phi_k_sw: -0.39660761953624707, phi_a_st: 0.5606589844597746, phi_a_sw: 0.18339180787016332, dphi_b: 0.4712498645260301, dphi_il: -1.45137240681061, DS: -0.09087495651510774, bias: 0.7961196410307536}
      stance_knee: {phi_k_st: -2.6899076401353725, dphi_t_st: -0.41165690830549106, dphi_k_st: -1.9527779756885018, bias: 2.4841692442950425}
      swing_knee: {phi_b: -0.47064505966238374, phi_il: 0.12969826791860137, phi_k_st: 0.0637991285644499, phi_k_sw: -0.22132157069297753, phi_a_st: -0.1567247969907406, phi_a_sw: -0.33813312827562886, dphi_t_st: -0.34717576567888836, dphi_il: -0.468101660518408, dphi_k_sw: -0.39992211291770197, dphi_a_st: 0.11539312937766105, dphi_a_sw: -0.1706346671743633, bias: 0.16086846384994444}
      stance_ankle: {phi_k_sw: -1.0107613765545438, phi_a_st: -2.971986176649905, phi_a_sw: 0.7144457845202368, dphi_a_st: -0.3493227811873267, dphi_a_sw: 1.0031790369473275, DS: -0.9983174540539169, bias: -0.28948702995787007}
      swing_ankle: {phi_il: -0.0864841575097713, phi_k_st: 0.15460961652391172, phi_a_sw: -0.5150298828904596, dphi_t_st: 0.27193156550760544, dphi_a_st: -0.16998157415182247, dphi_a_sw: -0.5856124556388072, DS: -0.41974289424644634, bias: 0.044748875483734366}
    init:
      upper_body: {phi_b: -1.3222683839910514, phi_t_st: -0.3004568935902153, phi_il: 0.21675923294784738, phi_k_st: 0.10159565225298473, phi_k_sw: 0.37749612800028987, phi_a_st: 0.031142650003477667, dphi_b: 0.9111978887571148, dphi_il: -0.149735293924608, dphi_k_sw: 0.19567566390835656, bias: -0.21646607520109587}
      inter_leg: {phi_t_st: 0.024464686552651344, phi_il: -0.20304734270018798, phi_k_st: -0.02867081462345072, phi_k_sw: 0.18402467997964386, phi_a_st: -0.09484031306599137, phi_a_sw: -0.2307769801573958, dphi_b: -0.27018969264581094, dphi_il: 0.2827426740519963, DS: -0.26653422640000257, bias: 0.3363668943413077}
      stance_knee: {phi_k_st: 0.39468104789064434, dphi_t_st: 0.23918818328225774, dphi_k_st: 0.15499234514227941, bias: -0.060434787873116076}
      swing_knee: {phi_b: 0.2283301592790077, phi_il: -0.09946327756521087, phi_k_st: -0.12639669856535024, phi_k_sw: -0.06287225819059386, phi_a_st: 0.10727941343206654, phi_a_sw: 0.23416081019843038, dphi_t_st: 0.31330251071011056, dphi_il: -0.021632289901386156, dphi_k_sw: -0.524104494330282, dphi_a_st: -0.3415740748923554, dphi_a_sw: -0.1451898216731408, bias: 0.05462133062925131}
      stance_ankle: {phi_k_sw: 0.09893066833258103, phi_a_st: 0.08323831750332102, phi_a_sw: 0.32791056443526934, dphi_a_st: -0.6643283484263712, dphi_a_sw: 0.3294530269794478, DS: -0.3511862961446379, bias: 0.8183308742927955}
      swing_ankle: {phi_il: -0.10581937128416533, phi_k_st: -0.009155674536760304, phi_a_sw: -0.29735342991093955, dphi_t_st: 0.015833532863427077, dphi_a_st: -0.1471715126219318, dphi_a_sw: -0.09013346301977866, DS: 0.12752215433646036, bias: -0.02009797010190537}

- generation: 824
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.948188972139469
    learning_rates: {upper_body: 0.9988807832838096, inter_leg: 0.7921103560880256, stance_knee: 1.110304066096311, swing_knee: 0.32984386523828424, stance_ankle: 0.9543004888526433, swing_ankle: 0.4967352701433105}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.688909928787216, phi_t_st: 0.4003497406812188, phi_il: -0.42155697522583374, phi_k_st: -0.352049164432489, phi_k_sw: -0.5251437072330642, phi_a_st: 0.4495931905909785, dphi_b: 1.9155820515495365, dphi_il: -0.4221050059047767, dphi_k_sw: 0.6308562840453757, bias: 0.7456460489338481}
      inter_leg: {phi_t_st: -0.7078587626064977, phi_il: -1.5247031809804126, phi_k_st: -0.22450117302454076, phi_k_sw: -0.3721491453794934, phi_a_st: 0.5787146076650842, phi_a_sw: 0.16739059304184659, dphi_b: 0.47513964485019056, dphi_il: -1.432127075816684, DS: -0.06974419086981097, bias: 0.7970245674712236}
      stance_knee: {phi_k_st: -2.6686589993492724, dphi_t_st: -0.390432195477085, dphi_k_st: -2.013988838524513, bias: 2.499290006538364}
      swing_knee: {phi_b: -0.4812564148372197, phi_il: 0.13982823190674354, phi_k_st: 0.05767736568362137, phi_k_sw: -0.21233087255105207, phi_a_st: -0.1406707353277003, phi_a_sw: -0.3337708981966209, dphi_t_st: -0.3464886175951866, dphi_il: -0.4630724999557915, dphi_k_sw: -0.39321741339375677, dphi_a_st: 0.12395165643186513, dphi_a_sw: -0.1445497307909767, bias: 0.15437239819118684}
      stance_ankle: {phi_k_sw: -0.9996840706688519, phi_a_st: -2.967281786709789, phi_a_sw: 0.7134367416190719, dphi_a_st: -0.32040414383382404, dphi_a_sw: 0.9255776036025113, DS: -1.0101284672298783, bias: -0.31863809273340926}
      swing_ankle: {phi_il: -0.06702889822564313, phi_k_st: 0.15013487694167177, phi_a_sw: -0.5095692098297293, dphi_t_st: 0.2775020347377351, dphi_a_st: -0.17509741386327776, dphi_a_sw: -0.566450511692267, DS: -0.41549745108868447, bias: 0.06020996342589534}
    init:
      upper_body: {phi_b: -1.3279093185284032, phi_t_st: -0.2790714115706472, phi_il: 0.18609186672796682, phi_k_st: 0.09445060758111264, phi_k_sw: 0.3919831274045702, phi_a_st: 0.07712161073101514, dphi_b: 0.9118029699459207, dphi_il: -0.12027739194316774, dphi_k_sw: 0.16818633050332948, bias: -0.2073337154286133}
      inter_leg: {phi_t_st: 0.027235593200831458, phi_il: -0.1752487692477049, phi_k_st: 0.02749194773967989, phi_k_sw: 0.20257003129837564, phi_a_st: -0.0814793521825006, phi_a_sw: -0.24584481561031993, dphi_b: -0.28153128972773617, dphi_il: 0.32023833206772184, DS: -0.2753570245328115, bias: 0.33132782023178065}
      stance_knee: {phi_k_st: 0.3559893072524074, dphi_t_st: 0.23953622931287402, dphi_k_st: 0.13799229012724556, bias: -0.07356421118348667}
      swing_knee: {phi_b: 0.21272760435956528, phi_il: -0.10701842238299275, phi_k_st: -0.12018401823031308, phi_k_sw: -0.06456955024908964, phi_a_st: 0.11465953435289089, phi_a_sw: 0.22678731625864254, dphi_t_st: 0.31256441283690406, dphi_il: -0.029467440888974704, dphi_k_sw: -0.5301653384897121, dphi_a_st: -0.33830534632260484, dphi_a_sw: -0.167013542974461, bias: 0.05317557905871663}
      stance_ankle: {phi_k_sw: 0.11164619485553558, phi_a_st: 0.09485275644709147, phi_a_sw: 0.3201071215548706, dphi_a_st: -0.6464686349060921, dphi_a_sw: 0.3223209383420817, DS: -0.3448239943709031, bias: 0.7765438568255096}
      swing_ankle: {phi_il: -0.08819912564781561, phi_k_st: -0.013248254013782075, phi_a_sw: -0.2984543952790872, dphi_t_st: 0.02845620830085494, dphi_a_st: -0.14893815977934788, dphi_a_sw: -0.10413891606495371, DS: 0.12930742089407277, bias: -0.025514480022972495}

