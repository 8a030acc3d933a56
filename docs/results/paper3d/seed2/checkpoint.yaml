lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 61
generation: 561
evaluations: 84150
generation_rows: 561
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594, 76.79395797708295, 76.71227497617825, 76.26248111503318, 75.75043936435485, 78.46803459865669, 77.16826373249474, 76.41850993832864, 76.46986026294327, 76.40251596138414, 76.8743561573685, 76.87924711672665, 76.48039568467246, 76.44869238664826, 75.9219228344134, 77.61032351598719, 77.07616797324978, 76.52889789479354, 77.403443166427, 75.95328022848585, 76.01979220222985, 77.1685915517181, 75.60592998335811, 76.72727849888054, 76.73475247748897, 76.49555223591906, 77.41490434786338, 76.08711309713156, 75.786622186156, 75.74445374704591, 76.69962534733808, 75.5026000939092, 74.85653070758802, 75.55784845988141, 74.66090527173009, 75.04546855976, 75.3896722291385, 74.78362394492484, 75.44693087962342, 74.81766420206351, 75.49614876659767, 76.577862779939, 76.40863468970575, 76.11158550450118, 76.23406257882529, 75.42864643032898, 75.57173890697476, 74.89777035877755, 75.35016598549825, 75.53856163879996, 76.40838055441628, 76.24929738662942, 76.08715579629457]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528, 529, 530, 531, 532, 533, 534, 535, 536, 537, 538, 539, 540, 541, 542, 543, 544, 545, 546, 547, 548, 549, 550, 551, 552, 553, 554, 555, 556, 557, 558, 559, 560]
elites:
  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950588784524179, inter_leg: 1.0571255788701015, stance_knee: 1.0588587009326413, swing_knee: 1.0674228324853312, stance_ankle: 0.9632908516151488, swing_ankle: 0.8683063381871402, hip_adduction: 1.026844650779797}
    pd_gains:
      upper_body: {kp: 36.75094379242533, kd: 1.11829407884365}
      inter_leg: {kp: 28.147043917045306, kd: 0.2761567682866154}
      stance_knee: {kp: 39.64236711186639, kd: 1.1133002912788916}
      swing_knee: {kp: 2.5681992882517477, kd: 0.048262066076519526}
      stance_ankle: {kp: 34.34971081745444, kd: 0.4383385318623007}
      swing_ankle: {kp: 6.640524463709508, kd: 0.344167849127368}
      hip_adduction: {kp: 15.605509338573848, kd: 1.1344940285359195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13035183802475991, phi_a_st: 0.0715669787828776, dphi_b: -0.18200114554675276, dphi_k_st: 0.14675973975135195, dphi_k_sw: 0.06668309505005122, dphi_a_st: 0.03721831052822146, bias: -0.2657746969639081}
      inter_leg: {phi_t_st: 0.1974430935986075, phi_il: -0.08222282647481706, phi_k_st: 0.06595173539855985, phi_k_sw: -0.11470105705481509, phi_a_st: 0.1532985386102022, dphi_il: -0.4069331577616926, bias: 0.8023084246278817}
      stance_knee: {phi_k_st: -0.017395034019702594, dphi_k_st: -0.04781507788933182, bias: 0.00295116484709923}
      swing_knee: {phi_k_sw: 0.08799661027540877, dphi_k_sw: 0.016556913681302136, bias: -0.18321723786307}
      stance_ankle: {phi_b: 0.10317996925694164, phi_k_st: 0.007800397983106395, phi_a_st: 0.1712858315430072, phi_a_sw: 0.14419153297709192, dphi_t_st: 0.04880039124989483, dphi_il: 0.08558508008596201, dphi_k_st: -0.08895361972010009, dphi_a_st: 0.05169058512889708, dphi_a_sw: 0.027039438746256292, bias: -0.38925941788931545}
      swing_ankle: {phi_a_sw: 0.06965977049453596, dphi_a_sw: 0.19043966852096925, bias: 0.02487318420343413}
      hip_adduction: {phi_a_st: 0.04057344433930843, dphi_a_st: 0.039833393572744916, phi_roll: 0.05587354421575051, phi_yaw: -0.08583082134073966, phi_add: 0.14689093103019582, dphi_roll: 0.3938250573544296, dphi_yaw: 0.1315503188007643, dphi_add: -0.028225490114660023, bias: 0.17072927347899997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570592271649812, inter_leg: 1.059860053292183, stance_knee: 1.061878890926894, swing_knee: 1.074496552057404, stance_ankle: 0.9733067702522884, swing_ankle: 0.8700599251231145, hip_adduction: 1.0469615870924753}
    pd_gains:
      upper_body: {kp: 36.74985830630408, kd: 1.1080267614163948}
      inter_leg: {kp: 28.150945816626233, kd: 0.2780941802649268}
      stance_knee: {kp: 39.652877210746496, kd: 1.112464753605365}
      swing_knee: {kp: 2.582260660897439, kd: 0.0489962163562968}
      stance_ankle: {kp: 34.337245223801396, kd: 0.4510237399142855}
      swing_ankle: {kp: 6.653852472043405, kd: 0.35576242802470315}
      hip_adduction: {kp: 15.613665929753452, kd: 1.1459994727926544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10565465655339372, phi_a_st: 0.049099395419267444, dphi_b: -0.18928983074970618, dphi_k_st: 0.14794456734243847, dphi_k_sw: 0.0654987866323789, dphi_a_st: 0.042283583560846, bias: -0.26937021575694914}
      inter_leg: {phi_t_st: 0.1971246272262286, phi_il: -0.08639329119175572, phi_k_st: 0.07095422358413034, phi_k_sw: -0.11153970848245089, phi_a_st: 0.14842009357605318, dphi_il: -0.40819527022854846, bias: 0.8075023682492357}
      stance_knee: {phi_k_st: -0.03320103503857668, dphi_k_st: -0.043918818047144814, bias: 0.060374077178976734}
      swing_knee: {phi_k_sw: 0.08829443989761442, dphi_k_sw: 0.014598467647401301, bias: -0.25906727332609786}
      stance_ankle: {phi_b: 0.11620293881877784, phi_k_st: -0.000490249124206245, phi_a_st: 0.18299048259651723, phi_a_sw: 0.13798517684751688, dphi_t_st: 0.05115936068327444, dphi_il: 0.09941596794724297, dphi_k_st: -0.13715299926203586, dphi_a_st: 0.050779372820404116, dphi_a_sw: 0.02273682728656769, bias: -0.39394889923295956}
      swing_ankle: {phi_a_sw: 0.06720533845809737, dphi_a_sw: 0.18626575170404372, bias: 0.02391952039482495}
      hip_adduction: {phi_a_st: 0.04329051944062181, dphi_a_st: 0.035115190951582956, phi_roll: 0.049265522669804426, phi_yaw: -0.04716390449295001, phi_add: 0.17418886091957467, dphi_roll: 0.3947856419709678, dphi_yaw: 0.12476698868431915, dphi_add: -0.017038331458147062, bias: 0.16794311693600988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9658672315602791, inter_leg: 1.0095854824986341, stance_knee: 1.0165481833657475, swing_knee: 1.0584933653915385, stance_ankle: 0.9662679826188657, swing_ankle: 0.9015389251021462, hip_adduction: 1.033157474828408}
    pd_gains:
      upper_body: {kp: 36.749174853968874, kd: 1.101364968767905}
      inter_leg: {kp: 28.158677594260993, kd: 0.26861593607625645}
      stance_knee: {kp: 39.601247423184184, kd: 1.096430453603563}
      swing_knee: {kp: 2.5407840116164553, kd: 0.04165742035566465}
      stance_ankle: {kp: 34.32427285543401, kd: 0.4464439897967701}
      swing_ankle: {kp: 6.618331973497035, kd: 0.38332293125039973}
      hip_adduction: {kp: 15.59765959681165, kd: 1.1150815072414875}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.128988945495212, phi_a_st: 0.0766993665924527, dphi_b: -0.18112110154053268, dphi_k_st: 0.14481740017624478, dphi_k_sw: 0.0975715976952039, dphi_a_st: 0.03345041078607166, bias: -0.2714065061750817}
      inter_leg: {phi_t_st: 0.19654368266769723, phi_il: -0.05491900801488189, phi_k_st: 0.07338097526678189, phi_k_sw: -0.11726358242280148, phi_a_st: 0.15032593293441507, dphi_il: -0.4301733185167375, bias: 0.7807988397479777}
      stance_knee: {phi_k_st: -0.061394603267437245, dphi_k_st: -0.02562542058807643, bias: 0.05687451911238209}
      swing_knee: {phi_k_sw: 0.15672708286627376, dphi_k_sw: 0.023823515998665223, bias: -0.18195912004763115}
      stance_ankle: {phi_b: 0.09212340334232573, phi_k_st: -0.012549904005579855, phi_a_st: 0.18796251997252958, phi_a_sw: 0.1498215340825015, dphi_t_st: 0.04371881917423244, dphi_il: 0.10229292268851384, dphi_k_st: -0.09386062216125748, dphi_a_st: 0.04592394436079094, dphi_a_sw: 0.007763830263888086, bias: -0.4094599751476788}
      swing_ankle: {phi_a_sw: 0.06364227967983685, dphi_a_sw: 0.18738614011853488, bias: 0.030624769792529826}
      hip_adduction: {phi_a_st: 0.07591406461749599, dphi_a_st: 0.05591004386621626, phi_roll: 0.06309558175775835, phi_yaw: -0.04439181305088335, phi_add: 0.16471934387598378, dphi_roll: 0.3689014435144215, dphi_yaw: 0.08134718013185172, dphi_add: -0.036432578412012064, bias: 0.15154166428924323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568870285432706, inter_leg: 1.0553824952952742, stance_knee: 1.0282198372036726, swing_knee: 1.0472653827599725, stance_ankle: 0.9625309960928291, swing_ankle: 0.9138269344140812, hip_adduction: 1.036207652809266}
    pd_gains:
      upper_body: {kp: 36.75843970260859, kd: 1.1018735826740502}
      inter_leg: {kp: 28.15816906907966, kd: 0.2683952247757523}
      stance_knee: {kp: 39.627659179599995, kd: 1.0990730462220235}
      swing_knee: {kp: 2.597093105236922, kd: 0.03743766417225605}
      stance_ankle: {kp: 34.35535185784453, kd: 0.4319493794457241}
      swing_ankle: {kp: 6.629837782406444, kd: 0.3509147217944451}
      hip_adduction: {kp: 15.623351660563857, kd: 1.120691935018629}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12884751699543046, phi_a_st: 0.07335504671700122, dphi_b: -0.16539811029989435, dphi_k_st: 0.15359098296643134, dphi_k_sw: 0.07911197454128284, dphi_a_st: 0.035405122015788965, bias: -0.2660038584492283}
      inter_leg: {phi_t_st: 0.20830101953556385, phi_il: -0.07834390142620759, phi_k_st: 0.07169223366123487, phi_k_sw: -0.10038047680180368, phi_a_st: 0.14043671657725096, dphi_il: -0.4289586646757568, bias: 0.7806074247867614}
      stance_knee: {phi_k_st: -0.038561881583526345, dphi_k_st: -0.012692630679447911, bias: 0.033179553439965766}
      swing_knee: {phi_k_sw: 0.10409367310025312, dphi_k_sw: -0.014392165280333862, bias: -0.2044516395605972}
      stance_ankle: {phi_b: 0.08475523208871413, phi_k_st: 0.0048578012930133065, phi_a_st: 0.15626904740093484, phi_a_sw: 0.1354124977738395, dphi_t_st: 0.08011785201514375, dphi_il: 0.10614163025024752, dphi_k_st: -0.06627753647252713, dphi_a_st: 0.026403706057751872, dphi_a_sw: 0.03098034628656588, bias: -0.3979310433409432}
      swing_ankle: {phi_a_sw: 0.06271088039404109, dphi_a_sw: 0.17946550135095635, bias: 0.02253683141151276}
      hip_adduction: {phi_a_st: 0.031899986803448986, dphi_a_st: 0.03855055603155606, phi_roll: 0.054945097544483075, phi_yaw: -0.068056530616001, phi_add: 0.1558158160731692, dphi_roll: 0.37302883629699507, dphi_yaw: 0.09570222146337118, dphi_add: 0.00011382603671987305, bias: 0.15653376758073542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561672387879754, inter_leg: 1.0273990263590738, stance_knee: 1.0139011458434848, swing_knee: 1.04936874778437, stance_ankle: 0.9556975071778357, swing_ankle: 0.9305816211569711, hip_adduction: 1.030030567379789}
    pd_gains:
      upper_body: {kp: 36.75361830723935, kd: 1.0914466331182557}
      inter_leg: {kp: 28.15631533629218, kd: 0.2961480066944528}
      stance_knee: {kp: 39.62314877944652, kd: 1.1006454572302877}
      swing_knee: {kp: 2.610579061977504, kd: 0.058686984937337074}
      stance_ankle: {kp: 34.35173850737358, kd: 0.4268170191934695}
      swing_ankle: {kp: 6.6276393903223685, kd: 0.3909607628520918}
      hip_adduction: {kp: 15.649710567094608, kd: 1.117374684998963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12425248794831234, phi_a_st: 0.07654546145646207, dphi_b: -0.1771122331642631, dphi_k_st: 0.17522984556362703, dphi_k_sw: 0.08576008620299994, dphi_a_st: 0.032494810973830106, bias: -0.2672013637736368}
      inter_leg: {phi_t_st: 0.24577991961274537, phi_il: -0.06481108908135247, phi_k_st: 0.06379178571200195, phi_k_sw: -0.10635948095180979, phi_a_st: 0.13050449595531513, dphi_il: -0.3865380829927597, bias: 0.7952448821955519}
      stance_knee: {phi_k_st: -0.028513780460800518, dphi_k_st: -0.014111614026789317, bias: 0.03705336005140593}
      swing_knee: {phi_k_sw: 0.11732179888543073, dphi_k_sw: 0.017656423911184622, bias: -0.19966317338556452}
      stance_ankle: {phi_b: 0.09897462869810547, phi_k_st: 0.0016312874701505972, phi_a_st: 0.1624172574537139, phi_a_sw: 0.14580462736351796, dphi_t_st: 0.03765436399210159, dphi_il: 0.08890121111063953, dphi_k_st: -0.1098324092018654, dphi_a_st: 0.038684294721325424, dphi_a_sw: 0.042096650295673256, bias: -0.4040605539646233}
      swing_ankle: {phi_a_sw: 0.06278751569635274, dphi_a_sw: 0.18708743011202722, bias: 0.027404160635280707}
      hip_adduction: {phi_a_st: 0.03201014756801701, dphi_a_st: 0.03061012314623824, phi_roll: 0.04621274954974056, phi_yaw: -0.08729310674894968, phi_add: 0.1503761615409224, dphi_roll: 0.34718087043220475, dphi_yaw: 0.10505499394949849, dphi_add: -0.040854850334751884, bias: 0.1750651638083774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280362976231089, inter_leg: 1.0682026520357761, stance_knee: 1.054781457780313, swing_knee: 1.0932316949963534, stance_ankle: 0.9685315619602755, swing_ankle: 0.9011240791533315, hip_adduction: 1.0377668041648926}
    pd_gains:
      upper_body: {kp: 36.7570045435142, kd: 1.1047492076321086}
      inter_leg: {kp: 28.142609245261422, kd: 0.24924328566525383}
      stance_knee: {kp: 39.62056744677507, kd: 1.0904492253771492}
      swing_knee: {kp: 2.5746131672493604, kd: 0.05261741189855107}
      stance_ankle: {kp: 34.30613574775363, kd: 0.43918923142255417}
      swing_ankle: {kp: 6.674513528573071, kd: 0.41135956201814666}
      hip_adduction: {kp: 15.624893224703612, kd: 1.1160426199711497}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12435243590106007, phi_a_st: 0.09812048696217052, dphi_b: -0.16552008570405263, dphi_k_st: 0.17472754711263197, dphi_k_sw: 0.07031681301236112, dphi_a_st: 0.01955140540442271, bias: -0.27092643299757935}
      inter_leg: {phi_t_st: 0.19251012651524596, phi_il: -0.05634369608377916, phi_k_st: 0.04956150885127091, phi_k_sw: -0.12053701162095498, phi_a_st: 0.15904350557141228, dphi_il: -0.42845679477688237, bias: 0.800889196708331}
      stance_knee: {phi_k_st: -0.03597016174811485, dphi_k_st: -0.030465558330748384, bias: 0.04092614011626253}
      swing_knee: {phi_k_sw: 0.1423565255454119, dphi_k_sw: 0.046247398680419535, bias: -0.19117499168590515}
      stance_ankle: {phi_b: 0.10442272539557036, phi_k_st: 0.016517804711252505, phi_a_st: 0.16691335703030233, phi_a_sw: 0.12355182032467056, dphi_t_st: 0.04038058819881934, dphi_il: 0.09540174762641879, dphi_k_st: -0.10156760234570934, dphi_a_st: 0.029924883088003205, dphi_a_sw: 0.02783663334030268, bias: -0.4095609011318835}
      swing_ankle: {phi_a_sw: 0.08166306251873671, dphi_a_sw: 0.15298197637305144, bias: 0.022854774274902387}
      hip_adduction: {phi_a_st: 0.06602235814843478, dphi_a_st: 0.04945506456789471, phi_roll: 0.047793410525370554, phi_yaw: -0.08546796836550413, phi_add: 0.16133505003532975, dphi_roll: 0.3416475255182751, dphi_yaw: 0.0720218733053318, dphi_add: -0.029874855816333104, bias: 0.17099724150768417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412939317413974, inter_leg: 1.0562928946098193, stance_knee: 1.0520906878586804, swing_knee: 1.0420890338413633, stance_ankle: 0.98813302442426, swing_ankle: 0.9336674178432521, hip_adduction: 1.0306692188421664}
    pd_gains:
      upper_body: {kp: 36.74876844495907, kd: 1.0824853219631463}
      inter_leg: {kp: 28.142520523689246, kd: 0.2828792327509869}
      stance_knee: {kp: 39.62465072735022, kd: 1.0862256451553072}
      swing_knee: {kp: 2.574755838069452, kd: 0.04541517836872184}
      stance_ankle: {kp: 34.32315398987987, kd: 0.4363113487577616}
      swing_ankle: {kp: 6.664460626782343, kd: 0.36296081652743795}
      hip_adduction: {kp: 15.648842753357334, kd: 1.1080819150256813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13274547472462375, phi_a_st: 0.03962503268418653, dphi_b: -0.15779633289476802, dphi_k_st: 0.15508137525250146, dphi_k_sw: 0.08320517056821024, dphi_a_st: 0.019578741551906045, bias: -0.2697345868140669}
      inter_leg: {phi_t_st: 0.19010453080409592, phi_il: -0.08216510761568666, phi_k_st: 0.061196674010559275, phi_k_sw: -0.12470568731744246, phi_a_st: 0.11562195134088507, dphi_il: -0.4217198471601719, bias: 0.7902857610210561}
      stance_knee: {phi_k_st: -0.04849025494752977, dphi_k_st: -0.017507741405957476, bias: 0.049646909129766166}
      swing_knee: {phi_k_sw: 0.09156306048542837, dphi_k_sw: 0.0067479807853998465, bias: -0.18469627314305462}
      stance_ankle: {phi_b: 0.08835509648358532, phi_k_st: 0.0191166868977339, phi_a_st: 0.15111936606476753, phi_a_sw: 0.12715517445988425, dphi_t_st: 0.0741151043360835, dphi_il: 0.10282552771993138, dphi_k_st: -0.06118099047960282, dphi_a_st: 0.023951435239701706, dphi_a_sw: 0.037911683710064925, bias: -0.4295950725077839}
      swing_ankle: {phi_a_sw: 0.03120247497631503, dphi_a_sw: 0.18663642964210908, bias: 0.022030971290865564}
      hip_adduction: {phi_a_st: 0.03984806122059653, dphi_a_st: 0.03239129820642374, phi_roll: 0.05373763487985563, phi_yaw: -0.05853978369995945, phi_add: 0.1416144356951237, dphi_roll: 0.39164836691977106, dphi_yaw: 0.07884557291383423, dphi_add: -0.053039104407390375, bias: 0.15833184392218144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400690649239271, inter_leg: 1.0578980660226895, stance_knee: 1.0055899694263002, swing_knee: 1.0742335582691085, stance_ankle: 0.959835763662962, swing_ankle: 0.9385403520543769, hip_adduction: 1.0322858615799528}
    pd_gains:
      upper_body: {kp: 36.74160080581095, kd: 1.0774084058662017}
      inter_leg: {kp: 28.14216946503224, kd: 0.2483943820224275}
      stance_knee: {kp: 39.61487250467309, kd: 1.07029574939787}
      swing_knee: {kp: 2.6182466262344395, kd: 0.0449402477703924}
      stance_ankle: {kp: 34.32736788900828, kd: 0.422061630683235}
      swing_ankle: {kp: 6.689736695000744, kd: 0.4045557338140681}
      hip_adduction: {kp: 15.643043285395825, kd: 1.104114228667619}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10886118310434645, phi_a_st: 0.05080108364061447, dphi_b: -0.1703753030392358, dphi_k_st: 0.16772377531596583, dphi_k_sw: 0.08281384157755485, dphi_a_st: 0.028922769163627602, bias: -0.2616657163123904}
      inter_leg: {phi_t_st: 0.20512002251175837, phi_il: -0.0813468084073707, phi_k_st: 0.049739943717814275, phi_k_sw: -0.11947661905094882, phi_a_st: 0.1505609243119795, dphi_il: -0.40685201900658713, bias: 0.8129155931466707}
      stance_knee: {phi_k_st: -0.04424659831564674, dphi_k_st: -0.006092812610567568, bias: 0.061330752842275085}
      swing_knee: {phi_k_sw: 0.1645096542853309, dphi_k_sw: 0.0334694757173694, bias: -0.21262634791083643}
      stance_ankle: {phi_b: 0.11218503461890755, phi_k_st: 0.00969757865089214, phi_a_st: 0.17427819385866453, phi_a_sw: 0.14268341948944047, dphi_t_st: 0.03688265711270643, dphi_il: 0.08122004153693306, dphi_k_st: -0.10310753166433397, dphi_a_st: 0.05746964715309391, dphi_a_sw: 0.03620317598434421, bias: -0.4074798527913269}
      swing_ankle: {phi_a_sw: 0.024134402252728702, dphi_a_sw: 0.16747476481938955, bias: 0.011788832235903548}
      hip_adduction: {phi_a_st: 0.0643328217773932, dphi_a_st: 0.033734407094230014, phi_roll: 0.057422650675040536, phi_yaw: -0.08430474157999752, phi_add: 0.16198231584848294, dphi_roll: 0.3763454283851646, dphi_yaw: 0.08432670341098147, dphi_add: -0.0438387450610631, bias: 0.16693359973143673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.959394512664705, inter_leg: 1.0601126045516271, stance_knee: 1.0351591545512626, swing_knee: 1.0596798396917186, stance_ankle: 0.9967443723917664, swing_ankle: 0.9419333247300392, hip_adduction: 1.0432969661067468}
    pd_gains:
      upper_body: {kp: 36.749888311455855, kd: 1.0709146132458676}
      inter_leg: {kp: 28.13980217586756, kd: 0.34212472577726116}
      stance_knee: {kp: 39.62995515937006, kd: 1.083702870449932}
      swing_knee: {kp: 2.586437411931963, kd: 0.045850397242283236}
      stance_ankle: {kp: 34.371032059442925, kd: 0.4467804350489584}
      swing_ankle: {kp: 6.625758582266427, kd: 0.3947597982818142}
      hip_adduction: {kp: 15.618688896721736, kd: 1.1176374779309}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11853710835265896, phi_a_st: 0.05525038815967436, dphi_b: -0.16570093508705164, dphi_k_st: 0.15994262417243915, dphi_k_sw: 0.08393485227975972, dphi_a_st: 0.05220679565971734, bias: -0.2737745724332425}
      inter_leg: {phi_t_st: 0.20519590657532782, phi_il: -0.07038717495216967, phi_k_st: 0.05071236276852322, phi_k_sw: -0.11075250210524029, phi_a_st: 0.12581164579827628, dphi_il: -0.3894482385214374, bias: 0.7935099724701921}
      stance_knee: {phi_k_st: -0.04668546802211222, dphi_k_st: -0.01908616873506459, bias: 0.020826157636897366}
      swing_knee: {phi_k_sw: 0.1274992276923969, dphi_k_sw: 0.03629108049980005, bias: -0.18511799246118013}
      stance_ankle: {phi_b: 0.10033043388306179, phi_k_st: 0.001275039092275376, phi_a_st: 0.16593964998030325, phi_a_sw: 0.15791550800791027, dphi_t_st: 0.03357148609394659, dphi_il: 0.09649132581145553, dphi_k_st: -0.1086541599278699, dphi_a_st: 0.06060338641589838, dphi_a_sw: 0.032562949237042275, bias: -0.40848325595162893}
      swing_ankle: {phi_a_sw: 0.06893806744502509, dphi_a_sw: 0.18917509004102506, bias: 0.04236120601740484}
      hip_adduction: {phi_a_st: 0.06264662346330896, dphi_a_st: 0.05354928539006452, phi_roll: 0.053654980264275336, phi_yaw: -0.06981102965176479, phi_add: 0.15680491565155927, dphi_roll: 0.33879382272426617, dphi_yaw: 0.08394351095063685, dphi_add: 0.0022841388751720783, bias: 0.17084311767619945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456189192906612, inter_leg: 1.0304184149540028, stance_knee: 1.0287049156703019, swing_knee: 1.0520538200906213, stance_ankle: 0.9644160088072348, swing_ankle: 0.9000222146465835, hip_adduction: 1.0425616827417556}
    pd_gains:
      upper_body: {kp: 36.75225788495088, kd: 1.1008215708347966}
      inter_leg: {kp: 28.14685103407869, kd: 0.3143967567307296}
      stance_knee: {kp: 39.62166226209069, kd: 1.0855572354614802}
      swing_knee: {kp: 2.5841891561004666, kd: 0.0381338342383923}
      stance_ankle: {kp: 34.29919948427833, kd: 0.4383787465816686}
      swing_ankle: {kp: 6.620159859845936, kd: 0.3991450340950362}
      hip_adduction: {kp: 15.597990743472147, kd: 1.1251978812792187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12777083220275856, phi_a_st: 0.058111748258418194, dphi_b: -0.1475511275390758, dphi_k_st: 0.1623453977596656, dphi_k_sw: 0.08772973525097331, dphi_a_st: 0.0318086872131805, bias: -0.2854100667071001}
      inter_leg: {phi_t_st: 0.20896634634024672, phi_il: -0.07739187811504934, phi_k_st: 0.06515781714696298, phi_k_sw: -0.1423926674909204, phi_a_st: 0.14285225426479425, dphi_il: -0.42105404026921145, bias: 0.7942227217614944}
      stance_knee: {phi_k_st: -0.025762213072272402, dphi_k_st: -0.01795792393123426, bias: 0.03207119343871232}
      swing_knee: {phi_k_sw: 0.15303663267736684, dphi_k_sw: -0.04159551540537241, bias: -0.1896404134562333}
      stance_ankle: {phi_b: 0.09651912695688787, phi_k_st: 0.02684715339268653, phi_a_st: 0.18684220931725262, phi_a_sw: 0.1537591117233664, dphi_t_st: 0.05588077748608792, dphi_il: 0.08853911460841711, dphi_k_st: -0.13386781351672042, dphi_a_st: 0.026323011427589492, dphi_a_sw: 0.01677722613025725, bias: -0.41707146091681413}
      swing_ankle: {phi_a_sw: 0.07840735488183623, dphi_a_sw: 0.14995118085327988, bias: 0.03618329500163549}
      hip_adduction: {phi_a_st: 0.0729264699675068, dphi_a_st: 0.05541194578866514, phi_roll: 0.051874634651761696, phi_yaw: -0.08768658394865259, phi_add: 0.16341965221132781, dphi_roll: 0.3615744656741864, dphi_yaw: 0.09160937908309533, dphi_add: -0.010846288941160038, bias: 0.1794261546379196}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9768992294620945, inter_leg: 1.0706691800463066, stance_knee: 1.0101530007562547, swing_knee: 1.0925616914349514, stance_ankle: 0.985512312854858, swing_ankle: 0.9376291257976349, hip_adduction: 1.0449996093213219}
    pd_gains:
      upper_body: {kp: 36.759019526605044, kd: 1.1123249008449176}
      inter_leg: {kp: 28.153237075819675, kd: 0.253936503320418}
      stance_knee: {kp: 39.60921228469529, kd: 1.1028353162801376}
      swing_knee: {kp: 2.5630144355022746, kd: 0.04518307611615336}
      stance_ankle: {kp: 34.324991733771355, kd: 0.43878947152053005}
      swing_ankle: {kp: 6.658484856938082, kd: 0.4097792720829885}
      hip_adduction: {kp: 15.651046895949795, kd: 1.1021635169751394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11336203848117672, phi_a_st: 0.053639430732337526, dphi_b: -0.20125992853404576, dphi_k_st: 0.17179957540121124, dphi_k_sw: 0.08940882681379733, dphi_a_st: 0.027023228377622, bias: -0.2565397053364247}
      inter_leg: {phi_t_st: 0.20688647715236758, phi_il: -0.08937878413724024, phi_k_st: 0.057552670903573876, phi_k_sw: -0.12604899762422714, phi_a_st: 0.12152210725587312, dphi_il: -0.3848168209313869, bias: 0.8077195826921316}
      stance_knee: {phi_k_st: -0.05480617304405681, dphi_k_st: -0.013609672758487967, bias: 0.05767007116240765}
      swing_knee: {phi_k_sw: 0.13210544815061437, dphi_k_sw: 0.01426829966682888, bias: -0.21152831054979956}
      stance_ankle: {phi_b: 0.08724647971262145, phi_k_st: 0.00019756748704503543, phi_a_st: 0.14197915051247165, phi_a_sw: 0.11675096310005206, dphi_t_st: 0.0678307477469351, dphi_il: 0.12039465738224366, dphi_k_st: -0.11771837644295241, dphi_a_st: 0.02449884537640211, dphi_a_sw: 0.0370988477373271, bias: -0.41132796209118605}
      swing_ankle: {phi_a_sw: 0.06637591112167956, dphi_a_sw: 0.16056999898078397, bias: 0.012196896083943382}
      hip_adduction: {phi_a_st: 0.07352951360548055, dphi_a_st: 0.01582827396848904, phi_roll: 0.07663898587491215, phi_yaw: -0.08215087405066172, phi_add: 0.15666182739053383, dphi_roll: 0.3457847126510161, dphi_yaw: 0.09541131842068387, dphi_add: -0.01434336720129214, bias: 0.186852366712508}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235984842119567, inter_leg: 1.0594999134208487, stance_knee: 1.0041473264420757, swing_knee: 1.05419784876894, stance_ankle: 0.98664049182487, swing_ankle: 0.9277148014495112, hip_adduction: 1.0568303722727808}
    pd_gains:
      upper_body: {kp: 36.74823482343331, kd: 1.1035077595458518}
      inter_leg: {kp: 28.156207562764862, kd: 0.2555925655435468}
      stance_knee: {kp: 39.60551789598318, kd: 1.086548511263667}
      swing_knee: {kp: 2.6200712727780298, kd: 0.03852905944253479}
      stance_ankle: {kp: 34.32386887163888, kd: 0.4424613175234736}
      swing_ankle: {kp: 6.624865063421227, kd: 0.3966876735806541}
      hip_adduction: {kp: 15.600092527492757, kd: 1.1376301993302442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11456756397830505, phi_a_st: 0.0610157289551728, dphi_b: -0.1589171714314292, dphi_k_st: 0.16272501391320726, dphi_k_sw: 0.0881445610526442, dphi_a_st: 0.023767900236728375, bias: -0.28974983633656154}
      inter_leg: {phi_t_st: 0.18638864102094052, phi_il: -0.0857581196853539, phi_k_st: 0.04998178608936913, phi_k_sw: -0.1406552514935313, phi_a_st: 0.1128145774607332, dphi_il: -0.4019550321552795, bias: 0.8100957517999909}
      stance_knee: {phi_k_st: -0.04856332196953645, dphi_k_st: -0.00931238247599817, bias: 0.04361119147198933}
      swing_knee: {phi_k_sw: 0.07212207974829103, dphi_k_sw: -0.0202522430592368, bias: -0.21974488445532472}
      stance_ankle: {phi_b: 0.09478061605881852, phi_k_st: 0.0069346680560968595, phi_a_st: 0.1380216658420449, phi_a_sw: 0.16316837251111777, dphi_t_st: 0.053396327492296454, dphi_il: 0.09675291493066432, dphi_k_st: -0.11572382289479084, dphi_a_st: 0.03878733665906974, dphi_a_sw: 0.03553682265687602, bias: -0.4098900001346236}
      swing_ankle: {phi_a_sw: 0.040990966899168216, dphi_a_sw: 0.1894327518884336, bias: 0.024944403656140465}
      hip_adduction: {phi_a_st: 0.08122909669043558, dphi_a_st: 0.01693388856131617, phi_roll: 0.05612232929049091, phi_yaw: -0.08197542543004668, phi_add: 0.15207111827409175, dphi_roll: 0.343156214698161, dphi_yaw: 0.08918662192073568, dphi_add: -0.01006894837038981, bias: 0.1914040379013399}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9326935725364759, inter_leg: 1.0594504374943914, stance_knee: 1.0328438711550392, swing_knee: 1.0407117997648663, stance_ankle: 0.9835241283444395, swing_ankle: 0.9263919689960725, hip_adduction: 1.042113310288438}
    pd_gains:
      upper_body: {kp: 36.758765302600374, kd: 1.080156615155591}
      inter_leg: {kp: 28.13754514863516, kd: 0.23309774192300586}
      stance_knee: {kp: 39.641827096130946, kd: 1.1052275003286784}
      swing_knee: {kp: 2.6208742362526474, kd: 0.06001367999914099}
      stance_ankle: {kp: 34.299224964699924, kd: 0.4149764764784471}
      swing_ankle: {kp: 6.619941348675903, kd: 0.33771080559984334}
      hip_adduction: {kp: 15.663324965211883, kd: 1.108653213597248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11760985467837602, phi_a_st: 0.0635275991161933, dphi_b: -0.15271130803212196, dphi_k_st: 0.17778189875324266, dphi_k_sw: 0.07942261815173816, dphi_a_st: 0.003027488883993621, bias: -0.28368748766805874}
      inter_leg: {phi_t_st: 0.21812181146297718, phi_il: -0.08304554674761447, phi_k_st: 0.0571003878578835, phi_k_sw: -0.136300893540385, phi_a_st: 0.09748665170403832, dphi_il: -0.4252063170744771, bias: 0.8064997143681951}
      stance_knee: {phi_k_st: -0.04619889507243379, dphi_k_st: 0.003451004240610604, bias: 0.05037631993415242}
      swing_knee: {phi_k_sw: 0.09567506737864746, dphi_k_sw: 0.040260549782260735, bias: -0.22156518041727397}
      stance_ankle: {phi_b: 0.09445445106725919, phi_k_st: -0.007621688195006979, phi_a_st: 0.1396546108014011, phi_a_sw: 0.11846642280062429, dphi_t_st: 0.06438944721380527, dphi_il: 0.09749360322667042, dphi_k_st: -0.08894634710024119, dphi_a_st: 0.022989229572531664, dphi_a_sw: 0.04308652728008132, bias: -0.39359277420393607}
      swing_ankle: {phi_a_sw: 0.06396646237866922, dphi_a_sw: 0.1735406742146674, bias: 0.010163776409457887}
      hip_adduction: {phi_a_st: 0.04322165353951685, dphi_a_st: 0.024158421542587134, phi_roll: 0.056744838403464254, phi_yaw: -0.09196859747403587, phi_add: 0.16360976139556518, dphi_roll: 0.33271372240629876, dphi_yaw: 0.129036341759239, dphi_add: -0.03397468671256223, bias: 0.15246012027039987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9475440378081934, inter_leg: 1.0738100861825117, stance_knee: 1.0112225385980005, swing_knee: 1.083438931370028, stance_ankle: 0.9883357847434245, swing_ankle: 0.9330427008637038, hip_adduction: 1.0395409177932504}
    pd_gains:
      upper_body: {kp: 36.722670861393404, kd: 1.0875490984583849}
      inter_leg: {kp: 28.152282621200253, kd: 0.2495965961436278}
      stance_knee: {kp: 39.62109561143491, kd: 1.1049558091017613}
      swing_knee: {kp: 2.6092281731989946, kd: 0.049564892242485566}
      stance_ankle: {kp: 34.33047210094171, kd: 0.4388553885366387}
      swing_ankle: {kp: 6.665270350723845, kd: 0.39939499347525}
      hip_adduction: {kp: 15.607282605063432, kd: 1.1054935131465051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12320093816978377, phi_a_st: 0.0618366310069731, dphi_b: -0.15977906885283064, dphi_k_st: 0.17395307886649813, dphi_k_sw: 0.0879162936602174, dphi_a_st: 0.03052271226602895, bias: -0.2738473314929816}
      inter_leg: {phi_t_st: 0.1859673650039704, phi_il: -0.07487100046567058, phi_k_st: 0.04952202471168461, phi_k_sw: -0.1273265960426845, phi_a_st: 0.15841988987388425, dphi_il: -0.44359654768188045, bias: 0.8021348842198689}
      stance_knee: {phi_k_st: -0.04955811572249559, dphi_k_st: -0.016372253070732302, bias: 0.049490331879763906}
      swing_knee: {phi_k_sw: 0.1655313413101671, dphi_k_sw: 0.003289538878430637, bias: -0.2204462569201358}
      stance_ankle: {phi_b: 0.08804501342079808, phi_k_st: -0.002612376525044196, phi_a_st: 0.16329219422496288, phi_a_sw: 0.15265111401852322, dphi_t_st: 0.06169458735427207, dphi_il: 0.10061375295487181, dphi_k_st: -0.0935325924827335, dphi_a_st: 0.03767407741931936, dphi_a_sw: 0.02883688167017956, bias: -0.4061078229922479}
      swing_ankle: {phi_a_sw: 0.02038781060306491, dphi_a_sw: 0.1712016984501598, bias: 0.02000800044291409}
      hip_adduction: {phi_a_st: 0.026302340757787642, dphi_a_st: 0.027630206235891026, phi_roll: 0.03467466284929371, phi_yaw: -0.08816281657207885, phi_add: 0.1504371315284588, dphi_roll: 0.3510968553736714, dphi_yaw: 0.08454873664137756, dphi_add: -0.03514186805593576, bias: 0.17652765991062727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374236770529545, inter_leg: 1.0498335864957526, stance_knee: 1.0378071068712318, swing_knee: 1.0369133975400127, stance_ankle: 0.9844658779485534, swing_ankle: 0.9349896065990285, hip_adduction: 1.037862349029414}
    pd_gains:
      upper_body: {kp: 36.73592748675203, kd: 1.0843926355498827}
      inter_leg: {kp: 28.14225126507466, kd: 0.23319053272466816}
      stance_knee: {kp: 39.64300281553343, kd: 1.1054299971852286}
      swing_knee: {kp: 2.624689565937676, kd: 0.05234423353446507}
      stance_ankle: {kp: 34.33760185534794, kd: 0.41505470264190175}
      swing_ankle: {kp: 6.62465732398464, kd: 0.3981284518070799}
      hip_adduction: {kp: 15.662239259143899, kd: 1.099843718771378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11368807616991417, phi_a_st: 0.06034893151323758, dphi_b: -0.15161246688544974, dphi_k_st: 0.17322992302208506, dphi_k_sw: 0.08674099556171636, dphi_a_st: -0.004494746668225585, bias: -0.2870152194850425}
      inter_leg: {phi_t_st: 0.2108920491500916, phi_il: -0.0802753842099314, phi_k_st: 0.05156569163803999, phi_k_sw: -0.1287860023789146, phi_a_st: 0.1163899401879492, dphi_il: -0.427729462560432, bias: 0.804845405807091}
      stance_knee: {phi_k_st: -0.04560371293091624, dphi_k_st: -0.01654241522323402, bias: 0.04870524342953159}
      swing_knee: {phi_k_sw: 0.13120469440849097, dphi_k_sw: 0.05009692595470746, bias: -0.2344298596722856}
      stance_ankle: {phi_b: 0.08473825798696424, phi_k_st: 0.003803118176277979, phi_a_st: 0.13641501449305943, phi_a_sw: 0.12108717719539827, dphi_t_st: 0.04955765078938511, dphi_il: 0.08904493960770603, dphi_k_st: -0.08330689090009391, dphi_a_st: 0.02418001869505001, dphi_a_sw: 0.034299519267512284, bias: -0.4229340412062432}
      swing_ankle: {phi_a_sw: 0.052176260512013684, dphi_a_sw: 0.1591400655339268, bias: 0.02207350858862361}
      hip_adduction: {phi_a_st: 0.04259303613766321, dphi_a_st: 0.020510613068010875, phi_roll: 0.04791268574711326, phi_yaw: -0.09577765659757609, phi_add: 0.1759791040440155, dphi_roll: 0.35891807364517353, dphi_yaw: 0.1214073904297375, dphi_add: -0.025148099825552894, bias: 0.1632302216334096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340277583227423, inter_leg: 1.0541989913377727, stance_knee: 1.0419041492488381, swing_knee: 1.0402611895140483, stance_ankle: 0.9901641587431151, swing_ankle: 0.9364129480224913, hip_adduction: 1.0398850133901067}
    pd_gains:
      upper_body: {kp: 36.73813267368097, kd: 1.0861924048808138}
      inter_leg: {kp: 28.143229767150597, kd: 0.23740080888159146}
      stance_knee: {kp: 39.629549408858175, kd: 1.1017156191116042}
      swing_knee: {kp: 2.623085164586342, kd: 0.05727376231213398}
      stance_ankle: {kp: 34.33411042731099, kd: 0.4142747720980309}
      swing_ankle: {kp: 6.6215126120946435, kd: 0.3941252689234015}
      hip_adduction: {kp: 15.664477636640207, kd: 1.1042014243681508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11276061397798033, phi_a_st: 0.06409390879446392, dphi_b: -0.1473361012932534, dphi_k_st: 0.16889542730184826, dphi_k_sw: 0.08545533288435492, dphi_a_st: -0.005108836806211031, bias: -0.2813560395072328}
      inter_leg: {phi_t_st: 0.21002411502939766, phi_il: -0.07950030126666177, phi_k_st: 0.056449877010008365, phi_k_sw: -0.1203468569470034, phi_a_st: 0.12067769211490914, dphi_il: -0.4250391001259598, bias: 0.7995060986688906}
      stance_knee: {phi_k_st: -0.04776294366213088, dphi_k_st: -0.011378638991089422, bias: 0.052608268219501854}
      swing_knee: {phi_k_sw: 0.13340310736050492, dphi_k_sw: 0.05535673585605345, bias: -0.24508120050142979}
      stance_ankle: {phi_b: 0.07908183356408258, phi_k_st: 0.004394511420524195, phi_a_st: 0.13457484392471017, phi_a_sw: 0.12890812441390506, dphi_t_st: 0.06011630066430051, dphi_il: 0.09890772242405056, dphi_k_st: -0.08114812166474533, dphi_a_st: 0.02543712961398885, dphi_a_sw: 0.036666154563504444, bias: -0.4333389824776095}
      swing_ankle: {phi_a_sw: 0.04971013045790259, dphi_a_sw: 0.16023727543889774, bias: 0.018849986865151047}
      hip_adduction: {phi_a_st: 0.0415777616682012, dphi_a_st: 0.016084779230938633, phi_roll: 0.04807040077797911, phi_yaw: -0.08602385387678343, phi_add: 0.17975199689858826, dphi_roll: 0.35582603015202047, dphi_yaw: 0.12148998518002732, dphi_add: -0.030688188987961544, bias: 0.16314160498015692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.949345142661844, inter_leg: 1.0591222321459406, stance_knee: 1.0403941491303206, swing_knee: 1.0357386125591963, stance_ankle: 0.9899307849832559, swing_ankle: 0.9354405342761934, hip_adduction: 1.025762121611113}
    pd_gains:
      upper_body: {kp: 36.75882313642532, kd: 1.0800519485310192}
      inter_leg: {kp: 28.155806137803964, kd: 0.24660070633128728}
      stance_knee: {kp: 39.63573180298709, kd: 1.0692718423541678}
      swing_knee: {kp: 2.61931225827791, kd: 0.038945986645253734}
      stance_ankle: {kp: 34.32525808396105, kd: 0.43849830522322364}
      swing_ankle: {kp: 6.623982873665969, kd: 0.36915630679375594}
      hip_adduction: {kp: 15.664389813095424, kd: 1.1096387155834848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12004057587416124, phi_a_st: 0.04256005657986914, dphi_b: -0.15352663863934463, dphi_k_st: 0.1801976761010074, dphi_k_sw: 0.06718783691522369, dphi_a_st: 0.03559686463392054, bias: -0.2785769785228759}
      inter_leg: {phi_t_st: 0.18763470014829994, phi_il: -0.08209779850250981, phi_k_st: 0.04921155207041993, phi_k_sw: -0.12194478060870526, phi_a_st: 0.11805250621966118, dphi_il: -0.4113925640030179, bias: 0.7828894547112903}
      stance_knee: {phi_k_st: -0.05567185373782397, dphi_k_st: -0.0014814566227894727, bias: 0.055475557790313934}
      swing_knee: {phi_k_sw: 0.12696920762037836, dphi_k_sw: 0.024805571539663052, bias: -0.2286000389548823}
      stance_ankle: {phi_b: 0.08545454059242895, phi_k_st: 0.009707150815310029, phi_a_st: 0.14751725677074887, phi_a_sw: 0.14838305856251077, dphi_t_st: 0.06699498125725012, dphi_il: 0.08613441153561721, dphi_k_st: -0.09092496158252664, dphi_a_st: 0.01927956088427218, dphi_a_sw: 0.0339389798887842, bias: -0.40703941900729956}
      swing_ankle: {phi_a_sw: 0.01867075595284661, dphi_a_sw: 0.19385576923632855, bias: 0.004858264803125878}
      hip_adduction: {phi_a_st: 0.07260020177385262, dphi_a_st: 0.022046728414426228, phi_roll: 0.0746315374952005, phi_yaw: -0.09112873712766134, phi_add: 0.17429733434133876, dphi_roll: 0.3406710744070406, dphi_yaw: 0.12534339967930533, dphi_add: -0.0011077287438225406, bias: 0.16147900711056068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9960436625439599, swing_ankle: 0.9205749419213589, hip_adduction: 1.0699744606343913}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.11706839645009}
      inter_leg: {kp: 28.154607905790428, kd: 0.2480420885524635}
      stance_knee: {kp: 39.65552383284644, kd: 1.082466896629111}
      swing_knee: {kp: 2.5779927888333956, kd: 0.03977320683116496}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40886239015915204}
      hip_adduction: {kp: 15.641405888020477, kd: 1.1143309652638373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.06796993629198111, dphi_b: -0.20899712359902584, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.06517945171713792, dphi_a_st: 0.035118099417521524, bias: -0.2535892026806845}
      inter_leg: {phi_t_st: 0.21563124908947362, phi_il: -0.1005507282205769, phi_k_st: 0.04990736286678376, phi_k_sw: -0.10372645635219137, phi_a_st: 0.13924486228323835, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.053605546936187, dphi_k_st: -0.026635833737893314, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.17640546437120133}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: -0.012453073415813441, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.1104626099570593, dphi_a_st: 0.03801054761174987, dphi_a_sw: 0.03152799791762168, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.19975879238854272, bias: 0.023811287830318495}
      hip_adduction: {phi_a_st: 0.06953376962175316, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.07335606588856947, phi_add: 0.1542523676925194, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07461255670908032, dphi_add: -0.01909724760817662, bias: 0.1703014974758182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93878180695901, inter_leg: 1.0483265349535595, stance_knee: 0.9919146390320419, swing_knee: 1.067122216306757, stance_ankle: 0.9960436625439599, swing_ankle: 0.9237973634174711, hip_adduction: 1.0543152434298013}
    pd_gains:
      upper_body: {kp: 36.73309750817592, kd: 1.11706839645009}
      inter_leg: {kp: 28.154607905790428, kd: 0.2480420885524635}
      stance_knee: {kp: 39.65552383284644, kd: 1.082466896629111}
      swing_knee: {kp: 2.5779927888333956, kd: 0.04185215614911102}
      stance_ankle: {kp: 34.32677695040882, kd: 0.4350802096568158}
      swing_ankle: {kp: 6.618762195425271, kd: 0.40886239015915204}
      hip_adduction: {kp: 15.641405888020477, kd: 1.1143309652638373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166783690109775, phi_a_st: 0.06796993629198111, dphi_b: -0.18236864145008652, dphi_k_st: 0.17679224698643373, dphi_k_sw: 0.06517945171713792, dphi_a_st: 0.035118099417521524, bias: -0.2761446500630519}
      inter_leg: {phi_t_st: 0.20031331178968886, phi_il: -0.09413661071282027, phi_k_st: 0.04990736286678376, phi_k_sw: -0.09677674105956133, phi_a_st: 0.13924486228323835, dphi_il: -0.4223115682802537, bias: 0.7990545104735199}
      stance_knee: {phi_k_st: -0.053605546936187, dphi_k_st: -0.026635833737893314, bias: 0.05303514411792509}
      swing_knee: {phi_k_sw: 0.13242088579022127, dphi_k_sw: 0.0011789071002091265, bias: -0.17440419513023062}
      stance_ankle: {phi_b: 0.07814583085835818, phi_k_st: -0.00514600860780528, phi_a_st: 0.15487096939276926, phi_a_sw: 0.168824245664032, dphi_t_st: 0.0524942555102685, dphi_il: 0.09969568649981093, dphi_k_st: -0.1104626099570593, dphi_a_st: 0.03801054761174987, dphi_a_sw: 0.03152799791762168, bias: -0.41744999079374245}
      swing_ankle: {phi_a_sw: 0.02539723386410426, dphi_a_sw: 0.1986598339361735, bias: 0.023811287830318495}
      hip_adduction: {phi_a_st: 0.06953376962175316, dphi_a_st: 0.04928911125974981, phi_roll: 0.08958367652795737, phi_yaw: -0.07335606588856947, phi_add: 0.1542523676925194, dphi_roll: 0.3796559582448327, dphi_yaw: 0.07461255670908032, dphi_add: -0.032567104931105706, bias: 0.1703014974758182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405692697579892, inter_leg: 1.0769721641403305, stance_knee: 1.0142403437338983, swing_knee: 1.057648953241928, stance_ankle: 0.9848809364659767, swing_ankle: 0.8740224863385315, hip_adduction: 1.039367415309928}
    pd_gains:
      upper_body: {kp: 36.78406096093138, kd: 1.0777386217646303}
      inter_leg: {kp: 28.13736283956751, kd: 0.24693253480231692}
      stance_knee: {kp: 39.61979970141658, kd: 1.099072744266394}
      swing_knee: {kp: 2.5773112274037495, kd: 0.05503289249283668}
      stance_ankle: {kp: 34.340849160493065, kd: 0.41859247065172256}
      swing_ankle: {kp: 6.628852822811627, kd: 0.40013579234072894}
      hip_adduction: {kp: 15.603816775450987, kd: 1.15834664492988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11456140750890301, phi_a_st: 0.06191998940871571, dphi_b: -0.15267899451898795, dphi_k_st: 0.16850479756416542, dphi_k_sw: 0.08504396649444497, dphi_a_st: 0.0300471903007835, bias: -0.28236296594669463}
      inter_leg: {phi_t_st: 0.19102444044361003, phi_il: -0.09080804169186478, phi_k_st: 0.05774776459595786, phi_k_sw: -0.11418939521925746, phi_a_st: 0.1249398740585713, dphi_il: -0.42955179302346846, bias: 0.807296130194787}
      stance_knee: {phi_k_st: -0.05170789402147266, dphi_k_st: -0.0019139231546656467, bias: 0.05215741850710865}
      swing_knee: {phi_k_sw: 0.14036697843341525, dphi_k_sw: 0.004749470791496291, bias: -0.24570893531321947}
      stance_ankle: {phi_b: 0.09311759991935169, phi_k_st: 0.008592805449419448, phi_a_st: 0.1617602318213693, phi_a_sw: 0.14769239162979617, dphi_t_st: 0.05303525611095133, dphi_il: 0.09890434848580204, dphi_k_st: -0.1070737122616684, dphi_a_st: 0.02587297935609527, dphi_a_sw: 0.03590035954586597, bias: -0.40295271896929624}
      swing_ankle: {phi_a_sw: 0.05307082533190149, dphi_a_sw: 0.15985079725563958, bias: 0.03207604459721661}
      hip_adduction: {phi_a_st: 0.04483158642634666, dphi_a_st: 0.052281374855381035, phi_roll: 0.054432601165502206, phi_yaw: -0.06624072618087143, phi_add: 0.1523819923908452, dphi_roll: 0.36170622321882084, dphi_yaw: 0.11630816640342173, dphi_add: -0.013232906331817056, bias: 0.15044369190320894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950660071664378, inter_leg: 1.0230101079756326, stance_knee: 1.0259248326914374, swing_knee: 1.049402991946164, stance_ankle: 0.9568758354893196, swing_ankle: 0.9361178221534372, hip_adduction: 1.0534999671579903}
    pd_gains:
      upper_body: {kp: 36.73928483741495, kd: 1.1155333441798603}
      inter_leg: {kp: 28.15732343181106, kd: 0.23919023141691753}
      stance_knee: {kp: 39.5798754181169, kd: 1.112500915549475}
      swing_knee: {kp: 2.63100601154862, kd: 0.04684406640900573}
      stance_ankle: {kp: 34.31080325592351, kd: 0.4440997403385169}
      swing_ankle: {kp: 6.683504338389986, kd: 0.4132873078078985}
      hip_adduction: {kp: 15.570739356123728, kd: 1.1683705065840018}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10161527071337827, phi_a_st: 0.06875639454787254, dphi_b: -0.16036041223715533, dphi_k_st: 0.17628206772625335, dphi_k_sw: 0.06403903478187893, dphi_a_st: 0.025068821712752733, bias: -0.30025606904236113}
      inter_leg: {phi_t_st: 0.19581769255116638, phi_il: -0.06816796431243644, phi_k_st: 0.025747784380576167, phi_k_sw: -0.12300203686572397, phi_a_st: 0.1416682693685251, dphi_il: -0.38827514702640153, bias: 0.8146190900145028}
      stance_knee: {phi_k_st: -0.04746905620644246, dphi_k_st: -0.023644208752833493, bias: 0.046273136741385806}
      swing_knee: {phi_k_sw: 0.15029551706755412, dphi_k_sw: 0.015285283375995964, bias: -0.17777164534155504}
      stance_ankle: {phi_b: 0.08519369064671681, phi_k_st: 0.00874179348942691, phi_a_st: 0.16819153515190993, phi_a_sw: 0.1431077091295939, dphi_t_st: 0.07219681283107825, dphi_il: 0.10004758804811265, dphi_k_st: -0.08979319243019046, dphi_a_st: 0.030135533342818984, dphi_a_sw: 0.023425988933473297, bias: -0.40837382149281115}
      swing_ankle: {phi_a_sw: 0.03151548728783949, dphi_a_sw: 0.16995983958012575, bias: 0.03882414470430155}
      hip_adduction: {phi_a_st: 0.0744642195798927, dphi_a_st: 0.05378671989696876, phi_roll: 0.06430719951978058, phi_yaw: -0.07654036375582154, phi_add: 0.16451661566147036, dphi_roll: 0.39842438700089844, dphi_yaw: 0.06598513313485264, dphi_add: -0.0035293189304647834, bias: 0.18350610786602214}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491322320444634, inter_leg: 1.0812889010424414, stance_knee: 1.0241052006449718, swing_knee: 1.0722507255196636, stance_ankle: 0.9952191873304217, swing_ankle: 0.9131645662453551, hip_adduction: 1.017909294141017}
    pd_gains:
      upper_body: {kp: 36.73438668182436, kd: 1.119960444767858}
      inter_leg: {kp: 28.11390785662952, kd: 0.2553885516899976}
      stance_knee: {kp: 39.64364734708619, kd: 1.0845520583567432}
      swing_knee: {kp: 2.62883036099115, kd: 0.047739218933924736}
      stance_ankle: {kp: 34.33500811272861, kd: 0.43013749583367905}
      swing_ankle: {kp: 6.6042230406369296, kd: 0.38458800112220104}
      hip_adduction: {kp: 15.626575610638056, kd: 1.1613520249638967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11312480476360857, phi_a_st: 0.06588991954695834, dphi_b: -0.16950470944616694, dphi_k_st: 0.15691724473064717, dphi_k_sw: 0.06911246539036216, dphi_a_st: -0.00245775402462578, bias: -0.29324809232652577}
      inter_leg: {phi_t_st: 0.18767489181019734, phi_il: -0.07956154272486578, phi_k_st: 0.033828101150765025, phi_k_sw: -0.12254472175037806, phi_a_st: 0.10283922734629543, dphi_il: -0.43764870322878485, bias: 0.8015500638286621}
      stance_knee: {phi_k_st: -0.05357910824698698, dphi_k_st: 0.04022786945445772, bias: 0.05033724725954142}
      swing_knee: {phi_k_sw: 0.1789511790663833, dphi_k_sw: 0.03218951981584586, bias: -0.2300895911853586}
      stance_ankle: {phi_b: 0.09032846637315876, phi_k_st: 0.0029108284416107695, phi_a_st: 0.167365701784566, phi_a_sw: 0.15324306929220693, dphi_t_st: 0.06444948092768496, dphi_il: 0.1046847670552394, dphi_k_st: -0.08897692803702109, dphi_a_st: 0.030016260444371532, dphi_a_sw: 0.04254211423593491, bias: -0.419968891836778}
      swing_ankle: {phi_a_sw: 0.028340592235868767, dphi_a_sw: 0.15151507140545373, bias: 0.04144271208772811}
      hip_adduction: {phi_a_st: 0.03949401717016422, dphi_a_st: 0.011890258570995954, phi_roll: 0.08479380652371085, phi_yaw: -0.08703308226291805, phi_add: 0.160321109879667, dphi_roll: 0.32888668719002184, dphi_yaw: 0.07099963201677147, dphi_add: -0.007583211360306299, bias: 0.17111359073815482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9766979462261718, inter_leg: 1.027623048322588, stance_knee: 1.0390656772383977, swing_knee: 1.0594967539822653, stance_ankle: 1.0113804545536154, swing_ankle: 0.9237229858658926, hip_adduction: 1.019263322899223}
    pd_gains:
      upper_body: {kp: 36.77689696773581, kd: 1.118554215612758}
      inter_leg: {kp: 28.145704371836853, kd: 0.2455908210068756}
      stance_knee: {kp: 39.62710774021174, kd: 1.0993662116489844}
      swing_knee: {kp: 2.5493179835311452, kd: 0.05691489039895528}
      stance_ankle: {kp: 34.32042511139822, kd: 0.4280427247445954}
      swing_ankle: {kp: 6.625994525905963, kd: 0.3854907737838843}
      hip_adduction: {kp: 15.629737589984448, kd: 1.1446028562877908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12583586389651435, phi_a_st: 0.06081805305103983, dphi_b: -0.16431965685444136, dphi_k_st: 0.17254869483999266, dphi_k_sw: 0.07917141296100444, dphi_a_st: 0.013239179501848745, bias: -0.2733093151990364}
      inter_leg: {phi_t_st: 0.17894924397704598, phi_il: -0.06546167036429294, phi_k_st: 0.061497889810189096, phi_k_sw: -0.12543560151230995, phi_a_st: 0.1497520997819466, dphi_il: -0.428367373570862, bias: 0.7856392095417429}
      stance_knee: {phi_k_st: -0.03300833023260753, dphi_k_st: 0.01101392405033768, bias: 0.03748756305890565}
      swing_knee: {phi_k_sw: 0.12305084726366301, dphi_k_sw: 0.0336807342568281, bias: -0.18240516653429534}
      stance_ankle: {phi_b: 0.09535808011841963, phi_k_st: -0.017638412971179053, phi_a_st: 0.1427518956921696, phi_a_sw: 0.14544668655781334, dphi_t_st: 0.07145823033562586, dphi_il: 0.1089507923637419, dphi_k_st: -0.0899221420921153, dphi_a_st: 0.028719936417756615, dphi_a_sw: 0.041902148095314076, bias: -0.4072305868895698}
      swing_ankle: {phi_a_sw: 0.08166052529043194, dphi_a_sw: 0.18795448899721828, bias: 0.029186123449190228}
      hip_adduction: {phi_a_st: 0.09023701652283568, dphi_a_st: 0.017346438906998784, phi_roll: 0.08651751031516125, phi_yaw: -0.06860258687515823, phi_add: 0.1705607165867376, dphi_roll: 0.337968161737819, dphi_yaw: 0.06676746985759603, dphi_add: -0.018954176284016536, bias: 0.16046070615857808}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.953562406780245, inter_leg: 1.0674522861866305, stance_knee: 0.9958356997008069, swing_knee: 1.0755478708246198, stance_ankle: 0.9649030362965614, swing_ankle: 0.9308277378955685, hip_adduction: 1.0469670860047433}
    pd_gains:
      upper_body: {kp: 36.7556103631954, kd: 1.1302682579665675}
      inter_leg: {kp: 28.18082476876906, kd: 0.25703471380304216}
      stance_knee: {kp: 39.63368092736102, kd: 1.1108544008172734}
      swing_knee: {kp: 2.5817511468546246, kd: 0.04794636402105757}
      stance_ankle: {kp: 34.31548675135481, kd: 0.41817958592510746}
      swing_ankle: {kp: 6.601681993326415, kd: 0.3869450808736736}
      hip_adduction: {kp: 15.575673893841198, kd: 1.1632361017333464}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13513254784220302, phi_a_st: 0.023193052643622505, dphi_b: -0.18524205722730588, dphi_k_st: 0.1694819014070812, dphi_k_sw: 0.06797587320789901, dphi_a_st: -0.010555032288756648, bias: -0.25881489208774505}
      inter_leg: {phi_t_st: 0.1983290513284984, phi_il: -0.08859134094831708, phi_k_st: 0.06583679096197669, phi_k_sw: -0.13113988789252307, phi_a_st: 0.1412031862637194, dphi_il: -0.43664144432387053, bias: 0.7960765151857003}
      stance_knee: {phi_k_st: -0.03579013496514383, dphi_k_st: -0.03924257002990017, bias: 0.04423168835679929}
      swing_knee: {phi_k_sw: 0.17724262355544745, dphi_k_sw: 0.04076010986890276, bias: -0.19027912981295794}
      stance_ankle: {phi_b: 0.10930602680576249, phi_k_st: 0.007748710786301098, phi_a_st: 0.17025238108673774, phi_a_sw: 0.15468310005435326, dphi_t_st: 0.05606384960849433, dphi_il: 0.10853633559603786, dphi_k_st: -0.08474087772159501, dphi_a_st: 0.034812186677787585, dphi_a_sw: 0.032888022339381005, bias: -0.4048882164660385}
      swing_ankle: {phi_a_sw: 0.08712115291926875, dphi_a_sw: 0.17281291726688042, bias: 0.02741228182452348}
      hip_adduction: {phi_a_st: 0.054523113256817884, dphi_a_st: 0.00327630333966779, phi_roll: 0.04874052338258109, phi_yaw: -0.06764839252361465, phi_add: 0.18116412466804424, dphi_roll: 0.40597688419083483, dphi_yaw: 0.07279090676628783, dphi_add: -0.030609151420567242, bias: 0.15925486882798923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445349314894803, inter_leg: 1.0133419194038988, stance_knee: 1.0132851564805632, swing_knee: 1.0649062748970661, stance_ankle: 0.9819695816617859, swing_ankle: 0.9157448688314491, hip_adduction: 1.0437771164892333}
    pd_gains:
      upper_body: {kp: 36.742107004262344, kd: 1.1282591812083067}
      inter_leg: {kp: 28.135463650791348, kd: 0.24408346965429276}
      stance_knee: {kp: 39.59823932015461, kd: 1.097028174582422}
      swing_knee: {kp: 2.5771764230389302, kd: 0.060757105832390565}
      stance_ankle: {kp: 34.30304995034502, kd: 0.45327128725101756}
      swing_ankle: {kp: 6.622405734207325, kd: 0.35099157262793956}
      hip_adduction: {kp: 15.594241119440554, kd: 1.1526720952955047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10143543224739478, phi_a_st: 0.060941352590701534, dphi_b: -0.20417814683123267, dphi_k_st: 0.1667293681909203, dphi_k_sw: 0.07989599478285539, dphi_a_st: 0.024617359879139943, bias: -0.29506647264641944}
      inter_leg: {phi_t_st: 0.18050574573439843, phi_il: -0.07888990656309314, phi_k_st: 0.04578519994015548, phi_k_sw: -0.12942415408128863, phi_a_st: 0.12436595677783886, dphi_il: -0.4247715321454323, bias: 0.799326999212036}
      stance_knee: {phi_k_st: -0.06101215705013752, dphi_k_st: 0.0031393086283869514, bias: 0.06100660434511241}
      swing_knee: {phi_k_sw: 0.13390959387114723, dphi_k_sw: 0.002749012039182534, bias: -0.2538389276423326}
      stance_ankle: {phi_b: 0.0951125787961581, phi_k_st: 0.0016649374016642678, phi_a_st: 0.16523958683408047, phi_a_sw: 0.1412876567630482, dphi_t_st: 0.055655794239407044, dphi_il: 0.10600321401532171, dphi_k_st: -0.0867440714111873, dphi_a_st: 0.03445950443347431, dphi_a_sw: 0.024697266543158312, bias: -0.40093375544863036}
      swing_ankle: {phi_a_sw: 0.05384393349791289, dphi_a_sw: 0.14895891850813428, bias: 0.03201760579247431}
      hip_adduction: {phi_a_st: 0.10938196878441234, dphi_a_st: 0.05217018503813633, phi_roll: 0.04783850596844426, phi_yaw: -0.06367758260748324, phi_add: 0.16323258417900266, dphi_roll: 0.41304390045142536, dphi_yaw: 0.11499170194647242, dphi_add: -0.028951348734587736, bias: 0.1565060002748019}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337891217217233, inter_leg: 1.081382850530108, stance_knee: 0.9847780729094807, swing_knee: 1.0619305702852337, stance_ankle: 0.9656648084736703, swing_ankle: 0.8950108751372187, hip_adduction: 1.0382150695773176}
    pd_gains:
      upper_body: {kp: 36.76110925683324, kd: 1.121972379975576}
      inter_leg: {kp: 28.108839177751744, kd: 0.24271351909065117}
      stance_knee: {kp: 39.62523851345413, kd: 1.0738426881938903}
      swing_knee: {kp: 2.56896943457539, kd: 0.05831576050671754}
      stance_ankle: {kp: 34.3392940454433, kd: 0.4278154665257464}
      swing_ankle: {kp: 6.609160972390682, kd: 0.3843158518191043}
      hip_adduction: {kp: 15.572086530498769, kd: 1.1488549072219787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11526611838782894, phi_a_st: 0.06261289378145855, dphi_b: -0.1657060192924126, dphi_k_st: 0.14876537617064062, dphi_k_sw: 0.06904643158494189, dphi_a_st: 0.031396468554220285, bias: -0.2803031821086996}
      inter_leg: {phi_t_st: 0.19954744925304024, phi_il: -0.08839583842364315, phi_k_st: 0.018313760142401752, phi_k_sw: -0.10290671639250001, phi_a_st: 0.15988130840783965, dphi_il: -0.43178879726447733, bias: 0.8102496565754398}
      stance_knee: {phi_k_st: -0.05425446327851755, dphi_k_st: -0.020485273493878107, bias: 0.0599674678585978}
      swing_knee: {phi_k_sw: 0.11963014174432067, dphi_k_sw: 0.004094584758741406, bias: -0.17985825250921494}
      stance_ankle: {phi_b: 0.08110339444111421, phi_k_st: -0.012556146089081524, phi_a_st: 0.15916802412874675, phi_a_sw: 0.1455849312448452, dphi_t_st: 0.04822307726650688, dphi_il: 0.0913139271597194, dphi_k_st: -0.12305442780506512, dphi_a_st: 0.023443810783516532, dphi_a_sw: 0.022426688919121255, bias: -0.41308839733188046}
      swing_ankle: {phi_a_sw: 0.02664500218339859, dphi_a_sw: 0.19929765545162695, bias: 0.05006339766607685}
      hip_adduction: {phi_a_st: 0.03779358718703433, dphi_a_st: 0.054248126615961276, phi_roll: 0.04831170322024018, phi_yaw: -0.09480404904303286, phi_add: 0.1582066536394715, dphi_roll: 0.39789769708094297, dphi_yaw: 0.07898780247748426, dphi_add: -0.041423862424030185, bias: 0.16086141971692544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206518262773357, inter_leg: 1.07769513351961, stance_knee: 1.0320654555869466, swing_knee: 1.0798292788971064, stance_ankle: 1.0066782594647565, swing_ankle: 0.9066577727572436, hip_adduction: 1.0113314215847597}
    pd_gains:
      upper_body: {kp: 36.72613625880492, kd: 1.119103243929}
      inter_leg: {kp: 28.184781061266044, kd: 0.2657739763849937}
      stance_knee: {kp: 39.601770972109236, kd: 1.1319789551055708}
      swing_knee: {kp: 2.6343752767416553, kd: 0.04504280571968891}
      stance_ankle: {kp: 34.310834757533236, kd: 0.433865493057396}
      swing_ankle: {kp: 6.696428324177449, kd: 0.4076589792077863}
      hip_adduction: {kp: 15.573799615373044, kd: 1.1432607121978966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0988339299806853, phi_a_st: 0.06568617982355278, dphi_b: -0.1547595502712002, dphi_k_st: 0.1691707561262452, dphi_k_sw: 0.07409628489428882, dphi_a_st: 0.021270870920988137, bias: -0.28746630587473343}
      inter_leg: {phi_t_st: 0.20680866443101062, phi_il: -0.08712521854033219, phi_k_st: 0.02107044369566987, phi_k_sw: -0.11590230469482553, phi_a_st: 0.15050313489515346, dphi_il: -0.4356997480328871, bias: 0.8250930373196788}
      stance_knee: {phi_k_st: -0.04593192475756452, dphi_k_st: -0.013880686939609407, bias: 0.051085472949525916}
      swing_knee: {phi_k_sw: 0.1276656005646691, dphi_k_sw: 0.025986534459011525, bias: -0.1973067659529123}
      stance_ankle: {phi_b: 0.0769395329081501, phi_k_st: -0.027040130631408164, phi_a_st: 0.17148291878876215, phi_a_sw: 0.16878529535713677, dphi_t_st: 0.04911046890543282, dphi_il: 0.09657692442187751, dphi_k_st: -0.13504396749322767, dphi_a_st: 0.040460558780737836, dphi_a_sw: 0.02921170412447105, bias: -0.40301019303716606}
      swing_ankle: {phi_a_sw: 0.044349275127158985, dphi_a_sw: 0.1319080153815823, bias: 0.04691189368139319}
      hip_adduction: {phi_a_st: 0.03110592635861762, dphi_a_st: 0.04879558883599941, phi_roll: 0.050738255139564106, phi_yaw: -0.07548989219396235, phi_add: 0.14602552549899617, dphi_roll: 0.3681756200724015, dphi_yaw: 0.07452762044256261, dphi_add: -0.012309923098661876, bias: 0.16518646825102928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456636002565931, inter_leg: 1.0239726633392132, stance_knee: 0.9833979087768575, swing_knee: 1.0450232307197533, stance_ankle: 0.9591475571063647, swing_ankle: 0.9402311211372587, hip_adduction: 1.0174012562234194}
    pd_gains:
      upper_body: {kp: 36.736303212363026, kd: 1.105740585841634}
      inter_leg: {kp: 28.170361393478974, kd: 0.23930425970005675}
      stance_knee: {kp: 39.576080829585635, kd: 1.0681579720382726}
      swing_knee: {kp: 2.628989520315138, kd: 0.056300112103414235}
      stance_ankle: {kp: 34.36753597110728, kd: 0.4202063011690812}
      swing_ankle: {kp: 6.623737037023304, kd: 0.40765026778403973}
      hip_adduction: {kp: 15.578616365462468, kd: 1.14453183522417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12254191934924895, phi_a_st: 0.06680689695093142, dphi_b: -0.15728425923271963, dphi_k_st: 0.15167309891837044, dphi_k_sw: 0.07260274885744773, dphi_a_st: 0.03551270237070941, bias: -0.2582809466777836}
      inter_leg: {phi_t_st: 0.21235469929572276, phi_il: -0.08767862802440511, phi_k_st: 0.04370759199681567, phi_k_sw: -0.13019470138844885, phi_a_st: 0.13241556585778505, dphi_il: -0.39285880614066176, bias: 0.8075554927071689}
      stance_knee: {phi_k_st: -0.03845292790997756, dphi_k_st: -0.03367287444919671, bias: 0.03691355665169281}
      swing_knee: {phi_k_sw: 0.1296050045315097, dphi_k_sw: 0.01650412346698206, bias: -0.2012307272685086}
      stance_ankle: {phi_b: 0.07651039866614215, phi_k_st: -0.020130372588106713, phi_a_st: 0.169477018618161, phi_a_sw: 0.17017980160197388, dphi_t_st: 0.06316649013534045, dphi_il: 0.0950784681601772, dphi_k_st: -0.10213752535990278, dphi_a_st: 0.04473366420675324, dphi_a_sw: 0.02856733967138901, bias: -0.38842341105445277}
      swing_ankle: {phi_a_sw: 0.031240362451093063, dphi_a_sw: 0.18643595432598606, bias: 0.026037545487961753}
      hip_adduction: {phi_a_st: 0.06382363714770024, dphi_a_st: 0.004144645391861462, phi_roll: 0.04824942682174751, phi_yaw: -0.07753870087110915, phi_add: 0.1565211290542376, dphi_roll: 0.35383776402373224, dphi_yaw: 0.057237660778781944, dphi_add: -0.04076344852062771, bias: 0.18722341636583462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.940935630810015, inter_leg: 1.0568774214255152, stance_knee: 0.9957385315046893, swing_knee: 1.0599983252062601, stance_ankle: 0.9986260058693092, swing_ankle: 0.9122161313257612, hip_adduction: 1.0524693501694256}
    pd_gains:
      upper_body: {kp: 36.73214181838298, kd: 1.1286047779808823}
      inter_leg: {kp: 28.1514002208235, kd: 0.25799428058437945}
      stance_knee: {kp: 39.60138758533477, kd: 1.0754077240620907}
      swing_knee: {kp: 2.635188408183717, kd: 0.04790860313844928}
      stance_ankle: {kp: 34.31110295192551, kd: 0.3952673265195142}
      swing_ankle: {kp: 6.67761173854023, kd: 0.4038965826001448}
      hip_adduction: {kp: 15.580646809312293, kd: 1.1334311362037783}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10930580124609543, phi_a_st: 0.08377399628632043, dphi_b: -0.17541491318195804, dphi_k_st: 0.1701517970447535, dphi_k_sw: 0.0783080929509557, dphi_a_st: 0.04662088526947704, bias: -0.2795808227200738}
      inter_leg: {phi_t_st: 0.2197662563708717, phi_il: -0.06720966843873384, phi_k_st: 0.030537601477278006, phi_k_sw: -0.1136181926770409, phi_a_st: 0.12053696198531207, dphi_il: -0.41641511765291167, bias: 0.8131312982613361}
      stance_knee: {phi_k_st: -0.05516458964858852, dphi_k_st: -0.022822116848554383, bias: 0.057673421107952844}
      swing_knee: {phi_k_sw: 0.12637105036336246, dphi_k_sw: 0.005367625417033741, bias: -0.18280555083534455}
      stance_ankle: {phi_b: 0.09222740413795624, phi_k_st: -0.0020108141728919075, phi_a_st: 0.16469577547011915, phi_a_sw: 0.15549915312244095, dphi_t_st: 0.07357002265039488, dphi_il: 0.0969495655134287, dphi_k_st: -0.08782228739593284, dphi_a_st: 0.03216248343632751, dphi_a_sw: 0.032608122304076316, bias: -0.39433032683178415}
      swing_ankle: {phi_a_sw: 0.049038528271950835, dphi_a_sw: 0.17902627556744138, bias: 0.034698886625823336}
      hip_adduction: {phi_a_st: 0.028842076882337996, dphi_a_st: 0.04413506002325976, phi_roll: 0.03837827816516073, phi_yaw: -0.06012624014193266, phi_add: 0.15009160204992233, dphi_roll: 0.3607545250492872, dphi_yaw: 0.09018609723213208, dphi_add: -0.03995979493242255, bias: 0.1500333517906947}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329171692765029, inter_leg: 1.0253976530957312, stance_knee: 0.9731757166476082, swing_knee: 1.0438519544000386, stance_ankle: 0.947531574599533, swing_ankle: 0.947916840130856, hip_adduction: 1.0568241086451895}
    pd_gains:
      upper_body: {kp: 36.71718333314728, kd: 1.1255848306970417}
      inter_leg: {kp: 28.12005229976289, kd: 0.2389293639179593}
      stance_knee: {kp: 39.6506511091376, kd: 1.109558897128028}
      swing_knee: {kp: 2.643320044064694, kd: 0.03316481077350941}
      stance_ankle: {kp: 34.32917638158995, kd: 0.4255117985927985}
      swing_ankle: {kp: 6.710591103874172, kd: 0.41176121266775517}
      hip_adduction: {kp: 15.626021110978206, kd: 1.1300787695971342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09704705349076112, phi_a_st: 0.07349230055068663, dphi_b: -0.1591652842626878, dphi_k_st: 0.17619566715901486, dphi_k_sw: 0.07456364340048019, dphi_a_st: 0.046737752787470284, bias: -0.268054718389821}
      inter_leg: {phi_t_st: 0.21221953284689804, phi_il: -0.06465254698462775, phi_k_st: 0.03903959353466268, phi_k_sw: -0.11654745209556773, phi_a_st: 0.14460217957643984, dphi_il: -0.4263226470480798, bias: 0.807695221776264}
      stance_knee: {phi_k_st: -0.07359912586605949, dphi_k_st: -0.03964093604916885, bias: 0.07229153012236975}
      swing_knee: {phi_k_sw: 0.14387790822681612, dphi_k_sw: 0.01804043232853029, bias: -0.17867816143208812}
      stance_ankle: {phi_b: 0.08400041744068931, phi_k_st: -0.02613298347062047, phi_a_st: 0.1619782367129492, phi_a_sw: 0.13710729888620735, dphi_t_st: 0.04158749237533527, dphi_il: 0.08410347782593022, dphi_k_st: -0.10687192234108221, dphi_a_st: 0.04347674679633626, dphi_a_sw: 0.02774942293557675, bias: -0.40601790569036633}
      swing_ankle: {phi_a_sw: 0.025199945663985632, dphi_a_sw: 0.15893673642870385, bias: 0.040882036994496426}
      hip_adduction: {phi_a_st: 0.09494112833027245, dphi_a_st: 0.05291880652067031, phi_roll: 0.06452515898057642, phi_yaw: -0.06959718515695155, phi_add: 0.18136129711497997, dphi_roll: 0.3761368493519959, dphi_yaw: 0.049363209505258514, dphi_add: -0.03037694814061202, bias: 0.1299019750976093}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9839019364142403, inter_leg: 1.0263314576636184, stance_knee: 1.0301476628063955, swing_knee: 1.0927549182841103, stance_ankle: 0.9708467048002494, swing_ankle: 0.9305946511016273, hip_adduction: 1.0360655725989587}
    pd_gains:
      upper_body: {kp: 36.763642678327756, kd: 1.1000718613522158}
      inter_leg: {kp: 28.112519682978018, kd: 0.26236035567604904}
      stance_knee: {kp: 39.614183946641646, kd: 1.0715577232267381}
      swing_knee: {kp: 2.5444100978977846, kd: 0.04091965115310031}
      stance_ankle: {kp: 34.332887793772066, kd: 0.39447789967467745}
      swing_ankle: {kp: 6.622465258144417, kd: 0.3841276453262693}
      hip_adduction: {kp: 15.613161895837017, kd: 1.1468876843169}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10787426278667465, phi_a_st: 0.0561823180145353, dphi_b: -0.16910894202359977, dphi_k_st: 0.14107772461994492, dphi_k_sw: 0.049307501403344264, dphi_a_st: 0.031947484180696394, bias: -0.2893803768370784}
      inter_leg: {phi_t_st: 0.16551895824793697, phi_il: -0.07121461944993739, phi_k_st: 0.05237359303634195, phi_k_sw: -0.1206958730802012, phi_a_st: 0.13481365725449498, dphi_il: -0.4092425240419995, bias: 0.7762458284650562}
      stance_knee: {phi_k_st: -0.01307232152591227, dphi_k_st: 0.008719411653001805, bias: 0.012856026621184773}
      swing_knee: {phi_k_sw: 0.14556679500577205, dphi_k_sw: 0.04597435520845235, bias: -0.1764527234160447}
      stance_ankle: {phi_b: 0.11843001319809725, phi_k_st: -0.018883664971098016, phi_a_st: 0.15558280899906732, phi_a_sw: 0.15925897798247007, dphi_t_st: 0.04666140813607839, dphi_il: 0.09835959255343381, dphi_k_st: -0.10031448607536672, dphi_a_st: 0.018408438898975754, dphi_a_sw: 0.03716194670086663, bias: -0.3828593659106955}
      swing_ankle: {phi_a_sw: 0.09488238832380108, dphi_a_sw: 0.15647027173133446, bias: 0.03810757895161312}
      hip_adduction: {phi_a_st: 0.005854542717844564, dphi_a_st: -0.01251075628824661, phi_roll: 0.06632401652070431, phi_yaw: -0.0616481976482848, phi_add: 0.17736935628517347, dphi_roll: 0.41033928868664293, dphi_yaw: 0.025760168300018454, dphi_add: -0.026351969139367982, bias: 0.1621794692423291}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358197418298801, inter_leg: 1.0949799439906827, stance_knee: 1.0244462852379514, swing_knee: 1.0918392623497082, stance_ankle: 0.9961559045955807, swing_ankle: 0.8872356816498846, hip_adduction: 1.0248358690156543}
    pd_gains:
      upper_body: {kp: 36.77342192471343, kd: 1.1383379034037606}
      inter_leg: {kp: 28.172053381568926, kd: 0.2711132282660195}
      stance_knee: {kp: 39.60358618053989, kd: 1.1005107009979405}
      swing_knee: {kp: 2.6493977861761917, kd: 0.03655805552670616}
      stance_ankle: {kp: 34.29801011110148, kd: 0.4295348021142191}
      swing_ankle: {kp: 6.677028056551658, kd: 0.42594066628257754}
      hip_adduction: {kp: 15.62864700404089, kd: 1.1375319716538237}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09701088653504512, phi_a_st: 0.048241275557031865, dphi_b: -0.16626309914198237, dphi_k_st: 0.16452785247210197, dphi_k_sw: 0.07013527527994445, dphi_a_st: 0.019071927019033586, bias: -0.2939994096641115}
      inter_leg: {phi_t_st: 0.2204126843187769, phi_il: -0.08868908165419964, phi_k_st: 0.0448904647877311, phi_k_sw: -0.14858321299050162, phi_a_st: 0.12071003587457634, dphi_il: -0.4343907200692191, bias: 0.8000329771618501}
      stance_knee: {phi_k_st: -0.041477174423009244, dphi_k_st: -0.03171545097923722, bias: 0.053662932827083704}
      swing_knee: {phi_k_sw: 0.15516460371327764, dphi_k_sw: 0.03997101718626202, bias: -0.19841617475692622}
      stance_ankle: {phi_b: 0.08963741589412311, phi_k_st: -0.031785507409469706, phi_a_st: 0.15521006892262565, phi_a_sw: 0.15806460178414747, dphi_t_st: 0.045422456903293856, dphi_il: 0.09073101092636089, dphi_k_st: -0.09126234161482324, dphi_a_st: 0.028293835583447825, dphi_a_sw: 0.018512320294230222, bias: -0.40471778450764273}
      swing_ankle: {phi_a_sw: 0.04447181914861787, dphi_a_sw: 0.13603215634679458, bias: 0.029066800870478655}
      hip_adduction: {phi_a_st: 0.04006489111084977, dphi_a_st: 0.049148821893225544, phi_roll: 0.05447921356377407, phi_yaw: -0.05358226641926239, phi_add: 0.15450248473182557, dphi_roll: 0.39935090476733803, dphi_yaw: 0.06999893987076422, dphi_add: -0.03934885834521129, bias: 0.14538684667465504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463972666968722, inter_leg: 1.0838678375414188, stance_knee: 0.9731787876061523, swing_knee: 1.0400340049506172, stance_ankle: 0.9698214300429466, swing_ankle: 0.9503922374882141, hip_adduction: 1.0686523454213117}
    pd_gains:
      upper_body: {kp: 36.778523160214846, kd: 1.1316653811707222}
      inter_leg: {kp: 28.149251652571127, kd: 0.2279640211608352}
      stance_knee: {kp: 39.58909934114787, kd: 1.0945381704183936}
      swing_knee: {kp: 2.5369148143691813, kd: 0.06042601940473659}
      stance_ankle: {kp: 34.33907837325814, kd: 0.4475185812041001}
      swing_ankle: {kp: 6.619402867301775, kd: 0.41203718240696807}
      hip_adduction: {kp: 15.645008077290592, kd: 1.1803617055500875}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09728137307703545, phi_a_st: 0.04344270046885718, dphi_b: -0.17477138365943007, dphi_k_st: 0.18087130339748173, dphi_k_sw: 0.07160779693543497, dphi_a_st: 0.019376674764326047, bias: -0.2802082720750364}
      inter_leg: {phi_t_st: 0.22207340863636865, phi_il: -0.07398820982025975, phi_k_st: 0.04187881152859143, phi_k_sw: -0.1284229955023841, phi_a_st: 0.1418487757814841, dphi_il: -0.4322054927203782, bias: 0.7863414165177506}
      stance_knee: {phi_k_st: -0.03632693897885279, dphi_k_st: -0.04683833837188795, bias: 0.014434778969425615}
      swing_knee: {phi_k_sw: 0.15615417131303613, dphi_k_sw: 0.04038802212805333, bias: -0.17879795300535095}
      stance_ankle: {phi_b: 0.08139385609329447, phi_k_st: -0.03160801318032925, phi_a_st: 0.16291458335583317, phi_a_sw: 0.1534053252201759, dphi_t_st: 0.035954827426468904, dphi_il: 0.08892795526096861, dphi_k_st: -0.1008479149784261, dphi_a_st: 0.04578257059898625, dphi_a_sw: 0.03984503297323959, bias: -0.40883263056568797}
      swing_ankle: {phi_a_sw: 0.04250254547435277, dphi_a_sw: 0.16185362809222345, bias: 0.03144886128262013}
      hip_adduction: {phi_a_st: 0.03519172685569438, dphi_a_st: 0.04360029369581292, phi_roll: 0.05591490700606275, phi_yaw: -0.06015828405116169, phi_add: 0.1546078700773582, dphi_roll: 0.3729665710487802, dphi_yaw: 0.08107150808492941, dphi_add: -0.03570708072703397, bias: 0.1761245263590261}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473202768111982, inter_leg: 1.01283854002169, stance_knee: 1.0149837984753074, swing_knee: 1.0542984954043235, stance_ankle: 0.9778512862553905, swing_ankle: 0.944126944024704, hip_adduction: 1.0670014774855547}
    pd_gains:
      upper_body: {kp: 36.7647988547507, kd: 1.1299883724322122}
      inter_leg: {kp: 28.171959472808485, kd: 0.2744672099354118}
      stance_knee: {kp: 39.60491022935915, kd: 1.099969465648601}
      swing_knee: {kp: 2.5835846704198437, kd: 0.060865985801859916}
      stance_ankle: {kp: 34.34339480934046, kd: 0.4277784318467155}
      swing_ankle: {kp: 6.613362501124864, kd: 0.36820936336426363}
      hip_adduction: {kp: 15.652828065326931, kd: 1.1342214197184846}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09987968373745042, phi_a_st: 0.046687150235851634, dphi_b: -0.17172162202132882, dphi_k_st: 0.1669325517565943, dphi_k_sw: 0.08269898183725613, dphi_a_st: 0.014440499248241158, bias: -0.3111921650887091}
      inter_leg: {phi_t_st: 0.19856055370153075, phi_il: -0.08149328610769584, phi_k_st: 0.06643379558910775, phi_k_sw: -0.1260946465543448, phi_a_st: 0.13226065254530756, dphi_il: -0.43042782795407, bias: 0.8063688994571568}
      stance_knee: {phi_k_st: -0.05607330416544243, dphi_k_st: -0.05324066096978111, bias: 0.05996847588619266}
      swing_knee: {phi_k_sw: 0.10512775549063065, dphi_k_sw: -0.003803437192198478, bias: -0.19195112444970072}
      stance_ankle: {phi_b: 0.06302343042720346, phi_k_st: -0.033185002278422505, phi_a_st: 0.1655801001800573, phi_a_sw: 0.13784399604798733, dphi_t_st: 0.05938138059140145, dphi_il: 0.10155331898297405, dphi_k_st: -0.09727824011180163, dphi_a_st: 0.025438751157185645, dphi_a_sw: 0.028840423906851455, bias: -0.3915088516570419}
      swing_ankle: {phi_a_sw: 0.08539362812828123, dphi_a_sw: 0.13076298522417773, bias: 0.016467967746034973}
      hip_adduction: {phi_a_st: 0.043123639957037996, dphi_a_st: 0.055993341632780275, phi_roll: 0.06783979800986017, phi_yaw: -0.09918687950438886, phi_add: 0.1757167086749686, dphi_roll: 0.3965699009309067, dphi_yaw: 0.06407639404622434, dphi_add: -0.04433809379108964, bias: 0.15366921822962187}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942055991098805, inter_leg: 1.0146714433980772, stance_knee: 0.973970200696155, swing_knee: 1.0872304374187922, stance_ankle: 0.9899481686162519, swing_ankle: 0.9554583846475232, hip_adduction: 1.0164651356580057}
    pd_gains:
      upper_body: {kp: 36.80080123456449, kd: 1.1476001100835829}
      inter_leg: {kp: 28.14137167538812, kd: 0.2357324173292826}
      stance_knee: {kp: 39.57024618467088, kd: 1.0837414101045286}
      swing_knee: {kp: 2.5854536442610967, kd: 0.046219517721409795}
      stance_ankle: {kp: 34.33928021615289, kd: 0.41256960915383584}
      swing_ankle: {kp: 6.58740093212021, kd: 0.4161873086416214}
      hip_adduction: {kp: 15.627733417184237, kd: 1.1014823093320125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09111599443568158, phi_a_st: 0.058623501425130016, dphi_b: -0.21003532234610459, dphi_k_st: 0.14143270162474822, dphi_k_sw: 0.08544117737638704, dphi_a_st: 0.03955722633988075, bias: -0.28406382082832615}
      inter_leg: {phi_t_st: 0.20690392905205815, phi_il: -0.08628234771875551, phi_k_st: 0.059525115047258825, phi_k_sw: -0.10795794250738382, phi_a_st: 0.1273512218870767, dphi_il: -0.435101886986781, bias: 0.7692030041362254}
      stance_knee: {phi_k_st: -0.04970032846130283, dphi_k_st: -0.053754316337362176, bias: 0.055796855572113904}
      swing_knee: {phi_k_sw: 0.13521596386602364, dphi_k_sw: 0.023184289017572073, bias: -0.22320701231122902}
      stance_ankle: {phi_b: 0.08993405168585594, phi_k_st: -0.01779825059451226, phi_a_st: 0.16752314030817855, phi_a_sw: 0.15025055446520816, dphi_t_st: 0.05035526001892273, dphi_il: 0.09134905365503992, dphi_k_st: -0.12925061426238565, dphi_a_st: 0.026012505764001468, dphi_a_sw: 0.03322716721792247, bias: -0.408894726377962}
      swing_ankle: {phi_a_sw: 0.07355532008549252, dphi_a_sw: 0.19178846659224735, bias: 0.027153171612709574}
      hip_adduction: {phi_a_st: 0.07420952935242053, dphi_a_st: 0.03407293756266948, phi_roll: 0.07685220720089046, phi_yaw: -0.06999770210268046, phi_add: 0.1618266300297797, dphi_roll: 0.376522620740582, dphi_yaw: 0.09579043537881594, dphi_add: -0.04234551195264263, bias: 0.1784351372718458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9444869121571654, inter_leg: 1.0125991702993777, stance_knee: 0.9809601522876991, swing_knee: 1.0348110805083788, stance_ankle: 0.9906577647796815, swing_ankle: 0.8864365951644316, hip_adduction: 1.0392073401025765}
    pd_gains:
      upper_body: {kp: 36.75306766651211, kd: 1.1335536943668045}
      inter_leg: {kp: 28.15141502776126, kd: 0.23692803672353}
      stance_knee: {kp: 39.602593058992284, kd: 1.0917749256316303}
      swing_knee: {kp: 2.5425722271149565, kd: 0.04533973941761591}
      stance_ankle: {kp: 34.32102398407764, kd: 0.42499953597141993}
      swing_ankle: {kp: 6.709658247954724, kd: 0.3827014384020604}
      hip_adduction: {kp: 15.612658284483366, kd: 1.1743488872680476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08101357468534526, phi_a_st: 0.06006717476377524, dphi_b: -0.18454980396036147, dphi_k_st: 0.18177538052736883, dphi_k_sw: 0.07629787374615134, dphi_a_st: 0.03044430591179632, bias: -0.2931999963988603}
      inter_leg: {phi_t_st: 0.2027931687175517, phi_il: -0.06061024059024839, phi_k_st: 0.045685473393437065, phi_k_sw: -0.12130949878505043, phi_a_st: 0.13867077809745876, dphi_il: -0.43236033317280415, bias: 0.7717145304264628}
      stance_knee: {phi_k_st: -0.06461521214734312, dphi_k_st: -0.022499102143648926, bias: 0.05928877646570272}
      swing_knee: {phi_k_sw: 0.1439160719697968, dphi_k_sw: -0.0024962302957637905, bias: -0.18665549707187837}
      stance_ankle: {phi_b: 0.11249217549645807, phi_k_st: -0.010709273771662977, phi_a_st: 0.1650612764263598, phi_a_sw: 0.15261686552540707, dphi_t_st: 0.03289750054827528, dphi_il: 0.08889647289292354, dphi_k_st: -0.09231163068042705, dphi_a_st: 0.035480860448451355, dphi_a_sw: 0.02880694113079235, bias: -0.4072008101371567}
      swing_ankle: {phi_a_sw: -0.006162092954733218, dphi_a_sw: 0.15359819973488656, bias: 0.021189998179158915}
      hip_adduction: {phi_a_st: 0.0944437232165071, dphi_a_st: 0.02274767387980195, phi_roll: 0.07783762349661486, phi_yaw: -0.09159014842184333, phi_add: 0.1879494981178434, dphi_roll: 0.38424078893705954, dphi_yaw: 0.05819183948031263, dphi_add: -0.015203004999251188, bias: 0.17918202962801105}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943728857032795, inter_leg: 1.0125991702993777, stance_knee: 0.9803724121624035, swing_knee: 1.0348110805083788, stance_ankle: 0.9744048521303468, swing_ankle: 0.8864365951644316, hip_adduction: 1.0452125949290223}
    pd_gains:
      upper_body: {kp: 36.75306766651211, kd: 1.1216247880803887}
      inter_leg: {kp: 28.15141502776126, kd: 0.23692803672353}
      stance_knee: {kp: 39.602593058992284, kd: 1.0917749256316303}
      swing_knee: {kp: 2.5425722271149565, kd: 0.04696157099985868}
      stance_ankle: {kp: 34.32102398407764, kd: 0.40890361657176655}
      swing_ankle: {kp: 6.709658247954724, kd: 0.3827014384020604}
      hip_adduction: {kp: 15.63101367561684, kd: 1.1743488872680476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08101357468534526, phi_a_st: 0.08916870662491354, dphi_b: -0.18454980396036147, dphi_k_st: 0.18289902045282133, dphi_k_sw: 0.09074130626982278, dphi_a_st: 0.06341497275431504, bias: -0.2931999963988603}
      inter_leg: {phi_t_st: 0.2098231098985456, phi_il: -0.06061024059024839, phi_k_st: 0.05320870959494961, phi_k_sw: -0.12130949878505043, phi_a_st: 0.11376515075585354, dphi_il: -0.42539248895926873, bias: 0.8061187626751707}
      stance_knee: {phi_k_st: -0.06461521214734312, dphi_k_st: -0.022499102143648926, bias: 0.05513576608894563}
      swing_knee: {phi_k_sw: 0.1439160719697968, dphi_k_sw: 0.039595071003064766, bias: -0.22653638851920072}
      stance_ankle: {phi_b: 0.11249217549645807, phi_k_st: -0.010709273771662977, phi_a_st: 0.1650612764263598, phi_a_sw: 0.147812580336138, dphi_t_st: 0.03289750054827528, dphi_il: 0.0960343770384247, dphi_k_st: -0.09231163068042705, dphi_a_st: 0.035480860448451355, dphi_a_sw: 0.02880694113079235, bias: -0.4036031827291877}
      swing_ankle: {phi_a_sw: 0.06397873073576872, dphi_a_sw: 0.15359819973488656, bias: 0.021189998179158915}
      hip_adduction: {phi_a_st: 0.0944437232165071, dphi_a_st: 0.02274767387980195, phi_roll: 0.07783762349661486, phi_yaw: -0.09159014842184333, phi_add: 0.1690571330247722, dphi_roll: 0.38424078893705954, dphi_yaw: 0.05819183948031263, dphi_add: 0.001510144533191802, bias: 0.16604928040813327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404055176887627, inter_leg: 1.0384884113052915, stance_knee: 0.9845994864883455, swing_knee: 1.0271692493163571, stance_ankle: 0.9693655335572685, swing_ankle: 0.9032615826773481, hip_adduction: 1.0400712576991826}
    pd_gains:
      upper_body: {kp: 36.74823472746739, kd: 1.1416614370399292}
      inter_leg: {kp: 28.140461707162448, kd: 0.22747784741574273}
      stance_knee: {kp: 39.60320926104761, kd: 1.100493571427554}
      swing_knee: {kp: 2.538966974568438, kd: 0.04689348247471349}
      stance_ankle: {kp: 34.308402817056425, kd: 0.4364445730774623}
      swing_ankle: {kp: 6.719398347095882, kd: 0.38022003694341316}
      hip_adduction: {kp: 15.601282254078281, kd: 1.1830150547805758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08839006658515983, phi_a_st: 0.05299504552749701, dphi_b: -0.17942523061502305, dphi_k_st: 0.17514744541669408, dphi_k_sw: 0.07712578153847297, dphi_a_st: 0.03507277593512087, bias: -0.2910464845756278}
      inter_leg: {phi_t_st: 0.2177070181922793, phi_il: -0.06281128219522773, phi_k_st: 0.044663781302202915, phi_k_sw: -0.12986622135312714, phi_a_st: 0.1300412593271146, dphi_il: -0.42861302032057086, bias: 0.7766885184385625}
      stance_knee: {phi_k_st: -0.06815427244837469, dphi_k_st: -0.05615011997193326, bias: 0.06692767154304646}
      swing_knee: {phi_k_sw: 0.15436731160700837, dphi_k_sw: -0.00017841835451536114, bias: -0.1807367812998181}
      stance_ankle: {phi_b: 0.11466351809988364, phi_k_st: -0.010298916800629427, phi_a_st: 0.16817859809858812, phi_a_sw: 0.17161465145394347, dphi_t_st: 0.030865871637490418, dphi_il: 0.08930089423079729, dphi_k_st: -0.0866496884523719, dphi_a_st: 0.028170591468330487, dphi_a_sw: 0.031074534511125414, bias: -0.40071849160977496}
      swing_ankle: {phi_a_sw: -0.0008020270979921871, dphi_a_sw: 0.15480091465812204, bias: 0.03579218714133759}
      hip_adduction: {phi_a_st: 0.09791465359393708, dphi_a_st: 0.00674581738151788, phi_roll: 0.06473986113593755, phi_yaw: -0.091386887587876, phi_add: 0.16121797070710941, dphi_roll: 0.3959486908423714, dphi_yaw: 0.06129800783855512, dphi_add: -0.012223884230514452, bias: 0.18110234925010418}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9418069063877057, inter_leg: 1.0297843978142696, stance_knee: 1.0020949959933398, swing_knee: 1.0476480969113613, stance_ankle: 0.9760077036544786, swing_ankle: 0.9394189107312494, hip_adduction: 1.0275501735635315}
    pd_gains:
      upper_body: {kp: 36.74170651230206, kd: 1.1164642259992106}
      inter_leg: {kp: 28.16594822575122, kd: 0.23869350916025528}
      stance_knee: {kp: 39.60108131778099, kd: 1.1101179472352356}
      swing_knee: {kp: 2.5987621296728287, kd: 0.042699712699099675}
      stance_ankle: {kp: 34.345346898221784, kd: 0.40844316222790056}
      swing_ankle: {kp: 6.632644601647955, kd: 0.4186775795205119}
      hip_adduction: {kp: 15.625176423321447, kd: 1.1558254446719738}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11882668615293646, phi_a_st: 0.07032042889499972, dphi_b: -0.1795223419632803, dphi_k_st: 0.18961087074914806, dphi_k_sw: 0.10486144279746622, dphi_a_st: 0.07061696942498331, bias: -0.25316245379823216}
      inter_leg: {phi_t_st: 0.21195233999673133, phi_il: -0.07295527405171723, phi_k_st: 0.05459093794269041, phi_k_sw: -0.12288515999368192, phi_a_st: 0.1303823727353014, dphi_il: -0.4283506391884242, bias: 0.7755252383855232}
      stance_knee: {phi_k_st: -0.042630691970592556, dphi_k_st: -0.03023142108579687, bias: 0.06054453281138973}
      swing_knee: {phi_k_sw: 0.13305184596378533, dphi_k_sw: 0.05293122480451889, bias: -0.1556834949985559}
      stance_ankle: {phi_b: 0.08454719678462902, phi_k_st: -0.01213214564252883, phi_a_st: 0.16642411691526696, phi_a_sw: 0.1563204701554664, dphi_t_st: 0.0368919195863577, dphi_il: 0.08344587091728164, dphi_k_st: -0.10803657043774897, dphi_a_st: 0.04357859524049495, dphi_a_sw: 0.007914804074300563, bias: -0.4006015405708064}
      swing_ankle: {phi_a_sw: 0.06150237510197434, dphi_a_sw: 0.21560834416440988, bias: 0.028589969287783422}
      hip_adduction: {phi_a_st: 0.06340184355663928, dphi_a_st: 0.04015178680284991, phi_roll: 0.06246369918824142, phi_yaw: -0.07240045512308137, phi_add: 0.1890624843835348, dphi_roll: 0.37707961018857533, dphi_yaw: 0.09573274070004319, dphi_add: 0.016828394369869625, bias: 0.16689657561271828}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.944636986918912, inter_leg: 1.0423021091780815, stance_knee: 1.0416541809784325, swing_knee: 1.0727424657213307, stance_ankle: 0.9743940460829529, swing_ankle: 0.9053961467054905, hip_adduction: 1.0310533274743614}
    pd_gains:
      upper_body: {kp: 36.73697455714354, kd: 1.1587775646812444}
      inter_leg: {kp: 28.13292235427184, kd: 0.22814784790622236}
      stance_knee: {kp: 39.612221559148935, kd: 1.0889150040493125}
      swing_knee: {kp: 2.5270227917348964, kd: 0.0594351550477354}
      stance_ankle: {kp: 34.31210151285982, kd: 0.4021420064433664}
      swing_ankle: {kp: 6.6193068793741805, kd: 0.3975469879742972}
      hip_adduction: {kp: 15.614022632723133, kd: 1.1624792046012329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08601134901366664, phi_a_st: 0.01270888231117545, dphi_b: -0.17839167226867386, dphi_k_st: 0.17847993004782656, dphi_k_sw: 0.09614052862885679, dphi_a_st: 0.050162538785251426, bias: -0.2964953068603736}
      inter_leg: {phi_t_st: 0.22276918460489475, phi_il: -0.08265171865795515, phi_k_st: 0.038631543421074506, phi_k_sw: -0.12947810975875435, phi_a_st: 0.10590742242199304, dphi_il: -0.4346770177271023, bias: 0.7994729228806275}
      stance_knee: {phi_k_st: -0.03442898596001966, dphi_k_st: -0.05642981384553787, bias: 0.029197730230998187}
      swing_knee: {phi_k_sw: 0.16282941162553063, dphi_k_sw: 0.011216502967044222, bias: -0.19096697837980295}
      stance_ankle: {phi_b: 0.08787973254270567, phi_k_st: -0.02848624983765736, phi_a_st: 0.15108655885885874, phi_a_sw: 0.156937104427983, dphi_t_st: 0.03089107119043785, dphi_il: 0.10212069473296569, dphi_k_st: -0.0989109457615857, dphi_a_st: 0.028564741192882537, dphi_a_sw: 0.02757607595942287, bias: -0.4155874263630456}
      swing_ankle: {phi_a_sw: 0.0015439313169326827, dphi_a_sw: 0.15259684288942701, bias: 0.02598192588905682}
      hip_adduction: {phi_a_st: 0.07191473920095875, dphi_a_st: 0.033118624962277965, phi_roll: 0.04099773296473144, phi_yaw: -0.06817249312578172, phi_add: 0.18600329122870968, dphi_roll: 0.3865604695859842, dphi_yaw: 0.07824247704404201, dphi_add: 0.01875845790692219, bias: 0.14901895403825802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9649266875130358, inter_leg: 1.0141214816716366, stance_knee: 0.9869168763004198, swing_knee: 1.0255150113779745, stance_ankle: 0.9671188996548745, swing_ankle: 0.8901819535365767, hip_adduction: 1.0600104358091953}
    pd_gains:
      upper_body: {kp: 36.74621410857552, kd: 1.1146224739904746}
      inter_leg: {kp: 28.135979922328833, kd: 0.2287943256286882}
      stance_knee: {kp: 39.62007184101148, kd: 1.082137833795348}
      swing_knee: {kp: 2.530699469820073, kd: 0.045265248810421876}
      stance_ankle: {kp: 34.269919538103515, kd: 0.41045499948533465}
      swing_ankle: {kp: 6.693978854470277, kd: 0.3747131895419008}
      hip_adduction: {kp: 15.617249228456926, kd: 1.189935951726083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12694696009810108, phi_a_st: 0.07941773281366268, dphi_b: -0.18118415813233646, dphi_k_st: 0.1719860815659236, dphi_k_sw: 0.10216645490030511, dphi_a_st: 0.07719386847376168, bias: -0.2604026025328691}
      inter_leg: {phi_t_st: 0.20897863229427655, phi_il: -0.052847310175671486, phi_k_st: 0.04930532253132489, phi_k_sw: -0.13339604356879786, phi_a_st: 0.11506809491954816, dphi_il: -0.4372204198676071, bias: 0.7972797069478297}
      stance_knee: {phi_k_st: -0.07283697093085151, dphi_k_st: -0.017044341315686714, bias: 0.05589558483269624}
      swing_knee: {phi_k_sw: 0.16035328580938696, dphi_k_sw: -0.007271462335057877, bias: -0.2269569945261506}
      stance_ankle: {phi_b: 0.1040708162199437, phi_k_st: 0.014823135084159268, phi_a_st: 0.17058909851455623, phi_a_sw: 0.14538689096421595, dphi_t_st: 0.033491333455476294, dphi_il: 0.08371801215439484, dphi_k_st: -0.11493556937201448, dphi_a_st: 0.03603752145856377, dphi_a_sw: 0.0434434790736074, bias: -0.4185367466590572}
      swing_ankle: {phi_a_sw: 0.04171751757437653, dphi_a_sw: 0.15227163214089723, bias: 0.02578529993840612}
      hip_adduction: {phi_a_st: 0.07175602995348664, dphi_a_st: 0.032328532376584805, phi_roll: 0.07932598449203687, phi_yaw: -0.08292649058265879, phi_add: 0.16455685187860117, dphi_roll: 0.35789835189629793, dphi_yaw: 0.06176500723870841, dphi_add: -0.014338436172831034, bias: 0.14651765877073203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93919401750564, inter_leg: 1.029537600382657, stance_knee: 0.9450377682403198, swing_knee: 1.037977092717188, stance_ankle: 0.954361099472519, swing_ankle: 0.9119601714512907, hip_adduction: 1.0303170283860645}
    pd_gains:
      upper_body: {kp: 36.74591251837731, kd: 1.1484322827315627}
      inter_leg: {kp: 28.157653893335056, kd: 0.22714600627059578}
      stance_knee: {kp: 39.60899281246315, kd: 1.097221374411433}
      swing_knee: {kp: 2.58981630988108, kd: 0.0565941672195855}
      stance_ankle: {kp: 34.329321327278905, kd: 0.3912258519242463}
      swing_ankle: {kp: 6.620031659132891, kd: 0.3819502025624754}
      hip_adduction: {kp: 15.550701436500479, kd: 1.1728914364620453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1172061859954874, phi_a_st: 0.021454202623431628, dphi_b: -0.1781737691337389, dphi_k_st: 0.17867705749916565, dphi_k_sw: 0.09052977580035351, dphi_a_st: 0.05359962139565681, bias: -0.29926809344364225}
      inter_leg: {phi_t_st: 0.22259969397967563, phi_il: -0.04797254582840286, phi_k_st: 0.05108873276105448, phi_k_sw: -0.1351137876431363, phi_a_st: 0.10303988597038764, dphi_il: -0.42247527995235584, bias: 0.8021625394358259}
      stance_knee: {phi_k_st: -0.025994571733674587, dphi_k_st: -0.02342294537507973, bias: 0.04924233023306249}
      swing_knee: {phi_k_sw: 0.11687825900213915, dphi_k_sw: -0.0017486723554547123, bias: -0.18903793044588696}
      stance_ankle: {phi_b: 0.092496695256021, phi_k_st: -0.027430401755983776, phi_a_st: 0.14892149512709243, phi_a_sw: 0.15553327316342103, dphi_t_st: 0.047482169735803506, dphi_il: 0.09736786032523509, dphi_k_st: -0.10478860637027279, dphi_a_st: 0.027450018650025543, dphi_a_sw: 0.024788601061206027, bias: -0.3838893300755549}
      swing_ankle: {phi_a_sw: 0.02221089897210426, dphi_a_sw: 0.14248029514957625, bias: 0.03035032591011557}
      hip_adduction: {phi_a_st: 0.0683182284396481, dphi_a_st: 0.02810432737910193, phi_roll: 0.05171822722439001, phi_yaw: -0.07639381367407914, phi_add: 0.17552261040751033, dphi_roll: 0.40110248544996946, dphi_yaw: 0.07714610471053554, dphi_add: -0.05706905715773414, bias: 0.14858496974610994}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395214801544903, inter_leg: 1.0336099117411224, stance_knee: 1.001650166739829, swing_knee: 1.0772526448422977, stance_ankle: 0.9825510560469528, swing_ankle: 0.9506972992753244, hip_adduction: 1.037127061174812}
    pd_gains:
      upper_body: {kp: 36.75620092681312, kd: 1.155983750630292}
      inter_leg: {kp: 28.14401488839548, kd: 0.22023592463536412}
      stance_knee: {kp: 39.61069116549935, kd: 1.0801955797871825}
      swing_knee: {kp: 2.589910403876283, kd: 0.05092623170314123}
      stance_ankle: {kp: 34.293073495430654, kd: 0.4095007508239207}
      swing_ankle: {kp: 6.709588379958327, kd: 0.418364380987474}
      hip_adduction: {kp: 15.667190777446207, kd: 1.1846503329130906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1324359231646386, phi_a_st: 0.0587313714885494, dphi_b: -0.19103487428119773, dphi_k_st: 0.20071175614295939, dphi_k_sw: 0.060813867865804457, dphi_a_st: 0.0826423980129659, bias: -0.26339020849182915}
      inter_leg: {phi_t_st: 0.17860011752060717, phi_il: -0.07750996005292622, phi_k_st: 0.04170820496039697, phi_k_sw: -0.12475306712541691, phi_a_st: 0.12413449703299317, dphi_il: -0.4219004324665591, bias: 0.7764953075264299}
      stance_knee: {phi_k_st: -0.04416498138820187, dphi_k_st: -0.02850947588420674, bias: 0.061967959992960085}
      swing_knee: {phi_k_sw: 0.1314018064435258, dphi_k_sw: 0.05333425482449174, bias: -0.15546451898965438}
      stance_ankle: {phi_b: 0.09795791507487035, phi_k_st: -0.007517098773703891, phi_a_st: 0.1708056522946525, phi_a_sw: 0.14767332275955958, dphi_t_st: 0.008968240349560236, dphi_il: 0.0653753087964858, dphi_k_st: -0.0946451427889905, dphi_a_st: 0.022338236110206116, dphi_a_sw: 0.03996916452827973, bias: -0.40288848304798314}
      swing_ankle: {phi_a_sw: 0.01800333518321645, dphi_a_sw: 0.15380389497603772, bias: 0.018492132625760178}
      hip_adduction: {phi_a_st: 0.04451265533241459, dphi_a_st: 0.018438171507983825, phi_roll: 0.07376201784669406, phi_yaw: -0.08838707475164481, phi_add: 0.18729445069861236, dphi_roll: 0.39253890539785175, dphi_yaw: 0.08064182469853279, dphi_add: -0.05160280588105556, bias: 0.13590722994656632}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465709646033912, inter_leg: 1.0390570968751833, stance_knee: 1.0116918931123917, swing_knee: 1.0808073633224544, stance_ankle: 0.9754870218488939, swing_ankle: 0.9466480235819845, hip_adduction: 1.0214081389809697}
    pd_gains:
      upper_body: {kp: 36.74397151400323, kd: 1.1441727196359917}
      inter_leg: {kp: 28.162717534329882, kd: 0.24205352210079095}
      stance_knee: {kp: 39.60162471945282, kd: 1.0922786486811742}
      swing_knee: {kp: 2.5905357030815983, kd: 0.042952985672854146}
      stance_ankle: {kp: 34.27433543035248, kd: 0.42037181736629203}
      swing_ankle: {kp: 6.7151233714783976, kd: 0.4141227342627127}
      hip_adduction: {kp: 15.667847438851966, kd: 1.1599442182835618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1148727186848967, phi_a_st: 0.06308701183468676, dphi_b: -0.15525220960949623, dphi_k_st: 0.2007151619107066, dphi_k_sw: 0.10585673557383757, dphi_a_st: 0.07024187478950407, bias: -0.2531669348193289}
      inter_leg: {phi_t_st: 0.1898597624485178, phi_il: -0.08993135938815548, phi_k_st: 0.03768956515734102, phi_k_sw: -0.1202105349013833, phi_a_st: 0.16031860610519824, dphi_il: -0.4147967372611247, bias: 0.7802486064762523}
      stance_knee: {phi_k_st: -0.06375900704122346, dphi_k_st: -0.03425767691704538, bias: 0.0645655736415479}
      swing_knee: {phi_k_sw: 0.14706291876077895, dphi_k_sw: 0.022681814278660426, bias: -0.16381803729652755}
      stance_ankle: {phi_b: 0.08641182160802478, phi_k_st: -0.022616035329268615, phi_a_st: 0.16909180308639074, phi_a_sw: 0.14333175497264442, dphi_t_st: 0.03196773995624988, dphi_il: 0.06154871778572701, dphi_k_st: -0.10235113818776992, dphi_a_st: 0.04099219036294361, dphi_a_sw: 0.015310224447080942, bias: -0.396189493254181}
      swing_ankle: {phi_a_sw: 0.03783803554103307, dphi_a_sw: 0.18083104652782586, bias: 0.01058735539922159}
      hip_adduction: {phi_a_st: 0.06438302356672462, dphi_a_st: 0.03186372238199809, phi_roll: 0.07553433290988638, phi_yaw: -0.0845927862915212, phi_add: 0.1962069981360552, dphi_roll: 0.39452319202435226, dphi_yaw: 0.08708240085159763, dphi_add: 0.00411356954255308, bias: 0.12803488884853217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396360640057598, inter_leg: 1.0407610284235413, stance_knee: 1.0201062837872956, swing_knee: 1.0753840725516206, stance_ankle: 0.9644899993595254, swing_ankle: 0.9529858171401968, hip_adduction: 1.0389354067054155}
    pd_gains:
      upper_body: {kp: 36.762712472668916, kd: 1.1569411243321062}
      inter_leg: {kp: 28.12639067113257, kd: 0.2514850032614073}
      stance_knee: {kp: 39.61343591081685, kd: 1.1014693347045517}
      swing_knee: {kp: 2.5962829638902694, kd: 0.03670506470513516}
      stance_ankle: {kp: 34.32649831963262, kd: 0.41010406401520605}
      swing_ankle: {kp: 6.627110465811641, kd: 0.42054100260754174}
      hip_adduction: {kp: 15.54556129720859, kd: 1.1447120518242337}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236615461305422, phi_a_st: 0.05911857778511445, dphi_b: -0.18466980397843902, dphi_k_st: 0.18283599852740845, dphi_k_sw: 0.05366053404152569, dphi_a_st: 0.07473302562850924, bias: -0.23842990074429585}
      inter_leg: {phi_t_st: 0.2053778625105783, phi_il: -0.050923766659040144, phi_k_st: 0.03898042249067775, phi_k_sw: -0.13019621657379332, phi_a_st: 0.11448770894566292, dphi_il: -0.41239641802297916, bias: 0.7874110567862228}
      stance_knee: {phi_k_st: -0.06335231449820777, dphi_k_st: -0.03264215055926964, bias: 0.06923217144496704}
      swing_knee: {phi_k_sw: 0.1325105713021339, dphi_k_sw: 0.048194990196406925, bias: -0.21874998795744865}
      stance_ankle: {phi_b: 0.07077501608344645, phi_k_st: -0.01600654685752893, phi_a_st: 0.16028346684736416, phi_a_sw: 0.15924358240238567, dphi_t_st: 0.03712205922689229, dphi_il: 0.07599622094123648, dphi_k_st: -0.09934487049615827, dphi_a_st: 0.04653683508572656, dphi_a_sw: 0.024813628672162087, bias: -0.4168241738971635}
      swing_ankle: {phi_a_sw: 0.0438621622548788, dphi_a_sw: 0.19487799125227281, bias: 0.011589523354837882}
      hip_adduction: {phi_a_st: 0.06913467750625187, dphi_a_st: -0.018231345880682627, phi_roll: 0.07366156342772875, phi_yaw: -0.08284319620194504, phi_add: 0.17812793078642425, dphi_roll: 0.3546150354156314, dphi_yaw: 0.0897808882597106, dphi_add: 0.01918776193370806, bias: 0.1313079459899395}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410886619012967, inter_leg: 1.001080799284912, stance_knee: 0.9891763367207628, swing_knee: 1.0933033913497172, stance_ankle: 0.950996128541891, swing_ankle: 0.9289174396180263, hip_adduction: 1.0518554799220048}
    pd_gains:
      upper_body: {kp: 36.760616565339205, kd: 1.1520895764518742}
      inter_leg: {kp: 28.150650340183958, kd: 0.24604624851912452}
      stance_knee: {kp: 39.60836576907988, kd: 1.1046887785733317}
      swing_knee: {kp: 2.6080550245585443, kd: 0.0347959193905744}
      stance_ankle: {kp: 34.334743035824516, kd: 0.39515272381410677}
      swing_ankle: {kp: 6.7068317546215965, kd: 0.4077782604371819}
      hip_adduction: {kp: 15.538691330547849, kd: 1.154556964799516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12452765660474885, phi_a_st: 0.0585897077674351, dphi_b: -0.20232137311035697, dphi_k_st: 0.1966364635647288, dphi_k_sw: 0.06957215551787908, dphi_a_st: 0.07701696947911062, bias: -0.2628128499344559}
      inter_leg: {phi_t_st: 0.187075875137913, phi_il: -0.06859333215510974, phi_k_st: 0.04458306170779312, phi_k_sw: -0.13334647305965178, phi_a_st: 0.12599974074164347, dphi_il: -0.437224046806422, bias: 0.7996651170168309}
      stance_knee: {phi_k_st: -0.052648845356035714, dphi_k_st: -0.031838860131066814, bias: 0.05673756182836981}
      swing_knee: {phi_k_sw: 0.12227849646855954, dphi_k_sw: 0.040018642352529055, bias: -0.2270662001312415}
      stance_ankle: {phi_b: 0.08808538530544123, phi_k_st: -0.028737707648345358, phi_a_st: 0.17298221776726588, phi_a_sw: 0.1428307523693867, dphi_t_st: 0.040530584971846625, dphi_il: 0.07418815284651052, dphi_k_st: -0.07875449691481162, dphi_a_st: 0.03214163004978333, dphi_a_sw: 0.022680231877884805, bias: -0.3907223316675577}
      swing_ankle: {phi_a_sw: 0.04115292005408281, dphi_a_sw: 0.13927443234170542, bias: 0.0515284816612053}
      hip_adduction: {phi_a_st: 0.047380958190465366, dphi_a_st: 0.00015648934144579883, phi_roll: 0.08314596801008557, phi_yaw: -0.07126836356564323, phi_add: 0.17871743802224543, dphi_roll: 0.34542031780197535, dphi_yaw: 0.07549714635631338, dphi_add: 0.012203216703933002, bias: 0.13340324221780145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356728081283682, inter_leg: 0.9908470694650787, stance_knee: 0.9918620212593898, swing_knee: 1.0916937495427805, stance_ankle: 0.9510227309584102, swing_ankle: 0.9292917702814747, hip_adduction: 1.046428040944028}
    pd_gains:
      upper_body: {kp: 36.75912837432781, kd: 1.1512998440743278}
      inter_leg: {kp: 28.154570398952128, kd: 0.2520586515433033}
      stance_knee: {kp: 39.606733606353714, kd: 1.1003829757544752}
      swing_knee: {kp: 2.604932111928528, kd: 0.027724327256265672}
      stance_ankle: {kp: 34.33581885274565, kd: 0.3992605535403781}
      swing_ankle: {kp: 6.703969080457823, kd: 0.4126412550369461}
      hip_adduction: {kp: 15.53334582309322, kd: 1.1493786344707786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1221589073865065, phi_a_st: 0.053333712962140005, dphi_b: -0.20056241537268069, dphi_k_st: 0.20063118510711628, dphi_k_sw: 0.06265760912309783, dphi_a_st: 0.07487723422810785, bias: -0.2767670857661351}
      inter_leg: {phi_t_st: 0.18680097146197966, phi_il: -0.06803088252857555, phi_k_st: 0.053994290621915186, phi_k_sw: -0.13258529404613806, phi_a_st: 0.13028712776344914, dphi_il: -0.4380762336184237, bias: 0.8029819985682539}
      stance_knee: {phi_k_st: -0.05482337459693566, dphi_k_st: -0.03557436506568373, bias: 0.05829522703744287}
      swing_knee: {phi_k_sw: 0.11336048876466238, dphi_k_sw: 0.03484442291528951, bias: -0.22803476533317685}
      stance_ankle: {phi_b: 0.08875586315581668, phi_k_st: -0.027774573806101092, phi_a_st: 0.17674150364079436, phi_a_sw: 0.1419563632825176, dphi_t_st: 0.04194582390068175, dphi_il: 0.0775301263255294, dphi_k_st: -0.08572552337686382, dphi_a_st: 0.0354867729338041, dphi_a_sw: 0.01708670344889522, bias: -0.3854256972481639}
      swing_ankle: {phi_a_sw: 0.04822375948435513, dphi_a_sw: 0.14011665284673716, bias: 0.04264040847798867}
      hip_adduction: {phi_a_st: 0.05281793110850692, dphi_a_st: -0.0008415633965083316, phi_roll: 0.08773690704664659, phi_yaw: -0.07578380340841455, phi_add: 0.17931423825160092, dphi_roll: 0.3501308282536776, dphi_yaw: 0.07544997038189813, dphi_add: 0.01936262036768993, bias: 0.14195786672573574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9579292280125702, inter_leg: 1.037016562082458, stance_knee: 0.9924982079198634, swing_knee: 1.0655036488242453, stance_ankle: 0.9442136013612275, swing_ankle: 0.9333178322586442, hip_adduction: 1.0560486944495557}
    pd_gains:
      upper_body: {kp: 36.76284243725725, kd: 1.1557633876407392}
      inter_leg: {kp: 28.14013937221845, kd: 0.25174198881683624}
      stance_knee: {kp: 39.60502585874373, kd: 1.0933286394067707}
      swing_knee: {kp: 2.59010481598316, kd: 0.0361327496260456}
      stance_ankle: {kp: 34.33839348810734, kd: 0.39468979943205146}
      swing_ankle: {kp: 6.6936374092370325, kd: 0.4273909089334125}
      hip_adduction: {kp: 15.554595833729374, kd: 1.1606724431385775}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12900157002018586, phi_a_st: 0.059226050769715974, dphi_b: -0.16663527178431675, dphi_k_st: 0.2022803005914321, dphi_k_sw: 0.06296325371019082, dphi_a_st: 0.06664488983674553, bias: -0.2571052040808716}
      inter_leg: {phi_t_st: 0.1877078919716416, phi_il: -0.08922348050959533, phi_k_st: 0.05742900030224368, phi_k_sw: -0.1345497319939987, phi_a_st: 0.1635905629335346, dphi_il: -0.40261147370468386, bias: 0.8055615312780011}
      stance_knee: {phi_k_st: -0.06195809180902335, dphi_k_st: -0.039162050091394104, bias: 0.05115060524350577}
      swing_knee: {phi_k_sw: 0.11703310974273227, dphi_k_sw: 0.02200183876368877, bias: -0.17327639919681642}
      stance_ankle: {phi_b: 0.07553915117324994, phi_k_st: -0.020965635007535774, phi_a_st: 0.1838838875864921, phi_a_sw: 0.14025160394466313, dphi_t_st: 0.02801323981055956, dphi_il: 0.07859945476487011, dphi_k_st: -0.08007783122882468, dphi_a_st: 0.03755070270741492, dphi_a_sw: 0.02437512268877685, bias: -0.3841010032738277}
      swing_ankle: {phi_a_sw: 0.05055825358768887, dphi_a_sw: 0.1302212713014554, bias: 0.03943159657619355}
      hip_adduction: {phi_a_st: 0.058437239116034906, dphi_a_st: 0.035809578234628714, phi_roll: 0.0954447101345541, phi_yaw: -0.10145580204136409, phi_add: 0.19914189749499497, dphi_roll: 0.3519783125137315, dphi_yaw: 0.08813821722140912, dphi_add: 0.018621416608207243, bias: 0.1442134955151165}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.960145101222414, inter_leg: 0.9952126927718342, stance_knee: 0.983171693143176, swing_knee: 1.0703439165307378, stance_ankle: 0.9558591638787729, swing_ankle: 0.9036957565245937, hip_adduction: 1.0431717948738894}
    pd_gains:
      upper_body: {kp: 36.76009910554781, kd: 1.1702089622102423}
      inter_leg: {kp: 28.156288962061442, kd: 0.24923883020278612}
      stance_knee: {kp: 39.61901252056848, kd: 1.1138867215353017}
      swing_knee: {kp: 2.594866851192051, kd: 0.04001942015507407}
      stance_ankle: {kp: 34.29516970459103, kd: 0.3897854755383197}
      swing_ankle: {kp: 6.70712466707643, kd: 0.40157489120059997}
      hip_adduction: {kp: 15.568427637126497, kd: 1.187118343998685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11064397342308908, phi_a_st: 0.07430577693026744, dphi_b: -0.18512998600134445, dphi_k_st: 0.1828927160508672, dphi_k_sw: 0.065636155738615, dphi_a_st: 0.05745077070606875, bias: -0.2824853640397597}
      inter_leg: {phi_t_st: 0.20693039118352483, phi_il: -0.08367547693703258, phi_k_st: 0.04518501431647341, phi_k_sw: -0.12794965583464835, phi_a_st: 0.12026877166125255, dphi_il: -0.4225658428753077, bias: 0.8240431549467354}
      stance_knee: {phi_k_st: -0.05573958724082303, dphi_k_st: -0.03342211190697446, bias: 0.07056231988159709}
      swing_knee: {phi_k_sw: 0.11056551992607043, dphi_k_sw: 0.03602287749662935, bias: -0.16986475760169953}
      stance_ankle: {phi_b: 0.07518875553728138, phi_k_st: -0.03554517671772936, phi_a_st: 0.16034673774235356, phi_a_sw: 0.14356810792976538, dphi_t_st: 0.03582537989038907, dphi_il: 0.0815169808910392, dphi_k_st: -0.10404769422110814, dphi_a_st: 0.036025503227760755, dphi_a_sw: 0.015606887121979333, bias: -0.38526923585597084}
      swing_ankle: {phi_a_sw: 0.04287073102881004, dphi_a_sw: 0.16974157338389273, bias: 0.032811780942687545}
      hip_adduction: {phi_a_st: 0.0734282427573599, dphi_a_st: 0.0007327861563526069, phi_roll: 0.08832836036958082, phi_yaw: -0.08275789710629779, phi_add: 0.17496950771040237, dphi_roll: 0.34590737311696357, dphi_yaw: 0.07303051469362123, dphi_add: 0.017181511703864998, bias: 0.1267424186257667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412386881869722, inter_leg: 1.0036918786311941, stance_knee: 0.9902349169652189, swing_knee: 1.0827112370228988, stance_ankle: 0.9875993942693574, swing_ankle: 0.9274444665776936, hip_adduction: 1.0335484588123809}
    pd_gains:
      upper_body: {kp: 36.736525042835616, kd: 1.1566935306000368}
      inter_leg: {kp: 28.143239097174053, kd: 0.2643589437701914}
      stance_knee: {kp: 39.60774073536134, kd: 1.1058907493627392}
      swing_knee: {kp: 2.6013240181590898, kd: 0.05720080235416978}
      stance_ankle: {kp: 34.32749858939461, kd: 0.4011244901120596}
      swing_ankle: {kp: 6.707347625083407, kd: 0.41811096537860015}
      hip_adduction: {kp: 15.673818294898496, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12474561188628688, phi_a_st: 0.050821670677966516, dphi_b: -0.13446122057130638, dphi_k_st: 0.21801511761893197, dphi_k_sw: 0.07845248985395625, dphi_a_st: 0.06599606071486726, bias: -0.28421419780016066}
      inter_leg: {phi_t_st: 0.1788610022211078, phi_il: -0.07001875807650164, phi_k_st: 0.04902259765650106, phi_k_sw: -0.12185698905591731, phi_a_st: 0.12825602942922126, dphi_il: -0.41982068393251226, bias: 0.8126815984841355}
      stance_knee: {phi_k_st: -0.049128899230391335, dphi_k_st: -0.028800651575345317, bias: 0.07065971455887501}
      swing_knee: {phi_k_sw: 0.1395978931418295, dphi_k_sw: 0.02000297400217106, bias: -0.1487785904619532}
      stance_ankle: {phi_b: 0.08638241552513796, phi_k_st: -0.02469316748334511, phi_a_st: 0.17856347914282616, phi_a_sw: 0.14995826641738974, dphi_t_st: 0.019269536797908413, dphi_il: 0.07606114724906726, dphi_k_st: -0.09545828529050433, dphi_a_st: 0.02984503654480846, dphi_a_sw: 0.03376441453254441, bias: -0.3977166629307076}
      swing_ankle: {phi_a_sw: 0.02538239651393178, dphi_a_sw: 0.1417337287053672, bias: 0.01689559130444335}
      hip_adduction: {phi_a_st: 0.04273204002245445, dphi_a_st: 0.04069190668853963, phi_roll: 0.0977933685539405, phi_yaw: -0.07977940823495938, phi_add: 0.18005281972792647, dphi_roll: 0.3498812774343805, dphi_yaw: 0.07589777842141762, dphi_add: 0.008178151775058838, bias: 0.13597116672326226}

population:
  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9628221635747459, inter_leg: 1.0139978362391309, stance_knee: 1.0197315583379727, swing_knee: 1.0970908514183093, stance_ankle: 1.0296539664250883, swing_ankle: 0.9412873588149028, hip_adduction: 1.03891942743471}
    pd_gains:
      upper_body: {kp: 36.7582934313254, kd: 1.1498806199469571}
      inter_leg: {kp: 28.138238152188887, kd: 0.24553916707749313}
      stance_knee: {kp: 39.616875377860886, kd: 1.0959557842092276}
      swing_knee: {kp: 2.5878529249507056, kd: 0.06257061098393597}
      stance_ankle: {kp: 34.32804234968538, kd: 0.41695344895985875}
      swing_ankle: {kp: 6.7091623653506005, kd: 0.39515379259898886}
      hip_adduction: {kp: 15.670721591434782, kd: 1.1701736837230368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11268230917434982, phi_a_st: 0.063399949350983, dphi_b: -0.16410251673927193, dphi_k_st: 0.18842178651764394, dphi_k_sw: 0.08557099368608267, dphi_a_st: 0.07179600401639381, bias: -0.27425383124906416}
      inter_leg: {phi_t_st: 0.2301475814445991, phi_il: -0.07034725353046754, phi_k_st: 0.031677773090371376, phi_k_sw: -0.13450925734568053, phi_a_st: 0.11134002601701504, dphi_il: -0.42233912826359, bias: 0.8188072800278627}
      stance_knee: {phi_k_st: -0.05580458897104779, dphi_k_st: -0.016204398778946763, bias: 0.07156465388676593}
      swing_knee: {phi_k_sw: 0.07105645827879312, dphi_k_sw: -0.0012361603882857734, bias: -0.1681602863211314}
      stance_ankle: {phi_b: 0.09692989376225268, phi_k_st: -0.02061409134716952, phi_a_st: 0.13439586691093983, phi_a_sw: 0.1384910235513331, dphi_t_st: 0.04569982638106073, dphi_il: 0.07524177608526676, dphi_k_st: -0.12063763637232561, dphi_a_st: 0.02054352113004751, dphi_a_sw: 0.03065760472889102, bias: -0.3868776397870825}
      swing_ankle: {phi_a_sw: 0.032806278935151714, dphi_a_sw: 0.13301524744494797, bias: 0.054026664892819945}
      hip_adduction: {phi_a_st: 0.04423119331038165, dphi_a_st: 0.022167766414161807, phi_roll: 0.07822026805420991, phi_yaw: -0.07833877770837101, phi_add: 0.19362336617855935, dphi_roll: 0.3806144108493836, dphi_yaw: 0.07457334495117988, dphi_add: 0.013465673513121045, bias: 0.13513600130984205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9702981864243269, inter_leg: 0.9960395497266731, stance_knee: 1.0147743434906744, swing_knee: 1.0595509814334918, stance_ankle: 1.0266809952165565, swing_ankle: 0.9293379851151425, hip_adduction: 1.0374269884364367}
    pd_gains:
      upper_body: {kp: 36.73313918961316, kd: 1.150022450908864}
      inter_leg: {kp: 28.1345279113861, kd: 0.2506597311047268}
      stance_knee: {kp: 39.59079093051526, kd: 1.0967807373831953}
      swing_knee: {kp: 2.5928527752539186, kd: 0.04300839999862671}
      stance_ankle: {kp: 34.33856633306014, kd: 0.4011460665555447}
      swing_ankle: {kp: 6.711534224904234, kd: 0.4093120280365943}
      hip_adduction: {kp: 15.56929953731471, kd: 1.1823513364695626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1232063466382789, phi_a_st: 0.060738348676393536, dphi_b: -0.15662411474537447, dphi_k_st: 0.14069928467861972, dphi_k_sw: 0.0884370021854091, dphi_a_st: 0.06843826627628395, bias: -0.2684819255869712}
      inter_leg: {phi_t_st: 0.18479074861652056, phi_il: -0.07117724974218796, phi_k_st: 0.061198688317485914, phi_k_sw: -0.13069031989891391, phi_a_st: 0.10467335717636851, dphi_il: -0.4101263223347183, bias: 0.8129861118796942}
      stance_knee: {phi_k_st: -0.07197466716958827, dphi_k_st: -0.0239600825255602, bias: 0.06753868527555365}
      swing_knee: {phi_k_sw: 0.109370496616869, dphi_k_sw: 0.010040153141642324, bias: -0.14427761012514104}
      stance_ankle: {phi_b: 0.07040262944809328, phi_k_st: -0.016234406892090485, phi_a_st: 0.18477336519906945, phi_a_sw: 0.17063639691979704, dphi_t_st: 0.04023431650119233, dphi_il: 0.0652096716899025, dphi_k_st: -0.09968630661062418, dphi_a_st: 0.026247688535990753, dphi_a_sw: 0.03168798143113083, bias: -0.39747769214637935}
      swing_ankle: {phi_a_sw: 0.056059658762324355, dphi_a_sw: 0.14009257941671127, bias: 0.020551514686372254}
      hip_adduction: {phi_a_st: 0.048574269613647615, dphi_a_st: 0.036589572393180475, phi_roll: 0.09009022689833193, phi_yaw: -0.09193826410438802, phi_add: 0.19431470491183164, dphi_roll: 0.3453018403695145, dphi_yaw: 0.0788433308983761, dphi_add: 0.00959244127433062, bias: 0.13953690297997023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9657368355903493, inter_leg: 0.9997671026053584, stance_knee: 1.0139826342235587, swing_knee: 1.091618317545582, stance_ankle: 0.9491672825494862, swing_ankle: 0.8991508207491941, hip_adduction: 1.0320045173533208}
    pd_gains:
      upper_body: {kp: 36.7296796635801, kd: 1.167312735429671}
      inter_leg: {kp: 28.15443811424311, kd: 0.20745825396887746}
      stance_knee: {kp: 39.60069703840522, kd: 1.0712348882673977}
      swing_knee: {kp: 2.557603601900428, kd: 0.04497611554836496}
      stance_ankle: {kp: 34.33167847371816, kd: 0.4333476783844568}
      swing_ankle: {kp: 6.699092185667707, kd: 0.41769121375330515}
      hip_adduction: {kp: 15.673519596457904, kd: 1.156674540845797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10073751493725598, phi_a_st: 0.054908781998897004, dphi_b: -0.18174737558284595, dphi_k_st: 0.18562777437949782, dphi_k_sw: 0.06586847975125257, dphi_a_st: 0.06428793697977958, bias: -0.2844331041778777}
      inter_leg: {phi_t_st: 0.1876184513813433, phi_il: -0.0875039272687522, phi_k_st: 0.07560835582955304, phi_k_sw: -0.12947693063783555, phi_a_st: 0.13539464038706256, dphi_il: -0.40478044649484, bias: 0.7920972909151774}
      stance_knee: {phi_k_st: -0.046893345703242065, dphi_k_st: -0.03166322516235526, bias: 0.06528238757083274}
      swing_knee: {phi_k_sw: 0.1168642554049098, dphi_k_sw: 0.05144133017165443, bias: -0.154455251247203}
      stance_ankle: {phi_b: 0.09137908766572009, phi_k_st: -0.023106915591840888, phi_a_st: 0.16903641927588778, phi_a_sw: 0.14496914329251961, dphi_t_st: 0.06096885844919087, dphi_il: 0.06165751632116199, dphi_k_st: -0.1088674219658008, dphi_a_st: 0.0342156145118878, dphi_a_sw: 0.04178534153518018, bias: -0.4015220391215522}
      swing_ankle: {phi_a_sw: 0.05072892586660625, dphi_a_sw: 0.13367025911197247, bias: 0.0588506425793379}
      hip_adduction: {phi_a_st: 0.04404433753707163, dphi_a_st: 0.016718510420235075, phi_roll: 0.08887450169161996, phi_yaw: -0.04885490326030358, phi_add: 0.19774925252694478, dphi_roll: 0.38881326975748015, dphi_yaw: 0.08244226339346092, dphi_add: 0.019533160816379427, bias: 0.1184393934966247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9485927354958457, inter_leg: 0.9741314713565787, stance_knee: 0.9873268619943008, swing_knee: 1.0912804608650506, stance_ankle: 0.9407221280639894, swing_ankle: 0.9389523711247796, hip_adduction: 1.042917324553502}
    pd_gains:
      upper_body: {kp: 36.75550794864767, kd: 1.173645777196235}
      inter_leg: {kp: 28.140489593409104, kd: 0.2605829634451627}
      stance_knee: {kp: 39.61769102596437, kd: 1.1028557073892031}
      swing_knee: {kp: 2.6088070818162064, kd: 0.03294122635855671}
      stance_ankle: {kp: 34.320003890395924, kd: 0.41410214850562427}
      swing_ankle: {kp: 6.709847066432278, kd: 0.4195010508515789}
      hip_adduction: {kp: 15.518172965403238, kd: 1.1505496053067394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11282440774151027, phi_a_st: 0.06345890176567742, dphi_b: -0.1961492577137167, dphi_k_st: 0.21440017917461726, dphi_k_sw: 0.06235873299359694, dphi_a_st: 0.08238890960932858, bias: -0.26960554383617064}
      inter_leg: {phi_t_st: 0.1771473996399382, phi_il: -0.07564389201970868, phi_k_st: 0.04967938387566226, phi_k_sw: -0.12710609831534012, phi_a_st: 0.13300707275232418, dphi_il: -0.44545984210222417, bias: 0.8139447164623625}
      stance_knee: {phi_k_st: -0.0447074937606769, dphi_k_st: -0.04360790336602314, bias: 0.0667354923368105}
      swing_knee: {phi_k_sw: 0.1148024868073115, dphi_k_sw: 0.006157253364557672, bias: -0.22472651344507097}
      stance_ankle: {phi_b: 0.08716725095132136, phi_k_st: -0.026008981312969356, phi_a_st: 0.17674400550067407, phi_a_sw: 0.13990162996821273, dphi_t_st: 0.053429679296424934, dphi_il: 0.07449794734909165, dphi_k_st: -0.11424947033749493, dphi_a_st: 0.03607344843731318, dphi_a_sw: 0.021499000070900817, bias: -0.38039421660325917}
      swing_ankle: {phi_a_sw: 0.03378723159914593, dphi_a_sw: 0.16007300453276602, bias: 0.04920816661976099}
      hip_adduction: {phi_a_st: 0.046244105104805686, dphi_a_st: 0.015478155245803695, phi_roll: 0.10359110597451716, phi_yaw: -0.08063484003731908, phi_add: 0.17672681206919535, dphi_roll: 0.34364555987642736, dphi_yaw: 0.06793321725856347, dphi_add: 0.027254392757634385, bias: 0.14934276673668423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9603558036915176, inter_leg: 1.0036816371159742, stance_knee: 1.0267741560093346, swing_knee: 1.08665281203792, stance_ankle: 0.9907366701442142, swing_ankle: 0.9367264238923183, hip_adduction: 1.022108892647353}
    pd_gains:
      upper_body: {kp: 36.76174797247449, kd: 1.1543115708780816}
      inter_leg: {kp: 28.12458258584609, kd: 0.2573292328130484}
      stance_knee: {kp: 39.60660038489195, kd: 1.0663375613255208}
      swing_knee: {kp: 2.6036479502835586, kd: 0.05578015484175221}
      stance_ankle: {kp: 34.33852700371982, kd: 0.4272105925991023}
      swing_ankle: {kp: 6.704488107814714, kd: 0.40005891318907855}
      hip_adduction: {kp: 15.674920477646182, kd: 1.1671191461195245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10482565081414397, phi_a_st: 0.062066344240740715, dphi_b: -0.17076811898237038, dphi_k_st: 0.1907471552276072, dphi_k_sw: 0.06987570751199798, dphi_a_st: 0.06616281588439157, bias: -0.26057583723289224}
      inter_leg: {phi_t_st: 0.19691185211434276, phi_il: -0.08748684685640593, phi_k_st: 0.041480167599683225, phi_k_sw: -0.17970878480555633, phi_a_st: 0.13502575872675202, dphi_il: -0.42792210337919984, bias: 0.8132315072045809}
      stance_knee: {phi_k_st: -0.059958566046955736, dphi_k_st: -0.05128622372794713, bias: 0.06833313063745895}
      swing_knee: {phi_k_sw: 0.1475693299049125, dphi_k_sw: 0.00010348619293956175, bias: -0.1596095965861194}
      stance_ankle: {phi_b: 0.08818127137416479, phi_k_st: -0.04196345888863171, phi_a_st: 0.13838402613896453, phi_a_sw: 0.1447094356254183, dphi_t_st: 0.007751392210164206, dphi_il: 0.07386830031142488, dphi_k_st: -0.11058030048958539, dphi_a_st: 0.027109945347574747, dphi_a_sw: 0.014286470396035702, bias: -0.40429947134437405}
      swing_ankle: {phi_a_sw: 0.019786722839696177, dphi_a_sw: 0.1361486629479556, bias: 0.04039320446922543}
      hip_adduction: {phi_a_st: 0.018485992589905464, dphi_a_st: 0.03829649783665641, phi_roll: 0.07163849943505766, phi_yaw: -0.07963113546890586, phi_add: 0.19104487445742088, dphi_roll: 0.3879370337826873, dphi_yaw: 0.05762643001566005, dphi_add: 0.007534753916776264, bias: 0.12036818383796785}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397093717555474, inter_leg: 1.0216135111939724, stance_knee: 0.9730004684653042, swing_knee: 1.0697370630064136, stance_ankle: 0.9484597874020751, swing_ankle: 0.9281660007133548, hip_adduction: 1.0208558764902205}
    pd_gains:
      upper_body: {kp: 36.73010348148438, kd: 1.1601004760729892}
      inter_leg: {kp: 28.162290176824147, kd: 0.26093644264166205}
      stance_knee: {kp: 39.61480106966577, kd: 1.093923266126303}
      swing_knee: {kp: 2.5739162024158926, kd: 0.03923316648248233}
      stance_ankle: {kp: 34.32582434063923, kd: 0.4156443349529604}
      swing_ankle: {kp: 6.7077281768487795, kd: 0.4062899114382164}
      hip_adduction: {kp: 15.56335040209849, kd: 1.1690664337269225}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1087108851878712, phi_a_st: 0.05558130495393739, dphi_b: -0.1882215256087511, dphi_k_st: 0.21175379554753232, dphi_k_sw: 0.05483060187461284, dphi_a_st: 0.06932431271960858, bias: -0.26981962002310345}
      inter_leg: {phi_t_st: 0.1778218947027378, phi_il: -0.08156371909781206, phi_k_st: 0.0531420096014274, phi_k_sw: -0.12056864850663233, phi_a_st: 0.12300285161686529, dphi_il: -0.422826208073478, bias: 0.8016256853734292}
      stance_knee: {phi_k_st: -0.07732121005071094, dphi_k_st: -0.04716604948444339, bias: 0.07857064230937913}
      swing_knee: {phi_k_sw: 0.1310129152486258, dphi_k_sw: 0.01593295878235813, bias: -0.17478536031206496}
      stance_ankle: {phi_b: 0.07050200383550705, phi_k_st: -0.020970892372505406, phi_a_st: 0.18597773233348924, phi_a_sw: 0.14835784804047392, dphi_t_st: 0.023636609494760773, dphi_il: 0.06291644104400629, dphi_k_st: -0.10314095815237974, dphi_a_st: 0.028056839604735977, dphi_a_sw: 0.035218200456548936, bias: -0.38641546265432636}
      swing_ankle: {phi_a_sw: 0.039165682742426905, dphi_a_sw: 0.18362680375665044, bias: 0.03605977941939691}
      hip_adduction: {phi_a_st: 0.03923379605334215, dphi_a_st: 0.016634566557253677, phi_roll: 0.10843254045972153, phi_yaw: -0.09293055105284725, phi_add: 0.187889109187551, dphi_roll: 0.3626988552926817, dphi_yaw: 0.08792825683243366, dphi_add: 0.005131242013238719, bias: 0.12856885083262873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9540857778499051, inter_leg: 1.032037533635444, stance_knee: 0.9917418786404866, swing_knee: 1.0950743776268308, stance_ankle: 0.9572868440455099, swing_ankle: 0.956210109909498, hip_adduction: 1.0289671802022604}
    pd_gains:
      upper_body: {kp: 36.74913461109417, kd: 1.1516744669218586}
      inter_leg: {kp: 28.133775895542744, kd: 0.2469576696137565}
      stance_knee: {kp: 39.62661998593737, kd: 1.0982810340809204}
      swing_knee: {kp: 2.5752802190169146, kd: 0.02539700467655061}
      stance_ankle: {kp: 34.32464846075958, kd: 0.43474438797821896}
      swing_ankle: {kp: 6.713579513768204, kd: 0.40034377679268457}
      hip_adduction: {kp: 15.65644539100462, kd: 1.18883244269774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10888713060180238, phi_a_st: 0.05222622443110911, dphi_b: -0.17536998337980148, dphi_k_st: 0.21059985632283476, dphi_k_sw: 0.0842706353346758, dphi_a_st: 0.07754570926852479, bias: -0.26794378798766283}
      inter_leg: {phi_t_st: 0.20317465042458757, phi_il: -0.0879082342259434, phi_k_st: 0.03556538736453767, phi_k_sw: -0.18184018367033586, phi_a_st: 0.11818602544794914, dphi_il: -0.43882766461436207, bias: 0.8039220356335082}
      stance_knee: {phi_k_st: -0.05965216218470209, dphi_k_st: -0.03785061080034588, bias: 0.07116156444706317}
      swing_knee: {phi_k_sw: 0.13276195057870974, dphi_k_sw: 0.041153932868289854, bias: -0.13959452564385272}
      stance_ankle: {phi_b: 0.07215640476161471, phi_k_st: -0.014986065485277778, phi_a_st: 0.17709887082646314, phi_a_sw: 0.16396853663994604, dphi_t_st: 0.027005046813268346, dphi_il: 0.06411624285708217, dphi_k_st: -0.09053409533002983, dphi_a_st: 0.028637135672045004, dphi_a_sw: 0.027281929473489664, bias: -0.39034583886156954}
      swing_ankle: {phi_a_sw: 0.036385951645406645, dphi_a_sw: 0.17714071498350756, bias: -0.008890291996592883}
      hip_adduction: {phi_a_st: 0.04978615226656253, dphi_a_st: -0.020540752996420532, phi_roll: 0.06703623483478542, phi_yaw: -0.09845855867198157, phi_add: 0.17449526165813212, dphi_roll: 0.36250794757167504, dphi_yaw: 0.08531127459956035, dphi_add: 0.01831143112485782, bias: 0.1505820763728747}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9316463813983954, inter_leg: 1.0150778764135278, stance_knee: 0.9902349169652189, swing_knee: 1.0800855399802052, stance_ankle: 1.0057680455966276, swing_ankle: 0.9340525161518431, hip_adduction: 1.0290422192739985}
    pd_gains:
      upper_body: {kp: 36.736525042835616, kd: 1.1187669089684467}
      inter_leg: {kp: 28.15354329063958, kd: 0.24925948003700263}
      stance_knee: {kp: 39.61168443666078, kd: 1.1058907493627392}
      swing_knee: {kp: 2.6013240181590898, kd: 0.05252098551652744}
      stance_ankle: {kp: 34.32749858939461, kd: 0.4011244901120596}
      swing_ankle: {kp: 6.706667766079828, kd: 0.41811096537860015}
      hip_adduction: {kp: 15.573635507049879, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12474561188628688, phi_a_st: 0.050821670677966516, dphi_b: -0.13446122057130638, dphi_k_st: 0.21671237848191474, dphi_k_sw: 0.07845248985395625, dphi_a_st: 0.038954535769109976, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.1788610022211078, phi_il: -0.07001875807650164, phi_k_st: 0.03881439748994458, phi_k_sw: -0.12185698905591731, phi_a_st: 0.12549868763476377, dphi_il: -0.4011708989306413, bias: 0.8181109841866113}
      stance_knee: {phi_k_st: -0.07724387550369334, dphi_k_st: -0.05340483599228795, bias: 0.07479882063879455}
      swing_knee: {phi_k_sw: 0.1395978931418295, dphi_k_sw: 0.007417423116179709, bias: -0.2198953539091558}
      stance_ankle: {phi_b: 0.08638241552513796, phi_k_st: -0.02469316748334511, phi_a_st: 0.16340338497219786, phi_a_sw: 0.14995826641738974, dphi_t_st: 0.016327909372527576, dphi_il: 0.07606114724906726, dphi_k_st: -0.09943981177650436, dphi_a_st: 0.046309642181945665, dphi_a_sw: 0.03376441453254441, bias: -0.3977166629307076}
      swing_ankle: {phi_a_sw: 0.02538239651393178, dphi_a_sw: 0.1417337287053672, bias: 0.01152632510352294}
      hip_adduction: {phi_a_st: 0.04273204002245445, dphi_a_st: 0.04069190668853963, phi_roll: 0.0977933685539405, phi_yaw: -0.07977940823495938, phi_add: 0.18005281972792647, dphi_roll: 0.34928266392903906, dphi_yaw: 0.07173840806507782, dphi_add: 0.008178151775058838, bias: 0.13597116672326226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9620100381136606, inter_leg: 1.0094520120854615, stance_knee: 1.0259108859036177, swing_knee: 1.0985243019994841, stance_ankle: 0.9863472239248143, swing_ankle: 0.9352124050179144, hip_adduction: 1.0264753857860223}
    pd_gains:
      upper_body: {kp: 36.76275994717429, kd: 1.1546998964759125}
      inter_leg: {kp: 28.125187012718197, kd: 0.26997049415150665}
      stance_knee: {kp: 39.61183711498608, kd: 1.073908774673366}
      swing_knee: {kp: 2.586150720655308, kd: 0.03401214500560186}
      stance_ankle: {kp: 34.32961540511863, kd: 0.42661079336473534}
      swing_ankle: {kp: 6.71776311264982, kd: 0.403500255504458}
      hip_adduction: {kp: 15.562933348268546, kd: 1.1697669343406625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11708128703066682, phi_a_st: 0.04843832132388305, dphi_b: -0.19012165765399186, dphi_k_st: 0.20969689893355947, dphi_k_sw: 0.06791667279531718, dphi_a_st: 0.06486836561117948, bias: -0.2717541393621149}
      inter_leg: {phi_t_st: 0.18598648157066436, phi_il: -0.08152774858505261, phi_k_st: 0.03498251002277337, phi_k_sw: -0.1613260318847906, phi_a_st: 0.12529006310344484, dphi_il: -0.4317077374299123, bias: 0.8130527048402655}
      stance_knee: {phi_k_st: -0.08098823976229029, dphi_k_st: -0.03347615070412067, bias: 0.05978992439054716}
      swing_knee: {phi_k_sw: 0.14846114901675664, dphi_k_sw: 0.03410528601224855, bias: -0.1739958440382159}
      stance_ankle: {phi_b: 0.09569152103398104, phi_k_st: -0.025056359384730248, phi_a_st: 0.1322066428017812, phi_a_sw: 0.1455568835495956, dphi_t_st: 0.03623962796759282, dphi_il: 0.08678725984385396, dphi_k_st: -0.11541200674255864, dphi_a_st: 0.02968754576508698, dphi_a_sw: 0.0118934535260571, bias: -0.40987721699435026}
      swing_ankle: {phi_a_sw: 0.029799999955865592, dphi_a_sw: 0.13710731759762676, bias: 0.03322480512201277}
      hip_adduction: {phi_a_st: 0.021781625901758292, dphi_a_st: 0.025377607193633765, phi_roll: 0.08244240517757138, phi_yaw: -0.08045304501247524, phi_add: 0.18233909896228076, dphi_roll: 0.37881116661241404, dphi_yaw: 0.059223789819686255, dphi_add: 0.011751601639144358, bias: 0.1219871361114576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344776657284889, inter_leg: 0.9748457666503473, stance_knee: 1.030369594405374, swing_knee: 1.092585678667009, stance_ankle: 0.9872275805265864, swing_ankle: 0.8867527858228813, hip_adduction: 1.0493633013626942}
    pd_gains:
      upper_body: {kp: 36.748962049588755, kd: 1.1593274301822332}
      inter_leg: {kp: 28.144744533005344, kd: 0.21889918832603064}
      stance_knee: {kp: 39.60253255391286, kd: 1.0925940047373577}
      swing_knee: {kp: 2.583612717841786, kd: 0.03749737100640222}
      stance_ankle: {kp: 34.32916773747082, kd: 0.4097079394649656}
      swing_ankle: {kp: 6.715549406879874, kd: 0.425563689056413}
      hip_adduction: {kp: 15.668366145062238, kd: 1.1431682907067098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12520642669610146, phi_a_st: 0.05290310922415084, dphi_b: -0.20172703594897318, dphi_k_st: 0.19260613220062414, dphi_k_sw: 0.07012502005294041, dphi_a_st: 0.050052604302238186, bias: -0.3001345960548984}
      inter_leg: {phi_t_st: 0.17086542767539353, phi_il: -0.09083173340011828, phi_k_st: 0.06949793157495503, phi_k_sw: -0.13138743642165304, phi_a_st: 0.13663477646352273, dphi_il: -0.42424915143803776, bias: 0.7749097093282483}
      stance_knee: {phi_k_st: -0.0746170799258401, dphi_k_st: -0.04261359126222266, bias: 0.06111981370877968}
      swing_knee: {phi_k_sw: 0.13828350332597675, dphi_k_sw: 0.01605931133310753, bias: -0.15479199758366494}
      stance_ankle: {phi_b: 0.09429741262329265, phi_k_st: -0.020861658140490204, phi_a_st: 0.18257138581180027, phi_a_sw: 0.1352309974905252, dphi_t_st: 0.018183802923781828, dphi_il: 0.06784656417332544, dphi_k_st: -0.09876797349538212, dphi_a_st: 0.0355189046654805, dphi_a_sw: 0.03095582759778477, bias: -0.39945256291407377}
      swing_ankle: {phi_a_sw: 0.020109738383857986, dphi_a_sw: 0.1517404747653011, bias: 0.026705205060690695}
      hip_adduction: {phi_a_st: 0.04168052145388343, dphi_a_st: 0.044169387395971406, phi_roll: 0.09256478959120804, phi_yaw: -0.0644856095134625, phi_add: 0.19740986939086616, dphi_roll: 0.3651779064708752, dphi_yaw: 0.07511426941289191, dphi_add: 0.006621719437645324, bias: 0.1369713658013924}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9389201246932526, inter_leg: 1.033575706957353, stance_knee: 1.007597965312048, swing_knee: 1.078267072543281, stance_ankle: 1.0491060222593458, swing_ankle: 0.9457168689619977, hip_adduction: 1.0308244932328174}
    pd_gains:
      upper_body: {kp: 36.746036400838165, kd: 1.1589303911537268}
      inter_leg: {kp: 28.1342802228978, kd: 0.2566796032492885}
      stance_knee: {kp: 39.62114781730599, kd: 1.088107125518122}
      swing_knee: {kp: 2.589979410446775, kd: 0.04709451400611243}
      stance_ankle: {kp: 34.33170142532504, kd: 0.434716293755318}
      swing_ankle: {kp: 6.7086671447636395, kd: 0.4128914096177577}
      hip_adduction: {kp: 15.652029330432297, kd: 1.1690538666417745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12574483410477508, phi_a_st: 0.05035668620773581, dphi_b: -0.17393236740108478, dphi_k_st: 0.20035782982396197, dphi_k_sw: 0.06707353035872186, dphi_a_st: 0.059798260595564284, bias: -0.2811430424146569}
      inter_leg: {phi_t_st: 0.18327528250588745, phi_il: -0.09528035753248601, phi_k_st: 0.05770538566869453, phi_k_sw: -0.1714003734168861, phi_a_st: 0.09846724030620115, dphi_il: -0.427428754736247, bias: 0.7842551022268683}
      stance_knee: {phi_k_st: -0.0663720945227025, dphi_k_st: -0.03740180381558868, bias: 0.07846832973122747}
      swing_knee: {phi_k_sw: 0.13186899810361105, dphi_k_sw: 0.03149406784190779, bias: -0.16820973913035264}
      stance_ankle: {phi_b: 0.059361304134757466, phi_k_st: -0.005363004385681998, phi_a_st: 0.12757053208962027, phi_a_sw: 0.16309518423991715, dphi_t_st: 0.021430217122401396, dphi_il: 0.06561986028565217, dphi_k_st: -0.09975354430719913, dphi_a_st: 0.024971920529327618, dphi_a_sw: 0.021295590487457737, bias: -0.4162649603923996}
      swing_ankle: {phi_a_sw: 0.04431212745357979, dphi_a_sw: 0.1968929189520159, bias: 0.026307832517271475}
      hip_adduction: {phi_a_st: 0.02139415534866234, dphi_a_st: 0.031459286089443726, phi_roll: 0.09608397423431873, phi_yaw: -0.08820955706490857, phi_add: 0.17025556942713357, dphi_roll: 0.37167928049449156, dphi_yaw: 0.07126729533273125, dphi_add: 0.019423701538900662, bias: 0.13506435812802578}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9425092052033304, inter_leg: 1.020267549015139, stance_knee: 1.0028926892528183, swing_knee: 1.073077407619513, stance_ankle: 0.9562869997711256, swing_ankle: 0.9158610611834365, hip_adduction: 1.028079239103783}
    pd_gains:
      upper_body: {kp: 36.768145843890544, kd: 1.1469370918280302}
      inter_leg: {kp: 28.135875973238754, kd: 0.24944759637953107}
      stance_knee: {kp: 39.59924979269641, kd: 1.0783027838296557}
      swing_knee: {kp: 2.5778371394584356, kd: 0.04566251995045481}
      stance_ankle: {kp: 34.31954588977173, kd: 0.4084266456666997}
      swing_ankle: {kp: 6.693422110374774, kd: 0.4235055741894062}
      hip_adduction: {kp: 15.577756760815573, kd: 1.1517368604031446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11795884741148864, phi_a_st: 0.05779610197073434, dphi_b: -0.16263765030023503, dphi_k_st: 0.15874506210597214, dphi_k_sw: 0.09554321180133132, dphi_a_st: 0.07361780998740246, bias: -0.27113734988815275}
      inter_leg: {phi_t_st: 0.18017012182921216, phi_il: -0.0854444263053855, phi_k_st: 0.06322816957891464, phi_k_sw: -0.12046114511094767, phi_a_st: 0.15524673275065054, dphi_il: -0.42133427907430604, bias: 0.8088201720186512}
      stance_knee: {phi_k_st: -0.0529318126712829, dphi_k_st: -0.04343034904333347, bias: 0.054103062334697555}
      swing_knee: {phi_k_sw: 0.11380438164498802, dphi_k_sw: 0.01996163651498042, bias: -0.143831276995438}
      stance_ankle: {phi_b: 0.07621736572294519, phi_k_st: -0.015778034461291533, phi_a_st: 0.15534335764466164, phi_a_sw: 0.1578935988644057, dphi_t_st: 0.03832529154901954, dphi_il: 0.059350779120811534, dphi_k_st: -0.08089062268449905, dphi_a_st: 0.027443994384190942, dphi_a_sw: 0.04036814322343925, bias: -0.3850358449535404}
      swing_ankle: {phi_a_sw: 0.05126853653462895, dphi_a_sw: 0.17810413940404976, bias: 0.02780708763953968}
      hip_adduction: {phi_a_st: 0.07069570996504547, dphi_a_st: 0.008990413974281264, phi_roll: 0.10146190035153851, phi_yaw: -0.10547005706907449, phi_add: 0.18468624408123846, dphi_roll: 0.35508435518715037, dphi_yaw: 0.08058168528373118, dphi_add: 0.03230802461437307, bias: 0.15014409928710998}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360512292301995, inter_leg: 1.0198069819952988, stance_knee: 1.0045437706917235, swing_knee: 1.0889075198275673, stance_ankle: 0.9466135434771454, swing_ankle: 0.9421140833520681, hip_adduction: 1.0369023291819104}
    pd_gains:
      upper_body: {kp: 36.75183681961782, kd: 1.149550159445208}
      inter_leg: {kp: 28.130995286565465, kd: 0.24292117900747245}
      stance_knee: {kp: 39.62879051157838, kd: 1.1008896652447195}
      swing_knee: {kp: 2.586556429817136, kd: 0.04920544061105808}
      stance_ankle: {kp: 34.29170305866634, kd: 0.40972695273188336}
      swing_ankle: {kp: 6.643727680088577, kd: 0.41406834356935246}
      hip_adduction: {kp: 15.67047919706616, kd: 1.1616131906902434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11336230725939518, phi_a_st: 0.060339984914947714, dphi_b: -0.18125383169857148, dphi_k_st: 0.15183786214715808, dphi_k_sw: 0.07894152523793033, dphi_a_st: 0.06550508088928086, bias: -0.25985622186977053}
      inter_leg: {phi_t_st: 0.20721081814464226, phi_il: -0.08052170172761583, phi_k_st: 0.050667374353527264, phi_k_sw: -0.12102309264169768, phi_a_st: 0.13936260049919108, dphi_il: -0.399324104667598, bias: 0.8033790519308894}
      stance_knee: {phi_k_st: -0.0565073909058946, dphi_k_st: -0.036447872617623896, bias: 0.06605245419670043}
      swing_knee: {phi_k_sw: 0.13837330272197185, dphi_k_sw: 0.059796837836109035, bias: -0.14573789532101356}
      stance_ankle: {phi_b: 0.06778441743963287, phi_k_st: -0.024439817575758138, phi_a_st: 0.1618543408386894, phi_a_sw: 0.16100233838456232, dphi_t_st: 0.04755156667038209, dphi_il: 0.07037961262207504, dphi_k_st: -0.10315787484177516, dphi_a_st: 0.020418648777482406, dphi_a_sw: 0.032897371672091134, bias: -0.4002447400178805}
      swing_ankle: {phi_a_sw: 0.030162022300172665, dphi_a_sw: 0.17625472181276905, bias: -0.013021505684450044}
      hip_adduction: {phi_a_st: 0.0685680630742784, dphi_a_st: -0.009412459069517803, phi_roll: 0.06530824001563437, phi_yaw: -0.08866917618918622, phi_add: 0.1928674744526828, dphi_roll: 0.35488702059048766, dphi_yaw: 0.08021006240737281, dphi_add: 0.008750222226000751, bias: 0.138829783488987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9138240435846623, inter_leg: 0.9952402683268399, stance_knee: 0.9829263095659475, swing_knee: 1.0884584745915027, stance_ankle: 0.9519079881527994, swing_ankle: 0.9186839335786292, hip_adduction: 1.0204310555503213}
    pd_gains:
      upper_body: {kp: 36.74192742571371, kd: 1.1473818266007934}
      inter_leg: {kp: 28.131922757867724, kd: 0.21560204089782045}
      stance_knee: {kp: 39.614161088417035, kd: 1.0970759049979748}
      swing_knee: {kp: 2.5760626739567396, kd: 0.04703060004788229}
      stance_ankle: {kp: 34.32232947766041, kd: 0.42434978337836843}
      swing_ankle: {kp: 6.708248288480025, kd: 0.40889146363482964}
      hip_adduction: {kp: 15.55934166631944, kd: 1.168609369761716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1252744704619343, phi_a_st: 0.07157870106720832, dphi_b: -0.19484852588036963, dphi_k_st: 0.2106525154687125, dphi_k_sw: 0.05786355261594887, dphi_a_st: 0.056040732986590354, bias: -0.2585656133789858}
      inter_leg: {phi_t_st: 0.17739443283603118, phi_il: -0.10089605739731507, phi_k_st: 0.0348554289671973, phi_k_sw: -0.17879300524730185, phi_a_st: 0.12161376782629851, dphi_il: -0.43437752679419517, bias: 0.8125105209164734}
      stance_knee: {phi_k_st: -0.06640932573247965, dphi_k_st: -0.03013932848151892, bias: 0.067212306143412}
      swing_knee: {phi_k_sw: 0.13142495176417254, dphi_k_sw: 0.03859265259918106, bias: -0.18306215358727346}
      stance_ankle: {phi_b: 0.09491261177718077, phi_k_st: -0.012077785176813405, phi_a_st: 0.17325292467980263, phi_a_sw: 0.1485536053900896, dphi_t_st: 0.034476175275343496, dphi_il: 0.07856184298860132, dphi_k_st: -0.10349432195379596, dphi_a_st: 0.017854285951388438, dphi_a_sw: 0.019075075025443377, bias: -0.3889001742506595}
      swing_ankle: {phi_a_sw: 0.05219632882786063, dphi_a_sw: 0.17790102858887605, bias: 0.04298180633047541}
      hip_adduction: {phi_a_st: 0.05044308218218648, dphi_a_st: 0.01102877303256644, phi_roll: 0.07271887311038165, phi_yaw: -0.0827967976071943, phi_add: 0.2074158657783659, dphi_roll: 0.3930227978476042, dphi_yaw: 0.08651877010012057, dphi_add: 0.020495308675501953, bias: 0.11982410238486571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9633428623653846, inter_leg: 0.9981368160587089, stance_knee: 1.0235257912088676, swing_knee: 1.088970805403241, stance_ankle: 0.9785961800476389, swing_ankle: 0.9420082444455845, hip_adduction: 1.0281867045258684}
    pd_gains:
      upper_body: {kp: 36.76536589533532, kd: 1.1616023701180773}
      inter_leg: {kp: 28.131626450439487, kd: 0.2530058126520235}
      stance_knee: {kp: 39.6085523899174, kd: 1.0786138782142058}
      swing_knee: {kp: 2.6043949674431266, kd: 0.061685528423634846}
      stance_ankle: {kp: 34.34152583102025, kd: 0.43154179773525725}
      swing_ankle: {kp: 6.7010439023013415, kd: 0.40118435268935787}
      hip_adduction: {kp: 15.680072248187713, kd: 1.172527431768029}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11732655166561731, phi_a_st: 0.05362160040685538, dphi_b: -0.17291547036225374, dphi_k_st: 0.18270543458299643, dphi_k_sw: 0.07035611952394409, dphi_a_st: 0.07126182059730093, bias: -0.2653438769308649}
      inter_leg: {phi_t_st: 0.18811644078793438, phi_il: -0.07782788359985408, phi_k_st: 0.04288406510033991, phi_k_sw: -0.1687808411652013, phi_a_st: 0.1297391061441894, dphi_il: -0.43226107935139507, bias: 0.8151063295114809}
      stance_knee: {phi_k_st: -0.06056070484189319, dphi_k_st: -0.05074249052524644, bias: 0.06432026091314283}
      swing_knee: {phi_k_sw: 0.14534974734729555, dphi_k_sw: -0.0057033429978381065, bias: -0.17029989323886008}
      stance_ankle: {phi_b: 0.08265261633530432, phi_k_st: -0.03980169113451348, phi_a_st: 0.13014766760096202, phi_a_sw: 0.13687657286063332, dphi_t_st: 0.007022824844848228, dphi_il: 0.06900923079059518, dphi_k_st: -0.11271831488043423, dphi_a_st: 0.019225233161338076, dphi_a_sw: 0.011936114564464664, bias: -0.4126490870986782}
      swing_ankle: {phi_a_sw: 0.02904558498285893, dphi_a_sw: 0.14087847200129872, bias: 0.033067203439208964}
      hip_adduction: {phi_a_st: 0.01591045442980634, dphi_a_st: 0.044738779378057744, phi_roll: 0.06762799930090312, phi_yaw: -0.08785735572214456, phi_add: 0.1869352932090006, dphi_roll: 0.3795620441843378, dphi_yaw: 0.06428496646153418, dphi_add: 0.016559559006730097, bias: 0.12204494995475038}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344760078275625, inter_leg: 0.9839938385411411, stance_knee: 0.9895867565918258, swing_knee: 1.0722362339136289, stance_ankle: 0.9781822893034844, swing_ankle: 0.9288790952591629, hip_adduction: 1.0416224848484976}
    pd_gains:
      upper_body: {kp: 36.756605512218016, kd: 1.142853569678321}
      inter_leg: {kp: 28.142069197189848, kd: 0.24082128621145862}
      stance_knee: {kp: 39.59816606960997, kd: 1.1011340628784363}
      swing_knee: {kp: 2.6109947973323115, kd: 0.054491480261964244}
      stance_ankle: {kp: 34.34104369459956, kd: 0.39210730229374363}
      swing_ankle: {kp: 6.70652612463885, kd: 0.42338471219576806}
      hip_adduction: {kp: 15.685996854986907, kd: 1.1528866362564774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12285192884974899, phi_a_st: 0.06947582807266962, dphi_b: -0.13386979016683292, dphi_k_st: 0.12985503246791083, dphi_k_sw: 0.06379011692082226, dphi_a_st: 0.06225555159887458, bias: -0.281839135009189}
      inter_leg: {phi_t_st: 0.18415869966733758, phi_il: -0.07482843198763743, phi_k_st: 0.05157227587138451, phi_k_sw: -0.11446959300195693, phi_a_st: 0.12393039789542729, dphi_il: -0.4254161382695666, bias: 0.7645722694250602}
      stance_knee: {phi_k_st: -0.07009379371584427, dphi_k_st: -0.030318984318275382, bias: 0.07393699225610526}
      swing_knee: {phi_k_sw: 0.12899593951117927, dphi_k_sw: 0.011311877568207396, bias: -0.17490240515676084}
      stance_ankle: {phi_b: 0.0815435937082893, phi_k_st: -0.0023469947360701404, phi_a_st: 0.17755082820534657, phi_a_sw: 0.15653505548539298, dphi_t_st: 0.03319332683804465, dphi_il: 0.07742582411411521, dphi_k_st: -0.11142234662922218, dphi_a_st: 0.021789534086275777, dphi_a_sw: 0.019736989742055948, bias: -0.39952714677928164}
      swing_ankle: {phi_a_sw: 0.02237296929634122, dphi_a_sw: 0.18695621289499315, bias: 0.027006249809468225}
      hip_adduction: {phi_a_st: 0.05304954939213654, dphi_a_st: 0.005320987190917783, phi_roll: 0.09577051516102934, phi_yaw: -0.09719844292962979, phi_add: 0.19013772250953856, dphi_roll: 0.355653650277059, dphi_yaw: 0.08655420579800166, dphi_add: 0.006179371565447419, bias: 0.13198695237082939}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394932404708773, inter_leg: 1.0150778764135278, stance_knee: 0.9819639635709754, swing_knee: 1.0800855399802052, stance_ankle: 0.956394671738793, swing_ankle: 0.9456619903851733, hip_adduction: 1.0386033213976473}
    pd_gains:
      upper_body: {kp: 36.74234139136189, kd: 1.1187669089684467}
      inter_leg: {kp: 28.15354329063958, kd: 0.24499985319775097}
      stance_knee: {kp: 39.62431256327763, kd: 1.112900842645104}
      swing_knee: {kp: 2.582052133411943, kd: 0.05252098551652744}
      stance_ankle: {kp: 34.34588319627102, kd: 0.42244921813745245}
      swing_ankle: {kp: 6.706667766079828, kd: 0.42201667442334806}
      hip_adduction: {kp: 15.573635507049879, kd: 1.166284934514913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1226541164409458, phi_a_st: 0.06404011649161319, dphi_b: -0.17139464763175694, dphi_k_st: 0.2132727659619398, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.07734929824065366, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.07697828734942103, phi_k_st: 0.03881439748994458, phi_k_sw: -0.1376113012414626, phi_a_st: 0.12549868763476377, dphi_il: -0.42302465200496975, bias: 0.810465662856444}
      stance_knee: {phi_k_st: -0.05412645346500019, dphi_k_st: -0.029177768675541053, bias: 0.04078529109826538}
      swing_knee: {phi_k_sw: 0.10522263058797834, dphi_k_sw: 0.007417423116179709, bias: -0.14951932076731883}
      stance_ankle: {phi_b: 0.0741657183474645, phi_k_st: -0.014444381581017181, phi_a_st: 0.16318959822702364, phi_a_sw: 0.1408010529398565, dphi_t_st: 0.016327909372527576, dphi_il: 0.06181353855194697, dphi_k_st: -0.10935354651367203, dphi_a_st: 0.03735485307009789, dphi_a_sw: 0.023119240233504205, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.03871001304075434, dphi_a_sw: 0.14686927609349396, bias: 0.01152632510352294}
      hip_adduction: {phi_a_st: 0.07982657963356561, dphi_a_st: 0.009768996372776234, phi_roll: 0.07475702488360465, phi_yaw: -0.07564626201280256, phi_add: 0.17695590967368618, dphi_roll: 0.34928266392903906, dphi_yaw: 0.07163006583696435, dphi_add: 0.04704916722190599, bias: 0.13339628300228568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9258778935156639, inter_leg: 1.0201472423702331, stance_knee: 0.9771580741711842, swing_knee: 1.0820436705090208, stance_ankle: 1.0039297075764484, swing_ankle: 0.9257970206237779, hip_adduction: 1.027169786613849}
    pd_gains:
      upper_body: {kp: 36.74799840261897, kd: 1.120919000649079}
      inter_leg: {kp: 28.15589903556877, kd: 0.25136910400744594}
      stance_knee: {kp: 39.6159382442333, kd: 1.1026545642710437}
      swing_knee: {kp: 2.6232165017472457, kd: 0.05885859419304439}
      stance_ankle: {kp: 34.344833322983646, kd: 0.4158978905737796}
      swing_ankle: {kp: 6.707101976799354, kd: 0.42079476153544143}
      hip_adduction: {kp: 15.56470610962804, kd: 1.1696590211765663}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1376173600520237, phi_a_st: 0.06527855566208306, dphi_b: -0.18753873518623415, dphi_k_st: 0.21741559948141684, dphi_k_sw: 0.0807394827121738, dphi_a_st: 0.04022228442955045, bias: -0.25183797239671757}
      inter_leg: {phi_t_st: 0.20321179932633343, phi_il: -0.08387848141844086, phi_k_st: 0.041581396769997, phi_k_sw: -0.14299459615359242, phi_a_st: 0.12497827420609643, dphi_il: -0.3936372390608154, bias: 0.8213535876557926}
      stance_knee: {phi_k_st: -0.07970775455052068, dphi_k_st: -0.04945572222929431, bias: 0.08124695431770536}
      swing_knee: {phi_k_sw: 0.14522879254571872, dphi_k_sw: 0.021494035416952925, bias: -0.22522550685814008}
      stance_ankle: {phi_b: 0.08889102756420426, phi_k_st: -0.03040066226377578, phi_a_st: 0.15297332699997748, phi_a_sw: 0.1786579885277277, dphi_t_st: 0.01978650457283052, dphi_il: 0.05825795316173664, dphi_k_st: -0.09250163159380691, dphi_a_st: 0.04536883738447057, dphi_a_sw: 0.018578074533349295, bias: -0.3883233189256545}
      swing_ankle: {phi_a_sw: 0.06960898959298546, dphi_a_sw: 0.2096949099658978, bias: 0.015445145465019643}
      hip_adduction: {phi_a_st: 0.07226977747503839, dphi_a_st: 0.004366974269497244, phi_roll: 0.07463373210740011, phi_yaw: -0.08657946643340417, phi_add: 0.15839023416283238, dphi_roll: 0.34593797404027243, dphi_yaw: 0.07503444239249864, dphi_add: 0.04505709472186391, bias: 0.11514768739681593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9419957499799108, inter_leg: 0.9783319172635361, stance_knee: 0.9863582829716138, swing_knee: 1.0928828799826953, stance_ankle: 0.9521235136069433, swing_ankle: 0.9280700860977645, hip_adduction: 1.0510361541026312}
    pd_gains:
      upper_body: {kp: 36.750369582237454, kd: 1.1474339236636788}
      inter_leg: {kp: 28.1665063042888, kd: 0.23511416522458298}
      stance_knee: {kp: 39.61205592994472, kd: 1.0973919231884905}
      swing_knee: {kp: 2.6110581173269787, kd: 0.030067101442776238}
      stance_ankle: {kp: 34.32158806114317, kd: 0.4309963511143545}
      swing_ankle: {kp: 6.71047837558962, kd: 0.4016319516319784}
      hip_adduction: {kp: 15.558127173582623, kd: 1.1638166429396901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1147142297467659, phi_a_st: 0.05385295559901766, dphi_b: -0.19990446410640778, dphi_k_st: 0.13040972916817203, dphi_k_sw: 0.06808423990181878, dphi_a_st: 0.05427240721634217, bias: -0.2768144418472635}
      inter_leg: {phi_t_st: 0.1815646868460582, phi_il: -0.09228696395951885, phi_k_st: 0.03363809868478683, phi_k_sw: -0.15507320101026717, phi_a_st: 0.12353895014519979, dphi_il: -0.4315133759724347, bias: 0.7686857606708111}
      stance_knee: {phi_k_st: -0.0745134901463521, dphi_k_st: -0.03138333405777524, bias: 0.07315386796014514}
      swing_knee: {phi_k_sw: 0.14135533114219095, dphi_k_sw: 0.0398137669270198, bias: -0.1698165790464123}
      stance_ankle: {phi_b: 0.09561610465287992, phi_k_st: -0.026934244748123906, phi_a_st: 0.1750264727794854, phi_a_sw: 0.13235794244409857, dphi_t_st: 0.036779592618903366, dphi_il: 0.07974754296070195, dphi_k_st: -0.08938172353838923, dphi_a_st: 0.014953930236352646, dphi_a_sw: 0.01549621141043249, bias: -0.38266769582309057}
      swing_ankle: {phi_a_sw: 0.045872718912904696, dphi_a_sw: 0.14267032850278963, bias: 0.029405449389488813}
      hip_adduction: {phi_a_st: 0.05602506330046611, dphi_a_st: 0.036889122380969364, phi_roll: 0.07614405968230502, phi_yaw: -0.08862948144493486, phi_add: 0.19567616869696516, dphi_roll: 0.36558421715795764, dphi_yaw: 0.08871515210652033, dphi_add: 0.022189421348590282, bias: 0.14869056093095676}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400384316965281, inter_leg: 0.9934727151520217, stance_knee: 0.9918992890020827, swing_knee: 1.0768280260082284, stance_ankle: 0.9841657355194946, swing_ankle: 0.9335809833202301, hip_adduction: 1.0382566568244267}
    pd_gains:
      upper_body: {kp: 36.73848802104545, kd: 1.1604814149788876}
      inter_leg: {kp: 28.144414781398957, kd: 0.25854323414425456}
      stance_knee: {kp: 39.60546142517173, kd: 1.1042680443765134}
      swing_knee: {kp: 2.6024189855935234, kd: 0.048011621767312836}
      stance_ankle: {kp: 34.3239080471914, kd: 0.404641758253662}
      swing_ankle: {kp: 6.704711196622367, kd: 0.4158955371635227}
      hip_adduction: {kp: 15.677992239545336, kd: 1.1470549109090677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12462192244033797, phi_a_st: 0.050782549845471286, dphi_b: -0.13221120130946204, dphi_k_st: 0.21368296846438115, dphi_k_sw: 0.08309014351512856, dphi_a_st: 0.06786355998472804, bias: -0.2874146522307266}
      inter_leg: {phi_t_st: 0.17610391894956, phi_il: -0.07479341992156761, phi_k_st: 0.047715680158748906, phi_k_sw: -0.12202363529464058, phi_a_st: 0.1322104456084001, dphi_il: -0.4103881187158665, bias: 0.8113906949991605}
      stance_knee: {phi_k_st: -0.05365286084486499, dphi_k_st: -0.03360061533775222, bias: 0.06793989008374245}
      swing_knee: {phi_k_sw: 0.13959469196056368, dphi_k_sw: 0.002595438436381891, bias: -0.14115847730657946}
      stance_ankle: {phi_b: 0.08995490750892267, phi_k_st: -0.024742398473532965, phi_a_st: 0.18623455440286918, phi_a_sw: 0.14950916455574556, dphi_t_st: 0.019810646176767754, dphi_il: 0.08380254539063951, dphi_k_st: -0.09740716864706976, dphi_a_st: 0.027047144922675175, dphi_a_sw: 0.029566114885802852, bias: -0.39738248147722766}
      swing_ankle: {phi_a_sw: 0.028066007055949794, dphi_a_sw: 0.13308605159239065, bias: 0.03187720034253927}
      hip_adduction: {phi_a_st: 0.03668546895498061, dphi_a_st: 0.02877968774625377, phi_roll: 0.10282735583818987, phi_yaw: -0.0828191981000283, phi_add: 0.1820951365575086, dphi_roll: 0.3543742768285597, dphi_yaw: 0.06903156213090937, dphi_add: 0.013870516338403256, bias: 0.13153688965359453}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203498284304144, inter_leg: 1.0493647131214277, stance_knee: 1.0066253716600695, swing_knee: 1.0889735603935338, stance_ankle: 0.9750471929399913, swing_ankle: 0.9571833530429021, hip_adduction: 1.0300202036125943}
    pd_gains:
      upper_body: {kp: 36.74319518429163, kd: 1.1648421004119014}
      inter_leg: {kp: 28.154234251209136, kd: 0.21545444326986066}
      stance_knee: {kp: 39.62446793165222, kd: 1.0737688996698405}
      swing_knee: {kp: 2.5547727554494353, kd: 0.05159525315494004}
      stance_ankle: {kp: 34.32747825221153, kd: 0.39268613343862613}
      swing_ankle: {kp: 6.705621752140964, kd: 0.40490806019380643}
      hip_adduction: {kp: 15.563425897960531, kd: 1.1885480711897278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09196335826703933, phi_a_st: 0.05622126617023741, dphi_b: -0.17623317504880406, dphi_k_st: 0.18538285345475844, dphi_k_sw: 0.08917882862984049, dphi_a_st: 0.07618803271725685, bias: -0.26381338467791476}
      inter_leg: {phi_t_st: 0.1896213187545967, phi_il: -0.08297147858074473, phi_k_st: 0.026976158716058397, phi_k_sw: -0.17584081589396264, phi_a_st: 0.13373079557814183, dphi_il: -0.39817413540420116, bias: 0.8190579682254946}
      stance_knee: {phi_k_st: -0.05744273973097099, dphi_k_st: -0.023458104939891852, bias: 0.07486138854198289}
      swing_knee: {phi_k_sw: 0.12345593551187457, dphi_k_sw: -0.02427714824261306, bias: -0.14290327693542715}
      stance_ankle: {phi_b: 0.10247772562884584, phi_k_st: -0.01920029626269017, phi_a_st: 0.15679593076171675, phi_a_sw: 0.15374736490367902, dphi_t_st: 0.05143201816396061, dphi_il: 0.05611990594401553, dphi_k_st: -0.08719918867797909, dphi_a_st: 0.053106526593527666, dphi_a_sw: 0.0537207938795196, bias: -0.4018625128030169}
      swing_ankle: {phi_a_sw: 0.044464247605600596, dphi_a_sw: 0.18663279723674497, bias: 0.06548024138802293}
      hip_adduction: {phi_a_st: 0.04022418647905028, dphi_a_st: 0.02094818299489077, phi_roll: 0.07065325520498086, phi_yaw: -0.10179148342105727, phi_add: 0.200616437972804, dphi_roll: 0.33678305887293253, dphi_yaw: 0.09644463011550444, dphi_add: 0.03637486301376714, bias: 0.1423944814864338}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.958231524801005, inter_leg: 1.0213843679425534, stance_knee: 1.0138307340851518, swing_knee: 1.0797499940631006, stance_ankle: 0.9593255296654288, swing_ankle: 0.9371983574755545, hip_adduction: 1.0168578937252555}
    pd_gains:
      upper_body: {kp: 36.752276637610834, kd: 1.140378760239005}
      inter_leg: {kp: 28.149238092089124, kd: 0.24529405231965354}
      stance_knee: {kp: 39.591391053509554, kd: 1.099902824989325}
      swing_knee: {kp: 2.603102347444811, kd: 0.052579915920199866}
      stance_ankle: {kp: 34.328271400092824, kd: 0.4061331810936727}
      swing_ankle: {kp: 6.7043727144811, kd: 0.40868910170864775}
      hip_adduction: {kp: 15.67350388188352, kd: 1.1648814915848753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11396197524369517, phi_a_st: 0.060936095624711806, dphi_b: -0.1665818361915574, dphi_k_st: 0.14160150414326378, dphi_k_sw: 0.13093313466215445, dphi_a_st: 0.07307072398715184, bias: -0.24916903861482229}
      inter_leg: {phi_t_st: 0.18599811107432976, phi_il: -0.06354849320823155, phi_k_st: 0.05064346030171052, phi_k_sw: -0.11564964246025145, phi_a_st: 0.1422688442528634, dphi_il: -0.4200050810336632, bias: 0.7909818210698408}
      stance_knee: {phi_k_st: -0.08470165961655231, dphi_k_st: -0.04747854221409034, bias: 0.04782804318035231}
      swing_knee: {phi_k_sw: 0.1422766173275038, dphi_k_sw: 0.017420395628693443, bias: -0.15783311048682286}
      stance_ankle: {phi_b: 0.06375964625631535, phi_k_st: -0.012897504845959482, phi_a_st: 0.159370791906461, phi_a_sw: 0.1775261976853872, dphi_t_st: 0.020005205709415767, dphi_il: 0.06846210186301063, dphi_k_st: -0.10272271511484064, dphi_a_st: 0.018955725794283475, dphi_a_sw: 0.030072375763158143, bias: -0.3973238375226586}
      swing_ankle: {phi_a_sw: 0.03950893150139895, dphi_a_sw: 0.18405275713161418, bias: 0.011410471594180741}
      hip_adduction: {phi_a_st: 0.06202892601976443, dphi_a_st: -0.014829809182735094, phi_roll: 0.10610331902861095, phi_yaw: -0.08910317345635327, phi_add: 0.20139441925941118, dphi_roll: 0.3347950875672324, dphi_yaw: 0.07646027614100795, dphi_add: 0.008481888266509257, bias: 0.12939388997813375}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217982560803845, inter_leg: 1.0400081065876565, stance_knee: 1.0144601337044776, swing_knee: 1.0922917293511776, stance_ankle: 0.9702476808521963, swing_ankle: 0.9497008356752158, hip_adduction: 1.0404263390790645}
    pd_gains:
      upper_body: {kp: 36.742260479662846, kd: 1.1632467243782898}
      inter_leg: {kp: 28.155911895461326, kd: 0.20267160218694433}
      stance_knee: {kp: 39.61924165501221, kd: 1.0861713108107367}
      swing_knee: {kp: 2.562586855189677, kd: 0.030082726229545845}
      stance_ankle: {kp: 34.327180936325014, kd: 0.3952950723160591}
      swing_ankle: {kp: 6.7041755414490325, kd: 0.41981565079436284}
      hip_adduction: {kp: 15.559826719100467, kd: 1.185800848318525}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1271685671026055, phi_a_st: 0.05243216290530959, dphi_b: -0.19459637082627748, dphi_k_st: 0.16589512227494765, dphi_k_sw: 0.08362772058572712, dphi_a_st: 0.06210878228617696, bias: -0.2528976219543784}
      inter_leg: {phi_t_st: 0.18772062019898605, phi_il: -0.08032796562267505, phi_k_st: 0.06203786827827645, phi_k_sw: -0.16217976729134753, phi_a_st: 0.1286923157560827, dphi_il: -0.39110605077360105, bias: 0.7927265696807589}
      stance_knee: {phi_k_st: -0.07099206264600408, dphi_k_st: -0.030140537031727265, bias: 0.06707814614969176}
      swing_knee: {phi_k_sw: 0.12757192346522497, dphi_k_sw: -0.012990470486747572, bias: -0.1401565357204016}
      stance_ankle: {phi_b: 0.07109943919410959, phi_k_st: -0.029708366102734182, phi_a_st: 0.16373123472206177, phi_a_sw: 0.15778311556505692, dphi_t_st: 0.03420933700362644, dphi_il: 0.06295039692300021, dphi_k_st: -0.10601233640471597, dphi_a_st: 0.051388164375739835, dphi_a_sw: 0.03579621327843506, bias: -0.4012904981766616}
      swing_ankle: {phi_a_sw: 0.04518288384927167, dphi_a_sw: 0.17738948435719037, bias: 0.03693031012256101}
      hip_adduction: {phi_a_st: 0.049943484086983125, dphi_a_st: -0.02260186804327985, phi_roll: 0.07369394380541264, phi_yaw: -0.1058111797031953, phi_add: 0.1958296719942926, dphi_roll: 0.3644798439928066, dphi_yaw: 0.08915262331073281, dphi_add: 0.03452622619018342, bias: 0.14296325149439085}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394653093031142, inter_leg: 1.0373168132350516, stance_knee: 1.0048632682423104, swing_knee: 1.0861231435248873, stance_ankle: 0.9545192644955575, swing_ankle: 0.8943504712111194, hip_adduction: 1.0153415932019765}
    pd_gains:
      upper_body: {kp: 36.73225347725995, kd: 1.1540222160594065}
      inter_leg: {kp: 28.13225317904677, kd: 0.2569340650036072}
      stance_knee: {kp: 39.613238871963745, kd: 1.086884055303545}
      swing_knee: {kp: 2.6164682344571326, kd: 0.04381621853486986}
      stance_ankle: {kp: 34.32744084307627, kd: 0.41840080916819977}
      swing_ankle: {kp: 6.702500410524153, kd: 0.42455536105243474}
      hip_adduction: {kp: 15.525751166306858, kd: 1.189525341512674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11998902013520807, phi_a_st: 0.04355551100236991, dphi_b: -0.2010361602526772, dphi_k_st: 0.21717628943708944, dphi_k_sw: 0.07449477321557085, dphi_a_st: 0.06924573895952207, bias: -0.28002594677931597}
      inter_leg: {phi_t_st: 0.22737561183093252, phi_il: -0.05912030164271664, phi_k_st: 0.04401479513222094, phi_k_sw: -0.11409421757691335, phi_a_st: 0.10763837882274382, dphi_il: -0.42842045779401733, bias: 0.786963579892975}
      stance_knee: {phi_k_st: -0.0684326668378747, dphi_k_st: -0.06158469374919823, bias: 0.07451583664224236}
      swing_knee: {phi_k_sw: 0.0850377162733315, dphi_k_sw: -0.0023593418588861164, bias: -0.24688104351350948}
      stance_ankle: {phi_b: 0.09444652704907096, phi_k_st: -0.025868674305062057, phi_a_st: 0.16146509534039488, phi_a_sw: 0.13567916166560967, dphi_t_st: 0.028627436094030304, dphi_il: 0.06077195872368774, dphi_k_st: -0.08262235464398136, dphi_a_st: 0.019801228323671642, dphi_a_sw: 0.03174898579105288, bias: -0.4049716797972228}
      swing_ankle: {phi_a_sw: 0.03865007850991012, dphi_a_sw: 0.19424467513501106, bias: 0.04749131633646351}
      hip_adduction: {phi_a_st: 0.06019288365495738, dphi_a_st: 0.007081137083840514, phi_roll: 0.05311207424433666, phi_yaw: -0.07062810165122077, phi_add: 0.19880315785682545, dphi_roll: 0.35254085156838355, dphi_yaw: 0.07288111101276443, dphi_add: 0.014624554407267794, bias: 0.14135144646570658}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.955045789553426, inter_leg: 1.0150778764135278, stance_knee: 0.9819639635709754, swing_knee: 1.0800855399802052, stance_ankle: 0.9535285996205403, swing_ankle: 0.9340525161518431, hip_adduction: 1.0414579394468957}
    pd_gains:
      upper_body: {kp: 36.76167041427349, kd: 1.1187669089684467}
      inter_leg: {kp: 28.15354329063958, kd: 0.24925948003700263}
      stance_knee: {kp: 39.59367137504613, kd: 1.0911763723548566}
      swing_knee: {kp: 2.6162581431332312, kd: 0.04109378106352642}
      stance_ankle: {kp: 34.34588319627102, kd: 0.3981930851114642}
      swing_ankle: {kp: 6.706667766079828, kd: 0.42201667442334806}
      hip_adduction: {kp: 15.56655306112916, kd: 1.1661503971367417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12807845765358955, phi_a_st: 0.05747184444164412, dphi_b: -0.17986437477099676, dphi_k_st: 0.21671237848191474, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.07361178396549312, bias: -0.2594959273285976}
      inter_leg: {phi_t_st: 0.17959088294526074, phi_il: -0.09139410396300768, phi_k_st: 0.06381475977694441, phi_k_sw: -0.1376113012414626, phi_a_st: 0.16591626132885523, dphi_il: -0.402739247373888, bias: 0.8181109841866113}
      stance_knee: {phi_k_st: -0.0607302500411265, dphi_k_st: -0.0449767509771859, bias: 0.04450471764411925}
      swing_knee: {phi_k_sw: 0.1203652412915819, dphi_k_sw: 0.007417423116179709, bias: -0.17033940574006776}
      stance_ankle: {phi_b: 0.09075325761655541, phi_k_st: -0.016601154840232484, phi_a_st: 0.1851759063507323, phi_a_sw: 0.17298456426941983, dphi_t_st: 0.04042391344025791, dphi_il: 0.06181353855194697, dphi_k_st: -0.09943981177650436, dphi_a_st: 0.024830355808659933, dphi_a_sw: 0.02904040419523204, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.07225835123766479, dphi_a_sw: 0.20022488201628205, bias: 0.01152632510352294}
      hip_adduction: {phi_a_st: 0.06636509723516346, dphi_a_st: 0.009768996372776234, phi_roll: 0.07475702488360465, phi_yaw: -0.10720372948453229, phi_add: 0.1660242583368012, dphi_roll: 0.3419173683775586, dphi_yaw: 0.08617624090122626, dphi_add: 0.023255665715229662, bias: 0.14335953406083735}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9562596611433443, inter_leg: 1.0038068391449422, stance_knee: 1.0326866350548372, swing_knee: 1.0868988936015618, stance_ankle: 0.9871191079633397, swing_ankle: 0.8834151837727531, hip_adduction: 1.0312293029843171}
    pd_gains:
      upper_body: {kp: 36.746256674228, kd: 1.1615104583789841}
      inter_leg: {kp: 28.150147913575125, kd: 0.20346377705316268}
      stance_knee: {kp: 39.61237578603044, kd: 1.1027165325492683}
      swing_knee: {kp: 2.5966022046973225, kd: 0.0605128969980231}
      stance_ankle: {kp: 34.33738472891301, kd: 0.4213410938116595}
      swing_ankle: {kp: 6.719338678741502, kd: 0.4254031821022368}
      hip_adduction: {kp: 15.672120843059677, kd: 1.166297640272024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11452141253534694, phi_a_st: 0.06045080363728911, dphi_b: -0.13645988796799838, dphi_k_st: 0.18960065940648965, dphi_k_sw: 0.0655272369528399, dphi_a_st: 0.08012895212548037, bias: -0.28997404285916123}
      inter_leg: {phi_t_st: 0.1918911239923562, phi_il: -0.08860860793618458, phi_k_st: 0.07191569782148768, phi_k_sw: -0.12632740079909607, phi_a_st: 0.1332632832570849, dphi_il: -0.4183406730844354, bias: 0.7721667675505423}
      stance_knee: {phi_k_st: -0.0704834177467691, dphi_k_st: -0.03992172300206106, bias: 0.07219845018911349}
      swing_knee: {phi_k_sw: 0.13602747668968357, dphi_k_sw: -0.015079864914072984, bias: -0.14606782324217546}
      stance_ankle: {phi_b: 0.08244167002610689, phi_k_st: -0.0180854410996596, phi_a_st: 0.12827257946058807, phi_a_sw: 0.15027622849009523, dphi_t_st: 0.03852705731834433, dphi_il: 0.06815578353719405, dphi_k_st: -0.11397551815695868, dphi_a_st: 0.020697452362676578, dphi_a_sw: 0.024157751329774838, bias: -0.40367752145920854}
      swing_ankle: {phi_a_sw: 0.023630217114789645, dphi_a_sw: 0.19048793335195283, bias: 0.01434267051146583}
      hip_adduction: {phi_a_st: 0.044054472092056866, dphi_a_st: 0.03753724824907597, phi_roll: 0.06778788747794917, phi_yaw: -0.0662886927903308, phi_add: 0.19235223294188544, dphi_roll: 0.3594868543755524, dphi_yaw: 0.07637713863336545, dphi_add: 0.010367304927670217, bias: 0.14403142882155212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446736312008649, inter_leg: 1.0222491778726068, stance_knee: 1.0102257853251877, swing_knee: 1.0777091286286615, stance_ankle: 1.0430053054688555, swing_ankle: 0.9386127982563307, hip_adduction: 1.0138600826667072}
    pd_gains:
      upper_body: {kp: 36.760806899628854, kd: 1.1712204884625195}
      inter_leg: {kp: 28.151145357423136, kd: 0.24714927670642814}
      stance_knee: {kp: 39.59380843116447, kd: 1.0857189002460346}
      swing_knee: {kp: 2.605850992751678, kd: 0.04428025532968298}
      stance_ankle: {kp: 34.34379743401612, kd: 0.4311123985315264}
      swing_ankle: {kp: 6.705237700593791, kd: 0.4111975234411234}
      hip_adduction: {kp: 15.6588030535259, kd: 1.1719137875157664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12125903293146309, phi_a_st: 0.04596892709532932, dphi_b: -0.14930933524164774, dphi_k_st: 0.19748678061690722, dphi_k_sw: 0.06061409999829365, dphi_a_st: 0.055008130650985004, bias: -0.2906305687737655}
      inter_leg: {phi_t_st: 0.21052838290766782, phi_il: -0.10223067043087217, phi_k_st: 0.04747084153823513, phi_k_sw: -0.17522119957502147, phi_a_st: 0.1037233740283628, dphi_il: -0.4340627444248929, bias: 0.8142092304904816}
      stance_knee: {phi_k_st: -0.07500953773537752, dphi_k_st: -0.03960077910934907, bias: 0.07774457197152038}
      swing_knee: {phi_k_sw: 0.09062302896181046, dphi_k_sw: -0.008415030448594015, bias: -0.17090600218041274}
      stance_ankle: {phi_b: 0.05575576147519802, phi_k_st: -0.04763495840078524, phi_a_st: 0.12611011436860253, phi_a_sw: 0.1547644245910146, dphi_t_st: 0.017280594934078377, dphi_il: 0.07299448012700827, dphi_k_st: -0.1046157439605373, dphi_a_st: 0.03229637536426738, dphi_a_sw: 0.024910963323425076, bias: -0.400166337968254}
      swing_ankle: {phi_a_sw: 0.031240659429712426, dphi_a_sw: 0.13255864174724113, bias: 0.018701371026885023}
      hip_adduction: {phi_a_st: 0.031191134810703645, dphi_a_st: 0.03772928670517631, phi_roll: 0.0681173251171063, phi_yaw: -0.0994813903082228, phi_add: 0.18183248561004073, dphi_roll: 0.3765278813294934, dphi_yaw: 0.06810935844440802, dphi_add: 0.02469599826425636, bias: 0.13008558603176754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561747264692467, inter_leg: 1.0150778764135278, stance_knee: 1.0216505734774801, swing_knee: 1.0800855399802052, stance_ankle: 1.0057680455966276, swing_ankle: 0.9340525161518431, hip_adduction: 1.0226213505575292}
    pd_gains:
      upper_body: {kp: 36.74234139136189, kd: 1.173311428806975}
      inter_leg: {kp: 28.15354329063958, kd: 0.24925948003700263}
      stance_knee: {kp: 39.624060383139714, kd: 1.112900842645104}
      swing_knee: {kp: 2.6162581431332312, kd: 0.04481058435556373}
      stance_ankle: {kp: 34.33283402896975, kd: 0.42244921813745245}
      swing_ankle: {kp: 6.699581217566433, kd: 0.42814864129669455}
      hip_adduction: {kp: 15.573635507049879, kd: 1.1660651054266267}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1231040186562705, phi_a_st: 0.06404011649161319, dphi_b: -0.16730433864632788, dphi_k_st: 0.20536429290833869, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.038954535769109976, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.09415902064716193, phi_k_st: 0.05296527961870221, phi_k_sw: -0.1376113012414626, phi_a_st: 0.12549868763476377, dphi_il: -0.4011708989306413, bias: 0.7794971891439375}
      stance_knee: {phi_k_st: -0.06308661361910495, dphi_k_st: -0.032340776005186304, bias: 0.07479882063879455}
      swing_knee: {phi_k_sw: 0.14423707445966677, dphi_k_sw: 0.007417423116179709, bias: -0.2198953539091558}
      stance_ankle: {phi_b: 0.09075325761655541, phi_k_st: -0.03801035362471158, phi_a_st: 0.16525287283429674, phi_a_sw: 0.15744426590911276, dphi_t_st: 0.027548577566433453, dphi_il: 0.06181353855194697, dphi_k_st: -0.09943981177650436, dphi_a_st: 0.046309642181945665, dphi_a_sw: 0.02233758228371818, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.07225835123766479, dphi_a_sw: 0.13957005355433222, bias: 0.02024400951576636}
      hip_adduction: {phi_a_st: 0.06013072728546005, dphi_a_st: 0.009768996372776234, phi_roll: 0.08138261077373267, phi_yaw: -0.08111588388384217, phi_add: 0.19385284564638458, dphi_roll: 0.34928266392903906, dphi_yaw: 0.09983254330434932, dphi_add: 0.04704916722190599, bias: 0.1294315223183774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9460633632058628, inter_leg: 1.0006162163224948, stance_knee: 1.0109051660047912, swing_knee: 1.0739208656926276, stance_ankle: 0.9964597996868146, swing_ankle: 0.9351146041360368, hip_adduction: 1.0232186174890168}
    pd_gains:
      upper_body: {kp: 36.74406361045988, kd: 1.1316293560525472}
      inter_leg: {kp: 28.149711951413046, kd: 0.24135575286403904}
      stance_knee: {kp: 39.6131042832403, kd: 1.0824364126890225}
      swing_knee: {kp: 2.583930776716952, kd: 0.04438908148698092}
      stance_ankle: {kp: 34.336972652332776, kd: 0.4272274612128793}
      swing_ankle: {kp: 6.703134303529648, kd: 0.41836882313356066}
      hip_adduction: {kp: 15.570699871803818, kd: 1.189495772304563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11889266874533591, phi_a_st: 0.07523084018169003, dphi_b: -0.19341649206164885, dphi_k_st: 0.21248297569409183, dphi_k_sw: 0.07422718094782871, dphi_a_st: 0.03060442680361617, bias: -0.2534644793548332}
      inter_leg: {phi_t_st: 0.22983020271587173, phi_il: -0.0702537341414526, phi_k_st: 0.0432630694512034, phi_k_sw: -0.14542357458626362, phi_a_st: 0.1236203409065504, dphi_il: -0.39031035154317867, bias: 0.8155126639635552}
      stance_knee: {phi_k_st: -0.07941436923730312, dphi_k_st: -0.0665868133071108, bias: 0.0740975206675352}
      swing_knee: {phi_k_sw: 0.13790508909525412, dphi_k_sw: 0.022782705460751642, bias: -0.22467133123035724}
      stance_ankle: {phi_b: 0.09125729234503512, phi_k_st: -0.012368606483462193, phi_a_st: 0.16686768672767244, phi_a_sw: 0.1756045299039575, dphi_t_st: 0.019128230769790467, dphi_il: 0.06875411162005306, dphi_k_st: -0.09698362862110285, dphi_a_st: 0.04468267116787963, dphi_a_sw: 0.029804251201970236, bias: -0.4020327591096275}
      swing_ankle: {phi_a_sw: 0.07042853010836912, dphi_a_sw: 0.2178982577752453, bias: 0.01638214221713467}
      hip_adduction: {phi_a_st: 0.04903254540587926, dphi_a_st: 0.01433063019263614, phi_roll: 0.07954404474577591, phi_yaw: -0.08124116288744684, phi_add: 0.19460404618370672, dphi_roll: 0.3825453912577434, dphi_yaw: 0.07249858550829229, dphi_add: 0.03429169507175185, bias: 0.11294850689882624}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938516960871721, inter_leg: 1.0378973503644848, stance_knee: 1.0179585011805403, swing_knee: 1.0885383759936607, stance_ankle: 0.9628058712894277, swing_ankle: 0.9504804343208183, hip_adduction: 1.0368133803560695}
    pd_gains:
      upper_body: {kp: 36.74429864423399, kd: 1.1499045619126385}
      inter_leg: {kp: 28.154866107966054, kd: 0.24684149359478225}
      stance_knee: {kp: 39.62749810120017, kd: 1.091154382857661}
      swing_knee: {kp: 2.5818117777243823, kd: 0.04840676784532287}
      stance_ankle: {kp: 34.34674176246334, kd: 0.3849336011168216}
      swing_ankle: {kp: 6.706998788414733, kd: 0.4222812247728936}
      hip_adduction: {kp: 15.661879032138819, kd: 1.1781395581685503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1426578468157663, phi_a_st: 0.05855660216202759, dphi_b: -0.1771843190181681, dphi_k_st: 0.21099649603001722, dphi_k_sw: 0.07895252918693138, dphi_a_st: 0.04372774161360351, bias: -0.24927436485011656}
      inter_leg: {phi_t_st: 0.20880239060800476, phi_il: -0.07786591594020185, phi_k_st: 0.045385274772276225, phi_k_sw: -0.1391230602469488, phi_a_st: 0.1271721447712878, dphi_il: -0.43550989726923034, bias: 0.8116888191315391}
      stance_knee: {phi_k_st: -0.08342204459612619, dphi_k_st: -0.03260729808533378, bias: 0.04104354802595758}
      swing_knee: {phi_k_sw: 0.09639417260099942, dphi_k_sw: 0.00862555344607413, bias: -0.20999140509698147}
      stance_ankle: {phi_b: 0.09249409465958035, phi_k_st: -0.043813407934994365, phi_a_st: 0.1656413764725054, phi_a_sw: 0.13806430353195495, dphi_t_st: 0.017954942862099997, dphi_il: 0.06505287856168279, dphi_k_st: -0.0974538712599404, dphi_a_st: 0.044120838917718716, dphi_a_sw: 0.018169980737108637, bias: -0.3849643720244418}
      swing_ankle: {phi_a_sw: 0.03996450863116778, dphi_a_sw: 0.21212666697512278, bias: 0.008491619302450102}
      hip_adduction: {phi_a_st: 0.04791507839460824, dphi_a_st: -0.03076691971979702, phi_roll: 0.07726285000105264, phi_yaw: -0.07869357558608771, phi_add: 0.1642594521382589, dphi_roll: 0.3519424222620358, dphi_yaw: 0.06930329088356439, dphi_add: 0.02031064478242882, bias: 0.10974460675085874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437076840247223, inter_leg: 1.0305528949376161, stance_knee: 1.005495853126709, swing_knee: 1.0985243019994841, stance_ankle: 0.9506880512044871, swing_ankle: 0.9219623194167927, hip_adduction: 1.0418604735481323}
    pd_gains:
      upper_body: {kp: 36.740139768536956, kd: 1.1556558116316418}
      inter_leg: {kp: 28.16089927956847, kd: 0.25207603005790447}
      stance_knee: {kp: 39.61781392971527, kd: 1.0936148537182508}
      swing_knee: {kp: 2.586150720655308, kd: 0.03401214500560186}
      stance_ankle: {kp: 34.3209953912675, kd: 0.43468287508920095}
      swing_ankle: {kp: 6.694168405521829, kd: 0.4161068173449193}
      hip_adduction: {kp: 15.560732729552837, kd: 1.1743710204553517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.127104879442387, phi_a_st: 0.054828119990580015, dphi_b: -0.18773294389389586, dphi_k_st: 0.20969689893355947, dphi_k_sw: 0.06791667279531718, dphi_a_st: 0.06486836561117948, bias: -0.27815740088279384}
      inter_leg: {phi_t_st: 0.18598648157066436, phi_il: -0.08767270543630815, phi_k_st: 0.054280916744895685, phi_k_sw: -0.12465078453487405, phi_a_st: 0.12529006310344484, dphi_il: -0.4423079293053079, bias: 0.8004546827323038}
      stance_knee: {phi_k_st: -0.05530638366001285, dphi_k_st: -0.03347615070412067, bias: 0.070390531646333}
      swing_knee: {phi_k_sw: 0.1145148441384998, dphi_k_sw: 0.03410528601224855, bias: -0.1739958440382159}
      stance_ankle: {phi_b: 0.08007043738473855, phi_k_st: -0.021210641562698064, phi_a_st: 0.17364771086945355, phi_a_sw: 0.1455568835495956, dphi_t_st: 0.03623962796759282, dphi_il: 0.06273864500218666, dphi_k_st: -0.09906180929991769, dphi_a_st: 0.02968754576508698, dphi_a_sw: 0.03799593674506541, bias: -0.3851620505101998}
      swing_ankle: {phi_a_sw: 0.060742199258713984, dphi_a_sw: 0.1793411485040016, bias: 0.02799460952107206}
      hip_adduction: {phi_a_st: 0.048331774132824544, dphi_a_st: 0.025377607193633765, phi_roll: 0.08244240517757138, phi_yaw: -0.06451858144111497, phi_add: 0.2021121099891278, dphi_roll: 0.35503073675532487, dphi_yaw: 0.08754662894571003, dphi_add: 0.012876895765075055, bias: 0.12785675362068774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500473338562151, inter_leg: 1.0280817149785373, stance_knee: 1.0185683615937784, swing_knee: 1.0682013699058845, stance_ankle: 0.9577391490201964, swing_ankle: 0.9365592288438024, hip_adduction: 1.0090952863823301}
    pd_gains:
      upper_body: {kp: 36.757097082107286, kd: 1.1608844641886187}
      inter_leg: {kp: 28.143237886340163, kd: 0.2527174010305845}
      stance_knee: {kp: 39.61435083935756, kd: 1.0701781451124002}
      swing_knee: {kp: 2.6175178552496576, kd: 0.046997540335740086}
      stance_ankle: {kp: 34.333248460679144, kd: 0.42654322799434424}
      swing_ankle: {kp: 6.699938186962298, kd: 0.4217834808466103}
      hip_adduction: {kp: 15.552126156008631, kd: 1.1583713124938126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12431704044179973, phi_a_st: 0.05685021718793769, dphi_b: -0.16705549407683748, dphi_k_st: 0.20145699001438622, dphi_k_sw: 0.10889078570277762, dphi_a_st: 0.05174712571468938, bias: -0.2690654532482493}
      inter_leg: {phi_t_st: 0.20558339634692036, phi_il: -0.09515911201665153, phi_k_st: 0.04671321029651926, phi_k_sw: -0.1911347949631511, phi_a_st: 0.09953617580414369, dphi_il: -0.4148523603789982, bias: 0.7812356635571531}
      stance_knee: {phi_k_st: -0.06138631405137252, dphi_k_st: -0.03909477107582649, bias: 0.08283844306878756}
      swing_knee: {phi_k_sw: 0.15006185452505302, dphi_k_sw: 0.027350976326355175, bias: -0.17567758239959883}
      stance_ankle: {phi_b: 0.06465375165057154, phi_k_st: -0.03413290444720061, phi_a_st: 0.16390251591810232, phi_a_sw: 0.1532123600945669, dphi_t_st: 0.023346624660991706, dphi_il: 0.06347639343643714, dphi_k_st: -0.09973823495612785, dphi_a_st: 0.01652081886619723, dphi_a_sw: 0.026988790400338917, bias: -0.4070765687354728}
      swing_ankle: {phi_a_sw: 0.04555345064998146, dphi_a_sw: 0.14036899014846702, bias: 0.022410690240075862}
      hip_adduction: {phi_a_st: 0.05870268652570619, dphi_a_st: 0.051335861975468564, phi_roll: 0.07074061199773585, phi_yaw: -0.09408603990697756, phi_add: 0.19414860075130042, dphi_roll: 0.33330214778313333, dphi_yaw: 0.09699171119635472, dphi_add: 0.016272360175000156, bias: 0.1317210880970396}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246119681737, inter_leg: 1.042214489487731, stance_knee: 1.0279652006904627, swing_knee: 1.0941113784247514, stance_ankle: 0.9922106799474865, swing_ankle: 0.94718719850031, hip_adduction: 1.0401479383975845}
    pd_gains:
      upper_body: {kp: 36.74212040902501, kd: 1.151419088940756}
      inter_leg: {kp: 28.15719733888473, kd: 0.2504988332708939}
      stance_knee: {kp: 39.60045512541395, kd: 1.0765914350555728}
      swing_knee: {kp: 2.59575536347126, kd: 0.05146830375131614}
      stance_ankle: {kp: 34.342339303456534, kd: 0.43850432083189766}
      swing_ankle: {kp: 6.708018101969444, kd: 0.42410240613029115}
      hip_adduction: {kp: 15.663138518879261, kd: 1.1678042251489926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1181425889285694, phi_a_st: 0.052054607365581984, dphi_b: -0.17521210333995368, dphi_k_st: 0.20871929796525204, dphi_k_sw: 0.07404780042152617, dphi_a_st: 0.09068355211025876, bias: -0.2866425984496231}
      inter_leg: {phi_t_st: 0.21669094640002629, phi_il: -0.0975506596728371, phi_k_st: 0.06174131318417295, phi_k_sw: -0.14346641141638, phi_a_st: 0.15193473918191946, dphi_il: -0.41988227653843146, bias: 0.758681331396753}
      stance_knee: {phi_k_st: -0.05155628830135335, dphi_k_st: -0.021818134292420514, bias: 0.046224177999847696}
      swing_knee: {phi_k_sw: 0.15031346467694462, dphi_k_sw: 0.0141345603667447, bias: -0.16926913231959437}
      stance_ankle: {phi_b: 0.07975470363982068, phi_k_st: -0.03328463793603755, phi_a_st: 0.15532015251942158, phi_a_sw: 0.14529458264388573, dphi_t_st: 0.015381374925117838, dphi_il: 0.06007812486499946, dphi_k_st: -0.10041813888890179, dphi_a_st: 0.03669646344873528, dphi_a_sw: 0.019499156227116687, bias: -0.4052136005289312}
      swing_ankle: {phi_a_sw: 0.01836967248340502, dphi_a_sw: 0.1424893130419354, bias: -0.014919614388634097}
      hip_adduction: {phi_a_st: 0.0483070255503832, dphi_a_st: -0.020756652196638255, phi_roll: 0.07540082206886246, phi_yaw: -0.08652290957811, phi_add: 0.17696938353158942, dphi_roll: 0.34099191842720616, dphi_yaw: 0.0672591936889794, dphi_add: 0.004117254475861107, bias: 0.12378639972956461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9367433156657986, inter_leg: 1.0407669724133561, stance_knee: 0.9811265052304475, swing_knee: 1.0730802624785198, stance_ankle: 1.0009933614207285, swing_ankle: 0.928206608454788, hip_adduction: 1.022770850149466}
    pd_gains:
      upper_body: {kp: 36.744024492526385, kd: 1.1184386193791467}
      inter_leg: {kp: 28.133349376698053, kd: 0.2441548350573125}
      stance_knee: {kp: 39.62607910712021, kd: 1.0994598668730156}
      swing_knee: {kp: 2.5846352806222725, kd: 0.05285812524893508}
      stance_ankle: {kp: 34.35258674055342, kd: 0.4154445011796914}
      swing_ankle: {kp: 6.639874879940395, kd: 0.42985536582272876}
      hip_adduction: {kp: 15.582107851606935, kd: 1.168919451317106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13454412991131728, phi_a_st: 0.06541322630065642, dphi_b: -0.1816329144569584, dphi_k_st: 0.20906628753995077, dphi_k_sw: 0.0734416707674406, dphi_a_st: 0.07206131525722136, bias: -0.2376584824175543}
      inter_leg: {phi_t_st: 0.2170460625098406, phi_il: -0.06698727384279357, phi_k_st: 0.03366592325892259, phi_k_sw: -0.14519508058820316, phi_a_st: 0.12493928687950924, dphi_il: -0.39319400925774733, bias: 0.8215286993134246}
      stance_knee: {phi_k_st: -0.07873155381668268, dphi_k_st: -0.03154137918454391, bias: 0.06662627826328622}
      swing_knee: {phi_k_sw: 0.15194158530255844, dphi_k_sw: 0.005777300980784975, bias: -0.21313286512113255}
      stance_ankle: {phi_b: 0.08427583930949056, phi_k_st: -0.009592665081186103, phi_a_st: 0.18427387159743103, phi_a_sw: 0.15971720638734985, dphi_t_st: 0.032371795171729126, dphi_il: 0.06179355333792372, dphi_k_st: -0.09985384501708393, dphi_a_st: 0.05723545021986244, dphi_a_sw: 0.015177368978077165, bias: -0.3786445962089795}
      swing_ankle: {phi_a_sw: 0.03946033852813232, dphi_a_sw: 0.17345921419336066, bias: 0.009521964671536046}
      hip_adduction: {phi_a_st: 0.08135943344610022, dphi_a_st: -0.029062684077320794, phi_roll: 0.06923714783450365, phi_yaw: -0.09720532136315532, phi_add: 0.17869284041632388, dphi_roll: 0.35230409740032975, dphi_yaw: 0.085958862812547, dphi_add: 0.049041609902707325, bias: 0.14381365030981672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927385129124248, inter_leg: 1.0406922959448328, stance_knee: 1.0250220191470965, swing_knee: 1.0939889661611255, stance_ankle: 0.9831631361408605, swing_ankle: 0.9486043131790326, hip_adduction: 1.0404708592549101}
    pd_gains:
      upper_body: {kp: 36.732583773610166, kd: 1.156376368442345}
      inter_leg: {kp: 28.13624207755456, kd: 0.21003523178370673}
      stance_knee: {kp: 39.60270783589143, kd: 1.0718469280657184}
      swing_knee: {kp: 2.5806898758751027, kd: 0.06161401203377581}
      stance_ankle: {kp: 34.33489639633748, kd: 0.40889018898621887}
      swing_ankle: {kp: 6.699354386643352, kd: 0.4152927412282366}
      hip_adduction: {kp: 15.564200185462365, kd: 1.1732924976896937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1210134578477169, phi_a_st: 0.04824470270877054, dphi_b: -0.19233517334343173, dphi_k_st: 0.17174173804423526, dphi_k_sw: 0.07241884040777666, dphi_a_st: 0.0633134430677772, bias: -0.2653966374296512}
      inter_leg: {phi_t_st: 0.20022652725924825, phi_il: -0.08256210057640904, phi_k_st: 0.06436320019692773, phi_k_sw: -0.12875727726575553, phi_a_st: 0.12684348315588703, dphi_il: -0.39593755912521783, bias: 0.7514137600765037}
      stance_knee: {phi_k_st: -0.049352684760444826, dphi_k_st: -0.03348394496221455, bias: 0.08299443896800944}
      swing_knee: {phi_k_sw: 0.13383607299068978, dphi_k_sw: -0.026200150132425923, bias: -0.14365831577576205}
      stance_ankle: {phi_b: 0.08544622088193495, phi_k_st: -0.031065763687688545, phi_a_st: 0.16079116613761255, phi_a_sw: 0.14794138466979653, dphi_t_st: 0.035708588208472995, dphi_il: 0.05971524485570162, dphi_k_st: -0.11386274138568757, dphi_a_st: 0.03971007801853117, dphi_a_sw: 0.027574689782239974, bias: -0.3998665261356002}
      swing_ankle: {phi_a_sw: 0.025640353874105452, dphi_a_sw: 0.14671796243268584, bias: 0.03999542591271636}
      hip_adduction: {phi_a_st: 0.03869421833117488, dphi_a_st: 0.05520274500417795, phi_roll: 0.06328739049288007, phi_yaw: -0.10330119436284234, phi_add: 0.19704613502305796, dphi_roll: 0.3600489283067512, dphi_yaw: 0.07206461952876668, dphi_add: 0.043186466338000454, bias: 0.13039517643721205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.916272837151219, inter_leg: 1.0461678746767666, stance_knee: 1.0061000420428232, swing_knee: 1.0959862876419324, stance_ankle: 0.9740666121656544, swing_ankle: 0.9517184756354525, hip_adduction: 1.035945368974511}
    pd_gains:
      upper_body: {kp: 36.73226720508418, kd: 1.1578247129680437}
      inter_leg: {kp: 28.152444217994006, kd: 0.21848471103942}
      stance_knee: {kp: 39.61926770267462, kd: 1.075953714948491}
      swing_knee: {kp: 2.546085346969523, kd: 0.03783350307233748}
      stance_ankle: {kp: 34.333357607158504, kd: 0.40455324021054384}
      swing_ankle: {kp: 6.710448976059575, kd: 0.42545505469106387}
      hip_adduction: {kp: 15.555730460486338, kd: 1.1853082512654676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12537851028316052, phi_a_st: 0.05294318250281525, dphi_b: -0.192660057685252, dphi_k_st: 0.16986017673886297, dphi_k_sw: 0.088835011010856, dphi_a_st: 0.07460760505103708, bias: -0.25453466527429813}
      inter_leg: {phi_t_st: 0.18876038015165808, phi_il: -0.07686140201962677, phi_k_st: 0.05178604223883518, phi_k_sw: -0.15868209943914546, phi_a_st: 0.12306669515735165, dphi_il: -0.3960658108832407, bias: 0.7943763486781218}
      stance_knee: {phi_k_st: -0.05126775450263586, dphi_k_st: -0.040392596055998875, bias: 0.05995338739359764}
      swing_knee: {phi_k_sw: 0.12810626958818264, dphi_k_sw: -0.01114913774317789, bias: -0.13650841511962777}
      stance_ankle: {phi_b: 0.065493507665128, phi_k_st: -0.020702982153879973, phi_a_st: 0.1619774199773381, phi_a_sw: 0.1566944134388964, dphi_t_st: 0.029697107744582837, dphi_il: 0.05145334106975502, dphi_k_st: -0.11269112040961322, dphi_a_st: 0.041940776817274365, dphi_a_sw: 0.026657011250762287, bias: -0.3978342090911839}
      swing_ankle: {phi_a_sw: 0.048816231351695126, dphi_a_sw: 0.18812501859720968, bias: 0.014089828515122403}
      hip_adduction: {phi_a_st: 0.03832200676650658, dphi_a_st: -0.011987503247301206, phi_roll: 0.07901426326661312, phi_yaw: -0.10682432320545279, phi_add: 0.2089353790404632, dphi_roll: 0.35959487544636676, dphi_yaw: 0.09188641069390413, dphi_add: 0.04464040694547593, bias: 0.13120807730431774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436666921978774, inter_leg: 1.0150778764135278, stance_knee: 0.9819639635709754, swing_knee: 1.0800855399802052, stance_ankle: 1.0057680455966276, swing_ankle: 0.9340525161518431, hip_adduction: 1.0290422192739985}
    pd_gains:
      upper_body: {kp: 36.74234139136189, kd: 1.1187669089684467}
      inter_leg: {kp: 28.139428568348187, kd: 0.2646986004770711}
      stance_knee: {kp: 39.61168443666078, kd: 1.102134573454602}
      swing_knee: {kp: 2.6162581431332312, kd: 0.03292030746590981}
      stance_ankle: {kp: 34.34588319627102, kd: 0.40337316289557623}
      swing_ankle: {kp: 6.706667766079828, kd: 0.42201667442334806}
      hip_adduction: {kp: 15.573635507049879, kd: 1.166284934514913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1368584180301912, phi_a_st: 0.06404011649161319, dphi_b: -0.17986437477099676, dphi_k_st: 0.21671237848191474, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.038954535769109976, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.07697828734942103, phi_k_st: 0.03881439748994458, phi_k_sw: -0.1376113012414626, phi_a_st: 0.129230308262086, dphi_il: -0.4011708989306413, bias: 0.8181109841866113}
      stance_knee: {phi_k_st: -0.07724387550369334, dphi_k_st: -0.03961716177821552, bias: 0.07479882063879455}
      swing_knee: {phi_k_sw: 0.1400896770786891, dphi_k_sw: 0.015970483033385878, bias: -0.2198953539091558}
      stance_ankle: {phi_b: 0.08466076094799174, phi_k_st: -0.03356187616936253, phi_a_st: 0.16340338497219786, phi_a_sw: 0.17298456426941983, dphi_t_st: 0.04633966271109647, dphi_il: 0.06181353855194697, dphi_k_st: -0.10955129586870613, dphi_a_st: 0.029354326879404192, dphi_a_sw: 0.02233758228371818, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.04014602665392339, dphi_a_sw: 0.15538796992715898, bias: 0.04055612506667878}
      hip_adduction: {phi_a_st: 0.05379473164632029, dphi_a_st: 0.017032981460488157, phi_roll: 0.09702517004650385, phi_yaw: -0.08111588388384217, phi_add: 0.1734721947719193, dphi_roll: 0.34928266392903906, dphi_yaw: 0.07234993019943033, dphi_add: 0.04704916722190599, bias: 0.11596742406889421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531735205067349, inter_leg: 0.9788348960542124, stance_knee: 0.9819157645624897, swing_knee: 1.0950056085645883, stance_ankle: 0.958593192785697, swing_ankle: 0.9113816785151075, hip_adduction: 1.033398695055253}
    pd_gains:
      upper_body: {kp: 36.75934137395558, kd: 1.1429719962965317}
      inter_leg: {kp: 28.146214479801078, kd: 0.26605200470561186}
      stance_knee: {kp: 39.6144932039771, kd: 1.0989641764978402}
      swing_knee: {kp: 2.570216012857497, kd: 0.04154579139363499}
      stance_ankle: {kp: 34.316975184554515, kd: 0.4314635096575683}
      swing_ankle: {kp: 6.715879867817513, kd: 0.41202132102712474}
      hip_adduction: {kp: 15.563390338347622, kd: 1.1669663188000903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11343147269557562, phi_a_st: 0.049090077015895586, dphi_b: -0.2002313634406727, dphi_k_st: 0.21488834663267906, dphi_k_sw: 0.05707422988096105, dphi_a_st: 0.0782886621519507, bias: -0.27482528113528504}
      inter_leg: {phi_t_st: 0.17615833583473908, phi_il: -0.06516782069596155, phi_k_st: 0.0359261061738075, phi_k_sw: -0.15276584569813645, phi_a_st: 0.1182275697274481, dphi_il: -0.439575181415698, bias: 0.8075946623328626}
      stance_knee: {phi_k_st: -0.07056445835037473, dphi_k_st: -0.03716667881713273, bias: 0.06947825680501907}
      swing_knee: {phi_k_sw: 0.12700503192728338, dphi_k_sw: 0.03172844355015893, bias: -0.17866521512312222}
      stance_ankle: {phi_b: 0.09799373856323791, phi_k_st: -0.03208801752179753, phi_a_st: 0.18300515074897386, phi_a_sw: 0.13366513240268846, dphi_t_st: 0.023276575374464814, dphi_il: 0.0806610568628258, dphi_k_st: -0.10855505915915228, dphi_a_st: 0.011992155360537585, dphi_a_sw: 0.02100029103242966, bias: -0.38299864435735953}
      swing_ankle: {phi_a_sw: 0.040918886751760974, dphi_a_sw: 0.1669769403358026, bias: 0.044425190472466625}
      hip_adduction: {phi_a_st: 0.04815118137737705, dphi_a_st: 0.02895284155571131, phi_roll: 0.07161715450573308, phi_yaw: -0.07551653800847982, phi_add: 0.18780119339775653, dphi_roll: 0.3646369958681949, dphi_yaw: 0.08544701454086584, dphi_add: 0.02596777807480963, bias: 0.14352396527557307}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9582509230107434, inter_leg: 0.9994932675449117, stance_knee: 1.0107142570291545, swing_knee: 1.0670174862241881, stance_ankle: 0.963021035782287, swing_ankle: 0.9374443023865155, hip_adduction: 1.0113930326392722}
    pd_gains:
      upper_body: {kp: 36.766388234810606, kd: 1.1623012343532353}
      inter_leg: {kp: 28.135956411000016, kd: 0.2530146465841384}
      stance_knee: {kp: 39.62243089084184, kd: 1.0715724528500585}
      swing_knee: {kp: 2.614758601589936, kd: 0.029369601219756153}
      stance_ankle: {kp: 34.33545226101621, kd: 0.42381576378807356}
      swing_ankle: {kp: 6.699243703236856, kd: 0.40808642140414636}
      hip_adduction: {kp: 15.667276684321205, kd: 1.162383998870115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12686386950409875, phi_a_st: 0.0786845124393149, dphi_b: -0.18165458796408515, dphi_k_st: 0.20689006709592603, dphi_k_sw: 0.09903690965182373, dphi_a_st: 0.050452644023127574, bias: -0.2691318078863626}
      inter_leg: {phi_t_st: 0.18068020057494094, phi_il: -0.1023547784066964, phi_k_st: 0.04825406803062626, phi_k_sw: -0.13415240173893342, phi_a_st: 0.10529447020446833, dphi_il: -0.41529941554030203, bias: 0.7840333999012377}
      stance_knee: {phi_k_st: -0.06118467034034535, dphi_k_st: -0.03019262352118988, bias: 0.0607430664580862}
      swing_knee: {phi_k_sw: 0.12665230906875954, dphi_k_sw: 0.018609947344413954, bias: -0.16897881107994342}
      stance_ankle: {phi_b: 0.06835176736073426, phi_k_st: -0.03728387112052631, phi_a_st: 0.16371549614952918, phi_a_sw: 0.15322679833719394, dphi_t_st: 0.025110892348516593, dphi_il: 0.05280161123221888, dphi_k_st: -0.10160209186047288, dphi_a_st: 0.013149953027224832, dphi_a_sw: 0.021528287304253966, bias: -0.4062956417809153}
      swing_ankle: {phi_a_sw: 0.07724557134218704, dphi_a_sw: 0.1363050929953178, bias: 0.026986200366005242}
      hip_adduction: {phi_a_st: 0.057485464225132815, dphi_a_st: 0.0414950776489619, phi_roll: 0.06911150358407447, phi_yaw: -0.04838950915875686, phi_add: 0.20220988152986646, dphi_roll: 0.33362458797317146, dphi_yaw: 0.07508251538936914, dphi_add: 0.028843285712304587, bias: 0.13134469456290904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9098531718088296, inter_leg: 0.9902197517400104, stance_knee: 1.0012085883246977, swing_knee: 1.0767391483484627, stance_ankle: 0.959821951038197, swing_ankle: 0.9414042229216066, hip_adduction: 1.0594986818394478}
    pd_gains:
      upper_body: {kp: 36.7555396497405, kd: 1.1222279946727822}
      inter_leg: {kp: 28.14978065497394, kd: 0.21709766142781614}
      stance_knee: {kp: 39.61419808310083, kd: 1.0786480411127946}
      swing_knee: {kp: 2.5956056451916107, kd: 0.043118980985842395}
      stance_ankle: {kp: 34.32427770844125, kd: 0.42609503775182533}
      swing_ankle: {kp: 6.702740000853502, kd: 0.409456017579399}
      hip_adduction: {kp: 15.648280252860046, kd: 1.1659760649300501}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12271348001739181, phi_a_st: 0.06106991568236002, dphi_b: -0.1580285059813752, dphi_k_st: 0.205767446598115, dphi_k_sw: 0.08809132642966191, dphi_a_st: 0.07130530333120742, bias: -0.2615804425912444}
      inter_leg: {phi_t_st: 0.17190779787524163, phi_il: -0.0956517358047759, phi_k_st: 0.053130087220188985, phi_k_sw: -0.12396336457624166, phi_a_st: 0.14488739911425744, dphi_il: -0.4020946042764859, bias: 0.8195124743057144}
      stance_knee: {phi_k_st: -0.07245785027175906, dphi_k_st: -0.03813302580117761, bias: 0.06573746113670603}
      swing_knee: {phi_k_sw: 0.0834709997492535, dphi_k_sw: 0.012324386593097848, bias: -0.18386048297903693}
      stance_ankle: {phi_b: 0.07120588661102348, phi_k_st: -0.01690312130538939, phi_a_st: 0.12982052114474016, phi_a_sw: 0.14620286958834663, dphi_t_st: 0.030189406890203677, dphi_il: 0.060853132966441695, dphi_k_st: -0.09544439975413332, dphi_a_st: 0.029972196301637253, dphi_a_sw: 0.031950631591619184, bias: -0.409083898994852}
      swing_ankle: {phi_a_sw: 0.035943584919284385, dphi_a_sw: 0.13853937689655585, bias: 0.048834711623070494}
      hip_adduction: {phi_a_st: 0.03874196611961105, dphi_a_st: 0.0030287335494021336, phi_roll: 0.07964921472108273, phi_yaw: -0.08397928551273533, phi_add: 0.18934294665884682, dphi_roll: 0.343219209766435, dphi_yaw: 0.08139096647587421, dphi_add: 0.0002699117764269499, bias: 0.11663019338254235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194821704881202, inter_leg: 1.0400571300485262, stance_knee: 1.018466979988275, swing_knee: 1.080129778391881, stance_ankle: 0.9712705004902691, swing_ankle: 0.9468277934563607, hip_adduction: 1.038779491633215}
    pd_gains:
      upper_body: {kp: 36.735066740725564, kd: 1.1660059474556475}
      inter_leg: {kp: 28.13562023782514, kd: 0.20730124419547288}
      stance_knee: {kp: 39.62677273723787, kd: 1.0758845513025816}
      swing_knee: {kp: 2.544682051744559, kd: 0.0277656817972051}
      stance_ankle: {kp: 34.32963913451436, kd: 0.40225705210274}
      swing_ankle: {kp: 6.715131351661929, kd: 0.42505866879418774}
      hip_adduction: {kp: 15.562275095849746, kd: 1.1788958440984894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11670840924965346, phi_a_st: 0.05806538391814858, dphi_b: -0.19849472814213548, dphi_k_st: 0.17538127823450173, dphi_k_sw: 0.0928401170441915, dphi_a_st: 0.06560730012272947, bias: -0.2570285061071809}
      inter_leg: {phi_t_st: 0.18363241018930512, phi_il: -0.07400446675959425, phi_k_st: 0.05063073984050162, phi_k_sw: -0.1649744094915232, phi_a_st: 0.1173961013548623, dphi_il: -0.3978519477868269, bias: 0.7983783611485903}
      stance_knee: {phi_k_st: -0.05877539850053945, dphi_k_st: -0.03299753684522674, bias: 0.06288598875070857}
      swing_knee: {phi_k_sw: 0.12284328591086249, dphi_k_sw: -0.010500146832974662, bias: -0.13338817551938878}
      stance_ankle: {phi_b: 0.06410283071019798, phi_k_st: -0.02289800703097016, phi_a_st: 0.16563019595606382, phi_a_sw: 0.15023334405155117, dphi_t_st: 0.037242441549808776, dphi_il: 0.05831995593958552, dphi_k_st: -0.11029828870452775, dphi_a_st: 0.050408315303095454, dphi_a_sw: 0.028182968945699743, bias: -0.4080550591452744}
      swing_ankle: {phi_a_sw: 0.050378052106423904, dphi_a_sw: 0.178108084819109, bias: 0.027772159721239698}
      hip_adduction: {phi_a_st: 0.03786376118398315, dphi_a_st: -0.017185957846737064, phi_roll: 0.06430921251469703, phi_yaw: -0.10530626834700808, phi_add: 0.20115972404883634, dphi_roll: 0.35697232360059017, dphi_yaw: 0.08485542460535567, dphi_add: 0.033663026530206946, bias: 0.13544938103235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332335604852664, inter_leg: 1.031131407227714, stance_knee: 0.9927519408931839, swing_knee: 1.0925361811905778, stance_ankle: 0.9579568728914429, swing_ankle: 0.885133808658318, hip_adduction: 1.0087279055202825}
    pd_gains:
      upper_body: {kp: 36.737960490812206, kd: 1.1505658974879662}
      inter_leg: {kp: 28.13194575905424, kd: 0.25825686197599185}
      stance_knee: {kp: 39.615355368531, kd: 1.0835633700931142}
      swing_knee: {kp: 2.596447335850418, kd: 0.032149592586143874}
      stance_ankle: {kp: 34.32965902705457, kd: 0.41726132341794403}
      swing_ankle: {kp: 6.708795217176401, kd: 0.4225472310134294}
      hip_adduction: {kp: 15.517800776718085, kd: 1.1908889222732248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11558685433471282, phi_a_st: 0.04783223804013671, dphi_b: -0.19807220729989072, dphi_k_st: 0.2123980125207461, dphi_k_sw: 0.06690148791117839, dphi_a_st: 0.07888604743263826, bias: -0.2789516078320827}
      inter_leg: {phi_t_st: 0.25303064217795534, phi_il: -0.06779743563446122, phi_k_st: 0.05500117198681103, phi_k_sw: -0.12163891937016703, phi_a_st: 0.11152096514925394, dphi_il: -0.43517390341327866, bias: 0.7848788404700083}
      stance_knee: {phi_k_st: -0.0628248465466665, dphi_k_st: -0.05966935224473897, bias: 0.06984812673253579}
      swing_knee: {phi_k_sw: 0.07611401351478936, dphi_k_sw: 0.001992093692890547, bias: -0.23720820367854878}
      stance_ankle: {phi_b: 0.09206008745366197, phi_k_st: -0.019930737468603518, phi_a_st: 0.16619049816942466, phi_a_sw: 0.14681180148823075, dphi_t_st: 0.028427898441609235, dphi_il: 0.06736866894203783, dphi_k_st: -0.09071561589371677, dphi_a_st: 0.0195977220852553, dphi_a_sw: 0.0244084114072884, bias: -0.3878845696275211}
      swing_ankle: {phi_a_sw: 0.04429340415698932, dphi_a_sw: 0.1947014035376228, bias: 0.04766007075097832}
      hip_adduction: {phi_a_st: 0.05427129219608056, dphi_a_st: 0.0060958222946529, phi_roll: 0.05300284874670844, phi_yaw: -0.061853171994177246, phi_add: 0.1956855928115701, dphi_roll: 0.3569986552624201, dphi_yaw: 0.08498656191398046, dphi_add: 0.013216571073352251, bias: 0.1292045949942609}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344508101384251, inter_leg: 1.0456917224294497, stance_knee: 1.0094235882959708, swing_knee: 1.0849040433712607, stance_ankle: 0.9531813073684247, swing_ankle: 0.9442235683025837, hip_adduction: 1.0474124033752865}
    pd_gains:
      upper_body: {kp: 36.73508075653624, kd: 1.1472843042735372}
      inter_leg: {kp: 28.155610593029817, kd: 0.21661647717544277}
      stance_knee: {kp: 39.623211849905786, kd: 1.0848505513781084}
      swing_knee: {kp: 2.5844405057502455, kd: 0.042664736276046764}
      stance_ankle: {kp: 34.31058309322269, kd: 0.39799759471014523}
      swing_ankle: {kp: 6.6461293948510045, kd: 0.4186419128678331}
      hip_adduction: {kp: 15.562586607038476, kd: 1.1905488044842565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.126740724008807, phi_a_st: 0.05491678152490909, dphi_b: -0.1742679324040681, dphi_k_st: 0.16665460243831698, dphi_k_sw: 0.06337890882662413, dphi_a_st: 0.07902954844949867, bias: -0.22056786038739265}
      inter_leg: {phi_t_st: 0.189593244629494, phi_il: -0.08102672669376085, phi_k_st: 0.036609895580924014, phi_k_sw: -0.13729569340303, phi_a_st: 0.1429694101235176, dphi_il: -0.40323454786999513, bias: 0.7959044557314954}
      stance_knee: {phi_k_st: -0.06431959875428316, dphi_k_st: -0.0348750686121798, bias: 0.06464987102718844}
      swing_knee: {phi_k_sw: 0.12926797230957182, dphi_k_sw: 0.04544748022824048, bias: -0.1407589993757096}
      stance_ankle: {phi_b: 0.06380290115549975, phi_k_st: -0.005274826490649661, phi_a_st: 0.160578525519995, phi_a_sw: 0.15213300424116238, dphi_t_st: 0.03584651557314557, dphi_il: 0.06801500347615351, dphi_k_st: -0.09954865911175716, dphi_a_st: 0.04888824157459171, dphi_a_sw: 0.02685865385223105, bias: -0.39721631972463944}
      swing_ankle: {phi_a_sw: 0.047937398301297, dphi_a_sw: 0.17571731364917548, bias: 0.03685854639141522}
      hip_adduction: {phi_a_st: 0.04377017752242317, dphi_a_st: -0.01496590053034443, phi_roll: 0.07259998977186471, phi_yaw: -0.10564749794627314, phi_add: 0.19536495666266782, dphi_roll: 0.3663807749976023, dphi_yaw: 0.08531606264120102, dphi_add: 0.05093746298970294, bias: 0.13062038126782025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396068919996419, inter_leg: 1.0013255057559851, stance_knee: 1.0193448232998736, swing_knee: 1.068891430553038, stance_ankle: 0.9911203230192396, swing_ankle: 0.9576180716588707, hip_adduction: 1.0214466684236674}
    pd_gains:
      upper_body: {kp: 36.76329605608669, kd: 1.1724171575647053}
      inter_leg: {kp: 28.1588414543608, kd: 0.24706366528756057}
      stance_knee: {kp: 39.58647604905727, kd: 1.0968643006042913}
      swing_knee: {kp: 2.560895288109341, kd: 0.06301312829821425}
      stance_ankle: {kp: 34.35504535808491, kd: 0.435556851854593}
      swing_ankle: {kp: 6.703203439535613, kd: 0.4169092149280171}
      hip_adduction: {kp: 15.67153843024038, kd: 1.1894069228618152}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1184100206367314, phi_a_st: 0.06105210018649983, dphi_b: -0.17863115333215812, dphi_k_st: 0.2009378916379181, dphi_k_sw: 0.08443639774073579, dphi_a_st: 0.06470878040507848, bias: -0.28121232373789806}
      inter_leg: {phi_t_st: 0.18156858394496317, phi_il: -0.10590095035862523, phi_k_st: 0.07311511758102912, phi_k_sw: -0.17568960261182046, phi_a_st: 0.13975901964028048, dphi_il: -0.40569233940226235, bias: 0.7844073084640925}
      stance_knee: {phi_k_st: -0.06881410099227088, dphi_k_st: -0.043527067169381685, bias: 0.07411500199999084}
      swing_knee: {phi_k_sw: 0.07559865649532181, dphi_k_sw: -0.020194857290325, bias: -0.17043163823229682}
      stance_ankle: {phi_b: 0.09027972256401785, phi_k_st: -0.023923749140837322, phi_a_st: 0.1357088881710384, phi_a_sw: 0.15905434451373848, dphi_t_st: 0.009061400455062579, dphi_il: 0.07927176731295837, dphi_k_st: -0.11423464674749709, dphi_a_st: 0.01557347706017075, dphi_a_sw: 0.011593299025097821, bias: -0.40127872968936795}
      swing_ankle: {phi_a_sw: 0.07409622634471348, dphi_a_sw: 0.14674653174442234, bias: 0.022280405105421845}
      hip_adduction: {phi_a_st: 0.04548996327192078, dphi_a_st: -0.006753930835531818, phi_roll: 0.07142135884976245, phi_yaw: -0.0796317258875627, phi_add: 0.18421404571014605, dphi_roll: 0.3819476155053037, dphi_yaw: 0.07753192327472347, dphi_add: 0.017465623333880166, bias: 0.10947207664194812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482652793019831, inter_leg: 1.0393440000222147, stance_knee: 1.0093187335913503, swing_knee: 1.0669299378411459, stance_ankle: 0.9632472484757441, swing_ankle: 0.8935972018073071, hip_adduction: 1.017986315932942}
    pd_gains:
      upper_body: {kp: 36.72619683023856, kd: 1.1747101252236}
      inter_leg: {kp: 28.157312095217648, kd: 0.23430125747651828}
      stance_knee: {kp: 39.6191312620229, kd: 1.087245605788577}
      swing_knee: {kp: 2.6147784158916223, kd: 0.03268336103355561}
      stance_ankle: {kp: 34.33872601672137, kd: 0.4350143333243541}
      swing_ankle: {kp: 6.711749910835188, kd: 0.41592007012925536}
      hip_adduction: {kp: 15.675028796462486, kd: 1.1432894766751538}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12191516766541673, phi_a_st: 0.05458979193659686, dphi_b: -0.16364153971071196, dphi_k_st: 0.19403531665919985, dphi_k_sw: 0.0878240043958376, dphi_a_st: 0.0667346852337291, bias: -0.28566209005128207}
      inter_leg: {phi_t_st: 0.19919418386806512, phi_il: -0.08652212037172043, phi_k_st: 0.06931250553632108, phi_k_sw: -0.13378123809294257, phi_a_st: 0.10073825479705324, dphi_il: -0.42490748324930455, bias: 0.7901031523469638}
      stance_knee: {phi_k_st: -0.061466208952331285, dphi_k_st: -0.03573181877892682, bias: 0.07303837345337649}
      swing_knee: {phi_k_sw: 0.1429392013417154, dphi_k_sw: -0.012368817901383968, bias: -0.15013163253564943}
      stance_ankle: {phi_b: 0.09918711026353859, phi_k_st: -0.024124138514623455, phi_a_st: 0.1716565435474585, phi_a_sw: 0.16200971390362068, dphi_t_st: 0.031506039590935765, dphi_il: 0.06824314554131533, dphi_k_st: -0.11530055002478876, dphi_a_st: 0.0237769107608901, dphi_a_sw: 0.02903147731319479, bias: -0.40875594870985005}
      swing_ankle: {phi_a_sw: 0.08288456085923271, dphi_a_sw: 0.13428169474149987, bias: 0.01964073545235092}
      hip_adduction: {phi_a_st: 0.041846669576812115, dphi_a_st: 0.03709280452641863, phi_roll: 0.0713449000793843, phi_yaw: -0.09954261427477691, phi_add: 0.20222082933327332, dphi_roll: 0.33484593487673625, dphi_yaw: 0.10308006766170885, dphi_add: 0.025757752951012847, bias: 0.12241117024112673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9421719953062188, inter_leg: 0.9857092969007776, stance_knee: 0.9892576682106418, swing_knee: 1.0865598910851364, stance_ankle: 0.9412115452221242, swing_ankle: 0.9293777301690117, hip_adduction: 1.042455256285912}
    pd_gains:
      upper_body: {kp: 36.75632658737768, kd: 1.1478486053499783}
      inter_leg: {kp: 28.15077709994152, kd: 0.2608546290287717}
      stance_knee: {kp: 39.60842944522752, kd: 1.0934409956483793}
      swing_knee: {kp: 2.57406937727976, kd: 0.038740818294574625}
      stance_ankle: {kp: 34.327429710983225, kd: 0.43208827328066035}
      swing_ankle: {kp: 6.702631846670295, kd: 0.4150884817056746}
      hip_adduction: {kp: 15.5566881051901, kd: 1.1739785321695366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11815998763988014, phi_a_st: 0.05335179547921206, dphi_b: -0.19940691940142102, dphi_k_st: 0.2041992210771222, dphi_k_sw: 0.05499461652348019, dphi_a_st: 0.07936927017925775, bias: -0.2681014616837991}
      inter_leg: {phi_t_st: 0.1810756558275986, phi_il: -0.06392597291188086, phi_k_st: 0.03473479111982641, phi_k_sw: -0.14932037661041034, phi_a_st: 0.13082027025395235, dphi_il: -0.4466621463949895, bias: 0.8081446380816756}
      stance_knee: {phi_k_st: -0.08368061874643903, dphi_k_st: -0.041536593453928836, bias: 0.07009300338219077}
      swing_knee: {phi_k_sw: 0.13460925985355998, dphi_k_sw: 0.03242084435407257, bias: -0.18667713023755905}
      stance_ankle: {phi_b: 0.09196502187318417, phi_k_st: -0.02876103539567227, phi_a_st: 0.16714350548143986, phi_a_sw: 0.12180435945214765, dphi_t_st: 0.030775915450365256, dphi_il: 0.08200124242635366, dphi_k_st: -0.10726973067874436, dphi_a_st: 0.02026008171483813, dphi_a_sw: 0.01968346027631759, bias: -0.38794727626419545}
      swing_ankle: {phi_a_sw: 0.036081995876048906, dphi_a_sw: 0.17723356267665738, bias: 0.03341144784858988}
      hip_adduction: {phi_a_st: 0.056319684924016705, dphi_a_st: 0.031122134938372403, phi_roll: 0.07325647536703757, phi_yaw: -0.07402220228324925, phi_add: 0.18810003536935996, dphi_roll: 0.3631406757567069, dphi_yaw: 0.08224808906138185, dphi_add: 0.025788174897930966, bias: 0.1332269037254174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9667929242800576, inter_leg: 1.0405928591075284, stance_knee: 1.0006590484490927, swing_knee: 1.087521804541299, stance_ankle: 0.9493791393801617, swing_ankle: 0.9063674241501756, hip_adduction: 1.0482113614461879}
    pd_gains:
      upper_body: {kp: 36.74063941226843, kd: 1.1658444818758926}
      inter_leg: {kp: 28.152759359248908, kd: 0.20862478588886232}
      stance_knee: {kp: 39.61017058355314, kd: 1.1088325159614645}
      swing_knee: {kp: 2.602833930487978, kd: 0.04514417171721835}
      stance_ankle: {kp: 34.33479148033403, kd: 0.3951279502589647}
      swing_ankle: {kp: 6.702862147778032, kd: 0.40566565239135577}
      hip_adduction: {kp: 15.568268386870292, kd: 1.1385769936125014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09682226530159303, phi_a_st: 0.0568523603430396, dphi_b: -0.17171985396103548, dphi_k_st: 0.17583344220808092, dphi_k_sw: 0.06855470345737243, dphi_a_st: 0.06571877825657257, bias: -0.28833272808804344}
      inter_leg: {phi_t_st: 0.19136941134213545, phi_il: -0.09395986581544442, phi_k_st: 0.031798669818700366, phi_k_sw: -0.12678405669977824, phi_a_st: 0.12393476958421001, dphi_il: -0.4341756777042168, bias: 0.822132991115171}
      stance_knee: {phi_k_st: -0.055712148420092304, dphi_k_st: -0.040496937207225525, bias: 0.07578219769362705}
      swing_knee: {phi_k_sw: 0.11856486874527898, dphi_k_sw: 0.04401011547702408, bias: -0.15262363601113824}
      stance_ankle: {phi_b: 0.0838534118657346, phi_k_st: -0.014159929060120176, phi_a_st: 0.15671730094021677, phi_a_sw: 0.14490325083273844, dphi_t_st: 0.055366188917852374, dphi_il: 0.0653824792240743, dphi_k_st: -0.0786067956866841, dphi_a_st: 0.04148623866684989, dphi_a_sw: 0.04324167738166577, bias: -0.40720253343132673}
      swing_ankle: {phi_a_sw: 0.04692930149607023, dphi_a_sw: 0.1353604398218017, bias: 0.05573690161918788}
      hip_adduction: {phi_a_st: 0.04800323345592944, dphi_a_st: 0.023720625291407293, phi_roll: 0.0851012128979651, phi_yaw: -0.07942764784382744, phi_add: 0.17977076407584167, dphi_roll: 0.34406335915835096, dphi_yaw: 0.08263442215949537, dphi_add: 0.015053758313192132, bias: 0.11895854983469491}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.953844079288313, inter_leg: 0.9881430111403525, stance_knee: 0.9864401839576845, swing_knee: 1.1087481590061974, stance_ankle: 0.9526585792625557, swing_ankle: 0.9168548626320158, hip_adduction: 1.0684602956421352}
    pd_gains:
      upper_body: {kp: 36.744441763265236, kd: 1.1276823322700966}
      inter_leg: {kp: 28.14878369059543, kd: 0.2619251594092203}
      stance_knee: {kp: 39.600032754246214, kd: 1.094434562114823}
      swing_knee: {kp: 2.5913634115342448, kd: 0.03075388552353156}
      stance_ankle: {kp: 34.333845626550776, kd: 0.43536021374811346}
      swing_ankle: {kp: 6.703538377267944, kd: 0.425767282089849}
      hip_adduction: {kp: 15.558511252962477, kd: 1.1699645704624324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11908278144159627, phi_a_st: 0.07412067541733218, dphi_b: -0.17720613485262843, dphi_k_st: 0.20062796378551548, dphi_k_sw: 0.05021937292986524, dphi_a_st: 0.053914739990834806, bias: -0.2860017711783194}
      inter_leg: {phi_t_st: 0.17596519113501574, phi_il: -0.08223959246056697, phi_k_st: 0.0798416025377804, phi_k_sw: -0.14453728574496477, phi_a_st: 0.12190279601109613, dphi_il: -0.39299701002029264, bias: 0.8009390501483916}
      stance_knee: {phi_k_st: -0.05769607704380628, dphi_k_st: -0.018968168674430214, bias: 0.06160381723478038}
      swing_knee: {phi_k_sw: 0.13203166696975335, dphi_k_sw: -0.016593096303746575, bias: -0.15110943399215332}
      stance_ankle: {phi_b: 0.09262637791856236, phi_k_st: -0.015420669462745899, phi_a_st: 0.17707547613150865, phi_a_sw: 0.12714827911891793, dphi_t_st: 0.029591324563282183, dphi_il: 0.0708191446200341, dphi_k_st: -0.11436273027684837, dphi_a_st: 0.021455859167526285, dphi_a_sw: 0.01814496321564219, bias: -0.3893324571248514}
      swing_ankle: {phi_a_sw: 0.04070188519022692, dphi_a_sw: 0.17830574245312106, bias: 0.0316016771109986}
      hip_adduction: {phi_a_st: 0.04096463912787339, dphi_a_st: 0.03255144485632235, phi_roll: 0.07177407461781202, phi_yaw: -0.0664504046061164, phi_add: 0.19618402112577957, dphi_roll: 0.3911221710524551, dphi_yaw: 0.08078233109851801, dphi_add: 0.01351061228035445, bias: 0.10934915888622174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.955045789553426, inter_leg: 0.9813273922671154, stance_knee: 1.023289852690363, swing_knee: 1.068941763375233, stance_ankle: 0.9535285996205403, swing_ankle: 0.9315709052360075, hip_adduction: 1.061710582381507}
    pd_gains:
      upper_body: {kp: 36.757450887064415, kd: 1.1445419534191401}
      inter_leg: {kp: 28.13853854711042, kd: 0.266992725610018}
      stance_knee: {kp: 39.59646619406191, kd: 1.0911763723548566}
      swing_knee: {kp: 2.5952059084045573, kd: 0.04109378106352642}
      stance_ankle: {kp: 34.322887415322704, kd: 0.40826789671232905}
      swing_ankle: {kp: 6.691306741897767, kd: 0.4176090302593732}
      hip_adduction: {kp: 15.56655306112916, kd: 1.1522287414774388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12066098722108273, phi_a_st: 0.055376813913540004, dphi_b: -0.19169159824398752, dphi_k_st: 0.20615280379756284, dphi_k_sw: 0.07046231400162072, dphi_a_st: 0.07361178396549312, bias: -0.2722887137944052}
      inter_leg: {phi_t_st: 0.1906327248008929, phi_il: -0.06269027381318713, phi_k_st: 0.06381475977694441, phi_k_sw: -0.12571742628770896, phi_a_st: 0.16591626132885523, dphi_il: -0.4302120453463113, bias: 0.8105064683641777}
      stance_knee: {phi_k_st: -0.03634431233513474, dphi_k_st: -0.038306992946005015, bias: 0.06634695058992432}
      swing_knee: {phi_k_sw: 0.1203652412915819, dphi_k_sw: 0.03030420620335704, bias: -0.17033940574006776}
      stance_ankle: {phi_b: 0.08960788122481649, phi_k_st: -0.016601154840232484, phi_a_st: 0.1851759063507323, phi_a_sw: 0.15064448850262796, dphi_t_st: 0.04042391344025791, dphi_il: 0.07332128185557125, dphi_k_st: -0.0972349878763311, dphi_a_st: 0.03787733966696783, dphi_a_sw: 0.01613193436603442, bias: -0.4093954320838572}
      swing_ankle: {phi_a_sw: 0.05102946221547995, dphi_a_sw: 0.13609468349166015, bias: 0.055242910546533894}
      hip_adduction: {phi_a_st: 0.06636509723516346, dphi_a_st: 0.03802431458312431, phi_roll: 0.08562211291661603, phi_yaw: -0.0734041257501713, phi_add: 0.18354681754658272, dphi_roll: 0.3514263578737742, dphi_yaw: 0.08617624090122626, dphi_add: 0.019297058972085942, bias: 0.14335953406083735}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9587356074392768, inter_leg: 1.0292106252354603, stance_knee: 1.0272117987908764, swing_knee: 1.0780927418503228, stance_ankle: 0.9468686649536204, swing_ankle: 0.9380993632677922, hip_adduction: 1.0345333653643458}
    pd_gains:
      upper_body: {kp: 36.760912089698905, kd: 1.1475291934948935}
      inter_leg: {kp: 28.139437272254224, kd: 0.25393666066963805}
      stance_knee: {kp: 39.59984206215071, kd: 1.089500519646776}
      swing_knee: {kp: 2.593886530153599, kd: 0.033951181717448986}
      stance_ankle: {kp: 34.33383548784839, kd: 0.3968929421255074}
      swing_ankle: {kp: 6.686188058354258, kd: 0.41397626046377073}
      hip_adduction: {kp: 15.568580557168076, kd: 1.1607858966631837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12835321644999206, phi_a_st: 0.053635194268541915, dphi_b: -0.15556173450565522, dphi_k_st: 0.14160741248175612, dphi_k_sw: 0.0646121204220651, dphi_a_st: 0.06535138189989846, bias: -0.2589700663554207}
      inter_leg: {phi_t_st: 0.1807466623715123, phi_il: -0.09088036100289518, phi_k_st: 0.07430474439725866, phi_k_sw: -0.13141989686976954, phi_a_st: 0.16620060284266527, dphi_il: -0.4004779308960748, bias: 0.8133864976314614}
      stance_knee: {phi_k_st: -0.0628739012490602, dphi_k_st: -0.039870549869813546, bias: 0.03442100261514348}
      swing_knee: {phi_k_sw: 0.11879191952194941, dphi_k_sw: 0.03974158201683368, bias: -0.18031230655943536}
      stance_ankle: {phi_b: 0.07394550969421497, phi_k_st: -0.023385671594454524, phi_a_st: 0.18287849809346185, phi_a_sw: 0.1545844901901942, dphi_t_st: 0.04400383059909425, dphi_il: 0.07809644974557439, dphi_k_st: -0.08276148352526737, dphi_a_st: 0.02047687904885455, dphi_a_sw: 0.024049739766864683, bias: -0.4127840144136885}
      swing_ankle: {phi_a_sw: 0.044144333468347126, dphi_a_sw: 0.19974721137300963, bias: 0.026114645005037993}
      hip_adduction: {phi_a_st: 0.06387566472257376, dphi_a_st: 0.03129174945163562, phi_roll: 0.09860795528862226, phi_yaw: -0.10745243498740832, phi_add: 0.1831639067865737, dphi_roll: 0.3428250340328166, dphi_yaw: 0.08079833504610956, dphi_add: 0.027334517009861538, bias: 0.14684869121025715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292593412119334, inter_leg: 1.021660229645431, stance_knee: 0.9859295686894909, swing_knee: 1.0862083589882945, stance_ankle: 1.003542013840819, swing_ankle: 0.9228709174697616, hip_adduction: 1.0338705789580342}
    pd_gains:
      upper_body: {kp: 36.75606002425887, kd: 1.1220436764540906}
      inter_leg: {kp: 28.164253828309494, kd: 0.25390789960723326}
      stance_knee: {kp: 39.61527478433252, kd: 1.0969097050863583}
      swing_knee: {kp: 2.6130689793872977, kd: 0.031091773599905236}
      stance_ankle: {kp: 34.32783216079785, kd: 0.4320177327445271}
      swing_ankle: {kp: 6.70485329883739, kd: 0.40911680539240686}
      hip_adduction: {kp: 15.568680520446698, kd: 1.1739150890527221}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13545943463449805, phi_a_st: 0.050228458519381146, dphi_b: -0.1908514856865363, dphi_k_st: 0.225297572014809, dphi_k_sw: 0.0793011213297244, dphi_a_st: 0.07729720537252147, bias: -0.24096832116815567}
      inter_leg: {phi_t_st: 0.19245616676530214, phi_il: -0.08251395195021229, phi_k_st: 0.043865798179559, phi_k_sw: -0.13105834721589577, phi_a_st: 0.12035850211590828, dphi_il: -0.4403693542302347, bias: 0.8196515241103269}
      stance_knee: {phi_k_st: -0.07668472813360533, dphi_k_st: -0.028006986994775572, bias: 0.07763778516596175}
      swing_knee: {phi_k_sw: 0.1264868108565365, dphi_k_sw: 0.044300789346905296, bias: -0.18226002214290168}
      stance_ankle: {phi_b: 0.09339330855929863, phi_k_st: -0.033425420611265154, phi_a_st: 0.17057543407702677, phi_a_sw: 0.12397405025388401, dphi_t_st: 0.022778180979811907, dphi_il: 0.06443341097715893, dphi_k_st: -0.11017419340587109, dphi_a_st: 0.05040866961281417, dphi_a_sw: 0.021547400062611247, bias: -0.38003862831592694}
      swing_ankle: {phi_a_sw: 0.07120586765687864, dphi_a_sw: 0.21797498756786118, bias: 0.013519836878256985}
      hip_adduction: {phi_a_st: 0.057384883606463696, dphi_a_st: 0.03197842468065765, phi_roll: 0.07605474107133972, phi_yaw: -0.08791535976432505, phi_add: 0.17692371171864568, dphi_roll: 0.3623687619769207, dphi_yaw: 0.0814096105224805, dphi_add: 0.01962536968058941, bias: 0.14720158613620954}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361980665574806, inter_leg: 0.993681833225852, stance_knee: 1.0300419460437964, swing_knee: 1.106596722706031, stance_ankle: 0.9699700529059256, swing_ankle: 0.9371160220522143, hip_adduction: 1.0239833165666132}
    pd_gains:
      upper_body: {kp: 36.74965458740892, kd: 1.129544544064965}
      inter_leg: {kp: 28.150190366421747, kd: 0.24635819218994603}
      stance_knee: {kp: 39.61461108253929, kd: 1.0801373965165069}
      swing_knee: {kp: 2.5852953364877815, kd: 0.04612299855060619}
      stance_ankle: {kp: 34.33396637113453, kd: 0.42976074987925983}
      swing_ankle: {kp: 6.707509897471138, kd: 0.4218139656031194}
      hip_adduction: {kp: 15.568690034762815, kd: 1.1735929500936533}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12417042967122548, phi_a_st: 0.07580880497767396, dphi_b: -0.18120205973219192, dphi_k_st: 0.19840332557621343, dphi_k_sw: 0.07574906582752769, dphi_a_st: 0.04125239074770018, bias: -0.2848029506197134}
      inter_leg: {phi_t_st: 0.1822168812832426, phi_il: -0.0730495949255696, phi_k_st: 0.043526072830416575, phi_k_sw: -0.13959942425355162, phi_a_st: 0.1237420068514175, dphi_il: -0.4013352045738279, bias: 0.7760439842642984}
      stance_knee: {phi_k_st: -0.07647251607365854, dphi_k_st: -0.023005790536200145, bias: 0.07298051854448433}
      swing_knee: {phi_k_sw: 0.13050042137652737, dphi_k_sw: -0.0122217547969426, bias: -0.2283513270091327}
      stance_ankle: {phi_b: 0.08427621754265197, phi_k_st: -0.009475562605044882, phi_a_st: 0.15994488935837647, phi_a_sw: 0.17204677729549497, dphi_t_st: 0.02192805297375381, dphi_il: 0.06624785915144249, dphi_k_st: -0.10417411439608434, dphi_a_st: 0.0442394867752402, dphi_a_sw: 0.021365869081965826, bias: -0.4009764771321634}
      swing_ankle: {phi_a_sw: 0.07641948636529625, dphi_a_sw: 0.14325904926359706, bias: 0.03626285465799201}
      hip_adduction: {phi_a_st: 0.04158433584996322, dphi_a_st: 0.008289550180715451, phi_roll: 0.07195894612871949, phi_yaw: -0.07990490176978247, phi_add: 0.2008098346160033, dphi_roll: 0.38881326975748015, dphi_yaw: 0.07559430809255395, dphi_add: 0.018416543374952764, bias: 0.12018831157613227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380127287231965, inter_leg: 1.0005304475836643, stance_knee: 1.0028641928455146, swing_knee: 1.0820514673668826, stance_ankle: 0.9455781226881415, swing_ankle: 0.9257911774464661, hip_adduction: 1.0311431071236332}
    pd_gains:
      upper_body: {kp: 36.73473927461955, kd: 1.154992161776703}
      inter_leg: {kp: 28.14204014650843, kd: 0.24100611597792412}
      stance_knee: {kp: 39.60443761256544, kd: 1.0805943654697676}
      swing_knee: {kp: 2.577088837223374, kd: 0.039332912750340954}
      stance_ankle: {kp: 34.333509829913865, kd: 0.4088084676611045}
      swing_ankle: {kp: 6.690381124090821, kd: 0.41922830644449927}
      hip_adduction: {kp: 15.547529127214046, kd: 1.1506615246326328}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12296512531287748, phi_a_st: 0.062997535393839, dphi_b: -0.1305461371695782, dphi_k_st: 0.22087293074641212, dphi_k_sw: 0.09863881205728565, dphi_a_st: 0.07165131248150244, bias: -0.28031915067693014}
      inter_leg: {phi_t_st: 0.17467979451543783, phi_il: -0.06465891342128004, phi_k_st: 0.049270530918499915, phi_k_sw: -0.11948992742696615, phi_a_st: 0.12796574493760732, dphi_il: -0.4162711661504057, bias: 0.771003859577776}
      stance_knee: {phi_k_st: -0.046091511366687724, dphi_k_st: -0.04247069991197352, bias: 0.0754877754407758}
      swing_knee: {phi_k_sw: 0.11169101697461287, dphi_k_sw: 0.020793463578170617, bias: -0.14805494445294892}
      stance_ankle: {phi_b: 0.07039827848686002, phi_k_st: -0.014682068977372374, phi_a_st: 0.160114053793073, phi_a_sw: 0.15148975286912483, dphi_t_st: 0.04588253138785129, dphi_il: 0.062078692170305386, dphi_k_st: -0.09520289665627438, dphi_a_st: 0.03254033997730209, dphi_a_sw: 0.03753418379277425, bias: -0.38644275804870504}
      swing_ankle: {phi_a_sw: 0.03250958890949408, dphi_a_sw: 0.14302961235679054, bias: 0.01622146669356846}
      hip_adduction: {phi_a_st: 0.04323921068582752, dphi_a_st: 0.046309490082536264, phi_roll: 0.09695106744951201, phi_yaw: -0.08624828426935875, phi_add: 0.20277327695515565, dphi_roll: 0.3439375176165613, dphi_yaw: 0.0757397272952828, dphi_add: 0.0061875158217038085, bias: 0.12442901319170512}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9291047160626675, inter_leg: 1.0184653032672855, stance_knee: 1.0263196759230329, swing_knee: 1.0605997838070031, stance_ankle: 1.0024666231134076, swing_ankle: 0.9291194419824265, hip_adduction: 1.0444712835043766}
    pd_gains:
      upper_body: {kp: 36.73896191305901, kd: 1.1478618677331902}
      inter_leg: {kp: 28.137313392401442, kd: 0.2448022062070779}
      stance_knee: {kp: 39.59367735576309, kd: 1.1101901720863059}
      swing_knee: {kp: 2.5960600579770055, kd: 0.04236829709161808}
      stance_ankle: {kp: 34.351153250159065, kd: 0.4181334880023934}
      swing_ankle: {kp: 6.711830318409424, kd: 0.42686008621187865}
      hip_adduction: {kp: 15.5689054530403, kd: 1.1736675552545945}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.133150003527607, phi_a_st: 0.058689880037352045, dphi_b: -0.16737000992884835, dphi_k_st: 0.14988593840702905, dphi_k_sw: 0.0665218934896484, dphi_a_st: 0.08079549052564097, bias: -0.2439075369585888}
      inter_leg: {phi_t_st: 0.20659281179449715, phi_il: -0.07019384591518212, phi_k_st: 0.043534724710226076, phi_k_sw: -0.1382325344764727, phi_a_st: 0.1277305108140687, dphi_il: -0.4067488248663962, bias: 0.8112081406740121}
      stance_knee: {phi_k_st: -0.06096498579345165, dphi_k_st: -0.05539489705734274, bias: 0.07456056608705057}
      swing_knee: {phi_k_sw: 0.13887725355206526, dphi_k_sw: 0.0009444303990027089, bias: -0.22802581108575773}
      stance_ankle: {phi_b: 0.09006413681444278, phi_k_st: -0.024894884436070453, phi_a_st: 0.16198951096858655, phi_a_sw: 0.17939105599182997, dphi_t_st: 0.01555598783235599, dphi_il: 0.07209063228233262, dphi_k_st: -0.10694342066775522, dphi_a_st: 0.04369842654294275, dphi_a_sw: 0.03397048393134981, bias: -0.4182791805187875}
      swing_ankle: {phi_a_sw: 0.07905543401785523, dphi_a_sw: 0.21284074967233127, bias: 0.008860871248650742}
      hip_adduction: {phi_a_st: 0.06477236930329328, dphi_a_st: 0.03856423924272271, phi_roll: 0.08810510905568639, phi_yaw: -0.1007814501466977, phi_add: 0.18535417677490068, dphi_roll: 0.3431443842162852, dphi_yaw: 0.06543558132163213, dphi_add: 0.061989598570179154, bias: 0.11643362186205278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561635174700375, inter_leg: 1.0406286825792883, stance_knee: 1.028782653455457, swing_knee: 1.0915153334200511, stance_ankle: 0.9919997422555613, swing_ankle: 0.9191891998615359, hip_adduction: 1.054467082609607}
    pd_gains:
      upper_body: {kp: 36.766737602965655, kd: 1.1536065295064186}
      inter_leg: {kp: 28.139272742927986, kd: 0.2588724533899651}
      stance_knee: {kp: 39.61932180607442, kd: 1.0900113447149578}
      swing_knee: {kp: 2.5844711482180296, kd: 0.06114102506573555}
      stance_ankle: {kp: 34.33424320476511, kd: 0.39834565477786055}
      swing_ankle: {kp: 6.698772779833775, kd: 0.40690225723727813}
      hip_adduction: {kp: 15.674903101462926, kd: 1.1549355655810167}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13431241853633732, phi_a_st: 0.052196024489468994, dphi_b: -0.1724689741176427, dphi_k_st: 0.1991418242512314, dphi_k_sw: 0.066324433954923, dphi_a_st: 0.06982923712626969, bias: -0.25270242255638187}
      inter_leg: {phi_t_st: 0.19176008337748274, phi_il: -0.09221409432688665, phi_k_st: 0.04278473141659973, phi_k_sw: -0.17741277122172258, phi_a_st: 0.1705097752269656, dphi_il: -0.41214511079453675, bias: 0.8156782154134388}
      stance_knee: {phi_k_st: -0.06472156419973331, dphi_k_st: -0.03586493504103228, bias: 0.047524520679982085}
      swing_knee: {phi_k_sw: 0.08140983012533941, dphi_k_sw: 0.006625831278191332, bias: -0.1734568899009496}
      stance_ankle: {phi_b: 0.07784554938925252, phi_k_st: -0.029964912558904114, phi_a_st: 0.17849960629010309, phi_a_sw: 0.15980495384178223, dphi_t_st: 0.035447505717135376, dphi_il: 0.0738110353501488, dphi_k_st: -0.09121300703298875, dphi_a_st: 0.020805655079775234, dphi_a_sw: 0.030000976886698057, bias: -0.39997735652316097}
      swing_ankle: {phi_a_sw: 0.010779257797787848, dphi_a_sw: 0.14160454111117873, bias: 0.04800585545400756}
      hip_adduction: {phi_a_st: 0.023944414856047487, dphi_a_st: 0.04236506171972024, phi_roll: 0.10043467472356284, phi_yaw: -0.09593549926073683, phi_add: 0.19297136539434842, dphi_roll: 0.38317077614989004, dphi_yaw: 0.08809653318014303, dphi_add: 0.02459154509260124, bias: 0.10369741554880323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9545691096581965, inter_leg: 0.9815703131716631, stance_knee: 0.9832258714882824, swing_knee: 1.0824571763078668, stance_ankle: 0.9636395093492677, swing_ankle: 0.9298892612027878, hip_adduction: 1.0532248142196838}
    pd_gains:
      upper_body: {kp: 36.75469999368824, kd: 1.1470951666496878}
      inter_leg: {kp: 28.14270302343559, kd: 0.2383357693862398}
      stance_knee: {kp: 39.597555635291044, kd: 1.096174494961208}
      swing_knee: {kp: 2.6082950796755973, kd: 0.039663272770626964}
      stance_ankle: {kp: 34.330623989783355, kd: 0.40768697869605114}
      swing_ankle: {kp: 6.697138100631612, kd: 0.42311868530125873}
      hip_adduction: {kp: 15.51945009945474, kd: 1.1757785542494492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11183444532996516, phi_a_st: 0.05323795539616102, dphi_b: -0.1640781624714556, dphi_k_st: 0.20514200099822602, dphi_k_sw: 0.07078004273549603, dphi_a_st: 0.08169925863786168, bias: -0.2789378807447593}
      inter_leg: {phi_t_st: 0.18695603804700653, phi_il: -0.09353639172183591, phi_k_st: 0.06089956083329876, phi_k_sw: -0.13254841207755835, phi_a_st: 0.11597075929315727, dphi_il: -0.42766469639790805, bias: 0.7885037081137968}
      stance_knee: {phi_k_st: -0.031233795923904146, dphi_k_st: -0.027455931161736023, bias: 0.0641085804308773}
      swing_knee: {phi_k_sw: 0.10558780122042682, dphi_k_sw: 0.02690273252950333, bias: -0.2172468042578943}
      stance_ankle: {phi_b: 0.08307594471703351, phi_k_st: -0.026128036542579808, phi_a_st: 0.16951858703247802, phi_a_sw: 0.1444194850928168, dphi_t_st: 0.03565928491298772, dphi_il: 0.10201324893613116, dphi_k_st: -0.11142631739734062, dphi_a_st: 0.03379389218510794, dphi_a_sw: 0.017147440794646383, bias: -0.39043764503825973}
      swing_ankle: {phi_a_sw: 0.046340455547651385, dphi_a_sw: 0.1368272425502568, bias: 0.010368321789058166}
      hip_adduction: {phi_a_st: 0.058800384292790144, dphi_a_st: 0.03975200562834314, phi_roll: 0.08223343396121939, phi_yaw: -0.09062279202534308, phi_add: 0.19407179998956967, dphi_roll: 0.3550729142186222, dphi_yaw: 0.0972429890307666, dphi_add: 0.023342752529073068, bias: 0.13839776640179347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9605666897822198, inter_leg: 1.0204512967900072, stance_knee: 1.014552756393214, swing_knee: 1.0764782038106109, stance_ankle: 0.9681285973090851, swing_ankle: 0.9338395695366961, hip_adduction: 1.023504400161546}
    pd_gains:
      upper_body: {kp: 36.744500182544996, kd: 1.1542510105848942}
      inter_leg: {kp: 28.140784041441, kd: 0.2294812919821627}
      stance_knee: {kp: 39.608457117951964, kd: 1.0663904832439413}
      swing_knee: {kp: 2.5543612234698636, kd: 0.03075006748887672}
      stance_ankle: {kp: 34.333730674780575, kd: 0.40447716374460146}
      swing_ankle: {kp: 6.702562856564175, kd: 0.4183549449966025}
      hip_adduction: {kp: 15.665997562801634, kd: 1.165097840005821}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1228393018218301, phi_a_st: 0.07198375991405782, dphi_b: -0.1694664473781053, dphi_k_st: 0.13759884452097024, dphi_k_sw: 0.07960882984303139, dphi_a_st: 0.06059002589443396, bias: -0.2912478578542058}
      inter_leg: {phi_t_st: 0.18567618967516852, phi_il: -0.09286133647619059, phi_k_st: 0.07157771346216316, phi_k_sw: -0.15656881992323582, phi_a_st: 0.16389746785897127, dphi_il: -0.41059616889746364, bias: 0.7889120075983671}
      stance_knee: {phi_k_st: -0.06758451344025246, dphi_k_st: -0.0487064365095025, bias: 0.06465424718708343}
      swing_knee: {phi_k_sw: 0.1190521909927936, dphi_k_sw: 0.0308904917544335, bias: -0.16509136218368825}
      stance_ankle: {phi_b: 0.08296414116708671, phi_k_st: -0.020466721074102096, phi_a_st: 0.16787549999772322, phi_a_sw: 0.1601675732540902, dphi_t_st: 0.024957904218446434, dphi_il: 0.06526811005451262, dphi_k_st: -0.09893024462032887, dphi_a_st: 0.024820452588272875, dphi_a_sw: 0.02405171055319808, bias: -0.38135024995261213}
      swing_ankle: {phi_a_sw: 0.07800090950645691, dphi_a_sw: 0.1462992070840391, bias: 0.02696116055084868}
      hip_adduction: {phi_a_st: 0.03984150653214066, dphi_a_st: -0.02086002265714991, phi_roll: 0.07167724123765441, phi_yaw: -0.04589929644452887, phi_add: 0.19405391950030762, dphi_roll: 0.37860550170834867, dphi_yaw: 0.10065140596354749, dphi_add: 0.020042402249115545, bias: 0.12122139044733926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9659275663612009, inter_leg: 1.036460963590835, stance_knee: 1.0132278992334898, swing_knee: 1.0827112370228988, stance_ankle: 0.9875993942693574, swing_ankle: 0.9346229396162141, hip_adduction: 1.0335484588123809}
    pd_gains:
      upper_body: {kp: 36.75466505915732, kd: 1.165397360550223}
      inter_leg: {kp: 28.143239097174053, kd: 0.2643589437701914}
      stance_knee: {kp: 39.60453321743538, kd: 1.1058907493627392}
      swing_knee: {kp: 2.6013240181590898, kd: 0.05720080235416978}
      stance_ankle: {kp: 34.32749858939461, kd: 0.40704073223397375}
      swing_ankle: {kp: 6.7043051492681975, kd: 0.4173252539945459}
      hip_adduction: {kp: 15.673818294898496, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10216516104978192, phi_a_st: 0.050821670677966516, dphi_b: -0.17398891411710496, dphi_k_st: 0.14187944494374718, dphi_k_sw: 0.06497440331259768, dphi_a_st: 0.06599606071486726, bias: -0.28421419780016066}
      inter_leg: {phi_t_st: 0.1788610022211078, phi_il: -0.07722056535203384, phi_k_st: 0.04902259765650106, phi_k_sw: -0.12545149603650738, phi_a_st: 0.12978293037170544, dphi_il: -0.3959965323060174, bias: 0.7534411024673349}
      stance_knee: {phi_k_st: -0.049128899230391335, dphi_k_st: -0.041986165579622745, bias: 0.07220015263096871}
      swing_knee: {phi_k_sw: 0.1395978931418295, dphi_k_sw: 0.02000297400217106, bias: -0.1448604278380914}
      stance_ankle: {phi_b: 0.08638241552513796, phi_k_st: -0.01800752693340542, phi_a_st: 0.17856347914282616, phi_a_sw: 0.14995826641738974, dphi_t_st: 0.05260658989969214, dphi_il: 0.07606114724906726, dphi_k_st: -0.09545828529050433, dphi_a_st: 0.02984503654480846, dphi_a_sw: 0.03440902617930155, bias: -0.4017297704900282}
      swing_ankle: {phi_a_sw: 0.02538239651393178, dphi_a_sw: 0.13192219471724703, bias: 0.01689559130444335}
      hip_adduction: {phi_a_st: 0.04746306989704707, dphi_a_st: 0.006153022824568833, phi_roll: 0.09588243521723566, phi_yaw: -0.09473860194206254, phi_add: 0.1752981190511073, dphi_roll: 0.34328619079760453, dphi_yaw: 0.07913945785000523, dphi_add: 0.008178151775058838, bias: 0.1231049289651104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500028958113135, inter_leg: 0.9812165459864559, stance_knee: 1.0267436576488866, swing_knee: 1.0950479649503264, stance_ankle: 0.9322318478578954, swing_ankle: 0.9365434131301301, hip_adduction: 1.0369128233166112}
    pd_gains:
      upper_body: {kp: 36.75187688988854, kd: 1.1480487183711954}
      inter_leg: {kp: 28.153918590733625, kd: 0.2697743114383666}
      stance_knee: {kp: 39.59062469334068, kd: 1.0825304542739336}
      swing_knee: {kp: 2.5861844036710866, kd: 0.035172142826897}
      stance_ankle: {kp: 34.328798912977426, kd: 0.42911921576471934}
      swing_ankle: {kp: 6.695355843632191, kd: 0.41635013116195335}
      hip_adduction: {kp: 15.574164000475765, kd: 1.1663703153041494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1203540332230256, phi_a_st: 0.04392126001393551, dphi_b: -0.1872232856136947, dphi_k_st: 0.21172703738152301, dphi_k_sw: 0.07127852825613926, dphi_a_st: 0.060809252091423335, bias: -0.27684346517716674}
      inter_leg: {phi_t_st: 0.18756599277278307, phi_il: -0.09009033790276566, phi_k_st: 0.06879002176381928, phi_k_sw: -0.1302329740913352, phi_a_st: 0.15720449428583666, dphi_il: -0.40216079624170015, bias: 0.8034681184004411}
      stance_knee: {phi_k_st: -0.07981445256939632, dphi_k_st: -0.05306538792852135, bias: 0.06128804659768552}
      swing_knee: {phi_k_sw: 0.12537342589735964, dphi_k_sw: 0.03759610051133473, bias: -0.1699838505746845}
      stance_ankle: {phi_b: 0.09174562666341923, phi_k_st: -0.027531617603601257, phi_a_st: 0.16465163841725133, phi_a_sw: 0.14186657860893442, dphi_t_st: 0.03645304989922684, dphi_il: 0.08783363380777151, dphi_k_st: -0.06969605210597628, dphi_a_st: 0.02849873329221583, dphi_a_sw: 0.008322398056793238, bias: -0.41300342440936405}
      swing_ankle: {phi_a_sw: 0.051035295398530155, dphi_a_sw: 0.20764740129061468, bias: 0.024028622130601977}
      hip_adduction: {phi_a_st: 0.04871335666362166, dphi_a_st: 0.018945875093357708, phi_roll: 0.08925729574514311, phi_yaw: -0.07732537714371499, phi_add: 0.18625038169287242, dphi_roll: 0.364846388978475, dphi_yaw: 0.08036207584908059, dphi_add: 0.01981641672165991, bias: 0.1555116409872423}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518423284632502, inter_leg: 1.0371981517894804, stance_knee: 1.0137434640191174, swing_knee: 1.0841119001850479, stance_ankle: 0.9502655370372085, swing_ankle: 0.9431934223348482, hip_adduction: 1.0332256830839075}
    pd_gains:
      upper_body: {kp: 36.75736281981136, kd: 1.182543232275925}
      inter_leg: {kp: 28.126925347341093, kd: 0.2594955426142071}
      stance_knee: {kp: 39.63106803256818, kd: 1.0879472689721952}
      swing_knee: {kp: 2.5839987066832917, kd: 0.057394920618909114}
      stance_ankle: {kp: 34.28971319995411, kd: 0.4260300149061616}
      swing_ankle: {kp: 6.640396220948573, kd: 0.43528608885385883}
      hip_adduction: {kp: 15.6644198890944, kd: 1.1945239715116946}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12625321705951578, phi_a_st: 0.05277928430263283, dphi_b: -0.1845398120990035, dphi_k_st: 0.19761728585476496, dphi_k_sw: 0.10504900787444826, dphi_a_st: 0.05907443607284041, bias: -0.267560460632365}
      inter_leg: {phi_t_st: 0.1963131642797126, phi_il: -0.07248643755823676, phi_k_st: 0.060239269169754785, phi_k_sw: -0.17919591431521475, phi_a_st: 0.10299602822500581, dphi_il: -0.4221673974734711, bias: 0.8070581808124024}
      stance_knee: {phi_k_st: -0.06166008890116013, dphi_k_st: -0.03346736618841977, bias: 0.0639410320923102}
      swing_knee: {phi_k_sw: 0.14424713754828963, dphi_k_sw: 0.062129387416331845, bias: -0.16622633270425677}
      stance_ankle: {phi_b: 0.08706714416552291, phi_k_st: -0.013272825075562317, phi_a_st: 0.17793761714380124, phi_a_sw: 0.16165853987579754, dphi_t_st: 0.03165767380458903, dphi_il: 0.058767733178878345, dphi_k_st: -0.10251757147966936, dphi_a_st: 0.051566764110030715, dphi_a_sw: 0.030064202686082026, bias: -0.4161842998955062}
      swing_ankle: {phi_a_sw: 0.04432833677066567, dphi_a_sw: 0.17067951138394472, bias: 0.02266688120427101}
      hip_adduction: {phi_a_st: 0.06339792179197781, dphi_a_st: -0.024013849449588082, phi_roll: 0.06134681731377464, phi_yaw: -0.09787076396090746, phi_add: 0.19672618717930843, dphi_roll: 0.3352776761047486, dphi_yaw: 0.0753382559049837, dphi_add: 0.02884678865353294, bias: 0.13030178517836427}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9555685522426757, inter_leg: 0.9829831488662458, stance_knee: 0.9761139593209363, swing_knee: 1.099656871999783, stance_ankle: 0.9435979136169232, swing_ankle: 0.9221732732446943, hip_adduction: 1.046458608919076}
    pd_gains:
      upper_body: {kp: 36.74474666002757, kd: 1.158345650185334}
      inter_leg: {kp: 28.15434222701433, kd: 0.2717391277168352}
      stance_knee: {kp: 39.61177463606199, kd: 1.086766148773961}
      swing_knee: {kp: 2.5858324329440885, kd: 0.03946836467039695}
      stance_ankle: {kp: 34.32911925883637, kd: 0.43290195431328876}
      swing_ankle: {kp: 6.711677596956246, kd: 0.4025093133268121}
      hip_adduction: {kp: 15.567348327309244, kd: 1.1746650536785628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1332667377353998, phi_a_st: 0.051296505314742315, dphi_b: -0.18955931744657983, dphi_k_st: 0.21356088063359727, dphi_k_sw: 0.06236224675512966, dphi_a_st: 0.06503283580017909, bias: -0.2725790643128982}
      inter_leg: {phi_t_st: 0.1900210187665723, phi_il: -0.06303428958238358, phi_k_st: 0.030276430446203467, phi_k_sw: -0.15679342841662347, phi_a_st: 0.12820166668123065, dphi_il: -0.4359329887571652, bias: 0.8027568801288003}
      stance_knee: {phi_k_st: -0.0797982812246002, dphi_k_st: -0.03281572404689289, bias: 0.06682597009827172}
      swing_knee: {phi_k_sw: 0.12049064899946878, dphi_k_sw: 0.037150342101833364, bias: -0.16681025886984877}
      stance_ankle: {phi_b: 0.09451685124864027, phi_k_st: -0.02933703104486219, phi_a_st: 0.17653595881492895, phi_a_sw: 0.14753045847551546, dphi_t_st: 0.038507511021794325, dphi_il: 0.08813286796107157, dphi_k_st: -0.0972762849550708, dphi_a_st: 0.026556859817874617, dphi_a_sw: 0.014499459932266784, bias: -0.3882163648698442}
      swing_ankle: {phi_a_sw: 0.060680016337702515, dphi_a_sw: 0.17565691529054886, bias: 0.0234187158414507}
      hip_adduction: {phi_a_st: 0.06059812574655154, dphi_a_st: 0.022782021495977692, phi_roll: 0.08840385856271214, phi_yaw: -0.06701152952920664, phi_add: 0.1929361642232133, dphi_roll: 0.3658237656432237, dphi_yaw: 0.07717739503965494, dphi_add: 0.022593021261040954, bias: 0.15194161018872152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9407461616929158, inter_leg: 0.9842179817527432, stance_knee: 1.0258828356926575, swing_knee: 1.0966939603682762, stance_ankle: 0.9857269007152833, swing_ankle: 0.877522084819163, hip_adduction: 1.0318232825345055}
    pd_gains:
      upper_body: {kp: 36.73849047070551, kd: 1.1634857129992155}
      inter_leg: {kp: 28.14433358972481, kd: 0.21214697021973528}
      stance_knee: {kp: 39.60173223683049, kd: 1.0979746060714606}
      swing_knee: {kp: 2.623277067685986, kd: 0.05351420982093257}
      stance_ankle: {kp: 34.32777547491084, kd: 0.40859692390666247}
      swing_ankle: {kp: 6.715281473073797, kd: 0.4234437346085903}
      hip_adduction: {kp: 15.522051267566162, kd: 1.152207575359558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11695225992059903, phi_a_st: 0.06903085127084287, dphi_b: -0.18795444689498214, dphi_k_st: 0.204046637087503, dphi_k_sw: 0.06380664054390185, dphi_a_st: 0.08070819233463489, bias: -0.28194176920598274}
      inter_leg: {phi_t_st: 0.19073834505253448, phi_il: -0.09183501445200787, phi_k_st: 0.0562387753872883, phi_k_sw: -0.13339374952672275, phi_a_st: 0.13029743876189284, dphi_il: -0.41167016505520077, bias: 0.7649520435537842}
      stance_knee: {phi_k_st: -0.069509853003489, dphi_k_st: -0.04198793459409275, bias: 0.06920896037383928}
      swing_knee: {phi_k_sw: 0.10845684342956133, dphi_k_sw: 0.025304950773615803, bias: -0.1503537597865517}
      stance_ankle: {phi_b: 0.08671625465332705, phi_k_st: -0.020345855895228814, phi_a_st: 0.13308494568384285, phi_a_sw: 0.14763490107523103, dphi_t_st: 0.04062809388599085, dphi_il: 0.11072041671721213, dphi_k_st: -0.09942518758463358, dphi_a_st: 0.03174165155089539, dphi_a_sw: 0.03318994342837514, bias: -0.39657008080798895}
      swing_ankle: {phi_a_sw: 0.04892910922671037, dphi_a_sw: 0.18723048016923344, bias: 0.05969966967887879}
      hip_adduction: {phi_a_st: 0.042606184430039794, dphi_a_st: 0.005365556061746956, phi_roll: 0.08069505662591282, phi_yaw: -0.07673724896945881, phi_add: 0.1965610051280417, dphi_roll: 0.3703084682894945, dphi_yaw: 0.05911526108403587, dphi_add: 0.022761936348468827, bias: 0.13183448853142718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9392549954976744, inter_leg: 1.0443719720064444, stance_knee: 1.0089698961147178, swing_knee: 1.0834788331146867, stance_ankle: 0.9531329007436968, swing_ankle: 0.9254502815700275, hip_adduction: 1.0283234721389731}
    pd_gains:
      upper_body: {kp: 36.73618551462518, kd: 1.1595341569191226}
      inter_leg: {kp: 28.13869681074505, kd: 0.2568937769065242}
      stance_knee: {kp: 39.63552621079676, kd: 1.0818276240704574}
      swing_knee: {kp: 2.5595316340416345, kd: 0.041643142080968185}
      stance_ankle: {kp: 34.33039233866713, kd: 0.4067103418305961}
      swing_ankle: {kp: 6.708574798557352, kd: 0.4146018524993446}
      hip_adduction: {kp: 15.561074887704342, kd: 1.154485115355902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11412385483788068, phi_a_st: 0.061522162490585716, dphi_b: -0.18774357004937642, dphi_k_st: 0.16625487279591106, dphi_k_sw: 0.08520314499429142, dphi_a_st: 0.056936260406188655, bias: -0.2468766047624388}
      inter_leg: {phi_t_st: 0.17496650248260384, phi_il: -0.09024751616778147, phi_k_st: 0.05056254119633807, phi_k_sw: -0.11866006886307573, phi_a_st: 0.12193492346660573, dphi_il: -0.41676242974730754, bias: 0.8091401620514788}
      stance_knee: {phi_k_st: -0.0589879979364469, dphi_k_st: -0.03573915950153996, bias: 0.06238592656199343}
      swing_knee: {phi_k_sw: 0.11039963814272419, dphi_k_sw: -0.006154719276004141, bias: -0.1413545137632101}
      stance_ankle: {phi_b: 0.07364905923241044, phi_k_st: -0.018686651474519943, phi_a_st: 0.15239094185766372, phi_a_sw: 0.15686643874217618, dphi_t_st: 0.03725079173874543, dphi_il: 0.06332878764205846, dphi_k_st: -0.11416364751833853, dphi_a_st: 0.024985264088427148, dphi_a_sw: 0.02470948392597077, bias: -0.3857677642362502}
      swing_ankle: {phi_a_sw: 0.06141593425793049, dphi_a_sw: 0.1900241834601864, bias: 0.048051497281959774}
      hip_adduction: {phi_a_st: 0.05588193873051464, dphi_a_st: 0.005490321031506401, phi_roll: 0.10466341320781036, phi_yaw: -0.11196640740513342, phi_add: 0.19758816757340206, dphi_roll: 0.3548373418380721, dphi_yaw: 0.08540676439839931, dphi_add: 0.012011261214053295, bias: 0.1351534380157265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457421467479392, inter_leg: 1.0077013704450712, stance_knee: 1.0037500677081874, swing_knee: 1.0952279592747192, stance_ankle: 0.9388245852895278, swing_ankle: 0.9385766668886948, hip_adduction: 1.0258275154634668}
    pd_gains:
      upper_body: {kp: 36.732328367091526, kd: 1.1321907081743303}
      inter_leg: {kp: 28.135581688914193, kd: 0.2525474522097837}
      stance_knee: {kp: 39.616343585086504, kd: 1.0774612670367631}
      swing_knee: {kp: 2.587489234014085, kd: 0.03125861574298329}
      stance_ankle: {kp: 34.323318431752725, kd: 0.4112539438266449}
      swing_ankle: {kp: 6.712176638579403, kd: 0.4348116837082499}
      hip_adduction: {kp: 15.56585514281525, kd: 1.1838035705612933}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1252577506120971, phi_a_st: 0.05791052707283635, dphi_b: -0.1856980702278693, dphi_k_st: 0.20683311361469267, dphi_k_sw: 0.06762598409486528, dphi_a_st: 0.07806562504589604, bias: -0.28267299468216744}
      inter_leg: {phi_t_st: 0.17357542807644463, phi_il: -0.08040338151817308, phi_k_st: 0.04673895428627199, phi_k_sw: -0.11684174260135599, phi_a_st: 0.13284724434229492, dphi_il: -0.44684901144353567, bias: 0.8124380652161647}
      stance_knee: {phi_k_st: -0.052980157550445266, dphi_k_st: -0.0463070045084574, bias: 0.07022292192636043}
      swing_knee: {phi_k_sw: 0.11623758540139804, dphi_k_sw: 0.025527556883101894, bias: -0.23409526174565495}
      stance_ankle: {phi_b: 0.08679806672150195, phi_k_st: -0.015162158522192666, phi_a_st: 0.16848668917453086, phi_a_sw: 0.1663073207613763, dphi_t_st: 0.04406837431657061, dphi_il: 0.07389828412124545, dphi_k_st: -0.09810878973684392, dphi_a_st: 0.04137493840525285, dphi_a_sw: 0.029334051455050802, bias: -0.38110813881443456}
      swing_ankle: {phi_a_sw: 0.03614035751101313, dphi_a_sw: 0.2116121816778094, bias: 0.04379495077745735}
      hip_adduction: {phi_a_st: 0.051417713516572566, dphi_a_st: 0.002674767298657503, phi_roll: 0.0792991123075271, phi_yaw: -0.07392385894304915, phi_add: 0.17437687690380954, dphi_roll: 0.3467002335604367, dphi_yaw: 0.0708555775412345, dphi_add: 0.0310354746731134, bias: 0.13427735676956012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957598979907036, inter_leg: 1.046091552007325, stance_knee: 1.01134080094195, swing_knee: 1.0848639178949966, stance_ankle: 0.9551412136382229, swing_ankle: 0.9254245970089843, hip_adduction: 1.0412200256122586}
    pd_gains:
      upper_body: {kp: 36.765378543291604, kd: 1.1474002522874454}
      inter_leg: {kp: 28.140195998865767, kd: 0.21779836891073248}
      stance_knee: {kp: 39.622478304114225, kd: 1.0805549792232299}
      swing_knee: {kp: 2.586013762690941, kd: 0.03382328962197408}
      stance_ankle: {kp: 34.327094000619795, kd: 0.4012473854804355}
      swing_ankle: {kp: 6.709985992822123, kd: 0.4212833164327206}
      hip_adduction: {kp: 15.563432513193877, kd: 1.1848176755906141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1171185606997849, phi_a_st: 0.05324114147510477, dphi_b: -0.16437789712102022, dphi_k_st: 0.1674860885149423, dphi_k_sw: 0.06636521613750405, dphi_a_st: 0.06479953212326162, bias: -0.2577843902210006}
      inter_leg: {phi_t_st: 0.1978869383389257, phi_il: -0.08068963054562528, phi_k_st: 0.05937624771338193, phi_k_sw: -0.16430722951277696, phi_a_st: 0.17033613826169716, dphi_il: -0.39626366792689366, bias: 0.8082966172525815}
      stance_knee: {phi_k_st: -0.05983480482713337, dphi_k_st: -0.036580439366201783, bias: 0.0621703352610252}
      swing_knee: {phi_k_sw: 0.1275519781524449, dphi_k_sw: -0.016850462328941225, bias: -0.1432344666780751}
      stance_ankle: {phi_b: 0.06644650192765456, phi_k_st: -0.011737391889832527, phi_a_st: 0.17969089549502631, phi_a_sw: 0.139275923786353, dphi_t_st: 0.04053246265551814, dphi_il: 0.05999787552728654, dphi_k_st: -0.09176148835161073, dphi_a_st: 0.044001113647997865, dphi_a_sw: 0.03055886691164931, bias: -0.3988665669215904}
      swing_ankle: {phi_a_sw: 0.040970115599977666, dphi_a_sw: 0.20478700939956201, bias: 0.0295255099085734}
      hip_adduction: {phi_a_st: 0.038784961483011735, dphi_a_st: -0.014218516234172649, phi_roll: 0.07256736663387324, phi_yaw: -0.10465996146998621, phi_add: 0.18764217140897335, dphi_roll: 0.3421770459947119, dphi_yaw: 0.1042597821434198, dphi_add: 0.036369292440805036, bias: 0.14903173216221752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9383342504254296, inter_leg: 1.0362533104811433, stance_knee: 1.0121106186111222, swing_knee: 1.0929372017834909, stance_ankle: 0.9458439727361865, swing_ankle: 0.9459426138635935, hip_adduction: 1.0307892653657313}
    pd_gains:
      upper_body: {kp: 36.744095052045, kd: 1.138929956700953}
      inter_leg: {kp: 28.129783870288904, kd: 0.24194472588776705}
      stance_knee: {kp: 39.62483661555546, kd: 1.1008734550347343}
      swing_knee: {kp: 2.5946734122743633, kd: 0.044834948812105965}
      stance_ankle: {kp: 34.29321766491676, kd: 0.4107879341302111}
      swing_ankle: {kp: 6.644727990018581, kd: 0.4204073475364873}
      hip_adduction: {kp: 15.656513918881243, kd: 1.1892221929834996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11281151163574962, phi_a_st: 0.0535233091489907, dphi_b: -0.18501597731219246, dphi_k_st: 0.21959084307148335, dphi_k_sw: 0.07211098703015077, dphi_a_st: 0.05601250536237, bias: -0.22763911295101819}
      inter_leg: {phi_t_st: 0.2067771341192511, phi_il: -0.08514319446566143, phi_k_st: 0.037797633748089914, phi_k_sw: -0.17856368978105702, phi_a_st: 0.1151749438516567, dphi_il: -0.4292608994360691, bias: 0.8008028081829809}
      stance_knee: {phi_k_st: -0.046705036466227166, dphi_k_st: -0.026554470928524924, bias: 0.07211750025123274}
      swing_knee: {phi_k_sw: 0.14780966636251971, dphi_k_sw: 0.05974081337821187, bias: -0.14893692700992517}
      stance_ankle: {phi_b: 0.07345115752521154, phi_k_st: -0.011610790269781722, phi_a_st: 0.1733436461020003, phi_a_sw: 0.15957174645247146, dphi_t_st: 0.03483671106288718, dphi_il: 0.058153436306785815, dphi_k_st: -0.1053464034746895, dphi_a_st: 0.05723703651548513, dphi_a_sw: 0.020706767809898143, bias: -0.42939905313507426}
      swing_ankle: {phi_a_sw: 0.030486420459354693, dphi_a_sw: 0.17886778530461225, bias: -0.011682444364600244}
      hip_adduction: {phi_a_st: 0.068240841747093, dphi_a_st: -0.020107218469942574, phi_roll: 0.0650749425397792, phi_yaw: -0.09295728131307864, phi_add: 0.17655587627222682, dphi_roll: 0.3544058908749915, dphi_yaw: 0.07930628601139031, dphi_add: 0.012850677770170887, bias: 0.13469613206446474}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465378647140044, inter_leg: 0.9786868348806643, stance_knee: 0.9853165772751646, swing_knee: 1.0800536345439942, stance_ankle: 0.9493298501389852, swing_ankle: 0.9109759568680404, hip_adduction: 1.055184851689577}
    pd_gains:
      upper_body: {kp: 36.74499065212098, kd: 1.1463619226114083}
      inter_leg: {kp: 28.15165400611833, kd: 0.2750315246541584}
      stance_knee: {kp: 39.61149533718116, kd: 1.0948073466589503}
      swing_knee: {kp: 2.585242048439907, kd: 0.04245430139062706}
      stance_ankle: {kp: 34.31946338735924, kd: 0.43576044495769933}
      swing_ankle: {kp: 6.704519718574249, kd: 0.40809873529475005}
      hip_adduction: {kp: 15.559826327375085, kd: 1.1780776771999497}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13480194933752168, phi_a_st: 0.05459228664349845, dphi_b: -0.19305500355673577, dphi_k_st: 0.20288556293403548, dphi_k_sw: 0.06653790705233475, dphi_a_st: 0.07217414773701086, bias: -0.2714918332812975}
      inter_leg: {phi_t_st: 0.19355826588836866, phi_il: -0.06302130767460523, phi_k_st: 0.035127605081034546, phi_k_sw: -0.16427575169979153, phi_a_st: 0.11497927161433259, dphi_il: -0.4431192616799907, bias: 0.78210529383764}
      stance_knee: {phi_k_st: -0.0831267870127396, dphi_k_st: -0.028693448045182923, bias: 0.06217187501010819}
      swing_knee: {phi_k_sw: 0.13864959993092646, dphi_k_sw: 0.03819405719569547, bias: -0.18081124186852912}
      stance_ankle: {phi_b: 0.09151183973337915, phi_k_st: -0.03216096751195467, phi_a_st: 0.17129051411901572, phi_a_sw: 0.15306600541025, dphi_t_st: 0.03313012126755253, dphi_il: 0.08295549553725422, dphi_k_st: -0.09643135241158231, dphi_a_st: 0.022896683349916146, dphi_a_sw: 0.01777534427222496, bias: -0.382428955297373}
      swing_ankle: {phi_a_sw: 0.0691710792714061, dphi_a_sw: 0.18010070487132518, bias: 0.043306134207219286}
      hip_adduction: {phi_a_st: 0.04536917224937558, dphi_a_st: 0.04829692197758255, phi_roll: 0.07354620081133756, phi_yaw: -0.06220684789014109, phi_add: 0.17839300579419498, dphi_roll: 0.37056759208947526, dphi_yaw: 0.07895616036765767, dphi_add: 0.018269711795488107, bias: 0.15209097462937227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442560516298646, inter_leg: 0.986995098982591, stance_knee: 0.9778660756666493, swing_knee: 1.0843953319269988, stance_ankle: 0.9478634723133442, swing_ankle: 0.916289523650115, hip_adduction: 1.03770597461441}
    pd_gains:
      upper_body: {kp: 36.75237231112549, kd: 1.1505417004488097}
      inter_leg: {kp: 28.15001880987607, kd: 0.25416331356756866}
      stance_knee: {kp: 39.6128683204017, kd: 1.0949097495642008}
      swing_knee: {kp: 2.576484220202671, kd: 0.0245106227161579}
      stance_ankle: {kp: 34.31748162260445, kd: 0.43142452730705205}
      swing_ankle: {kp: 6.713419003076408, kd: 0.4109757306526297}
      hip_adduction: {kp: 15.556651405960546, kd: 1.1673645927482919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11427302633214548, phi_a_st: 0.05359383876212597, dphi_b: -0.1875102382820304, dphi_k_st: 0.20933887808632676, dphi_k_sw: 0.059558542322710455, dphi_a_st: 0.07945661045457492, bias: -0.2791213330181158}
      inter_leg: {phi_t_st: 0.1783412068773111, phi_il: -0.05510647192048621, phi_k_st: 0.027413547535400398, phi_k_sw: -0.14623368274183085, phi_a_st: 0.1286928224030447, dphi_il: -0.44615482646810434, bias: 0.8010920125181593}
      stance_knee: {phi_k_st: -0.06898950878412877, dphi_k_st: -0.02810672890309207, bias: 0.07242488076328292}
      swing_knee: {phi_k_sw: 0.13957500495852554, dphi_k_sw: 0.036226898245539076, bias: -0.18318682698189154}
      stance_ankle: {phi_b: 0.0909537271802988, phi_k_st: -0.03410588678248806, phi_a_st: 0.16400396942798756, phi_a_sw: 0.13268565062190088, dphi_t_st: 0.029881129849327184, dphi_il: 0.09062086510173285, dphi_k_st: -0.10609235050313522, dphi_a_st: 0.01926430093698486, dphi_a_sw: 0.01685481688502403, bias: -0.38098339739650505}
      swing_ankle: {phi_a_sw: 0.044279601398878925, dphi_a_sw: 0.1781718623435935, bias: 0.03892270910778123}
      hip_adduction: {phi_a_st: 0.05297053147082835, dphi_a_st: 0.0336051411519372, phi_roll: 0.06729016835637945, phi_yaw: -0.08438144696885118, phi_add: 0.19297986021220248, dphi_roll: 0.362920322456284, dphi_yaw: 0.07683783516954379, dphi_add: 0.01308760813860135, bias: 0.13819633091555292}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9657368355903493, inter_leg: 0.9952402683268399, stance_knee: 1.0031487238767034, swing_knee: 1.091618317545582, stance_ankle: 0.9491672825494862, swing_ankle: 0.935989178387945, hip_adduction: 1.0204310555503213}
    pd_gains:
      upper_body: {kp: 36.74241662628849, kd: 1.1266952348473878}
      inter_leg: {kp: 28.1589811014164, kd: 0.21560204089782045}
      stance_knee: {kp: 39.61196751640244, kd: 1.0810585896324554}
      swing_knee: {kp: 2.6031465222972767, kd: 0.04497611554836496}
      stance_ankle: {kp: 34.332540929954064, kd: 0.42434978337836843}
      swing_ankle: {kp: 6.699092185667707, kd: 0.40889146363482964}
      hip_adduction: {kp: 15.563055880896458, kd: 1.138697588051329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10073751493725598, phi_a_st: 0.07157870106720832, dphi_b: -0.1795788537900807, dphi_k_st: 0.2106525154687125, dphi_k_sw: 0.07364036818585029, dphi_a_st: 0.06428793697977958, bias: -0.2585656133789858}
      inter_leg: {phi_t_st: 0.1876184513813433, phi_il: -0.0875039272687522, phi_k_st: 0.02945051881231581, phi_k_sw: -0.12947693063783555, phi_a_st: 0.13539464038706256, dphi_il: -0.43437752679419517, bias: 0.8210578140192099}
      stance_knee: {phi_k_st: -0.046893345703242065, dphi_k_st: -0.029439381870643145, bias: 0.07991369495553416}
      swing_knee: {phi_k_sw: 0.08396314209867779, dphi_k_sw: -0.005274723692996376, bias: -0.15257836529729898}
      stance_ankle: {phi_b: 0.09741841254793446, phi_k_st: -0.012077785176813405, phi_a_st: 0.15082738930954234, phi_a_sw: 0.1485536053900896, dphi_t_st: 0.034476175275343496, dphi_il: 0.06165751632116199, dphi_k_st: -0.09494159328858585, dphi_a_st: 0.0342156145118878, dphi_a_sw: 0.025810500429905767, bias: -0.4051876282377907}
      swing_ankle: {phi_a_sw: 0.05219632882786063, dphi_a_sw: 0.13367025911197247, bias: 0.0588506425793379}
      hip_adduction: {phi_a_st: 0.04709932723330217, dphi_a_st: 0.01102877303256644, phi_roll: 0.08887450169161996, phi_yaw: -0.07784284171758099, phi_add: 0.17342538807843716, dphi_roll: 0.3413207320591108, dphi_yaw: 0.08698906589695322, dphi_add: 0.020495308675501953, bias: 0.1184393934966247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9638632041304088, inter_leg: 1.0474560564293576, stance_knee: 1.0219873944426734, swing_knee: 1.0834359027405798, stance_ankle: 0.9601551983354597, swing_ankle: 0.9456159755991475, hip_adduction: 1.0538483527478046}
    pd_gains:
      upper_body: {kp: 36.7793946074456, kd: 1.161112877948754}
      inter_leg: {kp: 28.138345027059444, kd: 0.2210917506495187}
      stance_knee: {kp: 39.619291147510644, kd: 1.079374032782166}
      swing_knee: {kp: 2.5571433356855406, kd: 0.05110268121948334}
      stance_ankle: {kp: 34.330097521840685, kd: 0.43733995443118395}
      swing_ankle: {kp: 6.7055040275861755, kd: 0.4212645256431873}
      hip_adduction: {kp: 15.684189869541468, kd: 1.1904707626276312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13357449641846025, phi_a_st: 0.0591318829504095, dphi_b: -0.18598693165752367, dphi_k_st: 0.17814123176500685, dphi_k_sw: 0.09538254452279993, dphi_a_st: 0.05751182295264479, bias: -0.28716864796824426}
      inter_leg: {phi_t_st: 0.19612186938357357, phi_il: -0.09039678983100907, phi_k_st: 0.03828599767645134, phi_k_sw: -0.17801551495023976, phi_a_st: 0.1379486498903321, dphi_il: -0.39486156704217584, bias: 0.8182925803033542}
      stance_knee: {phi_k_st: -0.06565355904949421, dphi_k_st: -0.04560026465209967, bias: 0.0768538239484402}
      swing_knee: {phi_k_sw: 0.08843490033328831, dphi_k_sw: 0.002316465655657118, bias: -0.14063816060094295}
      stance_ankle: {phi_b: 0.07407925178940508, phi_k_st: -0.02275206693833895, phi_a_st: 0.1374759291715744, phi_a_sw: 0.16595848938029722, dphi_t_st: 0.021882598067895987, dphi_il: 0.07319842292460867, dphi_k_st: -0.11650300784119719, dphi_a_st: 0.012453497791880598, dphi_a_sw: 0.03742558172527417, bias: -0.404926245568487}
      swing_ankle: {phi_a_sw: 0.04449481731839094, dphi_a_sw: 0.18743705219154216, bias: 0.032781452930490645}
      hip_adduction: {phi_a_st: 0.028966503786603738, dphi_a_st: 0.0459625610711028, phi_roll: 0.07203298633792944, phi_yaw: -0.08261440750401194, phi_add: 0.1944088012178257, dphi_roll: 0.3800897448335538, dphi_yaw: 0.08612884325336662, dphi_add: 0.036696209245840536, bias: 0.10590380673749708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9516318062603545, inter_leg: 0.9896162288595514, stance_knee: 1.0157491764146462, swing_knee: 1.0634289246912367, stance_ankle: 0.9464575164659432, swing_ankle: 0.9233109701700066, hip_adduction: 1.0531451848897764}
    pd_gains:
      upper_body: {kp: 36.734609723717924, kd: 1.1400829346599788}
      inter_leg: {kp: 28.1362503844703, kd: 0.23420303401488854}
      stance_knee: {kp: 39.58952026907257, kd: 1.093150790483478}
      swing_knee: {kp: 2.595842476224995, kd: 0.03684805589486433}
      stance_ankle: {kp: 34.32904368954312, kd: 0.38740583587445454}
      swing_ankle: {kp: 6.711146862445068, kd: 0.4067022066852034}
      hip_adduction: {kp: 15.673932997524181, kd: 1.152810679587203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10645738312987822, phi_a_st: 0.0527233271957535, dphi_b: -0.17131271289091216, dphi_k_st: 0.1382873351282293, dphi_k_sw: 0.06990898225114693, dphi_a_st: 0.06944479162973252, bias: -0.26276508151525313}
      inter_leg: {phi_t_st: 0.186788653641023, phi_il: -0.06686909650774808, phi_k_st: 0.03492988614118482, phi_k_sw: -0.1283343531192354, phi_a_st: 0.17746671040994597, dphi_il: -0.3923645119044865, bias: 0.8127061490232007}
      stance_knee: {phi_k_st: -0.07320233839333187, dphi_k_st: -0.023145295049737957, bias: 0.057276354167756484}
      swing_knee: {phi_k_sw: 0.07582402795900293, dphi_k_sw: 0.028780059195641333, bias: -0.1636236956255723}
      stance_ankle: {phi_b: 0.07517929910807157, phi_k_st: -0.00544516421958444, phi_a_st: 0.13594917710350812, phi_a_sw: 0.1755337156446392, dphi_t_st: 0.034283099619600105, dphi_il: 0.07771930172181915, dphi_k_st: -0.09803922673093912, dphi_a_st: 0.01777809615008001, dphi_a_sw: 0.0282488434806932, bias: -0.3891486918645811}
      swing_ankle: {phi_a_sw: 0.07073325505073148, dphi_a_sw: 0.20547582217545654, bias: 0.02559247743129671}
      hip_adduction: {phi_a_st: 0.06069832674855584, dphi_a_st: 0.02619396245818893, phi_roll: 0.10217032729348682, phi_yaw: -0.09100017515703286, phi_add: 0.19272655435769173, dphi_roll: 0.3814321881408394, dphi_yaw: 0.10499558092845618, dphi_add: 0.009828927694608833, bias: 0.1373526390852494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9585147757801442, inter_leg: 1.012371636534979, stance_knee: 1.0267973606125815, swing_knee: 1.0989923594842406, stance_ankle: 0.9933937556674381, swing_ankle: 0.9425847077219565, hip_adduction: 1.048062108025517}
    pd_gains:
      upper_body: {kp: 36.7681425299391, kd: 1.1658304184202553}
      inter_leg: {kp: 28.137216956012615, kd: 0.24280344272880244}
      stance_knee: {kp: 39.62254207813382, kd: 1.0960806695143366}
      swing_knee: {kp: 2.578676233164002, kd: 0.055405110947042875}
      stance_ankle: {kp: 34.32854105823225, kd: 0.44165956449984844}
      swing_ankle: {kp: 6.69510865498581, kd: 0.3983926681513777}
      hip_adduction: {kp: 15.562297085799077, kd: 1.1663829077272991}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13608904870780295, phi_a_st: 0.04652251388431122, dphi_b: -0.16710532179884421, dphi_k_st: 0.20019300969926693, dphi_k_sw: 0.06896362191944051, dphi_a_st: 0.05930260814916232, bias: -0.273051960015625}
      inter_leg: {phi_t_st: 0.19108544723207097, phi_il: -0.05997593903830832, phi_k_st: 0.030648571769052876, phi_k_sw: -0.16557107843208554, phi_a_st: 0.12214905116714755, dphi_il: -0.4220463828001487, bias: 0.7939144178960381}
      stance_knee: {phi_k_st: -0.08799191171534239, dphi_k_st: -0.04216563346009185, bias: 0.07723937566725508}
      swing_knee: {phi_k_sw: 0.13106696215026462, dphi_k_sw: 0.037503812494359294, bias: -0.1742316425457401}
      stance_ankle: {phi_b: 0.08270870091481639, phi_k_st: -0.03741163109569758, phi_a_st: 0.17162212793985607, phi_a_sw: 0.14608071401734718, dphi_t_st: 0.004500652072843253, dphi_il: 0.08805501595554417, dphi_k_st: -0.11588979971943669, dphi_a_st: 0.009126549051224474, dphi_a_sw: 0.02552026599375009, bias: -0.4069471265596439}
      swing_ankle: {phi_a_sw: 0.06650415904307476, dphi_a_sw: 0.13486552159470755, bias: 0.04076073662313569}
      hip_adduction: {phi_a_st: 0.015758941355588182, dphi_a_st: 0.02346231063055081, phi_roll: 0.07808871541345525, phi_yaw: -0.06698369837845841, phi_add: 0.16914355767088793, dphi_roll: 0.3822445610583214, dphi_yaw: 0.08898985492608597, dphi_add: -0.0004964856836543897, bias: 0.15379723771629455}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9466615215634445, inter_leg: 1.01372241679198, stance_knee: 0.9882342344709638, swing_knee: 1.092287287470663, stance_ankle: 0.9957649480509793, swing_ankle: 0.938524944017374, hip_adduction: 1.0310733832262287}
    pd_gains:
      upper_body: {kp: 36.73871919444211, kd: 1.1450048758732543}
      inter_leg: {kp: 28.1581304656977, kd: 0.2381453339725653}
      stance_knee: {kp: 39.6097128210698, kd: 1.1146826678407413}
      swing_knee: {kp: 2.5957620203664757, kd: 0.030364341246460206}
      stance_ankle: {kp: 34.33230453301649, kd: 0.4105940035039066}
      swing_ankle: {kp: 6.705599895548846, kd: 0.41602131159677375}
      hip_adduction: {kp: 15.562367011192736, kd: 1.1612220511944729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12473293077618866, phi_a_st: 0.05230959296187024, dphi_b: -0.1319672512906408, dphi_k_st: 0.218577603583088, dphi_k_sw: 0.07176298641801306, dphi_a_st: 0.06431263139291216, bias: -0.25512885422570497}
      inter_leg: {phi_t_st: 0.18343579223574438, phi_il: -0.08562346967218888, phi_k_st: 0.054828186389746736, phi_k_sw: -0.11825185102653919, phi_a_st: 0.13471228987365266, dphi_il: -0.46020346181287236, bias: 0.8166354116736975}
      stance_knee: {phi_k_st: -0.05174864369597272, dphi_k_st: -0.028748457212283415, bias: 0.06245822594072059}
      swing_knee: {phi_k_sw: 0.1480504105864002, dphi_k_sw: 0.020178959299022498, bias: -0.1509025086989424}
      stance_ankle: {phi_b: 0.09059840566558124, phi_k_st: -0.021527720580332994, phi_a_st: 0.17938150106584794, phi_a_sw: 0.13645830686128155, dphi_t_st: 0.02023057699211087, dphi_il: 0.07157572478105571, dphi_k_st: -0.10105289041760866, dphi_a_st: 0.03469931243869793, dphi_a_sw: 0.02048497365521069, bias: -0.3958114386411561}
      swing_ankle: {phi_a_sw: 0.05093189254262004, dphi_a_sw: 0.14439088544755765, bias: 0.02287922838279588}
      hip_adduction: {phi_a_st: 0.04642403362451176, dphi_a_st: 0.0071778614338178495, phi_roll: 0.1011779997801321, phi_yaw: -0.1026009237230332, phi_add: 0.1864928665743895, dphi_roll: 0.3539826347291295, dphi_yaw: 0.08242952984055753, dphi_add: 0.027812177973721763, bias: 0.1473105308805463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394932404708773, inter_leg: 1.0312219834486052, stance_knee: 1.0135618862961218, swing_knee: 1.0824792169255508, stance_ankle: 0.956394671738793, swing_ankle: 0.9456619903851733, hip_adduction: 1.0386033213976473}
    pd_gains:
      upper_body: {kp: 36.76120756786238, kd: 1.173311428806975}
      inter_leg: {kp: 28.153545632985328, kd: 0.24499985319775097}
      stance_knee: {kp: 39.62431256327763, kd: 1.0882947042987248}
      swing_knee: {kp: 2.582052133411943, kd: 0.05157707795940349}
      stance_ankle: {kp: 34.29834438042377, kd: 0.4268594655424229}
      swing_ankle: {kp: 6.699581217566433, kd: 0.42814864129669455}
      hip_adduction: {kp: 15.55511699517071, kd: 1.1660651054266267}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1231040186562705, phi_a_st: 0.05214746358841504, dphi_b: -0.17139464763175694, dphi_k_st: 0.20536429290833869, dphi_k_sw: 0.10781742620679509, dphi_a_st: 0.07734929824065366, bias: -0.2292107136719146}
      inter_leg: {phi_t_st: 0.2123628553519122, phi_il: -0.09415902064716193, phi_k_st: 0.05296527961870221, phi_k_sw: -0.14069196548763357, phi_a_st: 0.0996174848624905, dphi_il: -0.42302465200496975, bias: 0.7794971891439375}
      stance_knee: {phi_k_st: -0.05412645346500019, dphi_k_st: -0.032340776005186304, bias: 0.04078529109826538}
      swing_knee: {phi_k_sw: 0.10522263058797834, dphi_k_sw: 0.02762428740857916, bias: -0.14951932076731883}
      stance_ankle: {phi_b: 0.0651082388317735, phi_k_st: -0.03801035362471158, phi_a_st: 0.16525287283429674, phi_a_sw: 0.15744426590911276, dphi_t_st: 0.034669210262519914, dphi_il: 0.0613164856312103, dphi_k_st: -0.10935354651367203, dphi_a_st: 0.03735485307009789, dphi_a_sw: 0.023119240233504205, bias: -0.4071015850248355}
      swing_ankle: {phi_a_sw: 0.04491071009598653, dphi_a_sw: 0.13957005355433222, bias: -0.01350923530961425}
      hip_adduction: {phi_a_st: 0.04589470066059281, dphi_a_st: -0.023941302321966635, phi_roll: 0.08138261077373267, phi_yaw: -0.07564626201280256, phi_add: 0.17695590967368618, dphi_roll: 0.3413709132279054, dphi_yaw: 0.09983254330434932, dphi_add: 0.023324555880665333, bias: 0.13339628300228568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412386881869722, inter_leg: 1.036460963590835, stance_knee: 1.0132278992334898, swing_knee: 1.0689039355169534, stance_ankle: 0.9482279285298476, swing_ankle: 0.9256990041475293, hip_adduction: 1.0503703046047863}
    pd_gains:
      upper_body: {kp: 36.75466505915732, kd: 1.165397360550223}
      inter_leg: {kp: 28.145652261067447, kd: 0.23939602070532093}
      stance_knee: {kp: 39.60453321743538, kd: 1.1013326549588613}
      swing_knee: {kp: 2.591795741329544, kd: 0.04466918444026843}
      stance_ankle: {kp: 34.32988785319583, kd: 0.40704073223397375}
      swing_ankle: {kp: 6.7043051492681975, kd: 0.4173252539945459}
      hip_adduction: {kp: 15.671912279254327, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12319100927301863, phi_a_st: 0.050821670677966516, dphi_b: -0.17398891411710496, dphi_k_st: 0.14187944494374718, dphi_k_sw: 0.06272638267476924, dphi_a_st: 0.054880088837827905, bias: -0.2530374141541131}
      inter_leg: {phi_t_st: 0.18217213126279452, phi_il: -0.07722056535203384, phi_k_st: 0.04902259765650106, phi_k_sw: -0.12524154265417703, phi_a_st: 0.12978293037170544, dphi_il: -0.44168316703909904, bias: 0.7534411024673349}
      stance_knee: {phi_k_st: -0.07403512847057876, dphi_k_st: -0.041986165579622745, bias: 0.06251513175920585}
      swing_knee: {phi_k_sw: 0.11869361472440218, dphi_k_sw: 0.02914049277760382, bias: -0.17641506530399897}
      stance_ankle: {phi_b: 0.08938047469123808, phi_k_st: -0.01800752693340542, phi_a_st: 0.17856347914282616, phi_a_sw: 0.13751899916283308, dphi_t_st: 0.05260658989969214, dphi_il: 0.07702127722828744, dphi_k_st: -0.08963158647377825, dphi_a_st: 0.02984503654480846, dphi_a_sw: 0.03440902617930155, bias: -0.3885207105413767}
      swing_ankle: {phi_a_sw: 0.04512869335295043, dphi_a_sw: 0.13192219471724703, bias: 0.02813101328708803}
      hip_adduction: {phi_a_st: 0.04746306989704707, dphi_a_st: 0.006153022824568833, phi_roll: 0.09588243521723566, phi_yaw: -0.09473860194206254, phi_add: 0.1752981190511073, dphi_roll: 0.3498812774343805, dphi_yaw: 0.06560244525270932, dphi_add: 0.027126094869935856, bias: 0.14522091713401655}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9688214906262398, inter_leg: 1.008535623534251, stance_knee: 1.0330505333684752, swing_knee: 1.0990099029609446, stance_ankle: 0.9874280668261449, swing_ankle: 0.9303742902652121, hip_adduction: 1.0220182529686146}
    pd_gains:
      upper_body: {kp: 36.75651814686401, kd: 1.1618430143101632}
      inter_leg: {kp: 28.12475884845207, kd: 0.25571399557608165}
      stance_knee: {kp: 39.61239433233815, kd: 1.0684975303447382}
      swing_knee: {kp: 2.6062595793174204, kd: 0.06663106102808578}
      stance_ankle: {kp: 34.33752934101684, kd: 0.4219612622933488}
      swing_ankle: {kp: 6.707938368919774, kd: 0.40393950942249257}
      hip_adduction: {kp: 15.676029952725312, kd: 1.167887558752544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11199536229249829, phi_a_st: 0.057995396379000246, dphi_b: -0.1709845834865894, dphi_k_st: 0.19267512277556126, dphi_k_sw: 0.07391025991853545, dphi_a_st: 0.07131367159540093, bias: -0.2707209320822893}
      inter_leg: {phi_t_st: 0.1999500541222621, phi_il: -0.08180752889577034, phi_k_st: 0.05024055833357437, phi_k_sw: -0.1735144080188344, phi_a_st: 0.1339034361160882, dphi_il: -0.430836422074426, bias: 0.8130222510666227}
      stance_knee: {phi_k_st: -0.05210801979476972, dphi_k_st: -0.057779470511461206, bias: 0.07851878215847405}
      swing_knee: {phi_k_sw: 0.15097199919320822, dphi_k_sw: -0.005700978306846122, bias: -0.16736354665081374}
      stance_ankle: {phi_b: 0.07676989343948633, phi_k_st: -0.031178530302925774, phi_a_st: 0.13123407072044943, phi_a_sw: 0.14578731015156388, dphi_t_st: 0.010122538131116831, dphi_il: 0.07073690104004937, dphi_k_st: -0.12145027357355745, dphi_a_st: 0.028273510395371824, dphi_a_sw: 0.018795184207269004, bias: -0.418832903801183}
      swing_ankle: {phi_a_sw: 0.03018932474512582, dphi_a_sw: 0.13158482708055672, bias: 0.037590966578339546}
      hip_adduction: {phi_a_st: 0.01654279067715806, dphi_a_st: 0.04152755546753151, phi_roll: 0.06981269533292922, phi_yaw: -0.08169375316545643, phi_add: 0.18223527944965032, dphi_roll: 0.3836604238309819, dphi_yaw: 0.04377611814202999, dphi_add: 0.0034414880069201462, bias: 0.13000941229943866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379213946669586, inter_leg: 1.037264629883134, stance_knee: 1.0093945636666972, swing_knee: 1.0919500909755306, stance_ankle: 0.947880478877734, swing_ankle: 0.9483620964836056, hip_adduction: 1.0449228681699454}
    pd_gains:
      upper_body: {kp: 36.730216035103744, kd: 1.153072369139713}
      inter_leg: {kp: 28.13242391306201, kd: 0.21544903163827844}
      stance_knee: {kp: 39.625754175169, kd: 1.0892869170042028}
      swing_knee: {kp: 2.5668545526818303, kd: 0.05183589335914468}
      stance_ankle: {kp: 34.33922107624355, kd: 0.41273689773958055}
      swing_ankle: {kp: 6.646023927742163, kd: 0.42010539402954244}
      hip_adduction: {kp: 15.555138333529655, kd: 1.1849869619212312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11437724511858187, phi_a_st: 0.04971310933980534, dphi_b: -0.19113010764085733, dphi_k_st: 0.16561168110042826, dphi_k_sw: 0.07702621138782972, dphi_a_st: 0.06741644226012447, bias: -0.251356376725315}
      inter_leg: {phi_t_st: 0.20045729817631291, phi_il: -0.08404750055824366, phi_k_st: 0.059436419159736804, phi_k_sw: -0.15505149423701028, phi_a_st: 0.11787739790277796, dphi_il: -0.39207461392674203, bias: 0.7981413483944527}
      stance_knee: {phi_k_st: -0.06558757633503932, dphi_k_st: -0.036286079845366956, bias: 0.07003687412186628}
      swing_knee: {phi_k_sw: 0.14074721141261962, dphi_k_sw: -0.003636042695164052, bias: -0.13290064361831938}
      stance_ankle: {phi_b: 0.06281634131106939, phi_k_st: -0.0310486850680081, phi_a_st: 0.16916606741138554, phi_a_sw: 0.15765850058809863, dphi_t_st: 0.04008584736964741, dphi_il: 0.05723024518112974, dphi_k_st: -0.0953263120984546, dphi_a_st: 0.061137001884184396, dphi_a_sw: 0.0221443272009317, bias: -0.41694024082541864}
      swing_ankle: {phi_a_sw: 0.04892796757952001, dphi_a_sw: 0.17040650323281673, bias: 0.03418871531227872}
      hip_adduction: {phi_a_st: 0.03623413882360854, dphi_a_st: -0.014264521865804417, phi_roll: 0.0764335072664066, phi_yaw: -0.08759712592915822, phi_add: 0.19824539998147744, dphi_roll: 0.35133366985369757, dphi_yaw: 0.0740718476162091, dphi_add: 0.03370054327863973, bias: 0.13883638760786554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.945493758520268, inter_leg: 1.0058217543285768, stance_knee: 1.02588545906378, swing_knee: 1.0748216847430847, stance_ankle: 0.9882898655805288, swing_ankle: 0.9344838205124357, hip_adduction: 1.025351423030914}
    pd_gains:
      upper_body: {kp: 36.73897351838757, kd: 1.1327228644742133}
      inter_leg: {kp: 28.148095018954677, kd: 0.21497889680311982}
      stance_knee: {kp: 39.61558028033632, kd: 1.0761772136947445}
      swing_knee: {kp: 2.6192431001337435, kd: 0.04118837324926291}
      stance_ankle: {kp: 34.33784394841366, kd: 0.42932180586790947}
      swing_ankle: {kp: 6.700614468078246, kd: 0.41445974622232934}
      hip_adduction: {kp: 15.649926806904096, kd: 1.2011009924519416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12032150290931044, phi_a_st: 0.06191932443015842, dphi_b: -0.13448083504244837, dphi_k_st: 0.20847976831738999, dphi_k_sw: 0.07015000758272434, dphi_a_st: 0.07747988996330983, bias: -0.26304302147024927}
      inter_leg: {phi_t_st: 0.20402591156777225, phi_il: -0.07482013980806579, phi_k_st: 0.03700520054810995, phi_k_sw: -0.1742512104133701, phi_a_st: 0.1309467493197274, dphi_il: -0.4283800631323661, bias: 0.7711037120527724}
      stance_knee: {phi_k_st: -0.061309724974978844, dphi_k_st: -0.03058048466046747, bias: 0.07461142336966722}
      swing_knee: {phi_k_sw: 0.08741704310943729, dphi_k_sw: -0.0037945567013347426, bias: -0.14911682944867788}
      stance_ankle: {phi_b: 0.10601374387444124, phi_k_st: -0.019606206806001423, phi_a_st: 0.13153727935814888, phi_a_sw: 0.14783142105870817, dphi_t_st: 0.044487446278141385, dphi_il: 0.057945470869916936, dphi_k_st: -0.09551767665821645, dphi_a_st: 0.03851141691709383, dphi_a_sw: 0.0359364290079686, bias: -0.3974562330957027}
      swing_ankle: {phi_a_sw: 0.022523174164825153, dphi_a_sw: 0.140117504810563, bias: 0.018672237873539423}
      hip_adduction: {phi_a_st: 0.042669294572682315, dphi_a_st: 0.02939815469607704, phi_roll: 0.0929076123980705, phi_yaw: -0.07076039261202445, phi_add: 0.21020438808371283, dphi_roll: 0.3934953691955, dphi_yaw: 0.08223476831705921, dphi_add: 0.019391067657945987, bias: 0.11241787548646757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9624287210812505, inter_leg: 1.0286557087243529, stance_knee: 1.002515569229569, swing_knee: 1.0924489009295173, stance_ankle: 0.9516109564456262, swing_ankle: 0.9052301355100649, hip_adduction: 1.0547868821846904}
    pd_gains:
      upper_body: {kp: 36.754517948505296, kd: 1.1616348520043924}
      inter_leg: {kp: 28.160438573339498, kd: 0.23245834081027136}
      stance_knee: {kp: 39.61127769217766, kd: 1.0997967275354452}
      swing_knee: {kp: 2.597848732028209, kd: 0.048136682666958884}
      stance_ankle: {kp: 34.333753371970246, kd: 0.3983805135809347}
      swing_ankle: {kp: 6.696059734210847, kd: 0.4048845326077211}
      hip_adduction: {kp: 15.5603278258424, kd: 1.154348575047538}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10478169031169207, phi_a_st: 0.05434751678306943, dphi_b: -0.17427567675839953, dphi_k_st: 0.1914689700690868, dphi_k_sw: 0.07532661440166134, dphi_a_st: 0.06407603770793713, bias: -0.28499459012790734}
      inter_leg: {phi_t_st: 0.18604812843082108, phi_il: -0.08263020493454545, phi_k_st: 0.02305718421860891, phi_k_sw: -0.13173776447566185, phi_a_st: 0.135601858393294, dphi_il: -0.42718362986362174, bias: 0.81552564284202}
      stance_knee: {phi_k_st: -0.04254075430767886, dphi_k_st: -0.04676006232224317, bias: 0.07838520382751003}
      swing_knee: {phi_k_sw: 0.11498151267463314, dphi_k_sw: 0.04232243587002334, bias: -0.1483851018243383}
      stance_ankle: {phi_b: 0.09963036046613741, phi_k_st: -0.01942130889466191, phi_a_st: 0.15693674227050453, phi_a_sw: 0.1696100802587304, dphi_t_st: 0.06641419067031946, dphi_il: 0.08226877296323269, dphi_k_st: -0.08956875006495137, dphi_a_st: 0.013508181531396286, dphi_a_sw: 0.046028661210538356, bias: -0.40552964980596407}
      swing_ankle: {phi_a_sw: 0.0582590097081206, dphi_a_sw: 0.1276867423475151, bias: 0.01335495173867177}
      hip_adduction: {phi_a_st: 0.055052096729054104, dphi_a_st: 0.018092517143609845, phi_roll: 0.09946718144631927, phi_yaw: -0.07994343671860998, phi_add: 0.1778492007152171, dphi_roll: 0.346760184500612, dphi_yaw: 0.08351262688100704, dphi_add: 0.01925383873228956, bias: 0.1169684724550049}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9323629805208793, inter_leg: 1.030038050028618, stance_knee: 0.9969470874044942, swing_knee: 1.0689157271985195, stance_ankle: 0.9506880512044871, swing_ankle: 0.8823644689752587, hip_adduction: 1.0149218901481345}
    pd_gains:
      upper_body: {kp: 36.73208384244421, kd: 1.1556558116316418}
      inter_leg: {kp: 28.13213638028945, kd: 0.2572225689385257}
      stance_knee: {kp: 39.61784378125551, kd: 1.0862531574105825}
      swing_knee: {kp: 2.5834206165038536, kd: 0.04433339669629536}
      stance_ankle: {kp: 34.3209953912675, kd: 0.4121617472893817}
      swing_ankle: {kp: 6.694168405521829, kd: 0.41817133948054475}
      hip_adduction: {kp: 15.522134798944327, kd: 1.1905267723144084}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12465664313838735, phi_a_st: 0.054828119990580015, dphi_b: -0.18773294389389586, dphi_k_st: 0.19500274532922973, dphi_k_sw: 0.09395014411781441, dphi_a_st: 0.07961720695628706, bias: -0.2822309294481071}
      inter_leg: {phi_t_st: 0.17925256953523633, phi_il: -0.06492560891834435, phi_k_st: 0.054280916744895685, phi_k_sw: -0.12465078453487405, phi_a_st: 0.11847449584043618, dphi_il: -0.4191543130631523, bias: 0.7814422966388034}
      stance_knee: {phi_k_st: -0.05530638366001285, dphi_k_st: -0.04218675007872717, bias: 0.070390531646333}
      swing_knee: {phi_k_sw: 0.07707369844688183, dphi_k_sw: 0.015491080866200992, bias: -0.14783354524038475}
      stance_ankle: {phi_b: 0.0891869506414678, phi_k_st: -0.021210641562698064, phi_a_st: 0.15591228539550722, phi_a_sw: 0.14146269450981888, dphi_t_st: 0.02989456536691931, dphi_il: 0.0651910770975879, dphi_k_st: -0.09906180929991769, dphi_a_st: 0.01641186903582073, dphi_a_sw: 0.024612477927230425, bias: -0.3903398716094421}
      swing_ankle: {phi_a_sw: 0.04142455917598555, dphi_a_sw: 0.19591731182250566, bias: 0.048312101562989776}
      hip_adduction: {phi_a_st: 0.049468149902881564, dphi_a_st: 0.009176693919711917, phi_roll: 0.0565990879335933, phi_yaw: -0.08963543667664615, phi_add: 0.1969690393292559, dphi_roll: 0.35312203197446834, dphi_yaw: 0.08211021469900029, dphi_add: 0.01148037927847256, bias: 0.12785675362068774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360512292301995, inter_leg: 1.036410638934246, stance_knee: 1.0060470699204382, swing_knee: 1.0689039355169534, stance_ankle: 0.9466135434771454, swing_ankle: 0.9443712334338447, hip_adduction: 1.0573023789601794}
    pd_gains:
      upper_body: {kp: 36.74057305400342, kd: 1.165397360550223}
      inter_leg: {kp: 28.145652261067447, kd: 0.2443945787530527}
      stance_knee: {kp: 39.62879051157838, kd: 1.1013326549588613}
      swing_knee: {kp: 2.591795741329544, kd: 0.04920544061105808}
      stance_ankle: {kp: 34.29170305866634, kd: 0.40972695273188336}
      swing_ankle: {kp: 6.643727680088577, kd: 0.41888257805217327}
      hip_adduction: {kp: 15.671912279254327, kd: 1.1907806708456685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10216516104978192, phi_a_st: 0.05055243046228591, dphi_b: -0.18125383169857148, dphi_k_st: 0.21539419702074863, dphi_k_sw: 0.06497440331259768, dphi_a_st: 0.06801589229219575, bias: -0.23252681691073532}
      inter_leg: {phi_t_st: 0.18430280066253157, phi_il: -0.07722056535203384, phi_k_st: 0.035311974343809366, phi_k_sw: -0.12545149603650738, phi_a_st: 0.1187146260280395, dphi_il: -0.3959965323060174, bias: 0.7534411024673349}
      stance_knee: {phi_k_st: -0.0565073909058946, dphi_k_st: -0.041986165579622745, bias: 0.07220015263096871}
      swing_knee: {phi_k_sw: 0.13837330272197185, dphi_k_sw: 0.02914049277760382, bias: -0.14573789532101356}
      stance_ankle: {phi_b: 0.08938047469123808, phi_k_st: -0.012661322165955282, phi_a_st: 0.17680902154834927, phi_a_sw: 0.16100233838456232, dphi_t_st: 0.05260658989969214, dphi_il: 0.06199432607769722, dphi_k_st: -0.10315787484177516, dphi_a_st: 0.017113809452415106, dphi_a_sw: 0.027701107361788064, bias: -0.4174543116545992}
      swing_ankle: {phi_a_sw: 0.027222818055606696, dphi_a_sw: 0.13192219471724703, bias: 0.01212934140543228}
      hip_adduction: {phi_a_st: 0.04746306989704707, dphi_a_st: -0.02077820320479983, phi_roll: 0.09588243521723566, phi_yaw: -0.09473860194206254, phi_add: 0.17931844756862378, dphi_roll: 0.35488702059048766, dphi_yaw: 0.07913945785000523, dphi_add: 0.01756636008286175, bias: 0.1231049289651104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9415071396044774, inter_leg: 1.0407904500199308, stance_knee: 1.011211878332213, swing_knee: 1.0809658938067523, stance_ankle: 0.9542283192117197, swing_ankle: 0.939956917062943, hip_adduction: 1.0389188622302004}
    pd_gains:
      upper_body: {kp: 36.739270642432245, kd: 1.138210416470944}
      inter_leg: {kp: 28.155094014013656, kd: 0.24426677310390882}
      stance_knee: {kp: 39.62533045393598, kd: 1.0885002459208013}
      swing_knee: {kp: 2.582505004082202, kd: 0.05260263545160208}
      stance_ankle: {kp: 34.302155719736135, kd: 0.39512028131129706}
      swing_ankle: {kp: 6.636796961161704, kd: 0.4243372272955321}
      hip_adduction: {kp: 15.667348872894658, kd: 1.1850232794635114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12715172559941548, phi_a_st: 0.05834017872790336, dphi_b: -0.16527432841714793, dphi_k_st: 0.21820886173880286, dphi_k_sw: 0.07282922351542859, dphi_a_st: 0.07573817571317398, bias: -0.23088385642676745}
      inter_leg: {phi_t_st: 0.21325727213002277, phi_il: -0.08433383297972126, phi_k_st: 0.025213199625666392, phi_k_sw: -0.1359022890762481, phi_a_st: 0.14504187748484185, dphi_il: -0.4224251154495924, bias: 0.8110142956889255}
      stance_knee: {phi_k_st: -0.05002168116190855, dphi_k_st: -0.02185250456840433, bias: 0.03412390756465541}
      swing_knee: {phi_k_sw: 0.10998165879147886, dphi_k_sw: 0.053136763549350104, bias: -0.1551962218353868}
      stance_ankle: {phi_b: 0.06958401649998006, phi_k_st: -0.014587366278637772, phi_a_st: 0.16155430247674726, phi_a_sw: 0.1299207015603305, dphi_t_st: 0.029949413281660703, dphi_il: 0.06788894034478918, dphi_k_st: -0.11065651660348959, dphi_a_st: 0.044248545836085985, dphi_a_sw: 0.029079076553717893, bias: -0.4172206222330213}
      swing_ankle: {phi_a_sw: 0.03118354237681749, dphi_a_sw: 0.14939524898974393, bias: -0.013980732507048482}
      hip_adduction: {phi_a_st: 0.043005748685746165, dphi_a_st: -0.024220695814473635, phi_roll: 0.06110558527816458, phi_yaw: -0.08027250036811753, phi_add: 0.18507778674479258, dphi_roll: 0.3450899817723537, dphi_yaw: 0.0783740606380017, dphi_add: 0.020996655046363354, bias: 0.1319465794753595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964523608511624, inter_leg: 1.0360051053710762, stance_knee: 1.0060721119827318, swing_knee: 1.088861947020878, stance_ankle: 0.9480610610271996, swing_ankle: 0.9061128966029673, hip_adduction: 1.0351319744028087}
    pd_gains:
      upper_body: {kp: 36.73445864751865, kd: 1.1681350620459199}
      inter_leg: {kp: 28.163962004676428, kd: 0.2140261864611021}
      stance_knee: {kp: 39.6106684382535, kd: 1.104514281007318}
      swing_knee: {kp: 2.613148627394249, kd: 0.0407480051375703}
      stance_ankle: {kp: 34.33325236167688, kd: 0.4027337359041481}
      swing_ankle: {kp: 6.698816185409072, kd: 0.4061734347001958}
      hip_adduction: {kp: 15.561628300826335, kd: 1.1366515178955388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11134569509719054, phi_a_st: 0.05995229212690221, dphi_b: -0.1793812333232398, dphi_k_st: 0.1816333388323039, dphi_k_sw: 0.0666963639230515, dphi_a_st: 0.0697091934946551, bias: -0.2891774302467597}
      inter_leg: {phi_t_st: 0.19229717177521255, phi_il: -0.08779965394695888, phi_k_st: 0.042358898148435804, phi_k_sw: -0.12955018759328196, phi_a_st: 0.13170108560213611, dphi_il: -0.42654316998136377, bias: 0.8210801515255312}
      stance_knee: {phi_k_st: -0.05664725018549972, dphi_k_st: -0.032511840765819026, bias: 0.07567858938275757}
      swing_knee: {phi_k_sw: 0.11774669884501539, dphi_k_sw: 0.05942341242949808, bias: -0.1511742126195983}
      stance_ankle: {phi_b: 0.08699544718825487, phi_k_st: -0.016130223336817663, phi_a_st: 0.14530772272686632, phi_a_sw: 0.14230904926688084, dphi_t_st: 0.06533169671870932, dphi_il: 0.05735103686880303, dphi_k_st: -0.07846803167109581, dphi_a_st: 0.03736653923154379, dphi_a_sw: 0.03524285289520895, bias: -0.39542443261921556}
      swing_ankle: {phi_a_sw: 0.04971560988354659, dphi_a_sw: 0.12975660174207865, bias: 0.053048735180039296}
      hip_adduction: {phi_a_st: 0.04208695259278044, dphi_a_st: 0.026366653019456298, phi_roll: 0.09846407485343499, phi_yaw: -0.07440426615319468, phi_add: 0.1847934412621383, dphi_roll: 0.3483319232589037, dphi_yaw: 0.08953813411877758, dphi_add: 0.020933371601318883, bias: 0.11992013824701717}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437076840247223, inter_leg: 1.0305528949376161, stance_knee: 1.0172477127043882, swing_knee: 1.0689157271985195, stance_ankle: 0.9820790721252436, swing_ankle: 0.9219623194167927, hip_adduction: 1.0272680930117741}
    pd_gains:
      upper_body: {kp: 36.743629873514884, kd: 1.1556558116316418}
      inter_leg: {kp: 28.14170627084707, kd: 0.24307372202684854}
      stance_knee: {kp: 39.6241140634104, kd: 1.104591482740387}
      swing_knee: {kp: 2.5876359433385914, kd: 0.04891965788032289}
      stance_ankle: {kp: 34.3209953912675, kd: 0.40923110721999556}
      swing_ankle: {kp: 6.639352769168305, kd: 0.41291727385498533}
      hip_adduction: {kp: 15.560732729552837, kd: 1.1678139085026327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12092014964708832, phi_a_st: 0.054828119990580015, dphi_b: -0.18773294389389586, dphi_k_st: 0.19500274532922973, dphi_k_sw: 0.1269998218773874, dphi_a_st: 0.05578521192225534, bias: -0.25613780637033334}
      inter_leg: {phi_t_st: 0.17925256953523633, phi_il: -0.08767270543630815, phi_k_st: 0.054280916744895685, phi_k_sw: -0.15229857492006924, phi_a_st: 0.16855767960414475, dphi_il: -0.4191543130631523, bias: 0.7748771020788005}
      stance_knee: {phi_k_st: -0.05530638366001285, dphi_k_st: -0.033968347796316876, bias: 0.070390531646333}
      swing_knee: {phi_k_sw: 0.1145148441384998, dphi_k_sw: 0.015491080866200992, bias: -0.16889266494578756}
      stance_ankle: {phi_b: 0.0911233967667958, phi_k_st: -0.00918025576267598, phi_a_st: 0.15591228539550722, phi_a_sw: 0.16050928689403973, dphi_t_st: 0.04444373763315361, dphi_il: 0.05704797536368572, dphi_k_st: -0.09706220719019115, dphi_a_st: 0.02440445263301752, dphi_a_sw: 0.03799593674506541, bias: -0.3911477909414976}
      swing_ankle: {phi_a_sw: 0.044380698923581596, dphi_a_sw: 0.1793411485040016, bias: 0.02615043739399549}
      hip_adduction: {phi_a_st: 0.045032073206308205, dphi_a_st: -0.0211179431469719, phi_roll: 0.09922562709018014, phi_yaw: -0.08963543667664615, phi_add: 0.2021121099891278, dphi_roll: 0.36307404888299505, dphi_yaw: 0.08519433555744, dphi_add: 0.012876895765075055, bias: 0.12785675362068774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473841734220508, inter_leg: 0.9850289622881879, stance_knee: 0.9842447297136703, swing_knee: 1.0932768959556407, stance_ankle: 0.9572898040914756, swing_ankle: 0.9333886743371002, hip_adduction: 1.0609377075037516}
    pd_gains:
      upper_body: {kp: 36.76402788289736, kd: 1.1526354048354657}
      inter_leg: {kp: 28.150536279939388, kd: 0.2598937303073868}
      stance_knee: {kp: 39.595663202056734, kd: 1.0964520372056643}
      swing_knee: {kp: 2.599271860635217, kd: 0.03391999652695063}
      stance_ankle: {kp: 34.31923121196594, kd: 0.4375985113964131}
      swing_ankle: {kp: 6.703131651409061, kd: 0.4148954289326606}
      hip_adduction: {kp: 15.55120154200979, kd: 1.1668355997866668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11804518441591773, phi_a_st: 0.042012372864567785, dphi_b: -0.19429102758333427, dphi_k_st: 0.12392781857802213, dphi_k_sw: 0.06324221073292553, dphi_a_st: 0.07754577131586127, bias: -0.25009004072780217}
      inter_leg: {phi_t_st: 0.1744295131396104, phi_il: -0.08310779450232879, phi_k_st: 0.036389044259310534, phi_k_sw: -0.14603972537744941, phi_a_st: 0.12423612623034919, dphi_il: -0.43824220922248264, bias: 0.8072199456517353}
      stance_knee: {phi_k_st: -0.07286106435582308, dphi_k_st: -0.027164962781549427, bias: 0.07228413923231886}
      swing_knee: {phi_k_sw: 0.13100333466528932, dphi_k_sw: 0.03776271403587996, bias: -0.1724988814932608}
      stance_ankle: {phi_b: 0.09067241027215454, phi_k_st: -0.022070721478311114, phi_a_st: 0.17715453728711053, phi_a_sw: 0.13562421558865442, dphi_t_st: 0.04657124055890569, dphi_il: 0.0751459751393138, dphi_k_st: -0.08506395566869242, dphi_a_st: 0.02105947865903776, dphi_a_sw: 0.020811762741792715, bias: -0.3905024317333679}
      swing_ankle: {phi_a_sw: 0.04485864573105704, dphi_a_sw: 0.14737897103118583, bias: 0.03692966571819248}
      hip_adduction: {phi_a_st: 0.04517084146836662, dphi_a_st: 0.0032674899783873687, phi_roll: 0.06905710142662078, phi_yaw: -0.08636266333763658, phi_add: 0.189892088603707, dphi_roll: 0.3682488945364747, dphi_yaw: 0.07167396125562474, dphi_add: 0.0336387630501049, bias: 0.15121167525260026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9384739202985902, inter_leg: 0.9975977647006949, stance_knee: 1.0202919936040808, swing_knee: 1.0546524319939583, stance_ankle: 1.0288680735530626, swing_ankle: 0.941262988689544, hip_adduction: 1.0775036623592917}
    pd_gains:
      upper_body: {kp: 36.744328401747005, kd: 1.1404122068261509}
      inter_leg: {kp: 28.145165883799322, kd: 0.24930769905066527}
      stance_knee: {kp: 39.62526111953192, kd: 1.107737896725538}
      swing_knee: {kp: 2.615332540449791, kd: 0.029674893994765302}
      stance_ankle: {kp: 34.33175163842111, kd: 0.389503159211701}
      swing_ankle: {kp: 6.710255674966436, kd: 0.41596871644401107}
      hip_adduction: {kp: 15.679395194321778, kd: 1.175747930880698}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12336026072477106, phi_a_st: 0.0687311306177922, dphi_b: -0.16901052024671584, dphi_k_st: 0.1987925908954287, dphi_k_sw: 0.09822697470891467, dphi_a_st: 0.0735084030348391, bias: -0.2764805425572522}
      inter_leg: {phi_t_st: 0.23146420225929482, phi_il: -0.07242009696987096, phi_k_st: 0.0751968269929484, phi_k_sw: -0.13906229811341145, phi_a_st: 0.10503616364424664, dphi_il: -0.390542875514998, bias: 0.7860972702718352}
      stance_knee: {phi_k_st: -0.05496698184640756, dphi_k_st: -0.02254067885174082, bias: 0.054907034093677386}
      swing_knee: {phi_k_sw: 0.12814576425950022, dphi_k_sw: -0.009241180105114611, bias: -0.1572117784815614}
      stance_ankle: {phi_b: 0.10097714586142653, phi_k_st: -0.015530531737875868, phi_a_st: 0.13631411547446687, phi_a_sw: 0.1757928571395653, dphi_t_st: 0.016788734136342714, dphi_il: 0.05714030216035144, dphi_k_st: -0.13169903681787687, dphi_a_st: 0.028922285895579193, dphi_a_sw: 0.02820763334696564, bias: -0.38090967130850584}
      swing_ankle: {phi_a_sw: 0.06722255730233945, dphi_a_sw: 0.14552348337472423, bias: 0.06388347357316725}
      hip_adduction: {phi_a_st: 0.036864763735667654, dphi_a_st: 0.011361375777902326, phi_roll: 0.07812568177091461, phi_yaw: -0.09562540741879608, phi_add: 0.20292383268979558, dphi_roll: 0.3872304168680027, dphi_yaw: 0.07161565722630986, dphi_add: 0.01840113496031643, bias: 0.1155324895203967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9510691788346686, inter_leg: 1.022743470355774, stance_knee: 0.9971837546993398, swing_knee: 1.100041281005331, stance_ankle: 0.9487639665438377, swing_ankle: 0.9085409190201825, hip_adduction: 1.012463738788423}
    pd_gains:
      upper_body: {kp: 36.761407964242494, kd: 1.1596131064072026}
      inter_leg: {kp: 28.157803046872452, kd: 0.2574815308161526}
      stance_knee: {kp: 39.61853061514901, kd: 1.1003642405309506}
      swing_knee: {kp: 2.626651670053032, kd: 0.04573469905501719}
      stance_ankle: {kp: 34.328078987294305, kd: 0.3905391993800335}
      swing_ankle: {kp: 6.696208072354749, kd: 0.40686496500501507}
      hip_adduction: {kp: 15.560588036948559, kd: 1.1428962344284403}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09443191317310236, phi_a_st: 0.05778873758365951, dphi_b: -0.1748494121471482, dphi_k_st: 0.2015479084716093, dphi_k_sw: 0.06745306302776752, dphi_a_st: 0.05401982944488239, bias: -0.2860565206191215}
      inter_leg: {phi_t_st: 0.2028798447863152, phi_il: -0.0796326020735497, phi_k_st: 0.05307249777810947, phi_k_sw: -0.12803621155326067, phi_a_st: 0.09576711561323589, dphi_il: -0.4275767055280929, bias: 0.8130559794105576}
      stance_knee: {phi_k_st: -0.04810627523846763, dphi_k_st: -0.028714148428395123, bias: 0.07849451597433856}
      swing_knee: {phi_k_sw: 0.11328103296194936, dphi_k_sw: 0.03395255292185718, bias: -0.16542160794946947}
      stance_ankle: {phi_b: 0.06643785963001082, phi_k_st: -0.04032782707704722, phi_a_st: 0.16938397730314156, phi_a_sw: 0.13851383729797026, dphi_t_st: 0.060296476357381744, dphi_il: 0.06360509339170073, dphi_k_st: -0.07171460387270558, dphi_a_st: 0.030611577300885515, dphi_a_sw: 0.03182573424504534, bias: -0.3953951157941563}
      swing_ankle: {phi_a_sw: 0.03843507409383873, dphi_a_sw: 0.14564323498781928, bias: 0.015577784002121033}
      hip_adduction: {phi_a_st: 0.061315207990788066, dphi_a_st: 0.018174000486863486, phi_roll: 0.09020541008437992, phi_yaw: -0.08106732036959081, phi_add: 0.19201102409057894, dphi_roll: 0.35719232187211264, dphi_yaw: 0.0990961016942723, dphi_add: 0.021834496169978707, bias: 0.12589778643848507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9544139161372256, inter_leg: 1.0094520120854615, stance_knee: 1.0259108859036177, swing_knee: 1.0701391869727739, stance_ankle: 0.9559557258715388, swing_ankle: 0.9371589313232895, hip_adduction: 1.0264753857860223}
    pd_gains:
      upper_body: {kp: 36.76275994717429, kd: 1.1546998964759125}
      inter_leg: {kp: 28.14170627084707, kd: 0.24307372202684854}
      stance_knee: {kp: 39.60593510783194, kd: 1.073908774673366}
      swing_knee: {kp: 2.598179321707229, kd: 0.047964755966849126}
      stance_ankle: {kp: 34.331670590889175, kd: 0.42661079336473534}
      swing_ankle: {kp: 6.703173675490753, kd: 0.42929780929890904}
      hip_adduction: {kp: 15.557112409261492, kd: 1.1678139085026327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11708128703066682, phi_a_st: 0.06232652619783231, dphi_b: -0.1743247317168371, dphi_k_st: 0.19884353442396346, dphi_k_sw: 0.07014696537911193, dphi_a_st: 0.06552920691809466, bias: -0.2697836861210258}
      inter_leg: {phi_t_st: 0.1839880528411578, phi_il: -0.08152774858505261, phi_k_st: 0.0470598984016863, phi_k_sw: -0.12386982630987939, phi_a_st: 0.16371443543146064, dphi_il: -0.4175247744607208, bias: 0.7826179479261494}
      stance_knee: {phi_k_st: -0.06638973372783394, dphi_k_st: -0.033968347796316876, bias: 0.06816402368708152}
      swing_knee: {phi_k_sw: 0.1542882136768248, dphi_k_sw: 0.026281428422081154, bias: -0.1652336691615599}
      stance_ankle: {phi_b: 0.07852753329209873, phi_k_st: -0.00918025576267598, phi_a_st: 0.1571809385690763, phi_a_sw: 0.1577478448967023, dphi_t_st: 0.009051050879126736, dphi_il: 0.07357439797761098, dphi_k_st: -0.11541200674255864, dphi_a_st: 0.028915012051595915, dphi_a_sw: 0.018569676429519896, bias: -0.3911477909414976}
      swing_ankle: {phi_a_sw: 0.044380698923581596, dphi_a_sw: 0.18709336059568654, bias: 0.010025015028140844}
      hip_adduction: {phi_a_st: 0.021781625901758292, dphi_a_st: 0.04189329840000667, phi_roll: 0.07336909443190236, phi_yaw: -0.08045304501247524, phi_add: 0.1828753945610705, dphi_roll: 0.3387408094645565, dphi_yaw: 0.059223789819686255, dphi_add: 0.02218605519298452, bias: 0.12982148010185854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938239649273223, inter_leg: 1.0066751553645878, stance_knee: 0.9905526411458723, swing_knee: 1.082688227594015, stance_ankle: 0.9560723673869077, swing_ankle: 0.9291151631587405, hip_adduction: 1.0363508500390057}
    pd_gains:
      upper_body: {kp: 36.73325334181331, kd: 1.155105873743736}
      inter_leg: {kp: 28.140917114005877, kd: 0.24285755171232573}
      stance_knee: {kp: 39.587784705034096, kd: 1.0978356318286457}
      swing_knee: {kp: 2.5976146089530068, kd: 0.04714569143027041}
      stance_ankle: {kp: 34.33638435143692, kd: 0.39904589884769903}
      swing_ankle: {kp: 6.703479176933846, kd: 0.4152600690293747}
      hip_adduction: {kp: 15.554158810646681, kd: 1.1601381779383135}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12329918283560334, phi_a_st: 0.052275402570731655, dphi_b: -0.16952616060056494, dphi_k_st: 0.21798796418087615, dphi_k_sw: 0.06344387649399315, dphi_a_st: 0.07787693464207394, bias: -0.2861084440430539}
      inter_leg: {phi_t_st: 0.19325456470455646, phi_il: -0.09089348844159897, phi_k_st: 0.06410803145746453, phi_k_sw: -0.12570575701391012, phi_a_st: 0.1652153033842397, dphi_il: -0.4168581293843649, bias: 0.8072167479703695}
      stance_knee: {phi_k_st: -0.04597396415753052, dphi_k_st: -0.03406679300406209, bias: 0.060188779666012784}
      swing_knee: {phi_k_sw: 0.14016096571356235, dphi_k_sw: 0.030900064860402275, bias: -0.16859264776237862}
      stance_ankle: {phi_b: 0.07277940833937466, phi_k_st: -0.019053316164562656, phi_a_st: 0.18537365613853027, phi_a_sw: 0.13374485453136858, dphi_t_st: 0.024293076605501174, dphi_il: 0.07605011932958898, dphi_k_st: -0.10130397123558844, dphi_a_st: 0.0287384499538052, dphi_a_sw: 0.03522650585507395, bias: -0.40180204045945384}
      swing_ankle: {phi_a_sw: 0.01887147523004871, dphi_a_sw: 0.20640733761495364, bias: 0.01740445990355033}
      hip_adduction: {phi_a_st: 0.0667832863820629, dphi_a_st: 0.04613513994620093, phi_roll: 0.09518654006409152, phi_yaw: -0.10240259691910478, phi_add: 0.18583883125711342, dphi_roll: 0.3493279217636997, dphi_yaw: 0.110425350240908, dphi_add: 0.01919329006987649, bias: 0.15026823641096113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9323629805208793, inter_leg: 1.0036918786311941, stance_knee: 0.9969470874044942, swing_knee: 1.0823283795673377, stance_ankle: 0.9875993942693574, swing_ankle: 0.878354025169441, hip_adduction: 1.0335484588123809}
    pd_gains:
      upper_body: {kp: 36.73208384244421, kd: 1.1524578880993726}
      inter_leg: {kp: 28.13213638028945, kd: 0.2572225689385257}
      stance_knee: {kp: 39.61784378125551, kd: 1.099834367701715}
      swing_knee: {kp: 2.604419801862791, kd: 0.042840615836973614}
      stance_ankle: {kp: 34.327696123506264, kd: 0.4121617472893817}
      swing_ankle: {kp: 6.705517244413572, kd: 0.41817133948054475}
      hip_adduction: {kp: 15.673818294898496, kd: 1.1680543558733225}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11174748287671665, phi_a_st: 0.04466922842143706, dphi_b: -0.13446122057130638, dphi_k_st: 0.21376223334564826, dphi_k_sw: 0.0685770309478906, dphi_a_st: 0.07961720695628706, bias: -0.2822309294481071}
      inter_leg: {phi_t_st: 0.18967017284207088, phi_il: -0.08603383641703012, phi_k_st: 0.04732971472230031, phi_k_sw: -0.1232977335378819, phi_a_st: 0.11847449584043618, dphi_il: -0.43094422995508785, bias: 0.7814422966388034}
      stance_knee: {phi_k_st: -0.06872322481952649, dphi_k_st: -0.028800651575345317, bias: 0.07065971455887501}
      swing_knee: {phi_k_sw: 0.07707369844688183, dphi_k_sw: -0.0014014983671933271, bias: -0.23763170559860217}
      stance_ankle: {phi_b: 0.0891869506414678, phi_k_st: -0.02675926652545964, phi_a_st: 0.16854740853925554, phi_a_sw: 0.14146269450981888, dphi_t_st: 0.04013160199767529, dphi_il: 0.07772740066549835, dphi_k_st: -0.08764050195518167, dphi_a_st: 0.016855289084850806, dphi_a_sw: 0.03376441453254441, bias: -0.3903398716094421}
      swing_ankle: {phi_a_sw: 0.04142455917598555, dphi_a_sw: 0.19591731182250566, bias: 0.048312101562989776}
      hip_adduction: {phi_a_st: 0.06111145568151298, dphi_a_st: 0.008725797763618794, phi_roll: 0.0565990879335933, phi_yaw: -0.07376908356035573, phi_add: 0.1916507041399154, dphi_roll: 0.36367387181826855, dphi_yaw: 0.08211021469900029, dphi_add: 0.008178151775058838, bias: 0.13856273890701756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437076840247223, inter_leg: 1.0305528949376161, stance_knee: 1.005495853126709, swing_knee: 1.0889075198275673, stance_ankle: 0.9506880512044871, swing_ankle: 0.9219623194167927, hip_adduction: 1.0369023291819104}
    pd_gains:
      upper_body: {kp: 36.74057305400342, kd: 1.149550159445208}
      inter_leg: {kp: 28.130995286565465, kd: 0.2443945787530527}
      stance_knee: {kp: 39.62879051157838, kd: 1.095048702646323}
      swing_knee: {kp: 2.586556429817136, kd: 0.04920544061105808}
      stance_ankle: {kp: 34.3209953912675, kd: 0.40972695273188336}
      swing_ankle: {kp: 6.694168405521829, kd: 0.4161068173449193}
      hip_adduction: {kp: 15.560732729552837, kd: 1.1907806708456685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12465664313838735, phi_a_st: 0.05055243046228591, dphi_b: -0.18773294389389586, dphi_k_st: 0.21539419702074863, dphi_k_sw: 0.07894152523793033, dphi_a_st: 0.06550508088928086, bias: -0.23252681691073532}
      inter_leg: {phi_t_st: 0.17925256953523633, phi_il: -0.08052170172761583, phi_k_st: 0.054280916744895685, phi_k_sw: -0.17781611296976635, phi_a_st: 0.1187146260280395, dphi_il: -0.4191543130631523, bias: 0.8033790519308894}
      stance_knee: {phi_k_st: -0.05530638366001285, dphi_k_st: -0.036447872617623896, bias: 0.070390531646333}
      swing_knee: {phi_k_sw: 0.1145148441384998, dphi_k_sw: 0.015491080866200992, bias: -0.14573789532101356}
      stance_ankle: {phi_b: 0.07922137146026886, phi_k_st: -0.021210641562698064, phi_a_st: 0.17680902154834927, phi_a_sw: 0.16100233838456232, dphi_t_st: 0.03107277334111308, dphi_il: 0.06273864500218666, dphi_k_st: -0.09906180929991769, dphi_a_st: 0.05334989200704223, dphi_a_sw: 0.027701107361788064, bias: -0.4174543116545992}
      swing_ankle: {phi_a_sw: 0.060742199258713984, dphi_a_sw: 0.1793411485040016, bias: -0.013021505684450044}
      hip_adduction: {phi_a_st: 0.049468149902881564, dphi_a_st: -0.02077820320479983, phi_roll: 0.06530824001563437, phi_yaw: -0.08928197278798078, phi_add: 0.17931844756862378, dphi_roll: 0.35488702059048766, dphi_yaw: 0.08519433555744, dphi_add: 0.01775987313177002, bias: 0.138829783488987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9411690144554377, inter_leg: 0.9849576221350141, stance_knee: 0.9841251492930481, swing_knee: 1.0683359413681732, stance_ankle: 0.9504593151817807, swing_ankle: 0.9221663149966594, hip_adduction: 1.0310799699292272}
    pd_gains:
      upper_body: {kp: 36.75450562397325, kd: 1.1406796291937957}
      inter_leg: {kp: 28.127796385815685, kd: 0.26230972447094875}
      stance_knee: {kp: 39.60768995180986, kd: 1.106326407965983}
      swing_knee: {kp: 2.5969365828249713, kd: 0.041455072955770875}
      stance_ankle: {kp: 34.335127969162926, kd: 0.396431112463432}
      swing_ankle: {kp: 6.708436116977848, kd: 0.41343066493419967}
      hip_adduction: {kp: 15.565749197848612, kd: 1.1693431554750429}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12722698294851342, phi_a_st: 0.04514730193390444, dphi_b: -0.16538295338756936, dphi_k_st: 0.20877019511909758, dphi_k_sw: 0.060149949197655206, dphi_a_st: 0.08303829259392204, bias: -0.27172775096850194}
      inter_leg: {phi_t_st: 0.18841686167913416, phi_il: -0.09510714315719905, phi_k_st: 0.03369487007722826, phi_k_sw: -0.14899863599750793, phi_a_st: 0.11539738118734962, dphi_il: -0.43877655887555433, bias: 0.8001719248798163}
      stance_knee: {phi_k_st: -0.08514236444841634, dphi_k_st: -0.041925470545676975, bias: 0.04666142257342504}
      swing_knee: {phi_k_sw: 0.13946922508464477, dphi_k_sw: 0.043523395281411505, bias: -0.1732099506132562}
      stance_ankle: {phi_b: 0.09357363174325857, phi_k_st: -0.02788826712477666, phi_a_st: 0.17076337549144954, phi_a_sw: 0.12785645106334112, dphi_t_st: 0.03125635469808813, dphi_il: 0.07067137472657584, dphi_k_st: -0.08429177045276386, dphi_a_st: 0.02320371398582287, dphi_a_sw: 0.03011008529941886, bias: -0.412719360247918}
      swing_ankle: {phi_a_sw: 0.05144359828258916, dphi_a_sw: 0.17810433559259323, bias: 0.02919923714390311}
      hip_adduction: {phi_a_st: 0.06138631400802304, dphi_a_st: 0.03211712880350588, phi_roll: 0.07405879923119313, phi_yaw: -0.08494223053396956, phi_add: 0.18467578161227904, dphi_roll: 0.36082279097559605, dphi_yaw: 0.09510392886012306, dphi_add: 0.02121519528945006, bias: 0.13995768296026043}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9657368355903493, inter_leg: 1.0349891720361242, stance_knee: 1.0031487238767034, swing_knee: 1.091618317545582, stance_ankle: 0.9491672825494862, swing_ankle: 0.9222172291247985, hip_adduction: 1.0418604735481323}
    pd_gains:
      upper_body: {kp: 36.740139768536956, kd: 1.1649325073937276}
      inter_leg: {kp: 28.1589811014164, kd: 0.20745825396887746}
      stance_knee: {kp: 39.61196751640244, kd: 1.1042849347635595}
      swing_knee: {kp: 2.6031465222972767, kd: 0.04497611554836496}
      stance_ankle: {kp: 34.33167847371816, kd: 0.43468287508920095}
      swing_ankle: {kp: 6.71776311264982, kd: 0.40487946003602904}
      hip_adduction: {kp: 15.563055880896458, kd: 1.1743710204553517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10073751493725598, phi_a_st: 0.054908781998897004, dphi_b: -0.19012165765399186, dphi_k_st: 0.20969689893355947, dphi_k_sw: 0.06791667279531718, dphi_a_st: 0.06486836561117948, bias: -0.2918446085744914}
      inter_leg: {phi_t_st: 0.1876184513813433, phi_il: -0.0875039272687522, phi_k_st: 0.02945051881231581, phi_k_sw: -0.1613260318847906, phi_a_st: 0.13539464038706256, dphi_il: -0.42705225468730706, bias: 0.8210578140192099}
      stance_knee: {phi_k_st: -0.08098823976229029, dphi_k_st: -0.03166322516235526, bias: 0.07991369495553416}
      swing_knee: {phi_k_sw: 0.12638014584388654, dphi_k_sw: 0.03410528601224855, bias: -0.1739958440382159}
      stance_ankle: {phi_b: 0.09569152103398104, phi_k_st: -0.019908752142641564, phi_a_st: 0.17364771086945355, phi_a_sw: 0.14496914329251961, dphi_t_st: 0.06096885844919087, dphi_il: 0.06165751632116199, dphi_k_st: -0.10064765792513392, dphi_a_st: 0.02968754576508698, dphi_a_sw: 0.04178534153518018, bias: -0.4015220391215522}
      swing_ankle: {phi_a_sw: 0.05072892586660625, dphi_a_sw: 0.18012625530314086, bias: 0.0588506425793379}
      hip_adduction: {phi_a_st: 0.04709932723330217, dphi_a_st: 0.016718510420235075, phi_roll: 0.08244240517757138, phi_yaw: -0.06451858144111497, phi_add: 0.18233909896228076, dphi_roll: 0.36635462753934256, dphi_yaw: 0.08754662894571003, dphi_add: 0.019533160816379427, bias: 0.1501960108662566}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9479338355736201, inter_leg: 1.0323898078037186, stance_knee: 1.0169201907546397, swing_knee: 1.0737585557664668, stance_ankle: 0.9609514415017605, swing_ankle: 0.9474660124394926, hip_adduction: 1.0171319196518989}
    pd_gains:
      upper_body: {kp: 36.76580386903984, kd: 1.1731595520701377}
      inter_leg: {kp: 28.15903776647105, kd: 0.24687894785136896}
      stance_knee: {kp: 39.63010846999112, kd: 1.0883454180806769}
      swing_knee: {kp: 2.6225027692440643, kd: 0.041773391863238904}
      stance_ankle: {kp: 34.32976728376109, kd: 0.39146284181249896}
      swing_ankle: {kp: 6.691750518213896, kd: 0.4363601196619588}
      hip_adduction: {kp: 15.553623762241344, kd: 1.1845585976649342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13044989869209034, phi_a_st: 0.04851482718223368, dphi_b: -0.16561115161784154, dphi_k_st: 0.21390644428210204, dphi_k_sw: 0.10924157467279698, dphi_a_st: 0.07359898485630607, bias: -0.2689477866959385}
      inter_leg: {phi_t_st: 0.2151885097067836, phi_il: -0.07767881756113769, phi_k_st: 0.0415991911859568, phi_k_sw: -0.1820713756708682, phi_a_st: 0.14440402014873152, dphi_il: -0.4088154966282707, bias: 0.8208442895236814}
      stance_knee: {phi_k_st: -0.060675768381890254, dphi_k_st: -0.03701441702159141, bias: 0.04290592830346519}
      swing_knee: {phi_k_sw: 0.14293882950231201, dphi_k_sw: 0.02727887171671426, bias: -0.1478709629091069}
      stance_ankle: {phi_b: 0.062242516857256326, phi_k_st: -0.018343516823481357, phi_a_st: 0.1570053662538598, phi_a_sw: 0.15586352213381863, dphi_t_st: 0.028238650040000486, dphi_il: 0.057198783060652125, dphi_k_st: -0.10734850103721717, dphi_a_st: 0.014305457288726906, dphi_a_sw: 0.027605907861642333, bias: -0.4061035114413893}
      swing_ankle: {phi_a_sw: 0.035150917358599675, dphi_a_sw: 0.14371676041915193, bias: 0.03048027025957813}
      hip_adduction: {phi_a_st: 0.05399555715364421, dphi_a_st: -0.025601781977482824, phi_roll: 0.08252427254914604, phi_yaw: -0.05940701138216961, phi_add: 0.19825789211767747, dphi_roll: 0.335579010552288, dphi_yaw: 0.07067696412552732, dphi_add: 0.012160449474289441, bias: 0.1356037698888451}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9434964632974362, inter_leg: 1.0473919827080076, stance_knee: 1.0118211911507209, swing_knee: 1.0672151766658227, stance_ankle: 0.9570121705868079, swing_ankle: 0.9380167874613624, hip_adduction: 1.0340228720734006}
    pd_gains:
      upper_body: {kp: 36.739160829098275, kd: 1.1479501995921404}
      inter_leg: {kp: 28.14352050966442, kd: 0.24487601183669142}
      stance_knee: {kp: 39.627668197339204, kd: 1.0906588573295255}
      swing_knee: {kp: 2.5783532383488605, kd: 0.04341041766521538}
      stance_ankle: {kp: 34.30061482340754, kd: 0.405282621484241}
      swing_ankle: {kp: 6.648671566521742, kd: 0.4264594222874971}
      hip_adduction: {kp: 15.664228718423832, kd: 1.1775294007424209}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11677560815059468, phi_a_st: 0.05229248573062272, dphi_b: -0.1783536998809753, dphi_k_st: 0.20856257394717934, dphi_k_sw: 0.07552922997535895, dphi_a_st: 0.08030798151608472, bias: -0.2342607395620814}
      inter_leg: {phi_t_st: 0.21532780612520233, phi_il: -0.07810849215024182, phi_k_st: 0.034769178884019016, phi_k_sw: -0.1478602007837947, phi_a_st: 0.1436910433895962, dphi_il: -0.425625405445238, bias: 0.8083159737691407}
      stance_knee: {phi_k_st: -0.054264280129934006, dphi_k_st: -0.02566926292256528, bias: 0.041153062933016966}
      swing_knee: {phi_k_sw: 0.11072011727599647, dphi_k_sw: 0.05987332251509484, bias: -0.15157564019035566}
      stance_ankle: {phi_b: 0.07505500893468772, phi_k_st: -0.009213098619854433, phi_a_st: 0.16040650914062762, phi_a_sw: 0.14145364234658753, dphi_t_st: 0.02316471333673264, dphi_il: 0.06518533348945735, dphi_k_st: -0.11407561795348777, dphi_a_st: 0.039131820249217665, dphi_a_sw: 0.024231374869145287, bias: -0.41707310490035066}
      swing_ankle: {phi_a_sw: 0.03969386955531669, dphi_a_sw: 0.13976514527341877, bias: -0.014158077539470572}
      hip_adduction: {phi_a_st: 0.0492355652931473, dphi_a_st: -0.01977247194749312, phi_roll: 0.058951977112627285, phi_yaw: -0.08435128663242165, phi_add: 0.18298085334772274, dphi_roll: 0.34061244925697165, dphi_yaw: 0.06811718554765966, dphi_add: 0.025122875720978214, bias: 0.13278129485740134}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9316463813983954, inter_leg: 1.0150778764135278, stance_knee: 0.9799359817027251, swing_knee: 1.0800855399802052, stance_ankle: 0.9444474845069113, swing_ankle: 0.9340525161518431, hip_adduction: 1.0418604735481323}
    pd_gains:
      upper_body: {kp: 36.74234139136189, kd: 1.1187669089684467}
      inter_leg: {kp: 28.15354329063958, kd: 0.24925948003700263}
      stance_knee: {kp: 39.61168443666078, kd: 1.112900842645104}
      swing_knee: {kp: 2.6162581431332312, kd: 0.03401214500560186}
      stance_ankle: {kp: 34.34588319627102, kd: 0.42244921813745245}
      swing_ankle: {kp: 6.71776311264982, kd: 0.40487946003602904}
      hip_adduction: {kp: 15.573635507049879, kd: 1.1743710204553517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1368584180301912, phi_a_st: 0.06404011649161319, dphi_b: -0.19012165765399186, dphi_k_st: 0.20969689893355947, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.06486836561117948, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.060767005826896314, phi_k_st: 0.03881439748994458, phi_k_sw: -0.1376113012414626, phi_a_st: 0.12529006310344484, dphi_il: -0.4011708989306413, bias: 0.8004546827323038}
      stance_knee: {phi_k_st: -0.07724387550369334, dphi_k_st: -0.05340483599228795, bias: 0.07479882063879455}
      swing_knee: {phi_k_sw: 0.12638014584388654, dphi_k_sw: 0.03410528601224855, bias: -0.2198953539091558}
      stance_ankle: {phi_b: 0.09569152103398104, phi_k_st: -0.03356187616936253, phi_a_st: 0.17364771086945355, phi_a_sw: 0.1455568835495956, dphi_t_st: 0.016327909372527576, dphi_il: 0.08678725984385396, dphi_k_st: -0.09943981177650436, dphi_a_st: 0.02968754576508698, dphi_a_sw: 0.0118934535260571, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.07225835123766479, dphi_a_sw: 0.21201410087257522, bias: 0.02799460952107206}
      hip_adduction: {phi_a_st: 0.048331774132824544, dphi_a_st: 0.009768996372776234, phi_roll: 0.07475702488360465, phi_yaw: -0.06451858144111497, phi_add: 0.1660242583368012, dphi_roll: 0.34928266392903906, dphi_yaw: 0.08754662894571003, dphi_add: 0.021866959085427434, bias: 0.1501960108662566}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9351517430960827, inter_leg: 1.042207809919668, stance_knee: 1.0200667374871744, swing_knee: 1.0870172596276135, stance_ankle: 0.9641090645887078, swing_ankle: 0.9436654494556223, hip_adduction: 1.0409852281078524}
    pd_gains:
      upper_body: {kp: 36.73692299316283, kd: 1.1461187439795912}
      inter_leg: {kp: 28.148475556019548, kd: 0.24271122806077813}
      stance_knee: {kp: 39.618809592913955, kd: 1.0906032666266716}
      swing_knee: {kp: 2.589074112761302, kd: 0.05382076274600595}
      stance_ankle: {kp: 34.306128328799225, kd: 0.38817605553261775}
      swing_ankle: {kp: 6.632771188114241, kd: 0.4216560465494125}
      hip_adduction: {kp: 15.660533611879073, kd: 1.1843681436860856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12477329756719122, phi_a_st: 0.051202802437129456, dphi_b: -0.16858225064926946, dphi_k_st: 0.21190612326945374, dphi_k_sw: 0.07167571987112961, dphi_a_st: 0.07722955829094652, bias: -0.23873541379274146}
      inter_leg: {phi_t_st: 0.2054523856407745, phi_il: -0.07845333715005721, phi_k_st: 0.028699858496281275, phi_k_sw: -0.13433052646768293, phi_a_st: 0.14044926741448568, dphi_il: -0.4180976818356213, bias: 0.8094738019483072}
      stance_knee: {phi_k_st: -0.0514218799456711, dphi_k_st: -0.02864966691156174, bias: 0.04828814279610845}
      swing_knee: {phi_k_sw: 0.1100964401451432, dphi_k_sw: 0.04184550221963766, bias: -0.15289826590541455}
      stance_ankle: {phi_b: 0.07254948434817791, phi_k_st: -0.014464559480754622, phi_a_st: 0.16014757536356522, phi_a_sw: 0.1308260208168724, dphi_t_st: 0.0343643538700206, dphi_il: 0.07011571580375602, dphi_k_st: -0.111911059413811, dphi_a_st: 0.03858773840064194, dphi_a_sw: 0.03487069980434471, bias: -0.41572111766394604}
      swing_ankle: {phi_a_sw: 0.04046581553200048, dphi_a_sw: 0.14557277677607447, bias: -0.009350930209188145}
      hip_adduction: {phi_a_st: 0.04180698833228036, dphi_a_st: -0.03019843787758116, phi_roll: 0.06306018644055912, phi_yaw: -0.08259543084916501, phi_add: 0.17004389324808145, dphi_roll: 0.34614183009694005, dphi_yaw: 0.06878968482032774, dphi_add: 0.026472807929967816, bias: 0.14624514843085998}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340781393873353, inter_leg: 0.9884258478662442, stance_knee: 1.0251086065156496, swing_knee: 1.1076896192428438, stance_ankle: 0.975180710704437, swing_ankle: 0.9215823918785342, hip_adduction: 1.0374118488077104}
    pd_gains:
      upper_body: {kp: 36.75998573203859, kd: 1.1379911859328236}
      inter_leg: {kp: 28.1642198490544, kd: 0.24565827006759874}
      stance_knee: {kp: 39.60762644005385, kd: 1.1058854771129811}
      swing_knee: {kp: 2.5996685106023696, kd: 0.05202263076798626}
      stance_ankle: {kp: 34.330638490378774, kd: 0.41266428388854476}
      swing_ankle: {kp: 6.702678183024153, kd: 0.4185482867010866}
      hip_adduction: {kp: 15.671629661088783, kd: 1.1455115669676823}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12351028014293869, phi_a_st: 0.0541659118230102, dphi_b: -0.135638368670445, dphi_k_st: 0.19702472876781615, dphi_k_sw: 0.09030588703706233, dphi_a_st: 0.059358855730852825, bias: -0.28250318790420087}
      inter_leg: {phi_t_st: 0.17475161111503154, phi_il: -0.07404371544543373, phi_k_st: 0.05449276105185629, phi_k_sw: -0.1297426897996163, phi_a_st: 0.14234201984615283, dphi_il: -0.4074620073526059, bias: 0.7751573385551099}
      stance_knee: {phi_k_st: -0.05539597835860214, dphi_k_st: -0.022969611714039675, bias: 0.052831251930493185}
      swing_knee: {phi_k_sw: 0.12177115842449615, dphi_k_sw: 0.018551162102377682, bias: -0.13855591873147038}
      stance_ankle: {phi_b: 0.08601301546737804, phi_k_st: -0.009555304755947297, phi_a_st: 0.1813217960995254, phi_a_sw: 0.1614369986805015, dphi_t_st: 0.01751726689442909, dphi_il: 0.0752098701882007, dphi_k_st: -0.09262648144436642, dphi_a_st: 0.034275059154034844, dphi_a_sw: 0.02651963579443088, bias: -0.3897455147191552}
      swing_ankle: {phi_a_sw: 0.02579641050436631, dphi_a_sw: 0.14747102748006152, bias: 0.03429118296042635}
      hip_adduction: {phi_a_st: 0.039008738483523396, dphi_a_st: 0.05442825533749312, phi_roll: 0.0695912881400473, phi_yaw: -0.07531632797843762, phi_add: 0.20013954915929363, dphi_roll: 0.3517562385727386, dphi_yaw: 0.06708138543237865, dphi_add: 0.020613812854490654, bias: 0.12430404757068376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.955974177845002, inter_leg: 1.0211479729266684, stance_knee: 1.0150446733267502, swing_knee: 1.0905579971415575, stance_ankle: 1.0461131184288348, swing_ankle: 0.9475213130479835, hip_adduction: 1.00669631242035}
    pd_gains:
      upper_body: {kp: 36.736033652649176, kd: 1.167717942702775}
      inter_leg: {kp: 28.14266773285068, kd: 0.24821328125842138}
      stance_knee: {kp: 39.609374121619304, kd: 1.0890068909296025}
      swing_knee: {kp: 2.583844938790792, kd: 0.04741935842903193}
      stance_ankle: {kp: 34.31980899941224, kd: 0.4289766210961402}
      swing_ankle: {kp: 6.641636720518596, kd: 0.41398702102828305}
      hip_adduction: {kp: 15.662146761320509, kd: 1.1743517806461998}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12822343175302273, phi_a_st: 0.06033658091389844, dphi_b: -0.15178424559396506, dphi_k_st: 0.20957999743488648, dphi_k_sw: 0.07524126507705826, dphi_a_st: 0.07640617184649752, bias: -0.224412925560253}
      inter_leg: {phi_t_st: 0.21681813273284384, phi_il: -0.0709627333930521, phi_k_st: 0.051297030161653406, phi_k_sw: -0.12948078488972897, phi_a_st: 0.09732327846399183, dphi_il: -0.4268437274622535, bias: 0.8071274371237023}
      stance_knee: {phi_k_st: -0.051415183474152665, dphi_k_st: -0.04198381832882787, bias: 0.07015561922261943}
      swing_knee: {phi_k_sw: 0.08193450502528077, dphi_k_sw: -0.010952285772892915, bias: -0.1558068434273447}
      stance_ankle: {phi_b: 0.05417182914566818, phi_k_st: -0.015076198007237791, phi_a_st: 0.12061255368240026, phi_a_sw: 0.15036235309190685, dphi_t_st: 0.014752689066637055, dphi_il: 0.07389420243856394, dphi_k_st: -0.10659707247887254, dphi_a_st: 0.03428793448757245, dphi_a_sw: 0.02036130903600773, bias: -0.40928833647306784}
      swing_ankle: {phi_a_sw: 0.042229393127542016, dphi_a_sw: 0.1369928009567701, bias: -0.011833382225202284}
      hip_adduction: {phi_a_st: 0.028134773601379014, dphi_a_st: -0.025195577371667385, phi_roll: 0.08474195445449235, phi_yaw: -0.11244591048389416, phi_add: 0.16970237923447004, dphi_roll: 0.33505273752156883, dphi_yaw: 0.06928541552320745, dphi_add: 0.020438238520435557, bias: 0.1382770588429883}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361980665574806, inter_leg: 1.0235117600433021, stance_knee: 1.0234748625496226, swing_knee: 1.0938592972407328, stance_ankle: 0.9907095211624686, swing_ankle: 0.9090596379766045, hip_adduction: 1.0732148865931466}
    pd_gains:
      upper_body: {kp: 36.772156002558845, kd: 1.1668292871595416}
      inter_leg: {kp: 28.159087655210296, kd: 0.25075180052079626}
      stance_knee: {kp: 39.61467398240933, kd: 1.0924213133643605}
      swing_knee: {kp: 2.6083206090723676, kd: 0.04612299855060619}
      stance_ankle: {kp: 34.3353761980776, kd: 0.4316363654546203}
      swing_ankle: {kp: 6.707509897471138, kd: 0.4163201927670289}
      hip_adduction: {kp: 15.673523681366438, kd: 1.187094783136273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12994357487008892, phi_a_st: 0.07580880497767396, dphi_b: -0.1751086413839324, dphi_k_st: 0.19840332557621343, dphi_k_sw: 0.08740944595929476, dphi_a_st: 0.053259432074403014, bias: -0.2848029506197134}
      inter_leg: {phi_t_st: 0.19626218652479965, phi_il: -0.0730495949255696, phi_k_st: 0.07678631931471702, phi_k_sw: -0.18214824815841768, phi_a_st: 0.1383538482083639, dphi_il: -0.39625512505852256, bias: 0.7760439842642984}
      stance_knee: {phi_k_st: -0.06491097750692125, dphi_k_st: -0.04553185163159906, bias: 0.07548375513335949}
      swing_knee: {phi_k_sw: 0.13050042137652737, dphi_k_sw: -0.0122217547969426, bias: -0.16870964366844612}
      stance_ankle: {phi_b: 0.07878084207158183, phi_k_st: -0.009475562605044882, phi_a_st: 0.15994488935837647, phi_a_sw: 0.16165127151477524, dphi_t_st: 0.007990088964192087, dphi_il: 0.06431067761300627, dphi_k_st: -0.11675185180175575, dphi_a_st: 0.013755280235649566, dphi_a_sw: 0.021365869081965826, bias: -0.3864932267801514}
      swing_ankle: {phi_a_sw: 0.07641948636529625, dphi_a_sw: 0.14325904926359706, bias: 0.04370843684348765}
      hip_adduction: {phi_a_st: 0.02444502613140318, dphi_a_st: 0.009983353919508378, phi_roll: 0.07195894612871949, phi_yaw: -0.05764093283468067, phi_add: 0.2008098346160033, dphi_roll: 0.3734227646640222, dphi_yaw: 0.0796865737774799, dphi_add: 0.018416543374952764, bias: 0.12018831157613227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9659275663612009, inter_leg: 1.036460963590835, stance_knee: 1.0132278992334898, swing_knee: 1.0850499439496875, stance_ankle: 0.961282623424445, swing_ankle: 0.9346229396162141, hip_adduction: 1.0573023789601794}
    pd_gains:
      upper_body: {kp: 36.75466505915732, kd: 1.165397360550223}
      inter_leg: {kp: 28.145652261067447, kd: 0.266992725610018}
      stance_knee: {kp: 39.60453321743538, kd: 1.1039933846125836}
      swing_knee: {kp: 2.591795741329544, kd: 0.04289054230083793}
      stance_ankle: {kp: 34.322887415322704, kd: 0.40704073223397375}
      swing_ankle: {kp: 6.7043051492681975, kd: 0.4173252539945459}
      hip_adduction: {kp: 15.521335362382473, kd: 1.1522287414774388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12066098722108273, phi_a_st: 0.05756038903971773, dphi_b: -0.17398891411710496, dphi_k_st: 0.14187944494374718, dphi_k_sw: 0.06497440331259768, dphi_a_st: 0.07849714370019993, bias: -0.2722887137944052}
      inter_leg: {phi_t_st: 0.18430280066253157, phi_il: -0.07722056535203384, phi_k_st: 0.05965197755135998, phi_k_sw: -0.12545149603650738, phi_a_st: 0.11478768337470137, dphi_il: -0.3959965323060174, bias: 0.8105064683641777}
      stance_knee: {phi_k_st: -0.03634431233513474, dphi_k_st: -0.038306992946005015, bias: 0.07220015263096871}
      swing_knee: {phi_k_sw: 0.11869361472440218, dphi_k_sw: 0.02646241350075905, bias: -0.22555531510464838}
      stance_ankle: {phi_b: 0.08960788122481649, phi_k_st: -0.025626547048965317, phi_a_st: 0.16695011418024572, phi_a_sw: 0.14453192155180358, dphi_t_st: 0.05260658989969214, dphi_il: 0.07702127722828744, dphi_k_st: -0.09094659488792614, dphi_a_st: 0.03787733966696783, dphi_a_sw: 0.03440902617930155, bias: -0.4017297704900282}
      swing_ankle: {phi_a_sw: 0.04933648177640127, dphi_a_sw: 0.13192219471724703, bias: 0.01212934140543228}
      hip_adduction: {phi_a_st: 0.04746306989704707, dphi_a_st: 0.006153022824568833, phi_roll: 0.09588243521723566, phi_yaw: -0.09473860194206254, phi_add: 0.1752981190511073, dphi_roll: 0.3514263578737742, dphi_yaw: 0.058494727293758736, dphi_add: 0.01756636008286175, bias: 0.13806779996975277}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354535091823895, inter_leg: 1.0268177001880179, stance_knee: 1.02059599806802, swing_knee: 1.0764525590601566, stance_ankle: 0.9877637847818018, swing_ankle: 0.8765707034944611, hip_adduction: 1.0203668194662987}
    pd_gains:
      upper_body: {kp: 36.76580439699914, kd: 1.1601145068431071}
      inter_leg: {kp: 28.147799069736706, kd: 0.20184018701063397}
      stance_knee: {kp: 39.62198068527113, kd: 1.088267553478656}
      swing_knee: {kp: 2.6131291093692353, kd: 0.03869188646789086}
      stance_ankle: {kp: 34.33550880822915, kd: 0.42994452893566365}
      swing_ankle: {kp: 6.716361402958928, kd: 0.43104849323768074}
      hip_adduction: {kp: 15.666568835979335, kd: 1.1721997747654884}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13153027348424817, phi_a_st: 0.0503095312145131, dphi_b: -0.13648961064481382, dphi_k_st: 0.1995305262426748, dphi_k_sw: 0.1055887241001236, dphi_a_st: 0.05554192883985966, bias: -0.29271832456478536}
      inter_leg: {phi_t_st: 0.18579550291603333, phi_il: -0.08568861787073119, phi_k_st: 0.05770263597640953, phi_k_sw: -0.12738375661130627, phi_a_st: 0.12976631484591966, dphi_il: -0.4170056318338801, bias: 0.7686680305918429}
      stance_knee: {phi_k_st: -0.06593223691329482, dphi_k_st: -0.035462748291972795, bias: 0.08095763906467277}
      swing_knee: {phi_k_sw: 0.13808280247556382, dphi_k_sw: 0.0248108053811457, bias: -0.14865952147315334}
      stance_ankle: {phi_b: 0.0862777872676165, phi_k_st: -0.03560921165998093, phi_a_st: 0.1273614428367351, phi_a_sw: 0.14777432293040696, dphi_t_st: 0.03212390025997576, dphi_il: 0.08186886903004136, dphi_k_st: -0.1048354882231113, dphi_a_st: 0.013124145923559911, dphi_a_sw: 0.03700817413631595, bias: -0.41872390136161247}
      swing_ankle: {phi_a_sw: 0.049173905718877586, dphi_a_sw: 0.13218982466802445, bias: 0.019861426575793276}
      hip_adduction: {phi_a_st: 0.06204771993388962, dphi_a_st: 0.02250145267356225, phi_roll: 0.06846097802801597, phi_yaw: -0.07558133799687028, phi_add: 0.1970278771091778, dphi_roll: 0.33666867161463193, dphi_yaw: 0.07363055359350723, dphi_add: 0.009311578555550806, bias: 0.1255971162227307}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327308103379295, inter_leg: 1.0427235168704116, stance_knee: 0.9994374096399745, swing_knee: 1.1052348529573375, stance_ankle: 0.9480473207017172, swing_ankle: 0.9040014818565257, hip_adduction: 1.0715829204325278}
    pd_gains:
      upper_body: {kp: 36.74812929850528, kd: 1.1663547927137576}
      inter_leg: {kp: 28.153567984201214, kd: 0.24435547074666492}
      stance_knee: {kp: 39.62534887918356, kd: 1.109144565231033}
      swing_knee: {kp: 2.592353868037587, kd: 0.04044211874168746}
      stance_ankle: {kp: 34.33162165847946, kd: 0.41328190649406554}
      swing_ankle: {kp: 6.706932984811727, kd: 0.4182903475699303}
      hip_adduction: {kp: 15.681108345209607, kd: 1.1699346956552763}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1255043566388643, phi_a_st: 0.06941501926592904, dphi_b: -0.1915735584840665, dphi_k_st: 0.18582323247010418, dphi_k_sw: 0.09095157416798155, dphi_a_st: 0.06774791418236885, bias: -0.2856971403796377}
      inter_leg: {phi_t_st: 0.18553147046068888, phi_il: -0.08708783455432688, phi_k_st: 0.07662524767092622, phi_k_sw: -0.14084996094078872, phi_a_st: 0.1767946158640379, dphi_il: -0.4028979907881849, bias: 0.7736041157397685}
      stance_knee: {phi_k_st: -0.053941436623223815, dphi_k_st: -0.03482707600910145, bias: 0.0757378724007592}
      swing_knee: {phi_k_sw: 0.12961851790840873, dphi_k_sw: 0.020684468646987704, bias: -0.14702888732183203}
      stance_ankle: {phi_b: 0.07988216127762574, phi_k_st: -0.013022184745914558, phi_a_st: 0.16951497222642906, phi_a_sw: 0.15027300871536192, dphi_t_st: 0.026324444247329555, dphi_il: 0.06066555227061585, dphi_k_st: -0.13381579673257096, dphi_a_st: 0.027521620088498615, dphi_a_sw: 0.025395009942242284, bias: -0.37909304854729564}
      swing_ankle: {phi_a_sw: 0.061129747038855604, dphi_a_sw: 0.13802705381549302, bias: 0.036962366701700555}
      hip_adduction: {phi_a_st: 0.04358285253089229, dphi_a_st: 0.006650507561964996, phi_roll: 0.09967463910223112, phi_yaw: -0.06176266013619311, phi_add: 0.2004583174301323, dphi_roll: 0.3509815053998469, dphi_yaw: 0.07681104010431913, dphi_add: 0.014943877668277575, bias: 0.12260656724101769}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412386881869722, inter_leg: 1.0094520120854615, stance_knee: 0.9902349169652189, swing_knee: 1.0946446376743852, stance_ankle: 0.9863472239248143, swing_ankle: 0.9352124050179144, hip_adduction: 1.0264753857860223}
    pd_gains:
      upper_body: {kp: 36.736525042835616, kd: 1.1566935306000368}
      inter_leg: {kp: 28.125187012718197, kd: 0.25257676151472047}
      stance_knee: {kp: 39.60774073536134, kd: 1.073908774673366}
      swing_knee: {kp: 2.6004732733223532, kd: 0.05720080235416978}
      stance_ankle: {kp: 34.32749858939461, kd: 0.42661079336473534}
      swing_ankle: {kp: 6.707347625083407, kd: 0.403500255504458}
      hip_adduction: {kp: 15.675081323031266, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11708128703066682, phi_a_st: 0.050821670677966516, dphi_b: -0.13446122057130638, dphi_k_st: 0.1904370225377348, dphi_k_sw: 0.07014696537911193, dphi_a_st: 0.06599606071486726, bias: -0.28421419780016066}
      inter_leg: {phi_t_st: 0.19968211560856722, phi_il: -0.07001875807650164, phi_k_st: 0.037026909421761386, phi_k_sw: -0.1715968199694812, phi_a_st: 0.13429326732782823, dphi_il: -0.4317077374299123, bias: 0.8130527048402655}
      stance_knee: {phi_k_st: -0.05836332064930798, dphi_k_st: -0.028800651575345317, bias: 0.07065971455887501}
      swing_knee: {phi_k_sw: 0.1395978931418295, dphi_k_sw: 0.02000297400217106, bias: -0.1487785904619532}
      stance_ankle: {phi_b: 0.08638241552513796, phi_k_st: -0.02469316748334511, phi_a_st: 0.1322066428017812, phi_a_sw: 0.13900557934164284, dphi_t_st: 0.009051050879126736, dphi_il: 0.07606114724906726, dphi_k_st: -0.11541200674255864, dphi_a_st: 0.028915012051595915, dphi_a_sw: 0.018569676429519896, bias: -0.40987721699435026}
      swing_ankle: {phi_a_sw: 0.029799999955865592, dphi_a_sw: 0.1417337287053672, bias: 0.03322480512201277}
      hip_adduction: {phi_a_st: 0.021781625901758292, dphi_a_st: 0.043302538645377725, phi_roll: 0.0977933685539405, phi_yaw: -0.07977940823495938, phi_add: 0.1828753945610705, dphi_roll: 0.37881116661241404, dphi_yaw: 0.07589777842141762, dphi_add: 0.011751601639144358, bias: 0.13597116672326226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957598979907036, inter_leg: 0.9832103246662708, stance_knee: 1.01134080094195, swing_knee: 1.0884584745915027, stance_ankle: 0.9519079881527994, swing_ankle: 0.9186839335786292, hip_adduction: 1.0335430542801025}
    pd_gains:
      upper_body: {kp: 36.765378543291604, kd: 1.1473818266007934}
      inter_leg: {kp: 28.149174512047885, kd: 0.2377581905742571}
      stance_knee: {kp: 39.60996850952232, kd: 1.0970759049979748}
      swing_knee: {kp: 2.5760626739567396, kd: 0.02891943355049425}
      stance_ankle: {kp: 34.327094000619795, kd: 0.4320353730298728}
      swing_ankle: {kp: 6.708248288480025, kd: 0.4085158630505425}
      hip_adduction: {kp: 15.553661306689582, kd: 1.168609369761716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1171185606997849, phi_a_st: 0.048800698699764604, dphi_b: -0.19484852588036963, dphi_k_st: 0.13553039800743016, dphi_k_sw: 0.06636521613750405, dphi_a_st: 0.07751436732584645, bias: -0.25320061240117336}
      inter_leg: {phi_t_st: 0.17739443283603118, phi_il: -0.09022638985718069, phi_k_st: 0.05937624771338193, phi_k_sw: -0.11841836168383413, phi_a_st: 0.12161376782629851, dphi_il: -0.4141530340567627, bias: 0.8082966172525815}
      stance_knee: {phi_k_st: -0.07940592895900085, dphi_k_st: -0.03013932848151892, bias: 0.06934167530049737}
      swing_knee: {phi_k_sw: 0.13142495176417254, dphi_k_sw: 0.03859265259918106, bias: -0.16828850687506133}
      stance_ankle: {phi_b: 0.07539872738434104, phi_k_st: -0.02649214633347333, phi_a_st: 0.17969089549502631, phi_a_sw: 0.12598690964171533, dphi_t_st: 0.04053246265551814, dphi_il: 0.07856184298860132, dphi_k_st: -0.09176148835161073, dphi_a_st: 0.01973350809226943, dphi_a_sw: 0.019075075025443377, bias: -0.3988665669215904}
      swing_ankle: {phi_a_sw: 0.04191421646186618, dphi_a_sw: 0.20478700939956201, bias: 0.02124364090026578}
      hip_adduction: {phi_a_st: 0.05044308218218648, dphi_a_st: 0.032359823103521486, phi_roll: 0.07271887311038165, phi_yaw: -0.0827967976071943, phi_add: 0.18764217140897335, dphi_roll: 0.3421770459947119, dphi_yaw: 0.1042597821434198, dphi_add: 0.013508060517424574, bias: 0.14903173216221752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9578756353658918, inter_leg: 0.9992610683738987, stance_knee: 0.9991940485696181, swing_knee: 1.0789167651689506, stance_ankle: 0.9947875321633083, swing_ankle: 0.9368693758509032, hip_adduction: 1.0248534405633964}
    pd_gains:
      upper_body: {kp: 36.73723846393036, kd: 1.1493079850211736}
      inter_leg: {kp: 28.14338473911482, kd: 0.25936177853623077}
      stance_knee: {kp: 39.618944253323505, kd: 1.0728677770634358}
      swing_knee: {kp: 2.5848744534945123, kd: 0.04279465939551239}
      stance_ankle: {kp: 34.324917526162444, kd: 0.41254796790690645}
      swing_ankle: {kp: 6.714480690075614, kd: 0.4255471412573164}
      hip_adduction: {kp: 15.57068459635364, kd: 1.1814727462811334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12205250580075751, phi_a_st: 0.04383018843106701, dphi_b: -0.18771543526105278, dphi_k_st: 0.2158374592813465, dphi_k_sw: 0.07567325676298878, dphi_a_st: 0.033009691135619065, bias: -0.29135332987142515}
      inter_leg: {phi_t_st: 0.2321879534168362, phi_il: -0.06048448412180367, phi_k_st: 0.032631571866405744, phi_k_sw: -0.14073950365391905, phi_a_st: 0.1165510751328703, dphi_il: -0.39646538163711686, bias: 0.7767734755268151}
      stance_knee: {phi_k_st: -0.07639918935219561, dphi_k_st: -0.06601244472904907, bias: 0.07781967431859962}
      swing_knee: {phi_k_sw: 0.14407457874544818, dphi_k_sw: 0.01945543317765908, bias: -0.2370682609896889}
      stance_ankle: {phi_b: 0.0904181629124751, phi_k_st: -0.029209904056680582, phi_a_st: 0.16875015370131216, phi_a_sw: 0.14014807082743325, dphi_t_st: 0.031681071346219454, dphi_il: 0.06021346230800068, dphi_k_st: -0.1020814640163677, dphi_a_st: 0.014638501603828818, dphi_a_sw: 0.021072344987229322, bias: -0.38346100998200866}
      swing_ankle: {phi_a_sw: 0.039223727144112805, dphi_a_sw: 0.19742330404801392, bias: 0.049849169741335485}
      hip_adduction: {phi_a_st: 0.04073297364904843, dphi_a_st: 0.0005713965980215993, phi_roll: 0.06150798878645412, phi_yaw: -0.054434902914825174, phi_add: 0.1984590685236461, dphi_roll: 0.3506431024715653, dphi_yaw: 0.07781637771464717, dphi_add: 0.0064336539981205325, bias: 0.11227790961823915}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9692854133892588, inter_leg: 1.0455453965566952, stance_knee: 1.0073891437622042, swing_knee: 1.096416224053154, stance_ankle: 0.9519667032912084, swing_ankle: 0.9030076861899518, hip_adduction: 1.032031403493958}
    pd_gains:
      upper_body: {kp: 36.73385767925798, kd: 1.1544145567009647}
      inter_leg: {kp: 28.155510347698115, kd: 0.2155393199594214}
      stance_knee: {kp: 39.61623427185897, kd: 1.107341102325831}
      swing_knee: {kp: 2.6035659591334674, kd: 0.04044954324464066}
      stance_ankle: {kp: 34.32636510240276, kd: 0.40248398078112446}
      swing_ankle: {kp: 6.701222569053952, kd: 0.39984780685885546}
      hip_adduction: {kp: 15.567138565901898, kd: 1.1343583307983947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.108637548214703, phi_a_st: 0.0444626327378731, dphi_b: -0.17911805911294104, dphi_k_st: 0.1855290552000706, dphi_k_sw: 0.06223022515091271, dphi_a_st: 0.06160175641105611, bias: -0.2927393936314742}
      inter_leg: {phi_t_st: 0.19102666747207717, phi_il: -0.07857612137175937, phi_k_st: 0.028028017999454716, phi_k_sw: -0.12308334517728141, phi_a_st: 0.13791288159831863, dphi_il: -0.4204106280905012, bias: 0.8264930710386247}
      stance_knee: {phi_k_st: -0.04219358932579908, dphi_k_st: -0.026419346492797806, bias: 0.08500571306424569}
      swing_knee: {phi_k_sw: 0.11770908809101059, dphi_k_sw: 0.04980333105887222, bias: -0.15179691185026847}
      stance_ankle: {phi_b: 0.0928924583194344, phi_k_st: -0.023686181913078787, phi_a_st: 0.1527748991567385, phi_a_sw: 0.14427792098021697, dphi_t_st: 0.06546311121557191, dphi_il: 0.06412559004787964, dphi_k_st: -0.0771082922843494, dphi_a_st: 0.035053657348768655, dphi_a_sw: 0.03284131404005616, bias: -0.39521610278237096}
      swing_ankle: {phi_a_sw: 0.057201138236366224, dphi_a_sw: 0.13645773078870319, bias: 0.05126472156298668}
      hip_adduction: {phi_a_st: 0.04430658672467399, dphi_a_st: 0.019110720225225333, phi_roll: 0.07545963442192764, phi_yaw: -0.07849723883764105, phi_add: 0.17880515073888884, dphi_roll: 0.34121684180866935, dphi_yaw: 0.07919699783417282, dphi_add: 0.015875589630553327, bias: 0.11955145309396374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148161004148232, inter_leg: 0.9904259500562157, stance_knee: 1.0134988627088608, swing_knee: 1.0821739823313645, stance_ankle: 0.9806330742161856, swing_ankle: 0.9440813995430984, hip_adduction: 1.0261707161057523}
    pd_gains:
      upper_body: {kp: 36.74579414835342, kd: 1.124376627580608}
      inter_leg: {kp: 28.133033263449555, kd: 0.21810572843326684}
      stance_knee: {kp: 39.61719470635214, kd: 1.0798622690676256}
      swing_knee: {kp: 2.6136054908746265, kd: 0.042079231182765534}
      stance_ankle: {kp: 34.328504031393635, kd: 0.420494403657369}
      swing_ankle: {kp: 6.697164904002321, kd: 0.4060965815756641}
      hip_adduction: {kp: 15.655526476105589, kd: 1.1978386301682076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12561014725647868, phi_a_st: 0.07449755865483987, dphi_b: -0.152289111027943, dphi_k_st: 0.20554919014680934, dphi_k_sw: 0.07331221288819277, dphi_a_st: 0.055587164256659015, bias: -0.2646556030771833}
      inter_leg: {phi_t_st: 0.20575322964065879, phi_il: -0.10252470267638726, phi_k_st: 0.040255847726176144, phi_k_sw: -0.17956733312528708, phi_a_st: 0.10257083467857923, dphi_il: -0.4349846876992099, bias: 0.8077106089817018}
      stance_knee: {phi_k_st: -0.06874078351524032, dphi_k_st: -0.02769035862906701, bias: 0.06688960947005303}
      swing_knee: {phi_k_sw: 0.08502551278562474, dphi_k_sw: -0.003897211321671156, bias: -0.18903229299557253}
      stance_ankle: {phi_b: 0.10206175777750665, phi_k_st: -0.020943664457758207, phi_a_st: 0.12675165505843977, phi_a_sw: 0.1439652206521889, dphi_t_st: 0.03483330542513909, dphi_il: 0.0634792689820196, dphi_k_st: -0.09303742079453024, dphi_a_st: 0.033813777353290574, dphi_a_sw: 0.023560368498613506, bias: -0.40359185962919386}
      swing_ankle: {phi_a_sw: 0.05031846958719564, dphi_a_sw: 0.12920570836124368, bias: 0.046419699766903785}
      hip_adduction: {phi_a_st: 0.03714999091704241, dphi_a_st: 0.013145271215394237, phi_roll: 0.08938434031031853, phi_yaw: -0.07956595150674248, phi_add: 0.19970381483237057, dphi_roll: 0.4006174627452935, dphi_yaw: 0.07955855713907836, dphi_add: 0.025676085341518728, bias: 0.1263858220772155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9704304514916005, inter_leg: 1.0359213203235949, stance_knee: 1.008532860929952, swing_knee: 1.08793611133093, stance_ankle: 0.9534223562431617, swing_ankle: 0.9008008094857086, hip_adduction: 1.0417100673741218}
    pd_gains:
      upper_body: {kp: 36.740385020933914, kd: 1.1622491706787577}
      inter_leg: {kp: 28.164296450499716, kd: 0.2060579353233336}
      stance_knee: {kp: 39.61276886923612, kd: 1.1090900758652154}
      swing_knee: {kp: 2.605228558499586, kd: 0.04908177571304378}
      stance_ankle: {kp: 34.330968210426846, kd: 0.40143710843984576}
      swing_ankle: {kp: 6.696195281179276, kd: 0.4037932392748769}
      hip_adduction: {kp: 15.5674159889331, kd: 1.1448724610695034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10972828313346193, phi_a_st: 0.05531619153535279, dphi_b: -0.1814852893741358, dphi_k_st: 0.1931535632128573, dphi_k_sw: 0.06280740936179499, dphi_a_st: 0.06727788012302739, bias: -0.2908457168565594}
      inter_leg: {phi_t_st: 0.19309274872417587, phi_il: -0.09201233462385436, phi_k_st: 0.03719176320702181, phi_k_sw: -0.13537429094886602, phi_a_st: 0.13498478757340304, dphi_il: -0.4295769637325769, bias: 0.816477674760606}
      stance_knee: {phi_k_st: -0.04866397108876814, dphi_k_st: -0.028911317276049765, bias: 0.08663996302773648}
      swing_knee: {phi_k_sw: 0.11036884982583352, dphi_k_sw: 0.04566938258031186, bias: -0.1552679225280973}
      stance_ankle: {phi_b: 0.08951798377926211, phi_k_st: -0.02822901625044518, phi_a_st: 0.1476816259018721, phi_a_sw: 0.143896389025776, dphi_t_st: 0.055265174773684596, dphi_il: 0.059093829953605785, dphi_k_st: -0.07825271260281294, dphi_a_st: 0.028927533764543593, dphi_a_sw: 0.047981693719120394, bias: -0.39386839822379294}
      swing_ankle: {phi_a_sw: 0.04785144575025514, dphi_a_sw: 0.14419759167092347, bias: 0.05402251888961216}
      hip_adduction: {phi_a_st: 0.04901497725777597, dphi_a_st: 0.017140354467103484, phi_roll: 0.08950917814361513, phi_yaw: -0.0781074011793093, phi_add: 0.17498633900965466, dphi_roll: 0.3472734354100664, dphi_yaw: 0.07889691126046708, dphi_add: 0.016640242238745436, bias: 0.12078714982820538}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9626138328741377, inter_leg: 0.9757520810792665, stance_knee: 1.026120242026899, swing_knee: 1.0974011916859203, stance_ankle: 0.9970204371386366, swing_ankle: 0.9372030063188119, hip_adduction: 1.019636832331185}
    pd_gains:
      upper_body: {kp: 36.7311689983608, kd: 1.1561278240333484}
      inter_leg: {kp: 28.154704662113478, kd: 0.27240485313276613}
      stance_knee: {kp: 39.61857723959561, kd: 1.0764438931353264}
      swing_knee: {kp: 2.5943073757890507, kd: 0.030966915189061937}
      stance_ankle: {kp: 34.327399291159146, kd: 0.4326693826308734}
      swing_ankle: {kp: 6.70193489023365, kd: 0.40130121346030756}
      hip_adduction: {kp: 15.55692688356318, kd: 1.178973730885705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11281712427869868, phi_a_st: 0.05441353187757565, dphi_b: -0.16742455144200172, dphi_k_st: 0.21229875602186096, dphi_k_sw: 0.07355035555145492, dphi_a_st: 0.06460506553989181, bias: -0.2680223443644887}
      inter_leg: {phi_t_st: 0.18259074357984728, phi_il: -0.06717280296023126, phi_k_st: 0.02535427781411828, phi_k_sw: -0.16575572579658432, phi_a_st: 0.13392675430959927, dphi_il: -0.4493142381226587, bias: 0.8008929285916563}
      stance_knee: {phi_k_st: -0.05235851122730447, dphi_k_st: -0.055893087913153165, bias: 0.06901561353709834}
      swing_knee: {phi_k_sw: 0.11698637299471218, dphi_k_sw: 0.03674795881529145, bias: -0.17141753843924853}
      stance_ankle: {phi_b: 0.07550968676754394, phi_k_st: -0.036295270671158696, phi_a_st: 0.1350176663938094, phi_a_sw: 0.14929106389505625, dphi_t_st: 0.027994123171744784, dphi_il: 0.07571723496045636, dphi_k_st: -0.1030843256792555, dphi_a_st: 0.03593692895366365, dphi_a_sw: 0.014607585748453264, bias: -0.40491848496005023}
      swing_ankle: {phi_a_sw: 0.01781431626390073, dphi_a_sw: 0.17478032522972256, bias: 0.03162625727893452}
      hip_adduction: {phi_a_st: 0.0448958315861321, dphi_a_st: 0.043899434841775976, phi_roll: 0.07890564042406671, phi_yaw: -0.06691628701060566, phi_add: 0.18500020197861655, dphi_roll: 0.37324691975885643, dphi_yaw: 0.0915148771667936, dphi_add: 0.016030946949068245, bias: 0.12030035711441556}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9647367823806896, inter_leg: 1.0046777119407901, stance_knee: 1.0344540108038394, swing_knee: 1.0997284641053364, stance_ankle: 0.989189907448161, swing_ankle: 0.9349908853901323, hip_adduction: 1.028349228215178}
    pd_gains:
      upper_body: {kp: 36.73767821436921, kd: 1.1636584743340075}
      inter_leg: {kp: 28.157900133908356, kd: 0.25443898618403277}
      stance_knee: {kp: 39.60346143528129, kd: 1.0779259512451722}
      swing_knee: {kp: 2.585831759586087, kd: 0.03924056024318168}
      stance_ankle: {kp: 34.31555384996684, kd: 0.4268935472318755}
      swing_ankle: {kp: 6.705944714253218, kd: 0.41497824762665086}
      hip_adduction: {kp: 15.560449287770549, kd: 1.1596767564652373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11954347630908452, phi_a_st: 0.06011608782359394, dphi_b: -0.16526797012971214, dphi_k_st: 0.19398943658889023, dphi_k_sw: 0.09421729117958137, dphi_a_st: 0.06534378992182702, bias: -0.2708842171429129}
      inter_leg: {phi_t_st: 0.16906284320446432, phi_il: -0.0812971811522485, phi_k_st: 0.04224212862361058, phi_k_sw: -0.12151758790831475, phi_a_st: 0.17194823744244317, dphi_il: -0.4397862606134412, bias: 0.8093501754082488}
      stance_knee: {phi_k_st: -0.06422873661606208, dphi_k_st: -0.05300388434763372, bias: 0.07483442775311035}
      swing_knee: {phi_k_sw: 0.11837800779561256, dphi_k_sw: 0.026092299077454126, bias: -0.1582745982863073}
      stance_ankle: {phi_b: 0.07820477171337487, phi_k_st: -0.016693484118190258, phi_a_st: 0.13573923171222319, phi_a_sw: 0.13507677496334392, dphi_t_st: 0.04159601952460087, dphi_il: 0.06913682587244506, dphi_k_st: -0.08890929335846967, dphi_a_st: 0.019329900082042505, dphi_a_sw: 0.009635606429382059, bias: -0.38853430244151854}
      swing_ankle: {phi_a_sw: 0.03165409716316552, dphi_a_sw: 0.18222317532408236, bias: 0.060012886534549274}
      hip_adduction: {phi_a_st: 0.0461364567836846, dphi_a_st: 0.009427506465013542, phi_roll: 0.09772111071959451, phi_yaw: -0.08146619332109846, phi_add: 0.17901075755952953, dphi_roll: 0.3876468473316197, dphi_yaw: 0.08872369220436925, dphi_add: 0.022008653734797323, bias: 0.12488547902075733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9866305062067439, inter_leg: 0.9849496954024382, stance_knee: 1.0140821070240535, swing_knee: 1.0438957137164047, stance_ankle: 1.0401936280956212, swing_ankle: 0.9280953339018527, hip_adduction: 1.0377183538967396}
    pd_gains:
      upper_body: {kp: 36.74831868852073, kd: 1.1367935102174156}
      inter_leg: {kp: 28.130208554879765, kd: 0.2534904480010116}
      stance_knee: {kp: 39.618339462104935, kd: 1.0939220528017797}
      swing_knee: {kp: 2.5928877261518584, kd: 0.040045524527909784}
      stance_ankle: {kp: 34.33448302951912, kd: 0.38828120592933274}
      swing_ankle: {kp: 6.713976951484913, kd: 0.4088024344065907}
      hip_adduction: {kp: 15.674025798803369, kd: 1.181978811744431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11416873462361361, phi_a_st: 0.05707176185146874, dphi_b: -0.15823122808332937, dphi_k_st: 0.19857044672198776, dphi_k_sw: 0.08679880777658566, dphi_a_st: 0.0734433053727981, bias: -0.2713235171756044}
      inter_leg: {phi_t_st: 0.2310447928246222, phi_il: -0.05671187214908714, phi_k_st: 0.0347603154256321, phi_k_sw: -0.13773497563839748, phi_a_st: 0.11276806989838666, dphi_il: -0.4011741208506633, bias: 0.7805700081438223}
      stance_knee: {phi_k_st: -0.06033727935529749, dphi_k_st: -0.025284646237114475, bias: 0.0653356908339456}
      swing_knee: {phi_k_sw: 0.08036122050392774, dphi_k_sw: -4.246276456265283e-05, bias: -0.13860421121096575}
      stance_ankle: {phi_b: 0.09649352372162856, phi_k_st: -0.01784527368510651, phi_a_st: 0.13146030710603215, phi_a_sw: 0.1599901423957797, dphi_t_st: 0.05149574387109487, dphi_il: 0.08123828723849456, dphi_k_st: -0.09540798750067757, dphi_a_st: 0.021164763512417226, dphi_a_sw: 0.03459764471922364, bias: -0.397938473222006}
      swing_ankle: {phi_a_sw: 0.07683612706103655, dphi_a_sw: 0.13848014633414227, bias: 0.06089886243599815}
      hip_adduction: {phi_a_st: 0.05288133447946933, dphi_a_st: 0.034645209482944674, phi_roll: 0.09801637744515908, phi_yaw: -0.08015973438876993, phi_add: 0.192890342533173, dphi_roll: 0.36984503404026003, dphi_yaw: 0.0715783518242467, dphi_add: 0.00671446147478518, bias: 0.13667425744572081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9427432563125355, inter_leg: 1.0342429442831784, stance_knee: 1.0182668308787814, swing_knee: 1.0501563263073443, stance_ankle: 1.0313480975572833, swing_ankle: 0.9383863802467689, hip_adduction: 1.0185700102400537}
    pd_gains:
      upper_body: {kp: 36.7289322337848, kd: 1.1424065511521366}
      inter_leg: {kp: 28.120582496838317, kd: 0.24157093333009702}
      stance_knee: {kp: 39.61692355930656, kd: 1.0915773895933356}
      swing_knee: {kp: 2.5996326139602695, kd: 0.04957737781430691}
      stance_ankle: {kp: 34.33749763350071, kd: 0.39914766205949154}
      swing_ankle: {kp: 6.716923046723669, kd: 0.4226297767834279}
      hip_adduction: {kp: 15.673392640769492, kd: 1.1555943227041017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11988817430241999, phi_a_st: 0.05988579664500664, dphi_b: -0.18980761094197862, dphi_k_st: 0.19235523323343168, dphi_k_sw: 0.08523909619409034, dphi_a_st: 0.05682527669621881, bias: -0.2753030470662227}
      inter_leg: {phi_t_st: 0.23480975259949183, phi_il: -0.0631455590868955, phi_k_st: 0.05362765861727077, phi_k_sw: -0.13219320437974263, phi_a_st: 0.17068444718197362, dphi_il: -0.4135078033126222, bias: 0.77810472201612}
      stance_knee: {phi_k_st: -0.05155486692612449, dphi_k_st: -0.016849361815709268, bias: 0.06813603456124374}
      swing_knee: {phi_k_sw: 0.11663312773898296, dphi_k_sw: 0.012140225319025486, bias: -0.15147126903726027}
      stance_ankle: {phi_b: 0.10284577653259871, phi_k_st: -0.022197863225068854, phi_a_st: 0.13566716136817275, phi_a_sw: 0.14238510407418575, dphi_t_st: 0.04523509210687432, dphi_il: 0.06427848026884563, dphi_k_st: -0.09506392743404866, dphi_a_st: 0.025825267912269093, dphi_a_sw: 0.027620392918726266, bias: -0.3909679930949172}
      swing_ankle: {phi_a_sw: 0.08473408587629175, dphi_a_sw: 0.13869508348759244, bias: 0.06015437685131926}
      hip_adduction: {phi_a_st: 0.04143821831991065, dphi_a_st: 0.025720887231600313, phi_roll: 0.0823086252435069, phi_yaw: -0.0849699857251163, phi_add: 0.20320741464377545, dphi_roll: 0.3727451370441522, dphi_yaw: 0.08730723011140797, dphi_add: 0.005329149688109734, bias: 0.12300307298741328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436652338128578, inter_leg: 1.005763490008555, stance_knee: 1.0257555190072274, swing_knee: 1.084074042281568, stance_ankle: 0.9879153437141107, swing_ankle: 0.9261802568915356, hip_adduction: 1.0246347549742902}
    pd_gains:
      upper_body: {kp: 36.7472672920514, kd: 1.158498743592812}
      inter_leg: {kp: 28.143019951148847, kd: 0.20604859467844722}
      stance_knee: {kp: 39.600413073991945, kd: 1.0977430209689079}
      swing_knee: {kp: 2.604632259740293, kd: 0.05736204444395327}
      stance_ankle: {kp: 34.336255534187465, kd: 0.40000040246604507}
      swing_ankle: {kp: 6.712011511179181, kd: 0.42177548378254004}
      hip_adduction: {kp: 15.670404788561774, kd: 1.1604542144338257}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12941136004339526, phi_a_st: 0.06372861670007789, dphi_b: -0.14076091080698477, dphi_k_st: 0.21781587718005763, dphi_k_sw: 0.07201789914144831, dphi_a_st: 0.06959645878490578, bias: -0.27147318819647004}
      inter_leg: {phi_t_st: 0.17980562295071686, phi_il: -0.07635534794485863, phi_k_st: 0.04458821093781599, phi_k_sw: -0.12470991309603834, phi_a_st: 0.12939290783405694, dphi_il: -0.42540187793007855, bias: 0.8067576224912568}
      stance_knee: {phi_k_st: -0.07372279255416556, dphi_k_st: -0.02976958596270536, bias: 0.07145393616677588}
      swing_knee: {phi_k_sw: 0.13701235049736413, dphi_k_sw: -0.00909719495455556, bias: -0.14268134647476835}
      stance_ankle: {phi_b: 0.09229749586269426, phi_k_st: -0.012905270719384047, phi_a_st: 0.14102237997261718, phi_a_sw: 0.1440135728439063, dphi_t_st: 0.020699152245406634, dphi_il: 0.07214637812765276, dphi_k_st: -0.08849003855409354, dphi_a_st: 0.03206091235482008, dphi_a_sw: 0.020395026571241478, bias: -0.40273728853298635}
      swing_ankle: {phi_a_sw: 0.037973494856152396, dphi_a_sw: 0.13810344637565042, bias: 0.009010121078050163}
      hip_adduction: {phi_a_st: 0.04350026112973203, dphi_a_st: 0.03661729836757944, phi_roll: 0.09625570633826733, phi_yaw: -0.0800138724320208, phi_add: 0.2012035896061954, dphi_roll: 0.3594271309291569, dphi_yaw: 0.07312125296382829, dphi_add: 0.012029312754265081, bias: 0.13648594439121592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9469362355754525, inter_leg: 1.0269858656852393, stance_knee: 1.0141485798000158, swing_knee: 1.0749351497413537, stance_ankle: 1.0494189661785387, swing_ankle: 0.9437864798901885, hip_adduction: 1.008308328825234}
    pd_gains:
      upper_body: {kp: 36.77045366220239, kd: 1.1689761689027764}
      inter_leg: {kp: 28.132035881797187, kd: 0.25017451392262274}
      stance_knee: {kp: 39.60743796703042, kd: 1.0888499520372368}
      swing_knee: {kp: 2.614417100071958, kd: 0.05007257134174011}
      stance_ankle: {kp: 34.329410421009975, kd: 0.42852272551248455}
      swing_ankle: {kp: 6.705398336490244, kd: 0.4175760888894783}
      hip_adduction: {kp: 15.659465709434336, kd: 1.1639791760574518}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1209880503944872, phi_a_st: 0.04020572408730159, dphi_b: -0.1594916584678339, dphi_k_st: 0.2011448091462189, dphi_k_sw: 0.06299967701487064, dphi_a_st: 0.05471645903263029, bias: -0.2907578534451077}
      inter_leg: {phi_t_st: 0.20504503200092727, phi_il: -0.08363958916266756, phi_k_st: 0.049953027770221675, phi_k_sw: -0.16784527638970972, phi_a_st: 0.10142272108487013, dphi_il: -0.42778784371380646, bias: 0.8055471394874615}
      stance_knee: {phi_k_st: -0.07112523022204062, dphi_k_st: -0.04546383051090001, bias: 0.07867226336487376}
      swing_knee: {phi_k_sw: 0.07522111353088073, dphi_k_sw: -0.00660192061662846, bias: -0.17353006643997834}
      stance_ankle: {phi_b: 0.06652310971636166, phi_k_st: -0.04544053821086022, phi_a_st: 0.124297682192495, phi_a_sw: 0.1506868123878079, dphi_t_st: 0.022522957569769096, dphi_il: 0.07575012688753398, dphi_k_st: -0.09815491992554021, dphi_a_st: 0.02601956215423872, dphi_a_sw: 0.024987302833171098, bias: -0.41290508886178445}
      swing_ankle: {phi_a_sw: 0.024677963878012923, dphi_a_sw: 0.13462669392207074, bias: 0.01576087491583026}
      hip_adduction: {phi_a_st: 0.024140304031012902, dphi_a_st: 0.03878697571496288, phi_roll: 0.07976248620624962, phi_yaw: -0.10342417981347167, phi_add: 0.1819811833771771, dphi_roll: 0.3867934995296492, dphi_yaw: 0.06525599710233056, dphi_add: 0.032910570600968914, bias: 0.13087107974059908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468732510100215, inter_leg: 1.0296031640220111, stance_knee: 1.0217682906372618, swing_knee: 1.0701391869727739, stance_ankle: 0.9519079881527994, swing_ankle: 0.9371589313232895, hip_adduction: 1.0277414854404059}
    pd_gains:
      upper_body: {kp: 36.766759058280705, kd: 1.1565539639135005}
      inter_leg: {kp: 28.14170627084707, kd: 0.24307372202684854}
      stance_knee: {kp: 39.60996850952232, kd: 1.0970759049979748}
      swing_knee: {kp: 2.5760626739567396, kd: 0.047964755966849126}
      stance_ankle: {kp: 34.331670590889175, kd: 0.4320353730298728}
      swing_ankle: {kp: 6.708248288480025, kd: 0.42929780929890904}
      hip_adduction: {kp: 15.55934166631944, kd: 1.168609369761716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12341673953335457, phi_a_st: 0.04820733471812996, dphi_b: -0.1743247317168371, dphi_k_st: 0.19884353442396346, dphi_k_sw: 0.05786355261594887, dphi_a_st: 0.07751436732584645, bias: -0.270606577110263}
      inter_leg: {phi_t_st: 0.1839880528411578, phi_il: -0.09418485101368501, phi_k_st: 0.0348554289671973, phi_k_sw: -0.14754891918336202, phi_a_st: 0.12161376782629851, dphi_il: -0.4388107888557611, bias: 0.7826179479261494}
      stance_knee: {phi_k_st: -0.07940592895900085, dphi_k_st: -0.033968347796316876, bias: 0.06934167530049737}
      swing_knee: {phi_k_sw: 0.13142495176417254, dphi_k_sw: 0.026281428422081154, bias: -0.16889266494578756}
      stance_ankle: {phi_b: 0.09491261177718077, phi_k_st: -0.00918025576267598, phi_a_st: 0.1571809385690763, phi_a_sw: 0.12598690964171533, dphi_t_st: 0.029284155230983235, dphi_il: 0.05704797536368572, dphi_k_st: -0.10349432195379596, dphi_a_st: 0.04084461117742412, dphi_a_sw: 0.019075075025443377, bias: -0.3911477909414976}
      swing_ankle: {phi_a_sw: 0.04191421646186618, dphi_a_sw: 0.17790102858887605, bias: 0.03628372367320333}
      hip_adduction: {phi_a_st: 0.05044308218218648, dphi_a_st: 0.032359823103521486, phi_roll: 0.07271887311038165, phi_yaw: -0.0827967976071943, phi_add: 0.20090197586098915, dphi_roll: 0.3387408094645565, dphi_yaw: 0.08651877010012057, dphi_add: 0.023293472556869668, bias: 0.14160659313093174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9840997671903812, inter_leg: 0.9802791057009375, stance_knee: 1.0116470181303214, swing_knee: 1.053940862396194, stance_ankle: 1.031965462097301, swing_ankle: 0.9350900780742356, hip_adduction: 1.0438493539161486}
    pd_gains:
      upper_body: {kp: 36.73398832404295, kd: 1.1444206350640542}
      inter_leg: {kp: 28.12543700330073, kd: 0.261431319526777}
      stance_knee: {kp: 39.62575952573539, kd: 1.0919520241858423}
      swing_knee: {kp: 2.591413324336434, kd: 0.04458477171781702}
      stance_ankle: {kp: 34.32922045124495, kd: 0.4010774956058663}
      swing_ankle: {kp: 6.716207525959379, kd: 0.39752339628589833}
      hip_adduction: {kp: 15.66652627353358, kd: 1.171041672402121}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11144566095368293, phi_a_st: 0.06135654243714558, dphi_b: -0.15774654260069035, dphi_k_st: 0.19179655675881074, dphi_k_sw: 0.0827758708507273, dphi_a_st: 0.08231459611816896, bias: -0.277042954702276}
      inter_leg: {phi_t_st: 0.23161425825991544, phi_il: -0.062232513704726974, phi_k_st: 0.04507278398567056, phi_k_sw: -0.13051740337201337, phi_a_st: 0.10403148467708642, dphi_il: -0.3907734766890573, bias: 0.7796084416931035}
      stance_knee: {phi_k_st: -0.06771654939502252, dphi_k_st: -0.032681653750753166, bias: 0.06660181589369098}
      swing_knee: {phi_k_sw: 0.08295362848258081, dphi_k_sw: 0.007988117562800403, bias: -0.14312300444825954}
      stance_ankle: {phi_b: 0.09538061780699791, phi_k_st: -0.023344400516250672, phi_a_st: 0.13054908144269783, phi_a_sw: 0.16222574783069302, dphi_t_st: 0.047672010195636064, dphi_il: 0.07298864762611643, dphi_k_st: -0.1047789037171007, dphi_a_st: 0.024755836506298208, dphi_a_sw: 0.016380311354317896, bias: -0.38436818935472733}
      swing_ankle: {phi_a_sw: 0.0749447146431227, dphi_a_sw: 0.14688836219922616, bias: 0.0554635082535775}
      hip_adduction: {phi_a_st: 0.04370987657447278, dphi_a_st: 0.020681538762393332, phi_roll: 0.08475908448474881, phi_yaw: -0.08028015466615872, phi_add: 0.19057471018593097, dphi_roll: 0.3662925176559086, dphi_yaw: 0.0813924349848518, dphi_add: 0.002011507767516933, bias: 0.1387885796101362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568111773320507, inter_leg: 0.9987502891856588, stance_knee: 0.9715356504136405, swing_knee: 1.08150444919928, stance_ankle: 0.9310354304889928, swing_ankle: 0.9426788787922388, hip_adduction: 1.0450438275070477}
    pd_gains:
      upper_body: {kp: 36.73925007682554, kd: 1.1563428416949337}
      inter_leg: {kp: 28.151824021143053, kd: 0.24534066508668362}
      stance_knee: {kp: 39.61014230407042, kd: 1.0910359215900394}
      swing_knee: {kp: 2.5876174396214084, kd: 0.04259536646193842}
      stance_ankle: {kp: 34.31733888248225, kd: 0.4269758424472634}
      swing_ankle: {kp: 6.717235783673024, kd: 0.41364308617908696}
      hip_adduction: {kp: 15.568438771973655, kd: 1.1751529162774894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11735215705041203, phi_a_st: 0.04193918283434302, dphi_b: -0.1927869831567265, dphi_k_st: 0.20639904267865417, dphi_k_sw: 0.07304394803790362, dphi_a_st: 0.04732020603790697, bias: -0.2507512036817529}
      inter_leg: {phi_t_st: 0.189791880889902, phi_il: -0.08407445581687698, phi_k_st: 0.042673813914411274, phi_k_sw: -0.14445592904565996, phi_a_st: 0.124611874203793, dphi_il: -0.440572635558006, bias: 0.8080501783600766}
      stance_knee: {phi_k_st: -0.07250846147735578, dphi_k_st: -0.023371626189547814, bias: 0.07386484985037128}
      swing_knee: {phi_k_sw: 0.1308252263499547, dphi_k_sw: 0.030420219439559356, bias: -0.17798186554446038}
      stance_ankle: {phi_b: 0.09694155193242451, phi_k_st: -0.02943037205890159, phi_a_st: 0.17399624694581248, phi_a_sw: 0.1495964127908325, dphi_t_st: 0.039452922199788645, dphi_il: 0.09325458878963112, dphi_k_st: -0.10533944745682486, dphi_a_st: 0.04387238970447673, dphi_a_sw: 0.01694275484635755, bias: -0.3759022757225623}
      swing_ankle: {phi_a_sw: 0.06298318436879394, dphi_a_sw: 0.18341743138925692, bias: 0.024251071670601615}
      hip_adduction: {phi_a_st: 0.05162384474973973, dphi_a_st: 0.0040125023356822175, phi_roll: 0.07344291122681067, phi_yaw: -0.06569753169154917, phi_add: 0.189668861191261, dphi_roll: 0.3887780936463287, dphi_yaw: 0.0655556480848106, dphi_add: 0.0156245136423292, bias: 0.11355464413192518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436018334969815, inter_leg: 0.9856953538832128, stance_knee: 0.9880472073660114, swing_knee: 1.0885008126405142, stance_ankle: 0.9975477671107212, swing_ankle: 0.9441725748358932, hip_adduction: 1.0263206498723887}
    pd_gains:
      upper_body: {kp: 36.7515512499564, kd: 1.1498458681996357}
      inter_leg: {kp: 28.121424251389207, kd: 0.24843721984388809}
      stance_knee: {kp: 39.6112596784874, kd: 1.0997790061993604}
      swing_knee: {kp: 2.5980322603571833, kd: 0.05646915109645053}
      stance_ankle: {kp: 34.33180774108673, kd: 0.4223087831586141}
      swing_ankle: {kp: 6.692686397078749, kd: 0.41218042434835345}
      hip_adduction: {kp: 15.555187138179253, kd: 1.1821760169571474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12161469206699856, phi_a_st: 0.0627582792960259, dphi_b: -0.19362625345609288, dphi_k_st: 0.1866463697920567, dphi_k_sw: 0.06603516535114509, dphi_a_st: 0.06911698386727078, bias: -0.271051482972359}
      inter_leg: {phi_t_st: 0.20960635207950162, phi_il: -0.053616479795522344, phi_k_st: 0.03334866341868727, phi_k_sw: -0.15251777702813787, phi_a_st: 0.1292172832683085, dphi_il: -0.4286258626419277, bias: 0.819729442027421}
      stance_knee: {phi_k_st: -0.0481944158604805, dphi_k_st: -0.05268871182034134, bias: 0.06954694838795732}
      swing_knee: {phi_k_sw: 0.12416014042117465, dphi_k_sw: 0.03852689535160156, bias: -0.1738937702179523}
      stance_ankle: {phi_b: 0.08915901991849245, phi_k_st: -0.04239890363522869, phi_a_st: 0.12780582037404836, phi_a_sw: 0.1415351541901561, dphi_t_st: 0.023966172903394384, dphi_il: 0.0697802743750706, dphi_k_st: -0.11408220131113489, dphi_a_st: 0.02160624276056569, dphi_a_sw: 0.02412577944076307, bias: -0.3885538665130249}
      swing_ankle: {phi_a_sw: 0.04974119704997511, dphi_a_sw: 0.1759836966894703, bias: 0.033103251292549096}
      hip_adduction: {phi_a_st: 0.02383208040860527, dphi_a_st: 0.043071893936469624, phi_roll: 0.0807033318510649, phi_yaw: -0.08741594820220683, phi_add: 0.18345274634518502, dphi_roll: 0.37806184031389856, dphi_yaw: 0.08772447397990522, dphi_add: 0.024154510367656878, bias: 0.13204025366498534}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9542339683464236, inter_leg: 0.989626210751301, stance_knee: 1.0255318315302473, swing_knee: 1.0460622986600536, stance_ankle: 0.9593985115375417, swing_ankle: 0.9368749371682399, hip_adduction: 1.0389704500920958}
    pd_gains:
      upper_body: {kp: 36.762039529070336, kd: 1.1391609499813515}
      inter_leg: {kp: 28.140063321296243, kd: 0.25407527729033724}
      stance_knee: {kp: 39.58849715822599, kd: 1.096908486848044}
      swing_knee: {kp: 2.595002038229155, kd: 0.04465044942012958}
      stance_ankle: {kp: 34.33338660084215, kd: 0.4064449930296555}
      swing_ankle: {kp: 6.694255472535875, kd: 0.3921504183012475}
      hip_adduction: {kp: 15.664464856229047, kd: 1.1799033600805215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1128729373486635, phi_a_st: 0.06718022648500742, dphi_b: -0.15570521126726458, dphi_k_st: 0.1448247639599673, dphi_k_sw: 0.09274381906568563, dphi_a_st: 0.0749212064680425, bias: -0.26501835427325077}
      inter_leg: {phi_t_st: 0.18349532807223595, phi_il: -0.05987704936397995, phi_k_st: 0.04286193405879987, phi_k_sw: -0.1286813331696869, phi_a_st: 0.10872510278828335, dphi_il: -0.3969620759390769, bias: 0.7831018055006141}
      stance_knee: {phi_k_st: -0.05875678528820528, dphi_k_st: -0.022057371990089655, bias: 0.04701823272566002}
      swing_knee: {phi_k_sw: 0.07330155605129185, dphi_k_sw: 0.008309904589900823, bias: -0.15944520370356463}
      stance_ankle: {phi_b: 0.08733707856420188, phi_k_st: -0.009898823742836698, phi_a_st: 0.13502724571039587, phi_a_sw: 0.16270414019329, dphi_t_st: 0.0458698795062396, dphi_il: 0.06860226055224374, dphi_k_st: -0.08783656855158627, dphi_a_st: 0.020435545725225213, dphi_a_sw: 0.026261632758238236, bias: -0.3915350026696199}
      swing_ankle: {phi_a_sw: 0.055747144803912234, dphi_a_sw: 0.1341073308495187, bias: 0.024137181334913067}
      hip_adduction: {phi_a_st: 0.050402105509272176, dphi_a_st: 0.04512188762630853, phi_roll: 0.09738277455674602, phi_yaw: -0.08459953669825013, phi_add: 0.19082441381281348, dphi_roll: 0.3631289695589086, dphi_yaw: 0.06574081939245963, dphi_add: 0.018384342081321205, bias: 0.14598093802805567}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9439490413738972, inter_leg: 1.017617101964191, stance_knee: 1.0108830844913868, swing_knee: 1.0669956173124588, stance_ankle: 0.960835191302429, swing_ankle: 0.9246079177063666, hip_adduction: 1.030340822224881}
    pd_gains:
      upper_body: {kp: 36.744364494161694, kd: 1.1529302241839938}
      inter_leg: {kp: 28.156773801604714, kd: 0.2509275217155163}
      stance_knee: {kp: 39.61422545072316, kd: 1.0846058230638576}
      swing_knee: {kp: 2.588026539148374, kd: 0.040946823426774165}
      stance_ankle: {kp: 34.31767717334095, kd: 0.41087347053186063}
      swing_ankle: {kp: 6.697121810548283, kd: 0.41009190435026494}
      hip_adduction: {kp: 15.561844159135548, kd: 1.1472208758891758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12567051147186453, phi_a_st: 0.05137175716385073, dphi_b: -0.17660734517554522, dphi_k_st: 0.19659106446412233, dphi_k_sw: 0.10052069115796615, dphi_a_st: 0.06327964789122587, bias: -0.2745213685326509}
      inter_leg: {phi_t_st: 0.1827037946702235, phi_il: -0.08496151621771908, phi_k_st: 0.04670082726857153, phi_k_sw: -0.1262886092819132, phi_a_st: 0.1664060274420375, dphi_il: -0.4228998477581951, bias: 0.7782391955297902}
      stance_knee: {phi_k_st: -0.05447861199062883, dphi_k_st: -0.04089064845321731, bias: 0.06854159080735617}
      swing_knee: {phi_k_sw: 0.12153257122844963, dphi_k_sw: 0.014615204223283267, bias: -0.14379317333935082}
      stance_ankle: {phi_b: 0.08075075868850035, phi_k_st: -0.011039974002038053, phi_a_st: 0.15270290241261011, phi_a_sw: 0.15047113856822034, dphi_t_st: 0.043526405977583726, dphi_il: 0.051375224669900035, dphi_k_st: -0.10654775550101968, dphi_a_st: 0.026447624866282743, dphi_a_sw: 0.04084660480768458, bias: -0.3816784613924033}
      swing_ankle: {phi_a_sw: 0.06643838218226407, dphi_a_sw: 0.1794051360037428, bias: 0.059078021830177796}
      hip_adduction: {phi_a_st: 0.0551692546045332, dphi_a_st: 0.0029724653290473073, phi_roll: 0.10378160498023847, phi_yaw: -0.0857784877969522, phi_add: 0.2073155694142632, dphi_roll: 0.352271515371719, dphi_yaw: 0.08904826996806169, dphi_add: 0.010169701417301705, bias: 0.12906693504274266}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957598979907036, inter_leg: 1.0349891720361242, stance_knee: 1.0031487238767034, swing_knee: 1.091618317545582, stance_ankle: 0.9551412136382229, swing_ankle: 0.9254245970089843, hip_adduction: 1.0549052991473233}
    pd_gains:
      upper_body: {kp: 36.765378543291604, kd: 1.1474002522874454}
      inter_leg: {kp: 28.140195998865767, kd: 0.20745825396887746}
      stance_knee: {kp: 39.61196751640244, kd: 1.1042849347635595}
      swing_knee: {kp: 2.6031465222972767, kd: 0.04497611554836496}
      stance_ankle: {kp: 34.33167847371816, kd: 0.4012473854804355}
      swing_ankle: {kp: 6.699092185667707, kd: 0.40518450709934484}
      hip_adduction: {kp: 15.553661306689582, kd: 1.138697588051329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1171185606997849, phi_a_st: 0.054908781998897004, dphi_b: -0.16437789712102022, dphi_k_st: 0.13553039800743016, dphi_k_sw: 0.06586847975125257, dphi_a_st: 0.07143377056506703, bias: -0.25320061240117336}
      inter_leg: {phi_t_st: 0.1876184513813433, phi_il: -0.09022638985718069, phi_k_st: 0.02945051881231581, phi_k_sw: -0.12947693063783555, phi_a_st: 0.17033613826169716, dphi_il: -0.42705225468730706, bias: 0.8082966172525815}
      stance_knee: {phi_k_st: -0.046893345703242065, dphi_k_st: -0.03141912824974488, bias: 0.05484938779435586}
      swing_knee: {phi_k_sw: 0.1168642554049098, dphi_k_sw: 0.05144133017165443, bias: -0.16828850687506133}
      stance_ankle: {phi_b: 0.07539872738434104, phi_k_st: -0.019908752142641564, phi_a_st: 0.17969089549502631, phi_a_sw: 0.14496914329251961, dphi_t_st: 0.04053246265551814, dphi_il: 0.06165751632116199, dphi_k_st: -0.07819488458845178, dphi_a_st: 0.01973350809226943, dphi_a_sw: 0.031473803279897836, bias: -0.4015220391215522}
      swing_ankle: {phi_a_sw: 0.05072892586660625, dphi_a_sw: 0.13367025911197247, bias: 0.02124364090026578}
      hip_adduction: {phi_a_st: 0.04709932723330217, dphi_a_st: 0.03559795556549698, phi_roll: 0.10266621560223123, phi_yaw: -0.10000273923018148, phi_add: 0.17342538807843716, dphi_roll: 0.3413207320591108, dphi_yaw: 0.08244226339346092, dphi_add: 0.013508060517424574, bias: 0.1184393934966247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320623791167388, inter_leg: 1.0189560576330154, stance_knee: 0.9870152863536195, swing_knee: 1.1054905328595865, stance_ankle: 1.0010283244979759, swing_ankle: 0.9375615744373236, hip_adduction: 1.0272922432401872}
    pd_gains:
      upper_body: {kp: 36.74789698177651, kd: 1.1187504381371893}
      inter_leg: {kp: 28.157907829939415, kd: 0.25488021582805015}
      stance_knee: {kp: 39.596667456872055, kd: 1.1144146882432224}
      swing_knee: {kp: 2.620488375888977, kd: 0.055258548844740886}
      stance_ankle: {kp: 34.3379143540064, kd: 0.4149523668013286}
      swing_ankle: {kp: 6.709942091078989, kd: 0.42039997562934445}
      hip_adduction: {kp: 15.674646326691098, kd: 1.1631507470332192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1310866661286511, phi_a_st: 0.06973121472052655, dphi_b: -0.18349879720638831, dphi_k_st: 0.20008693807147745, dphi_k_sw: 0.0854468190982284, dphi_a_st: 0.04157304375726776, bias: -0.24363982233724657}
      inter_leg: {phi_t_st: 0.18629463145715944, phi_il: -0.07203010040748425, phi_k_st: 0.07898628807654068, phi_k_sw: -0.1407939521621926, phi_a_st: 0.11595528470707243, dphi_il: -0.39680472423233215, bias: 0.8257670526889195}
      stance_knee: {phi_k_st: -0.05811513164180989, dphi_k_st: -0.021602636368754837, bias: 0.0549740076347538}
      swing_knee: {phi_k_sw: 0.13673707098827015, dphi_k_sw: 0.011694378151186574, bias: -0.15459502688735724}
      stance_ankle: {phi_b: 0.08847402513397205, phi_k_st: -0.009436830934033866, phi_a_st: 0.1648282349656143, phi_a_sw: 0.17312421586240886, dphi_t_st: 0.015740262415625716, dphi_il: 0.06320980566019009, dphi_k_st: -0.09266618481533098, dphi_a_st: 0.028749029287437673, dphi_a_sw: 0.02624065721498818, bias: -0.3823259195965341}
      swing_ankle: {phi_a_sw: 0.07492231169630392, dphi_a_sw: 0.1414904570241576, bias: 0.03644012102832662}
      hip_adduction: {phi_a_st: 0.039932394398543555, dphi_a_st: 0.005633151891044279, phi_roll: 0.07788714784913849, phi_yaw: -0.0620971608761446, phi_add: 0.20735810370572483, dphi_roll: 0.343362548725652, dphi_yaw: 0.06968699692229335, dphi_add: 0.014438504555093504, bias: 0.11024162307013598}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9840464983022961, inter_leg: 0.9937618429711768, stance_knee: 1.0221114464991912, swing_knee: 1.0557345929049238, stance_ankle: 1.0284182248793559, swing_ankle: 0.9296815399046109, hip_adduction: 1.0359481964047381}
    pd_gains:
      upper_body: {kp: 36.7441138675702, kd: 1.1310057441740384}
      inter_leg: {kp: 28.152131417920526, kd: 0.2393827322185367}
      stance_knee: {kp: 39.61128054312401, kd: 1.105651091819334}
      swing_knee: {kp: 2.594583489717781, kd: 0.03569511934746854}
      stance_ankle: {kp: 34.33670195192955, kd: 0.407748533236225}
      swing_ankle: {kp: 6.718639371478817, kd: 0.4024535103170783}
      hip_adduction: {kp: 15.555820946608488, kd: 1.1678084106127002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10568670666155155, phi_a_st: 0.05238868568876716, dphi_b: -0.15256865574025535, dphi_k_st: 0.19809526840910305, dphi_k_sw: 0.09925209340330975, dphi_a_st: 0.054055517873708187, bias: -0.2642039530282899}
      inter_leg: {phi_t_st: 0.22088335299613682, phi_il: -0.0861353202507845, phi_k_st: 0.030759866901456545, phi_k_sw: -0.13038553402686429, phi_a_st: 0.09854083538549463, dphi_il: -0.4156486739141266, bias: 0.7859645045849399}
      stance_knee: {phi_k_st: -0.05860802239908923, dphi_k_st: -0.026437180936517424, bias: 0.06032492079628038}
      swing_knee: {phi_k_sw: 0.15318318260751437, dphi_k_sw: 0.006523130785180815, bias: -0.17512438907030853}
      stance_ankle: {phi_b: 0.08005806074956136, phi_k_st: -0.02599447631750413, phi_a_st: 0.15843876109321126, phi_a_sw: 0.1688150162223188, dphi_t_st: 0.029713457433503922, dphi_il: 0.07281391790623297, dphi_k_st: -0.10562424840944218, dphi_a_st: 0.05146398379073816, dphi_a_sw: 0.026215910184879003, bias: -0.38346110485089263}
      swing_ankle: {phi_a_sw: 0.07582367097787947, dphi_a_sw: 0.1826668898529901, bias: 0.009792547647821155}
      hip_adduction: {phi_a_st: 0.04680701337694174, dphi_a_st: 0.026122898904253705, phi_roll: 0.09386613781177286, phi_yaw: -0.08416287159025151, phi_add: 0.19866746657880724, dphi_roll: 0.34471401130399837, dphi_yaw: 0.07525742384567882, dphi_add: 0.028220919570068892, bias: 0.1394905679906597}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9316463813983954, inter_leg: 1.0228292979201419, stance_knee: 1.0172477127043882, swing_knee: 1.0800855399802052, stance_ankle: 1.0057680455966276, swing_ankle: 0.9371589313232895, hip_adduction: 1.0277414854404059}
    pd_gains:
      upper_body: {kp: 36.743629873514884, kd: 1.1565539639135005}
      inter_leg: {kp: 28.15354329063958, kd: 0.24307372202684854}
      stance_knee: {kp: 39.6241140634104, kd: 1.112900842645104}
      swing_knee: {kp: 2.6162581431332312, kd: 0.04891965788032289}
      stance_ankle: {kp: 34.33595996684125, kd: 0.40224325134060784}
      swing_ankle: {kp: 6.706667766079828, kd: 0.42201667442334806}
      hip_adduction: {kp: 15.557112409261492, kd: 1.166284934514913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12092014964708832, phi_a_st: 0.06404011649161319, dphi_b: -0.1743247317168371, dphi_k_st: 0.14053688373722523, dphi_k_sw: 0.07810748696512618, dphi_a_st: 0.05578521192225534, bias: -0.2469071257881844}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.09418485101368501, phi_k_st: 0.03881439748994458, phi_k_sw: -0.1376113012414626, phi_a_st: 0.12549868763476377, dphi_il: -0.41681392930226013, bias: 0.7878506447765821}
      stance_knee: {phi_k_st: -0.06638973372783394, dphi_k_st: -0.033968347796316876, bias: 0.07479882063879455}
      swing_knee: {phi_k_sw: 0.1400896770786891, dphi_k_sw: 0.026281428422081154, bias: -0.16889266494578756}
      stance_ankle: {phi_b: 0.0911233967667958, phi_k_st: -0.00918025576267598, phi_a_st: 0.17946782996515667, phi_a_sw: 0.17298456426941983, dphi_t_st: 0.019739796416087477, dphi_il: 0.06181353855194697, dphi_k_st: -0.09706220719019115, dphi_a_st: 0.04084461117742412, dphi_a_sw: 0.028811356914353138, bias: -0.3815143487991311}
      swing_ankle: {phi_a_sw: 0.044380698923581596, dphi_a_sw: 0.21201410087257522, bias: 0.01152632510352294}
      hip_adduction: {phi_a_st: 0.045032073206308205, dphi_a_st: -0.0211179431469719, phi_roll: 0.09922562709018014, phi_yaw: -0.0891381571651483, phi_add: 0.20090197586098915, dphi_roll: 0.36307404888299505, dphi_yaw: 0.07173840806507782, dphi_add: 0.02218605519298452, bias: 0.11596742406889421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9419031350118741, inter_leg: 0.9838565652725693, stance_knee: 1.0263956467839275, swing_knee: 1.0893120810324763, stance_ankle: 0.9465863336804191, swing_ankle: 0.9434418078320483, hip_adduction: 1.0210653311837536}
    pd_gains:
      upper_body: {kp: 36.75820196002199, kd: 1.1696311365547332}
      inter_leg: {kp: 28.14126252414827, kd: 0.24965691360770506}
      stance_knee: {kp: 39.59948466198424, kd: 1.0745931358159544}
      swing_knee: {kp: 2.6055244841523955, kd: 0.03572945611715117}
      stance_ankle: {kp: 34.34091087515303, kd: 0.42779969573647325}
      swing_ankle: {kp: 6.711012272611183, kd: 0.424091785547249}
      hip_adduction: {kp: 15.672315495600728, kd: 1.1571496540120003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11540297060380413, phi_a_st: 0.05336715968083703, dphi_b: -0.170196576830115, dphi_k_st: 0.19256814816146617, dphi_k_sw: 0.06591119845083375, dphi_a_st: 0.06546166523727943, bias: -0.2817830759972427}
      inter_leg: {phi_t_st: 0.19364076638728303, phi_il: -0.07601980705518224, phi_k_st: 0.04660255369519394, phi_k_sw: -0.17850671572474033, phi_a_st: 0.13436770072523244, dphi_il: -0.44132150836815226, bias: 0.8128235279047358}
      stance_knee: {phi_k_st: -0.05347925436287913, dphi_k_st: -0.03369351688316067, bias: 0.07060656239040819}
      swing_knee: {phi_k_sw: 0.15362703918436738, dphi_k_sw: 0.013896923958527157, bias: -0.22981960646137417}
      stance_ankle: {phi_b: 0.07873192835266118, phi_k_st: -0.02539471116043875, phi_a_st: 0.18584195350844818, phi_a_sw: 0.14166346481505887, dphi_t_st: 0.012768198448196006, dphi_il: 0.0753274797982927, dphi_k_st: -0.10544937668803656, dphi_a_st: 0.02114668293498334, dphi_a_sw: 0.01843449300534217, bias: -0.3802239135038388}
      swing_ankle: {phi_a_sw: 0.038946824561755834, dphi_a_sw: 0.15389788345001457, bias: 0.038036764365892185}
      hip_adduction: {phi_a_st: 0.03609142933589128, dphi_a_st: 0.01354105827452664, phi_roll: 0.08911258966461862, phi_yaw: -0.08582904955231958, phi_add: 0.17696201744312606, dphi_roll: 0.3451507274950113, dphi_yaw: 0.04791894857511748, dphi_add: 0.02691758227196933, bias: 0.15471383972794547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468732510100215, inter_leg: 0.9832103246662708, stance_knee: 0.9829263095659475, swing_knee: 1.0727341689217325, stance_ankle: 0.9519079881527994, swing_ankle: 0.9453674879214145, hip_adduction: 1.0116523752523996}
    pd_gains:
      upper_body: {kp: 36.752688417284865, kd: 1.1719123947712038}
      inter_leg: {kp: 28.149174512047885, kd: 0.251375171369795}
      stance_knee: {kp: 39.6032698651141, kd: 1.0888294434721875}
      swing_knee: {kp: 2.5760626739567396, kd: 0.02891943355049425}
      stance_ankle: {kp: 34.33200842444602, kd: 0.4320353730298728}
      swing_ankle: {kp: 6.708248288480025, kd: 0.4085158630505425}
      hip_adduction: {kp: 15.55934166631944, kd: 1.168609369761716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11381909262728404, phi_a_st: 0.04820733471812996, dphi_b: -0.19484852588036963, dphi_k_st: 0.20874100925091735, dphi_k_sw: 0.06408311902007752, dphi_a_st: 0.07751436732584645, bias: -0.270606577110263}
      inter_leg: {phi_t_st: 0.17739443283603118, phi_il: -0.061985283972314696, phi_k_st: 0.0348554289671973, phi_k_sw: -0.1745068609926243, phi_a_st: 0.12161376782629851, dphi_il: -0.4388107888557611, bias: 0.81456032647709}
      stance_knee: {phi_k_st: -0.07940592895900085, dphi_k_st: -0.03013932848151892, bias: 0.06934167530049737}
      swing_knee: {phi_k_sw: 0.13142495176417254, dphi_k_sw: 0.03859265259918106, bias: -0.17718898723447452}
      stance_ankle: {phi_b: 0.09491261177718077, phi_k_st: -0.02649214633347333, phi_a_st: 0.12473004508443819, phi_a_sw: 0.15747749175669312, dphi_t_st: 0.029284155230983235, dphi_il: 0.07856184298860132, dphi_k_st: -0.10349432195379596, dphi_a_st: 0.017854285951388438, dphi_a_sw: 0.019075075025443377, bias: -0.3889001742506595}
      swing_ankle: {phi_a_sw: 0.029961322219121574, dphi_a_sw: 0.1371411265446297, bias: 0.019411117675176753}
      hip_adduction: {phi_a_st: 0.05044308218218648, dphi_a_st: 0.03642876422473412, phi_roll: 0.0744932897342404, phi_yaw: -0.10202866285107226, phi_add: 0.1723582981695039, dphi_roll: 0.38282377760578645, dphi_yaw: 0.06553127478241565, dphi_add: 0.024763490254337765, bias: 0.14160659313093174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9692919361604809, inter_leg: 1.0420902087440933, stance_knee: 1.0187636130455124, swing_knee: 1.0903595589061088, stance_ankle: 0.986362336661121, swing_ankle: 0.9524171572554685, hip_adduction: 1.0161781640978937}
    pd_gains:
      upper_body: {kp: 36.75383972637748, kd: 1.164481716099286}
      inter_leg: {kp: 28.126015045293578, kd: 0.24903119887465394}
      stance_knee: {kp: 39.61510674861694, kd: 1.0867696187370455}
      swing_knee: {kp: 2.5867878010908676, kd: 0.06452522000682345}
      stance_ankle: {kp: 34.34863877212537, kd: 0.4059177951745926}
      swing_ankle: {kp: 6.7122053805113735, kd: 0.4016349384059523}
      hip_adduction: {kp: 15.675845514407925, kd: 1.1480637536760423}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13535429536924629, phi_a_st: 0.0560234197334477, dphi_b: -0.17648704633107168, dphi_k_st: 0.1274505904562951, dphi_k_sw: 0.06682109405289728, dphi_a_st: 0.06257586368486466, bias: -0.2894827815287318}
      inter_leg: {phi_t_st: 0.17825246061238972, phi_il: -0.07834786213964841, phi_k_st: 0.028198767274189306, phi_k_sw: -0.12810320247571386, phi_a_st: 0.1316164516873707, dphi_il: -0.3948715580204777, bias: 0.8211988920213782}
      stance_knee: {phi_k_st: -0.07356991953055052, dphi_k_st: -0.04353312320285235, bias: 0.07288441900426713}
      swing_knee: {phi_k_sw: 0.07620546580807945, dphi_k_sw: 0.0020894398947364987, bias: -0.14184661415657354}
      stance_ankle: {phi_b: 0.08769906569926951, phi_k_st: -0.029486266629695192, phi_a_st: 0.15722456816044328, phi_a_sw: 0.15839767235363766, dphi_t_st: 0.054298790367688185, dphi_il: 0.08465084405617283, dphi_k_st: -0.11304800482412712, dphi_a_st: 0.01967935349036251, dphi_a_sw: 0.03647692910668273, bias: -0.405521805971009}
      swing_ankle: {phi_a_sw: 0.02804521944471794, dphi_a_sw: 0.12959945196151176, bias: 0.015337982891522014}
      hip_adduction: {phi_a_st: 0.03550343827619052, dphi_a_st: 0.053036841845188525, phi_roll: 0.07141148347017147, phi_yaw: -0.08594447752205746, phi_add: 0.18078171419390202, dphi_roll: 0.33939233405775115, dphi_yaw: 0.0791390568112155, dphi_add: 0.024647598531304372, bias: 0.10809732504194457}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9540162775390957, inter_leg: 1.0234641106126778, stance_knee: 0.9793020828165889, swing_knee: 1.077177940486367, stance_ankle: 1.0050832531018898, swing_ankle: 0.9354552696240274, hip_adduction: 1.0525622564656862}
    pd_gains:
      upper_body: {kp: 36.764755673684505, kd: 1.1497552701867721}
      inter_leg: {kp: 28.15548408787926, kd: 0.2386961698063223}
      stance_knee: {kp: 39.584366516932356, kd: 1.0988069701560905}
      swing_knee: {kp: 2.6127040353085076, kd: 0.05558144958808663}
      stance_ankle: {kp: 34.33166176865168, kd: 0.40234304655584824}
      swing_ankle: {kp: 6.701254619324481, kd: 0.42431519436588727}
      hip_adduction: {kp: 15.551376968263021, kd: 1.165371976146014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1362181003185183, phi_a_st: 0.04626191999647626, dphi_b: -0.1604911231962911, dphi_k_st: 0.21724612600218546, dphi_k_sw: 0.0802343953089701, dphi_a_st: 0.04013469457633181, bias: -0.2431776278329144}
      inter_leg: {phi_t_st: 0.20259597574228103, phi_il: -0.0931702085222961, phi_k_st: 0.034607356395189075, phi_k_sw: -0.11313837322334447, phi_a_st: 0.17488219067744282, dphi_il: -0.4152314276343072, bias: 0.8287428143491627}
      stance_knee: {phi_k_st: -0.08005851526331409, dphi_k_st: -0.060074715029774815, bias: 0.08191970742803516}
      swing_knee: {phi_k_sw: 0.12472772556543249, dphi_k_sw: 0.025121571802209253, bias: -0.16052557341623813}
      stance_ankle: {phi_b: 0.09125763372526376, phi_k_st: -0.037275862953489954, phi_a_st: 0.18171109351454856, phi_a_sw: 0.16916792541935088, dphi_t_st: 0.017804395155702063, dphi_il: 0.05505627273862278, dphi_k_st: -0.0971496288771894, dphi_a_st: 0.013284855093047245, dphi_a_sw: 0.019274485979697536, bias: -0.3869112446784639}
      swing_ankle: {phi_a_sw: 0.034774615584826966, dphi_a_sw: 0.20164208070474982, bias: 0.009852753426823216}
      hip_adduction: {phi_a_st: 0.0739263700805989, dphi_a_st: 0.004454347547555083, phi_roll: 0.10144665358518773, phi_yaw: -0.09730629538275846, phi_add: 0.15955165893466303, dphi_roll: 0.3422588141152551, dphi_yaw: 0.1003287068358541, dphi_add: 0.051825147165685814, bias: 0.10969513357236439}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9521649188783536, inter_leg: 0.9997671026053584, stance_knee: 1.023289852690363, swing_knee: 1.079843778992819, stance_ankle: 0.9990892739583396, swing_ankle: 0.9344973959550738, hip_adduction: 1.0239833165666132}
    pd_gains:
      upper_body: {kp: 36.741199826340996, kd: 1.129544544064965}
      inter_leg: {kp: 28.13777844831687, kd: 0.24635819218994603}
      stance_knee: {kp: 39.59367137504613, kd: 1.0801373965165069}
      swing_knee: {kp: 2.5952059084045573, kd: 0.04109378106352642}
      stance_ankle: {kp: 34.33396637113453, kd: 0.3981930851114642}
      swing_ankle: {kp: 6.691306741897767, kd: 0.4176090302593732}
      hip_adduction: {kp: 15.56655306112916, kd: 1.1844705893003442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12807845765358955, phi_a_st: 0.05747184444164412, dphi_b: -0.16100085445053164, dphi_k_st: 0.212559789487035, dphi_k_sw: 0.07574906582752769, dphi_a_st: 0.07361178396549312, bias: -0.2594959273285976}
      inter_leg: {phi_t_st: 0.22441314415082675, phi_il: -0.09139410396300768, phi_k_st: 0.06381475977694441, phi_k_sw: -0.12571742628770896, phi_a_st: 0.1237420068514175, dphi_il: -0.402739247373888, bias: 0.8171577774447544}
      stance_knee: {phi_k_st: -0.0607302500411265, dphi_k_st: -0.0449767509771859, bias: 0.07298051854448433}
      swing_knee: {phi_k_sw: 0.13585512158245353, dphi_k_sw: 0.03030420620335704, bias: -0.2283513270091327}
      stance_ankle: {phi_b: 0.07289339191022882, phi_k_st: -0.012170274237887404, phi_a_st: 0.16553944256292016, phi_a_sw: 0.15064448850262796, dphi_t_st: 0.04042391344025791, dphi_il: 0.06624785915144249, dphi_k_st: -0.10417411439608434, dphi_a_st: 0.024830355808659933, dphi_a_sw: 0.025960756901092782, bias: -0.4093954320838572}
      swing_ankle: {phi_a_sw: 0.06950655511014778, dphi_a_sw: 0.20022488201628205, bias: 0.026201785767892408}
      hip_adduction: {phi_a_st: 0.06636509723516346, dphi_a_st: 0.008289550180715451, phi_roll: 0.07424004146063883, phi_yaw: -0.07990490176978247, phi_add: 0.19606631531417715, dphi_roll: 0.3419173683775586, dphi_yaw: 0.07304370071589764, dphi_add: 0.023255665715229662, bias: 0.11342073980985615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369944740573811, inter_leg: 0.984820321716558, stance_knee: 0.9903688297379057, swing_knee: 1.0874400981898242, stance_ankle: 0.9679975371040476, swing_ankle: 0.9278423716647698, hip_adduction: 1.0487355824886961}
    pd_gains:
      upper_body: {kp: 36.75997579858303, kd: 1.1455266236307868}
      inter_leg: {kp: 28.148556111009114, kd: 0.23958415649963424}
      stance_knee: {kp: 39.59776509550886, kd: 1.0882837817746305}
      swing_knee: {kp: 2.605274745551129, kd: 0.025990866379569696}
      stance_ankle: {kp: 34.3282125853396, kd: 0.3998278403348636}
      swing_ankle: {kp: 6.7113508740843795, kd: 0.4196485694166593}
      hip_adduction: {kp: 15.563750407331142, kd: 1.1454809783688364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12630670007176978, phi_a_st: 0.04254614595976093, dphi_b: -0.2045917738322133, dphi_k_st: 0.13839041637993624, dphi_k_sw: 0.06424876863950235, dphi_a_st: 0.05223003695904454, bias: -0.25685807168859487}
      inter_leg: {phi_t_st: 0.1920980082574346, phi_il: -0.08952480162721321, phi_k_st: 0.051726669093732344, phi_k_sw: -0.12554480947842994, phi_a_st: 0.1239814817018773, dphi_il: -0.4410079059206473, bias: 0.7691766984156527}
      stance_knee: {phi_k_st: -0.08195792654575959, dphi_k_st: -0.045717578976004425, bias: 0.06973396516813966}
      swing_knee: {phi_k_sw: 0.12774988760155487, dphi_k_sw: 0.025848922307437575, bias: -0.1698656957412451}
      stance_ankle: {phi_b: 0.09341308038297919, phi_k_st: -0.025872198008736462, phi_a_st: 0.18041553719606546, phi_a_sw: 0.14326207806646798, dphi_t_st: 0.04972614063901017, dphi_il: 0.08399467586391861, dphi_k_st: -0.0844134049478108, dphi_a_st: 0.04090040917750093, dphi_a_sw: 0.010364304709144198, bias: -0.39095747818699644}
      swing_ankle: {phi_a_sw: 0.04565305321494456, dphi_a_sw: 0.14848355753754375, bias: 0.022129393311788766}
      hip_adduction: {phi_a_st: 0.04677627936467283, dphi_a_st: -0.0016621396958581528, phi_roll: 0.09695197566048837, phi_yaw: -0.09105588095102382, phi_add: 0.19076118288001903, dphi_roll: 0.35180898287129425, dphi_yaw: 0.05284031044347704, dphi_add: 0.0331639210661118, bias: 0.1460853746512548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412386881869722, inter_leg: 1.0036918786311941, stance_knee: 0.9902349169652189, swing_knee: 1.0664091474199304, stance_ankle: 0.9875993942693574, swing_ankle: 0.9254245970089843, hip_adduction: 1.0549052991473233}
    pd_gains:
      upper_body: {kp: 36.736525042835616, kd: 1.1566935306000368}
      inter_leg: {kp: 28.143239097174053, kd: 0.2643589437701914}
      stance_knee: {kp: 39.589516905789125, kd: 1.1058907493627392}
      swing_knee: {kp: 2.6013240181590898, kd: 0.05720080235416978}
      stance_ankle: {kp: 34.32749858939461, kd: 0.4012473854804355}
      swing_ankle: {kp: 6.701388287290226, kd: 0.4124923612877396}
      hip_adduction: {kp: 15.673818294898496, kd: 1.1501466807762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12474561188628688, phi_a_st: 0.048800698699764604, dphi_b: -0.16437789712102022, dphi_k_st: 0.21801511761893197, dphi_k_sw: 0.06636521613750405, dphi_a_st: 0.06599606071486726, bias: -0.25320061240117336}
      inter_leg: {phi_t_st: 0.1978869383389257, phi_il: -0.07001875807650164, phi_k_st: 0.04902259765650106, phi_k_sw: -0.12185698905591731, phi_a_st: 0.17033613826169716, dphi_il: -0.41982068393251226, bias: 0.8126815984841355}
      stance_knee: {phi_k_st: -0.049128899230391335, dphi_k_st: -0.03141912824974488, bias: 0.05484938779435586}
      swing_knee: {phi_k_sw: 0.1395978931418295, dphi_k_sw: 0.02000297400217106, bias: -0.1487785904619532}
      stance_ankle: {phi_b: 0.08638241552513796, phi_k_st: -0.011737391889832527, phi_a_st: 0.17856347914282616, phi_a_sw: 0.14995826641738974, dphi_t_st: 0.019269536797908413, dphi_il: 0.07606114724906726, dphi_k_st: -0.09176148835161073, dphi_a_st: 0.02984503654480846, dphi_a_sw: 0.03376441453254441, bias: -0.3988665669215904}
      swing_ankle: {phi_a_sw: 0.040970115599977666, dphi_a_sw: 0.20478700939956201, bias: 0.01689559130444335}
      hip_adduction: {phi_a_st: 0.04273204002245445, dphi_a_st: 0.03559795556549698, phi_roll: 0.10266621560223123, phi_yaw: -0.07977940823495938, phi_add: 0.18764217140897335, dphi_roll: 0.3498812774343805, dphi_yaw: 0.1042597821434198, dphi_add: 0.013508060517424574, bias: 0.13597116672326226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927503483593604, inter_leg: 1.0468064358952125, stance_knee: 1.012262152252912, swing_knee: 1.080838519078732, stance_ankle: 0.9589383655380229, swing_ankle: 0.8895944170415097, hip_adduction: 1.01503752064335}
    pd_gains:
      upper_body: {kp: 36.74260056480053, kd: 1.1519653263680425}
      inter_leg: {kp: 28.131571902881756, kd: 0.22120255568352953}
      stance_knee: {kp: 39.629126436491156, kd: 1.0845344082764563}
      swing_knee: {kp: 2.606836463307885, kd: 0.04192102040086182}
      stance_ankle: {kp: 34.33437462447877, kd: 0.4132689309403136}
      swing_ankle: {kp: 6.705111417600731, kd: 0.4326150344926258}
      hip_adduction: {kp: 15.525932219491697, kd: 1.190910227162978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.117658436843616, phi_a_st: 0.04818051126135775, dphi_b: -0.2055561144093757, dphi_k_st: 0.16258767015636555, dphi_k_sw: 0.0881722311937964, dphi_a_st: 0.08030797045672157, bias: -0.2825361263568152}
      inter_leg: {phi_t_st: 0.19651980755342124, phi_il: -0.07425620212127096, phi_k_st: 0.04562029164814841, phi_k_sw: -0.11788030508052125, phi_a_st: 0.12046920069348853, dphi_il: -0.3939637672952699, bias: 0.7743049529838937}
      stance_knee: {phi_k_st: -0.06479259582065693, dphi_k_st: -0.04028237550788541, bias: 0.053550328552633836}
      swing_knee: {phi_k_sw: 0.0716223293583442, dphi_k_sw: -0.007845718104918336, bias: -0.14361048471767424}
      stance_ankle: {phi_b: 0.08493571154880349, phi_k_st: -0.024766690530727047, phi_a_st: 0.16920888376425428, phi_a_sw: 0.1652282525684848, dphi_t_st: 0.02108186847718629, dphi_il: 0.058854265741292655, dphi_k_st: -0.08038784471217605, dphi_a_st: 0.019690001134690126, dphi_a_sw: 0.03187202678721387, bias: -0.3886682239367676}
      swing_ankle: {phi_a_sw: 0.046819554258071515, dphi_a_sw: 0.20149759229275443, bias: 0.02705653066288089}
      hip_adduction: {phi_a_st: 0.06337441939209482, dphi_a_st: -0.021808476988021235, phi_roll: 0.05100209781099686, phi_yaw: -0.10496755963838468, phi_add: 0.2030836285074349, dphi_roll: 0.36206962205318666, dphi_yaw: 0.0833588525889536, dphi_add: 0.007849496687983072, bias: 0.13266851443512523}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9502703658638973, inter_leg: 1.0164796352744596, stance_knee: 1.0211200973173775, swing_knee: 1.0827905360892236, stance_ankle: 0.9891624477315318, swing_ankle: 0.9408806639274195, hip_adduction: 1.0304491495592416}
    pd_gains:
      upper_body: {kp: 36.73761282859682, kd: 1.1636623890094897}
      inter_leg: {kp: 28.137819278429696, kd: 0.24280165447234167}
      stance_knee: {kp: 39.63591842803662, kd: 1.101460681438126}
      swing_knee: {kp: 2.582585667701266, kd: 0.042368187965597805}
      stance_ankle: {kp: 34.3338252229924, kd: 0.3888233140195359}
      swing_ankle: {kp: 6.645288452996863, kd: 0.41340671210558416}
      hip_adduction: {kp: 15.55396249062034, kd: 1.1712921297868168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1146904796725227, phi_a_st: 0.034922522561015065, dphi_b: -0.1645746503511787, dphi_k_st: 0.14204074059486088, dphi_k_sw: 0.1330637125797127, dphi_a_st: 0.05640370740110724, bias: -0.2585973495229165}
      inter_leg: {phi_t_st: 0.18077491270678894, phi_il: -0.09274401165660044, phi_k_st: 0.04412898482875767, phi_k_sw: -0.1514204234971718, phi_a_st: 0.16182325285569904, dphi_il: -0.4206652122562855, bias: 0.78837735106277}
      stance_knee: {phi_k_st: -0.06352512945197232, dphi_k_st: -0.04018722507346112, bias: 0.05788748207781285}
      swing_knee: {phi_k_sw: 0.1343724715727055, dphi_k_sw: 0.039188446664607024, bias: -0.16488376061893686}
      stance_ankle: {phi_b: 0.09392504537485835, phi_k_st: -0.004379673403145732, phi_a_st: 0.18340657782641953, phi_a_sw: 0.15657782509066057, dphi_t_st: 0.01715984738373777, dphi_il: 0.05732058231250661, dphi_k_st: -0.09911789343840877, dphi_a_st: 0.035169900116483056, dphi_a_sw: 0.023738777810520716, bias: -0.3909792664330423}
      swing_ankle: {phi_a_sw: 0.042666329064583675, dphi_a_sw: 0.19934874405501235, bias: 0.01857511864340661}
      hip_adduction: {phi_a_st: 0.03833214531284121, dphi_a_st: -0.018015478053318934, phi_roll: 0.10749261281564423, phi_yaw: -0.09620954251183389, phi_add: 0.20082846604673255, dphi_roll: 0.36652714299573297, dphi_yaw: 0.1011865103427298, dphi_add: 0.022465232865575554, bias: 0.1273911079429257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9477590847246544, inter_leg: 1.0350765902306909, stance_knee: 1.0085853916452143, swing_knee: 1.0790229103081583, stance_ankle: 0.9483933445154579, swing_ankle: 0.9523183745207279, hip_adduction: 1.0315832773648628}
    pd_gains:
      upper_body: {kp: 36.744554724097725, kd: 1.14872505108694}
      inter_leg: {kp: 28.147066428018984, kd: 0.2443034075456143}
      stance_knee: {kp: 39.62582822315526, kd: 1.0850744509298698}
      swing_knee: {kp: 2.5765864231815265, kd: 0.05493099281071097}
      stance_ankle: {kp: 34.30030239096006, kd: 0.38811887091574565}
      swing_ankle: {kp: 6.639474945634739, kd: 0.4308647876957664}
      hip_adduction: {kp: 15.665240218362268, kd: 1.1831725086693907}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12600489697539305, phi_a_st: 0.05581998138595429, dphi_b: -0.1662934019694719, dphi_k_st: 0.21185100035069526, dphi_k_sw: 0.06247938776778899, dphi_a_st: 0.07873215262303543, bias: -0.22632602154313625}
      inter_leg: {phi_t_st: 0.21647782434354648, phi_il: -0.08677998533406317, phi_k_st: 0.040450674878998304, phi_k_sw: -0.12724182617321597, phi_a_st: 0.14117127671662702, dphi_il: -0.423551624524614, bias: 0.8123865179131897}
      stance_knee: {phi_k_st: -0.0540251625623597, dphi_k_st: -0.022041097414070537, bias: 0.03519767681871878}
      swing_knee: {phi_k_sw: 0.11026095227054773, dphi_k_sw: 0.04460877182730247, bias: -0.14421820442345223}
      stance_ankle: {phi_b: 0.0800006108171589, phi_k_st: -0.01816421381749305, phi_a_st: 0.16498315869375607, phi_a_sw: 0.1473273519314357, dphi_t_st: 0.033787006384075585, dphi_il: 0.0611367484749595, dphi_k_st: -0.10811197531511714, dphi_a_st: 0.0344434654868203, dphi_a_sw: 0.020934721115714237, bias: -0.4120890180911212}
      swing_ankle: {phi_a_sw: 0.03534535388693782, dphi_a_sw: 0.14618554568849212, bias: -0.016712504306071407}
      hip_adduction: {phi_a_st: 0.04717188728068997, dphi_a_st: -0.015235420033949862, phi_roll: 0.07299803335655033, phi_yaw: -0.07285715370209796, phi_add: 0.17546323662478316, dphi_roll: 0.33969166121504607, dphi_yaw: 0.06952594367234848, dphi_add: 0.023021767366293393, bias: 0.12830827786362975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361980665574806, inter_leg: 0.9911877990743615, stance_knee: 1.0184886572382978, swing_knee: 1.106596722706031, stance_ankle: 0.9699700529059256, swing_ankle: 0.9353705362883826, hip_adduction: 1.0732148865931466}
    pd_gains:
      upper_body: {kp: 36.74088271366111, kd: 1.125951681749504}
      inter_leg: {kp: 28.13164957915746, kd: 0.2429645318661219}
      stance_knee: {kp: 39.604034305846795, kd: 1.1075961830323995}
      swing_knee: {kp: 2.593683515699482, kd: 0.03970588841103188}
      stance_ankle: {kp: 34.33725121126111, kd: 0.42976074987925983}
      swing_ankle: {kp: 6.714886142037725, kd: 0.4163201927670289}
      hip_adduction: {kp: 15.668402824416175, kd: 1.176313071442499}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12417042967122548, phi_a_st: 0.062369299851985104, dphi_b: -0.1751086413839324, dphi_k_st: 0.19840332557621343, dphi_k_sw: 0.08740944595929476, dphi_a_st: 0.0653657292866409, bias: -0.2848029506197134}
      inter_leg: {phi_t_st: 0.23409348693410428, phi_il: -0.06626238358973095, phi_k_st: 0.07678631931471702, phi_k_sw: -0.13924352540105253, phi_a_st: 0.10554685101659173, dphi_il: -0.3966517164573538, bias: 0.7760439842642984}
      stance_knee: {phi_k_st: -0.05444376745122704, dphi_k_st: -0.022159249144640115, bias: 0.05813385664121602}
      swing_knee: {phi_k_sw: 0.13050042137652737, dphi_k_sw: -0.0122217547969426, bias: -0.14858529988246796}
      stance_ankle: {phi_b: 0.09408333231728906, phi_k_st: -0.009475562605044882, phi_a_st: 0.15994488935837647, phi_a_sw: 0.16500917998907422, dphi_t_st: 0.042315131185779745, dphi_il: 0.06431067761300627, dphi_k_st: -0.12557696185344985, dphi_a_st: 0.029467163125981063, dphi_a_sw: 0.025794463586399387, bias: -0.3864932267801514}
      swing_ankle: {phi_a_sw: 0.07641948636529625, dphi_a_sw: 0.1427691859222433, bias: 0.03626285465799201}
      hip_adduction: {phi_a_st: 0.04610085340356884, dphi_a_st: 0.009983353919508378, phi_roll: 0.09153335987247303, phi_yaw: -0.08381283444366763, phi_add: 0.2008098346160033, dphi_roll: 0.3713936617857956, dphi_yaw: 0.07315516536515344, dphi_add: 0.010766314908985337, bias: 0.13571469037212533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9595998133774097, inter_leg: 1.0376043525570098, stance_knee: 1.0185411465644203, swing_knee: 1.0703905327198524, stance_ankle: 0.950353552691083, swing_ankle: 0.9329378460445484, hip_adduction: 1.0704022242819144}
    pd_gains:
      upper_body: {kp: 36.75768247715088, kd: 1.1665786812786818}
      inter_leg: {kp: 28.154951005722552, kd: 0.24138996072430274}
      stance_knee: {kp: 39.610241409440576, kd: 1.0908220181130617}
      swing_knee: {kp: 2.587369323550012, kd: 0.049190945394761494}
      stance_ankle: {kp: 34.3324300648577, kd: 0.40745384410647534}
      swing_ankle: {kp: 6.706273528150406, kd: 0.4094803152784667}
      hip_adduction: {kp: 15.675022491385723, kd: 1.1437432904279874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09223743315531813, phi_a_st: 0.05558199423081701, dphi_b: -0.1695050665019597, dphi_k_st: 0.139917225839114, dphi_k_sw: 0.06563863306791193, dphi_a_st: 0.058740336046795086, bias: -0.25258779814913424}
      inter_leg: {phi_t_st: 0.1802088318075736, phi_il: -0.07209170591986112, phi_k_st: 0.032588351303536656, phi_k_sw: -0.1197372501690206, phi_a_st: 0.13040541956333657, dphi_il: -0.3924629727682782, bias: 0.7524309082246086}
      stance_knee: {phi_k_st: -0.07952021334796304, dphi_k_st: -0.036054460690434, bias: 0.0655247453664217}
      swing_knee: {phi_k_sw: 0.10705279079134435, dphi_k_sw: 0.023797487923136577, bias: -0.1398884805757556}
      stance_ankle: {phi_b: 0.0981369259036822, phi_k_st: -0.017634923369204396, phi_a_st: 0.15734327359883102, phi_a_sw: 0.16718444030082383, dphi_t_st: 0.05518811945551013, dphi_il: 0.07781931525398399, dphi_k_st: -0.09171895289556105, dphi_a_st: 0.016108271068542533, dphi_a_sw: 0.03189162220472708, bias: -0.39872701089948964}
      swing_ankle: {phi_a_sw: 0.025368525923143724, dphi_a_sw: 0.126092504233296, bias: 0.013942829314191408}
      hip_adduction: {phi_a_st: 0.05433274124767447, dphi_a_st: 0.009767399580177352, phi_roll: 0.09252274813268865, phi_yaw: -0.0936204748229614, phi_add: 0.17951633159781685, dphi_roll: 0.3346120867447834, dphi_yaw: 0.07637485355126197, dphi_add: 0.025468492383191117, bias: 0.11575163402545323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253013103159157, inter_leg: 0.99563212651035, stance_knee: 1.0092252756048763, swing_knee: 1.0881337621579408, stance_ankle: 1.034310861742205, swing_ankle: 0.9406483709979231, hip_adduction: 1.01733136125287}
    pd_gains:
      upper_body: {kp: 36.773925438036336, kd: 1.1746240011285092}
      inter_leg: {kp: 28.14690364208492, kd: 0.2116577170223163}
      stance_knee: {kp: 39.612450735930366, kd: 1.0773654573360572}
      swing_knee: {kp: 2.6160620804166514, kd: 0.031985155022428734}
      stance_ankle: {kp: 34.333514074697526, kd: 0.4235453708746611}
      swing_ankle: {kp: 6.697317851633031, kd: 0.4161535404828939}
      hip_adduction: {kp: 15.660313440551601, kd: 1.175668431612305}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12931829989846835, phi_a_st: 0.06840058166656486, dphi_b: -0.14773195216972454, dphi_k_st: 0.19790340184354407, dphi_k_sw: 0.06346839586172813, dphi_a_st: 0.05465523661440943, bias: -0.2846738438601835}
      inter_leg: {phi_t_st: 0.204920757983585, phi_il: -0.09853512140939759, phi_k_st: 0.030985048221599157, phi_k_sw: -0.17655038826222189, phi_a_st: 0.10065553455214618, dphi_il: -0.4246419469992308, bias: 0.820539982198982}
      stance_knee: {phi_k_st: -0.08013454449869835, dphi_k_st: -0.027695222852771116, bias: 0.06621327594905224}
      swing_knee: {phi_k_sw: 0.07624838840608476, dphi_k_sw: -0.01591633148480492, bias: -0.1758695628411519}
      stance_ankle: {phi_b: 0.05939619336992441, phi_k_st: -0.04080118705682889, phi_a_st: 0.12582186618486346, phi_a_sw: 0.15689810837456009, dphi_t_st: 0.022161905468318217, dphi_il: 0.07186963770737416, dphi_k_st: -0.09130434143361268, dphi_a_st: 0.03234219152906809, dphi_a_sw: 0.02633759333847848, bias: -0.40230387087159764}
      swing_ankle: {phi_a_sw: 0.04251984237346301, dphi_a_sw: 0.13300032537002424, bias: 0.02125074907106233}
      hip_adduction: {phi_a_st: 0.03267647176814467, dphi_a_st: 0.0047604173658150626, phi_roll: 0.09209313294192742, phi_yaw: -0.07272969898775616, phi_add: 0.20985087935092891, dphi_roll: 0.3948079719708137, dphi_yaw: 0.06206346971030249, dphi_add: 0.019651434584703146, bias: 0.11690619445297785}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9710067300634146, inter_leg: 1.0199115230492872, stance_knee: 1.0066980696709613, swing_knee: 1.0675569419029165, stance_ankle: 0.9463441658765391, swing_ankle: 0.9434851640660468, hip_adduction: 1.0697435873837324}
    pd_gains:
      upper_body: {kp: 36.75899146774111, kd: 1.1372040320245282}
      inter_leg: {kp: 28.148433490828083, kd: 0.24323879351923036}
      stance_knee: {kp: 39.597500359590335, kd: 1.1062090774595437}
      swing_knee: {kp: 2.6010414632442878, kd: 0.05746570327866128}
      stance_ankle: {kp: 34.331258284708035, kd: 0.4216411300117241}
      swing_ankle: {kp: 6.70823826033645, kd: 0.4166943121630945}
      hip_adduction: {kp: 15.676152610192455, kd: 1.1624255153168914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13041283192984549, phi_a_st: 0.06409077857037061, dphi_b: -0.1730757974361304, dphi_k_st: 0.15178335779473506, dphi_k_sw: 0.04988402256798274, dphi_a_st: 0.07590596502558443, bias: -0.2546905240583302}
      inter_leg: {phi_t_st: 0.17906305821712154, phi_il: -0.07010012886123239, phi_k_st: 0.05221003590704834, phi_k_sw: -0.11681990829677655, phi_a_st: 0.1331061120763866, dphi_il: -0.40146363107733285, bias: 0.7600869577816898}
      stance_knee: {phi_k_st: -0.07932550551165983, dphi_k_st: -0.044763471575040396, bias: 0.06669414756912623}
      swing_knee: {phi_k_sw: 0.13886703533352426, dphi_k_sw: 0.007652237289623378, bias: -0.16802418882667935}
      stance_ankle: {phi_b: 0.06700180458954255, phi_k_st: -0.023844716212191884, phi_a_st: 0.1569848441208579, phi_a_sw: 0.1677636082723233, dphi_t_st: 0.048601191531615226, dphi_il: 0.07158624705601738, dphi_k_st: -0.07665039365156401, dphi_a_st: 0.028143992856441688, dphi_a_sw: 0.03867355682788688, bias: -0.39347643669138965}
      swing_ankle: {phi_a_sw: 0.03180063702450344, dphi_a_sw: 0.1965028644915612, bias: 0.019047297758021664}
      hip_adduction: {phi_a_st: 0.058493882754498246, dphi_a_st: -0.012313128944982838, phi_roll: 0.09205840569391999, phi_yaw: -0.08921438438936242, phi_add: 0.19178931635947752, dphi_roll: 0.3336378835759762, dphi_yaw: 0.08709882282357745, dphi_add: 0.009333963349377243, bias: 0.13972371820934068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9521649188783536, inter_leg: 1.0036918786311941, stance_knee: 1.00645668843794, swing_knee: 1.079843778992819, stance_ankle: 0.9990892739583396, swing_ankle: 0.9371160220522143, hip_adduction: 1.0239833165666132}
    pd_gains:
      upper_body: {kp: 36.736525042835616, kd: 1.129544544064965}
      inter_leg: {kp: 28.150190366421747, kd: 0.24635819218994603}
      stance_knee: {kp: 39.61461108253929, kd: 1.1058907493627392}
      swing_knee: {kp: 2.6013240181590898, kd: 0.05720080235416978}
      stance_ankle: {kp: 34.32749858939461, kd: 0.4011244901120596}
      swing_ankle: {kp: 6.707347625083407, kd: 0.4218139656031194}
      hip_adduction: {kp: 15.568690034762815, kd: 1.1844705893003442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12286663608470222, phi_a_st: 0.0740238749442837, dphi_b: -0.13446122057130638, dphi_k_st: 0.212559789487035, dphi_k_sw: 0.07845248985395625, dphi_a_st: 0.06599606071486726, bias: -0.28421419780016066}
      inter_leg: {phi_t_st: 0.22441314415082675, phi_il: -0.07995517447892778, phi_k_st: 0.043526072830416575, phi_k_sw: -0.13959942425355162, phi_a_st: 0.1237420068514175, dphi_il: -0.4013352045738279, bias: 0.8126815984841355}
      stance_knee: {phi_k_st: -0.07647251607365854, dphi_k_st: -0.054194598867544505, bias: 0.07298051854448433}
      swing_knee: {phi_k_sw: 0.13585512158245353, dphi_k_sw: 0.022122308486366545, bias: -0.1487785904619532}
      stance_ankle: {phi_b: 0.08950612948975177, phi_k_st: -0.012170274237887404, phi_a_st: 0.16553944256292016, phi_a_sw: 0.17204677729549497, dphi_t_st: 0.01133002568555428, dphi_il: 0.07606114724906726, dphi_k_st: -0.10417411439608434, dphi_a_st: 0.0442394867752402, dphi_a_sw: 0.03376441453254441, bias: -0.3977166629307076}
      swing_ankle: {phi_a_sw: 0.02538239651393178, dphi_a_sw: 0.1417337287053672, bias: 0.008675355673299346}
      hip_adduction: {phi_a_st: 0.04404433753707163, dphi_a_st: 0.04069190668853963, phi_roll: 0.0977933685539405, phi_yaw: -0.07990490176978247, phi_add: 0.18005281972792647, dphi_roll: 0.38881326975748015, dphi_yaw: 0.07589777842141762, dphi_add: 0.008178151775058838, bias: 0.11342073980985615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352121480344417, inter_leg: 0.9977183600152291, stance_knee: 1.0183962340221357, swing_knee: 1.0665613848626372, stance_ankle: 0.9466910414324873, swing_ankle: 0.9041312229049998, hip_adduction: 1.0098372106126314}
    pd_gains:
      upper_body: {kp: 36.72188120013082, kd: 1.165393640418893}
      inter_leg: {kp: 28.147510139607277, kd: 0.23612170933129428}
      stance_knee: {kp: 39.60400492304617, kd: 1.0783428105278792}
      swing_knee: {kp: 2.5571271310026127, kd: 0.047742380926650604}
      stance_ankle: {kp: 34.34031307743112, kd: 0.4148290291237554}
      swing_ankle: {kp: 6.70090892328724, kd: 0.41096586752383507}
      hip_adduction: {kp: 15.515715907808302, kd: 1.1844160626508815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1203798018983305, phi_a_st: 0.04141533217005033, dphi_b: -0.20369330065856006, dphi_k_st: 0.2164711896747356, dphi_k_sw: 0.07297672215544877, dphi_a_st: 0.06572850512889108, bias: -0.2874201400133674}
      inter_leg: {phi_t_st: 0.18387941998871832, phi_il: -0.11837718442091621, phi_k_st: 0.06907757581689812, phi_k_sw: -0.1242936684258301, phi_a_st: 0.14107679763505984, dphi_il: -0.4060026908647846, bias: 0.7880730524483677}
      stance_knee: {phi_k_st: -0.06050511647030104, dphi_k_st: -0.044156322035539694, bias: 0.06263000770419348}
      swing_knee: {phi_k_sw: 0.1311095907315328, dphi_k_sw: -0.005702590493645317, bias: -0.2438408786674207}
      stance_ankle: {phi_b: 0.08526660442652774, phi_k_st: -0.029798465316727044, phi_a_st: 0.16798593285233543, phi_a_sw: 0.13883250062319408, dphi_t_st: 0.017502073136535484, dphi_il: 0.06409180917817817, dphi_k_st: -0.07987110309006273, dphi_a_st: 0.028868194640401076, dphi_a_sw: 0.028027243600362853, bias: -0.38528717374694166}
      swing_ankle: {phi_a_sw: 0.07012551365571609, dphi_a_sw: 0.1964469135758865, bias: 0.05375464473637724}
      hip_adduction: {phi_a_st: 0.053584985968722555, dphi_a_st: -0.005857022828789452, phi_roll: 0.05328780327719847, phi_yaw: -0.061106039330977, phi_add: 0.20690111959414437, dphi_roll: 0.3505071477423033, dphi_yaw: 0.08866173122868601, dphi_add: 0.020505565808022784, bias: 0.1156959502855778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260313381825587, inter_leg: 0.9801626771828933, stance_knee: 0.9911063732396378, swing_knee: 1.0860348824620312, stance_ankle: 0.9669551106323759, swing_ankle: 0.9391437811769962, hip_adduction: 1.0616554731805135}
    pd_gains:
      upper_body: {kp: 36.747465902003725, kd: 1.1469169894696642}
      inter_leg: {kp: 28.137809759881815, kd: 0.2777989484952461}
      stance_knee: {kp: 39.59179709222048, kd: 1.1101900803080746}
      swing_knee: {kp: 2.6218393378289875, kd: 0.04915901772018595}
      stance_ankle: {kp: 34.32040414947134, kd: 0.40455738469675284}
      swing_ankle: {kp: 6.684855813430203, kd: 0.41751339089649936}
      hip_adduction: {kp: 15.5165561132963, kd: 1.1404669315473828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12553488250740108, phi_a_st: 0.050788935202067474, dphi_b: -0.19740176016211713, dphi_k_st: 0.20734298928043693, dphi_k_sw: 0.06877736903400886, dphi_a_st: 0.080744509357898, bias: -0.2810195988357082}
      inter_leg: {phi_t_st: 0.19089326314727867, phi_il: -0.07302266420423778, phi_k_st: 0.06065261214391335, phi_k_sw: -0.13233770615413623, phi_a_st: 0.11417358571944297, dphi_il: -0.43603420886255145, bias: 0.8040867548424883}
      stance_knee: {phi_k_st: -0.033429405165721765, dphi_k_st: -0.040329569734840025, bias: 0.07362754546262605}
      swing_knee: {phi_k_sw: 0.10448123311129685, dphi_k_sw: 0.026090664842844273, bias: -0.21600889104551116}
      stance_ankle: {phi_b: 0.08984418171745545, phi_k_st: -0.024824893339472496, phi_a_st: 0.16349326269136233, phi_a_sw: 0.14505222186347136, dphi_t_st: 0.04646217473710625, dphi_il: 0.09755742090133644, dphi_k_st: -0.09296644623009626, dphi_a_st: 0.036233724806019205, dphi_a_sw: 0.01460779687843244, bias: -0.38439104626550963}
      swing_ankle: {phi_a_sw: 0.05292478131214743, dphi_a_sw: 0.13348076468573364, bias: 0.05066443526276698}
      hip_adduction: {phi_a_st: 0.051731053767037447, dphi_a_st: 0.009696565909917547, phi_roll: 0.0877547145138391, phi_yaw: -0.07266191963596927, phi_add: 0.18385300455264447, dphi_roll: 0.3447005293196797, dphi_yaw: 0.06558985693263789, dphi_add: 0.025912829374526936, bias: 0.14450526150585796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9544139161372256, inter_leg: 1.0296031640220111, stance_knee: 1.0217682906372618, swing_knee: 1.0967655533561111, stance_ankle: 0.9871734496305206, swing_ankle: 0.9371589313232895, hip_adduction: 1.0277414854404059}
    pd_gains:
      upper_body: {kp: 36.74028013465997, kd: 1.1565539639135005}
      inter_leg: {kp: 28.151572160472966, kd: 0.24307372202684854}
      stance_knee: {kp: 39.6021784808934, kd: 1.0932318814778497}
      swing_knee: {kp: 2.5908034493881695, kd: 0.05784747584425437}
      stance_ankle: {kp: 34.331670590889175, kd: 0.4357039828470834}
      swing_ankle: {kp: 6.70892767987793, kd: 0.42929780929890904}
      hip_adduction: {kp: 15.668786961412955, kd: 1.1726072167203458}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11744148721760081, phi_a_st: 0.06847026441261406, dphi_b: -0.1743247317168371, dphi_k_st: 0.19884353442396346, dphi_k_sw: 0.07366329628276694, dphi_a_st: 0.06270318510866855, bias: -0.2865911970081074}
      inter_leg: {phi_t_st: 0.18348604947795782, phi_il: -0.09027458317986764, phi_k_st: 0.0470598984016863, phi_k_sw: -0.1345809019302484, phi_a_st: 0.16371443543146064, dphi_il: -0.417106070651642, bias: 0.7826179479261494}
      stance_knee: {phi_k_st: -0.04807527795541635, dphi_k_st: -0.033968347796316876, bias: 0.05973458220153089}
      swing_knee: {phi_k_sw: 0.1542882136768248, dphi_k_sw: 0.016117515599698384, bias: -0.16889266494578756}
      stance_ankle: {phi_b: 0.08372664457437753, phi_k_st: -0.00918025576267598, phi_a_st: 0.1571809385690763, phi_a_sw: 0.1577478448967023, dphi_t_st: 0.03309127401872179, dphi_il: 0.0631756239203186, dphi_k_st: -0.11240103507028185, dphi_a_st: 0.04084461117742412, dphi_a_sw: 0.03147875324206622, bias: -0.3911477909414976}
      swing_ankle: {phi_a_sw: 0.02361525801134256, dphi_a_sw: 0.14588630113133969, bias: 0.01825861340018188}
      hip_adduction: {phi_a_st: 0.05941570340555313, dphi_a_st: 0.04189329840000667, phi_roll: 0.09119120684455724, phi_yaw: -0.0891381571651483, phi_add: 0.20067795604312347, dphi_roll: 0.3387408094645565, dphi_yaw: 0.06948741468104001, dphi_add: 0.006166539329375376, bias: 0.12911481934264304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9077405947099367, inter_leg: 1.039525617631516, stance_knee: 1.0083892138125343, swing_knee: 1.07024588079122, stance_ankle: 0.9816397886739561, swing_ankle: 0.8714324829308079, hip_adduction: 1.0371480547008032}
    pd_gains:
      upper_body: {kp: 36.73104473628899, kd: 1.1656777559812865}
      inter_leg: {kp: 28.13891611317989, kd: 0.21619692385742847}
      stance_knee: {kp: 39.61112868957535, kd: 1.0966725793232042}
      swing_knee: {kp: 2.5976435522490924, kd: 0.048566549528606465}
      stance_ankle: {kp: 34.337501880346586, kd: 0.41021666745248664}
      swing_ankle: {kp: 6.705014823715177, kd: 0.4257567475110549}
      hip_adduction: {kp: 15.680376662087246, kd: 1.1748224770227211}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12361246166770075, phi_a_st: 0.059818864572400265, dphi_b: -0.1492888645284241, dphi_k_st: 0.1589059092227163, dphi_k_sw: 0.09066836849714786, dphi_a_st: 0.07458123500155431, bias: -0.28243110666793214}
      inter_leg: {phi_t_st: 0.20341656375244452, phi_il: -0.08715951835830031, phi_k_st: 0.06881429631139117, phi_k_sw: -0.12543284433290267, phi_a_st: 0.13399085585346057, dphi_il: -0.3926400274191922, bias: 0.7709066040084568}
      stance_knee: {phi_k_st: -0.0650776287434797, dphi_k_st: -0.026257529841138477, bias: 0.07032788079987996}
      swing_knee: {phi_k_sw: 0.13749596263389818, dphi_k_sw: -0.01653231259960719, bias: -0.1470489324861093}
      stance_ankle: {phi_b: 0.0812819623383429, phi_k_st: -0.019534042967607128, phi_a_st: 0.15710698921809615, phi_a_sw: 0.1479794792909005, dphi_t_st: 0.02848729867643177, dphi_il: 0.0733157815183817, dphi_k_st: -0.11877046860019168, dphi_a_st: 0.05496844189971663, dphi_a_sw: 0.03514247417401442, bias: -0.39634270707712405}
      swing_ankle: {phi_a_sw: 0.048563576580473874, dphi_a_sw: 0.17590322943274941, bias: 0.01881589752483542}
      hip_adduction: {phi_a_st: 0.0525181862466845, dphi_a_st: -0.015996939993022655, phi_roll: 0.08679372149702247, phi_yaw: -0.06806635917523275, phi_add: 0.19484425092742128, dphi_roll: 0.3646189897692617, dphi_yaw: 0.08039116166841863, dphi_add: 0.03611334810309097, bias: 0.14295134136357346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9748845285149825, inter_leg: 1.0312219834486052, stance_knee: 1.0216505734774801, swing_knee: 1.0666097656776015, stance_ankle: 0.9489879039995974, swing_ankle: 0.9424789042857165, hip_adduction: 1.0626831990472698}
    pd_gains:
      upper_body: {kp: 36.76120756786238, kd: 1.173311428806975}
      inter_leg: {kp: 28.1394973852009, kd: 0.24292117900747245}
      stance_knee: {kp: 39.624060383139714, kd: 1.0882947042987248}
      swing_knee: {kp: 2.6005315938263167, kd: 0.05280308586702468}
      stance_ankle: {kp: 34.329680066457605, kd: 0.4268594655424229}
      swing_ankle: {kp: 6.705463153851269, kd: 0.41406834356935246}
      hip_adduction: {kp: 15.67047919706616, kd: 1.1616131906902434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12426647447710985, phi_a_st: 0.05214746358841504, dphi_b: -0.16730433864632788, dphi_k_st: 0.15183786214715808, dphi_k_sw: 0.10781742620679509, dphi_a_st: 0.05891385261378289, bias: -0.25985622186977053}
      inter_leg: {phi_t_st: 0.19755699041871705, phi_il: -0.09415902064716193, phi_k_st: 0.05296527961870221, phi_k_sw: -0.12102309264169768, phi_a_st: 0.13936260049919108, dphi_il: -0.41293816824896135, bias: 0.7794971891439375}
      stance_knee: {phi_k_st: -0.06308661361910495, dphi_k_st: -0.04292442811334824, bias: 0.06605245419670043}
      swing_knee: {phi_k_sw: 0.14145457650258123, dphi_k_sw: 0.02762428740857916, bias: -0.16761099366555599}
      stance_ankle: {phi_b: 0.06778441743963287, phi_k_st: -0.024439817575758138, phi_a_st: 0.16525287283429674, phi_a_sw: 0.15744426590911276, dphi_t_st: 0.027548577566433453, dphi_il: 0.07037961262207504, dphi_k_st: -0.10683630844430661, dphi_a_st: 0.013486419498360129, dphi_a_sw: 0.02834884345034877, bias: -0.4002447400178805}
      swing_ankle: {phi_a_sw: 0.030162022300172665, dphi_a_sw: 0.13957005355433222, bias: 0.01593576119259605}
      hip_adduction: {phi_a_st: 0.06417565411142839, dphi_a_st: 0.043374193916742326, phi_roll: 0.08138261077373267, phi_yaw: -0.08866917618918622, phi_add: 0.1928674744526828, dphi_roll: 0.33857060544433265, dphi_yaw: 0.0830650953337002, dphi_add: 0.023324555880665333, bias: 0.1294315223183774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9600811157069881, inter_leg: 1.0021742761042172, stance_knee: 1.0078942523110779, swing_knee: 1.0622562116163234, stance_ankle: 0.9632440905394662, swing_ankle: 0.9257470215392638, hip_adduction: 1.0777798225281403}
    pd_gains:
      upper_body: {kp: 36.75990784965692, kd: 1.1696195194699888}
      inter_leg: {kp: 28.158141322835267, kd: 0.23241167162521212}
      stance_knee: {kp: 39.596865159131546, kd: 1.0998366518738305}
      swing_knee: {kp: 2.563766771831317, kd: 0.05134408591634818}
      stance_ankle: {kp: 34.33503304378573, kd: 0.4147174565932952}
      swing_ankle: {kp: 6.71233875664959, kd: 0.4163167697713916}
      hip_adduction: {kp: 15.678037215229939, kd: 1.1585674816960003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11814143064299741, phi_a_st: 0.05507522227855532, dphi_b: -0.18246317385907704, dphi_k_st: 0.1951154352831232, dphi_k_sw: 0.06868291669694963, dphi_a_st: 0.06643155561712619, bias: -0.2891184764686654}
      inter_leg: {phi_t_st: 0.1814573712700709, phi_il: -0.10598756547471712, phi_k_st: 0.07280456271754868, phi_k_sw: -0.1254364175632468, phi_a_st: 0.11775937540957676, dphi_il: -0.39096058431032293, bias: 0.7535741284887617}
      stance_knee: {phi_k_st: -0.05504776593125277, dphi_k_st: -0.03485417359349142, bias: 0.074894625926136}
      swing_knee: {phi_k_sw: 0.11093393158668156, dphi_k_sw: 0.024157606280342105, bias: -0.14858902526438372}
      stance_ankle: {phi_b: 0.0918460162960912, phi_k_st: -0.025157600140712673, phi_a_st: 0.16368200517914794, phi_a_sw: 0.17455665576902382, dphi_t_st: 0.017417064926390027, dphi_il: 0.05860550583045971, dphi_k_st: -0.10518168618997295, dphi_a_st: 0.022953651425753365, dphi_a_sw: 0.030497352340644664, bias: -0.3975512931502579}
      swing_ankle: {phi_a_sw: 0.06895645052432767, dphi_a_sw: 0.14627289005801375, bias: 0.018038237658158988}
      hip_adduction: {phi_a_st: 0.03654884690521034, dphi_a_st: -0.020726717425025402, phi_roll: 0.06522227260342073, phi_yaw: -0.05780615635252345, phi_add: 0.1698231747138403, dphi_roll: 0.34096750631239947, dphi_yaw: 0.08091117731638973, dphi_add: 0.022577576645496096, bias: 0.13316876782294665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9402403756793838, inter_leg: 0.9729961198038045, stance_knee: 0.9810035311499304, swing_knee: 1.0906431902744604, stance_ankle: 0.9514886317021959, swing_ankle: 0.9328322177571894, hip_adduction: 1.0430677354864277}
    pd_gains:
      upper_body: {kp: 36.75485065580648, kd: 1.1710940939520829}
      inter_leg: {kp: 28.138810682587227, kd: 0.26092449556620095}
      stance_knee: {kp: 39.60459218441981, kd: 1.1068044135712976}
      swing_knee: {kp: 2.6035986929804666, kd: 0.03834635986486351}
      stance_ankle: {kp: 34.32664876771669, kd: 0.403573137871079}
      swing_ankle: {kp: 6.711336261831445, kd: 0.42074136030848597}
      hip_adduction: {kp: 15.518560540252277, kd: 1.1568508511483688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12453254789600918, phi_a_st: 0.04996031771517595, dphi_b: -0.20574866409466525, dphi_k_st: 0.21330074006265695, dphi_k_sw: 0.06846031551800931, dphi_a_st: 0.08367724270503536, bias: -0.2731438205371076}
      inter_leg: {phi_t_st: 0.17339696663838353, phi_il: -0.07906649171577596, phi_k_st: 0.04510297984276004, phi_k_sw: -0.1247084408603682, phi_a_st: 0.12703197118856613, dphi_il: -0.4354935859818633, bias: 0.8164689111990261}
      stance_knee: {phi_k_st: -0.042088730371258744, dphi_k_st: -0.03751857146491553, bias: 0.062067699706064954}
      swing_knee: {phi_k_sw: 0.12292192045945875, dphi_k_sw: 0.017299532357743966, bias: -0.22574692838603316}
      stance_ankle: {phi_b: 0.0768072350089964, phi_k_st: -0.03325683221447557, phi_a_st: 0.17641945924746907, phi_a_sw: 0.14135430757549639, dphi_t_st: 0.05550674658413979, dphi_il: 0.08842098695299982, dphi_k_st: -0.10521985316205948, dphi_a_st: 0.031969332311542545, dphi_a_sw: 0.01686302206850964, bias: -0.3822254809765828}
      swing_ankle: {phi_a_sw: 0.0379296144440893, dphi_a_sw: 0.16150272358392487, bias: 0.038333853778381076}
      hip_adduction: {phi_a_st: 0.053705520189853036, dphi_a_st: 0.02427653353675785, phi_roll: 0.08700024158404522, phi_yaw: -0.07858288977490581, phi_add: 0.1669708003713284, dphi_roll: 0.34032579035691113, dphi_yaw: 0.06998916558175311, dphi_add: 0.04253183491348736, bias: 0.15120903307196404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9657368355903493, inter_leg: 1.0349891720361242, stance_knee: 0.9819639635709754, swing_knee: 1.091618317545582, stance_ankle: 0.9491672825494862, swing_ankle: 0.9083487473757097, hip_adduction: 1.0290422192739985}
    pd_gains:
      upper_body: {kp: 36.74241662628849, kd: 1.1187669089684467}
      inter_leg: {kp: 28.1589811014164, kd: 0.20745825396887746}
      stance_knee: {kp: 39.61168443666078, kd: 1.1042849347635595}
      swing_knee: {kp: 2.6162581431332312, kd: 0.05252098551652744}
      stance_ankle: {kp: 34.34588319627102, kd: 0.42244921813745245}
      swing_ankle: {kp: 6.699092185667707, kd: 0.40518450709934484}
      hip_adduction: {kp: 15.563055880896458, kd: 1.166284934514913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1368584180301912, phi_a_st: 0.06404011649161319, dphi_b: -0.1795788537900807, dphi_k_st: 0.18562777437949782, dphi_k_sw: 0.06586847975125257, dphi_a_st: 0.038954535769109976, bias: -0.2918446085744914}
      inter_leg: {phi_t_st: 0.20052547022168238, phi_il: -0.07697828734942103, phi_k_st: 0.02945051881231581, phi_k_sw: -0.12947693063783555, phi_a_st: 0.12549868763476377, dphi_il: -0.4011708989306413, bias: 0.8210578140192099}
      stance_knee: {phi_k_st: -0.046893345703242065, dphi_k_st: -0.03166322516235526, bias: 0.07991369495553416}
      swing_knee: {phi_k_sw: 0.1168642554049098, dphi_k_sw: 0.007417423116179709, bias: -0.15257836529729898}
      stance_ankle: {phi_b: 0.09137908766572009, phi_k_st: -0.019908752142641564, phi_a_st: 0.16340338497219786, phi_a_sw: 0.14496914329251961, dphi_t_st: 0.06096885844919087, dphi_il: 0.06181353855194697, dphi_k_st: -0.09943981177650436, dphi_a_st: 0.0342156145118878, dphi_a_sw: 0.02233758228371818, bias: -0.4015220391215522}
      swing_ankle: {phi_a_sw: 0.05072892586660625, dphi_a_sw: 0.21201410087257522, bias: 0.01152632510352294}
      hip_adduction: {phi_a_st: 0.07982657963356561, dphi_a_st: 0.009768996372776234, phi_roll: 0.08887450169161996, phi_yaw: -0.08111588388384217, phi_add: 0.1660242583368012, dphi_roll: 0.34928266392903906, dphi_yaw: 0.07173840806507782, dphi_add: 0.04704916722190599, bias: 0.1184393934966247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9566006192635459, inter_leg: 0.9968196291883491, stance_knee: 1.0177094181462922, swing_knee: 1.0623664817790897, stance_ankle: 0.9713126710642234, swing_ankle: 0.9396788679163676, hip_adduction: 1.0809059196659105}
    pd_gains:
      upper_body: {kp: 36.734157442252204, kd: 1.177017044718375}
      inter_leg: {kp: 28.134304979970615, kd: 0.24144708251024277}
      stance_knee: {kp: 39.624025903764384, kd: 1.0676161232142969}
      swing_knee: {kp: 2.560265216582938, kd: 0.05150380635923402}
      stance_ankle: {kp: 34.3433355609537, kd: 0.42551258680828963}
      swing_ankle: {kp: 6.7064151301478825, kd: 0.4286431324158548}
      hip_adduction: {kp: 15.671573380243531, kd: 1.1630138752063377}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12138641885322975, phi_a_st: 0.07311110080377507, dphi_b: -0.17569465863175507, dphi_k_st: 0.1977931105818931, dphi_k_sw: 0.09382017751457211, dphi_a_st: 0.07395623773991317, bias: -0.286521290846821}
      inter_leg: {phi_t_st: 0.19533505574980362, phi_il: -0.09233998635793289, phi_k_st: 0.05589027042662934, phi_k_sw: -0.13587848728114346, phi_a_st: 0.13894594395539195, dphi_il: -0.4073304849393241, bias: 0.7770404095571142}
      stance_knee: {phi_k_st: -0.0619345874577679, dphi_k_st: -0.038989788644860184, bias: 0.07001935629495575}
      swing_knee: {phi_k_sw: 0.13056567094145613, dphi_k_sw: -0.005017298330113199, bias: -0.1692983645920881}
      stance_ankle: {phi_b: 0.07275404273502609, phi_k_st: -0.013881519125590276, phi_a_st: 0.16840536204041226, phi_a_sw: 0.1576271732669614, dphi_t_st: 0.023766144493938404, dphi_il: 0.06380812703171768, dphi_k_st: -0.1116024210660348, dphi_a_st: 0.007971048287217269, dphi_a_sw: 0.029663693796653023, bias: -0.38813696465325065}
      swing_ankle: {phi_a_sw: 0.07372832689384293, dphi_a_sw: 0.1462696689056141, bias: 0.017293076489477623}
      hip_adduction: {phi_a_st: 0.046059001887379, dphi_a_st: 0.04209963558047035, phi_roll: 0.06689508124093613, phi_yaw: -0.043620360835525805, phi_add: 0.19444646545823305, dphi_roll: 0.39401451724908415, dphi_yaw: 0.09432395271585133, dphi_add: 0.023091397712430867, bias: 0.11451197554163398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394932404708773, inter_leg: 1.0396254421112265, stance_knee: 1.0135618862961218, swing_knee: 1.0824792169255508, stance_ankle: 0.956394671738793, swing_ankle: 0.9456619903851733, hip_adduction: 1.0386033213976473}
    pd_gains:
      upper_body: {kp: 36.77155345521025, kd: 1.1719123947712038}
      inter_leg: {kp: 28.153545632985328, kd: 0.251375171369795}
      stance_knee: {kp: 39.62431256327763, kd: 1.0853636280560954}
      swing_knee: {kp: 2.582052133411943, kd: 0.05157707795940349}
      stance_ankle: {kp: 34.29834438042377, kd: 0.39396774387353034}
      swing_ankle: {kp: 6.638549391268709, kd: 0.4129259209817372}
      hip_adduction: {kp: 15.649598543003489, kd: 1.1748474810455007}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1226541164409458, phi_a_st: 0.05549519454976152, dphi_b: -0.1552354813180596, dphi_k_st: 0.2008029062612245, dphi_k_sw: 0.06408311902007752, dphi_a_st: 0.07734929824065366, bias: -0.28355516826639515}
      inter_leg: {phi_t_st: 0.2123628553519122, phi_il: -0.10145899966591722, phi_k_st: 0.0334450354750164, phi_k_sw: -0.1745068609926243, phi_a_st: 0.09775924859626359, dphi_il: -0.42302465200496975, bias: 0.81456032647709}
      stance_knee: {phi_k_st: -0.05412645346500019, dphi_k_st: -0.04320814077408242, bias: 0.04078529109826538}
      swing_knee: {phi_k_sw: 0.10522263058797834, dphi_k_sw: 0.05326648781928272, bias: -0.17718898723447452}
      stance_ankle: {phi_b: 0.05772399031944137, phi_k_st: -0.014444381581017181, phi_a_st: 0.12473004508443819, phi_a_sw: 0.1408010529398565, dphi_t_st: 0.034669210262519914, dphi_il: 0.06750677716523878, dphi_k_st: -0.10935354651367203, dphi_a_st: 0.03735485307009789, dphi_a_sw: 0.022564146328471126, bias: -0.4076531426784438}
      swing_ankle: {phi_a_sw: 0.029961322219121574, dphi_a_sw: 0.14686927609349396, bias: 0.019411117675176753}
      hip_adduction: {phi_a_st: 0.04589470066059281, dphi_a_st: 0.03642876422473412, phi_roll: 0.0744932897342404, phi_yaw: -0.07564626201280256, phi_add: 0.1723582981695039, dphi_roll: 0.3413709132279054, dphi_yaw: 0.06553127478241565, dphi_add: 0.024763490254337765, bias: 0.13339628300228568}

winners:
  sil: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9718339424141021, inter_leg: 1.0238430533486211, stance_knee: 1.0181283629839266, swing_knee: 1.0696953703782777, stance_ankle: 1.019827283746351, swing_ankle: 0.8599447763170502, hip_adduction: 1.0276475540511367}
    pd_gains:
      upper_body: {kp: 36.75908694919518, kd: 1.0800748800237079}
      inter_leg: {kp: 28.127860169094156, kd: 0.29603880102820274}
      stance_knee: {kp: 39.56415696416146, kd: 1.112198302611212}
      swing_knee: {kp: 2.555459188325417, kd: 0.051010945122014276}
      stance_ankle: {kp: 34.32168042067415, kd: 0.4412183213782326}
      swing_ankle: {kp: 6.71052245640515, kd: 0.3613796952259465}
      hip_adduction: {kp: 15.625668522326395, kd: 1.130588370371788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344262653713868, phi_a_st: 0.0962801948447569, dphi_b: -0.21668563225538556, dphi_k_st: 0.12444112017377061, dphi_k_sw: 0.07872614028177541, dphi_a_st: 0.013080422521556927, bias: -0.26338467465159543}
      inter_leg: {phi_t_st: 0.24827460829669507, phi_il: -0.06835774242886654, phi_k_st: 0.0768289543292995, phi_k_sw: -0.0832798014414535, phi_a_st: 0.1583201554265711, dphi_il: -0.38741795065616713, bias: 0.7871308864034275}
      stance_knee: {phi_k_st: -0.07625799426099515, dphi_k_st: 0.003934773250825194, bias: 0.08213066405387973}
      swing_knee: {phi_k_sw: 0.10545300868168854, dphi_k_sw: 0.0046176930210527515, bias: -0.18955378004701776}
      stance_ankle: {phi_b: 0.09052558782351577, phi_k_st: -0.03418142505318712, phi_a_st: 0.14083743679724697, phi_a_sw: 0.13643930959089443, dphi_t_st: 0.04180087008831906, dphi_il: 0.0928691178927487, dphi_k_st: -0.11636500207040813, dphi_a_st: 0.03626955500331698, dphi_a_sw: 0.03172892741165084, bias: -0.3700875992357809}
      swing_ankle: {phi_a_sw: -0.02263282944068987, dphi_a_sw: 0.14156279221158058, bias: 0.07262146014906455}
      hip_adduction: {phi_a_st: 0.06451401448091383, dphi_a_st: 0.024464393378670925, phi_roll: 0.0037230005993443213, phi_yaw: -0.08017984148229353, phi_add: 0.1383442629778761, dphi_roll: 0.3629419266559828, dphi_yaw: 0.11129005438960776, dphi_add: 0.027875411193374763, bias: 0.16487946471407683}

winner_tournament_mean:
  sil: 75.66303593802851
checksum: 1dab654d7ad92ba3
