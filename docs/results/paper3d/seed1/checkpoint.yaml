lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 266
generation: 766
evaluations: 114900
generation_rows: 766
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973, 78.95889196202734, 78.89435441209338, 79.14410756245613, 78.48503745316894, 79.52023917681089, 79.14555784651866, 81.01887131386326, 79.73755868340662, 80.8140001894188, 78.61966339421092, 79.99528070686749, 79.85577569457199, 78.88062176829985, 80.20644930885744, 79.80494371364016, 80.5516442277291, 78.98523179791434, 78.98721966573547, 79.1616551708599, 79.51994879406848, 81.92054267598247, 79.52127658233822, 79.90105691528943, 79.97065320227199, 80.25283855728334, 79.94779423828943, 81.26969847864265, 80.60980006314404, 79.98871412071287, 81.09510751323384, 80.23424059686394, 80.28848903515265, 82.9217476773087, 80.00517686331258, 80.82636513251532, 81.22152964992983, 79.79177416107474, 81.82654932477725, 82.36177900171998, 79.01064722887928, 79.49769715007898, 78.92523876868341, 78.72971474671962, 80.08730247616604, 81.33866701187301, 80.80424080880621, 81.59635535489511, 79.84346920137175, 80.2307805642507, 79.8379248799657, 78.77393566828678, 80.30506415407953, 78.55563173700571, 79.9797847445465, 79.36557222280017, 79.95897228423676, 80.72267339458658, 81.10494430992696, 80.6711062978576, 79.99757527179585, 78.5375453093476, 80.06883940823566, 78.85004995862973, 78.93665288627598, 80.42527382510201, 78.8476516340935, 79.32336833566524, 81.48275169031281, 79.94108730328057, 79.02064020548715, 79.53615048582921, 78.626010205142, 79.56718404354194, 79.18788062458296, 78.51265036028049, 78.17492799121473, 78.39219735368636, 80.00404662766697, 80.92241136226866, 80.53473244960644, 79.8500997915494, 78.88785510498742, 79.62131444283536, 79.13903647190689, 78.3058032460234, 78.16281183738674, 79.98167537841583, 79.23529681796717, 79.70746571827875, 78.72046853143156, 78.74611433014361, 79.82010964696244, 79.2118997612861, 77.703644538039, 78.32935171672153, 77.65964165958606, 78.45982314143404, 78.31691457042452, 79.38413594888983, 78.97363380632362, 79.23433007566007, 78.29763286124165, 80.08395596527059, 78.74702851023103, 80.17625942915922, 80.93816888728055, 80.36472859560378, 80.32119418480787, 79.12234017059751, 78.61089824630808, 79.5036332771116, 79.37656404315038, 78.29720620022391, 77.5127032730278, 77.77504408278558, 78.76196500250578, 76.54179534736993, 78.51732553419167, 78.81319063703725, 78.33116203972452, 79.76676321068942, 77.70830811840186, 78.9663827571088, 80.4664625062201, 80.89576637055723, 79.44248953791826, 79.87931494034034, 79.63217857739872, 76.93756316875925, 77.7928339928281, 81.67457565700606, 78.45677873520489, 79.07479599805511, 80.05843896223091, 79.12114869419821, 78.84492439446916, 78.06810260749675, 77.83188158257109, 81.78575345222595, 78.0508741191838, 77.66633400047745, 79.48801705299933, 79.69853618834446, 79.55446714565412, 81.64376685999746, 80.7279878271961, 81.02391445325296, 79.91544719455821, 79.85195884877642, 79.04256112872056, 79.3386777618844, 80.59513451231156, 79.08065935047887, 81.53993275488976, 78.93864002716768, 79.3064473240852, 80.24895094680502, 78.40123766294442, 79.25965017159363, 78.01648896929677, 79.23195416070165, 78.54548272529708, 79.24809410326482, 78.78874428907929, 79.03530905768466, 79.84209097931, 78.82990687737791, 79.37042553200111, 80.05193711343149, 79.8682828389651, 79.06678259506491, 80.41740810717445, 77.89269416361451, 81.12513585031324, 80.70794368916637, 77.22877840328336, 81.83638235412134, 81.45270309763428, 79.47154979810516, 78.79094660027152, 79.27831648726996, 79.38346289993918, 80.34305732640834, 80.6721556433226, 79.4176494355412, 80.20852329244825, 79.85946921857396, 80.21185325831355, 78.86417926969726, 79.13040724180956, 78.65534817888357, 79.53809974429959, 78.64866561405503, 79.47672601659563, 79.30101185055116, 79.15811346056263, 77.89757644955115, 79.18914811600492, 77.22887060393074, 79.50658118936222, 78.92513440272961, 79.60395049199359, 77.95372742259902, 79.17359362857071, 78.76788024832942, 80.26079621824017, 79.41002321289282, 78.40648279993863, 78.40644146386622, 77.67665098001596, 78.64153562112381, 80.4028900383522, 78.62840453836961, 77.76581229692277, 77.83482338018052, 78.95927573852279, 78.66904731070376, 77.62594113558328, 76.7066743166674, 77.2509946886841, 77.29890818263506, 78.94256752433253, 79.80281420895818, 79.4558390786326, 77.48457006097745, 79.07572587474691, 78.38057161548394, 75.66984407731319, 75.84945470512481, 76.58473392158689, 74.12753190542344, 74.6084644298314, 78.26533055109114, 76.52424930165552, 75.26181340026251, 76.54403765989635, 76.27253319662223, 76.6858343575777, 74.72265968343693, 76.74983825025748, 76.3088847126843, 77.16202256709798, 77.16508287975236, 75.50056784061269, 76.8582083469902, 74.15475190227932, 75.50481149951807, 75.77262820662597, 75.59420068998145, 75.33808666210686, 74.11120067864121, 75.11187215304338, 74.3538230117679, 74.53337733156444, 75.08851522865409, 74.74295958724858, 74.54951004840454, 75.74271169982238, 74.90680080980674]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [716, 717, 718, 719, 720, 721, 722, 723, 724, 725, 726, 727, 728, 729, 730, 731, 732, 733, 734, 735, 736, 737, 738, 739, 740, 741, 742, 743, 744, 745, 746, 747, 748, 749, 750, 751, 752, 753, 754, 755, 756, 757, 758, 759, 760, 761, 762, 763, 764, 765]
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
    learning_rates: {upper_body: 0.9602944209069216, inter_leg: 0.9673754110015602, stance_knee: 0.8968419070338741, swing_knee: 0.9004891368903392, stance_ankle: 1.0342298526761846, swing_ankle: 0.9995920958327397, hip_adduction: 0.9271705835014526}
    pd_gains:
      upper_body: {kp: 36.91305927441729, kd: 1.1634506320662588}
      inter_leg: {kp: 28.13386618941094, kd: 0.25469593216511727}
      stance_knee: {kp: 39.67289607272752, kd: 1.2782676508129789}
      swing_knee: {kp: 2.8035672628358705, kd: 0.07108709670984331}
      stance_ankle: {kp: 34.35105905691208, kd: 0.39389776210631067}
      swing_ankle: {kp: 6.803035428828285, kd: 0.3024124243389427}
      hip_adduction: {kp: 15.325219494092927, kd: 1.0702416523736866}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13039744858909164, phi_a_st: -0.4480807754159326, dphi_b: -0.051210785343931996, dphi_k_st: 0.15873443431383585, dphi_k_sw: 0.002240346325682782, dphi_a_st: 0.08207982813041526, bias: -0.44367667105516245}
      inter_leg: {phi_t_st: 0.1170841050574699, phi_il: 0.10204862035069409, phi_k_st: 0.058955268400842566, phi_k_sw: -0.16768175592685336, phi_a_st: 0.18107929969498945, dphi_il: -0.3503295185492958, bias: 0.5876633069837345}
      stance_knee: {phi_k_st: -0.11656643457265928, dphi_k_st: 0.2545868261396277, bias: 0.11733087812151889}
      swing_knee: {phi_k_sw: 0.22940390092550822, dphi_k_sw: 0.09169514910338067, bias: -0.27787741168102786}
      stance_ankle: {phi_b: -0.08592934388325574, phi_k_st: -0.040407360889813164, phi_a_st: 0.15683833206352635, phi_a_sw: 0.04284934820134602, dphi_t_st: 0.026096525294046418, dphi_il: -0.04551460119411645, dphi_k_st: -0.0419852795899228, dphi_a_st: 0.020026203616685896, dphi_a_sw: 0.005860161456744477, bias: -0.5323983102286567}
      swing_ankle: {phi_a_sw: -0.06347395829834704, dphi_a_sw: -0.14552595135037244, bias: 0.051510069847812597}
      hip_adduction: {phi_a_st: 0.3195524900337274, dphi_a_st: -0.0751454112081567, phi_roll: 0.07720451796590334, phi_yaw: -0.0725437761775166, phi_add: 0.22653986116613567, dphi_roll: 0.19753249417660096, dphi_yaw: 0.08246903644179104, dphi_add: -0.04049484882237268, bias: 0.2147806877271775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92590338935617, inter_leg: 0.974669012422559, stance_knee: 0.9432901665291663, swing_knee: 0.8694026647532274, stance_ankle: 1.0306475227355125, swing_ankle: 1.0047507262197652, hip_adduction: 0.9570006278803738}
    pd_gains:
      upper_body: {kp: 36.959322448935644, kd: 1.1149913152115807}
      inter_leg: {kp: 28.133830831317507, kd: 0.275555670198865}
      stance_knee: {kp: 39.72103911770298, kd: 1.246576443610098}
      swing_knee: {kp: 2.793363915537769, kd: 0.08600842903749087}
      stance_ankle: {kp: 34.3673820475742, kd: 0.41224321494148775}
      swing_ankle: {kp: 6.803056738148517, kd: 0.3260489709547126}
      hip_adduction: {kp: 15.350161402129004, kd: 1.0795198968826576}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1518193606214437, phi_a_st: -0.45965124023451503, dphi_b: -0.05368256262666566, dphi_k_st: 0.16399160364887033, dphi_k_sw: -0.0018333975700855262, dphi_a_st: 0.10491508410777535, bias: -0.41606422128654336}
      inter_leg: {phi_t_st: 0.12585380898007176, phi_il: 0.13622092640350114, phi_k_st: 0.03112119955360105, phi_k_sw: -0.14777398581074538, phi_a_st: 0.23625564839779326, dphi_il: -0.36737682810717925, bias: 0.6039195932534442}
      stance_knee: {phi_k_st: -0.12569447145019605, dphi_k_st: 0.21885592448882052, bias: 0.12825219839903973}
      swing_knee: {phi_k_sw: 0.21648706533169448, dphi_k_sw: 0.10868922572853539, bias: -0.23534860391677037}
      stance_ankle: {phi_b: -0.05187972163247117, phi_k_st: -0.014486715164738335, phi_a_st: 0.19191046313966711, phi_a_sw: 0.036819308607692294, dphi_t_st: 0.041409146902572566, dphi_il: -0.05301401697010752, dphi_k_st: -0.04370740956244559, dphi_a_st: -0.0007773696839639471, dphi_a_sw: 0.019508100378948796, bias: -0.5213087329669746}
      swing_ankle: {phi_a_sw: 0.00026172230869086577, dphi_a_sw: -0.1145929357555145, bias: 0.06098007906616379}
      hip_adduction: {phi_a_st: 0.31083130537923137, dphi_a_st: -0.07740456760506124, phi_roll: 0.06255637926742222, phi_yaw: -0.09176275810862736, phi_add: 0.17013528531213332, dphi_roll: 0.1951134949227074, dphi_yaw: 0.06080087717549599, dphi_add: -0.05605567108368446, bias: 0.21747814997141507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211199932730388, inter_leg: 0.9711122214998302, stance_knee: 0.9366293232580656, swing_knee: 0.8651690988092694, stance_ankle: 1.033905256873549, swing_ankle: 0.9977230161335728, hip_adduction: 0.955703330310003}
    pd_gains:
      upper_body: {kp: 36.95971325321501, kd: 1.1186277379000213}
      inter_leg: {kp: 28.13214166463918, kd: 0.2762599790506783}
      stance_knee: {kp: 39.71454350369308, kd: 1.2382479663736898}
      swing_knee: {kp: 2.800592726480611, kd: 0.0836116394625369}
      stance_ankle: {kp: 34.37567026038973, kd: 0.4137509690146441}
      swing_ankle: {kp: 6.800061381614072, kd: 0.32441350607956126}
      hip_adduction: {kp: 15.348053491345782, kd: 1.083447713734317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1559532529763142, phi_a_st: -0.4538613812673415, dphi_b: -0.051168770551674535, dphi_k_st: 0.16784865131896495, dphi_k_sw: -0.006216954366540604, dphi_a_st: 0.10606655870551189, bias: -0.4206328896839237}
      inter_leg: {phi_t_st: 0.12463550872633102, phi_il: 0.14227135920306727, phi_k_st: 0.037754106049901495, phi_k_sw: -0.14091765417048358, phi_a_st: 0.2370011489526885, dphi_il: -0.36421256077812014, bias: 0.5996733554516888}
      stance_knee: {phi_k_st: -0.1239582206170924, dphi_k_st: 0.21542919691564494, bias: 0.1328859921777077}
      swing_knee: {phi_k_sw: 0.21852505604434547, dphi_k_sw: 0.10766467315119209, bias: -0.23752061159437948}
      stance_ankle: {phi_b: -0.049344233435478974, phi_k_st: -0.018375311463093024, phi_a_st: 0.1914459417995927, phi_a_sw: 0.040314618254279816, dphi_t_st: 0.03465891570590664, dphi_il: -0.04944833580216918, dphi_k_st: -0.04384539832524734, dphi_a_st: 0.00044567782956088245, dphi_a_sw: 0.02140772706175222, bias: -0.5145932762898439}
      swing_ankle: {phi_a_sw: -0.001428538863387745, dphi_a_sw: -0.10433868004887442, bias: 0.0592560441246066}
      hip_adduction: {phi_a_st: 0.310140435889087, dphi_a_st: -0.0701130958458501, phi_roll: 0.06315866591319122, phi_yaw: -0.09426943203209288, phi_add: 0.16847326256722914, dphi_roll: 0.1993414457191559, dphi_yaw: 0.05686073027200665, dphi_add: -0.05741527845797593, bias: 0.21849331109310893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9310985352439458, inter_leg: 0.9579182253621615, stance_knee: 0.882752804475861, swing_knee: 0.8945076383679237, stance_ankle: 1.029924711417967, swing_ankle: 1.0210564097849077, hip_adduction: 0.9158642320366207}
    pd_gains:
      upper_body: {kp: 36.937654160649075, kd: 1.1052017448069724}
      inter_leg: {kp: 28.157323906562123, kd: 0.27508407041311767}
      stance_knee: {kp: 39.730415150900185, kd: 1.2469894825028658}
      swing_knee: {kp: 2.792256351764772, kd: 0.07245082876956509}
      stance_ankle: {kp: 34.359712238730175, kd: 0.4301679553087084}
      swing_ankle: {kp: 6.813131357769295, kd: 0.28683253759543614}
      hip_adduction: {kp: 15.324116223537269, kd: 1.0670133269885453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13643236755753638, phi_a_st: -0.4506832806849888, dphi_b: -0.044608289980558095, dphi_k_st: 0.15304739657253333, dphi_k_sw: 0.0067218179171285395, dphi_a_st: 0.08569666443076107, bias: -0.44172495952932267}
      inter_leg: {phi_t_st: 0.12111180354424164, phi_il: 0.09289970755274457, phi_k_st: 0.04846841726195451, phi_k_sw: -0.15581678037705124, phi_a_st: 0.22867227470449814, dphi_il: -0.35084054479807536, bias: 0.5927171194605568}
      stance_knee: {phi_k_st: -0.13119378841919221, dphi_k_st: 0.21621062861778323, bias: 0.12968351136558184}
      swing_knee: {phi_k_sw: 0.23345255628959805, dphi_k_sw: 0.11451146541543998, bias: -0.23037989306755394}
      stance_ankle: {phi_b: -0.06394858379883181, phi_k_st: -0.012407287247523147, phi_a_st: 0.16037359180931682, phi_a_sw: 0.05546129513561595, dphi_t_st: 0.023711300531985495, dphi_il: -0.06364891761927127, dphi_k_st: -0.04592125954897365, dphi_a_st: 0.015254396443929953, dphi_a_sw: -0.005659617607381186, bias: -0.5374718098070818}
      swing_ankle: {phi_a_sw: 0.006179858808575531, dphi_a_sw: -0.16178923081558616, bias: 0.0768968266860746}
      hip_adduction: {phi_a_st: 0.294965116997769, dphi_a_st: -0.04461119062003608, phi_roll: 0.07871653890706604, phi_yaw: -0.0920513762277149, phi_add: 0.1980633904085602, dphi_roll: 0.19160910187511157, dphi_yaw: 0.044502613658896614, dphi_add: -0.031947196662042585, bias: 0.2257530988728885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257348180461182, inter_leg: 0.9713022641486632, stance_knee: 0.9400938973611512, swing_knee: 0.8780645017542024, stance_ankle: 1.0361496246827429, swing_ankle: 0.9926714015775956, hip_adduction: 0.9390638977421936}
    pd_gains:
      upper_body: {kp: 36.92629121967044, kd: 1.1661907357675176}
      inter_leg: {kp: 28.131686123674598, kd: 0.26650320328539545}
      stance_knee: {kp: 39.70293472073966, kd: 1.2399278864058623}
      swing_knee: {kp: 2.798923372186388, kd: 0.05659770992819021}
      stance_ankle: {kp: 34.33548156664898, kd: 0.37936981280268556}
      swing_ankle: {kp: 6.806081633024827, kd: 0.28330898664985266}
      hip_adduction: {kp: 15.33503758231706, kd: 1.0814852391924512}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1397985940509316, phi_a_st: -0.45780559765364354, dphi_b: -0.043084739499173415, dphi_k_st: 0.162788278129918, dphi_k_sw: -0.008422758879650452, dphi_a_st: 0.08224643838773728, bias: -0.41370690456204107}
      inter_leg: {phi_t_st: 0.12066056134456704, phi_il: 0.13820501427000068, phi_k_st: 0.03467638933487349, phi_k_sw: -0.14321181830287355, phi_a_st: 0.22177333189069348, dphi_il: -0.36893378776494135, bias: 0.5946823201376039}
      stance_knee: {phi_k_st: -0.11744734825849462, dphi_k_st: 0.22450885986967045, bias: 0.12378799105018906}
      swing_knee: {phi_k_sw: 0.21406504271931423, dphi_k_sw: 0.12327866638603738, bias: -0.277083282292829}
      stance_ankle: {phi_b: -0.05147820620076943, phi_k_st: -0.02096433701970123, phi_a_st: 0.14967067366311454, phi_a_sw: 0.04866825737699381, dphi_t_st: 0.028586559088546026, dphi_il: -0.04255856253717344, dphi_k_st: -0.05871645011549327, dphi_a_st: 0.029383365288168355, dphi_a_sw: 0.012874454078163653, bias: -0.5203621996827326}
      swing_ankle: {phi_a_sw: -0.07860339430794726, dphi_a_sw: -0.16547475547819562, bias: 0.07240023547410342}
      hip_adduction: {phi_a_st: 0.31302624592609885, dphi_a_st: -0.07690297362478866, phi_roll: 0.07859446148792172, phi_yaw: -0.09653630875681458, phi_add: 0.2144948476397718, dphi_roll: 0.22452429690032277, dphi_yaw: 0.07041930185176598, dphi_add: -0.021795174225985637, bias: 0.22757965999245705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461985454503918, inter_leg: 0.9635889868783523, stance_knee: 0.8738806644136836, swing_knee: 0.899000513700086, stance_ankle: 1.0483050859133933, swing_ankle: 1.0062286954684863, hip_adduction: 0.9731582001720096}
    pd_gains:
      upper_body: {kp: 36.93685595579699, kd: 1.1112993925943602}
      inter_leg: {kp: 28.14275285662829, kd: 0.26538288575164015}
      stance_knee: {kp: 39.695638968619136, kd: 1.307090000908004}
      swing_knee: {kp: 2.794473607681738, kd: 0.06893191432485632}
      stance_ankle: {kp: 34.36745333098831, kd: 0.39928229578540525}
      swing_ankle: {kp: 6.7719804498187814, kd: 0.31412071091707455}
      hip_adduction: {kp: 15.36187266159364, kd: 1.0518563610859666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15481246280475588, phi_a_st: -0.46904122640515067, dphi_b: -0.06355593648458813, dphi_k_st: 0.1585325490691055, dphi_k_sw: 0.016121166761707738, dphi_a_st: 0.10270032848843999, bias: -0.406716072101446}
      inter_leg: {phi_t_st: 0.10893282946215657, phi_il: 0.16194901836146508, phi_k_st: 0.022520195774797795, phi_k_sw: -0.1430892717598456, phi_a_st: 0.2479201332252849, dphi_il: -0.37323998235369493, bias: 0.5848659370008502}
      stance_knee: {phi_k_st: -0.11081420588391275, dphi_k_st: 0.2660720389928703, bias: 0.11278483217649264}
      swing_knee: {phi_k_sw: 0.22535761215360264, dphi_k_sw: 0.11117219027562801, bias: -0.24184988019386125}
      stance_ankle: {phi_b: -0.0578374780337376, phi_k_st: -0.015795067909204298, phi_a_st: 0.1616437510287056, phi_a_sw: 0.033400627549474746, dphi_t_st: 0.02895987546499896, dphi_il: -0.05842649225747777, dphi_k_st: -0.06518844933568929, dphi_a_st: 0.03475143689112498, dphi_a_sw: 0.017078174522344974, bias: -0.5197099988406618}
      swing_ankle: {phi_a_sw: -0.04046031577321562, dphi_a_sw: -0.09910221083468004, bias: 0.07394125516514095}
      hip_adduction: {phi_a_st: 0.32377533631982397, dphi_a_st: -0.08428368661536303, phi_roll: 0.06253342963339101, phi_yaw: -0.09904826612141285, phi_add: 0.18168983258190843, dphi_roll: 0.21561391555963347, dphi_yaw: 0.0656685496403086, dphi_add: -0.02895488513003464, bias: 0.22576448195603788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206692743811427, inter_leg: 0.9366270932906526, stance_knee: 0.9115139259825815, swing_knee: 0.8878676569787759, stance_ankle: 1.072645158869854, swing_ankle: 1.0233400399119152, hip_adduction: 0.9450154160046653}
    pd_gains:
      upper_body: {kp: 36.95394838986341, kd: 1.165616389512489}
      inter_leg: {kp: 28.13149519300974, kd: 0.2519661232005975}
      stance_knee: {kp: 39.671760875067356, kd: 1.3058539421509114}
      swing_knee: {kp: 2.8168201311149894, kd: 0.05377566040853803}
      stance_ankle: {kp: 34.38979345774263, kd: 0.4106397076581463}
      swing_ankle: {kp: 6.816123941619578, kd: 0.2854574128801177}
      hip_adduction: {kp: 15.380517419068202, kd: 1.0701000107472327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12098221481554691, phi_a_st: -0.4285410963594393, dphi_b: -0.05322512308142659, dphi_k_st: 0.14172993790304153, dphi_k_sw: -0.009716286498290637, dphi_a_st: 0.10153702858290918, bias: -0.4323965038373059}
      inter_leg: {phi_t_st: 0.11685405258668971, phi_il: 0.10407588988970579, phi_k_st: 0.032783575698175194, phi_k_sw: -0.15291703750641547, phi_a_st: 0.16032035142764592, dphi_il: -0.3609162018286868, bias: 0.5881776853783699}
      stance_knee: {phi_k_st: -0.12358901704062089, dphi_k_st: 0.2383317598202482, bias: 0.1382653579515601}
      swing_knee: {phi_k_sw: 0.215997138166074, dphi_k_sw: 0.11837802918425307, bias: -0.2602434267358496}
      stance_ankle: {phi_b: -0.06322150526878928, phi_k_st: -0.017510223216791878, phi_a_st: 0.1782447232794599, phi_a_sw: 0.04883100355990398, dphi_t_st: 0.016381861543643197, dphi_il: -0.03873816488816497, dphi_k_st: -0.05604676536009797, dphi_a_st: 0.0022356015340991076, dphi_a_sw: 0.01481192544893236, bias: -0.5417383044518334}
      swing_ankle: {phi_a_sw: 0.009767575456500727, dphi_a_sw: -0.14024510370047175, bias: 0.03353954377658713}
      hip_adduction: {phi_a_st: 0.3319042483988889, dphi_a_st: -0.03733860438084376, phi_roll: 0.08771080818285538, phi_yaw: -0.078604576859446, phi_add: 0.19235306421761023, dphi_roll: 0.18275938166513298, dphi_yaw: 0.06871208134690913, dphi_add: -0.058463313892747365, bias: 0.194353133032258}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493443807419374, inter_leg: 0.9564975699875251, stance_knee: 0.8940686459350665, swing_knee: 0.8747553401373885, stance_ankle: 1.044914482080535, swing_ankle: 1.0079764526311354, hip_adduction: 0.9476380017836624}
    pd_gains:
      upper_body: {kp: 36.96516934007362, kd: 1.1658729144363593}
      inter_leg: {kp: 28.128401299948337, kd: 0.23829211659025948}
      stance_knee: {kp: 39.67599618598672, kd: 1.3076355122271466}
      swing_knee: {kp: 2.8021930953144807, kd: 0.062275687253510764}
      stance_ankle: {kp: 34.398257141212056, kd: 0.4193221012307985}
      swing_ankle: {kp: 6.853316116730093, kd: 0.2765226322817547}
      hip_adduction: {kp: 15.31013712980581, kd: 1.077058726957153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14071397883849732, phi_a_st: -0.4218667854120132, dphi_b: -0.05559243094228149, dphi_k_st: 0.1242425273420281, dphi_k_sw: -0.019761396944182195, dphi_a_st: 0.11296984462128573, bias: -0.4146879939050972}
      inter_leg: {phi_t_st: 0.1103155507881037, phi_il: 0.10316774094070834, phi_k_st: 0.0225100299397532, phi_k_sw: -0.16720629522358707, phi_a_st: 0.1564324511096285, dphi_il: -0.3659877258268126, bias: 0.5997722289626031}
      stance_knee: {phi_k_st: -0.12433223109771575, dphi_k_st: 0.21862642065260665, bias: 0.1265383517491014}
      swing_knee: {phi_k_sw: 0.20951133357177618, dphi_k_sw: 0.10613502087942216, bias: -0.2470230814592105}
      stance_ankle: {phi_b: -0.05719155764401988, phi_k_st: -0.00099189854116968, phi_a_st: 0.16948219119021699, phi_a_sw: 0.018402329066197497, dphi_t_st: 0.029847284424038313, dphi_il: -0.03980352166298736, dphi_k_st: -0.04058810272535386, dphi_a_st: 0.01217353276748086, dphi_a_sw: 0.0018085060165090473, bias: -0.5213027323856061}
      swing_ankle: {phi_a_sw: -0.06925980226340658, dphi_a_sw: -0.14930779199719502, bias: 0.04556469137394789}
      hip_adduction: {phi_a_st: 0.3062027496137594, dphi_a_st: -0.08079025564384602, phi_roll: 0.05234479364938979, phi_yaw: -0.10144387967465737, phi_add: 0.19138499987683466, dphi_roll: 0.1963279479332552, dphi_yaw: 0.05635845901238811, dphi_add: -0.05196953212484803, bias: 0.20821266686482304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302448028318483, inter_leg: 0.9342661232538344, stance_knee: 0.910914551960888, swing_knee: 0.87775135441753, stance_ankle: 1.0695398098723785, swing_ankle: 1.0032124413116883, hip_adduction: 0.9701091489751809}
    pd_gains:
      upper_body: {kp: 36.93538900783176, kd: 1.1728551750804923}
      inter_leg: {kp: 28.13597260848265, kd: 0.276134686147884}
      stance_knee: {kp: 39.69280409915775, kd: 1.2430751698492915}
      swing_knee: {kp: 2.805552820026262, kd: 0.057909610167672744}
      stance_ankle: {kp: 34.37887423841853, kd: 0.4186425949600642}
      swing_ankle: {kp: 6.781802619785835, kd: 0.27777814581694826}
      hip_adduction: {kp: 15.370527215728288, kd: 1.0783476492599469}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15172619287995226, phi_a_st: -0.4312804531226408, dphi_b: -0.03847039312105436, dphi_k_st: 0.1620190022479395, dphi_k_sw: 0.009644296732217426, dphi_a_st: 0.07557720056617542, bias: -0.41428024703756006}
      inter_leg: {phi_t_st: 0.12794256431323076, phi_il: 0.14475177713221388, phi_k_st: 0.05770814488414612, phi_k_sw: -0.11920527474042487, phi_a_st: 0.23636800101435643, dphi_il: -0.39767250252825387, bias: 0.5846549227628328}
      stance_knee: {phi_k_st: -0.12499793732225788, dphi_k_st: 0.21890957407626738, bias: 0.12922572267869123}
      swing_knee: {phi_k_sw: 0.2286112056742304, dphi_k_sw: 0.11119846413398173, bias: -0.2313367521523892}
      stance_ankle: {phi_b: -0.061336809126950366, phi_k_st: -0.009746563143734958, phi_a_st: 0.17081128042349594, phi_a_sw: 0.04381144754361536, dphi_t_st: 0.04374344375378233, dphi_il: -0.05900558002784879, dphi_k_st: -0.04473394067106204, dphi_a_st: 0.020158292845624884, dphi_a_sw: 0.025058058337034676, bias: -0.5307236592212977}
      swing_ankle: {phi_a_sw: -0.0042233960469538374, dphi_a_sw: -0.1268665539368836, bias: 0.08394652383957951}
      hip_adduction: {phi_a_st: 0.30942984435855436, dphi_a_st: -0.08663479546914404, phi_roll: 0.10869823323203043, phi_yaw: -0.06742577119523538, phi_add: 0.21914568675449952, dphi_roll: 0.2011472018848731, dphi_yaw: 0.045395039928782695, dphi_add: -0.019135591469115802, bias: 0.2148060137950615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9552576268392428, inter_leg: 0.9451237451637947, stance_knee: 0.9415056427702118, swing_knee: 0.8786456492729883, stance_ankle: 1.0325517624468619, swing_ankle: 1.000263079762677, hip_adduction: 0.9611060310068926}
    pd_gains:
      upper_body: {kp: 36.95961306333695, kd: 1.1057754590476563}
      inter_leg: {kp: 28.14530513813668, kd: 0.2645947791257479}
      stance_knee: {kp: 39.68755472983064, kd: 1.3078530938930948}
      swing_knee: {kp: 2.7964926361061866, kd: 0.06845681832712042}
      stance_ankle: {kp: 34.3640839926994, kd: 0.39824035403837665}
      swing_ankle: {kp: 6.767649076866935, kd: 0.3156816520436618}
      hip_adduction: {kp: 15.330071124603455, kd: 1.062230039408395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13650681867111997, phi_a_st: -0.46765630434984407, dphi_b: -0.03510882902627719, dphi_k_st: 0.16547998362313138, dphi_k_sw: -0.006487495062684505, dphi_a_st: 0.10180009090801784, bias: -0.41083331917665245}
      inter_leg: {phi_t_st: 0.12296412909842863, phi_il: 0.15475269547348908, phi_k_st: 0.052459210674237935, phi_k_sw: -0.13758101857644695, phi_a_st: 0.24843978722819401, dphi_il: -0.369395979491939, bias: 0.5848970611875172}
      stance_knee: {phi_k_st: -0.11417276322087776, dphi_k_st: 0.2736845271973785, bias: 0.12332946782247109}
      swing_knee: {phi_k_sw: 0.23007575494553886, dphi_k_sw: 0.12051782081961872, bias: -0.2785906609584028}
      stance_ankle: {phi_b: -0.06404581883082584, phi_k_st: -0.0303024673243801, phi_a_st: 0.1711964621201035, phi_a_sw: 0.03410529716973007, dphi_t_st: 0.018740320495713374, dphi_il: -0.04658667500979672, dphi_k_st: -0.06214980341898329, dphi_a_st: 0.013711458295415193, dphi_a_sw: 0.0005729304703639727, bias: -0.5298698028644803}
      swing_ankle: {phi_a_sw: -0.04895379072773914, dphi_a_sw: -0.1557874648191577, bias: 0.06880286424997788}
      hip_adduction: {phi_a_st: 0.3286879337333069, dphi_a_st: -0.08403853733319837, phi_roll: 0.06640221896602931, phi_yaw: -0.06931885089154255, phi_add: 0.1923368738941913, dphi_roll: 0.1739571171890138, dphi_yaw: 0.07195655656292009, dphi_add: -0.03341481759430007, bias: 0.21726610262987409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487756841626206, inter_leg: 0.9490972532621835, stance_knee: 0.9397773324957134, swing_knee: 0.8910824986259066, stance_ankle: 1.040274313360081, swing_ankle: 1.0010337925263746, hip_adduction: 0.9530151609627965}
    pd_gains:
      upper_body: {kp: 36.95028755050286, kd: 1.1111945229397984}
      inter_leg: {kp: 28.146527940664047, kd: 0.275956335124179}
      stance_knee: {kp: 39.69420664187543, kd: 1.3061750938080314}
      swing_knee: {kp: 2.80252970183788, kd: 0.06755248424874814}
      stance_ankle: {kp: 34.36088608705487, kd: 0.39809563845025736}
      swing_ankle: {kp: 6.768763911669109, kd: 0.3048384126312311}
      hip_adduction: {kp: 15.328692893339886, kd: 1.0573460989585752}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1370359814440998, phi_a_st: -0.46982847342894823, dphi_b: -0.03800747704863387, dphi_k_st: 0.17136581064029713, dphi_k_sw: -0.017464840561884097, dphi_a_st: 0.10049516024804404, bias: -0.4143942643431927}
      inter_leg: {phi_t_st: 0.1221807491306647, phi_il: 0.1506999159091432, phi_k_st: 0.04786506376378351, phi_k_sw: -0.1347352678539776, phi_a_st: 0.24440116835002926, dphi_il: -0.3748745349632592, bias: 0.5781767702826389}
      stance_knee: {phi_k_st: -0.1294082315629662, dphi_k_st: 0.2759575705622352, bias: 0.12425749383898205}
      swing_knee: {phi_k_sw: 0.2382931662492698, dphi_k_sw: 0.12535018793421485, bias: -0.2874677467867268}
      stance_ankle: {phi_b: -0.059699343227700735, phi_k_st: -0.03202176425875591, phi_a_st: 0.1717256181946321, phi_a_sw: 0.03294045179440592, dphi_t_st: 0.02526346309472225, dphi_il: -0.04551600832362923, dphi_k_st: -0.06536562416654403, dphi_a_st: 0.012920257884131694, dphi_a_sw: 0.000444525138817885, bias: -0.5125811526996785}
      swing_ankle: {phi_a_sw: -0.0443121048608807, dphi_a_sw: -0.16271227369595498, bias: 0.06907422868045733}
      hip_adduction: {phi_a_st: 0.3285413864509382, dphi_a_st: -0.08888360644683806, phi_roll: 0.0715336133318821, phi_yaw: -0.06755517627935691, phi_add: 0.19807417154696735, dphi_roll: 0.16576768313933293, dphi_yaw: 0.07703985598211982, dphi_add: -0.03553157014411003, bias: 0.2143687239056731}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9155688245126932, inter_leg: 0.9841963574957108, stance_knee: 0.9200736867516912, swing_knee: 0.8598507150737663, stance_ankle: 1.1074845534316176, swing_ankle: 1.0158314263745452, hip_adduction: 0.9483036473927196}
    pd_gains:
      upper_body: {kp: 36.94763164557881, kd: 1.1672283298518964}
      inter_leg: {kp: 28.12882853071914, kd: 0.2566353156435415}
      stance_knee: {kp: 39.656438216787954, kd: 1.3287709102082845}
      swing_knee: {kp: 2.816793254829834, kd: 0.05729354228050299}
      stance_ankle: {kp: 34.38888814664888, kd: 0.391503259479023}
      swing_ankle: {kp: 6.813897052672801, kd: 0.30963223120949873}
      hip_adduction: {kp: 15.398647240820287, kd: 1.0679953852083228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1281718916631815, phi_a_st: -0.4554378929274729, dphi_b: -0.047060155439435, dphi_k_st: 0.15380915123410807, dphi_k_sw: 0.00967089705740051, dphi_a_st: 0.08563715690736629, bias: -0.42342404843606096}
      inter_leg: {phi_t_st: 0.11619641834213154, phi_il: 0.13011829940952088, phi_k_st: 0.034011515199269524, phi_k_sw: -0.17156191891739975, phi_a_st: 0.19537426618672915, dphi_il: -0.3746127939857417, bias: 0.6064080605259262}
      stance_knee: {phi_k_st: -0.1308140019422651, dphi_k_st: 0.2398186091363179, bias: 0.1186141753499833}
      swing_knee: {phi_k_sw: 0.2199993409387906, dphi_k_sw: 0.12461884577660158, bias: -0.25795273050578865}
      stance_ankle: {phi_b: -0.07272293971617336, phi_k_st: -0.012371721391467305, phi_a_st: 0.17486407870701232, phi_a_sw: 0.04163240917780854, dphi_t_st: 0.027211730999485102, dphi_il: -0.030194629088646292, dphi_k_st: -0.049345132243721175, dphi_a_st: 0.010781825830544541, dphi_a_sw: 0.004603736559612241, bias: -0.5448366683317759}
      swing_ankle: {phi_a_sw: -0.01196157581393905, dphi_a_sw: -0.14635806086143358, bias: 0.03629569817934013}
      hip_adduction: {phi_a_st: 0.3138604637670808, dphi_a_st: -0.09868105239300766, phi_roll: 0.09526583811453505, phi_yaw: -0.1128714969460115, phi_add: 0.20953286761484205, dphi_roll: 0.22931192488898333, dphi_yaw: 0.05440403577547205, dphi_add: -0.08151768167064062, bias: 0.21896533666450013}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248331950254788, inter_leg: 0.9795173642134749, stance_knee: 0.9385371094860963, swing_knee: 0.8820129220690103, stance_ankle: 1.064477970120394, swing_ankle: 1.0201867968797302, hip_adduction: 0.9395868773482253}
    pd_gains:
      upper_body: {kp: 36.94948140667281, kd: 1.0969631181189392}
      inter_leg: {kp: 28.167900419124845, kd: 0.2573930388247974}
      stance_knee: {kp: 39.68331083948565, kd: 1.3111326155620149}
      swing_knee: {kp: 2.812794202511975, kd: 0.07856045734388509}
      stance_ankle: {kp: 34.37230149770045, kd: 0.37145174572858436}
      swing_ankle: {kp: 6.782851119279453, kd: 0.33251590411078896}
      hip_adduction: {kp: 15.383316996782316, kd: 1.0641971316607644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13576586409091626, phi_a_st: -0.4621830390301781, dphi_b: -0.04868679360158679, dphi_k_st: 0.13850412283741587, dphi_k_sw: -0.018860260059494215, dphi_a_st: 0.06784072801572817, bias: -0.4081718337482524}
      inter_leg: {phi_t_st: 0.11768663682006575, phi_il: 0.15347066870459958, phi_k_st: 0.03226326521758905, phi_k_sw: -0.15283201322171824, phi_a_st: 0.24372446427887925, dphi_il: -0.3617428375063816, bias: 0.5774525672235835}
      stance_knee: {phi_k_st: -0.11847414582585714, dphi_k_st: 0.22823583145240897, bias: 0.11689888329248498}
      swing_knee: {phi_k_sw: 0.2305617722909585, dphi_k_sw: 0.11646185698921345, bias: -0.2739136256101564}
      stance_ankle: {phi_b: -0.07772705501286263, phi_k_st: -0.01997260730411124, phi_a_st: 0.17606241297465738, phi_a_sw: 0.01814349827755054, dphi_t_st: 0.013322504061587113, dphi_il: -0.025726495466409992, dphi_k_st: -0.06462736554912385, dphi_a_st: -0.0032859705874096535, dphi_a_sw: 0.014779930064143628, bias: -0.5417881141215127}
      swing_ankle: {phi_a_sw: -0.0005247715070715976, dphi_a_sw: -0.1486494911022675, bias: 0.07301300025414678}
      hip_adduction: {phi_a_st: 0.3170785177068407, dphi_a_st: -0.07412962566636494, phi_roll: 0.06247884079106817, phi_yaw: -0.08942580154386212, phi_add: 0.19552395906613174, dphi_roll: 0.22643595452884635, dphi_yaw: 0.05445708150205497, dphi_add: -0.08089498869486404, bias: 0.20400908713548116}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191695746038333, inter_leg: 0.9321175408853306, stance_knee: 0.9006589092208013, swing_knee: 0.9099469147755082, stance_ankle: 1.0727914291775702, swing_ankle: 0.9839093217819017, hip_adduction: 0.9406788039115355}
    pd_gains:
      upper_body: {kp: 36.95790158827366, kd: 1.156156875769816}
      inter_leg: {kp: 28.13547363125781, kd: 0.24319404362749408}
      stance_knee: {kp: 39.65288160033839, kd: 1.2472140818839654}
      swing_knee: {kp: 2.800789320876722, kd: 0.07555292922278892}
      stance_ankle: {kp: 34.38374386454159, kd: 0.3938793034569332}
      swing_ankle: {kp: 6.791423765742536, kd: 0.2878074075281891}
      hip_adduction: {kp: 15.365019355091324, kd: 1.0847354561908142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14218159373901998, phi_a_st: -0.4690140868921544, dphi_b: -0.050295077642169846, dphi_k_st: 0.15419591549096173, dphi_k_sw: 0.005458175645564281, dphi_a_st: 0.0914483534132345, bias: -0.434265859730185}
      inter_leg: {phi_t_st: 0.11129425097343752, phi_il: 0.1331079439093459, phi_k_st: 0.04338549965738615, phi_k_sw: -0.1546362909134528, phi_a_st: 0.24177733720464992, dphi_il: -0.36782180900724976, bias: 0.5920669025561581}
      stance_knee: {phi_k_st: -0.1359233901263719, dphi_k_st: 0.26076789387419047, bias: 0.13863629226242632}
      swing_knee: {phi_k_sw: 0.21698635620298104, dphi_k_sw: 0.11816660802095129, bias: -0.26101169335172514}
      stance_ankle: {phi_b: -0.04740792112351877, phi_k_st: -0.018473727738876435, phi_a_st: 0.13753190030718834, phi_a_sw: 0.05473324478789557, dphi_t_st: 0.010955714559179387, dphi_il: -0.032954406525295035, dphi_k_st: -0.04701946064285903, dphi_a_st: -0.006105949198831539, dphi_a_sw: 0.009107338188629927, bias: -0.5390253318188295}
      swing_ankle: {phi_a_sw: -0.013629059447171207, dphi_a_sw: -0.14992010009876605, bias: 0.07060771371762495}
      hip_adduction: {phi_a_st: 0.3055627241557497, dphi_a_st: -0.053554220304616276, phi_roll: 0.09892055308093432, phi_yaw: -0.10741027103739102, phi_add: 0.2302269389374383, dphi_roll: 0.21759916336365387, dphi_yaw: 0.06174489296116164, dphi_add: -0.03588643258665268, bias: 0.2042958665593234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328905263587298, inter_leg: 0.9663659731387011, stance_knee: 0.906916294374227, swing_knee: 0.8895880481996681, stance_ankle: 1.065782640544312, swing_ankle: 1.00191982094734, hip_adduction: 0.9579003154784451}
    pd_gains:
      upper_body: {kp: 36.931418661465926, kd: 1.118549054693499}
      inter_leg: {kp: 28.139153744215474, kd: 0.24557468452155623}
      stance_knee: {kp: 39.65155231162967, kd: 1.2965496844196616}
      swing_knee: {kp: 2.811335235222032, kd: 0.07972945479148592}
      stance_ankle: {kp: 34.34814690559983, kd: 0.36411123966473036}
      swing_ankle: {kp: 6.790756161599491, kd: 0.2972783865587454}
      hip_adduction: {kp: 15.391232563146138, kd: 1.0779384898669149}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14401533838149522, phi_a_st: -0.4620826479314024, dphi_b: -0.04012466398918366, dphi_k_st: 0.15241209811035508, dphi_k_sw: -0.009328156542205764, dphi_a_st: 0.06194321409513657, bias: -0.44329417474221533}
      inter_leg: {phi_t_st: 0.11801233119897021, phi_il: 0.15293237134720014, phi_k_st: 0.0398624067611135, phi_k_sw: -0.15537111922675292, phi_a_st: 0.23379205685522106, dphi_il: -0.37191724451017905, bias: 0.58312361986781}
      stance_knee: {phi_k_st: -0.12896102139607477, dphi_k_st: 0.261158901202674, bias: 0.12411560937877059}
      swing_knee: {phi_k_sw: 0.224234081542819, dphi_k_sw: 0.12810416822044213, bias: -0.23369481739006664}
      stance_ankle: {phi_b: -0.05520050426120711, phi_k_st: -0.019626967476184736, phi_a_st: 0.13419910886253508, phi_a_sw: 0.02685835222226529, dphi_t_st: 0.010677374785356518, dphi_il: -0.044764322299690545, dphi_k_st: -0.06768438148198827, dphi_a_st: 0.008790627583193813, dphi_a_sw: -0.001700961199958892, bias: -0.5318514508047539}
      swing_ankle: {phi_a_sw: -0.037736997678814665, dphi_a_sw: -0.1516938776807017, bias: 0.04588085332280964}
      hip_adduction: {phi_a_st: 0.3015937457519589, dphi_a_st: -0.07313802219761426, phi_roll: 0.08676974430732202, phi_yaw: -0.07866555805367316, phi_add: 0.20728434410065164, dphi_roll: 0.21041979703778138, dphi_yaw: 0.05698923394324708, dphi_add: -0.029480460549071167, bias: 0.22158973609945187}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353352730374862, inter_leg: 0.9620498094727044, stance_knee: 0.9365784388902572, swing_knee: 0.8863299067093254, stance_ankle: 1.0785998408711008, swing_ankle: 1.019344736413893, hip_adduction: 0.9593356138901052}
    pd_gains:
      upper_body: {kp: 36.9599775947404, kd: 1.1177717274951378}
      inter_leg: {kp: 28.1421212861173, kd: 0.2435072490573996}
      stance_knee: {kp: 39.666985871125206, kd: 1.3115931253682491}
      swing_knee: {kp: 2.808003737866817, kd: 0.07735189465479624}
      stance_ankle: {kp: 34.34787607029167, kd: 0.3692700182558571}
      swing_ankle: {kp: 6.781162857152621, kd: 0.2981069844295589}
      hip_adduction: {kp: 15.393777670680425, kd: 1.0638782470173056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14217266380526183, phi_a_st: -0.4613240558365218, dphi_b: -0.041360155811321096, dphi_k_st: 0.1624376189541131, dphi_k_sw: -0.006084120177980086, dphi_a_st: 0.06379325477586845, bias: -0.43390359454700106}
      inter_leg: {phi_t_st: 0.1176925367089596, phi_il: 0.15365441766867277, phi_k_st: 0.04305953066901883, phi_k_sw: -0.1716546364525875, phi_a_st: 0.23460731659478562, dphi_il: -0.3731621281996056, bias: 0.5937018829766593}
      stance_knee: {phi_k_st: -0.1196767757212493, dphi_k_st: 0.2505764291013017, bias: 0.12258931899310366}
      swing_knee: {phi_k_sw: 0.22390482811068077, dphi_k_sw: 0.12731116901077982, bias: -0.23802755603088482}
      stance_ankle: {phi_b: -0.05855889214865624, phi_k_st: -0.029951633503666128, phi_a_st: 0.1353742378671709, phi_a_sw: 0.029383614893978588, dphi_t_st: 0.006476532691080185, dphi_il: -0.041946391051215524, dphi_k_st: -0.06699850709216919, dphi_a_st: 0.004693914234032626, dphi_a_sw: -0.00430720779656593, bias: -0.5278488612877275}
      swing_ankle: {phi_a_sw: -0.011183267969593302, dphi_a_sw: -0.15007666009876153, bias: 0.05051428819266487}
      hip_adduction: {phi_a_st: 0.2986668997588618, dphi_a_st: -0.07163063797565768, phi_roll: 0.0780801292632898, phi_yaw: -0.0801093402386288, phi_add: 0.18192092705395965, dphi_roll: 0.20918197786878662, dphi_yaw: 0.058701929959932564, dphi_add: -0.02775606566072462, bias: 0.21309462333694482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355228125297312, inter_leg: 0.9560555244924029, stance_knee: 0.9175977817344967, swing_knee: 0.8379569623407457, stance_ankle: 1.1023316771283547, swing_ankle: 0.9836361536943165, hip_adduction: 0.9451487323814083}
    pd_gains:
      upper_body: {kp: 36.94549648632209, kd: 1.1315362554683965}
      inter_leg: {kp: 28.14439498506142, kd: 0.26980116022967277}
      stance_knee: {kp: 39.6987745888811, kd: 1.2457401222771372}
      swing_knee: {kp: 2.782601811546795, kd: 0.0838830089640714}
      stance_ankle: {kp: 34.36359894708093, kd: 0.3664792377883565}
      swing_ankle: {kp: 6.792419817181736, kd: 0.30361314492334635}
      hip_adduction: {kp: 15.356364025402751, kd: 1.0679475221522496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14373059128118368, phi_a_st: -0.470439968324419, dphi_b: -0.0630975599235224, dphi_k_st: 0.14186247539704122, dphi_k_sw: -0.003114301331156373, dphi_a_st: 0.11019731656877253, bias: -0.42358576519522895}
      inter_leg: {phi_t_st: 0.13266674575049012, phi_il: 0.15312462602978064, phi_k_st: 0.024038383815297236, phi_k_sw: -0.13691764503139728, phi_a_st: 0.22927200322921826, dphi_il: -0.35903659106770125, bias: 0.5847532468053164}
      stance_knee: {phi_k_st: -0.12265041101955275, dphi_k_st: 0.23288353304966125, bias: 0.12805036037237516}
      swing_knee: {phi_k_sw: 0.21974963666192582, dphi_k_sw: 0.12091962781934337, bias: -0.24627736812060114}
      stance_ankle: {phi_b: -0.0534346711290723, phi_k_st: -0.004876509025900452, phi_a_st: 0.12605119709296356, phi_a_sw: 0.013011319542319918, dphi_t_st: 0.04593561926358065, dphi_il: -0.019142953209169724, dphi_k_st: -0.06364376562620291, dphi_a_st: -0.007398732345541674, dphi_a_sw: -0.007940975766282363, bias: -0.5299813480865467}
      swing_ankle: {phi_a_sw: -0.015034577431485889, dphi_a_sw: -0.1256269020805427, bias: 0.05246991662892804}
      hip_adduction: {phi_a_st: 0.3124410385923958, dphi_a_st: -0.08393540216973226, phi_roll: 0.109642813858141, phi_yaw: -0.09691731171941312, phi_add: 0.22307369629766421, dphi_roll: 0.20924634548799836, dphi_yaw: 0.09314624841143179, dphi_add: -0.025224986558298315, bias: 0.22299128997306722}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251992693389037, inter_leg: 0.9313488352481873, stance_knee: 0.9105493407946076, swing_knee: 0.8850552920924492, stance_ankle: 1.0717556936319557, swing_ankle: 0.9922975277809634, hip_adduction: 0.9485616332163337}
    pd_gains:
      upper_body: {kp: 36.91955894621596, kd: 1.1509067355370077}
      inter_leg: {kp: 28.151920085371113, kd: 0.25076672967320185}
      stance_knee: {kp: 39.65385718520273, kd: 1.2370908301258563}
      swing_knee: {kp: 2.7998390320719073, kd: 0.07974488745367961}
      stance_ankle: {kp: 34.36759141700721, kd: 0.3964947075708158}
      swing_ankle: {kp: 6.793458783771668, kd: 0.28558528750627443}
      hip_adduction: {kp: 15.381386873098402, kd: 1.0657188489865193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15166077787648674, phi_a_st: -0.4812040869662259, dphi_b: -0.05427811280880807, dphi_k_st: 0.17653219933440778, dphi_k_sw: -0.002145073497468063, dphi_a_st: 0.05841769084365803, bias: -0.44056533557199085}
      inter_leg: {phi_t_st: 0.12058924574136966, phi_il: 0.15956343190499858, phi_k_st: 0.03300876492704127, phi_k_sw: -0.1642813470491411, phi_a_st: 0.23381973887959015, dphi_il: -0.3753948253909375, bias: 0.5994051598211909}
      stance_knee: {phi_k_st: -0.13464422625861028, dphi_k_st: 0.24841545715339836, bias: 0.12165272770664216}
      swing_knee: {phi_k_sw: 0.19937958827263755, dphi_k_sw: 0.11879544930165943, bias: -0.24120978419409672}
      stance_ankle: {phi_b: -0.047469559002250576, phi_k_st: -0.0031385653365728176, phi_a_st: 0.17609690819763735, phi_a_sw: 0.01931911741029501, dphi_t_st: 0.039968786714537345, dphi_il: -0.07550696388205497, dphi_k_st: -0.03737520516088453, dphi_a_st: 0.024615354937281314, dphi_a_sw: 0.020104826896255628, bias: -0.4989163231713313}
      swing_ankle: {phi_a_sw: -0.07113262865126296, dphi_a_sw: -0.13244250569834135, bias: 0.04493350536701465}
      hip_adduction: {phi_a_st: 0.3134589265375929, dphi_a_st: -0.0705597557178534, phi_roll: 0.07618364799693293, phi_yaw: -0.0922783564463364, phi_add: 0.23804699525497397, dphi_roll: 0.22560076279942243, dphi_yaw: 0.050365450777920685, dphi_add: -0.016234809170202813, bias: 0.20722781366342355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375590323606657, inter_leg: 0.9351616758619378, stance_knee: 0.908889125685818, swing_knee: 0.8891410381008275, stance_ankle: 1.103219080683485, swing_ankle: 0.9921131526404481, hip_adduction: 0.9341983539468931}
    pd_gains:
      upper_body: {kp: 36.92003639612103, kd: 1.1766124444148474}
      inter_leg: {kp: 28.139731688372294, kd: 0.25471285154074363}
      stance_knee: {kp: 39.65858524778395, kd: 1.252164127497277}
      swing_knee: {kp: 2.783207509240834, kd: 0.06958195794355986}
      stance_ankle: {kp: 34.37148967260615, kd: 0.3704459683858803}
      swing_ankle: {kp: 6.794031851972779, kd: 0.29583619945431583}
      hip_adduction: {kp: 15.35388940411729, kd: 1.066290534453321}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1458614006370286, phi_a_st: -0.45844951694753594, dphi_b: -0.044047056919655464, dphi_k_st: 0.1767986351497065, dphi_k_sw: 0.011399850956054464, dphi_a_st: 0.0638679264636442, bias: -0.4199840420873983}
      inter_leg: {phi_t_st: 0.13263820778192667, phi_il: 0.15488632072923644, phi_k_st: 0.047737539656260215, phi_k_sw: -0.1284003335762264, phi_a_st: 0.2249113965300796, dphi_il: -0.3617224393711646, bias: 0.5581831768404841}
      stance_knee: {phi_k_st: -0.12532686648096936, dphi_k_st: 0.24842036561519673, bias: 0.1362234656782446}
      swing_knee: {phi_k_sw: 0.20895441824726482, dphi_k_sw: 0.12884867385022142, bias: -0.24563467454071755}
      stance_ankle: {phi_b: -0.05130820029014203, phi_k_st: -0.004372402577343654, phi_a_st: 0.13432790018489701, phi_a_sw: 0.028375780490450073, dphi_t_st: 0.04751106226409275, dphi_il: -0.05878833075327043, dphi_k_st: -0.06998942254202137, dphi_a_st: 0.02422715715440251, dphi_a_sw: -0.005944748068783032, bias: -0.5304810029973152}
      swing_ankle: {phi_a_sw: -0.005954774141224563, dphi_a_sw: -0.12724621715291562, bias: 0.04688767223001575}
      hip_adduction: {phi_a_st: 0.31138861805057116, dphi_a_st: -0.0678269856254578, phi_roll: 0.11330703375542683, phi_yaw: -0.06433097716857998, phi_add: 0.2173101003262581, dphi_roll: 0.1940408191561901, dphi_yaw: 0.09078943868667606, dphi_add: -0.024743988647813478, bias: 0.2227044654125632}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473433268352709, inter_leg: 0.9550147351066718, stance_knee: 0.9042809144990595, swing_knee: 0.8673734268707044, stance_ankle: 1.0565126556815998, swing_ankle: 1.001126827695547, hip_adduction: 0.9132536690150045}
    pd_gains:
      upper_body: {kp: 36.93797172191972, kd: 1.1191068714196444}
      inter_leg: {kp: 28.14338996143049, kd: 0.23960626555440162}
      stance_knee: {kp: 39.662615831894286, kd: 1.2345981852899697}
      swing_knee: {kp: 2.8259041425725555, kd: 0.09274914629749502}
      stance_ankle: {kp: 34.3791169006537, kd: 0.34885398314698035}
      swing_ankle: {kp: 6.8086150846121285, kd: 0.2927770464075814}
      hip_adduction: {kp: 15.390856376540905, kd: 1.0757785029088007}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1546823837983033, phi_a_st: -0.4642868779788783, dphi_b: -0.0581774436361682, dphi_k_st: 0.15155773958174146, dphi_k_sw: -0.006465595136841712, dphi_a_st: 0.09344590029583641, bias: -0.43088026648697064}
      inter_leg: {phi_t_st: 0.14042783376055248, phi_il: 0.1544145375351968, phi_k_st: 0.028313619270526082, phi_k_sw: -0.16340684115524573, phi_a_st: 0.16215729088065964, dphi_il: -0.3824206615159098, bias: 0.589677283428877}
      stance_knee: {phi_k_st: -0.1261149595647869, dphi_k_st: 0.2602987619023648, bias: 0.12959223205662063}
      swing_knee: {phi_k_sw: 0.21649073939981547, dphi_k_sw: 0.14293680307464593, bias: -0.22777545137861294}
      stance_ankle: {phi_b: -0.06724194044905547, phi_k_st: -0.027005739796276143, phi_a_st: 0.15846601384599082, phi_a_sw: 0.037382664248013814, dphi_t_st: 0.04701805822903292, dphi_il: -0.04980254266078195, dphi_k_st: -0.07135569006744323, dphi_a_st: 0.004868242831045727, dphi_a_sw: -0.003607947202310677, bias: -0.5277905652271769}
      swing_ankle: {phi_a_sw: 0.01872540689018767, dphi_a_sw: -0.13309641999720753, bias: 0.047461172403567516}
      hip_adduction: {phi_a_st: 0.33699321667919546, dphi_a_st: -0.074846808350256, phi_roll: 0.08387767164544016, phi_yaw: -0.0983800355136923, phi_add: 0.18697358107488238, dphi_roll: 0.24749700015846818, dphi_yaw: 0.05657718534605231, dphi_add: -0.01185748464902292, bias: 0.22714839852148389}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397442102841256, inter_leg: 0.9279717330024441, stance_knee: 0.9340597148351529, swing_knee: 0.895827705891006, stance_ankle: 1.0422359059914188, swing_ankle: 0.9932937020114107, hip_adduction: 0.9221420253311121}
    pd_gains:
      upper_body: {kp: 36.94595658746189, kd: 1.1145708219172996}
      inter_leg: {kp: 28.126149095698864, kd: 0.27167976399501553}
      stance_knee: {kp: 39.66988706283473, kd: 1.2427236745307653}
      swing_knee: {kp: 2.824885714797161, kd: 0.07504748462669952}
      stance_ankle: {kp: 34.36467206807245, kd: 0.3668147126306917}
      swing_ankle: {kp: 6.7608014578337565, kd: 0.2769321593482492}
      hip_adduction: {kp: 15.36744394951861, kd: 1.077385303016903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1405706329557319, phi_a_st: -0.4649840093957533, dphi_b: -0.046954937912207964, dphi_k_st: 0.16628952146344672, dphi_k_sw: 0.007431650821996113, dphi_a_st: 0.05258985262287945, bias: -0.4287978227858378}
      inter_leg: {phi_t_st: 0.12141312135558888, phi_il: 0.14767067029726164, phi_k_st: 0.03338201279847075, phi_k_sw: -0.16127457797861836, phi_a_st: 0.21505128034358642, dphi_il: -0.3527041474708733, bias: 0.607884731647918}
      stance_knee: {phi_k_st: -0.10839607974090949, dphi_k_st: 0.22725389587077718, bias: 0.10396574056394325}
      swing_knee: {phi_k_sw: 0.20412768553274035, dphi_k_sw: 0.13259568595964025, bias: -0.23406532997436935}
      stance_ankle: {phi_b: -0.07251808944173455, phi_k_st: -0.020448313596047523, phi_a_st: 0.19083027016592485, phi_a_sw: 0.02943501752096434, dphi_t_st: 0.006841210654673115, dphi_il: -0.074154202182443, dphi_k_st: -0.07299858248937091, dphi_a_st: 0.022355552318008447, dphi_a_sw: 0.02615118729590838, bias: -0.5263387355494296}
      swing_ankle: {phi_a_sw: 0.004955683158595213, dphi_a_sw: -0.1728022253909075, bias: 0.0346653414226233}
      hip_adduction: {phi_a_st: 0.2942091413311223, dphi_a_st: -0.049781466923682835, phi_roll: 0.0899772545244214, phi_yaw: -0.07886627985456102, phi_add: 0.2095248503346102, dphi_roll: 0.2012904015641243, dphi_yaw: 0.05796385561508348, dphi_add: -0.011685744009986392, bias: 0.21280334350066826}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9366685771594357, inter_leg: 0.9373994646946436, stance_knee: 0.9571031782723851, swing_knee: 0.8856997835959857, stance_ankle: 1.0287802542359863, swing_ankle: 0.9831715986446518, hip_adduction: 0.9378620872092858}
    pd_gains:
      upper_body: {kp: 36.92457756967572, kd: 1.1725190794289448}
      inter_leg: {kp: 28.145262529334868, kd: 0.2478558062160807}
      stance_knee: {kp: 39.67118498672054, kd: 1.2514261587642017}
      swing_knee: {kp: 2.7845075531280736, kd: 0.06529581436764605}
      stance_ankle: {kp: 34.37193153678607, kd: 0.3729963438901562}
      swing_ankle: {kp: 6.796931025908128, kd: 0.2721417621241628}
      hip_adduction: {kp: 15.35342205300836, kd: 1.0628529802243158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14059705082664287, phi_a_st: -0.4607240142429502, dphi_b: -0.05044691490387834, dphi_k_st: 0.1507848876722424, dphi_k_sw: 0.01792750085772874, dphi_a_st: 0.04782606857695814, bias: -0.42303858980281633}
      inter_leg: {phi_t_st: 0.13479264481923378, phi_il: 0.15359410083082742, phi_k_st: 0.039773981564691516, phi_k_sw: -0.13346366510678392, phi_a_st: 0.20587219154663927, dphi_il: -0.37145650174611433, bias: 0.5730779759453205}
      stance_knee: {phi_k_st: -0.12899480087656776, dphi_k_st: 0.2639495551369287, bias: 0.13171216859791954}
      swing_knee: {phi_k_sw: 0.21170477260643836, dphi_k_sw: 0.13166935968620402, bias: -0.2874510051576004}
      stance_ankle: {phi_b: -0.059356022560003496, phi_k_st: -0.024536894031158177, phi_a_st: 0.13199705071111717, phi_a_sw: 0.05607657505692193, dphi_t_st: 0.028963147521929865, dphi_il: -0.05894016654278182, dphi_k_st: -0.07278158305127179, dphi_a_st: 0.04446241411231662, dphi_a_sw: 0.003972128482137523, bias: -0.5280511057707505}
      swing_ankle: {phi_a_sw: 0.016350805388488796, dphi_a_sw: -0.12152702505403273, bias: 0.042306716982729725}
      hip_adduction: {phi_a_st: 0.335202717435131, dphi_a_st: -0.07468057819396182, phi_roll: 0.12041968712476024, phi_yaw: -0.06050213857559176, phi_add: 0.2262959675000912, dphi_roll: 0.1985873129725381, dphi_yaw: 0.09395740912165337, dphi_add: -0.027819164886268486, bias: 0.23077871965645386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426989001389441, inter_leg: 0.9520354611692352, stance_knee: 0.9377938021003963, swing_knee: 0.8698913510028953, stance_ankle: 1.0609671743866562, swing_ankle: 0.9857008150994048, hip_adduction: 0.9793696017849702}
    pd_gains:
      upper_body: {kp: 36.958256201385865, kd: 1.170290190191026}
      inter_leg: {kp: 28.155994822921112, kd: 0.2524977303520571}
      stance_knee: {kp: 39.651523003178625, kd: 1.2873074815958148}
      swing_knee: {kp: 2.827304997200218, kd: 0.07963646225684343}
      stance_ankle: {kp: 34.37054522796461, kd: 0.37372964159022326}
      swing_ankle: {kp: 6.761458505527376, kd: 0.2516708778432455}
      hip_adduction: {kp: 15.375054999369, kd: 1.0906743197641564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13056952659504137, phi_a_st: -0.44488978535666107, dphi_b: -0.052099453122662565, dphi_k_st: 0.16649384558518346, dphi_k_sw: 0.00703030124893235, dphi_a_st: 0.045110400067992655, bias: -0.435773910997352}
      inter_leg: {phi_t_st: 0.1302009875321289, phi_il: 0.14282440497066073, phi_k_st: 0.037090103742629714, phi_k_sw: -0.14310263719234953, phi_a_st: 0.21358107875409055, dphi_il: -0.37427268012882114, bias: 0.5985820575819314}
      stance_knee: {phi_k_st: -0.12604138989550304, dphi_k_st: 0.21534637024770345, bias: 0.10396851490482462}
      swing_knee: {phi_k_sw: 0.2291058130829675, dphi_k_sw: 0.13857206620171122, bias: -0.2791775412490332}
      stance_ankle: {phi_b: -0.0736157362127395, phi_k_st: -0.023961714508426903, phi_a_st: 0.13858971457249694, phi_a_sw: 0.03441049320921347, dphi_t_st: 0.03548173435124857, dphi_il: -0.025443717941655883, dphi_k_st: -0.0823812516233365, dphi_a_st: -0.008254534943477403, dphi_a_sw: 0.020863964889631617, bias: -0.521226865146963}
      swing_ankle: {phi_a_sw: -0.05497104905761315, dphi_a_sw: -0.1538648854727929, bias: 0.04948258682734448}
      hip_adduction: {phi_a_st: 0.30467535951193037, dphi_a_st: -0.07704951042246694, phi_roll: 0.058620692705095186, phi_yaw: -0.06679293750620574, phi_add: 0.23043300799393482, dphi_roll: 0.22084633985515614, dphi_yaw: 0.07591231469937512, dphi_add: -0.047318292389619786, bias: 0.2296937652226631}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253738728413547, inter_leg: 0.9320003994197132, stance_knee: 0.9424093389051388, swing_knee: 0.8651261626062128, stance_ankle: 1.099247905080448, swing_ankle: 1.015023704395967, hip_adduction: 1.0059145767424995}
    pd_gains:
      upper_body: {kp: 36.94648428269629, kd: 1.107228900362898}
      inter_leg: {kp: 28.15110378411778, kd: 0.22095416157044234}
      stance_knee: {kp: 39.68804715927442, kd: 1.2231701840982436}
      swing_knee: {kp: 2.7840294574071924, kd: 0.09770471830341215}
      stance_ankle: {kp: 34.36275892195355, kd: 0.3810032790689154}
      swing_ankle: {kp: 6.780361489885908, kd: 0.29780336115601125}
      hip_adduction: {kp: 15.396711988565444, kd: 1.0872150542884245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1552092211417537, phi_a_st: -0.44946423667212826, dphi_b: -0.03523097282781032, dphi_k_st: 0.14194876204085316, dphi_k_sw: 0.00469527047787234, dphi_a_st: 0.11839620751252478, bias: -0.4157195371419814}
      inter_leg: {phi_t_st: 0.12683586272745834, phi_il: 0.14431983291131195, phi_k_st: 0.01364193951957017, phi_k_sw: -0.15930424103901733, phi_a_st: 0.17799424137376363, dphi_il: -0.3586089733910331, bias: 0.600311558506339}
      stance_knee: {phi_k_st: -0.10705403869614316, dphi_k_st: 0.2522235836618813, bias: 0.1092746051239306}
      swing_knee: {phi_k_sw: 0.23519688099158906, dphi_k_sw: 0.1321050617627369, bias: -0.21826136004413177}
      stance_ankle: {phi_b: -0.0504318656712609, phi_k_st: -0.015707517015189416, phi_a_st: 0.15822358160813282, phi_a_sw: 0.02908439242292642, dphi_t_st: 0.004332588186968371, dphi_il: -0.053904023595179956, dphi_k_st: -0.05782822736969602, dphi_a_st: -0.01507668730309937, dphi_a_sw: 0.011107846758460107, bias: -0.5340536239288868}
      swing_ankle: {phi_a_sw: -0.004560004423169648, dphi_a_sw: -0.16404978294710065, bias: 0.07707729404760592}
      hip_adduction: {phi_a_st: 0.3175275847365736, dphi_a_st: -0.07552616157634127, phi_roll: 0.12336806879960285, phi_yaw: -0.09141599505396247, phi_add: 0.22960576943165684, dphi_roll: 0.2286439763035533, dphi_yaw: 0.09475076540258673, dphi_add: -0.040258217872752834, bias: 0.20756065329291504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9218480393590881, inter_leg: 0.9313628516652838, stance_knee: 0.9444516651923133, swing_knee: 0.8729560766341778, stance_ankle: 1.1034243207269268, swing_ankle: 1.0205499330361985, hip_adduction: 1.0081325295520895}
    pd_gains:
      upper_body: {kp: 36.94668781052923, kd: 1.1018055304355572}
      inter_leg: {kp: 28.16164091920489, kd: 0.21684918562773214}
      stance_knee: {kp: 39.68107919135301, kd: 1.2281449757358198}
      swing_knee: {kp: 2.7875250328965278, kd: 0.09695318214142823}
      stance_ankle: {kp: 34.357062016151296, kd: 0.37519434942769925}
      swing_ankle: {kp: 6.782413052636317, kd: 0.29703418901935724}
      hip_adduction: {kp: 15.39627033521033, kd: 1.0872991585565537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15519449046474829, phi_a_st: -0.451301201237807, dphi_b: -0.03533989352412828, dphi_k_st: 0.1430379223228318, dphi_k_sw: -0.0021665673188743543, dphi_a_st: 0.1242762361789814, bias: -0.41966062972990753}
      inter_leg: {phi_t_st: 0.12882308125584777, phi_il: 0.1535581885295117, phi_k_st: 0.020092599188647624, phi_k_sw: -0.1608566201904827, phi_a_st: 0.17769979305860942, dphi_il: -0.35301408006708024, bias: 0.6081235072900003}
      stance_knee: {phi_k_st: -0.10758787122351963, dphi_k_st: 0.25378218590351337, bias: 0.10877312269256652}
      swing_knee: {phi_k_sw: 0.23675511505904615, dphi_k_sw: 0.13734634206685084, bias: -0.22277831864927614}
      stance_ankle: {phi_b: -0.045511901188310645, phi_k_st: -0.019343494742338756, phi_a_st: 0.15905859433218641, phi_a_sw: 0.022628106966935443, dphi_t_st: 0.011497288877433828, dphi_il: -0.05808299321877316, dphi_k_st: -0.05159793081664953, dphi_a_st: -0.02077747317075332, dphi_a_sw: 0.023549373869860814, bias: -0.5346355574318159}
      swing_ankle: {phi_a_sw: -0.010841626083354334, dphi_a_sw: -0.15883099807017256, bias: 0.07243077970277681}
      hip_adduction: {phi_a_st: 0.313057276457707, dphi_a_st: -0.07345184371042526, phi_roll: 0.1267220125076249, phi_yaw: -0.09104558225117916, phi_add: 0.24041363636033886, dphi_roll: 0.23408035917009778, dphi_yaw: 0.09515188583684044, dphi_add: -0.04687970847568054, bias: 0.20650428568606627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336267032962459, inter_leg: 0.9299535775286843, stance_knee: 0.9480931378877862, swing_knee: 0.8777360281478591, stance_ankle: 1.0808934561859167, swing_ankle: 1.00637243517694, hip_adduction: 0.995913466323556}
    pd_gains:
      upper_body: {kp: 36.938486252383676, kd: 1.144327299772497}
      inter_leg: {kp: 28.156557990305146, kd: 0.3020497611677682}
      stance_knee: {kp: 39.69191605079326, kd: 1.293146512992029}
      swing_knee: {kp: 2.7977076268475414, kd: 0.08633213682880879}
      stance_ankle: {kp: 34.35240311572244, kd: 0.40023595521976296}
      swing_ankle: {kp: 6.774604887914651, kd: 0.2813855901141374}
      hip_adduction: {kp: 15.37379433808365, kd: 1.0893289789293248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11799605019574319, phi_a_st: -0.45897347521918663, dphi_b: -0.035405263103714196, dphi_k_st: 0.13675783635833003, dphi_k_sw: -0.007781087554097207, dphi_a_st: 0.03995179219506591, bias: -0.44883764835550255}
      inter_leg: {phi_t_st: 0.14113340895731286, phi_il: 0.1469706276790217, phi_k_st: 0.028721850687498773, phi_k_sw: -0.14761568459301738, phi_a_st: 0.22844359872179199, dphi_il: -0.3346435001707973, bias: 0.5909002816399379}
      stance_knee: {phi_k_st: -0.11241540199424883, dphi_k_st: 0.22994497030670213, bias: 0.11820394275214306}
      swing_knee: {phi_k_sw: 0.220771706869436, dphi_k_sw: 0.14093656547066702, bias: -0.27922876826191284}
      stance_ankle: {phi_b: -0.0757541723350973, phi_k_st: 0.005517850973819677, phi_a_st: 0.12803787267515607, phi_a_sw: 0.017541249247104353, dphi_t_st: 0.045785772614948775, dphi_il: -0.07169052810181338, dphi_k_st: -0.07252768944538708, dphi_a_st: 0.019815284730453207, dphi_a_sw: 0.013210357069829542, bias: -0.5379294036498925}
      swing_ankle: {phi_a_sw: 0.042236951423872016, dphi_a_sw: -0.11980028899904042, bias: 0.029519714000755974}
      hip_adduction: {phi_a_st: 0.30655739324811176, dphi_a_st: -0.0806146797306519, phi_roll: 0.10366039954494906, phi_yaw: -0.08232230730659384, phi_add: 0.20139747267033525, dphi_roll: 0.18362239005340528, dphi_yaw: 0.09011062595222114, dphi_add: -0.019305816902695158, bias: 0.21699004167555758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260162549825222, inter_leg: 0.9206093791856015, stance_knee: 0.9485744017022388, swing_knee: 0.8850172937371811, stance_ankle: 1.0868880946341792, swing_ankle: 0.9891889405217277, hip_adduction: 1.0060160472169064}
    pd_gains:
      upper_body: {kp: 36.93536836379084, kd: 1.1608245620831938}
      inter_leg: {kp: 28.158014274838127, kd: 0.27644926331304603}
      stance_knee: {kp: 39.66499322690119, kd: 1.2750291892482177}
      swing_knee: {kp: 2.809849560719884, kd: 0.07238023201126983}
      stance_ankle: {kp: 34.35498568134621, kd: 0.4020946034892994}
      swing_ankle: {kp: 6.817270814756093, kd: 0.24475094067970252}
      hip_adduction: {kp: 15.365459137557627, kd: 1.0902262466430843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1578256960444915, phi_a_st: -0.46262771988356527, dphi_b: -0.0427064624621423, dphi_k_st: 0.15018917687423247, dphi_k_sw: 0.0016591128125944118, dphi_a_st: 0.05251161540081335, bias: -0.42931845958011655}
      inter_leg: {phi_t_st: 0.1434461745027542, phi_il: 0.15928600103739532, phi_k_st: 0.03192900602458372, phi_k_sw: -0.14326025816987858, phi_a_st: 0.22766388760053347, dphi_il: -0.3262321297357156, bias: 0.5964297011120642}
      stance_knee: {phi_k_st: -0.1038932239034228, dphi_k_st: 0.19525712396051897, bias: 0.10125867724122294}
      swing_knee: {phi_k_sw: 0.2136665663860958, dphi_k_sw: 0.11883470616240907, bias: -0.2745100798742922}
      stance_ankle: {phi_b: -0.07928500999806144, phi_k_st: -0.016594845239863994, phi_a_st: 0.14150715176047343, phi_a_sw: 0.01635552810919285, dphi_t_st: 0.043731878558730064, dphi_il: -0.07233644828647333, dphi_k_st: -0.08930084102257427, dphi_a_st: 0.012288991017480454, dphi_a_sw: 0.007285776487099733, bias: -0.5453418840858403}
      swing_ankle: {phi_a_sw: 0.012442946886944431, dphi_a_sw: -0.1501265915334232, bias: 0.034332176053703825}
      hip_adduction: {phi_a_st: 0.2934070649172718, dphi_a_st: -0.06762851366314668, phi_roll: 0.06230077826993588, phi_yaw: -0.08074722364604352, phi_add: 0.19694855375256107, dphi_roll: 0.23646900785954242, dphi_yaw: 0.06160770384932254, dphi_add: -0.017681194199345888, bias: 0.2157183346494233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9060550036917623, inter_leg: 0.9549217275657186, stance_knee: 0.9396362297879292, swing_knee: 0.8804796604327982, stance_ankle: 1.0768662390681758, swing_ankle: 0.9742327543509416, hip_adduction: 0.9922239386558948}
    pd_gains:
      upper_body: {kp: 36.94710866358303, kd: 1.1992884228711969}
      inter_leg: {kp: 28.124374599035576, kd: 0.28704728287654335}
      stance_knee: {kp: 39.618605340597675, kd: 1.2910509405178685}
      swing_knee: {kp: 2.7991041736730478, kd: 0.08839975883404072}
      stance_ankle: {kp: 34.40394911909084, kd: 0.3426674046603198}
      swing_ankle: {kp: 6.781329250808226, kd: 0.28202138330641235}
      hip_adduction: {kp: 15.38422450444889, kd: 1.0607105846696196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14449367194855633, phi_a_st: -0.48491909449636855, dphi_b: -0.04400780986824279, dphi_k_st: 0.15231564053473876, dphi_k_sw: 0.015030765578696776, dphi_a_st: 0.06439681336979006, bias: -0.4560250241052931}
      inter_leg: {phi_t_st: 0.12274733627572688, phi_il: 0.1584477165915146, phi_k_st: 0.03644560298172567, phi_k_sw: -0.14240794843163937, phi_a_st: 0.22049992178110367, dphi_il: -0.32930290830500875, bias: 0.576725711986166}
      stance_knee: {phi_k_st: -0.11406760632129066, dphi_k_st: 0.2387906823694004, bias: 0.0945248011787063}
      swing_knee: {phi_k_sw: 0.22254808174755913, dphi_k_sw: 0.1217966961912514, bias: -0.23551063656963311}
      stance_ankle: {phi_b: -0.05655239166185058, phi_k_st: -0.00815427033432798, phi_a_st: 0.16299527537282163, phi_a_sw: 0.05926392783033654, dphi_t_st: 0.0239258057922339, dphi_il: -0.07926877852877676, dphi_k_st: -0.09081921574633184, dphi_a_st: 0.00521664793810012, dphi_a_sw: 0.018674206751478677, bias: -0.5172483391725711}
      swing_ankle: {phi_a_sw: 0.037725686487097156, dphi_a_sw: -0.1796513401160955, bias: 0.03739813574456891}
      hip_adduction: {phi_a_st: 0.31692133049129323, dphi_a_st: -0.044029282474824114, phi_roll: 0.07323142080921391, phi_yaw: -0.06956581941282985, phi_add: 0.18811122241192313, dphi_roll: 0.2179172216314127, dphi_yaw: 0.04832779707131142, dphi_add: -0.015411682453245696, bias: 0.2122642643951977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9086607207700518, inter_leg: 0.9554550927672227, stance_knee: 0.9443986146485465, swing_knee: 0.8854938421277936, stance_ankle: 1.0721082261226327, swing_ankle: 0.972919288657723, hip_adduction: 0.9870600033799527}
    pd_gains:
      upper_body: {kp: 36.94763550959469, kd: 1.1914256386583144}
      inter_leg: {kp: 28.114589814932966, kd: 0.2891600748173965}
      stance_knee: {kp: 39.6181139789218, kd: 1.2999639669260168}
      swing_knee: {kp: 2.798146807955954, kd: 0.08909950063218398}
      stance_ankle: {kp: 34.405521774123635, kd: 0.33795234672440094}
      swing_ankle: {kp: 6.774995980717599, kd: 0.2822173403673989}
      hip_adduction: {kp: 15.37885221006541, kd: 1.0630974022545392}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14422542187871282, phi_a_st: -0.4796854543705598, dphi_b: -0.03980218243600628, dphi_k_st: 0.15554048745070742, dphi_k_sw: 0.019122490134362884, dphi_a_st: 0.0641441662143246, bias: -0.4526100305146537}
      inter_leg: {phi_t_st: 0.1253125044705594, phi_il: 0.16159769969291243, phi_k_st: 0.03457282048159608, phi_k_sw: -0.15029564338262924, phi_a_st: 0.2213292124793472, dphi_il: -0.3264757834814084, bias: 0.5847770792661778}
      stance_knee: {phi_k_st: -0.11711625450395718, dphi_k_st: 0.23792463990498716, bias: 0.09908855149695828}
      swing_knee: {phi_k_sw: 0.22332475620866812, dphi_k_sw: 0.11941842261603926, bias: -0.24189166453036642}
      stance_ankle: {phi_b: -0.05513765774951018, phi_k_st: -0.009170706008161762, phi_a_st: 0.16110845714950822, phi_a_sw: 0.0668322079629002, dphi_t_st: 0.024399848455944628, dphi_il: -0.07659450290123003, dphi_k_st: -0.09470073747861017, dphi_a_st: 0.0034645955497623407, dphi_a_sw: 0.02249766257872069, bias: -0.5160341767524467}
      swing_ankle: {phi_a_sw: 0.04331748841009661, dphi_a_sw: -0.18522283127374498, bias: 0.03075889633970164}
      hip_adduction: {phi_a_st: 0.31718886851653955, dphi_a_st: -0.04361010078435203, phi_roll: 0.07026317147393843, phi_yaw: -0.06438513517856978, phi_add: 0.18202132036133703, dphi_roll: 0.2255474504417869, dphi_yaw: 0.0501913933187854, dphi_add: -0.006698426974737496, bias: 0.20864908174250316}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440118564716931, inter_leg: 0.9220017671884546, stance_knee: 0.9553849543730426, swing_knee: 0.8689890047123762, stance_ankle: 1.0837300529477067, swing_ankle: 0.9935798110884096, hip_adduction: 1.010380892973274}
    pd_gains:
      upper_body: {kp: 36.94128418902812, kd: 1.1449898603677595}
      inter_leg: {kp: 28.153757850971004, kd: 0.28470163578651175}
      stance_knee: {kp: 39.66459457153996, kd: 1.275903104970151}
      swing_knee: {kp: 2.8238169441890917, kd: 0.0767761975173007}
      stance_ankle: {kp: 34.38768973821894, kd: 0.40780446921629565}
      swing_ankle: {kp: 6.7915010924883195, kd: 0.25245738822436764}
      hip_adduction: {kp: 15.368359258500874, kd: 1.0605668013441865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11571943837495732, phi_a_st: -0.44820437028247995, dphi_b: -0.057908721641339096, dphi_k_st: 0.15071113495524993, dphi_k_sw: -0.00596455582158459, dphi_a_st: 0.05407521527700853, bias: -0.4615866123386254}
      inter_leg: {phi_t_st: 0.14224094634043472, phi_il: 0.16461449395206143, phi_k_st: 0.04423534495300606, phi_k_sw: -0.1768002023077172, phi_a_st: 0.2273995625095713, dphi_il: -0.33461275076652935, bias: 0.5869281806099363}
      stance_knee: {phi_k_st: -0.11616210516172727, dphi_k_st: 0.1987263936261286, bias: 0.10055059143454352}
      swing_knee: {phi_k_sw: 0.2326184313600924, dphi_k_sw: 0.09622923270780315, bias: -0.26406183553684465}
      stance_ankle: {phi_b: -0.08308061738919616, phi_k_st: -0.028450521088634224, phi_a_st: 0.13553224779243656, phi_a_sw: 0.02281137994824354, dphi_t_st: 0.04863651929225346, dphi_il: -0.04240364001182144, dphi_k_st: -0.05647137758436216, dphi_a_st: 0.00952382644600464, dphi_a_sw: 0.011217971576656436, bias: -0.51868197740685}
      swing_ankle: {phi_a_sw: 0.011984123046774105, dphi_a_sw: -0.16260020893166816, bias: 0.052403209155040806}
      hip_adduction: {phi_a_st: 0.3144672363519937, dphi_a_st: -0.06726569616884034, phi_roll: 0.04292383992927226, phi_yaw: -0.08312993724914934, phi_add: 0.1970139814654183, dphi_roll: 0.18925292451598902, dphi_yaw: 0.03545885655014898, dphi_add: -0.004998070311940646, bias: 0.22720620104129835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9389020591917067, inter_leg: 0.9204795582577898, stance_knee: 0.9622891359185315, swing_knee: 0.8905363903547562, stance_ankle: 1.09767131820983, swing_ankle: 0.9739421661620707, hip_adduction: 0.9123139675266682}
    pd_gains:
      upper_body: {kp: 36.96350194214158, kd: 1.19309363714755}
      inter_leg: {kp: 28.136649780386957, kd: 0.2507404047546452}
      stance_knee: {kp: 39.686095072340414, kd: 1.2866601920081522}
      swing_knee: {kp: 2.816105829738557, kd: 0.09198775431950575}
      stance_ankle: {kp: 34.40915681596444, kd: 0.36937230832417944}
      swing_ankle: {kp: 6.791810980752223, kd: 0.29882754250409654}
      hip_adduction: {kp: 15.373614584522013, kd: 1.0531087513096165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12305406333871849, phi_a_st: -0.4677670695193477, dphi_b: -0.042859903709050885, dphi_k_st: 0.15535701788480702, dphi_k_sw: -0.01465731589235345, dphi_a_st: 0.10237103737844587, bias: -0.4574158944882037}
      inter_leg: {phi_t_st: 0.14580601439800633, phi_il: 0.17535615500402113, phi_k_st: 0.029867309888913687, phi_k_sw: -0.17975501366198282, phi_a_st: 0.2548019666914935, dphi_il: -0.37079967317008566, bias: 0.600735362136996}
      stance_knee: {phi_k_st: -0.11200494447286632, dphi_k_st: 0.2031289775322482, bias: 0.0916448315012961}
      swing_knee: {phi_k_sw: 0.22549651746136828, dphi_k_sw: 0.1283227847202418, bias: -0.27615853139999935}
      stance_ankle: {phi_b: -0.0768165693603967, phi_k_st: -0.013946677133527588, phi_a_st: 0.18090847440243213, phi_a_sw: 0.065915090555618, dphi_t_st: 0.01088777954156598, dphi_il: -0.05805451339716379, dphi_k_st: -0.08877544888492044, dphi_a_st: 0.026226468499145658, dphi_a_sw: -0.00942925457008142, bias: -0.5318854138242117}
      swing_ankle: {phi_a_sw: -0.04183073767953889, dphi_a_sw: -0.09249671264149115, bias: 0.06797705278999734}
      hip_adduction: {phi_a_st: 0.32222437050108277, dphi_a_st: -0.0598219006659209, phi_roll: 0.06296309523247169, phi_yaw: -0.0903947387672145, phi_add: 0.17756892942052957, dphi_roll: 0.18962234694386515, dphi_yaw: 0.04593166208873181, dphi_add: -0.016564470343654457, bias: 0.20686023634775355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9059766322172914, inter_leg: 0.9394319713392121, stance_knee: 0.9604475203825987, swing_knee: 0.8692550909337806, stance_ankle: 1.1014299094649918, swing_ankle: 1.0062455124576533, hip_adduction: 0.9240496523165354}
    pd_gains:
      upper_body: {kp: 36.93602609239013, kd: 1.1974296762234538}
      inter_leg: {kp: 28.113683634908195, kd: 0.24004249330695948}
      stance_knee: {kp: 39.65559859047057, kd: 1.2474281151418}
      swing_knee: {kp: 2.793471597264211, kd: 0.0970161191989811}
      stance_ankle: {kp: 34.38476926931331, kd: 0.3685948963807709}
      swing_ankle: {kp: 6.771835735073936, kd: 0.2987442525299612}
      hip_adduction: {kp: 15.387362369817469, kd: 1.1064762673938522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1591476836634346, phi_a_st: -0.4392680371147787, dphi_b: -0.041650199871801644, dphi_k_st: 0.1476843960267179, dphi_k_sw: -0.009809108215623709, dphi_a_st: 0.06628424086951662, bias: -0.42224919911931214}
      inter_leg: {phi_t_st: 0.11453663468598142, phi_il: 0.14734994268268908, phi_k_st: 0.034259167186350525, phi_k_sw: -0.14256088035499367, phi_a_st: 0.24586434148459596, dphi_il: -0.35392977987876645, bias: 0.5757262377755841}
      stance_knee: {phi_k_st: -0.10010068049128, dphi_k_st: 0.21145212572366254, bias: 0.10109420323955166}
      swing_knee: {phi_k_sw: 0.21145725598704498, dphi_k_sw: 0.13592249741222517, bias: -0.23735751237944872}
      stance_ankle: {phi_b: -0.07592740767196408, phi_k_st: 0.005649925386153453, phi_a_st: 0.1657299942040265, phi_a_sw: 0.07628418019963187, dphi_t_st: 0.03464991618866002, dphi_il: -0.07743682659132452, dphi_k_st: -0.0716044659248946, dphi_a_st: 0.0247877069950954, dphi_a_sw: 0.017370720266443995, bias: -0.5367930863589827}
      swing_ankle: {phi_a_sw: -0.10508944853084148, dphi_a_sw: -0.1570086232822847, bias: 0.06409854945379002}
      hip_adduction: {phi_a_st: 0.3203002620302927, dphi_a_st: -0.06785818057593095, phi_roll: 0.06903096557719816, phi_yaw: -0.07695800473984281, phi_add: 0.19380779684227978, dphi_roll: 0.213149257040032, dphi_yaw: 0.04779527251755126, dphi_add: -0.01218011002909276, bias: 0.21365471351895748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357892430654338, inter_leg: 0.940865354729508, stance_knee: 0.9539802554451702, swing_knee: 0.8698856703908087, stance_ankle: 1.0953079777155215, swing_ankle: 1.0015036925406313, hip_adduction: 0.9127153562158676}
    pd_gains:
      upper_body: {kp: 36.926457691670485, kd: 1.1809231322586884}
      inter_leg: {kp: 28.13416844086285, kd: 0.32608580452246444}
      stance_knee: {kp: 39.680616021766404, kd: 1.2925530132178338}
      swing_knee: {kp: 2.796306486498925, kd: 0.09470148878186857}
      stance_ankle: {kp: 34.379172047957034, kd: 0.3727471657525526}
      swing_ankle: {kp: 6.7686630862205845, kd: 0.29662004259694186}
      hip_adduction: {kp: 15.360645182885046, kd: 1.0498106005404142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.169048790866587, phi_a_st: -0.47101958275845984, dphi_b: -0.04873386180275273, dphi_k_st: 0.15572368197812347, dphi_k_sw: -0.023963601648929335, dphi_a_st: 0.059390723661309285, bias: -0.43137846569279603}
      inter_leg: {phi_t_st: 0.10549893283797082, phi_il: 0.1506544352580302, phi_k_st: 0.028033094872772883, phi_k_sw: -0.1408983248369252, phi_a_st: 0.24718411572913127, dphi_il: -0.35815017540413424, bias: 0.6001967679673648}
      stance_knee: {phi_k_st: -0.10098723382223651, dphi_k_st: 0.2250004731422482, bias: 0.08373612024337267}
      swing_knee: {phi_k_sw: 0.22132469924252024, dphi_k_sw: 0.1325811672737069, bias: -0.2392027612400725}
      stance_ankle: {phi_b: -0.0796051569782014, phi_k_st: -0.01766877394979768, phi_a_st: 0.16890545074082955, phi_a_sw: 0.04180945566634532, dphi_t_st: 0.03356433398643715, dphi_il: -0.07063895817149732, dphi_k_st: -0.04338203533748501, dphi_a_st: 0.01763883790495025, dphi_a_sw: 0.021338063547415326, bias: -0.539331014739913}
      swing_ankle: {phi_a_sw: -0.1055300864628232, dphi_a_sw: -0.09661781813444402, bias: 0.046752797080632034}
      hip_adduction: {phi_a_st: 0.34539945908192626, dphi_a_st: -0.06530133074210058, phi_roll: 0.07489460893466604, phi_yaw: -0.09080884910815343, phi_add: 0.19035026848035422, dphi_roll: 0.20449632985365077, dphi_yaw: 0.05043273405068778, dphi_add: -0.0018319433861873936, bias: 0.19901582505816634}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355547601955717, inter_leg: 0.9463264010409757, stance_knee: 0.9643141344431448, swing_knee: 0.8714077987921852, stance_ankle: 1.0951595065298938, swing_ankle: 0.9866617006779183, hip_adduction: 0.9120746402687477}
    pd_gains:
      upper_body: {kp: 36.953994822988975, kd: 1.2281474189256079}
      inter_leg: {kp: 28.133857555194236, kd: 0.2879768731440146}
      stance_knee: {kp: 39.6785169463062, kd: 1.2693195259011323}
      swing_knee: {kp: 2.7934959121297775, kd: 0.09290695502212888}
      stance_ankle: {kp: 34.37364595187116, kd: 0.3752314704670041}
      swing_ankle: {kp: 6.76927057716835, kd: 0.2968287776499118}
      hip_adduction: {kp: 15.367749485195388, kd: 1.054579203925922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1411393069984239, phi_a_st: -0.4493377903868725, dphi_b: -0.04393304939445354, dphi_k_st: 0.1504158430788799, dphi_k_sw: -0.006264244964497982, dphi_a_st: 0.09526498595311106, bias: -0.42854911708666255}
      inter_leg: {phi_t_st: 0.1156129248466882, phi_il: 0.14648294822187183, phi_k_st: 0.03127088621455078, phi_k_sw: -0.14053564204081712, phi_a_st: 0.2407115383887068, dphi_il: -0.3254155011150465, bias: 0.5847155105255}
      stance_knee: {phi_k_st: -0.09154914456638469, dphi_k_st: 0.20236809535749833, bias: 0.08137787131186941}
      swing_knee: {phi_k_sw: 0.20906052366147027, dphi_k_sw: 0.13275901443970597, bias: -0.2356187987734798}
      stance_ankle: {phi_b: -0.06961359038418581, phi_k_st: -0.019338699323404256, phi_a_st: 0.1684962799910795, phi_a_sw: 0.03958864193781043, dphi_t_st: 0.03675418420960104, dphi_il: -0.0596839668391065, dphi_k_st: -0.08637482520182545, dphi_a_st: 0.02152310332161896, dphi_a_sw: 0.017061351851467243, bias: -0.5369449087224717}
      swing_ankle: {phi_a_sw: -0.0634953000546985, dphi_a_sw: -0.14789660224853735, bias: 0.05330709750179642}
      hip_adduction: {phi_a_st: 0.34860338018095127, dphi_a_st: -0.07740148837613618, phi_roll: 0.07233968140096964, phi_yaw: -0.07799995877987087, phi_add: 0.18492281203202424, dphi_roll: 0.20797794221715932, dphi_yaw: 0.05031193758927027, dphi_add: -0.01738521958679426, bias: 0.22207353010484657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500090204972317, inter_leg: 0.9448159273282664, stance_knee: 0.9621982035331459, swing_knee: 0.865272113560462, stance_ankle: 1.1007122017318887, swing_ankle: 0.998690492762403, hip_adduction: 1.0027728844709007}
    pd_gains:
      upper_body: {kp: 36.97030000178575, kd: 1.1868365541313812}
      inter_leg: {kp: 28.13254946258555, kd: 0.29457724175947525}
      stance_knee: {kp: 39.68508336957954, kd: 1.2076321509312846}
      swing_knee: {kp: 2.8025382143713986, kd: 0.1045817841457303}
      stance_ankle: {kp: 34.38851486522242, kd: 0.3814223393772817}
      swing_ankle: {kp: 6.7973087727805765, kd: 0.31269937952383914}
      hip_adduction: {kp: 15.362697032990331, kd: 1.0554516773050455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1578434747376525, phi_a_st: -0.47845470248320093, dphi_b: -0.03146553295069272, dphi_k_st: 0.1349138933884735, dphi_k_sw: -0.0036958614329073583, dphi_a_st: 0.118094703331043, bias: -0.43302465356667913}
      inter_leg: {phi_t_st: 0.13532927468322067, phi_il: 0.13579442783168977, phi_k_st: 0.031575140420166715, phi_k_sw: -0.1659269762169123, phi_a_st: 0.24861754502770333, dphi_il: -0.37403635777482447, bias: 0.6140486773008148}
      stance_knee: {phi_k_st: -0.10660971735788023, dphi_k_st: 0.1991754149724359, bias: 0.1047084114544081}
      swing_knee: {phi_k_sw: 0.21765265728343777, dphi_k_sw: 0.1263761764460042, bias: -0.27650319390522937}
      stance_ankle: {phi_b: -0.06297810068189846, phi_k_st: -0.00981095551955137, phi_a_st: 0.14945677969923932, phi_a_sw: 0.06792758237497376, dphi_t_st: 0.01921317311374407, dphi_il: -0.08180582000551918, dphi_k_st: -0.08824234540053418, dphi_a_st: 0.0246510519108795, dphi_a_sw: -0.005060711089698511, bias: -0.529110731027769}
      swing_ankle: {phi_a_sw: -0.048109290041178136, dphi_a_sw: -0.09773027594304845, bias: 0.03970962364004606}
      hip_adduction: {phi_a_st: 0.294558882795208, dphi_a_st: -0.057207594643936086, phi_roll: 0.08298996282643165, phi_yaw: -0.08321442621005126, phi_add: 0.2000679027511192, dphi_roll: 0.1782783515253102, dphi_yaw: 0.045972300297512675, dphi_add: -0.021296505903908948, bias: 0.20161481299204637}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9642329481633853, inter_leg: 0.9458047038371573, stance_knee: 0.946229110164499, swing_knee: 0.8821439592678383, stance_ankle: 1.0519784453963938, swing_ankle: 1.0058637143165783, hip_adduction: 0.9135054580210643}
    pd_gains:
      upper_body: {kp: 36.93114628856973, kd: 1.1967094119863144}
      inter_leg: {kp: 28.135159929051444, kd: 0.2703639127512219}
      stance_knee: {kp: 39.65861030968002, kd: 1.2518355650985467}
      swing_knee: {kp: 2.7964092384240886, kd: 0.08893561312909358}
      stance_ankle: {kp: 34.38761122196058, kd: 0.35276828043956954}
      swing_ankle: {kp: 6.811394499249289, kd: 0.27837996315690605}
      hip_adduction: {kp: 15.340848065825076, kd: 1.0709161661795306}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16346463741903483, phi_a_st: -0.4842784796614915, dphi_b: -0.03169044362974436, dphi_k_st: 0.13819955725430555, dphi_k_sw: -0.01324941886213044, dphi_a_st: 0.09078150113341531, bias: -0.4296875968363326}
      inter_leg: {phi_t_st: 0.08778351660096499, phi_il: 0.14129816529946737, phi_k_st: 0.025993446731780667, phi_k_sw: -0.1546886622029551, phi_a_st: 0.2272496466799633, dphi_il: -0.35005465707214733, bias: 0.5677525016479452}
      stance_knee: {phi_k_st: -0.1074238471768868, dphi_k_st: 0.2167013560594327, bias: 0.10723004278062184}
      swing_knee: {phi_k_sw: 0.20195426244034703, dphi_k_sw: 0.12904826350972579, bias: -0.2603840412998836}
      stance_ankle: {phi_b: -0.05761227762548905, phi_k_st: -0.011865072159664161, phi_a_st: 0.14597656744805612, phi_a_sw: 0.08997339416621868, dphi_t_st: 0.033344494404575355, dphi_il: -0.09961853797527975, dphi_k_st: -0.06465627778541681, dphi_a_st: 0.015444486234641583, dphi_a_sw: 0.00816543260699738, bias: -0.5053355537541808}
      swing_ankle: {phi_a_sw: -0.07288320616521252, dphi_a_sw: -0.1556248282456448, bias: 0.04194110003581142}
      hip_adduction: {phi_a_st: 0.3263942877546307, dphi_a_st: -0.05484035990729057, phi_roll: 0.054821786344634714, phi_yaw: -0.08724724823949032, phi_add: 0.18572402783201064, dphi_roll: 0.22501654872899124, dphi_yaw: 0.06823772875407491, dphi_add: 0.010937370898418484, bias: 0.22493555226158474}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9099608257587842, inter_leg: 0.9574845994261644, stance_knee: 0.9723511379982014, swing_knee: 0.8784781670180436, stance_ankle: 1.0379260038050064, swing_ankle: 0.9864692286462584, hip_adduction: 0.9914300012056488}
    pd_gains:
      upper_body: {kp: 36.9588747280036, kd: 1.2021608271727848}
      inter_leg: {kp: 28.132338667647968, kd: 0.32627122586921947}
      stance_knee: {kp: 39.648602220478544, kd: 1.2486667533646814}
      swing_knee: {kp: 2.837054797932184, kd: 0.08914450438223347}
      stance_ankle: {kp: 34.39034432715473, kd: 0.3546731015176771}
      swing_ankle: {kp: 6.796050146082899, kd: 0.2784486668443682}
      hip_adduction: {kp: 15.352766083627627, kd: 1.0573222701047322}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15697893393142964, phi_a_st: -0.48150938243211433, dphi_b: -0.0324940285741289, dphi_k_st: 0.1413394698927844, dphi_k_sw: -0.0027600974473008556, dphi_a_st: 0.09230155446440867, bias: -0.4106633829672452}
      inter_leg: {phi_t_st: 0.12682306464964618, phi_il: 0.18123978567112484, phi_k_st: 0.03331730247682928, phi_k_sw: -0.15279278730979864, phi_a_st: 0.24425770824172416, dphi_il: -0.3665296320519227, bias: 0.5836030763613573}
      stance_knee: {phi_k_st: -0.10811926727717265, dphi_k_st: 0.24383222903533713, bias: 0.10375524251863004}
      swing_knee: {phi_k_sw: 0.2050595459402846, dphi_k_sw: 0.12829908899074569, bias: -0.21715007113304569}
      stance_ankle: {phi_b: -0.04966615113055084, phi_k_st: -0.002846297708146865, phi_a_st: 0.1593009234509935, phi_a_sw: 0.06501560975915634, dphi_t_st: 0.022682480543004827, dphi_il: -0.07073069333778806, dphi_k_st: -0.056905099738440025, dphi_a_st: 0.035022469153711384, dphi_a_sw: 0.013112824144332836, bias: -0.5376186793908033}
      swing_ankle: {phi_a_sw: -0.05483749346937473, dphi_a_sw: -0.10578976422106244, bias: 0.039461397716316085}
      hip_adduction: {phi_a_st: 0.33248944535495434, dphi_a_st: -0.05562538534712578, phi_roll: 0.08404203579137724, phi_yaw: -0.08788209983951398, phi_add: 0.18810326514780384, dphi_roll: 0.17731370046769016, dphi_yaw: 0.043563618201585365, dphi_add: -0.010051584515533885, bias: 0.20548786023976048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371846036221444, inter_leg: 0.9506694809429753, stance_knee: 0.928341937946569, swing_knee: 0.8876161543885491, stance_ankle: 1.0560349795201034, swing_ankle: 1.020203900012762, hip_adduction: 0.9095061107175707}
    pd_gains:
      upper_body: {kp: 36.938966846745885, kd: 1.1878434719281163}
      inter_leg: {kp: 28.12653461125092, kd: 0.3246841946972914}
      stance_knee: {kp: 39.68317065990823, kd: 1.214479469364765}
      swing_knee: {kp: 2.7969590459452887, kd: 0.06364397732224222}
      stance_ankle: {kp: 34.35664994414095, kd: 0.3705534834326367}
      swing_ankle: {kp: 6.78015109748755, kd: 0.2997756522015681}
      hip_adduction: {kp: 15.357719460142068, kd: 1.0316508935958812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14228302855373823, phi_a_st: -0.4693006409493243, dphi_b: -0.041207830146934334, dphi_k_st: 0.15549931212812892, dphi_k_sw: -0.021912669467198387, dphi_a_st: 0.06322473927638783, bias: -0.43283867071375226}
      inter_leg: {phi_t_st: 0.1174883096752187, phi_il: 0.1539355993116418, phi_k_st: 0.03342695083254304, phi_k_sw: -0.15222497655471517, phi_a_st: 0.21561948953052001, dphi_il: -0.3261086267685583, bias: 0.5728125914629174}
      stance_knee: {phi_k_st: -0.08692983690554183, dphi_k_st: 0.23846134591223692, bias: 0.09819875309876334}
      swing_knee: {phi_k_sw: 0.1928650341696277, dphi_k_sw: 0.11235748930479925, bias: -0.24684898977513603}
      stance_ankle: {phi_b: -0.060545571358765156, phi_k_st: -0.028307127374886134, phi_a_st: 0.17169537958623785, phi_a_sw: 0.055518878963340554, dphi_t_st: 0.036665643315304454, dphi_il: -0.07283504896626104, dphi_k_st: -0.03814416317517939, dphi_a_st: -0.009246833882243838, dphi_a_sw: 0.005585679980777792, bias: -0.5192876256926946}
      swing_ankle: {phi_a_sw: 0.04432832865423115, dphi_a_sw: -0.10057748841002918, bias: 0.05525771196522641}
      hip_adduction: {phi_a_st: 0.2817234987554341, dphi_a_st: -0.055256332445834326, phi_roll: 0.08121647334306005, phi_yaw: -0.0779392078883623, phi_add: 0.23251775589856927, dphi_roll: 0.20164612561716677, dphi_yaw: 0.07085593669701888, dphi_add: -0.019987624925375674, bias: 0.18513486123696893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.946027006072237, inter_leg: 0.9293320241647071, stance_knee: 0.9539353108867374, swing_knee: 0.9334035740734542, stance_ankle: 1.1018436366245061, swing_ankle: 1.0020822061039218, hip_adduction: 0.904029298625975}
    pd_gains:
      upper_body: {kp: 36.955609933580966, kd: 1.146309574187911}
      inter_leg: {kp: 28.12578762327808, kd: 0.3046100389719326}
      stance_knee: {kp: 39.65966223033533, kd: 1.2588966428792787}
      swing_knee: {kp: 2.804763995140961, kd: 0.08694537693376088}
      stance_ankle: {kp: 34.399878661505454, kd: 0.36961832978014286}
      swing_ankle: {kp: 6.784158539894927, kd: 0.24895675333506226}
      hip_adduction: {kp: 15.375949927563408, kd: 1.0695795025712194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14996702769875392, phi_a_st: -0.4444323325391175, dphi_b: -0.06901622588001455, dphi_k_st: 0.16352882247367084, dphi_k_sw: 0.0020770243875729583, dphi_a_st: 0.09420448769651607, bias: -0.40889905861479314}
      inter_leg: {phi_t_st: 0.11458882206430723, phi_il: 0.14776906013440588, phi_k_st: 0.04382463303891697, phi_k_sw: -0.14357561794351464, phi_a_st: 0.2515751027469919, dphi_il: -0.33570836542156596, bias: 0.5626690486988644}
      stance_knee: {phi_k_st: -0.10408334574240781, dphi_k_st: 0.2014284820352671, bias: 0.10379701745995151}
      swing_knee: {phi_k_sw: 0.20357786554933743, dphi_k_sw: 0.13027857446304916, bias: -0.22688843815744325}
      stance_ankle: {phi_b: -0.052137059946185414, phi_k_st: 0.008815163003323006, phi_a_st: 0.17715456923628695, phi_a_sw: 0.02587451583910788, dphi_t_st: 0.043252783572382256, dphi_il: -0.07684117936172906, dphi_k_st: -0.07573943050685454, dphi_a_st: -0.005701769429774151, dphi_a_sw: 0.0159140263481526, bias: -0.5226042127953826}
      swing_ankle: {phi_a_sw: -0.09973971199555592, dphi_a_sw: -0.13343618855185008, bias: 0.029047674100480942}
      hip_adduction: {phi_a_st: 0.3297444934969001, dphi_a_st: -0.018775040907443415, phi_roll: 0.0701645795215905, phi_yaw: -0.09159447803621423, phi_add: 0.23235090333154623, dphi_roll: 0.2038351015303617, dphi_yaw: 0.03853518677422697, dphi_add: -0.009038033090864497, bias: 0.2059963587481393}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088705396727111, inter_leg: 0.9520584650406678, stance_knee: 0.9303791243877441, swing_knee: 0.8880843759589263, stance_ankle: 1.0941129479865412, swing_ankle: 1.0065627268203776, hip_adduction: 0.9467539502433258}
    pd_gains:
      upper_body: {kp: 36.948000000044296, kd: 1.2059306694444534}
      inter_leg: {kp: 28.141609387831068, kd: 0.30046572194829235}
      stance_knee: {kp: 39.65443422750381, kd: 1.2916162248163965}
      swing_knee: {kp: 2.809137860245074, kd: 0.09520018930467153}
      stance_ankle: {kp: 34.37382791854621, kd: 0.3633887893520371}
      swing_ankle: {kp: 6.7738333608080366, kd: 0.28888979531790415}
      hip_adduction: {kp: 15.383165896243005, kd: 1.112533230756567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15561285158885008, phi_a_st: -0.4685415773673613, dphi_b: -0.042403577912715464, dphi_k_st: 0.14644159729086445, dphi_k_sw: -0.024288140252896315, dphi_a_st: 0.08769971946095002, bias: -0.419130778142434}
      inter_leg: {phi_t_st: 0.0873300186635062, phi_il: 0.14125954155881906, phi_k_st: 0.04402564875524437, phi_k_sw: -0.16334313905683004, phi_a_st: 0.23484507710180325, dphi_il: -0.3277502806617607, bias: 0.5673602517886447}
      stance_knee: {phi_k_st: -0.09718034744998516, dphi_k_st: 0.24932970279782982, bias: 0.08973808326933029}
      swing_knee: {phi_k_sw: 0.18384487337571967, dphi_k_sw: 0.13010727957709167, bias: -0.24008391870889856}
      stance_ankle: {phi_b: -0.05939457035804799, phi_k_st: -0.0017621365871436853, phi_a_st: 0.18265014141927668, phi_a_sw: 0.06894731925722654, dphi_t_st: 0.05125236650277022, dphi_il: -0.06554503416361027, dphi_k_st: -0.04966334828107827, dphi_a_st: 0.018985796032909983, dphi_a_sw: 0.01752287839131821, bias: -0.5161530698508238}
      swing_ankle: {phi_a_sw: 0.0469221232371459, dphi_a_sw: -0.1196192698394902, bias: 0.04967114378918046}
      hip_adduction: {phi_a_st: 0.30682248919124283, dphi_a_st: -0.054249063160877076, phi_roll: 0.06245798188461978, phi_yaw: -0.07121820046000762, phi_add: 0.20421677354113865, dphi_roll: 0.21456774383683552, dphi_yaw: 0.06486402740157676, dphi_add: -0.012083801709037344, bias: 0.21907722514602115}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088705396727111, inter_leg: 0.9247732786932531, stance_knee: 0.949651554023068, swing_knee: 0.8880843759589263, stance_ankle: 1.0393960714867303, swing_ankle: 1.0065627268203776, hip_adduction: 0.920062587584865}
    pd_gains:
      upper_body: {kp: 36.95532592005391, kd: 1.1407500184843091}
      inter_leg: {kp: 28.13938644514953, kd: 0.30046572194829235}
      stance_knee: {kp: 39.65443422750381, kd: 1.2177376014610877}
      swing_knee: {kp: 2.809137860245074, kd: 0.08839861763364278}
      stance_ankle: {kp: 34.39968848185925, kd: 0.3633887893520371}
      swing_ankle: {kp: 6.7738333608080366, kd: 0.26773240574009005}
      hip_adduction: {kp: 15.383165896243005, kd: 1.112533230756567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13959300064429023, phi_a_st: -0.47509796856144193, dphi_b: -0.042403577912715464, dphi_k_st: 0.171099531708154, dphi_k_sw: -0.01963328395514073, dphi_a_st: 0.09064963615694718, bias: -0.4371943341816939}
      inter_leg: {phi_t_st: 0.0873300186635062, phi_il: 0.14125954155881906, phi_k_st: 0.024744700091098373, phi_k_sw: -0.16334313905683004, phi_a_st: 0.23484507710180325, dphi_il: -0.36835465283657776, bias: 0.5673602517886447}
      stance_knee: {phi_k_st: -0.09718034744998516, dphi_k_st: 0.24932970279782982, bias: 0.08837470274639378}
      swing_knee: {phi_k_sw: 0.18384487337571967, dphi_k_sw: 0.13010727957709167, bias: -0.23522197270994308}
      stance_ankle: {phi_b: -0.05939457035804799, phi_k_st: -0.01698049303239331, phi_a_st: 0.14390315144947888, phi_a_sw: 0.06894731925722654, dphi_t_st: 0.057027512660450676, dphi_il: -0.06554503416361027, dphi_k_st: -0.09201471072704277, dphi_a_st: 0.018985796032909983, dphi_a_sw: 0.01893928841022121, bias: -0.5037342479549028}
      swing_ankle: {phi_a_sw: 0.0469221232371459, dphi_a_sw: -0.1196192698394902, bias: 0.04967114378918046}
      hip_adduction: {phi_a_st: 0.30682248919124283, dphi_a_st: -0.054249063160877076, phi_roll: 0.06245798188461978, phi_yaw: -0.07121820046000762, phi_add: 0.20421677354113865, dphi_roll: 0.21456774383683552, dphi_yaw: 0.06486402740157676, dphi_add: -0.012083801709037344, bias: 0.21907722514602115}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463886918067342, inter_leg: 0.9543132766750785, stance_knee: 0.9162306101138411, swing_knee: 0.8970099527883036, stance_ankle: 1.1181385856533914, swing_ankle: 0.990347694532363, hip_adduction: 0.9905597141218754}
    pd_gains:
      upper_body: {kp: 36.94897916901278, kd: 1.1510081736597217}
      inter_leg: {kp: 28.129591731937783, kd: 0.309048762709111}
      stance_knee: {kp: 39.695682607809864, kd: 1.2920945182752706}
      swing_knee: {kp: 2.8121127889948703, kd: 0.09908974778804423}
      stance_ankle: {kp: 34.375978759451876, kd: 0.36840054424436053}
      swing_ankle: {kp: 6.764200326446037, kd: 0.2949137262224233}
      hip_adduction: {kp: 15.355225229331246, kd: 1.0519650188821836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13739254459814687, phi_a_st: -0.4225114296914274, dphi_b: -0.05468715170105286, dphi_k_st: 0.1701873404805933, dphi_k_sw: -0.03392670487638922, dphi_a_st: 0.09485523549068157, bias: -0.45768490327019956}
      inter_leg: {phi_t_st: 0.10471416627107118, phi_il: 0.14532789792747328, phi_k_st: 0.028972985214407554, phi_k_sw: -0.1533041558077591, phi_a_st: 0.21074172294063293, dphi_il: -0.36478914115415917, bias: 0.5958432955286994}
      stance_knee: {phi_k_st: -0.10587208363004613, dphi_k_st: 0.22311352575918447, bias: 0.10622811538815956}
      swing_knee: {phi_k_sw: 0.19903676028170436, dphi_k_sw: 0.11281096299361058, bias: -0.23818521357544464}
      stance_ankle: {phi_b: -0.06519689704879306, phi_k_st: -0.008812415988262937, phi_a_st: 0.14786197057777414, phi_a_sw: 0.04723048439797556, dphi_t_st: 0.07953221759568914, dphi_il: -0.07241559392964136, dphi_k_st: -0.08984935299511111, dphi_a_st: 0.01815525613389904, dphi_a_sw: 0.017175229849921293, bias: -0.4935981555141265}
      swing_ankle: {phi_a_sw: -0.10004489903999088, dphi_a_sw: -0.17159953101889838, bias: 0.04420253068568126}
      hip_adduction: {phi_a_st: 0.3055389733798881, dphi_a_st: -0.05124861968944345, phi_roll: 0.07523071246200479, phi_yaw: -0.0815270595865495, phi_add: 0.23225496973691753, dphi_roll: 0.20581383435560366, dphi_yaw: 0.08288515072333075, dphi_add: -0.009240999309637614, bias: 0.2274744849021304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9562320837730882, inter_leg: 0.9322310305776591, stance_knee: 0.947324989851795, swing_knee: 0.8998309441506726, stance_ankle: 1.0654417936954215, swing_ankle: 0.9824425686320926, hip_adduction: 0.9129730816092748}
    pd_gains:
      upper_body: {kp: 36.931217133101896, kd: 1.226705515936875}
      inter_leg: {kp: 28.146058685381007, kd: 0.3328251800068013}
      stance_knee: {kp: 39.706907454771894, kd: 1.218776850470618}
      swing_knee: {kp: 2.819338033875482, kd: 0.06324484982378292}
      stance_ankle: {kp: 34.3679255608516, kd: 0.3520221054605594}
      swing_ankle: {kp: 6.8124039426799925, kd: 0.28047688137895677}
      hip_adduction: {kp: 15.372913491898291, kd: 1.0391345151958766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15006035254629865, phi_a_st: -0.46653173934874786, dphi_b: -0.0502447994933094, dphi_k_st: 0.15481045317186531, dphi_k_sw: 0.0026250510353990715, dphi_a_st: 0.09102164976822262, bias: -0.4262202284284053}
      inter_leg: {phi_t_st: 0.10267598492089339, phi_il: 0.1749042545462061, phi_k_st: 0.053988020599383596, phi_k_sw: -0.13967886986759004, phi_a_st: 0.253413870934803, dphi_il: -0.3643975238025284, bias: 0.5692120761008436}
      stance_knee: {phi_k_st: -0.09059897800841062, dphi_k_st: 0.22061988176366862, bias: 0.09987002374789736}
      swing_knee: {phi_k_sw: 0.1694412402249555, dphi_k_sw: 0.11099685960669259, bias: -0.2288414897334921}
      stance_ankle: {phi_b: -0.08725371768727509, phi_k_st: -0.02890515537269034, phi_a_st: 0.14122050467904537, phi_a_sw: 0.03324648672944507, dphi_t_st: 0.05952260907973469, dphi_il: -0.06087784662948329, dphi_k_st: -0.0677773169711402, dphi_a_st: -0.013401413558227914, dphi_a_sw: 0.03284536599811561, bias: -0.535654303011187}
      swing_ankle: {phi_a_sw: -0.08795403814683804, dphi_a_sw: -0.11208633041461653, bias: 0.0194542010892649}
      hip_adduction: {phi_a_st: 0.30784554391021673, dphi_a_st: -0.009444927161645114, phi_roll: 0.06879816169705061, phi_yaw: -0.07357071805618048, phi_add: 0.23528686272650393, dphi_roll: 0.2145135547408524, dphi_yaw: 0.04798772055565104, dphi_add: 0.013920763412402563, bias: 0.20487165428786938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225867058473853, inter_leg: 0.9182220589443782, stance_knee: 0.9512636983939116, swing_knee: 0.8810427459648354, stance_ankle: 1.0332891394504706, swing_ankle: 1.0112330695097427, hip_adduction: 0.8994742546484488}
    pd_gains:
      upper_body: {kp: 36.94885040232774, kd: 1.15821973579703}
      inter_leg: {kp: 28.113189779336146, kd: 0.33098728021509743}
      stance_knee: {kp: 39.666366957755834, kd: 1.2406574180932923}
      swing_knee: {kp: 2.798515963954983, kd: 0.0572851584834763}
      stance_ankle: {kp: 34.38782087086674, kd: 0.34287312747213844}
      swing_ankle: {kp: 6.806081449123905, kd: 0.2754033468494961}
      hip_adduction: {kp: 15.345905711339528, kd: 1.0656675566668277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15093438666902853, phi_a_st: -0.43805634299066065, dphi_b: -0.06619478736827188, dphi_k_st: 0.14241150040386727, dphi_k_sw: 0.0017798103826806183, dphi_a_st: 0.05950145367128189, bias: -0.41868259291659365}
      inter_leg: {phi_t_st: 0.13440036864510868, phi_il: 0.15568287724349783, phi_k_st: 0.05269110201099043, phi_k_sw: -0.14288770121051678, phi_a_st: 0.20781778332229436, dphi_il: -0.3415988874180952, bias: 0.5620720963779401}
      stance_knee: {phi_k_st: -0.0799539483002808, dphi_k_st: 0.21062911686611674, bias: 0.09439908549052264}
      swing_knee: {phi_k_sw: 0.20483655555102695, dphi_k_sw: 0.12612976162292577, bias: -0.22746696052139811}
      stance_ankle: {phi_b: -0.05970805650829742, phi_k_st: 0.002648609537761488, phi_a_st: 0.18557916631872717, phi_a_sw: 0.08115240248819498, dphi_t_st: 0.05210569654430842, dphi_il: -0.0652346339026505, dphi_k_st: -0.0630229483057833, dphi_a_st: 0.018641787570859027, dphi_a_sw: 0.012880985091588535, bias: -0.5388080993414093}
      swing_ankle: {phi_a_sw: -0.09920972892134569, dphi_a_sw: -0.13340935613642296, bias: 0.042149954071665864}
      hip_adduction: {phi_a_st: 0.33177541396939136, dphi_a_st: -0.019737839000589563, phi_roll: 0.06914528701100632, phi_yaw: -0.08136634818342844, phi_add: 0.23552897665360917, dphi_roll: 0.1984524110793062, dphi_yaw: 0.05275610661541866, dphi_add: 0.0031844398109192695, bias: 0.216448435085064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.909118120503815, inter_leg: 0.9266279966495946, stance_knee: 0.953761088463002, swing_knee: 0.8960371960917134, stance_ankle: 1.1317952471830741, swing_ankle: 0.9883823960069549, hip_adduction: 0.9004331188912413}
    pd_gains:
      upper_body: {kp: 36.933033029933554, kd: 1.22858664543103}
      inter_leg: {kp: 28.13593218578266, kd: 0.3146570703672634}
      stance_knee: {kp: 39.67173776432485, kd: 1.311425459774447}
      swing_knee: {kp: 2.8351508354536317, kd: 0.09478218364287391}
      stance_ankle: {kp: 34.36731875029401, kd: 0.3677247618058087}
      swing_ankle: {kp: 6.806539021699405, kd: 0.29582370329732893}
      hip_adduction: {kp: 15.407115390900373, kd: 1.0777554645435248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15492970582600157, phi_a_st: -0.439475762649729, dphi_b: -0.04527774321471211, dphi_k_st: 0.17816198292126392, dphi_k_sw: -0.028345867068925473, dphi_a_st: 0.05965554357010313, bias: -0.40946485486249984}
      inter_leg: {phi_t_st: 0.10644641109706458, phi_il: 0.17347769966378263, phi_k_st: 0.03893712342793505, phi_k_sw: -0.14310875730309183, phi_a_st: 0.24496862624655827, dphi_il: -0.3565849051884128, bias: 0.5577694745575187}
      stance_knee: {phi_k_st: -0.09576803310340945, dphi_k_st: 0.22086432998227534, bias: 0.08708291032606724}
      swing_knee: {phi_k_sw: 0.2092681585345135, dphi_k_sw: 0.11994741982992846, bias: -0.23343270680952513}
      stance_ankle: {phi_b: -0.0753480575683565, phi_k_st: -0.0347638500635819, phi_a_st: 0.1676710425281155, phi_a_sw: 0.07696129412837549, dphi_t_st: 0.050199293904454316, dphi_il: -0.052666780474752886, dphi_k_st: -0.06026123042965376, dphi_a_st: 0.0013002318418567254, dphi_a_sw: 0.036741305395118884, bias: -0.5206309394640398}
      swing_ankle: {phi_a_sw: -0.08480703947181034, dphi_a_sw: -0.1562145916376315, bias: 0.03027950308740722}
      hip_adduction: {phi_a_st: 0.3101045070976145, dphi_a_st: -0.06626238038518405, phi_roll: 0.08136137788384838, phi_yaw: -0.08731150979624944, phi_add: 0.22880655720284493, dphi_roll: 0.22018455218382194, dphi_yaw: 0.04399538219720771, dphi_add: 8.829186254893234e-05, bias: 0.21482546127794422}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9208851626260313, inter_leg: 0.9199479828334359, stance_knee: 0.9554666215451784, swing_knee: 0.9000907561884138, stance_ankle: 1.0309342562247965, swing_ankle: 0.9631914112015365, hip_adduction: 0.9057273322163146}
    pd_gains:
      upper_body: {kp: 36.924158907161434, kd: 1.146033969079919}
      inter_leg: {kp: 28.10569827713667, kd: 0.25511841107975897}
      stance_knee: {kp: 39.66771701086803, kd: 1.2460781125649907}
      swing_knee: {kp: 2.812685119476277, kd: 0.06575295707080012}
      stance_ankle: {kp: 34.36267766297461, kd: 0.3582139944083776}
      swing_ankle: {kp: 6.7910400703421825, kd: 0.2807851855776185}
      hip_adduction: {kp: 15.353599049530658, kd: 1.0227636359791443}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1463489450324411, phi_a_st: -0.4411911626371069, dphi_b: -0.04926048438680396, dphi_k_st: 0.1510354332814177, dphi_k_sw: 0.005521852525783493, dphi_a_st: 0.1131220958353641, bias: -0.4205633379975606}
      inter_leg: {phi_t_st: 0.11376849354754454, phi_il: 0.16881908421434463, phi_k_st: 0.05542064789914691, phi_k_sw: -0.14427953066395421, phi_a_st: 0.2154067817789887, dphi_il: -0.34227040992119123, bias: 0.550775519039078}
      stance_knee: {phi_k_st: -0.1304012951682984, dphi_k_st: 0.21902070416649255, bias: 0.10016983871966591}
      swing_knee: {phi_k_sw: 0.15447433710984598, dphi_k_sw: 0.11593648962112076, bias: -0.2471428668607544}
      stance_ankle: {phi_b: -0.05119842668598329, phi_k_st: 0.00808941050124641, phi_a_st: 0.1461757827374769, phi_a_sw: 0.0324466221278934, dphi_t_st: 0.06812672202769933, dphi_il: -0.05644126804796507, dphi_k_st: -0.06535229621959984, dphi_a_st: -0.01438932649734512, dphi_a_sw: 0.01513014391111882, bias: -0.5329749604058822}
      swing_ankle: {phi_a_sw: -0.09747440921927683, dphi_a_sw: -0.13129933121159523, bias: 0.027548052778578868}
      hip_adduction: {phi_a_st: 0.32527236174667173, dphi_a_st: -0.022897986199604946, phi_roll: 0.08014858714695637, phi_yaw: -0.056334536453071404, phi_add: 0.23892279657883572, dphi_roll: 0.2036763612600756, dphi_yaw: 0.06096917224559447, dphi_add: 0.013826209817970055, bias: 0.2234420637787506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9132579322457612, inter_leg: 0.908774789434566, stance_knee: 0.9709441735020649, swing_knee: 0.8728248034425695, stance_ankle: 1.0459761344428613, swing_ankle: 0.9918088065009351, hip_adduction: 0.9146159629643349}
    pd_gains:
      upper_body: {kp: 36.941466143146485, kd: 1.1463976735718096}
      inter_leg: {kp: 28.13261322050878, kd: 0.3085818956818964}
      stance_knee: {kp: 39.6715494374061, kd: 1.27558936193567}
      swing_knee: {kp: 2.805347646134244, kd: 0.07762559888854814}
      stance_ankle: {kp: 34.37437545071633, kd: 0.3688657641352947}
      swing_ankle: {kp: 6.810063159158043, kd: 0.2894536627256282}
      hip_adduction: {kp: 15.345309268580328, kd: 1.1072335755216103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15008032667398757, phi_a_st: -0.46721720428224456, dphi_b: -0.04276053373168013, dphi_k_st: 0.15419003708753332, dphi_k_sw: -0.0016307693678522788, dphi_a_st: 0.09741885000765726, bias: -0.41164945729368047}
      inter_leg: {phi_t_st: 0.1260551536841648, phi_il: 0.1743774624469984, phi_k_st: 0.0557598898593271, phi_k_sw: -0.1511765122212917, phi_a_st: 0.22975832409191752, dphi_il: -0.35636026646922975, bias: 0.5647531267984423}
      stance_knee: {phi_k_st: -0.08979331751193292, dphi_k_st: 0.21667294654132432, bias: 0.08335470917726036}
      swing_knee: {phi_k_sw: 0.2133157471007336, dphi_k_sw: 0.11680982790707933, bias: -0.23993097436621658}
      stance_ankle: {phi_b: -0.07676513326440336, phi_k_st: -0.004571051552782297, phi_a_st: 0.13590870649987533, phi_a_sw: 0.0677579986977675, dphi_t_st: 0.05071896692508467, dphi_il: -0.04337897517614428, dphi_k_st: -0.04014714129454985, dphi_a_st: 0.03571328881521391, dphi_a_sw: 0.020551631967206788, bias: -0.5338736212784306}
      swing_ankle: {phi_a_sw: -0.09728700966827886, dphi_a_sw: -0.12477363292929487, bias: 0.03807277548240677}
      hip_adduction: {phi_a_st: 0.3098280866820031, dphi_a_st: -0.05718769040448084, phi_roll: 0.07255789220833109, phi_yaw: -0.08618900134023569, phi_add: 0.2352895628691595, dphi_roll: 0.21427495227356208, dphi_yaw: 0.04080824777160686, dphi_add: 0.002409611561299375, bias: 0.21755926525054775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8922725865362096, inter_leg: 0.9318356272101451, stance_knee: 0.9420778810358303, swing_knee: 0.8957075321979532, stance_ankle: 1.0404744305615576, swing_ankle: 0.9827002242987515, hip_adduction: 0.9121651897249201}
    pd_gains:
      upper_body: {kp: 36.91877609811971, kd: 1.2216978129468437}
      inter_leg: {kp: 28.138393333675413, kd: 0.31692918872292364}
      stance_knee: {kp: 39.67576191247822, kd: 1.2322362146615164}
      swing_knee: {kp: 2.8188334418650123, kd: 0.0808778902375088}
      stance_ankle: {kp: 34.366245967583154, kd: 0.34567588689556733}
      swing_ankle: {kp: 6.823199847232502, kd: 0.2860045218171604}
      hip_adduction: {kp: 15.383398173482265, kd: 1.0903759153167072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16081998881457762, phi_a_st: -0.4327893598675254, dphi_b: -0.03315720433630022, dphi_k_st: 0.15589120598408326, dphi_k_sw: 0.005370156868157654, dphi_a_st: 0.05787935515774076, bias: -0.4128096792189023}
      inter_leg: {phi_t_st: 0.12119884089329502, phi_il: 0.17476207480338368, phi_k_st: 0.06455676447381983, phi_k_sw: -0.137716895918903, phi_a_st: 0.22733681824354948, dphi_il: -0.35663850307013983, bias: 0.5656490652902658}
      stance_knee: {phi_k_st: -0.0989114841068505, dphi_k_st: 0.21294565442356, bias: 0.08418637687653717}
      swing_knee: {phi_k_sw: 0.20803055423004452, dphi_k_sw: 0.12737026257187448, bias: -0.23288282075660865}
      stance_ankle: {phi_b: -0.09497270961223281, phi_k_st: -0.021239947914966487, phi_a_st: 0.1738754615611618, phi_a_sw: 0.07502139070778252, dphi_t_st: 0.07303879992669858, dphi_il: -0.047797168520300304, dphi_k_st: -0.07769740154279349, dphi_a_st: -0.011522790921045998, dphi_a_sw: 0.033450908696433065, bias: -0.5258031440464699}
      swing_ankle: {phi_a_sw: -0.10742280853366518, dphi_a_sw: -0.10566481035092426, bias: 0.030449420720197906}
      hip_adduction: {phi_a_st: 0.3057429750785971, dphi_a_st: -0.0448133879936576, phi_roll: 0.08766086947608491, phi_yaw: -0.07656064152383103, phi_add: 0.24181762428846573, dphi_roll: 0.1973864322362111, dphi_yaw: 0.029450375011653082, dphi_add: -0.009854676245882833, bias: 0.21587358580954832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934588153842329, inter_leg: 0.9344387954912374, stance_knee: 0.9631249938132415, swing_knee: 0.8799690398677938, stance_ankle: 1.0577219405884732, swing_ankle: 0.9678118848274155, hip_adduction: 0.933877274096921}
    pd_gains:
      upper_body: {kp: 36.931592110915915, kd: 1.128283428570262}
      inter_leg: {kp: 28.14816152963718, kd: 0.293781842069202}
      stance_knee: {kp: 39.644997218697654, kd: 1.2595393491063303}
      swing_knee: {kp: 2.7963729078282977, kd: 0.06692256680462903}
      stance_ankle: {kp: 34.38115847053795, kd: 0.3719018458468148}
      swing_ankle: {kp: 6.769004181926725, kd: 0.26720049865511475}
      hip_adduction: {kp: 15.346593677900838, kd: 1.0506610079333254}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15668003814837353, phi_a_st: -0.4336284299550204, dphi_b: -0.04593399102154296, dphi_k_st: 0.15626334558396437, dphi_k_sw: 0.009044497773259762, dphi_a_st: 0.05033367069781642, bias: -0.418978192103125}
      inter_leg: {phi_t_st: 0.10378505301238271, phi_il: 0.16810582101721985, phi_k_st: 0.05634845043642529, phi_k_sw: -0.14165614748332628, phi_a_st: 0.23882035755714323, dphi_il: -0.37132408965118197, bias: 0.5787291953600261}
      stance_knee: {phi_k_st: -0.0777369496255822, dphi_k_st: 0.20656934661474094, bias: 0.08722538004498917}
      swing_knee: {phi_k_sw: 0.22195134286518686, dphi_k_sw: 0.13308047365447853, bias: -0.21628644054586826}
      stance_ankle: {phi_b: -0.082102595196707, phi_k_st: -0.029588258772031868, phi_a_st: 0.14197000365717358, phi_a_sw: 0.01220661236797663, dphi_t_st: 0.030297476639655763, dphi_il: -0.044306378528151016, dphi_k_st: -0.09770692680004911, dphi_a_st: -0.019074054176800116, dphi_a_sw: 0.007223635512637823, bias: -0.5510586167502697}
      swing_ankle: {phi_a_sw: -0.11086479436807423, dphi_a_sw: -0.13051487633665657, bias: 0.03179521811842275}
      hip_adduction: {phi_a_st: 0.3030978577550303, dphi_a_st: -0.01647428519825928, phi_roll: 0.0908448317234099, phi_yaw: -0.06671901747058942, phi_add: 0.24058225347886375, dphi_roll: 0.19204383383735346, dphi_yaw: 0.06642470240671408, dphi_add: -0.011999037576570051, bias: 0.20808388493788144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978626842395317, inter_leg: 0.9336514295036049, stance_knee: 0.9678183693881452, swing_knee: 0.8927583442536509, stance_ankle: 1.0408258689598426, swing_ankle: 1.006850937723858, hip_adduction: 0.9211962099771607}
    pd_gains:
      upper_body: {kp: 36.913622887986655, kd: 1.1337281130365418}
      inter_leg: {kp: 28.126862594317707, kd: 0.3241083919264954}
      stance_knee: {kp: 39.64870079778652, kd: 1.2571000960425278}
      swing_knee: {kp: 2.7919194401173657, kd: 0.07854190027961577}
      stance_ankle: {kp: 34.39675728374696, kd: 0.3376561238985228}
      swing_ankle: {kp: 6.784137540599527, kd: 0.2769402058707378}
      hip_adduction: {kp: 15.383366554165027, kd: 1.0544273752660065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15960586226690884, phi_a_st: -0.4399156808173307, dphi_b: -0.05820826617598486, dphi_k_st: 0.16106092375545814, dphi_k_sw: 0.011722570226285731, dphi_a_st: 0.054927754857490504, bias: -0.41353567331673136}
      inter_leg: {phi_t_st: 0.1213002224901933, phi_il: 0.17242038486654648, phi_k_st: 0.0693830980847115, phi_k_sw: -0.15580711296591052, phi_a_st: 0.23107384270082929, dphi_il: -0.36693486629007127, bias: 0.5606200017574101}
      stance_knee: {phi_k_st: -0.0975909698283485, dphi_k_st: 0.20623519556731307, bias: 0.10846206406073866}
      swing_knee: {phi_k_sw: 0.21332116958611752, dphi_k_sw: 0.13437202229760847, bias: -0.23163363699713113}
      stance_ankle: {phi_b: -0.09564494720095118, phi_k_st: -0.04033605469214706, phi_a_st: 0.1736040670118502, phi_a_sw: 0.06720525476566949, dphi_t_st: 0.06956659587557311, dphi_il: -0.05223872469755577, dphi_k_st: -0.110036635304908, dphi_a_st: 0.00091358053617311, dphi_a_sw: 0.029654641533846796, bias: -0.5186295008267756}
      swing_ankle: {phi_a_sw: -0.1071232683767018, dphi_a_sw: -0.10388521539821076, bias: 0.030109683872330824}
      hip_adduction: {phi_a_st: 0.304091858970395, dphi_a_st: -0.05942886785219721, phi_roll: 0.08036208616014777, phi_yaw: -0.07081606685900359, phi_add: 0.24697171072449606, dphi_roll: 0.19457968982393706, dphi_yaw: 0.039971539679885974, dphi_add: -0.014574496999139094, bias: 0.2166541818200517}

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
    learning_rates: {upper_body: 0.8818181363922021, inter_leg: 0.9796868121239087, stance_knee: 0.9365597912762135, swing_knee: 0.8845636026495926, stance_ankle: 1.0779293359750752, swing_ankle: 0.960246360874623, hip_adduction: 0.9370930917890152}
    pd_gains:
      upper_body: {kp: 36.930970881635, kd: 1.1432108135401522}
      inter_leg: {kp: 28.120108942810404, kd: 0.3106644322376097}
      stance_knee: {kp: 39.6974455568384, kd: 1.241645052506763}
      swing_knee: {kp: 2.803056812536482, kd: 0.09043917660477699}
      stance_ankle: {kp: 34.362305801973065, kd: 0.3536590341842729}
      swing_ankle: {kp: 6.81286344742934, kd: 0.3169031460375196}
      hip_adduction: {kp: 15.405891115186941, kd: 1.0395928779923853}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14700763283174775, phi_a_st: -0.45397688370458594, dphi_b: -0.051888289073112624, dphi_k_st: 0.15278370376242142, dphi_k_sw: 0.01312417692283352, dphi_a_st: 0.09420782615085362, bias: -0.42111034170997175}
      inter_leg: {phi_t_st: 0.08118197539637663, phi_il: 0.16820255079442892, phi_k_st: 0.04710927381549202, phi_k_sw: -0.1334653090197781, phi_a_st: 0.1964228215614201, dphi_il: -0.3764941857658706, bias: 0.5644207137913927}
      stance_knee: {phi_k_st: -0.10816498895784264, dphi_k_st: 0.21911520645707575, bias: 0.06934702645561348}
      swing_knee: {phi_k_sw: 0.2052609224702806, dphi_k_sw: 0.12080860940646866, bias: -0.21575625483025537}
      stance_ankle: {phi_b: -0.08888694760360395, phi_k_st: -0.011377195695003822, phi_a_st: 0.159011126727012, phi_a_sw: 0.07213176273293556, dphi_t_st: 0.053489673125384614, dphi_il: -0.07465045051913255, dphi_k_st: -0.023927487820000086, dphi_a_st: 0.0019854192921645157, dphi_a_sw: 0.028288114912902396, bias: -0.5543362075117477}
      swing_ankle: {phi_a_sw: -0.09733154050109238, dphi_a_sw: -0.14218434835503257, bias: 0.026150354165927706}
      hip_adduction: {phi_a_st: 0.30507009478414815, dphi_a_st: -0.07725421412249674, phi_roll: 0.09809442790421982, phi_yaw: -0.06024080151796024, phi_add: 0.23971895166659515, dphi_roll: 0.2078700822296033, dphi_yaw: 0.06696514805458986, dphi_add: 0.001483161312957818, bias: 0.19134915829919547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915580895683237, inter_leg: 0.9571355383774693, stance_knee: 0.965652433294952, swing_knee: 0.9077230625600948, stance_ankle: 1.0422581148067878, swing_ankle: 0.9989587313935464, hip_adduction: 0.9419885262451818}
    pd_gains:
      upper_body: {kp: 36.95066672625357, kd: 1.1345705537410826}
      inter_leg: {kp: 28.134572136904847, kd: 0.31817590730848205}
      stance_knee: {kp: 39.65100676026947, kd: 1.2624738772250557}
      swing_knee: {kp: 2.784611028398172, kd: 0.07408454549152878}
      stance_ankle: {kp: 34.36573278684135, kd: 0.3473039395555513}
      swing_ankle: {kp: 6.828936458500709, kd: 0.31584134412087245}
      hip_adduction: {kp: 15.393441603134853, kd: 1.0647342069627148}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16080190462547914, phi_a_st: -0.4770277867032683, dphi_b: -0.06424119807286965, dphi_k_st: 0.16391775568653308, dphi_k_sw: -0.012660094667801436, dphi_a_st: 0.09479553959945457, bias: -0.42045814142435933}
      inter_leg: {phi_t_st: 0.08130063874067081, phi_il: 0.1710656255311965, phi_k_st: 0.05055786799511999, phi_k_sw: -0.13450775523828679, phi_a_st: 0.20472920479486345, dphi_il: -0.3711529491201687, bias: 0.5440457046969229}
      stance_knee: {phi_k_st: -0.07802334645229818, dphi_k_st: 0.22582289379611006, bias: 0.08171331274568036}
      swing_knee: {phi_k_sw: 0.1948452592683471, dphi_k_sw: 0.10942158214199992, bias: -0.24831715910948565}
      stance_ankle: {phi_b: -0.06150075567274428, phi_k_st: -0.01684428962136161, phi_a_st: 0.12911966393622723, phi_a_sw: 0.03830495438360402, dphi_t_st: 0.03845233535615362, dphi_il: -0.06613905685665458, dphi_k_st: -0.08097361466568648, dphi_a_st: -0.00046775270003165254, dphi_a_sw: 0.04245375192621688, bias: -0.5229769188582519}
      swing_ankle: {phi_a_sw: -0.12201205537692904, dphi_a_sw: -0.0940789981005492, bias: 0.003535753548135024}
      hip_adduction: {phi_a_st: 0.29254505624399857, dphi_a_st: -0.0625177693380936, phi_roll: 0.07480949812789661, phi_yaw: -0.08607749002880725, phi_add: 0.21224090574749863, dphi_roll: 0.1915022645611958, dphi_yaw: 0.09868768495607202, dphi_add: 0.007678213691631857, bias: 0.20144668125255977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8828692332040647, inter_leg: 0.9307753048483912, stance_knee: 0.9541784112945291, swing_knee: 0.8912361005347148, stance_ankle: 1.065946829892389, swing_ankle: 1.0081313367446874, hip_adduction: 0.9486475622054109}
    pd_gains:
      upper_body: {kp: 36.926347028428715, kd: 1.1217157950564571}
      inter_leg: {kp: 28.15319219450387, kd: 0.3330916291569334}
      stance_knee: {kp: 39.70996317003555, kd: 1.2137931989524786}
      swing_knee: {kp: 2.8137250751912606, kd: 0.07614673481808812}
      stance_ankle: {kp: 34.39465145028601, kd: 0.34907566189972666}
      swing_ankle: {kp: 6.832487132586544, kd: 0.31483029880482566}
      hip_adduction: {kp: 15.370566839844429, kd: 1.0505409489333204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1714652375019535, phi_a_st: -0.45478082815650644, dphi_b: -0.04217132340499932, dphi_k_st: 0.15764861174223826, dphi_k_sw: 0.018247768254124143, dphi_a_st: 0.08102499289646159, bias: -0.4174531975215284}
      inter_leg: {phi_t_st: 0.10197195891218092, phi_il: 0.16708968090347262, phi_k_st: 0.044279991058857084, phi_k_sw: -0.14538124671172664, phi_a_st: 0.21308819747306368, dphi_il: -0.36307172244193703, bias: 0.5777345646285159}
      stance_knee: {phi_k_st: -0.0840416056091693, dphi_k_st: 0.21619119966494357, bias: 0.06875199621347175}
      swing_knee: {phi_k_sw: 0.21556401544348047, dphi_k_sw: 0.08940580991014571, bias: -0.19321777793677025}
      stance_ankle: {phi_b: -0.06807962998840164, phi_k_st: -0.03594168245946045, phi_a_st: 0.13675155492831606, phi_a_sw: 0.06047725716466311, dphi_t_st: 0.038814616092981896, dphi_il: -0.0679796156268733, dphi_k_st: -0.09377899804420627, dphi_a_st: 0.031530448998358454, dphi_a_sw: 0.02375876721431903, bias: -0.5533711675052362}
      swing_ankle: {phi_a_sw: -0.11476813465543491, dphi_a_sw: -0.1366758801705635, bias: 0.02457372460377924}
      hip_adduction: {phi_a_st: 0.31795128571007536, dphi_a_st: -0.02186647075199744, phi_roll: 0.09135001595672096, phi_yaw: -0.06213980021266887, phi_add: 0.23035462759426378, dphi_roll: 0.21948074621868457, dphi_yaw: 0.0717846403550872, dphi_add: -0.002425259907526853, bias: 0.20741626906676297}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8887022156374768, inter_leg: 0.918173437757017, stance_knee: 0.949917353874036, swing_knee: 0.8918536952839802, stance_ankle: 1.0634701893733443, swing_ankle: 0.9422360894984858, hip_adduction: 0.9183003995988914}
    pd_gains:
      upper_body: {kp: 36.949387957961505, kd: 1.1458520443087468}
      inter_leg: {kp: 28.14588235024682, kd: 0.3160234504676002}
      stance_knee: {kp: 39.640693153400974, kd: 1.224771459793873}
      swing_knee: {kp: 2.805353178163461, kd: 0.09087546929548837}
      stance_ankle: {kp: 34.3950729011853, kd: 0.36985830230428923}
      swing_ankle: {kp: 6.818119464826592, kd: 0.3006126636368569}
      hip_adduction: {kp: 15.371205924249338, kd: 1.0013816206462585}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13861449013524335, phi_a_st: -0.4506070886958805, dphi_b: -0.05611253735080408, dphi_k_st: 0.14779009068952292, dphi_k_sw: 0.017891283566281724, dphi_a_st: 0.06055422564863128, bias: -0.4126301357170933}
      inter_leg: {phi_t_st: 0.10744805325833681, phi_il: 0.17012438768116217, phi_k_st: 0.03441245419349881, phi_k_sw: -0.14623860737579772, phi_a_st: 0.1999454666041406, dphi_il: -0.37366606123402146, bias: 0.5560646077542128}
      stance_knee: {phi_k_st: -0.12819055162493231, dphi_k_st: 0.2100635399163575, bias: 0.09358433018195149}
      swing_knee: {phi_k_sw: 0.22021720212334353, dphi_k_sw: 0.13846019917152086, bias: -0.23900474290059937}
      stance_ankle: {phi_b: -0.0616848267379378, phi_k_st: -0.002029376124590621, phi_a_st: 0.1591809620480156, phi_a_sw: 0.1151695349877828, dphi_t_st: 0.09160976534029268, dphi_il: -0.05963931702864372, dphi_k_st: -0.0884061154874019, dphi_a_st: -0.006729813910169161, dphi_a_sw: 0.016617010357388516, bias: -0.5100674866728623}
      swing_ankle: {phi_a_sw: -0.10768951707887306, dphi_a_sw: -0.1392280522212072, bias: 0.0223168932312972}
      hip_adduction: {phi_a_st: 0.30722241821308066, dphi_a_st: -0.07039806658760435, phi_roll: 0.09181264664726226, phi_yaw: -0.08746405803388901, phi_add: 0.23912748528633776, dphi_roll: 0.21541975090164936, dphi_yaw: 0.058797613758585617, dphi_add: -0.0045471899450418365, bias: 0.2282454024850496}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.889961671117168, inter_leg: 0.9015200250916228, stance_knee: 0.9515257877150362, swing_knee: 0.8970758250549457, stance_ankle: 1.0590385319238589, swing_ankle: 1.0084193087281061, hip_adduction: 0.9394712720936749}
    pd_gains:
      upper_body: {kp: 36.9119118947884, kd: 1.1427604674188203}
      inter_leg: {kp: 28.110337558648123, kd: 0.31239100192098923}
      stance_knee: {kp: 39.69435109392747, kd: 1.243378334983152}
      swing_knee: {kp: 2.8036432511786233, kd: 0.07527582305567466}
      stance_ankle: {kp: 34.374842564230896, kd: 0.36313542399819937}
      swing_ankle: {kp: 6.81272514563967, kd: 0.31731089448082145}
      hip_adduction: {kp: 15.37031811624841, kd: 1.0351314509797722}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15998004811190034, phi_a_st: -0.4896418784209822, dphi_b: -0.07173100737864382, dphi_k_st: 0.14162406643387224, dphi_k_sw: -0.02215394943265051, dphi_a_st: 0.10988254278044784, bias: -0.41296935864249357}
      inter_leg: {phi_t_st: 0.0964782186842956, phi_il: 0.14842476942755925, phi_k_st: 0.034335639358200554, phi_k_sw: -0.142811448828356, phi_a_st: 0.21795932883493652, dphi_il: -0.3723864414070022, bias: 0.551499015821791}
      stance_knee: {phi_k_st: -0.10032195984050808, dphi_k_st: 0.22766929521075527, bias: 0.07832723215758731}
      swing_knee: {phi_k_sw: 0.2143928348912139, dphi_k_sw: 0.1181123020494191, bias: -0.197526255120239}
      stance_ankle: {phi_b: -0.0534423359721404, phi_k_st: -0.017093568004362757, phi_a_st: 0.15965734936272902, phi_a_sw: 0.02587963947108858, dphi_t_st: 0.04443522552043337, dphi_il: -0.05591022442711662, dphi_k_st: -0.0807253303850899, dphi_a_st: 0.011586794093366866, dphi_a_sw: 0.024422726436406465, bias: -0.5319869077414975}
      swing_ankle: {phi_a_sw: -0.12132359167606141, dphi_a_sw: -0.10120262669822905, bias: 0.006476446878909291}
      hip_adduction: {phi_a_st: 0.31704520921691565, dphi_a_st: -0.05011181627868033, phi_roll: 0.09544317903977419, phi_yaw: -0.08254036141741317, phi_add: 0.23250725756729382, dphi_roll: 0.21455572529923958, dphi_yaw: 0.11464217346732193, dphi_add: -0.015228695468080167, bias: 0.17755344177835547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8891776602896015, inter_leg: 0.9182475738880939, stance_knee: 0.9669346446143541, swing_knee: 0.8891404609967853, stance_ankle: 1.06720753793112, swing_ankle: 0.9889442007970995, hip_adduction: 0.9807342761847188}
    pd_gains:
      upper_body: {kp: 36.91780324806765, kd: 1.2389732077653377}
      inter_leg: {kp: 28.136614151588702, kd: 0.23573761327946202}
      stance_knee: {kp: 39.653733676285306, kd: 1.225243136876232}
      swing_knee: {kp: 2.7912805752954255, kd: 0.06532531360103959}
      stance_ankle: {kp: 34.392515805166816, kd: 0.3752304122893391}
      swing_ankle: {kp: 6.821336306664902, kd: 0.2937880405009966}
      hip_adduction: {kp: 15.415132817100005, kd: 1.0185419043165864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15968969493508955, phi_a_st: -0.45777818993764646, dphi_b: -0.05193339353195138, dphi_k_st: 0.17851587425141652, dphi_k_sw: 0.005459964562056404, dphi_a_st: 0.04478162930219699, bias: -0.41006167833406654}
      inter_leg: {phi_t_st: 0.0952610683110086, phi_il: 0.13126997302662094, phi_k_st: 0.051407113735323036, phi_k_sw: -0.1392884667733491, phi_a_st: 0.21009298315150915, dphi_il: -0.37345962173882596, bias: 0.5421111122593394}
      stance_knee: {phi_k_st: -0.10093895273909796, dphi_k_st: 0.2284215693279967, bias: 0.08510997330830773}
      swing_knee: {phi_k_sw: 0.215480721335423, dphi_k_sw: 0.13190375417802552, bias: -0.22009367421225803}
      stance_ankle: {phi_b: -0.08923399757913314, phi_k_st: -0.004679070731485654, phi_a_st: 0.1469925387771499, phi_a_sw: 0.04311621863741932, dphi_t_st: 0.04328042497503107, dphi_il: -0.07862617973271714, dphi_k_st: -0.03205661096470161, dphi_a_st: -0.017365532460865904, dphi_a_sw: 0.02097213361932503, bias: -0.5357825066017933}
      swing_ankle: {phi_a_sw: -0.10817011509131302, dphi_a_sw: -0.1382544465973505, bias: 0.04085204061356958}
      hip_adduction: {phi_a_st: 0.3122889222954031, dphi_a_st: -0.06724062937669055, phi_roll: 0.07866714624497494, phi_yaw: -0.06976955156224157, phi_add: 0.2358454898113222, dphi_roll: 0.21238894346047882, dphi_yaw: 0.008615382901941351, dphi_add: 0.02325252136187845, bias: 0.21952008553379818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9081370570146808, inter_leg: 0.9081127806074923, stance_knee: 0.9712624743176974, swing_knee: 0.8814249207511599, stance_ankle: 1.0711414678944735, swing_ankle: 1.0000461192352457, hip_adduction: 0.924991390978643}
    pd_gains:
      upper_body: {kp: 36.92766896515615, kd: 1.123039310327198}
      inter_leg: {kp: 28.129124279615688, kd: 0.2975736456007201}
      stance_knee: {kp: 39.65260583146779, kd: 1.298446872533912}
      swing_knee: {kp: 2.811927189871695, kd: 0.07694634796016174}
      stance_ankle: {kp: 34.377821898880875, kd: 0.3790709604286056}
      swing_ankle: {kp: 6.813248435873163, kd: 0.3087331920034047}
      hip_adduction: {kp: 15.357985843448674, kd: 1.04591445853457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12998191386760116, phi_a_st: -0.44777645029569463, dphi_b: -0.046961699804516074, dphi_k_st: 0.18349779513580505, dphi_k_sw: 0.026960258477749084, dphi_a_st: 0.0932125370436589, bias: -0.41236648287038724}
      inter_leg: {phi_t_st: 0.09137746598643261, phi_il: 0.17232135406392116, phi_k_st: 0.03170870021557202, phi_k_sw: -0.1544291145899008, phi_a_st: 0.2039342319757602, dphi_il: -0.3518042472940724, bias: 0.5571000940721796}
      stance_knee: {phi_k_st: -0.10860884686432141, dphi_k_st: 0.20815107081688794, bias: 0.08433777371159087}
      swing_knee: {phi_k_sw: 0.1977040091575561, dphi_k_sw: 0.12357382820589863, bias: -0.2098408175721271}
      stance_ankle: {phi_b: -0.09211683302716173, phi_k_st: -0.008931125357773066, phi_a_st: 0.13829184330002767, phi_a_sw: 0.030388426200512346, dphi_t_st: 0.04267191833590866, dphi_il: -0.08267926840053602, dphi_k_st: -0.10780639579540509, dphi_a_st: 0.023697684563909124, dphi_a_sw: 0.03694896357864359, bias: -0.5286257196800612}
      swing_ankle: {phi_a_sw: -0.10679925587678661, dphi_a_sw: -0.13569740360247654, bias: 0.0065555414764654875}
      hip_adduction: {phi_a_st: 0.3010968591195205, dphi_a_st: -0.060296540223387304, phi_roll: 0.09168509846126592, phi_yaw: -0.08087137438087925, phi_add: 0.2557986590781752, dphi_roll: 0.2071932344608577, dphi_yaw: 0.039574037190678084, dphi_add: -0.006128059269283703, bias: 0.21021403824641266}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8810375709728406, inter_leg: 0.9689893619013109, stance_knee: 0.9493941131561, swing_knee: 0.8933645281244326, stance_ankle: 1.0974620354142606, swing_ankle: 0.9663909463763175, hip_adduction: 0.9382033727518373}
    pd_gains:
      upper_body: {kp: 36.95445870335934, kd: 1.1457821174181189}
      inter_leg: {kp: 28.15092076703558, kd: 0.3255261414155625}
      stance_knee: {kp: 39.71065624247362, kd: 1.2372479015291888}
      swing_knee: {kp: 2.820572793600163, kd: 0.07536448045911508}
      stance_ankle: {kp: 34.38000232680993, kd: 0.3619093085407543}
      swing_ankle: {kp: 6.803580712965708, kd: 0.30248343472889405}
      hip_adduction: {kp: 15.367830876607828, kd: 1.047625975556989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1581150215976042, phi_a_st: -0.45977075590805977, dphi_b: -0.03200641683392289, dphi_k_st: 0.16761336764203946, dphi_k_sw: 0.017099628240995764, dphi_a_st: 0.08676114758346926, bias: -0.4135477511871523}
      inter_leg: {phi_t_st: 0.10493934233913053, phi_il: 0.1748615678657595, phi_k_st: 0.04716850651932986, phi_k_sw: -0.1476895606303708, phi_a_st: 0.21759444985841636, dphi_il: -0.3574822386194143, bias: 0.5725370997649488}
      stance_knee: {phi_k_st: -0.09068339742826756, dphi_k_st: 0.2595619628226647, bias: 0.09282131046726569}
      swing_knee: {phi_k_sw: 0.20194295592598488, dphi_k_sw: 0.13453158226937223, bias: -0.20663357284515782}
      stance_ankle: {phi_b: -0.09287210979812482, phi_k_st: -0.017785775616711436, phi_a_st: 0.1610424681362312, phi_a_sw: 0.07831510257379964, dphi_t_st: 0.03470351140789844, dphi_il: -0.0706585930080288, dphi_k_st: -0.09025136392411508, dphi_a_st: -0.0029308124193110395, dphi_a_sw: 0.03235483047836424, bias: -0.5199157542605299}
      swing_ankle: {phi_a_sw: -0.08512652388129535, dphi_a_sw: -0.09712575636275518, bias: 0.02114520473126405}
      hip_adduction: {phi_a_st: 0.3117934384109511, dphi_a_st: -0.06705400941522392, phi_roll: 0.09582184492064752, phi_yaw: -0.06934273911563091, phi_add: 0.2531709250091465, dphi_roll: 0.22101665566543918, dphi_yaw: 0.09505226230708268, dphi_add: -0.0031367088434148455, bias: 0.21484021809522516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8793449569294033, inter_leg: 0.9274559342685961, stance_knee: 0.9581283839276741, swing_knee: 0.9115324342550319, stance_ankle: 1.0829827015896785, swing_ankle: 1.0037120256650092, hip_adduction: 0.9527756572069838}
    pd_gains:
      upper_body: {kp: 36.917155587909306, kd: 1.1411268384514306}
      inter_leg: {kp: 28.110368836131027, kd: 0.3377055591732346}
      stance_knee: {kp: 39.665818703955594, kd: 1.2280720038321884}
      swing_knee: {kp: 2.810692137371025, kd: 0.07293341845890555}
      stance_ankle: {kp: 34.38761858506988, kd: 0.3561071902903737}
      swing_ankle: {kp: 6.837922427600989, kd: 0.25656451552194065}
      hip_adduction: {kp: 15.389708837613016, kd: 1.0600339556904521}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1723040572301094, phi_a_st: -0.4674416470645371, dphi_b: -0.04125575600300986, dphi_k_st: 0.15361323650899616, dphi_k_sw: 0.018820445565636786, dphi_a_st: 0.09309730881139601, bias: -0.41805026579977494}
      inter_leg: {phi_t_st: 0.10777471295341697, phi_il: 0.16777542925947259, phi_k_st: 0.03355550466552831, phi_k_sw: -0.13265000988387685, phi_a_st: 0.2279211609505545, dphi_il: -0.36844860602811297, bias: 0.5653828865204452}
      stance_knee: {phi_k_st: -0.0874172703464909, dphi_k_st: 0.22695160217834873, bias: 0.0649801759471138}
      swing_knee: {phi_k_sw: 0.20312402295685134, dphi_k_sw: 0.09760470480235493, bias: -0.1919632422951701}
      stance_ankle: {phi_b: -0.06343561296696222, phi_k_st: -0.025083356287345114, phi_a_st: 0.1356531411786006, phi_a_sw: 0.07642815291771274, dphi_t_st: 0.04046565785708028, dphi_il: -0.06632264183389754, dphi_k_st: -0.08070499817720386, dphi_a_st: -0.020198213409663594, dphi_a_sw: 0.02735516924519892, bias: -0.5492308037202447}
      swing_ankle: {phi_a_sw: -0.08499716342623795, dphi_a_sw: -0.13341233882092168, bias: 0.017851875542603625}
      hip_adduction: {phi_a_st: 0.29742212115412486, dphi_a_st: -0.014004040931212238, phi_roll: 0.1011320999337938, phi_yaw: -0.061388132778392196, phi_add: 0.23734964947548134, dphi_roll: 0.21445419149598619, dphi_yaw: 0.01820791206589261, dphi_add: 0.0013205864264819408, bias: 0.22440264062468215}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8955175731837606, inter_leg: 0.9345335870681702, stance_knee: 0.9767644222721289, swing_knee: 0.8788909945657778, stance_ankle: 1.0663717093467642, swing_ankle: 0.9868666146156676, hip_adduction: 0.914084786308071}
    pd_gains:
      upper_body: {kp: 36.957459645834284, kd: 1.2408795011053908}
      inter_leg: {kp: 28.13404599058628, kd: 0.28890710936859226}
      stance_knee: {kp: 39.65533917026945, kd: 1.2252338558624407}
      swing_knee: {kp: 2.8073851630345095, kd: 0.05613541521891885}
      stance_ankle: {kp: 34.35799711357622, kd: 0.35983902729559963}
      swing_ankle: {kp: 6.772518162063257, kd: 0.3004829509690931}
      hip_adduction: {kp: 15.412642148552589, kd: 1.011943611803098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13490678044640458, phi_a_st: -0.453516912154302, dphi_b: -0.04844545905398361, dphi_k_st: 0.1429615970881249, dphi_k_sw: 0.005597181237691637, dphi_a_st: 0.05273541831501596, bias: -0.431988831411945}
      inter_leg: {phi_t_st: 0.09048618799592405, phi_il: 0.18087843647702323, phi_k_st: 0.053329799727808, phi_k_sw: -0.1424128169762951, phi_a_st: 0.220572821666326, dphi_il: -0.34813712999338076, bias: 0.5442597587697534}
      stance_knee: {phi_k_st: -0.1119264054617139, dphi_k_st: 0.2243370869792616, bias: 0.09551215598870638}
      swing_knee: {phi_k_sw: 0.21249707902974685, dphi_k_sw: 0.13215411987940795, bias: -0.24953636108372199}
      stance_ankle: {phi_b: -0.052054489848759225, phi_k_st: 8.069029654621859e-05, phi_a_st: 0.1365016784647612, phi_a_sw: 0.03997033148193745, dphi_t_st: 0.08586813974681473, dphi_il: -0.029171915796864963, dphi_k_st: -0.03243189444403691, dphi_a_st: -0.013914005049953916, dphi_a_sw: 0.03391524924751492, bias: -0.5289728704892445}
      swing_ankle: {phi_a_sw: -0.10019937479615315, dphi_a_sw: -0.10864285844705852, bias: 0.03657721141447728}
      hip_adduction: {phi_a_st: 0.3196354701313696, dphi_a_st: -0.016217209887704236, phi_roll: 0.08679411576148129, phi_yaw: -0.06846236611322863, phi_add: 0.23040324667705955, dphi_roll: 0.19680994612813918, dphi_yaw: 0.07058875801201786, dphi_add: 0.02189418085717624, bias: 0.2291350696272925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9033186127700346, inter_leg: 0.9407062342354202, stance_knee: 0.9634767055208172, swing_knee: 0.8669712283491519, stance_ankle: 1.036960971830927, swing_ankle: 0.9714408153786829, hip_adduction: 0.9055987762237296}
    pd_gains:
      upper_body: {kp: 36.94451907264354, kd: 1.2161672456718644}
      inter_leg: {kp: 28.133190621168158, kd: 0.29168995466575404}
      stance_knee: {kp: 39.65185874705412, kd: 1.2484887255949437}
      swing_knee: {kp: 2.8016789241207536, kd: 0.06480339995341809}
      stance_ankle: {kp: 34.39195710924883, kd: 0.35870982618212655}
      swing_ankle: {kp: 6.789016191353963, kd: 0.28312135884840434}
      hip_adduction: {kp: 15.38086525573776, kd: 1.005725748860818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14625674798645044, phi_a_st: -0.45494025446177433, dphi_b: -0.046325952242995086, dphi_k_st: 0.14917247413454254, dphi_k_sw: -0.022136041474936294, dphi_a_st: 0.06858795851522927, bias: -0.4143532629896389}
      inter_leg: {phi_t_st: 0.09863067972857943, phi_il: 0.17699576939372103, phi_k_st: 0.04886402189654662, phi_k_sw: -0.12971545041417817, phi_a_st: 0.22008962874567634, dphi_il: -0.3397235264888486, bias: 0.5453913907702954}
      stance_knee: {phi_k_st: -0.08717097391178165, dphi_k_st: 0.217533298776228, bias: 0.08703444642738536}
      swing_knee: {phi_k_sw: 0.2163938892329811, dphi_k_sw: 0.13620015101588875, bias: -0.24606598678814837}
      stance_ankle: {phi_b: -0.05211726616124759, phi_k_st: -0.001213967136752754, phi_a_st: 0.13911981628936687, phi_a_sw: 0.07742427547573913, dphi_t_st: 0.07644535901874899, dphi_il: -0.03981985158767871, dphi_k_st: -0.04941956916826198, dphi_a_st: -0.00747356876513358, dphi_a_sw: 0.02622848104404715, bias: -0.519822918127167}
      swing_ankle: {phi_a_sw: -0.11068958022953025, dphi_a_sw: -0.10066519792184056, bias: 0.03149799834364685}
      hip_adduction: {phi_a_st: 0.3062918278861771, dphi_a_st: -0.06251403513510266, phi_roll: 0.08316285821163122, phi_yaw: -0.07222746975784047, phi_add: 0.23573736285854713, dphi_roll: 0.19159060194066257, dphi_yaw: 0.060315965961196365, dphi_add: -0.00528282616048724, bias: 0.2381127173365381}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8717569342148869, inter_leg: 0.9232375624422772, stance_knee: 0.9507419942870415, swing_knee: 0.8897472372941035, stance_ankle: 1.0733619383180515, swing_ankle: 0.969318528350111, hip_adduction: 0.9379558487709175}
    pd_gains:
      upper_body: {kp: 36.9478410537398, kd: 1.130057181187175}
      inter_leg: {kp: 28.158609744932452, kd: 0.32102883264585463}
      stance_knee: {kp: 39.70728693291332, kd: 1.2331995966676563}
      swing_knee: {kp: 2.8138758170725655, kd: 0.07689099382952405}
      stance_ankle: {kp: 34.3891847347349, kd: 0.35009088583427417}
      swing_ankle: {kp: 6.819693301420582, kd: 0.3146138575975209}
      hip_adduction: {kp: 15.373155658531976, kd: 1.0445333119731897}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15165593858745058, phi_a_st: -0.46039759188006874, dphi_b: -0.07769939326213837, dphi_k_st: 0.18533601729652907, dphi_k_sw: 0.017284100029548364, dphi_a_st: 0.08624674656979706, bias: -0.42015453894897054}
      inter_leg: {phi_t_st: 0.10599576931221191, phi_il: 0.15828224055799342, phi_k_st: 0.044053743753933144, phi_k_sw: -0.15574547787080334, phi_a_st: 0.22499847352540356, dphi_il: -0.3582942868176833, bias: 0.5430078269746816}
      stance_knee: {phi_k_st: -0.08681392227975031, dphi_k_st: 0.2290820577520948, bias: 0.09234832920659802}
      swing_knee: {phi_k_sw: 0.20169632282608901, dphi_k_sw: 0.13976002417930136, bias: -0.1930993896288614}
      stance_ankle: {phi_b: -0.053712158555092177, phi_k_st: -0.035057280718285316, phi_a_st: 0.12537345520994597, phi_a_sw: 0.08677955812281808, dphi_t_st: 0.04319954670152377, dphi_il: -0.07602891033300449, dphi_k_st: -0.0945866679791484, dphi_a_st: -0.0316729669422475, dphi_a_sw: 0.02033080865052221, bias: -0.5261181368256191}
      swing_ankle: {phi_a_sw: -0.1164430049362138, dphi_a_sw: -0.13698494286529944, bias: 0.022457274551613622}
      hip_adduction: {phi_a_st: 0.3139080665211886, dphi_a_st: -0.06563230953257747, phi_roll: 0.09595585311784506, phi_yaw: -0.0696205097852916, phi_add: 0.24567199895248093, dphi_roll: 0.22308175341599867, dphi_yaw: 0.07267433462915168, dphi_add: -0.0051224856422752325, bias: 0.1958211215221786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148247845405982, inter_leg: 0.917823673864197, stance_knee: 0.9559003558732097, swing_knee: 0.9034743382243048, stance_ankle: 1.07298121275557, swing_ankle: 1.0137865530899677, hip_adduction: 0.9384568194115555}
    pd_gains:
      upper_body: {kp: 36.92180018773385, kd: 1.1377050394021244}
      inter_leg: {kp: 28.128378932962782, kd: 0.31337033823607363}
      stance_knee: {kp: 39.69547810744663, kd: 1.2380962231784025}
      swing_knee: {kp: 2.8064696092642136, kd: 0.08041690508191404}
      stance_ankle: {kp: 34.37186347986368, kd: 0.3767928045334989}
      swing_ankle: {kp: 6.806226485831283, kd: 0.3015706577496555}
      hip_adduction: {kp: 15.349846992352209, kd: 1.0306212521059828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1494862866204818, phi_a_st: -0.46916571986193034, dphi_b: -0.03682509872671952, dphi_k_st: 0.15643184937176308, dphi_k_sw: -0.021905747492950402, dphi_a_st: 0.08467943382310957, bias: -0.41073572420627547}
      inter_leg: {phi_t_st: 0.12842697467717804, phi_il: 0.1518192960665262, phi_k_st: 0.06244583531287862, phi_k_sw: -0.1757035045497789, phi_a_st: 0.22408992045431422, dphi_il: -0.3528265972466875, bias: 0.538536686665292}
      stance_knee: {phi_k_st: -0.0887451715947468, dphi_k_st: 0.22048950434445716, bias: 0.0817293510997924}
      swing_knee: {phi_k_sw: 0.21019960015593117, dphi_k_sw: 0.12309688814729429, bias: -0.24634573613166286}
      stance_ankle: {phi_b: -0.06426942527342304, phi_k_st: -0.013600664290388672, phi_a_st: 0.13622750615038184, phi_a_sw: 0.05084799169764492, dphi_t_st: 0.03837184629518279, dphi_il: -0.06173548029047442, dphi_k_st: -0.09213593560457511, dphi_a_st: -0.03385199418366633, dphi_a_sw: 0.02879863641418058, bias: -0.5206683483142652}
      swing_ankle: {phi_a_sw: -0.0942573686610286, dphi_a_sw: -0.10118537233445007, bias: 0.0506766583058394}
      hip_adduction: {phi_a_st: 0.3166415528993601, dphi_a_st: -0.05807723209786904, phi_roll: 0.08758007323035422, phi_yaw: -0.0859387941759408, phi_add: 0.24581492594309848, dphi_roll: 0.18796123686213445, dphi_yaw: 0.10194375859466029, dphi_add: -0.008688871802523219, bias: 0.1936157524909264}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915454205897402, inter_leg: 0.9371429876675232, stance_knee: 0.946571184470915, swing_knee: 0.9083720240312562, stance_ankle: 1.0652807467232202, swing_ankle: 0.9367963605479583, hip_adduction: 0.9438305059740741}
    pd_gains:
      upper_body: {kp: 36.919230178251816, kd: 1.1428374207080425}
      inter_leg: {kp: 28.118043347068504, kd: 0.30634206235625694}
      stance_knee: {kp: 39.692742865786784, kd: 1.2228351202102472}
      swing_knee: {kp: 2.8083624844675437, kd: 0.07808695230962813}
      stance_ankle: {kp: 34.371882542992026, kd: 0.3453058111718016}
      swing_ankle: {kp: 6.808023939272196, kd: 0.3105400419756096}
      hip_adduction: {kp: 15.336197349397084, kd: 1.0343469653746573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15618015524970735, phi_a_st: -0.4501253323483183, dphi_b: -0.047783877296579395, dphi_k_st: 0.16074562300461162, dphi_k_sw: 0.017621754604239186, dphi_a_st: 0.08752108011416984, bias: -0.40767834218197596}
      inter_leg: {phi_t_st: 0.11846258751836726, phi_il: 0.15810639339597998, phi_k_st: 0.03645067015119797, phi_k_sw: -0.1580092550728351, phi_a_st: 0.18972271934075535, dphi_il: -0.3809032850864518, bias: 0.5504271332717019}
      stance_knee: {phi_k_st: -0.0927419583250643, dphi_k_st: 0.21654517755051578, bias: 0.07809058637009163}
      swing_knee: {phi_k_sw: 0.21880117475907168, dphi_k_sw: 0.13986304632767807, bias: -0.21003467982664023}
      stance_ankle: {phi_b: -0.09885129305722506, phi_k_st: -0.032337850840557236, phi_a_st: 0.13376686280259265, phi_a_sw: 0.07789773516289077, dphi_t_st: 0.06611757275029319, dphi_il: -0.06481752862057376, dphi_k_st: -0.01357838916934236, dphi_a_st: 0.02384498073087404, dphi_a_sw: 0.031102131291089567, bias: -0.5165050410896684}
      swing_ankle: {phi_a_sw: -0.09331268802223487, dphi_a_sw: -0.13361727998108172, bias: 0.059711501473593574}
      hip_adduction: {phi_a_st: 0.29752449236860407, dphi_a_st: -0.06523247583268815, phi_roll: 0.1134255860640015, phi_yaw: -0.06636772049912198, phi_add: 0.25198427962772746, dphi_roll: 0.20825265335096715, dphi_yaw: 0.03800168455519151, dphi_add: -0.0029327705864238083, bias: 0.1990106188663136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8903532338609268, inter_leg: 0.947848349551178, stance_knee: 0.961642226472429, swing_knee: 0.8587979869501708, stance_ankle: 1.0628799269422726, swing_ankle: 0.9945732702323581, hip_adduction: 0.9357808399618114}
    pd_gains:
      upper_body: {kp: 36.92452309714968, kd: 1.1281533024590786}
      inter_leg: {kp: 28.13075521148265, kd: 0.3335471843055394}
      stance_knee: {kp: 39.66364138833647, kd: 1.257835518504082}
      swing_knee: {kp: 2.830001827824482, kd: 0.07720081186314412}
      stance_ankle: {kp: 34.39021986146174, kd: 0.3625708807805982}
      swing_ankle: {kp: 6.820853049794199, kd: 0.2576137011628915}
      hip_adduction: {kp: 15.373634978576685, kd: 1.0475183604034608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1434622187185782, phi_a_st: -0.436700154344044, dphi_b: -0.04211839919235811, dphi_k_st: 0.1541689264774873, dphi_k_sw: 0.017975417817772805, dphi_a_st: 0.05843548537151379, bias: -0.40698653249574973}
      inter_leg: {phi_t_st: 0.13648428344604416, phi_il: 0.1695625027745584, phi_k_st: 0.03562829520267189, phi_k_sw: -0.1319355763975945, phi_a_st: 0.22389305120682015, dphi_il: -0.3776810561572274, bias: 0.5741349662691203}
      stance_knee: {phi_k_st: -0.11308233211889424, dphi_k_st: 0.2126407923918749, bias: 0.08395087147898271}
      swing_knee: {phi_k_sw: 0.2153909170829847, dphi_k_sw: 0.13952456748756692, bias: -0.2351534307636523}
      stance_ankle: {phi_b: -0.0926740113312493, phi_k_st: -0.039170445289185035, phi_a_st: 0.1268615985288594, phi_a_sw: 0.07840955293766076, dphi_t_st: 0.035466885795147035, dphi_il: -0.07065095240624816, dphi_k_st: -0.10584937015187003, dphi_a_st: -0.0009737996375012113, dphi_a_sw: 0.01371672906238546, bias: -0.5343063679898631}
      swing_ankle: {phi_a_sw: -0.0951683585912546, dphi_a_sw: -0.1280889461827319, bias: 0.02206814561340778}
      hip_adduction: {phi_a_st: 0.30031846177734284, dphi_a_st: -0.006826414736973079, phi_roll: 0.07807569086913976, phi_yaw: -0.07061831861046707, phi_add: 0.22678315725175177, dphi_roll: 0.19073636575520464, dphi_yaw: 0.014032403071305164, dphi_add: 0.008747807271907018, bias: 0.19640628040439873}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.87723128081801, inter_leg: 0.940825616225886, stance_knee: 0.9535249288690081, swing_knee: 0.8789132706103427, stance_ankle: 1.0725232686529378, swing_ankle: 0.9890368113661464, hip_adduction: 0.9164202748020189}
    pd_gains:
      upper_body: {kp: 36.92285955079131, kd: 1.1406515346058659}
      inter_leg: {kp: 28.1363046734508, kd: 0.290429764885673}
      stance_knee: {kp: 39.65799578392049, kd: 1.2179905980687116}
      swing_knee: {kp: 2.8000600388620493, kd: 0.07074080669473108}
      stance_ankle: {kp: 34.3586624569471, kd: 0.36161983756427707}
      swing_ankle: {kp: 6.837171612816342, kd: 0.26163022826336146}
      hip_adduction: {kp: 15.390767417160715, kd: 1.0557984879231574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16681877594253852, phi_a_st: -0.4704769090533198, dphi_b: -0.045760182170721024, dphi_k_st: 0.14346690062805564, dphi_k_sw: 0.017788254001749982, dphi_a_st: 0.0990736548987773, bias: -0.42889670333710395}
      inter_leg: {phi_t_st: 0.1016711029306542, phi_il: 0.16422678835545207, phi_k_st: 0.04172935262669797, phi_k_sw: -0.14124941500349666, phi_a_st: 0.21992100494827002, dphi_il: -0.3432987764194472, bias: 0.546408692381827}
      stance_knee: {phi_k_st: -0.11759395153255112, dphi_k_st: 0.22628472540170944, bias: 0.09269357680987587}
      swing_knee: {phi_k_sw: 0.2066686479734666, dphi_k_sw: 0.08750941161024328, bias: -0.20439691698671486}
      stance_ankle: {phi_b: -0.05987992869052512, phi_k_st: 0.005481690167536392, phi_a_st: 0.1368263121489284, phi_a_sw: 0.03891401224578753, dphi_t_st: 0.08354223004841481, dphi_il: -0.07126338883199221, dphi_k_st: -0.07854990783213443, dphi_a_st: -0.02572816614866196, dphi_a_sw: 0.027739988802948447, bias: -0.5512501986127419}
      swing_ankle: {phi_a_sw: -0.07662177377084757, dphi_a_sw: -0.10415897887449774, bias: 0.03875515959662122}
      hip_adduction: {phi_a_st: 0.3091570687744208, dphi_a_st: -0.016249133323855827, phi_roll: 0.10356217609141966, phi_yaw: -0.0620104492541185, phi_add: 0.23143241248808605, dphi_roll: 0.20534006982848516, dphi_yaw: 0.01692610885146275, dphi_add: -0.00016731631444864576, bias: 0.22930384847059948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089333088279342, inter_leg: 0.9255726420197755, stance_knee: 0.962579629204687, swing_knee: 0.8863326408590232, stance_ankle: 1.0574773810478524, swing_ankle: 0.9810560340319217, hip_adduction: 0.9195606294809482}
    pd_gains:
      upper_body: {kp: 36.95118640264971, kd: 1.2329798650716528}
      inter_leg: {kp: 28.136530282791004, kd: 0.29634289057171836}
      stance_knee: {kp: 39.64870079778652, kd: 1.2571000960425278}
      swing_knee: {kp: 2.7919194401173657, kd: 0.0678436893673066}
      stance_ankle: {kp: 34.35962148058832, kd: 0.35826158306071954}
      swing_ankle: {kp: 6.779963432570025, kd: 0.31318806052508447}
      hip_adduction: {kp: 15.407440399706525, kd: 1.009625593394977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15664311938510736, phi_a_st: -0.4548936845632402, dphi_b: -0.03413257345534594, dphi_k_st: 0.15086804112991103, dphi_k_sw: -0.017739271594246125, dphi_a_st: 0.07180092291496931, bias: -0.4166768977880284}
      inter_leg: {phi_t_st: 0.10829813312162548, phi_il: 0.18306467293956877, phi_k_st: 0.053867423394202085, phi_k_sw: -0.15580711296591052, phi_a_st: 0.21258732850770545, dphi_il: -0.341844277022993, bias: 0.5663152407590435}
      stance_knee: {phi_k_st: -0.09370836109753353, dphi_k_st: 0.21294565442356, bias: 0.09545253948876842}
      swing_knee: {phi_k_sw: 0.20205102739276035, dphi_k_sw: 0.13798159041357747, bias: -0.2464784761455542}
      stance_ankle: {phi_b: -0.09564494720095118, phi_k_st: -0.04033605469214706, phi_a_st: 0.13325672203065952, phi_a_sw: 0.0721247683236405, dphi_t_st: 0.08689611505966226, dphi_il: -0.034602308324930255, dphi_k_st: -0.043157430303139004, dphi_a_st: -0.009068306857035212, dphi_a_sw: 0.030626453893126626, bias: -0.5258031440464699}
      swing_ankle: {phi_a_sw: -0.10996659554761624, dphi_a_sw: -0.09749295259439943, bias: 0.030109683872330824}
      hip_adduction: {phi_a_st: 0.29657985531722314, dphi_a_st: -0.05942886785219721, phi_roll: 0.09254995165007911, phi_yaw: -0.06871570735708482, phi_add: 0.23128759827772902, dphi_roll: 0.19912358457427573, dphi_yaw: 0.07294122633686285, dphi_add: 0.008635700039606885, bias: 0.22861879810276198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8866144132805883, inter_leg: 0.9544269048559029, stance_knee: 0.9492733820062513, swing_knee: 0.8729434294370552, stance_ankle: 1.0637769678906517, swing_ankle: 0.9800583607845964, hip_adduction: 0.9354236306362705}
    pd_gains:
      upper_body: {kp: 36.95329444566281, kd: 1.1482603700111027}
      inter_leg: {kp: 28.118987981354262, kd: 0.31570457059823437}
      stance_knee: {kp: 39.64853809669628, kd: 1.2213961960128663}
      swing_knee: {kp: 2.7948384724847797, kd: 0.09779900213292313}
      stance_ankle: {kp: 34.36697140689569, kd: 0.35840734949233194}
      swing_ankle: {kp: 6.772198184891134, kd: 0.31732151953721566}
      hip_adduction: {kp: 15.366339065622826, kd: 1.0111174688405558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14584928666007876, phi_a_st: -0.4566269529114159, dphi_b: -0.050657597040943296, dphi_k_st: 0.14604824101486605, dphi_k_sw: -0.019884634366801927, dphi_a_st: 0.09263281430296648, bias: -0.4229963489294554}
      inter_leg: {phi_t_st: 0.10035333225123666, phi_il: 0.16870922173994585, phi_k_st: 0.04468126869332191, phi_k_sw: -0.15826968127486618, phi_a_st: 0.21670325305112642, dphi_il: -0.3635166478227714, bias: 0.5488566216155475}
      stance_knee: {phi_k_st: -0.08721935159513663, dphi_k_st: 0.2192080346102723, bias: 0.0797148312398647}
      swing_knee: {phi_k_sw: 0.2026930692304166, dphi_k_sw: 0.10936107634010353, bias: -0.2066703192636297}
      stance_ankle: {phi_b: -0.06180309381539525, phi_k_st: 0.0025847564226271214, phi_a_st: 0.16229785181362139, phi_a_sw: 0.04001600152241237, dphi_t_st: 0.06474251139624225, dphi_il: -0.06214134797007955, dphi_k_st: -0.07132282644386946, dphi_a_st: -0.014892369120342601, dphi_a_sw: 0.030287210323153266, bias: -0.5320285665290556}
      swing_ankle: {phi_a_sw: -0.10878725018732378, dphi_a_sw: -0.10088089340266342, bias: 0.022546324921049698}
      hip_adduction: {phi_a_st: 0.3112352038614573, dphi_a_st: -0.05928282687717157, phi_roll: 0.10134271459941104, phi_yaw: -0.06653343687493228, phi_add: 0.2392241583725357, dphi_roll: 0.21275259844557146, dphi_yaw: 0.06024784803270483, dphi_add: 0.0001558314655542778, bias: 0.20277508278125345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8897369630249656, inter_leg: 0.9698422536912892, stance_knee: 0.9670126956374484, swing_knee: 0.9005154682946506, stance_ankle: 1.06526045439896, swing_ankle: 0.9795197471027531, hip_adduction: 0.9228623534182698}
    pd_gains:
      upper_body: {kp: 36.960040509864164, kd: 1.1374528373016464}
      inter_leg: {kp: 28.116795816223476, kd: 0.32043517567821866}
      stance_knee: {kp: 39.66509881224802, kd: 1.3153892706964365}
      swing_knee: {kp: 2.819377209676403, kd: 0.08792566536950082}
      stance_ankle: {kp: 34.38081435699748, kd: 0.36898207751523066}
      swing_ankle: {kp: 6.811574328306464, kd: 0.294187054368936}
      hip_adduction: {kp: 15.335097469082367, kd: 1.0251915621711143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15014657706813658, phi_a_st: -0.4626006547459082, dphi_b: -0.029075222156093955, dphi_k_st: 0.16892840643465448, dphi_k_sw: -0.015887033989418254, dphi_a_st: 0.09356964955346085, bias: -0.4085276224736197}
      inter_leg: {phi_t_st: 0.10582777544604047, phi_il: 0.16489122414473067, phi_k_st: 0.037390704747452416, phi_k_sw: -0.13544155149638196, phi_a_st: 0.2176149495912818, dphi_il: -0.3532192546334802, bias: 0.5761397769209967}
      stance_knee: {phi_k_st: -0.08641050357957697, dphi_k_st: 0.2509806396167729, bias: 0.07180703947033451}
      swing_knee: {phi_k_sw: 0.19803429257417962, dphi_k_sw: 0.10663757841499215, bias: -0.256595168341448}
      stance_ankle: {phi_b: -0.08606944675190846, phi_k_st: -0.001367282202109976, phi_a_st: 0.1538401231980685, phi_a_sw: 0.037698297896927135, dphi_t_st: 0.061121190998195435, dphi_il: -0.07317193046801085, dphi_k_st: -0.07962682665194545, dphi_a_st: 0.001236645809847072, dphi_a_sw: 0.033394049501229345, bias: -0.5569030251233136}
      swing_ankle: {phi_a_sw: -0.09600985804087969, dphi_a_sw: -0.11410419191771433, bias: 0.03293256191053293}
      hip_adduction: {phi_a_st: 0.31110447941545616, dphi_a_st: -0.060949985000228295, phi_roll: 0.06419708175322232, phi_yaw: -0.061966255111555235, phi_add: 0.20574440513576614, dphi_roll: 0.21506493932084358, dphi_yaw: 0.044806149292006436, dphi_add: 0.0006146537179817534, bias: 0.20168224922103845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.887328659951278, inter_leg: 0.9300430597326562, stance_knee: 0.9697497920799765, swing_knee: 0.8896735258320853, stance_ankle: 1.0318885218618516, swing_ankle: 0.9777661545766534, hip_adduction: 0.922825258324149}
    pd_gains:
      upper_body: {kp: 36.939134446994785, kd: 1.22171948045949}
      inter_leg: {kp: 28.123999495070354, kd: 0.3055064028961124}
      stance_knee: {kp: 39.67637541997325, kd: 1.250992128242328}
      swing_knee: {kp: 2.796010466989914, kd: 0.0679340876317663}
      stance_ankle: {kp: 34.37003426483658, kd: 0.34568866664607995}
      swing_ankle: {kp: 6.816827993335803, kd: 0.2814960940072771}
      hip_adduction: {kp: 15.382113229168514, kd: 1.0735659668254978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1405920141845256, phi_a_st: -0.4304775762214196, dphi_b: -0.04780451826973521, dphi_k_st: 0.14848450847662373, dphi_k_sw: -0.004915236509311032, dphi_a_st: 0.0855502650111986, bias: -0.41178734988293364}
      inter_leg: {phi_t_st: 0.129016846599923, phi_il: 0.16291040822977645, phi_k_st: 0.07127891228660586, phi_k_sw: -0.15439994623392528, phi_a_st: 0.22494422404211326, dphi_il: -0.35458403105267305, bias: 0.5699355371782399}
      stance_knee: {phi_k_st: -0.09831563985628042, dphi_k_st: 0.22770796797852746, bias: 0.0867005379282545}
      swing_knee: {phi_k_sw: 0.20217811907422423, dphi_k_sw: 0.1250943414828907, bias: -0.23867735314786379}
      stance_ankle: {phi_b: -0.09060747858361624, phi_k_st: -0.02681711452810295, phi_a_st: 0.17734785244214285, phi_a_sw: 0.08515659703849442, dphi_t_st: 0.07026915097187648, dphi_il: -0.056017355835873556, dphi_k_st: -0.08684760668772695, dphi_a_st: -0.00967425953925886, dphi_a_sw: 0.03997604542425793, bias: -0.5184788084159966}
      swing_ankle: {phi_a_sw: -0.10701572512418178, dphi_a_sw: -0.11051093599913454, bias: 0.027739953380874}
      hip_adduction: {phi_a_st: 0.29383277076149306, dphi_a_st: -0.053256313569168295, phi_roll: 0.08408053430658986, phi_yaw: -0.07421975098472701, phi_add: 0.248748367181152, dphi_roll: 0.19224347658437613, dphi_yaw: 0.031865226145664866, dphi_add: -0.0059014131889672744, bias: 0.2212626014151616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8936456607995309, inter_leg: 0.9701042710324559, stance_knee: 0.9404758853700292, swing_knee: 0.8792738911621849, stance_ankle: 1.0446581942362583, swing_ankle: 0.9512383706986836, hip_adduction: 0.925161546240327}
    pd_gains:
      upper_body: {kp: 36.954999088375196, kd: 1.152430181084355}
      inter_leg: {kp: 28.115393185427322, kd: 0.3475312136198065}
      stance_knee: {kp: 39.67003795762248, kd: 1.2351803228016975}
      swing_knee: {kp: 2.799563535639246, kd: 0.08266604654972594}
      stance_ankle: {kp: 34.36451976553018, kd: 0.3689597185447257}
      swing_ankle: {kp: 6.778563996031628, kd: 0.3031956886477271}
      hip_adduction: {kp: 15.375633574243556, kd: 1.044164489105264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14452402982828605, phi_a_st: -0.4623300594933934, dphi_b: -0.03943338627279456, dphi_k_st: 0.1506254719250261, dphi_k_sw: -0.004676354626865532, dphi_a_st: 0.0619711709001218, bias: -0.4252403404930447}
      inter_leg: {phi_t_st: 0.08504241947198764, phi_il: 0.18088642047891168, phi_k_st: 0.04710593170447917, phi_k_sw: -0.13286936873602823, phi_a_st: 0.21502854895715492, dphi_il: -0.3680351402351732, bias: 0.5519761923232562}
      stance_knee: {phi_k_st: -0.09751469947245354, dphi_k_st: 0.22443110927673673, bias: 0.06556900371267418}
      swing_knee: {phi_k_sw: 0.19727107038995711, dphi_k_sw: 0.13067289451928704, bias: -0.20604296650292725}
      stance_ankle: {phi_b: -0.05957901593480668, phi_k_st: 0.013025836936526678, phi_a_st: 0.15636937027394074, phi_a_sw: 0.04255375283465373, dphi_t_st: 0.07785670421293597, dphi_il: -0.08254593007807597, dphi_k_st: -0.07828300826253873, dphi_a_st: -0.01738007494372215, dphi_a_sw: 0.0450580766633944, bias: -0.5289252720322261}
      swing_ankle: {phi_a_sw: -0.10235358830274012, dphi_a_sw: -0.1256999557727186, bias: 0.011782650008725403}
      hip_adduction: {phi_a_st: 0.3156953790735861, dphi_a_st: -0.05136145638180818, phi_roll: 0.0838408385041422, phi_yaw: -0.08801523685444956, phi_add: 0.23134444201976623, dphi_roll: 0.2154575953555057, dphi_yaw: 0.098306749047158, dphi_add: 0.0012783472492261159, bias: 0.19466957432914705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243751316389357, inter_leg: 0.9687666054694709, stance_knee: 0.9477369963640995, swing_knee: 0.8800477556313457, stance_ankle: 1.0452972752710386, swing_ankle: 0.9827164818254935, hip_adduction: 0.9360090620991806}
    pd_gains:
      upper_body: {kp: 36.91956936719864, kd: 1.1404443108087126}
      inter_leg: {kp: 28.11597212714652, kd: 0.3155174549329864}
      stance_knee: {kp: 39.6647080377679, kd: 1.2521272602933928}
      swing_knee: {kp: 2.818909318295564, kd: 0.08275534310406725}
      stance_ankle: {kp: 34.36051172986796, kd: 0.3738511513183047}
      swing_ankle: {kp: 6.8144997742278095, kd: 0.3043779206626625}
      hip_adduction: {kp: 15.380661486415251, kd: 1.055474022708795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13551321768442082, phi_a_st: -0.47023735317255355, dphi_b: -0.03721701408125608, dphi_k_st: 0.17285188893401768, dphi_k_sw: 0.013596498125205103, dphi_a_st: 0.09733435519095586, bias: -0.4104825372756644}
      inter_leg: {phi_t_st: 0.09327785389062258, phi_il: 0.1719965568071277, phi_k_st: 0.042190858626885416, phi_k_sw: -0.143425406917749, phi_a_st: 0.22277099747584037, dphi_il: -0.3632521368796871, bias: 0.5684307130225135}
      stance_knee: {phi_k_st: -0.10571900602106823, dphi_k_st: 0.21696257672227762, bias: 0.07082534322046914}
      swing_knee: {phi_k_sw: 0.21971423785606942, dphi_k_sw: 0.11221324308166344, bias: -0.255128466561161}
      stance_ankle: {phi_b: -0.07213840860532329, phi_k_st: -0.008217615084148316, phi_a_st: 0.1526937640156006, phi_a_sw: 0.044570415068735825, dphi_t_st: 0.04784611599320486, dphi_il: -0.08009356984128424, dphi_k_st: -0.02901348804982066, dphi_a_st: -0.00997234324135259, dphi_a_sw: 0.04372943077539652, bias: -0.5463693310380309}
      swing_ankle: {phi_a_sw: -0.0831473141641782, dphi_a_sw: -0.11547675098968178, bias: 0.008202373238231885}
      hip_adduction: {phi_a_st: 0.3028592553041864, dphi_a_st: -0.05418418931535481, phi_roll: 0.07579995751475574, phi_yaw: -0.0951160880663231, phi_add: 0.22340847011888806, dphi_roll: 0.22209431942771382, dphi_yaw: 0.10305326970107728, dphi_add: 0.004051843720760958, bias: 0.20255627168641674}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8867133668808475, inter_leg: 0.9484340513858455, stance_knee: 0.9497620469665957, swing_knee: 0.9031100153280082, stance_ankle: 1.0639768224003865, swing_ankle: 1.0158386212521464, hip_adduction: 0.9137691985152397}
    pd_gains:
      upper_body: {kp: 36.94185378226428, kd: 1.1291331060599727}
      inter_leg: {kp: 28.13943216981143, kd: 0.3529956834009624}
      stance_knee: {kp: 39.69573951918655, kd: 1.2269985475599239}
      swing_knee: {kp: 2.8061779364366157, kd: 0.0846190279493894}
      stance_ankle: {kp: 34.382912267618714, kd: 0.3562619640967068}
      swing_ankle: {kp: 6.8138202688144425, kd: 0.270660383040715}
      hip_adduction: {kp: 15.38322134602623, kd: 1.0046529372983413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14812028062979538, phi_a_st: -0.4554099820427396, dphi_b: -0.04672314260482149, dphi_k_st: 0.14793479522878364, dphi_k_sw: 0.0056524991306894186, dphi_a_st: 0.07044845901670571, bias: -0.43106027571985334}
      inter_leg: {phi_t_st: 0.09802032641381013, phi_il: 0.17620882904119012, phi_k_st: 0.053783897819836946, phi_k_sw: -0.13811181892001217, phi_a_st: 0.23165292002093155, dphi_il: -0.372781918874909, bias: 0.5698846106298868}
      stance_knee: {phi_k_st: -0.08371930022323258, dphi_k_st: 0.21316639296572637, bias: 0.08679232077084491}
      swing_knee: {phi_k_sw: 0.21178720655804914, dphi_k_sw: 0.13154368920717446, bias: -0.2326561334913575}
      stance_ankle: {phi_b: -0.05198993721989338, phi_k_st: 0.009038329178479089, phi_a_st: 0.12616119727319622, phi_a_sw: 0.07816413817351861, dphi_t_st: 0.07349457465446234, dphi_il: -0.08602451774422275, dphi_k_st: -0.04796417079859068, dphi_a_st: -0.01851781770503796, dphi_a_sw: 0.026006435321324715, bias: -0.5244284586114486}
      swing_ankle: {phi_a_sw: -0.08098105146424542, dphi_a_sw: -0.1169307991613575, bias: 0.03459730517048304}
      hip_adduction: {phi_a_st: 0.30558101151982203, dphi_a_st: -0.055730992750764236, phi_roll: 0.08732949507847682, phi_yaw: -0.07057821957046619, phi_add: 0.23214668421580614, dphi_roll: 0.20222752293748794, dphi_yaw: 0.06227769953153321, dphi_add: 0.010301688699120366, bias: 0.2146160170783319}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9196620081212955, inter_leg: 0.9109826210653237, stance_knee: 0.9724032851105698, swing_knee: 0.8763339232519683, stance_ankle: 1.0707307219706814, swing_ankle: 0.9986226558406308, hip_adduction: 0.9894864985650601}
    pd_gains:
      upper_body: {kp: 36.92035117557728, kd: 1.1464913403840464}
      inter_leg: {kp: 28.119299619184474, kd: 0.23187549385816442}
      stance_knee: {kp: 39.6586053295474, kd: 1.3047840248448896}
      swing_knee: {kp: 2.7950344717854727, kd: 0.07960253923920149}
      stance_ankle: {kp: 34.38709737318131, kd: 0.38339997716770075}
      swing_ankle: {kp: 6.823323551231532, kd: 0.3086211148840469}
      hip_adduction: {kp: 15.378701344765588, kd: 1.055209526957478}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15662815974719183, phi_a_st: -0.45268044382827405, dphi_b: -0.04974518141200037, dphi_k_st: 0.1831064523745375, dphi_k_sw: 0.01068563277009563, dphi_a_st: 0.10108716216671715, bias: -0.40946343305214544}
      inter_leg: {phi_t_st: 0.0992187580283303, phi_il: 0.17507643071394988, phi_k_st: 0.053230180777751775, phi_k_sw: -0.14279378227503403, phi_a_st: 0.190841277216289, dphi_il: -0.3776207192087484, bias: 0.5424285153542651}
      stance_knee: {phi_k_st: -0.10699054662908329, dphi_k_st: 0.20364454783847802, bias: 0.08280984646675117}
      swing_knee: {phi_k_sw: 0.22166286825687986, dphi_k_sw: 0.13488577664779944, bias: -0.2100601560067475}
      stance_ankle: {phi_b: -0.09214625098208198, phi_k_st: -0.01886705100424977, phi_a_st: 0.13595790937252433, phi_a_sw: 0.030613000164109776, dphi_t_st: 0.04198687573042742, dphi_il: -0.07584144374381632, dphi_k_st: -0.10796733032398902, dphi_a_st: -0.0018915456282821224, dphi_a_sw: 0.02793698407916734, bias: -0.5333388942654531}
      swing_ankle: {phi_a_sw: -0.11519223883506262, dphi_a_sw: -0.12855339857846412, bias: 0.01936549324155193}
      hip_adduction: {phi_a_st: 0.29690039163011805, dphi_a_st: -0.06873849655595053, phi_roll: 0.08021780730468173, phi_yaw: -0.0745583827296642, phi_add: 0.25004591987256636, dphi_roll: 0.20848935359105644, dphi_yaw: 0.03349298450614109, dphi_add: -0.0029045271286747697, bias: 0.21579261280209253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8905963705978936, inter_leg: 0.9582931222239202, stance_knee: 0.9277601728576119, swing_knee: 0.9034473570207, stance_ankle: 1.0720337096662507, swing_ankle: 0.9686089367941153, hip_adduction: 0.9441071036585841}
    pd_gains:
      upper_body: {kp: 36.94573964042447, kd: 1.1446316279800999}
      inter_leg: {kp: 28.128793657764376, kd: 0.34353306262791133}
      stance_knee: {kp: 39.726418432946055, kd: 1.2350547377170606}
      swing_knee: {kp: 2.8168352069330918, kd: 0.09039112611132977}
      stance_ankle: {kp: 34.36575715806937, kd: 0.3544789331013109}
      swing_ankle: {kp: 6.826005681816572, kd: 0.31025036787048865}
      hip_adduction: {kp: 15.388101327129627, kd: 1.0543241546981328}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15871596817541328, phi_a_st: -0.46623446966788523, dphi_b: -0.06751450223281188, dphi_k_st: 0.16477414596583392, dphi_k_sw: 0.021047278810540377, dphi_a_st: 0.1028156920913743, bias: -0.4288192091185362}
      inter_leg: {phi_t_st: 0.08749447362782799, phi_il: 0.14800347468227656, phi_k_st: 0.05357281887047868, phi_k_sw: -0.14503735220477323, phi_a_st: 0.2010189059386956, dphi_il: -0.36106000734892457, bias: 0.5530267054091453}
      stance_knee: {phi_k_st: -0.08149929906035272, dphi_k_st: 0.22021069906810645, bias: 0.06208359540215957}
      swing_knee: {phi_k_sw: 0.19852128165757682, dphi_k_sw: 0.10170206652345767, bias: -0.2234616423257888}
      stance_ankle: {phi_b: -0.06513324690117374, phi_k_st: -0.021623528308430735, phi_a_st: 0.14580658627648999, phi_a_sw: 0.03788562094810534, dphi_t_st: 0.038566597182316344, dphi_il: -0.059323172734414224, dphi_k_st: -0.10180581784023919, dphi_a_st: -0.017384608578605038, dphi_a_sw: 0.019649540930484648, bias: -0.5268941502687138}
      swing_ankle: {phi_a_sw: -0.08559335330553067, dphi_a_sw: -0.13864454925261868, bias: 0.007756331664933139}
      hip_adduction: {phi_a_st: 0.3019486191244321, dphi_a_st: -0.056924643603522805, phi_roll: 0.06858990616805101, phi_yaw: -0.0841026008369716, phi_add: 0.22525748180318084, dphi_roll: 0.21398938167879164, dphi_yaw: 0.0951679689777031, dphi_add: 9.455725767176315e-05, bias: 0.20005354355720592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.906269213206916, inter_leg: 0.9237903858169756, stance_knee: 0.9579912667712692, swing_knee: 0.8818086913121269, stance_ankle: 1.065488485692317, swing_ankle: 0.9853237978345714, hip_adduction: 0.9181958104754055}
    pd_gains:
      upper_body: {kp: 36.94597905752957, kd: 1.2286034578828129}
      inter_leg: {kp: 28.129751841500727, kd: 0.29054949043515393}
      stance_knee: {kp: 39.65838584442783, kd: 1.221026579260669}
      swing_knee: {kp: 2.81456752745683, kd: 0.06355409659021749}
      stance_ankle: {kp: 34.359872021911386, kd: 0.3623599761786823}
      swing_ankle: {kp: 6.76589658978817, kd: 0.2985122685155677}
      hip_adduction: {kp: 15.419459232382355, kd: 1.0101807968371477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12477812289213404, phi_a_st: -0.4550888020914841, dphi_b: -0.04913162304971359, dphi_k_st: 0.15157715936480778, dphi_k_sw: 0.004134925473745963, dphi_a_st: 0.07222334945436477, bias: -0.4128159175222204}
      inter_leg: {phi_t_st: 0.10762280005932384, phi_il: 0.17996281023175098, phi_k_st: 0.05616626677512811, phi_k_sw: -0.14957227069759949, phi_a_st: 0.2068731357410651, dphi_il: -0.34698408007710624, bias: 0.5449368022644657}
      stance_knee: {phi_k_st: -0.11765394610032488, dphi_k_st: 0.23012706544948733, bias: 0.08759616689636975}
      swing_knee: {phi_k_sw: 0.20989357250871235, dphi_k_sw: 0.13837332337920108, bias: -0.2506573156725614}
      stance_ankle: {phi_b: -0.05607590769006408, phi_k_st: -0.0073555536627517865, phi_a_st: 0.1523711292372535, phi_a_sw: 0.033817402092778115, dphi_t_st: 0.09453842068143048, dphi_il: -0.04139202125462858, dphi_k_st: -0.038014679229378096, dphi_a_st: -0.006464373809672341, dphi_a_sw: 0.03048850319527283, bias: -0.5517410512393316}
      swing_ankle: {phi_a_sw: -0.11234882311147523, dphi_a_sw: -0.09566196701624759, bias: 0.03209227638442991}
      hip_adduction: {phi_a_st: 0.316096049521084, dphi_a_st: -0.010276139564023307, phi_roll: 0.09826344683287731, phi_yaw: -0.06613800143315444, phi_add: 0.2376109422450214, dphi_roll: 0.20290164492543297, dphi_yaw: 0.05234361729195576, dphi_add: 0.04135995291530027, bias: 0.23276149130279727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8802610593736304, inter_leg: 0.9332909330639727, stance_knee: 0.9640547172071013, swing_knee: 0.8805514292991342, stance_ankle: 1.0708834783618169, swing_ankle: 1.0031402299397802, hip_adduction: 0.9512143057497708}
    pd_gains:
      upper_body: {kp: 36.95303500777403, kd: 1.1345492165270972}
      inter_leg: {kp: 28.11186886328331, kd: 0.2915067810078908}
      stance_knee: {kp: 39.66088744368697, kd: 1.2224093353615013}
      swing_knee: {kp: 2.8004924551281127, kd: 0.07331354313092495}
      stance_ankle: {kp: 34.37516064002094, kd: 0.359826494178882}
      swing_ankle: {kp: 6.779990179346517, kd: 0.2639944903498207}
      hip_adduction: {kp: 15.398594271962263, kd: 1.0579983034357077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16213376899447782, phi_a_st: -0.47239623161443156, dphi_b: -0.04415553635960189, dphi_k_st: 0.14872793825827985, dphi_k_sw: -0.0034993507843676256, dphi_a_st: 0.052553972956051354, bias: -0.415254153402161}
      inter_leg: {phi_t_st: 0.09266371663525388, phi_il: 0.16227668183442226, phi_k_st: 0.044308467249350884, phi_k_sw: -0.12719127708021777, phi_a_st: 0.20938836167753694, dphi_il: -0.33945834288085014, bias: 0.5701181249158502}
      stance_knee: {phi_k_st: -0.08123860257981912, dphi_k_st: 0.22417111732092207, bias: 0.07508365720885427}
      swing_knee: {phi_k_sw: 0.22282540127834535, dphi_k_sw: 0.12903486023316743, bias: -0.20755922624596584}
      stance_ankle: {phi_b: -0.06451966049560981, phi_k_st: 0.01263284865478944, phi_a_st: 0.13170361643464681, phi_a_sw: 0.03790324348497087, dphi_t_st: 0.037102843496535476, dphi_il: -0.03103991214462818, dphi_k_st: -0.0745004304646839, dphi_a_st: -0.013465345942769418, dphi_a_sw: 0.025357726050388905, bias: -0.5497455953226513}
      swing_ankle: {phi_a_sw: -0.07302032988809516, dphi_a_sw: -0.13972102888625398, bias: 0.033441861069827314}
      hip_adduction: {phi_a_st: 0.3103401434763276, dphi_a_st: -0.014054219386122595, phi_roll: 0.10121249191035371, phi_yaw: -0.06566019407614794, phi_add: 0.23948491254474166, dphi_roll: 0.21015221719908872, dphi_yaw: 0.06098199994359813, dphi_add: 0.022026256019609097, bias: 0.22427209043652077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8890716007524069, inter_leg: 0.9189981435001777, stance_knee: 0.9526525283108055, swing_knee: 0.8747188888166233, stance_ankle: 1.0682334458013243, swing_ankle: 1.0186262274544058, hip_adduction: 0.9114136803841087}
    pd_gains:
      upper_body: {kp: 36.9278422720231, kd: 1.1346856574980075}
      inter_leg: {kp: 28.133042922115642, kd: 0.23300644987497113}
      stance_knee: {kp: 39.66160609270265, kd: 1.2176325157408794}
      swing_knee: {kp: 2.795875592358013, kd: 0.10204307959082788}
      stance_ankle: {kp: 34.39213028396442, kd: 0.366466605633061}
      swing_ankle: {kp: 6.8149241283125885, kd: 0.26525371208309745}
      hip_adduction: {kp: 15.370797325233067, kd: 1.0582473138449808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15956197517640952, phi_a_st: -0.45082726591441846, dphi_b: -0.037050542222806085, dphi_k_st: 0.15506909751040096, dphi_k_sw: -0.007741377648389013, dphi_a_st: 0.08868783262484095, bias: -0.42409807787829373}
      inter_leg: {phi_t_st: 0.10487201068165039, phi_il: 0.1287275700003263, phi_k_st: 0.029160810505121766, phi_k_sw: -0.1419022701076241, phi_a_st: 0.19408566645781267, dphi_il: -0.3578847653735858, bias: 0.5597381556545445}
      stance_knee: {phi_k_st: -0.0792645099944913, dphi_k_st: 0.20487334274390548, bias: 0.08290412632862827}
      swing_knee: {phi_k_sw: 0.21785848539186609, dphi_k_sw: 0.1356581406676954, bias: -0.23304809129521192}
      stance_ankle: {phi_b: -0.10179333084519615, phi_k_st: -0.040501635528991914, phi_a_st: 0.168522868709542, phi_a_sw: 0.03587207739175101, dphi_t_st: 0.03412091540291567, dphi_il: -0.07653028997222097, dphi_k_st: -0.09680383330675152, dphi_a_st: 0.0034611615285212996, dphi_a_sw: 0.025561023482394134, bias: -0.5233364767029541}
      swing_ankle: {phi_a_sw: -0.1265593160358852, dphi_a_sw: -0.1301338954096008, bias: 0.01843956997587431}
      hip_adduction: {phi_a_st: 0.2913734929934444, dphi_a_st: -0.06529865422938065, phi_roll: 0.0983629326124595, phi_yaw: -0.07121953526102497, phi_add: 0.25294963460601827, dphi_roll: 0.20787539007350594, dphi_yaw: 0.019367739546669115, dphi_add: 0.00027539381115439005, bias: 0.2065632759385243}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184672535738706, inter_leg: 0.9173323390077668, stance_knee: 0.962510740386289, swing_knee: 0.8843470020869083, stance_ankle: 1.0803517003163092, swing_ankle: 1.0137011369730315, hip_adduction: 0.9424846344019004}
    pd_gains:
      upper_body: {kp: 36.958966347709314, kd: 1.2349449134290889}
      inter_leg: {kp: 28.134308584680543, kd: 0.2966969533420483}
      stance_knee: {kp: 39.647704254678985, kd: 1.238010276157801}
      swing_knee: {kp: 2.8009170573940674, kd: 0.06715846401252595}
      stance_ankle: {kp: 34.37356138580477, kd: 0.3664036493923346}
      swing_ankle: {kp: 6.80989621816494, kd: 0.295051038903102}
      hip_adduction: {kp: 15.354359056424716, kd: 1.0312475836869375}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1245901877395178, phi_a_st: -0.4745765421919149, dphi_b: -0.043745492991909246, dphi_k_st: 0.15353483091341116, dphi_k_sw: -0.025406158646276537, dphi_a_st: 0.07053582624921761, bias: -0.40444355238092816}
      inter_leg: {phi_t_st: 0.1276649444862563, phi_il: 0.1781942157603638, phi_k_st: 0.0489192112400417, phi_k_sw: -0.14960074783652527, phi_a_st: 0.22594485628742794, dphi_il: -0.34607224075786275, bias: 0.5640630389091712}
      stance_knee: {phi_k_st: -0.11842382411636493, dphi_k_st: 0.22206095338855708, bias: 0.10355921375848966}
      swing_knee: {phi_k_sw: 0.18985261958043798, dphi_k_sw: 0.14072208450088228, bias: -0.23854903577148232}
      stance_ankle: {phi_b: -0.06615683713591497, phi_k_st: 0.0018736540957590103, phi_a_st: 0.14480179896306558, phi_a_sw: 0.04860134864258906, dphi_t_st: 0.09030471672121608, dphi_il: -0.055537120790517536, dphi_k_st: -0.04315882410538903, dphi_a_st: -0.03727160546010375, dphi_a_sw: 0.01706982582365899, bias: -0.5434258705507788}
      swing_ankle: {phi_a_sw: -0.1113175069007615, dphi_a_sw: -0.11315928594319213, bias: 0.031789269965158955}
      hip_adduction: {phi_a_st: 0.3227515169479948, dphi_a_st: -0.059880720988754535, phi_roll: 0.08973166638248567, phi_yaw: -0.06051249983995264, phi_add: 0.2261673778351712, dphi_roll: 0.19520187051018056, dphi_yaw: 0.09669743328254982, dphi_add: 0.029812761263240766, bias: 0.19021843593293772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.888103329310617, inter_leg: 0.9227148699952911, stance_knee: 0.9734590663510541, swing_knee: 0.9000811032539825, stance_ankle: 1.037293081614416, swing_ankle: 0.9820111390422843, hip_adduction: 0.9176674753906571}
    pd_gains:
      upper_body: {kp: 36.951651795612555, kd: 1.2345810567142839}
      inter_leg: {kp: 28.134477248840202, kd: 0.3150995927165269}
      stance_knee: {kp: 39.65345258982933, kd: 1.2458260889007469}
      swing_knee: {kp: 2.793209797565973, kd: 0.08498762956123819}
      stance_ankle: {kp: 34.362860567439256, kd: 0.34071126460412715}
      swing_ankle: {kp: 6.7829085318597295, kd: 0.31206476108138154}
      hip_adduction: {kp: 15.391263616267318, kd: 1.0555904129938165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.153415811498424, phi_a_st: -0.4233085532453093, dphi_b: -0.039546351700875115, dphi_k_st: 0.1427987770088572, dphi_k_sw: -0.007954786841014874, dphi_a_st: 0.08308863227071474, bias: -0.41740230315012505}
      inter_leg: {phi_t_st: 0.11702377423027224, phi_il: 0.17556028373470534, phi_k_st: 0.058256804216758135, phi_k_sw: -0.14955932945102557, phi_a_st: 0.20878565390510045, dphi_il: -0.3515958842437349, bias: 0.5694134551330103}
      stance_knee: {phi_k_st: -0.10772448375162083, dphi_k_st: 0.22943515473717735, bias: 0.08296895900423501}
      swing_knee: {phi_k_sw: 0.20451224888325467, dphi_k_sw: 0.11801253091821229, bias: -0.24583332300754338}
      stance_ankle: {phi_b: -0.09667141355666227, phi_k_st: -0.028957298140574746, phi_a_st: 0.16982187031180768, phi_a_sw: 0.06672107482418507, dphi_t_st: 0.0755407727342313, dphi_il: -0.06219843184182171, dphi_k_st: -0.07452669011464007, dphi_a_st: -0.015456682656668799, dphi_a_sw: 0.0279595521197693, bias: -0.5242045633955652}
      swing_ankle: {phi_a_sw: -0.12691189996996152, dphi_a_sw: -0.11229370973810861, bias: 0.02990784840442767}
      hip_adduction: {phi_a_st: 0.3006485290198626, dphi_a_st: -0.04851580272274522, phi_roll: 0.07984662421652722, phi_yaw: -0.0681905237883551, phi_add: 0.25300314632531673, dphi_roll: 0.19447637377026447, dphi_yaw: 0.08210716491888903, dphi_add: -0.007617957468709951, bias: 0.2155549152221118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8812193672108, inter_leg: 0.9492276917829, stance_knee: 0.9678183693881452, swing_knee: 0.8870246917883713, stance_ankle: 1.0974620354142606, swing_ankle: 0.9736003927594583, hip_adduction: 0.9211962099771607}
    pd_gains:
      upper_body: {kp: 36.923732705558535, kd: 1.1337281130365418}
      inter_leg: {kp: 28.125344719557635, kd: 0.3241083919264954}
      stance_knee: {kp: 39.6547376381103, kd: 1.2372479015291888}
      swing_knee: {kp: 2.820572793600163, kd: 0.0752657654858548}
      stance_ankle: {kp: 34.38000232680993, kd: 0.3619093085407543}
      swing_ankle: {kp: 6.816052408943813, kd: 0.30248343472889405}
      hip_adduction: {kp: 15.380882830379509, kd: 1.0280650561778257}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14536984066318998, phi_a_st: -0.4530426629978946, dphi_b: -0.05820826617598486, dphi_k_st: 0.16761336764203946, dphi_k_sw: -0.014548228363528122, dphi_a_st: 0.0903375276897985, bias: -0.4174425657274844}
      inter_leg: {phi_t_st: 0.09988730583046179, phi_il: 0.1684263833167017, phi_k_st: 0.03933784138328046, phi_k_sw: -0.1476895606303708, phi_a_st: 0.21759444985841636, dphi_il: -0.3574822386194143, bias: 0.5663152407590435}
      stance_knee: {phi_k_st: -0.10884445981545597, dphi_k_st: 0.21355590697984764, bias: 0.08051895215688261}
      swing_knee: {phi_k_sw: 0.1995871764441775, dphi_k_sw: 0.13453158226937223, bias: -0.2530962148445975}
      stance_ankle: {phi_b: -0.09564494720095118, phi_k_st: -0.017785775616711436, phi_a_st: 0.13325672203065952, phi_a_sw: 0.0721247683236405, dphi_t_st: 0.06956659587557311, dphi_il: -0.07204091792723817, dphi_k_st: -0.110036635304908, dphi_a_st: -0.0029308124193110395, dphi_a_sw: 0.03235483047836424, bias: -0.547616979822591}
      swing_ankle: {phi_a_sw: -0.12082501824706895, dphi_a_sw: -0.09712575636275518, bias: 0.030109683872330824}
      hip_adduction: {phi_a_st: 0.29657985531722314, dphi_a_st: -0.04572486580504278, phi_roll: 0.07438828467476827, phi_yaw: -0.07436934837168208, phi_add: 0.23342748395108165, dphi_roll: 0.1955096998040945, dphi_yaw: 0.08894247107937418, dphi_add: -0.016402544790987968, bias: 0.19562344694781234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8947316135656219, inter_leg: 0.9687666054694709, stance_knee: 0.9477369963640995, swing_knee: 0.8800477556313457, stance_ankle: 1.0646567604353414, swing_ankle: 1.013635056398005, hip_adduction: 0.9360090620991806}
    pd_gains:
      upper_body: {kp: 36.911156971821256, kd: 1.1404443108087126}
      inter_leg: {kp: 28.132929449339265, kd: 0.34458914088674353}
      stance_knee: {kp: 39.70220504441055, kd: 1.2391396400268204}
      swing_knee: {kp: 2.818909318295564, kd: 0.07831977724003882}
      stance_ankle: {kp: 34.36051172986796, kd: 0.3521920538268093}
      swing_ankle: {kp: 6.8219990690484575, kd: 0.3043779206626625}
      hip_adduction: {kp: 15.380661486415251, kd: 1.055474022708795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14758179495954274, phi_a_st: -0.47023735317255355, dphi_b: -0.03721701408125608, dphi_k_st: 0.14981252101178572, dphi_k_sw: -0.00479514832016108, dphi_a_st: 0.0808165590582903, bias: -0.43313868278088713}
      inter_leg: {phi_t_st: 0.09327785389062258, phi_il: 0.14747718420437603, phi_k_st: 0.04468446399522049, phi_k_sw: -0.13942796832331897, phi_a_st: 0.21871595049633977, dphi_il: -0.36915052177974234, bias: 0.5667342383126746}
      stance_knee: {phi_k_st: -0.09701322190450067, dphi_k_st: 0.24443394470822166, bias: 0.08381419659240437}
      swing_knee: {phi_k_sw: 0.2189460647211897, dphi_k_sw: 0.10320349607832917, bias: -0.23001475403922172}
      stance_ankle: {phi_b: -0.07213840860532329, phi_k_st: -0.02518375028123928, phi_a_st: 0.12620518967142075, phi_a_sw: 0.03567866892093115, dphi_t_st: 0.04171141671305096, dphi_il: -0.08009356984128424, dphi_k_st: -0.08176385462919106, dphi_a_st: -0.00997234324135259, dphi_a_sw: 0.03182420351759421, bias: -0.5432829039632979}
      swing_ankle: {phi_a_sw: -0.080381426219617, dphi_a_sw: -0.1215160823478877, bias: 0.037678978255932846}
      hip_adduction: {phi_a_st: 0.2928844666288409, dphi_a_st: -0.014097539941939751, phi_roll: 0.09580554288826802, phi_yaw: -0.07427796558812225, phi_add: 0.2347798026919579, dphi_roll: 0.19541978956870848, dphi_yaw: 0.10305326970107728, dphi_add: 0.0017148990174956037, bias: 0.19217250545824988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203476420464228, inter_leg: 0.9154983653550108, stance_knee: 0.9648985458672249, swing_knee: 0.8839040892637265, stance_ankle: 1.045347136302758, swing_ankle: 1.0163827082131032, hip_adduction: 0.9340320448590272}
    pd_gains:
      upper_body: {kp: 36.935599130541895, kd: 1.122685799624891}
      inter_leg: {kp: 28.128378932962782, kd: 0.316224229051227}
      stance_knee: {kp: 39.69547810744663, kd: 1.24304450774107}
      swing_knee: {kp: 2.8064696092642136, kd: 0.08041690508191404}
      stance_ankle: {kp: 34.37186347986368, kd: 0.37438085342253674}
      swing_ankle: {kp: 6.827510746256765, kd: 0.3031546290023648}
      hip_adduction: {kp: 15.34252597168115, kd: 1.030232144708209}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1590608812782678, phi_a_st: -0.4812836781781247, dphi_b: -0.04715855901330207, dphi_k_st: 0.17063911717372351, dphi_k_sw: 0.0015570590410621703, dphi_a_st: 0.07729760345747895, bias: -0.41724474358640135}
      inter_leg: {phi_t_st: 0.09385034865820335, phi_il: 0.1518192960665262, phi_k_st: 0.04972728759939566, phi_k_sw: -0.13877872215157253, phi_a_st: 0.21954817328333312, dphi_il: -0.3528265972466875, bias: 0.540784399127356}
      stance_knee: {phi_k_st: -0.0887451715947468, dphi_k_st: 0.20846814865903415, bias: 0.07768909280152408}
      swing_knee: {phi_k_sw: 0.21019960015593117, dphi_k_sw: 0.1204818294044516, bias: -0.2461051856001841}
      stance_ankle: {phi_b: -0.05535259106505237, phi_k_st: -0.020588685765056458, phi_a_st: 0.12939486941784717, phi_a_sw: 0.04144320743846139, dphi_t_st: 0.038411527074390384, dphi_il: -0.07555004764550034, dphi_k_st: -0.0993841887938049, dphi_a_st: -0.03385199418366633, dphi_a_sw: 0.02879863641418058, bias: -0.5284907417678405}
      swing_ankle: {phi_a_sw: -0.10229120025426003, dphi_a_sw: -0.10118537233445007, bias: 0.05241019302543466}
      hip_adduction: {phi_a_st: 0.29350563345935743, dphi_a_st: -0.06056754338178774, phi_roll: 0.10910404282440898, phi_yaw: -0.09002532888826197, phi_add: 0.2453274146468672, dphi_roll: 0.21278499223559194, dphi_yaw: 0.10412526236622742, dphi_add: 0.011574483448902606, bias: 0.1936157524909264}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219669748398974, inter_leg: 0.9853061240210164, stance_knee: 0.9515450525809461, swing_knee: 0.8699453948637195, stance_ankle: 1.0730995358393594, swing_ankle: 0.98353711408709, hip_adduction: 0.9144339065235156}
    pd_gains:
      upper_body: {kp: 36.92091738977396, kd: 1.227380356492799}
      inter_leg: {kp: 28.117246552109474, kd: 0.3237772048238035}
      stance_knee: {kp: 39.651132478285405, kd: 1.2532464170641693}
      swing_knee: {kp: 2.800332861833153, kd: 0.07872387571591911}
      stance_ankle: {kp: 34.379871340120786, kd: 0.3667504121157683}
      swing_ankle: {kp: 6.816422729907948, kd: 0.3161632533694295}
      hip_adduction: {kp: 15.368257060955992, kd: 1.0390382016689999}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13478451673390168, phi_a_st: -0.46159472931635653, dphi_b: -0.057849437038581086, dphi_k_st: 0.1455237518065797, dphi_k_sw: 0.011881228293786818, dphi_a_st: 0.09627385059520303, bias: -0.4076263070719529}
      inter_leg: {phi_t_st: 0.1127218525499048, phi_il: 0.17433105785437258, phi_k_st: 0.044394589661266755, phi_k_sw: -0.1534865016538209, phi_a_st: 0.22371732944974912, dphi_il: -0.3630887234498941, bias: 0.5685758531144895}
      stance_knee: {phi_k_st: -0.10398402690546113, dphi_k_st: 0.22560520719816157, bias: 0.07293696563883707}
      swing_knee: {phi_k_sw: 0.21336260107557342, dphi_k_sw: 0.11346864457846673, bias: -0.2603629151370322}
      stance_ankle: {phi_b: -0.09442666259227589, phi_k_st: -0.030871959157019138, phi_a_st: 0.1568506398463892, phi_a_sw: 0.04367002145033244, dphi_t_st: 0.0664548719343782, dphi_il: -0.03567548520979322, dphi_k_st: -0.01913949259803964, dphi_a_st: 0.005278832014662245, dphi_a_sw: 0.03051714993590423, bias: -0.5362172231909456}
      swing_ankle: {phi_a_sw: -0.11522345931552377, dphi_a_sw: -0.11249912402075504, bias: 0.007735599447228143}
      hip_adduction: {phi_a_st: 0.3003754322852182, dphi_a_st: -0.05568954736238027, phi_roll: 0.0817687867125898, phi_yaw: -0.09040415919712702, phi_add: 0.22113152403985853, dphi_roll: 0.2211520788188793, dphi_yaw: 0.08570076917779076, dphi_add: -0.01673202216509715, bias: 0.19776207040139002}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8906942747289998, inter_leg: 0.9584515765367715, stance_knee: 0.9312127526856322, swing_knee: 0.9105515086229043, stance_ankle: 1.0624875723590845, swing_ankle: 0.960914955645981, hip_adduction: 0.9418895191524469}
    pd_gains:
      upper_body: {kp: 36.94962858904436, kd: 1.1537290573222834}
      inter_leg: {kp: 28.131498085084342, kd: 0.33348735733269425}
      stance_knee: {kp: 39.71505428274844, kd: 1.2240889498388945}
      swing_knee: {kp: 2.817416021206878, kd: 0.09471460888218776}
      stance_ankle: {kp: 34.3719405134413, kd: 0.3630943615928489}
      swing_ankle: {kp: 6.829701773832689, kd: 0.30193406892459296}
      hip_adduction: {kp: 15.38782201524357, kd: 1.0535940363837042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15629144867836547, phi_a_st: -0.46700088893302794, dphi_b: -0.07266042226219536, dphi_k_st: 0.16657430230852927, dphi_k_sw: 0.020993901689222837, dphi_a_st: 0.09429357907750761, bias: -0.42434170086209355}
      inter_leg: {phi_t_st: 0.0800341807389501, phi_il: 0.14627873573710531, phi_k_st: 0.05402176664410965, phi_k_sw: -0.14112962361967107, phi_a_st: 0.20351199675954504, dphi_il: -0.3595152634046825, bias: 0.5515108811504568}
      stance_knee: {phi_k_st: -0.07006205205966597, dphi_k_st: 0.20655010200005844, bias: 0.06463340945755382}
      swing_knee: {phi_k_sw: 0.20140223030004492, dphi_k_sw: 0.10217285753175012, bias: -0.22701989226203492}
      stance_ankle: {phi_b: -0.0676909543972202, phi_k_st: -0.033582825259601455, phi_a_st: 0.1329008589660525, phi_a_sw: 0.04440685615149661, dphi_t_st: 0.035449988135634186, dphi_il: -0.07245830624475076, dphi_k_st: -0.09452311673520908, dphi_a_st: -0.010949374802475447, dphi_a_sw: 0.020479317987962885, bias: -0.5360297256623258}
      swing_ankle: {phi_a_sw: -0.07601207584148847, dphi_a_sw: -0.13373323301703527, bias: 0.013083132045692029}
      hip_adduction: {phi_a_st: 0.2980122080227634, dphi_a_st: -0.057312022236856115, phi_roll: 0.08480640342600759, phi_yaw: -0.08995301994604704, phi_add: 0.2234383421772115, dphi_roll: 0.20552462255862386, dphi_yaw: 0.08986554949899268, dphi_add: -0.004457480231559243, bias: 0.19560062660521582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8984124127972717, inter_leg: 0.9475697727357735, stance_knee: 0.9291546255792995, swing_knee: 0.8987594189758782, stance_ankle: 1.068155967237884, swing_ankle: 0.970814358331838, hip_adduction: 0.951049182731809}
    pd_gains:
      upper_body: {kp: 36.952001584779, kd: 1.1535650482224924}
      inter_leg: {kp: 28.128740909111368, kd: 0.34436436024643446}
      stance_knee: {kp: 39.71566957532441, kd: 1.2241244287339648}
      swing_knee: {kp: 2.8209010670466794, kd: 0.08937549725521372}
      stance_ankle: {kp: 34.362093293045554, kd: 0.3548284975174061}
      swing_ankle: {kp: 6.831059345411062, kd: 0.3095751290642725}
      hip_adduction: {kp: 15.385575061776818, kd: 1.061658106157834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15321329178231144, phi_a_st: -0.47237638795562514, dphi_b: -0.06100066873889236, dphi_k_st: 0.16271141172106943, dphi_k_sw: 0.024087030816566355, dphi_a_st: 0.09579169689247158, bias: -0.42378138924327646}
      inter_leg: {phi_t_st: 0.08585536593638124, phi_il: 0.14833821197249614, phi_k_st: 0.053594516358057495, phi_k_sw: -0.13694120215027195, phi_a_st: 0.21379986338862225, dphi_il: -0.3592643979036521, bias: 0.5525417322825343}
      stance_knee: {phi_k_st: -0.07127594776621461, dphi_k_st: 0.2168170981167932, bias: 0.0725028260575678}
      swing_knee: {phi_k_sw: 0.18592565095713204, dphi_k_sw: 0.10133980876357865, bias: -0.21865051655633116}
      stance_ankle: {phi_b: -0.059388984268910094, phi_k_st: -0.02531133977714627, phi_a_st: 0.13424747971396173, phi_a_sw: 0.05582224022942226, dphi_t_st: 0.03891696163712581, dphi_il: -0.07410460110520588, dphi_k_st: -0.10190345364846595, dphi_a_st: -0.012640360862365597, dphi_a_sw: 0.022702856739782708, bias: -0.5331320155979683}
      swing_ankle: {phi_a_sw: -0.070931482999326, dphi_a_sw: -0.13843566450475236, bias: 0.0034869687147812663}
      hip_adduction: {phi_a_st: 0.3002957734704383, dphi_a_st: -0.06216479212462558, phi_roll: 0.08025183816540152, phi_yaw: -0.08486035895000418, phi_add: 0.21760933799308482, dphi_roll: 0.20542117424111278, dphi_yaw: 0.09323888932812555, dphi_add: 0.008793006604559278, bias: 0.2044563123063894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927176726104076, inter_leg: 0.9763786270450922, stance_knee: 0.9568003295902247, swing_knee: 0.8697874567467794, stance_ankle: 1.0664625340244858, swing_ankle: 0.9754865881504245, hip_adduction: 0.9212557141322177}
    pd_gains:
      upper_body: {kp: 36.95173065172361, kd: 1.2144128277033122}
      inter_leg: {kp: 28.122830516972616, kd: 0.33630944133735285}
      stance_knee: {kp: 39.66665597701839, kd: 1.246496935156798}
      swing_knee: {kp: 2.8110347277409087, kd: 0.08512723327023965}
      stance_ankle: {kp: 34.38908993886866, kd: 0.370759697886499}
      swing_ankle: {kp: 6.817857810653856, kd: 0.30432219671250127}
      hip_adduction: {kp: 15.337400216203207, kd: 1.0683830399221588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1519056273294258, phi_a_st: -0.4264723014457416, dphi_b: -0.04707965768451638, dphi_k_st: 0.1489599776306722, dphi_k_sw: 0.0028210252473488164, dphi_a_st: 0.0932444428144243, bias: -0.40415061295306254}
      inter_leg: {phi_t_st: 0.11715903163577004, phi_il: 0.17565215583154392, phi_k_st: 0.04340395545570019, phi_k_sw: -0.15527550825067, phi_a_st: 0.22021061952465645, dphi_il: -0.36119261828136834, bias: 0.571574176069963}
      stance_knee: {phi_k_st: -0.12305157383607401, dphi_k_st: 0.22333430259842657, bias: 0.08273781071448622}
      swing_knee: {phi_k_sw: 0.21888012784127822, dphi_k_sw: 0.11614186234775331, bias: -0.2521288453304214}
      stance_ankle: {phi_b: -0.07334674083870966, phi_k_st: -0.0443994942094579, phi_a_st: 0.1470882581661978, phi_a_sw: 0.05669126374467816, dphi_t_st: 0.044649065122275976, dphi_il: -0.04341987077810495, dphi_k_st: -0.03255611145742566, dphi_a_st: 0.04609332887757429, dphi_a_sw: 0.02744125305947492, bias: -0.5394213422845002}
      swing_ankle: {phi_a_sw: -0.09879212110830615, dphi_a_sw: -0.12301934190232447, bias: 0.008834916148205332}
      hip_adduction: {phi_a_st: 0.30920492503611546, dphi_a_st: -0.04334363665597588, phi_roll: 0.07542177885479813, phi_yaw: -0.09185015823124047, phi_add: 0.215308239096687, dphi_roll: 0.22307105833114926, dphi_yaw: 0.08909917999138636, dphi_add: -0.00488627242600215, bias: 0.2037100425069966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8911362578594766, inter_leg: 0.9555727541814094, stance_knee: 0.9604449288916589, swing_knee: 0.8744137769547292, stance_ankle: 1.07056231965738, swing_ankle: 1.0212167453180527, hip_adduction: 0.9336496554790912}
    pd_gains:
      upper_body: {kp: 36.91349314284908, kd: 1.1430686552004419}
      inter_leg: {kp: 28.132575314358576, kd: 0.3182509802930162}
      stance_knee: {kp: 39.70264102548228, kd: 1.2233301468059607}
      swing_knee: {kp: 2.804764789239157, kd: 0.08145413593914623}
      stance_ankle: {kp: 34.36566582974962, kd: 0.3579146097179264}
      swing_ankle: {kp: 6.816451393426643, kd: 0.31508134940609067}
      hip_adduction: {kp: 15.340166675950249, kd: 1.061746979297457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15602489818288237, phi_a_st: -0.46625841947122854, dphi_b: -0.04448458107790045, dphi_k_st: 0.14704129978339556, dphi_k_sw: 0.011315515539590528, dphi_a_st: 0.10471858843905482, bias: -0.4293272958181053}
      inter_leg: {phi_t_st: 0.08146140468461326, phi_il: 0.14653467060598463, phi_k_st: 0.043010193111167154, phi_k_sw: -0.1376326678898126, phi_a_st: 0.19852041768363357, dphi_il: -0.37076764618816566, bias: 0.5624983451966399}
      stance_knee: {phi_k_st: -0.10426564444504557, dphi_k_st: 0.2261485102341658, bias: 0.06936278036186101}
      swing_knee: {phi_k_sw: 0.19849562812668245, dphi_k_sw: 0.11049998204987256, bias: -0.21163333210983126}
      stance_ankle: {phi_b: -0.06301880872741951, phi_k_st: -0.01490911474393649, phi_a_st: 0.12627730924404532, phi_a_sw: 0.07381726162658135, dphi_t_st: 0.05122903234135474, dphi_il: -0.07975156069472102, dphi_k_st: -0.027453315285104408, dphi_a_st: -0.0055978400875223225, dphi_a_sw: 0.0455332990265113, bias: -0.5470706306274057}
      swing_ankle: {phi_a_sw: -0.10455610053451554, dphi_a_sw: -0.11814466244181403, bias: 0.04793918029739415}
      hip_adduction: {phi_a_st: 0.3085097538964028, dphi_a_st: -0.07208903754989422, phi_roll: 0.09698227598344389, phi_yaw: -0.06664136584388368, phi_add: 0.2286684836012787, dphi_roll: 0.20524013670330182, dphi_yaw: 0.08214821723172297, dphi_add: -0.00024308347900153294, bias: 0.21668450130606354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276391129681374, inter_leg: 0.9769666583195462, stance_knee: 0.94720500889505, swing_knee: 0.8657164624636258, stance_ankle: 1.074914544502153, swing_ankle: 0.9840887743711451, hip_adduction: 0.9171161640641623}
    pd_gains:
      upper_body: {kp: 36.91493073589886, kd: 1.2192489585866808}
      inter_leg: {kp: 28.12152817082759, kd: 0.3164758809686852}
      stance_knee: {kp: 39.646571668910724, kd: 1.254061031670905}
      swing_knee: {kp: 2.8010943983757377, kd: 0.0887863751660859}
      stance_ankle: {kp: 34.3826776990558, kd: 0.36878088292372}
      swing_ankle: {kp: 6.811814330726455, kd: 0.3037991830596506}
      hip_adduction: {kp: 15.373828839521861, kd: 1.0579400174901308}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13746279315151258, phi_a_st: -0.45339783997150124, dphi_b: -0.052180110316465196, dphi_k_st: 0.14005989332948576, dphi_k_sw: 0.011243083057950463, dphi_a_st: 0.10130597711417395, bias: -0.4156119955395597}
      inter_leg: {phi_t_st: 0.1127942992003373, phi_il: 0.17663485750794455, phi_k_st: 0.04961204073086038, phi_k_sw: -0.15899154253101944, phi_a_st: 0.2194948191191767, dphi_il: -0.355909756751192, bias: 0.5707841774593584}
      stance_knee: {phi_k_st: -0.11020352342619386, dphi_k_st: 0.21227593464088865, bias: 0.07251954863721916}
      swing_knee: {phi_k_sw: 0.22827395353033944, dphi_k_sw: 0.10885168906144678, bias: -0.25316843348447815}
      stance_ankle: {phi_b: -0.09591075837683866, phi_k_st: -0.038541687588885716, phi_a_st: 0.1545203821826197, phi_a_sw: 0.05507653153775194, dphi_t_st: 0.0789617574056233, dphi_il: -0.03436663564933422, dphi_k_st: -0.017874446720187183, dphi_a_st: 0.005176637021583338, dphi_a_sw: 0.02226178217640601, bias: -0.5549421086592817}
      swing_ankle: {phi_a_sw: -0.119270021620427, dphi_a_sw: -0.11749951215697504, bias: 0.008457738058848153}
      hip_adduction: {phi_a_st: 0.30206587660963935, dphi_a_st: -0.04036769497306898, phi_roll: 0.08467604339037454, phi_yaw: -0.09250423825043513, phi_add: 0.2207185667268848, dphi_roll: 0.21518993632846348, dphi_yaw: 0.08318394168957406, dphi_add: -0.011731353239161038, bias: 0.19789316616854905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8806173985379234, inter_leg: 0.9136712714355927, stance_knee: 0.9545814465146882, swing_knee: 0.896710856957311, stance_ankle: 1.0658379167096308, swing_ankle: 1.0154774558391446, hip_adduction: 0.9416758520294793}
    pd_gains:
      upper_body: {kp: 36.91361964166894, kd: 1.148487930878002}
      inter_leg: {kp: 28.127928910889075, kd: 0.31893960986989395}
      stance_knee: {kp: 39.69283543930438, kd: 1.2358964949913094}
      swing_knee: {kp: 2.811350845254228, kd: 0.08016623047843087}
      stance_ankle: {kp: 34.37076342774743, kd: 0.35983780216384154}
      swing_ankle: {kp: 6.817427505105989, kd: 0.26620997358920356}
      hip_adduction: {kp: 15.380312425675951, kd: 1.0634866795112985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14938549235319648, phi_a_st: -0.4759152689941944, dphi_b: -0.0460477573201706, dphi_k_st: 0.15670810428937035, dphi_k_sw: -0.01075233456147549, dphi_a_st: 0.09099889727966469, bias: -0.4165468121780466}
      inter_leg: {phi_t_st: 0.13100982805528333, phi_il: 0.15163473307245712, phi_k_st: 0.05126880603056271, phi_k_sw: -0.14966730230021574, phi_a_st: 0.23852214074373815, dphi_il: -0.36478979069269857, bias: 0.5683363713153347}
      stance_knee: {phi_k_st: -0.10166203959636916, dphi_k_st: 0.23102703647203512, bias: 0.09481326354378021}
      swing_knee: {phi_k_sw: 0.2039143223499077, dphi_k_sw: 0.12491021403692314, bias: -0.25175413282043796}
      stance_ankle: {phi_b: -0.06938753435260774, phi_k_st: -0.027294995413904087, phi_a_st: 0.13517270268248252, phi_a_sw: 0.03275339044505572, dphi_t_st: 0.040947031303975166, dphi_il: -0.07970069678865437, dphi_k_st: -0.10505643286202976, dphi_a_st: -0.0064168576543419025, dphi_a_sw: 0.026157512532049104, bias: -0.5439429580378761}
      swing_ankle: {phi_a_sw: -0.11982427647257966, dphi_a_sw: -0.10035476906546076, bias: 0.04510916940961028}
      hip_adduction: {phi_a_st: 0.297140609463666, dphi_a_st: -0.06824507007504951, phi_roll: 0.08943346295073329, phi_yaw: -0.09515546977277266, phi_add: 0.2462919024190444, dphi_roll: 0.21451161329985385, dphi_yaw: 0.019983002875353893, dphi_add: 0.003321637567065731, bias: 0.22409596527894707}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.887115760908849, inter_leg: 0.9224350423928281, stance_knee: 0.9584867058906156, swing_knee: 0.8831411094810973, stance_ankle: 1.063297462974732, swing_ankle: 1.0056431302200965, hip_adduction: 0.9882290891298601}
    pd_gains:
      upper_body: {kp: 36.921789544661465, kd: 1.1479441438726492}
      inter_leg: {kp: 28.13125345453321, kd: 0.22585273444256024}
      stance_knee: {kp: 39.66389161157924, kd: 1.2558781391146272}
      swing_knee: {kp: 2.7885414860628708, kd: 0.11057789155020938}
      stance_ankle: {kp: 34.38517694778611, kd: 0.36992868248955285}
      swing_ankle: {kp: 6.819196698901047, kd: 0.2648941779423995}
      hip_adduction: {kp: 15.376656948052906, kd: 1.0625805698166666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15300551639244123, phi_a_st: -0.44721570947426054, dphi_b: -0.052040162932358, dphi_k_st: 0.17951350869382568, dphi_k_sw: -0.009571206723615548, dphi_a_st: 0.047881097195032245, bias: -0.4134844397190888}
      inter_leg: {phi_t_st: 0.09672227907182507, phi_il: 0.12959608345889426, phi_k_st: 0.053297503028559345, phi_k_sw: -0.15441979676960857, phi_a_st: 0.24452402268925696, dphi_il: -0.3610171060022447, bias: 0.5807798418852576}
      stance_knee: {phi_k_st: -0.10499683098552767, dphi_k_st: 0.22225308838054694, bias: 0.0909457643973291}
      swing_knee: {phi_k_sw: 0.21327698522021815, dphi_k_sw: 0.1381904162298041, bias: -0.23103293596434363}
      stance_ankle: {phi_b: -0.09761293069716752, phi_k_st: -0.015889727647927725, phi_a_st: 0.14327008573740427, phi_a_sw: 0.03833451869933017, dphi_t_st: 0.038448832790750474, dphi_il: -0.07528678049538698, dphi_k_st: -0.10039892344276877, dphi_a_st: 0.00467970900912629, dphi_a_sw: 0.03327310418679605, bias: -0.5422276285932931}
      swing_ankle: {phi_a_sw: -0.12867292909840808, dphi_a_sw: -0.12701876642899532, bias: 0.044506975843980834}
      hip_adduction: {phi_a_st: 0.2912793631031574, dphi_a_st: -0.07078517624638882, phi_roll: 0.0789672251737932, phi_yaw: -0.07654884448305768, phi_add: 0.23822678132720024, dphi_roll: 0.21559612361498748, dphi_yaw: 0.008783520236882529, dphi_add: 0.003881797610640151, bias: 0.2261566562755694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8930401608901068, inter_leg: 0.9668339469193739, stance_knee: 0.9552010663998832, swing_knee: 0.892829205612933, stance_ankle: 1.0573389080626154, swing_ankle: 1.012361925324148, hip_adduction: 0.9290712141220704}
    pd_gains:
      upper_body: {kp: 36.917249126079426, kd: 1.1302874395434603}
      inter_leg: {kp: 28.14110887577469, kd: 0.3483354261043067}
      stance_knee: {kp: 39.71142583136332, kd: 1.2249875763688844}
      swing_knee: {kp: 2.814203103286595, kd: 0.0732960034932048}
      stance_ankle: {kp: 34.37208920479522, kd: 0.3616724776888371}
      swing_ankle: {kp: 6.8171777859229055, kd: 0.27269534632787956}
      hip_adduction: {kp: 15.343802433510039, kd: 1.0522828076048418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14887944183826782, phi_a_st: -0.4412180663081881, dphi_b: -0.04964480075665517, dphi_k_st: 0.15191067837192834, dphi_k_sw: 0.007102290059985628, dphi_a_st: 0.050892531806780474, bias: -0.4267344370098246}
      inter_leg: {phi_t_st: 0.12997122389487062, phi_il: 0.13909145127238315, phi_k_st: 0.044343406411260576, phi_k_sw: -0.14713197323535757, phi_a_st: 0.2274362378384545, dphi_il: -0.3671992930339699, bias: 0.5657752716461287}
      stance_knee: {phi_k_st: -0.09829295690722836, dphi_k_st: 0.21408175101154514, bias: 0.08398291510035635}
      swing_knee: {phi_k_sw: 0.21592862405755603, dphi_k_sw: 0.10086141731700646, bias: -0.227421817957517}
      stance_ankle: {phi_b: -0.07472548743394436, phi_k_st: -0.025775368673841153, phi_a_st: 0.1270782822923043, phi_a_sw: 0.0730105664064635, dphi_t_st: 0.04222453221562599, dphi_il: -0.0814788738395048, dphi_k_st: -0.10271485711461702, dphi_a_st: -0.029354233041815392, dphi_a_sw: 0.03497768323887936, bias: -0.5438369683501224}
      swing_ankle: {phi_a_sw: -0.08442987958011093, dphi_a_sw: -0.12209076911234922, bias: 0.04113850827101172}
      hip_adduction: {phi_a_st: 0.29920618436329494, dphi_a_st: -0.014756022484940463, phi_roll: 0.07928640028623198, phi_yaw: -0.07004612288459608, phi_add: 0.22551255297824016, dphi_roll: 0.20205215961061973, dphi_yaw: 0.09069325258536678, dphi_add: -0.004070032480886134, bias: 0.21346652066086963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9105595508009461, inter_leg: 0.9336877898471134, stance_knee: 0.9647400654728022, swing_knee: 0.8841274982623812, stance_ankle: 1.0303861652717992, swing_ankle: 0.9874241773355894, hip_adduction: 0.9205242930077907}
    pd_gains:
      upper_body: {kp: 36.92031694829108, kd: 1.1317615130396927}
      inter_leg: {kp: 28.131105035517464, kd: 0.3292010009723687}
      stance_knee: {kp: 39.653671381836446, kd: 1.2177811073025235}
      swing_knee: {kp: 2.7920926287311314, kd: 0.06886392364134221}
      stance_ankle: {kp: 34.39696661164824, kd: 0.338613724140915}
      swing_ankle: {kp: 6.790409204164001, kd: 0.291194163154324}
      hip_adduction: {kp: 15.388905364132977, kd: 1.060554142850912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15902238442739708, phi_a_st: -0.4491813050564757, dphi_b: -0.05827619822863965, dphi_k_st: 0.16505863760538014, dphi_k_sw: 0.004448155576592644, dphi_a_st: 0.06948966143483888, bias: -0.4199023824279068}
      inter_leg: {phi_t_st: 0.12150994943529662, phi_il: 0.1702955392592989, phi_k_st: 0.055263303421838016, phi_k_sw: -0.15153709047263378, phi_a_st: 0.21303154806591967, dphi_il: -0.3797757668727105, bias: 0.5544508588858091}
      stance_knee: {phi_k_st: -0.09531416505719967, dphi_k_st: 0.20568201027033495, bias: 0.10600098595014486}
      swing_knee: {phi_k_sw: 0.21407012962840502, dphi_k_sw: 0.1350896994837483, bias: -0.2302415357380784}
      stance_ankle: {phi_b: -0.09214614100569157, phi_k_st: -0.04100734945038659, phi_a_st: 0.16466903479841738, phi_a_sw: 0.02357198244127336, dphi_t_st: 0.08588069798030329, dphi_il: -0.054158500651173225, dphi_k_st: -0.03735318039294306, dphi_a_st: -0.007412211877396239, dphi_a_sw: 0.022279706537111664, bias: -0.5480918720172733}
      swing_ankle: {phi_a_sw: -0.1055781880171911, dphi_a_sw: -0.09669050769225673, bias: 0.023296572572905964}
      hip_adduction: {phi_a_st: 0.3244656550441036, dphi_a_st: -0.013011555500413795, phi_roll: 0.09607289103318109, phi_yaw: -0.06795535976832037, phi_add: 0.22729843554096038, dphi_roll: 0.19707335601742298, dphi_yaw: 0.0606331659928584, dphi_add: 0.03548262192798952, bias: 0.22596951036293045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253846843816268, inter_leg: 0.9129009931582122, stance_knee: 0.9589079432319164, swing_knee: 0.8982072809408393, stance_ankle: 1.0677078327535532, swing_ankle: 1.0083000063403251, hip_adduction: 0.9494379914105976}
    pd_gains:
      upper_body: {kp: 36.92088785093816, kd: 1.13929438038133}
      inter_leg: {kp: 28.1312853466821, kd: 0.31786428285009105}
      stance_knee: {kp: 39.707245046419935, kd: 1.2455234300242675}
      swing_knee: {kp: 2.8097606001174644, kd: 0.08428672815923101}
      stance_ankle: {kp: 34.37167024687121, kd: 0.3762031178169644}
      swing_ankle: {kp: 6.818025192465326, kd: 0.3095200394155314}
      hip_adduction: {kp: 15.344100485159322, kd: 1.0325679900676774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1513677551242068, phi_a_st: -0.4839250348067636, dphi_b: -0.04875983103940833, dphi_k_st: 0.15928177860784856, dphi_k_sw: -0.02320738548540619, dphi_a_st: 0.0801093442119783, bias: -0.41334094811226746}
      inter_leg: {phi_t_st: 0.12316395124864012, phi_il: 0.15875170967476016, phi_k_st: 0.05685666108181805, phi_k_sw: -0.13786084258986056, phi_a_st: 0.22184893939117373, dphi_il: -0.3545214361665857, bias: 0.5359860662834063}
      stance_knee: {phi_k_st: -0.07955679236316504, dphi_k_st: 0.22033467008372518, bias: 0.08083712948958459}
      swing_knee: {phi_k_sw: 0.21822979658823793, dphi_k_sw: 0.134246082533751, bias: -0.23928751310140792}
      stance_ankle: {phi_b: -0.06201137732815795, phi_k_st: -0.005672579745842456, phi_a_st: 0.1345427855336451, phi_a_sw: 0.030669623339871083, dphi_t_st: 0.03549972317470519, dphi_il: -0.05984946810860356, dphi_k_st: -0.08842026122770144, dphi_a_st: -0.028775440068753776, dphi_a_sw: 0.03070361950475039, bias: -0.522984108465205}
      swing_ankle: {phi_a_sw: -0.09274789408237277, dphi_a_sw: -0.10422022771900892, bias: 0.05294754608747457}
      hip_adduction: {phi_a_st: 0.32365090681496456, dphi_a_st: -0.06075465306036218, phi_roll: 0.11066347635210806, phi_yaw: -0.09362208811009495, phi_add: 0.24335549107958254, dphi_roll: 0.2115536905512518, dphi_yaw: 0.10609729331393467, dphi_add: -0.01201104716974542, bias: 0.19060440884192756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8766667430562739, inter_leg: 0.9279981367278811, stance_knee: 0.9549891120884072, swing_knee: 0.9168194130967313, stance_ankle: 1.0656692151855784, swing_ankle: 0.9691124056904143, hip_adduction: 0.9227431032432266}
    pd_gains:
      upper_body: {kp: 36.95652652762835, kd: 1.1485405775345512}
      inter_leg: {kp: 28.113264949286016, kd: 0.3331672408717762}
      stance_knee: {kp: 39.67294274411467, kd: 1.3214607256425128}
      swing_knee: {kp: 2.8150583182143363, kd: 0.0671626807351309}
      stance_ankle: {kp: 34.371685252834254, kd: 0.35671975224482116}
      swing_ankle: {kp: 6.836312480477394, kd: 0.29908175931479003}
      hip_adduction: {kp: 15.3833802927192, kd: 1.0538278190755013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16717018452359472, phi_a_st: -0.47215577058572755, dphi_b: -0.03095242259855277, dphi_k_st: 0.16062121547215824, dphi_k_sw: -0.022793537069814632, dphi_a_st: 0.09688790732539593, bias: -0.4206510467965975}
      inter_leg: {phi_t_st: 0.09363151693690745, phi_il: 0.1732185561152554, phi_k_st: 0.035959166302902294, phi_k_sw: -0.12628652395368478, phi_a_st: 0.21665119724537926, dphi_il: -0.37556352022291184, bias: 0.5725638737853478}
      stance_knee: {phi_k_st: -0.09807896527741537, dphi_k_st: 0.25904113293722353, bias: 0.07036648253214757}
      swing_knee: {phi_k_sw: 0.2038353297855948, dphi_k_sw: 0.11438894663506335, bias: -0.24171462265611848}
      stance_ankle: {phi_b: -0.06673025698357408, phi_k_st: -0.006727111257246971, phi_a_st: 0.13398752558764931, phi_a_sw: 0.037813533635129536, dphi_t_st: 0.05726210635917825, dphi_il: -0.07890489902429257, dphi_k_st: -0.07920572490847405, dphi_a_st: 0.0008006427212797467, dphi_a_sw: 0.03591371955203672, bias: -0.5458722772876665}
      swing_ankle: {phi_a_sw: -0.09561880071258172, dphi_a_sw: -0.10771399158127122, bias: 0.025619103304929922}
      hip_adduction: {phi_a_st: 0.29125472534550345, dphi_a_st: -0.05359081876503369, phi_roll: 0.06052020891792165, phi_yaw: -0.05885781394381458, phi_add: 0.23442675196196183, dphi_roll: 0.21924830373476342, dphi_yaw: 0.04532989009329121, dphi_add: -0.00547027173042679, bias: 0.22844731382787015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.876078645800069, inter_leg: 0.9254139398396236, stance_knee: 0.943547030306371, swing_knee: 0.8893171257415983, stance_ankle: 1.0699037329315289, swing_ankle: 0.9593039894879194, hip_adduction: 0.9377229055712556}
    pd_gains:
      upper_body: {kp: 36.94638012626597, kd: 1.134853581954578}
      inter_leg: {kp: 28.15155488653255, kd: 0.3296435219490386}
      stance_knee: {kp: 39.70835375114328, kd: 1.2278831565572936}
      swing_knee: {kp: 2.804857606446622, kd: 0.08276346429873627}
      stance_ankle: {kp: 34.37200810697065, kd: 0.3510820504653167}
      swing_ankle: {kp: 6.834506382384812, kd: 0.30740730272769884}
      hip_adduction: {kp: 15.368168175792592, kd: 1.0483551229008854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1581055013779837, phi_a_st: -0.4859674596058543, dphi_b: -0.07204678933854508, dphi_k_st: 0.17919045583794302, dphi_k_sw: -0.021925640273514246, dphi_a_st: 0.08825361294429626, bias: -0.41088949303978783}
      inter_leg: {phi_t_st: 0.1235128782834688, phi_il: 0.1722496455472945, phi_k_st: 0.0663572177497321, phi_k_sw: -0.1438582171427679, phi_a_st: 0.2189449921451483, dphi_il: -0.3514492907508942, bias: 0.5362789603414}
      stance_knee: {phi_k_st: -0.08952214522487693, dphi_k_st: 0.21502235751489118, bias: 0.08221004717043401}
      swing_knee: {phi_k_sw: 0.21144932950570577, dphi_k_sw: 0.12881934384587698, bias: -0.23858973733456978}
      stance_ankle: {phi_b: -0.06916988941791423, phi_k_st: -0.03690866786158203, phi_a_st: 0.13312697643828028, phi_a_sw: 0.07667567978562916, dphi_t_st: 0.03907835783202507, dphi_il: -0.057594895235174526, dphi_k_st: -0.09328993885545003, dphi_a_st: -0.03397776958765116, dphi_a_sw: 0.03484861689055413, bias: -0.5222150703366013}
      swing_ankle: {phi_a_sw: -0.10678843177640919, dphi_a_sw: -0.14619156143516585, bias: 0.019886249729747008}
      hip_adduction: {phi_a_st: 0.3171861037630893, dphi_a_st: -0.06319138145573087, phi_roll: 0.1038783199885734, phi_yaw: -0.08774892514931387, phi_add: 0.24710482716681725, dphi_roll: 0.21014791691622797, dphi_yaw: 0.0679635869955811, dphi_add: -0.00805044095312039, bias: 0.2055697251359204}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.906124953604584, inter_leg: 0.913197539665199, stance_knee: 0.9458461651342207, swing_knee: 0.8830373186169249, stance_ankle: 1.0755101581886115, swing_ankle: 0.9910624792119044, hip_adduction: 0.9242932829826759}
    pd_gains:
      upper_body: {kp: 36.92452747990967, kd: 1.1377366634824884}
      inter_leg: {kp: 28.121066093370672, kd: 0.31873287803021005}
      stance_knee: {kp: 39.65341946567234, kd: 1.2430079376518421}
      swing_knee: {kp: 2.812420053030123, kd: 0.08311251643587352}
      stance_ankle: {kp: 34.38897666280189, kd: 0.36575528346806435}
      swing_ankle: {kp: 6.799064502797624, kd: 0.3140947753566406}
      hip_adduction: {kp: 15.374177739425823, kd: 1.029135463934712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15484549518684365, phi_a_st: -0.44935109920164296, dphi_b: -0.04195548834012357, dphi_k_st: 0.1420707793947599, dphi_k_sw: 0.021690142156180304, dphi_a_st: 0.10485459528232574, bias: -0.4229650651055172}
      inter_leg: {phi_t_st: 0.08568551488218094, phi_il: 0.17100495286812212, phi_k_st: 0.0386184403157429, phi_k_sw: -0.1452613787546322, phi_a_st: 0.19305864712209714, dphi_il: -0.3771321557100033, bias: 0.5501496996333759}
      stance_knee: {phi_k_st: -0.10840580884866363, dphi_k_st: 0.20539385630048254, bias: 0.07290264989579968}
      swing_knee: {phi_k_sw: 0.20270869851079448, dphi_k_sw: 0.12771390115596196, bias: -0.20690967236631647}
      stance_ankle: {phi_b: -0.07883568310139977, phi_k_st: -0.011663504790468786, phi_a_st: 0.12979581426737102, phi_a_sw: 0.04377316468535899, dphi_t_st: 0.038422240890529896, dphi_il: -0.07088261259736234, dphi_k_st: -0.07536052569668768, dphi_a_st: 0.003917790848802019, dphi_a_sw: 0.026383328144006016, bias: -0.5301087474518333}
      swing_ankle: {phi_a_sw: -0.1191871285133067, dphi_a_sw: -0.1257042476870737, bias: 0.009746825302348444}
      hip_adduction: {phi_a_st: 0.31466403360418577, dphi_a_st: -0.058802891449567685, phi_roll: 0.08851206664061397, phi_yaw: -0.07725238860140506, phi_add: 0.23573387814432417, dphi_roll: 0.22256474722638686, dphi_yaw: 0.026434965146547855, dphi_add: -0.01045746500983622, bias: 0.2124169455861276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8945414401732983, inter_leg: 0.9605329961021699, stance_knee: 0.9823189530892349, swing_knee: 0.8645844456382095, stance_ankle: 1.060599340742237, swing_ankle: 1.0195299404117073, hip_adduction: 0.9291534763463717}
    pd_gains:
      upper_body: {kp: 36.96293381582809, kd: 1.1366515427554231}
      inter_leg: {kp: 28.126465761275178, kd: 0.3311451318745014}
      stance_knee: {kp: 39.66621145916341, kd: 1.2304460828980686}
      swing_knee: {kp: 2.8168693341993234, kd: 0.08985074545992242}
      stance_ankle: {kp: 34.3751688009444, kd: 0.36875305837239375}
      swing_ankle: {kp: 6.800408498577517, kd: 0.3015700219072563}
      hip_adduction: {kp: 15.34910152300781, kd: 1.0255127932781665}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16150771004378772, phi_a_st: -0.44936948219741285, dphi_b: -0.029824664605483813, dphi_k_st: 0.16384394111586673, dphi_k_sw: 0.016541864129904785, dphi_a_st: 0.10713472461754306, bias: -0.4208728413327897}
      inter_leg: {phi_t_st: 0.10894393952413547, phi_il: 0.17595083331052833, phi_k_st: 0.04713445798398105, phi_k_sw: -0.13633593668634042, phi_a_st: 0.21963561542625318, dphi_il: -0.3788066932626073, bias: 0.5803467015780845}
      stance_knee: {phi_k_st: -0.10337205918268302, dphi_k_st: 0.2584855548583035, bias: 0.09507740105559735}
      swing_knee: {phi_k_sw: 0.22040334960275096, dphi_k_sw: 0.13996234902969376, bias: -0.25481227870472445}
      stance_ankle: {phi_b: -0.09743381433284212, phi_k_st: -0.01880554410646347, phi_a_st: 0.1633968823954835, phi_a_sw: 0.06917122727814067, dphi_t_st: 0.03977652512169322, dphi_il: -0.07669734884183543, dphi_k_st: -0.081614508713709, dphi_a_st: -0.0036707302635129047, dphi_a_sw: 0.018302831014867127, bias: -0.5476195099463744}
      swing_ankle: {phi_a_sw: -0.09396198734901222, dphi_a_sw: -0.13260273312674745, bias: 0.015428639527221647}
      hip_adduction: {phi_a_st: 0.3119073371764727, dphi_a_st: -0.04965253820831131, phi_roll: 0.09585088278859569, phi_yaw: -0.07195335921281205, phi_add: 0.24400404986500387, dphi_roll: 0.19830115719208688, dphi_yaw: 0.09458630280919818, dphi_add: 0.002801052654245565, bias: 0.21296747564371432}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333818827477606, inter_leg: 0.9251696011939401, stance_knee: 0.9501868703579812, swing_knee: 0.8738583041532364, stance_ankle: 1.0659675349308053, swing_ankle: 1.0139426973922647, hip_adduction: 0.9340963053668391}
    pd_gains:
      upper_body: {kp: 36.94224876541753, kd: 1.2176047039475923}
      inter_leg: {kp: 28.12629156778189, kd: 0.3353561469019202}
      stance_knee: {kp: 39.66705584435091, kd: 1.225328399709199}
      swing_knee: {kp: 2.8199422994138628, kd: 0.0651385710670751}
      stance_ankle: {kp: 34.38471485986208, kd: 0.36220183569137143}
      swing_ankle: {kp: 6.814834834353684, kd: 0.30657787314076174}
      hip_adduction: {kp: 15.344097645324863, kd: 1.0637254441679176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1552080358347992, phi_a_st: -0.4428149427876044, dphi_b: -0.04604223809227189, dphi_k_st: 0.15540985207681005, dphi_k_sw: 0.011387466358030802, dphi_a_st: 0.04415885232019177, bias: -0.40493846774686065}
      inter_leg: {phi_t_st: 0.12698710848051706, phi_il: 0.175165563867732, phi_k_st: 0.04146816515951526, phi_k_sw: -0.13227590573511244, phi_a_st: 0.20061874390063156, dphi_il: -0.375136817877571, bias: 0.5753896150547984}
      stance_knee: {phi_k_st: -0.11524590309235638, dphi_k_st: 0.2266633541373923, bias: 0.07620962151572815}
      swing_knee: {phi_k_sw: 0.2190589831150438, dphi_k_sw: 0.1157879834717123, bias: -0.23023926626316482}
      stance_ankle: {phi_b: -0.07202324510363516, phi_k_st: -0.02859856291538011, phi_a_st: 0.13626530113921642, phi_a_sw: 0.047316016521964224, dphi_t_st: 0.045172806433908044, dphi_il: -0.03588427119228193, dphi_k_st: -0.11015922320800353, dphi_a_st: 0.03755318475961675, dphi_a_sw: 0.034433179334472805, bias: -0.5537932219171988}
      swing_ankle: {phi_a_sw: -0.0981854233718693, dphi_a_sw: -0.1447720327197185, bias: 0.03520123606454596}
      hip_adduction: {phi_a_st: 0.3015194714659769, dphi_a_st: -0.02908545189143964, phi_roll: 0.07236447599631503, phi_yaw: -0.09409560203814538, phi_add: 0.23554555060079083, dphi_roll: 0.22177848893546906, dphi_yaw: 0.022600149326539375, dphi_add: -0.00690705417179569, bias: 0.22892586458157682}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8813713762917486, inter_leg: 0.9639093936123756, stance_knee: 0.9522584275965746, swing_knee: 0.8775160906134486, stance_ankle: 1.0448656775532323, swing_ankle: 0.9742701080415592, hip_adduction: 0.9306517777369246}
    pd_gains:
      upper_body: {kp: 36.965647710977244, kd: 1.1386010015347652}
      inter_leg: {kp: 28.116876252004214, kd: 0.3416998430035678}
      stance_knee: {kp: 39.65966526021055, kd: 1.2353996859764624}
      swing_knee: {kp: 2.8230496527005333, kd: 0.0840263771490308}
      stance_ankle: {kp: 34.362267235150824, kd: 0.3848746059876728}
      swing_ankle: {kp: 6.798884535105464, kd: 0.3098282755848376}
      hip_adduction: {kp: 15.37645669569675, kd: 1.060691058055245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.146344205276279, phi_a_st: -0.4643436308209977, dphi_b: -0.041281976448875005, dphi_k_st: 0.1708135218065787, dphi_k_sw: 0.0021023785774652434, dphi_a_st: 0.08150651579193335, bias: -0.4245735494925651}
      inter_leg: {phi_t_st: 0.0877715380205561, phi_il: 0.17793509343146524, phi_k_st: 0.03530391659157754, phi_k_sw: -0.15173661470280878, phi_a_st: 0.217793357391068, dphi_il: -0.3620802028357584, bias: 0.5730100143721077}
      stance_knee: {phi_k_st: -0.10129910472739859, dphi_k_st: 0.24182989858669837, bias: 0.0776445051903376}
      swing_knee: {phi_k_sw: 0.20215240737137596, dphi_k_sw: 0.12892680477581958, bias: -0.2546918602525497}
      stance_ankle: {phi_b: -0.07275293264333532, phi_k_st: -0.004088155991397398, phi_a_st: 0.14493832791157926, phi_a_sw: 0.03473019253508827, dphi_t_st: 0.04496247650693213, dphi_il: -0.08516215386642115, dphi_k_st: -0.07474791748352162, dphi_a_st: -0.013485809972981624, dphi_a_sw: 0.03857255290093993, bias: -0.558088092806741}
      swing_ankle: {phi_a_sw: -0.08722721681938783, dphi_a_sw: -0.1263558389156164, bias: 0.039120414236231055}
      hip_adduction: {phi_a_st: 0.2967003036733234, dphi_a_st: -0.05346050043774708, phi_roll: 0.10615768610146603, phi_yaw: -0.08775771557084838, phi_add: 0.2353906708214252, dphi_roll: 0.19406096767919678, dphi_yaw: 0.10689084498882323, dphi_add: 0.0039047457881869613, bias: 0.18486581851059025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8906562894297938, inter_leg: 0.9558008559375416, stance_knee: 0.9686055847295059, swing_knee: 0.8973310830107933, stance_ankle: 1.0511402603026145, swing_ankle: 1.0206294839443695, hip_adduction: 0.9301076305708932}
    pd_gains:
      upper_body: {kp: 36.94897909794686, kd: 1.1305374198139804}
      inter_leg: {kp: 28.126392307449123, kd: 0.308442618812906}
      stance_knee: {kp: 39.70791212854923, kd: 1.2494015626668076}
      swing_knee: {kp: 2.814108920322989, kd: 0.080555459804245}
      stance_ankle: {kp: 34.35893734309616, kd: 0.35471948530433534}
      swing_ankle: {kp: 6.821530310535932, kd: 0.27581369833339786}
      hip_adduction: {kp: 15.335330921534718, kd: 1.0619799880388208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15696979773615438, phi_a_st: -0.43691874727576774, dphi_b: -0.03849046276274461, dphi_k_st: 0.15858476448920794, dphi_k_sw: 0.007121467899980901, dphi_a_st: 0.05142954716382649, bias: -0.41817738390898834}
      inter_leg: {phi_t_st: 0.13265511208624062, phi_il: 0.179220035006876, phi_k_st: 0.06840275673562372, phi_k_sw: -0.14346287278240183, phi_a_st: 0.23478468857343013, dphi_il: -0.3561856718218853, bias: 0.5638781467647691}
      stance_knee: {phi_k_st: -0.10526577117021985, dphi_k_st: 0.2152804483472955, bias: 0.07618727828635943}
      swing_knee: {phi_k_sw: 0.224063401456342, dphi_k_sw: 0.12891874702631564, bias: -0.23201724280212965}
      stance_ankle: {phi_b: -0.07031437140252311, phi_k_st: -0.029882248170704846, phi_a_st: 0.16969725559497745, phi_a_sw: 0.08005807714048192, dphi_t_st: 0.06920368923775672, dphi_il: -0.08536801051492127, dphi_k_st: -0.10149075465163511, dphi_a_st: -0.008792306971588632, dphi_a_sw: 0.029148078325681795, bias: -0.544284630121283}
      swing_ankle: {phi_a_sw: -0.0807906219479325, dphi_a_sw: -0.12183840505170698, bias: 0.041646609291463334}
      hip_adduction: {phi_a_st: 0.28845648341900637, dphi_a_st: -0.04629171991603734, phi_roll: 0.08193787019189283, phi_yaw: -0.07610448568781875, phi_add: 0.241368211527542, dphi_roll: 0.20380799023115187, dphi_yaw: 0.04175514148944441, dphi_add: -0.007505740838720846, bias: 0.21341242959448758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9114979304486832, inter_leg: 0.9706541189867263, stance_knee: 0.9447235187419154, swing_knee: 0.9073859989664563, stance_ankle: 1.062159736825296, swing_ankle: 1.0153420634205965, hip_adduction: 0.9239531969281798}
    pd_gains:
      upper_body: {kp: 36.91279478469164, kd: 1.1417182059862097}
      inter_leg: {kp: 28.13771208339057, kd: 0.3195734460118725}
      stance_knee: {kp: 39.69457887257742, kd: 1.2365726021757704}
      swing_knee: {kp: 2.8094649473433333, kd: 0.08360821276732633}
      stance_ankle: {kp: 34.383150395731526, kd: 0.3819363695416042}
      swing_ankle: {kp: 6.8180231825358835, kd: 0.31744351099660256}
      hip_adduction: {kp: 15.343177336940979, kd: 1.0220565043284597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15215497370287748, phi_a_st: -0.4854499882966635, dphi_b: -0.04720389827516665, dphi_k_st: 0.1491411190369589, dphi_k_sw: 0.015856461243687874, dphi_a_st: 0.10290563123895997, bias: -0.4223254880234853}
      inter_leg: {phi_t_st: 0.09073886853866497, phi_il: 0.16380198793256145, phi_k_st: 0.061979539342573955, phi_k_sw: -0.1356267120190603, phi_a_st: 0.21647532724244956, dphi_il: -0.36263944897207934, bias: 0.5537851446295269}
      stance_knee: {phi_k_st: -0.09680120166167351, dphi_k_st: 0.23046367784719385, bias: 0.07926168108022515}
      swing_knee: {phi_k_sw: 0.21236294757764723, dphi_k_sw: 0.12437932424152233, bias: -0.19526031989164472}
      stance_ankle: {phi_b: -0.06770798548321526, phi_k_st: -0.013591159329739574, phi_a_st: 0.13053795243004263, phi_a_sw: 0.03944778399197707, dphi_t_st: 0.042685996118949174, dphi_il: -0.07042791231159923, dphi_k_st: -0.08469656358838004, dphi_a_st: 0.01003908602787932, dphi_a_sw: 0.0389136278044683, bias: -0.5344133830988056}
      swing_ankle: {phi_a_sw: -0.1257715750534153, dphi_a_sw: -0.10578669689334871, bias: 0.017716987117204194}
      hip_adduction: {phi_a_st: 0.3172132103885352, dphi_a_st: -0.057804149001071184, phi_roll: 0.10910991969900627, phi_yaw: -0.09925056925297515, phi_add: 0.24565971426804378, dphi_roll: 0.21016793073174309, dphi_yaw: 0.10399737289264022, dphi_add: -0.014191921117710149, bias: 0.17563133560531968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089333088279342, inter_leg: 0.9581993813395123, stance_knee: 0.962579629204687, swing_knee: 0.9043805592515322, stance_ankle: 1.0641027870170057, swing_ankle: 0.9671753913380077, hip_adduction: 0.9417753223671523}
    pd_gains:
      upper_body: {kp: 36.95029481104116, kd: 1.1512503103058473}
      inter_leg: {kp: 28.136530282791004, kd: 0.29634289057171836}
      stance_knee: {kp: 39.721070790397704, kd: 1.2302063824512035}
      swing_knee: {kp: 2.815087618347498, kd: 0.09495591348790784}
      stance_ankle: {kp: 34.36834809813588, kd: 0.35826158306071954}
      swing_ankle: {kp: 6.763113357752933, kd: 0.306790702582921}
      hip_adduction: {kp: 15.385218590241218, kd: 1.009625593394977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15993971639320465, phi_a_st: -0.4548936845632402, dphi_b: -0.06500163580746215, dphi_k_st: 0.15356369301413264, dphi_k_sw: 0.005714894502598578, dphi_a_st: 0.07180092291496931, bias: -0.4260175090954147}
      inter_leg: {phi_t_st: 0.08808666132431557, phi_il: 0.18306467293956877, phi_k_st: 0.05122912513157323, phi_k_sw: -0.13523430574877549, phi_a_st: 0.20840506092868752, dphi_il: -0.341844277022993, bias: 0.5508412181655539}
      stance_knee: {phi_k_st: -0.11744154878316922, dphi_k_st: 0.2210812699314456, bias: 0.09545253948876842}
      swing_knee: {phi_k_sw: 0.1947157372550935, dphi_k_sw: 0.13798159041357747, bias: -0.2484747543875976}
      stance_ankle: {phi_b: -0.061831133197495655, phi_k_st: -0.020939471161263053, phi_a_st: 0.1406024031177605, phi_a_sw: 0.033753055341618064, dphi_t_st: 0.03931161975199906, dphi_il: -0.07131858811061434, dphi_k_st: -0.043157430303139004, dphi_a_st: -0.01224042541901459, dphi_a_sw: 0.0177392040635825, bias: -0.5290552742024656}
      swing_ankle: {phi_a_sw: -0.10996659554761624, dphi_a_sw: -0.13496137669892522, bias: 0.026619630955483982}
      hip_adduction: {phi_a_st: 0.3187896772862408, dphi_a_st: -0.056889107656285326, phi_roll: 0.07903865383237588, phi_yaw: -0.08404583302614489, phi_add: 0.22129332799748144, dphi_roll: 0.2097190806247882, dphi_yaw: 0.057002634463072376, dphi_add: 0.0038052559738645996, bias: 0.19566955703153513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978626842395317, inter_leg: 0.9255726420197755, stance_knee: 0.9678183693881452, swing_knee: 0.8790408981082448, stance_ankle: 1.0408258689598426, swing_ankle: 1.006850937723858, hip_adduction: 0.9195606294809482}
    pd_gains:
      upper_body: {kp: 36.913622887986655, kd: 1.2329798650716528}
      inter_leg: {kp: 28.126862594317707, kd: 0.3241083919264954}
      stance_knee: {kp: 39.648696202458005, kd: 1.2571000960425278}
      swing_knee: {kp: 2.7919194401173657, kd: 0.07854190027961577}
      stance_ankle: {kp: 34.39675728374696, kd: 0.3376561238985228}
      swing_ankle: {kp: 6.763113357752933, kd: 0.2900082886692648}
      hip_adduction: {kp: 15.407440399706525, kd: 1.0544273752660065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15960586226690884, phi_a_st: -0.4548936845632402, dphi_b: -0.051331007832999015, dphi_k_st: 0.15356369301413264, dphi_k_sw: 0.011722570226285731, dphi_a_st: 0.054927754857490504, bias: -0.4166768977880284}
      inter_leg: {phi_t_st: 0.10267642510532057, phi_il: 0.18306467293956877, phi_k_st: 0.0693830980847115, phi_k_sw: -0.14445785225439797, phi_a_st: 0.23107384270082929, dphi_il: -0.341844277022993, bias: 0.5494646764393329}
      stance_knee: {phi_k_st: -0.11744154878316922, dphi_k_st: 0.20623519556731307, bias: 0.10846206406073866}
      swing_knee: {phi_k_sw: 0.21874935852947291, dphi_k_sw: 0.13798159041357747, bias: -0.2484747543875976}
      stance_ankle: {phi_b: -0.057386077051634544, phi_k_st: -0.0055892427221586796, phi_a_st: 0.1406024031177605, phi_a_sw: 0.06720525476566949, dphi_t_st: 0.08689611505966226, dphi_il: -0.05223872469755577, dphi_k_st: -0.110036635304908, dphi_a_st: 0.00091358053617311, dphi_a_sw: 0.030626453893126626, bias: -0.5186295008267756}
      swing_ankle: {phi_a_sw: -0.10996659554761624, dphi_a_sw: -0.09749295259439943, bias: 0.026619630955483982}
      hip_adduction: {phi_a_st: 0.3187896772862408, dphi_a_st: -0.05942886785219721, phi_roll: 0.08036208616014777, phi_yaw: -0.07081606685900359, phi_add: 0.24697171072449606, dphi_roll: 0.19912358457427573, dphi_yaw: 0.039971539679885974, dphi_add: -0.014574496999139094, bias: 0.22861879810276198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.886624569868923, inter_leg: 0.9304144005451207, stance_knee: 0.9733781452777641, swing_knee: 0.884784510235118, stance_ankle: 1.0483655530570668, swing_ankle: 0.9846672953710695, hip_adduction: 0.9224570873191474}
    pd_gains:
      upper_body: {kp: 36.946782555956965, kd: 1.229394076812926}
      inter_leg: {kp: 28.132145197469544, kd: 0.31003141185637156}
      stance_knee: {kp: 39.64299710626028, kd: 1.2599318029859365}
      swing_knee: {kp: 2.784521960716794, kd: 0.08005762758486361}
      stance_ankle: {kp: 34.379988429087206, kd: 0.34586108821753786}
      swing_ankle: {kp: 6.820424585331606, kd: 0.3085540591650692}
      hip_adduction: {kp: 15.38869341090556, kd: 1.0912889737591003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16161975915397622, phi_a_st: -0.4284597152139389, dphi_b: -0.030067686181748893, dphi_k_st: 0.14718010807085696, dphi_k_sw: -0.026236573901414952, dphi_a_st: 0.0860765843889519, bias: -0.4072387282184156}
      inter_leg: {phi_t_st: 0.09539785834966154, phi_il: 0.17130073153400677, phi_k_st: 0.07112567630069748, phi_k_sw: -0.13899657669934026, phi_a_st: 0.21188078152387477, dphi_il: -0.35053198919138184, bias: 0.5624941147939457}
      stance_knee: {phi_k_st: -0.09211190537127524, dphi_k_st: 0.22576433160694853, bias: 0.08087224704327178}
      swing_knee: {phi_k_sw: 0.1962776440587197, dphi_k_sw: 0.13568507368705485, bias: -0.23474670739168432}
      stance_ankle: {phi_b: -0.08276838717853896, phi_k_st: -0.017484511203006113, phi_a_st: 0.13959287619981034, phi_a_sw: 0.07755790673382507, dphi_t_st: 0.0760234637189228, dphi_il: -0.060830782477519864, dphi_k_st: -0.12608353292849378, dphi_a_st: -0.0156353479506636, dphi_a_sw: 0.03867961253350119, bias: -0.551757948456439}
      swing_ankle: {phi_a_sw: -0.11681425355587857, dphi_a_sw: -0.109690751251328, bias: 0.026917895410492748}
      hip_adduction: {phi_a_st: 0.2983967588802556, dphi_a_st: -0.04113234692673739, phi_roll: 0.08248273721364953, phi_yaw: -0.08086851107898324, phi_add: 0.2474991177117648, dphi_roll: 0.19467842310666028, dphi_yaw: 0.10727070858993083, dphi_add: 0.0032508110544169633, bias: 0.2151967750201345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.879020662704069, inter_leg: 0.9263660719436131, stance_knee: 0.9404046042694533, swing_knee: 0.8867138218357304, stance_ankle: 1.0643913682272208, swing_ankle: 0.9534371551961485, hip_adduction: 0.9187277419133613}
    pd_gains:
      upper_body: {kp: 36.92207742749918, kd: 1.1428036193967561}
      inter_leg: {kp: 28.117210444449153, kd: 0.32356653123910395}
      stance_knee: {kp: 39.71417560366143, kd: 1.2426194177199927}
      swing_knee: {kp: 2.8027894161146687, kd: 0.08779823229532656}
      stance_ankle: {kp: 34.39272614293941, kd: 0.3802883105826724}
      swing_ankle: {kp: 6.820185359412697, kd: 0.32432754108650264}
      hip_adduction: {kp: 15.368874360378946, kd: 1.0347796511412917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15655709375788812, phi_a_st: -0.46141394643129036, dphi_b: -0.043785550443107064, dphi_k_st: 0.15343784994320844, dphi_k_sw: 0.015330195734669323, dphi_a_st: 0.1049248312086564, bias: -0.4142202424349302}
      inter_leg: {phi_t_st: 0.10073639364598151, phi_il: 0.15972704386437206, phi_k_st: 0.03471262084516209, phi_k_sw: -0.14424318374716893, phi_a_st: 0.19403769356215236, dphi_il: -0.37940767060572306, bias: 0.5626181161458812}
      stance_knee: {phi_k_st: -0.0780990010770434, dphi_k_st: 0.207380802833481, bias: 0.08646848807168732}
      swing_knee: {phi_k_sw: 0.22127764690284427, dphi_k_sw: 0.12801958937081184, bias: -0.1946373446199561}
      stance_ankle: {phi_b: -0.0792735943436516, phi_k_st: 0.00046813126871392274, phi_a_st: 0.15031251183554417, phi_a_sw: 0.08327121231943294, dphi_t_st: 0.033617470612317624, dphi_il: -0.07073319937534307, dphi_k_st: -0.09027426211704122, dphi_a_st: 0.007174826810021599, dphi_a_sw: 0.027264167748845197, bias: -0.5364321380879779}
      swing_ankle: {phi_a_sw: -0.12351901764891055, dphi_a_sw: -0.12120643601148125, bias: 0.020943514236367814}
      hip_adduction: {phi_a_st: 0.30570107996994433, dphi_a_st: -0.053100165429326426, phi_roll: 0.0870577208777613, phi_yaw: -0.07689350371018763, phi_add: 0.2567662126261803, dphi_roll: 0.2277557097097147, dphi_yaw: 0.0673265715921635, dphi_add: -0.0020132355063500595, bias: 0.16779340923763497}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978626842395317, inter_leg: 0.9336514295036049, stance_knee: 0.9678183693881452, swing_knee: 0.8927583442536509, stance_ankle: 1.0574773810478524, swing_ankle: 1.006850937723858, hip_adduction: 0.9195606294809482}
    pd_gains:
      upper_body: {kp: 36.95118640264971, kd: 1.1337281130365418}
      inter_leg: {kp: 28.136530282791004, kd: 0.3241083919264954}
      stance_knee: {kp: 39.64870079778652, kd: 1.2571000960425278}
      swing_knee: {kp: 2.7919194401173657, kd: 0.0678436893673066}
      stance_ankle: {kp: 34.35962148058832, kd: 0.35826158306071954}
      swing_ankle: {kp: 6.784137540599527, kd: 0.2769402058707378}
      hip_adduction: {kp: 15.407440399706525, kd: 1.009625593394977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1275903102318699, phi_a_st: -0.4399156808173307, dphi_b: -0.05820826617598486, dphi_k_st: 0.16106092375545814, dphi_k_sw: 0.005714894502598578, dphi_a_st: 0.054927754857490504, bias: -0.41353567331673136}
      inter_leg: {phi_t_st: 0.1213002224901933, phi_il: 0.17242038486654648, phi_k_st: 0.0693830980847115, phi_k_sw: -0.15580711296591052, phi_a_st: 0.23107384270082929, dphi_il: -0.36693486629007127, bias: 0.5494646764393329}
      stance_knee: {phi_k_st: -0.0975909698283485, dphi_k_st: 0.20623519556731307, bias: 0.10846206406073866}
      swing_knee: {phi_k_sw: 0.21332116958611752, dphi_k_sw: 0.13437202229760847, bias: -0.23163363699713113}
      stance_ankle: {phi_b: -0.09564494720095118, phi_k_st: -0.04033605469214706, phi_a_st: 0.1736040670118502, phi_a_sw: 0.033753055341618064, dphi_t_st: 0.08689611505966226, dphi_il: -0.034602308324930255, dphi_k_st: -0.043157430303139004, dphi_a_st: 0.00091358053617311, dphi_a_sw: 0.030626453893126626, bias: -0.5410917916810993}
      swing_ankle: {phi_a_sw: -0.10996659554761624, dphi_a_sw: -0.10388521539821076, bias: 0.030109683872330824}
      hip_adduction: {phi_a_st: 0.304091858970395, dphi_a_st: -0.05942886785219721, phi_roll: 0.08036208616014777, phi_yaw: -0.07081606685900359, phi_add: 0.24697171072449606, dphi_roll: 0.19457968982393706, dphi_yaw: 0.039971539679885974, dphi_add: 0.031047903496426964, bias: 0.22861879810276198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8830160192337696, inter_leg: 0.9397426287656577, stance_knee: 0.9564980908030456, swing_knee: 0.8790558284690696, stance_ankle: 1.0526553489279247, swing_ankle: 0.9905158153791156, hip_adduction: 0.9319836978976572}
    pd_gains:
      upper_body: {kp: 36.958289181058916, kd: 1.1410975784929251}
      inter_leg: {kp: 28.14592331519754, kd: 0.29066015856728733}
      stance_knee: {kp: 39.65601878022571, kd: 1.2304932688228958}
      swing_knee: {kp: 2.820866759110917, kd: 0.08034009191720719}
      stance_ankle: {kp: 34.36451511336715, kd: 0.3627672188991875}
      swing_ankle: {kp: 6.811459355689046, kd: 0.30080531701793994}
      hip_adduction: {kp: 15.413492802482214, kd: 1.0573604944925734}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13069933486003837, phi_a_st: -0.4516683001814951, dphi_b: -0.03570638172007769, dphi_k_st: 0.17962985422251546, dphi_k_sw: 0.009758980843994444, dphi_a_st: 0.05060088694745195, bias: -0.4247917719322211}
      inter_leg: {phi_t_st: 0.10214454398191929, phi_il: 0.19014888425254015, phi_k_st: 0.05589318221859858, phi_k_sw: -0.1338783980833368, phi_a_st: 0.22609866492348688, dphi_il: -0.34762493636138536, bias: 0.5510297259198942}
      stance_knee: {phi_k_st: -0.1261333828829444, dphi_k_st: 0.2198464055107857, bias: 0.09502219851998808}
      swing_knee: {phi_k_sw: 0.19390475098904422, dphi_k_sw: 0.11561423673278877, bias: -0.23673764331271893}
      stance_ankle: {phi_b: -0.07725371897879622, phi_k_st: 0.00011560219774272434, phi_a_st: 0.1385415019339078, phi_a_sw: 0.03106190384476555, dphi_t_st: 0.08948731601017439, dphi_il: -0.029044727558341636, dphi_k_st: -0.04791169701814357, dphi_a_st: -0.00200554311156371, dphi_a_sw: 0.03538140276200425, bias: -0.5311565344325069}
      swing_ankle: {phi_a_sw: -0.07604269522201627, dphi_a_sw: -0.10455208293475612, bias: 0.032815800251948364}
      hip_adduction: {phi_a_st: 0.31343589708802705, dphi_a_st: -0.025297906647812514, phi_roll: 0.09607440984515142, phi_yaw: -0.08551135475303957, phi_add: 0.2373038335212559, dphi_roll: 0.20273103805180262, dphi_yaw: 0.054481674096752225, dphi_add: 0.025364189663721937, bias: 0.2312568990733951}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8980418353096224, inter_leg: 0.9379661601040159, stance_knee: 0.964314524352838, swing_knee: 0.889358212996449, stance_ankle: 1.0395512437325254, swing_ankle: 1.0058736302859765, hip_adduction: 0.9176411292476645}
    pd_gains:
      upper_body: {kp: 36.91769374098754, kd: 1.1390313322412766}
      inter_leg: {kp: 28.129386471628152, kd: 0.3222645537041226}
      stance_knee: {kp: 39.650975276615576, kd: 1.2626029128423106}
      swing_knee: {kp: 2.7886290028966254, kd: 0.07895877756376979}
      stance_ankle: {kp: 34.39108064149558, kd: 0.33742062304354564}
      swing_ankle: {kp: 6.786309587363145, kd: 0.2776406781361444}
      hip_adduction: {kp: 15.382867004315278, kd: 1.0475160471904648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16238472795540537, phi_a_st: -0.44742949600297327, dphi_b: -0.05708518035797092, dphi_k_st: 0.15981517391575922, dphi_k_sw: 0.016180666230527902, dphi_a_st: 0.059298938792017794, bias: -0.4155986695189367}
      inter_leg: {phi_t_st: 0.12594974024832262, phi_il: 0.17519751860319116, phi_k_st: 0.0653948411084941, phi_k_sw: -0.15667933529393097, phi_a_st: 0.22766274504325262, dphi_il: -0.3655025015867276, bias: 0.5575368672660727}
      stance_knee: {phi_k_st: -0.10259794750900189, dphi_k_st: 0.21162348615337057, bias: 0.10586426152112273}
      swing_knee: {phi_k_sw: 0.21296664616248312, dphi_k_sw: 0.1356619594106732, bias: -0.2323087665480988}
      stance_ankle: {phi_b: -0.09264091000254024, phi_k_st: -0.050902526634854436, phi_a_st: 0.17544399729632845, phi_a_sw: 0.07683006447414881, dphi_t_st: 0.07266138129684796, dphi_il: -0.05721519980901046, dphi_k_st: -0.11030622260505234, dphi_a_st: -0.0021805573664829517, dphi_a_sw: 0.02794150290606364, bias: -0.5298404978338138}
      swing_ankle: {phi_a_sw: -0.11920450971834652, dphi_a_sw: -0.10686301351824225, bias: 0.02922440929125114}
      hip_adduction: {phi_a_st: 0.30786264430136423, dphi_a_st: -0.06601631940994128, phi_roll: 0.09013090462044203, phi_yaw: -0.07092711822508609, phi_add: 0.24628429302448662, dphi_roll: 0.19324635908630625, dphi_yaw: 0.035291625347821806, dphi_add: -0.01906574776632753, bias: 0.22972938463476142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9024573835952248, inter_leg: 0.9374389516866453, stance_knee: 0.9625805646687989, swing_knee: 0.8771135711611995, stance_ankle: 1.0754140815118796, swing_ankle: 0.9871051627191425, hip_adduction: 0.913983453822682}
    pd_gains:
      upper_body: {kp: 36.958318268054995, kd: 1.2224693316695734}
      inter_leg: {kp: 28.135890013784643, kd: 0.2967820669003708}
      stance_knee: {kp: 39.65960608418162, kd: 1.2268220732765767}
      swing_knee: {kp: 2.7945596961284003, kd: 0.06145703356633453}
      stance_ankle: {kp: 34.360375727837614, kd: 0.3716786427264482}
      swing_ankle: {kp: 6.780219741441874, kd: 0.29203434630589425}
      hip_adduction: {kp: 15.406631038775304, kd: 1.0225615968498205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12808102080462566, phi_a_st: -0.44507703060995657, dphi_b: -0.051486041988221966, dphi_k_st: 0.14663150879516437, dphi_k_sw: 0.006366955696679977, dphi_a_st: 0.04840264561038672, bias: -0.4346454710290044}
      inter_leg: {phi_t_st: 0.09113774023215569, phi_il: 0.17936828385708445, phi_k_st: 0.06224914580336059, phi_k_sw: -0.13945394600974714, phi_a_st: 0.2091069612868404, dphi_il: -0.3376927548815045, bias: 0.5436772195432557}
      stance_knee: {phi_k_st: -0.13097136906795964, dphi_k_st: 0.22811953263031, bias: 0.09338258101065225}
      swing_knee: {phi_k_sw: 0.2179698394661621, dphi_k_sw: 0.13880667569207494, bias: -0.25301657006897654}
      stance_ankle: {phi_b: -0.061531448670528274, phi_k_st: 0.00700824009561409, phi_a_st: 0.13108949772387943, phi_a_sw: 0.04167720758274999, dphi_t_st: 0.09408779726213147, dphi_il: -0.031083382676646492, dphi_k_st: -0.03470138348000734, dphi_a_st: -0.020581637981233556, dphi_a_sw: 0.03257075481892291, bias: -0.5296879654573939}
      swing_ankle: {phi_a_sw: -0.09741414363253975, dphi_a_sw: -0.10023568607507691, bias: 0.037806362247141886}
      hip_adduction: {phi_a_st: 0.30986658621104063, dphi_a_st: -0.026814551523848117, phi_roll: 0.08572010262536456, phi_yaw: -0.08105067073035187, phi_add: 0.22439715255359358, dphi_roll: 0.20370382418252184, dphi_yaw: 0.06142269611985985, dphi_add: 0.020875182076526392, bias: 0.2289655094840552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8885612685819994, inter_leg: 0.9675447103289239, stance_knee: 0.9213549150320333, swing_knee: 0.9105015309803612, stance_ankle: 1.1030060822114338, swing_ankle: 0.9669361351822578, hip_adduction: 0.9367326493318249}
    pd_gains:
      upper_body: {kp: 36.95307082303233, kd: 1.1494767096135212}
      inter_leg: {kp: 28.124647606065427, kd: 0.3384677812956122}
      stance_knee: {kp: 39.66466312388682, kd: 1.2300515859692254}
      swing_knee: {kp: 2.826325986050736, kd: 0.10665898759413736}
      stance_ankle: {kp: 34.36719789804586, kd: 0.36508622397375606}
      swing_ankle: {kp: 6.831125260821881, kd: 0.2978435069525762}
      hip_adduction: {kp: 15.391919725866654, kd: 1.06107617822917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15495909641644445, phi_a_st: -0.4532639579490684, dphi_b: -0.028437581414051342, dphi_k_st: 0.17430357075673772, dphi_k_sw: 0.02164776277305693, dphi_a_st: 0.09132505663945123, bias: -0.42309609394144726}
      inter_leg: {phi_t_st: 0.09743186333681454, phi_il: 0.14766782016078817, phi_k_st: 0.048587213353160054, phi_k_sw: -0.13073050778112547, phi_a_st: 0.20790655040958778, dphi_il: -0.3608874299051304, bias: 0.5667172517046355}
      stance_knee: {phi_k_st: -0.09910441442186325, dphi_k_st: 0.2545740223810607, bias: 0.07939624612865548}
      swing_knee: {phi_k_sw: 0.1984207427940055, dphi_k_sw: 0.09945412302476421, bias: -0.26072804075848544}
      stance_ankle: {phi_b: -0.09437154151969462, phi_k_st: -0.024407337136148705, phi_a_st: 0.13462208333621295, phi_a_sw: 0.040749889461186926, dphi_t_st: 0.0552328961580457, dphi_il: -0.07527119503192198, dphi_k_st: -0.09097724821031258, dphi_a_st: 0.0019053910926255307, dphi_a_sw: 0.024162557895008742, bias: -0.5482571645061644}
      swing_ankle: {phi_a_sw: -0.07626627684081991, dphi_a_sw: -0.08811174507189515, bias: 0.0010547272477156241}
      hip_adduction: {phi_a_st: 0.3025546185601939, dphi_a_st: -0.06537593188987083, phi_roll: 0.0962222831454827, phi_yaw: -0.07579007506636662, phi_add: 0.23769606981112376, dphi_roll: 0.20927321960609968, dphi_yaw: 0.0922576872411995, dphi_add: 0.00461525325870245, bias: 0.19969379973002185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8822306332765005, inter_leg: 0.9569874398568213, stance_knee: 0.9451006364146112, swing_knee: 0.888764834373399, stance_ankle: 1.0634809507203669, swing_ankle: 0.9590182648242556, hip_adduction: 0.941057020873183}
    pd_gains:
      upper_body: {kp: 36.9519780091108, kd: 1.1410878487481046}
      inter_leg: {kp: 28.119774421170842, kd: 0.3289828179378598}
      stance_knee: {kp: 39.68843763787442, kd: 1.229679696523038}
      swing_knee: {kp: 2.8034327424380163, kd: 0.0847422880270314}
      stance_ankle: {kp: 34.38064892017509, kd: 0.36142023465466017}
      swing_ankle: {kp: 6.8340323238595895, kd: 0.30758320304355047}
      hip_adduction: {kp: 15.368627554598751, kd: 1.0567369778386115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1627770426611628, phi_a_st: -0.4498021947057368, dphi_b: -0.05689310693085064, dphi_k_st: 0.14550659057214474, dphi_k_sw: 0.0146913838148758, dphi_a_st: 0.10153758028723917, bias: -0.417488525360014}
      inter_leg: {phi_t_st: 0.08778862172764243, phi_il: 0.1503738355627556, phi_k_st: 0.03636103679291094, phi_k_sw: -0.1385591768159583, phi_a_st: 0.21599571345656965, dphi_il: -0.3610146170069844, bias: 0.5579253510125067}
      stance_knee: {phi_k_st: -0.09397538656626762, dphi_k_st: 0.23298083787328566, bias: 0.06883459663182073}
      swing_knee: {phi_k_sw: 0.20700545919180904, dphi_k_sw: 0.12065873630193044, bias: -0.21109187069193017}
      stance_ankle: {phi_b: -0.07834847928096839, phi_k_st: -0.0034338459397955465, phi_a_st: 0.15568155213599816, phi_a_sw: 0.0713848863110445, dphi_t_st: 0.03611641052640892, dphi_il: -0.07019594606019454, dphi_k_st: -0.09951229876979865, dphi_a_st: -0.019064728565282425, dphi_a_sw: 0.016127515425106397, bias: -0.5302506221741333}
      swing_ankle: {phi_a_sw: -0.06863583486545294, dphi_a_sw: -0.11717589647260171, bias: 0.002884061710073844}
      hip_adduction: {phi_a_st: 0.30011516528839854, dphi_a_st: -0.04871679351381935, phi_roll: 0.07810896036921192, phi_yaw: -0.08120238123501972, phi_add: 0.2389133801565069, dphi_roll: 0.21405318266869952, dphi_yaw: 0.10733280406924531, dphi_add: 0.0029403576917617228, bias: 0.17908643682920716}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9103536857257479, inter_leg: 0.9178782016696218, stance_knee: 0.9585363529847383, swing_knee: 0.9090398579554325, stance_ankle: 1.0720326502077089, swing_ankle: 1.0095309122492495, hip_adduction: 0.9372381771617249}
    pd_gains:
      upper_body: {kp: 36.92054549605878, kd: 1.1419735796586226}
      inter_leg: {kp: 28.134535505712307, kd: 0.33633092613820453}
      stance_knee: {kp: 39.65701010259943, kd: 1.2144750750981148}
      swing_knee: {kp: 2.8110660374678624, kd: 0.08256437522050407}
      stance_ankle: {kp: 34.371764480586776, kd: 0.3503911490368656}
      swing_ankle: {kp: 6.840974280060662, kd: 0.2583194406925099}
      hip_adduction: {kp: 15.345697013500152, kd: 1.0300168620674925}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16203572766689528, phi_a_st: -0.49071985770723314, dphi_b: -0.04316809596334254, dphi_k_st: 0.15997679329723313, dphi_k_sw: 0.01636040183776218, dphi_a_st: 0.08721940883535784, bias: -0.40719797552139486}
      inter_leg: {phi_t_st: 0.10191096806562339, phi_il: 0.1452810656457349, phi_k_st: 0.0387309430053627, phi_k_sw: -0.14110253413983948, phi_a_st: 0.22173740433635666, dphi_il: -0.3703525949183443, bias: 0.5387300718370995}
      stance_knee: {phi_k_st: -0.08521716942509952, dphi_k_st: 0.21632713141677098, bias: 0.08049521984629407}
      swing_knee: {phi_k_sw: 0.20472735489162794, dphi_k_sw: 0.13521876850351475, bias: -0.24103105638602693}
      stance_ankle: {phi_b: -0.06524311312512797, phi_k_st: -0.02551342912764499, phi_a_st: 0.13829263027265154, phi_a_sw: 0.06809037596616381, dphi_t_st: 0.037363521734663875, dphi_il: -0.06289185038855438, dphi_k_st: -0.08041888804782242, dphi_a_st: -0.024467763490822914, dphi_a_sw: 0.013204026671974945, bias: -0.5252175569274347}
      swing_ankle: {phi_a_sw: -0.07274732819256169, dphi_a_sw: -0.13195753148241277, bias: 0.05924738409114594}
      hip_adduction: {phi_a_st: 0.29805911361484266, dphi_a_st: -0.0620700011677549, phi_roll: 0.10299207928495421, phi_yaw: -0.05656542625927796, phi_add: 0.24749375117507388, dphi_roll: 0.21242767559757042, dphi_yaw: 0.01531011485895705, dphi_add: -0.0107728016319877, bias: 0.19431580585455904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9100325327488848, inter_leg: 0.9191747457582569, stance_knee: 0.9481784159288954, swing_knee: 0.898359149007928, stance_ankle: 1.067295164417571, swing_ankle: 1.0145356514802992, hip_adduction: 0.9474841501483757}
    pd_gains:
      upper_body: {kp: 36.919727910794464, kd: 1.14968551604504}
      inter_leg: {kp: 28.12113513719242, kd: 0.3210936006167881}
      stance_knee: {kp: 39.69364993994217, kd: 1.2415270093439177}
      swing_knee: {kp: 2.809891157417831, kd: 0.07318800276662048}
      stance_ankle: {kp: 34.3782570343938, kd: 0.3628428865021065}
      swing_ankle: {kp: 6.813154833812858, kd: 0.30818727975530963}
      hip_adduction: {kp: 15.347968272946074, kd: 1.032620204139299}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1389490898944838, phi_a_st: -0.479993028960425, dphi_b: -0.04473073332410174, dphi_k_st: 0.1597215935611248, dphi_k_sw: -0.03155702357993087, dphi_a_st: 0.08814070762392093, bias: -0.41885736387168593}
      inter_leg: {phi_t_st: 0.13672033773565306, phi_il: 0.14837178828274633, phi_k_st: 0.06381223386782653, phi_k_sw: -0.13843382531373322, phi_a_st: 0.22688341027184544, dphi_il: -0.35948959032796635, bias: 0.5494601777483633}
      stance_knee: {phi_k_st: -0.09256576703912428, dphi_k_st: 0.22362276163507272, bias: 0.07151170576815642}
      swing_knee: {phi_k_sw: 0.19660469822304144, dphi_k_sw: 0.11570018418769497, bias: -0.2501022161486966}
      stance_ankle: {phi_b: -0.07413096886273678, phi_k_st: -0.010714901839335373, phi_a_st: 0.13804845033269933, phi_a_sw: 0.03902616739383799, dphi_t_st: 0.04712117716374696, dphi_il: -0.04685100605555347, dphi_k_st: -0.09294673247360145, dphi_a_st: -0.03752925217237225, dphi_a_sw: 0.03298088031020491, bias: -0.5238362947545249}
      swing_ankle: {phi_a_sw: -0.09799602053634195, dphi_a_sw: -0.09368206628803387, bias: 0.04862265528405187}
      hip_adduction: {phi_a_st: 0.3122950483239766, dphi_a_st: -0.04973999856776746, phi_roll: 0.09347391035293208, phi_yaw: -0.08702997790740484, phi_add: 0.24437646019928697, dphi_roll: 0.202461955275472, dphi_yaw: 0.09714540052218922, dphi_add: -0.009795597812250402, bias: 0.19970410392918833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9215034597063685, inter_leg: 0.9129368310050485, stance_knee: 0.9536586545873773, swing_knee: 0.882413766242049, stance_ankle: 1.0612107764983327, swing_ankle: 0.9745607493115422, hip_adduction: 0.9450934152911109}
    pd_gains:
      upper_body: {kp: 36.948119205348256, kd: 1.1351606158839298}
      inter_leg: {kp: 28.14128947515514, kd: 0.31893357718582394}
      stance_knee: {kp: 39.65168008750472, kd: 1.3064753651231884}
      swing_knee: {kp: 2.8206449403259723, kd: 0.09120635181548775}
      stance_ankle: {kp: 34.36256098649686, kd: 0.37903593925260065}
      swing_ankle: {kp: 6.795324252893776, kd: 0.30765276068397657}
      hip_adduction: {kp: 15.334883331499674, kd: 1.018315948989633}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15931359507632456, phi_a_st: -0.4886854474392989, dphi_b: -0.02798351096827119, dphi_k_st: 0.17386356246641818, dphi_k_sw: -0.016443568346409358, dphi_a_st: 0.08076201779823064, bias: -0.42686209052718754}
      inter_leg: {phi_t_st: 0.09753818992766532, phi_il: 0.1627728116524563, phi_k_st: 0.05604044757490377, phi_k_sw: -0.12416162298101202, phi_a_st: 0.22161579129070297, dphi_il: -0.3619929893813482, bias: 0.535093284097505}
      stance_knee: {phi_k_st: -0.08919239745789809, dphi_k_st: 0.2136977241954093, bias: 0.06625013969967466}
      swing_knee: {phi_k_sw: 0.20873445737375013, dphi_k_sw: 0.11377726477584614, bias: -0.24790796985937308}
      stance_ankle: {phi_b: -0.08744321784957056, phi_k_st: -0.008195267905217837, phi_a_st: 0.1486987029689987, phi_a_sw: 0.029309606792202875, dphi_t_st: 0.027063896306208857, dphi_il: -0.07025443537039797, dphi_k_st: -0.07607600275040986, dphi_a_st: -0.018978214700769776, dphi_a_sw: 0.03289953504209117, bias: -0.5315855705563038}
      swing_ankle: {phi_a_sw: -0.10624355006440203, dphi_a_sw: -0.10792816596754985, bias: 0.05289202519577611}
      hip_adduction: {phi_a_st: 0.3166546714969182, dphi_a_st: -0.0652579986742525, phi_roll: 0.10410944197193797, phi_yaw: -0.09393924004784639, phi_add: 0.25219260021440176, dphi_roll: 0.21228324830888382, dphi_yaw: 0.10215727692289873, dphi_add: 0.01010189726887289, bias: 0.20042895468846458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8811084467950032, inter_leg: 0.9544564665144147, stance_knee: 0.9487173954157737, swing_knee: 0.8855208321447735, stance_ankle: 1.0595033409742727, swing_ankle: 0.9764140111237134, hip_adduction: 0.9211373935286907}
    pd_gains:
      upper_body: {kp: 36.93262916915508, kd: 1.1365052913898812}
      inter_leg: {kp: 28.127416751258014, kd: 0.34188855220461123}
      stance_knee: {kp: 39.64507215373593, kd: 1.262527047326231}
      swing_knee: {kp: 2.8169475514075804, kd: 0.07417187191211914}
      stance_ankle: {kp: 34.37848408287991, kd: 0.3378227735960274}
      swing_ankle: {kp: 6.8274219247480215, kd: 0.30579241825188286}
      hip_adduction: {kp: 15.377099042106341, kd: 1.0403379801339014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1546287613888185, phi_a_st: -0.44843808254908285, dphi_b: -0.05644416372240238, dphi_k_st: 0.15490088751127148, dphi_k_sw: -0.02998844933307105, dphi_a_st: 0.046947642595843296, bias: -0.4157674508584505}
      inter_leg: {phi_t_st: 0.10047254808077843, phi_il: 0.1483954031530139, phi_k_st: 0.03225076896606088, phi_k_sw: -0.1299028643879985, phi_a_st: 0.2134724182010337, dphi_il: -0.3737384967992178, bias: 0.5631695921564601}
      stance_knee: {phi_k_st: -0.1001354420303882, dphi_k_st: 0.2167886126165279, bias: 0.115650884693039}
      swing_knee: {phi_k_sw: 0.19643479392676802, dphi_k_sw: 0.12928652993023113, bias: -0.20597196173051904}
      stance_ankle: {phi_b: -0.0815049694070837, phi_k_st: -0.027555281676053745, phi_a_st: 0.12969713456809281, phi_a_sw: 0.03670725666957517, dphi_t_st: 0.06603066349933912, dphi_il: -0.06893997602799123, dphi_k_st: -0.11924643696881464, dphi_a_st: -0.006787371968260079, dphi_a_sw: 0.034642756644108874, bias: -0.5450372524496157}
      swing_ankle: {phi_a_sw: -0.07646782514509082, dphi_a_sw: -0.12036197365865295, bias: 0.038155152489186626}
      hip_adduction: {phi_a_st: 0.2931462001147621, dphi_a_st: -0.0635792352999919, phi_roll: 0.08536193804049204, phi_yaw: -0.07747289651967071, phi_add: 0.2212173549912806, dphi_roll: 0.1919085392063489, dphi_yaw: 0.10437640201633144, dphi_add: 0.01803209573705598, bias: 0.2074393464385253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8993515783846416, inter_leg: 0.935377542470902, stance_knee: 0.9577459222570587, swing_knee: 0.8834846781568235, stance_ankle: 1.032444120195145, swing_ankle: 0.9703657827539206, hip_adduction: 0.9114248372744717}
    pd_gains:
      upper_body: {kp: 36.925248166007506, kd: 1.225652644731601}
      inter_leg: {kp: 28.136090780585423, kd: 0.2945904613070325}
      stance_knee: {kp: 39.656335308607545, kd: 1.2503777454890284}
      swing_knee: {kp: 2.8060688054005762, kd: 0.06775384515508374}
      stance_ankle: {kp: 34.395732762615665, kd: 0.35780114871333796}
      swing_ankle: {kp: 6.7965894204918555, kd: 0.2938295735595538}
      hip_adduction: {kp: 15.385358271302742, kd: 1.0115222319898949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1525970633182144, phi_a_st: -0.4561132464756137, dphi_b: -0.04948256763315768, dphi_k_st: 0.1491623089343273, dphi_k_sw: -0.02080924783821389, dphi_a_st: 0.07318393227459902, bias: -0.41987314600891956}
      inter_leg: {phi_t_st: 0.0984703469034383, phi_il: 0.17659623166105864, phi_k_st: 0.05426297482326717, phi_k_sw: -0.134714262251436, phi_a_st: 0.21069708436842133, dphi_il: -0.3362570327783267, bias: 0.5516068094874313}
      stance_knee: {phi_k_st: -0.08473029881587774, dphi_k_st: 0.22226855194433368, bias: 0.09644273461395657}
      swing_knee: {phi_k_sw: 0.2219993308474601, dphi_k_sw: 0.13539654979547827, bias: -0.24564275656909823}
      stance_ankle: {phi_b: -0.0607038881148092, phi_k_st: -0.000482314391903077, phi_a_st: 0.1334996439978323, phi_a_sw: 0.08379764996609464, dphi_t_st: 0.08097631706070518, dphi_il: -0.032595692094353215, dphi_k_st: -0.04962723179021818, dphi_a_st: -0.015767311838796216, dphi_a_sw: 0.00676498511202577, bias: -0.5260219091232758}
      swing_ankle: {phi_a_sw: -0.10140772432460612, dphi_a_sw: -0.09808088725387606, bias: 0.036673528412878915}
      hip_adduction: {phi_a_st: 0.3091575000928591, dphi_a_st: -0.05582043354192575, phi_roll: 0.09461998685992083, phi_yaw: -0.07221493833715215, phi_add: 0.22914264568304232, dphi_roll: 0.18833992999729574, dphi_yaw: 0.061081533322737566, dphi_add: -0.009120236793891913, bias: 0.22842645868522124}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8937120465722408, inter_leg: 0.9581993813395123, stance_knee: 0.92794570031, swing_knee: 0.9043805592515322, stance_ankle: 1.0641027870170057, swing_ankle: 0.9671753913380077, hip_adduction: 0.9211962099771607}
    pd_gains:
      upper_body: {kp: 36.95029481104116, kd: 1.1512503103058473}
      inter_leg: {kp: 28.128723476550405, kd: 0.33955523080586386}
      stance_knee: {kp: 39.675043674323895, kd: 1.2571000960425278}
      swing_knee: {kp: 2.815087618347498, kd: 0.07742794816124218}
      stance_ankle: {kp: 34.366245967583154, kd: 0.35304376174146185}
      swing_ankle: {kp: 6.821473030322308, kd: 0.306790702582921}
      hip_adduction: {kp: 15.385218590241218, kd: 1.0533181905947366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15993971639320465, phi_a_st: -0.47146637454894424, dphi_b: -0.06500163580746215, dphi_k_st: 0.16290974634981228, dphi_k_sw: 0.02136881098412387, dphi_a_st: 0.08634850518775888, bias: -0.4260175090954147}
      inter_leg: {phi_t_st: 0.12119884089329502, phi_il: 0.15134655616192055, phi_k_st: 0.06941683858794478, phi_k_sw: -0.15580711296591052, phi_a_st: 0.2297152376604515, dphi_il: -0.36189456192378616, bias: 0.5610653240313153}
      stance_knee: {phi_k_st: -0.0742588293194956, dphi_k_st: 0.22075439735948996, bias: 0.06765451927160256}
      swing_knee: {phi_k_sw: 0.20803055423004452, dphi_k_sw: 0.10530049355260772, bias: -0.2464784761455542}
      stance_ankle: {phi_b: -0.061831133197495655, phi_k_st: -0.028121479606151654, phi_a_st: 0.13823157067910086, phi_a_sw: 0.07567005143565765, dphi_t_st: 0.07353548855207903, dphi_il: -0.06108558633728483, dphi_k_st: -0.09781539581490528, dphi_a_st: -0.01224042541901459, dphi_a_sw: 0.03517192035229007, bias: -0.5258031440464699}
      swing_ankle: {phi_a_sw: -0.07092339867870602, dphi_a_sw: -0.13496137669892522, bias: 0.03387576120864498}
      hip_adduction: {phi_a_st: 0.29657985531722314, dphi_a_st: -0.0460258475465392, phi_roll: 0.07903865383237588, phi_yaw: -0.08404583302614489, phi_add: 0.2451691424665733, dphi_roll: 0.19830217123183713, dphi_yaw: 0.03879270483329064, dphi_add: 0.0038052559738645996, bias: 0.19566955703153513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8832396339616175, inter_leg: 0.9462623554635013, stance_knee: 0.9520156186030793, swing_knee: 0.8741740161488237, stance_ankle: 1.074401419733524, swing_ankle: 0.9761178549174148, hip_adduction: 0.9374733864850435}
    pd_gains:
      upper_body: {kp: 36.91698715413332, kd: 1.1509026367611597}
      inter_leg: {kp: 28.127114041188808, kd: 0.3146653300717715}
      stance_knee: {kp: 39.650660319449, kd: 1.2311365912194285}
      swing_knee: {kp: 2.7988602304567025, kd: 0.10190941003865686}
      stance_ankle: {kp: 34.37377684425477, kd: 0.3594178390711492}
      swing_ankle: {kp: 6.83415753859356, kd: 0.3233470478906109}
      hip_adduction: {kp: 15.386287989896633, kd: 1.0501291389828247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14058446637448996, phi_a_st: -0.45855200355168657, dphi_b: -0.03259681799778314, dphi_k_st: 0.14969656227733255, dphi_k_sw: -0.016420941391605486, dphi_a_st: 0.08573219803983435, bias: -0.43018296751483476}
      inter_leg: {phi_t_st: 0.08959920699934469, phi_il: 0.1663529621698438, phi_k_st: 0.04740228589723948, phi_k_sw: -0.16278608190502827, phi_a_st: 0.2165566082084525, dphi_il: -0.360612845355783, bias: 0.5719547311292648}
      stance_knee: {phi_k_st: -0.08254251315229212, dphi_k_st: 0.2180844848529356, bias: 0.08258588148676682}
      swing_knee: {phi_k_sw: 0.19564934434047349, dphi_k_sw: 0.10434905963262994, bias: -0.21747570204598887}
      stance_ankle: {phi_b: -0.0902823369479231, phi_k_st: -0.023353498328383755, phi_a_st: 0.1427317105967492, phi_a_sw: 0.03985790243830167, dphi_t_st: 0.06637994024109917, dphi_il: -0.05143752902642502, dphi_k_st: -0.07188728085668089, dphi_a_st: -0.014750380943710029, dphi_a_sw: 0.02675124791579679, bias: -0.5464695972217033}
      swing_ankle: {phi_a_sw: -0.12146982163611039, dphi_a_sw: -0.12499349972891058, bias: 0.050360998709855644}
      hip_adduction: {phi_a_st: 0.30023807189485635, dphi_a_st: -0.05711258328246154, phi_roll: 0.10656980758452653, phi_yaw: -0.07317253001560109, phi_add: 0.24000480895168788, dphi_roll: 0.21847752265268006, dphi_yaw: 0.06253987699799395, dphi_add: -0.011860901145850507, bias: 0.18990880489410247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8783788231346369, inter_leg: 0.9511972490132033, stance_knee: 0.9602131398742711, swing_knee: 0.8709116447781518, stance_ankle: 1.0470072861862276, swing_ankle: 1.001468266186348, hip_adduction: 0.9269828064922158}
    pd_gains:
      upper_body: {kp: 36.937225058960045, kd: 1.1373542954828044}
      inter_leg: {kp: 28.130975796269084, kd: 0.32865024850914815}
      stance_knee: {kp: 39.641865797682925, kd: 1.2668877620441064}
      swing_knee: {kp: 2.7931744194399184, kd: 0.06827845588394374}
      stance_ankle: {kp: 34.37494802056707, kd: 0.36316322021151237}
      swing_ankle: {kp: 6.782243864623956, kd: 0.30779370337080064}
      hip_adduction: {kp: 15.38022841350588, kd: 1.0506772436778664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14525910721205174, phi_a_st: -0.45747073129526233, dphi_b: -0.049557941073278315, dphi_k_st: 0.15611187320278813, dphi_k_sw: -0.014012876842267985, dphi_a_st: 0.05648141270953659, bias: -0.4215019052707486}
      inter_leg: {phi_t_st: 0.10179676184663075, phi_il: 0.17187176378662294, phi_k_st: 0.049701509406218175, phi_k_sw: -0.156264159687401, phi_a_st: 0.22987984105709114, dphi_il: -0.372717410067785, bias: 0.5703350015621947}
      stance_knee: {phi_k_st: -0.08668772569330682, dphi_k_st: 0.22427954578619097, bias: 0.07548433170614223}
      swing_knee: {phi_k_sw: 0.20073966703136553, dphi_k_sw: 0.12928757222876724, bias: -0.2617706823281651}
      stance_ankle: {phi_b: -0.08909427754792526, phi_k_st: -0.035103703786615356, phi_a_st: 0.12950132381281723, phi_a_sw: 0.07486786777125194, dphi_t_st: 0.0652705422164029, dphi_il: -0.030254639617687235, dphi_k_st: -0.08282447106277631, dphi_a_st: 0.0031343884531550084, dphi_a_sw: 0.03266418081891907, bias: -0.5433758787112383}
      swing_ankle: {phi_a_sw: -0.12654167664693042, dphi_a_sw: -0.1010457294401209, bias: 0.03526067376720041}
      hip_adduction: {phi_a_st: 0.29804737248583, dphi_a_st: -0.056266191902223664, phi_roll: 0.07295102058059193, phi_yaw: -0.07862272490135024, phi_add: 0.2382097893423879, dphi_roll: 0.192993075836906, dphi_yaw: 0.09103112414796555, dphi_add: 0.014977195363919024, bias: 0.21103475166953606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8995056991546809, inter_leg: 0.9409482266895344, stance_knee: 0.9454829620749351, swing_knee: 0.8750460469410514, stance_ankle: 1.0637769678906517, swing_ankle: 1.0191399728726358, hip_adduction: 0.9321646557766127}
    pd_gains:
      upper_body: {kp: 36.922009278924186, kd: 1.1409262604081354}
      inter_leg: {kp: 28.118987981354262, kd: 0.33607805747553654}
      stance_knee: {kp: 39.649940398081306, kd: 1.2213961960128663}
      swing_knee: {kp: 2.8034374127689787, kd: 0.0826023438150668}
      stance_ankle: {kp: 34.35725239932326, kd: 0.37981108721552304}
      swing_ankle: {kp: 6.772198184891134, kd: 0.2947293094541863}
      hip_adduction: {kp: 15.366339065622826, kd: 1.0702479006526318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16451164994337886, phi_a_st: -0.4566269529114159, dphi_b: -0.050657597040943296, dphi_k_st: 0.1513721402407274, dphi_k_sw: 0.01230981359367907, dphi_a_st: 0.052823629777395326, bias: -0.4229963489294554}
      inter_leg: {phi_t_st: 0.09660568700891417, phi_il: 0.13551614112637103, phi_k_st: 0.04761154393915036, phi_k_sw: -0.12993316373627517, phi_a_st: 0.21133354746628333, dphi_il: -0.3737359008705333, bias: 0.5743113365708732}
      stance_knee: {phi_k_st: -0.10404827046913333, dphi_k_st: 0.22228861289231178, bias: 0.09440211246649881}
      swing_knee: {phi_k_sw: 0.2204402598686489, dphi_k_sw: 0.13838534766008934, bias: -0.22951291772765112}
      stance_ankle: {phi_b: -0.09244762114889045, phi_k_st: 0.0025847564226271214, phi_a_st: 0.13908836499026178, phi_a_sw: 0.07388058602233047, dphi_t_st: 0.04351701198014395, dphi_il: -0.07720251630638998, dphi_k_st: -0.07132282644386946, dphi_a_st: -0.013285873049316695, dphi_a_sw: 0.024017431109632698, bias: -0.5470377560862911}
      swing_ankle: {phi_a_sw: -0.10878725018732378, dphi_a_sw: -0.1323225066275769, bias: 0.0463773004940316}
      hip_adduction: {phi_a_st: 0.3112352038614573, dphi_a_st: -0.06434607772670277, phi_roll: 0.0974135811914862, phi_yaw: -0.0804645449298109, phi_add: 0.2339424122445195, dphi_roll: 0.20824418820089702, dphi_yaw: 0.06024784803270483, dphi_add: 0.007130341880120716, bias: 0.2295572404259965}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8991060889770585, inter_leg: 0.9408464501801531, stance_knee: 0.9537425447471846, swing_knee: 0.8757827186721937, stance_ankle: 1.0763996467673111, swing_ankle: 1.024678823932001, hip_adduction: 0.910188292937699}
    pd_gains:
      upper_body: {kp: 36.92237455666737, kd: 1.1373267338736883}
      inter_leg: {kp: 28.122320794271143, kd: 0.3377455597434078}
      stance_knee: {kp: 39.66152231520733, kd: 1.225662343774808}
      swing_knee: {kp: 2.8228307263304777, kd: 0.059246698696897}
      stance_ankle: {kp: 34.37669826053777, kd: 0.36159927364491756}
      swing_ankle: {kp: 6.767711854570622, kd: 0.29348387498294876}
      hip_adduction: {kp: 15.410241130029753, kd: 1.0185111809510934}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12427466928080841, phi_a_st: -0.44900948794936385, dphi_b: -0.045307810019705505, dphi_k_st: 0.1402707756403931, dphi_k_sw: 0.01955405080337302, dphi_a_st: 0.05479619541376969, bias: -0.41559889293379854}
      inter_leg: {phi_t_st: 0.1447276192432287, phi_il: 0.14733437730666082, phi_k_st: 0.04227771375280773, phi_k_sw: -0.14147508937214293, phi_a_st: 0.21693795368305654, dphi_il: -0.3824940457267119, bias: 0.5490571586824584}
      stance_knee: {phi_k_st: -0.10149044958542061, dphi_k_st: 0.22116907650319947, bias: 0.09035638193895314}
      swing_knee: {phi_k_sw: 0.21826075854673177, dphi_k_sw: 0.11899388063462178, bias: -0.23854610716520577}
      stance_ankle: {phi_b: -0.05118168129383521, phi_k_st: 0.011598189620209993, phi_a_st: 0.1442419183981255, phi_a_sw: 0.04129870080193481, dphi_t_st: 0.08701648616141987, dphi_il: -0.02959556252039275, dphi_k_st: -0.12417478130486712, dphi_a_st: -0.017303457077500653, dphi_a_sw: 0.020259856853759736, bias: -0.5352781971859482}
      swing_ankle: {phi_a_sw: -0.09385307788231599, dphi_a_sw: -0.13157199935987363, bias: 0.03681048036332355}
      hip_adduction: {phi_a_st: 0.29789032430104806, dphi_a_st: -0.013077438083594425, phi_roll: 0.09761407583364566, phi_yaw: -0.07329224819386711, phi_add: 0.23331841526600286, dphi_roll: 0.1964569245852741, dphi_yaw: 0.05665707582439162, dphi_add: 0.008628950702094294, bias: 0.23075478027121604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.892083886409696, inter_leg: 0.9409482266895344, stance_knee: 0.9549501209084859, swing_knee: 0.8672519408172848, stance_ankle: 1.0728125264428134, swing_ankle: 1.0191399728726358, hip_adduction: 0.9321646557766127}
    pd_gains:
      upper_body: {kp: 36.9302383890588, kd: 1.1403235185576752}
      inter_leg: {kp: 28.12040777375079, kd: 0.31627627183038026}
      stance_knee: {kp: 39.66525812889615, kd: 1.2401010073547227}
      swing_knee: {kp: 2.8212411951250655, kd: 0.0826023438150668}
      stance_ankle: {kp: 34.351462281291994, kd: 0.3593992341431693}
      swing_ankle: {kp: 6.818159510696714, kd: 0.2574330815048408}
      hip_adduction: {kp: 15.351163585240352, kd: 1.0702479006526318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16451164994337886, phi_a_st: -0.43904549637631146, dphi_b: -0.0450095246842034, dphi_k_st: 0.1523706145463821, dphi_k_sw: 0.010384492451426999, dphi_a_st: 0.052823629777395326, bias: -0.4239386495878722}
      inter_leg: {phi_t_st: 0.13668498388042943, phi_il: 0.13551614112637103, phi_k_st: 0.0463846963017053, phi_k_sw: -0.12993316373627517, phi_a_st: 0.19775181069047743, dphi_il: -0.377680623597421, bias: 0.5743113365708732}
      stance_knee: {phi_k_st: -0.10404827046913333, dphi_k_st: 0.21460460188565286, bias: 0.09440211246649881}
      swing_knee: {phi_k_sw: 0.2204402598686489, dphi_k_sw: 0.11932081477628463, bias: -0.20970924765864862}
      stance_ankle: {phi_b: -0.09244762114889045, phi_k_st: -0.00933610044868012, phi_a_st: 0.13908836499026178, phi_a_sw: 0.07388058602233047, dphi_t_st: 0.04351701198014395, dphi_il: -0.07720251630638998, dphi_k_st: -0.029359067102618305, dphi_a_st: -0.0024132929836537215, dphi_a_sw: 0.024017431109632698, bias: -0.5470377560862911}
      swing_ankle: {phi_a_sw: -0.09487904459314891, dphi_a_sw: -0.13719413575696746, bias: 0.02683991150494921}
      hip_adduction: {phi_a_st: 0.29844887989103963, dphi_a_st: -0.07755814979797025, phi_roll: 0.0974135811914862, phi_yaw: -0.06031186625094019, phi_add: 0.23126185571917368, dphi_roll: 0.20824418820089702, dphi_yaw: 0.015805089200281806, dphi_add: 0.0010266352820582606, bias: 0.19603734916883916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241132716356724, inter_leg: 0.9522288631713012, stance_knee: 0.9686758510096393, swing_knee: 0.8685588401887998, stance_ankle: 1.052435755398539, swing_ankle: 1.0213100847024, hip_adduction: 0.9212659882411051}
    pd_gains:
      upper_body: {kp: 36.92035814934244, kd: 1.1334888484921013}
      inter_leg: {kp: 28.115918332529148, kd: 0.33386018901039033}
      stance_knee: {kp: 39.65619888178272, kd: 1.2592446132857313}
      swing_knee: {kp: 2.8184702215368893, kd: 0.09294438410025782}
      stance_ankle: {kp: 34.374977586999314, kd: 0.3736178206263576}
      swing_ankle: {kp: 6.806448100090526, kd: 0.2980582973049995}
      hip_adduction: {kp: 15.37249387259843, kd: 1.0443182677165461}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16157651524105346, phi_a_st: -0.45495267377791176, dphi_b: -0.059278998273049124, dphi_k_st: 0.14091594384709752, dphi_k_sw: 0.015160414287578085, dphi_a_st: 0.09678405006230374, bias: -0.4129953777351566}
      inter_leg: {phi_t_st: 0.13834841532908654, phi_il: 0.13815238407137728, phi_k_st: 0.05297971536351386, phi_k_sw: -0.12318974796029925, phi_a_st: 0.22291807659658736, dphi_il: -0.3572851621112188, bias: 0.5697229690468808}
      stance_knee: {phi_k_st: -0.10221223840884759, dphi_k_st: 0.2141082907921634, bias: 0.07205089474167761}
      swing_knee: {phi_k_sw: 0.21984996450883226, dphi_k_sw: 0.11603832335729522, bias: -0.2318891749846911}
      stance_ankle: {phi_b: -0.10295316297272548, phi_k_st: -0.03357620625314856, phi_a_st: 0.15212258169100074, phi_a_sw: 0.07276448008945599, dphi_t_st: 0.04966114420876806, dphi_il: -0.08086905662562452, dphi_k_st: -0.031846466553098675, dphi_a_st: 0.005074777939664684, dphi_a_sw: 0.021755480318794745, bias: -0.5467045785532206}
      swing_ankle: {phi_a_sw: -0.09284682543963582, dphi_a_sw: -0.12141665780385529, bias: 0.05153978876724612}
      hip_adduction: {phi_a_st: 0.30569498682184687, dphi_a_st: -0.04706413073525496, phi_roll: 0.09833674935368553, phi_yaw: -0.06642505981529885, phi_add: 0.22032940821710723, dphi_roll: 0.2211795626277228, dphi_yaw: 0.0896665567084419, dphi_add: -0.009268455076852708, bias: 0.1936095301394805}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8933063842785348, inter_leg: 0.9444776363382542, stance_knee: 0.9478559011518363, swing_knee: 0.8842145741413011, stance_ankle: 1.0745413468014864, swing_ankle: 1.0055502927663886, hip_adduction: 0.9364671753411624}
    pd_gains:
      upper_body: {kp: 36.92606950556117, kd: 1.13118894156845}
      inter_leg: {kp: 28.124490350779755, kd: 0.3273218597140198}
      stance_knee: {kp: 39.705469141831244, kd: 1.2202890610800794}
      swing_knee: {kp: 2.7853799227565164, kd: 0.0806952336129772}
      stance_ankle: {kp: 34.33185497759318, kd: 0.3862984414612091}
      swing_ankle: {kp: 6.8083527250542915, kd: 0.31843472570460224}
      hip_adduction: {kp: 15.36990299446444, kd: 1.035064456222197}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1613783512269642, phi_a_st: -0.4598088263358338, dphi_b: -0.040590563550140873, dphi_k_st: 0.1613194178807394, dphi_k_sw: 0.0178847360420102, dphi_a_st: 0.09032237367347329, bias: -0.4307543457690181}
      inter_leg: {phi_t_st: 0.10301089081682421, phi_il: 0.16620311249412256, phi_k_st: 0.03853019934040769, phi_k_sw: -0.15583751298995357, phi_a_st: 0.18951028428687927, dphi_il: -0.3866566593028931, bias: 0.5571160470238693}
      stance_knee: {phi_k_st: -0.08535765251859549, dphi_k_st: 0.22889408849181805, bias: 0.12038413521771618}
      swing_knee: {phi_k_sw: 0.2167446314306008, dphi_k_sw: 0.13617395419355502, bias: -0.2317259287800695}
      stance_ankle: {phi_b: -0.09647761974837744, phi_k_st: -0.030719545710294702, phi_a_st: 0.12334376626667068, phi_a_sw: 0.08156196150741064, dphi_t_st: 0.03616292639269189, dphi_il: -0.0645132979176744, dphi_k_st: -0.020777650584992004, dphi_a_st: 0.015458893906877746, dphi_a_sw: 0.012064544925357587, bias: -0.5295130217723172}
      swing_ankle: {phi_a_sw: -0.1235404499293421, dphi_a_sw: -0.1359771256983549, bias: 0.03768279608764412}
      hip_adduction: {phi_a_st: 0.31068368372200217, dphi_a_st: -0.07109663975747835, phi_roll: 0.08912429288907603, phi_yaw: -0.07421601317632537, phi_add: 0.26194037762575145, dphi_roll: 0.21834262246341868, dphi_yaw: 0.03284133086343268, dphi_add: -0.007730558002384936, bias: 0.17381876633106058}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9001335787352078, inter_leg: 0.9236384651428832, stance_knee: 0.9670538908153036, swing_knee: 0.8817489726712963, stance_ankle: 1.066335736719442, swing_ankle: 0.9850938467027124, hip_adduction: 0.9144009326843938}
    pd_gains:
      upper_body: {kp: 36.95350980163614, kd: 1.2322835288209009}
      inter_leg: {kp: 28.130578199695766, kd: 0.29510382537345115}
      stance_knee: {kp: 39.65339069358003, kd: 1.2157120949064715}
      swing_knee: {kp: 2.8018169244709035, kd: 0.10189716211173323}
      stance_ankle: {kp: 34.362979153053466, kd: 0.36346709005053796}
      swing_ankle: {kp: 6.772012359720579, kd: 0.29313060951744646}
      hip_adduction: {kp: 15.376353636910205, kd: 1.0649475034217704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13439173373204355, phi_a_st: -0.44122471134597124, dphi_b: -0.04514930240408816, dphi_k_st: 0.14229334677333777, dphi_k_sw: -0.004793232732935585, dphi_a_st: 0.05815225121272227, bias: -0.42751188263026174}
      inter_leg: {phi_t_st: 0.10385191685252013, phi_il: 0.12890229559017558, phi_k_st: 0.053172997775818534, phi_k_sw: -0.14297025449578654, phi_a_st: 0.21651942407713518, dphi_il: -0.335323952262976, bias: 0.5521613401131458}
      stance_knee: {phi_k_st: -0.11289978218507186, dphi_k_st: 0.2268946515334157, bias: 0.09920120308774596}
      swing_knee: {phi_k_sw: 0.21133367658833876, dphi_k_sw: 0.13918043189521245, bias: -0.23713100373680276}
      stance_ankle: {phi_b: -0.05846898222293298, phi_k_st: 0.00250484648013739, phi_a_st: 0.1427964651246379, phi_a_sw: 0.046333909437369175, dphi_t_st: 0.04168060336865474, dphi_il: -0.07393200011921179, dphi_k_st: -0.1086226999190678, dphi_a_st: 0.001148303671927481, dphi_a_sw: 0.03591898291625258, bias: -0.5184002743624084}
      swing_ankle: {phi_a_sw: -0.10596021069971868, dphi_a_sw: -0.09376805162632984, bias: 0.03883816616217824}
      hip_adduction: {phi_a_st: 0.30790405963556705, dphi_a_st: -0.07285148644448833, phi_roll: 0.0872565934668552, phi_yaw: -0.08534168681264502, phi_add: 0.2311728627796283, dphi_roll: 0.2047592022012414, dphi_yaw: 0.015140992309946217, dphi_add: 0.02641099618865184, bias: 0.21811641563843762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8837698919606097, inter_leg: 0.9551684310279167, stance_knee: 0.9606338764874741, swing_knee: 0.8759824162350855, stance_ankle: 1.0630613119112682, swing_ankle: 1.0098437867950067, hip_adduction: 0.9829791314734171}
    pd_gains:
      upper_body: {kp: 36.93005218611471, kd: 1.1436013917428753}
      inter_leg: {kp: 28.134833508888086, kd: 0.32958220489054924}
      stance_knee: {kp: 39.65053553594686, kd: 1.2550883118118301}
      swing_knee: {kp: 2.7876016937722827, kd: 0.10439880181021609}
      stance_ankle: {kp: 34.39133882289869, kd: 0.36649239972832115}
      swing_ankle: {kp: 6.810941068525459, kd: 0.3021451527624877}
      hip_adduction: {kp: 15.380421412722983, kd: 1.0609026504904815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13733518092827238, phi_a_st: -0.44452465230685584, dphi_b: -0.06353786192685956, dphi_k_st: 0.17046733829268612, dphi_k_sw: -0.008833333873149449, dphi_a_st: 0.09449617286445941, bias: -0.41178133520753923}
      inter_leg: {phi_t_st: 0.10666787533737045, phi_il: 0.12766071610382332, phi_k_st: 0.042083728798010346, phi_k_sw: -0.1566445172680099, phi_a_st: 0.22217260452321852, dphi_il: -0.36909779475514776, bias: 0.5818563997134959}
      stance_knee: {phi_k_st: -0.09824806821048085, dphi_k_st: 0.22732882807127913, bias: 0.08286491592919194}
      swing_knee: {phi_k_sw: 0.21996581501389098, dphi_k_sw: 0.12712775094266207, bias: -0.2373203266274504}
      stance_ankle: {phi_b: -0.09321087243007696, phi_k_st: -0.022425763361048907, phi_a_st: 0.13421600331802466, phi_a_sw: 0.027419733731219125, dphi_t_st: 0.07813005913514501, dphi_il: -0.07400038634700395, dphi_k_st: -0.11322933697009573, dphi_a_st: -0.007546798375868698, dphi_a_sw: 0.012032974399109364, bias: -0.5365730272566982}
      swing_ankle: {phi_a_sw: -0.1120430180813776, dphi_a_sw: -0.10300436775676351, bias: 0.041246076987159666}
      hip_adduction: {phi_a_st: 0.29614622364846266, dphi_a_st: -0.07920418992625161, phi_roll: 0.08016642617175733, phi_yaw: -0.052654605795655465, phi_add: 0.2282463994367389, dphi_roll: 0.1916802681701253, dphi_yaw: 0.08664560166168309, dphi_add: 0.00473312699463948, bias: 0.18332990450072534}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915823761096715, inter_leg: 0.9189751203814432, stance_knee: 0.9338192382528182, swing_knee: 0.8781904856468289, stance_ankle: 1.045231447168173, swing_ankle: 1.0085582898707721, hip_adduction: 0.9457234448913175}
    pd_gains:
      upper_body: {kp: 36.95706706199074, kd: 1.1506476086970614}
      inter_leg: {kp: 28.12623009986901, kd: 0.334313117228698}
      stance_knee: {kp: 39.7170751781903, kd: 1.2340893071284411}
      swing_knee: {kp: 2.8161594203453904, kd: 0.09192773304118829}
      stance_ankle: {kp: 34.37186789527651, kd: 0.3759635040116329}
      swing_ankle: {kp: 6.82672550632958, kd: 0.2971956106493462}
      hip_adduction: {kp: 15.37974994119861, kd: 1.0616040770203976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16192840856052126, phi_a_st: -0.4732235159137211, dphi_b: -0.06909210544386256, dphi_k_st: 0.161605432872764, dphi_k_sw: 0.023235747161018547, dphi_a_st: 0.07611320025001483, bias: -0.4196698062632664}
      inter_leg: {phi_t_st: 0.08582407946992177, phi_il: 0.1841043518865791, phi_k_st: 0.0454764981418222, phi_k_sw: -0.1235077340137697, phi_a_st: 0.22012997012531338, dphi_il: -0.35775868806793254, bias: 0.5525443172008538}
      stance_knee: {phi_k_st: -0.0887912287634452, dphi_k_st: 0.2080339301184543, bias: 0.0837451556060089}
      swing_knee: {phi_k_sw: 0.2085049370135766, dphi_k_sw: 0.12011599536414924, bias: -0.24831311266091352}
      stance_ankle: {phi_b: -0.061888544789142824, phi_k_st: -0.015816920120227403, phi_a_st: 0.13880167044300884, phi_a_sw: 0.037476265371435474, dphi_t_st: 0.04298835830398691, dphi_il: -0.06714646830937426, dphi_k_st: -0.08966807834424675, dphi_a_st: -0.010191671587647281, dphi_a_sw: 0.018546332272132558, bias: -0.5272506893468669}
      swing_ankle: {phi_a_sw: -0.06290602923236736, dphi_a_sw: -0.13560478052917327, bias: 0.0566829391997027}
      hip_adduction: {phi_a_st: 0.307744196781493, dphi_a_st: -0.05808721298174338, phi_roll: 0.08326043886343831, phi_yaw: -0.09350234783643212, phi_add: 0.23287742706417855, dphi_roll: 0.21382967826124522, dphi_yaw: 0.09626500198812485, dphi_add: 0.006616730006594449, bias: 0.19368940202273943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915692014163216, inter_leg: 0.9446593657682425, stance_knee: 0.969718149255045, swing_knee: 0.88861191929558, stance_ankle: 1.0458516577778478, swing_ankle: 1.0080122785110677, hip_adduction: 0.9239968324323118}
    pd_gains:
      upper_body: {kp: 36.944734708472794, kd: 1.1326662686420306}
      inter_leg: {kp: 28.127868968728993, kd: 0.31812305665013857}
      stance_knee: {kp: 39.648810690648034, kd: 1.2662996685494827}
      swing_knee: {kp: 2.790926846006555, kd: 0.07511784057961572}
      stance_ankle: {kp: 34.40987835851445, kd: 0.3503640555445374}
      swing_ankle: {kp: 6.77660096739999, kd: 0.3202290230007159}
      hip_adduction: {kp: 15.381850526116809, kd: 1.0589808539369394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15552336730061836, phi_a_st: -0.4606710606093142, dphi_b: -0.02977861362975793, dphi_k_st: 0.14580313584194543, dphi_k_sw: -0.012645792059495259, dphi_a_st: 0.057281278666930786, bias: -0.4122392516307496}
      inter_leg: {phi_t_st: 0.09860200853112576, phi_il: 0.17915730903627147, phi_k_st: 0.06583277243713563, phi_k_sw: -0.15712836014871798, phi_a_st: 0.21177875222734904, dphi_il: -0.36497061475031445, bias: 0.5594815965193837}
      stance_knee: {phi_k_st: -0.09497518327806491, dphi_k_st: 0.21757247435389235, bias: 0.08165115379523419}
      swing_knee: {phi_k_sw: 0.20952107328694736, dphi_k_sw: 0.13213962314844604, bias: -0.2484074013903295}
      stance_ankle: {phi_b: -0.08458420747269718, phi_k_st: -0.04212040127224454, phi_a_st: 0.13387763446479228, phi_a_sw: 0.06879075622563122, dphi_t_st: 0.069052829730745, dphi_il: -0.06824974504568787, dphi_k_st: -0.08006066798558148, dphi_a_st: -0.0119473452599365, dphi_a_sw: 0.04166083684223178, bias: -0.5213987397327599}
      swing_ankle: {phi_a_sw: -0.12085923545591856, dphi_a_sw: -0.11109783737162447, bias: 0.029633820267824157}
      hip_adduction: {phi_a_st: 0.3029685675332407, dphi_a_st: -0.056192917629562765, phi_roll: 0.08145264907130716, phi_yaw: -0.08239813666775991, phi_add: 0.2361920402051165, dphi_roll: 0.19791873385318892, dphi_yaw: 0.08239219631744726, dphi_add: 0.013275361204222916, bias: 0.21552999986430577}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8951156791948154, inter_leg: 0.9795930509637311, stance_knee: 0.944001265204147, swing_knee: 0.8772108010507895, stance_ankle: 1.069971164149053, swing_ankle: 0.9525884369949703, hip_adduction: 0.9372299167545309}
    pd_gains:
      upper_body: {kp: 36.9297929421659, kd: 1.144450486237912}
      inter_leg: {kp: 28.1231692897932, kd: 0.30832719829391003}
      stance_knee: {kp: 39.69591578123041, kd: 1.235901208667176}
      swing_knee: {kp: 2.7957217188842427, kd: 0.09520887035019675}
      stance_ankle: {kp: 34.34497288584282, kd: 0.36376843993705976}
      swing_ankle: {kp: 6.819906301605025, kd: 0.2975173969967943}
      hip_adduction: {kp: 15.373243697266938, kd: 1.022762002692219}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14755646448398407, phi_a_st: -0.46175192516504393, dphi_b: -0.04046313935440279, dphi_k_st: 0.16781025297706623, dphi_k_sw: 0.012449890758636235, dphi_a_st: 0.1004693155836283, bias: -0.41700286268449754}
      inter_leg: {phi_t_st: 0.10160047214025494, phi_il: 0.17527060627137764, phi_k_st: 0.04797650876229833, phi_k_sw: -0.13415802630552312, phi_a_st: 0.21807470609897583, dphi_il: -0.3608733792842033, bias: 0.563851437895934}
      stance_knee: {phi_k_st: -0.10031247724836626, dphi_k_st: 0.21273493070638547, bias: 0.07440203605589567}
      swing_knee: {phi_k_sw: 0.20591659490689132, dphi_k_sw: 0.12986593247655337, bias: -0.2100524673583943}
      stance_ankle: {phi_b: -0.0880340937890787, phi_k_st: -0.009650441469446358, phi_a_st: 0.1592848152419821, phi_a_sw: 0.06346870669893932, dphi_t_st: 0.04452815348303508, dphi_il: -0.0671612267620594, dphi_k_st: -0.08864454908287102, dphi_a_st: -0.0033289570572595088, dphi_a_sw: 0.04126309793227672, bias: -0.5423198083393335}
      swing_ankle: {phi_a_sw: -0.10787297725579315, dphi_a_sw: -0.09660048371445079, bias: 0.017858607979482768}
      hip_adduction: {phi_a_st: 0.31842616032925125, dphi_a_st: -0.0804508532645774, phi_roll: 0.09585883488613535, phi_yaw: -0.07482168438900724, phi_add: 0.23915488826075212, dphi_roll: 0.20323184992196386, dphi_yaw: 0.09491428513521485, dphi_add: -0.003685631402531552, bias: 0.19871570787549922}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8900306213388476, inter_leg: 0.9408121206109483, stance_knee: 0.9424664230275387, swing_knee: 0.8789290938406586, stance_ankle: 1.0763025607626195, swing_ankle: 0.9353100203929928, hip_adduction: 0.9250522671122416}
    pd_gains:
      upper_body: {kp: 36.91480077403824, kd: 1.137687637378667}
      inter_leg: {kp: 28.121919245872856, kd: 0.32065652900845937}
      stance_knee: {kp: 39.71910575083504, kd: 1.2254089880876595}
      swing_knee: {kp: 2.786606233282238, kd: 0.09152810412359799}
      stance_ankle: {kp: 34.3310679221835, kd: 0.35401647730205016}
      swing_ankle: {kp: 6.814137642000117, kd: 0.3187748661709138}
      hip_adduction: {kp: 15.37351602535063, kd: 1.0357134954847174}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15437637953707947, phi_a_st: -0.44080480273752676, dphi_b: -0.06223619162971492, dphi_k_st: 0.14608451251458507, dphi_k_sw: 0.02178691358314751, dphi_a_st: 0.05242237858120275, bias: -0.43041877262826606}
      inter_leg: {phi_t_st: 0.10239452667420666, phi_il: 0.17982954419832553, phi_k_st: 0.03959932543588976, phi_k_sw: -0.14641266357561064, phi_a_st: 0.18884565222006314, dphi_il: -0.3893418050966529, bias: 0.5488910021745836}
      stance_knee: {phi_k_st: -0.11246950842505275, dphi_k_st: 0.21771448068782404, bias: 0.12167908966060971}
      swing_knee: {phi_k_sw: 0.21331846749892777, dphi_k_sw: 0.13979160753800576, bias: -0.20618888722334244}
      stance_ankle: {phi_b: -0.09712763488481245, phi_k_st: -0.034513257557933726, phi_a_st: 0.1432782114233126, phi_a_sw: 0.08292443941373404, dphi_t_st: 0.05434350126727807, dphi_il: -0.07272283440211787, dphi_k_st: -0.02253283946839223, dphi_a_st: 0.016484720563758985, dphi_a_sw: 0.020304344907826375, bias: -0.5408408751301823}
      swing_ankle: {phi_a_sw: -0.10896984174618433, dphi_a_sw: -0.1321632121944577, bias: 0.030763585240700202}
      hip_adduction: {phi_a_st: 0.2976315182030157, dphi_a_st: -0.054908340632314374, phi_roll: 0.08474808167865842, phi_yaw: -0.07577144391807383, phi_add: 0.21284556488942066, dphi_roll: 0.20812859821140003, dphi_yaw: 0.04267475220405575, dphi_add: 0.006310322786861467, bias: 0.1827776845928186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8839763756738145, inter_leg: 0.9689893619013109, stance_knee: 0.9467652121642548, swing_knee: 0.8739796340876118, stance_ankle: 1.07372591425058, swing_ankle: 0.9350083379203612, hip_adduction: 0.9227141178696651}
    pd_gains:
      upper_body: {kp: 36.92574842131173, kd: 1.1370913789316548}
      inter_leg: {kp: 28.125344719557635, kd: 0.3155136403159323}
      stance_knee: {kp: 39.71664617466527, kd: 1.2372479015291888}
      swing_knee: {kp: 2.820572793600163, kd: 0.09517615706054419}
      stance_ankle: {kp: 34.38000232680993, kd: 0.3619093085407543}
      swing_ankle: {kp: 6.812926630565558, kd: 0.31442965981646837}
      hip_adduction: {kp: 15.373367160585504, kd: 1.0390102886263164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14694612976153815, phi_a_st: -0.4530426629978946, dphi_b: -0.06634804043704344, dphi_k_st: 0.1548187079676605, dphi_k_sw: -0.014548228363528122, dphi_a_st: 0.10158192435879475, bias: -0.4135477511871523}
      inter_leg: {phi_t_st: 0.09988730583046179, phi_il: 0.18002623892504924, phi_k_st: 0.034537961960055444, phi_k_sw: -0.1476895606303708, phi_a_st: 0.19407723455270356, dphi_il: -0.38045371134256223, bias: 0.5725370997649488}
      stance_knee: {phi_k_st: -0.09068339742826756, dphi_k_st: 0.22048545486797494, bias: 0.11844774830709963}
      swing_knee: {phi_k_sw: 0.1995871764441775, dphi_k_sw: 0.1356136529644979, bias: -0.25464845766160293}
      stance_ankle: {phi_b: -0.09273241964572947, phi_k_st: -0.017785775616711436, phi_a_st: 0.1374890432554036, phi_a_sw: 0.03669514922883274, dphi_t_st: 0.05845795279289602, dphi_il: -0.07204091792723817, dphi_k_st: -0.02056546286719427, dphi_a_st: -0.0029308124193110395, dphi_a_sw: 0.028503242491178832, bias: -0.5418766197522038}
      swing_ankle: {phi_a_sw: -0.08512652388129535, dphi_a_sw: -0.09712575636275518, bias: 0.03486156850247468}
      hip_adduction: {phi_a_st: 0.3117934384109511, dphi_a_st: -0.04572486580504278, phi_roll: 0.09582184492064752, phi_yaw: -0.07436934837168208, phi_add: 0.21962528453641403, dphi_roll: 0.20498348428377355, dphi_yaw: 0.09505226230708268, dphi_add: 0.0014503577877503795, bias: 0.18405959601287764}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8916792366479956, inter_leg: 0.9545536538636732, stance_knee: 0.9513241472243732, swing_knee: 0.8729589103232667, stance_ankle: 1.0556282956032703, swing_ankle: 0.9851739953339075, hip_adduction: 0.9311954492104624}
    pd_gains:
      upper_body: {kp: 36.915201832787005, kd: 1.2283088298650109}
      inter_leg: {kp: 28.13160587217613, kd: 0.34837343452898983}
      stance_knee: {kp: 39.65083975912197, kd: 1.2277291705699949}
      swing_knee: {kp: 2.811748064724543, kd: 0.07385458563852075}
      stance_ankle: {kp: 34.36089264748629, kd: 0.35624639936780716}
      swing_ankle: {kp: 6.812357344551733, kd: 0.2763794075943715}
      hip_adduction: {kp: 15.40828012832102, kd: 1.0127998939715186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12607680899847507, phi_a_st: -0.4579022113926572, dphi_b: -0.056954862217129976, dphi_k_st: 0.15992909176464037, dphi_k_sw: 0.02027478691992369, dphi_a_st: 0.04528671939017282, bias: -0.43223968104009286}
      inter_leg: {phi_t_st: 0.09408658457174783, phi_il: 0.1420838781840301, phi_k_st: 0.03924009906114498, phi_k_sw: -0.13961002373491382, phi_a_st: 0.22408960122863916, dphi_il: -0.34036446633650086, bias: 0.5671893964504431}
      stance_knee: {phi_k_st: -0.09594896026358163, dphi_k_st: 0.22213214691282157, bias: 0.0887212983060114}
      swing_knee: {phi_k_sw: 0.22201636556729815, dphi_k_sw: 0.10321822915937437, bias: -0.24503398503604884}
      stance_ankle: {phi_b: -0.05626251303556849, phi_k_st: -0.0044312996237731005, phi_a_st: 0.12083079123351866, phi_a_sw: 0.07682146028685291, dphi_t_st: 0.08229637036603629, dphi_il: -0.027385909215371505, dphi_k_st: -0.03792544977714322, dphi_a_st: -0.015373453330244797, dphi_a_sw: 0.034152183079846264, bias: -0.5529864630424788}
      swing_ankle: {phi_a_sw: -0.11033709534776044, dphi_a_sw: -0.09414635731575506, bias: 0.03932772097933001}
      hip_adduction: {phi_a_st: 0.33033926280581444, dphi_a_st: -0.013297769023162424, phi_roll: 0.09315429817745371, phi_yaw: -0.06994458774791273, phi_add: 0.21687264398943065, dphi_roll: 0.19839835942673803, dphi_yaw: 0.09582943857743723, dphi_add: 0.0030672699104574257, bias: 0.23494341943762792}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8935382023917116, inter_leg: 0.9732077615728509, stance_knee: 0.9454599217979118, swing_knee: 0.8744188439260275, stance_ankle: 1.046222357400797, swing_ankle: 1.0056125447062043, hip_adduction: 0.938732380632795}
    pd_gains:
      upper_body: {kp: 36.92081926841783, kd: 1.126535218832616}
      inter_leg: {kp: 28.121968490226894, kd: 0.31904306766865925}
      stance_knee: {kp: 39.689837668587636, kd: 1.2356323512018488}
      swing_knee: {kp: 2.8070711061994276, kd: 0.07888270289641164}
      stance_ankle: {kp: 34.34916482693355, kd: 0.3458538092221606}
      swing_ankle: {kp: 6.81265765508818, kd: 0.3100566305986407}
      hip_adduction: {kp: 15.373070465587807, kd: 1.052239982610107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15295870267447323, phi_a_st: -0.45722040272145426, dphi_b: -0.031371073358755296, dphi_k_st: 0.1551648675791491, dphi_k_sw: -0.02098641084083103, dphi_a_st: 0.05511343311195993, bias: -0.41532201332624885}
      inter_leg: {phi_t_st: 0.11260061745502828, phi_il: 0.16435578395828543, phi_k_st: 0.04943156247285613, phi_k_sw: -0.15329527669164028, phi_a_st: 0.1889311885254245, dphi_il: -0.37023251698912585, bias: 0.5606682362374886}
      stance_knee: {phi_k_st: -0.10523949821307589, dphi_k_st: 0.21834012093618588, bias: 0.07630543819280951}
      swing_knee: {phi_k_sw: 0.21278982329645307, dphi_k_sw: 0.12552039266751958, bias: -0.24947422350578255}
      stance_ankle: {phi_b: -0.09629052676772472, phi_k_st: -0.010727552378650198, phi_a_st: 0.17082073108192278, phi_a_sw: 0.06524475057739473, dphi_t_st: 0.0735154234468471, dphi_il: -0.056721624013291165, dphi_k_st: -0.026206258212009274, dphi_a_st: -0.0027498886222126827, dphi_a_sw: 0.033870921910747545, bias: -0.5522805121624174}
      swing_ankle: {phi_a_sw: -0.09566402001339458, dphi_a_sw: -0.10391665745823776, bias: 0.03691187532503218}
      hip_adduction: {phi_a_st: 0.2911337543007591, dphi_a_st: -0.06613760121868092, phi_roll: 0.08024234846965433, phi_yaw: -0.07177255031880389, phi_add: 0.24384160915124933, dphi_roll: 0.18553131047515897, dphi_yaw: 0.07791589782829246, dphi_add: 0.0034154748811177126, bias: 0.19321319753762362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8862765702373512, inter_leg: 0.9137062297248538, stance_knee: 0.9524755152796401, swing_knee: 0.8760312272850231, stance_ankle: 1.0445975566851575, swing_ankle: 1.0073273240726606, hip_adduction: 0.9416319533127316}
    pd_gains:
      upper_body: {kp: 36.93256018752322, kd: 1.1415689820982067}
      inter_leg: {kp: 28.12392345347397, kd: 0.3164467592246339}
      stance_knee: {kp: 39.690387004428466, kd: 1.2309714344810188}
      swing_knee: {kp: 2.7999894282449964, kd: 0.08363398963701148}
      stance_ankle: {kp: 34.36325022900543, kd: 0.3543146349334243}
      swing_ankle: {kp: 6.817528418975472, kd: 0.3104357019826054}
      hip_adduction: {kp: 15.401626524510421, kd: 1.0106059286561966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15518720403663616, phi_a_st: -0.4786820204991226, dphi_b: -0.04329421180539748, dphi_k_st: 0.17405331963258655, dphi_k_sw: 0.002271103864709824, dphi_a_st: 0.07653463875084017, bias: -0.42345840385123784}
      inter_leg: {phi_t_st: 0.0946115262101063, phi_il: 0.16767851925685737, phi_k_st: 0.051406562781807955, phi_k_sw: -0.11720670910762138, phi_a_st: 0.22016552572731357, dphi_il: -0.36687053529512115, bias: 0.565453147378828}
      stance_knee: {phi_k_st: -0.09341177363824059, dphi_k_st: 0.21149445681827014, bias: 0.069728217289774}
      swing_knee: {phi_k_sw: 0.21806334229914678, dphi_k_sw: 0.12706730612333506, bias: -0.2470741627654572}
      stance_ankle: {phi_b: -0.09297799869215262, phi_k_st: -0.023507040784214853, phi_a_st: 0.1386651881801293, phi_a_sw: 0.07330462428785878, dphi_t_st: 0.02650249102113898, dphi_il: -0.08378387026437885, dphi_k_st: -0.0916420320875323, dphi_a_st: -0.035340980482577174, dphi_a_sw: 0.03854259856093562, bias: -0.5558971869075635}
      swing_ankle: {phi_a_sw: -0.10289996731518625, dphi_a_sw: -0.13649128019122192, bias: 0.054008801075957215}
      hip_adduction: {phi_a_st: 0.3007589356635819, dphi_a_st: -0.06547547945994747, phi_roll: 0.10483221683021333, phi_yaw: -0.05733416317366639, phi_add: 0.23196741071077612, dphi_roll: 0.21524431575262026, dphi_yaw: 0.07457288781733296, dphi_add: 0.0005795095226298619, bias: 0.20088919152245494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8936771468943084, inter_leg: 0.9389639957195544, stance_knee: 0.9634282842466753, swing_knee: 0.8816523256389927, stance_ankle: 1.0428818685116148, swing_ankle: 1.005433769844574, hip_adduction: 0.9245753872620293}
    pd_gains:
      upper_body: {kp: 36.94426277927428, kd: 1.1377584708882538}
      inter_leg: {kp: 28.126174160211697, kd: 0.3202496277664473}
      stance_knee: {kp: 39.64488530950873, kd: 1.255257690151492}
      swing_knee: {kp: 2.7969984372241927, kd: 0.07591188372097567}
      stance_ankle: {kp: 34.40219291284747, kd: 0.3499395155410816}
      swing_ankle: {kp: 6.778219472425013, kd: 0.3142021184873102}
      hip_adduction: {kp: 15.384869305493314, kd: 1.05266287393958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16421445373979582, phi_a_st: -0.45548277312462754, dphi_b: -0.038126846224073224, dphi_k_st: 0.14949603342779386, dphi_k_sw: -0.022811426316559823, dphi_a_st: 0.05238028827106125, bias: -0.418786130972942}
      inter_leg: {phi_t_st: 0.10469067615754306, phi_il: 0.16637604700418496, phi_k_st: 0.05776155149071957, phi_k_sw: -0.1567699790531154, phi_a_st: 0.21160576949560336, dphi_il: -0.36739573213114707, bias: 0.56872936098019}
      stance_knee: {phi_k_st: -0.1012854186002671, dphi_k_st: 0.21949416650176734, bias: 0.08523389380350917}
      swing_knee: {phi_k_sw: 0.20312406964501176, dphi_k_sw: 0.13202143989752715, bias: -0.24571159209976248}
      stance_ankle: {phi_b: -0.09732430676471553, phi_k_st: -0.04647260704605559, phi_a_st: 0.13686517446039637, phi_a_sw: 0.08085413884731027, dphi_t_st: 0.07140354797635927, dphi_il: -0.05687071567288954, dphi_k_st: -0.07961326360022904, dphi_a_st: -0.009291271245715755, dphi_a_sw: 0.03736044251580969, bias: -0.5290057754014967}
      swing_ankle: {phi_a_sw: -0.11848194632471754, dphi_a_sw: -0.10059214692042696, bias: 0.03763625878063061}
      hip_adduction: {phi_a_st: 0.30105273178332376, dphi_a_st: -0.06022315251577685, phi_roll: 0.08242056264060574, phi_yaw: -0.06831653614501433, phi_add: 0.23149748674599552, dphi_roll: 0.18857086282165306, dphi_yaw: 0.07414281914616015, dphi_add: 0.00809889235994616, bias: 0.21880663449691878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168504236834296, inter_leg: 0.9021131035380383, stance_knee: 0.9707736358986584, swing_knee: 0.8788990187868722, stance_ankle: 1.0729577160083468, swing_ankle: 0.9951305881537535, hip_adduction: 0.9285119967515534}
    pd_gains:
      upper_body: {kp: 36.92127372712879, kd: 1.116052307730365}
      inter_leg: {kp: 28.11716285764225, kd: 0.3018734121457254}
      stance_knee: {kp: 39.653255695159515, kd: 1.3001758618027401}
      swing_knee: {kp: 2.8072095793052863, kd: 0.07963926077373146}
      stance_ankle: {kp: 34.366363242270694, kd: 0.3773456338111644}
      swing_ankle: {kp: 6.812470790640444, kd: 0.30750361856309893}
      hip_adduction: {kp: 15.362711986620623, kd: 1.044406645633843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.134426867556459, phi_a_st: -0.4432407918108672, dphi_b: -0.0359176963966986, dphi_k_st: 0.17607107801344038, dphi_k_sw: 0.01755339799078652, dphi_a_st: 0.10093346716483947, bias: -0.41773370397243964}
      inter_leg: {phi_t_st: 0.09225090799960112, phi_il: 0.17360192071073552, phi_k_st: 0.046224605615282646, phi_k_sw: -0.1427842104477588, phi_a_st: 0.20152707394809785, dphi_il: -0.3572033289821704, bias: 0.549066519118642}
      stance_knee: {phi_k_st: -0.10167289416838199, dphi_k_st: 0.21300858770985281, bias: 0.08967929944588048}
      swing_knee: {phi_k_sw: 0.20591397357179184, dphi_k_sw: 0.13058985753891272, bias: -0.20545697402187085}
      stance_ankle: {phi_b: -0.08993701678618736, phi_k_st: -0.00910654880355449, phi_a_st: 0.1458755592256442, phi_a_sw: 0.035415522249416624, dphi_t_st: 0.04822889879854686, dphi_il: -0.07965897587420606, dphi_k_st: -0.10806152304388343, dphi_a_st: 0.028542230758144074, dphi_a_sw: 0.02787618846951603, bias: -0.5335153984673067}
      swing_ankle: {phi_a_sw: -0.11346776718619522, dphi_a_sw: -0.12464340573540807, bias: 0.013258883694992304}
      hip_adduction: {phi_a_st: 0.2945013800355921, dphi_a_st: -0.05943000908800781, phi_roll: 0.0912564861735307, phi_yaw: -0.06739037492977266, phi_add: 0.23923082787994962, dphi_roll: 0.21127849652729883, dphi_yaw: 0.03290350227593437, dphi_add: -0.005988800811246143, bias: 0.210131477020968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8839763756738145, inter_leg: 0.9689893619013109, stance_knee: 0.972683440408155, swing_knee: 0.8881471500604554, stance_ankle: 1.0627521927352062, swing_ankle: 0.9596577054556609, hip_adduction: 0.9255314318282731}
    pd_gains:
      upper_body: {kp: 36.956384445139754, kd: 1.14048382213422}
      inter_leg: {kp: 28.125344719557635, kd: 0.3209920195851666}
      stance_knee: {kp: 39.66540619226514, kd: 1.2372479015291888}
      swing_knee: {kp: 2.820572793600163, kd: 0.0840054828782862}
      stance_ankle: {kp: 34.38583716286128, kd: 0.3617600578953431}
      swing_ankle: {kp: 6.803580712965708, kd: 0.30248343472889405}
      hip_adduction: {kp: 15.367994175059042, kd: 1.0280650561778257}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15489816433473416, phi_a_st: -0.4578520348373627, dphi_b: -0.06025380547929062, dphi_k_st: 0.14667282898653758, dphi_k_sw: -0.014548228363528122, dphi_a_st: 0.10158192435879475, bias: -0.41693213897532727}
      inter_leg: {phi_t_st: 0.09460382565626074, phi_il: 0.1748615678657595, phi_k_st: 0.035308316083917, phi_k_sw: -0.1476895606303708, phi_a_st: 0.21070856529906845, dphi_il: -0.3574822386194143, bias: 0.5615114946221536}
      stance_knee: {phi_k_st: -0.09068339742826756, dphi_k_st: 0.2595619628226647, bias: 0.07476576099449633}
      swing_knee: {phi_k_sw: 0.20558766021659586, dphi_k_sw: 0.13453158226937223, bias: -0.25464845766160293}
      stance_ankle: {phi_b: -0.09287210979812482, phi_k_st: -0.017785775616711436, phi_a_st: 0.1610424681362312, phi_a_sw: 0.0788807822844841, dphi_t_st: 0.053929239568562264, dphi_il: -0.07204091792723817, dphi_k_st: -0.07516269259960401, dphi_a_st: 0.011617655598462735, dphi_a_sw: 0.03235483047836424, bias: -0.5480711904948194}
      swing_ankle: {phi_a_sw: -0.08512652388129535, dphi_a_sw: -0.11407369778016534, bias: 0.013649628406668475}
      hip_adduction: {phi_a_st: 0.3117934384109511, dphi_a_st: -0.061721676442347995, phi_roll: 0.08914365231582372, phi_yaw: -0.0762485089846019, phi_add: 0.23342748395108165, dphi_roll: 0.21648953768930487, dphi_yaw: 0.1097073432120942, dphi_add: -0.009461770550203146, bias: 0.17680172599193544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241269761561312, inter_leg: 0.9224896933031207, stance_knee: 0.9618495268630075, swing_knee: 0.8686002578132913, stance_ankle: 1.0556787918604438, swing_ankle: 1.0200365131922178, hip_adduction: 0.9369905931926257}
    pd_gains:
      upper_body: {kp: 36.94568524044254, kd: 1.2301205889613431}
      inter_leg: {kp: 28.134406703931138, kd: 0.3356980911023843}
      stance_knee: {kp: 39.660255514227494, kd: 1.2278603939606445}
      swing_knee: {kp: 2.8097902183616608, kd: 0.06568958125848412}
      stance_ankle: {kp: 34.364365611075876, kd: 0.368473575702339}
      swing_ankle: {kp: 6.766134262969782, kd: 0.28705032888385146}
      hip_adduction: {kp: 15.40515736757343, kd: 1.0106198754563191}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15379132176669905, phi_a_st: -0.43770480162984043, dphi_b: -0.05159419610345485, dphi_k_st: 0.15619176907894644, dphi_k_sw: 0.002966297228957152, dphi_a_st: 0.04104365913743963, bias: -0.3908637123085775}
      inter_leg: {phi_t_st: 0.13340870049515705, phi_il: 0.1797160233520546, phi_k_st: 0.05358068421743169, phi_k_sw: -0.14911943838192146, phi_a_st: 0.21746631297689545, dphi_il: -0.34344744193032123, bias: 0.5395373684195583}
      stance_knee: {phi_k_st: -0.10777450995700527, dphi_k_st: 0.23174721323616027, bias: 0.07571011814590982}
      swing_knee: {phi_k_sw: 0.2203371674659534, dphi_k_sw: 0.12496798665931974, bias: -0.24522690558484575}
      stance_ankle: {phi_b: -0.05926538772137418, phi_k_st: -0.029257266760568702, phi_a_st: 0.13893314660743913, phi_a_sw: 0.045821805190946564, dphi_t_st: 0.036261118144783014, dphi_il: -0.032616224925992934, dphi_k_st: -0.03954193815967528, dphi_a_st: -0.016068196387889772, dphi_a_sw: 0.031464216555357125, bias: -0.5367884013236482}
      swing_ankle: {phi_a_sw: -0.10596011000406384, dphi_a_sw: -0.1236667804789683, bias: 0.03529300065427439}
      hip_adduction: {phi_a_st: 0.3132272139164435, dphi_a_st: -0.01820854117226014, phi_roll: 0.09163651005874283, phi_yaw: -0.07089250474144665, phi_add: 0.24402792894373868, dphi_roll: 0.22540335433556213, dphi_yaw: 0.01936390645750593, dphi_add: 0.0276877771516617, bias: 0.22471084966147267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8870758330536289, inter_leg: 0.9255726420197755, stance_knee: 0.9626289229490175, swing_knee: 0.8956632454933688, stance_ankle: 1.0574773810478524, swing_ankle: 0.9810560340319217, hip_adduction: 0.9257097786918193}
    pd_gains:
      upper_body: {kp: 36.95118640264971, kd: 1.1354821702958138}
      inter_leg: {kp: 28.136530282791004, kd: 0.29634289057171836}
      stance_knee: {kp: 39.648696202458005, kd: 1.2226683387532458}
      swing_knee: {kp: 2.8171219577161493, kd: 0.08611375405824295}
      stance_ankle: {kp: 34.35962148058832, kd: 0.3623465209010261}
      swing_ankle: {kp: 6.763113357752933, kd: 0.2998468291200183}
      hip_adduction: {kp: 15.407440399706525, kd: 1.030193334581562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15217269937847966, phi_a_st: -0.4548936845632402, dphi_b: -0.051331007832999015, dphi_k_st: 0.15356369301413264, dphi_k_sw: -0.014908590427457352, dphi_a_st: 0.07180092291496931, bias: -0.41541305542688006}
      inter_leg: {phi_t_st: 0.10267642510532057, phi_il: 0.18306467293956877, phi_k_st: 0.04074015796518743, phi_k_sw: -0.14445785225439797, phi_a_st: 0.21638589597019578, dphi_il: -0.341844277022993, bias: 0.5765520920121391}
      stance_knee: {phi_k_st: -0.11744154878316922, dphi_k_st: 0.2210812699314456, bias: 0.09545253948876842}
      swing_knee: {phi_k_sw: 0.21874935852947291, dphi_k_sw: 0.1138370924804277, bias: -0.2484747543875976}
      stance_ankle: {phi_b: -0.057386077051634544, phi_k_st: -0.0055892427221586796, phi_a_st: 0.14949829866455522, phi_a_sw: 0.03438943463689453, dphi_t_st: 0.08689611505966226, dphi_il: -0.07795594059312709, dphi_k_st: -0.08196767233354621, dphi_a_st: 0.002870530735938503, dphi_a_sw: 0.03409266823502077, bias: -0.5480417245581554}
      swing_ankle: {phi_a_sw: -0.08759923752461693, dphi_a_sw: -0.10257716058674668, bias: 0.027222587523738375}
      hip_adduction: {phi_a_st: 0.3187896772862408, dphi_a_st: -0.016316150951733464, phi_roll: 0.06510371094294787, phi_yaw: -0.06871570735708482, phi_add: 0.21036573198322936, dphi_roll: 0.19912358457427573, dphi_yaw: 0.04472428276365025, dphi_add: 0.0017598630214758198, bias: 0.22861879810276198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9002323055877675, inter_leg: 0.9224077027157893, stance_knee: 0.9493941131561, swing_knee: 0.8933645281244326, stance_ankle: 1.070034380138521, swing_ankle: 0.9890368113661464, hip_adduction: 0.9164202748020189}
    pd_gains:
      upper_body: {kp: 36.92727540245989, kd: 1.2335919030827605}
      inter_leg: {kp: 28.1363046734508, kd: 0.290429764885673}
      stance_knee: {kp: 39.710833675789516, kd: 1.22640039569083}
      swing_knee: {kp: 2.8071681240595896, kd: 0.05890163531365278}
      stance_ankle: {kp: 34.3586624569471, kd: 0.36161983756427707}
      swing_ankle: {kp: 6.8128522859859775, kd: 0.31648520706808264}
      hip_adduction: {kp: 15.367830876607828, kd: 1.0183581705344236}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13317574663453627, phi_a_st: -0.45351850715709136, dphi_b: -0.05246972712289372, dphi_k_st: 0.14346690062805564, dphi_k_sw: 0.016782233683386286, dphi_a_st: 0.08676114758346926, bias: -0.4117906817223834}
      inter_leg: {phi_t_st: 0.09238384696166797, phi_il: 0.16660403829232875, phi_k_st: 0.030264405016910138, phi_k_sw: -0.14602251362324628, phi_a_st: 0.19935108288971387, dphi_il: -0.3696995387961038, bias: 0.546408692381827}
      stance_knee: {phi_k_st: -0.11759395153255112, dphi_k_st: 0.21239566496969448, bias: 0.0897864362578043}
      swing_knee: {phi_k_sw: 0.21863171109368748, dphi_k_sw: 0.1391942529619304, bias: -0.2443934585206031}
      stance_ankle: {phi_b: -0.05987992869052512, phi_k_st: 0.005481690167536392, phi_a_st: 0.1368263121489284, phi_a_sw: 0.10934478921280649, dphi_t_st: 0.08354223004841481, dphi_il: -0.03081977176299057, dphi_k_st: -0.03618411871313619, dphi_a_st: -0.019119357498857827, dphi_a_sw: 0.022307683525010735, bias: -0.5199157542605299}
      swing_ankle: {phi_a_sw: -0.10924313685886616, dphi_a_sw: -0.1349124956113298, bias: 0.03875515959662122}
      hip_adduction: {phi_a_st: 0.3091570687744208, dphi_a_st: -0.016249133323855827, phi_roll: 0.09677288975428672, phi_yaw: -0.06447042940757998, phi_add: 0.23143241248808605, dphi_roll: 0.20534006982848516, dphi_yaw: 0.06119323947466783, dphi_add: 0.02718826325841662, bias: 0.20280422301154086}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089333088279342, inter_leg: 0.9689893619013109, stance_knee: 0.972683440408155, swing_knee: 0.8870246917883713, stance_ankle: 1.0974620354142606, swing_ankle: 0.9810560340319217, hip_adduction: 0.9255314318282731}
    pd_gains:
      upper_body: {kp: 36.956384445139754, kd: 1.2329798650716528}
      inter_leg: {kp: 28.125344719557635, kd: 0.29634289057171836}
      stance_knee: {kp: 39.648696202458005, kd: 1.2372479015291888}
      swing_knee: {kp: 2.8088270577203813, kd: 0.09517615706054419}
      stance_ankle: {kp: 34.35962148058832, kd: 0.35826158306071954}
      swing_ankle: {kp: 6.803580712965708, kd: 0.2900082886692648}
      hip_adduction: {kp: 15.407440399706525, kd: 1.009625593394977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1275903102318699, phi_a_st: -0.4548936845632402, dphi_b: -0.03200641683392289, dphi_k_st: 0.16761336764203946, dphi_k_sw: 0.005714894502598578, dphi_a_st: 0.10158192435879475, bias: -0.4135477511871523}
      inter_leg: {phi_t_st: 0.09988730583046179, phi_il: 0.18306467293956877, phi_k_st: 0.053867423394202085, phi_k_sw: -0.1476895606303708, phi_a_st: 0.21759444985841636, dphi_il: -0.341844277022993, bias: 0.5494646764393329}
      stance_knee: {phi_k_st: -0.09068339742826756, dphi_k_st: 0.2595619628226647, bias: 0.09545253948876842}
      swing_knee: {phi_k_sw: 0.1995871764441775, dphi_k_sw: 0.13798159041357747, bias: -0.2484747543875976}
      stance_ankle: {phi_b: -0.057386077051634544, phi_k_st: -0.017785775616711436, phi_a_st: 0.1406024031177605, phi_a_sw: 0.033753055341618064, dphi_t_st: 0.053929239568562264, dphi_il: -0.07204091792723817, dphi_k_st: -0.043157430303139004, dphi_a_st: -0.009068306857035212, dphi_a_sw: 0.030626453893126626, bias: -0.5480711904948194}
      swing_ankle: {phi_a_sw: -0.08512652388129535, dphi_a_sw: -0.09749295259439943, bias: 0.026619630955483982}
      hip_adduction: {phi_a_st: 0.3117934384109511, dphi_a_st: -0.016316150951733464, phi_roll: 0.09582184492064752, phi_yaw: -0.07436934837168208, phi_add: 0.23128759827772902, dphi_roll: 0.19912358457427573, dphi_yaw: 0.057002634463072376, dphi_add: 0.0014503577877503795, bias: 0.22861879810276198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8940672811525486, inter_leg: 0.9718136740656057, stance_knee: 0.9505903927453068, swing_knee: 0.8841851178502415, stance_ankle: 1.0733321031372727, swing_ankle: 0.9471233000845221, hip_adduction: 0.9414256964762492}
    pd_gains:
      upper_body: {kp: 36.92901679104524, kd: 1.1384499447078031}
      inter_leg: {kp: 28.122222548560234, kd: 0.3438012266811586}
      stance_knee: {kp: 39.69432117721402, kd: 1.2387847415732574}
      swing_knee: {kp: 2.8195054613022776, kd: 0.08067560935801388}
      stance_ankle: {kp: 34.35800809758304, kd: 0.3934351683413964}
      swing_ankle: {kp: 6.812469578675281, kd: 0.30069826423379087}
      hip_adduction: {kp: 15.381294545621266, kd: 1.0582444638651882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14477256225636354, phi_a_st: -0.4519253062853399, dphi_b: -0.05009907301942918, dphi_k_st: 0.15293148330248005, dphi_k_sw: 0.0005485594845778801, dphi_a_st: 0.10069165109117274, bias: -0.42373749265964084}
      inter_leg: {phi_t_st: 0.09591876211366845, phi_il: 0.17245643503383457, phi_k_st: 0.044617278449203955, phi_k_sw: -0.1363943208322509, phi_a_st: 0.2139903656839478, dphi_il: -0.3673427912734023, bias: 0.56846618941333}
      stance_knee: {phi_k_st: -0.0991125811651638, dphi_k_st: 0.21633709770150597, bias: 0.0709979892826561}
      swing_knee: {phi_k_sw: 0.20036126040178068, dphi_k_sw: 0.11782985476516028, bias: -0.2543293578540107}
      stance_ankle: {phi_b: -0.061995760691089, phi_k_st: -0.01569100263624358, phi_a_st: 0.16375688984963035, phi_a_sw: 0.03735777911988514, dphi_t_st: 0.06274881118902878, dphi_il: -0.059305883056287076, dphi_k_st: -0.03084166088173564, dphi_a_st: -0.008133844067317333, dphi_a_sw: 0.046071895432757026, bias: -0.5517907238130085}
      swing_ankle: {phi_a_sw: -0.09061561182113576, dphi_a_sw: -0.12683781315615286, bias: 0.03246590514962792}
      hip_adduction: {phi_a_st: 0.29671660998121085, dphi_a_st: -0.055787768848158524, phi_roll: 0.09992590962130662, phi_yaw: -0.08253140152043416, phi_add: 0.23841528070437606, dphi_roll: 0.20943619806774297, dphi_yaw: 0.10025107394202765, dphi_add: 0.00496614065780715, bias: 0.1953591118313396}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8844035291762007, inter_leg: 0.9410055019408055, stance_knee: 0.9374882065625744, swing_knee: 0.8747215763070793, stance_ankle: 1.070221631426921, swing_ankle: 0.9899237110955114, hip_adduction: 0.9183300038792035}
    pd_gains:
      upper_body: {kp: 36.952484463275155, kd: 1.2295571322056127}
      inter_leg: {kp: 28.111238979596692, kd: 0.32616473634822446}
      stance_knee: {kp: 39.661166851081184, kd: 1.2352555492560238}
      swing_knee: {kp: 2.7991136017843217, kd: 0.08654723149999159}
      stance_ankle: {kp: 34.360575125229865, kd: 0.3624979988476645}
      swing_ankle: {kp: 6.831680072666063, kd: 0.3097019185932719}
      hip_adduction: {kp: 15.416408492518455, kd: 1.0179645692609365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13326791546082542, phi_a_st: -0.45987790069406065, dphi_b: -0.05868994682195511, dphi_k_st: 0.15122135274788018, dphi_k_sw: 0.0027505204805183224, dphi_a_st: 0.06131808464422425, bias: -0.4242941240696999}
      inter_leg: {phi_t_st: 0.08839729265348588, phi_il: 0.18802600340591108, phi_k_st: 0.06150471048071369, phi_k_sw: -0.14750161681940457, phi_a_st: 0.2157191836893465, dphi_il: -0.37410339026981737, bias: 0.5481881410740135}
      stance_knee: {phi_k_st: -0.12356455420205392, dphi_k_st: 0.22910486929873375, bias: 0.09039395477183931}
      swing_knee: {phi_k_sw: 0.20819852179937548, dphi_k_sw: 0.13704818569459193, bias: -0.24828096546474862}
      stance_ankle: {phi_b: -0.07499053415744085, phi_k_st: -0.00015626804020738017, phi_a_st: 0.1518866715919854, phi_a_sw: 0.08103117176827063, dphi_t_st: 0.08689982900263524, dphi_il: -0.07507376343364422, dphi_k_st: -0.08070847489078072, dphi_a_st: 0.00716772648014171, dphi_a_sw: 0.027582375511506867, bias: -0.5446315100170056}
      swing_ankle: {phi_a_sw: -0.1035059906548433, dphi_a_sw: -0.10690706985645883, bias: 0.03496640618097509}
      hip_adduction: {phi_a_st: 0.3075050897272801, dphi_a_st: -0.01554897164420529, phi_roll: 0.09526168832321825, phi_yaw: -0.07161678081504633, phi_add: 0.23370770654591086, dphi_roll: 0.21352754518563158, dphi_yaw: 0.1049562342443615, dphi_add: -0.008485880352882596, bias: 0.22331566428802127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8894927886560666, inter_leg: 0.9340887276875462, stance_knee: 0.9692300103446614, swing_knee: 0.8783787905212445, stance_ankle: 1.043680622038652, swing_ankle: 0.9770138716116057, hip_adduction: 0.9306975948703713}
    pd_gains:
      upper_body: {kp: 36.92161686255959, kd: 1.1379874649775312}
      inter_leg: {kp: 28.124890703851708, kd: 0.3054706667961023}
      stance_knee: {kp: 39.66336463693168, kd: 1.2530096251165754}
      swing_knee: {kp: 2.8244132703422755, kd: 0.07669866718952548}
      stance_ankle: {kp: 34.37015384945539, kd: 0.3370963549533574}
      swing_ankle: {kp: 6.822712771405712, kd: 0.2589341377127162}
      hip_adduction: {kp: 15.385841652654248, kd: 1.066005439796081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12576729810435322, phi_a_st: -0.4378388356090133, dphi_b: -0.03350992472224563, dphi_k_st: 0.15090957516892434, dphi_k_sw: 0.01568707605917743, dphi_a_st: 0.04663671901124278, bias: -0.4084745810812067}
      inter_leg: {phi_t_st: 0.14313592085894808, phi_il: 0.1758816033024902, phi_k_st: 0.04444056928289975, phi_k_sw: -0.13525875768891096, phi_a_st: 0.21204777052852755, dphi_il: -0.3536786630749068, bias: 0.5615922959501052}
      stance_knee: {phi_k_st: -0.09493791529993102, dphi_k_st: 0.21356761657226458, bias: 0.09343235297277755}
      swing_knee: {phi_k_sw: 0.2204664540367112, dphi_k_sw: 0.12044512990017162, bias: -0.23299175151241946}
      stance_ankle: {phi_b: -0.093884437812907, phi_k_st: -0.03162936190979943, phi_a_st: 0.1709302617465927, phi_a_sw: 0.07751591883901501, dphi_t_st: 0.048663388063924236, dphi_il: -0.07435106134535997, dphi_k_st: -0.10969351754705299, dphi_a_st: -0.009733586217606345, dphi_a_sw: 0.03362436899727364, bias: -0.5463296090891435}
      swing_ankle: {phi_a_sw: -0.10625548961536958, dphi_a_sw: -0.10540389359254498, bias: 0.03331824173381163}
      hip_adduction: {phi_a_st: 0.287067908264334, dphi_a_st: -0.017696527553245665, phi_roll: 0.06976638142828748, phi_yaw: -0.07840992825449919, phi_add: 0.24302629011461988, dphi_roll: 0.2015645419007647, dphi_yaw: 0.0508239368701702, dphi_add: 0.006435823133568444, bias: 0.21970305780552896}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9252675954067339, inter_leg: 0.9790030618097293, stance_knee: 0.9433949045522969, swing_knee: 0.874739934597456, stance_ankle: 1.067333161384093, swing_ankle: 0.9815022578787093, hip_adduction: 0.9154282188412746}
    pd_gains:
      upper_body: {kp: 36.92461684613297, kd: 1.1277095627187146}
      inter_leg: {kp: 28.123213814043233, kd: 0.32477974657273967}
      stance_knee: {kp: 39.657664695085515, kd: 1.22684879251632}
      swing_knee: {kp: 2.79126532001984, kd: 0.07735848359471528}
      stance_ankle: {kp: 34.34022422465263, kd: 0.35984778943034335}
      swing_ankle: {kp: 6.810587837029598, kd: 0.31235390557156273}
      hip_adduction: {kp: 15.375192908368927, kd: 1.0407952251709371}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14240421503670098, phi_a_st: -0.44260312947652225, dphi_b: -0.05207754387819646, dphi_k_st: 0.15377509331726874, dphi_k_sw: 0.014483472916801774, dphi_a_st: 0.09837934782313076, bias: -0.423048206315007}
      inter_leg: {phi_t_st: 0.09380006499317198, phi_il: 0.18268431048062914, phi_k_st: 0.04182101099715458, phi_k_sw: -0.1601087964629626, phi_a_st: 0.22393735417125024, dphi_il: -0.36091041002641644, bias: 0.5650386000831021}
      stance_knee: {phi_k_st: -0.10474005212551989, dphi_k_st: 0.20931552033767672, bias: 0.06585488898749256}
      swing_knee: {phi_k_sw: 0.21835335869556158, dphi_k_sw: 0.13301613778359161, bias: -0.2586727617767917}
      stance_ankle: {phi_b: -0.09074943942788298, phi_k_st: -0.04057580070438469, phi_a_st: 0.13909585406763098, phi_a_sw: 0.03949482075978151, dphi_t_st: 0.07034736789315256, dphi_il: -0.0347747243571713, dphi_k_st: -0.019640789050946735, dphi_a_st: 0.018590757946189373, dphi_a_sw: 0.03225156688991663, bias: -0.5435654850702519}
      swing_ankle: {phi_a_sw: -0.10918188529515836, dphi_a_sw: -0.12832243723884926, bias: 0.007154828463569505}
      hip_adduction: {phi_a_st: 0.29995327329316795, dphi_a_st: -0.06301930344896917, phi_roll: 0.07326431170490551, phi_yaw: -0.10036577951744033, phi_add: 0.22442929836618195, dphi_roll: 0.20119793373192457, dphi_yaw: 0.041449002563957026, dphi_add: -0.009291558248840176, bias: 0.18513745420049638}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8854894912351216, inter_leg: 0.9274288753247687, stance_knee: 0.9616782847706654, swing_knee: 0.8849304728676978, stance_ankle: 1.0630227500894207, swing_ankle: 0.9756308899719662, hip_adduction: 0.9202173150051567}
    pd_gains:
      upper_body: {kp: 36.96322925091172, kd: 1.1380415637218244}
      inter_leg: {kp: 28.12692018738952, kd: 0.3293339851608859}
      stance_knee: {kp: 39.67401405887644, kd: 1.2568450903810402}
      swing_knee: {kp: 2.818830807001959, kd: 0.07848474820257513}
      stance_ankle: {kp: 34.357995619170126, kd: 0.3559295190207672}
      swing_ankle: {kp: 6.811581264480645, kd: 0.2820270396421313}
      hip_adduction: {kp: 15.38799489535312, kd: 1.0250549788087768}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1540293690782216, phi_a_st: -0.4596130472867003, dphi_b: -0.028698855706932893, dphi_k_st: 0.1663846695264789, dphi_k_sw: -0.0058264924739687965, dphi_a_st: 0.09255981062584148, bias: -0.41608865058112293}
      inter_leg: {phi_t_st: 0.12333560422586144, phi_il: 0.1679912804834729, phi_k_st: 0.06947382370312871, phi_k_sw: -0.12493605925024623, phi_a_st: 0.23211844171035032, dphi_il: -0.36188014661947404, bias: 0.5806955525397275}
      stance_knee: {phi_k_st: -0.09913014703611875, dphi_k_st: 0.2506250584309677, bias: 0.06920816354664991}
      swing_knee: {phi_k_sw: 0.20843950597288893, dphi_k_sw: 0.12393362988995997, bias: -0.24953523220964857}
      stance_ankle: {phi_b: -0.0838194119551913, phi_k_st: -0.01400800331677293, phi_a_st: 0.15440742421796788, phi_a_sw: 0.032218054933577475, dphi_t_st: 0.055854582792292315, dphi_il: -0.08563451804294926, dphi_k_st: -0.07970664656704539, dphi_a_st: -0.014697752985855007, dphi_a_sw: 0.03799065598620462, bias: -0.5529451315299997}
      swing_ankle: {phi_a_sw: -0.08922710594799761, dphi_a_sw: -0.10633229442937202, bias: 0.024975307430411018}
      hip_adduction: {phi_a_st: 0.3029401986325647, dphi_a_st: -0.04310824220260192, phi_roll: 0.08489432114410275, phi_yaw: -0.08347421238027962, phi_add: 0.24595406475119638, dphi_roll: 0.20259998847019542, dphi_yaw: 0.04293113880695901, dphi_add: 0.0006879825221492385, bias: 0.20880048101119503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8979249712912932, inter_leg: 0.9264130168123023, stance_knee: 0.9526701502420029, swing_knee: 0.8855207123933885, stance_ankle: 1.0697663140710807, swing_ankle: 1.0162335138234844, hip_adduction: 0.9891517060697297}
    pd_gains:
      upper_body: {kp: 36.91454476917882, kd: 1.1418057510106507}
      inter_leg: {kp: 28.126921214838827, kd: 0.22854696081068251}
      stance_knee: {kp: 39.660752822397164, kd: 1.2492813974601693}
      swing_knee: {kp: 2.791002681157624, kd: 0.10160368405231494}
      stance_ankle: {kp: 34.38550934101074, kd: 0.3540017770523172}
      swing_ankle: {kp: 6.814458373744925, kd: 0.2606973756826946}
      hip_adduction: {kp: 15.370755289879572, kd: 1.0701378321909307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15051154898653718, phi_a_st: -0.4489522134440921, dphi_b: -0.0526961750491477, dphi_k_st: 0.1781096999904392, dphi_k_sw: -0.007879773149260322, dphi_a_st: 0.04707683678805884, bias: -0.4143162917098192}
      inter_leg: {phi_t_st: 0.10236610545546015, phi_il: 0.12404892175278576, phi_k_st: 0.052417328949256055, phi_k_sw: -0.1473241733209031, phi_a_st: 0.23776482357395157, dphi_il: -0.3651190045517336, bias: 0.5762448611741179}
      stance_knee: {phi_k_st: -0.10850379577109277, dphi_k_st: 0.22004524720736302, bias: 0.0861446531983995}
      swing_knee: {phi_k_sw: 0.21965351860168478, dphi_k_sw: 0.1240641049360885, bias: -0.23233015485666508}
      stance_ankle: {phi_b: -0.08708487140267758, phi_k_st: -0.01847950085099838, phi_a_st: 0.1319188878967945, phi_a_sw: 0.027105910394455396, dphi_t_st: 0.049161371409539856, dphi_il: -0.06560901813650344, dphi_k_st: -0.11259899756844118, dphi_a_st: 0.0017147821599508106, dphi_a_sw: 0.018131471283773647, bias: -0.5390909464021756}
      swing_ankle: {phi_a_sw: -0.1200153716584522, dphi_a_sw: -0.12027650289732011, bias: 0.037279677800798695}
      hip_adduction: {phi_a_st: 0.300098291835362, dphi_a_st: -0.0785471138271451, phi_roll: 0.09257822623059177, phi_yaw: -0.076093458866905, phi_add: 0.23356701427063342, dphi_roll: 0.20383674235182442, dphi_yaw: 0.019383799867023672, dphi_add: 0.003560320558175714, bias: 0.21993114034480957}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8944567466003754, inter_leg: 0.9366371891854416, stance_knee: 0.9513717659631249, swing_knee: 0.871111915199158, stance_ankle: 1.0516137575256392, swing_ankle: 1.0209530978833707, hip_adduction: 0.9929290416983807}
    pd_gains:
      upper_body: {kp: 36.91709467479043, kd: 1.1498281318009431}
      inter_leg: {kp: 28.126006723552464, kd: 0.23199804976908955}
      stance_knee: {kp: 39.67027661055325, kd: 1.244624759266814}
      swing_knee: {kp: 2.8234834125572386, kd: 0.07745648843407267}
      stance_ankle: {kp: 34.3884065248544, kd: 0.3655535652094881}
      swing_ankle: {kp: 6.8144823920621205, kd: 0.26134415478379214}
      hip_adduction: {kp: 15.355466735193012, kd: 1.0609503327854697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15938731829782696, phi_a_st: -0.45423082324424857, dphi_b: -0.038098598590035886, dphi_k_st: 0.1852400082894418, dphi_k_sw: 0.017049503358708275, dphi_a_st: 0.04550654352720589, bias: -0.42276500284136814}
      inter_leg: {phi_t_st: 0.0963426822774916, phi_il: 0.13214177356837273, phi_k_st: 0.04585073539315583, phi_k_sw: -0.12867201921530283, phi_a_st: 0.2093092775608932, dphi_il: -0.38523860247234765, bias: 0.5750007217507214}
      stance_knee: {phi_k_st: -0.09849000578636392, dphi_k_st: 0.2321840003422097, bias: 0.09122913674878265}
      swing_knee: {phi_k_sw: 0.21136517079571618, dphi_k_sw: 0.12120515730059211, bias: -0.24062935033993021}
      stance_ankle: {phi_b: -0.10391020119170394, phi_k_st: -0.022535143034876384, phi_a_st: 0.13298650410539084, phi_a_sw: 0.07493834899797105, dphi_t_st: 0.0440001919249909, dphi_il: -0.07022412394527383, dphi_k_st: -0.11542288900874123, dphi_a_st: -0.007146965009936468, dphi_a_sw: 0.034915460595656436, bias: -0.553897027241002}
      swing_ankle: {phi_a_sw: -0.09116347311521622, dphi_a_sw: -0.13075996678445792, bias: 0.04228493915069935}
      hip_adduction: {phi_a_st: 0.29239964928009704, dphi_a_st: -0.022002034755599267, phi_roll: 0.09263299100764516, phi_yaw: -0.06883610615142984, phi_add: 0.24211579456770246, dphi_roll: 0.21113103643961723, dphi_yaw: 0.017947143190844905, dphi_add: -0.0008982503646719278, bias: 0.23019365562263056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.881903937560097, inter_leg: 0.9360369526275252, stance_knee: 0.9672094639660122, swing_knee: 0.8890224839871361, stance_ankle: 1.0505953212479473, swing_ankle: 0.9755716229638413, hip_adduction: 0.9182847992708806}
    pd_gains:
      upper_body: {kp: 36.95196770170587, kd: 1.2279234998339756}
      inter_leg: {kp: 28.13061748361385, kd: 0.31460726520612575}
      stance_knee: {kp: 39.6677568830349, kd: 1.2200253413493238}
      swing_knee: {kp: 2.80912204543242, kd: 0.07101169006688639}
      stance_ankle: {kp: 34.35019704350931, kd: 0.3442871479030075}
      swing_ankle: {kp: 6.770234005843232, kd: 0.28450921809441365}
      hip_adduction: {kp: 15.382642023953952, kd: 1.008349243044825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12722607415306247, phi_a_st: -0.4251351715139402, dphi_b: -0.0404887030158825, dphi_k_st: 0.1512630065566436, dphi_k_sw: -0.008753812293020205, dphi_a_st: 0.07307221305086938, bias: -0.4104016001350543}
      inter_leg: {phi_t_st: 0.1219847042409239, phi_il: 0.18262525331992835, phi_k_st: 0.052015848174491446, phi_k_sw: -0.14142549830194368, phi_a_st: 0.2110952978960144, dphi_il: -0.34148089546956245, bias: 0.5549598637965829}
      stance_knee: {phi_k_st: -0.08695830868441086, dphi_k_st: 0.22321740406711843, bias: 0.10073463351198411}
      swing_knee: {phi_k_sw: 0.20532302007066125, dphi_k_sw: 0.14224635276062414, bias: -0.24826292221614663}
      stance_ankle: {phi_b: -0.050156352817980004, phi_k_st: -0.004061456230466494, phi_a_st: 0.13939150577339288, phi_a_sw: 0.03140870031205912, dphi_t_st: 0.07903846331967371, dphi_il: -0.02466436389853823, dphi_k_st: -0.08150492214146378, dphi_a_st: -0.013337352565096779, dphi_a_sw: 0.027374458710865957, bias: -0.5330001388073811}
      swing_ankle: {phi_a_sw: -0.11149334072941285, dphi_a_sw: -0.10245832169111432, bias: 0.022785218732996222}
      hip_adduction: {phi_a_st: 0.30287482801476484, dphi_a_st: -0.01516886889756145, phi_roll: 0.07356414773388376, phi_yaw: -0.07987505265476795, phi_add: 0.22585877836145193, dphi_roll: 0.19643174680893422, dphi_yaw: 0.03411760554944535, dphi_add: -0.007972220033732328, bias: 0.21797042183846138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9031366920868263, inter_leg: 0.925222497713087, stance_knee: 0.9748689763450163, swing_knee: 0.8943712474189538, stance_ankle: 1.0446141962454893, swing_ankle: 1.019872288257643, hip_adduction: 0.9457133789516649}
    pd_gains:
      upper_body: {kp: 36.92014840542778, kd: 1.1382306395437833}
      inter_leg: {kp: 28.133719304920355, kd: 0.30799126913577796}
      stance_knee: {kp: 39.6852852526346, kd: 1.2558142090735083}
      swing_knee: {kp: 2.7848583987642086, kd: 0.07593328376944213}
      stance_ankle: {kp: 34.38242869184519, kd: 0.3756975976694865}
      swing_ankle: {kp: 6.829949471535895, kd: 0.2722201372862649}
      hip_adduction: {kp: 15.346623130870878, kd: 1.0365592547152747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15982654041402014, phi_a_st: -0.4412505504573675, dphi_b: -0.05325830415135436, dphi_k_st: 0.1630074179519812, dphi_k_sw: 0.01158740973078721, dphi_a_st: 0.09006686799666182, bias: -0.40688681043201036}
      inter_leg: {phi_t_st: 0.12134583670018412, phi_il: 0.16973894645592702, phi_k_st: 0.062777078396737, phi_k_sw: -0.1386323561612678, phi_a_st: 0.23709519188308795, dphi_il: -0.36711062882037226, bias: 0.5359599142591086}
      stance_knee: {phi_k_st: -0.0961251659674384, dphi_k_st: 0.21747768029230619, bias: 0.1017334697045071}
      swing_knee: {phi_k_sw: 0.2163475436930578, dphi_k_sw: 0.1314157219972574, bias: -0.2342485259908017}
      stance_ankle: {phi_b: -0.07528858628681173, phi_k_st: -0.039079811980404895, phi_a_st: 0.17051120045538717, phi_a_sw: 0.06783112151428466, dphi_t_st: 0.030760460052899785, dphi_il: -0.05939732798997459, dphi_k_st: -0.09701883830068034, dphi_a_st: 0.00357202482133085, dphi_a_sw: 0.017288440882026558, bias: -0.5319849918077924}
      swing_ankle: {phi_a_sw: -0.09306454031322062, dphi_a_sw: -0.10276387256724637, bias: 0.052620453199414295}
      hip_adduction: {phi_a_st: 0.32303426123681794, dphi_a_st: -0.056485945195441395, phi_roll: 0.08334784648471955, phi_yaw: -0.0799355736114351, phi_add: 0.245150203419245, dphi_roll: 0.18983397398886628, dphi_yaw: 0.04744269289487216, dphi_add: -0.0017991139870860776, bias: 0.21894878302317483}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9067075477710919, inter_leg: 0.9213378573987951, stance_knee: 0.9584119114769959, swing_knee: 0.9106925841677521, stance_ankle: 1.0675288042108135, swing_ankle: 1.0167060055224866, hip_adduction: 0.9380182597993586}
    pd_gains:
      upper_body: {kp: 36.91641283491477, kd: 1.133570642373142}
      inter_leg: {kp: 28.124950555465045, kd: 0.3091088259991278}
      stance_knee: {kp: 39.69191372666508, kd: 1.2509452225171425}
      swing_knee: {kp: 2.7962803287845763, kd: 0.08007239848016753}
      stance_ankle: {kp: 34.36835889230648, kd: 0.37494487461361076}
      swing_ankle: {kp: 6.812972153193189, kd: 0.2979622119422312}
      hip_adduction: {kp: 15.3575920171159, kd: 1.0291981299843143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14388681552600927, phi_a_st: -0.4736428336745354, dphi_b: -0.03529734411135271, dphi_k_st: 0.14982465851447074, dphi_k_sw: -0.022534185926065885, dphi_a_st: 0.07646472013141375, bias: -0.4195731536101296}
      inter_leg: {phi_t_st: 0.12220089138217466, phi_il: 0.16754127994675985, phi_k_st: 0.06411599595177332, phi_k_sw: -0.1706655139216278, phi_a_st: 0.22706029215360518, dphi_il: -0.3460882717907306, bias: 0.5596564551993626}
      stance_knee: {phi_k_st: -0.11680355968628352, dphi_k_st: 0.22283658393739375, bias: 0.10942361097234905}
      swing_knee: {phi_k_sw: 0.19354922322022025, dphi_k_sw: 0.12898591796733103, bias: -0.2501004551055045}
      stance_ankle: {phi_b: -0.078055283037115, phi_k_st: -0.005076609532097121, phi_a_st: 0.15001844311766643, phi_a_sw: 0.043357499407280516, dphi_t_st: 0.031436795578167726, dphi_il: -0.048022876789189504, dphi_k_st: -0.09190982557526954, dphi_a_st: -0.03545075710568486, dphi_a_sw: 0.01665438498753352, bias: -0.5315685258595443}
      swing_ankle: {phi_a_sw: -0.09196776834040649, dphi_a_sw: -0.10987438150408928, bias: 0.049744412737650436}
      hip_adduction: {phi_a_st: 0.3168309548782055, dphi_a_st: -0.05816158776857714, phi_roll: 0.08195383099570532, phi_yaw: -0.09490906977772236, phi_add: 0.23399151939495733, dphi_roll: 0.17782334048726733, dphi_yaw: 0.09606740680921719, dphi_add: -0.006248852269215992, bias: 0.1985885149679462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8884208645667339, inter_leg: 0.9360036820704077, stance_knee: 0.9497676694026439, swing_knee: 0.8706916697804946, stance_ankle: 1.066821719713023, swing_ankle: 0.9336933591398355, hip_adduction: 0.9213759004826794}
    pd_gains:
      upper_body: {kp: 36.921357524247135, kd: 1.1390306728843658}
      inter_leg: {kp: 28.124655180827624, kd: 0.3317901582541018}
      stance_knee: {kp: 39.72194011637493, kd: 1.226717647357548}
      swing_knee: {kp: 2.791978538131489, kd: 0.0851526069764436}
      stance_ankle: {kp: 34.3390689420699, kd: 0.34138478464058297}
      swing_ankle: {kp: 6.814253056271646, kd: 0.31629409322961993}
      hip_adduction: {kp: 15.380471623844862, kd: 1.036844837224195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1420941365505408, phi_a_st: -0.44522191153732876, dphi_b: -0.06630832154828432, dphi_k_st: 0.15799334611579027, dphi_k_sw: 0.019077131165139233, dphi_a_st: 0.06621790511318276, bias: -0.4218296876677344}
      inter_leg: {phi_t_st: 0.08924521698090293, phi_il: 0.1774841292676836, phi_k_st: 0.03444356606804517, phi_k_sw: -0.14848542872950948, phi_a_st: 0.20287889803198753, dphi_il: -0.37705481022184223, bias: 0.5547889760816123}
      stance_knee: {phi_k_st: -0.109516325269906, dphi_k_st: 0.2079968245469133, bias: 0.11679167103691784}
      swing_knee: {phi_k_sw: 0.2223173017963436, dphi_k_sw: 0.13841140450193218, bias: -0.2040151391190934}
      stance_ankle: {phi_b: -0.09050703563553666, phi_k_st: -0.04118307255383827, phi_a_st: 0.14048618017796313, phi_a_sw: 0.08350814695349419, dphi_t_st: 0.05422181928253755, dphi_il: -0.0676296816665161, dphi_k_st: -0.02379915323302639, dphi_a_st: 0.016528624287996768, dphi_a_sw: 0.029426113880940703, bias: -0.5403902882644169}
      swing_ankle: {phi_a_sw: -0.11848296747311395, dphi_a_sw: -0.1344313832609273, bias: 0.034383612116483504}
      hip_adduction: {phi_a_st: 0.28992877863387867, dphi_a_st: -0.06620718419474661, phi_roll: 0.0951958615872022, phi_yaw: -0.07493687434723452, phi_add: 0.21863231994238824, dphi_roll: 0.1969803398775758, dphi_yaw: 0.03156031238640119, dphi_add: 0.010174555879272972, bias: 0.18667048653530807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9122327098869474, inter_leg: 0.9220180854652897, stance_knee: 0.9598866475986427, swing_knee: 0.8968272597274058, stance_ankle: 1.073178678599498, swing_ankle: 1.023464734586415, hip_adduction: 0.9459192446974659}
    pd_gains:
      upper_body: {kp: 36.91628329605207, kd: 1.1460939068170106}
      inter_leg: {kp: 28.13310105412848, kd: 0.3128620907502703}
      stance_knee: {kp: 39.70020159271613, kd: 1.244334402160866}
      swing_knee: {kp: 2.8134636426852198, kd: 0.07985883328459105}
      stance_ankle: {kp: 34.365746457018, kd: 0.36982505923663095}
      swing_ankle: {kp: 6.835405548968175, kd: 0.31104694960065865}
      hip_adduction: {kp: 15.34766073595958, kd: 1.0281768210332256}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14646243622545854, phi_a_st: -0.48755009486829126, dphi_b: -0.049947533136452095, dphi_k_st: 0.15832320885706452, dphi_k_sw: -0.01701450946932551, dphi_a_st: 0.0844932216911502, bias: -0.4129806552835585}
      inter_leg: {phi_t_st: 0.1288996065072242, phi_il: 0.15713156590793137, phi_k_st: 0.05504193821704821, phi_k_sw: -0.1385325786713363, phi_a_st: 0.22587394567887303, dphi_il: -0.3532667670028321, bias: 0.5396074088060819}
      stance_knee: {phi_k_st: -0.09367192646884442, dphi_k_st: 0.2188214884169678, bias: 0.08153713950186493}
      swing_knee: {phi_k_sw: 0.21298880349742405, dphi_k_sw: 0.12858637031604472, bias: -0.2340597021597526}
      stance_ankle: {phi_b: -0.06396816605496546, phi_k_st: -0.008267033967582216, phi_a_st: 0.1362451298655071, phi_a_sw: 0.042289259980300385, dphi_t_st: 0.04209752099161843, dphi_il: -0.06669646340332612, dphi_k_st: -0.08510293318809123, dphi_a_st: -0.030577354869954894, dphi_a_sw: 0.02595582270563728, bias: -0.5129707367066225}
      swing_ankle: {phi_a_sw: -0.1012730519221497, dphi_a_sw: -0.10026635689700679, bias: 0.05048573089907905}
      hip_adduction: {phi_a_st: 0.3159434814307329, dphi_a_st: -0.06215410611552184, phi_roll: 0.11272875003798959, phi_yaw: -0.09018566064411662, phi_add: 0.2545512532116428, dphi_roll: 0.21240279318462169, dphi_yaw: 0.09542981760536631, dphi_add: 0.0023594621451071152, bias: 0.19349977401246155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8869653412659064, inter_leg: 0.9777764354964038, stance_knee: 0.9546572120417918, swing_knee: 0.8725172818367943, stance_ankle: 1.067909170085464, swing_ankle: 0.9499724656360994, hip_adduction: 0.9347688075665898}
    pd_gains:
      upper_body: {kp: 36.956875384478685, kd: 1.1398034012726042}
      inter_leg: {kp: 28.127082871117278, kd: 0.23633107811757997}
      stance_knee: {kp: 39.659878135565336, kd: 1.2429714470348134}
      swing_knee: {kp: 2.7897865641281747, kd: 0.06595573374050759}
      stance_ankle: {kp: 34.35363960725282, kd: 0.36638143744773594}
      swing_ankle: {kp: 6.775434292159952, kd: 0.25654751287712557}
      hip_adduction: {kp: 15.374323101274973, kd: 1.0630006447753428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13832620749125968, phi_a_st: -0.4468963721754263, dphi_b: -0.04787018319135135, dphi_k_st: 0.15485063146561076, dphi_k_sw: 0.01038449572388907, dphi_a_st: 0.06948014823889692, bias: -0.42088500256704586}
      inter_leg: {phi_t_st: 0.10456359437514748, phi_il: 0.18793978212586823, phi_k_st: 0.05622784283453181, phi_k_sw: -0.13168079464929108, phi_a_st: 0.21260037281485683, dphi_il: -0.36111627292714427, bias: 0.5746777763916108}
      stance_knee: {phi_k_st: -0.12059516778896143, dphi_k_st: 0.22399850783899247, bias: 0.08321095556815139}
      swing_knee: {phi_k_sw: 0.19758955172165032, dphi_k_sw: 0.13465091927149933, bias: -0.22924531805102819}
      stance_ankle: {phi_b: -0.05749582398021342, phi_k_st: -0.017618959867241935, phi_a_st: 0.14462489939020465, phi_a_sw: 0.028123791474089263, dphi_t_st: 0.04584942513595051, dphi_il: -0.07390900027612747, dphi_k_st: -0.10260829950190106, dphi_a_st: -0.0030482134799834043, dphi_a_sw: 0.01674839479624065, bias: -0.5311217125582263}
      swing_ankle: {phi_a_sw: -0.11667703412160252, dphi_a_sw: -0.10668632795960895, bias: 0.014951400575414546}
      hip_adduction: {phi_a_st: 0.3076235642446561, dphi_a_st: -0.06690358695795949, phi_roll: 0.08637096818981654, phi_yaw: -0.07625834119279372, phi_add: 0.23414101984733002, dphi_roll: 0.20951939258952237, dphi_yaw: 0.023837121005097113, dphi_add: 0.0012860115582103895, bias: 0.2183985376629657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8866144132805883, inter_leg: 0.9544269048559029, stance_knee: 0.9492733820062513, swing_knee: 0.8729434294370552, stance_ankle: 1.0738202162429649, swing_ankle: 1.0076426380193715, hip_adduction: 0.9354236306362705}
    pd_gains:
      upper_body: {kp: 36.92285955079131, kd: 1.1482603700111027}
      inter_leg: {kp: 28.113812810000002, kd: 0.31570457059823437}
      stance_knee: {kp: 39.660671380923, kd: 1.2179905980687116}
      swing_knee: {kp: 2.809121187946791, kd: 0.09779900213292313}
      stance_ankle: {kp: 34.378397736621736, kd: 0.35840734949233194}
      swing_ankle: {kp: 6.828884448805411, kd: 0.31732151953721566}
      hip_adduction: {kp: 15.390767417160715, kd: 1.0557984879231574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14584928666007876, phi_a_st: -0.46070019824785785, dphi_b: -0.045760182170721024, dphi_k_st: 0.16055278618428598, dphi_k_sw: 0.017788254001749982, dphi_a_st: 0.09263281430296648, bias: -0.42094967043484294}
      inter_leg: {phi_t_st: 0.1016711029306542, phi_il: 0.16870922173994585, phi_k_st: 0.04468126869332191, phi_k_sw: -0.15826968127486618, phi_a_st: 0.21670325305112642, dphi_il: -0.37368213871771416, bias: 0.5633475726667945}
      stance_knee: {phi_k_st: -0.08721935159513663, dphi_k_st: 0.21898081795008978, bias: 0.06872546443754696}
      swing_knee: {phi_k_sw: 0.2066686479734666, dphi_k_sw: 0.08750941161024328, bias: -0.20439691698671486}
      stance_ankle: {phi_b: -0.06512510882671398, phi_k_st: -0.02324133966859835, phi_a_st: 0.13338783103197543, phi_a_sw: 0.04001600152241237, dphi_t_st: 0.06474251139624225, dphi_il: -0.07126338883199221, dphi_k_st: -0.07297829166104011, dphi_a_st: -0.02572816614866196, dphi_a_sw: 0.016723756869388436, bias: -0.5415632714870148}
      swing_ankle: {phi_a_sw: -0.07662177377084757, dphi_a_sw: -0.13129628173327335, bias: 0.018904012129657966}
      hip_adduction: {phi_a_st: 0.29623355246421873, dphi_a_st: -0.015482796211317857, phi_roll: 0.10356217609141966, phi_yaw: -0.06653343687493228, phi_add: 0.23873206532561597, dphi_roll: 0.21534585960955815, dphi_yaw: 0.06860766579178391, dphi_add: -0.00016731631444864576, bias: 0.21946664869923807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8952063949449662, inter_leg: 0.927273539803524, stance_knee: 0.9589477402811072, swing_knee: 0.8700203345188839, stance_ankle: 1.0794980234843097, swing_ankle: 1.0136380236972942, hip_adduction: 0.9256736151892714}
    pd_gains:
      upper_body: {kp: 36.92674168100712, kd: 1.1311909185101228}
      inter_leg: {kp: 28.129983394851827, kd: 0.3311039782944587}
      stance_knee: {kp: 39.65253401142861, kd: 1.2572249173468952}
      swing_knee: {kp: 2.7962249924009, kd: 0.0661404906897809}
      stance_ankle: {kp: 34.37506945759568, kd: 0.3669788027121131}
      swing_ankle: {kp: 6.821370225888703, kd: 0.2961687338714458}
      hip_adduction: {kp: 15.37565760079138, kd: 1.0558259015509417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14928635877187424, phi_a_st: -0.4652359497781367, dphi_b: -0.03376405198160938, dphi_k_st: 0.16094409872332038, dphi_k_sw: -0.022905264130646495, dphi_a_st: 0.08440087547061113, bias: -0.4036351676946674}
      inter_leg: {phi_t_st: 0.10940612614100909, phi_il: 0.16491962423919163, phi_k_st: 0.04638846971572203, phi_k_sw: -0.14554512466500433, phi_a_st: 0.22056506780052731, dphi_il: -0.37258406931655175, bias: 0.5538432950543407}
      stance_knee: {phi_k_st: -0.10584064421260057, dphi_k_st: 0.212597904689619, bias: 0.10681764201956842}
      swing_knee: {phi_k_sw: 0.19845705067420416, dphi_k_sw: 0.11590954884207831, bias: -0.2484362212552895}
      stance_ankle: {phi_b: -0.08725668175319222, phi_k_st: 0.0040573752184969655, phi_a_st: 0.15043152692104045, phi_a_sw: 0.049844147455995996, dphi_t_st: 0.06712982472725999, dphi_il: -0.040009435162625555, dphi_k_st: -0.0896563029171976, dphi_a_st: -0.03992707938741455, dphi_a_sw: 0.021184743343174942, bias: -0.5327309482061028}
      swing_ankle: {phi_a_sw: -0.12041940012152288, dphi_a_sw: -0.10192174575394476, bias: 0.02725883197784852}
      hip_adduction: {phi_a_st: 0.310612002320382, dphi_a_st: -0.04821986478640724, phi_roll: 0.07127732561612965, phi_yaw: -0.0874624604390194, phi_add: 0.22013598565573872, dphi_roll: 0.18599634968273185, dphi_yaw: 0.0828458574137298, dphi_add: -0.02362279102764541, bias: 0.18517043941078698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9076474453766065, inter_leg: 0.9237341532601168, stance_knee: 0.9628735604160944, swing_knee: 0.8956183483342186, stance_ankle: 1.0581148686851394, swing_ankle: 0.9828991919546152, hip_adduction: 0.9375143601885618}
    pd_gains:
      upper_body: {kp: 36.924388537320205, kd: 1.1399246572344035}
      inter_leg: {kp: 28.142020138168718, kd: 0.3215792773497335}
      stance_knee: {kp: 39.641819836099074, kd: 1.2244274744439105}
      swing_knee: {kp: 2.812566925699285, kd: 0.0604455300871349}
      stance_ankle: {kp: 34.35975154437616, kd: 0.3585366819996172}
      swing_ankle: {kp: 6.828019736915736, kd: 0.3104461960373503}
      hip_adduction: {kp: 15.402725619428642, kd: 1.0093585583007563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12377638086088878, phi_a_st: -0.4506354135993774, dphi_b: -0.04936008506940411, dphi_k_st: 0.15675287015391384, dphi_k_sw: -0.016510316390118795, dphi_a_st: 0.0699234866183352, bias: -0.41856619123390626}
      inter_leg: {phi_t_st: 0.1394673450990317, phi_il: 0.1517096165800394, phi_k_st: 0.05199582194548538, phi_k_sw: -0.13716042987489502, phi_a_st: 0.21126030453111927, dphi_il: -0.3416728944153318, bias: 0.5530039753664538}
      stance_knee: {phi_k_st: -0.09996987505253511, dphi_k_st: 0.21174885221562859, bias: 0.09642907512648094}
      swing_knee: {phi_k_sw: 0.21154141587995834, dphi_k_sw: 0.12519241253188002, bias: -0.25201532538114774}
      stance_ankle: {phi_b: -0.06025808063485985, phi_k_st: -0.03153689713944978, phi_a_st: 0.14347734808505874, phi_a_sw: 0.02811869013136121, dphi_t_st: 0.05513329545752488, dphi_il: -0.054667488568240066, dphi_k_st: -0.03393957219070139, dphi_a_st: -0.014652904534997182, dphi_a_sw: 0.03315696031026451, bias: -0.5381136570499077}
      swing_ankle: {phi_a_sw: -0.10762695163480307, dphi_a_sw: -0.09541831520989573, bias: 0.0517761001298838}
      hip_adduction: {phi_a_st: 0.3076938217813333, dphi_a_st: -0.020905114548481433, phi_roll: 0.07995059935365513, phi_yaw: -0.07032589182228319, phi_add: 0.2260724643732311, dphi_roll: 0.20392576251172145, dphi_yaw: 0.05975447344325017, dphi_add: -0.015762917684752513, bias: 0.2233962136058743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281475265793201, inter_leg: 0.9868043313733905, stance_knee: 0.9433745578502232, swing_knee: 0.8805758050176367, stance_ankle: 1.065414162038457, swing_ankle: 0.9818817655355528, hip_adduction: 0.9152718938708931}
    pd_gains:
      upper_body: {kp: 36.919730830504896, kd: 1.2243876290403573}
      inter_leg: {kp: 28.1193293256819, kd: 0.31931143197333073}
      stance_knee: {kp: 39.645540398858266, kd: 1.2534886366491826}
      swing_knee: {kp: 2.800282867012233, kd: 0.08738700065431272}
      stance_ankle: {kp: 34.375901547854426, kd: 0.37705755569537214}
      swing_ankle: {kp: 6.816176393516937, kd: 0.3145039521518941}
      hip_adduction: {kp: 15.374775769411409, kd: 1.0528604057662474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13978048424409364, phi_a_st: -0.45467582988514715, dphi_b: -0.046202139329847604, dphi_k_st: 0.1408045098950926, dphi_k_sw: 0.015496164556280447, dphi_a_st: 0.09693798443667279, bias: -0.4104126536359133}
      inter_leg: {phi_t_st: 0.12196072217795176, phi_il: 0.1646218446553136, phi_k_st: 0.04869010457237825, phi_k_sw: -0.1506418086589612, phi_a_st: 0.21124443133362336, dphi_il: -0.3530156536895467, bias: 0.5702023632249527}
      stance_knee: {phi_k_st: -0.1068595927311157, dphi_k_st: 0.21512641235768118, bias: 0.07972998542699916}
      swing_knee: {phi_k_sw: 0.22359625094266147, dphi_k_sw: 0.1141155940504498, bias: -0.2494544370361226}
      stance_ankle: {phi_b: -0.10029638685399998, phi_k_st: -0.027422315318290237, phi_a_st: 0.15608379777247006, phi_a_sw: 0.038964706470730734, dphi_t_st: 0.07422683854929209, dphi_il: -0.04138764938787793, dphi_k_st: -0.03412501656541583, dphi_a_st: 0.0005364514511121232, dphi_a_sw: 0.019141830441770476, bias: -0.5422115959831999}
      swing_ankle: {phi_a_sw: -0.10821153518118029, dphi_a_sw: -0.11770799518272625, bias: 0.0033366841719977983}
      hip_adduction: {phi_a_st: 0.30467331204264586, dphi_a_st: -0.05255887006186694, phi_roll: 0.08310170342010241, phi_yaw: -0.09779512130214854, phi_add: 0.22741427669797024, dphi_roll: 0.22756001725731342, dphi_yaw: 0.08817741916788635, dphi_add: -0.013527302594378818, bias: 0.20622490126360576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201322340125706, inter_leg: 0.9195979114087681, stance_knee: 0.9611279067609431, swing_knee: 0.8950179388757707, stance_ankle: 1.082088702522178, swing_ankle: 1.0203816922593492, hip_adduction: 0.9388095411363273}
    pd_gains:
      upper_body: {kp: 36.957590120471515, kd: 1.1273068406769517}
      inter_leg: {kp: 28.127270992305775, kd: 0.3237763364967918}
      stance_knee: {kp: 39.70905709231912, kd: 1.3048563817454686}
      swing_knee: {kp: 2.809743741250969, kd: 0.08367315667007989}
      stance_ankle: {kp: 34.38071598292542, kd: 0.37916713656875206}
      swing_ankle: {kp: 6.815647927686575, kd: 0.30802129848040777}
      hip_adduction: {kp: 15.372497483763459, kd: 1.0275121608385673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15534533219628321, phi_a_st: -0.4867639511163003, dphi_b: -0.07497420327316676, dphi_k_st: 0.1822866360829023, dphi_k_sw: 0.0009953897847541364, dphi_a_st: 0.0838488488282187, bias: -0.41909941550822566}
      inter_leg: {phi_t_st: 0.09541398374004, phi_il: 0.1833558645318806, phi_k_st: 0.04973814305981841, phi_k_sw: -0.12290796551775594, phi_a_st: 0.2243558735124367, dphi_il: -0.36418213632359175, bias: 0.5399897705756228}
      stance_knee: {phi_k_st: -0.09174082526883277, dphi_k_st: 0.22974290317654072, bias: 0.09486568904385613}
      swing_knee: {phi_k_sw: 0.21205940911609783, dphi_k_sw: 0.11176995319808719, bias: -0.23659891135227862}
      stance_ankle: {phi_b: -0.051445675211919006, phi_k_st: -0.02600470089349746, phi_a_st: 0.1453289600873435, phi_a_sw: 0.03292176355252732, dphi_t_st: 0.0264312909212303, dphi_il: -0.062337271290338975, dphi_k_st: -0.08561750828634246, dphi_a_st: -0.03455525552231267, dphi_a_sw: 0.027901340118669765, bias: -0.5140045827736849}
      swing_ankle: {phi_a_sw: -0.10587905444732833, dphi_a_sw: -0.10359315415937338, bias: 0.025636002714824354}
      hip_adduction: {phi_a_st: 0.3127232790684295, dphi_a_st: -0.061732599790226224, phi_roll: 0.09881451264429383, phi_yaw: -0.07840780745941654, phi_add: 0.24499857607764078, dphi_roll: 0.21742760095393018, dphi_yaw: 0.10451718755211918, dphi_add: 0.0004245374841088112, bias: 0.1956361043526737}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8824245187308505, inter_leg: 0.9239034582412714, stance_knee: 0.9464706554325107, swing_knee: 0.9097160190860866, stance_ankle: 1.0776754333196956, swing_ankle: 1.007007398060116, hip_adduction: 0.9424290525038046}
    pd_gains:
      upper_body: {kp: 36.9214070825644, kd: 1.1481138100165278}
      inter_leg: {kp: 28.11555526256478, kd: 0.33229377690761785}
      stance_knee: {kp: 39.66433620650941, kd: 1.2245288763647038}
      swing_knee: {kp: 2.8085778785067332, kd: 0.0665076069815683}
      stance_ankle: {kp: 34.37334826811255, kd: 0.34718504806220685}
      swing_ankle: {kp: 6.841749827134144, kd: 0.25481876439408024}
      hip_adduction: {kp: 15.394851867461405, kd: 1.0562915841109732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16269936237428953, phi_a_st: -0.4705218603769839, dphi_b: -0.03886816745091688, dphi_k_st: 0.1546218319284262, dphi_k_sw: 0.024885365653766475, dphi_a_st: 0.1033427443940631, bias: -0.4293806258371647}
      inter_leg: {phi_t_st: 0.10455083496870911, phi_il: 0.16831555992420605, phi_k_st: 0.04109924301097037, phi_k_sw: -0.12336413467404665, phi_a_st: 0.2222241506428011, dphi_il: -0.37152546359282174, bias: 0.5730851970579979}
      stance_knee: {phi_k_st: -0.0826047997128976, dphi_k_st: 0.21652140894169272, bias: 0.06922996725665158}
      swing_knee: {phi_k_sw: 0.2078663219073777, dphi_k_sw: 0.08105825263926236, bias: -0.20525255072491996}
      stance_ankle: {phi_b: -0.06856986630592789, phi_k_st: -0.019448807238773912, phi_a_st: 0.13560484517420268, phi_a_sw: 0.0715725916072377, dphi_t_st: 0.03362741775399609, dphi_il: -0.07322390576650466, dphi_k_st: -0.0797976982181242, dphi_a_st: -0.02345120127061659, dphi_a_sw: 0.026003293112878342, bias: -0.5482271983132768}
      swing_ankle: {phi_a_sw: -0.0827201992026103, dphi_a_sw: -0.128037237142133, bias: 0.019516641230623546}
      hip_adduction: {phi_a_st: 0.2943365961014106, dphi_a_st: -0.019631002677139277, phi_roll: 0.10473563947301598, phi_yaw: -0.05464989394734017, phi_add: 0.2404239901067289, dphi_roll: 0.21684902935807837, dphi_yaw: 0.01230915721279092, dphi_add: 0.0008097616814758696, bias: 0.20797933783598782}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8866144132805883, inter_leg: 0.9581993813395123, stance_knee: 0.9492733820062513, swing_knee: 0.9043805592515322, stance_ankle: 1.0641027870170057, swing_ankle: 0.9671753913380077, hip_adduction: 0.9354236306362705}
    pd_gains:
      upper_body: {kp: 36.95029481104116, kd: 1.1482603700111027}
      inter_leg: {kp: 28.1288938453507, kd: 0.33955523080586386}
      stance_knee: {kp: 39.64853809669628, kd: 1.2302063824512035}
      swing_knee: {kp: 2.815087618347498, kd: 0.09779900213292313}
      stance_ankle: {kp: 34.36697140689569, kd: 0.35304376174146185}
      swing_ankle: {kp: 6.828884448805411, kd: 0.31732151953721566}
      hip_adduction: {kp: 15.390183090216112, kd: 1.0533181905947366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14584928666007876, phi_a_st: -0.47146637454894424, dphi_b: -0.06500163580746215, dphi_k_st: 0.14604824101486605, dphi_k_sw: -0.019884634366801927, dphi_a_st: 0.10065657989690044, bias: -0.42680670270029597}
      inter_leg: {phi_t_st: 0.08808666132431557, phi_il: 0.16870922173994585, phi_k_st: 0.04468126869332191, phi_k_sw: -0.15826968127486618, phi_a_st: 0.20840506092868752, dphi_il: -0.36189456192378616, bias: 0.5633475726667945}
      stance_knee: {phi_k_st: -0.08721935159513663, dphi_k_st: 0.22075439735948996, bias: 0.0797148312398647}
      swing_knee: {phi_k_sw: 0.1947157372550935, dphi_k_sw: 0.10936107634010353, bias: -0.2135264814923968}
      stance_ankle: {phi_b: -0.061831133197495655, phi_k_st: -0.02324133966859835, phi_a_st: 0.13823157067910086, phi_a_sw: 0.04001600152241237, dphi_t_st: 0.03931161975199906, dphi_il: -0.05785069884848309, dphi_k_st: -0.07297829166104011, dphi_a_st: -0.01224042541901459, dphi_a_sw: 0.026776950342653275, bias: -0.5290552742024656}
      swing_ankle: {phi_a_sw: -0.12612103884768983, dphi_a_sw: -0.13496137669892522, bias: 0.003132978862877639}
      hip_adduction: {phi_a_st: 0.29623355246421873, dphi_a_st: -0.056889107656285326, phi_roll: 0.07903865383237588, phi_yaw: -0.08404583302614489, phi_add: 0.2392241583725357, dphi_roll: 0.2097190806247882, dphi_yaw: 0.09563942247381434, dphi_add: 0.0038052559738645996, bias: 0.19566955703153513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.89313640581337, inter_leg: 0.9271467459883698, stance_knee: 0.9645825031755748, swing_knee: 0.8882027879522936, stance_ankle: 1.0651833274926654, swing_ankle: 1.010393331232218, hip_adduction: 0.9833140631771333}
    pd_gains:
      upper_body: {kp: 36.910968898640895, kd: 1.14322867147429}
      inter_leg: {kp: 28.128284199927766, kd: 0.22477320790208213}
      stance_knee: {kp: 39.65536593034969, kd: 1.2546517188407782}
      swing_knee: {kp: 2.7904030743615813, kd: 0.10377054211466022}
      stance_ankle: {kp: 34.3873793131519, kd: 0.3677008654071489}
      swing_ankle: {kp: 6.826147494512409, kd: 0.2734719560254108}
      hip_adduction: {kp: 15.38369526068931, kd: 1.0631760705814535}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14994391060108272, phi_a_st: -0.4458968936150013, dphi_b: -0.051634958955856534, dphi_k_st: 0.17912442461263686, dphi_k_sw: -0.004669324144197452, dphi_a_st: 0.04800016694071665, bias: -0.41899821006564286}
      inter_leg: {phi_t_st: 0.09545935029689312, phi_il: 0.13626864985799808, phi_k_st: 0.05172263616203971, phi_k_sw: -0.1516392914501183, phi_a_st: 0.23997171829945263, dphi_il: -0.358118563619828, bias: 0.5727855645346003}
      stance_knee: {phi_k_st: -0.10600348605912113, dphi_k_st: 0.22570236638248845, bias: 0.07929902484289952}
      swing_knee: {phi_k_sw: 0.21489721697204606, dphi_k_sw: 0.1357396610385382, bias: -0.23001603540878188}
      stance_ankle: {phi_b: -0.0924413786522097, phi_k_st: -0.01349736842612096, phi_a_st: 0.12962007394088454, phi_a_sw: 0.03882203491593511, dphi_t_st: 0.04614857435742203, dphi_il: -0.07207540759606193, dphi_k_st: -0.10717802916281106, dphi_a_st: -0.005337874123100663, dphi_a_sw: 0.03050447112944357, bias: -0.541841080830985}
      swing_ankle: {phi_a_sw: -0.11471364590821109, dphi_a_sw: -0.1277260259521717, bias: 0.04026269596115335}
      hip_adduction: {phi_a_st: 0.2980614205826587, dphi_a_st: -0.07452766195435624, phi_roll: 0.08702414661535748, phi_yaw: -0.07102460459345514, phi_add: 0.23949985950733063, dphi_roll: 0.2150149219406221, dphi_yaw: 0.016158265134774735, dphi_add: 0.000771236129597879, bias: 0.2309387520769343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8829268471931107, inter_leg: 0.971511172289929, stance_knee: 0.9728244406993417, swing_knee: 0.873729813000142, stance_ankle: 1.071122452369179, swing_ankle: 0.9982802213335532, hip_adduction: 0.9213727215029474}
    pd_gains:
      upper_body: {kp: 36.959316333781246, kd: 1.1389561529575085}
      inter_leg: {kp: 28.119314195650947, kd: 0.296284608545223}
      stance_knee: {kp: 39.6539975859312, kd: 1.3023276714966683}
      swing_knee: {kp: 2.810541216267499, kd: 0.08921659438529755}
      stance_ankle: {kp: 34.369126712283986, kd: 0.38786561006987075}
      swing_ankle: {kp: 6.814760331411404, kd: 0.30600963389856595}
      hip_adduction: {kp: 15.331863873159044, kd: 1.0360547766540391}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13421858893047878, phi_a_st: -0.4624159170810981, dphi_b: -0.026783239753296852, dphi_k_st: 0.181352475156619, dphi_k_sw: -0.019404077775494362, dphi_a_st: 0.09015366171373586, bias: -0.41214196191637403}
      inter_leg: {phi_t_st: 0.09777192939130365, phi_il: 0.17258430338461073, phi_k_st: 0.03821691983732334, phi_k_sw: -0.13120079192655718, phi_a_st: 0.21528322060126007, dphi_il: -0.356491632488178, bias: 0.5486514986268012}
      stance_knee: {phi_k_st: -0.09679228542624017, dphi_k_st: 0.2617720396783746, bias: 0.0809649553524453}
      swing_knee: {phi_k_sw: 0.19875105518063144, dphi_k_sw: 0.10659257752650388, bias: -0.20791475727919848}
      stance_ankle: {phi_b: -0.08736847086104249, phi_k_st: -0.005895945432492389, phi_a_st: 0.1277453132445355, phi_a_sw: 0.0382520681097664, dphi_t_st: 0.05660548522015127, dphi_il: -0.08222226300761448, dphi_k_st: -0.08622752192773984, dphi_a_st: 0.0235027652143196, dphi_a_sw: 0.04356950951812346, bias: -0.5328430993431865}
      swing_ankle: {phi_a_sw: -0.08894291331426718, dphi_a_sw: -0.10755809273415286, bias: 0.007912095985612254}
      hip_adduction: {phi_a_st: 0.30053294578091083, dphi_a_st: -0.05324699388290103, phi_roll: 0.06589123797873972, phi_yaw: -0.07869103910996912, phi_add: 0.24784448790458025, dphi_roll: 0.21469202045859603, dphi_yaw: 0.04744588342223417, dphi_add: 0.011214942385361528, bias: 0.20871830803996855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8763828576819751, inter_leg: 0.9485623597251003, stance_knee: 0.9635926280644357, swing_knee: 0.8917172661372071, stance_ankle: 1.0552473461475582, swing_ankle: 0.974722991920359, hip_adduction: 0.9203353197089185}
    pd_gains:
      upper_body: {kp: 36.9188769580959, kd: 1.13215903094868}
      inter_leg: {kp: 28.121752299405696, kd: 0.32933481609114135}
      stance_knee: {kp: 39.656540947249034, kd: 1.2456787458718197}
      swing_knee: {kp: 2.8297145005519684, kd: 0.09298018072692926}
      stance_ankle: {kp: 34.37369492538685, kd: 0.36762271205239466}
      swing_ankle: {kp: 6.802834925150968, kd: 0.2977590435312388}
      hip_adduction: {kp: 15.364711816404572, kd: 1.0273851793383477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1479162232168655, phi_a_st: -0.43904435889167887, dphi_b: -0.05935268231066154, dphi_k_st: 0.15262109440430213, dphi_k_sw: -0.008009313545245561, dphi_a_st: 0.08741269974243655, bias: -0.41172639417354595}
      inter_leg: {phi_t_st: 0.09830061968297157, phi_il: 0.1793779555740951, phi_k_st: 0.04165513891935455, phi_k_sw: -0.14399330695081677, phi_a_st: 0.22448666547627447, dphi_il: -0.36515869988751454, bias: 0.5727873904461656}
      stance_knee: {phi_k_st: -0.09608796734613813, dphi_k_st: 0.21505087566705922, bias: 0.08518438578719319}
      swing_knee: {phi_k_sw: 0.22342690242431915, dphi_k_sw: 0.1404246353350844, bias: -0.25672522982177487}
      stance_ankle: {phi_b: -0.1005915901295352, phi_k_st: -0.016889545469934337, phi_a_st: 0.13409877108313123, phi_a_sw: 0.0804967808778678, dphi_t_st: 0.0836823360604087, dphi_il: -0.06709981295161137, dphi_k_st: -0.09675167398823539, dphi_a_st: -0.005412418258759351, dphi_a_sw: 0.0270256173707894, bias: -0.5449346691143775}
      swing_ankle: {phi_a_sw: -0.12484190650052161, dphi_a_sw: -0.09746103542185446, bias: 0.028454512900831425}
      hip_adduction: {phi_a_st: 0.2915259540068976, dphi_a_st: -0.05795954117316, phi_roll: 0.07659950431704236, phi_yaw: -0.07046275858948224, phi_add: 0.2352259519554271, dphi_roll: 0.1985522789397149, dphi_yaw: 0.1069942968728816, dphi_add: -0.018109537249975823, bias: 0.219122359614009}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8809679345135424, inter_leg: 0.9555443199250993, stance_knee: 0.9685664044655926, swing_knee: 0.8748978278787075, stance_ankle: 1.0533042055454884, swing_ankle: 0.9984013481569617, hip_adduction: 0.9239151555138754}
    pd_gains:
      upper_body: {kp: 36.92496939610369, kd: 1.1361987855900018}
      inter_leg: {kp: 28.122667558182147, kd: 0.32710962375773167}
      stance_knee: {kp: 39.66308137337034, kd: 1.2580650951630439}
      swing_knee: {kp: 2.7949148322668282, kd: 0.07496450134186458}
      stance_ankle: {kp: 34.374531640855864, kd: 0.3707127551517492}
      swing_ankle: {kp: 6.819165891956563, kd: 0.3034801356312612}
      hip_adduction: {kp: 15.372701069255843, kd: 1.0508129098960515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14217701469664867, phi_a_st: -0.4372591311382292, dphi_b: -0.059997075239000434, dphi_k_st: 0.15940806648021763, dphi_k_sw: -0.018168297388958206, dphi_a_st: 0.09033439190266673, bias: -0.414656673767809}
      inter_leg: {phi_t_st: 0.10730874150982674, phi_il: 0.1674912273248416, phi_k_st: 0.046841346196072775, phi_k_sw: -0.15504060993904345, phi_a_st: 0.23004873011121563, dphi_il: -0.36756916641561804, bias: 0.558075973123453}
      stance_knee: {phi_k_st: -0.10257398052912974, dphi_k_st: 0.21311299186510205, bias: 0.0753558367887312}
      swing_knee: {phi_k_sw: 0.22196477888573338, dphi_k_sw: 0.13093439444129315, bias: -0.25576310589747053}
      stance_ankle: {phi_b: -0.09997451340583238, phi_k_st: -0.03282593829530862, phi_a_st: 0.1320752913805903, phi_a_sw: 0.06994030237397947, dphi_t_st: 0.06111215850371279, dphi_il: -0.03348027083431151, dphi_k_st: -0.10803757922763073, dphi_a_st: -0.0007222556835998961, dphi_a_sw: 0.027835164432875165, bias: -0.5477400894104445}
      swing_ankle: {phi_a_sw: -0.12615740803799178, dphi_a_sw: -0.10303543193478344, bias: 0.0324417973805868}
      hip_adduction: {phi_a_st: 0.3051893857352612, dphi_a_st: -0.050113926073933904, phi_roll: 0.06743296423116596, phi_yaw: -0.05773081686451615, phi_add: 0.2152510248479974, dphi_roll: 0.19340747804210634, dphi_yaw: 0.08162099982046654, dphi_add: -0.017011684454743988, bias: 0.1912051711376167}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8980717036975672, inter_leg: 0.932566857792373, stance_knee: 0.9605515870315222, swing_knee: 0.8761731853865533, stance_ankle: 1.071856646271255, swing_ankle: 0.9637211662027563, hip_adduction: 0.9217441556690159}
    pd_gains:
      upper_body: {kp: 36.921263935944665, kd: 1.2139785236599971}
      inter_leg: {kp: 28.122914790068943, kd: 0.31502107321342576}
      stance_knee: {kp: 39.65067043405704, kd: 1.2426142978688186}
      swing_knee: {kp: 2.7983981121561867, kd: 0.08686235906186313}
      stance_ankle: {kp: 34.37918600274447, kd: 0.3564265343437069}
      swing_ankle: {kp: 6.803456049677665, kd: 0.29783446156574583}
      hip_adduction: {kp: 15.383848746255355, kd: 1.006514764047453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14188581456926821, phi_a_st: -0.45983902325108933, dphi_b: -0.04624272028543304, dphi_k_st: 0.14863548473245827, dphi_k_sw: -0.018595419738976944, dphi_a_st: 0.06341156386810563, bias: -0.4039876580595266}
      inter_leg: {phi_t_st: 0.09635528590625766, phi_il: 0.17133292727529106, phi_k_st: 0.05394452986715789, phi_k_sw: -0.14264145891507554, phi_a_st: 0.218973268840799, dphi_il: -0.3575899576362141, bias: 0.5538712588685732}
      stance_knee: {phi_k_st: -0.08480660999355134, dphi_k_st: 0.21412291495564476, bias: 0.06582184922923888}
      swing_knee: {phi_k_sw: 0.21787246605230362, dphi_k_sw: 0.1106124739620314, bias: -0.2396521671757902}
      stance_ankle: {phi_b: -0.05750162233261457, phi_k_st: -0.0007947926401466634, phi_a_st: 0.15267124963419595, phi_a_sw: 0.04418593459467941, dphi_t_st: 0.0750520107099498, dphi_il: -0.03809588126903919, dphi_k_st: -0.04495428604266738, dphi_a_st: -0.002467245042937955, dphi_a_sw: 0.0019066753927968801, bias: -0.5244525363057339}
      swing_ankle: {phi_a_sw: -0.1218854971729174, dphi_a_sw: -0.11374834142197886, bias: 0.0401586490952954}
      hip_adduction: {phi_a_st: 0.30604437613623797, dphi_a_st: -0.06171559456915278, phi_roll: 0.0871983325452631, phi_yaw: -0.08048869189346218, phi_add: 0.22996482321405237, dphi_roll: 0.19278862360233512, dphi_yaw: 0.05897057801586272, dphi_add: -0.015560723362640994, bias: 0.2274598350088375}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.88857159021684, inter_leg: 0.9377156402268741, stance_knee: 0.9467652121642548, swing_knee: 0.9101788264274651, stance_ankle: 1.07372591425058, swing_ankle: 0.9350083379203612, hip_adduction: 0.9384568194115555}
    pd_gains:
      upper_body: {kp: 36.92574842131173, kd: 1.1377050394021244}
      inter_leg: {kp: 28.122443975421916, kd: 0.31337033823607363}
      stance_knee: {kp: 39.71664617466527, kd: 1.2275292823032078}
      swing_knee: {kp: 2.7895499612732744, kd: 0.08482847169252204}
      stance_ankle: {kp: 34.33682815856615, kd: 0.34969292667531965}
      swing_ankle: {kp: 6.806226485831283, kd: 0.3015706577496555}
      hip_adduction: {kp: 15.374811802662819, kd: 1.0306212521059828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1494862866204818, phi_a_st: -0.44918804435554377, dphi_b: -0.06634804043704344, dphi_k_st: 0.1548187079676605, dphi_k_sw: 0.019507398449338686, dphi_a_st: 0.08627187587715054, bias: -0.41073572420627547}
      inter_leg: {phi_t_st: 0.09758630062575142, phi_il: 0.18002623892504924, phi_k_st: 0.034537961960055444, phi_k_sw: -0.15333451726011427, phi_a_st: 0.22408992045431422, dphi_il: -0.34914215249966535, bias: 0.5504578515439155}
      stance_knee: {phi_k_st: -0.10718681595577852, dphi_k_st: 0.22048950434445716, bias: 0.10421542892126767}
      swing_knee: {phi_k_sw: 0.1943409571740116, dphi_k_sw: 0.12309688814729429, bias: -0.20227117420131566}
      stance_ankle: {phi_b: -0.07569438758179459, phi_k_st: 4.0897836739491305e-05, phi_a_st: 0.15394908090865364, phi_a_sw: 0.08296633093083126, dphi_t_st: 0.05845795279289602, dphi_il: -0.05190357987940459, dphi_k_st: -0.09213593560457511, dphi_a_st: 0.02090807926351489, dphi_a_sw: 0.023785268292565078, bias: -0.5324405344204997}
      swing_ankle: {phi_a_sw: -0.0942573686610286, dphi_a_sw: -0.13296254355159995, bias: 0.03486156850247468}
      hip_adduction: {phi_a_st: 0.2979904107821314, dphi_a_st: -0.05934718251695079, phi_roll: 0.08783703697320741, phi_yaw: -0.06910407508539301, phi_add: 0.23626635897258905, dphi_roll: 0.18796123686213445, dphi_yaw: 0.039090754245899494, dphi_add: 0.006673920022384238, bias: 0.192546581578757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8922725865362096, inter_leg: 0.9224077027157893, stance_knee: 0.9678183693881452, swing_knee: 0.8933645281244326, stance_ankle: 1.070034380138521, swing_ankle: 1.006850937723858, hip_adduction: 0.9211962099771607}
    pd_gains:
      upper_body: {kp: 36.945012452099554, kd: 1.1337281130365418}
      inter_leg: {kp: 28.15092076703558, kd: 0.31692918872292364}
      stance_knee: {kp: 39.64870079778652, kd: 1.2571000960425278}
      swing_knee: {kp: 2.7919194401173657, kd: 0.07854190027961577}
      stance_ankle: {kp: 34.39675728374696, kd: 0.3501947511890986}
      swing_ankle: {kp: 6.817976949480143, kd: 0.31012256408675487}
      hip_adduction: {kp: 15.380882830379509, kd: 1.0544273752660065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15664311938510736, phi_a_st: -0.45977075590805977, dphi_b: -0.07646366306073811, dphi_k_st: 0.18234841530541027, dphi_k_sw: -0.017739271594246125, dphi_a_st: 0.05650833538316921, bias: -0.4173413403092839}
      inter_leg: {phi_t_st: 0.10493934233913053, phi_il: 0.17242038486654648, phi_k_st: 0.04716850651932986, phi_k_sw: -0.14104323238143904, phi_a_st: 0.22339465541641967, dphi_il: -0.36721108149752824, bias: 0.5484542802797931}
      stance_knee: {phi_k_st: -0.09370836109753353, dphi_k_st: 0.21294565442356, bias: 0.09282131046726569}
      swing_knee: {phi_k_sw: 0.20205102739276035, dphi_k_sw: 0.12737026257187448, bias: -0.20663357284515782}
      stance_ankle: {phi_b: -0.09564494720095118, phi_k_st: -0.032796921032598694, phi_a_st: 0.13325672203065952, phi_a_sw: 0.07831510257379964, dphi_t_st: 0.07303879992669858, dphi_il: -0.0706585930080288, dphi_k_st: -0.09025136392411508, dphi_a_st: -0.027260812587817842, dphi_a_sw: 0.033450908696433065, bias: -0.5199157542605299}
      swing_ankle: {phi_a_sw: -0.12082501824706895, dphi_a_sw: -0.1349124956113298, bias: 0.030109683872330824}
      hip_adduction: {phi_a_st: 0.3123620888279217, dphi_a_st: -0.05942886785219721, phi_roll: 0.09677288975428672, phi_yaw: -0.06934273911563091, phi_add: 0.23471328736910507, dphi_roll: 0.19457968982393706, dphi_yaw: 0.07294122633686285, dphi_add: -0.0031367088434148455, bias: 0.21615260773218473}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8883484674451887, inter_leg: 0.9023433678364282, stance_knee: 0.975215778394372, swing_knee: 0.866394774703742, stance_ankle: 1.0621421328001033, swing_ankle: 1.0013890165208457, hip_adduction: 0.9368805407366779}
    pd_gains:
      upper_body: {kp: 36.94894032312617, kd: 1.143515482687933}
      inter_leg: {kp: 28.12226647291226, kd: 0.29036874882829194}
      stance_knee: {kp: 39.67565622991848, kd: 1.2310570900778766}
      swing_knee: {kp: 2.814886768134524, kd: 0.07911835716453541}
      stance_ankle: {kp: 34.371130083584184, kd: 0.3891496546214244}
      swing_ankle: {kp: 6.805525543977553, kd: 0.30677175700111453}
      hip_adduction: {kp: 15.363225667076629, kd: 1.0441107892344499}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14902671496081585, phi_a_st: -0.4530537457062345, dphi_b: -0.04828000924621201, dphi_k_st: 0.17052172790535958, dphi_k_sw: 0.011205717673421562, dphi_a_st: 0.10848623560606335, bias: -0.42507782998481547}
      inter_leg: {phi_t_st: 0.09195022765511168, phi_il: 0.16894400061909626, phi_k_st: 0.04013716524021925, phi_k_sw: -0.14232023028770294, phi_a_st: 0.2024096246838139, dphi_il: -0.3572595225935121, bias: 0.5679635219061705}
      stance_knee: {phi_k_st: -0.1067152903491686, dphi_k_st: 0.2452706617396851, bias: 0.09951120015037555}
      swing_knee: {phi_k_sw: 0.1946157170587247, dphi_k_sw: 0.11820432524423982, bias: -0.20806791199538888}
      stance_ankle: {phi_b: -0.07383933674862989, phi_k_st: -0.007407416201354579, phi_a_st: 0.14743705987987502, phi_a_sw: 0.025782973897485177, dphi_t_st: 0.031266854669152674, dphi_il: -0.07291762329025948, dphi_k_st: -0.09906173788676503, dphi_a_st: -0.022156397996501306, dphi_a_sw: 0.03575057703779798, bias: -0.5485560291735216}
      swing_ankle: {phi_a_sw: -0.07617993005861376, dphi_a_sw: -0.13109933598404605, bias: 0.010919384781121868}
      hip_adduction: {phi_a_st: 0.30123654571427816, dphi_a_st: -0.05406709129988488, phi_roll: 0.08972417323199594, phi_yaw: -0.09024040413631561, phi_add: 0.23367763542901052, dphi_roll: 0.2021105171661056, dphi_yaw: 0.04516917091386724, dphi_add: -0.005778323723820019, bias: 0.22078189054737335}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8848529265949368, inter_leg: 0.9475597258390734, stance_knee: 0.9358805428446191, swing_knee: 0.8768405391585232, stance_ankle: 1.0637667806649587, swing_ankle: 0.9681186604945093, hip_adduction: 0.9270940693704427}
    pd_gains:
      upper_body: {kp: 36.93475178473248, kd: 1.1387769586762315}
      inter_leg: {kp: 28.127587889316445, kd: 0.3468238720185855}
      stance_knee: {kp: 39.63856133826927, kd: 1.2729246592283323}
      swing_knee: {kp: 2.8199126635151277, kd: 0.07767791681616798}
      stance_ankle: {kp: 34.38054381155968, kd: 0.34144465916263217}
      swing_ankle: {kp: 6.835702224147773, kd: 0.3215990772782203}
      hip_adduction: {kp: 15.381767290820218, kd: 1.0353019881139056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1623683935896954, phi_a_st: -0.4444270720540981, dphi_b: -0.04650460090027359, dphi_k_st: 0.1564713544907365, dphi_k_sw: -0.027879637650100604, dphi_a_st: 0.052102947359334906, bias: -0.41386952146661593}
      inter_leg: {phi_t_st: 0.09300535642679097, phi_il: 0.1569901729515551, phi_k_st: 0.030749836057471544, phi_k_sw: -0.13129342018227966, phi_a_st: 0.21448460123775884, dphi_il: -0.3684801961622124, bias: 0.5555455057039698}
      stance_knee: {phi_k_st: -0.10186155406349454, dphi_k_st: 0.22008622406073633, bias: 0.11030426502066404}
      swing_knee: {phi_k_sw: 0.19801943866718844, dphi_k_sw: 0.12128750040524815, bias: -0.1964066303258231}
      stance_ankle: {phi_b: -0.07977724477166734, phi_k_st: -0.019863350299781257, phi_a_st: 0.12941363789525534, phi_a_sw: 0.031544395343900564, dphi_t_st: 0.06913587267899621, dphi_il: -0.07244185260943842, dphi_k_st: -0.11529190304878692, dphi_a_st: -0.005875548611267409, dphi_a_sw: 0.023142686718719253, bias: -0.5468035141951503}
      swing_ankle: {phi_a_sw: -0.07448982113432655, dphi_a_sw: -0.12818816753829723, bias: 0.028899318611271537}
      hip_adduction: {phi_a_st: 0.2975722510353546, dphi_a_st: -0.0581297106998367, phi_roll: 0.08602389925793516, phi_yaw: -0.07666231830904968, phi_add: 0.2230419943194654, dphi_roll: 0.1919276741521783, dphi_yaw: 0.10175498675192078, dphi_add: 0.013083288502858656, bias: 0.21490290618648927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277927811860449, inter_leg: 0.9285096925899131, stance_knee: 0.9444214573433183, swing_knee: 0.8747587987493403, stance_ankle: 1.0743883279606001, swing_ankle: 1.014710809054832, hip_adduction: 0.9390770880588345}
    pd_gains:
      upper_body: {kp: 36.9443080000167, kd: 1.1410229668007856}
      inter_leg: {kp: 28.133561588892164, kd: 0.3541129087101618}
      stance_knee: {kp: 39.66648902622463, kd: 1.2369494923775892}
      swing_knee: {kp: 2.814043038115671, kd: 0.0675857969264321}
      stance_ankle: {kp: 34.38374560599229, kd: 0.38328425369380353}
      swing_ankle: {kp: 6.810287609734374, kd: 0.3180080807563285}
      hip_adduction: {kp: 15.38250647700651, kd: 1.057543260610641}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15279542677317504, phi_a_st: -0.47550890611439156, dphi_b: -0.05003894306969482, dphi_k_st: 0.15073105996467026, dphi_k_sw: -0.0033340377908929594, dphi_a_st: 0.05525099721000326, bias: -0.3988295100249997}
      inter_leg: {phi_t_st: 0.0923002383062468, phi_il: 0.16568569110447398, phi_k_st: 0.05347288221494886, phi_k_sw: -0.14114703473759274, phi_a_st: 0.2210344978519345, dphi_il: -0.3611678850709367, bias: 0.574907829717076}
      stance_knee: {phi_k_st: -0.11035109855750996, dphi_k_st: 0.24805593975709883, bias: 0.05933739443445172}
      swing_knee: {phi_k_sw: 0.2021291143673405, dphi_k_sw: 0.11427842242191155, bias: -0.24905196851715342}
      stance_ankle: {phi_b: -0.06280215912865444, phi_k_st: -0.029113713456855133, phi_a_st: 0.13311487174081352, phi_a_sw: 0.037396767070714175, dphi_t_st: 0.043858124529287064, dphi_il: -0.04136817381797177, dphi_k_st: -0.0831583218660065, dphi_a_st: -0.008680738764398604, dphi_a_sw: 0.04962229768922606, bias: -0.5558927246283595}
      swing_ankle: {phi_a_sw: -0.10076827919956415, dphi_a_sw: -0.1178400580952198, bias: 0.027739114076959358}
      hip_adduction: {phi_a_st: 0.30562893484622616, dphi_a_st: -0.05277180642543998, phi_roll: 0.09973143495986593, phi_yaw: -0.08250247028274238, phi_add: 0.24267141589741098, dphi_roll: 0.19961128171408207, dphi_yaw: 0.11004354096414153, dphi_add: 0.004241477502977434, bias: 0.1881860475924511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8736211055048462, inter_leg: 0.9703180832666993, stance_knee: 0.9447149517666369, swing_knee: 0.8875963850373696, stance_ankle: 1.0572715490442914, swing_ankle: 0.958799246086168, hip_adduction: 0.9190717146958745}
    pd_gains:
      upper_body: {kp: 36.922776275701246, kd: 1.1459487316401924}
      inter_leg: {kp: 28.127568839409232, kd: 0.3115781667172688}
      stance_knee: {kp: 39.6475678066128, kd: 1.2390846718200172}
      swing_knee: {kp: 2.810627911431334, kd: 0.08072648380103083}
      stance_ankle: {kp: 34.377451166905786, kd: 0.3713218954737198}
      swing_ankle: {kp: 6.835063578797875, kd: 0.31154112227852016}
      hip_adduction: {kp: 15.374518178305097, kd: 1.0247121526622334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15191462356652466, phi_a_st: -0.4418675767428182, dphi_b: -0.05517730215842848, dphi_k_st: 0.14604614746254974, dphi_k_sw: -0.026334503314127247, dphi_a_st: 0.045332227961963394, bias: -0.4095840199777382}
      inter_leg: {phi_t_st: 0.09758823471278588, phi_il: 0.16540916452512178, phi_k_st: 0.02593065887228521, phi_k_sw: -0.13687532332737556, phi_a_st: 0.21142669633717318, dphi_il: -0.3693746464569759, bias: 0.5518464837852716}
      stance_knee: {phi_k_st: -0.09745699580558544, dphi_k_st: 0.23314070448589, bias: 0.07846219816900873}
      swing_knee: {phi_k_sw: 0.19165086993099528, dphi_k_sw: 0.1268191197872292, bias: -0.2063798977126851}
      stance_ankle: {phi_b: -0.06669783466435511, phi_k_st: -0.005805351814650041, phi_a_st: 0.1314298752383478, phi_a_sw: 0.027732243406027368, dphi_t_st: 0.04315744673928677, dphi_il: -0.06844526501962353, dphi_k_st: -0.12263785886436271, dphi_a_st: 0.006021161134822135, dphi_a_sw: 0.029893270371970808, bias: -0.5256546242074513}
      swing_ankle: {phi_a_sw: -0.11848914547304099, dphi_a_sw: -0.12567842100252455, bias: 0.032549084620313015}
      hip_adduction: {phi_a_st: 0.28892065184796134, dphi_a_st: -0.062420646684932225, phi_roll: 0.09349625856161689, phi_yaw: -0.08028422664940035, phi_add: 0.2386819998453019, dphi_roll: 0.19823055718615787, dphi_yaw: 0.10457070701156772, dphi_add: 0.01666350118979415, bias: 0.21464457035443843}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267634520927402, inter_leg: 0.9830289351292562, stance_knee: 0.9539828837976735, swing_knee: 0.8780329480226272, stance_ankle: 1.058115626841759, swing_ankle: 0.9604659434787042, hip_adduction: 0.9265010494464869}
    pd_gains:
      upper_body: {kp: 36.92569895766189, kd: 1.2284110473145458}
      inter_leg: {kp: 28.128187820837535, kd: 0.3514397848743316}
      stance_knee: {kp: 39.646479438967, kd: 1.2437839390958085}
      swing_knee: {kp: 2.797764119051243, kd: 0.07664402632982709}
      stance_ankle: {kp: 34.37360107966391, kd: 0.35003607552109656}
      swing_ankle: {kp: 6.8259300462934585, kd: 0.3068948327374396}
      hip_adduction: {kp: 15.371054164641349, kd: 1.0363594424868448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15904309709689568, phi_a_st: -0.43905070272660635, dphi_b: -0.04882936044051001, dphi_k_st: 0.14632156117349066, dphi_k_sw: -0.02538763820877961, dphi_a_st: 0.09986958865733048, bias: -0.4151914683241724}
      inter_leg: {phi_t_st: 0.08588969413853241, phi_il: 0.18770669607667292, phi_k_st: 0.024488138385857172, phi_k_sw: -0.14277587722232782, phi_a_st: 0.21850139826956003, dphi_il: -0.3636262863665639, bias: 0.5561993706473398}
      stance_knee: {phi_k_st: -0.09591780983773546, dphi_k_st: 0.22022916870114093, bias: 0.11502136179860666}
      swing_knee: {phi_k_sw: 0.19478760465393827, dphi_k_sw: 0.12178027774971963, bias: -0.24918082405028927}
      stance_ankle: {phi_b: -0.07025603588919796, phi_k_st: -0.030693256436466494, phi_a_st: 0.13121217119570283, phi_a_sw: 0.024031586266496124, dphi_t_st: 0.07423257253471556, dphi_il: -0.03267214842870903, dphi_k_st: -0.12179582446870674, dphi_a_st: -0.009650407088464869, dphi_a_sw: 0.03663454583741361, bias: -0.5470882498450601}
      swing_ankle: {phi_a_sw: -0.12292559414229978, dphi_a_sw: -0.12693956420654007, bias: 0.004302268566147068}
      hip_adduction: {phi_a_st: 0.29841497342881784, dphi_a_st: -0.05048863074823875, phi_roll: 0.0813127189193597, phi_yaw: -0.06376059830995191, phi_add: 0.2232417218885175, dphi_roll: 0.2261683602715976, dphi_yaw: 0.10308720259205242, dphi_add: 0.021571265794498844, bias: 0.20812898058143875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8890538750358389, inter_leg: 0.9174911830300965, stance_knee: 0.9524159069758069, swing_knee: 0.8937802821702234, stance_ankle: 1.0722395360145178, swing_ankle: 0.9605699303851591, hip_adduction: 0.9403589844336295}
    pd_gains:
      upper_body: {kp: 36.95777622397767, kd: 1.1369690820142127}
      inter_leg: {kp: 28.15213607701681, kd: 0.31655274931932464}
      stance_knee: {kp: 39.70402546513057, kd: 1.2261419861622014}
      swing_knee: {kp: 2.806064187616434, kd: 0.07364103855097195}
      stance_ankle: {kp: 34.38231611080942, kd: 0.3474700770796405}
      swing_ankle: {kp: 6.807557948961847, kd: 0.3139594424886665}
      hip_adduction: {kp: 15.370667014079672, kd: 1.0462260346197176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1537963454642766, phi_a_st: -0.45132264582475157, dphi_b: -0.08162790148069862, dphi_k_st: 0.1859386985903623, dphi_k_sw: 0.016337891096370984, dphi_a_st: 0.07835708300278121, bias: -0.4146309869065096}
      inter_leg: {phi_t_st: 0.10476100535167708, phi_il: 0.17028166602655662, phi_k_st: 0.049950388542806964, phi_k_sw: -0.1439259891411919, phi_a_st: 0.22233972727435714, dphi_il: -0.34974811195988753, bias: 0.546254827333767}
      stance_knee: {phi_k_st: -0.09070994093363688, dphi_k_st: 0.22380305020843733, bias: 0.09355413743803188}
      swing_knee: {phi_k_sw: 0.2043008240917825, dphi_k_sw: 0.14083148220125355, bias: -0.20700216985420145}
      stance_ankle: {phi_b: -0.06226496126073001, phi_k_st: -0.030443802783876796, phi_a_st: 0.1371440362978902, phi_a_sw: 0.0783636676896553, dphi_t_st: 0.03512636306613302, dphi_il: -0.07409583976737057, dphi_k_st: -0.09285247288131726, dphi_a_st: -0.025003588130109635, dphi_a_sw: 0.027989314645835088, bias: -0.5155360448571228}
      swing_ankle: {phi_a_sw: -0.11093014258488115, dphi_a_sw: -0.1330023632905269, bias: 0.024580581739158048}
      hip_adduction: {phi_a_st: 0.3139479221181981, dphi_a_st: -0.07637772999041356, phi_roll: 0.09459886229584369, phi_yaw: -0.07817957647030681, phi_add: 0.26444716759246334, dphi_roll: 0.21181565968984034, dphi_yaw: 0.07174843821346036, dphi_add: -0.007920944542311764, bias: 0.20764498237677503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.88386124267488, inter_leg: 0.9213041497923931, stance_knee: 0.9513571970508659, swing_knee: 0.8934341861270504, stance_ankle: 1.0618505223422938, swing_ankle: 0.9660955247997138, hip_adduction: 0.9230803706903576}
    pd_gains:
      upper_body: {kp: 36.9632804786035, kd: 1.1347925655707198}
      inter_leg: {kp: 28.122959408488313, kd: 0.33242970707554564}
      stance_knee: {kp: 39.69490231542196, kd: 1.241994949665279}
      swing_knee: {kp: 2.8004192658405143, kd: 0.08484866488066578}
      stance_ankle: {kp: 34.39250013815839, kd: 0.35585450768232507}
      swing_ankle: {kp: 6.812606756155463, kd: 0.3150653608877651}
      hip_adduction: {kp: 15.364046367585749, kd: 1.0381208105043664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1531829254034079, phi_a_st: -0.46235335081585244, dphi_b: -0.08008953880187061, dphi_k_st: 0.18472451568777543, dphi_k_sw: 0.016573548175211658, dphi_a_st: 0.09756539794666634, bias: -0.4213242454111129}
      inter_leg: {phi_t_st: 0.08795860472759955, phi_il: 0.15597313885299732, phi_k_st: 0.043884857725990954, phi_k_sw: -0.14670556872714569, phi_a_st: 0.20429359487837678, dphi_il: -0.37451931325280985, bias: 0.5640665939645608}
      stance_knee: {phi_k_st: -0.09105153728013227, dphi_k_st: 0.21426576794288082, bias: 0.09825422748203208}
      swing_knee: {phi_k_sw: 0.197825204702941, dphi_k_sw: 0.14130192223643304, bias: -0.19363154414001818}
      stance_ankle: {phi_b: -0.07843782807123255, phi_k_st: -0.0054496288226748265, phi_a_st: 0.1434426624792479, phi_a_sw: 0.07875342241412159, dphi_t_st: 0.0424148118623666, dphi_il: -0.07031676433216773, dphi_k_st: -0.09530681123121978, dphi_a_st: 0.014318552824054693, dphi_a_sw: 0.030985282669101125, bias: -0.5373927609614558}
      swing_ankle: {phi_a_sw: -0.11769110277895091, dphi_a_sw: -0.1382312378813301, bias: 0.01790181238187994}
      hip_adduction: {phi_a_st: 0.3095018175200494, dphi_a_st: -0.06889385523018371, phi_roll: 0.08903629611997432, phi_yaw: -0.07857756399198484, phi_add: 0.2357959532708251, dphi_roll: 0.22051579145486702, dphi_yaw: 0.10766723693765233, dphi_add: 0.0032966317369975177, bias: 0.2002384138412208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203476420464228, inter_leg: 0.9154983653550108, stance_knee: 0.9599478402880034, swing_knee: 0.8790408981082448, stance_ankle: 1.045347136302758, swing_ankle: 0.9810560340319217, hip_adduction: 0.9195606294809482}
    pd_gains:
      upper_body: {kp: 36.95118640264971, kd: 1.122685799624891}
      inter_leg: {kp: 28.122769363852857, kd: 0.29634289057171836}
      stance_knee: {kp: 39.648696202458005, kd: 1.2226683387532458}
      swing_knee: {kp: 2.8123579043377287, kd: 0.08615399672395226}
      stance_ankle: {kp: 34.35962148058832, kd: 0.35826158306071954}
      swing_ankle: {kp: 6.795653848530343, kd: 0.2900082886692648}
      hip_adduction: {kp: 15.407440399706525, kd: 1.019052153579712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1590608812782678, phi_a_st: -0.4548936845632402, dphi_b: -0.04715855901330207, dphi_k_st: 0.15356369301413264, dphi_k_sw: 0.005714894502598578, dphi_a_st: 0.07729760345747895, bias: -0.42241857515550957}
      inter_leg: {phi_t_st: 0.09385034865820335, phi_il: 0.181605151701408, phi_k_st: 0.04972728759939566, phi_k_sw: -0.14445785225439797, phi_a_st: 0.21258732850770545, dphi_il: -0.341844277022993, bias: 0.540784399127356}
      stance_knee: {phi_k_st: -0.0884543468847745, dphi_k_st: 0.20846814865903415, bias: 0.07768909280152408}
      swing_knee: {phi_k_sw: 0.21874935852947291, dphi_k_sw: 0.1204818294044516, bias: -0.2461051856001841}
      stance_ankle: {phi_b: -0.05535259106505237, phi_k_st: -0.0055892427221586796, phi_a_st: 0.12939486941784717, phi_a_sw: 0.033753055341618064, dphi_t_st: 0.025405294119731935, dphi_il: -0.034602308324930255, dphi_k_st: -0.043157430303139004, dphi_a_st: -0.009068306857035212, dphi_a_sw: 0.031407845426245376, bias: -0.5284907417678405}
      swing_ankle: {phi_a_sw: -0.10229120025426003, dphi_a_sw: -0.09749295259439943, bias: 0.026619630955483982}
      hip_adduction: {phi_a_st: 0.3187896772862408, dphi_a_st: -0.016316150951733464, phi_roll: 0.10051133425744523, phi_yaw: -0.06871570735708482, phi_add: 0.2453274146468672, dphi_roll: 0.19912358457427573, dphi_yaw: 0.10412526236622742, dphi_add: 0.031047903496426964, bias: 0.19998325342499523}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203476420464228, inter_leg: 0.9154983653550108, stance_knee: 0.92794570031, swing_knee: 0.8839040892637265, stance_ankle: 1.0641027870170057, swing_ankle: 1.0163827082131032, hip_adduction: 0.9417753223671523}
    pd_gains:
      upper_body: {kp: 36.935599130541895, kd: 1.1512503103058473}
      inter_leg: {kp: 28.122769363852857, kd: 0.3141867109847466}
      stance_knee: {kp: 39.721070790397704, kd: 1.2302063824512035}
      swing_knee: {kp: 2.8123579043377287, kd: 0.09495591348790784}
      stance_ankle: {kp: 34.36761555619185, kd: 0.35304376174146185}
      swing_ankle: {kp: 6.833116328177938, kd: 0.306790702582921}
      hip_adduction: {kp: 15.361422855608646, kd: 1.0533181905947366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1590608812782678, phi_a_st: -0.4812836781781247, dphi_b: -0.04715855901330207, dphi_k_st: 0.17063911717372351, dphi_k_sw: 0.02136881098412387, dphi_a_st: 0.07729760345747895, bias: -0.42241857515550957}
      inter_leg: {phi_t_st: 0.08808666132431557, phi_il: 0.181605151701408, phi_k_st: 0.04972728759939566, phi_k_sw: -0.12048379800659129, phi_a_st: 0.22219978833019782, dphi_il: -0.365132422382008, bias: 0.540784399127356}
      stance_knee: {phi_k_st: -0.0742588293194956, dphi_k_st: 0.20846814865903415, bias: 0.07768909280152408}
      swing_knee: {phi_k_sw: 0.21484770458205052, dphi_k_sw: 0.1204818294044516, bias: -0.2461051856001841}
      stance_ankle: {phi_b: -0.05535259106505237, phi_k_st: -0.020939471161263053, phi_a_st: 0.12939486941784717, phi_a_sw: 0.044146950577143636, dphi_t_st: 0.025405294119731935, dphi_il: -0.07131858811061434, dphi_k_st: -0.0993841887938049, dphi_a_st: -0.02863027609355763, dphi_a_sw: 0.0177392040635825, bias: -0.5284907417678405}
      swing_ankle: {phi_a_sw: -0.07092339867870602, dphi_a_sw: -0.11030009349696832, bias: 0.003132978862877639}
      hip_adduction: {phi_a_st: 0.29350563345935743, dphi_a_st: -0.056889107656285326, phi_roll: 0.07903865383237588, phi_yaw: -0.08404583302614489, phi_add: 0.22129332799748144, dphi_roll: 0.2097190806247882, dphi_yaw: 0.10412526236622742, dphi_add: 0.011574483448902606, bias: 0.19998325342499523}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8852335460083258, inter_leg: 0.9556130209612832, stance_knee: 0.9572068909207399, swing_knee: 0.8747972753461866, stance_ankle: 1.07841458544611, swing_ankle: 0.9753509141171546, hip_adduction: 0.9369967394148363}
    pd_gains:
      upper_body: {kp: 36.93273553291049, kd: 1.1473677799107622}
      inter_leg: {kp: 28.127533097952625, kd: 0.325353152344951}
      stance_knee: {kp: 39.644104277677066, kd: 1.2357819546202247}
      swing_knee: {kp: 2.7939543855046063, kd: 0.10115070682267127}
      stance_ankle: {kp: 34.37261446793067, kd: 0.36022550794710245}
      swing_ankle: {kp: 6.8328912329732026, kd: 0.3217230431997759}
      hip_adduction: {kp: 15.382191118577431, kd: 1.0415450486507611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14688168149926786, phi_a_st: -0.46052360492711236, dphi_b: -0.030413814905898617, dphi_k_st: 0.15005016867404347, dphi_k_sw: -0.022699127571936924, dphi_a_st: 0.09852951233064207, bias: -0.4353423747299594}
      inter_leg: {phi_t_st: 0.10141548043949017, phi_il: 0.16966925702044636, phi_k_st: 0.04680188328685151, phi_k_sw: -0.16022758332110196, phi_a_st: 0.2194723143075824, dphi_il: -0.3574774559456257, bias: 0.5660632044756937}
      stance_knee: {phi_k_st: -0.09502234251515747, dphi_k_st: 0.22118094414356243, bias: 0.08118142408945404}
      swing_knee: {phi_k_sw: 0.20124845910568362, dphi_k_sw: 0.10945001319561011, bias: -0.21084194281729904}
      stance_ankle: {phi_b: -0.08995400295416399, phi_k_st: -0.020818081328855917, phi_a_st: 0.12949197246561192, phi_a_sw: 0.04117687992341168, dphi_t_st: 0.06321618736626398, dphi_il: -0.062384551513277306, dphi_k_st: -0.06653577728267836, dphi_a_st: -0.012673218720817208, dphi_a_sw: 0.01641988388199022, bias: -0.5403350164163484}
      swing_ankle: {phi_a_sw: -0.11948227982347062, dphi_a_sw: -0.11327161973243662, bias: 0.055718511860124026}
      hip_adduction: {phi_a_st: 0.29431443246677946, dphi_a_st: -0.055597467242289485, phi_roll: 0.11383962696332617, phi_yaw: -0.06037625126708877, phi_add: 0.24166239392580527, dphi_roll: 0.21123620433086335, dphi_yaw: 0.06317253076258163, dphi_add: -0.012070892048898274, bias: 0.20087099125091956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.886713565567919, inter_leg: 0.9409482266895344, stance_knee: 0.9493941131561, swing_knee: 0.8933645281244326, stance_ankle: 1.0561061814123829, swing_ankle: 1.0191399728726358, hip_adduction: 0.9321646557766127}
    pd_gains:
      upper_body: {kp: 36.922009278924186, kd: 1.1304711566572416}
      inter_leg: {kp: 28.15092076703558, kd: 0.33607805747553654}
      stance_knee: {kp: 39.66525812889615, kd: 1.2297615579930345}
      swing_knee: {kp: 2.8212411951250655, kd: 0.08584430442543775}
      stance_ankle: {kp: 34.372696539516525, kd: 0.3863823271516818}
      swing_ankle: {kp: 6.8128522859859775, kd: 0.2574330815048408}
      hip_adduction: {kp: 15.367830876607828, kd: 1.0333460092508706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16451164994337886, phi_a_st: -0.43904549637631146, dphi_b: -0.038434218838031005, dphi_k_st: 0.1523706145463821, dphi_k_sw: 0.016782233683386286, dphi_a_st: 0.052823629777395326, bias: -0.4117906817223834}
      inter_leg: {phi_t_st: 0.10493934233913053, phi_il: 0.16660403829232875, phi_k_st: 0.030264405016910138, phi_k_sw: -0.12993316373627517, phi_a_st: 0.21133354746628333, dphi_il: -0.377680623597421, bias: 0.5743113365708732}
      stance_knee: {phi_k_st: -0.08518893656424324, dphi_k_st: 0.21239566496969448, bias: 0.0897864362578043}
      swing_knee: {phi_k_sw: 0.2204402598686489, dphi_k_sw: 0.1391942529619304, bias: -0.22951291772765112}
      stance_ankle: {phi_b: -0.09244762114889045, phi_k_st: -0.029662058593922114, phi_a_st: 0.13908836499026178, phi_a_sw: 0.10934478921280649, dphi_t_st: 0.03470351140789844, dphi_il: -0.0714836833153183, dphi_k_st: -0.10921825613615628, dphi_a_st: 0.02903458152864204, dphi_a_sw: 0.024017431109632698, bias: -0.5470377560862911}
      swing_ankle: {phi_a_sw: -0.09487904459314891, dphi_a_sw: -0.1323225066275769, bias: 0.0463773004940316}
      hip_adduction: {phi_a_st: 0.3123620888279217, dphi_a_st: -0.017651352171571297, phi_roll: 0.0974135811914862, phi_yaw: -0.06847188360825332, phi_add: 0.2373270753023635, dphi_roll: 0.21659790403493734, dphi_yaw: 0.015805089200281806, dphi_add: 0.007130341880120716, bias: 0.22988132614037948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157268505557202, inter_leg: 0.9220997668822936, stance_knee: 0.9580977720715829, swing_knee: 0.8621311314594702, stance_ankle: 1.067365738610127, swing_ankle: 1.0137258206887798, hip_adduction: 0.940133176241647}
    pd_gains:
      upper_body: {kp: 36.92443495092777, kd: 1.2124970384677065}
      inter_leg: {kp: 28.124760900912246, kd: 0.32970228488095976}
      stance_knee: {kp: 39.66667814779445, kd: 1.237792493484893}
      swing_knee: {kp: 2.811759531485394, kd: 0.08256224474924471}
      stance_ankle: {kp: 34.39674642888809, kd: 0.36186306799183077}
      swing_ankle: {kp: 6.817086933539839, kd: 0.30783506677232664}
      hip_adduction: {kp: 15.3412832701454, kd: 1.0376910388438576}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16193486069941082, phi_a_st: -0.4389909860652882, dphi_b: -0.03899056086184389, dphi_k_st: 0.14978406814843886, dphi_k_sw: 0.014879510884464691, dphi_a_st: 0.04492537327512309, bias: -0.4008257707862143}
      inter_leg: {phi_t_st: 0.13117862691952745, phi_il: 0.15031004555862337, phi_k_st: 0.050664920489306715, phi_k_sw: -0.12299784630629323, phi_a_st: 0.21151212844856326, dphi_il: -0.34937879511986514, bias: 0.5765590089302755}
      stance_knee: {phi_k_st: -0.08856456334808573, dphi_k_st: 0.2317216543074186, bias: 0.08783214275881546}
      swing_knee: {phi_k_sw: 0.21346594392090995, dphi_k_sw: 0.11264201920246872, bias: -0.2533054772115057}
      stance_ankle: {phi_b: -0.07727647162645046, phi_k_st: -0.02080699752954771, phi_a_st: 0.12593078232272883, phi_a_sw: 0.050027798856556414, dphi_t_st: 0.04924645267398356, dphi_il: -0.039194667472969666, dphi_k_st: -0.10117292146917546, dphi_a_st: 0.0362429820655304, dphi_a_sw: 0.028642264730762253, bias: -0.525731332524041}
      swing_ankle: {phi_a_sw: -0.1135629335004883, dphi_a_sw: -0.1118028425871867, bias: 0.05373214018639419}
      hip_adduction: {phi_a_st: 0.3017513460497168, dphi_a_st: -0.017144296682988062, phi_roll: 0.0892269416316178, phi_yaw: -0.08092772691427119, phi_add: 0.2450748949781626, dphi_roll: 0.21657565022523267, dphi_yaw: 0.01797102542308942, dphi_add: -0.011603485294149986, bias: 0.19668538934591445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8896750506786743, inter_leg: 0.928005505096661, stance_knee: 0.9549481636564523, swing_knee: 0.8729434294370552, stance_ankle: 1.066577544344738, swing_ankle: 1.0148698557218883, hip_adduction: 0.990917401553193}
    pd_gains:
      upper_body: {kp: 36.91907217637022, kd: 1.1447930285696166}
      inter_leg: {kp: 28.1288938453507, kd: 0.23141845473883121}
      stance_knee: {kp: 39.66276680384127, kd: 1.2504188089386548}
      swing_knee: {kp: 2.7940313257031035, kd: 0.09779900213292313}
      stance_ankle: {kp: 34.36697140689569, kd: 0.35840734949233194}
      swing_ankle: {kp: 6.828884448805411, kd: 0.2645595517884014}
      hip_adduction: {kp: 15.390183090216112, kd: 1.046098650566076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14584928666007876, phi_a_st: -0.44813133405886046, dphi_b: -0.037090359441075145, dphi_k_st: 0.17590821682220562, dphi_k_sw: -0.008548061405069871, dphi_a_st: 0.09263281430296648, bias: -0.4163654134084359}
      inter_leg: {phi_t_st: 0.09962400846692986, phi_il: 0.13049378827455108, phi_k_st: 0.04468126869332191, phi_k_sw: -0.15826968127486618, phi_a_st: 0.2398888972896513, dphi_il: -0.3635166478227714, bias: 0.5633475726667945}
      stance_knee: {phi_k_st: -0.10160494752142489, dphi_k_st: 0.2192080346102723, bias: 0.0797148312398647}
      swing_knee: {phi_k_sw: 0.2026930692304166, dphi_k_sw: 0.13165564085295592, bias: -0.2135264814923968}
      stance_ankle: {phi_b: -0.09374707605687346, phi_k_st: -0.02324133966859835, phi_a_st: 0.13369399513630081, phi_a_sw: 0.03520076015410216, dphi_t_st: 0.04590274082209418, dphi_il: -0.07529114465844514, dphi_k_st: -0.07297829166104011, dphi_a_st: -0.0006364466484948539, dphi_a_sw: 0.030141080129423698, bias: -0.5415632714870148}
      swing_ankle: {phi_a_sw: -0.12612103884768983, dphi_a_sw: -0.12832036600885074, bias: 0.034372173716722215}
      hip_adduction: {phi_a_st: 0.29623355246421873, dphi_a_st: -0.06952070926863518, phi_roll: 0.08370645817800461, phi_yaw: -0.06653343687493228, phi_add: 0.23655480627761008, dphi_roll: 0.21534585960955815, dphi_yaw: 0.018300052639898187, dphi_add: -0.007947518826001171, bias: 0.21953985551156627}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9079570829705206, inter_leg: 0.9277959065457092, stance_knee: 0.9656334193796953, swing_knee: 0.8796721918769078, stance_ankle: 1.0638398775152267, swing_ankle: 0.9732439173769679, hip_adduction: 0.9230465029245389}
    pd_gains:
      upper_body: {kp: 36.9463217309119, kd: 1.2342402267347887}
      inter_leg: {kp: 28.14145312777063, kd: 0.29635210222536595}
      stance_knee: {kp: 39.649882842380556, kd: 1.2285353047274952}
      swing_knee: {kp: 2.804893171127092, kd: 0.06911578216799391}
      stance_ankle: {kp: 34.3634594061128, kd: 0.3552967176525851}
      swing_ankle: {kp: 6.7642735733967685, kd: 0.2867255487581235}
      hip_adduction: {kp: 15.403075507645969, kd: 1.0066766414582717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13165027937504642, phi_a_st: -0.45201080370604474, dphi_b: -0.04655888090835466, dphi_k_st: 0.16273113026566666, dphi_k_sw: 0.011562878059970923, dphi_a_st: 0.07632351522243097, bias: -0.4101528568436298}
      inter_leg: {phi_t_st: 0.09508905156969616, phi_il: 0.1758160834280925, phi_k_st: 0.051770043192436506, phi_k_sw: -0.1502989492444104, phi_a_st: 0.20880766185082938, dphi_il: -0.33774340409853615, bias: 0.556726021331104}
      stance_knee: {phi_k_st: -0.11547586461685411, dphi_k_st: 0.22879193828256883, bias: 0.09986311628745415}
      swing_knee: {phi_k_sw: 0.22413123525928305, dphi_k_sw: 0.13681093356408006, bias: -0.24877869017967405}
      stance_ankle: {phi_b: -0.05507982671346963, phi_k_st: -0.008871001018516286, phi_a_st: 0.1383744925123651, phi_a_sw: 0.033239581952778936, dphi_t_st: 0.08923962920615847, dphi_il: -0.02559878921472805, dphi_k_st: -0.04069178094124719, dphi_a_st: -0.008487479774615435, dphi_a_sw: 0.028781991861689706, bias: -0.5297890954065547}
      swing_ankle: {phi_a_sw: -0.10887155712066249, dphi_a_sw: -0.10648769947405194, bias: 0.03160591258098815}
      hip_adduction: {phi_a_st: 0.32120098994890867, dphi_a_st: -0.0178639809048536, phi_roll: 0.09672375120581095, phi_yaw: -0.06630968900433294, phi_add: 0.22564974724922496, dphi_roll: 0.2037484583915108, dphi_yaw: 0.05722128959779628, dphi_add: 0.03017401380752415, bias: 0.2293396240452467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8770969599225757, inter_leg: 0.9494161547317606, stance_knee: 0.9502739596270837, swing_knee: 0.8992589335515363, stance_ankle: 1.0694663483192461, swing_ankle: 1.008514710597841, hip_adduction: 0.916361172271808}
    pd_gains:
      upper_body: {kp: 36.9325542228683, kd: 1.135506553733774}
      inter_leg: {kp: 28.128145970485107, kd: 0.31898822279581235}
      stance_knee: {kp: 39.65614138982738, kd: 1.225268269275322}
      swing_knee: {kp: 2.793558057027045, kd: 0.07435747787691277}
      stance_ankle: {kp: 34.392694694526774, kd: 0.3938188930438506}
      swing_ankle: {kp: 6.815009923697963, kd: 0.3136278956420542}
      hip_adduction: {kp: 15.376179875228017, kd: 1.0405355085245758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15573653234915635, phi_a_st: -0.44227776023699494, dphi_b: -0.03260961449093153, dphi_k_st: 0.14369354663316278, dphi_k_sw: 0.019451904820455824, dphi_a_st: 0.0889078928063536, bias: -0.4079035149499366}
      inter_leg: {phi_t_st: 0.0988283798789844, phi_il: 0.15428885692803798, phi_k_st: 0.028255259169854354, phi_k_sw: -0.1512543000360115, phi_a_st: 0.23203229970602138, dphi_il: -0.371598062968108, bias: 0.5700936605173276}
      stance_knee: {phi_k_st: -0.10735236202900353, dphi_k_st: 0.21674842696824756, bias: 0.07675617979470414}
      swing_knee: {phi_k_sw: 0.21404266962487034, dphi_k_sw: 0.13812997062544277, bias: -0.25040462769119143}
      stance_ankle: {phi_b: -0.08376061307463058, phi_k_st: -0.03361820106971312, phi_a_st: 0.1441959438661893, phi_a_sw: 0.1127448598774039, dphi_t_st: 0.07058841188189277, dphi_il: -0.044901190358196674, dphi_k_st: -0.11046389218027729, dphi_a_st: -0.003096042954315032, dphi_a_sw: 0.020110419128116865, bias: -0.5480444986612157}
      swing_ankle: {phi_a_sw: -0.12615431589119067, dphi_a_sw: -0.13482229656330008, bias: 0.02307332795160891}
      hip_adduction: {phi_a_st: 0.31136904163644197, dphi_a_st: -0.04670607132999125, phi_roll: 0.0965371296067643, phi_yaw: -0.07087870227629313, phi_add: 0.2542486771341543, dphi_roll: 0.1815277334506428, dphi_yaw: 0.07989300595370658, dphi_add: -0.003991674626985806, bias: 0.18810756445635937}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9148247845405982, inter_leg: 0.917823673864197, stance_knee: 0.9559003558732097, swing_knee: 0.9101788264274651, stance_ankle: 1.0641027870170057, swing_ankle: 0.9671753913380077, hip_adduction: 0.9384568194115555}
    pd_gains:
      upper_body: {kp: 36.92180018773385, kd: 1.1377050394021244}
      inter_leg: {kp: 28.132459509814705, kd: 0.33955523080586386}
      stance_knee: {kp: 39.69506513375723, kd: 1.2302063824512035}
      swing_knee: {kp: 2.796511770708527, kd: 0.09495591348790784}
      stance_ankle: {kp: 34.36834809813588, kd: 0.3695326097226896}
      swing_ankle: {kp: 6.806226485831283, kd: 0.306790702582921}
      hip_adduction: {kp: 15.349846992352209, kd: 1.0306212521059828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1494862866204818, phi_a_st: -0.47146637454894424, dphi_b: -0.06500163580746215, dphi_k_st: 0.1538478340136818, dphi_k_sw: 0.02136881098412387, dphi_a_st: 0.10065657989690044, bias: -0.41073572420627547}
      inter_leg: {phi_t_st: 0.08808666132431557, phi_il: 0.17132863357326464, phi_k_st: 0.05288836836495245, phi_k_sw: -0.13523430574877549, phi_a_st: 0.20840506092868752, dphi_il: -0.34914215249966535, bias: 0.5570484601306517}
      stance_knee: {phi_k_st: -0.0742588293194956, dphi_k_st: 0.22048950434445716, bias: 0.10421542892126767}
      swing_knee: {phi_k_sw: 0.1943409571740116, dphi_k_sw: 0.10530049355260772, bias: -0.21615544739842205}
      stance_ankle: {phi_b: -0.07569438758179459, phi_k_st: -0.020939471161263053, phi_a_st: 0.13823157067910086, phi_a_sw: 0.046768842805525, dphi_t_st: 0.03837184629518279, dphi_il: -0.05190357987940459, dphi_k_st: -0.09213593560457511, dphi_a_st: -0.0376071958255033, dphi_a_sw: 0.023785268292565078, bias: -0.5290552742024656}
      swing_ankle: {phi_a_sw: -0.0942573686610286, dphi_a_sw: -0.1146351945786912, bias: 0.003132978862877639}
      hip_adduction: {phi_a_st: 0.30196636585992154, dphi_a_st: -0.056889107656285326, phi_roll: 0.08758007323035422, phi_yaw: -0.08404583302614489, phi_add: 0.23626635897258905, dphi_roll: 0.18796123686213445, dphi_yaw: 0.09563942247381434, dphi_add: -0.008688871802523219, bias: 0.19566955703153513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8908342869566472, inter_leg: 0.9451641396662155, stance_knee: 0.9754366401627933, swing_knee: 0.8875648948670384, stance_ankle: 1.0405111991952964, swing_ankle: 1.0080334858054418, hip_adduction: 0.9122223858850919}
    pd_gains:
      upper_body: {kp: 36.93609297761135, kd: 1.1347469855720256}
      inter_leg: {kp: 28.132667686087707, kd: 0.31625763333020085}
      stance_knee: {kp: 39.6427283833466, kd: 1.2526230164553402}
      swing_knee: {kp: 2.794564047753819, kd: 0.08297521492068177}
      stance_ankle: {kp: 34.39546911572235, kd: 0.3495906178139506}
      swing_ankle: {kp: 6.774332518837138, kd: 0.3079576844729206}
      hip_adduction: {kp: 15.381932291075136, kd: 1.0490033337804647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1605536774375261, phi_a_st: -0.4541183959353751, dphi_b: -0.04168982641139729, dphi_k_st: 0.15590083948732697, dphi_k_sw: -0.02409268683489171, dphi_a_st: 0.052127509746909474, bias: -0.4195523293518178}
      inter_leg: {phi_t_st: 0.10955992429542123, phi_il: 0.1825940658329821, phi_k_st: 0.06095004198977842, phi_k_sw: -0.1539101675653949, phi_a_st: 0.21518612477319776, dphi_il: -0.36876695617016614, bias: 0.5637198282756761}
      stance_knee: {phi_k_st: -0.08691971718054602, dphi_k_st: 0.20788883000862585, bias: 0.08450083243219038}
      swing_knee: {phi_k_sw: 0.20388320670773882, dphi_k_sw: 0.12140972720611201, bias: -0.24969384766050798}
      stance_ankle: {phi_b: -0.0887349856030318, phi_k_st: -0.03869998083929736, phi_a_st: 0.13371780798991548, phi_a_sw: 0.06061146453369568, dphi_t_st: 0.07382737540065522, dphi_il: -0.059426736319305035, dphi_k_st: -0.08298702871330381, dphi_a_st: -0.013864432978855472, dphi_a_sw: 0.028676085774530506, bias: -0.522856900137564}
      swing_ankle: {phi_a_sw: -0.11724421515689512, dphi_a_sw: -0.10578600401068143, bias: 0.03026030713566771}
      hip_adduction: {phi_a_st: 0.29369118326649263, dphi_a_st: -0.06733738474713173, phi_roll: 0.07584605957075798, phi_yaw: -0.07397975267882069, phi_add: 0.23041273196754045, dphi_roll: 0.19313203361211131, dphi_yaw: 0.08087516023033517, dphi_add: 0.00975763357022922, bias: 0.21756706510485682}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191202687162157, inter_leg: 0.9226399981836897, stance_knee: 0.9643533835680347, swing_knee: 0.900580228245424, stance_ankle: 1.0700580980708903, swing_ankle: 1.0097944337247655, hip_adduction: 0.9347230792049384}
    pd_gains:
      upper_body: {kp: 36.9118482244922, kd: 1.1355915919865023}
      inter_leg: {kp: 28.124292666523644, kd: 0.3197975628577309}
      stance_knee: {kp: 39.69712047885604, kd: 1.2417483371242686}
      swing_knee: {kp: 2.810574064273197, kd: 0.08147782423311899}
      stance_ankle: {kp: 34.37270086190111, kd: 0.3876163755852055}
      swing_ankle: {kp: 6.837311602162046, kd: 0.3174822197454836}
      hip_adduction: {kp: 15.343249050597743, kd: 1.03859390459294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14597373737841307, phi_a_st: -0.4876349208047461, dphi_b: -0.05714365020434748, dphi_k_st: 0.15884619530244914, dphi_k_sw: -0.021622666153923355, dphi_a_st: 0.08173245094091183, bias: -0.4163552391533463}
      inter_leg: {phi_t_st: 0.12368327406677854, phi_il: 0.15571577798750924, phi_k_st: 0.06586971822712527, phi_k_sw: -0.13614704264828068, phi_a_st: 0.22311250166452848, dphi_il: -0.34912315173767733, bias: 0.5396797186734746}
      stance_knee: {phi_k_st: -0.08785416925570015, dphi_k_st: 0.21627741821660618, bias: 0.0738108175966455}
      swing_knee: {phi_k_sw: 0.20608139476119836, dphi_k_sw: 0.1395862717595322, bias: -0.23813294829077578}
      stance_ankle: {phi_b: -0.0630889778410786, phi_k_st: -0.0140159250905665, phi_a_st: 0.13815722135348485, phi_a_sw: 0.03915367624192616, dphi_t_st: 0.04674571500069634, dphi_il: -0.060808479243206856, dphi_k_st: -0.0891339349928527, dphi_a_st: -0.03159706162912044, dphi_a_sw: 0.022977196994483303, bias: -0.5306787816419114}
      swing_ankle: {phi_a_sw: -0.10378534424699722, dphi_a_sw: -0.09696446427430082, bias: 0.0545782549302638}
      hip_adduction: {phi_a_st: 0.3182936747373412, dphi_a_st: -0.055615987389233686, phi_roll: 0.1074118292378695, phi_yaw: -0.08753020436658684, phi_add: 0.25494528899835794, dphi_roll: 0.20788000566358694, dphi_yaw: 0.10646509660307492, dphi_add: -0.009848833490360575, bias: 0.1899779051564264}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8872388528509656, inter_leg: 0.9748676050155687, stance_knee: 0.9512800588018457, swing_knee: 0.8738631994683339, stance_ankle: 1.045221815025717, swing_ankle: 0.9719353889990991, hip_adduction: 0.939741840410682}
    pd_gains:
      upper_body: {kp: 36.9603946217957, kd: 1.13446531186832}
      inter_leg: {kp: 28.125622465636965, kd: 0.34002550947626936}
      stance_knee: {kp: 39.66511103312634, kd: 1.2460867847456192}
      swing_knee: {kp: 2.8209402654453792, kd: 0.08417092423253926}
      stance_ankle: {kp: 34.35732840773738, kd: 0.37906320291963463}
      swing_ankle: {kp: 6.801620402609286, kd: 0.2992019439245934}
      hip_adduction: {kp: 15.375815512773075, kd: 1.0540127032058448}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13561426016591846, phi_a_st: -0.4671685911910172, dphi_b: -0.03447187183698124, dphi_k_st: 0.17153363888111142, dphi_k_sw: 0.0012923235419628589, dphi_a_st: 0.08084816049855126, bias: -0.43540563319683706}
      inter_leg: {phi_t_st: 0.09535456566324356, phi_il: 0.17769820698742264, phi_k_st: 0.04904579556099345, phi_k_sw: -0.13597191671847753, phi_a_st: 0.2150491041717884, dphi_il: -0.35618007586198547, bias: 0.5690091481925292}
      stance_knee: {phi_k_st: -0.1043989879846222, dphi_k_st: 0.25449885887957163, bias: 0.07181883607570147}
      swing_knee: {phi_k_sw: 0.1993730801766593, dphi_k_sw: 0.1225581461859193, bias: -0.25800388992550777}
      stance_ankle: {phi_b: -0.07832318880867806, phi_k_st: -0.011756047997242423, phi_a_st: 0.14263885116215874, phi_a_sw: 0.03356729692850858, dphi_t_st: 0.04204844902578253, dphi_il: -0.08794875292366874, dphi_k_st: -0.07608323790710804, dphi_a_st: -0.01217426022808463, dphi_a_sw: 0.04074636624950683, bias: -0.5540917248180789}
      swing_ankle: {phi_a_sw: -0.0900855725265392, dphi_a_sw: -0.11963790330329278, bias: 0.036649451473119175}
      hip_adduction: {phi_a_st: 0.28624650861061096, dphi_a_st: -0.05582351112357771, phi_roll: 0.09325425986873354, phi_yaw: -0.09196809766644816, phi_add: 0.23202081308579034, dphi_roll: 0.204053459787511, dphi_yaw: 0.1096982497290396, dphi_add: 0.006373340182898805, bias: 0.1892201809688228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8825872327937426, inter_leg: 0.9752805102738628, stance_knee: 0.9535249288690081, swing_knee: 0.9114901963051587, stance_ankle: 1.0627521927352062, swing_ankle: 0.9596577054556609, hip_adduction: 0.9464545067556549}
    pd_gains:
      upper_body: {kp: 36.92285955079131, kd: 1.1406515346058659}
      inter_leg: {kp: 28.112079952770063, kd: 0.3209920195851666}
      stance_knee: {kp: 39.693371378965104, kd: 1.2379640778135683}
      swing_knee: {kp: 2.809121187946791, kd: 0.07074080669473108}
      stance_ankle: {kp: 34.38583716286128, kd: 0.3513917746031391}
      swing_ankle: {kp: 6.8200789751599125, kd: 0.26163022826336146}
      hip_adduction: {kp: 15.390767417160715, kd: 1.0557984879231574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15489816433473416, phi_a_st: -0.4578520348373627, dphi_b: -0.045760182170721024, dphi_k_st: 0.16055278618428598, dphi_k_sw: 0.017788254001749982, dphi_a_st: 0.10140594982074577, bias: -0.42094967043484294}
      inter_leg: {phi_t_st: 0.1016711029306542, phi_il: 0.1567756800600587, phi_k_st: 0.035308316083917, phi_k_sw: -0.1259203306824409, phi_a_st: 0.21992100494827002, dphi_il: -0.37368213871771416, bias: 0.5695876199754685}
      stance_knee: {phi_k_st: -0.0963024829947719, dphi_k_st: 0.21898081795008978, bias: 0.07476576099449633}
      swing_knee: {phi_k_sw: 0.20558766021659586, dphi_k_sw: 0.08750941161024328, bias: -0.2000628026917919}
      stance_ankle: {phi_b: -0.06512510882671398, phi_k_st: -0.007205642745940435, phi_a_st: 0.13338783103197543, phi_a_sw: 0.0788807822844841, dphi_t_st: 0.04590988310074867, dphi_il: -0.07126338883199221, dphi_k_st: -0.07854990783213443, dphi_a_st: -0.02572816614866196, dphi_a_sw: 0.016723756869388436, bias: -0.5512501986127419}
      swing_ankle: {phi_a_sw: -0.07662177377084757, dphi_a_sw: -0.11407369778016534, bias: 0.013649628406668475}
      hip_adduction: {phi_a_st: 0.31261613411089384, dphi_a_st: -0.061721676442347995, phi_roll: 0.08914365231582372, phi_yaw: -0.0620104492541185, phi_add: 0.23873206532561597, dphi_roll: 0.21783245898797773, dphi_yaw: 0.01692610885146275, dphi_add: -0.009461770550203146, bias: 0.21946664869923807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920169616459097, inter_leg: 0.9823491896501158, stance_knee: 0.959630468130164, swing_knee: 0.8795733303792851, stance_ankle: 1.0508676420630307, swing_ankle: 1.0112184671470803, hip_adduction: 0.9519009823009451}
    pd_gains:
      upper_body: {kp: 36.920173282792064, kd: 1.1374503791656116}
      inter_leg: {kp: 28.115810792029883, kd: 0.31541747089295774}
      stance_knee: {kp: 39.64771194670701, kd: 1.259199442834682}
      swing_knee: {kp: 2.796962286055727, kd: 0.07752596772511566}
      stance_ankle: {kp: 34.37583359520282, kd: 0.37286865339174796}
      swing_ankle: {kp: 6.817508797381283, kd: 0.30097190502479493}
      hip_adduction: {kp: 15.356733472975534, kd: 1.0468655108458704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14160241557266906, phi_a_st: -0.4879677802867565, dphi_b: -0.057680659905576706, dphi_k_st: 0.1484508281289176, dphi_k_sw: -0.015779397727096578, dphi_a_st: 0.08855951879044167, bias: -0.41018568685672213}
      inter_leg: {phi_t_st: 0.1344843493413597, phi_il: 0.14512207874221747, phi_k_st: 0.07029790216191911, phi_k_sw: -0.13415077637124292, phi_a_st: 0.21780130251607419, dphi_il: -0.35064303236149097, bias: 0.5452586741357848}
      stance_knee: {phi_k_st: -0.10569486878758098, dphi_k_st: 0.2258801510139277, bias: 0.07941812782799737}
      swing_knee: {phi_k_sw: 0.2091021189394511, dphi_k_sw: 0.11472671761253544, bias: -0.2515828310438631}
      stance_ankle: {phi_b: -0.07967602096984144, phi_k_st: -0.03900380491729178, phi_a_st: 0.1516426266133842, phi_a_sw: 0.04672229363537513, dphi_t_st: 0.04410568055220908, dphi_il: -0.039367077206796976, dphi_k_st: -0.08945838116495371, dphi_a_st: -0.04517052141416128, dphi_a_sw: 0.03854741760489351, bias: -0.5477838527814944}
      swing_ankle: {phi_a_sw: -0.1010313053305292, dphi_a_sw: -0.10059993196630945, bias: 0.054183116512281936}
      hip_adduction: {phi_a_st: 0.3119713112342987, dphi_a_st: -0.06524893987248657, phi_roll: 0.08109103357240684, phi_yaw: -0.10143061644984734, phi_add: 0.21620215964163061, dphi_roll: 0.19877183520832112, dphi_yaw: 0.07562985232752528, dphi_add: -0.011376464478445696, bias: 0.20277637279437033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8866144132805883, inter_leg: 0.9544269048559029, stance_knee: 0.9492733820062513, swing_knee: 0.8729434294370552, stance_ankle: 1.0751225883092692, swing_ankle: 0.9800583607845964, hip_adduction: 0.9179463539525048}
    pd_gains:
      upper_body: {kp: 36.91956936719864, kd: 1.1482603700111027}
      inter_leg: {kp: 28.1288938453507, kd: 0.31570457059823437}
      stance_knee: {kp: 39.64853809669628, kd: 1.2521272602933928}
      swing_knee: {kp: 2.802368640482187, kd: 0.09779900213292313}
      stance_ankle: {kp: 34.38107914849243, kd: 0.3738511513183047}
      swing_ankle: {kp: 6.828884448805411, kd: 0.31732151953721566}
      hip_adduction: {kp: 15.390183090216112, kd: 1.046098650566076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13551321768442082, phi_a_st: -0.45926447572202983, dphi_b: -0.05362517736181376, dphi_k_st: 0.14604824101486605, dphi_k_sw: 0.013596498125205103, dphi_a_st: 0.09733435519095586, bias: -0.4104825372756644}
      inter_leg: {phi_t_st: 0.11578997676817626, phi_il: 0.17795002434877397, phi_k_st: 0.04468126869332191, phi_k_sw: -0.15826968127486618, phi_a_st: 0.21670325305112642, dphi_il: -0.3635166478227714, bias: 0.5684307130225135}
      stance_knee: {phi_k_st: -0.08721935159513663, dphi_k_st: 0.21696257672227762, bias: 0.07082534322046914}
      swing_knee: {phi_k_sw: 0.21971423785606942, dphi_k_sw: 0.10936107634010353, bias: -0.2135264814923968}
      stance_ankle: {phi_b: -0.09716376562800094, phi_k_st: -0.033661241808986095, phi_a_st: 0.1526937640156006, phi_a_sw: 0.04001600152241237, dphi_t_st: 0.06474251139624225, dphi_il: -0.05785069884848309, dphi_k_st: -0.07297829166104011, dphi_a_st: -0.014892369120342601, dphi_a_sw: 0.026776950342653275, bias: -0.5463693310380309}
      swing_ankle: {phi_a_sw: -0.11549153083252016, dphi_a_sw: -0.11643897806644814, bias: 0.008202373238231885}
      hip_adduction: {phi_a_st: 0.3028592553041864, dphi_a_st: -0.05928282687717157, phi_roll: 0.07579995751475574, phi_yaw: -0.06653343687493228, phi_add: 0.22340847011888806, dphi_roll: 0.21534585960955815, dphi_yaw: 0.06860766579178391, dphi_add: -0.009522433417282403, bias: 0.20277508278125345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129163875473811, inter_leg: 0.9069689118369543, stance_knee: 0.9462416918701996, swing_knee: 0.8875784764615878, stance_ankle: 1.07007564212227, swing_ankle: 1.0028093665242281, hip_adduction: 0.9267529912166566}
    pd_gains:
      upper_body: {kp: 36.92766070900044, kd: 1.1206331410116575}
      inter_leg: {kp: 28.112148814403312, kd: 0.3029391132311014}
      stance_knee: {kp: 39.68770203734025, kd: 1.2327195129471826}
      swing_knee: {kp: 2.807309284101372, kd: 0.09244238612070306}
      stance_ankle: {kp: 34.37309277464644, kd: 0.3631270626887363}
      swing_ankle: {kp: 6.8104017294234485, kd: 0.31761101502725647}
      hip_adduction: {kp: 15.36131878557874, kd: 1.032685620300756}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16180838590564905, phi_a_st: -0.4450335305039928, dphi_b: -0.05519843288041648, dphi_k_st: 0.17886761219809957, dphi_k_sw: 0.014385319720323286, dphi_a_st: 0.10610190238560796, bias: -0.4163919643048441}
      inter_leg: {phi_t_st: 0.09774720367406048, phi_il: 0.15879738098135074, phi_k_st: 0.040945373399906324, phi_k_sw: -0.13705200059665443, phi_a_st: 0.20655295697448384, dphi_il: -0.3660775488276309, bias: 0.5659984388874365}
      stance_knee: {phi_k_st: -0.09172539520758949, dphi_k_st: 0.23047514580869988, bias: 0.0936837143258242}
      swing_knee: {phi_k_sw: 0.20223465400552967, dphi_k_sw: 0.1324218373443561, bias: -0.20087205719894105}
      stance_ankle: {phi_b: -0.08943095171874707, phi_k_st: -0.010424394936450981, phi_a_st: 0.15299063145310984, phi_a_sw: 0.06420402396860131, dphi_t_st: 0.033383227529335785, dphi_il: -0.07270845684201571, dphi_k_st: -0.09816912858469794, dphi_a_st: 0.004090069571552591, dphi_a_sw: 0.013437323541281656, bias: -0.5342663962850613}
      swing_ankle: {phi_a_sw: -0.12015871254268026, dphi_a_sw: -0.10960302054862127, bias: 0.013535346269776287}
      hip_adduction: {phi_a_st: 0.3062792747330519, dphi_a_st: -0.06021979680985907, phi_roll: 0.08496879966343013, phi_yaw: -0.07045173391946989, phi_add: 0.2417582880080966, dphi_roll: 0.19865680437316624, dphi_yaw: 0.10876748704314841, dphi_add: -0.0059710163068771565, bias: 0.17514267014126048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92370570004447, inter_leg: 0.9825906096831872, stance_knee: 0.9656023956518625, swing_knee: 0.9068286579076187, stance_ankle: 1.0675474954791762, swing_ankle: 1.0236386393259453, hip_adduction: 0.9511791762140359}
    pd_gains:
      upper_body: {kp: 36.910086103924506, kd: 1.1477379868961963}
      inter_leg: {kp: 28.13469950090134, kd: 0.3237437388359351}
      stance_knee: {kp: 39.64873211501631, kd: 1.2218084094591837}
      swing_knee: {kp: 2.809502539579749, kd: 0.07928071868798274}
      stance_ankle: {kp: 34.3708409908473, kd: 0.38235441187749664}
      swing_ankle: {kp: 6.834057996554655, kd: 0.30980436040895803}
      hip_adduction: {kp: 15.33291810167995, kd: 1.006694602724233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14800458895607577, phi_a_st: -0.4542921668653218, dphi_b: -0.05337126961405218, dphi_k_st: 0.14682294534216384, dphi_k_sw: -0.019350852665941665, dphi_a_st: 0.07765687443473376, bias: -0.41717155554211294}
      inter_leg: {phi_t_st: 0.10127825361785049, phi_il: 0.1494396464542031, phi_k_st: 0.04748390034201286, phi_k_sw: -0.13629422597148697, phi_a_st: 0.22285981847768882, dphi_il: -0.3681446685138896, bias: 0.5407395295613261}
      stance_knee: {phi_k_st: -0.10924799574181858, dphi_k_st: 0.22075332604190775, bias: 0.08796753107841317}
      swing_knee: {phi_k_sw: 0.21318639996697658, dphi_k_sw: 0.12537935680506518, bias: -0.2382436406610259}
      stance_ankle: {phi_b: -0.06198364540541624, phi_k_st: -0.0060511228026722, phi_a_st: 0.1607039801882741, phi_a_sw: 0.04605260558749989, dphi_t_st: 0.033482122899777214, dphi_il: -0.07077677373393795, dphi_k_st: -0.07412909489427298, dphi_a_st: -0.011177509983002962, dphi_a_sw: 0.030430379994905127, bias: -0.5244945566540614}
      swing_ankle: {phi_a_sw: -0.11576035927531617, dphi_a_sw: -0.10231661203632808, bias: 0.02124781181961566}
      hip_adduction: {phi_a_st: 0.3128696518067212, dphi_a_st: -0.07661031745135224, phi_roll: 0.08326580710420495, phi_yaw: -0.06984516552874354, phi_add: 0.24891216468880212, dphi_roll: 0.21091456632414832, dphi_yaw: 0.09953227388899541, dphi_add: -0.004337907817055044, bias: 0.19481372004350428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9117769677348956, inter_leg: 0.9406746933951192, stance_knee: 0.958802730144385, swing_knee: 0.8754591544279609, stance_ankle: 1.0584429762113334, swing_ankle: 0.9777718328234423, hip_adduction: 0.9243345121407911}
    pd_gains:
      upper_body: {kp: 36.940139706131625, kd: 1.2191821421144968}
      inter_leg: {kp: 28.13092587586675, kd: 0.3024471283397279}
      stance_knee: {kp: 39.64888660764718, kd: 1.2158812578772706}
      swing_knee: {kp: 2.8019448801493194, kd: 0.06758464120031825}
      stance_ankle: {kp: 34.36192517259499, kd: 0.35979933813941584}
      swing_ankle: {kp: 6.793733361312934, kd: 0.29095983211589216}
      hip_adduction: {kp: 15.382358347440782, kd: 1.0033688826476506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13149680482159096, phi_a_st: -0.4492949234829874, dphi_b: -0.04277426708054527, dphi_k_st: 0.1419083425117408, dphi_k_sw: 0.0037936912817494476, dphi_a_st: 0.06338063823150247, bias: -0.4255305299708457}
      inter_leg: {phi_t_st: 0.09046716344305172, phi_il: 0.17667352875837886, phi_k_st: 0.05539772195145356, phi_k_sw: -0.13325810436759322, phi_a_st: 0.2171307628724199, dphi_il: -0.345276565336329, bias: 0.5488138989877964}
      stance_knee: {phi_k_st: -0.08595786177958825, dphi_k_st: 0.2195656851264233, bias: 0.09796732192142485}
      swing_knee: {phi_k_sw: 0.22169449222147655, dphi_k_sw: 0.13780644007005616, bias: -0.24807241298848945}
      stance_ankle: {phi_b: -0.05627486709510708, phi_k_st: 0.0003242751791041609, phi_a_st: 0.13473320131165423, phi_a_sw: 0.07426198036384868, dphi_t_st: 0.08860359950453062, dphi_il: -0.041504655473803075, dphi_k_st: -0.04749290709017448, dphi_a_st: -0.017898528324394005, dphi_a_sw: 0.030732375175269888, bias: -0.5451551154795123}
      swing_ankle: {phi_a_sw: -0.11085852574575815, dphi_a_sw: -0.09985213793629134, bias: 0.024617352395223495}
      hip_adduction: {phi_a_st: 0.317976636636255, dphi_a_st: -0.014952859022387525, phi_roll: 0.09768312490207438, phi_yaw: -0.07442858489535553, phi_add: 0.22942889207730344, dphi_roll: 0.19150907531022132, dphi_yaw: 0.04318084119554508, dphi_add: -0.00834172707491093, bias: 0.2312084335852624}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8889063348116562, inter_leg: 0.9248743152997903, stance_knee: 0.9551333092549334, swing_knee: 0.9169369247894907, stance_ankle: 1.068413269697329, swing_ankle: 1.0054905054493144, hip_adduction: 0.9362123968442032}
    pd_gains:
      upper_body: {kp: 36.92604666058319, kd: 1.1261810367854332}
      inter_leg: {kp: 28.143292998308954, kd: 0.33669715083465046}
      stance_knee: {kp: 39.69657935695235, kd: 1.2437953068903125}
      swing_knee: {kp: 2.8072554238059846, kd: 0.09067498782530171}
      stance_ankle: {kp: 34.37460275327065, kd: 0.3907628726804475}
      swing_ankle: {kp: 6.800476905967101, kd: 0.3163758974651374}
      hip_adduction: {kp: 15.350965083118252, kd: 1.0272597422855942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16121249623757933, phi_a_st: -0.47638101154947254, dphi_b: -0.04337535156536914, dphi_k_st: 0.1536862515446307, dphi_k_sw: 0.018157506093039608, dphi_a_st: 0.08161552300235389, bias: -0.406232590965074}
      inter_leg: {phi_t_st: 0.1011203326654288, phi_il: 0.1658314774830891, phi_k_st: 0.034710482526021366, phi_k_sw: -0.1732524298800406, phi_a_st: 0.19398679864024573, dphi_il: -0.35852645363600966, bias: 0.5501177635251879}
      stance_knee: {phi_k_st: -0.08025966064729576, dphi_k_st: 0.2218820090474236, bias: 0.08862240014490942}
      swing_knee: {phi_k_sw: 0.19400246934591173, dphi_k_sw: 0.11746321485193771, bias: -0.2486061229735012}
      stance_ankle: {phi_b: -0.0881008732480981, phi_k_st: -0.002870723964634818, phi_a_st: 0.1534006702902107, phi_a_sw: 0.05503319239344637, dphi_t_st: 0.0395907255046747, dphi_il: -0.05518445272345164, dphi_k_st: -0.08538050431909515, dphi_a_st: 0.028495455463950447, dphi_a_sw: 0.027825253728040514, bias: -0.5195883416761926}
      swing_ankle: {phi_a_sw: -0.10562808829999173, dphi_a_sw: -0.143439608015718, bias: 0.05240421664484638}
      hip_adduction: {phi_a_st: 0.3161429087483926, dphi_a_st: -0.06378891427936134, phi_roll: 0.09050103690745884, phi_yaw: -0.0931193955631981, phi_add: 0.25075704045965214, dphi_roll: 0.18651713370910492, dphi_yaw: 0.10696877255270908, dphi_add: -0.0011576080528769234, bias: 0.1945910941227714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149261630993316, inter_leg: 0.9127753489815539, stance_knee: 0.955093116609647, swing_knee: 0.8744373447790735, stance_ankle: 1.03575467390709, swing_ankle: 0.9767386095075612, hip_adduction: 0.9376625017491123}
    pd_gains:
      upper_body: {kp: 36.91386755245812, kd: 1.1460396021702084}
      inter_leg: {kp: 28.136448125978838, kd: 0.31348527698953776}
      stance_knee: {kp: 39.65695232130194, kd: 1.2533729727941298}
      swing_knee: {kp: 2.8049528269055166, kd: 0.05556457492070025}
      stance_ankle: {kp: 34.372656208687616, kd: 0.35459250159486755}
      swing_ankle: {kp: 6.794607179987086, kd: 0.3161356604722594}
      hip_adduction: {kp: 15.34672018466863, kd: 1.0035758615266743}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14461874469688107, phi_a_st: -0.4858396292711722, dphi_b: -0.04170255727528896, dphi_k_st: 0.15247466148667327, dphi_k_sw: -0.017860780620623788, dphi_a_st: 0.07106418304065244, bias: -0.4193282788488857}
      inter_leg: {phi_t_st: 0.12042345510448475, phi_il: 0.18504166766820512, phi_k_st: 0.05611867907507709, phi_k_sw: -0.13441080558648305, phi_a_st: 0.21447003684531513, dphi_il: -0.34047701652275886, bias: 0.5512328589233114}
      stance_knee: {phi_k_st: -0.09006848338247697, dphi_k_st: 0.23023071015564053, bias: 0.07767479475486391}
      swing_knee: {phi_k_sw: 0.2160711328494916, dphi_k_sw: 0.12791552524208147, bias: -0.24086075389197434}
      stance_ankle: {phi_b: -0.0703110873488463, phi_k_st: -0.004714914138311509, phi_a_st: 0.13671958439131773, phi_a_sw: 0.04166210295543534, dphi_t_st: 0.04010212394744739, dphi_il: -0.05320923278324592, dphi_k_st: -0.08288129449387172, dphi_a_st: -0.0392075303498169, dphi_a_sw: 0.015423369574601989, bias: -0.5204153969360441}
      swing_ankle: {phi_a_sw: -0.09447345265811533, dphi_a_sw: -0.10653970295936696, bias: 0.05399280150878249}
      hip_adduction: {phi_a_st: 0.31339738403235895, dphi_a_st: -0.05358362768330296, phi_roll: 0.0979850266331829, phi_yaw: -0.07463107477593543, phi_add: 0.2494510090054592, dphi_roll: 0.22257570547278027, dphi_yaw: 0.10543039823410427, dphi_add: -0.0034943921482640874, bias: 0.23473787364088414}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8957105872278804, inter_leg: 0.9581993813395123, stance_knee: 0.9572668390783795, swing_knee: 0.8957472894672805, stance_ankle: 1.0641027870170057, swing_ankle: 0.9671753913380077, hip_adduction: 0.9319368773630557}
    pd_gains:
      upper_body: {kp: 36.95029481104116, kd: 1.1512503103058473}
      inter_leg: {kp: 28.132929449339265, kd: 0.35008994125974396}
      stance_knee: {kp: 39.721070790397704, kd: 1.2280370789816333}
      swing_knee: {kp: 2.815087618347498, kd: 0.07831977724003882}
      stance_ankle: {kp: 34.36657681732513, kd: 0.35304376174146185}
      swing_ankle: {kp: 6.8219990690484575, kd: 0.306790702582921}
      hip_adduction: {kp: 15.340789839157017, kd: 1.0533181905947366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15993971639320465, phi_a_st: -0.47146637454894424, dphi_b: -0.04926371116894282, dphi_k_st: 0.16290974634981228, dphi_k_sw: 0.02136881098412387, dphi_a_st: 0.10065657989690044, bias: -0.4260175090954147}
      inter_leg: {phi_t_st: 0.08808666132431557, phi_il: 0.14747718420437603, phi_k_st: 0.05122912513157323, phi_k_sw: -0.13523430574877549, phi_a_st: 0.2245294816211104, dphi_il: -0.36189456192378616, bias: 0.5508412181655539}
      stance_knee: {phi_k_st: -0.0742588293194956, dphi_k_st: 0.2190211445189649, bias: 0.06765451927160256}
      swing_knee: {phi_k_sw: 0.2189460647211897, dphi_k_sw: 0.10320349607832917, bias: -0.21615544739842205}
      stance_ankle: {phi_b: -0.06644080849769061, phi_k_st: -0.020939471161263053, phi_a_st: 0.13823157067910086, phi_a_sw: 0.046768842805525, dphi_t_st: 0.04171141671305096, dphi_il: -0.07131858811061434, dphi_k_st: -0.09781539581490528, dphi_a_st: -0.026897299843529447, dphi_a_sw: 0.0177392040635825, bias: -0.5432829039632979}
      swing_ankle: {phi_a_sw: -0.07092339867870602, dphi_a_sw: -0.13496137669892522, bias: 0.003132978862877639}
      hip_adduction: {phi_a_st: 0.30196636585992154, dphi_a_st: -0.014097539941939751, phi_roll: 0.07903865383237588, phi_yaw: -0.07427796558812225, phi_add: 0.22295848353091025, dphi_roll: 0.19541978956870848, dphi_yaw: 0.09563942247381434, dphi_add: 0.0038052559738645996, bias: 0.19566955703153513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9092227082645091, inter_leg: 0.929336635467757, stance_knee: 0.9511116845979227, swing_knee: 0.9152971534407709, stance_ankle: 1.07421387883864, swing_ankle: 1.0048330346544512, hip_adduction: 0.9378084701907033}
    pd_gains:
      upper_body: {kp: 36.91716342927018, kd: 1.1336602422778648}
      inter_leg: {kp: 28.138421361692316, kd: 0.31370205257570477}
      stance_knee: {kp: 39.69247949564154, kd: 1.242197040421539}
      swing_knee: {kp: 2.796920968051692, kd: 0.08922897264329192}
      stance_ankle: {kp: 34.367179093056734, kd: 0.38398876870856574}
      swing_ankle: {kp: 6.8038740574384216, kd: 0.30206498978617524}
      hip_adduction: {kp: 15.35810505893218, kd: 1.033135547785048}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14780559414069294, phi_a_st: -0.46778422431758915, dphi_b: -0.03906471257341354, dphi_k_st: 0.15907136953698536, dphi_k_sw: -0.02501465255327736, dphi_a_st: 0.08208522584868513, bias: -0.41367128301618367}
      inter_leg: {phi_t_st: 0.12902396404424182, phi_il: 0.17450392568884793, phi_k_st: 0.056720960968461236, phi_k_sw: -0.16773288804323297, phi_a_st: 0.22364364388188798, dphi_il: -0.34339311194733557, bias: 0.5562564219290218}
      stance_knee: {phi_k_st: -0.11528890010970287, dphi_k_st: 0.21984743941650667, bias: 0.102020873246505}
      swing_knee: {phi_k_sw: 0.19724255415987596, dphi_k_sw: 0.11874158394761238, bias: -0.24731767663364215}
      stance_ankle: {phi_b: -0.0829564787732707, phi_k_st: 0.003665837321660463, phi_a_st: 0.1605623611114952, phi_a_sw: 0.04457903676085047, dphi_t_st: 0.04030730601849683, dphi_il: -0.04244904078694125, dphi_k_st: -0.08999227779784309, dphi_a_st: -0.04413559282209296, dphi_a_sw: 0.019772315114953885, bias: -0.5356834250584376}
      swing_ankle: {phi_a_sw: -0.09263149208234712, dphi_a_sw: -0.11349021361431123, bias: 0.045966000500440266}
      hip_adduction: {phi_a_st: 0.3183916233426157, dphi_a_st: -0.04986870034442792, phi_roll: 0.0905851726693448, phi_yaw: -0.09524037628118583, phi_add: 0.23856057121728702, dphi_roll: 0.193082237511694, dphi_yaw: 0.0999509208658243, dphi_add: -0.018669523484071388, bias: 0.19681052148536501}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9036993183044355, inter_leg: 0.9170553831956035, stance_knee: 0.960577113152358, swing_knee: 0.8859838145715248, stance_ankle: 1.0747615131164125, swing_ankle: 1.0032683780662508, hip_adduction: 0.9458618997165805}
    pd_gains:
      upper_body: {kp: 36.954020148526276, kd: 1.1455456425712351}
      inter_leg: {kp: 28.133311198928407, kd: 0.2895011704912161}
      stance_knee: {kp: 39.695460830682364, kd: 1.2488047084535647}
      swing_knee: {kp: 2.812860379772513, kd: 0.07264511663301551}
      stance_ankle: {kp: 34.367406381239796, kd: 0.384318458994807}
      swing_ankle: {kp: 6.760643241059388, kd: 0.3054556924461979}
      hip_adduction: {kp: 15.411345084057595, kd: 1.0142953184589545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13372480696236802, phi_a_st: -0.4903101985401167, dphi_b: -0.048514001365380956, dphi_k_st: 0.15401211908430734, dphi_k_sw: 0.008677890544365819, dphi_a_st: 0.07764850890129615, bias: -0.42381036709432535}
      inter_leg: {phi_t_st: 0.13043168082302792, phi_il: 0.18461797209298464, phi_k_st: 0.060618154792737335, phi_k_sw: -0.14698733520668075, phi_a_st: 0.21520165502826077, dphi_il: -0.3357485310695772, bias: 0.5492333010360589}
      stance_knee: {phi_k_st: -0.11685257265352354, dphi_k_st: 0.21563938730914678, bias: 0.09210903314654606}
      swing_knee: {phi_k_sw: 0.21859500394000597, dphi_k_sw: 0.14215492713169364, bias: -0.23777084777823157}
      stance_ankle: {phi_b: -0.05389066912248143, phi_k_st: -0.013492140164554968, phi_a_st: 0.13723976576788607, phi_a_sw: 0.03180737358099842, dphi_t_st: 0.036549183554533855, dphi_il: -0.05572467374560942, dphi_k_st: -0.08577948250236976, dphi_a_st: -0.029292667148452155, dphi_a_sw: 0.019389639741042818, bias: -0.519428982062354}
      swing_ankle: {phi_a_sw: -0.11172803841468658, dphi_a_sw: -0.10610012801464212, bias: 0.02516602428005483}
      hip_adduction: {phi_a_st: 0.3180221328546792, dphi_a_st: -0.014762876491737657, phi_roll: 0.10747551544822274, phi_yaw: -0.07836968469937167, phi_add: 0.23544775242764648, dphi_roll: 0.21600566660466924, dphi_yaw: 0.044674100472915965, dphi_add: 0.0230594309858424, bias: 0.18969481135689026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8890048388710661, inter_leg: 0.9476817665701414, stance_knee: 0.9727075851853176, swing_knee: 0.891003720157657, stance_ankle: 1.051807444828461, swing_ankle: 1.0071384600188715, hip_adduction: 0.9252268516315224}
    pd_gains:
      upper_body: {kp: 36.955221564226065, kd: 1.1359190403125479}
      inter_leg: {kp: 28.125179130726607, kd: 0.30897710481105667}
      stance_knee: {kp: 39.64759853312088, kd: 1.2567116294723135}
      swing_knee: {kp: 2.796176505124124, kd: 0.08151973535411701}
      stance_ankle: {kp: 34.39538040292087, kd: 0.3548405809374761}
      swing_ankle: {kp: 6.786393944343898, kd: 0.30482452971577295}
      hip_adduction: {kp: 15.384062790435754, kd: 1.0489755517419201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15909198251090562, phi_a_st: -0.4546377914986683, dphi_b: -0.030089525701663945, dphi_k_st: 0.1460421109426405, dphi_k_sw: -0.022885703495827754, dphi_a_st: 0.05556435185911948, bias: -0.4216980904561008}
      inter_leg: {phi_t_st: 0.11567256546683319, phi_il: 0.17424567333388558, phi_k_st: 0.05883514895133977, phi_k_sw: -0.1653047304365719, phi_a_st: 0.20841065015813362, dphi_il: -0.3667892498882052, bias: 0.5729331922138876}
      stance_knee: {phi_k_st: -0.10263815466473178, dphi_k_st: 0.20798880105824083, bias: 0.08305535156955172}
      swing_knee: {phi_k_sw: 0.20486889069300193, dphi_k_sw: 0.1275004664502438, bias: -0.24960773066451694}
      stance_ankle: {phi_b: -0.09566156940192451, phi_k_st: -0.03485914993502573, phi_a_st: 0.12371682146871858, phi_a_sw: 0.07729913454965169, dphi_t_st: 0.06902157464188946, dphi_il: -0.0546941450832618, dphi_k_st: -0.07382533987397953, dphi_a_st: -0.006506309466765768, dphi_a_sw: 0.028213281654538007, bias: -0.5272040637279993}
      swing_ankle: {phi_a_sw: -0.12367409663957117, dphi_a_sw: -0.09755103875528008, bias: 0.03773385917371378}
      hip_adduction: {phi_a_st: 0.2946341271306492, dphi_a_st: -0.06007382652370157, phi_roll: 0.0809645509540437, phi_yaw: -0.07962054838512556, phi_add: 0.23458983471280484, dphi_roll: 0.18650589926430083, dphi_yaw: 0.06944191078452625, dphi_add: 0.008617577571398378, bias: 0.21278939293349156}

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
    learning_rates: {upper_body: 0.9104423089440068, inter_leg: 1.0389965753548465, stance_knee: 0.975329738331206, swing_knee: 0.8085890322771553, stance_ankle: 1.1002665350085181, swing_ankle: 0.9923616593325827, hip_adduction: 0.8973906480851258}
    pd_gains:
      upper_body: {kp: 36.90749724457178, kd: 1.0446970190774172}
      inter_leg: {kp: 28.091655409856198, kd: 0.29742984820308155}
      stance_knee: {kp: 39.53821636160219, kd: 1.2947331560816366}
      swing_knee: {kp: 2.7452127386949012, kd: 0.05177308350026546}
      stance_ankle: {kp: 34.477890629731185, kd: 0.3792230427004558}
      swing_ankle: {kp: 6.846724376844172, kd: 0.3635984096085675}
      hip_adduction: {kp: 15.408309361131577, kd: 1.0240242060728668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.055124744969506756, phi_a_st: -0.42592940270611296, dphi_b: -0.03611016276574517, dphi_k_st: 0.10594898478005593, dphi_k_sw: -0.021600267503285628, dphi_a_st: 0.0635813766248902, bias: -0.5168690025797046}
      inter_leg: {phi_t_st: 0.018188691193925414, phi_il: 0.02211050438899937, phi_k_st: 0.060885431162892495, phi_k_sw: -0.17833644616552718, phi_a_st: 0.1198948095816643, dphi_il: -0.2668480416123554, bias: 0.5063777854433339}
      stance_knee: {phi_k_st: -0.07724128566290837, dphi_k_st: 0.182231856882259, bias: 0.06158164921625511}
      swing_knee: {phi_k_sw: 0.1487524349842426, dphi_k_sw: 0.03132120843868086, bias: -0.1426217829795734}
      stance_ankle: {phi_b: -0.07768851858003815, phi_k_st: 0.027933372399356258, phi_a_st: 0.1733996350774814, phi_a_sw: 0.13861318588313293, dphi_t_st: -0.030898822400581647, dphi_il: -0.03286977971604783, dphi_k_st: -0.0963132582756835, dphi_a_st: 0.008301909135391116, dphi_a_sw: 0.011222955419995498, bias: -0.6029050708061199}
      swing_ankle: {phi_a_sw: 0.04544328776006985, dphi_a_sw: -0.12507797798110448, bias: 0.04957382082251938}
      hip_adduction: {phi_a_st: 0.11274330506200565, dphi_a_st: -0.059479182564628384, phi_roll: 0.07521642184894645, phi_yaw: -0.11299729221629748, phi_add: 0.15475775372823075, dphi_roll: 0.23901717734065725, dphi_yaw: 0.04706816130893657, dphi_add: -0.13715842353850755, bias: 0.20686145178970253}

winner_tournament_mean:
  sil: 77.05997947731643
checksum: 4ba0348662a266c3
