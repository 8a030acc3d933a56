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
    t_init: 0.8611850027737559
    learning_rates: {upper_body: 0.07408080288983285, inter_leg: 0.07273635407318926, stance_knee: 0.7025600835337155, swing_knee: 0.03290433122600708, stance_ankle: 0.37382823163139284, swing_ankle: 0.04031594863976817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3205374832801478, dphi_b: 2.2571400433632123, bias: 0.8252231842809153}
      inter_leg: {phi_il: -1.7044635959888101, dphi_il: -0.8773225112400211, bias: 0.9605084144349032}
      stance_knee: {phi_k_st: -2.1821212177080156, dphi_k_st: -1.9932748572168244, bias: 2.2104843434227264}
      swing_knee: {phi_k_sw: 0.014679545609489454, dphi_k_sw: -0.1830010371373745, bias: 0.08466003884168888}
      stance_ankle: {phi_a_st: -3.123137087330478, dphi_a_st: -0.07831155810288194, bias: -0.4951802119947813}
      swing_ankle: {phi_a_sw: -0.2846814791087892, dphi_a_sw: -0.18071731442475553, bias: 0.06207646044943397}
    init:
      upper_body: {phi_b: -1.2252584971946567, dphi_b: 0.738369612097109, bias: -0.0821178571480208}
      inter_leg: {phi_il: -0.14745440519265893, dphi_il: 0.3304100180647772, bias: 0.047316144531481454}
      stance_knee: {phi_k_st: 0.5606202025078012, dphi_k_st: 0.29695690572628075, bias: 0.1929726225434955}
      swing_knee: {phi_k_sw: -0.11855992813938218, dphi_k_sw: -0.4330580980717851, bias: 0.14733074299459997}
      stance_ankle: {phi_a_st: -0.13160222010435813, dphi_a_st: -0.3968468561102471, bias: 0.7285565279837716}
      swing_ankle: {phi_a_sw: -0.0005512971863213167, dphi_a_sw: 0.28469698770329677, bias: -0.03313414775881764}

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
    t_init: 0.772094857944421
    learning_rates: {upper_body: 0.09597369603670354, inter_leg: 0.10125382749892767, stance_knee: 0.3500546385249081, swing_knee: 0.08388616392310669, stance_ankle: 0.029010380292914986, swing_ankle: 0.03417624295613264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.289938767043438, dphi_b: 2.2118720839818176, bias: 0.8079768947395732}
      inter_leg: {phi_il: -1.6917198761910073, dphi_il: -0.7969525300268275, bias: 0.933815220191193}
      stance_knee: {phi_k_st: -2.242096378628333, dphi_k_st: -2.3854519124188664, bias: 2.2902705605026092}
      swing_knee: {phi_k_sw: 0.017177645404864245, dphi_k_sw: -0.21233505060502342, bias: 0.05835827055866499}
      stance_ankle: {phi_a_st: -3.123600161070465, dphi_a_st: -0.05187316824833261, bias: -0.5078458875166642}
      swing_ankle: {phi_a_sw: -0.27437245466555626, dphi_a_sw: -0.16604455581932856, bias: 0.06843137915208801}
    init:
      upper_body: {phi_b: -1.189284626499954, dphi_b: 0.8972023032194859, bias: -0.04719467478786929}
      inter_leg: {phi_il: -0.14135525588254536, dphi_il: 0.2911937339697322, bias: -0.006328007944743421}
      stance_knee: {phi_k_st: 0.1985707963067332, dphi_k_st: 0.37792660383912896, bias: 0.22691614068945962}
      swing_knee: {phi_k_sw: -0.07797188756299099, dphi_k_sw: -0.3916327430720583, bias: 0.11213530239774273}
      stance_ankle: {phi_a_st: -0.1311069847298632, dphi_a_st: -0.4171739772149865, bias: 0.7148625427254539}
      swing_ankle: {phi_a_sw: 0.005744994775261732, dphi_a_sw: 0.24202476725986993, bias: -0.039903170974194956}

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
    t_init: 0.8540455254167622
    learning_rates: {upper_body: 0.004623167531904521, inter_leg: 0.07273635407318926, stance_knee: 0.7025600835337155, swing_knee: 0.03290433122600708, stance_ankle: 0.37382823163139284, swing_ankle: 0.04031594863976817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3205374832801478, dphi_b: 2.2571400433632123, bias: 0.8010350460856909}
      inter_leg: {phi_il: -1.7044635959888101, dphi_il: -0.8773225112400211, bias: 0.9605084144349032}
      stance_knee: {phi_k_st: -2.2314957267014948, dphi_k_st: -2.2414160983752773, bias: 2.265996264650306}
      swing_knee: {phi_k_sw: -0.08904080203567766, dphi_k_sw: -0.1830010371373745, bias: 0.08466003884168888}
      stance_ankle: {phi_a_st: -3.123137087330478, dphi_a_st: -0.003744661705836712, bias: -0.553827594796529}
      swing_ankle: {phi_a_sw: -0.31041727334877983, dphi_a_sw: -0.1904917857360332, bias: 0.06207646044943397}
    init:
      upper_body: {phi_b: -1.2252584971946567, dphi_b: 0.738369612097109, bias: -0.037649830096877876}
      inter_leg: {phi_il: -0.14745440519265893, dphi_il: 0.3304100180647772, bias: 0.047316144531481454}
      stance_knee: {phi_k_st: 0.45110706492046554, dphi_k_st: 0.37106866363233837, bias: -0.17198025700119357}
      swing_knee: {phi_k_sw: -0.09176096506014939, dphi_k_sw: -0.4330580980717851, bias: 0.14733074299459997}
      stance_ankle: {phi_a_st: -0.13160222010435813, dphi_a_st: -0.4231500013401874, bias: 0.7066335282430073}
      swing_ankle: {phi_a_sw: -0.01389351792640463, dphi_a_sw: 0.27889251384965913, bias: -0.03313414775881764}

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
    t_init: 0.6622680464444507
    learning_rates: {upper_body: 0.23892184024266133, inter_leg: 0.2547410076333689, stance_knee: 0.801952600309967, swing_knee: 0.16281190669029244, stance_ankle: 0.42891560925734523, swing_ankle: 0.04107432425281868}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2806022282278373, dphi_b: 2.1885674717966497, bias: 0.7908837242000317}
      inter_leg: {phi_il: -1.7484583670354685, dphi_il: -0.7706894196714271, bias: 0.9484573762976227}
      stance_knee: {phi_k_st: -2.314179426710557, dphi_k_st: -2.173362160394621, bias: 2.3394635030317525}
      swing_knee: {phi_k_sw: 0.021222727940117037, dphi_k_sw: -0.18607302872677756, bias: 0.06510849297816032}
      stance_ankle: {phi_a_st: -3.145540679097881, dphi_a_st: -0.017247776482496698, bias: -0.46729825635719274}
      swing_ankle: {phi_a_sw: -0.3102603573877691, dphi_a_sw: -0.18197418909990046, bias: 0.10538448687649402}
    init:
      upper_body: {phi_b: -1.154362003021146, dphi_b: 0.6958197455234936, bias: -0.06841723950340697}
      inter_leg: {phi_il: -0.155891866238361, dphi_il: 0.20576739039980976, bias: 0.0713351748031822}
      stance_knee: {phi_k_st: 0.28160099452657084, dphi_k_st: 0.18754638316699102, bias: 0.08555637951562767}
      swing_knee: {phi_k_sw: -0.09319659942772038, dphi_k_sw: -0.40102151362374266, bias: 0.15275646583904595}
      stance_ankle: {phi_a_st: -0.10272036577590964, dphi_a_st: -0.396400777567872, bias: 0.8072344361538876}
      swing_ankle: {phi_a_sw: -0.0029549942710741456, dphi_a_sw: 0.2796475016075853, bias: -0.025301559004540588}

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
    t_init: 0.8107995186998749
    learning_rates: {upper_body: 0.05159645981556903, inter_leg: 0.12052745032105247, stance_knee: 0.593112311478352, swing_knee: 0.010218921073124838, stance_ankle: 0.1332318998954644, swing_ankle: 0.3027527392593891}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2982573048020118, dphi_b: 2.242662503962905, bias: 0.7792113363543959}
      inter_leg: {phi_il: -1.696206015920122, dphi_il: -0.8786412838861042, bias: 0.9611502178672906}
      stance_knee: {phi_k_st: -2.2369570089991098, dphi_k_st: -2.1928448508088016, bias: 2.2795387764855537}
      swing_knee: {phi_k_sw: -0.02619698494375253, dphi_k_sw: -0.17999663130512225, bias: 0.08413520766429097}
      stance_ankle: {phi_a_st: -3.166444670180015, dphi_a_st: -0.014863981080002529, bias: -0.5340834339497235}
      swing_ankle: {phi_a_sw: -0.3130435962244721, dphi_a_sw: -0.18881645668577637, bias: 0.05660554936972225}
    init:
      upper_body: {phi_b: -1.2144061481759902, dphi_b: 0.9060578334806177, bias: -0.027959327465575907}
      inter_leg: {phi_il: -0.14308642322595413, dphi_il: 0.3347883246002748, bias: 0.05227181011381698}
      stance_knee: {phi_k_st: 0.5600879939949175, dphi_k_st: 0.3573783581980924, bias: -0.16447622556902636}
      swing_knee: {phi_k_sw: -0.0581238664532174, dphi_k_sw: -0.43464691667457783, bias: 0.1596147807564011}
      stance_ankle: {phi_a_st: -0.17074998726219717, dphi_a_st: -0.3512855580413162, bias: 0.7030289697728624}
      swing_ankle: {phi_a_sw: 0.03287193840652515, dphi_a_sw: 0.2752336856177186, bias: 0.002083718423554457}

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
    t_init: 0.7861298690173139
    learning_rates: {upper_body: 0.08876164615437526, inter_leg: 0.05445588093226608, stance_knee: 0.604492813850945, swing_knee: 0.09037048300637471, stance_ankle: 0.18197911756696405, swing_ankle: 0.2792368557792756}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3039215931782684, dphi_b: 2.242150467337406, bias: 0.7870111741569427}
      inter_leg: {phi_il: -1.696852512158555, dphi_il: -0.8774145680795914, bias: 0.9599270726603852}
      stance_knee: {phi_k_st: -2.2208651427820985, dphi_k_st: -2.1677825471073064, bias: 2.2601307567912374}
      swing_knee: {phi_k_sw: -0.02714466166493413, dphi_k_sw: -0.17989616146290907, bias: 0.0867619729686466}
      stance_ankle: {phi_a_st: -3.1553461766955, dphi_a_st: -0.01784979935348244, bias: -0.5294386390126766}
      swing_ankle: {phi_a_sw: -0.32097416211452845, dphi_a_sw: -0.19047174697270167, bias: 0.04293712642085494}
    init:
      upper_body: {phi_b: -1.222232569617869, dphi_b: 0.9067164988272888, bias: -0.0306387616683675}
      inter_leg: {phi_il: -0.1374711024504464, dphi_il: 0.33322911642363817, bias: 0.04916243953310273}
      stance_knee: {phi_k_st: 0.5451558499374081, dphi_k_st: 0.3614307211265667, bias: -0.20433444136261306}
      swing_knee: {phi_k_sw: -0.06694053734105238, dphi_k_sw: -0.4387263319850974, bias: 0.16356359687087682}
      stance_ankle: {phi_a_st: -0.1702012136245725, dphi_a_st: -0.341762874818079, bias: 0.70010774740395}
      swing_ankle: {phi_a_sw: 0.021111358187911933, dphi_a_sw: 0.27360180610875756, bias: -0.01624455056444978}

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
    t_init: 0.872359737545044
    learning_rates: {upper_body: 0.023578522746927257, inter_leg: 0.11706998487877397, stance_knee: 0.41944169195733494, swing_knee: 0.17866193666552382, stance_ankle: 0.33623722285723195, swing_ankle: 0.13761807354360509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.284429681849539, dphi_b: 2.264490473284027, bias: 0.8051343569118984}
      inter_leg: {phi_il: -1.715771785222383, dphi_il: -0.8642597785405779, bias: 0.957756824986886}
      stance_knee: {phi_k_st: -2.1865920864697777, dphi_k_st: -2.188521963108635, bias: 2.2252211228621137}
      swing_knee: {phi_k_sw: -0.019262044400714672, dphi_k_sw: -0.16253491393475084, bias: 0.07566924209478207}
      stance_ankle: {phi_a_st: -3.153937834598255, dphi_a_st: -0.04528344085659391, bias: -0.5107327534661225}
      swing_ankle: {phi_a_sw: -0.2637751225065706, dphi_a_sw: -0.2095578108687943, bias: 0.05543424012931831}
    init:
      upper_body: {phi_b: -1.2083519227695574, dphi_b: 0.748484966748727, bias: -0.0697238057222496}
      inter_leg: {phi_il: -0.17180477603912045, dphi_il: 0.3531183162453761, bias: 0.08695190477248935}
      stance_knee: {phi_k_st: 0.43044793520954944, dphi_k_st: 0.03754254808251719, bias: -0.16282009936154654}
      swing_knee: {phi_k_sw: -0.05790812087484246, dphi_k_sw: -0.391105651628294, bias: 0.15424967257150174}
      stance_ankle: {phi_a_st: -0.028486339583196563, dphi_a_st: -0.46896916223028123, bias: 0.703036754382824}
      swing_ankle: {phi_a_sw: -0.005330248985965999, dphi_a_sw: 0.32975018067152334, bias: -0.021943638882204776}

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
    t_init: 0.872359737545044
    learning_rates: {upper_body: 0.023578522746927257, inter_leg: 0.11706998487877397, stance_knee: 0.41944169195733494, swing_knee: 0.17866193666552382, stance_ankle: 0.33623722285723195, swing_ankle: 0.13761807354360509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.284429681849539, dphi_b: 2.264490473284027, bias: 0.8051343569118984}
      inter_leg: {phi_il: -1.715771785222383, dphi_il: -0.8642597785405779, bias: 0.957756824986886}
      stance_knee: {phi_k_st: -2.1865920864697777, dphi_k_st: -2.188521963108635, bias: 2.2252211228621137}
      swing_knee: {phi_k_sw: -0.019262044400714672, dphi_k_sw: -0.16253491393475084, bias: 0.07566924209478207}
      stance_ankle: {phi_a_st: -3.153937834598255, dphi_a_st: -0.04528344085659391, bias: -0.5107327534661225}
      swing_ankle: {phi_a_sw: -0.2637751225065706, dphi_a_sw: -0.2095578108687943, bias: 0.05543424012931831}
    init:
      upper_body: {phi_b: -1.2083519227695574, dphi_b: 0.748484966748727, bias: -0.0697238057222496}
      inter_leg: {phi_il: -0.17180477603912045, dphi_il: 0.3531183162453761, bias: 0.08695190477248935}
      stance_knee: {phi_k_st: 0.43044793520954944, dphi_k_st: 0.03754254808251719, bias: -0.16282009936154654}
      swing_knee: {phi_k_sw: -0.05790812087484246, dphi_k_sw: -0.391105651628294, bias: 0.15424967257150174}
      stance_ankle: {phi_a_st: -0.028486339583196563, dphi_a_st: -0.46896916223028123, bias: 0.703036754382824}
      swing_ankle: {phi_a_sw: -0.005330248985965999, dphi_a_sw: 0.32975018067152334, bias: -0.021943638882204776}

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
    t_init: 0.7782982231539921
    learning_rates: {upper_body: 0.03793517367767989, inter_leg: 0.026330127771118053, stance_knee: 0.6666181287393734, swing_knee: 0.28792780535060913, stance_ankle: 0.18472755161488263, swing_ankle: 0.17118386323421989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3022976848232433, dphi_b: 2.2170056832176552, bias: 0.7624241418558231}
      inter_leg: {phi_il: -1.6881437887660564, dphi_il: -0.8289330578821914, bias: 0.982307765481505}
      stance_knee: {phi_k_st: -2.2820149856743455, dphi_k_st: -2.1916046796453785, bias: 2.3628047067004747}
      swing_knee: {phi_k_sw: -0.02807275609142579, dphi_k_sw: -0.21887173031010307, bias: 0.04175516761971805}
      stance_ankle: {phi_a_st: -3.166108047992813, dphi_a_st: -0.05368238764154958, bias: -0.4527415065632091}
      swing_ankle: {phi_a_sw: -0.2681633804016149, dphi_a_sw: -0.23996877939656547, bias: 0.043527169917058614}
    init:
      upper_body: {phi_b: -1.1614106877579073, dphi_b: 0.8855486359246781, bias: -0.035900471240826244}
      inter_leg: {phi_il: -0.12794032413114548, dphi_il: 0.25553020807790067, bias: 0.015699075087460726}
      stance_knee: {phi_k_st: 0.5898884418739981, dphi_k_st: 0.013435718756491546, bias: -0.012448734369092438}
      swing_knee: {phi_k_sw: -0.058986054925041234, dphi_k_sw: -0.43723064218021296, bias: 0.12384750459815602}
      stance_ankle: {phi_a_st: -0.07568889784577004, dphi_a_st: -0.36000662515140835, bias: 0.7764915353465413}
      swing_ankle: {phi_a_sw: -0.020791517815046574, dphi_a_sw: 0.2721051713347485, bias: -0.005707884955400634}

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
    t_init: 0.6359398592490896
    learning_rates: {upper_body: 0.41733736683276984, inter_leg: 0.0963646183535496, stance_knee: 0.6396352887092437, swing_knee: 0.046329598815391004, stance_ankle: 0.3805166410858424, swing_ankle: 0.026142496179581365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2874143043718016, dphi_b: 2.242706291121482, bias: 0.7493466071118718}
      inter_leg: {phi_il: -1.699544399061535, dphi_il: -0.8845265708252773, bias: 0.9576230961813563}
      stance_knee: {phi_k_st: -2.2145838677667675, dphi_k_st: -2.2824571162832585, bias: 2.4007555138207786}
      swing_knee: {phi_k_sw: -0.047940786875938335, dphi_k_sw: -0.21233282308161006, bias: 0.06687766811855342}
      stance_ankle: {phi_a_st: -3.1906535575196373, dphi_a_st: 0.006518134288069891, bias: -0.48611998817355395}
      swing_ankle: {phi_a_sw: -0.27866241828184324, dphi_a_sw: -0.19512821319851015, bias: 0.047334135469043206}
    init:
      upper_body: {phi_b: -1.1673779440727305, dphi_b: 0.8878264279866955, bias: -0.044179081915487646}
      inter_leg: {phi_il: -0.13984131488568735, dphi_il: 0.31968286875117635, bias: 0.05305694015665646}
      stance_knee: {phi_k_st: 0.35435461606296226, dphi_k_st: 0.27348069608001047, bias: -0.03847760393655436}
      swing_knee: {phi_k_sw: -0.0465539051340485, dphi_k_sw: -0.3818461415706454, bias: 0.17841368733426083}
      stance_ankle: {phi_a_st: -0.1562660415998438, dphi_a_st: -0.349615478889413, bias: 0.8016545162693919}
      swing_ankle: {phi_a_sw: 0.011484068823093389, dphi_a_sw: 0.27680181645121466, bias: -0.03479080096729898}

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
    t_init: 0.9202722551275904
    learning_rates: {upper_body: 0.02518400916605263, inter_leg: 0.008498855953263384, stance_knee: 0.872610407384212, swing_knee: 0.18322812526765964, stance_ankle: 0.056448651008219775, swing_ankle: 0.22135815821896004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.296091129960267, dphi_b: 2.233397630142303, bias: 0.827252444392546}
      inter_leg: {phi_il: -1.7493091307846933, dphi_il: -0.76147350056176, bias: 0.9649521297087823}
      stance_knee: {phi_k_st: -2.24019333907219, dphi_k_st: -2.4558425254287104, bias: 2.343598926842383}
      swing_knee: {phi_k_sw: 0.033460058118900134, dphi_k_sw: -0.21870189997533782, bias: 0.07779834216742883}
      stance_ankle: {phi_a_st: -3.2166041583170317, dphi_a_st: -0.0059030404662699125, bias: -0.5014008283438907}
      swing_ankle: {phi_a_sw: -0.3161598272322854, dphi_a_sw: -0.21263753360981733, bias: 0.0516321266954269}
    init:
      upper_body: {phi_b: -1.1713700200867587, dphi_b: 0.9004212847843699, bias: -0.04479606423835279}
      inter_leg: {phi_il: -0.15515750093871863, dphi_il: 0.34057762993634516, bias: 0.0670798420722888}
      stance_knee: {phi_k_st: 0.5682249941105948, dphi_k_st: 0.40832888100703335, bias: -0.15466447466214583}
      swing_knee: {phi_k_sw: -0.06896981659978527, dphi_k_sw: -0.44504054628164724, bias: 0.13524615951661056}
      stance_ankle: {phi_a_st: -0.14923991603912984, dphi_a_st: -0.4253433042925703, bias: 0.7019329377043615}
      swing_ankle: {phi_a_sw: 0.0029014911130779523, dphi_a_sw: 0.2996075319608199, bias: -0.03710076895661687}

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
    t_init: 0.8570857129989198
    learning_rates: {upper_body: 0.09206406184200785, inter_leg: 0.13072324959238615, stance_knee: 0.49416816463407737, swing_knee: 0.09236998863068129, stance_ankle: 0.13402328445975856, swing_ankle: 0.11078748556380734}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2811641841063477, dphi_b: 2.257021694533166, bias: 0.7973297390094796}
      inter_leg: {phi_il: -1.7718798320404818, dphi_il: -0.7778554352423749, bias: 0.9638351255701623}
      stance_knee: {phi_k_st: -2.2884721811157775, dphi_k_st: -2.379169432855522, bias: 2.3370210257204707}
      swing_knee: {phi_k_sw: -0.018604721407867963, dphi_k_sw: -0.18649479077156866, bias: 0.09463968279425307}
      stance_ankle: {phi_a_st: -3.1857109952248215, dphi_a_st: -0.06610644570247101, bias: -0.5515354531529486}
      swing_ankle: {phi_a_sw: -0.255222504511261, dphi_a_sw: -0.1683406899084333, bias: 0.049832723611443176}
    init:
      upper_body: {phi_b: -1.1957107944260097, dphi_b: 0.7500570773054417, bias: -0.07762532647430603}
      inter_leg: {phi_il: -0.1420066583137559, dphi_il: 0.235034451774241, bias: 0.09685396298931448}
      stance_knee: {phi_k_st: 0.3214849360086385, dphi_k_st: 0.43282862402996586, bias: -0.05315959507090649}
      swing_knee: {phi_k_sw: -0.07352824269261753, dphi_k_sw: -0.44213764302372693, bias: 0.17697928812438304}
      stance_ankle: {phi_a_st: -0.0444722408197612, dphi_a_st: -0.42559203989271793, bias: 0.709970068323014}
      swing_ankle: {phi_a_sw: 0.023118930115192577, dphi_a_sw: 0.3153172975155274, bias: -0.007161794761761296}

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
    t_init: 0.6836013293883483
    learning_rates: {upper_body: 0.10786019935473386, inter_leg: 0.01649767841775418, stance_knee: 0.18821091307492582, swing_knee: 0.23642286993354444, stance_ankle: 0.4788705139688446, swing_ankle: 0.09635586000595395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2973668540605752, dphi_b: 2.168930914778144, bias: 0.7881321070595741}
      inter_leg: {phi_il: -1.7480866047435477, dphi_il: -0.7856296263058158, bias: 0.9620974506881704}
      stance_knee: {phi_k_st: -2.261890841319363, dphi_k_st: -2.442932369546049, bias: 2.309320625335027}
      swing_knee: {phi_k_sw: 0.013344885476719245, dphi_k_sw: -0.22302506399422065, bias: 0.07349802760864925}
      stance_ankle: {phi_a_st: -3.2240213509449713, dphi_a_st: -0.09733847449321659, bias: -0.4833687889833165}
      swing_ankle: {phi_a_sw: -0.3472065154983145, dphi_a_sw: -0.23570866112104066, bias: 0.05003189552411427}
    init:
      upper_body: {phi_b: -1.1512981179478323, dphi_b: 0.7146266645904363, bias: -0.041552565662403514}
      inter_leg: {phi_il: -0.15546113615728246, dphi_il: 0.24261409527215885, bias: 0.0385985194434133}
      stance_knee: {phi_k_st: 0.6235038717984389, dphi_k_st: 0.4216747158197016, bias: 0.09448811272627966}
      swing_knee: {phi_k_sw: -0.07241147751445065, dphi_k_sw: -0.40083334458283815, bias: 0.18085810145146242}
      stance_ankle: {phi_a_st: -0.12655784376533707, dphi_a_st: -0.4859717416636539, bias: 0.7086248552313181}
      swing_ankle: {phi_a_sw: -0.00788973521051083, dphi_a_sw: 0.2749654621573988, bias: -0.01764180123507713}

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
    t_init: 0.7554628036435446
    learning_rates: {upper_body: 0.4279312604412411, inter_leg: 0.3653329205235672, stance_knee: 0.21364051860584116, swing_knee: 0.1253545407599603, stance_ankle: 0.4580467391904184, swing_ankle: 0.13174451956573235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2811244502869334, dphi_b: 2.173934191794737, bias: 0.7599099193983208}
      inter_leg: {phi_il: -1.699291962707665, dphi_il: -0.7890138332254959, bias: 0.9104400833773459}
      stance_knee: {phi_k_st: -2.274122612223433, dphi_k_st: -2.5091468017737752, bias: 2.3041009030373605}
      swing_knee: {phi_k_sw: -0.02622486134304823, dphi_k_sw: -0.21242573552522007, bias: 0.08680590297375955}
      stance_ankle: {phi_a_st: -3.2932422189030635, dphi_a_st: -0.08640835562412685, bias: -0.46474683590120686}
      swing_ankle: {phi_a_sw: -0.21998934828295477, dphi_a_sw: -0.24065191422893226, bias: 0.044348891057473167}
    init:
      upper_body: {phi_b: -1.1963549500751987, dphi_b: 0.7101976821396527, bias: 0.01201088440008823}
      inter_leg: {phi_il: -0.10990624232557644, dphi_il: 0.2229869909773748, bias: 0.011376334331328713}
      stance_knee: {phi_k_st: 0.3953145963525167, dphi_k_st: 0.40713725392784317, bias: 0.07479122148326563}
      swing_knee: {phi_k_sw: -0.0831755953220822, dphi_k_sw: -0.39415045986663294, bias: 0.17720651733889203}
      stance_ankle: {phi_a_st: -0.035672381756865344, dphi_a_st: -0.4188168903563982, bias: 0.7945784199666381}
      swing_ankle: {phi_a_sw: 0.015307070880421077, dphi_a_sw: 0.2776875624741402, bias: -0.01997780395054105}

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
    t_init: 0.74143558666143
    learning_rates: {upper_body: 0.09185547806718423, inter_leg: 0.0002484831113632787, stance_knee: 0.6116459873473865, swing_knee: 0.011879968859558096, stance_ankle: 0.2686016594872167, swing_ankle: 0.13347258470139256}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3217588053371039, dphi_b: 2.2282711081498934, bias: 0.8019056965897535}
      inter_leg: {phi_il: -1.7493005524072478, dphi_il: -0.792701086190727, bias: 0.9649654388533995}
      stance_knee: {phi_k_st: -2.250254521099482, dphi_k_st: -2.3474346685938987, bias: 2.3466875919480237}
      swing_knee: {phi_k_sw: -0.01236772672598828, dphi_k_sw: -0.18697543224012536, bias: 0.05654514957987073}
      stance_ankle: {phi_a_st: -3.183505735589305, dphi_a_st: -0.04712837627874083, bias: -0.49685775520132225}
      swing_ankle: {phi_a_sw: -0.18965107777894125, dphi_a_sw: -0.22690213170189397, bias: 0.06873712715532188}
    init:
      upper_body: {phi_b: -1.250958344925668, dphi_b: 0.910763586480232, bias: -0.06471615755787659}
      inter_leg: {phi_il: -0.15516250240079268, dphi_il: 0.232227971318249, bias: 0.06707823776477781}
      stance_knee: {phi_k_st: 0.583985050211538, dphi_k_st: 0.45968982695406996, bias: -0.015161589278527145}
      swing_knee: {phi_k_sw: -0.025725615356770207, dphi_k_sw: -0.44303442452435193, bias: 0.16834565700294307}
      stance_ankle: {phi_a_st: -0.015379879456005902, dphi_a_st: -0.5106473719807333, bias: 0.7222366446366137}
      swing_ankle: {phi_a_sw: 0.022893406539348852, dphi_a_sw: 0.282076861865276, bias: -0.04944307051084797}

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
    t_init: 0.8970803185408511
    learning_rates: {upper_body: 0.23313286210033843, inter_leg: 0.07517600576652328, stance_knee: 0.5194029902392726, swing_knee: 0.0554738240357283, stance_ankle: 0.4920261274841182, swing_ankle: 0.19052012718978387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.293880608819674, dphi_b: 2.2704351501701447, bias: 0.7743117390131284}
      inter_leg: {phi_il: -1.67367895279937, dphi_il: -0.7505806126976767, bias: 0.9617254264598133}
      stance_knee: {phi_k_st: -2.2227619016725257, dphi_k_st: -2.447565510287436, bias: 2.3349036255861186}
      swing_knee: {phi_k_sw: -0.02754489019790255, dphi_k_sw: -0.2185151252223331, bias: 0.07207651985577061}
      stance_ankle: {phi_a_st: -3.1959850642076333, dphi_a_st: -0.022990598969073545, bias: -0.444854747133606}
      swing_ankle: {phi_a_sw: -0.28972164867573175, dphi_a_sw: -0.19453745844916862, bias: 0.05905296245455402}
    init:
      upper_body: {phi_b: -1.1828904923427783, dphi_b: 0.7120782188895524, bias: -0.024233705570152093}
      inter_leg: {phi_il: -0.16605634714178094, dphi_il: 0.24703288046222693, bias: 0.06932259740458097}
      stance_knee: {phi_k_st: 0.48744528162065504, dphi_k_st: 0.3425170913714283, bias: -0.17012413102667445}
      swing_knee: {phi_k_sw: -0.10124155991696542, dphi_k_sw: -0.38488746629313214, bias: 0.1633326964961081}
      stance_ankle: {phi_a_st: -0.058086987786952135, dphi_a_st: -0.5128857318665401, bias: 0.7760451543116161}
      swing_ankle: {phi_a_sw: -0.0165663253530417, dphi_a_sw: 0.3273939410008418, bias: -0.032734317547879505}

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
    t_init: 0.7249877044570807
    learning_rates: {upper_body: 0.06420056446186354, inter_leg: 0.025773029729087633, stance_knee: 0.6100176179294783, swing_knee: 0.14365251982446722, stance_ankle: 0.2881882721596585, swing_ankle: 0.09763313837543708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3185563597249033, dphi_b: 2.2630437564124706, bias: 0.8293582748719243}
      inter_leg: {phi_il: -1.7500596856350081, dphi_il: -0.7803724165125178, bias: 0.945865348020242}
      stance_knee: {phi_k_st: -2.23278872506218, dphi_k_st: -2.520691096935517, bias: 2.2968804033111456}
      swing_knee: {phi_k_sw: -0.02178253829656266, dphi_k_sw: -0.2097187272444226, bias: 0.05584042158745279}
      stance_ankle: {phi_a_st: -3.227225726205628, dphi_a_st: -0.0344040188788013, bias: -0.5420360823623903}
      swing_ankle: {phi_a_sw: -0.32250827970629337, dphi_a_sw: -0.22048545830705582, bias: 0.06514088530008454}
    init:
      upper_body: {phi_b: -1.2332859386450497, dphi_b: 0.7498102352773398, bias: -0.048054665573565525}
      inter_leg: {phi_il: -0.15567192386545028, dphi_il: 0.24432501361536796, bias: 0.01897374936312249}
      stance_knee: {phi_k_st: 0.6046579005085589, dphi_k_st: 0.4163148482979826, bias: -0.03283171218589431}
      swing_knee: {phi_k_sw: -0.07944259971674798, dphi_k_sw: -0.37508818251774056, bias: 0.18590475261134318}
      stance_ankle: {phi_a_st: -0.14960268083884298, dphi_a_st: -0.44333752708986407, bias: 0.8355524961622625}
      swing_ankle: {phi_a_sw: -0.00978170640395562, dphi_a_sw: 0.2803507392799754, bias: -0.023903310380040996}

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
    t_init: 0.8129747748453019
    learning_rates: {upper_body: 0.14878664034410363, inter_leg: 0.03927249719793003, stance_knee: 0.49166751259793484, swing_knee: 0.08036483619531885, stance_ankle: 0.07803086518378091, swing_ankle: 0.08300056830195537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3080124281061047, dphi_b: 2.250807187362802, bias: 0.7511002114017744}
      inter_leg: {phi_il: -1.7689205369143701, dphi_il: -0.7568183430620543, bias: 0.9913042225640905}
      stance_knee: {phi_k_st: -2.3698926328623053, dphi_k_st: -2.149582992915456, bias: 2.392637418328176}
      swing_knee: {phi_k_sw: -0.027924286362831806, dphi_k_sw: -0.2389255470675579, bias: 0.06235090739049895}
      stance_ankle: {phi_a_st: -3.200027264164491, dphi_a_st: -0.01182857471932923, bias: -0.46718992766546197}
      swing_ankle: {phi_a_sw: -0.2871493532644236, dphi_a_sw: -0.2445062875707614, bias: 0.08629361513788635}
    init:
      upper_body: {phi_b: -1.2345906122913912, dphi_b: 0.9615652674903781, bias: -0.041459505431996786}
      inter_leg: {phi_il: -0.1376070089384599, dphi_il: 0.23748910182024663, bias: 0.03729523590922973}
      stance_knee: {phi_k_st: 0.3698751626071697, dphi_k_st: -0.007527552147840632, bias: 0.2431116150552871}
      swing_knee: {phi_k_sw: -0.07209644554377556, dphi_k_sw: -0.3842259672684091, bias: 0.18841669641715517}
      stance_ankle: {phi_a_st: -0.14827697966984033, dphi_a_st: -0.42887822950643, bias: 0.7667294819397711}
      swing_ankle: {phi_a_sw: -0.02016112041832659, dphi_a_sw: 0.2754074936614107, bias: -0.013387787478149758}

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
    t_init: 0.7264017280745003
    learning_rates: {upper_body: 0.06958113695888662, inter_leg: 0.12316671812994368, stance_knee: 0.16437117687640623, swing_knee: 0.15453178243957683, stance_ankle: 0.008110652004272467, swing_ankle: 0.04770171578283068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3052426726146225, dphi_b: 2.2714225105395878, bias: 0.7508803524030181}
      inter_leg: {phi_il: -1.7492697234270504, dphi_il: -0.7789203620814992, bias: 0.9506426784701731}
      stance_knee: {phi_k_st: -2.3298134924812746, dphi_k_st: -2.15244922464034, bias: 2.4177420583228244}
      swing_knee: {phi_k_sw: -0.02080802770661288, dphi_k_sw: -0.21351720192128307, bias: 0.061260278059848}
      stance_ankle: {phi_a_st: -3.207622844469852, dphi_a_st: -0.017184684144188715, bias: -0.4539283156355631}
      swing_ankle: {phi_a_sw: -0.2808372932527191, dphi_a_sw: -0.2356294566756825, bias: 0.08824195490125629}
    init:
      upper_body: {phi_b: -1.1334741767018015, dphi_b: 0.7108322269455016, bias: -0.04545670510636101}
      inter_leg: {phi_il: -0.16173714342489298, dphi_il: 0.21889407125585153, bias: 0.047609342949961934}
      stance_knee: {phi_k_st: 0.4189974766325319, dphi_k_st: 0.007367164263502552, bias: 0.22501447381589654}
      swing_knee: {phi_k_sw: -0.06334997325325115, dphi_k_sw: -0.3792707213382736, bias: 0.18627517989368844}
      stance_ankle: {phi_a_st: -0.043088421872741575, dphi_a_st: -0.4343134652914566, bias: 0.7779139889616359}
      swing_ankle: {phi_a_sw: 0.011867652511799555, dphi_a_sw: 0.269875437039686, bias: -0.021846858799929824}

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
    t_init: 0.7679071957865647
    learning_rates: {upper_body: 0.045593687884442874, inter_leg: 0.04870009112058915, stance_knee: 0.5316421129188208, swing_knee: 0.0663633179999793, stance_ankle: 0.26302978744991695, swing_ankle: 0.22014500623017844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2846588753651902, dphi_b: 2.2554268448630177, bias: 0.7563521674587327}
      inter_leg: {phi_il: -1.7240310636382457, dphi_il: -0.7443891670928043, bias: 0.9757826765038721}
      stance_knee: {phi_k_st: -2.276283852532329, dphi_k_st: -2.4844538670474114, bias: 2.3487596973014693}
      swing_knee: {phi_k_sw: 0.00301636052754413, dphi_k_sw: -0.2476227080866874, bias: 0.05805789929764426}
      stance_ankle: {phi_a_st: -3.164775500033306, dphi_a_st: -0.008777595657250878, bias: -0.4517469551442373}
      swing_ankle: {phi_a_sw: -0.33050875176861083, dphi_a_sw: -0.20040487644954733, bias: 0.018213100912119657}
    init:
      upper_body: {phi_b: -1.2056619021669457, dphi_b: 0.7488099712052778, bias: -0.06200908715588682}
      inter_leg: {phi_il: -0.12966335528398548, dphi_il: 0.2541552941347473, bias: 0.08581497121735518}
      stance_knee: {phi_k_st: 0.45276803396579085, dphi_k_st: 0.3614856291676581, bias: -0.11444835390615042}
      swing_knee: {phi_k_sw: -0.05996187575507485, dphi_k_sw: -0.38646940920179534, bias: 0.17663544128176145}
      stance_ankle: {phi_a_st: -0.06535857290148499, dphi_a_st: -0.440272756344893, bias: 0.6038055810392182}
      swing_ankle: {phi_a_sw: 0.013360147663850507, dphi_a_sw: 0.30174695447478367, bias: -0.017525870183471084}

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
    t_init: 0.8130968644867015
    learning_rates: {upper_body: 0.12078040348534844, inter_leg: 0.04036975068979627, stance_knee: 0.588336009136918, swing_knee: 0.055179088610933756, stance_ankle: 0.2145965759806642, swing_ankle: 0.07433720728610446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3169936697573237, dphi_b: 2.2816441425269693, bias: 0.7770721139928216}
      inter_leg: {phi_il: -1.767207273874678, dphi_il: -0.8523882589886583, bias: 0.9650159693349262}
      stance_knee: {phi_k_st: -2.2379066998050683, dphi_k_st: -2.461496376723419, bias: 2.3445936537367964}
      swing_knee: {phi_k_sw: -0.005215975370908314, dphi_k_sw: -0.24593076345183706, bias: 0.05124862072614331}
      stance_ankle: {phi_a_st: -3.1350273448607298, dphi_a_st: 0.0057412418949081626, bias: -0.45398300827528204}
      swing_ankle: {phi_a_sw: -0.25358005345919726, dphi_a_sw: -0.16971577380330496, bias: 0.07198565093889156}
    init:
      upper_body: {phi_b: -1.1323784323529213, dphi_b: 0.757180831420874, bias: -0.027040462100163497}
      inter_leg: {phi_il: -0.10790412345745373, dphi_il: 0.2989081243174922, bias: 0.07928189884419512}
      stance_knee: {phi_k_st: 0.5676731990071195, dphi_k_st: 0.3637633969898673, bias: -0.08757143374534392}
      swing_knee: {phi_k_sw: -0.06337161267298783, dphi_k_sw: -0.3883049524387151, bias: 0.16781414181170906}
      stance_ankle: {phi_a_st: -0.030126923348275363, dphi_a_st: -0.40571827378393155, bias: 0.7572055408892325}
      swing_ankle: {phi_a_sw: 0.013720757191716677, dphi_a_sw: 0.3355037883537367, bias: -0.016917953300544717}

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
    t_init: 0.6597187894750275
    learning_rates: {upper_body: 0.10205181185733789, inter_leg: 0.13751843476178277, stance_knee: 0.523000660878036, swing_knee: 0.026644776400667862, stance_ankle: 0.08520981343695917, swing_ankle: 0.22140498003219505}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3108348019021716, dphi_b: 2.266192829051592, bias: 0.7959048029671405}
      inter_leg: {phi_il: -1.7684529001087703, dphi_il: -0.8623035958454216, bias: 0.9708256977025812}
      stance_knee: {phi_k_st: -2.276503084106139, dphi_k_st: -2.3988362888884054, bias: 2.2823054983100532}
      swing_knee: {phi_k_sw: -0.0036698956515749514, dphi_k_sw: -0.25204365333010226, bias: 0.04925412806478615}
      stance_ankle: {phi_a_st: -3.161529697715735, dphi_a_st: -0.006286151896318211, bias: -0.46385318315640695}
      swing_ankle: {phi_a_sw: -0.258991675785684, dphi_a_sw: -0.15272912434467162, bias: 0.07755534206657357}
    init:
      upper_body: {phi_b: -1.1300416128465332, dphi_b: 0.7638169482127598, bias: -0.02779216108645992}
      inter_leg: {phi_il: -0.10448031350327834, dphi_il: 0.3058883326733757, bias: 0.07828292480208746}
      stance_knee: {phi_k_st: 0.6307106745079134, dphi_k_st: 0.36199286909557987, bias: -0.13053618549081883}
      swing_knee: {phi_k_sw: -0.06402579030748293, dphi_k_sw: -0.38616676984448006, bias: 0.17143709462586057}
      stance_ankle: {phi_a_st: -0.02597662481888673, dphi_a_st: -0.40857747240937775, bias: 0.7492562343205013}
      swing_ankle: {phi_a_sw: 0.023723312724923284, dphi_a_sw: 0.31846472075426907, bias: -0.013641260078425388}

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
    t_init: 0.7605599328389164
    learning_rates: {upper_body: 0.19433901050872307, inter_leg: 0.23146215701930847, stance_knee: 0.40409340952640294, swing_knee: 0.01831131156142003, stance_ankle: 0.021180777324058778, swing_ankle: 0.12090704337797008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3135734300024176, dphi_b: 2.2743655258954716, bias: 0.7936207521253578}
      inter_leg: {phi_il: -1.7785023503635415, dphi_il: -0.7596677256856853, bias: 0.966308097413611}
      stance_knee: {phi_k_st: -2.2883228514601575, dphi_k_st: -2.388042606331809, bias: 2.289553830257512}
      swing_knee: {phi_k_sw: -0.004179987573739781, dphi_k_sw: -0.2525293443836642, bias: 0.07937590567698395}
      stance_ankle: {phi_a_st: -3.1668585208900173, dphi_a_st: -0.005051617359711974, bias: -0.46417845675997477}
      swing_ankle: {phi_a_sw: -0.2703797018439445, dphi_a_sw: -0.14847572725013478, bias: 0.09161725300964851}
    init:
      upper_body: {phi_b: -1.1286404237388725, dphi_b: 0.7584292593320137, bias: -0.0319194799975303}
      inter_leg: {phi_il: -0.0976322836951535, dphi_il: 0.23177287485465936, bias: 0.07124889858479344}
      stance_knee: {phi_k_st: 0.6872391921879468, dphi_k_st: 0.37040290086631905, bias: -0.16101305064907281}
      swing_knee: {phi_k_sw: -0.06385540924561736, dphi_k_sw: -0.38437824977829094, bias: 0.17554177453114933}
      stance_ankle: {phi_a_st: -0.03011561533487635, dphi_a_st: -0.4090139374975577, bias: 0.7496325216742601}
      swing_ankle: {phi_a_sw: 0.024880464484899743, dphi_a_sw: 0.31108302204715593, bias: -0.02833294509458699}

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
    t_init: 0.7550336595009405
    learning_rates: {upper_body: 0.24466917929035525, inter_leg: 0.1272261592247395, stance_knee: 0.12775377991933576, swing_knee: 0.05990677646966179, stance_ankle: 0.10517958044705641, swing_ankle: 0.11143900828657226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3110140264229706, dphi_b: 2.251179914804198, bias: 0.80552141065072}
      inter_leg: {phi_il: -1.758603738569677, dphi_il: -0.7773603125081151, bias: 0.9613247629006866}
      stance_knee: {phi_k_st: -2.310761694180867, dphi_k_st: -2.3703028554065035, bias: 2.392681804514034}
      swing_knee: {phi_k_sw: -0.06823192727807945, dphi_k_sw: -0.2507376162875694, bias: 0.06117872221670062}
      stance_ankle: {phi_a_st: -3.165814814881471, dphi_a_st: -0.011625173499554484, bias: -0.45444740544508033}
      swing_ankle: {phi_a_sw: -0.26200169152894826, dphi_a_sw: -0.19069756793540396, bias: 0.10319989222258691}
    init:
      upper_body: {phi_b: -1.1221029285677697, dphi_b: 0.9510219895782355, bias: -0.022156302673087883}
      inter_leg: {phi_il: -0.09942138448128257, dphi_il: 0.2646922870777462, bias: 0.08509314495095308}
      stance_knee: {phi_k_st: 0.38876856056564246, dphi_k_st: 0.38074111653985776, bias: 0.0744370695458098}
      swing_knee: {phi_k_sw: -0.034992062946704205, dphi_k_sw: -0.3880251798835127, bias: 0.194875868438689}
      stance_ankle: {phi_a_st: -0.03268629771296377, dphi_a_st: -0.45641125574787017, bias: 0.7482966336763139}
      swing_ankle: {phi_a_sw: 0.0018928745526145567, dphi_a_sw: 0.3296105129081406, bias: -0.026743753179435843}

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
    t_init: 0.7605599328389164
    learning_rates: {upper_body: 0.19433901050872307, inter_leg: 0.07573655073503587, stance_knee: 0.40409340952640294, swing_knee: 0.02123874096236526, stance_ankle: 0.12061727957769551, swing_ankle: 0.19904075748091998}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.27744748104438, dphi_b: 2.2743655258954716, bias: 0.7911970844557149}
      inter_leg: {phi_il: -1.775668516748701, dphi_il: -0.7578646884782064, bias: 0.9702459411872404}
      stance_knee: {phi_k_st: -2.3108153130241886, dphi_k_st: -2.202994138456129, bias: 2.3825506378981847}
      swing_knee: {phi_k_sw: -0.023808194409641003, dphi_k_sw: -0.2440865017930793, bias: 0.05935563767492114}
      stance_ankle: {phi_a_st: -3.1668585208900173, dphi_a_st: -0.005051617359711974, bias: -0.46417845675997477}
      swing_ankle: {phi_a_sw: -0.2617710967195924, dphi_a_sw: -0.14847572725013478, bias: 0.06768552847357978}
    init:
      upper_body: {phi_b: -1.1928634075970361, dphi_b: 0.7584292593320137, bias: -0.03643934858947955}
      inter_leg: {phi_il: -0.10893690485137221, dphi_il: 0.25142861272215034, bias: 0.10053173156116876}
      stance_knee: {phi_k_st: 0.46426794145631745, dphi_k_st: -0.02537369148681819, bias: 0.007930987693212765}
      swing_knee: {phi_k_sw: -0.06311049402115393, dphi_k_sw: -0.37665278303872973, bias: 0.18570526194083484}
      stance_ankle: {phi_a_st: -0.03011561533487635, dphi_a_st: -0.4090139374975577, bias: 0.7496325216742601}
      swing_ankle: {phi_a_sw: 0.01389270256930528, dphi_a_sw: 0.31108302204715593, bias: -0.022755108501446977}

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
    t_init: 0.5178795192047169
    learning_rates: {upper_body: 0.1009451075793263, inter_leg: 0.046429907143213524, stance_knee: 0.6353226535915885, swing_knee: 0.1838813694432613, stance_ankle: 0.14580668018470166, swing_ankle: 0.1138363217617644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2953328641997393, dphi_b: 2.2455085098674155, bias: 0.8023012271309243}
      inter_leg: {phi_il: -1.74826803414452, dphi_il: -0.7735760206081339, bias: 0.9643868323607772}
      stance_knee: {phi_k_st: -2.426559820755584, dphi_k_st: -2.2170061045125635, bias: 2.4271465167505135}
      swing_knee: {phi_k_sw: 0.0021148036342943993, dphi_k_sw: -0.24496548480914174, bias: 0.04585461815881898}
      stance_ankle: {phi_a_st: -3.2124377902778716, dphi_a_st: -0.00038815843649027404, bias: -0.4500739149119979}
      swing_ankle: {phi_a_sw: -0.3241458557565534, dphi_a_sw: -0.20248692995420736, bias: 0.03972035826180854}
    init:
      upper_body: {phi_b: -1.1426705416881373, dphi_b: 0.9667976533922706, bias: -0.029459964754561987}
      inter_leg: {phi_il: -0.10771729214222978, dphi_il: 0.2804747171450124, bias: 0.07770117860597364}
      stance_knee: {phi_k_st: 0.42781735193861226, dphi_k_st: -0.09457161935672997, bias: 0.02223419483650978}
      swing_knee: {phi_k_sw: -0.04344728792784677, dphi_k_sw: -0.4037126424203784, bias: 0.1699098717436844}
      stance_ankle: {phi_a_st: -0.19184519657223795, dphi_a_st: -0.45818729111318257, bias: 0.7538040864920925}
      swing_ankle: {phi_a_sw: 0.02610182970925456, dphi_a_sw: 0.28818479885537746, bias: -0.024489299024421273}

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
    t_init: 0.7616402605289868
    learning_rates: {upper_body: 0.1579445994423698, inter_leg: 0.03753908596251519, stance_knee: 0.725849994823285, swing_knee: 0.013197808585795192, stance_ankle: 0.03382107033593189, swing_ankle: 0.2056875852578558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.319143019772852, dphi_b: 2.2586753652863547, bias: 0.7959563544447007}
      inter_leg: {phi_il: -1.7758329181248342, dphi_il: -0.8325463915567188, bias: 0.9771400354451193}
      stance_knee: {phi_k_st: -2.2909253213508367, dphi_k_st: -2.2292073933200554, bias: 2.4058823313465387}
      swing_knee: {phi_k_sw: -0.02306023997925216, dphi_k_sw: -0.24423943453996746, bias: 0.04707843099162795}
      stance_ankle: {phi_a_st: -3.1952605099737026, dphi_a_st: -0.0054096463193922875, bias: -0.4717521536054363}
      swing_ankle: {phi_a_sw: -0.2963015905760912, dphi_a_sw: -0.14020447783994397, bias: 0.10132863267702866}
    init:
      upper_body: {phi_b: -1.2298698410115274, dphi_b: 0.9737518175535255, bias: -0.028057065907004523}
      inter_leg: {phi_il: -0.10839427618214353, dphi_il: 0.23570236564182004, bias: 0.09101537116221206}
      stance_knee: {phi_k_st: 0.6946998684380137, dphi_k_st: -0.024058387836648976, bias: -0.006590371094594047}
      swing_knee: {phi_k_sw: -0.06281488834960651, dphi_k_sw: -0.3759039800168485, bias: 0.1324772488775969}
      stance_ankle: {phi_a_st: -0.10244596609456319, dphi_a_st: -0.40999545500836226, bias: 0.7519105908794609}
      swing_ankle: {phi_a_sw: -0.017203284798479712, dphi_a_sw: 0.30070129832865133, bias: -0.027602687953794284}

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
    t_init: 0.8233040552630773
    learning_rates: {upper_body: 0.1798097825089395, inter_leg: 0.02539271360457926, stance_knee: 0.07600402458272867, swing_knee: 0.131769551082112, stance_ankle: 0.054644430568060794, swing_ankle: 0.15540930585115853}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3005639290988205, dphi_b: 2.245676958288457, bias: 0.7330949327935051}
      inter_leg: {phi_il: -1.7973106681314297, dphi_il: -0.8584818060185234, bias: 0.9629312606280113}
      stance_knee: {phi_k_st: -2.2192201077917795, dphi_k_st: -2.1226736224264773, bias: 2.3022820100193466}
      swing_knee: {phi_k_sw: -0.0014232776982350424, dphi_k_sw: -0.2286623872165949, bias: 0.060223384337348314}
      stance_ankle: {phi_a_st: -3.1638213121973107, dphi_a_st: -0.023484593106849003, bias: -0.47925352212902367}
      swing_ankle: {phi_a_sw: -0.3115605010804674, dphi_a_sw: -0.16508918950656176, bias: 0.1022436688718168}
    init:
      upper_body: {phi_b: -1.1310168278962913, dphi_b: 0.9616520189737274, bias: -0.033608649821787434}
      inter_leg: {phi_il: -0.09248430083941873, dphi_il: 0.315476735742043, bias: 0.07361728846202195}
      stance_knee: {phi_k_st: 0.5489850294772182, dphi_k_st: 0.018446131749515385, bias: 0.0898343238887862}
      swing_knee: {phi_k_sw: -0.07110833959040257, dphi_k_sw: -0.35890834628075513, bias: 0.16686726743367988}
      stance_ankle: {phi_a_st: -0.0482300582016235, dphi_a_st: -0.45819818913900806, bias: 0.7802209124840875}
      swing_ankle: {phi_a_sw: 0.017730131483116925, dphi_a_sw: 0.3310949272585958, bias: -0.045977778127198755}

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
    t_init: 0.8370771206965119
    learning_rates: {upper_body: 0.0024257475551430763, inter_leg: 0.10355476699609753, stance_knee: 0.8522790671908798, swing_knee: 0.07980147204449181, stance_ankle: 0.12383067986689493, swing_ankle: 0.19195733335466864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3238879899735114, dphi_b: 2.2626539857919026, bias: 0.8012114116452295}
      inter_leg: {phi_il: -1.7811672457209107, dphi_il: -0.7771572666344143, bias: 0.9518314175762916}
      stance_knee: {phi_k_st: -2.2941073449614757, dphi_k_st: -2.2251668379140863, bias: 2.3452058750253943}
      swing_knee: {phi_k_sw: -0.02242047234481752, dphi_k_sw: -0.25218229577057155, bias: 0.06342512872756886}
      stance_ankle: {phi_a_st: -3.1722471504629115, dphi_a_st: -0.005598372345768099, bias: -0.4652170922232098}
      swing_ankle: {phi_a_sw: -0.25726473981494236, dphi_a_sw: -0.14868078115110947, bias: 0.0783257902161622}
    init:
      upper_body: {phi_b: -1.2317316139410177, dphi_b: 0.9689285579874126, bias: -0.025876995597617483}
      inter_leg: {phi_il: -0.11286504125582389, dphi_il: 0.21513675092264428, bias: 0.027338912249557104}
      stance_knee: {phi_k_st: 0.7310836870711492, dphi_k_st: -0.01767817804280518, bias: 0.003598850270204127}
      swing_knee: {phi_k_sw: -0.06623637468106672, dphi_k_sw: -0.3761980205601629, bias: 0.19160595176476394}
      stance_ankle: {phi_a_st: -0.03329065847215574, dphi_a_st: -0.4105810787420079, bias: 0.7386100261752715}
      swing_ankle: {phi_a_sw: 0.010078370287343005, dphi_a_sw: 0.31361475276690476, bias: -0.03121064767884811}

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
    t_init: 0.7876869584967929
    learning_rates: {upper_body: 0.2375909385202666, inter_leg: 0.1489463365035273, stance_knee: 0.3435349149134729, swing_knee: 0.061503896393680244, stance_ankle: 0.22723471977017903, swing_ankle: 0.2633875689539601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3191908488062727, dphi_b: 2.2348004612773624, bias: 0.7591659963563}
      inter_leg: {phi_il: -1.7871122032907396, dphi_il: -0.8701402073848608, bias: 0.9528133717601762}
      stance_knee: {phi_k_st: -2.2525060196893367, dphi_k_st: -2.306000156694489, bias: 2.2765331938016353}
      swing_knee: {phi_k_sw: -0.016386188609888504, dphi_k_sw: -0.2593960981978867, bias: 0.058254561831684586}
      stance_ankle: {phi_a_st: -3.1591657108046256, dphi_a_st: -0.03438431226695152, bias: -0.41756539613978333}
      swing_ankle: {phi_a_sw: -0.2879287890876381, dphi_a_sw: -0.16794750327090135, bias: 0.06086935273228751}
    init:
      upper_body: {phi_b: -1.1195014586109628, dphi_b: 0.9478149686796871, bias: -0.002843159996210695}
      inter_leg: {phi_il: -0.10907528639277264, dphi_il: 0.3159870121356452, bias: 0.07939123715982896}
      stance_knee: {phi_k_st: 0.7021314082615281, dphi_k_st: 0.03736331687353068, bias: 0.11478293646967132}
      swing_knee: {phi_k_sw: -0.06285891663122115, dphi_k_sw: -0.38313966480450273, bias: 0.19244299094140968}
      stance_ankle: {phi_a_st: -0.0013381443020782438, dphi_a_st: -0.3878255530954352, bias: 0.8229653830568048}
      swing_ankle: {phi_a_sw: -0.008520682431820914, dphi_a_sw: 0.29833487322803276, bias: -0.014254914817819908}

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
    t_init: 0.8795792575923439
    learning_rates: {upper_body: 0.1619689194007934, inter_leg: 0.12752651348312627, stance_knee: 0.01914952224817339, swing_knee: 0.11510175255266998, stance_ankle: 0.17351177149684024, swing_ankle: 0.14325334697986558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3109749018564973, dphi_b: 2.252039239791535, bias: 0.7832454637534685}
      inter_leg: {phi_il: -1.7723689745791824, dphi_il: -0.8675158202421859, bias: 0.9486895930827393}
      stance_knee: {phi_k_st: -2.399860335207862, dphi_k_st: -2.2646358794951915, bias: 2.439165845182007}
      swing_knee: {phi_k_sw: 0.014184184454090362, dphi_k_sw: -0.2602495367122281, bias: 0.05808311810281856}
      stance_ankle: {phi_a_st: -3.1867138741571943, dphi_a_st: -0.023594425665550006, bias: -0.47908071250305334}
      swing_ankle: {phi_a_sw: -0.2249244312276143, dphi_a_sw: -0.16461833055246622, bias: 0.05515786471917003}
    init:
      upper_body: {phi_b: -1.1528924320045892, dphi_b: 0.9815153688425724, bias: -0.043136134358412084}
      inter_leg: {phi_il: -0.10059624220548186, dphi_il: 0.32075818318790644, bias: 0.06575500088814266}
      stance_knee: {phi_k_st: 0.26275497147811144, dphi_k_st: 0.44920883249772103, bias: 0.011002856078086319}
      swing_knee: {phi_k_sw: -0.07063648368677396, dphi_k_sw: -0.372194892950776, bias: 0.15936052672496476}
      stance_ankle: {phi_a_st: -0.023341636350540568, dphi_a_st: -0.40855890416630575, bias: 0.742307210113594}
      swing_ankle: {phi_a_sw: 0.0017198453040518733, dphi_a_sw: 0.33432043198123695, bias: -0.05287839081596993}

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
    t_init: 0.7760621356716242
    learning_rates: {upper_body: 0.048990704486706865, inter_leg: 0.18541172003690704, stance_knee: 0.20464153078324704, swing_knee: 0.050368335254786976, stance_ankle: 0.139846372017161, swing_ankle: 0.4019666395779825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3011514456277864, dphi_b: 2.260386274876114, bias: 0.8040257171336198}
      inter_leg: {phi_il: -1.7592455668130553, dphi_il: -0.8152370764340773, bias: 0.979115619389328}
      stance_knee: {phi_k_st: -2.254720356262944, dphi_k_st: -2.2571907190686744, bias: 2.3120974095322815}
      swing_knee: {phi_k_sw: -0.0267896186437492, dphi_k_sw: -0.23126570187348194, bias: 0.07721421214028151}
      stance_ankle: {phi_a_st: -3.161044199246596, dphi_a_st: -0.030850973348322396, bias: -0.4351087799321193}
      swing_ankle: {phi_a_sw: -0.31408347025841377, dphi_a_sw: -0.16253558250635966, bias: 0.05732215745790472}
    init:
      upper_body: {phi_b: -1.2559940434194965, dphi_b: 0.9614640054417054, bias: -0.026488530875198264}
      inter_leg: {phi_il: -0.12520126976741608, dphi_il: 0.30817216771616324, bias: 0.1146764004758807}
      stance_knee: {phi_k_st: 0.31708046463924516, dphi_k_st: -0.0014280668347707304, bias: -0.012856087412482994}
      swing_knee: {phi_k_sw: -0.05380158394841908, dphi_k_sw: -0.3765708007538212, bias: 0.2091384317488625}
      stance_ankle: {phi_a_st: -0.05390848190602122, dphi_a_st: -0.4426262634097508, bias: 0.823204295946675}
      swing_ankle: {phi_a_sw: 0.023030337942189717, dphi_a_sw: 0.33238458200837917, bias: -0.020016295154965606}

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
    t_init: 0.8773190675536717
    learning_rates: {upper_body: 0.07911427550637132, inter_leg: 0.13662572293161823, stance_knee: 0.31773884758422466, swing_knee: 0.28183485448490514, stance_ankle: 0.07542091489210188, swing_ankle: 0.12835967099987566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3070233167970295, dphi_b: 2.2385421177996085, bias: 0.7939418352634289}
      inter_leg: {phi_il: -1.7101300655433342, dphi_il: -0.8770033307883922, bias: 0.9750608951397677}
      stance_knee: {phi_k_st: -2.3663157637811465, dphi_k_st: -2.5450090087973978, bias: 2.3897688421243615}
      swing_knee: {phi_k_sw: 0.0065475139843504775, dphi_k_sw: -0.26386518176626506, bias: 0.06760655347616881}
      stance_ankle: {phi_a_st: -3.225244028509557, dphi_a_st: -0.01641449271210563, bias: -0.48084972364786077}
      swing_ankle: {phi_a_sw: -0.3169877673080301, dphi_a_sw: -0.20159646736016215, bias: 0.07015609764017153}
    init:
      upper_body: {phi_b: -1.2565166257592757, dphi_b: 0.9833866427101086, bias: -0.030957578831917677}
      inter_leg: {phi_il: -0.18149251544950368, dphi_il: 0.3065558763512954, bias: 0.07462846770160714}
      stance_knee: {phi_k_st: 0.3757825704750243, dphi_k_st: 0.3961396122261573, bias: 0.029693924247912912}
      swing_knee: {phi_k_sw: -0.07310267756557005, dphi_k_sw: -0.35251048730442436, bias: 0.23816096957095662}
      stance_ankle: {phi_a_st: -0.16394140334936377, dphi_a_st: -0.41610167166029566, bias: 0.7967921337389615}
      swing_ankle: {phi_a_sw: 0.04209420178306588, dphi_a_sw: 0.3211646168383859, bias: -0.013041128654166897}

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
    t_init: 0.8714769399898247
    learning_rates: {upper_body: 0.14174874715964106, inter_leg: 0.09636773519315076, stance_knee: 0.1537544041422752, swing_knee: 0.12375359751516879, stance_ankle: 0.10656884824558555, swing_ankle: 0.15651329964048}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2909050919789835, dphi_b: 2.280736664437869, bias: 0.7956159491268725}
      inter_leg: {phi_il: -1.7549383488953894, dphi_il: -0.7513622491566803, bias: 0.9600895348196882}
      stance_knee: {phi_k_st: -2.2670285976150044, dphi_k_st: -2.581686099260704, bias: 2.27947033355206}
      swing_knee: {phi_k_sw: 0.0013230439629941413, dphi_k_sw: -0.23554551772223728, bias: 0.06810960247786293}
      stance_ankle: {phi_a_st: -3.1906635942828983, dphi_a_st: -0.0019316903957797972, bias: -0.4834560591281874}
      swing_ankle: {phi_a_sw: -0.23572799703261269, dphi_a_sw: -0.15605240221429165, bias: 0.0962564730921274}
    init:
      upper_body: {phi_b: -1.1466353599233547, dphi_b: 0.9723848682089538, bias: -0.04743965243887563}
      inter_leg: {phi_il: -0.10770263705167243, dphi_il: 0.27163867221478716, bias: 0.10998023623698192}
      stance_knee: {phi_k_st: 0.2876504120328689, dphi_k_st: 0.4110010742242846, bias: -0.027831651062191994}
      swing_knee: {phi_k_sw: -0.0644141265776295, dphi_k_sw: -0.3631928468555062, bias: 0.20842187623554345}
      stance_ankle: {phi_a_st: -0.029659956549300873, dphi_a_st: -0.4213295901177015, bias: 0.7735187927650853}
      swing_ankle: {phi_a_sw: 0.02147898855847091, dphi_a_sw: 0.3337874593059084, bias: -0.05426813398953075}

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
    t_init: 0.7676192859967604
    learning_rates: {upper_body: 0.050130231121207236, inter_leg: 0.18934182161314475, stance_knee: 0.21025548001886102, swing_knee: 0.04834857891570842, stance_ankle: 0.20439339674889292, swing_ankle: 0.22582913164906956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2953353707521738, dphi_b: 2.263313551944423, bias: 0.801297336438187}
      inter_leg: {phi_il: -1.774957727680459, dphi_il: -0.8588782257120012, bias: 0.9913800743090921}
      stance_knee: {phi_k_st: -2.268702417823769, dphi_k_st: -2.2793989428482746, bias: 2.3199364168833227}
      swing_knee: {phi_k_sw: 0.007623571647682532, dphi_k_sw: -0.23360104849264457, bias: 0.06639492641316504}
      stance_ankle: {phi_a_st: -3.1531194430212612, dphi_a_st: -0.0415009222240323, bias: -0.44735380203257097}
      swing_ankle: {phi_a_sw: -0.29537404231732106, dphi_a_sw: -0.10987390484501985, bias: 0.08199765983027085}
    init:
      upper_body: {phi_b: -1.1412019464824747, dphi_b: 0.9628015445729025, bias: -0.02408683059053768}
      inter_leg: {phi_il: -0.12636615436146048, dphi_il: 0.31103187822645423, bias: 0.10529627824768706}
      stance_knee: {phi_k_st: 0.2899075860022965, dphi_k_st: 0.006924470376631768, bias: 0.08112606729654051}
      swing_knee: {phi_k_sw: -0.04227390019609659, dphi_k_sw: -0.3808305707597134, bias: 0.16027216994224242}
      stance_ankle: {phi_a_st: -0.04424872818975689, dphi_a_st: -0.4100319136509878, bias: 0.8321513945899369}
      swing_ankle: {phi_a_sw: -0.009114254289437166, dphi_a_sw: 0.31543287220029953, bias: -0.05253016325520348}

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
    t_init: 0.6976265240108062
    learning_rates: {upper_body: 0.325926762885254, inter_leg: 0.20455867699611868, stance_knee: 0.10030291422131433, swing_knee: 0.08394140611622414, stance_ankle: 0.10274374774938215, swing_ankle: 0.15495609965006887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.321793636952678, dphi_b: 2.2428621479719775, bias: 0.7911855656878977}
      inter_leg: {phi_il: -1.7623977775582114, dphi_il: -0.8746495456822241, bias: 0.9554945578637987}
      stance_knee: {phi_k_st: -2.2746533024542694, dphi_k_st: -2.146982400298801, bias: 2.299179382487447}
      swing_knee: {phi_k_sw: -0.02197607723552391, dphi_k_sw: -0.24438395089048096, bias: 0.059529340783556615}
      stance_ankle: {phi_a_st: -3.14320466570473, dphi_a_st: 0.02298815300000214, bias: -0.49268614624355195}
      swing_ankle: {phi_a_sw: -0.3330010961074846, dphi_a_sw: -0.1914733119431119, bias: 0.08519206264707592}
    init:
      upper_body: {phi_b: -1.102509430293138, dphi_b: 1.0032911791081307, bias: -0.049961408511040514}
      inter_leg: {phi_il: -0.1137867401540499, dphi_il: 0.3283958633038983, bias: 0.09910557005005943}
      stance_knee: {phi_k_st: 0.2722319932221717, dphi_k_st: 0.11326442212853682, bias: 0.08508150774742927}
      swing_knee: {phi_k_sw: -0.031541825286168355, dphi_k_sw: -0.38240480851955083, bias: 0.1595241272750852}
      stance_ankle: {phi_a_st: -0.05811708905012655, dphi_a_st: -0.4251390170265136, bias: 0.7531180555315796}
      swing_ankle: {phi_a_sw: 0.01870430910351053, dphi_a_sw: 0.31519680834427655, bias: -0.05164981074146658}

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
    t_init: 0.7014284498951904
    learning_rates: {upper_body: 0.022588726519876177, inter_leg: 0.24332303647757353, stance_knee: 0.28455581503378824, swing_knee: 0.024346951964086025, stance_ankle: 0.24425777847679014, swing_ankle: 0.26311791282522395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.294535352034236, dphi_b: 2.2901529048696845, bias: 0.7768266524905939}
      inter_leg: {phi_il: -1.7813024586592503, dphi_il: -0.8612457334815061, bias: 0.958707039603777}
      stance_knee: {phi_k_st: -2.2935183496589358, dphi_k_st: -2.2619143951915732, bias: 2.352954398224059}
      swing_knee: {phi_k_sw: -0.0005711187786590156, dphi_k_sw: -0.24929532636000085, bias: 0.06183112709542241}
      stance_ankle: {phi_a_st: -3.1439637262372506, dphi_a_st: -0.031010908897720398, bias: -0.4561721867938371}
      swing_ankle: {phi_a_sw: -0.30949032816364375, dphi_a_sw: -0.09194108295898612, bias: 0.09317241286452096}
    init:
      upper_body: {phi_b: -1.1451441544205894, dphi_b: 0.7822267476963776, bias: -0.021710616808668055}
      inter_leg: {phi_il: -0.06397938585691262, dphi_il: 0.30695921456095476, bias: 0.055932821574591216}
      stance_knee: {phi_k_st: 0.28296031082383544, dphi_k_st: -0.03949538047642716, bias: 0.1207660311903997}
      swing_knee: {phi_k_sw: -0.02330636289596055, dphi_k_sw: -0.3869572635409791, bias: 0.15755877190898043}
      stance_ankle: {phi_a_st: -0.0197951726504823, dphi_a_st: -0.3959422429725114, bias: 0.852198694422992}
      swing_ankle: {phi_a_sw: 0.013118393962595691, dphi_a_sw: 0.33354022192162003, bias: -0.055735158618291175}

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
    t_init: 0.8733309065573749
    learning_rates: {upper_body: 0.17826283857722597, inter_leg: 0.13127600735114775, stance_knee: 0.06838329787022687, swing_knee: 0.0294042677398125, stance_ankle: 0.006369360177887834, swing_ankle: 0.11529732894971738}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3096190465540867, dphi_b: 2.294195529092747, bias: 0.7929853190897784}
      inter_leg: {phi_il: -1.7969933962436313, dphi_il: -0.8662930732635339, bias: 0.9659911867128866}
      stance_knee: {phi_k_st: -2.329948297139083, dphi_k_st: -2.044877016808846, bias: 2.327895952402727}
      swing_knee: {phi_k_sw: 0.015657504400404594, dphi_k_sw: -0.2391123580243676, bias: 0.08012495196853106}
      stance_ankle: {phi_a_st: -3.159745180402131, dphi_a_st: -0.01101507927031135, bias: -0.5014189772234763}
      swing_ankle: {phi_a_sw: -0.2319975145270911, dphi_a_sw: -0.13025071450069958, bias: 0.08414750408251045}
    init:
      upper_body: {phi_b: -1.126633882233073, dphi_b: 0.7757038054978919, bias: -0.03596087622063102}
      inter_leg: {phi_il: -0.11897438842328713, dphi_il: 0.2979264251924046, bias: 0.11109651212743758}
      stance_knee: {phi_k_st: 0.29640451012050656, dphi_k_st: 0.03885003949394639, bias: 0.08442610133462898}
      swing_knee: {phi_k_sw: -0.05364549508365164, dphi_k_sw: -0.36212994440671686, bias: 0.20912547894806044}
      stance_ankle: {phi_a_st: -0.05140953572314861, dphi_a_st: -0.4238504724087775, bias: 0.7448712463866597}
      swing_ankle: {phi_a_sw: 0.021069085672221488, dphi_a_sw: 0.32726579832884933, bias: -0.05021136600061461}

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
    t_init: 0.8538989278910368
    learning_rates: {upper_body: 0.07510997660939144, inter_leg: 0.2745195275259011, stance_knee: 0.00932595757423631, swing_knee: 0.15895891177110638, stance_ankle: 0.09720025850723042, swing_ankle: 0.2947121684143498}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3044087019211381, dphi_b: 2.26375125894999, bias: 0.7651643292897357}
      inter_leg: {phi_il: -1.804200799344335, dphi_il: -0.8635104021029173, bias: 0.9855454125870222}
      stance_knee: {phi_k_st: -2.2565019741029344, dphi_k_st: -2.558375199221889, bias: 2.3422705537724697}
      swing_knee: {phi_k_sw: -0.01631305539410013, dphi_k_sw: -0.24002391836038037, bias: 0.050409331596191806}
      stance_ankle: {phi_a_st: -3.1397146403441325, dphi_a_st: 0.01925655139210114, bias: -0.5000725952313334}
      swing_ankle: {phi_a_sw: -0.3281334294688328, dphi_a_sw: -0.20275518435577033, bias: 0.10068384274291138}
    init:
      upper_body: {phi_b: -1.1384153046575294, dphi_b: 0.9535472787129001, bias: -0.04896783426456288}
      inter_leg: {phi_il: -0.1130348445232749, dphi_il: 0.29495106284910005, bias: 0.09507237855363478}
      stance_knee: {phi_k_st: 0.27624578743843153, dphi_k_st: 0.384166485641908, bias: 0.05505258958155858}
      swing_knee: {phi_k_sw: -0.022866712981996135, dphi_k_sw: -0.38928266979762877, bias: 0.15466616453441473}
      stance_ankle: {phi_a_st: -0.07341623119392297, dphi_a_st: -0.43417849986945134, bias: 0.7492616218307384}
      swing_ankle: {phi_a_sw: 0.01982392683920972, dphi_a_sw: 0.34376035610747396, bias: -0.02493881938941685}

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
    t_init: 0.8305179938749135
    learning_rates: {upper_body: 0.015441581821590625, inter_leg: 0.17286440765657463, stance_knee: 0.21472776592242848, swing_knee: 0.17268953639537823, stance_ankle: 0.2806728799028964, swing_ankle: 0.01569684488341766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.2829479033735307, dphi_b: 2.2337056276798704, bias: 0.8204130062553576}
      inter_leg: {phi_il: -1.7946835394591385, dphi_il: -0.8626042139140815, bias: 0.9831219476895917}
      stance_knee: {phi_k_st: -2.292579488550208, dphi_k_st: -2.24672778343896, bias: 2.33836638691504}
      swing_knee: {phi_k_sw: -0.028380471377549756, dphi_k_sw: -0.24556611300798106, bias: 0.0721958285523746}
      stance_ankle: {phi_a_st: -3.2077137225972727, dphi_a_st: -0.05639225065594823, bias: -0.4912856534285706}
      swing_ankle: {phi_a_sw: -0.2228287826670664, dphi_a_sw: -0.13484077758117965, bias: 0.03808059784902115}
    init:
      upper_body: {phi_b: -1.1583841918475657, dphi_b: 0.9462981361792394, bias: -0.0605656001959243}
      inter_leg: {phi_il: -0.10085147793904521, dphi_il: 0.318060367785906, bias: 0.1227137613156408}
      stance_knee: {phi_k_st: 0.5523134223071026, dphi_k_st: 0.025818412460477492, bias: 0.1343926582979569}
      swing_knee: {phi_k_sw: -0.04959006017452325, dphi_k_sw: -0.3933592517950723, bias: 0.14930996537142424}
      stance_ankle: {phi_a_st: -0.18993914725086605, dphi_a_st: -0.408808862989171, bias: 0.736590175457623}
      swing_ankle: {phi_a_sw: 0.03175417152504738, dphi_a_sw: 0.34975315635942567, bias: -0.036913934010102144}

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
    t_init: 0.8682235793803683
    learning_rates: {upper_body: 0.023095337930269914, inter_leg: 0.19116926662851186, stance_knee: 0.06037785895795872, swing_knee: 0.002049999263111262, stance_ankle: 0.2857083182549498, swing_ankle: 0.1996550872575617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3206796974060142, dphi_b: 2.27794070881341, bias: 0.7799004722386966}
      inter_leg: {phi_il: -1.774734706591803, dphi_il: -0.887885111320581, bias: 0.9385479894075358}
      stance_knee: {phi_k_st: -2.2628217976346585, dphi_k_st: -2.5497068513233643, bias: 2.297222624307648}
      swing_knee: {phi_k_sw: -0.026642288392277263, dphi_k_sw: -0.26335149398443125, bias: 0.07426206911797442}
      stance_ankle: {phi_a_st: -3.144758281328335, dphi_a_st: -0.08853794125546183, bias: -0.44745644446987715}
      swing_ankle: {phi_a_sw: -0.32693485408073536, dphi_a_sw: -0.1406801841042389, bias: 0.10319510246558394}
    init:
      upper_body: {phi_b: -1.1512236252781116, dphi_b: 0.9439893447659394, bias: -0.023560187617259754}
      inter_leg: {phi_il: -0.07790309636662543, dphi_il: 0.2921708565162088, bias: 0.08450648905358094}
      stance_knee: {phi_k_st: 0.555104534248422, dphi_k_st: 0.3570868015654635, bias: 0.005107389035192328}
      swing_knee: {phi_k_sw: -0.053631115782580965, dphi_k_sw: -0.3493151560016492, bias: 0.19857639945030903}
      stance_ankle: {phi_a_st: -0.0965991382274203, dphi_a_st: -0.4482222002529488, bias: 0.7934869125223853}
      swing_ankle: {phi_a_sw: -0.0017557238084803602, dphi_a_sw: 0.29229589650903776, bias: -0.036673458482309615}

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
    t_init: 0.7286450210162208
    learning_rates: {upper_body: 0.20018143115336254, inter_leg: 0.28603372631692286, stance_knee: 0.24054150361614549, swing_knee: 0.0016296350280609224, stance_ankle: 0.30602422727275597, swing_ankle: 0.25730091353712115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3022191834507515, dphi_b: 2.2522525469710746, bias: 0.8012164960779475}
      inter_leg: {phi_il: -1.7942299121250227, dphi_il: -0.8673425378687919, bias: 0.9267770751315676}
      stance_knee: {phi_k_st: -2.27463365048793, dphi_k_st: -2.583664596977354, bias: 2.293217066490025}
      swing_knee: {phi_k_sw: -0.02771744060189373, dphi_k_sw: -0.2651150013149799, bias: 0.08202511263269811}
      stance_ankle: {phi_a_st: -3.131434994837295, dphi_a_st: -0.09080633072046146, bias: -0.5012104672049477}
      swing_ankle: {phi_a_sw: -0.2769153579499154, dphi_a_sw: -0.20772896840234906, bias: 0.08870883262863156}
    init:
      upper_body: {phi_b: -1.1725790328626884, dphi_b: 0.9265756206557555, bias: -0.044248751617516194}
      inter_leg: {phi_il: -0.10469126580538506, dphi_il: 0.359171329920242, bias: 0.04884418172752118}
      stance_knee: {phi_k_st: 0.3133359801426765, dphi_k_st: 0.40862540428923066, bias: 0.03486310733873062}
      swing_knee: {phi_k_sw: -0.05494713574539363, dphi_k_sw: -0.3485888712268363, bias: 0.19968462054443398}
      stance_ankle: {phi_a_st: -0.005574504585553193, dphi_a_st: -0.4537296009418648, bias: 0.8074903223420337}
      swing_ankle: {phi_a_sw: 0.048841588133970916, dphi_a_sw: 0.347877488298811, bias: -0.05059386037980368}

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
    t_init: 0.7333965605739151
    learning_rates: {upper_body: 0.028228164353708143, inter_leg: 0.08469899242718681, stance_knee: 0.021915374147738746, swing_knee: 0.03215593385538715, stance_ankle: 0.10306543652995459, swing_ankle: 0.20978520938264333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3066900314107048, dphi_b: 2.247465218806258, bias: 0.8032456853748271}
      inter_leg: {phi_il: -1.7603619595740219, dphi_il: -0.8716086836041563, bias: 0.9413533506214345}
      stance_knee: {phi_k_st: -2.2495909060021377, dphi_k_st: -2.3677940506325266, bias: 2.296975241997534}
      swing_knee: {phi_k_sw: -0.046543135868737304, dphi_k_sw: -0.2593505179953363, bias: 0.07341753024974912}
      stance_ankle: {phi_a_st: -3.2230488473798027, dphi_a_st: -0.08233626175387117, bias: -0.5015480432272866}
      swing_ankle: {phi_a_sw: -0.24679848989457093, dphi_a_sw: -0.21038546087313068, bias: 0.0650688058083883}
    init:
      upper_body: {phi_b: -1.1361511260486474, dphi_b: 0.943717052501791, bias: -0.05808964259080128}
      inter_leg: {phi_il: -0.10808867242814219, dphi_il: 0.30454871176734666, bias: 0.07029149260412737}
      stance_knee: {phi_k_st: 0.7527895282798391, dphi_k_st: 0.3220306257131258, bias: 0.0054273877184472935}
      swing_knee: {phi_k_sw: -0.037959453197372366, dphi_k_sw: -0.3837829428367466, bias: 0.20747207508442186}
      stance_ankle: {phi_a_st: -0.20833420670791925, dphi_a_st: -0.44891461274731087, bias: 0.7469113283121773}
      swing_ankle: {phi_a_sw: 0.04132394471075673, dphi_a_sw: 0.32276513165394194, bias: -0.06565531072510485}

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
    t_init: 0.8598561819103929
    learning_rates: {upper_body: 0.0690696131702744, inter_leg: 0.15329653581239153, stance_knee: 0.027831480818530804, swing_knee: 0.3316025511403689, stance_ankle: 0.2274591157070876, swing_ankle: 0.02053068199483782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.302621476168981, dphi_b: 2.2875285185311838, bias: 0.8001849900722298}
      inter_leg: {phi_il: -1.7577438339947602, dphi_il: -0.8548628008510383, bias: 0.9699823885865207}
      stance_knee: {phi_k_st: -2.2838422523606785, dphi_k_st: -2.236591043070287, bias: 2.335955096765338}
      swing_knee: {phi_k_sw: -6.917748715099328e-05, dphi_k_sw: -0.22479776325463027, bias: 0.04667800259906034}
      stance_ankle: {phi_a_st: -3.139536122321246, dphi_a_st: -0.0298073327297313, bias: -0.4552090314201751}
      swing_ankle: {phi_a_sw: -0.2727278148546131, dphi_a_sw: -0.2738739889209667, bias: 0.10526197042022524}
    init:
      upper_body: {phi_b: -1.1383040963181295, dphi_b: 0.9645561511604607, bias: -0.05177945970882897}
      inter_leg: {phi_il: -0.09456790919272516, dphi_il: 0.31558821958424943, bias: 0.09974907465834904}
      stance_knee: {phi_k_st: 0.5149751361572759, dphi_k_st: 0.011817011922786926, bias: 0.07775403343950228}
      swing_knee: {phi_k_sw: -0.06289638110309645, dphi_k_sw: -0.3960222591041818, bias: 0.22331397571726672}
      stance_ankle: {phi_a_st: -0.07807336020059354, dphi_a_st: -0.43441150810663426, bias: 0.7048017986287197}
      swing_ankle: {phi_a_sw: 0.054905507080886984, dphi_a_sw: 0.33678161567294346, bias: -0.04538388647211164}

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
    t_init: 0.8910929284330265
    learning_rates: {upper_body: 0.0673885362488762, inter_leg: 0.25912682427207523, stance_knee: 0.09668989982703473, swing_knee: 0.002823622478381055, stance_ankle: 0.028527267811640333, swing_ankle: 0.018961568955417837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3083201286925745, dphi_b: 2.248244443960825, bias: 0.7980816468287337}
      inter_leg: {phi_il: -1.7590311507717364, dphi_il: -0.7873299752354584, bias: 0.9491468945439331}
      stance_knee: {phi_k_st: -2.2654782821332624, dphi_k_st: -2.228768262800858, bias: 2.288932366005854}
      swing_knee: {phi_k_sw: -0.026183641391199074, dphi_k_sw: -0.24229818358867394, bias: 0.06900118961283083}
      stance_ankle: {phi_a_st: -3.1463932988475003, dphi_a_st: -0.04117663242283492, bias: -0.4452037167475908}
      swing_ankle: {phi_a_sw: -0.27138797408684334, dphi_a_sw: -0.2651991841998613, bias: 0.05570938773557242}
    init:
      upper_body: {phi_b: -1.12835611576523, dphi_b: 0.743521177644518, bias: -0.054341155263360176}
      inter_leg: {phi_il: -0.10082972198271478, dphi_il: 0.1855161573225417, bias: 0.13281454723262726}
      stance_knee: {phi_k_st: 0.32642384966671695, dphi_k_st: 0.00969329822606968, bias: -0.04473874534434437}
      swing_knee: {phi_k_sw: -0.04993599697813238, dphi_k_sw: -0.37874215795033706, bias: 0.20434838301893862}
      stance_ankle: {phi_a_st: -0.00046992353722092, dphi_a_st: -0.4239400306683141, bias: 0.6959988040294502}
      swing_ankle: {phi_a_sw: 0.060167081099328154, dphi_a_sw: 0.3334421307094756, bias: -0.044173352720422485}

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
    t_init: 0.7099493820347039
    learning_rates: {upper_body: 0.19239695099323534, inter_leg: 0.15329653581239153, stance_knee: 0.020294280292896347, swing_knee: 0.04786499754525441, stance_ankle: 0.2274591157070876, swing_ankle: 0.02053068199483782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.289184708372887, dphi_b: 2.2875285185311838, bias: 0.7974102881106788}
      inter_leg: {phi_il: -1.731571592640894, dphi_il: -0.8521673118839455, bias: 0.9654974606932339}
      stance_knee: {phi_k_st: -2.2838422523606785, dphi_k_st: -2.048080714606462, bias: 2.321793476475669}
      swing_knee: {phi_k_sw: -0.0451942448784436, dphi_k_sw: -0.22479776325463027, bias: 0.07099811652433928}
      stance_ankle: {phi_a_st: -3.1360555011874403, dphi_a_st: -0.0298073327297313, bias: -0.47449305046696455}
      swing_ankle: {phi_a_sw: -0.25141388956135785, dphi_a_sw: -0.2738739889209667, bias: 0.06822827786511985}
    init:
      upper_body: {phi_b: -1.1454917527277706, dphi_b: 0.9645561511604607, bias: -0.006936408502551242}
      inter_leg: {phi_il: -0.10718061667621012, dphi_il: 0.309273992393893, bias: 0.07831762600087025}
      stance_knee: {phi_k_st: 0.5149751361572759, dphi_k_st: 0.03583943644164508, bias: 0.08338986520744718}
      swing_knee: {phi_k_sw: -0.06991885937353692, dphi_k_sw: -0.3960222591041818, bias: 0.20505552547158562}
      stance_ankle: {phi_a_st: -0.03976706008156248, dphi_a_st: -0.43441150810663426, bias: 0.7881831825256246}
      swing_ankle: {phi_a_sw: 0.05124429943806669, dphi_a_sw: 0.33678161567294346, bias: -0.03766993107369957}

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
    t_init: 0.7974662875720904
    learning_rates: {upper_body: 0.06846491343377742, inter_leg: 0.14922062779626769, stance_knee: 0.04621975636259221, swing_knee: 0.09103934302248304, stance_ankle: 0.3942686135880679, swing_ankle: 0.16057344609113963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.31146375121469, dphi_b: 2.249102750119527, bias: 0.7815863707145104}
      inter_leg: {phi_il: -1.7785897909673576, dphi_il: -0.8498429319961164, bias: 0.9571878893272259}
      stance_knee: {phi_k_st: -2.2535273772621713, dphi_k_st: -2.53802962152427, bias: 2.3256735683140457}
      swing_knee: {phi_k_sw: -0.03989346849012116, dphi_k_sw: -0.24880565449278952, bias: 0.06135931925648227}
      stance_ankle: {phi_a_st: -3.1481322608862943, dphi_a_st: -0.024886110569502365, bias: -0.5276494641974931}
      swing_ankle: {phi_a_sw: -0.253934033633875, dphi_a_sw: -0.19309619721553747, bias: 0.06556613506909212}
    init:
      upper_body: {phi_b: -1.1466160975049189, dphi_b: 0.9484717380516474, bias: -0.030271984647215547}
      inter_leg: {phi_il: -0.09085540326228954, dphi_il: 0.3435004428251568, bias: 0.05362488751804249}
      stance_knee: {phi_k_st: 0.29516846895106075, dphi_k_st: 0.34683646359559706, bias: 0.07225040124118322}
      swing_knee: {phi_k_sw: -0.04867783602109325, dphi_k_sw: -0.3374838205400624, bias: 0.19423709329470007}
      stance_ankle: {phi_a_st: -0.08349584875421946, dphi_a_st: -0.41112469720658573, bias: 0.7703938252507542}
      swing_ankle: {phi_a_sw: 0.024836439201411216, dphi_a_sw: 0.30411833941487415, bias: -0.031909701350168886}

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
    t_init: 0.6859067077643399
    learning_rates: {upper_body: 0.15561305613939874, inter_leg: 0.12598569568046997, stance_knee: 0.45901706773859796, swing_knee: 0.03874793845713075, stance_ankle: 0.19394620061646273, swing_ankle: 0.03980451077858186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.321135773453913, dphi_b: 2.245325741221464, bias: 0.8050410504954136}
      inter_leg: {phi_il: -1.7977852741667704, dphi_il: -0.8994007475308103, bias: 0.9887876736709571}
      stance_knee: {phi_k_st: -2.2507942967856294, dphi_k_st: -2.012773461908048, bias: 2.2710477079277314}
      swing_knee: {phi_k_sw: -0.01781904478387434, dphi_k_sw: -0.24139910262809086, bias: 0.06020257459413263}
      stance_ankle: {phi_a_st: -3.1238085001895612, dphi_a_st: -0.04630424517191298, bias: -0.441730200670173}
      swing_ankle: {phi_a_sw: -0.3195146268848897, dphi_a_sw: -0.27587981693030567, bias: 0.10650726833669215}
    init:
      upper_body: {phi_b: -1.1517097891272217, dphi_b: 0.7252690549292429, bias: -0.055068803720829985}
      inter_leg: {phi_il: -0.10805641132534595, dphi_il: 0.3269101829735668, bias: 0.09683844983627712}
      stance_knee: {phi_k_st: 0.3134226388321224, dphi_k_st: 0.10650141443318238, bias: 0.020439817360919106}
      swing_knee: {phi_k_sw: -0.05531441719773478, dphi_k_sw: -0.3806943360203238, bias: 0.20754355424964605}
      stance_ankle: {phi_a_st: -0.03323505985078613, dphi_a_st: -0.4239232493776962, bias: 0.6965146103644458}
      swing_ankle: {phi_a_sw: 0.0024780057210191187, dphi_a_sw: 0.36122236289998505, bias: -0.038653308913371626}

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
    t_init: 0.8069721563291947
    learning_rates: {upper_body: 0.0525048885986551, inter_leg: 0.13456982542922793, stance_knee: 0.08639280762185357, swing_knee: 0.3654789862527434, stance_ankle: 0.04033536033241036, swing_ankle: 0.10066110029242875}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3145087458158313, dphi_b: 2.2978183723612204, bias: 0.813907553985581}
      inter_leg: {phi_il: -1.776521679105214, dphi_il: -0.8098462261742553, bias: 0.9793138400213898}
      stance_knee: {phi_k_st: -2.2844898914005896, dphi_k_st: -2.244031281178593, bias: 2.3159444121500408}
      swing_knee: {phi_k_sw: -0.05844201408740238, dphi_k_sw: -0.24239631608907639, bias: 0.05019397840964941}
      stance_ankle: {phi_a_st: -3.2151015572628996, dphi_a_st: -0.02486733774237328, bias: -0.4499361701968333}
      swing_ankle: {phi_a_sw: -0.265767894556798, dphi_a_sw: -0.094792798347392, bias: 0.06856531448089265}
    init:
      upper_body: {phi_b: -1.1534360584478507, dphi_b: 0.7704655945125701, bias: -0.017869287973372235}
      inter_leg: {phi_il: -0.09509044654222276, dphi_il: 0.22954345590900468, bias: 0.12489732888869362}
      stance_knee: {phi_k_st: 0.7192025462980218, dphi_k_st: 0.004758384688454534, bias: 0.07235779222513958}
      swing_knee: {phi_k_sw: -0.052837596344563954, dphi_k_sw: -0.3736312614651392, bias: 0.2510234766929528}
      stance_ankle: {phi_a_st: -0.018498173101980375, dphi_a_st: -0.3982227706775564, bias: 0.7372534318763443}
      swing_ankle: {phi_a_sw: 0.049393834704991424, dphi_a_sw: 0.32300073997735207, bias: -0.051372616574038965}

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
    t_init: 0.7696871549904033
    learning_rates: {upper_body: 0.1277720353908412, inter_leg: 0.23831389625207175, stance_knee: 0.2348508350208728, swing_knee: 0.05392387803922929, stance_ankle: 0.05881788998690503, swing_ankle: 0.16603103483454218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3096939755128472, dphi_b: 2.3068851057174116, bias: 0.7837930692282045}
      inter_leg: {phi_il: -1.7409574180011451, dphi_il: -0.8299553571908342, bias: 0.9567122874936596}
      stance_knee: {phi_k_st: -2.2678402588808844, dphi_k_st: -2.0457101504366615, bias: 2.328242719587716}
      swing_knee: {phi_k_sw: -0.05276516915634284, dphi_k_sw: -0.24909665804065745, bias: 0.08398512727611233}
      stance_ankle: {phi_a_st: -3.146800087031905, dphi_a_st: -0.039234053048166004, bias: -0.5046012671304569}
      swing_ankle: {phi_a_sw: -0.2669799599774424, dphi_a_sw: -0.1866855550724555, bias: 0.06246607202970626}
    init:
      upper_body: {phi_b: -1.153897889142701, dphi_b: 0.7866720420657426, bias: -0.022039414021572074}
      inter_leg: {phi_il: -0.023470738392967483, dphi_il: 0.24064633298080595, bias: 0.13399435440949736}
      stance_knee: {phi_k_st: 0.29014715423325915, dphi_k_st: 0.05405381653787689, bias: 0.09705348398211353}
      swing_knee: {phi_k_sw: -0.06007347084405884, dphi_k_sw: -0.3861079538012807, bias: 0.19980872822053217}
      stance_ankle: {phi_a_st: -0.09309748282201581, dphi_a_st: -0.4257627608639699, bias: 0.7201210009536883}
      swing_ankle: {phi_a_sw: 0.0938218302164951, dphi_a_sw: 0.32864884595189725, bias: -0.05993860304159117}

