lrwalk_checkpoint: 1
config_hash: 8aa1e463598641d8
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 0
stage_generation: 271
generation: 271
evaluations: 40650
generation_rows: 271
stage_started: true
elite_fitness: [9.82930224444721, 7.250432073023009, 37.67741708655546, 26.257840615447428, 36.27981857778906, 39.055168602189376, 42.750500749969014, 37.50596371665261, 40.874075806227424, 42.337677607694296, 42.16375198255687, 42.91010388981067, 44.408755598505614, 45.77371810923913, 44.67389597258717, 41.29707250560279, 42.086281553025806, 41.8257667639023, 41.83444668185738, 40.902652420015215, 41.924301617054184, 41.41347794206228, 42.26018858762835, 42.02918563821016, 42.46598679914554, 43.17100254301648, 42.59596128187252, 43.50947043046, 43.78204326581575, 43.299001879769875, 44.769823182904325, 44.78434507256059, 43.64047911188142, 43.51627051860597, 43.85744788832912, 44.631864952196835, 44.90977057662046, 45.99169240251143, 46.09841535213972, 46.18640954565074, 46.500888295358614, 46.258836470161796, 46.253766363054964, 47.38548635937302, 48.210168364113095, 48.69762384955756, 48.48033328445318, 48.96001507616808, 48.48816906861622, 49.256251492202594, 50.4814411352709, 50.438175713763016, 51.08109792664849, 50.37417423375167, 51.18106784837116, 53.0855699065278, 51.862717398399546, 52.142344377747484, 52.30074503833633, 52.77033301549547, 53.37944955571705, 53.038923385336986, 54.46492364645005, 54.70781379120385, 55.06396688484611, 54.81123390717188, 57.45910321109007, 55.38760564782097, 57.06928650336027, 57.37032947151952, 59.14659419523773, 58.35565969623145, 57.96949766474979, 59.52527162544187, 58.254102420315576, 59.348365079041116, 59.35401290225078, 60.0769318739325, 60.37297415562549, 59.98832102549571, 60.118675238338234, 60.09833416185738, 59.822786548232095, 60.70218531041184, 59.74999515040254, 60.447016793126174, 60.735006744816154, 60.99684704843789, 60.370049271947714, 60.296010500415235, 60.15144611615825, 60.87407065476684, 60.592667539228366, 61.17318255266902, 60.49834299524076, 60.95831974413435, 62.60819572418298, 60.268492120915504, 60.977182924263815, 60.94451884618659, 60.80100652764024, 60.91383368342832, 61.20795948196007, 61.100332411424404, 62.36689367174068, 61.907804029891686, 62.18552473720957, 61.94796088852402, 62.27688627295655, 62.05937048360652, 61.489101715705466, 63.31641228703396, 61.87616694819939, 61.91787474172433, 62.096823148950136, 60.976426041861664, 61.650822213629965, 62.91362643285123, 61.56072775513978, 61.41913052946661, 61.62383929313895, 61.783177456063996, 62.167627861625846, 61.52934985527105, 62.721622453063866, 61.822471986620236, 61.844254537748355, 62.37098547188532, 62.269076323198746, 61.6363944413552, 62.07435411603745, 62.021754097597395, 61.78370044215701, 62.585975534424165, 62.374735777707066, 62.42017047410095, 62.46344650983485, 62.596191304295814, 63.048983943531105, 62.19284918232045, 61.79405694794281, 61.78382154067473, 61.51972536283158, 63.09399291311472, 61.85092251023459, 62.231357813136185, 62.76770355168333, 62.114393825044566, 62.701268686771265, 62.996274502699215, 62.215425075199256, 61.73129432967146, 63.372577776421565, 64.03658588718797, 62.33915282031538, 64.0782333366004, 63.59902759771014, 62.96218161361974, 62.59561399486941, 63.102417796071606, 62.634319261909305, 62.86213681805301, 63.15769321314746, 63.44532553379394, 63.30489038190179, 63.24500768704166, 62.7613829251984, 63.115644704843206, 62.954083215077546, 64.03720687528218, 64.56101546932295, 63.31456557317901, 63.95502754427282, 62.62619672004207, 63.546830842296046, 63.98468211768641, 64.44887950914469, 63.510185911180116, 64.51820070563042, 63.51886559873882, 64.78872212032289, 64.33520799533612, 64.16808371307692, 63.92933836304377, 64.4381958562669, 63.88298414751137, 63.77410811811123, 63.03531984051996, 63.24420359373367, 63.11704121622321, 64.50875000701357, 64.06528722073094, 63.88396372559198, 63.73803522210141, 63.62681097637864, 63.42817023276942, 64.72177715678826, 64.27124835701113, 64.37638994448272, 64.25691130983039, 64.91332540902373, 64.911834701715, 65.5235073050814, 65.16618537908171, 64.85394891861945, 64.9634017874979, 64.4523322278301, 64.26778391158423, 65.38684317272555, 64.94185162689904, 64.81182104737253, 64.43279726631667, 64.67299007232631, 64.27607527097202, 65.10064970175665, 64.44743769021339, 65.93214997223711, 65.10208224777267, 64.96842693593304, 64.45290366625602, 64.71165492981147, 64.48491317770704, 64.93253305633084, 65.24566288855195, 65.0057791767617, 64.354943534039, 63.37119975033555, 64.4524762575638, 65.28982645269399, 65.23509786840185, 64.72712144023993, 64.96727598350051, 64.05922124361896, 64.45554545585536, 64.3648057604749, 63.30371374422939, 64.51338986752953, 63.803182832565966, 64.71568337466095, 64.48908529110517, 64.89909858318327, 64.07454145366516, 63.8938730928146, 63.195940177683596, 63.10575727218396, 63.62838482416201, 64.36060769163542, 64.70733291905566, 63.75966038579428, 65.38207601646126, 65.30852182598326, 65.03387137512254, 63.71561058688898, 64.4058822282398, 66.23948792948488, 65.74895539001281, 65.27623168179502, 65.54364192972652, 65.1803150299179, 65.03978060913379, 65.70397871526927, 65.2626346184303, 65.73527268689261, 66.38818303086033, 66.48565788949234, 65.88505818614081, 65.59588303413763, 64.97240093389308, 66.65345494724724, 65.70586000299787, 66.51142873829183]
previous_elite_fitness: []
elite_generation: [221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267, 268, 269, 270]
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
    learning_rates: {upper_body: 0.9433832676130863, inter_leg: 0.9505369043276365, stance_knee: 0.9944363506814746, swing_knee: 0.8424473989172092, stance_ankle: 1.054128912286193, swing_ankle: 0.9731333427972094, hip_adduction: 0.9887928201932363}
    pd_gains:
      upper_body: {kp: 36.87129324490297, kd: 1.14696090988638}
      inter_leg: {kp: 28.039163184277804, kd: 0.2001294313665963}
      stance_knee: {kp: 39.63259078917482, kd: 1.3216872904442467}
      swing_knee: {kp: 2.736447899596913, kd: 0.07787467227538461}
      stance_ankle: {kp: 34.47406674289882, kd: 0.39843742151512285}
      swing_ankle: {kp: 6.757436032489597, kd: 0.455890830918798}
      hip_adduction: {kp: 15.53130519483029, kd: 1.0482077148235571}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03584272157073457, phi_a_st: -0.20739414558980043, dphi_b: -0.025981111036992455, dphi_k_st: 0.044340295850268045, dphi_k_sw: -0.04986812370599595, dphi_a_st: -0.004349374280375702, bias: -0.47889699844632166}
      inter_leg: {phi_t_st: -0.05156124943933453, phi_il: -0.0025125023178280788, phi_k_st: 0.0839787838566195, phi_k_sw: -0.2114271042662289, phi_a_st: 0.053776675958918135, dphi_il: -0.1860789954706044, bias: 0.5201799057945998}
      stance_knee: {phi_k_st: -0.011816667886339428, dphi_k_st: 0.08494153249326673, bias: 0.0866325986579463}
      swing_knee: {phi_k_sw: 0.07485784000160312, dphi_k_sw: 0.008670132734385206, bias: -0.1440329235818986}
      stance_ankle: {phi_b: -0.044098190766931264, phi_k_st: 0.036462752595269626, phi_a_st: 0.05616846641376706, phi_a_sw: 0.0895335567994103, dphi_t_st: -0.061164247098104495, dphi_il: -0.007789327960182983, dphi_k_st: 0.022262038965278765, dphi_a_st: 0.0019259714410863166, dphi_a_sw: -0.010373857979105703, bias: -0.5523130925207327}
      swing_ankle: {phi_a_sw: 0.02834133317662126, dphi_a_sw: -0.08637737872957364, bias: 0.09243055493894294}
      hip_adduction: {phi_a_st: 0.16240920811212828, dphi_a_st: 0.0018401206468215223, phi_roll: 0.015467639630229093, phi_yaw: -0.12041902641534506, phi_add: 0.0892354157114762, dphi_roll: 0.1447144619852226, dphi_yaw: 0.014570504216005612, dphi_add: -0.11871363270997104, bias: 0.2305249224145427}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531031043550975, inter_leg: 0.9740143626877742, stance_knee: 1.042312787577057, swing_knee: 0.8200533912926914, stance_ankle: 1.0369164716239163, swing_ankle: 0.9476125778786023, hip_adduction: 0.9767720410400325}
    pd_gains:
      upper_body: {kp: 36.86653922887971, kd: 1.1366775033324232}
      inter_leg: {kp: 28.049152001922483, kd: 0.19856891983746977}
      stance_knee: {kp: 39.65817898694146, kd: 1.285284066121381}
      swing_knee: {kp: 2.7345661190652057, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.47056496357631, kd: 0.3290522688603203}
      swing_ankle: {kp: 6.79957613488724, kd: 0.45768251065038784}
      hip_adduction: {kp: 15.546911601065926, kd: 1.034506899502193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039486424938200294, phi_a_st: -0.21279866359698002, dphi_b: -0.017625778376191666, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.05512296732917667, dphi_a_st: -0.0060448554637757, bias: -0.46412685521145836}
      inter_leg: {phi_t_st: -0.018192301587988992, phi_il: -0.011830705856175293, phi_k_st: 0.05195329827235285, phi_k_sw: -0.19326715324721505, phi_a_st: 0.06901849516596228, dphi_il: -0.21158017046297764, bias: 0.5466116170984788}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.11498604658526312, bias: 0.07635723482700665}
      swing_knee: {phi_k_sw: 0.062007894451524874, dphi_k_sw: 0.01621516983748959, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.03479146537212058, phi_k_st: 0.006356418524594839, phi_a_st: 0.044320855329623085, phi_a_sw: 0.10649654729298816, dphi_t_st: -0.05838858762639232, dphi_il: -0.017283187590544993, dphi_k_st: 0.01202352384774362, dphi_a_st: 0.0011693857354294654, dphi_a_sw: 0.0062261342944021705, bias: -0.5657727636466471}
      swing_ankle: {phi_a_sw: 0.042591912254267596, dphi_a_sw: -0.09944122285899158, bias: 0.0872218083551542}
      hip_adduction: {phi_a_st: 0.14863153746952462, dphi_a_st: 0.039498204561192456, phi_roll: 0.038752950520159604, phi_yaw: -0.10163196628548303, phi_add: 0.10398570454435663, dphi_roll: 0.1290399902479335, dphi_yaw: 0.016060888209377604, dphi_add: -0.12805145296892995, bias: 0.2256864615411429}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332392098889526, inter_leg: 0.9711170601737669, stance_knee: 1.0330890893001505, swing_knee: 0.8423759104530943, stance_ankle: 1.0579882133927532, swing_ankle: 0.9753424042417362, hip_adduction: 0.9933714408407225}
    pd_gains:
      upper_body: {kp: 36.870850533097396, kd: 1.1400943607021465}
      inter_leg: {kp: 28.035552399206686, kd: 0.18738448621359075}
      stance_knee: {kp: 39.65555132376453, kd: 1.3142887604129496}
      swing_knee: {kp: 2.74441085763428, kd: 0.08740609676769616}
      stance_ankle: {kp: 34.47459022014801, kd: 0.39230135976267744}
      swing_ankle: {kp: 6.765081291072918, kd: 0.46832736111090373}
      hip_adduction: {kp: 15.530842493947654, kd: 1.028987306381727}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033311911970352534, phi_a_st: -0.20814579132444105, dphi_b: -0.024615551565165858, dphi_k_st: 0.04753362536971395, dphi_k_sw: -0.05484403054241587, dphi_a_st: 0.00013507929893056495, bias: -0.47999424794488815}
      inter_leg: {phi_t_st: -0.019081391484177618, phi_il: -0.016443658531833702, phi_k_st: 0.05253257232887758, phi_k_sw: -0.19714556500161615, phi_a_st: 0.05230327879447293, dphi_il: -0.19747612460586453, bias: 0.5347669790789494}
      stance_knee: {phi_k_st: -0.029882882787827483, dphi_k_st: 0.09807599842750306, bias: 0.08390697554825723}
      swing_knee: {phi_k_sw: 0.07817261915930579, dphi_k_sw: 0.012486342204680407, bias: -0.1255441159399628}
      stance_ankle: {phi_b: -0.04133407297528821, phi_k_st: 0.019397760935862565, phi_a_st: 0.05076952488298056, phi_a_sw: 0.10101970441495307, dphi_t_st: -0.0550086642772101, dphi_il: -0.013889458166749028, dphi_k_st: 0.008257313923364224, dphi_a_st: -0.00398718988601036, dphi_a_sw: -0.004901079045141537, bias: -0.5655237558581857}
      swing_ankle: {phi_a_sw: 0.02008742189000161, dphi_a_sw: -0.08729473546351257, bias: 0.056158215397484695}
      hip_adduction: {phi_a_st: 0.21032157488387862, dphi_a_st: 0.03876000043196601, phi_roll: -0.011040441240255557, phi_yaw: -0.10813222652997241, phi_add: 0.08947499631479235, dphi_roll: 0.14817702090670387, dphi_yaw: 0.011955720270670597, dphi_add: -0.11190584116263491, bias: 0.23858003417686935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374302804746283, inter_leg: 0.96462145033986, stance_knee: 1.0282650438552918, swing_knee: 0.8580647473616748, stance_ankle: 1.0075801971335299, swing_ankle: 0.9689706207473114, hip_adduction: 0.9774480334575268}
    pd_gains:
      upper_body: {kp: 36.86303858321815, kd: 1.108426114307416}
      inter_leg: {kp: 28.04005560217164, kd: 0.20619981116008407}
      stance_knee: {kp: 39.64511776779024, kd: 1.284510787115101}
      swing_knee: {kp: 2.7381102964496993, kd: 0.08661776112806709}
      stance_ankle: {kp: 34.451879585165955, kd: 0.35348173755418527}
      swing_ankle: {kp: 6.758297112565233, kd: 0.452012374883049}
      hip_adduction: {kp: 15.530688777904516, kd: 1.0260651771269476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.027346565353639274, phi_a_st: -0.21788205306722638, dphi_b: -0.015380870174392852, dphi_k_st: 0.07219825199492538, dphi_k_sw: -0.043004373180849244, dphi_a_st: 0.03902292117790344, bias: -0.47285575105112077}
      inter_leg: {phi_t_st: -0.027035347650757935, phi_il: 0.0027291271055085694, phi_k_st: 0.06091340134099818, phi_k_sw: -0.20322167505517494, phi_a_st: 0.07866807934750997, dphi_il: -0.18228478595107275, bias: 0.5177097234613215}
      stance_knee: {phi_k_st: -0.003227002410015065, dphi_k_st: 0.11759939531841981, bias: 0.06189025066018054}
      swing_knee: {phi_k_sw: 0.07175558825295289, dphi_k_sw: -0.012046033297257522, bias: -0.12839614257661094}
      stance_ankle: {phi_b: -0.0203489281905718, phi_k_st: 0.023785092142260954, phi_a_st: 0.06574164988729383, phi_a_sw: 0.11911512861562172, dphi_t_st: -0.07645503111110867, dphi_il: 0.0016631321792027422, dphi_k_st: 0.0144063067239538, dphi_a_st: 0.005019354031712001, dphi_a_sw: -0.0021412584363958175, bias: -0.540283616891742}
      swing_ankle: {phi_a_sw: 0.05129699698053049, dphi_a_sw: -0.0894418649037708, bias: 0.08488406562247085}
      hip_adduction: {phi_a_st: 0.15241846897823308, dphi_a_st: 0.016581095662388294, phi_roll: 0.0020704133227303044, phi_yaw: -0.09787931615620796, phi_add: 0.10269843927054954, dphi_roll: 0.1554256273301258, dphi_yaw: 0.05698590002622806, dphi_add: -0.12346815063190761, bias: 0.22451026977980315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9450848489366871, inter_leg: 0.9725156621462804, stance_knee: 0.9821381153252087, swing_knee: 0.8555283243287063, stance_ankle: 1.0527948462250611, swing_ankle: 0.959281655667817, hip_adduction: 0.9919675628421994}
    pd_gains:
      upper_body: {kp: 36.868913392715534, kd: 1.1358092580734254}
      inter_leg: {kp: 28.093488029833924, kd: 0.19924390688494967}
      stance_knee: {kp: 39.64337356283289, kd: 1.2812932423049823}
      swing_knee: {kp: 2.738920411902035, kd: 0.06353943063671896}
      stance_ankle: {kp: 34.47365071024958, kd: 0.38796903853414133}
      swing_ankle: {kp: 6.757389118193976, kd: 0.46140815250308514}
      hip_adduction: {kp: 15.533003027425137, kd: 1.042137380187236}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04771635249158863, phi_a_st: -0.18996812594707244, dphi_b: -0.026647546567664465, dphi_k_st: 0.047502272976303786, dphi_k_sw: -0.06162167361922323, dphi_a_st: 0.002262375955021402, bias: -0.4660992693759228}
      inter_leg: {phi_t_st: -0.045167665034644935, phi_il: 0.024639328159083693, phi_k_st: 0.06536219792711664, phi_k_sw: -0.22071637626493998, phi_a_st: 0.05313611429226452, dphi_il: -0.174055554440294, bias: 0.5376958144942383}
      stance_knee: {phi_k_st: -0.014409715494966956, dphi_k_st: 0.08863833346751475, bias: 0.08223970833996547}
      swing_knee: {phi_k_sw: 0.07611096880404371, dphi_k_sw: 0.003556814283015584, bias: -0.1265815506781422}
      stance_ankle: {phi_b: -0.04474237654335714, phi_k_st: 0.02715438584927174, phi_a_st: 0.06219067215546576, phi_a_sw: 0.09997915273570897, dphi_t_st: -0.07607348515476142, dphi_il: -0.0030553077024879464, dphi_k_st: 0.024796622257199977, dphi_a_st: 0.012404444436888123, dphi_a_sw: 0.008131691195883604, bias: -0.5215518816342977}
      swing_ankle: {phi_a_sw: 0.020816516042838924, dphi_a_sw: -0.057565081227721755, bias: 0.08017865358906709}
      hip_adduction: {phi_a_st: 0.18344718920230976, dphi_a_st: 0.034796535738649666, phi_roll: 0.013644925939888109, phi_yaw: -0.11563735012714366, phi_add: 0.08338686812921715, dphi_roll: 0.1381605036444751, dphi_yaw: 0.018781426359538264, dphi_add: -0.10246954076097421, bias: 0.21663992704876517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9435715223562624, inter_leg: 0.9694949668897497, stance_knee: 1.0232209934591454, swing_knee: 0.8404105643923896, stance_ankle: 1.058625772654171, swing_ankle: 1.007830502356257, hip_adduction: 0.959428972475643}
    pd_gains:
      upper_body: {kp: 36.92471367083588, kd: 1.140987325571857}
      inter_leg: {kp: 28.055256055395848, kd: 0.20537769141648404}
      stance_knee: {kp: 39.58821939105488, kd: 1.280523307548506}
      swing_knee: {kp: 2.7459537540582137, kd: 0.07302446245882692}
      stance_ankle: {kp: 34.47408966029168, kd: 0.3709541909072846}
      swing_ankle: {kp: 6.784931864539808, kd: 0.45406868026709574}
      hip_adduction: {kp: 15.530815358428503, kd: 1.0339897086595762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050354016010762295, phi_a_st: -0.20194912017997255, dphi_b: -0.01839111107144495, dphi_k_st: 0.06052064176479427, dphi_k_sw: -0.02902702687179303, dphi_a_st: 0.006658779196468199, bias: -0.47902022867465194}
      inter_leg: {phi_t_st: -0.016257829565489167, phi_il: 0.01744018519567063, phi_k_st: 0.06447154100153757, phi_k_sw: -0.19936057700658177, phi_a_st: 0.0768104062495165, dphi_il: -0.19314420381110017, bias: 0.5482438030232913}
      stance_knee: {phi_k_st: -0.020703580862819218, dphi_k_st: 0.09567678623076951, bias: 0.09346896832043934}
      swing_knee: {phi_k_sw: 0.06794909284895774, dphi_k_sw: 0.004644897165455741, bias: -0.13210836762080333}
      stance_ankle: {phi_b: -0.053258251807994914, phi_k_st: 0.01285775329359566, phi_a_st: 0.04060541415818551, phi_a_sw: 0.12122073049144971, dphi_t_st: -0.0894243700002515, dphi_il: -0.018551714490434586, dphi_k_st: 0.015597904997395143, dphi_a_st: -0.013245637906541364, dphi_a_sw: 0.005504532712580468, bias: -0.5883724117550957}
      swing_ankle: {phi_a_sw: -0.0655945472232273, dphi_a_sw: -0.0740731236265661, bias: 0.061362270415695724}
      hip_adduction: {phi_a_st: 0.2066757333009624, dphi_a_st: 0.04107367848694496, phi_roll: -0.02232905445542097, phi_yaw: -0.09225195086352893, phi_add: 0.09227590129818818, dphi_roll: 0.14259374336939432, dphi_yaw: 0.013456412576826619, dphi_add: -0.11414976876481045, bias: 0.2266338214100542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9237532522466082, inter_leg: 0.970292901222828, stance_knee: 1.0330749449826548, swing_knee: 0.8108693312424853, stance_ankle: 1.0424513200677967, swing_ankle: 0.9764246459744091, hip_adduction: 0.9898817754602335}
    pd_gains:
      upper_body: {kp: 36.88944548778483, kd: 1.1515672121121727}
      inter_leg: {kp: 28.04262409953296, kd: 0.2002134428250544}
      stance_knee: {kp: 39.64839283593362, kd: 1.2834598533265298}
      swing_knee: {kp: 2.737696890196092, kd: 0.07277734115423327}
      stance_ankle: {kp: 34.464498771422946, kd: 0.371656510234897}
      swing_ankle: {kp: 6.822674443875816, kd: 0.46500316355381227}
      hip_adduction: {kp: 15.530804236512575, kd: 1.0654473989556896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04313153931990935, phi_a_st: -0.19097407600018804, dphi_b: -0.013734550543709544, dphi_k_st: 0.056037097329076295, dphi_k_sw: -0.0177302213530968, dphi_a_st: 0.005438941301077334, bias: -0.47557813255306447}
      inter_leg: {phi_t_st: -0.029401496331690754, phi_il: -0.011685830377300286, phi_k_st: 0.0642514947627421, phi_k_sw: -0.17535296798205657, phi_a_st: 0.06881550003154897, dphi_il: -0.19865177394438818, bias: 0.530684989784608}
      stance_knee: {phi_k_st: 1.1567944971267556e-05, dphi_k_st: 0.09826360331379036, bias: 0.08843216311255506}
      swing_knee: {phi_k_sw: 0.08348684941527203, dphi_k_sw: 0.018899992096046935, bias: -0.14605144568490547}
      stance_ankle: {phi_b: -0.024040964921308472, phi_k_st: 0.017300676685399294, phi_a_st: 0.038539161440007415, phi_a_sw: 0.11783339578336613, dphi_t_st: -0.05840830380337888, dphi_il: 0.0004333145889794379, dphi_k_st: 0.041616388452521726, dphi_a_st: 0.0075135919942810785, dphi_a_sw: -0.008777239632463319, bias: -0.5815982547008053}
      swing_ankle: {phi_a_sw: 0.03440574543625569, dphi_a_sw: -0.08887077551404524, bias: 0.06430041230654292}
      hip_adduction: {phi_a_st: 0.20487395864690633, dphi_a_st: 0.0518879710913626, phi_roll: -0.009959517077087372, phi_yaw: -0.11442613559154848, phi_add: 0.1013253239242882, dphi_roll: 0.14916469300757781, dphi_yaw: 0.07372382940111176, dphi_add: -0.13216513102147956, bias: 0.2358607733077251}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397463921064603, inter_leg: 1.0013582304346262, stance_knee: 1.0291569242057503, swing_knee: 0.8554902902035179, stance_ankle: 1.0416227938366562, swing_ankle: 0.9661450975740729, hip_adduction: 0.9730377843708383}
    pd_gains:
      upper_body: {kp: 36.85501490376032, kd: 1.142197114487771}
      inter_leg: {kp: 28.04983025291804, kd: 0.1789178495294878}
      stance_knee: {kp: 39.64753633689828, kd: 1.283434549707289}
      swing_knee: {kp: 2.7413543454211124, kd: 0.07477171626731324}
      stance_ankle: {kp: 34.44459536987276, kd: 0.366937745974087}
      swing_ankle: {kp: 6.788696956609926, kd: 0.4592441116452014}
      hip_adduction: {kp: 15.521743688911155, kd: 1.0109853157714899}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04458103615324699, phi_a_st: -0.20868212527638513, dphi_b: -0.027994675797693595, dphi_k_st: 0.05873322280554709, dphi_k_sw: -0.030779827889117258, dphi_a_st: 0.01586728970403868, bias: -0.45166076366974406}
      inter_leg: {phi_t_st: -0.030992132315596797, phi_il: 0.0038728023968684785, phi_k_st: 0.05839929837906891, phi_k_sw: -0.1674724463246939, phi_a_st: 0.052214726172942115, dphi_il: -0.20060518488096193, bias: 0.526730879306789}
      stance_knee: {phi_k_st: -0.00330160694636148, dphi_k_st: 0.09593709742523289, bias: 0.07581123463717954}
      swing_knee: {phi_k_sw: 0.07898569070566319, dphi_k_sw: 0.004093385994778308, bias: -0.13163348625724758}
      stance_ankle: {phi_b: -0.056250967061967735, phi_k_st: 0.01865274202797921, phi_a_st: 0.03250323527256488, phi_a_sw: 0.11674073169672387, dphi_t_st: -0.07711742720147226, dphi_il: -0.0057971477728586225, dphi_k_st: 0.013753260686848809, dphi_a_st: -0.029097550041691896, dphi_a_sw: 0.002719737076907529, bias: -0.5407900768050818}
      swing_ankle: {phi_a_sw: -0.016102484786097576, dphi_a_sw: -0.06239204670471589, bias: 0.07443522411357333}
      hip_adduction: {phi_a_st: 0.21419016673004104, dphi_a_st: 0.06788997447041788, phi_roll: -0.009414230430742493, phi_yaw: -0.09826677404362925, phi_add: 0.09492260766541005, dphi_roll: 0.13018803589999808, dphi_yaw: 0.04695257055468875, dphi_add: -0.11919303907304332, bias: 0.26541209238159247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935067710841805, inter_leg: 0.9705408526495791, stance_knee: 0.9835227711951604, swing_knee: 0.8540024432869974, stance_ankle: 1.0386140885951995, swing_ankle: 0.9562859334795887, hip_adduction: 0.9638231063655611}
    pd_gains:
      upper_body: {kp: 36.901399597028856, kd: 1.1403181857037246}
      inter_leg: {kp: 28.09505647036556, kd: 0.2189975825958136}
      stance_knee: {kp: 39.654074209189794, kd: 1.2824806689619352}
      swing_knee: {kp: 2.733670654423747, kd: 0.07533956519765013}
      stance_ankle: {kp: 34.48043803527528, kd: 0.35837471816068145}
      swing_ankle: {kp: 6.807966081959973, kd: 0.4518855731317977}
      hip_adduction: {kp: 15.528406570906013, kd: 1.0491364460078003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042560831211155364, phi_a_st: -0.18562009127726128, dphi_b: -0.04487855794209714, dphi_k_st: 0.03973844478817273, dphi_k_sw: -0.04226903873640069, dphi_a_st: 0.0073017427174369536, bias: -0.4653102776432478}
      inter_leg: {phi_t_st: -0.03866328898247857, phi_il: 0.025744353679080925, phi_k_st: 0.06082043695037551, phi_k_sw: -0.1954067276740041, phi_a_st: 0.056935550022038456, dphi_il: -0.16954692816855155, bias: 0.5234467845472814}
      stance_knee: {phi_k_st: -0.01781161647000172, dphi_k_st: 0.0957247730033453, bias: 0.09234782877358291}
      swing_knee: {phi_k_sw: 0.06919229038417722, dphi_k_sw: 0.031207595280264632, bias: -0.12601930807688289}
      stance_ankle: {phi_b: -0.02582800557904738, phi_k_st: 0.004624713060831049, phi_a_st: 0.051069631585587805, phi_a_sw: 0.09902690849357573, dphi_t_st: -0.0697465813196957, dphi_il: -0.0100185996628366, dphi_k_st: 0.04558822364211066, dphi_a_st: 0.004846976606202667, dphi_a_sw: 0.006283759419083791, bias: -0.5411014805075469}
      swing_ankle: {phi_a_sw: -0.059903083596344116, dphi_a_sw: -0.060341309338433534, bias: 0.08359369108707612}
      hip_adduction: {phi_a_st: 0.18078800942202516, dphi_a_st: 0.03892946618670356, phi_roll: -0.017095090364715564, phi_yaw: -0.10735249559725465, phi_add: 0.09838268635101627, dphi_roll: 0.12720579579662353, dphi_yaw: 0.012855912520919935, dphi_add: -0.123630340707913, bias: 0.24300275531515173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94019338234853, inter_leg: 0.9668679201255442, stance_knee: 1.0301636602420503, swing_knee: 0.8474858999548326, stance_ankle: 1.0003246362075968, swing_ankle: 0.9643654528386533, hip_adduction: 0.9923362866308576}
    pd_gains:
      upper_body: {kp: 36.85464523513402, kd: 1.105145895660092}
      inter_leg: {kp: 28.033808357326805, kd: 0.20022319093882227}
      stance_knee: {kp: 39.64587060569749, kd: 1.2860904536627367}
      swing_knee: {kp: 2.7314576836391726, kd: 0.08130433090301722}
      stance_ankle: {kp: 34.45534916419539, kd: 0.35180001209596673}
      swing_ankle: {kp: 6.763896428163108, kd: 0.4422232932245225}
      hip_adduction: {kp: 15.525545446796459, kd: 1.0180185917068383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03782600602621554, phi_a_st: -0.21341070485506994, dphi_b: -0.027400123101863703, dphi_k_st: 0.06203981182593619, dphi_k_sw: -0.040423897834673206, dphi_a_st: 0.04835747788457516, bias: -0.47202488551687083}
      inter_leg: {phi_t_st: -0.020165911122568658, phi_il: 0.004176328536121196, phi_k_st: 0.056210113678543346, phi_k_sw: -0.20242882881186583, phi_a_st: 0.08529965155996404, dphi_il: -0.18175857091407735, bias: 0.5298569961636291}
      stance_knee: {phi_k_st: -0.0034232724036081337, dphi_k_st: 0.10828293542595506, bias: 0.05783364939335191}
      swing_knee: {phi_k_sw: 0.07870549944973708, dphi_k_sw: -0.002088802971618562, bias: -0.12191941564592335}
      stance_ankle: {phi_b: -0.023577948701275525, phi_k_st: 0.02315594625943889, phi_a_st: 0.07058222551475127, phi_a_sw: 0.13480686589025467, dphi_t_st: -0.07001640092678896, dphi_il: 0.002126003761694758, dphi_k_st: 0.012599065997794395, dphi_a_st: 0.0018226270442782229, dphi_a_sw: -0.0005520090766039949, bias: -0.5373691253302394}
      swing_ankle: {phi_a_sw: 0.04645105468825663, dphi_a_sw: -0.09314891281423297, bias: 0.07270354370554617}
      hip_adduction: {phi_a_st: 0.1575199805337066, dphi_a_st: 0.013452152239451884, phi_roll: 0.006523786912142237, phi_yaw: -0.09272404828001943, phi_add: 0.10147599131990137, dphi_roll: 0.1633767851565946, dphi_yaw: 0.04708001933023227, dphi_add: -0.13787361301020506, bias: 0.23122508108440784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443601755508099, inter_leg: 0.9612126500192336, stance_knee: 1.0294558923885664, swing_knee: 0.8609385908639889, stance_ankle: 1.0421638259644066, swing_ankle: 0.9833968004117494, hip_adduction: 0.9793961126700109}
    pd_gains:
      upper_body: {kp: 36.85751734189602, kd: 1.1352229006585437}
      inter_leg: {kp: 28.041604296068172, kd: 0.20379662118498154}
      stance_knee: {kp: 39.627327336771934, kd: 1.285698461488901}
      swing_knee: {kp: 2.7364441867649107, kd: 0.08702906536720773}
      stance_ankle: {kp: 34.46685585947417, kd: 0.3662276288726701}
      swing_ankle: {kp: 6.824989359879956, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.52220541411042, kd: 1.0593579322480944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03615880623887388, phi_a_st: -0.2018061912612575, dphi_b: -0.02960265952888075, dphi_k_st: 0.07011311516188234, dphi_k_sw: -0.016742349609379065, dphi_a_st: 0.03831685421872323, bias: -0.45635623722686225}
      inter_leg: {phi_t_st: -0.03109768067520992, phi_il: -0.00689502186735272, phi_k_st: 0.0721741818021805, phi_k_sw: -0.18897142282841628, phi_a_st: 0.08656670861770274, dphi_il: -0.1828119741582445, bias: 0.5268792491175922}
      stance_knee: {phi_k_st: -0.0026085149795084506, dphi_k_st: 0.09773098463128445, bias: 0.07196430837096164}
      swing_knee: {phi_k_sw: 0.04551427134528432, dphi_k_sw: 0.002350420179039741, bias: -0.12448797010771184}
      stance_ankle: {phi_b: -0.04840054265448836, phi_k_st: 0.020010144110650767, phi_a_st: 0.0492980940646196, phi_a_sw: 0.12000521585213293, dphi_t_st: -0.05111066034471652, dphi_il: 0.0019612326264617256, dphi_k_st: 0.038586954594421345, dphi_a_st: 0.011643829314562839, dphi_a_sw: 0.0030045792578777793, bias: -0.5782831181494088}
      swing_ankle: {phi_a_sw: -0.06699238267269712, dphi_a_sw: -0.10277385127341988, bias: 0.06799846462405429}
      hip_adduction: {phi_a_st: 0.15322569555489632, dphi_a_st: 0.002981973687890575, phi_roll: 0.04826362337301002, phi_yaw: -0.11192493914262669, phi_add: 0.11032037690772326, dphi_roll: 0.15002597545969815, dphi_yaw: 0.06744237944931872, dphi_add: -0.13031258140557297, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8976885937110152, inter_leg: 0.9649217312092182, stance_knee: 1.0738803331908826, swing_knee: 0.8474589771814012, stance_ankle: 1.053780991543228, swing_ankle: 0.9532305265655672, hip_adduction: 0.9641002210033568}
    pd_gains:
      upper_body: {kp: 36.9375741656235, kd: 1.133394171597369}
      inter_leg: {kp: 28.071275804394656, kd: 0.18211568308271256}
      stance_knee: {kp: 39.65754422695442, kd: 1.267644553346916}
      swing_knee: {kp: 2.7417452359865484, kd: 0.0819622546014129}
      stance_ankle: {kp: 34.44777721611303, kd: 0.37296245023733454}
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
      upper_body: {phi_b: 0.04346122334880717, phi_a_st: -0.18640005757312791, dphi_b: -0.00802646224618152, dphi_k_st: 0.06812635446887862, dphi_k_sw: -0.0389925121215715, dphi_a_st: 0.008134163923245702, bias: -0.4574634942551815}
      inter_leg: {phi_t_st: -0.038624002216281025, phi_il: -0.00031544027649205164, phi_k_st: 0.03813725230749908, phi_k_sw: -0.2108812002153559, phi_a_st: 0.05765638176038888, dphi_il: -0.19849605919296562, bias: 0.5396614490689091}
      stance_knee: {phi_k_st: -0.016329241530656857, dphi_k_st: 0.10024656568588523, bias: 0.08451260567651596}
      swing_knee: {phi_k_sw: 0.079363810783684, dphi_k_sw: 0.003694661413867712, bias: -0.1263006812973516}
      stance_ankle: {phi_b: -0.0570715280431118, phi_k_st: 0.0340206033936973, phi_a_st: 0.04381441770158949, phi_a_sw: 0.12399569593211487, dphi_t_st: -0.08200741287490895, dphi_il: -0.03501041066074083, dphi_k_st: 0.03803453340057865, dphi_a_st: -0.002806591131650276, dphi_a_sw: 0.004966042361227026, bias: -0.5755311263345169}
      swing_ankle: {phi_a_sw: -0.025596061117112077, dphi_a_sw: -0.08808156377093232, bias: 0.06492575011875987}
      hip_adduction: {phi_a_st: 0.1566346039013422, dphi_a_st: 0.029500693288421233, phi_roll: 0.03350266877498601, phi_yaw: -0.0990472296843795, phi_add: 0.11061012118316149, dphi_roll: 0.12425876224182114, dphi_yaw: 0.007936486716465439, dphi_add: -0.09304984599418467, bias: 0.223184336516069}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9228506794775403, inter_leg: 0.9739187469414922, stance_knee: 0.9922455503532626, swing_knee: 0.8388287518776798, stance_ankle: 1.0338195682204978, swing_ankle: 0.9653856868024161, hip_adduction: 0.972710411099312}
    pd_gains:
      upper_body: {kp: 36.87043381523999, kd: 1.137471210502184}
      inter_leg: {kp: 28.068737203765405, kd: 0.18257214642477496}
      stance_knee: {kp: 39.65976333431406, kd: 1.31136552356315}
      swing_knee: {kp: 2.732479746758293, kd: 0.07541599406057768}
      stance_ankle: {kp: 34.46443953399899, kd: 0.3552345415751465}
      swing_ankle: {kp: 6.810221729537008, kd: 0.46045415969710185}
      hip_adduction: {kp: 15.538676876144239, kd: 1.038905538030879}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03262968099623035, phi_a_st: -0.19945997718691127, dphi_b: -0.009865981131144643, dphi_k_st: 0.07407066254899469, dphi_k_sw: -0.03694582887668241, dphi_a_st: 0.013153396997172554, bias: -0.4663734947346378}
      inter_leg: {phi_t_st: -0.05078328881714039, phi_il: -0.014920924609218605, phi_k_st: 0.04467426719327585, phi_k_sw: -0.2119240766497623, phi_a_st: 0.05667247842019692, dphi_il: -0.19801515931718283, bias: 0.531783087534441}
      stance_knee: {phi_k_st: -0.003135983756757034, dphi_k_st: 0.07603778355752476, bias: 0.07924853096554323}
      swing_knee: {phi_k_sw: 0.07055616687170259, dphi_k_sw: 0.038047391360356814, bias: -0.15097996378003473}
      stance_ankle: {phi_b: -0.02645932710188932, phi_k_st: 0.029069992596809074, phi_a_st: 0.05265167746067422, phi_a_sw: 0.11815053831437677, dphi_t_st: -0.05982844651699292, dphi_il: -0.028718027370383425, dphi_k_st: 0.029362705968436167, dphi_a_st: 0.0006726300669794448, dphi_a_sw: -0.006744664641870915, bias: -0.5363718468181701}
      swing_ankle: {phi_a_sw: -0.029830470061748576, dphi_a_sw: -0.09119963164339512, bias: 0.05783480886449994}
      hip_adduction: {phi_a_st: 0.16655729800452995, dphi_a_st: 0.037743403092702014, phi_roll: 0.038035559922294564, phi_yaw: -0.10596864887734145, phi_add: 0.10271141679119912, dphi_roll: 0.12244111120398873, dphi_yaw: 0.01056898212641485, dphi_add: -0.1270432662659762, bias: 0.21889560255695617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942260571077443, inter_leg: 0.9610985879359653, stance_knee: 1.0400361409345449, swing_knee: 0.8455048194662879, stance_ankle: 1.0324307021159733, swing_ankle: 0.956622179367168, hip_adduction: 0.980309862880704}
    pd_gains:
      upper_body: {kp: 36.90153940324638, kd: 1.1552801030688653}
      inter_leg: {kp: 28.03577306594129, kd: 0.1953169432230983}
      stance_knee: {kp: 39.6475126466809, kd: 1.303897409420842}
      swing_knee: {kp: 2.744938055867562, kd: 0.07659629272975015}
      stance_ankle: {kp: 34.482072212439284, kd: 0.3472362994695526}
      swing_ankle: {kp: 6.801651986282567, kd: 0.46108414217014676}
      hip_adduction: {kp: 15.5330936097683, kd: 1.0542440386956728}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04399557606506988, phi_a_st: -0.20635575966795472, dphi_b: -0.027743245678006095, dphi_k_st: 0.05116663709155222, dphi_k_sw: -0.04788403847737555, dphi_a_st: 0.0042609179874398785, bias: -0.49477183290022936}
      inter_leg: {phi_t_st: -0.02325004031762925, phi_il: 0.032740029437872735, phi_k_st: 0.07645245207950131, phi_k_sw: -0.17636613026043926, phi_a_st: 0.06485875988575251, dphi_il: -0.1894762167647189, bias: 0.5311712841094186}
      stance_knee: {phi_k_st: -0.004134709608947859, dphi_k_st: 0.07845963671950366, bias: 0.08975303348014979}
      swing_knee: {phi_k_sw: 0.08020666969365234, dphi_k_sw: 0.004593668377749287, bias: -0.12251380551954887}
      stance_ankle: {phi_b: -0.03431429974450094, phi_k_st: 0.03198698561294236, phi_a_st: 0.07546246866499103, phi_a_sw: 0.09654311579299536, dphi_t_st: -0.0578072237105141, dphi_il: -0.02919264431331682, dphi_k_st: 0.016071356827125523, dphi_a_st: 0.003666508906102731, dphi_a_sw: -0.009189072762445263, bias: -0.5389032239774357}
      swing_ankle: {phi_a_sw: 0.02909466923964352, dphi_a_sw: -0.07292862819568278, bias: 0.09420106838980132}
      hip_adduction: {phi_a_st: 0.166605944179009, dphi_a_st: 0.0016871270393580833, phi_roll: -0.012815248884015027, phi_yaw: -0.10031774577343354, phi_add: 0.08472886370663954, dphi_roll: 0.16120417157602013, dphi_yaw: 0.011067438905308667, dphi_add: -0.11091786190416134, bias: 0.2389131891205661}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9419788007947848, inter_leg: 1.0105771924503464, stance_knee: 1.0709117872081537, swing_knee: 0.8455297882379466, stance_ankle: 1.0369494586414343, swing_ankle: 0.9948075692002488, hip_adduction: 0.9608713636759064}
    pd_gains:
      upper_body: {kp: 36.86824041954405, kd: 1.142682025316077}
      inter_leg: {kp: 28.053772501488243, kd: 0.1876104445593191}
      stance_knee: {kp: 39.63702001407565, kd: 1.281959967757302}
      swing_knee: {kp: 2.7293211666899646, kd: 0.07841986594530313}
      stance_ankle: {kp: 34.4634100737651, kd: 0.37133101857072776}
      swing_ankle: {kp: 6.7965472020931115, kd: 0.45929559749555326}
      hip_adduction: {kp: 15.530535412503204, kd: 1.015654194425466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053461327196721205, phi_a_st: -0.19969066294561338, dphi_b: -0.04019526387527233, dphi_k_st: 0.05150789888062837, dphi_k_sw: -0.022168378723565335, dphi_a_st: 0.002998170714298075, bias: -0.47592229798374186}
      inter_leg: {phi_t_st: -0.033048054662653606, phi_il: -0.014338310820100468, phi_k_st: 0.05998908365199591, phi_k_sw: -0.20573930534366225, phi_a_st: 0.04831293773315956, dphi_il: -0.19938122664602168, bias: 0.5466519892105196}
      stance_knee: {phi_k_st: -0.019488341018662154, dphi_k_st: 0.07498892203323615, bias: 0.09072055363058677}
      swing_knee: {phi_k_sw: 0.07538247554610059, dphi_k_sw: 0.0328046072091166, bias: -0.1261446337494272}
      stance_ankle: {phi_b: -0.05946865261041415, phi_k_st: 0.006991501687504448, phi_a_st: 0.046159019998152466, phi_a_sw: 0.09236762115612557, dphi_t_st: -0.0830591889568736, dphi_il: -0.012056074923298833, dphi_k_st: 0.03547812146301949, dphi_a_st: -0.0034854614110099032, dphi_a_sw: 0.02204854003283415, bias: -0.5265819408824016}
      swing_ankle: {phi_a_sw: -0.009071798045651763, dphi_a_sw: -0.07928661330292663, bias: 0.07636713327501797}
      hip_adduction: {phi_a_st: 0.21564202151669748, dphi_a_st: 0.054752173547040796, phi_roll: -0.01508838282536534, phi_yaw: -0.13125025334588664, phi_add: 0.09408955536725747, dphi_roll: 0.15202139187546784, dphi_yaw: 0.016953229379499116, dphi_add: -0.08511715860674722, bias: 0.2679232245296793}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.936692419222335, inter_leg: 0.9741945308850575, stance_knee: 0.983982069204393, swing_knee: 0.832384411224122, stance_ankle: 1.0458435897300224, swing_ankle: 0.976573661819449, hip_adduction: 1.0009985789145317}
    pd_gains:
      upper_body: {kp: 36.917643817069376, kd: 1.1226097696811363}
      inter_leg: {kp: 28.092066513844642, kd: 0.2113248367353086}
      stance_knee: {kp: 39.64801538924648, kd: 1.3169717063209905}
      swing_knee: {kp: 2.7377927153711568, kd: 0.07102224417443838}
      stance_ankle: {kp: 34.479608327216965, kd: 0.38429942076579604}
      swing_ankle: {kp: 6.807890972923703, kd: 0.45484936959769395}
      hip_adduction: {kp: 15.528372049229798, kd: 1.0371626044706967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048724916675902286, phi_a_st: -0.1949116079382922, dphi_b: -0.03656434521510312, dphi_k_st: 0.04105776492674445, dphi_k_sw: -0.04778021745714908, dphi_a_st: 0.00581664943133842, bias: -0.4696232798612413}
      inter_leg: {phi_t_st: -0.02668871885613408, phi_il: 0.011732998931047314, phi_k_st: 0.08157225099704331, phi_k_sw: -0.21491232855556225, phi_a_st: 0.07403103673013572, dphi_il: -0.19320031651173553, bias: 0.528010551929436}
      stance_knee: {phi_k_st: -0.011532250152802105, dphi_k_st: 0.07654203974717616, bias: 0.0881593095945009}
      swing_knee: {phi_k_sw: 0.07653792019986083, dphi_k_sw: 0.036352807980344966, bias: -0.14324866546070344}
      stance_ankle: {phi_b: -0.06845034756347858, phi_k_st: -0.007974522039598916, phi_a_st: 0.05252358181370607, phi_a_sw: 0.10957181282717636, dphi_t_st: -0.09820830651750267, dphi_il: -0.004534698923397857, dphi_k_st: 0.047183145240715124, dphi_a_st: 0.010605404461514732, dphi_a_sw: -0.012003153094726821, bias: -0.536468361065949}
      swing_ankle: {phi_a_sw: 0.04280035258553809, dphi_a_sw: -0.06658568579167316, bias: 0.11799733918590555}
      hip_adduction: {phi_a_st: 0.17797528467106688, dphi_a_st: 0.03531327922040218, phi_roll: -0.00713448796858892, phi_yaw: -0.1012279218427124, phi_add: 0.09101203874577164, dphi_roll: 0.13705163816161178, dphi_yaw: 0.0458059713906345, dphi_add: -0.11646706239692983, bias: 0.24145985391257505}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350524969574097, inter_leg: 0.9723329742543745, stance_knee: 1.0483397031103854, swing_knee: 0.8430429323281687, stance_ankle: 1.0187715015262744, swing_ankle: 0.9825114357580159, hip_adduction: 1.02215400047063}
    pd_gains:
      upper_body: {kp: 36.870870069361835, kd: 1.1316998302377412}
      inter_leg: {kp: 28.066834203215794, kd: 0.21351206850980975}
      stance_knee: {kp: 39.63904546084555, kd: 1.2836730407387142}
      swing_knee: {kp: 2.759425603853973, kd: 0.08985402097216187}
      stance_ankle: {kp: 34.45710728953536, kd: 0.35607316184362037}
      swing_ankle: {kp: 6.808909923379721, kd: 0.4601912398920482}
      hip_adduction: {kp: 15.538185267736715, kd: 1.0294774522974648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04747074759255975, phi_a_st: -0.1911715681249618, dphi_b: -0.03401904511720718, dphi_k_st: 0.09101798844833547, dphi_k_sw: -0.026851002789184716, dphi_a_st: 0.004757204342830768, bias: -0.46360265101574827}
      inter_leg: {phi_t_st: -0.036507354972147174, phi_il: 0.04128587270834674, phi_k_st: 0.053292556617976376, phi_k_sw: -0.20795794435667583, phi_a_st: 0.06382648973072574, dphi_il: -0.19479634982962848, bias: 0.5277381134676655}
      stance_knee: {phi_k_st: -0.001978623354411891, dphi_k_st: 0.06619644594604117, bias: 0.07585547649365819}
      swing_knee: {phi_k_sw: 0.07308002707910523, dphi_k_sw: 0.02882422175444193, bias: -0.1591608378763008}
      stance_ankle: {phi_b: -0.0525656324569404, phi_k_st: 0.00953378633704836, phi_a_st: 0.06572750482466129, phi_a_sw: 0.12505066695253134, dphi_t_st: -0.0615546732715908, dphi_il: -0.01774382623545851, dphi_k_st: 0.019667327217436276, dphi_a_st: -0.017995482028242797, dphi_a_sw: -0.005352416899522612, bias: -0.5717038771877312}
      swing_ankle: {phi_a_sw: 0.03652495401764675, dphi_a_sw: -0.1005460773144818, bias: 0.07503691706714535}
      hip_adduction: {phi_a_st: 0.16223735470838188, dphi_a_st: 0.006521671223471876, phi_roll: 0.04070417718163777, phi_yaw: -0.09392100752997071, phi_add: 0.1140029621572777, dphi_roll: 0.16495808111705937, dphi_yaw: 0.02111048582357488, dphi_add: -0.1165702985773731, bias: 0.25305051458783023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9377205476187298, inter_leg: 0.9799995721111924, stance_knee: 1.0111406755155157, swing_knee: 0.8328077399240584, stance_ankle: 1.0385640911254816, swing_ankle: 0.9732004907539639, hip_adduction: 0.9951053967069916}
    pd_gains:
      upper_body: {kp: 36.909631888891504, kd: 1.0906464036726389}
      inter_leg: {kp: 28.08195800603246, kd: 0.21435083454910314}
      stance_knee: {kp: 39.64581145705386, kd: 1.3126883043213364}
      swing_knee: {kp: 2.7334280059805924, kd: 0.0892459918801241}
      stance_ankle: {kp: 34.464283387453285, kd: 0.3813988682095672}
      swing_ankle: {kp: 6.806323630566676, kd: 0.42424871515483226}
      hip_adduction: {kp: 15.515581981020631, kd: 1.0376530505112251}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03437970356795652, phi_a_st: -0.17156273750713255, dphi_b: -0.034309432009553165, dphi_k_st: 0.04539243759686485, dphi_k_sw: -0.04725875363813088, dphi_a_st: 0.009358547681631597, bias: -0.46038211067375184}
      inter_leg: {phi_t_st: -0.021020986571539904, phi_il: 0.014832846288856883, phi_k_st: 0.07574209480464009, phi_k_sw: -0.21184206490647928, phi_a_st: 0.08154857661666397, dphi_il: -0.19500771843808518, bias: 0.5298440232929169}
      stance_knee: {phi_k_st: -0.0178957289759646, dphi_k_st: 0.08624861163734508, bias: 0.07981392945821877}
      swing_knee: {phi_k_sw: 0.07211859568889976, dphi_k_sw: 0.06287409100936903, bias: -0.13429744876766678}
      stance_ankle: {phi_b: -0.05328786072544023, phi_k_st: -0.017965177888196137, phi_a_st: 0.03722129048165862, phi_a_sw: 0.117224397655845, dphi_t_st: -0.09997363252732597, dphi_il: -0.001673946437832607, dphi_k_st: 0.0417542175759447, dphi_a_st: -0.010862089809165547, dphi_a_sw: -0.008118417987118884, bias: -0.5778527613123584}
      swing_ankle: {phi_a_sw: 0.03511081326859077, dphi_a_sw: -0.08438334404401275, bias: 0.1236761058798188}
      hip_adduction: {phi_a_st: 0.18383514998063097, dphi_a_st: 0.061573019311196665, phi_roll: 0.025630993348000574, phi_yaw: -0.09443960074674705, phi_add: 0.09878084009423982, dphi_roll: 0.15367195556819727, dphi_yaw: 0.0355963276639731, dphi_add: -0.13081901802971904, bias: 0.24591165947843663}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.946828008323389, inter_leg: 0.9753967301994679, stance_knee: 1.051271898389064, swing_knee: 0.847894100523692, stance_ankle: 1.028294861299302, swing_ankle: 0.9646290960462927, hip_adduction: 1.0189811598817413}
    pd_gains:
      upper_body: {kp: 36.86426353425087, kd: 1.1308133564249994}
      inter_leg: {kp: 28.07835526533779, kd: 0.2173427768290993}
      stance_knee: {kp: 39.62776703719967, kd: 1.288693846804985}
      swing_knee: {kp: 2.7617530785841677, kd: 0.08266707500511879}
      stance_ankle: {kp: 34.451404853918376, kd: 0.36186376293978295}
      swing_ankle: {kp: 6.806893280687415, kd: 0.45920602033802527}
      hip_adduction: {kp: 15.540475796640164, kd: 1.0383372823230848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050316390959147715, phi_a_st: -0.18725614518007766, dphi_b: -0.020435395287523916, dphi_k_st: 0.09849954769322862, dphi_k_sw: -0.03229294157144098, dphi_a_st: 0.006255178743710309, bias: -0.4543213105249959}
      inter_leg: {phi_t_st: -0.02510553164622368, phi_il: 0.04590893016692003, phi_k_st: 0.0477180247407563, phi_k_sw: -0.20186184876433655, phi_a_st: 0.053525675315468764, dphi_il: -0.19753234027055963, bias: 0.51729879375141}
      stance_knee: {phi_k_st: -0.0077852327837010385, dphi_k_st: 0.07894154564668983, bias: 0.07160196943658455}
      swing_knee: {phi_k_sw: 0.0760826408973027, dphi_k_sw: 0.02881235220268178, bias: -0.15744009212426482}
      stance_ankle: {phi_b: -0.04907550441557279, phi_k_st: 0.007981372548892559, phi_a_st: 0.06169871644762088, phi_a_sw: 0.12436971701882478, dphi_t_st: -0.053814312762513514, dphi_il: -0.01552933599882068, dphi_k_st: 0.029299690453496164, dphi_a_st: -0.006021180829565755, dphi_a_sw: 0.003255800041741837, bias: -0.5672855210671632}
      swing_ankle: {phi_a_sw: 0.041589112735564274, dphi_a_sw: -0.10449360500803417, bias: 0.07865350333580148}
      hip_adduction: {phi_a_st: 0.17102774938312906, dphi_a_st: 0.023968295932896434, phi_roll: 0.04184297931973659, phi_yaw: -0.09467972023327773, phi_add: 0.11761528476534915, dphi_roll: 0.17186977281708232, dphi_yaw: 0.026856252143256563, dphi_add: -0.12518103318353827, bias: 0.24549768599973065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374062784125574, inter_leg: 0.9645279957826157, stance_knee: 1.0099130092710433, swing_knee: 0.8557578261660699, stance_ankle: 1.0537289607472378, swing_ankle: 0.9737945331716756, hip_adduction: 1.004361489764802}
    pd_gains:
      upper_body: {kp: 36.933196225503245, kd: 1.1335864034278014}
      inter_leg: {kp: 28.075458503520817, kd: 0.18831995771409757}
      stance_knee: {kp: 39.641849579818604, kd: 1.265739410229573}
      swing_knee: {kp: 2.7418086393197627, kd: 0.0935828475046745}
      stance_ankle: {kp: 34.46768680766448, kd: 0.3868051591847536}
      swing_ankle: {kp: 6.785312859758981, kd: 0.43949214704074585}
      hip_adduction: {kp: 15.515479764465525, kd: 1.05907935429653}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04714107035923101, phi_a_st: -0.1917396085658451, dphi_b: -0.040460255927748, dphi_k_st: 0.051156435269181955, dphi_k_sw: -0.04533087829855922, dphi_a_st: 0.012906067231786934, bias: -0.462036555829536}
      inter_leg: {phi_t_st: -0.023360376965123716, phi_il: -0.0007866766006879994, phi_k_st: 0.0535606949828233, phi_k_sw: -0.21417735004007696, phi_a_st: 0.06384978493417734, dphi_il: -0.19569371293540763, bias: 0.523732543148795}
      stance_knee: {phi_k_st: -0.031579159896311354, dphi_k_st: 0.07217911239253799, bias: 0.09276884613354437}
      swing_knee: {phi_k_sw: 0.07168104403609814, dphi_k_sw: 0.06472866113521623, bias: -0.13445673960328489}
      stance_ankle: {phi_b: -0.05962371225399012, phi_k_st: 0.01970548726564407, phi_a_st: 0.04157016254062252, phi_a_sw: 0.11329734472343557, dphi_t_st: -0.09922725503204087, dphi_il: -0.027547269875472874, dphi_k_st: 0.025679945146379078, dphi_a_st: -0.029137452057587884, dphi_a_sw: 0.008732235724339395, bias: -0.5754593450016905}
      swing_ankle: {phi_a_sw: 0.029813424523493705, dphi_a_sw: -0.08723691785737923, bias: 0.11898018304585152}
      hip_adduction: {phi_a_st: 0.1777539247230857, dphi_a_st: 0.054789633428508656, phi_roll: 0.02183939851859705, phi_yaw: -0.10498450743553897, phi_add: 0.10819629524458174, dphi_roll: 0.1606246363872477, dphi_yaw: 0.008204348255067218, dphi_add: -0.12336202264145776, bias: 0.22723197307974863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9446129476160767, inter_leg: 0.9942698922200788, stance_knee: 0.988933305356039, swing_knee: 0.8155888753647467, stance_ankle: 1.0327213717610286, swing_ankle: 0.9972831070614346, hip_adduction: 0.9726039152103833}
    pd_gains:
      upper_body: {kp: 36.9044227329648, kd: 1.1189991464008504}
      inter_leg: {kp: 28.057087949365226, kd: 0.17818559806610304}
      stance_knee: {kp: 39.653373402001726, kd: 1.277902022502378}
      swing_knee: {kp: 2.7382257196858717, kd: 0.07638829797162842}
      stance_ankle: {kp: 34.45457700693593, kd: 0.365882004893281}
      swing_ankle: {kp: 6.8062938844778955, kd: 0.45985301253466715}
      hip_adduction: {kp: 15.538953679323237, kd: 1.01654781565947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04297603007161361, phi_a_st: -0.21693755211925947, dphi_b: -0.02358086766196184, dphi_k_st: 0.04570674149671587, dphi_k_sw: -0.034800412737867666, dphi_a_st: 0.01899701177892553, bias: -0.4715180432634685}
      inter_leg: {phi_t_st: -0.04197001268466525, phi_il: -0.013715696812330662, phi_k_st: 0.051465397271857526, phi_k_sw: -0.18211104674857506, phi_a_st: 0.04790347838527902, dphi_il: -0.21002287860264762, bias: 0.5522373573813937}
      stance_knee: {phi_k_st: -0.015201585060365296, dphi_k_st: 0.08325017461220993, bias: 0.07978739963667825}
      swing_knee: {phi_k_sw: 0.07774596367096344, dphi_k_sw: 0.017033724039373324, bias: -0.13453397961169045}
      stance_ankle: {phi_b: -0.04505280445464715, phi_k_st: 0.01810686779253451, phi_a_st: 0.04812474536176637, phi_a_sw: 0.10936265037949172, dphi_t_st: -0.0872015681926269, dphi_il: -0.007400795044200592, dphi_k_st: 0.020077581286734134, dphi_a_st: 0.0031781036630719184, dphi_a_sw: 0.01510760401818096, bias: -0.5892740545262508}
      swing_ankle: {phi_a_sw: -0.07226825008879648, dphi_a_sw: -0.08446792351268145, bias: 0.0708009289012022}
      hip_adduction: {phi_a_st: 0.21186903827549794, dphi_a_st: 0.05342489626284213, phi_roll: -0.01021661111460066, phi_yaw: -0.13592043354410632, phi_add: 0.09214306033662145, dphi_roll: 0.16525519879582287, dphi_yaw: 0.05862251817858697, dphi_add: -0.08800739611323913, bias: 0.23434800304497644}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9441484841240235, inter_leg: 0.9721661074320497, stance_knee: 1.0674648951589223, swing_knee: 0.8468470404591392, stance_ankle: 1.0357317820083694, swing_ankle: 0.9973331728734118, hip_adduction: 0.9655886373710975}
    pd_gains:
      upper_body: {kp: 36.907872721285976, kd: 1.1124534458431894}
      inter_leg: {kp: 28.053538434542407, kd: 0.184088518875462}
      stance_knee: {kp: 39.647117867022, kd: 1.2809340081696228}
      swing_knee: {kp: 2.738749131168829, kd: 0.07361777678375235}
      stance_ankle: {kp: 34.44676478103367, kd: 0.3508642256902275}
      swing_ankle: {kp: 6.787851183722521, kd: 0.44936712893751346}
      hip_adduction: {kp: 15.52518915714406, kd: 1.049797684570854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02798671622454597, phi_a_st: -0.21506096669302419, dphi_b: -0.029970735801768456, dphi_k_st: 0.048340653206934946, dphi_k_sw: -0.02030811509518004, dphi_a_st: 0.018340911059465583, bias: -0.48738209784170056}
      inter_leg: {phi_t_st: -0.0221102565412446, phi_il: 0.017269802167428867, phi_k_st: 0.07578790208965569, phi_k_sw: -0.17921274612613822, phi_a_st: 0.06985978479099202, dphi_il: -0.2107602700139865, bias: 0.5417548866848197}
      stance_knee: {phi_k_st: -0.010662622176619733, dphi_k_st: 0.08217179584787819, bias: 0.09115388750295983}
      swing_knee: {phi_k_sw: 0.08096592374927228, dphi_k_sw: 0.0390753014725204, bias: -0.1268533395742009}
      stance_ankle: {phi_b: -0.057449197745918584, phi_k_st: 0.002379627394671898, phi_a_st: 0.07344872961960819, phi_a_sw: 0.11814983930181656, dphi_t_st: -0.08128671987732083, dphi_il: -0.018390083062059984, dphi_k_st: 0.043306423262511676, dphi_a_st: -0.006486549889259544, dphi_a_sw: 0.013777915428038872, bias: -0.5393889235950625}
      swing_ankle: {phi_a_sw: 0.0526824626424447, dphi_a_sw: -0.0712540882590112, bias: 0.0765913120432562}
      hip_adduction: {phi_a_st: 0.16356926459802862, dphi_a_st: 0.029501703007086787, phi_roll: -0.016864359158916167, phi_yaw: -0.13032094966715857, phi_add: 0.10208407908101529, dphi_roll: 0.1541438680527999, dphi_yaw: 0.021278353566072234, dphi_add: -0.12933425715953564, bias: 0.26498469756031756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9399027219720966, inter_leg: 0.9656548300529244, stance_knee: 1.0237696785932722, swing_knee: 0.862442821707141, stance_ankle: 1.0022018908284633, swing_ankle: 0.9679695827117103, hip_adduction: 0.989098495935811}
    pd_gains:
      upper_body: {kp: 36.8594395889794, kd: 1.1060050186094657}
      inter_leg: {kp: 28.040830048685873, kd: 0.20704355399862412}
      stance_knee: {kp: 39.65223103336893, kd: 1.27984419690741}
      swing_knee: {kp: 2.727360166165893, kd: 0.07857894056357802}
      stance_ankle: {kp: 34.45784189881777, kd: 0.36097865027329473}
      swing_ankle: {kp: 6.7713565023890725, kd: 0.4514091143172427}
      hip_adduction: {kp: 15.529720357710104, kd: 1.0304417883938493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02618513663900663, phi_a_st: -0.19742334188926153, dphi_b: -0.022269748013158425, dphi_k_st: 0.06958862522142609, dphi_k_sw: -0.044058836976574305, dphi_a_st: 0.039617650722839945, bias: -0.4639147320109692}
      inter_leg: {phi_t_st: -0.015788583722448693, phi_il: 0.0025146959401299612, phi_k_st: 0.05769932906781424, phi_k_sw: -0.21258186029065673, phi_a_st: 0.08395470928924481, dphi_il: -0.18538779263118924, bias: 0.5245358829031915}
      stance_knee: {phi_k_st: -0.0025821013361328523, dphi_k_st: 0.1073570828164297, bias: 0.063110452977593}
      swing_knee: {phi_k_sw: 0.06876555961406017, dphi_k_sw: -0.0007889622273175674, bias: -0.11790972944407153}
      stance_ankle: {phi_b: -0.01975315025729419, phi_k_st: 0.03800757044301787, phi_a_st: 0.05837282184179925, phi_a_sw: 0.13574731843909557, dphi_t_st: -0.07383778691675404, dphi_il: 0.0035832320023356954, dphi_k_st: 0.016270695577517792, dphi_a_st: -0.007329778064756618, dphi_a_sw: -0.0069194969531914865, bias: -0.5451069791002978}
      swing_ankle: {phi_a_sw: 0.046771083805653806, dphi_a_sw: -0.08662889439365527, bias: 0.07653544885995663}
      hip_adduction: {phi_a_st: 0.15717339681682121, dphi_a_st: 0.011218082811333767, phi_roll: -0.005458955884310776, phi_yaw: -0.09756866924142324, phi_add: 0.09536442393692614, dphi_roll: 0.16406131626952394, dphi_yaw: 0.058725739614035426, dphi_add: -0.13444645902130295, bias: 0.22335147067939726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395102191256804, inter_leg: 0.9857962126749705, stance_knee: 1.0153222726246198, swing_knee: 0.8077185830644159, stance_ankle: 1.0495445956464378, swing_ankle: 0.9508662088584106, hip_adduction: 1.0106691374050918}
    pd_gains:
      upper_body: {kp: 36.88469717458085, kd: 1.1357202569508877}
      inter_leg: {kp: 28.03960773150908, kd: 0.20004699302718032}
      stance_knee: {kp: 39.622656787257625, kd: 1.2672960983774688}
      swing_knee: {kp: 2.7368368315023415, kd: 0.08422795595884684}
      stance_ankle: {kp: 34.45549161560183, kd: 0.3647418807512176}
      swing_ankle: {kp: 6.813347870828088, kd: 0.4434826150643782}
      hip_adduction: {kp: 15.521932956835737, kd: 1.0567517216163078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03975974383946574, phi_a_st: -0.2239862077525355, dphi_b: -0.03369772963953543, dphi_k_st: 0.06039477553566497, dphi_k_sw: -0.05143848065537311, dphi_a_st: 0.004338132345069725, bias: -0.4883367644088785}
      inter_leg: {phi_t_st: -0.022829484318015996, phi_il: -0.016935501226709837, phi_k_st: 0.06771150383464873, phi_k_sw: -0.16958122776192988, phi_a_st: 0.057362938723806975, dphi_il: -0.1798055597020101, bias: 0.5309790111822451}
      stance_knee: {phi_k_st: 0.005911606949204135, dphi_k_st: 0.0931348171735477, bias: 0.08843682413428276}
      swing_knee: {phi_k_sw: 0.04042649662993894, dphi_k_sw: 0.02037289608576267, bias: -0.13326192037978743}
      stance_ankle: {phi_b: -0.051287220148360034, phi_k_st: 0.019891425963915542, phi_a_st: 0.04123866351787433, phi_a_sw: 0.10793142642797106, dphi_t_st: -0.034673098962311445, dphi_il: -0.01508239230643002, dphi_k_st: 0.01384814092951026, dphi_a_st: -0.022950782927572664, dphi_a_sw: -0.014255616903544283, bias: -0.5464003096488723}
      swing_ankle: {phi_a_sw: 0.03979213810025527, dphi_a_sw: -0.07555346018332446, bias: 0.06657267962436503}
      hip_adduction: {phi_a_st: 0.1435464762633039, dphi_a_st: 0.007913761254429904, phi_roll: 0.05070236121642699, phi_yaw: -0.09012222172309643, phi_add: 0.11093412945255567, dphi_roll: 0.10905726428305366, dphi_yaw: 0.01665099427598936, dphi_add: -0.12764757935157353, bias: 0.2412053702644172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286089710415139, inter_leg: 0.96902586411921, stance_knee: 1.0322894848311832, swing_knee: 0.8590773042858751, stance_ankle: 1.0215754405337654, swing_ankle: 0.9775173963530468, hip_adduction: 0.9715537679994444}
    pd_gains:
      upper_body: {kp: 36.88933877945478, kd: 1.1332779197439466}
      inter_leg: {kp: 28.051929726527035, kd: 0.20698377994081435}
      stance_knee: {kp: 39.63530799148578, kd: 1.311050858037345}
      swing_knee: {kp: 2.746571892013354, kd: 0.08270895606118796}
      stance_ankle: {kp: 34.448707051996706, kd: 0.38108441787580954}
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
      upper_body: {phi_b: 0.04435218737754959, phi_a_st: -0.20984326583455237, dphi_b: -0.027518429988948455, dphi_k_st: 0.06677836636393066, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.0012559510764575627, bias: -0.4691066228801415}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: -0.001248186890544266, phi_k_st: 0.06606106236187215, phi_k_sw: -0.20843855795957492, phi_a_st: 0.05906713325080609, dphi_il: -0.19595102804782497, bias: 0.5330413424468848}
      stance_knee: {phi_k_st: -0.01358921794200844, dphi_k_st: 0.07695021919273948, bias: 0.07456889624090217}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.0030184103019524535, bias: -0.12338540343952234}
      stance_ankle: {phi_b: -0.05596488754507915, phi_k_st: 0.03660742707390342, phi_a_st: 0.03740377811164918, phi_a_sw: 0.1135889384397881, dphi_t_st: -0.06739963121440588, dphi_il: -0.028838793483363382, dphi_k_st: 0.028487537404408996, dphi_a_st: -0.0058089292744117225, dphi_a_sw: -0.0025757180956110463, bias: -0.5952842811082406}
      swing_ankle: {phi_a_sw: 0.038941613289841075, dphi_a_sw: -0.08719733811994479, bias: 0.0942578700314818}
      hip_adduction: {phi_a_st: 0.2098961391016791, dphi_a_st: 0.05027064565265661, phi_roll: -0.004575168240231209, phi_yaw: -0.09851077744211803, phi_add: 0.06303754042506121, dphi_roll: 0.15030277109538903, dphi_yaw: 0.025792512087049593, dphi_add: -0.0890280012207327, bias: 0.2546416559698562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290796058962711, inter_leg: 0.9971170411461152, stance_knee: 1.0561587895980973, swing_knee: 0.817016305444368, stance_ankle: 1.0445626528764258, swing_ankle: 0.9429088787963614, hip_adduction: 0.9670260933299825}
    pd_gains:
      upper_body: {kp: 36.85790869154738, kd: 1.1376541790975505}
      inter_leg: {kp: 28.059159164706205, kd: 0.20806113211458085}
      stance_knee: {kp: 39.661231275398265, kd: 1.3027765554631245}
      swing_knee: {kp: 2.7334319240450835, kd: 0.08049931259031613}
      stance_ankle: {kp: 34.464157272722964, kd: 0.3306687021103633}
      swing_ankle: {kp: 6.801154738562168, kd: 0.4524087887047377}
      hip_adduction: {kp: 15.55650176239037, kd: 1.0483125611833826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03588122912471075, phi_a_st: -0.18254523697584982, dphi_b: -0.01678794262935173, dphi_k_st: 0.055873913497010284, dphi_k_sw: -0.05408235682123448, dphi_a_st: -0.009483913408117706, bias: -0.4546614831492339}
      inter_leg: {phi_t_st: -0.028549278401971252, phi_il: -0.007813714864062633, phi_k_st: 0.047482163970624075, phi_k_sw: -0.18038487796267982, phi_a_st: 0.06637337725513227, dphi_il: -0.17101216706464292, bias: 0.5186163052179339}
      stance_knee: {phi_k_st: -0.006327142818477202, dphi_k_st: 0.09921446401785164, bias: 0.0782215683686219}
      swing_knee: {phi_k_sw: 0.062047827920359934, dphi_k_sw: -0.007469162243538646, bias: -0.11555082365243684}
      stance_ankle: {phi_b: -0.0492623430217276, phi_k_st: 0.009258458282920976, phi_a_st: 0.04658752485008093, phi_a_sw: 0.1063411778424972, dphi_t_st: -0.06617228730756408, dphi_il: -0.0208162771263216, dphi_k_st: 0.02018305865360655, dphi_a_st: -0.0257973278339152, dphi_a_sw: 0.016384408011317568, bias: -0.5601596670660864}
      swing_ankle: {phi_a_sw: 0.045658179187668166, dphi_a_sw: -0.09864072543845766, bias: 0.08549605171733454}
      hip_adduction: {phi_a_st: 0.15114991600633057, dphi_a_st: -0.00038388290386604895, phi_roll: 0.042032762880301104, phi_yaw: -0.09198862604410246, phi_add: 0.100536245380731, dphi_roll: 0.13025251542740632, dphi_yaw: 0.020298809934102047, dphi_add: -0.1273644663957774, bias: 0.22022447279971666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270156791669647, inter_leg: 0.9740143626877742, stance_knee: 1.0322894848311832, swing_knee: 0.8590773042858751, stance_ankle: 1.0369164716239163, swing_ankle: 1.0105737432051844, hip_adduction: 0.9766642103458101}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1010711528803954}
      inter_leg: {kp: 28.051929726527035, kd: 0.20698377994081435}
      stance_knee: {kp: 39.65817898694146, kd: 1.285284066121381}
      swing_knee: {kp: 2.743496790510195, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.47056496357631, kd: 0.36556133625206044}
      swing_ankle: {kp: 6.793812380272949, kd: 0.44758215777077254}
      hip_adduction: {kp: 15.530945251774405, kd: 1.034506899502193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04435218737754959, phi_a_st: -0.20984326583455237, dphi_b: -0.027518429988948455, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.017402789990091972, dphi_a_st: 0.01861881167986738, bias: -0.47311401094545846}
      inter_leg: {phi_t_st: -0.018192301587988992, phi_il: -0.011830705856175293, phi_k_st: 0.050697752424347715, phi_k_sw: -0.18999867342673174, phi_a_st: 0.06901849516596228, dphi_il: -0.21158017046297764, bias: 0.5466116170984788}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.11498604658526312, bias: 0.07635723482700665}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.01621516983748959, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.055708713480131206, phi_k_st: 0.01899234784298293, phi_a_st: 0.034560873662688424, phi_a_sw: 0.1135889384397881, dphi_t_st: -0.07306509230474321, dphi_il: -0.028838793483363382, dphi_k_st: 0.026217912880600196, dphi_a_st: 0.010645159254551333, dphi_a_sw: 0.0062261342944021705, bias: -0.5657727636466471}
      swing_ankle: {phi_a_sw: 0.005659532004953524, dphi_a_sw: -0.08674150120643863, bias: 0.07057907478792343}
      hip_adduction: {phi_a_st: 0.2068344900628594, dphi_a_st: 0.039498204561192456, phi_roll: -0.025418475210659416, phi_yaw: -0.10163196628548303, phi_add: 0.10398570454435663, dphi_roll: 0.14997897616424943, dphi_yaw: 0.02164184426783772, dphi_add: -0.0890280012207327, bias: 0.22537122554790098}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9183609565306705, inter_leg: 1.0129167158984467, stance_knee: 1.062170533676779, swing_knee: 0.8245741255992862, stance_ankle: 1.0487412975496468, swing_ankle: 0.9475117896930897, hip_adduction: 0.9752432266674319}
    pd_gains:
      upper_body: {kp: 36.86686586211679, kd: 1.1354993036882868}
      inter_leg: {kp: 28.050279072703194, kd: 0.20258174792612518}
      stance_knee: {kp: 39.644538902764936, kd: 1.3045450806664431}
      swing_knee: {kp: 2.731776023047192, kd: 0.09096598312053662}
      stance_ankle: {kp: 34.45945526410081, kd: 0.32276504974211556}
      swing_ankle: {kp: 6.801774998330583, kd: 0.4541860085523958}
      hip_adduction: {kp: 15.541728722272197, kd: 1.0517272449162354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03878904176464114, phi_a_st: -0.18252647866572025, dphi_b: -0.01799708336993679, dphi_k_st: 0.053953550313274666, dphi_k_sw: -0.05674350482222895, dphi_a_st: -0.0066905612751547, bias: -0.4680313274039221}
      inter_leg: {phi_t_st: -0.033255233839707514, phi_il: -0.0154499926098609, phi_k_st: 0.05698015355480391, phi_k_sw: -0.16112221776179667, phi_a_st: 0.05723115113537911, dphi_il: -0.1632735516287697, bias: 0.5219765941436623}
      stance_knee: {phi_k_st: -0.011816272586192656, dphi_k_st: 0.08569404181074076, bias: 0.077665116549298}
      swing_knee: {phi_k_sw: 0.0649733507832245, dphi_k_sw: -0.004162687072950905, bias: -0.1186838910497335}
      stance_ankle: {phi_b: -0.03963210810210137, phi_k_st: 0.006794232854075607, phi_a_st: 0.04233061411172262, phi_a_sw: 0.10630565806320359, dphi_t_st: -0.05288018077677011, dphi_il: -0.02665885283046083, dphi_k_st: 0.021014046068618113, dphi_a_st: -0.031211402268960225, dphi_a_sw: 0.006332585967339067, bias: -0.5382542970286844}
      swing_ankle: {phi_a_sw: 0.043238797234505875, dphi_a_sw: -0.09725226722979931, bias: 0.09706740222960666}
      hip_adduction: {phi_a_st: 0.1421662398072742, dphi_a_st: 0.001436887334476598, phi_roll: 0.03590165959640644, phi_yaw: -0.09542163428723534, phi_add: 0.10353139313680113, dphi_roll: 0.12332858962674922, dphi_yaw: 0.021345867391480693, dphi_add: -0.1190742440215331, bias: 0.22876408655376118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325782374814547, inter_leg: 1.023311118225823, stance_knee: 1.064528079395855, swing_knee: 0.8725756052502567, stance_ankle: 1.0169416960616415, swing_ankle: 0.959364384236013, hip_adduction: 0.9610358480753031}
    pd_gains:
      upper_body: {kp: 36.933630865554015, kd: 1.1090326395627432}
      inter_leg: {kp: 28.036897338517875, kd: 0.18194534581813995}
      stance_knee: {kp: 39.644753004059574, kd: 1.2709908465675266}
      swing_knee: {kp: 2.741128263006508, kd: 0.0962383073652194}
      stance_ankle: {kp: 34.45397166388468, kd: 0.35560532051193444}
      swing_ankle: {kp: 6.806136266849841, kd: 0.4440027166909378}
      hip_adduction: {kp: 15.507423534150082, kd: 1.0455258203232372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06964099178775836, phi_a_st: -0.1827641162471382, dphi_b: -0.017686446022983093, dphi_k_st: 0.06689966399824643, dphi_k_sw: -0.03218906436688084, dphi_a_st: 0.02771033614651767, bias: -0.43255433084655104}
      inter_leg: {phi_t_st: -0.02740915661826593, phi_il: -0.008071422956318772, phi_k_st: 0.045719858468786456, phi_k_sw: -0.21631496033337969, phi_a_st: 0.06437573487128134, dphi_il: -0.20804711008751953, bias: 0.5314416223020904}
      stance_knee: {phi_k_st: 0.003134576079525409, dphi_k_st: 0.0797304595664361, bias: 0.0978703051584786}
      swing_knee: {phi_k_sw: 0.08714008515833385, dphi_k_sw: 0.03656747202420352, bias: -0.1286848065009384}
      stance_ankle: {phi_b: -0.05436423294190212, phi_k_st: 0.016438766010062587, phi_a_st: 0.058783047051666815, phi_a_sw: 0.11851510153700115, dphi_t_st: -0.10005154725845176, dphi_il: 0.001993033524832432, dphi_k_st: 0.029073146527688186, dphi_a_st: -0.0032858204727380467, dphi_a_sw: 0.006175426758017689, bias: -0.6015702362838833}
      swing_ankle: {phi_a_sw: -0.023994033868734124, dphi_a_sw: -0.0774668358775415, bias: 0.08560946249568077}
      hip_adduction: {phi_a_st: 0.20918638066903028, dphi_a_st: 0.05237543920774815, phi_roll: -0.005831214418012021, phi_yaw: -0.12323387886664083, phi_add: 0.07489610330352105, dphi_roll: 0.11145498469642723, dphi_yaw: 0.05266743973358614, dphi_add: -0.08845539655424708, bias: 0.2735400290411015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309885982743329, inter_leg: 1.0170654434052526, stance_knee: 1.0436132981088495, swing_knee: 0.850603201347687, stance_ankle: 1.039575884563764, swing_ankle: 0.9762639424722533, hip_adduction: 0.9599489972528598}
    pd_gains:
      upper_body: {kp: 36.86970518892907, kd: 1.1081602512789266}
      inter_leg: {kp: 28.069765953885078, kd: 0.2159167018681724}
      stance_knee: {kp: 39.649197985149165, kd: 1.2857336151960752}
      swing_knee: {kp: 2.7571954182562877, kd: 0.08754044311776982}
      stance_ankle: {kp: 34.45171034772038, kd: 0.3544774374592758}
      swing_ankle: {kp: 6.7951898769569095, kd: 0.44943349448847336}
      hip_adduction: {kp: 15.512074858700819, kd: 1.0323709988349457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04942687423555862, phi_a_st: -0.20118317150008605, dphi_b: -0.020938240364602588, dphi_k_st: 0.09326164287925008, dphi_k_sw: -0.029243759131453828, dphi_a_st: 0.010828343123152576, bias: -0.46018778273635647}
      inter_leg: {phi_t_st: -0.02916929312975651, phi_il: 0.03983010639783238, phi_k_st: 0.05193921623696892, phi_k_sw: -0.17444135463815558, phi_a_st: 0.06136911366886759, dphi_il: -0.21189533294241142, bias: 0.5314123966935419}
      stance_knee: {phi_k_st: -0.0070345893293712845, dphi_k_st: 0.0770238081575675, bias: 0.09063013034070899}
      swing_knee: {phi_k_sw: 0.08287082561664535, dphi_k_sw: 0.03698208576851104, bias: -0.16275084508199691}
      stance_ankle: {phi_b: -0.05576871460419617, phi_k_st: 0.014127312890671654, phi_a_st: 0.05568976635304401, phi_a_sw: 0.11594730783892292, dphi_t_st: -0.05418644280297128, dphi_il: -0.015357480236194722, dphi_k_st: 0.01090060545307002, dphi_a_st: 0.000405611905064525, dphi_a_sw: 0.01205991740926519, bias: -0.5697447602066992}
      swing_ankle: {phi_a_sw: -0.013131877331354028, dphi_a_sw: -0.07315056594357155, bias: 0.06615062109753417}
      hip_adduction: {phi_a_st: 0.1673783316391766, dphi_a_st: 0.020719558614310053, phi_roll: 0.03701877643111527, phi_yaw: -0.09430563540009941, phi_add: 0.11315079042301786, dphi_roll: 0.1555939274385177, dphi_yaw: 0.021759363344687, dphi_add: -0.08372926468692887, bias: 0.24819610027216177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385729509727372, inter_leg: 0.9757209144679905, stance_knee: 1.0388214890916683, swing_knee: 0.8613842421050861, stance_ankle: 1.0129048696447234, swing_ankle: 0.9721368406255153, hip_adduction: 1.023534375569408}
    pd_gains:
      upper_body: {kp: 36.85987438133378, kd: 1.133599521907892}
      inter_leg: {kp: 28.03674320164232, kd: 0.20258546775421798}
      stance_knee: {kp: 39.6438268256152, kd: 1.2771341621098937}
      swing_knee: {kp: 2.7601673757786447, kd: 0.07922230904477279}
      stance_ankle: {kp: 34.46699531707038, kd: 0.3625656361034722}
      swing_ankle: {kp: 6.806263135341775, kd: 0.45183307813811796}
      hip_adduction: {kp: 15.525678152485817, kd: 1.0193550945655265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.027638986759620374, phi_a_st: -0.2028652840692497, dphi_b: -0.02459536031989793, dphi_k_st: 0.09814734379266725, dphi_k_sw: -0.030474131907067017, dphi_a_st: 0.02142956223395989, bias: -0.4757427366411894}
      inter_leg: {phi_t_st: -0.038021771123982695, phi_il: 0.005340425527876732, phi_k_st: 0.0551254828920535, phi_k_sw: -0.19836804465075708, phi_a_st: 0.050046048475522034, dphi_il: -0.17653324812300777, bias: 0.5272474170539992}
      stance_knee: {phi_k_st: -0.007237699052850027, dphi_k_st: 0.06841274521130072, bias: 0.07278343624144455}
      swing_knee: {phi_k_sw: 0.0848604654942877, dphi_k_sw: 0.0019322927090378642, bias: -0.16752783855711656}
      stance_ankle: {phi_b: -0.01749046051773702, phi_k_st: 0.00782749260710531, phi_a_st: 0.06645179567733218, phi_a_sw: 0.11980888886046008, dphi_t_st: -0.05516114517921816, dphi_il: -0.020004607105480677, dphi_k_st: 0.015016898184725326, dphi_a_st: 0.0018525492517760195, dphi_a_sw: 0.00045043674617964696, bias: -0.5326470395451993}
      swing_ankle: {phi_a_sw: 0.04106712328588327, dphi_a_sw: -0.08415797504757902, bias: 0.07897249829530861}
      hip_adduction: {phi_a_st: 0.15746459672208152, dphi_a_st: 0.024888156189565035, phi_roll: 0.046930556319971686, phi_yaw: -0.09844823626613283, phi_add: 0.10575459317137739, dphi_roll: 0.1595174943456027, dphi_yaw: 0.05936398720116341, dphi_add: -0.1287252118210902, bias: 0.22070772247525822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.934645566086813, inter_leg: 1.023660064850916, stance_knee: 1.0331836730277073, swing_knee: 0.8550941213546173, stance_ankle: 1.0233446544018754, swing_ankle: 0.9564218755854795, hip_adduction: 0.9604543031947095}
    pd_gains:
      upper_body: {kp: 36.88587001211491, kd: 1.0981925977428129}
      inter_leg: {kp: 28.084568067303778, kd: 0.20874219248903145}
      stance_knee: {kp: 39.66808771096325, kd: 1.2841399133966669}
      swing_knee: {kp: 2.7479971794946456, kd: 0.0665839158097951}
      stance_ankle: {kp: 34.43701431388496, kd: 0.3628711615609385}
      swing_ankle: {kp: 6.784802764028051, kd: 0.4533502347355531}
      hip_adduction: {kp: 15.511491806661697, kd: 1.0354038918196542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04728471539989895, phi_a_st: -0.21682537768795243, dphi_b: -0.036992348048603595, dphi_k_st: 0.05472262525997974, dphi_k_sw: -0.019070401314564465, dphi_a_st: 0.009984670900784911, bias: -0.4456096632287649}
      inter_leg: {phi_t_st: -0.03510746265488511, phi_il: 0.033986113761316515, phi_k_st: 0.06165814553135122, phi_k_sw: -0.185033971989739, phi_a_st: 0.051165020988282225, dphi_il: -0.18965042904969096, bias: 0.5543590498664648}
      stance_knee: {phi_k_st: -0.008724773893068846, dphi_k_st: 0.07934051295611383, bias: 0.08716598786190019}
      swing_knee: {phi_k_sw: 0.07354511516709329, dphi_k_sw: 0.0358469881978955, bias: -0.12250987577217672}
      stance_ankle: {phi_b: -0.05754139870467757, phi_k_st: 0.013964750647607929, phi_a_st: 0.043734862057388926, phi_a_sw: 0.11864646393264494, dphi_t_st: -0.06612121145934088, dphi_il: -0.021515150180465323, dphi_k_st: 0.02088408775834448, dphi_a_st: 0.009323566685366384, dphi_a_sw: -0.0038629063557465287, bias: -0.5972069538367631}
      swing_ankle: {phi_a_sw: -0.06175003963970612, dphi_a_sw: -0.064972452341525, bias: 0.06996634772813883}
      hip_adduction: {phi_a_st: 0.17798825725481826, dphi_a_st: 0.04113711168050083, phi_roll: -0.010980591617066333, phi_yaw: -0.1054490131418629, phi_add: 0.0749644326248869, dphi_roll: 0.15116953591121843, dphi_yaw: 0.004515207046400798, dphi_add: -0.08104303699242343, bias: 0.2559842519518804}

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
    learning_rates: {upper_body: 0.9025564192266299, inter_leg: 1.013150889656962, stance_knee: 1.0425333902432459, swing_knee: 0.8550026158308086, stance_ankle: 1.0373366667061177, swing_ankle: 0.9525570822918885, hip_adduction: 0.9648562237682663}
    pd_gains:
      upper_body: {kp: 36.899039888463726, kd: 1.1049434505252134}
      inter_leg: {kp: 28.059890543842332, kd: 0.2110049652639872}
      stance_knee: {kp: 39.58778179519649, kd: 1.2966620534224007}
      swing_knee: {kp: 2.734876896220363, kd: 0.07811583541147209}
      stance_ankle: {kp: 34.45342163077318, kd: 0.37735646728073213}
      swing_ankle: {kp: 6.83450187692128, kd: 0.4627205227913466}
      hip_adduction: {kp: 15.490876711956085, kd: 1.0420661611211601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04162705875541677, phi_a_st: -0.21750572624632997, dphi_b: -0.035654707490044686, dphi_k_st: 0.062252770482150915, dphi_k_sw: -0.024305263568219073, dphi_a_st: 0.00917233009521104, bias: -0.46788066262210654}
      inter_leg: {phi_t_st: -0.057434519911696, phi_il: 0.04105415845001184, phi_k_st: 0.05223208392478837, phi_k_sw: -0.20169240414688883, phi_a_st: 0.07239372195530447, dphi_il: -0.1965483424098471, bias: 0.5212140376208229}
      stance_knee: {phi_k_st: -0.014297302049241237, dphi_k_st: 0.07155965862384067, bias: 0.08847217905066421}
      swing_knee: {phi_k_sw: 0.07325213722554862, dphi_k_sw: 0.006079966897370103, bias: -0.11557032500755056}
      stance_ankle: {phi_b: -0.06111204193578935, phi_k_st: 0.022410710207252195, phi_a_st: 0.06382210190322984, phi_a_sw: 0.10985626589612374, dphi_t_st: -0.05519556471331093, dphi_il: -0.01604877214824368, dphi_k_st: 0.019035382522039127, dphi_a_st: -0.027974265447998817, dphi_a_sw: 0.0011329414911163162, bias: -0.5798504693233667}
      swing_ankle: {phi_a_sw: -0.004381233019775811, dphi_a_sw: -0.08931309004012501, bias: 0.05945594466530975}
      hip_adduction: {phi_a_st: 0.20913000228249407, dphi_a_st: 0.019860834104174562, phi_roll: -0.01471725151363175, phi_yaw: -0.1167796174975748, phi_add: 0.10828247694298451, dphi_roll: 0.15479805150279213, dphi_yaw: 0.01943320860554318, dphi_add: -0.13058513097779179, bias: 0.2374956976521448}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8954454713974145, inter_leg: 0.9656010741069788, stance_knee: 1.0092892574247587, swing_knee: 0.8485746091171418, stance_ankle: 1.0580628531328702, swing_ankle: 0.9583193804039449, hip_adduction: 0.9784680215601668}
    pd_gains:
      upper_body: {kp: 36.91602816705355, kd: 1.1346310953787406}
      inter_leg: {kp: 28.052907731298696, kd: 0.21077743956913583}
      stance_knee: {kp: 39.641710597527805, kd: 1.3127540240251696}
      swing_knee: {kp: 2.739834041976001, kd: 0.08660579308448428}
      stance_ankle: {kp: 34.47083417523523, kd: 0.3715550678114364}
      swing_ankle: {kp: 6.796620478851325, kd: 0.4133500152537466}
      hip_adduction: {kp: 15.53892267097755, kd: 1.040939043142057}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053766756947229655, phi_a_st: -0.1770132645750717, dphi_b: -0.021136271554998688, dphi_k_st: 0.04072065537713815, dphi_k_sw: -0.033987076812893154, dphi_a_st: 0.001786248018050075, bias: -0.4670937543818398}
      inter_leg: {phi_t_st: -0.02236795164600444, phi_il: 0.009040868338693372, phi_k_st: 0.06901565924804445, phi_k_sw: -0.20266482569292027, phi_a_st: 0.07093975166396249, dphi_il: -0.20451681425268242, bias: 0.5372415146849847}
      stance_knee: {phi_k_st: -0.02184429103693643, dphi_k_st: 0.08182380030367196, bias: 0.08633552170381593}
      swing_knee: {phi_k_sw: 0.07343427728952069, dphi_k_sw: -0.003711922909779253, bias: -0.12893559917029304}
      stance_ankle: {phi_b: -0.059859664177946234, phi_k_st: -0.026846239551857956, phi_a_st: 0.04907592952185715, phi_a_sw: 0.11771108972818119, dphi_t_st: -0.09829554659963094, dphi_il: -0.016345010630777132, dphi_k_st: 0.02800772817596817, dphi_a_st: -0.02920148517581627, dphi_a_sw: 0.0009195196451959979, bias: -0.5819127328207782}
      swing_ankle: {phi_a_sw: 0.03596194948748681, dphi_a_sw: -0.08243517106704588, bias: 0.06775640999359714}
      hip_adduction: {phi_a_st: 0.15821667449539747, dphi_a_st: 0.03417554671142909, phi_roll: 0.028571871522130612, phi_yaw: -0.09326173654854467, phi_add: 0.09193043880747719, dphi_roll: 0.12976835960324362, dphi_yaw: 0.018528874724597643, dphi_add: -0.1281953809532731, bias: 0.2242504207544313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306718305586678, inter_leg: 0.9730746955352223, stance_knee: 1.017047451803355, swing_knee: 0.8354144887963438, stance_ankle: 1.0555897687497344, swing_ankle: 0.9775173963530468, hip_adduction: 0.9894284455457102}
    pd_gains:
      upper_body: {kp: 36.86994837300264, kd: 1.0971046879450042}
      inter_leg: {kp: 28.07412903717575, kd: 0.2049966111732768}
      stance_knee: {kp: 39.640646981832624, kd: 1.311050858037345}
      swing_knee: {kp: 2.7305620092418033, kd: 0.07334129099850242}
      stance_ankle: {kp: 34.468136591608136, kd: 0.38108441787580954}
      swing_ankle: {kp: 6.758441296951856, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.53255967699498, kd: 1.043869426725697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03748005449819446, phi_a_st: -0.19480498910234487, dphi_b: -0.030066492245277732, dphi_k_st: 0.05922669722621542, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.0012559510764575627, bias: -0.4673341697815169}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: -0.001248186890544266, phi_k_st: 0.07311919446192283, phi_k_sw: -0.20843855795957492, phi_a_st: 0.06623884764133793, dphi_il: -0.1786464648431749, bias: 0.5332931919289293}
      stance_knee: {phi_k_st: -0.021546591371823874, dphi_k_st: 0.08600628725197959, bias: 0.08697783281521672}
      swing_knee: {phi_k_sw: 0.05827248770044688, dphi_k_sw: 0.0030184103019524535, bias: -0.14835232648747795}
      stance_ankle: {phi_b: -0.032270947873217035, phi_k_st: 0.0392289927933892, phi_a_st: 0.03740377811164918, phi_a_sw: 0.08935597921855643, dphi_t_st: -0.05902523715305232, dphi_il: -0.017458241460749476, dphi_k_st: 0.023444486628137935, dphi_a_st: -0.0058089292744117225, dphi_a_sw: -0.0017142047113499394, bias: -0.5807322926546274}
      swing_ankle: {phi_a_sw: 0.027843851089526177, dphi_a_sw: -0.08719733811994479, bias: 0.1027202032779422}
      hip_adduction: {phi_a_st: 0.15343878641341324, dphi_a_st: 0.009246610581778175, phi_roll: 0.019323288545117157, phi_yaw: -0.09851077744211803, phi_add: 0.09855645811835576, dphi_roll: 0.14997239437401594, dphi_yaw: 0.025792512087049593, dphi_add: -0.11671200389543399, bias: 0.22638648222554142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9314714570932991, inter_leg: 0.9779372625735797, stance_knee: 1.0572753060710136, swing_knee: 0.8166950452788061, stance_ankle: 1.0531080843522076, swing_ankle: 0.983373384164665, hip_adduction: 0.9750882358336832}
    pd_gains:
      upper_body: {kp: 36.86653922887971, kd: 1.1275088502362016}
      inter_leg: {kp: 28.049152001922483, kd: 0.19856891983746977}
      stance_knee: {kp: 39.64569849653721, kd: 1.3057242716627926}
      swing_knee: {kp: 2.7345661190652057, kd: 0.08939558708589813}
      stance_ankle: {kp: 34.462491561570765, kd: 0.3290522688603203}
      swing_ankle: {kp: 6.802870576712308, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.542994537571444, kd: 1.0355910274713083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05331121480029632, phi_a_st: -0.1833746118007148, dphi_b: -0.03167827269352386, dphi_k_st: 0.0558959188824527, dphi_k_sw: -0.016742349609379065, dphi_a_st: 1.1091687511601868e-05, bias: -0.46961335837662044}
      inter_leg: {phi_t_st: -0.04626870027145791, phi_il: -0.015329065466882178, phi_k_st: 0.0721741818021805, phi_k_sw: -0.1719372891638307, phi_a_st: 0.05091527972266914, dphi_il: -0.16760695505886178, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.0009189550703249108, dphi_k_st: 0.08891244536529216, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.07970626478478282, dphi_k_sw: 0.019731791088841315, bias: -0.12294694513359541}
      stance_ankle: {phi_b: -0.03479146537212058, phi_k_st: 0.006356418524594839, phi_a_st: 0.03952451865876059, phi_a_sw: 0.10649654729298816, dphi_t_st: -0.05838858762639232, dphi_il: -0.022743655903320593, dphi_k_st: -0.007968079954442079, dphi_a_st: -0.02409879018237736, dphi_a_sw: -0.004109443993531922, bias: -0.5399171971333245}
      swing_ankle: {phi_a_sw: 0.03771392723850382, dphi_a_sw: -0.09944122285899158, bias: 0.0872218083551542}
      hip_adduction: {phi_a_st: 0.16236790140183105, dphi_a_st: 0.0011196411977079709, phi_roll: 0.038752950520159604, phi_yaw: -0.0919747184686405, phi_add: 0.1149471863792246, dphi_roll: 0.1290399902479335, dphi_yaw: 0.025961518578112137, dphi_add: -0.12814508259174623, bias: 0.23907123332870328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263349329842411, inter_leg: 0.9749695600428475, stance_knee: 0.999423995824693, swing_knee: 0.8458662488776705, stance_ankle: 1.0403314617128956, swing_ankle: 0.9558466422916865, hip_adduction: 0.9862610850068234}
    pd_gains:
      upper_body: {kp: 36.89173697233262, kd: 1.0882106401999776}
      inter_leg: {kp: 28.08700971084526, kd: 0.21846806826492113}
      stance_knee: {kp: 39.63947906234103, kd: 1.3114140988922312}
      swing_knee: {kp: 2.731236909527808, kd: 0.08587769871027248}
      stance_ankle: {kp: 34.45524105811486, kd: 0.3829403119457451}
      swing_ankle: {kp: 6.795934650503581, kd: 0.45189948333804913}
      hip_adduction: {kp: 15.516204198497181, kd: 1.0334383989133171}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044453261244599224, phi_a_st: -0.16843412491611356, dphi_b: -0.02829554816026495, dphi_k_st: 0.061739696526305766, dphi_k_sw: -0.0333088429687562, dphi_a_st: 0.003437331285738133, bias: -0.4868040390455464}
      inter_leg: {phi_t_st: -0.01967524621263863, phi_il: 0.032542244610442646, phi_k_st: 0.06551714177913213, phi_k_sw: -0.21224479900764973, phi_a_st: 0.06469660493480947, dphi_il: -0.19972227531781547, bias: 0.5204882077321292}
      stance_knee: {phi_k_st: -0.016486705648080906, dphi_k_st: 0.07654338767108534, bias: 0.0934038606495575}
      swing_knee: {phi_k_sw: 0.07138005170178989, dphi_k_sw: 0.0336908853885806, bias: -0.14116878814741196}
      stance_ankle: {phi_b: -0.06029624029750808, phi_k_st: -0.020868761266821117, phi_a_st: 0.03788129714688437, phi_a_sw: 0.1184906608908316, dphi_t_st: -0.06716735736056689, dphi_il: -0.007307351164060678, dphi_k_st: 0.031418637332770574, dphi_a_st: 0.006807015494021696, dphi_a_sw: -0.026035781870955864, bias: -0.5336176963969087}
      swing_ankle: {phi_a_sw: 0.038768042758740046, dphi_a_sw: -0.08544615196992633, bias: 0.06141185864489042}
      hip_adduction: {phi_a_st: 0.20711672473765833, dphi_a_st: 0.024036195714500195, phi_roll: 0.025658061216852646, phi_yaw: -0.09963688458786082, phi_add: 0.09481068315321406, dphi_roll: 0.16696450384169798, dphi_yaw: 0.01618979327569166, dphi_add: -0.13407877715710043, bias: 0.24063740644468096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221823999431285, inter_leg: 1.0160822059957264, stance_knee: 1.027956711536586, swing_knee: 0.8581117078901723, stance_ankle: 1.038500638661573, swing_ankle: 0.971132307562071, hip_adduction: 0.9791442879139375}
    pd_gains:
      upper_body: {kp: 36.86073931015737, kd: 1.1347685973619632}
      inter_leg: {kp: 28.068037738119937, kd: 0.20977772248033813}
      stance_knee: {kp: 39.64866701908384, kd: 1.2837375795888855}
      swing_knee: {kp: 2.7390514776984016, kd: 0.0846094552959973}
      stance_ankle: {kp: 34.46664721595436, kd: 0.3652824545291042}
      swing_ankle: {kp: 6.771581435921436, kd: 0.45419191999470654}
      hip_adduction: {kp: 15.517265706404897, kd: 1.024316493413888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04201767674823348, phi_a_st: -0.2084734957643576, dphi_b: -0.025201530672317177, dphi_k_st: 0.0702198892084466, dphi_k_sw: -0.03363532288311349, dphi_a_st: 0.03341896311203645, bias: -0.45828416127514815}
      inter_leg: {phi_t_st: -0.02249872376384099, phi_il: 0.0032464627781723094, phi_k_st: 0.06409356109940856, phi_k_sw: -0.18797402561352, phi_a_st: 0.08514019273351318, dphi_il: -0.18172060658760208, bias: 0.5223847451241679}
      stance_knee: {phi_k_st: -0.015312818123166249, dphi_k_st: 0.10995754250015867, bias: 0.07165879676844843}
      swing_knee: {phi_k_sw: 0.07752795999735737, dphi_k_sw: 0.005631231530140999, bias: -0.12241314093367488}
      stance_ankle: {phi_b: -0.04653808621788975, phi_k_st: 0.0205458120563373, phi_a_st: 0.053441668895945524, phi_a_sw: 0.11951395438030019, dphi_t_st: -0.05377448619620956, dphi_il: -0.020122705245422295, dphi_k_st: 0.01057862047264689, dphi_a_st: -0.03150643795201471, dphi_a_sw: 0.017734300413234916, bias: -0.5449909914491747}
      swing_ankle: {phi_a_sw: -0.06150943817288087, dphi_a_sw: -0.10457858930704192, bias: 0.07642493110354352}
      hip_adduction: {phi_a_st: 0.15065576216871412, dphi_a_st: 0.0026377168971293955, phi_roll: 0.04309781804507766, phi_yaw: -0.10291294872740746, phi_add: 0.10183331901052085, dphi_roll: 0.13108921558148554, dphi_yaw: 0.045647219364680434, dphi_add: -0.13642403621593396, bias: 0.2548323299227808}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500520699288552, inter_leg: 0.9687910465148213, stance_knee: 1.0572753060710136, swing_knee: 0.8200533912926914, stance_ankle: 1.0531080843522076, swing_ankle: 1.0074935588472822, hip_adduction: 0.9767720410400325}
    pd_gains:
      upper_body: {kp: 36.892546458160886, kd: 1.1366775033324232}
      inter_leg: {kp: 28.049152001922483, kd: 0.19856891983746977}
      stance_knee: {kp: 39.663611018273755, kd: 1.271478788264741}
      swing_knee: {kp: 2.7345661190652057, kd: 0.08939558708589813}
      stance_ankle: {kp: 34.47743724314967, kd: 0.364947664319548}
      swing_ankle: {kp: 6.809508625826253, kd: 0.4598248059659507}
      hip_adduction: {kp: 15.5401208341689, kd: 1.052099289326959}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04127485728847397, phi_a_st: -0.1833746118007148, dphi_b: -0.017625778376191666, dphi_k_st: 0.0558959188824527, dphi_k_sw: -0.03416008504762666, dphi_a_st: 0.013237799467804963, bias: -0.4669176636103212}
      inter_leg: {phi_t_st: -0.024474565302769494, phi_il: -0.0184401067227402, phi_k_st: 0.07038776654493147, phi_k_sw: -0.1719372891638307, phi_a_st: 0.06946979823944288, dphi_il: -0.16760695505886178, bias: 0.545324944225517}
      stance_knee: {phi_k_st: -0.0009189550703249108, dphi_k_st: 0.08860959525702389, bias: 0.07440176081249857}
      swing_knee: {phi_k_sw: 0.07763566380833323, dphi_k_sw: 0.021828582879177653, bias: -0.11493854931049698}
      stance_ankle: {phi_b: -0.05147840964009664, phi_k_st: 0.02078572714675071, phi_a_st: 0.044320855329623085, phi_a_sw: 0.10649654729298816, dphi_t_st: -0.05838858762639232, dphi_il: -0.026955604057662612, dphi_k_st: 0.029371495472334627, dphi_a_st: -0.02409879018237736, dphi_a_sw: 0.008072590369981255, bias: -0.5635954074334263}
      swing_ankle: {phi_a_sw: 0.042591912254267596, dphi_a_sw: -0.0808845786569671, bias: 0.06942896043797842}
      hip_adduction: {phi_a_st: 0.2108227085289405, dphi_a_st: 0.0011196411977079709, phi_roll: -0.012327828449665262, phi_yaw: -0.08646591590036733, phi_add: 0.11644005411574115, dphi_roll: 0.1290399902479335, dphi_yaw: 0.016060888209377604, dphi_add: -0.1333584926456319, bias: 0.2323978614790247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9334618707570891, inter_leg: 0.9714766962951297, stance_knee: 1.0152496835003844, swing_knee: 0.8386475773936631, stance_ankle: 1.0428744963206302, swing_ankle: 0.9708804892263522, hip_adduction: 1.001023592476905}
    pd_gains:
      upper_body: {kp: 36.91621384917205, kd: 1.0828073789805885}
      inter_leg: {kp: 28.083131344673866, kd: 0.21979530807575112}
      stance_knee: {kp: 39.650853176324134, kd: 1.3134924843080886}
      swing_knee: {kp: 2.740708476186989, kd: 0.08837311402566875}
      stance_ankle: {kp: 34.473946400099685, kd: 0.3919572602681969}
      swing_ankle: {kp: 6.809022714293428, kd: 0.4261354971160475}
      hip_adduction: {kp: 15.52012073306465, kd: 1.027339185330756}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04139163718572485, phi_a_st: -0.1743456660160949, dphi_b: -0.03782346406665509, dphi_k_st: 0.037726928452869776, dphi_k_sw: -0.0496787375729856, dphi_a_st: 0.002646317879887164, bias: -0.4581580158984694}
      inter_leg: {phi_t_st: -0.028107699427378736, phi_il: 0.001736287124841219, phi_k_st: 0.07576781848429232, phi_k_sw: -0.2195227952530652, phi_a_st: 0.06214014713241807, dphi_il: -0.19842090519557992, bias: 0.5379351854925809}
      stance_knee: {phi_k_st: -0.024771902309265712, dphi_k_st: 0.08144696055216218, bias: 0.08740857395556596}
      swing_knee: {phi_k_sw: 0.0730798417183251, dphi_k_sw: 0.057465170043321405, bias: -0.13376853738263866}
      stance_ankle: {phi_b: -0.06423339978355827, phi_k_st: -0.03609583901607873, phi_a_st: 0.046137156937007776, phi_a_sw: 0.11936061607100625, dphi_t_st: -0.10277711644270737, dphi_il: -0.005160668350418257, dphi_k_st: 0.04637605762225196, dphi_a_st: -0.006073112370278369, dphi_a_sw: -0.009025927541855435, bias: -0.5776115904289879}
      swing_ankle: {phi_a_sw: 0.03859264308100058, dphi_a_sw: -0.08677795672838735, bias: 0.11608743617585125}
      hip_adduction: {phi_a_st: 0.17437536949939095, dphi_a_st: 0.0520543810008732, phi_roll: 0.025030761030963244, phi_yaw: -0.08839578442243191, phi_add: 0.09326770105714469, dphi_roll: 0.15864082782630348, dphi_yaw: 0.03933431057366287, dphi_add: -0.13308938649575822, bias: 0.23777223811736958}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9434214647846738, inter_leg: 0.9751296999365272, stance_knee: 1.0436132981088495, swing_knee: 0.8590773042858751, stance_ankle: 1.0215754405337654, swing_ankle: 0.9762639424722533, hip_adduction: 0.9715537679994444}
    pd_gains:
      upper_body: {kp: 36.86970518892907, kd: 1.1000943699552523}
      inter_leg: {kp: 28.051929726527035, kd: 0.20698377994081435}
      stance_knee: {kp: 39.63844641801003, kd: 1.2832834170859495}
      swing_knee: {kp: 2.7571954182562877, kd: 0.08270895606118796}
      stance_ankle: {kp: 34.45354452884335, kd: 0.36379508239702}
      swing_ankle: {kp: 6.808676500038692, kd: 0.44758215777077254}
      hip_adduction: {kp: 15.509909143942176, kd: 1.0323709988349457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04942687423555862, phi_a_st: -0.20984326583455237, dphi_b: -0.027518429988948455, dphi_k_st: 0.06677836636393066, dphi_k_sw: -0.02347706090008695, dphi_a_st: 0.01861881167986738, bias: -0.46018778273635647}
      inter_leg: {phi_t_st: -0.027861243795660195, phi_il: 0.03983010639783238, phi_k_st: 0.05193921623696892, phi_k_sw: -0.2063426066869778, phi_a_st: 0.049490337960445836, dphi_il: -0.19595102804782497, bias: 0.5314123966935419}
      stance_knee: {phi_k_st: -0.013420717628278105, dphi_k_st: 0.07695021919273948, bias: 0.07163859643743713}
      swing_knee: {phi_k_sw: 0.08546448092083389, dphi_k_sw: 0.03698208576851104, bias: -0.16275084508199691}
      stance_ankle: {phi_b: -0.052179522481871875, phi_k_st: 0.014127312890671654, phi_a_st: 0.05568976635304401, phi_a_sw: 0.12418437712081844, dphi_t_st: -0.06739963121440588, dphi_il: -0.015357480236194722, dphi_k_st: 0.025277187019592553, dphi_a_st: 0.010645159254551333, dphi_a_sw: -0.0025757180956110463, bias: -0.5952842811082406}
      swing_ankle: {phi_a_sw: 0.03721902449652111, dphi_a_sw: -0.08674150120643863, bias: 0.07057907478792343}
      hip_adduction: {phi_a_st: 0.1673783316391766, dphi_a_st: 0.020719558614310053, phi_roll: 0.03701877643111527, phi_yaw: -0.11194417013715179, phi_add: 0.06303754042506121, dphi_roll: 0.16083113993511972, dphi_yaw: 0.049707586261623436, dphi_add: -0.11776151007333213, bias: 0.2546416559698562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429839825933203, inter_leg: 0.9778071881290226, stance_knee: 1.0388521203642003, swing_knee: 0.8467194259131982, stance_ankle: 1.0278536661907975, swing_ankle: 0.9723799897478255, hip_adduction: 1.0272395527936358}
    pd_gains:
      upper_body: {kp: 36.86426584493373, kd: 1.1351265015892895}
      inter_leg: {kp: 28.07181157496168, kd: 0.21956477036249772}
      stance_knee: {kp: 39.645701967168925, kd: 1.2770223249371597}
      swing_knee: {kp: 2.758580422547734, kd: 0.09190051814091595}
      stance_ankle: {kp: 34.452378579933374, kd: 0.3561247797800756}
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
      upper_body: {phi_b: 0.05042204556592299, phi_a_st: -0.1878229782326722, dphi_b: -0.025263198305630195, dphi_k_st: 0.09510480154380306, dphi_k_sw: -0.020308753569539068, dphi_a_st: 0.01431344677699994, bias: -0.4560619183246671}
      inter_leg: {phi_t_st: -0.02715240205988281, phi_il: 0.041454680443635684, phi_k_st: 0.054883282993304625, phi_k_sw: -0.19800223028247863, phi_a_st: 0.05127774512705809, dphi_il: -0.19650491299336167, bias: 0.5246141920438061}
      stance_knee: {phi_k_st: -0.0084942431691482, dphi_k_st: 0.07950559076535967, bias: 0.0816542343804096}
      swing_knee: {phi_k_sw: 0.07590938214854258, dphi_k_sw: 0.03008092613703974, bias: -0.16464389344498778}
      stance_ankle: {phi_b: -0.05485940176453108, phi_k_st: 0.018068480719424795, phi_a_st: 0.04944200854020934, phi_a_sw: 0.12492746980219334, dphi_t_st: -0.05383455430464437, dphi_il: -0.019061836190745036, dphi_k_st: 0.024793882108811206, dphi_a_st: -0.00679966493480543, dphi_a_sw: 0.004066222533695452, bias: -0.572565908886002}
      swing_ankle: {phi_a_sw: 0.03991760978005934, dphi_a_sw: -0.10638071164226956, bias: 0.07491458299327455}
      hip_adduction: {phi_a_st: 0.16375215503448426, dphi_a_st: 0.025566858370684998, phi_roll: 0.03425453765415026, phi_yaw: -0.08596606823842176, phi_add: 0.113114851427132, dphi_roll: 0.16265804941846584, dphi_yaw: 0.022627502243738416, dphi_add: -0.1118772691752425, bias: 0.2418097729861346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9359246732594039, inter_leg: 0.981392043338904, stance_knee: 1.054026772697249, swing_knee: 0.8389721134728456, stance_ankle: 1.022414615270873, swing_ankle: 0.9847520251275433, hip_adduction: 1.0222795800551143}
    pd_gains:
      upper_body: {kp: 36.859419669541694, kd: 1.1309785292509682}
      inter_leg: {kp: 28.064334761078772, kd: 0.19839924219058708}
      stance_knee: {kp: 39.64031962016499, kd: 1.27621586184262}
      swing_knee: {kp: 2.7566925782747513, kd: 0.08113185048742455}
      stance_ankle: {kp: 34.452512399288516, kd: 0.37282697987595675}
      swing_ankle: {kp: 6.810375500788606, kd: 0.455672479295621}
      hip_adduction: {kp: 15.540403929914937, kd: 1.0367825258487726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050081876135321536, phi_a_st: -0.1916191203918871, dphi_b: -0.015205323557422531, dphi_k_st: 0.09670092790946959, dphi_k_sw: -0.028113768347035023, dphi_a_st: 0.021782024278697614, bias: -0.46713100390664974}
      inter_leg: {phi_t_st: -0.03715560979070013, phi_il: 0.03187457368784141, phi_k_st: 0.04586297716015976, phi_k_sw: -0.20216915260099624, phi_a_st: 0.047547828169278224, dphi_il: -0.1830044222791814, bias: 0.5230119607421817}
      stance_knee: {phi_k_st: -0.008208890489630347, dphi_k_st: 0.06156947346893894, bias: 0.07289654298044777}
      swing_knee: {phi_k_sw: 0.08153291966947107, dphi_k_sw: 0.040722371654148236, bias: -0.161522158930042}
      stance_ankle: {phi_b: -0.06305602128676166, phi_k_st: 0.0037821382937356677, phi_a_st: 0.05321644315285387, phi_a_sw: 0.11027303788085475, dphi_t_st: -0.04651034931557112, dphi_il: -0.017517497233871915, dphi_k_st: 0.025391162023623876, dphi_a_st: -0.0029797601034468836, dphi_a_sw: -0.007211025625744343, bias: -0.5651895883529614}
      swing_ankle: {phi_a_sw: 0.046749654506604635, dphi_a_sw: -0.09676143535464556, bias: 0.0727441805109598}
      hip_adduction: {phi_a_st: 0.1661456052019617, dphi_a_st: 0.0301194347696224, phi_roll: 0.046135367998521706, phi_yaw: -0.08930267339606703, phi_add: 0.1095495113032928, dphi_roll: 0.15511807332783087, dphi_yaw: 0.02830825505867389, dphi_add: -0.13761502894038444, bias: 0.2255093652818147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9421315593402556, inter_leg: 1.0098408092751547, stance_knee: 1.0597250550565995, swing_knee: 0.8723155488874388, stance_ankle: 1.0337717946614176, swing_ankle: 1.0012278729039261, hip_adduction: 0.9720061629278895}
    pd_gains:
      upper_body: {kp: 36.911437883881064, kd: 1.110527120899767}
      inter_leg: {kp: 28.0572139565403, kd: 0.18967726320842107}
      stance_knee: {kp: 39.643306976352605, kd: 1.2825424867744744}
      swing_knee: {kp: 2.7327370220561313, kd: 0.07221418987003562}
      stance_ankle: {kp: 34.44968392331857, kd: 0.3768373911424523}
      swing_ankle: {kp: 6.796174929338958, kd: 0.457196554598349}
      hip_adduction: {kp: 15.523328385180308, kd: 1.0151897463571302}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04862999788639681, phi_a_st: -0.19811035945297145, dphi_b: -0.02643833847401752, dphi_k_st: 0.06433727524103992, dphi_k_sw: -0.02306317836197597, dphi_a_st: 0.019020010502473622, bias: -0.46338242908576727}
      inter_leg: {phi_t_st: -0.02860177493995297, phi_il: 0.012889910399659626, phi_k_st: 0.05855916232313106, phi_k_sw: -0.18005437107455416, phi_a_st: 0.054574368916699825, dphi_il: -0.21646281306377238, bias: 0.5440296322769429}
      stance_knee: {phi_k_st: -0.006631636296550223, dphi_k_st: 0.08680493285458908, bias: 0.07004955062368078}
      swing_knee: {phi_k_sw: 0.07705778705367054, dphi_k_sw: 0.02884470459359277, bias: -0.13008777689769235}
      stance_ankle: {phi_b: -0.06274643888567995, phi_k_st: 0.007190800787722088, phi_a_st: 0.024365570677765465, phi_a_sw: 0.12092746378469986, dphi_t_st: -0.0812644244908324, dphi_il: -0.012932710301604856, dphi_k_st: 0.02179955758672484, dphi_a_st: -0.0015966206085104384, dphi_a_sw: 0.0037794930940224097, bias: -0.6010815971014501}
      swing_ankle: {phi_a_sw: -0.01621098873101259, dphi_a_sw: -0.06781362160914481, bias: 0.08169868454803406}
      hip_adduction: {phi_a_st: 0.22162457269071778, dphi_a_st: 0.060044961667020634, phi_roll: 0.0014338558686851854, phi_yaw: -0.12152943144568398, phi_add: 0.07816860631229783, dphi_roll: 0.16120689307248293, dphi_yaw: 0.04745654705754269, dphi_add: -0.08765671954976058, bias: 0.2591988511955604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9402201004672894, inter_leg: 0.9785147930949395, stance_knee: 1.0551863096405039, swing_knee: 0.8466175265077636, stance_ankle: 1.0545505656022942, swing_ankle: 0.9826972671845218, hip_adduction: 0.9730830397790938}
    pd_gains:
      upper_body: {kp: 36.86810484530633, kd: 1.1264802295385359}
      inter_leg: {kp: 28.059506554936387, kd: 0.20798898054851803}
      stance_knee: {kp: 39.59313625033042, kd: 1.3192569353541184}
      swing_knee: {kp: 2.7774391533145515, kd: 0.09843025308751559}
      stance_ankle: {kp: 34.44454051126915, kd: 0.3651356908393207}
      swing_ankle: {kp: 6.822774096199284, kd: 0.4427421575487546}
      hip_adduction: {kp: 15.549572967093587, kd: 1.0414973111092882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048760244471006825, phi_a_st: -0.2143942195458324, dphi_b: -0.029487251149060117, dphi_k_st: 0.06182086237024605, dphi_k_sw: -0.03591228597591735, dphi_a_st: -0.0029012106688321047, bias: -0.4700911001744706}
      inter_leg: {phi_t_st: -0.04757339936553819, phi_il: -0.015538273836125112, phi_k_st: 0.0666110248315988, phi_k_sw: -0.1994490405634542, phi_a_st: 0.05424595783589361, dphi_il: -0.19067496209996038, bias: 0.5379178146722357}
      stance_knee: {phi_k_st: -0.001778321174450757, dphi_k_st: 0.09891745908203513, bias: 0.0858715640770653}
      swing_knee: {phi_k_sw: 0.07872748771623304, dphi_k_sw: -0.0005786537443298475, bias: -0.13313855489975696}
      stance_ankle: {phi_b: -0.057366537178209186, phi_k_st: 0.0030326820957322295, phi_a_st: 0.04097690073487793, phi_a_sw: 0.11924632562909235, dphi_t_st: -0.053989481944324756, dphi_il: -0.03161425721068038, dphi_k_st: 0.026414914850938775, dphi_a_st: -0.02651640307608107, dphi_a_sw: 0.00782468305348454, bias: -0.5705161028478769}
      swing_ankle: {phi_a_sw: 0.03941817116904522, dphi_a_sw: -0.0743106886991219, bias: 0.0848725072453247}
      hip_adduction: {phi_a_st: 0.15303030021819847, dphi_a_st: 0.03584800675433776, phi_roll: -0.0063064267046548375, phi_yaw: -0.11499270256554874, phi_add: 0.1152174613471313, dphi_roll: 0.12990452209106657, dphi_yaw: 0.024056003532037358, dphi_add: -0.12279628245040662, bias: 0.23371376341947275}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241610187478388, inter_leg: 0.9730890806793768, stance_knee: 1.0576195384461275, swing_knee: 0.8471611597086204, stance_ankle: 1.0397014778205835, swing_ankle: 0.9816026232506956, hip_adduction: 0.9614473235043921}
    pd_gains:
      upper_body: {kp: 36.85595358668487, kd: 1.140352465761964}
      inter_leg: {kp: 28.05935476566933, kd: 0.2114762874144381}
      stance_knee: {kp: 39.65270289496434, kd: 1.279415675355717}
      swing_knee: {kp: 2.729222441796484, kd: 0.07615637193985413}
      stance_ankle: {kp: 34.45449619121712, kd: 0.3690562683344942}
      swing_ankle: {kp: 6.808726606312907, kd: 0.4553365527587104}
      hip_adduction: {kp: 15.536053424371286, kd: 1.0477814231933078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0526571201161664, phi_a_st: -0.1957070599588707, dphi_b: -0.019508037388584976, dphi_k_st: 0.0588027072457884, dphi_k_sw: -0.02959791065058708, dphi_a_st: -0.0022430500943798485, bias: -0.47541872933526835}
      inter_leg: {phi_t_st: -0.04119536288788117, phi_il: -0.0075407169341017745, phi_k_st: 0.05037866917738808, phi_k_sw: -0.2013010597764719, phi_a_st: 0.048903348633750905, dphi_il: -0.1966330427460982, bias: 0.5271793817709276}
      stance_knee: {phi_k_st: -0.013337489142963534, dphi_k_st: 0.07047517404262768, bias: 0.07503724745070682}
      swing_knee: {phi_k_sw: 0.0816258988524318, dphi_k_sw: 0.03010569996366997, bias: -0.15773574856024433}
      stance_ankle: {phi_b: -0.029011108904333366, phi_k_st: 0.003974171968087015, phi_a_st: 0.06466243848388367, phi_a_sw: 0.093064568024057, dphi_t_st: -0.06384415918999556, dphi_il: -0.018442619985700962, dphi_k_st: 0.03786727103983119, dphi_a_st: -0.005122789611901046, dphi_a_sw: -0.010630172224503014, bias: -0.558873230057107}
      swing_ankle: {phi_a_sw: 0.04917238195318276, dphi_a_sw: -0.10494193174483585, bias: 0.10006767717727262}
      hip_adduction: {phi_a_st: 0.18695154236620912, dphi_a_st: 0.03250054955895818, phi_roll: -0.012668244125379135, phi_yaw: -0.09816786413543051, phi_add: 0.10581064930060365, dphi_roll: 0.1267068456729506, dphi_yaw: 0.013081384396981095, dphi_add: -0.1215492892690768, bias: 0.23819168781094266}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346751390615324, inter_leg: 1.0078515958613565, stance_knee: 1.0294558923885664, swing_knee: 0.8609385908639889, stance_ankle: 1.0374000335629534, swing_ankle: 0.9667064960730576, hip_adduction: 0.9793961126700109}
    pd_gains:
      upper_body: {kp: 36.85751734189602, kd: 1.1352229006585437}
      inter_leg: {kp: 28.059729706060796, kd: 0.20379662118498154}
      stance_knee: {kp: 39.654055883267475, kd: 1.285698461488901}
      swing_knee: {kp: 2.7364441867649107, kd: 0.08702906536720773}
      stance_ankle: {kp: 34.46685585947417, kd: 0.368208458171769}
      swing_ankle: {kp: 6.765804995197297, kd: 0.4505680610312414}
      hip_adduction: {kp: 15.52220541411042, kd: 1.0275600109900227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03615880623887388, phi_a_st: -0.20714626689651247, dphi_b: -0.02216203260044256, dphi_k_st: 0.06375985694268385, dphi_k_sw: -0.03416028220469016, dphi_a_st: 0.03831685421872323, bias: -0.45635623722686225}
      inter_leg: {phi_t_st: -0.026191961049858915, phi_il: -0.0029947904612242873, phi_k_st: 0.0575227574257471, phi_k_sw: -0.18897142282841628, phi_a_st: 0.08656670861770274, dphi_il: -0.1828119741582445, bias: 0.5268792491175922}
      stance_knee: {phi_k_st: -0.015589838732248213, dphi_k_st: 0.10271091175450452, bias: 0.07196430837096164}
      swing_knee: {phi_k_sw: 0.0784055833156079, dphi_k_sw: 0.002350420179039741, bias: -0.12448797010771184}
      stance_ankle: {phi_b: -0.041871016512952365, phi_k_st: 0.020010144110650767, phi_a_st: 0.0492980940646196, phi_a_sw: 0.12223440872830205, dphi_t_st: -0.05111066034471652, dphi_il: -0.01470514323061659, dphi_k_st: 0.0070353904226811235, dphi_a_st: -0.032657234555757586, dphi_a_sw: 0.0030045792578777793, bias: -0.5443267125001977}
      swing_ankle: {phi_a_sw: -0.06699238267269712, dphi_a_sw: -0.10277385127341988, bias: 0.07513404712146966}
      hip_adduction: {phi_a_st: 0.15322569555489632, dphi_a_st: 0.002981973687890575, phi_roll: 0.04826362337301002, phi_yaw: -0.10060236919629054, phi_add: 0.0993953936778473, dphi_roll: 0.12700726626333686, dphi_yaw: 0.04703216178076011, dphi_add: -0.13031258140557297, bias: 0.2519090514534968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346751390615324, inter_leg: 0.9612126500192336, stance_knee: 1.0368859186934951, swing_knee: 0.8166950452788061, stance_ankle: 1.0421638259644066, swing_ankle: 0.9833968004117494, hip_adduction: 0.9793961126700109}
    pd_gains:
      upper_body: {kp: 36.88835005736297, kd: 1.1415642002251984}
      inter_leg: {kp: 28.041604296068172, kd: 0.20379662118498154}
      stance_knee: {kp: 39.654055883267475, kd: 1.2759536890941656}
      swing_knee: {kp: 2.7364441867649107, kd: 0.07555182876911423}
      stance_ankle: {kp: 34.46685585947417, kd: 0.3662276288726701}
      swing_ankle: {kp: 6.824989359879956, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.514037396967984, kd: 1.0593579322480944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03615880623887388, phi_a_st: -0.20714626689651247, dphi_b: -0.02216203260044256, dphi_k_st: 0.07011311516188234, dphi_k_sw: -0.03416028220469016, dphi_a_st: 0.03831685421872323, bias: -0.45635623722686225}
      inter_leg: {phi_t_st: -0.026191961049858915, phi_il: -0.00689502186735272, phi_k_st: 0.0575227574257471, phi_k_sw: -0.18897142282841628, phi_a_st: 0.08656670861770274, dphi_il: -0.1828119741582445, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.015589838732248213, dphi_k_st: 0.09773098463128445, bias: 0.09001655979978439}
      swing_knee: {phi_k_sw: 0.0784055833156079, dphi_k_sw: 0.002350420179039741, bias: -0.12712541457825915}
      stance_ankle: {phi_b: -0.041871016512952365, phi_k_st: 0.020843595389521092, phi_a_st: 0.0492980940646196, phi_a_sw: 0.12000521585213293, dphi_t_st: -0.07946727936131713, dphi_il: 0.0019612326264617256, dphi_k_st: 0.0070353904226811235, dphi_a_st: 0.011643829314562839, dphi_a_sw: 0.0030045792578777793, bias: -0.5782831181494088}
      swing_ankle: {phi_a_sw: -0.07647614278383084, dphi_a_sw: -0.08097752911396137, bias: 0.06799846462405429}
      hip_adduction: {phi_a_st: 0.15322569555489632, dphi_a_st: 0.002981973687890575, phi_roll: 0.04826362337301002, phi_yaw: -0.10060236919629054, phi_add: 0.11032037690772326, dphi_roll: 0.15002597545969815, dphi_yaw: 0.04703216178076011, dphi_add: -0.13031258140557297, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358764791970006, inter_leg: 1.0187717567090515, stance_knee: 1.0394758886247786, swing_knee: 0.8462629143470379, stance_ankle: 1.0424064070455077, swing_ankle: 0.9590591226938098, hip_adduction: 0.9584094717792048}
    pd_gains:
      upper_body: {kp: 36.90812120650772, kd: 1.1007409833696937}
      inter_leg: {kp: 28.056767435316143, kd: 0.19984985521847148}
      stance_knee: {kp: 39.65664953120944, kd: 1.291869944409463}
      swing_knee: {kp: 2.7287092693370987, kd: 0.07953861842200516}
      stance_ankle: {kp: 34.45669749606036, kd: 0.36784646931535636}
      swing_ankle: {kp: 6.7914234726466, kd: 0.46106585188829224}
      hip_adduction: {kp: 15.487762447449523, kd: 1.0430424345001335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04893505298846938, phi_a_st: -0.21795993363474214, dphi_b: -0.029010621395595893, dphi_k_st: 0.035703515999483064, dphi_k_sw: -0.028238936544374985, dphi_a_st: 0.0136247069438223, bias: -0.4807516693888748}
      inter_leg: {phi_t_st: -0.02835243356679633, phi_il: 0.037508271548785006, phi_k_st: 0.06895874435540417, phi_k_sw: -0.2047317820913406, phi_a_st: 0.05830057146895923, dphi_il: -0.20508153757168215, bias: 0.5310074127120706}
      stance_knee: {phi_k_st: -0.012253488462794167, dphi_k_st: 0.07089275578818086, bias: 0.09085245421312382}
      swing_knee: {phi_k_sw: 0.08100175293060284, dphi_k_sw: 0.04037480233757251, bias: -0.12026371091604116}
      stance_ankle: {phi_b: -0.03190914027710849, phi_k_st: 0.022346181476279113, phi_a_st: 0.05505473863046103, phi_a_sw: 0.12507164308195717, dphi_t_st: -0.06575728733742395, dphi_il: -0.012678139585098037, dphi_k_st: 0.032623473839699706, dphi_a_st: 0.005719758608130307, dphi_a_sw: 0.011511476931873982, bias: -0.5324953495661334}
      swing_ankle: {phi_a_sw: -0.006536140313461655, dphi_a_sw: -0.08423528163701713, bias: 0.06515763083051035}
      hip_adduction: {phi_a_st: 0.1953815234200561, dphi_a_st: 0.02612313328900471, phi_roll: -0.010844738715242812, phi_yaw: -0.09928854949496145, phi_add: 0.10325996677402906, dphi_roll: 0.15756595393454043, dphi_yaw: 0.01498012376370965, dphi_add: -0.1278443147913695, bias: 0.2317443956487875}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270412244715419, inter_leg: 0.9693250768366041, stance_knee: 1.0472849594556857, swing_knee: 0.845657919685141, stance_ankle: 1.0543028218921942, swing_ankle: 0.9565734638862349, hip_adduction: 0.9655075507377899}
    pd_gains:
      upper_body: {kp: 36.8713138215908, kd: 1.1429231375491762}
      inter_leg: {kp: 28.043712528307896, kd: 0.20112493639623433}
      stance_knee: {kp: 39.65068893940489, kd: 1.3160550969673317}
      swing_knee: {kp: 2.737959330853671, kd: 0.07914554628699816}
      stance_ankle: {kp: 34.4721224133342, kd: 0.4010419974426064}
      swing_ankle: {kp: 6.7936530285270225, kd: 0.4547385551977643}
      hip_adduction: {kp: 15.536272087284342, kd: 1.0367796067216828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.028528105275063536, phi_a_st: -0.20155259378048287, dphi_b: -0.039779036075096134, dphi_k_st: 0.055155496837237715, dphi_k_sw: -0.032654632533907685, dphi_a_st: 0.004396579294296445, bias: -0.4683972383799366}
      inter_leg: {phi_t_st: -0.02493838273543746, phi_il: -0.011781541239434713, phi_k_st: 0.048666256110077896, phi_k_sw: -0.20744166939502132, phi_a_st: 0.07732405152863459, dphi_il: -0.20742157620683646, bias: 0.5407481310021803}
      stance_knee: {phi_k_st: -0.018003978532612736, dphi_k_st: 0.08417511518494286, bias: 0.09055296521484985}
      swing_knee: {phi_k_sw: 0.07573657264449296, dphi_k_sw: 0.005903481302614655, bias: -0.12344532612746671}
      stance_ankle: {phi_b: -0.05847679346490371, phi_k_st: 0.015157432203149775, phi_a_st: 0.03347094855623435, phi_a_sw: 0.09230006101235151, dphi_t_st: -0.059304459681781475, dphi_il: -0.028746824129822802, dphi_k_st: 0.023272036554672942, dphi_a_st: -0.03623764985443931, dphi_a_sw: 0.013061681682627224, bias: -0.5743414117408813}
      swing_ankle: {phi_a_sw: -0.02827007927242705, dphi_a_sw: -0.07904316853478013, bias: 0.07796647264415289}
      hip_adduction: {phi_a_st: 0.1514040458389307, dphi_a_st: 0.0065458039254786965, phi_roll: -0.012475082487478069, phi_yaw: -0.10037055700699292, phi_add: 0.08995753923385048, dphi_roll: 0.149457769087377, dphi_yaw: 0.03302638083950979, dphi_add: -0.12660020790494464, bias: 0.22339317104907158}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9259899103942719, inter_leg: 0.9733972055684618, stance_knee: 1.0525434926584356, swing_knee: 0.8505241365718474, stance_ankle: 1.0256726307785613, swing_ankle: 0.9761878973438295, hip_adduction: 1.0217679051981237}
    pd_gains:
      upper_body: {kp: 36.84971817733746, kd: 1.135596222645065}
      inter_leg: {kp: 28.05219105919924, kd: 0.20518397238168715}
      stance_knee: {kp: 39.6635213436793, kd: 1.2813221360727702}
      swing_knee: {kp: 2.766450875521418, kd: 0.08849521684567774}
      stance_ankle: {kp: 34.44352337077804, kd: 0.3759663969931299}
      swing_ankle: {kp: 6.800168636249898, kd: 0.4492549164138877}
      hip_adduction: {kp: 15.546399758594845, kd: 1.0344870945288929}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05217139921722147, phi_a_st: -0.1896874213620525, dphi_b: -0.016928399003588453, dphi_k_st: 0.09850177366058151, dphi_k_sw: -0.03424297748582874, dphi_a_st: 0.0204822824661292, bias: -0.4675265470726266}
      inter_leg: {phi_t_st: -0.03703641930860826, phi_il: 0.03143144451672739, phi_k_st: 0.05485628284938877, phi_k_sw: -0.19253290740835158, phi_a_st: 0.03794600184786739, dphi_il: -0.1861787759217482, bias: 0.5222369996565868}
      stance_knee: {phi_k_st: 0.0015178537789733244, dphi_k_st: 0.06564338170782816, bias: 0.07741953793947741}
      swing_knee: {phi_k_sw: 0.08471692139368533, dphi_k_sw: 0.04066086480412652, bias: -0.16196821077354867}
      stance_ankle: {phi_b: -0.060974767666741876, phi_k_st: 0.010886512456882241, phi_a_st: 0.05093533709839463, phi_a_sw: 0.118266531858714, dphi_t_st: -0.05809687328198672, dphi_il: -0.01211591557092712, dphi_k_st: 0.0368612201273174, dphi_a_st: -0.0024803256487853694, dphi_a_sw: -0.0029060723481732975, bias: -0.5615566548772355}
      swing_ankle: {phi_a_sw: 0.04607616117287711, dphi_a_sw: -0.10518177960658832, bias: 0.07521603578208533}
      hip_adduction: {phi_a_st: 0.17078167928094562, dphi_a_st: 0.03155371299395417, phi_roll: 0.04775472649684604, phi_yaw: -0.09260945452284489, phi_add: 0.11269341111267286, dphi_roll: 0.1590587536572252, dphi_yaw: 0.037292869367307684, dphi_add: -0.13143778699478223, bias: 0.23575459693306214}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9608636605654237, inter_leg: 1.014134005712486, stance_knee: 1.0244832145469354, swing_knee: 0.8552114036522354, stance_ankle: 1.0243469125187674, swing_ankle: 1.0076543647759642, hip_adduction: 0.9683761442186163}
    pd_gains:
      upper_body: {kp: 36.88734074720957, kd: 1.1044249343237504}
      inter_leg: {kp: 28.060445690025844, kd: 0.20316933230408799}
      stance_knee: {kp: 39.65771170329408, kd: 1.2900590289101577}
      swing_knee: {kp: 2.7823339547392694, kd: 0.08010578694568939}
      stance_ankle: {kp: 34.47783911559593, kd: 0.3994307589070945}
      swing_ankle: {kp: 6.793585855693128, kd: 0.44978114338883574}
      hip_adduction: {kp: 15.5261832636767, kd: 1.0353029538550695}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053545211141343606, phi_a_st: -0.2140025532322377, dphi_b: -0.0354923707597966, dphi_k_st: 0.06694625507583775, dphi_k_sw: -0.034926909590950676, dphi_a_st: 0.016782268218548023, bias: -0.44684201914148985}
      inter_leg: {phi_t_st: -0.0282501188336474, phi_il: -0.004575757225297405, phi_k_st: 0.053007329612936596, phi_k_sw: -0.21382865688579955, phi_a_st: 0.07918170370223453, dphi_il: -0.19773763998584573, bias: 0.5451014529093262}
      stance_knee: {phi_k_st: -0.01589623006422323, dphi_k_st: 0.07622544161286868, bias: 0.07215530477554616}
      swing_knee: {phi_k_sw: 0.08845782421380025, dphi_k_sw: 0.026279764315905188, bias: -0.12242561927756562}
      stance_ankle: {phi_b: -0.05892946326142524, phi_k_st: 0.021503095860237458, phi_a_st: 0.03707327501981613, phi_a_sw: 0.09612327776992283, dphi_t_st: -0.08318761515964572, dphi_il: -0.029820837795466643, dphi_k_st: 0.02605504588231991, dphi_a_st: 0.016946937286247122, dphi_a_sw: 0.00037566181143502606, bias: -0.5957843364131014}
      swing_ankle: {phi_a_sw: 0.02119135880713107, dphi_a_sw: -0.09484246265087391, bias: 0.07686567134410628}
      hip_adduction: {phi_a_st: 0.20806314453534283, dphi_a_st: 0.03572305124170187, phi_roll: -0.006485814064745428, phi_yaw: -0.10410299528427322, phi_add: 0.090053169328383, dphi_roll: 0.15815115146417805, dphi_yaw: 0.025195797454572302, dphi_add: -0.09526151943384246, bias: 0.2515766339684263}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438869845894312, inter_leg: 0.9607083326364935, stance_knee: 1.0439996661552329, swing_knee: 0.8195752073833308, stance_ankle: 1.0374622282771897, swing_ankle: 0.9898986707972712, hip_adduction: 0.9957595108200904}
    pd_gains:
      upper_body: {kp: 36.888240810530036, kd: 1.1446322833962024}
      inter_leg: {kp: 28.04702681445642, kd: 0.20178695445902475}
      stance_knee: {kp: 39.61615455091334, kd: 1.2791464460257749}
      swing_knee: {kp: 2.7514514311202793, kd: 0.07833498199026702}
      stance_ankle: {kp: 34.459151084471266, kd: 0.3711585764327185}
      swing_ankle: {kp: 6.830831794805417, kd: 0.4490970874603506}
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
      upper_body: {phi_b: 0.04305384433204764, phi_a_st: -0.20153526725861168, dphi_b: -0.022513977186745755, dphi_k_st: 0.07004925216669955, dphi_k_sw: -0.019459586504868967, dphi_a_st: 0.0013341845891508787, bias: -0.4486774444317106}
      inter_leg: {phi_t_st: -0.032907733457866906, phi_il: -0.010023432899362857, phi_k_st: 0.07125796415104986, phi_k_sw: -0.18606502004584186, phi_a_st: 0.056109920578367195, dphi_il: -0.1787153275541427, bias: 0.5315254488036926}
      stance_knee: {phi_k_st: 0.0005055143259222426, dphi_k_st: 0.09660670476139012, bias: 0.08753625160182917}
      swing_knee: {phi_k_sw: 0.04614545911071383, dphi_k_sw: 0.02140082619513423, bias: -0.12390970726677446}
      stance_ankle: {phi_b: -0.0523023807521225, phi_k_st: 0.016836689406750066, phi_a_st: 0.03375325242483514, phi_a_sw: 0.12113521036306532, dphi_t_st: -0.08044641353214539, dphi_il: -0.002149495003686346, dphi_k_st: 0.03311834363100405, dphi_a_st: 0.01979081365919773, dphi_a_sw: -0.006349514201030106, bias: -0.5819647731325233}
      swing_ankle: {phi_a_sw: -0.08099588146676003, dphi_a_sw: -0.07736783828302828, bias: 0.06949617568296534}
      hip_adduction: {phi_a_st: 0.2092112064339552, dphi_a_st: 0.05051193979516386, phi_roll: -0.005710689189770908, phi_yaw: -0.10231689108278505, phi_add: 0.10564672357393629, dphi_roll: 0.14534911079378865, dphi_yaw: 0.06966745010231847, dphi_add: -0.12636132578188525, bias: 0.22750341785570918}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286089710415139, inter_leg: 0.96902586411921, stance_knee: 1.0538992497793103, swing_knee: 0.846294801165641, stance_ankle: 1.0465840152017207, swing_ankle: 0.983373384164665, hip_adduction: 1.0022077662979156}
    pd_gains:
      upper_body: {kp: 36.86797262397591, kd: 1.1332779197439466}
      inter_leg: {kp: 28.061245030949294, kd: 0.21013246606156843}
      stance_knee: {kp: 39.64569849653721, kd: 1.311050858037345}
      swing_knee: {kp: 2.7305620092418033, kd: 0.07456292286642426}
      stance_ankle: {kp: 34.468136591608136, kd: 0.38108441787580954}
      swing_ankle: {kp: 6.806974011336786, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.542994537571444, kd: 1.0426012569204623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03748005449819446, phi_a_st: -0.2145782208727075, dphi_b: -0.03167827269352386, dphi_k_st: 0.05922669722621542, dphi_k_sw: -0.016742349609379065, dphi_a_st: 0.0012559510764575627, bias: -0.4691066228801415}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: -0.001248186890544266, phi_k_st: 0.07311919446192283, phi_k_sw: -0.203837212997365, phi_a_st: 0.05091527972266914, dphi_il: -0.18440118041271966, bias: 0.5330413424468848}
      stance_knee: {phi_k_st: -0.0026085149795084506, dphi_k_st: 0.09607554191232946, bias: 0.07456889624090217}
      swing_knee: {phi_k_sw: 0.05827248770044688, dphi_k_sw: 0.0030184103019524535, bias: -0.14835232648747795}
      stance_ankle: {phi_b: -0.049005675271087804, phi_k_st: 0.014241001329580253, phi_a_st: 0.03740377811164918, phi_a_sw: 0.1220506874195821, dphi_t_st: -0.05412403346397512, dphi_il: -0.007067176344918531, dphi_k_st: 0.02571972969697268, dphi_a_st: -0.00787278789957515, dphi_a_sw: -0.004109443993531922, bias: -0.5807322926546274}
      swing_ankle: {phi_a_sw: 0.03771392723850382, dphi_a_sw: -0.08719733811994479, bias: 0.08599529850342817}
      hip_adduction: {phi_a_st: 0.16236790140183105, dphi_a_st: 0.051139125201808015, phi_roll: 0.00882992217884799, phi_yaw: -0.0919747184686405, phi_add: 0.1149471863792246, dphi_roll: 0.15455260163562676, dphi_yaw: 0.025961518578112137, dphi_add: -0.1214640799508969, bias: 0.23907123332870328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8979362191731611, inter_leg: 0.9629063426255443, stance_knee: 1.023395660323529, swing_knee: 0.8609385908639889, stance_ankle: 1.0374000335629534, swing_ankle: 0.9667064960730576, hip_adduction: 0.9793961126700109}
    pd_gains:
      upper_body: {kp: 36.85751734189602, kd: 1.1352229006585437}
      inter_leg: {kp: 28.056217403151646, kd: 0.20379662118498154}
      stance_knee: {kp: 39.59632344466253, kd: 1.3196114204056935}
      swing_knee: {kp: 2.7412823072858883, kd: 0.09900543832549594}
      stance_ankle: {kp: 34.451768004071624, kd: 0.368208458171769}
      swing_ankle: {kp: 6.825154594116507, kd: 0.4505680610312414}
      hip_adduction: {kp: 15.52220541411042, kd: 1.0488724375095757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03615880623887388, phi_a_st: -0.20714626689651247, dphi_b: -0.021649278219326603, dphi_k_st: 0.05808896351206915, dphi_k_sw: -0.03416028220469016, dphi_a_st: 0.006083486642952657, bias: -0.46058658097162747}
      inter_leg: {phi_t_st: -0.026191961049858915, phi_il: -0.0029947904612242873, phi_k_st: 0.0575227574257471, phi_k_sw: -0.18897142282841628, phi_a_st: 0.0764998750187631, dphi_il: -0.1828119741582445, bias: 0.525661365153144}
      stance_knee: {phi_k_st: -0.015589838732248213, dphi_k_st: 0.11993897446458213, bias: 0.07196430837096164}
      swing_knee: {phi_k_sw: 0.0784055833156079, dphi_k_sw: 0.002350420179039741, bias: -0.13053108798248259}
      stance_ankle: {phi_b: -0.05184289975717442, phi_k_st: 0.020010144110650767, phi_a_st: 0.0492980940646196, phi_a_sw: 0.12881819832366256, dphi_t_st: -0.06175499234092165, dphi_il: -0.02136487382723275, dphi_k_st: 0.027881464387817023, dphi_a_st: -0.032657234555757586, dphi_a_sw: 0.005203452506359008, bias: -0.5852599954363844}
      swing_ankle: {phi_a_sw: -0.06699238267269712, dphi_a_sw: -0.08298747233458578, bias: 0.061882028978162654}
      hip_adduction: {phi_a_st: 0.15322569555489632, dphi_a_st: 0.03449191355168414, phi_roll: -0.016588229646344, phi_yaw: -0.11599095901947129, phi_add: 0.0993953936778473, dphi_roll: 0.12935678543445459, dphi_yaw: 0.04703216178076011, dphi_add: -0.13031258140557297, bias: 0.2519090514534968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937759387254876, inter_leg: 0.9600694505345595, stance_knee: 1.0304112872741424, swing_knee: 0.8631340596552756, stance_ankle: 1.0043130525734454, swing_ankle: 0.9725947860879247, hip_adduction: 0.9660365895010908}
    pd_gains:
      upper_body: {kp: 36.86027711023835, kd: 1.100224447086951}
      inter_leg: {kp: 28.039242679866028, kd: 0.19974358367247003}
      stance_knee: {kp: 39.6549486390451, kd: 1.2842018217880036}
      swing_knee: {kp: 2.738845064843165, kd: 0.07523972814246412}
      stance_ankle: {kp: 34.44828533923108, kd: 0.3587102557553331}
      swing_ankle: {kp: 6.784290843785427, kd: 0.45130019076691796}
      hip_adduction: {kp: 15.53162583249053, kd: 1.0290074192591747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0404687086276633, phi_a_st: -0.20516750735269398, dphi_b: -0.025242507039355745, dphi_k_st: 0.08114754851766745, dphi_k_sw: -0.04076648514759644, dphi_a_st: 0.0415243194719545, bias: -0.47318621658862103}
      inter_leg: {phi_t_st: -0.02599441321888235, phi_il: -0.01717956214026837, phi_k_st: 0.06399305496026317, phi_k_sw: -0.19901839133422145, phi_a_st: 0.08198116836830938, dphi_il: -0.17933393816707416, bias: 0.5526886764112362}
      stance_knee: {phi_k_st: -0.026124756080542787, dphi_k_st: 0.11473229130922304, bias: 0.06907603376931078}
      swing_knee: {phi_k_sw: 0.06521165905337876, dphi_k_sw: 0.016726577049012724, bias: -0.12819762116247865}
      stance_ankle: {phi_b: -0.050425751496073694, phi_k_st: 0.02476015421717761, phi_a_st: 0.06377402236716506, phi_a_sw: 0.09937248214036376, dphi_t_st: -0.07647248124879266, dphi_il: -0.02445190097646322, dphi_k_st: 0.026092471589889234, dphi_a_st: -0.0069856309348953986, dphi_a_sw: -0.005931281992929005, bias: -0.5635387173177732}
      swing_ankle: {phi_a_sw: 0.04708159897487267, dphi_a_sw: -0.08670550892016012, bias: 0.060751335517265456}
      hip_adduction: {phi_a_st: 0.20926909563849386, dphi_a_st: 0.02078486210814796, phi_roll: 0.005230413059012291, phi_yaw: -0.08353387384728386, phi_add: 0.10371057865195846, dphi_roll: 0.1597074570117496, dphi_yaw: 0.044656853352683795, dphi_add: -0.1348172515327962, bias: 0.2169798450894709}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9345665979038481, inter_leg: 0.9687910465148213, stance_knee: 1.009571407378374, swing_knee: 0.8391580129785676, stance_ankle: 1.0413381998138607, swing_ankle: 1.0074935588472822, hip_adduction: 0.9713216497182086}
    pd_gains:
      upper_body: {kp: 36.892546458160886, kd: 1.0893879516931584}
      inter_leg: {kp: 28.04565621520013, kd: 0.20172531207271088}
      stance_knee: {kp: 39.663611018273755, kd: 1.271478788264741}
      swing_knee: {kp: 2.738811549510545, kd: 0.08626307318092272}
      stance_ankle: {kp: 34.47743724314967, kd: 0.364947664319548}
      swing_ankle: {kp: 6.809508625826253, kd: 0.4243263819783964}
      hip_adduction: {kp: 15.520213639330985, kd: 1.0649842483829592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03635219570796679, phi_a_st: -0.2186026894803305, dphi_b: -0.041449472416583144, dphi_k_st: 0.05018878148907707, dphi_k_sw: -0.047354492806867474, dphi_a_st: 0.013237799467804963, bias: -0.4669176636103212}
      inter_leg: {phi_t_st: -0.024387461432413396, phi_il: -0.0184401067227402, phi_k_st: 0.0727789735203357, phi_k_sw: -0.21591895805618083, phi_a_st: 0.06946979823944288, dphi_il: -0.19165385127091533, bias: 0.5355017933110997}
      stance_knee: {phi_k_st: -0.017447598950796495, dphi_k_st: 0.08860959525702389, bias: 0.06521775811621926}
      swing_knee: {phi_k_sw: 0.07396198785657257, dphi_k_sw: 0.05937709312949857, bias: -0.1365442781072016}
      stance_ankle: {phi_b: -0.062356279186087764, phi_k_st: -0.020550864907473702, phi_a_st: 0.03716816574530348, phi_a_sw: 0.1079151437972601, dphi_t_st: -0.03738538840535853, dphi_il: -0.00261627227145907, dphi_k_st: 0.029371495472334627, dphi_a_st: -0.013369411792509327, dphi_a_sw: -0.00676501638898795, bias: -0.5635954074334263}
      swing_ankle: {phi_a_sw: -0.07474471130090128, dphi_a_sw: -0.08198499399621571, bias: 0.06942896043797842}
      hip_adduction: {phi_a_st: 0.2108227085289405, dphi_a_st: 0.04797699319809961, phi_roll: 0.022623015067587404, phi_yaw: -0.09692924943910106, phi_add: 0.11644005411574115, dphi_roll: 0.15258035530297598, dphi_yaw: 0.024155326586019654, dphi_add: -0.13134594963351043, bias: 0.24006124522443853}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8951573888795011, inter_leg: 0.9698098157356572, stance_knee: 1.0785335094927404, swing_knee: 0.852852980337018, stance_ankle: 1.0556473387076573, swing_ankle: 0.9650385830101906, hip_adduction: 1.0198989125462126}
    pd_gains:
      upper_body: {kp: 36.9318986710627, kd: 1.1317347930484771}
      inter_leg: {kp: 28.065573175938574, kd: 0.1904094344570252}
      stance_knee: {kp: 39.64224484970061, kd: 1.2648819451683335}
      swing_knee: {kp: 2.7378389135233814, kd: 0.0884140948480193}
      stance_ankle: {kp: 34.45248239114337, kd: 0.37799542218360094}
      swing_ankle: {kp: 6.789256703399052, kd: 0.4489884469500518}
      hip_adduction: {kp: 15.511802597358779, kd: 1.0543566478850601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052673470840018624, phi_a_st: -0.1823548879821431, dphi_b: -0.029006485177589646, dphi_k_st: 0.05308135981085875, dphi_k_sw: -0.04556718079949109, dphi_a_st: 0.013105878960412813, bias: -0.46849503228120654}
      inter_leg: {phi_t_st: -0.053712477236442895, phi_il: 0.013247770937584004, phi_k_st: 0.05510918929978577, phi_k_sw: -0.20803795387070392, phi_a_st: 0.048937094096783144, dphi_il: -0.201988709104468, bias: 0.5325604551763266}
      stance_knee: {phi_k_st: -0.02881815174062592, dphi_k_st: 0.10050340246578524, bias: 0.084897137619304}
      swing_knee: {phi_k_sw: 0.07310195252325152, dphi_k_sw: 0.006761148158450909, bias: -0.12124388618914624}
      stance_ankle: {phi_b: -0.05496222923895979, phi_k_st: 0.02988246922605786, phi_a_st: 0.030980811956103776, phi_a_sw: 0.12905407269764654, dphi_t_st: -0.05086693576756252, dphi_il: -0.025112659626859792, dphi_k_st: 0.02173220989463808, dphi_a_st: -0.039166128885498544, dphi_a_sw: 0.005878807575791876, bias: -0.584570610928948}
      swing_ankle: {phi_a_sw: -0.04110357285943703, dphi_a_sw: -0.09292600592304115, bias: 0.07737630233582976}
      hip_adduction: {phi_a_st: 0.150829408725323, dphi_a_st: 0.024295672181369167, phi_roll: 0.03938831871263202, phi_yaw: -0.11112829806396932, phi_add: 0.1214630008381048, dphi_roll: 0.12896017361374154, dphi_yaw: 0.005831965091032878, dphi_add: -0.10136527272877299, bias: 0.23008900316183659}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9370074876837833, inter_leg: 0.9779372625735797, stance_knee: 1.0538992497793103, swing_knee: 0.863755984289828, stance_ankle: 1.0369164716239163, swing_ankle: 0.983373384164665, hip_adduction: 0.9766642103458101}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1010711528803954}
      inter_leg: {kp: 28.04723556946501, kd: 0.19052277092549416}
      stance_knee: {kp: 39.65817898694146, kd: 1.285284066121381}
      swing_knee: {kp: 2.743496790510195, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.47056496357631, kd: 0.36556133625206044}
      swing_ankle: {kp: 6.806974011336786, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.542994537571444, kd: 1.034506899502193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039486424938200294, phi_a_st: -0.21279866359698002, dphi_b: -0.04722560985952648, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.03551720946212003, dphi_a_st: 1.1091687511601868e-05, bias: -0.46961335837662044}
      inter_leg: {phi_t_st: -0.04626870027145791, phi_il: -0.015329065466882178, phi_k_st: 0.0721741818021805, phi_k_sw: -0.19326715324721505, phi_a_st: 0.06901849516596228, dphi_il: -0.21158017046297764, bias: 0.5466116170984788}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.11498604658526312, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.07970626478478282, dphi_k_sw: 0.019731791088841315, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.049005675271087804, phi_k_st: 0.014241001329580253, phi_a_st: 0.03952451865876059, phi_a_sw: 0.10758669820916686, dphi_t_st: -0.05412403346397512, dphi_il: -0.017283187590544993, dphi_k_st: -0.007968079954442079, dphi_a_st: 0.0011693857354294654, dphi_a_sw: 0.0062261342944021705, bias: -0.5612608542980614}
      swing_ankle: {phi_a_sw: -0.08086744543823612, dphi_a_sw: -0.1046211251375165, bias: 0.08599529850342817}
      hip_adduction: {phi_a_st: 0.16236790140183105, dphi_a_st: 0.039498204561192456, phi_roll: -0.025418475210659416, phi_yaw: -0.10163196628548303, phi_add: 0.10398570454435663, dphi_roll: 0.14997897616424943, dphi_yaw: 0.025961518578112137, dphi_add: -0.11719812783252992, bias: 0.23907123332870328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330586108056828, inter_leg: 0.9736316334906786, stance_knee: 0.9777438797294332, swing_knee: 0.853228731735326, stance_ankle: 1.037909279208156, swing_ankle: 0.9598937717017284, hip_adduction: 0.9679349762094803}
    pd_gains:
      upper_body: {kp: 36.89528869958144, kd: 1.1320428097020732}
      inter_leg: {kp: 28.089273013949917, kd: 0.21188929917497556}
      stance_knee: {kp: 39.65404677422334, kd: 1.2848972988731993}
      swing_knee: {kp: 2.735702683522083, kd: 0.066765852327205}
      stance_ankle: {kp: 34.47997666515128, kd: 0.36380688520086085}
      swing_ankle: {kp: 6.818842406377344, kd: 0.4568324604659891}
      hip_adduction: {kp: 15.535345641824701, kd: 1.0461461399741363}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046881036019048326, phi_a_st: -0.19971776215719467, dphi_b: -0.03200997175011515, dphi_k_st: 0.04348985337229069, dphi_k_sw: -0.03825442930786617, dphi_a_st: 0.01112779192825164, bias: -0.4668691270383147}
      inter_leg: {phi_t_st: -0.03821955969454531, phi_il: 0.035906889822650036, phi_k_st: 0.05807912131422323, phi_k_sw: -0.19376701893597917, phi_a_st: 0.039091767846477284, dphi_il: -0.1869546320184443, bias: 0.5205609857018952}
      stance_knee: {phi_k_st: -0.006271761227056116, dphi_k_st: 0.08752021297084116, bias: 0.09252904257091767}
      swing_knee: {phi_k_sw: 0.0721842501111815, dphi_k_sw: 0.03409946231260918, bias: -0.11695061673517604}
      stance_ankle: {phi_b: -0.01995772741788914, phi_k_st: 0.008868288134351388, phi_a_st: 0.06202646570302641, phi_a_sw: 0.09507137719021906, dphi_t_st: -0.06368309520194419, dphi_il: -0.01451592877262248, dphi_k_st: 0.05927178880168223, dphi_a_st: 0.005962356278451843, dphi_a_sw: 0.0002860566558362983, bias: -0.5381443688955817}
      swing_ankle: {phi_a_sw: -0.06899028063755333, dphi_a_sw: -0.05798132896149827, bias: 0.09165402914811158}
      hip_adduction: {phi_a_st: 0.1770589743658071, dphi_a_st: 0.03324758242658922, phi_roll: -0.014156722719262247, phi_yaw: -0.10716243935999138, phi_add: 0.08942614725678467, dphi_roll: 0.12222584135403049, dphi_yaw: 0.005930098936050034, dphi_add: -0.12030750263431879, bias: 0.24656226854389635}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432032288168645, inter_leg: 0.949555076195648, stance_knee: 1.0440311429283948, swing_knee: 0.8593365301645545, stance_ankle: 1.0492644689370179, swing_ankle: 0.9960269815712726, hip_adduction: 0.9661416793540423}
    pd_gains:
      upper_body: {kp: 36.86814300341961, kd: 1.1038941731458383}
      inter_leg: {kp: 28.05660074650814, kd: 0.19201174156951295}
      stance_knee: {kp: 39.65192200185941, kd: 1.2883256339561615}
      swing_knee: {kp: 2.7859223061290184, kd: 0.07750146978840966}
      stance_ankle: {kp: 34.47040675717371, kd: 0.40108948471145817}
      swing_ankle: {kp: 6.792687423196272, kd: 0.45346125096226764}
      hip_adduction: {kp: 15.541932215545627, kd: 1.0385836247813898}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04907001169092125, phi_a_st: -0.20835472069315783, dphi_b: -0.04166482586498741, dphi_k_st: 0.05553467166022436, dphi_k_sw: -0.03278088730829273, dphi_a_st: 0.018167539371123847, bias: -0.47828727581164066}
      inter_leg: {phi_t_st: -0.02896043359909361, phi_il: -0.000697413215351164, phi_k_st: 0.054903552929281375, phi_k_sw: -0.20477660693260524, phi_a_st: 0.07268387047140512, dphi_il: -0.21001678084210082, bias: 0.5339093758013731}
      stance_knee: {phi_k_st: -0.018491821104004377, dphi_k_st: 0.10953381628876155, bias: 0.06791931195419344}
      swing_knee: {phi_k_sw: 0.08272934080264673, dphi_k_sw: 0.019616090699563733, bias: -0.122046239789251}
      stance_ankle: {phi_b: -0.06116313727946339, phi_k_st: 0.026879339613299656, phi_a_st: 0.03217033217511818, phi_a_sw: 0.09751744699461808, dphi_t_st: -0.10043295954819831, dphi_il: -0.02931737513816792, dphi_k_st: 0.026235450034722024, dphi_a_st: -0.03182280983246527, dphi_a_sw: 0.0015438443296026101, bias: -0.5737926998584262}
      swing_ankle: {phi_a_sw: -0.034849215912847946, dphi_a_sw: -0.10275953662839996, bias: 0.07382707982125519}
      hip_adduction: {phi_a_st: 0.1981499822144106, dphi_a_st: 0.03164572532211063, phi_roll: -0.015169970654736228, phi_yaw: -0.10577863338867088, phi_add: 0.09400657963099346, dphi_roll: 0.1490065924799002, dphi_yaw: 0.041069116669125175, dphi_add: -0.1250059666511508, bias: 0.220573631435799}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306718305586678, inter_leg: 0.9730746955352223, stance_knee: 1.0007642748808696, swing_knee: 0.850603201347687, stance_ankle: 1.0235207005625873, swing_ankle: 0.9746169597570221, hip_adduction: 0.9894284455457102}
    pd_gains:
      upper_body: {kp: 36.86994837300264, kd: 1.1310108215386572}
      inter_leg: {kp: 28.069765953885078, kd: 0.2159167018681724}
      stance_knee: {kp: 39.63844641801003, kd: 1.3233038677148479}
      swing_knee: {kp: 2.7571954182562877, kd: 0.08866847610325504}
      stance_ankle: {kp: 34.46804213924254, kd: 0.38317248462297887}
      swing_ankle: {kp: 6.758441296951856, kd: 0.4631900961818251}
      hip_adduction: {kp: 15.53255967699498, kd: 1.043869426725697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.032292175028555484, phi_a_st: -0.20252570996756522, dphi_b: -0.027199988946797673, dphi_k_st: 0.06314919425061272, dphi_k_sw: -0.02347706090008695, dphi_a_st: 0.010828343123152576, bias: -0.46018778273635647}
      inter_leg: {phi_t_st: -0.02916929312975651, phi_il: -0.018783092438743536, phi_k_st: 0.05193921623696892, phi_k_sw: -0.2063426066869778, phi_a_st: 0.049490337960445836, dphi_il: -0.1786464648431749, bias: 0.5314123966935419}
      stance_knee: {phi_k_st: -0.0070345893293712845, dphi_k_st: 0.07300722718566872, bias: 0.08697783281521672}
      swing_knee: {phi_k_sw: 0.08459516182470353, dphi_k_sw: 0.03698208576851104, bias: -0.14364693298655062}
      stance_ankle: {phi_b: -0.032270947873217035, phi_k_st: 0.014127312890671654, phi_a_st: 0.05568976635304401, phi_a_sw: 0.12418437712081844, dphi_t_st: -0.05418644280297128, dphi_il: -0.017458241460749476, dphi_k_st: 0.025277187019592553, dphi_a_st: -0.009509596829894168, dphi_a_sw: 0.006806053296666787, bias: -0.5697447602066992}
      swing_ankle: {phi_a_sw: 0.027843851089526177, dphi_a_sw: -0.10322755845170349, bias: 0.1027202032779422}
      hip_adduction: {phi_a_st: 0.1673783316391766, dphi_a_st: 0.020719558614310053, phi_roll: 0.03701877643111527, phi_yaw: -0.11454811839425183, phi_add: 0.08690075919530776, dphi_roll: 0.16083113993511972, dphi_yaw: 0.021759363344687, dphi_add: -0.11671200389543399, bias: 0.24819610027216177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358683654706721, inter_leg: 1.0052537921820217, stance_knee: 1.0575121937765233, swing_knee: 0.837350573467618, stance_ankle: 1.0390741951524163, swing_ankle: 0.9581051578147306, hip_adduction: 0.9808350108189201}
    pd_gains:
      upper_body: {kp: 36.908523161335104, kd: 1.1072777126377078}
      inter_leg: {kp: 28.055447017920482, kd: 0.19817526563980956}
      stance_knee: {kp: 39.65006123866409, kd: 1.304448230262012}
      swing_knee: {kp: 2.730326716557589, kd: 0.08016960454789451}
      stance_ankle: {kp: 34.47238250332952, kd: 0.3318536855388984}
      swing_ankle: {kp: 6.793101422028573, kd: 0.45937225178652813}
      hip_adduction: {kp: 15.545130248993454, kd: 1.035614799037915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044804247693547634, phi_a_st: -0.21705102050782654, dphi_b: -0.03478684544772937, dphi_k_st: 0.05512900446722317, dphi_k_sw: -0.05331647515579265, dphi_a_st: 0.01680694938409001, bias: -0.48910277007126657}
      inter_leg: {phi_t_st: -0.02741516539684179, phi_il: -0.005507218438374706, phi_k_st: 0.07016695609477389, phi_k_sw: -0.20286623399793852, phi_a_st: 0.06831180275482658, dphi_il: -0.16991746335269214, bias: 0.5313937126906585}
      stance_knee: {phi_k_st: -0.011387720099564637, dphi_k_st: 0.07425491690621587, bias: 0.07664824357127724}
      swing_knee: {phi_k_sw: 0.06258188768933724, dphi_k_sw: -0.000127264438358211, bias: -0.12202675307419698}
      stance_ankle: {phi_b: -0.03185551329589776, phi_k_st: 0.004963602458896019, phi_a_st: 0.05672006262882061, phi_a_sw: 0.11008951908867955, dphi_t_st: -0.07567366397383377, dphi_il: -0.01638523135472145, dphi_k_st: 0.03197720022265722, dphi_a_st: -0.01893282396504969, dphi_a_sw: 0.011368416762958848, bias: -0.5330114574555054}
      swing_ankle: {phi_a_sw: -0.001839869697376503, dphi_a_sw: -0.07468561133273889, bias: 0.06017223239659041}
      hip_adduction: {phi_a_st: 0.15044570635631854, dphi_a_st: 0.02588319952525704, phi_roll: 0.04296692209033866, phi_yaw: -0.09784828395797572, phi_add: 0.09482802181080009, dphi_roll: 0.12666256356740416, dphi_yaw: 0.014193460196744919, dphi_add: -0.13082087845213614, bias: 0.22106989631249738}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8926921092279229, inter_leg: 1.0181580975111195, stance_knee: 1.0417506910617182, swing_knee: 0.8440747625408163, stance_ankle: 1.0562646843248653, swing_ankle: 0.952165947275932, hip_adduction: 0.9678227451372922}
    pd_gains:
      upper_body: {kp: 36.90195901798242, kd: 1.1100450592878397}
      inter_leg: {kp: 28.050153127222963, kd: 0.21072723980737865}
      stance_knee: {kp: 39.663567542189504, kd: 1.320518839505341}
      swing_knee: {kp: 2.726933778433586, kd: 0.09703293115196908}
      stance_ankle: {kp: 34.45782602758895, kd: 0.35632759990364443}
      swing_ankle: {kp: 6.789075116173552, kd: 0.4615140249978469}
      hip_adduction: {kp: 15.538593833720391, kd: 1.0426368052518067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04294085175876156, phi_a_st: -0.20690836665086965, dphi_b: -0.024604606490094032, dphi_k_st: 0.0638922917381147, dphi_k_sw: -0.03159074473916123, dphi_a_st: 0.01911117399284912, bias: -0.4872537262557505}
      inter_leg: {phi_t_st: -0.05902543053221409, phi_il: 0.0390085530192502, phi_k_st: 0.06930455245192191, phi_k_sw: -0.20165156851188915, phi_a_st: 0.0801823545079844, dphi_il: -0.19850337916652416, bias: 0.5162437138849516}
      stance_knee: {phi_k_st: -0.01911502162080283, dphi_k_st: 0.07908500345735354, bias: 0.08950380240318583}
      swing_knee: {phi_k_sw: 0.0657588820435087, dphi_k_sw: -0.0016454386244498288, bias: -0.11589082550152427}
      stance_ankle: {phi_b: -0.04862071058954936, phi_k_st: 0.01743586348773599, phi_a_st: 0.036010046339732024, phi_a_sw: 0.11755685829410244, dphi_t_st: -0.057903145113165265, dphi_il: -0.019806029478332585, dphi_k_st: 0.028239155910525886, dphi_a_st: -0.027944276419359586, dphi_a_sw: 0.004733335684358664, bias: -0.5857082057555117}
      swing_ankle: {phi_a_sw: 0.01433017666393265, dphi_a_sw: -0.07379202706041035, bias: 0.06850936552500789}
      hip_adduction: {phi_a_st: 0.1982617272193313, dphi_a_st: 0.04066721746026213, phi_roll: -0.023824368839413915, phi_yaw: -0.11557748753961844, phi_add: 0.08526010337680316, dphi_roll: 0.14550400997590293, dphi_yaw: 0.01928128985563541, dphi_add: -0.12678360988174464, bias: 0.22410558240869308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950477691147352, inter_leg: 0.9783533978075966, stance_knee: 0.9852499617744884, swing_knee: 0.8321296637986157, stance_ankle: 1.0381498451580522, swing_ankle: 1.0141842626942787, hip_adduction: 0.9745870914927515}
    pd_gains:
      upper_body: {kp: 36.88912230513988, kd: 1.1233865708956505}
      inter_leg: {kp: 28.055317387146108, kd: 0.20485448762137207}
      stance_knee: {kp: 39.67009132703553, kd: 1.2687330981080722}
      swing_knee: {kp: 2.7432979652307727, kd: 0.07846644908085339}
      stance_ankle: {kp: 34.47827232889889, kd: 0.3607460591627821}
      swing_ankle: {kp: 6.812801428280867, kd: 0.46254495353178704}
      hip_adduction: {kp: 15.52517776838767, kd: 1.0720066154056953}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040865129741768036, phi_a_st: -0.22275256480109062, dphi_b: -0.037677759983516385, dphi_k_st: 0.05657598605715575, dphi_k_sw: -0.03595992273576145, dphi_a_st: 0.020018172246526144, bias: -0.4699795063093769}
      inter_leg: {phi_t_st: -0.040256500834647935, phi_il: -0.021652404478728543, phi_k_st: 0.06923456993996176, phi_k_sw: -0.1841539845179387, phi_a_st: 0.07820477644482475, dphi_il: -0.19303224950920425, bias: 0.544444365769333}
      stance_knee: {phi_k_st: -0.017827765834344974, dphi_k_st: 0.08953255906970696, bias: 0.06624323776605981}
      swing_knee: {phi_k_sw: 0.07812135551230656, dphi_k_sw: 0.027018118554611455, bias: -0.1164110383059565}
      stance_ankle: {phi_b: -0.05831774408209458, phi_k_st: 0.013978684747997495, phi_a_st: 0.043732328580879075, phi_a_sw: 0.10500433693730465, dphi_t_st: -0.030933505417683457, dphi_il: -0.0237394825965194, dphi_k_st: 0.03210619339601857, dphi_a_st: 0.007481652736922085, dphi_a_sw: 0.003939678013159363, bias: -0.5596679382812223}
      swing_ankle: {phi_a_sw: -0.07325293738409172, dphi_a_sw: -0.08271711069732851, bias: 0.07653750073920272}
      hip_adduction: {phi_a_st: 0.2085267308237169, dphi_a_st: 0.04724385906504175, phi_roll: -0.01049548085776145, phi_yaw: -0.09032817484238398, phi_add: 0.11289677681939259, dphi_roll: 0.15544512238379593, dphi_yaw: 0.014594042388662692, dphi_add: -0.12442441076037733, bias: 0.23008182395919238}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347753725415933, inter_leg: 1.0170247976642681, stance_knee: 1.040739766148543, swing_knee: 0.8460386573456805, stance_ankle: 1.0317446828412618, swing_ankle: 0.9659610753020683, hip_adduction: 0.9593947832826037}
    pd_gains:
      upper_body: {kp: 36.909106282838245, kd: 1.101484468376511}
      inter_leg: {kp: 28.055852994583606, kd: 0.19733568782845146}
      stance_knee: {kp: 39.66874199016309, kd: 1.2815447427265485}
      swing_knee: {kp: 2.732374621000498, kd: 0.08142492278313436}
      stance_ankle: {kp: 34.45488413222663, kd: 0.3618260406561276}
      swing_ankle: {kp: 6.792264850259499, kd: 0.464038128624793}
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
      upper_body: {phi_b: 0.04080646553085142, phi_a_st: -0.20911136964767227, dphi_b: -0.028234230960624565, dphi_k_st: 0.04656816082556715, dphi_k_sw: -0.02902521766692044, dphi_a_st: 0.01641092409778175, bias: -0.48342335918960894}
      inter_leg: {phi_t_st: -0.023189494976775964, phi_il: 0.027794433948726733, phi_k_st: 0.06815485774416191, phi_k_sw: -0.20028127627951825, phi_a_st: 0.07260261814023954, dphi_il: -0.2092433223526532, bias: 0.5379327932322854}
      stance_knee: {phi_k_st: -0.009362622642179734, dphi_k_st: 0.0757624648958405, bias: 0.09696806793875576}
      swing_knee: {phi_k_sw: 0.07162213635789218, dphi_k_sw: 0.027357593692765143, bias: -0.11231768752931223}
      stance_ankle: {phi_b: -0.03790869742423735, phi_k_st: 0.012728751151909315, phi_a_st: 0.05554213680080147, phi_a_sw: 0.11269699255779551, dphi_t_st: -0.0618971464770584, dphi_il: -0.021759948524759612, dphi_k_st: 0.021609071097212097, dphi_a_st: 0.0010729910037605666, dphi_a_sw: 0.013159565206412368, bias: -0.5335972499949825}
      swing_ankle: {phi_a_sw: -0.007475431610627812, dphi_a_sw: -0.07820534091069771, bias: 0.06885315972109572}
      hip_adduction: {phi_a_st: 0.2125561186949571, dphi_a_st: 0.031759136434764, phi_roll: -0.013723655128491098, phi_yaw: -0.09544862846142804, phi_add: 0.0996258173445534, dphi_roll: 0.15040179651601032, dphi_yaw: 0.01518400089085876, dphi_add: -0.12622736131346893, bias: 0.23903810584424004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322700551504604, inter_leg: 1.0060228569295238, stance_knee: 1.0207642052737909, swing_knee: 0.8401403495385781, stance_ankle: 1.0473891151513761, swing_ankle: 0.9835247779043714, hip_adduction: 1.0016935999892513}
    pd_gains:
      upper_body: {kp: 36.867816453158866, kd: 1.138180641302125}
      inter_leg: {kp: 28.044456513166406, kd: 0.18432206299083137}
      stance_knee: {kp: 39.62826129926806, kd: 1.3051768505490908}
      swing_knee: {kp: 2.7627148857492743, kd: 0.09786909549251008}
      stance_ankle: {kp: 34.470448005748096, kd: 0.3829809966740576}
      swing_ankle: {kp: 6.7638149172087925, kd: 0.47751483140569057}
      hip_adduction: {kp: 15.513906088516787, kd: 1.0438160806405565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03645320012534093, phi_a_st: -0.1887117479548922, dphi_b: -0.03421823404786443, dphi_k_st: 0.09057282664567501, dphi_k_sw: -0.024011046943849892, dphi_a_st: 0.018662742907284507, bias: -0.43913676079028624}
      inter_leg: {phi_t_st: -0.02823997173084828, phi_il: 0.01055511073193222, phi_k_st: 0.07492561194541933, phi_k_sw: -0.20121258183940002, phi_a_st: 0.05177619175665242, dphi_il: -0.20624291983003196, bias: 0.537964722631713}
      stance_knee: {phi_k_st: -0.010446685037576517, dphi_k_st: 0.10303362595449843, bias: 0.08737572407310866}
      swing_knee: {phi_k_sw: 0.05769462481840952, dphi_k_sw: -0.004323848270422153, bias: -0.12375516238127487}
      stance_ankle: {phi_b: -0.040963739743274816, phi_k_st: 0.01050192628740002, phi_a_st: 0.036274074999597346, phi_a_sw: 0.10034036192854538, dphi_t_st: -0.06115606180038294, dphi_il: 0.006379478977399795, dphi_k_st: 0.031379088602968404, dphi_a_st: -0.010017080683500407, dphi_a_sw: -0.007828597536912998, bias: -0.571727862888156}
      swing_ankle: {phi_a_sw: 0.029896154909217647, dphi_a_sw: -0.07113491094673743, bias: 0.0993862546464468}
      hip_adduction: {phi_a_st: 0.1523080354193853, dphi_a_st: 0.04330768134755168, phi_roll: 0.007018826504136704, phi_yaw: -0.11942033717383758, phi_add: 0.10028765103831656, dphi_roll: 0.10866754181826593, dphi_yaw: 0.04792098804748366, dphi_add: -0.12127779598793582, bias: 0.2289461647126255}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331451357459984, inter_leg: 0.9639221866171714, stance_knee: 1.057195229213858, swing_knee: 0.8784215101525807, stance_ankle: 1.0250722961378043, swing_ankle: 0.9764112889695027, hip_adduction: 0.9997147863546576}
    pd_gains:
      upper_body: {kp: 36.93895956419216, kd: 1.0975105335828501}
      inter_leg: {kp: 28.04374980867023, kd: 0.18463765634290535}
      stance_knee: {kp: 39.660351817726465, kd: 1.2775446543527738}
      swing_knee: {kp: 2.726817840749528, kd: 0.08691395179087585}
      stance_ankle: {kp: 34.452648167709725, kd: 0.35285375653837986}
      swing_ankle: {kp: 6.808638906178142, kd: 0.45943051407175695}
      hip_adduction: {kp: 15.517096045587115, kd: 1.042530480545275}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05161917823312162, phi_a_st: -0.1896676389555802, dphi_b: -0.02460275597185945, dphi_k_st: 0.08369146561626072, dphi_k_sw: -0.05214345459619235, dphi_a_st: 0.029400353539520165, bias: -0.4364735711553952}
      inter_leg: {phi_t_st: -0.008212783365727427, phi_il: -0.00804253590069039, phi_k_st: 0.05046862730488856, phi_k_sw: -0.2117889684530075, phi_a_st: 0.055535655110021405, dphi_il: -0.17450670135586216, bias: 0.5285441516735027}
      stance_knee: {phi_k_st: -0.012901560402320556, dphi_k_st: 0.10652306289004876, bias: 0.07228020375664646}
      swing_knee: {phi_k_sw: 0.0765910256002272, dphi_k_sw: 0.039174895948121125, bias: -0.13533762649655007}
      stance_ankle: {phi_b: -0.07274866096790673, phi_k_st: 0.02776142147213385, phi_a_st: 0.050189389540076054, phi_a_sw: 0.12553403435469543, dphi_t_st: -0.05769433834130118, dphi_il: 0.016153247594753103, dphi_k_st: 0.022081316764299884, dphi_a_st: -0.022068130701853053, dphi_a_sw: 0.002307075167743893, bias: -0.6004394488159119}
      swing_ankle: {phi_a_sw: 0.05234412210805393, dphi_a_sw: -0.06925848844736218, bias: 0.07697632370191601}
      hip_adduction: {phi_a_st: 0.16290475117924935, dphi_a_st: 0.011020075501572805, phi_roll: -0.00865443422479489, phi_yaw: -0.13524668376924093, phi_add: 0.09877043409171259, dphi_roll: 0.15391484689790647, dphi_yaw: 0.054516339182692275, dphi_add: -0.13278165179085247, bias: 0.2416905767036484}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9483145594005166, inter_leg: 0.9767357027558314, stance_knee: 1.0374205644274939, swing_knee: 0.8171815066725608, stance_ankle: 1.0484421142206592, swing_ankle: 0.9857279165236355, hip_adduction: 0.997988049436488}
    pd_gains:
      upper_body: {kp: 36.93198810834578, kd: 1.1335560402823759}
      inter_leg: {kp: 28.07014872716572, kd: 0.19260888024732994}
      stance_knee: {kp: 39.66272503378337, kd: 1.2806641743518477}
      swing_knee: {kp: 2.750229270856084, kd: 0.07342698442110786}
      stance_ankle: {kp: 34.4559319138269, kd: 0.38602584444728283}
      swing_ankle: {kp: 6.789549545936994, kd: 0.44187974983848705}
      hip_adduction: {kp: 15.51722644387467, kd: 1.0599592689590405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03284498086343863, phi_a_st: -0.20307217954822165, dphi_b: -0.028450318261996736, dphi_k_st: 0.05865048884789246, dphi_k_sw: -0.04308083189668072, dphi_a_st: 0.015395020483792834, bias: -0.4667888978366232}
      inter_leg: {phi_t_st: -0.0339316174616629, phi_il: -0.013870347103911778, phi_k_st: 0.08565276059718664, phi_k_sw: -0.21083917793773743, phi_a_st: 0.04813143230907829, dphi_il: -0.19316865211973533, bias: 0.5191311101858392}
      stance_knee: {phi_k_st: -0.00897791842435008, dphi_k_st: 0.10784704877995216, bias: 0.08472331425706352}
      swing_knee: {phi_k_sw: 0.04874029110704295, dphi_k_sw: 0.022754568792657887, bias: -0.12907564932733445}
      stance_ankle: {phi_b: -0.05506943578267094, phi_k_st: 0.022905419178787727, phi_a_st: 0.03740455482472531, phi_a_sw: 0.12687796250196548, dphi_t_st: -0.058206047674828704, dphi_il: -0.01967587011094532, dphi_k_st: 0.04364963171467374, dphi_a_st: -0.04160055665170975, dphi_a_sw: -0.007053941800807033, bias: -0.5890394050679031}
      swing_ankle: {phi_a_sw: -0.0759055223415015, dphi_a_sw: -0.08174739667084675, bias: 0.06637532398351592}
      hip_adduction: {phi_a_st: 0.21200460296119084, dphi_a_st: 0.03286746343967992, phi_roll: -0.010071720424545832, phi_yaw: -0.10373156731841587, phi_add: 0.11572764217741428, dphi_roll: 0.13180349546325099, dphi_yaw: 0.008704315827083786, dphi_add: -0.1284021937984222, bias: 0.22903834806863896}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306718305586678, inter_leg: 0.9730746955352223, stance_knee: 1.0368859186934951, swing_knee: 0.8354144887963438, stance_ankle: 1.0421638259644066, swing_ankle: 0.9746169597570221, hip_adduction: 0.9958556820032056}
    pd_gains:
      upper_body: {kp: 36.86994837300264, kd: 1.0971046879450042}
      inter_leg: {kp: 28.041604296068172, kd: 0.19946406627191776}
      stance_knee: {kp: 39.640646981832624, kd: 1.2759536890941656}
      swing_knee: {kp: 2.7403617179454907, kd: 0.07334129099850242}
      stance_ankle: {kp: 34.46804213924254, kd: 0.3662276288726701}
      swing_ankle: {kp: 6.758441296951856, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.514037396967984, kd: 1.043869426725697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03713045757347977, phi_a_st: -0.2018061912612575, dphi_b: -0.02960265952888075, dphi_k_st: 0.06314919425061272, dphi_k_sw: -0.016742349609379065, dphi_a_st: 0.002304616075036066, bias: -0.4673341697815169}
      inter_leg: {phi_t_st: -0.03109768067520992, phi_il: -0.00689502186735272, phi_k_st: 0.08189278959931844, phi_k_sw: -0.20842934896992382, phi_a_st: 0.07221128051131903, dphi_il: -0.1786464648431749, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.0026085149795084506, dphi_k_st: 0.09773098463128445, bias: 0.09001655979978439}
      swing_knee: {phi_k_sw: 0.08459516182470353, dphi_k_sw: 0.009005756853285488, bias: -0.14364693298655062}
      stance_ankle: {phi_b: -0.04840054265448836, phi_k_st: 0.020843595389521092, phi_a_st: 0.037436152277693056, phi_a_sw: 0.08935597921855643, dphi_t_st: -0.07946727936131713, dphi_il: -0.017458241460749476, dphi_k_st: 0.038586954594421345, dphi_a_st: 0.011643829314562839, dphi_a_sw: -0.0017142047113499394, bias: -0.5412773113142856}
      swing_ankle: {phi_a_sw: 0.027843851089526177, dphi_a_sw: -0.08097752911396137, bias: 0.1027202032779422}
      hip_adduction: {phi_a_st: 0.15343878641341324, dphi_a_st: 0.051139125201808015, phi_roll: -0.006073298539873447, phi_yaw: -0.11192493914262669, phi_add: 0.08690075919530776, dphi_roll: 0.14997239437401594, dphi_yaw: 0.01702763615477497, dphi_add: -0.12814508259174623, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9013197890996745, inter_leg: 0.9597545406389945, stance_knee: 1.04570240205113, swing_knee: 0.8730379652777034, stance_ankle: 1.0217149597365813, swing_ankle: 0.9574299741608169, hip_adduction: 1.012078760121339}
    pd_gains:
      upper_body: {kp: 36.93352534897735, kd: 1.136941428812298}
      inter_leg: {kp: 28.069303569074737, kd: 0.1873192518431548}
      stance_knee: {kp: 39.65940383643844, kd: 1.2701812492064593}
      swing_knee: {kp: 2.7487984971135706, kd: 0.10286345302965214}
      stance_ankle: {kp: 34.45182700529262, kd: 0.37318543972398566}
      swing_ankle: {kp: 6.797071544629875, kd: 0.4614435763577843}
      hip_adduction: {kp: 15.515819732093412, kd: 1.0351886828556407}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05158047361770814, phi_a_st: -0.18286955319301954, dphi_b: -0.02862864696259916, dphi_k_st: 0.07342993099351025, dphi_k_sw: -0.03237288847129024, dphi_a_st: 0.018946184799224063, bias: -0.440070789132922}
      inter_leg: {phi_t_st: -0.047217239240400805, phi_il: -0.01540270296975828, phi_k_st: 0.04030184973160079, phi_k_sw: -0.20468769706902806, phi_a_st: 0.05242352771430715, dphi_il: -0.1962805666420242, bias: 0.5529406488513574}
      stance_knee: {phi_k_st: -0.02190448230361534, dphi_k_st: 0.09748551389280875, bias: 0.08437713495362759}
      swing_knee: {phi_k_sw: 0.08723010576926708, dphi_k_sw: 0.042818457611026345, bias: -0.12903214770228444}
      stance_ankle: {phi_b: -0.05815737379059407, phi_k_st: 0.001614651365559704, phi_a_st: 0.052545964900401775, phi_a_sw: 0.115482785069288, dphi_t_st: -0.05778922040914862, dphi_il: -0.018346418705006553, dphi_k_st: 0.029607701963407895, dphi_a_st: -0.003026952367914523, dphi_a_sw: 0.014456008412191055, bias: -0.60224112595828}
      swing_ankle: {phi_a_sw: -0.018968983279259857, dphi_a_sw: -0.09058568024765015, bias: 0.06141563111081951}
      hip_adduction: {phi_a_st: 0.16304578590065236, dphi_a_st: 0.02367028798890616, phi_roll: -0.0020008090946482347, phi_yaw: -0.10018280602529908, phi_add: 0.06881985274339265, dphi_roll: 0.11226216627968333, dphi_yaw: 0.015971541567922177, dphi_add: -0.08771167825398517, bias: 0.24011490577917974}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467472318965418, inter_leg: 0.953533725836722, stance_knee: 1.0552750641069732, swing_knee: 0.8617449798867095, stance_ankle: 1.0481133022469877, swing_ankle: 0.9996250228697837, hip_adduction: 0.9723183945349901}
    pd_gains:
      upper_body: {kp: 36.87086948494405, kd: 1.1041192260538186}
      inter_leg: {kp: 28.05050052369056, kd: 0.2022184751048127}
      stance_knee: {kp: 39.64508904223358, kd: 1.2849498383332418}
      swing_knee: {kp: 2.780636295103249, kd: 0.07734528079865}
      stance_ankle: {kp: 34.46547878398626, kd: 0.40528854142713844}
      swing_ankle: {kp: 6.797300140830121, kd: 0.4515236297755473}
      hip_adduction: {kp: 15.544629496891076, kd: 1.0347513867125293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048189828491211166, phi_a_st: -0.20476178753740065, dphi_b: -0.048459023609723414, dphi_k_st: 0.05664938616041256, dphi_k_sw: -0.03521474143201645, dphi_a_st: 0.009766091740274695, bias: -0.473025045917643}
      inter_leg: {phi_t_st: -0.025645141048617547, phi_il: 0.0013092371947386883, phi_k_st: 0.04714073263472427, phi_k_sw: -0.19723857132041298, phi_a_st: 0.08181385849173455, dphi_il: -0.20815347394445327, bias: 0.5347513782470058}
      stance_knee: {phi_k_st: -0.010022372331382364, dphi_k_st: 0.10955211607749876, bias: 0.06805479713284783}
      swing_knee: {phi_k_sw: 0.08134999191258453, dphi_k_sw: 0.024757540683339775, bias: -0.11572540417240329}
      stance_ankle: {phi_b: -0.05954311130345295, phi_k_st: 0.02356670676090834, phi_a_st: 0.024833172916817567, phi_a_sw: 0.09319484446086479, dphi_t_st: -0.08989224784453399, dphi_il: -0.033981877365693275, dphi_k_st: 0.017393344955292035, dphi_a_st: -0.03451221635581806, dphi_a_sw: 0.007191726821856592, bias: -0.5721050428541282}
      swing_ankle: {phi_a_sw: -0.03205392114647659, dphi_a_sw: -0.09569694155681702, bias: 0.07478178668988623}
      hip_adduction: {phi_a_st: 0.20637516656153657, dphi_a_st: 0.03346345704195886, phi_roll: -0.015370416752880405, phi_yaw: -0.10695501100168929, phi_add: 0.09392707283090705, dphi_roll: 0.14751668520093936, dphi_yaw: 0.034180568119546915, dphi_add: -0.13030777924783127, bias: 0.21545051513921373}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9415594455782006, inter_leg: 0.9655168985517055, stance_knee: 1.045526766730998, swing_knee: 0.8446148919311539, stance_ankle: 1.0421171407325363, swing_ankle: 0.9809712147728059, hip_adduction: 0.9768767021342966}
    pd_gains:
      upper_body: {kp: 36.90839197903718, kd: 1.1269948483359977}
      inter_leg: {kp: 28.05915624202504, kd: 0.21361724855064226}
      stance_knee: {kp: 39.642152970764535, kd: 1.301618270044146}
      swing_knee: {kp: 2.7352852289389835, kd: 0.07049798117167165}
      stance_ankle: {kp: 34.457860836543325, kd: 0.3599348099530511}
      swing_ankle: {kp: 6.810320812412573, kd: 0.44826717301076346}
      hip_adduction: {kp: 15.54549889464343, kd: 1.052733091278183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.021506040137126828, phi_a_st: -0.22181045176161848, dphi_b: -0.029736486944557806, dphi_k_st: 0.043989774974875655, dphi_k_sw: -0.030288188447363314, dphi_a_st: 0.009985996171965827, bias: -0.49322192931198705}
      inter_leg: {phi_t_st: -0.019712536465223935, phi_il: 0.02874255111087863, phi_k_st: 0.07540068044191058, phi_k_sw: -0.187623988135822, phi_a_st: 0.048595644601788036, dphi_il: -0.18461182226580788, bias: 0.5357192717205324}
      stance_knee: {phi_k_st: -0.009540061720044502, dphi_k_st: 0.08540202056415132, bias: 0.07323531226377862}
      swing_knee: {phi_k_sw: 0.0886048303784843, dphi_k_sw: 0.03702517470678617, bias: -0.10949952714322958}
      stance_ankle: {phi_b: -0.05040244809620497, phi_k_st: 0.012331558919943959, phi_a_st: 0.034864667060257766, phi_a_sw: 0.12743761636595147, dphi_t_st: -0.0529311266050254, dphi_il: -0.016071921259400913, dphi_k_st: -0.006024197901940757, dphi_a_st: -0.014365950437087813, dphi_a_sw: 0.02149092489911561, bias: -0.5659515747995877}
      swing_ankle: {phi_a_sw: 0.03304075477960932, dphi_a_sw: -0.10857995100622517, bias: 0.0803975946759581}
      hip_adduction: {phi_a_st: 0.16936011047577063, dphi_a_st: 0.04820762759002266, phi_roll: -0.005066692658137119, phi_yaw: -0.08452837985322881, phi_add: 0.10830252304795218, dphi_roll: 0.1589061262995311, dphi_yaw: 0.021131674860307655, dphi_add: -0.12336939912595395, bias: 0.24955442311733475}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327835792249327, inter_leg: 1.0078425607363568, stance_knee: 1.0278233769868284, swing_knee: 0.8573438744584213, stance_ankle: 1.0562909377107907, swing_ankle: 1.0118419102325402, hip_adduction: 0.9626233170966}
    pd_gains:
      upper_body: {kp: 36.865609253027124, kd: 1.140623801041593}
      inter_leg: {kp: 28.05572023457886, kd: 0.19530271641011354}
      stance_knee: {kp: 39.65879565990988, kd: 1.2873490136631363}
      swing_knee: {kp: 2.736765438482414, kd: 0.08993907367719514}
      stance_ankle: {kp: 34.46733267013005, kd: 0.4073456338195284}
      swing_ankle: {kp: 6.767974861915668, kd: 0.4513418400828173}
      hip_adduction: {kp: 15.535268852574418, kd: 1.036284925586566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05819633165080009, phi_a_st: -0.19968233680898423, dphi_b: -0.020496779624595986, dphi_k_st: 0.055591501858684854, dphi_k_sw: -0.043925641405531304, dphi_a_st: 0.04397857015249598, bias: -0.46057042888422617}
      inter_leg: {phi_t_st: -0.0325687252553923, phi_il: -0.007304617445509821, phi_k_st: 0.047171185262550194, phi_k_sw: -0.20310884512774735, phi_a_st: 0.08797249876594887, dphi_il: -0.20137716544977552, bias: 0.5383267788389152}
      stance_knee: {phi_k_st: -0.014020877757084231, dphi_k_st: 0.10004003757523901, bias: 0.06416780860701818}
      swing_knee: {phi_k_sw: 0.077997697703282, dphi_k_sw: 0.000249928685041556, bias: -0.12328339619160339}
      stance_ankle: {phi_b: -0.042811359664533984, phi_k_st: 0.018541849129010444, phi_a_st: 0.0338918567230787, phi_a_sw: 0.08495584506482047, dphi_t_st: -0.08587916617177589, dphi_il: -0.013311472160265523, dphi_k_st: 0.018686728902734342, dphi_a_st: -0.04780750882742048, dphi_a_sw: 0.0012605032214710284, bias: -0.5441264763823473}
      swing_ankle: {phi_a_sw: -0.02758699845695586, dphi_a_sw: -0.09941483246707214, bias: 0.0821346561846309}
      hip_adduction: {phi_a_st: 0.1458278313282082, dphi_a_st: 0.03632816636516005, phi_roll: 0.0531851829121757, phi_yaw: -0.10055078605814195, phi_add: 0.10037616192915334, dphi_roll: 0.15510926779588385, dphi_yaw: 0.03389227953836238, dphi_add: -0.11879360018594143, bias: 0.2517324313397394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191941433640954, inter_leg: 1.006860722071448, stance_knee: 1.039040136905027, swing_knee: 0.8457216032758808, stance_ankle: 1.052466944536434, swing_ankle: 0.958561647204936, hip_adduction: 0.9550125929274295}
    pd_gains:
      upper_body: {kp: 36.88532576021195, kd: 1.1016762180405724}
      inter_leg: {kp: 28.05521544002328, kd: 0.20739620875548798}
      stance_knee: {kp: 39.66598357681403, kd: 1.2771134314817882}
      swing_knee: {kp: 2.724967864866283, kd: 0.07031630708656203}
      stance_ankle: {kp: 34.46070109922173, kd: 0.3596646059168704}
      swing_ankle: {kp: 6.818960141196822, kd: 0.44362521917983494}
      hip_adduction: {kp: 15.496590132329985, kd: 1.049277661316333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041679065642374474, phi_a_st: -0.2101240209909915, dphi_b: -0.032877789299818376, dphi_k_st: 0.056609349861933035, dphi_k_sw: -0.01135804413790303, dphi_a_st: 0.010872964127844468, bias: -0.47926689066010675}
      inter_leg: {phi_t_st: -0.02257627040551869, phi_il: 0.03387963923913638, phi_k_st: 0.0690695437845877, phi_k_sw: -0.18114681786876127, phi_a_st: 0.06430700801017897, dphi_il: -0.20934814174073008, bias: 0.5315763726905158}
      stance_knee: {phi_k_st: -0.017634666730303034, dphi_k_st: 0.074124320559498, bias: 0.0999855118345422}
      swing_knee: {phi_k_sw: 0.04636282597998417, dphi_k_sw: 0.03566934756004679, bias: -0.11716605191199404}
      stance_ankle: {phi_b: -0.04666287811715536, phi_k_st: 0.014778481590006375, phi_a_st: 0.037924358901433954, phi_a_sw: 0.10961946989524544, dphi_t_st: -0.0749062911782992, dphi_il: -0.005638556059478102, dphi_k_st: 0.032594948723438356, dphi_a_st: -0.002266933861740568, dphi_a_sw: -0.008855296767112221, bias: -0.5788636925863202}
      swing_ankle: {phi_a_sw: -0.07015357513309291, dphi_a_sw: -0.06894010083358448, bias: 0.06661539837111739}
      hip_adduction: {phi_a_st: 0.20064675081398117, dphi_a_st: 0.023471759722955517, phi_roll: -0.009083816892240656, phi_yaw: -0.1118986021882315, phi_add: 0.10679513395817952, dphi_roll: 0.14892864548545856, dphi_yaw: 0.06659912776116923, dphi_add: -0.1310723654305331, bias: 0.2362899274730553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531031043550975, inter_leg: 0.9740143626877742, stance_knee: 1.017047451803355, swing_knee: 0.846294801165641, stance_ankle: 1.0369164716239163, swing_ankle: 0.9775173963530468, hip_adduction: 0.9766642103458101}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1332779197439466}
      inter_leg: {kp: 28.07412903717575, kd: 0.2049966111732768}
      stance_knee: {kp: 39.63530799148578, kd: 1.285284066121381}
      swing_knee: {kp: 2.7305620092418033, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.468136591608136, kd: 0.38108441787580954}
      swing_ankle: {kp: 6.767155934467363, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.530945251774405, kd: 1.0426012569204623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03748005449819446, phi_a_st: -0.21279866359698002, dphi_b: -0.04722560985952648, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.03551720946212003, dphi_a_st: 0.014998469426510556, bias: -0.4691066228801415}
      inter_leg: {phi_t_st: -0.018192301587988992, phi_il: -0.001248186890544266, phi_k_st: 0.050697752424347715, phi_k_sw: -0.20843855795957492, phi_a_st: 0.06623884764133793, dphi_il: -0.17665394051254943, bias: 0.5330413424468848}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.11498604658526312, bias: 0.07635723482700665}
      swing_knee: {phi_k_sw: 0.05827248770044688, dphi_k_sw: 0.0030184103019524535, bias: -0.14835232648747795}
      stance_ankle: {phi_b: -0.055708713480131206, phi_k_st: 0.03660742707390342, phi_a_st: 0.03740377811164918, phi_a_sw: 0.10758669820916686, dphi_t_st: -0.07306509230474321, dphi_il: -0.017283187590544993, dphi_k_st: 0.02571972969697268, dphi_a_st: 0.0011693857354294654, dphi_a_sw: -0.0014641170852434222, bias: -0.5807322926546274}
      swing_ankle: {phi_a_sw: 0.038941613289841075, dphi_a_sw: -0.08719733811994479, bias: 0.06460691465001749}
      hip_adduction: {phi_a_st: 0.2068344900628594, dphi_a_st: 0.05027064565265661, phi_roll: -0.025418475210659416, phi_yaw: -0.09851077744211803, phi_add: 0.09855645811835576, dphi_roll: 0.14997897616424943, dphi_yaw: 0.02164184426783772, dphi_add: -0.1214640799508969, bias: 0.22638648222554142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443601755508099, inter_leg: 0.9779372625735797, stance_knee: 1.0368859186934951, swing_knee: 0.8166950452788061, stance_ankle: 1.0421638259644066, swing_ankle: 0.9833968004117494, hip_adduction: 0.9958556820032056}
    pd_gains:
      upper_body: {kp: 36.86208138973608, kd: 1.1275088502362016}
      inter_leg: {kp: 28.061245030949294, kd: 0.19899953709959295}
      stance_knee: {kp: 39.627327336771934, kd: 1.2759536890941656}
      swing_knee: {kp: 2.7753021938931517, kd: 0.07555182876911423}
      stance_ankle: {kp: 34.45589005719191, kd: 0.36291938579219407}
      swing_ankle: {kp: 6.806974011336786, kd: 0.4476892217648103}
      hip_adduction: {kp: 15.542994537571444, kd: 1.0355910274713083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03713045757347977, phi_a_st: -0.2145782208727075, dphi_b: -0.03167827269352386, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.016742349609379065, dphi_a_st: 1.1091687511601868e-05, bias: -0.46961335837662044}
      inter_leg: {phi_t_st: -0.04626870027145791, phi_il: -0.015329065466882178, phi_k_st: 0.0721741818021805, phi_k_sw: -0.203837212997365, phi_a_st: 0.05091527972266914, dphi_il: -0.18440118041271966, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.0026085149795084506, dphi_k_st: 0.09773386201247432, bias: 0.09001655979978439}
      swing_knee: {phi_k_sw: 0.04551427134528432, dphi_k_sw: 0.019731791088841315, bias: -0.12712541457825915}
      stance_ankle: {phi_b: -0.049005675271087804, phi_k_st: 0.020843595389521092, phi_a_st: 0.03952451865876059, phi_a_sw: 0.1220506874195821, dphi_t_st: -0.07946727936131713, dphi_il: 0.0019612326264617256, dphi_k_st: -0.007968079954442079, dphi_a_st: 0.011643829314562839, dphi_a_sw: -0.008391211769616928, bias: -0.5612608542980614}
      swing_ankle: {phi_a_sw: 0.03771392723850382, dphi_a_sw: -0.08097752911396137, bias: 0.08599529850342817}
      hip_adduction: {phi_a_st: 0.16236790140183105, dphi_a_st: 0.051139125201808015, phi_roll: -0.006073298539873447, phi_yaw: -0.0919747184686405, phi_add: 0.1149471863792246, dphi_roll: 0.15002597545969815, dphi_yaw: 0.06744237944931872, dphi_add: -0.12814508259174623, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369148341238752, inter_leg: 0.9560695190286181, stance_knee: 1.0369699780145074, swing_knee: 0.8462355547079531, stance_ankle: 1.0288434975605212, swing_ankle: 0.9568841442071465, hip_adduction: 0.9704715521613901}
    pd_gains:
      upper_body: {kp: 36.8976497577385, kd: 1.1041545820050052}
      inter_leg: {kp: 28.04789952988975, kd: 0.213467668774698}
      stance_knee: {kp: 39.66013529190358, kd: 1.2827819121282618}
      swing_knee: {kp: 2.7480132552055694, kd: 0.08538048588022666}
      stance_ankle: {kp: 34.48776663756377, kd: 0.3823501016369778}
      swing_ankle: {kp: 6.796339652836805, kd: 0.45329159892803766}
      hip_adduction: {kp: 15.51896413988435, kd: 1.0437596763923216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04864153682993926, phi_a_st: -0.20406561028477233, dphi_b: -0.030019649089688186, dphi_k_st: 0.060467987318266775, dphi_k_sw: -0.01763555414363004, dphi_a_st: 0.01846882834820002, bias: -0.46250707600979696}
      inter_leg: {phi_t_st: -0.04961634298508887, phi_il: -0.023343040947243803, phi_k_st: 0.06814847525139933, phi_k_sw: -0.17806405917763315, phi_a_st: 0.06788492320059619, dphi_il: -0.19693687674587276, bias: 0.5302787267368395}
      stance_knee: {phi_k_st: -0.02314160735751409, dphi_k_st: 0.08004308716567399, bias: 0.08842414648386773}
      swing_knee: {phi_k_sw: 0.06868487224503453, dphi_k_sw: 0.03356863058647711, bias: -0.1503689643482431}
      stance_ankle: {phi_b: -0.0520571423959637, phi_k_st: 0.02129219982997023, phi_a_st: 0.03545411543131135, phi_a_sw: 0.0978623367453092, dphi_t_st: -0.05766429465112805, dphi_il: -0.030746874968646996, dphi_k_st: 0.025313897926935496, dphi_a_st: 0.0010499143160563312, dphi_a_sw: -0.0026202872749691254, bias: -0.5235895405694111}
      swing_ankle: {phi_a_sw: 0.009244645961599563, dphi_a_sw: -0.09092706192421446, bias: 0.07122035007489591}
      hip_adduction: {phi_a_st: 0.15885433985812344, dphi_a_st: 0.04369969536987223, phi_roll: -0.007524251174888847, phi_yaw: -0.09937251330276038, phi_add: 0.08172657634200878, dphi_roll: 0.156538624190382, dphi_yaw: 0.013317762268129647, dphi_add: -0.09420525561725206, bias: 0.25937268209604997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445745576240125, inter_leg: 0.9738417095569105, stance_knee: 1.0359262666058842, swing_knee: 0.8408172717749685, stance_ankle: 1.0273319165485544, swing_ankle: 0.9586942308043097, hip_adduction: 0.9761191469024068}
    pd_gains:
      upper_body: {kp: 36.88706524718395, kd: 1.1412496967633838}
      inter_leg: {kp: 28.038965663093496, kd: 0.2088085152198977}
      stance_knee: {kp: 39.63244000897503, kd: 1.2774525650052604}
      swing_knee: {kp: 2.7348543872318314, kd: 0.07560620349444229}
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
      upper_body: {phi_b: 0.02155601442182933, phi_a_st: -0.2215336147240798, dphi_b: -0.02116859315868864, dphi_k_st: 0.07675802282838276, dphi_k_sw: -0.014665638427993666, dphi_a_st: 0.019261399828942108, bias: -0.48104300755526325}
      inter_leg: {phi_t_st: -0.036596342167530695, phi_il: 0.03848724474668706, phi_k_st: 0.069831867392519, phi_k_sw: -0.1907051635440491, phi_a_st: 0.061292223326104574, dphi_il: -0.19199637918856433, bias: 0.5298207607341081}
      stance_knee: {phi_k_st: -0.003059702099617586, dphi_k_st: 0.08135014432053535, bias: 0.09784052357710343}
      swing_knee: {phi_k_sw: 0.08865559598198765, dphi_k_sw: 0.03688562473952271, bias: -0.11536781154484937}
      stance_ankle: {phi_b: -0.03751135080189209, phi_k_st: 0.02136882083181828, phi_a_st: 0.07326380757492326, phi_a_sw: 0.11931340083001601, dphi_t_st: -0.07851616187284505, dphi_il: -0.02057272377195392, dphi_k_st: 0.03627253769724905, dphi_a_st: 0.01118756474134045, dphi_a_sw: -0.007952733059455137, bias: -0.5788995464408955}
      swing_ankle: {phi_a_sw: 0.050983372029803166, dphi_a_sw: -0.07774726069431265, bias: 0.09918236415672031}
      hip_adduction: {phi_a_st: 0.20290014340052304, dphi_a_st: 0.03382709262771681, phi_roll: -0.011169936931108706, phi_yaw: -0.11100816726222332, phi_add: 0.10894720892268381, dphi_roll: 0.1534466312787999, dphi_yaw: 0.061989217585669255, dphi_add: -0.12725873545527916, bias: 0.2362888043664343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438670718008668, inter_leg: 0.9596042685126505, stance_knee: 1.0366309511674783, swing_knee: 0.8143754939699154, stance_ankle: 1.0450669808327264, swing_ankle: 0.9835213980091925, hip_adduction: 0.9951045287447088}
    pd_gains:
      upper_body: {kp: 36.893611027621084, kd: 1.1412208474621628}
      inter_leg: {kp: 28.037673364897717, kd: 0.2028561595612689}
      stance_knee: {kp: 39.63043011045508, kd: 1.2736369242884094}
      swing_knee: {kp: 2.7410912682966986, kd: 0.0728082978935034}
      stance_ankle: {kp: 34.45179018584073, kd: 0.3683887578814201}
      swing_ankle: {kp: 6.825125530468201, kd: 0.44825088655853745}
      hip_adduction: {kp: 15.512537859159705, kd: 1.0606582507810318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03344663173539693, phi_a_st: -0.2012339616259585, dphi_b: -0.025757991219549203, dphi_k_st: 0.07142282968965345, dphi_k_sw: -0.015566415279211094, dphi_a_st: -0.00039314359463459014, bias: -0.45647475260898895}
      inter_leg: {phi_t_st: -0.03190481800620659, phi_il: -0.00927495660782821, phi_k_st: 0.07777659187872063, phi_k_sw: -0.1825291239960572, phi_a_st: 0.0566260875801828, dphi_il: -0.18597020370930534, bias: 0.5356020253698048}
      stance_knee: {phi_k_st: -0.0006547936002494364, dphi_k_st: 0.08835140471748072, bias: 0.0813142208253371}
      swing_knee: {phi_k_sw: 0.042503365391278, dphi_k_sw: 0.0261546959047328, bias: -0.13085970192710258}
      stance_ankle: {phi_b: -0.04692551103226737, phi_k_st: 0.021814573996858228, phi_a_st: 0.04133448826433638, phi_a_sw: 0.1200752489207035, dphi_t_st: -0.08199866721561361, dphi_il: 0.0001319749571401256, dphi_k_st: 0.03665259894162827, dphi_a_st: 0.015921139065061, dphi_a_sw: -0.012340764535138148, bias: -0.5746884723281809}
      swing_ankle: {phi_a_sw: -0.07943917580554323, dphi_a_sw: -0.08131630076626965, bias: 0.07033596086148962}
      hip_adduction: {phi_a_st: 0.19286672592583065, dphi_a_st: 0.04862191878402447, phi_roll: -0.009206644933302763, phi_yaw: -0.111121407792501, phi_add: 0.10965476896131787, dphi_roll: 0.1482346352902203, dphi_yaw: 0.0684592664936821, dphi_add: -0.13332851661374828, bias: 0.24435767676714854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978969059780086, inter_leg: 0.9635387496636424, stance_knee: 1.0558665921068695, swing_knee: 0.8498856786811377, stance_ankle: 1.0547310670953505, swing_ankle: 0.9786739289820158, hip_adduction: 0.9737323933991828}
    pd_gains:
      upper_body: {kp: 36.8611498412149, kd: 1.140941070177329}
      inter_leg: {kp: 28.066173244037824, kd: 0.19786100785818955}
      stance_knee: {kp: 39.64078670238298, kd: 1.2973912779029058}
      swing_knee: {kp: 2.7778359961830446, kd: 0.08320693216321898}
      stance_ankle: {kp: 34.45435912137776, kd: 0.3724217562637614}
      swing_ankle: {kp: 6.79398692703889, kd: 0.4516064760792268}
      hip_adduction: {kp: 15.506532501914506, kd: 1.031602437936857}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044438975480886336, phi_a_st: -0.2185837586590637, dphi_b: -0.010495914057976502, dphi_k_st: 0.07563859656298809, dphi_k_sw: -0.03826227798862585, dphi_a_st: 0.0182562365621103, bias: -0.4673840975564196}
      inter_leg: {phi_t_st: -0.047408998587306905, phi_il: 0.008346716780265271, phi_k_st: 0.04917677020859766, phi_k_sw: -0.21227022592904055, phi_a_st: 0.061156248161521064, dphi_il: -0.20588040441287545, bias: 0.5413180490859507}
      stance_knee: {phi_k_st: -0.027453565569508186, dphi_k_st: 0.09876086527175289, bias: 0.08281251393085849}
      swing_knee: {phi_k_sw: 0.0733811088090445, dphi_k_sw: 0.0187284616612824, bias: -0.12978390737421958}
      stance_ankle: {phi_b: -0.038605661226505765, phi_k_st: 0.01133396245940024, phi_a_st: 0.029408044396450644, phi_a_sw: 0.12602286002594182, dphi_t_st: -0.05213716725641793, dphi_il: -0.010492163520612222, dphi_k_st: 0.03380021540528837, dphi_a_st: -0.012403709658253232, dphi_a_sw: -0.0024219638546756524, bias: -0.5619716904022243}
      swing_ankle: {phi_a_sw: 0.0391039333644473, dphi_a_sw: -0.08236057928843227, bias: 0.08125347080105941}
      hip_adduction: {phi_a_st: 0.1638376015939636, dphi_a_st: 0.028711136818698434, phi_roll: -0.005973965922425582, phi_yaw: -0.08623605845386126, phi_add: 0.11294615424244947, dphi_roll: 0.12283078085141921, dphi_yaw: 0.020406008953969042, dphi_add: -0.09725419722583975, bias: 0.24720446284631517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9537172429507821, inter_leg: 1.0080376622891927, stance_knee: 1.0597989900873623, swing_knee: 0.8683331035067553, stance_ankle: 1.0268600313290615, swing_ankle: 0.9579061329329743, hip_adduction: 1.0040865274562447}
    pd_gains:
      upper_body: {kp: 36.93756410883141, kd: 1.0996448948942235}
      inter_leg: {kp: 28.047533046787237, kd: 0.18276965777323964}
      stance_knee: {kp: 39.666531797072004, kd: 1.2713960160547213}
      swing_knee: {kp: 2.7498732793211604, kd: 0.07753959903401814}
      stance_ankle: {kp: 34.465331144181285, kd: 0.35315357068809455}
      swing_ankle: {kp: 6.810130122536739, kd: 0.4637689810734005}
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
      upper_body: {phi_b: 0.035770373257139484, phi_a_st: -0.17755591085194797, dphi_b: -0.05391499444467197, dphi_k_st: 0.06897090190583953, dphi_k_sw: -0.032420861070143546, dphi_a_st: 0.0160115985418237, bias: -0.4507527297260709}
      inter_leg: {phi_t_st: -0.03094898996821382, phi_il: -0.014254566697582897, phi_k_st: 0.03530033172610644, phi_k_sw: -0.20532681864676933, phi_a_st: 0.04912722777391714, dphi_il: -0.20931509217501773, bias: 0.5410547082884184}
      stance_knee: {phi_k_st: -0.024634195498542892, dphi_k_st: 0.10707073969316266, bias: 0.07704574790961698}
      swing_knee: {phi_k_sw: 0.06649903053500704, dphi_k_sw: 0.040300607114922664, bias: -0.12315487806541595}
      stance_ankle: {phi_b: -0.07999546165073237, phi_k_st: 0.02409650555269586, phi_a_st: 0.05484575886789355, phi_a_sw: 0.12781638602749346, dphi_t_st: -0.06137436121462237, dphi_il: -0.01020832111331806, dphi_k_st: 0.03928268737296126, dphi_a_st: 0.01221401217713929, dphi_a_sw: 0.012224186176206742, bias: -0.5675297839133837}
      swing_ankle: {phi_a_sw: -0.07620782893196454, dphi_a_sw: -0.07939911917528174, bias: 0.0551135611692903}
      hip_adduction: {phi_a_st: 0.20738796546223048, dphi_a_st: 0.05018431827323302, phi_roll: -0.03460767561477613, phi_yaw: -0.0938298245612977, phi_add: 0.08103537876424445, dphi_roll: 0.14636826773663272, dphi_yaw: 0.024244745491501442, dphi_add: -0.11345175483988493, bias: 0.252042176344931}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373383022305024, inter_leg: 0.9785099392177635, stance_knee: 1.0427783063550986, swing_knee: 0.8452917410377253, stance_ankle: 1.0164131594018946, swing_ankle: 0.9671356533745056, hip_adduction: 1.0219380079318827}
    pd_gains:
      upper_body: {kp: 36.87737933888296, kd: 1.1335506776679}
      inter_leg: {kp: 28.066551498901198, kd: 0.21582089531723045}
      stance_knee: {kp: 39.642333355154584, kd: 1.2947754292961327}
      swing_knee: {kp: 2.757438189449114, kd: 0.08494782910217685}
      stance_ankle: {kp: 34.460289865578616, kd: 0.36342626822278595}
      swing_ankle: {kp: 6.806512397032991, kd: 0.46175308816691857}
      hip_adduction: {kp: 15.532758592074922, kd: 1.029894379036986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054790218891083035, phi_a_st: -0.1991492507323476, dphi_b: -0.024538502508788845, dphi_k_st: 0.09337811591602524, dphi_k_sw: -0.018138225162170306, dphi_a_st: 0.011993461824830368, bias: -0.45922868642478254}
      inter_leg: {phi_t_st: -0.02879541225483984, phi_il: 0.04109853168040582, phi_k_st: 0.05659070342510654, phi_k_sw: -0.20440098983076188, phi_a_st: 0.05461525925150502, dphi_il: -0.2024411497125333, bias: 0.5294844395645083}
      stance_knee: {phi_k_st: -0.01315334735809085, dphi_k_st: 0.06387881732934536, bias: 0.0639714334411957}
      swing_knee: {phi_k_sw: 0.07674344615905981, dphi_k_sw: 0.03767805583394419, bias: -0.16082057475863848}
      stance_ankle: {phi_b: -0.04738486433074464, phi_k_st: 0.0161839649374654, phi_a_st: 0.05472862745894805, phi_a_sw: 0.1220878298353779, dphi_t_st: -0.053004959089228115, dphi_il: -0.012602246473290503, dphi_k_st: 0.02131502321126775, dphi_a_st: -0.0029457583368080907, dphi_a_sw: 0.008517482029877808, bias: -0.5569321459532942}
      swing_ankle: {phi_a_sw: 0.02964859895984657, dphi_a_sw: -0.10761072466508852, bias: 0.08044238942526705}
      hip_adduction: {phi_a_st: 0.1692312655318138, dphi_a_st: 0.016943667264553493, phi_roll: 0.04065669938296933, phi_yaw: -0.10326393109150452, phi_add: 0.11369995327133167, dphi_roll: 0.15485900197981126, dphi_yaw: 0.028829955971833337, dphi_add: -0.11402611977808728, bias: 0.24571444998339528}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531031043550975, inter_leg: 0.9740143626877742, stance_knee: 1.0400570740927493, swing_knee: 0.863755984289828, stance_ankle: 1.0543028218921942, swing_ankle: 0.9565734638862349, hip_adduction: 0.9772966951647938}
    pd_gains:
      upper_body: {kp: 36.899554449588635, kd: 1.1429231375491762}
      inter_leg: {kp: 28.043712528307896, kd: 0.21101427136976644}
      stance_knee: {kp: 39.65817898694146, kd: 1.3160550969673317}
      swing_knee: {kp: 2.737959330853671, kd: 0.08134938696658257}
      stance_ankle: {kp: 34.47056496357631, kd: 0.39209728021787665}
      swing_ankle: {kp: 6.763785689460328, kd: 0.45768251065038784}
      hip_adduction: {kp: 15.530945251774405, kd: 1.052435493114566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.028528105275063536, phi_a_st: -0.20155259378048287, dphi_b: -0.04722560985952648, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.028973776373133947, dphi_a_st: 0.014998469426510556, bias: -0.47311401094545846}
      inter_leg: {phi_t_st: -0.024314463893635133, phi_il: -0.011830705856175293, phi_k_st: 0.06760675095836245, phi_k_sw: -0.20744166939502132, phi_a_st: 0.06671782893676752, dphi_il: -0.1985500570894153, bias: 0.5466116170984788}
      stance_knee: {phi_k_st: -0.019955835747239255, dphi_k_st: 0.08417511518494286, bias: 0.09055296521484985}
      swing_knee: {phi_k_sw: 0.07573657264449296, dphi_k_sw: 0.005903481302614655, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.055708713480131206, phi_k_st: 0.014943865789808898, phi_a_st: 0.034560873662688424, phi_a_sw: 0.09230006101235151, dphi_t_st: -0.07306509230474321, dphi_il: -0.017283187590544993, dphi_k_st: 0.026217912880600196, dphi_a_st: -0.00149035673365145, dphi_a_sw: 0.0062261342944021705, bias: -0.5327427337548417}
      swing_ankle: {phi_a_sw: -0.08086744543823612, dphi_a_sw: -0.0813661425288059, bias: 0.06460691465001749}
      hip_adduction: {phi_a_st: 0.1514040458389307, dphi_a_st: 0.039498204561192456, phi_roll: -0.025418475210659416, phi_yaw: -0.10037055700699292, phi_add: 0.09370476042826809, dphi_roll: 0.14997897616424943, dphi_yaw: 0.02164184426783772, dphi_add: -0.11719812783252992, bias: 0.22537122554790098}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311440724039685, inter_leg: 1.0203445985328063, stance_knee: 1.058832152907733, swing_knee: 0.8663330289776721, stance_ankle: 1.0435751899758547, swing_ankle: 1.0069651910075874, hip_adduction: 0.963795694816527}
    pd_gains:
      upper_body: {kp: 36.90736949464924, kd: 1.1060986523126441}
      inter_leg: {kp: 28.04714443235477, kd: 0.1822597762613346}
      stance_knee: {kp: 39.649010203604554, kd: 1.281841800795982}
      swing_knee: {kp: 2.7362369189819837, kd: 0.0904318790036903}
      stance_ankle: {kp: 34.449159811437646, kd: 0.36208190999309064}
      swing_ankle: {kp: 6.7970589169369635, kd: 0.4540865957037506}
      hip_adduction: {kp: 15.511781576723074, kd: 1.0255656891322602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0580173395493436, phi_a_st: -0.2013910570729725, dphi_b: -0.01942055165384462, dphi_k_st: 0.059669824490465255, dphi_k_sw: -0.01832585980124303, dphi_a_st: 0.02291646771819091, bias: -0.45176379644216935}
      inter_leg: {phi_t_st: -0.016095676060727485, phi_il: 0.00727726195481752, phi_k_st: 0.04786446166548897, phi_k_sw: -0.1718069828873959, phi_a_st: 0.06057135809616202, dphi_il: -0.21875339215362474, bias: 0.5291884154554081}
      stance_knee: {phi_k_st: -0.007242504192308823, dphi_k_st: 0.07931761039822009, bias: 0.09607927603359862}
      swing_knee: {phi_k_sw: 0.07985498533039957, dphi_k_sw: 0.039913245454973656, bias: -0.11919004162455031}
      stance_ankle: {phi_b: -0.052200399879916246, phi_k_st: 0.015368616551335049, phi_a_st: 0.032777588171984104, phi_a_sw: 0.11876145681906393, dphi_t_st: -0.07867844077598107, dphi_il: -0.006276757610744051, dphi_k_st: 0.016585496498434243, dphi_a_st: -0.003876175658606133, dphi_a_sw: 0.00047808979412881925, bias: -0.5860480460367891}
      swing_ankle: {phi_a_sw: -0.020069789916043725, dphi_a_sw: -0.0651175168898258, bias: 0.06796831927718425}
      hip_adduction: {phi_a_st: 0.21664543007963802, dphi_a_st: 0.051949489754790995, phi_roll: -0.011108029802116733, phi_yaw: -0.11189108062460748, phi_add: 0.10027729839380245, dphi_roll: 0.15056142056658245, dphi_yaw: 0.05882679394466897, dphi_add: -0.08285109496023661, bias: 0.2680058443181321}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8990454521401732, inter_leg: 0.9546245220617944, stance_knee: 1.0667401750600516, swing_knee: 0.8527302350795815, stance_ankle: 1.0588380205537498, swing_ankle: 0.9601851233003982, hip_adduction: 0.9732058703973431}
    pd_gains:
      upper_body: {kp: 36.93516871825689, kd: 1.137458037963679}
      inter_leg: {kp: 28.06806542920389, kd: 0.18622397189374673}
      stance_knee: {kp: 39.64599155199923, kd: 1.2498731727718495}
      swing_knee: {kp: 2.749184890482655, kd: 0.09156203666274652}
      stance_ankle: {kp: 34.44767505848717, kd: 0.38459931744180187}
      swing_ankle: {kp: 6.800605801946195, kd: 0.4579559868887647}
      hip_adduction: {kp: 15.495626936544056, kd: 1.0250224767729879}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0339288866785921, phi_a_st: -0.17598342256354838, dphi_b: -0.010734055317573012, dphi_k_st: 0.07342224329448299, dphi_k_sw: -0.04532841896548789, dphi_a_st: 0.009757525519778229, bias: -0.4652083209896827}
      inter_leg: {phi_t_st: -0.045519686311543885, phi_il: 0.008191867684556738, phi_k_st: 0.04725720581356618, phi_k_sw: -0.21954380050512423, phi_a_st: 0.05045080692845569, dphi_il: -0.2014573041785353, bias: 0.5352772255411389}
      stance_knee: {phi_k_st: -0.03017130512279641, dphi_k_st: 0.08164515007896617, bias: 0.06400009402083817}
      swing_knee: {phi_k_sw: 0.08580137932315923, dphi_k_sw: 0.005063646709163902, bias: -0.13259720952787432}
      stance_ankle: {phi_b: -0.05548557550659959, phi_k_st: 0.041080608772478606, phi_a_st: 0.03761204826093918, phi_a_sw: 0.11583845303213072, dphi_t_st: -0.08504117573673223, dphi_il: -0.017890473612456968, dphi_k_st: 0.031271943183712556, dphi_a_st: -0.017203448773396437, dphi_a_sw: -0.0014820428235126984, bias: -0.576643208108711}
      swing_ankle: {phi_a_sw: -0.03399207045189816, dphi_a_sw: -0.0905247755989043, bias: 0.06408345716298086}
      hip_adduction: {phi_a_st: 0.1613350627837481, dphi_a_st: 0.03470738419210562, phi_roll: 0.03906189567225216, phi_yaw: -0.0973032264601407, phi_add: 0.10729313689600119, dphi_roll: 0.130171133471149, dphi_yaw: 0.012606955303516788, dphi_add: -0.10560533477253273, bias: 0.22645121783355038}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214679598183407, inter_leg: 0.9805584085477276, stance_knee: 0.9912602258889567, swing_knee: 0.8338065033385096, stance_ankle: 1.0626613185442477, swing_ankle: 0.9610904071748682, hip_adduction: 0.9588789210801684}
    pd_gains:
      upper_body: {kp: 36.898785852013845, kd: 1.1279253767550521}
      inter_leg: {kp: 28.066272847606594, kd: 0.21689390573104408}
      stance_knee: {kp: 39.639527824093726, kd: 1.3170580559596532}
      swing_knee: {kp: 2.7352120037386585, kd: 0.06724709503620295}
      stance_ankle: {kp: 34.460324590783685, kd: 0.361475153926546}
      swing_ankle: {kp: 6.763552878650134, kd: 0.45878797581095593}
      hip_adduction: {kp: 15.540798739733273, kd: 1.04626727849595}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04287144416716396, phi_a_st: -0.19951767149160285, dphi_b: -0.02984112010145095, dphi_k_st: 0.06639900171633553, dphi_k_sw: -0.0451542323852326, dphi_a_st: 0.0017423985553174596, bias: -0.4692301416832705}
      inter_leg: {phi_t_st: -0.03926991816869508, phi_il: -0.0219158901020657, phi_k_st: 0.06563541835505783, phi_k_sw: -0.18858190708835348, phi_a_st: 0.05099879250314228, dphi_il: -0.17334780024969823, bias: 0.5363507525669051}
      stance_knee: {phi_k_st: -0.015528277781868563, dphi_k_st: 0.0908888089746024, bias: 0.08640433232572255}
      swing_knee: {phi_k_sw: 0.08325735957900397, dphi_k_sw: 0.005410991227947141, bias: -0.12016014996287656}
      stance_ankle: {phi_b: -0.024746194667111948, phi_k_st: 0.002909156649465578, phi_a_st: 0.03170518582256286, phi_a_sw: 0.10239476672816467, dphi_t_st: -0.0765458941669543, dphi_il: -0.01546193927798312, dphi_k_st: 0.022141325715578017, dphi_a_st: 0.0003074460341207265, dphi_a_sw: 0.005367361748945141, bias: -0.5427481581743269}
      swing_ankle: {phi_a_sw: 0.04355456106306276, dphi_a_sw: -0.08384939953401514, bias: 0.08589779837767249}
      hip_adduction: {phi_a_st: 0.17832555747070034, dphi_a_st: 0.012850651207249464, phi_roll: 0.019750870037294397, phi_yaw: -0.10572562042145243, phi_add: 0.08715517198751964, dphi_roll: 0.12733536739478882, dphi_yaw: 0.019323171210220355, dphi_add: -0.12022712046299257, bias: 0.24924944754901796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9474043548926468, inter_leg: 0.9778951397524859, stance_knee: 0.9978075503550126, swing_knee: 0.8367058461350828, stance_ankle: 1.0491611693989986, swing_ankle: 0.9699794230162593, hip_adduction: 0.9630669960313234}
    pd_gains:
      upper_body: {kp: 36.86399617141043, kd: 1.0926884869136642}
      inter_leg: {kp: 28.057579706446248, kd: 0.19799331455747143}
      stance_knee: {kp: 39.63974064182757, kd: 1.2839798048852737}
      swing_knee: {kp: 2.7331414821779223, kd: 0.07436473256923892}
      stance_ankle: {kp: 34.46236542707661, kd: 0.3801681248779027}
      swing_ankle: {kp: 6.781824262457706, kd: 0.4704906370932703}
      hip_adduction: {kp: 15.527215436965346, kd: 1.0361277169136813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053009521007941526, phi_a_st: -0.20771399231828863, dphi_b: -0.04403116635187467, dphi_k_st: 0.06037186139765633, dphi_k_sw: -0.05636244033669095, dphi_a_st: 0.005075710845558771, bias: -0.48156729714249286}
      inter_leg: {phi_t_st: -0.03912480208617394, phi_il: 0.0016126236067131685, phi_k_st: 0.07857927359290849, phi_k_sw: -0.20196270901296887, phi_a_st: 0.07468266125824943, dphi_il: -0.18284583583101297, bias: 0.5410056684613311}
      stance_knee: {phi_k_st: -0.022535551124362296, dphi_k_st: 0.08586213494919236, bias: 0.06655175193454077}
      swing_knee: {phi_k_sw: 0.08124838358497896, dphi_k_sw: 0.021221359736831327, bias: -0.1424962026045857}
      stance_ankle: {phi_b: -0.03155762891548517, phi_k_st: 0.017402238910664412, phi_a_st: 0.043461653701664806, phi_a_sw: 0.09079776265392321, dphi_t_st: -0.08747256931195932, dphi_il: -0.02514045015482885, dphi_k_st: 0.015597490254003588, dphi_a_st: -0.0297328940820546, dphi_a_sw: 0.001545304809959562, bias: -0.5486756026818662}
      swing_ankle: {phi_a_sw: 0.028495692609687227, dphi_a_sw: -0.1007908735826527, bias: 0.08216032625246462}
      hip_adduction: {phi_a_st: 0.15162981535605874, dphi_a_st: 0.007868774945587874, phi_roll: -0.007587707438290229, phi_yaw: -0.11174299829826631, phi_add: 0.09171885222084881, dphi_roll: 0.15055546859588154, dphi_yaw: 0.02300413289873697, dphi_add: -0.11455973693964382, bias: 0.23319472323773582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357059446962058, inter_leg: 0.9724962876059335, stance_knee: 0.9849048939296289, swing_knee: 0.8546107343219292, stance_ankle: 1.048356014600387, swing_ankle: 0.9542131044584986, hip_adduction: 0.9613362662572138}
    pd_gains:
      upper_body: {kp: 36.90427278916315, kd: 1.132413333063022}
      inter_leg: {kp: 28.092285002570346, kd: 0.19731100185335984}
      stance_knee: {kp: 39.66627136716608, kd: 1.2830984378151609}
      swing_knee: {kp: 2.7385760882031693, kd: 0.08129461462502134}
      stance_ankle: {kp: 34.48015038038274, kd: 0.3853017048744825}
      swing_ankle: {kp: 6.793345348582794, kd: 0.4474842068000746}
      hip_adduction: {kp: 15.53455599171998, kd: 1.0437734250725845}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0370266031854987, phi_a_st: -0.19721047430253144, dphi_b: -0.037032161805840645, dphi_k_st: 0.04868938857799688, dphi_k_sw: -0.03824357903659767, dphi_a_st: 0.009000396777683165, bias: -0.4646159300342951}
      inter_leg: {phi_t_st: -0.035405591975954255, phi_il: -0.023823762987419575, phi_k_st: 0.062447690411793814, phi_k_sw: -0.182310759926565, phi_a_st: 0.0524322987663696, dphi_il: -0.17934520654387476, bias: 0.5216814931725778}
      stance_knee: {phi_k_st: -0.01656653990109394, dphi_k_st: 0.09050888558111332, bias: 0.09117219569235002}
      swing_knee: {phi_k_sw: 0.07319059201619085, dphi_k_sw: 0.03480973217237555, bias: -0.11884436505086575}
      stance_ankle: {phi_b: -0.023610126258043332, phi_k_st: 0.022173998704091927, phi_a_st: 0.054950335012266385, phi_a_sw: 0.10038074710595418, dphi_t_st: -0.07200951070064573, dphi_il: -0.005802841365288108, dphi_k_st: 0.024513223308701034, dphi_a_st: -0.0032244207880551727, dphi_a_sw: 0.006525690101819526, bias: -0.5297665836555595}
      swing_ankle: {phi_a_sw: -0.057819034658157485, dphi_a_sw: -0.08848023102199551, bias: 0.08594247481635299}
      hip_adduction: {phi_a_st: 0.1650988048254696, dphi_a_st: 0.024067229906133344, phi_roll: 0.00026108486982390905, phi_yaw: -0.10467189401485288, phi_add: 0.09233638939847331, dphi_roll: 0.14864169590819148, dphi_yaw: 0.018297520905060996, dphi_add: -0.11926064803316704, bias: 0.2232930565293938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942459317807222, inter_leg: 0.9782609300414947, stance_knee: 0.993814596788869, swing_knee: 0.8230282067720436, stance_ankle: 1.061710535792923, swing_ankle: 0.9896900480622759, hip_adduction: 0.9725788815287006}
    pd_gains:
      upper_body: {kp: 36.87275729642623, kd: 1.1229021981864762}
      inter_leg: {kp: 28.082317906370413, kd: 0.20670107673709082}
      stance_knee: {kp: 39.64671835913484, kd: 1.3231544852242287}
      swing_knee: {kp: 2.778114854542959, kd: 0.0855063993926777}
      stance_ankle: {kp: 34.45382406560867, kd: 0.35972511627118453}
      swing_ankle: {kp: 6.801109473393971, kd: 0.46517511346756285}
      hip_adduction: {kp: 15.531259964942894, kd: 1.0363638348067066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.038421064832149306, phi_a_st: -0.19934863324409668, dphi_b: -0.025730312947972678, dphi_k_st: 0.0619091450052069, dphi_k_sw: -0.042883804507155926, dphi_a_st: -0.001290977904455779, bias: -0.4746781007414747}
      inter_leg: {phi_t_st: -0.03987426273934733, phi_il: -0.01628925331074417, phi_k_st: 0.08494735856670335, phi_k_sw: -0.20226498853174177, phi_a_st: 0.07378171606077648, dphi_il: -0.17741678945324696, bias: 0.5312956480918508}
      stance_knee: {phi_k_st: -0.023232088543685074, dphi_k_st: 0.10021038128150322, bias: 0.07847208922368812}
      swing_knee: {phi_k_sw: 0.07889243360956352, dphi_k_sw: 0.003486971450921153, bias: -0.12469443151755567}
      stance_ankle: {phi_b: -0.02767702875160424, phi_k_st: 0.04548655955012535, phi_a_st: 0.04453705430344349, phi_a_sw: 0.08139954443439841, dphi_t_st: -0.05457766189830466, dphi_il: -0.016682217493417147, dphi_k_st: 0.01820075541570902, dphi_a_st: -0.0029851510318194057, dphi_a_sw: -0.012847421683907607, bias: -0.5580552100354982}
      swing_ankle: {phi_a_sw: 0.04250408852347572, dphi_a_sw: -0.08592520540377477, bias: 0.08305398262901444}
      hip_adduction: {phi_a_st: 0.15739362426495423, dphi_a_st: 0.0528422246693922, phi_roll: -0.0007103800937461888, phi_yaw: -0.11393778865251056, phi_add: 0.08657867277630202, dphi_roll: 0.15456984953916322, dphi_yaw: 0.020869782324324175, dphi_add: -0.12594595514623919, bias: 0.2404996286656831}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8902210248271724, inter_leg: 0.9792096291363718, stance_knee: 1.0203051819908802, swing_knee: 0.8448388974092725, stance_ankle: 1.056565863537087, swing_ankle: 0.9585602491492985, hip_adduction: 0.971065578359487}
    pd_gains:
      upper_body: {kp: 36.913174495436195, kd: 1.1329635562061835}
      inter_leg: {kp: 28.061188908334984, kd: 0.21092862668772142}
      stance_knee: {kp: 39.63412182854019, kd: 1.3138374745723234}
      swing_knee: {kp: 2.732681380081283, kd: 0.07498111306004183}
      stance_ankle: {kp: 34.44952599201186, kd: 0.3913748340808866}
      swing_ankle: {kp: 6.796918157706845, kd: 0.4257628844142587}
      hip_adduction: {kp: 15.528042923824668, kd: 1.0370339438606588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047947562943727984, phi_a_st: -0.21911332220745683, dphi_b: -0.041794239386282815, dphi_k_st: 0.03861388191997543, dphi_k_sw: -0.051687668263435536, dphi_a_st: 0.004841691495824401, bias: -0.45404557599812856}
      inter_leg: {phi_t_st: -0.05801970026504906, phi_il: 0.006253659082264084, phi_k_st: 0.056685517737047414, phi_k_sw: -0.2016281667011196, phi_a_st: 0.0724238797608999, dphi_il: -0.20412552265395767, bias: 0.5188498461267168}
      stance_knee: {phi_k_st: -0.01575924232549091, dphi_k_st: 0.12221074227472445, bias: 0.07999290161683209}
      swing_knee: {phi_k_sw: 0.08033605287513379, dphi_k_sw: 0.05653226359519815, bias: -0.13170793662499664}
      stance_ankle: {phi_b: -0.0535883198410073, phi_k_st: -0.01660873741791323, phi_a_st: 0.04412249460693574, phi_a_sw: 0.12519738909225464, dphi_t_st: -0.05285175900984496, dphi_il: -0.0051074041090075975, dphi_k_st: 0.049951751170362824, dphi_a_st: -0.020278735903167897, dphi_a_sw: -0.006615422259368853, bias: -0.5736352235225012}
      swing_ankle: {phi_a_sw: -0.03261281286879423, dphi_a_sw: -0.08700656545232721, bias: 0.11156954172249647}
      hip_adduction: {phi_a_st: 0.16049200619695597, dphi_a_st: 0.05343381166587352, phi_roll: 0.01028308226947399, phi_yaw: -0.09238715952851066, phi_add: 0.08575050379579202, dphi_roll: 0.16050702284569687, dphi_yaw: 0.01671952721872968, dphi_add: -0.13569567205714053, bias: 0.24487990794314207}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385284271976754, inter_leg: 1.008800445790175, stance_knee: 1.0400570740927493, swing_knee: 0.8604341083427133, stance_ankle: 1.036736983909, swing_ankle: 0.9565734638862349, hip_adduction: 0.9655886373710975}
    pd_gains:
      upper_body: {kp: 36.8713138215908, kd: 1.1429231375491762}
      inter_leg: {kp: 28.053538434542407, kd: 0.21101427136976644}
      stance_knee: {kp: 39.647390066730736, kd: 1.3160550969673317}
      swing_knee: {kp: 2.738749131168829, kd: 0.07785649355646831}
      stance_ankle: {kp: 34.44676478103367, kd: 0.39209728021787665}
      swing_ankle: {kp: 6.787851183722521, kd: 0.4568265552151528}
      hip_adduction: {kp: 15.549512241672836, kd: 1.052435493114566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05289592653906124, phi_a_st: -0.20155259378048287, dphi_b: -0.029617300511532885, dphi_k_st: 0.059605918447218645, dphi_k_sw: -0.028973776373133947, dphi_a_st: 0.018340911059465583, bias: -0.4683972383799366}
      inter_leg: {phi_t_st: -0.02624074547806205, phi_il: 0.017269802167428867, phi_k_st: 0.06760675095836245, phi_k_sw: -0.17921274612613822, phi_a_st: 0.050392935931662164, dphi_il: -0.2107602700139865, bias: 0.5417548866848197}
      stance_knee: {phi_k_st: -0.01866125751055019, dphi_k_st: 0.08087883798994651, bias: 0.08007120887020172}
      swing_knee: {phi_k_sw: 0.08096592374927228, dphi_k_sw: 0.031204685976830394, bias: -0.1268533395742009}
      stance_ankle: {phi_b: -0.057449197745918584, phi_k_st: 0.002379627394671898, phi_a_st: 0.04310391283653308, phi_a_sw: 0.11814983930181656, dphi_t_st: -0.08128671987732083, dphi_il: -0.01481338925071839, dphi_k_st: 0.016619422749047305, dphi_a_st: -0.00149035673365145, dphi_a_sw: 0.013061681682627224, bias: -0.5327427337548417}
      swing_ankle: {phi_a_sw: 0.027770012898007103, dphi_a_sw: -0.07904316853478013, bias: 0.0765913120432562}
      hip_adduction: {phi_a_st: 0.21377426161351962, dphi_a_st: 0.0065458039254786965, phi_roll: 0.0014079393319564515, phi_yaw: -0.10037055700699292, phi_add: 0.08781712698170677, dphi_roll: 0.149457769087377, dphi_yaw: 0.02182910361392349, dphi_add: -0.0875284336269002, bias: 0.26498469756031756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420349802780161, inter_leg: 0.9714390511865633, stance_knee: 1.032721235669592, swing_knee: 0.8464055667477378, stance_ankle: 1.0632341638280305, swing_ankle: 0.9521213745432248, hip_adduction: 0.9793503436387286}
    pd_gains:
      upper_body: {kp: 36.86852494090624, kd: 1.1302515255622618}
      inter_leg: {kp: 28.044065441544067, kd: 0.2137784850986341}
      stance_knee: {kp: 39.639278028597545, kd: 1.3174280243190597}
      swing_knee: {kp: 2.7414438108882915, kd: 0.08170233342619457}
      stance_ankle: {kp: 34.445348751449856, kd: 0.3659078044668664}
      swing_ankle: {kp: 6.806648432400497, kd: 0.45288394667224263}
      hip_adduction: {kp: 15.546131780905833, kd: 1.0294175122148272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03170679664981863, phi_a_st: -0.18889510130021434, dphi_b: -0.036471576693613283, dphi_k_st: 0.055075627204594635, dphi_k_sw: -0.01926274674405747, dphi_a_st: 0.004993936265188507, bias: -0.4687091071428977}
      inter_leg: {phi_t_st: -0.027853030959719246, phi_il: -0.008945360945475378, phi_k_st: 0.0554862315606693, phi_k_sw: -0.20447522212380478, phi_a_st: 0.04942320625535414, dphi_il: -0.2046642990860566, bias: 0.5451230020226934}
      stance_knee: {phi_k_st: -0.00720965817122604, dphi_k_st: 0.08842111933727334, bias: 0.08806849627385756}
      swing_knee: {phi_k_sw: 0.0753456860771215, dphi_k_sw: 0.004503507705468664, bias: -0.12102259152490506}
      stance_ankle: {phi_b: -0.04398777940833437, phi_k_st: 0.017869232666752347, phi_a_st: 0.04924558300035042, phi_a_sw: 0.12953119286674955, dphi_t_st: -0.05481086334365147, dphi_il: -0.013031678328172844, dphi_k_st: 0.042412576297872956, dphi_a_st: -0.01114857438750133, dphi_a_sw: 0.008630711554484444, bias: -0.5720249789566352}
      swing_ankle: {phi_a_sw: 0.02533786586898369, dphi_a_sw: -0.10603665354096814, bias: 0.10269125997353416}
      hip_adduction: {phi_a_st: 0.179166396740803, dphi_a_st: 0.006739971378037181, phi_roll: -0.013856133026574652, phi_yaw: -0.0987283646705822, phi_add: 0.11146774952907795, dphi_roll: 0.1372916290528507, dphi_yaw: 0.028830866743638377, dphi_add: -0.11952352055500721, bias: 0.2458140571364674}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341983374870806, inter_leg: 0.9588233787199771, stance_knee: 0.9934876321512464, swing_knee: 0.8720316185005877, stance_ankle: 1.0261019779677634, swing_ankle: 0.9750150035442537, hip_adduction: 1.0034089584450923}
    pd_gains:
      upper_body: {kp: 36.8713138215908, kd: 1.1144432400811763}
      inter_leg: {kp: 28.046219957926628, kd: 0.18591128205352123}
      stance_knee: {kp: 39.65072972296952, kd: 1.2715150274885798}
      swing_knee: {kp: 2.7513697290495114, kd: 0.07955030778922731}
      stance_ankle: {kp: 34.4721224133342, kd: 0.39209728021787665}
      swing_ankle: {kp: 6.763785689460328, kd: 0.44696687009299413}
      hip_adduction: {kp: 15.518117885407534, kd: 1.0434660537734683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05332048211776747, phi_a_st: -0.20155259378048287, dphi_b: -0.024182878745244957, dphi_k_st: 0.08005129780144267, dphi_k_sw: -0.034149824219910876, dphi_a_st: 0.019182893887149933, bias: -0.46801001424737393}
      inter_leg: {phi_t_st: -0.04941690769916205, phi_il: -0.014093276037019717, phi_k_st: 0.04103704415102874, phi_k_sw: -0.21754811874505914, phi_a_st: 0.0566888448620917, dphi_il: -0.20695649312035405, bias: 0.5554119164105205}
      stance_knee: {phi_k_st: -0.010301996631185816, dphi_k_st: 0.08417511518494286, bias: 0.0738141497360035}
      swing_knee: {phi_k_sw: 0.09300938976844897, dphi_k_sw: 0.039657566418019985, bias: -0.1406114733700551}
      stance_ankle: {phi_b: -0.07810501974060073, phi_k_st: 0.03287955481933211, phi_a_st: 0.05473538843635705, phi_a_sw: 0.12527694125833663, dphi_t_st: -0.0588456058036484, dphi_il: -0.012877346640166607, dphi_k_st: 0.022284964921711243, dphi_a_st: -0.01367250021274491, dphi_a_sw: 0.008293485315696653, bias: -0.5358103342201377}
      swing_ankle: {phi_a_sw: -0.013997407214373618, dphi_a_sw: -0.08505891863945647, bias: 0.09388533787957587}
      hip_adduction: {phi_a_st: 0.1514040458389307, dphi_a_st: 0.0005951625684746536, phi_roll: 0.014799037117273975, phi_yaw: -0.12376824080611216, phi_add: 0.07765639962293437, dphi_roll: 0.11408937574615245, dphi_yaw: 0.05316087363732622, dphi_add: -0.11561796334039699, bias: 0.2326516847084322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233769928645592, inter_leg: 1.0177520803166888, stance_knee: 1.038906306045738, swing_knee: 0.8496835488213648, stance_ankle: 1.0299529450710068, swing_ankle: 0.9567076808966025, hip_adduction: 0.9640801100976218}
    pd_gains:
      upper_body: {kp: 36.899639463127606, kd: 1.1036229760851015}
      inter_leg: {kp: 28.054139939646543, kd: 0.21404163499514725}
      stance_knee: {kp: 39.66141353273304, kd: 1.2852419798784358}
      swing_knee: {kp: 2.735855252455149, kd: 0.08109789286626073}
      stance_ankle: {kp: 34.45974263842146, kd: 0.3497041585480836}
      swing_ankle: {kp: 6.795116458644484, kd: 0.4573977973650369}
      hip_adduction: {kp: 15.494407008600778, kd: 1.0318347787235629}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039320952228426326, phi_a_st: -0.21311054076546532, dphi_b: -0.02581526807979885, dphi_k_st: 0.0484105051100709, dphi_k_sw: -0.03283332652841778, dphi_a_st: 0.01865615203429674, bias: -0.48594629222349767}
      inter_leg: {phi_t_st: -0.02010786948791599, phi_il: 0.03781717455905584, phi_k_st: 0.06584198000290076, phi_k_sw: -0.19770058033192087, phi_a_st: 0.0733416999832252, dphi_il: -0.20781083625750799, bias: 0.5253426867485769}
      stance_knee: {phi_k_st: -0.022031738301044705, dphi_k_st: 0.0772757882245042, bias: 0.09838744027420011}
      swing_knee: {phi_k_sw: 0.07808155673329871, dphi_k_sw: 0.03633727388608572, bias: -0.11870474671107555}
      stance_ankle: {phi_b: -0.031556396385517084, phi_k_st: 0.0113595343226442, phi_a_st: 0.05601070699550007, phi_a_sw: 0.1170726780013765, dphi_t_st: -0.06401551511443977, dphi_il: -0.009779314895824977, dphi_k_st: 0.021719715829665528, dphi_a_st: 0.009670647914234198, dphi_a_sw: 0.007165734624296275, bias: -0.5275458214063792}
      swing_ankle: {phi_a_sw: 0.0033924077949577473, dphi_a_sw: -0.07524210450870028, bias: 0.06797996270657568}
      hip_adduction: {phi_a_st: 0.1963983027296047, dphi_a_st: 0.030399604761806837, phi_roll: -0.011293172828431997, phi_yaw: -0.09891543668776237, phi_add: 0.10698021481518351, dphi_roll: 0.15642082041455466, dphi_yaw: 0.02528469801200723, dphi_add: -0.11830047366338958, bias: 0.24225956367622387}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9305557307736124, inter_leg: 0.9678223635614597, stance_knee: 0.9820167706464645, swing_knee: 0.8394630555191279, stance_ankle: 1.0414669912041985, swing_ankle: 0.9732618960988673, hip_adduction: 0.9720295478887319}
    pd_gains:
      upper_body: {kp: 36.85803983169049, kd: 1.126305830306831}
      inter_leg: {kp: 28.065628696975676, kd: 0.2091501589899932}
      stance_knee: {kp: 39.65788304966822, kd: 1.3104783158065336}
      swing_knee: {kp: 2.7295790980368784, kd: 0.07665884996976075}
      stance_ankle: {kp: 34.47028564544369, kd: 0.35929521868285813}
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
      upper_body: {phi_b: 0.04407972779043501, phi_a_st: -0.1899186105459904, dphi_b: -0.012114037155757075, dphi_k_st: 0.057537156564872606, dphi_k_sw: -0.05562531037534622, dphi_a_st: 0.004425824696534351, bias: -0.4688189248642088}
      inter_leg: {phi_t_st: -0.046249726281470165, phi_il: -0.01607811334877314, phi_k_st: 0.06275262168451318, phi_k_sw: -0.17859791099927572, phi_a_st: 0.05004905988802238, dphi_il: -0.1962857923024832, bias: 0.5363801332908019}
      stance_knee: {phi_k_st: -0.007924763488852208, dphi_k_st: 0.08438674900312396, bias: 0.07912919925115691}
      swing_knee: {phi_k_sw: 0.07163634768937983, dphi_k_sw: 0.033699316450440074, bias: -0.1528125543109698}
      stance_ankle: {phi_b: -0.018396283461750346, phi_k_st: 0.03023469139931098, phi_a_st: 0.0619065224269144, phi_a_sw: 0.10021840402487923, dphi_t_st: -0.07032884968063426, dphi_il: -0.012995528185627055, dphi_k_st: 0.03677196199613908, dphi_a_st: -0.005465309222499864, dphi_a_sw: -0.011389373465189204, bias: -0.5497437978600699}
      swing_ankle: {phi_a_sw: 0.034447197709726735, dphi_a_sw: -0.09174822029651768, bias: 0.10297952998901407}
      hip_adduction: {phi_a_st: 0.17351175531438498, dphi_a_st: 0.04086015362252257, phi_roll: -0.017116337330587483, phi_yaw: -0.09814596247871571, phi_add: 0.09711085858829871, dphi_roll: 0.12139881543836838, dphi_yaw: 0.0064960029470882055, dphi_add: -0.12682875577902605, bias: 0.21931773271720367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9035784575418788, inter_leg: 0.9619563016179817, stance_knee: 0.9934876321512464, swing_knee: 0.8452211700854486, stance_ankle: 1.05583951633742, swing_ankle: 0.9750150035442537, hip_adduction: 0.9722744673326003}
    pd_gains:
      upper_body: {kp: 36.93722112444336, kd: 1.1404191559149945}
      inter_leg: {kp: 28.0662451439361, kd: 0.20051839235601732}
      stance_knee: {kp: 39.6515973790586, kd: 1.3160550969673317}
      swing_knee: {kp: 2.739142446983134, kd: 0.07955030778922731}
      stance_ankle: {kp: 34.451213499771036, kd: 0.37757728614183456}
      swing_ankle: {kp: 6.763785689460328, kd: 0.45890596754635893}
      hip_adduction: {kp: 15.500982566941952, kd: 1.0434660537734683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03676084976713976, phi_a_st: -0.17988854814787833, dphi_b: -0.024182878745244957, dphi_k_st: 0.07115389686620452, dphi_k_sw: -0.042061961820500836, dphi_a_st: 0.009376802682665839, bias: -0.46300747935142733}
      inter_leg: {phi_t_st: -0.045678667779387803, phi_il: 0.0007439111464902674, phi_k_st: 0.04673492742106478, phi_k_sw: -0.21025600114824827, phi_a_st: 0.05620603005797932, dphi_il: -0.1831255504206196, bias: 0.5289075360251461}
      stance_knee: {phi_k_st: -0.028795022244405014, dphi_k_st: 0.08417511518494286, bias: 0.0738141497360035}
      swing_knee: {phi_k_sw: 0.08005862316978601, dphi_k_sw: 0.005903481302614655, bias: -0.1406114733700551}
      stance_ankle: {phi_b: -0.03739209155852959, phi_k_st: 0.03932594015360503, phi_a_st: 0.05473538843635705, phi_a_sw: 0.11633790452873381, dphi_t_st: -0.08397634356514382, dphi_il: -0.012877346640166607, dphi_k_st: 0.022284964921711243, dphi_a_st: 0.0014412643458292934, dphi_a_sw: -0.010941858730477295, bias: -0.5358103342201377}
      swing_ankle: {phi_a_sw: -0.02985162478930948, dphi_a_sw: -0.08505891863945647, bias: 0.09388533787957587}
      hip_adduction: {phi_a_st: 0.1514040458389307, dphi_a_st: 0.0005951625684746536, phi_roll: 0.03405706266213995, phi_yaw: -0.09698558820228394, phi_add: 0.09128795952194176, dphi_roll: 0.12390680438004412, dphi_yaw: 0.010771410288999318, dphi_add: -0.09722981447335251, bias: 0.22236650062885646}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9531031043550975, inter_leg: 0.9730746955352223, stance_knee: 1.0007642748808696, swing_knee: 0.863755984289828, stance_ankle: 1.0555897687497344, swing_ankle: 0.9746169597570221, hip_adduction: 0.9894284455457102}
    pd_gains:
      upper_body: {kp: 36.86994837300264, kd: 1.1010711528803954}
      inter_leg: {kp: 28.069393577362582, kd: 0.19946406627191776}
      stance_knee: {kp: 39.640646981832624, kd: 1.3233038677148479}
      swing_knee: {kp: 2.743496790510195, kd: 0.07334129099850242}
      stance_ankle: {kp: 34.46804213924254, kd: 0.38317248462297887}
      swing_ankle: {kp: 6.79957613488724, kd: 0.46439664258667623}
      hip_adduction: {kp: 15.530945251774405, kd: 1.034506899502193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.039486424938200294, phi_a_st: -0.20252570996756522, dphi_b: -0.022580903823523422, dphi_k_st: 0.07439950431414316, dphi_k_sw: -0.047633609007511, dphi_a_st: 0.014998469426510556, bias: -0.47311401094545846}
      inter_leg: {phi_t_st: -0.03431398522968112, phi_il: -0.018783092438743536, phi_k_st: 0.08189278959931844, phi_k_sw: -0.19326715324721505, phi_a_st: 0.07221128051131903, dphi_il: -0.21158017046297764, bias: 0.5332931919289293}
      stance_knee: {phi_k_st: -0.021546591371823874, dphi_k_st: 0.08600628725197959, bias: 0.08697783281521672}
      swing_knee: {phi_k_sw: 0.08459516182470353, dphi_k_sw: 0.009005756853285488, bias: -0.12292659802351075}
      stance_ankle: {phi_b: -0.055708713480131206, phi_k_st: 0.0392289927933892, phi_a_st: 0.034560873662688424, phi_a_sw: 0.10758669820916686, dphi_t_st: -0.07306509230474321, dphi_il: -0.017283187590544993, dphi_k_st: 0.026217912880600196, dphi_a_st: 0.0011693857354294654, dphi_a_sw: 0.0062261342944021705, bias: -0.5657727636466471}
      swing_ankle: {phi_a_sw: 0.027843851089526177, dphi_a_sw: -0.0813661425288059, bias: 0.1027202032779422}
      hip_adduction: {phi_a_st: 0.2068344900628594, dphi_a_st: 0.039498204561192456, phi_roll: -0.025418475210659416, phi_yaw: -0.10163196628548303, phi_add: 0.10398570454435663, dphi_roll: 0.14997239437401594, dphi_yaw: 0.01702763615477497, dphi_add: -0.11719812783252992, bias: 0.22537122554790098}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9254946083648846, inter_leg: 0.9724962876059335, stance_knee: 1.0084678816757775, swing_knee: 0.8546107343219292, stance_ankle: 1.0458925169727094, swing_ankle: 0.951976852256028, hip_adduction: 0.9613362662572138}
    pd_gains:
      upper_body: {kp: 36.89706478983467, kd: 1.132090808457815}
      inter_leg: {kp: 28.061245030949294, kd: 0.19899953709959295}
      stance_knee: {kp: 39.627327336771934, kd: 1.2830984378151609}
      swing_knee: {kp: 2.7382762429713363, kd: 0.0727786507703023}
      stance_ankle: {kp: 34.48015038038274, kd: 0.35679260832775306}
      swing_ankle: {kp: 6.811222899083141, kd: 0.4547845152010707}
      hip_adduction: {kp: 15.53455599171998, kd: 1.0437734250725845}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048971451199096926, phi_a_st: -0.19735471100905427, dphi_b: -0.03167827269352386, dphi_k_st: 0.04868938857799688, dphi_k_sw: -0.04024659929420879, dphi_a_st: 0.009000396777683165, bias: -0.4646159300342951}
      inter_leg: {phi_t_st: -0.023823294142899, phi_il: 0.004369409043075976, phi_k_st: 0.062447690411793814, phi_k_sw: -0.16871236448930968, phi_a_st: 0.0524322987663696, dphi_il: -0.20334020515296913, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.01656653990109394, dphi_k_st: 0.09050888558111332, bias: 0.09117219569235002}
      swing_knee: {phi_k_sw: 0.07309373614337378, dphi_k_sw: 0.03480973217237555, bias: -0.1340721057977575}
      stance_ankle: {phi_b: -0.023610126258043332, phi_k_st: 0.007034582450729069, phi_a_st: 0.0684592826063596, phi_a_sw: 0.10038074710595418, dphi_t_st: -0.04062449469611838, dphi_il: -0.013259637118635937, dphi_k_st: 0.047895946910194165, dphi_a_st: -0.021117257235298958, dphi_a_sw: -0.008391211769616928, bias: -0.5462135640353764}
      swing_ankle: {phi_a_sw: 0.04035258703084551, dphi_a_sw: -0.06433541365928476, bias: 0.08594247481635299}
      hip_adduction: {phi_a_st: 0.15447927617964316, dphi_a_st: 0.03404924250692209, phi_roll: 0.0505514198537584, phi_yaw: -0.09126072874749523, phi_add: 0.11032037690772326, dphi_roll: 0.10648853889648746, dphi_yaw: 0.022629967521954633, dphi_add: -0.12814508259174623, bias: 0.24352129681085777}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8956004038777096, inter_leg: 1.0184524708009108, stance_knee: 1.0379454649911741, swing_knee: 0.8444982048028933, stance_ankle: 1.0396664785204919, swing_ankle: 0.9501965712439352, hip_adduction: 0.9721669769124952}
    pd_gains:
      upper_body: {kp: 36.896577791583425, kd: 1.1076300205725629}
      inter_leg: {kp: 28.06470483895506, kd: 0.21547176078230235}
      stance_knee: {kp: 39.59700599437484, kd: 1.289950323159112}
      swing_knee: {kp: 2.732483274725544, kd: 0.10402312361521107}
      stance_ankle: {kp: 34.45706058149347, kd: 0.3791995385092179}
      swing_ankle: {kp: 6.793478421060729, kd: 0.44763743526792793}
      hip_adduction: {kp: 15.536713576660944, kd: 1.036747444110729}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03600414176812097, phi_a_st: -0.21461335993388958, dphi_b: -0.023475713155306912, dphi_k_st: 0.051241203020142075, dphi_k_sw: -0.028699707004686183, dphi_a_st: 0.023288296289733338, bias: -0.4823367169555203}
      inter_leg: {phi_t_st: -0.03585905903028806, phi_il: 0.03370927726414643, phi_k_st: 0.06890313259571265, phi_k_sw: -0.2017558068532881, phi_a_st: 0.0701871232728723, dphi_il: -0.20058489385187409, bias: 0.5204526231690794}
      stance_knee: {phi_k_st: -0.03325472570272956, dphi_k_st: 0.11796030179589787, bias: 0.084256280015324}
      swing_knee: {phi_k_sw: 0.08163552957259249, dphi_k_sw: 0.0348976121023893, bias: -0.13329383731256994}
      stance_ankle: {phi_b: -0.05575910521302312, phi_k_st: 0.009088833536914028, phi_a_st: 0.06222765017754099, phi_a_sw: 0.12347519566194762, dphi_t_st: -0.06496753935907218, dphi_il: -0.022240115625762863, dphi_k_st: 0.02164013661578303, dphi_a_st: -0.0024155987832282784, dphi_a_sw: 0.002810894448896624, bias: -0.5936651640741797}
      swing_ankle: {phi_a_sw: -0.048385632959719795, dphi_a_sw: -0.08566479817845159, bias: 0.06600449621870647}
      hip_adduction: {phi_a_st: 0.15688474232129962, dphi_a_st: 0.023314765198921394, phi_roll: -0.012982571577894743, phi_yaw: -0.11579504008506696, phi_add: 0.09196164675149224, dphi_roll: 0.16558891711132134, dphi_yaw: 0.0235324985749222, dphi_add: -0.12288021954220647, bias: 0.2338022828086282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406450736554518, inter_leg: 1.0053046268072052, stance_knee: 1.0225774091982844, swing_knee: 0.860074248313312, stance_ankle: 1.037391941794454, swing_ankle: 0.9649120715746319, hip_adduction: 0.9804091576966354}
    pd_gains:
      upper_body: {kp: 36.8552363024596, kd: 1.09962598077451}
      inter_leg: {kp: 28.05761669315298, kd: 0.2114995832968682}
      stance_knee: {kp: 39.650260326025446, kd: 1.2862043631877855}
      swing_knee: {kp: 2.734346412785509, kd: 0.07996965298224909}
      stance_ankle: {kp: 34.4524202636042, kd: 0.3602276725163395}
      swing_ankle: {kp: 6.776865925396247, kd: 0.4473799092082465}
      hip_adduction: {kp: 15.528554732033859, kd: 1.0244119661504152}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030518493092726157, phi_a_st: -0.20508467996463678, dphi_b: -0.025921993638610735, dphi_k_st: 0.07335877422849858, dphi_k_sw: -0.04079321463697363, dphi_a_st: 0.04456350568882481, bias: -0.4667115877984848}
      inter_leg: {phi_t_st: -0.01775881901968766, phi_il: -0.0004196722160450541, phi_k_st: 0.06277287425616257, phi_k_sw: -0.18012594808688762, phi_a_st: 0.08386250199071928, dphi_il: -0.18627076031337766, bias: 0.5282944602930931}
      stance_knee: {phi_k_st: -0.011738167263956448, dphi_k_st: 0.0971223376812834, bias: 0.05734578127818904}
      swing_knee: {phi_k_sw: 0.08013505225171348, dphi_k_sw: 0.0026534474947115224, bias: -0.11789858173964063}
      stance_ankle: {phi_b: -0.038891148358827454, phi_k_st: 0.03411483385670807, phi_a_st: 0.06332752255383962, phi_a_sw: 0.11101770985180244, dphi_t_st: -0.05822425444999356, dphi_il: -0.01655691550138446, dphi_k_st: 0.015272605524335093, dphi_a_st: -0.02855010045444973, dphi_a_sw: 0.006765057680280614, bias: -0.5380026464000649}
      swing_ankle: {phi_a_sw: 0.0470111546028273, dphi_a_sw: -0.10104651687939496, bias: 0.0776157888557541}
      hip_adduction: {phi_a_st: 0.15174701685524408, dphi_a_st: 0.01472024162026196, phi_roll: 0.0017899147518134042, phi_yaw: -0.1058511475568966, phi_add: 0.09595759818151448, dphi_roll: 0.15747861043443562, dphi_yaw: 0.04337675882638051, dphi_add: -0.13638112877890315, bias: 0.22146924515992028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9006603440220504, inter_leg: 1.0089960397495639, stance_knee: 1.0685109432334432, swing_knee: 0.8695131988837098, stance_ankle: 1.0409529712742116, swing_ankle: 0.9490956407235215, hip_adduction: 0.9775353460411651}
    pd_gains:
      upper_body: {kp: 36.93667501449835, kd: 1.1356982688098856}
      inter_leg: {kp: 28.065867961724038, kd: 0.20189838382177439}
      stance_knee: {kp: 39.65413741927258, kd: 1.2631626239986842}
      swing_knee: {kp: 2.7460587442822275, kd: 0.0829546530093606}
      stance_ankle: {kp: 34.45086563807038, kd: 0.36078439314271776}
      swing_ankle: {kp: 6.768198410516064, kd: 0.4588958626844166}
      hip_adduction: {kp: 15.530787629525495, kd: 1.0347359085219483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.030354077841099756, phi_a_st: -0.17288289879677027, dphi_b: -0.020408199176689266, dphi_k_st: 0.055935177922447815, dphi_k_sw: -0.0405369905428547, dphi_a_st: 0.01711294243551734, bias: -0.4598208691413595}
      inter_leg: {phi_t_st: -0.03492044968300433, phi_il: -0.002477038949831197, phi_k_st: 0.0470901006901615, phi_k_sw: -0.20411000855499434, phi_a_st: 0.08757359845808291, dphi_il: -0.20028322057934708, bias: 0.5235483663492101}
      stance_knee: {phi_k_st: -0.02768049843223689, dphi_k_st: 0.10212651883170686, bias: 0.08385892531422821}
      swing_knee: {phi_k_sw: 0.07320342979291888, dphi_k_sw: 0.010910096062577621, bias: -0.12388705490742713}
      stance_ankle: {phi_b: -0.05324708331931598, phi_k_st: 0.03780203481527406, phi_a_st: 0.053311323091311966, phi_a_sw: 0.11505825195591851, dphi_t_st: -0.08882365742406237, dphi_il: -0.017466706350937278, dphi_k_st: 0.004539211916626028, dphi_a_st: -0.02615472597611681, dphi_a_sw: 0.0004921740111998082, bias: -0.5462655259916533}
      swing_ankle: {phi_a_sw: -0.031108953283028217, dphi_a_sw: -0.1000511682202982, bias: 0.06746218991532262}
      hip_adduction: {phi_a_st: 0.154809757237095, dphi_a_st: 0.03911670091096872, phi_roll: 0.03050342127196178, phi_yaw: -0.10877279085577368, phi_add: 0.10860440185995567, dphi_roll: 0.12153700542054248, dphi_yaw: 0.007047250834833062, dphi_add: -0.1255559909969613, bias: 0.24726838730656298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309885982743329, inter_leg: 0.9779372625735797, stance_knee: 1.0538992497793103, swing_knee: 0.8166950452788061, stance_ankle: 1.0421638259644066, swing_ankle: 0.983373384164665, hip_adduction: 0.9599489972528598}
    pd_gains:
      upper_body: {kp: 36.86208138973608, kd: 1.1275088502362016}
      inter_leg: {kp: 28.045742503783863, kd: 0.21013246606156843}
      stance_knee: {kp: 39.64569849653721, kd: 1.2892795307486495}
      swing_knee: {kp: 2.7753021938931517, kd: 0.08946975793942152}
      stance_ankle: {kp: 34.45689289009596, kd: 0.3544774374592758}
      swing_ankle: {kp: 6.806974011336786, kd: 0.44943349448847336}
      hip_adduction: {kp: 15.542994537571444, kd: 1.0355910274713083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05331121480029632, phi_a_st: -0.2145782208727075, dphi_b: -0.03167827269352386, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.029243759131453828, dphi_a_st: 1.1091687511601868e-05, bias: -0.457822918220781}
      inter_leg: {phi_t_st: -0.019508000534270792, phi_il: -0.015329065466882178, phi_k_st: 0.0523793826293377, phi_k_sw: -0.17444135463815558, phi_a_st: 0.05091527972266914, dphi_il: -0.21189533294241142, bias: 0.5304771187862857}
      stance_knee: {phi_k_st: -0.007526046478063774, dphi_k_st: 0.09773386201247432, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.08287082561664535, dphi_k_sw: 0.019731791088841315, bias: -0.12712541457825915}
      stance_ankle: {phi_b: -0.05576871460419617, phi_k_st: 0.014241001329580253, phi_a_st: 0.036126800824380724, phi_a_sw: 0.1220506874195821, dphi_t_st: -0.05412403346397512, dphi_il: -0.003770995737021634, dphi_k_st: -0.007968079954442079, dphi_a_st: -0.00787278789957515, dphi_a_sw: -0.004109443993531922, bias: -0.5612608542980614}
      swing_ankle: {phi_a_sw: 0.03771392723850382, dphi_a_sw: -0.07315056594357155, bias: 0.08599529850342817}
      hip_adduction: {phi_a_st: 0.21535776184656938, dphi_a_st: 0.051139125201808015, phi_roll: -0.006669743862013582, phi_yaw: -0.11918462995541187, phi_add: 0.1149471863792246, dphi_roll: 0.1555939274385177, dphi_yaw: 0.025961518578112137, dphi_add: -0.12814508259174623, bias: 0.23907123332870328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287553147112619, inter_leg: 0.9708677851974858, stance_knee: 1.069407204538329, swing_knee: 0.8441733794469855, stance_ankle: 1.0556095062067063, swing_ankle: 0.9792310541464423, hip_adduction: 1.017019138225191}
    pd_gains:
      upper_body: {kp: 36.942367346954114, kd: 1.1344214037867542}
      inter_leg: {kp: 28.06977628259261, kd: 0.2173082812868019}
      stance_knee: {kp: 39.64436698588991, kd: 1.2863660502396344}
      swing_knee: {kp: 2.73756682836095, kd: 0.06900010525982458}
      stance_ankle: {kp: 34.487595695861074, kd: 0.3734460098772401}
      swing_ankle: {kp: 6.820997334555753, kd: 0.4460194683736862}
      hip_adduction: {kp: 15.543734459601131, kd: 1.0554017441939747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042265703388937884, phi_a_st: -0.18671454950629734, dphi_b: -0.03246064710783936, dphi_k_st: 0.05208747781128599, dphi_k_sw: -0.0427536944616072, dphi_a_st: 0.010781839512971254, bias: -0.4616355874434902}
      inter_leg: {phi_t_st: -0.03652252442366049, phi_il: 0.00941104678178412, phi_k_st: 0.06217072458727884, phi_k_sw: -0.2019265655934258, phi_a_st: 0.04446617898925223, dphi_il: -0.18081258404070577, bias: 0.5281590861537278}
      stance_knee: {phi_k_st: -0.018319883420124982, dphi_k_st: 0.09038513828324393, bias: 0.09362577004338912}
      swing_knee: {phi_k_sw: 0.08104744962445182, dphi_k_sw: 0.010513384582588445, bias: -0.1272495504370428}
      stance_ankle: {phi_b: -0.055203270541973194, phi_k_st: 0.0034139487708001104, phi_a_st: 0.028177835632835616, phi_a_sw: 0.12571755433467335, dphi_t_st: -0.05257229901275642, dphi_il: -0.025216042880670204, dphi_k_st: 0.030206931353624136, dphi_a_st: -0.03596421376319921, dphi_a_sw: -0.002932782012108514, bias: -0.5466425496634052}
      swing_ankle: {phi_a_sw: -0.0488541117072378, dphi_a_sw: -0.0647897297543445, bias: 0.0590403526360168}
      hip_adduction: {phi_a_st: 0.15489155809445068, dphi_a_st: 0.029951470333038133, phi_roll: -0.012836998526030576, phi_yaw: -0.10346857011701786, phi_add: 0.1007708978927222, dphi_roll: 0.13386910054236822, dphi_yaw: 0.006738300640968555, dphi_add: -0.11968616120539034, bias: 0.23525616545765612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201849178731684, inter_leg: 0.9810519507294668, stance_knee: 1.0037753360045747, swing_knee: 0.8465380959289607, stance_ankle: 1.0309957963237093, swing_ankle: 0.9801592892138761, hip_adduction: 1.0092303347849998}
    pd_gains:
      upper_body: {kp: 36.85817853989543, kd: 1.1259081015780819}
      inter_leg: {kp: 28.060432959076202, kd: 0.20275799348687887}
      stance_knee: {kp: 39.621545221046624, kd: 1.2748453645877253}
      swing_knee: {kp: 2.7369289289111443, kd: 0.08605402520376526}
      stance_ankle: {kp: 34.45851563508634, kd: 0.3621209700376325}
      swing_ankle: {kp: 6.806094014968591, kd: 0.4519991582762591}
      hip_adduction: {kp: 15.535341526827088, kd: 1.06359337649276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05526098122122393, phi_a_st: -0.2221088357141137, dphi_b: -0.02085312398025161, dphi_k_st: 0.10025620290991864, dphi_k_sw: -0.042971138932226816, dphi_a_st: 0.019057688855572262, bias: -0.47548114839077166}
      inter_leg: {phi_t_st: -0.03748937206681725, phi_il: 0.028292997405433593, phi_k_st: 0.06191471005156026, phi_k_sw: -0.17214992388703965, phi_a_st: 0.05294826229649766, dphi_il: -0.19534119923266668, bias: 0.529648665783549}
      stance_knee: {phi_k_st: 0.0009952304150190072, dphi_k_st: 0.09399496033686512, bias: 0.07671977287128862}
      swing_knee: {phi_k_sw: 0.08710656863994228, dphi_k_sw: 0.03588720682863867, bias: -0.13476633449451736}
      stance_ankle: {phi_b: -0.05509764160698033, phi_k_st: 0.005442161103826042, phi_a_st: 0.049826855875885055, phi_a_sw: 0.12206733318719795, dphi_t_st: -0.045498948161122495, dphi_il: -0.003729396173330164, dphi_k_st: 0.03201258158037473, dphi_a_st: -0.019205305353689577, dphi_a_sw: -0.008697086171781498, bias: -0.5565981765696242}
      swing_ankle: {phi_a_sw: 0.05198104279163818, dphi_a_sw: -0.09939471505424546, bias: 0.07664675323993933}
      hip_adduction: {phi_a_st: 0.1762145714849956, dphi_a_st: 0.012052292772355267, phi_roll: 0.04984726800343274, phi_yaw: -0.09749378930181886, phi_add: 0.11662275231301479, dphi_roll: 0.1514955081911072, dphi_yaw: 0.02715795626175147, dphi_add: -0.1313051449727994, bias: 0.24008916602261504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201848039373858, inter_leg: 0.9824941719666315, stance_knee: 0.9821117757546151, swing_knee: 0.8593366990668672, stance_ankle: 1.0284997606551305, swing_ankle: 0.9657643978220048, hip_adduction: 0.9536869961560088}
    pd_gains:
      upper_body: {kp: 36.89861022627531, kd: 1.1366209278383996}
      inter_leg: {kp: 28.090410010006018, kd: 0.22565309668065867}
      stance_knee: {kp: 39.642738010385244, kd: 1.286351350633283}
      swing_knee: {kp: 2.7280250725411475, kd: 0.058094286924206796}
      stance_ankle: {kp: 34.48350675346863, kd: 0.3627060665990359}
      swing_ankle: {kp: 6.823576945279502, kd: 0.455854431349516}
      hip_adduction: {kp: 15.523825143827944, kd: 1.0408406380487398}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05092440200136095, phi_a_st: -0.1868010175565094, dphi_b: -0.031657947738644665, dphi_k_st: 0.05204819470010644, dphi_k_sw: -0.046616647912789765, dphi_a_st: 0.015354431188582766, bias: -0.46674347919197323}
      inter_leg: {phi_t_st: -0.032476805350173756, phi_il: 0.03243761386834114, phi_k_st: 0.06212100391700741, phi_k_sw: -0.18458623392486942, phi_a_st: 0.050296357398960066, dphi_il: -0.18078512662383597, bias: 0.5236373113769326}
      stance_knee: {phi_k_st: -0.013387053955117696, dphi_k_st: 0.08307163956544225, bias: 0.09642628040462764}
      swing_knee: {phi_k_sw: 0.07302717734459867, dphi_k_sw: 0.03303458045755367, bias: -0.12387316462536929}
      stance_ankle: {phi_b: -0.027987947188255233, phi_k_st: 0.001711258360956371, phi_a_st: 0.05338422144466606, phi_a_sw: 0.10619031144343652, dphi_t_st: -0.07173838188843878, dphi_il: -0.018420012848463778, dphi_k_st: 0.04345799524576008, dphi_a_st: 0.0005730525520250178, dphi_a_sw: 0.005051104285240627, bias: -0.5337792370043003}
      swing_ankle: {phi_a_sw: -0.05919763871725265, dphi_a_sw: -0.060334489354163516, bias: 0.08794192712101563}
      hip_adduction: {phi_a_st: 0.17112085852262782, dphi_a_st: 0.035385814351642036, phi_roll: -0.006728395120070017, phi_yaw: -0.10447094203168047, phi_add: 0.08930032597664204, dphi_roll: 0.1256435290419253, dphi_yaw: 0.008950298117034091, dphi_add: -0.11537793331927779, bias: 0.2419319434420284}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9455457160027574, inter_leg: 0.9692074866625715, stance_knee: 1.0323102161049709, swing_knee: 0.8511067921344673, stance_ankle: 1.0476371166162108, swing_ankle: 0.9725902914386997, hip_adduction: 0.966268953834823}
    pd_gains:
      upper_body: {kp: 36.86439715203257, kd: 1.102745583686949}
      inter_leg: {kp: 28.04293436837259, kd: 0.20839604885342852}
      stance_knee: {kp: 39.65187670364445, kd: 1.2839745704396262}
      swing_knee: {kp: 2.747858205555318, kd: 0.08382907532180946}
      stance_ankle: {kp: 34.4601597056622, kd: 0.36772920475777}
      swing_ankle: {kp: 6.787301036533001, kd: 0.44506297494846236}
      hip_adduction: {kp: 15.53082041751277, kd: 1.0259080883416642}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02929020242953813, phi_a_st: -0.21526680521914598, dphi_b: -0.03374522526865861, dphi_k_st: 0.07065139678171971, dphi_k_sw: -0.03152278597236794, dphi_a_st: 0.03547486368194767, bias: -0.4804831958119925}
      inter_leg: {phi_t_st: -0.020414455039480525, phi_il: -0.022560055839747437, phi_k_st: 0.05227816899852064, phi_k_sw: -0.1872775274741762, phi_a_st: 0.07548760947093966, dphi_il: -0.1850853578147916, bias: 0.5537383375897007}
      stance_knee: {phi_k_st: -0.034755079376461884, dphi_k_st: 0.11243410696813372, bias: 0.08195209093988694}
      swing_knee: {phi_k_sw: 0.0727224938488916, dphi_k_sw: 0.010043785535484252, bias: -0.11928419400628869}
      stance_ankle: {phi_b: -0.009292791651539647, phi_k_st: 0.020140354340482898, phi_a_st: 0.05012948315382389, phi_a_sw: 0.10331353460704448, dphi_t_st: -0.08067228181316366, dphi_il: -0.03393465067147, dphi_k_st: 0.011697581891310364, dphi_a_st: -0.010501491554903652, dphi_a_sw: -0.000813048910253356, bias: -0.5589846428655958}
      swing_ankle: {phi_a_sw: 0.051573076733985264, dphi_a_sw: -0.08843001039413552, bias: 0.08079659922778962}
      hip_adduction: {phi_a_st: 0.20770858836050055, dphi_a_st: 0.024450429890142948, phi_roll: -0.02116164661558792, phi_yaw: -0.09453476380619749, phi_add: 0.0834014353440249, dphi_roll: 0.13768300495661273, dphi_yaw: 0.02351272417814712, dphi_add: -0.1346314093452158, bias: 0.2254015403915457}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9035784575418788, inter_leg: 0.9866240872339358, stance_knee: 1.0624903359775615, swing_knee: 0.8166950452788061, stance_ankle: 1.05583951633742, swing_ankle: 0.9611435608852624, hip_adduction: 0.9722744673326003}
    pd_gains:
      upper_body: {kp: 36.93722112444336, kd: 1.1374115431565166}
      inter_leg: {kp: 28.0662451439361, kd: 0.1859284337157708}
      stance_knee: {kp: 39.6515973790586, kd: 1.2606486692616587}
      swing_knee: {kp: 2.7382762429713363, kd: 0.08708570839216524}
      stance_ankle: {kp: 34.451213499771036, kd: 0.3662276288726701}
      swing_ankle: {kp: 6.793151121393535, kd: 0.45634928027432464}
      hip_adduction: {kp: 15.500982566941952, kd: 1.0593579322480944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04086801507144409, phi_a_st: -0.17988854814787833, dphi_b: -0.03167827269352386, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.042061961820500836, dphi_a_st: 0.009376802682665839, bias: -0.4873721664371567}
      inter_leg: {phi_t_st: -0.023823294142899, phi_il: 0.006518024269085282, phi_k_st: 0.0721741818021805, phi_k_sw: -0.16871236448930968, phi_a_st: 0.05620603005797932, dphi_il: -0.20334020515296913, bias: 0.5379901198897811}
      stance_knee: {phi_k_st: -0.028795022244405014, dphi_k_st: 0.09273357730014187, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.08005862316978601, dphi_k_sw: 0.007676964177752084, bias: -0.1340721057977575}
      stance_ankle: {phi_b: -0.05270186289980951, phi_k_st: 0.03932594015360503, phi_a_st: 0.0684592826063596, phi_a_sw: 0.11633790452873381, dphi_t_st: -0.08397634356514382, dphi_il: -0.013259637118635937, dphi_k_st: 0.028020134852924036, dphi_a_st: -0.021117257235298958, dphi_a_sw: -0.001069736260980901, bias: -0.5752458912297118}
      swing_ankle: {phi_a_sw: -0.02985162478930948, dphi_a_sw: -0.08097752911396137, bias: 0.07868291792531618}
      hip_adduction: {phi_a_st: 0.15998887998986394, dphi_a_st: 0.009369852921469838, phi_roll: 0.0505514198537584, phi_yaw: -0.09126072874749523, phi_add: 0.11032037690772326, dphi_roll: 0.10648853889648746, dphi_yaw: 0.022629967521954633, dphi_add: -0.09722981447335251, bias: 0.22236650062885646}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311913308913148, inter_leg: 0.9622207917045499, stance_knee: 0.9999942522660923, swing_knee: 0.8300988547066669, stance_ankle: 1.0540117001837626, swing_ankle: 0.9714059922500333, hip_adduction: 0.972587749089766}
    pd_gains:
      upper_body: {kp: 36.867744340001735, kd: 1.1377974692333601}
      inter_leg: {kp: 28.064224895971552, kd: 0.20833914313487095}
      stance_knee: {kp: 39.644294540816944, kd: 1.3265876129702243}
      swing_knee: {kp: 2.7316419418214886, kd: 0.0804751685981704}
      stance_ankle: {kp: 34.45534657083339, kd: 0.3686204473746951}
      swing_ankle: {kp: 6.8168783649613385, kd: 0.45689005117522835}
      hip_adduction: {kp: 15.538481741398849, kd: 1.0482769904320506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03693271143125104, phi_a_st: -0.208278435847064, dphi_b: -0.014858773536290025, dphi_k_st: 0.0551766704756776, dphi_k_sw: -0.05582302191823938, dphi_a_st: 0.004088380983240857, bias: -0.4569163529741057}
      inter_leg: {phi_t_st: -0.0380369507060203, phi_il: -0.021044108590445615, phi_k_st: 0.08498776066146069, phi_k_sw: -0.20028107162317602, phi_a_st: 0.07007577321679499, dphi_il: -0.17577633494940348, bias: 0.5284998123822099}
      stance_knee: {phi_k_st: -0.022241241061349278, dphi_k_st: 0.11082475674464395, bias: 0.08491217244891207}
      swing_knee: {phi_k_sw: 0.08440512908029549, dphi_k_sw: 0.011496831159378364, bias: -0.13209789368703434}
      stance_ankle: {phi_b: -0.05903044467723664, phi_k_st: 0.013938862071563012, phi_a_st: 0.049114598968092234, phi_a_sw: 0.12319868416624793, dphi_t_st: -0.06585044256766702, dphi_il: -0.02005105801325533, dphi_k_st: 0.02093565045282377, dphi_a_st: -0.01520177445395483, dphi_a_sw: 0.004870401571584366, bias: -0.5455139454929504}
      swing_ankle: {phi_a_sw: -0.04827606177393533, dphi_a_sw: -0.0794403874595841, bias: 0.056686117610301234}
      hip_adduction: {phi_a_st: 0.14230264534321546, dphi_a_st: 0.008269531135391518, phi_roll: 0.021706965733238354, phi_yaw: -0.11540555702468996, phi_add: 0.08283777075634424, dphi_roll: 0.15420897834342873, dphi_yaw: 0.014669277217091822, dphi_add: -0.12240777611842961, bias: 0.2259997370829383}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515610629224024, inter_leg: 0.9648038794425231, stance_knee: 0.9740852332238485, swing_knee: 0.8225257674799933, stance_ankle: 1.0466658776223607, swing_ankle: 1.0095182993077096, hip_adduction: 0.9689347051095947}
    pd_gains:
      upper_body: {kp: 36.88827762245697, kd: 1.127195160170393}
      inter_leg: {kp: 28.041291380867207, kd: 0.20698143277371459}
      stance_knee: {kp: 39.665842559033216, kd: 1.2694636727359256}
      swing_knee: {kp: 2.7390452085519623, kd: 0.07766077602868073}
      stance_ankle: {kp: 34.48235601364453, kd: 0.36787320339572105}
      swing_ankle: {kp: 6.805850696566765, kd: 0.4538588309425326}
      hip_adduction: {kp: 15.536338717006283, kd: 1.0651508929437772}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0353487773172824, phi_a_st: -0.22430215312004106, dphi_b: -0.03271927808401593, dphi_k_st: 0.04534487391561594, dphi_k_sw: -0.0471626380372103, dphi_a_st: 0.016152635374829374, bias: -0.47564827037461166}
      inter_leg: {phi_t_st: -0.051750074336043894, phi_il: -0.02128433576003118, phi_k_st: 0.0626439164366352, phi_k_sw: -0.19104074963011267, phi_a_st: 0.0757767714020435, dphi_il: -0.18435173650069941, bias: 0.5497549403898551}
      stance_knee: {phi_k_st: -0.01781796155269816, dphi_k_st: 0.09106081233486336, bias: 0.06805117760889334}
      swing_knee: {phi_k_sw: 0.08287696357822517, dphi_k_sw: 0.02325857871451363, bias: -0.11755331180857556}
      stance_ankle: {phi_b: -0.04722281384476481, phi_k_st: 0.021934951047834893, phi_a_st: 0.0401070897156198, phi_a_sw: 0.10632505691322039, dphi_t_st: -0.03317564161477223, dphi_il: -0.019444763891879012, dphi_k_st: 0.03359679410336839, dphi_a_st: -0.0007229149538906553, dphi_a_sw: -0.002848338836320367, bias: -0.5585796871578333}
      swing_ankle: {phi_a_sw: -0.07976015425557473, dphi_a_sw: -0.08406701719392588, bias: 0.07238941103481233}
      hip_adduction: {phi_a_st: 0.22039271991906978, dphi_a_st: 0.05122411594333445, phi_roll: -0.012837854307179474, phi_yaw: -0.09686333415804387, phi_add: 0.12066358443757512, dphi_roll: 0.1433638269831212, dphi_yaw: 0.023156633421015628, dphi_add: -0.13097336837698648, bias: 0.22915552801967057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9317316954564464, inter_leg: 1.0126230214163359, stance_knee: 0.9841559226219888, swing_knee: 0.8411089021833162, stance_ankle: 1.0428888282058588, swing_ankle: 1.011763465068503, hip_adduction: 0.9568990729980542}
    pd_gains:
      upper_body: {kp: 36.87223530229387, kd: 1.1360190522981897}
      inter_leg: {kp: 28.046743166368817, kd: 0.20450968339691974}
      stance_knee: {kp: 39.645914945132446, kd: 1.2855017069348231}
      swing_knee: {kp: 2.727142129654444, kd: 0.08028672678908008}
      stance_ankle: {kp: 34.4549997908801, kd: 0.3588231372286315}
      swing_ankle: {kp: 6.800535721428831, kd: 0.46026284600124606}
      hip_adduction: {kp: 15.53895342065328, kd: 1.0270851727218346}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06919302959000254, phi_a_st: -0.1895154263286411, dphi_b: -0.022293625650470526, dphi_k_st: 0.06417574321154491, dphi_k_sw: -0.052620152580519663, dphi_a_st: 0.010629910130481764, bias: -0.4575953163149612}
      inter_leg: {phi_t_st: -0.05064251227263665, phi_il: -0.010302067358045109, phi_k_st: 0.05735036006419453, phi_k_sw: -0.1856000352369247, phi_a_st: 0.05228046617253909, dphi_il: -0.20230485798073, bias: 0.5253206762812413}
      stance_knee: {phi_k_st: -0.0030046671492337425, dphi_k_st: 0.08495182638974513, bias: 0.10226448432587665}
      swing_knee: {phi_k_sw: 0.07946370508953762, dphi_k_sw: 0.03827236586180813, bias: -0.12395534348340147}
      stance_ankle: {phi_b: -0.05104416633305222, phi_k_st: 0.03903447642833718, phi_a_st: 0.027999545760143327, phi_a_sw: 0.11559153876741109, dphi_t_st: -0.09784413414530695, dphi_il: -0.012961315243206796, dphi_k_st: 0.031696145485411144, dphi_a_st: -0.003035282636439989, dphi_a_sw: -0.006532387323786144, bias: -0.5452374402526429}
      swing_ankle: {phi_a_sw: 0.035293895169347986, dphi_a_sw: -0.0695716224260808, bias: 0.05940541096765144}
      hip_adduction: {phi_a_st: 0.22066135879068233, dphi_a_st: 0.03834820234780255, phi_roll: -0.006884109998096808, phi_yaw: -0.12319258649990707, phi_add: 0.1142715306726287, dphi_roll: 0.1315030954232727, dphi_yaw: 0.01587354741283785, dphi_add: -0.12760068514723358, bias: 0.2670935171836252}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268345873910481, inter_leg: 0.9703876633102213, stance_knee: 0.9944914754802539, swing_knee: 0.8370686503243788, stance_ankle: 1.0332983531865063, swing_ankle: 0.9849632947566604, hip_adduction: 0.9756916777480596}
    pd_gains:
      upper_body: {kp: 36.866742702046515, kd: 1.1315188058974317}
      inter_leg: {kp: 28.037830770832375, kd: 0.21345731541172805}
      stance_knee: {kp: 39.64899364101455, kd: 1.2791073958000712}
      swing_knee: {kp: 2.7358663163793553, kd: 0.07434777141243233}
      stance_ankle: {kp: 34.4735179651492, kd: 0.35544061498752744}
      swing_ankle: {kp: 6.8147093489637856, kd: 0.45423805297076153}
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
      upper_body: {phi_b: 0.039910989927049716, phi_a_st: -0.21386645446855865, dphi_b: -0.006745151302034093, dphi_k_st: 0.064041783975538, dphi_k_sw: -0.04588603714383197, dphi_a_st: 0.03999453663389618, bias: -0.4745247731458218}
      inter_leg: {phi_t_st: -0.04067089229918848, phi_il: 0.01158673317737733, phi_k_st: 0.05989059091682923, phi_k_sw: -0.19047709640403257, phi_a_st: 0.08404049788220194, dphi_il: -0.1927393398415803, bias: 0.526807806071912}
      stance_knee: {phi_k_st: -0.006750611815819329, dphi_k_st: 0.0906910870509546, bias: 0.056292274086422775}
      swing_knee: {phi_k_sw: 0.07821204465627273, dphi_k_sw: 0.028212534336661495, bias: -0.11513391214441626}
      stance_ankle: {phi_b: -0.02392069618259721, phi_k_st: 0.028619704882661252, phi_a_st: 0.05172534590494516, phi_a_sw: 0.10217495769247434, dphi_t_st: -0.07544209137756736, dphi_il: -0.014480730089789147, dphi_k_st: 0.03777393831039112, dphi_a_st: -0.004609238707067462, dphi_a_sw: 0.010613813292744089, bias: -0.5403041678201909}
      swing_ankle: {phi_a_sw: 0.04933910809044171, dphi_a_sw: -0.08336757321478386, bias: 0.07660193903244474}
      hip_adduction: {phi_a_st: 0.16902781224980826, dphi_a_st: 0.05083141454678771, phi_roll: -0.009273994584370277, phi_yaw: -0.11132493964188689, phi_add: 0.08461341228041869, dphi_roll: 0.16244974237121182, dphi_yaw: 0.05790807448440461, dphi_add: -0.13221349642490793, bias: 0.2234816582018459}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432998503686999, inter_leg: 0.9774122812660575, stance_knee: 1.0507125467087606, swing_knee: 0.8215564255713713, stance_ankle: 1.0572440350864958, swing_ankle: 0.9458774014756612, hip_adduction: 0.9813267335621509}
    pd_gains:
      upper_body: {kp: 36.871713974789486, kd: 1.138497285644473}
      inter_leg: {kp: 28.052123348380935, kd: 0.21461656638641202}
      stance_knee: {kp: 39.6399717004229, kd: 1.316904276178013}
      swing_knee: {kp: 2.728168468900842, kd: 0.0837925996223659}
      stance_ankle: {kp: 34.45676588208467, kd: 0.3913128904912484}
      swing_ankle: {kp: 6.7703149369351125, kd: 0.43906330542004496}
      hip_adduction: {kp: 15.537365411812178, kd: 1.0395136815885195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03970067828343911, phi_a_st: -0.2158225219616808, dphi_b: -0.026285829930765232, dphi_k_st: 0.045850623688518326, dphi_k_sw: -0.01321846656936905, dphi_a_st: -0.002451105055035555, bias: -0.4741731553877936}
      inter_leg: {phi_t_st: -0.026734504580405823, phi_il: -0.011568129607059177, phi_k_st: 0.07680427195075462, phi_k_sw: -0.20947186054864525, phi_a_st: 0.05047004000650745, dphi_il: -0.19318005392691195, bias: 0.5303916232356908}
      stance_knee: {phi_k_st: 0.005698921243509786, dphi_k_st: 0.0983935498709684, bias: 0.08884124934921116}
      swing_knee: {phi_k_sw: 0.07763326990464754, dphi_k_sw: 0.01289876007053928, bias: -0.1257614446115201}
      stance_ankle: {phi_b: -0.045904293891483296, phi_k_st: 0.019524812011063857, phi_a_st: 0.04807145100342133, phi_a_sw: 0.0873172806526499, dphi_t_st: -0.05514278830905164, dphi_il: -0.009341505551784078, dphi_k_st: 0.04821984221612573, dphi_a_st: 0.007431844543648694, dphi_a_sw: 0.015145196874939537, bias: -0.5201259039073924}
      swing_ankle: {phi_a_sw: 0.027385952862454852, dphi_a_sw: -0.08543251793371084, bias: 0.0859924756138901}
      hip_adduction: {phi_a_st: 0.1489530364286841, dphi_a_st: 0.0027593533046423595, phi_roll: -0.003719262291372695, phi_yaw: -0.08836386437403207, phi_add: 0.1108546006538269, dphi_roll: 0.14312720768156562, dphi_yaw: 0.016804760040938838, dphi_add: -0.1281449366238321, bias: 0.2431173739898123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518974304448949, inter_leg: 0.9519946430448459, stance_knee: 1.0472849594556857, swing_knee: 0.8602434630762629, stance_ankle: 1.0489537777817501, swing_ankle: 0.9542131044584986, hip_adduction: 0.9655075507377899}
    pd_gains:
      upper_body: {kp: 36.86835420129525, kd: 1.1039520751604355}
      inter_leg: {kp: 28.0561539271659, kd: 0.19731100185335984}
      stance_knee: {kp: 39.65068893940489, kd: 1.2827324464991523}
      swing_knee: {kp: 2.7385760882031693, kd: 0.07722468206401001}
      stance_ankle: {kp: 34.48446476152795, kd: 0.4010419974426064}
      swing_ankle: {kp: 6.7936530285270225, kd: 0.4547385551977643}
      hip_adduction: {kp: 15.536272087284342, kd: 1.0367796067216828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05170973403207549, phi_a_st: -0.2097060569523687, dphi_b: -0.039779036075096134, dphi_k_st: 0.0591378008140361, dphi_k_sw: -0.032654632533907685, dphi_a_st: 0.004598469950535209, bias: -0.4772570584981924}
      inter_leg: {phi_t_st: -0.02493838273543746, phi_il: -0.023823762987419575, phi_k_st: 0.07135304133378778, phi_k_sw: -0.20427910547403497, phi_a_st: 0.07066211042853075, dphi_il: -0.20742157620683646, bias: 0.5407481310021803}
      stance_knee: {phi_k_st: -0.018003978532612736, dphi_k_st: 0.10999828140094962, bias: 0.06395848211153954}
      swing_knee: {phi_k_sw: 0.07384372990442849, dphi_k_sw: 0.01792049560962649, bias: -0.11780658899256288}
      stance_ankle: {phi_b: -0.031059236768986424, phi_k_st: 0.027517675058744803, phi_a_st: 0.038833143756715975, phi_a_sw: 0.09357665148011193, dphi_t_st: -0.08561205711263067, dphi_il: -0.005802841365288108, dphi_k_st: 0.023272036554672942, dphi_a_st: -0.03623764985443931, dphi_a_sw: 0.009917489334080152, bias: -0.5297665836555595}
      swing_ankle: {phi_a_sw: 0.03224579910662005, dphi_a_sw: -0.09779746036660417, bias: 0.09640669544087135}
      hip_adduction: {phi_a_st: 0.1650988048254696, dphi_a_st: 0.03228113620946546, phi_roll: 0.00026108486982390905, phi_yaw: -0.10384126508244575, phi_add: 0.08995753923385048, dphi_roll: 0.14891062470230645, dphi_yaw: 0.03302638083950979, dphi_add: -0.12059562686487854, bias: 0.2232930565293938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299540222354894, inter_leg: 0.9636807130181088, stance_knee: 1.0299818083167762, swing_knee: 0.869735450724238, stance_ankle: 1.0353792177798296, swing_ankle: 1.0069995965971106, hip_adduction: 0.9655008026949128}
    pd_gains:
      upper_body: {kp: 36.899212654796855, kd: 1.1011085242801917}
      inter_leg: {kp: 28.043919956123407, kd: 0.2135810226719853}
      stance_knee: {kp: 39.641372135433784, kd: 1.294244454533152}
      swing_knee: {kp: 2.7488190978246623, kd: 0.08348198991306553}
      stance_ankle: {kp: 34.44764789366496, kd: 0.3611197908324224}
      swing_ankle: {kp: 6.793205872027283, kd: 0.46134512426519236}
      hip_adduction: {kp: 15.527490802088185, kd: 1.0367021678446742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042036939434246225, phi_a_st: -0.19562851756799046, dphi_b: -0.045178218748409694, dphi_k_st: 0.08035775085988402, dphi_k_sw: -0.03311360225830369, dphi_a_st: 0.01901689668763203, bias: -0.4730219167426313}
      inter_leg: {phi_t_st: -0.042953845286675764, phi_il: -0.007633300885418342, phi_k_st: 0.053469100651696674, phi_k_sw: -0.1974476677184274, phi_a_st: 0.06401333049465163, dphi_il: -0.20314171081105817, bias: 0.5482058926011084}
      stance_knee: {phi_k_st: -0.02515320996413979, dphi_k_st: 0.07572110695611206, bias: 0.07976340081927652}
      swing_knee: {phi_k_sw: 0.06702935596017227, dphi_k_sw: 0.0245426776354049, bias: -0.15359381137180456}
      stance_ankle: {phi_b: -0.05529383565605493, phi_k_st: 0.01161165436892269, phi_a_st: 0.028413695621912507, phi_a_sw: 0.10455969096897512, dphi_t_st: -0.049262710795765496, dphi_il: -0.0196173746869818, dphi_k_st: 0.03766181139574393, dphi_a_st: 0.011469900365148484, dphi_a_sw: -0.0041146482666414306, bias: -0.5725330025560856}
      swing_ankle: {phi_a_sw: -0.0774386752915218, dphi_a_sw: -0.08692077643834885, bias: 0.05877628272618036}
      hip_adduction: {phi_a_st: 0.20898086653639858, dphi_a_st: 0.02882317624770997, phi_roll: -0.020496796136024138, phi_yaw: -0.09001194289907487, phi_add: 0.10878282569580222, dphi_roll: 0.15007273571824448, dphi_yaw: 0.04319536974030438, dphi_add: -0.13210458017935717, bias: 0.2596148379461127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943262154211246, inter_leg: 0.9807829395328226, stance_knee: 1.0387899399209424, swing_knee: 0.8531888404516804, stance_ankle: 1.0234140335463553, swing_ankle: 0.9838852249148733, hip_adduction: 1.0151326738861979}
    pd_gains:
      upper_body: {kp: 36.90000042317149, kd: 1.1200534743471613}
      inter_leg: {kp: 28.05233380790659, kd: 0.21629142856092387}
      stance_knee: {kp: 39.64170978297278, kd: 1.2925957734497233}
      swing_knee: {kp: 2.7557119210261183, kd: 0.08202167246387433}
      stance_ankle: {kp: 34.48638649018109, kd: 0.3858584464430135}
      swing_ankle: {kp: 6.792769622194378, kd: 0.464742953097939}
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
      upper_body: {phi_b: 0.05247484582341038, phi_a_st: -0.18296503158403135, dphi_b: -0.026913508971110542, dphi_k_st: 0.09623800878567233, dphi_k_sw: -0.042707775486399625, dphi_a_st: 0.012885576692087404, bias: -0.46198900353476713}
      inter_leg: {phi_t_st: -0.032254911380187816, phi_il: -0.02233454472671985, phi_k_st: 0.07067028950963058, phi_k_sw: -0.212877764239689, phi_a_st: 0.04274322983536308, dphi_il: -0.20776053196892816, bias: 0.527423715689067}
      stance_knee: {phi_k_st: -0.009582333881147802, dphi_k_st: 0.060396094424451825, bias: 0.09444589276981415}
      swing_knee: {phi_k_sw: 0.07176960607417363, dphi_k_sw: 0.042998961819950374, bias: -0.16069583319917247}
      stance_ankle: {phi_b: -0.049030227302473375, phi_k_st: 0.025219342508479174, phi_a_st: 0.03725722021969104, phi_a_sw: 0.10030947727748357, dphi_t_st: -0.051973753618380525, dphi_il: -0.016571392776213285, dphi_k_st: 0.018156510758977475, dphi_a_st: -0.012018791476567894, dphi_a_sw: 0.001783106787350941, bias: -0.5710329602216672}
      swing_ankle: {phi_a_sw: 0.03866232092695762, dphi_a_sw: -0.10375850002730816, bias: 0.08762796715286852}
      hip_adduction: {phi_a_st: 0.17201862975614327, dphi_a_st: 0.015845939427360574, phi_roll: 0.04678820673051248, phi_yaw: -0.10632450177209642, phi_add: 0.09331633424279573, dphi_roll: 0.1444549644755664, dphi_yaw: 0.024560388506511835, dphi_add: -0.1220016090062902, bias: 0.2508751548654466}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174752162622918, inter_leg: 1.0172607335063677, stance_knee: 1.0298860325856702, swing_knee: 0.8654047785770238, stance_ankle: 1.0210242405119772, swing_ankle: 1.004437809471771, hip_adduction: 0.9703895233595256}
    pd_gains:
      upper_body: {kp: 36.88961955877392, kd: 1.0968507778915624}
      inter_leg: {kp: 28.054805450862272, kd: 0.2052418960323885}
      stance_knee: {kp: 39.67026489378057, kd: 1.280966756206754}
      swing_knee: {kp: 2.750755093000649, kd: 0.08371171675622313}
      stance_ankle: {kp: 34.44565528002581, kd: 0.3620786252669155}
      swing_ankle: {kp: 6.7941255379119, kd: 0.4488593209732994}
      hip_adduction: {kp: 15.503869351176482, kd: 1.045144700706477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043919608098512995, phi_a_st: -0.2146515664323988, dphi_b: -0.029643758783725962, dphi_k_st: 0.05848563250776577, dphi_k_sw: -0.010173962665073404, dphi_a_st: 0.01781852376235822, bias: -0.43757629904305956}
      inter_leg: {phi_t_st: -0.03289006531615712, phi_il: 0.0019650053774734628, phi_k_st: 0.06432982202881908, phi_k_sw: -0.18476373437881227, phi_a_st: 0.05668050484481115, dphi_il: -0.20127533201532985, bias: 0.544990505422263}
      stance_knee: {phi_k_st: -0.014083393300024052, dphi_k_st: 0.08743440065734193, bias: 0.07125372297138187}
      swing_knee: {phi_k_sw: 0.08902901942584099, dphi_k_sw: 0.02923322894470125, bias: -0.11788125362715798}
      stance_ankle: {phi_b: -0.05323013391603468, phi_k_st: 0.023043118431613756, phi_a_st: 0.048566578336066465, phi_a_sw: 0.11734948080714473, dphi_t_st: -0.05827397488160107, dphi_il: -0.033989307493030516, dphi_k_st: 0.022746736459693065, dphi_a_st: -0.0022550088459181612, dphi_a_sw: 0.00021077285451514107, bias: -0.5947816817642668}
      swing_ankle: {phi_a_sw: 0.016502852730907173, dphi_a_sw: -0.0825661746688042, bias: 0.07000522193507949}
      hip_adduction: {phi_a_st: 0.20484752014012356, dphi_a_st: 0.02715256676797528, phi_roll: -0.012462835118966913, phi_yaw: -0.11022070480100742, phi_add: 0.0681195050072409, dphi_roll: 0.15326341498259063, dphi_yaw: 0.05496870047900111, dphi_add: -0.08889010180111463, bias: 0.254240743858346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235674424430795, inter_leg: 0.9756478995551137, stance_knee: 1.0586823960413816, swing_knee: 0.8418231316706908, stance_ankle: 1.0310729721490006, swing_ankle: 0.9814261815540118, hip_adduction: 1.025505428226782}
    pd_gains:
      upper_body: {kp: 36.86653283198354, kd: 1.0997067444402142}
      inter_leg: {kp: 28.070856069271464, kd: 0.20248931181911828}
      stance_knee: {kp: 39.64134640722478, kd: 1.3206071220700664}
      swing_knee: {kp: 2.725959194552906, kd: 0.06569593736612012}
      stance_ankle: {kp: 34.47885283254789, kd: 0.3832839993110245}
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
      upper_body: {phi_b: 0.030952399830353767, phi_a_st: -0.19450934105014772, dphi_b: -0.02894175578352986, dphi_k_st: 0.09654724206209629, dphi_k_sw: -0.03822660513830173, dphi_a_st: 0.018280935533097252, bias: -0.4773047150382273}
      inter_leg: {phi_t_st: -0.033564682569354624, phi_il: -0.019308637428397325, phi_k_st: 0.05443010744683176, phi_k_sw: -0.20609083547824747, phi_a_st: 0.07441731081333772, dphi_il: -0.1899520107435357, bias: 0.5248505591858672}
      stance_knee: {phi_k_st: 0.010905282469416137, dphi_k_st: 0.0602317263175438, bias: 0.0853590155133232}
      swing_knee: {phi_k_sw: 0.08914437101912347, dphi_k_sw: 0.04134180618508488, bias: -0.14297784505896402}
      stance_ankle: {phi_b: -0.03008883969557347, phi_k_st: 0.03945984890694779, phi_a_st: 0.05434449391976436, phi_a_sw: 0.09319612631098231, dphi_t_st: -0.05565764083636876, dphi_il: -0.018988183154229937, dphi_k_st: 0.021659830373876202, dphi_a_st: -0.005291103653299729, dphi_a_sw: -0.008821285716083411, bias: -0.539228876995879}
      swing_ankle: {phi_a_sw: 0.04941011826125168, dphi_a_sw: -0.11017168175124362, bias: 0.07453562880065087}
      hip_adduction: {phi_a_st: 0.170623794907814, dphi_a_st: 0.03315089095408504, phi_roll: 0.02617852493199007, phi_yaw: -0.10529446821837704, phi_add: 0.10816846605316159, dphi_roll: 0.14656371873224372, dphi_yaw: 0.021961467927979372, dphi_add: -0.12860597301149246, bias: 0.23412187521282898}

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

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311530838881306, inter_leg: 0.9735248854067529, stance_knee: 1.045080303529808, swing_knee: 0.8527217848748103, stance_ankle: 1.044635834403397, swing_ankle: 0.9624971519328911, hip_adduction: 0.9814188763304529}
    pd_gains:
      upper_body: {kp: 36.8681343153257, kd: 1.1330133267492517}
      inter_leg: {kp: 28.03796305336792, kd: 0.2114688425081264}
      stance_knee: {kp: 39.64498366328931, kd: 1.3212271074738398}
      swing_knee: {kp: 2.736138524656359, kd: 0.06783759421762073}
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
      upper_body: {phi_b: 0.03174387257336903, phi_a_st: -0.18775406210142873, dphi_b: -0.029849198362745986, dphi_k_st: 0.04814857107367697, dphi_k_sw: -0.031212560247421618, dphi_a_st: 0.010795507865777588, bias: -0.47095597868404604}
      inter_leg: {phi_t_st: -0.03567384988127057, phi_il: -0.006472799156871393, phi_k_st: 0.06101287931891909, phi_k_sw: -0.210850511176943, phi_a_st: 0.04743331868229746, dphi_il: -0.18996872283322283, bias: 0.5265783955730005}
      stance_knee: {phi_k_st: -0.01119853406988744, dphi_k_st: 0.0848556913589658, bias: 0.09116082678370786}
      swing_knee: {phi_k_sw: 0.07415323921172547, dphi_k_sw: 0.03282547770962106, bias: -0.12707582281150923}
      stance_ankle: {phi_b: -0.036999023000872926, phi_k_st: 0.02009012299888161, phi_a_st: 0.05257905531778097, phi_a_sw: 0.09565529749253007, dphi_t_st: -0.06431044407252132, dphi_il: -0.014652778939205044, dphi_k_st: 0.046625049638971745, dphi_a_st: 0.006110678356850706, dphi_a_sw: 0.004212854288809605, bias: -0.5417512747323057}
      swing_ankle: {phi_a_sw: -0.054137429687652575, dphi_a_sw: -0.06348018972416555, bias: 0.08968658517049852}
      hip_adduction: {phi_a_st: 0.17953091680402558, dphi_a_st: 0.014189112098983886, phi_roll: -0.003384413275202362, phi_yaw: -0.10382355293997562, phi_add: 0.09141660383733888, dphi_roll: 0.1509519010074881, dphi_yaw: 0.02221052265838788, dphi_add: -0.12150571835245531, bias: 0.2342945463309461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335290799966001, inter_leg: 0.9539879074025424, stance_knee: 0.9874585928450275, swing_knee: 0.8395759055450555, stance_ankle: 1.0430970507375557, swing_ankle: 0.9814704893312335, hip_adduction: 0.9850752231274518}
    pd_gains:
      upper_body: {kp: 36.859297152078504, kd: 1.128359724138415}
      inter_leg: {kp: 28.075271231925516, kd: 0.21114100365617758}
      stance_knee: {kp: 39.63492548179513, kd: 1.3216557046140065}
      swing_knee: {kp: 2.745687185917904, kd: 0.07593951776757875}
      stance_ankle: {kp: 34.474888417784406, kd: 0.37244336070135525}
      swing_ankle: {kp: 6.7623927559425185, kd: 0.4540627895116581}
      hip_adduction: {kp: 15.532923689182883, kd: 1.038472878660657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03882342964616055, phi_a_st: -0.1925434636849761, dphi_b: -0.024519946866783215, dphi_k_st: 0.05737802068992152, dphi_k_sw: -0.04148247582437427, dphi_a_st: 0.007888306640545538, bias: -0.47530632253188493}
      inter_leg: {phi_t_st: -0.06056625420564561, phi_il: 0.0027905846022749587, phi_k_st: 0.08895197875696628, phi_k_sw: -0.21941512705568525, phi_a_st: 0.05284830189868148, dphi_il: -0.1829322604168862, bias: 0.5387480074153923}
      stance_knee: {phi_k_st: -0.018015628741635002, dphi_k_st: 0.08595985656471823, bias: 0.07684276131537529}
      swing_knee: {phi_k_sw: 0.061196197534491036, dphi_k_sw: 0.005972027739625209, bias: -0.1429612881981232}
      stance_ankle: {phi_b: -0.03999314750888621, phi_k_st: 0.042546989126060225, phi_a_st: 0.041911246674591236, phi_a_sw: 0.080563367253855, dphi_t_st: -0.061669245465423614, dphi_il: -0.013151417337149938, dphi_k_st: 0.02887645008816789, dphi_a_st: -0.0010955888823723802, dphi_a_sw: -0.0020618124567148644, bias: -0.5890843183266576}
      swing_ankle: {phi_a_sw: 0.04197181960219853, dphi_a_sw: -0.08558393493656444, bias: 0.09171387679436575}
      hip_adduction: {phi_a_st: 0.1442161524571236, dphi_a_st: 0.046240943246857534, phi_roll: 0.004985976511049381, phi_yaw: -0.11803359178613006, phi_add: 0.09943397938007742, dphi_roll: 0.14761671109569693, dphi_yaw: 0.019771162478434814, dphi_add: -0.11560390438604727, bias: 0.2221906338561657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8965257270045585, inter_leg: 0.9636797537327974, stance_knee: 1.0672297091978584, swing_knee: 0.8624735501758247, stance_ankle: 1.0535223319903078, swing_ankle: 0.9648356514921126, hip_adduction: 1.007072337709346}
    pd_gains:
      upper_body: {kp: 36.92787512560067, kd: 1.1364626966358111}
      inter_leg: {kp: 28.061774582975296, kd: 0.20349337873548698}
      stance_knee: {kp: 39.64034009870664, kd: 1.2703552184792828}
      swing_knee: {kp: 2.745223786801757, kd: 0.10495352397040018}
      stance_ankle: {kp: 34.451844305670505, kd: 0.36444002239124423}
      swing_ankle: {kp: 6.828289426082957, kd: 0.4504526700337758}
      hip_adduction: {kp: 15.53550860712795, kd: 1.0479966508693395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0492759737113633, phi_a_st: -0.1849784663582675, dphi_b: -0.021937319169280572, dphi_k_st: 0.04814009642467769, dphi_k_sw: -0.027507865975460764, dphi_a_st: 0.008248871539322604, bias: -0.46468896050389397}
      inter_leg: {phi_t_st: -0.046734334945562506, phi_il: 0.0005308158864904501, phi_k_st: 0.05110244809872372, phi_k_sw: -0.19700867987119325, phi_a_st: 0.05249877188836755, dphi_il: -0.19584272240262435, bias: 0.530568562066012}
      stance_knee: {phi_k_st: -0.03180644315430994, dphi_k_st: 0.12564162454137995, bias: 0.07629231780741932}
      swing_knee: {phi_k_sw: 0.07497543335645591, dphi_k_sw: -0.0032518425281138435, bias: -0.13119005842334527}
      stance_ankle: {phi_b: -0.04723741848451963, phi_k_st: 0.011132622056534421, phi_a_st: 0.03682486802111568, phi_a_sw: 0.13279225390556323, dphi_t_st: -0.05707253295957247, dphi_il: -0.02069549437941771, dphi_k_st: 0.028691960578744107, dphi_a_st: -0.025706744403443605, dphi_a_sw: 0.009034870117233256, bias: -0.5963756684681777}
      swing_ankle: {phi_a_sw: -0.05380798503447403, dphi_a_sw: -0.07674170687476053, bias: 0.06690841487464495}
      hip_adduction: {phi_a_st: 0.16702172241153426, dphi_a_st: 0.038279532737576276, phi_roll: 0.036489702863168244, phi_yaw: -0.12139713108866558, phi_add: 0.1119452422309973, dphi_roll: 0.13188605627193237, dphi_yaw: 0.006826803362087513, dphi_add: -0.12816601075626294, bias: 0.22797485193815845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379816346264043, inter_leg: 1.017533987942667, stance_knee: 1.071422735618766, swing_knee: 0.8619677475127184, stance_ankle: 1.0336752512927443, swing_ankle: 0.9963049889317959, hip_adduction: 0.9611226165885705}
    pd_gains:
      upper_body: {kp: 36.911816806229304, kd: 1.1163028559124148}
      inter_leg: {kp: 28.056768078261697, kd: 0.19328343675001686}
      stance_knee: {kp: 39.63850648934836, kd: 1.2801730594426917}
      swing_knee: {kp: 2.7343030141326397, kd: 0.07581170447287489}
      stance_ankle: {kp: 34.44928884125676, kd: 0.3627037785456878}
      swing_ankle: {kp: 6.784043756527521, kd: 0.4529322318357433}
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
      upper_body: {phi_b: 0.04787283676647311, phi_a_st: -0.20189852517911083, dphi_b: -0.018411272498042044, dphi_k_st: 0.061524793272120626, dphi_k_sw: -0.02187782516084191, dphi_a_st: 0.0195910955083809, bias: -0.4494400089021973}
      inter_leg: {phi_t_st: -0.022796082988196506, phi_il: 0.021991687656846955, phi_k_st: 0.0579661678591282, phi_k_sw: -0.17517229696566758, phi_a_st: 0.05506313029970999, dphi_il: -0.21398947297328966, bias: 0.5431461143526156}
      stance_knee: {phi_k_st: -0.013213393230457794, dphi_k_st: 0.08985631866048308, bias: 0.08717915648624254}
      swing_knee: {phi_k_sw: 0.07945389895197971, dphi_k_sw: 0.03651721222951465, bias: -0.12403747826884183}
      stance_ankle: {phi_b: -0.06096258923437798, phi_k_st: -0.0012744738348745704, phi_a_st: 0.02623151209535956, phi_a_sw: 0.12065590651092203, dphi_t_st: -0.08328530796962923, dphi_il: -0.008409695973799468, dphi_k_st: 0.012492722769741105, dphi_a_st: -0.0007810302426026264, dphi_a_sw: 0.010016584564060361, bias: -0.593376506104476}
      swing_ankle: {phi_a_sw: -0.013865790478579337, dphi_a_sw: -0.07314940734009115, bias: 0.07891894658095373}
      hip_adduction: {phi_a_st: 0.20908740024320005, dphi_a_st: 0.05685932297612294, phi_roll: -0.006702649677024017, phi_yaw: -0.12564447302211018, phi_add: 0.08195093919097887, dphi_roll: 0.16677244144481665, dphi_yaw: 0.04185225726298511, dphi_add: -0.0918175925559424, bias: 0.2690802964895824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330978663310933, inter_leg: 0.9669427982611697, stance_knee: 1.0281814351775203, swing_knee: 0.8591417703311712, stance_ankle: 0.996088629808176, swing_ankle: 0.9672914049250897, hip_adduction: 0.9899983796498621}
    pd_gains:
      upper_body: {kp: 36.86314110681695, kd: 1.1003549146565694}
      inter_leg: {kp: 28.041359964317554, kd: 0.20271859188626562}
      stance_knee: {kp: 39.6534906771513, kd: 1.2881116330824383}
      swing_knee: {kp: 2.7358715448552475, kd: 0.09021628542747112}
      stance_ankle: {kp: 34.4579317210937, kd: 0.35256901607044233}
      swing_ankle: {kp: 6.770810992834557, kd: 0.44713772445676925}
      hip_adduction: {kp: 15.520707703662893, kd: 1.016493380692087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.031025523271618515, phi_a_st: -0.20868983034142, dphi_b: -0.02460498238736622, dphi_k_st: 0.06665160098335832, dphi_k_sw: -0.04483565204395821, dphi_a_st: 0.03124054641241253, bias: -0.46185032971849904}
      inter_leg: {phi_t_st: -0.02407387092221511, phi_il: 0.001037433300065202, phi_k_st: 0.05242407044660475, phi_k_sw: -0.210367616667747, phi_a_st: 0.0830023375949117, dphi_il: -0.18492361927425754, bias: 0.5282055150986843}
      stance_knee: {phi_k_st: -0.006630595718927426, dphi_k_st: 0.11250683705817313, bias: 0.06777723667983064}
      swing_knee: {phi_k_sw: 0.06871704504104986, dphi_k_sw: 0.0075781879434964105, bias: -0.12055574505155824}
      stance_ankle: {phi_b: -0.015416857436533878, phi_k_st: 0.02964501988372757, phi_a_st: 0.056357126228005816, phi_a_sw: 0.1360473079602203, dphi_t_st: -0.06466906058813872, dphi_il: 0.005402258678888613, dphi_k_st: 0.017686717915127815, dphi_a_st: -0.0004007349752749613, dphi_a_sw: -0.0009531907138888114, bias: -0.5430254906527237}
      swing_ankle: {phi_a_sw: 0.047095193569297665, dphi_a_sw: -0.09556875907877711, bias: 0.07712267129743709}
      hip_adduction: {phi_a_st: 0.15582675682392522, dphi_a_st: 0.010659432453344619, phi_roll: 0.0030253820282803772, phi_yaw: -0.09535581668667192, phi_add: 0.09807904422101134, dphi_roll: 0.16290078105397757, dphi_yaw: 0.04929928597861646, dphi_add: -0.13827314691744752, bias: 0.22352057891403146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9553841554759448, inter_leg: 0.9664678961660534, stance_knee: 1.0454480033585385, swing_knee: 0.8819686121733136, stance_ankle: 1.0410580674970438, swing_ankle: 1.0055468303597948, hip_adduction: 0.9722967722282778}
    pd_gains:
      upper_body: {kp: 36.894030702548775, kd: 1.0976591654521417}
      inter_leg: {kp: 28.048237458874727, kd: 0.19873818139604896}
      stance_knee: {kp: 39.64319849663476, kd: 1.2856468442039404}
      swing_knee: {kp: 2.7370647885777335, kd: 0.06566689342887577}
      stance_ankle: {kp: 34.43943404893472, kd: 0.36851178874690493}
      swing_ankle: {kp: 6.79786286500881, kd: 0.44986409554637846}
      hip_adduction: {kp: 15.53331475523974, kd: 1.036986899057543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03022577581415395, phi_a_st: -0.21115481934495794, dphi_b: -0.03665536046692982, dphi_k_st: 0.10161420869253658, dphi_k_sw: -0.029742027740668784, dphi_a_st: 0.01475876443825787, bias: -0.4731997721407939}
      inter_leg: {phi_t_st: -0.03888996599345673, phi_il: -0.0159708314926378, phi_k_st: 0.052440110995817, phi_k_sw: -0.19465178353239398, phi_a_st: 0.06900839106976309, dphi_il: -0.2091378133019942, bias: 0.545502123740994}
      stance_knee: {phi_k_st: -0.02219173977373834, dphi_k_st: 0.10880895719429708, bias: 0.08084888836983593}
      swing_knee: {phi_k_sw: 0.08678826151069967, dphi_k_sw: 0.02676940530205294, bias: -0.15490062320885525}
      stance_ankle: {phi_b: -0.052598620684282615, phi_k_st: 0.025417989325057594, phi_a_st: 0.05562051644054594, phi_a_sw: 0.10703306054073937, dphi_t_st: -0.06964175797231338, dphi_il: -0.016331054212693145, dphi_k_st: 0.023518227598444595, dphi_a_st: 0.007825605688542901, dphi_a_sw: 0.0012595155151856187, bias: -0.5601935291502446}
      swing_ankle: {phi_a_sw: -0.07592574323167584, dphi_a_sw: -0.09003211602709335, bias: 0.07752584111823976}
      hip_adduction: {phi_a_st: 0.2116714058552714, dphi_a_st: 0.04782948450724949, phi_roll: -0.025778521990897134, phi_yaw: -0.10163646002183417, phi_add: 0.11516191996092544, dphi_roll: 0.14912712087937158, dphi_yaw: 0.036458296373447434, dphi_add: -0.11650687747723222, bias: 0.22780585875100542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9266011135218349, inter_leg: 0.9634897968061212, stance_knee: 1.0339601168193002, swing_knee: 0.8326133215970472, stance_ankle: 1.0445309110917311, swing_ankle: 1.0060725878704675, hip_adduction: 0.9584666989606724}
    pd_gains:
      upper_body: {kp: 36.90363228572362, kd: 1.1405617606148772}
      inter_leg: {kp: 28.041939706320214, kd: 0.1853675688279839}
      stance_knee: {kp: 39.664685393850256, kd: 1.2824223168766227}
      swing_knee: {kp: 2.7413800039274285, kd: 0.0770150509831305}
      stance_ankle: {kp: 34.45159959433007, kd: 0.3811006405586021}
      swing_ankle: {kp: 6.8046429927892, kd: 0.44832523254900447}
      hip_adduction: {kp: 15.520575014318679, kd: 1.060886290373502}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06799511048664768, phi_a_st: -0.20406559635763252, dphi_b: -0.009721072124288918, dphi_k_st: 0.06730045247438958, dphi_k_sw: -0.031888631650885804, dphi_a_st: 0.0259533626820387, bias: -0.4608486556564048}
      inter_leg: {phi_t_st: -0.017242421995244665, phi_il: 0.010917717568551224, phi_k_st: 0.05060220219169174, phi_k_sw: -0.18091958867217958, phi_a_st: 0.05959346369149623, dphi_il: -0.21259365692735283, bias: 0.5254002954085002}
      stance_knee: {phi_k_st: -0.0067230137810475234, dphi_k_st: 0.05489488972276288, bias: 0.09122753169023631}
      swing_knee: {phi_k_sw: 0.07089479550333963, dphi_k_sw: -0.0008359414767430285, bias: -0.11774221364908401}
      stance_ankle: {phi_b: -0.05030004029541387, phi_k_st: 0.02941237682068987, phi_a_st: 0.03569649470944035, phi_a_sw: 0.1136871655043594, dphi_t_st: -0.05665511806454586, dphi_il: -0.005357359291818056, dphi_k_st: 0.01041448885868243, dphi_a_st: -0.007118171059604711, dphi_a_sw: 0.018214982040953797, bias: -0.5348152884484961}
      swing_ankle: {phi_a_sw: -0.018305833924311017, dphi_a_sw: -0.09390044214898004, bias: 0.07178238191243826}
      hip_adduction: {phi_a_st: 0.22036977363170357, dphi_a_st: 0.04679808094713912, phi_roll: -0.013208597193474766, phi_yaw: -0.1046663326137002, phi_add: 0.08961666066214742, dphi_roll: 0.14923748989661717, dphi_yaw: 0.05977019046148441, dphi_add: -0.12529374874737603, bias: 0.2620055603684463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342701867385472, inter_leg: 1.0045275377228444, stance_knee: 1.0595368379118908, swing_knee: 0.8150923401497094, stance_ankle: 1.0358423294219214, swing_ankle: 0.9427696191740234, hip_adduction: 0.9749537850325438}
    pd_gains:
      upper_body: {kp: 36.86923221835419, kd: 1.140282263713585}
      inter_leg: {kp: 28.052627637924566, kd: 0.1954312441302853}
      stance_knee: {kp: 39.63399854730755, kd: 1.3075366911045991}
      swing_knee: {kp: 2.7315606203762766, kd: 0.08550801621871362}
      stance_ankle: {kp: 34.47972687677324, kd: 0.377599314682924}
      swing_ankle: {kp: 6.798994399459096, kd: 0.4551741674352545}
      hip_adduction: {kp: 15.519253232601987, kd: 1.0490269758500192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0346781445041411, phi_a_st: -0.1827222755691893, dphi_b: -0.040558407632418, dphi_k_st: 0.035521473864415565, dphi_k_sw: -0.06341723550586151, dphi_a_st: -0.003789260798917694, bias: -0.46528615645508337}
      inter_leg: {phi_t_st: -0.02119286789815205, phi_il: -0.014186492484492611, phi_k_st: 0.04219766643493665, phi_k_sw: -0.16510629324624312, phi_a_st: 0.05767126731111495, dphi_il: -0.16421060307974594, bias: 0.537594376880717}
      stance_knee: {phi_k_st: -0.013173595574817823, dphi_k_st: 0.0908329652116717, bias: 0.0746173379603427}
      swing_knee: {phi_k_sw: 0.07657206719220525, dphi_k_sw: 0.05668188406546764, bias: -0.13320589129869073}
      stance_ankle: {phi_b: -0.06819174146992814, phi_k_st: -0.01866141193392215, phi_a_st: 0.04894643663152809, phi_a_sw: 0.1079759608792373, dphi_t_st: -0.09255512832919069, dphi_il: -0.017023063534308647, dphi_k_st: 0.012102965229700568, dphi_a_st: -0.02479914053135149, dphi_a_sw: 0.013806069633374298, bias: -0.5432682510762459}
      swing_ankle: {phi_a_sw: 0.03639057450459831, dphi_a_sw: -0.10253462548676402, bias: 0.08973776836289886}
      hip_adduction: {phi_a_st: 0.1449132440526868, dphi_a_st: 0.05479244380580636, phi_roll: 0.018455622510537947, phi_yaw: -0.10260717566585015, phi_add: 0.10265482180010069, dphi_roll: 0.1631073476049941, dphi_yaw: 0.039929574673059166, dphi_add: -0.13386060219533413, bias: 0.22619783272692687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296646285771085, inter_leg: 1.0166609899672208, stance_knee: 1.0384623831343305, swing_knee: 0.8551067663400257, stance_ankle: 1.044397782964228, swing_ankle: 1.002483088484865, hip_adduction: 0.9968231418481416}
    pd_gains:
      upper_body: {kp: 36.89440124097065, kd: 1.1459235362426337}
      inter_leg: {kp: 28.045043823091426, kd: 0.20177548276612853}
      stance_knee: {kp: 39.63403367060648, kd: 1.2759268309425968}
      swing_knee: {kp: 2.746472999596, kd: 0.08079150718855875}
      stance_ankle: {kp: 34.4483198014082, kd: 0.36621034678848174}
      swing_ankle: {kp: 6.796270779764141, kd: 0.4465724026563325}
      hip_adduction: {kp: 15.510004303229012, kd: 1.0612050005586247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05137305349391438, phi_a_st: -0.20037001682922095, dphi_b: -0.029182406550716855, dphi_k_st: 0.0626278943715824, dphi_k_sw: -0.029547920522369667, dphi_a_st: 0.016700611257806704, bias: -0.4599136884815253}
      inter_leg: {phi_t_st: -0.03169082691618462, phi_il: -0.0049758534917825805, phi_k_st: 0.06768869073041198, phi_k_sw: -0.17459650475222596, phi_a_st: 0.0645830200917358, dphi_il: -0.19038248706474833, bias: 0.5291915721599552}
      stance_knee: {phi_k_st: -0.00995565354784265, dphi_k_st: 0.0750663957911708, bias: 0.09475603150893078}
      swing_knee: {phi_k_sw: 0.08773413707573546, dphi_k_sw: 0.020400680801441636, bias: -0.12656213845062664}
      stance_ankle: {phi_b: -0.053708811301344604, phi_k_st: 0.016447094923039963, phi_a_st: 0.04556299466209193, phi_a_sw: 0.12249607817423006, dphi_t_st: -0.06801511811274275, dphi_il: -0.02766654892872817, dphi_k_st: 0.04319783232138037, dphi_a_st: 0.005769587359532703, dphi_a_sw: -0.004101588732141074, bias: -0.5921408456713922}
      swing_ankle: {phi_a_sw: -0.0784670182155667, dphi_a_sw: -0.0840346877128665, bias: 0.06414215947488813}
      hip_adduction: {phi_a_st: 0.20491304455121184, dphi_a_st: 0.04656913032619399, phi_roll: -0.008650533395053898, phi_yaw: -0.11083620161086519, phi_add: 0.10865028743566504, dphi_roll: 0.1528816137436865, dphi_yaw: 0.04636729828670207, dphi_add: -0.12055249726539423, bias: 0.23146138492127602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184065089835, inter_leg: 0.9767925504208951, stance_knee: 1.0284385280487718, swing_knee: 0.8141202293298693, stance_ankle: 1.017205690841811, swing_ankle: 1.0076555152701976, hip_adduction: 0.9775334263635775}
    pd_gains:
      upper_body: {kp: 36.89499194667309, kd: 1.1326561726795439}
      inter_leg: {kp: 28.050708165989622, kd: 0.21383809862282377}
      stance_knee: {kp: 39.66118918409324, kd: 1.2724062408214023}
      swing_knee: {kp: 2.7377886229973094, kd: 0.07012835116896883}
      stance_ankle: {kp: 34.48574475590421, kd: 0.37380833453847695}
      swing_ankle: {kp: 6.78949306611082, kd: 0.45998247415909693}
      hip_adduction: {kp: 15.5423126345215, kd: 1.0681983196824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.032434642912314515, phi_a_st: -0.22849592302243993, dphi_b: -0.029235260153395462, dphi_k_st: 0.06743784965246823, dphi_k_sw: -0.03569718293562491, dphi_a_st: 0.02079526780722842, bias: -0.4617200675872902}
      inter_leg: {phi_t_st: -0.03383084705293915, phi_il: 0.0021666471833714906, phi_k_st: 0.06584502405444721, phi_k_sw: -0.17577999150659696, phi_a_st: 0.056026306868733576, dphi_il: -0.2039580019763462, bias: 0.5460212613751512}
      stance_knee: {phi_k_st: -0.011574333198991005, dphi_k_st: 0.08418120639115932, bias: 0.0621849986471992}
      swing_knee: {phi_k_sw: 0.08277060704850583, dphi_k_sw: 0.022549968689441716, bias: -0.12225188522931507}
      stance_ankle: {phi_b: -0.05129003903349458, phi_k_st: 0.019681127566719015, phi_a_st: 0.0412199562987194, phi_a_sw: 0.11728148448082347, dphi_t_st: -0.039244184582654794, dphi_il: -0.035010149530081046, dphi_k_st: 0.024733948574398642, dphi_a_st: -0.004396324323901129, dphi_a_sw: 0.00045692516727829967, bias: -0.5664355928246995}
      swing_ankle: {phi_a_sw: 0.009919339197108384, dphi_a_sw: -0.08632588538123066, bias: 0.06888223635998766}
      hip_adduction: {phi_a_st: 0.2174702431682894, dphi_a_st: 0.03613509648927686, phi_roll: 0.003603028387444248, phi_yaw: -0.10742277695770708, phi_add: 0.1222588280097808, dphi_roll: 0.15329400295700044, dphi_yaw: 0.026563967318926796, dphi_add: -0.12697027380497064, bias: 0.22279217902126752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346751390615324, inter_leg: 0.9866240872339358, stance_knee: 1.0294558923885664, swing_knee: 0.8166950452788061, stance_ankle: 1.0458925169727094, swing_ankle: 0.9667064960730576, hip_adduction: 1.0112843303523742}
    pd_gains:
      upper_body: {kp: 36.85751734189602, kd: 1.132090808457815}
      inter_leg: {kp: 28.061245030949294, kd: 0.20379662118498154}
      stance_knee: {kp: 39.654055883267475, kd: 1.285698461488901}
      swing_knee: {kp: 2.7382762429713363, kd: 0.0727786507703023}
      stance_ankle: {kp: 34.46139971194078, kd: 0.3662276288726701}
      swing_ankle: {kp: 6.765804995197297, kd: 0.45634928027432464}
      hip_adduction: {kp: 15.537550691431102, kd: 1.0275600109900227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04086801507144409, phi_a_st: -0.20714626689651247, dphi_b: -0.03167827269352386, dphi_k_st: 0.05667851548669328, dphi_k_sw: -0.04648169917225422, dphi_a_st: -0.0038612573270781414, bias: -0.4873721664371567}
      inter_leg: {phi_t_st: -0.023823294142899, phi_il: -0.0029947904612242873, phi_k_st: 0.0575227574257471, phi_k_sw: -0.18897142282841628, phi_a_st: 0.05979769765868218, dphi_il: -0.20334020515296913, bias: 0.5268792491175922}
      stance_knee: {phi_k_st: -0.002219416267368437, dphi_k_st: 0.10271091175450452, bias: 0.0805379188437522}
      swing_knee: {phi_k_sw: 0.0784055833156079, dphi_k_sw: 0.019731791088841315, bias: -0.12448797010771184}
      stance_ankle: {phi_b: -0.041871016512952365, phi_k_st: 0.02480192044413799, phi_a_st: 0.0492980940646196, phi_a_sw: 0.12223440872830205, dphi_t_st: -0.04062449469611838, dphi_il: -0.01470514323061659, dphi_k_st: 0.01657142986269493, dphi_a_st: -0.032657234555757586, dphi_a_sw: -0.008391211769616928, bias: -0.5443267125001977}
      swing_ankle: {phi_a_sw: -0.06699238267269712, dphi_a_sw: -0.10277385127341988, bias: 0.07513404712146966}
      hip_adduction: {phi_a_st: 0.15322569555489632, dphi_a_st: 0.009369852921469838, phi_roll: 0.04826362337301002, phi_yaw: -0.10060236919629054, phi_add: 0.0993953936778473, dphi_roll: 0.12700726626333686, dphi_yaw: 0.022629967521954633, dphi_add: -0.13031258140557297, bias: 0.23277091927888416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9411911115217355, inter_leg: 0.9734276260336363, stance_knee: 1.041050581958793, swing_knee: 0.8509195626027592, stance_ankle: 1.0226619866195328, swing_ankle: 0.9755889597775458, hip_adduction: 1.0219224802915239}
    pd_gains:
      upper_body: {kp: 36.87018744470494, kd: 1.1228623962081103}
      inter_leg: {kp: 28.069468627120738, kd: 0.2262128615886512}
      stance_knee: {kp: 39.63794181462438, kd: 1.28779325043207}
      swing_knee: {kp: 2.758230789891658, kd: 0.08095434982638856}
      stance_ankle: {kp: 34.45662266025983, kd: 0.36543718528535574}
      swing_ankle: {kp: 6.81893803736675, kd: 0.4602229791007534}
      hip_adduction: {kp: 15.538652562800124, kd: 1.0336206442305813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04993387174097529, phi_a_st: -0.1950137432701077, dphi_b: -0.030633465820596152, dphi_k_st: 0.09177804584975487, dphi_k_sw: -0.020992997824852887, dphi_a_st: 0.0019807315884638205, bias: -0.4586497102061551}
      inter_leg: {phi_t_st: -0.030310231598474586, phi_il: 0.03719216890294501, phi_k_st: 0.052718058553976814, phi_k_sw: -0.20470640082946648, phi_a_st: 0.05686764029026588, dphi_il: -0.18793273891479112, bias: 0.5305242598180788}
      stance_knee: {phi_k_st: 0.005016772113064654, dphi_k_st: 0.0672734737929626, bias: 0.0801914909526027}
      swing_knee: {phi_k_sw: 0.06972486551614468, dphi_k_sw: 0.036843865974330675, bias: -0.16596696806958292}
      stance_ankle: {phi_b: -0.05114721447209192, phi_k_st: 0.00884114405108721, phi_a_st: 0.05879638792652782, phi_a_sw: 0.119208975468574, dphi_t_st: -0.05921056505254609, dphi_il: -0.012636329969807432, dphi_k_st: 0.02570903004565106, dphi_a_st: -0.010854363554609869, dphi_a_sw: 0.016261783187669524, bias: -0.5776739958157068}
      swing_ankle: {phi_a_sw: 0.04090372806421463, dphi_a_sw: -0.1044586751277335, bias: 0.06944309903763286}
      hip_adduction: {phi_a_st: 0.17038352311083224, dphi_a_st: 0.007239464750809544, phi_roll: 0.03611565705264413, phi_yaw: -0.09083920616119295, phi_add: 0.11993251149743693, dphi_roll: 0.15504138708893675, dphi_yaw: 0.020315680120026512, dphi_add: -0.12490382584363571, bias: 0.24780033154568432}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489635569123366, inter_leg: 0.9638690306268836, stance_knee: 1.023793211375653, swing_knee: 0.8468433396194818, stance_ankle: 1.0018941978188076, swing_ankle: 1.00852186151028, hip_adduction: 0.9752875742566404}
    pd_gains:
      upper_body: {kp: 36.859545799615056, kd: 1.127697917887707}
      inter_leg: {kp: 28.056517304436458, kd: 0.2044823905448001}
      stance_knee: {kp: 39.65422349648537, kd: 1.2791457745056534}
      swing_knee: {kp: 2.734850631912859, kd: 0.07841088968341557}
      stance_ankle: {kp: 34.46120251552371, kd: 0.35132827287166984}
      swing_ankle: {kp: 6.819404471217938, kd: 0.4610920247471224}
      hip_adduction: {kp: 15.530414476003257, kd: 1.0612265425020633}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03919051711199028, phi_a_st: -0.2067024489957622, dphi_b: -0.036133949228214564, dphi_k_st: 0.06562320090056165, dphi_k_sw: -0.05256469726914197, dphi_a_st: 0.03747893453538725, bias: -0.4707181826690155}
      inter_leg: {phi_t_st: -0.04765030049557726, phi_il: -0.0035186072928465742, phi_k_st: 0.07987015590687349, phi_k_sw: -0.1802027365560198, phi_a_st: 0.08995896080341356, dphi_il: -0.19043725305084672, bias: 0.5314095742968554}
      stance_knee: {phi_k_st: -0.008415614692719208, dphi_k_st: 0.10596544662638864, bias: 0.07178956994088015}
      swing_knee: {phi_k_sw: 0.07425881363233269, dphi_k_sw: 0.01943018789856165, bias: -0.11881781197647019}
      stance_ankle: {phi_b: -0.015506570923289404, phi_k_st: 0.008698999323062546, phi_a_st: 0.06602050547197937, phi_a_sw: 0.11245481735905354, dphi_t_st: -0.0390893828631932, dphi_il: 0.0070615809625808965, dphi_k_st: 0.02568182052711271, dphi_a_st: -0.015191485093436837, dphi_a_sw: -0.000311348052727443, bias: -0.5629669393379724}
      swing_ankle: {phi_a_sw: -0.06882227887095808, dphi_a_sw: -0.0774351601982279, bias: 0.07711888578738944}
      hip_adduction: {phi_a_st: 0.15217466633625837, dphi_a_st: 0.04505716687009236, phi_roll: -0.012139370950689034, phi_yaw: -0.09404923558699348, phi_add: 0.09797342181179204, dphi_roll: 0.1581159935135466, dphi_yaw: 0.056545900720272435, dphi_add: -0.13596906496297614, bias: 0.22430418962357468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9479904157975654, inter_leg: 0.966584194221662, stance_knee: 1.0123280330641686, swing_knee: 0.8449451654439608, stance_ankle: 1.0367080354968405, swing_ankle: 0.969449332562187, hip_adduction: 0.9942154660118162}
    pd_gains:
      upper_body: {kp: 36.893849105621555, kd: 1.0909708621084984}
      inter_leg: {kp: 28.08334184338307, kd: 0.2016875931200189}
      stance_knee: {kp: 39.62213206970175, kd: 1.2811192478186584}
      swing_knee: {kp: 2.733189553692841, kd: 0.08422449756922362}
      stance_ankle: {kp: 34.47165551731828, kd: 0.39030269219117253}
      swing_ankle: {kp: 6.804808096128323, kd: 0.4513929632089712}
      hip_adduction: {kp: 15.513770451141287, kd: 1.0656427793718746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.032802627195449546, phi_a_st: -0.1736820739175175, dphi_b: -0.045606309795825445, dphi_k_st: 0.04153361448647011, dphi_k_sw: -0.05196999917886963, dphi_a_st: 0.007047650452347138, bias: -0.45343698757715895}
      inter_leg: {phi_t_st: -0.03130785714683122, phi_il: 0.003595674468922021, phi_k_st: 0.07260432754231821, phi_k_sw: -0.2147375691037682, phi_a_st: 0.06769461384565917, dphi_il: -0.18677049130450307, bias: 0.5253081794666997}
      stance_knee: {phi_k_st: -0.0022507041090147565, dphi_k_st: 0.09553203111552633, bias: 0.08216854192693346}
      swing_knee: {phi_k_sw: 0.04159374640588219, dphi_k_sw: 0.016916127931697205, bias: -0.1374112486615437}
      stance_ankle: {phi_b: -0.06414062134095752, phi_k_st: -0.024925949810119995, phi_a_st: 0.03224818752032318, phi_a_sw: 0.12721274612351285, dphi_t_st: -0.10345324730463223, dphi_il: -0.000924717732071837, dphi_k_st: 0.04179802704074936, dphi_a_st: 0.023157018851574326, dphi_a_sw: -0.01087457438902872, bias: -0.5781695609095441}
      swing_ankle: {phi_a_sw: 0.03610767067371397, dphi_a_sw: -0.08396883114970934, bias: 0.12161423589978684}
      hip_adduction: {phi_a_st: 0.17853730306064486, dphi_a_st: 0.05253706060481487, phi_roll: -0.010091531660266929, phi_yaw: -0.1026371670031245, phi_add: 0.11196309747428991, dphi_roll: 0.15470509434139612, dphi_yaw: 0.04434164290515354, dphi_add: -0.1221683492858561, bias: 0.22699626141388507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8970922661131261, inter_leg: 0.9717197964640142, stance_knee: 1.0149876191446143, swing_knee: 0.8514855341766386, stance_ankle: 1.056607118153998, swing_ankle: 0.9539665605487535, hip_adduction: 0.9791907664526781}
    pd_gains:
      upper_body: {kp: 36.87832107678907, kd: 1.132831275895274}
      inter_leg: {kp: 28.060712512340384, kd: 0.21004277815888822}
      stance_knee: {kp: 39.59688217139557, kd: 1.323804157564971}
      swing_knee: {kp: 2.740844139933831, kd: 0.08382926720000702}
      stance_ankle: {kp: 34.45838562736603, kd: 0.3743017207669278}
      swing_ankle: {kp: 6.757218152055646, kd: 0.4613372572087664}
      hip_adduction: {kp: 15.534614871730495, kd: 1.0511441337525735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.01921279830322816, phi_a_st: -0.21886470680378528, dphi_b: -0.030702793217870217, dphi_k_st: 0.05708647213264034, dphi_k_sw: -0.027706639923813847, dphi_a_st: -0.008396511331130048, bias: -0.460376859599399}
      inter_leg: {phi_t_st: -0.0487402805128721, phi_il: -0.010008632103491307, phi_k_st: 0.056911409898471176, phi_k_sw: -0.19330479490280306, phi_a_st: 0.08185804852266076, dphi_il: -0.19713784038864188, bias: 0.535155393426283}
      stance_knee: {phi_k_st: -0.012716685836768306, dphi_k_st: 0.08336413708141566, bias: 0.09444903443330016}
      swing_knee: {phi_k_sw: 0.08103261589926711, dphi_k_sw: 0.010818702150445664, bias: -0.13777873697013762}
      stance_ankle: {phi_b: -0.024326052934148024, phi_k_st: 0.022391290896143303, phi_a_st: 0.03974636720477464, phi_a_sw: 0.091328357221219, dphi_t_st: -0.06562513884344567, dphi_il: -0.010791186636752458, dphi_k_st: 0.03030799593139456, dphi_a_st: -0.032737717492048915, dphi_a_sw: 0.008190348254296227, bias: -0.5262442348402775}
      swing_ankle: {phi_a_sw: -0.05210416274877717, dphi_a_sw: -0.07755804707290995, bias: 0.06356860719060672}
      hip_adduction: {phi_a_st: 0.16413850872354055, dphi_a_st: 0.004413452146213314, phi_roll: -0.011223803147163133, phi_yaw: -0.093924686405148, phi_add: 0.08969030055924265, dphi_roll: 0.15122218707630408, dphi_yaw: 0.015458614686200335, dphi_add: -0.12235065627158553, bias: 0.24071910716200665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341553203280321, inter_leg: 0.9694643655881043, stance_knee: 0.9829686650237718, swing_knee: 0.8342869611244608, stance_ankle: 1.0515287687010864, swing_ankle: 1.0025852145096104, hip_adduction: 0.9614811216896191}
    pd_gains:
      upper_body: {kp: 36.904327731001324, kd: 1.1450535280397913}
      inter_leg: {kp: 28.059730342338856, kd: 0.1970947526288683}
      stance_knee: {kp: 39.67373392656214, kd: 1.3142973985083932}
      swing_knee: {kp: 2.73882097419694, kd: 0.07938935391103323}
      stance_ankle: {kp: 34.49055079470725, kd: 0.37759684896037216}
      swing_ankle: {kp: 6.802618408469156, kd: 0.46219033212344734}
      hip_adduction: {kp: 15.521585796391733, kd: 1.0568499305564723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.040151987186970384, phi_a_st: -0.21516264944094016, dphi_b: -0.034570563055316014, dphi_k_st: 0.06263086444927751, dphi_k_sw: -0.032912724010081204, dphi_a_st: 0.004669289225299494, bias: -0.46027116368854665}
      inter_leg: {phi_t_st: -0.04966624060977186, phi_il: -0.01595310574292592, phi_k_st: 0.0712777546772697, phi_k_sw: -0.18054494866818868, phi_a_st: 0.07438651821728885, dphi_il: -0.20057734287815368, bias: 0.54056973236852}
      stance_knee: {phi_k_st: -0.029162005242067662, dphi_k_st: 0.08956113303397321, bias: 0.06148760514862584}
      swing_knee: {phi_k_sw: 0.08183891553307056, dphi_k_sw: -0.00666396066040101, bias: -0.15765614854414067}
      stance_ankle: {phi_b: -0.051787634864591536, phi_k_st: 0.01230900480512478, phi_a_st: 0.04340412413614447, phi_a_sw: 0.08943916982882966, dphi_t_st: -0.049615715777000045, dphi_il: -0.028058973091538493, dphi_k_st: 0.034039340061141864, dphi_a_st: -0.005211754447475531, dphi_a_sw: 0.010998220270510443, bias: -0.5652230134337523}
      swing_ankle: {phi_a_sw: 0.034690111606479515, dphi_a_sw: -0.07864196625522442, bias: 0.09412337833778466}
      hip_adduction: {phi_a_st: 0.21525811875906425, dphi_a_st: 0.04634045250918449, phi_roll: -0.0012784306598177377, phi_yaw: -0.10272690903010788, phi_add: 0.1177590160197848, dphi_roll: 0.1486629186880738, dphi_yaw: 0.019908850837371407, dphi_add: -0.12924742945327045, bias: 0.22413827670209113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9434214647846738, inter_leg: 0.9751296999365272, stance_knee: 1.0521316908930314, swing_knee: 0.850603201347687, stance_ankle: 1.0261019779677634, swing_ankle: 0.9762639424722533, hip_adduction: 1.0034089584450923}
    pd_gains:
      upper_body: {kp: 36.93670880120595, kd: 1.1310108215386572}
      inter_leg: {kp: 28.069765953885078, kd: 0.2159167018681724}
      stance_knee: {kp: 39.63844641801003, kd: 1.2715150274885798}
      swing_knee: {kp: 2.7513697290495114, kd: 0.08866847610325504}
      stance_ankle: {kp: 34.46397504365431, kd: 0.36379508239702}
      swing_ankle: {kp: 6.808676500038692, kd: 0.44696687009299413}
      hip_adduction: {kp: 15.518117885407534, kd: 1.0323709988349457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05332048211776747, phi_a_st: -0.1817556003921782, dphi_b: -0.027199988946797673, dphi_k_st: 0.08005129780144267, dphi_k_sw: -0.02347706090008695, dphi_a_st: 0.010828343123152576, bias: -0.43899016833654936}
      inter_leg: {phi_t_st: -0.028729637172796117, phi_il: -0.014093276037019717, phi_k_st: 0.05193921623696892, phi_k_sw: -0.2063426066869778, phi_a_st: 0.0566888448620917, dphi_il: -0.20695649312035405, bias: 0.5314123966935419}
      stance_knee: {phi_k_st: -0.013716180164737139, dphi_k_st: 0.09978398527444429, bias: 0.09303610547379407}
      swing_knee: {phi_k_sw: 0.09300938976844897, dphi_k_sw: 0.039657566418019985, bias: -0.12431526483523975}
      stance_ankle: {phi_b: -0.07810501974060073, phi_k_st: 0.014127312890671654, phi_a_st: 0.05568976635304401, phi_a_sw: 0.12418437712081844, dphi_t_st: -0.05418644280297128, dphi_il: 0.00714373487415282, dphi_k_st: 0.025277187019592553, dphi_a_st: -0.01367250021274491, dphi_a_sw: 0.008293485315696653, bias: -0.6032207414589646}
      swing_ankle: {phi_a_sw: -0.013997407214373618, dphi_a_sw: -0.06906447190195696, bias: 0.09314580573795034}
      hip_adduction: {phi_a_st: 0.1673783316391766, dphi_a_st: 0.047436258932459244, phi_roll: -0.0030643794420819413, phi_yaw: -0.12376824080611216, phi_add: 0.11315079042301786, dphi_roll: 0.11408937574615245, dphi_yaw: 0.021759363344687, dphi_add: -0.09717302963522763, bias: 0.24668082676781855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373520160735788, inter_leg: 0.9605674830837925, stance_knee: 1.0394889467445385, swing_knee: 0.8517802165605619, stance_ankle: 1.0648556458828198, swing_ankle: 0.9711315668190836, hip_adduction: 0.9755952149590398}
    pd_gains:
      upper_body: {kp: 36.93117413361553, kd: 1.1384445262219773}
      inter_leg: {kp: 28.069189222754208, kd: 0.1980512634402407}
      stance_knee: {kp: 39.65136693439079, kd: 1.284780255690193}
      swing_knee: {kp: 2.7318761787126604, kd: 0.08811415569753735}
      stance_ankle: {kp: 34.46625639841975, kd: 0.38140336461053187}
      swing_ankle: {kp: 6.768522578716615, kd: 0.44621338989715087}
      hip_adduction: {kp: 15.507045592475407, kd: 1.0677537361008655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.02856003121319113, phi_a_st: -0.2098328424887047, dphi_b: -0.020044704296484254, dphi_k_st: 0.05763502026423944, dphi_k_sw: -0.03494704401493485, dphi_a_st: 0.03843992833434051, bias: -0.4657384902739509}
      inter_leg: {phi_t_st: -0.01974103140602476, phi_il: 0.002491105323927012, phi_k_st: 0.05556375788059553, phi_k_sw: -0.21019202461537562, phi_a_st: 0.07835183015020798, dphi_il: -0.17905669108848685, bias: 0.5337428922895766}
      stance_knee: {phi_k_st: -0.04062312500051944, dphi_k_st: 0.10650758046733877, bias: 0.09419095079992708}
      swing_knee: {phi_k_sw: 0.07635673643597873, dphi_k_sw: 0.00501049527375348, bias: -0.13183462468410856}
      stance_ankle: {phi_b: -0.038456374772223544, phi_k_st: 0.02991981414995166, phi_a_st: 0.039072077145452876, phi_a_sw: 0.12703971312083517, dphi_t_st: -0.05371669690769199, dphi_il: -0.008874999660148417, dphi_k_st: 0.003571131308348938, dphi_a_st: -0.02700418241924843, dphi_a_sw: -0.0016572334456979492, bias: -0.5891182215988925}
      swing_ankle: {phi_a_sw: -0.03660477520103065, dphi_a_sw: -0.08720051847742377, bias: 0.06802670900428505}
      hip_adduction: {phi_a_st: 0.1549308448171104, dphi_a_st: 0.004259405292731673, phi_roll: 0.034710904178075805, phi_yaw: -0.10947649843305679, phi_add: 0.0962018477816697, dphi_roll: 0.128887833394538, dphi_yaw: -0.0072680804337461455, dphi_add: -0.10176142402766052, bias: 0.2124968792616477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261199802239999, inter_leg: 1.0214277391910878, stance_knee: 1.0500981899429758, swing_knee: 0.8445157271631933, stance_ankle: 1.0323349663519221, swing_ankle: 0.9599783015862027, hip_adduction: 0.9588366168057774}
    pd_gains:
      upper_body: {kp: 36.90267870768011, kd: 1.1049964171700566}
      inter_leg: {kp: 28.055460768393058, kd: 0.22210383923453153}
      stance_knee: {kp: 39.6664592932374, kd: 1.2941601892474541}
      swing_knee: {kp: 2.7279577460625797, kd: 0.06976456255303018}
      stance_ankle: {kp: 34.461001901458985, kd: 0.3612178570877559}
      swing_ankle: {kp: 6.793218823492904, kd: 0.4585058258153513}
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
      upper_body: {phi_b: 0.04499111553880279, phi_a_st: -0.21670874355926253, dphi_b: -0.034273804017829784, dphi_k_st: 0.05195231657206654, dphi_k_sw: -0.024525060465670587, dphi_a_st: 0.017396369130380045, bias: -0.4874666478878638}
      inter_leg: {phi_t_st: -0.02449279742915862, phi_il: 0.03859848291253038, phi_k_st: 0.06325153991267224, phi_k_sw: -0.20169288042224054, phi_a_st: 0.07094865711201229, dphi_il: -0.21154244240361472, bias: 0.5269440581696511}
      stance_knee: {phi_k_st: -0.020977296011302677, dphi_k_st: 0.07664572247529709, bias: 0.09462899996220363}
      swing_knee: {phi_k_sw: 0.08613212402457425, dphi_k_sw: 0.033349114513133174, bias: -0.11715246943602577}
      stance_ankle: {phi_b: -0.031213191958904166, phi_k_st: 0.012488120686129704, phi_a_st: 0.05782888182262975, phi_a_sw: 0.11763222723229606, dphi_t_st: -0.056139487095014484, dphi_il: -0.027208319693412295, dphi_k_st: 0.030573498549789684, dphi_a_st: -0.002170059169097125, dphi_a_sw: 0.013306457323135987, bias: -0.5295126950949609}
      swing_ankle: {phi_a_sw: 0.01222859022580359, dphi_a_sw: -0.07422600591449946, bias: 0.06252799576722315}
      hip_adduction: {phi_a_st: 0.20677067161800503, dphi_a_st: 0.025707336688815686, phi_roll: -0.018424511532352916, phi_yaw: -0.10279340833213241, phi_add: 0.09745514480614983, dphi_roll: 0.14970200707070824, dphi_yaw: 0.011314597031303286, dphi_add: -0.1306587197488395, bias: 0.24219777085170333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393302583126667, inter_leg: 0.9701494158686728, stance_knee: 0.9918519658826291, swing_knee: 0.8563026322807027, stance_ankle: 0.9971814104011231, swing_ankle: 0.9794473784169142, hip_adduction: 0.9891361919841382}
    pd_gains:
      upper_body: {kp: 36.86030715922164, kd: 1.1139194462773008}
      inter_leg: {kp: 28.0387123701778, kd: 0.2099530156659619}
      stance_knee: {kp: 39.650560285481184, kd: 1.3192525862964655}
      swing_knee: {kp: 2.7348626996928243, kd: 0.0822275598104437}
      stance_ankle: {kp: 34.45304301484995, kd: 0.3925571619658941}
      swing_ankle: {kp: 6.761594789942476, kd: 0.4566606047642268}
      hip_adduction: {kp: 15.534801247474983, kd: 1.049159523002772}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03498744677786086, phi_a_st: -0.2096861524507226, dphi_b: -0.026706671723388514, dphi_k_st: 0.06846134686494464, dphi_k_sw: -0.05296915833999829, dphi_a_st: 0.0007452454938965017, bias: -0.4663954278995889}
      inter_leg: {phi_t_st: -0.04855409148631756, phi_il: -0.0009442836203729916, phi_k_st: 0.06446029882168021, phi_k_sw: -0.22053068212603474, phi_a_st: 0.08335806888486061, dphi_il: -0.1821452534706506, bias: 0.5233271955499204}
      stance_knee: {phi_k_st: -0.011319822007739743, dphi_k_st: 0.0945416304506863, bias: 0.07774407280049797}
      swing_knee: {phi_k_sw: 0.07417092503347977, dphi_k_sw: 0.0013734393542491436, bias: -0.13531908842590742}
      stance_ankle: {phi_b: -0.01485277223558632, phi_k_st: 0.0249865866836483, phi_a_st: 0.052125902839352894, phi_a_sw: 0.08852626955178726, dphi_t_st: -0.06605728749995696, dphi_il: 0.0059595598922451195, dphi_k_st: 0.015931017009322288, dphi_a_st: 0.00824314685293727, dphi_a_sw: -0.020056061636606982, bias: -0.5390325516217104}
      swing_ankle: {phi_a_sw: 0.04791486815379466, dphi_a_sw: -0.0871243178753174, bias: 0.09852111262438484}
      hip_adduction: {phi_a_st: 0.15888475013859799, dphi_a_st: -0.0059894748446757285, phi_roll: 0.014095443072338181, phi_yaw: -0.11394216256346842, phi_add: 0.09551362985467488, dphi_roll: 0.1578732954552349, dphi_yaw: 0.053766171372654555, dphi_add: -0.1142589135775703, bias: 0.2242149141343876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500021258826888, inter_leg: 0.9687069352316341, stance_knee: 0.9848365196058994, swing_knee: 0.8266852031623465, stance_ankle: 1.0367079039820657, swing_ankle: 0.9766706390544745, hip_adduction: 0.9646166504429001}
    pd_gains:
      upper_body: {kp: 36.86905465209648, kd: 1.134227150944175}
      inter_leg: {kp: 28.05411804924199, kd: 0.20006036943485375}
      stance_knee: {kp: 39.6658645854663, kd: 1.2659585406647198}
      swing_knee: {kp: 2.738891707501508, kd: 0.08337290405864198}
      stance_ankle: {kp: 34.47093529142197, kd: 0.36112440967050724}
      swing_ankle: {kp: 6.767713087555301, kd: 0.4578171672980672}
      hip_adduction: {kp: 15.546467364310976, kd: 1.0412780847337277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.033465685864974844, phi_a_st: -0.19603174150860556, dphi_b: -0.03374413270658097, dphi_k_st: 0.05478254548067083, dphi_k_sw: -0.035031914528244036, dphi_a_st: -0.006005858598799766, bias: -0.4720734653795211}
      inter_leg: {phi_t_st: -0.02726127236669588, phi_il: -0.024168088515004293, phi_k_st: 0.07614452038441089, phi_k_sw: -0.20541052479331035, phi_a_st: 0.06248301592189848, dphi_il: -0.17738681983442575, bias: 0.5458554832327522}
      stance_knee: {phi_k_st: -0.011294051686521292, dphi_k_st: 0.0880756350362553, bias: 0.073049518014642}
      swing_knee: {phi_k_sw: 0.0776689342073506, dphi_k_sw: 0.026389216858196465, bias: -0.14417520263989997}
      stance_ankle: {phi_b: -0.0409556518068978, phi_k_st: 0.02692102468855382, phi_a_st: 0.04198111642462547, phi_a_sw: 0.09792092121703524, dphi_t_st: -0.05990644471800764, dphi_il: -0.023144614250634344, dphi_k_st: 0.02733483048205199, dphi_a_st: -0.0063318581947892395, dphi_a_sw: 0.005742350748544801, bias: -0.5724162550698235}
      swing_ankle: {phi_a_sw: -0.08022241684749348, dphi_a_sw: -0.07624151461924006, bias: 0.0620415622973236}
      hip_adduction: {phi_a_st: 0.15450070740648417, dphi_a_st: 0.05056185304638549, phi_roll: 0.013640126792766652, phi_yaw: -0.09684354629825248, phi_add: 0.1162223708953353, dphi_roll: 0.15453431873452692, dphi_yaw: 0.024804920395589444, dphi_add: -0.12423644769497813, bias: 0.2237151008960557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286089710415139, inter_leg: 0.957809561573695, stance_knee: 1.0322257828823644, swing_knee: 0.8426178150614517, stance_ankle: 1.0465840152017207, swing_ankle: 0.9542131044584986, hip_adduction: 1.0022077662979156}
    pd_gains:
      upper_body: {kp: 36.90427278916315, kd: 1.1421274601827125}
      inter_leg: {kp: 28.07412903717575, kd: 0.19731100185335984}
      stance_knee: {kp: 39.66627136716608, kd: 1.3127821891503892}
      swing_knee: {kp: 2.7305620092418033, kd: 0.08129461462502134}
      stance_ankle: {kp: 34.48446476152795, kd: 0.3853017048744825}
      swing_ankle: {kp: 6.767155934467363, kd: 0.47773919592790454}
      hip_adduction: {kp: 15.527934805489195, kd: 1.0426012569204623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0370266031854987, phi_a_st: -0.19721047430253144, dphi_b: -0.03189403465170047, dphi_k_st: 0.061843270653426645, dphi_k_sw: -0.04172102131968954, dphi_a_st: 0.0012559510764575627, bias: -0.46355218306452584}
      inter_leg: {phi_t_st: -0.02582508561303143, phi_il: -0.001248186890544266, phi_k_st: 0.07311919446192283, phi_k_sw: -0.20843855795957492, phi_a_st: 0.07066211042853075, dphi_il: -0.17665394051254943, bias: 0.5330413424468848}
      stance_knee: {phi_k_st: -0.02524940315387711, dphi_k_st: 0.06326167670472307, bias: 0.07456889624090217}
      swing_knee: {phi_k_sw: 0.05827248770044688, dphi_k_sw: 0.0030184103019524535, bias: -0.14835232648747795}
      stance_ankle: {phi_b: -0.03382508470304304, phi_k_st: 0.022173998704091927, phi_a_st: 0.03740377811164918, phi_a_sw: 0.09564838365756849, dphi_t_st: -0.05646286253664809, dphi_il: -0.005802841365288108, dphi_k_st: 0.02571972969697268, dphi_a_st: -0.0032244207880551727, dphi_a_sw: -0.0014641170852434222, bias: -0.5807322926546274}
      swing_ankle: {phi_a_sw: 0.038941613289841075, dphi_a_sw: -0.08719733811994479, bias: 0.0942578700314818}
      hip_adduction: {phi_a_st: 0.1650988048254696, dphi_a_st: 0.024067229906133344, phi_roll: 0.00882992217884799, phi_yaw: -0.09851077744211803, phi_add: 0.09855645811835576, dphi_roll: 0.14313282051072523, dphi_yaw: 0.025792512087049593, dphi_add: -0.12059562686487854, bias: 0.2232930565293938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307872818730238, inter_leg: 0.9769718981220398, stance_knee: 1.0601624724761598, swing_knee: 0.8402840533413631, stance_ankle: 1.045973548310211, swing_ankle: 0.9887171544554081, hip_adduction: 1.0205221791890595}
    pd_gains:
      upper_body: {kp: 36.90331405677495, kd: 1.1242885391803266}
      inter_leg: {kp: 28.060028707372023, kd: 0.20106512147237712}
      stance_knee: {kp: 39.64335858398256, kd: 1.2787582506342223}
      swing_knee: {kp: 2.745664914330487, kd: 0.08649964609111568}
      stance_ankle: {kp: 34.453419304306834, kd: 0.37268311653833797}
      swing_ankle: {kp: 6.7976201163918555, kd: 0.44551217819574007}
      hip_adduction: {kp: 15.51209316731368, kd: 1.0324359577149596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05529243841213629, phi_a_st: -0.19843482612811697, dphi_b: -0.026582210878934552, dphi_k_st: 0.07019380575553179, dphi_k_sw: -0.03570984617542468, dphi_a_st: 0.024060752829930213, bias: -0.46815475553362407}
      inter_leg: {phi_t_st: -0.024946171560018073, phi_il: 0.024033598997739998, phi_k_st: 0.05057784051085229, phi_k_sw: -0.1836541537069099, phi_a_st: 0.04295774383905352, dphi_il: -0.19143173300263447, bias: 0.5431467555087659}
      stance_knee: {phi_k_st: -0.011342234461478395, dphi_k_st: 0.08290052296067274, bias: 0.08328618432227217}
      swing_knee: {phi_k_sw: 0.08701155110217397, dphi_k_sw: 0.03386867155279552, bias: -0.11925700511435927}
      stance_ankle: {phi_b: -0.05865083074544232, phi_k_st: 0.0038152409831526566, phi_a_st: 0.04277772267584446, phi_a_sw: 0.12527507757099265, dphi_t_st: -0.05018431433797709, dphi_il: -0.029624226169657063, dphi_k_st: 0.015133648767783347, dphi_a_st: -0.0043254645585904805, dphi_a_sw: 0.01442508588977998, bias: -0.5630480016051517}
      swing_ankle: {phi_a_sw: 0.03443471814552359, dphi_a_sw: -0.0974888080379549, bias: 0.059501421437230716}
      hip_adduction: {phi_a_st: 0.21740499482414302, dphi_a_st: 0.05259198554583276, phi_roll: 0.03973065790950539, phi_yaw: -0.12085939510549316, phi_add: 0.107443348643365, dphi_roll: 0.1456439292491895, dphi_yaw: 0.03257453453103623, dphi_add: -0.12886751683675832, bias: 0.2209371441951264}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170291793886496, inter_leg: 1.0286009781302454, stance_knee: 0.9854010811380788, swing_knee: 0.8596509270072611, stance_ankle: 1.0216897374454985, swing_ankle: 0.9640954912399305, hip_adduction: 0.966659057100384}
    pd_gains:
      upper_body: {kp: 36.89085494338538, kd: 1.102551580284873}
      inter_leg: {kp: 28.05524155660384, kd: 0.2168459451362997}
      stance_knee: {kp: 39.64782607536917, kd: 1.2817694102835016}
      swing_knee: {kp: 2.7334926762113865, kd: 0.0732296453462912}
      stance_ankle: {kp: 34.449279298553144, kd: 0.3664151951052337}
      swing_ankle: {kp: 6.825065887065455, kd: 0.4497913550911618}
      hip_adduction: {kp: 15.5328208476609, kd: 1.045711472090387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04990817499862427, phi_a_st: -0.20891278597083254, dphi_b: -0.02724274095475781, dphi_k_st: 0.0682830744362217, dphi_k_sw: -0.04794099799681043, dphi_a_st: 0.0200375516343698, bias: -0.4632932925769663}
      inter_leg: {phi_t_st: -0.016344979950307474, phi_il: -0.0014173951181024862, phi_k_st: 0.05591927158940173, phi_k_sw: -0.19463621248073315, phi_a_st: 0.057280375716004785, dphi_il: -0.19285882114132008, bias: 0.5246574564256969}
      stance_knee: {phi_k_st: -0.021333861818713138, dphi_k_st: 0.08710367889021893, bias: 0.07356615375150997}
      swing_knee: {phi_k_sw: 0.07765285553698122, dphi_k_sw: 0.035247308543332107, bias: -0.12284196505482986}
      stance_ankle: {phi_b: -0.05490978855363796, phi_k_st: 0.021563526070882386, phi_a_st: 0.03821304002638946, phi_a_sw: 0.1030600219906788, dphi_t_st: -0.07236384887949857, dphi_il: -0.017144786110722628, dphi_k_st: 0.029076415173482764, dphi_a_st: 0.006185380165493436, dphi_a_sw: 0.01022929237334319, bias: -0.5905336133637008}
      swing_ankle: {phi_a_sw: -0.0015313614476282506, dphi_a_sw: -0.06030935851848296, bias: 0.08714947666491998}
      hip_adduction: {phi_a_st: 0.17763501121100736, dphi_a_st: 0.03139246610059321, phi_roll: -0.004166331399619874, phi_yaw: -0.11268681462212668, phi_add: 0.061970697775509356, dphi_roll: 0.1500485228516495, dphi_yaw: 0.047189636794214146, dphi_add: -0.12144256173959793, bias: 0.24320517467627506}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292508253092502, inter_leg: 1.0196641724015079, stance_knee: 1.0633902848635397, swing_knee: 0.8693042039232777, stance_ankle: 1.0438134692453258, swing_ankle: 1.0100512039177285, hip_adduction: 0.9564552366103336}
    pd_gains:
      upper_body: {kp: 36.885919273465035, kd: 1.0956626749549998}
      inter_leg: {kp: 28.044909330817966, kd: 0.18889523278773848}
      stance_knee: {kp: 39.654199601448205, kd: 1.2778697067945284}
      swing_knee: {kp: 2.737138749793248, kd: 0.06394253255438255}
      stance_ankle: {kp: 34.45542739034092, kd: 0.35692967761165284}
      swing_ankle: {kp: 6.786415959348257, kd: 0.4499136091428128}
      hip_adduction: {kp: 15.515921106128216, kd: 1.0330411345022765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045112979551283856, phi_a_st: -0.2102798668275063, dphi_b: -0.014267265947402437, dphi_k_st: 0.07613983338557555, dphi_k_sw: -0.02604374211732525, dphi_a_st: 0.028304037479645473, bias: -0.46943917851440115}
      inter_leg: {phi_t_st: -0.023212059650924387, phi_il: -0.02420463492055598, phi_k_st: 0.05571528839023879, phi_k_sw: -0.17590218229357993, phi_a_st: 0.0714386942096202, dphi_il: -0.20634883018728029, bias: 0.5525272765442045}
      stance_knee: {phi_k_st: -0.015274680000974475, dphi_k_st: 0.10171325858292561, bias: 0.09270906335463502}
      swing_knee: {phi_k_sw: 0.08141809866597688, dphi_k_sw: 0.018967034408605945, bias: -0.12179536055299194}
      stance_ankle: {phi_b: -0.06208389644297095, phi_k_st: 0.025107069616367248, phi_a_st: 0.034125291378295314, phi_a_sw: 0.10835565575753281, dphi_t_st: -0.07892972526467064, dphi_il: -0.02873144727438449, dphi_k_st: 0.023169653272671106, dphi_a_st: -0.001778992201264322, dphi_a_sw: 3.67823092143095e-05, bias: -0.5910919497587581}
      swing_ankle: {phi_a_sw: -0.07345719845996872, dphi_a_sw: -0.07133562338293303, bias: 0.07282877994310062}
      hip_adduction: {phi_a_st: 0.20610211506849915, dphi_a_st: 0.044377639362760395, phi_roll: -0.014978006318083948, phi_yaw: -0.08625253230494473, phi_add: 0.09853074443615142, dphi_roll: 0.1590804172282654, dphi_yaw: 0.015524901391110187, dphi_add: -0.1234877920174661, bias: 0.22287625342572362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322960652686616, inter_leg: 0.9778026600038999, stance_knee: 1.004783221166139, swing_knee: 0.8368819900534165, stance_ankle: 1.055903170006354, swing_ankle: 0.9788745496672081, hip_adduction: 0.9953908035214425}
    pd_gains:
      upper_body: {kp: 36.86437508661706, kd: 1.0986442634587696}
      inter_leg: {kp: 28.072308671628544, kd: 0.19826632742878803}
      stance_knee: {kp: 39.641446958011024, kd: 1.3235876558397408}
      swing_knee: {kp: 2.72553998417849, kd: 0.0776625119757098}
      stance_ankle: {kp: 34.48102445990686, kd: 0.3863239754473443}
      swing_ankle: {kp: 6.7586585265434245, kd: 0.470831896285292}
      hip_adduction: {kp: 15.535008459942443, kd: 1.0493386664991484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03498206820796829, phi_a_st: -0.21926669872686227, dphi_b: -0.02488247153666119, dphi_k_st: 0.06728276555960047, dphi_k_sw: -0.042315214985094884, dphi_a_st: 0.0038170721529886386, bias: -0.4665844373804191}
      inter_leg: {phi_t_st: -0.03395161018277695, phi_il: -0.02388932643330812, phi_k_st: 0.08257872735209683, phi_k_sw: -0.20683998724250865, phi_a_st: 0.07308312402416492, dphi_il: -0.17946572379734504, bias: 0.5329273045551031}
      stance_knee: {phi_k_st: -0.021846427704853254, dphi_k_st: 0.09058669929835324, bias: 0.0798321271778658}
      swing_knee: {phi_k_sw: 0.076294184132912, dphi_k_sw: 0.004170400891694243, bias: -0.1454205229253981}
      stance_ankle: {phi_b: -0.033201795349755384, phi_k_st: 0.03473183757399081, phi_a_st: 0.03230603652507587, phi_a_sw: 0.08956884455303671, dphi_t_st: -0.07122407797772291, dphi_il: -0.015783069800223724, dphi_k_st: 0.02247244585612452, dphi_a_st: -0.006748544715519168, dphi_a_sw: -0.0035020325776123655, bias: -0.5414923104849942}
      swing_ankle: {phi_a_sw: 0.029332909323025777, dphi_a_sw: -0.07951317659822356, bias: 0.10040272777503446}
      hip_adduction: {phi_a_st: 0.1547485453254359, dphi_a_st: 0.0154274840040407, phi_roll: 0.02492752038795989, phi_yaw: -0.10040766111885166, phi_add: 0.08626227792631999, dphi_roll: 0.15789149368561903, dphi_yaw: 0.016488757624204944, dphi_add: -0.1154195341497768, bias: 0.22603809790700966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9250391612256842, inter_leg: 1.0263090347987887, stance_knee: 1.067790461771358, swing_knee: 0.8616840701213087, stance_ankle: 1.0354481064166141, swing_ankle: 1.0087983987086488, hip_adduction: 0.9572918529528555}
    pd_gains:
      upper_body: {kp: 36.90315382860156, kd: 1.1293065077824247}
      inter_leg: {kp: 28.042001672890187, kd: 0.20718678982783198}
      stance_knee: {kp: 39.64382275551407, kd: 1.2905872347700653}
      swing_knee: {kp: 2.739464077213018, kd: 0.08577934203133841}
      stance_ankle: {kp: 34.452924747361735, kd: 0.3500565431509294}
      swing_ankle: {kp: 6.793337228292502, kd: 0.4559260259322683}
      hip_adduction: {kp: 15.507058816492565, kd: 1.0434796073561885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06478082856870279, phi_a_st: -0.19819616509712978, dphi_b: -0.013407353786785734, dphi_k_st: 0.04631592139773884, dphi_k_sw: -0.025884577157353914, dphi_a_st: 0.021413459798026474, bias: -0.45620858887420174}
      inter_leg: {phi_t_st: -0.03071707496659738, phi_il: 0.01379327261363546, phi_k_st: 0.05602715588431355, phi_k_sw: -0.16746798194892865, phi_a_st: 0.05397530110500942, dphi_il: -0.18082958292091073, bias: 0.5320357852352001}
      stance_knee: {phi_k_st: -0.01750500672681489, dphi_k_st: 0.08886962196987905, bias: 0.08794945817139078}
      swing_knee: {phi_k_sw: 0.08378994587515512, dphi_k_sw: 0.032331559271998524, bias: -0.12030828373865632}
      stance_ankle: {phi_b: -0.05686897395085604, phi_k_st: 0.010459957436494898, phi_a_st: 0.053542304287555784, phi_a_sw: 0.09876829162980787, dphi_t_st: -0.07802816640311791, dphi_il: -0.0054738810816428495, dphi_k_st: 0.00884139244806708, dphi_a_st: 0.0012995415489372654, dphi_a_sw: 0.0032260766718941658, bias: -0.5804160191749677}
      swing_ankle: {phi_a_sw: -0.004499004669199178, dphi_a_sw: -0.0622617903181482, bias: 0.0780635586398917}
      hip_adduction: {phi_a_st: 0.1684351811924517, dphi_a_st: 0.05253493706138725, phi_roll: -0.00955765076077367, phi_yaw: -0.11922769288807027, phi_add: 0.08003196127431514, dphi_roll: 0.1562734172155702, dphi_yaw: 0.06051643756389659, dphi_add: -0.07980266191507839, bias: 0.24387471524840512}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304017051462755, inter_leg: 0.962688183780474, stance_knee: 1.023105475816923, swing_knee: 0.8456643730790342, stance_ankle: 1.0014109490838177, swing_ankle: 0.9685536503334177, hip_adduction: 0.9929560447708039}
    pd_gains:
      upper_body: {kp: 36.86409463130073, kd: 1.1005875461137238}
      inter_leg: {kp: 28.07105940353975, kd: 0.20388340363279417}
      stance_knee: {kp: 39.653487653758255, kd: 1.2798344054271005}
      swing_knee: {kp: 2.732390431817493, kd: 0.07795246472857882}
      stance_ankle: {kp: 34.4598657332271, kd: 0.3534048809282883}
      swing_ankle: {kp: 6.767078465987825, kd: 0.46081938671225825}
      hip_adduction: {kp: 15.528190634485137, kd: 1.0173711304546058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.03579563578561619, phi_a_st: -0.20685207147127768, dphi_b: -0.02380590217920203, dphi_k_st: 0.0705089371748483, dphi_k_sw: -0.05258426622036095, dphi_a_st: 0.011481874825527143, bias: -0.4649259101338474}
      inter_leg: {phi_t_st: -0.018013100758251327, phi_il: 0.001082654499975529, phi_k_st: 0.06367360443282417, phi_k_sw: -0.20794208207481513, phi_a_st: 0.09412854149976638, dphi_il: -0.1846043779115068, bias: 0.5309973232738244}
      stance_knee: {phi_k_st: -0.00830700679246362, dphi_k_st: 0.10166200687820555, bias: 0.07120166862098282}
      swing_knee: {phi_k_sw: 0.06687307725990589, dphi_k_sw: 0.0002246722566498036, bias: -0.11528125496636399}
      stance_ankle: {phi_b: -0.020916829666169222, phi_k_st: 0.03692232866604732, phi_a_st: 0.03677544320919157, phi_a_sw: 0.08667105840180814, dphi_t_st: -0.07028682365194618, dphi_il: 0.007739131380670717, dphi_k_st: 0.0244113364507804, dphi_a_st: 0.0048003732191102665, dphi_a_sw: 0.005447131454719468, bias: -0.5455738507793987}
      swing_ankle: {phi_a_sw: 0.04876075639830516, dphi_a_sw: -0.08938391231698647, bias: 0.10298389530534807}
      hip_adduction: {phi_a_st: 0.15685688492068925, dphi_a_st: 0.018017071020419762, phi_roll: 0.0019526518220437327, phi_yaw: -0.11023100613882911, phi_add: 0.08413556257099532, dphi_roll: 0.1588014237274917, dphi_yaw: 0.052844044421963846, dphi_add: -0.11576942253637579, bias: 0.21510039665356268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926414188032874, inter_leg: 0.9648659967639679, stance_knee: 0.9820372174236115, swing_knee: 0.8390541304729103, stance_ankle: 1.0510317220319065, swing_ankle: 0.9746138445434112, hip_adduction: 0.97635759744206}
    pd_gains:
      upper_body: {kp: 36.87460428323336, kd: 1.1249789402998507}
      inter_leg: {kp: 28.043306039556867, kd: 0.20587300022614763}
      stance_knee: {kp: 39.640855451515634, kd: 1.3130250680819946}
      swing_knee: {kp: 2.733509862865413, kd: 0.08237747372016122}
      stance_ankle: {kp: 34.463487847201016, kd: 0.3554308633946919}
      swing_ankle: {kp: 6.821686744205741, kd: 0.463595009443153}
      hip_adduction: {kp: 15.54700537471674, kd: 1.051971345230358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.017588552898107415, phi_a_st: -0.188440760941105, dphi_b: -0.022287488447919286, dphi_k_st: 0.07151855294004512, dphi_k_sw: -0.046985458133852576, dphi_a_st: 0.004910618971868002, bias: -0.4687271579316352}
      inter_leg: {phi_t_st: -0.04710516246180889, phi_il: -0.006866962586678108, phi_k_st: 0.05757121087637724, phi_k_sw: -0.20296843511116627, phi_a_st: 0.058833602545926865, dphi_il: -0.19953391048048266, bias: 0.5299713996535428}
      stance_knee: {phi_k_st: -0.009870170147698492, dphi_k_st: 0.07956572724803247, bias: 0.09172946579190759}
      swing_knee: {phi_k_sw: 0.07850566858884128, dphi_k_sw: 0.009113516883853827, bias: -0.12271687970533171}
      stance_ankle: {phi_b: -0.03404472114408515, phi_k_st: 0.011651100618174376, phi_a_st: 0.05717958941945718, phi_a_sw: 0.10285715692785252, dphi_t_st: -0.06265560895706575, dphi_il: -0.012196558807219931, dphi_k_st: 0.0425557900573285, dphi_a_st: -0.006966761949373625, dphi_a_sw: 0.011260118937454619, bias: -0.5387203592840792}
      swing_ankle: {phi_a_sw: 0.026155776702961375, dphi_a_sw: -0.08142155108146817, bias: 0.09833014891185761}
      hip_adduction: {phi_a_st: 0.1554846711407352, dphi_a_st: 0.04565211162757822, phi_roll: -0.012565635149546398, phi_yaw: -0.09544556261613348, phi_add: 0.10128695223550827, dphi_roll: 0.12553082865214468, dphi_yaw: 0.013541281878692095, dphi_add: -0.12767842360772955, bias: 0.22048941073401268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320551916213582, inter_leg: 0.9584920286666665, stance_knee: 1.000629074267677, swing_knee: 0.8382261456937616, stance_ankle: 1.0635401778284232, swing_ankle: 0.9746705763579724, hip_adduction: 0.9875792621092948}
    pd_gains:
      upper_body: {kp: 36.87183701456449, kd: 1.139712348485005}
      inter_leg: {kp: 28.03931493360595, kd: 0.2036115528238965}
      stance_knee: {kp: 39.63382686771907, kd: 1.3079257637767754}
      swing_knee: {kp: 2.738549196993625, kd: 0.0658895883873735}
      stance_ankle: {kp: 34.47269145099886, kd: 0.3915537132728085}
      swing_ankle: {kp: 6.767954253561836, kd: 0.45835792290837235}
      hip_adduction: {kp: 15.523902554590594, kd: 1.0447546898871136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04182896092469328, phi_a_st: -0.19870149449719932, dphi_b: -0.028203453711489676, dphi_k_st: 0.05303159077524025, dphi_k_sw: -0.052684162854445486, dphi_a_st: -0.0006863756106880404, bias: -0.46604498086440893}
      inter_leg: {phi_t_st: -0.05472935572454377, phi_il: -0.00578510930515355, phi_k_st: 0.07409865500755444, phi_k_sw: -0.21675899294334094, phi_a_st: 0.05888992239725902, dphi_il: -0.18023134265713367, bias: 0.5248558127171806}
      stance_knee: {phi_k_st: -0.008677397475797861, dphi_k_st: 0.0841635349788086, bias: 0.07932878898565354}
      swing_knee: {phi_k_sw: 0.07630936954754351, dphi_k_sw: 0.002527955959800393, bias: -0.14611908838576657}
      stance_ankle: {phi_b: -0.026319777276669613, phi_k_st: 0.0211852894279064, phi_a_st: 0.05993405069352889, phi_a_sw: 0.09927800852974335, dphi_t_st: -0.060700527239375, dphi_il: -0.013081668234612605, dphi_k_st: 0.02383461664512912, dphi_a_st: 7.443579550341886e-05, dphi_a_sw: -0.014105269190245366, bias: -0.5309482821067391}
      swing_ankle: {phi_a_sw: 0.030492404738162077, dphi_a_sw: -0.09106984922253701, bias: 0.09487236763140901}
      hip_adduction: {phi_a_st: 0.154061553444467, dphi_a_st: -0.0028010720571074186, phi_roll: 0.017996626005877488, phi_yaw: -0.11345956345367418, phi_add: 0.08606045428671417, dphi_roll: 0.1401930275844693, dphi_yaw: 0.03010605682192781, dphi_add: -0.11385052507370293, bias: 0.23613841722803902}

winners:
  {}
winner_tournament_mean:
  {}
checksum: a49b93ef219751f5
