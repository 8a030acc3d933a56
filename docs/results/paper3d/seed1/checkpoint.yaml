lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 272
generation: 272
evaluations: 40800
generation_rows: 272
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896, 64.45554545585536, 64.3648057604749, 63.30371374422939, 64.51338986752953, 63.803182832565966, 64.71568337466095, 64.48908529110517, 64.89909858318327, 64.07454145366516, 63.8938730928146, 63.195940177683596, 63.10575727218396, 63.62838482416201, 64.36060769163542, 64.70733291905566, 63.75966038579428, 65.38207601646126, 65.30852182598326, 65.03387137512254, 63.71561058688898, 64.4058822282398, 66.23948792948488, 65.74895539001281, 65.27623168179502, 65.54364192972652, 65.1803150299179, 65.03978060913379, 65.70397871526927, 65.2626346184303, 65.73527268689261, 66.38818303086033, 66.48565788949234, 65.88505818614081, 65.59588303413763, 64.97240093389308, 66.65345494724724, 65.70586000299787, 66.51142873829183, 66.71990823568923]
previous_elite_fitness: []
elite_generation: [222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267, 268, 269, 270, 271]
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
    learning_rates: {upper_body: 0.9902218012365508, inter_leg: 1.0149743305882282, stance_knee: 1.0412054787122225, swing_knee: 0.8379699318783925, stance_ankle: 1.014243974173257, swing_ankle: 0.9795514619955226, hip_adduction: 0.9477383781751361}
    pd_gains:
      upper_body: {kp: 36.90413750978633, kd: 1.1352344018478095}
      inter_leg: {kp: 28.03551351452397, kd: 0.1834947213780449}
      stance_knee: {kp: 39.62936999791141, kd: 1.2678264814105475}
      swing_knee: {kp: 2.7638241519220252, kd: 0.08650129436805823}
      stance_ankle: {kp: 34.478981844826116, kd: 0.37494328641066005}
      swing_ankle: {kp: 6.7936318346277735, kd: 0.4546962447065672}
      hip_adduction: {kp: 15.533364046334102, kd: 1.0455177607215802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036735022205176014, phi_a_st: -0.19219151650284375, dphi_b: -0.02504197389705225, dphi_k_st: 0.06754191533490103, dphi_k_sw: -0.028890818317159353, dphi_a_st: -0.005883061254215083, bias: -0.4687176500160815}
      inter_leg: {phi_t_st: -0.029507919443486956, phi_il: -0.02769251753881732, phi_k_st: 0.06756451025094992, phi_k_sw: -0.19507377988195262, phi_a_st: 0.04990788233457231, dphi_il: -0.16844919553165189, bias: 0.5378696008964087}
      stance_knee: {phi_k_st: -0.002771382705953618, dphi_k_st: 0.09231465240056566, bias: 0.059981770646190216}
      swing_knee: {phi_k_sw: 0.07554073463408739, dphi_k_sw: 0.004937068481819505, bias: -0.14159210226378804}
      stance_ankle: {phi_b: -0.04776563530060834, phi_k_st: 0.010554391373376937, phi_a_st: 0.040252326658692855, phi_a_sw: 0.11539999408901273, dphi_t_st: -0.06244240233583993, dphi_il: -0.04239549412107308, dphi_k_st: 0.040641968561864444, dphi_a_st: -0.0042309405123479825, dphi_a_sw: 0.0038336789595673952, bias: -0.5322878269866099}
      swing_ankle: {phi_a_sw: -0.053686029968308055, dphi_a_sw: -0.09693337885214219, bias: 0.07111659555545137}
      hip_adduction: {phi_a_st: 0.14788797640249807, dphi_a_st: -0.008502120158528501, phi_roll: 0.04789934661876608, phi_yaw: -0.09469568928213917, phi_add: 0.09348815177826393, dphi_roll: 0.15246933995351944, dphi_yaw: 0.07213685155813193, dphi_add: -0.07091916306894885, bias: 0.20409151417789742}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919888101856444, inter_leg: 0.9931502330001422, stance_knee: 0.9885045147757593, swing_knee: 0.8186648850497605, stance_ankle: 1.0204619725312485, swing_ankle: 0.9585040924403976, hip_adduction: 0.988464305641775}
    pd_gains:
      upper_body: {kp: 36.88092535953109, kd: 1.1424700513000081}
      inter_leg: {kp: 28.044554872194627, kd: 0.19272186066798389}
      stance_knee: {kp: 39.6285305770084, kd: 1.2609760782067059}
      swing_knee: {kp: 2.7591990934305435, kd: 0.08191039853105103}
      stance_ankle: {kp: 34.46457668330154, kd: 0.38185566900624646}
      swing_ankle: {kp: 6.78718146695645, kd: 0.43495174053687863}
      hip_adduction: {kp: 15.53280687743743, kd: 1.0578676448668447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043303760876129964, phi_a_st: -0.18048983208839683, dphi_b: -0.03529558741032655, dphi_k_st: 0.0657613766705667, dphi_k_sw: -0.02339522824243158, dphi_a_st: 0.006269002119536168, bias: -0.4770912852394782}
      inter_leg: {phi_t_st: -0.044746712955169285, phi_il: 0.0572938098875539, phi_k_st: 0.04061666395967094, phi_k_sw: -0.19591502743077469, phi_a_st: 0.05353742605317787, dphi_il: -0.1908292371873114, bias: 0.5401585770151458}
      stance_knee: {phi_k_st: -0.018316588567171558, dphi_k_st: 0.08500932879509675, bias: 0.07424745868241976}
      swing_knee: {phi_k_sw: 0.09370023048658986, dphi_k_sw: 0.02171904802397954, bias: -0.12357583862492019}
      stance_ankle: {phi_b: -0.04519434159492912, phi_k_st: -0.0016756454527458282, phi_a_st: 0.05186610802641492, phi_a_sw: 0.1126530903989492, dphi_t_st: -0.07155184894193627, dphi_il: -0.015216140833964368, dphi_k_st: 0.020566111939439025, dphi_a_st: 0.018805709267906055, dphi_a_sw: -0.001082986813353977, bias: -0.5525245204874484}
      swing_ankle: {phi_a_sw: 0.011527426400362837, dphi_a_sw: -0.10015000114476706, bias: 0.05749196996196771}
      hip_adduction: {phi_a_st: 0.15069166061867184, dphi_a_st: -0.026183537966362018, phi_roll: 0.029156637516558448, phi_yaw: -0.10352194153664614, phi_add: 0.08965517116334856, dphi_roll: 0.11726223603035724, dphi_yaw: 0.04440802377911873, dphi_add: -0.09883987738233836, bias: 0.2208036798484539}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308335113003021, inter_leg: 0.9643543345884288, stance_knee: 1.0363690029347608, swing_knee: 0.8826029919550709, stance_ankle: 1.0132411494891744, swing_ankle: 1.0038604449879864, hip_adduction: 0.9788598189360853}
    pd_gains:
      upper_body: {kp: 36.85531744501453, kd: 1.1451153161954022}
      inter_leg: {kp: 28.046060574414593, kd: 0.19947866870285594}
      stance_knee: {kp: 39.62963522257751, kd: 1.2802481916003472}
      swing_knee: {kp: 2.758457956200059, kd: 0.08467784266734778}
      stance_ankle: {kp: 34.46292699472968, kd: 0.36925293957334715}
      swing_ankle: {kp: 6.757286658878347, kd: 0.43301398789612733}
      hip_adduction: {kp: 15.538980784375338, kd: 1.0350649317702005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040525850866960866, phi_a_st: -0.20453333668052584, dphi_b: -0.02179537497631089, dphi_k_st: 0.054729862515242284, dphi_k_sw: -0.03987018059425923, dphi_a_st: 0.02012851662505428, bias: -0.4759998356045639}
      inter_leg: {phi_t_st: -0.0372222079431793, phi_il: 0.04379860151190201, phi_k_st: 0.04118107833150101, phi_k_sw: -0.19730880966283926, phi_a_st: 0.061913513304402666, dphi_il: -0.17490802075457337, bias: 0.5386351471740108}
      stance_knee: {phi_k_st: -0.029218055737508415, dphi_k_st: 0.0977285288691749, bias: 0.06933983918500711}
      swing_knee: {phi_k_sw: 0.0898237612680793, dphi_k_sw: 0.056515569382532806, bias: -0.12188716574031563}
      stance_ankle: {phi_b: -0.05109641842197876, phi_k_st: 0.012374118221360452, phi_a_st: 0.046673598872102706, phi_a_sw: 0.11261776387694263, dphi_t_st: -0.05873653293307983, dphi_il: -0.03220115948205962, dphi_k_st: 0.024136385247504517, dphi_a_st: 0.0038081493633795637, dphi_a_sw: 0.00951814092286865, bias: -0.5492490374798648}
      swing_ankle: {phi_a_sw: 0.015975465521439955, dphi_a_sw: -0.10187203175692723, bias: 0.07304995586965024}
      hip_adduction: {phi_a_st: 0.14131521906693112, dphi_a_st: 0.014991187750238475, phi_roll: 0.030165139370480876, phi_yaw: -0.10531724746848511, phi_add: 0.13160561181096214, dphi_roll: 0.13768012447723016, dphi_yaw: 0.0641783283411446, dphi_add: -0.0771953907514715, bias: 0.2265115305370088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9177192725920572, inter_leg: 0.9924482340547718, stance_knee: 1.0478235308758965, swing_knee: 0.8490278418704161, stance_ankle: 1.0075593870054889, swing_ankle: 0.9832198023004083, hip_adduction: 1.0296656240194502}
    pd_gains:
      upper_body: {kp: 36.89523051158208, kd: 1.124540413026022}
      inter_leg: {kp: 28.0695729043678, kd: 0.20147730694069468}
      stance_knee: {kp: 39.629303816736346, kd: 1.27643561878209}
      swing_knee: {kp: 2.7541377363852733, kd: 0.08813401809428213}
      stance_ankle: {kp: 34.45450479299854, kd: 0.36609150460503675}
      swing_ankle: {kp: 6.800614184331934, kd: 0.4515699978299277}
      hip_adduction: {kp: 15.527573713939324, kd: 1.0427141007374703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04617397040324031, phi_a_st: -0.16880859003298618, dphi_b: -0.02947741237004036, dphi_k_st: 0.06551384555685888, dphi_k_sw: -0.03704999698340789, dphi_a_st: 0.013318612655082586, bias: -0.47935218331741236}
      inter_leg: {phi_t_st: -0.014410533477207894, phi_il: 0.04007580902496969, phi_k_st: 0.05453079752321153, phi_k_sw: -0.20232957479536012, phi_a_st: 0.07043415785116745, dphi_il: -0.1932346541728287, bias: 0.5381930224267744}
      stance_knee: {phi_k_st: 0.006595260892308155, dphi_k_st: 0.08640311775479177, bias: 0.06518252038163139}
      swing_knee: {phi_k_sw: 0.07954054502293532, dphi_k_sw: 0.02132141533142561, bias: -0.14490077227726703}
      stance_ankle: {phi_b: -0.03751444893968493, phi_k_st: 0.010655200195866774, phi_a_st: 0.04663297127880234, phi_a_sw: 0.10706694959273277, dphi_t_st: -0.05519112546496183, dphi_il: -0.018715831074110914, dphi_k_st: 0.020595603244357615, dphi_a_st: -0.003518031089425938, dphi_a_sw: 0.008749800390683687, bias: -0.5539561718851264}
      swing_ankle: {phi_a_sw: 0.02684249289229676, dphi_a_sw: -0.10481209032958039, bias: 0.05942821375320772}
      hip_adduction: {phi_a_st: 0.16967228698837938, dphi_a_st: 0.022700152178032992, phi_roll: 0.010397381465281609, phi_yaw: -0.09815239666107836, phi_add: 0.12055868066392794, dphi_roll: 0.1126224553084003, dphi_yaw: 0.017312481211066627, dphi_add: -0.0816628811276255, bias: 0.22000466388984477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9282956257496747, inter_leg: 0.9899153811836535, stance_knee: 1.015526608178998, swing_knee: 0.8178157593123856, stance_ankle: 1.0121027884905243, swing_ankle: 0.9549580083415182, hip_adduction: 1.0098894069402715}
    pd_gains:
      upper_body: {kp: 36.855322462161034, kd: 1.137612447146422}
      inter_leg: {kp: 28.05735758912723, kd: 0.20671334893804463}
      stance_knee: {kp: 39.63557792083042, kd: 1.297645444112819}
      swing_knee: {kp: 2.7564896374449077, kd: 0.08229525896430417}
      stance_ankle: {kp: 34.44835064659251, kd: 0.35592869633069446}
      swing_ankle: {kp: 6.778873589989521, kd: 0.45654161683247674}
      hip_adduction: {kp: 15.545328794763483, kd: 1.0522617320220693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04453639581024043, phi_a_st: -0.21077136275645192, dphi_b: -0.033455166248271766, dphi_k_st: 0.06245377675978119, dphi_k_sw: -0.037768689451506174, dphi_a_st: 0.00367071815900901, bias: -0.4873366868923492}
      inter_leg: {phi_t_st: -0.046385476949724634, phi_il: 0.002523415972507016, phi_k_st: 0.05044118904857378, phi_k_sw: -0.19183364965226285, phi_a_st: 0.07340928492821659, dphi_il: -0.20057441345938234, bias: 0.5412353437834674}
      stance_knee: {phi_k_st: -0.02001274070328053, dphi_k_st: 0.09950295171458619, bias: 0.07111128700751401}
      swing_knee: {phi_k_sw: 0.08778790606593843, dphi_k_sw: 0.057371991376738256, bias: -0.12154272628890062}
      stance_ankle: {phi_b: -0.04922384205626014, phi_k_st: 0.009614611052944774, phi_a_st: 0.05144119426287448, phi_a_sw: 0.11762780280606158, dphi_t_st: -0.07219371122781088, dphi_il: -0.021705580312544343, dphi_k_st: 0.022257927628215334, dphi_a_st: -0.01777326369799556, dphi_a_sw: -0.002439952361544583, bias: -0.5577692795315016}
      swing_ankle: {phi_a_sw: 0.026743161773202396, dphi_a_sw: -0.0945396631677102, bias: 0.08203379955038802}
      hip_adduction: {phi_a_st: 0.13996066162862275, dphi_a_st: 0.01040606294424735, phi_roll: -0.006525133765337485, phi_yaw: -0.09946327791775392, phi_add: 0.0810974420827171, dphi_roll: 0.15859151617279474, dphi_yaw: 0.04032465282345801, dphi_add: -0.09180731487992179, bias: 0.23957095621306096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9173422408263336, inter_leg: 0.9819286277704414, stance_knee: 1.0426967786970143, swing_knee: 0.8372667595057417, stance_ankle: 1.0333581009735238, swing_ankle: 0.9909322036073517, hip_adduction: 1.014632250392696}
    pd_gains:
      upper_body: {kp: 36.90872383392501, kd: 1.1068892635014869}
      inter_leg: {kp: 28.060797328972203, kd: 0.19842467174321762}
      stance_knee: {kp: 39.62990637338135, kd: 1.2845786461269575}
      swing_knee: {kp: 2.7525860580234616, kd: 0.09198726843655973}
      stance_ankle: {kp: 34.468842280139384, kd: 0.3788797561706025}
      swing_ankle: {kp: 6.801701403213844, kd: 0.44730001570143907}
      hip_adduction: {kp: 15.537543411444865, kd: 1.0501855975678211}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0503877263413723, phi_a_st: -0.1736273376496274, dphi_b: -0.02271836192652388, dphi_k_st: 0.05598180768532908, dphi_k_sw: -0.03856091603040004, dphi_a_st: 0.0061641811884865245, bias: -0.47000557140860316}
      inter_leg: {phi_t_st: -0.045168881854350564, phi_il: 0.012029889460469668, phi_k_st: 0.04991049989008218, phi_k_sw: -0.1914349277430225, phi_a_st: 0.05624424029727526, dphi_il: -0.18594672572546975, bias: 0.5369411943569703}
      stance_knee: {phi_k_st: -0.005575081792877913, dphi_k_st: 0.08104581216245679, bias: 0.07028495024981882}
      swing_knee: {phi_k_sw: 0.06642686162614336, dphi_k_sw: 0.02147167530884314, bias: -0.1476314501845533}
      stance_ankle: {phi_b: -0.044269682190623674, phi_k_st: 0.02469945922289276, phi_a_st: 0.0638706277563977, phi_a_sw: 0.11500499364600368, dphi_t_st: -0.0640568441205123, dphi_il: -0.026502715697357147, dphi_k_st: 0.011710759924194809, dphi_a_st: 0.0015622604913884631, dphi_a_sw: -0.0002989828077491954, bias: -0.557795854252549}
      swing_ankle: {phi_a_sw: -0.01393686051191475, dphi_a_sw: -0.09930367742416227, bias: 0.05936024771361141}
      hip_adduction: {phi_a_st: 0.15296574236531083, dphi_a_st: 0.019575042555082828, phi_roll: 0.008388635640571017, phi_yaw: -0.10097689027597434, phi_add: 0.08448512577876062, dphi_roll: 0.11837642913843303, dphi_yaw: 0.050211173006393946, dphi_add: -0.08634264364790076, bias: 0.22311470221933954}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8867036547293069, inter_leg: 0.9886635430882702, stance_knee: 0.9897717476448534, swing_knee: 0.8250006199163928, stance_ankle: 1.0088585995117005, swing_ankle: 0.9894136033023347, hip_adduction: 0.9794832079057136}
    pd_gains:
      upper_body: {kp: 36.912771704814986, kd: 1.1231981226592487}
      inter_leg: {kp: 28.055267600383573, kd: 0.17956303150006628}
      stance_knee: {kp: 39.63316796614466, kd: 1.2784995090950488}
      swing_knee: {kp: 2.7688336207417703, kd: 0.08693237956414826}
      stance_ankle: {kp: 34.46855890334651, kd: 0.3697675894907367}
      swing_ankle: {kp: 6.814049567069919, kd: 0.44904244591176024}
      hip_adduction: {kp: 15.535806751009547, kd: 1.0422037592028388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050171945067563506, phi_a_st: -0.1783970013510883, dphi_b: -0.0359758885685692, dphi_k_st: 0.061750677296361814, dphi_k_sw: -0.0395723594060834, dphi_a_st: -0.010804893110953395, bias: -0.48498035506988757}
      inter_leg: {phi_t_st: -0.03567321842155281, phi_il: 0.022180487025444274, phi_k_st: 0.03557774565629636, phi_k_sw: -0.21308467502767486, phi_a_st: 0.0542896182584563, dphi_il: -0.19884555212800273, bias: 0.5454169163452852}
      stance_knee: {phi_k_st: -0.0068868744303809655, dphi_k_st: 0.10974889667612443, bias: 0.06859201071763635}
      swing_knee: {phi_k_sw: 0.08518868904625182, dphi_k_sw: 0.029543538252782345, bias: -0.13307745743318483}
      stance_ankle: {phi_b: -0.03241583481775082, phi_k_st: 0.0009279947847934157, phi_a_st: 0.028503947385205147, phi_a_sw: 0.13489438089263295, dphi_t_st: -0.08119890333064683, dphi_il: -0.014447225706857487, dphi_k_st: 0.03033071495513382, dphi_a_st: -0.0013551865037240603, dphi_a_sw: -0.010467841891934478, bias: -0.5319976170103929}
      swing_ankle: {phi_a_sw: -0.03826899150171972, dphi_a_sw: -0.12005334343124571, bias: 0.057857505875747645}
      hip_adduction: {phi_a_st: 0.14213721287556214, dphi_a_st: 0.004936245971659797, phi_roll: 0.03590303648972462, phi_yaw: -0.10468208000084356, phi_add: 0.13353351957756324, dphi_roll: 0.15330767805986464, dphi_yaw: 0.03696543732012328, dphi_add: -0.061005544067457194, bias: 0.22158016942450995}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360653913825966, inter_leg: 0.9673256206860503, stance_knee: 1.051042700510807, swing_knee: 0.8402288342743826, stance_ankle: 1.0171135338755397, swing_ankle: 0.9946027191860565, hip_adduction: 0.9912861681724157}
    pd_gains:
      upper_body: {kp: 36.86865100962148, kd: 1.1129261267895683}
      inter_leg: {kp: 28.0736280662582, kd: 0.20705670333385492}
      stance_knee: {kp: 39.63553304873591, kd: 1.2885060243705575}
      swing_knee: {kp: 2.7578584574990646, kd: 0.07343749019128391}
      stance_ankle: {kp: 34.44869914370346, kd: 0.35919973398233784}
      swing_ankle: {kp: 6.816598874265477, kd: 0.4530608473401537}
      hip_adduction: {kp: 15.53325751040002, kd: 1.0470224439760416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0437910039811247, phi_a_st: -0.20553890500440897, dphi_b: -0.02080329257653347, dphi_k_st: 0.05669245669696284, dphi_k_sw: -0.034769111054836495, dphi_a_st: 0.01406442921522313, bias: -0.47056273172029855}
      inter_leg: {phi_t_st: -0.041537556846375584, phi_il: 0.012535243132503798, phi_k_st: 0.04507172159664905, phi_k_sw: -0.2106484443881677, phi_a_st: 0.06599630286623816, dphi_il: -0.1727481105384137, bias: 0.5436257510477692}
      stance_knee: {phi_k_st: -0.007140299359007088, dphi_k_st: 0.08249880116050745, bias: 0.07746337877342668}
      swing_knee: {phi_k_sw: 0.06859686458189672, dphi_k_sw: 0.020279457725493243, bias: -0.1280048915871039}
      stance_ankle: {phi_b: -0.058985363075468436, phi_k_st: 0.014753726050766339, phi_a_st: 0.04169211590928889, phi_a_sw: 0.09577386942173055, dphi_t_st: -0.06679362866953718, dphi_il: -0.032218728405988474, dphi_k_st: 0.03471465599967721, dphi_a_st: -0.003062123909298633, dphi_a_sw: 0.00663555381011152, bias: -0.5552265438873839}
      swing_ankle: {phi_a_sw: 0.012176286511761785, dphi_a_sw: -0.09837403189628793, bias: 0.07341290090873094}
      hip_adduction: {phi_a_st: 0.14031806941292954, dphi_a_st: 0.026806060253747065, phi_roll: 0.03328164793280808, phi_yaw: -0.10998996092333038, phi_add: 0.06596484421644463, dphi_roll: 0.13162836057527405, dphi_yaw: 0.03490739909111842, dphi_add: -0.11857494479900929, bias: 0.23594024933927865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375877421241162, inter_leg: 0.9646897411825379, stance_knee: 1.0539270863301813, swing_knee: 0.8368704814699119, stance_ankle: 1.0250987877690612, swing_ankle: 0.9927065166827748, hip_adduction: 0.9878315095020196}
    pd_gains:
      upper_body: {kp: 36.8752600356659, kd: 1.1147106782941238}
      inter_leg: {kp: 28.073303253927993, kd: 0.20964906662683047}
      stance_knee: {kp: 39.6272530297668, kd: 1.2848096659056993}
      swing_knee: {kp: 2.7491343770793613, kd: 0.07265387489776255}
      stance_ankle: {kp: 34.44735072578484, kd: 0.35696848695732447}
      swing_ankle: {kp: 6.8130825323748, kd: 0.4482456030774172}
      hip_adduction: {kp: 15.535922097752715, kd: 1.0469914007883196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04175548445579829, phi_a_st: -0.20440463925854727, dphi_b: -0.015545299120606747, dphi_k_st: 0.06023663476290574, dphi_k_sw: -0.04288069304698521, dphi_a_st: 0.016017912970214473, bias: -0.47450857749531306}
      inter_leg: {phi_t_st: -0.04711379678328859, phi_il: 0.00713809534619765, phi_k_st: 0.04623473066115051, phi_k_sw: -0.20818232413398216, phi_a_st: 0.05969827304985579, dphi_il: -0.1719982588417216, bias: 0.5387703596225109}
      stance_knee: {phi_k_st: -0.0077358911787450335, dphi_k_st: 0.08843918424872416, bias: 0.08158777071974302}
      swing_knee: {phi_k_sw: 0.06814171627544573, dphi_k_sw: 0.021493961347125206, bias: -0.12489169301080591}
      stance_ankle: {phi_b: -0.06008638031738716, phi_k_st: 0.01666902886102886, phi_a_st: 0.04029298480221793, phi_a_sw: 0.09599046461428361, dphi_t_st: -0.06121085804483122, dphi_il: -0.031633295546072415, dphi_k_st: 0.034954953824796395, dphi_a_st: 0.0060746778264037585, dphi_a_sw: 0.0026501462987531185, bias: -0.5527598295213445}
      swing_ankle: {phi_a_sw: 0.013759538592809359, dphi_a_sw: -0.09686064178796082, bias: 0.0831325456254896}
      hip_adduction: {phi_a_st: 0.15016288693992622, dphi_a_st: 0.03958982612935697, phi_roll: 0.03337899638430152, phi_yaw: -0.10975141379543174, phi_add: 0.06267759979847004, dphi_roll: 0.13602403958921352, dphi_yaw: 0.023240959396303607, dphi_add: -0.1171789666920256, bias: 0.23225700784612832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9223085813327708, inter_leg: 0.9649976153868673, stance_knee: 1.0251780730614906, swing_knee: 0.8471261369659974, stance_ankle: 1.0409631900230736, swing_ankle: 0.9691177467052591, hip_adduction: 0.989124952208037}
    pd_gains:
      upper_body: {kp: 36.862750778081434, kd: 1.1076702017696256}
      inter_leg: {kp: 28.07287097265294, kd: 0.19644803415003717}
      stance_knee: {kp: 39.63573215731966, kd: 1.2862684401760294}
      swing_knee: {kp: 2.7401995960443473, kd: 0.09540104959399189}
      stance_ankle: {kp: 34.453433064167534, kd: 0.38226529325502717}
      swing_ankle: {kp: 6.796302341177453, kd: 0.46225695830554}
      hip_adduction: {kp: 15.54738204568052, kd: 1.0475135864874028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047115825315556706, phi_a_st: -0.2114875912812952, dphi_b: -0.014989604896092426, dphi_k_st: 0.06201943312973898, dphi_k_sw: -0.041041475971632754, dphi_a_st: 0.03142262612701083, bias: -0.4740932061692154}
      inter_leg: {phi_t_st: -0.03827019157357881, phi_il: 0.015303122936190773, phi_k_st: 0.0603326146709438, phi_k_sw: -0.2020834650357126, phi_a_st: 0.055847362364324894, dphi_il: -0.18325127994110252, bias: 0.5277537281943129}
      stance_knee: {phi_k_st: -0.01147652895549018, dphi_k_st: 0.08261881415168365, bias: 0.06285403055401201}
      swing_knee: {phi_k_sw: 0.07956425139051856, dphi_k_sw: 0.02049312455871086, bias: -0.12827805459434993}
      stance_ankle: {phi_b: -0.05334654745268269, phi_k_st: 0.012872046691064436, phi_a_st: 0.036993328106493084, phi_a_sw: 0.1227344129516227, dphi_t_st: -0.04931389976496066, dphi_il: -0.01556629362124192, dphi_k_st: 0.02567628460405316, dphi_a_st: 0.00024685068237710183, dphi_a_sw: 0.0007681664989546261, bias: -0.5614314479728874}
      swing_ankle: {phi_a_sw: 0.012542401518818951, dphi_a_sw: -0.08613348055369348, bias: 0.08572551310483029}
      hip_adduction: {phi_a_st: 0.15765192289518343, dphi_a_st: 0.022799807862641606, phi_roll: 0.006130730619686133, phi_yaw: -0.10876714561641107, phi_add: 0.08824908217125885, dphi_roll: 0.11594282652572974, dphi_yaw: 0.04547522043265745, dphi_add: -0.0969604625413108, bias: 0.23183724845353168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206458417318208, inter_leg: 1.0193977829943237, stance_knee: 1.035099646011003, swing_knee: 0.8360130536947252, stance_ankle: 1.0230522678405463, swing_ankle: 0.9713250898145899, hip_adduction: 0.9781582946219612}
    pd_gains:
      upper_body: {kp: 36.90649668633288, kd: 1.127232563959964}
      inter_leg: {kp: 28.05503736700262, kd: 0.2018900510431671}
      stance_knee: {kp: 39.61262903149683, kd: 1.2945969440101732}
      swing_knee: {kp: 2.730852066857593, kd: 0.08114470546978053}
      stance_ankle: {kp: 34.45962345618967, kd: 0.3770773637589084}
      swing_ankle: {kp: 6.777434514763197, kd: 0.4570101560898767}
      hip_adduction: {kp: 15.525257156871092, kd: 1.0532102800869694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038286837983044074, phi_a_st: -0.21178570729713528, dphi_b: -0.03540794042548749, dphi_k_st: 0.05170367021702931, dphi_k_sw: -0.045727462665883255, dphi_a_st: 0.011689971939549007, bias: -0.4944250338148982}
      inter_leg: {phi_t_st: -0.028856507214486606, phi_il: 0.019627547485966054, phi_k_st: 0.04996754581790516, phi_k_sw: -0.19212455719151422, phi_a_st: 0.0815154151155825, dphi_il: -0.18485431644287015, bias: 0.5381749377995182}
      stance_knee: {phi_k_st: -0.02546968804154188, dphi_k_st: 0.11431989557315708, bias: 0.07694460268879184}
      swing_knee: {phi_k_sw: 0.0871187243520965, dphi_k_sw: 0.032261265330529997, bias: -0.12858644155499804}
      stance_ankle: {phi_b: -0.028650208051900567, phi_k_st: 0.02323440312312376, phi_a_st: 0.051577554867608025, phi_a_sw: 0.1038859645121324, dphi_t_st: -0.06316755136885974, dphi_il: -0.025475243587477592, dphi_k_st: 0.03515986498431644, dphi_a_st: -0.0038432034549259423, dphi_a_sw: 0.005953097808456524, bias: -0.5324917145243865}
      swing_ankle: {phi_a_sw: 0.028401725239536067, dphi_a_sw: -0.09662186052311642, bias: 0.07319153526114718}
      hip_adduction: {phi_a_st: 0.14293172657030592, dphi_a_st: 0.022589069650366146, phi_roll: 0.05179903613738016, phi_yaw: -0.10652116128068065, phi_add: 0.06024787475879669, dphi_roll: 0.13505713764649285, dphi_yaw: 0.012725909108306468, dphi_add: -0.1197786263399175, bias: 0.2644343408007816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9156932095716666, inter_leg: 0.9649976153868673, stance_knee: 1.032073586071494, swing_knee: 0.8476698464880301, stance_ankle: 1.0409631900230736, swing_ankle: 0.9921359016399266, hip_adduction: 0.9693614318314109}
    pd_gains:
      upper_body: {kp: 36.89454433996465, kd: 1.1080872316129187}
      inter_leg: {kp: 28.07287097265294, kd: 0.16707881108356007}
      stance_knee: {kp: 39.63273409125685, kd: 1.280771281876957}
      swing_knee: {kp: 2.7401995960443473, kd: 0.08630826174808737}
      stance_ankle: {kp: 34.448325990968556, kd: 0.37174555015649574}
      swing_ankle: {kp: 6.796302341177453, kd: 0.4747730198991018}
      hip_adduction: {kp: 15.54738204568052, kd: 1.04233558667912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03155508157530385, phi_a_st: -0.2114875912812952, dphi_b: -0.029148580891110446, dphi_k_st: 0.06682155638518945, dphi_k_sw: -0.03436876924422763, dphi_a_st: 0.024217904292489954, bias: -0.4740932061692154}
      inter_leg: {phi_t_st: -0.05027193885413125, phi_il: 0.015303122936190773, phi_k_st: 0.06016547194526685, phi_k_sw: -0.21532374955354328, phi_a_st: 0.06388189359459173, dphi_il: -0.18325127994110252, bias: 0.5409473135350752}
      stance_knee: {phi_k_st: -0.021087092842269322, dphi_k_st: 0.08261881415168365, bias: 0.06285403055401201}
      swing_knee: {phi_k_sw: 0.06431487664197715, dphi_k_sw: 0.02520596660333284, bias: -0.14202562773137353}
      stance_ankle: {phi_b: -0.052208475946108224, phi_k_st: 0.012872046691064436, phi_a_st: 0.06690687672741173, phi_a_sw: 0.09609425773996318, dphi_t_st: -0.06937607581486069, dphi_il: -0.026495341111538596, dphi_k_st: 0.020849634045070717, dphi_a_st: 0.015790942162792365, dphi_a_sw: 0.00029144772069332253, bias: -0.555870873946312}
      swing_ankle: {phi_a_sw: 0.015097222800749566, dphi_a_sw: -0.09387119153466982, bias: 0.054009610579427825}
      hip_adduction: {phi_a_st: 0.15163239583888857, dphi_a_st: 0.04450533828197087, phi_roll: 0.012743011433139788, phi_yaw: -0.10036195267720963, phi_add: 0.07846391817504567, dphi_roll: 0.12063393106834888, dphi_yaw: 0.016026523315625575, dphi_add: -0.0969604625413108, bias: 0.2313718855206376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257562851308517, inter_leg: 0.9807266810092942, stance_knee: 1.03956709150125, swing_knee: 0.8560145664286612, stance_ankle: 1.0194586237371246, swing_ankle: 0.9843157862438188, hip_adduction: 0.9820282183626092}
    pd_gains:
      upper_body: {kp: 36.884894625436836, kd: 1.100521778888082}
      inter_leg: {kp: 28.07048628099554, kd: 0.2005224776191416}
      stance_knee: {kp: 39.64725152149187, kd: 1.2846061157489184}
      swing_knee: {kp: 2.731432355727964, kd: 0.08822207513577054}
      stance_ankle: {kp: 34.479367309861495, kd: 0.3785730392662291}
      swing_ankle: {kp: 6.79476738201642, kd: 0.4600961272953034}
      hip_adduction: {kp: 15.525606646941306, kd: 1.0394703206741833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042442704415176946, phi_a_st: -0.21559604044692013, dphi_b: -0.012802033976756834, dphi_k_st: 0.055469565638517924, dphi_k_sw: -0.04786193229736329, dphi_a_st: 0.01010993211329741, bias: -0.47212512670407786}
      inter_leg: {phi_t_st: -0.045921608123952753, phi_il: 0.015576181604253666, phi_k_st: 0.03978346430916915, phi_k_sw: -0.20198381700427107, phi_a_st: 0.046288159498510166, dphi_il: -0.1831249513742689, bias: 0.5377495231943639}
      stance_knee: {phi_k_st: -0.022575920751193305, dphi_k_st: 0.08392243172457212, bias: 0.0802946896093796}
      swing_knee: {phi_k_sw: 0.055838867388245304, dphi_k_sw: 0.021387519972964373, bias: -0.12941864447154763}
      stance_ankle: {phi_b: -0.0400571621075617, phi_k_st: 0.016567929932588956, phi_a_st: 0.032243035447235856, phi_a_sw: 0.08411639831034824, dphi_t_st: -0.06704237702278837, dphi_il: -0.0033990912427096067, dphi_k_st: 0.03328236883877076, dphi_a_st: 0.01000617083507542, dphi_a_sw: 0.012093656885389997, bias: -0.5652430204011658}
      swing_ankle: {phi_a_sw: 0.009593683360132629, dphi_a_sw: -0.07680846117753144, bias: 0.09208172573377527}
      hip_adduction: {phi_a_st: 0.14921609761709015, dphi_a_st: 0.046801187593220064, phi_roll: 0.015511758086805383, phi_yaw: -0.1144724945143384, phi_add: 0.08337908674702706, dphi_roll: 0.1688664485346531, dphi_yaw: 0.017314918867524065, dphi_add: -0.07671075462935635, bias: 0.2249343035897862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330786365693996, inter_leg: 0.9999082959036567, stance_knee: 1.0189548142052596, swing_knee: 0.8650570326184447, stance_ankle: 1.0168705644638938, swing_ankle: 0.9698587651053041, hip_adduction: 0.9845821218928303}
    pd_gains:
      upper_body: {kp: 36.89163845867954, kd: 1.1303310060197576}
      inter_leg: {kp: 28.072448848549225, kd: 0.2110209846774613}
      stance_knee: {kp: 39.62847828810063, kd: 1.2859124897404786}
      swing_knee: {kp: 2.750281788668096, kd: 0.08254196919042231}
      stance_ankle: {kp: 34.45884900135426, kd: 0.370416016669267}
      swing_ankle: {kp: 6.779567886824771, kd: 0.42595338078210887}
      hip_adduction: {kp: 15.551368181815155, kd: 1.0433550311225857}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044763620663254206, phi_a_st: -0.21157611862222123, dphi_b: -0.03784171010765645, dphi_k_st: 0.07415398440359011, dphi_k_sw: -0.014989169927507947, dphi_a_st: 0.028186811540836028, bias: -0.46503632659223604}
      inter_leg: {phi_t_st: -0.03350060464199339, phi_il: 0.02243602660042993, phi_k_st: 0.046087100076283305, phi_k_sw: -0.18884283719285025, phi_a_st: 0.07043459618713924, dphi_il: -0.17893077279325892, bias: 0.5396927400296285}
      stance_knee: {phi_k_st: -0.011441004687882256, dphi_k_st: 0.07493392206981198, bias: 0.07477486065211623}
      swing_knee: {phi_k_sw: 0.07755655720822069, dphi_k_sw: 0.027016104984290062, bias: -0.1237732011089385}
      stance_ankle: {phi_b: -0.05411483096226119, phi_k_st: -0.005421851735006219, phi_a_st: 0.044523850646471894, phi_a_sw: 0.1114406187912393, dphi_t_st: -0.059145167735346525, dphi_il: 0.0029154189853931537, dphi_k_st: 0.019368135167164246, dphi_a_st: 0.01896155826208527, dphi_a_sw: -0.009381033687310787, bias: -0.5506039880189593}
      swing_ankle: {phi_a_sw: -0.005587094319623995, dphi_a_sw: -0.08871716368800169, bias: 0.07455684340197975}
      hip_adduction: {phi_a_st: 0.16235424655979777, dphi_a_st: 0.025574504022899503, phi_roll: -0.0004971672153724783, phi_yaw: -0.0944338237186403, phi_add: 0.0913333431580371, dphi_roll: 0.15639525761688394, dphi_yaw: 0.018320840515324625, dphi_add: -0.11278016251006452, bias: 0.21922752699779235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9051778487876277, inter_leg: 0.9875901587865357, stance_knee: 1.0535524744680251, swing_knee: 0.8678907108749409, stance_ankle: 1.0496946873323205, swing_ankle: 0.9625287048510662, hip_adduction: 1.0099187548411237}
    pd_gains:
      upper_body: {kp: 36.9222086846624, kd: 1.112280079413945}
      inter_leg: {kp: 28.0550081391595, kd: 0.21758038815452177}
      stance_knee: {kp: 39.66224813239092, kd: 1.2694824878459885}
      swing_knee: {kp: 2.748523304378103, kd: 0.08892369662594193}
      stance_ankle: {kp: 34.46873564219732, kd: 0.3595160499221677}
      swing_ankle: {kp: 6.812846691350018, kd: 0.4458809402111083}
      hip_adduction: {kp: 15.497894622686548, kd: 1.0442837042649418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05171504959723618, phi_a_st: -0.18169734444082972, dphi_b: -0.02143308688952531, dphi_k_st: 0.061260728327378416, dphi_k_sw: -0.034757679962852187, dphi_a_st: 0.018934092672059602, bias: -0.4640428365492642}
      inter_leg: {phi_t_st: -0.04655643362459451, phi_il: 0.002455674926496833, phi_k_st: 0.05469647428842541, phi_k_sw: -0.20335325308339441, phi_a_st: 0.05749255212777901, dphi_il: -0.21648486006839793, bias: 0.5599203309787563}
      stance_knee: {phi_k_st: -0.021377967732783283, dphi_k_st: 0.09763741561022493, bias: 0.07681277011964467}
      swing_knee: {phi_k_sw: 0.07557569874755618, dphi_k_sw: 0.003106026506584425, bias: -0.1203517503066087}
      stance_ankle: {phi_b: -0.03710170499882579, phi_k_st: 0.011959329150768682, phi_a_st: 0.04624983517274283, phi_a_sw: 0.12797222385787324, dphi_t_st: -0.06224620486453822, dphi_il: -0.022208864218803047, dphi_k_st: 0.030945462975781532, dphi_a_st: -0.01815569621729745, dphi_a_sw: -0.004195446724553986, bias: -0.5875550739823786}
      swing_ankle: {phi_a_sw: -0.012871626160798106, dphi_a_sw: -0.08848112934435891, bias: 0.08900247355520505}
      hip_adduction: {phi_a_st: 0.16555928450202043, dphi_a_st: 0.02678262814072407, phi_roll: 0.014140328221610682, phi_yaw: -0.10424493923786941, phi_add: 0.0778864832533981, dphi_roll: 0.11430436603958684, dphi_yaw: 0.052795999906551906, dphi_add: -0.10353585673812614, bias: 0.23860530543481662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391180232253518, inter_leg: 0.96902586411921, stance_knee: 1.0346879930562196, swing_knee: 0.859751310811085, stance_ankle: 1.0400333423117836, swing_ankle: 0.9651310000840235, hip_adduction: 0.9829891528756874}
    pd_gains:
      upper_body: {kp: 36.87710321530118, kd: 1.1332779197439466}
      inter_leg: {kp: 28.03834271339547, kd: 0.19911010012306646}
      stance_knee: {kp: 39.65642413885282, kd: 1.3054630635203794}
      swing_knee: {kp: 2.7749969232765515, kd: 0.07672031256876062}
      stance_ankle: {kp: 34.46514401648163, kd: 0.3820704184639942}
      swing_ankle: {kp: 6.762306736994313, kd: 0.44866757002607854}
      hip_adduction: {kp: 15.527934805489195, kd: 1.0569277175573566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05694924142483678, phi_a_st: -0.20878751583271088, dphi_b: -0.03138244244687888, dphi_k_st: 0.0490532181591405, dphi_k_sw: -0.05486543600586774, dphi_a_st: 0.004925211282840319, bias: -0.49068893907394284}
      inter_leg: {phi_t_st: -0.030732268269588688, phi_il: -0.011374362343251105, phi_k_st: 0.07311919446192283, phi_k_sw: -0.18420371691420864, phi_a_st: 0.056300385709725086, dphi_il: -0.19597141732577317, bias: 0.5281802031305644}
      stance_knee: {phi_k_st: -0.004248542538544203, dphi_k_st: 0.0938385448523156, bias: 0.07909484633221082}
      swing_knee: {phi_k_sw: 0.07811336273297259, dphi_k_sw: 0.004482237101041904, bias: -0.11944589173075727}
      stance_ankle: {phi_b: -0.028399813288896094, phi_k_st: 0.008088329836990201, phi_a_st: 0.03252124781825067, phi_a_sw: 0.09090236798570493, dphi_t_st: -0.06552498409102847, dphi_il: -0.011943495817051649, dphi_k_st: -0.003871621350531193, dphi_a_st: -0.0015635739454488294, dphi_a_sw: -0.004675217911295789, bias: -0.533605448363799}
      swing_ankle: {phi_a_sw: 0.029839351650986005, dphi_a_sw: -0.08544432653621334, bias: 0.0860867962719917}
      hip_adduction: {phi_a_st: 0.16699231499813533, dphi_a_st: 0.05255206084475056, phi_roll: 0.0075011098066106036, phi_yaw: -0.10354016759473318, phi_add: 0.07229162859373267, dphi_roll: 0.10877809634990958, dphi_yaw: 0.058285291074351445, dphi_add: -0.12093704130269459, bias: 0.2250067369281245}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9315223791243723, inter_leg: 0.9670306803837669, stance_knee: 0.9881453285926864, swing_knee: 0.8598489737525589, stance_ankle: 1.0393513441052316, swing_ankle: 0.9600216275287757, hip_adduction: 0.9631047195900101}
    pd_gains:
      upper_body: {kp: 36.89431242564448, kd: 1.136520276140829}
      inter_leg: {kp: 28.085915681824723, kd: 0.21642578891916}
      stance_knee: {kp: 39.654163127353456, kd: 1.2840195243691102}
      swing_knee: {kp: 2.7322828519217097, kd: 0.07616259797636502}
      stance_ankle: {kp: 34.47895460729208, kd: 0.3540936540240712}
      swing_ankle: {kp: 6.815272757235169, kd: 0.4616062372244119}
      hip_adduction: {kp: 15.540135767742994, kd: 1.0395443178693016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05379874977650493, phi_a_st: -0.19813819731542737, dphi_b: -0.039970703518978155, dphi_k_st: 0.04490133288708219, dphi_k_sw: -0.03670121880719979, dphi_a_st: 0.012344361240462847, bias: -0.46979874599110194}
      inter_leg: {phi_t_st: -0.031172130200989287, phi_il: 0.034398445230515454, phi_k_st: 0.06059612981451837, phi_k_sw: -0.18801409642401345, phi_a_st: 0.05290515704571621, dphi_il: -0.17845743624650345, bias: 0.5295790324532229}
      stance_knee: {phi_k_st: -0.009445566479297925, dphi_k_st: 0.08195380041980964, bias: 0.08704754492304155}
      swing_knee: {phi_k_sw: 0.07439515958001232, dphi_k_sw: 0.0329691194455869, bias: -0.11288771540599642}
      stance_ankle: {phi_b: -0.024926683070336138, phi_k_st: 0.014624552604671555, phi_a_st: 0.05758138203669537, phi_a_sw: 0.09757914423120215, dphi_t_st: -0.05781078850714641, dphi_il: -0.01285286542668293, dphi_k_st: 0.03406840594945677, dphi_a_st: -0.0012072041730700144, dphi_a_sw: 0.012529011506473479, bias: -0.5401081821826427}
      swing_ankle: {phi_a_sw: -0.06141310467073288, dphi_a_sw: -0.06214955361022449, bias: 0.08691691492178708}
      hip_adduction: {phi_a_st: 0.17456723768827934, dphi_a_st: 0.04629648542538544, phi_roll: -0.00980530286333071, phi_yaw: -0.10348598843705928, phi_add: 0.09854179898996425, dphi_roll: 0.12507718451388347, dphi_yaw: 0.010253482497771764, dphi_add: -0.12497095668523524, bias: 0.2460115982870476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364480466318325, inter_leg: 0.9800086800555414, stance_knee: 1.0555066719718529, swing_knee: 0.847279911535978, stance_ankle: 1.0258425466350212, swing_ankle: 0.9836858958415671, hip_adduction: 1.0222274028759517}
    pd_gains:
      upper_body: {kp: 36.8577407781669, kd: 1.1295218580639999}
      inter_leg: {kp: 28.05706977712956, kd: 0.20219390794695563}
      stance_knee: {kp: 39.652848375225325, kd: 1.27737079737899}
      swing_knee: {kp: 2.7587291163599725, kd: 0.08439809687555759}
      stance_ankle: {kp: 34.453345371225126, kd: 0.36925441851337615}
      swing_ankle: {kp: 6.80765296640201, kd: 0.45779832109995794}
      hip_adduction: {kp: 15.543551087855812, kd: 1.0345162533672871}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05480037563398319, phi_a_st: -0.19125322347598284, dphi_b: -0.021349606843225014, dphi_k_st: 0.09677431284484406, dphi_k_sw: -0.03135110522317084, dphi_a_st: 0.017546499188029707, bias: -0.4698148642068199}
      inter_leg: {phi_t_st: -0.03614658742733562, phi_il: 0.02934107707246698, phi_k_st: 0.05232898479016735, phi_k_sw: -0.19648894706304562, phi_a_st: 0.049899183049408845, dphi_il: -0.18960563035947908, bias: 0.5264600506754711}
      stance_knee: {phi_k_st: 0.0029458864828176214, dphi_k_st: 0.06817458161749784, bias: 0.07244423961336888}
      swing_knee: {phi_k_sw: 0.08507913192510821, dphi_k_sw: 0.0400846668306333, bias: -0.1609996300149054}
      stance_ankle: {phi_b: -0.05892850158757084, phi_k_st: 0.010236602399140315, phi_a_st: 0.049528867695414404, phi_a_sw: 0.1178611510994965, dphi_t_st: -0.054866415021857254, dphi_il: -0.01630714788080167, dphi_k_st: 0.03132376547750428, dphi_a_st: -0.006537680964952928, dphi_a_sw: -0.006430819303827599, bias: -0.5639018383903879}
      swing_ankle: {phi_a_sw: 0.043841122432944454, dphi_a_sw: -0.10120979510947942, bias: 0.0777606792992847}
      hip_adduction: {phi_a_st: 0.16713581356683152, dphi_a_st: 0.03171965206851155, phi_roll: 0.04597660108985941, phi_yaw: -0.09894553528307411, phi_add: 0.10746200175903602, dphi_roll: 0.1540256586265905, dphi_yaw: 0.030607940711210483, dphi_add: -0.1300451254113472, bias: 0.23283718805941256}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942866063556671, inter_leg: 0.976663969190158, stance_knee: 1.058055084215358, swing_knee: 0.837453314613891, stance_ankle: 1.0197596424973463, swing_ankle: 0.9729203046290322, hip_adduction: 1.0321675849708145}
    pd_gains:
      upper_body: {kp: 36.858552050447685, kd: 1.1341361201892934}
      inter_leg: {kp: 28.06454173360187, kd: 0.20607944909185774}
      stance_knee: {kp: 39.64620427649396, kd: 1.2796184622529934}
      swing_knee: {kp: 2.757278786158118, kd: 0.08155702510902714}
      stance_ankle: {kp: 34.45683705557048, kd: 0.36859339234390043}
      swing_ankle: {kp: 6.808436640815968, kd: 0.45814157382939574}
      hip_adduction: {kp: 15.531297060555497, kd: 1.038182995363902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059790034885967014, phi_a_st: -0.192080561746244, dphi_b: -0.023709350534771877, dphi_k_st: 0.10102866514157612, dphi_k_sw: -0.0337584102586091, dphi_a_st: 0.015168286401481565, bias: -0.46789071771050017}
      inter_leg: {phi_t_st: -0.03667179364136994, phi_il: 0.02910345402907301, phi_k_st: 0.05019030417396108, phi_k_sw: -0.19748859073788697, phi_a_st: 0.04402196898463005, dphi_il: -0.1844957687413867, bias: 0.5271040952463467}
      stance_knee: {phi_k_st: -0.00013812839676165603, dphi_k_st: 0.07200595477082672, bias: 0.0722827982624055}
      swing_knee: {phi_k_sw: 0.08863885407379452, dphi_k_sw: 0.042666208724248596, bias: -0.15535119075204562}
      stance_ankle: {phi_b: -0.05862473446623944, phi_k_st: 0.007686101380055051, phi_a_st: 0.041909321851095103, phi_a_sw: 0.11625329226535436, dphi_t_st: -0.05498983897045888, dphi_il: -0.019999993261437553, dphi_k_st: 0.036743090371892356, dphi_a_st: -0.007108786993862996, dphi_a_sw: -0.0130184479654383, bias: -0.5613800534788456}
      swing_ankle: {phi_a_sw: 0.05022566178960988, dphi_a_sw: -0.10141646941150188, bias: 0.07077400796906952}
      hip_adduction: {phi_a_st: 0.17054964585445476, dphi_a_st: 0.02862711729981726, phi_roll: 0.032644387789126, phi_yaw: -0.09633210675066166, phi_add: 0.10337326772395716, dphi_roll: 0.1572562316825076, dphi_yaw: 0.022113649676499057, dphi_add: -0.14224137989121993, bias: 0.2333676650490786}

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
    learning_rates: {upper_body: 0.9356585595705237, inter_leg: 0.976452980723053, stance_knee: 1.07125152937124, swing_knee: 0.8402424143663585, stance_ankle: 1.011641282239152, swing_ankle: 0.9573498816248454, hip_adduction: 0.9649151400558774}
    pd_gains:
      upper_body: {kp: 36.90938394791907, kd: 1.1124717806435096}
      inter_leg: {kp: 28.03463534831108, kd: 0.1900901910592881}
      stance_knee: {kp: 39.634546753949486, kd: 1.2800010084089999}
      swing_knee: {kp: 2.738963663594242, kd: 0.07533862021559813}
      stance_ankle: {kp: 34.459235116695794, kd: 0.36843599949487515}
      swing_ankle: {kp: 6.791090025663283, kd: 0.45541845017363075}
      hip_adduction: {kp: 15.522599421793394, kd: 1.0517185695935896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.017364197395933256, phi_a_st: -0.2335973562477246, dphi_b: -0.021995069231906042, dphi_k_st: 0.06153393187939135, dphi_k_sw: -0.017313953620969907, dphi_a_st: 0.0200730049635261, bias: -0.4806560407856059}
      inter_leg: {phi_t_st: -0.02448128889278054, phi_il: 0.017425644320132137, phi_k_st: 0.0769080168439795, phi_k_sw: -0.19057168294924345, phi_a_st: 0.04732763879793464, dphi_il: -0.1926672623735776, bias: 0.5421209738349002}
      stance_knee: {phi_k_st: -0.0028123425678983132, dphi_k_st: 0.09471835020585817, bias: 0.09631724865170443}
      swing_knee: {phi_k_sw: 0.08412030214502826, dphi_k_sw: 0.03277511449114361, bias: -0.12013260243305998}
      stance_ankle: {phi_b: -0.06101348776461793, phi_k_st: 0.016384749056877895, phi_a_st: 0.06657519860245584, phi_a_sw: 0.11699467635668977, dphi_t_st: -0.08025597506480277, dphi_il: -0.017491237569966595, dphi_k_st: 0.01878965972750292, dphi_a_st: -0.00478990163536032, dphi_a_sw: -0.007304681592777152, bias: -0.5787630953070008}
      swing_ankle: {phi_a_sw: 0.054218333064067904, dphi_a_sw: -0.06736561752409123, bias: 0.10168774236595544}
      hip_adduction: {phi_a_st: 0.20256546674190035, dphi_a_st: 0.027529591671655827, phi_roll: -0.012704838607744013, phi_yaw: -0.10108986131731677, phi_add: 0.08236952337574234, dphi_roll: 0.1540564824290298, dphi_yaw: 0.05119830925742037, dphi_add: -0.09552404776196635, bias: 0.26706927114464013}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263386754206869, inter_leg: 0.9769696661307173, stance_knee: 1.042117554823003, swing_knee: 0.8402641571268132, stance_ankle: 1.033078820006351, swing_ankle: 0.9610702808866832, hip_adduction: 0.9795618595523873}
    pd_gains:
      upper_body: {kp: 36.86551315091084, kd: 1.1375110164975764}
      inter_leg: {kp: 28.035830344509563, kd: 0.21670663511198623}
      stance_knee: {kp: 39.649310363753486, kd: 1.3255059482589655}
      swing_knee: {kp: 2.734392071840712, kd: 0.06543143797759399}
      stance_ankle: {kp: 34.47399814356394, kd: 0.35715831533396214}
      swing_ankle: {kp: 6.812779461837341, kd: 0.4614865807591527}
      hip_adduction: {kp: 15.529218093365039, kd: 1.0512232149222358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03205497363499281, phi_a_st: -0.1931478372845932, dphi_b: -0.029212303555488872, dphi_k_st: 0.0452580728379641, dphi_k_sw: -0.02679371354691811, dphi_a_st: 0.01363364676447541, bias: -0.4652262851237561}
      inter_leg: {phi_t_st: -0.03268901653783039, phi_il: -0.008612398243160267, phi_k_st: 0.059193468291120856, phi_k_sw: -0.21398229503647606, phi_a_st: 0.04420832024195918, dphi_il: -0.18240792387207203, bias: 0.5205541639789977}
      stance_knee: {phi_k_st: -0.01038572674489326, dphi_k_st: 0.08203567604202862, bias: 0.09702494839853279}
      swing_knee: {phi_k_sw: 0.06800040460369058, dphi_k_sw: 0.03564584537803482, bias: -0.12819277980784866}
      stance_ankle: {phi_b: -0.04315413110511261, phi_k_st: 0.013886358003093749, phi_a_st: 0.05648146528358154, phi_a_sw: 0.08582000571845513, dphi_t_st: -0.06462007694267942, dphi_il: -0.018672572189782077, dphi_k_st: 0.035011085744310985, dphi_a_st: -0.005767604777862949, dphi_a_sw: 0.013184298598638141, bias: -0.5405405755984076}
      swing_ankle: {phi_a_sw: -0.050145102416189614, dphi_a_sw: -0.07059967551629777, bias: 0.09442180471112542}
      hip_adduction: {phi_a_st: 0.1783436262352601, dphi_a_st: 0.017007367234255277, phi_roll: -0.0017241215182519703, phi_yaw: -0.09383757608481534, phi_add: 0.09080545827240975, dphi_roll: 0.14684729338476038, dphi_yaw: 0.02035833537824515, dphi_add: -0.12216243446319666, bias: 0.23504609326815518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928493005806101, inter_leg: 0.9761747111740022, stance_knee: 1.05087313510776, swing_knee: 0.8504084149005531, stance_ankle: 1.0226620827265003, swing_ankle: 0.9683024951260084, hip_adduction: 1.0143133371645427}
    pd_gains:
      upper_body: {kp: 36.85133373861586, kd: 1.1305765015612235}
      inter_leg: {kp: 28.052979824210215, kd: 0.21396496738279794}
      stance_knee: {kp: 39.66242298245749, kd: 1.284589941714645}
      swing_knee: {kp: 2.7611810475426597, kd: 0.09164655641183082}
      stance_ankle: {kp: 34.44153660587418, kd: 0.3730353257516401}
      swing_ankle: {kp: 6.806567909701854, kd: 0.44630746760773604}
      hip_adduction: {kp: 15.55036517139104, kd: 1.035483282452343}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06016923958398511, phi_a_st: -0.1887538822186191, dphi_b: -0.019924498561008624, dphi_k_st: 0.0992993695897847, dphi_k_sw: -0.03125413731216152, dphi_a_st: 0.02094674298075491, bias: -0.46248144280671427}
      inter_leg: {phi_t_st: -0.04410470816935859, phi_il: 0.023696500335946554, phi_k_st: 0.05149449677561529, phi_k_sw: -0.19003948012606445, phi_a_st: 0.038941979694495886, dphi_il: -0.18991360688419862, bias: 0.520904002306355}
      stance_knee: {phi_k_st: 0.0023865954679986178, dphi_k_st: 0.06790101739884201, bias: 0.07547295616273891}
      swing_knee: {phi_k_sw: 0.08302232570271285, dphi_k_sw: 0.04291245033768317, bias: -0.16279333941698335}
      stance_ankle: {phi_b: -0.06643916456065355, phi_k_st: 0.01633628713529931, phi_a_st: 0.052596479504729045, phi_a_sw: 0.12140349977435322, dphi_t_st: -0.05830381550682161, dphi_il: -0.009473035794598439, dphi_k_st: 0.04475890057180769, dphi_a_st: 0.002634396458869162, dphi_a_sw: -0.01372502300569408, bias: -0.5635938309911153}
      swing_ankle: {phi_a_sw: 0.03941730935722886, dphi_a_sw: -0.10115931540482052, bias: 0.073975946298984}
      hip_adduction: {phi_a_st: 0.1697853260892147, dphi_a_st: 0.02118457778824513, phi_roll: 0.04678383835645666, phi_yaw: -0.095588139505146, phi_add: 0.10343911738368927, dphi_roll: 0.15230617208776315, dphi_yaw: 0.029200689060821888, dphi_add: -0.12937765382806, bias: 0.23429933692566357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307826912234483, inter_leg: 1.0105598712257644, stance_knee: 1.041290100914387, swing_knee: 0.8420925278217427, stance_ankle: 1.0256952955241971, swing_ankle: 1.0086482087515776, hip_adduction: 0.9578953886878302}
    pd_gains:
      upper_body: {kp: 36.87957669118755, kd: 1.0962905936579308}
      inter_leg: {kp: 28.056874415743376, kd: 0.20650253309288366}
      stance_knee: {kp: 39.66028763060622, kd: 1.2901888997780635}
      swing_knee: {kp: 2.76015033313155, kd: 0.07230137906358369}
      stance_ankle: {kp: 34.465069158377986, kd: 0.36401659422326127}
      swing_ankle: {kp: 6.793287764077015, kd: 0.46144140467015793}
      hip_adduction: {kp: 15.49976957274559, kd: 1.0279920758193948}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04037817455380696, phi_a_st: -0.2058979233216413, dphi_b: -0.03548250155987526, dphi_k_st: 0.07905946467552585, dphi_k_sw: -0.01844761582974512, dphi_a_st: 0.023897346143274233, bias: -0.44643519958645234}
      inter_leg: {phi_t_st: -0.02446517805632977, phi_il: 0.04274250757944767, phi_k_st: 0.0668046386105354, phi_k_sw: -0.20569834851032978, phi_a_st: 0.0620810307852269, dphi_il: -0.21088617162962525, bias: 0.5506119664570605}
      stance_knee: {phi_k_st: -0.014398951965414342, dphi_k_st: 0.07632014034110153, bias: 0.09701664075631537}
      swing_knee: {phi_k_sw: 0.08401535063948636, dphi_k_sw: 0.035756302960243874, bias: -0.13242453961863532}
      stance_ankle: {phi_b: -0.016552456098607657, phi_k_st: 0.0136946384192098, phi_a_st: 0.06258894049629357, phi_a_sw: 0.10328122596126113, dphi_t_st: -0.07697247323139968, dphi_il: -0.025815188223615042, dphi_k_st: 0.025020616151795048, dphi_a_st: 0.005089291649838276, dphi_a_sw: 0.009884213883822645, bias: -0.5389266291245838}
      swing_ankle: {phi_a_sw: 0.01536716342205642, dphi_a_sw: -0.08097832291188334, bias: 0.06946131440992029}
      hip_adduction: {phi_a_st: 0.2082720504958635, dphi_a_st: 0.029281256823033536, phi_roll: -0.009790198545990395, phi_yaw: -0.1118387017979536, phi_add: 0.09327043931975111, dphi_roll: 0.15163613232227496, dphi_yaw: 0.05281739907233053, dphi_add: -0.12421068016492742, bias: 0.24715891334024437}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9472092497318101, inter_leg: 0.9835487097157846, stance_knee: 1.0366085001111083, swing_knee: 0.8660181851308913, stance_ankle: 1.0235283696327155, swing_ankle: 0.9860837438800597, hip_adduction: 1.0154588363528352}
    pd_gains:
      upper_body: {kp: 36.89617198769742, kd: 1.1238116011336035}
      inter_leg: {kp: 28.057710883692152, kd: 0.21233231376777284}
      stance_knee: {kp: 39.630169609812064, kd: 1.2816516770597308}
      swing_knee: {kp: 2.7567753572447247, kd: 0.07557663714707354}
      stance_ankle: {kp: 34.485386417487724, kd: 0.3797146229312117}
      swing_ankle: {kp: 6.793360950264382, kd: 0.4632202677026241}
      hip_adduction: {kp: 15.520528310520453, kd: 1.0054939195768287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04794199605288726, phi_a_st: -0.18757208227456915, dphi_b: -0.024120393609910865, dphi_k_st: 0.09768393841837633, dphi_k_sw: -0.02391301473447513, dphi_a_st: 0.024765943804316307, bias: -0.47073340710235256}
      inter_leg: {phi_t_st: -0.021708922573757266, phi_il: 0.024204552320058123, phi_k_st: 0.05960664575512065, phi_k_sw: -0.21527371004760654, phi_a_st: 0.05549144834791237, dphi_il: -0.2156039830338984, bias: 0.5347239827248598}
      stance_knee: {phi_k_st: -0.02147037299057107, dphi_k_st: 0.06016999048746559, bias: 0.08600514628785003}
      swing_knee: {phi_k_sw: 0.07316012756481216, dphi_k_sw: 0.028902767275516043, bias: -0.15521070012001692}
      stance_ankle: {phi_b: -0.054826724447979244, phi_k_st: 0.01736858704396247, phi_a_st: 0.030624485838113398, phi_a_sw: 0.09582958698735465, dphi_t_st: -0.049094046753110764, dphi_il: -0.01364392026547006, dphi_k_st: 0.017167917844421853, dphi_a_st: -0.02121136253856548, dphi_a_sw: 2.382368732026848e-05, bias: -0.5658419032767013}
      swing_ankle: {phi_a_sw: -0.011687029069581831, dphi_a_sw: -0.06655208734081473, bias: 0.08311367410412109}
      hip_adduction: {phi_a_st: 0.20899038317412572, dphi_a_st: 0.01801269203110199, phi_roll: -0.006567740346651024, phi_yaw: -0.11388846733650998, phi_add: 0.09662132998385338, dphi_roll: 0.1685816950201566, dphi_yaw: 0.04678264508781481, dphi_add: -0.11814625321905604, bias: 0.25005601243827097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356802137706046, inter_leg: 1.015918305388818, stance_knee: 1.0367847131943986, swing_knee: 0.8450919502547809, stance_ankle: 1.0291869776510136, swing_ankle: 0.9823383590314171, hip_adduction: 0.9556706592308701}
    pd_gains:
      upper_body: {kp: 36.905463648749254, kd: 1.114614994762146}
      inter_leg: {kp: 28.06267141489254, kd: 0.19745060662649494}
      stance_knee: {kp: 39.64278800829438, kd: 1.287869230183598}
      swing_knee: {kp: 2.760312435081399, kd: 0.08079512016550408}
      stance_ankle: {kp: 34.49145005981627, kd: 0.38505749666838623}
      swing_ankle: {kp: 6.795402721255272, kd: 0.4694219432829972}
      hip_adduction: {kp: 15.496458058649248, kd: 1.0569523083013048}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05598983037985117, phi_a_st: -0.21178420370288464, dphi_b: -0.025822299299928828, dphi_k_st: 0.09303827978241538, dphi_k_sw: -0.020729569149351246, dphi_a_st: 0.011784126067499094, bias: -0.4611530992935612}
      inter_leg: {phi_t_st: -0.025719853083138428, phi_il: 0.03093164039451789, phi_k_st: 0.057401877736510655, phi_k_sw: -0.2142781995672824, phi_a_st: 0.044112088771132235, dphi_il: -0.21224209515687584, bias: 0.5250068152091071}
      stance_knee: {phi_k_st: -0.007714099269979508, dphi_k_st: 0.05405917116987373, bias: 0.09243910669579894}
      swing_knee: {phi_k_sw: 0.06575811755016177, dphi_k_sw: 0.05406244511573973, bias: -0.16523468797796356}
      stance_ankle: {phi_b: -0.04724627703580233, phi_k_st: 0.01695559611317376, phi_a_st: 0.04066911276695338, phi_a_sw: 0.10089927537598259, dphi_t_st: -0.053573799624695495, dphi_il: -0.020164674733731052, dphi_k_st: 0.018441138640221153, dphi_a_st: -0.006971734261547714, dphi_a_sw: 0.012811470662003596, bias: -0.5684417897379535}
      swing_ankle: {phi_a_sw: -0.009858474965871031, dphi_a_sw: -0.11134550758846969, bias: 0.07862141044068245}
      hip_adduction: {phi_a_st: 0.17204377624283881, dphi_a_st: 0.036950721585455745, phi_roll: -0.00998105547247976, phi_yaw: -0.10527447243473743, phi_add: 0.09131243247693654, dphi_roll: 0.14633547802255864, dphi_yaw: 0.01823776299458865, dphi_add: -0.12767397246941953, bias: 0.25407630993354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941083371109736, inter_leg: 0.9710016817530692, stance_knee: 1.0338767651493657, swing_knee: 0.8478621351605531, stance_ankle: 1.024734008515932, swing_ankle: 0.970061504745151, hip_adduction: 1.0293156316177177}
    pd_gains:
      upper_body: {kp: 36.86029626777072, kd: 1.1351320782902907}
      inter_leg: {kp: 28.07952152060316, kd: 0.22501879356904564}
      stance_knee: {kp: 39.641246219018704, kd: 1.2742914052634942}
      swing_knee: {kp: 2.7590253693351503, kd: 0.09338382066298472}
      stance_ankle: {kp: 34.45940371359688, kd: 0.3580236269102082}
      swing_ankle: {kp: 6.804200654961252, kd: 0.45610736501415494}
      hip_adduction: {kp: 15.534501909363968, kd: 1.0381804163450095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05288423340661138, phi_a_st: -0.17844188692780674, dphi_b: -0.02452639128576098, dphi_k_st: 0.0977801251124289, dphi_k_sw: -0.027483535848488474, dphi_a_st: 0.013743616527245003, bias: -0.4487572776379977}
      inter_leg: {phi_t_st: -0.027050217451602437, phi_il: 0.041440834185652725, phi_k_st: 0.050085189599278906, phi_k_sw: -0.20342092161451186, phi_a_st: 0.05355564044644981, dphi_il: -0.19948460200295173, bias: 0.5223198518238371}
      stance_knee: {phi_k_st: -0.017936247651172143, dphi_k_st: 0.07419944713512092, bias: 0.08561785725859287}
      swing_knee: {phi_k_sw: 0.07836680349876647, dphi_k_sw: 0.034122534661718947, bias: -0.1689238106325432}
      stance_ankle: {phi_b: -0.06045158174846964, phi_k_st: 0.029395667017462143, phi_a_st: 0.05254869234461144, phi_a_sw: 0.11663684954979181, dphi_t_st: -0.05271005870752362, dphi_il: -0.0195710727494983, dphi_k_st: 0.020052427143479074, dphi_a_st: -0.012258784418820955, dphi_a_sw: 0.005003304306973829, bias: -0.5676409306817355}
      swing_ankle: {phi_a_sw: 0.046318455217781954, dphi_a_sw: -0.10114634083496238, bias: 0.07264959918255065}
      hip_adduction: {phi_a_st: 0.16364622585530686, dphi_a_st: 0.022592145495177726, phi_roll: 0.039570963892745815, phi_yaw: -0.08581856564098506, phi_add: 0.11703586888378988, dphi_roll: 0.1687737727865209, dphi_yaw: 0.02127903174376245, dphi_add: -0.1073634446059639, bias: 0.24352707710962793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9431204681880707, inter_leg: 0.9553227820060286, stance_knee: 1.0410593725658392, swing_knee: 0.8163974934425013, stance_ankle: 1.0375013296156907, swing_ankle: 0.9830559675453774, hip_adduction: 0.9945439460326398}
    pd_gains:
      upper_body: {kp: 36.887831742524384, kd: 1.1443883141407745}
      inter_leg: {kp: 28.041236317951824, kd: 0.19833966334021155}
      stance_knee: {kp: 39.61824929759343, kd: 1.285022263201751}
      swing_knee: {kp: 2.7531125593301216, kd: 0.07732122044714987}
      stance_ankle: {kp: 34.453224348320354, kd: 0.36805189422678836}
      swing_ankle: {kp: 6.832261122483805, kd: 0.4399523658659048}
      hip_adduction: {kp: 15.5153160980203, kd: 1.0609424452553617}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04028681575932704, phi_a_st: -0.20393660243053224, dphi_b: -0.017335629494663087, dphi_k_st: 0.07883424961556275, dphi_k_sw: -0.01882900979078419, dphi_a_st: 8.453677742721122e-05, bias: -0.44739337990656897}
      inter_leg: {phi_t_st: -0.03674426781563998, phi_il: -0.010505557012407527, phi_k_st: 0.08309223976578903, phi_k_sw: -0.17873995954308897, phi_a_st: 0.05482852724891906, dphi_il: -0.17204063274160253, bias: 0.5232135036368512}
      stance_knee: {phi_k_st: -0.0001887773579836153, dphi_k_st: 0.09458873668207052, bias: 0.0865497456276722}
      swing_knee: {phi_k_sw: 0.04613614471174107, dphi_k_sw: 0.02802223213343304, bias: -0.11753140660850162}
      stance_ankle: {phi_b: -0.05401807280412983, phi_k_st: 0.0207041476304754, phi_a_st: 0.033841760157689436, phi_a_sw: 0.11685771648763031, dphi_t_st: -0.07995937973722389, dphi_il: -0.003109825584767395, dphi_k_st: 0.019472843574199327, dphi_a_st: 0.016836446303722975, dphi_a_sw: 0.0017153273836220985, bias: -0.5867819768452215}
      swing_ankle: {phi_a_sw: -0.08245573918922242, dphi_a_sw: -0.07959536898232793, bias: 0.06580635204665214}
      hip_adduction: {phi_a_st: 0.209763324331819, dphi_a_st: 0.036984280530135305, phi_roll: -0.0006145766446342266, phi_yaw: -0.10939868726474963, phi_add: 0.11196373951379845, dphi_roll: 0.14537085902055413, dphi_yaw: 0.0582803372139485, dphi_add: -0.11914760084919201, bias: 0.23008867829564322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487257872964449, inter_leg: 0.9626514639487194, stance_knee: 1.0428031754623674, swing_knee: 0.8397393952236129, stance_ankle: 1.0175244280614886, swing_ankle: 0.9790479204811572, hip_adduction: 0.9844257111524258}
    pd_gains:
      upper_body: {kp: 36.88586811906389, kd: 1.1435648613268043}
      inter_leg: {kp: 28.040775450839874, kd: 0.21207250471648106}
      stance_knee: {kp: 39.62328207706949, kd: 1.2868452900569702}
      swing_knee: {kp: 2.7329057147637372, kd: 0.0718540386611071}
      stance_ankle: {kp: 34.45365629679335, kd: 0.3685761782183361}
      swing_ankle: {kp: 6.806389004861761, kd: 0.44747939871191644}
      hip_adduction: {kp: 15.550312260155662, kd: 1.04644014183729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0244467581656634, phi_a_st: -0.22130547046474516, dphi_b: -0.018848177543531835, dphi_k_st: 0.07705772772328548, dphi_k_sw: -0.012196014310311129, dphi_a_st: 0.006579896390027561, bias: -0.48450171642284495}
      inter_leg: {phi_t_st: -0.012805020987705588, phi_il: 0.033782942160021506, phi_k_st: 0.07721526314395852, phi_k_sw: -0.1891189883801766, phi_a_st: 0.04756601892152965, dphi_il: -0.18517125214878397, bias: 0.5284100886417995}
      stance_knee: {phi_k_st: -0.01400325930501808, dphi_k_st: 0.07284875985565045, bias: 0.0974603651932139}
      swing_knee: {phi_k_sw: 0.0874845311102588, dphi_k_sw: 0.04129894487528996, bias: -0.11940049808662044}
      stance_ankle: {phi_b: -0.047976200416688056, phi_k_st: 0.014635450796206838, phi_a_st: 0.0801716025727396, phi_a_sw: 0.11545231759310151, dphi_t_st: -0.07656868722363531, dphi_il: -0.029318365844049322, dphi_k_st: -0.00784266065277274, dphi_a_st: 0.01172840312021663, dphi_a_sw: 0.010522664699098438, bias: -0.5658733735646101}
      swing_ankle: {phi_a_sw: 0.03191866340478603, dphi_a_sw: -0.10979369591293799, bias: 0.09798063631922328}
      hip_adduction: {phi_a_st: 0.2061532643581912, dphi_a_st: 0.034802118874530816, phi_roll: 0.003006565831592912, phi_yaw: -0.10875534411215332, phi_add: 0.11057837271254431, dphi_roll: 0.16007339594577108, dphi_yaw: 0.02523127239468782, dphi_add: -0.12611747360731337, bias: 0.22954375959702017}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.945210182777384, inter_leg: 0.975650656777226, stance_knee: 1.0605991828245522, swing_knee: 0.8615123938149452, stance_ankle: 1.0367105922457567, swing_ankle: 0.9987422022402586, hip_adduction: 0.9523453075032049}
    pd_gains:
      upper_body: {kp: 36.867000448514275, kd: 1.1190219116417286}
      inter_leg: {kp: 28.0586700849923, kd: 0.1943023780675978}
      stance_knee: {kp: 39.63160418082689, kd: 1.2764148851107322}
      swing_knee: {kp: 2.780335436348645, kd: 0.07348428176759138}
      stance_ankle: {kp: 34.45587329815481, kd: 0.35665037844687475}
      swing_ankle: {kp: 6.785931265773373, kd: 0.45263773875949836}
      hip_adduction: {kp: 15.543861522839325, kd: 1.0315502884131975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040886118902397774, phi_a_st: -0.21992386256457067, dphi_b: -0.030914762652287167, dphi_k_st: 0.06845064953550198, dphi_k_sw: -0.015519900147279997, dphi_a_st: 0.01968325097389212, bias: -0.4407820698328776}
      inter_leg: {phi_t_st: -0.024753536523995576, phi_il: 0.017914621592564642, phi_k_st: 0.0702326573749648, phi_k_sw: -0.20461109759061102, phi_a_st: 0.04679884223514641, dphi_il: -0.21851515841048474, bias: 0.5310274283793865}
      stance_knee: {phi_k_st: 0.001281106964221301, dphi_k_st: 0.09940871364579303, bias: 0.08758654911290557}
      swing_knee: {phi_k_sw: 0.04662549183842757, dphi_k_sw: 0.034188915515706006, bias: -0.12087369425956716}
      stance_ankle: {phi_b: -0.049875533233370795, phi_k_st: 0.017271321224029173, phi_a_st: 0.028987076059250928, phi_a_sw: 0.1137966279352795, dphi_t_st: -0.08347424498204918, dphi_il: 0.0026352805544673746, dphi_k_st: 0.011412629960444974, dphi_a_st: -0.0031077141905206575, dphi_a_sw: -0.0060338401600806245, bias: -0.5997862580220695}
      swing_ankle: {phi_a_sw: -0.009174094668402643, dphi_a_sw: -0.07884011582575556, bias: 0.07964173641072499}
      hip_adduction: {phi_a_st: 0.16598298428369737, dphi_a_st: 0.052592414828411864, phi_roll: -0.006793791788983374, phi_yaw: -0.11973532153371168, phi_add: 0.1119051211697806, dphi_roll: 0.1477144914077573, dphi_yaw: 0.03379351903899501, dphi_add: -0.12367737192480385, bias: 0.231074173239368}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260199713363844, inter_leg: 0.9659353468481702, stance_knee: 0.9969905757521007, swing_knee: 0.8291292206762129, stance_ankle: 1.016457557717878, swing_ankle: 0.9796257415204144, hip_adduction: 0.972653843887311}
    pd_gains:
      upper_body: {kp: 36.867096384652534, kd: 1.1336252166224934}
      inter_leg: {kp: 28.034049406643028, kd: 0.22326451432265107}
      stance_knee: {kp: 39.64096040041367, kd: 1.2924743642702383}
      swing_knee: {kp: 2.7313900521521797, kd: 0.08963818393139895}
      stance_ankle: {kp: 34.47626592715615, kd: 0.36443362480859853}
      swing_ankle: {kp: 6.8089905947203, kd: 0.4433678823430979}
      hip_adduction: {kp: 15.528517352335994, kd: 1.0344014686497767}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04364407409652659, phi_a_st: -0.21247110098586733, dphi_b: -0.037102268063963606, dphi_k_st: 0.09092712186617642, dphi_k_sw: -0.021096988666133003, dphi_a_st: 0.005019494583879732, bias: -0.4712711149453131}
      inter_leg: {phi_t_st: -0.04212691709106826, phi_il: 0.01214579325647736, phi_k_st: 0.06401594364935737, phi_k_sw: -0.18187319042255137, phi_a_st: 0.058262309855232945, dphi_il: -0.18718265248098492, bias: 0.5278239236878803}
      stance_knee: {phi_k_st: -0.013811628714216949, dphi_k_st: 0.0978826398676381, bias: 0.04741694032307606}
      swing_knee: {phi_k_sw: 0.08152210629361216, dphi_k_sw: 0.02955571847165911, bias: -0.1580989965470238}
      stance_ankle: {phi_b: -0.04761065563403866, phi_k_st: 0.025222810850675677, phi_a_st: 0.06231137605487183, phi_a_sw: 0.11922883206320337, dphi_t_st: -0.07554099215346569, dphi_il: -0.011186551093987473, dphi_k_st: 0.023171824040001236, dphi_a_st: -0.02104520120916016, dphi_a_sw: 0.009230852211931912, bias: -0.5663970251311986}
      swing_ankle: {phi_a_sw: 0.04933578336714723, dphi_a_sw: -0.07346925547760143, bias: 0.0756213124751807}
      hip_adduction: {phi_a_st: 0.15208160027421402, dphi_a_st: 0.050514064066953066, phi_roll: 0.04636829063517158, phi_yaw: -0.10553973497790584, phi_add: 0.11843126714056071, dphi_roll: 0.16359453765767584, dphi_yaw: 0.019158985355257903, dphi_add: -0.13276337272258296, bias: 0.22377609343193106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9349004772950831, inter_leg: 0.9633682445250552, stance_knee: 1.0594166709343942, swing_knee: 0.8430301758993144, stance_ankle: 1.018333100706057, swing_ankle: 0.9875989246928704, hip_adduction: 1.0251778180011697}
    pd_gains:
      upper_body: {kp: 36.86658748300376, kd: 1.1268526333970028}
      inter_leg: {kp: 28.07102887070301, kd: 0.21737468918816485}
      stance_knee: {kp: 39.65242507882236, kd: 1.3131362072100528}
      swing_knee: {kp: 2.756039470844276, kd: 0.09314408122366497}
      stance_ankle: {kp: 34.48220291046457, kd: 0.3563286853362102}
      swing_ankle: {kp: 6.810368228657774, kd: 0.46520075979501996}
      hip_adduction: {kp: 15.537478590632237, kd: 1.0320557145470253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054569423540589385, phi_a_st: -0.18921481454948347, dphi_b: -0.03087988227154262, dphi_k_st: 0.09064802269449038, dphi_k_sw: -0.032386520232059124, dphi_a_st: 0.010570800748323528, bias: -0.4524633527256441}
      inter_leg: {phi_t_st: -0.03171651292419483, phi_il: 0.03950425387033349, phi_k_st: 0.05256556170021222, phi_k_sw: -0.20855930073451892, phi_a_st: 0.0743987052017504, dphi_il: -0.19581130856623355, bias: 0.5258911333212295}
      stance_knee: {phi_k_st: 0.006868413001123853, dphi_k_st: 0.05997750411051744, bias: 0.07381754255704445}
      swing_knee: {phi_k_sw: 0.08782829485194119, dphi_k_sw: 0.040757756715190246, bias: -0.14813165656273944}
      stance_ankle: {phi_b: -0.03290695607383226, phi_k_st: 0.030640216085523704, phi_a_st: 0.05403424658740648, phi_a_sw: 0.13324009076653143, dphi_t_st: -0.06309834410754993, dphi_il: -0.023600149376761175, dphi_k_st: 0.016303569255308112, dphi_a_st: -0.01544724008074214, dphi_a_sw: -0.011297708618778712, bias: -0.5325993191516871}
      swing_ankle: {phi_a_sw: 0.04183383445550125, dphi_a_sw: -0.11438175233836866, bias: 0.07164598893477973}
      hip_adduction: {phi_a_st: 0.16974248592689103, dphi_a_st: 0.03398830778451712, phi_roll: 0.03168684718606501, phi_yaw: -0.11475661675335729, phi_add: 0.11681677525747793, dphi_roll: 0.14073423337612706, dphi_yaw: 0.021166737289614632, dphi_add: -0.12382295527431934, bias: 0.25685653804285863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.952530409400682, inter_leg: 0.9735843579357123, stance_knee: 1.0527869305256088, swing_knee: 0.8435903128828048, stance_ankle: 1.0537982690434227, swing_ankle: 1.0009667904579131, hip_adduction: 0.980440298631351}
    pd_gains:
      upper_body: {kp: 36.864873998361055, kd: 1.1411835796789573}
      inter_leg: {kp: 28.053211468520402, kd: 0.19825646232790164}
      stance_knee: {kp: 39.660267755916884, kd: 1.2698130270830463}
      swing_knee: {kp: 2.7362540139031655, kd: 0.09071462246375567}
      stance_ankle: {kp: 34.45538103679063, kd: 0.35492057615805617}
      swing_ankle: {kp: 6.811536974394191, kd: 0.4620722373182111}
      hip_adduction: {kp: 15.53006689602009, kd: 1.0394423296024875}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051413435494916566, phi_a_st: -0.18913570053461, dphi_b: -0.022554511991651843, dphi_k_st: 0.0916903990948851, dphi_k_sw: -0.017138251655749417, dphi_a_st: 0.018658748348314696, bias: -0.45658657316819595}
      inter_leg: {phi_t_st: -0.028421069755908267, phi_il: 0.04114820018774679, phi_k_st: 0.06171620509242562, phi_k_sw: -0.19152326730582414, phi_a_st: 0.06742137834681787, dphi_il: -0.16676280765796167, bias: 0.5199465068739005}
      stance_knee: {phi_k_st: 0.0077895156805481746, dphi_k_st: 0.08716594763592271, bias: 0.07169854121769337}
      swing_knee: {phi_k_sw: 0.08062267919939839, dphi_k_sw: 0.03219125519387615, bias: -0.16542118567679942}
      stance_ankle: {phi_b: -0.042699803559214454, phi_k_st: 0.026112247711822925, phi_a_st: 0.05975347227783891, phi_a_sw: 0.12145627164234031, dphi_t_st: -0.050907313820686785, dphi_il: -0.026384577805309704, dphi_k_st: 0.02796158541974189, dphi_a_st: -0.015413017275462163, dphi_a_sw: 0.002741156683314423, bias: -0.5611588984685995}
      swing_ankle: {phi_a_sw: 0.03882124601522171, dphi_a_sw: -0.08593877698909161, bias: 0.07574029667732958}
      hip_adduction: {phi_a_st: 0.1598492338918635, dphi_a_st: 0.005038639657072238, phi_roll: 0.03542139771631917, phi_yaw: -0.07886283592585501, phi_add: 0.11803174053325471, dphi_roll: 0.1349843715264147, dphi_yaw: 0.024311490943141226, dphi_add: -0.11203149871283899, bias: 0.24276849095604416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8976885937110152, inter_leg: 0.9649217312092182, stance_knee: 1.0738803331908826, swing_knee: 0.8590773042858751, stance_ankle: 1.053780991543228, swing_ankle: 0.9532305265655672, hip_adduction: 0.9641002210033568}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1010711528803954}
      inter_leg: {kp: 28.071275804394656, kd: 0.20698377994081435}
      stance_knee: {kp: 39.65817898694146, kd: 1.285284066121381}
      swing_knee: {kp: 2.7417452359865484, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.47056496357631, kd: 0.37296245023733454}
      swing_ankle: {kp: 6.795521828690517, kd: 0.45285851039621144}
      hip_adduction: {kp: 15.493495672464071, kd: 1.0344171178152175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04346122334880717, phi_a_st: -0.20984326583455237, dphi_b: -0.027518429988948455, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.017402789990091972, dphi_a_st: 0.01861881167986738, bias: -0.4574634942551815}
      inter_leg: {phi_t_st: -0.018192301587988992, phi_il: -0.011830705856175293, phi_k_st: 0.050697752424347715, phi_k_sw: -0.18999867342673174, phi_a_st: 0.05765638176038888, dphi_il: -0.19849605919296562, bias: 0.5396614490689091}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.10024656568588523, bias: 0.07635723482700665}
      swing_knee: {phi_k_sw: 0.079363810783684, dphi_k_sw: 0.01621516983748959, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.0570715280431118, phi_k_st: 0.0340206033936973, phi_a_st: 0.034560873662688424, phi_a_sw: 0.12399569593211487, dphi_t_st: -0.07306509230474321, dphi_il: -0.028838793483363382, dphi_k_st: 0.026217912880600196, dphi_a_st: 0.010645159254551333, dphi_a_sw: 0.004966042361227026, bias: -0.5755311263345169}
      swing_ankle: {phi_a_sw: -0.025596061117112077, dphi_a_sw: -0.08808156377093232, bias: 0.07057907478792343}
      hip_adduction: {phi_a_st: 0.2068344900628594, dphi_a_st: 0.029500693288421233, phi_roll: -0.025418475210659416, phi_yaw: -0.10163196628548303, phi_add: 0.11061012118316149, dphi_roll: 0.12425876224182114, dphi_yaw: 0.02164184426783772, dphi_add: -0.09304984599418467, bias: 0.223184336516069}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9422412674757695, inter_leg: 0.9689635837401003, stance_knee: 1.0526304836191398, swing_knee: 0.8619006904893428, stance_ankle: 1.0339049840724588, swing_ankle: 0.9841185347686673, hip_adduction: 0.974021019387571}
    pd_gains:
      upper_body: {kp: 36.91224264048771, kd: 1.0982228446099054}
      inter_leg: {kp: 28.042203368274624, kd: 0.18462380837282638}
      stance_knee: {kp: 39.66767268222801, kd: 1.2747630714736238}
      swing_knee: {kp: 2.7411168613500094, kd: 0.06982271424269487}
      stance_ankle: {kp: 34.469642930411446, kd: 0.3601717157402214}
      swing_ankle: {kp: 6.808585802321488, kd: 0.4435934746656513}
      hip_adduction: {kp: 15.542815709767343, kd: 1.0403962091453967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03558611338248131, phi_a_st: -0.21605567697433756, dphi_b: -0.04928737357644828, dphi_k_st: 0.058648414354539255, dphi_k_sw: -0.043922265357040975, dphi_a_st: 0.005323598413740754, bias: -0.47060088632989}
      inter_leg: {phi_t_st: -0.050467626732350127, phi_il: -0.007325863932404985, phi_k_st: 0.06376368788405949, phi_k_sw: -0.19789698164342134, phi_a_st: 0.06547337991756783, dphi_il: -0.21376450161057203, bias: 0.5402966343641997}
      stance_knee: {phi_k_st: -0.022899961905127834, dphi_k_st: 0.11734117975214545, bias: 0.07697768172557988}
      swing_knee: {phi_k_sw: 0.07912390220940997, dphi_k_sw: 0.016479513976738015, bias: -0.12671299028359018}
      stance_ankle: {phi_b: -0.049434634913870824, phi_k_st: 0.0113269771769785, phi_a_st: 0.04701147643206468, phi_a_sw: 0.11511249482664382, dphi_t_st: -0.053458569172807426, dphi_il: -0.01900609158892104, dphi_k_st: -0.0074281692382189915, dphi_a_st: -0.0030239956229974655, dphi_a_sw: 0.010240959662893649, bias: -0.5613762149135191}
      swing_ankle: {phi_a_sw: -0.0706491973174589, dphi_a_sw: -0.10480246402627687, bias: 0.0851515436579206}
      hip_adduction: {phi_a_st: 0.16301212273761156, dphi_a_st: 0.04220025375094107, phi_roll: -0.01676420210920048, phi_yaw: -0.10471622322309777, phi_add: 0.10867972219738543, dphi_roll: 0.15097861557673056, dphi_yaw: 0.02786799459086124, dphi_add: -0.11640723583768747, bias: 0.23606403793928823}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302126742489578, inter_leg: 0.9648880742597434, stance_knee: 1.063582963300686, swing_knee: 0.8455265387355557, stance_ankle: 1.0223547179929933, swing_ankle: 0.9760568245016523, hip_adduction: 1.028748470089267}
    pd_gains:
      upper_body: {kp: 36.865145993059016, kd: 1.0998906533785624}
      inter_leg: {kp: 28.07223585472707, kd: 0.20815878630905524}
      stance_knee: {kp: 39.64073269894181, kd: 1.3217985054622408}
      swing_knee: {kp: 2.7275651881602836, kd: 0.06393436162149115}
      stance_ankle: {kp: 34.477713551189964, kd: 0.38405758606932305}
      swing_ankle: {kp: 6.760305768317102, kd: 0.4697588136707402}
      hip_adduction: {kp: 15.540206871949582, kd: 1.0271907668835922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03444264026203253, phi_a_st: -0.1964318546879149, dphi_b: -0.03372857737429582, dphi_k_st: 0.09007800770759486, dphi_k_sw: -0.04371361501692937, dphi_a_st: 0.01462289195950523, bias: -0.4806817423331453}
      inter_leg: {phi_t_st: -0.03622613977003102, phi_il: -0.026067965098281527, phi_k_st: 0.05535735812602161, phi_k_sw: -0.20642471698759388, phi_a_st: 0.07559946283588145, dphi_il: -0.18632445724150423, bias: 0.5211985342772235}
      stance_knee: {phi_k_st: 0.01688803706906928, dphi_k_st: 0.07086912158697427, bias: 0.08981831309919938}
      swing_knee: {phi_k_sw: 0.09111311262498215, dphi_k_sw: 0.039387363798515936, bias: -0.14241648745907784}
      stance_ankle: {phi_b: -0.033608641061620675, phi_k_st: 0.040961764427734304, phi_a_st: 0.05699678679823379, phi_a_sw: 0.09699502875876653, dphi_t_st: -0.06966867145845555, dphi_il: -0.01222872402180528, dphi_k_st: 0.027680399260530553, dphi_a_st: 0.0016817080796079865, dphi_a_sw: -0.01622771802556705, bias: -0.5411746060663717}
      swing_ankle: {phi_a_sw: 0.05666372217236329, dphi_a_sw: -0.11068095282448655, bias: 0.0830806957988096}
      hip_adduction: {phi_a_st: 0.17196265359539648, dphi_a_st: 0.04249444003591102, phi_roll: 0.024758958621623892, phi_yaw: -0.10866002740754599, phi_add: 0.1072995091648226, dphi_roll: 0.1519535029752637, dphi_yaw: 0.0177519054002126, dphi_add: -0.13139946501756766, bias: 0.2311257727568225}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932737131032243, inter_leg: 1.0187502094613858, stance_knee: 1.034153641195489, swing_knee: 0.8455285345125896, stance_ankle: 1.025981614838588, swing_ankle: 0.9693031979842134, hip_adduction: 0.9591193504093937}
    pd_gains:
      upper_body: {kp: 36.91046804310435, kd: 1.095474846935401}
      inter_leg: {kp: 28.05778563633408, kd: 0.1956117720844128}
      stance_knee: {kp: 39.67210840959996, kd: 1.2779918111322761}
      swing_knee: {kp: 2.7275666489218167, kd: 0.08353589627413846}
      stance_ankle: {kp: 34.4556303927475, kd: 0.36942735896127227}
      swing_ankle: {kp: 6.785309743111157, kd: 0.4629388017889477}
      hip_adduction: {kp: 15.488330163175327, kd: 1.0375200419350525}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03770388505459438, phi_a_st: -0.21366383151511564, dphi_b: -0.02824518164785916, dphi_k_st: 0.05358721792740924, dphi_k_sw: -0.027684469016542226, dphi_a_st: 0.010460451390337812, bias: -0.4789417663596548}
      inter_leg: {phi_t_st: -0.026729178827885603, phi_il: 0.02483410959666274, phi_k_st: 0.07077952963512109, phi_k_sw: -0.1944425440644187, phi_a_st: 0.06575661608289772, dphi_il: -0.2099309845797363, bias: 0.5389191155660387}
      stance_knee: {phi_k_st: -0.008789084501362447, dphi_k_st: 0.08499765662963464, bias: 0.09711482413229107}
      swing_knee: {phi_k_sw: 0.069035958680213, dphi_k_sw: 0.02949455941646316, bias: -0.11198040812141917}
      stance_ankle: {phi_b: -0.027173774723037333, phi_k_st: 0.004714911415904941, phi_a_st: 0.05632890649107758, phi_a_sw: 0.10601722280804228, dphi_t_st: -0.06429423844959714, dphi_il: -0.023429650292025442, dphi_k_st: 0.023400972232777532, dphi_a_st: -0.0029831892492411054, dphi_a_sw: 0.01297113711358908, bias: -0.5316446769911791}
      swing_ankle: {phi_a_sw: -0.0028371358920119567, dphi_a_sw: -0.07731558152011837, bias: 0.06703677697918196}
      hip_adduction: {phi_a_st: 0.20964565693283355, dphi_a_st: 0.03126028251502363, phi_roll: -0.004486508795977331, phi_yaw: -0.09817900731815762, phi_add: 0.09242996772891318, dphi_roll: 0.14673009437827228, dphi_yaw: 0.015645972659173363, dphi_add: -0.12486253701976245, bias: 0.23920648843087106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350330208256092, inter_leg: 0.9817671678173446, stance_knee: 1.0508755696769387, swing_knee: 0.8456433485477274, stance_ankle: 1.031942054397563, swing_ankle: 0.965143578327947, hip_adduction: 0.964439578482366}
    pd_gains:
      upper_body: {kp: 36.91464795490338, kd: 1.0976934879749267}
      inter_leg: {kp: 28.042945891412298, kd: 0.20874978346902825}
      stance_knee: {kp: 39.64515809151311, kd: 1.3263835902583472}
      swing_knee: {kp: 2.726727195363588, kd: 0.08498741833015466}
      stance_ankle: {kp: 34.45473473141876, kd: 0.3677433993474162}
      swing_ankle: {kp: 6.812767296987043, kd: 0.4574392245962049}
      hip_adduction: {kp: 15.49233829229924, kd: 1.0326070835462562}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04111808748151082, phi_a_st: -0.19358911264519207, dphi_b: -0.02938786613030874, dphi_k_st: 0.04711805793996394, dphi_k_sw: -0.030044493486492664, dphi_a_st: 0.023777946007570844, bias: -0.46644237307628056}
      inter_leg: {phi_t_st: -0.018551699427098542, phi_il: 0.02324388485573628, phi_k_st: 0.059657955779204276, phi_k_sw: -0.21345503848835182, phi_a_st: 0.07772490058908244, dphi_il: -0.21163571973443424, bias: 0.5436741382641774}
      stance_knee: {phi_k_st: -0.01841164285674088, dphi_k_st: 0.08133455743001455, bias: 0.08174643723706941}
      swing_knee: {phi_k_sw: 0.07763515868213733, dphi_k_sw: 0.0324598646537224, bias: -0.11453190882534625}
      stance_ankle: {phi_b: -0.03308395769877516, phi_k_st: 0.014432193554484427, phi_a_st: 0.06114736020741762, phi_a_sw: 0.1214948848237392, dphi_t_st: -0.06711785902984838, dphi_il: -0.023824725482855483, dphi_k_st: 0.01871345566753435, dphi_a_st: 0.008536604671693367, dphi_a_sw: 0.008520091301263258, bias: -0.5495740782700358}
      swing_ankle: {phi_a_sw: -0.013010124172596513, dphi_a_sw: -0.07788490481859932, bias: 0.0903611604336732}
      hip_adduction: {phi_a_st: 0.1778915499594434, dphi_a_st: 0.033864995316359926, phi_roll: -0.0027802644158839776, phi_yaw: -0.11166820071808664, phi_add: 0.09646739548165043, dphi_roll: 0.1478603848156605, dphi_yaw: 0.016352995323107404, dphi_add: -0.1194824681406324, bias: 0.23744199770915242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172954113288051, inter_leg: 1.017457964955331, stance_knee: 1.0415374277787697, swing_knee: 0.8514585940088363, stance_ankle: 1.0305468929601727, swing_ankle: 0.9595735061214556, hip_adduction: 0.9675386695299643}
    pd_gains:
      upper_body: {kp: 36.89786123187575, kd: 1.1078964913535014}
      inter_leg: {kp: 28.060305922341218, kd: 0.22775453584708985}
      stance_knee: {kp: 39.67200674645715, kd: 1.2806420143063724}
      swing_knee: {kp: 2.7281309814186394, kd: 0.08266817079618566}
      stance_ankle: {kp: 34.4680408568416, kd: 0.3469917753080489}
      swing_ankle: {kp: 6.797959447393652, kd: 0.4657629003654313}
      hip_adduction: {kp: 15.499392420592006, kd: 1.0397060243030884}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049293558036596935, phi_a_st: -0.2070522946344013, dphi_b: -0.029719989099158697, dphi_k_st: 0.049830343254984776, dphi_k_sw: -0.03458675757907257, dphi_a_st: 0.018768159052832117, bias: -0.49241266365124475}
      inter_leg: {phi_t_st: -0.027661938350228482, phi_il: 0.03573215271950178, phi_k_st: 0.0573106500548475, phi_k_sw: -0.1949758638503232, phi_a_st: 0.0670763192655901, dphi_il: -0.21212089617075186, bias: 0.5183937955276058}
      stance_knee: {phi_k_st: -0.02283548662676649, dphi_k_st: 0.07868298215585501, bias: 0.0913522950239228}
      swing_knee: {phi_k_sw: 0.0824835583487026, dphi_k_sw: 0.044597994911828615, bias: -0.1185597223380732}
      stance_ankle: {phi_b: -0.032640121650180653, phi_k_st: 0.012819373240185433, phi_a_st: 0.06016146371820206, phi_a_sw: 0.11191247911926841, dphi_t_st: -0.07705822339342784, dphi_il: -0.01523208559747289, dphi_k_st: 0.015939763239907943, dphi_a_st: 0.01321788231872527, dphi_a_sw: 0.005072087637214489, bias: -0.5253821546852043}
      swing_ankle: {phi_a_sw: 0.010071120102573796, dphi_a_sw: -0.07433779348025256, bias: 0.06200079051289969}
      hip_adduction: {phi_a_st: 0.19594332497215391, dphi_a_st: 0.038295960673614154, phi_roll: -0.014012081326507955, phi_yaw: -0.09798799404159697, phi_add: 0.1107743061975032, dphi_roll: 0.15904514024614133, dphi_yaw: 0.02589671346205679, dphi_add: -0.1153186203132697, bias: 0.24509503684261916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9387646868229425, inter_leg: 0.986528133501176, stance_knee: 1.0537639044837188, swing_knee: 0.8366562417547881, stance_ankle: 1.0230762684403503, swing_ankle: 0.9717811688273668, hip_adduction: 1.034926129901215}
    pd_gains:
      upper_body: {kp: 36.85172555836157, kd: 1.1307512995437292}
      inter_leg: {kp: 28.0692802977141, kd: 0.20596615417798841}
      stance_knee: {kp: 39.64590553625372, kd: 1.2820851180310364}
      swing_knee: {kp: 2.761433371013982, kd: 0.08049937276353125}
      stance_ankle: {kp: 34.452826637823264, kd: 0.3747799575138368}
      swing_ankle: {kp: 6.805019786782133, kd: 0.46008694431772235}
      hip_adduction: {kp: 15.528518874735498, kd: 1.0435337032821987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05423606913678654, phi_a_st: -0.19365226089023566, dphi_b: -0.0195818904283887, dphi_k_st: 0.10397698634085137, dphi_k_sw: -0.03952855236469747, dphi_a_st: 0.014559742284812466, bias: -0.4704652061475819}
      inter_leg: {phi_t_st: -0.03368423359823737, phi_il: 0.03411156133337291, phi_k_st: 0.04154689081468065, phi_k_sw: -0.20171935132385144, phi_a_st: 0.04812102505203092, dphi_il: -0.18799621556466778, bias: 0.5302061085520298}
      stance_knee: {phi_k_st: 0.00047841288037424887, dphi_k_st: 0.06700065710579521, bias: 0.074782409447046}
      swing_knee: {phi_k_sw: 0.08915492182751501, dphi_k_sw: 0.03764842362097249, bias: -0.14764862708376375}
      stance_ankle: {phi_b: -0.0714547419970019, phi_k_st: 0.006888458978856488, phi_a_st: 0.037407995731666276, phi_a_sw: 0.11325065854679509, dphi_t_st: -0.05815536975476743, dphi_il: -0.01801444841006373, dphi_k_st: 0.045714797717231456, dphi_a_st: -0.011091606026353493, dphi_a_sw: -0.007667143341140564, bias: -0.5620946241840842}
      swing_ankle: {phi_a_sw: 0.05497136590751961, dphi_a_sw: -0.10145543206857086, bias: 0.06613093285124952}
      hip_adduction: {phi_a_st: 0.1744139921264663, dphi_a_st: 0.02807479588344367, phi_roll: 0.04011002800562478, phi_yaw: -0.10247255674937739, phi_add: 0.10944896804940385, dphi_roll: 0.15439319450386127, dphi_yaw: 0.023536459465268576, dphi_add: -0.146290866807892, bias: 0.23236920354862803}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200020408064876, inter_leg: 0.9719150466352908, stance_knee: 1.0313981340715765, swing_knee: 0.8364100692323555, stance_ankle: 1.0352949401803275, swing_ankle: 0.988208122853716, hip_adduction: 0.970817515264406}
    pd_gains:
      upper_body: {kp: 36.86149436126314, kd: 1.1368666213172585}
      inter_leg: {kp: 28.036558662864625, kd: 0.21148514754234962}
      stance_knee: {kp: 39.64814059806618, kd: 1.310533457886744}
      swing_knee: {kp: 2.7379637717456746, kd: 0.0793499535689091}
      stance_ankle: {kp: 34.48069464457027, kd: 0.3566625148892969}
      swing_ankle: {kp: 6.821074370450095, kd: 0.4735704251726459}
      hip_adduction: {kp: 15.531151874552968, kd: 1.031172296450524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04382618416191583, phi_a_st: -0.21818766849518081, dphi_b: -0.02300084539585149, dphi_k_st: 0.06659721325323308, dphi_k_sw: -0.04112795571694311, dphi_a_st: -0.0015617537801850226, bias: -0.46483114944056997}
      inter_leg: {phi_t_st: -0.042980939839557336, phi_il: 0.013173893634521868, phi_k_st: 0.05633482828391148, phi_k_sw: -0.21032546748163763, phi_a_st: 0.07811033673058268, dphi_il: -0.19270036802084306, bias: 0.5305621096417368}
      stance_knee: {phi_k_st: -0.010436698333178963, dphi_k_st: 0.07518767995693529, bias: 0.07659797747099649}
      swing_knee: {phi_k_sw: 0.0921001900791602, dphi_k_sw: 0.03327506005478946, bias: -0.1293433998416855}
      stance_ankle: {phi_b: -0.018432240432642796, phi_k_st: 0.03579938648747623, phi_a_st: 0.05551637036919214, phi_a_sw: 0.12191670893477523, dphi_t_st: -0.0671190319917485, dphi_il: -0.03354722112354773, dphi_k_st: 0.040633371517856766, dphi_a_st: -0.004115130121870496, dphi_a_sw: 0.0028250088592187226, bias: -0.5968375020571021}
      swing_ankle: {phi_a_sw: 0.05027370518166413, dphi_a_sw: -0.08352202277268925, bias: 0.07800062632469104}
      hip_adduction: {phi_a_st: 0.1696113725198048, dphi_a_st: 0.042583167926605436, phi_roll: -0.0007162006010608545, phi_yaw: -0.10882617661527508, phi_add: 0.06431175820055211, dphi_roll: 0.15329380482879784, dphi_yaw: 0.023286922982657728, dphi_add: -0.1345379754321293, bias: 0.22758385303628276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438869845894312, inter_leg: 0.9607083326364935, stance_knee: 1.0439996661552329, swing_knee: 0.8460386573456805, stance_ankle: 1.0317446828412618, swing_ankle: 0.9898986707972712, hip_adduction: 0.9957595108200904}
    pd_gains:
      upper_body: {kp: 36.909106282838245, kd: 1.101484468376511}
      inter_leg: {kp: 28.04702681445642, kd: 0.20178695445902475}
      stance_knee: {kp: 39.66874199016309, kd: 1.2791464460257749}
      swing_knee: {kp: 2.732374621000498, kd: 0.08142492278313436}
      stance_ankle: {kp: 34.459151084471266, kd: 0.3711585764327185}
      swing_ankle: {kp: 6.830831794805417, kd: 0.464038128624793}
      hip_adduction: {kp: 15.52496946704605, kd: 1.059329655363531}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04305384433204764, phi_a_st: -0.20153526725861168, dphi_b: -0.028234230960624565, dphi_k_st: 0.04656816082556715, dphi_k_sw: -0.019459586504868967, dphi_a_st: 0.01641092409778175, bias: -0.48342335918960894}
      inter_leg: {phi_t_st: -0.023189494976775964, phi_il: 0.027794433948726733, phi_k_st: 0.06815485774416191, phi_k_sw: -0.18606502004584186, phi_a_st: 0.07260261814023954, dphi_il: -0.2092433223526532, bias: 0.5315254488036926}
      stance_knee: {phi_k_st: 0.0005055143259222426, dphi_k_st: 0.09660670476139012, bias: 0.09696806793875576}
      swing_knee: {phi_k_sw: 0.07162213635789218, dphi_k_sw: 0.02140082619513423, bias: -0.11231768752931223}
      stance_ankle: {phi_b: -0.03790869742423735, phi_k_st: 0.012728751151909315, phi_a_st: 0.05554213680080147, phi_a_sw: 0.11269699255779551, dphi_t_st: -0.08044641353214539, dphi_il: -0.021759948524759612, dphi_k_st: 0.03311834363100405, dphi_a_st: 0.01979081365919773, dphi_a_sw: -0.006349514201030106, bias: -0.5335972499949825}
      swing_ankle: {phi_a_sw: -0.007475431610627812, dphi_a_sw: -0.07820534091069771, bias: 0.06885315972109572}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: -0.005710689189770908, phi_yaw: -0.09544862846142804, phi_add: 0.0996258173445534, dphi_roll: 0.14534911079378865, dphi_yaw: 0.01518400089085876, dphi_add: -0.12636132578188525, bias: 0.23903810584424004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436022443305886, inter_leg: 0.9677485157165422, stance_knee: 1.0436038079237162, swing_knee: 0.8478148763465084, stance_ankle: 1.0324664378253001, swing_ankle: 0.9788958200826197, hip_adduction: 1.0264736202754923}
    pd_gains:
      upper_body: {kp: 36.86976341628491, kd: 1.128824556125867}
      inter_leg: {kp: 28.069748554115584, kd: 0.21462842343014046}
      stance_knee: {kp: 39.631002015952156, kd: 1.2843435495150766}
      swing_knee: {kp: 2.7623283301681734, kd: 0.08139173008752952}
      stance_ankle: {kp: 34.45283790421105, kd: 0.3527335696565267}
      swing_ankle: {kp: 6.814394138241814, kd: 0.46280058726949586}
      hip_adduction: {kp: 15.536961646559218, kd: 1.022894687653116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054109484627516746, phi_a_st: -0.1955420926281483, dphi_b: -0.039795950315915506, dphi_k_st: 0.0886729309416349, dphi_k_sw: -0.04148796685543444, dphi_a_st: 0.004242439166306982, bias: -0.4605396615089374}
      inter_leg: {phi_t_st: -0.026540729299931513, phi_il: 0.04873011743754383, phi_k_st: 0.05214911396708314, phi_k_sw: -0.1929691637373117, phi_a_st: 0.050206577171111974, dphi_il: -0.19240635129944142, bias: 0.5339060245202808}
      stance_knee: {phi_k_st: -0.00406977091466947, dphi_k_st: 0.07901070265419642, bias: 0.07494761905928189}
      swing_knee: {phi_k_sw: 0.071292367865127, dphi_k_sw: 0.033212284271931965, bias: -0.16695787359295586}
      stance_ankle: {phi_b: -0.0513035641112657, phi_k_st: 0.021304093226726842, phi_a_st: 0.06787493402492498, phi_a_sw: 0.12021130406711943, dphi_t_st: -0.055776177616002606, dphi_il: -0.025215903655768604, dphi_k_st: 0.017395273590659996, dphi_a_st: -0.005500590735791981, dphi_a_sw: -0.010816848605159808, bias: -0.5715731660877591}
      swing_ankle: {phi_a_sw: 0.03942018730143773, dphi_a_sw: -0.1029490281360133, bias: 0.08031607430668025}
      hip_adduction: {phi_a_st: 0.17080614618793502, dphi_a_st: 0.009403339724749498, phi_roll: 0.029265032093747863, phi_yaw: -0.08641509034315234, phi_add: 0.11563558154451484, dphi_roll: 0.1648748548819767, dphi_yaw: 0.023013466203949513, dphi_add: -0.11388592621851022, bias: 0.2474608640182199}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943262154211246, inter_leg: 0.9807829395328226, stance_knee: 1.0387899399209424, swing_knee: 0.8590773042858751, stance_ankle: 1.0234140335463553, swing_ankle: 0.9838852249148733, hip_adduction: 1.0151326738861979}
    pd_gains:
      upper_body: {kp: 36.90000042317149, kd: 1.1332779197439466}
      inter_leg: {kp: 28.051929726527035, kd: 0.21629142856092387}
      stance_knee: {kp: 39.63530799148578, kd: 1.311050858037345}
      swing_knee: {kp: 2.7557119210261183, kd: 0.08270895606118796}
      stance_ankle: {kp: 34.448707051996706, kd: 0.38108441787580954}
      swing_ankle: {kp: 6.792769622194378, kd: 0.464742953097939}
      hip_adduction: {kp: 15.509909143942176, kd: 1.0389372900921419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05247484582341038, phi_a_st: -0.18296503158403135, dphi_b: -0.027518429988948455, dphi_k_st: 0.06677836636393066, dphi_k_sw: -0.042707775486399625, dphi_a_st: 0.0012559510764575627, bias: -0.4691066228801415}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: -0.02233454472671985, phi_k_st: 0.06606106236187215, phi_k_sw: -0.212877764239689, phi_a_st: 0.04274322983536308, dphi_il: -0.19595102804782497, bias: 0.527423715689067}
      stance_knee: {phi_k_st: -0.009582333881147802, dphi_k_st: 0.07695021919273948, bias: 0.07456889624090217}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.0030184103019524535, bias: -0.12338540343952234}
      stance_ankle: {phi_b: -0.049030227302473375, phi_k_st: 0.03660742707390342, phi_a_st: 0.03725722021969104, phi_a_sw: 0.1135889384397881, dphi_t_st: -0.051973753618380525, dphi_il: -0.016571392776213285, dphi_k_st: 0.028487537404408996, dphi_a_st: -0.0058089292744117225, dphi_a_sw: -0.0025757180956110463, bias: -0.5710329602216672}
      swing_ankle: {phi_a_sw: 0.03866232092695762, dphi_a_sw: -0.10375850002730816, bias: 0.0942578700314818}
      hip_adduction: {phi_a_st: 0.17201862975614327, dphi_a_st: 0.05027064565265661, phi_roll: 0.04678820673051248, phi_yaw: -0.10632450177209642, phi_add: 0.06303754042506121, dphi_roll: 0.1444549644755664, dphi_yaw: 0.025792512087049593, dphi_add: -0.1220016090062902, bias: 0.2546416559698562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286089710415139, inter_leg: 0.96902586411921, stance_knee: 0.9944914754802539, swing_knee: 0.8370686503243788, stance_ankle: 1.0332983531865063, swing_ankle: 0.9849632947566604, hip_adduction: 0.9756916777480596}
    pd_gains:
      upper_body: {kp: 36.88933877945478, kd: 1.1315188058974317}
      inter_leg: {kp: 28.051929726527035, kd: 0.20698377994081435}
      stance_knee: {kp: 39.64899364101455, kd: 1.311050858037345}
      swing_knee: {kp: 2.7358663163793553, kd: 0.07434777141243233}
      stance_ankle: {kp: 34.4735179651492, kd: 0.35544061498752744}
      swing_ankle: {kp: 6.8147093489637856, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.509909143942176, kd: 1.0383909725363742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04435218737754959, phi_a_st: -0.20984326583455237, dphi_b: -0.006745151302034093, dphi_k_st: 0.06677836636393066, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.03999453663389618, bias: -0.4745247731458218}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: 0.01158673317737733, phi_k_st: 0.05989059091682923, phi_k_sw: -0.19047709640403257, phi_a_st: 0.05906713325080609, dphi_il: -0.19595102804782497, bias: 0.5330413424468848}
      stance_knee: {phi_k_st: -0.01358921794200844, dphi_k_st: 0.07695021919273948, bias: 0.056292274086422775}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.028212534336661495, bias: -0.12338540343952234}
      stance_ankle: {phi_b: -0.02392069618259721, phi_k_st: 0.028619704882661252, phi_a_st: 0.05172534590494516, phi_a_sw: 0.10217495769247434, dphi_t_st: -0.07544209137756736, dphi_il: -0.014480730089789147, dphi_k_st: 0.028487537404408996, dphi_a_st: -0.004609238707067462, dphi_a_sw: -0.0025757180956110463, bias: -0.5403041678201909}
      swing_ankle: {phi_a_sw: 0.038941613289841075, dphi_a_sw: -0.08336757321478386, bias: 0.0942578700314818}
      hip_adduction: {phi_a_st: 0.16902781224980826, dphi_a_st: 0.05027064565265661, phi_roll: -0.004575168240231209, phi_yaw: -0.11132493964188689, phi_add: 0.08461341228041869, dphi_roll: 0.16244974237121182, dphi_yaw: 0.025792512087049593, dphi_add: -0.0890280012207327, bias: 0.2234816582018459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350524969574097, inter_leg: 0.9723329742543745, stance_knee: 1.040739766148543, swing_knee: 0.8430429323281687, stance_ankle: 1.0187715015262744, swing_ankle: 0.9659610753020683, hip_adduction: 0.9593947832826037}
    pd_gains:
      upper_body: {kp: 36.909106282838245, kd: 1.101484468376511}
      inter_leg: {kp: 28.055852994583606, kd: 0.19733568782845146}
      stance_knee: {kp: 39.66874199016309, kd: 1.2836730407387142}
      swing_knee: {kp: 2.732374621000498, kd: 0.08142492278313436}
      stance_ankle: {kp: 34.45710728953536, kd: 0.3618260406561276}
      swing_ankle: {kp: 6.808909923379721, kd: 0.4601912398920482}
      hip_adduction: {kp: 15.496838869444241, kd: 1.0346143939852988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04080646553085142, phi_a_st: -0.20911136964767227, dphi_b: -0.03401904511720718, dphi_k_st: 0.09101798844833547, dphi_k_sw: -0.026851002789184716, dphi_a_st: 0.01641092409778175, bias: -0.48342335918960894}
      inter_leg: {phi_t_st: -0.023189494976775964, phi_il: 0.027794433948726733, phi_k_st: 0.06815485774416191, phi_k_sw: -0.20795794435667583, phi_a_st: 0.07260261814023954, dphi_il: -0.19479634982962848, bias: 0.5379327932322854}
      stance_knee: {phi_k_st: -0.009362622642179734, dphi_k_st: 0.06619644594604117, bias: 0.09696806793875576}
      swing_knee: {phi_k_sw: 0.07308002707910523, dphi_k_sw: 0.02882422175444193, bias: -0.1591608378763008}
      stance_ankle: {phi_b: -0.03790869742423735, phi_k_st: 0.00953378633704836, phi_a_st: 0.06572750482466129, phi_a_sw: 0.12505066695253134, dphi_t_st: -0.0618971464770584, dphi_il: -0.021759948524759612, dphi_k_st: 0.019667327217436276, dphi_a_st: -0.017995482028242797, dphi_a_sw: 0.013159565206412368, bias: -0.5335972499949825}
      swing_ankle: {phi_a_sw: -0.007475431610627812, dphi_a_sw: -0.1005460773144818, bias: 0.07503691706714535}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: 0.04070417718163777, phi_yaw: -0.09544862846142804, phi_add: 0.0996258173445534, dphi_roll: 0.16495808111705937, dphi_yaw: 0.01518400089085876, dphi_add: -0.1165702985773731, bias: 0.23903810584424004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933019221924191, inter_leg: 0.9784905734007014, stance_knee: 1.0298259053669694, swing_knee: 0.8590834938138684, stance_ankle: 1.0198489156297532, swing_ankle: 1.020264203654345, hip_adduction: 1.023380127230522}
    pd_gains:
      upper_body: {kp: 36.9039588834155, kd: 1.1351087823421704}
      inter_leg: {kp: 28.04604299880709, kd: 0.20446510324992934}
      stance_knee: {kp: 39.66026071317193, kd: 1.2927296607330392}
      swing_knee: {kp: 2.7615524235086353, kd: 0.08843240330917043}
      stance_ankle: {kp: 34.47021791448214, kd: 0.3560665868421961}
      swing_ankle: {kp: 6.817983892936901, kd: 0.4504034137275588}
      hip_adduction: {kp: 15.534593314934613, kd: 1.037205990617658}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0467805155159175, phi_a_st: -0.18635869690053297, dphi_b: -0.03636309723709648, dphi_k_st: 0.06694665734765079, dphi_k_sw: -0.028221846593907134, dphi_a_st: 0.026014214157738122, bias: -0.47178614251608625}
      inter_leg: {phi_t_st: -0.018662664949993447, phi_il: -0.007869828843876697, phi_k_st: 0.053398041232662764, phi_k_sw: -0.19982290624306032, phi_a_st: 0.07001369095615702, dphi_il: -0.20375991508643318, bias: 0.5310012330751899}
      stance_knee: {phi_k_st: -0.013145682071989868, dphi_k_st: 0.06521099680457206, bias: 0.0752111391418621}
      swing_knee: {phi_k_sw: 0.08577597712827374, dphi_k_sw: 0.009819213647401171, bias: -0.15669599531399056}
      stance_ankle: {phi_b: -0.05417533422763503, phi_k_st: 0.0035859145316481378, phi_a_st: 0.037440542899921825, phi_a_sw: 0.11016940157435028, dphi_t_st: -0.07560047760281698, dphi_il: -0.031607937623215794, dphi_k_st: 0.02417296451047618, dphi_a_st: 0.008127257917869423, dphi_a_sw: -0.004150053587574781, bias: -0.5708034838383362}
      swing_ankle: {phi_a_sw: 0.006549449177550906, dphi_a_sw: -0.10194301641504445, bias: 0.07823709906301254}
      hip_adduction: {phi_a_st: 0.21032742212120928, dphi_a_st: 2.2442634973728233e-05, phi_roll: 0.044299398806076605, phi_yaw: -0.09255107276354849, phi_add: 0.10465488345336832, dphi_roll: 0.1613849483741126, dphi_yaw: 0.019443370666960596, dphi_add: -0.08183846771673714, bias: 0.2224368515231777}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9490127074607271, inter_leg: 0.9681446554829293, stance_knee: 1.036278395805114, swing_knee: 0.8423977848792199, stance_ankle: 1.0632053102563332, swing_ankle: 0.9480508694905891, hip_adduction: 0.9571844683268368}
    pd_gains:
      upper_body: {kp: 36.943449197022254, kd: 1.1491445015797177}
      inter_leg: {kp: 28.03772566333338, kd: 0.21208020653108042}
      stance_knee: {kp: 39.62318950900432, kd: 1.2932032638718123}
      swing_knee: {kp: 2.7357169846135805, kd: 0.08222075629970499}
      stance_ankle: {kp: 34.45920650232025, kd: 0.36931404735506596}
      swing_ankle: {kp: 6.803492919149462, kd: 0.45406163752269707}
      hip_adduction: {kp: 15.493893078403154, kd: 1.0474812578106838}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.023218212643431574, phi_a_st: -0.19466377872312385, dphi_b: -0.0007183289597310332, dphi_k_st: 0.07563730555404224, dphi_k_sw: -0.033937033875718566, dphi_a_st: 0.012898788772358238, bias: -0.4739911221644566}
      inter_leg: {phi_t_st: -0.03798116767781985, phi_il: -0.008457340422072517, phi_k_st: 0.04464082442209373, phi_k_sw: -0.20634102589189152, phi_a_st: 0.05864601541479211, dphi_il: -0.20573323757906448, bias: 0.5426476031615236}
      stance_knee: {phi_k_st: -0.008763863201436586, dphi_k_st: 0.0857033882058726, bias: 0.09110904866529619}
      swing_knee: {phi_k_sw: 0.07924826261435085, dphi_k_sw: 0.03796857344866369, bias: -0.12174522042193016}
      stance_ankle: {phi_b: -0.06141493913679866, phi_k_st: 0.03265433715058088, phi_a_st: 0.04685341318165124, phi_a_sw: 0.11425706070285722, dphi_t_st: -0.07513430356753964, dphi_il: -0.02602743798919864, dphi_k_st: 0.04665970479664577, dphi_a_st: 0.007094821223837994, dphi_a_sw: 0.004939957773715707, bias: -0.5850370455726098}
      swing_ankle: {phi_a_sw: 0.04788110070714198, dphi_a_sw: -0.07675427262405797, bias: 0.0994316976047539}
      hip_adduction: {phi_a_st: 0.15302321461084223, dphi_a_st: 0.02759847874692809, phi_roll: -0.012158938015914611, phi_yaw: -0.11075358731814598, phi_add: 0.11571414539694805, dphi_roll: 0.15538719216648134, dphi_yaw: -0.0034041444033183765, dphi_add: -0.1215614778120312, bias: 0.23841108487619533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149731552905542, inter_leg: 0.9671119061302805, stance_knee: 1.024176128798901, swing_knee: 0.8434103951426493, stance_ankle: 1.029286750910751, swing_ankle: 0.9745235916493471, hip_adduction: 0.9689576486975264}
    pd_gains:
      upper_body: {kp: 36.903335712494524, kd: 1.0971828317102728}
      inter_leg: {kp: 28.05692223826528, kd: 0.20539960245883768}
      stance_knee: {kp: 39.66145779680633, kd: 1.2995279463304097}
      swing_knee: {kp: 2.735528591356024, kd: 0.06853788745186769}
      stance_ankle: {kp: 34.45369309505346, kd: 0.36752402681218155}
      swing_ankle: {kp: 6.789825137205065, kd: 0.45135707199655645}
      hip_adduction: {kp: 15.51239366679533, kd: 1.0631721692092544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04125469536820317, phi_a_st: -0.22781552639710087, dphi_b: -0.027506350722569656, dphi_k_st: 0.0837338803815116, dphi_k_sw: -0.023096846022516476, dphi_a_st: 0.014742776350007841, bias: -0.436486873096086}
      inter_leg: {phi_t_st: -0.01633813905321588, phi_il: 0.03695943270644063, phi_k_st: 0.06785430144047454, phi_k_sw: -0.18679357767774302, phi_a_st: 0.041056136834138744, dphi_il: -0.20095027394925208, bias: 0.5309561151230276}
      stance_knee: {phi_k_st: -0.012777277940390111, dphi_k_st: 0.07888933911713271, bias: 0.07246394679806066}
      swing_knee: {phi_k_sw: 0.08887413425815177, dphi_k_sw: 0.033784452014477565, bias: -0.13838138747910664}
      stance_ankle: {phi_b: -0.048873774091174896, phi_k_st: 0.014543142783022756, phi_a_st: 0.04262954830806901, phi_a_sw: 0.11128838472755963, dphi_t_st: -0.06422817809309969, dphi_il: -0.014013511334840996, dphi_k_st: -0.012344288537953106, dphi_a_st: 0.009388711325964492, dphi_a_sw: 0.018245885606438944, bias: -0.5888302741799714}
      swing_ankle: {phi_a_sw: 0.011106638073416093, dphi_a_sw: -0.0727367553579842, bias: 0.08399419473871199}
      hip_adduction: {phi_a_st: 0.2244525239288839, dphi_a_st: 0.03838519453821159, phi_roll: -0.00609996760751058, phi_yaw: -0.1165703951500047, phi_add: 0.060351355943500745, dphi_roll: 0.14615590633812975, dphi_yaw: 0.057089062408151835, dphi_add: -0.12394406186701742, bias: 0.2411510250591069}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9402842254450094, inter_leg: 0.9799677489792046, stance_knee: 1.048091802284002, swing_knee: 0.8100911826060945, stance_ankle: 1.038939629181538, swing_ankle: 0.9705842586784174, hip_adduction: 1.0197178540017715}
    pd_gains:
      upper_body: {kp: 36.85583449956443, kd: 1.1358277991535863}
      inter_leg: {kp: 28.050932297554553, kd: 0.19999460407469602}
      stance_knee: {kp: 39.67463745795942, kd: 1.2896400440592855}
      swing_knee: {kp: 2.7626579157889304, kd: 0.08634176936909113}
      stance_ankle: {kp: 34.44356130943461, kd: 0.3810699967412462}
      swing_ankle: {kp: 6.763642721463255, kd: 0.4445761758685631}
      hip_adduction: {kp: 15.529485081844419, kd: 1.0270240418912147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0405406521654492, phi_a_st: -0.20162606086787366, dphi_b: -0.02745069795774628, dphi_k_st: 0.09713780045391969, dphi_k_sw: -0.048414843154483064, dphi_a_st: -0.011755238690802684, bias: -0.49516027058163464}
      inter_leg: {phi_t_st: -0.02273787526261596, phi_il: 0.03552317060508018, phi_k_st: 0.051200824199798954, phi_k_sw: -0.18169065679828555, phi_a_st: 0.05534307472185965, dphi_il: -0.1880677336911928, bias: 0.5226439042327667}
      stance_knee: {phi_k_st: -0.0048060282498305525, dphi_k_st: 0.1054055981916922, bias: 0.0702314715723412}
      swing_knee: {phi_k_sw: 0.08757251544231064, dphi_k_sw: 0.02458006428476331, bias: -0.16512282475747325}
      stance_ankle: {phi_b: -0.05955516210957838, phi_k_st: 0.03120235687364402, phi_a_st: 0.044522544238988694, phi_a_sw: 0.12316632503736097, dphi_t_st: -0.03490066359392994, dphi_il: -0.014010926694542885, dphi_k_st: 0.032842513260085436, dphi_a_st: 0.00019853816759138332, dphi_a_sw: 0.00022726246894583333, bias: -0.5420092392041086}
      swing_ankle: {phi_a_sw: -0.06909744814984646, dphi_a_sw: -0.10836340662583938, bias: 0.07751176214465966}
      hip_adduction: {phi_a_st: 0.14460341592244302, dphi_a_st: 0.00829359740803702, phi_roll: 0.05229711486844306, phi_yaw: -0.09128320422682064, phi_add: 0.10462673748460982, dphi_roll: 0.16906157469790167, dphi_yaw: 0.04431701496835241, dphi_add: -0.13444274434232126, bias: 0.24150090771039756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920836464365463, inter_leg: 1.021813943280311, stance_knee: 1.0481387423181696, swing_knee: 0.8370675846659479, stance_ankle: 1.0296827050055246, swing_ankle: 0.952717260225918, hip_adduction: 0.9530283831956059}
    pd_gains:
      upper_body: {kp: 36.897959774280764, kd: 1.1033729104775745}
      inter_leg: {kp: 28.06001326171427, kd: 0.22361377499165472}
      stance_knee: {kp: 39.668003381426615, kd: 1.3021132976402536}
      swing_knee: {kp: 2.7336565384900453, kd: 0.07557497998763202}
      stance_ankle: {kp: 34.46339975240094, kd: 0.36717743990915686}
      swing_ankle: {kp: 6.800424240193943, kd: 0.4654191891092718}
      hip_adduction: {kp: 15.496883463417703, kd: 1.034403497030179}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04170167107182564, phi_a_st: -0.20840046813886237, dphi_b: -0.03614891186206671, dphi_k_st: 0.04495840841420345, dphi_k_sw: -0.02053025946112563, dphi_a_st: 0.018205551132337724, bias: -0.49065911713449306}
      inter_leg: {phi_t_st: -0.028354380028296766, phi_il: 0.040932280042957125, phi_k_st: 0.06637116503422452, phi_k_sw: -0.20277656279375036, phi_a_st: 0.06846339194951241, dphi_il: -0.21163286240479467, bias: 0.5421904688285244}
      stance_knee: {phi_k_st: -0.01844777073252861, dphi_k_st: 0.07595143495792318, bias: 0.09128812409744183}
      swing_knee: {phi_k_sw: 0.09485709910638512, dphi_k_sw: 0.03343921728323002, bias: -0.12458164035777558}
      stance_ankle: {phi_b: -0.032483391633641466, phi_k_st: 0.006752215025257035, phi_a_st: 0.05891604667664621, phi_a_sw: 0.108961526770494, dphi_t_st: -0.05360298716390334, dphi_il: -0.026577773539673895, dphi_k_st: 0.03150122627566634, dphi_a_st: -0.000643928959952412, dphi_a_sw: 0.016842728388779617, bias: -0.5327299761206428}
      swing_ankle: {phi_a_sw: 0.014626941016133375, dphi_a_sw: -0.07892252627941371, bias: 0.06701528938829707}
      hip_adduction: {phi_a_st: 0.19777347989168217, dphi_a_st: 0.03344611776042088, phi_roll: -0.021625183292115595, phi_yaw: -0.10268204382448753, phi_add: 0.10059406484558497, dphi_roll: 0.14540713031533217, dphi_yaw: 0.008569972276118495, dphi_add: -0.12940526962258322, bias: 0.24694801642287365}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9319048661483628, inter_leg: 0.966714876694436, stance_knee: 1.0392861576180925, swing_knee: 0.843561376550365, stance_ankle: 1.0164269147884957, swing_ankle: 0.9731511094167221, hip_adduction: 0.9749450007539562}
    pd_gains:
      upper_body: {kp: 36.87412364270993, kd: 1.142607801617036}
      inter_leg: {kp: 28.063229220998984, kd: 0.21607638185049802}
      stance_knee: {kp: 39.62834362198466, kd: 1.2852868197917078}
      swing_knee: {kp: 2.75320652555399, kd: 0.09135056505678682}
      stance_ankle: {kp: 34.45279170971717, kd: 0.3883277189771835}
      swing_ankle: {kp: 6.807313139871201, kd: 0.4588822930192666}
      hip_adduction: {kp: 15.537380673376928, kd: 1.0367245344075064}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04135245525087723, phi_a_st: -0.19184326929967976, dphi_b: -0.024289574473785654, dphi_k_st: 0.07450044699939955, dphi_k_sw: -0.04330376018794283, dphi_a_st: 0.002364594534240227, bias: -0.47091276130804877}
      inter_leg: {phi_t_st: -0.033148814680452186, phi_il: 0.04620917026729712, phi_k_st: 0.05471880943795336, phi_k_sw: -0.200672890972335, phi_a_st: 0.05524931635590962, dphi_il: -0.19580061053082023, bias: 0.5394531913036485}
      stance_knee: {phi_k_st: -0.010923147136666679, dphi_k_st: 0.07786270525797848, bias: 0.08154555499168784}
      swing_knee: {phi_k_sw: 0.08472883343087022, dphi_k_sw: 0.0052957203725876, bias: -0.1204760036896366}
      stance_ankle: {phi_b: -0.061484987439685036, phi_k_st: 0.012161340546114598, phi_a_st: 0.0426976557881958, phi_a_sw: 0.12812769155075604, dphi_t_st: -0.06214506718633824, dphi_il: -0.016996536518871813, dphi_k_st: 0.021841547194684872, dphi_a_st: -0.012417813493371118, dphi_a_sw: -0.00011140867224060163, bias: -0.5985005936577015}
      swing_ankle: {phi_a_sw: 0.03420701368954917, dphi_a_sw: -0.10396389212937625, bias: 0.07650998789763933}
      hip_adduction: {phi_a_st: 0.20438491333938158, dphi_a_st: 0.05520636757707058, phi_roll: 0.046458518698536, phi_yaw: -0.09678142972405208, phi_add: 0.06235758036547345, dphi_roll: 0.1480968670509786, dphi_yaw: 0.022490494606690066, dphi_add: -0.11490585296841006, bias: 0.255991616913322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281787268394978, inter_leg: 1.0211843538742567, stance_knee: 1.0466226626322699, swing_knee: 0.8498405594124916, stance_ankle: 1.0314593896941164, swing_ankle: 0.9524679187102542, hip_adduction: 0.9577873997847349}
    pd_gains:
      upper_body: {kp: 36.9014823743059, kd: 1.1012989440049856}
      inter_leg: {kp: 28.057457089936374, kd: 0.2117999404005603}
      stance_knee: {kp: 39.67318558619857, kd: 1.2818272190404156}
      swing_knee: {kp: 2.7415458982115175, kd: 0.07694070967815379}
      stance_ankle: {kp: 34.46266312050447, kd: 0.35241133172936695}
      swing_ankle: {kp: 6.795726171636357, kd: 0.4609146277294681}
      hip_adduction: {kp: 15.493370147497904, kd: 1.026424612523889}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04206238825976882, phi_a_st: -0.2090226582985517, dphi_b: -0.01859759498948132, dphi_k_st: 0.051632013525214654, dphi_k_sw: -0.03112808621671459, dphi_a_st: 0.013390199853477662, bias: -0.4795862641403063}
      inter_leg: {phi_t_st: -0.025981270844047673, phi_il: 0.03014339124188549, phi_k_st: 0.07316708766018565, phi_k_sw: -0.20273109186918242, phi_a_st: 0.06773870447018741, dphi_il: -0.2147123940333508, bias: 0.5418755975061809}
      stance_knee: {phi_k_st: -0.0041048995405259855, dphi_k_st: 0.08293741024405454, bias: 0.09896374568341892}
      swing_knee: {phi_k_sw: 0.07909058701101912, dphi_k_sw: 0.028049205823117963, bias: -0.11207520263397855}
      stance_ankle: {phi_b: -0.03863249097911918, phi_k_st: 0.012888363322359254, phi_a_st: 0.0465063716149138, phi_a_sw: 0.11401162685258749, dphi_t_st: -0.06552869678241303, dphi_il: -0.005565986499449452, dphi_k_st: 0.018428077145496644, dphi_a_st: -0.0003117006416476233, dphi_a_sw: 0.007203437825031819, bias: -0.5242966801253744}
      swing_ankle: {phi_a_sw: 0.005603553262237333, dphi_a_sw: -0.08093856592067099, bias: 0.061933726491075425}
      hip_adduction: {phi_a_st: 0.20908779935082758, dphi_a_st: 0.03818265066233589, phi_roll: -0.001686107345042506, phi_yaw: -0.09515451795163339, phi_add: 0.10596010178123343, dphi_roll: 0.154345747217366, dphi_yaw: 0.022491865692536438, dphi_add: -0.10998534644109213, bias: 0.2344901457900384}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456779638999513, inter_leg: 0.9627523284507714, stance_knee: 1.053676532396056, swing_knee: 0.837730731571242, stance_ankle: 1.0454141980816214, swing_ankle: 0.9790136026020175, hip_adduction: 0.9786165009824962}
    pd_gains:
      upper_body: {kp: 36.908186381871076, kd: 1.1112993011010037}
      inter_leg: {kp: 28.05652214771096, kd: 0.21872004357387664}
      stance_knee: {kp: 39.63251581361545, kd: 1.2978350751044}
      swing_knee: {kp: 2.7371077210470243, kd: 0.07535114113329447}
      stance_ankle: {kp: 34.4579361300203, kd: 0.36560208137011224}
      swing_ankle: {kp: 6.810185549543961, kd: 0.44809871574399485}
      hip_adduction: {kp: 15.540977967904, kd: 1.0473513202463083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.01212854392637373, phi_a_st: -0.22644581183142004, dphi_b: -0.032248266762417314, dphi_k_st: 0.043914370826413834, dphi_k_sw: -0.03078255212491786, dphi_a_st: 0.008497059108062359, bias: -0.49341268115722964}
      inter_leg: {phi_t_st: -0.028777076671696288, phi_il: 0.024012573184752847, phi_k_st: 0.07450237923294963, phi_k_sw: -0.18876030492239873, phi_a_st: 0.05217368475865834, dphi_il: -0.1886170665605646, bias: 0.541751547114781}
      stance_knee: {phi_k_st: -0.0002447050095429077, dphi_k_st: 0.08633349540272973, bias: 0.06878860724852744}
      swing_knee: {phi_k_sw: 0.08736090264891194, dphi_k_sw: 0.034524183210144985, bias: -0.09994124256139356}
      stance_ankle: {phi_b: -0.050632263722983004, phi_k_st: 0.01816599048198321, phi_a_st: 0.03802817022629846, phi_a_sw: 0.1247168579382421, dphi_t_st: -0.05473477987513911, dphi_il: -0.014325397945131513, dphi_k_st: -0.004252459422510641, dphi_a_st: -0.008500550520957762, dphi_a_sw: 0.015050193350079984, bias: -0.565956765873107}
      swing_ankle: {phi_a_sw: 0.03613497724721072, dphi_a_sw: -0.10912691221722146, bias: 0.07890347794631326}
      hip_adduction: {phi_a_st: 0.16680359644010298, dphi_a_st: 0.044887941339189816, phi_roll: -0.010979577179096393, phi_yaw: -0.08194320173847632, phi_add: 0.11298080171123456, dphi_roll: 0.157311472666893, dphi_yaw: 0.017504540277991663, dphi_add: -0.12489666650439607, bias: 0.25018790900562526}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346751390615324, inter_leg: 0.9866240872339358, stance_knee: 1.0294558923885664, swing_knee: 0.8460386573456805, stance_ankle: 1.0317446828412618, swing_ankle: 0.9667064960730576, hip_adduction: 1.0112843303523742}
    pd_gains:
      upper_body: {kp: 36.909106282838245, kd: 1.101484468376511}
      inter_leg: {kp: 28.061245030949294, kd: 0.20379662118498154}
      stance_knee: {kp: 39.654055883267475, kd: 1.285698461488901}
      swing_knee: {kp: 2.7382762429713363, kd: 0.0727786507703023}
      stance_ankle: {kp: 34.46139971194078, kd: 0.3618260406561276}
      swing_ankle: {kp: 6.792264850259499, kd: 0.464038128624793}
      hip_adduction: {kp: 15.537550691431102, kd: 1.0346143939852988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04080646553085142, phi_a_st: -0.20714626689651247, dphi_b: -0.028234230960624565, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.02902521766692044, dphi_a_st: -0.0038612573270781414, bias: -0.4873721664371567}
      inter_leg: {phi_t_st: -0.023823294142899, phi_il: 0.027794433948726733, phi_k_st: 0.06815485774416191, phi_k_sw: -0.18897142282841628, phi_a_st: 0.07260261814023954, dphi_il: -0.20334020515296913, bias: 0.5268792491175922}
      stance_knee: {phi_k_st: -0.002219416267368437, dphi_k_st: 0.10271091175450452, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.0784055833156079, dphi_k_sw: 0.027357593692765143, bias: -0.12448797010771184}
      stance_ankle: {phi_b: -0.041871016512952365, phi_k_st: 0.012728751151909315, phi_a_st: 0.05554213680080147, phi_a_sw: 0.11269699255779551, dphi_t_st: -0.04062449469611838, dphi_il: -0.01470514323061659, dphi_k_st: 0.01657142986269493, dphi_a_st: -0.032657234555757586, dphi_a_sw: 0.013159565206412368, bias: -0.5443267125001977}
      swing_ankle: {phi_a_sw: -0.06699238267269712, dphi_a_sw: -0.10277385127341988, bias: 0.06885315972109572}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: 0.04826362337301002, phi_yaw: -0.10060236919629054, phi_add: 0.0996258173445534, dphi_roll: 0.15040179651601032, dphi_yaw: 0.01518400089085876, dphi_add: -0.13031258140557297, bias: 0.23903810584424004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256624183687987, inter_leg: 0.9808237931933506, stance_knee: 1.058677292078239, swing_knee: 0.8318116399512163, stance_ankle: 1.027842801206954, swing_ankle: 0.9641433944184145, hip_adduction: 1.026470564942683}
    pd_gains:
      upper_body: {kp: 36.868289344358075, kd: 1.103523790383574}
      inter_leg: {kp: 28.056866321731167, kd: 0.20669096556858196}
      stance_knee: {kp: 39.64400037684976, kd: 1.3061723823487594}
      swing_knee: {kp: 2.730364805567957, kd: 0.07639732030653001}
      stance_ankle: {kp: 34.47751077101598, kd: 0.35891322917986}
      swing_ankle: {kp: 6.760944477640516, kd: 0.47143977200316733}
      hip_adduction: {kp: 15.533143931011656, kd: 1.0440968717346322}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.029082642471891986, phi_a_st: -0.19303861749283577, dphi_b: -0.00672206454577752, dphi_k_st: 0.10734111549004399, dphi_k_sw: -0.03762098171491881, dphi_a_st: 0.016090153214784665, bias: -0.4707069352481667}
      inter_leg: {phi_t_st: -0.030053439366521217, phi_il: -0.024894569771696996, phi_k_st: 0.05597637144685142, phi_k_sw: -0.18049057799264315, phi_a_st: 0.0697399647325839, dphi_il: -0.18461005364601907, bias: 0.5368700202408412}
      stance_knee: {phi_k_st: 0.009872866008412702, dphi_k_st: 0.08160884165473004, bias: 0.08238906991034413}
      swing_knee: {phi_k_sw: 0.08610041136020939, dphi_k_sw: 0.04588173874844611, bias: -0.15497592240710623}
      stance_ankle: {phi_b: -0.01629246088434433, phi_k_st: 0.016772291921027416, phi_a_st: 0.06404284174923952, phi_a_sw: 0.09358241508959893, dphi_t_st: -0.07487464030896354, dphi_il: -0.015248741489309032, dphi_k_st: 0.018899170853136332, dphi_a_st: -0.00381768261193511, dphi_a_sw: -0.014655940206717436, bias: -0.5350296084743718}
      swing_ankle: {phi_a_sw: 0.03542366234161332, dphi_a_sw: -0.08814426712735754, bias: 0.10259972513676696}
      hip_adduction: {phi_a_st: 0.17027744641223244, dphi_a_st: 0.03691655936401272, phi_roll: 0.02679207924487385, phi_yaw: -0.09214052156319298, phi_add: 0.10685287853466745, dphi_roll: 0.14090473318521504, dphi_yaw: 0.016040131396685364, dphi_add: -0.12900456707510524, bias: 0.23763515013233757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347753725415933, inter_leg: 1.0170247976642681, stance_knee: 1.040739766148543, swing_knee: 0.8460386573456805, stance_ankle: 1.0317446828412618, swing_ankle: 0.9659610753020683, hip_adduction: 0.9742728687786394}
    pd_gains:
      upper_body: {kp: 36.88879235606273, kd: 1.100503178490418}
      inter_leg: {kp: 28.055852994583606, kd: 0.20437314659167424}
      stance_knee: {kp: 39.66874199016309, kd: 1.2815447427265485}
      swing_knee: {kp: 2.754000490983229, kd: 0.08142492278313436}
      stance_ankle: {kp: 34.45488413222663, kd: 0.3618260406561276}
      swing_ankle: {kp: 6.794039825766406, kd: 0.464038128624793}
      hip_adduction: {kp: 15.496838869444241, kd: 1.0346143939852988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04080646553085142, phi_a_st: -0.20911136964767227, dphi_b: -0.028234230960624565, dphi_k_st: 0.04656816082556715, dphi_k_sw: -0.02902521766692044, dphi_a_st: 0.02216426875083672, bias: -0.4474414356660997}
      inter_leg: {phi_t_st: -0.025759135594122223, phi_il: -0.0017563627912466299, phi_k_st: 0.06913246343481406, phi_k_sw: -0.20028127627951825, phi_a_st: 0.06214451089755018, dphi_il: -0.2092433223526532, bias: 0.5480848580969061}
      stance_knee: {phi_k_st: -0.009362622642179734, dphi_k_st: 0.0757624648958405, bias: 0.07319365470430615}
      swing_knee: {phi_k_sw: 0.07162213635789218, dphi_k_sw: 0.027357593692765143, bias: -0.11231768752931223}
      stance_ankle: {phi_b: -0.03790869742423735, phi_k_st: 0.012728751151909315, phi_a_st: 0.05554213680080147, phi_a_sw: 0.11269699255779551, dphi_t_st: -0.06949417849815412, dphi_il: -0.021759948524759612, dphi_k_st: 0.021609071097212097, dphi_a_st: 0.0010729910037605666, dphi_a_sw: 0.013159565206412368, bias: -0.5937600444778862}
      swing_ankle: {phi_a_sw: -0.007475431610627812, dphi_a_sw: -0.08038852723240733, bias: 0.06931247187239846}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: -0.007537003056373923, phi_yaw: -0.09544862846142804, phi_add: 0.0996258173445534, dphi_roll: 0.14057741708030985, dphi_yaw: 0.01518400089085876, dphi_add: -0.08755296109539053, bias: 0.23903810584424004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524205138046485, inter_leg: 0.9575361748989194, stance_knee: 1.042777841845227, swing_knee: 0.8193918022142413, stance_ankle: 1.0396330815570751, swing_ankle: 0.9945326877198455, hip_adduction: 0.9912004343787011}
    pd_gains:
      upper_body: {kp: 36.88125229575068, kd: 1.1430522892542763}
      inter_leg: {kp: 28.05584281407361, kd: 0.20680680995765668}
      stance_knee: {kp: 39.6157695488219, kd: 1.2790346883063464}
      swing_knee: {kp: 2.748527169788174, kd: 0.08600744839185553}
      stance_ankle: {kp: 34.45518206711313, kd: 0.37773414162086066}
      swing_ankle: {kp: 6.83502009990861, kd: 0.4496462969832347}
      hip_adduction: {kp: 15.524669161978666, kd: 1.0578777302493108}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04964320114045319, phi_a_st: -0.20670535287426153, dphi_b: -0.013332495609920303, dphi_k_st: 0.05812601479021485, dphi_k_sw: -0.018464258570191038, dphi_a_st: 0.0038178019758885536, bias: -0.4584357714955957}
      inter_leg: {phi_t_st: -0.027135028583172474, phi_il: -0.0061556925773714345, phi_k_st: 0.06886900287897972, phi_k_sw: -0.18708190345426265, phi_a_st: 0.04844299181049021, dphi_il: -0.17693573157016879, bias: 0.530398281306751}
      stance_knee: {phi_k_st: 0.006946772480099084, dphi_k_st: 0.10068315020054838, bias: 0.0847161974896507}
      swing_knee: {phi_k_sw: 0.05094305171409211, dphi_k_sw: 0.0203005818921224, bias: -0.1224382960867193}
      stance_ankle: {phi_b: -0.052346496115844084, phi_k_st: 0.019618920453707223, phi_a_st: 0.03410734126646539, phi_a_sw: 0.1190739461828153, dphi_t_st: -0.09041943551205023, dphi_il: -0.0010117828738143294, dphi_k_st: 0.037503040686768824, dphi_a_st: 0.017269187706434968, dphi_a_sw: -0.009144643423738061, bias: -0.5876145385281598}
      swing_ankle: {phi_a_sw: -0.07842168485023089, dphi_a_sw: -0.0731021950826078, bias: 0.0653797280257674}
      hip_adduction: {phi_a_st: 0.20830724901903447, dphi_a_st: 0.050028178073229464, phi_roll: -0.012817115746469633, phi_yaw: -0.10993867800810461, phi_add: 0.10681687790868567, dphi_roll: 0.14782079137672127, dphi_yaw: 0.06938602814005213, dphi_add: -0.11789513325503401, bias: 0.22307447417759518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429839825933203, inter_leg: 0.9778071881290226, stance_knee: 1.0597989900873623, swing_knee: 0.8467194259131982, stance_ankle: 1.0278536661907975, swing_ankle: 0.9579061329329743, hip_adduction: 1.0272395527936358}
    pd_gains:
      upper_body: {kp: 36.86426584493373, kd: 1.1351265015892895}
      inter_leg: {kp: 28.07181157496168, kd: 0.21956477036249772}
      stance_knee: {kp: 39.645701967168925, kd: 1.2770223249371597}
      swing_knee: {kp: 2.758580422547734, kd: 0.07753959903401814}
      stance_ankle: {kp: 34.452378579933374, kd: 0.35315357068809455}
      swing_ankle: {kp: 6.812884920744992, kd: 0.4624636116211816}
      hip_adduction: {kp: 15.539617296206492, kd: 1.03962088266094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.035770373257139484, phi_a_st: -0.17755591085194797, dphi_b: -0.025263198305630195, dphi_k_st: 0.09510480154380306, dphi_k_sw: -0.032420861070143546, dphi_a_st: 0.01431344677699994, bias: -0.4560619183246671}
      inter_leg: {phi_t_st: -0.02715240205988281, phi_il: 0.041454680443635684, phi_k_st: 0.03530033172610644, phi_k_sw: -0.19800223028247863, phi_a_st: 0.04912722777391714, dphi_il: -0.20931509217501773, bias: 0.5410547082884184}
      stance_knee: {phi_k_st: -0.024634195498542892, dphi_k_st: 0.07950559076535967, bias: 0.0816542343804096}
      swing_knee: {phi_k_sw: 0.06649903053500704, dphi_k_sw: 0.040300607114922664, bias: -0.16464389344498778}
      stance_ankle: {phi_b: -0.05485940176453108, phi_k_st: 0.018068480719424795, phi_a_st: 0.05484575886789355, phi_a_sw: 0.12781638602749346, dphi_t_st: -0.05383455430464437, dphi_il: -0.01020832111331806, dphi_k_st: 0.03928268737296126, dphi_a_st: -0.00679966493480543, dphi_a_sw: 0.004066222533695452, bias: -0.5675297839133837}
      swing_ankle: {phi_a_sw: 0.03991760978005934, dphi_a_sw: -0.07939911917528174, bias: 0.0551135611692903}
      hip_adduction: {phi_a_st: 0.16375215503448426, dphi_a_st: 0.025566858370684998, phi_roll: -0.03460767561477613, phi_yaw: -0.0938298245612977, phi_add: 0.08103537876424445, dphi_roll: 0.14636826773663272, dphi_yaw: 0.024244745491501442, dphi_add: -0.1118772691752425, bias: 0.2418097729861346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354589580461233, inter_leg: 1.0217783137541252, stance_knee: 1.0403179250272159, swing_knee: 0.8454907793787071, stance_ankle: 1.034436674861426, swing_ankle: 0.966839781493659, hip_adduction: 1.0234874783574255}
    pd_gains:
      upper_body: {kp: 36.854332725482, kd: 1.136673969832998}
      inter_leg: {kp: 28.058204022336174, kd: 0.20772780398908922}
      stance_knee: {kp: 39.65661187144289, kd: 1.2871389811482}
      swing_knee: {kp: 2.7703953283973766, kd: 0.08634246460408336}
      stance_ankle: {kp: 34.45681475770058, kd: 0.38421242715013754}
      swing_ankle: {kp: 6.7904480177178455, kd: 0.4542667905096537}
      hip_adduction: {kp: 15.490160098713678, kd: 1.0320538907188128}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04964626895894247, phi_a_st: -0.1903723361987052, dphi_b: -0.02145435543030478, dphi_k_st: 0.0922140748331215, dphi_k_sw: -0.035026759250837924, dphi_a_st: 0.01600327251444737, bias: -0.48579396779833756}
      inter_leg: {phi_t_st: -0.01509175344231852, phi_il: 0.03879562559703027, phi_k_st: 0.06808364317151246, phi_k_sw: -0.1969480534284978, phi_a_st: 0.07242071741268818, dphi_il: -0.2008380560632228, bias: 0.5158395433906974}
      stance_knee: {phi_k_st: -0.02190621397531399, dphi_k_st: 0.06838529849560764, bias: 0.06956417013365435}
      swing_knee: {phi_k_sw: 0.08765171598730707, dphi_k_sw: 0.03938576343967914, bias: -0.11653183457973258}
      stance_ankle: {phi_b: -0.0600279658220953, phi_k_st: 0.006031173974487391, phi_a_st: 0.045572772363518685, phi_a_sw: 0.1182027798501485, dphi_t_st: -0.05490282595916577, dphi_il: -0.017909343707900538, dphi_k_st: 0.017045644181269325, dphi_a_st: 0.012307929954209816, dphi_a_sw: -0.008789798908534083, bias: -0.5619771865117454}
      swing_ankle: {phi_a_sw: 0.04007834073610467, dphi_a_sw: -0.0747498129437075, bias: 0.06370515344024381}
      hip_adduction: {phi_a_st: 0.16805179568816858, dphi_a_st: 0.0335567401688529, phi_roll: 0.05005168173115135, phi_yaw: -0.09170671669983338, phi_add: 0.1081519270077227, dphi_roll: 0.16446592664930448, dphi_yaw: 0.03947988260924217, dphi_add: -0.11136488691295479, bias: 0.22987006458754092}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268345873910481, inter_leg: 0.9805584085477276, stance_knee: 0.9944914754802539, swing_knee: 0.8370686503243788, stance_ankle: 1.0626613185442477, swing_ankle: 0.9610904071748682, hip_adduction: 0.9756916777480596}
    pd_gains:
      upper_body: {kp: 36.866742702046515, kd: 1.1315188058974317}
      inter_leg: {kp: 28.037830770832375, kd: 0.21345731541172805}
      stance_knee: {kp: 39.639527824093726, kd: 1.3170580559596532}
      swing_knee: {kp: 2.7352120037386585, kd: 0.07434777141243233}
      stance_ankle: {kp: 34.460324590783685, kd: 0.361475153926546}
      swing_ankle: {kp: 6.763552878650134, kd: 0.45423805297076153}
      hip_adduction: {kp: 15.540798739733273, kd: 1.0383909725363742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039910989927049716, phi_a_st: -0.19951767149160285, dphi_b: -0.02984112010145095, dphi_k_st: 0.06639900171633553, dphi_k_sw: -0.04588603714383197, dphi_a_st: 0.03999453663389618, bias: -0.4692301416832705}
      inter_leg: {phi_t_st: -0.03926991816869508, phi_il: 0.01158673317737733, phi_k_st: 0.05989059091682923, phi_k_sw: -0.18858190708835348, phi_a_st: 0.08404049788220194, dphi_il: -0.17334780024969823, bias: 0.526807806071912}
      stance_knee: {phi_k_st: -0.015528277781868563, dphi_k_st: 0.0908888089746024, bias: 0.08640433232572255}
      swing_knee: {phi_k_sw: 0.08325735957900397, dphi_k_sw: 0.005410991227947141, bias: -0.12016014996287656}
      stance_ankle: {phi_b: -0.02392069618259721, phi_k_st: 0.028619704882661252, phi_a_st: 0.03170518582256286, phi_a_sw: 0.10239476672816467, dphi_t_st: -0.0765458941669543, dphi_il: -0.014480730089789147, dphi_k_st: 0.022141325715578017, dphi_a_st: -0.004609238707067462, dphi_a_sw: 0.005367361748945141, bias: -0.5427481581743269}
      swing_ankle: {phi_a_sw: 0.04355456106306276, dphi_a_sw: -0.08384939953401514, bias: 0.07660193903244474}
      hip_adduction: {phi_a_st: 0.16902781224980826, dphi_a_st: 0.012850651207249464, phi_roll: 0.019750870037294397, phi_yaw: -0.10572562042145243, phi_add: 0.08461341228041869, dphi_roll: 0.16244974237121182, dphi_yaw: 0.05790807448440461, dphi_add: -0.13221349642490793, bias: 0.2234816582018459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9492183945122336, inter_leg: 0.9722734396387985, stance_knee: 1.0406240461869811, swing_knee: 0.841405174403495, stance_ankle: 1.0232162215263412, swing_ankle: 0.9601285593244346, hip_adduction: 0.9863939709285919}
    pd_gains:
      upper_body: {kp: 36.87588020845918, kd: 1.1365514491399842}
      inter_leg: {kp: 28.0374578279119, kd: 0.21272586484673017}
      stance_knee: {kp: 39.632782810988346, kd: 1.2829962968793793}
      swing_knee: {kp: 2.7414985056126238, kd: 0.06743806210196995}
      stance_ankle: {kp: 34.477337850024576, kd: 0.3700894498518069}
      swing_ankle: {kp: 6.809573598650582, kd: 0.4499955950912803}
      hip_adduction: {kp: 15.529971321516902, kd: 1.0582016259695524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0372775081674218, phi_a_st: -0.1838577582848541, dphi_b: -0.02926625335397572, dphi_k_st: 0.0440836039746872, dphi_k_sw: -0.03330051486889007, dphi_a_st: 0.02477017585787803, bias: -0.47350745818871914}
      inter_leg: {phi_t_st: -0.03125431570363114, phi_il: 0.05050697037480858, phi_k_st: 0.050207474653481805, phi_k_sw: -0.19388031158589564, phi_a_st: 0.043744906995595176, dphi_il: -0.20053799211269402, bias: 0.533333411634398}
      stance_knee: {phi_k_st: -0.006941267219628565, dphi_k_st: 0.07693425621229186, bias: 0.08896242543615848}
      swing_knee: {phi_k_sw: 0.07233288205822956, dphi_k_sw: 0.03336275459980727, bias: -0.11314713545475419}
      stance_ankle: {phi_b: -0.033890005062178936, phi_k_st: 0.020873986726045894, phi_a_st: 0.07143380057041122, phi_a_sw: 0.09958201686726922, dphi_t_st: -0.0662719935508475, dphi_il: -0.015227782370870444, dphi_k_st: 0.040701838035669714, dphi_a_st: 0.012802660478362532, dphi_a_sw: -0.002246610819214875, bias: -0.5469864189917643}
      swing_ankle: {phi_a_sw: -0.05197545918549456, dphi_a_sw: -0.0805039401115994, bias: 0.11191259775848442}
      hip_adduction: {phi_a_st: 0.17280610494813636, dphi_a_st: 0.027014809408763586, phi_roll: -0.018252451326690598, phi_yaw: -0.10888558564062722, phi_add: 0.09151301931653022, dphi_roll: 0.15177827715130005, dphi_yaw: 0.06050273566476398, dphi_add: -0.1311700770384116, bias: 0.233690291935006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9453844348046996, inter_leg: 0.9812842599521963, stance_knee: 1.043789334620497, swing_knee: 0.8447492430751884, stance_ankle: 1.010121718547676, swing_ankle: 0.9886281347651423, hip_adduction: 1.0168961481841015}
    pd_gains:
      upper_body: {kp: 36.86132967864109, kd: 1.145724573746806}
      inter_leg: {kp: 28.049416911075074, kd: 0.20225865123446643}
      stance_knee: {kp: 39.64405539625831, kd: 1.286609240193026}
      swing_knee: {kp: 2.7540092614029463, kd: 0.07796145460331058}
      stance_ankle: {kp: 34.488959837783895, kd: 0.39115000573314457}
      swing_ankle: {kp: 6.808270079588163, kd: 0.46494730833922254}
      hip_adduction: {kp: 15.513483056703077, kd: 1.0374709062549214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060954699381455396, phi_a_st: -0.19664517862061964, dphi_b: -0.026960949973683646, dphi_k_st: 0.08940885381156957, dphi_k_sw: -0.04779831499316688, dphi_a_st: 0.014055723418782877, bias: -0.471483311894123}
      inter_leg: {phi_t_st: -0.03489449593580227, phi_il: 0.02614703512751746, phi_k_st: 0.04724684559765694, phi_k_sw: -0.21118818056834257, phi_a_st: 0.043467548251876244, dphi_il: -0.20980672756536964, bias: 0.5243592837031641}
      stance_knee: {phi_k_st: 0.004223747237921703, dphi_k_st: 0.06906496944811547, bias: 0.07113017881166542}
      swing_knee: {phi_k_sw: 0.09153133460549945, dphi_k_sw: 0.04024882827064924, bias: -0.1532280757342471}
      stance_ankle: {phi_b: -0.05275563770670789, phi_k_st: 0.010226042344105546, phi_a_st: 0.036444082915136115, phi_a_sw: 0.09431588625091919, dphi_t_st: -0.05469059521263435, dphi_il: -0.013092593282485986, dphi_k_st: 0.033061833852891714, dphi_a_st: -0.012564023322845397, dphi_a_sw: -0.013165059952620276, bias: -0.5689758917623458}
      swing_ankle: {phi_a_sw: 0.04425482150964193, dphi_a_sw: -0.10345975492177541, bias: 0.07338499597544125}
      hip_adduction: {phi_a_st: 0.17132690559463146, dphi_a_st: 0.013258906658769262, phi_roll: 0.04253639305823189, phi_yaw: -0.08916578308243554, phi_add: 0.0969551371509753, dphi_roll: 0.15051428903243372, dphi_yaw: 0.017466233213879738, dphi_add: -0.14352047548076216, bias: 0.22858451360112153}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342306042000269, inter_leg: 0.9750584417431907, stance_knee: 1.05006788618346, swing_knee: 0.841139916586572, stance_ankle: 1.0416034455602046, swing_ankle: 0.9785386292987746, hip_adduction: 0.9857679922888785}
    pd_gains:
      upper_body: {kp: 36.90056107111402, kd: 1.1282602769044832}
      inter_leg: {kp: 28.06943761044633, kd: 0.2068997569077639}
      stance_knee: {kp: 39.64432223492253, kd: 1.2954348048486948}
      swing_knee: {kp: 2.734962274668059, kd: 0.0676146989020132}
      stance_ankle: {kp: 34.45807619253699, kd: 0.34897239312018746}
      swing_ankle: {kp: 6.800189953704996, kd: 0.45367408877241083}
      hip_adduction: {kp: 15.541475864144768, kd: 1.0565587158147944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.015435356099327568, phi_a_st: -0.21441584672489772, dphi_b: -0.030845657468727035, dphi_k_st: 0.04609449926524022, dphi_k_sw: -0.022144444685736314, dphi_a_st: 0.010824872542621619, bias: -0.49138910492243876}
      inter_leg: {phi_t_st: -0.016672617198796813, phi_il: 0.04401636898551106, phi_k_st: 0.0722761834465765, phi_k_sw: -0.18173750867719535, phi_a_st: 0.04306421465648629, dphi_il: -0.18947541301196838, bias: 0.5376198735791282}
      stance_knee: {phi_k_st: -0.0025204119243369873, dphi_k_st: 0.09235234197066133, bias: 0.08190654063255814}
      swing_knee: {phi_k_sw: 0.09187692559719532, dphi_k_sw: 0.038666542933875475, bias: -0.10708017475094778}
      stance_ankle: {phi_b: -0.04666005140783324, phi_k_st: 0.01032265365499948, phi_a_st: 0.03932008423388073, phi_a_sw: 0.1261449588404462, dphi_t_st: -0.0538763268263166, dphi_il: -0.00526822343441893, dphi_k_st: -0.013025297075823805, dphi_a_st: -0.020893376209055774, dphi_a_sw: 0.019929373324857603, bias: -0.5668397376798825}
      swing_ankle: {phi_a_sw: 0.03227351841004771, dphi_a_sw: -0.10647005146096006, bias: 0.08078400322679309}
      hip_adduction: {phi_a_st: 0.1646268122962756, dphi_a_st: 0.04500550457928504, phi_roll: -0.012406513002262278, phi_yaw: -0.08383925970278044, phi_add: 0.1192065784046774, dphi_roll: 0.15912317425899689, dphi_yaw: 0.027448654730656802, dphi_add: -0.1227065403216191, bias: 0.24934068549647212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225825221866969, inter_leg: 0.9655305661611134, stance_knee: 1.056619307560226, swing_knee: 0.8414213538449055, stance_ankle: 1.0283029426329426, swing_ankle: 0.9492314742798555, hip_adduction: 0.959962765902945}
    pd_gains:
      upper_body: {kp: 36.90277313778956, kd: 1.0967353265614237}
      inter_leg: {kp: 28.052934940327045, kd: 0.20476059202702634}
      stance_knee: {kp: 39.66007289080992, kd: 1.2825496651947543}
      swing_knee: {kp: 2.7608019901583094, kd: 0.08731523919668199}
      stance_ankle: {kp: 34.45538413111809, kd: 0.36959548370596207}
      swing_ankle: {kp: 6.797344320308284, kd: 0.452259291914255}
      hip_adduction: {kp: 15.503201054373282, kd: 1.0337831710482226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04080294544301187, phi_a_st: -0.19185912672883643, dphi_b: -0.03380275235361224, dphi_k_st: 0.06084547082577439, dphi_k_sw: -0.021522111567294194, dphi_a_st: 0.020487742362945968, bias: -0.4910518881841207}
      inter_leg: {phi_t_st: -0.0372772014424395, phi_il: 0.04840919792761633, phi_k_st: 0.04808718474994992, phi_k_sw: -0.20876565306051584, phi_a_st: 0.04241257043733932, dphi_il: -0.19218314834024108, bias: 0.5366572635110363}
      stance_knee: {phi_k_st: -0.026998284998612256, dphi_k_st: 0.07168489665474594, bias: 0.10253876879374399}
      swing_knee: {phi_k_sw: 0.07712511996647041, dphi_k_sw: 0.04122052854842023, bias: -0.157878222079351}
      stance_ankle: {phi_b: -0.054884146269248445, phi_k_st: 0.008430589112159086, phi_a_st: 0.05551332486054689, phi_a_sw: 0.11723818719187411, dphi_t_st: -0.05132339168635391, dphi_il: -0.018219608602109055, dphi_k_st: 0.04518112762043759, dphi_a_st: -0.009110111285521253, dphi_a_sw: -0.013204705127153354, bias: -0.5380406493240005}
      swing_ankle: {phi_a_sw: 0.012268213280129996, dphi_a_sw: -0.08012733749980842, bias: 0.0729734948103856}
      hip_adduction: {phi_a_st: 0.17236694160668858, dphi_a_st: 0.01953935723217385, phi_roll: 0.03295283674495541, phi_yaw: -0.09941658360463992, phi_add: 0.0939365124898894, dphi_roll: 0.15263325558449714, dphi_yaw: 0.013966297599426919, dphi_add: -0.14771823511076254, bias: 0.2405383685984939}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273721616503164, inter_leg: 0.9659515585380785, stance_knee: 0.9833455212812025, swing_knee: 0.8474638246315083, stance_ankle: 1.0426281055778663, swing_ankle: 0.9865140927159807, hip_adduction: 1.024980210398673}
    pd_gains:
      upper_body: {kp: 36.84870783298042, kd: 1.1087536151490964}
      inter_leg: {kp: 28.06402225892608, kd: 0.21127305723134204}
      stance_knee: {kp: 39.65956371065079, kd: 1.3195234099747697}
      swing_knee: {kp: 2.7202457458173384, kd: 0.06990579109193137}
      stance_ankle: {kp: 34.478166894490414, kd: 0.38534934387393843}
      swing_ankle: {kp: 6.815100714988528, kd: 0.4717187115364616}
      hip_adduction: {kp: 15.535091280343758, kd: 1.0400660059648117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03769957826990691, phi_a_st: -0.1915956338398395, dphi_b: -0.03185831980109983, dphi_k_st: 0.09914212747614759, dphi_k_sw: -0.05495154879501744, dphi_a_st: 0.0011860824874978543, bias: -0.4748630228837754}
      inter_leg: {phi_t_st: -0.03159961805460841, phi_il: -0.02552221778532439, phi_k_st: 0.06492993494159582, phi_k_sw: -0.21066094241375843, phi_a_st: 0.07734725315350481, dphi_il: -0.18799962734033687, bias: 0.5256376283943566}
      stance_knee: {phi_k_st: -0.015301546637279045, dphi_k_st: 0.0584454069317049, bias: 0.09117975283674606}
      swing_knee: {phi_k_sw: 0.089669111634249, dphi_k_sw: 0.041200816697401686, bias: -0.14809938101699066}
      stance_ankle: {phi_b: -0.020814055874873477, phi_k_st: 0.03321601811605956, phi_a_st: 0.06669468400130105, phi_a_sw: 0.09466280299900454, dphi_t_st: -0.05724929258848477, dphi_il: -0.008423145949505231, dphi_k_st: 0.03782623256124841, dphi_a_st: -0.002526621243639276, dphi_a_sw: -0.004931481300714219, bias: -0.5313638100784913}
      swing_ankle: {phi_a_sw: 0.057253605544083416, dphi_a_sw: -0.0799858465551041, bias: 0.09901983634474862}
      hip_adduction: {phi_a_st: 0.17516892814420087, dphi_a_st: 0.026749525702439346, phi_roll: -0.014950833779676402, phi_yaw: -0.10214257898090728, phi_add: 0.10372571873348464, dphi_roll: 0.11810531301344433, dphi_yaw: 0.026254088638320527, dphi_add: -0.12048968130585903, bias: 0.24011361030020248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9242844342271869, inter_leg: 1.0111887331822211, stance_knee: 1.065369154323508, swing_knee: 0.8561549039300149, stance_ankle: 1.0449858811771335, swing_ankle: 0.9602825566934141, hip_adduction: 0.9776399313148677}
    pd_gains:
      upper_body: {kp: 36.86536062969202, kd: 1.1333131657361568}
      inter_leg: {kp: 28.053506353157605, kd: 0.2106697206097578}
      stance_knee: {kp: 39.6479103148929, kd: 1.2899382972622377}
      swing_knee: {kp: 2.7362812514388466, kd: 0.08486151019997976}
      stance_ankle: {kp: 34.45069142660631, kd: 0.316647035773917}
      swing_ankle: {kp: 6.803116357731197, kd: 0.4554285124568516}
      hip_adduction: {kp: 15.515103498559562, kd: 1.034391215618818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04440640529049346, phi_a_st: -0.18014129074218793, dphi_b: -0.02943350856462771, dphi_k_st: 0.04425175698907913, dphi_k_sw: -0.05297349893066796, dphi_a_st: 0.0200064869845161, bias: -0.46201972201743574}
      inter_leg: {phi_t_st: -0.024001632135148752, phi_il: -0.005478437226211395, phi_k_st: 0.06280869470214256, phi_k_sw: -0.1910048926242826, phi_a_st: 0.06154212538662724, dphi_il: -0.1981718405691466, bias: 0.5212502611674897}
      stance_knee: {phi_k_st: -0.013577638266438688, dphi_k_st: 0.08074109960995404, bias: 0.07784287185729451}
      swing_knee: {phi_k_sw: 0.06434948519616994, dphi_k_sw: 0.033361479789773184, bias: -0.11382693468754163}
      stance_ankle: {phi_b: -0.06602902356720514, phi_k_st: 0.018179147586647876, phi_a_st: 0.04773927393604046, phi_a_sw: 0.10582084139891679, dphi_t_st: -0.07947329920834695, dphi_il: -0.027978975716918427, dphi_k_st: 0.02463774484503563, dphi_a_st: -0.033839547866588826, dphi_a_sw: 0.013195197027331629, bias: -0.5385011046745917}
      swing_ankle: {phi_a_sw: 0.03996715332869952, dphi_a_sw: -0.09199874844630777, bias: 0.060701917762430294}
      hip_adduction: {phi_a_st: 0.14721730720912704, dphi_a_st: 0.002523305769160853, phi_roll: -0.004809642905816746, phi_yaw: -0.11356467496491046, phi_add: 0.09738484990440115, dphi_roll: 0.12074494046960785, dphi_yaw: 0.022626628608371602, dphi_add: -0.12405006685724301, bias: 0.24840728695424444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928344016336937, inter_leg: 0.9730432668450661, stance_knee: 0.992866810491991, swing_knee: 0.8576686182409046, stance_ankle: 1.0437845696303183, swing_ankle: 0.9488441237644049, hip_adduction: 0.9664491899866982}
    pd_gains:
      upper_body: {kp: 36.89324741663808, kd: 1.1268508128881087}
      inter_leg: {kp: 28.097012480488186, kd: 0.1900310238317312}
      stance_knee: {kp: 39.66923950697867, kd: 1.286921006941434}
      swing_knee: {kp: 2.7418164377679792, kd: 0.08255561344368348}
      stance_ankle: {kp: 34.47931625278132, kd: 0.3810982253513099}
      swing_ankle: {kp: 6.793444771558168, kd: 0.43788197278512436}
      hip_adduction: {kp: 15.54644260458989, kd: 1.0427216917767894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036356762012903755, phi_a_st: -0.20750004686727547, dphi_b: -0.037865766860031506, dphi_k_st: 0.05136746306982797, dphi_k_sw: -0.042437407790785975, dphi_a_st: 0.013099320494684829, bias: -0.46973605461431217}
      inter_leg: {phi_t_st: -0.03886715193028083, phi_il: -0.026552207091661104, phi_k_st: 0.06085288170256832, phi_k_sw: -0.18921369253450573, phi_a_st: 0.04878260947366343, dphi_il: -0.16879290090767865, bias: 0.522415269505339}
      stance_knee: {phi_k_st: -0.01898416904339992, dphi_k_st: 0.08818385405875631, bias: 0.09105625828736327}
      swing_knee: {phi_k_sw: 0.06304638951169954, dphi_k_sw: 0.03551927699858474, bias: -0.11383692921776273}
      stance_ankle: {phi_b: -0.023854665519325708, phi_k_st: 0.013618376480976175, phi_a_st: 0.061919550100063475, phi_a_sw: 0.09716232279755778, dphi_t_st: -0.07500521659670144, dphi_il: -0.005814792888263227, dphi_k_st: 0.019741830179257198, dphi_a_st: -0.003794675053356931, dphi_a_sw: 0.007086023741624054, bias: -0.534339579362864}
      swing_ankle: {phi_a_sw: -0.07005741771382304, dphi_a_sw: -0.0852517353636271, bias: 0.08485876075007738}
      hip_adduction: {phi_a_st: 0.17068592611382946, dphi_a_st: 0.03391776046524612, phi_roll: 0.006116282134570129, phi_yaw: -0.10679346677365581, phi_add: 0.09865728234692026, dphi_roll: 0.1499766450035438, dphi_yaw: 0.020503928525750562, dphi_add: -0.11687786628682077, bias: 0.2276807758726557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928595645602517, inter_leg: 0.9716613586904645, stance_knee: 0.9837083380203685, swing_knee: 0.8537840140675623, stance_ankle: 1.0270888964644282, swing_ankle: 0.9532370754838536, hip_adduction: 0.9495054989506716}
    pd_gains:
      upper_body: {kp: 36.904616478168435, kd: 1.1241913492402527}
      inter_leg: {kp: 28.096119704447663, kd: 0.1977365937267374}
      stance_knee: {kp: 39.665953137339876, kd: 1.286902292925544}
      swing_knee: {kp: 2.734715800351227, kd: 0.06847181560174617}
      stance_ankle: {kp: 34.45803607998402, kd: 0.3652900065930159}
      swing_ankle: {kp: 6.785624112273168, kd: 0.4559799948432259}
      hip_adduction: {kp: 15.534052308139051, kd: 1.0579796262654608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030706609748586418, phi_a_st: -0.19723327025413043, dphi_b: -0.020838778904710142, dphi_k_st: 0.055083713819500266, dphi_k_sw: -0.03316207638185974, dphi_a_st: 0.00926209645048396, bias: -0.4688760834173989}
      inter_leg: {phi_t_st: -0.04457280358950957, phi_il: -0.01949191665537726, phi_k_st: 0.06733386265891719, phi_k_sw: -0.18473913560387445, phi_a_st: 0.05467721825336518, dphi_il: -0.197157985733643, bias: 0.517884367721887}
      stance_knee: {phi_k_st: 0.009504459730767056, dphi_k_st: 0.0840408216997843, bias: 0.08734021877869036}
      swing_knee: {phi_k_sw: 0.07630632574494184, dphi_k_sw: 0.02980308683409049, bias: -0.1232527377649075}
      stance_ankle: {phi_b: -0.027201136300469917, phi_k_st: 0.023741324344277608, phi_a_st: 0.07347710805333582, phi_a_sw: 0.10215172725654675, dphi_t_st: -0.07227743593643005, dphi_il: -0.006121902109704549, dphi_k_st: 0.019411133976772847, dphi_a_st: 0.004700020410931206, dphi_a_sw: 0.003100852818131991, bias: -0.5717762449029554}
      swing_ankle: {phi_a_sw: 0.047135439685092644, dphi_a_sw: -0.0865334972251004, bias: 0.09652246057525311}
      hip_adduction: {phi_a_st: 0.16715660492002818, dphi_a_st: 0.03393103528283823, phi_roll: 0.0012914624613100862, phi_yaw: -0.09786980282312124, phi_add: 0.10782969362251298, dphi_roll: 0.15317551545803562, dphi_yaw: 0.018346188885490975, dphi_add: -0.12183627158203252, bias: 0.22557075622043138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9104260087867773, inter_leg: 0.989524107379081, stance_knee: 1.0600667284713228, swing_knee: 0.8280419256757132, stance_ankle: 1.0470167477553107, swing_ankle: 0.967250424993644, hip_adduction: 0.9581180300916028}
    pd_gains:
      upper_body: {kp: 36.89845938169729, kd: 1.1237108462709617}
      inter_leg: {kp: 28.04377919439735, kd: 0.21008762001350606}
      stance_knee: {kp: 39.635118487655305, kd: 1.3142817005348753}
      swing_knee: {kp: 2.7350279491724487, kd: 0.0941955987412254}
      stance_ankle: {kp: 34.46277260194879, kd: 0.3256698322588526}
      swing_ankle: {kp: 6.801469569058981, kd: 0.4619590246544378}
      hip_adduction: {kp: 15.542350937420837, kd: 1.0544512266202244}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044351472055788946, phi_a_st: -0.18690294445980266, dphi_b: -0.00826442530984408, dphi_k_st: 0.0559766561823038, dphi_k_sw: -0.05398667599846345, dphi_a_st: -0.0045997077978191265, bias: -0.4649590057649525}
      inter_leg: {phi_t_st: -0.036736274407956335, phi_il: -0.015698877612081514, phi_k_st: 0.0633277880158401, phi_k_sw: -0.19355605249495764, phi_a_st: 0.05848008372849302, dphi_il: -0.17949185181902078, bias: 0.533648950876538}
      stance_knee: {phi_k_st: -0.017049230650150342, dphi_k_st: 0.08489512670975312, bias: 0.09796389764011657}
      swing_knee: {phi_k_sw: 0.07204794995625328, dphi_k_sw: 0.0018350809387878732, bias: -0.11940514306312908}
      stance_ankle: {phi_b: -0.03809209633530146, phi_k_st: -0.0009655877066648937, phi_a_st: 0.037295052707836965, phi_a_sw: 0.09807717461160682, dphi_t_st: -0.08265983844024774, dphi_il: -0.023890215070225367, dphi_k_st: 0.021018752305266467, dphi_a_st: 0.000929082480384034, dphi_a_sw: 0.013227007679481574, bias: -0.5395762125355861}
      swing_ankle: {phi_a_sw: 0.03755044086660157, dphi_a_sw: -0.08521747130706313, bias: 0.07543432919335968}
      hip_adduction: {phi_a_st: 0.14651437661704855, dphi_a_st: -0.0010337233000927298, phi_roll: 0.02158905665675022, phi_yaw: -0.09461094901571353, phi_add: 0.08916922046473441, dphi_roll: 0.1290645818225999, dphi_yaw: 0.023196074457107314, dphi_add: -0.11963521387326251, bias: 0.25557677179445715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9289140512672561, inter_leg: 0.9627672751772495, stance_knee: 0.9886911657270415, swing_knee: 0.8478041430521869, stance_ankle: 1.036357799415864, swing_ankle: 0.9724574283059396, hip_adduction: 0.9726044965405994}
    pd_gains:
      upper_body: {kp: 36.85846569854791, kd: 1.1258635040425147}
      inter_leg: {kp: 28.0557573886833, kd: 0.20762843311612558}
      stance_knee: {kp: 39.6556566544203, kd: 1.3152399264398342}
      swing_knee: {kp: 2.7353862119195376, kd: 0.08737257401408656}
      stance_ankle: {kp: 34.45312124005806, kd: 0.38190043144870806}
      swing_ankle: {kp: 6.812432835489467, kd: 0.47468651948985263}
      hip_adduction: {kp: 15.51529160576678, kd: 1.0383704725681628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04186789194346219, phi_a_st: -0.19039981851172777, dphi_b: -0.007940698194855822, dphi_k_st: 0.0521590339622006, dphi_k_sw: -0.05146527109109009, dphi_a_st: -0.004015619349375134, bias: -0.46262652755030736}
      inter_leg: {phi_t_st: -0.046400070052988816, phi_il: -0.002853407457289964, phi_k_st: 0.07367509791475384, phi_k_sw: -0.17952756331736244, phi_a_st: 0.06348920546960875, dphi_il: -0.20202791709182605, bias: 0.5280459392590394}
      stance_knee: {phi_k_st: -0.011424567194714403, dphi_k_st: 0.07358754910586308, bias: 0.07623332654458473}
      swing_knee: {phi_k_sw: 0.0727694004702327, dphi_k_sw: 0.001577021819428374, bias: -0.13292622190262932}
      stance_ankle: {phi_b: -0.028624713381312915, phi_k_st: 0.036924817336630444, phi_a_st: 0.028287444819894286, phi_a_sw: 0.11099545941306775, dphi_t_st: -0.06495973930831866, dphi_il: -0.010672017636984988, dphi_k_st: 0.03495662758468677, dphi_a_st: -0.008750866684436089, dphi_a_sw: -0.014936608997840398, bias: -0.5530860624913332}
      swing_ankle: {phi_a_sw: 0.03870853833171903, dphi_a_sw: -0.08041060825757292, bias: 0.10214152135152332}
      hip_adduction: {phi_a_st: 0.1636889960173672, dphi_a_st: 0.04915985325763259, phi_roll: -0.005911909520158344, phi_yaw: -0.09781158010652655, phi_add: 0.1065534339880119, dphi_roll: 0.12338579778757168, dphi_yaw: 0.007033126531559715, dphi_add: -0.1341477068655046, bias: 0.2221304940336584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.945994226779217, inter_leg: 1.016415333643373, stance_knee: 1.0574465437493077, swing_knee: 0.8552745315831377, stance_ankle: 1.0322399967175082, swing_ankle: 0.9610613776713712, hip_adduction: 1.0040626388969358}
    pd_gains:
      upper_body: {kp: 36.947779384973046, kd: 1.0983552445187386}
      inter_leg: {kp: 28.042698330642573, kd: 0.17983192311081708}
      stance_knee: {kp: 39.668979324953874, kd: 1.2704815092621304}
      swing_knee: {kp: 2.7549457507134756, kd: 0.0740468917493698}
      stance_ankle: {kp: 34.459962331644086, kd: 0.36185892310033807}
      swing_ankle: {kp: 6.812516361047542, kd: 0.46427181280663943}
      hip_adduction: {kp: 15.508767218255038, kd: 1.023880075292415}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034035283451961974, phi_a_st: -0.17916780312418062, dphi_b: -0.05689615461565671, dphi_k_st: 0.0672767350757854, dphi_k_sw: -0.0317142707742693, dphi_a_st: 0.013244306722792478, bias: -0.4376583612781337}
      inter_leg: {phi_t_st: -0.0190125197575308, phi_il: -0.013305103646183923, phi_k_st: 0.026811251213549374, phi_k_sw: -0.20595148874726593, phi_a_st: 0.046119564017153045, dphi_il: -0.20756377020075825, bias: 0.542107670038332}
      stance_knee: {phi_k_st: -0.031147184476240798, dphi_k_st: 0.1020843629990074, bias: 0.08934883332598122}
      swing_knee: {phi_k_sw: 0.07041259332589436, dphi_k_sw: 0.04358120354016198, bias: -0.11691836757533687}
      stance_ankle: {phi_b: -0.08673376313140059, phi_k_st: 0.021608837825564903, phi_a_st: 0.0561666170154858, phi_a_sw: 0.12011542746504825, dphi_t_st: -0.05838657898027981, dphi_il: -0.010681728860488007, dphi_k_st: 0.043114640253915315, dphi_a_st: 0.013184821407013998, dphi_a_sw: 0.022605422440677092, bias: -0.5724304466573281}
      swing_ankle: {phi_a_sw: -0.0710373178601278, dphi_a_sw: -0.08244752737737432, bias: 0.05108305514729871}
      hip_adduction: {phi_a_st: 0.2084168551712067, dphi_a_st: 0.04936831748059857, phi_roll: -0.04555406632261207, phi_yaw: -0.09621282140482089, phi_add: 0.07442497810264077, dphi_roll: 0.15001779280392713, dphi_yaw: 0.02094764701699103, dphi_add: -0.1185006639004653, bias: 0.2531967016250225}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410335077995726, inter_leg: 0.9753234708209058, stance_knee: 1.0606434205670343, swing_knee: 0.8538809126929405, stance_ankle: 1.026876028917503, swing_ankle: 0.9638072325873405, hip_adduction: 1.024843429693471}
    pd_gains:
      upper_body: {kp: 36.855962695627724, kd: 1.094502902547505}
      inter_leg: {kp: 28.059915175890648, kd: 0.20074093419769237}
      stance_knee: {kp: 39.636717534983816, kd: 1.3281766221751494}
      swing_knee: {kp: 2.728056246558196, kd: 0.07584510682043599}
      stance_ankle: {kp: 34.46405077651159, kd: 0.35949058342473017}
      swing_ankle: {kp: 6.7680179139292465, kd: 0.453766606497487}
      hip_adduction: {kp: 15.540711362030184, kd: 1.0337938422087463}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.028347492184008664, phi_a_st: -0.20906742493297398, dphi_b: -0.030699317640527173, dphi_k_st: 0.0968109132412752, dphi_k_sw: -0.04187364309930179, dphi_a_st: -0.0037923744315306014, bias: -0.48233353766641357}
      inter_leg: {phi_t_st: -0.02098297710215479, phi_il: -0.0022533119043444834, phi_k_st: 0.05007918601719087, phi_k_sw: -0.18412500329742723, phi_a_st: 0.0633424651507711, dphi_il: -0.19863078774867746, bias: 0.523841223660663}
      stance_knee: {phi_k_st: 0.0015765958524614487, dphi_k_st: 0.06339270173719054, bias: 0.08970924792324621}
      swing_knee: {phi_k_sw: 0.06864171084431306, dphi_k_sw: 0.0516506914823145, bias: -0.11184252836319879}
      stance_ankle: {phi_b: -0.044647454136531324, phi_k_st: 0.04405340014217603, phi_a_st: 0.05754051535094833, phi_a_sw: 0.08208409155454356, dphi_t_st: -0.03754260680233283, dphi_il: -0.012762494268320278, dphi_k_st: 0.0261695606813974, dphi_a_st: -0.000536498878962231, dphi_a_sw: -0.010183881499433205, bias: -0.540777216133307}
      swing_ankle: {phi_a_sw: -0.07201757597942533, dphi_a_sw: -0.10769005525530981, bias: 0.07570312384832008}
      hip_adduction: {phi_a_st: 0.14310248990368424, dphi_a_st: 0.03416918861263145, phi_roll: 0.046583918695435635, phi_yaw: -0.10633534030408369, phi_add: 0.1011796001338444, dphi_roll: 0.131515948568955, dphi_yaw: 0.017781184215268815, dphi_add: -0.1234385028846398, bias: 0.23031289874201877}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9416401704833294, inter_leg: 1.021252190869196, stance_knee: 1.0648814755368414, swing_knee: 0.8263073709060416, stance_ankle: 1.024727467941671, swing_ankle: 0.9398673603161195, hip_adduction: 0.9568871065542883}
    pd_gains:
      upper_body: {kp: 36.85509395702238, kd: 1.1225310607502819}
      inter_leg: {kp: 28.05634452685144, kd: 0.19325980097609935}
      stance_knee: {kp: 39.64411848514461, kd: 1.267928792228913}
      swing_knee: {kp: 2.739071753780659, kd: 0.09223961191633154}
      stance_ankle: {kp: 34.44948228321461, kd: 0.3525044352476417}
      swing_ankle: {kp: 6.799813778992015, kd: 0.44301080560925127}
      hip_adduction: {kp: 15.527530250427946, kd: 1.0105323351940152}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038322601561804656, phi_a_st: -0.1974003296882355, dphi_b: -0.01609235891316105, dphi_k_st: 0.054865331132824074, dphi_k_sw: -0.06215773865501937, dphi_a_st: 7.115337308841261e-05, bias: -0.4743354659046234}
      inter_leg: {phi_t_st: -0.02750079717262275, phi_il: 0.02557237612979588, phi_k_st: 0.06280592449638246, phi_k_sw: -0.15635142124205276, phi_a_st: 0.06195299737389871, dphi_il: -0.21639895070537524, bias: 0.5429530381754554}
      stance_knee: {phi_k_st: -0.017577711228174767, dphi_k_st: 0.09198759234029145, bias: 0.08031542999842714}
      swing_knee: {phi_k_sw: 0.06439986684265395, dphi_k_sw: 0.03686289490139071, bias: -0.12020226926270768}
      stance_ankle: {phi_b: -0.055510127163514104, phi_k_st: -0.0029780308171749844, phi_a_st: 0.04108929258809107, phi_a_sw: 0.1165893514204468, dphi_t_st: -0.04516211415055549, dphi_il: -0.0014271944395776674, dphi_k_st: 0.015011134078595029, dphi_a_st: -0.0093578074436725, dphi_a_sw: 0.00268314230749992, bias: -0.5998075675189379}
      swing_ankle: {phi_a_sw: 0.04406616650204845, dphi_a_sw: -0.07098900100055211, bias: 0.09741395069478662}
      hip_adduction: {phi_a_st: 0.1446875078142765, dphi_a_st: -0.0018547237120049357, phi_roll: -0.01236866073811261, phi_yaw: -0.09897595334474148, phi_add: 0.07886640865745083, dphi_roll: 0.17117162736392438, dphi_yaw: 0.041417366274833056, dphi_add: -0.0850058043352628, bias: 0.2676739467764077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9259899103942719, inter_leg: 0.9738417095569105, stance_knee: 1.0525434926584356, swing_knee: 0.8408172717749685, stance_ankle: 1.0256726307785613, swing_ankle: 0.9586942308043097, hip_adduction: 0.9761191469024068}
    pd_gains:
      upper_body: {kp: 36.84971817733746, kd: 1.1412496967633838}
      inter_leg: {kp: 28.05219105919924, kd: 0.2088085152198977}
      stance_knee: {kp: 39.63244000897503, kd: 1.2813221360727702}
      swing_knee: {kp: 2.766450875521418, kd: 0.08849521684567774}
      stance_ankle: {kp: 34.44352337077804, kd: 0.3759663969931299}
      swing_ankle: {kp: 6.796007691942082, kd: 0.4492549164138877}
      hip_adduction: {kp: 15.517041519476923, kd: 1.0344870945288929}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05217139921722147, phi_a_st: -0.2215336147240798, dphi_b: -0.016928399003588453, dphi_k_st: 0.09850177366058151, dphi_k_sw: -0.014665638427993666, dphi_a_st: 0.019261399828942108, bias: -0.4675265470726266}
      inter_leg: {phi_t_st: -0.036596342167530695, phi_il: 0.03143144451672739, phi_k_st: 0.05485628284938877, phi_k_sw: -0.1907051635440491, phi_a_st: 0.03794600184786739, dphi_il: -0.19199637918856433, bias: 0.5298207607341081}
      stance_knee: {phi_k_st: 0.0015178537789733244, dphi_k_st: 0.08135014432053535, bias: 0.07741953793947741}
      swing_knee: {phi_k_sw: 0.08471692139368533, dphi_k_sw: 0.04066086480412652, bias: -0.16196821077354867}
      stance_ankle: {phi_b: -0.060974767666741876, phi_k_st: 0.02136882083181828, phi_a_st: 0.07326380757492326, phi_a_sw: 0.11931340083001601, dphi_t_st: -0.07851616187284505, dphi_il: -0.01211591557092712, dphi_k_st: 0.0368612201273174, dphi_a_st: 0.01118756474134045, dphi_a_sw: -0.0029060723481732975, bias: -0.5788995464408955}
      swing_ankle: {phi_a_sw: 0.050983372029803166, dphi_a_sw: -0.07774726069431265, bias: 0.09918236415672031}
      hip_adduction: {phi_a_st: 0.20290014340052304, dphi_a_st: 0.03155371299395417, phi_roll: 0.04775472649684604, phi_yaw: -0.11100816726222332, phi_add: 0.10894720892268381, dphi_roll: 0.1534466312787999, dphi_yaw: 0.061989217585669255, dphi_add: -0.13143778699478223, bias: 0.2362888043664343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493602626608878, inter_leg: 0.9725531317777805, stance_knee: 1.0514561801872062, swing_knee: 0.8627928108278834, stance_ankle: 1.029496198018877, swing_ankle: 0.9612777372843793, hip_adduction: 0.9796852549494308}
    pd_gains:
      upper_body: {kp: 36.88379233280725, kd: 1.0995392459186812}
      inter_leg: {kp: 28.04355916565365, kd: 0.17768464742340453}
      stance_knee: {kp: 39.655566833094994, kd: 1.272743345520879}
      swing_knee: {kp: 2.7375229225836213, kd: 0.09143295186052709}
      stance_ankle: {kp: 34.476089793250075, kd: 0.3523849862646771}
      swing_ankle: {kp: 6.809891180343676, kd: 0.45468080748131656}
      hip_adduction: {kp: 15.546251718522637, kd: 1.0291027357555067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.029476187957965624, phi_a_st: -0.1868566840157541, dphi_b: -0.01771589643565555, dphi_k_st: 0.07271070376349105, dphi_k_sw: -0.027937901786763697, dphi_a_st: 0.010353143311419207, bias: -0.46143960644283516}
      inter_leg: {phi_t_st: -0.020930835620726125, phi_il: -0.020086425055568582, phi_k_st: 0.06979512214874838, phi_k_sw: -0.20705193814510997, phi_a_st: 0.06797108426728979, dphi_il: -0.17082806993330554, bias: 0.53966551158065}
      stance_knee: {phi_k_st: -0.02387697072731574, dphi_k_st: 0.10217699366655733, bias: 0.061159255170443655}
      swing_knee: {phi_k_sw: 0.07641253753580932, dphi_k_sw: 0.037024716209403286, bias: -0.12270745233748767}
      stance_ankle: {phi_b: -0.08780892978708628, phi_k_st: 0.0252317130717007, phi_a_st: 0.05449613807837954, phi_a_sw: 0.13118853133761288, dphi_t_st: -0.05758592883109648, dphi_il: -0.03475511445756212, dphi_k_st: 0.028346242490082125, dphi_a_st: -0.019860183264373065, dphi_a_sw: 0.006173805948794159, bias: -0.5686408411610927}
      swing_ankle: {phi_a_sw: -0.07748900187196096, dphi_a_sw: -0.08708805131145224, bias: 0.05221405288343837}
      hip_adduction: {phi_a_st: 0.20544720910763742, dphi_a_st: 0.05049713717604934, phi_roll: -0.04478562695274585, phi_yaw: -0.07642256040801869, phi_add: 0.08329439808089585, dphi_roll: 0.1418781745513494, dphi_yaw: 0.025986467780644357, dphi_add: -0.10772023508627997, bias: 0.23079517373903766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456923479030054, inter_leg: 0.9747875240037066, stance_knee: 1.0472180001919056, swing_knee: 0.8129382334739653, stance_ankle: 1.039388811839598, swing_ankle: 0.9758322088988399, hip_adduction: 1.0012233436433384}
    pd_gains:
      upper_body: {kp: 36.90417643203842, kd: 1.1318789471100361}
      inter_leg: {kp: 28.054513647058176, kd: 0.21551323504938324}
      stance_knee: {kp: 39.627473305482496, kd: 1.3019770556607928}
      swing_knee: {kp: 2.738918650793175, kd: 0.07005730050401562}
      stance_ankle: {kp: 34.45672126751399, kd: 0.3650981898117307}
      swing_ankle: {kp: 6.814902406068387, kd: 0.4487143920619205}
      hip_adduction: {kp: 15.54118711008938, kd: 1.0549336666793123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02168364831431457, phi_a_st: -0.22049644364648982, dphi_b: -0.03318195869606955, dphi_k_st: 0.04267428609116496, dphi_k_sw: -0.012240591121949997, dphi_a_st: -0.00273452436812405, bias: -0.49445715606240687}
      inter_leg: {phi_t_st: -0.04927092038036806, phi_il: 0.020064627270783793, phi_k_st: 0.06884204284154437, phi_k_sw: -0.19307128127346257, phi_a_st: 0.05773023263764882, dphi_il: -0.18141458861135848, bias: 0.5288718791859883}
      stance_knee: {phi_k_st: -0.009519042850441105, dphi_k_st: 0.09040333751301474, bias: 0.09358194050719061}
      swing_knee: {phi_k_sw: 0.09076444845999251, dphi_k_sw: 0.03399161108556588, bias: -0.10401723948673966}
      stance_ankle: {phi_b: -0.042511119911393606, phi_k_st: 0.02236332106180894, phi_a_st: 0.04185726653004716, phi_a_sw: 0.11876274369980268, dphi_t_st: -0.04494661815345587, dphi_il: 0.0053073354684272794, dphi_k_st: -0.0004237093550463391, dphi_a_st: -0.006675733770941841, dphi_a_sw: 0.02824937994763176, bias: -0.5596242415579811}
      swing_ankle: {phi_a_sw: 0.04940477016374126, dphi_a_sw: -0.08035716521478468, bias: 0.08332668345637413}
      hip_adduction: {phi_a_st: 0.15696227883371716, dphi_a_st: 0.04513744502508026, phi_roll: 0.0008790002100401333, phi_yaw: -0.09870081847682963, phi_add: 0.11776317588757534, dphi_roll: 0.15000992626565363, dphi_yaw: 0.017144612623796993, dphi_add: -0.12942844137715076, bias: 0.257654494459552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9183609565306705, inter_leg: 0.9649217312092182, stance_knee: 1.062170533676779, swing_knee: 0.8245741255992862, stance_ankle: 1.053780991543228, swing_ankle: 0.9475117896930897, hip_adduction: 0.9641002210033568}
    pd_gains:
      upper_body: {kp: 36.86686586211679, kd: 1.1354993036882868}
      inter_leg: {kp: 28.071275804394656, kd: 0.20258174792612518}
      stance_knee: {kp: 39.644538902764936, kd: 1.267644553346916}
      swing_knee: {kp: 2.731776023047192, kd: 0.0819622546014129}
      stance_ankle: {kp: 34.44777721611303, kd: 0.37296245023733454}
      swing_ankle: {kp: 6.801774998330583, kd: 0.4541860085523958}
      hip_adduction: {kp: 15.541728722272197, kd: 1.0344171178152175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03878904176464114, phi_a_st: -0.18640005757312791, dphi_b: -0.01799708336993679, dphi_k_st: 0.06812635446887862, dphi_k_sw: -0.0389925121215715, dphi_a_st: -0.0066905612751547, bias: -0.4574634942551815}
      inter_leg: {phi_t_st: -0.038624002216281025, phi_il: -0.0154499926098609, phi_k_st: 0.05698015355480391, phi_k_sw: -0.2108812002153559, phi_a_st: 0.05765638176038888, dphi_il: -0.19849605919296562, bias: 0.5396614490689091}
      stance_knee: {phi_k_st: -0.016329241530656857, dphi_k_st: 0.08569404181074076, bias: 0.077665116549298}
      swing_knee: {phi_k_sw: 0.079363810783684, dphi_k_sw: -0.004162687072950905, bias: -0.1263006812973516}
      stance_ankle: {phi_b: -0.03963210810210137, phi_k_st: 0.0340206033936973, phi_a_st: 0.04233061411172262, phi_a_sw: 0.10630565806320359, dphi_t_st: -0.08200741287490895, dphi_il: -0.02665885283046083, dphi_k_st: 0.021014046068618113, dphi_a_st: -0.031211402268960225, dphi_a_sw: 0.006332585967339067, bias: -0.5755311263345169}
      swing_ankle: {phi_a_sw: 0.043238797234505875, dphi_a_sw: -0.09725226722979931, bias: 0.06492575011875987}
      hip_adduction: {phi_a_st: 0.1566346039013422, dphi_a_st: 0.029500693288421233, phi_roll: 0.03350266877498601, phi_yaw: -0.09542163428723534, phi_add: 0.10353139313680113, dphi_roll: 0.12332858962674922, dphi_yaw: 0.021345867391480693, dphi_add: -0.09304984599418467, bias: 0.22876408655376118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457101787412755, inter_leg: 0.9715855693240472, stance_knee: 1.0560934036801701, swing_knee: 0.8440013587063114, stance_ankle: 1.0205402569913486, swing_ankle: 0.976561357654104, hip_adduction: 1.034420996454884}
    pd_gains:
      upper_body: {kp: 36.85820302864266, kd: 1.1386219198841097}
      inter_leg: {kp: 28.0641769779724, kd: 0.2028137861175683}
      stance_knee: {kp: 39.63699650401048, kd: 1.2777640973472733}
      swing_knee: {kp: 2.761929647278472, kd: 0.08107786797322473}
      stance_ankle: {kp: 34.45696273136337, kd: 0.36787877138099256}
      swing_ankle: {kp: 6.810736491338015, kd: 0.4565896761277645}
      hip_adduction: {kp: 15.527406117590285, kd: 1.0477181218706677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062195236202533935, phi_a_st: -0.18345476944030345, dphi_b: -0.010267078605585126, dphi_k_st: 0.09914938527279836, dphi_k_sw: -0.03219855552576202, dphi_a_st: 0.017085363897221297, bias: -0.4694461157591025}
      inter_leg: {phi_t_st: -0.02877802622156197, phi_il: 0.03251665264992041, phi_k_st: 0.04376544254420273, phi_k_sw: -0.20446627575089873, phi_a_st: 0.050698560427077904, dphi_il: -0.19135673288599694, bias: 0.5251486560273453}
      stance_knee: {phi_k_st: 0.003361594007678093, dphi_k_st: 0.07255425591146851, bias: 0.06632666087607132}
      swing_knee: {phi_k_sw: 0.08599311678460451, dphi_k_sw: 0.04535245926634059, bias: -0.15370040634021942}
      stance_ankle: {phi_b: -0.0605610376237842, phi_k_st: 0.007206808998163445, phi_a_st: 0.04229401487830042, phi_a_sw: 0.11859556307431195, dphi_t_st: -0.05405015796235509, dphi_il: -0.022738868598762917, dphi_k_st: 0.0368277874069638, dphi_a_st: -0.00194567841421196, dphi_a_sw: -0.012249315123646664, bias: -0.5663491444826027}
      swing_ankle: {phi_a_sw: 0.05292698832171575, dphi_a_sw: -0.09766786940710509, bias: 0.06961219920936197}
      hip_adduction: {phi_a_st: 0.17164683515245346, dphi_a_st: 0.021791187552798262, phi_roll: 0.040701964274502185, phi_yaw: -0.09552489692707587, phi_add: 0.1026532269305309, dphi_roll: 0.16210902339545696, dphi_yaw: 0.025304403655896687, dphi_add: -0.1409805560446773, bias: 0.23494572549231557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9466767152226052, inter_leg: 1.0071787547338011, stance_knee: 1.0383945280328308, swing_knee: 0.836962625249073, stance_ankle: 1.0291292844295745, swing_ankle: 0.9555395618478889, hip_adduction: 0.9966500519508809}
    pd_gains:
      upper_body: {kp: 36.884315582509956, kd: 1.1378089637606053}
      inter_leg: {kp: 28.04066836431933, kd: 0.2079928988454798}
      stance_knee: {kp: 39.674928008335606, kd: 1.2746848913864015}
      swing_knee: {kp: 2.7541006096985874, kd: 0.07886383271440728}
      stance_ankle: {kp: 34.46448894626438, kd: 0.34541979562612246}
      swing_ankle: {kp: 6.796264209300566, kd: 0.4624512290944239}
      hip_adduction: {kp: 15.513042050344747, kd: 1.032560087924447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02304283516595605, phi_a_st: -0.22123483687266143, dphi_b: -0.0597297088782317, dphi_k_st: 0.06928385880739396, dphi_k_sw: -0.002555043523209082, dphi_a_st: 0.020914002334407152, bias: -0.4555698806104105}
      inter_leg: {phi_t_st: -0.03536899952402891, phi_il: -0.01755582761163707, phi_k_st: 0.06387276621967325, phi_k_sw: -0.18942413846494421, phi_a_st: 0.0694676296207711, dphi_il: -0.19665844944293195, bias: 0.5305084853137291}
      stance_knee: {phi_k_st: -0.03012449533887573, dphi_k_st: 0.08037388809100836, bias: 0.09754357115720072}
      swing_knee: {phi_k_sw: 0.08320207062064354, dphi_k_sw: 0.03448762251655957, bias: -0.1242210545701243}
      stance_ankle: {phi_b: -0.07390754256855224, phi_k_st: 0.0156329998840893, phi_a_st: 0.07733365730407972, phi_a_sw: 0.10967743097444849, dphi_t_st: -0.06330600004282365, dphi_il: -0.020660888271734963, dphi_k_st: 0.039353466337861735, dphi_a_st: 0.005594199526388823, dphi_a_sw: -0.003607042230947508, bias: -0.5678879557159444}
      swing_ankle: {phi_a_sw: -0.08239138966633072, dphi_a_sw: -0.07492524848879299, bias: 0.05712233229205209}
      hip_adduction: {phi_a_st: 0.20841266259451457, dphi_a_st: 0.05048043572600253, phi_roll: -0.036932740465701774, phi_yaw: -0.09863009409966059, phi_add: 0.08272306894519987, dphi_roll: 0.15125872215374142, dphi_yaw: 0.03797861927543279, dphi_add: -0.11320590861564334, bias: 0.2382824144316129}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311530838881306, inter_leg: 0.9733972055684618, stance_knee: 1.0525434926584356, swing_knee: 0.8505241365718474, stance_ankle: 1.044635834403397, swing_ankle: 0.9624971519328911, hip_adduction: 1.0217679051981237}
    pd_gains:
      upper_body: {kp: 36.8681343153257, kd: 1.135596222645065}
      inter_leg: {kp: 28.03796305336792, kd: 0.2114688425081264}
      stance_knee: {kp: 39.6635213436793, kd: 1.2813221360727702}
      swing_knee: {kp: 2.736138524656359, kd: 0.08849521684567774}
      stance_ankle: {kp: 34.475530036945855, kd: 0.35837154071451305}
      swing_ankle: {kp: 6.8155050849195575, kd: 0.4633692094048017}
      hip_adduction: {kp: 15.532622464442726, kd: 1.0405152511886915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03174387257336903, phi_a_st: -0.18775406210142873, dphi_b: -0.016928399003588453, dphi_k_st: 0.09850177366058151, dphi_k_sw: -0.03424297748582874, dphi_a_st: 0.0204822824661292, bias: -0.47095597868404604}
      inter_leg: {phi_t_st: -0.03567384988127057, phi_il: 0.03143144451672739, phi_k_st: 0.06101287931891909, phi_k_sw: -0.19253290740835158, phi_a_st: 0.04743331868229746, dphi_il: -0.1861787759217482, bias: 0.5265783955730005}
      stance_knee: {phi_k_st: 0.0015178537789733244, dphi_k_st: 0.0848556913589658, bias: 0.07741953793947741}
      swing_knee: {phi_k_sw: 0.07415323921172547, dphi_k_sw: 0.04066086480412652, bias: -0.16196821077354867}
      stance_ankle: {phi_b: -0.036999023000872926, phi_k_st: 0.010886512456882241, phi_a_st: 0.05093533709839463, phi_a_sw: 0.118266531858714, dphi_t_st: -0.05809687328198672, dphi_il: -0.01211591557092712, dphi_k_st: 0.0368612201273174, dphi_a_st: -0.0024803256487853694, dphi_a_sw: -0.0029060723481732975, bias: -0.5615566548772355}
      swing_ankle: {phi_a_sw: 0.04607616117287711, dphi_a_sw: -0.06348018972416555, bias: 0.08968658517049852}
      hip_adduction: {phi_a_st: 0.17953091680402558, dphi_a_st: 0.014189112098983886, phi_roll: -0.003384413275202362, phi_yaw: -0.09260945452284489, phi_add: 0.09141660383733888, dphi_roll: 0.1590587536572252, dphi_yaw: 0.037292869367307684, dphi_add: -0.12150571835245531, bias: 0.2342945463309461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233169621975432, inter_leg: 0.9749974127048282, stance_knee: 1.0564976315760444, swing_knee: 0.8474292847566985, stance_ankle: 1.014089664296215, swing_ankle: 0.9746893420000275, hip_adduction: 1.0211977888278019}
    pd_gains:
      upper_body: {kp: 36.85118505808028, kd: 1.131701976415479}
      inter_leg: {kp: 28.048035299779343, kd: 0.2080880055863743}
      stance_knee: {kp: 39.64319702615218, kd: 1.3119640301394933}
      swing_knee: {kp: 2.747754169390584, kd: 0.0865552822117063}
      stance_ankle: {kp: 34.44482963193339, kd: 0.37940584709569153}
      swing_ankle: {kp: 6.79134126038629, kd: 0.47107062190666044}
      hip_adduction: {kp: 15.544859683038359, kd: 1.0279278497476978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05207509150633298, phi_a_st: -0.21157113849092385, dphi_b: -0.016340815603469564, dphi_k_st: 0.06638972680269487, dphi_k_sw: -0.03368260069049673, dphi_a_st: 0.0016005517152281779, bias: -0.4761904919418759}
      inter_leg: {phi_t_st: -0.027011835306014285, phi_il: -0.003542124757652868, phi_k_st: 0.06589980775837209, phi_k_sw: -0.21601845827593197, phi_a_st: 0.03939405641580378, dphi_il: -0.19235605794618688, bias: 0.5312767187145785}
      stance_knee: {phi_k_st: -0.002435874012489486, dphi_k_st: 0.061389942442579275, bias: 0.07124620378854044}
      swing_knee: {phi_k_sw: 0.08809935905729911, dphi_k_sw: 0.008122319187319144, bias: -0.16316356630783543}
      stance_ankle: {phi_b: -0.05724145435457089, phi_k_st: 0.04255304815820593, phi_a_st: 0.05694133916371236, phi_a_sw: 0.12412500337341968, dphi_t_st: -0.06129803181772804, dphi_il: -0.015318666574446561, dphi_k_st: 0.03153023405056479, dphi_a_st: -0.001164039258900495, dphi_a_sw: 0.0014472112733349479, bias: -0.5563671974789517}
      swing_ankle: {phi_a_sw: 0.037379988510169514, dphi_a_sw: -0.08029589194039542, bias: 0.09092143065254091}
      hip_adduction: {phi_a_st: 0.1688916373796579, dphi_a_st: 0.026212708761399056, phi_roll: 0.043581206412629366, phi_yaw: -0.09530637130199521, phi_add: 0.06513917229425535, dphi_roll: 0.15081107847230207, dphi_yaw: 0.03686544292383413, dphi_add: -0.13224605500789666, bias: 0.2315325506362501}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329514429950697, inter_leg: 0.9795502037329101, stance_knee: 1.0352327880732208, swing_knee: 0.8598907641605227, stance_ankle: 1.0178949630667562, swing_ankle: 0.9902610483649551, hip_adduction: 0.9728738917937373}
    pd_gains:
      upper_body: {kp: 36.88476299974351, kd: 1.1304566915274157}
      inter_leg: {kp: 28.04453194499321, kd: 0.2011270019872863}
      stance_knee: {kp: 39.632861403176406, kd: 1.3132978463809097}
      swing_knee: {kp: 2.7466685310805747, kd: 0.07612118413560429}
      stance_ankle: {kp: 34.454623303532394, kd: 0.37377326265311767}
      swing_ankle: {kp: 6.791986408652789, kd: 0.48312917678214407}
      hip_adduction: {kp: 15.508791939332575, kd: 1.0477850056778673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042794978821431316, phi_a_st: -0.20991450104824125, dphi_b: -0.0276662536434427, dphi_k_st: 0.06928357465948778, dphi_k_sw: -0.040230001939059436, dphi_a_st: 0.004752869849977252, bias: -0.4736773157188144}
      inter_leg: {phi_t_st: -0.025133413322798264, phi_il: 0.0006510071595917785, phi_k_st: 0.06599822686667554, phi_k_sw: -0.2041564846506947, phi_a_st: 0.05996508197990786, dphi_il: -0.19410688890818859, bias: 0.540234005308264}
      stance_knee: {phi_k_st: -0.011543557035051055, dphi_k_st: 0.07380205271830723, bias: 0.07631383705524858}
      swing_knee: {phi_k_sw: 0.08635036556850735, dphi_k_sw: 0.004500823418807848, bias: -0.12489826617617003}
      stance_ankle: {phi_b: -0.054312051083068316, phi_k_st: 0.040875458498368364, phi_a_st: 0.03185795406150491, phi_a_sw: 0.11666245638946153, dphi_t_st: -0.058766383825290064, dphi_il: -0.030248735803886883, dphi_k_st: 0.021865727248884612, dphi_a_st: -0.006325866493081277, dphi_a_sw: 0.0002612708145581723, bias: -0.5932856023044245}
      swing_ankle: {phi_a_sw: 0.04028083818876766, dphi_a_sw: -0.0845736947939938, bias: 0.1009366761408822}
      hip_adduction: {phi_a_st: 0.21596795012675163, dphi_a_st: 0.05027729992769497, phi_roll: -0.004503896004882397, phi_yaw: -0.10617113361260205, phi_add: 0.07101958802249914, dphi_roll: 0.14453689199761371, dphi_yaw: 0.026295238183684174, dphi_add: -0.09646024000821506, bias: 0.24435134077743292}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9305557307736124, inter_leg: 0.9678223635614597, stance_knee: 0.9820167706464645, swing_knee: 0.8408172717749685, stance_ankle: 1.0414669912041985, swing_ankle: 0.9586942308043097, hip_adduction: 0.9720295478887319}
    pd_gains:
      upper_body: {kp: 36.88706524718395, kd: 1.1412496967633838}
      inter_leg: {kp: 28.065628696975676, kd: 0.2091501589899932}
      stance_knee: {kp: 39.65788304966822, kd: 1.2774525650052604}
      swing_knee: {kp: 2.7295790980368784, kd: 0.07665884996976075}
      stance_ankle: {kp: 34.46157275770356, kd: 0.3706324762426569}
      swing_ankle: {kp: 6.796007691942082, kd: 0.4498405491823345}
      hip_adduction: {kp: 15.517041519476923, kd: 1.057344733682915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02155601442182933, phi_a_st: -0.1899186105459904, dphi_b: -0.02116859315868864, dphi_k_st: 0.07675802282838276, dphi_k_sw: -0.014665638427993666, dphi_a_st: 0.004425824696534351, bias: -0.4688189248642088}
      inter_leg: {phi_t_st: -0.046249726281470165, phi_il: -0.01607811334877314, phi_k_st: 0.06275262168451318, phi_k_sw: -0.1907051635440491, phi_a_st: 0.061292223326104574, dphi_il: -0.19199637918856433, bias: 0.5298207607341081}
      stance_knee: {phi_k_st: -0.003059702099617586, dphi_k_st: 0.08135014432053535, bias: 0.07912919925115691}
      swing_knee: {phi_k_sw: 0.08865559598198765, dphi_k_sw: 0.03688562473952271, bias: -0.11536781154484937}
      stance_ankle: {phi_b: -0.03751135080189209, phi_k_st: 0.03023469139931098, phi_a_st: 0.07326380757492326, phi_a_sw: 0.10021840402487923, dphi_t_st: -0.07032884968063426, dphi_il: -0.02057272377195392, dphi_k_st: 0.03677196199613908, dphi_a_st: -0.005465309222499864, dphi_a_sw: -0.007952733059455137, bias: -0.5788995464408955}
      swing_ankle: {phi_a_sw: 0.034447197709726735, dphi_a_sw: -0.07774726069431265, bias: 0.10297952998901407}
      hip_adduction: {phi_a_st: 0.20290014340052304, dphi_a_st: 0.04086015362252257, phi_roll: -0.011169936931108706, phi_yaw: -0.09814596247871571, phi_add: 0.09711085858829871, dphi_roll: 0.12139881543836838, dphi_yaw: 0.0064960029470882055, dphi_add: -0.12725873545527916, bias: 0.2362888043664343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347320899131352, inter_leg: 0.9839487780731746, stance_knee: 0.9925803225798271, swing_knee: 0.8254713457309005, stance_ankle: 1.042681194806644, swing_ankle: 0.9594274135229365, hip_adduction: 0.9491280748072863}
    pd_gains:
      upper_body: {kp: 36.902807162757256, kd: 1.1238843121456794}
      inter_leg: {kp: 28.08962472927616, kd: 0.20688849135353327}
      stance_knee: {kp: 39.651411073847676, kd: 1.2865197396881132}
      swing_knee: {kp: 2.77811684328301, kd: 0.08322179615728507}
      stance_ankle: {kp: 34.48683619605324, kd: 0.3565834353558312}
      swing_ankle: {kp: 6.7951206691936115, kd: 0.44763062145462595}
      hip_adduction: {kp: 15.524470619918258, kd: 1.036895588965795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03928368923483708, phi_a_st: -0.20326855378510963, dphi_b: -0.028545826265811022, dphi_k_st: 0.04881383322855563, dphi_k_sw: -0.03988828414434669, dphi_a_st: -0.0038466986119704673, bias: -0.47832150692097364}
      inter_leg: {phi_t_st: -0.02984031943109288, phi_il: -0.024801010993739613, phi_k_st: 0.08039183973123293, phi_k_sw: -0.1797486177466601, phi_a_st: 0.04809699378806581, dphi_il: -0.17023094401917271, bias: 0.5328771118382349}
      stance_knee: {phi_k_st: -0.018707660868373967, dphi_k_st: 0.08991301299666993, bias: 0.08065043448902137}
      swing_knee: {phi_k_sw: 0.07907636069268843, dphi_k_sw: 0.004464489845786972, bias: -0.12407845776143868}
      stance_ankle: {phi_b: -0.022921615212873152, phi_k_st: 0.0298587391644211, phi_a_st: 0.041510862780921975, phi_a_sw: 0.08212809971817094, dphi_t_st: -0.07450279844536584, dphi_il: -0.013132401753757579, dphi_k_st: 0.009598085528908621, dphi_a_st: 0.005773179102166557, dphi_a_sw: 0.005522178207151304, bias: -0.5628495744699707}
      swing_ankle: {phi_a_sw: -0.05815808018229415, dphi_a_sw: -0.09221462145386067, bias: 0.08075444569378167}
      hip_adduction: {phi_a_st: 0.1535614567292801, dphi_a_st: 0.05818047890865, phi_roll: -0.0011434488089571368, phi_yaw: -0.10968788568498306, phi_add: 0.08012237628393805, dphi_roll: 0.15514461285911063, dphi_yaw: 0.017675651157129962, dphi_add: -0.12427304097209066, bias: 0.24242056098928216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9422070881286677, inter_leg: 0.9621816677993795, stance_knee: 1.0391031337397112, swing_knee: 0.8467205975991534, stance_ankle: 1.0238601456865732, swing_ankle: 0.9737165545986668, hip_adduction: 1.0269615059852362}
    pd_gains:
      upper_body: {kp: 36.88817636617563, kd: 1.1389154121073926}
      inter_leg: {kp: 28.051900303036344, kd: 0.2139869565928176}
      stance_knee: {kp: 39.6528832982837, kd: 1.2843639790722592}
      swing_knee: {kp: 2.745131077327328, kd: 0.09196462762097202}
      stance_ankle: {kp: 34.45032599001751, kd: 0.3830182378243082}
      swing_ankle: {kp: 6.793480720958926, kd: 0.4481043413293346}
      hip_adduction: {kp: 15.514380415140375, kd: 1.0433594843636753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045487068738391936, phi_a_st: -0.18998029963856236, dphi_b: -0.02031897055948163, dphi_k_st: 0.09738699165307031, dphi_k_sw: -0.037639243086264595, dphi_a_st: 0.007193286480539888, bias: -0.45972932501435004}
      inter_leg: {phi_t_st: -0.03010616253216664, phi_il: -0.008213411956537839, phi_k_st: 0.06900501629666722, phi_k_sw: -0.20977639760069292, phi_a_st: 0.055945610837573635, dphi_il: -0.19577445407172858, bias: 0.5325590372046946}
      stance_knee: {phi_k_st: -0.00031337118092279216, dphi_k_st: 0.0823233951048792, bias: 0.076887988309932}
      swing_knee: {phi_k_sw: 0.08553490230537826, dphi_k_sw: 0.03764514082748959, bias: -0.1223359307364796}
      stance_ankle: {phi_b: -0.05353644367208911, phi_k_st: 0.01967727770459832, phi_a_st: 0.04004401062936513, phi_a_sw: 0.12094579781073692, dphi_t_st: -0.05265702371721355, dphi_il: -0.036852325410455994, dphi_k_st: 0.0362046561051524, dphi_a_st: -0.009078297031294225, dphi_a_sw: 0.006899466869032318, bias: -0.579391978839515}
      swing_ankle: {phi_a_sw: 0.03403746158086051, dphi_a_sw: -0.08443666182222759, bias: 0.08177293250746479}
      hip_adduction: {phi_a_st: 0.1605235619250522, dphi_a_st: 0.031042235906028663, phi_roll: -0.0048435482298009105, phi_yaw: -0.0994829072229879, phi_add: 0.06152858481013121, dphi_roll: 0.16132324844506643, dphi_yaw: 0.0170877912860024, dphi_add: -0.1143245099309939, bias: 0.2537247528944856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9485930654093814, inter_leg: 1.0216062896576543, stance_knee: 1.0702546980198995, swing_knee: 0.8716062945361681, stance_ankle: 1.0389359825908095, swing_ankle: 0.9895886201054255, hip_adduction: 0.9594930825677609}
    pd_gains:
      upper_body: {kp: 36.912206798687535, kd: 1.1182325584812778}
      inter_leg: {kp: 28.054994551256563, kd: 0.19561922663603185}
      stance_knee: {kp: 39.64218916079928, kd: 1.2823205246163847}
      swing_knee: {kp: 2.7417340289869943, kd: 0.07888066257041321}
      stance_ankle: {kp: 34.44737454259046, kd: 0.37125119626663033}
      swing_ankle: {kp: 6.790421515556468, kd: 0.45005019207301244}
      hip_adduction: {kp: 15.531164389072996, kd: 1.0119518250606292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053599946390445984, phi_a_st: -0.19563105851743634, dphi_b: -0.01782115895902265, dphi_k_st: 0.06328661288504317, dphi_k_sw: -0.020700195084980406, dphi_a_st: 0.020829975826223535, bias: -0.44893757956460495}
      inter_leg: {phi_t_st: -0.027398971723091584, phi_il: 0.027264191021089852, phi_k_st: 0.05777113162746295, phi_k_sw: -0.1660366474371901, phi_a_st: 0.06044761579862073, dphi_il: -0.21371058744020183, bias: 0.5441425756956725}
      stance_knee: {phi_k_st: -0.013582948724628861, dphi_k_st: 0.08565711878973628, bias: 0.09102904010243822}
      swing_knee: {phi_k_sw: 0.07730659405248311, dphi_k_sw: 0.03746650953653572, bias: -0.12571283441328213}
      stance_ankle: {phi_b: -0.06443766045227585, phi_k_st: 0.0006284945372117788, phi_a_st: 0.024084907434286568, phi_a_sw: 0.10656204819812792, dphi_t_st: -0.0727175057861673, dphi_il: -0.014735318894558645, dphi_k_st: 0.011148487850949414, dphi_a_st: -0.00048790417142915727, dphi_a_sw: 0.015767301640982653, bias: -0.5914580507392875}
      swing_ankle: {phi_a_sw: -0.01909388514922101, dphi_a_sw: -0.0716054178839879, bias: 0.08008236981933432}
      hip_adduction: {phi_a_st: 0.20920179454957355, dphi_a_st: 0.05096092467175183, phi_roll: -0.0044939753516064825, phi_yaw: -0.127173381776468, phi_add: 0.08283198432413094, dphi_roll: 0.16868727841678427, dphi_yaw: 0.0387592839820945, dphi_add: -0.09486186182819484, bias: 0.27302868649496664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9520547005226395, inter_leg: 1.0078328534260277, stance_knee: 1.0567262263244057, swing_knee: 0.870960253224355, stance_ankle: 1.0339445240275003, swing_ankle: 0.9593797372906993, hip_adduction: 1.0018157279925306}
    pd_gains:
      upper_body: {kp: 36.934140789650435, kd: 1.101357713541241}
      inter_leg: {kp: 28.047066612303144, kd: 0.17688737311617522}
      stance_knee: {kp: 39.659546242901364, kd: 1.2739204918907574}
      swing_knee: {kp: 2.746714550577992, kd: 0.07624944248039267}
      stance_ankle: {kp: 34.467451764793395, kd: 0.35890482223865094}
      swing_ankle: {kp: 6.809925537082027, kd: 0.46648357873764446}
      hip_adduction: {kp: 15.50896057817227, kd: 1.0278350342236782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04716876348564999, phi_a_st: -0.17699339923153326, dphi_b: -0.052965068029480235, dphi_k_st: 0.061738770591740495, dphi_k_sw: -0.03456508256750421, dphi_a_st: 0.012905149906236361, bias: -0.447707935960971}
      inter_leg: {phi_t_st: -0.023684484911975036, phi_il: -0.021699918751822662, phi_k_st: 0.036578433110983716, phi_k_sw: -0.2137331577188075, phi_a_st: 0.04423568939470203, dphi_il: -0.21692672308470287, bias: 0.5360447406425017}
      stance_knee: {phi_k_st: -0.026354959501712006, dphi_k_st: 0.10007633143323409, bias: 0.0792011303877936}
      swing_knee: {phi_k_sw: 0.06795814399596282, dphi_k_sw: 0.040996695938843926, bias: -0.12287837982014145}
      stance_ankle: {phi_b: -0.08735451947874212, phi_k_st: 0.020916654395150468, phi_a_st: 0.057652938002164485, phi_a_sw: 0.13787556757690275, dphi_t_st: -0.05804151886486861, dphi_il: -0.0015944458130587105, dphi_k_st: 0.03990721905309991, dphi_a_st: 0.017542403188290933, dphi_a_sw: 0.00950686492456856, bias: -0.5711277522517237}
      swing_ankle: {phi_a_sw: -0.07288396568073603, dphi_a_sw: -0.08232773146769068, bias: 0.05605015921957242}
      hip_adduction: {phi_a_st: 0.20382934337478623, dphi_a_st: 0.045531007711056684, phi_roll: -0.037409820898325126, phi_yaw: -0.09243095126812781, phi_add: 0.08196727239683232, dphi_roll: 0.147764845903741, dphi_yaw: 0.024763215913648707, dphi_add: -0.11083331182064537, bias: 0.2557897857448332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174605357220867, inter_leg: 1.0069591370177289, stance_knee: 1.0364879762645924, swing_knee: 0.8579865095071527, stance_ankle: 1.0106445088342095, swing_ankle: 1.0016521815674913, hip_adduction: 0.9725196018752424}
    pd_gains:
      upper_body: {kp: 36.87905324457677, kd: 1.10782173716278}
      inter_leg: {kp: 28.062972371653714, kd: 0.216229497675536}
      stance_knee: {kp: 39.66400242364515, kd: 1.294190384587476}
      swing_knee: {kp: 2.7513221877867, kd: 0.08170414696059246}
      stance_ankle: {kp: 34.45946462690538, kd: 0.3580298196810735}
      swing_ankle: {kp: 6.792970598494261, kd: 0.45361433695104736}
      hip_adduction: {kp: 15.516614764418678, kd: 1.0354524689048208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042721004038678796, phi_a_st: -0.2076698411094686, dphi_b: -0.020368391822892372, dphi_k_st: 0.07740382967345835, dphi_k_sw: -0.021551081557994827, dphi_a_st: 0.01564152742866555, bias: -0.44415508320939545}
      inter_leg: {phi_t_st: -0.026092586759063063, phi_il: -0.007619268496928822, phi_k_st: 0.06963051288489397, phi_k_sw: -0.1976759568369652, phi_a_st: 0.0659037875567666, dphi_il: -0.206818635701068, bias: 0.537355358142121}
      stance_knee: {phi_k_st: -0.02727555456602979, dphi_k_st: 0.08095351809910095, bias: 0.07476855126012248}
      swing_knee: {phi_k_sw: 0.0848757019687387, dphi_k_sw: 0.03144617361016733, bias: -0.12324755894023086}
      stance_ankle: {phi_b: -0.02713795248251329, phi_k_st: 0.02038715240817645, phi_a_st: 0.05428359618805642, phi_a_sw: 0.11654464655178448, dphi_t_st: -0.06557128600594041, dphi_il: -0.03290706388528863, dphi_k_st: 0.02099411905753336, dphi_a_st: 0.016885631348455853, dphi_a_sw: 0.009939249093188617, bias: -0.5219419907360168}
      swing_ankle: {phi_a_sw: 0.003239961302016679, dphi_a_sw: -0.07211733410977951, bias: 0.06677534481348853}
      hip_adduction: {phi_a_st: 0.19978304210788983, dphi_a_st: 0.036841976531015404, phi_roll: -0.01346504262210308, phi_yaw: -0.09663562811357537, phi_add: 0.0993688392710621, dphi_roll: 0.13927418496364624, dphi_yaw: 0.04735596018664978, dphi_add: -0.11598481798873721, bias: 0.24162547381960905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9383154817800299, inter_leg: 0.9762069109483367, stance_knee: 1.0563821136627571, swing_knee: 0.8583830607234672, stance_ankle: 1.0211506391599052, swing_ankle: 0.9758370607005992, hip_adduction: 1.0175062022375956}
    pd_gains:
      upper_body: {kp: 36.8996388800935, kd: 1.1360666497230363}
      inter_leg: {kp: 28.056933075014964, kd: 0.2197825239700929}
      stance_knee: {kp: 39.6377429003082, kd: 1.2962254122510004}
      swing_knee: {kp: 2.75214352714172, kd: 0.08031588128735036}
      stance_ankle: {kp: 34.48587800115226, kd: 0.3838027711347073}
      swing_ankle: {kp: 6.8044385342560565, kd: 0.46042166065910656}
      hip_adduction: {kp: 15.524837058746915, kd: 1.0395508591068683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062237393204814875, phi_a_st: -0.19665031446568312, dphi_b: -0.02720093052770677, dphi_k_st: 0.1020197544659863, dphi_k_sw: -0.043888378537979014, dphi_a_st: 0.013823194669700193, bias: -0.46260330807923433}
      inter_leg: {phi_t_st: -0.029120901168432387, phi_il: -0.024473410686023798, phi_k_st: 0.0683100122320674, phi_k_sw: -0.19280606197445888, phi_a_st: 0.038037082540051316, dphi_il: -0.18564761392454956, bias: 0.5149731582927041}
      stance_knee: {phi_k_st: -0.006805668570145405, dphi_k_st: 0.07593405572604034, bias: 0.07927254125828659}
      swing_knee: {phi_k_sw: 0.07460012419606461, dphi_k_sw: 0.046754610553031414, bias: -0.1631789243933591}
      stance_ankle: {phi_b: -0.06495437756742535, phi_k_st: 0.009480459727308158, phi_a_st: 0.03790716132853934, phi_a_sw: 0.0949095691418888, dphi_t_st: -0.04430746449285419, dphi_il: -0.009848255661226317, dphi_k_st: 0.03714078832214646, dphi_a_st: -0.016711867241606046, dphi_a_sw: -0.017255419220647446, bias: -0.5805590383866782}
      swing_ankle: {phi_a_sw: 0.050037979721673, dphi_a_sw: -0.0996235403689722, bias: 0.08694444975862091}
      hip_adduction: {phi_a_st: 0.16819311252668367, dphi_a_st: 0.03344179062209295, phi_roll: 0.0552550438913316, phi_yaw: -0.10977361323129178, phi_add: 0.0938785937044458, dphi_roll: 0.1578304607568738, dphi_yaw: 0.018860389694713386, dphi_add: -0.13604157086868612, bias: 0.23581835895092315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9505979784363981, inter_leg: 1.0179137349138119, stance_knee: 1.0593372546841742, swing_knee: 0.872319191541119, stance_ankle: 1.0465377135848601, swing_ankle: 0.9599679040053947, hip_adduction: 0.9669417825007797}
    pd_gains:
      upper_body: {kp: 36.9037453275414, kd: 1.1337024855212077}
      inter_leg: {kp: 28.095060239506715, kd: 0.19298253900685589}
      stance_knee: {kp: 39.652609617972075, kd: 1.2851928508745183}
      swing_knee: {kp: 2.738402429385517, kd: 0.07430846582439657}
      stance_ankle: {kp: 34.48568465009174, kd: 0.3726746507174893}
      swing_ankle: {kp: 6.793969257072547, kd: 0.4419856607379078}
      hip_adduction: {kp: 15.51852342552803, kd: 1.0217136994011886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03495030496615947, phi_a_st: -0.2071849263020411, dphi_b: -0.054859505886514046, dphi_k_st: 0.058260240436311145, dphi_k_sw: -0.031719550880989766, dphi_a_st: 0.02032364297364699, bias: -0.46246288165697935}
      inter_leg: {phi_t_st: -0.037098218065685494, phi_il: -0.015569724283906836, phi_k_st: 0.06791932129704921, phi_k_sw: -0.17344871305671639, phi_a_st: 0.0471808587035233, dphi_il: -0.18105790925170753, bias: 0.5417832867107306}
      stance_knee: {phi_k_st: -0.021773214731682575, dphi_k_st: 0.09970388812456746, bias: 0.08793102704395467}
      swing_knee: {phi_k_sw: 0.06922544008874802, dphi_k_sw: 0.032841741832919234, bias: -0.12102934564727298}
      stance_ankle: {phi_b: -0.07907804498440284, phi_k_st: 0.02410175902773442, phi_a_st: 0.05210985616856872, phi_a_sw: 0.12828600374119795, dphi_t_st: -0.05389717864229562, dphi_il: -0.005700401014989043, dphi_k_st: 0.017348353281295643, dphi_a_st: 0.010342718708920165, dphi_a_sw: 0.01404781751234466, bias: -0.5754238304496485}
      swing_ankle: {phi_a_sw: -0.05611269058637559, dphi_a_sw: -0.07864384028022284, bias: 0.09002907706010885}
      hip_adduction: {phi_a_st: 0.19722225389680356, dphi_a_st: 0.05116379335800846, phi_roll: -0.030908724450628967, phi_yaw: -0.10627412250295701, phi_add: 0.08604340293485241, dphi_roll: 0.14430541139952324, dphi_yaw: 0.024488610582140975, dphi_add: -0.11946559485905316, bias: 0.22061295080520005}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224384369580318, inter_leg: 0.9641493070373981, stance_knee: 1.0494532350995889, swing_knee: 0.8582183936825912, stance_ankle: 1.0226101214374852, swing_ankle: 0.9805159870318587, hip_adduction: 1.0209868150934338}
    pd_gains:
      upper_body: {kp: 36.84362717532805, kd: 1.1297852031299753}
      inter_leg: {kp: 28.052353006610083, kd: 0.19800446724662402}
      stance_knee: {kp: 39.66710306743662, kd: 1.2782335462883145}
      swing_knee: {kp: 2.768464117309323, kd: 0.08511800250785388}
      stance_ankle: {kp: 34.448035627883385, kd: 0.3809573410692739}
      swing_ankle: {kp: 6.801933366872622, kd: 0.45369397277569634}
      hip_adduction: {kp: 15.555629520808223, kd: 1.036365941122046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04988527036930356, phi_a_st: -0.19176493350846782, dphi_b: -0.019572694015350972, dphi_k_st: 0.10042074925577563, dphi_k_sw: -0.03503643989343272, dphi_a_st: 0.020439911314438064, bias: -0.4688338790823465}
      inter_leg: {phi_t_st: -0.02888683631263253, phi_il: 0.029541270979522496, phi_k_st: 0.05201528200428114, phi_k_sw: -0.18731543629167388, phi_a_st: 0.03374298858802655, dphi_il: -0.1857650961549095, bias: 0.5215377130402536}
      stance_knee: {phi_k_st: -0.0021093744129213046, dphi_k_st: 0.07079766041666635, bias: 0.07996532334217135}
      swing_knee: {phi_k_sw: 0.08468789345323954, dphi_k_sw: 0.04476949261981235, bias: -0.16333256697366993}
      stance_ankle: {phi_b: -0.06071818138050811, phi_k_st: 0.011596989242334706, phi_a_st: 0.045900275761848366, phi_a_sw: 0.10907876594465028, dphi_t_st: -0.06597057785880922, dphi_il: -0.012911592002600789, dphi_k_st: 0.03920629804854771, dphi_a_st: -0.001726623009827489, dphi_a_sw: 0.0010146375690700598, bias: -0.5618485403269315}
      swing_ankle: {phi_a_sw: 0.04610804773972881, dphi_a_sw: -0.11067782186735063, bias: 0.07060948813693703}
      hip_adduction: {phi_a_st: 0.1709283360421052, dphi_a_st: 0.04648028064980073, phi_roll: 0.05602119442905427, phi_yaw: -0.09397195714778074, phi_add: 0.10858384934524083, dphi_roll: 0.155364579029462, dphi_yaw: 0.029781522500391566, dphi_add: -0.14020196695138307, bias: 0.23868687139540065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233769928645592, inter_leg: 1.0177520803166888, stance_knee: 1.038906306045738, swing_knee: 0.8496835488213648, stance_ankle: 1.0299529450710068, swing_ankle: 0.9732618960988673, hip_adduction: 0.9640801100976218}
    pd_gains:
      upper_body: {kp: 36.85803983169049, kd: 1.1036229760851015}
      inter_leg: {kp: 28.065628696975676, kd: 0.21404163499514725}
      stance_knee: {kp: 39.66141353273304, kd: 1.3104783158065336}
      swing_knee: {kp: 2.735855252455149, kd: 0.07665884996976075}
      stance_ankle: {kp: 34.45974263842146, kd: 0.3497041585480836}
      swing_ankle: {kp: 6.81851041050444, kd: 0.46636412893118495}
      hip_adduction: {kp: 15.538226998449638, kd: 1.0369146856018319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039320952228426326, phi_a_st: -0.21311054076546532, dphi_b: -0.02581526807979885, dphi_k_st: 0.057537156564872606, dphi_k_sw: -0.03283332652841778, dphi_a_st: 0.01865615203429674, bias: -0.48594629222349767}
      inter_leg: {phi_t_st: -0.046249726281470165, phi_il: -0.01607811334877314, phi_k_st: 0.06275262168451318, phi_k_sw: -0.17859791099927572, phi_a_st: 0.05004905988802238, dphi_il: -0.1962857923024832, bias: 0.5253426867485769}
      stance_knee: {phi_k_st: -0.022031738301044705, dphi_k_st: 0.0772757882245042, bias: 0.07912919925115691}
      swing_knee: {phi_k_sw: 0.07163634768937983, dphi_k_sw: 0.033699316450440074, bias: -0.1528125543109698}
      stance_ankle: {phi_b: -0.031556396385517084, phi_k_st: 0.03023469139931098, phi_a_st: 0.05601070699550007, phi_a_sw: 0.1170726780013765, dphi_t_st: -0.07032884968063426, dphi_il: -0.009779314895824977, dphi_k_st: 0.021719715829665528, dphi_a_st: 0.009670647914234198, dphi_a_sw: 0.007165734624296275, bias: -0.5275458214063792}
      swing_ankle: {phi_a_sw: 0.034447197709726735, dphi_a_sw: -0.07524210450870028, bias: 0.10297952998901407}
      hip_adduction: {phi_a_st: 0.1963983027296047, dphi_a_st: 0.04086015362252257, phi_roll: -0.011293172828431997, phi_yaw: -0.09814596247871571, phi_add: 0.09711085858829871, dphi_roll: 0.15642082041455466, dphi_yaw: 0.02528469801200723, dphi_add: -0.12682875577902605, bias: 0.21931773271720367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358845288906202, inter_leg: 0.9925139345694566, stance_knee: 1.0284121878487793, swing_knee: 0.8386407360092054, stance_ankle: 1.0188762174154782, swing_ankle: 0.9676366324115256, hip_adduction: 1.022190665381511}
    pd_gains:
      upper_body: {kp: 36.86554608075395, kd: 1.1260010127445574}
      inter_leg: {kp: 28.058640567885995, kd: 0.2102099162098271}
      stance_knee: {kp: 39.64378720063554, kd: 1.2833967886336501}
      swing_knee: {kp: 2.7627669546336917, kd: 0.0912544481788315}
      stance_ankle: {kp: 34.4573234062807, kd: 0.35927760675114945}
      swing_ankle: {kp: 6.766586392145022, kd: 0.45742549470532745}
      hip_adduction: {kp: 15.537714325054587, kd: 1.031533551979715}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044179621200232486, phi_a_st: -0.19345883182366488, dphi_b: -0.02730028439484264, dphi_k_st: 0.09384765164135414, dphi_k_sw: -0.05102636048275213, dphi_a_st: 0.0010904492210902566, bias: -0.4783599239453848}
      inter_leg: {phi_t_st: -0.03906065961386939, phi_il: 0.05009959081031748, phi_k_st: 0.05924686739417926, phi_k_sw: -0.21373452974221724, phi_a_st: 0.0629320591794526, dphi_il: -0.20727509327331953, bias: 0.5334207676875038}
      stance_knee: {phi_k_st: -0.0021795390907722208, dphi_k_st: 0.10563444609255089, bias: 0.06581540742412613}
      swing_knee: {phi_k_sw: 0.0738169921455402, dphi_k_sw: 0.024013047043954194, bias: -0.12320385187545936}
      stance_ankle: {phi_b: -0.04496526348980196, phi_k_st: 0.02470770810431709, phi_a_st: 0.06763524660328582, phi_a_sw: 0.1120201326860463, dphi_t_st: -0.058506718171636996, dphi_il: -0.016662842915998604, dphi_k_st: 0.019990254675552425, dphi_a_st: -0.012195959346362965, dphi_a_sw: -0.005357328528586059, bias: -0.5470678466268314}
      swing_ankle: {phi_a_sw: -0.06993529330783081, dphi_a_sw: -0.1073496457090006, bias: 0.0738771002677129}
      hip_adduction: {phi_a_st: 0.1605690692487757, dphi_a_st: 0.009381747750060414, phi_roll: 0.046481346727404844, phi_yaw: -0.1035941459875799, phi_add: 0.09798457550871012, dphi_roll: 0.17568927541988305, dphi_yaw: 0.026694216987084705, dphi_add: -0.11825697290557391, bias: 0.23434565555224346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261199802239999, inter_leg: 1.0214277391910878, stance_knee: 1.0500981899429758, swing_knee: 0.8498856786811377, stance_ankle: 1.0547310670953505, swing_ankle: 0.9786739289820158, hip_adduction: 0.9588366168057774}
    pd_gains:
      upper_body: {kp: 36.90267870768011, kd: 1.1049964171700566}
      inter_leg: {kp: 28.055460768393058, kd: 0.22210383923453153}
      stance_knee: {kp: 39.6664592932374, kd: 1.2973912779029058}
      swing_knee: {kp: 2.7279577460625797, kd: 0.08320693216321898}
      stance_ankle: {kp: 34.461001901458985, kd: 0.3612178570877559}
      swing_ankle: {kp: 6.79398692703889, kd: 0.4516064760792268}
      hip_adduction: {kp: 15.500604573579656, kd: 1.0338007182144113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04499111553880279, phi_a_st: -0.21670874355926253, dphi_b: -0.010495914057976502, dphi_k_st: 0.05195231657206654, dphi_k_sw: -0.024525060465670587, dphi_a_st: 0.017396369130380045, bias: -0.4673840975564196}
      inter_leg: {phi_t_st: -0.047408998587306905, phi_il: 0.008346716780265271, phi_k_st: 0.04917677020859766, phi_k_sw: -0.20169288042224054, phi_a_st: 0.07094865711201229, dphi_il: -0.21154244240361472, bias: 0.5413180490859507}
      stance_knee: {phi_k_st: -0.027453565569508186, dphi_k_st: 0.07664572247529709, bias: 0.09462899996220363}
      swing_knee: {phi_k_sw: 0.0733811088090445, dphi_k_sw: 0.033349114513133174, bias: -0.11715246943602577}
      stance_ankle: {phi_b: -0.038605661226505765, phi_k_st: 0.01133396245940024, phi_a_st: 0.05782888182262975, phi_a_sw: 0.11763222723229606, dphi_t_st: -0.056139487095014484, dphi_il: -0.010492163520612222, dphi_k_st: 0.030573498549789684, dphi_a_st: -0.012403709658253232, dphi_a_sw: 0.013306457323135987, bias: -0.5619716904022243}
      swing_ankle: {phi_a_sw: 0.01222859022580359, dphi_a_sw: -0.07422600591449946, bias: 0.08125347080105941}
      hip_adduction: {phi_a_st: 0.1638376015939636, dphi_a_st: 0.028711136818698434, phi_roll: -0.018424511532352916, phi_yaw: -0.08623605845386126, phi_add: 0.11294615424244947, dphi_roll: 0.12283078085141921, dphi_yaw: 0.011314597031303286, dphi_add: -0.09725419722583975, bias: 0.24720446284631517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322799470384164, inter_leg: 0.9741819337787223, stance_knee: 0.9887548743251504, swing_knee: 0.8389524339295766, stance_ankle: 1.0392824585388605, swing_ankle: 0.9706481186890501, hip_adduction: 0.9584172784688952}
    pd_gains:
      upper_body: {kp: 36.8613273281684, kd: 1.1332365650151235}
      inter_leg: {kp: 28.088005052519094, kd: 0.20851876443314626}
      stance_knee: {kp: 39.654907026734065, kd: 1.2814330315223152}
      swing_knee: {kp: 2.738966731436443, kd: 0.0792666496073771}
      stance_ankle: {kp: 34.47325309025951, kd: 0.3523678042756595}
      swing_ankle: {kp: 6.794207704944823, kd: 0.4542943497234797}
      hip_adduction: {kp: 15.534644555328512, kd: 1.0393823937963804}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0394381065079069, phi_a_st: -0.20002781956068003, dphi_b: -0.04247576853912188, dphi_k_st: 0.04723991984614259, dphi_k_sw: -0.05878507834709035, dphi_a_st: 0.015377068038195451, bias: -0.46455357365480243}
      inter_leg: {phi_t_st: -0.03536740108214392, phi_il: -0.02141397516187914, phi_k_st: 0.05803665883033934, phi_k_sw: -0.17634650642708324, phi_a_st: 0.05705343739919761, dphi_il: -0.18287580195408618, bias: 0.5183942043000973}
      stance_knee: {phi_k_st: -0.00789598312320125, dphi_k_st: 0.0831359307516048, bias: 0.09400510382079677}
      swing_knee: {phi_k_sw: 0.0699580043571044, dphi_k_sw: 0.03813624913012152, bias: -0.1153831943451437}
      stance_ankle: {phi_b: -0.020780733398456392, phi_k_st: 0.024228858198701193, phi_a_st: 0.05747789467757779, phi_a_sw: 0.09581796153534473, dphi_t_st: -0.06817365118234052, dphi_il: -0.011507381735289207, dphi_k_st: 0.01701716973459584, dphi_a_st: 0.0027927230955292455, dphi_a_sw: 0.020803630888329348, bias: -0.5492446464660365}
      swing_ankle: {phi_a_sw: -0.0492343260273859, dphi_a_sw: -0.08216187520604688, bias: 0.08913154746580354}
      hip_adduction: {phi_a_st: 0.17783892804016804, dphi_a_st: 0.04297570611731453, phi_roll: -0.015325561073349014, phi_yaw: -0.09918075387040373, phi_add: 0.09665894728605554, dphi_roll: 0.14195448000627772, dphi_yaw: 0.02297938565437564, dphi_add: -0.11298391899571344, bias: 0.21537373714336822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438869845894312, inter_leg: 0.9635387496636424, stance_knee: 1.0439996661552329, swing_knee: 0.8498856786811377, stance_ankle: 1.0374622282771897, swing_ankle: 0.9898986707972712, hip_adduction: 0.9957595108200904}
    pd_gains:
      upper_body: {kp: 36.8611498412149, kd: 1.1446322833962024}
      inter_leg: {kp: 28.066173244037824, kd: 0.19786100785818955}
      stance_knee: {kp: 39.64078670238298, kd: 1.2973912779029058}
      swing_knee: {kp: 2.7778359961830446, kd: 0.08320693216321898}
      stance_ankle: {kp: 34.459151084471266, kd: 0.3711585764327185}
      swing_ankle: {kp: 6.830831794805417, kd: 0.4490970874603506}
      hip_adduction: {kp: 15.506532501914506, kd: 1.059329655363531}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044438975480886336, phi_a_st: -0.20153526725861168, dphi_b: -0.022513977186745755, dphi_k_st: 0.07563859656298809, dphi_k_sw: -0.019459586504868967, dphi_a_st: 0.0013341845891508787, bias: -0.4673840975564196}
      inter_leg: {phi_t_st: -0.047408998587306905, phi_il: 0.008346716780265271, phi_k_st: 0.04917677020859766, phi_k_sw: -0.18606502004584186, phi_a_st: 0.056109920578367195, dphi_il: -0.20588040441287545, bias: 0.5413180490859507}
      stance_knee: {phi_k_st: -0.027453565569508186, dphi_k_st: 0.09876086527175289, bias: 0.08753625160182917}
      swing_knee: {phi_k_sw: 0.0733811088090445, dphi_k_sw: 0.02140082619513423, bias: -0.12978390737421958}
      stance_ankle: {phi_b: -0.0523023807521225, phi_k_st: 0.016836689406750066, phi_a_st: 0.03375325242483514, phi_a_sw: 0.12113521036306532, dphi_t_st: -0.05213716725641793, dphi_il: -0.002149495003686346, dphi_k_st: 0.03380021540528837, dphi_a_st: -0.012403709658253232, dphi_a_sw: -0.0024219638546756524, bias: -0.5819647731325233}
      swing_ankle: {phi_a_sw: -0.08099588146676003, dphi_a_sw: -0.07736783828302828, bias: 0.08125347080105941}
      hip_adduction: {phi_a_st: 0.2092112064339552, dphi_a_st: 0.028711136818698434, phi_roll: -0.005973965922425582, phi_yaw: -0.10231689108278505, phi_add: 0.11294615424244947, dphi_roll: 0.14534911079378865, dphi_yaw: 0.020406008953969042, dphi_add: -0.12636132578188525, bias: 0.24720446284631517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380279311091564, inter_leg: 0.97352108068553, stance_knee: 1.0301126971611632, swing_knee: 0.8266454878021459, stance_ankle: 1.0622604662712494, swing_ankle: 0.9772677538647839, hip_adduction: 1.0368178299052522}
    pd_gains:
      upper_body: {kp: 36.87393695086929, kd: 1.123407178794954}
      inter_leg: {kp: 28.08039286772689, kd: 0.22653252854854777}
      stance_knee: {kp: 39.64857860699416, kd: 1.3251577136546242}
      swing_knee: {kp: 2.762271324878295, kd: 0.08067304823448453}
      stance_ankle: {kp: 34.46260909120984, kd: 0.35511602975831175}
      swing_ankle: {kp: 6.7985371175739235, kd: 0.4586119299122079}
      hip_adduction: {kp: 15.534496770486204, kd: 1.035059511795403}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06003684443658665, phi_a_st: -0.20184578701587774, dphi_b: -0.028771810831100787, dphi_k_st: 0.09864385480660405, dphi_k_sw: -0.02461137882248459, dphi_a_st: 0.009998644198387916, bias: -0.47824507229183943}
      inter_leg: {phi_t_st: -0.02491165423520194, phi_il: 0.03925598617078256, phi_k_st: 0.05559288073475345, phi_k_sw: -0.1931532277544985, phi_a_st: 0.04913435625665226, dphi_il: -0.17484237668849692, bias: 0.5248971975587176}
      stance_knee: {phi_k_st: -0.012364192713373433, dphi_k_st: 0.10240660833911006, bias: 0.07984290527093862}
      swing_knee: {phi_k_sw: 0.08025040586555059, dphi_k_sw: 0.007393427986812281, bias: -0.12499243298518306}
      stance_ankle: {phi_b: -0.0326097688417075, phi_k_st: 0.05066754822823876, phi_a_st: 0.05050100271151503, phi_a_sw: 0.1225635674888073, dphi_t_st: -0.0586778722450551, dphi_il: -0.019881717313785137, dphi_k_st: 0.023083029889842184, dphi_a_st: -0.010304229820217716, dphi_a_sw: 0.0008413087019953297, bias: -0.5585522930015709}
      swing_ankle: {phi_a_sw: 0.03645620528228112, dphi_a_sw: -0.07752981761154219, bias: 0.06866156513025139}
      hip_adduction: {phi_a_st: 0.1616395650611104, dphi_a_st: 0.06096926757053953, phi_roll: 0.035063204696219576, phi_yaw: -0.12088197884458664, phi_add: 0.11837372186541865, dphi_roll: 0.16310860981376224, dphi_yaw: 0.02036351799013991, dphi_add: -0.11225292501679186, bias: 0.23799114317837514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943262154211246, inter_leg: 0.9807829395328226, stance_knee: 1.0483397031103854, swing_knee: 0.8531888404516804, stance_ankle: 1.0234140335463553, swing_ankle: 0.9825114357580159, hip_adduction: 1.02215400047063}
    pd_gains:
      upper_body: {kp: 36.870870069361835, kd: 1.1200534743471613}
      inter_leg: {kp: 28.066834203215794, kd: 0.21351206850980975}
      stance_knee: {kp: 39.64170978297278, kd: 1.2836730407387142}
      swing_knee: {kp: 2.759425603853973, kd: 0.08985402097216187}
      stance_ankle: {kp: 34.48638649018109, kd: 0.3858584464430135}
      swing_ankle: {kp: 6.808909923379721, kd: 0.464742953097939}
      hip_adduction: {kp: 15.518461099291503, kd: 1.0579711506812477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04747074759255975, phi_a_st: -0.18296503158403135, dphi_b: -0.03401904511720718, dphi_k_st: 0.09101798844833547, dphi_k_sw: -0.042707775486399625, dphi_a_st: 0.004757204342830768, bias: -0.46360265101574827}
      inter_leg: {phi_t_st: -0.032254911380187816, phi_il: 0.04128587270834674, phi_k_st: 0.053292556617976376, phi_k_sw: -0.20795794435667583, phi_a_st: 0.04274322983536308, dphi_il: -0.19479634982962848, bias: 0.5277381134676655}
      stance_knee: {phi_k_st: -0.001978623354411891, dphi_k_st: 0.060396094424451825, bias: 0.09444589276981415}
      swing_knee: {phi_k_sw: 0.07308002707910523, dphi_k_sw: 0.02882422175444193, bias: -0.1591608378763008}
      stance_ankle: {phi_b: -0.049030227302473375, phi_k_st: 0.00953378633704836, phi_a_st: 0.03725722021969104, phi_a_sw: 0.12505066695253134, dphi_t_st: -0.051973753618380525, dphi_il: -0.016571392776213285, dphi_k_st: 0.019667327217436276, dphi_a_st: -0.017995482028242797, dphi_a_sw: 0.001783106787350941, bias: -0.5717038771877312}
      swing_ankle: {phi_a_sw: 0.03652495401764675, dphi_a_sw: -0.1005460773144818, bias: 0.07503691706714535}
      hip_adduction: {phi_a_st: 0.16223735470838188, dphi_a_st: 0.006521671223471876, phi_roll: 0.04678820673051248, phi_yaw: -0.10632450177209642, phi_add: 0.1140029621572777, dphi_roll: 0.1444549644755664, dphi_yaw: 0.024560388506511835, dphi_add: -0.1165702985773731, bias: 0.2508751548654466}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554159251652062, inter_leg: 1.0138873630140364, stance_knee: 1.05643403413298, swing_knee: 0.8204158001870866, stance_ankle: 1.0505053447174137, swing_ankle: 0.9647304307545067, hip_adduction: 0.9856566369839824}
    pd_gains:
      upper_body: {kp: 36.93578937202806, kd: 1.0931870005814375}
      inter_leg: {kp: 28.05024510748194, kd: 0.20070882015448546}
      stance_knee: {kp: 39.66802044343206, kd: 1.2983529850186992}
      swing_knee: {kp: 2.733538273469617, kd: 0.08995112063466926}
      stance_ankle: {kp: 34.4688171976643, kd: 0.3213968399573103}
      swing_ankle: {kp: 6.80720731565912, kd: 0.4645417748348608}
      hip_adduction: {kp: 15.535586036560693, kd: 1.059470867048175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03303511203063489, phi_a_st: -0.17184681128477863, dphi_b: -0.05705275302562427, dphi_k_st: 0.07124897116064492, dphi_k_sw: -0.029702890632387194, dphi_a_st: -0.012622067896209867, bias: -0.45854008538244595}
      inter_leg: {phi_t_st: -0.028384150786680586, phi_il: -0.011317413324676746, phi_k_st: 0.05799046506061193, phi_k_sw: -0.15778194754049882, phi_a_st: 0.050851382831234374, dphi_il: -0.16965538426185656, bias: 0.5250229578956968}
      stance_knee: {phi_k_st: -0.011474357236544065, dphi_k_st: 0.10487437699146103, bias: 0.07828222700401732}
      swing_knee: {phi_k_sw: 0.05913377282443627, dphi_k_sw: -0.0006467045816658927, bias: -0.11703259231811645}
      stance_ankle: {phi_b: -0.04300347251051285, phi_k_st: 0.015952077483964003, phi_a_st: 0.05073271113582178, phi_a_sw: 0.1066448357530033, dphi_t_st: -0.057937466206329655, dphi_il: -0.021607587336286312, dphi_k_st: 0.01296436402094664, dphi_a_st: -0.03772301936543209, dphi_a_sw: 0.009333977486724761, bias: -0.5394897055419207}
      swing_ankle: {phi_a_sw: -0.07484399154361086, dphi_a_sw: -0.09862103707317267, bias: 0.09681935499486566}
      hip_adduction: {phi_a_st: 0.19965241041159731, dphi_a_st: 0.007220635389223648, phi_roll: 0.03563886003252458, phi_yaw: -0.09119738326941329, phi_add: 0.07692743410992348, dphi_roll: 0.11622205742263626, dphi_yaw: 0.019779906051043007, dphi_add: -0.11826908737551402, bias: 0.2571447416487909}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9610026948255956, inter_leg: 1.00972463228584, stance_knee: 1.0332634327998562, swing_knee: 0.8559787433135956, stance_ankle: 1.040019160691751, swing_ankle: 1.0200699420968204, hip_adduction: 1.0084434345680093}
    pd_gains:
      upper_body: {kp: 36.90971579920874, kd: 1.1032497186210148}
      inter_leg: {kp: 28.05307667420429, kd: 0.20564303821803018}
      stance_knee: {kp: 39.67579467349552, kd: 1.2802624829007803}
      swing_knee: {kp: 2.744514069672592, kd: 0.0797759682205331}
      stance_ankle: {kp: 34.469251072618825, kd: 0.3676556519823599}
      swing_ankle: {kp: 6.801766896191019, kd: 0.461873068743957}
      hip_adduction: {kp: 15.539411561199985, kd: 1.0374530917504377}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041890059755200305, phi_a_st: -0.21066579684601752, dphi_b: -0.022812744104507822, dphi_k_st: 0.06755267329733566, dphi_k_sw: -0.03725049130747568, dphi_a_st: 0.014506834687266029, bias: -0.4745737104754911}
      inter_leg: {phi_t_st: -0.033453143294613644, phi_il: -0.021757733830070295, phi_k_st: 0.03955939571749834, phi_k_sw: -0.19328598585541118, phi_a_st: 0.06719400456530772, dphi_il: -0.20435582766551302, bias: 0.5509229865685786}
      stance_knee: {phi_k_st: -0.028400674762731063, dphi_k_st: 0.10445715643014784, bias: 0.08431347133135011}
      swing_knee: {phi_k_sw: 0.06832596263213098, dphi_k_sw: 0.03725154591466126, bias: -0.11867255819027908}
      stance_ankle: {phi_b: -0.07561872226037776, phi_k_st: 0.02372081659648665, phi_a_st: 0.05638460589491578, phi_a_sw: 0.12789192273751265, dphi_t_st: -0.05423785947652007, dphi_il: -0.023899179552325022, dphi_k_st: 0.03615973054551386, dphi_a_st: 0.015787000344947108, dphi_a_sw: 0.002709692447923108, bias: -0.5739305488586911}
      swing_ankle: {phi_a_sw: -0.0042631272877261435, dphi_a_sw: -0.08631678906092545, bias: 0.050534636215280385}
      hip_adduction: {phi_a_st: 0.21192229982286945, dphi_a_st: 0.03577195094563505, phi_roll: -0.04017157043021762, phi_yaw: -0.10480291651698632, phi_add: 0.09895904150536844, dphi_roll: 0.15619743820625767, dphi_yaw: 0.031660542161648715, dphi_add: -0.11426348071886723, bias: 0.25054751184346996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9465118854099518, inter_leg: 0.9701510861233318, stance_knee: 1.0617035541179223, swing_knee: 0.8387587511909701, stance_ankle: 1.0374640718760053, swing_ankle: 0.9710452106814822, hip_adduction: 0.9684338098759833}
    pd_gains:
      upper_body: {kp: 36.89472128090625, kd: 1.1332218606921916}
      inter_leg: {kp: 28.050455542617325, kd: 0.2106288816860756}
      stance_knee: {kp: 39.649481318017806, kd: 1.290090361430592}
      swing_knee: {kp: 2.754978414736276, kd: 0.0808748453158693}
      stance_ankle: {kp: 34.462692381232, kd: 0.359548275640532}
      swing_ankle: {kp: 6.794674950763629, kd: 0.44710114226403547}
      hip_adduction: {kp: 15.534396850106445, kd: 1.0362705665846368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0513622311263006, phi_a_st: -0.2179159815859749, dphi_b: -0.019647335160753874, dphi_k_st: 0.10053484323891934, dphi_k_sw: -0.02447468276064706, dphi_a_st: 0.02007311197485831, bias: -0.4716562056078497}
      inter_leg: {phi_t_st: -0.03333055257046133, phi_il: 0.02353485698476205, phi_k_st: 0.05216629057399282, phi_k_sw: -0.20071448085389396, phi_a_st: 0.03894414813893034, dphi_il: -0.18848935324506078, bias: 0.5231543722448725}
      stance_knee: {phi_k_st: -0.02213374400970801, dphi_k_st: 0.11728267268129466, bias: 0.07195529254973651}
      swing_knee: {phi_k_sw: 0.08589095946551115, dphi_k_sw: 0.0343240099570921, bias: -0.15871541101487974}
      stance_ankle: {phi_b: -0.05997706594001678, phi_k_st: 0.002908737059923462, phi_a_st: 0.03241129558429967, phi_a_sw: 0.11909243146926202, dphi_t_st: -0.05740019317219061, dphi_il: -0.02184972589040349, dphi_k_st: 0.02003423300819019, dphi_a_st: 0.010411278701487687, dphi_a_sw: -0.014157272426205774, bias: -0.5643120848294185}
      swing_ankle: {phi_a_sw: 0.05114299716821726, dphi_a_sw: -0.09270414864463031, bias: 0.07831969024508226}
      hip_adduction: {phi_a_st: 0.17903040954526053, dphi_a_st: 0.032896381164122614, phi_roll: -0.026821892275861604, phi_yaw: -0.09977261734454734, phi_add: 0.1097229688160672, dphi_roll: 0.1571354179728015, dphi_yaw: 0.016808926789648227, dphi_add: -0.13710212167603647, bias: 0.21294438976574143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404512684110549, inter_leg: 1.0025644563240201, stance_knee: 1.031955817829605, swing_knee: 0.8343795991252713, stance_ankle: 1.0415210385684441, swing_ankle: 0.949089771851707, hip_adduction: 0.9849897729821016}
    pd_gains:
      upper_body: {kp: 36.868491094438895, kd: 1.1398020239813695}
      inter_leg: {kp: 28.037417108915424, kd: 0.20166549944002626}
      stance_knee: {kp: 39.63066241941236, kd: 1.2836235387872221}
      swing_knee: {kp: 2.735518949392289, kd: 0.0906590205644187}
      stance_ankle: {kp: 34.46553017312362, kd: 0.3190200567726035}
      swing_ankle: {kp: 6.797049001836771, kd: 0.45857069412116847}
      hip_adduction: {kp: 15.506768254389653, kd: 1.046914902851333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.019010243139797125, phi_a_st: -0.18371602687017222, dphi_b: -0.018830530629022728, dphi_k_st: 0.07371942304473572, dphi_k_sw: -0.06221263789796517, dphi_a_st: -0.008408954610629094, bias: -0.46763861399262857}
      inter_leg: {phi_t_st: -0.032861355643252974, phi_il: -0.01679801482484064, phi_k_st: 0.055033283608106456, phi_k_sw: -0.1871471663903776, phi_a_st: 0.06595388098492816, dphi_il: -0.1769686688646198, bias: 0.5191853910503911}
      stance_knee: {phi_k_st: -0.010786632690599658, dphi_k_st: 0.08787571855246509, bias: 0.09673324153298374}
      swing_knee: {phi_k_sw: 0.06319885072869756, dphi_k_sw: -0.0010581055499972519, bias: -0.11244392032993017}
      stance_ankle: {phi_b: -0.03515325248563025, phi_k_st: 0.0041043033407373135, phi_a_st: 0.043349687593490824, phi_a_sw: 0.09721570284049023, dphi_t_st: -0.08029764006812273, dphi_il: -0.02569257911879485, dphi_k_st: 0.024817098252801213, dphi_a_st: -0.025548569011585816, dphi_a_sw: 0.01040960438132693, bias: -0.5643076249111656}
      swing_ankle: {phi_a_sw: 0.04908169260580013, dphi_a_sw: -0.07959332552972877, bias: 0.0900316558718741}
      hip_adduction: {phi_a_st: 0.14798564728658126, dphi_a_st: 0.03617485286045186, phi_roll: 0.03827301925814348, phi_yaw: -0.10994323326162833, phi_add: 0.09726956001727603, dphi_roll: 0.12833688783654912, dphi_yaw: 0.06929425152417847, dphi_add: -0.11749538197547887, bias: 0.24041609878432027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.951157854649191, inter_leg: 0.9878636014923029, stance_knee: 1.0539583653735638, swing_knee: 0.8510880046858259, stance_ankle: 1.0322900856004846, swing_ankle: 0.9791686548765932, hip_adduction: 1.0112151580729367}
    pd_gains:
      upper_body: {kp: 36.877930690702335, kd: 1.1111286369666544}
      inter_leg: {kp: 28.048344922756858, kd: 0.20724588702055977}
      stance_knee: {kp: 39.645301563042, kd: 1.2940783318817746}
      swing_knee: {kp: 2.754845088512095, kd: 0.07521009578999617}
      stance_ankle: {kp: 34.492774799368526, kd: 0.38218345622977695}
      swing_ankle: {kp: 6.790927499218775, kd: 0.46351209305914587}
      hip_adduction: {kp: 15.536524954004912, kd: 1.0309056688432614}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04908719515905397, phi_a_st: -0.19291043368583072, dphi_b: -0.023329760791976052, dphi_k_st: 0.10075843090470762, dphi_k_sw: -0.033891036263310886, dphi_a_st: 0.022120909960777292, bias: -0.477657791038825}
      inter_leg: {phi_t_st: -0.03526134606142285, phi_il: -0.023371710412589276, phi_k_st: 0.07070893989429612, phi_k_sw: -0.2090331365526588, phi_a_st: 0.07433871060490232, dphi_il: -0.20787391421793144, bias: 0.5232651369705908}
      stance_knee: {phi_k_st: 0.01363388459188342, dphi_k_st: 0.058050931639779584, bias: 0.10046041961403869}
      swing_knee: {phi_k_sw: 0.07199021641735494, dphi_k_sw: 0.04524763182007111, bias: -0.13730289585219216}
      stance_ankle: {phi_b: -0.06148032242801672, phi_k_st: 0.025291176211174635, phi_a_st: 0.04453715502906426, phi_a_sw: 0.0922963198538914, dphi_t_st: -0.045478201925983466, dphi_il: -0.017556174600274043, dphi_k_st: 0.02192512464761149, dphi_a_st: -0.008067298826114254, dphi_a_sw: -0.00030655637042513624, bias: -0.569147157797853}
      swing_ankle: {phi_a_sw: 0.03943573151768958, dphi_a_sw: -0.11087238369318747, bias: 0.09314308579218382}
      hip_adduction: {phi_a_st: 0.1757764551720489, dphi_a_st: 0.03921508264038683, phi_roll: 0.04444500359202478, phi_yaw: -0.10588905561466688, phi_add: 0.1109514066679861, dphi_roll: 0.13914635404864292, dphi_yaw: 0.021478408132712793, dphi_add: -0.1343826374767847, bias: 0.23569172498778612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283732355299401, inter_leg: 0.9684915447231398, stance_knee: 1.0445130881925564, swing_knee: 0.8211329118151733, stance_ankle: 1.0524652418068836, swing_ankle: 0.965169565890346, hip_adduction: 0.9820325131990428}
    pd_gains:
      upper_body: {kp: 36.87118166965913, kd: 1.1326943531919746}
      inter_leg: {kp: 28.0327524897659, kd: 0.2057421586852047}
      stance_knee: {kp: 39.65260641275536, kd: 1.3192373325857862}
      swing_knee: {kp: 2.7367785433930396, kd: 0.06240510894159607}
      stance_ankle: {kp: 34.48046874313606, kd: 0.3175272238950368}
      swing_ankle: {kp: 6.804677313452335, kd: 0.4522866663612277}
      hip_adduction: {kp: 15.53383483657671, kd: 1.0294543286332232}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03299533574094677, phi_a_st: -0.18517470009031542, dphi_b: -0.021591577874839136, dphi_k_st: 0.05042016327151456, dphi_k_sw: -0.02338602094393532, dphi_a_st: -0.008375826310292551, bias: -0.4729712421585396}
      inter_leg: {phi_t_st: -0.0392710019924105, phi_il: -0.014662599508262621, phi_k_st: 0.05635850001012896, phi_k_sw: -0.16711830398555663, phi_a_st: 0.05525423533139018, dphi_il: -0.16503837266440471, bias: 0.5225413453340183}
      stance_knee: {phi_k_st: -0.010391680890660547, dphi_k_st: 0.08248993050510994, bias: 0.07917794030408642}
      swing_knee: {phi_k_sw: 0.06254574083379273, dphi_k_sw: 0.03769997044569532, bias: -0.1255162806317797}
      stance_ankle: {phi_b: -0.035317988489459474, phi_k_st: 0.0137990671134526, phi_a_st: 0.04759377349486389, phi_a_sw: 0.09203070237578381, dphi_t_st: -0.055626670079237564, dphi_il: -0.011592381324351564, dphi_k_st: 0.05362869830955136, dphi_a_st: -0.033037875517629045, dphi_a_sw: 0.004275302067612313, bias: -0.536587452696622}
      swing_ankle: {phi_a_sw: 0.04617724737389394, dphi_a_sw: -0.09573976019261744, bias: 0.08825714742581406}
      hip_adduction: {phi_a_st: 0.14601606329157757, dphi_a_st: -0.00290652393756598, phi_roll: -0.004981471888161613, phi_yaw: -0.09706348023816663, phi_add: 0.10314758510496487, dphi_roll: 0.12387503964611835, dphi_yaw: 0.02235067296919658, dphi_add: -0.11946989030132127, bias: 0.2308339527353924}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413759944589393, inter_leg: 0.9697225016658835, stance_knee: 1.058791595613871, swing_knee: 0.8388372558031945, stance_ankle: 1.0223853157552274, swing_ankle: 0.9696453912569518, hip_adduction: 1.0301065717996227}
    pd_gains:
      upper_body: {kp: 36.851890239874905, kd: 1.1338434048801744}
      inter_leg: {kp: 28.067556619502398, kd: 0.21153902052073223}
      stance_knee: {kp: 39.653747573710596, kd: 1.273381258752812}
      swing_knee: {kp: 2.759678828796005, kd: 0.08042949518218968}
      stance_ankle: {kp: 34.45638119099251, kd: 0.3734068934866722}
      swing_ankle: {kp: 6.80362837274579, kd: 0.4560920029292144}
      hip_adduction: {kp: 15.522903890828328, kd: 1.0356542926666137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058170872033728574, phi_a_st: -0.20773440823037756, dphi_b: -0.02198530173792103, dphi_k_st: 0.09694056331397059, dphi_k_sw: -0.02292699373508377, dphi_a_st: 0.007440791325438012, bias: -0.46244865126066526}
      inter_leg: {phi_t_st: -0.03852358558695557, phi_il: 0.03193702743864186, phi_k_st: 0.05766107317093765, phi_k_sw: -0.20965057865430287, phi_a_st: 0.03855978197633035, dphi_il: -0.17717998428297896, bias: 0.5257919017135686}
      stance_knee: {phi_k_st: -0.002755379894525458, dphi_k_st: 0.06985860964601169, bias: 0.07200638445925749}
      swing_knee: {phi_k_sw: 0.08994229356049671, dphi_k_sw: 0.04562090156142578, bias: -0.14869572655574206}
      stance_ankle: {phi_b: -0.06458778317903999, phi_k_st: 0.0041618665481173225, phi_a_st: 0.046889454363513494, phi_a_sw: 0.11227765668793614, dphi_t_st: -0.05528006927932546, dphi_il: -0.028498629390170248, dphi_k_st: 0.03786944860451483, dphi_a_st: -0.002136758875631366, dphi_a_sw: -0.0012933546742698518, bias: -0.5750379169156937}
      swing_ankle: {phi_a_sw: 0.05065576822230633, dphi_a_sw: -0.10328895623148972, bias: 0.07372996542697002}
      hip_adduction: {phi_a_st: 0.16594311515217727, dphi_a_st: 0.03347236666579927, phi_roll: 0.040451955783268836, phi_yaw: -0.09681034888828978, phi_add: 0.09968604010236433, dphi_roll: 0.15843986020808615, dphi_yaw: 0.022091963385854663, dphi_add: -0.1359072204667494, bias: 0.23641778825450468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440222966997385, inter_leg: 0.9785751867048539, stance_knee: 1.0446106226645588, swing_knee: 0.8427506106228504, stance_ankle: 1.0619404126441339, swing_ankle: 0.9875980910887141, hip_adduction: 0.9677470293685907}
    pd_gains:
      upper_body: {kp: 36.86989641841281, kd: 1.1335143691017218}
      inter_leg: {kp: 28.087029862099545, kd: 0.21753485627968067}
      stance_knee: {kp: 39.64515850403141, kd: 1.2798301135752685}
      swing_knee: {kp: 2.7805831114852864, kd: 0.08962563440349292}
      stance_ankle: {kp: 34.45216633891579, kd: 0.35953730976974535}
      swing_ankle: {kp: 6.799442186442157, kd: 0.4665350910271741}
      hip_adduction: {kp: 15.52302401664427, kd: 1.0371982938698996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05139826802102183, phi_a_st: -0.18548969326952497, dphi_b: -0.03003040803121624, dphi_k_st: 0.07067291077208014, dphi_k_sw: -0.027462092855128732, dphi_a_st: 0.002992923024270907, bias: -0.4800921670646278}
      inter_leg: {phi_t_st: -0.03707282181561749, phi_il: -0.009945199512269087, phi_k_st: 0.09070343400757998, phi_k_sw: -0.20757269034747797, phi_a_st: 0.07247633277338539, dphi_il: -0.18212186823084478, bias: 0.5231891718908224}
      stance_knee: {phi_k_st: -0.002462355513441282, dphi_k_st: 0.11109554250227524, bias: 0.07830860619846186}
      swing_knee: {phi_k_sw: 0.08566363920679755, dphi_k_sw: 0.03183779820714956, bias: -0.11894352479690945}
      stance_ankle: {phi_b: -0.026972556047387075, phi_k_st: 0.008757241595550134, phi_a_st: 0.06176126554602867, phi_a_sw: 0.07999435523622452, dphi_t_st: -0.054564343722826925, dphi_il: -0.02254008311761224, dphi_k_st: 0.016101776040426893, dphi_a_st: -0.015875039957563578, dphi_a_sw: -0.014904789442658878, bias: -0.551710845845426}
      swing_ankle: {phi_a_sw: 0.03806483036370641, dphi_a_sw: -0.10653661092134001, bias: 0.06703620828563368}
      hip_adduction: {phi_a_st: 0.1564795956889546, dphi_a_st: 0.05408731595529172, phi_roll: -0.008763397600546608, phi_yaw: -0.10919037176626675, phi_add: 0.08323586354840315, dphi_roll: 0.1545523883780347, dphi_yaw: 0.01055334222180998, dphi_add: -0.11195511760608448, bias: 0.2516664349918637}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442416304896397, inter_leg: 0.9785052619566009, stance_knee: 1.0696788065734892, swing_knee: 0.8298329453183031, stance_ankle: 1.021718643154158, swing_ankle: 0.9724734068999936, hip_adduction: 0.976345906751169}
    pd_gains:
      upper_body: {kp: 36.87198947453886, kd: 1.1344807753955457}
      inter_leg: {kp: 28.065091123289257, kd: 0.201144661500793}
      stance_knee: {kp: 39.64144295907844, kd: 1.2946606505935496}
      swing_knee: {kp: 2.7550509463891957, kd: 0.09691005828968387}
      stance_ankle: {kp: 34.45483879163936, kd: 0.32445781897257936}
      swing_ankle: {kp: 6.802254255917038, kd: 0.4408445413730798}
      hip_adduction: {kp: 15.530271976895916, kd: 1.0505784080780287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03611067689442938, phi_a_st: -0.18739254857219004, dphi_b: -0.023905097518409385, dphi_k_st: 0.10786087508925653, dphi_k_sw: -0.05575601240015438, dphi_a_st: 0.01572502716037246, bias: -0.46474667538562525}
      inter_leg: {phi_t_st: -0.04258069382877388, phi_il: -0.011309478975713147, phi_k_st: 0.05152656880545761, phi_k_sw: -0.1505958250083894, phi_a_st: 0.06195724604318361, dphi_il: -0.18704241536163185, bias: 0.5233371948702812}
      stance_knee: {phi_k_st: -0.01147778115026902, dphi_k_st: 0.08699900848698947, bias: 0.07250458565029518}
      swing_knee: {phi_k_sw: 0.0948783237506528, dphi_k_sw: -0.009789281761291901, bias: -0.1588912566990843}
      stance_ankle: {phi_b: -0.04459942516751396, phi_k_st: 0.011938583961113214, phi_a_st: 0.045553001264894595, phi_a_sw: 0.11151025226610771, dphi_t_st: -0.04256599074144044, dphi_il: -0.015545140318084584, dphi_k_st: 0.03200621599758861, dphi_a_st: -0.02133863846981395, dphi_a_sw: -0.018828233381311652, bias: -0.5507053952967461}
      swing_ankle: {phi_a_sw: 0.040181740388851514, dphi_a_sw: -0.09976051222090357, bias: 0.07110991909216695}
      hip_adduction: {phi_a_st: 0.14292037362860002, dphi_a_st: 0.028151575609370413, phi_roll: 0.03670767976024456, phi_yaw: -0.08798900934693578, phi_add: 0.11231165441829462, dphi_roll: 0.11665100469594533, dphi_yaw: 0.022733436281840828, dphi_add: -0.1163697172248155, bias: 0.23062746272376464}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9334187748226306, inter_leg: 0.9751044576762883, stance_knee: 1.0437106792733764, swing_knee: 0.8110066598838026, stance_ankle: 1.041963955161444, swing_ankle: 0.9900558550042804, hip_adduction: 0.9965272601856949}
    pd_gains:
      upper_body: {kp: 36.9097083868169, kd: 1.1310706794667926}
      inter_leg: {kp: 28.0398696768808, kd: 0.20097896622153444}
      stance_knee: {kp: 39.6202301866326, kd: 1.2825304965780482}
      swing_knee: {kp: 2.7390175741344867, kd: 0.08361112585926461}
      stance_ankle: {kp: 34.47252080126183, kd: 0.38367181535553274}
      swing_ankle: {kp: 6.788269162234841, kd: 0.44515473787813375}
      hip_adduction: {kp: 15.528219631056537, kd: 1.0533389487911833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04532577811112322, phi_a_st: -0.20331760714673922, dphi_b: -0.019803996735314564, dphi_k_st: 0.044971987583728, dphi_k_sw: -0.04241922775985373, dphi_a_st: 0.006638621721194379, bias: -0.4712626753052018}
      inter_leg: {phi_t_st: -0.042707637041947674, phi_il: -0.008653638833708281, phi_k_st: 0.060308799131592275, phi_k_sw: -0.1857651535237606, phi_a_st: 0.058297831579279556, dphi_il: -0.17303324290392802, bias: 0.5340440037811033}
      stance_knee: {phi_k_st: -0.0031857096668885913, dphi_k_st: 0.09240787760146907, bias: 0.0867216684041172}
      swing_knee: {phi_k_sw: 0.052068149587438994, dphi_k_sw: 0.032702409457539564, bias: -0.1256480456745766}
      stance_ankle: {phi_b: -0.020213546878018254, phi_k_st: 0.019584428608667746, phi_a_st: 0.04814556300957375, phi_a_sw: 0.11879282491817558, dphi_t_st: -0.08761092306038579, dphi_il: -0.011810617684094924, dphi_k_st: 0.019307392289238834, dphi_a_st: 0.01592133594820217, dphi_a_sw: -0.004611307946912894, bias: -0.5923729923800138}
      swing_ankle: {phi_a_sw: -0.06461493844535487, dphi_a_sw: -0.07451632145322969, bias: 0.08503694403734775}
      hip_adduction: {phi_a_st: 0.20641966915259102, dphi_a_st: 0.05055942444690545, phi_roll: -0.00027883844690051334, phi_yaw: -0.1018779533206564, phi_add: 0.1043585749089429, dphi_roll: 0.1443324540366934, dphi_yaw: 0.012777583498612995, dphi_add: -0.11528058491815914, bias: 0.2260333567721469}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.90300026006799, inter_leg: 0.9647374233612057, stance_knee: 0.9806528073689261, swing_knee: 0.8432936990413409, stance_ankle: 1.0422761416231907, swing_ankle: 0.9557548282180452, hip_adduction: 0.963957173586313}
    pd_gains:
      upper_body: {kp: 36.94041021447149, kd: 1.1209379914957665}
      inter_leg: {kp: 28.067674112712808, kd: 0.18458187442069623}
      stance_knee: {kp: 39.6607798061906, kd: 1.30958707140139}
      swing_knee: {kp: 2.7496575139352455, kd: 0.07768451050640439}
      stance_ankle: {kp: 34.45545660856945, kd: 0.38164888020188714}
      swing_ankle: {kp: 6.794384461035462, kd: 0.45474006307885884}
      hip_adduction: {kp: 15.491325706284636, kd: 1.0376176323904487}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04473059956210503, phi_a_st: -0.1853523448360297, dphi_b: -0.00658747493708583, dphi_k_st: 0.06556479221670382, dphi_k_sw: -0.04260863086020648, dphi_a_st: 0.008743508086184078, bias: -0.46439953702087583}
      inter_leg: {phi_t_st: -0.05360001022752928, phi_il: -0.015595032947042163, phi_k_st: 0.061580397475307504, phi_k_sw: -0.17844116109025843, phi_a_st: 0.05046070934891378, dphi_il: -0.1947996502841175, bias: 0.5445173623376519}
      stance_knee: {phi_k_st: -0.007448419084717928, dphi_k_st: 0.1023391280652787, bias: 0.0848311881928872}
      swing_knee: {phi_k_sw: 0.07469847204386121, dphi_k_sw: 0.0029054943986375472, bias: -0.12450856336500621}
      stance_ankle: {phi_b: -0.05966537961174203, phi_k_st: 0.03441847597143205, phi_a_st: 0.0631034088232477, phi_a_sw: 0.12726240815214565, dphi_t_st: -0.06563492529648468, dphi_il: -0.028928393142219844, dphi_k_st: 0.0328221944187642, dphi_a_st: -0.004750885331765555, dphi_a_sw: -0.013824735036728928, bias: -0.5543795217367591}
      swing_ankle: {phi_a_sw: -0.01294466929607408, dphi_a_sw: -0.08939618982729984, bias: 0.07219810988911544}
      hip_adduction: {phi_a_st: 0.1624591463911583, dphi_a_st: 0.03603609949540184, phi_roll: -0.018002810499857032, phi_yaw: -0.09244262980474252, phi_add: 0.09526684867810378, dphi_roll: 0.12566276456180175, dphi_yaw: 0.002191125172219462, dphi_add: -0.12453348688151449, bias: 0.21939853683619887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943897326203523, inter_leg: 0.9597568055241642, stance_knee: 1.0502680031791756, swing_knee: 0.8236689361829783, stance_ankle: 1.0417896453477762, swing_ankle: 0.9585087628507756, hip_adduction: 0.9582714773392397}
    pd_gains:
      upper_body: {kp: 36.904877331164094, kd: 1.1476670873906836}
      inter_leg: {kp: 28.046266090195118, kd: 0.222472717675887}
      stance_knee: {kp: 39.66917942279846, kd: 1.2925041491232654}
      swing_knee: {kp: 2.7320917175693102, kd: 0.06817516661998756}
      stance_ankle: {kp: 34.45792865252533, kd: 0.375068208962772}
      swing_ankle: {kp: 6.794620275780109, kd: 0.4482588170428552}
      hip_adduction: {kp: 15.497176070889935, kd: 1.029483584075039}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04371613011057845, phi_a_st: -0.20907442903607976, dphi_b: -0.028931373387755546, dphi_k_st: 0.05556769432163678, dphi_k_sw: -0.012999750929940553, dphi_a_st: 0.01549574530144785, bias: -0.45236825234305833}
      inter_leg: {phi_t_st: -0.031877784621094536, phi_il: -0.011927869723438367, phi_k_st: 0.06469549041147794, phi_k_sw: -0.18936259558787472, phi_a_st: 0.053166511861006994, dphi_il: -0.17675017866169634, bias: 0.5245497658382932}
      stance_knee: {phi_k_st: 0.001655831298362058, dphi_k_st: 0.07650914103967973, bias: 0.1003637217227398}
      swing_knee: {phi_k_sw: 0.050280644838313945, dphi_k_sw: 0.020369431352111635, bias: -0.12405999554801367}
      stance_ankle: {phi_b: -0.03478530659417822, phi_k_st: 0.013636080106283135, phi_a_st: 0.05938257237015821, phi_a_sw: 0.12148962225069301, dphi_t_st: -0.06014161532614184, dphi_il: -0.003519096967188372, dphi_k_st: 0.030833046829957213, dphi_a_st: 0.016723371710052903, dphi_a_sw: 0.014813670499547422, bias: -0.5323796124276353}
      swing_ankle: {phi_a_sw: -0.07778086701833888, dphi_a_sw: -0.07759949087267295, bias: 0.06405678399036911}
      hip_adduction: {phi_a_st: 0.20892685020088353, dphi_a_st: 0.04615820003769122, phi_roll: -0.0003590954082381666, phi_yaw: -0.10212564455897101, phi_add: 0.10767841241898385, dphi_roll: 0.15061212852763872, dphi_yaw: 0.015604982017177485, dphi_add: -0.13284897509633894, bias: 0.2249477728235051}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320434141468289, inter_leg: 1.0188779287936798, stance_knee: 1.0353243730300166, swing_knee: 0.8577100914222244, stance_ankle: 1.0300239550491699, swing_ankle: 0.9565977822587842, hip_adduction: 0.9710162326526997}
    pd_gains:
      upper_body: {kp: 36.90187839084346, kd: 1.1063227707369219}
      inter_leg: {kp: 28.059360948211005, kd: 0.21604959432639567}
      stance_knee: {kp: 39.666332768641794, kd: 1.2874503916928381}
      swing_knee: {kp: 2.740232739354079, kd: 0.08172931041062188}
      stance_ankle: {kp: 34.466423267698055, kd: 0.3434382462149462}
      swing_ankle: {kp: 6.790590769635248, kd: 0.4580220047553324}
      hip_adduction: {kp: 15.492579629509965, kd: 1.038224245695087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0354716573304123, phi_a_st: -0.21895760126139846, dphi_b: -0.026342336990766383, dphi_k_st: 0.05444036431808944, dphi_k_sw: -0.039219726813848804, dphi_a_st: 0.016790327074159405, bias: -0.48107549490161355}
      inter_leg: {phi_t_st: -0.021490756669549454, phi_il: 0.03573910908595379, phi_k_st: 0.0663013969261272, phi_k_sw: -0.1999138283599294, phi_a_st: 0.08199271637766883, dphi_il: -0.2095113286521593, bias: 0.5339006196955788}
      stance_knee: {phi_k_st: -0.03618866155091034, dphi_k_st: 0.08742053527543736, bias: 0.10236495980699452}
      swing_knee: {phi_k_sw: 0.07666237979687711, dphi_k_sw: 0.0315036546916441, bias: -0.11307442645129805}
      stance_ankle: {phi_b: -0.0290893971662047, phi_k_st: 0.005419273312383641, phi_a_st: 0.05401204041934659, phi_a_sw: 0.10996834776583311, dphi_t_st: -0.06118584307773203, dphi_il: -0.009827275752558377, dphi_k_st: 0.022964610015046835, dphi_a_st: -0.0019819421452959736, dphi_a_sw: 0.004322856520057906, bias: -0.5294841627894761}
      swing_ankle: {phi_a_sw: 0.0026494081771741397, dphi_a_sw: -0.08314126283460328, bias: 0.06398078353064797}
      hip_adduction: {phi_a_st: 0.1947780573424336, dphi_a_st: 0.0340573026818466, phi_roll: -0.013794131320518805, phi_yaw: -0.10038737576279025, phi_add: 0.10291061960119526, dphi_roll: 0.15457544781162047, dphi_yaw: 0.024071909707661765, dphi_add: -0.11756296288561303, bias: 0.23552095097515552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350958602999165, inter_leg: 0.9894711311322936, stance_knee: 1.0464851340281358, swing_knee: 0.8175289435034506, stance_ankle: 1.0492326467617936, swing_ankle: 0.9747170917063925, hip_adduction: 0.9934994183221414}
    pd_gains:
      upper_body: {kp: 36.884275251465276, kd: 1.1299803219082352}
      inter_leg: {kp: 28.047201378005543, kd: 0.19503248378035792}
      stance_knee: {kp: 39.658748454412326, kd: 1.2855608485843064}
      swing_knee: {kp: 2.7380075802341484, kd: 0.07408767030304221}
      stance_ankle: {kp: 34.458528175800424, kd: 0.3647564250849161}
      swing_ankle: {kp: 6.826980328903714, kd: 0.4497719452236018}
      hip_adduction: {kp: 15.532826873503387, kd: 1.061479394712854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02899921543754234, phi_a_st: -0.1940667450450469, dphi_b: -0.026827295055336677, dphi_k_st: 0.06885589286233831, dphi_k_sw: -0.02009918166276051, dphi_a_st: -0.0013191620261893493, bias: -0.48859703628209744}
      inter_leg: {phi_t_st: -0.030421918720872396, phi_il: -0.0008407356489306341, phi_k_st: 0.05338283451296946, phi_k_sw: -0.18997945705518687, phi_a_st: 0.055250292484141414, dphi_il: -0.17537544781567407, bias: 0.5288170502872214}
      stance_knee: {phi_k_st: -0.005201771770804515, dphi_k_st: 0.1030660216472022, bias: 0.08987845871894636}
      swing_knee: {phi_k_sw: 0.07847010265594861, dphi_k_sw: 0.021991744655238232, bias: -0.12208404024516599}
      stance_ankle: {phi_b: -0.037625909183940175, phi_k_st: 0.014209970264881445, phi_a_st: 0.03608699463080339, phi_a_sw: 0.11201267638443069, dphi_t_st: -0.04697313834855478, dphi_il: -0.018559727070565447, dphi_k_st: 0.014824330455964475, dphi_a_st: 0.025927366433107245, dphi_a_sw: 0.00594872936857291, bias: -0.5848438521396776}
      swing_ankle: {phi_a_sw: -0.07436129939002241, dphi_a_sw: -0.07169082963958688, bias: 0.07654105946013104}
      hip_adduction: {phi_a_st: 0.14723284097800224, dphi_a_st: 0.04941540944247039, phi_roll: -0.006876816060355617, phi_yaw: -0.0951670972557254, phi_add: 0.0913360211041946, dphi_roll: 0.14524567748305595, dphi_yaw: 0.07525805161579384, dphi_add: -0.1301571923773332, bias: 0.23291666429097777}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9471017720180274, inter_leg: 0.9796856333486367, stance_knee: 1.0486524582764258, swing_knee: 0.8379762947244616, stance_ankle: 1.016290628745949, swing_ankle: 0.9731900565517118, hip_adduction: 1.033685816767501}
    pd_gains:
      upper_body: {kp: 36.857870524160596, kd: 1.1279071997024415}
      inter_leg: {kp: 28.057300870583607, kd: 0.21254920817677952}
      stance_knee: {kp: 39.6520352913404, kd: 1.281743125393877}
      swing_knee: {kp: 2.7498976166273295, kd: 0.08379644763372379}
      stance_ankle: {kp: 34.46006203746401, kd: 0.3614325530291638}
      swing_ankle: {kp: 6.810994841404672, kd: 0.45745335782181945}
      hip_adduction: {kp: 15.545300738132154, kd: 1.0300206984113498}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04048125623670394, phi_a_st: -0.19869717537137496, dphi_b: -0.029020989155778873, dphi_k_st: 0.09770898682362955, dphi_k_sw: -0.03698872510641153, dphi_a_st: -0.002086227331589122, bias: -0.46807924255804245}
      inter_leg: {phi_t_st: -0.03515241745278762, phi_il: 0.027032052475339907, phi_k_st: 0.039708339618997696, phi_k_sw: -0.20053851710009035, phi_a_st: 0.045539226261066344, dphi_il: -0.18865122604178716, bias: 0.5345680256449971}
      stance_knee: {phi_k_st: 0.009687751122599522, dphi_k_st: 0.056907485420767207, bias: 0.08637624754472348}
      swing_knee: {phi_k_sw: 0.06928354941459984, dphi_k_sw: 0.02470521051343323, bias: -0.15628558512906365}
      stance_ankle: {phi_b: -0.0651127082088954, phi_k_st: 0.014584230773196667, phi_a_st: 0.04541682604629636, phi_a_sw: 0.12899848427228722, dphi_t_st: -0.059473897338613815, dphi_il: -0.02143977658109795, dphi_k_st: 0.03138744112561082, dphi_a_st: -0.0007329744572329667, dphi_a_sw: -0.001610413872769415, bias: -0.5753461417249564}
      swing_ankle: {phi_a_sw: 0.056790333817002846, dphi_a_sw: -0.10088704520953726, bias: 0.08481716993746356}
      hip_adduction: {phi_a_st: 0.17174354740904943, dphi_a_st: 0.02990418139169987, phi_roll: 0.040932883482196016, phi_yaw: -0.09342742989599075, phi_add: 0.09468916591119897, dphi_roll: 0.1519518880902556, dphi_yaw: 0.020026660428143356, dphi_add: -0.1188865602664797, bias: 0.24199730430081318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9321848226855842, inter_leg: 1.0206346213008144, stance_knee: 1.0525836673089768, swing_knee: 0.8578120367303007, stance_ankle: 1.0315725312606918, swing_ankle: 0.9888865835296273, hip_adduction: 0.9680864519347273}
    pd_gains:
      upper_body: {kp: 36.906058960295866, kd: 1.1316749179243006}
      inter_leg: {kp: 28.055551860356974, kd: 0.2068358931581431}
      stance_knee: {kp: 39.65371463430098, kd: 1.3083708367739741}
      swing_knee: {kp: 2.7334484883095866, kd: 0.07470609621549539}
      stance_ankle: {kp: 34.4665890280617, kd: 0.3774262392217391}
      swing_ankle: {kp: 6.7809423867850365, kd: 0.4601269750442916}
      hip_adduction: {kp: 15.504174366547533, kd: 1.0358779711960446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049481982358426414, phi_a_st: -0.2149955825938046, dphi_b: -0.030264433236483326, dphi_k_st: 0.04759996019197368, dphi_k_sw: -0.02363812763611022, dphi_a_st: 0.001444594788147813, bias: -0.46362054831513216}
      inter_leg: {phi_t_st: -0.024583944288175563, phi_il: 0.04827130149484157, phi_k_st: 0.06252975665504235, phi_k_sw: -0.20832682819996734, phi_a_st: 0.06569087761344848, dphi_il: -0.20852637994634848, bias: 0.5320356757818554}
      stance_knee: {phi_k_st: -0.012013830160033179, dphi_k_st: 0.08049448984192634, bias: 0.10392481918211327}
      swing_knee: {phi_k_sw: 0.08330103265786142, dphi_k_sw: 0.035532453817984005, bias: -0.12131521999861182}
      stance_ankle: {phi_b: -0.033113560363311645, phi_k_st: 0.0357146375659459, phi_a_st: 0.05686914443265928, phi_a_sw: 0.11633003665648847, dphi_t_st: -0.05932209223302541, dphi_il: -0.016835044145062174, dphi_k_st: 0.018076161657817925, dphi_a_st: -0.00042482513605555765, dphi_a_sw: 0.012869401495889821, bias: -0.5953978934574219}
      swing_ankle: {phi_a_sw: 0.0370736302929155, dphi_a_sw: -0.06966178192029804, bias: 0.06599837588310775}
      hip_adduction: {phi_a_st: 0.20066804065160168, dphi_a_st: 0.042142168041421055, phi_roll: 0.0033229496498594947, phi_yaw: -0.10172004771295831, phi_add: 0.06697451434096902, dphi_roll: 0.15259665921249835, dphi_yaw: 0.015996081599352445, dphi_add: -0.13296495277270962, bias: 0.23800474594800677}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9171635738069897, inter_leg: 0.9719345532392574, stance_knee: 1.0614921613226047, swing_knee: 0.8180987780669619, stance_ankle: 1.0335399501164069, swing_ankle: 0.9849606323110303, hip_adduction: 0.9778299250827237}
    pd_gains:
      upper_body: {kp: 36.87287279839096, kd: 1.1370330898829963}
      inter_leg: {kp: 28.034334964599363, kd: 0.21121321004815655}
      stance_knee: {kp: 39.638469133165685, kd: 1.3107142946993509}
      swing_knee: {kp: 2.7351739135573054, kd: 0.0700219941680207}
      stance_ankle: {kp: 34.477734914235704, kd: 0.3609507675328607}
      swing_ankle: {kp: 6.801564732360889, kd: 0.4544798998803683}
      hip_adduction: {kp: 15.542194207641032, kd: 1.047519757450672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.034848864407202924, phi_a_st: -0.21064647886002805, dphi_b: -0.0032871863116944434, dphi_k_st: 0.04851632039230522, dphi_k_sw: -0.053100900997163206, dphi_a_st: -0.008626746973453545, bias: -0.4823187379740283}
      inter_leg: {phi_t_st: -0.033108231798719544, phi_il: 0.014672655160161556, phi_k_st: 0.058247922481325196, phi_k_sw: -0.19660706630476182, phi_a_st: 0.06164877206758561, dphi_il: -0.19588464048910637, bias: 0.5212859338749267}
      stance_knee: {phi_k_st: -0.017050595168188278, dphi_k_st: 0.08583497211888953, bias: 0.06341250660510356}
      swing_knee: {phi_k_sw: 0.06813230868252798, dphi_k_sw: -0.00907589906176617, bias: -0.11538735889506913}
      stance_ankle: {phi_b: -0.03528351867442694, phi_k_st: 0.029513450841070092, phi_a_st: 0.042390243398012305, phi_a_sw: 0.09714756290134631, dphi_t_st: -0.047106909326992304, dphi_il: -0.014883283314798705, dphi_k_st: 0.04150132121712248, dphi_a_st: -0.031092322688383127, dphi_a_sw: 0.006658177256015783, bias: -0.5480578747753789}
      swing_ankle: {phi_a_sw: 0.04725226821571189, dphi_a_sw: -0.08142683758137224, bias: 0.07539343629967853}
      hip_adduction: {phi_a_st: 0.16471615766353678, dphi_a_st: 0.0018221431713518147, phi_roll: -0.013951347328341126, phi_yaw: -0.09463737764644471, phi_add: 0.08368868434807859, dphi_roll: 0.16936166135889333, dphi_yaw: 0.025433024032627843, dphi_add: -0.12793574098943006, bias: 0.2216198701303744}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168562751952479, inter_leg: 0.9792744139230173, stance_knee: 1.0517598364970193, swing_knee: 0.8314835136306717, stance_ankle: 1.0318434719016194, swing_ankle: 0.9827565129131204, hip_adduction: 1.0290838215462266}
    pd_gains:
      upper_body: {kp: 36.86617396443128, kd: 1.092348874282929}
      inter_leg: {kp: 28.06406088496577, kd: 0.19842956093765565}
      stance_knee: {kp: 39.642121612255295, kd: 1.3174634450574518}
      swing_knee: {kp: 2.7285009833981064, kd: 0.06436106217617957}
      stance_ankle: {kp: 34.485049466052665, kd: 0.38538801493364677}
      swing_ankle: {kp: 6.759543896055277, kd: 0.46673690194830064}
      hip_adduction: {kp: 15.53785276483361, kd: 1.0250544973985756}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03607652512654434, phi_a_st: -0.19116876815808592, dphi_b: -0.018574918987434887, dphi_k_st: 0.09492205727682965, dphi_k_sw: -0.03182306990699413, dphi_a_st: 0.021379253708992747, bias: -0.4748270092556139}
      inter_leg: {phi_t_st: -0.03073968395451768, phi_il: -0.022253516308245666, phi_k_st: 0.05747155683650254, phi_k_sw: -0.20816233293545375, phi_a_st: 0.08028313820136873, dphi_il: -0.18730752042716087, bias: 0.5260852831074891}
      stance_knee: {phi_k_st: 0.008219727500190812, dphi_k_st: 0.07136544266388667, bias: 0.08108314586389531}
      swing_knee: {phi_k_sw: 0.08595944343767097, dphi_k_sw: 0.040542121620462085, bias: -0.14490435987887748}
      stance_ankle: {phi_b: -0.03088385922590915, phi_k_st: 0.04275945888901813, phi_a_st: 0.05858548189597286, phi_a_sw: 0.09042734216227159, dphi_t_st: -0.055748506579534174, dphi_il: -0.01895531499155945, dphi_k_st: 0.021064836316400402, dphi_a_st: 0.005669190305940706, dphi_a_sw: -0.007152256675499931, bias: -0.540118784112973}
      swing_ankle: {phi_a_sw: 0.0578072435727365, dphi_a_sw: -0.1123185517744958, bias: 0.07567459250052888}
      hip_adduction: {phi_a_st: 0.17336601440006205, dphi_a_st: 0.03930511279576907, phi_roll: 0.024130465271251053, phi_yaw: -0.11120985246145887, phi_add: 0.10556486548333828, dphi_roll: 0.14315108823554784, dphi_yaw: 0.02357378873566275, dphi_add: -0.12561393212130448, bias: 0.2350858338853932}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9552325998742263, inter_leg: 0.9672651198951493, stance_knee: 1.0702843391513346, swing_knee: 0.868321771826754, stance_ankle: 1.0244044694000516, swing_ankle: 0.98374361103148, hip_adduction: 1.0016952027834671}
    pd_gains:
      upper_body: {kp: 36.94087242345587, kd: 1.1257787794472482}
      inter_leg: {kp: 28.0574294050507, kd: 0.21358996630729318}
      stance_knee: {kp: 39.63458488000574, kd: 1.2683111624342152}
      swing_knee: {kp: 2.7456262928269584, kd: 0.07635748305281587}
      stance_ankle: {kp: 34.46213206869565, kd: 0.36304615769529824}
      swing_ankle: {kp: 6.813398268219621, kd: 0.4615778985974272}
      hip_adduction: {kp: 15.522631852965842, kd: 1.0242005036194712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02224147099219222, phi_a_st: -0.22437226494084261, dphi_b: -0.05714417466843998, dphi_k_st: 0.06682803756997836, dphi_k_sw: -0.02870747569488089, dphi_a_st: 0.01730692652844761, bias: -0.46067252300754996}
      inter_leg: {phi_t_st: -0.02872526985892877, phi_il: 0.028034781568276913, phi_k_st: 0.08434071152011213, phi_k_sw: -0.2102232321472529, phi_a_st: 0.04316056667931833, dphi_il: -0.17218493433012008, bias: 0.5338145927753211}
      stance_knee: {phi_k_st: -0.015623466960321405, dphi_k_st: 0.1077441564691341, bias: 0.0841312670996463}
      swing_knee: {phi_k_sw: 0.0945765933165414, dphi_k_sw: 0.037747208727446496, bias: -0.12054989142067055}
      stance_ankle: {phi_b: -0.08377951350670068, phi_k_st: 0.014223500889476912, phi_a_st: 0.04556128273028036, phi_a_sw: 0.12248811797433877, dphi_t_st: -0.05631342889321824, dphi_il: -0.018268319841297995, dphi_k_st: 0.03821040582864863, dphi_a_st: -0.011380622795980976, dphi_a_sw: 0.025336586092820683, bias: -0.5671000847141653}
      swing_ankle: {phi_a_sw: 0.04011460659650831, dphi_a_sw: -0.07224961766305463, bias: 0.04813483166887671}
      hip_adduction: {phi_a_st: 0.16857282203393345, dphi_a_st: 0.057990001519700664, phi_roll: -0.035627013688165336, phi_yaw: -0.08029140148244454, phi_add: 0.1060660675542854, dphi_roll: 0.16354835738857892, dphi_yaw: 0.021361051719418118, dphi_add: -0.11810552937104331, bias: 0.24574964010115158}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8991236772404805, inter_leg: 0.9649928264731368, stance_knee: 1.0587285613582496, swing_knee: 0.8512797914553092, stance_ankle: 1.0628099460815505, swing_ankle: 0.9706401036920445, hip_adduction: 0.9689020687209771}
    pd_gains:
      upper_body: {kp: 36.85623985712024, kd: 1.140820062689317}
      inter_leg: {kp: 28.068889883376876, kd: 0.19441729859845416}
      stance_knee: {kp: 39.63417321201613, kd: 1.2926237394148017}
      swing_knee: {kp: 2.7782972866536033, kd: 0.07900170454321678}
      stance_ankle: {kp: 34.449340455703435, kd: 0.3660690018719377}
      swing_ankle: {kp: 6.7882685750780185, kd: 0.4520046972336121}
      hip_adduction: {kp: 15.508830085939795, kd: 1.0365444052839778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03837167296191365, phi_a_st: -0.2165273646908888, dphi_b: 4.7476615419180315e-05, dphi_k_st: 0.07151865526462511, dphi_k_sw: -0.035321624827052554, dphi_a_st: 0.01833469971063146, bias: -0.4674609550537907}
      inter_leg: {phi_t_st: -0.03624962095570559, phi_il: 0.006370500087195637, phi_k_st: 0.049186976155100474, phi_k_sw: -0.20983955772250132, phi_a_st: 0.05583370324139875, dphi_il: -0.19611314268894042, bias: 0.5429003545176662}
      stance_knee: {phi_k_st: -0.015444543173477704, dphi_k_st: 0.09946491436739024, bias: 0.08759464188095158}
      swing_knee: {phi_k_sw: 0.07981464973598344, dphi_k_sw: 0.02072078148343788, bias: -0.12799180929177129}
      stance_ankle: {phi_b: -0.04647678300353699, phi_k_st: 0.007798255193073844, phi_a_st: 0.031005695861472206, phi_a_sw: 0.1243800839611699, dphi_t_st: -0.05316737298289447, dphi_il: -0.018816346626001783, dphi_k_st: 0.042069404314071954, dphi_a_st: -0.017065548957352412, dphi_a_sw: -0.002354695710127216, bias: -0.5587881138375709}
      swing_ankle: {phi_a_sw: 0.03826673319722026, dphi_a_sw: -0.07788733399045496, bias: 0.07567362521841675}
      hip_adduction: {phi_a_st: 0.1599889100500388, dphi_a_st: 0.030366453669525784, phi_roll: -0.005305688584628706, phi_yaw: -0.09521783446467146, phi_add: 0.11460258628663515, dphi_roll: 0.12177732463342776, dphi_yaw: 0.02428211579664602, dphi_add: -0.08691469837893967, bias: 0.2563117336352862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463387870897915, inter_leg: 0.9696696830507858, stance_knee: 1.0526922939331573, swing_knee: 0.8624672151723134, stance_ankle: 1.0214016201553124, swing_ankle: 0.9500666571553628, hip_adduction: 1.0024856994257207}
    pd_gains:
      upper_body: {kp: 36.93993176632659, kd: 1.0952615079416554}
      inter_leg: {kp: 28.047061574213362, kd: 0.1776624798544921}
      stance_knee: {kp: 39.67166936674299, kd: 1.270265856523328}
      swing_knee: {kp: 2.751625399683505, kd: 0.07743923008773705}
      stance_ankle: {kp: 34.45895543038784, kd: 0.36362230152463937}
      swing_ankle: {kp: 6.811421073056115, kd: 0.460951719924625}
      hip_adduction: {kp: 15.51542952256162, kd: 1.038316244931942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03752752607529989, phi_a_st: -0.192614067187841, dphi_b: -0.0208594665874516, dphi_k_st: 0.06558122910086012, dphi_k_sw: -0.03221069149460401, dphi_a_st: 0.020722820183019512, bias: -0.45685601810408877}
      inter_leg: {phi_t_st: -0.034442751040423575, phi_il: 0.029012908322531984, phi_k_st: 0.03460049298179155, phi_k_sw: -0.21426975129353262, phi_a_st: 0.04013527747178749, dphi_il: -0.1756675122232781, bias: 0.5295021365552444}
      stance_knee: {phi_k_st: -0.020922528478990055, dphi_k_st: 0.104826292995059, bias: 0.06977167902275665}
      swing_knee: {phi_k_sw: 0.09615638378727646, dphi_k_sw: 0.042994145683016925, bias: -0.1181449862569284}
      stance_ankle: {phi_b: -0.07136061600127733, phi_k_st: 0.025281812829027348, phi_a_st: 0.04312989161655127, phi_a_sw: 0.12237326312030336, dphi_t_st: -0.061459520779874245, dphi_il: -0.016762018878534787, dphi_k_st: 0.03979689183133882, dphi_a_st: 0.009914561535381896, dphi_a_sw: 0.014220173216550308, bias: -0.5606984685056691}
      swing_ankle: {phi_a_sw: 0.04686608290608888, dphi_a_sw: -0.08686746224715858, bias: 0.0778417903348125}
      hip_adduction: {phi_a_st: 0.16395922306826496, dphi_a_st: 0.03550425662103684, phi_roll: 0.035865359587676435, phi_yaw: -0.08662671706529092, phi_add: 0.1009111976096788, dphi_roll: 0.14966675753757916, dphi_yaw: 0.015970191184188975, dphi_add: -0.14964135251021565, bias: 0.24896123395328748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9362440320159379, inter_leg: 0.9560465497050695, stance_knee: 1.033272304741596, swing_knee: 0.8412941387696797, stance_ankle: 1.0497285170779544, swing_ankle: 0.9651427367526773, hip_adduction: 0.9756527583186052}
    pd_gains:
      upper_body: {kp: 36.85740584095857, kd: 1.1303551600573203}
      inter_leg: {kp: 28.059576495492117, kd: 0.22276320035313124}
      stance_knee: {kp: 39.63235032555202, kd: 1.3002412603877513}
      swing_knee: {kp: 2.7436983011485494, kd: 0.06884956497115041}
      stance_ankle: {kp: 34.45550099838853, kd: 0.3646220629497804}
      swing_ankle: {kp: 6.763702712566949, kd: 0.4511280139121116}
      hip_adduction: {kp: 15.541293443980233, kd: 1.0498682010772287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046458085312117384, phi_a_st: -0.20272124887411175, dphi_b: -0.025444752146372204, dphi_k_st: 0.04738486610855904, dphi_k_sw: -0.028659316380185585, dphi_a_st: -0.005456701147477877, bias: -0.48807203885483397}
      inter_leg: {phi_t_st: -0.015485685669156812, phi_il: 0.0016920479810931285, phi_k_st: 0.0784937386173408, phi_k_sw: -0.1860455681847474, phi_a_st: 0.0636390292458154, dphi_il: -0.183378674257974, bias: 0.5392004343985914}
      stance_knee: {phi_k_st: -0.011355676538247244, dphi_k_st: 0.08312113752831804, bias: 0.07196322768071162}
      swing_knee: {phi_k_sw: 0.08935215912072744, dphi_k_sw: 0.02705749135784182, bias: -0.12528004215317107}
      stance_ankle: {phi_b: -0.05434079536827291, phi_k_st: 0.02877370261665295, phi_a_st: 0.041893006157030635, phi_a_sw: 0.12618971223843684, dphi_t_st: -0.043558770619076495, dphi_il: -0.010618035580159994, dphi_k_st: 0.02478576472068264, dphi_a_st: -0.023393170981592184, dphi_a_sw: -0.010629934111865386, bias: -0.5669931416190871}
      swing_ankle: {phi_a_sw: 0.032472021047225706, dphi_a_sw: -0.10270175503873198, bias: 0.07721222629185405}
      hip_adduction: {phi_a_st: 0.15648663520090952, dphi_a_st: 0.05119786872105257, phi_roll: -0.01310771972819142, phi_yaw: -0.1044577872446926, phi_add: 0.10344380784055554, dphi_roll: 0.12242559247940939, dphi_yaw: 0.021386569455885122, dphi_add: -0.1302109279819369, bias: 0.2408724436978513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9140831895701096, inter_leg: 0.9731806402022095, stance_knee: 1.0563042104524838, swing_knee: 0.852392088594438, stance_ankle: 1.0341301672190844, swing_ankle: 0.9718168465215159, hip_adduction: 0.9965878366995998}
    pd_gains:
      upper_body: {kp: 36.85983032049004, kd: 1.1235235927583564}
      inter_leg: {kp: 28.054441522662916, kd: 0.20200472304799802}
      stance_knee: {kp: 39.66808321391068, kd: 1.2879245708674636}
      swing_knee: {kp: 2.7639912040361714, kd: 0.0904688610496078}
      stance_ankle: {kp: 34.43944084086952, kd: 0.38115955033982846}
      swing_ankle: {kp: 6.807942843956066, kd: 0.4487911157070348}
      hip_adduction: {kp: 15.547158720706303, kd: 1.0386167974144551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03856369750127459, phi_a_st: -0.2244192969449444, dphi_b: -0.012183165056471823, dphi_k_st: 0.053988164251654654, dphi_k_sw: -0.014986277144559353, dphi_a_st: 0.008713898090170487, bias: -0.4590466998813543}
      inter_leg: {phi_t_st: -0.03513402876423482, phi_il: 0.032693905070849134, phi_k_st: 0.04730263496882671, phi_k_sw: -0.19987365753941091, phi_a_st: 0.053175068737142846, dphi_il: -0.1899321470102024, bias: 0.536048988402513}
      stance_knee: {phi_k_st: 0.001976406153567089, dphi_k_st: 0.08029695274435893, bias: 0.10078029989882895}
      swing_knee: {phi_k_sw: 0.03970535663044117, dphi_k_sw: 0.04412013375992592, bias: -0.16373202125659764}
      stance_ankle: {phi_b: -0.05176583883006547, phi_k_st: 0.006408851718817732, phi_a_st: 0.05016254635350361, phi_a_sw: 0.12101701746067622, dphi_t_st: -0.07352590218987562, dphi_il: -0.012574181681029946, dphi_k_st: -0.004546782908112858, dphi_a_st: 0.01321773949620876, dphi_a_sw: 0.0009150633406874789, bias: -0.5675854694797028}
      swing_ankle: {phi_a_sw: 0.03087257073169289, dphi_a_sw: -0.09857067366047817, bias: 0.0785765920125693}
      hip_adduction: {phi_a_st: 0.1589509271855541, dphi_a_st: 0.049446341456930616, phi_roll: 0.044758096476410304, phi_yaw: -0.10103079365508283, phi_add: 0.11673980139259038, dphi_roll: 0.15373081586218032, dphi_yaw: 0.06052890704403705, dphi_add: -0.13027094909832238, bias: 0.23121531419756433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350524969574097, inter_leg: 1.0170247976642681, stance_knee: 1.040739766148543, swing_knee: 0.8460386573456805, stance_ankle: 1.0317446828412618, swing_ankle: 0.9659610753020683, hip_adduction: 0.9593947832826037}
    pd_gains:
      upper_body: {kp: 36.870870069361835, kd: 1.1316998302377412}
      inter_leg: {kp: 28.066834203215794, kd: 0.21351206850980975}
      stance_knee: {kp: 39.66874199016309, kd: 1.2836730407387142}
      swing_knee: {kp: 2.759425603853973, kd: 0.08142492278313436}
      stance_ankle: {kp: 34.45710728953536, kd: 0.35607316184362037}
      swing_ankle: {kp: 6.808909923379721, kd: 0.464038128624793}
      hip_adduction: {kp: 15.496838869444241, kd: 1.0294774522974648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04080646553085142, phi_a_st: -0.1911715681249618, dphi_b: -0.03401904511720718, dphi_k_st: 0.04656816082556715, dphi_k_sw: -0.026851002789184716, dphi_a_st: 0.01641092409778175, bias: -0.48342335918960894}
      inter_leg: {phi_t_st: -0.023189494976775964, phi_il: 0.027794433948726733, phi_k_st: 0.06815485774416191, phi_k_sw: -0.20028127627951825, phi_a_st: 0.06382648973072574, dphi_il: -0.19479634982962848, bias: 0.5379327932322854}
      stance_knee: {phi_k_st: -0.001978623354411891, dphi_k_st: 0.0757624648958405, bias: 0.09696806793875576}
      swing_knee: {phi_k_sw: 0.07308002707910523, dphi_k_sw: 0.02882422175444193, bias: -0.11231768752931223}
      stance_ankle: {phi_b: -0.0525656324569404, phi_k_st: 0.012728751151909315, phi_a_st: 0.05554213680080147, phi_a_sw: 0.12505066695253134, dphi_t_st: -0.0615546732715908, dphi_il: -0.01774382623545851, dphi_k_st: 0.021609071097212097, dphi_a_st: 0.0010729910037605666, dphi_a_sw: -0.005352416899522612, bias: -0.5717038771877312}
      swing_ankle: {phi_a_sw: -0.007475431610627812, dphi_a_sw: -0.1005460773144818, bias: 0.06885315972109572}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: 0.04070417718163777, phi_yaw: -0.09544862846142804, phi_add: 0.0996258173445534, dphi_roll: 0.16495808111705937, dphi_yaw: 0.01518400089085876, dphi_add: -0.1165702985773731, bias: 0.25305051458783023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358994354954973, inter_leg: 0.9702098034467839, stance_knee: 1.0419908648473049, swing_knee: 0.8339876323462203, stance_ankle: 1.0375656493939927, swing_ankle: 0.9730398426639103, hip_adduction: 0.9822875145028074}
    pd_gains:
      upper_body: {kp: 36.891432261053616, kd: 1.1445993285819132}
      inter_leg: {kp: 28.03255555188627, kd: 0.2056886781033223}
      stance_knee: {kp: 39.66528796349389, kd: 1.273686303377899}
      swing_knee: {kp: 2.7379288737979275, kd: 0.07291581788052662}
      stance_ankle: {kp: 34.46511682276991, kd: 0.3624107940058646}
      swing_ankle: {kp: 6.8143123083890815, kd: 0.46520249693339444}
      hip_adduction: {kp: 15.511353683457978, kd: 1.0394179220420907}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04311257104271452, phi_a_st: -0.22352027389844428, dphi_b: -0.01713715915987656, dphi_k_st: 0.07639634035725723, dphi_k_sw: -0.046966250967663416, dphi_a_st: 0.007117948316608366, bias: -0.4818843142162154}
      inter_leg: {phi_t_st: -0.03724845463857214, phi_il: -0.013939135934690445, phi_k_st: 0.05541191496510473, phi_k_sw: -0.17305040097322125, phi_a_st: 0.05955569416599383, dphi_il: -0.19072319215568062, bias: 0.5424453564481052}
      stance_knee: {phi_k_st: 0.0005199390497990153, dphi_k_st: 0.08177344097828221, bias: 0.10587355637369182}
      swing_knee: {phi_k_sw: 0.0753518912818455, dphi_k_sw: 0.03855532664518292, bias: -0.115212093448689}
      stance_ankle: {phi_b: -0.03305844197303699, phi_k_st: 0.009176043861415685, phi_a_st: 0.06633300367622849, phi_a_sw: 0.11445130556489101, dphi_t_st: -0.08656081538255439, dphi_il: -0.02040315912584826, dphi_k_st: 0.03171771205069193, dphi_a_st: 0.01113286822491856, dphi_a_sw: -4.868560658315667e-05, bias: -0.5820131928425757}
      swing_ankle: {phi_a_sw: 0.05079789835380314, dphi_a_sw: -0.07124480606517444, bias: 0.10179615360773213}
      hip_adduction: {phi_a_st: 0.17690856305327585, dphi_a_st: 0.03901915374831538, phi_roll: -0.012594564698610311, phi_yaw: -0.10427438247391728, phi_add: 0.11153766052771355, dphi_roll: 0.15590095031630005, dphi_yaw: 0.05799502393797919, dphi_add: -0.1219407117163883, bias: 0.22263862800185688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324192978240798, inter_leg: 0.9678823655281865, stance_knee: 1.0408716793899646, swing_knee: 0.8496322526246327, stance_ankle: 1.0581416895356917, swing_ankle: 0.9626353687721303, hip_adduction: 0.9758123808163753}
    pd_gains:
      upper_body: {kp: 36.868768281675614, kd: 1.1357297390017107}
      inter_leg: {kp: 28.029495300008428, kd: 0.21232372351833864}
      stance_knee: {kp: 39.653687166312025, kd: 1.319181704284675}
      swing_knee: {kp: 2.735830845631919, kd: 0.07152899373065018}
      stance_ankle: {kp: 34.469502819133254, kd: 0.35489389760502105}
      swing_ankle: {kp: 6.8143710601726735, kd: 0.47155652679042903}
      hip_adduction: {kp: 15.533041245254564, kd: 1.0391871206508156}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03551010451057747, phi_a_st: -0.18462886482218568, dphi_b: -0.03404914303410237, dphi_k_st: 0.04853887970655895, dphi_k_sw: -0.040109310591605406, dphi_a_st: 0.004683114672428461, bias: -0.46419446099469}
      inter_leg: {phi_t_st: -0.037003130445062885, phi_il: -0.005704585222549158, phi_k_st: 0.0640783452213835, phi_k_sw: -0.21024564616923744, phi_a_st: 0.05070886311811272, dphi_il: -0.18641373300326836, bias: 0.5315172698741241}
      stance_knee: {phi_k_st: -0.01768035043165397, dphi_k_st: 0.07965056736214958, bias: 0.08457721642293624}
      swing_knee: {phi_k_sw: 0.07588839116264164, dphi_k_sw: 0.026402420307914926, bias: -0.12792097902931387}
      stance_ankle: {phi_b: -0.03325795919297321, phi_k_st: 0.020109337887693163, phi_a_st: 0.050260694348172874, phi_a_sw: 0.08754036545941346, dphi_t_st: -0.06862102562451795, dphi_il: -0.012542643498038058, dphi_k_st: 0.04198992601454459, dphi_a_st: 0.005365361439311183, dphi_a_sw: -0.0017190856870961694, bias: -0.5497713871640252}
      swing_ankle: {phi_a_sw: -0.05625442345130462, dphi_a_sw: -0.06109792783673081, bias: 0.0889272875832713}
      hip_adduction: {phi_a_st: 0.1776538542951275, dphi_a_st: 0.01082068861970259, phi_roll: -0.005258767885731125, phi_yaw: -0.09852803216447453, phi_add: 0.08461680514989905, dphi_roll: 0.15588352943409822, dphi_yaw: 0.016335868874355838, dphi_add: -0.13078466898227, bias: 0.2370477940340748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936317859430047, inter_leg: 0.9750173310222924, stance_knee: 0.9824971595144241, swing_knee: 0.8430323675222228, stance_ankle: 1.0256916132874978, swing_ankle: 0.985334962524313, hip_adduction: 1.008811467244126}
    pd_gains:
      upper_body: {kp: 36.859004780574026, kd: 1.1279186693143903}
      inter_leg: {kp: 28.06729530045854, kd: 0.20991350973957137}
      stance_knee: {kp: 39.66590967452169, kd: 1.2876318566738423}
      swing_knee: {kp: 2.757550003023702, kd: 0.07676651998913415}
      stance_ankle: {kp: 34.485377102733445, kd: 0.3874810237077831}
      swing_ankle: {kp: 6.818105400028694, kd: 0.45969809405124196}
      hip_adduction: {kp: 15.538214638938292, kd: 1.029205111216406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05799850781401788, phi_a_st: -0.18345388309505198, dphi_b: -0.02252311610681692, dphi_k_st: 0.09239081047644855, dphi_k_sw: -0.0401129699646315, dphi_a_st: 0.003779999632782558, bias: -0.47043838096319707}
      inter_leg: {phi_t_st: -0.03195580840444848, phi_il: -0.020552277420746515, phi_k_st: 0.07292276796541991, phi_k_sw: -0.17863375206065, phi_a_st: 0.047427373800101556, dphi_il: -0.2066659170884193, bias: 0.5281636422848217}
      stance_knee: {phi_k_st: -0.013230464871730036, dphi_k_st: 0.058766151009363124, bias: 0.08928483275050211}
      swing_knee: {phi_k_sw: 0.07205501052255392, dphi_k_sw: 0.0392124893547059, bias: -0.1604610328391011}
      stance_ankle: {phi_b: -0.04921777069721153, phi_k_st: 0.02381983551419581, phi_a_st: 0.0387357355852278, phi_a_sw: 0.09726266220756512, dphi_t_st: -0.04900370461394807, dphi_il: -0.007387822372875646, dphi_k_st: 0.04185162684247066, dphi_a_st: -0.013219646743593012, dphi_a_sw: -0.0034400783572862536, bias: -0.569622437563268}
      swing_ankle: {phi_a_sw: 0.03702722629891476, dphi_a_sw: -0.09417828545368688, bias: 0.10599664741035772}
      hip_adduction: {phi_a_st: 0.17482190631471295, dphi_a_st: 0.025033397080907197, phi_roll: -0.016770358418829692, phi_yaw: -0.09455870090152503, phi_add: 0.09587975519368308, dphi_roll: 0.14457128384539975, dphi_yaw: 0.002033905325450604, dphi_add: -0.11930155529026437, bias: 0.2217271086875581}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404118093656322, inter_leg: 1.0077342602208306, stance_knee: 1.0335522458610062, swing_knee: 0.8580236328899302, stance_ankle: 1.0130002373356062, swing_ankle: 1.0093770225665957, hip_adduction: 0.9733928839457026}
    pd_gains:
      upper_body: {kp: 36.884834272062264, kd: 1.0982590409579267}
      inter_leg: {kp: 28.050600348546315, kd: 0.21409333665524022}
      stance_knee: {kp: 39.66714509638678, kd: 1.2789712546564584}
      swing_knee: {kp: 2.7448447946467205, kd: 0.08768912698977469}
      stance_ankle: {kp: 34.44548178491395, kd: 0.35582737330007363}
      swing_ankle: {kp: 6.801284024146009, kd: 0.4490210596991358}
      hip_adduction: {kp: 15.511139399211919, kd: 1.0300255852247115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04190734072612579, phi_a_st: -0.2124867773282752, dphi_b: -0.020763599881745455, dphi_k_st: 0.07699491956168858, dphi_k_sw: -0.021687741424288788, dphi_a_st: 0.023450869487722466, bias: -0.44731663033145436}
      inter_leg: {phi_t_st: -0.027547658335019022, phi_il: -0.0019714131000448825, phi_k_st: 0.06908513854838629, phi_k_sw: -0.19730939189419497, phi_a_st: 0.06526057334466377, dphi_il: -0.18938438512854566, bias: 0.5478486405251844}
      stance_knee: {phi_k_st: -0.007861942671976735, dphi_k_st: 0.08491953628645732, bias: 0.07880608196526585}
      swing_knee: {phi_k_sw: 0.08392479633417611, dphi_k_sw: 0.03605588485213757, bias: -0.13354468371885966}
      stance_ankle: {phi_b: -0.05272418639596576, phi_k_st: 0.019605615741109805, phi_a_st: 0.040038601978080776, phi_a_sw: 0.1215920622401203, dphi_t_st: -0.07680276996268445, dphi_il: -0.03579491336066985, dphi_k_st: 0.02086523127022662, dphi_a_st: 0.007569377701488677, dphi_a_sw: 0.007069998942888057, bias: -0.5943373319536294}
      swing_ankle: {phi_a_sw: 0.005468431429558416, dphi_a_sw: -0.08657674362081429, bias: 0.06647333855225411}
      hip_adduction: {phi_a_st: 0.21911460927006293, dphi_a_st: 0.03528663007076448, phi_roll: -0.007519485875535508, phi_yaw: -0.11060284409870208, phi_add: 0.05872053586263742, dphi_roll: 0.1363635276659058, dphi_yaw: 0.04627568633141274, dphi_add: -0.08303821493366473, bias: 0.249196418133958}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9436625551626097, inter_leg: 0.9751174103327573, stance_knee: 1.033339044240322, swing_knee: 0.8358817522470186, stance_ankle: 1.026802900315622, swing_ankle: 0.9609288040783992, hip_adduction: 0.9768494252184281}
    pd_gains:
      upper_body: {kp: 36.881545109620674, kd: 1.1417249613542515}
      inter_leg: {kp: 28.04311578477406, kd: 0.21466518876950375}
      stance_knee: {kp: 39.622405253182734, kd: 1.282072423061287}
      swing_knee: {kp: 2.7322811095910238, kd: 0.07048375991575724}
      stance_ankle: {kp: 34.463286046735426, kd: 0.36124377640676686}
      swing_ankle: {kp: 6.7917883950565585, kd: 0.44986997292600744}
      hip_adduction: {kp: 15.518156016283823, kd: 1.0555823364245291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03232697953053086, phi_a_st: -0.21914543945071918, dphi_b: -0.02706507869165191, dphi_k_st: 0.07758797801148833, dphi_k_sw: -0.012301181329716391, dphi_a_st: 0.017477424225282107, bias: -0.47660269908837455}
      inter_leg: {phi_t_st: -0.04451721280672889, phi_il: 0.03883984434094295, phi_k_st: 0.0656824386728569, phi_k_sw: -0.19213311368103564, phi_a_st: 0.05668370434801224, dphi_il: -0.1884256595783523, bias: 0.5282930417586884}
      stance_knee: {phi_k_st: -0.0009222096989211516, dphi_k_st: 0.08516344114423413, bias: 0.09285944724864731}
      swing_knee: {phi_k_sw: 0.0838023652304638, dphi_k_sw: 0.046199402997561825, bias: -0.1040685062943346}
      stance_ankle: {phi_b: -0.036947716439392604, phi_k_st: 0.030303747785595286, phi_a_st: 0.07838507448971846, phi_a_sw: 0.12295561227609413, dphi_t_st: -0.07837628623277779, dphi_il: -0.028364181577804144, dphi_k_st: 0.028975224120001846, dphi_a_st: 0.01888942878927265, dphi_a_sw: -0.005579469132244158, bias: -0.5756226493728823}
      swing_ankle: {phi_a_sw: 0.052082229724189306, dphi_a_sw: -0.08084704960092087, bias: 0.0955239648908909}
      hip_adduction: {phi_a_st: 0.2012250420036196, dphi_a_st: 0.037556379138423295, phi_roll: -0.013273556024925724, phi_yaw: -0.1044035769680468, phi_add: 0.11126352410785816, dphi_roll: 0.16081375117390176, dphi_yaw: 0.07380198951213121, dphi_add: -0.11849262618746065, bias: 0.23869290189810788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9418038835811295, inter_leg: 0.9723930443828533, stance_knee: 1.044656735879263, swing_knee: 0.8467955731712709, stance_ankle: 1.0367028500754698, swing_ankle: 0.9708971477561716, hip_adduction: 1.022375724071639}
    pd_gains:
      upper_body: {kp: 36.86041614249505, kd: 1.1328166961908432}
      inter_leg: {kp: 28.048724770606984, kd: 0.20983071993977528}
      stance_knee: {kp: 39.64554382001075, kd: 1.2769525109546311}
      swing_knee: {kp: 2.755892673737546, kd: 0.08928239232965703}
      stance_ankle: {kp: 34.45870841755147, kd: 0.3671916722203379}
      swing_ankle: {kp: 6.826871370963331, kd: 0.4659227866192937}
      hip_adduction: {kp: 15.514911285182409, kd: 1.0435114031002504}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03660460848956489, phi_a_st: -0.1911269668761713, dphi_b: -0.027598413040556616, dphi_k_st: 0.09088647794074835, dphi_k_sw: -0.022563452723982996, dphi_a_st: 0.0013629318104095688, bias: -0.44766513097721927}
      inter_leg: {phi_t_st: -0.029991833795058074, phi_il: 0.0395944459971751, phi_k_st: 0.06966316165477435, phi_k_sw: -0.1996075827285972, phi_a_st: 0.05272885394082596, dphi_il: -0.17777125271806385, bias: 0.5430944787533112}
      stance_knee: {phi_k_st: -0.012999031140124077, dphi_k_st: 0.07451887092164505, bias: 0.07713900527823736}
      swing_knee: {phi_k_sw: 0.045164319010467635, dphi_k_sw: 0.034329780961041764, bias: -0.16144647975219403}
      stance_ankle: {phi_b: -0.055626653751051074, phi_k_st: 0.01500402782003067, phi_a_st: 0.032725359130533774, phi_a_sw: 0.12177785874382223, dphi_t_st: -0.07730185512246734, dphi_il: 0.003673842955035692, dphi_k_st: 0.024912794117000626, dphi_a_st: 0.017651856541687896, dphi_a_sw: 0.0036134915410271995, bias: -0.5754212197625209}
      swing_ankle: {phi_a_sw: 0.04291178774267671, dphi_a_sw: -0.07196005475255825, bias: 0.07524173980322242}
      hip_adduction: {phi_a_st: 0.20696508801360722, dphi_a_st: 0.03439091108571597, phi_roll: -0.00953324720607501, phi_yaw: -0.09009981835193964, phi_add: 0.1093083722863433, dphi_roll: 0.15672523959529944, dphi_yaw: 0.06519036845570773, dphi_add: -0.12713772475079507, bias: 0.24307689377771832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.939553919602465, inter_leg: 0.9808337271882303, stance_knee: 1.0558086223526602, swing_knee: 0.819494439621812, stance_ankle: 1.0244655455150045, swing_ankle: 0.9821379464155763, hip_adduction: 1.0127987152504927}
    pd_gains:
      upper_body: {kp: 36.862933219958094, kd: 1.1337471794724001}
      inter_leg: {kp: 28.07117266249037, kd: 0.2124690761315866}
      stance_knee: {kp: 39.64430325929565, kd: 1.2785978997811835}
      swing_knee: {kp: 2.7505806127254706, kd: 0.07146455101201941}
      stance_ankle: {kp: 34.46004198370567, kd: 0.3688064988065101}
      swing_ankle: {kp: 6.763299342563354, kd: 0.46266925402946085}
      hip_adduction: {kp: 15.532478977251253, kd: 1.0314306621399019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045450694084535496, phi_a_st: -0.20770342813016016, dphi_b: -0.027726037387238636, dphi_k_st: 0.11540057886650314, dphi_k_sw: -0.04872076015395924, dphi_a_st: 0.01381238072133589, bias: -0.4771280790219228}
      inter_leg: {phi_t_st: -0.03693605276485377, phi_il: -0.0013099717506864024, phi_k_st: 0.051229506396878476, phi_k_sw: -0.18959000524330658, phi_a_st: 0.0390858127006159, dphi_il: -0.19833594441912433, bias: 0.5314821360995888}
      stance_knee: {phi_k_st: -0.007896467390956034, dphi_k_st: 0.06617385138508255, bias: 0.06640866526236984}
      swing_knee: {phi_k_sw: 0.08915163723641163, dphi_k_sw: 0.040767824036834995, bias: -0.16179023494335978}
      stance_ankle: {phi_b: -0.04734580116159711, phi_k_st: 0.028135837538445403, phi_a_st: 0.043592801751232396, phi_a_sw: 0.1189022673154506, dphi_t_st: -0.05929094774579893, dphi_il: -0.028907637444617308, dphi_k_st: 0.02463996728428061, dphi_a_st: -0.009298822296682363, dphi_a_sw: -0.00844429160177401, bias: -0.5575267084394919}
      swing_ankle: {phi_a_sw: -0.05963227775863645, dphi_a_sw: -0.10699380605769625, bias: 0.07408096198258365}
      hip_adduction: {phi_a_st: 0.169320261035363, dphi_a_st: 0.018762537540135363, phi_roll: 0.02958958403631614, phi_yaw: -0.10161393361499034, phi_add: 0.10004163609737711, dphi_roll: 0.12499115172995375, dphi_yaw: 0.020948011792680535, dphi_add: -0.12636915379483013, bias: 0.23046275369321248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240611999895032, inter_leg: 0.9805671047152338, stance_knee: 1.0513617458829854, swing_knee: 0.8367477996945434, stance_ankle: 1.030292894991288, swing_ankle: 0.9743355949625483, hip_adduction: 1.029375188230019}
    pd_gains:
      upper_body: {kp: 36.860207874109314, kd: 1.1345804609326267}
      inter_leg: {kp: 28.05763639412103, kd: 0.20826854739635497}
      stance_knee: {kp: 39.66111626410896, kd: 1.3177073187975072}
      swing_knee: {kp: 2.724693889912687, kd: 0.08781310908557025}
      stance_ankle: {kp: 34.44133843328923, kd: 0.37728643717365845}
      swing_ankle: {kp: 6.759445338948338, kd: 0.45788240619074816}
      hip_adduction: {kp: 15.535715549037096, kd: 1.0282505799870711}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04975006853211154, phi_a_st: -0.1943086950980874, dphi_b: -0.01570906476317087, dphi_k_st: 0.09412656787013483, dphi_k_sw: -0.03070851376702144, dphi_a_st: 0.014213847132237754, bias: -0.45898838315669427}
      inter_leg: {phi_t_st: -0.029998052478487577, phi_il: -0.02314038122801903, phi_k_st: 0.05509055725494973, phi_k_sw: -0.18479889427694557, phi_a_st: 0.07814335246867546, dphi_il: -0.1912468117165422, bias: 0.5142232077008105}
      stance_knee: {phi_k_st: 0.00012099737999528119, dphi_k_st: 0.06060699310467007, bias: 0.07582082463409658}
      swing_knee: {phi_k_sw: 0.08936775915249669, dphi_k_sw: 0.035041444448601494, bias: -0.16070007242387901}
      stance_ankle: {phi_b: -0.030495441660775596, phi_k_st: 0.01983446099784532, phi_a_st: 0.040605572428828215, phi_a_sw: 0.09054767942050222, dphi_t_st: -0.060096134681155246, dphi_il: -0.009668566925919343, dphi_k_st: 0.01871258961327918, dphi_a_st: -0.0035647301242415076, dphi_a_sw: -0.015385518615534569, bias: -0.5641699793025725}
      swing_ankle: {phi_a_sw: 0.04019479515360375, dphi_a_sw: -0.10531598427779044, bias: 0.06977926685418255}
      hip_adduction: {phi_a_st: 0.17553256484274343, dphi_a_st: 0.027794283587092274, phi_roll: 0.025823512595321525, phi_yaw: -0.0930284776224643, phi_add: 0.11705649762406933, dphi_roll: 0.1553759218035698, dphi_yaw: 0.01820513165785098, dphi_add: -0.1347479478415593, bias: 0.2435741202778935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942459317807222, inter_leg: 1.0080376622891927, stance_knee: 0.993814596788869, swing_knee: 0.8230282067720436, stance_ankle: 1.0268600313290615, swing_ankle: 0.9896900480622759, hip_adduction: 0.9725788815287006}
    pd_gains:
      upper_body: {kp: 36.93756410883141, kd: 1.0996448948942235}
      inter_leg: {kp: 28.047533046787237, kd: 0.18276965777323964}
      stance_knee: {kp: 39.64671835913484, kd: 1.3231544852242287}
      swing_knee: {kp: 2.7498732793211604, kd: 0.07753959903401814}
      stance_ankle: {kp: 34.45382406560867, kd: 0.35972511627118453}
      swing_ankle: {kp: 6.810130122536739, kd: 0.46517511346756285}
      hip_adduction: {kp: 15.514953786628423, kd: 1.0283948707800115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038421064832149306, phi_a_st: -0.19934863324409668, dphi_b: -0.05391499444467197, dphi_k_st: 0.06897090190583953, dphi_k_sw: -0.042883804507155926, dphi_a_st: -0.001290977904455779, bias: -0.4746781007414747}
      inter_leg: {phi_t_st: -0.03094898996821382, phi_il: -0.014254566697582897, phi_k_st: 0.03530033172610644, phi_k_sw: -0.20532681864676933, phi_a_st: 0.04912722777391714, dphi_il: -0.20931509217501773, bias: 0.5312956480918508}
      stance_knee: {phi_k_st: -0.024634195498542892, dphi_k_st: 0.10021038128150322, bias: 0.07704574790961698}
      swing_knee: {phi_k_sw: 0.06649903053500704, dphi_k_sw: 0.003486971450921153, bias: -0.12469443151755567}
      stance_ankle: {phi_b: -0.02767702875160424, phi_k_st: 0.02409650555269586, phi_a_st: 0.05484575886789355, phi_a_sw: 0.08139954443439841, dphi_t_st: -0.06137436121462237, dphi_il: -0.016682217493417147, dphi_k_st: 0.01820075541570902, dphi_a_st: -0.0029851510318194057, dphi_a_sw: -0.012847421683907607, bias: -0.5675297839133837}
      swing_ankle: {phi_a_sw: -0.07620782893196454, dphi_a_sw: -0.08592520540377477, bias: 0.0551135611692903}
      hip_adduction: {phi_a_st: 0.20738796546223048, dphi_a_st: 0.0528422246693922, phi_roll: -0.03460767561477613, phi_yaw: -0.0938298245612977, phi_add: 0.08657867277630202, dphi_roll: 0.14636826773663272, dphi_yaw: 0.020869782324324175, dphi_add: -0.12594595514623919, bias: 0.252042176344931}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934503473441259, inter_leg: 0.9775167062899902, stance_knee: 1.0535636408029139, swing_knee: 0.8676660757691838, stance_ankle: 1.0317612818490403, swing_ankle: 0.9845243960868947, hip_adduction: 0.9769603248987925}
    pd_gains:
      upper_body: {kp: 36.89255894776233, kd: 1.1005548673716279}
      inter_leg: {kp: 28.0427042600972, kd: 0.1982372309431248}
      stance_knee: {kp: 39.66436264308726, kd: 1.284413146048431}
      swing_knee: {kp: 2.7486945947267705, kd: 0.07828359544493217}
      stance_ankle: {kp: 34.46806551816226, kd: 0.3604455920998878}
      swing_ankle: {kp: 6.810733486566619, kd: 0.4454214345671694}
      hip_adduction: {kp: 15.549830721357724, kd: 1.028965995091369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03683338366048443, phi_a_st: -0.21355333237780152, dphi_b: -0.04005391662669157, dphi_k_st: 0.055628677986084826, dphi_k_sw: -0.03444822406016872, dphi_a_st: -0.002860332091001856, bias: -0.4713775794894058}
      inter_leg: {phi_t_st: -0.04402741350136963, phi_il: -0.012171516599864674, phi_k_st: 0.07855212132731716, phi_k_sw: -0.18994738643974834, phi_a_st: 0.06386066842727503, dphi_il: -0.21757408987914517, bias: 0.5438932665363737}
      stance_knee: {phi_k_st: -0.014349622871981348, dphi_k_st: 0.11316629812056203, bias: 0.07270637248949234}
      swing_knee: {phi_k_sw: 0.08436998629287618, dphi_k_sw: 0.019558498483703578, bias: -0.1326107410594713}
      stance_ankle: {phi_b: -0.054592679115582514, phi_k_st: 0.004961503414788727, phi_a_st: 0.034859074303134924, phi_a_sw: 0.11590332580309998, dphi_t_st: -0.06060655140352917, dphi_il: -0.015269119977002374, dphi_k_st: -0.003939696537031272, dphi_a_st: 0.011448782064456726, dphi_a_sw: 0.0032717549771323013, bias: -0.5562599374235577}
      swing_ankle: {phi_a_sw: -0.08148127741762906, dphi_a_sw: -0.10614672116232697, bias: 0.08424795161548058}
      hip_adduction: {phi_a_st: 0.16478172127562785, dphi_a_st: 0.03557020729321386, phi_roll: -0.024040849817794196, phi_yaw: -0.09769345374270363, phi_add: 0.09766488731851732, dphi_roll: 0.14255547016228357, dphi_yaw: 0.03127251110032341, dphi_add: -0.12040163160542104, bias: 0.24179486831222977}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9275708008159567, inter_leg: 0.9653125956083142, stance_knee: 0.9900585963474625, swing_knee: 0.8413468002806797, stance_ankle: 1.0257072270668792, swing_ankle: 0.9834531110823853, hip_adduction: 0.9776087780782255}
    pd_gains:
      upper_body: {kp: 36.860680323084665, kd: 1.1286400306299105}
      inter_leg: {kp: 28.044205308437256, kd: 0.21289215872839806}
      stance_knee: {kp: 39.64514944688396, kd: 1.2873523498456028}
      swing_knee: {kp: 2.735840428079366, kd: 0.08116018631913963}
      stance_ankle: {kp: 34.476260372431526, kd: 0.3496159104602498}
      swing_ankle: {kp: 6.821735436700801, kd: 0.4566688095978199}
      hip_adduction: {kp: 15.54317197187378, kd: 1.032973245712825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038769798487700444, phi_a_st: -0.20697036579330538, dphi_b: -0.00792734998094904, dphi_k_st: 0.060451054110287415, dphi_k_sw: -0.048923602588194885, dphi_a_st: 0.03847445418868238, bias: -0.4817590441315937}
      inter_leg: {phi_t_st: -0.04046616557536113, phi_il: 0.01989987936696509, phi_k_st: 0.060603948255160016, phi_k_sw: -0.18370901029793096, phi_a_st: 0.08401621726673668, dphi_il: -0.1966533937140948, bias: 0.5330881418926292}
      stance_knee: {phi_k_st: -0.016267399138208974, dphi_k_st: 0.0960139300668833, bias: 0.05461267440178694}
      swing_knee: {phi_k_sw: 0.06958947573456958, dphi_k_sw: 0.03416719812269927, bias: -0.1073662383833133}
      stance_ankle: {phi_b: -0.025760218208239163, phi_k_st: 0.028065334651274285, phi_a_st: 0.04946769341077906, phi_a_sw: 0.1005709632852889, dphi_t_st: -0.07438047596131538, dphi_il: -0.01572161795141072, dphi_k_st: 0.03347384610320336, dphi_a_st: -0.006324278780871439, dphi_a_sw: 0.01006568925547809, bias: -0.5400403032999429}
      swing_ankle: {phi_a_sw: 0.05670307191599806, dphi_a_sw: -0.08650221656147555, bias: 0.0800681915994576}
      hip_adduction: {phi_a_st: 0.16558087371345778, dphi_a_st: 0.03957936847000433, phi_roll: -0.007351815963788276, phi_yaw: -0.11083117847823647, phi_add: 0.08547855368071172, dphi_roll: 0.16395027844083795, dphi_yaw: 0.07244354274375973, dphi_add: -0.12664401948423837, bias: 0.21999778962286975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443601755508099, inter_leg: 0.9805584085477276, stance_knee: 0.9912602258889567, swing_knee: 0.8166950452788061, stance_ankle: 1.0626613185442477, swing_ankle: 0.9833968004117494, hip_adduction: 0.9588789210801684}
    pd_gains:
      upper_body: {kp: 36.86208138973608, kd: 1.1275088502362016}
      inter_leg: {kp: 28.066272847606594, kd: 0.19899953709959295}
      stance_knee: {kp: 39.639527824093726, kd: 1.2759536890941656}
      swing_knee: {kp: 2.7352120037386585, kd: 0.06724709503620295}
      stance_ankle: {kp: 34.460324590783685, kd: 0.36291938579219407}
      swing_ankle: {kp: 6.806974011336786, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.540798739733273, kd: 1.0355910274713083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03713045757347977, phi_a_st: -0.19951767149160285, dphi_b: -0.02984112010145095, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.0451542323852326, dphi_a_st: 0.0017423985553174596, bias: -0.4692301416832705}
      inter_leg: {phi_t_st: -0.03926991816869508, phi_il: -0.015329065466882178, phi_k_st: 0.06563541835505783, phi_k_sw: -0.203837212997365, phi_a_st: 0.05091527972266914, dphi_il: -0.18440118041271966, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.0026085149795084506, dphi_k_st: 0.0908888089746024, bias: 0.09001655979978439}
      swing_knee: {phi_k_sw: 0.04551427134528432, dphi_k_sw: 0.019731791088841315, bias: -0.12712541457825915}
      stance_ankle: {phi_b: -0.049005675271087804, phi_k_st: 0.002909156649465578, phi_a_st: 0.03170518582256286, phi_a_sw: 0.10239476672816467, dphi_t_st: -0.0765458941669543, dphi_il: -0.01546193927798312, dphi_k_st: 0.022141325715578017, dphi_a_st: 0.0003074460341207265, dphi_a_sw: 0.005367361748945141, bias: -0.5612608542980614}
      swing_ankle: {phi_a_sw: 0.03771392723850382, dphi_a_sw: -0.08384939953401514, bias: 0.08599529850342817}
      hip_adduction: {phi_a_st: 0.16236790140183105, dphi_a_st: 0.051139125201808015, phi_roll: -0.006073298539873447, phi_yaw: -0.10572562042145243, phi_add: 0.08715517198751964, dphi_roll: 0.15002597545969815, dphi_yaw: 0.06744237944931872, dphi_add: -0.12022712046299257, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9417207287328152, inter_leg: 0.9742251960750018, stance_knee: 1.0487959951215717, swing_knee: 0.810723375611224, stance_ankle: 1.0400172344883536, swing_ankle: 0.9799432998644692, hip_adduction: 0.9985566426867577}
    pd_gains:
      upper_body: {kp: 36.85564973935343, kd: 1.1310884111401023}
      inter_leg: {kp: 28.06332053918678, kd: 0.2014517691397598}
      stance_knee: {kp: 39.62300512142994, kd: 1.2779275522918632}
      swing_knee: {kp: 2.772873388769111, kd: 0.0744464300467995}
      stance_ankle: {kp: 34.4565160965319, kd: 0.36358411176111743}
      swing_ankle: {kp: 6.806748354689821, kd: 0.4457496300829735}
      hip_adduction: {kp: 15.544024415842134, kd: 1.032511764920198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044993546838492895, phi_a_st: -0.21568130402478847, dphi_b: -0.03344672694741467, dphi_k_st: 0.053431478374101594, dphi_k_sw: -0.007688014251348142, dphi_a_st: -0.004191373709011655, bias: -0.47125998081662507}
      inter_leg: {phi_t_st: -0.044538465005525316, phi_il: -0.015555331415918956, phi_k_st: 0.07381984736797642, phi_k_sw: -0.20670568036611317, phi_a_st: 0.05294535004243451, dphi_il: -0.18287805811369381, bias: 0.527639502395811}
      stance_knee: {phi_k_st: 0.0007638752696668863, dphi_k_st: 0.09462658080763826, bias: 0.09948640168564743}
      swing_knee: {phi_k_sw: 0.045897547829655466, dphi_k_sw: 0.021129034450620275, bias: -0.12930986444567577}
      stance_ankle: {phi_b: -0.05159900876854505, phi_k_st: 0.013940194009776898, phi_a_st: 0.04304184104211492, phi_a_sw: 0.11426772636901585, dphi_t_st: -0.07174394316604807, dphi_il: -0.00881364618779366, dphi_k_st: -0.0063578294482076895, dphi_a_st: 0.012124300310864072, dphi_a_sw: -0.009080972821244124, bias: -0.5642738229395013}
      swing_ankle: {phi_a_sw: 0.04048434200107384, dphi_a_sw: -0.08852168310620206, bias: 0.08221613118630683}
      hip_adduction: {phi_a_st: 0.15863189140297715, dphi_a_st: 0.050190851468404525, phi_roll: -0.005732713486977264, phi_yaw: -0.0903027052313194, phi_add: 0.11153263891259503, dphi_roll: 0.15067916071617946, dphi_yaw: 0.05344547872038996, dphi_add: -0.128506096984662, bias: 0.2245363634216595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936875389685034, inter_leg: 0.9833267600457802, stance_knee: 1.0272537998855646, swing_knee: 0.866186951425861, stance_ankle: 1.0431452862535955, swing_ankle: 0.9998332960710121, hip_adduction: 1.0093756060018042}
    pd_gains:
      upper_body: {kp: 36.91044375712112, kd: 1.1387134915448944}
      inter_leg: {kp: 28.062916787064086, kd: 0.19257389999581626}
      stance_knee: {kp: 39.64127927644927, kd: 1.2927022771974714}
      swing_knee: {kp: 2.736867607263343, kd: 0.08113979684636209}
      stance_ankle: {kp: 34.466491415228845, kd: 0.3563401718611914}
      swing_ankle: {kp: 6.78268948751249, kd: 0.4567030652036267}
      hip_adduction: {kp: 15.525294238368033, kd: 1.0270534896892194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05419514593690086, phi_a_st: -0.20363562760919052, dphi_b: -0.011812669309692245, dphi_k_st: 0.05707762592471664, dphi_k_sw: -0.051102154600344535, dphi_a_st: 0.02001022930890039, bias: -0.44192407425006414}
      inter_leg: {phi_t_st: -0.020166056607521545, phi_il: 0.02908859649476121, phi_k_st: 0.06153425416912585, phi_k_sw: -0.18943783572579578, phi_a_st: 0.04896768800672796, dphi_il: -0.1960563229614252, bias: 0.5270412980391783}
      stance_knee: {phi_k_st: -0.0023870257495162933, dphi_k_st: 0.09443451126646685, bias: 0.08063001758862721}
      swing_knee: {phi_k_sw: 0.07676098393151126, dphi_k_sw: 0.031942411888983474, bias: -0.12674566209689642}
      stance_ankle: {phi_b: -0.03284976476623988, phi_k_st: 0.028005355178545323, phi_a_st: 0.047536715958822404, phi_a_sw: 0.128276705354755, dphi_t_st: -0.043573320513934546, dphi_il: -0.012196808913913282, dphi_k_st: 0.024756502617157252, dphi_a_st: -0.03189804255566151, dphi_a_sw: -0.007272433639214944, bias: -0.5924475931352139}
      swing_ankle: {phi_a_sw: -0.008789250254138719, dphi_a_sw: -0.0802649195818864, bias: 0.08475020207959766}
      hip_adduction: {phi_a_st: 0.2164277407589046, dphi_a_st: 0.014536996007013173, phi_roll: -0.007053243073754873, phi_yaw: -0.10135160493780115, phi_add: 0.09145020378283535, dphi_roll: 0.1614792316201118, dphi_yaw: 0.02611224935431413, dphi_add: -0.13204995914610507, bias: 0.2823347825109631}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268345873910481, inter_leg: 0.9678223635614597, stance_knee: 0.9944914754802539, swing_knee: 0.8370686503243788, stance_ankle: 1.0414669912041985, swing_ankle: 0.9849632947566604, hip_adduction: 0.9720295478887319}
    pd_gains:
      upper_body: {kp: 36.85803983169049, kd: 1.126305830306831}
      inter_leg: {kp: 28.037830770832375, kd: 0.21345731541172805}
      stance_knee: {kp: 39.64899364101455, kd: 1.2791073958000712}
      swing_knee: {kp: 2.7358663163793553, kd: 0.07434777141243233}
      stance_ankle: {kp: 34.4735179651492, kd: 0.35544061498752744}
      swing_ankle: {kp: 6.81851041050444, kd: 0.45423805297076153}
      hip_adduction: {kp: 15.535875560449275, kd: 1.0383909725363742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04407972779043501, phi_a_st: -0.21386645446855865, dphi_b: -0.012114037155757075, dphi_k_st: 0.064041783975538, dphi_k_sw: -0.05562531037534622, dphi_a_st: 0.004425824696534351, bias: -0.4688189248642088}
      inter_leg: {phi_t_st: -0.04067089229918848, phi_il: -0.01607811334877314, phi_k_st: 0.05989059091682923, phi_k_sw: -0.17859791099927572, phi_a_st: 0.05004905988802238, dphi_il: -0.1962857923024832, bias: 0.526807806071912}
      stance_knee: {phi_k_st: -0.006750611815819329, dphi_k_st: 0.08438674900312396, bias: 0.056292274086422775}
      swing_knee: {phi_k_sw: 0.07163634768937983, dphi_k_sw: 0.028212534336661495, bias: -0.11513391214441626}
      stance_ankle: {phi_b: -0.018396283461750346, phi_k_st: 0.028619704882661252, phi_a_st: 0.05172534590494516, phi_a_sw: 0.10021840402487923, dphi_t_st: -0.07544209137756736, dphi_il: -0.012995528185627055, dphi_k_st: 0.03777393831039112, dphi_a_st: -0.004609238707067462, dphi_a_sw: 0.010613813292744089, bias: -0.5403041678201909}
      swing_ankle: {phi_a_sw: 0.04933910809044171, dphi_a_sw: -0.08336757321478386, bias: 0.07660193903244474}
      hip_adduction: {phi_a_st: 0.16902781224980826, dphi_a_st: 0.04086015362252257, phi_roll: -0.017116337330587483, phi_yaw: -0.09814596247871571, phi_add: 0.09711085858829871, dphi_roll: 0.12139881543836838, dphi_yaw: 0.05790807448440461, dphi_add: -0.12682875577902605, bias: 0.2234816582018459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443217829292352, inter_leg: 0.9713622936472965, stance_knee: 1.041413344834045, swing_knee: 0.8331408711404875, stance_ankle: 1.0485766104475465, swing_ankle: 0.9895498354730725, hip_adduction: 1.0060375993224115}
    pd_gains:
      upper_body: {kp: 36.85657689517211, kd: 1.1426127813350448}
      inter_leg: {kp: 28.035333987268565, kd: 0.1975782730215876}
      stance_knee: {kp: 39.630394459333694, kd: 1.278923241430217}
      swing_knee: {kp: 2.7771465314349384, kd: 0.07808402292486712}
      stance_ankle: {kp: 34.45956595940084, kd: 0.3580827225201533}
      swing_ankle: {kp: 6.8130957250946285, kd: 0.44773666963327186}
      hip_adduction: {kp: 15.54172411564701, kd: 1.0627469775039067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.010356787415721151, phi_a_st: -0.22692535518687035, dphi_b: -0.021923455111835678, dphi_k_st: 0.060440314599584266, dphi_k_sw: -0.015120471622222343, dphi_a_st: 0.01933937074236731, bias: -0.4709196226186246}
      inter_leg: {phi_t_st: -0.04805550067689797, phi_il: 0.042034426437180784, phi_k_st: 0.07207410457842982, phi_k_sw: -0.18877617322187956, phi_a_st: 0.05709777324923403, dphi_il: -0.19351542456832269, bias: 0.5328070196115424}
      stance_knee: {phi_k_st: 0.0078097261009680945, dphi_k_st: 0.09772717683632064, bias: 0.08602974471523664}
      swing_knee: {phi_k_sw: 0.08652591557415425, dphi_k_sw: 0.03027545791061196, bias: -0.1121996604861239}
      stance_ankle: {phi_b: -0.04594524351961377, phi_k_st: 0.015402511063986695, phi_a_st: 0.06870084636344789, phi_a_sw: 0.12199903368286204, dphi_t_st: -0.07262978512222576, dphi_il: 0.0023464538942651846, dphi_k_st: 0.03683980201360881, dphi_a_st: 0.018846933675131648, dphi_a_sw: -0.014993701403494156, bias: -0.5621120521874036}
      swing_ankle: {phi_a_sw: 0.05394754523380364, dphi_a_sw: -0.08116442409192798, bias: 0.09760657405018028}
      hip_adduction: {phi_a_st: 0.19974793935223772, dphi_a_st: 0.02943742956023539, phi_roll: -0.010806643396482409, phi_yaw: -0.1164441142599777, phi_add: 0.10268901589679358, dphi_roll: 0.14297609398628222, dphi_yaw: 0.06976293608739723, dphi_add: -0.1289396262058561, bias: 0.2434958475727708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919599792602101, inter_leg: 0.9688727282000014, stance_knee: 1.067019279489062, swing_knee: 0.8394737805228998, stance_ankle: 1.034565659934351, swing_ankle: 0.9521164113408763, hip_adduction: 0.9634287021488331}
    pd_gains:
      upper_body: {kp: 36.90743479177658, kd: 1.1264005645035948}
      inter_leg: {kp: 28.050881145722375, kd: 0.2167154210317476}
      stance_knee: {kp: 39.656821404410294, kd: 1.2803782386861373}
      swing_knee: {kp: 2.7423650351584823, kd: 0.08144413727359216}
      stance_ankle: {kp: 34.443014679392476, kd: 0.34529176202851675}
      swing_ankle: {kp: 6.808037536567364, kd: 0.44759399696314073}
      hip_adduction: {kp: 15.490276512086348, kd: 1.0313935950639406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04059323196925266, phi_a_st: -0.21381564744844414, dphi_b: -0.012552576773012167, dphi_k_st: 0.04087649300555917, dphi_k_sw: -0.04009597120241854, dphi_a_st: 0.013418558835041354, bias: -0.45247021297267864}
      inter_leg: {phi_t_st: -0.036638958438663716, phi_il: -0.00021156713680466776, phi_k_st: 0.03853108913874847, phi_k_sw: -0.19659861313235788, phi_a_st: 0.0551682371663709, dphi_il: -0.2137536613717743, bias: 0.5372834229708852}
      stance_knee: {phi_k_st: -0.03316007663122176, dphi_k_st: 0.07838246641491134, bias: 0.0983495265608755}
      swing_knee: {phi_k_sw: 0.08361647610433488, dphi_k_sw: 0.03400412583193058, bias: -0.12947686354938928}
      stance_ankle: {phi_b: -0.044957302579959814, phi_k_st: 0.007220249860311021, phi_a_st: 0.0546439602412536, phi_a_sw: 0.11577769078386375, dphi_t_st: -0.0593415764771596, dphi_il: -0.004174679055233651, dphi_k_st: 0.017604110946488866, dphi_a_st: 0.01850831137541157, dphi_a_sw: 0.007234420066910451, bias: -0.522411710181841}
      swing_ankle: {phi_a_sw: -0.02531557352939598, dphi_a_sw: -0.07245684245485659, bias: 0.07016746119595084}
      hip_adduction: {phi_a_st: 0.15335983770377132, dphi_a_st: 0.023446190601702867, phi_roll: 0.03121046689928705, phi_yaw: -0.1035264016078553, phi_add: 0.10960701222344563, dphi_roll: 0.15209078995971423, dphi_yaw: 0.008204618078370205, dphi_add: -0.09375415185106081, bias: 0.244236603643415}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302351807549111, inter_leg: 0.965257783680839, stance_knee: 1.0688945449340626, swing_knee: 0.8378983032840719, stance_ankle: 1.0522397298934036, swing_ankle: 0.974276397706068, hip_adduction: 0.9716619948372357}
    pd_gains:
      upper_body: {kp: 36.86729153878641, kd: 1.1178286959027923}
      inter_leg: {kp: 28.061869138021496, kd: 0.198511634471665}
      stance_knee: {kp: 39.642883302999095, kd: 1.3061522227616653}
      swing_knee: {kp: 2.7299957732399864, kd: 0.0784355014500114}
      stance_ankle: {kp: 34.46770003361987, kd: 0.32212770762016185}
      swing_ankle: {kp: 6.802411004428942, kd: 0.4500502214375851}
      hip_adduction: {kp: 15.541241490259178, kd: 1.054098344806569}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04429181199700487, phi_a_st: -0.17747445943641443, dphi_b: -0.01750546977752291, dphi_k_st: 0.06116947281892242, dphi_k_sw: -0.05398812279716267, dphi_a_st: -0.006751991009949353, bias: -0.47129731835405553}
      inter_leg: {phi_t_st: -0.04103442202914498, phi_il: -0.028930140154897144, phi_k_st: 0.06698564845975027, phi_k_sw: -0.17689833160494603, phi_a_st: 0.0522520816722233, dphi_il: -0.1620679608854133, bias: 0.5150489428013316}
      stance_knee: {phi_k_st: 0.0028358679729224793, dphi_k_st: 0.08002030335135835, bias: 0.08194712063364241}
      swing_knee: {phi_k_sw: 0.07569160495808516, dphi_k_sw: -0.012905110441734955, bias: -0.11408283856725633}
      stance_ankle: {phi_b: -0.037622798925680476, phi_k_st: 0.02669932684011466, phi_a_st: 0.037209901389469405, phi_a_sw: 0.09890277872614768, dphi_t_st: -0.07553842342208927, dphi_il: -0.029200703122101972, dphi_k_st: 0.0195891099463066, dphi_a_st: -0.014704300501790911, dphi_a_sw: 0.005004749660231038, bias: -0.5575471037868623}
      swing_ankle: {phi_a_sw: 0.04656540279987565, dphi_a_sw: -0.1030319133152766, bias: 0.10905556048457946}
      hip_adduction: {phi_a_st: 0.13460452676336476, dphi_a_st: 0.0013904922085167378, phi_roll: 0.03343942262616581, phi_yaw: -0.09082470920334883, phi_add: 0.0930168097105549, dphi_roll: 0.1244992385419429, dphi_yaw: 0.010973802138770477, dphi_add: -0.12970554483763602, bias: 0.21056255430425758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9415056457316927, inter_leg: 0.9718857864627818, stance_knee: 1.046716264539591, swing_knee: 0.849811335463878, stance_ankle: 1.043305144369977, swing_ankle: 0.9849015494304645, hip_adduction: 0.9733679110152976}
    pd_gains:
      upper_body: {kp: 36.90990443654357, kd: 1.1224952935095998}
      inter_leg: {kp: 28.06016989062377, kd: 0.2079662901795498}
      stance_knee: {kp: 39.65747304905435, kd: 1.3060591520795841}
      swing_knee: {kp: 2.7445666326487674, kd: 0.08578834543151416}
      stance_ankle: {kp: 34.446627511424424, kd: 0.35285408289010095}
      swing_ankle: {kp: 6.797431632218217, kd: 0.4410826892746336}
      hip_adduction: {kp: 15.542858962870826, kd: 1.0396987806709153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02233026570744394, phi_a_st: -0.21486719489152606, dphi_b: -0.02646547510665326, dphi_k_st: 0.04496342289437877, dphi_k_sw: -0.015416623678218094, dphi_a_st: 0.004143603820717983, bias: -0.49970084096684236}
      inter_leg: {phi_t_st: -0.01908163944265077, phi_il: 0.028632509190216468, phi_k_st: 0.05798613423948882, phi_k_sw: -0.19190438406617863, phi_a_st: 0.0595560872294357, dphi_il: -0.2166813285540888, bias: 0.5292629746592534}
      stance_knee: {phi_k_st: -0.008878967054282656, dphi_k_st: 0.11266620964315983, bias: 0.07085257652558849}
      swing_knee: {phi_k_sw: 0.08492685608063508, dphi_k_sw: 0.013695484745421316, bias: -0.12039460844939227}
      stance_ankle: {phi_b: -0.048509993761013365, phi_k_st: 0.006344759619746978, phi_a_st: 0.03629291453363924, phi_a_sw: 0.11566646620597444, dphi_t_st: -0.0689290202286343, dphi_il: -0.011781540564960176, dphi_k_st: 0.024205044114722254, dphi_a_st: -0.01736700143790367, dphi_a_sw: 0.020016109078835248, bias: -0.5609298517538494}
      swing_ankle: {phi_a_sw: -0.003771436379520054, dphi_a_sw: -0.11549935589853288, bias: 0.0844642305876248}
      hip_adduction: {phi_a_st: 0.20630283863838206, dphi_a_st: 0.042108649231927996, phi_roll: -0.02896486810258361, phi_yaw: -0.10490382065060914, phi_add: 0.10630259049764577, dphi_roll: 0.1519445499277173, dphi_yaw: 0.02416248999131759, dphi_add: -0.12665017174544058, bias: 0.25118023219717084}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9399330783618864, inter_leg: 0.9697472608956053, stance_knee: 1.039451712475793, swing_knee: 0.8328596183971819, stance_ankle: 1.0256130160789767, swing_ankle: 0.9512571257002754, hip_adduction: 0.9860951576789492}
    pd_gains:
      upper_body: {kp: 36.88474512782292, kd: 1.1443090986598683}
      inter_leg: {kp: 28.038006158761274, kd: 0.20424632621085956}
      stance_knee: {kp: 39.62747409925316, kd: 1.279577003964614}
      swing_knee: {kp: 2.7365125470438034, kd: 0.08511312394239658}
      stance_ankle: {kp: 34.45745787309618, kd: 0.36891072595269153}
      swing_ankle: {kp: 6.7943621524155, kd: 0.4525519910499378}
      hip_adduction: {kp: 15.513178123394008, kd: 1.0692027923222862}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.018477114196016067, phi_a_st: -0.22094968675097934, dphi_b: -0.03050459771830432, dphi_k_st: 0.06845793980874453, dphi_k_sw: -0.015578791780946242, dphi_a_st: 0.018322414162062647, bias: -0.4769261066086493}
      inter_leg: {phi_t_st: -0.041375263290028164, phi_il: 0.034757288257620284, phi_k_st: 0.06724144573489764, phi_k_sw: -0.1857599817534448, phi_a_st: 0.06467117508927658, dphi_il: -0.19487055423958072, bias: 0.5306452657682387}
      stance_knee: {phi_k_st: -0.002492380158980267, dphi_k_st: 0.08200395468617279, bias: 0.10155625984090826}
      swing_knee: {phi_k_sw: 0.09885441275888207, dphi_k_sw: 0.03260253832588771, bias: -0.11373728651746483}
      stance_ankle: {phi_b: -0.04291411516158321, phi_k_st: 0.02217131967514984, phi_a_st: 0.07256385742791382, phi_a_sw: 0.125921138590906, dphi_t_st: -0.07752458563242559, dphi_il: -0.01979873179643956, dphi_k_st: 0.030379692218943148, dphi_a_st: 0.0123621276460628, dphi_a_sw: -0.008288692319847088, bias: -0.5800433028908202}
      swing_ankle: {phi_a_sw: 0.05206250461250847, dphi_a_sw: -0.07858442184625607, bias: 0.10594870486175348}
      hip_adduction: {phi_a_st: 0.20613382692056323, dphi_a_st: 0.034543590526061714, phi_roll: -0.01143727608897717, phi_yaw: -0.10662137020950418, phi_add: 0.10932363978445023, dphi_roll: 0.15792154674088302, dphi_yaw: 0.06017779461533828, dphi_add: -0.12013301842617229, bias: 0.2412077808869025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382406214014006, inter_leg: 0.9709442968155697, stance_knee: 0.9842574961067316, swing_knee: 0.8343948694831915, stance_ankle: 1.0449707084950361, swing_ankle: 0.9681793541340475, hip_adduction: 0.9729890073015987}
    pd_gains:
      upper_body: {kp: 36.85751624597638, kd: 1.1249533041837811}
      inter_leg: {kp: 28.057330521784262, kd: 0.21168657070395788}
      stance_knee: {kp: 39.659443536241625, kd: 1.3089420528817977}
      swing_knee: {kp: 2.723394706273244, kd: 0.07215278219473256}
      stance_ankle: {kp: 34.46840130807885, kd: 0.3647335162795788}
      swing_ankle: {kp: 6.816193584364411, kd: 0.46046943454493355}
      hip_adduction: {kp: 15.531684799658333, kd: 1.0356891104947066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04359745733050534, phi_a_st: -0.19486837080957203, dphi_b: -0.017998129796083732, dphi_k_st: 0.05681180322331084, dphi_k_sw: -0.0471522082627479, dphi_a_st: 0.004203922645570745, bias: -0.4736495619861101}
      inter_leg: {phi_t_st: -0.048200014740507474, phi_il: -0.011761221440988307, phi_k_st: 0.06667498681444876, phi_k_sw: -0.17383497758987293, phi_a_st: 0.04792872623977972, dphi_il: -0.19658400703855666, bias: 0.5391682320151285}
      stance_knee: {phi_k_st: -0.006062838291101638, dphi_k_st: 0.08779099732372188, bias: 0.07409808900274865}
      swing_knee: {phi_k_sw: 0.07153201912141426, dphi_k_sw: 0.03102478326931187, bias: -0.16034586406655346}
      stance_ankle: {phi_b: -0.017812355631457874, phi_k_st: 0.03240125822552429, phi_a_st: 0.06674816398332836, phi_a_sw: 0.10132847363835105, dphi_t_st: -0.06637254773563665, dphi_il: -0.006180961741017709, dphi_k_st: 0.04336823256891996, dphi_a_st: 0.0028521089765600905, dphi_a_sw: -0.002571186723410987, bias: -0.5517848809113182}
      swing_ankle: {phi_a_sw: 0.03660110934645046, dphi_a_sw: -0.08623675592688926, bias: 0.10008676380041694}
      hip_adduction: {phi_a_st: 0.17121862910314378, dphi_a_st: 0.03654692484724415, phi_roll: -0.014596918175722264, phi_yaw: -0.09695590969976306, phi_add: 0.10298654765169526, dphi_roll: 0.12215286200092616, dphi_yaw: 0.007555839589975644, dphi_add: -0.12864179384930458, bias: 0.22063258229034152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461378695966021, inter_leg: 0.9701485493810623, stance_knee: 0.985755117017108, swing_knee: 0.8410287169220522, stance_ankle: 1.041955011561253, swing_ankle: 0.9798218692852116, hip_adduction: 0.9698207248064274}
    pd_gains:
      upper_body: {kp: 36.855984904726, kd: 1.1263897218470025}
      inter_leg: {kp: 28.06875535299421, kd: 0.21964198658679088}
      stance_knee: {kp: 39.65316441705437, kd: 1.3005125537371758}
      swing_knee: {kp: 2.7308835466337213, kd: 0.07893466103848586}
      stance_ankle: {kp: 34.46123161363843, kd: 0.36059234669519297}
      swing_ankle: {kp: 6.812429767168796, kd: 0.4531119162064561}
      hip_adduction: {kp: 15.544774478961523, kd: 1.0399015284932316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03723397915514778, phi_a_st: -0.1980926497869665, dphi_b: -0.028481453277336546, dphi_k_st: 0.031745200554465905, dphi_k_sw: -0.05846490499709215, dphi_a_st: 0.009142957434759975, bias: -0.4619050036638946}
      inter_leg: {phi_t_st: -0.02214725155438064, phi_il: -0.01713950324770048, phi_k_st: 0.07227173033680268, phi_k_sw: -0.18729027536754578, phi_a_st: 0.054479996370167136, dphi_il: -0.180894873479923, bias: 0.5295551832983011}
      stance_knee: {phi_k_st: -0.006699158095809103, dphi_k_st: 0.07885393306921444, bias: 0.07529570945635505}
      swing_knee: {phi_k_sw: 0.07016890196539205, dphi_k_sw: 0.04202771913145431, bias: -0.11294623617149388}
      stance_ankle: {phi_b: -0.049188882643453904, phi_k_st: 0.003391425678750464, phi_a_st: 0.06926150698374085, phi_a_sw: 0.12755951938768526, dphi_t_st: -0.06683651648345222, dphi_il: -0.010331809022263824, dphi_k_st: 0.03413381558838503, dphi_a_st: -0.019244954311356685, dphi_a_sw: -0.015197498955274676, bias: -0.560138258174861}
      swing_ankle: {phi_a_sw: 0.029274979562336226, dphi_a_sw: -0.09448723891761987, bias: 0.09892740988241178}
      hip_adduction: {phi_a_st: 0.17997347866281688, dphi_a_st: 0.047212154744292176, phi_roll: -0.006967754401872956, phi_yaw: -0.08296526823709759, phi_add: 0.11321759142394242, dphi_roll: 0.1174914375835324, dphi_yaw: 0.006058731060373709, dphi_add: -0.13200518290014177, bias: 0.24757726853895906}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230694250486942, inter_leg: 1.0196620068270903, stance_knee: 1.0342405930596754, swing_knee: 0.8412793504807992, stance_ankle: 1.0300455349673254, swing_ankle: 0.9567898636407092, hip_adduction: 1.0238619806247449}
    pd_gains:
      upper_body: {kp: 36.86583118587174, kd: 1.1011501916452642}
      inter_leg: {kp: 28.05986512694421, kd: 0.21519025723767096}
      stance_knee: {kp: 39.66110853939272, kd: 1.2848142473790156}
      swing_knee: {kp: 2.724746439538095, kd: 0.08044303204482672}
      stance_ankle: {kp: 34.48090176765942, kd: 0.3835602121244827}
      swing_ankle: {kp: 6.7942318345099375, kd: 0.46376917620553554}
      hip_adduction: {kp: 15.48296579685264, kd: 1.0249978791382506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047096834525001345, phi_a_st: -0.19829892580626549, dphi_b: -0.021702690111234654, dphi_k_st: 0.09182519760013257, dphi_k_sw: -0.038440614547677006, dphi_a_st: 0.017412092965559314, bias: -0.48635207842645767}
      inter_leg: {phi_t_st: -0.02614494143483958, phi_il: 0.03694719979655164, phi_k_st: 0.05698446992960412, phi_k_sw: -0.18829311704078183, phi_a_st: 0.0791126438856952, dphi_il: -0.1877569192977379, bias: 0.5300846249555349}
      stance_knee: {phi_k_st: -0.03318669094023434, dphi_k_st: 0.07471220566997822, bias: 0.09675299363619273}
      swing_knee: {phi_k_sw: 0.07792185528281945, dphi_k_sw: 0.036593555900068166, bias: -0.11114371512087087}
      stance_ankle: {phi_b: -0.029392333363359936, phi_k_st: 0.03720704466977214, phi_a_st: 0.05986466580024587, phi_a_sw: 0.08697964098681302, dphi_t_st: -0.056017928393870695, dphi_il: -0.02544641797769055, dphi_k_st: 0.018713119839767197, dphi_a_st: -0.004390992461599149, dphi_a_sw: -0.015720766530758656, bias: -0.5256256739941149}
      swing_ankle: {phi_a_sw: 0.00034515649847477415, dphi_a_sw: -0.07247484819591432, bias: 0.06736418934871762}
      hip_adduction: {phi_a_st: 0.1600032415224235, dphi_a_st: 0.03662196445537096, phi_roll: 0.030193771103670053, phi_yaw: -0.09283464091683749, phi_add: 0.12170151268458201, dphi_roll: 0.15719894286225972, dphi_yaw: 0.020308282267087467, dphi_add: -0.12034454152314916, bias: 0.22995150361176775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308928795199503, inter_leg: 0.972966323691488, stance_knee: 0.9889249778911005, swing_knee: 0.8513398221056467, stance_ankle: 1.0471658306849116, swing_ankle: 0.9678222270000387, hip_adduction: 0.9592389694213805}
    pd_gains:
      upper_body: {kp: 36.90439954753861, kd: 1.12917872743763}
      inter_leg: {kp: 28.09569047601457, kd: 0.19803441429467858}
      stance_knee: {kp: 39.66445504636836, kd: 1.2835287482311344}
      swing_knee: {kp: 2.7370524058794716, kd: 0.07754543998073957}
      stance_ankle: {kp: 34.464499021943496, kd: 0.38336489048624667}
      swing_ankle: {kp: 6.7967847359825475, kd: 0.459348953492234}
      hip_adduction: {kp: 15.49302640836874, kd: 1.0310998906619957}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04350419856080809, phi_a_st: -0.19690470393560433, dphi_b: -0.0222495405711476, dphi_k_st: 0.048606491406962424, dphi_k_sw: -0.036833730627329045, dphi_a_st: 0.017367866351960554, bias: -0.4685330470093346}
      inter_leg: {phi_t_st: -0.020296943746893358, phi_il: 0.022350784980076813, phi_k_st: 0.061050673108190665, phi_k_sw: -0.21158134158355174, phi_a_st: 0.058887358902581864, dphi_il: -0.21219007919419425, bias: 0.5360425395337542}
      stance_knee: {phi_k_st: -0.021641063160714027, dphi_k_st: 0.09334578281955572, bias: 0.09406300795242896}
      swing_knee: {phi_k_sw: 0.07096894569224178, dphi_k_sw: 0.03545644015819135, bias: -0.11339948411161532}
      stance_ankle: {phi_b: -0.022967228796675277, phi_k_st: 0.024936563675389472, phi_a_st: 0.05965510683936212, phi_a_sw: 0.10390364582266305, dphi_t_st: -0.0742134243842453, dphi_il: -0.027408582593757565, dphi_k_st: 0.025690353086040195, dphi_a_st: -0.011835218551186428, dphi_a_sw: 0.011582422856537959, bias: -0.5202166383087615}
      swing_ankle: {phi_a_sw: -0.05470343678514649, dphi_a_sw: -0.07928588181590436, bias: 0.09092972661115119}
      hip_adduction: {phi_a_st: 0.16815576530890866, dphi_a_st: 0.032096412786674446, phi_roll: -0.013009793254166112, phi_yaw: -0.10248633948081477, phi_add: 0.09068568161334856, dphi_roll: 0.14382556797245982, dphi_yaw: 0.015096945898048266, dphi_add: -0.12200150120554329, bias: 0.2453652146901047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286089710415139, inter_leg: 0.96902586411921, stance_knee: 1.0558665921068695, swing_knee: 0.8498856786811377, stance_ankle: 1.0215754405337654, swing_ankle: 0.9786739289820158, hip_adduction: 0.9737323933991828}
    pd_gains:
      upper_body: {kp: 36.8611498412149, kd: 1.1332779197439466}
      inter_leg: {kp: 28.066173244037824, kd: 0.20698377994081435}
      stance_knee: {kp: 39.63530799148578, kd: 1.311050858037345}
      swing_knee: {kp: 2.7778359961830446, kd: 0.08320693216321898}
      stance_ankle: {kp: 34.448707051996706, kd: 0.3724217562637614}
      swing_ankle: {kp: 6.79398692703889, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.509909143942176, kd: 1.0389372900921419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044438975480886336, phi_a_st: -0.2185837586590637, dphi_b: -0.027518429988948455, dphi_k_st: 0.07563859656298809, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.0182562365621103, bias: -0.4673840975564196}
      inter_leg: {phi_t_st: -0.047408998587306905, phi_il: 0.008346716780265271, phi_k_st: 0.04917677020859766, phi_k_sw: -0.20843855795957492, phi_a_st: 0.05906713325080609, dphi_il: -0.20588040441287545, bias: 0.5413180490859507}
      stance_knee: {phi_k_st: -0.01358921794200844, dphi_k_st: 0.09876086527175289, bias: 0.07456889624090217}
      swing_knee: {phi_k_sw: 0.0733811088090445, dphi_k_sw: 0.0030184103019524535, bias: -0.12338540343952234}
      stance_ankle: {phi_b: -0.05596488754507915, phi_k_st: 0.03660742707390342, phi_a_st: 0.029408044396450644, phi_a_sw: 0.12602286002594182, dphi_t_st: -0.06739963121440588, dphi_il: -0.010492163520612222, dphi_k_st: 0.028487537404408996, dphi_a_st: -0.012403709658253232, dphi_a_sw: -0.0024219638546756524, bias: -0.5952842811082406}
      swing_ankle: {phi_a_sw: 0.0391039333644473, dphi_a_sw: -0.08719733811994479, bias: 0.0942578700314818}
      hip_adduction: {phi_a_st: 0.2098961391016791, dphi_a_st: 0.05027064565265661, phi_roll: -0.004575168240231209, phi_yaw: -0.08623605845386126, phi_add: 0.11294615424244947, dphi_roll: 0.12283078085141921, dphi_yaw: 0.025792512087049593, dphi_add: -0.0890280012207327, bias: 0.2546416559698562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299016529455605, inter_leg: 1.0147165187269163, stance_knee: 1.034241061863421, swing_knee: 0.8576387471594257, stance_ankle: 1.01777180585172, swing_ankle: 1.0034741912815743, hip_adduction: 0.9742728687786394}
    pd_gains:
      upper_body: {kp: 36.88879235606273, kd: 1.100503178490418}
      inter_leg: {kp: 28.053844754065928, kd: 0.20437314659167424}
      stance_knee: {kp: 39.66427067939287, kd: 1.2894734917779067}
      swing_knee: {kp: 2.754000490983229, kd: 0.08248131513113159}
      stance_ankle: {kp: 34.44678313271843, kd: 0.3614967126262303}
      swing_ankle: {kp: 6.794039825766406, kd: 0.44872591667261813}
      hip_adduction: {kp: 15.508729206702847, kd: 1.0354455468683208}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043636408709461054, phi_a_st: -0.2094099580108747, dphi_b: -0.021351156783927155, dphi_k_st: 0.07510070704627192, dphi_k_sw: -0.020355618055121795, dphi_a_st: 0.02216426875083672, bias: -0.4474414356660997}
      inter_leg: {phi_t_st: -0.025759135594122223, phi_il: -0.0017563627912466299, phi_k_st: 0.06913246343481406, phi_k_sw: -0.19434110906327354, phi_a_st: 0.06214451089755018, dphi_il: -0.19361458630481115, bias: 0.5480848580969061}
      stance_knee: {phi_k_st: -0.012997877574239735, dphi_k_st: 0.07744622014572965, bias: 0.07319365470430615}
      swing_knee: {phi_k_sw: 0.08896105620938544, dphi_k_sw: 0.034462949386986096, bias: -0.1280024778591392}
      stance_ankle: {phi_b: -0.05360736626078204, phi_k_st: 0.022772292546586047, phi_a_st: 0.0438383530950599, phi_a_sw: 0.11377103465753177, dphi_t_st: -0.06949417849815412, dphi_il: -0.029583982443361374, dphi_k_st: 0.023017435057433065, dphi_a_st: 0.005942678907989794, dphi_a_sw: 0.0013241443339396027, bias: -0.5937600444778862}
      swing_ankle: {phi_a_sw: 0.012402633134995096, dphi_a_sw: -0.08038852723240733, bias: 0.06931247187239846}
      hip_adduction: {phi_a_st: 0.2161854781876688, dphi_a_st: 0.03768924212724497, phi_roll: -0.007537003056373923, phi_yaw: -0.11286579053930867, phi_add: 0.06366417792703538, dphi_roll: 0.14057741708030985, dphi_yaw: 0.04524421516833638, dphi_add: -0.08755296109539053, bias: 0.24330585059363308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279686122392485, inter_leg: 0.9787384375477146, stance_knee: 0.979175423427385, swing_knee: 0.8461361501496439, stance_ankle: 1.0422564524919424, swing_ankle: 0.9820833921792661, hip_adduction: 1.0240253967671}
    pd_gains:
      upper_body: {kp: 36.85624247230063, kd: 1.1244600228701613}
      inter_leg: {kp: 28.063032290426598, kd: 0.20793290417852936}
      stance_knee: {kp: 39.64666218189087, kd: 1.273416030280299}
      swing_knee: {kp: 2.7550799825446446, kd: 0.08180475317029293}
      stance_ankle: {kp: 34.471991027013324, kd: 0.3596690324863904}
      swing_ankle: {kp: 6.799984124669951, kd: 0.46667619209604677}
      hip_adduction: {kp: 15.539572719400791, kd: 1.0297465794476817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05092728073502739, phi_a_st: -0.18933960571349667, dphi_b: -0.020843763459336008, dphi_k_st: 0.09253756703140537, dphi_k_sw: -0.052317996596931704, dphi_a_st: 0.010438898073597795, bias: -0.47401906828690854}
      inter_leg: {phi_t_st: -0.04424739644238188, phi_il: 0.04166153584392993, phi_k_st: 0.060859891834181515, phi_k_sw: -0.1801700372307919, phi_a_st: 0.054139922643986475, dphi_il: -0.197685310546454, bias: 0.5341278130741343}
      stance_knee: {phi_k_st: -0.013929531565962888, dphi_k_st: 0.08815210402161366, bias: 0.07458324086549574}
      swing_knee: {phi_k_sw: 0.08119950645152445, dphi_k_sw: 0.029516036010045602, bias: -0.1654259776974524}
      stance_ankle: {phi_b: -0.05743987341458425, phi_k_st: 0.023785881950194827, phi_a_st: 0.05723797589111784, phi_a_sw: 0.12435638760788215, dphi_t_st: -0.06988871146364305, dphi_il: -0.005295671170798976, dphi_k_st: 0.0402935857099296, dphi_a_st: -0.0068572255038981365, dphi_a_sw: -0.005116775068745769, bias: -0.5575993265569443}
      swing_ankle: {phi_a_sw: 0.030404609534646285, dphi_a_sw: -0.09241131005420199, bias: 0.09931048480288117}
      hip_adduction: {phi_a_st: 0.1654016453336317, dphi_a_st: 0.04875669588968682, phi_roll: -0.015770953558121716, phi_yaw: -0.08893756209281449, phi_add: 0.10852215627018931, dphi_roll: 0.16159578927902024, dphi_yaw: 0.0024272669624382185, dphi_add: -0.10512853255190642, bias: 0.21560295486790418}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9505591345962332, inter_leg: 0.970804492200039, stance_knee: 1.057614962387508, swing_knee: 0.8488599882191691, stance_ankle: 1.0181943859744333, swing_ankle: 0.9677766149604039, hip_adduction: 1.0295715568220964}
    pd_gains:
      upper_body: {kp: 36.86427622170589, kd: 1.135705907822508}
      inter_leg: {kp: 28.06872705275685, kd: 0.2062563850578184}
      stance_knee: {kp: 39.655175095402406, kd: 1.2814514264902113}
      swing_knee: {kp: 2.763470100346565, kd: 0.07622620017961804}
      stance_ankle: {kp: 34.457826768709616, kd: 0.364944195845567}
      swing_ankle: {kp: 6.804736304320924, kd: 0.45463169918301183}
      hip_adduction: {kp: 15.488518587877875, kd: 1.04408798736283}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05980169016711503, phi_a_st: -0.20707519924351825, dphi_b: -0.01799039950759073, dphi_k_st: 0.10318973321088848, dphi_k_sw: -0.03701370958329131, dphi_a_st: 0.010030881620193242, bias: -0.483111812905214}
      inter_leg: {phi_t_st: -0.028884531608058896, phi_il: 0.02517938548866313, phi_k_st: 0.04684512252317888, phi_k_sw: -0.20210264626883112, phi_a_st: 0.07325548496604359, dphi_il: -0.20836117272194513, bias: 0.5355720244116872}
      stance_knee: {phi_k_st: -0.0194672025982251, dphi_k_st: 0.08132943058225559, bias: 0.07276401233894426}
      swing_knee: {phi_k_sw: 0.0668514133187615, dphi_k_sw: 0.048061904420275345, bias: -0.1572672023541255}
      stance_ankle: {phi_b: -0.03496928020887356, phi_k_st: 0.0020335966903177643, phi_a_st: 0.043840246880803235, phi_a_sw: 0.11928594961006997, dphi_t_st: -0.061549072642595896, dphi_il: -0.017841661181622323, dphi_k_st: 0.04361202005224648, dphi_a_st: 0.0004303046919660272, dphi_a_sw: -0.02228496467025359, bias: -0.5355886298458803}
      swing_ankle: {phi_a_sw: 0.04610136407697951, dphi_a_sw: -0.07473003381561383, bias: 0.07281495983433678}
      hip_adduction: {phi_a_st: 0.2113494243994875, dphi_a_st: 0.025256913126774284, phi_roll: 0.03224048197516823, phi_yaw: -0.08660033605094017, phi_add: 0.10093172357805943, dphi_roll: 0.14785537109103292, dphi_yaw: 0.024264397938040156, dphi_add: -0.1365007764635262, bias: 0.2344851525390966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261199802239999, inter_leg: 0.9703876633102213, stance_knee: 0.9944914754802539, swing_knee: 0.8370686503243788, stance_ankle: 1.0323349663519221, swing_ankle: 0.9599783015862027, hip_adduction: 0.9588366168057774}
    pd_gains:
      upper_body: {kp: 36.866742702046515, kd: 1.1315188058974317}
      inter_leg: {kp: 28.037830770832375, kd: 0.21345731541172805}
      stance_knee: {kp: 39.6664592932374, kd: 1.2791073958000712}
      swing_knee: {kp: 2.7279577460625797, kd: 0.07434777141243233}
      stance_ankle: {kp: 34.4735179651492, kd: 0.3612178570877559}
      swing_ankle: {kp: 6.793218823492904, kd: 0.45423805297076153}
      hip_adduction: {kp: 15.500604573579656, kd: 1.0338007182144113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039910989927049716, phi_a_st: -0.21670874355926253, dphi_b: -0.034273804017829784, dphi_k_st: 0.05195231657206654, dphi_k_sw: -0.024525060465670587, dphi_a_st: 0.03999453663389618, bias: -0.4874666478878638}
      inter_leg: {phi_t_st: -0.02449279742915862, phi_il: 0.03859848291253038, phi_k_st: 0.06325153991267224, phi_k_sw: -0.20169288042224054, phi_a_st: 0.07094865711201229, dphi_il: -0.1927393398415803, bias: 0.526807806071912}
      stance_knee: {phi_k_st: -0.006750611815819329, dphi_k_st: 0.0906910870509546, bias: 0.09462899996220363}
      swing_knee: {phi_k_sw: 0.08613212402457425, dphi_k_sw: 0.033349114513133174, bias: -0.11715246943602577}
      stance_ankle: {phi_b: -0.031213191958904166, phi_k_st: 0.028619704882661252, phi_a_st: 0.05172534590494516, phi_a_sw: 0.10217495769247434, dphi_t_st: -0.07544209137756736, dphi_il: -0.014480730089789147, dphi_k_st: 0.03777393831039112, dphi_a_st: -0.002170059169097125, dphi_a_sw: 0.013306457323135987, bias: -0.5403041678201909}
      swing_ankle: {phi_a_sw: 0.04933910809044171, dphi_a_sw: -0.08336757321478386, bias: 0.07660193903244474}
      hip_adduction: {phi_a_st: 0.16902781224980826, dphi_a_st: 0.05083141454678771, phi_roll: -0.009273994584370277, phi_yaw: -0.10279340833213241, phi_add: 0.08461341228041869, dphi_roll: 0.14970200707070824, dphi_yaw: 0.05790807448440461, dphi_add: -0.13221349642490793, bias: 0.2234816582018459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9522467598580384, inter_leg: 0.9708767366132431, stance_knee: 0.9929751520140133, swing_knee: 0.8139505833547713, stance_ankle: 1.067851676639208, swing_ankle: 0.9876765515527529, hip_adduction: 0.9762633590959323}
    pd_gains:
      upper_body: {kp: 36.87189085105951, kd: 1.1240204602065982}
      inter_leg: {kp: 28.037197862651524, kd: 0.19920774512174633}
      stance_knee: {kp: 39.65181742565652, kd: 1.3227503355465802}
      swing_knee: {kp: 2.7820759344425006, kd: 0.09018936871360336}
      stance_ankle: {kp: 34.457182007694755, kd: 0.3609422703918606}
      swing_ankle: {kp: 6.803731370805788, kd: 0.44731099067251096}
      hip_adduction: {kp: 15.529698924115117, kd: 1.030034898348498}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03686773357368186, phi_a_st: -0.19853895801686355, dphi_b: -0.006329310910963697, dphi_k_st: 0.0646198209558259, dphi_k_sw: -0.042693534353916165, dphi_a_st: -0.0065093518063105565, bias: -0.47906510262884366}
      inter_leg: {phi_t_st: -0.046285766239230024, phi_il: -0.008434599945408766, phi_k_st: 0.0825756503759298, phi_k_sw: -0.1903223411778262, phi_a_st: 0.08780753206089463, dphi_il: -0.19733157297472345, bias: 0.5319974528573512}
      stance_knee: {phi_k_st: -0.022039106133560374, dphi_k_st: 0.08541197888977643, bias: 0.05629732311482945}
      swing_knee: {phi_k_sw: 0.0828485284363064, dphi_k_sw: 0.030436501734911754, bias: -0.10813833542741519}
      stance_ankle: {phi_b: -0.03053767972270659, phi_k_st: 0.055153868731683535, phi_a_st: 0.042397114357152633, phi_a_sw: 0.10247453075717394, dphi_t_st: -0.048417456403297476, dphi_il: -0.015114740251520447, dphi_k_st: 0.016238630112519026, dphi_a_st: -0.0021869631567800465, dphi_a_sw: 0.0034850820643628627, bias: -0.5545225639029456}
      swing_ankle: {phi_a_sw: 0.0425694391097377, dphi_a_sw: -0.08670857538522012, bias: 0.0778045081660085}
      hip_adduction: {phi_a_st: 0.1548722064068797, dphi_a_st: 0.05181885677706486, phi_roll: -0.013574517868413877, phi_yaw: -0.1113418506240138, phi_add: 0.08118540054153649, dphi_roll: 0.1537327797224913, dphi_yaw: 0.06090463807039037, dphi_add: -0.13094095544254672, bias: 0.22570156849812317}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240659768942252, inter_leg: 0.978184454201189, stance_knee: 1.0640892585611375, swing_knee: 0.8406252315160445, stance_ankle: 1.035610562696392, swing_ankle: 0.9634784984962954, hip_adduction: 0.9744136957666211}
    pd_gains:
      upper_body: {kp: 36.89599358739522, kd: 1.0946500319578116}
      inter_leg: {kp: 28.036764778716833, kd: 0.2021831705575061}
      stance_knee: {kp: 39.63314486717771, kd: 1.328106579210459}
      swing_knee: {kp: 2.735696403910029, kd: 0.06620913410721872}
      stance_ankle: {kp: 34.47550413294187, kd: 0.3800724127703201}
      swing_ankle: {kp: 6.764895323143278, kd: 0.4705780710657163}
      hip_adduction: {kp: 15.52111740659363, kd: 1.0639258324045122}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.026773855482348424, phi_a_st: -0.2205638108973238, dphi_b: -0.014913892869928964, dphi_k_st: 0.0740871773347989, dphi_k_sw: -0.0296835703978496, dphi_a_st: 0.018036278035911922, bias: -0.47963102263136254}
      inter_leg: {phi_t_st: -0.03585988400198922, phi_il: -0.019815293289146208, phi_k_st: 0.04987303632331558, phi_k_sw: -0.18764224572107469, phi_a_st: 0.060344491561452725, dphi_il: -0.2049790484397988, bias: 0.5299292168166029}
      stance_knee: {phi_k_st: -0.010825088306668668, dphi_k_st: 0.05710220015382857, bias: 0.08654385141129957}
      swing_knee: {phi_k_sw: 0.08736096491360207, dphi_k_sw: 0.037429270569663095, bias: -0.11192074514753232}
      stance_ankle: {phi_b: -0.032299951010666066, phi_k_st: 0.02209447693613832, phi_a_st: 0.08081692780834077, phi_a_sw: 0.12444639800420204, dphi_t_st: -0.09138914501995968, dphi_il: -0.021547741277111097, dphi_k_st: 0.02850322785991303, dphi_a_st: 0.005982943555658139, dphi_a_sw: -0.011464795907564537, bias: -0.5330244757454625}
      swing_ankle: {phi_a_sw: 0.05071344663947538, dphi_a_sw: -0.10487152202750813, bias: 0.10088379794965391}
      hip_adduction: {phi_a_st: 0.20247949323311135, dphi_a_st: 0.04119237785500291, phi_roll: 0.02889348922895629, phi_yaw: -0.10433158828521319, phi_add: 0.11388660561671463, dphi_roll: 0.1528354709575745, dphi_yaw: 0.06248088776732154, dphi_add: -0.12998554043698876, bias: 0.23350245634710698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442277675205278, inter_leg: 0.9691380957874097, stance_knee: 1.044284802493946, swing_knee: 0.8527861529590333, stance_ankle: 1.0269895266416327, swing_ankle: 0.981963219474905, hip_adduction: 0.980938669914169}
    pd_gains:
      upper_body: {kp: 36.885121937184614, kd: 1.1471926387326903}
      inter_leg: {kp: 28.035244005273768, kd: 0.21781749721341384}
      stance_knee: {kp: 39.636854286382544, kd: 1.2820718458120277}
      swing_knee: {kp: 2.7330199575808964, kd: 0.08483113184206688}
      stance_ankle: {kp: 34.49065624192474, kd: 0.39691592626501954}
      swing_ankle: {kp: 6.799224478579012, kd: 0.47244655492170673}
      hip_adduction: {kp: 15.506227548135088, kd: 1.0548881739304268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.015423222515289273, phi_a_st: -0.2268228303479751, dphi_b: -0.025362388989470637, dphi_k_st: 0.0935924264076185, dphi_k_sw: -0.010391967492601557, dphi_a_st: 0.02267449875570238, bias: -0.46196525027945606}
      inter_leg: {phi_t_st: -0.032351787946227215, phi_il: 0.03872950098360616, phi_k_st: 0.0716453948525764, phi_k_sw: -0.18512076895615154, phi_a_st: 0.06742344998894995, dphi_il: -0.2153887595682315, bias: 0.5235486275235697}
      stance_knee: {phi_k_st: -0.009560969528642006, dphi_k_st: 0.054271958492781255, bias: 0.10022100865438434}
      swing_knee: {phi_k_sw: 0.08430918049759221, dphi_k_sw: 0.0449720860374947, bias: -0.16290313659443528}
      stance_ankle: {phi_b: -0.03869282777839171, phi_k_st: 0.024175122672363148, phi_a_st: 0.07442626038173462, phi_a_sw: 0.11866436670027412, dphi_t_st: -0.04798683031899213, dphi_il: -0.01822087551778351, dphi_k_st: 0.037482022275953576, dphi_a_st: 0.007692534907513213, dphi_a_sw: -0.015025496022904719, bias: -0.567725741193002}
      swing_ankle: {phi_a_sw: 0.04107891012242561, dphi_a_sw: -0.10373844453941188, bias: 0.09741111321155506}
      hip_adduction: {phi_a_st: 0.20725767641739035, dphi_a_st: 0.02678172708853517, phi_roll: -0.006684542238094954, phi_yaw: -0.11115505578774389, phi_add: 0.09062252013026588, dphi_roll: 0.13314132188489156, dphi_yaw: 0.027098840448110135, dphi_add: -0.13313448674431916, bias: 0.2578316429154779}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9026246847434856, inter_leg: 0.9600168991239955, stance_knee: 0.9909228699579928, swing_knee: 0.8428840738087572, stance_ankle: 1.057597221750072, swing_ankle: 0.9879439693193497, hip_adduction: 0.977605734052112}
    pd_gains:
      upper_body: {kp: 36.89443405086479, kd: 1.1514903747129266}
      inter_leg: {kp: 28.060225753597816, kd: 0.20110604833039983}
      stance_knee: {kp: 39.63641205155605, kd: 1.2964764620835754}
      swing_knee: {kp: 2.7290188001974363, kd: 0.06821449652438899}
      stance_ankle: {kp: 34.46109708062081, kd: 0.3719176332128266}
      swing_ankle: {kp: 6.769921386896931, kd: 0.47679891499162036}
      hip_adduction: {kp: 15.504557031766415, kd: 1.0445744225055207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043948369602475265, phi_a_st: -0.19763485442156598, dphi_b: -0.02915773329352971, dphi_k_st: 0.07139678634091777, dphi_k_sw: -0.03520483592720307, dphi_a_st: 0.01699649190370392, bias: -0.4719284644503594}
      inter_leg: {phi_t_st: -0.03739012462660556, phi_il: -0.01850223381467592, phi_k_st: 0.0707098132755432, phi_k_sw: -0.1867614162861949, phi_a_st: 0.04613293440123445, dphi_il: -0.204897604872491, bias: 0.5426195826608005}
      stance_knee: {phi_k_st: -0.021499067646001686, dphi_k_st: 0.09415930349324948, bias: 0.09144465657731095}
      swing_knee: {phi_k_sw: 0.08089977024837738, dphi_k_sw: 0.025291516184057634, bias: -0.13854770984250256}
      stance_ankle: {phi_b: -0.04079791208156631, phi_k_st: 0.004943124101258508, phi_a_st: 0.04210417600886167, phi_a_sw: 0.1286279348044743, dphi_t_st: -0.08595142952585293, dphi_il: -0.018844725627397713, dphi_k_st: 0.03228875681129218, dphi_a_st: -0.005713123990014786, dphi_a_sw: 0.011110036247573675, bias: -0.5303246790390749}
      swing_ankle: {phi_a_sw: 0.03407713117959712, dphi_a_sw: -0.08137782430011778, bias: 0.08676210945789357}
      hip_adduction: {phi_a_st: 0.17040077160739517, dphi_a_st: 0.02577741486097693, phi_roll: 0.017251653293885474, phi_yaw: -0.08618919848382442, phi_add: 0.08431776688855105, dphi_roll: 0.12311157498847047, dphi_yaw: 0.016654145522166226, dphi_add: -0.09591644016730291, bias: 0.25062163691254513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340790199326108, inter_leg: 0.9745047893249029, stance_knee: 0.9792859340284403, swing_knee: 0.843460382994566, stance_ankle: 1.0427995955510874, swing_ankle: 0.9717813624720031, hip_adduction: 0.9746281373381095}
    pd_gains:
      upper_body: {kp: 36.85238060119676, kd: 1.1246431951083102}
      inter_leg: {kp: 28.0617362206198, kd: 0.21437451812395927}
      stance_knee: {kp: 39.659739615404916, kd: 1.3004249699243708}
      swing_knee: {kp: 2.7263034181301227, kd: 0.07244943398432188}
      stance_ankle: {kp: 34.46526945691808, kd: 0.35935162230483225}
      swing_ankle: {kp: 6.817720388314038, kd: 0.46827157170590084}
      hip_adduction: {kp: 15.53738604907951, kd: 1.036263314733691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03904748298679348, phi_a_st: -0.19935528501198654, dphi_b: -0.008566322237761723, dphi_k_st: 0.04544472214415637, dphi_k_sw: -0.06137037374053539, dphi_a_st: 0.011964791978651058, bias: -0.47014253470838946}
      inter_leg: {phi_t_st: -0.05003060053542997, phi_il: -0.01025230533666455, phi_k_st: 0.06932156002620758, phi_k_sw: -0.18242534011987005, phi_a_st: 0.04664895353623536, dphi_il: -0.19566796691052735, bias: 0.5416330667370725}
      stance_knee: {phi_k_st: -0.005196449053950716, dphi_k_st: 0.08398430007496854, bias: 0.07346117746995753}
      swing_knee: {phi_k_sw: 0.06307357892681864, dphi_k_sw: 0.030733641148129657, bias: -0.1568924435219096}
      stance_ankle: {phi_b: -0.014065527000573067, phi_k_st: 0.02733131850147157, phi_a_st: 0.05521038410372279, phi_a_sw: 0.10894377193045134, dphi_t_st: -0.06848859260569634, dphi_il: -0.00781718533100112, dphi_k_st: 0.02931666105241869, dphi_a_st: -0.0010206035020890528, dphi_a_sw: -0.016244061578419774, bias: -0.5474428831846434}
      swing_ankle: {phi_a_sw: 0.03591596304958688, dphi_a_sw: -0.08526791966480804, bias: 0.10796470916188938}
      hip_adduction: {phi_a_st: 0.17431505908691522, dphi_a_st: 0.04331329154635708, phi_roll: -0.017594814851649085, phi_yaw: -0.09944924663147839, phi_add: 0.09678471722600425, dphi_roll: 0.12389555835825485, dphi_yaw: 0.0017305096036802602, dphi_add: -0.1296809463657681, bias: 0.21698709289828214}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380677278346007, inter_leg: 0.9817335818870425, stance_knee: 1.0773230995703107, swing_knee: 0.843770289383164, stance_ankle: 1.0450152333993707, swing_ankle: 0.9421734964206983, hip_adduction: 1.019305696879724}
    pd_gains:
      upper_body: {kp: 36.864066121672124, kd: 1.1330746885752907}
      inter_leg: {kp: 28.065206717522546, kd: 0.17788074363921713}
      stance_knee: {kp: 39.65719602589203, kd: 1.2685007159653332}
      swing_knee: {kp: 2.737412651313082, kd: 0.07998397337113954}
      stance_ankle: {kp: 34.447507560843825, kd: 0.3643401876356746}
      swing_ankle: {kp: 6.787402812798483, kd: 0.45067623853255995}
      hip_adduction: {kp: 15.533426600699997, kd: 1.0372778868326546}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041668988556745536, phi_a_st: -0.2077306407258076, dphi_b: -0.025809083060944905, dphi_k_st: 0.0624073393232322, dphi_k_sw: -0.054364522298409906, dphi_a_st: 0.0065336258369707075, bias: -0.4809176741205749}
      inter_leg: {phi_t_st: -0.045701050968324435, phi_il: 0.011556432412473646, phi_k_st: 0.039623468450716494, phi_k_sw: -0.18278530140509194, phi_a_st: 0.05277488043176142, dphi_il: -0.20356214811448733, bias: 0.5258879517530263}
      stance_knee: {phi_k_st: -0.012455503574416013, dphi_k_st: 0.10638423544424523, bias: 0.09003911972892671}
      swing_knee: {phi_k_sw: 0.07774846646499721, dphi_k_sw: 0.0010203981108977641, bias: -0.12717248040775228}
      stance_ankle: {phi_b: -0.053390871095563924, phi_k_st: 0.027443064298860266, phi_a_st: 0.06041074668951316, phi_a_sw: 0.12461361977200558, dphi_t_st: -0.08618069764303299, dphi_il: -0.027884793510559645, dphi_k_st: 0.011215347370787658, dphi_a_st: -0.006181858339860078, dphi_a_sw: 0.011163045175694185, bias: -0.5391324058070599}
      swing_ankle: {phi_a_sw: -0.0653416292557153, dphi_a_sw: -0.10303323337490274, bias: 0.06835778183605996}
      hip_adduction: {phi_a_st: 0.1645844846262781, dphi_a_st: 0.02561817602100336, phi_roll: 0.050243553945557747, phi_yaw: -0.1038563659216163, phi_add: 0.1028295321073617, dphi_roll: 0.12184796035575501, dphi_yaw: 0.02287223000381449, dphi_add: -0.09512102529065015, bias: 0.2275104570428511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9318952818330796, inter_leg: 0.9729429962814986, stance_knee: 0.9824352843655098, swing_knee: 0.8437566370011415, stance_ankle: 1.039013576422461, swing_ankle: 0.9751709155947361, hip_adduction: 0.9767797017225426}
    pd_gains:
      upper_body: {kp: 36.858482263192386, kd: 1.1305705090269833}
      inter_leg: {kp: 28.092351973627707, kd: 0.21068327947676685}
      stance_knee: {kp: 39.661979500993574, kd: 1.3126730964252251}
      swing_knee: {kp: 2.735141749998531, kd: 0.07406337065152592}
      stance_ankle: {kp: 34.46877965659686, kd: 0.36375362854101273}
      swing_ankle: {kp: 6.819765482143685, kd: 0.44392673327637205}
      hip_adduction: {kp: 15.536407795351005, kd: 1.0319785676726598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045704394612550256, phi_a_st: -0.18926529479850268, dphi_b: -0.04327336211158374, dphi_k_st: 0.05279098947897759, dphi_k_sw: -0.03777013867278243, dphi_a_st: -0.0015156493149514894, bias: -0.46186791315050885}
      inter_leg: {phi_t_st: -0.04823475118411116, phi_il: -0.020946274837222965, phi_k_st: 0.06418054861150227, phi_k_sw: -0.17362970510027687, phi_a_st: 0.056242466768368755, dphi_il: -0.20249387888450035, bias: 0.5349177543794548}
      stance_knee: {phi_k_st: -0.0013816867904461946, dphi_k_st: 0.1005646399080465, bias: 0.0785031893644317}
      swing_knee: {phi_k_sw: 0.07082048781898209, dphi_k_sw: 0.03909909954202293, bias: -0.12109437908192906}
      stance_ankle: {phi_b: -0.014409872027246704, phi_k_st: 0.032329936267398836, phi_a_st: 0.048432624772046746, phi_a_sw: 0.0990779324210132, dphi_t_st: -0.06503357676406311, dphi_il: -0.0064114377195728794, dphi_k_st: 0.02865762439076259, dphi_a_st: 0.0019543970526414043, dphi_a_sw: -0.015013397496053543, bias: -0.5304875658052871}
      swing_ankle: {phi_a_sw: -0.06165390316768001, dphi_a_sw: -0.08831495232292522, bias: 0.1123715300878244}
      hip_adduction: {phi_a_st: 0.18200097295459508, dphi_a_st: 0.025971710757474592, phi_roll: -0.018888053270304555, phi_yaw: -0.1001019899367164, phi_add: 0.09633347104544039, dphi_roll: 0.1261948895092049, dphi_yaw: 0.0035223984165940335, dphi_add: -0.11442983375297829, bias: 0.2127831861871964}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357059446962058, inter_leg: 0.9724962876059335, stance_knee: 1.0500981899429758, swing_knee: 0.8546107343219292, stance_ankle: 1.0323349663519221, swing_ankle: 0.9599783015862027, hip_adduction: 0.9588366168057774}
    pd_gains:
      upper_body: {kp: 36.90427278916315, kd: 1.1049964171700566}
      inter_leg: {kp: 28.055460768393058, kd: 0.22210383923453153}
      stance_knee: {kp: 39.66627136716608, kd: 1.2941601892474541}
      swing_knee: {kp: 2.7385760882031693, kd: 0.06976456255303018}
      stance_ankle: {kp: 34.461001901458985, kd: 0.3612178570877559}
      swing_ankle: {kp: 6.793345348582794, kd: 0.4474842068000746}
      hip_adduction: {kp: 15.500604573579656, kd: 1.0437734250725845}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0370266031854987, phi_a_st: -0.19721047430253144, dphi_b: -0.034273804017829784, dphi_k_st: 0.05195231657206654, dphi_k_sw: -0.03824357903659767, dphi_a_st: 0.009000396777683165, bias: -0.4646159300342951}
      inter_leg: {phi_t_st: -0.02449279742915862, phi_il: -0.023823762987419575, phi_k_st: 0.06325153991267224, phi_k_sw: -0.182310759926565, phi_a_st: 0.0524322987663696, dphi_il: -0.17934520654387476, bias: 0.5216814931725778}
      stance_knee: {phi_k_st: -0.020977296011302677, dphi_k_st: 0.07664572247529709, bias: 0.09117219569235002}
      swing_knee: {phi_k_sw: 0.07319059201619085, dphi_k_sw: 0.03480973217237555, bias: -0.11715246943602577}
      stance_ankle: {phi_b: -0.031213191958904166, phi_k_st: 0.012488120686129704, phi_a_st: 0.054950335012266385, phi_a_sw: 0.11763222723229606, dphi_t_st: -0.056139487095014484, dphi_il: -0.005802841365288108, dphi_k_st: 0.030573498549789684, dphi_a_st: -0.0032244207880551727, dphi_a_sw: 0.006525690101819526, bias: -0.5297665836555595}
      swing_ankle: {phi_a_sw: 0.01222859022580359, dphi_a_sw: -0.07422600591449946, bias: 0.08594247481635299}
      hip_adduction: {phi_a_st: 0.1650988048254696, dphi_a_st: 0.024067229906133344, phi_roll: -0.018424511532352916, phi_yaw: -0.10467189401485288, phi_add: 0.09233638939847331, dphi_roll: 0.14864169590819148, dphi_yaw: 0.011314597031303286, dphi_add: -0.11926064803316704, bias: 0.24219777085170333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9096600492036399, inter_leg: 0.9832190934423704, stance_knee: 1.048190499106853, swing_knee: 0.8236501941834452, stance_ankle: 1.0383441144196397, swing_ankle: 0.9643355325379904, hip_adduction: 0.9577590842449821}
    pd_gains:
      upper_body: {kp: 36.89743214435869, kd: 1.1317251039423473}
      inter_leg: {kp: 28.07409250757832, kd: 0.2240272621380505}
      stance_knee: {kp: 39.65992496753329, kd: 1.320333308696541}
      swing_knee: {kp: 2.7357681551691506, kd: 0.0752455267891788}
      stance_ankle: {kp: 34.4575751540543, kd: 0.36553334010877564}
      swing_ankle: {kp: 6.763097705506247, kd: 0.45296494831117534}
      hip_adduction: {kp: 15.50399172070065, kd: 1.0262342457008526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050455692582469056, phi_a_st: -0.2140815840810672, dphi_b: -0.029663105536340786, dphi_k_st: 0.06259265301422581, dphi_k_sw: -0.0429988418124375, dphi_a_st: 0.024974844759886247, bias: -0.4880946157397874}
      inter_leg: {phi_t_st: -0.03171803762267999, phi_il: 0.03297079073993266, phi_k_st: 0.07276779267650971, phi_k_sw: -0.20814672262692469, phi_a_st: 0.07671795280343628, dphi_il: -0.21177917538147353, bias: 0.5270204342718359}
      stance_knee: {phi_k_st: -0.02587527409349272, dphi_k_st: 0.08391612918702805, bias: 0.09821751978866404}
      swing_knee: {phi_k_sw: 0.08655254909359121, dphi_k_sw: 0.03426293679697644, bias: -0.12652609447823449}
      stance_ankle: {phi_b: -0.02121259008011943, phi_k_st: 4.875509610512531e-05, phi_a_st: 0.05349293540004815, phi_a_sw: 0.10066120397994585, dphi_t_st: -0.08591456791981827, dphi_il: -0.018558017220432873, dphi_k_st: 0.01947778261186566, dphi_a_st: -0.004114792987349762, dphi_a_sw: 0.013920219372811102, bias: -0.5422196342279856}
      swing_ankle: {phi_a_sw: 0.008975097521351602, dphi_a_sw: -0.07740009077205312, bias: 0.08221228048116805}
      hip_adduction: {phi_a_st: 0.18067368648374144, dphi_a_st: 0.026184583559922363, phi_roll: 0.02534835371063923, phi_yaw: -0.09763145954950385, phi_add: 0.08846013772329728, dphi_roll: 0.14867318558400253, dphi_yaw: 0.006605946627169868, dphi_add: -0.10962969107382287, bias: 0.24771884585756757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9258258948375666, inter_leg: 0.9772482280402833, stance_knee: 1.062507345593231, swing_knee: 0.8453960139854411, stance_ankle: 1.039539560888592, swing_ankle: 0.9667703243791081, hip_adduction: 0.963575228085242}
    pd_gains:
      upper_body: {kp: 36.859036501039846, kd: 1.1299743793864971}
      inter_leg: {kp: 28.06239211449494, kd: 0.20227188345449096}
      stance_knee: {kp: 39.66694827855073, kd: 1.2789573637526084}
      swing_knee: {kp: 2.728295290717782, kd: 0.06775686745422442}
      stance_ankle: {kp: 34.445865433167505, kd: 0.3874423138844294}
      swing_ankle: {kp: 6.792946236916564, kd: 0.4442147187433358}
      hip_adduction: {kp: 15.545463266732176, kd: 1.027381800952024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0384875923194059, phi_a_st: -0.19412999995394303, dphi_b: -0.01294859342571854, dphi_k_st: 0.06555031942242212, dphi_k_sw: -0.037718400051917726, dphi_a_st: 0.010123094919316122, bias: -0.4730796363626389}
      inter_leg: {phi_t_st: -0.03844199292123825, phi_il: 0.032428145818348554, phi_k_st: 0.06028668840433304, phi_k_sw: -0.17702625597683624, phi_a_st: 0.03401543106012442, dphi_il: -0.18758177433811757, bias: 0.5304226835423806}
      stance_knee: {phi_k_st: 0.0038645861149165395, dphi_k_st: 0.06949702358659474, bias: 0.06896699203538287}
      swing_knee: {phi_k_sw: 0.08813898285664892, dphi_k_sw: 0.03766341076084068, bias: -0.16218010425844628}
      stance_ankle: {phi_b: -0.014880525453229392, phi_k_st: 0.010758781734689813, phi_a_st: 0.04867253154358553, phi_a_sw: 0.11131065979192241, dphi_t_st: -0.05790579256995619, dphi_il: 0.0011180668908031977, dphi_k_st: 0.031084559239228485, dphi_a_st: -0.010363812165124189, dphi_a_sw: -0.019475784486937424, bias: -0.5524047368631012}
      swing_ankle: {phi_a_sw: 0.04883206346490724, dphi_a_sw: -0.09979089915887264, bias: 0.06911158861023106}
      hip_adduction: {phi_a_st: 0.1734596683953147, dphi_a_st: 0.040987512158128334, phi_roll: 0.05486797175989938, phi_yaw: -0.09909973236694135, phi_add: 0.11240115083630732, dphi_roll: 0.11806605856476678, dphi_yaw: 0.034732352114273314, dphi_add: -0.13533789275725064, bias: 0.22988027217535806}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438869845894312, inter_leg: 0.9607083326364935, stance_knee: 1.0483397031103854, swing_knee: 0.8195752073833308, stance_ankle: 1.0187715015262744, swing_ankle: 0.9898986707972712, hip_adduction: 1.02215400047063}
    pd_gains:
      upper_body: {kp: 36.870870069361835, kd: 1.1446322833962024}
      inter_leg: {kp: 28.04702681445642, kd: 0.21351206850980975}
      stance_knee: {kp: 39.63904546084555, kd: 1.2791464460257749}
      swing_knee: {kp: 2.7514514311202793, kd: 0.08985402097216187}
      stance_ankle: {kp: 34.459151084471266, kd: 0.35607316184362037}
      swing_ankle: {kp: 6.808909923379721, kd: 0.4601912398920482}
      hip_adduction: {kp: 15.52496946704605, kd: 1.0294774522974648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04747074759255975, phi_a_st: -0.20153526725861168, dphi_b: -0.022513977186745755, dphi_k_st: 0.09101798844833547, dphi_k_sw: -0.019459586504868967, dphi_a_st: 0.0013341845891508787, bias: -0.46360265101574827}
      inter_leg: {phi_t_st: -0.032907733457866906, phi_il: -0.010023432899362857, phi_k_st: 0.07125796415104986, phi_k_sw: -0.18606502004584186, phi_a_st: 0.06382648973072574, dphi_il: -0.1787153275541427, bias: 0.5277381134676655}
      stance_knee: {phi_k_st: -0.001978623354411891, dphi_k_st: 0.09660670476139012, bias: 0.08753625160182917}
      swing_knee: {phi_k_sw: 0.04614545911071383, dphi_k_sw: 0.02140082619513423, bias: -0.12390970726677446}
      stance_ankle: {phi_b: -0.0523023807521225, phi_k_st: 0.00953378633704836, phi_a_st: 0.06572750482466129, phi_a_sw: 0.12113521036306532, dphi_t_st: -0.0615546732715908, dphi_il: -0.002149495003686346, dphi_k_st: 0.019667327217436276, dphi_a_st: -0.017995482028242797, dphi_a_sw: -0.006349514201030106, bias: -0.5819647731325233}
      swing_ankle: {phi_a_sw: -0.08099588146676003, dphi_a_sw: -0.07736783828302828, bias: 0.06949617568296534}
      hip_adduction: {phi_a_st: 0.2092112064339552, dphi_a_st: 0.05051193979516386, phi_roll: -0.005710689189770908, phi_yaw: -0.09392100752997071, phi_add: 0.10564672357393629, dphi_roll: 0.16495808111705937, dphi_yaw: 0.06966745010231847, dphi_add: -0.1165702985773731, bias: 0.22750341785570918}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9475505908740761, inter_leg: 0.9812220876403018, stance_knee: 1.0400912690871134, swing_knee: 0.8475219801991678, stance_ankle: 1.0200473556111382, swing_ankle: 0.9873544625655657, hip_adduction: 1.0141678955085467}
    pd_gains:
      upper_body: {kp: 36.895233772152814, kd: 1.1249994480064847}
      inter_leg: {kp: 28.05384822073901, kd: 0.22078678281826808}
      stance_knee: {kp: 39.643370571119796, kd: 1.2951139443926054}
      swing_knee: {kp: 2.756504944233876, kd: 0.07733379713788317}
      stance_ankle: {kp: 34.48696569498219, kd: 0.3799315399209966}
      swing_ankle: {kp: 6.795415821216869, kd: 0.46910415817831985}
      hip_adduction: {kp: 15.516264460381818, kd: 1.0544382626709927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05638130328750761, phi_a_st: -0.1902772807109199, dphi_b: -0.02578123546441591, dphi_k_st: 0.09576048361214318, dphi_k_sw: -0.0405602632487497, dphi_a_st: 0.012744824884681358, bias: -0.46565919111683224}
      inter_leg: {phi_t_st: -0.03705247430229295, phi_il: -0.026179603416947982, phi_k_st: 0.06916859997595999, phi_k_sw: -0.21377390345513675, phi_a_st: 0.04274814941411684, dphi_il: -0.2112294120153175, bias: 0.525741285049865}
      stance_knee: {phi_k_st: -0.006096119484172404, dphi_k_st: 0.048193720643913175, bias: 0.09211226304639948}
      swing_knee: {phi_k_sw: 0.07579707239566673, dphi_k_sw: 0.04159253680422135, bias: -0.15207889953105835}
      stance_ankle: {phi_b: -0.04966648046236828, phi_k_st: 0.03059511976133669, phi_a_st: 0.0299731887503693, phi_a_sw: 0.10882613411655934, dphi_t_st: -0.056421257130972756, dphi_il: -0.007349281496039426, dphi_k_st: 0.009225524483532083, dphi_a_st: -0.021751467866456934, dphi_a_sw: 0.002325910290365851, bias: -0.5708012179357935}
      swing_ankle: {phi_a_sw: 0.043961965238460333, dphi_a_sw: -0.0978218442204721, bias: 0.0859143143498995}
      hip_adduction: {phi_a_st: 0.1734679017278069, dphi_a_st: 0.008482750252309162, phi_roll: 0.05020239658500922, phi_yaw: -0.1067899248242099, phi_add: 0.08491432565942451, dphi_roll: 0.14803978893933903, dphi_yaw: 0.016844986772055027, dphi_add: -0.12069278835400024, bias: 0.24684477863407328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270156791669647, inter_leg: 0.9740143626877742, stance_knee: 1.071422735618766, swing_knee: 0.8619677475127184, stance_ankle: 1.0369164716239163, swing_ankle: 1.0105737432051844, hip_adduction: 0.9766642103458101}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1010711528803954}
      inter_leg: {kp: 28.056768078261697, kd: 0.19328343675001686}
      stance_knee: {kp: 39.63850648934836, kd: 1.2801730594426917}
      swing_knee: {kp: 2.7343030141326397, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.44928884125676, kd: 0.3627037785456878}
      swing_ankle: {kp: 6.793812380272949, kd: 0.4529322318357433}
      hip_adduction: {kp: 15.525860438707364, kd: 1.0086115824025517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04787283676647311, phi_a_st: -0.20189852517911083, dphi_b: -0.018411272498042044, dphi_k_st: 0.061524793272120626, dphi_k_sw: -0.017402789990091972, dphi_a_st: 0.0195910955083809, bias: -0.4494400089021973}
      inter_leg: {phi_t_st: -0.018192301587988992, phi_il: 0.021991687656846955, phi_k_st: 0.050697752424347715, phi_k_sw: -0.17517229696566758, phi_a_st: 0.06901849516596228, dphi_il: -0.21398947297328966, bias: 0.5431461143526156}
      stance_knee: {phi_k_st: -0.013213393230457794, dphi_k_st: 0.11498604658526312, bias: 0.08717915648624254}
      swing_knee: {phi_k_sw: 0.07945389895197971, dphi_k_sw: 0.01621516983748959, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.06096258923437798, phi_k_st: 0.01899234784298293, phi_a_st: 0.034560873662688424, phi_a_sw: 0.12065590651092203, dphi_t_st: -0.07306509230474321, dphi_il: -0.008409695973799468, dphi_k_st: 0.012492722769741105, dphi_a_st: 0.010645159254551333, dphi_a_sw: 0.0062261342944021705, bias: -0.5657727636466471}
      swing_ankle: {phi_a_sw: -0.013865790478579337, dphi_a_sw: -0.07314940734009115, bias: 0.07057907478792343}
      hip_adduction: {phi_a_st: 0.2068344900628594, dphi_a_st: 0.05685932297612294, phi_roll: -0.006702649677024017, phi_yaw: -0.12564447302211018, phi_add: 0.10398570454435663, dphi_roll: 0.16677244144481665, dphi_yaw: 0.02164184426783772, dphi_add: -0.0890280012207327, bias: 0.2690802964895824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214679598183407, inter_leg: 0.96902586411921, stance_knee: 1.0322894848311832, swing_knee: 0.8590773042858751, stance_ankle: 1.0626613185442477, swing_ankle: 0.9775173963530468, hip_adduction: 0.9588789210801684}
    pd_gains:
      upper_body: {kp: 36.88933877945478, kd: 1.1332779197439466}
      inter_leg: {kp: 28.066272847606594, kd: 0.20698377994081435}
      stance_knee: {kp: 39.63530799148578, kd: 1.311050858037345}
      swing_knee: {kp: 2.746571892013354, kd: 0.06724709503620295}
      stance_ankle: {kp: 34.460324590783685, kd: 0.361475153926546}
      swing_ankle: {kp: 6.793812380272949, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.509909143942176, kd: 1.0389372900921419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04287144416716396, phi_a_st: -0.19951767149160285, dphi_b: -0.02984112010145095, dphi_k_st: 0.06677836636393066, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.0017423985553174596, bias: -0.4692301416832705}
      inter_leg: {phi_t_st: -0.03926991816869508, phi_il: -0.0219158901020657, phi_k_st: 0.06563541835505783, phi_k_sw: -0.20843855795957492, phi_a_st: 0.05099879250314228, dphi_il: -0.19595102804782497, bias: 0.5363507525669051}
      stance_knee: {phi_k_st: -0.01358921794200844, dphi_k_st: 0.07695021919273948, bias: 0.08640433232572255}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.005410991227947141, bias: -0.12338540343952234}
      stance_ankle: {phi_b: -0.024746194667111948, phi_k_st: 0.03660742707390342, phi_a_st: 0.03170518582256286, phi_a_sw: 0.1135889384397881, dphi_t_st: -0.0765458941669543, dphi_il: -0.01546193927798312, dphi_k_st: 0.022141325715578017, dphi_a_st: -0.0058089292744117225, dphi_a_sw: 0.005367361748945141, bias: -0.5427481581743269}
      swing_ankle: {phi_a_sw: 0.04355456106306276, dphi_a_sw: -0.08384939953401514, bias: 0.08589779837767249}
      hip_adduction: {phi_a_st: 0.2098961391016791, dphi_a_st: 0.05027064565265661, phi_roll: -0.004575168240231209, phi_yaw: -0.09851077744211803, phi_add: 0.08715517198751964, dphi_roll: 0.15030277109538903, dphi_yaw: 0.025792512087049593, dphi_add: -0.12022712046299257, bias: 0.24924944754901796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337148611231673, inter_leg: 0.97020760321767, stance_knee: 0.9890454189442546, swing_knee: 0.8423401576572483, stance_ankle: 1.050795606018623, swing_ankle: 0.9567808549598222, hip_adduction: 0.9540866103010545}
    pd_gains:
      upper_body: {kp: 36.9054822547551, kd: 1.1261589358518416}
      inter_leg: {kp: 28.090277929134626, kd: 0.19894681784839505}
      stance_knee: {kp: 39.67017586492276, kd: 1.2770035730592908}
      swing_knee: {kp: 2.7398676771333887, kd: 0.08566833131982397}
      stance_ankle: {kp: 34.48936032557639, kd: 0.3885137694398892}
      swing_ankle: {kp: 6.795465709093514, kd: 0.4461305223595836}
      hip_adduction: {kp: 15.539958015728448, kd: 1.0457982887915687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04051943407133625, phi_a_st: -0.1964097398573633, dphi_b: -0.034013092092937354, dphi_k_st: 0.049417554186724576, dphi_k_sw: -0.03639788643000984, dphi_a_st: 0.013189709199975454, bias: -0.46797720948136307}
      inter_leg: {phi_t_st: -0.043560870400066835, phi_il: -0.022938923508516295, phi_k_st: 0.07263974128336068, phi_k_sw: -0.17791302170258977, phi_a_st: 0.0516308607564626, dphi_il: -0.17909223570499255, bias: 0.5176472849990871}
      stance_knee: {phi_k_st: -0.016053969715249347, dphi_k_st: 0.09728504229893915, bias: 0.0894546272598171}
      swing_knee: {phi_k_sw: 0.08057488483067493, dphi_k_sw: 0.032925543833112476, bias: -0.1193023555281946}
      stance_ankle: {phi_b: -0.026181819359537777, phi_k_st: 0.019420509479641978, phi_a_st: 0.059761129461689946, phi_a_sw: 0.10940474987541596, dphi_t_st: -0.0628309925913991, dphi_il: -2.978575325646854e-05, dphi_k_st: 0.02007591327652199, dphi_a_st: -0.0044820861862277205, dphi_a_sw: 0.005104035901129634, bias: -0.5297514927064312}
      swing_ankle: {phi_a_sw: -0.058631476745743136, dphi_a_sw: -0.0951084893324764, bias: 0.09078089669186044}
      hip_adduction: {phi_a_st: 0.16008190570436778, dphi_a_st: 0.027777513982393892, phi_roll: 0.006131587170614967, phi_yaw: -0.09922587863069854, phi_add: 0.09413838278989804, dphi_roll: 0.1479438633142462, dphi_yaw: 0.013037016102381477, dphi_add: -0.12529489778932026, bias: 0.22342179631994544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261199802239999, inter_leg: 0.9756478995551137, stance_knee: 1.0500981899429758, swing_knee: 0.8418231316706908, stance_ankle: 1.0323349663519221, swing_ankle: 0.9599783015862027, hip_adduction: 0.9588366168057774}
    pd_gains:
      upper_body: {kp: 36.90267870768011, kd: 1.1049964171700566}
      inter_leg: {kp: 28.055460768393058, kd: 0.22210383923453153}
      stance_knee: {kp: 39.64134640722478, kd: 1.3206071220700664}
      swing_knee: {kp: 2.725959194552906, kd: 0.06569593736612012}
      stance_ankle: {kp: 34.461001901458985, kd: 0.3612178570877559}
      swing_ankle: {kp: 6.7608988431148305, kd: 0.46592661848377037}
      hip_adduction: {kp: 15.54139346229296, kd: 1.0295552777312678}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04499111553880279, phi_a_st: -0.19450934105014772, dphi_b: -0.02894175578352986, dphi_k_st: 0.05195231657206654, dphi_k_sw: -0.03822660513830173, dphi_a_st: 0.017396369130380045, bias: -0.4773047150382273}
      inter_leg: {phi_t_st: -0.033564682569354624, phi_il: -0.019308637428397325, phi_k_st: 0.05443010744683176, phi_k_sw: -0.20609083547824747, phi_a_st: 0.07441731081333772, dphi_il: -0.21154244240361472, bias: 0.5248505591858672}
      stance_knee: {phi_k_st: -0.020977296011302677, dphi_k_st: 0.07664572247529709, bias: 0.0853590155133232}
      swing_knee: {phi_k_sw: 0.08914437101912347, dphi_k_sw: 0.04134180618508488, bias: -0.11715246943602577}
      stance_ankle: {phi_b: -0.03008883969557347, phi_k_st: 0.012488120686129704, phi_a_st: 0.05434449391976436, phi_a_sw: 0.11763222723229606, dphi_t_st: -0.056139487095014484, dphi_il: -0.018988183154229937, dphi_k_st: 0.021659830373876202, dphi_a_st: -0.002170059169097125, dphi_a_sw: 0.013306457323135987, bias: -0.5295126950949609}
      swing_ankle: {phi_a_sw: 0.04941011826125168, dphi_a_sw: -0.07422600591449946, bias: 0.06252799576722315}
      hip_adduction: {phi_a_st: 0.20677067161800503, dphi_a_st: 0.025707336688815686, phi_roll: 0.02617852493199007, phi_yaw: -0.10529446821837704, phi_add: 0.09745514480614983, dphi_roll: 0.14970200707070824, dphi_yaw: 0.021961467927979372, dphi_add: -0.12860597301149246, bias: 0.24219777085170333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342286014130737, inter_leg: 1.0048498712664826, stance_knee: 1.0340106527703694, swing_knee: 0.8743975126408661, stance_ankle: 1.0155190595942016, swing_ankle: 0.9623482843968318, hip_adduction: 1.000400097467758}
    pd_gains:
      upper_body: {kp: 36.89523947764595, kd: 1.1292314461153414}
      inter_leg: {kp: 28.03863810191292, kd: 0.21114216359907073}
      stance_knee: {kp: 39.65424360617455, kd: 1.271739203832301}
      swing_knee: {kp: 2.741206891910435, kd: 0.08967835685371932}
      stance_ankle: {kp: 34.47131182275743, kd: 0.36156294216048956}
      swing_ankle: {kp: 6.814111458658316, kd: 0.47824578905465953}
      hip_adduction: {kp: 15.522061934269267, kd: 1.0332656610166338}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039448193773189755, phi_a_st: -0.17774510753476502, dphi_b: -0.04983577702089562, dphi_k_st: 0.06748351026514321, dphi_k_sw: -0.0465645222058928, dphi_a_st: 0.02003621963043637, bias: -0.44678195508707175}
      inter_leg: {phi_t_st: -0.027434404982229176, phi_il: -0.018346389899876095, phi_k_st: 0.06349638608682857, phi_k_sw: -0.2026929889420203, phi_a_st: 0.04605674372834796, dphi_il: -0.1882296975645498, bias: 0.5318995813671124}
      stance_knee: {phi_k_st: -0.023340733498342803, dphi_k_st: 0.10838820113420045, bias: 0.07138422706651765}
      swing_knee: {phi_k_sw: 0.07358418496005739, dphi_k_sw: 0.04564252745892593, bias: -0.11996785535740932}
      stance_ankle: {phi_b: -0.06038220236697323, phi_k_st: 0.025788446578664234, phi_a_st: 0.03824556051641911, phi_a_sw: 0.1266419096663638, dphi_t_st: -0.06803672352975024, dphi_il: -0.01486339124871785, dphi_k_st: 0.039145201826670986, dphi_a_st: -0.0004248398885962866, dphi_a_sw: -0.006176384273146698, bias: -0.560898108519674}
      swing_ankle: {phi_a_sw: -0.06645994514535353, dphi_a_sw: -0.07355085613287878, bias: 0.053117298292880005}
      hip_adduction: {phi_a_st: 0.20543397764817364, dphi_a_st: 0.045670733412247276, phi_roll: 0.0018064904511052669, phi_yaw: -0.1018453637513868, phi_add: 0.05907670175151169, dphi_roll: 0.15055449701495208, dphi_yaw: 0.025178215567323435, dphi_add: -0.11418420683361909, bias: 0.25117398834811133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247746126171431, inter_leg: 0.9698626326766634, stance_knee: 1.0337526066734144, swing_knee: 0.8571086149393661, stance_ankle: 1.029929842698431, swing_ankle: 1.0087290993266567, hip_adduction: 0.9692670537065047}
    pd_gains:
      upper_body: {kp: 36.90739471332213, kd: 1.1031391235598065}
      inter_leg: {kp: 28.04620530212244, kd: 0.21321608277826043}
      stance_knee: {kp: 39.658680605765376, kd: 1.280251418466261}
      swing_knee: {kp: 2.746187288473768, kd: 0.07766377718168783}
      stance_ankle: {kp: 34.46861001483638, kd: 0.3659752971072968}
      swing_ankle: {kp: 6.792248688143511, kd: 0.4443484418680761}
      hip_adduction: {kp: 15.534793326785199, kd: 1.0337249194026172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04967349816813344, phi_a_st: -0.2012466188369545, dphi_b: -0.03159946984307486, dphi_k_st: 0.06248086076501069, dphi_k_sw: -0.016268825582449853, dphi_a_st: 0.026339786278442252, bias: -0.46001960340036746}
      inter_leg: {phi_t_st: -0.018471190974197426, phi_il: -0.009326124686040847, phi_k_st: 0.0453850526798281, phi_k_sw: -0.19641316065789383, phi_a_st: 0.06445734061604552, dphi_il: -0.21962772099706135, bias: 0.5475808775263119}
      stance_knee: {phi_k_st: -0.012822827056060575, dphi_k_st: 0.11121571636517436, bias: 0.0790144147242709}
      swing_knee: {phi_k_sw: 0.0857638196431366, dphi_k_sw: 0.020108043023578097, bias: -0.13194212070707317}
      stance_ankle: {phi_b: -0.06125149008938693, phi_k_st: 0.025576457346909394, phi_a_st: 0.039987520857466985, phi_a_sw: 0.11340686491103838, dphi_t_st: -0.07033538427065604, dphi_il: -0.028007187430609096, dphi_k_st: 0.032044418248387586, dphi_a_st: 0.01908908161591274, dphi_a_sw: -0.003730667370647719, bias: -0.5548078408257482}
      swing_ankle: {phi_a_sw: 0.01503157313709251, dphi_a_sw: -0.0898091684306141, bias: 0.061794402693744976}
      hip_adduction: {phi_a_st: 0.20755162131722324, dphi_a_st: 0.03542930483516057, phi_roll: -0.028914014371350705, phi_yaw: -0.09829929794766609, phi_add: 0.1071397322573795, dphi_roll: 0.14960153040728227, dphi_yaw: 0.016331359551468097, dphi_add: -0.10002995878883388, bias: 0.21923258773855905}

winners:
  {}
winner_tournament_mean:
  {}
checksum: f356d725c795fd60
