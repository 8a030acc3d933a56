lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 252
generation: 252
evaluations: 37800
generation_rows: 252
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896, 64.45554545585536, 64.3648057604749, 63.30371374422939, 64.51338986752953, 63.803182832565966, 64.71568337466095, 64.48908529110517, 64.89909858318327, 64.07454145366516, 63.8938730928146, 63.195940177683596, 63.10575727218396, 63.62838482416201, 64.36060769163542, 64.70733291905566, 63.75966038579428, 65.38207601646126, 65.30852182598326, 65.03387137512254]
previous_elite_fitness: []
elite_generation: [202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251]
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
    learning_rates: {upper_body: 0.9650032552739227, inter_leg: 1.0154191671265798, stance_knee: 0.9650316637069785, swing_knee: 0.8230841473369039, stance_ankle: 1.0153444751251381, swing_ankle: 1.0354297049428636, hip_adduction: 1.0119169147893299}
    pd_gains:
      upper_body: {kp: 36.88693409781603, kd: 1.1133164925102117}
      inter_leg: {kp: 28.05309980837386, kd: 0.20378308644894436}
      stance_knee: {kp: 39.61594498985477, kd: 1.3041665591411007}
      swing_knee: {kp: 2.7409759288377034, kd: 0.1170494192598935}
      stance_ankle: {kp: 34.4281170724518, kd: 0.4004352779672418}
      swing_ankle: {kp: 6.791872651119486, kd: 0.4350552992578509}
      hip_adduction: {kp: 15.548181594044761, kd: 1.0444022539354358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06739624862065703, phi_a_st: -0.18773213097129338, dphi_b: -0.030310955190308, dphi_k_st: 0.06322987827947994, dphi_k_sw: -0.014485064193716328, dphi_a_st: 0.003075528422287353, bias: -0.4555327590470026}
      inter_leg: {phi_t_st: -0.02269197693404765, phi_il: -0.018834456996830302, phi_k_st: 0.05375656758142594, phi_k_sw: -0.1587275680207499, phi_a_st: 0.04291124356468777, dphi_il: -0.13867457402865374, bias: 0.5110036349844732}
      stance_knee: {phi_k_st: 0.03152048187539307, dphi_k_st: 0.08962758265975666, bias: 0.03767725307598874}
      swing_knee: {phi_k_sw: 0.09144099443358202, dphi_k_sw: -0.01470654000413371, bias: -0.11805338774577934}
      stance_ankle: {phi_b: -0.03894380044398325, phi_k_st: 0.019618121225975466, phi_a_st: 0.049448459839285586, phi_a_sw: 0.09330510992629934, dphi_t_st: -0.033324352561308626, dphi_il: -0.0265884298225232, dphi_k_st: 0.023511276689882094, dphi_a_st: 0.01562929918705817, dphi_a_sw: -0.001939401939703027, bias: -0.5480761500396965}
      swing_ankle: {phi_a_sw: -0.06115114155890094, dphi_a_sw: -0.04809627939086833, bias: 0.06605185307603012}
      hip_adduction: {phi_a_st: 0.11240600734139515, dphi_a_st: -0.05590372312007374, phi_roll: 0.01542680536658068, phi_yaw: -0.09944988673599817, phi_add: 0.10321297585133356, dphi_roll: 0.13431872784112467, dphi_yaw: 0.05456643075968152, dphi_add: -0.044682664432303704, bias: 0.18628812589718458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233799173179659, inter_leg: 1.0567380815367005, stance_knee: 0.9600273352848544, swing_knee: 0.9479657595588918, stance_ankle: 1.0287569100422203, swing_ankle: 1.0212975805886455, hip_adduction: 1.017563941646893}
    pd_gains:
      upper_body: {kp: 36.90898970296013, kd: 1.1007242519399412}
      inter_leg: {kp: 28.06233528159293, kd: 0.19734819635715}
      stance_knee: {kp: 39.55447451473702, kd: 1.3231331735935545}
      swing_knee: {kp: 2.7532600202322484, kd: 0.143730939720004}
      stance_ankle: {kp: 34.45029736033588, kd: 0.3722793807395674}
      swing_ankle: {kp: 6.768719808243568, kd: 0.4070565049684642}
      hip_adduction: {kp: 15.57686148620575, kd: 1.0144001134360894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05896372207444506, phi_a_st: -0.19943343796577143, dphi_b: -0.025878219808196126, dphi_k_st: 0.05586912799316125, dphi_k_sw: -0.0028882249570398926, dphi_a_st: 0.005802324176920641, bias: -0.46646744934770873}
      inter_leg: {phi_t_st: -0.0535891326963609, phi_il: -0.024717627526081077, phi_k_st: 0.044350565768115836, phi_k_sw: -0.11965137625725608, phi_a_st: 0.040505922150068194, dphi_il: -0.1444513384396178, bias: 0.491420938446631}
      stance_knee: {phi_k_st: 0.015138114720067061, dphi_k_st: 0.08795571168215806, bias: 0.04840184316634442}
      swing_knee: {phi_k_sw: 0.10149733740261195, dphi_k_sw: -0.016157741988028718, bias: -0.1188784970581442}
      stance_ankle: {phi_b: -0.029196018545669767, phi_k_st: 0.033882469065479655, phi_a_st: 0.055345138061839584, phi_a_sw: 0.09281461675370226, dphi_t_st: -0.05054550041613991, dphi_il: -0.0273242004263822, dphi_k_st: 0.024345511896089644, dphi_a_st: 0.01858686140055491, dphi_a_sw: -0.01373638579275836, bias: -0.5605194366633953}
      swing_ankle: {phi_a_sw: -0.035650553134827706, dphi_a_sw: -0.06867151194495816, bias: 0.07017445278737429}
      hip_adduction: {phi_a_st: 0.1331833042154857, dphi_a_st: -0.05214778569490364, phi_roll: 0.019962397018344187, phi_yaw: -0.09357163697097566, phi_add: 0.12891254950389952, dphi_roll: 0.13299040870222706, dphi_yaw: 0.044827338232014236, dphi_add: -0.08131076368824593, bias: 0.1860985089412089}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357641610534578, inter_leg: 1.0423915387036224, stance_knee: 0.9678241852143343, swing_knee: 0.9588594725343141, stance_ankle: 1.012612014141444, swing_ankle: 1.025650625810812, hip_adduction: 1.0219556518832167}
    pd_gains:
      upper_body: {kp: 36.92032336729811, kd: 1.085862769769856}
      inter_leg: {kp: 28.055879607875838, kd: 0.19651505506406072}
      stance_knee: {kp: 39.60213598391265, kd: 1.3003912407731177}
      swing_knee: {kp: 2.745095770515619, kd: 0.11043413471279634}
      stance_ankle: {kp: 34.41325189266845, kd: 0.3920276917584027}
      swing_ankle: {kp: 6.7980835618230175, kd: 0.41975810664827873}
      hip_adduction: {kp: 15.569683780368699, kd: 1.0425453192635659}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045822641587061876, phi_a_st: -0.20220495599778, dphi_b: -0.01791818457572605, dphi_k_st: 0.05528574467482103, dphi_k_sw: -0.009612274250364797, dphi_a_st: 0.0010479882068572793, bias: -0.46589034321717954}
      inter_leg: {phi_t_st: -0.04697957370801168, phi_il: -0.008628123833160552, phi_k_st: 0.04211922731666196, phi_k_sw: -0.13793472090851863, phi_a_st: 0.024231640278239916, dphi_il: -0.13450545029788732, bias: 0.49169347801493296}
      stance_knee: {phi_k_st: 0.021912054378991273, dphi_k_st: 0.09472662699075773, bias: 0.07096529758731611}
      swing_knee: {phi_k_sw: 0.10323954353882198, dphi_k_sw: 0.000492627206248741, bias: -0.13113175476242578}
      stance_ankle: {phi_b: -0.03349123456694509, phi_k_st: 0.02108794278663699, phi_a_st: 0.052543015678558146, phi_a_sw: 0.09871629187435109, dphi_t_st: -0.060579539293605045, dphi_il: -0.03250808939638322, dphi_k_st: 0.030376139980745308, dphi_a_st: 0.026039891795736035, dphi_a_sw: 0.007393180223533288, bias: -0.5551789174387498}
      swing_ankle: {phi_a_sw: -0.06703578813293813, dphi_a_sw: -0.04975988193052897, bias: 0.05854751067386299}
      hip_adduction: {phi_a_st: 0.13940291603366578, dphi_a_st: -0.049504869973105936, phi_roll: 0.03377931269123586, phi_yaw: -0.09843604335549075, phi_add: 0.1631870581609761, dphi_roll: 0.13439893173629397, dphi_yaw: 0.07630241726834748, dphi_add: -0.0890146120722558, bias: 0.16303118835775662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9043343754159008, inter_leg: 1.0100409163717181, stance_knee: 0.9545417263503705, swing_knee: 0.8244334480263106, stance_ankle: 1.0273970472692433, swing_ankle: 1.0269579473291888, hip_adduction: 1.0009677702824022}
    pd_gains:
      upper_body: {kp: 36.88581921732912, kd: 1.112870760908527}
      inter_leg: {kp: 28.045893452328887, kd: 0.20136897244781748}
      stance_knee: {kp: 39.62073629088373, kd: 1.3251089873447957}
      swing_knee: {kp: 2.7453218997200644, kd: 0.10557921538332934}
      stance_ankle: {kp: 34.425877660415, kd: 0.3892583028650209}
      swing_ankle: {kp: 6.790932994769939, kd: 0.4189247337931628}
      hip_adduction: {kp: 15.578022242023758, kd: 1.0382157522963091}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07557893743153277, phi_a_st: -0.19514744523788183, dphi_b: -0.03102846879675632, dphi_k_st: 0.07884096786342866, dphi_k_sw: -0.01228451599240521, dphi_a_st: 0.006132094697578611, bias: -0.4452053742452351}
      inter_leg: {phi_t_st: -0.05229867284712513, phi_il: -0.025502722448428918, phi_k_st: 0.06365884527973156, phi_k_sw: -0.11107803956230908, phi_a_st: 0.02100656418420236, dphi_il: -0.15689247065334722, bias: 0.4891728087531691}
      stance_knee: {phi_k_st: 0.02028511543049718, dphi_k_st: 0.10093134179459988, bias: 0.06917293561251758}
      swing_knee: {phi_k_sw: 0.08709884752642887, dphi_k_sw: -0.013443330552053538, bias: -0.15276163297414566}
      stance_ankle: {phi_b: -0.047609332861730275, phi_k_st: 0.0076313696779922845, phi_a_st: 0.07398878981784694, phi_a_sw: 0.08604545706055759, dphi_t_st: -0.02936814650558278, dphi_il: -0.018916335358021986, dphi_k_st: 0.0021576673373110613, dphi_a_st: 0.006817459756686274, dphi_a_sw: -0.004601435828285894, bias: -0.5532215784652162}
      swing_ankle: {phi_a_sw: -0.04636647772746991, dphi_a_sw: -0.08589893766260097, bias: 0.06252462285867084}
      hip_adduction: {phi_a_st: 0.09317125044294419, dphi_a_st: -0.055593058166330235, phi_roll: 0.03625977416020677, phi_yaw: -0.09608744188673177, phi_add: 0.14212904029551007, dphi_roll: 0.13281301058225345, dphi_yaw: 0.037568659676366134, dphi_add: -0.09490416085485437, bias: 0.2047254396502999}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217816027942433, inter_leg: 0.9955322559234777, stance_knee: 0.9596020457441221, swing_knee: 0.9443346447105215, stance_ankle: 1.0317208384682197, swing_ankle: 1.0234751095529326, hip_adduction: 1.0002377322738083}
    pd_gains:
      upper_body: {kp: 36.902633424895065, kd: 1.11766276957132}
      inter_leg: {kp: 28.060082098381212, kd: 0.19276857246399084}
      stance_knee: {kp: 39.6229776490348, kd: 1.3234632390640217}
      swing_knee: {kp: 2.751816076385346, kd: 0.1353148463195068}
      stance_ankle: {kp: 34.44883217819118, kd: 0.39864182232637363}
      swing_ankle: {kp: 6.7873616805047465, kd: 0.4084389344529435}
      hip_adduction: {kp: 15.558362553633222, kd: 1.0115455434313747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06755911881026679, phi_a_st: -0.20215809564798926, dphi_b: -0.022734490239738468, dphi_k_st: 0.053133056167551936, dphi_k_sw: -0.027724338298796763, dphi_a_st: -0.008622545332040052, bias: -0.46773857896579657}
      inter_leg: {phi_t_st: -0.060859464392919685, phi_il: -0.024884283875596973, phi_k_st: 0.05185803163866131, phi_k_sw: -0.13514119900683016, phi_a_st: 0.03147707910913114, dphi_il: -0.14969322934442483, bias: 0.4805375812251028}
      stance_knee: {phi_k_st: 0.014942983755190535, dphi_k_st: 0.07395398686593882, bias: 0.054468353288334145}
      swing_knee: {phi_k_sw: 0.10721964720308524, dphi_k_sw: -0.017590981147380422, bias: -0.12195553397993913}
      stance_ankle: {phi_b: -0.02969273658324234, phi_k_st: 0.03954902265619587, phi_a_st: 0.05179512789900498, phi_a_sw: 0.10881628735377634, dphi_t_st: -0.04479337570226663, dphi_il: -0.03373307434117061, dphi_k_st: 0.013183777642389625, dphi_a_st: 0.02545860373684285, dphi_a_sw: -0.01267352747685938, bias: -0.5623512957381536}
      swing_ankle: {phi_a_sw: -0.030318276312987915, dphi_a_sw: -0.06774478524416355, bias: 0.05723768060786096}
      hip_adduction: {phi_a_st: 0.1389757056802708, dphi_a_st: -0.06679689909707297, phi_roll: 0.0442683318670445, phi_yaw: -0.10472197064598315, phi_add: 0.1333148072759481, dphi_roll: 0.13099051593816724, dphi_yaw: 0.032837348504532404, dphi_add: -0.09119751460863663, bias: 0.18860570346464706}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920202620298502, inter_leg: 1.0092819198630356, stance_knee: 0.9641854913439749, swing_knee: 0.8262078064352472, stance_ankle: 1.0437109129358815, swing_ankle: 1.0283689288866795, hip_adduction: 0.9973077498764888}
    pd_gains:
      upper_body: {kp: 36.868980017486166, kd: 1.101914312489423}
      inter_leg: {kp: 28.03953479118659, kd: 0.21533263549374856}
      stance_knee: {kp: 39.616738755003624, kd: 1.2877421657326664}
      swing_knee: {kp: 2.7498513217317218, kd: 0.105647623133445}
      stance_ankle: {kp: 34.4140581886032, kd: 0.3915124840923721}
      swing_ankle: {kp: 6.796687823545361, kd: 0.42534964470794195}
      hip_adduction: {kp: 15.572120862954083, kd: 1.0267481028862895}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06490875576890921, phi_a_st: -0.1943169359809784, dphi_b: -0.029122784911862352, dphi_k_st: 0.089898443582378, dphi_k_sw: -0.019436917921252756, dphi_a_st: 0.009211635889852954, bias: -0.4477927230717039}
      inter_leg: {phi_t_st: -0.02791740363955573, phi_il: -0.03155674549800472, phi_k_st: 0.06257945281435784, phi_k_sw: -0.10889549435711018, phi_a_st: 0.05451974303649438, dphi_il: -0.15198968154614723, bias: 0.4954830675867906}
      stance_knee: {phi_k_st: 0.02365615738619018, dphi_k_st: 0.11267512406764973, bias: 0.0576524312318632}
      swing_knee: {phi_k_sw: 0.0888956309701275, dphi_k_sw: -0.021348212532435382, bias: -0.11599346449018533}
      stance_ankle: {phi_b: -0.0464414040867614, phi_k_st: -0.003520052229590576, phi_a_st: 0.06263468131321069, phi_a_sw: 0.08396924040309117, dphi_t_st: -0.02732802980687403, dphi_il: -0.0139043709694384, dphi_k_st: 0.006443156781298175, dphi_a_st: 0.017652487050528486, dphi_a_sw: -0.0033586711536448943, bias: -0.5568619271121364}
      swing_ankle: {phi_a_sw: -0.04538249928075681, dphi_a_sw: -0.05625599779852069, bias: 0.05690412409371465}
      hip_adduction: {phi_a_st: 0.10147003441877078, dphi_a_st: -0.04787033038122604, phi_roll: 0.03700837469800268, phi_yaw: -0.09565879910174459, phi_add: 0.12999480840627484, dphi_roll: 0.1402380121547074, dphi_yaw: 0.04459804482620709, dphi_add: -0.09759966364790258, bias: 0.16948260720853614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921219618831441, inter_leg: 0.999219475518391, stance_knee: 0.9616135411996379, swing_knee: 0.8324968658330488, stance_ankle: 1.02005799699414, swing_ankle: 1.0326116751726653, hip_adduction: 1.0040271470926512}
    pd_gains:
      upper_body: {kp: 36.88692637664293, kd: 1.1129790641572543}
      inter_leg: {kp: 28.058674002274646, kd: 0.2029129994911431}
      stance_knee: {kp: 39.61302257794712, kd: 1.3213050090881986}
      swing_knee: {kp: 2.7578245018584076, kd: 0.10554109882288615}
      stance_ankle: {kp: 34.414883733564004, kd: 0.4025216206930559}
      swing_ankle: {kp: 6.786832493231805, kd: 0.4395015996261405}
      hip_adduction: {kp: 15.544754712081907, kd: 1.0186237543252916}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05871111106617551, phi_a_st: -0.1883675972066883, dphi_b: -0.0320466160356566, dphi_k_st: 0.07064938693037401, dphi_k_sw: -0.026446525138164746, dphi_a_st: 0.007735616858182, bias: -0.46808591259671906}
      inter_leg: {phi_t_st: -0.060793786672010464, phi_il: -0.010950107809024907, phi_k_st: 0.04734998330203059, phi_k_sw: -0.13557839414399422, phi_a_st: 0.023248080226499573, dphi_il: -0.14980451082042143, bias: 0.5025741804415622}
      stance_knee: {phi_k_st: 0.015570635929887808, dphi_k_st: 0.0813441748193822, bias: 0.042377639531514466}
      swing_knee: {phi_k_sw: 0.08221465792251435, dphi_k_sw: -0.00333956984577743, bias: -0.1196647248889609}
      stance_ankle: {phi_b: -0.04724409385637007, phi_k_st: 0.0408550368903771, phi_a_st: 0.039267283335550164, phi_a_sw: 0.10391664851903594, dphi_t_st: -0.03153463048895711, dphi_il: -0.006559732623193661, dphi_k_st: 0.03477611727226064, dphi_a_st: 0.003328873393923181, dphi_a_sw: -0.001737994728156857, bias: -0.5795417899792625}
      swing_ankle: {phi_a_sw: -0.053075141832392196, dphi_a_sw: -0.06772029147527757, bias: 0.05026373652866505}
      hip_adduction: {phi_a_st: 0.13892530575976295, dphi_a_st: -0.0632324913767886, phi_roll: 0.01904822805617585, phi_yaw: -0.1117860846784628, phi_add: 0.12343527440052113, dphi_roll: 0.16164844209083576, dphi_yaw: 0.07034392079294756, dphi_add: -0.08464471531673276, bias: 0.16422535092663806}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921219618831441, inter_leg: 0.999219475518391, stance_knee: 0.9616135411996379, swing_knee: 0.8324968658330488, stance_ankle: 1.02005799699414, swing_ankle: 1.0326116751726653, hip_adduction: 1.0040271470926512}
    pd_gains:
      upper_body: {kp: 36.88692637664293, kd: 1.1129790641572543}
      inter_leg: {kp: 28.058674002274646, kd: 0.2029129994911431}
      stance_knee: {kp: 39.61302257794712, kd: 1.3213050090881986}
      swing_knee: {kp: 2.7578245018584076, kd: 0.10554109882288615}
      stance_ankle: {kp: 34.414883733564004, kd: 0.4025216206930559}
      swing_ankle: {kp: 6.786832493231805, kd: 0.4395015996261405}
      hip_adduction: {kp: 15.544754712081907, kd: 1.0186237543252916}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05871111106617551, phi_a_st: -0.1883675972066883, dphi_b: -0.0320466160356566, dphi_k_st: 0.07064938693037401, dphi_k_sw: -0.026446525138164746, dphi_a_st: 0.007735616858182, bias: -0.46808591259671906}
      inter_leg: {phi_t_st: -0.060793786672010464, phi_il: -0.010950107809024907, phi_k_st: 0.04734998330203059, phi_k_sw: -0.13557839414399422, phi_a_st: 0.023248080226499573, dphi_il: -0.14980451082042143, bias: 0.5025741804415622}
      stance_knee: {phi_k_st: 0.015570635929887808, dphi_k_st: 0.0813441748193822, bias: 0.042377639531514466}
      swing_knee: {phi_k_sw: 0.08221465792251435, dphi_k_sw: -0.00333956984577743, bias: -0.1196647248889609}
      stance_ankle: {phi_b: -0.04724409385637007, phi_k_st: 0.0408550368903771, phi_a_st: 0.039267283335550164, phi_a_sw: 0.10391664851903594, dphi_t_st: -0.03153463048895711, dphi_il: -0.006559732623193661, dphi_k_st: 0.03477611727226064, dphi_a_st: 0.003328873393923181, dphi_a_sw: -0.001737994728156857, bias: -0.5795417899792625}
      swing_ankle: {phi_a_sw: -0.053075141832392196, dphi_a_sw: -0.06772029147527757, bias: 0.05026373652866505}
      hip_adduction: {phi_a_st: 0.13892530575976295, dphi_a_st: -0.0632324913767886, phi_roll: 0.01904822805617585, phi_yaw: -0.1117860846784628, phi_add: 0.12343527440052113, dphi_roll: 0.16164844209083576, dphi_yaw: 0.07034392079294756, dphi_add: -0.08464471531673276, bias: 0.16422535092663806}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115515909723148, inter_leg: 0.9737397477141486, stance_knee: 0.9712051091116943, swing_knee: 0.8411156912780755, stance_ankle: 1.0260143654643803, swing_ankle: 1.028052755540335, hip_adduction: 1.0067543213451924}
    pd_gains:
      upper_body: {kp: 36.918976532011726, kd: 1.0983524225987733}
      inter_leg: {kp: 28.066588620142447, kd: 0.22796821987346444}
      stance_knee: {kp: 39.632667949495534, kd: 1.3279431963352433}
      swing_knee: {kp: 2.723378374936822, kd: 0.11099501013586505}
      stance_ankle: {kp: 34.44952969472114, kd: 0.35624183352887234}
      swing_ankle: {kp: 6.717881795684454, kd: 0.41049373903305025}
      hip_adduction: {kp: 15.533124915319467, kd: 1.0467764549881566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.075527236233285, phi_a_st: -0.197343708776825, dphi_b: -0.03321424904554821, dphi_k_st: 0.04763388029672498, dphi_k_sw: -0.02806939380395701, dphi_a_st: 0.029084719781635245, bias: -0.4426942570284459}
      inter_leg: {phi_t_st: -0.027358098887421273, phi_il: -0.023404000049585094, phi_k_st: 0.046109909634764586, phi_k_sw: -0.11356489731506869, phi_a_st: 0.03214478502917759, dphi_il: -0.1555696311434925, bias: 0.4949830595037825}
      stance_knee: {phi_k_st: 0.033590015018943514, dphi_k_st: 0.08386728800231812, bias: 0.03923336214353236}
      swing_knee: {phi_k_sw: 0.09206561275692458, dphi_k_sw: -0.0001863441214138414, bias: -0.13780634432488556}
      stance_ankle: {phi_b: -0.036504150474215444, phi_k_st: 0.01951368561207808, phi_a_st: 0.030276247064893506, phi_a_sw: 0.11396662045737538, dphi_t_st: -0.0200706371995059, dphi_il: -0.015276887389208505, dphi_k_st: -0.0031148207630256257, dphi_a_st: 0.011481341684603057, dphi_a_sw: -0.008118654118504195, bias: -0.5665526943193349}
      swing_ankle: {phi_a_sw: -0.04512811363362478, dphi_a_sw: -0.05198901065037628, bias: 0.03533477941003337}
      hip_adduction: {phi_a_st: 0.11023004296290137, dphi_a_st: -0.0517769035286608, phi_roll: 0.03845028105271561, phi_yaw: -0.11072853853919759, phi_add: 0.10066441437864228, dphi_roll: 0.13219619371268898, dphi_yaw: 0.06328943044180062, dphi_add: -0.10376806503264215, bias: 0.20193596420798804}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309523414028275, inter_leg: 0.9832883462903049, stance_knee: 0.9679581621515849, swing_knee: 0.8431806086249027, stance_ankle: 1.0275341386796095, swing_ankle: 1.0151956010236718, hip_adduction: 1.007203577802317}
    pd_gains:
      upper_body: {kp: 36.87856791240414, kd: 1.120961120250738}
      inter_leg: {kp: 28.076435811169784, kd: 0.19339501265154557}
      stance_knee: {kp: 39.608705527516186, kd: 1.3233885804261523}
      swing_knee: {kp: 2.736074124389738, kd: 0.11171755370654002}
      stance_ankle: {kp: 34.44470402588484, kd: 0.40905912936561833}
      swing_ankle: {kp: 6.714892859964148, kd: 0.42408211975530474}
      hip_adduction: {kp: 15.52705595619212, kd: 1.0452028151808388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07474921168379361, phi_a_st: -0.1897914136832435, dphi_b: -0.032027949101577156, dphi_k_st: 0.056280043653352985, dphi_k_sw: -0.018651469599196457, dphi_a_st: 0.028454060344413876, bias: -0.4454121124413858}
      inter_leg: {phi_t_st: -0.021901236574604972, phi_il: -0.012823891946316567, phi_k_st: 0.038135369531830075, phi_k_sw: -0.11554550438923192, phi_a_st: 0.007409111167568047, dphi_il: -0.12650383798074993, bias: 0.48653464600442775}
      stance_knee: {phi_k_st: 0.023078082901899343, dphi_k_st: 0.07470814324639305, bias: 0.05576870667581789}
      swing_knee: {phi_k_sw: 0.09364693394096633, dphi_k_sw: -0.025334407457188735, bias: -0.1362078742348257}
      stance_ankle: {phi_b: -0.03622302083779238, phi_k_st: 0.02242044180735865, phi_a_st: 0.03957126564809501, phi_a_sw: 0.11142982229640933, dphi_t_st: -0.046141428978836684, dphi_il: -0.014365058170973364, dphi_k_st: 0.00047280285143748354, dphi_a_st: 0.012841845010302912, dphi_a_sw: -0.014363339427006069, bias: -0.5501673629410444}
      swing_ankle: {phi_a_sw: -0.08664338042964054, dphi_a_sw: -0.05643168959586862, bias: 0.06201160617583295}
      hip_adduction: {phi_a_st: 0.09839352000531751, dphi_a_st: -0.07943631121922048, phi_roll: 0.036168456712906714, phi_yaw: -0.13015352869684127, phi_add: 0.10165280777239444, dphi_roll: 0.11770342294962663, dphi_yaw: 0.0681703877582548, dphi_add: -0.0960157518327074, bias: 0.19296595481652085}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9078158255226895, inter_leg: 1.0172915590746283, stance_knee: 0.99256290012391, swing_knee: 0.8464805287407475, stance_ankle: 1.0368248018312716, swing_ankle: 1.0262468516455334, hip_adduction: 1.0080353993405722}
    pd_gains:
      upper_body: {kp: 36.88498717677965, kd: 1.0910900755637232}
      inter_leg: {kp: 28.056975924517843, kd: 0.20696524524122523}
      stance_knee: {kp: 39.6380769940625, kd: 1.306977141972662}
      swing_knee: {kp: 2.7311147709627535, kd: 0.11548815949637468}
      stance_ankle: {kp: 34.42590578610655, kd: 0.3818363082912782}
      swing_ankle: {kp: 6.792607694576061, kd: 0.4149301761445958}
      hip_adduction: {kp: 15.559356088114884, kd: 1.0260808158551562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059877312040568384, phi_a_st: -0.18941876927205734, dphi_b: -0.05395559766637242, dphi_k_st: 0.0734751908762811, dphi_k_sw: -0.021434557729553605, dphi_a_st: 0.004025817855713971, bias: -0.4754188727997898}
      inter_leg: {phi_t_st: -0.05618416359626262, phi_il: -0.033462072309212526, phi_k_st: 0.053551814588859145, phi_k_sw: -0.1319961102878057, phi_a_st: 0.05210810137863309, dphi_il: -0.12727036829039648, bias: 0.4846288502008775}
      stance_knee: {phi_k_st: 0.01624631628951443, dphi_k_st: 0.09121321852892232, bias: 0.057545587327862906}
      swing_knee: {phi_k_sw: 0.06585130387376242, dphi_k_sw: -0.0027595025439478595, bias: -0.14940617568689324}
      stance_ankle: {phi_b: -0.039131267818946054, phi_k_st: 0.013314272338041592, phi_a_st: 0.019986479687634895, phi_a_sw: 0.12666629896301349, dphi_t_st: -0.03374712880131635, dphi_il: -0.02149598164832008, dphi_k_st: 0.0068198893836740136, dphi_a_st: 0.004538711338419687, dphi_a_sw: -0.004568317624062273, bias: -0.5387272505538223}
      swing_ankle: {phi_a_sw: -0.04693499580553192, dphi_a_sw: -0.07530717840222481, bias: 0.05251179086385096}
      hip_adduction: {phi_a_st: 0.09245814941427516, dphi_a_st: -0.0359168778494956, phi_roll: 0.019721619729252314, phi_yaw: -0.10860719062796798, phi_add: 0.12491698104497129, dphi_roll: 0.1353451400309826, dphi_yaw: 0.07203027428522689, dphi_add: -0.04928390530069471, bias: 0.16963745836303176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9081851776090117, inter_leg: 1.0347955081294589, stance_knee: 0.9887390385286563, swing_knee: 0.9377716536736088, stance_ankle: 1.0342720201344622, swing_ankle: 1.033830775447752, hip_adduction: 1.0051254017522446}
    pd_gains:
      upper_body: {kp: 36.8411779115582, kd: 1.1020005963841448}
      inter_leg: {kp: 28.069036427055227, kd: 0.2147435159142406}
      stance_knee: {kp: 39.620809433574294, kd: 1.2964418352742113}
      swing_knee: {kp: 2.745525471580048, kd: 0.11926107947357174}
      stance_ankle: {kp: 34.429172657418135, kd: 0.386280674063207}
      swing_ankle: {kp: 6.722256683945918, kd: 0.42331370667234713}
      hip_adduction: {kp: 15.558288867161258, kd: 1.0532117868803492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06402982671281927, phi_a_st: -0.1729630949278, dphi_b: -0.03520218126619298, dphi_k_st: 0.07731592143498917, dphi_k_sw: -0.021229894610071874, dphi_a_st: 0.0002504713353218002, bias: -0.4663460185870423}
      inter_leg: {phi_t_st: -0.06710052299907485, phi_il: -0.03733750945793664, phi_k_st: 0.06687700855738028, phi_k_sw: -0.142753700888157, phi_a_st: 0.05017542346173205, dphi_il: -0.13110257475513143, bias: 0.47501508017416305}
      stance_knee: {phi_k_st: 0.025156858884531015, dphi_k_st: 0.11608481003794238, bias: 0.05514556761846706}
      swing_knee: {phi_k_sw: 0.08230634688849194, dphi_k_sw: -0.03468150062467247, bias: -0.13275389096009704}
      stance_ankle: {phi_b: -0.031588243139530583, phi_k_st: 0.01658692558112961, phi_a_st: 0.03825816100447527, phi_a_sw: 0.09793116141477509, dphi_t_st: -0.046945291251418546, dphi_il: -0.030390163098968605, dphi_k_st: 0.013522666125314348, dphi_a_st: 0.00462470900351661, dphi_a_sw: 0.008000722195159064, bias: -0.5401718472057312}
      swing_ankle: {phi_a_sw: -0.08429562200443044, dphi_a_sw: -0.050571438558843315, bias: 0.05172003904204864}
      hip_adduction: {phi_a_st: 0.08944874723622251, dphi_a_st: -0.08943941928581844, phi_roll: 0.03816884880944484, phi_yaw: -0.11796870019412309, phi_add: 0.11911012747039659, dphi_roll: 0.15892584297536505, dphi_yaw: 0.05481811655585883, dphi_add: -0.09519154064377698, bias: 0.1658761563538888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9102415681954537, inter_leg: 0.9868685395817534, stance_knee: 0.9730557894786483, swing_knee: 0.8450296291364257, stance_ankle: 1.0321291550645666, swing_ankle: 1.004600916184143, hip_adduction: 1.0064384025772555}
    pd_gains:
      upper_body: {kp: 36.8721645503359, kd: 1.098065014776903}
      inter_leg: {kp: 28.04675628577807, kd: 0.18477937194509014}
      stance_knee: {kp: 39.59937804414451, kd: 1.2994089206101966}
      swing_knee: {kp: 2.745815073445803, kd: 0.10469300688016733}
      stance_ankle: {kp: 34.45366586984521, kd: 0.3893136050730375}
      swing_ankle: {kp: 6.7902771529868025, kd: 0.4423922721574468}
      hip_adduction: {kp: 15.533131723890415, kd: 1.0526744005085806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06569371364418068, phi_a_st: -0.1900539397821295, dphi_b: -0.03643191950126955, dphi_k_st: 0.053630830615314505, dphi_k_sw: -0.020198907324321967, dphi_a_st: 0.030579298300014938, bias: -0.46980342211290455}
      inter_leg: {phi_t_st: -0.019123778595262958, phi_il: -0.010071089447808044, phi_k_st: 0.04813250992607748, phi_k_sw: -0.1518156487949499, phi_a_st: 0.011712360098220766, dphi_il: -0.1551819863661621, bias: 0.5045894693895595}
      stance_knee: {phi_k_st: 0.02336955379801521, dphi_k_st: 0.061173750787145646, bias: 0.06142012344858691}
      swing_knee: {phi_k_sw: 0.11861790854203616, dphi_k_sw: -0.033471600910516555, bias: -0.1394000657675848}
      stance_ankle: {phi_b: -0.03220610550925751, phi_k_st: 0.020884246969024974, phi_a_st: 0.044024559749592504, phi_a_sw: 0.10537197467962404, dphi_t_st: -0.03997399313927724, dphi_il: -0.03167824495391507, dphi_k_st: -0.008173106490922918, dphi_a_st: 0.005811672600552691, dphi_a_sw: -0.008433611737045231, bias: -0.5329839693263531}
      swing_ankle: {phi_a_sw: -0.03443538520566913, dphi_a_sw: -0.04980161644237933, bias: 0.05458189379576617}
      hip_adduction: {phi_a_st: 0.13556210949146563, dphi_a_st: -0.054197103281928664, phi_roll: 0.016426001104768856, phi_yaw: -0.11755215828118695, phi_add: 0.11720061337490988, dphi_roll: 0.12296824743985381, dphi_yaw: 0.09691042313700969, dphi_add: -0.038484045775587346, bias: 0.20281315100391062}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9936090773298136, inter_leg: 1.0579307350380638, stance_knee: 0.9497812923764514, swing_knee: 0.8544412047268287, stance_ankle: 1.0126177989009073, swing_ankle: 0.9992398335298234, hip_adduction: 0.9747826486073767}
    pd_gains:
      upper_body: {kp: 36.87412208050243, kd: 1.1079912178861389}
      inter_leg: {kp: 28.061860031860018, kd: 0.22076648758960077}
      stance_knee: {kp: 39.58493094469528, kd: 1.3026980224851126}
      swing_knee: {kp: 2.7483005237014733, kd: 0.11082975934779755}
      stance_ankle: {kp: 34.43679274118983, kd: 0.39700444134549656}
      swing_ankle: {kp: 6.800105408701961, kd: 0.4271224215537977}
      hip_adduction: {kp: 15.57388559232416, kd: 1.0265683168521014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08182791669387245, phi_a_st: -0.1831732078142819, dphi_b: -0.030818817644564882, dphi_k_st: 0.05830668357577964, dphi_k_sw: -0.026279160392017588, dphi_a_st: 0.00044452874931396897, bias: -0.45729203207512675}
      inter_leg: {phi_t_st: -0.017133071053526395, phi_il: -0.039262701349775886, phi_k_st: 0.048347398692299176, phi_k_sw: -0.16535352435273046, phi_a_st: 0.061830524191478775, dphi_il: -0.13721175759423324, bias: 0.4904710446098223}
      stance_knee: {phi_k_st: 0.024719672150129872, dphi_k_st: 0.08268630328856093, bias: 0.08307048031976134}
      swing_knee: {phi_k_sw: 0.07348130677494005, dphi_k_sw: -0.018963550285543303, bias: -0.1287827290263501}
      stance_ankle: {phi_b: -0.033432641383389076, phi_k_st: 0.029190589321207397, phi_a_st: 0.0029604572766552383, phi_a_sw: 0.1204322104100423, dphi_t_st: -0.016915070634805913, dphi_il: -0.020433655600131214, dphi_k_st: 0.004270406455338492, dphi_a_st: 0.011474004906445635, dphi_a_sw: -0.014752333635230824, bias: -0.5418987207936475}
      swing_ankle: {phi_a_sw: -0.036816071669398716, dphi_a_sw: -0.06867941525287533, bias: 0.044826057638997725}
      hip_adduction: {phi_a_st: 0.12221198710146353, dphi_a_st: -0.039764326061746555, phi_roll: 0.034191346786355735, phi_yaw: -0.10527663700747043, phi_add: 0.11589739494032925, dphi_roll: 0.13592270749487106, dphi_yaw: 0.10259092440531782, dphi_add: -0.04727440227963843, bias: 0.16160137377396333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0110688063392421, inter_leg: 1.0105575692105693, stance_knee: 0.9629599416549771, swing_knee: 0.8428617992881547, stance_ankle: 1.0255403885091634, swing_ankle: 1.0130632795364554, hip_adduction: 1.0034059675651}
    pd_gains:
      upper_body: {kp: 36.86920232871424, kd: 1.1000795737926996}
      inter_leg: {kp: 28.042546185807783, kd: 0.2056211601652888}
      stance_knee: {kp: 39.585588382858894, kd: 1.2964257124493501}
      swing_knee: {kp: 2.7559944252382547, kd: 0.11217773287932109}
      stance_ankle: {kp: 34.43017973425875, kd: 0.3865854669492805}
      swing_ankle: {kp: 6.802897733138597, kd: 0.43350053892034424}
      hip_adduction: {kp: 15.575821246854781, kd: 1.0167807832930165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06871961409404809, phi_a_st: -0.19360528314303996, dphi_b: -0.023808232105329133, dphi_k_st: 0.0680498382327723, dphi_k_sw: -0.01223405373943368, dphi_a_st: 0.017235502813080884, bias: -0.4446946501230599}
      inter_leg: {phi_t_st: -0.056203937511280465, phi_il: -0.023586050522389403, phi_k_st: 0.0789003185132768, phi_k_sw: -0.1562789723676652, phi_a_st: 0.05813556584456113, dphi_il: -0.15913002214029934, bias: 0.5003916543010393}
      stance_knee: {phi_k_st: 0.012395314838467354, dphi_k_st: 0.06935133902967858, bias: 0.06986630586115511}
      swing_knee: {phi_k_sw: 0.06783124919950219, dphi_k_sw: -0.004364320645699737, bias: -0.134113806452953}
      stance_ankle: {phi_b: -0.03844938577791358, phi_k_st: 0.025183915009673347, phi_a_st: 0.0639137961498803, phi_a_sw: 0.1153470091144566, dphi_t_st: -0.02955399383732783, dphi_il: -0.02484320394165955, dphi_k_st: 0.00888532148848823, dphi_a_st: 0.020176215646839486, dphi_a_sw: -0.005227487698126436, bias: -0.5622350970921672}
      swing_ankle: {phi_a_sw: -0.022761939885017436, dphi_a_sw: -0.048501304454805064, bias: 0.05515695154664228}
      hip_adduction: {phi_a_st: 0.11854749929343272, dphi_a_st: -0.04660289980508835, phi_roll: 0.023897110012237974, phi_yaw: -0.11872022127716884, phi_add: 0.11342247402912145, dphi_roll: 0.121671192502069, dphi_yaw: 0.08315875896499673, dphi_add: -0.09553204419809329, bias: 0.19799122872731667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.021823283555981, inter_leg: 1.0027101680693737, stance_knee: 0.9685741128584411, swing_knee: 0.8358665965797589, stance_ankle: 1.0286980011346107, swing_ankle: 1.020581220179536, hip_adduction: 1.0149828951592295}
    pd_gains:
      upper_body: {kp: 36.87263107379425, kd: 1.0870563830936129}
      inter_leg: {kp: 28.043884611695184, kd: 0.2013588270652738}
      stance_knee: {kp: 39.633126626887126, kd: 1.294569470521554}
      swing_knee: {kp: 2.7318321002165455, kd: 0.10612818039092028}
      stance_ankle: {kp: 34.43122196725973, kd: 0.3889676090268126}
      swing_ankle: {kp: 6.783879697353137, kd: 0.43260874781583447}
      hip_adduction: {kp: 15.530721071786905, kd: 1.0579197596346308}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06734619193890842, phi_a_st: -0.18572182239470897, dphi_b: -0.04758208242563453, dphi_k_st: 0.06553256376098746, dphi_k_sw: -0.031289139584558555, dphi_a_st: -0.01958502538519768, bias: -0.4637803231226089}
      inter_leg: {phi_t_st: -0.06606832260719125, phi_il: -0.022351991684888557, phi_k_st: 0.04399754675428138, phi_k_sw: -0.16037040076519202, phi_a_st: 0.057603370488787255, dphi_il: -0.15077757899664246, bias: 0.49646182392902777}
      stance_knee: {phi_k_st: -0.002393671944778839, dphi_k_st: 0.07187538141546432, bias: 0.07816605454425622}
      swing_knee: {phi_k_sw: 0.0697261101839444, dphi_k_sw: 0.015433987692757414, bias: -0.11851901924867633}
      stance_ankle: {phi_b: -0.0376730544272913, phi_k_st: 0.01775079617970343, phi_a_st: 0.013959653469981891, phi_a_sw: 0.10918287834368202, dphi_t_st: -0.014848011612503625, dphi_il: -0.019898602596196843, dphi_k_st: 0.048443126222287074, dphi_a_st: 0.01818740298432511, dphi_a_sw: -0.00983514629304958, bias: -0.5499145217935446}
      swing_ankle: {phi_a_sw: -0.026066681186222976, dphi_a_sw: -0.04647140020734537, bias: 0.03616187603274545}
      hip_adduction: {phi_a_st: 0.12696838747531752, dphi_a_st: -0.04510895577366725, phi_roll: 0.04740814322744507, phi_yaw: -0.11766075001391271, phi_add: 0.08641100632990564, dphi_roll: 0.12854272430568037, dphi_yaw: 0.06513169069448237, dphi_add: -0.08034875221124285, bias: 0.16509463420990644}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9058838709809116, inter_leg: 1.004719332647037, stance_knee: 0.9951260008518152, swing_knee: 0.8451727026843606, stance_ankle: 1.03344777412506, swing_ankle: 1.0313088305067066, hip_adduction: 1.0045062373271094}
    pd_gains:
      upper_body: {kp: 36.857351844737195, kd: 1.1181688879862253}
      inter_leg: {kp: 28.076042849936687, kd: 0.20089674308876992}
      stance_knee: {kp: 39.63535221439898, kd: 1.3102325479565857}
      swing_knee: {kp: 2.73377953400397, kd: 0.11953937625658652}
      stance_ankle: {kp: 34.46766929686828, kd: 0.3824994240268819}
      swing_ankle: {kp: 6.776589844793535, kd: 0.4482453513196629}
      hip_adduction: {kp: 15.52710151195516, kd: 1.0570541012603554}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0726074614098352, phi_a_st: -0.17952065700929373, dphi_b: -0.03757343915854742, dphi_k_st: 0.07128412672572214, dphi_k_sw: -0.024741270061731185, dphi_a_st: -0.0067324088268163745, bias: -0.46305806675380606}
      inter_leg: {phi_t_st: -0.05151867675082612, phi_il: -0.016527684881253855, phi_k_st: 0.04723626802676264, phi_k_sw: -0.15421308606844245, phi_a_st: 0.05572515703935657, dphi_il: -0.1428350580163265, bias: 0.51016722635596}
      stance_knee: {phi_k_st: -0.0037260318576755524, dphi_k_st: 0.06277068782452315, bias: 0.06715181148758463}
      swing_knee: {phi_k_sw: 0.0880687092444489, dphi_k_sw: -0.045497322965651676, bias: -0.1160724232649934}
      stance_ankle: {phi_b: -0.04294504382754388, phi_k_st: 0.0022242289723096607, phi_a_st: 0.01460562766771175, phi_a_sw: 0.10931448813102403, dphi_t_st: -0.03908625777337878, dphi_il: -0.03147483532085748, dphi_k_st: 0.0471744867429265, dphi_a_st: 0.004356647284170106, dphi_a_sw: 0.011235838844987543, bias: -0.5362017636734089}
      swing_ankle: {phi_a_sw: -0.09879661685271042, dphi_a_sw: -0.05943539397031025, bias: 0.08150608048574544}
      hip_adduction: {phi_a_st: 0.15298595160237866, dphi_a_st: -0.05431001392635863, phi_roll: 0.035525311923528306, phi_yaw: -0.11016224293761268, phi_add: 0.14126715318719055, dphi_roll: 0.10531364462940332, dphi_yaw: 0.07147022302848402, dphi_add: -0.09903871725996134, bias: 0.19100641923124245}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0019965933246084, inter_leg: 0.9847324595147711, stance_knee: 0.9768336403636172, swing_knee: 0.8297324853017957, stance_ankle: 1.0278685444603102, swing_ankle: 1.0101764130299344, hip_adduction: 0.9742279928130344}
    pd_gains:
      upper_body: {kp: 36.875708393491806, kd: 1.0790431140356636}
      inter_leg: {kp: 28.07276590115931, kd: 0.2026356231857203}
      stance_knee: {kp: 39.638563399428435, kd: 1.3043634384857625}
      swing_knee: {kp: 2.753791004730005, kd: 0.08542216001236652}
      stance_ankle: {kp: 34.434424706313095, kd: 0.3787244609010326}
      swing_ankle: {kp: 6.779684056030568, kd: 0.44130947765474515}
      hip_adduction: {kp: 15.534161859516535, kd: 1.0714398568527548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05992707630652528, phi_a_st: -0.16861704591770008, dphi_b: -0.015559479557732602, dphi_k_st: 0.0574292676244321, dphi_k_sw: -0.012137341644871031, dphi_a_st: 0.035229811577804415, bias: -0.4369535196191798}
      inter_leg: {phi_t_st: -0.020565149252728194, phi_il: -0.020609264959975032, phi_k_st: 0.0708995526799936, phi_k_sw: -0.18689385595507108, phi_a_st: 0.057861293405419234, dphi_il: -0.15974958685306298, bias: 0.4959002979173758}
      stance_knee: {phi_k_st: 0.02290575562771133, dphi_k_st: 0.06687168721329355, bias: 0.08426063202632933}
      swing_knee: {phi_k_sw: 0.09639503338685328, dphi_k_sw: 0.009562625330617315, bias: -0.14021694292638148}
      stance_ankle: {phi_b: -0.046165831165466395, phi_k_st: 0.024009228237323557, phi_a_st: 0.010257050168325706, phi_a_sw: 0.11202210916826107, dphi_t_st: -0.0155184311900148, dphi_il: -0.020167357298300666, dphi_k_st: 0.04553585561799971, dphi_a_st: 0.00662788660428792, dphi_a_sw: -0.006362838135948971, bias: -0.5487535137939615}
      swing_ankle: {phi_a_sw: -0.03419648707546966, dphi_a_sw: -0.05063829749274114, bias: 0.04370117133941372}
      hip_adduction: {phi_a_st: 0.1414725611948841, dphi_a_st: -0.05079957148193194, phi_roll: 0.04657000531614871, phi_yaw: -0.1375760871265172, phi_add: 0.08841217870633034, dphi_roll: 0.12975768535225696, dphi_yaw: 0.06689316130796098, dphi_add: -0.0786680783603468, bias: 0.1893154388897545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8853997278192461, inter_leg: 1.0334678831851773, stance_knee: 0.9844712385171736, swing_knee: 0.8263054402657087, stance_ankle: 1.0246326872461657, swing_ankle: 1.00870184349795, hip_adduction: 0.997105550368891}
    pd_gains:
      upper_body: {kp: 36.867070170105734, kd: 1.1212926635604528}
      inter_leg: {kp: 28.06630061553318, kd: 0.20355559003358845}
      stance_knee: {kp: 39.635281321289476, kd: 1.284701152086152}
      swing_knee: {kp: 2.7557741768622437, kd: 0.10626017096038737}
      stance_ankle: {kp: 34.438655463933024, kd: 0.3620907326779542}
      swing_ankle: {kp: 6.771446696989186, kd: 0.42079376022313414}
      hip_adduction: {kp: 15.563470939494179, kd: 1.0167909117718272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05637280078019693, phi_a_st: -0.18848707840624576, dphi_b: -0.038769322672240494, dphi_k_st: 0.0624876041043495, dphi_k_sw: -0.007784030263362184, dphi_a_st: 0.013367469060203077, bias: -0.4654707340120997}
      inter_leg: {phi_t_st: -0.035178727426289476, phi_il: -0.009564359059891753, phi_k_st: 0.052822643261881234, phi_k_sw: -0.1360920783784858, phi_a_st: 0.05750140974324165, dphi_il: -0.16015797750342647, bias: 0.49673296758507945}
      stance_knee: {phi_k_st: 0.009754640945083378, dphi_k_st: 0.04618204641271388, bias: 0.07622786597074939}
      swing_knee: {phi_k_sw: 0.05894784702462612, dphi_k_sw: 0.026040480966348326, bias: -0.1506505050188982}
      stance_ankle: {phi_b: -0.03871514511999469, phi_k_st: 0.014615747378323453, phi_a_st: 0.019325258336450695, phi_a_sw: 0.12333334374621403, dphi_t_st: -0.018607519112169676, dphi_il: -0.024687954926639024, dphi_k_st: 0.005640585164683994, dphi_a_st: -0.001762647712077305, dphi_a_sw: -0.007249415673671218, bias: -0.5445656972344642}
      swing_ankle: {phi_a_sw: -0.021580031326424567, dphi_a_sw: -0.05170543843302785, bias: 0.04908608870795018}
      hip_adduction: {phi_a_st: 0.1350991095219802, dphi_a_st: -0.062407498708073245, phi_roll: 0.05223024148648209, phi_yaw: -0.1243665287748521, phi_add: 0.11016179904811002, dphi_roll: 0.13534209637850322, dphi_yaw: 0.07671671586296536, dphi_add: -0.11397304495899925, bias: 0.1597350640189533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248325261729082, inter_leg: 1.0029236853899681, stance_knee: 1.0016591574292961, swing_knee: 0.8495541125350166, stance_ankle: 1.0378963193352915, swing_ankle: 1.0045037490254798, hip_adduction: 1.0157407197803876}
    pd_gains:
      upper_body: {kp: 36.86236495102348, kd: 1.1153537481734699}
      inter_leg: {kp: 28.0415859488178, kd: 0.19516030766509412}
      stance_knee: {kp: 39.639393907855464, kd: 1.3122169521657048}
      swing_knee: {kp: 2.7631672003270378, kd: 0.09902359788191298}
      stance_ankle: {kp: 34.46652078957592, kd: 0.38051081471920656}
      swing_ankle: {kp: 6.777715796329735, kd: 0.4374245936171749}
      hip_adduction: {kp: 15.522670331150032, kd: 1.0250784570660572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060368746579108255, phi_a_st: -0.18693001586412317, dphi_b: -0.039613184435376744, dphi_k_st: 0.07261345782803989, dphi_k_sw: -0.018185665765575825, dphi_a_st: -0.0062813631210527476, bias: -0.4545759344644488}
      inter_leg: {phi_t_st: -0.047321900408773036, phi_il: -0.01076790198335402, phi_k_st: 0.04333812414146971, phi_k_sw: -0.14356544235976942, phi_a_st: 0.05595490039885794, dphi_il: -0.14302218554687887, bias: 0.5023241022250008}
      stance_knee: {phi_k_st: -0.006955956336915397, dphi_k_st: 0.059620640002431675, bias: 0.06701334104047063}
      swing_knee: {phi_k_sw: 0.09378255958890173, dphi_k_sw: -0.025339305291870486, bias: -0.1385660601534933}
      stance_ankle: {phi_b: -0.03231300998980546, phi_k_st: 0.015496295203141065, phi_a_st: 0.016953237175794993, phi_a_sw: 0.09301508151764515, dphi_t_st: -0.05826510197893824, dphi_il: -0.027260489398602948, dphi_k_st: 0.0013524557726905405, dphi_a_st: 0.016904081264280394, dphi_a_sw: -0.0015944374533485217, bias: -0.5321633388028376}
      swing_ankle: {phi_a_sw: -0.06203843774841908, dphi_a_sw: -0.060492564619596755, bias: 0.05046610548042937}
      hip_adduction: {phi_a_st: 0.15257037585103128, dphi_a_st: -0.04726876630198443, phi_roll: -0.01572206982929159, phi_yaw: -0.12130838855799553, phi_add: 0.10404699245792068, dphi_roll: 0.09692859823745077, dphi_yaw: 0.07678978352738641, dphi_add: -0.07939003354188565, bias: 0.20162672136325774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9912257145987537, inter_leg: 1.0195210458107817, stance_knee: 0.9539488303737411, swing_knee: 0.8301030834396524, stance_ankle: 1.033856726764873, swing_ankle: 1.0385482666835943, hip_adduction: 1.0036682726090258}
    pd_gains:
      upper_body: {kp: 36.86670526955414, kd: 1.1136265491727764}
      inter_leg: {kp: 28.077145410521602, kd: 0.19353447923794964}
      stance_knee: {kp: 39.63009463957387, kd: 1.3073403836582482}
      swing_knee: {kp: 2.7456077434478963, kd: 0.12604549861496678}
      stance_ankle: {kp: 34.45979210820352, kd: 0.39477476616388196}
      swing_ankle: {kp: 6.782155993713098, kd: 0.44583756864925644}
      hip_adduction: {kp: 15.526520652998014, kd: 1.056216276817695}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06393578701114147, phi_a_st: -0.18796101379791313, dphi_b: -0.02765189244213146, dphi_k_st: 0.06647949035913056, dphi_k_sw: -0.021299463891476935, dphi_a_st: -0.00271833556081982, bias: -0.4661953234120259}
      inter_leg: {phi_t_st: -0.06305606164894031, phi_il: -0.019515389471967542, phi_k_st: 0.07323962206650056, phi_k_sw: -0.1548861899028411, phi_a_st: 0.06701701532696368, dphi_il: -0.16621996866573324, bias: 0.4989782849501019}
      stance_knee: {phi_k_st: 0.0008241194648265053, dphi_k_st: 0.10165983937842774, bias: 0.06586165639562452}
      swing_knee: {phi_k_sw: 0.10669826802966023, dphi_k_sw: -0.023673949609922234, bias: -0.14748894674637794}
      stance_ankle: {phi_b: -0.034952253052038834, phi_k_st: 0.012024157925934012, phi_a_st: 0.032760217066555956, phi_a_sw: 0.11248611640143938, dphi_t_st: -0.062135458237203754, dphi_il: -0.040683629761436045, dphi_k_st: 0.04184889295887433, dphi_a_st: 0.032627752100325855, dphi_a_sw: 0.003572534606112074, bias: -0.5391654002629366}
      swing_ankle: {phi_a_sw: -0.040525876038189294, dphi_a_sw: -0.0762490961192306, bias: 0.06438268716069771}
      hip_adduction: {phi_a_st: 0.09167395677444765, dphi_a_st: -0.03267553522787662, phi_roll: 0.036109585685059155, phi_yaw: -0.1318205278537409, phi_add: 0.10426155422140947, dphi_roll: 0.16250819768131713, dphi_yaw: 0.08189592999790979, dphi_add: -0.09816637381777486, bias: 0.20072095404446308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9345254765153672, inter_leg: 1.0131016174153233, stance_knee: 0.9578470988241922, swing_knee: 0.865177178485978, stance_ankle: 1.027888887915774, swing_ankle: 1.0463699082834799, hip_adduction: 0.9991801657239743}
    pd_gains:
      upper_body: {kp: 36.8664684641008, kd: 1.1200051666445645}
      inter_leg: {kp: 28.039912828882482, kd: 0.21040084947914886}
      stance_knee: {kp: 39.63849094840348, kd: 1.3143812765738156}
      swing_knee: {kp: 2.7677555588737883, kd: 0.10091426468684782}
      stance_ankle: {kp: 34.397301481824215, kd: 0.364198902636732}
      swing_ankle: {kp: 6.787414906048933, kd: 0.4294910553727337}
      hip_adduction: {kp: 15.53267854599471, kd: 1.0445308349954385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06048707142796884, phi_a_st: -0.18549835629688857, dphi_b: -0.03774123350415396, dphi_k_st: 0.07724364658943457, dphi_k_sw: -0.023389386503611227, dphi_a_st: 0.017625099191152804, bias: -0.45959756920103223}
      inter_leg: {phi_t_st: -0.05755325068020804, phi_il: -0.013031681268503275, phi_k_st: 0.04763321250442509, phi_k_sw: -0.15874497045316321, phi_a_st: 0.040214189753026576, dphi_il: -0.1509241702137615, bias: 0.5083233032508384}
      stance_knee: {phi_k_st: 0.01027982243543526, dphi_k_st: 0.05578125132631549, bias: 0.05988662386550452}
      swing_knee: {phi_k_sw: 0.06108221268170285, dphi_k_sw: 0.004542553359573876, bias: -0.13905626035712684}
      stance_ankle: {phi_b: -0.027783791806355596, phi_k_st: 0.011955044525817993, phi_a_st: 0.030170428431213717, phi_a_sw: 0.10620899808730375, dphi_t_st: -0.07888603650088642, dphi_il: -0.032744499840666665, dphi_k_st: -0.002639848874034246, dphi_a_st: 0.015862694845080887, dphi_a_sw: 0.0017595111062681343, bias: -0.5526259586553429}
      swing_ankle: {phi_a_sw: -0.011399981297973582, dphi_a_sw: -0.0581156138798499, bias: 0.05670576201354003}
      hip_adduction: {phi_a_st: 0.1255208018546919, dphi_a_st: -0.08537484573692766, phi_roll: 0.006866473278879641, phi_yaw: -0.11685225640996644, phi_add: 0.12731738820114288, dphi_roll: 0.08633249869649058, dphi_yaw: 0.06831852659438943, dphi_add: -0.08589431865049715, bias: 0.17551105839574488}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234103068024987, inter_leg: 1.01579806722617, stance_knee: 0.9921400925431665, swing_knee: 0.8408841608673591, stance_ankle: 1.0239688573815318, swing_ankle: 1.0027214728006386, hip_adduction: 1.0206859667002357}
    pd_gains:
      upper_body: {kp: 36.86779608029567, kd: 1.124930218287711}
      inter_leg: {kp: 28.02790108159474, kd: 0.20821780511399224}
      stance_knee: {kp: 39.63623994855783, kd: 1.3139707403631158}
      swing_knee: {kp: 2.7767283571489503, kd: 0.09942686111064378}
      stance_ankle: {kp: 34.43686062525221, kd: 0.3906170287997677}
      swing_ankle: {kp: 6.701940662929821, kd: 0.4342835105084647}
      hip_adduction: {kp: 15.527722188969909, kd: 1.0102228774128563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05770062391484797, phi_a_st: -0.1796686312346518, dphi_b: -0.04746555971638201, dphi_k_st: 0.0670064931932433, dphi_k_sw: -0.01842505138788222, dphi_a_st: -0.01228959818206391, bias: -0.4646156145715874}
      inter_leg: {phi_t_st: -0.03929095558812502, phi_il: -0.009326081707064136, phi_k_st: 0.05875992065289092, phi_k_sw: -0.16404532361682755, phi_a_st: 0.045788180235351326, dphi_il: -0.14078281421819555, bias: 0.5080804213214016}
      stance_knee: {phi_k_st: 0.011703350933334, dphi_k_st: 0.05496829181173992, bias: 0.05700156193698177}
      swing_knee: {phi_k_sw: 0.06793661384112268, dphi_k_sw: -0.026812673338836527, bias: -0.13773064422905462}
      stance_ankle: {phi_b: -0.028841370942346657, phi_k_st: 0.02210622526101349, phi_a_st: 0.056303368126557625, phi_a_sw: 0.08848605644808204, dphi_t_st: -0.08014538204996897, dphi_il: -0.03648120131677414, dphi_k_st: 0.002678639665602082, dphi_a_st: 0.01198781764479627, dphi_a_sw: 0.002278046844667463, bias: -0.5434829845939759}
      swing_ankle: {phi_a_sw: -0.005618726032596033, dphi_a_sw: -0.06525481960579971, bias: 0.07114107730927924}
      hip_adduction: {phi_a_st: 0.11285439822966528, dphi_a_st: -0.08037541701118664, phi_roll: 0.004440360920554208, phi_yaw: -0.12362127785122397, phi_add: 0.10749884803350676, dphi_roll: 0.18154899795421406, dphi_yaw: 0.07895209021203727, dphi_add: -0.09038113448139759, bias: 0.18323540214399642}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184668989408169, inter_leg: 1.0219502512925263, stance_knee: 1.0004615820582123, swing_knee: 0.8339932831963649, stance_ankle: 1.0274821512783283, swing_ankle: 0.9965174660055067, hip_adduction: 1.0293899156157387}
    pd_gains:
      upper_body: {kp: 36.865177738784325, kd: 1.128541542335355}
      inter_leg: {kp: 28.027828034514187, kd: 0.20309584457776997}
      stance_knee: {kp: 39.64336025212464, kd: 1.3150226103498266}
      swing_knee: {kp: 2.7785297092896037, kd: 0.0940337958671495}
      stance_ankle: {kp: 34.43073994401569, kd: 0.39105631624681975}
      swing_ankle: {kp: 6.707431923871625, kd: 0.434880453979346}
      hip_adduction: {kp: 15.5346800011374, kd: 1.0079119461098964}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05484034198336133, phi_a_st: -0.1858505262556119, dphi_b: -0.0510986465373513, dphi_k_st: 0.0640203713258572, dphi_k_sw: -0.0174742583369165, dphi_a_st: -0.008383559289861304, bias: -0.46401380385536234}
      inter_leg: {phi_t_st: -0.039129877627345364, phi_il: -0.0055023883867153876, phi_k_st: 0.06254104248377079, phi_k_sw: -0.1636458536163194, phi_a_st: 0.03825204768264599, dphi_il: -0.13577850507424916, bias: 0.5022502472826921}
      stance_knee: {phi_k_st: 0.012566629988907355, dphi_k_st: 0.04503980239236388, bias: 0.05839159142353532}
      swing_knee: {phi_k_sw: 0.060805418612652685, dphi_k_sw: -0.021712329651051285, bias: -0.13866384332923437}
      stance_ankle: {phi_b: -0.02722424509729916, phi_k_st: 0.023864179671764636, phi_a_st: 0.04806411403952816, phi_a_sw: 0.08565667876687237, dphi_t_st: -0.08193046569931177, dphi_il: -0.03721561256892393, dphi_k_st: 0.010011890391050115, dphi_a_st: 0.011368516665435114, dphi_a_sw: 0.005063560397188153, bias: -0.5403742578862863}
      swing_ankle: {phi_a_sw: 0.002823601652914204, dphi_a_sw: -0.07130545435470588, bias: 0.06260840435243065}
      hip_adduction: {phi_a_st: 0.11747812990660152, dphi_a_st: -0.07673364337560193, phi_roll: 0.0003903111677665029, phi_yaw: -0.12308657545232292, phi_add: 0.11542268929567528, dphi_roll: 0.1869364141263503, dphi_yaw: 0.08663658410880404, dphi_add: -0.09319561912553391, bias: 0.18477696933300386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286269329447054, inter_leg: 1.006995999821964, stance_knee: 0.9862154742018208, swing_knee: 0.8538879012878912, stance_ankle: 1.0225178614435702, swing_ankle: 0.9940839622417883, hip_adduction: 1.001578347527759}
    pd_gains:
      upper_body: {kp: 36.86252809806968, kd: 1.114111637840729}
      inter_leg: {kp: 28.051704059088838, kd: 0.22804225485622756}
      stance_knee: {kp: 39.644008768162315, kd: 1.3113687145597153}
      swing_knee: {kp: 2.736489492073075, kd: 0.10772395512968304}
      stance_ankle: {kp: 34.47192017182645, kd: 0.4324925618199645}
      swing_ankle: {kp: 6.795599378069516, kd: 0.4487212307076039}
      hip_adduction: {kp: 15.53229188057614, kd: 1.0714391337870097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04281163616487263, phi_a_st: -0.19007369056092027, dphi_b: -0.03737843123476697, dphi_k_st: 0.10181681151019219, dphi_k_sw: -0.01021849802723121, dphi_a_st: -0.016119596461731445, bias: -0.4716924012711327}
      inter_leg: {phi_t_st: -0.05012134773780812, phi_il: -0.01493424643132669, phi_k_st: 0.052473029351429654, phi_k_sw: -0.14558157754024514, phi_a_st: 0.04971063486736426, dphi_il: -0.15144299538013073, bias: 0.49895885930419376}
      stance_knee: {phi_k_st: 0.016587634309157478, dphi_k_st: 0.0508169625389327, bias: 0.07301433574652398}
      swing_knee: {phi_k_sw: 0.09403194068424937, dphi_k_sw: 0.02200983321797805, bias: -0.13575507689341998}
      stance_ankle: {phi_b: -0.026666245564732557, phi_k_st: 0.015182648085415439, phi_a_st: 0.0652464102691989, phi_a_sw: 0.11139374573057456, dphi_t_st: -0.059711028745627975, dphi_il: -0.029026713523506838, dphi_k_st: -0.015734667247708636, dphi_a_st: 0.051503504571877703, dphi_a_sw: 0.006248035955621498, bias: -0.5375728847184194}
      swing_ankle: {phi_a_sw: -0.010928221451632924, dphi_a_sw: -0.06496440835624187, bias: 0.06148433771117667}
      hip_adduction: {phi_a_st: 0.16507852197907072, dphi_a_st: -0.03994183311983243, phi_roll: 0.029457087995479112, phi_yaw: -0.13965785971652658, phi_add: 0.11521438520915021, dphi_roll: 0.09959046089218208, dphi_yaw: 0.07600500842386822, dphi_add: -0.1209486452921971, bias: 0.19297885122329242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9980040600982525, inter_leg: 1.0551662060849334, stance_knee: 0.9212913463668626, swing_knee: 0.847102956885751, stance_ankle: 1.0385830375019998, swing_ankle: 1.0103802712217922, hip_adduction: 0.9957595967349989}
    pd_gains:
      upper_body: {kp: 36.86744540934424, kd: 1.1059717978869479}
      inter_leg: {kp: 28.050878174672047, kd: 0.20789678645392318}
      stance_knee: {kp: 39.627664285677454, kd: 1.3113101076186686}
      swing_knee: {kp: 2.771958135494758, kd: 0.10842627868069157}
      stance_ankle: {kp: 34.45945020575559, kd: 0.37471132009820135}
      swing_ankle: {kp: 6.769442367008051, kd: 0.41792226497071333}
      hip_adduction: {kp: 15.53360136482777, kd: 1.0454337482239666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07139941139422479, phi_a_st: -0.18187191152251564, dphi_b: -0.044996961426065143, dphi_k_st: 0.08444663754599378, dphi_k_sw: -0.01162993505278295, dphi_a_st: -0.010806184188360574, bias: -0.46612272305526753}
      inter_leg: {phi_t_st: -0.040737148595268675, phi_il: -0.008877669611478591, phi_k_st: 0.055392300102151355, phi_k_sw: -0.15724881367242474, phi_a_st: 0.03855984871866759, dphi_il: -0.1682827985017243, bias: 0.4939431456903205}
      stance_knee: {phi_k_st: -0.00040976464124026744, dphi_k_st: 0.08292824580845576, bias: 0.06991418122403179}
      swing_knee: {phi_k_sw: 0.08513227139665183, dphi_k_sw: -0.045110762087391974, bias: -0.1314060313076539}
      stance_ankle: {phi_b: -0.026833044443871808, phi_k_st: 0.012776524570497872, phi_a_st: 0.024007325744779064, phi_a_sw: 0.10843534880007392, dphi_t_st: -0.04907428815362116, dphi_il: -0.03036964558987518, dphi_k_st: 0.018879722118884026, dphi_a_st: 0.007194786286295577, dphi_a_sw: 0.0072327363168966635, bias: -0.527310342273704}
      swing_ankle: {phi_a_sw: -0.057905529783717546, dphi_a_sw: -0.047598009521849546, bias: 0.038995656032157135}
      hip_adduction: {phi_a_st: 0.13424030462879963, dphi_a_st: -0.03492177836993744, phi_roll: 0.002334881951325658, phi_yaw: -0.109802084687078, phi_add: 0.11151870570208251, dphi_roll: 0.12720180562403227, dphi_yaw: 0.05282680541640745, dphi_add: -0.07870308965140217, bias: 0.19472447148182495}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9970523197258094, inter_leg: 1.07968362571068, stance_knee: 0.9938491047431359, swing_knee: 0.8602902699873103, stance_ankle: 1.0374087819379074, swing_ankle: 1.0069688536663106, hip_adduction: 1.0079531009703953}
    pd_gains:
      upper_body: {kp: 36.87078043862768, kd: 1.1206857648246025}
      inter_leg: {kp: 28.100193142072975, kd: 0.21082434721985796}
      stance_knee: {kp: 39.64752008435355, kd: 1.3167380089365235}
      swing_knee: {kp: 2.766718409436432, kd: 0.10952311745776054}
      stance_ankle: {kp: 34.492849692295415, kd: 0.4088888779419102}
      swing_ankle: {kp: 6.776339962565356, kd: 0.413287844040392}
      hip_adduction: {kp: 15.540459465209391, kd: 1.0694633910396607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06574754296947743, phi_a_st: -0.18988201801426688, dphi_b: -0.03694288388524589, dphi_k_st: 0.06377175768473686, dphi_k_sw: -0.023626147507779534, dphi_a_st: 0.0008355565983253935, bias: -0.46057767264051824}
      inter_leg: {phi_t_st: -0.04227788408217688, phi_il: -0.008409247421876577, phi_k_st: 0.054791217595660545, phi_k_sw: -0.1388980393287874, phi_a_st: 0.05534714555769299, dphi_il: -0.12266114651455486, bias: 0.4823847440259062}
      stance_knee: {phi_k_st: 0.005966154013334851, dphi_k_st: 0.08176480904047288, bias: 0.0628818131206119}
      swing_knee: {phi_k_sw: 0.08742346489477244, dphi_k_sw: -0.027050911614212584, bias: -0.1402388968525843}
      stance_ankle: {phi_b: -0.0251076999052821, phi_k_st: 0.010173631185336022, phi_a_st: 0.06970590673628214, phi_a_sw: 0.12782182314076443, dphi_t_st: -0.056787569942756064, dphi_il: -0.04134507301338508, dphi_k_st: -0.007760900636013446, dphi_a_st: 0.010552496900468444, dphi_a_sw: -0.011581866788661835, bias: -0.5228170156687829}
      swing_ankle: {phi_a_sw: -0.061002441510424825, dphi_a_sw: -0.03859879603146341, bias: 0.03881695442843461}
      hip_adduction: {phi_a_st: 0.11437218557291723, dphi_a_st: -0.07335602314146265, phi_roll: -0.016067945841269755, phi_yaw: -0.12312019637160355, phi_add: 0.06532829122425973, dphi_roll: 0.10708176983387246, dphi_yaw: 0.06373106211443268, dphi_add: -0.09367783418108704, bias: 0.16504320329937103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0032138184683028, inter_leg: 1.0829586876682529, stance_knee: 0.9783488428389082, swing_knee: 0.8649070257939211, stance_ankle: 1.045025726302921, swing_ankle: 1.0096116882361712, hip_adduction: 1.0052087837457881}
    pd_gains:
      upper_body: {kp: 36.88018442132052, kd: 1.1154852623765066}
      inter_leg: {kp: 28.10626595012344, kd: 0.20273732920553583}
      stance_knee: {kp: 39.65176544353518, kd: 1.3198146818759888}
      swing_knee: {kp: 2.7647238197366426, kd: 0.10677664631511265}
      stance_ankle: {kp: 34.491722449596104, kd: 0.41555011775824874}
      swing_ankle: {kp: 6.7796188005105344, kd: 0.41387043306866295}
      hip_adduction: {kp: 15.539304978575661, kd: 1.0568677040769736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06363284407507244, phi_a_st: -0.18968323117549638, dphi_b: -0.03331978735218758, dphi_k_st: 0.0662134609642598, dphi_k_sw: -0.022174435130723254, dphi_a_st: -0.003452701620929696, bias: -0.4635494132635987}
      inter_leg: {phi_t_st: -0.03987547056140641, phi_il: -0.012658359434644113, phi_k_st: 0.05660744764465829, phi_k_sw: -0.14077459550197707, phi_a_st: 0.059048556426366444, dphi_il: -0.11836891198994659, bias: 0.486897890396569}
      stance_knee: {phi_k_st: 0.008632405248243456, dphi_k_st: 0.08273665944190374, bias: 0.06365221244360214}
      swing_knee: {phi_k_sw: 0.08512368226413324, dphi_k_sw: -0.027886588835326062, bias: -0.1420995830203328}
      stance_ankle: {phi_b: -0.030838022363935933, phi_k_st: 0.0029048883824246393, phi_a_st: 0.06958061385559941, phi_a_sw: 0.13210625245421984, dphi_t_st: -0.06250110721250264, dphi_il: -0.048940385180338365, dphi_k_st: -0.01733367090484677, dphi_a_st: 0.0036803656256859975, dphi_a_sw: -0.010741705540140901, bias: -0.5158224834150554}
      swing_ankle: {phi_a_sw: -0.06817379357810681, dphi_a_sw: -0.04236837331319886, bias: 0.03462377559861389}
      hip_adduction: {phi_a_st: 0.10641925594149854, dphi_a_st: -0.0761836969828969, phi_roll: -0.010802348841628808, phi_yaw: -0.12195851475288637, phi_add: 0.07225370030254663, dphi_roll: 0.11606504387983547, dphi_yaw: 0.06980096197389174, dphi_add: -0.09302923768522454, bias: 0.16500187973215125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0000424451069851, inter_leg: 1.0173560822862544, stance_knee: 0.9874392160815663, swing_knee: 0.8305680264636702, stance_ankle: 1.0275736680037977, swing_ankle: 1.031355489540214, hip_adduction: 1.0159186272575897}
    pd_gains:
      upper_body: {kp: 36.86453085277608, kd: 1.116521864353557}
      inter_leg: {kp: 28.04728505612411, kd: 0.20659647193353647}
      stance_knee: {kp: 39.64257941491229, kd: 1.3152398619672785}
      swing_knee: {kp: 2.774491145466596, kd: 0.09451874285156694}
      stance_ankle: {kp: 34.502582723729994, kd: 0.4069473829617839}
      swing_ankle: {kp: 6.807179099876756, kd: 0.4445603107208232}
      hip_adduction: {kp: 15.528083387361816, kd: 1.0763439378112813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05037067414758864, phi_a_st: -0.19243047721424617, dphi_b: -0.03339499613093776, dphi_k_st: 0.05756550126418929, dphi_k_sw: -0.021052360803213665, dphi_a_st: 0.0027001393255783254, bias: -0.45794890504336505}
      inter_leg: {phi_t_st: -0.03742728749152151, phi_il: -0.00778630107794355, phi_k_st: 0.054820140725721944, phi_k_sw: -0.14921126723065514, phi_a_st: 0.049594602603039224, dphi_il: -0.12092827723885612, bias: 0.49260286601442177}
      stance_knee: {phi_k_st: 0.0070031564631077535, dphi_k_st: 0.08591256359142885, bias: 0.06293528364698231}
      swing_knee: {phi_k_sw: 0.08938227169274483, dphi_k_sw: 0.01887977945720194, bias: -0.13169734230068877}
      stance_ankle: {phi_b: -0.02402913047567083, phi_k_st: 0.0152452612701725, phi_a_st: 0.0660831850934558, phi_a_sw: 0.12758944210218282, dphi_t_st: -0.05989868372679093, dphi_il: -0.04805284499225158, dphi_k_st: -0.009256047608373058, dphi_a_st: 0.0018613652827311113, dphi_a_sw: -0.0031293317672423716, bias: -0.5259950341947389}
      swing_ankle: {phi_a_sw: -0.04293797746089733, dphi_a_sw: -0.0390162042664999, bias: 0.03805435227729637}
      hip_adduction: {phi_a_st: 0.13539624362208297, dphi_a_st: -0.05075631559649779, phi_roll: -0.0028302858356883836, phi_yaw: -0.12567486225539942, phi_add: 0.07823244322762944, dphi_roll: 0.1131570140715498, dphi_yaw: 0.057177178000597045, dphi_add: -0.08458889093592198, bias: 0.1642928679898009}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404067864751474, inter_leg: 1.0122921460817462, stance_knee: 0.9975344862028179, swing_knee: 0.8442260366167496, stance_ankle: 1.0278548837955528, swing_ankle: 1.0089175624539533, hip_adduction: 0.9975603539108243}
    pd_gains:
      upper_body: {kp: 36.84679623936824, kd: 1.1174989139649392}
      inter_leg: {kp: 28.052602012630295, kd: 0.20417766624647643}
      stance_knee: {kp: 39.6459996265211, kd: 1.3066301863934717}
      swing_knee: {kp: 2.764577904858759, kd: 0.11069674159623412}
      stance_ankle: {kp: 34.459188123863555, kd: 0.38080563441170656}
      swing_ankle: {kp: 6.793386595808709, kd: 0.41754182433309206}
      hip_adduction: {kp: 15.496183685096538, kd: 1.0527557732424597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06197642646778441, phi_a_st: -0.2030593353841276, dphi_b: -0.042389554049559706, dphi_k_st: 0.06420518536288308, dphi_k_sw: -0.014873352332853326, dphi_a_st: -0.003169258988600072, bias: -0.4585527188727061}
      inter_leg: {phi_t_st: -0.03152449135188714, phi_il: 0.012233479866440418, phi_k_st: 0.08675762021371314, phi_k_sw: -0.1448028196041414, phi_a_st: 0.05198153884446017, dphi_il: -0.15300831708772217, bias: 0.47232893154631084}
      stance_knee: {phi_k_st: -0.021019924598433243, dphi_k_st: 0.0569910394009586, bias: 0.06728308140154726}
      swing_knee: {phi_k_sw: 0.05269172687999474, dphi_k_sw: -0.012359481626637721, bias: -0.14077900592622822}
      stance_ankle: {phi_b: -0.04163871285290696, phi_k_st: -0.004976795234114473, phi_a_st: 0.03085240379290658, phi_a_sw: 0.1123545387889997, dphi_t_st: -0.072276946595076, dphi_il: -0.031173703033301275, dphi_k_st: -0.009997034322763717, dphi_a_st: 0.01729362886014428, dphi_a_sw: 0.007797993687411555, bias: -0.5417403079094748}
      swing_ankle: {phi_a_sw: -0.056595971387611264, dphi_a_sw: -0.0422403246405747, bias: 0.03749250992099773}
      hip_adduction: {phi_a_st: 0.13551527514842018, dphi_a_st: -0.07956812029998872, phi_roll: -0.001339605476218983, phi_yaw: -0.0964548266073284, phi_add: 0.09038013010337657, dphi_roll: 0.09526672389297906, dphi_yaw: 0.06864864574315012, dphi_add: -0.0680214650854639, bias: 0.20720662511674584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9799452436918293, inter_leg: 1.0408544311069987, stance_knee: 0.9482146899593874, swing_knee: 0.844363503169803, stance_ankle: 1.0368968237101537, swing_ankle: 1.032876946666233, hip_adduction: 0.9923321471539702}
    pd_gains:
      upper_body: {kp: 36.87031018201421, kd: 1.1088668724397788}
      inter_leg: {kp: 28.05099004547254, kd: 0.18989408719156176}
      stance_knee: {kp: 39.64436453712434, kd: 1.3201416866498468}
      swing_knee: {kp: 2.7861154015962364, kd: 0.11340154769858157}
      stance_ankle: {kp: 34.47289879667476, kd: 0.38190905123921365}
      swing_ankle: {kp: 6.779765220649085, kd: 0.44157979741774767}
      hip_adduction: {kp: 15.533342510207584, kd: 1.0174454432085902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0611217802295131, phi_a_st: -0.18794462910465498, dphi_b: -0.03390241537989435, dphi_k_st: 0.0817367598953913, dphi_k_sw: -0.01852982945700942, dphi_a_st: -0.02818035615746664, bias: -0.4536448311468134}
      inter_leg: {phi_t_st: -0.032411662808254624, phi_il: -0.016470366791891886, phi_k_st: 0.07836909082468768, phi_k_sw: -0.15140995166074797, phi_a_st: 0.06226557040982726, dphi_il: -0.1564505215816007, bias: 0.5049592357611185}
      stance_knee: {phi_k_st: 0.004305821674491002, dphi_k_st: 0.05837807408601229, bias: 0.06759293294473136}
      swing_knee: {phi_k_sw: 0.06370217021490528, dphi_k_sw: -0.023951955182334426, bias: -0.138692193079519}
      stance_ankle: {phi_b: -0.017604444617962525, phi_k_st: 0.01820907994655205, phi_a_st: 0.034194579503620856, phi_a_sw: 0.11664819695296642, dphi_t_st: -0.06954764092727743, dphi_il: -0.016212461814540644, dphi_k_st: 0.0005821027051056398, dphi_a_st: 0.030044628736280377, dphi_a_sw: -0.0033866561038216995, bias: -0.5296512060957516}
      swing_ankle: {phi_a_sw: -0.07013119875684935, dphi_a_sw: -0.0330398386515393, bias: 0.028863181640108503}
      hip_adduction: {phi_a_st: 0.17447437715555858, dphi_a_st: -0.06803163996876593, phi_roll: -0.014323323038883817, phi_yaw: -0.1213232010954308, phi_add: 0.1018565855073052, dphi_roll: 0.12138110866604104, dphi_yaw: 0.05464522435346362, dphi_add: -0.08871712708376064, bias: 0.20915092521257322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0082079483352149, inter_leg: 1.0236811260323555, stance_knee: 0.9790236062759711, swing_knee: 0.8265586145640019, stance_ankle: 1.0302632150119266, swing_ankle: 1.0085007132603028, hip_adduction: 1.0246970955186865}
    pd_gains:
      upper_body: {kp: 36.854561408298494, kd: 1.1045373555622309}
      inter_leg: {kp: 28.01899799921481, kd: 0.1978532637549112}
      stance_knee: {kp: 39.64025299066763, kd: 1.3339274104201309}
      swing_knee: {kp: 2.7660551151449306, kd: 0.10531649521947666}
      stance_ankle: {kp: 34.464775153917735, kd: 0.3919991660618141}
      swing_ankle: {kp: 6.804484372915677, kd: 0.4378716634310249}
      hip_adduction: {kp: 15.513351682752246, kd: 1.0608702242162698}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05311850708777147, phi_a_st: -0.18624381988431465, dphi_b: -0.01963336529340264, dphi_k_st: 0.06128694229064412, dphi_k_sw: -0.030128628873036894, dphi_a_st: -0.014733969035055947, bias: -0.45290196326945553}
      inter_leg: {phi_t_st: -0.024548322670627128, phi_il: 0.001329632535235918, phi_k_st: 0.06604494232766156, phi_k_sw: -0.14656451306591797, phi_a_st: 0.04788156452974693, dphi_il: -0.12706141967496598, bias: 0.5023751756750894}
      stance_knee: {phi_k_st: 0.004900603767375021, dphi_k_st: 0.0921003636759227, bias: 0.05984846633895479}
      swing_knee: {phi_k_sw: 0.07775650695089563, dphi_k_sw: -0.016237419867022908, bias: -0.13046517783995637}
      stance_ankle: {phi_b: -0.018930597729478395, phi_k_st: 0.014225991995135912, phi_a_st: 0.029056114277884276, phi_a_sw: 0.13383358011431976, dphi_t_st: -0.04953395346779462, dphi_il: -0.019697414665456017, dphi_k_st: -0.01053906720957756, dphi_a_st: 0.01108481658655201, dphi_a_sw: 0.0011674906845720034, bias: -0.5322614441800657}
      swing_ankle: {phi_a_sw: -0.0647427535897016, dphi_a_sw: -0.04011578712825011, bias: 0.04974046087946243}
      hip_adduction: {phi_a_st: 0.1595652968336661, dphi_a_st: -0.05463166329941295, phi_roll: -0.01206297218993195, phi_yaw: -0.12490096009574886, phi_add: 0.09434385688555234, dphi_roll: 0.10638436514001748, dphi_yaw: 0.05589414569019515, dphi_add: -0.0816490005369882, bias: 0.20522086097090836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311549700685835, inter_leg: 0.9910094080899515, stance_knee: 1.0097118148964768, swing_knee: 0.8719788064141745, stance_ankle: 1.0460449591216225, swing_ankle: 1.00389812811855, hip_adduction: 1.000934694640403}
    pd_gains:
      upper_body: {kp: 36.86100638690053, kd: 1.1061296331486956}
      inter_leg: {kp: 28.044181246830448, kd: 0.209942687444558}
      stance_knee: {kp: 39.63308637377519, kd: 1.3214392425332273}
      swing_knee: {kp: 2.7782969599606573, kd: 0.11729404764525783}
      stance_ankle: {kp: 34.44257879205428, kd: 0.44129436854384274}
      swing_ankle: {kp: 6.789344918676539, kd: 0.4411593257622442}
      hip_adduction: {kp: 15.512919147687864, kd: 1.02063019190986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05247471118807105, phi_a_st: -0.17363229438044825, dphi_b: -0.04163618225704866, dphi_k_st: 0.08260497955435261, dphi_k_sw: -0.019928297644867206, dphi_a_st: -0.029877339977776526, bias: -0.4873281105418249}
      inter_leg: {phi_t_st: -0.04805669500520186, phi_il: 0.02855104656221121, phi_k_st: 0.0482881892253626, phi_k_sw: -0.162193858764264, phi_a_st: 0.07991987669783622, dphi_il: -0.1475758756061486, bias: 0.4996263179138924}
      stance_knee: {phi_k_st: -0.007122880201189277, dphi_k_st: 0.07243856501524241, bias: 0.0784736940002179}
      swing_knee: {phi_k_sw: 0.0802026387634417, dphi_k_sw: 0.032957684380623825, bias: -0.12951882619942978}
      stance_ankle: {phi_b: -0.019566720556736725, phi_k_st: 0.025573264908924774, phi_a_st: 0.03301773792314384, phi_a_sw: 0.11430322231218623, dphi_t_st: -0.04876435641899997, dphi_il: -0.03093190103360441, dphi_k_st: -0.004245011007606613, dphi_a_st: 0.0025704558411789712, dphi_a_sw: 0.0008756631361794779, bias: -0.5451125060724185}
      swing_ankle: {phi_a_sw: -0.006942848280695054, dphi_a_sw: -0.028497569062938086, bias: 0.0707324935358575}
      hip_adduction: {phi_a_st: 0.1546563337068111, dphi_a_st: -0.04655879704441753, phi_roll: 0.00601710406961555, phi_yaw: -0.1209416457239505, phi_add: 0.119418704490738, dphi_roll: 0.10829376977280468, dphi_yaw: 0.06860662903867241, dphi_add: -0.08734014934009589, bias: 0.1750711077070114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9910429902728395, inter_leg: 1.016779429703545, stance_knee: 1.0148411969193294, swing_knee: 0.8727407316824078, stance_ankle: 1.042717665735789, swing_ankle: 0.9902739091368575, hip_adduction: 0.9829682404919993}
    pd_gains:
      upper_body: {kp: 36.858664128348224, kd: 1.0940957637675994}
      inter_leg: {kp: 28.022240327901333, kd: 0.2137843118079306}
      stance_knee: {kp: 39.62451916603098, kd: 1.302294005995876}
      swing_knee: {kp: 2.738227959576073, kd: 0.10632779201438636}
      stance_ankle: {kp: 34.473446098666365, kd: 0.39375695402664196}
      swing_ankle: {kp: 6.785900917790569, kd: 0.4299862189956177}
      hip_adduction: {kp: 15.525066492809048, kd: 1.0438583594877118}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06124771720920238, phi_a_st: -0.19894619189229737, dphi_b: -0.027595934710081056, dphi_k_st: 0.06567246927319272, dphi_k_sw: -0.004955363451697989, dphi_a_st: 0.00840921952262135, bias: -0.4517567738688925}
      inter_leg: {phi_t_st: -0.029331598923357908, phi_il: 0.000916348586442811, phi_k_st: 0.03608354197570958, phi_k_sw: -0.16235912357558094, phi_a_st: 0.05360984779303739, dphi_il: -0.1628635471689482, bias: 0.507962174695692}
      stance_knee: {phi_k_st: 0.012537282538078101, dphi_k_st: 0.052551804000893, bias: 0.07348205918181414}
      swing_knee: {phi_k_sw: 0.08082743408026198, dphi_k_sw: -0.014552104679077233, bias: -0.12575369020900823}
      stance_ankle: {phi_b: -0.05124948844789343, phi_k_st: 0.023508970404796794, phi_a_st: 0.08782715320482874, phi_a_sw: 0.11275685170884188, dphi_t_st: -0.050541766697673754, dphi_il: -0.02816792469040492, dphi_k_st: -0.016570224357147702, dphi_a_st: 0.006130240998155231, dphi_a_sw: 0.004365556915276902, bias: -0.5654766678202052}
      swing_ankle: {phi_a_sw: -0.03630978126062621, dphi_a_sw: -0.0775703015938346, bias: 0.08059155555275839}
      hip_adduction: {phi_a_st: 0.16006668588135012, dphi_a_st: -0.019882877878391225, phi_roll: -0.005309539199114235, phi_yaw: -0.1308316341632938, phi_add: 0.08227834077280971, dphi_roll: 0.12349463596698743, dphi_yaw: 0.08862346504652914, dphi_add: -0.08420512271436581, bias: 0.20320345281896435}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9012814441186171, inter_leg: 1.0185656123770437, stance_knee: 0.9398319575124223, swing_knee: 0.8618080766994884, stance_ankle: 1.025274704013905, swing_ankle: 1.001362275281925, hip_adduction: 0.991767774438733}
    pd_gains:
      upper_body: {kp: 36.84758384979771, kd: 1.0810451707227435}
      inter_leg: {kp: 28.04999508248948, kd: 0.19076579731998106}
      stance_knee: {kp: 39.61926456897739, kd: 1.3241176584623824}
      swing_knee: {kp: 2.7364298702195753, kd: 0.11506720619161652}
      stance_ankle: {kp: 34.467281122929535, kd: 0.37005364408636143}
      swing_ankle: {kp: 6.779605483969259, kd: 0.44669003745891783}
      hip_adduction: {kp: 15.546708511950973, kd: 1.084359021963124}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05957097670350206, phi_a_st: -0.1870635449543553, dphi_b: -0.027968087448990035, dphi_k_st: 0.10863396779309369, dphi_k_sw: -0.0040935466651957336, dphi_a_st: 0.023239914514404835, bias: -0.4753189814725197}
      inter_leg: {phi_t_st: -0.04443023241042133, phi_il: -0.0065234928846568865, phi_k_st: 0.05277583255535329, phi_k_sw: -0.13829146284145716, phi_a_st: 0.059815288244283914, dphi_il: -0.16557880922349824, bias: 0.48529182530896353}
      stance_knee: {phi_k_st: 0.035631362011254136, dphi_k_st: 0.05355962855961399, bias: 0.08244891905278008}
      swing_knee: {phi_k_sw: 0.09725817840494955, dphi_k_sw: 0.01397672776189086, bias: -0.12196484014855191}
      stance_ankle: {phi_b: -0.03202121686402972, phi_k_st: 0.012856717263530121, phi_a_st: 0.08631065240089056, phi_a_sw: 0.11693643552354832, dphi_t_st: -0.05182567657502905, dphi_il: -0.04228455113126098, dphi_k_st: -0.011962535394400644, dphi_a_st: 0.015290290522613544, dphi_a_sw: -0.010952807781576954, bias: -0.5406884947055142}
      swing_ankle: {phi_a_sw: -0.002188681221561207, dphi_a_sw: -0.05936600740155446, bias: 0.06370665643719188}
      hip_adduction: {phi_a_st: 0.15561410658237607, dphi_a_st: -0.07214429322217893, phi_roll: 0.028166832188693543, phi_yaw: -0.13382895249654272, phi_add: 0.12185012087823353, dphi_roll: 0.13922666509852671, dphi_yaw: 0.05886957963477075, dphi_add: -0.12353047101022414, bias: 0.20791822610937793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8818369835270691, inter_leg: 1.072892964436297, stance_knee: 0.9335781324975984, swing_knee: 0.8491975607582666, stance_ankle: 1.0327115161299512, swing_ankle: 0.9974351642134215, hip_adduction: 0.9971353792266089}
    pd_gains:
      upper_body: {kp: 36.84781388335989, kd: 1.0907735817477737}
      inter_leg: {kp: 28.045659622657016, kd: 0.20302233437449882}
      stance_knee: {kp: 39.62322553489452, kd: 1.3154073278145382}
      swing_knee: {kp: 2.7744462416410105, kd: 0.10470034110664637}
      stance_ankle: {kp: 34.430323598089366, kd: 0.39028066236733067}
      swing_ankle: {kp: 6.77197695800417, kd: 0.46931486088329216}
      hip_adduction: {kp: 15.544167325790593, kd: 1.051151714153426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062027066580884346, phi_a_st: -0.20340608692337145, dphi_b: -0.029391278828303443, dphi_k_st: 0.07581752799578909, dphi_k_sw: -0.007473243823164158, dphi_a_st: -0.001658004809826229, bias: -0.4599553418958635}
      inter_leg: {phi_t_st: -0.04620012934929114, phi_il: -0.03334741325771018, phi_k_st: 0.039748942056185045, phi_k_sw: -0.15169336586131665, phi_a_st: 0.04839368406701004, dphi_il: -0.17442113593986922, bias: 0.5095089940751436}
      stance_knee: {phi_k_st: -0.0018887506708138474, dphi_k_st: 0.041518343786843936, bias: 0.08477482556723935}
      swing_knee: {phi_k_sw: 0.08583892581721105, dphi_k_sw: 0.012604032059429907, bias: -0.11704163342940943}
      stance_ankle: {phi_b: -0.03723226993485197, phi_k_st: 0.029452869013788206, phi_a_st: 0.07980277576994016, phi_a_sw: 0.10980672265850691, dphi_t_st: -0.056479288759627135, dphi_il: -0.046717105650524726, dphi_k_st: -0.015579530605129156, dphi_a_st: 0.0026718277051647563, dphi_a_sw: -0.017419545656864772, bias: -0.5535519492254946}
      swing_ankle: {phi_a_sw: -0.06718368719279069, dphi_a_sw: -0.070434677699757, bias: 0.03532764056153179}
      hip_adduction: {phi_a_st: 0.16777574504565979, dphi_a_st: -0.07069731774148423, phi_roll: 0.0008976501126627891, phi_yaw: -0.14747849354206768, phi_add: 0.10772255481129832, dphi_roll: 0.12337704903548911, dphi_yaw: 0.07672202659175423, dphi_add: -0.12880503809103155, bias: 0.20742821383349028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9850753510971966, inter_leg: 0.9722855443738413, stance_knee: 0.943933807654725, swing_knee: 0.889176645581116, stance_ankle: 1.0363949011755602, swing_ankle: 0.986074995462725, hip_adduction: 0.9754182847290933}
    pd_gains:
      upper_body: {kp: 36.85148545531315, kd: 1.098339802625539}
      inter_leg: {kp: 28.025552493722518, kd: 0.21243264483998264}
      stance_knee: {kp: 39.631841127945926, kd: 1.3095357729688353}
      swing_knee: {kp: 2.7724323158435653, kd: 0.11452572479868789}
      stance_ankle: {kp: 34.465886328710766, kd: 0.4032303652348508}
      swing_ankle: {kp: 6.780388076223468, kd: 0.4065082865604643}
      hip_adduction: {kp: 15.54436282275444, kd: 1.0480721769731978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06493998825937744, phi_a_st: -0.18583718973461533, dphi_b: -0.04265074272391781, dphi_k_st: 0.08309683050881933, dphi_k_sw: -0.02282708726618074, dphi_a_st: -0.0006864947474760266, bias: -0.4818147502090494}
      inter_leg: {phi_t_st: -0.029279473530775445, phi_il: -0.009592076536764688, phi_k_st: 0.05356231494521499, phi_k_sw: -0.14475679378863401, phi_a_st: 0.07180948836653549, dphi_il: -0.16064871946276643, bias: 0.49422287912717533}
      stance_knee: {phi_k_st: -0.010466338389335451, dphi_k_st: 0.08514078387321844, bias: 0.08293001100354444}
      swing_knee: {phi_k_sw: 0.0809173331014277, dphi_k_sw: 0.01390429108779865, bias: -0.15219037909203742}
      stance_ankle: {phi_b: -0.06776449969005, phi_k_st: -0.009570117499270635, phi_a_st: 0.030257170756676666, phi_a_sw: 0.11968796621923869, dphi_t_st: -0.07104581357166087, dphi_il: -0.04231131630209067, dphi_k_st: -0.019951762742117036, dphi_a_st: 0.007734913491485525, dphi_a_sw: 0.0009146868575592768, bias: -0.5537826200371865}
      swing_ankle: {phi_a_sw: -0.058040451566367064, dphi_a_sw: -0.08402777341700536, bias: 0.05741358549283258}
      hip_adduction: {phi_a_st: 0.15549381936491896, dphi_a_st: -0.013886676334192447, phi_roll: -0.01092233606815029, phi_yaw: -0.11305019141651054, phi_add: 0.11786417480693918, dphi_roll: 0.11581051784625492, dphi_yaw: 0.06950223897482002, dphi_add: -0.14330732925203987, bias: 0.195821849414279}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0126776223399414, inter_leg: 1.0046552895010683, stance_knee: 0.9990968912722036, swing_knee: 0.8491975607582666, stance_ankle: 1.0538691458516065, swing_ankle: 1.0032993670433095, hip_adduction: 0.9971353792266089}
    pd_gains:
      upper_body: {kp: 36.86078373080165, kd: 1.0993397988510298}
      inter_leg: {kp: 28.045659622657016, kd: 0.2023565160778255}
      stance_knee: {kp: 39.62322553489452, kd: 1.3154073278145382}
      swing_knee: {kp: 2.7622605836894096, kd: 0.11664009927304003}
      stance_ankle: {kp: 34.47834345184849, kd: 0.39028066236733067}
      swing_ankle: {kp: 6.790711527453994, kd: 0.434450708665091}
      hip_adduction: {kp: 15.544167325790593, kd: 1.051151714153426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04607295687221607, phi_a_st: -0.19069584474313633, dphi_b: -0.03661096455996461, dphi_k_st: 0.05425004267092541, dphi_k_sw: -0.007473243823164158, dphi_a_st: 0.007200059828927415, bias: -0.4783073977571772}
      inter_leg: {phi_t_st: -0.017489562864849567, phi_il: -0.03334741325771018, phi_k_st: 0.05570889364675966, phi_k_sw: -0.1542792213118247, phi_a_st: 0.06530775045420377, dphi_il: -0.15155458016059806, bias: 0.5095089940751436}
      stance_knee: {phi_k_st: -0.005249153209166256, dphi_k_st: 0.07687573101271572, bias: 0.08477482556723935}
      swing_knee: {phi_k_sw: 0.0809769795185665, dphi_k_sw: 0.035229178735946304, bias: -0.13567464914069732}
      stance_ankle: {phi_b: -0.03723226993485197, phi_k_st: 0.029360835566214907, phi_a_st: 0.07980277576994016, phi_a_sw: 0.10980672265850691, dphi_t_st: -0.06976286505025787, dphi_il: -0.046717105650524726, dphi_k_st: -6.810459712670511e-05, dphi_a_st: -0.005904726463093573, dphi_a_sw: -0.017419545656864772, bias: -0.5502242300936048}
      swing_ankle: {phi_a_sw: -0.05495753260950088, dphi_a_sw: -0.054436888228914806, bias: 0.067863435003964}
      hip_adduction: {phi_a_st: 0.15217322971992636, dphi_a_st: -0.0191158157600907, phi_roll: 0.000960497787921134, phi_yaw: -0.1104156860635274, phi_add: 0.08661174346211582, dphi_roll: 0.12337704903548911, dphi_yaw: 0.08377655105027347, dphi_add: -0.13887965418691478, bias: 0.19444174910390727}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0012510010510136, inter_leg: 1.0066066520270722, stance_knee: 0.9826461583097222, swing_knee: 0.8222674114973266, stance_ankle: 1.044497841473197, swing_ankle: 0.9444747836351978, hip_adduction: 0.974329902498312}
    pd_gains:
      upper_body: {kp: 36.836972403912206, kd: 1.1302383419210467}
      inter_leg: {kp: 28.036496440463935, kd: 0.17043270844351158}
      stance_knee: {kp: 39.62066587817175, kd: 1.3086326737581966}
      swing_knee: {kp: 2.7517191344892256, kd: 0.12454615464964668}
      stance_ankle: {kp: 34.469943734494386, kd: 0.3849071577283214}
      swing_ankle: {kp: 6.790731012600459, kd: 0.4504799440569678}
      hip_adduction: {kp: 15.531040358096238, kd: 1.044421041489951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06444460835881555, phi_a_st: -0.19375851274930062, dphi_b: -0.010871650439746005, dphi_k_st: 0.055928617174283, dphi_k_sw: -0.013707515082883277, dphi_a_st: -0.0010468902454072154, bias: -0.4515384400295959}
      inter_leg: {phi_t_st: -0.016469833167782288, phi_il: -0.0026252682523088405, phi_k_st: 0.0498812681419157, phi_k_sw: -0.1627756775356879, phi_a_st: 0.06891327208026439, dphi_il: -0.14922228397952725, bias: 0.5101647840443173}
      stance_knee: {phi_k_st: 0.014826364785694426, dphi_k_st: 0.06870159067284999, bias: 0.08182485830816615}
      swing_knee: {phi_k_sw: 0.09036512099153968, dphi_k_sw: 0.04106632582504517, bias: -0.12688702657696685}
      stance_ankle: {phi_b: -0.02870619608940233, phi_k_st: 0.014582657095423179, phi_a_st: 0.04092838042176157, phi_a_sw: 0.12035821745895234, dphi_t_st: -0.08826979025402529, dphi_il: -0.020148647949367233, dphi_k_st: -0.013392902744323566, dphi_a_st: 0.016000260734903533, dphi_a_sw: 0.0024090507300299113, bias: -0.5623144041211654}
      swing_ankle: {phi_a_sw: -0.05016827480315037, dphi_a_sw: -0.021773931798450087, bias: 0.05907064450641081}
      hip_adduction: {phi_a_st: 0.16289494221383097, dphi_a_st: -0.0835821502932746, phi_roll: 0.01657115710888375, phi_yaw: -0.12126008013587194, phi_add: 0.09886970284917837, dphi_roll: 0.12430835529559628, dphi_yaw: 0.051755423814795795, dphi_add: -0.11407388890310093, bias: 0.20719351204090614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276431219079141, inter_leg: 1.0077670871207063, stance_knee: 0.9954336300299733, swing_knee: 0.8487606586468754, stance_ankle: 1.0486787123098404, swing_ankle: 1.0089429726200048, hip_adduction: 1.0146163470531704}
    pd_gains:
      upper_body: {kp: 36.85954443110948, kd: 1.1143242924248222}
      inter_leg: {kp: 28.023338607897156, kd: 0.2188525616091204}
      stance_knee: {kp: 39.64562708864154, kd: 1.3098510749993462}
      swing_knee: {kp: 2.7769438739627508, kd: 0.10144748593197583}
      stance_ankle: {kp: 34.46152848593383, kd: 0.3768264330775636}
      swing_ankle: {kp: 6.786478149353314, kd: 0.4603012842905397}
      hip_adduction: {kp: 15.52823276378602, kd: 1.0385698494350297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06044256419696955, phi_a_st: -0.19378017098757574, dphi_b: -0.029373530515714938, dphi_k_st: 0.06772210493082577, dphi_k_sw: -0.015214359714621246, dphi_a_st: -0.00021624170871063168, bias: -0.4604538655839356}
      inter_leg: {phi_t_st: -0.03621959409149516, phi_il: 0.0023232800323692124, phi_k_st: 0.040168768561162194, phi_k_sw: -0.11812131639347917, phi_a_st: 0.04985645152705085, dphi_il: -0.1790707838151576, bias: 0.5093078317959904}
      stance_knee: {phi_k_st: -0.0022828421543744414, dphi_k_st: 0.09152347390704664, bias: 0.07164335339957609}
      swing_knee: {phi_k_sw: 0.07891865117659701, dphi_k_sw: 0.02228537950189809, bias: -0.1121574431923706}
      stance_ankle: {phi_b: -0.026160048790369532, phi_k_st: 0.006892366905565807, phi_a_st: 0.01881230203778337, phi_a_sw: 0.081610683942028, dphi_t_st: -0.07055386237099241, dphi_il: -0.010908834859231794, dphi_k_st: 0.014562195502582646, dphi_a_st: -0.015999162425531076, dphi_a_sw: 0.012367232975939297, bias: -0.5613826920763846}
      swing_ankle: {phi_a_sw: -0.07035155063109795, dphi_a_sw: -0.0809153619523918, bias: 0.058681656721705035}
      hip_adduction: {phi_a_st: 0.15469029845265575, dphi_a_st: -0.02076119551202217, phi_roll: 0.0005206395637709453, phi_yaw: -0.08942599610412222, phi_add: 0.0976933088258642, dphi_roll: 0.11436545585616531, dphi_yaw: 0.05340121492497431, dphi_add: -0.0930701052048693, bias: 0.17633951038857607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0036280707965446, inter_leg: 1.0184819520349366, stance_knee: 1.0024249428266265, swing_knee: 0.8524763109944069, stance_ankle: 1.0398670167253528, swing_ankle: 1.013585948943635, hip_adduction: 0.9761324744675993}
    pd_gains:
      upper_body: {kp: 36.85611667925798, kd: 1.0920073083729596}
      inter_leg: {kp: 28.064447176366333, kd: 0.2069780568947986}
      stance_knee: {kp: 39.64310228446742, kd: 1.3166550484840782}
      swing_knee: {kp: 2.768679032508985, kd: 0.09318908491657733}
      stance_ankle: {kp: 34.47026259282913, kd: 0.39810055552402834}
      swing_ankle: {kp: 6.784135814128517, kd: 0.4351226186066119}
      hip_adduction: {kp: 15.529168414486675, kd: 1.0305309963675902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057095015055682506, phi_a_st: -0.17050861666422612, dphi_b: -0.04166722198287177, dphi_k_st: 0.054794434753483515, dphi_k_sw: -0.036803968134827364, dphi_a_st: -0.015972439263699144, bias: -0.46692890216600613}
      inter_leg: {phi_t_st: -0.013752986073066551, phi_il: 0.04638251713975075, phi_k_st: 0.05747375015858397, phi_k_sw: -0.1446946594232651, phi_a_st: 0.0615516008813924, dphi_il: -0.17488182882973083, bias: 0.5135717049092734}
      stance_knee: {phi_k_st: 0.004496361015813627, dphi_k_st: 0.08176374977279309, bias: 0.06294357204338209}
      swing_knee: {phi_k_sw: 0.07657051015584102, dphi_k_sw: 0.035153108230272435, bias: -0.12052696940281817}
      stance_ankle: {phi_b: -0.023462408272487544, phi_k_st: 0.016977785001777, phi_a_st: 0.02625673687515403, phi_a_sw: 0.11893538479939418, dphi_t_st: -0.03388120331841657, dphi_il: -0.017270730228309845, dphi_k_st: 0.02614118369225462, dphi_a_st: 0.02380752097751889, dphi_a_sw: 0.005427539674777068, bias: -0.5255899137890695}
      swing_ankle: {phi_a_sw: -0.0462792172255423, dphi_a_sw: -0.08272017165101066, bias: 0.056305253037137834}
      hip_adduction: {phi_a_st: 0.1646268029627565, dphi_a_st: -0.029363548054182047, phi_roll: 0.006330155060775436, phi_yaw: -0.11748041578423252, phi_add: 0.1152298383741865, dphi_roll: 0.11145202135577574, dphi_yaw: 0.06521308577351953, dphi_add: -0.08498529432096331, bias: 0.2123999054181829}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9974026532302955, inter_leg: 1.013841961639738, stance_knee: 0.9947922235885593, swing_knee: 0.8573278858440774, stance_ankle: 1.0135418730708696, swing_ankle: 1.001802382153475, hip_adduction: 0.9731528772221989}
    pd_gains:
      upper_body: {kp: 36.86764932048719, kd: 1.1032227274350566}
      inter_leg: {kp: 28.064635177819135, kd: 0.21033946623058078}
      stance_knee: {kp: 39.63769804922932, kd: 1.2970265344999585}
      swing_knee: {kp: 2.7629650315163463, kd: 0.12101455536393958}
      stance_ankle: {kp: 34.46120124482217, kd: 0.3852114176693099}
      swing_ankle: {kp: 6.782626270815923, kd: 0.4327519403499744}
      hip_adduction: {kp: 15.547832082311231, kd: 1.0312545624879994}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05848075175713113, phi_a_st: -0.21256913427433546, dphi_b: -0.04618485365108379, dphi_k_st: 0.06067159135644244, dphi_k_sw: 0.0003342369463698626, dphi_a_st: 0.004821582904362987, bias: -0.4712649491961087}
      inter_leg: {phi_t_st: -0.04603195729730962, phi_il: -0.020888127175265756, phi_k_st: 0.052809898263523725, phi_k_sw: -0.1568684741244288, phi_a_st: 0.06063712539407986, dphi_il: -0.16572099796016335, bias: 0.5141586037757381}
      stance_knee: {phi_k_st: 0.002899888390592113, dphi_k_st: 0.0850999686324785, bias: 0.08323321646450035}
      swing_knee: {phi_k_sw: 0.08107256829991592, dphi_k_sw: 0.02259762222427739, bias: -0.12384926406739134}
      stance_ankle: {phi_b: -0.01897142658789514, phi_k_st: 0.018431989668347023, phi_a_st: 0.029175207362934948, phi_a_sw: 0.10058282380120193, dphi_t_st: -0.034939621130400174, dphi_il: -0.03134997588063658, dphi_k_st: 0.022835194907927424, dphi_a_st: 0.015187963964140445, dphi_a_sw: -0.006159225694486731, bias: -0.5286536768590225}
      swing_ankle: {phi_a_sw: -0.05245577125254317, dphi_a_sw: -0.07263532475281897, bias: 0.058250891010888185}
      hip_adduction: {phi_a_st: 0.15317100891394636, dphi_a_st: 0.012098115442138744, phi_roll: 0.013959684878876952, phi_yaw: -0.11443077617166948, phi_add: 0.11642355530444985, dphi_roll: 0.10628581077950332, dphi_yaw: 0.07837222631457119, dphi_add: -0.08147261095182094, bias: 0.20504696447871318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267173118694787, inter_leg: 1.018746727150453, stance_knee: 0.928961789102453, swing_knee: 0.869076722970704, stance_ankle: 1.0612961470326683, swing_ankle: 0.9597686035175138, hip_adduction: 1.0095585708493955}
    pd_gains:
      upper_body: {kp: 36.84132522806177, kd: 1.1305567295001273}
      inter_leg: {kp: 28.04624821499116, kd: 0.19001801644399047}
      stance_knee: {kp: 39.63317360119273, kd: 1.2962660644656017}
      swing_knee: {kp: 2.7811859896810383, kd: 0.11644652475247895}
      stance_ankle: {kp: 34.475076316611286, kd: 0.43468917208973873}
      swing_ankle: {kp: 6.775216948380671, kd: 0.4542568966214268}
      hip_adduction: {kp: 15.530938944970348, kd: 1.0350851352912318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045236981814630296, phi_a_st: -0.1778711097241562, dphi_b: -0.03979328832856586, dphi_k_st: 0.05449211950064121, dphi_k_sw: -0.008891200447432917, dphi_a_st: 0.010922114222869938, bias: -0.46442405024404926}
      inter_leg: {phi_t_st: -0.026283964463923302, phi_il: -0.014315707521523443, phi_k_st: 0.05532995912606906, phi_k_sw: -0.17264516754164944, phi_a_st: 0.042230830147037705, dphi_il: -0.1507368562268157, bias: 0.5140933075012626}
      stance_knee: {phi_k_st: -0.013548279031543395, dphi_k_st: 0.09295422316519206, bias: 0.07198584169983328}
      swing_knee: {phi_k_sw: 0.08209946611786743, dphi_k_sw: -0.00027025619308315046, bias: -0.13311417047060534}
      stance_ankle: {phi_b: -0.044523154681581675, phi_k_st: 0.012832294265988843, phi_a_st: 0.04073122589318862, phi_a_sw: 0.10198470019665123, dphi_t_st: -0.05972547924738056, dphi_il: -0.011438184052583195, dphi_k_st: -0.005909175814861899, dphi_a_st: 0.024654702171573326, dphi_a_sw: 0.0018691667447967714, bias: -0.5444863812506847}
      swing_ankle: {phi_a_sw: -0.04314254886343828, dphi_a_sw: -0.0893414347343024, bias: 0.07248939753976798}
      hip_adduction: {phi_a_st: 0.1563044547522796, dphi_a_st: -0.020251739600250937, phi_roll: 0.004004601186960582, phi_yaw: -0.1027976056794926, phi_add: 0.10351273735956741, dphi_roll: 0.11300210835192898, dphi_yaw: 0.040082462255787994, dphi_add: -0.0772959932846705, bias: 0.20275950711278862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115926397765273, inter_leg: 1.003762602452991, stance_knee: 1.0350748823410165, swing_knee: 0.8803201021674283, stance_ankle: 1.0503774163709403, swing_ankle: 0.9801931063658408, hip_adduction: 0.9644271616478776}
    pd_gains:
      upper_body: {kp: 36.86945705361776, kd: 1.094224640922737}
      inter_leg: {kp: 28.05909821690671, kd: 0.17801060957599849}
      stance_knee: {kp: 39.64712338757618, kd: 1.2783937311983895}
      swing_knee: {kp: 2.763829867536737, kd: 0.09196671165129701}
      stance_ankle: {kp: 34.467422930960694, kd: 0.4007455713288472}
      swing_ankle: {kp: 6.7743303780482105, kd: 0.44818874722704866}
      hip_adduction: {kp: 15.526321781012905, kd: 1.0500696695500777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03941894361625005, phi_a_st: -0.17932588695867832, dphi_b: -0.03695184794176112, dphi_k_st: 0.05417557963669777, dphi_k_sw: -0.02292400773779025, dphi_a_st: -0.017225643430432643, bias: -0.46893242726516676}
      inter_leg: {phi_t_st: -0.035421706568845995, phi_il: -0.02062364338212656, phi_k_st: 0.0636657365596793, phi_k_sw: -0.14830555411722185, phi_a_st: 0.05907196115511718, dphi_il: -0.16942254398342324, bias: 0.5264073055219649}
      stance_knee: {phi_k_st: 0.002029813478602086, dphi_k_st: 0.07325963629653116, bias: 0.07848515661211578}
      swing_knee: {phi_k_sw: 0.08659109417097045, dphi_k_sw: 0.05321574775312447, bias: -0.1311564103746285}
      stance_ankle: {phi_b: -0.03166292268539515, phi_k_st: 0.009884131611374263, phi_a_st: 0.0439013879780455, phi_a_sw: 0.11272234896150647, dphi_t_st: -0.05367321128849928, dphi_il: -0.033892992664311235, dphi_k_st: 0.02021487405584542, dphi_a_st: 0.02444872397743335, dphi_a_sw: -0.006436673232682277, bias: -0.5269877481290428}
      swing_ankle: {phi_a_sw: -0.06650020291597299, dphi_a_sw: -0.07638917664495085, bias: 0.07438895849918133}
      hip_adduction: {phi_a_st: 0.15160484710522254, dphi_a_st: -0.11582189329962345, phi_roll: 0.002473753295739568, phi_yaw: -0.1139894518057621, phi_add: 0.11450220361181523, dphi_roll: 0.13110218781949676, dphi_yaw: 0.055417239119590844, dphi_add: -0.10451088048468132, bias: 0.18000672046225863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9229962473303881, inter_leg: 1.019726942590595, stance_knee: 1.0261273712866636, swing_knee: 0.8266182555819426, stance_ankle: 1.0530976198724977, swing_ankle: 1.0095398014196957, hip_adduction: 1.0153504422889879}
    pd_gains:
      upper_body: {kp: 36.85843482473058, kd: 1.1023617533953027}
      inter_leg: {kp: 28.0399517651495, kd: 0.23197838531722}
      stance_knee: {kp: 39.65234546476315, kd: 1.2950955335372902}
      swing_knee: {kp: 2.7874429555877684, kd: 0.11925503116576056}
      stance_ankle: {kp: 34.47048000916145, kd: 0.40254497275986006}
      swing_ankle: {kp: 6.7694623158981315, kd: 0.4424952421824842}
      hip_adduction: {kp: 15.522210049907068, kd: 1.03284447496602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06703195494822828, phi_a_st: -0.1971094707819674, dphi_b: -0.033680866834589276, dphi_k_st: 0.06926202269798738, dphi_k_sw: -0.010958261053319826, dphi_a_st: -0.0028348911136912057, bias: -0.4692381354969383}
      inter_leg: {phi_t_st: -0.03655137687899143, phi_il: 0.015493409057057511, phi_k_st: 0.04877635235394594, phi_k_sw: -0.11207974777075194, phi_a_st: 0.062012646729345526, dphi_il: -0.16455702211634457, bias: 0.4952038614225166}
      stance_knee: {phi_k_st: 0.0006302500985080164, dphi_k_st: 0.0813403467113948, bias: 0.06802932696753979}
      swing_knee: {phi_k_sw: 0.07998278163800908, dphi_k_sw: 0.031191695228339065, bias: -0.10265132995787438}
      stance_ankle: {phi_b: -0.018676623306009776, phi_k_st: 0.02985481462608039, phi_a_st: 0.035196632747329176, phi_a_sw: 0.09644259336563032, dphi_t_st: -0.0826850842921346, dphi_il: -0.024270884914214925, dphi_k_st: -0.008077605153552603, dphi_a_st: -0.008190100046148053, dphi_a_sw: 0.013150827335625151, bias: -0.5737596046031012}
      swing_ankle: {phi_a_sw: -0.08161386147639658, dphi_a_sw: -0.07296505033040565, bias: 0.043429263083366795}
      hip_adduction: {phi_a_st: 0.16091498648412456, dphi_a_st: -0.030666319384754257, phi_roll: 0.0033714230095609034, phi_yaw: -0.08578783798483203, phi_add: 0.11179832639161064, dphi_roll: 0.10873588868362745, dphi_yaw: 0.05362439893174832, dphi_add: -0.0826408087031087, bias: 0.20458203435336822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9936184068307325, inter_leg: 1.0066137837333515, stance_knee: 1.001617368754716, swing_knee: 0.823910795613526, stance_ankle: 1.034221276986329, swing_ankle: 0.9470204827831811, hip_adduction: 0.9719997063599701}
    pd_gains:
      upper_body: {kp: 36.88371872933983, kd: 1.0954336524446648}
      inter_leg: {kp: 28.05271018180964, kd: 0.19679777507963775}
      stance_knee: {kp: 39.641580760646846, kd: 1.2923577354974656}
      swing_knee: {kp: 2.7578043898547553, kd: 0.09586090397093298}
      stance_ankle: {kp: 34.466803683630076, kd: 0.455661400376315}
      swing_ankle: {kp: 6.793815454484572, kd: 0.455836280304465}
      hip_adduction: {kp: 15.505065361405887, kd: 1.0403380683451522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05610315937843137, phi_a_st: -0.17365631545152055, dphi_b: -0.051746424955521474, dphi_k_st: 0.05811582329881623, dphi_k_sw: -0.026616680100389208, dphi_a_st: -0.012840199231357421, bias: -0.45707786474122214}
      inter_leg: {phi_t_st: -0.031726121851123175, phi_il: -0.02749313363312421, phi_k_st: 0.0625604604141537, phi_k_sw: -0.1456265221511623, phi_a_st: 0.07570191311932206, dphi_il: -0.14321459376865253, bias: 0.5030371091358463}
      stance_knee: {phi_k_st: -0.01575974435100285, dphi_k_st: 0.0904197920373721, bias: 0.07479812198564183}
      swing_knee: {phi_k_sw: 0.07478444714450252, dphi_k_sw: 0.009991147991951027, bias: -0.13382620132736173}
      stance_ankle: {phi_b: -0.04399576171576473, phi_k_st: 0.0034396579397671326, phi_a_st: 0.05636543064196352, phi_a_sw: 0.09725773648538705, dphi_t_st: -0.0660665487830505, dphi_il: -0.019235959513478423, dphi_k_st: 0.0011515847638561751, dphi_a_st: 0.007551522689376826, dphi_a_sw: 0.0007586337053281029, bias: -0.5347472898582412}
      swing_ankle: {phi_a_sw: 0.004467582506622947, dphi_a_sw: -0.11870846419180266, bias: 0.06187663781204503}
      hip_adduction: {phi_a_st: 0.16248732969231783, dphi_a_st: -0.026355506999413192, phi_roll: 0.013916280707258023, phi_yaw: -0.12291141214444697, phi_add: 0.11424602579466242, dphi_roll: 0.13188189172204867, dphi_yaw: 0.05320890787640936, dphi_add: -0.0845454507816013, bias: 0.22263451452361382}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270110965438499, inter_leg: 1.0088563776211679, stance_knee: 0.9948573607040244, swing_knee: 0.8357951460476952, stance_ankle: 1.0162441145308048, swing_ankle: 1.013542322349436, hip_adduction: 1.0159316055714562}
    pd_gains:
      upper_body: {kp: 36.88234049781232, kd: 1.1228821223264591}
      inter_leg: {kp: 28.024426516754286, kd: 0.21716494787313226}
      stance_knee: {kp: 39.64990657536645, kd: 1.2719398499497838}
      swing_knee: {kp: 2.7898015558233396, kd: 0.09349804658972025}
      stance_ankle: {kp: 34.45827707213974, kd: 0.37349704053040766}
      swing_ankle: {kp: 6.771540406234409, kd: 0.4535053657500686}
      hip_adduction: {kp: 15.527385808266237, kd: 1.0446469929830062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07234647065775053, phi_a_st: -0.20415408118063988, dphi_b: -0.02501441652563429, dphi_k_st: 0.07770336002647968, dphi_k_sw: -0.03669328318024544, dphi_a_st: -0.002510624310988515, bias: -0.46868143372614646}
      inter_leg: {phi_t_st: -0.03330337256613487, phi_il: 0.041093041652738235, phi_k_st: 0.036629565498222175, phi_k_sw: -0.14226596363916447, phi_a_st: 0.04281813367337056, dphi_il: -0.16911517214029334, bias: 0.4995165310118213}
      stance_knee: {phi_k_st: -0.017440426342535842, dphi_k_st: 0.09568296461408446, bias: 0.08468280360541883}
      swing_knee: {phi_k_sw: 0.08840950179442289, dphi_k_sw: 0.029967688927321958, bias: -0.10285024361686985}
      stance_ankle: {phi_b: -0.042244516227043595, phi_k_st: 0.025338709749821043, phi_a_st: 0.05661430726969624, phi_a_sw: 0.0965843769224479, dphi_t_st: -0.06408502226171604, dphi_il: -0.034764755797250635, dphi_k_st: -0.007103851660914933, dphi_a_st: -0.01499204521576891, dphi_a_sw: 0.015571240486169, bias: -0.5498068112150709}
      swing_ankle: {phi_a_sw: -0.05482806230897014, dphi_a_sw: -0.06080644419699269, bias: 0.07572873355647432}
      hip_adduction: {phi_a_st: 0.14997460198310225, dphi_a_st: -0.03832645028599307, phi_roll: 0.004095480692537985, phi_yaw: -0.0929358744551545, phi_add: 0.09640589049396502, dphi_roll: 0.11790346510584038, dphi_yaw: 0.03405429825500552, dphi_add: -0.07524593333634993, bias: 0.2193243789251253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9876308677351623, inter_leg: 1.0067859539924515, stance_knee: 0.9864350887697697, swing_knee: 0.8206774290780872, stance_ankle: 1.029906376198719, swing_ankle: 0.9557120521366489, hip_adduction: 0.9786774216555836}
    pd_gains:
      upper_body: {kp: 36.878276446269396, kd: 1.130009278568625}
      inter_leg: {kp: 28.062571007738537, kd: 0.19548211332711854}
      stance_knee: {kp: 39.64805933685646, kd: 1.296271982134208}
      swing_knee: {kp: 2.7852966319843984, kd: 0.09898067155704252}
      stance_ankle: {kp: 34.46975359755163, kd: 0.45785282941107347}
      swing_ankle: {kp: 6.782408139783011, kd: 0.4619067602598669}
      hip_adduction: {kp: 15.527993679757543, kd: 1.0444810844417325}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05521582028404552, phi_a_st: -0.1906822052491336, dphi_b: -0.028059559610284755, dphi_k_st: 0.0625576796429086, dphi_k_sw: -0.028810769530887462, dphi_a_st: 0.011236097376497913, bias: -0.4669696435465858}
      inter_leg: {phi_t_st: -0.03641303403274926, phi_il: 0.04767684773714386, phi_k_st: 0.0495797498502884, phi_k_sw: -0.1443961141347787, phi_a_st: 0.08182056891274674, dphi_il: -0.1439457095202346, bias: 0.4995440638870285}
      stance_knee: {phi_k_st: -0.008523182868170467, dphi_k_st: 0.06667687677773167, bias: 0.07731217948545056}
      swing_knee: {phi_k_sw: 0.09260643560346365, dphi_k_sw: 0.016497107209887774, bias: -0.13609791542588429}
      stance_ankle: {phi_b: -0.038729459043272046, phi_k_st: 0.0040875644851987945, phi_a_st: 0.048668084709426566, phi_a_sw: 0.10517389716496618, dphi_t_st: -0.06632419605263858, dphi_il: -0.016995383560479728, dphi_k_st: 0.0022372011914589783, dphi_a_st: 0.006330963314450691, dphi_a_sw: -0.002543979758883401, bias: -0.544601366297381}
      swing_ankle: {phi_a_sw: 0.006884843473494053, dphi_a_sw: -0.06391051442388752, bias: 0.057515402285245744}
      hip_adduction: {phi_a_st: 0.15782963220857937, dphi_a_st: -0.022817767318914432, phi_roll: 0.013875747966741292, phi_yaw: -0.09933446799503691, phi_add: 0.111102822366976, dphi_roll: 0.13729204111422083, dphi_yaw: 0.0478703915537199, dphi_add: -0.0739839340334068, bias: 0.21397710505406312}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0042735626632007, inter_leg: 1.0069210852570019, stance_knee: 0.9839585802441143, swing_knee: 0.8366942705905037, stance_ankle: 1.0397836918074168, swing_ankle: 0.9566612034673848, hip_adduction: 0.9823847388543079}
    pd_gains:
      upper_body: {kp: 36.858269038429846, kd: 1.0910295952684608}
      inter_leg: {kp: 28.044683604577024, kd: 0.18890453903285018}
      stance_knee: {kp: 39.64320919468715, kd: 1.2852101361133315}
      swing_knee: {kp: 2.776011917476875, kd: 0.09831737951694682}
      stance_ankle: {kp: 34.46277655298757, kd: 0.4590196050987054}
      swing_ankle: {kp: 6.790757598513702, kd: 0.45122802787571836}
      hip_adduction: {kp: 15.537558818409485, kd: 1.047420029905437}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05693090802722848, phi_a_st: -0.19536770928737485, dphi_b: -0.027844060025335227, dphi_k_st: 0.06474124749371933, dphi_k_sw: -0.032212474356007124, dphi_a_st: -0.022338870522782092, bias: -0.4622881979364451}
      inter_leg: {phi_t_st: -0.03610271338231964, phi_il: 0.05231112585934025, phi_k_st: 0.06538867769162543, phi_k_sw: -0.14608175451262587, phi_a_st: 0.05450845671585668, dphi_il: -0.1816922010296343, bias: 0.5158578609280345}
      stance_knee: {phi_k_st: -0.014387216447154553, dphi_k_st: 0.06497218203626472, bias: 0.0701109930202476}
      swing_knee: {phi_k_sw: 0.10045265226055021, dphi_k_sw: 0.02248289445756841, bias: -0.13703857179916099}
      stance_ankle: {phi_b: -0.020270726687707085, phi_k_st: 0.02314626818144156, phi_a_st: 0.04967417116894923, phi_a_sw: 0.10793786283583717, dphi_t_st: -0.06770349117112168, dphi_il: -0.02107441057364065, dphi_k_st: 0.038770460911460254, dphi_a_st: 0.00553876148423567, dphi_a_sw: 0.00034819624920336655, bias: -0.5786364442915966}
      swing_ankle: {phi_a_sw: 0.008418695839457108, dphi_a_sw: -0.06095077625446406, bias: 0.057955043313567316}
      hip_adduction: {phi_a_st: 0.15065707802757133, dphi_a_st: -0.013066998278031988, phi_roll: 0.02675441594373347, phi_yaw: -0.09651333094184307, phi_add: 0.08948512579462006, dphi_roll: 0.10797864555436623, dphi_yaw: 0.04308400253662961, dphi_add: -0.11531108703870853, bias: 0.21225959139440997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9898047750147003, inter_leg: 0.9961852046748236, stance_knee: 1.0368589164846058, swing_knee: 0.8246319252478624, stance_ankle: 1.0143632264933014, swing_ankle: 1.0178021155941426, hip_adduction: 0.9554770392682964}
    pd_gains:
      upper_body: {kp: 36.88236053569973, kd: 1.0762141570228927}
      inter_leg: {kp: 28.048970416248796, kd: 0.21256871361485197}
      stance_knee: {kp: 39.63159649934511, kd: 1.2920859616481133}
      swing_knee: {kp: 2.769853042598732, kd: 0.09301142248475028}
      stance_ankle: {kp: 34.46980258299427, kd: 0.3886249663076453}
      swing_ankle: {kp: 6.797170133159086, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.52287142516941, kd: 1.0596475076078034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06244124884760318, phi_a_st: -0.17395122560996015, dphi_b: -0.022771632333344106, dphi_k_st: 0.05259051833366418, dphi_k_sw: -0.04317770943943369, dphi_a_st: 0.014114106064078527, bias: -0.46994550703123866}
      inter_leg: {phi_t_st: -0.051300522604550376, phi_il: 0.04496990847660303, phi_k_st: 0.05039292382781042, phi_k_sw: -0.19210857153682073, phi_a_st: 0.03685977648736139, dphi_il: -0.20644190292136755, bias: 0.5435663824128238}
      stance_knee: {phi_k_st: -0.01237803061860488, dphi_k_st: 0.09086502400223281, bias: 0.0796497114958692}
      swing_knee: {phi_k_sw: 0.09498080708201176, dphi_k_sw: 0.019557414602433907, bias: -0.1224852824553698}
      stance_ankle: {phi_b: -0.049891361025647916, phi_k_st: -0.0011391983898018012, phi_a_st: 0.061840858258689554, phi_a_sw: 0.10053025099904778, dphi_t_st: -0.04742854719196376, dphi_il: -0.028456120945464264, dphi_k_st: 0.0373835872543453, dphi_a_st: 0.006500616134763592, dphi_a_sw: -0.0016239541924929714, bias: -0.5641892158980035}
      swing_ankle: {phi_a_sw: -0.008396042247583394, dphi_a_sw: -0.11416869732591958, bias: 0.057399348504142106}
      hip_adduction: {phi_a_st: 0.1393311480072285, dphi_a_st: 0.01815074431415613, phi_roll: 0.01955759917061802, phi_yaw: -0.10178649671156641, phi_add: 0.08860026996705304, dphi_roll: 0.14119817014524383, dphi_yaw: 0.05887367626275756, dphi_add: -0.09611160910349152, bias: 0.21697315616041304}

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
    learning_rates: {upper_body: 0.9259844843363253, inter_leg: 0.9983889263021528, stance_knee: 1.0288603042984443, swing_knee: 0.8732388615728806, stance_ankle: 1.0410351329990846, swing_ankle: 0.9669080000394028, hip_adduction: 0.9527237831800274}
    pd_gains:
      upper_body: {kp: 36.89207957640048, kd: 1.0755006603245392}
      inter_leg: {kp: 28.050082714247928, kd: 0.20448510592009098}
      stance_knee: {kp: 39.63283787116578, kd: 1.262554845715847}
      swing_knee: {kp: 2.7580762772554905, kd: 0.10253644426936973}
      stance_ankle: {kp: 34.476018723399775, kd: 0.3741647179864317}
      swing_ankle: {kp: 6.80224982396919, kd: 0.4640375416586742}
      hip_adduction: {kp: 15.5293799034724, kd: 1.0461008960850104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02858455616160926, phi_a_st: -0.18509747826241077, dphi_b: -0.029426929300623884, dphi_k_st: 0.07190739091147766, dphi_k_sw: -0.04034318893693117, dphi_a_st: -0.006258056138520712, bias: -0.46650472190958436}
      inter_leg: {phi_t_st: -0.03566360751754998, phi_il: 0.046041337352682024, phi_k_st: 0.06812171594738084, phi_k_sw: -0.18845354584831767, phi_a_st: 0.02430858603899015, dphi_il: -0.1508527884213939, bias: 0.49051113306385513}
      stance_knee: {phi_k_st: 0.007310015169871269, dphi_k_st: 0.08886506851424977, bias: 0.04540731065612805}
      swing_knee: {phi_k_sw: 0.08495608026315565, dphi_k_sw: 0.06793144505856887, bias: -0.13622082183158274}
      stance_ankle: {phi_b: -0.05007802895914759, phi_k_st: 0.01540021676944696, phi_a_st: 0.05590843350939198, phi_a_sw: 0.11776134695155747, dphi_t_st: -0.049641447125665386, dphi_il: -0.014861739063997771, dphi_k_st: 0.03569260225173362, dphi_a_st: 0.004236533789020414, dphi_a_sw: -0.008342512224982696, bias: -0.5292042904045801}
      swing_ankle: {phi_a_sw: -0.07806831859875507, dphi_a_sw: -0.07923706520461132, bias: 0.050193747557888455}
      hip_adduction: {phi_a_st: 0.13861588522638887, dphi_a_st: -0.12339187801563295, phi_roll: -0.004281002529480047, phi_yaw: -0.09773199471158862, phi_add: 0.09618190066301678, dphi_roll: 0.12461905376973054, dphi_yaw: 0.050717069518079944, dphi_add: -0.10427430377500009, bias: 0.23601050400484253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9267188348131737, inter_leg: 0.990520450276879, stance_knee: 1.0368589164846058, swing_knee: 0.8246319252478624, stance_ankle: 1.0076361087264905, swing_ankle: 0.9885554656679901, hip_adduction: 0.9534231845491246}
    pd_gains:
      upper_body: {kp: 36.89115256991444, kd: 1.0896288974197366}
      inter_leg: {kp: 28.048970416248796, kd: 0.22737572754732113}
      stance_knee: {kp: 39.63159649934511, kd: 1.3119047745020882}
      swing_knee: {kp: 2.75674384410155, kd: 0.11887959734211956}
      stance_ankle: {kp: 34.45244657035701, kd: 0.3886249663076453}
      swing_ankle: {kp: 6.797170133159086, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.53604896072928, kd: 1.0616561088633394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05252129832215926, phi_a_st: -0.17395122560996015, dphi_b: -0.028286860737043656, dphi_k_st: 0.0740707867227657, dphi_k_sw: -0.04317770943943369, dphi_a_st: -0.003921810615258439, bias: -0.45854658716605035}
      inter_leg: {phi_t_st: -0.05006560942258462, phi_il: 0.04496990847660303, phi_k_st: 0.05039292382781042, phi_k_sw: -0.17226409356644248, phi_a_st: 0.03685977648736139, dphi_il: -0.20644190292136755, bias: 0.5000077476037073}
      stance_knee: {phi_k_st: -0.01237803061860488, dphi_k_st: 0.09086502400223281, bias: 0.05159585067723079}
      swing_knee: {phi_k_sw: 0.09498080708201176, dphi_k_sw: 0.024120569256331367, bias: -0.12442080198423505}
      stance_ankle: {phi_b: -0.049891361025647916, phi_k_st: 0.009609405656172146, phi_a_st: 0.061840858258689554, phi_a_sw: 0.10708767823721721, dphi_t_st: -0.04742854719196376, dphi_il: -0.028456120945464264, dphi_k_st: 0.0373835872543453, dphi_a_st: -0.003105632862603398, dphi_a_sw: 0.0010678048334068072, bias: -0.5624075579768953}
      swing_ankle: {phi_a_sw: -0.008396042247583394, dphi_a_sw: -0.11416869732591958, bias: 0.057399348504142106}
      hip_adduction: {phi_a_st: 0.1393311480072285, dphi_a_st: -0.10915900766165079, phi_roll: -0.010567666517718899, phi_yaw: -0.11067768436794578, phi_add: 0.08682273258712062, dphi_roll: 0.14119817014524383, dphi_yaw: 0.061836253063263756, dphi_add: -0.0774838051233515, bias: 0.21697315616041304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.923444821581589, inter_leg: 0.9927470220489637, stance_knee: 1.0327912718409478, swing_knee: 0.8261843488634445, stance_ankle: 1.014419717012093, swing_ankle: 0.9689468460773935, hip_adduction: 0.971046727534376}
    pd_gains:
      upper_body: {kp: 36.86125592856006, kd: 1.120146563347712}
      inter_leg: {kp: 28.032238527727603, kd: 0.19814960890299488}
      stance_knee: {kp: 39.64790389063725, kd: 1.274736521965047}
      swing_knee: {kp: 2.7533060889355645, kd: 0.10138602538167601}
      stance_ankle: {kp: 34.508997336349594, kd: 0.3886928906007642}
      swing_ankle: {kp: 6.798385177168356, kd: 0.4380527871087844}
      hip_adduction: {kp: 15.520048351675452, kd: 1.048563588084323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04251904777629574, phi_a_st: -0.18432053877509857, dphi_b: -0.04525499405891825, dphi_k_st: 0.041741032592595685, dphi_k_sw: -0.025124242460096986, dphi_a_st: 0.006026106160355546, bias: -0.4758963243001537}
      inter_leg: {phi_t_st: -0.03995929374616269, phi_il: 0.04067933804397805, phi_k_st: 0.07629362376422946, phi_k_sw: -0.1741773564287141, phi_a_st: 0.004335210284666101, dphi_il: -0.20480915319827753, bias: 0.5010900729404887}
      stance_knee: {phi_k_st: -0.005492511008514601, dphi_k_st: 0.08744821571243809, bias: 0.08750646029914856}
      swing_knee: {phi_k_sw: 0.0823559635917627, dphi_k_sw: 0.060224941176244204, bias: -0.13078223520618043}
      stance_ankle: {phi_b: -0.039940832097853506, phi_k_st: 0.025877238391655063, phi_a_st: 0.05522794220035363, phi_a_sw: 0.10410298434865034, dphi_t_st: -0.08482832774099847, dphi_il: -0.04164345710850153, dphi_k_st: 0.03028052937339069, dphi_a_st: 0.014275955012371602, dphi_a_sw: 0.006453021577964401, bias: -0.5279188576344076}
      swing_ankle: {phi_a_sw: -0.046593450137207996, dphi_a_sw: -0.07863361776583389, bias: 0.051192586084155264}
      hip_adduction: {phi_a_st: 0.12933939588131171, dphi_a_st: 0.023450954121130643, phi_roll: -0.006179772044469857, phi_yaw: -0.1058677028266388, phi_add: 0.08678226714941302, dphi_roll: 0.1423942818894158, dphi_yaw: 0.061509155788847525, dphi_add: -0.08062265430935422, bias: 0.22781818124533082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9181019289568194, inter_leg: 0.9904896447018188, stance_knee: 1.0025681531342996, swing_knee: 0.8380570661063349, stance_ankle: 1.0149680478296415, swing_ankle: 0.9555205587418115, hip_adduction: 0.9564143751566639}
    pd_gains:
      upper_body: {kp: 36.869154283361944, kd: 1.1124926754107507}
      inter_leg: {kp: 28.033981226505137, kd: 0.22460753547965215}
      stance_knee: {kp: 39.638329447350614, kd: 1.3159200510296214}
      swing_knee: {kp: 2.7820754464243564, kd: 0.09646965129849072}
      stance_ankle: {kp: 34.49508531514462, kd: 0.4445633078400841}
      swing_ankle: {kp: 6.790315632315131, kd: 0.4533440399818487}
      hip_adduction: {kp: 15.514688580188388, kd: 1.0383179988884914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03922585394228039, phi_a_st: -0.17984733303210043, dphi_b: -0.03256111796911332, dphi_k_st: 0.0691991209973462, dphi_k_sw: -0.027800878811907882, dphi_a_st: -0.0068411816913734, bias: -0.4876930319052613}
      inter_leg: {phi_t_st: -0.03673048407898295, phi_il: -0.026560366105031152, phi_k_st: 0.04891682592354778, phi_k_sw: -0.1884300524026402, phi_a_st: 0.07760913651587217, dphi_il: -0.18888487846492874, bias: 0.5464510937721841}
      stance_knee: {phi_k_st: -0.017212851045741467, dphi_k_st: 0.08935949061067609, bias: 0.06266144760780962}
      swing_knee: {phi_k_sw: 0.09972493266849893, dphi_k_sw: 0.021923376122749926, bias: -0.12978102626067692}
      stance_ankle: {phi_b: -0.04376527229941614, phi_k_st: 0.02318615741869797, phi_a_st: 0.05560962592692393, phi_a_sw: 0.10585880586887975, dphi_t_st: -0.04684757880753843, dphi_il: -0.03842037529497529, dphi_k_st: 0.041129254181979547, dphi_a_st: 0.021689169554041883, dphi_a_sw: -0.008734009285277764, bias: -0.5571364670508469}
      swing_ankle: {phi_a_sw: 0.0011561565988379803, dphi_a_sw: -0.04896862617393631, bias: 0.06730521652222111}
      hip_adduction: {phi_a_st: 0.15261410544080103, dphi_a_st: 0.023469208858060742, phi_roll: 0.008003532962646814, phi_yaw: -0.11695830230602738, phi_add: 0.08108047914532414, dphi_roll: 0.16200120221224484, dphi_yaw: 0.05784208252726204, dphi_add: -0.07412744693818847, bias: 0.22722092137144434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924245701018129, inter_leg: 0.9952845297889127, stance_knee: 1.0152887489978368, swing_knee: 0.880660834719565, stance_ankle: 1.0142730150999573, swing_ankle: 0.9683202874262287, hip_adduction: 0.969736277631807}
    pd_gains:
      upper_body: {kp: 36.866973001415545, kd: 1.1061281721953526}
      inter_leg: {kp: 28.049284689855458, kd: 0.2037214037740183}
      stance_knee: {kp: 39.636952415563314, kd: 1.3006840070457595}
      swing_knee: {kp: 2.776084586607287, kd: 0.0937551388817097}
      stance_ankle: {kp: 34.480626756915754, kd: 0.38328380934304684}
      swing_ankle: {kp: 6.810117600742845, kd: 0.45721004054326303}
      hip_adduction: {kp: 15.534332459401936, kd: 1.0254745707255757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04089855345199965, phi_a_st: -0.18818018291295524, dphi_b: -0.024781608002609076, dphi_k_st: 0.07838242913123589, dphi_k_sw: -0.02900507093533822, dphi_a_st: 0.0028012845256551065, bias: -0.4708669983551921}
      inter_leg: {phi_t_st: -0.037650934989005035, phi_il: -0.029530678396552493, phi_k_st: 0.06282238709501059, phi_k_sw: -0.18642999195816165, phi_a_st: 0.04065568504840561, dphi_il: -0.2021188816984474, bias: 0.5283176514390153}
      stance_knee: {phi_k_st: -0.018151941149946307, dphi_k_st: 0.08701881922701572, bias: 0.06338553949370518}
      swing_knee: {phi_k_sw: 0.07838117191715076, dphi_k_sw: 0.017811872210055764, bias: -0.10192658690949813}
      stance_ankle: {phi_b: -0.028089199857207817, phi_k_st: 0.0033231713363279444, phi_a_st: 0.047765220124308824, phi_a_sw: 0.11285830228111121, dphi_t_st: -0.05028468971577162, dphi_il: -0.0319767238143787, dphi_k_st: 0.025458380386961316, dphi_a_st: 0.021197791072459747, dphi_a_sw: 0.0021349698422869147, bias: -0.531112220110502}
      swing_ankle: {phi_a_sw: 0.008788966425832809, dphi_a_sw: -0.1066693931728383, bias: 0.05606149697850503}
      hip_adduction: {phi_a_st: 0.15353658972469522, dphi_a_st: 0.020444889909945776, phi_roll: -0.004622663173041875, phi_yaw: -0.11228654866158584, phi_add: 0.0794597139697, dphi_roll: 0.1522757565772962, dphi_yaw: 0.048855130529428005, dphi_add: -0.07486205371424853, bias: 0.20549002908599837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9982645344068893, inter_leg: 0.9950679616369673, stance_knee: 0.9797014761989435, swing_knee: 0.8836218333043602, stance_ankle: 1.0506242766358793, swing_ankle: 0.9493972275216711, hip_adduction: 0.9760443673657253}
    pd_gains:
      upper_body: {kp: 36.854252373946764, kd: 1.086714155793842}
      inter_leg: {kp: 28.042052648228097, kd: 0.1857096344930865}
      stance_knee: {kp: 39.64425113452311, kd: 1.2890305489007097}
      swing_knee: {kp: 2.7786101871104556, kd: 0.0909702308320436}
      stance_ankle: {kp: 34.47397240095738, kd: 0.3906170286995614}
      swing_ankle: {kp: 6.7835288601356805, kd: 0.44729450015009853}
      hip_adduction: {kp: 15.543508693791646, kd: 1.0482727463921981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025077237607493343, phi_a_st: -0.1897172860064921, dphi_b: -0.048990522283685264, dphi_k_st: 0.07064073141236299, dphi_k_sw: -0.024830262000957337, dphi_a_st: -0.0069558103507831575, bias: -0.4594922633138887}
      inter_leg: {phi_t_st: -0.025586504144350163, phi_il: -0.030243628164835765, phi_k_st: 0.050020242815889404, phi_k_sw: -0.1447802554743412, phi_a_st: 0.07291563010424634, dphi_il: -0.1810395808721554, bias: 0.5169219472912088}
      stance_knee: {phi_k_st: -0.00763888178715175, dphi_k_st: 0.06296412173601991, bias: 0.05543375980945826}
      swing_knee: {phi_k_sw: 0.10489125798343235, dphi_k_sw: 0.009853308280642232, bias: -0.12598440456537233}
      stance_ankle: {phi_b: -0.026823670263194713, phi_k_st: 0.024460882962395764, phi_a_st: 0.04468379332745744, phi_a_sw: 0.11090727468935666, dphi_t_st: -0.06074030509394775, dphi_il: -0.012611259074169814, dphi_k_st: 0.02854770264732491, dphi_a_st: 0.008760625910181757, dphi_a_sw: 0.00433754459912618, bias: -0.5706721678448827}
      swing_ankle: {phi_a_sw: -0.0567987501815107, dphi_a_sw: -0.06489917687091089, bias: 0.06242630701455597}
      hip_adduction: {phi_a_st: 0.16020413332720812, dphi_a_st: 0.03991377691599244, phi_roll: 0.006731724777054508, phi_yaw: -0.10253176053067518, phi_add: 0.09266062507022124, dphi_roll: 0.14305043269556822, dphi_yaw: 0.03809820450236983, dphi_add: -0.11425172716834453, bias: 0.24836838877263948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9903343986813293, inter_leg: 0.9984379626465513, stance_knee: 1.0364445135730425, swing_knee: 0.8400162879548847, stance_ankle: 1.0404321374966132, swing_ankle: 1.0049412783730967, hip_adduction: 0.9713131341368314}
    pd_gains:
      upper_body: {kp: 36.8542293621722, kd: 1.0944424647453994}
      inter_leg: {kp: 28.01202775393039, kd: 0.2017349397644391}
      stance_knee: {kp: 39.61745209067754, kd: 1.2769134537362068}
      swing_knee: {kp: 2.764970990371788, kd: 0.09134502536954617}
      stance_ankle: {kp: 34.46726449006763, kd: 0.39316403811013656}
      swing_ankle: {kp: 6.790620221742182, kd: 0.42004497660589013}
      hip_adduction: {kp: 15.541103283724137, kd: 1.051288098683507}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04787014395845236, phi_a_st: -0.16312882276364524, dphi_b: -0.02586723828736552, dphi_k_st: 0.049037202929226545, dphi_k_sw: -0.012156991682007144, dphi_a_st: -0.008404850583925996, bias: -0.4686376193841805}
      inter_leg: {phi_t_st: -0.052994412528916214, phi_il: 0.05676243363012314, phi_k_st: 0.03172512655091774, phi_k_sw: -0.12613662912742257, phi_a_st: 0.03381309419151096, dphi_il: -0.1975841382106719, bias: 0.5147587472441165}
      stance_knee: {phi_k_st: -0.00818020984259523, dphi_k_st: 0.06260817205984125, bias: 0.0621772973240896}
      swing_knee: {phi_k_sw: 0.07535660285532778, dphi_k_sw: 0.055578691393788716, bias: -0.1277801438070604}
      stance_ankle: {phi_b: -0.043954926889968465, phi_k_st: 0.0026920757064847825, phi_a_st: 0.031327849553627454, phi_a_sw: 0.13772468180615763, dphi_t_st: -0.08364344658679297, dphi_il: -0.013831593575993065, dphi_k_st: 0.044906991633655975, dphi_a_st: -0.0004424382195055525, dphi_a_sw: -0.007840098087103545, bias: -0.5856373976975823}
      swing_ankle: {phi_a_sw: -0.057420693708503, dphi_a_sw: -0.05991888859484536, bias: 0.046160192958289666}
      hip_adduction: {phi_a_st: 0.13746183292128558, dphi_a_st: -0.04432023125200953, phi_roll: 0.01647340369548342, phi_yaw: -0.10680280819171467, phi_add: 0.10998564646290723, dphi_roll: 0.14977674836775803, dphi_yaw: 0.06333015468838618, dphi_add: -0.06147326495763747, bias: 0.2093519381607303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9819655300012992, inter_leg: 0.9992660946076647, stance_knee: 1.0065640940727496, swing_knee: 0.8085789255748926, stance_ankle: 1.0650442314599669, swing_ankle: 0.9676580326732984, hip_adduction: 0.9994987289411537}
    pd_gains:
      upper_body: {kp: 36.87700703190788, kd: 1.1397438039881487}
      inter_leg: {kp: 28.05142250248186, kd: 0.19871980533994052}
      stance_knee: {kp: 39.63580722969197, kd: 1.2950265106049097}
      swing_knee: {kp: 2.7700198572802264, kd: 0.09532651101232299}
      stance_ankle: {kp: 34.483247197233176, kd: 0.3786961131388171}
      swing_ankle: {kp: 6.803614930495874, kd: 0.4481402395906211}
      hip_adduction: {kp: 15.534661456994224, kd: 1.045456887673843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04180926467748905, phi_a_st: -0.2008296476810256, dphi_b: -0.019422979379500466, dphi_k_st: 0.06978222699747486, dphi_k_sw: -0.03538815274786889, dphi_a_st: -0.0034489065302241283, bias: -0.45990258222707503}
      inter_leg: {phi_t_st: -0.034244972154204356, phi_il: -0.03278722179787569, phi_k_st: 0.05316103353765885, phi_k_sw: -0.1510345809135827, phi_a_st: 0.027373414686135578, dphi_il: -0.1934196487578979, bias: 0.5055293703796288}
      stance_knee: {phi_k_st: -0.024200344345318293, dphi_k_st: 0.09532621432194609, bias: 0.0753226306222683}
      swing_knee: {phi_k_sw: 0.07415869334732562, dphi_k_sw: 0.005175185898612688, bias: -0.1302009940990419}
      stance_ankle: {phi_b: -0.037935655086858394, phi_k_st: 0.015477723154756366, phi_a_st: 0.05103108823502438, phi_a_sw: 0.11787619658152249, dphi_t_st: -0.07554156425881454, dphi_il: -0.03109366118384035, dphi_k_st: 0.0014823710459136888, dphi_a_st: -0.0025908123494651296, dphi_a_sw: -0.0017079478460243413, bias: -0.5328690607491915}
      swing_ankle: {phi_a_sw: 0.004415151081414611, dphi_a_sw: -0.06643270942500548, bias: 0.056560935640260455}
      hip_adduction: {phi_a_st: 0.1456778643158275, dphi_a_st: -0.03205090149640991, phi_roll: -0.00812878014233243, phi_yaw: -0.10994574559406026, phi_add: 0.07745080038950772, dphi_roll: 0.13427965434948835, dphi_yaw: 0.03855340812887885, dphi_add: -0.09389735122726246, bias: 0.20928482718016783}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302831343453293, inter_leg: 0.9768922461939216, stance_knee: 1.028013445945755, swing_knee: 0.8817942770987685, stance_ankle: 1.02566448356704, swing_ankle: 0.9680994624388503, hip_adduction: 0.9959726703535584}
    pd_gains:
      upper_body: {kp: 36.8656736697678, kd: 1.1187986080979033}
      inter_leg: {kp: 28.05361274197962, kd: 0.19856094557655427}
      stance_knee: {kp: 39.63812030433844, kd: 1.283284910581519}
      swing_knee: {kp: 2.7637870372273805, kd: 0.0918675042943872}
      stance_ankle: {kp: 34.47443875288269, kd: 0.37284836741762933}
      swing_ankle: {kp: 6.798320726128311, kd: 0.46815702940053505}
      hip_adduction: {kp: 15.537284410264572, kd: 1.0509911680293116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03919682734998024, phi_a_st: -0.1805984303754004, dphi_b: -0.03529500485900654, dphi_k_st: 0.04614150936709828, dphi_k_sw: -0.017155934453350313, dphi_a_st: -0.0015608138118360123, bias: -0.45762558672670905}
      inter_leg: {phi_t_st: -0.03605706556323128, phi_il: 0.03434236953087296, phi_k_st: 0.0526984017713574, phi_k_sw: -0.19247452661784115, phi_a_st: 0.06478610829661276, dphi_il: -0.20186609173168835, bias: 0.5467272130291168}
      stance_knee: {phi_k_st: 0.0040923843347291265, dphi_k_st: 0.0855602753617628, bias: 0.08195026337160904}
      swing_knee: {phi_k_sw: 0.08173964199571722, dphi_k_sw: 0.013521989948925178, bias: -0.1253993790272951}
      stance_ankle: {phi_b: -0.0353347656710509, phi_k_st: -0.0051439129777533935, phi_a_st: 0.045494768996186395, phi_a_sw: 0.13433450753769424, dphi_t_st: -0.05588831173580237, dphi_il: -0.015314127637975327, dphi_k_st: 0.007779545864528902, dphi_a_st: 0.009414149590810099, dphi_a_sw: -0.0033908453235692885, bias: -0.5191005945444577}
      swing_ankle: {phi_a_sw: 0.003121678952261351, dphi_a_sw: -0.10863917892682742, bias: 0.05335253302134156}
      hip_adduction: {phi_a_st: 0.14549058020756545, dphi_a_st: 0.010290568403119796, phi_roll: 0.027583524134534347, phi_yaw: -0.11242570371408668, phi_add: 0.0733379418609649, dphi_roll: 0.12190758505475445, dphi_yaw: 0.050272838057450836, dphi_add: -0.0869978183996833, bias: 0.22803281149926408}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147037071788554, inter_leg: 1.0078099875661317, stance_knee: 0.99600753714408, swing_knee: 0.8736406436879564, stance_ankle: 1.04028194214456, swing_ankle: 0.9885554656679901, hip_adduction: 0.9645422910693583}
    pd_gains:
      upper_body: {kp: 36.87240055944963, kd: 1.0712720601407852}
      inter_leg: {kp: 28.051084722264022, kd: 0.1687284509236267}
      stance_knee: {kp: 39.631766439868606, kd: 1.2569741476719323}
      swing_knee: {kp: 2.7514179187240972, kd: 0.11887959734211956}
      stance_ankle: {kp: 34.46582767168449, kd: 0.37506143751509924}
      swing_ankle: {kp: 6.747045726507581, kd: 0.47095570033954265}
      hip_adduction: {kp: 15.53604896072928, kd: 1.0616561088633394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05252129832215926, phi_a_st: -0.20026329023760053, dphi_b: -0.0218380359526157, dphi_k_st: 0.0740707867227657, dphi_k_sw: -0.04107887391011798, dphi_a_st: -0.008417720468564234, bias: -0.4832389873324152}
      inter_leg: {phi_t_st: -0.04489827511885696, phi_il: 0.01320826450326265, phi_k_st: 0.056554479374338704, phi_k_sw: -0.20391450003412712, phi_a_st: 0.05584893889671205, dphi_il: -0.1369386769724907, bias: 0.5000077476037073}
      stance_knee: {phi_k_st: -0.005333083955441558, dphi_k_st: 0.1065125546043527, bias: 0.07260047122521152}
      swing_knee: {phi_k_sw: 0.10211728655256957, dphi_k_sw: 0.025519790187673766, bias: -0.12442080198423505}
      stance_ankle: {phi_b: -0.04777415374021321, phi_k_st: 0.02551084017459579, phi_a_st: 0.03964649129527918, phi_a_sw: 0.10708767823721721, dphi_t_st: -0.06607185150387004, dphi_il: -0.032936205812786855, dphi_k_st: 0.009055352793452749, dphi_a_st: -0.003105632862603398, dphi_a_sw: -0.003848280588565037, bias: -0.5624075579768953}
      swing_ankle: {phi_a_sw: -0.008866693145263753, dphi_a_sw: -0.08599602591137882, bias: 0.058249031883773464}
      hip_adduction: {phi_a_st: 0.14802946410817525, dphi_a_st: 0.0025820753090895357, phi_roll: -0.010567666517718899, phi_yaw: -0.11067768436794578, phi_add: 0.08682273258712062, dphi_roll: 0.08775081328010925, dphi_yaw: 0.061836253063263756, dphi_add: -0.0774838051233515, bias: 0.231754640093723}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9961226695567192, inter_leg: 0.9977428871787275, stance_knee: 1.0293152660228508, swing_knee: 0.8252403895411823, stance_ankle: 1.0403221522003592, swing_ankle: 0.9945867241252717, hip_adduction: 0.9801034550342494}
    pd_gains:
      upper_body: {kp: 36.87321254737331, kd: 1.0928548040599166}
      inter_leg: {kp: 28.00760434192294, kd: 0.18066669788414974}
      stance_knee: {kp: 39.62267122358439, kd: 1.2725448061846178}
      swing_knee: {kp: 2.7719041418769477, kd: 0.08861951453517573}
      stance_ankle: {kp: 34.4658072423664, kd: 0.45437736939142226}
      swing_ankle: {kp: 6.7545578650895415, kd: 0.4255325423102026}
      hip_adduction: {kp: 15.54032301062395, kd: 1.0452068580354754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035617175087141614, phi_a_st: -0.20700648073116992, dphi_b: -0.03033886167615719, dphi_k_st: 0.04929530758114388, dphi_k_sw: -0.02375354787677312, dphi_a_st: -0.0021181511221661222, bias: -0.47677301716740983}
      inter_leg: {phi_t_st: -0.046226796623140644, phi_il: 0.031020434566797157, phi_k_st: 0.06810685607908208, phi_k_sw: -0.19653023482761486, phi_a_st: 0.07041714002375467, dphi_il: -0.17564588254838034, bias: 0.5051407561014228}
      stance_knee: {phi_k_st: -5.5008796863534684e-05, dphi_k_st: 0.06457098759568013, bias: 0.07739844512697641}
      swing_knee: {phi_k_sw: 0.0808095847475831, dphi_k_sw: 0.024980872213069372, bias: -0.13161335402239102}
      stance_ankle: {phi_b: -0.037743387044963876, phi_k_st: 0.004700798256750207, phi_a_st: 0.038393601562737134, phi_a_sw: 0.12487630342827184, dphi_t_st: -0.03830271670235781, dphi_il: -0.016758015234294557, dphi_k_st: 0.03700727286547346, dphi_a_st: 0.005631253713731924, dphi_a_sw: -0.012199189872075017, bias: -0.5909384607021249}
      swing_ankle: {phi_a_sw: 0.019820737229727707, dphi_a_sw: -0.06119730001019269, bias: 0.05920158125830733}
      hip_adduction: {phi_a_st: 0.1383428102790173, dphi_a_st: -0.00021559759178070396, phi_roll: 0.008117437537972207, phi_yaw: -0.10475118221183445, phi_add: 0.09239564877581621, dphi_roll: 0.13953215466467603, dphi_yaw: 0.05362784177052653, dphi_add: -0.06724035594436019, bias: 0.21225051084250202}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0017752951939338, inter_leg: 1.0074505293912916, stance_knee: 1.0088789215857987, swing_knee: 0.834293700400254, stance_ankle: 1.0413182635998677, swing_ankle: 1.0005864790900163, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.865668612478146, kd: 1.0794956977137597}
      inter_leg: {kp: 28.02227950312475, kd: 0.19880441692860162}
      stance_knee: {kp: 39.62135203368459, kd: 1.3063678067591749}
      swing_knee: {kp: 2.759170588043943, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.47479009011512, kd: 0.39843122624842997}
      swing_ankle: {kp: 6.795140155282243, kd: 0.4484508217699007}
      hip_adduction: {kp: 15.528047347507439, kd: 1.0525660205603873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03733325606082759, phi_a_st: -0.1800767191475437, dphi_b: -0.047944104305952515, dphi_k_st: 0.05388045787597183, dphi_k_sw: -0.0047551601363870185, dphi_a_st: -0.0020108084648350543, bias: -0.47581023180327353}
      inter_leg: {phi_t_st: -0.03590331544978205, phi_il: 0.04990828259276369, phi_k_st: 0.05725190994434423, phi_k_sw: -0.19480391127635666, phi_a_st: 0.06874176028221374, dphi_il: -0.1979304059883059, bias: 0.5379075794978029}
      stance_knee: {phi_k_st: -0.008640093559181923, dphi_k_st: 0.09457744470607628, bias: 0.07601801800752836}
      swing_knee: {phi_k_sw: 0.08628789460920593, dphi_k_sw: 0.05767367276905489, bias: -0.12634563209963756}
      stance_ankle: {phi_b: -0.05095115077175695, phi_k_st: 0.01226734397593389, phi_a_st: 0.057130080194535506, phi_a_sw: 0.11348989028980679, dphi_t_st: -0.08730726830366145, dphi_il: -0.03159677072557915, dphi_k_st: -0.009568332766742994, dphi_a_st: 0.014612263779612767, dphi_a_sw: -0.0040469030465749714, bias: -0.576450937070657}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.0466973929793238, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.13714475570265683, dphi_a_st: 0.017890065974068493, phi_roll: 0.012457734565356891, phi_yaw: -0.10673555062494416, phi_add: 0.08281866653276856, dphi_roll: 0.15377413707814416, dphi_yaw: 0.05378304471175595, dphi_add: -0.08283699655930173, bias: 0.221470571115926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9282813172891805, inter_leg: 1.004931559936976, stance_knee: 1.0075512601356225, swing_knee: 0.8764760277180595, stance_ankle: 1.0166481847921962, swing_ankle: 0.9568667896294748, hip_adduction: 1.0036816605975187}
    pd_gains:
      upper_body: {kp: 36.88414865903171, kd: 1.0843618576074079}
      inter_leg: {kp: 28.048362646100667, kd: 0.19818477340336155}
      stance_knee: {kp: 39.652476041629704, kd: 1.3011987666040108}
      swing_knee: {kp: 2.755377878049301, kd: 0.11260650691758087}
      stance_ankle: {kp: 34.465166766811734, kd: 0.38634607986258274}
      swing_ankle: {kp: 6.806690182189688, kd: 0.4556346786914226}
      hip_adduction: {kp: 15.484661123730941, kd: 1.049166748841821}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030170081500604583, phi_a_st: -0.1949566072230798, dphi_b: -0.0322767991397071, dphi_k_st: 0.07673923830445348, dphi_k_sw: -0.038269394132605175, dphi_a_st: -0.0061604473689215915, bias: -0.46057339058555785}
      inter_leg: {phi_t_st: -0.03562003852768017, phi_il: -0.04098604827269224, phi_k_st: 0.06338891589515801, phi_k_sw: -0.17478729446365032, phi_a_st: 0.03643876123117895, dphi_il: -0.20524190918416907, bias: 0.4945412323055927}
      stance_knee: {phi_k_st: 0.003775584698427111, dphi_k_st: 0.08654599870903457, bias: 0.04564933595807849}
      swing_knee: {phi_k_sw: 0.06940041043451248, dphi_k_sw: 0.01997670826489039, bias: -0.13819687064840278}
      stance_ankle: {phi_b: -0.028381991840535553, phi_k_st: 0.016385217510318035, phi_a_st: 0.03145875892614344, phi_a_sw: 0.11941065463115248, dphi_t_st: -0.04315657737385065, dphi_il: -0.03255191236715057, dphi_k_st: 0.009781022039235625, dphi_a_st: 0.01708317063133369, dphi_a_sw: 0.004016320997399251, bias: -0.5322207500649875}
      swing_ankle: {phi_a_sw: -0.0771565865719051, dphi_a_sw: -0.10937645198926844, bias: 0.06845710207241754}
      hip_adduction: {phi_a_st: 0.13843489824764552, dphi_a_st: 0.014556988976743405, phi_roll: 0.001035032976716409, phi_yaw: -0.10918745341458881, phi_add: 0.09236272242994992, dphi_roll: 0.12109177395205364, dphi_yaw: 0.056662107066608, dphi_add: -0.09212527042844432, bias: 0.23661982565333742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234736192607117, inter_leg: 0.9851034793630068, stance_knee: 1.006524075084978, swing_knee: 0.874637397343059, stance_ankle: 1.0205824494802107, swing_ankle: 1.0069148519709343, hip_adduction: 0.998745031394751}
    pd_gains:
      upper_body: {kp: 36.86817379327333, kd: 1.123932000417425}
      inter_leg: {kp: 28.051360551322308, kd: 0.20056354955369537}
      stance_knee: {kp: 39.63884396154527, kd: 1.3020174053748892}
      swing_knee: {kp: 2.763010696405351, kd: 0.0930119144926168}
      stance_ankle: {kp: 34.465136503044086, kd: 0.3783970693671104}
      swing_ankle: {kp: 6.7969350608324755, kd: 0.43012695085648933}
      hip_adduction: {kp: 15.526855812273373, kd: 1.0600671435312996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04131429138660962, phi_a_st: -0.18298973918736613, dphi_b: -0.02781963529150263, dphi_k_st: 0.0709596839702564, dphi_k_sw: -0.02153819622259072, dphi_a_st: -0.00452475938403833, bias: -0.47465618156183376}
      inter_leg: {phi_t_st: -0.03782919279558241, phi_il: -0.03893809268098927, phi_k_st: 0.055598156369184325, phi_k_sw: -0.17816877934328826, phi_a_st: 0.01978528445260669, dphi_il: -0.20803017162228452, bias: 0.5315846720626093}
      stance_knee: {phi_k_st: -0.015110643492359476, dphi_k_st: 0.09377700114386071, bias: 0.08060788900121167}
      swing_knee: {phi_k_sw: 0.08833628772031783, dphi_k_sw: 0.05845398683061459, bias: -0.12509413243115922}
      stance_ankle: {phi_b: -0.031192695271784154, phi_k_st: 0.01710792761332125, phi_a_st: 0.06734519521308083, phi_a_sw: 0.09145071438912328, dphi_t_st: -0.051164163285540215, dphi_il: -0.023873438662852874, dphi_k_st: 0.01746671542439576, dphi_a_st: 0.020719087724763628, dphi_a_sw: 0.01806913330921634, bias: -0.532022986227747}
      swing_ankle: {phi_a_sw: -0.04818003059179068, dphi_a_sw: -0.09900130167053167, bias: 0.06526929087615525}
      hip_adduction: {phi_a_st: 0.15172327848350073, dphi_a_st: 0.02446623299176385, phi_roll: -0.0016915303585879021, phi_yaw: -0.11172283273734276, phi_add: 0.09585826829870688, dphi_roll: 0.14468638380321683, dphi_yaw: 0.04354831062131372, dphi_add: -0.06746552874446855, bias: 0.2059194353137267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231105165098822, inter_leg: 0.9882834067187007, stance_knee: 0.9977444139092958, swing_knee: 0.8880739517038586, stance_ankle: 1.0154362576520444, swing_ankle: 0.9675813456972013, hip_adduction: 1.0049750119029623}
    pd_gains:
      upper_body: {kp: 36.891694712939156, kd: 1.111167143308052}
      inter_leg: {kp: 28.036815989161884, kd: 0.19467893225414185}
      stance_knee: {kp: 39.62269777490242, kd: 1.2951609843505938}
      swing_knee: {kp: 2.7700274413557597, kd: 0.09717690984499339}
      stance_ankle: {kp: 34.483028745647765, kd: 0.3737650951827418}
      swing_ankle: {kp: 6.80804660027199, kd: 0.45490658983670523}
      hip_adduction: {kp: 15.522533701788264, kd: 1.0420730872675996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03889771362713229, phi_a_st: -0.18093334602181407, dphi_b: -0.031144828600514426, dphi_k_st: 0.06282022921846174, dphi_k_sw: -0.039616504492623814, dphi_a_st: -0.0072525025975420905, bias: -0.4641759255740564}
      inter_leg: {phi_t_st: -0.03321414167961631, phi_il: -0.03143716205667649, phi_k_st: 0.056474945877152134, phi_k_sw: -0.17577243943863302, phi_a_st: 0.025655194887044933, dphi_il: -0.19992738324965442, bias: 0.5323432652709872}
      stance_knee: {phi_k_st: -0.003280452820774424, dphi_k_st: 0.10012900889818133, bias: 0.0618309560501579}
      swing_knee: {phi_k_sw: 0.07696760308948761, dphi_k_sw: 0.0146734952514123, bias: -0.13323146420823465}
      stance_ankle: {phi_b: -0.04250626418312442, phi_k_st: 0.005797895262418204, phi_a_st: 0.05614363794626875, phi_a_sw: 0.12676353599040732, dphi_t_st: -0.045280707600693054, dphi_il: -0.023212659218076113, dphi_k_st: 0.02599122853630323, dphi_a_st: 0.027268443486287937, dphi_a_sw: 0.0012268010927601368, bias: -0.5272216120388986}
      swing_ankle: {phi_a_sw: 0.006474129492841738, dphi_a_sw: -0.11639328845237168, bias: 0.06390757800539018}
      hip_adduction: {phi_a_st: 0.1503534132630851, dphi_a_st: 0.01456832744813395, phi_roll: -0.007386823357484893, phi_yaw: -0.11513989014465702, phi_add: 0.07813982794475943, dphi_roll: 0.14828969921300814, dphi_yaw: 0.05201292911401914, dphi_add: -0.09311006888638197, bias: 0.2303161764524614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9890432337137716, inter_leg: 1.0020183967836456, stance_knee: 1.0060354526502548, swing_knee: 0.8119839151785304, stance_ankle: 1.0766082110382085, swing_ankle: 0.9958248290234573, hip_adduction: 0.9834874454050068}
    pd_gains:
      upper_body: {kp: 36.88376749423531, kd: 1.1523287162623972}
      inter_leg: {kp: 28.03838081102813, kd: 0.22406103876476013}
      stance_knee: {kp: 39.63900336205386, kd: 1.2900830103823933}
      swing_knee: {kp: 2.7830638619437913, kd: 0.10921716561903975}
      stance_ankle: {kp: 34.4803934850247, kd: 0.38919957501751845}
      swing_ankle: {kp: 6.789508195487504, kd: 0.448661312047789}
      hip_adduction: {kp: 15.523716446617142, kd: 1.0548287364341422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057253750396274034, phi_a_st: -0.18510272875903488, dphi_b: -0.03633531236218203, dphi_k_st: 0.07580950269268967, dphi_k_sw: -0.014947193951322824, dphi_a_st: 0.009760344121386861, bias: -0.4596854094629274}
      inter_leg: {phi_t_st: -0.035210019208035966, phi_il: 0.048676736343786504, phi_k_st: 0.05046635393369119, phi_k_sw: -0.1539561166372665, phi_a_st: 0.06081863196058419, dphi_il: -0.2021220855112935, bias: 0.5344851219231703}
      stance_knee: {phi_k_st: -0.002453777617433563, dphi_k_st: 0.11143037760541241, bias: 0.07352796036203674}
      swing_knee: {phi_k_sw: 0.0875191651743923, dphi_k_sw: 0.010407999865419817, bias: -0.12485032204484932}
      stance_ankle: {phi_b: -0.0369778749488985, phi_k_st: 0.029587156984091006, phi_a_st: 0.059881875375719006, phi_a_sw: 0.11068207552328978, dphi_t_st: -0.07143403768782278, dphi_il: -0.03440621927294675, dphi_k_st: -0.01706667139216085, dphi_a_st: 0.004791505182623009, dphi_a_sw: -0.0074501083896242265, bias: -0.567338851914663}
      swing_ankle: {phi_a_sw: -0.008046193535659767, dphi_a_sw: -0.07421102903229583, bias: 0.06311099009706066}
      hip_adduction: {phi_a_st: 0.14985547281512676, dphi_a_st: -0.03963097052528235, phi_roll: -0.012650793923713828, phi_yaw: -0.10981478901186688, phi_add: 0.08115471250143134, dphi_roll: 0.15373300367346263, dphi_yaw: 0.03677090814365839, dphi_add: -0.09853293868934886, bias: 0.20340858352328178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0017752951939338, inter_leg: 0.9961852046748236, stance_knee: 1.0088789215857987, swing_knee: 0.8246319252478624, stance_ankle: 1.0413182635998677, swing_ankle: 0.9976504399598732, hip_adduction: 0.9554770392682964}
    pd_gains:
      upper_body: {kp: 36.86794023845759, kd: 1.0794956977137597}
      inter_leg: {kp: 28.048970416248796, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63159649934511, kd: 1.2920859616481133}
      swing_knee: {kp: 2.759170588043943, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.47479009011512, kd: 0.3886249663076453}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.528047347507439, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038426347438214055, phi_a_st: -0.17395122560996015, dphi_b: -0.022771632333344106, dphi_k_st: 0.05259051833366418, dphi_k_sw: -0.0047551601363870185, dphi_a_st: 0.014114106064078527, bias: -0.46994550703123866}
      inter_leg: {phi_t_st: -0.03607907764017667, phi_il: -0.02518104080128568, phi_k_st: 0.05039292382781042, phi_k_sw: -0.19210857153682073, phi_a_st: 0.03685977648736139, dphi_il: -0.1979304059883059, bias: 0.5435663824128238}
      stance_knee: {phi_k_st: -0.006261763945978885, dphi_k_st: 0.09457744470607628, bias: 0.0796497114958692}
      swing_knee: {phi_k_sw: 0.08628789460920593, dphi_k_sw: 0.019557414602433907, bias: -0.1224852824553698}
      stance_ankle: {phi_b: -0.049891361025647916, phi_k_st: 0.02138461417514362, phi_a_st: 0.061840858258689554, phi_a_sw: 0.11997565109758127, dphi_t_st: -0.04820998404783656, dphi_il: -0.028456120945464264, dphi_k_st: 0.0373835872543453, dphi_a_st: 0.021544049609390877, dphi_a_sw: -0.0040469030465749714, bias: -0.5633707343787966}
      swing_ankle: {phi_a_sw: -0.008396042247583394, dphi_a_sw: -0.11416869732591958, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.1393311480072285, dphi_a_st: 0.01815074431415613, phi_roll: -0.005727594376735894, phi_yaw: -0.10673555062494416, phi_add: 0.08860026996705304, dphi_roll: 0.15377413707814416, dphi_yaw: 0.05378304471175595, dphi_add: -0.09611160910349152, bias: 0.20398777849341357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9114160025343394, inter_leg: 0.9888767295839573, stance_knee: 1.033619613193849, swing_knee: 0.872658857333192, stance_ankle: 1.0094855263595515, swing_ankle: 1.003257915998921, hip_adduction: 0.969934586750221}
    pd_gains:
      upper_body: {kp: 36.86317754338402, kd: 1.0778418609866491}
      inter_leg: {kp: 28.050271622562274, kd: 0.2262453801982252}
      stance_knee: {kp: 39.61849556932926, kd: 1.2863093024963257}
      swing_knee: {kp: 2.7757543606491093, kd: 0.09009842713015223}
      stance_ankle: {kp: 34.478295451940646, kd: 0.3855462629822365}
      swing_ankle: {kp: 6.778921289896195, kd: 0.45845950065403285}
      hip_adduction: {kp: 15.51230148721272, kd: 1.044014361536114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03074196414235033, phi_a_st: -0.18560099742035746, dphi_b: -0.030611294082137863, dphi_k_st: 0.04963150837025616, dphi_k_sw: -0.030181678058931526, dphi_a_st: -0.007301688445351212, bias: -0.48554633520439444}
      inter_leg: {phi_t_st: -0.0424355751507968, phi_il: 0.014049011066091271, phi_k_st: 0.05876470061868248, phi_k_sw: -0.17279751370435661, phi_a_st: 0.03617371286378825, dphi_il: -0.18011488266763606, bias: 0.5540531930046168}
      stance_knee: {phi_k_st: 0.0012357650695309355, dphi_k_st: 0.08491072934827056, bias: 0.06019495596220294}
      swing_knee: {phi_k_sw: 0.09717981877293833, dphi_k_sw: 0.015940142629248158, bias: -0.15150173260946015}
      stance_ankle: {phi_b: -0.05192323633074782, phi_k_st: -0.01269597621680918, phi_a_st: 0.06951660050048317, phi_a_sw: 0.09588674342616488, dphi_t_st: -0.046427028845868634, dphi_il: -0.016026262431250698, dphi_k_st: 0.028368986393339905, dphi_a_st: 0.02988679554907308, dphi_a_sw: -0.005562038443064242, bias: -0.533685059335316}
      swing_ankle: {phi_a_sw: -0.054728441165016864, dphi_a_sw: -0.0961525221164003, bias: 0.056397403424013594}
      hip_adduction: {phi_a_st: 0.16158920922112072, dphi_a_st: 0.027619376405643027, phi_roll: -0.002003432943345894, phi_yaw: -0.1051088671570635, phi_add: 0.09509049319864221, dphi_roll: 0.14485129050174417, dphi_yaw: 0.05933005697072921, dphi_add: -0.08069269600144645, bias: 0.21916936371226742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0027925394243553, inter_leg: 1.004095372986002, stance_knee: 1.0325718628769247, swing_knee: 0.8265404499744058, stance_ankle: 1.0282201114892102, swing_ankle: 0.9987244963603894, hip_adduction: 0.9611695937086661}
    pd_gains:
      upper_body: {kp: 36.86214971528058, kd: 1.1409400230770894}
      inter_leg: {kp: 28.02850963314183, kd: 0.1968421437033112}
      stance_knee: {kp: 39.61554928127983, kd: 1.3085165460093537}
      swing_knee: {kp: 2.7637293275385004, kd: 0.0936124207815159}
      stance_ankle: {kp: 34.476829008494185, kd: 0.39801731602078905}
      swing_ankle: {kp: 6.789102948324983, kd: 0.43473148131511785}
      hip_adduction: {kp: 15.521245508175541, kd: 1.0469984786000743}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046232619235660175, phi_a_st: -0.17183582270851286, dphi_b: -0.060511241458071574, dphi_k_st: 0.05515451014586711, dphi_k_sw: 0.0026853273604234406, dphi_a_st: -0.0006271243388228731, bias: -0.47664830275519654}
      inter_leg: {phi_t_st: -0.03044466896946903, phi_il: 0.04654489891422955, phi_k_st: 0.05813761043952051, phi_k_sw: -0.13213753839017398, phi_a_st: 0.08218929839713174, dphi_il: -0.18074795698000343, bias: 0.5081998739384439}
      stance_knee: {phi_k_st: -0.006839971602936713, dphi_k_st: 0.10253282365386428, bias: 0.08220160567278731}
      swing_knee: {phi_k_sw: 0.08251581780769604, dphi_k_sw: 0.053884999068658394, bias: -0.12134602512546436}
      stance_ankle: {phi_b: -0.025870725163842194, phi_k_st: 0.005307828538768001, phi_a_st: 0.01891431753930776, phi_a_sw: 0.11009877151396709, dphi_t_st: -0.0832174846940699, dphi_il: -0.02241593374310541, dphi_k_st: 0.03174276807784183, dphi_a_st: 0.006638906101486496, dphi_a_sw: 0.00748870806135116, bias: -0.5869347073200393}
      swing_ankle: {phi_a_sw: -0.03969311975619614, dphi_a_sw: -0.05192028245739281, bias: 0.05395738414161046}
      hip_adduction: {phi_a_st: 0.1298992134894617, dphi_a_st: -0.013957064796179242, phi_roll: 0.012544253011824522, phi_yaw: -0.11315321326062934, phi_add: 0.12686548088503363, dphi_roll: 0.15913058547810127, dphi_yaw: 0.0340277887818432, dphi_add: -0.06038909921907834, bias: 0.21965385422452818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9237644327733986, inter_leg: 0.9831475491899527, stance_knee: 1.0372566487730313, swing_knee: 0.8835452935196771, stance_ankle: 1.0281149264230434, swing_ankle: 1.0062935986345438, hip_adduction: 0.9654254190743934}
    pd_gains:
      upper_body: {kp: 36.87206401449776, kd: 1.0790384089075618}
      inter_leg: {kp: 28.053243013939554, kd: 0.21126812775483134}
      stance_knee: {kp: 39.632327870886776, kd: 1.2602689630044965}
      swing_knee: {kp: 2.760781788210757, kd: 0.10542800845497738}
      stance_ankle: {kp: 34.482247968020054, kd: 0.37977918329052873}
      swing_ankle: {kp: 6.785494184256842, kd: 0.4668024681674529}
      hip_adduction: {kp: 15.53088357821277, kd: 1.0538914313432397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048316551401558466, phi_a_st: -0.1808537561005703, dphi_b: -0.03359131270355833, dphi_k_st: 0.07299795663139408, dphi_k_sw: -0.029226720267820014, dphi_a_st: 0.00016721042606069247, bias: -0.45042469048572786}
      inter_leg: {phi_t_st: -0.042253904485355716, phi_il: 0.03358644980135837, phi_k_st: 0.03459453589843915, phi_k_sw: -0.11559266968972196, phi_a_st: 0.07577530393305885, dphi_il: -0.19716304849099794, bias: 0.5377682759226434}
      stance_knee: {phi_k_st: 0.0008827976232454789, dphi_k_st: 0.0964011075932216, bias: 0.06670269649917833}
      swing_knee: {phi_k_sw: 0.08384486272177359, dphi_k_sw: 0.05275857575981044, bias: -0.12412692738546999}
      stance_ankle: {phi_b: -0.04190985276951028, phi_k_st: -0.019097206433107892, phi_a_st: 0.056091317155767394, phi_a_sw: 0.10976397893423658, dphi_t_st: -0.04598176183525292, dphi_il: -0.0041850485297342385, dphi_k_st: -0.005001515924767435, dphi_a_st: 0.02066366715177201, dphi_a_sw: 0.002738398860522951, bias: -0.5352371740206419}
      swing_ankle: {phi_a_sw: 0.0011546071391412816, dphi_a_sw: -0.11393939383220446, bias: 0.06845191015550407}
      hip_adduction: {phi_a_st: 0.14786977185605096, dphi_a_st: 0.024542970135615308, phi_roll: -0.016863273560790978, phi_yaw: -0.10430998096116412, phi_add: 0.08113182142699517, dphi_roll: 0.14123557076500629, dphi_yaw: 0.06560981991277649, dphi_add: -0.078981491060726, bias: 0.2100527393926327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235072346485039, inter_leg: 0.9927526862778333, stance_knee: 0.9916963243159397, swing_knee: 0.8851558628617172, stance_ankle: 1.0158709348490447, swing_ankle: 0.9659041526265921, hip_adduction: 0.9838731146095888}
    pd_gains:
      upper_body: {kp: 36.876160899489605, kd: 1.1179440425934872}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2898826408199342}
      swing_knee: {kp: 2.760966290296998, kd: 0.09027885560922093}
      stance_ankle: {kp: 34.46564585900491, kd: 0.3788232610796294}
      swing_ankle: {kp: 6.791226780364374, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.0596762131646784}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03717184581827568, phi_a_st: -0.19765782094898907, dphi_b: -0.022278477935008076, dphi_k_st: 0.07427001665133669, dphi_k_sw: -0.026044912066960524, dphi_a_st: 0.01081089895084342, bias: -0.4782905305084668}
      inter_leg: {phi_t_st: -0.04965692767548025, phi_il: 0.05407036466567247, phi_k_st: 0.04844743045894244, phi_k_sw: -0.1973584185794625, phi_a_st: 0.06766346838148905, dphi_il: -0.19788530559707246, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -0.016454923142575684, dphi_k_st: 0.09097445662864655, bias: 0.07325409662226445}
      swing_knee: {phi_k_sw: 0.08340899250191494, dphi_k_sw: 0.014597014315195795, bias: -0.12418070471853526}
      stance_ankle: {phi_b: -0.039892534194586785, phi_k_st: 0.0007452866178529954, phi_a_st: 0.052555107412271776, phi_a_sw: 0.11501625167309046, dphi_t_st: -0.07051176442078397, dphi_il: -0.02774843180489218, dphi_k_st: 0.024073872382873524, dphi_a_st: -0.012303487500017266, dphi_a_sw: 0.0018539477376150785, bias: -0.5453476541162976}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.10223738078179967, bias: 0.06498323098678953}
      hip_adduction: {phi_a_st: 0.16175531110889405, dphi_a_st: 0.019080328378668517, phi_roll: 0.023582762289850595, phi_yaw: -0.1033836350853611, phi_add: 0.10565501579278111, dphi_roll: 0.11775158249344986, dphi_yaw: 0.03489129238282758, dphi_add: -0.09849794550560349, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391719876680177, inter_leg: 1.001173040140637, stance_knee: 0.9956626449081579, swing_knee: 0.8415933221837333, stance_ankle: 1.0040989107972857, swing_ankle: 1.0001801609952374, hip_adduction: 0.968351254077247}
    pd_gains:
      upper_body: {kp: 36.86080701691368, kd: 1.1200272637428597}
      inter_leg: {kp: 28.027233900579567, kd: 0.22618146051940421}
      stance_knee: {kp: 39.642787341353184, kd: 1.3340281532198075}
      swing_knee: {kp: 2.7545678117124206, kd: 0.10123049946749817}
      stance_ankle: {kp: 34.45170139081432, kd: 0.3991940499090462}
      swing_ankle: {kp: 6.797390726919475, kd: 0.43674806769798524}
      hip_adduction: {kp: 15.53634196136545, kd: 1.0651563294667534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04250000579924447, phi_a_st: -0.17097420821359277, dphi_b: -0.02999843124980178, dphi_k_st: 0.06952511933009664, dphi_k_sw: -0.02095538963629346, dphi_a_st: -0.005949918600107838, bias: -0.4587174763189974}
      inter_leg: {phi_t_st: -0.05210724906154563, phi_il: 5.121763227159369e-05, phi_k_st: 0.06644704423570193, phi_k_sw: -0.159132552494357, phi_a_st: -0.0021216278589978495, dphi_il: -0.184199791148455, bias: 0.4994571567954938}
      stance_knee: {phi_k_st: -0.016619989388108446, dphi_k_st: 0.10566451517440913, bias: 0.052550327844656214}
      swing_knee: {phi_k_sw: 0.10569947981668959, dphi_k_sw: 0.058125931924546924, bias: -0.12514370648218096}
      stance_ankle: {phi_b: -0.04284528587120624, phi_k_st: 0.02421077979758022, phi_a_st: 0.022308524752350033, phi_a_sw: 0.10717128921051473, dphi_t_st: -0.06402536943256672, dphi_il: -0.038528837003046525, dphi_k_st: 0.007357264964780951, dphi_a_st: -0.0013036391493951981, dphi_a_sw: 0.00937147831871319, bias: -0.5772626863747354}
      swing_ankle: {phi_a_sw: -0.06565465529863057, dphi_a_sw: -0.0850069965406822, bias: 0.06338365697882392}
      hip_adduction: {phi_a_st: 0.12657564947927008, dphi_a_st: -0.019286086817956113, phi_roll: -0.010886955927497775, phi_yaw: -0.11303990888465493, phi_add: 0.07807461385273774, dphi_roll: 0.07458338900053348, dphi_yaw: 0.060890738023915404, dphi_add: -0.05996002834698996, bias: 0.20540246683515928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0064611754012607, inter_leg: 1.0034438788288333, stance_knee: 0.9838057181820353, swing_knee: 0.8351428870375605, stance_ankle: 1.032989944334002, swing_ankle: 0.9505063833575562, hip_adduction: 0.9781623296050679}
    pd_gains:
      upper_body: {kp: 36.87152599319704, kd: 1.1066589951323178}
      inter_leg: {kp: 28.063270367329473, kd: 0.18079481678047993}
      stance_knee: {kp: 39.647992265912734, kd: 1.2834460681011077}
      swing_knee: {kp: 2.7658207853067966, kd: 0.09197226395799735}
      stance_ankle: {kp: 34.47312549838157, kd: 0.4583232359893838}
      swing_ankle: {kp: 6.790262418401859, kd: 0.44347858314787497}
      hip_adduction: {kp: 15.546335395721979, kd: 1.040722243880851}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039426239948690475, phi_a_st: -0.20916678499414895, dphi_b: -0.0353155960080391, dphi_k_st: 0.06669852610336754, dphi_k_sw: -0.03451589669859971, dphi_a_st: -0.00190936686838697, bias: -0.477778599041289}
      inter_leg: {phi_t_st: -0.0341549292554517, phi_il: 0.04471296678976724, phi_k_st: 0.06757895487396473, phi_k_sw: -0.19941384210291732, phi_a_st: 0.0720741725404237, dphi_il: -0.1769503510607021, bias: 0.5141327124497725}
      stance_knee: {phi_k_st: -0.004862409485975461, dphi_k_st: 0.06057062190578196, bias: 0.0684669581231023}
      swing_knee: {phi_k_sw: 0.09849696886115882, dphi_k_sw: 0.025162386472844245, bias: -0.1327528296368419}
      stance_ankle: {phi_b: -0.03496689385773176, phi_k_st: 0.03777437023936072, phi_a_st: 0.04754098631629534, phi_a_sw: 0.11968265608502308, dphi_t_st: -0.06269018454908082, dphi_il: -0.02460458704834778, dphi_k_st: 0.005203747009646127, dphi_a_st: 0.0071682731381283935, dphi_a_sw: 0.0036772751480310057, bias: -0.5762524220371333}
      swing_ankle: {phi_a_sw: 0.012506136237404632, dphi_a_sw: -0.10547843857472347, bias: 0.05441016506283613}
      hip_adduction: {phi_a_st: 0.15273875635807876, dphi_a_st: 0.0007842277552714484, phi_roll: 0.00956506302635902, phi_yaw: -0.10105872072159178, phi_add: 0.085438081417787, dphi_roll: 0.1365916169192216, dphi_yaw: 0.05471252738474346, dphi_add: -0.0643012585742188, bias: 0.21101364059330557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934809707284181, inter_leg: 0.989345458779289, stance_knee: 1.0001965744757715, swing_knee: 0.8444402043436547, stance_ankle: 1.0054837125238916, swing_ankle: 0.99056440163553, hip_adduction: 1.0097876135092798}
    pd_gains:
      upper_body: {kp: 36.885365529262806, kd: 1.1223790468696484}
      inter_leg: {kp: 28.023895572212208, kd: 0.2106002340402789}
      stance_knee: {kp: 39.628394510318806, kd: 1.304391873080292}
      swing_knee: {kp: 2.7589905325241086, kd: 0.12276188632224941}
      stance_ankle: {kp: 34.456886396534685, kd: 0.38474480453564874}
      swing_ankle: {kp: 6.801772946776581, kd: 0.44987842306649034}
      hip_adduction: {kp: 15.534578500642498, kd: 1.0527254110514956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04548453017810794, phi_a_st: -0.17104741518238817, dphi_b: -0.02815231915629927, dphi_k_st: 0.05379276928765012, dphi_k_sw: -0.024565651306574832, dphi_a_st: -0.005546346286540998, bias: -0.4728935555952453}
      inter_leg: {phi_t_st: -0.04030771867942438, phi_il: 0.0058016704039352655, phi_k_st: 0.05877527406313963, phi_k_sw: -0.17306613375798546, phi_a_st: 0.03486099571639781, dphi_il: -0.1419452562638761, bias: 0.49360841278465095}
      stance_knee: {phi_k_st: 0.006411855099140815, dphi_k_st: 0.10503954369046663, bias: 0.08111455611083791}
      swing_knee: {phi_k_sw: 0.09157978638103736, dphi_k_sw: 0.02445501892692419, bias: -0.11982428348324048}
      stance_ankle: {phi_b: -0.05786371571344825, phi_k_st: 0.027295163394164004, phi_a_st: 0.048045166829429796, phi_a_sw: 0.10817069503739102, dphi_t_st: -0.07097543219840861, dphi_il: -0.02959146636436813, dphi_k_st: 0.0019499432295459192, dphi_a_st: 0.007290876255224804, dphi_a_sw: 0.00037366796502194717, bias: -0.5663399108059005}
      swing_ankle: {phi_a_sw: -0.01373611336826042, dphi_a_sw: -0.05490096071453097, bias: 0.061046750952678294}
      hip_adduction: {phi_a_st: 0.14461156469201833, dphi_a_st: -0.009546738708103596, phi_roll: 0.003449528059872883, phi_yaw: -0.11012470970727521, phi_add: 0.07200291827100912, dphi_roll: 0.1638559777257497, dphi_yaw: 0.04544365076803148, dphi_add: -0.0607269751202789, bias: 0.20740756337183242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9960853048288328, inter_leg: 0.9936951535092069, stance_knee: 0.9920023705186409, swing_knee: 0.8394559160996937, stance_ankle: 1.031300001862468, swing_ankle: 0.942633789383006, hip_adduction: 0.9744562810009452}
    pd_gains:
      upper_body: {kp: 36.88511221009747, kd: 1.0631607391915956}
      inter_leg: {kp: 28.04585503909185, kd: 0.16048645224125677}
      stance_knee: {kp: 39.63805631463143, kd: 1.2835937499620214}
      swing_knee: {kp: 2.782546641097193, kd: 0.11158253993550807}
      stance_ankle: {kp: 34.47083440364621, kd: 0.4598234546803782}
      swing_ankle: {kp: 6.809596997009851, kd: 0.435195158806646}
      hip_adduction: {kp: 15.523959251897598, kd: 1.0526377304428516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05970608094528878, phi_a_st: -0.20249477026224175, dphi_b: -0.014663739540056545, dphi_k_st: 0.06793989175903611, dphi_k_sw: -0.04134758784455057, dphi_a_st: -0.012262355652052317, bias: -0.4695431649109088}
      inter_leg: {phi_t_st: -0.03670926868424179, phi_il: -0.030584820438438187, phi_k_st: 0.06087521365346967, phi_k_sw: -0.1961011661289402, phi_a_st: 0.013849221080256392, dphi_il: -0.17181539131353943, bias: 0.5074432033877392}
      stance_knee: {phi_k_st: -0.007231879525069879, dphi_k_st: 0.06991523738229762, bias: 0.07013676919074471}
      swing_knee: {phi_k_sw: 0.09438370327236306, dphi_k_sw: 0.024072269850449753, bias: -0.12700671365778327}
      stance_ankle: {phi_b: -0.05362169426622386, phi_k_st: -0.0009934851452626167, phi_a_st: 0.03284362588178068, phi_a_sw: 0.09903560250473711, dphi_t_st: -0.06808405523376658, dphi_il: -0.03028673537335839, dphi_k_st: -0.020561215434114564, dphi_a_st: 0.020213785702018417, dphi_a_sw: -0.012423901538565003, bias: -0.5373264970222104}
      swing_ankle: {phi_a_sw: 0.000822902164395694, dphi_a_sw: -0.0931890510984274, bias: 0.06284708350012903}
      hip_adduction: {phi_a_st: 0.15203322721144555, dphi_a_st: 0.015364986696896272, phi_roll: -0.0012013010564055418, phi_yaw: -0.10177216180235228, phi_add: 0.1325587783692488, dphi_roll: 0.13611254414447269, dphi_yaw: 0.07432672524158344, dphi_add: -0.1140815849689264, bias: 0.23469382728989394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9917781279560702, inter_leg: 0.9916567257658543, stance_knee: 1.000974193127526, swing_knee: 0.8369852073820343, stance_ankle: 1.0357910063770461, swing_ankle: 0.9440270466714019, hip_adduction: 0.9728563502543437}
    pd_gains:
      upper_body: {kp: 36.87979065898088, kd: 1.1487718128901832}
      inter_leg: {kp: 28.04502743991971, kd: 0.23126082865720482}
      stance_knee: {kp: 39.64913261257633, kd: 1.3335207279276369}
      swing_knee: {kp: 2.7871411957531316, kd: 0.11685905886172973}
      stance_ankle: {kp: 34.48841302313843, kd: 0.46633892725064585}
      swing_ankle: {kp: 6.810093663257501, kd: 0.4549758377390454}
      hip_adduction: {kp: 15.543711589870572, kd: 1.0352300711554876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06380250384689377, phi_a_st: -0.17901907330931527, dphi_b: -0.025900465577777736, dphi_k_st: 0.06266537310722378, dphi_k_sw: -0.03156376022415358, dphi_a_st: -0.009364762454186711, bias: -0.4663976311124462}
      inter_leg: {phi_t_st: -0.03333334631745703, phi_il: 0.04603314419626876, phi_k_st: 0.06163792383479849, phi_k_sw: -0.1464589729032245, phi_a_st: 0.01570152229901056, dphi_il: -0.16748945065081086, bias: 0.5015027685955107}
      stance_knee: {phi_k_st: -0.012197232288465525, dphi_k_st: 0.07464173996488754, bias: 0.07116529258903148}
      swing_knee: {phi_k_sw: 0.0889995662125428, dphi_k_sw: 0.019786647620722887, bias: -0.12931062353644582}
      stance_ankle: {phi_b: -0.036168979969204186, phi_k_st: -0.0023754677958319472, phi_a_st: 0.06692169507085109, phi_a_sw: 0.0998936930489176, dphi_t_st: -0.08054532992543177, dphi_il: -0.02993931151821465, dphi_k_st: 0.026257679610638386, dphi_a_st: 0.0024292136383765126, dphi_a_sw: -0.010675054301780899, bias: -0.575857324811825}
      swing_ankle: {phi_a_sw: 0.00947305055340427, dphi_a_sw: -0.09674343683697843, bias: 0.07278240913239901}
      hip_adduction: {phi_a_st: 0.13626788808729776, dphi_a_st: -0.026744995545510918, phi_roll: 0.0160387331780595, phi_yaw: -0.09941183407105296, phi_add: 0.11275717934179427, dphi_roll: 0.1366297474976987, dphi_yaw: 0.07905416426551226, dphi_add: -0.07179033318456655, bias: 0.2324933131087428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9956274024632388, inter_leg: 1.008332579197635, stance_knee: 0.9866315352950638, swing_knee: 0.8579064328577998, stance_ankle: 1.022708042210679, swing_ankle: 0.9976504399598732, hip_adduction: 0.9839969507302585}
    pd_gains:
      upper_body: {kp: 36.87915143718486, kd: 1.0794956977137597}
      inter_leg: {kp: 28.05437963674337, kd: 0.19393225382988832}
      stance_knee: {kp: 39.63289778307184, kd: 1.2690298879963777}
      swing_knee: {kp: 2.788194496583716, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.47479009011512, kd: 0.44310321830171195}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.4484508217699007}
      hip_adduction: {kp: 15.528047347507439, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05228418823509266, phi_a_st: -0.19888744896711702, dphi_b: -0.04377387395915865, dphi_k_st: 0.061074310589078674, dphi_k_sw: -0.010385030844770755, dphi_a_st: -0.0083040337599392, bias: -0.47835157175584625}
      inter_leg: {phi_t_st: -0.03607907764017667, phi_il: -0.03166582534036995, phi_k_st: 0.05400552940786217, phi_k_sw: -0.15474987400078283, phi_a_st: 0.06874176028221374, dphi_il: -0.1979304059883059, bias: 0.49850687865564963}
      stance_knee: {phi_k_st: -0.007865192806158862, dphi_k_st: 0.09457744470607628, bias: 0.09104419431002733}
      swing_knee: {phi_k_sw: 0.07915565400421185, dphi_k_sw: 0.0008249401284132606, bias: -0.12634563209963756}
      stance_ankle: {phi_b: -0.05095115077175695, phi_k_st: -0.010727420521748826, phi_a_st: 0.057130080194535506, phi_a_sw: 0.12689424034679836, dphi_t_st: -0.04820998404783656, dphi_il: -0.04019434157241833, dphi_k_st: -0.009568332766742994, dphi_a_st: 0.012558904437553342, dphi_a_sw: 0.0069092796015454575, bias: -0.5633707343787966}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.09462493714670268, bias: 0.07093369439070836}
      hip_adduction: {phi_a_st: 0.15442278484160393, dphi_a_st: 0.017890065974068493, phi_roll: -0.005727594376735894, phi_yaw: -0.10673555062494416, phi_add: 0.08281866653276856, dphi_roll: 0.08637778535140068, dphi_yaw: 0.05378304471175595, dphi_add: -0.08283699655930173, bias: 0.20398777849341357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128191220848929, inter_leg: 1.006329791729852, stance_knee: 1.0246623708641323, swing_knee: 0.8669169458753226, stance_ankle: 1.035325095448682, swing_ankle: 0.97078020938597, hip_adduction: 0.9679756814564874}
    pd_gains:
      upper_body: {kp: 36.87230167274321, kd: 1.067313281145234}
      inter_leg: {kp: 28.0434223093465, kd: 0.1680149654333559}
      stance_knee: {kp: 39.63250733494335, kd: 1.258706674609643}
      swing_knee: {kp: 2.751073850568125, kd: 0.08362455356284501}
      stance_ankle: {kp: 34.47613939915006, kd: 0.3670434095015602}
      swing_ankle: {kp: 6.75581241528749, kd: 0.4405808991937147}
      hip_adduction: {kp: 15.538147408989033, kd: 1.0466714174940848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025723979448809317, phi_a_st: -0.20191379190758943, dphi_b: -0.01852366896387906, dphi_k_st: 0.0601971354765527, dphi_k_sw: -0.045643312017782205, dphi_a_st: -0.009887178123139594, bias: -0.48266298746660974}
      inter_leg: {phi_t_st: -0.04394131275434635, phi_il: -0.016633242319649334, phi_k_st: 0.07459266015082221, phi_k_sw: -0.19864825148074106, phi_a_st: 0.048461986856845066, dphi_il: -0.17295194241134412, bias: 0.532316886229572}
      stance_knee: {phi_k_st: -0.009205105187374479, dphi_k_st: 0.056947360119414904, bias: 0.06943329828312571}
      swing_knee: {phi_k_sw: 0.10345765063720713, dphi_k_sw: 0.02218419511951503, bias: -0.1466329704682463}
      stance_ankle: {phi_b: -0.03628929079052578, phi_k_st: 0.021377535997659562, phi_a_st: 0.035312063589584136, phi_a_sw: 0.11420015019820118, dphi_t_st: -0.05552769203430913, dphi_il: -0.04380258891088324, dphi_k_st: 0.009999909160688828, dphi_a_st: 0.03251322130796243, dphi_a_sw: -0.004733161820129445, bias: -0.5238423218898424}
      swing_ankle: {phi_a_sw: -0.07888171274555826, dphi_a_sw: -0.08948554075202461, bias: 0.06186939945163685}
      hip_adduction: {phi_a_st: 0.1602589506234995, dphi_a_st: 0.0010749014374794373, phi_roll: 0.004275039390352682, phi_yaw: -0.10482984323180718, phi_add: 0.12814884663409182, dphi_roll: 0.13238307992959478, dphi_yaw: 0.05551833430995496, dphi_add: -0.11234415139857175, bias: 0.23673491480380265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300235237859548, inter_leg: 0.9977701177724616, stance_knee: 1.033159711571951, swing_knee: 0.8899553080477344, stance_ankle: 1.0092271878026862, swing_ankle: 0.9670716594343565, hip_adduction: 1.013918014355082}
    pd_gains:
      upper_body: {kp: 36.868609824401915, kd: 1.1119582053508557}
      inter_leg: {kp: 28.06378085424032, kd: 0.21118020998627104}
      stance_knee: {kp: 39.639369349159196, kd: 1.2756673950852648}
      swing_knee: {kp: 2.766506403243685, kd: 0.09649646033411173}
      stance_ankle: {kp: 34.45686300945952, kd: 0.38482653784228654}
      swing_ankle: {kp: 6.781349699347718, kd: 0.4274864522703731}
      hip_adduction: {kp: 15.52043094428294, kd: 1.036557234934643}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03763116039940616, phi_a_st: -0.17578566260145945, dphi_b: -0.04185314010718702, dphi_k_st: 0.0542229330988985, dphi_k_sw: -0.021691405391379367, dphi_a_st: -0.011100587265370547, bias: -0.4805561238298731}
      inter_leg: {phi_t_st: -0.05126499558636946, phi_il: 0.03998349256533427, phi_k_st: 0.0698767633589881, phi_k_sw: -0.20262316037774578, phi_a_st: 0.0693747406899036, dphi_il: -0.19532137343020914, bias: 0.5341382357649314}
      stance_knee: {phi_k_st: -0.008134378718292503, dphi_k_st: 0.09371568784274273, bias: 0.07658659561228635}
      swing_knee: {phi_k_sw: 0.08021305268295471, dphi_k_sw: 0.06096337199850222, bias: -0.12381252600135433}
      stance_ankle: {phi_b: -0.04588652093177216, phi_k_st: -0.0089682570731623, phi_a_st: 0.052107084301622544, phi_a_sw: 0.09612210383912324, dphi_t_st: -0.055675797932252066, dphi_il: -0.015995492407435426, dphi_k_st: 0.02683156463698564, dphi_a_st: -0.01255317123315135, dphi_a_sw: -0.0058927982024704, bias: -0.5407512545203983}
      swing_ankle: {phi_a_sw: 0.015702121283201885, dphi_a_sw: -0.10144827847982772, bias: 0.052678739046751494}
      hip_adduction: {phi_a_st: 0.16162339799846823, dphi_a_st: 0.024403986558251742, phi_roll: 0.021972954612754607, phi_yaw: -0.10289189477806837, phi_add: 0.08139788924997154, dphi_roll: 0.11864261643785133, dphi_yaw: 0.05481448824936802, dphi_add: -0.07381640009325706, bias: 0.2294021035408981}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231802738558971, inter_leg: 0.992250517611237, stance_knee: 0.9991126720956696, swing_knee: 0.8813193201288203, stance_ankle: 1.0266921172345622, swing_ankle: 1.001093292865264, hip_adduction: 0.9622086233459323}
    pd_gains:
      upper_body: {kp: 36.84664914196513, kd: 1.0810626994608803}
      inter_leg: {kp: 28.043873470673972, kd: 0.22974052410073875}
      stance_knee: {kp: 39.666929459620036, kd: 1.2924640619349472}
      swing_knee: {kp: 2.7785856805285145, kd: 0.10442742362187217}
      stance_ankle: {kp: 34.456885172108684, kd: 0.3815852612161799}
      swing_ankle: {kp: 6.7983059271555275, kd: 0.45206472006456055}
      hip_adduction: {kp: 15.530804129497284, kd: 1.0512177665745717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040575612587078494, phi_a_st: -0.18748859323838493, dphi_b: -0.04545427490471726, dphi_k_st: 0.04860794487861293, dphi_k_sw: -0.043750521021971744, dphi_a_st: -0.008050664366385268, bias: -0.46331034726336845}
      inter_leg: {phi_t_st: -0.033150330898418685, phi_il: -0.028884987864028044, phi_k_st: 0.06215996631769224, phi_k_sw: -0.18114069249434414, phi_a_st: 0.08057734718088513, dphi_il: -0.20290013657917172, bias: 0.5239481085680036}
      stance_knee: {phi_k_st: -0.02028000043807566, dphi_k_st: 0.06710128424195597, bias: 0.06894799366005773}
      swing_knee: {phi_k_sw: 0.0704187010630218, dphi_k_sw: 0.014607007148474838, bias: -0.1398171331015497}
      stance_ankle: {phi_b: -0.03509622897971979, phi_k_st: -0.014880587497088815, phi_a_st: 0.06427479878114264, phi_a_sw: 0.12186154733134222, dphi_t_st: -0.07772952334369004, dphi_il: -0.00978122869084474, dphi_k_st: 0.028216731096950186, dphi_a_st: 0.034962848522249866, dphi_a_sw: 0.005432627675924799, bias: -0.5379673531848003}
      swing_ankle: {phi_a_sw: -0.053669645820664906, dphi_a_sw: -0.10325438597476333, bias: 0.06338084049508033}
      hip_adduction: {phi_a_st: 0.15124689265604047, dphi_a_st: 0.013641405944497106, phi_roll: -0.0002076239320945826, phi_yaw: -0.1173772886747286, phi_add: 0.10292080085916366, dphi_roll: 0.14669932808218566, dphi_yaw: 0.03775687061810579, dphi_add: -0.0884758516470933, bias: 0.2298721691043552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0008492362886976, inter_leg: 0.9896383264855002, stance_knee: 1.0456339759568611, swing_knee: 0.8573311917266709, stance_ankle: 1.0113547650121086, swing_ankle: 0.977076259209321, hip_adduction: 1.005401362215234}
    pd_gains:
      upper_body: {kp: 36.85805377694923, kd: 1.1121518855642147}
      inter_leg: {kp: 28.046743180560558, kd: 0.19191746845303356}
      stance_knee: {kp: 39.62589103348278, kd: 1.2729650228448464}
      swing_knee: {kp: 2.7906357126873913, kd: 0.09911031913597454}
      stance_ankle: {kp: 34.472899786379536, kd: 0.4431695764556967}
      swing_ankle: {kp: 6.797677854290348, kd: 0.4418317562101004}
      hip_adduction: {kp: 15.534878432820067, kd: 1.059561142338919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05104386436990918, phi_a_st: -0.19973952273481146, dphi_b: -0.04133090426676087, dphi_k_st: 0.07944614219444816, dphi_k_sw: -0.01242769361140472, dphi_a_st: -0.004094685755685338, bias: -0.4772618237819246}
      inter_leg: {phi_t_st: -0.030909555147967786, phi_il: 0.047057999340245474, phi_k_st: 0.05941050582836496, phi_k_sw: -0.19466804063350324, phi_a_st: 0.07073259113005571, dphi_il: -0.1253377591404084, bias: 0.5351823963938148}
      stance_knee: {phi_k_st: -0.0033911321161134962, dphi_k_st: 0.10493389260485834, bias: 0.07594719887788973}
      swing_knee: {phi_k_sw: 0.07679893441962925, dphi_k_sw: 0.057889130977920956, bias: -0.098204551271257}
      stance_ankle: {phi_b: -0.04618489499924883, phi_k_st: -0.004315028382432737, phi_a_st: 0.04172248368294823, phi_a_sw: 0.10020268918164567, dphi_t_st: -0.07696664622887672, dphi_il: -0.042040519456881656, dphi_k_st: 0.02992399189035671, dphi_a_st: 0.01621039836311504, dphi_a_sw: -0.0014846743871485806, bias: -0.5401374451200934}
      swing_ankle: {phi_a_sw: -0.004011409057490313, dphi_a_sw: -0.10587317026603775, bias: 0.07059663620301188}
      hip_adduction: {phi_a_st: 0.16217279479542074, dphi_a_st: -0.038045560918728745, phi_roll: -0.007984185726723542, phi_yaw: -0.11124125113374346, phi_add: 0.10314718362776154, dphi_roll: 0.10920683496135686, dphi_yaw: 0.053416010562375965, dphi_add: -0.07535820919094954, bias: 0.2279491793436766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203808635558965, inter_leg: 0.9963126663326278, stance_knee: 1.038714436219775, swing_knee: 0.8862392780474246, stance_ankle: 1.0211873152450814, swing_ankle: 0.9806795728751316, hip_adduction: 0.9584358003153342}
    pd_gains:
      upper_body: {kp: 36.87151979547724, kd: 1.118418451161474}
      inter_leg: {kp: 28.05253703122484, kd: 0.19190187175399298}
      stance_knee: {kp: 39.640732767503856, kd: 1.264170830673213}
      swing_knee: {kp: 2.7638035085006925, kd: 0.08860374861943812}
      stance_ankle: {kp: 34.47381709209149, kd: 0.3741335639064202}
      swing_ankle: {kp: 6.793174415649675, kd: 0.46740867190176805}
      hip_adduction: {kp: 15.529010891203777, kd: 1.0540867082857335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03607556727671669, phi_a_st: -0.17648912347651785, dphi_b: -0.023763109268554943, dphi_k_st: 0.06267959496740327, dphi_k_sw: -0.02941666847259961, dphi_a_st: 0.01109628917976976, bias: -0.45879496485832494}
      inter_leg: {phi_t_st: -0.033655083067120624, phi_il: 0.031109320594489696, phi_k_st: 0.07073401499846818, phi_k_sw: -0.180059503263749, phi_a_st: 0.06885639345189795, dphi_il: -0.18603027602384672, bias: 0.5427250449944444}
      stance_knee: {phi_k_st: -0.010621294510162554, dphi_k_st: 0.09813041342027462, bias: 0.07205475700942175}
      swing_knee: {phi_k_sw: 0.08028256974219457, dphi_k_sw: 0.055360358141879416, bias: -0.11741085612996854}
      stance_ankle: {phi_b: -0.038700841884373484, phi_k_st: -0.01143342950856224, phi_a_st: 0.06403492629783239, phi_a_sw: 0.11726276187401237, dphi_t_st: -0.049286280848634206, dphi_il: -0.009756373618090466, dphi_k_st: 0.03192454581879765, dphi_a_st: -0.003879076246516121, dphi_a_sw: -0.008104587772023011, bias: -0.5309205077816626}
      swing_ankle: {phi_a_sw: -0.04589729403947336, dphi_a_sw: -0.11057144910901942, bias: 0.05307917729835186}
      hip_adduction: {phi_a_st: 0.16334778698167265, dphi_a_st: 0.019362225941559202, phi_roll: -0.010209444050876862, phi_yaw: -0.10129921412174815, phi_add: 0.0974792903673099, dphi_roll: 0.13703597471067577, dphi_yaw: 0.05086444357303621, dphi_add: -0.08206727030257155, bias: 0.22391990953408217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92152217720914, inter_leg: 0.9911530332154268, stance_knee: 1.0042364516741733, swing_knee: 0.8880714819467767, stance_ankle: 1.0100963288997349, swing_ankle: 0.9749193696160087, hip_adduction: 1.0035716010966287}
    pd_gains:
      upper_body: {kp: 36.870766319074804, kd: 1.1119242937388312}
      inter_leg: {kp: 28.047086570805153, kd: 0.19846187767913026}
      stance_knee: {kp: 39.67168839115434, kd: 1.2971256756642398}
      swing_knee: {kp: 2.751785122082913, kd: 0.09666075062538797}
      stance_ankle: {kp: 34.472143427026424, kd: 0.3753493120424853}
      swing_ankle: {kp: 6.779986715268483, kd: 0.45366825130120564}
      hip_adduction: {kp: 15.525911463875097, kd: 1.054169982896825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03623119322689574, phi_a_st: -0.18325322260565494, dphi_b: -0.037257815795284414, dphi_k_st: 0.05626190417253121, dphi_k_sw: -0.023367913329284885, dphi_a_st: -0.005326660689289447, bias: -0.46485463367518215}
      inter_leg: {phi_t_st: -0.037258445728196664, phi_il: 0.03523734988639939, phi_k_st: 0.058886673106134546, phi_k_sw: -0.18178721049143554, phi_a_st: 0.07156550152262586, dphi_il: -0.20200768017069104, bias: 0.5549847920183917}
      stance_knee: {phi_k_st: -0.012158591588315944, dphi_k_st: 0.09263931276543073, bias: 0.07519356748484522}
      swing_knee: {phi_k_sw: 0.07081991791697023, dphi_k_sw: 0.024110073900458974, bias: -0.12674406246763065}
      stance_ankle: {phi_b: -0.03230375657560868, phi_k_st: 0.013135388058316993, phi_a_st: 0.06328483074529424, phi_a_sw: 0.12718972149967497, dphi_t_st: -0.04809583841212464, dphi_il: -0.022158370799016898, dphi_k_st: 0.018223190083997486, dphi_a_st: 0.016257541174243044, dphi_a_sw: 0.014493263409559731, bias: -0.5283649574758075}
      swing_ankle: {phi_a_sw: -0.0592584678449211, dphi_a_sw: -0.10684086628149485, bias: 0.06431701621145429}
      hip_adduction: {phi_a_st: 0.14870816709032778, dphi_a_st: 0.032914350406223876, phi_roll: -0.005382751589852108, phi_yaw: -0.1187319709279412, phi_add: 0.09110562311495927, dphi_roll: 0.1361836593711202, dphi_yaw: 0.05702155084780129, dphi_add: -0.08505890087992464, bias: 0.22705305502065956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9242428109204833, inter_leg: 0.9705119608809692, stance_knee: 1.038550365253392, swing_knee: 0.8380239998319103, stance_ankle: 1.0063875573192644, swing_ankle: 0.973617924577815, hip_adduction: 1.021525162902337}
    pd_gains:
      upper_body: {kp: 36.85378173867943, kd: 1.0866315659785533}
      inter_leg: {kp: 28.03598511820306, kd: 0.21464534868125565}
      stance_knee: {kp: 39.63588215789135, kd: 1.3268408605959383}
      swing_knee: {kp: 2.760851525938101, kd: 0.11625555475614188}
      stance_ankle: {kp: 34.474081729661506, kd: 0.37007299201077876}
      swing_ankle: {kp: 6.782689208870651, kd: 0.4248829351207025}
      hip_adduction: {kp: 15.52355823826264, kd: 1.0470531069295563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035238264020660895, phi_a_st: -0.18240408715995185, dphi_b: -0.02888569944044709, dphi_k_st: 0.05376353115385144, dphi_k_sw: -0.0014532455405918904, dphi_a_st: -0.004403000331236267, bias: -0.4662794856784603}
      inter_leg: {phi_t_st: -0.038162052869608866, phi_il: 0.05490421748882068, phi_k_st: 0.057359341026158486, phi_k_sw: -0.1820835867328238, phi_a_st: 0.06504988336605534, dphi_il: -0.13476876736995494, bias: 0.5162613295694806}
      stance_knee: {phi_k_st: -0.01438607600380268, dphi_k_st: 0.09644593885328817, bias: 0.06633242679185054}
      swing_knee: {phi_k_sw: 0.08779758915443858, dphi_k_sw: 0.022083045103591416, bias: -0.11994865524674951}
      stance_ankle: {phi_b: -0.029569044506490283, phi_k_st: 0.015939721790265322, phi_a_st: 0.06735192234890323, phi_a_sw: 0.10336648889985497, dphi_t_st: -0.06415260594728456, dphi_il: -0.002759780562447439, dphi_k_st: 0.0023091197650472574, dphi_a_st: 0.020603587922933875, dphi_a_sw: -0.007179283626012923, bias: -0.5388501898398641}
      swing_ankle: {phi_a_sw: -0.05617665568608692, dphi_a_sw: -0.1080944115841079, bias: 0.065122382106703}
      hip_adduction: {phi_a_st: 0.15798580199659729, dphi_a_st: 0.03872881521341947, phi_roll: 0.00026207142114557025, phi_yaw: -0.11936068495316925, phi_add: 0.08887189084034565, dphi_roll: 0.13843573970172415, dphi_yaw: 0.057649694286806774, dphi_add: -0.08145235678952704, bias: 0.21444063236640756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9898047750147003, inter_leg: 0.9941186234286014, stance_knee: 1.0088789215857987, swing_knee: 0.8246319252478624, stance_ankle: 1.0143632264933014, swing_ankle: 1.0178021155941426, hip_adduction: 0.9554770392682964}
    pd_gains:
      upper_body: {kp: 36.86794023845759, kd: 1.0794956977137597}
      inter_leg: {kp: 28.05437963674337, kd: 0.21256871361485197}
      stance_knee: {kp: 39.63159649934511, kd: 1.2920859616481133}
      swing_knee: {kp: 2.769853042598732, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.47479009011512, kd: 0.3918998674349315}
      swing_ankle: {kp: 6.797170133159086, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.528047347507439, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06244124884760318, phi_a_st: -0.1800767191475437, dphi_b: -0.022771632333344106, dphi_k_st: 0.05259051833366418, dphi_k_sw: -0.0047551601363870185, dphi_a_st: 0.014114106064078527, bias: -0.47308905923409}
      inter_leg: {phi_t_st: -0.051300522604550376, phi_il: -0.02518104080128568, phi_k_st: 0.05725190994434423, phi_k_sw: -0.19480391127635666, phi_a_st: 0.03685977648736139, dphi_il: -0.20644190292136755, bias: 0.5379075794978029}
      stance_knee: {phi_k_st: -0.01237803061860488, dphi_k_st: 0.09457744470607628, bias: 0.08294022913895281}
      swing_knee: {phi_k_sw: 0.09498080708201176, dphi_k_sw: 0.018426923587756674, bias: -0.1224852824553698}
      stance_ankle: {phi_b: -0.049891361025647916, phi_k_st: -0.0011391983898018012, phi_a_st: 0.057130080194535506, phi_a_sw: 0.11997565109758127, dphi_t_st: -0.04820998404783656, dphi_il: -0.03159677072557915, dphi_k_st: -0.009568332766742994, dphi_a_st: 0.021544049609390877, dphi_a_sw: -0.0040469030465749714, bias: -0.5641892158980035}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.11416869732591958, bias: 0.057399348504142106}
      hip_adduction: {phi_a_st: 0.15442278484160393, dphi_a_st: 0.017890065974068493, phi_roll: 0.01955759917061802, phi_yaw: -0.10178649671156641, phi_add: 0.08281866653276856, dphi_roll: 0.15377413707814416, dphi_yaw: 0.05378304471175595, dphi_add: -0.08283699655930173, bias: 0.20398777849341357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0006553250500274, inter_leg: 0.9900999281343468, stance_knee: 1.0394110797214111, swing_knee: 0.8316574335765733, stance_ankle: 1.0352514012276979, swing_ankle: 1.003931125111295, hip_adduction: 1.005389766571682}
    pd_gains:
      upper_body: {kp: 36.865425223457606, kd: 1.1257543469556681}
      inter_leg: {kp: 28.025350479089344, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2624473427910712}
      swing_knee: {kp: 2.7605960589179634, kd: 0.11018811364906783}
      stance_ankle: {kp: 34.46162717049073, kd: 0.3918998674349315}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.46411560358811454}
      hip_adduction: {kp: 15.528047347507439, kd: 1.055917800999893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040558127680025154, phi_a_st: -0.16965644243343483, dphi_b: -0.03237766405367959, dphi_k_st: 0.07114047390817821, dphi_k_sw: -0.0270739693569943, dphi_a_st: -0.0011617013518263513, bias: -0.46998446898507856}
      inter_leg: {phi_t_st: -0.01740605826284539, phi_il: -0.02582355058921887, phi_k_st: 0.039660513083652794, phi_k_sw: -0.11658726166989089, phi_a_st: 0.07826747503897703, dphi_il: -0.1979304059883059, bias: 0.5379075794978029}
      stance_knee: {phi_k_st: -0.006261763945978885, dphi_k_st: 0.09458142639237611, bias: 0.08448213524747976}
      swing_knee: {phi_k_sw: 0.09863055969420013, dphi_k_sw: 0.011828607811138795, bias: -0.11941539552506635}
      stance_ankle: {phi_b: -0.05125764436476737, phi_k_st: 0.02782765332576531, phi_a_st: 0.046626885125745414, phi_a_sw: 0.11798960369869366, dphi_t_st: -0.0789201509694191, dphi_il: -0.02610862127885409, dphi_k_st: -0.011959701166591556, dphi_a_st: 0.021544049609390877, dphi_a_sw: 0.00909580507010614, bias: -0.5606075707073908}
      swing_ankle: {phi_a_sw: 0.002151509583331126, dphi_a_sw: -0.10809954083554943, bias: 0.07223406964912042}
      hip_adduction: {phi_a_st: 0.14859330488840725, dphi_a_st: -0.013406589735431775, phi_roll: -0.005727594376735894, phi_yaw: -0.1112665697222324, phi_add: 0.07449343925312817, dphi_roll: 0.14465411187182056, dphi_yaw: 0.03970894160782943, dphi_add: -0.0963117610225864, bias: 0.21115804400926208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0017752951939338, inter_leg: 1.0067584735964725, stance_knee: 1.0088789215857987, swing_knee: 0.834293700400254, stance_ankle: 1.025175488565949, swing_ankle: 0.9888422617907194, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.87952594074238, kd: 1.0751693698227827}
      inter_leg: {kp: 28.054330196235718, kd: 0.16591966226778315}
      stance_knee: {kp: 39.63289778307184, kd: 1.2624473427910712}
      swing_knee: {kp: 2.759170588043943, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.470607456169226, kd: 0.37236176641653723}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.4484508217699007}
      hip_adduction: {kp: 15.528122564935735, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0315662561014927, phi_a_st: -0.1800767191475437, dphi_b: -0.028354185318757375, dphi_k_st: 0.05921795741184304, dphi_k_sw: -0.0047551601363870185, dphi_a_st: 0.0048620436859999104, bias: -0.4727028821254172}
      inter_leg: {phi_t_st: -0.03607907764017667, phi_il: -0.02518104080128568, phi_k_st: 0.05725190994434423, phi_k_sw: -0.19897774920069358, phi_a_st: 0.06874176028221374, dphi_il: -0.17199561241028433, bias: 0.5368005456099757}
      stance_knee: {phi_k_st: -0.006261763945978885, dphi_k_st: 0.06583347213463674, bias: 0.0742278674792726}
      swing_knee: {phi_k_sw: 0.08628789460920593, dphi_k_sw: 0.02148769487739488, bias: -0.12277554027665877}
      stance_ankle: {phi_b: -0.05095115077175695, phi_k_st: 0.02138461417514362, phi_a_st: 0.057130080194535506, phi_a_sw: 0.11997565109758127, dphi_t_st: -0.051467506345120255, dphi_il: -0.030628757010207196, dphi_k_st: -0.012574170200097363, dphi_a_st: 0.021544049609390877, dphi_a_sw: -0.0040469030465749714, bias: -0.5377863378119422}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.1011140405546486, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.15442278484160393, dphi_a_st: 0.017890065974068493, phi_roll: 0.0015485683164813378, phi_yaw: -0.10673555062494416, phi_add: 0.08281866653276856, dphi_roll: 0.14460175154805469, dphi_yaw: 0.051873132512101655, dphi_add: -0.08283699655930173, bias: 0.20398777849341357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154340142702518, inter_leg: 1.0133764575700075, stance_knee: 1.0197555165239567, swing_knee: 0.846503903421291, stance_ankle: 1.0205174901727754, swing_ankle: 1.0041900472731036, hip_adduction: 0.9626033475887786}
    pd_gains:
      upper_body: {kp: 36.86780919043237, kd: 1.1158961634500937}
      inter_leg: {kp: 28.04688714664446, kd: 0.21496205484237532}
      stance_knee: {kp: 39.61967565257563, kd: 1.3015236965370198}
      swing_knee: {kp: 2.7693549811534077, kd: 0.09683259969509106}
      stance_ankle: {kp: 34.489536716122124, kd: 0.44666897890555096}
      swing_ankle: {kp: 6.800895548958144, kd: 0.43910642355181345}
      hip_adduction: {kp: 15.534214989963534, kd: 1.0573643376092183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03001927685050563, phi_a_st: -0.20024370509842132, dphi_b: -0.052509652227608006, dphi_k_st: 0.04575444504955105, dphi_k_sw: -0.027830591176055734, dphi_a_st: 0.0016180136676933305, bias: -0.49214145052494346}
      inter_leg: {phi_t_st: -0.04548213503335023, phi_il: -0.0016498802732419823, phi_k_st: 0.05775272399538492, phi_k_sw: -0.12825961757599857, phi_a_st: 0.07649532568572287, dphi_il: -0.18722567983845698, bias: 0.5124296880944604}
      stance_knee: {phi_k_st: -0.003746783078835624, dphi_k_st: 0.09490938658306679, bias: 0.06794777516034695}
      swing_knee: {phi_k_sw: 0.09495102179990125, dphi_k_sw: 0.009965003411140406, bias: -0.14830611755291584}
      stance_ankle: {phi_b: -0.05453402709628312, phi_k_st: 0.01188497762731688, phi_a_st: 0.06917504943294847, phi_a_sw: 0.10736090426678987, dphi_t_st: -0.035598216097457204, dphi_il: -0.03462772561101729, dphi_k_st: 0.029945847067961905, dphi_a_st: 0.03476236730193121, dphi_a_sw: 0.011187472310151922, bias: -0.5789890354566795}
      swing_ankle: {phi_a_sw: -0.0596405962173806, dphi_a_sw: -0.04753816180330276, bias: 0.06366010942142541}
      hip_adduction: {phi_a_st: 0.12979537318503995, dphi_a_st: -0.017132323001214863, phi_roll: -0.0027092539550430585, phi_yaw: -0.11514477676614328, phi_add: 0.12897541305370436, dphi_roll: 0.16290341904764924, dphi_yaw: 0.03440882636307464, dphi_add: -0.07985390544830503, bias: 0.21986108864587128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9139796494894015, inter_leg: 0.9737414196597645, stance_knee: 1.0325184620265655, swing_knee: 0.8171364117544648, stance_ankle: 1.0116400043354745, swing_ankle: 0.9984311444155106, hip_adduction: 0.9821028620819033}
    pd_gains:
      upper_body: {kp: 36.87854617285683, kd: 1.0782592809462284}
      inter_leg: {kp: 28.053881706194613, kd: 0.20518381837609742}
      stance_knee: {kp: 39.6850775445146, kd: 1.2726607185754282}
      swing_knee: {kp: 2.752626557783245, kd: 0.08657240058436674}
      stance_ankle: {kp: 34.46875179160548, kd: 0.46186036206317455}
      swing_ankle: {kp: 6.751239677838678, kd: 0.45115953141383996}
      hip_adduction: {kp: 15.526752786773654, kd: 1.0409698244454297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.01972053104369284, phi_a_st: -0.20075155274713657, dphi_b: -0.03358161328547381, dphi_k_st: 0.0531142511801657, dphi_k_sw: -0.020165795272938228, dphi_a_st: -0.00310508116339858, bias: -0.4736693320384847}
      inter_leg: {phi_t_st: -0.03530305461473677, phi_il: 0.030425001182284736, phi_k_st: 0.07076763007652682, phi_k_sw: -0.20128984108460987, phi_a_st: 0.07538010800424626, dphi_il: -0.18360854525424833, bias: 0.5574326412113486}
      stance_knee: {phi_k_st: -0.0010865893925706366, dphi_k_st: 0.08767154369588395, bias: 0.07044508441835347}
      swing_knee: {phi_k_sw: 0.08277954377763225, dphi_k_sw: 0.025437748004378275, bias: -0.13755417248027044}
      stance_ankle: {phi_b: -0.044011910639572195, phi_k_st: 0.0031368922160604157, phi_a_st: 0.07047906717972816, phi_a_sw: 0.10125233023385434, dphi_t_st: -0.05356742751848925, dphi_il: -0.02101230896599307, dphi_k_st: 0.01557625904282612, dphi_a_st: 0.02630337067335284, dphi_a_sw: -0.01334038753900686, bias: -0.5505941513129882}
      swing_ankle: {phi_a_sw: -0.06833090659705007, dphi_a_sw: -0.09406061816379098, bias: 0.06080086032596973}
      hip_adduction: {phi_a_st: 0.14787803346438894, dphi_a_st: 0.007234182977513577, phi_roll: 0.007826312560082434, phi_yaw: -0.1143857896214633, phi_add: 0.09707611271340308, dphi_roll: 0.13868193355308933, dphi_yaw: 0.04955021866682804, dphi_add: -0.0815318710557611, bias: 0.21200520917958085}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9068251962991151, inter_leg: 0.9889765243548156, stance_knee: 1.0010916325983885, swing_knee: 0.8479895389843939, stance_ankle: 1.0415349430132148, swing_ankle: 0.9610295653563367, hip_adduction: 0.9838891822889622}
    pd_gains:
      upper_body: {kp: 36.87290545699071, kd: 1.1113674062215273}
      inter_leg: {kp: 28.030461278573537, kd: 0.21848862414211903}
      stance_knee: {kp: 39.63073473341508, kd: 1.3246337352347635}
      swing_knee: {kp: 2.7855788055586013, kd: 0.13154756278761173}
      stance_ankle: {kp: 34.49033012123188, kd: 0.44954431206486983}
      swing_ankle: {kp: 6.797169379607303, kd: 0.461096219257647}
      hip_adduction: {kp: 15.503715683662596, kd: 1.042698310644141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03690761291560244, phi_a_st: -0.1768896360101555, dphi_b: -0.026473959186516308, dphi_k_st: 0.035461149871902756, dphi_k_sw: -0.03489801472645056, dphi_a_st: -0.00513202832596606, bias: -0.482588339641584}
      inter_leg: {phi_t_st: -0.03210218349510054, phi_il: 0.0020038044607054778, phi_k_st: 0.03676200782838304, phi_k_sw: -0.11710497761010338, phi_a_st: 0.012796065114988937, dphi_il: -0.1852270135298746, bias: 0.5019334818356841}
      stance_knee: {phi_k_st: -0.006686219743690021, dphi_k_st: 0.08376257443939064, bias: 0.08207855321844816}
      swing_knee: {phi_k_sw: 0.07839574147153655, dphi_k_sw: 0.04704301488739724, bias: -0.159161047717124}
      stance_ankle: {phi_b: -0.03706537027952961, phi_k_st: 0.016955054313567287, phi_a_st: 0.03369261774819673, phi_a_sw: 0.10196100356203326, dphi_t_st: -0.0775796542572923, dphi_il: -0.036869694354064016, dphi_k_st: -0.0009868697261585001, dphi_a_st: 0.02989972509824377, dphi_a_sw: 0.019248164947696524, bias: -0.5878681111982625}
      swing_ankle: {phi_a_sw: 0.0027193966485427384, dphi_a_sw: -0.08654210146721873, bias: 0.07158178918594879}
      hip_adduction: {phi_a_st: 0.13773460301262863, dphi_a_st: -0.017321493547544926, phi_roll: -0.0032939267605703094, phi_yaw: -0.09032568674563439, phi_add: 0.09604593658603036, dphi_roll: 0.09329807350902077, dphi_yaw: 0.05727209685005424, dphi_add: -0.07614660294144211, bias: 0.21886898223238876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0077797954346244, inter_leg: 1.005940140395662, stance_knee: 0.9807529349529274, swing_knee: 0.8625311432665831, stance_ankle: 1.0195053648219785, swing_ankle: 0.948357863317606, hip_adduction: 0.9817775238983706}
    pd_gains:
      upper_body: {kp: 36.86497031094092, kd: 1.108740932100837}
      inter_leg: {kp: 28.04809249602253, kd: 0.1939420542426069}
      stance_knee: {kp: 39.659393838878486, kd: 1.2684153184847144}
      swing_knee: {kp: 2.775450695743806, kd: 0.10207466352724917}
      stance_ankle: {kp: 34.47264597866056, kd: 0.47024926437105286}
      swing_ankle: {kp: 6.780583768766768, kd: 0.4485726686111885}
      hip_adduction: {kp: 15.502071733353237, kd: 1.0406616455737387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05509922421250066, phi_a_st: -0.2004012723230289, dphi_b: -0.02679195726582525, dphi_k_st: 0.07628418341356313, dphi_k_sw: -0.034203585562782066, dphi_a_st: -0.01152033704263002, bias: -0.4640007213660277}
      inter_leg: {phi_t_st: -0.039923322810189205, phi_il: -0.029815949748815122, phi_k_st: 0.049690471683385064, phi_k_sw: -0.1609876744456995, phi_a_st: 0.05371184791691686, dphi_il: -0.1308966028005262, bias: 0.5114761202664957}
      stance_knee: {phi_k_st: -0.008702175379667297, dphi_k_st: 0.10069248269629083, bias: 0.09082736454659915}
      swing_knee: {phi_k_sw: 0.10466335585460672, dphi_k_sw: 0.004786196102455648, bias: -0.1321312134054352}
      stance_ankle: {phi_b: -0.05185242334913033, phi_k_st: 0.01783656930880215, phi_a_st: 0.03680518795822736, phi_a_sw: 0.12334223506410466, dphi_t_st: -0.06315671927332657, dphi_il: -0.0200665619399788, dphi_k_st: 0.017025693812164372, dphi_a_st: -0.002511823846417717, dphi_a_sw: -0.0036602986675861706, bias: -0.5390770297759195}
      swing_ankle: {phi_a_sw: 0.01755151165901348, dphi_a_sw: -0.09497813715491492, bias: 0.07026233910270124}
      hip_adduction: {phi_a_st: 0.15640535356394045, dphi_a_st: -0.02960198861550791, phi_roll: 0.032626042704091376, phi_yaw: -0.08756440643372265, phi_add: 0.09904848670183258, dphi_roll: 0.10858919042890229, dphi_yaw: 0.044387415633660963, dphi_add: -0.12200116600775895, bias: 0.2186167342466379}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188531263985312, inter_leg: 0.9834664299106207, stance_knee: 1.0054662181592915, swing_knee: 0.8783203058662693, stance_ankle: 1.0497876041344936, swing_ankle: 0.9601743283137364, hip_adduction: 0.9698316505307264}
    pd_gains:
      upper_body: {kp: 36.87460830550367, kd: 1.111986546499633}
      inter_leg: {kp: 28.04693125415241, kd: 0.22154747643084305}
      stance_knee: {kp: 39.638678378136866, kd: 1.3061590394793978}
      swing_knee: {kp: 2.7568844188104342, kd: 0.10466131368753401}
      stance_ankle: {kp: 34.4891310052291, kd: 0.38522087062443533}
      swing_ankle: {kp: 6.795098475322375, kd: 0.44309625371035416}
      hip_adduction: {kp: 15.486055833191209, kd: 1.0493139796373827}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03335363454803292, phi_a_st: -0.20314688943205475, dphi_b: -0.027361171576554384, dphi_k_st: 0.03692842220587222, dphi_k_sw: -0.028533296185249465, dphi_a_st: -0.0015583986106569893, bias: -0.48864750312164495}
      inter_leg: {phi_t_st: -0.03239627635213, phi_il: 0.0030028661219499092, phi_k_st: 0.04576546844242911, phi_k_sw: -0.11654768755096023, phi_a_st: 0.012960367170282153, dphi_il: -0.18001585894829947, bias: 0.48764856966213727}
      stance_knee: {phi_k_st: 0.001994807624314135, dphi_k_st: 0.08995544141904073, bias: 0.053750975536972466}
      swing_knee: {phi_k_sw: 0.08486402081100615, dphi_k_sw: 0.023886313692483625, bias: -0.14008709271778144}
      stance_ankle: {phi_b: -0.038506998858166414, phi_k_st: 0.011499150803023106, phi_a_st: 0.03452299708775339, phi_a_sw: 0.0997248202015457, dphi_t_st: -0.04756219941686587, dphi_il: -0.03669643811030816, dphi_k_st: 0.005871124191221849, dphi_a_st: 0.029185979526539355, dphi_a_sw: 0.00887543975164205, bias: -0.5332836396841206}
      swing_ankle: {phi_a_sw: 0.003928019411943359, dphi_a_sw: -0.08221604932746017, bias: 0.0550633293486677}
      hip_adduction: {phi_a_st: 0.13543127207309155, dphi_a_st: -0.1097257274674899, phi_roll: -0.0028198907545591142, phi_yaw: -0.09539783483200792, phi_add: 0.09826460811770368, dphi_roll: 0.08790040505762496, dphi_yaw: 0.051671278871738245, dphi_add: -0.10451887363440346, bias: 0.23322204301487323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9197380346060863, inter_leg: 1.009232594921746, stance_knee: 1.0459127987428753, swing_knee: 0.8386294122749838, stance_ankle: 1.0428514831454119, swing_ankle: 1.010170790419651, hip_adduction: 0.9887078462976246}
    pd_gains:
      upper_body: {kp: 36.8666385455407, kd: 1.1244928343887128}
      inter_leg: {kp: 28.032510441720163, kd: 0.2141849542231288}
      stance_knee: {kp: 39.63035204714025, kd: 1.2681229153759026}
      swing_knee: {kp: 2.766566398168397, kd: 0.09486166475397499}
      stance_ankle: {kp: 34.469629950594644, kd: 0.4002952297281631}
      swing_ankle: {kp: 6.796484176353579, kd: 0.4313165885622546}
      hip_adduction: {kp: 15.50337156988818, kd: 1.0577258687885227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04631767369779427, phi_a_st: -0.19143470619545, dphi_b: -0.04980759028700221, dphi_k_st: 0.05772456599682843, dphi_k_sw: -0.0038406981490395477, dphi_a_st: -0.0065683805738591915, bias: -0.4796216853029706}
      inter_leg: {phi_t_st: -0.04538717384752959, phi_il: 0.011029509766412923, phi_k_st: 0.07509128313130575, phi_k_sw: -0.19793857447055896, phi_a_st: 0.07198395141123483, dphi_il: -0.18272173293902913, bias: 0.49031334983502745}
      stance_knee: {phi_k_st: -0.007719743041719418, dphi_k_st: 0.10143930769440115, bias: 0.06928159792608665}
      swing_knee: {phi_k_sw: 0.08401080930827906, dphi_k_sw: 0.06647867535388918, bias: -0.12096802369613419}
      stance_ankle: {phi_b: -0.03946005182680042, phi_k_st: -0.012685278259347956, phi_a_st: 0.053109357322892216, phi_a_sw: 0.1074085653550286, dphi_t_st: -0.04593809609817304, dphi_il: -0.03936750540581741, dphi_k_st: 0.025144643853468533, dphi_a_st: -0.014739476603452447, dphi_a_sw: -0.0022829481767647954, bias: -0.569075388253156}
      swing_ankle: {phi_a_sw: 0.007347692019905898, dphi_a_sw: -0.0804504718237955, bias: 0.05988821011431718}
      hip_adduction: {phi_a_st: 0.15861309714445554, dphi_a_st: -0.010455623946886546, phi_roll: 0.023253699050267185, phi_yaw: -0.09777499146295661, phi_add: 0.07893133923288158, dphi_roll: 0.12269396912133732, dphi_yaw: 0.05867018553496906, dphi_add: -0.07838129658570937, bias: 0.22593848867028096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9137788125811988, inter_leg: 0.9986085082466799, stance_knee: 0.9939152005391816, swing_knee: 0.8834162158076962, stance_ankle: 1.0274342008881154, swing_ankle: 0.9917080534742753, hip_adduction: 0.9749555922493869}
    pd_gains:
      upper_body: {kp: 36.87354095264689, kd: 1.0725390961840466}
      inter_leg: {kp: 28.054981155696137, kd: 0.1665768704359134}
      stance_knee: {kp: 39.63323077306518, kd: 1.2825545857806333}
      swing_knee: {kp: 2.7707261249859503, kd: 0.09192714287812884}
      stance_ankle: {kp: 34.469491461374105, kd: 0.3706154711401953}
      swing_ankle: {kp: 6.752918947670182, kd: 0.436679466921304}
      hip_adduction: {kp: 15.535454809082486, kd: 1.0451079748296432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02491146799575491, phi_a_st: -0.20098684339557685, dphi_b: -0.021624510386933332, dphi_k_st: 0.06023066250179017, dphi_k_sw: -0.038122991022151526, dphi_a_st: 0.004780943942553265, bias: -0.4785890787059391}
      inter_leg: {phi_t_st: -0.034151940148021705, phi_il: -0.028954639839696504, phi_k_st: 0.0594138737308672, phi_k_sw: -0.19875603971414063, phi_a_st: 0.060559098817291795, dphi_il: -0.1750225957856492, bias: 0.542694870223582}
      stance_knee: {phi_k_st: -0.014260086919761907, dphi_k_st: 0.06359069998455227, bias: 0.06318923996173424}
      swing_knee: {phi_k_sw: 0.09176583411514219, dphi_k_sw: 0.01758945091081567, bias: -0.12084423606436714}
      stance_ankle: {phi_b: -0.05729420171059643, phi_k_st: 0.01738033650551945, phi_a_st: 0.03142843737611568, phi_a_sw: 0.10628952755047547, dphi_t_st: -0.051112904755400014, dphi_il: -0.030190406779005318, dphi_k_st: -0.015790598654789073, dphi_a_st: 0.0005772296614521932, dphi_a_sw: -0.009977474998155263, bias: -0.5355212508039269}
      swing_ankle: {phi_a_sw: -0.044399848312580176, dphi_a_sw: -0.09810249513468906, bias: 0.0669444776986125}
      hip_adduction: {phi_a_st: 0.1476108113026818, dphi_a_st: 0.015910368073342045, phi_roll: 0.010598562659144628, phi_yaw: -0.10685348103335233, phi_add: 0.1286303713669214, dphi_roll: 0.14557745759237045, dphi_yaw: 0.05824348161342701, dphi_add: -0.10978941569713305, bias: 0.23756563380035164}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9983415623127861, inter_leg: 1.0026628838279077, stance_knee: 1.0450360802120489, swing_knee: 0.8255295164990258, stance_ankle: 1.0175991798545563, swing_ankle: 0.9529858948607878, hip_adduction: 0.9501150182490109}
    pd_gains:
      upper_body: {kp: 36.8678838214637, kd: 1.1135469020840518}
      inter_leg: {kp: 28.048084556729933, kd: 0.22169802946222034}
      stance_knee: {kp: 39.6184201437602, kd: 1.2789871206619234}
      swing_knee: {kp: 2.7607346722927533, kd: 0.09526452631602457}
      stance_ankle: {kp: 34.478202096594394, kd: 0.368947899590854}
      swing_ankle: {kp: 6.789245052769355, kd: 0.4538889494644133}
      hip_adduction: {kp: 15.53441641084539, kd: 1.0445743998920245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025576628207570708, phi_a_st: -0.19219467542016988, dphi_b: -0.02827060066772591, dphi_k_st: 0.048959596699781546, dphi_k_sw: -0.027219107920838155, dphi_a_st: 0.004301919918285879, bias: -0.46806014152491765}
      inter_leg: {phi_t_st: -0.03804948386595127, phi_il: -0.032532291921533306, phi_k_st: 0.05893356244453304, phi_k_sw: -0.18811821593875866, phi_a_st: 0.009893960720806933, dphi_il: -0.1881355176444463, bias: 0.5508659734760711}
      stance_knee: {phi_k_st: -0.017138378459346952, dphi_k_st: 0.10236095948465389, bias: 0.07999166257879137}
      swing_knee: {phi_k_sw: 0.07533783452706048, dphi_k_sw: 0.0021932105560004663, bias: -0.13251229005264065}
      stance_ankle: {phi_b: -0.04925923240397509, phi_k_st: 0.024661175044586196, phi_a_st: 0.03711102625169235, phi_a_sw: 0.09925521102071441, dphi_t_st: -0.06767818989704996, dphi_il: -0.02956977276066159, dphi_k_st: 0.03331402683910593, dphi_a_st: 0.025220915474917394, dphi_a_sw: 0.004884282298106243, bias: -0.573775289689232}
      swing_ankle: {phi_a_sw: -0.05070679298056164, dphi_a_sw: -0.0953124530649658, bias: 0.06292352584560754}
      hip_adduction: {phi_a_st: 0.16224238802154298, dphi_a_st: 0.03581087621906307, phi_roll: 0.00132065259183074, phi_yaw: -0.09797372976737559, phi_add: 0.08298983087865901, dphi_roll: 0.07752143808073397, dphi_yaw: 0.05073987803797038, dphi_add: -0.07424364442580675, bias: 0.23303419285188945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.006393122679142, inter_leg: 0.987496466784558, stance_knee: 1.043424879213097, swing_knee: 0.8998348094830819, stance_ankle: 1.0392699007937785, swing_ankle: 1.002159940562122, hip_adduction: 0.9640788206493363}
    pd_gains:
      upper_body: {kp: 36.871404992127765, kd: 1.081105304388343}
      inter_leg: {kp: 28.042782611179785, kd: 0.19986545537490608}
      stance_knee: {kp: 39.62575563494113, kd: 1.2933034317140495}
      swing_knee: {kp: 2.7702028547873083, kd: 0.09848166838930847}
      stance_ankle: {kp: 34.479407101567006, kd: 0.4016932879146055}
      swing_ankle: {kp: 6.780875526853738, kd: 0.4617434423854017}
      hip_adduction: {kp: 15.536699917850465, kd: 1.0338459884434346}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030775213471904584, phi_a_st: -0.19728960245704383, dphi_b: -0.025536285368494366, dphi_k_st: 0.06839198670803046, dphi_k_sw: -0.03165256281174501, dphi_a_st: 0.00011263307510566041, bias: -0.4626676433413617}
      inter_leg: {phi_t_st: -0.04257101534791413, phi_il: 0.042286001237160184, phi_k_st: 0.047465353570211595, phi_k_sw: -0.18362677703840521, phi_a_st: 0.07850602491042558, dphi_il: -0.21190726750596187, bias: 0.530804220578776}
      stance_knee: {phi_k_st: -0.014919579782550462, dphi_k_st: 0.08947211627017446, bias: 0.060204542518945886}
      swing_knee: {phi_k_sw: 0.09130645035296456, dphi_k_sw: 0.05806894628283721, bias: -0.106885497323806}
      stance_ankle: {phi_b: -0.02803895986633537, phi_k_st: -0.009904676028755475, phi_a_st: 0.05046058785143867, phi_a_sw: 0.09646872815322938, dphi_t_st: -0.05568292090291698, dphi_il: -0.012183247530704062, dphi_k_st: 0.01893387763268588, dphi_a_st: 0.020801087582292963, dphi_a_sw: 0.0033743732877845383, bias: -0.5359284780594668}
      swing_ankle: {phi_a_sw: -0.04969233038049965, dphi_a_sw: -0.10153388019506628, bias: 0.0573024242665428}
      hip_adduction: {phi_a_st: 0.15374052006901542, dphi_a_st: 0.033997222699607074, phi_roll: -0.009776743987606838, phi_yaw: -0.10804789264119581, phi_add: 0.08805972239354189, dphi_roll: 0.14595024788978905, dphi_yaw: 0.041010226536525064, dphi_add: -0.09610930033833166, bias: 0.212171130050176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.001666467886312, inter_leg: 0.990520450276879, stance_knee: 1.0302234309260172, swing_knee: 0.8450165662557699, stance_ankle: 1.0076361087264905, swing_ankle: 0.9885554656679901, hip_adduction: 0.9662244133496907}
    pd_gains:
      upper_body: {kp: 36.865668612478146, kd: 1.132467040287328}
      inter_leg: {kp: 28.05225959056648, kd: 0.20120667068711165}
      stance_knee: {kp: 39.65003814532912, kd: 1.3119047745020882}
      swing_knee: {kp: 2.768364695917924, kd: 0.11887959734211956}
      stance_ankle: {kp: 34.45244657035701, kd: 0.39843122624842997}
      swing_ankle: {kp: 6.795140155282243, kd: 0.4315803530621151}
      hip_adduction: {kp: 15.528264261980935, kd: 1.0525660205603873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03733325606082759, phi_a_st: -0.17301356835628437, dphi_b: -0.047944104305952515, dphi_k_st: 0.05388045787597183, dphi_k_sw: -0.02390671693381177, dphi_a_st: -0.003921810615258439, bias: -0.47581023180327353}
      inter_leg: {phi_t_st: -0.05006560942258462, phi_il: 0.04990828259276369, phi_k_st: 0.056554479374338704, phi_k_sw: -0.17226409356644248, phi_a_st: 0.07620654687372394, dphi_il: -0.1369386769724907, bias: 0.5000077476037073}
      stance_knee: {phi_k_st: -0.008640093559181923, dphi_k_st: 0.1065125546043527, bias: 0.07601801800752836}
      swing_knee: {phi_k_sw: 0.10211728655256957, dphi_k_sw: 0.05767367276905489, bias: -0.12442080198423505}
      stance_ankle: {phi_b: -0.029886882944860377, phi_k_st: 0.01226734397593389, phi_a_st: 0.019907091083391653, phi_a_sw: 0.10708767823721721, dphi_t_st: -0.08730726830366145, dphi_il: -0.027937928202800784, dphi_k_st: 0.00405208796018852, dphi_a_st: 0.014612263779612767, dphi_a_sw: 0.007627573822073145, bias: -0.5624075579768953}
      swing_ankle: {phi_a_sw: -0.008866693145263753, dphi_a_sw: -0.050246545928686874, bias: 0.06166786990737056}
      hip_adduction: {phi_a_st: 0.13714475570265683, dphi_a_st: -0.10915900766165079, phi_roll: 0.012457734565356891, phi_yaw: -0.11067768436794578, phi_add: 0.12883076044529013, dphi_roll: 0.16238720869582718, dphi_yaw: 0.061836253063263756, dphi_add: -0.0774838051233515, bias: 0.2103485911979684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281064901617742, inter_leg: 0.9778681764115259, stance_knee: 1.0475702196820647, swing_knee: 0.8721453575604682, stance_ankle: 1.0156507114892754, swing_ankle: 1.0113240824843563, hip_adduction: 0.9767112651702864}
    pd_gains:
      upper_body: {kp: 36.86459619483079, kd: 1.093983443415516}
      inter_leg: {kp: 28.043640196455076, kd: 0.21372790640014108}
      stance_knee: {kp: 39.63163935499411, kd: 1.2840478852500659}
      swing_knee: {kp: 2.7616639849999505, kd: 0.08039512076288159}
      stance_ankle: {kp: 34.47102627319035, kd: 0.37689444296226476}
      swing_ankle: {kp: 6.791453347436349, kd: 0.46926019333310853}
      hip_adduction: {kp: 15.526660052701782, kd: 1.033588708754551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.022440387677454453, phi_a_st: -0.1750262988738222, dphi_b: -0.035544293598009556, dphi_k_st: 0.0550426229306806, dphi_k_sw: -0.025646642013436683, dphi_a_st: -0.019853566344557035, bias: -0.4739651658228761}
      inter_leg: {phi_t_st: -0.032854927392958776, phi_il: 0.047190352877403904, phi_k_st: 0.06638601979367317, phi_k_sw: -0.1980180969687155, phi_a_st: 0.0356458918117909, dphi_il: -0.20848408604874522, bias: 0.5287100038830493}
      stance_knee: {phi_k_st: -0.016882963687640612, dphi_k_st: 0.0767923355529096, bias: 0.06121423898726049}
      swing_knee: {phi_k_sw: 0.06805500965050892, dphi_k_sw: 0.0036677036368420422, bias: -0.10378330613453603}
      stance_ankle: {phi_b: -0.03354271754572851, phi_k_st: -0.0187156040394261, phi_a_st: 0.04216073665519098, phi_a_sw: 0.12854507233183904, dphi_t_st: -0.03882466846509152, dphi_il: -0.03568583349347735, dphi_k_st: 0.011745218517759734, dphi_a_st: 0.01918447958144152, dphi_a_sw: -0.0034587876121611825, bias: -0.5338540251230186}
      swing_ankle: {phi_a_sw: 0.003254358670537437, dphi_a_sw: -0.0905616633360234, bias: 0.06747755185281673}
      hip_adduction: {phi_a_st: 0.1468845465011997, dphi_a_st: 0.03285686082175565, phi_roll: 0.0059280530120080655, phi_yaw: -0.11155068573410626, phi_add: 0.07502623855512339, dphi_roll: 0.1243455428855298, dphi_yaw: 0.04210824785015081, dphi_add: -0.09366877691608452, bias: 0.21562287508667158}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188531263985312, inter_leg: 1.0030971943106632, stance_knee: 1.0222270159908915, swing_knee: 0.8430104434842502, stance_ankle: 1.0497876041344936, swing_ankle: 1.006909500787384, hip_adduction: 0.9698316505307264}
    pd_gains:
      upper_body: {kp: 36.8678838214637, kd: 1.080693456645186}
      inter_leg: {kp: 28.04693125415241, kd: 0.221711954524282}
      stance_knee: {kp: 39.653373550778596, kd: 1.3061590394793978}
      swing_knee: {kp: 2.778179417140144, kd: 0.09526452631602457}
      stance_ankle: {kp: 34.49440035511547, kd: 0.4470220290698089}
      swing_ankle: {kp: 6.758915751848157, kd: 0.44309625371035416}
      hip_adduction: {kp: 15.508802651172694, kd: 1.0460503823186744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03335363454803292, phi_a_st: -0.20314688943205475, dphi_b: -0.027361171576554384, dphi_k_st: 0.07966967845148742, dphi_k_sw: -0.027219107920838155, dphi_a_st: -0.004412131575986836, bias: -0.48734351970310685}
      inter_leg: {phi_t_st: -0.05676761781385911, phi_il: -0.03299711184965326, phi_k_st: 0.045298282016125235, phi_k_sw: -0.17493765373327932, phi_a_st: 0.009893960720806933, dphi_il: -0.14446742618852648, bias: 0.5508659734760711}
      stance_knee: {phi_k_st: 0.001994807624314135, dphi_k_st: 0.08995544141904073, bias: 0.06642121662120348}
      swing_knee: {phi_k_sw: 0.09932232555661279, dphi_k_sw: 0.023886313692483625, bias: -0.14008709271778144}
      stance_ankle: {phi_b: -0.04925923240397509, phi_k_st: 0.004783673822124898, phi_a_st: 0.03355055378476886, phi_a_sw: 0.09925521102071441, dphi_t_st: -0.04357210506631887, dphi_il: -0.03733445795185275, dphi_k_st: 0.005871124191221849, dphi_a_st: 0.020551110880816563, dphi_a_sw: 0.001280517973242014, bias: -0.5332836396841206}
      swing_ankle: {phi_a_sw: -0.07738945607159607, dphi_a_sw: -0.0953124530649658, bias: 0.0550633293486677}
      hip_adduction: {phi_a_st: 0.13962017070268143, dphi_a_st: -0.1097257274674899, phi_roll: -0.002800658896592802, phi_yaw: -0.1090969281788867, phi_add: 0.09499556005826902, dphi_roll: 0.12023254087140638, dphi_yaw: 0.05073987803797038, dphi_add: -0.07970463540283813, bias: 0.23303419285188945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225730708343954, inter_leg: 1.007455280751036, stance_knee: 0.989247207580287, swing_knee: 0.8313920551797926, stance_ankle: 1.0482577674883047, swing_ankle: 0.9405230296759022, hip_adduction: 0.9634074726050217}
    pd_gains:
      upper_body: {kp: 36.88589042786154, kd: 1.0752914418968507}
      inter_leg: {kp: 28.04278224664305, kd: 0.22482628929541004}
      stance_knee: {kp: 39.658683603487994, kd: 1.3149943214142148}
      swing_knee: {kp: 2.7745261020708516, kd: 0.10306942334593312}
      stance_ankle: {kp: 34.46542879826642, kd: 0.38856126105254446}
      swing_ankle: {kp: 6.760426491962338, kd: 0.4491229161559493}
      hip_adduction: {kp: 15.548350187766063, kd: 1.0494400372436425}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02281895817053518, phi_a_st: -0.19888919639294228, dphi_b: -0.030368922024589115, dphi_k_st: 0.07715539981701905, dphi_k_sw: -0.04367564836418858, dphi_a_st: -0.026670149425828876, bias: -0.46785188384430143}
      inter_leg: {phi_t_st: -0.04074846738726733, phi_il: -0.03628284490311785, phi_k_st: 0.03970068543897325, phi_k_sw: -0.1462377862557061, phi_a_st: 0.0408446870122135, dphi_il: -0.13584416359599827, bias: 0.5151944100504502}
      stance_knee: {phi_k_st: -0.016022792853928353, dphi_k_st: 0.07885146462750846, bias: 0.07372614193137558}
      swing_knee: {phi_k_sw: 0.10486267663600198, dphi_k_sw: 0.011989843272231803, bias: -0.1397443348974277}
      stance_ankle: {phi_b: -0.041724435113624406, phi_k_st: 0.021459637903341648, phi_a_st: 0.0394171055033151, phi_a_sw: 0.11288968115264701, dphi_t_st: -0.052024006994250846, dphi_il: -0.015599385340205423, dphi_k_st: 0.010188508744134423, dphi_a_st: -0.005628357736558484, dphi_a_sw: 0.007619134666739198, bias: -0.5769009980718345}
      swing_ankle: {phi_a_sw: -0.08510180092361355, dphi_a_sw: -0.06693778781151516, bias: 0.053045923037419535}
      hip_adduction: {phi_a_st: 0.139484620846131, dphi_a_st: -0.1042312151779476, phi_roll: -0.006239849589714014, phi_yaw: -0.10641065446712308, phi_add: 0.08247389694163114, dphi_roll: 0.12429487940276208, dphi_yaw: 0.03978711366246336, dphi_add: -0.10529530957619916, bias: 0.21586518428418563}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224173234095641, inter_leg: 0.9867967920926625, stance_knee: 1.0358370876294543, swing_knee: 0.8247058946964244, stance_ankle: 1.0367323004976867, swing_ankle: 0.9669692087984689, hip_adduction: 0.9538168636480947}
    pd_gains:
      upper_body: {kp: 36.86108491999693, kd: 1.1249975770053091}
      inter_leg: {kp: 28.0222087278796, kd: 0.20471497992740126}
      stance_knee: {kp: 39.628661361920415, kd: 1.2619303337113763}
      swing_knee: {kp: 2.763897105098825, kd: 0.09724395457681306}
      stance_ankle: {kp: 34.469792477002706, kd: 0.38918329177929256}
      swing_ankle: {kp: 6.768379178747801, kd: 0.4497474554044303}
      hip_adduction: {kp: 15.535163060414732, kd: 1.0481493939592263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03980541543194231, phi_a_st: -0.17109885026733648, dphi_b: -0.0358166743184187, dphi_k_st: 0.06165156611264041, dphi_k_sw: -0.0030957814023773148, dphi_a_st: -0.006893165316119439, bias: -0.4486646418308738}
      inter_leg: {phi_t_st: -0.04164814632300079, phi_il: -0.02508092352449355, phi_k_st: 0.046618403058797005, phi_k_sw: -0.15404976770091186, phi_a_st: 0.058646610325473976, dphi_il: -0.1489528813545657, bias: 0.5373461127452712}
      stance_knee: {phi_k_st: -0.006171408400115392, dphi_k_st: 0.09965342451186542, bias: 0.08205038718451924}
      swing_knee: {phi_k_sw: 0.08558490045612259, dphi_k_sw: 0.030671900726781155, bias: -0.11345450839963986}
      stance_ankle: {phi_b: -0.05548681137942887, phi_k_st: -0.005524744332858217, phi_a_st: 0.049161778634142166, phi_a_sw: 0.11711701306856337, dphi_t_st: -0.045170004318127954, dphi_il: -0.013334182060667265, dphi_k_st: -0.00871972793286124, dphi_a_st: 0.0006929900079958894, dphi_a_sw: 0.012020192190955278, bias: -0.5657734150752983}
      swing_ankle: {phi_a_sw: -0.0444591294847514, dphi_a_sw: -0.05410451893652554, bias: 0.0691473615048263}
      hip_adduction: {phi_a_st: 0.16027407436200147, dphi_a_st: -0.013713172282605891, phi_roll: -0.006417338475359188, phi_yaw: -0.10795656683164731, phi_add: 0.0800925238468154, dphi_roll: 0.15563241713970713, dphi_yaw: 0.0407191612414838, dphi_add: -0.06230773122065116, bias: 0.23472156527337776}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9885166774492374, inter_leg: 1.0034592667088416, stance_knee: 0.9989230548269374, swing_knee: 0.8914257853936586, stance_ankle: 1.0184327112584965, swing_ankle: 1.0212721931148236, hip_adduction: 0.9562990894332566}
    pd_gains:
      upper_body: {kp: 36.88700820586343, kd: 1.0839757433642208}
      inter_leg: {kp: 28.054254887710865, kd: 0.20326357436047346}
      stance_knee: {kp: 39.640068003579515, kd: 1.297156884182132}
      swing_knee: {kp: 2.762735098479535, kd: 0.09186408263685342}
      stance_ankle: {kp: 34.46885818994275, kd: 0.36867679358483435}
      swing_ankle: {kp: 6.8033446682397125, kd: 0.4583847130573875}
      hip_adduction: {kp: 15.527010808573086, kd: 1.0602415142676747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05547126751003207, phi_a_st: -0.18155053342377417, dphi_b: -0.026367454558727698, dphi_k_st: 0.06396334848048046, dphi_k_sw: -0.04380439263027094, dphi_a_st: 0.014460331916081674, bias: -0.46888177603657005}
      inter_leg: {phi_t_st: -0.0388511515491297, phi_il: 0.04366433877991127, phi_k_st: 0.05787071180667529, phi_k_sw: -0.20668492502500488, phi_a_st: 0.02619038207419832, dphi_il: -0.17173936190031436, bias: 0.5355760909808398}
      stance_knee: {phi_k_st: -0.010576381815297908, dphi_k_st: 0.06942746215811638, bias: 0.07026486380639896}
      swing_knee: {phi_k_sw: 0.08078768613818735, dphi_k_sw: 0.02401180975661732, bias: -0.11581200015911439}
      stance_ankle: {phi_b: -0.05724431426532931, phi_k_st: 0.021251990237130387, phi_a_st: 0.0665571280913226, phi_a_sw: 0.10179931338933447, dphi_t_st: -0.04117588149801391, dphi_il: -0.03611191894995627, dphi_k_st: -0.016818139221250857, dphi_a_st: 0.0037665714559090013, dphi_a_sw: -0.0030224710426019715, bias: -0.5606801451501506}
      swing_ankle: {phi_a_sw: -0.010139975624467874, dphi_a_sw: -0.11373991946083876, bias: 0.06167193783022147}
      hip_adduction: {phi_a_st: 0.14132238012269235, dphi_a_st: 0.02034804250229968, phi_roll: -0.0008092465728537029, phi_yaw: -0.10170128662847579, phi_add: 0.11988958447371098, dphi_roll: 0.14096826917562544, dphi_yaw: 0.05870801387715367, dphi_add: -0.10926996657945663, bias: 0.23137787129167833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9960786100380048, inter_leg: 1.0090268687791397, stance_knee: 1.0457641354555964, swing_knee: 0.8350860541183394, stance_ankle: 1.0126631590125803, swing_ankle: 0.9691191915965034, hip_adduction: 0.9500784442859471}
    pd_gains:
      upper_body: {kp: 36.901318499379954, kd: 1.1316803022822597}
      inter_leg: {kp: 28.036911340729663, kd: 0.18966875607079542}
      stance_knee: {kp: 39.642404293803445, kd: 1.2675290174793956}
      swing_knee: {kp: 2.7605311836866333, kd: 0.0894228962476667}
      stance_ankle: {kp: 34.47948290848699, kd: 0.37035035231106567}
      swing_ankle: {kp: 6.792953650504399, kd: 0.4546183472015077}
      hip_adduction: {kp: 15.53249959562397, kd: 1.0448655041039066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041773854538783614, phi_a_st: -0.1913842049676095, dphi_b: -0.02661359272157642, dphi_k_st: 0.060488364396589854, dphi_k_sw: -0.030504806988702005, dphi_a_st: 0.0028128025334106903, bias: -0.46721596477250127}
      inter_leg: {phi_t_st: -0.03167860222077938, phi_il: -0.02689313541272753, phi_k_st: 0.05956881892464661, phi_k_sw: -0.18630123734636816, phi_a_st: 0.037016448895004855, dphi_il: -0.1696945371352905, bias: 0.5376120797277368}
      stance_knee: {phi_k_st: -0.011408185516533793, dphi_k_st: 0.10046747145402402, bias: 0.06662412185303809}
      swing_knee: {phi_k_sw: 0.07658508858742089, dphi_k_sw: 0.008715994000116465, bias: -0.13688522176345702}
      stance_ankle: {phi_b: -0.05080758177912584, phi_k_st: 0.007463631546736649, phi_a_st: 0.03355318451428209, phi_a_sw: 0.11372675094582628, dphi_t_st: -0.06572586425184067, dphi_il: -0.030785536951211865, dphi_k_st: 0.034746124688185095, dphi_a_st: -0.0033535970599973697, dphi_a_sw: 0.008162763271340565, bias: -0.5278784398098082}
      swing_ankle: {phi_a_sw: -0.048004521192462526, dphi_a_sw: -0.09658611031179314, bias: 0.06860377687315203}
      hip_adduction: {phi_a_st: 0.15298478541343027, dphi_a_st: -0.01279016853375746, phi_roll: 0.0448456856212556, phi_yaw: -0.09524823445021856, phi_add: 0.0901875495552271, dphi_roll: 0.15677306276988182, dphi_yaw: 0.05938224254382532, dphi_add: -0.07068768081176337, bias: 0.21246614908853517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.907538425739821, inter_leg: 0.9757356929082199, stance_knee: 1.0384815408683294, swing_knee: 0.8759633409020136, stance_ankle: 1.011367446511218, swing_ankle: 1.008807969989336, hip_adduction: 0.9467704427482124}
    pd_gains:
      upper_body: {kp: 36.870595942283224, kd: 1.1174121483965924}
      inter_leg: {kp: 28.056764638751876, kd: 0.20222831967129273}
      stance_knee: {kp: 39.63485792470193, kd: 1.2771389879884405}
      swing_knee: {kp: 2.753002911149153, kd: 0.08760274155741289}
      stance_ankle: {kp: 34.47243696168613, kd: 0.3802870013543354}
      swing_ankle: {kp: 6.790468511136757, kd: 0.46799931031986686}
      hip_adduction: {kp: 15.520002867997738, kd: 1.044864773968843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041204797507114255, phi_a_st: -0.17294724884378035, dphi_b: -0.03805282658429293, dphi_k_st: 0.04864739511109704, dphi_k_sw: -0.027165027681197093, dphi_a_st: -0.005709517186650468, bias: -0.48000308358888727}
      inter_leg: {phi_t_st: -0.042667237303806234, phi_il: 0.0458607406293524, phi_k_st: 0.058792084039343426, phi_k_sw: -0.195767955736117, phi_a_st: 0.06421030488424893, dphi_il: -0.19326100509028182, bias: 0.5432219681981649}
      stance_knee: {phi_k_st: -0.009886396450425888, dphi_k_st: 0.08449574216191809, bias: 0.06412610062071347}
      swing_knee: {phi_k_sw: 0.09729437435269761, dphi_k_sw: 0.013855175554395312, bias: -0.12456239424969742}
      stance_ankle: {phi_b: -0.04005251176016045, phi_k_st: -0.0036816992347055676, phi_a_st: 0.05805625947847513, phi_a_sw: 0.1289485249267917, dphi_t_st: -0.041850503405184744, dphi_il: -0.01243422504944876, dphi_k_st: 0.018213708859749315, dphi_a_st: -0.012320141240500003, dphi_a_sw: 0.004235474811528797, bias: -0.5308424691075895}
      swing_ankle: {phi_a_sw: -0.06979976282666371, dphi_a_sw: -0.09920177600477172, bias: 0.060675293607592266}
      hip_adduction: {phi_a_st: 0.14849257317481493, dphi_a_st: 0.02092557644189592, phi_roll: 0.021589973014091064, phi_yaw: -0.10457395818919188, phi_add: 0.07186598761964372, dphi_roll: 0.1136906128521556, dphi_yaw: 0.06284690715973935, dphi_add: -0.10281210298354575, bias: 0.22492182971125468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9180830457933821, inter_leg: 1.0037343924006394, stance_knee: 1.0411567254784317, swing_knee: 0.8731917485847478, stance_ankle: 1.042846361093229, swing_ankle: 0.9752731536875597, hip_adduction: 0.9653936920594863}
    pd_gains:
      upper_body: {kp: 36.86999111974106, kd: 1.0695511793443306}
      inter_leg: {kp: 28.057277312653273, kd: 0.16648536498419983}
      stance_knee: {kp: 39.63586621739859, kd: 1.259071302863402}
      swing_knee: {kp: 2.760678226346505, kd: 0.09988068060727794}
      stance_ankle: {kp: 34.46705469326262, kd: 0.37183243894785684}
      swing_ankle: {kp: 6.794218890249654, kd: 0.43787347408431265}
      hip_adduction: {kp: 15.540074427899702, kd: 1.0450709511323841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04465214144414828, phi_a_st: -0.19406578518378303, dphi_b: -0.032148396169091466, dphi_k_st: 0.06539439558558444, dphi_k_sw: -0.03061793057712921, dphi_a_st: 0.006354521750392882, bias: -0.48052542367982076}
      inter_leg: {phi_t_st: -0.04740834606220735, phi_il: 0.03340704458839344, phi_k_st: 0.0713783909645289, phi_k_sw: -0.17800258564913163, phi_a_st: 0.07060832783783062, dphi_il: -0.16467516216880887, bias: 0.5337865269692365}
      stance_knee: {phi_k_st: -0.008109595004730907, dphi_k_st: 0.09797683034061204, bias: 0.07063278965623625}
      swing_knee: {phi_k_sw: 0.08544165070139777, dphi_k_sw: 0.03125151549168954, bias: -0.12756781690462612}
      stance_ankle: {phi_b: -0.0461985271430145, phi_k_st: -0.014642641329792656, phi_a_st: 0.039573014473938475, phi_a_sw: 0.11801522693836528, dphi_t_st: -0.04353925242819399, dphi_il: -0.04272745974654555, dphi_k_st: 0.014370015496082689, dphi_a_st: -0.005853609131388798, dphi_a_sw: 2.291941734273214e-05, bias: -0.530855347269399}
      swing_ankle: {phi_a_sw: -0.04482564012247682, dphi_a_sw: -0.08674095189233141, bias: 0.062212062580895046}
      hip_adduction: {phi_a_st: 0.15874352199805156, dphi_a_st: 0.006036198760258378, phi_roll: -0.0029982593280158537, phi_yaw: -0.10839370476846932, phi_add: 0.09355707865212727, dphi_roll: 0.1500980418936449, dphi_yaw: 0.057803271189461596, dphi_add: -0.07932671773017362, bias: 0.2305460752701392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.914424925279082, inter_leg: 0.9952656161501758, stance_knee: 1.0383637552244982, swing_knee: 0.8452444317967375, stance_ankle: 1.0483423083437973, swing_ankle: 0.9443575646996093, hip_adduction: 1.0287387104093444}
    pd_gains:
      upper_body: {kp: 36.88639979175131, kd: 1.1213446141602983}
      inter_leg: {kp: 28.049184699927896, kd: 0.23782182325568865}
      stance_knee: {kp: 39.62892622866331, kd: 1.3239610676704041}
      swing_knee: {kp: 2.763921188146641, kd: 0.10753625312576341}
      stance_ankle: {kp: 34.48905748790224, kd: 0.38013286591158374}
      swing_ankle: {kp: 6.810037876528311, kd: 0.4325264957257986}
      hip_adduction: {kp: 15.48956233312345, kd: 1.051687965841278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0634564236936712, phi_a_st: -0.181682838198647, dphi_b: -0.025605902590818443, dphi_k_st: 0.06385691688019665, dphi_k_sw: -0.013276871287581525, dphi_a_st: -0.005865111567149015, bias: -0.4758095571418542}
      inter_leg: {phi_t_st: -0.010968348124728904, phi_il: 0.047308429424274434, phi_k_st: 0.05992326312395189, phi_k_sw: -0.1217595498903297, phi_a_st: 0.0031195029398333393, dphi_il: -0.13188136255905317, bias: 0.5183963062554027}
      stance_knee: {phi_k_st: -0.008410865470070207, dphi_k_st: 0.06548538186576947, bias: 0.06293287653823545}
      swing_knee: {phi_k_sw: 0.08792625476803831, dphi_k_sw: 0.017631513106746523, bias: -0.1206662235680105}
      stance_ankle: {phi_b: -0.03571762762427244, phi_k_st: -0.007562273066435995, phi_a_st: 0.051790268321420536, phi_a_sw: 0.1098565150098127, dphi_t_st: -0.06166674091302937, dphi_il: -0.025072588685528602, dphi_k_st: 0.03604790099027769, dphi_a_st: 0.019736815847998593, dphi_a_sw: -0.0003638664137602249, bias: -0.559041243243281}
      swing_ankle: {phi_a_sw: 0.0010260441108677252, dphi_a_sw: -0.11288617128860966, bias: 0.07122024883764119}
      hip_adduction: {phi_a_st: 0.1431018383736287, dphi_a_st: -0.019284451251315837, phi_roll: 0.024997110078343474, phi_yaw: -0.12292767216323204, phi_add: 0.09610657954684876, dphi_roll: 0.10554885090933071, dphi_yaw: 0.07977961934831893, dphi_add: -0.07748302894735558, bias: 0.21395316954965035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9999913769043698, inter_leg: 1.0085772160684465, stance_knee: 0.9899557299911864, swing_knee: 0.856536833622609, stance_ankle: 1.0433883983957362, swing_ankle: 0.965370564449885, hip_adduction: 0.9772994480510472}
    pd_gains:
      upper_body: {kp: 36.88095894004302, kd: 1.0878541389620529}
      inter_leg: {kp: 28.044579110945694, kd: 0.23182714273978824}
      stance_knee: {kp: 39.64255918227151, kd: 1.2829310213096314}
      swing_knee: {kp: 2.7560243782615426, kd: 0.10037951748183094}
      stance_ankle: {kp: 34.46956279329174, kd: 0.44786355967048325}
      swing_ankle: {kp: 6.7930875608300125, kd: 0.44475069025073566}
      hip_adduction: {kp: 15.49583717733676, kd: 1.0495937223980898}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0274082721568434, phi_a_st: -0.19559166861864566, dphi_b: -0.05560337277358888, dphi_k_st: 0.07988866241905035, dphi_k_sw: -0.039354013206426855, dphi_a_st: -0.00447982341061187, bias: -0.47948333517777053}
      inter_leg: {phi_t_st: -0.03485379327394966, phi_il: -0.032190693390047764, phi_k_st: 0.05429402431147474, phi_k_sw: -0.16261730898653684, phi_a_st: 0.015808603229636772, dphi_il: -0.17864141749204504, bias: 0.5068378422007442}
      stance_knee: {phi_k_st: -0.010041636365561409, dphi_k_st: 0.07257995660530739, bias: 0.08962921998616775}
      swing_knee: {phi_k_sw: 0.07945717279382264, dphi_k_sw: 0.014490379586600693, bias: -0.0995217707110679}
      stance_ankle: {phi_b: -0.013864716781763639, phi_k_st: -0.0075683739494357, phi_a_st: 0.07762238250247569, phi_a_sw: 0.11424221328754962, dphi_t_st: -0.07257447078503033, dphi_il: -0.03253647411194305, dphi_k_st: 0.01941452267262631, dphi_a_st: 0.005029531410195385, dphi_a_sw: 0.0008219568949548767, bias: -0.5295700355313395}
      swing_ankle: {phi_a_sw: -0.0002812210326652437, dphi_a_sw: -0.10502229477007284, bias: 0.06951058765673672}
      hip_adduction: {phi_a_st: 0.14452844620822813, dphi_a_st: 0.03656781295807389, phi_roll: -0.00709954789568813, phi_yaw: -0.11536950491027449, phi_add: 0.10812139217072084, dphi_roll: 0.147848823924526, dphi_yaw: 0.041589728418970136, dphi_add: -0.08476734122772259, bias: 0.21905654719731824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9210132751360093, inter_leg: 0.994738955431155, stance_knee: 1.043909186827255, swing_knee: 0.8883846168402773, stance_ankle: 1.0150040186455922, swing_ankle: 0.9743762023455639, hip_adduction: 0.9552771792379456}
    pd_gains:
      upper_body: {kp: 36.8613284861207, kd: 1.1223051428454744}
      inter_leg: {kp: 28.044408807177017, kd: 0.19759417224410677}
      stance_knee: {kp: 39.639411403286815, kd: 1.2676929311349376}
      swing_knee: {kp: 2.7630660557411395, kd: 0.09029698274843748}
      stance_ankle: {kp: 34.47739739541489, kd: 0.3724259850307216}
      swing_ankle: {kp: 6.782006642284417, kd: 0.46062339214520936}
      hip_adduction: {kp: 15.52305145026245, kd: 1.0421870726668694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034348945794389026, phi_a_st: -0.17183712114407382, dphi_b: -0.02984748403205563, dphi_k_st: 0.05484746485389448, dphi_k_sw: -0.02934230474111417, dphi_a_st: -0.0010359905633208998, bias: -0.4590404609996384}
      inter_leg: {phi_t_st: -0.034778453299742954, phi_il: 0.03812161017541534, phi_k_st: 0.059312096539185, phi_k_sw: -0.18628753631857045, phi_a_st: 0.060844810057602464, dphi_il: -0.19775164431915584, bias: 0.5362333213976315}
      stance_knee: {phi_k_st: -0.0061288478660706195, dphi_k_st: 0.09821977379153907, bias: 0.08368987132019906}
      swing_knee: {phi_k_sw: 0.0869287854420424, dphi_k_sw: 0.062454861580474724, bias: -0.1328379500082443}
      stance_ankle: {phi_b: -0.036116025767380225, phi_k_st: -0.005262161469086398, phi_a_st: 0.06974729444512671, phi_a_sw: 0.11055426774119259, dphi_t_st: -0.051844505553073184, dphi_il: -0.01313183999873959, dphi_k_st: 0.03556607806973159, dphi_a_st: -0.004160139735651606, dphi_a_sw: -0.0004994908683317542, bias: -0.5317145741507738}
      swing_ankle: {phi_a_sw: -0.04280828453183101, dphi_a_sw: -0.10672689935995813, bias: 0.05090386588198317}
      hip_adduction: {phi_a_st: 0.16225582348197312, dphi_a_st: 0.025381263750485116, phi_roll: -0.00700180112688616, phi_yaw: -0.10912532253321555, phi_add: 0.0834857925365243, dphi_roll: 0.13749206186134316, dphi_yaw: 0.055633027867878354, dphi_add: -0.07777582324569092, bias: 0.2273110446067375}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207644107471483, inter_leg: 0.9880517516016938, stance_knee: 1.047645864986782, swing_knee: 0.8816411598897439, stance_ankle: 1.0424072697532452, swing_ankle: 0.985759505604462, hip_adduction: 0.9545302045044289}
    pd_gains:
      upper_body: {kp: 36.871550829229285, kd: 1.0736087074496863}
      inter_leg: {kp: 28.05191866163473, kd: 0.19239183234233317}
      stance_knee: {kp: 39.63285925618686, kd: 1.2621569452801153}
      swing_knee: {kp: 2.7618237852914005, kd: 0.09123185230047604}
      stance_ankle: {kp: 34.46646121834187, kd: 0.3861698029178553}
      swing_ankle: {kp: 6.745758738111713, kd: 0.4606685362640572}
      hip_adduction: {kp: 15.522703166630214, kd: 1.045537378571206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03564056688739831, phi_a_st: -0.202860500405987, dphi_b: -0.03390231243718296, dphi_k_st: 0.07193115969138032, dphi_k_sw: -0.04771021224968226, dphi_a_st: -0.01707144333094105, bias: -0.4895188437568956}
      inter_leg: {phi_t_st: -0.01934349198583599, phi_il: 0.035717205873172314, phi_k_st: 0.07407435645317141, phi_k_sw: -0.11689926138811003, phi_a_st: 0.06810115159378388, dphi_il: -0.17143785305515227, bias: 0.5303265841213018}
      stance_knee: {phi_k_st: -0.0069241521758434815, dphi_k_st: 0.0938784172921971, bias: 0.07732679988938354}
      swing_knee: {phi_k_sw: 0.09370454331854895, dphi_k_sw: 0.027341027266214138, bias: -0.14286957292273367}
      stance_ankle: {phi_b: -0.033728287280591435, phi_k_st: -0.016835364511056678, phi_a_st: 0.0591657328137062, phi_a_sw: 0.10563925671288799, dphi_t_st: -0.06855289351538618, dphi_il: -0.05045375066488929, dphi_k_st: 0.011654342167806041, dphi_a_st: 0.022143548983534118, dphi_a_sw: 0.00804143343947819, bias: -0.5265436169825385}
      swing_ankle: {phi_a_sw: -0.07431379685225342, dphi_a_sw: -0.10207804409172296, bias: 0.054253113683884864}
      hip_adduction: {phi_a_st: 0.14792411349754525, dphi_a_st: -0.0021845081987950307, phi_roll: -0.0023433274190830123, phi_yaw: -0.11426846261537306, phi_add: 0.09236688401341395, dphi_roll: 0.14092916343982423, dphi_yaw: 0.05796119234112651, dphi_add: -0.09947940143041623, bias: 0.2165256988867055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231420128177358, inter_leg: 0.9910818258398774, stance_knee: 1.0015349269171685, swing_knee: 0.8908557667552549, stance_ankle: 1.0072673903129414, swing_ankle: 0.9603972911097818, hip_adduction: 0.9957054700451767}
    pd_gains:
      upper_body: {kp: 36.885946453566824, kd: 1.112874440460983}
      inter_leg: {kp: 28.037486547787463, kd: 0.20699414350172793}
      stance_knee: {kp: 39.626057150644925, kd: 1.299236975020871}
      swing_knee: {kp: 2.766805906594997, kd: 0.1039242954318358}
      stance_ankle: {kp: 34.47554018832722, kd: 0.3779403419331149}
      swing_ankle: {kp: 6.800349720678684, kd: 0.4477321485293777}
      hip_adduction: {kp: 15.53407153718193, kd: 1.0390477318487683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03794362800049108, phi_a_st: -0.18116031891693135, dphi_b: -0.03614956995025327, dphi_k_st: 0.06941750706848167, dphi_k_sw: -0.033883999800282394, dphi_a_st: 0.003640976909366587, bias: -0.46306903351808976}
      inter_leg: {phi_t_st: -0.03938049236762417, phi_il: -0.026950515032165778, phi_k_st: 0.0653116839500383, phi_k_sw: -0.17872510265192176, phi_a_st: 0.03033478066777077, dphi_il: -0.20074305274140944, bias: 0.533557359116974}
      stance_knee: {phi_k_st: -0.011644036682223614, dphi_k_st: 0.09658967738351362, bias: 0.07455462130695222}
      swing_knee: {phi_k_sw: 0.06952194188989085, dphi_k_sw: 0.02743134350314446, bias: -0.13790660236998925}
      stance_ankle: {phi_b: -0.03712604502849145, phi_k_st: 0.004515336929487151, phi_a_st: 0.05532032186155754, phi_a_sw: 0.113140471213882, dphi_t_st: -0.03726695702175614, dphi_il: -0.02899101591472149, dphi_k_st: 0.02271988806599085, dphi_a_st: 0.026065261701157125, dphi_a_sw: 0.003477572275315343, bias: -0.5380338017917699}
      swing_ankle: {phi_a_sw: 0.010480095898277699, dphi_a_sw: -0.10215889512436749, bias: 0.054108586743567555}
      hip_adduction: {phi_a_st: 0.14875026349464257, dphi_a_st: 0.015729415369666246, phi_roll: -0.017868283664523574, phi_yaw: -0.10776541924438417, phi_add: 0.08531207733538133, dphi_roll: 0.15238298510103984, dphi_yaw: 0.04141331618639228, dphi_add: -0.0822575039534953, bias: 0.22733298017526557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9056934039316581, inter_leg: 0.9911375874285314, stance_knee: 1.0047322104579974, swing_knee: 0.8419744828467148, stance_ankle: 1.0181151013209746, swing_ankle: 0.9679880879433642, hip_adduction: 0.9414599471268128}
    pd_gains:
      upper_body: {kp: 36.87881570310987, kd: 1.115988806833189}
      inter_leg: {kp: 28.053496386337862, kd: 0.22864805530762888}
      stance_knee: {kp: 39.648764248813194, kd: 1.324714088757983}
      swing_knee: {kp: 2.7602294875092777, kd: 0.09297373944706762}
      stance_ankle: {kp: 34.48762830002236, kd: 0.4535541847751402}
      swing_ankle: {kp: 6.788136043342601, kd: 0.45037930441328355}
      hip_adduction: {kp: 15.505669671867137, kd: 1.0520993379875467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05195398284200966, phi_a_st: -0.17436107830207576, dphi_b: -0.028902960442388822, dphi_k_st: 0.032583626517891276, dphi_k_sw: -0.028253387233393937, dphi_a_st: 0.008629887019076528, bias: -0.4869619300661187}
      inter_leg: {phi_t_st: -0.03582717298097351, phi_il: -0.0034507869385799732, phi_k_st: 0.04856489214063613, phi_k_sw: -0.19114337361516948, phi_a_st: 0.02332483812075254, dphi_il: -0.17549572023823662, bias: 0.5166407857225823}
      stance_knee: {phi_k_st: -0.008536444478705562, dphi_k_st: 0.10578851278140085, bias: 0.0742650799760752}
      swing_knee: {phi_k_sw: 0.07223031794762703, dphi_k_sw: 0.012150693704160848, bias: -0.1317033700061952}
      stance_ankle: {phi_b: -0.0490422666703245, phi_k_st: 0.0134410831641345, phi_a_st: 0.03206620636627395, phi_a_sw: 0.10142998407407723, dphi_t_st: -0.06909928386473979, dphi_il: -0.03147151255344901, dphi_k_st: 0.0007807679683933082, dphi_a_st: 0.004573723194954657, dphi_a_sw: 0.011568517670907368, bias: -0.5861069734163206}
      swing_ankle: {phi_a_sw: 0.003031894977363079, dphi_a_sw: -0.10325167453920701, bias: 0.06175552886758436}
      hip_adduction: {phi_a_st: 0.13481507512898738, dphi_a_st: -0.021318372914116937, phi_roll: -0.008325577222522456, phi_yaw: -0.09723307286663897, phi_add: 0.0980061385956576, dphi_roll: 0.09391427139577316, dphi_yaw: 0.05575621686383142, dphi_add: -0.07750777716377709, bias: 0.2067224553778659}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9160691589613722, inter_leg: 1.005239660130459, stance_knee: 0.9941299552165909, swing_knee: 0.8554445964259717, stance_ankle: 1.0248949574260175, swing_ankle: 0.9847380073379101, hip_adduction: 0.9839183513144617}
    pd_gains:
      upper_body: {kp: 36.86690347626568, kd: 1.0723415208758296}
      inter_leg: {kp: 28.0557543548641, kd: 0.19112236307561187}
      stance_knee: {kp: 39.62781214147445, kd: 1.264913492362515}
      swing_knee: {kp: 2.7841195240111785, kd: 0.08899383326671176}
      stance_ankle: {kp: 34.46361001926979, kd: 0.372041768260479}
      swing_ankle: {kp: 6.746812029134328, kd: 0.44780419026288354}
      hip_adduction: {kp: 15.50806486229563, kd: 1.0632657441095896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034100286158629985, phi_a_st: -0.20131626476712594, dphi_b: -0.03290935037569209, dphi_k_st: 0.07477989320516819, dphi_k_sw: -0.027905229395337, dphi_a_st: -0.006842526808238488, bias: -0.48106364601940604}
      inter_leg: {phi_t_st: -0.03119910226050419, phi_il: -0.03390836587777517, phi_k_st: 0.0524566751459857, phi_k_sw: -0.1492361548225776, phi_a_st: 0.06347817097221047, dphi_il: -0.16496369780494963, bias: 0.4968422741789311}
      stance_knee: {phi_k_st: -0.019436322650397388, dphi_k_st: 0.10593726108106413, bias: 0.0627475768520254}
      swing_knee: {phi_k_sw: 0.08081006394094177, dphi_k_sw: 0.021755562783796676, bias: -0.11774922925227174}
      stance_ankle: {phi_b: -0.05350029907198822, phi_k_st: 0.00042358372012685566, phi_a_st: 0.03638600217073139, phi_a_sw: 0.12692154297776104, dphi_t_st: -0.054381597153213994, dphi_il: -0.04481489334756266, dphi_k_st: -0.013083042278426063, dphi_a_st: 0.013639248729585165, dphi_a_sw: -0.003675645181071077, bias: -0.5397770303089946}
      swing_ankle: {phi_a_sw: -0.04257322470581125, dphi_a_sw: -0.10025891149816754, bias: 0.07059325712150598}
      hip_adduction: {phi_a_st: 0.15681740078714163, dphi_a_st: 0.015008251272030353, phi_roll: 0.0028467984969041526, phi_yaw: -0.09439905402685762, phi_add: 0.12357355362805232, dphi_roll: 0.15138447736285549, dphi_yaw: 0.05385876678538281, dphi_add: -0.09974153419485017, bias: 0.23794594888478945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9109523443311592, inter_leg: 0.9896158664958001, stance_knee: 1.0282254358646545, swing_knee: 0.88809719266652, stance_ankle: 1.0127733395652323, swing_ankle: 0.9644044064002685, hip_adduction: 1.027147720621675}
    pd_gains:
      upper_body: {kp: 36.860065100372104, kd: 1.1194842108914576}
      inter_leg: {kp: 28.052777143089045, kd: 0.212613180867744}
      stance_knee: {kp: 39.63454266317698, kd: 1.2639648484600237}
      swing_knee: {kp: 2.763414505834169, kd: 0.11915230533055016}
      stance_ankle: {kp: 34.46721518284662, kd: 0.37343963165625804}
      swing_ankle: {kp: 6.791261731299592, kd: 0.4699147094942691}
      hip_adduction: {kp: 15.526125240162695, kd: 1.0523939841802747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03638767335129335, phi_a_st: -0.1834594954187464, dphi_b: -0.03742296436505423, dphi_k_st: 0.0585721290376526, dphi_k_sw: -0.0055866344370209195, dphi_a_st: -0.01569516541228795, bias: -0.45507744776611553}
      inter_leg: {phi_t_st: -0.03923001854988493, phi_il: 0.04560402478114035, phi_k_st: 0.06507181532705793, phi_k_sw: -0.1122020207047921, phi_a_st: 0.06487117562817074, dphi_il: -0.192991559339012, bias: 0.5107134863687366}
      stance_knee: {phi_k_st: -0.015186253886607316, dphi_k_st: 0.09786535733510948, bias: 0.06524400529739557}
      swing_knee: {phi_k_sw: 0.08970612303183487, dphi_k_sw: 0.05706086099840748, bias: -0.1069681273032164}
      stance_ankle: {phi_b: -0.030217912216246638, phi_k_st: -0.015629942823988347, phi_a_st: 0.04560719790772706, phi_a_sw: 0.11581352676823871, dphi_t_st: -0.06812701627067146, dphi_il: -0.0042511285648960655, dphi_k_st: -0.0021215610048059552, dphi_a_st: 0.014825468305567668, dphi_a_sw: 0.006640794175318598, bias: -0.538134128313984}
      swing_ankle: {phi_a_sw: -0.05471125025517439, dphi_a_sw: -0.11170505032533963, bias: 0.06108163959902126}
      hip_adduction: {phi_a_st: 0.15884002146016185, dphi_a_st: 0.007645353025443889, phi_roll: -0.005767063468981443, phi_yaw: -0.1255543131743513, phi_add: 0.09123380158622804, dphi_roll: 0.12221696510489478, dphi_yaw: 0.04962453131472949, dphi_add: -0.07735277378134207, bias: 0.23006932566930047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0042876005817036, inter_leg: 1.0137858182080766, stance_knee: 0.9868644566337573, swing_knee: 0.8374666691710079, stance_ankle: 1.0148130107846842, swing_ankle: 0.9646722885722665, hip_adduction: 0.9475786949943956}
    pd_gains:
      upper_body: {kp: 36.87140819016542, kd: 1.0948872730048829}
      inter_leg: {kp: 28.056772302343674, kd: 0.18913108473878165}
      stance_knee: {kp: 39.653551424448445, kd: 1.2798321518975726}
      swing_knee: {kp: 2.760552000708458, kd: 0.09759409788132965}
      stance_ankle: {kp: 34.477917915120244, kd: 0.37930132671468486}
      swing_ankle: {kp: 6.795304029577826, kd: 0.44677583600369963}
      hip_adduction: {kp: 15.552200853104376, kd: 1.044993874457261}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050675337452192756, phi_a_st: -0.18635409271895143, dphi_b: -0.03357506520601556, dphi_k_st: 0.06897030367362539, dphi_k_sw: -0.03005122842456117, dphi_a_st: -0.022060384505255735, bias: -0.4698707676160278}
      inter_leg: {phi_t_st: -0.02741571176092572, phi_il: 0.040474541480432974, phi_k_st: 0.06090049119863124, phi_k_sw: -0.18207317790030556, phi_a_st: 0.03657174118894459, dphi_il: -0.17949501426120515, bias: 0.5336899646656904}
      stance_knee: {phi_k_st: -0.012240104647582174, dphi_k_st: 0.07040101852173963, bias: 0.08266554945980864}
      swing_knee: {phi_k_sw: 0.10314516196712005, dphi_k_sw: 0.015055544301879886, bias: -0.13380431754848238}
      stance_ankle: {phi_b: -0.01839351238566117, phi_k_st: 0.023867457130541732, phi_a_st: 0.038784365861763336, phi_a_sw: 0.1149047989358065, dphi_t_st: -0.07153085061926007, dphi_il: -0.03129194080527104, dphi_k_st: 0.027010164095329605, dphi_a_st: 0.0047770633706094795, dphi_a_sw: 0.012037283204236351, bias: -0.5676136788591691}
      swing_ankle: {phi_a_sw: -0.05404425513379124, dphi_a_sw: -0.06117155330665241, bias: 0.06941619718617141}
      hip_adduction: {phi_a_st: 0.15556011994401006, dphi_a_st: 0.003829916548773336, phi_roll: 0.041161883262106645, phi_yaw: -0.1005286562319395, phi_add: 0.08854910186232912, dphi_roll: 0.1011035936554668, dphi_yaw: 0.053353009275900774, dphi_add: -0.07150574409964605, bias: 0.20710744409346712}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9176947074255221, inter_leg: 1.0097543099565052, stance_knee: 0.9991866432234879, swing_knee: 0.8363555171236452, stance_ankle: 1.0355921241692112, swing_ankle: 0.9888422617907194, hip_adduction: 0.9681967884351347}
    pd_gains:
      upper_body: {kp: 36.87952594074238, kd: 1.0751693698227827}
      inter_leg: {kp: 28.054330196235718, kd: 0.2192174454381182}
      stance_knee: {kp: 39.640059474383094, kd: 1.324539684955542}
      swing_knee: {kp: 2.771801678256702, kd: 0.08850820050541813}
      stance_ankle: {kp: 34.50372184676856, kd: 0.3918569587346778}
      swing_ankle: {kp: 6.80301603957994, kd: 0.43731376150338996}
      hip_adduction: {kp: 15.512421909793293, kd: 1.0521820569723501}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0315662561014927, phi_a_st: -0.20288235618606998, dphi_b: -0.04792830002366356, dphi_k_st: 0.045457299872920465, dphi_k_sw: -0.03329049371070143, dphi_a_st: -0.005938218474616501, bias: -0.4727028821254172}
      inter_leg: {phi_t_st: -0.041368795367253124, phi_il: 0.010593546572825196, phi_k_st: 0.06281585222927916, phi_k_sw: -0.1372762976907891, phi_a_st: 0.06319320023233091, dphi_il: -0.17199561241028433, bias: 0.5368005456099757}
      stance_knee: {phi_k_st: -0.014214975912487594, dphi_k_st: 0.06583347213463674, bias: 0.08456059534519154}
      swing_knee: {phi_k_sw: 0.09080549133074331, dphi_k_sw: 0.06199485654209041, bias: -0.12277554027665877}
      stance_ankle: {phi_b: -0.054043295636158575, phi_k_st: 0.02565829621957471, phi_a_st: 0.03912924190555309, phi_a_sw: 0.11464278764442261, dphi_t_st: -0.08440373960058051, dphi_il: -0.030628757010207196, dphi_k_st: 0.032956249895324204, dphi_a_st: -0.0007359879338312391, dphi_a_sw: -0.004834653935269965, bias: -0.5377863378119422}
      swing_ankle: {phi_a_sw: -0.06478667723563411, dphi_a_sw: -0.1011140405546486, bias: 0.05738574222861526}
      hip_adduction: {phi_a_st: 0.1354423123425596, dphi_a_st: -0.022623690199414726, phi_roll: 0.0018898033592793617, phi_yaw: -0.11336776673419495, phi_add: 0.08383248527329991, dphi_roll: 0.07605887504559086, dphi_yaw: 0.051873132512101655, dphi_add: -0.10602774220083165, bias: 0.21882526025639468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290947056220303, inter_leg: 1.0053538072821526, stance_knee: 1.0288950110099278, swing_knee: 0.8333833249133684, stance_ankle: 1.0390639643680186, swing_ankle: 1.003061342806901, hip_adduction: 0.974413546525245}
    pd_gains:
      upper_body: {kp: 36.85595379521933, kd: 1.133160069440841}
      inter_leg: {kp: 28.03635052051914, kd: 0.21814974827200445}
      stance_knee: {kp: 39.639825620308784, kd: 1.3295545082765583}
      swing_knee: {kp: 2.7719246534529356, kd: 0.10618229717898632}
      stance_ankle: {kp: 34.5066686524622, kd: 0.37971622767875784}
      swing_ankle: {kp: 6.8068877813154405, kd: 0.43396807684457184}
      hip_adduction: {kp: 15.519281064459243, kd: 1.0597107314866918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047474911686129564, phi_a_st: -0.18101496603999678, dphi_b: -0.05425816259623123, dphi_k_st: 0.04927921697501965, dphi_k_sw: -0.004886433551472958, dphi_a_st: -0.009953283249485367, bias: -0.46942568326232603}
      inter_leg: {phi_t_st: -0.040614560672956275, phi_il: 0.01248890747482383, phi_k_st: 0.06708529838738668, phi_k_sw: -0.13329350444161164, phi_a_st: 0.004388827212206405, dphi_il: -0.18848584290076054, bias: 0.4932973360472357}
      stance_knee: {phi_k_st: -0.007976814903716645, dphi_k_st: 0.10985934718947243, bias: 0.09078581899900887}
      swing_knee: {phi_k_sw: 0.0897972725363537, dphi_k_sw: 0.06587928361798201, bias: -0.11796249114681039}
      stance_ankle: {phi_b: -0.05548286405958207, phi_k_st: 0.02856687676607063, phi_a_st: 0.04186457814807222, phi_a_sw: 0.1069640370753002, dphi_t_st: -0.08917284803907516, dphi_il: -0.03080238122227316, dphi_k_st: 0.03319824701820773, dphi_a_st: 0.023799444104690603, dphi_a_sw: 0.00105354901668254, bias: -0.5753504014576516}
      swing_ankle: {phi_a_sw: -0.06376589947649075, dphi_a_sw: -0.09255733200942032, bias: 0.05207017058612191}
      hip_adduction: {phi_a_st: 0.13623897219203604, dphi_a_st: -0.022815757940197957, phi_roll: -0.0012761707003547933, phi_yaw: -0.10549684507977865, phi_add: 0.0835331720874799, dphi_roll: 0.07079450490452238, dphi_yaw: 0.04930751373028144, dphi_add: -0.053587853461930755, bias: 0.2242901567788083}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0016914887413977, inter_leg: 0.9980480880476577, stance_knee: 1.007578663784461, swing_knee: 0.8369892522583972, stance_ankle: 1.0229940774889152, swing_ankle: 1.001390952564725, hip_adduction: 0.9546946680802079}
    pd_gains:
      upper_body: {kp: 36.8706726434425, kd: 1.0733819927151713}
      inter_leg: {kp: 28.052921139178626, kd: 0.18892023108482042}
      stance_knee: {kp: 39.628812192589855, kd: 1.2567383921309807}
      swing_knee: {kp: 2.7597229042295157, kd: 0.09899467172451319}
      stance_ankle: {kp: 34.48110546553168, kd: 0.3876082265274286}
      swing_ankle: {kp: 6.795347327820886, kd: 0.42271930131215674}
      hip_adduction: {kp: 15.529436315431331, kd: 1.022218914242786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04361754933351386, phi_a_st: -0.17185371307693548, dphi_b: -0.02780346261607034, dphi_k_st: 0.05774624518085482, dphi_k_sw: -0.02801062844935449, dphi_a_st: -0.002472210935414948, bias: -0.4787246045461576}
      inter_leg: {phi_t_st: -0.044752113491027444, phi_il: -0.026764019716813078, phi_k_st: 0.03898915625178946, phi_k_sw: -0.19025696622522661, phi_a_st: 0.06414454900564563, dphi_il: -0.1953136228880644, bias: 0.5335996335523616}
      stance_knee: {phi_k_st: -0.017142577306284566, dphi_k_st: 0.09483834508923583, bias: 0.08019923840486559}
      swing_knee: {phi_k_sw: 0.08984002642406994, dphi_k_sw: 0.010584761503254223, bias: -0.10611776123301958}
      stance_ankle: {phi_b: -0.0346693345475311, phi_k_st: 0.01991621622275311, phi_a_st: 0.04852697381896661, phi_a_sw: 0.13166192520336129, dphi_t_st: -0.05355304607090525, dphi_il: -0.026799948676542087, dphi_k_st: 0.024710089846931623, dphi_a_st: 0.02523178520554896, dphi_a_sw: -0.010336604250620947, bias: -0.5290359166842917}
      swing_ankle: {phi_a_sw: -0.051472645001079294, dphi_a_sw: -0.03641177649963245, bias: 0.05763341895442032}
      hip_adduction: {phi_a_st: 0.15221608319600097, dphi_a_st: 0.02300268916515116, phi_roll: -0.008848695335484057, phi_yaw: -0.11138202037856569, phi_add: 0.08192868425159204, dphi_roll: 0.1520779277247867, dphi_yaw: 0.046913629487572966, dphi_add: -0.08245996980862064, bias: 0.21087404321612474}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0017752951939338, inter_leg: 0.9941186234286014, stance_knee: 1.0088789215857987, swing_knee: 0.834293700400254, stance_ankle: 1.0413182635998677, swing_ankle: 0.9976504399598732, hip_adduction: 0.97478494029488}
    pd_gains:
      upper_body: {kp: 36.8678838214637, kd: 1.0794956977137597}
      inter_leg: {kp: 28.05437963674337, kd: 0.22169802946222034}
      stance_knee: {kp: 39.63289778307184, kd: 1.2624473427910712}
      swing_knee: {kp: 2.778179417140144, kd: 0.09950463660629864}
      stance_ankle: {kp: 34.47479009011512, kd: 0.4470220290698089}
      swing_ankle: {kp: 6.79916920956325, kd: 0.4484508217699007}
      hip_adduction: {kp: 15.528047347507439, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025576628207570708, phi_a_st: -0.1800767191475437, dphi_b: -0.03237766405367959, dphi_k_st: 0.048959596699781546, dphi_k_sw: -0.027219107920838155, dphi_a_st: -0.0011617013518263513, bias: -0.48734351970310685}
      inter_leg: {phi_t_st: -0.03607907764017667, phi_il: 0.008082261021116905, phi_k_st: 0.05725190994434423, phi_k_sw: -0.17493765373327932, phi_a_st: 0.009893960720806933, dphi_il: -0.1979304059883059, bias: 0.5508659734760711}
      stance_knee: {phi_k_st: -0.006261763945978885, dphi_k_st: 0.09104219834367408, bias: 0.06642121662120348}
      swing_knee: {phi_k_sw: 0.09932232555661279, dphi_k_sw: 0.015258328172814563, bias: -0.1476484798279547}
      stance_ankle: {phi_b: -0.05095115077175695, phi_k_st: 0.02138461417514362, phi_a_st: 0.06592930531621717, phi_a_sw: 0.11997565109758127, dphi_t_st: -0.04357210506631887, dphi_il: -0.03159677072557915, dphi_k_st: 0.03331402683910593, dphi_a_st: 0.021544049609390877, dphi_a_sw: 0.004884282298106243, bias: -0.573775289689232}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.0466973929793238, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.16168927241648842, dphi_a_st: 0.03581087621906307, phi_roll: -0.005727594376735894, phi_yaw: -0.11567673302564463, phi_add: 0.08281866653276856, dphi_roll: 0.15377413707814416, dphi_yaw: 0.05073987803797038, dphi_add: -0.08283699655930173, bias: 0.20398777849341357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207783994088299, inter_leg: 0.9865046656003572, stance_knee: 0.9902540589083267, swing_knee: 0.8383164420522029, stance_ankle: 1.0107729320681706, swing_ankle: 0.9626054896433848, hip_adduction: 0.97015777289543}
    pd_gains:
      upper_body: {kp: 36.86890864548506, kd: 1.1371336170721098}
      inter_leg: {kp: 28.05290146352542, kd: 0.22919271112457773}
      stance_knee: {kp: 39.61110772199691, kd: 1.3196025342789368}
      swing_knee: {kp: 2.7825056452963, kd: 0.09036713135684371}
      stance_ankle: {kp: 34.47393480184904, kd: 0.370408817443205}
      swing_ankle: {kp: 6.796265630504686, kd: 0.4571873649624651}
      hip_adduction: {kp: 15.536709166941963, kd: 1.0596737906195293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045636544318169166, phi_a_st: -0.19582987338240399, dphi_b: -0.035096245734550974, dphi_k_st: 0.05147525031930657, dphi_k_sw: -0.0257659707973692, dphi_a_st: -0.020124032364994916, bias: -0.46251557628211365}
      inter_leg: {phi_t_st: -0.042011515119159, phi_il: 0.008446914633644057, phi_k_st: 0.04776172107121447, phi_k_sw: -0.1646699007591321, phi_a_st: -0.003106478619213527, dphi_il: -0.15028671776995253, bias: 0.5212065753023613}
      stance_knee: {phi_k_st: -0.023274244400256695, dphi_k_st: 0.09773327070138627, bias: 0.07006201138764319}
      swing_knee: {phi_k_sw: 0.06873725470654603, dphi_k_sw: 0.015367921973630036, bias: -0.1421708574480094}
      stance_ankle: {phi_b: -0.04444359619963268, phi_k_st: -0.002483593457050696, phi_a_st: 0.06667850389788375, phi_a_sw: 0.10316130569355354, dphi_t_st: -0.04271880895535829, dphi_il: -0.025679927589940085, dphi_k_st: 0.03545962109520512, dphi_a_st: 0.0008164233987809416, dphi_a_sw: 0.010526001792884702, bias: -0.5431190932418662}
      swing_ankle: {phi_a_sw: -0.0035720661198961013, dphi_a_sw: -0.09924197335033214, bias: 0.060312445748116866}
      hip_adduction: {phi_a_st: 0.15934241179205977, dphi_a_st: -0.04075964809316829, phi_roll: 0.0054508323545092935, phi_yaw: -0.10988481093967181, phi_add: 0.10627709565939285, dphi_roll: 0.1363770167153945, dphi_yaw: 0.053260550592303633, dphi_add: -0.10174266075800435, bias: 0.23275792377292398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0000124827925745, inter_leg: 1.0054885134250675, stance_knee: 1.033887860882178, swing_knee: 0.8297567245848422, stance_ankle: 1.030715579837048, swing_ankle: 1.0046085068457282, hip_adduction: 0.9661736254202742}
    pd_gains:
      upper_body: {kp: 36.864922163592176, kd: 1.11743313432528}
      inter_leg: {kp: 28.02359500769591, kd: 0.2147745690865506}
      stance_knee: {kp: 39.62415891643193, kd: 1.3200251343558995}
      swing_knee: {kp: 2.7664691904886816, kd: 0.09155658958707931}
      stance_ankle: {kp: 34.49098897513116, kd: 0.40732098524344407}
      swing_ankle: {kp: 6.7876788669588874, kd: 0.43290142934707726}
      hip_adduction: {kp: 15.519915183085457, kd: 1.0604158160128774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03632636951166186, phi_a_st: -0.17610042399656353, dphi_b: -0.04629214330599527, dphi_k_st: 0.05404091484233801, dphi_k_sw: 0.0033470265271221193, dphi_a_st: -0.007824896397277736, bias: -0.47626956645856205}
      inter_leg: {phi_t_st: -0.02905755536543546, phi_il: 0.040439672797975786, phi_k_st: 0.06275497286557356, phi_k_sw: -0.13529343852965184, phi_a_st: 0.0702350997885161, dphi_il: -0.17788522942842405, bias: 0.49779687785510673}
      stance_knee: {phi_k_st: -0.008427130470462969, dphi_k_st: 0.10831694839793853, bias: 0.07209472104731257}
      swing_knee: {phi_k_sw: 0.0804380131936501, dphi_k_sw: 0.05246375682204689, bias: -0.12483647746235886}
      stance_ankle: {phi_b: -0.02605231927406934, phi_k_st: 0.005870266521348851, phi_a_st: 0.03099715453265736, phi_a_sw: 0.10514632061912443, dphi_t_st: -0.1000819758443913, dphi_il: -0.02550682927677484, dphi_k_st: 0.031009610786368873, dphi_a_st: 0.02073240738441618, dphi_a_sw: 0.0004610768696519203, bias: -0.5767150214433832}
      swing_ankle: {phi_a_sw: -0.037743370420961805, dphi_a_sw: -0.04422150424942897, bias: 0.06415558636935217}
      hip_adduction: {phi_a_st: 0.14397693196036987, dphi_a_st: -0.019725520601657005, phi_roll: 0.019435752302928273, phi_yaw: -0.11423361162688661, phi_add: 0.12599293396824227, dphi_roll: 0.1641980514441326, dphi_yaw: 0.04557466838118872, dphi_add: -0.06648428848915867, bias: 0.22449743171956374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.005924480554691, inter_leg: 0.9822744180386178, stance_knee: 1.0316048382123728, swing_knee: 0.8448562721815702, stance_ankle: 1.0412363627253745, swing_ankle: 0.9963747514769701, hip_adduction: 0.9536904187397547}
    pd_gains:
      upper_body: {kp: 36.879732437416294, kd: 1.1127799978272404}
      inter_leg: {kp: 28.043814758320462, kd: 0.22502472480075844}
      stance_knee: {kp: 39.670615798964405, kd: 1.2907686258161053}
      swing_knee: {kp: 2.787871807722144, kd: 0.09194116832977622}
      stance_ankle: {kp: 34.4624757058046, kd: 0.442848325184493}
      swing_ankle: {kp: 6.788848885568466, kd: 0.46948316275897617}
      hip_adduction: {kp: 15.514494119337934, kd: 1.054615273045602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035066976733362426, phi_a_st: -0.19059328619972074, dphi_b: -0.030406363081350803, dphi_k_st: 0.04479301676743905, dphi_k_sw: -0.02941488136049145, dphi_a_st: -0.016465082866911143, bias: -0.49088884424967255}
      inter_leg: {phi_t_st: -0.032557534828029075, phi_il: 0.0021430615736457454, phi_k_st: 0.04229106858742838, phi_k_sw: -0.12989688084461803, phi_a_st: 0.009844634059877998, dphi_il: -0.18272840154924097, bias: 0.5056934285039802}
      stance_knee: {phi_k_st: -0.011599645335803231, dphi_k_st: 0.07941413577068693, bias: 0.06494522819188032}
      swing_knee: {phi_k_sw: 0.08656852347692785, dphi_k_sw: 0.05452647444109638, bias: -0.14001996606779496}
      stance_ankle: {phi_b: -0.03187517936049937, phi_k_st: -0.0024155293785117207, phi_a_st: 0.06964587188179282, phi_a_sw: 0.11403612339587138, dphi_t_st: -0.07680130432181685, dphi_il: -0.03359321392180432, dphi_k_st: -0.018160481251281647, dphi_a_st: 0.03569420288039163, dphi_a_sw: 0.008936241632243953, bias: -0.5376603742993539}
      swing_ankle: {phi_a_sw: 0.0036555163265728804, dphi_a_sw: -0.1079793690666597, bias: 0.05696497995538247}
      hip_adduction: {phi_a_st: 0.13573803607027227, dphi_a_st: 0.03144549364913804, phi_roll: -0.009250153847888746, phi_yaw: -0.12330260300237364, phi_add: 0.09530442239181729, dphi_roll: 0.14526519108920855, dphi_yaw: 0.04162531206931841, dphi_add: -0.07434413872708201, bias: 0.23282951377693356}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0106438524964962, inter_leg: 0.9840028177384349, stance_knee: 1.0394110797214111, swing_knee: 0.8252403895411823, stance_ankle: 1.0292355803616013, swing_ankle: 0.9945867241252717, hip_adduction: 1.0063516959279202}
    pd_gains:
      upper_body: {kp: 36.87321254737331, kd: 1.1179440425934872}
      inter_leg: {kp: 28.061595846979422, kd: 0.18066669788414974}
      stance_knee: {kp: 39.63289778307184, kd: 1.272409245979157}
      swing_knee: {kp: 2.760966290296998, kd: 0.09649271951770537}
      stance_ankle: {kp: 34.46564585900491, kd: 0.45437736939142226}
      swing_ankle: {kp: 6.791226780364374, kd: 0.4375813572537053}
      hip_adduction: {kp: 15.536067343066113, kd: 1.0372732063222563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035617175087141614, phi_a_st: -0.1800767191475437, dphi_b: -0.03237766405367959, dphi_k_st: 0.048252155179205856, dphi_k_sw: -0.02375354787677312, dphi_a_st: -0.0021181511221661222, bias: -0.4782905305084668}
      inter_leg: {phi_t_st: -0.03536921415613362, phi_il: 0.03676326716992756, phi_k_st: 0.06810685607908208, phi_k_sw: -0.1973584185794625, phi_a_st: 0.06766346838148905, dphi_il: -0.17564588254838034, bias: 0.5410194424583428}
      stance_knee: {phi_k_st: -5.5008796863534684e-05, dphi_k_st: 0.06457098759568013, bias: 0.07739844512697641}
      swing_knee: {phi_k_sw: 0.0808095847475831, dphi_k_sw: 0.05878115897227736, bias: -0.13161335402239102}
      stance_ankle: {phi_b: -0.039892534194586785, phi_k_st: -0.007266827070533196, phi_a_st: 0.052555107412271776, phi_a_sw: 0.12487630342827184, dphi_t_st: -0.03830271670235781, dphi_il: -0.009518806701057377, dphi_k_st: 0.024073872382873524, dphi_a_st: -0.0016355139449268363, dphi_a_sw: -0.012199189872075017, bias: -0.5354539290033337}
      swing_ankle: {phi_a_sw: 0.019820737229727707, dphi_a_sw: -0.10730198398923724, bias: 0.05920158125830733}
      hip_adduction: {phi_a_st: 0.16175531110889405, dphi_a_st: -0.00021559759178070396, phi_roll: 0.023582762289850595, phi_yaw: -0.1033836350853611, phi_add: 0.07635100879878172, dphi_roll: 0.14049545819118928, dphi_yaw: 0.05225849928737479, dphi_add: -0.06724035594436019, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9156452568045675, inter_leg: 0.9875217432471608, stance_knee: 1.020363620014338, swing_knee: 0.8358024674070621, stance_ankle: 1.041877315550705, swing_ankle: 0.9512902135883313, hip_adduction: 0.9864030207713995}
    pd_gains:
      upper_body: {kp: 36.86687613854147, kd: 1.0917999624532297}
      inter_leg: {kp: 28.01684794585698, kd: 0.21384172066133872}
      stance_knee: {kp: 39.618800537674, kd: 1.2672930827982496}
      swing_knee: {kp: 2.7805833076146507, kd: 0.09326942800181054}
      stance_ankle: {kp: 34.484842661711966, kd: 0.40622981528945157}
      swing_ankle: {kp: 6.79916909195807, kd: 0.45127506027276015}
      hip_adduction: {kp: 15.538309504011021, kd: 1.054280342310592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.021745121676732766, phi_a_st: -0.18549058044496922, dphi_b: -0.02507612709811073, dphi_k_st: 0.045862769509585385, dphi_k_sw: -0.03529336599772816, dphi_a_st: -0.016706287054001453, bias: -0.46484654474927756}
      inter_leg: {phi_t_st: -0.04323711910352717, phi_il: 0.004699294243950127, phi_k_st: 0.051737268307674625, phi_k_sw: -0.12146517222784242, phi_a_st: 0.005148733746091402, dphi_il: -0.18523097568997876, bias: 0.5549900603475878}
      stance_knee: {phi_k_st: -0.006219882104811637, dphi_k_st: 0.06617930513956798, bias: 0.05617189102048419}
      swing_knee: {phi_k_sw: 0.0667288343364482, dphi_k_sw: 0.020665309365989492, bias: -0.15098619187652146}
      stance_ankle: {phi_b: -0.04950230190245635, phi_k_st: -0.0046809922474210924, phi_a_st: 0.038380937801179515, phi_a_sw: 0.14688405867149376, dphi_t_st: -0.04188936345872195, dphi_il: -0.031127550985078106, dphi_k_st: 0.0303314285314803, dphi_a_st: 0.02942837852731568, dphi_a_sw: 0.005770914323926528, bias: -0.5614907017858516}
      swing_ankle: {phi_a_sw: -0.06871937363360664, dphi_a_sw: -0.10458588491140355, bias: 0.06025880554672974}
      hip_adduction: {phi_a_st: 0.1592906928134221, dphi_a_st: 0.02351103734933955, phi_roll: 0.009525779405208597, phi_yaw: -0.10977851160775094, phi_add: 0.09017398589415278, dphi_roll: 0.08167526053328449, dphi_yaw: 0.061501608531258876, dphi_add: -0.07219989870119323, bias: 0.233721507001488}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353347379001018, inter_leg: 0.989630377379354, stance_knee: 0.9931341224039655, swing_knee: 0.8520645082038109, stance_ankle: 1.0050532456595875, swing_ankle: 0.9914692899149748, hip_adduction: 0.95682694096906}
    pd_gains:
      upper_body: {kp: 36.88671651215547, kd: 1.0913595345667224}
      inter_leg: {kp: 28.04765270915567, kd: 0.23152361789021958}
      stance_knee: {kp: 39.64658467355807, kd: 1.314740590568405}
      swing_knee: {kp: 2.7588971752846154, kd: 0.1177869530658685}
      stance_ankle: {kp: 34.44913986256304, kd: 0.3912491153586393}
      swing_ankle: {kp: 6.798885838744566, kd: 0.46894377665907444}
      hip_adduction: {kp: 15.536060774979235, kd: 1.0625085133159764}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05738084980093919, phi_a_st: -0.18124741944711042, dphi_b: -0.020182320537466145, dphi_k_st: 0.06842834969150052, dphi_k_sw: -0.024300274670920455, dphi_a_st: -0.0036127553312715974, bias: -0.4587671489561081}
      inter_leg: {phi_t_st: -0.044695624473987366, phi_il: 0.010610365805297966, phi_k_st: 0.05410124656112251, phi_k_sw: -0.17056476947757276, phi_a_st: 0.028128621666696694, dphi_il: -0.14262598993435247, bias: 0.5046230192727766}
      stance_knee: {phi_k_st: -0.0032000794960310233, dphi_k_st: 0.11587927838367122, bias: 0.05311615000673417}
      swing_knee: {phi_k_sw: 0.09599778717690481, dphi_k_sw: 0.026992616321064478, bias: -0.12516564952710246}
      stance_ankle: {phi_b: -0.04283258357387795, phi_k_st: 0.00615368715669432, phi_a_st: 0.015132548687247976, phi_a_sw: 0.10892867927822143, dphi_t_st: -0.06364853860477333, dphi_il: -0.0426840766074019, dphi_k_st: 0.0016505248115318096, dphi_a_st: 0.0027935217696318957, dphi_a_sw: -0.0026809885824403195, bias: -0.5647676179286296}
      swing_ankle: {phi_a_sw: -0.007190632431640952, dphi_a_sw: -0.10648829574681729, bias: 0.05045464492505013}
      hip_adduction: {phi_a_st: 0.14466773515782766, dphi_a_st: -0.10984036292400592, phi_roll: -0.013508714749073709, phi_yaw: -0.10757116711774245, phi_add: 0.08710799133167618, dphi_roll: 0.08764343216803697, dphi_yaw: 0.058439033843327035, dphi_add: -0.07369323280051761, bias: 0.21395200674837514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9152526286048277, inter_leg: 0.9789191970912184, stance_knee: 1.013163635438616, swing_knee: 0.898469947242853, stance_ankle: 1.0424097760909679, swing_ankle: 0.9569567601476309, hip_adduction: 1.0136426748807885}
    pd_gains:
      upper_body: {kp: 36.8925341130418, kd: 1.1116060400595833}
      inter_leg: {kp: 28.031405331473422, kd: 0.2228079269838073}
      stance_knee: {kp: 39.63753916618759, kd: 1.3002671324917956}
      swing_knee: {kp: 2.7649184745444066, kd: 0.10128219466011906}
      stance_ankle: {kp: 34.479075490318664, kd: 0.4496323797815804}
      swing_ankle: {kp: 6.808288130418519, kd: 0.44778424395661115}
      hip_adduction: {kp: 15.508436710219257, kd: 1.0405056040437926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03907509788314389, phi_a_st: -0.17471888970778174, dphi_b: -0.03034465894176266, dphi_k_st: 0.05907228337890726, dphi_k_sw: -0.04175556142423319, dphi_a_st: 0.001419291944374534, bias: -0.4750014845334013}
      inter_leg: {phi_t_st: -0.03912626061795817, phi_il: 0.010527359510490067, phi_k_st: 0.06325669940023639, phi_k_sw: -0.1796444623987582, phi_a_st: 0.015908019731733364, dphi_il: -0.20085553689127297, bias: 0.538228413108444}
      stance_knee: {phi_k_st: -0.019436927599399023, dphi_k_st: 0.0941027204976122, bias: 0.06863885051002035}
      swing_knee: {phi_k_sw: 0.08303729633072737, dphi_k_sw: 0.027490972161127992, bias: -0.15171320912865963}
      stance_ankle: {phi_b: -0.03946502303354171, phi_k_st: 0.004320897017554296, phi_a_st: 0.06215838570167935, phi_a_sw: 0.09688069809211437, dphi_t_st: -0.07085477650938657, dphi_il: -0.03121230772142831, dphi_k_st: -0.005621108831229443, dphi_a_st: 0.01839113637308574, dphi_a_sw: 0.00934756051820753, bias: -0.5331839730368739}
      swing_ankle: {phi_a_sw: 0.012636688923373798, dphi_a_sw: -0.08223832637729143, bias: 0.059066915740145505}
      hip_adduction: {phi_a_st: 0.13006498469948988, dphi_a_st: 0.01236909670850076, phi_roll: -0.011336608886650876, phi_yaw: -0.10107703010080475, phi_add: 0.09972074547172301, dphi_roll: 0.08871420771846818, dphi_yaw: 0.04927772451459092, dphi_add: -0.08255085056661902, bias: 0.23688051328902207}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115619770490366, inter_leg: 1.0009513369583463, stance_knee: 1.029648316963529, swing_knee: 0.8843947961119378, stance_ankle: 1.05147908295584, swing_ankle: 1.0037835750106434, hip_adduction: 0.9687202106051663}
    pd_gains:
      upper_body: {kp: 36.869559709739306, kd: 1.0769305923750432}
      inter_leg: {kp: 28.05011806591428, kd: 0.22469981098688252}
      stance_knee: {kp: 39.671887065645876, kd: 1.3160655931518601}
      swing_knee: {kp: 2.749232865961059, kd: 0.09250421647339502}
      stance_ankle: {kp: 34.46312755673119, kd: 0.38441491561807273}
      swing_ankle: {kp: 6.776561571047234, kd: 0.4391849592861016}
      hip_adduction: {kp: 15.4902008250232, kd: 1.056845301559442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.021982372565506503, phi_a_st: -0.20116246279451672, dphi_b: -0.030896578837895386, dphi_k_st: 0.07828985179401231, dphi_k_sw: -0.033201218555974576, dphi_a_st: -0.008382235297219879, bias: -0.4639249440065959}
      inter_leg: {phi_t_st: -0.055877723303513475, phi_il: 0.03435670358461165, phi_k_st: 0.061471260632994996, phi_k_sw: -0.11735123498630018, phi_a_st: 0.07053255707556161, dphi_il: -0.18872154675121075, bias: 0.48683394904105465}
      stance_knee: {phi_k_st: -0.004488487401747224, dphi_k_st: 0.08514508486764848, bias: 0.06572963024737433}
      swing_knee: {phi_k_sw: 0.10125943415573523, dphi_k_sw: 0.021563852611053074, bias: -0.14083299197157237}
      stance_ankle: {phi_b: -0.03002117192932612, phi_k_st: -0.0045286546579194455, phi_a_st: 0.06530786526877462, phi_a_sw: 0.10001892758387076, dphi_t_st: -0.04546740402272906, dphi_il: -0.035392774745868966, dphi_k_st: 0.009630901142588681, dphi_a_st: 0.02554775448251808, dphi_a_sw: -0.009312196640957188, bias: -0.5370457965138468}
      swing_ankle: {phi_a_sw: -0.0625713122242996, dphi_a_sw: -0.09050454904453592, bias: 0.05915108898012974}
      hip_adduction: {phi_a_st: 0.14300881588079403, dphi_a_st: -0.11861023469028809, phi_roll: -0.01100934898569559, phi_yaw: -0.11019489491464034, phi_add: 0.10313544512936376, dphi_roll: 0.14047725391777413, dphi_yaw: 0.06395841215330833, dphi_add: -0.10702503949420769, bias: 0.22971340583941513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0042560337506845, inter_leg: 0.9956114135072263, stance_knee: 1.0285398337365872, swing_knee: 0.8645586992534406, stance_ankle: 1.0210772451501653, swing_ankle: 0.9844553975817559, hip_adduction: 0.9535153075478142}
    pd_gains:
      upper_body: {kp: 36.87932370224552, kd: 1.084421646246035}
      inter_leg: {kp: 28.057631550425235, kd: 0.2282065804051504}
      stance_knee: {kp: 39.64766541935522, kd: 1.2670140090420268}
      swing_knee: {kp: 2.794565632475074, kd: 0.10031307111503011}
      stance_ankle: {kp: 34.47313318119971, kd: 0.39332610178556016}
      swing_ankle: {kp: 6.7799384165892045, kd: 0.432460805435137}
      hip_adduction: {kp: 15.529943548929513, kd: 1.0564481591624313}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02523515142925193, phi_a_st: -0.1995448301792336, dphi_b: -0.05185734963392546, dphi_k_st: 0.04556982486314491, dphi_k_sw: -0.035383419496130664, dphi_a_st: -0.011518498322574164, bias: -0.4644982938955198}
      inter_leg: {phi_t_st: -0.024462940896801396, phi_il: -0.034394517751439334, phi_k_st: 0.06457532209432158, phi_k_sw: -0.1245157722782212, phi_a_st: 0.012848911770557915, dphi_il: -0.1840089533734492, bias: 0.4944701226771652}
      stance_knee: {phi_k_st: -0.014572047210802984, dphi_k_st: 0.0987556478877247, bias: 0.06950881005377245}
      swing_knee: {phi_k_sw: 0.07217977188970987, dphi_k_sw: 0.002566440699835022, bias: -0.09552488004234835}
      stance_ankle: {phi_b: -0.04618986369249307, phi_k_st: -0.013522631967410537, phi_a_st: 0.06938093889917604, phi_a_sw: 0.11687370874120737, dphi_t_st: -0.09357950312879654, dphi_il: -0.045164441933523765, dphi_k_st: 0.030764074854136035, dphi_a_st: 0.020235829917650813, dphi_a_sw: 0.00439174261611514, bias: -0.533209474762203}
      swing_ankle: {phi_a_sw: 0.00034247332213393784, dphi_a_sw: -0.09163227340557169, bias: 0.05270644689830234}
      hip_adduction: {phi_a_st: 0.14991068582345865, dphi_a_st: -0.03974756206205037, phi_roll: -0.002475839580602752, phi_yaw: -0.1033851215393016, phi_add: 0.09736352223834631, dphi_roll: 0.07907084179947113, dphi_yaw: 0.05063278424478283, dphi_add: -0.08469455144033644, bias: 0.23794110993012343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281705592131204, inter_leg: 0.9784888032797583, stance_knee: 1.042470220571817, swing_knee: 0.887294883383772, stance_ankle: 1.007458071413301, swing_ankle: 0.9673014583767243, hip_adduction: 1.0143796424565537}
    pd_gains:
      upper_body: {kp: 36.84994365089291, kd: 1.117962283729055}
      inter_leg: {kp: 28.042351467718056, kd: 0.1975878437566234}
      stance_knee: {kp: 39.63011570697507, kd: 1.2674658771575273}
      swing_knee: {kp: 2.758458526273211, kd: 0.11141012833123191}
      stance_ankle: {kp: 34.46970048623701, kd: 0.378787800788645}
      swing_ankle: {kp: 6.782220246506823, kd: 0.42822688168718265}
      hip_adduction: {kp: 15.52189256348737, kd: 1.0393014713116862}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039374639202482964, phi_a_st: -0.182311904820279, dphi_b: -0.030233918260261106, dphi_k_st: 0.05735659498328491, dphi_k_sw: -0.008605026553560867, dphi_a_st: -0.0066728470416832514, bias: -0.47511577355765533}
      inter_leg: {phi_t_st: -0.04695605180778078, phi_il: 0.04559605763578048, phi_k_st: 0.052878101048276414, phi_k_sw: -0.20021486295594895, phi_a_st: 0.07347722766740995, dphi_il: -0.1975232136188018, bias: 0.5460999621592821}
      stance_knee: {phi_k_st: -0.0048645661402699075, dphi_k_st: 0.09742234942369969, bias: 0.07321153431102899}
      swing_knee: {phi_k_sw: 0.08703107961008162, dphi_k_sw: 0.05993658030543796, bias: -0.11983528635788122}
      stance_ankle: {phi_b: -0.04652873863560203, phi_k_st: 0.009775575253450486, phi_a_st: 0.0547739756190879, phi_a_sw: 0.09584002030380899, dphi_t_st: -0.0654551516255318, dphi_il: -0.021440651620665597, dphi_k_st: 0.03266090625384355, dphi_a_st: 0.020503131473564397, dphi_a_sw: 0.0015167555107709052, bias: -0.5522760468256394}
      swing_ankle: {phi_a_sw: -0.04972931518226139, dphi_a_sw: -0.10347786412971541, bias: 0.05998090590262718}
      hip_adduction: {phi_a_st: 0.16518193974605705, dphi_a_st: -0.022387768623295543, phi_roll: -0.010087336186341177, phi_yaw: -0.10141986137276518, phi_add: 0.07782060911549775, dphi_roll: 0.1126454245719622, dphi_yaw: 0.03495174702365487, dphi_add: -0.08103628807501095, bias: 0.23197441291827448}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9972272945825547, inter_leg: 1.0031305342746157, stance_knee: 1.0371614823432656, swing_knee: 0.8707347034346462, stance_ankle: 1.0348156913433302, swing_ankle: 1.005731219921801, hip_adduction: 0.9624732183361009}
    pd_gains:
      upper_body: {kp: 36.872470506970274, kd: 1.0787912081599103}
      inter_leg: {kp: 28.007742189948857, kd: 0.2062325129516905}
      stance_knee: {kp: 39.61852882191212, kd: 1.277302346838251}
      swing_knee: {kp: 2.7550706588360403, kd: 0.09192665682191029}
      stance_ankle: {kp: 34.4634578372358, kd: 0.39070667925799224}
      swing_ankle: {kp: 6.748233877752244, kd: 0.44141442289191174}
      hip_adduction: {kp: 15.542852500141748, kd: 1.0449854542886803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03894954106912381, phi_a_st: -0.1716779474780331, dphi_b: -0.025487560275982125, dphi_k_st: 0.05341223856465214, dphi_k_sw: -0.0505359940507229, dphi_a_st: -0.009065680946065972, bias: -0.486436109557292}
      inter_leg: {phi_t_st: -0.047537890368867054, phi_il: -0.016897745274161723, phi_k_st: 0.06483051496018213, phi_k_sw: -0.2022374313626068, phi_a_st: 0.05675546205654118, dphi_il: -0.2071366937237979, bias: 0.5113646638010667}
      stance_knee: {phi_k_st: -0.014324425510084206, dphi_k_st: 0.0539859399420292, bias: 0.08000864852040235}
      swing_knee: {phi_k_sw: 0.07161679064197608, dphi_k_sw: 0.0466447906445357, bias: -0.13934680784192208}
      stance_ankle: {phi_b: -0.04022855423631904, phi_k_st: 0.0013694035277104014, phi_a_st: 0.04623062811946029, phi_a_sw: 0.1307381837180386, dphi_t_st: -0.050597386032600326, dphi_il: -0.04715507375421554, dphi_k_st: 0.01228656002628458, dphi_a_st: 0.02073853535406578, dphi_a_sw: -0.00791178549239235, bias: -0.5934503364960452}
      swing_ankle: {phi_a_sw: -0.05638952606373055, dphi_a_sw: -0.06244089600614243, bias: 0.05612231985934665}
      hip_adduction: {phi_a_st: 0.16409362871301422, dphi_a_st: -0.04242344575683472, phi_roll: -0.00024295574889065836, phi_yaw: -0.11330859288647024, phi_add: 0.1362102799166621, dphi_roll: 0.1393180717753191, dphi_yaw: 0.045681570814457215, dphi_add: -0.11502290317173758, bias: 0.2347391844071427}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9142959994169446, inter_leg: 1.0006298854460454, stance_knee: 1.030671603641442, swing_knee: 0.8684018521879805, stance_ankle: 1.0396509823625788, swing_ankle: 0.9809864040399864, hip_adduction: 0.9679022977250974}
    pd_gains:
      upper_body: {kp: 36.88018274218355, kd: 1.0675694850154382}
      inter_leg: {kp: 28.049049181142422, kd: 0.16793835303452836}
      stance_knee: {kp: 39.629385100357716, kd: 1.2513380841266915}
      swing_knee: {kp: 2.7454477208775185, kd: 0.09345717900321625}
      stance_ankle: {kp: 34.461592078279935, kd: 0.37166913764028525}
      swing_ankle: {kp: 6.744460788671842, kd: 0.436092536487694}
      hip_adduction: {kp: 15.543565338187811, kd: 1.0375509875997713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.029759059483180576, phi_a_st: -0.19689285814455826, dphi_b: -0.01383587616159795, dphi_k_st: 0.06522348631290972, dphi_k_sw: -0.039519955766591855, dphi_a_st: -0.011520401795458775, bias: -0.4806590819069131}
      inter_leg: {phi_t_st: -0.043069524999165, phi_il: -0.01513712012300009, phi_k_st: 0.06895696277039298, phi_k_sw: -0.20526819136507782, phi_a_st: 0.058757720349297216, dphi_il: -0.16843773499676692, bias: 0.532591058295503}
      stance_knee: {phi_k_st: 0.000552372818532456, dphi_k_st: 0.05699420167230821, bias: 0.06472396075753045}
      swing_knee: {phi_k_sw: 0.0970936271237392, dphi_k_sw: 0.030352188415000803, bias: -0.14918597220361554}
      stance_ankle: {phi_b: -0.04213215162422762, phi_k_st: 0.024632018810589528, phi_a_st: 0.037712629289753746, phi_a_sw: 0.10987255775517857, dphi_t_st: -0.03791885752073665, dphi_il: -0.04888193681288192, dphi_k_st: 0.015443453754053697, dphi_a_st: 0.019464724728353075, dphi_a_sw: -0.000123074415818119, bias: -0.5216159819295966}
      swing_ankle: {phi_a_sw: -0.07872908259011999, dphi_a_sw: -0.0887810248301442, bias: 0.06207067065508396}
      hip_adduction: {phi_a_st: 0.16638808289701626, dphi_a_st: 0.005296293807120651, phi_roll: -0.0021040358111651947, phi_yaw: -0.10085519318626526, phi_add: 0.13008235140187316, dphi_roll: 0.1322663483929467, dphi_yaw: 0.04242197765252353, dphi_add: -0.0998548222724437, bias: 0.22923570357499876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.923256760065464, inter_leg: 0.9942724788840075, stance_knee: 1.0336666474307563, swing_knee: 0.8415927982214335, stance_ankle: 1.0452307464236987, swing_ankle: 0.9914847276183675, hip_adduction: 1.0257515580993521}
    pd_gains:
      upper_body: {kp: 36.8469262722108, kd: 1.1170916470499694}
      inter_leg: {kp: 28.046671891671416, kd: 0.2182861624607556}
      stance_knee: {kp: 39.645032345004715, kd: 1.3157807659585299}
      swing_knee: {kp: 2.759140965788149, kd: 0.11118426187493768}
      stance_ankle: {kp: 34.484829232521385, kd: 0.37620656853053663}
      swing_ankle: {kp: 6.798523021473836, kd: 0.42385619286719917}
      hip_adduction: {kp: 15.488614760218118, kd: 1.0489275072281872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04658653460387385, phi_a_st: -0.1854276715882365, dphi_b: -0.049475511539087504, dphi_k_st: 0.06291970176917355, dphi_k_sw: -0.009187695273954157, dphi_a_st: -0.01839561808630357, bias: -0.4606443549211755}
      inter_leg: {phi_t_st: -0.019793055673604988, phi_il: 0.045788795075146764, phi_k_st: 0.05714993461095108, phi_k_sw: -0.11458320811409818, phi_a_st: 0.06478830596593578, dphi_il: -0.13086105147772537, bias: 0.5057231070080691}
      stance_knee: {phi_k_st: -0.005166543632306843, dphi_k_st: 0.09181584925082747, bias: 0.06542334976912023}
      swing_knee: {phi_k_sw: 0.09469324460248613, dphi_k_sw: 0.027663942576387338, bias: -0.10546687673977813}
      stance_ankle: {phi_b: -0.031129599100041032, phi_k_st: 0.0040836699198854905, phi_a_st: 0.05019248433983357, phi_a_sw: 0.10621296880780182, dphi_t_st: -0.05717857696369875, dphi_il: -0.023207924703890128, dphi_k_st: 0.0057906852022545, dphi_a_st: 0.022292332854809405, dphi_a_sw: 0.00879516589194633, bias: -0.5519489981111161}
      swing_ankle: {phi_a_sw: -0.05339788633068541, dphi_a_sw: -0.10846247519428165, bias: 0.061548137636342905}
      hip_adduction: {phi_a_st: 0.15995127592154862, dphi_a_st: -0.03077548280381487, phi_roll: 0.00715428936427117, phi_yaw: -0.1166891675293968, phi_add: 0.09846700039667089, dphi_roll: 0.11625579154046137, dphi_yaw: 0.0192376338984386, dphi_add: -0.08034924210110063, bias: 0.20433252479937078}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288160450411399, inter_leg: 1.0008069155614085, stance_knee: 1.0433539565651, swing_knee: 0.8382454263644161, stance_ankle: 1.0093784353507094, swing_ankle: 1.0005708587325148, hip_adduction: 0.9719517528403213}
    pd_gains:
      upper_body: {kp: 36.866365875362, kd: 1.1202006382400493}
      inter_leg: {kp: 28.068072808114653, kd: 0.22435299826794272}
      stance_knee: {kp: 39.6205824387152, kd: 1.3163084167598387}
      swing_knee: {kp: 2.7730824888579093, kd: 0.08685555402745115}
      stance_ankle: {kp: 34.47875654412129, kd: 0.3940803878467282}
      swing_ankle: {kp: 6.786963704806132, kd: 0.44464547286675415}
      hip_adduction: {kp: 15.516259089963196, kd: 1.0337925695112797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03447402697404789, phi_a_st: -0.191854497906244, dphi_b: -0.018776083971286724, dphi_k_st: 0.05034143580619106, dphi_k_sw: 0.005226068758542755, dphi_a_st: -0.0008376460543757357, bias: -0.4670372378130825}
      inter_leg: {phi_t_st: -0.036745950815876956, phi_il: 0.014643557452410746, phi_k_st: 0.058442159492222874, phi_k_sw: -0.14110352340392313, phi_a_st: -0.001479308219907181, dphi_il: -0.20419622917946592, bias: 0.5333716092069452}
      stance_knee: {phi_k_st: -0.009886790892746137, dphi_k_st: 0.08653575002594457, bias: 0.07512767137926227}
      swing_knee: {phi_k_sw: 0.08624787767149408, dphi_k_sw: 0.055141833745446886, bias: -0.10153043714194593}
      stance_ankle: {phi_b: -0.025640532314178285, phi_k_st: 0.021854848932442907, phi_a_st: 0.04587583399853521, phi_a_sw: 0.11121281333005731, dphi_t_st: -0.059366006268421506, dphi_il: -0.03220049017459159, dphi_k_st: 0.02624003631698654, dphi_a_st: 0.02655168067458848, dphi_a_sw: -0.012992393522381102, bias: -0.5790861543038608}
      swing_ankle: {phi_a_sw: -0.05916014525131073, dphi_a_sw: -0.0910435649015215, bias: 0.060128444011939126}
      hip_adduction: {phi_a_st: 0.1566525904450563, dphi_a_st: 0.01932971304852174, phi_roll: -0.00041740528541851264, phi_yaw: -0.10513218492777049, phi_add: 0.07450837934065979, dphi_roll: 0.1519515457001043, dphi_yaw: 0.048323805715007245, dphi_add: -0.07736003729199718, bias: 0.2074330547070426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244119443691744, inter_leg: 0.9876484158877921, stance_knee: 1.007195205687139, swing_knee: 0.8892935782154633, stance_ankle: 1.0480476798358396, swing_ankle: 0.9651292756828921, hip_adduction: 0.9509771609951623}
    pd_gains:
      upper_body: {kp: 36.865500653047825, kd: 1.0860209891749457}
      inter_leg: {kp: 28.03620084118655, kd: 0.20129384654772545}
      stance_knee: {kp: 39.633693716530495, kd: 1.2730824118217159}
      swing_knee: {kp: 2.7713953052199076, kd: 0.10075686642944251}
      stance_ankle: {kp: 34.47657060718466, kd: 0.38757923166813457}
      swing_ankle: {kp: 6.783837019118372, kd: 0.45940933619841834}
      hip_adduction: {kp: 15.522578079687678, kd: 1.0414956590890903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036122686403244036, phi_a_st: -0.17643546458049172, dphi_b: -0.03056132933012265, dphi_k_st: 0.06718358912270879, dphi_k_sw: -0.015146715970380583, dphi_a_st: -0.008814954289049597, bias: -0.46656734346801604}
      inter_leg: {phi_t_st: -0.03247785035762436, phi_il: -0.02895031525913278, phi_k_st: 0.061193736489815354, phi_k_sw: -0.18321914449287668, phi_a_st: 0.07049928974950727, dphi_il: -0.20861127264182527, bias: 0.538932757572413}
      stance_knee: {phi_k_st: -0.004082233977150416, dphi_k_st: 0.09816708393866802, bias: 0.07427042313248149}
      swing_knee: {phi_k_sw: 0.07268046592307852, dphi_k_sw: 0.021249689366125604, bias: -0.1265511104471154}
      stance_ankle: {phi_b: -0.047986471083037455, phi_k_st: 0.020209959712889414, phi_a_st: 0.06648417153145096, phi_a_sw: 0.11495121636856812, dphi_t_st: -0.04728532103165515, dphi_il: -0.02566424353920925, dphi_k_st: -0.013978254292581996, dphi_a_st: 0.021580370066752744, dphi_a_sw: -0.0003808764231019511, bias: -0.5658383702298214}
      swing_ankle: {phi_a_sw: -0.04344522179879699, dphi_a_sw: -0.0992232934615333, bias: 0.0556815212866515}
      hip_adduction: {phi_a_st: 0.14864651490303182, dphi_a_st: 0.011329018855651575, phi_roll: -0.005264757331023039, phi_yaw: -0.11257833263200144, phi_add: 0.07696408892480402, dphi_roll: 0.15382792617079627, dphi_yaw: 0.05411590400651194, dphi_add: -0.07879808669828153, bias: 0.21799541867498967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9065580081491486, inter_leg: 0.9840028177384349, stance_knee: 1.0042364516741733, swing_knee: 0.8760066177680633, stance_ankle: 1.0236021111450082, swing_ankle: 1.003931125111295, hip_adduction: 1.0035716010966287}
    pd_gains:
      upper_body: {kp: 36.89508260342436, kd: 1.0794956977137597}
      inter_leg: {kp: 28.047086570805153, kd: 0.20194625210243666}
      stance_knee: {kp: 39.635442056591685, kd: 1.2971256756642398}
      swing_knee: {kp: 2.7565469555214364, kd: 0.09300675494945818}
      stance_ankle: {kp: 34.48411302110403, kd: 0.3753493120424853}
      swing_ankle: {kp: 6.802658273507482, kd: 0.45366825130120564}
      hip_adduction: {kp: 15.528047347507439, kd: 1.054169982896825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03623119322689574, phi_a_st: -0.18219853309468234, dphi_b: -0.03237766405367959, dphi_k_st: 0.05626190417253121, dphi_k_sw: -0.0270739693569943, dphi_a_st: 5.730558371627075e-05, bias: -0.4782905305084668}
      inter_leg: {phi_t_st: -0.039376580991870976, phi_il: 0.03676326716992756, phi_k_st: 0.058886673106134546, phi_k_sw: -0.18031944906016797, phi_a_st: 0.03175739264760114, dphi_il: -0.20200768017069104, bias: 0.5311109817572943}
      stance_knee: {phi_k_st: -0.0059816997792471824, dphi_k_st: 0.09189659386510285, bias: 0.06443775578773127}
      swing_knee: {phi_k_sw: 0.09322812764509533, dphi_k_sw: 0.015005680722778691, bias: -0.12674406246763065}
      stance_ankle: {phi_b: -0.04710947317948465, phi_k_st: 0.013135388058316993, phi_a_st: 0.057127314322169685, phi_a_sw: 0.1240050171065708, dphi_t_st: -0.04820998404783656, dphi_il: -0.009518806701057377, dphi_k_st: 0.024073872382873524, dphi_a_st: -0.012303487500017266, dphi_a_sw: 0.014493263409559731, bias: -0.5354539290033337}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.09810819117165201, bias: 0.06431701621145429}
      hip_adduction: {phi_a_st: 0.14944355329921324, dphi_a_st: 0.017890065974068493, phi_roll: -0.00555040322599868, phi_yaw: -0.11096570938824905, phi_add: 0.09110562311495927, dphi_roll: 0.1361836593711202, dphi_yaw: 0.051170453192787055, dphi_add: -0.09417630340547414, bias: 0.2190190343989999}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147037071788554, inter_leg: 0.9927526862778333, stance_knee: 0.9916963243159397, swing_knee: 0.8736406436879564, stance_ankle: 1.04028194214456, swing_ankle: 0.9789921650510297, hip_adduction: 0.9838731146095888}
    pd_gains:
      upper_body: {kp: 36.87240055944963, kd: 1.0712720601407852}
      inter_leg: {kp: 28.051084722264022, kd: 0.1687284509236267}
      stance_knee: {kp: 39.63993330646976, kd: 1.2569741476719323}
      swing_knee: {kp: 2.7847753552925396, kd: 0.10537950997965022}
      stance_ankle: {kp: 34.473084594231175, kd: 0.37506143751509924}
      swing_ankle: {kp: 6.7953698562291756, kd: 0.44514284443185964}
      hip_adduction: {kp: 15.533224014050036, kd: 1.0466179570825744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05106640998200734, phi_a_st: -0.19765782094898907, dphi_b: -0.0218380359526157, dphi_k_st: 0.05763401081378054, dphi_k_sw: -0.026044912066960524, dphi_a_st: 0.01081089895084342, bias: -0.4832389873324152}
      inter_leg: {phi_t_st: -0.04489827511885696, phi_il: -0.021283883391339263, phi_k_st: 0.04844743045894244, phi_k_sw: -0.153135183340279, phi_a_st: 0.02412867094511468, dphi_il: -0.1518877705882322, bias: 0.5081572552302023}
      stance_knee: {phi_k_st: -0.016454923142575684, dphi_k_st: 0.10695481579055025, bias: 0.07481097984019007}
      swing_knee: {phi_k_sw: 0.09861247606610787, dphi_k_sw: 0.014597014315195795, bias: -0.14029096288269674}
      stance_ankle: {phi_b: -0.04048642530922153, phi_k_st: 0.02551084017459579, phi_a_st: 0.06230899597912904, phi_a_sw: 0.11501625167309046, dphi_t_st: -0.07051176442078397, dphi_il: -0.04897521587060215, dphi_k_st: 0.009055352793452749, dphi_a_st: 0.0035392505261638385, dphi_a_sw: -0.003848280588565037, bias: -0.5200681095745271}
      swing_ankle: {phi_a_sw: -0.004099941355994551, dphi_a_sw: -0.06153517703561176, bias: 0.058249031883773464}
      hip_adduction: {phi_a_st: 0.1443236893128765, dphi_a_st: 0.0025820753090895357, phi_roll: -0.0012028978505706008, phi_yaw: -0.10436826706420704, phi_add: 0.10565501579278111, dphi_roll: 0.13659237787350517, dphi_yaw: 0.046775164952046776, dphi_add: -0.11195605656626703, bias: 0.20881362871312517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0017752951939338, inter_leg: 0.9941186234286014, stance_knee: 1.0088789215857987, swing_knee: 0.834293700400254, stance_ankle: 1.0413182635998677, swing_ankle: 0.9976504399598732, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.86794023845759, kd: 1.0794956977137597}
      inter_leg: {kp: 28.057473988676247, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2820362640286576}
      swing_knee: {kp: 2.7548266649692543, kd: 0.08715586692070605}
      stance_ankle: {kp: 34.47479009011512, kd: 0.37632210740551436}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.4484508217699007}
      hip_adduction: {kp: 15.516592943106241, kd: 1.0436511125521541}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038426347438214055, phi_a_st: -0.1800767191475437, dphi_b: -0.03237766405367959, dphi_k_st: 0.0504588116173445, dphi_k_sw: -0.0047551601363870185, dphi_a_st: -0.006598904775517256, bias: -0.47308905923409}
      inter_leg: {phi_t_st: -0.056411315917322326, phi_il: -0.02518104080128568, phi_k_st: 0.05725190994434423, phi_k_sw: -0.19719498635844587, phi_a_st: 0.06874176028221374, dphi_il: -0.1979304059883059, bias: 0.5274488333238595}
      stance_knee: {phi_k_st: -0.0023228755223327264, dphi_k_st: 0.09457744470607628, bias: 0.0642267380438241}
      swing_knee: {phi_k_sw: 0.08628789460920593, dphi_k_sw: 0.018426923587756674, bias: -0.12870948234021765}
      stance_ankle: {phi_b: -0.02865126577719332, phi_k_st: 0.02138461417514362, phi_a_st: 0.04785909579282813, phi_a_sw: 0.1316716115755951, dphi_t_st: -0.05159109033666751, dphi_il: -0.03159677072557915, dphi_k_st: -0.009568332766742994, dphi_a_st: -0.017826606680204506, dphi_a_sw: -0.0040469030465749714, bias: -0.5349015351027132}
      swing_ankle: {phi_a_sw: 0.0030653814465447394, dphi_a_sw: -0.10368760677197932, bias: 0.058999027727038106}
      hip_adduction: {phi_a_st: 0.1494573852852775, dphi_a_st: 0.017890065974068493, phi_roll: -0.005727594376735894, phi_yaw: -0.10673555062494416, phi_add: 0.07289908864026591, dphi_roll: 0.12422425473307076, dphi_yaw: 0.05378304471175595, dphi_add: -0.09102981693014435, bias: 0.2192909760690324}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241042175073613, inter_leg: 0.9832840064902723, stance_knee: 1.036397940717518, swing_knee: 0.840373354552146, stance_ankle: 1.0293784458447202, swing_ankle: 0.970539804067181, hip_adduction: 0.9504827662018285}
    pd_gains:
      upper_body: {kp: 36.87807093355638, kd: 1.1196399554928878}
      inter_leg: {kp: 28.051003809702674, kd: 0.20149882104212982}
      stance_knee: {kp: 39.631791586902665, kd: 1.2963814259801107}
      swing_knee: {kp: 2.7612320777268735, kd: 0.09432815330348464}
      stance_ankle: {kp: 34.47970778400885, kd: 0.3826271575158855}
      swing_ankle: {kp: 6.791200071411466, kd: 0.45172139064350875}
      hip_adduction: {kp: 15.511131368964081, kd: 1.056340035507919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03634972123889774, phi_a_st: -0.17322289681379544, dphi_b: -0.030079022640695705, dphi_k_st: 0.04933071340186293, dphi_k_sw: -0.04264480068148715, dphi_a_st: 0.017671681828821104, bias: -0.47260588177124185}
      inter_leg: {phi_t_st: -0.046213407235842496, phi_il: -0.039287428399932454, phi_k_st: 0.05425723506480812, phi_k_sw: -0.18582560944288495, phi_a_st: 0.026464784881263765, dphi_il: -0.20709359676569594, bias: 0.5364192186512784}
      stance_knee: {phi_k_st: -0.0032766171544825907, dphi_k_st: 0.08894356503882057, bias: 0.0785890223189872}
      swing_knee: {phi_k_sw: 0.09148491132811014, dphi_k_sw: 0.019555279053770636, bias: -0.12250764841191061}
      stance_ankle: {phi_b: -0.04887845669197784, phi_k_st: 0.005407926337617386, phi_a_st: 0.06381417190336963, phi_a_sw: 0.1038263999400737, dphi_t_st: -0.046655564021005826, dphi_il: -0.024683541414820074, dphi_k_st: 0.021446821407235417, dphi_a_st: 0.011399227742665457, dphi_a_sw: 0.013737102755699239, bias: -0.563120147023581}
      swing_ankle: {phi_a_sw: 0.0045367131781438655, dphi_a_sw: -0.10797908872949945, bias: 0.048136905956178144}
      hip_adduction: {phi_a_st: 0.14010611485144117, dphi_a_st: 0.025422904910097244, phi_roll: 0.01853206591100895, phi_yaw: -0.12041473986989723, phi_add: 0.08901397644720006, dphi_roll: 0.14394830648658655, dphi_yaw: 0.06294555494036377, dphi_add: -0.08199028143491956, bias: 0.2158562188519513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231290967897894, inter_leg: 1.0084922443650859, stance_knee: 1.0298669573279458, swing_knee: 0.8421937369998934, stance_ankle: 1.00653796517205, swing_ankle: 1.0020742968424707, hip_adduction: 0.9736056235671177}
    pd_gains:
      upper_body: {kp: 36.87371179970983, kd: 1.1307697479778709}
      inter_leg: {kp: 28.033630389407698, kd: 0.2214802459498868}
      stance_knee: {kp: 39.642424846631734, kd: 1.3310655942377616}
      swing_knee: {kp: 2.7777724197328557, kd: 0.09537285085822729}
      stance_ankle: {kp: 34.504909293834714, kd: 0.3865778657545187}
      swing_ankle: {kp: 6.799218558709125, kd: 0.4553426665417029}
      hip_adduction: {kp: 15.509705028584612, kd: 1.0541656847281993}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048746984473247275, phi_a_st: -0.1895217173980857, dphi_b: -0.037034156415901714, dphi_k_st: 0.05179780591228914, dphi_k_sw: -0.0003132771061884758, dphi_a_st: -0.007497160292864194, bias: -0.4700221815847913}
      inter_leg: {phi_t_st: -0.03964527989529065, phi_il: 0.004259708064268383, phi_k_st: 0.04785997972323952, phi_k_sw: -0.13947592713252915, phi_a_st: 0.004825153491665549, dphi_il: -0.17467538695465973, bias: 0.5002934451029359}
      stance_knee: {phi_k_st: -0.0180248863109852, dphi_k_st: 0.09437014056620074, bias: 0.08044097835240668}
      swing_knee: {phi_k_sw: 0.09653644121136434, dphi_k_sw: 0.057175517183457675, bias: -0.12201145634332985}
      stance_ankle: {phi_b: -0.04911789735260641, phi_k_st: 0.033278376980381455, phi_a_st: 0.06695776914124495, phi_a_sw: 0.09946720607665797, dphi_t_st: -0.036381470651351326, dphi_il: -0.03187926712249333, dphi_k_st: 0.03258571386969429, dphi_a_st: 0.02746087273828742, dphi_a_sw: 0.007281564713612807, bias: -0.5683244789928777}
      swing_ankle: {phi_a_sw: -0.07433878840155297, dphi_a_sw: -0.08789386386727897, bias: 0.058170922217679014}
      hip_adduction: {phi_a_st: 0.1611381511283108, dphi_a_st: -0.024455016176503582, phi_roll: 0.006953584499999308, phi_yaw: -0.11503551880214581, phi_add: 0.07798844023927304, dphi_roll: 0.0667983761944264, dphi_yaw: 0.05357944660012528, dphi_add: -0.08019873217839835, bias: 0.23352274184832456}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9898047750147003, inter_leg: 0.9961852046748236, stance_knee: 0.9824806888178514, swing_knee: 0.8246319252478624, stance_ankle: 1.0449949012512223, swing_ankle: 1.0178021155941426, hip_adduction: 0.9814860507676344}
    pd_gains:
      upper_body: {kp: 36.8621892360508, kd: 1.0762141570228927}
      inter_leg: {kp: 28.040190700493564, kd: 0.18539801862670552}
      stance_knee: {kp: 39.647349907405136, kd: 1.2920859616481133}
      swing_knee: {kp: 2.7718856858004726, kd: 0.09301142248475028}
      stance_ankle: {kp: 34.46980258299427, kd: 0.3886249663076453}
      swing_ankle: {kp: 6.788091604109794, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.54258698635375, kd: 1.0416326030388157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05726257136599664, phi_a_st: -0.19475551241028338, dphi_b: -0.022771632333344106, dphi_k_st: 0.05259051833366418, dphi_k_sw: -0.03100254989667293, dphi_a_st: -0.0236059466565731, bias: -0.46994550703123866}
      inter_leg: {phi_t_st: -0.051300522604550376, phi_il: 0.04496990847660303, phi_k_st: 0.05039292382781042, phi_k_sw: -0.1493126882626492, phi_a_st: 0.05047526827445666, dphi_il: -0.20644190292136755, bias: 0.5169045405151098}
      stance_knee: {phi_k_st: -0.01300162991473747, dphi_k_st: 0.09086502400223281, bias: 0.06947343640831231}
      swing_knee: {phi_k_sw: 0.10311796399047969, dphi_k_sw: 0.016743417156342325, bias: -0.13559055221371005}
      stance_ankle: {phi_b: -0.022243611564526, phi_k_st: -0.0011391983898018012, phi_a_st: 0.061840858258689554, phi_a_sw: 0.10053025099904778, dphi_t_st: -0.04742854719196376, dphi_il: -0.028456120945464264, dphi_k_st: 0.03979935761473733, dphi_a_st: 0.0036452418344499462, dphi_a_sw: -0.0016239541924929714, bias: -0.5776945310911601}
      swing_ankle: {phi_a_sw: -0.008396042247583394, dphi_a_sw: -0.06246227243364973, bias: 0.05661986598848176}
      hip_adduction: {phi_a_st: 0.1393311480072285, dphi_a_st: 0.01815074431415613, phi_roll: 0.01955759917061802, phi_yaw: -0.09445110696754878, phi_add: 0.09282598904573551, dphi_roll: 0.14119817014524383, dphi_yaw: 0.03934121567083326, dphi_add: -0.09611160910349152, bias: 0.21590399166956215}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0006553250500274, inter_leg: 1.0030971943106632, stance_knee: 1.0082196132695276, swing_knee: 0.8783203058662693, stance_ankle: 1.0352514012276979, swing_ankle: 1.0004416162786807, hip_adduction: 1.005389766571682}
    pd_gains:
      upper_body: {kp: 36.89369140422014, kd: 1.080693456645186}
      inter_leg: {kp: 28.04693125415241, kd: 0.20598614339084237}
      stance_knee: {kp: 39.6381983999227, kd: 1.3061590394793978}
      swing_knee: {kp: 2.7568844188104342, kd: 0.10466131368753401}
      stance_ankle: {kp: 34.46162717049073, kd: 0.3850179232856026}
      swing_ankle: {kp: 6.76992701220999, kd: 0.44936863860107873}
      hip_adduction: {kp: 15.534195630221662, kd: 1.0494865696661038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040558127680025154, phi_a_st: -0.16965644243343483, dphi_b: -0.04064643058709752, dphi_k_st: 0.05780783267184062, dphi_k_sw: -0.003206445574226037, dphi_a_st: -0.004412131575986836, bias: -0.46998446898507856}
      inter_leg: {phi_t_st: -0.03453011703516984, phi_il: -0.03299711184965326, phi_k_st: 0.045298282016125235, phi_k_sw: -0.14981775253486554, phi_a_st: 0.030620214603676383, dphi_il: -0.14446742618852648, bias: 0.48764856966213727}
      stance_knee: {phi_k_st: -0.0029571402138207246, dphi_k_st: 0.08995544141904073, bias: 0.053750975536972466}
      swing_knee: {phi_k_sw: 0.10017393973412952, dphi_k_sw: 0.034549801029952885, bias: -0.11941539552506635}
      stance_ankle: {phi_b: -0.05125764436476737, phi_k_st: 0.02782765332576531, phi_a_st: 0.03355055378476886, phi_a_sw: 0.11798960369869366, dphi_t_st: -0.0789201509694191, dphi_il: -0.03733445795185275, dphi_k_st: 0.005871124191221849, dphi_a_st: 0.020551110880816563, dphi_a_sw: 0.001280517973242014, bias: -0.5666098930220038}
      swing_ankle: {phi_a_sw: -0.058934894276209106, dphi_a_sw: -0.05295588903706367, bias: 0.07223406964912042}
      hip_adduction: {phi_a_st: 0.15284547980985047, dphi_a_st: -0.1097257274674899, phi_roll: -0.002800658896592802, phi_yaw: -0.1090969281788867, phi_add: 0.09499556005826902, dphi_roll: 0.1552957020964092, dphi_yaw: 0.051671278871738245, dphi_add: -0.10451887363440346, bias: 0.23322204301487323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154870741959455, inter_leg: 0.978398338837178, stance_knee: 1.0384977446039132, swing_knee: 0.8850576710759928, stance_ankle: 1.012958341135543, swing_ankle: 0.9805091279865819, hip_adduction: 0.9626514957397244}
    pd_gains:
      upper_body: {kp: 36.87548700249299, kd: 1.1190054137962513}
      inter_leg: {kp: 28.053442478344127, kd: 0.2022792686772018}
      stance_knee: {kp: 39.635999362908315, kd: 1.3051681687423828}
      swing_knee: {kp: 2.764614559899171, kd: 0.10322402961049519}
      stance_ankle: {kp: 34.47517254647666, kd: 0.3751204748767415}
      swing_ankle: {kp: 6.797489811443234, kd: 0.4356769010968601}
      hip_adduction: {kp: 15.529441017004732, kd: 1.051197742712373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.037050961851463324, phi_a_st: -0.1745033715552592, dphi_b: -0.043405434538796445, dphi_k_st: 0.05900441039323366, dphi_k_sw: -0.028399791095884, dphi_a_st: -0.005070672334178138, bias: -0.4694401220029243}
      inter_leg: {phi_t_st: -0.042394165140628985, phi_il: 0.0429832524365836, phi_k_st: 0.07925475830370979, phi_k_sw: -0.18286087349838342, phi_a_st: 0.07542345232545551, dphi_il: -0.19493424658407638, bias: 0.5311358942973002}
      stance_knee: {phi_k_st: -0.019780174578599683, dphi_k_st: 0.09008146536136716, bias: 0.07683580737865633}
      swing_knee: {phi_k_sw: 0.07578849517705931, dphi_k_sw: 0.05328859459261852, bias: -0.12934512179296448}
      stance_ankle: {phi_b: -0.036291072008085824, phi_k_st: 0.01701119026253328, phi_a_st: 0.062198700583774094, phi_a_sw: 0.09422171507491175, dphi_t_st: -0.04669405787804763, dphi_il: -0.02740555739737273, dphi_k_st: 0.02194112031747065, dphi_a_st: -0.004022770741264697, dphi_a_sw: -0.004271934144094332, bias: -0.5312019599448554}
      swing_ankle: {phi_a_sw: -0.04454228083251907, dphi_a_sw: -0.09768247840950504, bias: 0.05624506149834879}
      hip_adduction: {phi_a_st: 0.14532562433957782, dphi_a_st: 0.014457743909154174, phi_roll: -0.008879337274991586, phi_yaw: -0.11140223631132867, phi_add: 0.08870017991990851, dphi_roll: 0.14969778959446178, dphi_yaw: 0.049467798131668184, dphi_add: -0.08425075014022637, bias: 0.2294343783660987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283205616145694, inter_leg: 0.9897782215947706, stance_knee: 0.9926129039066478, swing_knee: 0.8901463874724229, stance_ankle: 1.0167968188600438, swing_ankle: 0.9456322325602404, hip_adduction: 0.9787804622416575}
    pd_gains:
      upper_body: {kp: 36.864274081579445, kd: 1.1163573709403039}
      inter_leg: {kp: 28.052880170867613, kd: 0.16026434820479185}
      stance_knee: {kp: 39.6113168397573, kd: 1.2817080612774292}
      swing_knee: {kp: 2.775464310181569, kd: 0.09376236211808976}
      stance_ankle: {kp: 34.49146321560421, kd: 0.4492658230210696}
      swing_ankle: {kp: 6.752765451566298, kd: 0.44624385276588907}
      hip_adduction: {kp: 15.529543058773749, kd: 1.041558583957062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025920933265602634, phi_a_st: -0.19103107958243992, dphi_b: -0.033282567828263825, dphi_k_st: 0.06389162641180256, dphi_k_sw: -0.0289965080585424, dphi_a_st: -0.007119513869278292, bias: -0.47359387663466673}
      inter_leg: {phi_t_st: -0.03387412097398111, phi_il: 0.010220744285786098, phi_k_st: 0.057148301603700505, phi_k_sw: -0.2015494513838787, phi_a_st: 0.06890697041894696, dphi_il: -0.1720393736742812, bias: 0.5360826691497709}
      stance_knee: {phi_k_st: -0.0070992851234341495, dphi_k_st: 0.07411672375833028, bias: 0.07152018510865443}
      swing_knee: {phi_k_sw: 0.09894901973021787, dphi_k_sw: 0.020870399849153523, bias: -0.13935857982893712}
      stance_ankle: {phi_b: -0.05039808260638564, phi_k_st: 0.022809732344198058, phi_a_st: 0.045340460273492214, phi_a_sw: 0.11627114046037143, dphi_t_st: -0.04258853768924707, dphi_il: -0.016823780551151482, dphi_k_st: -0.014819242650670186, dphi_a_st: 0.024971533061437862, dphi_a_sw: -0.000924297622609779, bias: -0.5711298697575603}
      swing_ankle: {phi_a_sw: 0.0016996647146446404, dphi_a_sw: -0.09799310661233958, bias: 0.06131004822948777}
      hip_adduction: {phi_a_st: 0.1627004681517967, dphi_a_st: 0.01567244162216436, phi_roll: -0.00014608791185037476, phi_yaw: -0.10747938180606759, phi_add: 0.130081593038881, dphi_roll: 0.14767109228465805, dphi_yaw: 0.05366916531382722, dphi_add: -0.1011842124766093, bias: 0.2401603598268769}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8963770408348846, inter_leg: 0.9967143547028194, stance_knee: 1.0470459680822328, swing_knee: 0.8839966668110847, stance_ankle: 1.035222325509073, swing_ankle: 0.996280756861308, hip_adduction: 0.9746523986236411}
    pd_gains:
      upper_body: {kp: 36.88850502430402, kd: 1.0802781809374233}
      inter_leg: {kp: 28.04694075155457, kd: 0.2379283275595609}
      stance_knee: {kp: 39.632885847726044, kd: 1.284556001332841}
      swing_knee: {kp: 2.754530362563866, kd: 0.09224573343713124}
      stance_ankle: {kp: 34.49259050490999, kd: 0.47274489193772795}
      swing_ankle: {kp: 6.8114294522329715, kd: 0.4554489607190072}
      hip_adduction: {kp: 15.52355789932427, kd: 1.0383428473425307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06256636181702806, phi_a_st: -0.1839247201693317, dphi_b: -0.033482614519363206, dphi_k_st: 0.06177606524275814, dphi_k_sw: -0.02666325407484338, dphi_a_st: -0.01892471464756767, bias: -0.4845871862545531}
      inter_leg: {phi_t_st: -0.035210002002048504, phi_il: 0.04419297258897541, phi_k_st: 0.07290139066520696, phi_k_sw: -0.1967005235230329, phi_a_st: 0.016322272400431256, dphi_il: -0.19112518794796088, bias: 0.5031443086990832}
      stance_knee: {phi_k_st: -0.003769832219115217, dphi_k_st: 0.06703900246096121, bias: 0.06859917216379205}
      swing_knee: {phi_k_sw: 0.08118811240636382, dphi_k_sw: 0.02583922575174001, bias: -0.1264295144110122}
      stance_ankle: {phi_b: -0.055982542748759904, phi_k_st: -0.015970632334227672, phi_a_st: 0.07607004343067883, phi_a_sw: 0.1310910812281849, dphi_t_st: -0.07112918998949663, dphi_il: -0.016128897988332554, dphi_k_st: 0.031109268474642578, dphi_a_st: 0.0049226881813807894, dphi_a_sw: -0.0008753179101734648, bias: -0.5651108637474752}
      swing_ankle: {phi_a_sw: 0.00037221783401360155, dphi_a_sw: -0.09258246933560672, bias: 0.0778621083318601}
      hip_adduction: {phi_a_st: 0.13722169935562448, dphi_a_st: -0.029674683772179987, phi_roll: 0.011807119241616907, phi_yaw: -0.0947921572889324, phi_add: 0.10980154904797321, dphi_roll: 0.13637514804549095, dphi_yaw: 0.062495192262217183, dphi_add: -0.09346168380595281, bias: 0.21024338392099684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9056996847260776, inter_leg: 0.9917311904502942, stance_knee: 1.046387776737239, swing_knee: 0.8784346165043764, stance_ankle: 1.003855824649622, swing_ankle: 1.0006945602623964, hip_adduction: 0.9708377622375507}
    pd_gains:
      upper_body: {kp: 36.866480153703385, kd: 1.1140665602193904}
      inter_leg: {kp: 28.04420250742916, kd: 0.1985255930648487}
      stance_knee: {kp: 39.62283438252476, kd: 1.3065984775969248}
      swing_knee: {kp: 2.757301888388355, kd: 0.10354021265196309}
      stance_ankle: {kp: 34.47013142771316, kd: 0.3720095507131907}
      swing_ankle: {kp: 6.790540605350148, kd: 0.4417564857548619}
      hip_adduction: {kp: 15.52416280246366, kd: 1.0323450563134353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0376294754406634, phi_a_st: -0.17589832770832603, dphi_b: -0.0193202424200108, dphi_k_st: 0.059933960094047264, dphi_k_sw: -0.02967954319431973, dphi_a_st: 0.00016527031312847684, bias: -0.460205578299403}
      inter_leg: {phi_t_st: -0.03521422995894462, phi_il: 0.05496723158123757, phi_k_st: 0.06381459048881397, phi_k_sw: -0.18682993684320512, phi_a_st: 0.06366481509046809, dphi_il: -0.21472085486116782, bias: 0.5311108298693794}
      stance_knee: {phi_k_st: -0.02037397104017549, dphi_k_st: 0.08760668969049334, bias: 0.07755146302908852}
      swing_knee: {phi_k_sw: 0.0778137253645585, dphi_k_sw: 0.04822795909125647, bias: -0.11338767928856626}
      stance_ankle: {phi_b: -0.027755000622011243, phi_k_st: 0.010897963697147463, phi_a_st: 0.05087939464358944, phi_a_sw: 0.09701991088968899, dphi_t_st: -0.05607280486169679, dphi_il: -0.022611416830766222, dphi_k_st: 0.03649332533602841, dphi_a_st: 0.017974070925928096, dphi_a_sw: -0.006407258448946381, bias: -0.5430947686581777}
      swing_ankle: {phi_a_sw: -0.04425346130308026, dphi_a_sw: -0.09984278506479645, bias: 0.06310189408373741}
      hip_adduction: {phi_a_st: 0.15598245699829946, dphi_a_st: 0.0393472142303761, phi_roll: -0.003092949523138048, phi_yaw: -0.10279516317790904, phi_add: 0.0799056375607827, dphi_roll: 0.15667090861308594, dphi_yaw: 0.04355607836462294, dphi_add: -0.0778772028929514, bias: 0.2118825038802305}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9195220042049134, inter_leg: 1.0074796170678195, stance_knee: 1.0196363826799941, swing_knee: 0.87378900156832, stance_ankle: 1.038972205317972, swing_ankle: 0.9875074145497089, hip_adduction: 0.9646706139551199}
    pd_gains:
      upper_body: {kp: 36.87681832295602, kd: 1.08159929515997}
      inter_leg: {kp: 28.04115623317153, kd: 0.17388492197815414}
      stance_knee: {kp: 39.635088393319165, kd: 1.2825018900363956}
      swing_knee: {kp: 2.7749715271785544, kd: 0.09212652304947914}
      stance_ankle: {kp: 34.46903646952867, kd: 0.4023006362508853}
      swing_ankle: {kp: 6.75630001555075, kd: 0.4509799289815755}
      hip_adduction: {kp: 15.52948359167267, kd: 1.0507258214385142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035820024911812826, phi_a_st: -0.18127438351275194, dphi_b: -0.02770867870309446, dphi_k_st: 0.053312844651603825, dphi_k_sw: -0.0024981445535533497, dphi_a_st: 0.002861301730538882, bias: -0.4749184655483185}
      inter_leg: {phi_t_st: -0.03218790667312778, phi_il: -0.032121932385492956, phi_k_st: 0.06849815075408403, phi_k_sw: -0.20446215607455515, phi_a_st: 0.0659472465783788, dphi_il: -0.198766064453314, bias: 0.5359110587007054}
      stance_knee: {phi_k_st: -0.0014271265710829283, dphi_k_st: 0.09495487288102376, bias: 0.0846769556613284}
      swing_knee: {phi_k_sw: 0.09218301323669892, dphi_k_sw: 0.02207065892315325, bias: -0.12708008043426747}
      stance_ankle: {phi_b: -0.05060695275051767, phi_k_st: 0.020968228106779205, phi_a_st: 0.036619292396379455, phi_a_sw: 0.12465795528125191, dphi_t_st: -0.05509539619719679, dphi_il: -0.02871694694358846, dphi_k_st: -0.006302545231312433, dphi_a_st: 0.028112179613043877, dphi_a_sw: -0.00720366051762885, bias: -0.5611995933826485}
      swing_ankle: {phi_a_sw: -0.04485531539980465, dphi_a_sw: -0.0949658813597323, bias: 0.05636926039909499}
      hip_adduction: {phi_a_st: 0.15826621219466303, dphi_a_st: 0.01090549362864688, phi_roll: -0.003980186879299715, phi_yaw: -0.11041974567789256, phi_add: 0.08699985945093439, dphi_roll: 0.15993351399984632, dphi_yaw: 0.04965895445217901, dphi_add: -0.10018089017632759, bias: 0.20663776353269522}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344544975391805, inter_leg: 0.9991173370697323, stance_knee: 1.0473235777987189, swing_knee: 0.8408951220275638, stance_ankle: 1.0102512404330346, swing_ankle: 0.98066707074581, hip_adduction: 0.9741922623349434}
    pd_gains:
      upper_body: {kp: 36.871669747749166, kd: 1.154445862167022}
      inter_leg: {kp: 28.058728834853483, kd: 0.23414084205771626}
      stance_knee: {kp: 39.65130329115027, kd: 1.2808687856134762}
      swing_knee: {kp: 2.749359097602236, kd: 0.08198737417288592}
      stance_ankle: {kp: 34.47642456657267, kd: 0.46251232984182317}
      swing_ankle: {kp: 6.814528023767654, kd: 0.45978826778247694}
      hip_adduction: {kp: 15.517756190805741, kd: 1.037447087808871}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02511292069862196, phi_a_st: -0.18471184537556257, dphi_b: -0.043434781580153084, dphi_k_st: 0.0674078214346806, dphi_k_sw: -0.03505367959252433, dphi_a_st: -0.01273347234308172, bias: -0.4782878392174392}
      inter_leg: {phi_t_st: -0.061068280031289425, phi_il: 0.031089840146452996, phi_k_st: 0.05376978776097102, phi_k_sw: -0.15213426388232876, phi_a_st: 0.011640811043207357, dphi_il: -0.16749797823062526, bias: 0.5075324889424935}
      stance_knee: {phi_k_st: -0.0020444905145478656, dphi_k_st: 0.08649915764867959, bias: 0.06144997833386856}
      swing_knee: {phi_k_sw: 0.06388290505815784, dphi_k_sw: 0.014951823720049655, bias: -0.13662667566142359}
      stance_ankle: {phi_b: -0.04014266651582039, phi_k_st: -0.000835094573202601, phi_a_st: 0.04423059819281481, phi_a_sw: 0.13324751730932805, dphi_t_st: -0.07682333607826038, dphi_il: -0.0140682742545581, dphi_k_st: 0.03456736666672021, dphi_a_st: -0.018081336912413593, dphi_a_sw: -0.008320428181735002, bias: -0.5359865051732198}
      swing_ankle: {phi_a_sw: 0.0010421476152874276, dphi_a_sw: -0.09838269856187691, bias: 0.05410207044611776}
      hip_adduction: {phi_a_st: 0.1403092576534844, dphi_a_st: -0.037662954706512, phi_roll: 0.011763765101580117, phi_yaw: -0.10825439511516985, phi_add: 0.11974476633726516, dphi_roll: 0.1193794570862643, dphi_yaw: 0.07774168382121063, dphi_add: -0.08915471256644608, bias: 0.2257670374015925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166692827477043, inter_leg: 1.003160149221291, stance_knee: 1.0207955000038658, swing_knee: 0.8148598065363319, stance_ankle: 1.0376603372755813, swing_ankle: 0.9913670559449426, hip_adduction: 0.9570771448544237}
    pd_gains:
      upper_body: {kp: 36.86870097192841, kd: 1.1345178778424478}
      inter_leg: {kp: 28.057641544311277, kd: 0.20866553163384013}
      stance_knee: {kp: 39.61726540304433, kd: 1.2512161185250084}
      swing_knee: {kp: 2.7658910828265366, kd: 0.09263408436144965}
      stance_ankle: {kp: 34.46868105729411, kd: 0.4112586352213478}
      swing_ankle: {kp: 6.799503919156544, kd: 0.42997975057828874}
      hip_adduction: {kp: 15.530812061817132, kd: 1.0572663338278803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041251190425405815, phi_a_st: -0.16447833051599134, dphi_b: -0.01956908743907797, dphi_k_st: 0.05350295666303926, dphi_k_sw: -0.04285584913322907, dphi_a_st: 0.002412594623411743, bias: -0.4816071475316141}
      inter_leg: {phi_t_st: -0.04558493811087292, phi_il: 0.04199181799160061, phi_k_st: 0.061460896725738734, phi_k_sw: -0.2070647623202911, phi_a_st: 0.05629488941657113, dphi_il: -0.1884400733114122, bias: 0.49869440203903564}
      stance_knee: {phi_k_st: -0.010557898149787106, dphi_k_st: 0.10591528216237246, bias: 0.07746065867603348}
      swing_knee: {phi_k_sw: 0.08946142068810753, dphi_k_sw: 0.06305343637142083, bias: -0.14501976697071609}
      stance_ankle: {phi_b: -0.029989615645827486, phi_k_st: 0.01859822889697158, phi_a_st: 0.02318089201568366, phi_a_sw: 0.107126121235206, dphi_t_st: -0.09271079597770994, dphi_il: -0.03565455598962264, dphi_k_st: 0.02575910381756133, dphi_a_st: 0.011871976310961596, dphi_a_sw: -0.008560763120303329, bias: -0.5790256885765978}
      swing_ankle: {phi_a_sw: -0.06725824160814968, dphi_a_sw: -0.04449948581448946, bias: 0.05834979054792283}
      hip_adduction: {phi_a_st: 0.1322958831897604, dphi_a_st: -0.006725579804655107, phi_roll: 0.003629379201166922, phi_yaw: -0.10644647043697748, phi_add: 0.12932800727535093, dphi_roll: 0.16734636297590705, dphi_yaw: 0.039963590305447744, dphi_add: -0.06455413510603862, bias: 0.2331546183416594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0073299138113634, inter_leg: 1.0206963030051641, stance_knee: 1.0278948811178144, swing_knee: 0.8237710225891378, stance_ankle: 1.0367464315339898, swing_ankle: 1.0115533046496, hip_adduction: 0.9691605276220577}
    pd_gains:
      upper_body: {kp: 36.860395497745735, kd: 1.131910920692164}
      inter_leg: {kp: 28.026474446707525, kd: 0.19357113323949016}
      stance_knee: {kp: 39.613618139981455, kd: 1.3089872832007274}
      swing_knee: {kp: 2.7701617933999674, kd: 0.08373116877692051}
      stance_ankle: {kp: 34.47325233429459, kd: 0.3968860732670813}
      swing_ankle: {kp: 6.794706722016453, kd: 0.4278317152955482}
      hip_adduction: {kp: 15.521396544554493, kd: 1.0541839031774585}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040687414541, phi_a_st: -0.17340043721835183, dphi_b: -0.04499290155990441, dphi_k_st: 0.053774790573875304, dphi_k_sw: -0.004183784349116596, dphi_a_st: 0.005041594598328007, bias: -0.47918154883079533}
      inter_leg: {phi_t_st: -0.038779292300330837, phi_il: 0.054179815257527034, phi_k_st: 0.06848166662527586, phi_k_sw: -0.1346491254669605, phi_a_st: 0.07680330408538152, dphi_il: -0.1878799847303593, bias: 0.501475267874671}
      stance_knee: {phi_k_st: -0.012489797227357602, dphi_k_st: 0.11027893715696113, bias: 0.07440777113035124}
      swing_knee: {phi_k_sw: 0.08182736976108841, dphi_k_sw: 0.05784181906467374, bias: -0.12730625970868248}
      stance_ankle: {phi_b: -0.032873176031318216, phi_k_st: 0.013470954431740286, phi_a_st: 0.03521420078881893, phi_a_sw: 0.1203396153801338, dphi_t_st: -0.07963694002140911, dphi_il: -0.022665198174239082, dphi_k_st: 0.04117545766463404, dphi_a_st: 0.021330966217256577, dphi_a_sw: 0.008311453324672698, bias: -0.576891083400786}
      swing_ankle: {phi_a_sw: -0.05768319563290891, dphi_a_sw: -0.05139847157986235, bias: 0.06170902565703681}
      hip_adduction: {phi_a_st: 0.13499130848865906, dphi_a_st: -0.015713958112594243, phi_roll: 0.008892110393822072, phi_yaw: -0.10522000443870495, phi_add: 0.1302582619407564, dphi_roll: 0.15512665533927533, dphi_yaw: 0.039168892595253385, dphi_add: -0.0690042154805619, bias: 0.2206282590179149}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147037071788554, inter_leg: 1.0078099875661317, stance_knee: 1.03974496164731, swing_knee: 0.8760066177680633, stance_ankle: 1.04028194214456, swing_ankle: 0.9789921650510297, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.86859941940945, kd: 1.0794956977137597}
      inter_leg: {kp: 28.051084722264022, kd: 0.19880441692860162}
      stance_knee: {kp: 39.631766439868606, kd: 1.2569741476719323}
      swing_knee: {kp: 2.7565469555214364, kd: 0.09363346137138764}
      stance_ankle: {kp: 34.46929534626565, kd: 0.3918998674349315}
      swing_ankle: {kp: 6.747045726507581, kd: 0.46411560358811454}
      hip_adduction: {kp: 15.528047347507439, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038426347438214055, phi_a_st: -0.18219853309468234, dphi_b: -0.0218380359526157, dphi_k_st: 0.05127617158465689, dphi_k_sw: -0.04107887391011798, dphi_a_st: -0.00813114799163919, bias: -0.4782905305084668}
      inter_leg: {phi_t_st: -0.039376580991870976, phi_il: -0.021283883391339263, phi_k_st: 0.06848661960526321, phi_k_sw: -0.20391450003412712, phi_a_st: 0.05584893889671205, dphi_il: -0.18576991703541956, bias: 0.5311109817572943}
      stance_knee: {phi_k_st: -0.0059816997792471824, dphi_k_st: 0.09189659386510285, bias: 0.06443775578773127}
      swing_knee: {phi_k_sw: 0.09863055969420013, dphi_k_sw: 0.015005680722778691, bias: -0.14029096288269674}
      stance_ankle: {phi_b: -0.038487639174898544, phi_k_st: 0.02551084017459579, phi_a_st: 0.057130080194535506, phi_a_sw: 0.1240050171065708, dphi_t_st: -0.04619280367546995, dphi_il: -0.009518806701057377, dphi_k_st: 0.009055352793452749, dphi_a_st: -0.012303487500017266, dphi_a_sw: 0.0018739120073845055, bias: -0.5354539290033337}
      swing_ankle: {phi_a_sw: -0.0749866844957206, dphi_a_sw: -0.08599602591137882, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.14944355329921324, dphi_a_st: 0.017890065974068493, phi_roll: -0.0012028978505706008, phi_yaw: -0.10436826706420704, phi_add: 0.12906267047785747, dphi_roll: 0.14465411187182056, dphi_yaw: 0.046775164952046776, dphi_add: -0.09417630340547414, bias: 0.2190190343989999}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9092200936594297, inter_leg: 0.9936514139701684, stance_knee: 0.9999523521407622, swing_knee: 0.8988658294578851, stance_ankle: 1.0104307930611496, swing_ankle: 0.9526338281677615, hip_adduction: 0.957997986219529}
    pd_gains:
      upper_body: {kp: 36.891219989163275, kd: 1.0784331512998595}
      inter_leg: {kp: 28.049430853898073, kd: 0.1934459159756406}
      stance_knee: {kp: 39.67152464292421, kd: 1.279404557335706}
      swing_knee: {kp: 2.754245092470431, kd: 0.09666979113482187}
      stance_ankle: {kp: 34.46398572240696, kd: 0.3714138502783694}
      swing_ankle: {kp: 6.806206091806462, kd: 0.4542917478116874}
      hip_adduction: {kp: 15.532567673909634, kd: 1.0539902428707992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02821635623745688, phi_a_st: -0.1900702590624475, dphi_b: -0.03305701309346467, dphi_k_st: 0.04343118328975551, dphi_k_sw: -0.04424967609342172, dphi_a_st: -0.005890938696844612, bias: -0.46313916847230774}
      inter_leg: {phi_t_st: -0.038175684350351805, phi_il: -0.026643787031706646, phi_k_st: 0.054623546965900376, phi_k_sw: -0.18334386159829097, phi_a_st: 0.07094999685575051, dphi_il: -0.20208188695560558, bias: 0.5335520606951089}
      stance_knee: {phi_k_st: -0.015151334980760033, dphi_k_st: 0.09999596377013688, bias: 0.06765223903364655}
      swing_knee: {phi_k_sw: 0.0681574423759949, dphi_k_sw: 0.01848240133187045, bias: -0.12555347854896165}
      stance_ankle: {phi_b: -0.04270416992812653, phi_k_st: 0.011245153570044325, phi_a_st: 0.06465225158024147, phi_a_sw: 0.09859068381398425, dphi_t_st: -0.041180397353246495, dphi_il: -0.03708623508712128, dphi_k_st: 0.020501371678317594, dphi_a_st: 0.02686647111407474, dphi_a_sw: -0.00432187453899408, bias: -0.5269800364290415}
      swing_ankle: {phi_a_sw: 0.01733986771328786, dphi_a_sw: -0.09073853557042838, bias: 0.06951306611310469}
      hip_adduction: {phi_a_st: 0.14984655978090983, dphi_a_st: 0.012130372133181473, phi_roll: -0.008908896752503294, phi_yaw: -0.11089545295004348, phi_add: 0.08948153728506611, dphi_roll: 0.15277281518007726, dphi_yaw: 0.054799836328156985, dphi_add: -0.08052562887776199, bias: 0.2264805174385843}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.011221932993572, inter_leg: 1.0025522517488292, stance_knee: 0.9856047905622416, swing_knee: 0.8406124638000972, stance_ankle: 1.0378382954346643, swing_ankle: 1.0210618423859932, hip_adduction: 0.9843567574165315}
    pd_gains:
      upper_body: {kp: 36.86206721014528, kd: 1.105835384101636}
      inter_leg: {kp: 28.040922147892893, kd: 0.20733070928643452}
      stance_knee: {kp: 39.64089731258109, kd: 1.291252849444539}
      swing_knee: {kp: 2.7780586215901377, kd: 0.09445933121757429}
      stance_ankle: {kp: 34.463228246647596, kd: 0.45854797805720926}
      swing_ankle: {kp: 6.766672540396118, kd: 0.450891823197031}
      hip_adduction: {kp: 15.53270034612341, kd: 1.04403682533963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052652548586094326, phi_a_st: -0.16130480202990302, dphi_b: -0.040045024681060686, dphi_k_st: 0.07224663060876615, dphi_k_sw: -0.00013394512645146855, dphi_a_st: -0.012115666166560173, bias: -0.46662248263211525}
      inter_leg: {phi_t_st: -0.031618004243621815, phi_il: 0.04390431487138856, phi_k_st: 0.05652532631679167, phi_k_sw: -0.15477564285443982, phi_a_st: 0.05175331608318438, dphi_il: -0.15562648164458168, bias: 0.5048689082258923}
      stance_knee: {phi_k_st: -0.0004802788700833654, dphi_k_st: 0.08783669419192658, bias: 0.0750769582809537}
      swing_knee: {phi_k_sw: 0.10210604705494658, dphi_k_sw: 0.011661399606584431, bias: -0.13111488738394947}
      stance_ankle: {phi_b: -0.02285801198700289, phi_k_st: 0.02058896965944779, phi_a_st: 0.04498813725057602, phi_a_sw: 0.1027512723232581, dphi_t_st: -0.06377576022872794, dphi_il: -0.027250810484596398, dphi_k_st: 0.04208197968648345, dphi_a_st: -0.003114105827258868, dphi_a_sw: 0.0060571159382250585, bias: -0.5764722083612137}
      swing_ankle: {phi_a_sw: -0.04537272246182347, dphi_a_sw: -0.05685265301127454, bias: 0.0700423112740136}
      hip_adduction: {phi_a_st: 0.15890917771425173, dphi_a_st: -0.014918796008101668, phi_roll: 0.018005567950166987, phi_yaw: -0.11608190456338384, phi_add: 0.09712065762223407, dphi_roll: 0.1601393180781541, dphi_yaw: 0.03100184719328251, dphi_add: -0.11605068163175081, bias: 0.21551845520562762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211730618538708, inter_leg: 1.0019587789781637, stance_knee: 1.0451565072780522, swing_knee: 0.8920884438860913, stance_ankle: 1.0220833662604196, swing_ankle: 0.9655728314783875, hip_adduction: 0.9490404898100869}
    pd_gains:
      upper_body: {kp: 36.865164841468875, kd: 1.087021126314847}
      inter_leg: {kp: 28.059374553642957, kd: 0.19183747692557665}
      stance_knee: {kp: 39.62832408091088, kd: 1.279726786556911}
      swing_knee: {kp: 2.759043255929205, kd: 0.09804622536240441}
      stance_ankle: {kp: 34.466164794097445, kd: 0.38442156563519925}
      swing_ankle: {kp: 6.781471945887106, kd: 0.4276462807488682}
      hip_adduction: {kp: 15.528836348677409, kd: 1.0562833810713474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03519504744546274, phi_a_st: -0.19351799271119252, dphi_b: -0.04815360620281707, dphi_k_st: 0.05808452286687519, dphi_k_sw: -0.030814288191803985, dphi_a_st: -0.0067794545606594285, bias: -0.46280419568167447}
      inter_leg: {phi_t_st: -0.05517738435579855, phi_il: 0.038845237461741094, phi_k_st: 0.0668005226657612, phi_k_sw: -0.11672197208397099, phi_a_st: 0.0736959984310446, dphi_il: -0.17477706369222173, bias: 0.539246346275104}
      stance_knee: {phi_k_st: -0.0043697418182535, dphi_k_st: 0.07285457072610547, bias: 0.08151759739818602}
      swing_knee: {phi_k_sw: 0.08662369945028425, dphi_k_sw: 0.06685547415679015, bias: -0.12444170752879886}
      stance_ankle: {phi_b: -0.02039232712769282, phi_k_st: 0.0007247916813403147, phi_a_st: 0.06524143938690093, phi_a_sw: 0.09256160050488449, dphi_t_st: -0.052800668969006884, dphi_il: -0.018133791042678475, dphi_k_st: 0.0226222525003557, dphi_a_st: 0.020146309988226436, dphi_a_sw: -0.00926710241636668, bias: -0.5284042314714749}
      swing_ankle: {phi_a_sw: 0.014434614870417438, dphi_a_sw: -0.10271548764294659, bias: 0.06179646799066287}
      hip_adduction: {phi_a_st: 0.15303388280753868, dphi_a_st: 0.01916340957343633, phi_roll: 0.028737785083915487, phi_yaw: -0.10827386507625947, phi_add: 0.10695265512161761, dphi_roll: 0.14600321337905878, dphi_yaw: 0.04096467576602553, dphi_add: -0.08578130350448473, bias: 0.2319472190403529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247540813642372, inter_leg: 1.0052768646654249, stance_knee: 1.003667366169983, swing_knee: 0.8882757539614915, stance_ankle: 1.0193799457030086, swing_ankle: 0.9738120954638757, hip_adduction: 0.9676591774044697}
    pd_gains:
      upper_body: {kp: 36.87509336500973, kd: 1.1292303052528256}
      inter_leg: {kp: 28.05754689624977, kd: 0.16062414371120345}
      stance_knee: {kp: 39.635270093335855, kd: 1.2706487856076905}
      swing_knee: {kp: 2.7737703725786176, kd: 0.08089091179289647}
      stance_ankle: {kp: 34.46681484272453, kd: 0.3724458548598459}
      swing_ankle: {kp: 6.758025947673075, kd: 0.4397021093238456}
      hip_adduction: {kp: 15.525112431706138, kd: 1.0448619806729433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033695563276259895, phi_a_st: -0.17905845568844617, dphi_b: -0.027174313655055182, dphi_k_st: 0.06291508600429832, dphi_k_sw: -0.02636510463508395, dphi_a_st: 0.00821142860531034, bias: -0.47796933301269895}
      inter_leg: {phi_t_st: -0.043709452208278265, phi_il: -0.024080650409411673, phi_k_st: 0.06676872758667335, phi_k_sw: -0.20554432807079787, phi_a_st: 0.05913529960645999, dphi_il: -0.1609920399919029, bias: 0.5462625393248903}
      stance_knee: {phi_k_st: -0.008342897387698167, dphi_k_st: 0.0800274472671284, bias: 0.07170758545120495}
      swing_knee: {phi_k_sw: 0.08992577954948158, dphi_k_sw: 0.018093508725196408, bias: -0.12230010773484962}
      stance_ankle: {phi_b: -0.04621670105587135, phi_k_st: -0.0103493602538805, phi_a_st: 0.0567552107354344, phi_a_sw: 0.10644423181293342, dphi_t_st: -0.052876846350971084, dphi_il: -0.012032523456593112, dphi_k_st: 0.02646086745036281, dphi_a_st: -0.024547160542125093, dphi_a_sw: -0.0007800465793616086, bias: -0.5333775067294436}
      swing_ankle: {phi_a_sw: 0.016027575253895757, dphi_a_sw: -0.10161558318843016, bias: 0.05455942944081572}
      hip_adduction: {phi_a_st: 0.15524397896075054, dphi_a_st: 0.01922116368881363, phi_roll: 0.0014128655805938882, phi_yaw: -0.10537577940285486, phi_add: 0.07248201096670814, dphi_roll: 0.14010313476943684, dphi_yaw: 0.05422157684802149, dphi_add: -0.08570485842924831, bias: 0.23712558669828543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0100921963891707, inter_leg: 1.0043614593384151, stance_knee: 1.0094726264979748, swing_knee: 0.8344713790360216, stance_ankle: 1.0321937969862003, swing_ankle: 0.996253709913333, hip_adduction: 0.979956489501558}
    pd_gains:
      upper_body: {kp: 36.87193428662858, kd: 1.1272356030721853}
      inter_leg: {kp: 28.02794034515809, kd: 0.18402737828286603}
      stance_knee: {kp: 39.63845882933172, kd: 1.28224144615491}
      swing_knee: {kp: 2.756208415945699, kd: 0.1030979931444692}
      stance_ankle: {kp: 34.463115667515595, kd: 0.3796561319116374}
      swing_ankle: {kp: 6.781547005471619, kd: 0.4518602435035937}
      hip_adduction: {kp: 15.544756026502618, kd: 1.0347496366957365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04113795740582622, phi_a_st: -0.19020231997121625, dphi_b: -0.04510895286287954, dphi_k_st: 0.05896954408946745, dphi_k_sw: 0.002713252325595253, dphi_a_st: -0.019938519580674365, bias: -0.47620456580427806}
      inter_leg: {phi_t_st: -0.032723993017264544, phi_il: 0.04415450972008747, phi_k_st: 0.056824817265469535, phi_k_sw: -0.15278133561451612, phi_a_st: 0.07776938696863071, dphi_il: -0.14878280699582164, bias: 0.5050984904335089}
      stance_knee: {phi_k_st: -0.00037810986896481434, dphi_k_st: 0.08779964342553533, bias: 0.08488685021778153}
      swing_knee: {phi_k_sw: 0.0925812782426074, dphi_k_sw: 0.0420139577732332, bias: -0.1182540743856449}
      stance_ankle: {phi_b: -0.026039637617660018, phi_k_st: 0.02449295167044958, phi_a_st: 0.04677969817917206, phi_a_sw: 0.11391707128695046, dphi_t_st: -0.06240361910002517, dphi_il: -0.032755267847062106, dphi_k_st: 0.031679345563067354, dphi_a_st: 0.0014155585213746773, dphi_a_sw: 0.014825067052377405, bias: -0.5779072415936631}
      swing_ankle: {phi_a_sw: 0.01291584220571228, dphi_a_sw: -0.07164515450309294, bias: 0.07110031827861497}
      hip_adduction: {phi_a_st: 0.15335074730354065, dphi_a_st: -0.015038471946393538, phi_roll: 0.0019526111936784137, phi_yaw: -0.09163138075102269, phi_add: 0.07558186052443482, dphi_roll: 0.10379303323947273, dphi_yaw: 0.04209347192439193, dphi_add: -0.061165023268586305, bias: 0.21507136497894416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9293451421390455, inter_leg: 0.9827204432234341, stance_knee: 0.9918965851129613, swing_knee: 0.87755495177689, stance_ankle: 1.0302261560218684, swing_ankle: 0.9983639387834436, hip_adduction: 0.9724132708265963}
    pd_gains:
      upper_body: {kp: 36.893290654430544, kd: 1.1170124547265265}
      inter_leg: {kp: 28.04370413164304, kd: 0.19440822319093037}
      stance_knee: {kp: 39.62902226621084, kd: 1.3139716692511778}
      swing_knee: {kp: 2.7648361606099447, kd: 0.09555816662004557}
      stance_ankle: {kp: 34.46632921966475, kd: 0.37990025324324006}
      swing_ankle: {kp: 6.794790382130501, kd: 0.4334802676070372}
      hip_adduction: {kp: 15.528517795854412, kd: 1.0525575857961975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039292838532725756, phi_a_st: -0.1794480767671487, dphi_b: -0.035246764791340604, dphi_k_st: 0.05824519158692574, dphi_k_sw: -0.02562519030416414, dphi_a_st: -0.002509125561212379, bias: -0.4704683416258781}
      inter_leg: {phi_t_st: -0.04528502446809331, phi_il: -0.03808893940420543, phi_k_st: 0.049628588271925816, phi_k_sw: -0.18529827016890338, phi_a_st: 0.0785701182246911, dphi_il: -0.196647419875481, bias: 0.5437298136523908}
      stance_knee: {phi_k_st: -0.021950900153539628, dphi_k_st: 0.09801574821502886, bias: 0.0715297617906191}
      swing_knee: {phi_k_sw: 0.08531499582520229, dphi_k_sw: 0.05315696404466499, bias: -0.13102813803418428}
      stance_ankle: {phi_b: -0.03660162169744069, phi_k_st: 0.011022616943821614, phi_a_st: 0.04833099675124382, phi_a_sw: 0.11953022982190845, dphi_t_st: -0.04766074749510261, dphi_il: -0.026840519901112966, dphi_k_st: 0.029422892602760105, dphi_a_st: 0.008699749167246654, dphi_a_sw: -0.008168832425033043, bias: -0.53100924479468}
      swing_ankle: {phi_a_sw: 0.008593890172866122, dphi_a_sw: -0.10782740698469878, bias: 0.063680232196504}
      hip_adduction: {phi_a_st: 0.1461429438365597, dphi_a_st: 0.01624691513120973, phi_roll: -0.003433836420571458, phi_yaw: -0.11745816750314818, phi_add: 0.08005443457746597, dphi_roll: 0.13995303441922458, dphi_yaw: 0.044179069096733366, dphi_add: -0.07797694984180038, bias: 0.2009250099260022}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149153901834525, inter_leg: 0.9964294397164196, stance_knee: 1.0249344777920255, swing_knee: 0.883618067543125, stance_ankle: 1.060526346370264, swing_ankle: 1.0023769444824195, hip_adduction: 0.9701400676037136}
    pd_gains:
      upper_body: {kp: 36.89588810769394, kd: 1.0864337749210944}
      inter_leg: {kp: 28.048140677222406, kd: 0.22082209918545556}
      stance_knee: {kp: 39.654393382504296, kd: 1.313775219937113}
      swing_knee: {kp: 2.7498100288538505, kd: 0.1042873428905915}
      stance_ankle: {kp: 34.46040984702261, kd: 0.38513389234786577}
      swing_ankle: {kp: 6.749120598464184, kd: 0.44158944224231617}
      hip_adduction: {kp: 15.489212684364809, kd: 1.044907675425473}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03253583680953765, phi_a_st: -0.20465141419226074, dphi_b: -0.034113909662989474, dphi_k_st: 0.08057115905340251, dphi_k_sw: -0.035313064880913764, dphi_a_st: -0.0035218930127201204, bias: -0.464754023635064}
      inter_leg: {phi_t_st: -0.06134632693481433, phi_il: -0.03905904464731974, phi_k_st: 0.042538071912296894, phi_k_sw: -0.11862432473819864, phi_a_st: 0.024105569338354674, dphi_il: -0.14883727914271513, bias: 0.4950772514927183}
      stance_knee: {phi_k_st: 0.006588494847229592, dphi_k_st: 0.09547346547023422, bias: 0.056824358262091555}
      swing_knee: {phi_k_sw: 0.09708549133500298, dphi_k_sw: 0.01997944513963439, bias: -0.14006374021794585}
      stance_ankle: {phi_b: -0.04563751369684116, phi_k_st: 0.015574411712999824, phi_a_st: 0.03843265312966229, phi_a_sw: 0.11127281882856704, dphi_t_st: -0.039509390645086136, dphi_il: -0.03566840273907399, dphi_k_st: 0.0017996135248815898, dphi_a_st: 0.02493239580778416, dphi_a_sw: 0.004676607371326434, bias: -0.536755296426738}
      swing_ankle: {phi_a_sw: -0.07616390467297443, dphi_a_sw: -0.08759714280790623, bias: 0.0520745876355542}
      hip_adduction: {phi_a_st: 0.14381559695258564, dphi_a_st: -0.11230943107503834, phi_roll: -0.0038705232425374414, phi_yaw: -0.10914499782396396, phi_add: 0.08730576289401219, dphi_roll: 0.11871695388483787, dphi_yaw: 0.05112841360660257, dphi_add: -0.10736915238180106, bias: 0.23593832249712735}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0012321268207036, inter_leg: 0.9971237054756995, stance_knee: 1.0493009643545175, swing_knee: 0.8246960404840253, stance_ankle: 1.015585494816073, swing_ankle: 0.9710522592596622, hip_adduction: 0.9494570838207759}
    pd_gains:
      upper_body: {kp: 36.891291219655955, kd: 1.1216832126821756}
      inter_leg: {kp: 28.04768142678672, kd: 0.18889094855989613}
      stance_knee: {kp: 39.63903791219712, kd: 1.2753850787500818}
      swing_knee: {kp: 2.761432313998102, kd: 0.09023032710243725}
      stance_ankle: {kp: 34.477937229697154, kd: 0.3715803870893461}
      swing_ankle: {kp: 6.7894576266680335, kd: 0.44668693977254786}
      hip_adduction: {kp: 15.532997487098168, kd: 1.0526437036824177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0462704306570852, phi_a_st: -0.19172421015842864, dphi_b: -0.026176042890223024, dphi_k_st: 0.060464963597268974, dphi_k_sw: -0.03157436936921595, dphi_a_st: 0.005020674298913264, bias: -0.4689460282259712}
      inter_leg: {phi_t_st: -0.03420823055322992, phi_il: -0.02420229459254581, phi_k_st: 0.05942028303024413, phi_k_sw: -0.1728099303360328, phi_a_st: 0.03127867568052731, dphi_il: -0.1822229652390621, bias: 0.5368218699579285}
      stance_knee: {phi_k_st: -0.019813670144193822, dphi_k_st: 0.0997069659293175, bias: 0.08196600177806922}
      swing_knee: {phi_k_sw: 0.07607675577784247, dphi_k_sw: -0.0005254376327560174, bias: -0.13995523747710098}
      stance_ankle: {phi_b: -0.04696469986057761, phi_k_st: 0.018566471326819496, phi_a_st: 0.03513944267050082, phi_a_sw: 0.10061292843604047, dphi_t_st: -0.06843671656875625, dphi_il: -0.028076617568467053, dphi_k_st: 0.02793359857631005, dphi_a_st: 0.0006548643201163377, dphi_a_sw: 0.004697269975698224, bias: -0.539751762510666}
      swing_ankle: {phi_a_sw: -0.044249155717104346, dphi_a_sw: -0.09749387265926358, bias: 0.06964943166358199}
      hip_adduction: {phi_a_st: 0.16336167051547293, dphi_a_st: -0.007061671058342033, phi_roll: 0.04215690178495417, phi_yaw: -0.10369429775816208, phi_add: 0.09024176602295078, dphi_roll: 0.1586516521443488, dphi_yaw: 0.062326065326536687, dphi_add: -0.07397993119288192, bias: 0.21336439754674136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9065580081491486, inter_leg: 0.9840028177384349, stance_knee: 0.9866315352950638, swing_knee: 0.8760066177680633, stance_ankle: 1.022708042210679, swing_ankle: 1.003931125111295, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.86859941940945, kd: 1.0794956977137597}
      inter_leg: {kp: 28.049915277216012, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2690298879963777}
      swing_knee: {kp: 2.7565469555214364, kd: 0.10365341596607253}
      stance_ankle: {kp: 34.4756286460436, kd: 0.44310321830171195}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.46411560358811454}
      hip_adduction: {kp: 15.502482831029635, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05228418823509266, phi_a_st: -0.19888744896711702, dphi_b: -0.03237766405367959, dphi_k_st: 0.05127617158465689, dphi_k_sw: -0.010385030844770755, dphi_a_st: -0.00813114799163919, bias: -0.4782905305084668}
      inter_leg: {phi_t_st: -0.034427806595675764, phi_il: -0.03166582534036995, phi_k_st: 0.05867597446425923, phi_k_sw: -0.15474987400078283, phi_a_st: 0.018968511659326986, dphi_il: -0.18576991703541956, bias: 0.5311109817572943}
      stance_knee: {phi_k_st: -0.0059816997792471824, dphi_k_st: 0.09189659386510285, bias: 0.09104419431002733}
      swing_knee: {phi_k_sw: 0.09863055969420013, dphi_k_sw: 0.015005680722778691, bias: -0.12418070471853526}
      stance_ankle: {phi_b: -0.05095115077175695, phi_k_st: -0.011573270571003956, phi_a_st: 0.037371135421166934, phi_a_sw: 0.12689424034679836, dphi_t_st: -0.04820998404783656, dphi_il: -0.04019434157241833, dphi_k_st: 0.024073872382873524, dphi_a_st: 0.012558904437553342, dphi_a_sw: 0.0018739120073845055, bias: -0.5382420021388721}
      swing_ankle: {phi_a_sw: -0.006953531828088068, dphi_a_sw: -0.09810819117165201, bias: 0.07093369439070836}
      hip_adduction: {phi_a_st: 0.15428748808016793, dphi_a_st: -0.037286499778669956, phi_roll: -0.012028507342638948, phi_yaw: -0.10334389472009128, phi_add: 0.10156614954294875, dphi_roll: 0.14465411187182056, dphi_yaw: 0.05632323567323281, dphi_add: -0.0911603507517882, bias: 0.2190190343989999}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9914564440449539, inter_leg: 0.9959879706963962, stance_knee: 1.003028976935248, swing_knee: 0.8256685626062407, stance_ankle: 1.0271856348817134, swing_ankle: 1.0107961020479839, hip_adduction: 1.0105195843089574}
    pd_gains:
      upper_body: {kp: 36.8736576906716, kd: 1.1276592931288218}
      inter_leg: {kp: 28.02500299386607, kd: 0.20932811339159846}
      stance_knee: {kp: 39.638847790595065, kd: 1.285579137767707}
      swing_knee: {kp: 2.759620759789809, kd: 0.10336822248288656}
      stance_ankle: {kp: 34.473527624584385, kd: 0.3776947306552828}
      swing_ankle: {kp: 6.771827430950416, kd: 0.4473314627631561}
      hip_adduction: {kp: 15.54221496810508, kd: 1.0602567111879997}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03143372745240636, phi_a_st: -0.17662355003872207, dphi_b: -0.042368912524155124, dphi_k_st: 0.05478764502372819, dphi_k_sw: -0.001991613467422416, dphi_a_st: -0.0009066152056751734, bias: -0.468762782967476}
      inter_leg: {phi_t_st: -0.041434726593449746, phi_il: -0.026575847865511867, phi_k_st: 0.04876588838178258, phi_k_sw: -0.1540412161250488, phi_a_st: 0.07931009248155693, dphi_il: -0.13886563487594478, bias: 0.5042215076264394}
      stance_knee: {phi_k_st: -0.013441144668020218, dphi_k_st: 0.08627664375967005, bias: 0.08617166993237417}
      swing_knee: {phi_k_sw: 0.09071214722657898, dphi_k_sw: 0.030339642877223807, bias: -0.10990458179914922}
      stance_ankle: {phi_b: -0.05172648506391173, phi_k_st: 0.021861734743271053, phi_a_st: 0.042613377260263346, phi_a_sw: 0.12870868912869193, dphi_t_st: -0.08019977153041986, dphi_il: -0.02266726320382545, dphi_k_st: -0.006094903284294868, dphi_a_st: -0.0033262299004757686, dphi_a_sw: 0.006827691114212192, bias: -0.5708099189097885}
      swing_ankle: {phi_a_sw: -0.06229857313594527, dphi_a_sw: -0.05398292727971903, bias: 0.08699212572175032}
      hip_adduction: {phi_a_st: 0.15695276313923925, dphi_a_st: -0.020890216218206217, phi_roll: 0.007695941682809411, phi_yaw: -0.10933633435511744, phi_add: 0.07419964554005772, dphi_roll: 0.1502017406115514, dphi_yaw: 0.04052867247620969, dphi_add: -0.05959284806900112, bias: 0.2095265456477531}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281105787082686, inter_leg: 0.9720646322771758, stance_knee: 1.049486301574621, swing_knee: 0.8824901326309587, stance_ankle: 1.0100963288997349, swing_ankle: 0.9736055908765482, hip_adduction: 0.951843608764009}
    pd_gains:
      upper_body: {kp: 36.86553951628012, kd: 1.0886785090837658}
      inter_leg: {kp: 28.057473988676247, kd: 0.19846187767913026}
      stance_knee: {kp: 39.67168839115434, kd: 1.2798734564056842}
      swing_knee: {kp: 2.7548266649692543, kd: 0.09666075062538797}
      stance_ankle: {kp: 34.472143427026424, kd: 0.37632210740551436}
      swing_ankle: {kp: 6.79808982750517, kd: 0.4464072651521829}
      hip_adduction: {kp: 15.525911463875097, kd: 1.0471582231796757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02941480077161274, phi_a_st: -0.18403845847432418, dphi_b: -0.04301513410857724, dphi_k_st: 0.04555466042346212, dphi_k_sw: -0.01821201987919209, dphi_a_st: -0.005326660689289447, bias: -0.4694069983283714}
      inter_leg: {phi_t_st: -0.056411315917322326, phi_il: 0.030859716947809368, phi_k_st: 0.060984109185945136, phi_k_sw: -0.18178721049143554, phi_a_st: 0.03138057436118467, dphi_il: -0.1882860437721985, bias: 0.5549847920183917}
      stance_knee: {phi_k_st: -0.012158591588315944, dphi_k_st: 0.09263931276543073, bias: 0.06753185283869151}
      swing_knee: {phi_k_sw: 0.06977986645174551, dphi_k_sw: 0.024110073900458974, bias: -0.12870948234021765}
      stance_ankle: {phi_b: -0.02865126577719332, phi_k_st: -0.020070055271476442, phi_a_st: 0.06328483074529424, phi_a_sw: 0.1316716115755951, dphi_t_st: -0.04779017122253278, dphi_il: -0.007357779446864545, dphi_k_st: 0.014684858644119753, dphi_a_st: -0.017826606680204506, dphi_a_sw: -0.006936359953769209, bias: -0.5283649574758075}
      swing_ankle: {phi_a_sw: 0.0030653814465447394, dphi_a_sw: -0.10368760677197932, bias: 0.058999027727038106}
      hip_adduction: {phi_a_st: 0.1494573852852775, dphi_a_st: 0.024566731432841375, phi_roll: 0.02523634529896472, phi_yaw: -0.1187319709279412, phi_add: 0.07289908864026591, dphi_roll: 0.14199556829626983, dphi_yaw: 0.05702155084780129, dphi_add: -0.09102981693014435, bias: 0.22705305502065956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9153742651741965, inter_leg: 0.9921742992020888, stance_knee: 1.0419798139111225, swing_knee: 0.8427255092958222, stance_ankle: 1.0409408813595502, swing_ankle: 0.9970571495088602, hip_adduction: 1.0280224904892568}
    pd_gains:
      upper_body: {kp: 36.8498533690926, kd: 1.1088295508159545}
      inter_leg: {kp: 28.048895682374194, kd: 0.2058002578640504}
      stance_knee: {kp: 39.63351926929074, kd: 1.3155624311961303}
      swing_knee: {kp: 2.761415454824988, kd: 0.11120188959113113}
      stance_ankle: {kp: 34.47421024980755, kd: 0.3753123910900085}
      swing_ankle: {kp: 6.803297215702846, kd: 0.433721858859126}
      hip_adduction: {kp: 15.48911046666847, kd: 1.0514884162972347}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03620573345168799, phi_a_st: -0.18714650188157747, dphi_b: -0.044373714640835935, dphi_k_st: 0.059671018124199456, dphi_k_sw: -0.01190567691079791, dphi_a_st: -0.013370587281334098, bias: -0.4688464220944659}
      inter_leg: {phi_t_st: -0.016626108634685343, phi_il: 0.04097075097084318, phi_k_st: 0.04713170151533969, phi_k_sw: -0.11710364001136159, phi_a_st: 0.06935744214753024, dphi_il: -0.128825291254097, bias: 0.5125760850000026}
      stance_knee: {phi_k_st: -0.015258688388257587, dphi_k_st: 0.09683321371880337, bias: 0.0638034722910076}
      swing_knee: {phi_k_sw: 0.09188062617677245, dphi_k_sw: 0.01900817275069425, bias: -0.09262390250805805}
      stance_ankle: {phi_b: -0.04124131911264769, phi_k_st: -0.008866095216754178, phi_a_st: 0.049428801059971925, phi_a_sw: 0.11243855215218897, dphi_t_st: -0.07056070003090406, dphi_il: -0.013545661508013049, dphi_k_st: 0.0012042378902681178, dphi_a_st: 0.015173737202050366, dphi_a_sw: -0.0014670864735483809, bias: -0.5420274655467587}
      swing_ankle: {phi_a_sw: -0.049613547751692084, dphi_a_sw: -0.11041401075140166, bias: 0.07533830768165907}
      hip_adduction: {phi_a_st: 0.1653349759059203, dphi_a_st: -0.03184920187035377, phi_roll: -0.004386162571445626, phi_yaw: -0.11508924077243354, phi_add: 0.10010621965157991, dphi_roll: 0.10682715799928169, dphi_yaw: 0.03299391054846439, dphi_add: -0.08088803922272028, bias: 0.2111676627653797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213596129664534, inter_leg: 0.9940929626868176, stance_knee: 1.0428800283020494, swing_knee: 0.8394343194097141, stance_ankle: 1.0344995683061409, swing_ankle: 1.0078628885461147, hip_adduction: 0.9687338035957894}
    pd_gains:
      upper_body: {kp: 36.85929598784764, kd: 1.1231853168384265}
      inter_leg: {kp: 28.035842415256802, kd: 0.21182402580117043}
      stance_knee: {kp: 39.62350044206935, kd: 1.3281617428021206}
      swing_knee: {kp: 2.7598491812774943, kd: 0.09740867094980055}
      stance_ankle: {kp: 34.50839576114341, kd: 0.37276095311171525}
      swing_ankle: {kp: 6.798148415640203, kd: 0.420128359685077}
      hip_adduction: {kp: 15.509478445655457, kd: 1.0597407763316762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03891144185049485, phi_a_st: -0.18457076090778926, dphi_b: -0.04573302028465551, dphi_k_st: 0.061763243266063014, dphi_k_sw: 0.004436284011070428, dphi_a_st: -0.002974991546394464, bias: -0.4739551596955734}
      inter_leg: {phi_t_st: -0.051518595972065116, phi_il: 0.05439226030754576, phi_k_st: 0.04863377992092201, phi_k_sw: -0.1350581542037245, phi_a_st: 0.07998493602118885, dphi_il: -0.2038418268388354, bias: 0.5301776874226133}
      stance_knee: {phi_k_st: -0.014415057507988405, dphi_k_st: 0.09918908706704153, bias: 0.0804815244217465}
      swing_knee: {phi_k_sw: 0.09681816909336999, dphi_k_sw: 0.054988752648158716, bias: -0.11761803158505868}
      stance_ankle: {phi_b: -0.04941342503411083, phi_k_st: 0.02583731487904836, phi_a_st: 0.059352286443274414, phi_a_sw: 0.07954369728020198, dphi_t_st: -0.04725348151399538, dphi_il: -0.04089272411596498, dphi_k_st: 0.027999246886256192, dphi_a_st: 0.019542707397180913, dphi_a_sw: -0.0016540187591141502, bias: -0.5332607882064633}
      swing_ankle: {phi_a_sw: -0.045486594953164906, dphi_a_sw: -0.08728552428035967, bias: 0.05726818230450025}
      hip_adduction: {phi_a_st: 0.15081027971777147, dphi_a_st: -0.017663605161742035, phi_roll: -0.012376243555492631, phi_yaw: -0.11413655226102248, phi_add: 0.08500789485754184, dphi_roll: 0.07800583985127589, dphi_yaw: 0.042473688690017955, dphi_add: -0.07254868380209648, bias: 0.20130101102363762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9976245351778438, inter_leg: 0.9938800112435482, stance_knee: 1.0082196132695276, swing_knee: 0.8316574335765733, stance_ankle: 1.038624043558051, swing_ankle: 0.942455101590605, hip_adduction: 1.005389766571682}
    pd_gains:
      upper_body: {kp: 36.865425223457606, kd: 1.1257543469556681}
      inter_leg: {kp: 28.025350479089344, kd: 0.234132568977255}
      stance_knee: {kp: 39.64761517554281, kd: 1.328928422104282}
      swing_knee: {kp: 2.7835992432717007, kd: 0.11364088034858727}
      stance_ankle: {kp: 34.485099502510025, kd: 0.46440800620552}
      swing_ankle: {kp: 6.76992701220999, kd: 0.44936863860107873}
      hip_adduction: {kp: 15.534195630221662, kd: 1.055917800999893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05905070869684252, phi_a_st: -0.16965644243343483, dphi_b: -0.02919059785657191, dphi_k_st: 0.05780783267184062, dphi_k_sw: -0.003206445574226037, dphi_a_st: -0.008658684402495264, bias: -0.4746332517658802}
      inter_leg: {phi_t_st: -0.03453011703516984, phi_il: 0.04505277577709122, phi_k_st: 0.05547777722449705, phi_k_sw: -0.14981775253486554, phi_a_st: 0.07826747503897703, dphi_il: -0.16949793083023168, bias: 0.507490144522142}
      stance_knee: {phi_k_st: -0.009053522763142948, dphi_k_st: 0.06738313290217118, bias: 0.0699281737069697}
      swing_knee: {phi_k_sw: 0.08631762159469338, dphi_k_sw: 0.034549801029952885, bias: -0.1253455725636959}
      stance_ankle: {phi_b: -0.03965422671155024, phi_k_st: 0.02782765332576531, phi_a_st: 0.06255923615824945, phi_a_sw: 0.10252631086654355, dphi_t_st: -0.0789201509694191, dphi_il: -0.027058463179746958, dphi_k_st: -0.011959701166591556, dphi_a_st: 0.012407327789114542, dphi_a_sw: 0.00909580507010614, bias: -0.5666098930220038}
      swing_ankle: {phi_a_sw: -0.0001346195394102438, dphi_a_sw: -0.09362754508176814, bias: 0.07223406964912042}
      hip_adduction: {phi_a_st: 0.13840428062076585, dphi_a_st: -0.013406589735431775, phi_roll: 0.002414925374013084, phi_yaw: -0.1112665697222324, phi_add: 0.07449343925312817, dphi_roll: 0.1552957020964092, dphi_yaw: 0.07686677133750774, dphi_add: -0.0714858589480426, bias: 0.22832564431251529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219353575440369, inter_leg: 0.981723764216287, stance_knee: 1.0439944400949512, swing_knee: 0.8781415277206317, stance_ankle: 1.0124878079400816, swing_ankle: 0.9615696566906915, hip_adduction: 1.009338868059483}
    pd_gains:
      upper_body: {kp: 36.87163283311869, kd: 1.0881573624145897}
      inter_leg: {kp: 28.058368472420682, kd: 0.21397603702228177}
      stance_knee: {kp: 39.65775064811374, kd: 1.297823322470535}
      swing_knee: {kp: 2.7487246803281744, kd: 0.08710226771845056}
      stance_ankle: {kp: 34.470756723441426, kd: 0.378138287874079}
      swing_ankle: {kp: 6.799435642068987, kd: 0.4684917291829139}
      hip_adduction: {kp: 15.528711243306816, kd: 1.0462869403561594}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03796851060499789, phi_a_st: -0.17889253029601304, dphi_b: -0.043899873148341644, dphi_k_st: 0.04926691853541955, dphi_k_sw: -0.03113381036506967, dphi_a_st: 0.004673117029516951, bias: -0.4750181906834384}
      inter_leg: {phi_t_st: -0.03598662488346142, phi_il: 0.050902916107425186, phi_k_st: 0.049070564160905744, phi_k_sw: -0.18869881127026808, phi_a_st: 0.07837115803999731, dphi_il: -0.1847259081694337, bias: 0.5231773027175768}
      stance_knee: {phi_k_st: 0.003994507403982354, dphi_k_st: 0.09058124593216037, bias: 0.08387682977163959}
      swing_knee: {phi_k_sw: 0.08233334038802369, dphi_k_sw: 0.05124821341364759, bias: -0.1217310777939247}
      stance_ankle: {phi_b: -0.03177306027862954, phi_k_st: -0.026662870656300724, phi_a_st: 0.057863086317367765, phi_a_sw: 0.09618355916128586, dphi_t_st: -0.050207162941878505, dphi_il: -0.032999667772416905, dphi_k_st: 0.03391481084880067, dphi_a_st: -0.019623327253287054, dphi_a_sw: 0.000256212452479262, bias: -0.5395934063520664}
      swing_ankle: {phi_a_sw: -0.04741855417848739, dphi_a_sw: -0.11222235127127635, bias: 0.0628308112008809}
      hip_adduction: {phi_a_st: 0.14923100505865475, dphi_a_st: 0.02354507044436179, phi_roll: -0.00791029850727315, phi_yaw: -0.11061423845596388, phi_add: 0.09032876333017525, dphi_roll: 0.12193777598908895, dphi_yaw: 0.07045080020319995, dphi_add: -0.08840681096406766, bias: 0.22232183219248816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9898047750147003, inter_leg: 0.9961852046748236, stance_knee: 1.0394110797214111, swing_knee: 0.8468410983822527, stance_ankle: 1.0158709348490447, swing_ankle: 1.0178021155941426, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.88236053569973, kd: 1.0794956977137597}
      inter_leg: {kp: 28.048970416248796, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2920859616481133}
      swing_knee: {kp: 2.769853042598732, kd: 0.09301142248475028}
      stance_ankle: {kp: 34.47479009011512, kd: 0.3918998674349315}
      swing_ankle: {kp: 6.7871527697919705, kd: 0.4607720419769808}
      hip_adduction: {kp: 15.52287142516941, kd: 1.0596475076078034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047674009075053855, phi_a_st: -0.17395122560996015, dphi_b: -0.022771632333344106, dphi_k_st: 0.05259051833366418, dphi_k_sw: -0.0270739693569943, dphi_a_st: 0.014114106064078527, bias: -0.46994550703123866}
      inter_leg: {phi_t_st: -0.051300522604550376, phi_il: 0.03676326716992756, phi_k_st: 0.05039292382781042, phi_k_sw: -0.19210857153682073, phi_a_st: 0.03685977648736139, dphi_il: -0.20644190292136755, bias: 0.5435663824128238}
      stance_knee: {phi_k_st: -0.01237803061860488, dphi_k_st: 0.09086502400223281, bias: 0.0796497114958692}
      swing_knee: {phi_k_sw: 0.09863055969420013, dphi_k_sw: 0.019557414602433907, bias: -0.12634563209963756}
      stance_ankle: {phi_b: -0.049891361025647916, phi_k_st: -0.011573270571003956, phi_a_st: 0.057130080194535506, phi_a_sw: 0.10053025099904778, dphi_t_st: -0.07081105396160543, dphi_il: -0.028456120945464264, dphi_k_st: 0.0373835872543453, dphi_a_st: 0.006500616134763592, dphi_a_sw: -0.0016239541924929714, bias: -0.5606075707073908}
      swing_ankle: {phi_a_sw: 0.002151509583331126, dphi_a_sw: -0.11416869732591958, bias: 0.057399348504142106}
      hip_adduction: {phi_a_st: 0.14859330488840725, dphi_a_st: 0.017890065974068493, phi_roll: -0.005727594376735894, phi_yaw: -0.10178649671156641, phi_add: 0.08860026996705304, dphi_roll: 0.14465411187182056, dphi_yaw: 0.0561378284012349, dphi_add: -0.09611160910349152, bias: 0.21115804400926208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9965964371018853, inter_leg: 0.9951592689758151, stance_knee: 0.9681467445537912, swing_knee: 0.8415876597333908, stance_ankle: 1.0385858391691778, swing_ankle: 0.9895301997115695, hip_adduction: 0.9805108181248525}
    pd_gains:
      upper_body: {kp: 36.84534030036437, kd: 1.0847412362564024}
      inter_leg: {kp: 28.047401040712643, kd: 0.23368960153430032}
      stance_knee: {kp: 39.64638278083062, kd: 1.2847543977955884}
      swing_knee: {kp: 2.7561809940490916, kd: 0.09490879527999456}
      stance_ankle: {kp: 34.46671716448976, kd: 0.4658618281244099}
      swing_ankle: {kp: 6.788962929256252, kd: 0.4524543915146748}
      hip_adduction: {kp: 15.537549196026939, kd: 1.0385493737792062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.024589258569323327, phi_a_st: -0.19423253712818628, dphi_b: -0.03749827295448433, dphi_k_st: 0.07621556519168943, dphi_k_sw: -0.041828039756011404, dphi_a_st: -0.019595256368624494, bias: -0.45948326865480277}
      inter_leg: {phi_t_st: -0.032876177049354326, phi_il: 0.04801630240635324, phi_k_st: 0.05867563906463165, phi_k_sw: -0.14787536225769857, phi_a_st: 0.049962502837999086, dphi_il: -0.18058325056779417, bias: 0.5543700653596737}
      stance_knee: {phi_k_st: -0.009283409479977533, dphi_k_st: 0.06401896078793431, bias: 0.07309836021582601}
      swing_knee: {phi_k_sw: 0.08477132630424783, dphi_k_sw: 0.01435574104476915, bias: -0.13710247124498467}
      stance_ankle: {phi_b: -0.009056280600980278, phi_k_st: 0.01722851951485016, phi_a_st: 0.05762348228628794, phi_a_sw: 0.09999918302103669, dphi_t_st: -0.08670631186755097, dphi_il: -0.005754674729291788, dphi_k_st: 0.014867800317018953, dphi_a_st: -0.005144657862100679, dphi_a_sw: -0.005382684277777895, bias: -0.5851793510089507}
      swing_ankle: {phi_a_sw: -0.056688019113774295, dphi_a_sw: -0.10345608729082025, bias: 0.05371679231344624}
      hip_adduction: {phi_a_st: 0.15217049391151377, dphi_a_st: -0.008588465847187749, phi_roll: 0.01812137920152614, phi_yaw: -0.08928867364601384, phi_add: 0.09065561801486381, dphi_roll: 0.09752874562363696, dphi_yaw: 0.03808167658786266, dphi_add: -0.09022144807205804, bias: 0.21671602245673474}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0138271688438827, inter_leg: 1.0064557752842633, stance_knee: 1.051298225112287, swing_knee: 0.8336665452109373, stance_ankle: 1.0105532389481953, swing_ankle: 0.9739584258590674, hip_adduction: 1.0039952834771169}
    pd_gains:
      upper_body: {kp: 36.872136958924614, kd: 1.0909810610753385}
      inter_leg: {kp: 28.060598113789815, kd: 0.20239329752440835}
      stance_knee: {kp: 39.65079647743335, kd: 1.279640814235465}
      swing_knee: {kp: 2.7546119472122474, kd: 0.08267144031952428}
      stance_ankle: {kp: 34.46948073093793, kd: 0.4507889026510039}
      swing_ankle: {kp: 6.7572153963274175, kd: 0.43869050428991585}
      hip_adduction: {kp: 15.541643754970531, kd: 1.049409478273828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.024874481557734085, phi_a_st: -0.18396402626589306, dphi_b: -0.03976684921991051, dphi_k_st: 0.0481714745368603, dphi_k_sw: -0.020857006652430784, dphi_a_st: -0.0003028155752438982, bias: -0.4727550030432507}
      inter_leg: {phi_t_st: -0.04363690782657265, phi_il: 0.019285311739904026, phi_k_st: 0.07594966222761076, phi_k_sw: -0.19640955535565097, phi_a_st: 0.07485926703382267, dphi_il: -0.17658117456627864, bias: 0.5218015085327484}
      stance_knee: {phi_k_st: 0.007096283152024074, dphi_k_st: 0.07796617666270358, bias: 0.06640996837733396}
      swing_knee: {phi_k_sw: 0.07270555061120784, dphi_k_sw: 0.007766772793841968, bias: -0.13362116587954062}
      stance_ankle: {phi_b: -0.034844676439279736, phi_k_st: 0.026611606173368513, phi_a_st: 0.029133641931133446, phi_a_sw: 0.1259912042999413, dphi_t_st: -0.029950992613381293, dphi_il: -0.014420642384849691, dphi_k_st: 0.004261904913809756, dphi_a_st: -0.01375347717742421, dphi_a_sw: -0.00030937165740556414, bias: -0.5627113251105905}
      swing_ankle: {phi_a_sw: -0.0021604156874516682, dphi_a_sw: -0.10560758842786212, bias: 0.06079409352235851}
      hip_adduction: {phi_a_st: 0.15419201795177706, dphi_a_st: -0.007423458563117785, phi_roll: 0.024491698601122817, phi_yaw: -0.1106455236678897, phi_add: 0.06903825941270818, dphi_roll: 0.12956180449652585, dphi_yaw: 0.0657730747597878, dphi_add: -0.08541040665894037, bias: 0.2153632668457583}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225664027002646, inter_leg: 0.9860854911519615, stance_knee: 1.0459457481239547, swing_knee: 0.839221031517576, stance_ankle: 1.0477698729454097, swing_ankle: 0.9977296513570508, hip_adduction: 1.0272849649221576}
    pd_gains:
      upper_body: {kp: 36.85337799431897, kd: 1.1089813577967131}
      inter_leg: {kp: 28.049360666012106, kd: 0.21872219399717976}
      stance_knee: {kp: 39.635923045789156, kd: 1.3177620387761777}
      swing_knee: {kp: 2.763000262913342, kd: 0.11334339889631546}
      stance_ankle: {kp: 34.47596383709462, kd: 0.3792841294246874}
      swing_ankle: {kp: 6.802903601775851, kd: 0.4335538646303206}
      hip_adduction: {kp: 15.493658404947004, kd: 1.050181661107083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03174549020185642, phi_a_st: -0.18076526403980447, dphi_b: -0.04150820590349641, dphi_k_st: 0.06058279693903813, dphi_k_sw: -0.00761443142248286, dphi_a_st: -0.017289738456758116, bias: -0.47814754547182575}
      inter_leg: {phi_t_st: -0.008588041934593367, phi_il: 0.03411430365120127, phi_k_st: 0.05196399942228626, phi_k_sw: -0.11414042041189475, phi_a_st: 0.06621942254730309, dphi_il: -0.13360297129665621, bias: 0.5111909221705717}
      stance_knee: {phi_k_st: -0.006518803512483479, dphi_k_st: 0.08619154424137346, bias: 0.06371031075085584}
      swing_knee: {phi_k_sw: 0.0853458275773776, dphi_k_sw: 0.018580908531264758, bias: -0.10432078764919082}
      stance_ankle: {phi_b: -0.03192291921193067, phi_k_st: 0.006069060290419455, phi_a_st: 0.053065990405224875, phi_a_sw: 0.11658563168796766, dphi_t_st: -0.06805118031782328, dphi_il: -0.021595992852492557, dphi_k_st: -0.011086093231792991, dphi_a_st: 0.01633552076806824, dphi_a_sw: 0.0016754130550216085, bias: -0.5511290809923918}
      swing_ankle: {phi_a_sw: -0.04293803744456501, dphi_a_sw: -0.11083278627190782, bias: 0.0661107134925616}
      hip_adduction: {phi_a_st: 0.1580389628389204, dphi_a_st: -0.023318954507155102, phi_roll: 0.002224293977184371, phi_yaw: -0.11736402106632894, phi_add: 0.08853504559406808, dphi_roll: 0.10880410958158612, dphi_yaw: 0.0381111893561568, dphi_add: -0.08203870145684591, bias: 0.21645978611134212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255702860045825, inter_leg: 1.0074186627202575, stance_knee: 1.0070154853821094, swing_knee: 0.8271554299354104, stance_ankle: 1.0287411847706165, swing_ankle: 1.0016852937712113, hip_adduction: 0.9567532924383305}
    pd_gains:
      upper_body: {kp: 36.86745866587103, kd: 1.1206235467805543}
      inter_leg: {kp: 28.02442877924704, kd: 0.22890930306504856}
      stance_knee: {kp: 39.63301306848177, kd: 1.2600776210852018}
      swing_knee: {kp: 2.772778358086636, kd: 0.098062241670717}
      stance_ankle: {kp: 34.48211206032318, kd: 0.3978786691639697}
      swing_ankle: {kp: 6.799600702323375, kd: 0.44153241725795217}
      hip_adduction: {kp: 15.519841318516438, kd: 1.0554538134197207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03963211626889548, phi_a_st: -0.18406187954398895, dphi_b: -0.04893351648771642, dphi_k_st: 0.056969380578971475, dphi_k_sw: -0.005016606482201523, dphi_a_st: -0.0002702795383615947, bias: -0.47177001440604033}
      inter_leg: {phi_t_st: -0.03635189823222451, phi_il: 0.013749967328099244, phi_k_st: 0.06577505060918566, phi_k_sw: -0.20113702531747232, phi_a_st: 0.06638138104355933, dphi_il: -0.18777494206763862, bias: 0.50296431839748}
      stance_knee: {phi_k_st: -0.0012287768062014493, dphi_k_st: 0.10608221785021231, bias: 0.0862716809688203}
      swing_knee: {phi_k_sw: 0.0869127203051057, dphi_k_sw: 0.01955165980598987, bias: -0.12515525183984103}
      stance_ankle: {phi_b: -0.04285899712539191, phi_k_st: 0.0183269542347006, phi_a_st: 0.051855958300940336, phi_a_sw: 0.12954411588561493, dphi_t_st: -0.05329054896065974, dphi_il: -0.032240183973641666, dphi_k_st: 0.028805059641096753, dphi_a_st: 0.018703314181931135, dphi_a_sw: -0.005672742044609588, bias: -0.5739192285327441}
      swing_ankle: {phi_a_sw: -0.06279341923590714, dphi_a_sw: -0.04733293575811667, bias: 0.05389048794949796}
      hip_adduction: {phi_a_st: 0.1407390343429499, dphi_a_st: 0.01233670674212869, phi_roll: -0.007898703459066802, phi_yaw: -0.11105621777974048, phi_add: 0.08448040712869724, dphi_roll: 0.07604056971670965, dphi_yaw: 0.05138308252866124, dphi_add: -0.08062559817304936, bias: 0.20775564147846606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9138422388219024, inter_leg: 0.9979254090672094, stance_knee: 1.0369526560081823, swing_knee: 0.8092369321864117, stance_ankle: 1.0612850256146942, swing_ankle: 0.9640062764283396, hip_adduction: 0.9687231546440365}
    pd_gains:
      upper_body: {kp: 36.872181616437075, kd: 1.1427055621792808}
      inter_leg: {kp: 28.042040223714043, kd: 0.22545571649733506}
      stance_knee: {kp: 39.64060877235995, kd: 1.2629289955179377}
      swing_knee: {kp: 2.7905856359800283, kd: 0.1022948574631767}
      stance_ankle: {kp: 34.46938042102829, kd: 0.3684257460023618}
      swing_ankle: {kp: 6.79488654364061, kd: 0.4408820516367366}
      hip_adduction: {kp: 15.534892829983772, kd: 1.0616968448612825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036736866859074395, phi_a_st: -0.19140152522960732, dphi_b: -0.023166048870624678, dphi_k_st: 0.08313499556767844, dphi_k_sw: -0.026364797794673656, dphi_a_st: -0.007663246746427271, bias: -0.4658258302975376}
      inter_leg: {phi_t_st: -0.034281452697677406, phi_il: 0.06063991978248553, phi_k_st: 0.052464517533550366, phi_k_sw: -0.20322328631393916, phi_a_st: 0.028166549820678014, dphi_il: -0.15498467703905275, bias: 0.5272253570049978}
      stance_knee: {phi_k_st: -0.01866241341914735, dphi_k_st: 0.07337093533448337, bias: 0.06824288947604752}
      swing_knee: {phi_k_sw: 0.09413479292338077, dphi_k_sw: 0.023595631724519932, bias: -0.13891207832543634}
      stance_ankle: {phi_b: -0.0399549617477868, phi_k_st: -0.0024193755317574355, phi_a_st: 0.0593732264696222, phi_a_sw: 0.11564644132742055, dphi_t_st: -0.07584403792961851, dphi_il: -0.0274464252969759, dphi_k_st: 0.012859244477461814, dphi_a_st: 0.005625583283412372, dphi_a_sw: -0.004157791711771745, bias: -0.5621437041812358}
      swing_ankle: {phi_a_sw: -0.07374230961944211, dphi_a_sw: -0.08707002465233046, bias: 0.062253530069142}
      hip_adduction: {phi_a_st: 0.16242987146657323, dphi_a_st: -0.03984152043825927, phi_roll: -0.005781385727611874, phi_yaw: -0.10229526069663882, phi_add: 0.12512650311455598, dphi_roll: 0.1352055216725425, dphi_yaw: 0.03247529945688691, dphi_add: -0.11600888427248468, bias: 0.1971015929469265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9215891567720244, inter_leg: 0.9902060870043176, stance_knee: 1.022697463406258, swing_knee: 0.8487931211451428, stance_ankle: 1.0462365864201144, swing_ankle: 0.9661072901742941, hip_adduction: 0.9722459686646521}
    pd_gains:
      upper_body: {kp: 36.87096462096331, kd: 1.0814182965437582}
      inter_leg: {kp: 28.044369548975954, kd: 0.225613871707482}
      stance_knee: {kp: 39.656488343729706, kd: 1.309541385414134}
      swing_knee: {kp: 2.7604845912295297, kd: 0.12539394057231643}
      stance_ankle: {kp: 34.49174410755352, kd: 0.39111231059457546}
      swing_ankle: {kp: 6.793924972940261, kd: 0.4608152728999117}
      hip_adduction: {kp: 15.500977486256136, kd: 1.0555231664660154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04158948255823438, phi_a_st: -0.2020517729514369, dphi_b: -0.028822246141464877, dphi_k_st: 0.07572946887254156, dphi_k_sw: -0.031577498935809474, dphi_a_st: -0.001600591759850696, bias: -0.46386197853788025}
      inter_leg: {phi_t_st: -0.06259392648200476, phi_il: -0.00388284971639818, phi_k_st: 0.039531114911558765, phi_k_sw: -0.1253679051250758, phi_a_st: 0.02586701447477597, dphi_il: -0.18136397632813295, bias: 0.5120445629049488}
      stance_knee: {phi_k_st: -0.00014070503106105442, dphi_k_st: 0.0845471980212013, bias: 0.057574041946358956}
      swing_knee: {phi_k_sw: 0.08890358326416388, dphi_k_sw: 0.016151037771279197, bias: -0.1640790279704537}
      stance_ankle: {phi_b: -0.03858004420176982, phi_k_st: 0.010987533211221867, phi_a_st: 0.030954677228672345, phi_a_sw: 0.10095142937345965, dphi_t_st: -0.03924522404586569, dphi_il: -0.0432732604572986, dphi_k_st: -0.003507306949944852, dphi_a_st: 0.028395548760572452, dphi_a_sw: -0.0038363444850360263, bias: -0.568185787764321}
      swing_ankle: {phi_a_sw: -0.07696558100943347, dphi_a_sw: -0.07234891010405427, bias: 0.0786535093030468}
      hip_adduction: {phi_a_st: 0.1349519612343913, dphi_a_st: -0.03080419349075705, phi_roll: 0.004377393579006269, phi_yaw: -0.09587873660101738, phi_add: 0.08833653996458034, dphi_roll: 0.11932857938168426, dphi_yaw: 0.05094064596236501, dphi_add: -0.07880487657478073, bias: 0.2109539805214205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332279594428252, inter_leg: 1.0081938655703793, stance_knee: 1.0224566629806289, swing_knee: 0.8798167560233058, stance_ankle: 1.047895726479397, swing_ankle: 1.0066322525476086, hip_adduction: 0.9767577889826771}
    pd_gains:
      upper_body: {kp: 36.889058426950015, kd: 1.0771402666732448}
      inter_leg: {kp: 28.056181499718917, kd: 0.22216438665758786}
      stance_knee: {kp: 39.65173853208346, kd: 1.3077590848387737}
      swing_knee: {kp: 2.756503566056287, kd: 0.10480383109657765}
      stance_ankle: {kp: 34.46145885097588, kd: 0.38919064399583675}
      swing_ankle: {kp: 6.753549282555834, kd: 0.444689904281669}
      hip_adduction: {kp: 15.490953681973552, kd: 1.0542402747476298}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030284531132864792, phi_a_st: -0.20556882371652263, dphi_b: -0.03524046028786059, dphi_k_st: 0.07965694174569128, dphi_k_sw: -0.03838765504014138, dphi_a_st: -0.005954822573695568, bias: -0.4649349728163202}
      inter_leg: {phi_t_st: -0.05896248105088659, phi_il: -0.0479710700208235, phi_k_st: 0.037247794730246045, phi_k_sw: -0.11616436731274599, phi_a_st: 0.03187316970241762, dphi_il: -0.14590100073580994, bias: 0.4901083303206508}
      stance_knee: {phi_k_st: 0.006083518814988007, dphi_k_st: 0.08817492816738891, bias: 0.05791951351517299}
      swing_knee: {phi_k_sw: 0.10196915233792261, dphi_k_sw: 0.023605416630064446, bias: -0.14723445762937312}
      stance_ankle: {phi_b: -0.03362978657268732, phi_k_st: 0.004774868196778504, phi_a_st: 0.03901846359188548, phi_a_sw: 0.1279738906410311, dphi_t_st: -0.04423217657173355, dphi_il: -0.03685920886064093, dphi_k_st: 0.005832344460035975, dphi_a_st: 0.01537144521440837, dphi_a_sw: 0.01073532454852957, bias: -0.532274936195149}
      swing_ankle: {phi_a_sw: -0.08031629447891084, dphi_a_sw: -0.07651922165285224, bias: 0.06307463530599257}
      hip_adduction: {phi_a_st: 0.1354333499826872, dphi_a_st: -0.10987963397382026, phi_roll: -0.009435461572636424, phi_yaw: -0.11054969545207553, phi_add: 0.08798786266223269, dphi_roll: 0.12274795029042077, dphi_yaw: 0.04771947041458563, dphi_add: -0.1087838422513543, bias: 0.22922844463860326}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268860239536548, inter_leg: 0.9845683919708649, stance_knee: 1.04053832692556, swing_knee: 0.8907346709580662, stance_ankle: 1.0172139029232363, swing_ankle: 0.9670071262299644, hip_adduction: 1.01120310909694}
    pd_gains:
      upper_body: {kp: 36.864809146008476, kd: 1.1154045928361358}
      inter_leg: {kp: 28.0556195369548, kd: 0.19591512740300077}
      stance_knee: {kp: 39.639779348735686, kd: 1.2737747755307698}
      swing_knee: {kp: 2.756271828364794, kd: 0.08815952381342289}
      stance_ankle: {kp: 34.45576327887307, kd: 0.37758270498496765}
      swing_ankle: {kp: 6.793467558923993, kd: 0.4358200596540541}
      hip_adduction: {kp: 15.534786841865442, kd: 1.0344345766364056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03766179707438743, phi_a_st: -0.17877761584664764, dphi_b: -0.033372929207002855, dphi_k_st: 0.06119803053714453, dphi_k_sw: -0.02785887062794263, dphi_a_st: -0.002281750492089579, bias: -0.4740302214414811}
      inter_leg: {phi_t_st: -0.057861894228813875, phi_il: 0.032138523917905164, phi_k_st: 0.07174026541830292, phi_k_sw: -0.18964276194285537, phi_a_st: 0.07160952918582544, dphi_il: -0.19333567569980425, bias: 0.5442379788254875}
      stance_knee: {phi_k_st: -0.00680962517064684, dphi_k_st: 0.08214511818556594, bias: 0.07313723685320889}
      swing_knee: {phi_k_sw: 0.0797484757964826, dphi_k_sw: 0.06535531298361755, bias: -0.12048525257935336}
      stance_ankle: {phi_b: -0.02940821019416926, phi_k_st: -0.0051410216119079435, phi_a_st: 0.055658198214154415, phi_a_sw: 0.10482279377313905, dphi_t_st: -0.06002391098935567, dphi_il: -0.015078304666668176, dphi_k_st: 0.03679592935239878, dphi_a_st: -0.01789578290150039, dphi_a_sw: -0.005781551476870961, bias: -0.5302170418345222}
      swing_ankle: {phi_a_sw: 0.012633263703373586, dphi_a_sw: -0.09640127820432877, bias: 0.055184908412224065}
      hip_adduction: {phi_a_st: 0.16607972360728313, dphi_a_st: 0.012550333367194187, phi_roll: 0.01808589005571127, phi_yaw: -0.10023962297398789, phi_add: 0.07998280842350616, dphi_roll: 0.11489906368517776, dphi_yaw: 0.06083530538493264, dphi_add: -0.08181030820125743, bias: 0.2219406454711509}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269891356182983, inter_leg: 0.9756363042758591, stance_knee: 1.0445001185300298, swing_knee: 0.8892460343634294, stance_ankle: 1.02218225949931, swing_ankle: 0.971233437993703, hip_adduction: 0.9775992437357448}
    pd_gains:
      upper_body: {kp: 36.861207856359734, kd: 1.0901361621680756}
      inter_leg: {kp: 28.073497407497126, kd: 0.220910656726953}
      stance_knee: {kp: 39.6587995154944, kd: 1.2849099973493365}
      swing_knee: {kp: 2.7602369128380153, kd: 0.0845862417719294}
      stance_ankle: {kp: 34.47283350885974, kd: 0.45990609933986165}
      swing_ankle: {kp: 6.761907601310919, kd: 0.4369693290480498}
      hip_adduction: {kp: 15.516676989302654, kd: 1.0374974436134365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.026015136785154012, phi_a_st: -0.19920506247721204, dphi_b: -0.02714798395116281, dphi_k_st: 0.05520851254336116, dphi_k_sw: -0.027135266939731974, dphi_a_st: -0.003699245852241663, bias: -0.4666438861494581}
      inter_leg: {phi_t_st: -0.043800200601662474, phi_il: 0.03152927333815419, phi_k_st: 0.06562441037216005, phi_k_sw: -0.19398623194232475, phi_a_st: 0.0734735724416276, dphi_il: -0.19312928192576068, bias: 0.5317883751983661}
      stance_knee: {phi_k_st: -0.006985917521953919, dphi_k_st: 0.06417508249573833, bias: 0.06922639721327795}
      swing_knee: {phi_k_sw: 0.0751412188541678, dphi_k_sw: 0.029367594105139026, bias: -0.12588456213477167}
      stance_ankle: {phi_b: -0.03804465725103791, phi_k_st: 0.028019127343665323, phi_a_st: 0.03401551358608172, phi_a_sw: 0.13320671149032087, dphi_t_st: -0.042034422209940324, dphi_il: -0.02028133491181095, dphi_k_st: 0.01992114819811827, dphi_a_st: -0.017941672144392993, dphi_a_sw: -0.02413479235464293, bias: -0.5567282390813153}
      swing_ankle: {phi_a_sw: 0.005300105148744525, dphi_a_sw: -0.09525896545264786, bias: 0.059276377887642215}
      hip_adduction: {phi_a_st: 0.14403295682044454, dphi_a_st: 0.03297911451375152, phi_roll: 0.008642718628794347, phi_yaw: -0.10750567603130226, phi_add: 0.09081960418246446, dphi_roll: 0.11514713191304476, dphi_yaw: 0.06194039119642594, dphi_add: -0.102949176103491, bias: 0.2114049859744347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9976245351778438, inter_leg: 0.9938800112435482, stance_knee: 1.0088789215857987, swing_knee: 0.8407346393101935, stance_ankle: 1.0413182635998677, swing_ankle: 0.9976504399598732, hip_adduction: 0.9563859306832082}
    pd_gains:
      upper_body: {kp: 36.86794023845759, kd: 1.0794956977137597}
      inter_leg: {kp: 28.045974360180065, kd: 0.19880441692860162}
      stance_knee: {kp: 39.64761517554281, kd: 1.328928422104282}
      swing_knee: {kp: 2.7835992432717007, kd: 0.11364088034858727}
      stance_ankle: {kp: 34.47479009011512, kd: 0.3918998674349315}
      swing_ankle: {kp: 6.810544243572938, kd: 0.45442114004271944}
      hip_adduction: {kp: 15.542259492091683, kd: 1.050646020465761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05905070869684252, phi_a_st: -0.18072580488179374, dphi_b: -0.02919059785657191, dphi_k_st: 0.061074310589078674, dphi_k_sw: -0.0047551601363870185, dphi_a_st: -0.0011617013518263513, bias: -0.4746332517658802}
      inter_leg: {phi_t_st: -0.03448083764141176, phi_il: -0.02518104080128568, phi_k_st: 0.05725190994434423, phi_k_sw: -0.19480391127635666, phi_a_st: 0.014559726827857196, dphi_il: -0.16949793083023168, bias: 0.507490144522142}
      stance_knee: {phi_k_st: -0.009053522763142948, dphi_k_st: 0.06738313290217118, bias: 0.08294022913895281}
      swing_knee: {phi_k_sw: 0.08631762159469338, dphi_k_sw: 0.01852634052709629, bias: -0.12634563209963756}
      stance_ankle: {phi_b: -0.03965422671155024, phi_k_st: -0.004677745840407071, phi_a_st: 0.057130080194535506, phi_a_sw: 0.11997565109758127, dphi_t_st: -0.04820998404783656, dphi_il: -0.03159677072557915, dphi_k_st: -0.009568332766742994, dphi_a_st: 0.021544049609390877, dphi_a_sw: -0.0040469030465749714, bias: -0.5633707343787966}
      swing_ankle: {phi_a_sw: -0.0001346195394102438, dphi_a_sw: -0.0466973929793238, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.13840428062076585, dphi_a_st: 0.017890065974068493, phi_roll: 0.01359018547562531, phi_yaw: -0.10673555062494416, phi_add: 0.08281866653276856, dphi_roll: 0.13745243027964693, dphi_yaw: 0.07686677133750774, dphi_add: -0.0714858589480426, bias: 0.22832564431251529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9126205309801568, inter_leg: 0.9834664299106207, stance_knee: 1.0222270159908915, swing_knee: 0.8783203058662693, stance_ankle: 1.0497876041344936, swing_ankle: 1.006909500787384, hip_adduction: 0.9698316505307264}
    pd_gains:
      upper_body: {kp: 36.87460830550367, kd: 1.111986546499633}
      inter_leg: {kp: 28.04693125415241, kd: 0.22154747643084305}
      stance_knee: {kp: 39.653373550778596, kd: 1.320958882283521}
      swing_knee: {kp: 2.7846833736877574, kd: 0.12721493720044447}
      stance_ankle: {kp: 34.4891310052291, kd: 0.4484799736081777}
      swing_ankle: {kp: 6.758915751848157, kd: 0.46786525141579904}
      hip_adduction: {kp: 15.486055833191209, kd: 1.0494865696661038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03652447292131704, phi_a_st: -0.18028385961640048, dphi_b: -0.02842102957427465, dphi_k_st: 0.07966967845148742, dphi_k_sw: -0.03743959822648746, dphi_a_st: -0.004412131575986836, bias: -0.46545665187929824}
      inter_leg: {phi_t_st: -0.05676761781385911, phi_il: 0.0030028661219499092, phi_k_st: 0.04576546844242911, phi_k_sw: -0.11654768755096023, phi_a_st: 0.030620214603676383, dphi_il: -0.18001585894829947, bias: 0.48764856966213727}
      stance_knee: {phi_k_st: 0.001994807624314135, dphi_k_st: 0.08463284183497306, bias: 0.0858834046082433}
      swing_knee: {phi_k_sw: 0.08486402081100615, dphi_k_sw: 0.023886313692483625, bias: -0.14008709271778144}
      stance_ankle: {phi_b: -0.043135187620047616, phi_k_st: 0.004783673822124898, phi_a_st: 0.03355055378476886, phi_a_sw: 0.0997248202015457, dphi_t_st: -0.04756219941686587, dphi_il: -0.03733445795185275, dphi_k_st: 0.005871124191221849, dphi_a_st: 0.029185979526539355, dphi_a_sw: 0.001280517973242014, bias: -0.5332836396841206}
      swing_ankle: {phi_a_sw: -0.07738945607159607, dphi_a_sw: -0.08221604932746017, bias: 0.0550633293486677}
      hip_adduction: {phi_a_st: 0.13962017070268143, dphi_a_st: -0.02745729610406321, phi_roll: -0.002800658896592802, phi_yaw: -0.09539783483200792, phi_add: 0.09499556005826902, dphi_roll: 0.12023254087140638, dphi_yaw: 0.051671278871738245, dphi_add: -0.10451887363440346, bias: 0.21851951109984796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9823180219687617, inter_leg: 1.0009009430729758, stance_knee: 1.0039878837319909, swing_knee: 0.8918538658848252, stance_ankle: 1.0347645812865358, swing_ankle: 0.9713596769146321, hip_adduction: 0.9948450897902634}
    pd_gains:
      upper_body: {kp: 36.89525974017289, kd: 1.0769458941218881}
      inter_leg: {kp: 28.05153166150363, kd: 0.2151320478437734}
      stance_knee: {kp: 39.637778857911385, kd: 1.3003343416163802}
      swing_knee: {kp: 2.7680954798656936, kd: 0.09844184717596272}
      stance_ankle: {kp: 34.468922202776746, kd: 0.3870144697534919}
      swing_ankle: {kp: 6.792994717292201, kd: 0.46308766951002306}
      hip_adduction: {kp: 15.521309136746417, kd: 1.0573639292681036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.028333587468541192, phi_a_st: -0.18334058561146468, dphi_b: -0.040098093847137514, dphi_k_st: 0.06013300917844381, dphi_k_sw: -0.023073567320568058, dphi_a_st: 0.014126816387207346, bias: -0.47553987771796946}
      inter_leg: {phi_t_st: -0.05015231935505187, phi_il: 0.05343527412959327, phi_k_st: 0.048515611883745924, phi_k_sw: -0.1913995561026128, phi_a_st: 0.03547900288046308, dphi_il: -0.20540656342964445, bias: 0.533575553270949}
      stance_knee: {phi_k_st: -0.009952699198456805, dphi_k_st: 0.08791452700300541, bias: 0.07487885913950272}
      swing_knee: {phi_k_sw: 0.09161390675631802, dphi_k_sw: 0.034953083546076694, bias: -0.12796684174558448}
      stance_ankle: {phi_b: -0.046024102370721444, phi_k_st: -0.004140828519958421, phi_a_st: 0.05581765342232559, phi_a_sw: 0.12643745577819385, dphi_t_st: -0.05014403833140122, dphi_il: -0.02506496814930666, dphi_k_st: 0.03465201713714042, dphi_a_st: 0.014101088017906667, dphi_a_sw: 0.025836061360757126, bias: -0.5269415396322721}
      swing_ankle: {phi_a_sw: -0.0031699749896023878, dphi_a_sw: -0.10830022336488788, bias: 0.06518661226006764}
      hip_adduction: {phi_a_st: 0.14136365314837654, dphi_a_st: 0.01871897691479397, phi_roll: -0.0032790839612553443, phi_yaw: -0.09434154150678759, phi_add: 0.09199308980914692, dphi_roll: 0.1365990506506803, dphi_yaw: 0.05399903648767858, dphi_add: -0.09267501361660603, bias: 0.21966926808213086}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9167109732794216, inter_leg: 0.9650889568970674, stance_knee: 1.0420700710995974, swing_knee: 0.8456107117312986, stance_ankle: 1.0129571395581196, swing_ankle: 0.9961024503714266, hip_adduction: 0.9572332210089363}
    pd_gains:
      upper_body: {kp: 36.876271243764315, kd: 1.0799667505246706}
      inter_leg: {kp: 28.05222137252599, kd: 0.2106190845093772}
      stance_knee: {kp: 39.66557700138314, kd: 1.267305386622838}
      swing_knee: {kp: 2.749946882469753, kd: 0.11096469244127972}
      stance_ankle: {kp: 34.48045640417364, kd: 0.3626247214259391}
      swing_ankle: {kp: 6.7927406270427175, kd: 0.4483980354829191}
      hip_adduction: {kp: 15.519861987793924, kd: 1.04469940792252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02341983778423345, phi_a_st: -0.18471535976865763, dphi_b: -0.02810376234051305, dphi_k_st: 0.06446954882860459, dphi_k_sw: -0.0223622874569692, dphi_a_st: -0.000671425973375982, bias: -0.4728077173027624}
      inter_leg: {phi_t_st: -0.013501959943939129, phi_il: 0.03497449075710576, phi_k_st: 0.05494172076829774, phi_k_sw: -0.11896373571603801, phi_a_st: 0.06770447946475153, dphi_il: -0.18061746527620828, bias: 0.5276836991867768}
      stance_knee: {phi_k_st: -0.008693251566053127, dphi_k_st: 0.09565935566356205, bias: 0.059421404982566386}
      swing_knee: {phi_k_sw: 0.09560822410190169, dphi_k_sw: 0.023561621456357814, bias: -0.11831447778688206}
      stance_ankle: {phi_b: -0.02493152750601074, phi_k_st: -0.010424993414724549, phi_a_st: 0.06198209366187741, phi_a_sw: 0.0987366123555023, dphi_t_st: -0.06705811964558592, dphi_il: -0.007245307337619408, dphi_k_st: 0.012919736777311197, dphi_a_st: 0.018835387190568598, dphi_a_sw: 0.006976674791278889, bias: -0.5275317266116305}
      swing_ankle: {phi_a_sw: -0.001131741449818353, dphi_a_sw: -0.11515470057687706, bias: 0.05809046552067216}
      hip_adduction: {phi_a_st: 0.15672447080818644, dphi_a_st: 0.022524849398937744, phi_roll: -0.005838252372742878, phi_yaw: -0.10165525336329904, phi_add: 0.08318225149279924, dphi_roll: 0.13434269023688272, dphi_yaw: 0.052678093858239225, dphi_add: -0.0869383999877358, bias: 0.228714267832426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9956274024632388, inter_leg: 0.9941186234286014, stance_knee: 1.0394110797214111, swing_knee: 0.8579064328577998, stance_ankle: 1.0158709348490447, swing_ankle: 0.9561226819931475, hip_adduction: 0.9839969507302585}
    pd_gains:
      upper_body: {kp: 36.87915143718486, kd: 1.1120387829482037}
      inter_leg: {kp: 28.049915277216012, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63289778307184, kd: 1.2624473427910712}
      swing_knee: {kp: 2.760966290296998, kd: 0.09363346137138764}
      stance_ankle: {kp: 34.4756286460436, kd: 0.44310321830171195}
      swing_ankle: {kp: 6.800786330231704, kd: 0.4408210148300497}
      hip_adduction: {kp: 15.502482831029635, kd: 1.0609449273891114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05228418823509266, phi_a_st: -0.19888744896711702, dphi_b: -0.03237766405367959, dphi_k_st: 0.061074310589078674, dphi_k_sw: -0.010385030844770755, dphi_a_st: -0.0083040337599392, bias: -0.47835157175584625}
      inter_leg: {phi_t_st: -0.039376580991870976, phi_il: -0.03166582534036995, phi_k_st: 0.05400552940786217, phi_k_sw: -0.15474987400078283, phi_a_st: 0.018968511659326986, dphi_il: -0.1979304059883059, bias: 0.49850687865564963}
      stance_knee: {phi_k_st: -0.007865192806158862, dphi_k_st: 0.09457744470607628, bias: 0.09104419431002733}
      swing_knee: {phi_k_sw: 0.07915565400421185, dphi_k_sw: 0.0008249401284132606, bias: -0.09926596112815085}
      stance_ankle: {phi_b: -0.039892534194586785, phi_k_st: -0.010727420521748826, phi_a_st: 0.057130080194535506, phi_a_sw: 0.12689424034679836, dphi_t_st: -0.0717618749121163, dphi_il: -0.04019434157241833, dphi_k_st: 0.015368260124700476, dphi_a_st: -0.00013751560822935485, dphi_a_sw: -0.0040469030465749714, bias: -0.5296533312678685}
      swing_ankle: {phi_a_sw: -0.0470808766325899, dphi_a_sw: -0.1107686260294283, bias: 0.05954035583763705}
      hip_adduction: {phi_a_st: 0.16175531110889405, dphi_a_st: -0.037286499778669956, phi_roll: -0.012028507342638948, phi_yaw: -0.10334389472009128, phi_add: 0.10156614954294875, dphi_roll: 0.14413531275058133, dphi_yaw: 0.04562042109894286, dphi_add: -0.0911603507517882, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211597153672711, inter_leg: 1.0072141794177576, stance_knee: 0.9877583064071687, swing_knee: 0.8838219018260733, stance_ankle: 1.05286609978412, swing_ankle: 1.011768555406764, hip_adduction: 0.9631927899297367}
    pd_gains:
      upper_body: {kp: 36.86537099959076, kd: 1.09754021395436}
      inter_leg: {kp: 28.050642303988788, kd: 0.18746137241601454}
      stance_knee: {kp: 39.64950973199516, kd: 1.2845265804050727}
      swing_knee: {kp: 2.772764133837829, kd: 0.09708613564863988}
      stance_ankle: {kp: 34.45922221660587, kd: 0.3870559391598797}
      swing_ankle: {kp: 6.78855162177533, kd: 0.45409961354930456}
      hip_adduction: {kp: 15.487149376686538, kd: 1.0417100451088188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04885943611331213, phi_a_st: -0.1937057985408802, dphi_b: -0.02955075493078625, dphi_k_st: 0.06637157385393026, dphi_k_sw: -0.027512579733900686, dphi_a_st: -0.03274891476694372, bias: -0.4585474408643071}
      inter_leg: {phi_t_st: -0.03393294251529264, phi_il: 0.04971771948996391, phi_k_st: 0.05302347458882986, phi_k_sw: -0.14274893485866108, phi_a_st: 0.05068322185001155, dphi_il: -0.17802804967413996, bias: 0.484934800434221}
      stance_knee: {phi_k_st: -0.008405753401073295, dphi_k_st: 0.06274613530270885, bias: 0.0751983293949482}
      swing_knee: {phi_k_sw: 0.10482883061481156, dphi_k_sw: 0.022900014404841827, bias: -0.13276842958222146}
      stance_ankle: {phi_b: -0.03611334588133292, phi_k_st: 0.01930248929707276, phi_a_st: 0.028340189396127265, phi_a_sw: 0.10360927034293496, dphi_t_st: -0.054837927580806314, dphi_il: -0.020175695784247855, dphi_k_st: 0.03798200836731143, dphi_a_st: 0.001985550219643753, dphi_a_sw: 0.008596932791364812, bias: -0.529456999644537}
      swing_ankle: {phi_a_sw: -0.07308304911454874, dphi_a_sw: -0.08843617961595586, bias: 0.0564327859699509}
      hip_adduction: {phi_a_st: 0.1567058294085533, dphi_a_st: -0.007794551596530828, phi_roll: 0.0025602447746436744, phi_yaw: -0.09463766890024265, phi_add: 0.08992923579339794, dphi_roll: 0.10481829097782389, dphi_yaw: 0.04815142893365996, dphi_add: -0.10398094720390977, bias: 0.2288230335681085}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235072346485039, inter_leg: 0.9840028177384349, stance_knee: 0.9991866432234879, swing_knee: 0.8851558628617172, stance_ankle: 1.0158709348490447, swing_ankle: 0.9888422617907194, hip_adduction: 0.9681967884351347}
    pd_gains:
      upper_body: {kp: 36.87952594074238, kd: 1.0751693698227827}
      inter_leg: {kp: 28.05799757239138, kd: 0.19880441692860162}
      stance_knee: {kp: 39.63465186571069, kd: 1.285206952309165}
      swing_knee: {kp: 2.760966290296998, kd: 0.08850820050541813}
      stance_ankle: {kp: 34.46564585900491, kd: 0.3788232610796294}
      swing_ankle: {kp: 6.791226780364374, kd: 0.4331964019694007}
      hip_adduction: {kp: 15.528122564935735, kd: 1.0372732063222563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03717184581827568, phi_a_st: -0.20288235618606998, dphi_b: -0.028354185318757375, dphi_k_st: 0.05921795741184304, dphi_k_sw: -0.03329049371070143, dphi_a_st: 0.0048620436859999104, bias: -0.4727028821254172}
      inter_leg: {phi_t_st: -0.04965692767548025, phi_il: -0.02546657060778465, phi_k_st: 0.06873773005515336, phi_k_sw: -0.19897774920069358, phi_a_st: 0.06766346838148905, dphi_il: -0.19788530559707246, bias: 0.5368005456099757}
      stance_knee: {phi_k_st: -0.008098614018769842, dphi_k_st: 0.09097445662864655, bias: 0.07325409662226445}
      swing_knee: {phi_k_sw: 0.08340899250191494, dphi_k_sw: 0.02148769487739488, bias: -0.12277554027665877}
      stance_ankle: {phi_b: -0.039892534194586785, phi_k_st: 0.01741389769964096, phi_a_st: 0.03804884084547119, phi_a_sw: 0.09919378918893446, dphi_t_st: -0.05612131586379698, dphi_il: -0.030628757010207196, dphi_k_st: 0.024073872382873524, dphi_a_st: -0.012303487500017266, dphi_a_sw: -0.0040469030465749714, bias: -0.5354539290033337}
      swing_ankle: {phi_a_sw: 0.013128649305931822, dphi_a_sw: -0.10223738078179967, bias: 0.06073337383732944}
      hip_adduction: {phi_a_st: 0.15509165285843246, dphi_a_st: 0.019080328378668517, phi_roll: 0.023582762289850595, phi_yaw: -0.10123950138163264, phi_add: 0.07635100879878172, dphi_roll: 0.14460175154805469, dphi_yaw: 0.051873132512101655, dphi_add: -0.08127260270442595, bias: 0.22685857400075485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290920512252039, inter_leg: 1.0053352755320455, stance_knee: 1.0468166130432235, swing_knee: 0.8181258697441635, stance_ankle: 1.0301694975995142, swing_ankle: 0.9713815719002767, hip_adduction: 1.0010030855907197}
    pd_gains:
      upper_body: {kp: 36.86917906070861, kd: 1.08667824294052}
      inter_leg: {kp: 28.066241799909392, kd: 0.18378270586247375}
      stance_knee: {kp: 39.663425749352285, kd: 1.2895789035877327}
      swing_knee: {kp: 2.7706565344673315, kd: 0.08860864627521352}
      stance_ankle: {kp: 34.468264906436175, kd: 0.37854469757505166}
      swing_ankle: {kp: 6.7963908212455015, kd: 0.43405356374027504}
      hip_adduction: {kp: 15.520247756013053, kd: 1.044271009161193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0312943106276746, phi_a_st: -0.18151363075078633, dphi_b: -0.04570794095795767, dphi_k_st: 0.04855991371563082, dphi_k_sw: -0.025410706202482102, dphi_a_st: -0.012112916773366511, bias: -0.46784923135696205}
      inter_leg: {phi_t_st: -0.02766637465171055, phi_il: 0.02496544250602368, phi_k_st: 0.06453944747176406, phi_k_sw: -0.20299449339453876, phi_a_st: 0.06067362548557308, dphi_il: -0.18136544826171172, bias: 0.5299988761981804}
      stance_knee: {phi_k_st: -0.004986497527996961, dphi_k_st: 0.08674769598366705, bias: 0.07635534613964881}
      swing_knee: {phi_k_sw: 0.0729548059088336, dphi_k_sw: 0.009067249495244147, bias: -0.13151052594199636}
      stance_ankle: {phi_b: -0.044738097408768183, phi_k_st: -0.023700016200683908, phi_a_st: 0.04201815875895151, phi_a_sw: 0.12408864042398117, dphi_t_st: -0.04130453903764772, dphi_il: -0.00980469128264752, dphi_k_st: 0.011672312841704738, dphi_a_st: -0.021123652644469425, dphi_a_sw: -0.01166056488068357, bias: -0.524214707561573}
      swing_ankle: {phi_a_sw: -0.006771709910631311, dphi_a_sw: -0.11305935205847291, bias: 0.060857880528612275}
      hip_adduction: {phi_a_st: 0.15254269469475046, dphi_a_st: 0.0033154088442611516, phi_roll: 0.0263365294344616, phi_yaw: -0.11044456092914637, phi_add: 0.0723478131416165, dphi_roll: 0.14422413538498058, dphi_yaw: 0.05787994918802589, dphi_add: -0.0663166917422684, bias: 0.22286182083117181}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9099943400129311, inter_leg: 0.9890316121719458, stance_knee: 1.029663612364334, swing_knee: 0.8786082384516808, stance_ankle: 1.0037253293892492, swing_ankle: 0.969631592465174, hip_adduction: 0.9414745935944218}
    pd_gains:
      upper_body: {kp: 36.89498286826504, kd: 1.1050766643741385}
      inter_leg: {kp: 28.052791000858896, kd: 0.19569936279993147}
      stance_knee: {kp: 39.66899815531468, kd: 1.27964625094905}
      swing_knee: {kp: 2.764277307340971, kd: 0.09872233940359115}
      stance_ankle: {kp: 34.48122173973856, kd: 0.37911963506428975}
      swing_ankle: {kp: 6.803558668369776, kd: 0.44754153725130497}
      hip_adduction: {kp: 15.51585979376615, kd: 1.0443319933274693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.025964584388116444, phi_a_st: -0.1826366491793362, dphi_b: -0.03465104897199407, dphi_k_st: 0.055730233403628496, dphi_k_sw: -0.023397461017623432, dphi_a_st: -0.00299843530318545, bias: -0.46790680274161317}
      inter_leg: {phi_t_st: -0.04735550279501543, phi_il: 0.026745928026199888, phi_k_st: 0.06594017064230799, phi_k_sw: -0.1826210344965738, phi_a_st: 0.06585943983946749, dphi_il: -0.20237950288600592, bias: 0.5373744168529507}
      stance_knee: {phi_k_st: -0.023444189303394904, dphi_k_st: 0.08824407697589035, bias: 0.0686469988169314}
      swing_knee: {phi_k_sw: 0.08893310395797631, dphi_k_sw: 0.027654851219707944, bias: -0.11610183178570133}
      stance_ankle: {phi_b: -0.04140650953986164, phi_k_st: -0.004463031470524393, phi_a_st: 0.06698649573026108, phi_a_sw: 0.11931368814518922, dphi_t_st: -0.045098283401390445, dphi_il: -0.016485081194016815, dphi_k_st: 0.014826407388303304, dphi_a_st: 0.03016654632189587, dphi_a_sw: -0.016326593284189297, bias: -0.5193045279610607}
      swing_ankle: {phi_a_sw: -0.05475508813737979, dphi_a_sw: -0.10223265793058482, bias: 0.06220586037959315}
      hip_adduction: {phi_a_st: 0.15065989384893141, dphi_a_st: 0.03634984318033887, phi_roll: 0.0014682141040186659, phi_yaw: -0.11897369554452544, phi_add: 0.11465857131037004, dphi_roll: 0.14437262909176324, dphi_yaw: 0.05457667611523736, dphi_add: -0.09627227166122015, bias: 0.22807320345061363}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9973318773339616, inter_leg: 0.9854021432255057, stance_knee: 1.0400113761684293, swing_knee: 0.8393709194021474, stance_ankle: 1.011816111591904, swing_ankle: 0.9673028811396491, hip_adduction: 0.9544294215689996}
    pd_gains:
      upper_body: {kp: 36.85797504877498, kd: 1.1056179909686}
      inter_leg: {kp: 28.044132521593333, kd: 0.19593325913556092}
      stance_knee: {kp: 39.62419061726432, kd: 1.2808183650058256}
      swing_knee: {kp: 2.77938464537531, kd: 0.10635644708715268}
      stance_ankle: {kp: 34.47956617111325, kd: 0.36989773548864685}
      swing_ankle: {kp: 6.792898279231955, kd: 0.4518172302771554}
      hip_adduction: {kp: 15.518196801913904, kd: 1.0439943641460598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04840758698823384, phi_a_st: -0.20114725657629823, dphi_b: -0.03732816131796972, dphi_k_st: 0.05832725682658309, dphi_k_sw: -0.025919559198398463, dphi_a_st: -0.010060545767728718, bias: -0.4873790900041329}
      inter_leg: {phi_t_st: -0.03318715201410904, phi_il: -0.029230911340904706, phi_k_st: 0.05408340833922137, phi_k_sw: -0.17574009164351195, phi_a_st: 0.031804395773013736, dphi_il: -0.17455189245520247, bias: 0.5527551387913773}
      stance_knee: {phi_k_st: -0.014445159090485686, dphi_k_st: 0.08161554430740388, bias: 0.05836444566360674}
      swing_knee: {phi_k_sw: 0.10266213808352284, dphi_k_sw: 0.01750053381587621, bias: -0.1330444449011155}
      stance_ankle: {phi_b: -0.05190373747175657, phi_k_st: 0.0077939488691324225, phi_a_st: 0.06700490947989057, phi_a_sw: 0.11540797673127912, dphi_t_st: -0.052221922439316684, dphi_il: -0.027283047547376878, dphi_k_st: 0.0292820426329994, dphi_a_st: 0.023163209405730578, dphi_a_sw: 0.00026889056710989716, bias: -0.5370604228155232}
      swing_ankle: {phi_a_sw: -0.003343432511405706, dphi_a_sw: -0.08995944596664726, bias: 0.07390410936023419}
      hip_adduction: {phi_a_st: 0.15756118104129968, dphi_a_st: -0.002757748912650679, phi_roll: 0.002914285376553149, phi_yaw: -0.1209258856421427, phi_add: 0.08030526652966527, dphi_roll: 0.16183142312082371, dphi_yaw: 0.05568082637551957, dphi_add: -0.07433885434680323, bias: 0.22823692133867068}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217469557837481, inter_leg: 1.0067584735964725, stance_knee: 1.031439569391981, swing_knee: 0.8430104434842502, stance_ankle: 1.025175488565949, swing_ankle: 0.9529858948607878, hip_adduction: 0.97478494029488}
    pd_gains:
      upper_body: {kp: 36.87952594074238, kd: 1.1135469020840518}
      inter_leg: {kp: 28.048084556729933, kd: 0.16591966226778315}
      stance_knee: {kp: 39.63465186571069, kd: 1.3180109606908603}
      swing_knee: {kp: 2.778179417140144, kd: 0.08850820050541813}
      stance_ankle: {kp: 34.49440035511547, kd: 0.37236176641653723}
      swing_ankle: {kp: 6.754879812419856, kd: 0.4412826835316559}
      hip_adduction: {kp: 15.528122564935735, kd: 1.04828392576683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0315662561014927, phi_a_st: -0.18996892391414297, dphi_b: -0.028354185318757375, dphi_k_st: 0.048959596699781546, dphi_k_sw: -0.027219107920838155, dphi_a_st: -0.01235326576809041, bias: -0.4727028821254172}
      inter_leg: {phi_t_st: -0.035079661904922926, phi_il: -0.02546657060778465, phi_k_st: 0.05198139652771735, phi_k_sw: -0.17493765373327932, phi_a_st: 0.009893960720806933, dphi_il: -0.17199561241028433, bias: 0.5508659734760711}
      stance_knee: {phi_k_st: -0.008098614018769842, dphi_k_st: 0.06583347213463674, bias: 0.06642121662120348}
      swing_knee: {phi_k_sw: 0.09080549133074331, dphi_k_sw: 0.02148769487739488, bias: -0.1476484798279547}
      stance_ankle: {phi_b: -0.054043295636158575, phi_k_st: 0.024661175044586196, phi_a_st: 0.06592930531621717, phi_a_sw: 0.11464278764442261, dphi_t_st: -0.051467506345120255, dphi_il: -0.030628757010207196, dphi_k_st: 0.03331402683910593, dphi_a_st: -0.0007359879338312391, dphi_a_sw: -0.004834653935269965, bias: -0.5377863378119422}
      swing_ankle: {phi_a_sw: -0.046102264727791685, dphi_a_sw: -0.0953124530649658, bias: 0.05849815844515292}
      hip_adduction: {phi_a_st: 0.15509165285843246, dphi_a_st: 0.03581087621906307, phi_roll: 0.0015485683164813378, phi_yaw: -0.10123950138163264, phi_add: 0.12460907727145057, dphi_roll: 0.14460175154805469, dphi_yaw: 0.051873132512101655, dphi_add: -0.10602774220083165, bias: 0.23303419285188945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9971906526592614, inter_leg: 1.0105272294506669, stance_knee: 1.0339253465748983, swing_knee: 0.829984996360233, stance_ankle: 1.038288190950531, swing_ankle: 1.001238576358319, hip_adduction: 0.9597994722389022}
    pd_gains:
      upper_body: {kp: 36.90568239794974, kd: 1.1267296235973832}
      inter_leg: {kp: 28.048599270428408, kd: 0.19941304954028374}
      stance_knee: {kp: 39.609303208396, kd: 1.2935048878364594}
      swing_knee: {kp: 2.755219991644556, kd: 0.07948806454381657}
      stance_ankle: {kp: 34.46980068373577, kd: 0.3936888064595889}
      swing_ankle: {kp: 6.789693792960163, kd: 0.4383791062012827}
      hip_adduction: {kp: 15.529281383659791, kd: 1.0403949323077357}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05212712205283717, phi_a_st: -0.19002523838424712, dphi_b: -0.02861747866254778, dphi_k_st: 0.05921557401369207, dphi_k_sw: 0.003626304775797264, dphi_a_st: -0.0037759828148362633, bias: -0.46984251637002855}
      inter_leg: {phi_t_st: -0.04548309009387163, phi_il: 0.04461582037331917, phi_k_st: 0.06828003756207379, phi_k_sw: -0.13131791209916346, phi_a_st: 0.07984355367107604, dphi_il: -0.18612500116505817, bias: 0.5314582363614961}
      stance_knee: {phi_k_st: -0.017559047272708433, dphi_k_st: 0.10864695256411551, bias: 0.08209321675018183}
      swing_knee: {phi_k_sw: 0.08530469327275672, dphi_k_sw: 0.06021072283181576, bias: -0.11197485242556328}
      stance_ankle: {phi_b: -0.025847262338275473, phi_k_st: 0.0003270631631035366, phi_a_st: 0.036262588143157304, phi_a_sw: 0.10730129920708092, dphi_t_st: -0.06638775766576151, dphi_il: -0.02618002082946996, dphi_k_st: 0.02946969230218774, dphi_a_st: 0.01630108111640104, dphi_a_sw: 0.0101440347681553, bias: -0.5252087503962772}
      swing_ankle: {phi_a_sw: -0.05096141696305332, dphi_a_sw: -0.09377862885397475, bias: 0.05841645142284076}
      hip_adduction: {phi_a_st: 0.15663405275673659, dphi_a_st: -0.015658907975464986, phi_roll: 0.009156047076944784, phi_yaw: -0.09634377726593758, phi_add: 0.12980772747590658, dphi_roll: 0.16043190873788143, dphi_yaw: 0.06609829100191282, dphi_add: -0.08332304547695607, bias: 0.225756457543462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207041456643092, inter_leg: 0.99908772310262, stance_knee: 1.0216338588685088, swing_knee: 0.8531319276688532, stance_ankle: 1.0411104066083423, swing_ankle: 0.999066807411244, hip_adduction: 0.9732596686370313}
    pd_gains:
      upper_body: {kp: 36.86166734997214, kd: 1.0973823518128685}
      inter_leg: {kp: 28.05354781289524, kd: 0.21864191764643567}
      stance_knee: {kp: 39.639930781369564, kd: 1.2855238432126546}
      swing_knee: {kp: 2.780382928343595, kd: 0.0908472923207077}
      stance_ankle: {kp: 34.47728764681793, kd: 0.45135635162805465}
      swing_ankle: {kp: 6.757235947402815, kd: 0.4490453397692869}
      hip_adduction: {kp: 15.540607744618345, kd: 1.045060360281907}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05756602795952568, phi_a_st: -0.20652654602561712, dphi_b: -0.033016288878001065, dphi_k_st: 0.06896953807731034, dphi_k_sw: -0.028026156169530376, dphi_a_st: -0.01263912029281053, bias: -0.4591910157151074}
      inter_leg: {phi_t_st: -0.05889933335286618, phi_il: 0.040885027642597, phi_k_st: 0.06554140243603278, phi_k_sw: -0.15959379424591408, phi_a_st: 0.027934633107959638, dphi_il: -0.1391939628118375, bias: 0.4874976965450873}
      stance_knee: {phi_k_st: 0.001840038625290126, dphi_k_st: 0.08643190459880955, bias: 0.04965947520409911}
      swing_knee: {phi_k_sw: 0.09109660385032754, dphi_k_sw: 0.02182113703963694, bias: -0.1349149966297548}
      stance_ankle: {phi_b: -0.017370063195141474, phi_k_st: 0.021267158465667124, phi_a_st: 0.049452007198069, phi_a_sw: 0.10778268770210665, dphi_t_st: -0.051155285551376474, dphi_il: -0.045463826804954026, dphi_k_st: 0.011722317854973298, dphi_a_st: 0.0027407132293857995, dphi_a_sw: 0.003622934919941257, bias: -0.5331650565450861}
      swing_ankle: {phi_a_sw: 0.0006912193013394376, dphi_a_sw: -0.08123857669911497, bias: 0.054901966341260794}
      hip_adduction: {phi_a_st: 0.1577227790630502, dphi_a_st: -0.0062907192275768005, phi_roll: 0.026041104608067765, phi_yaw: -0.09437440943727961, phi_add: 0.09451484415125909, dphi_roll: 0.10931052083628831, dphi_yaw: 0.04642996386660167, dphi_add: -0.12670707965672728, bias: 0.23231900436031558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9158765556634479, inter_leg: 1.0096326635112556, stance_knee: 0.9987126138295659, swing_knee: 0.8454741033700576, stance_ankle: 1.0393004338183498, swing_ankle: 0.9933149038582324, hip_adduction: 0.9926103264053777}
    pd_gains:
      upper_body: {kp: 36.87187175727162, kd: 1.0711453371767823}
      inter_leg: {kp: 28.037745048406737, kd: 0.21192859381889279}
      stance_knee: {kp: 39.643001753841624, kd: 1.2761810608161912}
      swing_knee: {kp: 2.790116670953334, kd: 0.13517185402987678}
      stance_ankle: {kp: 34.496737330681576, kd: 0.4511352158215952}
      swing_ankle: {kp: 6.790177631605022, kd: 0.441042114809978}
      hip_adduction: {kp: 15.523965420411175, kd: 1.0453996679906556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03610539440951134, phi_a_st: -0.18137964661003916, dphi_b: -0.027320790058726622, dphi_k_st: 0.030905829174424103, dphi_k_sw: -0.029646446637697537, dphi_a_st: -0.0004229824521914318, bias: -0.47629257404404696}
      inter_leg: {phi_t_st: -0.02979991551041391, phi_il: -0.012458893453204932, phi_k_st: 0.06820856700471652, phi_k_sw: -0.2027815773486345, phi_a_st: 0.06665330058753421, dphi_il: -0.17057474464110736, bias: 0.5101565920925014}
      stance_knee: {phi_k_st: 0.0019611685342104217, dphi_k_st: 0.08450951391097321, bias: 0.07255048021595138}
      swing_knee: {phi_k_sw: 0.08229409871598063, dphi_k_sw: 0.03710962381540147, bias: -0.11941572643880044}
      stance_ankle: {phi_b: -0.04372285560411692, phi_k_st: 0.01652138837965653, phi_a_st: 0.023654851474901498, phi_a_sw: 0.11113979475363885, dphi_t_st: -0.07125805735283403, dphi_il: -0.03634215975402232, dphi_k_st: -0.01516341300620341, dphi_a_st: -0.004101386138937275, dphi_a_sw: 0.01627165633983882, bias: -0.5385884846365536}
      swing_ankle: {phi_a_sw: -0.05516029898813948, dphi_a_sw: -0.0877369799999521, bias: 0.058213098176039715}
      hip_adduction: {phi_a_st: 0.1344417033248837, dphi_a_st: 0.00842316215681454, phi_roll: -0.005116256321529797, phi_yaw: -0.09399271955227707, phi_add: 0.12074356600102262, dphi_roll: 0.07720176824140242, dphi_yaw: 0.05789713733418651, dphi_add: -0.08118967639501365, bias: 0.21745003652593203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9123810388291419, inter_leg: 0.9720646322771758, stance_knee: 1.0303339309399666, swing_knee: 0.8736406436879564, stance_ankle: 1.04028194214456, swing_ankle: 0.9749193696160087, hip_adduction: 0.951843608764009}
    pd_gains:
      upper_body: {kp: 36.87240055944963, kd: 1.0712720601407852}
      inter_leg: {kp: 28.051609594698608, kd: 0.1687284509236267}
      stance_knee: {kp: 39.631766439868606, kd: 1.2569741476719323}
      swing_knee: {kp: 2.7514179187240972, kd: 0.09666075062538797}
      stance_ankle: {kp: 34.46582767168449, kd: 0.37395950009315776}
      swing_ankle: {kp: 6.779986715268483, kd: 0.4464072651521829}
      hip_adduction: {kp: 15.540700884672185, kd: 1.0471582231796757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.026414898275096896, phi_a_st: -0.18325322260565494, dphi_b: -0.0218380359526157, dphi_k_st: 0.04555466042346212, dphi_k_sw: -0.04107887391011798, dphi_a_st: -0.005326660689289447, bias: -0.46485463367518215}
      inter_leg: {phi_t_st: -0.03765030929584342, phi_il: -0.021283883391339263, phi_k_st: 0.060984109185945136, phi_k_sw: -0.20391450003412712, phi_a_st: 0.05584893889671205, dphi_il: -0.17150394291040447, bias: 0.5549847920183917}
      stance_knee: {phi_k_st: -0.012158591588315944, dphi_k_st: 0.06428329278170432, bias: 0.06753185283869151}
      swing_knee: {phi_k_sw: 0.09861247606610787, dphi_k_sw: 0.024110073900458974, bias: -0.12436799522823554}
      stance_ankle: {phi_b: -0.03230375657560868, phi_k_st: 0.02551084017459579, phi_a_st: 0.03964649129527918, phi_a_sw: 0.10849540708217811, dphi_t_st: -0.04619280367546995, dphi_il: -0.006796615393098246, dphi_k_st: 0.014684858644119753, dphi_a_st: 0.021012366940860484, dphi_a_sw: -0.006936359953769209, bias: -0.5283649574758075}
      swing_ankle: {phi_a_sw: -0.0592584678449211, dphi_a_sw: -0.0896020043737265, bias: 0.058249031883773464}
      hip_adduction: {phi_a_st: 0.1636223735083579, dphi_a_st: 0.032914350406223876, phi_roll: -0.0012028978505706008, phi_yaw: -0.10436826706420704, phi_add: 0.11011569506181412, dphi_roll: 0.13659237787350517, dphi_yaw: 0.046775164952046776, dphi_add: -0.11195605656626703, bias: 0.22705305502065956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192682816254262, inter_leg: 1.007193663082954, stance_knee: 1.0333554129409774, swing_knee: 0.8847630011399292, stance_ankle: 1.0142903810880295, swing_ankle: 0.9894470507645801, hip_adduction: 0.9748088054726157}
    pd_gains:
      upper_body: {kp: 36.86365405591083, kd: 1.1114619541123718}
      inter_leg: {kp: 28.04928517205538, kd: 0.16395853957425366}
      stance_knee: {kp: 39.62332496302133, kd: 1.2870157118630843}
      swing_knee: {kp: 2.767542671302022, kd: 0.08856239160028277}
      stance_ankle: {kp: 34.46813286401541, kd: 0.3729164261032179}
      swing_ankle: {kp: 6.80011168308903, kd: 0.43843417049575584}
      hip_adduction: {kp: 15.529643347892625, kd: 1.0446555101706243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03408498111033769, phi_a_st: -0.20687001705423452, dphi_b: -0.03157168498112345, dphi_k_st: 0.0503120857548513, dphi_k_sw: -0.030998015337401943, dphi_a_st: -0.0012348898344664225, bias: -0.48742912373128866}
      inter_leg: {phi_t_st: -0.043693268522870025, phi_il: -0.026564584619633135, phi_k_st: 0.05542028279877366, phi_k_sw: -0.17979817653251104, phi_a_st: 0.0035419165535800585, dphi_il: -0.19143784868416278, bias: 0.5389974859241569}
      stance_knee: {phi_k_st: 0.00433294184266673, dphi_k_st: 0.06866398664601793, bias: 0.07103844310437275}
      swing_knee: {phi_k_sw: 0.09647512191197034, dphi_k_sw: 0.011627793994628996, bias: -0.12424596328195878}
      stance_ankle: {phi_b: -0.0559551898510721, phi_k_st: 0.032023964243754977, phi_a_st: 0.03901955970390767, phi_a_sw: 0.10563607009321345, dphi_t_st: -0.045781661338339115, dphi_il: -0.03864253557181351, dphi_k_st: -0.027382827930561335, dphi_a_st: 0.028488265072333072, dphi_a_sw: 0.0063993857521601125, bias: -0.5398594978110635}
      swing_ankle: {phi_a_sw: -0.0034302397182173396, dphi_a_sw: -0.10097524581172652, bias: 0.05590828023373059}
      hip_adduction: {phi_a_st: 0.15617765511407414, dphi_a_st: 0.03216789215906035, phi_roll: 0.0006843050969756939, phi_yaw: -0.1178231988030914, phi_add: 0.08928394435062222, dphi_roll: 0.08127785718427531, dphi_yaw: 0.04468205063280915, dphi_add: -0.07377120962587713, bias: 0.23229307404596147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204060174566596, inter_leg: 0.9757133355749228, stance_knee: 0.9972067622858181, swing_knee: 0.8267034981535754, stance_ankle: 1.0385682803038172, swing_ankle: 0.9992054206408202, hip_adduction: 0.9996531063682222}
    pd_gains:
      upper_body: {kp: 36.89501159666835, kd: 1.1129436115793185}
      inter_leg: {kp: 28.022279599756903, kd: 0.2045968971130385}
      stance_knee: {kp: 39.62727642199292, kd: 1.2980221543568191}
      swing_knee: {kp: 2.768389235520701, kd: 0.08890973230055645}
      stance_ankle: {kp: 34.4874257580237, kd: 0.3948451750160392}
      swing_ankle: {kp: 6.795975258011399, kd: 0.4379881414900328}
      hip_adduction: {kp: 15.529614524874846, kd: 1.0523868199062678}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03196120258684067, phi_a_st: -0.17533090022656886, dphi_b: -0.05277703082944099, dphi_k_st: 0.04734548148333879, dphi_k_sw: -0.02668250509683742, dphi_a_st: 0.0005296082704136257, bias: -0.4743696392777872}
      inter_leg: {phi_t_st: -0.03849960393591151, phi_il: -0.04163251867139473, phi_k_st: 0.052821297150327136, phi_k_sw: -0.17566559093701758, phi_a_st: 0.014022767963699485, dphi_il: -0.17705830827021288, bias: 0.5270693454934976}
      stance_knee: {phi_k_st: -0.01657143329783477, dphi_k_st: 0.08355577258908033, bias: 0.07536988169604758}
      swing_knee: {phi_k_sw: 0.08611843550961368, dphi_k_sw: 0.025106833689591965, bias: -0.12223308534481385}
      stance_ankle: {phi_b: -0.03313328674564964, phi_k_st: 0.013237211681025566, phi_a_st: 0.05863275967045009, phi_a_sw: 0.12998561940344208, dphi_t_st: -0.085172057448885, dphi_il: -0.026314536358867553, dphi_k_st: 0.012881612564426128, dphi_a_st: 0.017249380105718828, dphi_a_sw: 0.015643348700725042, bias: -0.5836831849533688}
      swing_ankle: {phi_a_sw: -0.05364003076518219, dphi_a_sw: -0.050332817222391274, bias: 0.07269323898404786}
      hip_adduction: {phi_a_st: 0.1546583244242445, dphi_a_st: -0.022056019659791443, phi_roll: 0.015066491547091825, phi_yaw: -0.10498491192275808, phi_add: 0.09735525912775911, dphi_roll: 0.13524440518917144, dphi_yaw: 0.05877380783881381, dphi_add: -0.08896698321544176, bias: 0.22796206825373394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9083704834310884, inter_leg: 0.9951590686054744, stance_knee: 1.003181137877342, swing_knee: 0.8497985586949331, stance_ankle: 1.0279618182393284, swing_ankle: 0.9697928164400048, hip_adduction: 1.0129172498250927}
    pd_gains:
      upper_body: {kp: 36.89475068092187, kd: 1.1100683595357497}
      inter_leg: {kp: 28.03544990883689, kd: 0.21728884509425284}
      stance_knee: {kp: 39.63021364267886, kd: 1.3177610282486811}
      swing_knee: {kp: 2.770601392738587, kd: 0.1270710458345292}
      stance_ankle: {kp: 34.479838352260415, kd: 0.4446862258336537}
      swing_ankle: {kp: 6.803440429173246, kd: 0.4605153946229977}
      hip_adduction: {kp: 15.507520410660446, kd: 1.061352385727813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03886393744810434, phi_a_st: -0.1745882116193797, dphi_b: -0.02401790583372329, dphi_k_st: 0.051501557477610045, dphi_k_sw: -0.03320965883217017, dphi_a_st: -0.00438464591327483, bias: -0.4906609307635874}
      inter_leg: {phi_t_st: -0.030272063419398133, phi_il: -7.124461996877362e-05, phi_k_st: 0.04514731800182823, phi_k_sw: -0.10480572984031544, phi_a_st: 0.010449346816516124, dphi_il: -0.18020698064672344, bias: 0.5080768076770698}
      stance_knee: {phi_k_st: -0.025138264879239692, dphi_k_st: 0.08438695578956534, bias: 0.07768259107108069}
      swing_knee: {phi_k_sw: 0.08820783261179137, dphi_k_sw: 0.033789286308336115, bias: -0.1502006269110768}
      stance_ankle: {phi_b: -0.04386470995452042, phi_k_st: 0.008372773274850547, phi_a_st: 0.06510444299848445, phi_a_sw: 0.10334916391365519, dphi_t_st: -0.07051546444184587, dphi_il: -0.030891920064864346, dphi_k_st: 0.023789566806874673, dphi_a_st: 0.02983468190151596, dphi_a_sw: 0.017458127950692532, bias: -0.5287576292142198}
      swing_ankle: {phi_a_sw: 0.0069399912590152255, dphi_a_sw: -0.10876868574124042, bias: 0.07667128770887567}
      hip_adduction: {phi_a_st: 0.14174796502909198, dphi_a_st: -0.035605380916719324, phi_roll: 0.00670160914953146, phi_yaw: -0.09021215742876365, phi_add: 0.09678250653514671, dphi_roll: 0.13294526545839463, dphi_yaw: 0.05444366149506364, dphi_add: -0.08780491056353586, bias: 0.2101200407755559}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9914402685814132, inter_leg: 1.005095690537589, stance_knee: 1.032802330687028, swing_knee: 0.8230051097366413, stance_ankle: 1.0099079889493725, swing_ankle: 0.9663782495361691, hip_adduction: 0.970888611468105}
    pd_gains:
      upper_body: {kp: 36.86572403688936, kd: 1.119060353078172}
      inter_leg: {kp: 28.036442054370582, kd: 0.22615808589573624}
      stance_knee: {kp: 39.64061733901208, kd: 1.3174553032980394}
      swing_knee: {kp: 2.762840463902574, kd: 0.09199823683783849}
      stance_ankle: {kp: 34.473668706520975, kd: 0.44278953747512545}
      swing_ankle: {kp: 6.796130092632929, kd: 0.45454821703654186}
      hip_adduction: {kp: 15.51144857614467, kd: 1.0490353277632265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.026665424939760783, phi_a_st: -0.1997256793717351, dphi_b: -0.02765658455520015, dphi_k_st: 0.059432861488706634, dphi_k_sw: -0.018764211916500323, dphi_a_st: -0.0023742967692966773, bias: -0.4867520966970499}
      inter_leg: {phi_t_st: -0.030377901007585875, phi_il: -0.034846518006280316, phi_k_st: 0.04383451553687764, phi_k_sw: -0.187903549502507, phi_a_st: 0.015889228690367786, dphi_il: -0.18199787112793642, bias: 0.5489633736307173}
      stance_knee: {phi_k_st: -0.02180423014501133, dphi_k_st: 0.10486293638128374, bias: 0.06926181631360619}
      swing_knee: {phi_k_sw: 0.07324780333791474, dphi_k_sw: 0.0037040250736381578, bias: -0.131635605460143}
      stance_ankle: {phi_b: -0.049306764973537254, phi_k_st: 0.004669900234634922, phi_a_st: 0.06578378990184436, phi_a_sw: 0.11519753522860104, dphi_t_st: -0.07516326397685004, dphi_il: -0.03150265071274469, dphi_k_st: 0.03325904113253449, dphi_a_st: -0.002460576484575592, dphi_a_sw: 0.012790563254274322, bias: -0.5725247377079423}
      swing_ankle: {phi_a_sw: -0.049124056154897656, dphi_a_sw: -0.09313839643078368, bias: 0.05899103534728137}
      hip_adduction: {phi_a_st: 0.158185910447803, dphi_a_st: 0.034837586663146916, phi_roll: -0.0021162653101025474, phi_yaw: -0.1089647491755361, phi_add: 0.08361416820180124, dphi_roll: 0.08117478295191345, dphi_yaw: 0.05093504216314601, dphi_add: -0.07898481321065447, bias: 0.24432908856369923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299440980079048, inter_leg: 0.9848242598202682, stance_knee: 1.0532603192360854, swing_knee: 0.8825896587233326, stance_ankle: 1.0130958065273314, swing_ankle: 0.9678030292953614, hip_adduction: 1.0046025860075767}
    pd_gains:
      upper_body: {kp: 36.86268605206705, kd: 1.0868564593991306}
      inter_leg: {kp: 28.061836364597845, kd: 0.2098185661420471}
      stance_knee: {kp: 39.655002874811785, kd: 1.28373790433359}
      swing_knee: {kp: 2.7534435197001197, kd: 0.08875328220869896}
      stance_ankle: {kp: 34.466740006837036, kd: 0.37816905606022444}
      swing_ankle: {kp: 6.8003115142296915, kd: 0.4679935114896946}
      hip_adduction: {kp: 15.516963432954643, kd: 1.04442413537509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03333679325937774, phi_a_st: -0.17976805357104203, dphi_b: -0.04759020765696949, dphi_k_st: 0.05051723827786595, dphi_k_sw: -0.016996511472821604, dphi_a_st: -0.0026363806858653643, bias: -0.47028246062402085}
      inter_leg: {phi_t_st: -0.0555164062362011, phi_il: 0.03506227520638454, phi_k_st: 0.053845739666074185, phi_k_sw: -0.19617634518752788, phi_a_st: 0.03527744198293593, dphi_il: -0.18887741868511615, bias: 0.5317866664567518}
      stance_knee: {phi_k_st: -0.003149938977136034, dphi_k_st: 0.08509866312395652, bias: 0.05326243046784229}
      swing_knee: {phi_k_sw: 0.06572589569515502, dphi_k_sw: 0.016100868245218856, bias: -0.13106792700555478}
      stance_ankle: {phi_b: -0.020103279155258884, phi_k_st: -0.018955319541124612, phi_a_st: 0.05075310472466817, phi_a_sw: 0.13415107847828325, dphi_t_st: -0.04890329958775723, dphi_il: -0.007346431880383835, dphi_k_st: 0.013086588216446308, dphi_a_st: -0.015632983588015334, dphi_a_sw: -0.00885512312767836, bias: -0.5380162715639658}
      swing_ankle: {phi_a_sw: 0.005237368826716642, dphi_a_sw: -0.0995559656652149, bias: 0.06034448314733579}
      hip_adduction: {phi_a_st: 0.15208066694288536, dphi_a_st: 0.025970386319469338, phi_roll: 0.023214076695308623, phi_yaw: -0.11199260393339933, phi_add: 0.07947968893931935, dphi_roll: 0.12003059655624579, dphi_yaw: 0.07125370132530816, dphi_add: -0.09023529501947541, bias: 0.21415359667662123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9929114336029351, inter_leg: 0.9945766442674089, stance_knee: 1.0404848424557431, swing_knee: 0.8408451080530148, stance_ankle: 1.0366409995664487, swing_ankle: 1.005032866261318, hip_adduction: 0.9595979292816768}
    pd_gains:
      upper_body: {kp: 36.857843909888565, kd: 1.0877820559959483}
      inter_leg: {kp: 28.00822946206206, kd: 0.21319659029901727}
      stance_knee: {kp: 39.62125632984724, kd: 1.273313130018021}
      swing_knee: {kp: 2.7676566891884278, kd: 0.08833533921468432}
      stance_ankle: {kp: 34.468841328377366, kd: 0.3962222510235937}
      swing_ankle: {kp: 6.793531408540586, kd: 0.42277976914724413}
      hip_adduction: {kp: 15.538520589570606, kd: 1.0494502812377062}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04918831502294238, phi_a_st: -0.16225852401376864, dphi_b: -0.025354124429248958, dphi_k_st: 0.050331911277392324, dphi_k_sw: -0.01391849015041687, dphi_a_st: -0.01277090675921159, bias: -0.45409617543223174}
      inter_leg: {phi_t_st: -0.04499942348338706, phi_il: 0.05919750128028265, phi_k_st: 0.04456849093933579, phi_k_sw: -0.11660026659395475, phi_a_st: 0.024961890832039268, dphi_il: -0.2088813060359566, bias: 0.5087511076858161}
      stance_knee: {phi_k_st: -0.013058302370457086, dphi_k_st: 0.062388613942892024, bias: 0.06355693458887098}
      swing_knee: {phi_k_sw: 0.07026793382519889, dphi_k_sw: 0.055137843182594876, bias: -0.1287928410946451}
      stance_ankle: {phi_b: -0.045222883458919214, phi_k_st: -0.006156449348958955, phi_a_st: 0.04316241862869848, phi_a_sw: 0.13740821498003877, dphi_t_st: -0.0679782444302719, dphi_il: -0.024298575722079007, dphi_k_st: 0.033458550333190784, dphi_a_st: 0.013046565999580458, dphi_a_sw: -0.00781389982575166, bias: -0.5946770335171319}
      swing_ankle: {phi_a_sw: -0.0661120151233674, dphi_a_sw: -0.05705034884460014, bias: 0.05327663901315416}
      hip_adduction: {phi_a_st: 0.13685966108343214, dphi_a_st: -0.043127050580731296, phi_roll: 0.00656883176610413, phi_yaw: -0.11379467421494047, phi_add: 0.12330320854144215, dphi_roll: 0.14304940621396486, dphi_yaw: 0.05885961263198463, dphi_add: -0.05430795344959269, bias: 0.198936037312191}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257195817122993, inter_leg: 1.0118331327726622, stance_knee: 1.0361535791943701, swing_knee: 0.8354991899704594, stance_ankle: 1.0353872641896922, swing_ankle: 1.0054192555205224, hip_adduction: 0.9714457327743149}
    pd_gains:
      upper_body: {kp: 36.85975951083988, kd: 1.1337063920416826}
      inter_leg: {kp: 28.02814848109429, kd: 0.2305855528362109}
      stance_knee: {kp: 39.64655384998699, kd: 1.3265397219957449}
      swing_knee: {kp: 2.773218009390917, kd: 0.10218538714767182}
      stance_ankle: {kp: 34.500153700748214, kd: 0.3965882504734736}
      swing_ankle: {kp: 6.794482963623555, kd: 0.43835823531075824}
      hip_adduction: {kp: 15.510176361459038, kd: 1.0599925608180059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042952944746209795, phi_a_st: -0.18519788126756187, dphi_b: -0.04404541333961713, dphi_k_st: 0.04602177521290458, dphi_k_sw: -0.0021714833438931658, dphi_a_st: -0.0003230586901864672, bias: -0.468036184640382}
      inter_leg: {phi_t_st: -0.043475869839951505, phi_il: 0.00717256811533917, phi_k_st: 0.061425722189161334, phi_k_sw: -0.13221467827834626, phi_a_st: -0.0015257406881176425, dphi_il: -0.18285718821457886, bias: 0.4965997889055624}
      stance_knee: {phi_k_st: -0.017716333298150908, dphi_k_st: 0.11030762349541658, bias: 0.07841876144842727}
      swing_knee: {phi_k_sw: 0.09512381189364504, dphi_k_sw: 0.058432308691056686, bias: -0.11834763808058352}
      stance_ankle: {phi_b: -0.050704573571851284, phi_k_st: 0.022668171671953865, phi_a_st: 0.043742182210358575, phi_a_sw: 0.11380216139091605, dphi_t_st: -0.08260753062816632, dphi_il: -0.03694415278135283, dphi_k_st: 0.03444916867043454, dphi_a_st: 0.014070874211483472, dphi_a_sw: -0.005588663990827887, bias: -0.5792775344405255}
      swing_ankle: {phi_a_sw: -0.06407448366711306, dphi_a_sw: -0.08126248402685306, bias: 0.060927632934305025}
      hip_adduction: {phi_a_st: 0.14201033948478095, dphi_a_st: -0.015454698997205831, phi_roll: -0.0019190573551506355, phi_yaw: -0.10910973635231082, phi_add: 0.08828094780191635, dphi_roll: 0.08477881011544303, dphi_yaw: 0.04932873590981823, dphi_add: -0.06313562003956427, bias: 0.22016327769223099}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 1.0006553250500274, inter_leg: 1.0027616103926908, stance_knee: 1.0082196132695276, swing_knee: 0.8316574335765733, stance_ankle: 1.0352514012276979, swing_ankle: 0.9706133021209108, hip_adduction: 0.9501150182490109}
    pd_gains:
      upper_body: {kp: 36.865425223457606, kd: 1.120893150194028}
      inter_leg: {kp: 28.04889226738727, kd: 0.20598614339084237}
      stance_knee: {kp: 39.64429097675559, kd: 1.2789871206619234}
      swing_knee: {kp: 2.7607346722927533, kd: 0.10164066483822284}
      stance_ankle: {kp: 34.478202096594394, kd: 0.368947899590854}
      swing_ankle: {kp: 6.789245052769355, kd: 0.4538889494644133}
      hip_adduction: {kp: 15.534195630221662, kd: 1.055917800999893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040558127680025154, phi_a_st: -0.16965644243343483, dphi_b: -0.04064643058709752, dphi_k_st: 0.058616341691953025, dphi_k_sw: -0.003206445574226037, dphi_a_st: 0.004301919918285879, bias: -0.46806014152491765}
      inter_leg: {phi_t_st: -0.03453011703516984, phi_il: -0.02582355058921887, phi_k_st: 0.05893356244453304, phi_k_sw: -0.14981775253486554, phi_a_st: 0.03165900226618672, dphi_il: -0.14774452421430362, bias: 0.5019042525561528}
      stance_knee: {phi_k_st: -0.017138378459346952, dphi_k_st: 0.08712144473904262, bias: 0.07999166257879137}
      swing_knee: {phi_k_sw: 0.09129608501150795, dphi_k_sw: 0.0021932105560004663, bias: -0.11941539552506635}
      stance_ankle: {phi_b: -0.04788762883750171, phi_k_st: 0.008435281580276512, phi_a_st: 0.046626885125745414, phi_a_sw: 0.11798960369869366, dphi_t_st: -0.06767818989704996, dphi_il: -0.027058463179746958, dphi_k_st: 0.026656628476450756, dphi_a_st: -0.004491465919681548, dphi_a_sw: 0.004628081903730122, bias: -0.5666098930220038}
      swing_ankle: {phi_a_sw: -0.05070679298056164, dphi_a_sw: -0.05295588903706367, bias: 0.06801330030346903}
      hip_adduction: {phi_a_st: 0.16224238802154298, dphi_a_st: -0.013406589735431775, phi_roll: 0.002414925374013084, phi_yaw: -0.1112665697222324, phi_add: 0.08298983087865901, dphi_roll: 0.1552957020964092, dphi_yaw: 0.03970894160782943, dphi_add: -0.07424364442580675, bias: 0.2083449104007603}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325738136241513, inter_leg: 0.9809784546231762, stance_knee: 1.037722901569363, swing_knee: 0.9015152611987475, stance_ankle: 1.0161762467844864, swing_ankle: 1.0067039966823468, hip_adduction: 0.9629691406913391}
    pd_gains:
      upper_body: {kp: 36.86794147606198, kd: 1.1216510596137625}
      inter_leg: {kp: 28.060406474017377, kd: 0.20265590316481125}
      stance_knee: {kp: 39.63101483239965, kd: 1.2876042668017549}
      swing_knee: {kp: 2.7695126294387022, kd: 0.09056164669737835}
      stance_ankle: {kp: 34.47825765849809, kd: 0.38267177326667623}
      swing_ankle: {kp: 6.790583509471969, kd: 0.43661396484234377}
      hip_adduction: {kp: 15.534664995350703, kd: 1.0248382747974158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034519564459388224, phi_a_st: -0.17544758064885627, dphi_b: -0.019978133474612345, dphi_k_st: 0.05899183091391819, dphi_k_sw: -0.01815203587915751, dphi_a_st: 0.0026434072136824896, bias: -0.4612218497964995}
      inter_leg: {phi_t_st: -0.040342286251261864, phi_il: 0.0400602866849923, phi_k_st: 0.053453223936425154, phi_k_sw: -0.17341825236299868, phi_a_st: 0.061156525594913164, dphi_il: -0.20568950473817396, bias: 0.5403654767641861}
      stance_knee: {phi_k_st: -0.009378665506128585, dphi_k_st: 0.09084290290497939, bias: 0.06954096049528417}
      swing_knee: {phi_k_sw: 0.08633857777535955, dphi_k_sw: 0.05586343784728579, bias: -0.11679489287611389}
      stance_ankle: {phi_b: -0.02227696871918699, phi_k_st: 0.012408462920720911, phi_a_st: 0.0476701924143436, phi_a_sw: 0.09065716617080502, dphi_t_st: -0.052950062216850814, dphi_il: -0.01838742925193378, dphi_k_st: 0.019321347257155383, dphi_a_st: 0.02004216821777958, dphi_a_sw: -0.008398536475946084, bias: -0.532005461685331}
      swing_ankle: {phi_a_sw: -0.057293437211026636, dphi_a_sw: -0.09023792480431837, bias: 0.053034683952661345}
      hip_adduction: {phi_a_st: 0.14356404496856454, dphi_a_st: 0.024858935003193836, phi_roll: -0.016781277372684634, phi_yaw: -0.09445122471614682, phi_add: 0.08758116594429387, dphi_roll: 0.15365006698373337, dphi_yaw: 0.04637511038188001, dphi_add: -0.08039291500330172, bias: 0.22118987606767918}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9900363230598075, inter_leg: 0.9953126942318434, stance_knee: 1.0058570337485797, swing_knee: 0.818449644354096, stance_ankle: 1.0198009366313916, swing_ankle: 0.9713108231858294, hip_adduction: 1.0097474347803361}
    pd_gains:
      upper_body: {kp: 36.86968742237517, kd: 1.1482305090618619}
      inter_leg: {kp: 28.043992874631375, kd: 0.2027865585129371}
      stance_knee: {kp: 39.64485508104771, kd: 1.3029452279198577}
      swing_knee: {kp: 2.7591475403092782, kd: 0.0892273597804296}
      stance_ankle: {kp: 34.473204700584475, kd: 0.38110727926199306}
      swing_ankle: {kp: 6.797184009269437, kd: 0.4521334526336072}
      hip_adduction: {kp: 15.519685202377307, kd: 1.0592170505816507}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03541649827855839, phi_a_st: -0.18109603310999, dphi_b: -0.042316971605131044, dphi_k_st: 0.05480710975528669, dphi_k_sw: -0.01791420248906283, dphi_a_st: 0.014539758508286755, bias: -0.463893560936524}
      inter_leg: {phi_t_st: -0.040258216015736564, phi_il: 0.05082028881636104, phi_k_st: 0.05649659984927032, phi_k_sw: -0.19563964781391682, phi_a_st: 0.0220792460810817, dphi_il: -0.19954138772231908, bias: 0.5301462995973292}
      stance_knee: {phi_k_st: -0.015144437718675734, dphi_k_st: 0.08983200071422269, bias: 0.07424830949165062}
      swing_knee: {phi_k_sw: 0.08687593556440795, dphi_k_sw: 0.02466956090176473, bias: -0.131167202123684}
      stance_ankle: {phi_b: -0.03659514349417327, phi_k_st: 0.017170412556632066, phi_a_st: 0.0780172966965675, phi_a_sw: 0.11632318422401978, dphi_t_st: -0.07400443070337936, dphi_il: -0.02010349848469629, dphi_k_st: 4.164202269132337e-05, dphi_a_st: 0.016720529343695202, dphi_a_sw: 0.022212719376942948, bias: -0.5444985505173278}
      swing_ankle: {phi_a_sw: -0.005128474562638846, dphi_a_sw: -0.10158345355353639, bias: 0.06875349754700989}
      hip_adduction: {phi_a_st: 0.15611817612349582, dphi_a_st: 0.01281299037607447, phi_roll: -0.01344140363694911, phi_yaw: -0.10533704730402466, phi_add: 0.08819054441836023, dphi_roll: 0.13006238156192326, dphi_yaw: 0.03743059863184272, dphi_add: -0.09614885299593269, bias: 0.21510054593806704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224301026561001, inter_leg: 1.0120367534607106, stance_knee: 1.0256578873725004, swing_knee: 0.8864686483936073, stance_ankle: 1.0191170422145295, swing_ankle: 0.9708228269206286, hip_adduction: 0.9739715628814436}
    pd_gains:
      upper_body: {kp: 36.86725729725416, kd: 1.0809582329712002}
      inter_leg: {kp: 28.055658852612705, kd: 0.20334771882423622}
      stance_knee: {kp: 39.64434854414702, kd: 1.25226453137576}
      swing_knee: {kp: 2.759684820675376, kd: 0.10224335272181406}
      stance_ankle: {kp: 34.47648905191149, kd: 0.3891815941155451}
      swing_ankle: {kp: 6.766681913639508, kd: 0.44637724240653925}
      hip_adduction: {kp: 15.494470630852815, kd: 1.0494772733346511}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03716772837839007, phi_a_st: -0.20689336592808868, dphi_b: -0.03190035330057609, dphi_k_st: 0.061429908144998824, dphi_k_sw: -0.029420522767256777, dphi_a_st: 0.0006866401205261612, bias: -0.4506276439759654}
      inter_leg: {phi_t_st: -0.05764375608943681, phi_il: 0.0390346473482626, phi_k_st: 0.06821970351314656, phi_k_sw: -0.12097456707916539, phi_a_st: 0.029391249979430815, dphi_il: -0.14505742976367192, bias: 0.48770939308293376}
      stance_knee: {phi_k_st: 0.0006485973229045027, dphi_k_st: 0.08432467306967859, bias: 0.0537587499939502}
      swing_knee: {phi_k_sw: 0.08410060702512838, dphi_k_sw: 0.02035918164344064, bias: -0.12282888266379191}
      stance_ankle: {phi_b: -0.02547439512644735, phi_k_st: 8.481184619335037e-05, phi_a_st: 0.052393886043792866, phi_a_sw: 0.12223385560711116, dphi_t_st: -0.05140870167967483, dphi_il: -0.008648027898416196, dphi_k_st: 0.0062023879080241205, dphi_a_st: 0.02481988258391756, dphi_a_sw: -0.010017503041783341, bias: -0.5385594201715104}
      swing_ankle: {phi_a_sw: -0.07791619521207102, dphi_a_sw: -0.10534055174218793, bias: 0.05645854861213189}
      hip_adduction: {phi_a_st: 0.13997362776873445, dphi_a_st: -0.10325176417858672, phi_roll: -0.004606373112315907, phi_yaw: -0.10207280472270754, phi_add: 0.08721076711826091, dphi_roll: 0.1415242289210293, dphi_yaw: 0.04503458137869373, dphi_add: -0.1026437001508536, bias: 0.22726235917495502}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 3c35b6bf92ded4ad
